"""The module answers what the command line answers: eval, run, sweep, golden, compare, scenario.

Fast path and double: bit for bit (dicts equal, floats equal, trace arrays equal as IEEE bits to
float() of trace.csv). long-double and mp50: digit string for digit string."""

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

import rcac
from support import RCAC, SOURCE_DIR, cli, cli_json, read_trace_csv, same_bits

c, s = math.cos(0.3), math.sin(0.3)
Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
I3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]

# One request per component of `rcac eval` (docs/CLI.md).
REQUESTS = {
    "plant": {"component": "plant", "state": {"R": Rz, "omega": [0.1, -0.2, 0.3], "gimbal_angle": [0.1, 0.2, 0.3, 0.4]},
              "u": [0.01, 0.02, 0.03, 0.04]},
    "plant_thrusters": {"component": "plant", "scenario": "thrusters", "state": {"R": I3, "omega": [0.1, -0.2, 0.3]},
                        "u": [1, 2, 3]},
    "performance": {"component": "performance", "R_B": Rz, "omega": [0.1, -0.2, 0.3], "R_C": I3,
                    "omega_C": [0, 0, 0.1], "id": "p1"},
    "rcac_step": {"component": "rcac_step", "k": 7, "Theta": [0.01 * (i % 7 - 3) for i in range(88)],
                  "P": [[100.0 if i == j else 0.5 if abs(i - j) == 1 else 0.0 for j in range(88)] for i in range(88)],
                  "phi_prev": [0.1 * ((i * 3) % 5 - 2) for i in range(22)], "u_prev": [0.1, -0.2, 0.05, 0.3],
                  "z": [0.1, 0.2, -0.3, 0.4, 0.5, -0.6, 0.07], "phi": [0.1 * ((i * 7) % 5 - 2) for i in range(22)]},
    "igrf": {"component": "igrf", "decimal_year": 2020.5,
             "geocentric": {"colatitude_deg": 60, "longitude_deg": 30, "radius_km": 6871.2}},
    "igrf_geodetic": {"component": "igrf", "decimal_year": 2010.0,
                      "geodetic": {"latitude_deg": -45, "longitude_deg": 120, "height_km": 500}},
    "orbit": {"component": "orbit", "t_s": 1234.5},
    "dipole_allocation": {"component": "dipole_allocation", "u": [1e-5, -2e-5, 3e-5], "b": [2e-5, 1e-5, -3e-5]},
    "magnetic_plant": {"component": "magnetic_plant", "scenario": "orbit-uncontrolled", "t_s": 100,
                       "state": {"R": Rz, "omega": [1e-3, -2e-3, 5e-4]}, "dipole_Am2": [1, -2, 0.5]},
    "magnetic_retrospective_control": {"component": "magnetic_retrospective_control",
                                       "H": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.5]],
                                       "z": [0.1, -0.2, 0.3, 0.01, 0.02, -0.03], "u_prev": [0.1, 0.2, 0.3],
                                       "R_Z": [1, 1, 1, 0.1, 0.1, 0.1], "R_U": [0.3, 0.3, 0.3]},
    "magnetic_rls_step": {"component": "magnetic_rls_step", "Theta": [[0.1, 0.2], [0.3, -0.1], [0, 0.5]],
                          "P": [[2, 0.1], [0.1, 1]], "phi": [0.3, -0.7], "u_hat": [0.1, 0.2, -0.3]},
}
PRECISIONS = [("reference", None), ("reference", "mp50"), ("reference", "double"), ("fast", None)]


def cli_args(path, precision):
    return ["--path", path] + (["--precision", precision] if precision else [])


class Eval(unittest.TestCase):
    def test_every_component_every_precision(self):
        for name, rq in REQUESTS.items():
            for path, precision in PRECISIONS:
                with self.subTest(component=name, path=path, precision=precision):
                    expected = cli_json("eval", *cli_args(path, precision), stdin=json.dumps(rq))
                    got = rcac.eval(rq, path=path, precision=precision)
                    self.assertEqual(got, expected)
                    if precision == "mp50":  # digit strings, not floats
                        self.assertTrue(any(isinstance(v, str) and len(v) > 40 for v in json.dumps(got).split('"')))

    def test_eval_many_is_eval_lines(self):
        # Every component (a bad request between them) through `rcac eval --lines` and eval_many.
        rqs = list(REQUESTS.values())
        bad = dict(REQUESTS["plant"], u=[0.01, 0.02])  # u of the wrong length
        rqs.insert(2, bad)
        for path, precision in PRECISIONS:
            with self.subTest(path=path, precision=precision):
                p = cli("eval", "--lines", *cli_args(path, precision), check=False,
                        stdin="\n".join(json.dumps(r) for r in rqs) + "\n")
                self.assertEqual(p.returncode, 2, p.stderr)
                expected = [json.loads(line) for line in p.stdout.splitlines()]
                self.assertEqual(len(expected), len(rqs))
                self.assertEqual(expected[2]["line"], 3)
                self.assertEqual(expected[2]["error"]["field"], "u")
                got = rcac.eval_many(rqs, path=path, precision=precision, errors="return")
                self.assertEqual(got, expected)
                for i, rq in enumerate(rqs):
                    if i != 2:
                        self.assertEqual(got[i], rcac.eval(rq, path=path, precision=precision))
        with self.assertRaises(rcac.InputError) as e:
            rcac.eval_many(rqs, path="fast")
        self.assertEqual(e.exception.field, "[2].u")
        # A request that cannot even be written as JSON (NaN) is answered in place too.
        nan = dict(REQUESTS["plant"], u=[0.01, float("nan"), 0.03, 0.04])
        got = rcac.eval_many([REQUESTS["plant"], nan, REQUESTS["performance"]], path="fast", errors="return")
        self.assertEqual(got[1], {"line": 2, "error": {"field": "u[1]", "reason": "expected a finite number, got nan"}})
        self.assertEqual(got[2], rcac.eval(REQUESTS["performance"], path="fast"))
        with self.assertRaises(rcac.InputError) as e:
            rcac.eval_many([REQUESTS["plant"], nan], path="fast")
        self.assertEqual(e.exception.field, "[1].u[1]")

    def test_numpy_in_floats_out_on_the_fast_path(self):
        rq = dict(REQUESTS["plant"], state={"R": np.array(Rz), "omega": np.array([0.1, -0.2, 0.3]),
                                            "gimbal_angle": np.array([0.1, 0.2, 0.3, 0.4])}, u=np.array([0.01, 0.02, 0.03, 0.04]))
        got = rcac.eval(rq, path="fast")
        self.assertEqual(got, cli_json("eval", "--path", "fast", stdin=json.dumps(REQUESTS["plant"])))
        self.assertIsInstance(got["omega_dot"][0], float)

    def test_decimal_in_and_out(self):
        from decimal import Decimal
        third = "0.33333333333333333333333333333333333333333333333333"
        rq = {"component": "dipole_allocation", "u": [third, "1", "0"], "b": ["0", "0", "1"]}
        expected = cli_json("eval", "--precision", "mp50", stdin=json.dumps(rq))
        self.assertEqual(rcac.eval(rq, precision="mp50"), expected)
        got = rcac.eval(dict(rq, u=[Decimal(third), Decimal(1), Decimal(0)]), precision="mp50", decimal=True)
        self.assertEqual(got["d_Am2"], [Decimal(x) for x in expected["d_Am2"]])
        self.assertEqual(got["component"], "dipole_allocation")  # words stay strings

    def test_long_double_numpy_input_keeps_its_digits(self):
        x = np.longdouble(1) / np.longdouble(3)
        got = rcac.eval({"component": "dipole_allocation", "u": np.array([x, 0, 0], dtype=np.longdouble),
                         "b": [0, 0, 1]}, precision="long-double")
        text = np.format_float_scientific(x, unique=True)
        expected = cli_json("eval", stdin=json.dumps({"component": "dipole_allocation", "u": [text, 0, 0], "b": [0, 0, 1]}))
        self.assertEqual(got, expected)


class Run(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def check_run(self, scenario, path, precision, sets, bits):
        out = os.path.join(self.tmp, f"{scenario}-{path}-{precision}")
        args = ["run", "--scenario", scenario, *cli_args(path, precision), "--json", "--out", out]
        for k, v in sets.items():
            args += ["--set", f"{k}={v}"]
        expected = cli_json(*args)
        r = rcac.run(scenario, path=path, precision=precision, set=sets)
        for d in (expected, r.summary):
            d.pop("wall_time_s")
        expected.pop("out")
        self.assertEqual(r.summary, expected)
        columns, rows = read_trace_csv(os.path.join(out, "trace.csv"))
        self.assertEqual(r.trace.columns, columns)
        self.assertEqual(len(r.trace), len(rows))
        for j, col in enumerate(columns):
            floats = np.array([float(row[j]) for row in rows])
            self.assertTrue(same_bits(r.trace[col], floats), col)  # the float64 view, bit for bit
            if not bits:
                self.assertEqual(r.trace.text(col), [row[j] for row in rows], col)  # every digit
        return r

    def test_fast_nominal_bit_for_bit(self):
        r = self.check_run("nominal", "fast", None, {}, bits=True)
        self.assertEqual(r.trace.values.dtype, np.float64)
        self.assertIsNone(r.trace.text("omega_1_rad_s"))

    def test_fast_system_b_bit_for_bit(self):
        self.check_run("M2R-arbitrary-averaged", "fast", None, {"duration_s": 600}, bits=True)

    def test_reference_double_bit_for_bit(self):
        self.check_run("slew", "reference", "double", {"duration_s": 2}, bits=True)

    def test_long_double_digit_strings(self):
        r = self.check_run("nominal", "reference", None, {"duration_s": 1}, bits=False)
        self.assertEqual(r.summary["precision"], "long-double")

    def test_mp50_digit_strings(self):
        r = self.check_run("nominal", "reference", "mp50", {"duration_s": 0.3}, bits=False)
        self.assertGreater(max(len(t) for t in r.trace.text("z_4")), 50)  # ω is 0 before k_w

    def test_out_writes_what_the_command_writes(self):
        out = os.path.join(self.tmp, "module")
        r = rcac.run("nominal", path="fast", set={"duration_s": 5}, out=out)
        self.assertEqual(r.summary["out"], out)
        cli("run", "--path", "fast", "--set", "duration_s=5", "--out", os.path.join(self.tmp, "cli"))
        with open(os.path.join(out, "trace.csv")) as a, open(os.path.join(self.tmp, "cli", "trace.csv")) as b:
            self.assertEqual(a.read(), b.read())
        self.assertEqual(cli("golden", "verify", out).returncode, 0)

    def test_scenario_dict_and_Theta_steps(self):
        sc = rcac.scenario("nominal", set={"duration_s": 2})
        r = rcac.run(sc, path="fast", Theta_steps=[5, 10])
        self.assertEqual(r.summary["steps"], 21)
        self.assertEqual(sorted(r.Theta), [5, 10])
        self.assertEqual(r.Theta[10].shape, (88,))


class Scenario(unittest.TestCase):
    def test_show_and_list(self):
        self.assertEqual(rcac.scenario("slew", set={"duration_s": 20}),
                         json.loads(cli("scenario", "show", "slew", "--set", "duration_s=20").stdout))
        names = [line.split()[0] for line in cli("scenario", "list").stdout.splitlines()]
        self.assertEqual(rcac.scenario_names(), names)
        self.assertIn({"path": "fast", "precision": "double", "digits10": 15, "eval": True, "default": True},
                      rcac.precisions())


class Golden(unittest.TestCase):
    def test_read_golden_with_certified_digits(self):
        d = os.path.join(SOURCE_DIR, "golden", "nominal")
        g = rcac.read_golden(d)
        with open(os.path.join(d, "manifest.json")) as f:
            manifest = json.load(f)
        self.assertEqual(g.manifest, manifest)
        cert = manifest["certification"]
        self.assertEqual(g.min_digits, cert["min_digits"])
        self.assertEqual(g.certified_digits, {c: v["family_digits"] for c, v in cert["channels"].items()})
        columns, rows = read_trace_csv(os.path.join(d, "trace.csv"))
        self.assertEqual(g.trace.columns, columns)
        for j in (1, 5, len(columns) - 1):
            self.assertEqual(g.trace.text(columns[j]), [row[j] for row in rows])
            self.assertTrue(same_bits(g.trace[columns[j]], [float(row[j]) for row in rows]))
        self.assertEqual(g.Theta.columns[0], "k")
        self.assertEqual(list(g.Theta["k"]), manifest["Theta_steps"])

    def test_modified_golden_is_a_verify_error(self):
        tmp = tempfile.mkdtemp()
        try:
            d = os.path.join(tmp, "g")
            shutil.copytree(os.path.join(SOURCE_DIR, "golden", "thrusters-60s"), d)
            with open(os.path.join(d, "trace.csv"), "a") as f:
                f.write("# edited\n")
            with self.assertRaises(rcac.VerifyError) as e:
                rcac.read_golden(d)
            self.assertEqual(e.exception.field, "trace.csv")
            p = cli("golden", "verify", d, check=False)
            self.assertEqual(p.returncode, 4)
            self.assertEqual(p.stderr.strip(), "rcac: error: " + str(e.exception))
        finally:
            shutil.rmtree(tmp)


class Sweep(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_table_and_report_as_the_command(self):
        a, b = os.path.join(self.tmp, "cli"), os.path.join(self.tmp, "module")
        printed = cli("sweep", "passthrough", "--step", "2", "--jobs", "2", "--out", a).stdout
        s = rcac.sweep("passthrough", step=2, jobs=2, out=b)
        with open(os.path.join(a, "table.csv")) as fa, open(os.path.join(b, "table.csv")) as fb:
            self.assertEqual(fa.read(), fb.read())  # the same bytes, whatever the process
        r = s.report
        self.assertIn(f"rcac sweep passthrough: {r['points']} points (0 resumed, {r['points']} computed)", printed)
        self.assertIn(f"settled             {r['settled']} of {r['points']}", printed)
        self.assertIn(f"smallest min sv     {r['smallest']} N m s/rad at point {r['smallest_point']}", printed)
        self.assertEqual(len(s.table["point"]), r["points"])
        self.assertEqual(sum(1 for t in s.table["settling_time_s"] if not math.isnan(t)), r["settled"])
        self.assertEqual((s.manifest["kind"], s.manifest["sweep"]["sweep"]), ("sweep", "passthrough"))
        again = rcac.sweep("passthrough", step=2, jobs=2, out=b)  # resumed: nothing computed again
        self.assertEqual((again.report["resumed"], again.report["computed"]), (r["points"], 0))

    def test_bad_input_names_the_field(self):
        with self.assertRaises(rcac.InputError) as e:
            rcac.sweep("no-such-sweep", out=os.path.join(self.tmp, "x"))
        self.assertEqual(e.exception.field, "sweep")
        with self.assertRaises(rcac.InputError) as e:
            rcac.sweep("passthrough", step=-1, out=os.path.join(self.tmp, "y"))
        self.assertEqual(e.exception.field, "step")

    def test_ctrl_c_stops_and_the_same_call_resumes(self):
        out = os.path.join(self.tmp, "interrupted")
        call = f"import rcac; rcac.sweep('angle-sweep', jobs=2, out={out!r})"  # 1444 points, about 3 s
        p = subprocess.Popen([sys.executable, "-c", call], stderr=subprocess.PIPE, text=True)
        points = os.path.join(out, "points")
        deadline = time.time() + 60
        while time.time() < deadline and not (os.path.isdir(points) and len(os.listdir(points)) >= 4):
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("KeyboardInterrupt", err)
        kept = len(os.listdir(points))
        s = rcac.sweep("angle-sweep", jobs=2, out=out)
        self.assertLess(kept, s.report["points"], "every point was computed: Ctrl-C did not stop the sweep (or came after its end)")
        self.assertEqual(s.report["resumed"], kept)
        self.assertEqual(s.report["resumed"] + s.report["computed"], s.report["points"])
        whole = os.path.join(self.tmp, "whole")
        cli("sweep", "angle-sweep", "--jobs", "2", "--out", whole)
        with open(os.path.join(out, "table.csv")) as fa, open(os.path.join(whole, "table.csv")) as fb:
            self.assertEqual(fa.read(), fb.read())


class Compare(unittest.TestCase):
    def test_compare_report(self):
        tmp = tempfile.mkdtemp()
        try:
            a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            cli("run", "--path", "fast", "--set", "duration_s=3", "--out", a)
            cli("run", "--set", "duration_s=3", "--out", b)
            ta, tb = os.path.join(a, "trace.csv"), os.path.join(b, "trace.csv")
            for kw, args in [({}, []), ({"rtol": 1e-12, "atol": 1e-15}, ["--rtol", "1e-12", "--atol", "1e-15"]),
                             ({"columns": ["omega_1_rad_s", "u_2"]}, ["--columns", "omega_1_rad_s,u_2"])]:
                with self.subTest(**kw):
                    expected = json.loads(cli("compare", tb, ta, "--json", *args, check=False).stdout)
                    self.assertEqual(rcac.compare(tb, ta, **kw), expected)
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main()
