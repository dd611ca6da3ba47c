# SPDX-License-Identifier: BSD-3-Clause
"""The shipped vehicles by name, and a glider without a tail that turns by rolling its mass."""
import math

import pytest

import glidetrack as gt


@pytest.mark.parametrize("name,model", [("miniglider", "lumped"), ("rogue", "rigid_body"),
                                        ("slocum_like", "rigid_body"), ("seawing", "rigid_body")])
def test_every_shipped_vehicle_loads_by_name(name, model):
    v = gt.load_vehicle(name)
    assert v.mass_model == model
    if model == "rigid_body":  # each ocean vehicle cites its source and gives its length
        assert "OpenMAUVe" in v.source and v.length > 0
    assert v.actuators.m0.used and v.actuators.rp1.used


def test_seawing_steers_with_its_rolling_mass_and_has_no_tail():
    v = gt.load_vehicle("seawing")
    assert v.actuators.gamma.used and not v.actuators.delta.used
    assert v.actuators.gamma.max == pytest.approx(math.pi / 2)
    assert "gamma" in gt.tracking_log_columns(v.actuators)
    assert "delta" not in gt.tracking_log_columns(v.actuators)


def test_seawing_holds_its_published_glide():
    model = gt.GliderModel(gt.load_vehicle("seawing"))
    g = gt.inverse_steady_glide(model, -36.908 * math.pi / 180, 0.49)
    assert g.m0 == pytest.approx(0.30157, abs=5e-5)
    assert g.rp1 == pytest.approx(0.02206, abs=5e-5)


def test_seawing_presets_take_the_vehicles_actuators():
    model = gt.GliderModel(gt.load_vehicle("seawing"))
    presets = gt.controller_presets(model, "seawing")
    assert list(presets) == ["proposed", "baseline", "pid", "recommended"]
    # the Miniglider's presets steer with a tail through sideslip, which Seawing cannot
    with pytest.raises(gt.ConfigError, match="no tail"):
        gt.controller_presets(model, "experiment")
