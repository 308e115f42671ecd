#!/usr/bin/env python3
"""Gimbal lock as a property of the start (docs/ERRATA.md A-13, gimbal-lock-delta): settling time against δ, the
offset of θ₁(0) from the paper's -90°, over 1e-12 … 1e-2 rad, in both paths.

    PYTHONPATH=build/python /usr/bin/python3 studies/sgcmg/gimbal_lock_delta.py --out DIR

Writes DIR/gimbal_lock_delta.csv (delta_rad, path, precision, settling_time_s, final_error_deg,
min_sv), .png and .svg (DIR: default the current directory; --name changes the file stem). Each
point is `rcac.run("gimbal-lock-delta", path=P, set=["initial_gimbal_offset_rad=[δ,0,0,0]"])` (the
Python module; `rcac run --scenario gimbal-lock-delta --set initial_gimbal_offset_rad=[δ,0,0,0]
--json`): δ is added to θ₁(0) = -π/2 in the working precision.
"""
import argparse
import csv
import os
import sys

import rcac


def run(delta_rad, path, precision):
    # The --set text of the command: the module parses it as the command does.
    return rcac.run("gimbal-lock-delta", path=path, precision=precision,
                    set=[f"initial_gimbal_offset_rad=[{delta_rad!r},0,0,0]"]).summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=".", help="directory to write into (default: the current directory)")
    ap.add_argument("--name", default="gimbal_lock_delta", help="file stem (default gimbal_lock_delta)")
    ap.add_argument("--per-decade", type=int, default=2, help="points per decade of δ (default 2)")
    ap.add_argument("--no-reference", action="store_true", help="fast path only")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    stem = os.path.join(a.out, a.name)
    deltas = [10 ** (-12 + i / a.per_decade) for i in range(10 * a.per_decade + 1)]
    paths = [("fast", None)] + ([] if a.no_reference else [("reference", "long-double")])
    rows = []
    for path, precision in paths:
        for d in deltas:
            j = run(d, path, precision)
            rows.append({"delta_rad": repr(d), "path": path, "precision": j["precision"],
                         "settling_time_s": j["settling_time_s"], "final_error_deg": j["final_error_deg"],
                         "min_sv": j["min_singular_value"]})
            print(f"{path:9s} delta {d:.3g} rad: settling {j['settling_time_s']} s", file=sys.stderr)
    # The unperturbed start, for reference (its escape is set by rounding, A-13).
    base = {p: run(0.0, p, q) for p, q in paths}
    with open(stem + ".csv", "w", newline="") as f:
        f.write(f"# rcac gimbal-lock with theta_1(0) = -90 deg + delta; unperturbed: "
                + ", ".join(f"{p} {base[p]['settling_time_s']} s" for p in base) + "\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2), constrained_layout=True)
    for (path, precision), marker in zip(paths, ["o", "s"]):
        pts = [(float(r["delta_rad"]), r["settling_time_s"]) for r in rows if r["path"] == path]
        ax.semilogx([p[0] for p in pts], [p[1] if p[1] is not None else float("nan") for p in pts], marker + "-",
                    label=f"{path} ({precision or 'double'})")
        if base[path]["settling_time_s"] is not None:
            ax.axhline(base[path]["settling_time_s"], linestyle=":", color="0.5")
    ax.set_xlabel("δ = θ₁(0) + 90° (rad)")
    ax.set_ylabel("settling time (s), φ_eig ≤ 3° thereafter")
    ax.set_title("Gimbal-lock start moved by δ (dotted: δ = 0, escape by rounding)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    for ext in ("png", "svg"):
        fig.savefig(f"{stem}.{ext}", dpi=120)
    print(f"wrote {stem}.csv, .png, .svg", file=sys.stderr)


if __name__ == "__main__":
    main()
