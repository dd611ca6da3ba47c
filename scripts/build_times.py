#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Where a build's time went, from its Ninja log.

Reads BUILD_DIR/.ninja_log (the last run of each output), sums the job time of each step by
part of the project, and prints the parts with their share, the number of steps, the slowest
steps. Job time is the sum over steps of their duration: with N parallel jobs the wall time
is about job time / N. The span (first start to last end) is the build's wall time when the
whole build ran in one invocation, as a fresh build does (Ninja's times restart at each).

    scripts/build_times.py build            # the native build
    scripts/build_times.py build-sanitize --top 10
"""
import argparse
import collections
import sys
from pathlib import Path

PARTS = [
    ("tests", lambda o: "/test_" in "/" + o or o.startswith("CMakeFiles/test_")),
    ("CLI (src/app)", lambda o: "/src/app/" in o),
    ("library (src)", lambda o: o.startswith("CMakeFiles/glidetrack.dir/")),
    ("benchmarks", lambda o: "bench" in o),
    ("Python module", lambda o: "python" in o),
    ("examples", lambda o: "example" in o),
    ("fuzzers", lambda o: "fuzz" in o),
]


def part_of(output):
    for name, match in PARTS:
        if match(output):
            return name
    return "other (links, generated files)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--top", type=int, default=5, help="how many of the slowest steps to list")
    args = ap.parse_args()
    log = Path(args.build_dir) / ".ninja_log"
    try:
        lines = log.read_text().splitlines()
    except OSError as e:
        sys.exit(f"build_times: cannot read {log}: {e.strerror}")
    if not lines or not lines[0].startswith("# ninja log"):
        sys.exit(f"build_times: {log} is not a Ninja log")
    last = {}
    for line in lines[1:]:
        f = line.split("\t")
        if len(f) < 5:
            continue
        start, end, output = int(f[0]), int(f[1]), f[3]
        if start > end:
            continue
        last[output] = (start / 1000.0, end / 1000.0)
    if not last:
        sys.exit(f"build_times: {log} lists no step")
    job = collections.Counter()
    steps = collections.Counter()
    for output, (a, b) in last.items():
        job[part_of(output)] += b - a
        steps[part_of(output)] += 1
    total = sum(job.values())
    wall = max(b for _, b in last.values()) - min(a for a, _ in last.values())
    print(f"{log}: {len(last)} steps, {total:.0f} s of job time, {wall:.0f} s span")
    for name, t in job.most_common():
        print(f"  {name:32s} {t:7.0f} s  {100 * t / total:5.1f} %  {steps[name]:4d} steps")
    print(f"slowest {args.top}:")
    for output, (a, b) in sorted(last.items(), key=lambda kv: kv[1][0] - kv[1][1])[:args.top]:
        print(f"  {b - a:7.1f} s  {output}")


if __name__ == "__main__":
    main()
