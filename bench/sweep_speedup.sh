#!/usr/bin/env bash
# The speed-up of `rcac sweep --jobs 2` over `--jobs 1` (the target is >= 1.8x on 2 cores, docs/SWEEPS.md), and
# the whole default study's time with --jobs 2 (asked: <= 8 s).
# On a shared virtual machine one sweep's time drifts by tens of per cent from one run to the next
# (docs/SPEED.md), so the two settings are run alternately ROUNDS times; each pair's ratio is printed,
# and the ratio of the minima, the figure least disturbed by the drift. Then one --jobs 1 process
# alone against two at once (the machine's own contention), and the default study.
# Usage: bash bench/sweep_speedup.sh [RCAC] [SWEEP] [ROUNDS]   (defaults: build/cli/rcac angle-sweep 6)
set -euo pipefail
rcac=${1:-build/cli/rcac}
sweep=${2:-angle-sweep}
rounds=${3:-6}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
wall() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['results']['wall_time_s'])" "$1/manifest.json"; }
t1=(); t2=()
for r in $(seq "$rounds"); do
  for j in 1 2; do
    rm -rf "$tmp/j$j"
    "$rcac" sweep "$sweep" --jobs "$j" --out "$tmp/j$j" >/dev/null 2>&1
  done
  cmp -s "$tmp/j1/table.csv" "$tmp/j2/table.csv" || { echo "tables differ between --jobs 1 and 2" >&2; exit 1; }
  a=$(wall "$tmp/j1"); b=$(wall "$tmp/j2")
  t1+=("$a"); t2+=("$b")
  python3 -c "import sys; a,b=map(float,sys.argv[1:]); print(f'round $r: --jobs 1 {a:.2f} s, --jobs 2 {b:.2f} s, speed-up {a/b:.2f}')" "$a" "$b"
done
python3 - "${t1[*]}" "${t2[*]}" <<'EOF'
import statistics, sys
a = [float(x) for x in sys.argv[1].split()]; b = [float(x) for x in sys.argv[2].split()]
r = [x / y for x, y in zip(a, b)]
print(f"{len(a)} rounds: min --jobs 1 {min(a):.2f} s / min --jobs 2 {min(b):.2f} s = {min(a)/min(b):.2f}x; "
      f"median of the pair ratios {statistics.median(r):.2f}x")
EOF
# The machine's share: two separate --jobs 1 processes at once share nothing of the program, so
# if each takes longer than one alone, the second core's work slows the first by itself (caches,
# memory bandwidth, the host), and --jobs 2 cannot reach 2x either.
rm -rf "$tmp/alone" "$tmp/p1" "$tmp/p2"
"$rcac" sweep "$sweep" --jobs 1 --out "$tmp/alone" >/dev/null 2>&1
"$rcac" sweep "$sweep" --jobs 1 --out "$tmp/p1" >/dev/null 2>&1 & pid=$!
"$rcac" sweep "$sweep" --jobs 1 --out "$tmp/p2" >/dev/null 2>&1
wait "$pid"
echo "one --jobs 1 process alone: $(wall "$tmp/alone") s; two at once: $(wall "$tmp/p1") s and $(wall "$tmp/p2") s"
start=$(date +%s.%N)
for s in angle-sweep inertia-grid rotated-inertia passthrough misalignment; do
  "$rcac" sweep "$s" --jobs 2 --out "$tmp/study/$s" >/dev/null 2>&1
done
python3 -c "import sys,time; print(f'default study, five sweeps, --jobs 2: {time.time()-float(sys.argv[1]):.2f} s')" "$start"
