"""plate_impact: linearised planing impact of a rigid or elastic plate on water.

The Rust solver of the ``plate-impact`` crate (after Reinhard, Korobkin & Cooker, "Elastic plate
impact onto water at high horizontal speed"), with the CLI's names, units and defaults, and
NumPy arrays out::

    import plate_impact
    r = plate_impact.run(alpha_deg=8.6, v_m_s=6.0, plate="paper-steel", modes=7)
    r.termination, r.peak_force_kn_per_m      # ('fully_wetted', 432.4...)
    r.t, r.force_kn_per_m, r.a                # time series (a: steps x modes)
    s, p_kpa = r.pressure(0.3)                # pressure along the wetted part at t = 0.3 L/U

Bad input raises :class:`InputError` (a ``ValueError``) naming the field, the value and the
allowed range.
"""

from ._core import PRESETS, TERMINATIONS, InputError, Run, __version__, run

__all__ = ["run", "Run", "InputError", "PRESETS", "TERMINATIONS", "__version__"]
