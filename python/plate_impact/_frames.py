"""Conversions to the optional libraries of a notebook (pandas, xarray), and the solve again of
an unpickled `Run`. Imported by the Rust methods `Run.to_pandas`, `Sweep.to_pandas`,
`Sweep.to_xarray` and `Run.pressure`/`Run.shape`; none of it is needed otherwise."""

import io
import warnings


def _need(module, what, install):
    try:
        return __import__(module)
    except ImportError as e:
        raise ImportError(
            f"{what} needs {module}, which cannot be imported ({e}): `pip install {install}`"
        ) from None


def csv_frame(text, what):
    """The CSV `text` (the CLI's, with its header) as a pandas DataFrame.

    pandas' own reader, so the columns and types are what `pandas.read_csv` gives the CLI's
    file: an empty field is NaN, `true`/`false` are booleans."""
    pandas = _need("pandas", what, "pandas")
    return pandas.read_csv(io.StringIO(text))


def solve_again(kwargs):
    """`plate_impact.run(**kwargs)` without its warnings (they were given at the first solve)."""
    from ._core import run

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return run(**kwargs)


def sweep_to_xarray(sweep):
    """`Sweep.to_xarray()`: the fields on the grid, dimensions (y, x) named after the axes."""
    xarray = _need("xarray", "Sweep.to_xarray()", "xarray")
    import numpy as np

    from ._core import FIELD_UNITS, FIELDS

    xn, yn = sweep.axes
    coords = {}
    for name, values, title, unit in zip(
        (xn, yn), (sweep.x, sweep.y), sweep.axis_titles, sweep.axis_units
    ):
        coords[name] = (name, values, {"units": unit, "long_name": title})
    dims = (yn, xn)
    data = {
        f: (dims, sweep.field(f), {"units": FIELD_UNITS[f], "long_name": words})
        for f, words in FIELDS.items()
    }
    data["termination"] = (
        dims,
        np.array(sweep.classes, dtype=object),
        {"long_name": "termination class"},
    )
    attrs = {
        "name": sweep.name,
        "generator": sweep.generator,
        "format_version": sweep.format_version,
        "modes": sweep.modes,
        "counts": str(sweep.counts),
    }
    return xarray.Dataset(data, coords=coords, attrs=attrs)
