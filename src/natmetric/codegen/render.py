"""Code generation: a scene's :class:`KernelSpec` -> a committed Python module.

The generated module holds, for each scene, a numba-compiled pointwise kernel
``rates(fields..., d_fields..., params...)`` returning the time derivative of
every field, and a plain-numpy reference ``rates_numpy`` with the same
signature working on arrays.  Common subexpressions are shared (one exp per
point).  The header names the command that regenerates the file and the
sha256 of the symbolic input; ``natmetric codegen --check`` fails when the
committed file differs from what the symbolic layer generates now.
"""

from __future__ import annotations

import inspect
import keyword
import re

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from natmetric.codegen.spec import KernelSpec

GENERATOR_VERSION = "5"
#: Marks where a numerics template's copied part starts.
TEMPLATE_MARKER = "# --- copied into generated modules below this line ---"


_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
#: what closes a docstring early, and its harmless stand-in
_QUOTES, _SAFE_QUOTES = '"' * 3, "'" * 3


class UnsafeSpecError(ValueError):
    """A kernel spec holds a name or symbol that is not a plain identifier: it is never
    printed into source (the declaration checks names first; this is the last guard)."""


def _name(name: str, what: str) -> str:
    if not (isinstance(name, str) and _NAME.fullmatch(name) and not keyword.iskeyword(name)):
        raise UnsafeSpecError(f"{what}: {name!r} is not an identifier; nothing generated")
    return name


def check_spec(spec: KernelSpec) -> None:
    """Refuse a spec whose printed source would hold anything but checked identifiers and
    printed expressions: every name an identifier (not a keyword), the kernel's
    arguments distinct, every free symbol of every printed expression one of the
    spec's own names, and no undefined function (a printer prints its name as is)."""
    _name(spec.name, "scene name")
    args = spec.arguments()
    for a in args:
        _name(a, "kernel argument")
    if len(set(args)) != len(args):
        raise UnsafeSpecError(f"{spec.name}: kernel arguments repeat: {args}")
    aux = [_name(n, "auxiliary") for n, _ in spec.aux]
    known = {*args, *aux}
    for n, _ in spec.observables:
        _name(n, "observable")
    for n, _, _ in spec.budget:
        _name(n, "energy density")
    exprs = [*(e for _, e in spec.aux), *spec.rates, *(e for _, e, _ in spec.budget),
             *(e for _, e in spec.observables), *(e for _, _, e in spec.boundary)]  # fmt: skip
    for e in exprs:
        _check_expr(e, known, spec.name)
    for n, fargs, e, _ in spec.closed_forms:
        _name(n, "closed form")
        for a in fargs:
            _name(a, f"closed form {n}'s argument")
        _check_expr(e, set(fargs), f"closed form {n}")
    for e in (*spec.stress, *([spec.energy] if spec.energy is not None else []), *spec.body,
              *(x for w in spec.walls for x in w[2:])):  # fmt: skip
        _check_expr(sp.sympify(e), known, spec.name)
    if spec.schedule_formula is not None:
        for a in spec.schedule_args:
            _name(a, "schedule argument")
        _check_expr(spec.schedule_formula, {"t", *spec.schedule_args}, "schedule formula")


def _check_expr(expr, known: set[str], what: str) -> None:
    expr = sp.sympify(expr)
    for sym in expr.free_symbols:
        if str(sym) not in known:
            raise UnsafeSpecError(f"{what}: the symbol {str(sym)!r} is not one of its names")
    for f in expr.atoms(AppliedUndef):
        raise UnsafeSpecError(f"{what}: the undefined function {f.func.__name__!r}")


def _docstring(text: str) -> list[str]:
    """Lines safe inside a triple-quoted docstring: no backslash escapes, no closing quotes."""
    return text.replace("\\", "/").replace(_QUOTES, _SAFE_QUOTES).splitlines()


def _body(spec: KernelSpec, printer, indent: str = "    ") -> list[str]:
    """Auxiliaries in order (each may use the ones before), then the rates with
    their common subexpressions shared."""
    lines = [f"{indent}{name} = {printer.doprint(expr)}" for name, expr in spec.aux]
    reps, reduced = sp.cse(
        list(spec.rates), symbols=sp.numbered_symbols("_x"), optimizations="basic"
    )
    lines += [f"{indent}{printer.doprint(s)} = {printer.doprint(e)}" for s, e in reps]
    outs = []
    for name, expr in zip(spec.fields, reduced, strict=True):
        lines.append(f"{indent}r_{name} = {printer.doprint(expr)}")
        outs.append(f"r_{name}")
    lines.append(f"{indent}return {', '.join(outs)}{',' if len(outs) == 1 else ''}")
    return lines


def _needed(spec: KernelSpec, expr: sp.Expr, printer) -> list[str]:
    """Lines unpacking q, p and computing the auxiliaries that ``expr`` uses, in order."""
    need = {str(s) for s in expr.free_symbols}
    aux_lines = []
    for name, aux in reversed(spec.aux):
        if name in need:
            aux_lines.insert(0, f"    {name} = {printer.doprint(aux)}")
            need |= {str(s) for s in aux.free_symbols}
    unpack = [f"    {n} = q[{k}]" for k, n in enumerate(spec.fields) if n in need]
    unpack += [f"    {n} = p[{k}]" for k, n in enumerate(spec.params) if n in need]
    return unpack + aux_lines


def characteristic_speed(spec: KernelSpec) -> sp.Expr:
    """max |lambda| over the eigenvalues of A = d(rates)/d(d_fields), derived here."""
    d_syms = [spec.symbol(f"d_{f}") for f in spec.fields]
    A = sp.Matrix([[sp.diff(r, d) for d in d_syms] for r in spec.rates])
    lams = [sp.simplify(lam) for lam in A.eigenvals()]
    nonzero = [sp.Abs(lam) for lam in lams if lam != 0]
    if not nonzero:
        return sp.Integer(0)
    return nonzero[0] if len(set(nonzero)) == 1 or len(nonzero) == 1 else sp.Max(*nonzero)


def has_gradients(spec: KernelSpec) -> bool:
    """Whether the rates hold d/dzeta terms: a column scene (Richtmyer), else 0-D (RK4)."""
    d_syms = {spec.symbol(f"d_{f}") for f in spec.fields}
    return any(r.free_symbols & d_syms for r in spec.rates)


def template(module) -> list[str]:
    """The lines of a numerics template below its marker (see natmetric.numerics)."""
    text = inspect.getsource(module)
    if TEMPLATE_MARKER not in text:
        raise ValueError(f"{module.__name__} has no template marker")
    return text.split(TEMPLATE_MARKER, 1)[1].strip("\n").splitlines()


def _float_code(expr, printer) -> str:
    """A float-valued expression as code: a number as its literal, else float(...)."""
    e = sp.sympify(expr)
    return repr(float(e)) if e.is_Number else f"float({printer.doprint(e)})"


def _plane(spec: KernelSpec, printer) -> list[str]:
    """A 2-D label scene's point law as the material point template calls it:
    ``point_rates`` (the velocity gradient put among the parameters, the forcing factor
    1: only the body force is scheduled), ``deviatoric_stress``, ``stored_energy``,
    ``body_force`` and ``wall_conditions``."""
    if spec.scheme != "mpm":
        return []
    from natmetric.declaration.plane import FIELDS, GRADIENT

    if spec.fields != FIELDS or spec.params[1:5] != GRADIENT:
        raise ValueError(f"{spec.name}: a 2-D kernel's fields are {FIELDS}, its parameters "
                         f"(drive_factor, {', '.join(GRADIENT)}, ...)")
    scene_p = spec.params[5:]
    call = ", ".join([*FIELDS, "0.0", "0.0", "0.0", "1.0", *GRADIENT,
                      *(f"p[{k}]" for k in range(len(scene_p)))])  # fmt: skip
    def unpack(expr_list) -> list[str]:
        need = {str(x) for e in expr_list for x in sp.sympify(e).free_symbols}
        return [f"    {n} = p[{k}]" for k, n in enumerate(scene_p) if n in need]

    lines = ["", "", "@njit(cache=True)", f"def point_rates({', '.join(FIELDS)}, "
             f"{', '.join(GRADIENT)}, p):",
             '    """d_t b at a material point with velocity gradient L; p: the scene\'s',
             '    parameters (PARAMS after drive_factor and L)."""', f"    return rates({call})"]
    lines += ["", "", "@njit(cache=True)", f"def deviatoric_stress({', '.join(FIELDS)}):",
              '    """The deviatoric Cauchy stress (s_xx, s_xz, s_zz) of (e6)."""',
              "    return " + ", ".join(printer.doprint(e) for e in spec.stress)]
    lines += ["", "", "@njit(cache=True)", f"def stored_energy({', '.join(FIELDS)}):",
              '    """The elastic energy per unit volume, E = S Eps / 2 (e5)."""',
              f"    return {printer.doprint(spec.energy)}"]
    lines += ["", "", "@njit(cache=True)", "def body_force(p):",
              '    """The body force per unit volume (G_x, G_z) (rho = 1)."""', *unpack(spec.body),
              f"    return {_float_code(spec.body[0], printer)}, "
              f"{_float_code(spec.body[1], printer)}"]
    exprs = [x for w in spec.walls for x in w[2:]]
    lines += ["", "", f"SYMMETRY = {spec.symmetry!r}", f"PERIODIC = {spec.periodic!r}", "", "",
              "def wall_conditions(p):",
              '    """The walls at zeta = 0: (component, kind, a, c, e) of a f + c f\' + e = 0',
              '    (natmetric.declaration.plane.Wall), from the scene\'s parameters p."""',
              *unpack(exprs),
              "    return (" + "".join(f"({w[0]}, {w[1]}, " + ", ".join(
                  _float_code(x, printer) for x in w[2:]) + "), "
                  for w in spec.walls) + ")"]  # fmt: skip
    return lines


def _integrator(spec: KernelSpec) -> list[str]:
    """The integrator for the spec: the schedules and the Richtmyer column template,
    or RK4 for a 0-D scene, with the constants they use written out (so the file,
    and with it numba's on-disk cache, changes whenever they do)."""
    from natmetric.numerics import mpm, problem, richtmyer, rk4, schedules

    names = ("OK", "NON_FINITE", "RUNAWAY", "CFL_EXCEEDED", "CFL_LIMIT", "CHECK_EVERY")
    consts = [f"{n} = {getattr(problem, n)!r}" for n in names]
    if spec.scheme == "mpm":
        names = (*names, "UNRESOLVED")
        consts = [f"{n} = {getattr(problem, n)!r}" for n in names]
    body = template(mpm if spec.scheme == "mpm" else richtmyer if has_gradients(spec) else rk4)
    sched = template(schedules)
    if spec.schedule_formula is not None:  # the scene's own f(t) in place of the NaN stub
        py = PythonCodePrinter({"fully_qualified_modules": True, "standard": "python3"})
        on_s = {sp.Symbol(a, real=True): sp.Symbol(f"s[{2 + k}]", real=True)
                for k, a in enumerate(spec.schedule_args)}  # fmt: skip
        code = py.doprint(spec.schedule_formula.xreplace(on_s))
        stub = "    return math.nan  # the formula schedule"
        if sched.count(stub) != 1:
            raise ValueError("the schedules template lost its formula stub")
        sched = [f"    return float({code})" if ln == stub else ln for ln in sched]
    return ["", "", "# --- the integrator (natmetric.numerics templates) ---", "", *consts,
            "", *sched, "", "", *body]  # fmt: skip


def _interior(spec: KernelSpec) -> list[str]:
    """``interior(q, half, new, dz, dt, p)``: both Richtmyer stages at the midpoints
    and interior nodes (natmetric.numerics.richtmyer), the fields unrolled into
    scalars so the inner loops hold no small arrays; only for column scenes."""
    if not has_gradients(spec):
        return []
    fs = spec.fields
    rows = [f"    q_{f}, h_{f}, n_{f} = q[{k}], half[{k}], new[{k}]" for k, f in enumerate(fs)]
    pars = [f"p[{k}]" for k in range(len(spec.params))]

    def stage(src: str, lo: str, hi: str, dst: str, base: str, fac: str) -> list[str]:
        mids = [f"        m_{f} = 0.5 * ({src}_{f}[{lo}] + {src}_{f}[{hi}])" for f in fs]
        grads = [f"({src}_{f}[{hi}] - {src}_{f}[{lo}]) / dz" for f in fs]
        call = ", ".join([f"m_{f}" for f in fs] + grads + pars)
        outs = [
            f"        {dst}_{f}[j] = {base.format(f=f)} + {fac} * r[{k}]" for k, f in enumerate(fs)
        ]
        return [*mids, f"        r = rates({call})", *outs]

    return [
        "",
        "",
        "@njit(cache=True)",
        "def interior(q, half, new, dz, dt, p):",
        '    """Richtmyer\'s half step at the midpoints and full step at the interior',
        '    nodes, fields unrolled (richtmyer_step closes the boundary nodes)."""',
        "    nn = q.shape[1]",
        *rows,
        "    for j in range(nn - 1):",
        *stage("q", "j", "j + 1", "h", "m_{f}", "0.5 * dt"),
        "    for j in range(1, nn - 1):",
        *stage("h", "j - 1", "j", "n", "q_{f}[j]", "dt"),
    ]


BUILT_IN_HEADER = (
    "Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this\n"
    "file is stale."
)


def _apply_boundary(spec: KernelSpec, printer) -> list[str]:
    """``apply_boundary(q, side, p)`` of a column spec: each side's fields from the others."""
    if not has_gradients(spec):
        return []
    doc = [
        '    """The boundary conditions: the fields held at the bottom node (side 0) or',
        '    the top node (side 1), each from the other fields and the parameters."""',
    ]
    lines = ["", "", "@njit(cache=True)", "def apply_boundary(q, side, p):", *doc]
    for side in (0, 1):
        conds = [(f, sp.sympify(e)) for s, f, e in spec.boundary if s == side]
        if not conds:
            raise ValueError(f"{spec.name}: a column kernel needs a condition at side {side}")
        lines.append("    if side == 0:" if side == 0 else "    else:")
        need = {str(x) for x in set().union(*(e.free_symbols for _, e in conds))}
        lines += [f"        {n} = q[{k}]" for k, n in enumerate(spec.fields) if n in need]
        lines += [f"        {n} = p[{k}]" for k, n in enumerate(spec.params) if n in need]
        lines += [f"        v{k} = {printer.doprint(e)}" for k, (_, e) in enumerate(conds)]
        lines += [f"        q[{spec.fields.index(f)}] = v{k}" for k, (f, _) in enumerate(conds)]
    return lines


def render(
    spec: KernelSpec, regenerate: str = BUILT_IN_HEADER, constants: dict | None = None
) -> str:
    """The full text of the generated module for ``spec``; ``regenerate`` says how to
    make it again (the header), ``constants`` are written out as module constants."""
    check_spec(spec)
    args = ", ".join(spec.arguments())
    head = [
        f'"""Generated kernel for the {spec.name} scene -- do not edit by hand.',
        "",
        *_docstring(regenerate),
        *_docstring(f"Source: {spec.source or 'a kernel spec'}."),
        f"Symbolic input sha256: {spec.digest()}",
        f"Generator version: {GENERATOR_VERSION}",
        "",
        *_docstring(spec.doc.strip()),
        *[ln for n in spec.notes for ln in _docstring(f"Note: {n}")],
        '"""',
        "",
        "import functools  # noqa: F401 (numpy's Max/Min prints use it)",
        "import math",
        "",
        "import numpy",
        "import numpy as np",
        "",
        "from natmetric.jit import njit" + (", prange" if spec.scheme == "mpm" else ""),
        "",
        f"NAME = {spec.name!r}",
        f"FIELDS = {spec.fields!r}",
        f"PARAMS = {spec.params!r}",
        f"INITIAL = {spec.rest_state()!r}",
        f"SOURCE_SHA256 = {spec.digest()!r}",
        *[f"{k} = {v!r}" for k, v in (constants or {}).items()],
        "",
        "",
        "@njit(cache=True)",
        f"def rates({args}):",
        '    """Time derivatives of the fields at one point (compiled)."""',
    ]
    py = PythonCodePrinter({"fully_qualified_modules": True, "standard": "python3"})
    npy = NumPyPrinter({"fully_qualified_modules": True})
    lines = head + _body(spec, py)
    nf, npar = len(spec.fields), len(spec.params)
    call = ", ".join(
        [f"q[{k}]" for k in range(nf)]
        + [f"dq[{k}]" for k in range(nf)]
        + [f"p[{k}]" for k in range(npar)]
    )
    lines += [
        "",
        "",
        "@njit(cache=True)",
        "def rates_into(q, dq, p, out):",
        '    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""',
        f"    r = rates({call})",
    ]
    lines += [f"    out[{k}] = r[{k}]" for k in range(nf)]
    lines += _interior(spec)
    lines += _apply_boundary(spec, py)
    lines += _plane(spec, py)
    lines += [
        "",
        "",
        "@njit(cache=True)",
        "def wave_speed(q, p):",
        '    """Largest |eigenvalue| of d(rates)/d(d_fields) at a node (CFL check)."""',
    ]
    speed = characteristic_speed(spec)
    lines += [*_needed(spec, speed, py), f"    return {py.doprint(speed)}"]
    lines += [
        "",
        "",
        f"BUDGET = {tuple(n for n, _, _ in spec.budget)!r}",
        f"BUDGET_KINDS = {tuple(k for _, _, k in spec.budget)!r}",
        "",
        "",
        "@njit(cache=True)",
        "def budget_into(q, p, out):",
        '    """Energy densities at a node, in the order of BUDGET."""',
    ]
    if spec.budget:
        combined = sp.Add(*[sp.Symbol(f"_b{k}") * e for k, (_, e, _) in enumerate(spec.budget)])
        lines += _needed(
            spec, combined.subs({sp.Symbol(f"_b{k}"): 1 for k in range(len(spec.budget))}), py
        )
    lines += [f"    out[{k}] = {py.doprint(e)}" for k, (_, e, _) in enumerate(spec.budget)]
    if not spec.budget:
        lines += ["    return"]
    fargs = ", ".join([*spec.fields, *spec.params])
    lines += [
        "",
        "",
        f"def aux_numpy({fargs}):",
        '    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""',
    ]
    lines += [f"    {name} = {npy.doprint(expr)}" for name, expr in spec.aux]
    lines += ["    return {" + ", ".join(f"{n!r}: {n}" for n, _ in spec.aux) + "}"]
    lines += [
        "",
        "",
        f"def rates_numpy({args}):",
        '    """The same on numpy arrays: the plain reference for the compiled kernel."""',
    ]
    lines += _body(spec, npy)
    if spec.observables:
        lines += [
            "",
            "",
            f"def observables_numpy({fargs}):",
            '    """The scene\'s observables on numpy arrays of the fields, as a dict."""',
        ]
        lines += [
            f"    _o{k} = {npy.doprint(expr)}" for k, (_, expr) in enumerate(spec.observables)
        ]
        lines += ["    return {" + ", ".join(f"{n!r}: _o{k} + 0 * {spec.fields[0]}"
                  for k, (n, _) in enumerate(spec.observables)) + "}"]  # fmt: skip
    if spec.left_tensor:
        lines += [
            "",
            "",
            f"def left_tensor_numpy({fargs}):",
            '    """The natural left tensor b on numpy arrays of the fields: its components',
            '    b_xx, b_yy, ... then b_xy, ..., as a tuple (each state must keep b positive',
            '    definite)."""',
        ]
        lines += [f"    _b{k} = {npy.doprint(e)} + 0 * {spec.fields[0]}"
                  for k, e in enumerate(spec.left_tensor)]  # fmt: skip
        lines += ["    return (" + ", ".join(f"_b{k}" for k in range(len(spec.left_tensor)))
                  + ",)"]  # fmt: skip
    for name, fargs_cf, expr, doc in spec.closed_forms:
        text = " ".join(_docstring(doc))
        lines += ["", "", f"def {name}({', '.join(fargs_cf)}):", f'    """{text}"""']
        lines += [f"    return {py.doprint(expr)}"]
    lines += _integrator(spec)
    return "\n".join(lines) + "\n"
