# System B's closed loop, both paths, against the independent NumPy implementation of
# oracles/magnetic/ (written from the paper and the docs, not from the C++): the first 100
# samples (1000 s) of the averaged and the decentralized controller at tunings that move the
# spacecraft. Thresholds are compare_magnetic.py's defaults (R 1e-9, omega 1e-12 rad/s,
# u 1e-12 N m, d 1e-9 A m^2, phi 1e-7 deg); over 1000 s the measured differences are
# 1e-12 or below (oracles/magnetic/README.md).
# shellcheck source=common.sh
source "$2/tests/cli/common.sh"
PY=/usr/bin/python3  # Debian's interpreter, with python3-numpy (scripts/setup.sh)
"$PY" -c "import numpy" 2>/dev/null || fail "python3-numpy is missing from $PY (run scripts/setup.sh)"
for case in "M2R-arbitrary-averaged R_U=3e-4" "M2S-cylinder-decentralized R_U=3e-3"; do
  set -- $case
  RCAC_BIN="$RCAC" "$PY" "$SRC/oracles/magnetic/compare_magnetic.py" --scenario "$1" --set "$2" --set duration_s=1000 \
    --work "$TMP/independent-$1" --json > "$TMP/independent.json" || fail "compare_magnetic.py $case"
  "$PY" - "$TMP/independent.json" "$case" <<'PY' || fail "independent cross-check: $case"
import json, sys
j = json.load(open(sys.argv[1]))
for pair in ("independent-reference", "independent-fast"):
    beyond = {g: k for g, k in j["pairs"][pair]["first_beyond"].items() if k is not None}
    assert not beyond, f"{sys.argv[2]}: {pair} differs beyond the thresholds {j['thresholds']} first at samples {beyond}"
    assert j["pairs"][pair]["rows"][0] == j["pairs"][pair]["rows"][1] == 101, j["pairs"][pair]["rows"]
PY
done
echo "independent_magnetic.sh: ok"
