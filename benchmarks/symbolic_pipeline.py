"""Benchmark of the symbolic core on a generic 3-D map (a benchmark, never a timed test).

Prints wall times measured in this run and ratios against peers measured in
the same run (the machine is shared and noisy, so only ratios compare):

* the generic 3-D pipeline: metric (k5), inverse g^ij, Christoffel symbols
  (both routes), div P of a generic contravariant P^ij, the reduced relaxation
  of the 5-parameter L D L^T metric and K (r3);
* the inverse metric by adjugate/determinant against sympy's Matrix.inv(), and
  natmetric's plain Laplace determinant against sympy's default det, each peer
  stopped after a time limit;
* `natmetric verify` with one job and with two.

Run:  python benchmarks/symbolic_pipeline.py [--limit SECONDS] [--skip-verify]
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import subprocess
import sys
import time


def pipeline() -> dict[str, float]:
    import sympy as sp

    from natmetric.symbolic.constitutive import K_r3
    from natmetric.symbolic.geometry import generic_map
    from natmetric.symbolic.natural_metric import ldlt
    from natmetric.symbolic.reduction import reduce_relaxation

    times: dict[str, float] = {}
    t0 = time.perf_counter()
    m = generic_map(3)
    _ = m.metric
    times["metric (k5)"] = time.perf_counter() - t0
    t = time.perf_counter()
    gi = m.inverse_metric
    times["inverse g^ij (adjugate/det)"] = time.perf_counter() - t
    t = time.perf_counter()
    _ = m.christoffel, m.christoffel_from_metric
    times["Christoffel, both routes"] = time.perf_counter() - t
    t = time.perf_counter()
    P = sp.Matrix(3, 3, lambda i, j: sp.Function(f"P{min(i, j)}{max(i, j)}")(*m.labels, m.t))
    _ = m.divergence(P)
    times["div P (nabla_j P^ij)"] = time.perf_counter() - t
    t = time.perf_counter()
    nat = ldlt(3)
    _ = reduce_relaxation(nat, gi)
    times["reduced relaxation (5 rates)"] = time.perf_counter() - t
    t = time.perf_counter()
    _ = K_r3(nat.matrix, gi)
    times["K (r3)"] = time.perf_counter() - t
    times["total"] = time.perf_counter() - t0
    return times


def _peer(kind: str, queue: mp.Queue) -> None:
    from natmetric.symbolic.algebra import det_plain
    from natmetric.symbolic.geometry import generic_map

    m = generic_map(3)
    t = time.perf_counter()
    if kind == "inv":
        m.metric.inv()
    elif kind == "adjugate":
        _ = m.inverse_metric
    elif kind == "det_sympy":
        (m.inverse_metric + m.inverse_metric.diff(m.t)).det()
    elif kind == "det_plain":
        det_plain(m.inverse_metric + m.inverse_metric.diff(m.t))
    queue.put(time.perf_counter() - t)


def timed_peer(kind: str, limit: float) -> float | None:
    """Seconds taken by ``kind`` in a child process, or None if it exceeded ``limit``."""
    q: mp.Queue = mp.Queue()
    p = mp.Process(target=_peer, args=(kind, q))
    p.start()
    p.join(limit)
    if p.is_alive():
        p.terminate()
        p.join()
        return None
    return q.get()


def fmt(sec: float | None, limit: float) -> str:
    return f"> {limit:.0f} s (stopped)" if sec is None else f"{sec:.3f} s"


def ratio(slow: float | None, fast: float | None, limit: float) -> str:
    if fast is None:
        return "n/a"
    return f">= {limit / fast:.0f}x" if slow is None else f"{slow / fast:.0f}x"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=float, default=60.0, help="time limit for slow peers (s)")
    ap.add_argument("--skip-verify", action="store_true", help="do not time natmetric verify")
    args = ap.parse_args()

    print("generic 3-D pipeline (natmetric):")
    for k, v in pipeline().items():
        print(f"  {k:<32} {v:7.3f} s")

    print("\npeers, same run:")
    adj = timed_peer("adjugate", args.limit)
    inv = timed_peer("inv", args.limit)
    print(
        f"  inverse metric: adjugate/det {fmt(adj, args.limit)}, Matrix.inv() "
        f"{fmt(inv, args.limit)}  -> adjugate is {ratio(inv, adj, args.limit)} faster"
    )
    dp = timed_peer("det_plain", args.limit)
    ds = timed_peer("det_sympy", args.limit)
    print(
        f"  det of a 3x3 with large entries: det_plain {fmt(dp, args.limit)}, sympy det() "
        f"{fmt(ds, args.limit)}  -> {ratio(ds, dp, args.limit)}"
    )

    if not args.skip_verify:
        walls = {}
        for jobs in (1, 2):
            t = time.perf_counter()
            rc = subprocess.run(
                [
                    sys.executable,
                    "-m",
                    "natmetric.cli",
                    "verify",
                    "--brief",
                    "--jobs",
                    str(jobs),
                ],
                capture_output=True,
            ).returncode
            walls[jobs] = time.perf_counter() - t
            print(f"  natmetric verify --jobs {jobs}: {walls[jobs]:.1f} s (exit {rc})")
        print(f"  two jobs vs one: {walls[1] / walls[2]:.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
