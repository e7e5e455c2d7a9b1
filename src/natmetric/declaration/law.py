"""The law of a declared scene, derived by the symbolic core and checked step by step.

:func:`derive` takes a :class:`natmetric.declaration.scene.Scene` and returns its
:class:`DerivedScene`: the rates of the integrated fields in plain symbols,
ready for code generation (:func:`natmetric.codegen.declared.kernel_spec`).  Each
step is the general machinery applied to the declaration, and each identity it
relies on is checked (exactly where cheap rewrites close it, otherwise at seeded
40-digit random points on the jets of the map; the method is recorded in
``checks``):

1. the map r(xi, t) gives F = d r/d xi, g_ij (k5) and the velocity gradient
   L = (d_t F) F^-1, with the imposed rates (``drive``) and the velocities of
   the map functions moved by momentum; L must not depend on the unbounded
   quantities (the imposed stretch s(t) itself, the shear X'), which are then
   dropped;
2. the relaxation (d7) with K from (r3), carried to the natural left tensor
   b = F g_nat^-1 F^T, is d_t b = L b + b L^T + nu (K 1 - b) with
   K = n_d / tr(b^-1) and Eps = tr b - n_d (e5) (each checked against the
   generic forms of natmetric.symbolic.constitutive);
3. a declared natural-metric family is validated against the labels
   (det(g_nat g^-1) = 1, positive definite), its parameter rates come from
   (d7) by :func:`natmetric.symbolic.reduction.reduce_relaxation` (any size; the
   consistency residual vanishes with (r3)), and the chain rule through them
   must give the left-tensor rates of step 2 (X' drops out);
4. the state variables (components of b, or functions of b, with det b = 1
   closing a reduced set) get their rates by the chain rule;
5. for a column, the momentum equation (d1) with P^ij of (d6), projected on
   the local basis, is solved for the accelerations by extracting their
   linear coefficients; components holding the pressure fix only the pressure;
   the result must be free of X' and of second derivatives;
6. boundary conditions: a field value, or the free-surface condition
   (BC.TensorP) projected on the basis, which must reduce to one field held
   at a constant.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import sympy as sp
from sympy.core.function import AppliedUndef

if TYPE_CHECKING:
    from natmetric.declaration.plane import DerivedPlane

from natmetric.declaration.scene import (
    SOLVED,
    Condition,
    FieldValue,
    FreeSurface,
    NaturalMetricFamily,
    Scene,
    left_tensor,
)
from natmetric.errors import NatmetricInputError
from natmetric.symbolic.algebra import adjugate_plain, compare, det_plain, jet_symbols, random_point
from natmetric.symbolic.constitutive import K_r3, relaxation_rate, strain_energy
from natmetric.symbolic.constitutive import stress as stress_d6
from natmetric.symbolic.geometry import LagrangianMap, T
from natmetric.symbolic.momentum import free_surface_residual, momentum_residual, project_on_basis
from natmetric.symbolic.natural_metric import NaturalMetric

#: The kernel parameter carrying the schedule's factor f(t) (natmetric.numerics.schedules).
DRIVE = "drive_factor"
NU = sp.Symbol("nu", real=True)
K = sp.Symbol("K", real=True)
EPS = sp.Symbol("eps", real=True)


class SceneDerivationError(NatmetricInputError):
    """A declaration whose law cannot be reduced as declared (the message says why)."""


@dataclass(frozen=True)
class DerivedScene:
    """The law of one scene in plain symbols (see the module docstring).

    ``scene``: the declaration; ``fields``: the integrated state variables, then the
    velocities; ``state``: the state variables alone; ``rates``: d_t of each field, in
    the field symbols, their d/dzeta (``d_<name>``), the symbols nu and K, the
    parameters and ``drive_factor``; ``b``: the natural left tensor in the state
    variables; ``eps``, ``K_form``: (e5) and (r3) in them; ``nu``: nu(Eps) of the
    scene's law (*3), in the symbol eps; ``reduced``: whether det b = 1 closes the
    state variables; ``velocity_gradient``: L in plain symbols; ``boundary``: (side,
    field, value expression), side 0 at zeta = 0 and 1 at the top; ``initial``: the
    fields at t = 0; ``observables``: {name: expression in the fields and parameters};
    ``checks``: (what, how it was decided) for every identity used;
    ``pressure_equations``: the components of (d1) that fix only the pressure.
    """

    scene: Scene
    fields: tuple[str, ...]
    state: tuple[str, ...]
    rates: tuple[sp.Expr, ...]
    b: sp.Matrix
    eps: sp.Expr
    K_form: sp.Expr
    nu: sp.Expr
    reduced: bool
    velocity_gradient: sp.Matrix
    boundary: tuple[tuple[int, str, sp.Expr], ...]
    initial: tuple[float, ...]
    observables: dict[str, sp.Expr]
    checks: tuple[tuple[str, str], ...] = field(default=())
    pressure_equations: int = 0

    @property
    def column(self) -> bool:
        return len(self.scene.depends_on) == 1

    def symbol(self, name: str) -> sp.Symbol:
        """The plain symbol of a field, a parameter or an auxiliary (nu, K, eps)."""
        return sp.Symbol(name, real=True)

    def as_json(self) -> dict:
        """The law as JSON (``natmetric derive SCENE --json``): sympy-parsable strings."""
        return {
            "scene": self.scene.name,
            "fields": list(self.fields),
            "coordinates": [str(s) for s in (*self.scene.depends_on, sp.Symbol("t"))],
            "rates": {f: sp.sstr(r) for f, r in zip(self.fields, self.rates, strict=True)},
            "K": sp.sstr(self.K_form),
            "eps": sp.sstr(self.eps),
            "nu": sp.sstr(self.nu),
            "boundary": [[("bottom", "top")[s], f, sp.sstr(v)] for s, f, v in self.boundary],
            "observables": {k: sp.sstr(v) for k, v in self.observables.items()},
            "checks": [list(c) for c in self.checks],
        }

    def report(self, latex: bool = False) -> list[str]:
        """The law as text lines, by equation label (``natmetric derive SCENE``)."""
        show = sp.latex if latex else sp.sstr
        lines = [f"d_t {f} = {show(r)}" for f, r in zip(self.fields, self.rates, strict=True)]
        lines += [f"K (r3) = {show(self.K_form)}", f"Eps (e5) = {show(self.eps)}",
                  f"nu (*3) = {show(self.nu)}"]  # fmt: skip
        lines += [f"boundary at the {('bottom', 'top')[side]}: {field} = {value}"
                  for side, field, value in self.boundary]  # fmt: skip
        lines += ["checked:", *(f"  {what}: {how}" for what, how in self.checks)]
        return lines

    def explicit_rates(self, forcing_on: bool = True) -> tuple[sp.Expr, ...]:
        """The rates with K (r3) and nu(Eps) written out in the fields, the forcing on
        (``drive_factor`` = 1) or off."""
        nu = self.nu.subs(EPS, self.eps)
        on = {K: self.K_form, NU: nu, sp.Symbol(DRIVE, real=True): int(forcing_on)}
        return tuple(r.subs(on) for r in self.rates)


def _require(verdict, what: str, checks: list) -> None:
    if not verdict.equal:
        raise SceneDerivationError(f"{what}: does not hold ({verdict.method})")
    checks.append((what, verdict.method))


def _independent_of(expr, atoms, what: str, checks: list, scene: str):
    """``expr`` (scalar or matrix) with ``atoms`` set to 0, after checking numerically
    that it does not depend on them (:func:`_depends`)."""
    atoms = list(atoms)
    if not atoms:
        return expr
    items = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    if any(_depends(sp.sympify(e), a) for e in items for a in atoms):
        names = ", ".join(sp.sstr(a) for a in atoms)
        raise SceneDerivationError(
            f"scene {scene}: {what} depends on {names}, which grow without bound "
            "(they must drop out)"
        )
    checks.append((f"{what} is free of {', '.join(sp.sstr(a) for a in atoms)}", "numeric"))
    zero = {a: 0 for a in sorted(atoms, key=lambda a: -sp.count_ops(a))}
    return expr.subs(zero)


def _map_functions(scene: Scene, r: list[sp.Expr]):
    funcs = set().union(*(sp.sympify(c).atoms(AppliedUndef) for c in r))
    drive = {scene.canonical(k) if not isinstance(k, AppliedUndef) else k: v
             for k, v in scene.drive.items()}  # fmt: skip
    moved = dict(scene.velocities)
    for f in funcs:
        if f not in drive and f not in moved:
            raise SceneDerivationError(
                f"scene {scene.name}: the map function {f} is neither driven (drive=...) nor "
                "moved by the momentum equation (velocities=...)"
            )
        if f in drive and f.args != (T,):
            raise SceneDerivationError(
                f"scene {scene.name}: a driven map function depends on t only, got {f}"
            )
        if f in moved and set(f.args) != {*scene.depends_on, T}:
            raise SceneDerivationError(
                f"scene {scene.name}: {f} must be a function of the field labels "
                f"{scene.depends_on} and t"
            )
    if moved and not scene.depends_on:
        raise SceneDerivationError(
            f"scene {scene.name}: a homogeneous scene has no momentum equation to move "
            f"{', '.join(map(str, moved))}; impose its rate with drive=..."
        )
    return drive, moved


def _b_components(n: int) -> list[tuple[int, int]]:
    return [(i, i) for i in range(n)] + [(i, j) for i in range(n) for j in range(i + 1, n)]


def _state_variables(scene: Scene, B: sp.Matrix, checks: list):
    """(names, b in the state-variable symbols, state-variable rates as functions of
    B's rate matrix, reduced?)."""
    n = scene.n_d
    comps = _b_components(n)
    decl = dict(scene.state.variables)
    if not decl:
        names = [str(B[i, j]) for i, j in comps]
        return names, B, (lambda Bdot: [Bdot[i, j] for i, j in comps]), False
    N = len(comps)
    if len(decl) not in (N, N - 1):
        raise SceneDerivationError(
            f"scene {scene.name}: give {N} state variables (all of b) or {N - 1} (det b = 1 "
            f"closes the last), got {len(decl)}"
        )
    names = list(decl)
    forms = {k: scene.formula(v, {"b": B}, f"state variable {k}") for k, v in decl.items()}
    svars = {k: sp.Symbol(k, real=True) for k in names}
    inverse: dict[sp.Symbol, sp.Expr] = {}
    for k, f in forms.items():
        used = [B[i, j] for i, j in comps if f.has(B[i, j])]
        if len(used) != 1 or used[0] in inverse:
            raise SceneDerivationError(
                f"scene {scene.name}: state variable {k} = {f} must involve exactly one "
                "component of b not used by another"
            )
        value = sp.Dummy(k, real=True)  # the variable may be named like its component
        sol = sp.solve(sp.Eq(f, value), used[0], dict=False)
        if len(sol) != 1:
            raise SceneDerivationError(
                f"scene {scene.name}: cannot invert {k} = {f} for {used[0]} (got {sol})"
            )
        inverse[used[0]] = sol[0].xreplace({value: svars[k]})
        _require(compare(f.subs(used[0], inverse[used[0]]), svars[k]), f"{k} = {f} inverted",
                 checks)  # fmt: skip
    rest = [B[i, j] for i, j in comps if B[i, j] not in inverse]
    reduced = bool(rest)
    if reduced:
        c = rest[0]
        det = det_plain(B).subs(inverse)
        if sp.expand(det.diff(c, 2)) != 0:
            raise SceneDerivationError(f"scene {scene.name}: det b is not linear in {c}")
        coeff = det.diff(c)
        inverse[c] = sp.cancel((1 - det.subs(c, 0)) / coeff)
        checks.append((f"{c} from det b = 1", "exact (linear coefficient)"))
    b_of = B.xreplace(inverse)

    def rates(Bdot: sp.Matrix) -> list[sp.Expr]:
        return [
            sp.Add(*[sp.diff(forms[k], B[i, j]) * Bdot[i, j] for i, j in comps]).xreplace(inverse)
            for k in names
        ]

    return names, b_of, rates, reduced


@dataclass(frozen=True)
class Kinematics:
    """Step 1: the map's geometry and the velocity gradient L = (d_t F) F^-1 (1/tau0).

    ``drive``: the imposed map functions and their rates; ``moved``: the map functions
    the momentum equation moves, with the names of their velocities (``velocities``:
    the velocity functions); ``rates_of``: d_t of the map functions (and of their
    d/dzeta) in the rates and velocities; ``solved``: the symbols d<f>_dt of the SOLVED
    drive rates; ``zeta``: the column's label (None: homogeneous).
    """

    geom: LagrangianMap
    drive: dict
    moved: dict
    velocities: dict
    F: sp.Matrix
    Fdot: sp.Matrix
    F_inv: sp.Matrix
    L: sp.Matrix
    rates_of: dict
    solved: dict
    zeta: sp.Symbol | None


@dataclass(frozen=True)
class Relaxation:
    """Step 2: (d7) carried to the natural left tensor b = F g_nat^-1 F^T, in its symbols
    ``B``: d_t b (``rate``), K of (r3) and Eps of (e5)."""

    B: sp.Matrix
    rate: sp.Matrix
    K: sp.Expr
    eps: sp.Expr


@dataclass(frozen=True)
class StateVariables:
    """Step 4: the integrated state variables (the held ones removed), b, Eps and K in them,
    their rates (in the symbols nu and K), whether det b = 1 closes them (``reduced``) and
    the SOLVED drive rates of held variables, by name (``solved_rates``)."""

    names: tuple[str, ...]
    b: sp.Matrix
    rates: tuple[sp.Expr, ...]
    reduced: bool
    eps: sp.Expr
    K: sp.Expr
    solved_rates: dict


@dataclass(frozen=True)
class Momentum:
    """Step 5: the accelerations of the moved map functions from (d1), the number of its
    components that fix only the pressure, and the state variables as functions."""

    accelerations: tuple[sp.Expr, ...]
    pressure_equations: int
    state_functions: dict


@dataclass(frozen=True)
class Steps:
    """The records of steps 1-5 and the map from the fields as functions to their plain
    symbols, as the boundary conditions (step 6) read them."""

    kinematics: Kinematics
    relaxation: Relaxation
    state: StateVariables
    momentum: Momentum
    plain: dict


def derive(scene: Scene) -> DerivedScene | DerivedPlane:
    """Derive the law of a declared scene, checking every step (the module docstring's 1-6).

    Parameters
    ----------
    scene : Scene
        The declaration (see :class:`natmetric.declaration.scene.Scene`).

    Returns
    -------
    DerivedScene or DerivedPlane
        (a 2-D label scene's law at a material point: natmetric.declaration.plane)
        ``fields`` and their ``rates`` (sympy, in the fields, their d/dzeta for a
        column, and the parameters), ``eps`` (e5), ``nu`` (*3), ``K_form`` (r3),
        the ``boundary`` conditions solved for a field, the ``observables`` and
        ``checks``: (what was checked, how it was decided).

    Raises
    ------
    SceneDerivationError
        Naming the step that does not hold (an unbounded quantity that does
        not drop out, a family that does not keep det(g_nat g^-1) = 1, ...).
    """
    if len(scene.depends_on) == 2:
        from natmetric.declaration.plane import derive_plane

        return derive_plane(scene, derive)
    checks: list[tuple[str, str]] = []
    kin = kinematics(scene, checks)
    rel = relaxation(scene, kin, checks)
    if isinstance(scene.state, NaturalMetricFamily):
        _check_family(scene, kin, rel, checks)
    state = state_variables(scene, kin, rel, checks)
    mom = momentum(scene, kin, state, checks)
    rates, plain_f = plain_rates(scene, kin, state, mom)
    velocities = [kin.moved[X] for X in kin.moved]
    fields = (*state.names, *velocities)
    steps = Steps(kinematics=kin, relaxation=rel, state=state, momentum=mom, plain=plain_f)
    boundary = _boundary(scene, steps, fields, checks)
    nu = scene.plasticity.nu(EPS, scene.symbols())
    explicit = {K: state.K, NU: nu.subs(EPS, state.eps)}
    obs_names = {"b": state.b, **{nm: sp.Symbol(nm, real=True) for nm in fields},
                 **{k: e.subs(explicit) for k, e in state.solved_rates.items()}}  # fmt: skip
    in_state = {rel.B[i, j]: state.b[i, j] for i, j in _b_components(scene.n_d)}
    observables = {k: scene.formula(v, obs_names, f"observable {k}").xreplace(in_state)
                   for k, v in scene.observables.items()}  # fmt: skip
    known = {*fields, *(sym.name for sym in scene.symbols().values())}
    for k, v in observables.items():
        _finite_formula(v, known, f"scene {scene.name}: observable {k}")
    return DerivedScene(
        scene=scene,
        fields=fields,
        state=state.names,
        rates=tuple(rates),
        b=state.b,
        eps=state.eps,
        K_form=state.K,
        nu=nu,
        reduced=state.reduced,
        velocity_gradient=kin.L.subs(plain_f),
        boundary=boundary,
        initial=_initial(scene, state.names, state.b, velocities),
        observables=observables,
        checks=tuple(checks),
        pressure_equations=mom.pressure_equations,
    )


def _finite_formula(expr: sp.Expr, known: set[str], what: str) -> None:
    """A formula of the fields and parameters (``known``) that is finite as written: a
    division by zero (zoo), an infinity or NaN, or another symbol is refused by name."""
    if any(expr.has(bad) for bad in (sp.zoo, sp.oo, -sp.oo, sp.nan)):
        raise SceneDerivationError(f"{what} = {expr} is not finite (a division by zero?)")
    extra = sorted(str(s) for s in expr.free_symbols if str(s) not in known)
    if extra:
        raise SceneDerivationError(f"{what} uses {', '.join(extra)}, which are not declared")


def kinematics(scene: Scene, checks: list) -> Kinematics:
    """Step 1: F, d_t F with the imposed rates and the velocity fields, and L, which must
    not depend on the unbounded quantities (the drive functions, X, X'): they are dropped."""
    t = T
    r = [scene.canonical(c) for c in scene.map]
    geom = LagrangianMap(r, scene.labels, t)
    drive, moved = _map_functions(scene, r)
    f_t = sp.Symbol(DRIVE, real=True)
    zeta = scene.depends_on[0] if scene.depends_on else None
    vel = {X: sp.Function(name)(*X.args) for X, name in moved.items()}
    F = geom.F
    rates_of: dict = {}
    solved: dict = {}
    for s, rate in drive.items():
        if rate is SOLVED:  # held by a state variable, not scaled by the schedule
            solved[s] = sp.Symbol(f"d{s.func.__name__}_dt", real=True)
            rates_of[s.diff(t)] = solved[s]
        else:
            rates_of[s.diff(t)] = f_t * scene.canonical(rate)
    for X, U in vel.items():
        rates_of[X.diff(t)] = U
        rates_of[X.diff(zeta, t)] = U.diff(zeta)
        rates_of[X.diff(t, zeta)] = U.diff(zeta)
    Fdot = F.diff(t).subs(rates_of)
    F_inv = adjugate_plain(F) / geom.jacobian_det
    L = (Fdot * F_inv).applyfunc(sp.expand)
    unbounded = [*drive] + [X for X in moved] + [X.diff(zeta) for X in moved]
    L = _independent_of(L, unbounded, "the velocity gradient L", checks, scene.name)
    L = L.applyfunc(sp.cancel)
    bad = [lab for lab in scene.labels if lab not in scene.depends_on and L.has(lab)]
    if bad:
        raise SceneDerivationError(f"scene {scene.name}: L depends on the labels {bad}")
    return Kinematics(geom=geom, drive=drive, moved=moved, velocities=vel, F=F, Fdot=Fdot,
                      F_inv=F_inv, L=L, rates_of=rates_of, solved=solved,
                      zeta=zeta)  # fmt: skip


def relaxation(scene: Scene, kin: Kinematics, checks: list) -> Relaxation:
    """Step 2: d_t b = L b + b L^T (+ 2 R f b under a contraction) + nu (K 1 - b) from (d7)
    by the chain rule, K = n_d / tr(b^-1) from (r3) and Eps = tr b - n_d from (e5), each
    checked against the generic forms; a contraction must keep det(g_nat g^-1) = 1."""
    n = scene.n_d
    geom, F, Fdot, F_inv, L = kin.geom, kin.F, kin.Fdot, kin.F_inv, kin.L
    f_t = sp.Symbol(DRIVE, real=True)
    B = left_tensor(n)
    G = F_inv * B * F_inv.T  # g_nat^ij from b
    g_inv = geom.inverse_metric
    Gdot = relaxation_rate(G, g_inv, NU, K)
    R = scene.symbols()[scene.contraction] * f_t if scene.contraction else sp.Integer(0)
    Gdot = Gdot + 2 * R * G  # natural lengths shrink: g^nat_ij at -2R, g_nat^ij at +2R
    chain = Fdot * G * F.T + F * Gdot * F.T + F * G * Fdot.T
    compact = L * B + B * L.T + 2 * R * B + NU * (K * sp.eye(n) - B)
    what = "d_t b = L b + b L^T + 2 R f b + nu (K 1 - b)" if scene.contraction else \
        "d_t b = L b + b L^T + nu (K 1 - b)"  # fmt: skip
    _require(compare(chain, compact, method="numeric"), f"(d7) for b = F g_nat^-1 F^T: {what}",
             checks)  # fmt: skip
    if scene.contraction:  # the contraction must leave det(g_nat g^-1) = det b at 1
        drift = sp.cancel(2 * L.trace() + 2 * n * R)
        if drift != 0:
            raise SceneDerivationError(
                f"scene {scene.name}: under the contraction the map does not keep "
                f"det(g_nat g^-1) = 1: d_t log det b = 2 tr L + 2 n_d R f = {drift}, not 0 "
                "(let the layer thin: z = exp(s(t)) zeta with ds/dt = -n_d R f on a substrate)"
            )
        checks.append(("det(g_nat g^-1) = 1 kept under the contraction: 2 tr L + 2 n_d R f = 0",
                       "exact"))  # fmt: skip
    B_inv = adjugate_plain(B) / det_plain(B)
    K_b = sp.Integer(n) / B_inv.trace()
    gnat = F.T * adjugate_plain(B) * F / det_plain(B)
    _require(compare(K_r3(gnat, g_inv), K_b, method="numeric"), "(r3) K = n_d / tr(b^-1)", checks)
    eps_b = B.trace() - n
    _require(compare(strain_energy(geom.metric, G), eps_b, method="numeric"),
             "(e5) Eps = tr b - n_d", checks)  # fmt: skip
    return Relaxation(B=B, rate=compact, K=K_b, eps=eps_b)


def state_variables(scene: Scene, kin: Kinematics, rel: Relaxation, checks: list):
    """Step 4: the state variables' rates by the chain rule (det b = 1 closing a reduced
    set), and the held ones' rates set to 0 and solved for the SOLVED drive rates."""
    n = scene.n_d
    B = rel.B
    names, b_of, var_rates, reduced = _state_variables(scene, B, checks)
    to_state = {B[i, j]: b_of[i, j] for i, j in _b_components(n)}
    rates_state = var_rates(rel.rate)  # in the state variables
    eps = rel.eps.xreplace(to_state)
    if reduced:
        K_form = sp.Integer(n) / adjugate_plain(b_of).trace()
        _require(compare(K_form, rel.K.xreplace(to_state)), "K on det b = 1", checks)
    else:
        K_form = rel.K.xreplace(to_state)
    solved_rates: dict[str, sp.Expr] = {}
    if scene.held:
        P = scene.symbols()
        P_held = {v: P[par] for v, par in scene.held.items()}
        unknown = [v for v in scene.held if v not in names]
        if unknown:
            raise SceneDerivationError(
                f"scene {scene.name}: held {unknown} are not state variables"
            )
        eqs = [rates_state[names.index(v)] for v in scene.held]
        r_syms = list(kin.solved.values())
        M = sp.Matrix([[sp.diff(e, r) for r in r_syms] for e in eqs])
        rhs = sp.Matrix([-e.subs({r: 0 for r in r_syms}) for e in eqs])
        if any(sp.diff(e, r, 2) != 0 for e in eqs for r in r_syms) or det_plain(M) == 0:
            raise SceneDerivationError(
                f"scene {scene.name}: the held variables' rates are not linear and regular in "
                "the solved drive rates"
            )
        sol = adjugate_plain(M) * rhs / det_plain(M)
        on_held = {sp.Symbol(v, real=True): s for v, s in P_held.items()}
        solution = {r: sp.cancel(sol[k]) for k, r in enumerate(r_syms)}
        keep = [k for k, nm in enumerate(names) if nm not in scene.held]
        rates_state = [rates_state[k].subs(solution).xreplace(on_held) for k in keep]
        names = [names[k] for k in keep]
        b_of = b_of.xreplace(on_held)
        eps, K_form = eps.xreplace(on_held), K_form.xreplace(on_held)
        solved_rates = {str(r): e.xreplace(on_held) for r, e in solution.items()}
        checks.append((f"the drive rates {', '.join(solved_rates)} from d_t of the held "
                       f"{', '.join(scene.held)} = 0", "exact (linear coefficients)"))  # fmt: skip
    return StateVariables(names=tuple(names), b=b_of, rates=tuple(rates_state), reduced=reduced,
                          eps=eps, K=K_form, solved_rates=solved_rates)  # fmt: skip


def momentum(scene: Scene, kin: Kinematics, state: StateVariables, checks: list) -> Momentum:
    """Step 5 (column scenes): (d1) with P^ij of (d6), projected on the local basis and solved
    for the accelerations by their linear coefficients; components holding the pressure fix
    only the pressure; the result must be free of X' and of second derivatives."""
    if not scene.depends_on:
        return Momentum(accelerations=(), pressure_equations=0, state_functions={})
    t, zeta, moved, geom = T, kin.zeta, kin.moved, kin.geom
    n = scene.n_d
    f_t = sp.Symbol(DRIVE, real=True)
    state_f = {sp.Symbol(nm, real=True): sp.Function(nm)(zeta, t) for nm in state.names}
    b_f = state.b.xreplace(state_f)
    p = sp.Function("p")(zeta, t)
    G_f = kin.F_inv * b_f * kin.F_inv.T
    Pij = stress_d6(geom.inverse_metric, G_f, p, S=1)
    body = sp.Matrix(list(scene.canonical(c) for c in scene.body_force) or [0] * n) * f_t
    proj = project_on_basis(geom, momentum_residual(geom, Pij, body, rho=1))
    A = {X: sp.Symbol(f"_acc_{i}", real=True) for i, X in enumerate(moved)}
    rows = []
    pressure_eqs = 0
    for comp in proj:
        e = comp.subs({X.diff(t, 2): A[X] for X in moved}).doit()
        p_atoms = [a for a in e.atoms(sp.Derivative) if a.has(p)] + [p]
        if any(_depends(e, a) for a in p_atoms):
            pressure_eqs += 1
            continue
        e = e.subs({a: 0 for a in p_atoms})
        rows.append(e)
    if len(rows) < len(moved):
        raise SceneDerivationError(
            f"scene {scene.name}: the momentum equation leaves {len(rows)} pressure-free "
            f"component(s) for {len(moved)} velocity field(s)"
        )
    accs = list(A.values())
    chosen: list[int] = []  # the first components that determine the accelerations
    for k in range(len(rows)):
        trial = [*chosen, k]
        coeffs = sp.Matrix([[rows[i].diff(a) for a in accs] for i in trial])
        if coeffs.rank(simplify=True) == len(trial):
            chosen = trial
        if len(chosen) == len(accs):
            break
    if len(chosen) < len(accs):
        raise SceneDerivationError(
            f"scene {scene.name}: the momentum equation does not determine the "
            f"accelerations of {', '.join(moved.values())}"
        )
    M = sp.Matrix([[rows[i].diff(a) for a in accs] for i in chosen])
    rhs = sp.Matrix([-rows[i].subs({a: 0 for a in accs}) for i in chosen])
    sol = adjugate_plain(M) * rhs / det_plain(M)
    accel = []
    for k, X in enumerate(moved):
        a = sol[k].subs(kin.rates_of)
        a = _independent_of(a, _jets_of(a, moved), f"d_t {moved[X]} from (d1)", checks, scene.name)
        accel.append(sp.expand(sp.cancel(a)))
    return Momentum(accelerations=tuple(accel), pressure_equations=pressure_eqs,
                    state_functions=state_f)  # fmt: skip


def plain_rates(scene: Scene, kin: Kinematics, state: StateVariables, mom: Momentum):
    """(rates, the map from fields as functions to plain symbols): the state variables' and
    the velocities' rates in plain symbols, a field ``f`` and its d/dzeta ``d_f``; nothing
    else of the fields may remain."""
    t, zeta, moved = T, kin.zeta, kin.moved
    plain_f = {}
    if scene.depends_on:
        for nm in [*state.names, *(moved[X] for X in moved)]:
            fn = mom.state_functions.get(sp.Symbol(nm, real=True)) or sp.Function(nm)(zeta, t)
            plain_f[fn.diff(zeta)] = sp.Symbol(f"d_{nm}", real=True)
            plain_f[fn] = sp.Symbol(nm, real=True)
    for X, U in kin.velocities.items():
        plain_f[U.diff(zeta)] = sp.Symbol(f"d_{moved[X]}", real=True)
        plain_f[U] = sp.Symbol(moved[X], real=True)
    order = sorted(plain_f, key=lambda a: -sp.count_ops(a))
    rates = []
    for e in [*state.rates, *mom.accelerations]:
        for a in order:
            e = e.subs(a, plain_f[a])
        rates.append(e)
    for e in rates:
        leftover = e.atoms(sp.Derivative) | e.atoms(AppliedUndef)
        if leftover:
            raise SceneDerivationError(
                f"scene {scene.name}: the rates keep {leftover} (only fields and their first "
                "d/dzeta may remain)"
            )
    return rates, plain_f


def _depends(expr: sp.Expr, atom) -> bool:
    """Whether ``expr`` depends on ``atom`` (a derivative or function): numerically."""
    if not expr.has(atom):
        return False
    jets = jet_symbols([expr, atom])
    e = expr.xreplace(jets)
    s = jets.get(atom, atom)
    d = sp.diff(e, s)
    syms = sorted(d.free_symbols | e.free_symbols, key=sp.default_sort_key)
    rng = random.Random(9)
    return any(abs(complex(d.evalf(30, subs=random_point(syms, rng)))) > 1e-18 for _ in range(3))


def _check_family(scene: Scene, kin: Kinematics, rel: Relaxation, checks: list) -> None:
    """Step 3 of the module docstring for a :class:`NaturalMetricFamily`: validated against
    the labels, its (d7) rates, and their chain rule checked against the left-tensor rate."""
    from natmetric.symbolic.reduction import reduce_relaxation

    geom, F, Fdot = kin.geom, kin.F, kin.Fdot
    compact, K_b, B = rel.rate, rel.K, rel.B

    fam = scene.state
    params = tuple(fam.params)
    n = scene.n_d
    full = len(params) == n * (n + 1) // 2
    nat = NaturalMetric.from_matrix(sp.Matrix(fam.matrix), params, f"{scene.name} family",
                                    geometry=geom, unit_det=not full,
                                    positive=False)  # fmt: skip
    checks.append(("the family: symmetric" + ("" if full else ", det(g_nat g^-1) = 1")
                   + " (positive definite where used: the initial state, every sample)",
                   "checked"))  # fmt: skip
    g_inv = geom.inverse_metric
    red = reduce_relaxation(nat, g_inv, NU, K)
    K_fam = K_r3(nat.matrix, g_inv)
    if red.dropped is not None:
        _require(compare(red.residual.subs(K, K_fam), 0, method="numeric"),
                 "the unused component of (d7) holds with K from (r3)", checks)  # fmt: skip
    rates = {p: red.rates[p].subs(K, K_fam) for p in params}
    b_fam = F * nat.inverse * F.T
    chain = sp.Matrix(b_fam.shape[0], b_fam.shape[1], lambda i, j: sp.Add(
        *[b_fam[i, j].diff(p) * rates[p] for p in params]))  # fmt: skip
    chain += Fdot * nat.inverse * F.T + F * nat.inverse * Fdot.T
    on_b = {B[i, j]: b_fam[i, j] for i, j in _b_components(B.shape[0])}
    target = compact.xreplace(on_b).subs(K, K_b.xreplace(on_b))
    _require(
        compare(chain, target, method="numeric"),
        "the chain rule through the family's (d7) rates is the left-tensor rate",
        checks,
    )


def _jets_of(expr: sp.Expr, moved) -> list:
    """The map functions moved by momentum in ``expr`` and their derivatives."""
    found = {d for d in expr.atoms(sp.Derivative) if d.expr in moved}
    found |= {f for f in expr.atoms(AppliedUndef) if f in moved}
    return sorted(found, key=sp.default_sort_key)


def _solve_condition(scene, side: int, expr: sp.Expr, fields, solve_for: str, what: str):
    """(side, field, value expression): ``expr`` = 0 solved for one field, linearly."""
    syms = [sp.Symbol(f, real=True) for f in fields]
    order = [sp.Symbol(solve_for, real=True)] if solve_for else syms
    if solve_for and solve_for not in fields:
        raise SceneDerivationError(
            f"scene {scene.name}: {what}: solve_for {solve_for!r}; fields: {', '.join(fields)}"
        )
    linear = []
    for f in order:
        if not expr.has(f):
            continue
        coef = sp.cancel(sp.diff(expr, f))
        if not coef.has(f) and coef != 0:
            linear.append((not coef.is_number, f, coef))  # constant coefficients first
    if linear:
        _, f, coef = min(linear, key=lambda c: c[0])
        return side, str(f), sp.cancel(-expr.subs(f, 0) / coef)
    raise SceneDerivationError(
        f"scene {scene.name}: {what}: {expr} = 0 is linear in no field (solve_for one)"
    )


def _boundary(scene: Scene, steps: Steps, fields: tuple[str, ...], checks: list):
    """Step 6 of the module docstring: (side, field, value expression) for each condition,
    from the derivation's ``steps`` (the map, b in the state variables, the fields as
    functions and the map from those functions to plain symbols)."""
    kin = steps.kinematics
    geom, F_inv, moved, plain_f = kin.geom, kin.F_inv, kin.moved, steps.plain
    b_of, state_f, B = steps.state.b, steps.momentum.state_functions, steps.relaxation.B
    out: list[tuple[int, str, sp.Expr]] = []
    known = {"b": b_of, **{f: sp.Symbol(f, real=True) for f in fields}}
    for bc in scene.boundary:
        side = {"bottom": 0, "top": 1}.get(bc.at)
        if side is None:
            raise SceneDerivationError(f"scene {scene.name}: a boundary is 'bottom' or 'top'")
        if isinstance(bc, FieldValue):
            if bc.field not in fields:
                raise SceneDerivationError(
                    f"scene {scene.name}: boundary field {bc.field!r}; fields: {', '.join(fields)}"
                )
            out.append((side, bc.field, sp.Float(bc.value)))
            continue
        if isinstance(bc, Condition):
            expr = scene.formula(bc.expr, known, f"boundary condition at the {bc.at}")
            # a condition written in b's symbols is read in the state variables
            expr = expr.xreplace({B[i, j]: b_of[i, j] for i, j in _b_components(scene.n_d)})
            out.append(_solve_condition(scene, side, expr, fields, bc.solve_for,
                                        f"the condition at the {bc.at}"))  # fmt: skip
            checks.append((f"at the {bc.at}: {out[-1][1]} = {out[-1][2]}", "solved (linear)"))
            continue
        if not isinstance(bc, FreeSurface):
            raise SceneDerivationError(f"scene {scene.name}: unknown boundary condition {bc!r}")
        zeta, t = scene.depends_on[0], T
        H = sp.Symbol(scene.depth, real=True)
        p = sp.Function("p")(zeta, t)
        G_f = F_inv * b_of.xreplace(state_f) * F_inv.T
        Pij = stress_d6(geom.inverse_metric, G_f, p, S=1)
        surface = zeta - H if side == 1 else zeta
        comps = project_on_basis(geom, free_surface_residual(geom, Pij, surface))
        for comp in comps:
            comp = sp.expand(comp)
            if _depends(comp, p):
                continue  # fixes the pressure at the surface
            comp = comp.subs(p, 0)
            x_jets = _jets_of(comp, moved)
            comp = _independent_of(comp, x_jets, "the free-surface condition (BC.TensorP)",
                                   checks, scene.name)  # fmt: skip
            for a in sorted(plain_f, key=lambda a: -sp.count_ops(a)):
                comp = comp.subs(a, plain_f[a])
            comp = sp.cancel(comp)
            if comp == 0:
                continue
            out.append(_solve_condition(scene, side, comp, fields, "",
                                        "the free-surface condition (BC.TensorP)"))  # fmt: skip
            checks.append((f"(BC.TensorP) at the {bc.at}: {out[-1][1]} = {out[-1][2]}",
                           "derived"))  # fmt: skip
    for side in (0, 1):
        at_side = [f for s, f, _ in out if s == side]
        if scene.depends_on and not at_side:
            raise SceneDerivationError(
                f"scene {scene.name}: the column needs a boundary condition at the "
                f"{('bottom', 'top')[side]}"
            )
        if len(set(at_side)) != len(at_side):
            raise SceneDerivationError(
                f"scene {scene.name}: two conditions fix the same field at the "
                f"{('bottom', 'top')[side]}"
            )
    return tuple(out)


def _initial(scene: Scene, names, b_of: sp.Matrix, velocities) -> tuple[float, ...]:
    """Rest (b = 1, velocities 0) unless the scene says otherwise."""
    B = left_tensor(scene.n_d)
    rest = {}
    decl = dict(scene.state.variables)
    for nm in names:
        if decl:
            f = scene.formula(decl[nm], {"b": B}, f"state variable {nm}")
            rest[nm] = float(f.xreplace({B[i, j]: int(i == j) for i in range(scene.n_d)
                                         for j in range(scene.n_d)}))  # fmt: skip
        else:
            rest[nm] = 1.0 if nm[1] == nm[2] else 0.0
    rest.update({v: 0.0 for v in velocities})
    unknown = set(scene.initial) - set(rest)
    if unknown:
        raise SceneDerivationError(f"scene {scene.name}: initial values for unknown {unknown}")
    rest.update({k: float(v) for k, v in scene.initial.items()})
    at_start = b_of.xreplace({sp.Symbol(k, real=True): v for k, v in rest.items()})
    symbols = scene.symbols()
    at_start = at_start.xreplace({symbols[n]: p.default for n, p in scene.params.items()})
    minors = [complex(sp.Matrix(at_start)[:k, :k].det()) for k in range(1, scene.n_d + 1)]
    if not all(abs(m.imag) < 1e-12 and m.real > 0 for m in minors):
        raise SceneDerivationError(
            f"scene {scene.name}: the initial state is not a natural metric: b = "
            f"{sp.sstr(at_start)} is not positive definite (its leading minors "
            f"{', '.join(f'{m.real:.3g}' for m in minors)})"
        )
    return tuple(rest[k] for k in [*names, *velocities])
