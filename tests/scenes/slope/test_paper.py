"""`natmetric paper --quick`: the figures and CSV files are made and the comparison printed."""

import re

from natmetric.cli import main


def test_paper_quick_writes_figures_and_reports(tmp_path, capsys):
    assert main(["paper", "--out", str(tmp_path), "--quick", "--jobs", "2"]) == 0
    for name in (
        "fig_e.png",
        "fig_e.csv",
        "fig_a1.png",
        "fig_a1.csv",
        "fig_a2.png",
        "fig_a2.csv",
        "sweep.csv",
    ):
        assert (tmp_path / name).stat().st_size > 0, name
        if name.endswith(".csv"):  # the version and what the file holds, beside it
            assert '"natmetric_version"' in (tmp_path / f"{name}.json").read_text(), name
    out = capsys.readouterr().out
    assert "zeta_Y analytic (paper 2.58): 2.58" in out
    assert not re.search(r"issue|goal", out, re.I)  # it speaks of the paper, not the project
    assert "max |deviation from (*r)| there" in out
    # Fig. A1's bound, on the computed CSV: every steady flow within 1 % of (z4)
    from natmetric.scenes.slope.sweep import read_results

    rows = read_results(tmp_path / "fig_a1.csv")
    steady = [r for r in rows if r["wall_steady"] and r["flow_steady"]]
    assert steady and all(abs(r["wall_deviation"]) < 0.01 for r in steady)
