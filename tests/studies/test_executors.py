"""natmetric.studies.executors: failures stay with their case, dead workers are known."""

import functools
import operator
import os
import signal
import time

import pytest

from natmetric.studies.executors import check_jobs, guarded, jobs_arg, run_local


def test_a_failing_case_is_reported_with_its_error_and_the_others_go_on():
    got = {}
    todo = [("a", 2.0), ("b", 0.0), ("c", 4.0)]  # 1/0 raises
    run_local(todo, functools.partial(operator.truediv, 1.0),
              lambda k, row, err: got.setdefault(k, (row, err)), jobs=2)  # fmt: skip
    assert got["a"] == (0.5, None) and got["c"] == (0.25, None)
    assert got["b"][0] is None and got["b"][1].startswith("ZeroDivisionError")


def test_a_case_that_kills_its_worker_every_time_is_an_error_and_no_other_is():
    got = {}
    # os.kill(os.getpid(), SIGKILL) kills the worker that runs it; the others finish
    todo = [("ok1", 1.0), ("dies", None), ("ok2", 2.0)]

    task = functools.partial(_kill_or_return)
    run_local(todo, task, lambda k, row, err: got.setdefault(k, (row, err)), jobs=2, retries=1)
    assert got["ok1"] == (1.0, None) and got["ok2"] == (2.0, None)
    assert got["dies"][0] is None and "died 2 times" in got["dies"][1]


def _kill_or_return(x):
    if x is None:
        os.kill(os.getpid(), signal.SIGKILL)
    return x


def _pid_of_worker(x):
    return {"case": x, "pid": os.getpid()}


def test_a_worker_that_dies_between_two_cases_is_replaced_and_no_case_is_lost():
    """The worker is killed after it reported and before it gets its next case: sending
    to it fails (a broken pipe), and the case goes to a new worker, counted once."""
    got: dict = {}

    def report(key, row, err):
        if not got:  # the first report: kill its worker, and wait until it is reaped
            os.kill(row["pid"], signal.SIGKILL)
            for _ in range(500):
                try:
                    os.kill(row["pid"], 0)
                except ProcessLookupError:
                    break
                time.sleep(0.01)
        got.setdefault(key, []).append((row and row["case"], err))

    todo = [(str(k), k) for k in range(6)]
    run_local(todo, _pid_of_worker, report, jobs=1, retries=0)
    assert got == {str(k): [(k, None)] for k in range(6)}


def test_guarded_turns_an_exception_into_one_line():
    row, err = guarded(lambda c: {}["missing"], None)
    assert row is None and err == "KeyError: 'missing'"


@pytest.mark.parametrize("bad", [0, -3, True, 1.5, "2"])
def test_jobs_is_a_positive_integer(bad):
    with pytest.raises(ValueError, match="jobs must"):
        check_jobs(bad)
    assert check_jobs(2) == 2 and jobs_arg("3") == 3
