#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figures of a tracking study in the style of Figs. 4 and 5 of the paper.

A study directory holds one log per trajectory and controller:

    DIR/<trajectory>/<controller>/log.csv      controllers: proposed, baseline, pid

For each trajectory this writes DIR/<trajectory>.png (or .pdf, .svg: --format) with
  (a)     the 3-D path of every controller against the reference (depth down),
  (b)-(e) e_rho, e_z, e_theta and xi against time,
  (f)-(h) r_p1, m0 and the steering input against time, commanded (dashed) against achieved
          (solid): the tail angle delta, or the roll gamma of the movable mass of a glider
          that turns by rolling it,
all controllers overlaid and named as in the paper ("prop", "bc", "pid"). Angles are
plotted in degrees, r_p1 in mm (cm for a range beyond 10 cm) and m0 in g (kg beyond 100 g);
the logs are SI with angles in radians. The actuator ranges, which set the inputs' axes and
units and which --show-limits draws, are those the study's run.json records for its vehicle.

    scripts/plot_study.py DIR [--trajectories linear,sawtooth]
        [--controllers proposed,baseline,pid | all] [--show-limits] [--format png|pdf|svg] [--out DIR]

for example, after `glidetrack study paper_simulation --out out/paper_simulation`:

    /usr/bin/python3 scripts/plot_study.py out/paper_simulation --trajectories linear

`glidetrack plot DIR` runs it for a study directory.

From Python, plot_trajectory() draws one trajectory from any set of logs (figure_trajectory()
returns the figure instead) and plot_run() draws a single run.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import (RAD_TO_DEG, LogError, controller_style, draw_paths_3d, input_panels,  # noqa: E402
                         np, ordered_controllers, plt, read_log, reference_name, run_actuators, warn_unknown_limits)
from matplotlib.lines import Line2D  # noqa: E402

# (column, panel title, y label, scale from SI to plot units)
ERROR_PANELS = (
    ("e_rho", r"(b) planar error $e_\rho$", "m", 1.0),
    ("e_z", r"(c) depth error $e_z$", "m", 1.0),
    ("e_theta", r"(d) pitch error $e_\theta$", "deg", RAD_TO_DEG),
    ("xi", r"(e) hybrid error $\xi$", "deg", RAD_TO_DEG),
)


def _set_3d_aspect(ax, xs, ys, zs):
    """Equal scale on the three axes where possible; a flat extent (e.g. a path in one
    vertical plane) is widened to 35 % of the largest so the box stays readable."""
    spans = np.array([np.ptp(v) for v in (xs, ys, zs)], dtype=float)
    largest = max(spans.max(), 1e-6)
    spans = np.maximum(spans, 0.35 * largest)
    centres = [0.5 * (np.min(v) + np.max(v)) for v in (xs, ys, zs)]
    ax.set_xlim(centres[0] - spans[0] / 2, centres[0] + spans[0] / 2)
    ax.set_ylim(centres[1] - spans[1] / 2, centres[1] + spans[1] / 2)
    ax.set_zlim(centres[2] + spans[2] / 2, centres[2] - spans[2] / 2)  # depth down
    ax.set_box_aspect(tuple(spans / largest))


def _limit_command_axis(ax, achieved, commanded, limits, show_limits):
    """Y range of an input panel: everything achieved, and the commands as far as they stay
    within a quarter of the actuator range (or one achieved span, if larger) of the achieved
    values and within a tenth of the range beyond it. A law may command far beyond what the actuator can reach; past that window a command
    carries no information and would flatten the achieved curves. With the range unknown
    (limits None; nothing to show) the achieved extent, which lies within it, stands in for it,
    or one plot unit either side of a constant. Returns True if clipped."""
    lo, hi = float(np.min(achieved)), float(np.max(achieved))
    if limits is None:
        limits = (lo, hi) if hi > lo else (lo - 1.0, hi + 1.0)
        show_limits = False
    if show_limits:
        lo, hi = min(lo, limits[0]), max(hi, limits[1])
    span = limits[1] - limits[0]
    reach = max(hi - lo, 0.25 * span)
    # and never beyond the actuator range by more than a tenth of it
    window = (max(lo - reach, min(lo, limits[0]) - 0.1 * span), min(hi + reach, max(hi, limits[1]) + 0.1 * span))
    c_lo, c_hi = float(np.min(commanded)), float(np.max(commanded))
    clipped = c_lo < window[0] or c_hi > window[1]
    y_lo, y_hi = max(min(lo, c_lo), window[0]), min(max(hi, c_hi), window[1])
    pad = 0.05 * max(y_hi - y_lo, 1e-9)
    ax.set_ylim(y_lo - pad, y_hi + pad)
    return clipped


def draw_input_panel(ax, logs, names, spec, show_limits=False, compact=False):
    """One input panel (f)-(h): each controller's command (dashed) and achieved value (solid).
    spec: (column, title, unit, factor from SI, actuator range in plot units or None), one of
    plot_common.input_panels(). Commands far beyond the achieved range are clipped, and the
    panel says so; show_limits draws the range, if known. `compact` draws thinner lines with
    the first controller on top, for the denser experiment figures."""
    col, panel, unit, scale, limits = spec
    order = list(enumerate(names))
    single = len(names) == 1
    for i, name in (reversed(order) if compact else order):
        _, colour = controller_style(name, i)
        log = logs[name]
        if single:
            # One run: the command in black on top of the achieved value, so the two differ
            # in colour as well as in line style.
            ax.plot(log["t"], log[col] * scale, color=colour, linewidth=1.6)
            ax.plot(log["t"], log[col + "_cmd"] * scale, color="black", linestyle="--", linewidth=0.9, alpha=0.8)
            continue
        ax.plot(log["t"], log[col + "_cmd"] * scale, color=colour, linestyle="--",
                linewidth=0.7 if compact else 1.0, alpha=0.7 if compact else 0.9)
        ax.plot(log["t"], log[col] * scale, color=colour, linewidth=1.2 if compact else 1.3)
    achieved = np.concatenate([logs[n][col] for n in names]) * scale
    commanded = np.concatenate([logs[n][col + "_cmd"] for n in names]) * scale
    if _limit_command_axis(ax, achieved, commanded, limits, show_limits):
        text = "commands beyond\nthe axis clipped" if compact else "commands beyond the axis clipped"
        ax.text(0.99, 0.97, text, transform=ax.transAxes, ha="right", va="top", fontsize=7 if compact else 8,
                color="dimgrey", bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.0 if compact else 1.5))
    if show_limits and limits is not None:
        for bound in limits:
            ax.axhline(bound, color="grey", linewidth=0.8, linestyle=":")
    if compact:
        ax.set_title(panel, fontsize=10)
    else:
        ax.set_title(panel)
    ax.set_ylabel(unit)
    ax.set_xlabel("t [s]")
    ax.grid(True, alpha=0.4)


def figure_trajectory(runs, title=None, show_limits=False, actuators=None):
    """The figure of one trajectory (see plot_trajectory), not yet written; the caller closes it."""
    logs = {}
    for name, run in runs.items():
        logs[name] = read_log(run) if isinstance(run, str) else run
    if not logs:
        raise LogError("no logs to plot")
    names = ordered_controllers(list(logs))
    if actuators is None:
        paths = [r for r in runs.values() if isinstance(r, str)]
        actuators = run_actuators(paths[0]) if paths else {}
    panels = input_panels([logs[n] for n in names], actuators, "f")
    if show_limits:
        warn_unknown_limits(panels, title or "figure")

    fig = plt.figure(figsize=(14, 10), dpi=120)
    gs = fig.add_gridspec(3, 4, height_ratios=(1, 1, 1))
    ax3d = fig.add_subplot(gs[0:2, 0:2], projection="3d")
    err_axes = [fig.add_subplot(gs[r, c]) for r, c in ((0, 2), (0, 3), (1, 2), (1, 3))]
    bottom = gs[2, :].subgridspec(1, len(panels))
    in_axes = [fig.add_subplot(bottom[0, i]) for i in range(len(panels))]
    for ax in err_axes[1:] + in_axes:
        ax.sharex(err_axes[0])

    # (a) 3-D paths. The reference is the same in every log; it is taken from the first.
    handles, all_x, all_y, all_z = draw_paths_3d(ax3d, logs, names)
    _set_3d_aspect(ax3d, all_x, all_y, all_z)
    ax3d.set_xlabel("x [m]", labelpad=10)
    ax3d.set_ylabel("y [m]", labelpad=10)
    ax3d.set_zlabel("z, depth [m]", labelpad=8)
    ax3d.set_title("(a) path (o: start)")

    # (b)-(e) tracking errors.
    for ax, (col, panel, unit, scale) in zip(err_axes, ERROR_PANELS):
        for i, name in enumerate(names):
            _, colour = controller_style(name, i)
            ax.plot(logs[name]["t"], logs[name][col] * scale, color=colour, linewidth=1.2)
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_title(panel)
        ax.set_ylabel(unit)
        ax.grid(True, alpha=0.4)

    # (f)-(h) inputs, commanded dashed and achieved solid.
    for ax, spec in zip(in_axes, panels):
        draw_input_panel(ax, logs, names, spec, show_limits)
    for ax in err_axes[2:]:
        ax.set_xlabel("t [s]")

    single = len(names) == 1
    letters = "(f-%s)" % chr(ord("f") + len(panels) - 1)
    handles.append(Line2D([], [], color="black" if single else "grey", linestyle="--", linewidth=1.0,
                          label="commanded " + letters))
    handles.append(Line2D([], [], color=controller_style(names[0])[1] if single else "grey", linewidth=1.3,
                          label="achieved " + letters))
    top = 0.975
    if title:
        fig.suptitle(title, y=0.995, fontsize=13, fontweight="bold")
        top = 0.955
    rows = 1 if len(handles) <= 6 else 2
    if rows == 2:
        top -= 0.02
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, top + 0.005 + 0.02 * (rows - 1)),
               ncol=-(-len(handles) // rows), frameon=False, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, top - 0.015))
    return fig


def plot_trajectory(runs, out_path, title=None, show_limits=False, actuators=None):
    """Draws one figure for one trajectory.

    runs: mapping controller name -> log path or log dict (read_log()). Known names
          (proposed, baseline, pid) get the paper's labels and fixed colours.
    out_path: figure file to write; its extension (.png, .pdf, .svg) sets the format. Returns out_path.
    actuators: input column -> actuator range [SI] (plot_common.record_actuators); by default
          the ranges the run.json of the first log path records, none for log dicts.
    """
    if not runs:
        raise LogError("no logs to plot for %s" % out_path)
    fig = figure_trajectory(runs, title=title, show_limits=show_limits, actuators=actuators)
    fig.savefig(out_path)
    plt.close(fig)
    return out_path


def plot_run(log_path, out_path=None, controller="proposed", title=None, show_limits=False):
    """Figure of a single run: log_path is one log.csv; the PNG goes next to it unless
    out_path is given. Returns the PNG path."""
    if out_path is None:
        out_path = os.path.join(os.path.dirname(os.path.abspath(log_path)), "plot.png")
    return plot_trajectory({controller: log_path}, out_path, title=title, show_limits=show_limits)


def find_trajectories(study_dir):
    """trajectory name -> {controller name: log path}, for every DIR/<traj>/<ctrl>/log.csv."""
    found = {}
    for traj in sorted(os.listdir(study_dir)):
        tdir = os.path.join(study_dir, traj)
        if not os.path.isdir(tdir):
            continue
        runs = {}
        for ctrl in sorted(os.listdir(tdir)):
            log = os.path.join(tdir, ctrl, "log.csv")
            if os.path.isfile(log):
                runs[ctrl] = log
        if runs:
            found[traj] = runs
    return found


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study_dir", help="directory holding <trajectory>/<controller>/log.csv")
    parser.add_argument("--trajectories", help="comma-separated subset, e.g. linear,sawtooth")
    parser.add_argument("--controllers", default="proposed,baseline,pid",
                        help="comma-separated controllers to overlay, or 'all' (default: proposed,baseline,pid)")
    parser.add_argument("--show-limits", action="store_true",
                        help="draw the actuator ranges the study's run.json records in (f)-(h)")
    parser.add_argument("--format", choices=("png", "pdf", "svg"), default="png", help="figure format (default: png)")
    parser.add_argument("--out", help="directory for the figures (default: the study directory)")
    args = parser.parse_args(argv)
    chosen = None if args.controllers == "all" else [c for c in args.controllers.split(",") if c]

    if not os.path.isdir(args.study_dir):
        print("plot_study: %s is not a directory" % args.study_dir, file=sys.stderr)
        return 2
    found = find_trajectories(args.study_dir)
    wanted = [t for t in args.trajectories.split(",") if t] if args.trajectories else sorted(found)
    missing = [t for t in wanted if t not in found]
    if missing:
        print("plot_study: no logs for %s in %s (found: %s)" % (", ".join(missing), args.study_dir,
                                                             ", ".join(sorted(found)) or "none"), file=sys.stderr)
        return 2
    if not wanted:
        print("plot_study: no <trajectory>/<controller>/log.csv under %s" % args.study_dir, file=sys.stderr)
        return 2
    actuators = run_actuators(args.study_dir)
    for traj in wanted:
        runs = found[traj]
        if chosen is not None:
            absent = [c for c in chosen if c not in runs]
            runs = {c: runs[c] for c in chosen if c in runs}
            if not runs:
                print("plot_study: %s: no log for any of %s" % (traj, ", ".join(chosen)), file=sys.stderr)
                return 2
            if absent:
                print("plot_study: %s: no log for %s; plotting %s" % (traj, ", ".join(absent), ", ".join(runs)),
                      file=sys.stderr)
        out_dir = args.out or args.study_dir
        os.makedirs(out_dir, exist_ok=True)
        out = os.path.join(out_dir, traj + "." + args.format)
        try:
            plot_trajectory(runs, out, title=reference_name(traj), show_limits=args.show_limits, actuators=actuators)
        except LogError as e:
            print("plot_study: %s" % e, file=sys.stderr)
            return 1
        print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
