"""The README's Python quickstart and the scene guide's example run as written and print
what they say."""

import contextlib
import io
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
README = ROOT / "README.md"


def _block(text: str, heading: str) -> str:
    section = text.split(heading, 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_python_quickstart_runs_as_a_script_without_a_main_guard(tmp_path):
    """Saved as qs.py and run with ``python qs.py``, the way a user would: the sweep's workers
    must not run the script again (it has no ``if __name__ == "__main__":`` guard), and it
    prints what the README says within 30 s."""
    import time

    code = _block(README.read_text(), "## Quickstart: Python")
    assert "__main__" not in code
    script = tmp_path / "qs.py"
    script.write_text(code)
    env = {**os.environ, "MPLBACKEND": "Agg"}
    t0 = time.monotonic()
    done = subprocess.run([sys.executable, "qs.py"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)  # fmt: skip
    wall = time.monotonic() - t0
    assert done.returncode == 0, done.stderr
    assert wall < 30, f"{wall:.0f} s"
    # every "# ..." line after a print is what that print says
    said = [ln[2:] for ln in code.splitlines() if re.match(r"# \S", ln) and "(" not in ln]
    printed = done.stdout.splitlines()
    assert said == [printed[0], printed[-1]] and len(printed) == 3  # each print once
    assert (tmp_path / "run.nc").stat().st_size > 0
    assert (tmp_path / "alpha_spacetime.png").stat().st_size > 0


def test_the_write_your_own_scene_example_runs_as_written():
    code = _block((ROOT / "docs/guide/scenes.md").read_text(), "# Write your own scene")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "scenes.md", "exec"), {})
    status, regime, n1 = out.getvalue().split()
    assert (status, regime) == ("ok", "steady")
    assert n1.startswith("0.8287")


@pytest.mark.slow
def test_the_examples_of_every_scene_field_run_and_print_what_they_say():
    """The column (schedule=, depth=, boundary=, initial=, ...), the imposed stress (held=,
    SOLVED) and the drying (contraction=) of the scene guide run as written, and the
    guide's examples give every field of a Scene."""
    import dataclasses

    import natmetric as nm

    guide = (ROOT / "docs/guide/scenes.md").read_text()
    text = guide.split("## Every field of a Scene", 1)[1]
    code = "\n".join(re.findall(r"```python\n(.*?)```", text, re.S)[:2])
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "scenes.md", "exec"), {})
    said = [ln.split("# ", 1)[1] for ln in code.splitlines() if ln.startswith("print(")]
    assert out.getvalue().splitlines() == said
    every = "\n".join(re.findall(r"```python\n(.*?)```", guide, re.S))
    missing = [f.name for f in dataclasses.fields(nm.Scene) if f"{f.name}=" not in every]
    assert not missing, missing
