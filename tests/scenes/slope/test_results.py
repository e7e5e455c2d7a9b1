"""Sweep results as a typed DataFrame, with their metadata beside the CSV and in Parquet."""

import json

import pandas as pd
import pytest

import natmetric as nm
from natmetric.cli import main
from natmetric.errors import NatmetricInputError
from natmetric.scenes.slope.sweep import COLUMNS

CASES = [nm.SlopeCase(h=1, forcing=f, yield_=0.3, t_star=5, t_end=10, cells=20)
         for f in (0.1, 0.2, 0.4)]  # fmt: skip


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "s.csv"
    return out, nm.sweep(CASES, out, jobs=1)


def test_the_frame_is_typed_and_in_the_order_written(swept):
    out, table = swept
    assert list(table.columns) == list(COLUMNS) and len(table) == 3
    assert table["cells"].dtype == "Int64" and table["steps"].dtype == "Int64"
    assert table["full_run"].dtype == "boolean" and not table["full_run"].any()  # settled
    assert table["status"].dtype == "string" and (table["status"] == "ok").all()
    assert table["forcing"].tolist() == [0.1, 0.2, 0.4] and table["h"].dtype == float
    assert table["regime"].tolist() == ["elastic", "unsteady", "steady-yield"]
    pd.testing.assert_frame_equal(nm.load_results(out), table)


def test_metadata_is_written_beside_the_csv_and_read_into_attrs(swept):
    out, table = swept
    meta = json.loads((out.parent / "s.csv.json").read_text())
    assert meta["natmetric_version"] == nm.__version__ and meta["cases"] == 3
    assert meta["columns"]["t_star"] == "tau0" and meta["settle"] is True
    assert table.attrs["scene"] == "slope"


def test_parquet_keeps_the_types_and_the_metadata(swept, tmp_path):
    _, table = swept
    path = nm.to_parquet(table, tmp_path / "s.parquet")
    back = pd.read_parquet(path)
    pd.testing.assert_frame_equal(back, table, check_dtype=False)
    assert back["cells"].dtype == "Int64" and back.attrs["natmetric_version"] == nm.__version__
    with pytest.raises(NatmetricInputError, match=r"\.parquet"):
        nm.to_parquet(table, tmp_path / "s.csv")


def test_a_sweep_without_an_output_leaves_no_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    table = nm.sweep(CASES[:1], jobs=1, settle=False)
    assert table["full_run"].tolist() == [True] and list(tmp_path.iterdir()) == []


def test_the_cli_writes_parquet(tmp_path):
    src = tmp_path / "c.csv"
    src.write_text("h,forcing,yield,t_star,t_end,cells\n1,0.2,0.3,5,10,20\n")
    out, pq = tmp_path / "o.csv", tmp_path / "o.parquet"
    assert main(["sweep", str(src), "--out", str(out), "--parquet", str(pq), "-q"]) == 0
    assert len(pd.read_parquet(pq)) == 1
    assert main(["sweep", str(src), "--out", str(out), "--parquet", str(tmp_path / "o.txt")]) == 2
