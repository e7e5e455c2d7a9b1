"""natmetric.symbolic.constitutive: K derived from the constraint, the Bingham law, the stress."""

import sympy as sp

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import adjugate_plain, compare, det_plain
from natmetric.symbolic.constitutive import Bingham, ConstantRate, K_r3, derive_K, stress


def test_derived_K_is_r3_for_every_dimension():
    for n in (1, 2, 3):
        d = derive_K(n)
        A_inv = adjugate_plain(d.gnat_inv) / det_plain(d.gnat_inv)
        assert compare(d.K, K_r3(A_inv, d.g_inv)).equal


def test_bingham_rate_vanishes_below_yield_and_tends_to_one_over_tau0():
    nu = Bingham(S=1, eta_p=2, sigma_Y=sp.Rational(3, 10))
    assert nu(sp.Rational(8, 100)) == 0  # sqrt(0.08) < 0.3
    assert nu(sp.Rational(9, 100)) == 0  # exactly at yield: Lipschitz, zero
    assert abs(float(nu(10**8)) - 0.5) < 1e-4  # 1/tau0 = S/eta_p
    assert ConstantRate(tau=3)(sp.Symbol("e")) == sp.Rational(1, 3)


def test_stress_d6_is_isotropic_when_g_nat_equals_g():
    g_inv = sp.Matrix([[2, 1], [1, 3]])
    assert stress(g_inv, g_inv, sy.rho) == sy.rho * g_inv
