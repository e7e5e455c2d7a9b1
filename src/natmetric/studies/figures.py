"""Figure helpers (matplotlib, the ``plot`` extra) shared by the scenes' figures."""

from __future__ import annotations

from pathlib import Path

from natmetric.errors import NatmetricInputError


def require_matplotlib() -> None:
    """A clear error (not a traceback) when the `plot` extra is missing."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as exc:  # pragma: no cover - depends on the installed extras
        raise NatmetricInputError("--plot needs matplotlib: pip install 'natmetric[plot]'") from exc


def plot_target(path: str | Path) -> Path:
    """``--plot FILE`` checked before anything is computed: matplotlib is installed,
    the folder exists and matplotlib can write the file's format."""
    require_matplotlib()
    from matplotlib.figure import Figure

    path = Path(path)
    if not path.parent.is_dir():
        raise NatmetricInputError(f"--plot {path}: the folder {path.parent} does not exist")
    if path.is_dir():
        raise NatmetricInputError(f"--plot {path} is a folder; give a file name")
    formats = Figure().canvas.get_supported_filetypes()
    if path.suffix.lstrip(".").lower() not in formats:
        raise NatmetricInputError(
            f"--plot {path}: matplotlib cannot write {path.suffix or 'a file without a suffix'}; "
            f"use one of {', '.join('.' + f for f in sorted(formats))}"
        )
    return path


def pyplot():
    """matplotlib's pyplot on the Agg backend (files only, no screen)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(plt, fig, path: str) -> None:
    """Lay out, write (PNG) and close a figure."""
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def markers(ax, rows, x_of, y_of, cmap_name="viridis"):
    import matplotlib.pyplot as plt

    cmap = plt.get_cmap(cmap_name)
    for r in rows:
        color = cmap((r["yield"] - 0.05) / 0.25)
        marker = "o" if r["t_star"] <= 100 else "^"
        ax.scatter(
            x_of(r),
            y_of(r),
            s=12 + 80 * r["yield"],
            marker=marker,
            facecolors="none",
            edgecolors=[color],
            linewidths=0.8,
        )
