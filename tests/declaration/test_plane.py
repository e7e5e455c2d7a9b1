"""natmetric.declaration.plane: a 2-D label scene reduced to its law at a material point."""

import math
import random

import numpy as np
import pytest
import sympy as sp

from natmetric.declaration import plane
from natmetric.declaration.law import derive
from natmetric.declaration.scene import (
    Bingham,
    Condition,
    FieldValue,
    FreeSurface,
    LeftTensor,
    NaturalMetricFamily,
    Periodic,
    Scene,
    Symmetry,
    time,
)
from natmetric.errors import NatmetricInputError
from natmetric.params import Param

XI, ZETA = sp.symbols("xi zeta", real=True)
X = sp.Function("X")(XI, ZETA, time)
Z = sp.Function("Z")(XI, ZETA, time)
PARAMS = {"h": Param(1.0, "l0", "> 0"), "width": Param(1.0, "l0", "> 0"),
          "yield": Param(0.1, "S", "[0, 1)"), "slip": Param(0.1, "l0", ">= 0"),
          "kappa": Param(100.0, "S", "> 0")}  # fmt: skip
WALLS = (Condition("U - slip*d_U", at="bottom"), FieldValue("W", 0.0, at="bottom"),
         FreeSurface(at="top"), FreeSurface(at="right"), Symmetry(at="left"))  # fmt: skip


def block(**changes) -> Scene:
    kw = dict(name="block", labels=(XI, ZETA), map=(XI + X, ZETA + Z), depends_on=(XI, ZETA),
              velocities={X: "U", Z: "W"}, body_force=(0, -sp.Symbol("g0", real=True)),
              plasticity=Bingham(yield_="yield"), depth="h", width="width", boundary=WALLS,
              params={**PARAMS, "g0": Param(0.3, "S/l0", "> 0")})  # fmt: skip
    kw.update(changes)
    return Scene(**kw)


def test_the_point_law_is_the_upper_convected_relaxation_of_d7_for_any_velocity_gradient():
    """d_t b = L b + b L^T + nu (K 1 - b), K = 2/tr(b^-1) on det b = 1, nu of (*3): the
    derived rates against this formula computed independently in numpy, at random b, L."""
    law = derive(block())
    assert law.fields == plane.FIELDS
    names = [*law.fields, *(f"d_{f}" for f in law.fields), "drive_factor", *plane.GRADIENT,
             *(s.name for s in law.scene.symbols().values())]
    fn = sp.lambdify([sp.Symbol(n, real=True) for n in names], law.point.explicit_rates())
    rng = random.Random(7)
    for _ in range(20):
        a = np.array([[rng.uniform(0.5, 2), rng.uniform(-1, 1)], [0, rng.uniform(0.5, 2)]])
        b = a @ a.T
        b /= math.sqrt(np.linalg.det(b))
        L = np.array([[rng.uniform(-1, 1) for _ in range(2)] for _ in range(2)])
        Y = rng.uniform(0, 0.5)
        eps = np.trace(b) - 2
        nu = max(0.0, 1 - Y / math.sqrt(eps)) if eps > 0 else 0.0
        K = 2 / np.trace(np.linalg.inv(b))
        want = L @ b + b @ L.T + nu * (K * np.eye(2) - b)
        got = fn(b[0, 0], b[1, 1], b[0, 1], 0, 0, 0, 1.0, *L.ravel(), 1.0, 1.0, Y, 0.1, 100.0,
                 0.3)
        assert np.allclose(got, (want[0, 0], want[1, 1], want[0, 1]), rtol=1e-12, atol=1e-14)


def test_the_stress_is_e6_and_the_check_catches_a_wrong_one(monkeypatch):
    law = derive(block())
    bxx, bzz, bxz = (sp.Symbol(n, real=True) for n in plane.FIELDS)
    assert [sp.simplify(e - w) for e, w in zip(law.stress, ((bxx - bzz) / 2, bxz, (bzz - bxx) / 2),
                                                 strict=True)] == [0, 0, 0]  # fmt: skip
    monkeypatch.setattr(plane, "elastic_stress_cartesian",
                        lambda F, g, S=1: 2 * S * (F * g * F.T - sp.eye(2)))  # fmt: skip
    with pytest.raises(ArithmeticError, match=r"\(e6\)"):
        plane._stress_check([])


def test_a_navier_slip_is_read_as_linear_wall_coefficients():
    law = derive(block())
    u, w = law.walls
    slip = sp.Symbol("slip", real=True)
    assert (u.component, u.kind, u.a, u.c, u.e) == (0, 1, 1, -slip, 0)
    assert (w.component, w.kind) == (1, 1)
    free = derive(block(boundary=(Condition("d_U", at="bottom"), *WALLS[1:])))
    assert free.walls[0].kind == 2  # free slip: no normal gradient
    assert law.symmetry and not law.periodic
    assert any("BC.TensorP" in what for what, _ in law.checks)


@pytest.mark.parametrize(("changes", "match"), [
    ({"width": ""}, "width parameter"),
    ({"map": (XI + X, ZETA + 2 * Z)}, "map component 1"),
    ({"boundary": (WALLS[0], *WALLS[2:])}, "normal velocity"),
    ({"boundary": (Condition("U**2 - slip", at="bottom"), *WALLS[1:])}, "not linear"),
    ({"boundary": (*WALLS[:2], FieldValue("U", 0.0, at="top"))}, "at the top"),
    ({"boundary": (*WALLS[:2], FreeSurface(at="side"))}, "sides of a 2-D"),
    ({"boundary": (*WALLS[:3], Periodic(), Symmetry())}, "periodic"),
    ({"params": {**PARAMS, "g0": Param(0.3), "lxx": Param(0.0)}}, "velocity gradient"),
    ({"state": LeftTensor(variables={"alpha": "-log(b[1, 1])", "sigma": "b[0, 1]"})},
     "integrates the natural left tensor b itself"),
])  # fmt: skip
def test_a_declaration_the_material_point_method_cannot_take_is_refused_by_name(changes, match):
    with pytest.raises(NatmetricInputError, match=match):
        derive(block(**changes))


def test_three_labels_on_a_2d_label_space_are_refused():
    eta = sp.Symbol("eta", real=True)
    with pytest.raises(NatmetricInputError, match="not integrated yet"):
        Scene(name="cube", labels=(XI, eta, ZETA), map=(XI, eta, ZETA), depends_on=(XI, ZETA),
              params=PARAMS, depth="h", width="width")  # fmt: skip


def test_a_scene_without_width_keeps_its_digest():
    """The width field is hashed only when given: a column scene's digest (and with it
    every cached kernel's key) is the one it had before 2-D scenes existed (the value
    computed on that code)."""
    from natmetric.declaration.registry import declared

    before = "98a708b8ede24966848f7c790cecd15d05acade231740c2d5979761cae564dc3"
    assert declared("couette").digest() == before
    assert block().digest() != block(width="h").digest()


ALPHA, BETA = sp.symbols("alpha beta", real=True)
P, Q, R = sp.symbols("p q r", real=True)
#: the paper's det-1 family in its (alpha, beta) form, and a full one (L D L^T, det free)
DET1 = sp.Matrix([[sp.exp(-ALPHA), BETA], [BETA, (1 + BETA**2) * sp.exp(ALPHA)]])
FULL = sp.Matrix([[sp.exp(P), Q * sp.exp(P)], [Q * sp.exp(P), Q**2 * sp.exp(P) + sp.exp(R)]])


@pytest.mark.parametrize(("matrix", "params"), [(DET1, (ALPHA, BETA)), (FULL, (P, Q, R))])
def test_a_natural_metric_family_is_validated_on_the_isochoric_tangent_map(matrix, params):
    """As in 1-D: the family is checked (det(g_nat g^-1) = 1 (r2) on det F = 1 (k6b), its
    (d7) rates, the chain rule to b's) and the kernel integrates b: the same point law."""
    law = derive(block(state=NaturalMetricFamily(matrix=matrix, params=params)))
    assert law.fields == plane.FIELDS
    checked = [w for w, _ in law.checks if w.startswith("natural-metric family")]
    assert any("chain rule" in w for w in checked)
    assert any("det(g_nat g^-1) = 1" in w for w in checked) == (len(params) == 2)


def test_a_family_that_is_not_a_natural_metric_is_refused():
    from natmetric.errors import DeterminantError, NotSymmetricError

    not_det1 = sp.Matrix([[sp.exp(-ALPHA), BETA], [BETA, sp.exp(ALPHA)]])  # det 1 - beta^2
    with pytest.raises(DeterminantError):
        derive(block(state=NaturalMetricFamily(matrix=not_det1, params=(ALPHA, BETA))))
    skew = sp.Matrix([[sp.exp(-ALPHA), BETA], [-BETA, (1 - BETA**2) * sp.exp(ALPHA)]])
    with pytest.raises(NotSymmetricError):
        derive(block(state=NaturalMetricFamily(matrix=skew, params=(ALPHA, BETA))))
