"""The generated kernel against its peers, in one run: `python benchmarks/solver_peers.py`.

The same as `natmetric bench` (natmetric.scenes.slope.bench holds the peers and the timing);
prints a Markdown table of cell updates per second and the ratios, for the documentation.
"""

from __future__ import annotations

import json
import sys

from natmetric.scenes.slope.bench import run


def main() -> None:
    r = run(quick="--quick" in sys.argv)
    print("| peer | cell updates / s | the generated kernel is ... x faster |")
    print("|---|---|---|")
    print(f"| generated kernel | {r['kernel_cell_updates_per_s']:.3g} | 1 |")
    for peer in ("hand", "numpy", "numpy_batch", "mol", "pyclaw"):
        v, x = r[f"{peer}_cell_updates_per_s"], r["ratios"][f"kernel_vs_{peer}"]
        print(f"| {peer} | {'n/a' if v is None else f'{v:.3g}'} | "
              f"{'n/a' if x is None else f'{x:.3g}'} |")  # fmt: skip
    x = r["ratios"]["kernel_vs_pyclaw_matched"]
    print(f"| pyclaw at matched accuracy | | {'n/a' if x is None else f'{x:.3g}'} |")
    print(f"\nparallel efficiency (2 cores vs 1): {r['parallel_efficiency']:.3f}")
    keys = ("mol_matched", "matched_kernel", "pyclaw_matched", "pyclaw_tried", "parallel", "pyclaw")
    print(json.dumps({k: r.get(k) for k in keys}, indent=1))


if __name__ == "__main__":
    main()
