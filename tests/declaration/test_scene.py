"""natmetric.declaration.scene: the declaration refuses what it cannot mean, by name."""

import pytest
import sympy as sp

import natmetric as nm
from natmetric.errors import NatmetricInputError, StringInputError
from natmetric.symbolic.safe_input import parse_expression

xi, zeta = sp.symbols("xi zeta", real=True)


def _scene(**kw):
    s = sp.Function("s")(nm.time)
    base = dict(
        name="stretch",
        labels=(xi, zeta),
        map=(sp.exp(s) * xi, sp.exp(-s) * zeta),
        drive={s: sp.Symbol("rate")},
        params={"rate": nm.Param(0.1, "1/tau0", ">= 0"), "yield": nm.Param(0.3, "sigma_Y/S",
                                                                               "[0, 1)")},
    )  # fmt: skip
    return nm.Scene(**{**base, **kw})


def test_parameters_are_checked_against_their_declared_range():
    scene = _scene()
    assert scene.values({"rate": 0.2}) == {"rate": 0.2, "yield": 0.3}
    with pytest.raises(NatmetricInputError, match=r"rate \(1/tau0\) must be >= 0, got -1"):
        scene.values({"rate": -1})
    with pytest.raises(NatmetricInputError, match=r"yield \(sigma_Y/S\) must be in \[0, 1\)"):
        scene.values({"yield": 1.0})
    with pytest.raises(NatmetricInputError, match=r"unknown parameter.*valid: rate, yield"):
        scene.values({"rat": 1})
    with pytest.raises(NatmetricInputError, match="finite"):
        scene.values({"rate": float("inf")})


def test_a_malformed_range_is_refused_at_declaration():
    with pytest.raises(NatmetricInputError, match="parameter range"):
        nm.Param(1.0, "-", "between 0 and 1")


def test_a_string_in_the_map_is_refused_not_run(tmp_path):
    canary = tmp_path / "ran"
    code = f"__import__('pathlib').Path({str(canary)!r}).write_text('x')"
    with pytest.raises(StringInputError):
        _scene(map=(code, zeta))
    assert not canary.exists()


def test_formulas_are_parsed_without_evaluation(tmp_path):
    b = nm.left_tensor(2)
    assert parse_expression("b[0, 0] - b[1, 1]", {"b": b}) == b[0, 0] - b[1, 1]
    assert parse_expression("-log(b[1, 1]) + 2**-1", {"b": b}) == -sp.log(b[1, 1]) + sp.Rational(
        1, 2
    )
    canary = tmp_path / "ran"
    for text in (f"__import__('pathlib').Path({str(canary)!r}).touch()", "b.T", "[x for x in b]"):
        with pytest.raises(NatmetricInputError, match=r"not allowed|unknown name"):
            parse_expression(text, {"b": b})
    assert not canary.exists()


def test_the_declaration_hash_follows_the_declaration():
    assert _scene().digest() == _scene().digest()
    other = {"rate": nm.Param(0.2, "1/tau0"), "yield": nm.Param(0.3, "sigma_Y/S")}
    assert _scene().digest() != _scene(params=other).digest()
    # every field counts, the drying's contraction too
    assert _scene().digest() != _scene(contraction="rate").digest()


def test_bingham_plasticity_without_its_yield_parameter_is_refused_by_name():
    with pytest.raises(NatmetricInputError, match="parameter 'yield', which is not declared"):
        _scene(params={"rate": nm.Param(0.2, "1/tau0")})
    # a law that does not read a yield stress needs none
    law = nm.Law(lambda eps, p: 1 - 0 * eps)
    assert _scene(params={"rate": nm.Param(0.2, "1/tau0")}, plasticity=law).n_d == 2


def test_a_parameter_named_like_a_python_keyword_gets_a_safe_symbol():
    assert _scene().symbols()["yield"].name == "yield_"
    assert _scene().canonical(sp.Symbol("yield")) == sp.Symbol("yield_", real=True)


def _touch_code(canary) -> str:
    return f"__import__('pathlib').Path({str(canary)!r}).touch()"


def test_a_parameter_name_never_runs_as_code(tmp_path):
    """A parameter name lands in the generated ``def rates(..., NAME, ...)``: a name that is
    not an identifier is refused at declaration, before any code exists."""
    canary = tmp_path / "ran"
    params = {"rate": nm.Param(0.1), "yield": nm.Param(0.3),
              f"zz={_touch_code(canary)}": nm.Param(0.0)}  # fmt: skip
    with pytest.raises(NatmetricInputError, match=r"parameter: \"zz=__import__.*not a usable"):
        _scene(params=params)
    for bad in ("2x", "a b", "math", "_hidden", "eps", "x-y", "ünï"):
        with pytest.raises(NatmetricInputError, match="not a usable name"):
            _scene(params={"rate": nm.Param(0.1), "yield": nm.Param(0.3), bad: nm.Param(0.0)})
    assert not canary.exists()


def test_a_symbol_named_with_code_never_runs_and_undeclared_symbols_are_refused(tmp_path):
    canary = tmp_path / "ran"
    b = nm.left_tensor(2)
    code = sp.Symbol(_touch_code(canary))
    with pytest.raises(NatmetricInputError, match=r"observable n1: the symbol .*is not declared"):
        _scene(observables={"n1": b[0, 0] + code})
    with pytest.raises(NatmetricInputError, match="the symbol 'zz' is not declared"):
        _scene(observables={"n1": b[0, 0] + sp.Symbol("zz")})
    with pytest.raises(NatmetricInputError, match="map: the symbol 'k' is not declared"):
        _scene(map=(sp.Symbol("k") * xi, zeta))
    with pytest.raises(NatmetricInputError, match=r"map: a function: 'os\.system' is not a usable"):
        _scene(map=(sp.Function("os.system")(nm.time) * xi, zeta),
               drive={sp.Function("os.system")(nm.time): sp.Symbol("rate")})  # fmt: skip
    for name in ("n 1", "import", "b"):
        with pytest.raises(NatmetricInputError, match=r"observable: .*not a usable name"):
            _scene(observables={name: b[0, 0]})
    # declared names are fine: b components, parameters (the keyword one by its name)
    assert _scene(observables={"n1": b[0, 0] * sp.Symbol("rate") + sp.Symbol("yield")})
    assert not canary.exists()


def test_units_name_an_observable_and_a_model_unit():
    b = sp.Matrix(2, 2, lambda i, j: sp.Symbol(f"b{'xz'[min(i, j)]}{'xz'[max(i, j)]}"))
    scene = _scene(observables={"n1": b[0, 0] - b[1, 1]}, units={"n1": "S"})
    assert scene.model_units() == {"n1": "S"}
    with pytest.raises(NatmetricInputError, match=r"units names 'n2', which is not an "
                                                  r"observable; observables: n1"):  # fmt: skip
        _scene(observables={"n1": b[0, 0]}, units={"n2": "S"})
    with pytest.raises(NatmetricInputError, match=r"units of n1 must be one of 1, S, tau0"):
        _scene(observables={"n1": b[0, 0]}, units={"n1": "Pa"})


def test_an_observable_that_divides_by_zero_is_refused_by_name():
    with pytest.raises(NatmetricInputError, match=r"observable bad = .*not finite"):
        nm.derive(_scene(observables={"bad": "b[0,0]/0"}))


@pytest.mark.parametrize("text", ["9**9**9**9", "10**10**10", "(10**64)**64", "x**1000",
                                  "1e308**64", "x" + "+x" * 5000])  # fmt: skip
def test_formulas_with_huge_powers_or_sizes_are_refused_at_once(text):
    import time

    t0 = time.perf_counter()
    with pytest.raises(NatmetricInputError, match=r"exponent|digits|characters|terms"):
        parse_expression(text, {"x": sp.Symbol("x")})
    assert time.perf_counter() - t0 < 1.0
    assert parse_expression("x**64 + 2**-3", {"x": sp.Symbol("x")}) == (
        sp.Symbol("x") ** 64 + sp.Rational(1, 8)
    )
