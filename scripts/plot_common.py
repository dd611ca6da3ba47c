# SPDX-License-Identifier: BSD-3-Clause
"""Shared helpers for the glidetrack figure scripts: reading simulation logs and the run.json
beside them, the input panels of any vehicle (its actuators' ranges and units that suit them:
angles in degrees, r_p1 in mm or cm, m0 in g or kg) and the controller styles.

Logs are the CSV files written by the simulation (one header line, SI units, radians).
Only python3, numpy and matplotlib (Debian 12: python3-numpy, python3-matplotlib) are used.
"""
import json
import os
import sys

try:
    import numpy as np
    import matplotlib
except ImportError:  # a python3 on PATH other than Debian's: try Debian's packages
    sys.path.append("/usr/lib/python3/dist-packages")
    try:
        import numpy as np
        import matplotlib
    except ImportError as e:
        sys.exit("plot: needs numpy and matplotlib (Debian: apt-get install python3-numpy "
                 "python3-matplotlib; run with /usr/bin/python3): %s" % e)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

# Columns every log of a simulation carries (SI units, angles in rad; loop/log_layout.h): t,
# the state of Eq. (1), and the inputs of every vehicle, achieved and commanded. The inputs of
# its steering actuator, if it has one, follow: delta and delta_cmd (a tail) or gamma and
# gamma_cmd (the roll of the movable mass), and are not required.
STATE_NAMES = ("x", "y", "z", "phi", "theta", "psi", "v1", "v2", "v3", "w1", "w2", "w3")
BASE_COLUMNS = ("t",) + STATE_NAMES + ("m0", "rp1", "m0_cmd", "rp1_cmd")
# ... and every tracking log (reference and tracking errors).
LOG_COLUMNS = BASE_COLUMNS + ("x_d", "y_d", "z_d", "theta_d", "e_rho", "e_z", "e_theta", "xi", "e_psi")

# The inputs a log may hold, in the order the figures draw them: the movable-mass shift and the
# net buoyancy, then the steering input (column -> panel title without its letter).
INPUT_TITLES = {
    "rp1": r"movable mass $r_{p1}$",
    "m0": r"net buoyancy $m_0$",
    "delta": r"tail angle $\delta$",
    "gamma": r"roll of the movable mass $\gamma$",
}
# The plot units of each input, (name, factor from SI), smallest first: an input is drawn in
# the first unit in which its range (or, not knowing the range, its values) stays below
# UNIT_LIMIT in magnitude, else in the last. The Miniglider's m0 of +-28 g and r_p1 of +-56 mm
# stay in g and mm, as does Seawing's r_p1 of +-50 mm; Seawing's m0 of +-0.5 kg goes to kg,
# ROGUE's r_p1 of +-10 cm to cm.
INPUT_UNITS = {
    "rp1": (("mm", 1e3), ("cm", 1e2)),
    "m0": (("g", 1e3), ("kg", 1.0)),
    "delta": (("deg", 180.0 / np.pi),),
    "gamma": (("deg", 180.0 / np.pi),),
}
UNIT_LIMIT = 100.0

# Controller directory name -> (short name for crowded axes, the paper's name, colour).
CONTROLLERS = {
    "proposed": ("proposed", "proposed backstepping", "tab:blue"),
    "baseline": ("baseline", "baseline backstepping", "tab:orange"),
    "pid": ("PID", "PID", "tab:green"),
    "recommended": ("recommended", "recommended design", "tab:red"),
}

# Trajectory key of the shipped studies -> the reference's name in the paper.
REFERENCE_NAMES = {
    "eq21": "Eq. (21)",
    "eq22": "Eq. (22)",
    "linear": "linear glide (Sec. 4.2)",
    "sawtooth": "sawtooth-like glide (Sec. 4.2)",
}
CONTROLLER_ORDER = ("proposed", "baseline", "pid", "recommended")
EXTRA_COLOURS = ("tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")

RAD_TO_DEG = 180.0 / np.pi
KG_TO_G = 1e3
M_TO_MM = 1e3


class LogError(RuntimeError):
    """A log that cannot be plotted: missing file or column, or non-numeric data."""


def read_log(path, required=LOG_COLUMNS):
    """Reads a log into a dict of column name -> 1-D float array. Raises LogError naming the
    file if it is missing, empty, or lacks one of the required columns."""
    if not os.path.isfile(path):
        if os.path.exists(path):
            raise LogError("%s: expected a regular file, got a directory or a special file (a pipe, a device)" % path)
        raise LogError("%s: no such file" % path)
    with open(path) as f:
        header = f.readline().strip().split(",")
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except ValueError as e:
        raise LogError("%s: not a numeric CSV log: %s" % (path, e))
    if data.shape[0] == 0:
        raise LogError("%s: the log has no rows" % path)
    if data.shape[1] != len(header):
        raise LogError("%s: %d header columns but %d data columns" % (path, len(header), data.shape[1]))
    missing = [c for c in required if c not in header]
    if missing:
        raise LogError("%s: missing column(s) %s" % (path, ", ".join(missing)))
    return {name: data[:, i] for i, name in enumerate(header)}


def find_run_record(path, levels=3):
    """The run.json of the command that wrote `path` (a log or an output directory): the first
    one in the log's directory (or the directory itself) or in up to `levels` directories above
    it (a study's DIR/<trajectory>/<controller>/, an experiment's .../trial_<k>/, a benchmark's
    DIR/worst/<case>/<controller>/). {} if there is none or it cannot be read."""
    d = os.path.abspath(path)
    if not os.path.isdir(d):
        d = os.path.dirname(d)
    for _ in range(levels + 1):
        candidate = os.path.join(d, "run.json")
        if os.path.isfile(candidate):
            try:
                with open(candidate) as f:
                    record = json.load(f)
                return record if isinstance(record, dict) else {}
            except (OSError, ValueError):
                return {}
        parent = os.path.dirname(d)
        if parent == d:
            break
        d = parent
    return {}


def record_actuators(record):
    """{input column: (min, max)} in SI units from a run.json's `actuators` (each input of the
    run's vehicle with its range), {} if it records none."""
    out = {}
    for name, entry in (record.get("actuators") or {}).items():
        try:
            lo, hi = float(entry["min"]), float(entry["max"])
        except (KeyError, TypeError, ValueError):
            continue
        if np.isfinite(lo) and np.isfinite(hi) and lo < hi:
            out[name] = (lo, hi)
    return out


def record_tank(record):
    """((x_min, x_max), (y_min, y_max), (z_min, z_max)) of the water of an experiment's tank from
    a run.json's `tank` (origin at the centre of the surface, z down), or None if it has none."""
    tank = record.get("tank")
    try:
        length, width, depth = float(tank["length"]), float(tank["width"]), float(tank["depth"])
    except (KeyError, TypeError, ValueError):
        return None
    return ((-length / 2, length / 2), (-width / 2, width / 2), (0.0, depth))


def run_actuators(path):
    """The actuator ranges (record_actuators) the run.json of `path` records (find_run_record)."""
    return record_actuators(find_run_record(path))


def input_columns(logs):
    """The inputs every log of `logs` (a log dict or a sequence of them) holds achieved and
    commanded, in the order the figures draw them (INPUT_TITLES)."""
    if isinstance(logs, dict):
        logs = [logs]
    return [c for c in INPUT_TITLES if all(c in log and c + "_cmd" in log for log in logs)]


def input_unit(column, limits=None, values=None):
    """(unit, factor from SI) in which to draw an input (INPUT_UNITS): chosen from its actuator
    range (min, max) [SI] when known, else from the largest finite magnitude of `values`."""
    units = INPUT_UNITS[column]
    if limits is not None:
        magnitude = max(abs(limits[0]), abs(limits[1]))
    else:
        v = np.abs(np.asarray(values if values is not None else [], dtype=float))
        v = v[np.isfinite(v)]
        magnitude = float(v.max()) if v.size else 0.0
    for unit, factor in units:
        if magnitude * factor < UNIT_LIMIT:
            return unit, factor
    return units[-1]


def input_panels(logs, actuators, first_letter):
    """The input panels of a figure of `logs` (a log dict or a sequence of them), one per input
    they hold (input_columns), lettered from `first_letter`: (column, title, unit, factor from
    SI, actuator range in plot units or None). `actuators` maps a column to its range [SI]
    (record_actuators); an input without one gets its unit from the achieved values."""
    if isinstance(logs, dict):
        logs = [logs]
    columns = input_columns(logs)
    if actuators and set(actuators) != set(columns):
        actuators = {}  # the record of a run of another vehicle: its ranges are not these inputs'
    panels = []
    for k, col in enumerate(columns):
        limits = actuators.get(col) if actuators else None
        values = np.concatenate([np.asarray(log[col], dtype=float) for log in logs]) if limits is None else None
        unit, factor = input_unit(col, limits, values)
        scaled = None if limits is None else (limits[0] * factor, limits[1] * factor)
        panels.append((col, "(%s) %s" % (chr(ord(first_letter) + k), INPUT_TITLES[col]), unit, factor, scaled))
    return panels


def warn_unknown_limits(panels, what):
    """For --show-limits: says on stderr which inputs of `what` (input_panels()) have no
    recorded range to draw."""
    unknown = [p[0] for p in panels if p[4] is None]
    if unknown:
        print("plot: %s: no run.json records the range of %s; --show-limits draws none" % (what, ", ".join(unknown)),
              file=sys.stderr)


def controller_style(name, index=0):
    """(legend label, colour) for a controller directory name: the paper's name for its three
    controllers and the recommended design, the preset name (underscores as spaces) for any other."""
    if name in CONTROLLERS:
        _, full, colour = CONTROLLERS[name]
        return full, colour
    return name.replace("_", " "), EXTRA_COLOURS[index % len(EXTRA_COLOURS)]


def controller_short(name):
    """Short name of a controller for crowded axes (bar-chart ticks)."""
    return CONTROLLERS[name][0] if name in CONTROLLERS else name.replace("_", " ")


def reference_name(key):
    """The paper's name of a study's trajectory key, or the key itself."""
    return REFERENCE_NAMES.get(key, key)


def ordered_controllers(names):
    """The paper's controllers first, in the paper's order, then any others alphabetically."""
    known = [c for c in CONTROLLER_ORDER if c in names]
    return known + sorted(n for n in names if n not in CONTROLLERS)


# Extra columns of an experiment-study trial log (after LOG_COLUMNS): the estimate (same
# 12 state names with _hat), the sensor samples of the cycle (NaN when none arrived), the
# estimator's health and the water current (inertial, m/s).
EXPERIMENT_COLUMNS = LOG_COLUMNS + tuple(n + "_hat" for n in STATE_NAMES) + (
    "imu_phi", "imu_theta", "imu_psi", "depth_meas", "tag_count", "tag_x", "tag_y", "tag_z", "tag_psi",
    "dead_reckoning", "time_since_tag", "current_x", "current_y", "current_z")


def rotation_zyx(phi, theta, psi):
    """Body-to-inertial rotation matrices R = Rz(psi) Ry(theta) Rx(phi) (ZYX Euler angles,
    rad) for arrays of angles: returns an array of shape (N, 3, 3)."""
    phi, theta, psi = (np.atleast_1d(np.asarray(a, dtype=float)) for a in (phi, theta, psi))
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    r = np.empty(phi.shape + (3, 3))
    r[:, 0, 0] = cp * ct
    r[:, 0, 1] = cp * st * sf - sp * cf
    r[:, 0, 2] = cp * st * cf + sp * sf
    r[:, 1, 0] = sp * ct
    r[:, 1, 1] = sp * st * sf + cp * cf
    r[:, 1, 2] = sp * st * cf - cp * sf
    r[:, 2, 0] = -st
    r[:, 2, 1] = ct * sf
    r[:, 2, 2] = ct * cf
    return r


def body_to_inertial(phi, theta, psi, v1, v2, v3):
    """R(phi, theta, psi) v_B for arrays of angles and body-frame components: returns the
    inertial components as an array of shape (N, 3)."""
    v = np.stack([np.atleast_1d(np.asarray(a, dtype=float)) for a in (v1, v2, v3)], axis=-1)
    return np.einsum("nij,nj->ni", rotation_zyx(phi, theta, psi), v)


def true_spans(t, mask):
    """(t_start, t_end) of each run of consecutive True samples of mask. A sample stands for
    the interval up to the next one, so a span ends at the first sample after the run (or at
    the last sample)."""
    t = np.asarray(t, dtype=float)
    m = np.asarray(mask, dtype=bool)
    spans = []
    if m.size == 0:
        return spans
    edges = np.flatnonzero(np.diff(m.astype(np.int8)))
    starts = ([0] if m[0] else []) + [i + 1 for i in edges if not m[i]]
    ends = [i + 1 for i in edges if m[i]] + ([m.size - 1] if m[-1] else [])
    for s, e in zip(starts, ends):
        spans.append((t[s], t[min(e, m.size - 1)]))
    return spans


def shade_spans(ax, t, mask, **style):
    """Shades ax over every run of True samples of mask (see true_spans); returns the count."""
    kw = dict(color="0.85", alpha=0.6, linewidth=0, zorder=0)
    kw.update(style)
    spans = true_spans(t, mask)
    for s, e in spans:
        ax.axvspan(s, e, **kw)
    return len(spans)


def rms(values):
    """Root mean square of the finite entries of values (NaN if there are none)."""
    a = np.asarray(values, dtype=float)
    a = a[np.isfinite(a)]
    return float(np.sqrt(np.mean(a * a))) if a.size else float("nan")


def draw_paths_3d(ax3d, logs, names, linewidth=1.4):
    """Draws each controller's 3-D path (start marked) and the reference on top, taken from the
    first log. Returns the legend handles and the x, y, z samples drawn, for axis scaling."""
    from matplotlib.lines import Line2D
    ref = logs[names[0]]
    xs, ys, zs = [ref["x_d"]], [ref["y_d"]], [ref["z_d"]]
    handles = [Line2D([], [], color="black", linestyle="--", linewidth=1.6, label="reference")]
    for i, name in enumerate(names):
        log = logs[name]
        label, colour = controller_style(name, i)
        ax3d.plot(log["x"], log["y"], log["z"], color=colour, linewidth=linewidth)
        ax3d.scatter(log["x"][:1], log["y"][:1], log["z"][:1], color=colour, marker="o", s=25)
        xs.append(log["x"])
        ys.append(log["y"])
        zs.append(log["z"])
        handles.append(Line2D([], [], color=colour, linewidth=1.6, label=label))
    # The reference goes on top, so it stays visible where the paths converge onto it.
    ax3d.plot(ref["x_d"], ref["y_d"], ref["z_d"], color="black", linestyle="--", linewidth=1.6)
    ax3d.scatter(ref["x_d"][:1], ref["y_d"][:1], ref["z_d"][:1], color="black", marker="o", s=25)
    return handles, np.concatenate(xs), np.concatenate(ys), np.concatenate(zs)
