#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figures of an experiment study in the style of Figs. 8, 9 and 11 of the paper.

An experiment study directory (`glidetrack study config/studies/paper_experiment.yaml
--out DIR`) holds one log per trajectory, controller and trial, and the RMS statistics:

    DIR/<trajectory>/<controller>/trial_<k>/log.csv     controllers: proposed, baseline, pid
    DIR/rms.json                                         mean and std over trials of the RMS errors

For each trajectory this writes
  DIR/<trajectory>.png           (Figs. 8/9) for one trial of every controller:
      (a)     the 3-D path against the reference, depth down, inside the outline of the
              study's tank,
      (b)-(e) e_rho, e_z, e_theta and xi against time,
      (f)-(h) r_p1, m0 and the steering input (the tail angle delta, or the roll gamma of
              the movable mass), commanded (dashed) against achieved (solid),
      (i)     mean over trials of the RMS of e_z, e_rho, e_theta and xi per controller with
              standard-deviation whiskers (rms.json) and the RMS of each trial (dots, from
              the logs);
  DIR/<trajectory>_velocity.png  (Fig. 11) for the same trial of the proposed controller:
      the observer's body velocity rotated to the inertial frame, R(phi^, theta^, psi^) v^_B,
      against the true ground velocity R(phi, theta, psi) v_B + current, x, y and z
      components, with the dead-reckoning intervals (no recent AprilTag fix) shaded.
Angles are plotted in degrees, r_p1 in mm (cm beyond 10 cm), m0 in g (kg beyond 100 g),
velocities in cm/s; logs are SI, rad. The tank and the actuator ranges (which set the inputs'
axes and units) are those the study's run.json records.

    scripts/plot_experiment.py DIR [--trajectories eq21,eq22] [--trial K] [--format png|pdf|svg] [--out DIR]

for example, after `glidetrack study paper_experiment --out out/paper_experiment`:

    /usr/bin/python3 scripts/plot_experiment.py out/paper_experiment --trajectories eq21 --trial 1

`glidetrack plot DIR` runs it for an experiment study directory.

Exit status: 0 written, 1 a log lacks columns or cannot be read, 2 bad input (no such
directory, trajectory or trial). From Python, plot_experiment_trajectory() and
plot_velocity() draw one figure each.
"""
import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import (EXPERIMENT_COLUMNS, RAD_TO_DEG, LogError,  # noqa: E402
                         body_to_inertial, controller_short, controller_style, draw_paths_3d, find_run_record,
                         input_panels, np, ordered_controllers, plt, read_log, record_actuators, record_tank,
                         reference_name, rms, shade_spans)
from plot_study import ERROR_PANELS, draw_input_panel  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

# (rms.json key, log column, bar-panel title, unit, scale from SI to plot units), in the
# order of the paper's panel (i).
STAT_PANELS = (
    ("e_z", "e_z", r"RMS $e_z$", "m", 1.0),
    ("e_rho", "e_rho", r"RMS $e_\rho$", "m", 1.0),
    ("e_theta", "e_theta", r"RMS $e_\theta$", "deg", RAD_TO_DEG),
    ("xi", "xi", r"RMS $\xi$", "deg", RAD_TO_DEG),
)
METRIC_COLUMNS = ("t", "e_z", "e_rho", "e_theta", "xi")
M_S_TO_CM_S = 100.0
_TRIAL_DIR = re.compile(r"^trial_(\d+)$")


def find_experiment(study_dir):
    """trajectory -> controller -> {trial index: log path}, for every
    DIR/<trajectory>/<controller>/trial_<k>/log.csv."""
    found = {}
    for traj in sorted(os.listdir(study_dir)):
        tdir = os.path.join(study_dir, traj)
        if not os.path.isdir(tdir):
            continue
        ctrls = {}
        for ctrl in sorted(os.listdir(tdir)):
            cdir = os.path.join(tdir, ctrl)
            if not os.path.isdir(cdir):
                continue
            trials = {}
            for entry in os.listdir(cdir):
                m = _TRIAL_DIR.match(entry)
                log = os.path.join(cdir, entry, "log.csv")
                if m and os.path.isfile(log):
                    trials[int(m.group(1))] = log
            if trials:
                ctrls[ctrl] = dict(sorted(trials.items()))
        if ctrls:
            found[traj] = ctrls
    return found


def read_rms(study_dir):
    """The parsed DIR/rms.json, or None if there is none."""
    path = os.path.join(study_dir, "rms.json")
    if not os.path.isfile(path):
        return None
    try:
        with open(path) as f:
            return json.load(f)
    except ValueError as e:
        raise LogError("%s: not valid JSON: %s" % (path, e))


def trial_rms(trial_logs):
    """controller -> {metric column: array of the RMS over each trial's rows} (every logged
    row counts, as in the study's statistics)."""
    out = {}
    for ctrl, paths in trial_logs.items():
        per = {col: [] for _, col, _, _, _ in STAT_PANELS}
        for path in paths.values():
            log = read_log(path, required=METRIC_COLUMNS)
            for col in per:
                per[col].append(rms(log[col]))
        out[ctrl] = {col: np.array(v) for col, v in per.items()}
    return out


def _stat_from_trials(values):
    """(mean, sample std) of per-trial values, as the study computes them."""
    v = np.asarray(values, dtype=float)
    return float(np.mean(v)), float(np.std(v, ddof=1)) if v.size > 1 else 0.0


def _tank_edges(ax, tank):
    """Light outline of the tank's water volume ((x0, x1), (y0, y1), (z0, z1)), record_tank()."""
    (x0, x1), (y0, y1), (z0, z1) = tank
    style = dict(color="0.55", linewidth=0.7, alpha=0.6)
    for z in (z0, z1):
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], [z, z, z, z, z], **style)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        ax.plot([x, x], [y, y], [z0, z1], **style)


def _set_3d_box(ax, xs, ys, zs, tank=None, min_depth_share=0.4):
    """Limits over the tank (if known) and every path, depth down; x and y at equal scale, depth
    stretched so its box side is at least min_depth_share of the longest. Returns the
    depth exaggeration factor (1 if none)."""
    lo = np.array([float(np.min(v)) for v in (xs, ys, zs)])
    hi = np.array([float(np.max(v)) for v in (xs, ys, zs)])
    if tank is not None:
        lo = np.minimum(lo, [b[0] for b in tank])
        hi = np.maximum(hi, [b[1] for b in tank])
    hi = np.maximum(hi, lo + 1e-6)  # a path along one axis only
    pad = 0.03 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    spans = hi - lo
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(hi[2], lo[2])  # depth down
    box = spans / spans.max()
    stretch = max(1.0, min_depth_share / box[2])
    box[2] *= stretch
    ax.set_box_aspect(tuple(box))
    return stretch


def _zoom_inset(ax, logs, names, col, scale, dominance=6.0):
    """If one controller's error is more than `dominance` times larger than every other's,
    the panel's range is raised so its upper part is free, and an inset there shows the
    other controllers at their own scale. Returns the inset axes or None."""
    peaks = {n: float(np.nanmax(np.abs(logs[n][col]))) * scale for n in names}
    if len(peaks) < 2:
        return None
    big = max(peaks, key=peaks.get)
    rest = max(v for n, v in peaks.items() if n != big)
    if not (rest > 0 and peaks[big] > dominance * rest):
        return None
    lo, hi = ax.get_ylim()
    ticks = [v for v in ax.get_yticks() if lo <= v <= hi]
    ax.set_ylim(lo, hi + 0.8 * (hi - lo))
    ax.set_yticks(ticks)  # no ticks over the inset's band
    inset = ax.inset_axes((0.02, 0.57, 0.86, 0.4))
    inset.yaxis.tick_right()
    for i, name in reversed(list(enumerate(names))):
        if name == big:
            continue
        _, colour = controller_style(name, i)
        inset.plot(logs[name]["t"], logs[name][col] * scale, color=colour, linewidth=0.9)
    inset.axhline(0.0, color="black", linewidth=0.5)
    inset.set_ylim(-1.15 * rest, 1.15 * rest)
    inset.set_xlim(ax.get_xlim())
    inset.tick_params(labelsize=7, labelbottom=False)
    inset.grid(True, alpha=0.3)
    others = [controller_short(n) for n in names if n != big]
    inset.text(0.01, 0.96, "zoom: " + ", ".join(others), transform=inset.transAxes, ha="left", va="top", fontsize=7,
               color="dimgrey")
    return inset


def _bar_panel(ax, names, title, unit, scale, means, stds, dots):
    """One bar chart of panel (i): per controller the mean (bar), +-1 std (whisker), and the
    individual trials (dots); the mean is written above the bar."""
    xs = np.arange(len(names))
    top = 0.0
    for i, name in enumerate(names):
        _, colour = controller_style(name, i)
        m, s = means[i] * scale, stds[i] * scale
        ax.bar(xs[i], m, width=0.7, color=colour, alpha=0.85, edgecolor="black", linewidth=0.5)
        ax.errorbar(xs[i], m, yerr=s, color="black", capsize=3, linewidth=1.0)
        top = max(top, m + s)
        if dots is not None and dots[i] is not None and len(dots[i]):
            d = np.asarray(dots[i]) * scale
            jitter = np.linspace(-0.18, 0.18, d.size) if d.size > 1 else np.zeros(1)
            ax.scatter(xs[i] + jitter, d, s=7, color="black", alpha=0.55, zorder=3, linewidths=0)
            top = max(top, float(np.max(d)))
    top = top if top > 0 else 1.0
    for i in range(len(names)):
        ax.text(xs[i], top * 1.04, _fmt(means[i] * scale), ha="center", va="bottom", fontsize=7, rotation=90)
    ax.set_ylim(0, top * 1.42)
    ax.set_xticks(xs)
    ax.set_xticklabels([controller_short(n) for n in names], fontsize=8, rotation=35, ha="right")
    ax.set_title("%s [%s]" % (title, unit), fontsize=9)
    ax.tick_params(axis="y", labelsize=7)
    ax.grid(True, axis="y", alpha=0.4)


def _fmt(v):
    if v == 0 or not np.isfinite(v):
        return "%g" % v
    if abs(v) >= 10:
        return "%.1f" % v
    if abs(v) >= 1:
        return "%.2f" % v
    return "%.2g" % v if abs(v) < 0.01 else "%.3f" % v


def plot_experiment_trajectory(runs, stats, out_path, title=None, trial=0, trial_dots=None, record=None):
    """Draws the Fig. 8/9-style figure of one trajectory.

    runs: controller -> log path or log dict of the trial shown in (a)-(h).
    stats: controller -> {"e_z": {"mean", "std"}, ...} (one trajectory of rms.json) for (i);
           a controller missing here gets its statistics from trial_dots, if given.
    trial_dots: optional controller -> {log column: per-trial RMS array}, drawn as dots in (i).
    record: the study's run.json (find_run_record), for its tank and actuator ranges; by
           default that of the first log path, none for log dicts.
    Returns out_path.
    """
    fig = figure_experiment_trajectory(runs, stats, title=title, trial=trial, trial_dots=trial_dots, record=record)
    fig.savefig(out_path)
    plt.close(fig)
    return out_path


def figure_experiment_trajectory(runs, stats, title=None, trial=0, trial_dots=None, record=None):
    """The figure of plot_experiment_trajectory(), not yet written; the caller closes it."""
    logs = {n: (read_log(r) if isinstance(r, str) else r) for n, r in runs.items()}
    if not logs:
        raise LogError("no logs to plot")
    names = ordered_controllers(list(logs))
    stats = stats or {}
    trial_dots = trial_dots or {}
    if record is None:
        paths = [r for r in runs.values() if isinstance(r, str)]
        record = find_run_record(paths[0]) if paths else {}
    tank = record_tank(record)
    panels = input_panels([logs[n] for n in names], record_actuators(record), "f")

    fig = plt.figure(figsize=(14, 10), dpi=120)
    gs = fig.add_gridspec(3, 4, height_ratios=(1, 1, 1.05))
    ax3d = fig.add_subplot(gs[0:2, 0:2], projection="3d")
    err_axes = [fig.add_subplot(gs[r, c]) for r, c in ((0, 2), (0, 3), (1, 2), (1, 3))]
    bottom = gs[2, :].subgridspec(1, 2, width_ratios=(3, 2.1), wspace=0.2)
    in_axes = [fig.add_subplot(s) for s in bottom[0, 0].subgridspec(1, len(panels), wspace=0.38)]
    stat_gs = bottom[0, 1].subgridspec(1, 4, wspace=0.55)
    stat_axes = [fig.add_subplot(s) for s in stat_gs]
    for ax in err_axes[1:] + in_axes:
        ax.sharex(err_axes[0])

    # (a) 3-D paths against the reference, inside the tank.
    if tank is not None:
        _tank_edges(ax3d, tank)
    handles, all_x, all_y, all_z = draw_paths_3d(ax3d, logs, names, linewidth=1.3)
    stretch = _set_3d_box(ax3d, all_x, all_y, all_z, tank)
    ax3d.set_xlabel("x [m]", labelpad=8)
    ax3d.set_ylabel("y [m]", labelpad=8)
    ax3d.set_zlabel("z, depth [m]", labelpad=4)
    notes = ["o: start"] + (["grey: tank"] if tank is not None else [])
    if stretch > 1.05:
        notes.append("depth stretched %.1fx" % stretch)
    ax3d.set_title("(a) path of trial %d (%s)" % (trial, "; ".join(notes)))
    ax3d.view_init(elev=28, azim=-60)

    # (b)-(e) tracking errors of the true state.
    for ax, (col, panel, unit, scale) in zip(err_axes, ERROR_PANELS):
        for i, name in reversed(list(enumerate(names))):  # the paper's controllers on top
            _, colour = controller_style(name, i)
            ax.plot(logs[name]["t"], logs[name][col] * scale, color=colour, linewidth=1.1)
        ax.axhline(0.0, color="black", linewidth=0.6)
        _zoom_inset(ax, logs, names, col, scale)
        ax.set_title(panel)
        ax.set_ylabel(unit)
        ax.grid(True, alpha=0.4)
    for ax in err_axes[2:]:
        ax.set_xlabel("t [s]")

    # (f)-(h) inputs, commanded dashed and achieved solid.
    for ax, spec in zip(in_axes, panels):
        draw_input_panel(ax, logs, names, spec, compact=True)

    # (i) statistics over trials.
    n_trials = []
    for key, col, panel, unit, scale in STAT_PANELS:
        means, stds, dots = [], [], []
        for name in names:
            entry = stats.get(name, {}).get(key)
            per = trial_dots.get(name, {}).get(col)
            if entry is not None:
                means.append(float(entry["mean"]))
                stds.append(float(entry["std"]))
            elif per is not None and len(per):
                m, s = _stat_from_trials(per)
                means.append(m)
                stds.append(s)
            else:
                means.append(float("nan"))
                stds.append(0.0)
            dots.append(per)
        ax = stat_axes[STAT_PANELS.index((key, col, panel, unit, scale))]
        _bar_panel(ax, names, panel, unit, scale, means, stds, dots)
    for name in names:
        if name in stats and "trials" in stats[name]:
            n_trials.append("%s %s/%s" % (controller_style(name)[0].split(" ")[0], stats[name].get("completed", "?"),
                                          stats[name]["trials"]))
        elif name in trial_dots:
            n_trials.append("%s %d" % (controller_style(name)[0].split(" ")[0],
                                       len(next(iter(trial_dots[name].values())))))
    label = "(i) RMS over trials: mean (bar), \u00b11 std (whisker), each trial (dot)"
    if n_trials:
        label += "\ntrials completed: " + ", ".join(n_trials)

    letters = "(f-%s)" % chr(ord("f") + len(panels) - 1)
    handles.append(Line2D([], [], color="grey", linestyle="--", linewidth=1.0, label="commanded " + letters))
    handles.append(Line2D([], [], color="grey", linewidth=1.3, label="achieved " + letters))
    top = 0.985
    if title:
        fig.suptitle(title, y=0.995, fontsize=13, fontweight="bold")
        top = 0.96
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, top + 0.005), ncol=len(handles),
               frameon=False, fontsize=10, handlelength=2.2, columnspacing=1.4)
    fig.subplots_adjust(left=0.045, right=0.985, bottom=0.075, top=top - 0.065, hspace=0.45, wspace=0.28)
    # The title of (i) spans its four bar charts; placed once the layout is final.
    pos = [a.get_position() for a in stat_axes]
    fig.text(0.5 * (pos[0].x0 + pos[-1].x1), pos[0].y1 + 0.03, label, ha="center", va="bottom", fontsize=9)
    return fig


def plot_velocity(log, out_path, title=None):
    """Draws the Fig. 11-style figure of one trial: log is a path or log dict with the
    experiment columns. Returns out_path."""
    if isinstance(log, str):
        log = read_log(log, required=EXPERIMENT_COLUMNS)
    t = log["t"]
    est = body_to_inertial(log["phi_hat"], log["theta_hat"], log["psi_hat"], log["v1_hat"], log["v2_hat"],
                           log["v3_hat"])
    through_water = body_to_inertial(log["phi"], log["theta"], log["psi"], log["v1"], log["v2"], log["v3"])
    current = np.stack([log["current_x"], log["current_y"], log["current_z"]], axis=-1)
    ground = through_water + current
    dr = log["dead_reckoning"] > 0.5

    fig, axes = plt.subplots(4, 1, figsize=(14, 10), dpi=120, sharex=True,
                             gridspec_kw=dict(height_ratios=(1, 1, 1, 0.45)))
    for k, (ax, comp) in enumerate(zip(axes[:3], ("x", "y", "z"))):
        shade_spans(ax, t, dr)
        ax.plot(t, ground[:, k] * M_S_TO_CM_S, color="black", linewidth=1.3, label="truth: ground velocity")
        ax.plot(t, through_water[:, k] * M_S_TO_CM_S, color="0.45", linewidth=0.9, linestyle=":",
                label="truth: through the water (no current)")
        ax.plot(t, est[:, k] * M_S_TO_CM_S, color="tab:blue", linewidth=1.1, alpha=0.9, label="observer estimate")
        e_all = rms(est[:, k] - ground[:, k]) * M_S_TO_CM_S
        e_dr = rms((est[:, k] - ground[:, k])[dr]) * M_S_TO_CM_S if dr.any() else float("nan")
        note = "RMS estimate error %.2f cm/s" % e_all
        if dr.any():
            note += " (%.2f cm/s while dead reckoning)" % e_dr
        depth_note = " (depth rate)" if comp == "z" else ""
        ax.set_title("(%s) inertial %s velocity%s; %s" % ("abc"[k], comp, depth_note, note), fontsize=11)
        ax.set_ylabel("cm/s")
        ax.axhline(0.0, color="black", linewidth=0.5)
        ax.grid(True, alpha=0.4)
    ax = axes[3]
    shade_spans(ax, t, dr)
    ax.plot(t, log["time_since_tag"], color="tab:purple", linewidth=1.0)
    ax.set_title("(d) time since the last AprilTag fix", fontsize=11)
    ax.set_ylabel("s")
    ax.set_xlabel("t [s]")
    ax.grid(True, alpha=0.4)
    ax.set_xlim(t[0], t[-1])

    handles = [Line2D([], [], color="black", linewidth=1.3,
                      label=r"truth: ground velocity $R(\phi,\theta,\psi)\,v_B$ + current"),
               Line2D([], [], color="0.45", linewidth=0.9, linestyle=":", label=r"truth through the water $R\,v_B$"),
               Line2D([], [], color="tab:blue", linewidth=1.2,
                      label=r"observer $R(\hat\phi,\hat\theta,\hat\psi)\,\hat v_B$"),
               Patch(facecolor="0.85", alpha=0.6, label="dead reckoning (%.0f %% of the run)" % (100.0 * dr.mean()))]
    top = 0.975
    if title:
        fig.suptitle(title, y=0.995, fontsize=13, fontweight="bold")
        top = 0.955
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, top + 0.005), ncol=len(handles),
               frameon=False, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, top - 0.02))
    fig.savefig(out_path)
    plt.close(fig)
    return out_path


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study_dir", help="directory holding <trajectory>/<controller>/trial_<k>/log.csv")
    parser.add_argument("--trajectories", help="comma-separated subset, e.g. eq21,eq22")
    parser.add_argument("--trial", type=int, default=0,
                        help="trial shown in (a)-(h) and in the velocity figure (default 0)")
    parser.add_argument("--format", choices=("png", "pdf", "svg"), default="png", help="figure format (default: png)")
    parser.add_argument("--out", help="directory for the figures (default: the study directory)")
    args = parser.parse_args(argv)
    out_dir = args.out or args.study_dir

    if not os.path.isdir(args.study_dir):
        print("plot_experiment: %s is not a directory" % args.study_dir, file=sys.stderr)
        return 2
    found = find_experiment(args.study_dir)
    wanted = [t for t in args.trajectories.split(",") if t] if args.trajectories else sorted(found)
    missing = [t for t in wanted if t not in found]
    if missing:
        print("plot_experiment: no trial logs for %s in %s (found: %s)" % (
            ", ".join(missing), args.study_dir, ", ".join(sorted(found)) or "none"), file=sys.stderr)
        return 2
    if not wanted:
        print("plot_experiment: no <trajectory>/<controller>/trial_<k>/log.csv under %s" % args.study_dir,
              file=sys.stderr)
        return 2
    try:
        rms_all = read_rms(args.study_dir)
    except LogError as e:
        print("plot_experiment: %s" % e, file=sys.stderr)
        return 1
    if rms_all is None:
        print("plot_experiment: %s has no rms.json; panel (i) uses the statistics of the logs" % args.study_dir,
              file=sys.stderr)

    record = find_run_record(args.study_dir, levels=0)
    for traj in wanted:
        ctrls = found[traj]
        runs = {c: trials[args.trial] for c, trials in ctrls.items() if args.trial in trials}
        if not runs:
            print("plot_experiment: %s: no controller has trial_%d" % (traj, args.trial), file=sys.stderr)
            return 2
        absent = [c for c in ctrls if c not in runs]
        if absent:
            print("plot_experiment: %s: no trial_%d for %s" % (traj, args.trial, ", ".join(absent)), file=sys.stderr)
        try:
            logs = {c: read_log(p, required=EXPERIMENT_COLUMNS) for c, p in runs.items()}
            dots = trial_rms({c: ctrls[c] for c in runs})
            stats = (rms_all or {}).get(traj, {})
            os.makedirs(out_dir, exist_ok=True)
            out = plot_experiment_trajectory(logs, stats, os.path.join(out_dir, traj + "." + args.format),
                                             title="%s: trial %d, statistics over all trials" % (
                                                 reference_name(traj), args.trial),
                                             trial=args.trial, trial_dots=dots, record=record)
            print(out)
            vel_ctrl = "proposed" if "proposed" in logs else ordered_controllers(list(logs))[0]
            out = plot_velocity(logs[vel_ctrl], os.path.join(out_dir, traj + "_velocity." + args.format),
                                title="%s, %s, trial %d: velocity estimate" % (
                                    reference_name(traj), controller_style(vel_ctrl)[0], args.trial))
            print(out)
        except LogError as e:
            print("plot_experiment: %s" % e, file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
