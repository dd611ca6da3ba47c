# SPDX-License-Identifier: BSD-3-Clause
# The rest of the module's surface, and a check that every public name of the module is used
# by some test.
import math
import pathlib
import re

import numpy as np
import pytest

import glidetrack as gt

TESTS = pathlib.Path(__file__).resolve().parent


def test_every_public_name_of_the_module_is_used_by_a_test():
    text = "\n".join(p.read_text() for p in TESTS.glob("test_*.py"))
    used = set(re.findall(r"\bgt\.(\w+)", text))
    public = {n for n in dir(gt) if not n.startswith("_")} - {"annotations"}
    modules = {n for n in public if type(getattr(gt, n)).__name__ == "module"}
    assert not sorted(public - modules - used), "names no test uses"


def test_configs_resolve_by_name_or_path(tmp_path):
    p = gt.resolve_config("paper_simulation", "studies")
    assert p == gt.data_dir() + "/config/studies/paper_simulation.yaml"
    assert gt.resolve_config(p, "anything") == p
    # The command line's messages, word for word (the library resolves for both).
    with pytest.raises(FileNotFoundError, match="did you mean 'paper_simulation'\\? \\(shipped: .*paper_simulation"):
        gt.resolve_config("paper_simulatio", "studies")
    with pytest.raises(FileNotFoundError, match="^no such file: '"):
        gt.resolve_config(str(tmp_path / "none.yaml"), "studies")
    with pytest.raises(FileNotFoundError, match="^expected a file, got '.*', which is a directory$"):
        gt.resolve_config(str(tmp_path), "studies")


def test_value_types_compare_and_copy():
    assert gt.Input(0.01, 0.02, 0.1) == gt.Input(0.01, 0.02, 0.1) and gt.Input() != gt.Input(1.0)
    assert "m0=0.01" in repr(gt.Input(0.01))
    p = gt.VehicleParams()
    p.hydro = gt.HydroCoefficients()
    p.actuator_map = gt.ActuatorMap()
    with pytest.raises(ValueError):
        p.validate()  # all zero: no mass
    limits = gt.ActuatorLimits()
    limits.validate()
    limits.m0 = gt.ChannelLimits(0.1, -0.1, 1.0)
    with pytest.raises(ValueError):
        limits.validate()
    lin = gt.LinearGlide([1.0, 2.0, 3.0], [0.1, 0.0, 0.0], -0.2, name="mine")
    assert np.array_equal(lin.p0, [1.0, 2.0, 3.0]) and lin.velocity[0] == 0.1 and lin.theta == -0.2
    saw = gt.named_reference("sawtooth")
    assert isinstance(saw, gt.SinusoidalReference) and saw.axes[0].rate == pytest.approx(0.03)
    assert "ReferenceSample" in repr(saw.sample(0.0))


def test_an_adaptive_run_agrees_with_rk4(model):
    g = gt.solve_steady_glide(model, 0.02, 0.02)
    inputs = np.array([[0.0, 0.02, 0.02, 0.0], [20.0, 0.02, 0.01, 0.2]])
    rk4 = gt.simulate(model, inputs, gt.SimulationSettings(duration=60.0, dt=0.01, control_period=0.1), g.state(),
                      g.input())
    s = gt.SimulationSettings(duration=60.0, dt=0.01, control_period=0.1, integrator=gt.IntegratorKind.DOPRI5)
    s.tolerances = gt.Dopri5Tolerances()
    s.tolerances.abs = s.tolerances.rel = 1e-10
    dp = gt.simulate(model, inputs, s, g.state(), g.input())
    assert dp.completed and dp.euler_limit_samples == 0 and dp.t_euler_limit == -1.0
    assert np.max(np.abs(dp["x"] - rk4["x"])) < 1e-5 and np.max(np.abs(dp["psi"] - rk4["psi"])) < 1e-6
    drift = gt.SimulationSettings(duration=60.0, dt=0.01, control_period=0.1)
    drift.current_I = np.array([0.0, 0.05, 0.0])
    moved = gt.simulate(model, inputs, drift, g.state(), g.input())
    # v_B is relative to the water, so in a uniform current the motion through the water is
    # the same and the water carries the glider 0.05 m/s * 60 s = 3 m sideways.
    assert np.allclose(moved["y"] - rk4["y"], 0.05 * moved["t"], atol=1e-9)
    assert np.allclose(moved["x"], rk4["x"], atol=1e-9) and np.allclose(moved["v1"], rk4["v1"], rtol=0, atol=1e-12)


def test_results_are_of_their_types(model):
    g = gt.solve_steady_glide(model, 0.02, 0.02)
    assert isinstance(g, gt.SteadyGlide) and isinstance(model.input_affine(g.state()), gt.InputAffineAccel)
    assert isinstance(gt.tracking_errors(g.state(), np.zeros(4)), gt.TrackingErrors)
    st = gt.load_study("paper_simulation")
    assert isinstance(st, gt.Study) and isinstance(gt.load_scenario("straight_glide"), gt.Scenario)
    settings = st.run
    settings.sim.duration = 1.0
    run = gt.run_tracking(st.plant, st.controller("pid"), st.trajectories["linear"], settings)
    assert isinstance(run, gt.Run) and isinstance(run.metrics, gt.TrackingMetrics) and run.metrics.samples == 101


def test_files_say_what_they_are():
    sc = gt.load_scenario("straight_glide")
    assert sc.file.endswith("straight_glide.yaml") and sc.vehicle_file.endswith("miniglider.yaml")
    assert "Steady" in sc.description and sc.vehicle.m1 == gt.miniglider_params().m1
    st = gt.load_study("paper_simulation")
    assert st.file.endswith("paper_simulation.yaml") and st.name.startswith("Simulation study")
    assert "600 s" in st.description
    assert st.run.metric_errors.c == pytest.approx(math.pi / 9) and st.run.u0 == gt.Input()
    cfg = gt.BacksteppingConfig()
    cfg.law = gt.BacksteppingLaw.SIMPLIFIED
    cfg.yaw = gt.YawChannel.FAITHFUL
    cfg.gains = gt.BacksteppingGains()
    cfg.sideslip = gt.SideslipYawGains()
    cfg.limits = gt.ActuatorLimits.paper()
    c = gt.BacksteppingController(st.model, cfg)
    assert c.config.law == gt.BacksteppingLaw.SIMPLIFIED
    assert math.isfinite(c.compute(gt.solve_steady_glide(st.model, 0.02, 0.02).state(),
                                   st.trajectories["linear"].sample(0.0), 0.0).m0)


def test_the_sensor_suite_restarts_from_its_seed():
    suite = gt.SensorSuite(gt.load_sensor_config("default"), gt.load_tank("paper_tank"), seed=9)
    x = gt.solve_steady_glide(gt.GliderModel(), 0.02, 0.02).state(np.array([0.0, 0.0, 0.5]))

    def imu_series():
        out = []
        for k in range(20):
            y = suite.sample(0.1 * k, x)
            out.append(y.imu.euler.copy() if y.imu.valid else None)
        return out
    a = imu_series()
    suite.reset(9)
    b = imu_series()
    assert any(v is not None for v in a)
    assert all((u is None and v is None) or np.array_equal(u, v) for u, v in zip(a, b))
    assert suite.history_clamped >= 0
    ekf = gt.load_estimator_params("estimator_ekf")
    assert ekf.kind == gt.EstimatorKind.MODEL_EKF and gt.EstimatorParams().kind == gt.EstimatorKind.PAPER
    est = gt.Estimator(gt.GliderModel(), ekf)
    est.reset(x)
    assert np.all(np.isfinite(est.update(suite.sample(2.1, x), gt.Input(0.02, 0.02), 0.1).current_I))
    params = gt.EstimatorParams()
    params.kf = gt.TagKalmanParams()
    params.observer = gt.VelocityObserverParams()
    params.tag_timeout = 2.0
    est = gt.Estimator(gt.GliderModel(), params)
    est.reset(x)
    h = est.update(gt.MeasurementBundle(), gt.Input(), 0.1).health
    assert isinstance(h, gt.EstimatorHealth) and isinstance(h.stale, bool)
    assert isinstance(est.estimate, gt.Estimate)
    assert isinstance(gt.DepthSample(), gt.DepthSample) and isinstance(gt.ImuSample(), gt.ImuSample)
    assert isinstance(gt.CameraFrame(), gt.CameraFrame) and isinstance(gt.SensorConfig, type)
    assert isinstance(gt.load_tank("paper_tank"), gt.Tank)


def test_identify_takes_the_swarm_settings_from_the_caller(tmp_path):
    share = gt.data_dir()
    f = tmp_path / "one.yaml"
    f.write_text(f"""vehicle: {share}/config/identification/miniglider_off30.yaml
parameters:
  C_D0: {{min: 0.8, max: 3.6}}
logs:
  - name: glide
    synthetic: {{scenario: {share}/config/identification/glide_pitch_steps.yaml, seed: 7}}
replay: {{initial_state: steady_glide}}
refinement: {{max_iterations: 0}}
""")
    a = gt.identify(str(f), particles=4, max_iterations=2, seed=1, threads=1)
    b = gt.identify(str(f), particles=4, max_iterations=2, seed=1, threads=2)
    assert len(a["history"]) == 3 and a["evaluations"] == 12
    assert a["identified"]["C_D0"] == b["identified"]["C_D0"]  # the threads change nothing
    assert a["stop_reason"] == "iteration budget"


def test_each_kind_of_bad_input_has_its_exception(tmp_path):
    assert issubclass(gt.ConfigError, ValueError) and issubclass(gt.CsvError, gt.ConfigError)
    assert issubclass(gt.DataError, ValueError) and issubclass(gt.LogWriteError, OSError)
    with pytest.raises(gt.LogWriteError, match="/dev/full"):
        gt.write_vehicle(gt.miniglider_params(), "/dev/full")
    share = gt.data_dir()
    run = tmp_path / "run.yaml"
    log = tmp_path / "log.csv"
    run.write_text(f"""vehicle: {share}/config/vehicles/miniglider.yaml
parameters:
  C_D0: {{min: 0.8, max: 3.6}}
logs:
  - {{name: glide, file: log.csv}}
""")
    log.write_text("t,x,y,z,phi,theta,psi,w1,w2,w3,m0,rp1,delta\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0.1,0,0,abc,0,0,0,0,0,0,0,0,0\n")
    with pytest.raises(gt.DataError) as e:  # a flight log that cannot be used, as `identify` exits 2 for
        gt.identify(str(run))
    assert str(e.value) == f"{log}:3: column z: expected a number, got 'abc'"
    log.write_text("t,x,y,z,phi,theta,psi,w1,w2,w3,m0,rp1,delta\n0,0,0,0,0,0,0,0,0,0,0,0,0\n")
    with pytest.raises(gt.DataError, match="at least 3"):
        gt.identify(str(run))
