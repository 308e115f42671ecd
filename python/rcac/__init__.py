"""rcac: retrospective cost adaptive control of spacecraft attitude, from Python.

The same answers as the ``rcac`` command line, because every function calls the C++ function the
command calls (the extension ``rcac._core``):

- :func:`eval`         -- ``rcac eval``: one component (plant, performance, rcac_step, igrf, ...);
- :func:`run`          -- ``rcac run``: one closed loop; the summary and the trace as NumPy arrays;
- :func:`read_golden`  -- a golden directory (checksums checked), with its certified digits;
- :func:`compare`      -- ``rcac compare --json``;
- :func:`scenario`, :func:`scenario_names`, :func:`precisions`.

Numbers: on the double precisions (``path="fast"``, or ``precision="double"``) values are Python
floats and float64 arrays, bit for bit those of the command's JSON and trace.csv. In long-double,
mp50 and mp100 they are the command's decimal strings (every digit), with a float64 view for the
trace; ``decimal=True`` gives :class:`decimal.Decimal` instead of strings.

Errors are :class:`InputError` (a ValueError) with ``.field`` naming the bad key, as the command's
``rcac: error: <field>: <reason>``; :class:`VerifyError` for a golden directory that fails a check.

Documentation: docs/CLI.md (requests and responses), docs/TRACE_FORMAT.md (trace columns),
docs/SCENARIO_FORMAT.md (scenario keys), docs/CROSS_CHECK.md ("The Python module").
"""

import decimal as _decimal
import json as _json
import math as _math
import os as _os
import re as _re
import tempfile as _tempfile

import numpy as _np

from ._errors import InputError, VerifyError
from . import _core

__version__ = _core.__version__
# eval is left out so that `from rcac import *` does not hide the built-in eval; use rcac.eval.
__all__ = ["run", "sweep", "read_golden", "compare", "scenario", "scenario_names", "precisions",
           "Trace", "RunResult", "SweepResult", "Golden", "InputError", "VerifyError"]

# A decimal number as the project writes it (and nan, inf, -inf); only these strings become Decimal.
_NUMBER = _re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?|nan|-?inf")


# ---------------------------------------------------------------- values to and from JSON

def _field(path):
    """The field name of a path of keys and indices, as the command names it: "state.R[2]"."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out or "request"


def _jsonable(x, path=()):
    """x as plain JSON values; NumPy arrays and scalars, tuples and Decimal accepted. Decimal and
    long double become decimal strings, which the command parses in the working precision. path:
    where x is (keys and indices), named in an InputError."""
    if isinstance(x, dict):
        out = {}
        for k, v in x.items():
            if not isinstance(k, str):
                raise InputError(_field(path), f"keys must be strings, got {k!r}")
            out[k] = _jsonable(v, path + (k,))
        return out
    if isinstance(x, _np.ndarray):
        if x.dtype.kind in "biu" or (x.dtype.kind == "f" and x.dtype.itemsize <= 8):
            bad = _np.argwhere(~_np.isfinite(x)) if x.dtype.kind == "f" else []
            if len(bad):
                i = tuple(int(j) for j in bad[0])
                raise InputError(_field(path + i), f"expected a finite number, got {x[i]}")
            return x.tolist()  # exact: float64 to float, integers to int
        # long double: elements kept as numpy.longdouble, each sent as its own decimal text below
        x = x.astype(object).tolist() if x.dtype.kind == "f" else x.tolist()
    if isinstance(x, (list, tuple)):
        return [_jsonable(v, path + (i,)) for i, v in enumerate(x)]
    if isinstance(x, (bool, _np.bool_)):
        return bool(x)
    if isinstance(x, (int, _np.integer)):
        return int(x)
    if isinstance(x, _np.longdouble) and _np.finfo(_np.longdouble).nmant > 52:
        if not _np.isfinite(x):
            raise InputError(_field(path), f"expected a finite number, got {x}")
        return _np.format_float_scientific(x, unique=True)  # round-trips in long double
    if isinstance(x, (float, _np.floating)):
        if not _math.isfinite(x):
            raise InputError(_field(path), f"expected a finite number, got {float(x)}")
        return float(x)
    if isinstance(x, _decimal.Decimal):
        if not x.is_finite():
            raise InputError(_field(path), f"expected a finite number, got {x}")
        return str(x)
    if x is None or isinstance(x, str):
        return x
    raise InputError(_field(path), f"cannot be sent as JSON: {type(x).__name__}")


def _decimals(x):
    """Every decimal string of a JSON value as Decimal (words such as "plant" stay strings)."""
    if isinstance(x, dict):
        return {k: _decimals(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_decimals(v) for v in x]
    if isinstance(x, str) and _NUMBER.fullmatch(x):
        return _decimal.Decimal(x)
    return x


def _enclosures(x):
    """A response of precision "interval": every ["lo", "hi"] as a tuple (Decimal(lo), Decimal(hi))."""
    if isinstance(x, dict):
        return {k: _enclosures(v) for k, v in x.items()}
    if isinstance(x, list):
        if len(x) == 2 and all(isinstance(v, str) and _NUMBER.fullmatch(v) for v in x):
            return (_decimal.Decimal(x[0]), _decimal.Decimal(x[1]))
        return [_enclosures(v) for v in x]
    return x


def _response(r, precision, decimal):
    """A good response as the caller asked for it: enclosures as Decimal pairs, or decimal strings
    as Decimal with decimal=True."""
    if precision == "interval":
        return _enclosures(r)
    return _decimals(r) if decimal else r


def _sets(set):
    """set={key: value} (or a list of "KEY=VALUE") as the command's --set arguments."""
    if set is None:
        return []
    if isinstance(set, dict):
        out = []
        for k, v in set.items():
            v = _jsonable(v, (k,))
            out.append(f"{k}={v if isinstance(v, str) else _json.dumps(v)}")
        return out
    if isinstance(set, str):
        return [set]
    return [str(s) for s in set]


def _text_arg(x):
    """An optional number for the command line (tolerance, orbits) as text; "" when absent."""
    if x is None:
        return ""
    if isinstance(x, float):
        return repr(x)
    return str(x)


# ---------------------------------------------------------------- eval

def eval_many(requests, path="reference", precision=None, decimal=False, errors="raise"):
    """Evaluate many requests through one call, as ``rcac eval --lines`` does: the responses, in order.

    requests: an iterable of request dicts (as for :func:`eval`). path, precision, decimal: as for
    :func:`eval`. errors: "raise" (default) raises InputError for the first bad request, with
    ``.field`` prefixed by its index, e.g. ``"[3].u"``; "return" puts ``{"line": N, "error": {"field":
    ..., "reason": ...}}`` in its place (N counts from 1, as the command's lines do) and goes on.

    Example::

        >>> rs = rcac.eval_many([{"component": "plant", "state": s, "u": u} for s, u in points], path="fast")
    """
    if errors not in ("raise", "return"):
        raise ValueError('errors must be "raise" or "return"')
    def prefixed(i, field):
        return f"[{i}]" + ("" if field == "request" else "." + field)

    texts, local = [], {}  # local: index -> error of a request that cannot even be written as JSON
    for i, r in enumerate(requests):
        try:
            texts.append(_json.dumps(_jsonable(r), allow_nan=False))
        except InputError as e:
            if errors == "raise":
                raise InputError(prefixed(i, e.field), e.reason) from None
            local[i] = {"line": i + 1, "error": {"field": e.field, "reason": e.reason}}
            texts.append("")  # answered below from local, not by the module
    out = []
    for i, (line, failed) in enumerate(_core.eval_lines_json(texts, path, precision or "")):
        if i in local:
            out.append(local[i])
            continue
        r = _json.loads(line)
        if failed and errors == "raise":
            raise InputError(prefixed(i, r["error"]["field"]), r["error"]["reason"])
        out.append(r if failed else _response(r, precision, decimal))
    return out


def eval(request, path="reference", precision=None, decimal=False):
    """Evaluate one component, as ``rcac eval --path PATH --precision P`` does.

    request: a dict, the JSON request of ``rcac eval`` (docs/CLI.md, "rcac eval"), e.g.
        ``{"component": "plant", "state": {"R": R, "omega": w, "gimbal_angle": th}, "u": u}``.
        Arrays may be NumPy arrays (matrices 2-D, or lists of rows); numbers may be floats,
        decimal strings, :class:`decimal.Decimal` or ``numpy.longdouble`` (both sent as decimal
        strings, so they keep their digits in long-double and mp50).
    path: "reference" (default) or "fast". precision: reference "long-double" (default), "mp50",
        "mp100", "double", "interval" (certified enclosures); fast "double". None = the path's default.
    decimal: give the decimal strings of the response as Decimal.

    Returns the response dict, the same as ``json.loads`` of the command's output line: on double,
    floats (bit for bit); otherwise decimal strings with max_digits10 digits; on "interval", each
    number is an enclosure ``(lo, hi)`` of two :class:`decimal.Decimal` that contains the exact value
    (docs/CLI.md, "Certified enclosures"). Raises InputError
    with ``.field`` naming the bad key (e.g. ``"state.R[2]"``, ``"u"``, ``"path"``).

    Example::

        >>> r = rcac.eval({"component": "performance", "R_B": np.eye(3), "omega": [0, 0, 0],
        ...                "R_C": np.eye(3), "omega_C": [0, 0, 0]}, path="fast")
        >>> r["eigenangle_deg"]
        0.0
    """
    text = _json.dumps(_jsonable(request), allow_nan=False)
    return _response(_json.loads(_core.eval_json(text, path, precision or "")), precision, decimal)


# ---------------------------------------------------------------- traces

class Trace:
    """A trace table (docs/TRACE_FORMAT.md): one row per sample k, one column per channel.

    - ``trace["omega_1_rad_s"]``: the column as a float64 array (the decimal strings of trace.csv parsed
      with correct rounding, so bit for bit ``float()`` of the file's text);
    - ``trace.columns``, ``trace.values`` (float64, rows x columns), ``len(trace)`` (rows);
    - ``trace.text(column)``: the decimal strings (every digit of long-double / mp50), or None if
      not kept; ``trace.decimal(column)``: the same as an object array of Decimal;
    - ``trace.to_structured()``: a NumPy structured array, one float64 field per column.
    """

    def __init__(self, table):
        self.columns = list(table["columns"])
        self.values = table["values"]
        self._text = table["text"]
        self._index = {c: i for i, c in enumerate(self.columns)}

    def __len__(self):
        return self.values.shape[0]

    def __contains__(self, column):
        return column in self._index

    def _col(self, column):
        try:
            return self._index[column]
        except KeyError:
            raise KeyError(f"no column {column!r} (columns: {', '.join(self.columns)})") from None

    def __getitem__(self, column):
        return self.values[:, self._col(column)]

    def text(self, column):
        """The column's decimal strings, as written to trace.csv; None if they were not kept."""
        return None if self._text is None else list(self._text[self._col(column)])

    def decimal(self, column):
        """The column as an object array of :class:`decimal.Decimal` (exact decimal values)."""
        t = self.text(column)
        if t is None:
            raise ValueError("the decimal strings were not kept (run(..., text=True))")
        return _np.array([_decimal.Decimal(s) for s in t], dtype=object)

    def to_structured(self):
        """A structured array with one float64 field per column."""
        out = _np.empty(len(self), dtype=[(c, _np.float64) for c in self.columns])
        for i, c in enumerate(self.columns):
            out[c] = self.values[:, i]
        return out

    def __repr__(self):
        return f"<rcac.Trace {len(self)} rows x {len(self.columns)} columns>"


class RunResult:
    """What :func:`run` returns.

    - ``summary``: the dict ``rcac run --json`` prints (settling_time_s, final_error_deg,
      min_singular_value, steps, diverged, path, precision, tolerance, wall_time_s, ...);
    - ``trace``: a :class:`Trace`;
    - ``Theta``: {k: Θ_{k+1}} for the steps asked by ``Theta_steps`` (float64 arrays, or decimal
      strings / Decimal outside double, as the trace);
    - ``integrator``: the manifest's integrator block (method, tolerance, statistics);
    - ``digits``: significant digits written per value (17 in double, 21 in long double, ...).
    """

    def __init__(self, raw, decimal):
        self.summary = _json.loads(raw["summary"])
        self.trace = Trace(raw["trace"])
        self.integrator = _json.loads(raw["integrator"])
        self.digits = raw["digits"]
        self.digits10 = raw["digits10"]
        self.Theta_layout = raw["Theta_layout"]
        exact = self.summary["precision"] != "double"
        self.Theta = {int(k): ([_decimal.Decimal(s) for s in v] if decimal else list(v)) if exact
                      else _np.array([float(s) for s in v]) for k, v in raw["Theta"].items()}
        if decimal:
            self.summary = _decimals(self.summary)

    @property
    def diverged(self):
        return self.summary["diverged"]

    def __repr__(self):
        s = self.summary
        return (f"<rcac.RunResult {s['scenario']}, {s['path']} {s['precision']}: {s['steps']} samples, "
                f"settling {s['settling_time_s']} s, diverged {s['diverged']}>")


def run(scenario="nominal", path="reference", precision=None, set=None, tolerance=None, orbits=None,
        out=None, Theta_steps=None, text=None, decimal=False):
    """One closed-loop run, as ``rcac run --scenario S --path P --precision Q --set K=V ... [--out DIR]``.

    scenario: a built-in name (:func:`scenario_names`), a scenario JSON file, or a scenario dict
        (as :func:`scenario` returns, or {"base": "nominal", ...}; docs/SCENARIO_FORMAT.md).
    path: "reference" (default) or "fast"; precision: None (the path's default: long-double,
        resp. double), "double", "long-double", "mp50", "mp100".
    set: {key: value} overrides, e.g. ``{"duration_s": 1, "options.covariance_update": "joseph"}``
        (or a list of "KEY=VALUE"), applied together and validated, as --set.
    tolerance: integrator tolerance (a number or decimal string), as --tolerance.
    orbits: for a scenario that flies an orbit, the run length in orbits, as --orbits.
    out: also write DIR/trace.csv and DIR/manifest.json, as --out.
    Theta_steps: steps k at which to keep Θ_{k+1} (result.Theta).
    text: keep the trace's decimal strings (Trace.text / Trace.decimal); default: outside double only.
    decimal: Decimal instead of decimal strings (summary, Theta).

    Returns a :class:`RunResult`: ``.summary`` is the ``rcac run --json`` dict (wall_time_s is this
    run's own) and ``.trace`` the trace.csv table as NumPy arrays. A diverged run is returned
    (``.diverged``), not raised. Raises InputError naming the bad field.

    Example::

        >>> r = rcac.run("nominal", path="fast", set={"duration_s": 20})
        >>> r.summary["settling_time_s"], r.trace["phi_eig_deg"][-1]
    """
    tmp = None
    try:
        if isinstance(scenario, dict):  # through a file, the one way the command reads a scenario object
            tmp = _tempfile.NamedTemporaryFile("w", suffix=".json", delete=False)
            _json.dump(_jsonable(scenario, ("scenario",)), tmp)
            tmp.close()
            scenario = tmp.name
        prec = precision or ""
        in_double = prec == "double" or (path == "fast" and prec == "")
        keep_text = (not in_double) if text is None else text
        steps = [int(k) for k in (Theta_steps or [])]
        call = f"rcac.run({scenario!r}, path={path!r}, precision={precision!r}, set={set!r})"
        raw = _core.run(_os.fspath(scenario), path, prec, _sets(set), _text_arg(tolerance), _text_arg(orbits),
                        _os.fspath(out) if out is not None else "", steps, bool(keep_text),
                        ["python3", "-c", f"import rcac; {call}"])
    finally:
        if tmp is not None:
            _os.unlink(tmp.name)
    return RunResult(raw, decimal)


# ---------------------------------------------------------------- sweeps

def _sweep_cell(text):
    """A cell of a sweep's table.csv: a number as float, anything else (divergence_reason) as str."""
    try:
        return float(text)
    except ValueError:
        return text


class SweepResult:
    """What :func:`sweep` computed and wrote.

    - ``report``: the figures ``rcac sweep`` prints (points, resumed, computed, settled, diverged,
      the watched metric's smallest value and where, wall_time_s, ...), a dict;
    - ``dir``: the directory written (table.csv, timing.csv, manifest.json, points/);
    - ``table``: table.csv as {column: list}, numbers as float (nan where the table says nan),
      ``divergence_reason`` as str; ``columns``: its columns in order (docs/SWEEPS.md);
    - ``manifest``: manifest.json as a dict.
    """

    def __init__(self, report):
        import csv
        self.report = report
        self.dir = report["dir"]
        with open(_os.path.join(self.dir, "table.csv"), newline="") as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))
        self.columns = rows[0]
        self.table = {c: [_sweep_cell(r[i]) for r in rows[1:]] for i, c in enumerate(self.columns)}
        with open(_os.path.join(self.dir, "manifest.json")) as f:
            self.manifest = _json.load(f)

    def __len__(self):
        return self.report["points"]

    def __repr__(self):
        r = self.report
        return (f"<rcac.SweepResult {r['name']}, {r['path']} {r['precision']}: {r['points']} points, "
                f"{r['settled']} settled, {r['diverged']} diverged, in {self.dir}>")


def sweep(name, path="fast", precision=None, tolerance=None, step=None, set=None, out=None, jobs=1):
    """A sweep of section VI, as ``rcac sweep NAME --path P --precision Q --step S --set K=V ... --jobs N --out DIR``.

    name: one of the sweeps ``rcac sweep --help`` lists (angle-sweep, inertia-grid, rotated-inertia,
        passthrough, misalignment; docs/SWEEPS.md).
    path, precision, tolerance, set: as for :func:`run` (the path's default is "fast" here, as for
        the command); set applies at every point, before the swept keys.
    step: the grid step, in the unit of the sweep's grid (None: the sweep's default).
    out: the directory to write (default sweep-NAME). Run the same sweep again to resume it:
        finished points are kept and skipped.
    jobs: closed loops run at once, one thread each.

    A progress line goes to standard error. Ctrl-C stops the sweep (KeyboardInterrupt) after the
    points being computed; they are kept, so the same call resumes. Returns a :class:`SweepResult`.
    Raises InputError naming the bad field.

    Example::

        >>> s = rcac.sweep("passthrough", jobs=2, out="out/passthrough")
        >>> s.report["settled"], min(s.table["min_singular_value"])
    """
    report = _core.sweep(str(name), path, precision or "", _text_arg(tolerance), _text_arg(step), _sets(set),
                         _os.fspath(out) if out is not None else "", int(jobs))
    return SweepResult(report)


# ---------------------------------------------------------------- golden cases

class Golden:
    """A golden directory (golden/NAME, or a ``rcac run --out`` directory), read as ``rcac golden
    verify`` reads it: the manifest complete and every listed file matching its SHA-256 and size.

    - ``manifest``: manifest.json as a dict; ``scenario``: its scenario (a dict);
    - ``trace``: trace.csv as a :class:`Trace` (decimal strings kept: ``trace.text(c)``);
    - ``Theta``: Theta.csv as a :class:`Trace` (columns k, Theta_1 ...), None for a run directory;
    - ``certified_digits``: {channel: digits} certified by the higher-precision re-run
      (manifest certification.channels[c].family_digits), ``min_digits`` their minimum
      (the measured channels ``*_meas_*`` excluded), ``certification`` the whole block; empty / None if not certified;
    - ``precision``, ``path``.
    """

    def __init__(self, raw):
        self.manifest = _json.loads(raw["manifest"])
        self.scenario = self.manifest["scenario"]
        self.precision = self.manifest["precision"]
        self.path = self.manifest["path"]
        self.trace = Trace(raw["tables"]["trace.csv"])
        self.Theta = Trace(raw["tables"]["Theta.csv"]) if "Theta.csv" in raw["tables"] else None
        self.certification = self.manifest.get("certification")
        cert = self.certification or {}
        self.certified_digits = {c: v["family_digits"] for c, v in cert.get("channels", {}).items()}
        self.min_digits = cert.get("min_digits")

    def __repr__(self):
        return (f"<rcac.Golden {self.scenario.get('name')}, {self.precision}: {len(self.trace)} rows, "
                f"certified min digits {self.min_digits}>")


def read_golden(dir):
    """Read a golden directory (e.g. ``golden/nominal``) with its certified digits; see :class:`Golden`.

    The checks are those of ``rcac golden verify`` before its re-simulation: VerifyError (field =
    the file, e.g. "trace.csv") if the manifest is incomplete or a file was modified.
    """
    return Golden(_core.read_golden(_os.fspath(dir), True))


# ---------------------------------------------------------------- compare, scenarios

def compare(reference, candidate, columns=None, rtol=1e-6, atol=1e-9, plot=None):
    """Compare two trace CSV files, as ``rcac compare REFERENCE CANDIDATE --json``.

    columns: names to compare (list or "a,b"); default every reference column except k.
    rtol, atol: a value is beyond tolerance if |c - r| > atol + rtol |r| (exact decimal differences).
    plot: also draw OUT.png / OUT.svg (digits of agreement against time), as --plot.

    Returns the report dict: per channel max_abs, max_rel, digits_of_agreement, first row beyond
    tolerance; within_tolerance (the command's exit status 0 / 1), row counts, missing columns.
    """
    if columns is not None and not isinstance(columns, str):
        columns = ",".join(columns)
    return _json.loads(_core.compare(_os.fspath(reference), _os.fspath(candidate), columns or "", float(rtol),
                                     float(atol), _os.fspath(plot) if plot is not None else ""))


def scenario(name="nominal", set=None):
    """The complete scenario as a dict, as ``rcac scenario show NAME --set ...`` prints it."""
    return _json.loads(_core.scenario_json(_os.fspath(name), _sets(set)))


def scenario_names():
    """The built-in scenario names (``rcac scenario list``)."""
    return list(_core.scenario_names())


def precisions():
    """The paths and precisions: [{"path", "precision", "digits10", "eval", "default"}]."""
    return list(_core.precisions())
