"""What code generation needs from a scene: plain-symbol expressions for the rates.

A :class:`KernelSpec` holds, for one scene, the field names, the parameters of
the generated kernel (nondimensional, section IV D), auxiliary quantities
computed once per point (e.g. Eps and nu) and the rate of each field, all as
sympy expressions in plain symbols: the fields, their first derivatives along
the depth coordinate ``d_<field>``, the auxiliaries and the parameters.  Each
expression is the derived one after rewrites that are checked equal to it
(:func:`checked_rewrite`), never a retyped formula.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field

import sympy as sp

from natmetric.symbolic.algebra import compare


@dataclass(frozen=True)
class KernelSpec:
    """Plain-symbol rate expressions of a reduced system, ready to print as code."""

    name: str
    fields: tuple[str, ...]
    params: tuple[str, ...]
    aux: tuple[tuple[str, sp.Expr], ...]
    rates: tuple[sp.Expr, ...]
    doc: str = ""
    notes: tuple[str, ...] = field(default=())
    #: energy densities (name, expression in fields/aux/params, "rate" or "state"):
    #: "rate" densities are integrated over depth and time, "state" over depth.
    budget: tuple[tuple[str, sp.Expr, str], ...] = ()
    #: where the spec is built, for the generated header (natmetric.codegen.committed sets
    #: it to the builder's qualified name)
    source: str = ""
    #: the field values at rest (the initial state); empty: all zero
    initial: tuple[float, ...] = ()
    #: closed forms the scene reports beside its runs, printed as plain-math functions
    #: so that a run loads no sympy: (name, argument names, expression, docstring)
    closed_forms: tuple[tuple[str, tuple[str, ...], sp.Expr, str], ...] = ()
    #: observables (name, expression in the fields and parameters), printed as
    #: ``observables_numpy(fields..., params...)``
    observables: tuple[tuple[str, sp.Expr], ...] = ()
    #: column scenes: (side, field, value expression in the fields and parameters): the
    #: field held at the bottom node (side 0) or the top node (side 1), printed as
    #: ``apply_boundary(q, side, p)``
    boundary: tuple[tuple[int, str, sp.Expr], ...] = ()
    #: the scene's own forcing factor f(t): an expression in the symbol t and the
    #: symbols ``schedule_args`` (read from the schedule's parameters s[2], s[3], ...)
    schedule_formula: sp.Expr | None = None
    schedule_args: tuple[str, ...] = ()
    #: the natural left tensor b in the fields and parameters, its independent components
    #: (b_xx, b_yy, ..., then b_xy, ...), printed as ``left_tensor_numpy(fields...,
    #: params...)``: a run checks that every state it visits is positive definite
    left_tensor: tuple[sp.Expr, ...] = ()
    #: the integrator: "" (RK4 or Richtmyer, by whether the rates hold gradients) or
    #: "mpm" (a 2-D label scene: the material point method, natmetric.numerics.mpm)
    scheme: str = ""
    #: "mpm": the deviatoric stress (s_xx, s_xz, s_zz) and the stored energy in the
    #: fields, the body force (G_x, G_z) in the parameters, the wall conditions
    #: (component, kind, a, c, e) in the parameters (natmetric.declaration.plane.Wall),
    #: and whether xi = 0 is a mirror / xi is periodic
    stress: tuple[sp.Expr, ...] = ()
    energy: sp.Expr | None = None
    body: tuple[sp.Expr, ...] = ()
    walls: tuple[tuple[int, int, sp.Expr, sp.Expr, sp.Expr], ...] = ()
    symmetry: bool = False
    periodic: bool = False

    def symbol(self, name: str) -> sp.Symbol:
        return sp.Symbol(name, real=True)

    def arguments(self) -> list[str]:
        return [*self.fields, *(f"d_{f}" for f in self.fields), *self.params]

    def digest(self) -> str:
        """sha256 of the symbolic input (srepr of every expression, in order)."""
        h = hashlib.sha256()
        for part in (self.name, self.fields, self.params):
            h.update(repr(part).encode())
        for name, expr in self.aux:
            h.update(name.encode())
            h.update(sp.srepr(expr).encode())
        for expr in self.rates:
            h.update(sp.srepr(expr).encode())
        for name, expr, kind in self.budget:
            h.update(f"{name}:{kind}".encode())
            h.update(sp.srepr(expr).encode())
        if self.initial:
            h.update(repr(self.initial).encode())
        for name, expr in self.observables:
            h.update(name.encode())
            h.update(sp.srepr(expr).encode())
        for side, name, expr in self.boundary:
            h.update(f"bc{side}{name}".encode())
            h.update(sp.srepr(sp.sympify(expr)).encode())
        if self.schedule_formula is not None:
            h.update(f"schedule{self.schedule_args}".encode())
            h.update(sp.srepr(self.schedule_formula).encode())
        for expr in self.left_tensor:
            h.update(b"b")
            h.update(sp.srepr(sp.sympify(expr)).encode())
        for name, args, expr, _ in self.closed_forms:
            h.update(f"{name}{args}".encode())
            h.update(sp.srepr(expr).encode())
        if self.scheme:  # (the digests of the other kernels are those they always had)
            h.update(f"{self.scheme}|{self.symmetry}|{self.periodic}".encode())
            for expr in (*self.stress, self.energy, *self.body):
                h.update(sp.srepr(sp.sympify(expr)).encode())
            for wall in self.walls:
                h.update(repr(wall[:2]).encode())
                for expr in wall[2:]:
                    h.update(sp.srepr(sp.sympify(expr)).encode())
        return h.hexdigest()

    def rest_state(self) -> tuple[float, ...]:
        """The field values at rest: ``initial``, or zeros."""
        return self.initial or (0.0,) * len(self.fields)


def checked_rewrite(
    derived: sp.Expr, rewritten: sp.Expr, what: str, assume: dict[sp.Symbol, sp.Expr] | None = None
) -> sp.Expr:
    """Return ``rewritten`` after checking it equals ``derived``.

    ``assume`` substitutes auxiliary symbols by their definitions first (so a
    form written with ``eps`` is compared with the derived form in the fields).
    Functions such as ``expm1`` are rewritten to ``exp`` for the comparison.
    """
    a = sp.sympify(rewritten)
    if assume:
        a = a.subs(assume)
    a = a.rewrite(sp.exp)
    verdict = compare(a, derived)
    if not verdict.equal:
        raise ArithmeticError(f"rewrite of {what} changed its value ({verdict.method})")
    return rewritten
