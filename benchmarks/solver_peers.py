"""The generated kernel against its peers, in one run: `python benchmarks/solver_peers.py`.

The same as `natmetric bench` (natmetric.scenes.slope.bench holds the peers and the timing);
prints a Markdown table of cell updates per second and the ratios, for the README.
"""

from __future__ import annotations

import json
import sys

from natmetric.scenes.slope.bench import GOALS, run


def main() -> None:
    r = run(quick="--quick" in sys.argv)
    print("| peer | cell updates / s | generated kernel is ... x faster | goal |")
    print("|---|---|---|---|")
    names = {"hand": "kernel_vs_hand", "numpy": "kernel_vs_numpy", "mol": "kernel_vs_mol",
             "pyclaw": "kernel_vs_pyclaw"}  # fmt: skip
    print(f"| generated kernel | {r['kernel_cell_updates_per_s']:.3g} | 1 | |")
    for peer, ratio in names.items():
        v, x = r[f"{peer}_cell_updates_per_s"], r["ratios"][ratio]
        goal = GOALS[ratio]
        print(f"| {peer} | {'n/a' if v is None else f'{v:.3g}'} | "
              f"{'n/a' if x is None else f'{x:.3g}'} | >= {goal} |")  # fmt: skip
    print(f"\nparallel efficiency (2 cores vs 1): {r['parallel_efficiency']:.3f} "
          f"(goal >= {GOALS['parallel_efficiency']})")  # fmt: skip
    print(json.dumps({"mol_matched": r["mol_matched"], "matched_kernel": r["matched_kernel"],
                      "parallel": r["parallel"], "pyclaw": r["pyclaw"]}))  # fmt: skip


if __name__ == "__main__":
    main()
