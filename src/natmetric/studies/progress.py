"""Progress of a long study on stderr: tqdm's bar when tqdm is installed, else a plain one."""

from __future__ import annotations

import sys
from collections.abc import Callable


def text_progress(k: int, n: int) -> None:
    """A one-line progress bar on stderr (redrawn in place on a terminal; in a log
    file, one line per tenth of the study)."""
    width = 30
    filled = width * k // max(1, n)
    if not sys.stderr.isatty():
        if k == n or (10 * k) // max(1, n) > (10 * (k - 1)) // max(1, n):
            sys.stderr.write(f"[{'#' * filled}{'.' * (width - filled)}] {k}/{n}\n")
        return
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {k}/{n}")
    if k == n:
        sys.stderr.write("\n")
    sys.stderr.flush()


def progress_bar(what: str = "cases") -> Callable[[int, int], None]:
    """A ``progress(k, n)`` callback: k of n done.  tqdm's bar when tqdm is installed
    (closed when k reaches n), else :func:`text_progress`."""
    try:
        from tqdm import tqdm
    except ImportError:
        return text_progress
    bar = None

    def update(k: int, n: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=n, unit=what[:-1] if what.endswith("s") else what, file=sys.stderr)
        bar.update(k - bar.n)
        if k >= n:
            bar.close()

    return update
