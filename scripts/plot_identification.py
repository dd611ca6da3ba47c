#!/usr/bin/env python3
"""Figures of a `glidetrack identify` run (docs/identification.md).

    plot_identification.py DIR

reads DIR/convergence.csv, DIR/logs.txt, DIR/logs.csv and DIR/overlay_<log>.csv and writes
    DIR/convergence.png      best and median cost of the swarm against iteration
    DIR/overlay_<log>.png    measured, start-vehicle and identified-vehicle states of each log
Angles are plotted in degrees. Only python3, numpy and matplotlib are used.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import RAD_TO_DEG, np, plt  # noqa: E402  (numpy, matplotlib with the Agg backend)

CHANNELS = [("x", "x [m]", 1.0), ("y", "y [m]", 1.0), ("z", "z (depth) [m]", 1.0),
            ("phi", "roll phi [deg]", RAD_TO_DEG), ("theta", "pitch theta [deg]", RAD_TO_DEG),
            ("psi", "yaw psi [deg]", RAD_TO_DEG),
            ("w1", "w1 [rad/s]", 1.0), ("w2", "w2 [rad/s]", 1.0), ("w3", "w3 [rad/s]", 1.0)]


def read_csv(path):
    if not os.path.isfile(path):
        sys.exit("plot_identification: %s: no such file" % path)
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
    if data.size == 0:
        sys.exit("plot_identification: %s: no rows" % path)
    return {name: data[:, i] for i, name in enumerate(header)}


def plot_convergence(out):
    c = read_csv(os.path.join(out, "convergence.csv"))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.semilogy(c["iteration"], c["median_cost"], color="tab:gray", label="median of the swarm")
    ax.semilogy(c["iteration"], c["best_cost"], color="tab:blue", lw=2, label="best so far")
    ax.set_xlabel("iteration")
    ax.set_ylabel("cost J (mean weighted squared error per sample)")
    ax.set_title("Particle swarm convergence (%d evaluations, %.1f s)" % (c["evaluations"][-1], c["elapsed_s"][-1]))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "convergence.png"), dpi=120)
    plt.close(fig)


def angle_series(v, is_angle):
    if not is_angle:
        return v
    good = np.isfinite(v)
    u = v.copy()
    u[good] = np.unwrap(v[good])
    return u


def plot_overlay(out, name, holdout):
    d = read_csv(os.path.join(out, "overlay_%s.csv" % name))
    t = d["t"] - d["t"][0]
    fig, axes = plt.subplots(3, 3, figsize=(13, 8.5), sharex=True)
    for ax, (c, label, scale) in zip(axes.flat, CHANNELS):
        is_angle = c in ("phi", "theta", "psi")
        meas = angle_series(d[c + "_meas"], is_angle)
        if np.isfinite(meas).any():
            ax.plot(t, scale * meas, ".", ms=2, color="tab:gray", alpha=0.6, label="measured")
        ax.plot(t, scale * angle_series(d[c + "_start"], is_angle), "--", color="tab:orange", lw=1.2,
                label="start vehicle")
        ax.plot(t, scale * angle_series(d[c + "_id"], is_angle), "-", color="tab:blue", lw=1.5,
                label="identified vehicle")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        if c == "z":
            ax.invert_yaxis()
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    axes[0, 0].legend(loc="best", fontsize=8)
    note = ""
    if not np.isfinite(d["x_start"]).any():
        note = " (start vehicle: no replay, it has no steady glide for the log's initial inputs)"
    fig.suptitle("%s (%s): measured and replayed states%s" % (name, "held out" if holdout else "fitted", note))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "overlay_%s.png" % name), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    plot_convergence(out)
    names_path = os.path.join(out, "logs.txt")
    if not os.path.isfile(names_path):
        sys.exit("plot_identification: %s: no such file" % names_path)
    with open(names_path) as f:
        names = [line.strip() for line in f if line.strip()]
    holdout = read_csv(os.path.join(out, "logs.csv"))["holdout"]
    for name, h in zip(names, np.atleast_1d(holdout)):
        plot_overlay(out, name, h > 0.5)
    print("plots written to %s" % out)


if __name__ == "__main__":
    main()
