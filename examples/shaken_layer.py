"""The shaken layer (Nakahara and Matsuo's experiment): residual alpha against amplitude.

    python examples/shaken_layer.py [--quick] [--out docs/fig_shake.png]

Runs the `shake` sweep preset (h = 2, sigma_Y/S = 0.3, body force
rho A omega^2 sin(omega t) for t < 100 tau0, then 200 tau0 at rest), writes the
CSV next to the figure and prints, per omega, the smallest amplitude that
leaves a residual alpha.
"""

import argparse
from pathlib import Path

from natmetric.scenes.slope.figures import fig_shake
from natmetric.scenes.slope.sweep import preset, read_results, run_sweep


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="docs/fig_shake.png")
    args = ap.parse_args()
    out = Path(args.out)
    table = out.with_suffix(".csv")
    run_sweep(preset("shake-quick" if args.quick else "shake"), table, overwrite=True)
    rows = read_results(table)
    fig_shake(rows).savefig(out, dpi=110)
    for w in sorted({r["omega"] for r in rows}):
        yielded = sorted(r["forcing"] for r in rows
                         if r["omega"] == w and r["alpha_max_residual"] > 0)
        print(f"omega = {w:g}: residual alpha from amplitude {yielded[0] if yielded else 'none'}")
    print(f"figure: {out}, table: {table}")


if __name__ == "__main__":  # the sweep's worker processes import this file
    main()
