"""natmetric.derivations.harness: checks fail loudly on a mismatch and on a crash."""

import pytest
import sympy as sp
from natmetric.derivations.harness import CheckFailed, Printer, Record, Topic

x = sp.Symbol("x")


def test_expect_raises_on_a_mismatch_and_records_the_method():
    rec = Record()
    rec.expect(sp.sin(x) ** 2 + sp.cos(x) ** 2, 1, "pythagoras")
    assert "pythagoras" in rec.methods[0]
    with pytest.raises(CheckFailed, match="differs"):
        rec.expect(x**2, x**2 + sp.Rational(1, 10**20) * x, "tiny change", method="numeric")


def test_expect_differs_raises_when_a_broken_law_is_not_rejected():
    rec = Record()
    rec.expect_differs(x, x + 1, "different")
    with pytest.raises(CheckFailed, match="NOT rejected"):
        rec.expect_differs(x, x, "same")


def test_a_failing_or_crashing_check_is_reported_and_sets_the_exit_status(capsys):
    topic = Topic("demo", "demo topic")

    @topic.check("(ok)", "passes")
    def ok(rec):
        rec.expect(x, x, "x = x")

    @topic.check("(bad)", "fails")
    def bad(rec):
        rec.expect(x, 2 * x, "x = 2x")

    @topic.check("(crash)", "crashes")
    def crash(rec):
        raise ZeroDivisionError("boom")

    results = topic.run(Printer(show=False))
    assert [r.passed for r in results] == [True, False, False]
    assert topic.main() == 1
    out = capsys.readouterr().out
    assert "[FAIL] (bad)" in out and "ZeroDivisionError" in out
