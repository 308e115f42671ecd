#!/usr/bin/env bash
# Regenerates the seed corpora of fuzz/corpus/ (fuzz/README.md) from the built-in scenarios
# (`rcac scenario show`, needs a built build/cli/rcac), the golden cases' first lines and the
# documented examples. Usage: bash fuzz/make_corpus.sh [path/to/rcac]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rcac=${1:-$root/build/cli/rcac}
c=$root/fuzz/corpus
rm -rf "$c"; mkdir -p "$c/fuzz_scenario_json" "$c/fuzz_trace_csv" "$c/fuzz_theta_csv"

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
