"""natmetric.scenes.drying.study: the memory phase diagram through the sweep machinery."""

from natmetric.cli import main
from natmetric.scenes.drying.study import map_cases, read_map, run_map, scaling


def test_the_quick_map_classifies_and_resumes(tmp_path):
    out = tmp_path / "map.csv"
    cases = map_cases(0.3, 0.01, quick=True)
    done = run_map(cases, out, jobs=2)
    assert done.written == 6 and done.failed == 0
    rows = read_map(out)
    by = {(r["yield"], r["x"]): r for r in rows}
    assert by[(0.3, 0.4)]["regime"] == "no-memory" and by[(0.3, 0.4)]["crack_normal"] == "isotropic"
    assert by[(0.3, 1.5)]["regime"] == "memory" and by[(0.3, 1.5)]["crack_normal"] == "x"
    assert by[(0.1, 2.0)]["regime"] == "no-cracks"  # a weak paste creeps instead of cracking
    again = run_map(cases, out, jobs=2, resume=True)
    assert again.written == 0 and again.already == 6
    assert (tmp_path / "map.csv.json").exists()


def test_the_anisotropy_scales_as_the_square_of_the_yield_stress():
    """(*r): residual alpha ~ (sigma_Y/S)^2, so the stored tension too at fixed x."""
    rows = [{"x": 2.0, "yield": y, "anisotropy_before_drying": 1.8 * y**2} for y in (0.1, 0.2)]
    rows.append({"x": 2.0, "yield": 0.3, "anisotropy_before_drying": 1.8 * 0.09})
    fit = scaling(rows)[2.0]
    assert abs(fit["power"] - 2.0) < 1e-9 and abs(fit["prefactor"] - 1.8) < 1e-9


def test_the_crack_map_command(tmp_path, capsys):
    out, png = tmp_path / "m.csv", tmp_path / "m.png"
    args = ["crack-map", "--strength", "0.3", "--dry-rate", "0.01", "--out", str(out), "--quick",
            "--plot", str(png), "-q", "--jobs", "1"]  # fmt: skip
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "6 case(s) written" in text and "regimes:" in text
    assert png.stat().st_size > 0
    assert main(["crack-map", "--strength", "0.3", "--dry-rate", "0.01", "--out",
                 str(tmp_path / "no" / "m.csv")]) == 2  # fmt: skip
