"""`cmake --install` puts the package where the Debian python3 finds it: installed into a temporary
prefix, it imports from PREFIX/<install dir> alone (run from elsewhere) and answers; and for the
prefixes /usr/local and /usr that directory is on the interpreter's own sys.path.
Usage: check_install.py CMAKE BUILD_DIR INSTALL_DIR (relative to the prefix)"""

import os
import subprocess
import sys
import tempfile

cmake, build, rel = sys.argv[1:4]
for prefix in ("/usr/local", "/usr"):
    assert os.path.join(prefix, rel) in sys.path, f"{prefix}/{rel} is not on {sys.executable}'s path: {sys.path}"
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([cmake, "--install", build, "--prefix", tmp], check=True, stdout=subprocess.DEVNULL)
    site = os.path.join(tmp, rel)
    code = ("import rcac, rcac.testing.strategies, numpy as np; "
            "assert rcac.__file__.startswith(%r), rcac.__file__; "
            "r = rcac.eval({'component': 'performance', 'R_B': np.eye(3), 'omega': [0, 0, 0], 'R_C': np.eye(3), "
            "'omega_C': [0, 0, 0]}, path='fast'); assert r['eigenangle_deg'] == 0.0, r; print('ok', rcac.__file__)" % site)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = site
    subprocess.run([sys.executable, "-c", code], check=True, cwd=tmp, env=env)
