#!/usr/bin/env python3
"""Certified digits of each golden trace, per channel family, from its manifest and trace.

The manifest's certification gives, per channel, max |golden - mp100 rerun|. Relative to the
channel itself that is meaningless for channels that are zero in exact arithmetic (their golden
values are rounding noise ~1e-45), so digits are measured against the largest |value| of the
channel's family (R_B, omega, theta, z, u, ...), at least 1e-3, as in tests/golden_limits.hpp.
Usage: python3 tools/golden_digits.py [golden/DIR ...]   (default: every golden trace)
"""
import csv, glob, json, math, os, re, sys

def family(name):
    return re.sub(r'_[0-9]+', '', name)

def main(dirs):
    print("| trace | samples | certified digits (min over channels) | worst channel | theta digits |")
    print("|---|---|---|---|---|")
    for d in dirs:
        m = json.load(open(os.path.join(d, "manifest.json")))
        with open(os.path.join(d, "trace.csv")) as f:
            rows = [r for r in csv.reader(line for line in f if not line.startswith('#'))]
        cols, data = rows[0], rows[1:]
        fam_max = {}
        for j, c in enumerate(cols):
            for r in data:
                v = abs(float(r[j]))
                if not math.isnan(v):
                    fam_max[family(c)] = max(fam_max.get(family(c), 0.0), v)
        worst, worst_c = 99.0, ""
        for c, v in m["certification"]["channels"].items():
            if c in ("k", "t_s") or c.startswith("omega_meas"):
                continue
            scale = max(fam_max.get(family(c), 0.0), 1e-3)
            digits = 40.0 if v["max_abs"] == 0 else -math.log10(v["max_abs"] / scale)
            if digits < worst:
                worst, worst_c = digits, c
        theta = m["certification"].get("theta", {})
        tdig = theta.get("min_digits", theta) if isinstance(theta, dict) else theta
        print(f"| {os.path.basename(d)} | {len(data)} | {worst:.1f} | {worst_c} | {tdig if not isinstance(tdig, float) else round(tdig, 1)} |")

if __name__ == "__main__":
    main(sys.argv[1:] or sorted(os.path.dirname(p) for p in glob.glob("golden/*/manifest.json")))
