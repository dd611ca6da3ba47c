# SPDX-License-Identifier: BSD-3-Clause
# Every setting of a controller, estimator and sensor struct is a Python attribute, documented with
# its unit, range and file key from the one declaration (io/param_schema.h), and setting it through
# Python sets the value the file key names.
import math

import numpy as np
import pytest

import glidetrack as gt

SETTINGS = [gt.BacksteppingConfig, gt.PidConfig, gt.EstimatorParams, gt.SensorConfig]
PARTS = [gt.BacksteppingGains, gt.SideslipYawGains, gt.TurnRateYawGains, gt.IntegralGains, gt.GlidePathGains,
         gt.CurrentObserverGains, gt.ErrorSettings, gt.PidGains, gt.TagKalmanParams, gt.VelocityObserverParams,
         gt.ModelEkfParams, gt.PinholeIntrinsics, gt.CameraParams, gt.ImuParams, gt.PressureParams]


def owner_and_name(obj, attribute):
    *path, name = attribute.split(".")
    for part in path:
        obj = getattr(obj, part)
    return obj, name


def another_value(current):
    """A value other than `current`, of its type and within the range of any shipped setting."""
    if isinstance(current, bool):
        raise AssertionError("no setting is a bool")
    if isinstance(current, int):
        return current // 2 if current > 1 else current + 1
    if isinstance(current, float):
        return current * 0.5 if current > 0.0 else current + 0.5
    if isinstance(current, np.ndarray):
        return np.array([0.5, 0.25, 0.125])
    members = type(current).__members__.values()  # an enum: the next of its values
    return next(m for m in members if m != current)


@pytest.mark.parametrize("cls", SETTINGS, ids=lambda c: c.__name__)
def test_every_setting_is_an_attribute_that_sets_the_value_of_its_file_key(cls):
    # Given the settings of a file, each as its schema declares it
    rows = [r for r in cls.schema() if r["kind"] != "block"]
    assert len(rows) > 5
    for row in rows:
        # When its attribute is set through Python to another value
        config = cls()
        owner, name = owner_and_name(config, row["attribute"])
        value = another_value(getattr(owner, name))
        setattr(owner, name, value)
        # Then the value at its file key is the new one
        got = config.by_key()[row["key"]]
        if row["kind"] == "choice":
            assert got.upper() == value.name, row["key"]
        elif row["kind"] == "vector":
            assert np.array_equal(got, value), row["key"]
        else:
            assert got == value, row["key"]


@pytest.mark.parametrize("cls", SETTINGS + PARTS, ids=lambda c: c.__name__)
def test_every_attribute_docstring_gives_the_unit_range_and_key(cls):
    for row in cls.schema():
        if "." in row["attribute"]:
            continue  # an attribute of a part, checked on the part's class
        doc = getattr(cls, row["attribute"]).__doc__
        assert row["meaning"] in doc, row["key"]
        assert f"File key `{row['key']}`" in doc, doc
        if row["unit"] not in ("", "1"):
            assert f"[{row['unit']}]" in doc, doc
        if row["kind"] not in ("block", "choice"):
            assert f"Range {row['range']}" in doc and f"default {row['default']}" in doc, doc


def test_the_defaults_are_the_structs_own():
    # Given the rows of the backstepping settings, whose defaults are the struct's initialisers
    config = gt.BacksteppingConfig()
    values = config.by_key()
    for row in gt.BacksteppingConfig.schema():
        if row["kind"] in ("number", "integer"):
            # Then each default, as the table writes it, reads back to the struct's value
            assert float(row["default"]) == values[row["key"]], row["key"]
    assert values["c"] == math.pi / 9
    assert values["turn_rate.tail_budget"] == config.turn_rate.tail_budget == 0.6


def test_a_setting_outside_its_range_is_refused_by_the_law_with_its_key(model):
    config = gt.BacksteppingConfig()
    config.glide_path.max_ratio = 1.0
    with pytest.raises(ValueError, match=r"glide_path\.max_ratio: expected a number in \(0, 1\), got 1"):
        gt.BacksteppingController(model, config)
    sensors = gt.load_sensor_config("default")
    assert sensors.camera.intrinsics.width == 640 and sensors.noise_free().camera.position_sigma0 == 0.0
    assert gt.CameraParams().intrinsics.horizontal_fov() > gt.PinholeIntrinsics().vertical_fov() > 0.0
    assert gt.ImuParams().rate == 50.0 and gt.PressureParams().depth_sigma == 0.002
    assert gt.ModelEkfParams().substeps == 2 and gt.EstimatorParams().ekf.substeps == 2
    assert gt.IntegralGains().active() is False and gt.CurrentObserverGains().active() is False
    assert gt.GlidePathGains().active() is False
