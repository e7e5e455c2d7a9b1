"""Mutation run: does the test suite catch physically meaningful mistakes?

    python tools/mutate.py              # every mutation, a kill table, the ratio
    python tools/mutate.py --list       # the list with the reason for each
    python tools/mutate.py --only d6-sign cfl-runtime

Each mutation is one textual change to one file, with the reason it matters.
The run copies the repository once to a scratch folder (numba's on-disk caches
come along, so unchanged kernels are not recompiled), then for each mutation:
applies it there, runs the test files that concern the mutated module first
and then the rest of the suite (stopping at the first failure), and restores
the file with its timestamp.  A mutation is *killed* when a test fails (or the
run exceeds the time limit); the table names the first failing test.  Kernel
mutations edit the committed generated code itself and, unless marked
otherwise, run with the drift check (the freshness tests) deselected, so that
it is the physics tests that must catch them.

A curated list rather than a mutation library (mutmut, cosmic-ray): those
generate hundreds of syntactic mutants of which most are equivalent or
meaningless here (a changed docstring, a loop bound that the checks cover),
cost a full suite run each, and do not reach the generated kernels; each entry
below is a mistake a person could make in the physics or the numerics.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = "src/natmetric"
GEN = f"{SRC}/generated"
#: tests that only compare the committed generated code with a fresh rendering
DRIFT_CHECK = "not fresh and not stale and not test_header_names and not templates_verbatim"


@dataclass(frozen=True)
class Mutation:
    """One change: in ``path``, ``old`` (its ``nth`` occurrence, 1-based) -> ``new``."""

    key: str
    path: str
    old: str
    new: str
    reason: str
    tests: tuple[str, ...] = ()
    nth: int = 1
    drift_check: bool = False  # kernel mutations: run the freshness tests too
    options: tuple[str, ...] = field(default=())


#: the mutations of the generic layers; each scene folder lists its own (its mutations.py)
CORE = (
    # --- the law: (d6), (e6), (e5), (d7), (r3), (*3), (d1) ---
    Mutation(
        "d6-sign",
        f"{SRC}/symbolic/constitutive.py",
        "return p * sp.Matrix(g_inv) + S * (sp.Matrix(g_inv)",
        "return p * sp.Matrix(g_inv) - S * (sp.Matrix(g_inv)",
        "(d6): the elastic part of P^ij with the wrong sign",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "d6-factor",
        f"{SRC}/symbolic/constitutive.py",
        "return p * sp.Matrix(g_inv) + S * (sp.Matrix(g_inv)",
        "return p * sp.Matrix(g_inv) + 2 * S * (sp.Matrix(g_inv)",
        "(d6): the shear modulus counted twice",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "e6-sign",
        f"{SRC}/symbolic/constitutive.py",
        "return S * (F * sp.Matrix(gnat_inv) * F.T - sp.eye(n))",
        "return S * (F * sp.Matrix(gnat_inv) * F.T + sp.eye(n))",
        "(e6): a stressed rest state",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "e5-offset",
        f"{SRC}/symbolic/constitutive.py",
        "return contract(g, gnat_inv) - g.shape[0]",
        "return contract(g, gnat_inv) - g.shape[0] + 1",
        "(e5): Eps not zero at rest",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "d7-sign",
        f"{SRC}/symbolic/constitutive.py",
        "return -nu * sp.Matrix(gnat_inv) + nu * K * sp.Matrix(g_inv)",
        "return -nu * sp.Matrix(gnat_inv) - nu * K * sp.Matrix(g_inv)",
        "(d7): relaxation away from the isotropic target",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "d7-factor",
        f"{SRC}/symbolic/constitutive.py",
        "return -nu * sp.Matrix(gnat_inv) + nu * K * sp.Matrix(g_inv)",
        "return -2 * nu * sp.Matrix(gnat_inv) + nu * K * sp.Matrix(g_inv)",
        "(d7): the two relaxation terms with different rates (det g_nat drifts)",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "r3-numerator",
        f"{SRC}/symbolic/constitutive.py",
        "return sp.Integer(gnat.shape[0]) / contract(gnat, g_inv)",
        "return sp.Integer(gnat.shape[0] + 1) / contract(gnat, g_inv)",
        "(r3): K that does not keep det(g_nat g^-1) = 1",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "bingham-eps",
        f"{SRC}/symbolic/constitutive.py",
        "(self.sigma_Y / self.S) / sp.sqrt(eps)",
        "(self.sigma_Y / self.S) / eps",
        "(*3): the yield condition on Eps instead of sqrt(Eps)",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "bingham-sign",
        f"{SRC}/symbolic/constitutive.py",
        "sp.Max(0, 1 - (self.sigma_Y / self.S)",
        "sp.Max(0, 1 + (self.sigma_Y / self.S)",
        "(*3): yield stress that speeds relaxation up",
        ("tests/symbolic/test_constitutive.py",),
    ),
    Mutation(
        "d1-force-sign",
        f"{SRC}/symbolic/momentum.py",
        "return rho * geom.acceleration + geom.divergence(P) - force",
        "return rho * geom.acceleration + geom.divergence(P) + force",
        "(d1): gravity pulling uphill",
        ("tests/symbolic/test_momentum.py",),
    ),
    Mutation(
        "christoffel-index",
        f"{SRC}/symbolic/geometry.py",
        "(self.F_inv[k, :] * second[i][j])[0]",
        "(self.F_inv[i, :] * second[k][j])[0]",
        "App. A: Gamma^k_ij with the upper and a lower index swapped",
        ("tests/symbolic/test_geometry.py",),
    ),
    Mutation(
        "ldlt-det",
        f"{SRC}/symbolic/natural_metric.py",
        "diag = [sp.exp(-ak) for ak in a] + [sp.exp(sum(a))]",
        "diag = [sp.exp(-ak) for ak in a] + [sp.exp(-sum(a))]",
        "(r2): the L D L^T family without det g_nat = 1",
        ("tests/symbolic/test_natural_metric.py",),
    ),
    # --- the slope kernel (committed generated code) ---
    # --- the scheme: half steps, boundary closures, the Courant check ---
    Mutation(
        "cfl-input",
        f"{SRC}/studies/layer.py",
        'f"(0, {CFL_LIMIT:g}]"',
        'f"(0, {1.5 * CFL_LIMIT:g}]"',
        "a Courant number above Richtmyer's limit accepted",
        ("tests/scenes/slope/test_flow_at_the_extremes.py",),
    ),
    # --- the slope's schedule, windows, settling, accuracy, sweep ---
    Mutation(
        "switch-off-early",
        f"{SRC}/studies/layer.py",
        "n_off = round(case.t_star / dt)",
        "n_off = round(0.9 * case.t_star / dt)",
        "gravity switched off at 0.9 T*",
        ("tests/scenes/slope/test_flow.py",),
    ),
    Mutation(
        "switch-off-late",
        f"{SRC}/studies/layer.py",
        "n_off = round(case.t_star / dt)",
        "n_off = round(case.t_star / dt) + 1",
        "gravity switched off one step late",
        ("tests/scenes/slope/test_flow.py",),
    ),
    Mutation(
        "steady-tolerance",
        f"{SRC}/numerics/windows.py",
        "PAPER_STEADY = 0.02",
        "PAPER_STEADY = 0.2",
        "the paper's 2 % steadiness criterion loosened tenfold",
        ("tests/scenes/slope/test_flow.py",),
    ),
    Mutation(
        "accuracy-model",
        f"{SRC}/studies/accuracy.py",
        "UNSTEADY_COEFF = 0.19",
        "UNSTEADY_COEFF = 0.019",
        "the unsteady regime's resolution rule ten times too optimistic",
        ("tests/scenes/slope/test_accuracy.py",),
    ),
    Mutation(
        "resume-keys",
        f"{SRC}/studies/sweeps.py",
        "todo = [(k, job) for k, job in unique if k not in finished]",
        "todo = [(k, job) for k, job in unique]",
        "--resume runs the finished cases again",
        ("tests/scenes/slope/test_sweep.py",),
    ),
    Mutation(
        "store-replaces-finished",
        f"{SRC}/studies/store.py",
        "if old is not None and old[0] == DONE:",
        "if old is not None and old[0] == 'never':",
        "a finished case overwritten by a later put",
        ("tests/studies/test_store.py",),
    ),
    # --- declared scenes ---
    Mutation(
        "law-reduced-K",
        f"{SRC}/declaration/law.py",
        "K_form = sp.Integer(n) / adjugate_plain(b_of).trace()",
        "K_form = sp.Integer(n + 1) / adjugate_plain(b_of).trace()",
        "a declared scene's K off (r3) on det b = 1",
        ("tests/declaration/test_law.py",),
    ),
    Mutation(
        "law-b-rate",
        f"{SRC}/declaration/law.py",
        "compact = L * B + B * L.T + 2 * R * B + NU * (K * sp.eye(n) - B)",
        "compact = L * B + 2 * R * B + NU * (K * sp.eye(n) - B)",
        "a declared scene's left tensor without its b L^T stretching",
        ("tests/declaration/test_law.py",),
    ),
    Mutation(
        "run-growth",
        f"{SRC}/studies/run.py",
        "GROWTH_FACTOR = 10.0",
        "GROWTH_FACTOR = 1e30",
        "unbounded growth reported as a transient",
        ("tests/studies/test_run.py",),
    ),
    Mutation(
        "run-steady",
        f"{SRC}/studies/run.py",
        "STEADY_TOLERANCE = 1e-6",
        "STEADY_TOLERANCE = 1.0",
        "any run called steady",
        ("tests/studies/test_run.py",),
    ),
    Mutation(
        "drying-contraction",
        f"{SRC}/declaration/law.py",
        "    Gdot = Gdot + 2 * R * G  # natural lengths shrink",
        "    Gdot = Gdot + R * G  # natural lengths shrink",
        "the natural metric contracting at half the declared rate in (d7)",
        ("tests/scenes/drying/test_drying.py",),
    ),
    # --- the natural metric's determinant, the templates, regimes, units and the driver ---
    Mutation(
        "det-tolerance",
        f"{SRC}/symbolic/natural_metric.py",
        "if abs(val - 1) > 1e-20:",
        "if abs(val - 1) > 1e-3:",
        "(r2): the det(g_nat g^-1) = 1 check accepting 1e-3",
        ("tests/symbolic/test_natural_metric.py",),
    ),
    Mutation(
        "rk4-last-stage",
        f"{SRC}/numerics/rk4.py",
        "tmp[f] = q[f] + dt * k3[f]",
        "tmp[f] = q[f] + 0.5 * dt * k3[f]",
        "RK4 of scenes built at run time: the last stage taken at half a step",
        ("tests/studies/test_run.py",),
    ),
    Mutation(
        "sine-never-off",
        f"{SRC}/numerics/schedules.py",
        "return math.sin(s[1] * t) if t < s[0] else 0.0",
        "return math.sin(s[1] * t)",
        "the sine schedule template never switching off",
        ("tests/studies/test_run.py",),
    ),
    Mutation(
        "blow-up-any-sample",
        f"{SRC}/studies/run.py",
        "np.all(np.diff(half) > 0)",
        "np.any(np.diff(half) > 0)",
        "the blow-up rule accepting growth at any sample instead of every one",
        ("tests/studies/test_run.py",),
    ),
    Mutation(
        "steady-two-samples",
        f"{SRC}/studies/run.py",
        "n = max(2, int(STEADY_FRACTION * rows.shape[0]))",
        "n = 2",
        "steadiness judged on the last two samples only",
        ("tests/studies/test_run.py",),
    ),
    Mutation(
        "regime-at-yield",
        f"{SRC}/studies/layer.py",
        "if forcing <= yield_:",
        "if forcing < yield_:",
        "section IV E: rho G_x H = sigma_Y called steady yield flow (it needs sigma_Y < rho G_x H)",
        ("tests/scenes/slope/test_flow.py",),
    ),
    Mutation(
        "phase-step-limit",
        f"{SRC}/numerics/problem.py",
        "MAX_PHASE_STEP = math.pi / 8",
        "MAX_PHASE_STEP = math.pi / 2",
        "a shaking resolved by 4 steps a period accepted (aliased)",
        ("tests/studies/test_driver.py",),
    ),
    Mutation(
        "formula-unchecked",
        f"{SRC}/studies/driver.py",
        'SCHEDULED = ("sine", "formula")',
        'SCHEDULED = ("sine",)',
        "a scene's own periodic formula schedule not checked against the step",
        ("tests/studies/test_driver.py",),
    ),
    Mutation(
        "tau0-unit",
        f"{SRC}/studies/units.py",
        "return self.eta_p / self.S",
        "return self.S / self.eta_p",
        "section IV D: the time unit tau0 = eta_p/S inverted",
        ("tests/scenes/drying/test_predict.py",),
    ),
    Mutation(
        "l0-unit",
        f"{SRC}/studies/layer.py",
        "l0 = eta_p / math.sqrt(rho * S)",
        "l0 = eta_p / (rho * S)",
        "section IV D: the length unit l0 = eta_p/sqrt(rho S) without its square root",
        ("tests/scenes/slope/test_flow.py",),
    ),
    Mutation(
        "layer-body-force",
        f"{SRC}/studies/layer.py",
        'return (drive * values["forcing"] / values["h"], values["yield"])',
        'return (drive * values["forcing"] * values["h"], values["yield"])',
        "(d1): the body force rho G_x = (rho G_x H/S)/(H/l0) multiplied by h instead",
        ("tests/scenes/slope/test_flow.py",),
    ),
    Mutation(
        "run-forced-window",
        f"{SRC}/studies/run.py",
        "sel = (times >= 0.5 * t_off - 1e-12)",
        "sel = (times >= 0.25 * t_off - 1e-12)",
        "a declared column's forced observables over T*/4 .. 3T*/4 (the start-up transient)",
        ("tests/studies/test_run.py",),
    ),
    Mutation(
        "declared-K-2d",
        f"{SRC}/codegen/declared.py",
        'aux.append(("K", 2 * sp.sqrt(det_s) / tr_s))',
        'aux.append(("K", 2 / tr_s))',
        "(r3): a declared 2-D kernel's K without its det b factor (right only on det b = 1)",
        ("tests/codegen/test_build.py",),
    ),
    Mutation(
        "plane-supply-not-cut",
        f"{SRC}/studies/plane.py",
        "stays = P.x[:, 0] >= inflow.gate",
        "stays = P.x[:, 0] >= -math.inf",
        "a supply's cut that leaves the reservoir's paste in the run",
        ("tests/studies/test_plane_inflow.py",),
    ),
    Mutation(
        "plane-torn",
        f"{SRC}/studies/plane.py",
        "        if off.any():",
        "        if False:",
        "a 2-D run whose paste came apart into pieces reported ok",
        ("tests/studies/test_plane_surface.py",),
    ),
    # --- the 2-D flow curve, and the shallow-layer theory the 2-D scenes are compared with ---
    Mutation(
        "plane-flow-curve",
        f"{SRC}/studies/plane.py",
        "return nu * s / k",
        "return nu * s",
        "(*3): the steady shear rate of the 2-D model without its 1/b_zz (K = sqrt(1 - s^2), "
        "det b = 1)",
        ("tests/scenes/couette/test_couette.py", "tests/studies/test_lubrication.py"),
    ),
    Mutation(
        "lubrication-slip",
        f"{SRC}/studies/lubrication.py",
        "q = h * self.slip * rate + np.interp",
        "q = self.slip * rate + np.interp",
        "the slip's flux as the wall's speed alone, not times the layer's thickness",
        ("tests/studies/test_lubrication.py",),
    ),
    Mutation(
        "lubrication-drive",
        f"{SRC}/studies/lubrication.py",
        "drive = layer.g_x - layer.g_z * np.diff(h) / dx",
        "drive = layer.g_x + layer.g_z * np.diff(h) / dx",
        "the surface's slope pushing the paste up it: no arrested slump, no end caps",
        ("tests/studies/test_lubrication.py",),
    ),
)


def scene_mutations() -> tuple[Mutation, ...]:
    """Every scene folder's own mutations (``src/natmetric/scenes/*/mutations.py``: a tuple of
    plain dicts, read without importing natmetric)."""
    out = []
    for path in sorted((ROOT / SRC / "scenes").glob("*/mutations.py")):
        namespace: dict = {}
        exec(compile(path.read_text(), str(path), "exec"), namespace)
        out += [Mutation(**{k: tuple(v) if isinstance(v, list) else v for k, v in m.items()})
                for m in namespace.get("MUTATIONS", ())]  # fmt: skip
    return tuple(out)


MUTATIONS = CORE + scene_mutations()


def scratch_copy() -> Path:
    """The repository as the tests see it, in a temporary folder (timestamps kept)."""
    dst = Path(tempfile.mkdtemp(prefix="natmetric-mutate-"))
    ignore = shutil.ignore_patterns(".git", ".venv", ".pytest_cache", ".ruff_cache", "results")
    for name in ("src", "tests", "examples", "derivations", "tools", "README.md",
                 "pyproject.toml"):  # fmt: skip
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dst / name, ignore=ignore, copy_function=shutil.copy2)
        else:
            shutil.copy2(src, dst / name)
    # the installed layout: natmetric.derivations is the top-level derivations/ folder
    shutil.copytree(ROOT / "derivations", dst / SRC / "derivations", ignore=ignore,
                    copy_function=shutil.copy2)  # fmt: skip
    return dst


def apply(text: str, m: Mutation) -> str:
    """``text`` with the mutation's ``nth`` occurrence of ``old`` replaced."""
    start = -1
    for _ in range(m.nth):
        start = text.find(m.old, start + 1)
        if start < 0:
            raise SystemExit(f"mutation {m.key}: {m.old!r} not found in {m.path}")
    return text[:start] + m.new + text[start + len(m.old) :]


def pytest(where: Path, args: list[str], timeout: float) -> tuple[bool, str]:
    """(failed, first failing test or reason) of one pytest run in ``where``."""
    env = dict(os.environ, PYTHONPATH=str(where / "src"), PYTHONDONTWRITEBYTECODE="1")
    cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *args]
    try:
        out = subprocess.run(cmd, cwd=where, env=env, capture_output=True, text=True,
                             timeout=timeout)  # fmt: skip
    except subprocess.TimeoutExpired:
        return True, f"timeout after {timeout:.0f} s"
    if out.returncode == 0 or out.returncode == 5:  # passed, or nothing collected
        return False, ""
    failed = [ln.split(" ", 1)[1] for ln in out.stdout.splitlines() if ln.startswith("FAILED ")]
    errors = [ln.split(" ", 1)[1] for ln in out.stdout.splitlines() if ln.startswith("ERROR ")]
    return True, (failed or errors or [f"pytest exit {out.returncode}"])[0]


def run_one(where: Path, m: Mutation, timeout: float) -> tuple[bool, str, float]:
    """Apply ``m`` in the scratch copy, run the tests, restore; (killed, by, seconds)."""
    path = where / m.path
    original, stat = path.read_text(), path.stat()
    path.write_text(apply(original, m))
    t0 = time.perf_counter()
    try:
        select = [] if m.drift_check else ["-k", DRIFT_CHECK]
        first = [t for t in m.tests if (where / t).exists()]
        killed, by = pytest(where, [*first, *select, *m.options], timeout) if first else (False, "")
        if not killed:
            rest = [f"--ignore={t}" for t in first]
            killed, by = pytest(where, ["tests", *rest, *select, *m.options], timeout)
    finally:
        path.write_text(original)
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))  # keep numba's caches valid
    return killed, by, time.perf_counter() - t0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--list", action="store_true", help="list the mutations, run nothing")
    parser.add_argument("--only", nargs="+", metavar="KEY", help="run only these mutations")
    parser.add_argument("--timeout", type=float, default=900.0, help="seconds per pytest run")
    args = parser.parse_args(argv)
    chosen = [m for m in MUTATIONS if not args.only or m.key in args.only]
    unknown = set(args.only or ()) - {m.key for m in MUTATIONS}
    if unknown:
        print(f"unknown mutation(s): {', '.join(sorted(unknown))}", file=sys.stderr)
        return 2
    if args.list:
        for m in chosen:
            print(f"{m.key:<24} {m.path}: {m.reason}")
        print(f"{len(chosen)} mutations")
        return 0
    for m in chosen:  # every mutation must apply to today's code
        apply((ROOT / m.path).read_text(), m)
    where = scratch_copy()
    t0 = time.perf_counter()
    rows = []
    try:
        for m in chosen:
            killed, by, sec = run_one(where, m, args.timeout)
            rows.append((m, killed, by, sec))
            print(f"{'killed  ' if killed else 'SURVIVED'} {m.key:<24} {sec:6.1f} s  {by}",
                  flush=True)  # fmt: skip
    finally:
        shutil.rmtree(where, ignore_errors=True)
    kills = sum(1 for _, k, _, _ in rows if k)
    print("\n| mutation | file | why it matters | killed by | s |\n|---|---|---|---|---|")
    for m, killed, by, sec in rows:
        print(f"| {m.key} | {m.path} | {m.reason} | {by if killed else '**survived**'} | "
              f"{sec:.0f} |")  # fmt: skip
    print(f"\n{kills} of {len(rows)} mutations killed ({kills / max(1, len(rows)):.0%}) in "
          f"{time.perf_counter() - t0:.0f} s")  # fmt: skip
    return 0 if kills == len(rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
