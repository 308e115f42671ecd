"""Errors are Python exceptions naming the field: rcac.InputError (a ValueError) with .field and .reason,
the same field and reason as the command's `rcac: error: <field>: <reason>` line."""

import json
import pickle
import unittest

import numpy as np

import rcac
from support import cli_error

PLANT = {"component": "plant", "state": {"R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "omega": [0, 0, 0],
                                         "gimbal_angle": [0, 0, 0, 0]}, "u": [0, 0, 0, 0]}


class Errors(unittest.TestCase):
    def assert_same_error(self, call, cli_args, stdin=None, field=None):
        with self.assertRaises(rcac.InputError) as e:
            call()
        status, line = cli_error(*cli_args, stdin=stdin)
        self.assertEqual(status, 2)
        self.assertEqual(str(e.exception), line)
        self.assertEqual(f"{e.exception.field}: {e.exception.reason}", line)
        if field is not None:
            self.assertEqual(e.exception.field, field)
        self.assertIsInstance(e.exception, ValueError)

    def test_eval_errors_name_the_key(self):
        cases = [
            (dict(PLANT, u=[0, 0, 0]), "u"),
            (dict(PLANT, state=dict(PLANT["state"], R=[[1, 0, 0], [0, 1, 0]])), None),
            (dict(PLANT, extra=1), "extra"),
            ({"u": [0]}, "component"),
            (dict(PLANT, scenario={"base": "nominal", "duration_s": -1}), None),
        ]
        for rq, field in cases:
            with self.subTest(request=rq):
                self.assert_same_error(lambda: rcac.eval(rq), ["eval"], stdin=json.dumps(rq), field=field)

    def test_path_and_precision(self):
        self.assert_same_error(lambda: rcac.eval(PLANT, path="slow"), ["eval", "--path", "slow"], json.dumps(PLANT), "path")
        self.assert_same_error(lambda: rcac.run(path="fast", precision="mp50"), ["run", "--path", "fast", "--precision", "mp50"],
                               field="precision")

    def test_run_errors(self):
        self.assert_same_error(lambda: rcac.run("nominal", set={"duration_s": -1}), ["run", "--set", "duration_s=-1"])
        self.assert_same_error(lambda: rcac.run("no-such-scenario"), ["run", "--scenario", "no-such-scenario"],
                               field="scenario")
        self.assert_same_error(lambda: rcac.run("nominal", path="fast", tolerance="abc"),
                               ["run", "--path", "fast", "--tolerance", "abc"], field="tolerance")

    def test_values_python_cannot_send(self):
        with self.assertRaises(rcac.InputError) as e:
            rcac.eval(dict(PLANT, u=np.array([0, np.inf, 0, 0])))
        self.assertEqual(e.exception.field, "u[1]")
        with self.assertRaises(rcac.InputError) as e:
            rcac.eval(dict(PLANT, u=[0, 0, object(), 0]))
        self.assertEqual(e.exception.field, "u[2]")

    def test_compare_and_golden(self):
        with self.assertRaises(rcac.InputError) as e:
            rcac.compare("/nonexistent/a.csv", "/nonexistent/b.csv")
        self.assertEqual(e.exception.field, "trace")
        with self.assertRaises(rcac.InputError) as e:
            rcac.compare("a.csv", "b.csv", rtol=-1)
        self.assertEqual(e.exception.field, "rtol")
        with self.assertRaises(rcac.VerifyError) as e:
            rcac.read_golden("/nonexistent")
        self.assertEqual(e.exception.field, "manifest.json")

    def test_picklable(self):
        e = pickle.loads(pickle.dumps(rcac.InputError("u[1]", "bad")))
        self.assertEqual((e.field, e.reason, str(e)), ("u[1]", "bad", "u[1]: bad"))


if __name__ == "__main__":
    unittest.main()
