"""Symbolic input that is never executed: strings refused, or parsed without evaluation.

``sympy.sympify`` and ``sympy.Matrix`` of a string *run* it as Python, so a
metric given as ``"__import__('os').system(...)"`` would execute before any
check.  :func:`reject_strings` refuses strings anywhere in a nested input;
:func:`parse_expression` reads a formula such as ``"b[0, 0] - b[1, 1]"`` by
walking its syntax tree and building the sympy expression from a fixed set of
operators, numbers, known names and functions: nothing is evaluated.
"""

from __future__ import annotations

import ast
import operator
from collections.abc import Mapping

import sympy as sp

from natmetric.errors import NatmetricInputError, StringInputError

#: Functions a parsed formula may call.
FUNCTIONS = {
    "exp": sp.exp,
    "log": sp.log,
    "sqrt": sp.sqrt,
    "sin": sp.sin,
    "cos": sp.cos,
    "tanh": sp.tanh,
    "Abs": sp.Abs,
    "abs": sp.Abs,
    "Max": sp.Max,
    "Min": sp.Min,
}
_BINARY = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
}


def reject_strings(value, what: str) -> None:
    """Raise :class:`StringInputError` if ``value`` is, or holds, a string."""
    if isinstance(value, str):
        raise StringInputError(
            f"{what}: got the string {value!r}; strings are never evaluated. "
            "Pass sympy expressions (sympy.Symbol, sympy.exp, ...)"
        )
    if isinstance(value, sp.MatrixBase):
        return
    if isinstance(value, list | tuple):
        for v in value:
            reject_strings(v, what)


def parse_expression(text: str, names: Mapping[str, object], what: str = "formula") -> sp.Expr:
    """The sympy expression ``text`` denotes, built from its syntax tree.

    ``names`` maps the allowed identifiers to sympy expressions or matrices
    (a matrix may be indexed with integer literals, ``b[0, 1]``).  Allowed:
    numbers, + - * / **, unary minus, the functions of :data:`FUNCTIONS`.
    Anything else (attributes, calls of other names, comprehensions, ...) is
    refused by name.
    """
    if not isinstance(text, str):
        raise NatmetricInputError(f"{what}: expected a formula string, got {type(text).__name__}")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        raise NatmetricInputError(f"{what}: cannot parse {text!r}: {exc.msg}") from None

    def build(node: ast.AST):
        if isinstance(node, ast.Expression):
            return build(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
            return (
                sp.nsimplify(node.value)
                if isinstance(node.value, float)
                else sp.Integer(node.value)
            )
        if isinstance(node, ast.Name):
            if node.id in names:
                return names[node.id]
            raise NatmetricInputError(
                f"{what}: unknown name {node.id!r} in {text!r}; known: {', '.join(sorted(names))}"
            )
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            return _BINARY[type(node.op)](build(node.left), build(node.right))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd):
            v = build(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.Subscript):
            base = build(node.value)
            idx = node.slice.elts if isinstance(node.slice, ast.Tuple) else [node.slice]
            if not isinstance(base, sp.MatrixBase) or not all(
                isinstance(i, ast.Constant) and isinstance(i.value, int) for i in idx
            ):
                raise NatmetricInputError(f"{what}: only a matrix[int, int] may be indexed")
            try:
                return base[tuple(i.value for i in idx)]
            except IndexError:
                raise NatmetricInputError(f"{what}: index out of range in {text!r}") from None
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in FUNCTIONS
            and not node.keywords
        ):
            return FUNCTIONS[node.func.id](*(build(a) for a in node.args))
        raise NatmetricInputError(
            f"{what}: {type(node).__name__} is not allowed in {text!r} (numbers, names, "
            f"+ - * / **, and {', '.join(sorted(FUNCTIONS))} only)"
        )

    return build(tree)
