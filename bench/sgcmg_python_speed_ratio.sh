#!/usr/bin/env bash
# Speed baseline and settling-time cross-check, nominal scenario (docs/MODEL.md §7), in one run:
#   - the independent Python/NumPy/SciPy closed loop (oracles/sgcmg/rcac_closed_loop.py),
#     PY_REPS runs (default 3), best wall time (time.perf_counter around the closed loop);
#   - the C++ fast path, `./build/cli/rcac run --path fast --json`, CPP_REPS runs (default 20),
#     best wall_time_s; and, if it is built, `./build/bench/rcac_bench --benchmark_filter=Nominal`;
#   - the C++ reference path once (`./build/cli/rcac run --json`) for its settling time.
# Prints both times, the ratios, the settling times and final errors of both sides, and the machine.
# Results: docs/SPEED.md.
#
# Environment: PYTHON (default /usr/bin/python3, the interpreter Debian's python3-numpy and
# python3-scipy install into; a pyenv python3 earlier in PATH would not see them), PY_REPS,
# CPP_REPS, REBUILD=1 to run `cmake --build` even when both executables exist (by default it is
# run only when one is missing, so that a shared machine's build tree is not rebuilt for a timing).
set -euo pipefail
cd "$(dirname "$0")/.."

PY=${PYTHON:-/usr/bin/python3}
PY_REPS=${PY_REPS:-3}
CPP_REPS=${CPP_REPS:-20}

# --- Python side: NumPy and SciPy from Debian 12
if ! "$PY" -c 'import numpy, scipy' 2>/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y --no-install-recommends python3-numpy python3-scipy; then
    apt-get update -q
    apt-get install -y --no-install-recommends python3-numpy python3-scipy
  fi
fi

# --- C++ side
if [ "${REBUILD:-0}" = 1 ] || [ ! -x build/cli/rcac ] || [ ! -x build/bench/rcac_bench ]; then
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  if ! cmake --build build --target rcac_bench rcac -j2; then
    echo "note: rcac_bench did not build; timing the CLI only" >&2
    cmake --build build --target rcac -j2
  fi
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "Python closed loop, nominal, $PY_REPS runs ..." >&2
for _ in $(seq "$PY_REPS"); do
  "$PY" oracles/sgcmg/rcac_closed_loop.py --scenario nominal --json | tail -n 1 >> "$tmp/py.jsonl"
done

echo "C++ fast path (rcac run --path fast), nominal, $CPP_REPS runs ..." >&2
for _ in $(seq "$CPP_REPS"); do
  ./build/cli/rcac run --path fast --json | tail -n 1 >> "$tmp/fast.jsonl"
done

echo "C++ reference path (rcac run, long double), nominal, 1 run ..." >&2
./build/cli/rcac run --json | tail -n 1 > "$tmp/ref.json"

if [ -x build/bench/rcac_bench ]; then
  echo "rcac_bench --benchmark_filter=Nominal ..." >&2
  ./build/bench/rcac_bench --benchmark_filter=Nominal --benchmark_format=json > "$tmp/bench.json" 2>/dev/null \
    || rm -f "$tmp/bench.json"
fi

"$PY" - "$tmp" <<'EOF'
import json, os, sys
d = sys.argv[1]
load = lambda f: [json.loads(l) for l in open(os.path.join(d, f)) if l.strip()]
py, fast, ref = load('py.jsonl'), load('fast.jsonl'), load('ref.json')[0]
py_best = min(r['wall_time_s'] for r in py)
fast_best = min(r['wall_time_s'] for r in fast)
model = next((l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')), '?')
print(f"machine: {os.cpu_count()} cores (nproc {len(os.sched_getaffinity(0))}), {model}, "
      f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
p0 = py[0]
print(f"python {p0['python']}, numpy {p0['numpy']}, scipy {p0['scipy']}; {p0['integrator']}")
print()
print("wall time, nominal 50 s closed loop (best of N):")
py_cpu = min(r['cpu_time_s'] for r in py)
print(f"  Python (NumPy/SciPy)        {py_best:10.4f} s   best of {len(py)}: "
      + ' '.join(f"{r['wall_time_s']:.3f}" for r in py) + f"  (best cpu {py_cpu:.4f} s)")
print(f"  C++ fast, rcac run --json   {fast_best:10.4f} s   best of {len(fast)}"
      "  (includes building the trace rows)")
bench_fast = bench_fast_cpu = None
bp = os.path.join(d, 'bench.json')
if os.path.exists(bp):
    b = json.load(open(bp))
    scale = {'ns': 1e-9, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}
    for r in b['benchmarks']:
        t = r['real_time'] * scale[r['time_unit']]
        c = r['cpu_time'] * scale[r['time_unit']]
        print(f"  rcac_bench {r['name']:<34s} {t:10.4f} s real, {c:.4f} s cpu ({r['iterations']} it.)")
        if r['name'] == 'BM_FastNominal50s':
            bench_fast, bench_fast_cpu = t, c
print()
print(f"ratio Python / C++ fast (rcac run)          {py_best / fast_best:8.1f}")
if bench_fast:
    print(f"ratio Python / C++ fast (BM_FastNominal50s) {py_best / bench_fast:8.1f}   "
          f"(cpu time: {py_cpu / bench_fast_cpu:.1f})")
print()
print("settling-time cross-check (nominal):")
def row(name, r):
    st = r['settling_time_s']
    print(f"  {name:<28s} settling {'never' if st is None else f'{st:.1f} s':>8s}   "
          f"final error {r['final_error_deg']:.10f} deg")
row('Python (this script)', py[0])
row('C++ fast path', fast[0])
row('C++ reference path (LD)', ref)
sts = {py[0]['settling_time_s'], fast[0]['settling_time_s'], ref['settling_time_s']}
print("  settling times " + ("AGREE" if len(sts) == 1 else "DISAGREE"))
EOF
