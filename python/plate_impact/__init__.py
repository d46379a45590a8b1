"""plate_impact: linearised planing impact of a rigid or elastic plate on water.

The Rust solver of the ``plate-impact`` crate (after Reinhard, Korobkin & Cooker, "Elastic plate
impact onto water at high horizontal speed"), with the CLI's names, units and defaults, and
NumPy arrays out::

    import plate_impact
    r = plate_impact.run(alpha_deg=8.6, v_m_s=6.0, plate="paper-steel", modes=7)
    r.termination, r.peak_force_kn_per_m      # ('fully_wetted', 432.72...)
    r.t, r.force_kn_per_m, r.a                # time series (a: steps x modes); r.to_pandas()
    s, p_kpa = r.pressure(0.3)                # pressure along the wetted part at t = 0.3 L/U

    m = plate_impact.sweep("ci-small", refine=True)   # a regime map (dict, file or shipped name)
    m.counts, m.boundaries, m.to_pandas()     # cells per class, refined boundaries, a DataFrame
    m.field("t_end")                          # shape (len(m.y), len(m.x)), as pcolormesh wants
    plate_impact.plot_map(m)                  # the class map with matplotlib
    c = plate_impact.compare(m, other)        # classes of map `other` against m's, cell by cell
    c.status, c.pairs, c.to_svg()             # 0 equal / 1 different, counts, the overlay

`Run` and `Sweep` pickle, so a process pool or a Dask cluster can return them.

Bad input raises :class:`InputError` or :class:`SpecError` (both ``ValueError``) naming the
field, the value and the allowed range.
"""

from ._core import (
    CLASS_COLOURS,
    Comparison,
    FIELD_UNITS,
    FIELDS,
    PRESETS,
    TERMINATIONS,
    InputError,
    Run,
    SpecError,
    Sweep,
    SweepError,
    __version__,
    compare,
    merge,
    run,
    sweep,
    sweep_shard,
)
from ._plot import plot_map

__all__ = [
    "run", "Run", "sweep", "Sweep", "sweep_shard", "merge", "plot_map", "compare", "Comparison",
    "InputError", "SpecError", "SweepError",
    "PRESETS", "TERMINATIONS", "CLASS_COLOURS", "FIELDS", "FIELD_UNITS", "__version__",
]
