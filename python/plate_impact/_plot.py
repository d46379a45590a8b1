"""`plot_map`: a sweep's map in a notebook with matplotlib (an optional extra; the SVG maps
stay the CLI's). The classes in the CLI's colours (`CLASS_COLOURS`, Okabe-Ito), or a field as
a heatmap with a colour bar; refined boundaries as markers."""

from ._core import CLASS_COLOURS, FIELDS


def _edges(v):
    """Cell edges around grid values: midpoints, half a spacing beyond the ends (one value: +-0.5)."""
    import numpy as np

    v = np.asarray(v, dtype=float)
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[:-1] + v[1:]) / 2
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def plot_map(sweep, field=None, ax=None, log=False):
    """Draws `sweep` (a `plate_impact.Sweep`) on `ax` (None: a new figure) and returns the Axes.

    Without `field`: the class of each cell in the CLI's class colours, with a legend of the
    classes present. With `field` (a name of `plate_impact.FIELDS`, e.g. "peak_force_kn_per_m"):
    that field as a heatmap (viridis) with a colour bar; cells without a result (a failed cell,
    the force of a wetting jump) are left grey, as on the CLI's field maps. The
    refined boundaries (`sweep.boundaries`) are drawn as white-edged points. `log`: the field's
    colour scale in powers of ten (values <= 0 left grey). Needs matplotlib.
    """
    from ._validate import check_map  # the CLI's `plot --field --log` rules (issue 25)
    field = check_map(sweep, field, log)
    try:
        import matplotlib.pyplot as plt
        from matplotlib.colors import ListedColormap, LogNorm
        from matplotlib.patches import Patch
    except ImportError as e:
        raise ImportError(
            f"plot_map needs matplotlib, which cannot be imported ({e}): `pip install matplotlib`; "
            "the CLI draws the same maps as SVG (`plate-impact sweep`, `plate-impact plot`)"
        ) from None
    import numpy as np

    if field is not None and field not in FIELDS:
        raise ValueError(f"field = {field!r}: must be None (the classes) or one of {', '.join(FIELDS)}")
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 4.8))
    xe, ye = _edges(sweep.x), _edges(sweep.y)
    if field is None:
        names = list(CLASS_COLOURS)
        code = np.array([[names.index(c) for c in row] for row in sweep.classes], dtype=float)
        cmap = ListedColormap([CLASS_COLOURS[n] for n in names])
        ax.pcolormesh(xe, ye, code.T, cmap=cmap, vmin=-0.5, vmax=len(names) - 0.5)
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
        mesh = ax.pcolormesh(xe, ye, values.T, cmap=cmap, norm=LogNorm() if log else None)
        ax.figure.colorbar(mesh, ax=ax, label=FIELDS[field])
        title = f"{sweep.name}: {FIELDS[field]}"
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
