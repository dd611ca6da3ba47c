#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figure of a run's state and inputs: an open-loop run of `glidetrack simulate` (DIR/log.csv)
or the true state of `glidetrack sim-robot`'s plant (DIR/plant.csv, in closed loop with the
runtime that commanded it), any log with the base columns

    t, x, y, z, phi, theta, psi, v1, v2, v3, w1, w2, w3, m0, rp1, [delta | gamma,] m0_cmd, rp1_cmd, ...

(the steering input of the vehicle, if it has one, achieved and commanded: the tail angle
delta, or the roll gamma of the movable mass of a glider that turns by rolling it).

Panels: (a) the 3-D path, depth down; (b) depth z and the horizontal distance travelled;
(c) roll phi and pitch theta; (d) heading psi, unwrapped; (e) speed V with the angle of
attack alpha and the sideslip beta; (f) the body rates w1..w3; (g)-(i) the inputs r_p1, m0
and the steering input, commanded (dashed) against achieved (solid). Angles and rates are
plotted in degrees, r_p1 in mm (cm beyond 10 cm), m0 in g (kg beyond 100 g) and V in cm/s;
the log is SI with angles in radians. The units follow the actuator ranges the run.json
beside the log records, which --show-limits draws (grey dotted).

    scripts/plot_simulate.py LOG.csv [--out FIGURE.png] [--show-limits]

for example, after `glidetrack simulate straight_glide --out out/straight_glide`:

    /usr/bin/python3 scripts/plot_simulate.py out/straight_glide/log.csv --out out/straight_glide.pdf

From Python, plot_simulate(log, out_path) draws one figure (figure_simulate(log) returns it).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import (BASE_COLUMNS, RAD_TO_DEG, LogError, input_panels, np, plt, read_log,  # noqa: E402
                         run_actuators, warn_unknown_limits)


def _unwrap(angle):
    return np.unwrap(angle) if angle.size else angle


def plot_simulate(log, out_path, title=None, show_limits=False, actuators=None):
    """Draws the figure of one open-loop run. log: a path or a dict of columns (read_log).
    actuators: input column -> actuator range [SI] (plot_common.record_actuators); by default
    those the run.json beside a log path records, none for a log dict."""
    fig = figure_simulate(log, title=title, show_limits=show_limits, actuators=actuators)
    fig.savefig(out_path)
    plt.close(fig)
    return out_path


def figure_simulate(log, title=None, show_limits=False, actuators=None):
    """The figure of plot_simulate(), not yet written; the caller closes it."""
    d = read_log(log, required=BASE_COLUMNS) if isinstance(log, str) else log
    if actuators is None:
        actuators = run_actuators(log) if isinstance(log, str) else {}
    panels = input_panels(d, actuators, "g")
    if show_limits:
        warn_unknown_limits(panels, log if isinstance(log, str) else "figure")
    t = d["t"]
    fig = plt.figure(figsize=(14, 10), dpi=120)
    gs = fig.add_gridspec(3, 4)
    ax3d = fig.add_subplot(gs[0:2, 0:2], projection="3d")
    ax3d.plot(d["x"], d["y"], d["z"], color="tab:blue", linewidth=1.4)
    ax3d.scatter(d["x"][:1], d["y"][:1], d["z"][:1], color="tab:blue", marker="o", s=25)
    spans = np.array([np.ptp(d[c]) for c in ("x", "y", "z")], dtype=float)
    largest = max(spans.max(), 1e-6)
    spans = np.maximum(spans, 0.35 * largest)
    centres = [0.5 * (np.min(d[c]) + np.max(d[c])) for c in ("x", "y", "z")]
    ax3d.set_xlim(centres[0] - spans[0] / 2, centres[0] + spans[0] / 2)
    ax3d.set_ylim(centres[1] - spans[1] / 2, centres[1] + spans[1] / 2)
    ax3d.set_zlim(centres[2] + spans[2] / 2, centres[2] - spans[2] / 2)  # depth down
    ax3d.set_box_aspect(tuple(spans / largest))
    ax3d.set_xlabel("x [m]", labelpad=10)
    ax3d.set_ylabel("y [m]", labelpad=10)
    ax3d.set_zlabel("z, depth [m]", labelpad=8)
    ax3d.set_title("(a) path (o: start)")

    # The body rates take the bottom row's first cell, the inputs the rest; with fewer than
    # three inputs (a vehicle without a steering actuator) the body rates widen to the left.
    rates_cell = gs[2, 0:4 - len(panels)] if len(panels) < 3 else gs[2, 0]
    axes = [fig.add_subplot(gs[r, c]) for r, c in ((0, 2), (0, 3), (1, 2), (1, 3))] + [fig.add_subplot(rates_cell)]
    in_axes = [fig.add_subplot(gs[2, c]) for c in range(4 - len(panels), 4)]
    for ax in axes[1:] + in_axes:
        ax.sharex(axes[0])

    ax = axes[0]
    ax.plot(t, d["z"], color="tab:blue", label="depth z")
    ax.plot(t, np.hypot(d["x"] - d["x"][0], d["y"] - d["y"][0]), color="tab:green", label="horizontal distance")
    ax.set_title("(b) depth and horizontal distance")
    ax.set_ylabel("m")
    ax.legend(fontsize=8, loc="best")

    ax = axes[1]
    ax.plot(t, d["phi"] * RAD_TO_DEG, color="tab:blue", label=r"roll $\phi$")
    ax.plot(t, d["theta"] * RAD_TO_DEG, color="tab:orange", label=r"pitch $\theta$")
    ax.set_title("(c) roll and pitch")
    ax.set_ylabel("deg")
    ax.legend(fontsize=8, loc="best")

    ax = axes[2]
    ax.plot(t, _unwrap(d["psi"]) * RAD_TO_DEG, color="tab:green")
    ax.set_title(r"(d) heading $\psi$ (unwrapped)")
    ax.set_ylabel("deg")

    ax = axes[3]
    v1, v2, v3 = d["v1"], d["v2"], d["v3"]
    V = np.sqrt(v1 * v1 + v2 * v2 + v3 * v3)
    alpha = np.arctan2(v3, v1)
    beta = np.arcsin(np.clip(np.divide(v2, V, out=np.zeros_like(V), where=V > 0), -1.0, 1.0))
    # Two scales on one panel; the axis labels name the curves, as a legend would cover one.
    ax.plot(t, V * 100.0, color="black")
    ax.set_ylabel("speed V (black) [cm/s]")
    ax2 = ax.twinx()
    ax2.plot(t, alpha * RAD_TO_DEG, color="tab:red")
    ax2.plot(t, beta * RAD_TO_DEG, color="tab:purple")
    ax2.set_ylabel(r"$\alpha$ (red), $\beta$ (purple) [deg]")
    ax.set_title(r"(e) speed, attack $\alpha$, sideslip $\beta$")

    ax = axes[4]
    for c, colour in (("w1", "tab:blue"), ("w2", "tab:orange"), ("w3", "tab:green")):
        ax.plot(t, d[c] * RAD_TO_DEG, color=colour, label=r"$\omega_%s$" % c[1])
    ax.set_title(r"(f) body rates $\omega_1, \omega_2, \omega_3$")
    ax.set_ylabel("deg/s")
    ax.set_xlabel("t [s]")
    ax.legend(fontsize=8, loc="best")

    for ax, (c, panel, unit, scale, limits) in zip(in_axes, panels):
        # achieved first, the command dashed on top, so both show where they coincide
        ax.plot(t, d[c] * scale, color="tab:blue", linewidth=2.0, label="achieved")
        ax.plot(t, d[c + "_cmd"] * scale, color="tab:red", linestyle="--", linewidth=1.2, label="commanded")
        if show_limits and limits is not None:
            for bound in limits:
                ax.axhline(bound, color="grey", linewidth=0.8, linestyle=":")
        ax.set_title(panel)
        ax.set_ylabel(unit)
        ax.set_xlabel("t [s]")
        ax.legend(fontsize=8, loc="best")
    for ax in axes + in_axes:
        ax.grid(True, alpha=0.4)
    for ax in axes[2:4]:
        ax.set_xlabel("t [s]")
    top = 0.975
    if title:
        fig.suptitle(title, y=0.995, fontsize=13, fontweight="bold")
        top = 0.96
    fig.tight_layout(rect=(0, 0, 1, top))
    return fig


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log", help="a log with the base columns (simulate's log.csv, sim-robot's plant.csv)")
    parser.add_argument("--out", help="figure file (default: the log's name with .png)")
    parser.add_argument("--show-limits", action="store_true",
                        help="draw the actuator ranges the run.json beside the log records")
    args = parser.parse_args(argv)
    out = args.out or os.path.splitext(args.log)[0] + ".png"
    try:
        print(plot_simulate(args.log, out, title=os.path.basename(os.path.dirname(os.path.abspath(args.log))),
                            show_limits=args.show_limits))
    except LogError as e:
        print("plot_simulate: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
