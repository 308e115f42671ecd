#!/usr/bin/env python3
"""Migrates golden directories from manifest format rcac-manifest/1 to rcac-manifest/2.

Format 2 spells Θ (the RCAC parameters) as Theta and θ (the gimbal angles) as gimbal_angle, so
that the two can no longer be confused:
  trace.csv    columns theta_i_rad -> gimbal_angle_i_rad
  theta.csv -> Theta.csv, columns theta_i -> Theta_i
  manifest     theta_steps -> Theta_steps, theta_dim -> Theta_dim, certification.theta -> .Theta,
               scenario keys eta_theta -> eta_Theta, options.theta_for_control -> Theta_for_control,
               scenario key "system": "sgcmg" added, errata text and trace_columns renamed,
               file checksums recomputed.
Only names change: every number in every file is kept byte for byte, and the manifest records the
migration under "migrated". Usage: tools/migrate_golden_format2.py golden/*/
"""
import hashlib
import json
import os
import re
import sys


def rename_column(name):
    m = re.fullmatch(r"theta_(\d+)_rad", name)
    if m:
        return f"gimbal_angle_{m.group(1)}_rad"
    m = re.fullmatch(r"theta_(\d+)", name)
    if m:
        return f"Theta_{m.group(1)}"
    return name


def rename_header(text):
    """Renames the header line (the first line not starting with '#'); comment and data untouched."""
    lines = text.split("\n")
    for i, line in enumerate(lines):
        if line.startswith("#"):
            continue
        lines[i] = ",".join(rename_column(c) for c in line.split(","))
        break
    return "\n".join(lines)


def rename_keys(obj):
    if isinstance(obj, dict):
        return {rename_column(k): rename_keys(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [rename_keys(v) for v in obj]
    return obj


def migrate(d):
    path = os.path.join(d, "manifest.json")
    m = json.load(open(path))
    if m.get("format") != "rcac-manifest/1":
        print(f"{d}: format {m.get('format')}, nothing to do")
        return
    files = {}
    trace = rename_header(open(os.path.join(d, "trace.csv")).read())
    files["trace.csv"] = trace
    if "theta.csv" in m["files"]:
        files["Theta.csv"] = rename_header(open(os.path.join(d, "theta.csv")).read())
    for name, text in files.items():
        with open(os.path.join(d, name), "w") as f:
            f.write(text)
    if "theta.csv" in m["files"]:
        os.remove(os.path.join(d, "theta.csv"))

    m["format"] = "rcac-manifest/2"
    for old, new in (("theta_steps", "Theta_steps"), ("theta_dim", "Theta_dim")):
        if old in m:
            m[new] = m.pop(old)
    m["trace_columns"] = [rename_column(c) for c in m["trace_columns"]]
    sc = m["scenario"]
    sc["eta_Theta"] = sc.pop("eta_theta")
    sc["options"]["Theta_for_control"] = sc["options"].pop("theta_for_control")
    sc["system"] = "sgcmg"
    m["system"] = "sgcmg"
    m["errata"] = {k: v.replace("options.theta_for_control", "options.Theta_for_control").replace("R(theta', e')", "R(delta, e')")
                   for k, v in m["errata"].items()}
    if "certification" in m:
        c = m["certification"]
        if "theta" in c:
            c["Theta"] = c.pop("theta")
        c["method"] = c.get("method", "").replace("(R_B, omega, theta, z, u", "(R_B, omega, gimbal_angle, z, u")
        c["channels"] = rename_keys(c.get("channels", {}))
        if "evolution" in c:
            c["evolution"] = rename_keys(c["evolution"])
    m["files"] = {name: {"bytes": len(text.encode()), "sha256": hashlib.sha256(text.encode()).hexdigest()}
                  for name, text in files.items()}
    m["migrated"] = {"from": "rcac-manifest/1", "by": "tools/migrate_golden_format2.py",
                     "what": "names only (Theta for the RCAC parameters, gimbal_angle for the gimbal angles); "
                             "every number unchanged, checksums recomputed"}
    with open(path, "w") as f:
        f.write(json.dumps(m, indent=2, ensure_ascii=False) + "\n")
    print(f"{d}: migrated")


if __name__ == "__main__":
    for d in sys.argv[1:]:
        migrate(d.rstrip("/"))
