"""The documentation site builds strictly (a warning is an error), and the strict build
catches what it guards against: a broken link."""

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parent.parent.parent


def _build(root: Path, site: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(root / "mkdocs.yml"),
         "-d", str(site)],
        capture_output=True, text=True, timeout=300, env={"NO_MKDOCS_2_WARNING": "1",
                                                        "PATH": "/usr/bin:/bin"},
    )  # fmt: skip


def test_the_site_builds_strictly_with_its_api_reference(tmp_path):
    done = _build(ROOT, tmp_path / "site")
    assert done.returncode == 0, done.stderr
    api = (tmp_path / "site/api/index.html").read_text()
    for name in ("run_slope", "history_every", "load_results", "spacetime", "Scene", "derive"):
        assert name in api, name


def _site_copy(tmp_path) -> Path:
    """What the site is built from, copied: the docs, the sources its API pages read, the
    tools its hooks import, the config and the README (the snippets the home page takes)."""
    copy = tmp_path / "repo"
    shutil.copytree(ROOT / "docs", copy / "docs")
    shutil.copytree(ROOT / "src", copy / "src", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "tools", copy / "tools")
    shutil.copy(ROOT / "mkdocs.yml", copy / "mkdocs.yml")
    shutil.copy(ROOT / "README.md", copy / "README.md")
    return copy


def test_a_broken_link_fails_the_strict_build(tmp_path):
    copy = _site_copy(tmp_path)
    page = copy / "docs/guide/results.md"
    page.write_text(page.read_text() + "\nSee [the missing page](missing.md).\n")
    done = _build(copy, tmp_path / "site")
    assert done.returncode != 0 and "missing.md" in done.stderr


def test_a_scenes_page_joins_the_user_guide_without_an_edit_of_the_config(tmp_path):
    copy = _site_copy(tmp_path)
    (copy / "docs/scenes").mkdir(exist_ok=True)
    (copy / "docs/scenes/a_new_scene.md").write_text("# A new scene\n\nIts page.\n")
    done = _build(copy, tmp_path / "site")
    assert done.returncode == 0, done.stderr
    home = (tmp_path / "site/index.html").read_text()
    assert "A new scene" in home and "scenes/a_new_scene/" in home
