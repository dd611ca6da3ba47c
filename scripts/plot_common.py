"""Shared helpers for the glidetrack figure scripts: reading simulation logs, unit
conversion for plotting (angles in degrees, r_p1 in mm, m0 in g) and the controller styles.

Logs are the CSV files written by the simulation (one header line, SI units, radians).
Only python3, numpy and matplotlib (Debian 12: python3-numpy, python3-matplotlib) are used.
"""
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

# Columns every tracking log carries (SI units, angles in rad).
LOG_COLUMNS = (
    "t,x,y,z,phi,theta,psi,v1,v2,v3,w1,w2,w3,m0,rp1,delta,m0_cmd,rp1_cmd,delta_cmd,"
    "x_d,y_d,z_d,theta_d,e_rho,e_z,e_theta,xi,e_psi").split(",")

# Controller directory name -> (short name used in the paper's legends, full name, colour).
CONTROLLERS = {
    "proposed": ("prop", "proposed backstepping", "tab:blue"),
    "baseline": ("bc", "baseline backstepping", "tab:orange"),
    "pid": ("pid", "PID", "tab:green"),
}
CONTROLLER_ORDER = ("proposed", "baseline", "pid")
EXTRA_COLOURS = ("tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")

RAD_TO_DEG = 180.0 / np.pi
KG_TO_G = 1e3
M_TO_MM = 1e3


class LogError(RuntimeError):
    """A log that cannot be plotted: missing file or column, or non-numeric data."""


def read_log(path, required=LOG_COLUMNS):
    """Reads a log into a dict of column name -> 1-D float array. Raises LogError naming the
    file if it is missing, empty, or lacks one of the required columns."""
    if not os.path.isfile(path):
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


def controller_style(name, index=0):
    """(legend label, colour) for a controller directory name."""
    if name in CONTROLLERS:
        short, full, colour = CONTROLLERS[name]
        return "%s (%s)" % (short, full), colour
    return name, EXTRA_COLOURS[index % len(EXTRA_COLOURS)]


def ordered_controllers(names):
    """The paper's controllers first, in the paper's order, then any others alphabetically."""
    known = [c for c in CONTROLLER_ORDER if c in names]
    return known + sorted(n for n in names if n not in CONTROLLERS)
