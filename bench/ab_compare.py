#!/usr/bin/env python3
"""Time Google Benchmark binaries against each other, alternating, and print min and median.

On a shared or virtual machine the time of one benchmark drifts by tens of per cent from minute
to minute (docs/SPEED.md). Running the binaries in turn, a few repetitions at a time, exposes each
to the same drift, and the minimum over all rounds is the figure least disturbed by it.

    python3 bench/ab_compare.py [--rounds 6] [--repetitions 3] FILTER BINARY [BINARY ...]

Example (the fast nominal simulation of two builds):

    python3 bench/ab_compare.py 'BM_FastNominal50s$' /tmp/old/rcac_bench build/bench/rcac_bench
"""
import argparse
import json
import statistics
import subprocess
import sys

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("filter", help="--benchmark_filter regular expression")
    ap.add_argument("binaries", nargs="+", help="rcac_bench executables to compare")
    ap.add_argument("--rounds", type=int, default=6, help="rounds over all binaries (default 6)")
    ap.add_argument("--repetitions", type=int, default=3, help="repetitions per binary per round (default 3)")
    a = ap.parse_args()
    times = {b: {} for b in a.binaries}
    for r in range(a.rounds):
        for b in a.binaries:
            out = subprocess.run([b, f"--benchmark_filter={a.filter}", f"--benchmark_repetitions={a.repetitions}",
                                  "--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
            for bm in json.loads(out)["benchmarks"]:
                if bm.get("run_type") == "iteration":
                    times[b].setdefault(bm["run_name"], []).append(bm["real_time"] * UNIT_NS[bm["time_unit"]])
        print(f"round {r + 1}/{a.rounds} done", file=sys.stderr)
    for b in a.binaries:
        for name, v in times[b].items():
            print(f"{b}  {name}  min {min(v) / 1e3:.2f} us  median {statistics.median(v) / 1e3:.2f} us  (n = {len(v)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
