"""The law of a scene on a 2-D label space (xi, zeta), derived for the material point method.

A scene whose fields depend on both labels, r = (xi + X(xi, zeta, t),
zeta + Z(xi, zeta, t)) with the velocities (U, W) = d_t (X, Z) moved by the
momentum equation (d1), is reduced to what each material point needs:

1. **locality**: the relaxation (d7) with K of (r3) involves the map only
   through F = d r / d xi and its rate, so at a point the map is its tangent
   r = F(t) xi with d_t F = L F; that homogeneous scene is derived by
   natmetric.declaration.law.derive (steps 1-4), and its rates of the
   natural left tensor b must be free of F: d_t b = L b + b L^T + nu (K 1 - b);
   the kernel integrates b itself, and a declared natural-metric family is
   validated as in 1-D (symmetric, det(g_nat g^-1) = 1 for a det-1 family, its
   (d7) rates and the chain rule through them giving b's rates) on the tangent
   map of the incompressible paste, det F = 1 (k6b);
2. **stress**: (d6) pushed forward, F P F^T, plus the elastic stress of (e6),
   S (F g_nat^-1 F^T - 1), is isotropic (checked for a generic F and g_nat):
   P is (e6) up to the pressure, which incompressibility (k6b) fixes; the
   scheme uses the deviatoric part dev(S b) and makes the pressure from a
   bulk modulus;
3. **momentum**: (d1) is rho D_t v = div sigma + rho G in Cartesian form (the
   Piola identity), which the scheme solves in its weak form;
4. **boundaries**: a free surface (BC.TensorP, P^ij n_j = 0) is the weak form's
   natural condition; a wall at zeta = 0 holds a linear condition
   a f + c f' + e = 0 on U or W and its derivative along the inward normal
   (no slip U = 0; a Navier slip ``U - slip*d_U``), its coefficients found by
   linear-coefficient extraction; the line xi = 0 may be a mirror (the other
   half of a symmetric body); xi may be periodic.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import sympy as sp
from sympy.core.function import AppliedUndef

from natmetric.declaration.scene import (
    Condition,
    FieldValue,
    FreeSurface,
    LeftTensor,
    NaturalMetricFamily,
    Periodic,
    Scene,
    Symmetry,
    left_tensor,
)
from natmetric.errors import NatmetricInputError
from natmetric.params import Param
from natmetric.symbolic.algebra import compare
from natmetric.symbolic.constitutive import elastic_energy, elastic_stress_cartesian
from natmetric.symbolic.constitutive import stress as stress_d6
from natmetric.symbolic.geometry import T

#: The velocity-gradient components a point law takes, (L_xx, L_xz, L_zx, L_zz).
GRADIENT = ("lxx", "lxz", "lzx", "lzz")
#: The field order of the 2-D kernels: the natural left tensor's independent components.
FIELDS = ("bxx", "bzz", "bxz")
SIDES = ("bottom", "top", "left", "right")


class PlaneDerivationError(NatmetricInputError):
    """A 2-D label declaration that the material point method cannot take as declared."""


@dataclass(frozen=True)
class Wall:
    """The condition a f + c f' + e = 0 on the velocity component ``component`` (0: U,
    1: W) at the wall zeta = 0, f' its derivative along the inward normal; ``kind`` 1 is
    a condition on the value (a != 0), 2 is f' = 0."""

    component: int
    kind: int
    a: sp.Expr
    c: sp.Expr
    e: sp.Expr


@dataclass(frozen=True)
class DerivedPlane:
    """The law of a 2-D label scene at a material point (see the module docstring).

    ``point``: the derived homogeneous scene of the tangent map (its ``rates`` in
    b, the velocity gradient ``GRADIENT`` and the parameters); ``stress``: the
    deviatoric stress (s_xx, s_xz, s_zz) of (e6) in b; ``energy``: E of (e5) in b;
    ``body``: the body force per unit volume (rho = 1) in the parameters; ``walls``
    at zeta = 0; ``symmetry``: xi = 0 is a mirror; ``periodic``: in xi.
    """

    scene: Scene
    point: object
    stress: tuple[sp.Expr, sp.Expr, sp.Expr]
    energy: sp.Expr
    body: tuple[sp.Expr, sp.Expr]
    walls: tuple[Wall, ...]
    symmetry: bool
    periodic: bool
    checks: tuple[tuple[str, str], ...] = field(default=())

    @property
    def fields(self) -> tuple[str, ...]:
        return self.point.fields

    #: what a generated module's constants read (natmetric.codegen.build.source)
    column = False
    boundary = ()

    @property
    def state(self) -> tuple[str, ...]:
        return self.point.state

    @property
    def observables(self) -> dict:
        return self.point.observables

    def report(self, latex: bool = False) -> list[str]:
        """The law as text lines, by equation label (``natmetric derive SCENE``)."""
        show = sp.latex if latex else sp.sstr
        lines = ["at a material point with velocity gradient L = (lxx, lxz; lzx, lzz):",
                 *self.point.report(latex)[:-1 - len(self.point.checks)]]
        names = ("s_xx", "s_xz", "s_zz")
        lines += [f"deviatoric stress (e6) {n} = {show(e)}" for n, e in zip(names, self.stress,
                                                                             strict=True)]
        lines += [f"body force (G_x, G_z) = ({show(self.body[0])}, {show(self.body[1])})"]
        for w in self.walls:
            lines.append(f"wall at zeta = 0: ({show(w.a)}) f + ({show(w.c)}) f' + "
                         f"({show(w.e)}) = 0 on {'UW'[w.component]}")
        lines += ["checked:", *(f"  {what}: {how}" for what, how in self.checks)]
        return lines

    def as_json(self) -> dict:
        """The law as JSON (``natmetric derive SCENE --json``): sympy-parsable strings."""
        out = self.point.as_json()
        out["scene"] = self.scene.name
        out["coordinates"] = [str(s) for s in (*self.scene.labels, sp.Symbol("t"))]
        out["deviatoric_stress"] = [sp.sstr(e) for e in self.stress]
        out["body_force"] = [sp.sstr(e) for e in self.body]
        out["walls"] = [["bottom", "UW"[w.component], sp.sstr(w.a), sp.sstr(w.c), sp.sstr(w.e)]
                        for w in self.walls]
        out["checks"] = [list(c) for c in self.checks]
        return out


def point_scene(scene: Scene, isochoric: bool = False) -> Scene:
    """The homogeneous scene of a 2-D scene's tangent map at one material point: the map
    r = F(t) xi with d_t F = L F, L's components parameters (``GRADIENT``), the same
    state, law and other parameters; no body force (it enters the momentum only).

    ``isochoric``: the tangent map of the incompressible paste (k6b), det F = 1 with
    F_zz = (1 + F_xz F_zx)/F_xx and L traceless (L_zz = -L_xx), the map the kernel's b
    follows (its isochoric velocity gradient, det b = 1): where a det-1 natural-metric
    family, det(g_nat g^-1) = 1 (r2), is checked."""
    xi, zeta = scene.labels
    names = ("Fxx", "Fxz", "Fzx") if isochoric else ("Fxx", "Fxz", "Fzx", "Fzz")
    f = {n: sp.Function(n)(T) for n in names}
    if isochoric:
        f["Fzz"] = (1 + f["Fxz"] * f["Fzx"]) / f["Fxx"]
    lxx, lxz, lzx, lzz = (sp.Symbol(n, real=True) for n in GRADIENT)
    if isochoric:
        lzz = -lxx
    taken = set(GRADIENT) & set(scene.params)
    if taken:
        raise PlaneDerivationError(
            f"scene {scene.name}: the parameter names {', '.join(sorted(taken))} are the "
            "velocity gradient's in a 2-D scene; rename them")
    used = GRADIENT[:3] if isochoric else GRADIENT
    gradient = {n: Param(0.0, "1/tau0", "", f"the velocity gradient's {n[1:]} component")
                for n in used}  # fmt: skip
    drive = {f["Fxx"]: lxx * f["Fxx"] + lxz * f["Fzx"],
             f["Fxz"]: lxx * f["Fxz"] + lxz * f["Fzz"],
             f["Fzx"]: lzx * f["Fxx"] + lzz * f["Fzx"],
             f["Fzz"]: lzx * f["Fxz"] + lzz * f["Fzz"]}  # fmt: skip
    if isochoric:
        del drive[f["Fzz"]]
    return Scene(
        name=f"{scene.name}_point",
        labels=scene.labels,
        map=(f["Fxx"] * xi + f["Fxz"] * zeta, f["Fzx"] * xi + f["Fzz"] * zeta),
        params={**gradient, **scene.params},
        drive=drive,
        state=scene.state,
        plasticity=scene.plasticity,
        observables=scene.observables,
        units=scene.units,
        doc=f"the material point of {scene.name}",
    )  # fmt: skip


def _check_map(scene: Scene) -> dict:
    """The map is r = xi + (X, Z): the labels are the positions at t = 0 and (U, W) are
    the Cartesian velocities; returns {X: "U", Z: "W"} in component order."""
    r = [scene.canonical(c) for c in scene.map]
    moved = dict(scene.velocities)
    funcs = set().union(*(sp.sympify(c).atoms(AppliedUndef) for c in r))
    if scene.drive or set(funcs) != set(moved) or len(moved) != 2:
        raise PlaneDerivationError(
            f"scene {scene.name}: a 2-D label scene moves both map functions by the momentum "
            "equation (velocities={X: 'U', Z: 'W'}) and drives none")
    by_component = {}
    for k, (comp, label) in enumerate(zip(r, scene.labels, strict=True)):
        own = [X for X in moved if sp.diff(comp, X) != 0]
        if (len(own) != 1 or sp.expand(comp - own[0] - label) != 0
                or set(own[0].args) != {*scene.labels, T}):  # fmt: skip
            raise PlaneDerivationError(
                f"scene {scene.name}: map component {k} must be {label} + a function of "
                f"({', '.join(map(str, scene.labels))}, t) (the label is the position at t = 0), "
                f"got {comp}")
        by_component[own[0]] = moved[own[0]]
    return by_component


def _stress_check(checks: list) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Step 2: F P F^T of (d6) plus (e6) is isotropic, for a generic F and g_nat (S = 1);
    returns dev(S b) in the field symbols."""
    F = sp.Matrix(2, 2, sp.symbols("f11 f12 f21 f22", real=True))
    a, c, d = sp.symbols("gn11 gn12 gn22", real=True)
    gnat_inv = sp.Matrix([[a, c], [c, d]])
    g_inv = (F.T * F).adjugate() / (F.T * F).det()
    p = sp.Symbol("p", real=True)
    push = F * stress_d6(g_inv, gnat_inv, p, S=1) * F.T + elastic_stress_cartesian(F, gnat_inv, S=1)
    push = push.applyfunc(sp.cancel)
    iso = [push[0, 1], push[1, 0], push[0, 0] - push[1, 1]]
    for e in iso:
        if not compare(e, sp.Integer(0)).equal:
            raise ArithmeticError(f"(d6) pushed forward is not (e6) up to a pressure: {e}")
    checks.append(("stress: F P F^T (d6) + sigma (e6) is isotropic", "exact (cancel)"))
    b = left_tensor(2)
    sigma = elastic_stress_cartesian(sp.eye(2), b, S=1)
    half = (sigma[0, 0] - sigma[1, 1]) / 2
    return sp.expand(half), sigma[0, 1], sp.expand(-half)


def _walls(scene: Scene, velocities: tuple[str, str], checks: list):
    """Step 4: the conditions at each side (see the module docstring)."""
    sides = {s: [] for s in SIDES}
    periodic = False
    for bc in scene.boundary:
        if isinstance(bc, Periodic):
            periodic = True
            continue
        at = bc.at
        if at not in SIDES:
            raise PlaneDerivationError(
                f"scene {scene.name}: a boundary condition at {at!r}; the sides of a 2-D label "
                f"space are {', '.join(SIDES)}")
        sides[at].append(bc)
    if periodic and (sides["left"] or sides["right"]):
        raise PlaneDerivationError(
            f"scene {scene.name}: a scene periodic in {scene.labels[0]} has no left or right side")
    for at in ("top", "right", "left"):
        for bc in sides[at]:
            if isinstance(bc, FreeSurface) or (at == "left" and isinstance(bc, Symmetry)):
                continue
            raise PlaneDerivationError(
                f"scene {scene.name}: at the {at} the material point method takes a free "
                "surface" + (" or a symmetry line (Symmetry)" if at == "left" else "")
                + f", got {type(bc).__name__}; walls are at the bottom (zeta = 0)")
    symmetry = any(isinstance(bc, Symmetry) for bc in sides["left"])
    if symmetry:
        checks.append(("xi = 0: a mirror line (the other half's image)", "declared"))
    walls = []
    for bc in sides["bottom"]:
        if isinstance(bc, FreeSurface | Symmetry):
            raise PlaneDerivationError(
                f"scene {scene.name}: the bottom of a 2-D label scene is a wall (conditions "
                "on U and W)")
        walls.append(_linear(scene, bc, velocities))
    comps = [w.component for w in walls]
    if len(set(comps)) != len(comps):
        raise PlaneDerivationError(f"scene {scene.name}: two wall conditions on the same velocity")
    if sides["bottom"] and 1 not in comps:
        raise PlaneDerivationError(
            f"scene {scene.name}: the wall at the bottom holds the normal velocity: add "
            f"FieldValue({velocities[1]!r}, 0.0, at='bottom')")
    free = sum(1 for at in ("top", "right") for bc in sides[at] if isinstance(bc, FreeSurface))
    if free:
        checks.append(("free surface P^ij n_j = 0 (BC.TensorP)",
                       "the weak form's natural condition"))  # fmt: skip
    return tuple(sorted(walls, key=lambda w: w.component)), symmetry, periodic


def _linear(scene: Scene, bc, velocities: tuple[str, str]) -> Wall:
    """A wall condition as a f + c f' + e = 0 (linear-coefficient extraction)."""
    if isinstance(bc, FieldValue):
        if bc.field not in velocities:
            raise PlaneDerivationError(
                f"scene {scene.name}: a wall condition holds {velocities[0]} or {velocities[1]}, "
                f"got {bc.field!r}")
        return Wall(velocities.index(bc.field), 1, sp.Integer(1), sp.Integer(0),
                    -sp.Float(bc.value))  # fmt: skip
    if not isinstance(bc, Condition):
        raise PlaneDerivationError(
            f"scene {scene.name}: {type(bc).__name__} is not a wall condition")
    names = {v: sp.Symbol(v, real=True) for v in velocities}
    names |= {f"d_{v}": sp.Symbol(f"d_{v}", real=True) for v in velocities}
    expr = sp.expand(scene.formula(bc.expr, names, "wall condition"))
    used = [v for v in velocities if expr.has(names[v]) or expr.has(names[f"d_{v}"])]
    if len(used) != 1:
        raise PlaneDerivationError(
            f"scene {scene.name}: a wall condition is on one of {velocities[0]}, "
            f"{velocities[1]} (and its d_ normal derivative), got {bc.expr}")
    f, df = names[used[0]], names[f"d_{used[0]}"]
    poly = sp.Poly(expr, f, df)
    if poly.total_degree() > 1:
        raise PlaneDerivationError(
            f"scene {scene.name}: the wall condition {bc.expr} is not linear in {f} and {df}")
    a, c = poly.coeff_monomial(f), poly.coeff_monomial(df)
    e = poly.coeff_monomial(1)
    params = {s.name for s in scene.symbols().values()}
    for part in (a, c, e):
        extra = {str(s) for s in part.free_symbols} - params
        if extra:
            raise PlaneDerivationError(
                f"scene {scene.name}: the wall condition {bc.expr} uses {', '.join(sorted(extra))}")
    if a == 0 and (c == 0 or e != 0):
        raise PlaneDerivationError(
            f"scene {scene.name}: the wall condition {bc.expr} fixes neither {f} nor {df} = 0")
    return Wall(velocities.index(used[0]), 1 if a != 0 else 2, a, c, e)


def derive_plane(scene: Scene, derive) -> DerivedPlane:
    """Derive a 2-D label scene's law at a material point, checking each step (the module
    docstring's 1-4); ``derive`` derives the tangent map's homogeneous scene
    (natmetric.declaration.law.derive, which hands itself over)."""
    if scene.n_d != 2:
        raise PlaneDerivationError(f"scene {scene.name}: a 2-D label space needs two labels")
    if scene.state.variables:
        raise PlaneDerivationError(
            f"scene {scene.name}: the material point method integrates the natural left "
            "tensor b itself (a state without variables: LeftTensor() or a "
            "NaturalMetricFamily)")
    moved = _check_map(scene)
    velocities = tuple(moved.values())
    checks: list[tuple[str, str]] = []
    point = derive(point_scene(replace(scene, state=LeftTensor())))
    if isinstance(scene.state, NaturalMetricFamily):
        family = derive(point_scene(scene, isochoric=True)).checks
        own = set(derive(point_scene(replace(scene, state=LeftTensor()), isochoric=True)).checks)
        checks += [(f"natural-metric family on the isochoric tangent map: {w}", how)
                   for w, how in family if (w, how) not in own]  # fmt: skip
    if point.fields != FIELDS:
        raise PlaneDerivationError(f"scene {scene.name}: the point law's fields are {point.fields}")
    F_names = {"Fxx", "Fxz", "Fzx", "Fzz"}
    for f, r in zip(point.fields, point.rates, strict=True):
        if {str(s) for s in r.free_symbols} & F_names or r.atoms(AppliedUndef):
            raise PlaneDerivationError(f"scene {scene.name}: d_t {f} depends on F: {r}")
    checks.append(("locality: d_t b at a point depends on b and L only", "derived, F absent"))
    checks += [(f"point law: {w}", how) for w, how in point.checks]
    stress = _stress_check(checks)
    checks.append(("momentum (d1): rho D_t v = div sigma + rho G (the Piola identity)",
                   "solved in its weak form"))  # fmt: skip
    b = left_tensor(2)
    energy = elastic_energy(b.trace() - 2, S=1)
    body = tuple(scene.canonical(c) for c in scene.body_force) or (sp.Integer(0),) * 2
    if len(body) != 2:
        raise PlaneDerivationError(f"scene {scene.name}: give the body force's two components")
    params = {s.name for s in scene.symbols().values()}
    for c in body:
        extra = {str(s) for s in c.free_symbols} - params
        if extra:
            raise PlaneDerivationError(
                f"scene {scene.name}: the body force uses {', '.join(sorted(extra))}, not "
                "parameters")
    walls, symmetry, periodic = _walls(scene, velocities, checks)
    return DerivedPlane(scene=scene, point=point, stress=stress, energy=energy, body=body,
                        walls=walls, symmetry=symmetry, periodic=periodic,
                        checks=tuple(checks))  # fmt: skip
