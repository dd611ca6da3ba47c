#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figure of a mission flown by several guidance laws (`glidetrack mission`).

A mission directory holds one log per law and the run record:

    DIR/<law>/log.csv     the base columns, leg, s, cross_track, vertical_track, reached, ...
    DIR/run.json          the waypoints, switch radius, loiter and depth band (`mission`) and
                          the vehicle's actuator ranges (`actuators`)

This writes DIR/mission.png (or .pdf, .svg: --format) with
  (a)     the plan view of every law's track against the legs and waypoints (each with its
          switch radius, dotted), and the loiter circle: north up (x north, y east), equal axes;
  (b)     depth z against time, with the yo-yo band and the surface;
  (c)     the cross-track error y_e against time;
  (d)-(f) the inputs against time within their actuator ranges (grey dotted): the net buoyancy
          m0, the movable mass r_p1, and the tail angle delta or the roll gamma of the mass,
all laws overlaid, each named with how its run ended. r_p1 is in mm (cm for a range beyond
10 cm), m0 in g (kg beyond 100 g), angles in degrees; the logs are SI with angles in radians.

    scripts/plot_mission.py DIR [--format png|pdf|svg] [--out DIR]

for example, after `glidetrack mission seawing_square --out out/seawing_square --no-plots`:

    /usr/bin/python3 scripts/plot_mission.py out/seawing_square

`glidetrack mission` runs it unless --no-plots, and `glidetrack plot DIR` (or one law's log.csv)
draws it again. From Python, plot_mission(logs, out_path, record) draws any set of mission logs.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import (BASE_COLUMNS, EXTRA_COLOURS, INPUT_TITLES, LogError, find_run_record,  # noqa: E402
                         input_columns, input_unit, np, plt, read_log, record_actuators)
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

# Columns every mission log carries beyond the base ones (simulation/mission_run.h).
MISSION_COLUMNS = BASE_COLUMNS + ("leg", "s", "cross_track", "vertical_track", "reached")

# Guidance law -> (legend name, colour).
LAWS = {
    "alos": ("ALOS", "tab:blue"),
    "ilos": ("ILOS", "tab:orange"),
    "backstepping": ("backstepping (path errors)", "tab:green"),
    "path_parameter": ("tracking with a path parameter", "tab:purple"),
    "tracking": ("tracking on a clock", "tab:red"),
}
# Most points drawn per curve: a 20000 s run at 10 Hz is thinned to this many.
MAX_POINTS = 20000


def law_style(name, guidance_law=None, index=0):
    """(legend name, colour) of a law: by its guidance law, else by its name, else a spare colour."""
    for key in (guidance_law, name):
        if key in LAWS:
            label, colour = LAWS[key]
            return (label if key == name else "%s (%s)" % (name, label)), colour
    return name.replace("_", " "), EXTRA_COLOURS[index % len(EXTRA_COLOURS)]


def _thin(n):
    """Index step that keeps at most MAX_POINTS of n samples."""
    return max(1, int(np.ceil(n / MAX_POINTS)))


def mission_logs(directory):
    """{law: log path} of a mission directory, in the order its run.json lists the runs (else
    alphabetical), and the run record."""
    record = find_run_record(directory, levels=0)
    logs = {}
    for run in record.get("runs") or []:
        path = os.path.join(directory, run.get("log", ""))
        if run.get("law") and os.path.isfile(path):
            logs[run["law"]] = path
    if not logs:
        for name in sorted(os.listdir(directory)):
            path = os.path.join(directory, name, "log.csv")
            if os.path.isfile(path):
                logs[name] = path
    return logs, record


def plot_mission(logs, out_path, record=None, title=None):
    """Draws the mission figure of `logs` ({law: log path or column dict}) to out_path. `record`
    is the run.json (its mission and actuators); by default the one above the first log."""
    fig = figure_mission(logs, record=record, title=title)
    fig.savefig(out_path)
    plt.close(fig)
    return out_path


def _runs_by_law(record):
    return {r.get("law"): r for r in (record.get("runs") or []) if isinstance(r, dict)}


def figure_mission(logs, record=None, title=None):
    """The figure of plot_mission(), not yet written; the caller closes it."""
    if not logs:
        raise LogError("no mission logs to plot")
    if record is None:
        first = next(iter(logs.values()))
        record = find_run_record(first) if isinstance(first, str) else {}
    data = {}
    for law, log in logs.items():
        data[law] = read_log(log, required=MISSION_COLUMNS) if isinstance(log, str) else log
    mission = record.get("mission") or {}
    runs = _runs_by_law(record)
    actuators = record_actuators(record)
    # The inputs in the order buoyancy, mass, steering.
    columns = sorted(input_columns(list(data.values())), key=("m0", "rp1", "delta", "gamma").index)
    if actuators and not set(columns) <= set(actuators):
        actuators = {}  # a record of another vehicle: its ranges are not these inputs'

    fig = plt.figure(figsize=(16, 10.5), dpi=110)
    gs = fig.add_gridspec(3, 3, width_ratios=(1.15, 1, 1))
    ax_plan = fig.add_subplot(gs[0:2, 0])
    ax_depth = fig.add_subplot(gs[0, 1:3])
    ax_cross = fig.add_subplot(gs[1, 1:3], sharex=ax_depth)
    in_axes = [fig.add_subplot(gs[2, c], sharex=ax_depth) for c in range(len(columns))]

    styles = {}
    for i, law in enumerate(data):
        run = runs.get(law, {})
        label, colour = law_style(law, run.get("guidance_law"), i)
        end = run.get("stop_reason")
        styles[law] = (label + (": %s" % end.replace("_", " ") if end else ""), colour)

    # (a) plan view: y east to the right, x north up, one metre the same both ways.
    waypoints = np.asarray(mission.get("waypoints") or [], dtype=float).reshape(-1, 3)
    radius = mission.get("switch_radius")
    handles = []
    if waypoints.size:
        ax_plan.plot(waypoints[:, 1], waypoints[:, 0], color="black", linestyle="--", linewidth=1.3, zorder=3)
        ax_plan.scatter(waypoints[:, 1], waypoints[:, 0], color="black", marker="s", s=22, zorder=4)
        for k, w in enumerate(waypoints):
            ax_plan.annotate("%d" % k, (w[1], w[0]), textcoords="offset points", xytext=(5, 5), fontsize=9)
            if radius and k > 0:
                ax_plan.add_patch(Circle((w[1], w[0]), radius, fill=False, linestyle=":", color="0.45", zorder=2))
        handles.append(Line2D([], [], color="black", linestyle="--", marker="s", markersize=4,
                              label="legs and waypoints" + (" (switch radius %g m, dotted)" % radius if radius else "")))
    loiter = mission.get("loiter")
    if loiter:
        centre = loiter.get("centre", [0.0, 0.0])
        ax_plan.add_patch(Circle((centre[1], centre[0]), loiter["radius"], fill=False, linestyle="--",
                                 color="black", linewidth=1.0, zorder=3))
        handles.append(Line2D([], [], color="black", linestyle="--", linewidth=1.0,
                              label="loiter, %g m for %g s" % (loiter["radius"], loiter.get("duration", 0))))
    for law, d in data.items():
        label, colour = styles[law]
        k = _thin(d["x"].size)
        ax_plan.plot(d["y"][::k], d["x"][::k], color=colour, linewidth=1.3)
        ax_plan.scatter(d["y"][:1], d["x"][:1], color=colour, marker="o", s=25, zorder=5)
        handles.append(Line2D([], [], color=colour, linewidth=1.6, label=label))
    ax_plan.set_aspect("equal", adjustable="datalim")
    ax_plan.set_xlabel("y, east [m]")
    ax_plan.set_ylabel("x, north [m]")
    ax_plan.set_title("(a) plan view, north up (o: start)")
    current = mission.get("current")
    if current and any(current.get("velocity", [0, 0, 0])[:2]):
        # The current at the surface as an arrow in the corner, east right and north up.
        c = current["velocity"]
        speed = float(np.hypot(c[0], c[1]))
        sheared = any(current.get("shear", [0, 0, 0]))
        ax_plan.annotate("", xy=(0.08 + 0.07 * c[1] / speed, 0.93 + 0.07 * c[0] / speed), xytext=(0.08, 0.93),
                         xycoords="axes fraction", arrowprops=dict(arrowstyle="->", color="tab:cyan", linewidth=2))
        ax_plan.text(0.17, 0.93, "current %.3g m/s%s" % (speed, " at the surface, sheared" if sheared else ""),
                     transform=ax_plan.transAxes, fontsize=8, va="center", color="0.2")
    fig.legend(handles=handles, fontsize=9, loc="upper center", bbox_to_anchor=(0.5, 0.965), ncol=4, frameon=False)

    # (b) depth, down; the yo-yo band dotted.
    band = mission.get("band")
    for law, d in data.items():
        k = _thin(d["t"].size)
        ax_depth.plot(d["t"][::k], d["z"][::k], color=styles[law][1], linewidth=1.0)
    if band and mission.get("depth") == "yoyo":
        for b in (band["min"], band["max"]):
            ax_depth.axhline(b, color="grey", linewidth=0.8, linestyle=":")
    ax_depth.axhline(0.0, color="tab:cyan", linewidth=0.9)  # the surface: the model has none, a glider does
    ax_depth.invert_yaxis()
    ax_depth.set_ylabel("depth z [m]")
    ax_depth.set_title("(b) depth (surface cyan" + ("; yo-yo band %g-%g m, dotted)" % (band["min"], band["max"])
                                                   if band and mission.get("depth") == "yoyo" else ")"))

    # (c) cross-track error.
    for law, d in data.items():
        k = _thin(d["t"].size)
        ax_cross.plot(d["t"][::k], d["cross_track"][::k], color=styles[law][1], linewidth=1.0)
    ax_cross.axhline(0.0, color="black", linewidth=0.6)
    ax_cross.set_ylabel(r"$y_e$ [m] (> 0: starboard of the leg)")
    ax_cross.set_title(r"(c) cross-track error $y_e$")

    # (d)-(f) the inputs against their ranges.
    for j, (ax, col) in enumerate(zip(in_axes, columns)):
        limits = actuators.get(col)
        values = None if limits else np.concatenate([d[col] for d in data.values()])
        unit, factor = input_unit(col, limits, values)
        for law, d in data.items():
            k = _thin(d["t"].size)
            ax.plot(d["t"][::k], d[col][::k] * factor, color=styles[law][1], linewidth=1.0)
        if limits:
            for bound in limits:
                ax.axhline(bound * factor, color="grey", linewidth=0.9, linestyle=":")
            span = (limits[1] - limits[0]) * factor
            ax.set_ylim(limits[0] * factor - 0.08 * span, limits[1] * factor + 0.08 * span)
        ax.set_title("(%s) %s%s" % (chr(ord("d") + j), INPUT_TITLES[col], ", range dotted" if limits else ""))
        ax.set_ylabel(unit)
        ax.set_xlabel("t [s]")
    for ax in [ax_plan, ax_depth, ax_cross] + in_axes:
        ax.grid(True, alpha=0.4)
    plt.setp(ax_depth.get_xticklabels(), visible=False)

    if title:
        fig.suptitle(title, y=0.995, fontsize=12, fontweight="bold")
    rows = (len(handles) + 3) // 4
    fig.tight_layout(rect=(0, 0, 1, 0.96 - 0.022 * rows))
    return fig


def _title(record, directory):
    name = os.path.splitext(os.path.basename(record.get("scenario", "") or directory.rstrip(os.sep)))[0]
    return "mission: %s" % (name or "?")


def plot_directory(directory, fmt="png", out_dir=None):
    """Draws DIR/mission.<fmt> (or into out_dir) for a mission directory; returns the path."""
    logs, record = mission_logs(directory)
    if not logs:
        raise LogError("%s: no mission logs (<law>/log.csv)" % directory)
    out_dir = out_dir or directory
    os.makedirs(out_dir, exist_ok=True)
    return plot_mission(logs, os.path.join(out_dir, "mission." + fmt), record=record,
                        title=_title(record, directory))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="a directory written by glidetrack mission")
    parser.add_argument("--format", choices=("png", "pdf", "svg"), default="png", help="figure format (default: png)")
    parser.add_argument("--out", help="directory for the figure (default: DIR)")
    args = parser.parse_args(argv)
    try:
        print(plot_directory(args.dir, args.format, args.out))
    except LogError as e:
        print("plot_mission: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
