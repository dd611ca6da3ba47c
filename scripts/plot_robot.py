#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figure of a robot run: `glidetrack run-robot`'s log (DIR/log.csv, the state estimate the
runtime flew on) against the true state of the simulated robot (`glidetrack sim-robot`'s
plant.csv), when the run flew against sim-robot.

Panels: (a) the path in plan view, x against y: the reference, the estimate and the truth, with
the AprilTag fixes the runtime received; (b) depth z; (c) pitch theta; (d) heading psi, unwrapped:
each as referenced (where the law has a reference for it), estimated and true; (e) the error of
the estimate, estimate minus truth, in x, y and z, with the estimator's 2-sigma band of x and y;
(f)-(h) the inputs, commanded (dashed) against achieved (solid). The cycles in failsafe are
shaded. Angles are in degrees, r_p1 in mm and m0 in g.

The two logs are set against each other on the server's clock: the runtime logs it as t_clock
(docs/robot.md, "Shared clock"), and plant.csv's t is that clock. A run on the runtime's own
clock (robot.clock: local) cannot be set against a plant log, and a plant log of another run is
refused: the commands it applied must be the ones the runtime logged sending.

    scripts/plot_robot.py LOG.csv PLANT.csv [--out FIGURE.png]

for example, after the two commands of docs/robot.md
(`glidetrack sim-robot sim_tank --out out/sim` and `glidetrack run-robot run_eq21 --out out/robot`):

    /usr/bin/python3 scripts/plot_robot.py out/robot/log.csv out/sim/plant.csv --out out/robot/truth.png

`glidetrack plot out/robot --truth out/sim` draws the same. From Python, plot_robot(log, plant,
out_path) draws one figure (figure_robot() returns it).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import (BASE_COLUMNS, LOG_COLUMNS, RAD_TO_DEG, LogError, controller_style,  # noqa: E402
                         find_run_record, input_panels, np, plt, read_log, record_actuators, reference_name,
                         shade_spans)
from matplotlib.lines import Line2D  # noqa: E402

# Columns of the runtime's log the figure needs beyond the tracking log's (docs/robot.md, "Log").
ROBOT_COLUMNS = LOG_COLUMNS + ("t_clock", "mass_pct", "pump_pct", "servo_deg", "failsafe", "sigma_x", "sigma_y")
# ... and of sim-robot's plant log.
PLANT_COLUMNS = BASE_COLUMNS + ("mass_pct_cmd", "pump_pct_cmd", "servo_deg_cmd")

# The estimate broad and light, the truth thin and dark on top of it: both show where they coincide.
ESTIMATE = dict(color="tab:blue", linewidth=2.4, alpha=0.7)
TRUTH = dict(color="black", linewidth=1.0)
REFERENCE = dict(color="tab:red", linestyle="--", linewidth=1.1)


class MismatchError(LogError):
    """The plant log cannot be set against the run's log (another run, or another clock)."""


def truth_at(log, plant):
    """The plant's true state at each row of the runtime's log, on the server's clock
    (t_clock): {column: array} for x, y, z, phi, theta, psi (psi unwrapped before it is
    interpolated, as are the estimate's angles in the figure), NaN outside the plant log's span.
    Raises MismatchError if the two logs share no time, or if the plant log's commands are not
    the ones the log says were sent (a plant log of another run)."""
    t, tp = log["t_clock"], plant["t"]
    inside = (t >= tp[0] - 1e-9) & (t <= tp[-1] + 1e-9)
    if not inside.any():
        raise MismatchError("the plant log covers server time %.1f..%.1f s and the run %.1f..%.1f s: not the same run"
                            % (tp[0], tp[-1], t[0], t[-1]))
    # The command of cycle k acts from t_clock[k] on: the plant's first row after it holds it.
    j = np.searchsorted(tp, t + 1e-9, side="left")
    period = np.median(np.diff(t)) if t.size > 1 else 1.0
    usable = (j < tp.size) & (log.get("sent", np.ones_like(t)) > 0)
    usable &= np.where(j < tp.size, tp[np.minimum(j, tp.size - 1)] <= t + period + 1e-9, False)
    if usable.sum() >= 3:
        k = np.flatnonzero(usable)
        jj = j[k]
        ok = (np.abs(log["mass_pct"][k] - plant["mass_pct_cmd"][jj]) <= 0.006) & \
             (np.abs(log["pump_pct"][k] - plant["pump_pct_cmd"][jj]) <= 0.006) & \
             (np.abs(log["servo_deg"][k] - plant["servo_deg_cmd"][jj]) <= 0.51)
        if ok.mean() < 0.9:
            raise MismatchError("the plant log's commands match the run's in %.0f %% of its cycles: the plant log of "
                                "another run" % (100.0 * ok.mean()))
    out = {}
    for c in ("x", "y", "z", "phi", "theta", "psi"):
        v = np.unwrap(plant[c]) if c == "psi" else plant[c]
        out[c] = np.where(inside, np.interp(t, tp, v), np.nan)
    return out


def figure_robot(log_path, plant_path, title=None):
    """The figure of plot_robot(), not yet written; the caller closes it."""
    log = read_log(log_path, required=ROBOT_COLUMNS)
    plant = read_log(plant_path, required=PLANT_COLUMNS)
    record = find_run_record(log_path, levels=0)
    if record.get("clock") == "local":
        raise MismatchError("%s ran on the runtime's own clock (robot.clock: local): its times cannot be set against "
                            "a plant log" % log_path)
    true = truth_at(log, plant)
    t = log["t"]
    failsafe = log["failsafe"] > 0
    panels = input_panels(log, record_actuators(record), "f")

    fig = plt.figure(figsize=(14, 10), dpi=120)
    gs = fig.add_gridspec(3, 4, height_ratios=(1, 1, 1))
    ax_plan = fig.add_subplot(gs[0:2, 0:2])
    axes = [fig.add_subplot(gs[r, c]) for r, c in ((0, 2), (0, 3), (1, 2), (1, 3))]
    bottom = gs[2, :].subgridspec(1, len(panels))
    in_axes = [fig.add_subplot(bottom[0, i]) for i in range(len(panels))]
    for ax in axes[1:] + in_axes:
        ax.sharex(axes[0])

    # (a) plan view, the tag fixes as the runtime received them
    ax = ax_plan
    ax.plot(log["x_d"], log["y_d"], **REFERENCE)
    if "meas_tag_x" in log:
        fixes = np.isfinite(log["meas_tag_x"]) & np.isfinite(log["meas_tag_y"])
        ax.scatter(log["meas_tag_x"][fixes], log["meas_tag_y"][fixes], s=6, color="tab:orange", alpha=0.5,
                   label="AprilTag fixes", zorder=1)
    ax.plot(log["x"], log["y"], **ESTIMATE)
    ax.plot(true["x"], true["y"], **TRUTH)
    for d, style in ((log, ESTIMATE), (true, TRUTH)):
        ax.scatter(d["x"][:1], d["y"][:1], color=style["color"], marker="o", s=25, zorder=3)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("(a) path, plan view (o: start)")

    # (b)-(d) depth, pitch and heading: referenced, estimated, true
    specs = (
        (axes[0], "z", "z_d", 1.0, "(b) depth $z$", "m"),
        (axes[1], "theta", "theta_d", RAD_TO_DEG, r"(c) pitch $\theta$", "deg"),
        (axes[2], "psi", None, RAD_TO_DEG, r"(d) heading $\psi$ (unwrapped)", "deg"),
    )
    for ax, col, ref, scale, panel, unit in specs:
        est = np.unwrap(log[col]) if col == "psi" else log[col]
        tru = true[col]
        if col == "psi":
            # one branch for both: the truth's unwrapped heading moved by whole turns onto the estimate's
            first = np.flatnonzero(np.isfinite(tru))
            if first.size:
                turns = np.round((est[first[0]] - tru[first[0]]) / (2 * np.pi))
                tru = tru + 2 * np.pi * turns
        if ref is not None:
            ax.plot(t, log[ref] * scale, **REFERENCE)
        ax.plot(t, est * scale, **ESTIMATE)
        ax.plot(t, tru * scale, **TRUTH)
        if col == "z":
            ax.invert_yaxis()  # depth down
        ax.set_title(panel)
        ax.set_ylabel(unit)

    # (e) the estimate's error against the truth, and the filter's own 2-sigma of x and y
    ax = axes[3]
    colours = {"x": "tab:blue", "y": "tab:green", "z": "tab:purple"}
    for c in ("x", "y"):
        sigma = 2.0 * log["sigma_" + c]
        ax.fill_between(t, -sigma, sigma, color=colours[c], alpha=0.12, linewidth=0, label=r"$\pm 2\sigma_%s$" % c)
    for c in ("x", "y", "z"):
        ax.plot(t, log[c] - true[c], color=colours[c], linewidth=1.1, label=r"$\hat %s - %s$" % (c, c))
    ax.axhline(0.0, color="black", linewidth=0.6)
    ax.set_title(r"(e) error of the estimate")
    ax.set_ylabel("m")
    ax.legend(fontsize=7, loc="best", ncol=3, handlelength=1.2, columnspacing=0.8)
    finite = np.concatenate([np.abs(log[c] - true[c]) for c in ("x", "y", "z")])
    finite = finite[np.isfinite(finite)]
    if finite.size:
        lim = 1.15 * max(float(np.percentile(finite, 99.5)), 1e-3)
        ax.set_ylim(-lim, lim)

    # (f)-(h) inputs, commanded dashed and achieved solid
    import plot_study
    for ax, spec in zip(in_axes, panels):
        plot_study.draw_input_panel(ax, {"run": log}, ["run"], spec)
    for ax in axes + in_axes:
        if failsafe.any():
            shade_spans(ax, t, failsafe, color="tab:red", alpha=0.12)
        ax.grid(True, alpha=0.4)
    ax_plan.grid(True, alpha=0.4)
    for ax in axes[2:]:
        ax.set_xlabel("t [s]")

    handles = [Line2D([], [], **REFERENCE, label="reference"),
               Line2D([], [], **ESTIMATE, label="estimate (log.csv)"),
               Line2D([], [], **TRUTH, label="truth (plant.csv)")]
    if "meas_tag_x" in log:
        handles.append(Line2D([], [], color="tab:orange", marker="o", linestyle="", markersize=3,
                              label="AprilTag fixes"))
    handles.append(Line2D([], [], color="black", linestyle="--", linewidth=0.9, label="commanded (f-h)"))
    handles.append(Line2D([], [], color=controller_style("run", 0)[1], linewidth=1.6, label="achieved (f-h)"))
    if failsafe.any():
        handles.append(plt.Rectangle((0, 0), 1, 1, color="tab:red", alpha=0.12, label="failsafe"))
    top = 0.975
    if title:
        fig.suptitle(title, y=0.995, fontsize=12, fontweight="bold")
        top = 0.955
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, top + 0.005), ncol=len(handles),
               frameon=False, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, top - 0.02))
    return fig


def robot_title(log_path):
    """The title of a robot run's figure against its truth, from its run.json."""
    info = find_run_record(log_path, levels=0)
    if info.get("command") == "run-robot":
        return "run-robot: %s, reference %s: estimate against the simulated robot's true state" % (
            controller_style(info.get("controller", "run"))[0], reference_name(info.get("reference", "?")))
    return "robot run %s: estimate against the simulated robot's true state" % log_path


def plot_robot(log_path, plant_path, out_path, title=None):
    """Draws the figure of a robot run against the true state; returns out_path."""
    fig = figure_robot(log_path, plant_path, title=title if title is not None else robot_title(log_path))
    fig.savefig(out_path)
    plt.close(fig)
    return out_path


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log", help="run-robot's log.csv")
    parser.add_argument("plant", help="sim-robot's plant.csv of the same run")
    parser.add_argument("--out", help="figure file (default: truth.png next to the log)")
    args = parser.parse_args(argv)
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.log)), "truth.png")
    try:
        print(plot_robot(args.log, args.plant, out))
    except MismatchError as e:
        print("plot_robot: %s" % e, file=sys.stderr)
        return 2
    except LogError as e:
        print("plot_robot: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
