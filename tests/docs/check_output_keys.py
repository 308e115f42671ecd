#!/usr/bin/env python3
"""Every JSON output key of rcac is documented in docs/CLI.md (CTest: docs_output_keys).

Runs `rcac run --json` (System A: the default scenario `nominal`, both paths; System B:
`M2R-arbitrary-averaged` and `M2S-sphere-decentralized`, both paths; each with a short duration
and, on one path, `--out` for the manifest), `rcac eval` for every component (both paths), and
`rcac sweep` on a one-point grid, collects every key path of every JSON output, at any depth, and
fails on each path that docs/CLI.md does not document.

The convention of docs/CLI.md that this test reads (and that the document follows everywhere):
  * the keys of one output are the rows of the Markdown table that follows a line
        <!-- keys: NAME -->
    (the table runs to its first line that does not start with '|');
  * the first cell of a row is one key path in backquotes, e.g. | `per_orbit[].max_dipole_Am2` |;
  * a path joins object keys with '.', and an array of objects adds '[]' to the array's key, so the
    keys of the objects in `per_orbit` are `per_orbit[].orbit`, ...; arrays of numbers (vectors,
    matrices as lists of rows) are one key, their elements have no path of their own.
The outputs and their tables:
    run-json            the object on the last line of `rcac run --json` (and a manifest's `results`)
    manifest            manifest.json of `run --out` (its `scenario` is a scenario file, whose keys
                        docs/SCENARIO_FORMAT.md documents and tests/test_scenario_json.cpp checks;
                        its `results` is run-json)
    eval                the keys of every `rcac eval` response (component, path, precision, id)
    eval-COMPONENT      the response keys of one component
    sweep-definition    sweep.json of `rcac sweep` (also the sweep manifest's `sweep`)
    sweep-point         points/NNNNNN.json
    sweep-manifest      the keys a sweep's manifest.json has beyond `manifest`
    sweep-results       the sweep manifest's `results`
Usage: check_output_keys.py RCAC SOURCE_DIR
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

rcac, src = sys.argv[1], sys.argv[2]
doc = open(os.path.join(src, "docs", "CLI.md"), encoding="utf-8").read()

# ---------------------------------------------------------------- what CLI.md documents
documented = {}
lines = doc.splitlines()
for i, line in enumerate(lines):
    m = re.fullmatch(r"\s*<!-- keys: ([a-z0-9_-]+) -->\s*", line)
    if not m:
        continue
    keys = documented.setdefault(m.group(1), set())
    j = i + 1
    while j < len(lines) and not lines[j].startswith("|"):
        j += 1
    while j < len(lines) and lines[j].startswith("|"):
        first = lines[j].strip("|").split("|")[0].strip()
        cell = re.fullmatch(r"`([^`]+)`", first)
        if cell:
            keys.add(cell.group(1))
        j += 1

errors = []


def paths(value, prefix=""):
    """Every key path of a JSON value: objects join with '.', arrays of objects add '[]'."""
    out = []
    if isinstance(value, dict):
        for k, v in value.items():
            p = f"{prefix}.{k}" if prefix else k
            out.append(p)
            out.extend(paths(v, p))
    elif isinstance(value, list):
        for v in value:
            out.extend(paths(v, prefix + "[]"))
    return out


seen = {}


def check(table, value, what, skip=(), extra_tables=()):
    """Every path of value must be in table (or one of extra_tables); subtrees in skip are not descended."""
    tables = (table,) + tuple(extra_tables)
    for t in tables:
        if t not in documented:
            errors.append(f"docs/CLI.md has no table '<!-- keys: {t} -->' (needed for {what})")
            return
    known = set().union(*(documented[t] for t in tables))
    for p in sorted(set(paths(value))):
        if any(p.startswith(s + ".") or p.startswith(s + "[]") for s in skip):
            continue
        seen.setdefault(table, set()).add(p)
        if p not in known:
            errors.append(f"{what}: key `{p}` is not documented in docs/CLI.md (table '{table}')")


def run(args, stdin=None, expect=(0,)):
    r = subprocess.run([rcac] + args, input=stdin, capture_output=True, text=True, timeout=120)
    if r.returncode not in expect:
        errors.append(f"rcac {' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
        return None
    return r.stdout


def last_json_line(text):
    return json.loads(text.strip().splitlines()[-1])


def check_manifest(m, what, sweep=False):
    check("manifest", m, what, skip=("scenario", "results", "sweep"),
          extra_tables=("sweep-manifest",) if sweep else ())
    if sweep:
        check("sweep-results", m.get("results", {}), what + " results")
        check("sweep-definition", m.get("sweep", {}), what + " sweep")
    else:
        check("run-json", m.get("results", {}), what + " results")


tmp = tempfile.mkdtemp(prefix="rcac-output-keys-")

# ---------------------------------------------------------------- rcac run --json
runs = [
    (["--set", "duration_s=1"], None),  # System A, default scenario nominal, reference path
    (["--path", "fast", "--set", "duration_s=1"], "a-fast"),
    (["--scenario", "thrusters", "--path", "fast", "--set", "duration_s=1"], None),
    (["--scenario", "M2R-arbitrary-averaged", "--set", "duration_s=60"], "b-ref"),
    (["--scenario", "M2R-arbitrary-averaged", "--path", "fast", "--set", "duration_s=60"], None),
    (["--scenario", "M2S-sphere-decentralized", "--path", "fast", "--set", "duration_s=6000"], "b-fast"),
]
for args, out in runs:
    full = ["run", "--json"] + args + (["--out", os.path.join(tmp, out)] if out else [])
    text = run(full)
    if text is None:
        continue
    check("run-json", last_json_line(text), "rcac " + " ".join(args))
    if out:
        with open(os.path.join(tmp, out, "manifest.json"), encoding="utf-8") as f:
            check_manifest(json.load(f), f"manifest of rcac run {' '.join(args)}")

# ---------------------------------------------------------------- rcac eval, every component
I3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
n_theta = 88
requests = {
    "plant": [
        {"component": "plant", "state": {"R": I3, "omega": [0.1, -0.2, 0.3], "gimbal_angle": [0, 0.1, 0.2, 0.3]},
         "u": [1, 2, 3, 4], "id": 7},
        {"component": "plant", "scenario": "thrusters", "state": {"R": I3, "omega": [0.1, -0.2, 0.3]}, "u": [1, 2, 3]},
    ],
    "performance": [{"component": "performance", "R_B": I3, "omega": [0.1, -0.2, 0.3],
                     "R_C": [[1, 0, 0], [0, 0, -1], [0, 1, 0]], "omega_C": [0, 0, 0.1]}],
    "rcac_step": [{"component": "rcac_step", "k": 6, "Theta": [0.001 * i for i in range(n_theta)],
                   "P": [[100 if i == j else 0 for j in range(n_theta)] for i in range(n_theta)],
                   "phi_prev": [0.01 * i for i in range(22)], "u_prev": [0.1, 0.2, 0.3, 0.4],
                   "z": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7], "phi": [0.02 * i for i in range(22)]}],
    "igrf": [
        {"component": "igrf", "decimal_year": 2010, "geocentric": {"colatitude_deg": 170, "longitude_deg": 0, "radius_km": 6371}},
        {"component": "igrf", "decimal_year": 2020.5, "geodetic": {"latitude_deg": 45, "longitude_deg": 10, "height_km": 400}},
    ],
    "orbit": [{"component": "orbit", "t_s": 1000, "epoch_jd": 2455197.5}],
    "magnetic_plant": [{"component": "magnetic_plant", "scenario": "orbit-uncontrolled", "t_s": 100,
                        "state": {"R": I3, "omega": [0.001, 0, 0]}, "dipole_Am2": [0.1, 0.2, 0.3]}],
    "dipole_allocation": [{"component": "dipole_allocation", "u": [1e-6, 2e-6, 3e-6], "b": [2e-5, -1e-5, 3e-5]}],
    "magnetic_retrospective_control": [{"component": "magnetic_retrospective_control",
                                        "H": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.5]],
                                        "z": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], "u_prev": [0, 0, 0],
                                        "R_Z": [1e-5, 1e-5, 1e-5, 1e-10, 1e-10, 1e-10], "R_U": [10, 10, 10]}],
    "magnetic_rls_step": [{"component": "magnetic_rls_step", "Theta": [[0, 0, 0], [0, 0, 0]],
                           "P": [[100, 0, 0], [0, 100, 0], [0, 0, 100]], "phi": [0.1, 0.2, 0.3],
                           "u_hat": [1, 2], "normalization": "printed"}],
}
components_in_doc = {t[len("eval-"):] for t in documented if t.startswith("eval-")}
for c in sorted(components_in_doc - set(requests)):
    errors.append(f"docs/CLI.md documents eval component '{c}', which this test does not run")
for component, reqs in requests.items():
    for rq in reqs:
        for path in ("fast", "reference"):
            text = run(["eval", "--path", path], stdin=json.dumps(rq))
            if text is None:
                continue
            resp = json.loads(text)
            check("eval-" + component, resp, f"rcac eval --path {path} ({component})", extra_tables=("eval",))

# ---------------------------------------------------------------- rcac eval --lines: a good line and a bad one
good = json.dumps(requests["performance"][0])
text = run(["eval", "--lines", "--path", "fast"], stdin=good + "\n" + '{"component":"plant","u":[1]}' + "\n", expect=(2,))
if text is not None:
    lines = [json.loads(l) for l in text.splitlines()]
    if len(lines) != 2:
        errors.append(f"rcac eval --lines: expected two response lines, got {len(lines)}")
    else:
        check("eval-performance", lines[0], "rcac eval --lines (a good line)", extra_tables=("eval",))
        check("lines-error", lines[1], "rcac eval --lines (a bad line)")

# ---------------------------------------------------------------- rcac sweep, one point
sweep_dir = os.path.join(tmp, "sweep")
text = run(["sweep", "rotated-inertia", "--step", "400", "--set", "duration_s=0.5", "--out", sweep_dir])
if text is not None:
    with open(os.path.join(sweep_dir, "sweep.json"), encoding="utf-8") as f:
        check("sweep-definition", json.load(f), "sweep.json")
    points = sorted(os.listdir(os.path.join(sweep_dir, "points")))
    if len(points) != 1:
        errors.append(f"rcac sweep rotated-inertia --step 400: expected one point, got {len(points)}")
    for p in points:
        with open(os.path.join(sweep_dir, "points", p), encoding="utf-8") as f:
            check("sweep-point", json.load(f), "points/" + p)
    with open(os.path.join(sweep_dir, "manifest.json"), encoding="utf-8") as f:
        check_manifest(json.load(f), "sweep manifest.json", sweep=True)

# Documented keys that no output of this test produced: reported, not failed (some appear only with
# options this test does not use, e.g. `out` needs --out on the run whose --json is read).
for table, keys in sorted(documented.items()):
    unseen = sorted(keys - seen.get(table, set()))
    if unseen and table in seen:
        print(f"note: documented in '{table}' but not produced here: {', '.join(unseen)}")

shutil.rmtree(tmp, ignore_errors=True)
if errors:
    print("\n".join(errors))
    print(f"{len(errors)} problem(s); the convention is in the docstring of {sys.argv[0]}")
    sys.exit(1)
print(f"every output key is documented in docs/CLI.md ({sum(len(v) for v in seen.values())} paths in {len(seen)} outputs)")
