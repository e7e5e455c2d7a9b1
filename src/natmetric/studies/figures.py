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
    the folder exists and is writable, FILE is not a folder and matplotlib can write
    the file's format."""
    require_matplotlib()
    from matplotlib.figure import Figure

    from natmetric.studies.dataset import check_output

    path = check_output(path, (), "--plot")  # the folder exists and is writable
    formats = Figure().canvas.get_supported_filetypes()
    if path.suffix.lstrip(".").lower() not in formats:
        raise NatmetricInputError(
            f"--plot {path}: matplotlib cannot write {path.suffix or 'a file without a suffix'}; "
            f"use one of {', '.join('.' + f for f in sorted(formats))}"
        )
    return path


def axes_for(ax, nrows: int = 1, ncols: int = 1, figsize=(5.5, 4.2)):
    """(Figure, axes): the caller's ``ax`` (one Axes, or an array of nrows x ncols) and
    its figure, or a new Figure that belongs to no pyplot state (so the backend and
    any notebook's inline plotting are left as they are).  ``axes`` is one Axes for
    1 x 1 and a flat array otherwise."""
    import numpy as np

    if ax is None:
        from matplotlib.figure import Figure

        fig = Figure(figsize=figsize, layout="tight")
        axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    else:
        axes = np.atleast_1d(np.asarray(ax, dtype=object)).ravel()
        if axes.size != nrows * ncols:
            raise NatmetricInputError(
                f"ax: give {nrows * ncols} Axes for this figure, got {axes.size}", ("ax",)
            )
        fig = axes[0].figure
    return fig, (axes[0] if nrows * ncols == 1 else axes)


def save(fig, path: str | Path) -> None:
    """Write a figure to ``path`` (its format from the suffix), atomically: a temporary
    file in the same folder, renamed into place, so no half-written figure is left."""
    import os

    path = Path(path)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp{path.suffix}")
    try:
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def colormap(name: str):
    """A matplotlib colormap by name, without pyplot."""
    import matplotlib

    return matplotlib.colormaps[name]


def markers(ax, rows, x_of, y_of, cmap_name="viridis"):
    """The sweep's points: colour and size by sigma_Y/S, circles T* <= 100, triangles above."""
    cmap = colormap(cmap_name)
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


def _drawn_texts(ax, renderer):
    """The texts of an Axes that are drawn: title, axis labels, tick labels in view and
    annotations."""
    out = [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label,
           *ax.texts]  # fmt: skip
    for axis in (ax.xaxis, ax.yaxis):
        if not axis.get_visible():  # a twin's shared axis
            continue
        ticks = axis._update_ticks() if hasattr(axis, "_update_ticks") else []
        for tick in ticks:
            out += [tick.label1, tick.label2]
    return [t for t in out if t.get_visible() and t.get_text().strip()]


def _inside(points, box, pad: float = 1.0):
    import numpy as np

    p = np.asarray(points, dtype=float).reshape(-1, 2)
    return ((p[:, 0] > box.x0 + pad) & (p[:, 0] < box.x1 - pad)
            & (p[:, 1] > box.y0 + pad) & (p[:, 1] < box.y1 - pad))  # fmt: skip


def _line_points(line, clip, steps: int = 16):
    """A data line's points in display units, each segment sampled ``steps`` times, those
    inside the Axes ``clip`` box only (what is drawn)."""
    import numpy as np

    xy = np.asarray(line.get_xydata(), dtype=float)
    xy = xy[np.isfinite(xy).all(axis=1)]
    if line.get_linestyle() in ("None", "", " ") or len(xy) < 2:
        pts = line.get_transform().transform(xy) if len(xy) else np.zeros((0, 2))
    else:
        d = line.get_transform().transform(xy)
        f = np.linspace(0.0, 1.0, steps, endpoint=False)[:, None, None]
        pts = (d[:-1] + f * (d[1:] - d[:-1])).reshape(-1, 2)
        pts = np.vstack([pts, d[-1:]])
    return pts[_inside(pts, clip, 0.0)]


def layout_problems(fig) -> list[str]:
    """What a reader would find wrong in a figure's layout, drawn as it is saved: text
    outside the canvas (each Axes' tight bounding box against the figure's), a label
    written in an Axes that runs past its frame, text or data under a legend (its own
    entries excepted; reference lines across an Axes do not count), a label on a data
    line, texts over one another and Axes over one another.  An empty list: nothing
    found."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import PathCollection
    from matplotlib.lines import Line2D

    if not hasattr(fig.canvas, "get_renderer"):
        FigureCanvasAgg(fig)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    W, H = fig.bbox.width, fig.bbox.height
    out = []
    for ax in fig.axes:
        tb = ax.get_tightbbox(renderer)
        if tb is not None and (tb.x0 < -1 or tb.y0 < -1 or tb.x1 > W + 1 or tb.y1 > H + 1):
            label = ax.get_title() or ax.get_ylabel() or ax.get_xlabel() or "an Axes"
            out.append(f"{label!r}: text runs past the canvas ({tb.x0:.0f}, {tb.y0:.0f}, "
                       f"{tb.x1:.0f}, {tb.y1:.0f} of {W:.0f} x {H:.0f})")  # fmt: skip
        for t in ax.texts:
            box = t.get_window_extent(renderer)
            if t.get_visible() and t.get_text().strip() and not (
                    box.x0 >= ax.bbox.x0 - 1 and box.x1 <= ax.bbox.x1 + 1
                    and box.y0 >= ax.bbox.y0 - 1 and box.y1 <= ax.bbox.y1 + 1):  # fmt: skip
                out.append(f"the label {t.get_text()!r} runs past the frame of its Axes")
            if t.get_visible() and t.get_text().strip():
                for line in ax.get_lines():
                    if line.get_transform() == ax.transData and _inside(
                            _line_points(line, ax.bbox), box.shrunk(0.9, 0.8)).any():  # fmt: skip
                        out.append(f"the label {t.get_text()!r} lies on the line "
                                   f"{line.get_label()!r}")  # fmt: skip
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    for legend in [*legends, *fig.legends]:
        box = legend.get_window_extent(renderer)
        own = set(legend.get_texts()) | {legend.get_title()}
        for ax in fig.axes:
            for t in _drawn_texts(ax, renderer):
                if t not in own and t.get_window_extent(renderer).overlaps(box):
                    out.append(f"the text {t.get_text()!r} lies under a legend")
            clip = ax.bbox  # every Axes' data: a legend beside its own can cover the next
            for line in ax.get_lines():
                if not isinstance(line, Line2D) or line.get_transform() != ax.transData:
                    continue  # a reference line across the Axes (axhline, axvline)
                if _line_points(line, clip).size and _inside(_line_points(line, clip),
                                                             box).any():  # fmt: skip
                    name = line.get_label()
                    out.append(f"the line {name!r} runs under a legend")
            for coll in ax.collections:
                if isinstance(coll, PathCollection) and len(coll.get_offsets()):
                    pts = coll.get_offset_transform().transform(coll.get_offsets())
                    if _inside(pts[_inside(pts, clip, 0.0)], box).any():
                        out.append(f"the points {coll.get_label()!r} lie under a legend")
                elif not isinstance(coll, PathCollection) and _covers(coll, clip, box,
                                                                       renderer):  # fmt: skip
                    out.append(f"the shapes {coll.get_label()!r} lie under a legend")
            for image in ax.images:
                if image.get_window_extent(renderer).overlaps(box):
                    out.append(f"the image {image.get_label()!r} lies under a legend")
    out += _overlapping_texts(fig, renderer) + _overlapping_axes(fig)
    return list(dict.fromkeys(out))


def _covers(coll, clip, box, renderer) -> bool:
    """Whether a collection's shapes (a filled area, bars, error bars, a mesh) reach into
    the legend ``box`` inside the Axes ``clip``: a vertex in the box, or the box's corners
    or centre inside a shape."""
    import numpy as np
    from matplotlib.collections import QuadMesh

    if isinstance(coll, QuadMesh):  # a mesh fills its extent
        ext = coll.get_window_extent(renderer)
        return bool(ext.width and ext.height and ext.overlaps(box))
    probe = np.array([[box.x0 + 2, box.y0 + 2], [box.x1 - 2, box.y0 + 2], [box.x0 + 2, box.y1 - 2],
                      [box.x1 - 2, box.y1 - 2], [(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2]])
    transform = coll.get_transform()
    for path in coll.get_paths():
        d = transform.transform_path(path)
        verts = d.vertices[np.isfinite(d.vertices).all(axis=1)]
        if len(verts) > 1:  # a segment's inner points too (error bars, vlines)
            f = np.linspace(0.0, 1.0, 16, endpoint=False)[:, None, None]
            verts = np.vstack([(verts[:-1] + f * (verts[1:] - verts[:-1])).reshape(-1, 2),
                               verts[-1:]])  # fmt: skip
        verts = verts[_inside(verts, clip, 0.0)]
        if _inside(verts, box).any():
            return True
        if len(d.vertices) > 2 and d.contains_points(probe[_inside(probe, clip, 0.0)]).any():
            return True
    return False


def _overlapping_texts(fig, renderer) -> list[str]:
    """Texts drawn over one another (a label of one Axes over a tick label of the next, two
    annotations): every pair of drawn texts of the figure whose boxes overlap by more than
    a pixel each way."""
    texts = [t for ax in fig.axes for t in _drawn_texts(ax, renderer)]
    texts += [t for t in fig.texts if t.get_visible() and t.get_text().strip()]
    boxes = [t.get_window_extent(renderer) for t in texts]
    out = []
    for i, (a, ba) in enumerate(zip(texts, boxes, strict=True)):
        for b, bb in zip(texts[i + 1:], boxes[i + 1:], strict=True):
            w = min(ba.x1, bb.x1) - max(ba.x0, bb.x0)
            h = min(ba.y1, bb.y1) - max(ba.y0, bb.y0)
            if w > 1 and h > 1:
                out.append(f"the texts {a.get_text()!r} and {b.get_text()!r} overlap")
    return out


def _overlapping_axes(fig) -> list[str]:
    """Axes drawn over one another; a twin (the same frame) and an inset (inside its
    parent's frame, made by ``inset_axes``) are meant to."""
    import numpy as np

    out = []
    frames = [(ax, ax.get_position()) for ax in fig.axes if ax.get_visible()]
    for i, (a, pa) in enumerate(frames):
        for b, pb in frames[i + 1:]:
            if np.allclose(pa.bounds, pb.bounds) or a in b.child_axes or b in a.child_axes:
                continue
            w = min(pa.x1, pb.x1) - max(pa.x0, pb.x0)
            h = min(pa.y1, pb.y1) - max(pa.y0, pb.y0)
            if w > 1e-3 and h > 1e-3:
                out.append(f"the Axes {a.get_title() or a.get_ylabel()!r} and "
                           f"{b.get_title() or b.get_ylabel()!r} overlap")  # fmt: skip
    return out
