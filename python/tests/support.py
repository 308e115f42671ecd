"""Shared by the Python tests: the rcac executable (RCAC_EXECUTABLE) and the source tree (RCAC_SOURCE_DIR),
both set by CTest (python/CMakeLists.txt)."""

import json
import os
import subprocess

import numpy as np

RCAC = os.environ["RCAC_EXECUTABLE"]
SOURCE_DIR = os.environ["RCAC_SOURCE_DIR"]


def cli(*args, stdin=None, check=True):
    """Runs rcac ARGS; returns the CompletedProcess (text)."""
    p = subprocess.run([RCAC, *args], input=stdin, capture_output=True, text=True)
    if check and p.returncode not in (0, 3):
        raise AssertionError(f"rcac {' '.join(args)}: exit {p.returncode}: {p.stderr}")
    return p


def cli_json(*args, stdin=None):
    """The JSON object on the last line of rcac's standard output."""
    return json.loads(cli(*args, stdin=stdin).stdout.splitlines()[-1])


def cli_error(*args, stdin=None):
    """(exit status, "<field>: <reason>") of a command that must fail with one error line."""
    p = cli(*args, stdin=stdin, check=False)
    lines = p.stderr.splitlines()
    assert p.returncode in (2, 4) and len(lines) == 1 and lines[0].startswith("rcac: error: "), (p.returncode, p.stderr)
    return p.returncode, lines[0][len("rcac: error: "):]


def read_trace_csv(path):
    """(columns, rows of strings) of a trace.csv, '#' lines skipped."""
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f if not line.startswith("#") and line.strip()]
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


def same_bits(a, b):
    """Equal as IEEE doubles bit for bit (so nan equals the same nan, and -0.0 differs from 0.0)."""
    a, b = np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and bool(np.all(a.view(np.uint64) == b.view(np.uint64)))
