"""A scene, declared: everything natmetric needs to derive, generate and integrate it.

A :class:`Scene` holds what a scene *is* and nothing else: the labels and the
map r(xi, t) with its unknown functions, which labels the fields depend on,
the state (the natural left tensor b = F g_nat^-1 F^T by default, or a
natural-metric family), the plasticity law nu(Eps), the forcing (imposed
rates of map functions, a body force) with its schedule, named parameters
with defaults, units and ranges, boundary conditions, the initial state and
the observables.  :mod:`natmetric.declaration.law` derives the law for it,
:mod:`natmetric.codegen.build` generates and caches its kernel and
:mod:`natmetric.studies.run` integrates it.

Units are those of section IV D of the paper: stress S, time tau0 = eta_p/S,
length l0 = eta_p/sqrt(rho S) (so S = rho = eta_p = 1 in every formula).
Formulas are sympy expressions; a formula given as a string is read by
:func:`natmetric.symbolic.safe_input.parse_expression`, which evaluates nothing.
"""

from __future__ import annotations

import hashlib
import keyword
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import sympy as sp

from natmetric.errors import NatmetricInputError
from natmetric.params import MODEL_UNITS, Param
from natmetric.symbolic.constitutive import Bingham
from natmetric.symbolic.geometry import CARTESIAN_NAMES, T
from natmetric.symbolic.safe_input import parse_expression, reject_strings

#: The time symbol of every scene.
time = T
#: A drive whose rate is solved so that the scene's ``held`` state variables stay fixed.
SOLVED = sp.Symbol("SOLVED")
#: A name that may reach generated source: ASCII letters, digits and underscores.
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
#: Names the generated modules use themselves (modules, arguments, auxiliaries, the
#: formula namespace's b and t): a declared name must not shadow them.
RESERVED = frozenset({"math", "numpy", "np", "functools", "njit", "K", "eps", "nu",
                      "tr_adj_b", "det_b", "drive_factor", "b", "t", "q", "p", "dq", "out"})


def check_name(name, what: str, *, keywords: bool = False, reserved: bool = True) -> str:
    """``name`` if it is a Python identifier (ASCII), not a keyword (unless ``keywords``:
    a parameter named ``yield`` gets the symbol ``yield_``), not reserved and not
    starting with an underscore; else an error naming it.  Every name that reaches
    generated source passes here at declaration time (``reserved=False``: a name that
    only the derivation uses, such as a label)."""
    ok = isinstance(name, str) and IDENTIFIER.fullmatch(name) is not None
    if ok and keyword.iskeyword(name) and not keywords:
        ok = False
    if not ok or name.startswith("_") or (reserved and name in RESERVED):
        shown = name if isinstance(name, str) else type(name).__name__
        raise NatmetricInputError(
            f"{what}: {shown!r} is not a usable name (letters, digits and underscores, not "
            "starting with a digit or an underscore, not a Python keyword, not one of "
            f"{', '.join(sorted(RESERVED))})"
        )
    return name


def _expressions(value) -> list[sp.Basic]:
    """The sympy expressions in ``value`` (an expression, a matrix, a list or tuple)."""
    if isinstance(value, sp.MatrixBase):
        return list(value)
    if isinstance(value, sp.Basic):
        return [value]
    if isinstance(value, list | tuple):
        return [e for v in value for e in _expressions(v)]
    return []


def check_symbols(value, allowed, what: str) -> None:
    """Every symbol of the expressions in ``value`` is named in ``allowed`` and every
    function is sympy's own or named as an identifier; else an error naming the
    first undeclared one (a symbol's name is printed as it is into generated code)."""
    from sympy.core.function import AppliedUndef

    for expr in _expressions(value):
        for sym in sorted(expr.free_symbols, key=str):
            if not isinstance(sym, sp.Symbol) or sym.name not in allowed:
                raise NatmetricInputError(
                    f"{what}: the symbol {str(sym)!r} is not declared (known: "
                    f"{', '.join(sorted(allowed))})"
                )
        for f in expr.atoms(AppliedUndef):
            check_name(f.func.__name__, f"{what}: a function")

def left_tensor(n_d: int) -> sp.Matrix:
    """The symmetric matrix of symbols b_ij (Cartesian names: bxx, bxz, bzz in 2-D)."""
    names = CARTESIAN_NAMES[n_d]
    return sp.Matrix(
        n_d, n_d, lambda i, j: sp.Symbol(f"b{names[min(i, j)]}{names[max(i, j)]}", real=True)
    )


@dataclass(frozen=True)
class LeftTensor:
    """State: the natural left tensor b = F g_nat^-1 F^T, bounded where shears are not.

    ``variables`` optionally names the integrated state variables as functions
    of b (formulas in ``b[i, j]``, e.g. ``{"alpha": "-log(b[1, 1])", "sigma":
    "b[0, 1]"}``): n_d (n_d + 1)/2 of them (a change of variables), or one
    fewer, with the remaining component of b fixed by det b = 1 (the reduced
    det-1 state of the paper's 2-D (alpha, sigma~)).  Default: the independent
    components of b.
    """

    variables: Mapping[str, sp.Expr | str] = field(default_factory=dict)


@dataclass(frozen=True)
class NaturalMetricFamily(LeftTensor):
    """State given by a parametrized natural metric g^nat_ij(params), any size.

    The family is validated against the scene's labels (symmetric, and
    det(g_nat g^-1) = 1 for a det-1 family; positive definite where it is used:
    the initial state, and every sample of a run), its parameter rates are
    derived from (d7) with K from (r3), and the chain rule through them must give
    the left-tensor rates with every unbounded quantity (such as X') dropping out; the kernel then
    integrates ``variables`` (as for :class:`LeftTensor`).  ``params`` may be
    n_d (n_d + 1)/2 - 1 (a det-1 family) or n_d (n_d + 1)/2 (a full family).
    """

    matrix: sp.MatrixBase = field(default_factory=lambda: sp.zeros(0, 0))
    params: tuple[sp.Symbol, ...] = ()


@dataclass(frozen=True)
class Law:
    """Any plasticity law: ``nu(eps, params)`` returns nu(Eps) in 1/tau0 as a sympy
    expression of the strain energy Eps and the scene's parameter symbols."""

    nu_of: Callable[[sp.Expr, Mapping[str, sp.Symbol]], sp.Expr]

    def nu(self, eps: sp.Expr, p: Mapping[str, sp.Symbol]) -> sp.Expr:
        return sp.sympify(self.nu_of(eps, p))

    def code(self, eps: sp.Symbol, p: Mapping[str, sp.Symbol]) -> sp.Expr:
        return self.nu(eps, p)


@dataclass(frozen=True)
class Schedule:
    """The factor f(t) on the forcing (imposed rates and body force).

    ``kind``: "always" (f = 1), "step" (f = 1 for t < off, 0 after: a switch-off),
    "sine" (f = sin(omega t) for t < off) or "formula" (f = ``formula`` for
    t < off: an expression in :data:`time` and the parameters, e.g.
    ``"1 - exp(-t/t_ramp)"``); ``off`` and ``omega`` name parameters (``off``
    empty: never switched off).
    """

    kind: str = "always"
    off: str = ""
    omega: str = ""
    formula: sp.Expr | str = ""

    def __post_init__(self) -> None:
        if self.kind not in ("always", "step", "sine", "formula"):
            raise NatmetricInputError(
                f"schedule kind must be 'always', 'step', 'sine' or 'formula', got {self.kind!r}"
            )
        if self.kind == "sine" and not self.omega:
            raise NatmetricInputError("a sine schedule needs omega (a parameter name)")
        if (self.kind == "formula") != (self.formula != ""):
            raise NatmetricInputError("a formula schedule needs its formula (and only it has one)")


@dataclass(frozen=True)
class FieldValue:
    """Boundary condition: field (a state variable or velocity) = value at ``at``
    ("bottom": zeta = 0, "top": zeta = H)."""

    field: str
    value: float = 0.0
    at: str = "bottom"


@dataclass(frozen=True)
class Condition:
    """Boundary condition: ``expr`` = 0 at ``at`` ("bottom" or "top"), a formula in the
    fields, b[i, j] and the parameters; it is solved for ``solve_for`` (default: the
    first field, in field order, in which it is linear with a constant coefficient,
    else with any nonzero one), for example a Navier slip
    ``Condition("U - slip*sigma", at="bottom")``."""

    expr: sp.Expr | str
    at: str = "bottom"
    solve_for: str = ""


@dataclass(frozen=True)
class FreeSurface:
    """Boundary condition (BC.TensorP): P^ij n_j = 0 on the surface at ``at``; natmetric
    derives the conditions on the fields (for the slope: sigma_xz = 0)."""

    at: str = "top"


@dataclass(frozen=True)
class Symmetry:
    """Boundary condition of a 2-D label scene: the line xi = 0 (``at="left"``) is a mirror,
    the declared body being one half of a symmetric one (U = 0 there, the other half the
    image of this one)."""

    at: str = "left"


@dataclass(frozen=True)
class Periodic:
    """Boundary condition of a 2-D label scene: periodic in the first label xi, with the
    period given by the scene's ``width``."""


@dataclass(frozen=True)
class Scene:
    """A declared scene (see the module docstring); every formula is a sympy expression.

    Parameters
    ----------
    name:
        A short identifier (letters, digits, underscores).
    labels:
        The label symbols xi^i, one per dimension (1 to 3).
    map:
        r(xi, t), Cartesian components; may hold undefined functions of the labels
        and :data:`time`.
    params:
        Named :class:`Param` (nondimensional, section IV D).  A symbol in a formula
        whose name is a parameter's is that parameter.
    depends_on:
        The labels the fields depend on: () for a homogeneous scene (integrated
        with RK4), (zeta,) for a column in zeta (Richtmyer), (xi, zeta) for a 2-D
        label space (the material point method, natmetric.declaration.plane).
    drive:
        Imposed rates of map functions, {function: rate}: d f/dt = rate (times the
        schedule factor); a rate :data:`SOLVED` is the unknown that keeps the ``held``
        state variables fixed (an imposed stress instead of an imposed rate).
    held:
        {state variable: parameter}: the variable held at the parameter's value, its
        rate equation solved for the SOLVED drive rates (named d<function>_dt, usable
        in observables); held variables are parameters, not fields.
    contraction:
        The parameter giving the rate R (1/tau0) at which the natural metric contracts
        isotropically, d_t g^nat_ij = -2 R f(t) g^nat_ij besides (d7) (drying: the
        paste shrinks, section V A); f(t) is the schedule's factor.  The map must keep
        det(g_nat g^-1) = 1 under it (the layer thins): 2 tr L + 2 n_d R f = 0 is
        checked.  Empty: no contraction.
    velocities:
        For each map function moved by the momentum equation, the name of its
        velocity field: {X(zeta, t): "U"}.
    body_force:
        Cartesian body force per unit volume rho G (scaled by the schedule).
    state:
        :class:`LeftTensor` (default) or :class:`NaturalMetricFamily`.
    plasticity:
        :class:`Bingham` (default, (*3)) or :class:`Law`.
    schedule:
        :class:`Schedule` of the forcing.
    depth:
        The parameter giving the column height H / l0 (column and 2-D scenes: the
        label rectangle is 0 <= zeta <= H).
    width:
        The parameter giving the label rectangle's width, 0 <= xi <= L (2-D scenes; the
        period of a periodic one).
    boundary:
        :class:`FieldValue`, :class:`Condition` and :class:`FreeSurface` conditions
        (column scenes: each is solved for one field at its boundary node); a 2-D
        scene's at ``"bottom"``, ``"top"``, ``"left"`` or ``"right"``, with
        :class:`Symmetry` and :class:`Periodic`.
    initial:
        State-variable values at t = 0 (default: rest, b = 1, velocities 0).
    observables:
        {name: formula} in the state variables, b[i, j], the velocities and the
        parameters.
    units:
        {observable: its model unit}, one of natmetric.params.MODEL_UNITS (``"S"``
        for a stress, ``"1/tau0"`` for a rate, ...): what a saved run's metadata says
        and what gives the observable its SI form when a material is given.  An
        observable not named here is a pure number (``"1"``); velocities are l0/tau0
        and solved drive rates 1/tau0 without being named.
    """

    name: str
    labels: tuple[sp.Symbol, ...]
    map: tuple[sp.Expr, ...]
    params: Mapping[str, Param]
    depends_on: tuple[sp.Symbol, ...] = ()
    drive: Mapping[sp.Expr, sp.Expr] = field(default_factory=dict)
    velocities: Mapping[sp.Expr, str] = field(default_factory=dict)
    body_force: tuple[sp.Expr, ...] = ()
    state: LeftTensor = field(default_factory=LeftTensor)
    plasticity: Bingham | Law = field(default_factory=Bingham)
    schedule: Schedule = field(default_factory=Schedule)
    depth: str = ""
    boundary: tuple[FieldValue | Condition | FreeSurface, ...] = ()
    initial: Mapping[str, float] = field(default_factory=dict)
    observables: Mapping[str, sp.Expr | str] = field(default_factory=dict)
    held: Mapping[str, str] = field(default_factory=dict)
    doc: str = ""
    contraction: str = ""
    units: Mapping[str, str] = field(default_factory=dict)
    width: str = ""

    def __post_init__(self) -> None:
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", self.name or ""):
            raise NatmetricInputError(f"scene name must be an identifier, got {self.name!r}")
        reject_strings(list(self.labels), f"scene {self.name}: labels")
        reject_strings(list(self.map), f"scene {self.name}: map")
        reject_strings(list(self.body_force), f"scene {self.name}: body_force")
        reject_strings(list(self.drive.values()), f"scene {self.name}: drive")
        if not 1 <= len(self.labels) <= 3 or len(self.map) != len(self.labels):
            raise NatmetricInputError(
                f"scene {self.name}: give 1 to 3 labels and one map component per label, got "
                f"{len(self.labels)} labels and {len(self.map)} components"
            )
        for p in self.params.values():
            if not isinstance(p, Param):
                raise NatmetricInputError(f"scene {self.name}: params must be Param objects")
        extra = set(self.depends_on) - set(self.labels)
        if extra:
            raise NatmetricInputError(f"scene {self.name}: depends_on {extra} are not labels")
        if len(self.depends_on) > 1 and (len(self.depends_on) > 2 or self.n_d != 2):
            raise NatmetricInputError(
                f"scene {self.name}: fields of {len(self.depends_on)} labels in {self.n_d} "
                "dimensions are not integrated yet (homogeneous, one column label, or both "
                "labels of a 2-D scene)"
            )
        if self.depends_on and self.depth not in self.params:
            raise NatmetricInputError(
                f"scene {self.name}: a column scene names its height parameter (depth=...)"
            )
        if len(self.depends_on) == 2 and self.width not in self.params:
            raise NatmetricInputError(
                f"scene {self.name}: a 2-D scene names its width parameter (width=...)"
            )
        solved = sum(1 for v in self.drive.values() if v is SOLVED)
        if solved != len(self.held):
            raise NatmetricInputError(
                f"scene {self.name}: {solved} SOLVED drive rate(s) for {len(self.held)} held "
                "state variable(s): give one held variable per solved rate"
            )
        for var, par in self.held.items():
            if par not in self.params:
                raise NatmetricInputError(f"scene {self.name}: held {var} names unknown {par!r}")
        for name in (self.schedule.off, self.schedule.omega):
            if name and name not in self.params:
                raise NatmetricInputError(f"scene {self.name}: schedule names unknown {name!r}")
        if isinstance(self.plasticity, Bingham) and self.plasticity.yield_ not in self.params:
            raise NatmetricInputError(
                f"scene {self.name}: Bingham plasticity (*3) reads the yield stress from the "
                f"parameter {self.plasticity.yield_!r}, which is not declared: add it to params "
                "or give Bingham(yield_=NAME)"
            )
        if self.contraction and self.contraction not in self.params:
            raise NatmetricInputError(
                f"scene {self.name}: contraction names unknown parameter {self.contraction!r}"
            )
        self._check_names()

    def _check_names(self) -> None:
        """Every name is an identifier and every symbol a declared one (see check_name):
        generated source is assembled only from checked names."""
        from sympy.core.function import AppliedUndef

        where = f"scene {self.name}"
        for n in self.params:
            check_name(n, f"{where}: parameter", keywords=True)
        syms = [s.name for s in self.symbols().values()]
        if len(set(syms)) != len(syms):
            raise NatmetricInputError(f"{where}: two parameters have the same symbol {syms}")
        params = {*self.params, *syms}
        labels = {check_name(str(x), f"{where}: label", reserved=False) for x in self.labels}
        for x in self.labels:
            if not isinstance(x, sp.Symbol):
                raise NatmetricInputError(f"{where}: a label must be a sympy Symbol, got {x!r}")
        family = tuple(getattr(self.state, "params", ()))
        for x in family:
            check_name(str(x), f"{where}: a parameter of the natural-metric family",
                       reserved=False)  # fmt: skip
        base = labels | params | {time.name} | {str(x) for x in family}
        check_symbols(list(self.map), base, f"{where}: map")
        check_symbols(list(self.body_force), base, f"{where}: body_force")
        check_symbols([v for v in self.drive.values() if v is not SOLVED], base,
                      f"{where}: drive")  # fmt: skip
        if isinstance(self.state, NaturalMetricFamily):
            check_symbols(self.state.matrix, base, f"{where}: the natural-metric family")
        for f in self.drive:
            heads = sp.sympify(f).atoms(AppliedUndef)
            for h in heads:
                check_name(h.func.__name__, f"{where}: a driven function")
        solved = set(self.solved_rates())
        b_names = {str(c) for c in left_tensor(self.n_d)}
        variables = set(self.state.variables) or b_names
        for v in self.state.variables:
            check_name(v, f"{where}: state variable")
        velocities = set()
        for f, v in self.velocities.items():
            velocities.add(check_name(v, f"{where}: velocity of {f}"))
        for v in self.held:
            check_name(v, f"{where}: held variable")
        for k in self.observables:
            check_name(k, f"{where}: observable")
        for k in self.initial:
            check_name(k, f"{where}: initial value")
        fields = variables | velocities | b_names | params | solved
        for k, u in self.units.items():
            if k not in self.observables:
                raise NatmetricInputError(
                    f"{where}: units names {k!r}, which is not an observable; "
                    f"observables: {', '.join(self.observables) or 'none'}")
            if u not in MODEL_UNITS:
                raise NatmetricInputError(
                    f"{where}: units of {k} must be one of {', '.join(MODEL_UNITS)}, got {u!r}")
        for k, v in self.observables.items():
            check_symbols(v, fields, f"{where}: observable {k}")
        for bc in self.boundary:
            if isinstance(bc, FieldValue):
                check_name(bc.field, f"{where}: boundary field")
            elif isinstance(bc, Condition):
                normal = {f"d_{v}" for v in velocities} if len(self.depends_on) == 2 else set()
                check_symbols(bc.expr, fields | normal, f"{where}: boundary condition")
                if bc.solve_for:
                    check_name(bc.solve_for, f"{where}: boundary condition's solve_for")
        if self.schedule.kind == "formula":
            check_symbols(self.schedule.formula, params | {time.name}, f"{where}: schedule")
        if isinstance(self.plasticity, Law):
            eps = sp.Symbol("eps", positive=True)
            check_symbols(self.plasticity.nu(eps, self.symbols()), params | {"eps"},
                          f"{where}: the plasticity law")  # fmt: skip

    def solved_rates(self) -> tuple[str, ...]:
        """The names of the SOLVED drive rates, d<function>_dt, usable in observables."""
        from sympy.core.function import AppliedUndef

        return tuple(f"d{h.func.__name__}_dt" for f, v in self.drive.items() if v is SOLVED
                     for h in sp.sympify(f).atoms(AppliedUndef))  # fmt: skip

    def model_units(self) -> dict[str, str]:
        """The model unit of each of the scene's own names that is not a pure number:
        the declared ``units`` of observables, l0/tau0 for the velocities and 1/tau0 for
        the solved drive rates (:meth:`solved_rates`)."""
        out = dict.fromkeys(self.velocities.values(), "l0/tau0")
        out.update(dict.fromkeys(self.solved_rates(), "1/tau0"))
        out.update({k: u for k, u in self.units.items() if u != "1"})
        return out

    @property
    def n_d(self) -> int:
        return len(self.labels)

    def symbols(self) -> dict[str, sp.Symbol]:
        """The parameter symbols by name (real); a name that is a Python keyword gets
        a trailing underscore in its symbol (``yield`` -> ``yield_``), as generated
        code uses the symbols as argument names."""
        return {n: sp.Symbol(f"{n}_" if keyword.iskeyword(n) else n, real=True)
                for n in self.params}  # fmt: skip

    def canonical(self, expr):
        """``expr`` with every symbol named like a parameter replaced by its symbol."""
        syms = self.symbols()
        by_name = {**{s.name: s for s in syms.values()}, **syms}
        expr = sp.sympify(expr)
        return expr.xreplace({s: by_name[s.name] for s in expr.free_symbols if s.name in by_name})

    def formula(self, text: sp.Expr | str, names: Mapping[str, object], what: str) -> sp.Expr:
        """A formula given as sympy or as a string (parsed safely) in ``names``."""
        if isinstance(text, str):
            return parse_expression(text, {**self.symbols(), **names}, f"{self.name}: {what}")
        return self.canonical(text)

    def values(self, overrides: Mapping[str, float] | None = None) -> dict[str, float]:
        """Parameter values: defaults updated by ``overrides``, each checked by range."""
        overrides = dict(overrides or {})
        unknown = sorted(set(overrides) - set(self.params))
        if unknown:
            raise NatmetricInputError(
                f"scene {self.name}: unknown parameter(s) {', '.join(unknown)}; "
                f"valid: {', '.join(self.params)}"
            )
        vals = {n: p.default for n, p in self.params.items()} | overrides
        return {n: self.params[n].check(n, v) for n, v in vals.items()}

    def digest(self) -> str:
        """sha256 of the declaration (every expression by srepr, every value by repr)."""
        h = hashlib.sha256()

        def put(x) -> None:
            if isinstance(x, sp.Basic | sp.MatrixBase):
                h.update(sp.srepr(x).encode())
            elif isinstance(x, Mapping):
                for k in sorted(x, key=str):
                    put(k)
                    put(x[k])
            elif isinstance(x, list | tuple):
                for v in x:
                    put(v)
            elif callable(x):
                h.update(getattr(x, "__qualname__", repr(x)).encode())
            else:
                h.update(repr(x).encode())
            h.update(b"|")

        for name in self.__dataclass_fields__:
            if name == "width" and not self.width:  # the digests of scenes without one
                continue
            h.update(name.encode())
            put(getattr(self, name))
        law = self.plasticity
        if isinstance(law, Law):  # the law's value, not its function's name
            eps = sp.Symbol("eps", positive=True)
            put(law.nu(eps, self.symbols()))
        return h.hexdigest()
