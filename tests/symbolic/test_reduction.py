"""natmetric.symbolic.reduction: parameter rates from (d7) and the consistency residual."""

import pytest
import sympy as sp

from natmetric import LabelCountError
from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import compare
from natmetric.symbolic.constitutive import K_r3
from natmetric.symbolic.natural_metric import ldlt, paper_g1
from natmetric.symbolic.reduction import ldlt_rates, reduce_relaxation

a, b, c = sp.symbols("alpha beta c", real=True)  # c = X'
G_INV = sp.Matrix([[1 + c**2, -c], [-c, 1]])  # (u3) inverted


def test_slope_rates_are_g2_and_g3():
    red = reduce_relaxation(paper_g1(a, b), G_INV, nu=1 / sy.tau)
    assert red.dropped == (0, 0)
    assert compare(sy.tau * red.rates[a], 1 - sy.K * sp.exp(a)).equal
    assert compare(sy.tau * red.rates[b], -b + sy.K * c).equal
    assert compare(red.K_consistent, K_r3(paper_g1(a, b).matrix, G_INV)).equal


def test_residual_vanishes_only_at_r3():
    red = reduce_relaxation(paper_g1(a, b), G_INV)
    K = K_r3(paper_g1(a, b).matrix, G_INV)
    assert compare(red.residual.subs(sy.K, K), 0).equal
    assert not compare(red.residual.subs(sy.K, 1), 0).equal


def test_closed_form_ldlt_rates_match_the_generic_solve_in_2d():
    nat = ldlt(2)
    red = reduce_relaxation(nat, G_INV)
    closed = ldlt_rates(nat, G_INV, K=red.K_consistent)
    for p in nat.params:
        assert compare(red.rates[p].subs(sy.K, red.K_consistent), closed[p]).equal


def test_dimension_mismatch_is_rejected():
    with pytest.raises(LabelCountError, match="g\\^ij is 3x3"):
        reduce_relaxation(ldlt(2), sp.eye(3))
