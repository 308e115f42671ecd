# `rcac golden generate` and `rcac golden verify`: a good dataset verifies (exit 0); a tampered,
# truncated, incomplete or inconsistent one fails with exit 4 and a one-line reason.
# Usage: bash golden.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

# Long double, certified by mp50, over 1 s (11 samples). Without mp50 (have_mp), the parts that
# need it are left out.
if have_mp; then
expect_status 0 "$RCAC" golden generate --scenario nominal --precision long-double --duration 1 \
  --Theta-steps 0,5,10 --certify-precision mp50 --certify-window 0.5 --out "$TMP/ld"
printf '%s\n' "$OUT" | grep -q "certified *mp50" || fail "no certification line: $OUT"
python3 - "$TMP/ld" <<'PY' || fail "golden contents"
import csv, hashlib, json, sys
d = sys.argv[1]
m = json.load(open(d + "/manifest.json"))
assert m["kind"] == "golden" and m["precision"] == "long-double" and m["Theta_steps"] == [0, 5, 10]
for f in ["trace.csv", "Theta.csv"]:
    assert m["files"][f]["sha256"] == hashlib.sha256(open(d + "/" + f, "rb").read()).hexdigest(), f
rows = [r for r in csv.reader(l for l in open(d + "/Theta.csv") if not l.startswith("#"))]
assert rows[0] == ["k"] + ["Theta_%d" % i for i in range(1, 89)], rows[0][:3]
assert [r[0] for r in rows[1:]] == ["0", "5", "10"]
c = m["certification"]
assert c["precision"] == "mp50"
assert 10 < c["min_digits"] <= 21, c["min_digits"]
assert set(c["channels"]) >= {"R_B_11", "u_1", "z_7", "phi_eig_deg"}
assert all(10 < v["family_digits"] <= 21 and v["relative_digits"] <= v["family_digits"] + 1e-9 for v in c["channels"].values()), c["channels"]
ev = c["evolution"]
assert ev["window_s"] == 0.5 and ev["t_end_s"] == [0.5, 1.0] and len(ev["min_digits"]) == 2, ev
assert "Theta" in c and c["Theta"]["min_digits"] > 5
PY
else
  expect_status 0 "$RCAC" golden generate --scenario nominal --precision long-double --duration 1 --Theta-steps 0,5,10 --out "$TMP/ld"
fi
expect_status 0 "$RCAC" golden verify "$TMP/ld"
printf '%s\n' "$OUT" | grep -q "golden verify: OK" || fail "verify output: $OUT"

# mp50 (the default precision), re-simulated in mp50 and, faster, in long double.
if have_mp; then
  expect_status 0 "$RCAC" golden generate --scenario slew --duration 1 --out "$TMP/mp50"
  expect_status 0 "$RCAC" golden verify "$TMP/mp50"
  expect_status 0 "$RCAC" golden verify "$TMP/mp50" --precision long-double --samples 10
  printf '%s\n' "$OUT" | grep -q "long-double agreement only" || fail "lower-precision verify not labelled: $OUT"
fi
# A run --out directory verifies too (no Theta.csv).
expect_status 0 "$RCAC" run --path fast --set duration_s=2 --out "$TMP/run"
expect_status 0 "$RCAC" golden verify "$TMP/run"

# Failures: exit 4, one line naming the file.
fresh() { rm -rf "$TMP/t"; cp -r "$TMP/ld" "$TMP/t"; }
fresh; sed -i '5s/1/2/' "$TMP/t/trace.csv"
expect_error 4 trace.csv "$RCAC" golden verify "$TMP/t"
printf '%s' "$ERR" | grep -q "SHA-256" || fail "tamper reason: $ERR"
fresh; head -c 3000 "$TMP/ld/trace.csv" > "$TMP/t/trace.csv"
expect_error 4 trace.csv "$RCAC" golden verify "$TMP/t"
printf '%s' "$ERR" | grep -q "truncated" || fail "truncation reason: $ERR"
fresh; rm "$TMP/t/Theta.csv"
expect_error 4 Theta.csv "$RCAC" golden verify "$TMP/t"
fresh; python3 -c 'import json,sys; p=sys.argv[1]; m=json.load(open(p)); del m["integrator"]; json.dump(m, open(p, "w"))' "$TMP/t/manifest.json"
expect_error 4 manifest.json "$RCAC" golden verify "$TMP/t"
printf '%s' "$ERR" | grep -q 'missing key "integrator"' || fail "missing key reason: $ERR"
fresh; head -c 500 "$TMP/ld/manifest.json" > "$TMP/t/manifest.json"
expect_error 4 manifest.json "$RCAC" golden verify "$TMP/t"
fresh; rm "$TMP/t/manifest.json"
expect_error 4 manifest.json "$RCAC" golden verify "$TMP/t"
expect_error 4 manifest.json "$RCAC" golden verify "$TMP/does-not-exist"
# Scenario in the manifest edited: not a valid scenario.
fresh; python3 -c 'import json,sys; p=sys.argv[1]; m=json.load(open(p)); m["scenario"]["n_c"]=0; json.dump(m, open(p, "w"))' "$TMP/t/manifest.json"
expect_error 4 manifest.json "$RCAC" golden verify "$TMP/t"
# Hostile manifests: counts that do not fit (a float such as 1e300 made the conversion
# undefined, found by UBSan), a listed file that is not a plain name of the directory.
for edit in 'm["Theta_dim"]=1e300' 'm["Theta_steps"]=[1e300]' 'm["Theta_steps"]=[-1]' 'm["results"]["diverged"]="no"' \
            'm["files"]["../../etc/passwd"]=m["files"]["trace.csv"]' 'm["files"]["/dev/zero"]={"sha256":"0","bytes":0}' \
            'm["trace_columns"]=[1,2]' 'm["integrator"]["tolerance"]=1e-16'; do
  fresh; python3 -c 'import json,sys; p=sys.argv[1]; m=json.load(open(p)); exec(sys.argv[2]); json.dump(m, open(p, "w"))' "$TMP/t/manifest.json" "$edit"
  expect_error 4 manifest.json "$RCAC" golden verify "$TMP/t"
done
# A changed value with a matching checksum: caught by the re-simulation.
fresh; python3 - "$TMP/t" <<'PY'
import hashlib, json, sys
d = sys.argv[1]
lines = open(d + "/trace.csv").read().split("\n")
i = next(n for n, l in enumerate(lines) if l.startswith("7,"))
f = lines[i].split(",")
f[3] = repr(float(f[3]) * (1 + 1e-9))   # R_B_12 at k = 7
lines[i] = ",".join(f)
text = "\n".join(lines)
open(d + "/trace.csv", "w").write(text)
m = json.load(open(d + "/manifest.json"))
m["files"]["trace.csv"] = {"sha256": hashlib.sha256(text.encode()).hexdigest(), "bytes": len(text.encode())}
json.dump(m, open(d + "/manifest.json", "w"))
PY
expect_error 4 trace.csv "$RCAC" golden verify "$TMP/t"
printf '%s' "$ERR" | grep -q "re-simulation" || fail "re-simulation reason: $ERR"
# A malformed CSV with a matching checksum: a row of the wrong length.
fresh; python3 - "$TMP/t" <<'PY'
import hashlib, json, sys
d = sys.argv[1]
text = open(d + "/trace.csv").read().replace("\n7,", "\n7,0,", 1)
open(d + "/trace.csv", "w").write(text)
m = json.load(open(d + "/manifest.json"))
m["files"]["trace.csv"] = {"sha256": hashlib.sha256(text.encode()).hexdigest(), "bytes": len(text.encode())}
json.dump(m, open(d + "/manifest.json", "w"))
PY
expect_error 4 trace.csv "$RCAC" golden verify "$TMP/t"
printf '%s' "$ERR" | grep -q "expected 34 fields" || fail "CSV reason: $ERR"

# A diverging golden run is written, flagged, exits 3, and verifies.
expect_status 3 "$RCAC" golden generate --scenario thrusters --precision long-double --set options.thruster_h_sign=printed \
  --duration 100 --Theta-steps 1,2 --out "$TMP/div"
expect_status 0 "$RCAC" golden verify "$TMP/div"
echo "golden.sh: ok"
