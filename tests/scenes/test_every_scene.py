"""Every registered scene: its declaration derives the law its committed kernel integrates,
its committed kernels are fresh, its subcommands are on the command line."""

import random

import numpy as np
import pytest
import sympy as sp

from natmetric.cli import build_parser
from natmetric.codegen import committed
from natmetric.declaration.law import derive
from natmetric.declaration.registry import committed_kernel, committed_targets, entries

ENTRIES = entries()
DECLARED = [name for name, e in ENTRIES.items() if e.declaration]
#: the declared scenes that also have a committed kernel derived by the paper's route; a
#: 2-D scene's committed kernel is its declaration's own (its point law is tested against
#: the upper-convected relaxation in tests/declaration/test_plane.py)
COMMITTED = [name for name in DECLARED if ENTRIES[name].committed
             and len(ENTRIES[name].scene().depends_on) < 2]  # fmt: skip


def test_the_built_in_scenes_are_found_in_their_folders():
    assert {"slope", "shaken_layer", "slope3d", "shear", "shear_stress", "brick"} <= set(ENTRIES)
    assert ENTRIES["brick"].declaration is None  # a point mass, not a continuum map
    with pytest.raises(Exception, match="no declaration"):
        ENTRIES["brick"].scene()


@pytest.mark.parametrize("name", COMMITTED)
def test_the_declaration_derives_the_committed_kernels_rates(name):
    """The generic pipeline on the declaration and the scene's own derivation (with its
    floating-point rewrites) give the same rates at random states."""
    entry = ENTRIES[name]
    found = committed_kernel(entry.scene())
    kernel = found.module
    law = derive(entry.scene())
    assert law.fields == tuple(kernel.FIELDS)
    syms = [law.symbol(f) for f in law.fields]
    dsyms = [law.symbol(f"d_{f}") for f in law.fields]
    psyms = list(entry.scene().symbols().values())
    fn = sp.lambdify([*syms, *dsyms, *psyms], law.explicit_rates())
    rng = random.Random(4)
    scene = entry.scene()
    for _ in range(10):
        values = {n: p.default * rng.uniform(0.5, 1.0) for n, p in scene.params.items()}
        if "yield" in values:
            values["yield"] = rng.uniform(0.0, 0.4)
        state = np.array(kernel.INITIAL) + np.array([rng.uniform(-0.3, 0.3) for _ in syms])
        if not law.reduced:  # b on det b = 1, where the kernel's K is (r3)
            n_b = len(law.state)
            at = dict(zip(syms[:n_b], state[:n_b], strict=False))
            at.update({sym: values[n] for n, sym in scene.symbols().items()})  # held ones
            if scene.held:  # a held component is fixed: solve det b = 1 for the first field
                det = sp.Matrix(law.b).det().subs({k: v for k, v in at.items() if k != syms[0]})
                a1, a0 = sp.Poly(det, syms[0]).all_coeffs()
                state[0] = float((1 - a0) / a1)
            else:
                det = float(sp.Matrix(law.b).det().subs(at))
                state[:n_b] /= det ** (1 / law.scene.n_d)
        grads = [rng.uniform(-0.5, 0.5) for _ in syms]
        ours = fn(*state, *grads, *[values[n] for n in scene.params])
        ref = kernel.rates(*state, *grads, *found.parameters(values, 1.0))
        assert ours == pytest.approx(ref, rel=1e-10, abs=1e-12)


@pytest.mark.parametrize("name", list(ENTRIES))
def test_every_scene_contributes_fresh_kernels_and_its_subcommands(name):
    entry = ENTRIES[name]
    modules = {t.module for t in committed.targets(committed_targets())}
    assert {m for m, _ in (entry.kernels() if entry.kernels else ())} <= modules
    commands = set(build_parser()._subparsers._group_actions[0].choices)
    if entry.commands:  # the subcommands the scene adds are on the command line
        import argparse

        own = argparse.ArgumentParser().add_subparsers()
        entry.commands(own)
        assert own.choices and set(own.choices) <= commands


def test_the_committed_kernels_are_fresh():
    assert committed.stale(committed.targets(committed_targets())) == []
