"""`natmetric derive slope`: the JSON strings parse back to the derived system."""

import json

import sympy as sp

from natmetric.cli import main
from natmetric.scenes.slope.model import derive_system
from natmetric.symbolic import symbols as sy


def test_derive_slope_json_parses_to_the_derived_rates(capsys):
    assert main(["derive", "slope", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["fields"] == ["alpha", "sigma", "U"]
    zeta, t = sp.symbols("zeta t")
    ns = {n: sp.Function(n) for n in ("alpha", "sigma", "U")}
    ns.update(
        {
            "zeta": zeta,
            "t": t,
            "S": sy.S,
            "rho": sy.rho,
            "eta_p": sy.eta_p,
            "sigma_Y": sy.sigma_Y,
            "G_x": sy.G_x,
        }
    )
    parsed = sp.sympify(data["rates"]["U"], locals=ns)
    assert sp.simplify(parsed - (sy.G_x + sy.S / sy.rho * ns["sigma"](zeta, t).diff(zeta))) == 0
    eps = sp.sympify(data["eps"], locals=ns)
    a, s = ns["alpha"](zeta, t), ns["sigma"](zeta, t)
    assert sp.simplify(eps - (sp.exp(a) * s**2 + 2 * (sp.cosh(a) - 1))) == 0
    assert len(derive_system().fields) == 3


def test_derive_prints_readable_and_latex(capsys):
    assert main(["derive", "slope"]) == 0
    assert "(*a)" in capsys.readouterr().out
    assert main(["derive", "slope", "--latex"]) == 0
    assert "\\partial_t" in capsys.readouterr().out
    assert main(["derive", "nope"]) == 2
