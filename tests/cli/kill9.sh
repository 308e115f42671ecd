# Kill -9 at any moment: `rcac run --out`, `rcac golden generate` and `rcac sweep` are
# killed with SIGKILL at random moments (at least 50 kills, the seed printed first). After each kill the
# output directory must hold the previous complete result, nothing, or the new complete result -- never
# a file under a final name that is partial, nor a manifest beside another run's data files -- checked
# with the project's own readers (rcac golden verify; the sweep's resume) and byte for byte against
# uninterrupted runs. The next uninterrupted run into the same directory must succeed and leave no
# temporary (NAME.tmp.PID.N) behind; a killed sweep must resume to the uninterrupted table.csv (cmp).
# Two processes on one directory: a second sweep is refused (exit 2, one line naming out); two
# run --out / golden generate writers both succeed and the directory ends with one complete result.
# Usage: bash kill9.sh RCAC SOURCE_DIR      (KILL9_SEED=N to repeat a run; KILL9_KILLS=N, default 60)
# shellcheck shell=bash disable=SC2034  # NEW and OLD are read through a nameref (cmdline)
set -u
source "$2/tests/cli/common.sh"

seed=${KILL9_SEED:-$(( $(date +%s) % 1000000 ))}
kills_wanted=${KILL9_KILLS:-60}
echo "kill9: seed $seed; rerun with KILL9_SEED=$seed"
[ "$kills_wanted" -ge 1 ] || fail "KILL9_KILLS must be >= 1"
# The interpreter itself, once (a pyenv shim costs ~0.5 s a call); -S: the standard library only.
PY=$(python3 -c 'import sys; print(sys.executable)') || fail "no python3"
PY=("$PY" -S)
# A sleep without a process (fork and exec of sleep(1) take tens of ms on a loaded machine): read with
# a timeout on a pipe that never delivers.
exec 9<> <(:)
nap() { read -r -t "$1" -u 9 || :; }

# ------------------------------------------------------------------ the commands
# kind -> the command (D = the output directory) and the "previous" result of another configuration,
# so that a mixed set (one run's trace beside another's manifest) cannot pass for either.
declare -A NEW OLD NAMES
NEW[run_fast]='run --path fast --scenario nominal --out D'
OLD[run_fast]='run --path fast --scenario nominal --set duration_s=45 --out D'
NAMES[run_fast]='trace.csv manifest.json'
NEW[run_ref]='run --path reference --precision long-double --set duration_s=5 --out D'
OLD[run_ref]='run --path reference --precision long-double --set duration_s=4 --out D'
NAMES[run_ref]='trace.csv manifest.json'
NEW[golden]='golden generate --scenario nominal --precision double --duration 5 --certify-precision long-double --certify-tolerance 1e-17 --out D'
OLD[golden]='golden generate --scenario nominal --precision double --duration 4 --out D'
NAMES[golden]='trace.csv Theta.csv manifest.json'
NEW[sweep]='sweep misalignment --step 5 --jobs 2 --out D'
KINDS="run_fast run_ref golden sweep"

# cmdline KIND NEW|OLD DIR: the argument words, D replaced by DIR.
cmdline() {
  local -n tbl=$2
  local w out=()
  for w in ${tbl[$1]}; do [ "$w" = D ] && out+=("$3") || out+=("$w"); done
  CMD=("${out[@]}")
}
# Milliseconds, without a process where bash has EPOCHREALTIME (5.0 and later).
now_ms() {
  if [ -n "${EPOCHREALTIME:-}" ]; then local t=${EPOCHREALTIME/[.,]/}; echo $(( t / 1000 )); else echo $(( $(date +%s%N) / 1000000 )); fi
}
# seconds PPM MS: sets DELAY to PPM parts per million of MS milliseconds, in seconds (4 decimals).
seconds() { local us=$(( $1 * $2 / 1000 )); printf -v DELAY '%d.%04d' $((us / 1000000)) $((us % 1000000 / 100)); }

t_start=$(now_ms)

# ------------------------------------------------------------------ checkers (python3)
cat >"$TMP/check_out.py" <<'PY'
# check_out.py DIR "NAMES" REF_NEW REF_OLD|- [final]: the state of a run/golden output directory.
# Prints none | old | new | data-without-manifest, and the temporaries/strays found; exit 1 on a violation.
import hashlib, json, os, re, sys
d, names, ref_new, ref_old = sys.argv[1], sys.argv[2].split(), sys.argv[3], sys.argv[4]
final = len(sys.argv) > 5
refs = [r for r in (ref_new, ref_old) if r != "-"]
def die(msg):
    print("FAIL " + msg); sys.exit(1)
def read(p):
    with open(p, "rb") as f: return f.read()
if not os.path.isdir(d):
    print("none tmp=0 stray=0"); sys.exit(0)
tmp = stray = 0
for e in os.listdir(d):
    if e in names: continue
    m = re.fullmatch(r"(.+)\.tmp\.\d+\.\d+", e)
    if m and m.group(1) in names: tmp += 1; continue
    if re.fullmatch(r"\.rcac-probe\.\d+", e): stray += 1; continue
    die("unexpected entry %s in %s" % (e, d))
data = [n for n in names if n != "manifest.json"]
for n in data:  # a data file under its final name is whole: byte-identical to an uninterrupted run's
    p = os.path.join(d, n)
    if os.path.exists(p) and not any(os.path.exists(os.path.join(r, n)) and read(p) == read(os.path.join(r, n)) for r in refs):
        die("%s: %d bytes, not the file of an uninterrupted run (partial or mixed)" % (p, len(read(p))))
mp = os.path.join(d, "manifest.json")
if os.path.exists(mp):
    try: files = json.loads(read(mp))["files"]
    except Exception as ex: die("%s: not a complete manifest (%s)" % (mp, ex))
    state = None
    for label, r in (("new", ref_new), ("old", ref_old)):
        if r != "-" and json.loads(read(os.path.join(r, "manifest.json")))["files"] == files: state = label; break
    if state is None: die("%s lists files of neither the previous nor the new run" % mp)
    for n, f in files.items():
        p = os.path.join(d, n)
        if not os.path.exists(p): die("%s lists %s, which is missing" % (mp, n))
        if hashlib.sha256(read(p)).hexdigest() != f["sha256"]: die("%s beside a %s of another run (SHA-256 mismatch)" % (mp, n))
else:
    state = "data-without-manifest" if any(os.path.exists(os.path.join(d, n)) for n in data) else "none"
if final and (state != "new" or tmp):
    die("after an uninterrupted run: state %s, %d temporaries left" % (state, tmp))
print("%s tmp=%d stray=%d" % (state, tmp, stray))
PY
cat >"$TMP/check_sweep.py" <<'PY'
# check_sweep.py DIR REF [final]: the state of a sweep directory after a kill (or after the resume, final).
# Every point file under its final name is whole JSON with the reference point's params and metrics; a
# table.csv is the reference's byte for byte; a manifest's checksums match the tables beside it.
import hashlib, json, os, re, sys
d, ref = sys.argv[1], sys.argv[2]
final = len(sys.argv) > 3
def die(msg):
    print("FAIL " + msg); sys.exit(1)
def read(p):
    with open(p, "rb") as f: return f.read()
if not os.path.isdir(d):
    print("none tmp=0 stray=0 points=0"); sys.exit(0)
tables = ("table.csv", "timing.csv", "manifest.json", "sweep.json")
tmp = stray = points = 0
for e in os.listdir(d):
    if e in tables or e in (".lock", "points"): continue
    m = re.fullmatch(r"(.+)\.tmp\.\d+\.\d+", e)
    if m and m.group(1) in tables: tmp += 1; continue
    if re.fullmatch(r"\.rcac-probe\.\d+", e): stray += 1; continue
    die("unexpected entry %s in %s" % (e, d))
pd = os.path.join(d, "points")
if os.path.isdir(pd):
    for e in os.listdir(pd):
        if re.fullmatch(r"\d{6}\.json\.tmp\.\d+\.\d+", e): tmp += 1; continue
        if not re.fullmatch(r"\d{6}\.json", e): die("unexpected entry points/%s" % e)
        p = os.path.join(pd, e)
        try: j = json.loads(read(p))
        except Exception as ex: die("points/%s is not whole JSON (%d bytes): %s" % (e, len(read(p)), ex))
        r = json.loads(read(os.path.join(ref, "points", e)))
        if j.get("point") != int(e[:6]) or j.get("params") != r["params"] or j.get("metrics") != r["metrics"]:
            die("points/%s is not the reference point: %s" % (e, j))
        points += 1
sj = os.path.join(d, "sweep.json")
if os.path.exists(sj) and json.loads(read(sj)) != json.loads(read(os.path.join(ref, "sweep.json"))):
    die("sweep.json differs from the reference")
t = os.path.join(d, "table.csv")
if os.path.exists(t) and read(t) != read(os.path.join(ref, "table.csv")):
    die("table.csv (%d bytes) is not the uninterrupted sweep's" % len(read(t)))
tt = os.path.join(d, "timing.csv")
if os.path.exists(tt):
    a, b = read(tt), read(os.path.join(ref, "timing.csv"))
    if a.count(b"\n") != b.count(b"\n") or not a.endswith(b"\n"): die("timing.csv is not whole")
mp = os.path.join(d, "manifest.json")
state = "points"
if os.path.exists(mp):
    try: m = json.loads(read(mp))
    except Exception as ex: die("manifest.json is not whole JSON: %s" % ex)
    for n, f in m["files"].items():
        p = os.path.join(d, n)
        if not os.path.exists(p) or hashlib.sha256(read(p)).hexdigest() != f["sha256"]:
            die("manifest.json beside a %s it does not describe" % n)
    state = "complete"
elif os.path.exists(t):
    state = "table-without-manifest"
if final and (state != "complete" or tmp or points != 56):
    die("after the resume: state %s, %d points, %d temporaries left" % (state, points, tmp))
print("%s tmp=%d stray=%d points=%d" % (state, tmp, stray, points))
PY

# check_dir KIND DIR REF_OLD|- [final]: sets STATE; a violation fails the test with the seed.
check_dir() {
  local kind=$1 dir=$2 old=$3 final=${4:-}
  if [ "$kind" = sweep ]; then
    STATE=$("${PY[@]}" "$TMP/check_sweep.py" "$dir" "$TMP/ref/sweep" $final) || fail "seed $seed, kill $KILL_NO ($kind, $WHAT): $STATE"
  else
    STATE=$("${PY[@]}" "$TMP/check_out.py" "$dir" "${NAMES[$kind]}" "$TMP/ref/$kind" "$old" $final) ||
      fail "seed $seed, kill $KILL_NO ($kind, $WHAT): $STATE"
    case "$STATE" in
      new* | old*)
        "$RCAC" golden verify --samples 2 "$dir" >"$TMP/verify.out" 2>&1 ||
          fail "seed $seed, kill $KILL_NO ($kind, $WHAT): state $STATE but golden verify refuses it: $(cat "$TMP/verify.out")" ;;
      *)  # no manifest: golden verify must refuse the directory, not accept data files without one
        if "$RCAC" golden verify --samples 2 "$dir" >/dev/null 2>&1; then
          fail "seed $seed, kill $KILL_NO ($kind, $WHAT): golden verify accepts a directory without a complete result ($STATE)"
        fi ;;
    esac
  fi
}

# ------------------------------------------------------------------ references and durations
mkdir -p "$TMP/ref"
KILL_NO=0 WHAT=reference
declare -A DUR TIMES
for kind in $KINDS; do
  times=()
  for i in 1 2 3 4 5; do  # started as the killed ones are (in the background), into a fresh directory
    rm -rf "$TMP/time$i"
    cmdline "$kind" NEW "$TMP/time$i"
    t0=$(now_ms)
    "$RCAC" "${CMD[@]}" >"$TMP/ref.out" 2>&1 &
    wait $! || fail "uninterrupted $kind: $(cat "$TMP/ref.out")"
    times+=($(( $(now_ms) - t0 )))
  done
  # The shortest of five (a loaded machine only adds time), at least 5 ms.
  DUR[$kind]=$(printf '%s\n' "${times[@]}" | sort -n | head -n 1)
  [ "${DUR[$kind]}" -ge 5 ] || DUR[$kind]=5
  mv "$TMP/time1" "$TMP/ref/$kind"
  # Deterministic outputs: the byte comparisons below rely on it.
  for f in trace.csv Theta.csv table.csv; do
    [ ! -e "$TMP/ref/$kind/$f" ] || cmp -s "$TMP/ref/$kind/$f" "$TMP/time2/$f" || fail "$kind: $f differs between two uninterrupted runs"
  done
  check_dir "$kind" "$TMP/ref/$kind" - final
  if [ -n "${OLD[$kind]:-}" ]; then
    cmdline "$kind" OLD "$TMP/ref/${kind}_old"
    "$RCAC" "${CMD[@]}" >"$TMP/ref.out" 2>&1 || fail "uninterrupted previous $kind: $(cat "$TMP/ref.out")"
  fi
  rm -rf "$TMP"/time?
  TIMES[$kind]="${times[*]}"
done
echo "kill9: uninterrupted durations (ms; the shortest is the kind's duration): run_fast ${TIMES[run_fast]}; run_ref ${TIMES[run_ref]}; golden ${TIMES[golden]}; sweep ${TIMES[sweep]}"

# The checkers are not vacuous: a truncated trace.csv, a manifest beside another run's trace.csv (what
# a kill between the two renames left before write_outputs removed the manifest first), a truncated point.
mkdir -p "$TMP/bad1" "$TMP/bad2" "$TMP/bad3/points"
cp "$TMP/ref/run_ref/manifest.json" "$TMP/bad1/" && head -c 1000 "$TMP/ref/run_ref/trace.csv" >"$TMP/bad1/trace.csv"
cp "$TMP/ref/run_ref_old/manifest.json" "$TMP/ref/run_ref/trace.csv" "$TMP/bad2/"
head -c 50 "$TMP/ref/sweep/points/000001.json" >"$TMP/bad3/points/000001.json"
for b in bad1 bad2; do
  "${PY[@]}" "$TMP/check_out.py" "$TMP/$b" "${NAMES[run_ref]}" "$TMP/ref/run_ref" "$TMP/ref/run_ref_old" >/dev/null && fail "checker accepts $b"
done
"${PY[@]}" "$TMP/check_sweep.py" "$TMP/bad3" "$TMP/ref/sweep" >/dev/null && fail "checker accepts a truncated point"
rm -rf "$TMP"/bad?

# ------------------------------------------------------------------ the plan (all random choices from the seed)
# One line per kill: kind, mode, delay as a fraction of the kind's duration in [0, 1.2). Kinds balanced
# and shuffled; modes alternate per kind: fresh directory / directory holding a previous result (for the
# sweep: a complete one, or the leftover of a kill just before: a resume killed again).
"${PY[@]}" - "$seed" "$kills_wanted" >"$TMP/plan" <<'PY'
import random, sys
rng = random.Random(int(sys.argv[1]))
n = int(sys.argv[2])
kinds = ["run_fast", "run_ref", "golden", "sweep"]
seq = [kinds[i % 4] for i in range(n)]
rng.shuffle(seq)
count = {k: 0 for k in kinds}
for k in seq:
    c = count[k]; count[k] += 1
    if k == "sweep":
        mode = ["fresh", "previous", "fresh", "killed"][c % 4]
    else:
        mode = ["fresh", "previous"][c % 2]
    print(k, mode, round(rng.uniform(0, 1.2) * 1e6), round(rng.uniform(0, 1.2) * 1e6))
# The two-writer tests: offsets of the second start, fractions of the duration.
for i in range(12):
    print("pair", ["run_ref", "golden", "mixed"][i % 3], round(rng.uniform(0, 1.0) * 1e6), 0)
PY

declare -A KILLS MID AFTER STATES
TMPSEEN=0 STRAYS=0
for kind in $KINDS; do KILLS[$kind]=0 MID[$kind]=0 AFTER[$kind]=0; done

# kill_at KIND DIR FRACTION: starts the NEW command into DIR, SIGKILLs it after FRACTION x duration.
kill_at() {
  local kind=$1 dir=$2 frac=$3 pid st delay
  KILL_NO=$((KILL_NO + 1))
  seconds "$frac" "${DUR[$kind]}"; delay=$DELAY
  WHAT="${MODE} dir, kill after ${delay} s"
  cmdline "$kind" NEW "$dir"
  "$RCAC" "${CMD[@]}" >/dev/null 2>&1 &
  pid=$!
  nap "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  st=$?
  KILLS[$kind]=$((KILLS[$kind] + 1))
  if [ "$st" -eq 137 ]; then
    MID[$kind]=$((MID[$kind] + 1))
  elif [ "$st" -eq 0 ]; then
    AFTER[$kind]=$((AFTER[$kind] + 1))
  else
    fail "seed $seed, kill $KILL_NO ($kind, $WHAT): exit $st (neither killed nor success)"
  fi
}

n=0
while read -r -u 3 kind mode frac frac2; do
  [ "$kind" = pair ] && continue
  n=$((n + 1))
  dir="$TMP/k$n"
  MODE=$mode
  old=-
  case "$mode" in
    previous)
      if [ "$kind" = sweep ]; then cp -a "$TMP/ref/sweep" "$dir"; else cp -a "$TMP/ref/${kind}_old" "$dir"; old="$TMP/ref/${kind}_old"; fi ;;
    killed)  # a sweep killed, then its resume killed too
      kill_at "$kind" "$dir" "$frac2"
      check_dir "$kind" "$dir" -
      MODE="killed-then-resumed" ;;
  esac
  kill_at "$kind" "$dir" "$frac"
  check_dir "$kind" "$dir" "$old"
  s=${STATE%% *}
  STATES[$kind.$s]=$(( ${STATES[$kind.$s]:-0} + 1 ))
  [[ "$STATE" =~ tmp=([0-9]+)\ stray=([0-9]+) ]] && TMPSEEN=$((TMPSEEN + BASH_REMATCH[1])) STRAYS=$((STRAYS + BASH_REMATCH[2]))
  # The next uninterrupted run (for the sweep: the resume) into the same directory.
  cmdline "$kind" NEW "$dir"
  "$RCAC" "${CMD[@]}" >"$TMP/rerun.out" 2>&1 || fail "seed $seed, kill $KILL_NO ($kind, $WHAT): the next run failed: $(cat "$TMP/rerun.out")"
  WHAT="$WHAT, then rerun"
  check_dir "$kind" "$dir" - final
  [ "$kind" != sweep ] || cmp -s "$dir/table.csv" "$TMP/ref/sweep/table.csv" || fail "seed $seed, kill $KILL_NO: resumed table.csv differs"
  rm -rf "$dir"
done 3<"$TMP/plan"
total=0
for kind in $KINDS; do total=$((total + KILLS[$kind])); done
[ "$total" -ge "$kills_wanted" ] || fail "only $total kills"

# ------------------------------------------------------------------ a resume never accepts a damaged point
KILL_NO=0 WHAT="damaged points"
cp -a "$TMP/ref/sweep" "$TMP/damaged"
rm -f "$TMP/damaged/table.csv" "$TMP/damaged/manifest.json"
head -c 40 "$TMP/ref/sweep/points/000005.json" >"$TMP/damaged/points/000005.json"     # truncated
cp "$TMP/ref/sweep/points/000008.json" "$TMP/damaged/points/000007.json"              # another point's
printf '{"point": 9, "params": {}, "metrics": []}\n' >"$TMP/damaged/points/000009.json" # incomplete
: >"$TMP/damaged/points/000011.json"                                                   # empty
echo '{"point": 12' >"$TMP/damaged/points/000012.json.tmp.1.0"                        # a stray temporary
echo junk >"$TMP/damaged/table.csv.tmp.1.0"
echo junk >"$TMP/damaged/sweep.json.tmp.1.0"
cmdline sweep NEW "$TMP/damaged"
expect_status 0 "$RCAC" "${CMD[@]}"
printf '%s\n' "$OUT" | grep -q "(52 resumed, 4 computed)" || fail "damaged points: expected 4 recomputed: $OUT"
check_dir sweep "$TMP/damaged" - final
cmp -s "$TMP/damaged/table.csv" "$TMP/ref/sweep/table.csv" || fail "damaged points: table.csv differs"

# ------------------------------------------------------------------ deterministic windows (strace)
# A kill between trace.csv's rename and manifest.json's, in a directory holding another run's result,
# and a second writer during that window: widened by strace delaying the second fsync (the manifest's).
# Before the fix these left the previous manifest beside the new trace.csv (golden verify: SHA-256 mismatch).
if command -v strace >/dev/null 2>&1 && strace -f -qq -o /dev/null true 2>/dev/null; then
  KILL_NO=0
  slow_manifest() {  # slow_manifest DIR ARGS...: rcac ARGS with the 2nd fsync delayed 3 s, in the background; sets SPID
    strace -f -qq -o /dev/null -e trace=fsync -e inject=fsync:delay_enter=3000000:when=2 "$RCAC" "$@" >/dev/null 2>&1 &
    SPID=$!
  }
  tracee() { pgrep -P "$1" 2>/dev/null || cat "/proc/$1/task/$1/children" 2>/dev/null; }
  wait_for_trace() {  # wait_for_trace DIR REF: until DIR/trace.csv is REF's (up to 5 s)
    local i
    for i in $(seq 1 500); do cmp -s "$1/trace.csv" "$2/trace.csv" && return 0; sleep 0.01; done
    fail "strace window: $1/trace.csv never became the new one"
  }
  WHAT="kill in the manifest window, previous result present"
  cp -a "$TMP/ref/run_ref_old" "$TMP/win1"
  cmdline run_ref NEW "$TMP/win1"
  slow_manifest "${CMD[@]}"
  wait_for_trace "$TMP/win1" "$TMP/ref/run_ref"
  # shellcheck disable=SC2046  # one pid per word
  kill -9 $(tracee $SPID) 2>/dev/null
  wait $SPID 2>/dev/null
  check_dir run_ref "$TMP/win1" "$TMP/ref/run_ref_old"
  [ "${STATE%% *}" = data-without-manifest ] || fail "strace window: expected the new trace.csv without a manifest, got $STATE"
  WHAT="second writer in the manifest window"
  cmdline run_ref NEW "$TMP/win2"
  slow_manifest "${CMD[@]}"
  wait_for_trace "$TMP/win2" "$TMP/ref/run_ref"
  cmdline run_ref OLD "$TMP/win2"
  "$RCAC" "${CMD[@]}" >"$TMP/second.out" 2>&1 || fail "strace window: the second writer failed: $(cat "$TMP/second.out")"
  wait $SPID || fail "strace window: the first writer failed"
  check_dir run_ref "$TMP/win2" "$TMP/ref/run_ref_old"
  case "$STATE" in new* | old*) ;; *) fail "strace window: two writers left $STATE" ;; esac
  window_note="strace windows: ok"
else
  window_note="strace windows: skipped (no strace or ptrace not permitted)"
fi

# ------------------------------------------------------------------ two processes, one directory
# Sweep: the second is refused while the first holds DIR/.lock (a longer sweep, so the first still runs).
KILL_NO=0 WHAT="two sweeps"
"$RCAC" sweep misalignment --step 2 --jobs 1 --out "$TMP/two" >"$TMP/first.out" 2>&1 &
pid=$!
for i in $(seq 1 500); do [ -e "$TMP/two/.lock" ] && break; sleep 0.01; done
sleep 0.05
kill -0 $pid 2>/dev/null || fail "two sweeps: the first ended before the second started (a slower machine than expected?)"
expect_error 2 out "$RCAC" sweep misalignment --step 2 --jobs 1 --out "$TMP/two"
printf '%s' "$ERR" | grep -q "in use by another rcac sweep" || fail "two sweeps: $ERR"
wait $pid || fail "two sweeps: the first failed: $(cat "$TMP/first.out")"
"$RCAC" sweep misalignment --step 2 --jobs 1 --out "$TMP/two" >/dev/null 2>&1 || fail "two sweeps: resume after"

# run --out / golden generate: two writers of different configurations at once, the second started at a
# random offset: each succeeds (or is refused: exit 2, one line naming out); the directory ends with one
# complete result (one of the two, byte for byte), no temporaries.
declare -A PAIR_RESULT
while read -r -u 3 kind pair frac _; do
  [ "$kind" = pair ] || continue
  KILL_NO=$((KILL_NO + 1))
  dir="$TMP/pair$KILL_NO"
  case "$pair" in
    run_ref) a=(run_ref NEW) b=(run_ref OLD) ;;
    golden) a=(golden NEW) b=(golden OLD) ;;
    mixed) a=(golden NEW) b=(run_ref NEW) ;;
  esac
  seconds "$frac" "${DUR[${a[0]}]}"; delay=$DELAY
  WHAT="two writers ($pair), the second after $delay s"
  cmdline "${a[@]}" "$dir"
  "$RCAC" "${CMD[@]}" >"$TMP/a.out" 2>&1 &
  pa=$!
  nap "$delay"
  cmdline "${b[@]}" "$dir"
  "$RCAC" "${CMD[@]}" >"$TMP/b.out" 2>&1
  sb=$?
  wait $pa
  sa=$?
  for s in "$sa:a" "$sb:b"; do
    case "${s%%:*}" in
      0) ;;
      2) [ "$(grep -c . "$TMP/${s#*:}.out")" -eq 1 ] && grep -q '^rcac: error: out: ' "$TMP/${s#*:}.out" ||
           fail "seed $seed, $WHAT: exit 2 without one line naming out: $(cat "$TMP/${s#*:}.out")" ;;
      *) fail "seed $seed, $WHAT: exit ${s%%:*}: $(cat "$TMP/${s#*:}.out")" ;;
    esac
  done
  # Which result is there: the manifest lists one writer's files, with their checksums.
  if [ "$pair" = mixed ]; then
    # run's manifest may be left beside golden's Theta.csv: not listed there, so ignored (verify too).
    refs=("$TMP/ref/golden" "$TMP/ref/run_ref") names="${NAMES[golden]}" labels=(golden run)
  else
    refs=("$TMP/ref/${a[0]}" "$TMP/ref/${a[0]}_old") names="${NAMES[${a[0]}]}" labels=(first second)
  fi
  STATE=$("${PY[@]}" "$TMP/check_out.py" "$dir" "$names" "${refs[@]}") || fail "seed $seed, $WHAT: $STATE"
  case "$STATE" in
    "new tmp=0"*) r=${labels[0]} ;;
    "old tmp=0"*) r=${labels[1]} ;;
    *) fail "seed $seed, $WHAT: left $STATE" ;;
  esac
  "$RCAC" golden verify --samples 2 "$dir" >"$TMP/verify.out" 2>&1 || fail "seed $seed, $WHAT: golden verify: $(cat "$TMP/verify.out")"
  PAIR_RESULT[$pair]="${PAIR_RESULT[$pair]:-}${PAIR_RESULT[$pair]:+ }exit $sa/$sb->$r"
  rm -rf "$dir"
done 3<"$TMP/plan"

# ------------------------------------------------------------------ summary
elapsed=$(( $(now_ms) - t_start ))
echo "kill9: seed $seed: $total kills in $((elapsed / 1000)).$(( (elapsed % 1000) / 100 )) s"
for kind in $KINDS; do
  st=""
  for s in none old new data-without-manifest points table-without-manifest complete; do
    [ -n "${STATES[$kind.$s]:-}" ] && st="$st $s ${STATES[$kind.$s]}"
  done
  printf '  %-9s %2d kills: %2d mid-run, %2d after completion; directory after the kill:%s\n' \
    "$kind" "${KILLS[$kind]}" "${MID[$kind]}" "${AFTER[$kind]}" "$st"
done
echo "  temporaries (NAME.tmp.PID.N) found after the kills: $TMPSEEN, all removed by the next run; write probes (.rcac-probe.PID, ignored): $STRAYS"
echo "  damaged points: recomputed on resume, table.csv identical; $window_note"
echo "  two sweeps on one directory: the second refused (exit 2, out: in use)"
for pair in run_ref golden mixed; do
  echo "  two writers ($pair, first/second exit -> result left): ${PAIR_RESULT[$pair]:-}"
done
echo "kill9: ok"
