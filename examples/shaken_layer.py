"""The shaken layer (Nakahara and Matsuo's experiment): residual alpha against amplitude.

    python examples/shaken_layer.py [--quick] [--out docs/fig_shake.png]

Runs the `shake` sweep preset (h = 2, sigma_Y/S = 0.3, body force
rho A omega^2 sin(omega t) for t < 100 tau0, then 200 tau0 at rest), writes the
CSV next to the figure and prints, per omega, the smallest amplitude that
leaves a residual alpha.
"""

import argparse
import csv
from pathlib import Path

from natmetric.figures import fig_shake
from natmetric.sweep import preset, run_sweep

ap = argparse.ArgumentParser()
ap.add_argument("--quick", action="store_true")
ap.add_argument("--out", default="docs/fig_shake.png")
args = ap.parse_args()
out = Path(args.out)
table = out.with_suffix(".csv")
run_sweep(preset("shake-quick" if args.quick else "shake"), table)
with open(table, newline="") as fh:
    rows = [
        {
            k: (float(v) if k in ("h", "forcing", "yield", "omega", "alpha_max_residual") else v)
            for k, v in r.items()
        }
        for r in csv.DictReader(fh)
    ]
fig_shake(rows, str(out))
for w in sorted({r["omega"] for r in rows}):
    yielded = sorted(r["forcing"] for r in rows if r["omega"] == w and r["alpha_max_residual"] > 0)
    print(f"omega = {w:g}: residual alpha from amplitude {yielded[0] if yielded else 'none'}")
print(f"figure: {out}, table: {table}")
