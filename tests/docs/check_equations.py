#!/usr/bin/env python3
"""Keeps docs/EQUATIONS.md current (CTest: docs_equations).

EQUATIONS.md maps each equation of the papers to the functions that implement it in each path and
to the tests and proof checks that check it. This test fails when
  * a cell names `path:symbol` and the file does not exist or does not contain the symbol
    (a function, class or test that was renamed or removed);
  * an equation number that the reference or fast code cites, e.g. (A.30) or (A.9–A.15), has no
    row (a new equation implemented but not mapped);
  * a row has no reference function or nothing that checks it.
Usage: check_equations.py SOURCE_DIR
"""
import os
import re
import sys

src = sys.argv[1] if len(sys.argv) > 1 else "."
doc = open(os.path.join(src, "docs/EQUATIONS.md"), encoding="utf-8").read()
errors = []

LABEL = re.compile(r"\((A|B)\.([A-Z]?)(\d+)(?:\s*[–-]\s*(?:A|B)\.[A-Z]?(\d+))?\)")


def labels(text):
    """Every equation number in text, ranges expanded: (A.9–A.15) -> A.9, ..., A.15."""
    out = set()
    for m in LABEL.finditer(text):
        paper, appendix, first, last = m.group(1), m.group(2), int(m.group(3)), m.group(4)
        for n in range(first, (int(last) if last else first) + 1):
            out.add(f"{paper}.{appendix}{n}")
    return out


rows = [line for line in doc.splitlines() if line.startswith("| (")]
if not rows:
    errors.append("docs/EQUATIONS.md: no table rows starting with '| ('")
mapped = set()
for row in rows:
    cells = [c.strip() for c in row.strip().strip("|").split("|")]
    if len(cells) != 6:
        errors.append(f"row has {len(cells)} cells, expected 6: {row[:80]}")
        continue
    eq, what, ref, fast, tests, proofs = cells
    mapped |= labels(eq)
    if "`" not in ref:
        errors.append(f"{eq}: no reference function")
    if "`" not in tests and "`" not in proofs:
        errors.append(f"{eq}: nothing checks it (no test, no proof check)")
    for cell in (ref, fast, tests, proofs):
        for item in re.findall(r"`([^`]+)`", cell):
            if ":" not in item:
                continue
            path, symbol = item.split(":", 1)
            full = os.path.join(src, path)
            if not os.path.isfile(full):
                errors.append(f"{eq}: {path} does not exist")
                continue
            text = open(full, encoding="utf-8").read()
            if not re.search(r"(?<![A-Za-z0-9_])" + re.escape(symbol) + r"(?![A-Za-z0-9_])", text):
                errors.append(f"{eq}: {path} has no {symbol}")

cited = {}
for top in ("reference", "fast"):
    for root, _, files in os.walk(os.path.join(src, top)):
        for f in files:
            if f.endswith((".hpp", ".cpp")):
                p = os.path.join(root, f)
                for label in labels(open(p, encoding="utf-8").read()):
                    cited.setdefault(label, os.path.relpath(p, src))
for label in sorted(set(cited) - mapped):
    errors.append(f"({label}) is cited in {cited[label]} but has no row in docs/EQUATIONS.md")

if errors:
    print("docs/EQUATIONS.md is not current:")
    for e in errors:
        print("  " + e)
    sys.exit(1)
print(f"docs/EQUATIONS.md: {len(rows)} rows, every cited equation mapped, every name found")
