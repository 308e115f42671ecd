"""The wrong variant (CROSSCHECK_WRONG_VARIANT=1: the sign of u_f in the Θ update) must fail the
suite, and fail it by a Hypothesis counterexample of the RCAC step only; the plant tests still pass.
Exit status 0 when that is so (CTest: python_crosscheck_wrong_variant)."""

import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
env = dict(os.environ, CROSSCHECK_WRONG_VARIANT="1")
# The suite runs in this directory: a relative PYTHONPATH (e.g. build/python) made absolute first.
if env.get("PYTHONPATH"):
    env["PYTHONPATH"] = os.pathsep.join(os.path.abspath(p) for p in env["PYTHONPATH"].split(os.pathsep))
p = subprocess.run([sys.executable, "-m", "unittest", "-v", "test_crosscheck"], cwd=here, env=env,
                   capture_output=True, text=True)
out = p.stdout + p.stderr
print(out)
checks = {
    "the suite fails": p.returncode != 0,
    "the RCAC step test fails": "FAIL: test_rcac_step_against_module" in out,
    "by a Hypothesis counterexample": "Falsifying example" in out,
    "the plant tests pass": "test_plant_against_module (test_crosscheck.Plant" in out
                            and "FAIL: test_plant_against_module" not in out
                            and "FAIL: test_B_cmg_at_rest" not in out,
}
for what, ok in checks.items():
    print(("ok      " if ok else "MISSING ") + what)
sys.exit(0 if all(checks.values()) else 1)
