# SPDX-License-Identifier: BSD-3-Clause
# study() runs every kind of study file the CLI's `glidetrack study` runs - the experiment
# study of Sec. 5 and the error budget of its loop as well as the simulation study - with the
# numbers, files, seeds and errors of the CLI.
import json

import pytest

import glidetrack as gt


def assert_same_numbers(py, cli, where="", tol=1e-12):
    """py (what study() returns) holds what the CLI's JSON file holds: the same keys in the same
    order, the same strings, counts and flags, every number to tol (relative above 1), None
    where the file has null."""
    if isinstance(cli, dict):
        assert isinstance(py, dict) and list(py) == list(cli), where
        for k in cli:
            assert_same_numbers(py[k], cli[k], f"{where}.{k}", tol)
    elif isinstance(cli, list):
        assert isinstance(py, list) and len(py) == len(cli), where
        for i, (a, b) in enumerate(zip(py, cli)):
            assert_same_numbers(a, b, f"{where}[{i}]", tol)
    elif isinstance(cli, bool) or cli is None or isinstance(cli, str):
        assert py is cli or py == cli and type(py) is type(cli), where
    else:
        assert isinstance(py, (int, float)) and not isinstance(py, bool), where
        assert abs(py - cli) <= tol * max(1.0, abs(cli)), (where, py, cli)


@pytest.fixture(scope="module")
def cli_experiment(run_cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("experiment")
    run_cli("study", "paper_experiment", "--out", out, "--no-plots", "--quiet", "--threads", 2)
    return out


def test_the_experiment_study_agrees_with_the_cli(cli_experiment, tmp_path):
    cli = json.loads((cli_experiment / "rms.json").read_text())
    py = gt.study("paper_experiment", out=str(tmp_path), threads=2)
    assert_same_numbers(py, cli)
    assert list(py) == ["eq21", "eq22"] and list(py["eq21"]) == ["proposed", "baseline", "pid", "recommended"]
    for traj in py.values():
        for row in traj.values():
            assert row["trials"] == row["completed"] == 10 and row["euler_limit_trials"] == 0
            assert 0.0 < row["e_rho"]["mean"] < 5.0 and row["e_rho"]["std"] > 0.0  # the trials differ by their noise
    # With out, the files of `glidetrack study --no-plots`, byte for byte.
    assert (tmp_path / "rms.json").read_bytes() == (cli_experiment / "rms.json").read_bytes()
    assert (tmp_path / "table.md").read_text() == (cli_experiment / "table.md").read_text()
    trial_log = "eq22/pid/trial_9/log.csv"
    assert (tmp_path / trial_log).read_bytes() == (cli_experiment / trial_log).read_bytes()


def short_experiment(dir, trials=2, duration=60.0):
    """paper_experiment.yaml with fewer and shorter trials, its files named by absolute path."""
    config = gt.data_dir() + "/config/"
    text = open(config + "studies/paper_experiment.yaml").read().replace("../", config)
    text = text.replace("trials: 10\n", f"trials: {trials}\n").replace("duration: 420.0", f"duration: {duration}")
    assert f"trials: {trials}\n" in text and f"duration: {duration}" in text
    path = dir / "experiment.yaml"
    path.write_text(text)
    return path


SHORT_BUDGET = """kind: error_budget
name: "Short error budget"
experiment: {experiment}
trajectories:
  eq21: {{type: eq21}}
  linear: {{type: linear_glide}}
rows:
  - name: "true state, Table 1 plant"
    feedback: truth
    plant: nominal
    current: false
  - name: "+ estimator, noise-free sensors"
    feedback: estimate
    plant: perturbed
    current: true
    sensor_noise: []
  - name: "everything"
    feedback: estimate
    plant: perturbed
    current: true
    sensor_noise: [camera, imu, pressure]
    compare_to: "true state, Table 1 plant"
    sensitivity: true
  - name: "everything, the paper's estimator and sideslip yaw channel"
    feedback: estimate
    plant: perturbed
    current: true
    sensor_noise: [camera, imu, pressure]
    estimator: {config}sensors/estimator.yaml
    controllers: {{proposed: proposed_sideslip, baseline: baseline_sideslip}}
"""


def test_an_error_budget_agrees_with_the_cli(run_cli, tmp_path):
    experiment = short_experiment(tmp_path)
    budget = tmp_path / "budget.yaml"
    budget.write_text(SHORT_BUDGET.format(experiment=experiment, config=gt.data_dir() + "/config/"))
    run_cli("study", budget, "--out", tmp_path / "cli", "--no-plots", "--quiet", "--threads", 2)
    cli = json.loads((tmp_path / "cli" / "budget.json").read_text())
    py = gt.study(str(budget), out=str(tmp_path / "py"), threads=2)
    assert_same_numbers(py, cli)
    assert (tmp_path / "py" / "budget.json").read_bytes() == (tmp_path / "cli" / "budget.json").read_bytes()
    assert (tmp_path / "py" / "table.md").read_text() == (tmp_path / "cli" / "table.md").read_text()
    assert py["trials"] == 2 and py["trajectories"] == ["eq21", "linear"]
    assert [r["name"] for r in py["rows"]][-1] == "everything, the paper's estimator and sideslip yaw channel"
    full = py["rows"][2]["results"]
    assert len(full["eq21"]["proposed"]["command_sensitivity"]) == 3  # rows m0, rp1, delta
    assert py["rows"][3]["results"]["eq21"]["proposed"]["preset"] == "proposed_sideslip"
    # The row with every cause of error is the experiment study itself on the trajectories the
    # two share in the same order (eq21 first), trial by trial and seed by seed.
    exp = gt.study(str(experiment), threads=2)
    for ctl in ("proposed", "baseline", "pid"):
        for m in ("e_rho", "e_z"):
            assert full["eq21"][ctl][m]["mean"] == exp["eq21"][ctl][m]["mean"], (ctl, m)
    # A truth-fed row uses no sensor: its errors differ from the estimate-fed rows'.
    assert py["rows"][0]["results"]["eq21"]["pid"]["e_rho"]["mean"] != full["eq21"]["pid"]["e_rho"]["mean"]


def test_a_seed_replaces_the_files_as_the_cli_option_does(run_cli, tmp_path):
    experiment = short_experiment(tmp_path, trials=2, duration=30.0)
    run_cli("study", experiment, "--out", tmp_path / "cli", "--no-plots", "--quiet", "--seed", 7)
    cli = json.loads((tmp_path / "cli" / "rms.json").read_text())
    seeded = gt.study(str(experiment), seed=7, threads=1)
    assert_same_numbers(seeded, cli)
    assert json.loads((tmp_path / "cli" / "run.json").read_text())["seed"] == 7
    default = gt.study(str(experiment))
    assert default["eq21"]["proposed"]["e_rho"]["mean"] != seeded["eq21"]["proposed"]["e_rho"]["mean"]
    assert gt.study(str(experiment), seed=2021) == default  # the file's seed
    # A simulation study draws no random numbers: a seed is refused, as --seed is.
    with pytest.raises(ValueError, match="draws no random numbers") as e:
        gt.study("paper_simulation", seed=7)
    r = run_cli("study", "paper_simulation", "--out", tmp_path / "sim", "--quiet", "--seed", 7, check=False)
    assert r.returncode == 2 and r.stderr.strip() == f"error: --seed: {e.value}"


def test_every_kind_is_run_and_another_kind_is_refused_as_by_the_cli(run_cli, tmp_path):
    assert gt.study_kinds() == ["simulation", "experiment", "error_budget"]
    f = tmp_path / "bad.yaml"
    f.write_text("# a study\nkind: experiments\nname: bad\n")
    with pytest.raises(gt.ConfigError) as e:
        gt.study(str(f))
    assert (e.value.file, e.value.line, e.value.key_path) == (str(f), 2, "kind")
    assert "expected one of simulation, experiment, error_budget, got 'experiments'" in str(e.value)
    cli = run_cli("study", f, "--out", tmp_path / "out", "--no-plots", "--quiet", check=False)
    assert cli.returncode == 2 and cli.stderr.strip() == f"error: {e.value}"


def test_a_bad_experiment_or_budget_raises_the_message_of_the_cli(run_cli, tmp_path):
    experiment = short_experiment(tmp_path)
    bad = tmp_path / "bad_experiment.yaml"
    lines = experiment.read_text().splitlines(keepends=True)
    line = next(i for i, s in enumerate(lines) if s.startswith("trials:")) + 1
    lines[line - 1] = "trials: 0\n"
    bad.write_text("".join(lines))
    budget = tmp_path / "bad_budget.yaml"
    budget.write_text(SHORT_BUDGET.format(experiment=experiment, config=gt.data_dir() + "/config/")
                      .replace("feedback: truth", "feedback: truht", 1))
    for f, key, at in ((bad, "trials", line), (budget, "rows[0].feedback", 9)):
        with pytest.raises(gt.ConfigError) as e:
            gt.study(str(f))
        assert (e.value.file, e.value.line, e.value.key_path) == (str(f), at, key)
        cli = run_cli("study", f, "--out", tmp_path / "out", "--no-plots", "--quiet", check=False)
        assert cli.returncode == 2 and cli.stderr.strip() == f"error: {e.value}"
