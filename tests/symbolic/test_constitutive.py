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


def test_stress_d6_has_the_elastic_part_S_times_g_minus_g_nat():
    """With g_nat != g the S term of (d6) is all there is at p = 0: P = S (g^-1 - g_nat^-1)."""
    g_inv = sp.Matrix([[2, 1], [1, 3]])
    gnat_inv = sp.Matrix([[1, 0], [0, 5]])
    P = stress(g_inv, gnat_inv, 0, S=sy.S)
    assert sy.S * sp.Matrix([[1, 1], [1, -2]]) == P


def test_bingham_rate_above_yield_is_one_minus_yield_over_sqrt_eps():
    """(*3) at Eps = 0.25 with sigma_Y/S = 0.3: nu = (S/eta_p)(1 - 0.3/0.5) = 0.4 S/eta_p."""
    nu = Bingham(S=1, eta_p=2, sigma_Y=sp.Rational(3, 10))
    assert abs(float(nu(sp.Rational(1, 4))) - 0.2) < 1e-15  # 0.4 / eta_p
    assert abs(float(nu(sp.Rational(9, 4))) - 0.4) < 1e-15  # 1 - 0.3/1.5 = 0.8, / eta_p


def test_elastic_stress_e6_vanishes_at_rest_and_is_S_b_minus_1():
    from natmetric.symbolic.constitutive import elastic_stress_cartesian

    F = sp.Matrix([[1, sp.Rational(1, 2)], [0, 1]])
    assert elastic_stress_cartesian(sp.eye(2), sp.eye(2), S=sy.S) == sp.zeros(2, 2)
    b = F * F.T  # g_nat = 1 under the shear F: b = F F^T
    assert elastic_stress_cartesian(F, sp.eye(2), S=sy.S) == sy.S * (b - sp.eye(2))


def test_strain_energy_e5_is_zero_at_rest_and_the_trace_of_b_minus_n():
    from natmetric.symbolic.constitutive import strain_energy

    g = sp.Matrix([[1, sp.Rational(1, 2)], [sp.Rational(1, 2), sp.Rational(5, 4)]])  # X' = 1/2
    assert strain_energy(g, g.inv()) == 0
    assert strain_energy(g, sp.eye(2)) == sp.Rational(1, 4)  # tr(F F^T) - 2


def test_relaxation_d7_drives_g_nat_to_K_g_and_keeps_det_with_r3():
    from natmetric.symbolic.constitutive import relaxation_rate

    nu = sp.Symbol("nu", positive=True)
    g_inv = sp.Matrix([[2, 1], [1, 3]])
    gnat_inv = sp.Matrix([[1, 0], [0, 5]])
    assert relaxation_rate(g_inv, g_inv, nu, 1) == sp.zeros(2, 2)  # K = 1 at g_nat = g
    rate = relaxation_rate(gnat_inv, g_inv, nu, K_r3(gnat_inv.inv(), g_inv))
    # d/dt det(g_nat^ij) = det * tr(g_nat_ij d_t g_nat^ij) = 0 with K from (r3)
    assert sp.simplify((gnat_inv.inv() * rate).trace()) == 0
    assert (gnat_inv.inv() * relaxation_rate(gnat_inv, g_inv, nu, 2)).trace() != 0
