# A generated battery of bad inputs: every key of every kind of scenario (System A: CMG
# and thrusters; System B: uncontrolled, PD, averaged and decentralized RCAC), set by --set to
# values of the wrong type, null, NaN, ±inf, overflowing numbers, the wrong length or shape, a zero
# axis, a non-symmetric, indefinite or non-physical inertia, non-distinct a_i. Each must give exit
# status 2, exactly one line 'rcac: error: FIELD: reason' naming the key (or an entry of it), an
# empty standard output and no output directory. Values that may be legitimate (negative, zero,
# huge, tiny) must either be refused the same way or run (exit 0, or 3 for a divergence reported
# as such) within a time limit: never a crash, a hang, another status, or a partial output.
# Usage: bash bad_input_battery.sh RCAC SOURCE_DIR   (Debian's /usr/bin/python3)
set -u
source "$2/tests/cli/common.sh"
/usr/bin/python3 - "$RCAC" "$TMP" <<'PY' || fail "bad-input battery"
import concurrent.futures, json, os, re, subprocess, sys

rcac, tmp = sys.argv[1], sys.argv[2]
SCENARIOS = ["nominal", "thrusters", "orbit-uncontrolled", "orbit-pd", "M2R-arbitrary-averaged", "M2S-cylinder-decentralized"]

def show(name):
    return json.loads(subprocess.run([rcac, "scenario", "show", name], check=True, capture_output=True, text=True).stdout)

def leaves(value, path=""):
    """Every key path of a scenario and its value: objects by '.', arrays of objects by [i]."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from leaves(v, f"{path}.{k}" if path else k)
    elif isinstance(value, list) and value and all(isinstance(x, dict) for x in value):
        for i, v in enumerate(value):
            yield from leaves(v, f"{path}[{i}]")
    else:
        yield path, value

def is_matrix(v): return isinstance(v, list) and v and all(isinstance(r, list) for r in v)
def is_vector(v): return isinstance(v, list) and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)

NULLABLE = {"H", "dipole_limit_Am2"}  # null is documented for these (docs/SCENARIO_FORMAT.md)

def must_refuse(key, v):
    """Values no key of this type can take."""
    if v is None:
        return ['"not-a-value"', '{}', '[[1]]']  # a null default: a matrix or number key that may be null
    out = ([] if key in NULLABLE else ['null']) + ['{}', '"not-a-value"' if not isinstance(v, str) else '[]']
    if isinstance(v, bool):
        out += ['2', '"yes"']
    elif isinstance(v, (int, float)):
        out += ['nan', 'inf', '-inf', '1e999', '-1e999', '[1]', 'true']
        if isinstance(v, int) and key not in ("noise_seed",): out += ['2.5']  # integers stay integers
    elif is_matrix(v):
        out += [json.dumps(v[:-1]), json.dumps([r[:-1] for r in v]), json.dumps([["x"] * len(r) for r in v]), '[]']
    elif is_vector(v) and v:
        out += [json.dumps(v[:-1]), json.dumps(v + [0]), json.dumps(["x"] + v[1:]), '[]']
    if key.endswith("axis") or key.endswith(".axis"):
        out += ['[0,0,0]']
    if key in ("J_B_kgm2", "J_kgm2"):
        out += ['[[10,1,0],[0,10,0],[0,0,10]]',   # not symmetric
                '[[10,0,0],[0,10,0],[0,0,-1]]',   # indefinite
                '[[1,0,0],[0,1,0],[0,0,10]]',     # principal moments violate the triangle inequality
                '[[0,0,0],[0,0,0],[0,0,0]]']
    if key == "a" and isinstance(v, list) and len(v) == 3:
        out += ['[1,1,3]', '[2,2,2]', '[1,-2,3]', '[0,2,3]']
    return out

def maybe(key, v):
    """Values that may be legitimate for some keys: refused properly, or run."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return []
    return ['-1', '0', '1e300', '-1e300', '1e-300'] + ([] if isinstance(v, float) else ['2147483648'])

def run(name, key, value, n):
    out_dir = f"{tmp}/b{n}"
    args = [rcac, "run", "--path", "fast", "--scenario", name, "--set", f"{key}={value}", "--out", out_dir]
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return ("hang", p_args(args), "")
    return (p.returncode, p.stdout, p.stderr, os.path.exists(out_dir), out_dir)

def p_args(a): return " ".join(a)

def refused_properly(res, key):
    """Exit 2, nothing on stdout, no output, one line naming the key: as the field (or an entry of
    it), or, for a constraint between two keys reported on the other one (alpha <= 2 beta,
    t_end_s after t_start_s, duration_s a whole number of sample_time_s), in the reason."""
    code, out, err, left, _ = res
    lines = [l for l in err.splitlines() if l.strip()]
    if not (code == 2 and out == "" and not left and len(lines) == 1 and lines[0].startswith("rcac: error: ")):
        return False
    line = lines[0]
    if line.startswith((f"rcac: error: {key}: ", f"rcac: error: {key}[", f"rcac: error: {key}.")):
        return True
    # The key's last name as a whole word of the reason (so that a one-letter key such as "a"
    # is not found inside other words), with or without its unit suffix ("needs alpha <= 2 beta").
    short = key.split(".")[-1].split("[")[0]
    reason = line.split(": ", 2)[-1]
    return any(re.search(r"(?<![A-Za-z0-9_])" + re.escape(n) + r"(?![A-Za-z0-9_])", reason)
               for n in {short, short.replace("_kgm2", "")} if len(n) >= 3)

cases = []
for name in SCENARIOS:
    for key, v in leaves(show(name)):
        if key in ("name", "description", "system"):
            continue  # free text, and the system tag (checked by bad_input.sh)
        cases += [("refuse", name, key, val) for val in must_refuse(key, v)]
        cases += [("maybe", name, key, val) for val in maybe(key, v)]

failures, refused, ran = [], 0, 0
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    results = list(pool.map(lambda ic: run(ic[1][1], ic[1][2], ic[1][3], ic[0]), enumerate(cases)))
for (kind, name, key, val), res in zip(cases, results):
    label = f"{name}: --set {key}={val}"
    if res[0] == "hang":
        failures.append(f"{label}: no answer in 60 s")
        continue
    code, out, err, left, out_dir = res
    if refused_properly(res, key):
        refused += 1
        continue
    if kind == "maybe" and code in (0, 3):
        ran += 1
        # A run that ran wrote whole files (exit 3: what it computed, and says so).
        if not (os.path.exists(out_dir + "/manifest.json") and os.path.exists(out_dir + "/trace.csv")):
            failures.append(f"{label}: exit {code} without its trace and manifest")
        continue
    failures.append(f"{label}: exit {code}, stdout {out[:80]!r}, stderr {err.strip()[:200]!r}, output left: {left}")

print(f"bad-input battery: {len(cases)} cases over {len(SCENARIOS)} scenarios: {refused} refused as they must be, "
      f"{ran} legitimate values that ran, {len(failures)} failures")
for f in failures[:40]:
    print("  FAIL", f)
sys.exit(1 if failures else 0)
PY
echo "bad_input_battery: ok"
