"""Validation of `plot_map`'s arguments by the library: the rules of the CLI's `plot --field
--log` (issue 25), so that `plot_map` accepts exactly what `plot` accepts."""

from ._core import _check_map


def check_map(sweep, field, log):
    """The field `plot_map` draws (None: the class map, also for "termination"), or a
    ValueError (`plate_impact.InputError`) naming `field` or `log` and what is allowed, as the
    CLI refuses a field the map cannot draw or a log scale it cannot take."""
    if field is not None and not isinstance(field, str):
        raise TypeError(f"field: expected None or a field name (str), got {type(field).__name__} {field!r}")
    return _check_map(sweep.to_json(), field, log)
