"""natmetric.sweep: inputs, errors with line numbers, per-case writing and resume."""

import csv

import pytest

from natmetric import NatmetricInputError
from natmetric.cli import main
from natmetric.sweep import cases_from_csv, cases_from_toml, load_cases, preset, run_sweep

SMALL = "h,forcing,yield,t_star,t_end,cells\n1,0.2,0.3,5,10,20\n1,0.4,0.3,5,10,20\n"


def test_csv_cases_are_read(tmp_path):
    p = tmp_path / "c.csv"
    p.write_text(SMALL)
    cases = cases_from_csv(p)
    assert [c.forcing for c in cases] == [0.2, 0.4] and cases[0].cells == 20


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("h,forcing,yield,t_star,t_end\n1,0.2,0.3,5,10\n1,x,0.3,5,10\n", "line 3: not a number"),
        ("h,forcing,yield,t_star,t_end\n1,0.2,0.3,5\n", "line 2: missing value"),
        ("h,forcing,yield,t_star,t_end\n-1,0.2,0.3,5,10\n", "line 2: --h"),
        ("h,forcing,yield,t_star,t_end,colour\n1,0.2,0.3,5,10,red\n", "unknown column"),
        ("h,forcing,yield,t_star,t_end\n1,0.2,0.3,5,10,7\n", "more values than columns"),
        ("", "empty file"),
    ],
)
def test_malformed_csv_is_reported_with_its_line(tmp_path, text, match):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(NatmetricInputError, match=match):
        cases_from_csv(p)


def test_toml_grid_is_the_cartesian_product(tmp_path):
    p = tmp_path / "g.toml"
    p.write_text(
        "[grid]\nh = [1, 2]\nforcing = [0.2, 0.4, 0.5]\nyield = 0.3\nt_star = 5\nt_end = 10\n"
    )
    assert len(cases_from_toml(p)) == 6
    p.write_text("[grid]\nh = [1]\nforcing = [2.0]\nyield = 1.5\nt_star = 5\nt_end = 10\n")
    with pytest.raises(NatmetricInputError, match="grid point 1: --yield"):
        cases_from_toml(p)


def test_presets_and_unknown_preset():
    assert len(preset("paper-quick")) > 10
    assert all(c.forcing < 1 for c in preset("paper"))
    with pytest.raises(NatmetricInputError, match="unknown preset"):
        load_cases("nonsense")


def test_each_case_is_written_and_resume_skips_finished_ones(tmp_path):
    src = tmp_path / "c.csv"
    src.write_text(SMALL)
    out = tmp_path / "out.csv"
    cases = cases_from_csv(src)
    assert run_sweep(cases[:1], out, jobs=1) == 1  # an "interrupted" sweep: one case done
    assert run_sweep(cases, out, jobs=2, resume=True) == 1  # only the other one runs
    with open(out, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert sorted(float(r["forcing"]) for r in rows) == [0.2, 0.4]
    assert {r["regime"] for r in rows} == {"unsteady", "steady-yield"}
    assert run_sweep(cases, out, jobs=1, resume=True) == 0


def test_sweep_cli_and_its_errors(tmp_path, capsys):
    src = tmp_path / "c.csv"
    src.write_text(SMALL)
    out = tmp_path / "o.csv"
    assert main(["sweep", str(src), "--out", str(out), "--jobs", "1", "--quiet"]) == 0
    assert "2 case(s) written" in capsys.readouterr().out
    bad = tmp_path / "b.csv"
    bad.write_text("h,forcing,yield,t_star,t_end\n1,0.2,0.3,50,10\n")
    assert main(["sweep", str(bad), "--out", str(tmp_path / "x.csv")]) == 2
    assert "line 2" in capsys.readouterr().err
    assert not (tmp_path / "x.csv").exists()  # nothing half-written


def test_resume_refuses_a_file_with_other_columns(tmp_path):
    out = tmp_path / "old.csv"
    out.write_text("h,forcing,yield,t_star,t_end\n1,0.2,0.3,5,10\n")
    src = tmp_path / "c.csv"
    src.write_text(SMALL)
    with pytest.raises(NatmetricInputError, match="other columns"):
        run_sweep(cases_from_csv(src), out, jobs=1, resume=True)
