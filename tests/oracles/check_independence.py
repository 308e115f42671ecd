#!/usr/bin/env python3
"""The oracles stay independent of the project (oracles/README.md, "The rule").

Usage: python3 tests/oracles/check_independence.py SOURCE_DIR

Every *.py under SOURCE_DIR/oracles/ except the harnesses (compare_*.py) is an oracle. An
oracle fails the check if it
  - imports a module that is neither in the standard library nor numpy / scipy (rcac above all),
    or imports relatively (a sibling file of the project);
  - imports dynamically (__import__, importlib.import_module, spec_from_file_location, runpy,
    SourceFileLoader, ...), but for __import__ / import_module of a constant allowed name;
  - touches sys.path (or `from sys import path`), site.addsitedir, or names PYTHONPATH;
  - starts a process (subprocess, os.system / popen / exec* / spawn*): the rcac executable is the
    harness's to run;
  - names a C++ source folder of the project (reference/, fast/, common/, scenario/, cli/,
    engine/, testing/, fuzz/, proofs_checks/, python/src/, build/), in code or in its text, or joins
    one into a path, or names a C++ file (.cpp, .hpp, .cc, .cxx, .hxx).
Exit status 0 when every oracle passes, 1 otherwise (each finding printed as FILE:LINE: reason).
"""
import ast
import os
import re
import sys

# The comparison harnesses, named compare_*.py (in any system's folder): they run rcac (executable
# or module) and an oracle, so they may import and run anything.
def is_harness(rel):
    return os.path.basename(rel).startswith("compare_")



ALLOWED_THIRD_PARTY = {"numpy", "scipy"}
CPP_FOLDERS = ("reference", "fast", "common", "scenario", "cli", "engine", "testing", "fuzz",
               "proofs_checks", "build", "python/src")
FOLDER_RE = re.compile(r"(?<![\w.-])(" + "|".join(re.escape(f) for f in CPP_FOLDERS) + r")/")
CPP_FILE_RE = re.compile(r"\b[\w/.-]+\.(cpp|hpp|cc|cxx|hxx)\b")
DYNAMIC_IMPORTS = {"__import__", "import_module", "spec_from_file_location", "SourceFileLoader",
                   "run_path", "run_module", "exec_module", "load_module", "addsitedir"}
PROCESS_CALLS = {"system", "popen", "execv", "execve", "execvp", "execvpe", "execl", "execle", "execlp",
                 "execlpe", "spawnv", "spawnve", "spawnvp", "spawnvpe", "spawnl", "spawnle", "posix_spawn",
                 "posix_spawnp", "startfile"}


def allowed_module(name):
    top = name.split(".")[0]
    return top in sys.stdlib_module_names or top in ALLOWED_THIRD_PARTY


def check_file(path, rel):
    text = open(path, encoding="utf-8").read()
    findings = []

    def bad(line, reason):
        findings.append(f"{rel}:{line}: {reason}")

    try:
        tree = ast.parse(text, filename=rel)
    except SyntaxError as e:
        return [f"{rel}:{e.lineno}: does not parse: {e.msg}"]
    # __import__("scipy") / importlib.import_module("numpy"): a constant, allowed name is no escape.
    harmless = {id(n.func) for n in ast.walk(tree) if isinstance(n, ast.Call)
                and getattr(n.func, "attr", getattr(n.func, "id", "")) in ("__import__", "import_module")
                and n.args and isinstance(n.args[0], ast.Constant) and isinstance(n.args[0].value, str)
                and n.args[0].value.split(".")[0] != "subprocess" and allowed_module(n.args[0].value)}
    for node in ast.walk(tree):
        if id(node) in harmless:
            continue
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "rcac":
                    bad(node.lineno, f"imports {a.name} (the project's module)")
                elif a.name.split(".")[0] == "subprocess":
                    bad(node.lineno, "imports subprocess (an oracle runs no process; the harness runs rcac)")
                elif not allowed_module(a.name):
                    bad(node.lineno, f"imports {a.name}: neither the standard library nor numpy / scipy")
        elif isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            if node.level:
                bad(node.lineno, f"relative import (from {'.' * node.level}{mod} import ...)")
            elif mod.split(".")[0] == "rcac":
                bad(node.lineno, f"imports from {mod} (the project's module)")
            elif mod.split(".")[0] == "subprocess":
                bad(node.lineno, "imports from subprocess (an oracle runs no process)")
            elif not allowed_module(mod):
                bad(node.lineno, f"imports from {mod}: neither the standard library nor numpy / scipy")
            elif mod == "sys" and any(a.name == "path" for a in node.names):
                bad(node.lineno, "imports sys.path")
        elif isinstance(node, ast.Attribute):
            if node.attr == "path" and isinstance(node.value, ast.Name) and node.value.id == "sys":
                bad(node.lineno, "uses sys.path")
            elif node.attr in PROCESS_CALLS and isinstance(node.value, ast.Name) and node.value.id == "os":
                bad(node.lineno, f"os.{node.attr}: an oracle runs no process")
            elif node.attr in DYNAMIC_IMPORTS:
                bad(node.lineno, f"dynamic import ({node.attr})")
        elif isinstance(node, ast.Name) and node.id in DYNAMIC_IMPORTS:
            bad(node.lineno, f"dynamic import ({node.id})")
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) and "PYTHONPATH" in node.value:
            bad(node.lineno, "names PYTHONPATH")
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name in ("join", "joinpath", "Path", "PurePath"):  # a C++ folder joined into a path
                for arg in node.args:
                    if isinstance(arg, ast.Constant) and isinstance(arg.value, str) and arg.value.strip("/") in CPP_FOLDERS:
                        bad(node.lineno, f"joins the C++ folder {arg.value!r} into a path")
        elif isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):  # pathlib: p / "reference"
            for side in (node.left, node.right):
                if isinstance(side, ast.Constant) and isinstance(side.value, str) and side.value.strip("/") in CPP_FOLDERS:
                    bad(node.lineno, f"joins the C++ folder {side.value!r} into a path")
    for i, line in enumerate(text.splitlines(), 1):  # code, comments and docstrings alike
        m = FOLDER_RE.search(line)
        if m:
            bad(i, f"names the C++ folder {m.group(1)}/")
        m = CPP_FILE_RE.search(line)
        if m:
            bad(i, f"names the C++ file {m.group(0)}")
    return findings


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = os.path.join(sys.argv[1], "oracles")
    files = sorted(os.path.relpath(os.path.join(d, f), root).replace(os.sep, "/")
                   for d, _, fs in os.walk(root) for f in fs if f.endswith(".py"))
    harnesses = [f for f in files if is_harness(f)]
    oracles = [f for f in files if not is_harness(f)]
    problems = []
    if not oracles:
        problems.append(f"no oracle found under {root}")
    for rel in oracles:
        problems += check_file(os.path.join(root, rel), "oracles/" + rel)
    for p in problems:
        print(p)
    print(f"check_independence: {len(oracles)} oracle file(s) ({', '.join(oracles)}); harnesses exempt: "
          f"{', '.join(harnesses) or 'none'}; {'FAIL' if problems else 'ok'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
