# Drawn by `rcac compare --plot OUT` (engine/src/compare.cpp), which embeds this file and runs it with
# python3 and Debian's matplotlib: digits of agreement of each channel family against time.
# Arguments: DATA.csv OUT(.png|.svg) TITLE CAP RTOL
# DATA.csv: a header (x label, then one family per column), then one row per compared trace row.
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

data, out, title, cap, rtol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
rtol_digits = -math.log10(rtol) if rtol > 0 else cap
with open(data) as f:
    rows = list(csv.reader(f))
header, body = rows[0], rows[1:]
x = [float(r[0]) for r in body]
fig, ax = plt.subplots(figsize=(9, 5), constrained_layout=True)
top = 0.0
for j, family in enumerate(header[1:], start=1):
    y = [float(r[j]) for r in body]
    finite = [v for v in y if v < cap]
    top = max(top, max(finite) if finite else 0.0)
    exact = " (identical throughout)" if not finite else ""
    ax.step(x, y, where="post", label=family + exact, linewidth=1.2)
ax.axhline(rtol_digits, color="0.4", linestyle="--", linewidth=1, label="--rtol %g" % rtol)
ax.set_ylim(0, min(cap, max(top, rtol_digits) + 2))
ax.set_xlabel("t (s)" if header[0] == "t_s" else "row of the table")
ax.set_ylabel("digits of agreement (-log10 of |candidate - reference| / family scale)")
ax.set_title(title, fontsize=10)
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8, ncol=2, loc="lower left")
fig.savefig(out, dpi=120)
