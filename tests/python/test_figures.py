# SPDX-License-Identifier: BSD-3-Clause
"""The figure scripts (scripts/plot*.py) draw any vehicle's logs at its own scale: the inputs it
has (a tail, or the roll of a movable mass, or neither), in units that suit its actuators, with
the ranges its run recorded in run.json."""
import json
import os
import pathlib
import stat
import subprocess
import sys

import numpy as np
import pytest

SCRIPTS = pathlib.Path(__file__).resolve().parents[2] / "scripts"
sys.path.insert(0, str(SCRIPTS))

import plot_common  # noqa: E402
import plot_simulate  # noqa: E402
import plot_study  # noqa: E402

DEG = 180.0 / np.pi


def input_axes(fig, letters):
    """The input panels of a figure, by the letters of their titles, e.g. 'ghi'."""
    axes = {}
    for ax in fig.axes:
        title = ax.get_title()
        if len(title) > 3 and title[0] == "(" and title[1] in letters and title[2] == ")":
            axes[title[1]] = ax
    return [axes[c] for c in letters]


def dotted_levels(ax):
    """The y values of the horizontal dotted lines (--show-limits) of an axes."""
    return sorted(float(line.get_ydata()[0]) for line in ax.get_lines()
                  if line.get_linestyle() == ":" and len(set(np.asarray(line.get_ydata(), dtype=float))) == 1)


def test_a_seawing_simulate_log_plots_its_roll_with_seawings_ranges(run_cli, tmp_path):
    # Given Seawing's spiral: the movable mass rolled 45 deg, no tail
    out = tmp_path / "spiral"
    run_cli("simulate", "seawing_spiral", "--out", out, "--quiet")
    header = (out / "log.csv").read_text().split("\n", 1)[0].split(",")
    assert "gamma_cmd" in header and "delta" not in header
    # Then run.json records its actuators in SI units
    actuators = json.loads((out / "run.json").read_text())["actuators"]
    assert list(actuators) == ["m0", "rp1", "gamma"]
    assert (actuators["m0"]["min"], actuators["m0"]["max"], actuators["m0"]["unit"]) == (-0.5, 0.5, "kg")
    assert (actuators["rp1"]["min"], actuators["rp1"]["max"]) == (-0.05, 0.05)
    assert actuators["gamma"]["max"] == pytest.approx(np.pi / 2)

    # When `glidetrack plot` draws it, then it writes the figure
    r = run_cli("plot", out, "--show-limits")
    assert r.stdout.strip().endswith("log.png")
    png = (out / "log.png").read_bytes()
    assert png[:4] == b"\x89PNG" and len(png) > 20000

    # and its inputs are r_p1 in mm, m0 in kg and the roll gamma in degrees, each with Seawing's range
    fig = plot_simulate.figure_simulate(str(out / "log.csv"), show_limits=True)
    try:
        rp1, m0, gamma = input_axes(fig, "ghi")
        assert all("tail" not in ax.get_title() for ax in fig.axes)
        assert gamma.get_title() == r"(i) roll of the movable mass $\gamma$"
        assert [ax.get_ylabel() for ax in (rp1, m0, gamma)] == ["mm", "kg", "deg"]
        assert dotted_levels(rp1) == pytest.approx([-50.0, 50.0])
        assert dotted_levels(m0) == pytest.approx([-0.5, 0.5])
        assert dotted_levels(gamma) == pytest.approx([-90.0, 90.0])
        for ax, (lo, hi) in ((rp1, (-50, 50)), (m0, (-0.5, 0.5)), (gamma, (-90, 90))):
            y0, y1 = ax.get_ylim()
            assert y0 <= lo and y1 >= hi
        # the achieved roll ends at the commanded 45 deg, the buoyancy at 0.3 kg
        assert gamma.get_lines()[0].get_ydata()[-1] == pytest.approx(45.0, abs=1e-6)
        assert m0.get_lines()[0].get_ydata()[-1] == pytest.approx(0.3)
    finally:
        plot_common.plt.close(fig)


def test_the_miniglider_keeps_its_tail_grams_and_millimetres(run_cli, tmp_path):
    run_cli("simulate", "straight_glide", "--out", tmp_path, "--quiet")
    fig = plot_simulate.figure_simulate(str(tmp_path / "log.csv"), show_limits=True)
    try:
        rp1, m0, delta = input_axes(fig, "ghi")
        assert delta.get_title() == r"(i) tail angle $\delta$"
        assert [ax.get_ylabel() for ax in (rp1, m0, delta)] == ["mm", "g", "deg"]
        assert dotted_levels(rp1) == pytest.approx([-55.5, 44.5])  # Sec. 4.1
        assert dotted_levels(m0) == pytest.approx([-27.9, 22.5])
        assert dotted_levels(delta) == pytest.approx([-1.92 * DEG, 1.92 * DEG])
    finally:
        plot_common.plt.close(fig)


def test_a_log_without_a_steering_input_or_a_record_plots_by_its_values(run_cli, tmp_path):
    # Given a log of a vehicle without a steering actuator (Seawing's, its roll columns taken
    # away) and no run.json beside it
    run_cli("simulate", "seawing_spiral", "--out", tmp_path / "run", "--quiet")
    log = plot_common.read_log(str(tmp_path / "run" / "log.csv"), required=plot_common.BASE_COLUMNS)
    keep = [c for c in log if c not in ("gamma", "gamma_cmd")]
    (tmp_path / "bare").mkdir()
    bare = tmp_path / "bare" / "log.csv"
    np.savetxt(bare, np.column_stack([log[c] for c in keep]), delimiter=",", header=",".join(keep), comments="")
    # When plotted, then it has two input panels, m0 in kg from its 0.3 kg, and no ranges to draw
    r = subprocess.run([sys.executable, str(SCRIPTS / "plot.py"), str(bare), "--show-limits"], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    assert "no run.json records the range of rp1, m0" in r.stderr
    assert (tmp_path / "bare" / "log.png").stat().st_size > 20000
    fig = plot_simulate.figure_simulate(str(bare), show_limits=True)
    try:
        rp1, m0 = input_axes(fig, "gh")
        assert not [ax for ax in fig.axes if ax.get_title().startswith("(i)")]
        assert [ax.get_ylabel() for ax in (rp1, m0)] == ["mm", "kg"]
        assert dotted_levels(rp1) == [] and dotted_levels(m0) == []
    finally:
        plot_common.plt.close(fig)


def test_units_follow_the_actuator_range():
    unit = plot_common.input_unit
    assert unit("m0", (-0.0279, 0.0225)) == ("g", 1e3)     # the Miniglider
    assert unit("m0", (-0.5, 0.5)) == ("kg", 1.0)          # Seawing
    assert unit("rp1", (-0.0555, 0.0445)) == ("mm", 1e3)
    assert unit("rp1", (-0.05, 0.05)) == ("mm", 1e3)
    assert unit("rp1", (-0.1, 0.1)) == ("cm", 1e2)         # ROGUE
    assert unit("gamma", (-np.pi / 2, np.pi / 2)) == ("deg", DEG)
    # without a range, the values decide
    assert unit("m0", None, [0.0, 0.3]) == ("kg", 1.0)
    assert unit("m0", None, [0.0, 0.02]) == ("g", 1e3)


def test_a_seawing_study_draws_its_commands_within_seawings_ranges(cli, source_dir, tmp_path):
    # Given Seawing's study, shortened, run with a Python that keeps the run.json its figure
    # script finds
    study = (source_dir / "config" / "studies" / "seawing_simulation.yaml").read_text()
    study = study.replace("duration: 1000.0", "duration: 300.0").replace("../", str(source_dir / "config") + "/")
    (tmp_path / "seawing.yaml").write_text(study)
    python = tmp_path / "python"
    python.write_text('#!/bin/sh\ncp "$2/run.json" "$2/seen_by_the_figures.json"\nexec /usr/bin/python3 "$@"\n')
    python.chmod(python.stat().st_mode | stat.S_IXUSR)
    out = tmp_path / "out"
    r = subprocess.run([cli, "study", str(tmp_path / "seawing.yaml"), "--out", str(out), "--quiet", "--threads", "2"],
                       capture_output=True, text=True, env=dict(os.environ, GLIDETRACK_PYTHON=str(python)))
    assert r.returncode == 0, r.stderr
    # Then the figure script read Seawing's actuators, and the final record says the figures were written
    seen = json.loads((out / "seen_by_the_figures.json").read_text())
    assert (seen["actuators"]["m0"]["min"], seen["actuators"]["m0"]["max"]) == (-0.5, 0.5)
    assert list(seen["actuators"]) == ["m0", "rp1", "gamma"] and seen["plots"] == "drawing"
    assert json.loads((out / "run.json").read_text())["plots"] == "written"
    for traj in ("dive", "yoyo", "helix"):
        assert (out / (traj + ".png")).stat().st_size > 20000

    # and each input is drawn in its unit, its range dotted, its axis within a tenth of the range beyond it
    runs = plot_study.find_trajectories(str(out))["helix"]
    assert sorted(runs) == ["baseline", "pid", "proposed", "recommended"]
    fig = plot_study.figure_trajectory(runs, show_limits=True)
    try:
        rp1, m0, gamma = input_axes(fig, "fgh")
        assert gamma.get_title() == r"(h) roll of the movable mass $\gamma$"
        assert [ax.get_ylabel() for ax in (rp1, m0, gamma)] == ["mm", "kg", "deg"]
        for ax, (lo, hi) in ((rp1, (-50.0, 50.0)), (m0, (-0.5, 0.5)), (gamma, (-90.0, 90.0))):
            assert dotted_levels(ax) == pytest.approx([lo, hi])
            y0, y1 = ax.get_ylim()
            span = hi - lo
            assert lo - 0.11 * span <= y0 <= lo and hi <= y1 <= hi + 0.11 * span
    finally:
        plot_common.plt.close(fig)
    # and a run.json of another vehicle's run, with other inputs, is not taken for this one's
    fig = plot_study.figure_trajectory(runs, show_limits=True,
                                       actuators={"m0": (-0.0279, 0.0225), "rp1": (-0.0555, 0.0445),
                                                  "delta": (-1.92, 1.92)})
    try:
        assert [dotted_levels(ax) for ax in input_axes(fig, "fgh")] == [[], [], []]
    finally:
        plot_common.plt.close(fig)
