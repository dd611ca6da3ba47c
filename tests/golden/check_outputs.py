#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The bytes of every shipped run, against a committed manifest.

Runs every shipped open-loop scenario and study, the tracking benchmark's test split, `identify miniglider_synthetic`
and a stepped robot run (sim-robot sim_tank with run-robot run_eq21), and compares the SHA-256
of every output file with tests/data/golden/manifest.txt. A change to the loop that moves any
number of any of these runs fails here, naming the files.

Left out of the comparison: run.json (wall time, paths, the commit), the robot runs' events.log
(wall times and the port), the figures (drawn by Python; their data are the CSV files beside
them), and what measures the machine rather than the run: the wall-clock columns of the robot
runtime's log (t_wall, t_unix, compute) and of the swarm's convergence.csv (elapsed_s), and the wall time
in the identification report. Every other byte of these runs is a function of the configs alone
(docs/robot.md, "Shared clock").

    check_outputs.py --glidetrack build/glidetrack            # compare
    check_outputs.py --glidetrack build/glidetrack --update   # rewrite the manifest
"""
import argparse
import csv
import hashlib
import io
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
MANIFEST = HERE.parent / "data" / "golden" / "manifest.txt"

SCENARIOS = ["straight_glide", "tail_spiral"]
STUDIES = ["paper_simulation", "robustness_hydrodynamics", "yaw_gain_sweep", "paper_experiment",
           "experiment_error_budget"]
FIGURES = {".png", ".pdf", ".svg"}
WALL_COLUMNS = {"t_wall", "t_unix", "compute", "elapsed_s"}
WALL_TIME_TEXT = re.compile(rb" Wall time [0-9.]+ s\.")


def data_dir_of(glidetrack):
    """The folder the CLI finds config/ in (its build tree's or install's share/glidetrack)."""
    env = os.environ.get("GLIDETRACK_DATA_DIR")
    if env:
        return os.path.realpath(env)
    return os.path.realpath(os.path.join(os.path.dirname(glidetrack), "share", "glidetrack")) \
        if os.path.isdir(os.path.join(os.path.dirname(glidetrack), "share", "glidetrack")) \
        else os.path.realpath(os.path.join(os.path.dirname(glidetrack), "..", "share", "glidetrack"))


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"check_outputs: {' '.join(map(str, cmd))} exited {r.returncode}:\n{r.stderr}")
    return r


def robot_run(glidetrack, out):
    port_file = out / "port"
    server = subprocess.Popen([glidetrack, "sim-robot", "sim_tank", "--port", "0", "--port-file", str(port_file),
                               "--out", str(out / "server"), "--quiet", "--lifetime", "600"])
    try:
        deadline = time.monotonic() + 60.0
        while not (port_file.exists() and port_file.read_text().strip()):
            if server.poll() is not None or time.monotonic() > deadline:
                sys.exit("check_outputs: sim-robot did not start")
            time.sleep(0.01)
        run([glidetrack, "run-robot", "run_eq21", "--port", port_file.read_text().strip(),
             "--out", str(out / "runtime"), "--quiet"])
    finally:
        server.send_signal(signal.SIGTERM)
        server.wait(timeout=60)
    port_file.unlink()


def produce(glidetrack, out):
    for s in SCENARIOS:
        run([glidetrack, "simulate", s, "--out", str(out / "simulate" / s), "--quiet"])
    for s in STUDIES:
        run([glidetrack, "study", s, "--out", str(out / "study" / s), "--quiet", "--no-plots"])
    run([glidetrack, "benchmark", "tracking", "--split", "test", "--out", str(out / "benchmark_test"), "--quiet",
         "--no-plots"])
    run([glidetrack, "identify", "miniglider_synthetic", "--out", str(out / "identify"), "--quiet", "--no-plots"])
    robot_run(glidetrack, out / "robot")


def digest(path, data_dir):
    # Reports name the config file they ran by its path, which is the checkout's own.
    data = path.read_bytes().replace(data_dir.encode(), b"<data>")
    if path.name == "report.md":
        data = WALL_TIME_TEXT.sub(b"", data)
    if (path.name == "log.csv" and path.parent.name == "runtime") or path.name == "convergence.csv":
        rows = list(csv.reader(io.StringIO(data.decode())))
        keep = [i for i, name in enumerate(rows[0]) if name not in WALL_COLUMNS]
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        for r in rows:
            w.writerow([r[i] for i in keep])
        data = buf.getvalue().encode()
    return hashlib.sha256(data).hexdigest()


def manifest_of(out, data_dir):
    lines = []
    for p in sorted(out.rglob("*")):
        if not p.is_file() or p.name in ("run.json", "events.log") or p.suffix in FIGURES:
            continue
        lines.append(f"{digest(p, data_dir)}  {p.relative_to(out).as_posix()}")
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--glidetrack", required=True)
    ap.add_argument("--update", action="store_true")
    ap.add_argument("--keep", help="write the outputs here instead of a temporary directory")
    ap.add_argument("--outputs", help="compare the outputs already in this directory; run nothing")
    a = ap.parse_args()
    glidetrack = os.path.abspath(a.glidetrack)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(a.outputs or a.keep or tmp)
        if not a.outputs:
            produce(glidetrack, out)
        got = manifest_of(out, data_dir_of(glidetrack))
    if a.update:
        MANIFEST.parent.mkdir(parents=True, exist_ok=True)
        MANIFEST.write_text("\n".join(got) + "\n")
        print(f"check_outputs: wrote {len(got)} entries to {MANIFEST}")
        return
    want = MANIFEST.read_text().splitlines()
    want_map = {l.split("  ", 1)[1]: l.split("  ", 1)[0] for l in want}
    got_map = {l.split("  ", 1)[1]: l.split("  ", 1)[0] for l in got}
    changed = sorted(k for k in want_map if k in got_map and want_map[k] != got_map[k])
    missing = sorted(k for k in want_map if k not in got_map)
    extra = sorted(k for k in got_map if k not in want_map)
    for title, names in (("changed", changed), ("missing", missing), ("new", extra)):
        if names:
            print(f"check_outputs: {len(names)} {title}:")
            for n in names[:40]:
                print(f"  {n}")
    if changed or missing or extra:
        sys.exit(1)
    print(f"check_outputs: all {len(want_map)} outputs have their manifest's bytes")


if __name__ == "__main__":
    main()
