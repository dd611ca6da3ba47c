# SPDX-License-Identifier: BSD-3-Clause
"""glidetrack: trajectory tracking for underwater gliding robots.

The C++ library as a Python module: the model of Eq. (2), references, controllers,
simulation runs and studies, the estimation pipeline and identification. Logs come back as
numpy arrays keyed by the column names of the CSV logs; bad input raises ConfigError with
the command line's message (file, line, key path, expectation).

    import glidetrack as gt
    model = gt.GliderModel(gt.load_vehicle("miniglider"))
    run = gt.run_tracking(model, gt.controller_preset("proposed", model),
                          gt.named_reference("linear_glide"), gt.load_study("paper_simulation").run)
    run.metrics.e_rho, run.log["x"]

Shipped configs are found by name in the data folder: $GLIDETRACK_DATA_DIR, else
<prefix>/share/glidetrack of the install this module belongs to, else share/glidetrack of
the build tree. See docs/python.md.
"""
import os as _os

from . import _api
from . import _glidetrack as _extension
from ._glidetrack import *  # noqa: F401,F403
from ._glidetrack import __version__, _set_data_dir  # noqa: F401


def _finish_the_api():
    # inspect.signature works on every function, method and class (see _api).
    _api.OVERRIDABLE = (Controller, Reference)  # noqa: F405
    for name in dir(_extension):
        if name.startswith("_"):
            continue
        obj = getattr(_extension, name)
        if isinstance(obj, type):
            _api.add_signatures(obj)
        elif callable(obj):
            globals()[name] = _api.wrap_function(obj)
    # Copies of what an immutable object was built from are frozen: assigning to them raises.
    _api.freeze_property(GliderModel, "params", VehicleParams,  # noqa: F405
                         "the model's parameters; the model is immutable, build a new GliderModel")
    _api.freeze_property(BacksteppingController, "config", BacksteppingConfig,  # noqa: F405
                         "the controller's settings; build a new BacksteppingController")
    _api.freeze_property(PidController, "config", PidConfig,  # noqa: F405
                         "the controller's settings; build a new PidController")
    _api.freeze_property(SinusoidalReference, "axes", SinusoidAxis,  # noqa: F405
                         "the reference's axes; build a new SinusoidalReference")
    _api.freeze_property(CameraFrame, "fixes", TagFix,  # noqa: F405
                         "the frame's fixes; assign a list of TagFix to fixes instead")


_finish_the_api()


def _find_data_dir():
    here = _os.path.dirname(_os.path.realpath(__file__))
    candidates = []
    env = _os.environ.get("GLIDETRACK_DATA_DIR")
    if env:
        candidates.append(env)
    # install: <prefix>/lib/python3.X/dist-packages/glidetrack; build tree: <build>/python/glidetrack
    candidates.append(_os.path.join(here, "..", "..", "..", "..", "share", "glidetrack"))
    candidates.append(_os.path.join(here, "..", "..", "share", "glidetrack"))
    for c in candidates:
        if _os.path.isdir(_os.path.join(c, "config")):
            return _os.path.normpath(c)
    return ""


_set_data_dir(_find_data_dir())
