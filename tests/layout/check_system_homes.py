#!/usr/bin/env python3
"""Code names a system only in that system's own folders and in the one registration.

docs/ARCHITECTURE.md ("Adding a system") lists what a new system adds; this check keeps the list
true: every file of code (C++, CMake, Python, shell) outside a system's homes that names a system
(its name in code, comments left out, also as a part of a longer name: sgcmg_run, "magnetic_plant")
is reported, and the check fails.

A system's homes are the paths with a folder of its name (reference/.../systems/sgcmg/, tests/sgcmg/,
tests/cli/sgcmg/, oracles/sgcmg/, ...) and, in the folders that hold one file per system
(FILE_HOME_DIRS), a file whose name starts with "name." or "name_" (scenario/src/systems/sgcmg.cpp,
bench/sgcmg.cpp, bench/sgcmg_python_speed_ratio.sh); elsewhere a file named so is no home. The systems are the scenario parts of
scenario/include/rcac/scenario/systems/; the registration is scenario/include/rcac/scenario/systems.hpp.
EXCEPTIONS below are the places that name systems on purpose, each with its reason.

Usage: check_system_homes.py SOURCE_DIR
"""
import os
import re
import subprocess
import sys

# path -> why it may name a system
EXCEPTIONS = {
    "scenario/include/rcac/scenario/systems.hpp": "the registration",
    "scenario/include/rcac/scenario/scenario.hpp": "the typed accessors sc.sgcmg(), sc.magnetic(); optional for a new system (part<P>() serves it)",
    "tests/test_scenario_json.cpp": "the scenario format's tests, which read and write every system's part",
    "tests/layout/check_system_homes.py": "this check",
    "tests/cli/scenario.sh": "checks `rcac scenario show` of every built-in scenario, each system's keys",
    "tests/install/install_package.sh": "a user's program against the installed package, which holds every system",
    "tools/migrate_golden_format2.py": "converts System A's golden files of manifest format 1, which predates System B",
    "tools/mutation_check.sh": "names the files of each system that its mutations change",
    "tests/mutation/enclosure_mutation.sh": "names the file of each system that its mutation changes",
    # A request for every eval component of every system (System B's names start with its own):
    "fuzz/make_corpus.sh": "the fuzz corpus' seed requests, one or more per component",
    "python/tests/enclosure_requests.py": "the random requests of the enclosure tests, a generator per component",
    "python/tests/test_enclosures.py": "the enclosure tests of every component, an undecided branch of magnetic_rls_step among them",
    "python/tests/test_module_vs_cli.py": "a request per component, answered by the module and by the command line",
    "tests/docs/check_output_keys.py": "a request per component, its response's keys checked against docs/CLI.md",
    "tests/toolchains/sanitize.sh": "the CLI tests that run under the sanitizers, by name (cli_magnetic_plant among them)",
}
FILE_HOME_DIRS = ("scenario/include/rcac/scenario/systems", "scenario/src/systems", "bench")
CODE = re.compile(r"(\.(cpp|hpp|h|in|py|sh|cmake)|CMakeLists\.txt)$")
SKIP_DIRS = ("docs/", "golden/", "data/", "examples/", "fuzz/corpus/")


def strip_comments(text, path):
    if path.endswith((".py", ".sh", ".cmake", "CMakeLists.txt")) or (path.endswith(".in") and "cmake" in path):
        return "\n".join(line.split("#", 1)[0] if not line.lstrip().startswith("#!") else "" for line in text.splitlines())
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return "\n".join(line.split("//", 1)[0] for line in text.splitlines())


def is_home(path, system):
    """Whether path is in a folder named system, or a file of system's in a folder of FILE_HOME_DIRS."""
    folder, name = os.path.split(path)
    if system in folder.split("/"):
        return True
    return folder in FILE_HOME_DIRS and re.match(re.escape(system) + r"[._]", name) is not None


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "."
    systems_dir = os.path.join(src, "scenario/include/rcac/scenario/systems")
    systems = sorted(f[:-4] for f in os.listdir(systems_dir) if f.endswith(".hpp"))
    if not systems:
        print("no systems found in " + systems_dir)
        return 1
    files = subprocess.run(["git", "-C", src, "ls-files"], capture_output=True, text=True, check=True).stdout.split()
    # Not \b: "_" is a word character, and sgcmg_run or "magnetic_plant" name a system too.
    word = re.compile(r"(?<![A-Za-z0-9])(" + "|".join(map(re.escape, systems)) + r")(?![A-Za-z0-9])")
    bad = []
    for path in files:
        if not CODE.search(path) or path.startswith(SKIP_DIRS) or path in EXCEPTIONS:
            continue
        if any(is_home(path, s) for s in systems):
            continue
        full = os.path.join(src, path)
        if not os.path.isfile(full):
            continue
        code = strip_comments(open(full, encoding="utf-8", errors="replace").read(), path)
        names = sorted(set(word.findall(code)))
        if names:
            line = next(i for i, l in enumerate(code.splitlines(), 1) if word.search(l))
            bad.append(f"{path}:{line}: names {', '.join(names)}")
    for b in bad:
        print(b)
    print(f"check_system_homes: {len(files)} files, systems {', '.join(systems)}: "
          + ("every system is named only in its homes and the registration" if not bad else f"{len(bad)} files name a system outside its homes"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
