#!/usr/bin/env python3
"""check_system_homes.py can fail: run on a small repository of two systems, alpha and beta, it
reports every file that names a system outside its homes and passes the homes.

Usage: test_check_system_homes.py (ctest layout_system_homes_self_test)
"""
import os
import subprocess
import sys
import tempfile

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_system_homes.py")

FILES = {
    # The systems (the check finds them here) and the registration.
    "scenario/include/rcac/scenario/systems/alpha.hpp": "struct AlphaParameters {};  // alpha\n",
    "scenario/include/rcac/scenario/systems/beta.hpp": "int beta = 1;\n",
    "scenario/include/rcac/scenario/systems.hpp": '#include "systems/alpha.hpp"\n#include "systems/beta.hpp"\n',
    # Homes: a folder of the system's name; a file of the system's in a folder of one file per system.
    "reference/include/rcac/reference/systems/alpha/plant.hpp": "int alpha_rhs();\n",
    "tests/beta/test_beta.cpp": "int beta_test = beta;\n",
    "bench/alpha.cpp": "void BM_alpha();\n",
    "scenario/src/systems/beta.cpp": "int beta_value = 2;\n",
    # Not homes: each names a system and must be reported.
    "engine/src/alpha_helpers.cpp": "int alpha_helper();\n",         # named like a home, in a shared folder
    "engine/src/dispatch.cpp": 'const char* c = "beta_plant";\n',    # the name inside a longer one
    "tools/run.sh": "rcac run --scenario x  # fine\necho alpha\n",    # after a comment line
    # Shared files that do not name a system in code: not reported.
    "engine/src/registry.cpp": "// alpha and beta in a comment only\nint n = 2;\n",
    "common/src/alphabet.cpp": "int alphabet = 26;  // a longer word is not the name\n",
}
EXPECTED = {"engine/src/alpha_helpers.cpp", "engine/src/dispatch.cpp", "tools/run.sh"}


def main():
    with tempfile.TemporaryDirectory() as repo:
        for path, text in FILES.items():
            os.makedirs(os.path.join(repo, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(repo, path), "w") as f:
                f.write(text)
        subprocess.run(["git", "init", "-q", repo], check=True)
        subprocess.run(["git", "-C", repo, "add", "."], check=True)
        r = subprocess.run([sys.executable, CHECK, repo], capture_output=True, text=True)
    reported = {line.split(":", 1)[0] for line in r.stdout.splitlines() if ": names " in line}
    ok = r.returncode == 1 and reported == EXPECTED
    print(r.stdout, end="")
    if not ok:
        print(f"FAIL: exit {r.returncode}; reported {sorted(reported)}, expected {sorted(EXPECTED)}")
        return 1
    print("check_system_homes fails where it must: " + ", ".join(sorted(EXPECTED)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
