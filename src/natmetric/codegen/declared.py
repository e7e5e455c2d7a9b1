"""The kernel spec of a declared scene: its derived law (natmetric.declaration.law) as code.

Code generation owns this step: the law module derives the rates of the
fields, and :func:`kernel_spec` chooses how they are printed (the auxiliaries
K, Eps and nu computed once per point, the schedule's formula, the
observables and boundary conditions), for :mod:`natmetric.codegen.render`.
"""

from __future__ import annotations

import sympy as sp

from natmetric.codegen.spec import KernelSpec
from natmetric.declaration.law import DRIVE, EPS, DerivedScene, SceneDerivationError
from natmetric.symbolic.algebra import adjugate_plain, det_plain
from natmetric.symbolic.geometry import T


def kernel_spec(derived) -> KernelSpec:
    """The kernel spec of a derived scene (:func:`column_spec`) or of a 2-D label
    scene (:func:`plane_spec`)."""
    from natmetric.declaration.plane import DerivedPlane

    if isinstance(derived, DerivedPlane):
        return plane_spec(derived)
    return column_spec(derived)


def plane_spec(derived) -> KernelSpec:
    """The kernel spec of a 2-D label scene: its point law (:func:`column_spec` of the
    tangent map's scene, the velocity gradient among the parameters) with the stress,
    the stored energy, the body force and the walls, for the material point method."""
    import dataclasses

    point = column_spec(derived.point)
    scene = derived.scene
    doc = (
        f"The declared 2-D scene {scene.name}, on its label space (xi, zeta), integrated by\n"
        "the material point method (natmetric.numerics.mpm).  At a material point with\n"
        "velocity gradient L: d_t b = L b + b L^T + nu (K 1 - b), K (r3), Eps = tr b - 2\n"
        "(e5), nu(Eps) by the scene's law; the stress is dev(S b) of (e6) and the\n"
        "pressure is the bulk modulus's; nondimensional (S = rho = eta_p = 1, section\n"
        "IV D).\n" + "\n".join(f"{w}: {how}" for w, how in derived.checks)
    )
    walls = tuple((w.component, w.kind, w.a, w.c, w.e) for w in derived.walls)
    return dataclasses.replace(point, name=scene.name, doc=doc, scheme="mpm",
                               stress=derived.stress, energy=derived.energy, body=derived.body,
                               walls=walls, symmetry=derived.symmetry,
                               periodic=derived.periodic)  # fmt: skip


def column_spec(derived: DerivedScene) -> KernelSpec:
    """The kernel spec of a derived scene: K, Eps and nu(Eps) as auxiliaries.

    K is printed as n_d det(b)^((n_d - 1)/n_d) / tr(adj b), the K of the
    unimodular part of b, equal to (r3) where det b = 1 and pulling the
    scheme's drift of det b back to 1 (for a reduced state det b = 1 exactly
    and K = n_d / tr(adj b)); Eps = tr b - n_d; nu by the scene's law, its
    printed branch form.
    """
    scene = derived.scene
    n = scene.n_d
    b = derived.b
    P = scene.symbols()
    tr_adj = adjugate_plain(b).trace()
    tr_s, det_s = sp.Symbol("tr_adj_b", real=True), sp.Symbol("det_b", real=True)
    aux: list[tuple[str, sp.Expr]] = [("tr_adj_b", tr_adj)]
    if derived.reduced:
        aux.append(("K", sp.Integer(n) / tr_s))
    else:
        aux.insert(0, ("det_b", det_plain(b)))
        if n == 3:
            aux.append(("K", 3 * sp.cbrt(det_s) ** 2 / tr_s))
        elif n == 2:
            aux.append(("K", 2 * sp.sqrt(det_s) / tr_s))
        else:
            aux.append(("K", sp.Integer(1)))
    aux.append(("eps", b.trace() - n))
    aux.append(("nu", scene.plasticity.code(EPS, P)))
    params = (DRIVE, *(sym.name for sym in P.values()))
    doc = (
        f"The declared scene {scene.name}: d_t b = L b + b L^T + nu (K 1 - b), K (r3),\n"
        f"Eps = tr b - {n} (e5), nu(Eps) by the scene's law"
        + (", and the momentum equation (d1)" if derived.column else "")
        + ";\nnondimensional (S = rho = eta_p = 1, section IV D).  Fields: "
        + ", ".join(derived.fields)
        + ".\n"
        + "\n".join(f"{w}: {how}" for w, how in derived.checks)
    )
    init = derived.initial
    formula = None
    if scene.schedule.kind == "formula":
        formula = scene.formula(scene.schedule.formula, {"t": T}, "schedule formula")
        extra = formula.free_symbols - {T, *P.values()}
        if extra:
            raise SceneDerivationError(
                f"scene {scene.name}: the schedule formula uses {extra}, not t or a parameter"
            )
        formula = formula.xreplace({T: sp.Symbol("t", real=True)})
    return KernelSpec(
        scene.name,
        derived.fields,
        params,
        tuple(aux),
        derived.rates,
        doc,
        initial=init,
        observables=tuple(derived.observables.items()),
        boundary=derived.boundary,
        schedule_formula=formula,
        schedule_args=tuple(sym.name for sym in P.values()),
        left_tensor=tuple(b[i, i] for i in range(n))
        + tuple(b[i, j] for i in range(n) for j in range(i + 1, n)),
    )
