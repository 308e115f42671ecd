#!/usr/bin/env bash
# Regenerates the seed corpora of fuzz/corpus/ (fuzz/README.md) from the built-in scenarios
# (`rcac scenario show`, needs a built build/cli/rcac), the golden cases' first lines and the
# documented examples. Usage: bash fuzz/make_corpus.sh [path/to/rcac]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rcac=${1:-$root/build/cli/rcac}
c=$root/fuzz/corpus
rm -rf "$c"; mkdir -p "$c/fuzz_scenario_json" "$c/fuzz_trace_csv" "$c/fuzz_theta_csv" "$c/fuzz_eval_request" \
  "$c/fuzz_golden_manifest"

# Scenario JSON: every built-in scenario in full, one with the overrides of SCENARIO_FORMAT.md.
for n in $("$rcac" scenario list | awk '{print $1}'); do
  "$rcac" scenario show "$n" > "$c/fuzz_scenario_json/builtin-$n.json"
done
# The documented example (docs/SCENARIO_FORMAT.md, the ```json block).
awk '/^```json/{on=1;next} /^```/{if(on){exit}} on' "$root/docs/SCENARIO_FORMAT.md" > "$c/fuzz_scenario_json/doc-example.json"
printf '{"base": "nominal"}\n--set\nduration_s=20\noptions.covariance_update=literal\na=[1,2,4]\nwheels[0].spin_rad_s=500\nJ_B_kgm2=[[10,0,0],[0,9,0],[0,0,5]]\nwheels[1]={"mass_kg":0.002}\nH=null\n' \
  > "$c/fuzz_scenario_json/doc-overrides.txt"
printf '{"base": "gimbal-lock"}\n--set\nplant=thrusters\nwheels=[]\ninitial_gimbal_deg=[]\n' > "$c/fuzz_scenario_json/doc-thrusters.txt"
printf '{"base": "nominal"}\n--set\nsample_time_s=0.3\nduration_s=51\n' > "$c/fuzz_scenario_json/doc-sample-time.txt"
printf '{"base": "orbit-pd"}\n--set\norbit_period_s=6000\n' > "$c/fuzz_scenario_json/doc-orbit.txt"

# Trace CSV: the first 5 lines of each golden trace (alone, and against a perturbed copy), and
# the example of docs/TRACE_FORMAT.md.
for d in "$root"/golden/*/; do
  n=$(basename "$d")
  head -n 5 "$d/trace.csv" > "$c/fuzz_trace_csv/golden-$n.csv"
  { head -n 5 "$d/trace.csv"; echo "==="; head -n 5 "$d/trace.csv" | sed '3,$s/1/2/3'; } > "$c/fuzz_trace_csv/golden-$n-vs-perturbed.txt"
  head -n 4 "$d/Theta.csv" > "$c/fuzz_theta_csv/golden-$n.csv"
done
awk '/^## Example/{f=1} f&&/^```/{if(on){exit}; on=1; next} on' "$root/docs/TRACE_FORMAT.md" > "$c/fuzz_trace_csv/doc-example.csv"

# Eval requests: every single-quoted request of the CLI tests and the docs (good and bad ones), and
# a valid request of each component made here; the first byte picks the path (fuzz_eval_request.cpp).
/usr/bin/python3 - "$root" "$c/fuzz_eval_request" <<'PY'
import glob, hashlib, json, re, sys
root, out = sys.argv[1], sys.argv[2]
reqs = set()
for f in sorted(glob.glob(root + "/tests/cli/*.sh") + glob.glob(root + "/docs/*.md")):
    reqs.update(m for m in re.findall(r"'(\{\"component\"[^']*)'", open(f).read()) if "/" not in m)
I = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
n_th = 88
made = [
    {"component": "plant", "state": {"R": I, "omega": [0.1, -0.2, 0.3], "gimbal_angle": [0.1, 0.2, 0.3, 0.4]}, "u": [1, 2, 3, 4]},
    {"component": "plant", "scenario": "thrusters", "state": {"R": I, "omega": [0.1, -0.2, 0.3]}, "u": [1, 2, 3]},
    {"component": "performance", "R_B": I, "omega": [0, 0, 0], "R_C": [[1, 0, 0], [0, 0, -1], [0, 1, 0]], "omega_C": [0, 0, 0]},
    {"component": "rcac_step", "k": 3, "Theta": ["0"] * n_th, "P": [["100" if i == j else "0" for j in range(n_th)] for i in range(n_th)],
     "phi_prev": ["0.01"] * 22, "u_prev": ["0"] * 4, "z": ["0.1"] * 7, "phi": ["0.02"] * 22},
    {"component": "igrf", "decimal_year": 2010.5, "geocentric": {"colatitude_deg": "56", "longitude_deg": "-3", "radius_km": "6375"}},
    {"component": "orbit", "scenario": "orbit-uncontrolled", "t_s": 100},
    {"component": "dipole_allocation", "u": ["1e-6", "2e-6", "-3e-6"], "b": ["2e-5", "-1e-5", "3e-5"]},
    {"component": "magnetic_plant", "scenario": "orbit-uncontrolled", "t_s": "1234.5", "state": {"R": I, "omega": [0.001, 0, 0]}, "dipole_Am2": [1, 2, 3]},
    {"component": "magnetic_retrospective_control", "H": [[2]], "z": [1], "u_prev": [0], "R_Z": [1], "R_U": [1]},
    {"component": "magnetic_rls_step", "Theta": [[0, 0]], "P": [[1, 0], [0, 1]], "phi": [1, 0], "u_hat": [1]},
]
reqs.update(json.dumps(r, separators=(",", ":")) for r in made)
for i, r in enumerate(sorted(reqs)):
    for path_byte in ("\x00", "\x01"):  # fast double, reference long-double
        text = path_byte + r
        name = hashlib.sha1(text.encode()).hexdigest()[:16]
        open(out + "/req-" + name, "w").write(text)
PY

# Golden manifests: each golden case cut to its first 5 samples (scenario duration, results.steps,
# Theta_steps and the files to match), with '#' first so the target fills in the checksums.
/usr/bin/python3 - "$root" "$c/fuzz_golden_manifest" <<'PY'
import glob, json, os, sys
root, out = sys.argv[1], sys.argv[2]
for d in sorted(glob.glob(root + "/golden/*/")):
    m = json.load(open(d + "manifest.json"))
    K = 4
    m["scenario"]["duration_s"] = K * m["scenario"]["sample_time_s"]
    m["results"]["steps"] = K + 1
    m["Theta_steps"] = [2, 4]
    trace = open(d + "trace.csv").read().splitlines(True)
    head = [l for l in trace if l.startswith("#")]
    body = [l for l in trace if not l.startswith("#")][:K + 2]
    th = [l for l in open(d + "Theta.csv").read().splitlines(True)]
    th_head = [l for l in th if l.startswith("#")]
    th_rows = [l for l in th if not l.startswith("#")]
    th_body = th_rows[:1] + [k + l[l.index(","):] for k, l in zip(("2", "4"), th_rows[1:3])]  # rows relabelled
    text = "#\n" + json.dumps(m, indent=1) + "\n=== trace.csv\n" + "".join(head + body) + "=== Theta.csv\n" + "".join(th_head + th_body)
    open(out + "/golden-" + os.path.basename(d.rstrip("/")) + ".txt", "w").write(text)
PY
