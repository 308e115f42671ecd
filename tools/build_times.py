#!/usr/bin/env python3
"""Where a build's and a test run's time went, from the files Ninja and CTest leave in the build tree.

    python3 tools/build_times.py [BUILD_DIR] [--top N] [--by-target]

- build steps: BUILD_DIR/.ninja_log (start and end of each output's newest build, milliseconds); in
  a tree built once from scratch that is the whole build, and the sum is the CPU its steps took
  (with -j 2 on 2 cores the wall time is about half); in a tree built several times it mixes builds;
- tests: BUILD_DIR/Testing/Temporary/CTestCostData.txt (each test's average time over the runs this
  tree has seen, as ctest keeps it to schedule the next run: its one time after a single run);
- --by-target: the translation units' time summed per CMake target (rcac_engine, rcac_cli, ...).

docs/BUILD.md quotes its output.
"""
import argparse
import os
import re


def ninja_steps(build):
    """(seconds, output) of each step of the newest build in .ninja_log (format v5)."""
    path = os.path.join(build, ".ninja_log")
    steps = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            start, end, _mtime, output, _hash = line.rstrip("\n").split("\t")
            steps[output] = (int(end) - int(start)) / 1000.0  # a rebuilt output keeps its newest time
    return sorted(((t, o) for o, t in steps.items()), reverse=True)


def test_costs(build):
    """(seconds, name) of each test in CTestCostData.txt ("name runs average_cost" lines)."""
    path = os.path.join(build, "Testing", "Temporary", "CTestCostData.txt")
    if not os.path.exists(path):
        return []
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("---"):
                break  # the list of failed tests follows
            m = re.match(r"^(.*) (\d+) ([0-9.eE+-]+)$", line.rstrip("\n"))
            if m:
                rows.append((float(m.group(3)), m.group(1)))
    return sorted(rows, reverse=True)


def short(name):
    return re.sub(r"boost::multiprecision::number<boost::multiprecision::backends::cpp_bin_float<50u.*>>", "mp50>", name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build", nargs="?", default="build")
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("--by-target", action="store_true", help="also sum the translation units per CMake target")
    a = ap.parse_args()
    steps = ninja_steps(a.build)
    units = [(t, o) for t, o in steps if o.endswith(".o")]
    print(f"build steps: {len(steps)}, {sum(t for t, _ in steps):.0f} s in all; "
          f"{len(units)} translation units, {sum(t for t, _ in units):.0f} s")
    print(f"slowest {a.top} translation units (s):")
    for t, o in units[: a.top]:
        print(f"  {t:7.1f}  {o}")
    if a.by_target:
        per = {}
        for t, o in units:
            m = re.search(r"CMakeFiles/([^/]+)\.dir/", o)
            n, s = per.get(m.group(1) if m else "?", (0, 0.0))
            per[m.group(1) if m else "?"] = (n + 1, s + t)
        print("translation units per target (s):")
        for name, (n, s) in sorted(per.items(), key=lambda kv: -kv[1][1]):
            print(f"  {s:7.1f}  {name} ({n} units)")
    tests = test_costs(a.build)
    if tests:
        print(f"tests with a recorded time: {len(tests)}, {sum(t for t, _ in tests):.0f} s in all (their last runs)")
        print(f"slowest {a.top} tests (s):")
        for t, n in tests[: a.top]:
            print(f"  {t:7.2f}  {short(n)}")


if __name__ == "__main__":
    main()
