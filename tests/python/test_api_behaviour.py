# SPDX-License-Identifier: BSD-3-Clause
# How the module behaves as a Python API: settings reached through a property are live or
# frozen, every object shows its values, signatures and stubs match the module, every
# attribute has a unit, exceptions, Ctrl-C and progress in long calls, and logs as the CLI
# writes them.
import ast
import copy
import inspect
import os
import pathlib
import re
import signal
import subprocess
import sys
import textwrap
import time
import traceback

import numpy as np
import pytest

from conftest import read_csv
import glidetrack as gt


def public_classes():
    return [getattr(gt, n) for n in dir(gt) if not n.startswith("_") and isinstance(getattr(gt, n), type)]


def bound_classes():
    """The public classes the extension binds (not its exceptions)."""
    return [c for c in public_classes() if not issubclass(c, BaseException)]


def is_enum(cls):
    return hasattr(cls, "__members__")


def default_instance(cls):
    try:
        return cls()
    except TypeError:
        return None


def short_settings():
    settings = gt.TrackingRunSettings()
    settings.sim.duration = 2.0
    return settings


# --- 1. settings through a property: live, or frozen ---------------------------------------

def test_assigning_through_a_study_s_run_changes_the_runs_made_from_it():
    # Given a study whose run settings are changed through the property
    s = gt.load_study("paper_simulation")
    s.run.sim.duration = 5
    assert s.run.sim.duration == 5
    # When a run is made from them
    run = gt.run_tracking(s.plant, s.controller("pid"), s.trajectories["linear"], s.run)
    # Then it lasts 5 s, as the study's own runs do
    assert run.completed and run.t_end == 5.0 and run.control_steps == 501
    assert all(row["completed"] for rows in s.run_all(threads=1).values() for row in rows.values())


def test_assigning_through_a_scenario_changes_its_run():
    sc = gt.load_scenario("straight_glide")
    sc.settings.duration = 2.0
    sc.x0[2] = 1.5
    sc.u0.m0 = 0.01
    run = gt.simulate(sc)
    assert run.t_end == 2.0 and run["z"][0] == 1.5 and run["m0"][0] == 0.01


def test_copies_of_what_an_immutable_object_was_built_from_are_frozen(model):
    with pytest.raises(AttributeError, match="frozen copy of GliderModel.params"):
        model.params.m1 = 1.0
    with pytest.raises(AttributeError, match="frozen copy"):
        model.params.hydro.C_D0 = 1.0
    controller = gt.controller_preset("proposed", model)
    with pytest.raises(AttributeError, match="frozen copy of BacksteppingController.config"):
        controller.config.errors.c = 0.0
    with pytest.raises(AttributeError, match="frozen copy of PidController.config"):
        gt.PidController().config.depth.kp = 1.0
    with pytest.raises(AttributeError, match="frozen copy"):
        gt.named_reference("sawtooth").axes[0].rate = 1.0
    with pytest.raises(ValueError, match="read-only"):
        gt.LinearGlide([0.0, 0.0, 0.0], [0.1, 0.0, 0.0], 0.0).p0[0] = 1.0
    frame = gt.CameraFrame()
    frame.fixes = [gt.TagFix()]
    with pytest.raises(AttributeError, match="frozen copy"):
        frame.fixes[0].range = 1.0
    # A copy of a frozen copy is an ordinary one, from which a new object is built
    params = copy.copy(model.params)
    params.m1 *= 2.0
    assert gt.GliderModel(params).params.m1 == 2.0 * model.params.m1


def test_no_assignment_through_a_property_is_silently_ignored():
    # Given every settings object reached through a property of a default-constructed object
    for cls in bound_classes():
        owner = default_instance(cls)
        if owner is None or is_enum(cls):
            continue
        for name, attr in vars(cls).items():
            if name.startswith("_") or not isinstance(attr, property):
                continue
            part = getattr(owner, name)
            if not hasattr(type(part), "__copy__") or type(part).__module__ != "glidetrack":
                continue
            for field, fattr in vars(type(part)).items():
                if not isinstance(fattr, property) or fattr.fset is None or field.startswith("_"):
                    continue
                old = getattr(part, field)
                if type(old) is not float:
                    continue
                # When a number of it is assigned through the property
                try:
                    setattr(getattr(owner, name), field, old + 1.0)
                except AttributeError:
                    continue  # frozen: it says so
                # Then the owner has it
                assert getattr(getattr(owner, name), field) == old + 1.0, f"{cls.__name__}.{name}.{field}"


# --- 2, 3. reprs, names and defaults ------------------------------------------------------

def test_every_public_type_shows_its_values():
    for cls in public_classes():
        assert cls.__module__ == "glidetrack", cls
        assert repr(cls) == f"<class 'glidetrack.{cls.__name__}'>"
        obj = default_instance(cls)
        if obj is not None:
            assert " object at 0x" not in repr(obj), cls
    assert repr(gt.ErrorSettings()).startswith("ErrorSettings(c=0.349")
    assert "duration=600.0" in repr(gt.SimulationSettings())
    run = gt.run_tracking(gt.GliderModel(), gt.PidController(), gt.named_reference("linear_glide"), short_settings())
    assert re.fullmatch(r"Run\(completed=True, t_end=2\.0, rows=201, columns=\d+, e_rho=.*\)", repr(run))
    assert repr(gt.load_study("paper_simulation")).startswith("Study(name=")
    assert gt.run_tracking.__module__ == "glidetrack"


def public_callables():
    """(name, object) of every public function, class and method of the module."""
    out = []
    for n in dir(gt):
        obj = getattr(gt, n)
        if n.startswith("_") or not callable(obj):
            continue
        out.append((n, obj))
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            for k in vars(obj):
                member = getattr(obj, k)
                if not k.startswith("_") and callable(member) and not isinstance(member, type):
                    out.append((f"{n}.{k}", member))
    return out


def test_defaults_in_signatures_show_their_values():
    for name, obj in public_callables():
        assert " object at 0x" not in (obj.__doc__ or ""), name
    assert "settings: glidetrack.TrackingRunSettings = TrackingRunSettings()" in gt.run_tracking.__doc__
    assert "dt: float = 0.01" in gt.SimulationSettings.__init__.__doc__


# --- 4. signatures ------------------------------------------------------------------------

def test_inspect_reads_the_signature_of_every_public_callable():
    for name, obj in public_callables():
        inspect.signature(obj)  # raises ValueError for a builtin without one
    sig = inspect.signature(gt.run_tracking)
    assert list(sig.parameters) == ["plant", "controller", "reference", "settings", "progress"]
    assert repr(sig.parameters["settings"].default) == "TrackingRunSettings()"
    assert list(inspect.signature(gt.SimulationSettings).parameters)[:2] == ["duration", "dt"]
    assert list(inspect.signature(gt.GliderModel.derivative).parameters) == ["self", "x", "u", "current"]
    assert list(inspect.signature(gt.GliderModel().derivative).parameters) == ["x", "u", "current"]
    assert str(inspect.signature(gt.simulate)) == "(*args, **kwargs)" and "Overloaded" in gt.simulate.__doc__


# --- 5. stubs -----------------------------------------------------------------------------

def stub_tree():
    path = pathlib.Path(gt.__file__).with_name("__init__.pyi")
    assert path.is_file(), "the build writes glidetrack/__init__.pyi"
    assert path.with_name("py.typed").is_file()
    return ast.parse(path.read_text())


def test_the_stubs_match_the_module():
    tree = stub_tree()
    stub = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            stub[node.name] = node
        elif isinstance(node, ast.FunctionDef):
            stub.setdefault(node.name, node)  # an overloaded one appears once per overload
        elif isinstance(node, ast.AnnAssign):
            stub[node.target.id] = node
    stub = {k: v for k, v in stub.items() if not k.startswith("_")}
    public = {n for n in dir(gt) if not n.startswith("_") and type(getattr(gt, n)).__name__ != "module"}
    assert sorted(public - set(stub)) == [], "public names the stub lacks"
    assert sorted(set(stub) - public) == [], "stub names the module lacks"
    for name, node in stub.items():
        obj = getattr(gt, name)
        if isinstance(node, ast.ClassDef):
            assert isinstance(obj, type), name
            members = {m.name: m for m in node.body if isinstance(m, ast.FunctionDef)}
            for k, m in members.items():
                if k.startswith("_"):
                    continue
                assert callable(getattr(obj, k)), f"{name}.{k}"
        elif isinstance(node, ast.FunctionDef):
            assert callable(obj) and not isinstance(obj, type), name
            if any(isinstance(d, ast.Name) and d.id == "overload" for d in node.decorator_list):
                continue
            stub_params = [a.arg for a in node.args.posonlyargs + node.args.args + node.args.kwonlyargs]
            if node.args.vararg:
                stub_params.append(node.args.vararg.arg)
            if node.args.kwarg:
                stub_params.append(node.args.kwarg.arg)
            assert stub_params == list(inspect.signature(obj).parameters), name
        else:
            assert not callable(obj) or isinstance(obj, (list, str)), name


# --- 6. units ----------------------------------------------------------------------------

def test_every_attribute_gives_its_meaning_and_unit():
    missing = []
    for cls in bound_classes():
        if is_enum(cls):
            continue
        for name, attr in vars(cls).items():
            if name.startswith("_") or not isinstance(attr, property):
                continue
            doc = attr.__doc__ or ""
            if not re.search(r"\[[^\]]+\]", doc):
                missing.append(f"{cls.__name__}.{name}: {doc!r}")
    assert missing == []
    assert "[m]" in gt.TrackingMetrics.e_rho.__doc__ and "[rad]" in gt.TrackingErrors.xi.__doc__
    assert "[kg]" in gt.Input.m0.__doc__


# --- 7. exceptions of Python callbacks ----------------------------------------------------

class FailingController(gt.Controller):
    def __init__(self, t_fail):
        super().__init__()
        self.t_fail = t_fail

    def compute(self, x, ref, t, ctx):
        if t >= self.t_fail:
            raise ZeroDivisionError("my controller failed")
        return gt.Input(0.0, 0.0, 0.0)


def test_an_exception_of_a_python_controller_surfaces_with_its_traceback_and_time(model):
    with pytest.raises(ZeroDivisionError, match="my controller failed") as info:
        gt.run_tracking(model, FailingController(0.5), gt.named_reference("linear_glide"), short_settings())
    text = "".join(traceback.format_exception(info.value))
    assert "in compute" in text and "raise ZeroDivisionError" in text
    if sys.version_info >= (3, 11):
        assert info.value.__notes__ == ["in FailingController.compute() at t = 0.5 s of simulated time"]
        assert "at t = 0.5 s of simulated time" in text


def test_an_exception_of_a_python_reference_surfaces_with_the_time(model):
    class Failing(gt.Reference):
        def sample(self, t):
            if t > 1.0:
                raise KeyError("no reference there")
            return gt.ReferenceSample()

    with pytest.raises(KeyError) as info:
        gt.run_tracking(model, gt.PidController(), Failing(), short_settings())
    if sys.version_info >= (3, 11):
        assert info.value.__notes__ == ["in Failing.sample() at t = 1.01 s of simulated time"]


# --- 8. Ctrl-C ----------------------------------------------------------------------------

LONG_CALLS = {
    "run_tracking": """
        s = gt.TrackingRunSettings()
        s.sim.duration = 1e5
        s.sim.control_period = 0.1
        run = gt.run_tracking(gt.GliderModel(), gt.PidController(), gt.named_reference("linear_glide"), s)
    """,
    "simulate": """
        s = gt.SimulationSettings(duration=1e5, dt=0.01, control_period=0.1)
        g = gt.solve_steady_glide(gt.GliderModel(), 0.02, 0.02)
        run = gt.simulate(gt.GliderModel(), np.array([[0.0, 0.02, 0.02, 0.0]]), s, g.state(), g.input())
    """,
    "study": """
        import tempfile
        config = gt.data_dir() + "/config/"
        text = open(config + "studies/paper_simulation.yaml").read().replace("../", config)
        text = text.replace("duration: 600.0", "duration: 100000.0")
        path = tempfile.mkdtemp() + "/long.yaml"
        open(path, "w").write(text)
        run = gt.study(path, threads=2)
    """,
    "python_controller": """
        class Mine(gt.Controller):
            def compute(self, x, ref, t, ctx):
                return gt.Input(0.01, 0.0, 0.0)
        s = gt.TrackingRunSettings()
        s.sim.duration = 1e5
        s.sim.control_period = 0.1
        run = gt.run_tracking(gt.GliderModel(), Mine(), gt.named_reference("linear_glide"), s)
    """,
}


@pytest.mark.parametrize("call", sorted(LONG_CALLS))
def test_ctrl_c_interrupts_a_long_call(call):
    # Given a call that would simulate 1e5 s, and a line printed just before it
    setup, _, long_call = textwrap.dedent(LONG_CALLS[call]).strip().rpartition("\n")
    script = "\n".join(["import numpy as np", "import glidetrack as gt", setup, "print('started', flush=True)",
                        long_call, "print('finished', flush=True)"])
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    # When SIGINT comes while it runs
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    # Then it ends with KeyboardInterrupt, raised by the loop between two control steps, the
    # run not finished
    assert "finished" not in out
    assert "Traceback" in err and "KeyboardInterrupt: interrupted by signal 2" in err, err
    assert p.returncode in (1, -signal.SIGINT, 130), err


# --- 9. progress --------------------------------------------------------------------------

def check_progress(calls):
    assert calls, "progress was never called"
    done = [d for d, _ in calls]
    assert done == sorted(done) and len(set(t for _, t in calls)) == 1
    assert calls[-1][0] == calls[-1][1]


def test_long_calls_report_progress(model):
    calls = []
    gt.run_tracking(model, gt.PidController(), gt.named_reference("linear_glide"), short_settings(),
                    progress=lambda done, total: calls.append((done, total)))
    check_progress(calls)
    assert calls[-1] == (201, 201)

    calls = []
    gt.simulate("straight_glide", progress=lambda done, total: calls.append((done, total)))
    check_progress(calls)

    s = gt.load_study("paper_simulation")
    s.run.sim.duration = 2.0
    calls = []
    s.run_all(threads=2, progress=lambda done, total: calls.append((done, total)))
    check_progress(calls)
    assert calls[-1][1] == len(s.trajectories) * len(s.controllers)

    calls = []
    gt.identify("miniglider_synthetic", particles=4, max_iterations=3, threads=1,
                progress=lambda done, total: calls.append((done, total)))
    check_progress(calls)
    assert calls[-1] == (3, 3)


def test_an_exception_of_a_progress_callback_is_raised(model):
    def fail(done, total):
        raise RuntimeError("progress display broke")

    with pytest.raises(RuntimeError, match="progress display broke"):
        gt.run_tracking(model, gt.PidController(), gt.named_reference("linear_glide"), short_settings(), progress=fail)


# --- 10. logs as the CLI writes them ------------------------------------------------------

def test_to_csv_writes_the_cli_s_log_byte_for_byte(run_cli, tmp_path):
    run_cli("simulate", "straight_glide", "--out", tmp_path / "cli", "--quiet")
    run = gt.simulate("straight_glide")
    run.to_csv(str(tmp_path / "py.csv"))
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli" / "log.csv").read_bytes()
    # A column changed in the log is written as it now is
    run.log["z"][0] = 1.5
    run.to_csv(str(tmp_path / "changed.csv"))
    assert read_csv(tmp_path / "changed.csv")["z"][0] == 1.5


def test_to_csv_of_a_tracking_run_is_the_study_s_log(run_cli, tmp_path):
    s = gt.load_study("paper_simulation")
    s.run.sim.duration = 3.0
    s.run_all(out=str(tmp_path / "study"), threads=1)
    run = gt.run_tracking(s.plant, s.controller("proposed"), s.trajectories["sawtooth"], s.run)
    run.to_csv(str(tmp_path / "py.csv"))
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "study" / "sawtooth" / "proposed" / "log.csv").read_bytes()


# --- 11. commands are clamped alike --------------------------------------------------------

def test_a_python_controller_s_command_is_logged_clamped_as_a_built_in_one(model):
    # Given a Python controller that asks for more than every actuator gives
    class Greedy(gt.Controller):
        def compute(self, x, ref, t, ctx):
            return gt.Input(0.08, 1.0, 5.0)

    settings = short_settings()
    limits = settings.sim.limits
    run = gt.run_tracking(model, Greedy(), gt.named_reference("linear_glide"), settings)
    # Then the log holds the command within the ranges, what a built-in controller returns
    wanted = gt.bounded_command(gt.Input(0.08, 1.0, 5.0), gt.Input(), limits)
    assert (wanted.m0, wanted.rp1, wanted.delta) == (limits.m0.max, limits.rp1.max, limits.delta.max)
    assert np.all(run["m0_cmd"] == wanted.m0) and np.all(run["rp1_cmd"] == wanted.rp1)
    assert np.all(run["delta_cmd"] == wanted.delta)
    # And a built-in PID driven into saturation logs the same bound
    config = gt.PidConfig()
    config.depth.kp = 1e6
    pid = gt.run_tracking(model, gt.PidController(config), gt.named_reference("linear_glide"), settings)
    assert pid["m0_cmd"].max() <= limits.m0.max and pid["m0_cmd"].min() >= limits.m0.min
    assert set(np.unique(pid["m0_cmd"][1:])) <= {limits.m0.min, limits.m0.max}
