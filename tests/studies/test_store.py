"""natmetric.studies.store: exact keys, one row per case, one writer, atomic CSV."""

import csv
import sqlite3

import pytest

from natmetric.studies.store import (
    ERROR,
    StoreBusyError,
    SweepStore,
    case_key,
    store_path,
    write_csv_atomic,
)


def test_keys_keep_every_digit_and_every_setting():
    assert case_key({"h": 1.0}) != case_key({"h": 1.0000000001})
    assert case_key({"h": 1.0, "cells": 45}) != case_key({"h": 1.0, "cells": 90})
    assert case_key({"a": 1.0, "b": 2.0}) == case_key({"b": 2.0, "a": 1.0})
    with pytest.raises(ValueError, match="finite"):
        case_key({"h": float("nan")})


def test_a_case_is_stored_once_and_an_error_is_replaced_by_its_result(tmp_path):
    with SweepStore(tmp_path / "s.sqlite") as store:
        store.put("k", {"x": 1.0}, ERROR, "boom")
        assert store.finished() == set() and store.count() == 1
        store.put("k", {"x": 2.0})
        store.put("k", {"x": 3.0})  # a finished case is never replaced
        assert list(store.rows(["k", "missing"])) == [{"x": 2.0}]
        assert store.count() == 1
    with sqlite3.connect(tmp_path / "s.sqlite") as db:  # committed: another reader sees it
        assert db.execute("SELECT COUNT(*) FROM cases").fetchone() == (1,)


def test_a_second_writer_is_refused_and_the_lock_goes_with_its_process(tmp_path):
    path = tmp_path / "s.sqlite"
    first = SweepStore(path)
    first.lock()
    second = SweepStore(path)
    with pytest.raises(StoreBusyError, match="in use by another sweep"):
        second.lock()
    first.close()  # the holder ends: the store is free
    second.lock()
    second.close()


def test_a_file_that_is_not_a_store_is_refused(tmp_path):
    bad = tmp_path / "x.sqlite"
    bad.write_text("not a database at all" * 100)
    with pytest.raises(ValueError, match="not a natmetric sweep store"):
        SweepStore(bad)


def test_the_csv_is_replaced_whole_or_not_at_all(tmp_path):
    out = tmp_path / "o.csv"
    assert write_csv_atomic(out, ("a", "b"), [{"a": 1, "b": None}]) == 1
    before = out.read_text()

    def rows():
        yield {"a": 2, "b": 3}
        raise RuntimeError("the exporter dies half way")

    with pytest.raises(RuntimeError):
        write_csv_atomic(out, ("a", "b"), rows())
    assert out.read_text() == before  # the old file, untouched
    assert list(tmp_path.iterdir()) == [out]  # no temporary file left behind
    assert list(csv.DictReader(out.open())) == [{"a": "1", "b": ""}]


def test_the_store_lives_next_to_the_csv(tmp_path):
    assert store_path(tmp_path / "r.csv") == tmp_path / "r.csv.sqlite"
