"""`plot_map`: a sweep's map in a notebook with matplotlib (an optional extra; the SVG maps
stay the CLI's). What the CLI's SVG maps show: the classes in the CLI's colours
(`CLASS_COLOURS`, Okabe-Ito), or a field as a heatmap with a colour bar; the class boundaries
between cells, contour lines at chosen values, cavitating cells hatched, refined boundaries as
markers. Cells are drawn by `pcolormesh(x, y, C, shading="nearest")`, centred on the grid
points, with `C = sweep.field(...)` in the orientation it expects (rows along y)."""

from ._core import CLASS_COLOURS, FIELDS


def _edges(v):
    """Cell edges around grid values: midpoints, half a spacing beyond the ends (one value: +-0.5),
    the cells `shading="nearest"` draws."""
    import numpy as np

    v = np.asarray(v, dtype=float)
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[:-1] + v[1:]) / 2
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def class_edges(sweep):
    """The segments between neighbouring cells of different classes, as ((x0, y0), (x1, y1))."""
    xe, ye = _edges(sweep.x), _edges(sweep.y)
    cls = sweep.classes                                   # rows along y
    segments = []
    for j, row in enumerate(cls):
        for i, c in enumerate(row):
            if i + 1 < len(row) and row[i + 1] != c:
                segments.append(((xe[i + 1], ye[j]), (xe[i + 1], ye[j + 1])))
            if j + 1 < len(cls) and cls[j + 1][i] != c:
                segments.append(((xe[i], ye[j + 1]), (xe[i + 1], ye[j + 1])))
    return segments


def cavitating(sweep):
    """(i, j) of every cell whose lowest absolute pressure falls below the vapour pressure."""
    ny = len(sweep.y)
    return [(k // ny, k % ny) for k, c in enumerate(sweep.cells) if c.get("cavitation") is True]


def plot_map(sweep, field=None, ax=None, log=False, contours=None, hatch=True, boundaries=True):
    """Draws `sweep` (a `plate_impact.Sweep`) on `ax` (None: a new figure) and returns the Axes.

    Without `field`: the class of each cell in the CLI's class colours, with a legend of the
    classes present. With `field` (a name of `plate_impact.FIELDS`, e.g. "peak_force_kn_per_m"):
    that field as a heatmap (viridis) with a colour bar; cells without a result (a failed cell,
    the force of a wetting jump) are left grey, as on the CLI's field maps. `log`: the field's
    colour scale in powers of ten (values <= 0 left grey). `contours`: values of the field at
    which to draw labelled contour lines (e.g. `[1.0]` for `stress_to_yield`). `hatch`: hatch
    the cavitating cells (the suction there is not physical). `boundaries`: draw the lines
    between cells of different classes (on a field map; the class map shows them by colour).
    The refined boundaries (`sweep.boundaries`) are drawn as white-edged points. Needs
    matplotlib.
    """
    from ._validate import check_map  # the CLI's `plot --field --log` rules (issue 25)
    field = check_map(sweep, field, log)
    try:
        import matplotlib.pyplot as plt
        from matplotlib.collections import LineCollection, PatchCollection
        from matplotlib.colors import ListedColormap, LogNorm
        from matplotlib.patches import Patch, Rectangle
    except ImportError as e:
        raise ImportError(
            f"plot_map needs matplotlib, which cannot be imported ({e}): `pip install matplotlib`; "
            "the CLI draws the same maps as SVG (`plate-impact sweep`, `plate-impact plot`)"
        ) from None
    import numpy as np

    if field is not None and field not in FIELDS:
        raise ValueError(f"field = {field!r}: must be None (the classes) or one of {', '.join(FIELDS)}")
    if contours is not None and field is None:
        raise ValueError("contours: needs a field (contour lines of the class map are its boundaries)")
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 4.8))
    x, y = np.asarray(sweep.x), np.asarray(sweep.y)
    xe, ye = _edges(x), _edges(y)
    if field is None:
        names = list(CLASS_COLOURS)
        code = np.array([[names.index(c) for c in row] for row in sweep.classes], dtype=float)
        cmap = ListedColormap([CLASS_COLOURS[n] for n in names])
        ax.pcolormesh(x, y, code, shading="nearest", cmap=cmap, vmin=-0.5, vmax=len(names) - 0.5)
        present = [n for n in names if n in sweep.counts]
        ax.legend(
            handles=[Patch(facecolor=CLASS_COLOURS[n], label=n.replace("_", " ")) for n in present],
            loc="best", fontsize="small", framealpha=0.85,
        )
        title = f"{sweep.name}: classes"
    else:
        values = np.ma.masked_invalid(sweep.field(field, converged_only=True))
        if log:
            values = np.ma.masked_less_equal(values, 0.0)
        cmap = plt.get_cmap("viridis").with_extremes(bad="#bbbbbb")
        mesh = ax.pcolormesh(x, y, values, shading="nearest", cmap=cmap,
                             norm=LogNorm() if log else None)
        ax.figure.colorbar(mesh, ax=ax, label=FIELDS[field])
        if contours is not None and len(x) > 1 and len(y) > 1:
            cs = ax.contour(x, y, values, levels=sorted(contours), colors="white",
                            linewidths=1.2, linestyles="dashed")
            ax.clabel(cs, fmt="%g", fontsize="small")
        if boundaries:
            ax.add_collection(LineCollection(class_edges(sweep), colors="black", linewidths=0.8,
                                             label="class boundary"))
        title = f"{sweep.name}: {FIELDS[field]}"
    if hatch:
        cells = [Rectangle((xe[i], ye[j]), xe[i + 1] - xe[i], ye[j + 1] - ye[j])
                 for i, j in cavitating(sweep)]
        if cells:
            ax.add_collection(PatchCollection(cells, facecolor="none", edgecolor="0.2",
                                              hatch="///", linewidth=0, label="cavitation"))
    if sweep.boundaries:
        xn, yn = sweep.axes
        bx = [b[xn] for b in sweep.boundaries]
        by = [b[yn] for b in sweep.boundaries]
        ax.plot(bx, by, "o", ms=3, mfc="white", mec="black", mew=0.6, ls="none", label="boundary")
    ax.set_xlabel(sweep.axis_titles[0])
    ax.set_ylabel(sweep.axis_titles[1])
    ax.set_title(title)
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    return ax
