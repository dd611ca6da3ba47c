#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plots anything glidetrack logged (`glidetrack plot PATH` runs this script).

PATH is a log or a directory a command wrote; what it holds decides the figure:

  a study directory (`study`, kind simulation)   one figure per trajectory, as Figs. 4-5
                                                 (scripts/plot_study.py)
  an experiment study directory (kind experiment) one figure per trajectory and a velocity
                                                 figure, as Figs. 8, 9, 11 (plot_experiment.py)
  an identify directory                          convergence and one overlay per log
                                                 (plot_identification.py)
  a benchmark directory (`benchmark`,            ratio CDFs and the worst cases' paths
    `benchmark-merge`)                           (plot_benchmark.py)
  a mission directory (`mission`) or one law's   plan view, depth, cross-track error and inputs
    log.csv in it                                of every law (plot_mission.py)
  a tracking log (a study run's log.csv,         errors, path and inputs of that run
    a run-robot directory or its log.csv)
  a run-robot directory or log with the          the above, and the estimate against the
    simulated robot's plant.csv (beside the log,   true state (plot_robot.py): truth.png
    or --truth PATH)
  an experiment trial log (trial_<k>/log.csv)    the same, and the velocity observer
  an open-loop log (a simulate directory or      states and inputs (plot_simulate.py)
    its log.csv), sim-robot's plant.csv          (the true state, in closed loop with the
                                                 runtime that commanded it)

Angles are in degrees, r_p1 in mm and m0 in g (cm and kg for a vehicle whose actuators reach
10 cm and 100 g, as the run's run.json records them); inputs are drawn commanded (dashed)
against achieved (solid), the steering input being the tail angle delta or, for a glider that
turns by rolling its movable mass, its roll gamma. Figures go next to what they plot, or into
--out DIR, in --format png (default), pdf or svg; each file written is printed. Examples,
after the runs of the README:

    glidetrack plot out/paper_simulation                        # Figs. 4-5 of the study
    glidetrack plot out/paper_simulation --trajectories linear --format pdf
    glidetrack plot out/paper_simulation/sawtooth/pid/log.csv   # one run of the study
    glidetrack plot out/paper_experiment --trial 1              # Figs. 8, 9, 11
    glidetrack plot out/straight_glide                          # a simulate run
    glidetrack plot out/seawing_spiral --show-limits            # Seawing, with its actuator ranges
    glidetrack plot out/identify --out out/figures
    glidetrack plot out/bench_test --format pdf                 # a tracking benchmark
    glidetrack plot out/seawing_square                          # a mission, every law
    glidetrack plot out/robot --truth out/sim                   # a robot run against sim-robot's truth

Exit status: 0 figures written; 1 a log cannot be read or lacks columns; 2 bad input (no
such path, nothing to plot, an unknown trajectory or trial).
"""
import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import BASE_COLUMNS, EXPERIMENT_COLUMNS, LOG_COLUMNS, LogError, controller_style  # noqa: E402


class BadInput(Exception):
    """Nothing that can be plotted at the given path."""


def _header(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.readline().strip().lstrip("\ufeff").split(",")


def log_kind(path):
    """'trial', 'tracking', 'mission' or 'open_loop' for a CSV log, from its columns."""
    header = set(_header(path))
    from plot_mission import MISSION_COLUMNS
    if all(c in header for c in MISSION_COLUMNS):
        return "mission"
    if all(c in header for c in EXPERIMENT_COLUMNS):
        return "trial"
    if all(c in header for c in LOG_COLUMNS):
        return "tracking"
    if all(c in header for c in BASE_COLUMNS):
        return "open_loop"
    raise BadInput("%s: not a glidetrack log (it lacks the columns t, x, ..., m0_cmd, rp1_cmd)" % path)


def _run_json(directory):
    path = os.path.join(directory, "run.json")
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def _has_logs(directory, pattern):
    for traj in sorted(os.listdir(directory)):
        tdir = os.path.join(directory, traj)
        if not os.path.isdir(tdir):
            continue
        for ctrl in sorted(os.listdir(tdir)):
            cdir = os.path.join(tdir, ctrl)
            if pattern == "study" and os.path.isfile(os.path.join(cdir, "log.csv")):
                return True
            if pattern == "experiment" and os.path.isdir(cdir) and any(
                    re.fullmatch(r"trial_\d+", t) and os.path.isfile(os.path.join(cdir, t, "log.csv"))
                    for t in os.listdir(cdir)):
                return True
    return False


def classify(path):
    """(kind, the file or directory to plot) for PATH."""
    if os.path.isfile(path):
        return log_kind(path), path
    if not os.path.isdir(path):
        if os.path.exists(path):
            raise BadInput("%s: expected a log file or a directory, got a special file (a pipe, a device or a socket)"
                           % path)
        raise BadInput("%s: no such file or directory" % path)
    info = _run_json(path)
    if info.get("command") == "identify" or os.path.isfile(os.path.join(path, "convergence.csv")):
        return "identify", path
    if os.path.isfile(os.path.join(path, "cases.csv")) and (
            info.get("command") in ("benchmark", "benchmark-merge") or os.path.isfile(os.path.join(path, "summary.md"))):
        return "benchmark", path
    if info.get("command") == "mission":
        return "mission", path
    if os.path.isfile(os.path.join(path, "shard.json")):
        raise BadInput("%s: one shard of a benchmark; merge the shards first (glidetrack benchmark-merge)" % path)
    if info.get("kind") == "experiment" or _has_logs(path, "experiment"):
        return "experiment", path
    if info.get("kind") == "simulation" or _has_logs(path, "study"):
        return "study", path
    for name in ("log.csv", "plant.csv"):
        log = os.path.join(path, name)
        if os.path.isfile(log):
            return log_kind(log), log
    raise BadInput("%s: nothing to plot (no log.csv, plant.csv, study, identify or benchmark output)" % path)


def _run_name(log_path):
    """(controller, title) of a single log, from where it lies: .../<traj>/<ctrl>/log.csv,
    .../<traj>/<ctrl>/trial_<k>/log.csv, or a run-robot directory's run.json."""
    d = os.path.dirname(os.path.abspath(log_path))
    parts = d.split(os.sep)
    info = _run_json(d)
    if info.get("command") == "run-robot":
        ctrl = info.get("controller", "proposed")
        return ctrl, "run-robot: %s, reference %s (the estimated state, as logged)" % (
            controller_style(ctrl)[0], info.get("reference", "?"))
    if re.fullmatch(r"trial_\d+", parts[-1]) and len(parts) >= 3:
        return parts[-2], "trajectory: %s, %s, %s" % (parts[-3], controller_style(parts[-2])[0], parts[-1])
    if len(parts) >= 2:
        return parts[-1], "trajectory: %s, %s" % (parts[-2], controller_style(parts[-1])[0])
    return "run", os.path.basename(log_path)


def truth_log(args, target):
    """sim-robot's plant.csv to set a robot run's log against: --truth (the file, or a directory
    holding it), else plant.csv beside the log; None if there is none."""
    if args.truth:
        path = os.path.join(args.truth, "plant.csv") if os.path.isdir(args.truth) else args.truth
        if not os.path.isfile(path):
            raise BadInput("--truth %s: no such file (expected sim-robot's plant.csv, or a directory holding it)"
                           % args.truth)
        return path
    beside = os.path.join(os.path.dirname(os.path.abspath(target)), "plant.csv")
    return beside if os.path.isfile(beside) else None


def plot_path(args):
    kind, target = classify(args.path)
    fmt = args.format
    robot_run = kind == "tracking" and _run_json(os.path.dirname(os.path.abspath(target))).get("command") == "run-robot"
    if args.truth and not robot_run:
        raise BadInput("--truth: %s is not a run-robot log; only a robot run is set against sim-robot's plant.csv"
                       % args.path)
    if kind == "mission":
        import plot_mission
        if os.path.isdir(target):
            print(plot_mission.plot_directory(target, fmt, args.out))
            return 0
        out_dir = args.out or os.path.dirname(target) or "."
        os.makedirs(out_dir, exist_ok=True)
        law = os.path.basename(os.path.dirname(os.path.abspath(target)))
        out = os.path.join(out_dir, os.path.splitext(os.path.basename(target))[0] + "." + fmt)
        print(plot_mission.plot_mission({law: target}, out, title="mission log: %s" % law))
        return 0
    if kind in ("study", "experiment", "identify", "benchmark"):
        argv = [target, "--format", fmt]
        if args.out:
            argv += ["--out", args.out]
        if kind == "study":
            import plot_study
            if args.trajectories:
                argv += ["--trajectories", args.trajectories]
            if args.controllers:
                argv += ["--controllers", args.controllers]
            if args.show_limits:
                argv.append("--show-limits")
            return plot_study.main(argv)
        if kind == "experiment":
            import plot_experiment
            if args.trajectories:
                argv += ["--trajectories", args.trajectories]
            argv += ["--trial", str(args.trial)]
            return plot_experiment.main(argv)
        if kind == "benchmark":
            import plot_benchmark
            return plot_benchmark.main(argv)
        import plot_identification
        return plot_identification.main(argv)

    out_dir = args.out or os.path.dirname(target) or "."
    os.makedirs(out_dir, exist_ok=True)
    stem = os.path.splitext(os.path.basename(target))[0]
    out = os.path.join(out_dir, stem + "." + fmt)
    if kind == "open_loop":
        import plot_simulate
        info = _run_json(os.path.dirname(os.path.abspath(target)))
        if info.get("command"):
            title = "%s: %s" % (info["command"], os.path.basename(info.get("scenario", target)))
        elif os.path.basename(target) == "plant.csv":
            # sim-robot writes no run.json: its plant log is the robot's true state, flown in
            # closed loop by whatever runtime commanded it.
            title = "sim-robot: the simulated robot's true state (closed loop, commanded by its client)"
        else:
            title = "open loop: %s" % os.path.basename(target)
        print(plot_simulate.plot_simulate(target, out, title=title, show_limits=args.show_limits))
        return 0
    import plot_study
    ctrl, title = _run_name(target)
    print(plot_study.plot_trajectory({ctrl: target}, out, title=title, show_limits=args.show_limits))
    plant = truth_log(args, target) if robot_run else None
    if plant is not None:
        import plot_robot
        try:
            print(plot_robot.plot_robot(target, plant, os.path.join(out_dir, "truth." + fmt)))
        except plot_robot.MismatchError as e:
            raise BadInput("%s against %s: %s" % (target, plant, e))
    if kind == "trial":
        import plot_experiment
        from plot_common import read_log
        log = read_log(target, required=EXPERIMENT_COLUMNS)
        print(plot_experiment.plot_velocity(log, os.path.join(out_dir, stem + "_velocity." + fmt),
                                            title=title + ": velocity observer"))
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="glidetrack plot", description=__doc__.split("\n\n")[0],
                                     epilog=__doc__[__doc__.index("Examples"):],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("path", help="a log (CSV) or a directory written by a glidetrack command")
    parser.add_argument("--format", choices=("png", "pdf", "svg"), default="png", help="figure format (default: png)")
    parser.add_argument("--out", help="directory for the figures (default: next to what is plotted)")
    parser.add_argument("--trajectories", help="studies: comma-separated subset of trajectories (default: all)")
    parser.add_argument("--controllers",
                        help="simulation studies: controllers to overlay, or 'all' (default: proposed,baseline,pid)")
    parser.add_argument("--trial", type=int, default=0, help="experiment studies: the trial drawn (default: 0)")
    parser.add_argument("--show-limits", action="store_true",
                        help="draw the actuator ranges the run's run.json records on the inputs")
    parser.add_argument("--truth", help="robot runs: sim-robot's plant.csv (or its directory) to draw the estimate "
                                        "against (default: a plant.csv beside the log)")
    args = parser.parse_args(argv)
    try:
        return plot_path(args)
    except BadInput as e:
        print("plot: %s" % e, file=sys.stderr)
        return 2
    except LogError as e:
        print("plot: %s" % e, file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001 -- a figure that cannot be drawn is a failed plot, never a traceback
        print("plot: %s: cannot draw the figures: %s: %s" % (args.path, type(e).__name__, e), file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
