"""The README's Python example of a user scene runs as written and prints what it says."""

import contextlib
import io
import re
from pathlib import Path

README = Path(__file__).parent.parent / "README.md"


def test_the_write_your_own_scene_example_runs_as_written():
    text = README.read_text()
    section = text.split("## Write your own scene", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {})
    status, regime, n1 = out.getvalue().split()
    assert (status, regime) == ("ok", "steady")
    assert n1.startswith("0.8287")
