#!/usr/bin/env python3
"""How accurate `rcac eval --path fast` `rcac_step` (the dense double update) is, on System A's nominal run.

The figures of docs/CLI.md ("Accuracy of rcac_step with --path fast") come from this script.

Usage:  PYTHONPATH=build/python python3 studies/sgcmg/rcac_step_fast_accuracy.py TRACE
  TRACE  the trace.csv of `rcac run --out DIR` (nominal, reference path, long double)
Prints only; writes no file. The steps are evaluated with `rcac.eval` (the Python module), the same
C++ function `rcac eval` calls.

It chains `rcac_step` from Θ_0 = 0, P_0 = I/η_Θ (1/0.01 to 40 digits, as tests/cli/eval.sh does) over
the z_k of the trace, in two ways, and compares Θ_{k+1} with the reference chain (long double,
`--path reference`):
  one step  the fast step given the reference chain's Θ_k, P_k, φ_{k−1}, u_{k−1} (the error of a
            single dense double step on the same inputs);
  chained   a chain of fast steps only (its own Θ, P and u history; z_k from the trace).
The relative error is max_i |Θ_fast,i − Θ_ref,i| / max_i |Θ_ref,i|. About 3 × 501 eval calls.
"""
import decimal
import sys

import rcac

if len(sys.argv) != 2:
    sys.exit(__doc__)
trace = sys.argv[1]


def ev(req, path="reference"):
    return rcac.eval(req, path=path)


def rel(a, b):
    a, b = [float(x) for x in a], [float(x) for x in b]
    scale = max(abs(y) for y in b)
    return max(abs(x - y) for x, y in zip(a, b)) / scale if scale else 0.0


rows = [l.strip().split(",") for l in open(trace) if l.strip() and not l.startswith("#")]
cols, data = rows[0], rows[1:]
zc = [cols.index("z_%d" % i) for i in range(1, 8)]
n_th, n_phi = 88, 22
decimal.getcontext().prec = 40
p0 = str(1 / decimal.Decimal(0.01))
P0 = [[p0 if i == j else "0" for j in range(n_th)] for i in range(n_th)]


class Chain:
    def __init__(self):
        self.Theta, self.P = ["0"] * n_th, P0
        self.u_hist = [["0"] * 4, ["0"] * 4]
        self.phi_prev, self.u_prev = ["0"] * n_phi, ["0"] * 4

    def request(self, k, z, z_hist):
        phi = self.u_hist[0] + self.u_hist[1] + z_hist[0] + z_hist[1]
        return {"component": "rcac_step", "k": k, "Theta": self.Theta, "P": self.P, "phi_prev": self.phi_prev,
                "u_prev": self.u_prev, "z": z, "phi": phi}

    def advance(self, req, r):
        self.Theta, self.P, self.u_prev, self.phi_prev = r["Theta_next"], r["P_next"], r["u"], req["phi"]
        self.u_hist = [r["u"], self.u_hist[0]]


ref, fast = Chain(), Chain()
z_hist = [["0"] * 7, ["0"] * 7]
one, chained = [], []
for k, row in enumerate(data):
    z = [row[i] for i in zc]
    rq = ref.request(k, z, z_hist)
    r = ev(rq)
    one.append((rel(ev(rq, "fast")["Theta_next"], r["Theta_next"]), k))
    fq = fast.request(k, z, z_hist)
    f = ev(fq, "fast")
    chained.append((rel(f["Theta_next"], r["Theta_next"]), k))
    ref.advance(rq, r)
    fast.advance(fq, f)
    z_hist = [z, z_hist[0]]

print("one step: k = 20 %.2g; largest %.2g at k = %d" % (one[20][0], *max(one)))
print("chained:  k = %d %.2g; largest %.2g at k = %d" % (chained[-1][1], chained[-1][0], *max(chained)))
