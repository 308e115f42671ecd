#!/usr/bin/env python3
"""Prints the certified digits of each golden trace from its manifest (certification block).

family_digits: -log10(max |golden - mp100 rerun| / S), S the largest |value| of the channel's
family (R_B, omega, gimbal_angle, z, u, ...), at least the family's floor (1e-3 in its unit;
torques in N m 1e-12, dipoles in A m^2 1e-8; see golden/README.md for why).
Theta digits: certification.Theta.min_digits, over every stored entry of Theta.csv.
Reads manifest format rcac-manifest/2; convert format 1 with tools/migrate_golden_format2.py.
Usage: python3 tools/golden_digits.py [golden/DIR ...]   (default: every golden trace)
"""
import glob, json, os, sys

def main(dirs):
    print("| trace | samples | certified digits (min over channels) | worst channel | Θ digits | window (s) | digits per window |")
    print("|---|---|---|---|---|---|---|")
    for d in dirs:
        m = json.load(open(os.path.join(d, "manifest.json")))
        if m.get("format") != "rcac-manifest/2":
            sys.exit(f"{d}: manifest format {m.get('format')}, expected rcac-manifest/2 "
                     f"(convert with python3 tools/migrate_golden_format2.py {d})")
        c = m["certification"]
        chans = {k: v for k, v in c["channels"].items() if not k.startswith("omega_meas")}
        worst = min(chans, key=lambda k: chans[k]["family_digits"])
        windows = " ".join(f"{x:.1f}" for x in c["evolution"]["min_digits"])
        print(f"| {os.path.basename(d)} | {c['rows_certified']} | {c['min_digits']:.1f} | {worst} | "
              f"{c['Theta']['min_digits']:.1f} | {c['evolution']['window_s']:g} | {windows} |")

if __name__ == "__main__":
    main(sys.argv[1:] or sorted(os.path.dirname(p) for p in glob.glob("golden/*/manifest.json")))
