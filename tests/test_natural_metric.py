"""natmetric.natural_metric: (g1), L D L^T for any n_d, and validation of user metrics."""

import pytest
import sympy as sp

from natmetric import DeterminantError, LabelCountError, MetricShapeError, NotSymmetricError
from natmetric.algebra import compare, det_plain
from natmetric.natural_metric import NaturalMetric, ldlt, paper_g1


@pytest.mark.parametrize("n", [1, 2, 3])
def test_ldlt_has_the_right_parameter_count_and_unit_determinant(n):
    nat = ldlt(n)
    assert len(nat.params) == n * (n + 1) // 2 - 1
    assert compare(det_plain(nat.matrix), 1).equal
    assert compare(nat.matrix * nat.inverse, sp.eye(n)).equal


def test_paper_g1_inverse_is_g1_inv():
    a, b = sp.symbols("alpha beta", real=True)
    nat = paper_g1(a, b)
    printed = sp.Matrix([[(1 + b**2) * sp.exp(a), -b], [-b, sp.exp(-a)]])
    assert compare(nat.inverse, printed).equal


def test_user_metric_accepted_when_det_is_one():
    s = sp.Symbol("s", real=True)
    nat = NaturalMetric.from_matrix(sp.Matrix([[1, s], [s, 1 + s**2]]), (s,))
    assert compare(nat.inverse, sp.Matrix([[1 + s**2, -s], [-s, 1]])).equal


def test_non_square_metric_is_rejected():
    with pytest.raises(MetricShapeError, match="square"):
        NaturalMetric.from_matrix(sp.Matrix([[1, 0, 0], [0, 1, 0]]))


def test_non_symmetric_metric_is_rejected_naming_the_entry():
    with pytest.raises(NotSymmetricError, match=r"entry \[0,1\]"):
        NaturalMetric.from_matrix(sp.Matrix([[1, 2], [0, 1]]))


def test_determinant_not_one_is_rejected():
    with pytest.raises(DeterminantError, match="det g_nat = 1"):
        NaturalMetric.from_matrix(sp.Matrix([[2, 0], [0, 1]]))
    s = sp.Symbol("s", real=True)
    with pytest.raises(DeterminantError, match="equals"):
        NaturalMetric.from_matrix(sp.Matrix([[1 + s**2, 0], [0, 1]]), (s,))


def test_dimension_four_is_rejected():
    with pytest.raises(LabelCountError, match="n_d must be 1, 2 or 3"):
        NaturalMetric.from_matrix(sp.eye(4))
