"""Bad input on every command: exit 2, one line saying what is wrong, nothing written.

The cases are the reproductions of the hostile-input review (the numbers in the
ids), each with the words the error must contain.  Exit 1 is left for failures and
130 for Ctrl-C, so a script can tell them apart.
"""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from natmetric import NatmetricInputError
from natmetric.cli import main
from natmetric.scenes.slope.flow import run_slope
from natmetric.scenes.slope.sweep import cases_from_csv, cases_from_toml
from natmetric.studies.layer import SlopeCase

S = ["slope", "--h", "1", "--forcing", "0.6", "--yield", "0.3", "--t-star", "10", "--t-end", "20"]

REFUSED = {
    "5 h tiny": ([*S, "--h", "1e-300"], "steps"),
    "5 t_end huge": ([*S, "--t-end", "1e308"], "steps"),
    "5 cells huge": ([*S, "--cells", "1000000000"], "--cells must be in"),
    "5 slope3d t_end": (
        ["slope3d", "--forcing", "0.6", "--yield", "0.3", "--t-end", "1e308"],
        "steps",
    ),
    "5 shear rate": (["shear", "--rate", "1e-300"], "steps"),
    "5 brick tilt": (["brick", "--variant", "bingham", "--tilt-rate", "1e-300"], "steps"),
    "6 cfl tiny": ([*S, "--cfl", "1e-9"], "steps"),
    "8 brick tilt huge": (
        ["brick", "--variant", "bingham", "--tilt-rate", "1e300", "--json"],
        "--tilt-rate must be in",
    ),
    "8 brick mu_s": (
        ["brick", "--variant", "unified", "--mu-s", "1e308", "--json"],
        "--mu-s must be in",
    ),
    "10 plot folder": ([*S, "--plot", "nodir/x.png"], "does not exist"),
    "10 plot format": ([*S, "--plot", "x.xyz"], "cannot write .xyz"),
    "11 scheduler": (
        ["sweep", "--preset", "paper-quick", "--out", "o.csv", "--scheduler", "notanaddress"],
        "expected an address",
    ),
    "16 t_star 0": ([*S, "--t-star", "0"], "--t-star (tau0) must be > 0"),
    "16 h huge": ([*S, "--h", "1e308"], "does not resolve the forcing"),
    "17 slope3d plot": (["slope3d", "--plot", "x.png"], "add --table"),
    "17 shear stress+rate": (["shear", "--stress", "0.5", "--rate", "0.1"], "without --rate"),
    "17 shear stress+table": (["shear", "--stress", "0.5", "--table"], "without --rate or --table"),
    "17 derive formats": (["derive", "slope", "--json", "--latex"], "give one"),
    "18 sweep jobs": (
        ["sweep", "--preset", "paper-quick", "--out", "o.csv", "--jobs", "0"],
        "--jobs",
    ),
    "18 verify jobs": (["verify", "--jobs", "0"], "--jobs"),
    "18 paper jobs": (["paper", "--out", "p", "--jobs", "-3"], "--jobs"),
    "19 save empty": (["rheo", "startup", "--save", ""], "--save: an empty value"),
    "19 slope save blank": ([*S, "--save", " "], "--save: an empty value"),
    "19 run save empty": (["run", "shear", "--t-end", "5", "--save", ""], "--save: an empty"),
    "19 paper out empty": (["paper", "--out", ""], "--out: an empty value"),
    "deposit angle": (["deposit", "--angle", "2"], "angle"),
    "deposit strength": (["deposit", "--dry-rate", "0.01", "--strength", "-1"], "strength"),
    "deposit-table cells": (["deposit-table", "--out", "t.csv", "--quick", "--cells", "2"],
                            "cells"),
    "deposit-table t_end": (["deposit-table", "--out", "t.csv", "--t-end", "0"], "--t-end"),
    "deposit no yield": (["deposit", "--yield", "0"], "yield"),
    "supply-cut t_cut": (["deposit", "--history", "supply-cut", "--t-cut", "600", "--t-end",
                          "500"], "--t-cut"),
    "supply-cut t_cut off the samples": (["deposit", "--history", "supply-cut", "--t-cut",
                                          "15", "--t-end", "1000"], "--t-cut"),
    "supply-cut length": (["deposit", "--history", "supply-cut", "--length", "5"], "length"),
    "supply-cut forcing": (["deposit", "--history", "supply-cut", "--gravity", "0.1"],
                           "wall stress"),
    "deposit save suffix": (["deposit", "--save", "d.csv"], ".nc"),
    "deposit wall traction": (["deposit", "--wall-traction", "max"], "--wall-traction"),
    "layer2d ends before the switch-off": (["layer2d", "--cells", "8", "--t-star", "100",
                                            "--t-end", "80"], "after the forcing's switch-off"),
    "deposit plot format": (["deposit", "--plot", "d.xyz"], "cannot write .xyz"),
}


@pytest.mark.parametrize("argv,words", list(REFUSED.values()), ids=list(REFUSED))
def test_bad_input_exits_2_with_one_line_and_writes_nothing(argv, words, tmp_path, capsys,
                                                            monkeypatch):  # fmt: skip
    monkeypatch.chdir(tmp_path)
    code = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert words in err[-1] and "Traceback" not in "\n".join(err)
    assert list(tmp_path.iterdir()) == []  # nothing written


@pytest.mark.parametrize(
    ("name", "content", "words"),
    [
        ("missing.csv", None, "no such file"),
        ("folder.csv", "dir", "is a folder"),
        ("latin.csv", b"h,forcing,yield,t_star,t_end\n1,0.2,0.3,5,10\xe9\n", "not UTF-8"),
        (
            "t.toml",
            "[grid]\nforcing=0.2\nyield=0.3\nt_star=5\nt_end=10\nh = {a = 1}\n",
            "is not a number (dict)",
        ),
        (
            "t.toml",
            "[grid]\nforcing=0.2\nyield=0.3\nt_star=5\nt_end=10\nh = [[1, 2]]\n",
            "is not a number (list)",
        ),
        (
            "t.toml",
            "[grid]\nforcing=0.2\nyield=0.3\nt_star=5\nt_end=10\nh = 1979-05-27\n",
            "is not a number (date)",
        ),
        (
            "t.toml",
            "[grid]\nh = true\nforcing=0.2\nyield=0.3\nt_star=5\nt_end=10\n",
            "is not a number (bool)",
        ),
        ("t.toml", "[grid]\nh = []\n", "has no values"),
        ("c.csv", "h,forcing,yield,t_star,t_end,cells\n1,0.2,0.3,5,10,inf\n", "not a finite"),
        ("c.csv", "h,forcing,yield,t_star,t_end,cells\n1,0.2,0.3,5,10,45.9\n", "not an integer"),
        ("c.csv", "h,h,forcing,yield,t_star,t_end\n1,2,0.2,0.3,5,10\n", "given twice"),
    ],
    ids=[
        "9 missing",
        "9 folder",
        "9 latin-1",
        "9 toml table",
        "9 toml nested",
        "9 toml date",
        "15 toml bool",
        "15 toml empty",
        "9 cells inf",
        "15 cells 45.9",
        "15 header h,h",
    ],
)
def test_input_files_are_refused_in_one_line(tmp_path, capsys, name, content, words):
    path = tmp_path / name
    if content == "dir":
        path.mkdir()
    elif isinstance(content, bytes):
        path.write_bytes(content)
    elif content is not None:
        path.write_text(content)
    assert main(["sweep", str(path), "--out", str(tmp_path / "o.csv")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0], err
    assert not (tmp_path / "o.csv").exists()


def test_a_byte_order_mark_is_accepted(tmp_path):
    """Reproduction 15: spreadsheets write one."""
    path = tmp_path / "bom.csv"
    path.write_bytes(b"\xef\xbb\xbfh,forcing,yield,t_star,t_end\n1,0.2,0.3,5,10\n")
    assert cases_from_csv(path)[0].h == 1.0


@pytest.mark.parametrize(
    "out",
    ["missing/o.csv", "folder", "file.txt/o.csv"],
    ids=["no folder", "a folder", "under a file"],
)
def test_output_paths_are_checked_before_anything_runs(tmp_path, capsys, out):
    """Reproduction 10."""
    (tmp_path / "folder").mkdir()
    (tmp_path / "file.txt").write_text("x")
    argv = ["sweep", "--preset", "paper-quick", "--out", str(tmp_path / out)]
    assert main(argv) == 2
    assert "--out" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt", "folder"]


def test_paper_refuses_an_output_that_is_a_file(tmp_path, capsys):
    (tmp_path / "f").write_text("x")
    assert main(["paper", "--out", str(tmp_path / "f")]) == 2
    assert "is a file" in capsys.readouterr().err


def test_the_python_api_checks_types():
    """Reproduction 19; the library names parameters as Python does, the CLI as flags."""
    with pytest.raises(NatmetricInputError, match=r"^forcing must be a number") as err:
        SlopeCase(h=1, forcing="0.6", yield_=0.3)
    assert err.value.parameters == ("forcing",)
    with pytest.raises(NatmetricInputError, match=r"^h must be a number"):
        SlopeCase(h=True, forcing=0.6, yield_=0.3)
    with pytest.raises(NatmetricInputError, match=r"^yield_ \(sigma_Y/S\) must be in"):
        SlopeCase(h=1, forcing=0.6, yield_=1.2)
    case = SlopeCase(h=np.float64(1), forcing=0.6, yield_=0.3, t_star=5, t_end=10,
                     cells=np.int64(45))  # fmt: skip
    assert case.cells == 45 and type(case.cells) is int
    for times in ((-5.0,), (1e9,), ("1",)):
        with pytest.raises(NatmetricInputError, match="snapshot"):
            run_slope(case, snapshot_times=times)


@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(st.text(alphabet="hforcingyieldtsaenc_,.0123456789-+e\n \"'x", max_size=120))
def test_any_csv_text_is_read_or_refused_with_a_clear_error(tmp_path, capsys, text):
    """Property: a sweep file gives cases, or exit 2 with one line and nothing written."""
    path = tmp_path / "c.csv"
    path.write_text(text)
    try:
        cases_from_csv(path)
    except NatmetricInputError as exc:
        assert "\n" not in str(exc)
        capsys.readouterr()
        assert main(["sweep", str(path), "--out", str(tmp_path / "o.csv")]) == 2
        assert len(capsys.readouterr().err.strip().splitlines()) == 1
        assert sorted(p.name for p in tmp_path.iterdir()) == ["c.csv"]


@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(st.dictionaries(
    st.sampled_from(["h", "forcing", "yield", "t_star", "t_end", "cells", "cfl", "x"]),
    st.one_of(st.floats(allow_nan=True), st.integers(-10**30, 10**30), st.booleans(),
              st.text(max_size=5), st.lists(st.integers(), max_size=2)),
    max_size=7,
))  # fmt: skip
def test_any_toml_grid_is_read_or_refused_with_a_clear_error(tmp_path, grid):
    path = tmp_path / "g.toml"
    path.write_text("[grid]\n" + "".join(f"{k} = {_toml(v)}\n" for k, v in grid.items()))
    try:
        cases_from_toml(path)
    except NatmetricInputError as exc:
        assert "\n" not in str(exc)


def _toml(v) -> str:
    """A TOML literal for a value hypothesis drew."""
    import json

    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return (
            "nan" if v != v else ("inf" if v > 0 else "-inf") if abs(v) == float("inf") else repr(v)
        )
    return json.dumps(v)


def test_ctrl_c_stops_a_run_within_a_second_with_exit_130(tmp_path):
    """Reproduction 6: a long run stops at once, without a traceback."""
    argv = [sys.executable, "-m", "natmetric", "slope", "--h", "8", "--forcing", "0.6",
            "--yield", "0.3", "--t-star", "20000", "--t-end", "40000",
            "--cells", "400"]  # fmt: skip
    # the kernel compiled into numba's cache first (a fresh checkout compiles it on first
    # use, and Ctrl-C is about a run that integrates, not one that compiles)
    subprocess.run([*argv[:-6], "--t-star", "1", "--t-end", "2", "--cells", "400"],
                   capture_output=True, check=True, cwd=tmp_path)  # fmt: skip
    # as from a terminal: Ctrl-C's default disposition, whatever this process inherited
    # (a shell that starts jobs in the background has them ignore it)
    proc = subprocess.Popen(argv, stderr=subprocess.PIPE, text=True, cwd=tmp_path,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(8.0)  # imports and the kernel load (from the cache); then it integrates for minutes
    assert proc.poll() is None
    t0 = time.monotonic()
    os.kill(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=30)
    assert time.monotonic() - t0 < 1.0
    assert proc.returncode == 130 and "Traceback" not in err
    assert err.strip() == "natmetric slope: interrupted"
    assert list(Path(tmp_path).iterdir()) == []


@pytest.fixture
def unwritable(tmp_path) -> Path:
    """A folder this process cannot create a file in (permission bits do not stop root:
    then a read-only system folder, where there is one)."""
    from natmetric.studies.dataset import writable

    folder = tmp_path / "read-only"
    folder.mkdir()
    folder.chmod(0o500)
    if writable(folder):
        folder = Path("/sys/kernel")
        if not folder.is_dir() or writable(folder):
            pytest.skip("no folder this process cannot write to")
    return folder


@pytest.mark.parametrize(
    "argv",
    [[*S], ["rheo", "startup", "--t-end", "5"], ["rheo", "laos", "--amplitudes", "0.1"],
     ["crack-map", "--quick", "--strength", "0.3", "--dry-rate", "0.01", "--out", "m.csv"]],
    ids=["slope", "rheo", "rheo laos", "crack-map"],
)  # fmt: skip
def test_a_plot_into_an_unwritable_directory_is_refused_before_the_run(
    argv, unwritable, tmp_path, capsys, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    code = main([*argv, "--plot", str(unwritable / "fig.png")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "is not writable" in err[0], err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["read-only"]  # nothing ran


@pytest.mark.parametrize(
    "argv,words",
    [(["sweep", "--preset", "paper-quick", "--out", "X.parquet", "--parquet", "X.parquet"],
      "--out and --parquet are the same file"),
     (["sweep", "--preset", "paper-quick", "--out", "o.csv", "--parquet", "o.csv.sqlite"],
      "the sweep's store and --parquet"),
     (["crack-map", "--quick", "--strength", "0.3", "--dry-rate", "0.01", "--out", "m.png",
       "--plot", "m.png"], "--out and --plot are the same file"),
     ([*S, "--plot", "r.png", "--save", "./r.png"], "--plot and --save are the same file"),
     (["rheo", "laos", "--plot", "l.png", "--save", "l_lissajous.png"],
      "the Lissajous figure and --save")],
    ids=["sweep out parquet", "sweep store parquet", "crack-map out plot", "slope plot save",
         "laos lissajous save"],
)  # fmt: skip
def test_two_outputs_on_one_path_are_refused(argv, words, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0], err
    assert list(tmp_path.iterdir()) == []


def test_the_pyarrow_check_comes_before_the_sweep_and_names_the_extra(tmp_path, capsys,
                                                                      monkeypatch):  # fmt: skip
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # as if it were not installed
    argv = ["sweep", "--preset", "paper-quick", "--out", str(tmp_path / "o.csv"),
            "--parquet", str(tmp_path / "o.parquet")]  # fmt: skip
    t0 = time.monotonic()
    assert main(argv) == 2
    assert time.monotonic() - t0 < 5  # not after the sweep
    err = capsys.readouterr().err.strip()
    assert err == ("natmetric sweep: error: --parquet needs pyarrow: "
                   "pip install 'natmetric[parquet]'")  # fmt: skip
    assert list(tmp_path.iterdir()) == []


def test_python_api_errors_name_the_parameter_instead_of_raising_raw(tmp_path, monkeypatch):
    """nm.sweep([1, 2, 3]) and nm.to_netcdf({}, ...) raised AttributeError, and
    nm.load_results("missing") FileNotFoundError."""
    import natmetric as nm

    monkeypatch.chdir(tmp_path)
    for call, name in ((lambda: nm.sweep([1, 2, 3]), "cases"),
                       (lambda: nm.sweep("paper-quick"), "cases"),
                       (lambda: nm.to_netcdf({}, "x.nc"), "ds"),
                       (lambda: nm.load_results("missing"), "path")):  # fmt: skip
        with pytest.raises(NatmetricInputError) as err:
            call()
        assert err.value.parameters == (name,) and name in str(err.value)
    assert list(tmp_path.iterdir()) == []
