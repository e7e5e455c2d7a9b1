"""The figures the documentation shows: every one in the gallery with the command that
draws it, each drawn with a clean layout, and every timing of the pages the measured one.

The gallery test runs each figure's command again: its quick variant where the full
one takes long (the paper's sweep as ``--quick``, the crack maps as ``--quick``, the
3-D table on a short run, the fit on the flow curve alone, the shaken layer's quick
preset), the command itself where it is quick, and ``--help`` for the convergence
study, whose figure is checked on a small study instead.  Every figure a command
draws goes through :func:`natmetric.studies.figures.layout_problems`: no text outside
the canvas or past its Axes' frame, none and no data under a legend.  The check is
shown to fail on figures made to overlap.
"""

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from natmetric.studies.figures import layout_problems

ROOT = Path(__file__).parent.parent.parent
spec = importlib.util.spec_from_file_location("timings", ROOT / "tools/timings.py")
timings = importlib.util.module_from_spec(spec)
sys.modules["timings"] = timings  # a dataclass looks its module up
spec.loader.exec_module(timings)
IMAGE = re.compile(r"!\[[^\]]*\]\((?:\.\./|docs/)?(fig_[\w.-]+\.png)\)")


def _shown_figures() -> set[str]:
    pages = [ROOT / "README.md", *(ROOT / "docs").rglob("*.md")]
    return {m for p in pages if p.name != "gallery.md" for m in IMAGE.findall(p.read_text())}


def test_every_figure_the_pages_show_is_in_the_gallery_with_its_command():
    in_gallery = {fig for _, fig, _ in timings.GALLERY}
    assert _shown_figures() <= in_gallery
    for _, fig, name in timings.GALLERY:
        command = timings.COMMANDS[name]
        assert (ROOT / "docs" / fig).exists(), fig
        assert fig in {Path(f).name for f in command.figures} or any(
            fig in a for a in command.argv), f"{name} does not draw {fig}"  # fmt: skip


def test_every_timing_of_the_pages_is_the_measured_one():
    assert timings.problems() == []


#: a timing written by hand: a number of seconds outside the markers
BY_HAND = re.compile(r"\b(about|in|takes?|took)\s+\d+(\.\d+)?\s*(s|seconds)\b|\d+-second"
                     r"|\b\d+(\.\d+)?\s+to\s+\d+(\.\d+)?\s*s\b")


def test_no_timing_is_written_by_hand():
    hits = []
    for page in timings.PAGES:
        text = timings.MARKER.sub("", page.read_text(encoding="utf-8"))
        hits += [f"{page.name}: {m.group(0)}" for m in BY_HAND.finditer(text)]
    assert not hits, hits


def test_the_timing_check_catches_a_stale_number(tmp_path, monkeypatch):
    page = tmp_path / "page.md"
    page.write_text("The fit takes <!-- time:fit -->1.0 s<!-- /time -->.\n")
    monkeypatch.setattr(timings, "PAGES", (page,))
    monkeypatch.setattr(timings, "GALLERY_PAGE", ROOT / "docs/gallery.md")
    found = timings.problems()
    assert len(found) == 1 and "fit says '1.0 s'" in found[0]


class Drawn:
    """The figures saved while a command runs (Figure.savefig recorded)."""

    def __init__(self, monkeypatch):
        self.figures: list[tuple[str, Figure]] = []
        save = Figure.savefig

        def record(fig, path, *args, **kwargs):
            # a figure is written to a temporary name and renamed: record the final one
            final = re.sub(r"^\.(.+)\.\d+\.tmp(\.\w+)$", r"\1\2", Path(path).name)
            self.figures.append((str(Path(path).with_name(final)), fig))
            return save(fig, path, *args, **kwargs)

        monkeypatch.setattr(Figure, "savefig", record)


QUICK = sorted({name for _, _, name in timings.GALLERY if timings.COMMANDS[name].quick != ()})


@pytest.mark.slow
@pytest.mark.parametrize("name", QUICK)
def test_each_gallery_command_draws_its_figures_with_a_clean_layout(name, tmp_path, monkeypatch,
                                                                    capsys):  # fmt: skip
    from natmetric.cli import main

    command = timings.COMMANDS[name]
    argv = command.quick or command.argv
    args = [a.format(out=tmp_path, fit="") for a in argv]
    drawn = Drawn(monkeypatch)
    monkeypatch.chdir(ROOT)
    if args[0] == "python":  # the shaken layer's script: its figure again from its table
        done = subprocess.run([sys.executable, *args[1:]], cwd=ROOT, capture_output=True,
                              text=True, timeout=600)  # fmt: skip
        assert done.returncode == 0, done.stderr
        from natmetric.scenes.slope.figures import fig_shake
        from natmetric.scenes.slope.sweep import read_results

        fig_shake(read_results(tmp_path / "fig_shake.csv")).savefig(tmp_path / "fig_shake.png")
    else:
        assert main(args[1:]) in (0, 3)  # 3: fit's verdict on data the model did not make
    capsys.readouterr()
    figures = {Path(f).name for f in command.figures} | {
        Path(a).name for a in args if a.endswith(".png")}  # fmt: skip
    assert {Path(p).name for p, _ in drawn.figures} >= figures - {"fig_shake.csv"}
    for path, fig in drawn.figures:
        assert layout_problems(fig) == [], path


def test_the_commands_checked_by_their_help_still_parse():
    for name in sorted({n for _, _, n in timings.GALLERY if timings.COMMANDS[n].quick == ()}):
        argv = timings.COMMANDS[name].argv
        done = subprocess.run([sys.executable, "-m", "natmetric", argv[1], "--help"],
                              capture_output=True, text=True, timeout=120)  # fmt: skip
        assert done.returncode == 0 and argv[1] in done.stdout


def test_the_convergence_figure_has_a_clean_layout():
    from natmetric.scenes.slope.convergence import study
    from natmetric.scenes.slope.figures import fig_convergence

    assert layout_problems(fig_convergence(study(cells=(10, 20), ref_cells=40))) == []


def test_the_layout_check_fails_on_figures_made_to_overlap():
    x = np.linspace(0, 1, 50)
    fig = Figure(figsize=(4, 3), layout="tight")
    ax = fig.subplots()
    ax.plot(x, x, label="data")
    ax.legend(loc="center")
    assert any("runs under a legend" in p for p in layout_problems(fig))

    fig = Figure(figsize=(4, 3), layout="tight")
    ax = fig.subplots()
    ax.plot(x, x)
    ax.annotate("4e+02", (1.0, 0.5), xytext=(4, 0), textcoords="offset points")
    assert any("runs past the frame" in p for p in layout_problems(fig))

    fig = Figure(figsize=(4, 3))  # no layout engine: a long label leaves the canvas
    ax = fig.subplots()
    ax.plot(x, x)
    ax.set_ylabel("a label far too long to fit beside the axes of this small figure " * 3)
    ax.set_xlabel("x", labelpad=200)
    assert any("past the canvas" in p for p in layout_problems(fig))

    fig = Figure(figsize=(4, 3), layout="tight")
    ax = fig.subplots()
    ax.plot(x[:5], x[:5], label="a short line")
    ax.set_xlim(0, 1)
    ax.legend(loc="lower left")
    ax.text(0.02, 0.04, "a note under the legend", transform=ax.transAxes)
    assert any("lies under a legend" in p for p in layout_problems(fig))
    clean = Figure(figsize=(4, 3), layout="tight")
    ax = clean.subplots()
    ax.plot(x, x, label="data")
    ax.legend(loc="upper left")
    assert layout_problems(clean) == []


def _one(**kw):
    fig = Figure(figsize=(4, 3), layout="tight", **kw)
    return fig, fig.subplots()


@pytest.mark.parametrize("draw,words", [
    (lambda ax, x: ax.fill_between(x, 0, 1, label="a band"), "shapes 'a band' lie under"),
    (lambda ax, x: ax.imshow(np.outer(x, x)), "lies under a legend"),
    (lambda ax, x: ax.errorbar([0.5], [0.5], yerr=[0.4], fmt="none"), "lie under a legend"),
    (lambda ax, x: ax.vlines([0.5], 0.1, 0.9, label="marks"), "shapes 'marks' lie under"),
    (lambda ax, x: ax.text(0.3, 0.3, "a note right on the line", fontsize=14),
     "lies on the line"),
    (lambda ax, x: (ax.text(0.5, 0.1, "first note"), ax.text(0.52, 0.1, "second note")),
     "the texts 'first note' and 'second note' overlap"),
], ids=["fill", "image", "error bars", "vlines", "label on a line", "text on text"])  # fmt: skip
def test_the_layout_check_sees_shapes_images_and_texts_that_collide(draw, words):
    x = np.linspace(0, 1, 50)
    fig, ax = _one()
    ax.plot(x, x, label="data") if "note" in words or "line" in words else ax.plot(
        [0, 0.05], [0, 0.05], label="a corner")  # fmt: skip
    draw(ax, x)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    if "note" not in words and "line" not in words:
        ax.legend(loc="center")
    assert any(words in p for p in layout_problems(fig)), layout_problems(fig)


def test_the_layout_check_sees_axes_over_axes_and_labels_over_the_next_axes():
    x = np.linspace(0, 1, 50)
    fig = Figure(figsize=(4, 3))
    a, b = fig.add_axes([0.15, 0.15, 0.6, 0.6]), fig.add_axes([0.35, 0.35, 0.6, 0.6])
    a.plot(x, x)
    b.plot(x, x)
    assert any("overlap" in p and "Axes" in p for p in layout_problems(fig))
    fig = Figure(figsize=(6, 3))
    for ax in fig.subplots(1, 2, gridspec_kw={"wspace": 0.02, "left": 0.2}):
        ax.plot(x * 1e5, x * 1e5)
    assert any(p.startswith("the texts") for p in layout_problems(fig))
    clean = Figure(figsize=(6, 3), layout="tight")
    a, b = clean.subplots(1, 2)
    a.plot(x, x)
    b.plot(x, x)
    b.twinx().plot(x, 1 - x)
    assert layout_problems(clean) == []
