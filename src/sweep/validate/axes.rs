//! The two axes of a sweep file: `axes` or today's `alpha_deg` and `v_m_s` axis objects, each
//! checked against its input's range and the resolution, and the grid's size.

use super::{Named, RESOLUTION};
use crate::error::{check_closed, check_count, check_open_closed, show, InputError};
use crate::sweep::input::Input;
use crate::sweep::spec::{SweepFile, ValueOrAxis, MAX_CELLS};

/// The two axes: `axes`, or today's `alpha_deg` and `v_m_s` axis objects.
pub(super) fn axes_of(raw: &SweepFile) -> Result<[Named; 2], InputError> {
    let Some(list) = &raw.axes else {
        return match (&raw.alpha_deg, &raw.v_m_s) {
            (Some(ValueOrAxis::Axis(a)), Some(ValueOrAxis::Axis(v))) => Ok([
                Named { input: Input::AlphaDeg, axis: *a, path: "alpha_deg".into() },
                Named { input: Input::VMS, axis: *v, path: "v_m_s".into() },
            ]),
            _ => Err(InputError::new(
                "axes",
                "missing",
                "give `axes`: [{name, from, to, count}, {name, from, to, count}] (first x, second y), \
                 or alpha_deg and v_m_s both as axis objects {from, to, count}",
            )),
        };
    };
    for (name, v) in [("alpha_deg", &raw.alpha_deg), ("v_m_s", &raw.v_m_s)] {
        if let Some(ValueOrAxis::Axis(_)) = v {
            return Err(InputError::new(
                name,
                "an axis object",
                "must be a number when `axes` is given (put the axis into `axes`)",
            ));
        }
    }
    if list.len() != 2 {
        return Err(InputError::new(
            "axes",
            format!("{} axes", list.len()),
            "must list exactly two axes, first x, second y (a single value: count 1)",
        ));
    }
    let named = |k: usize| -> Result<Named, InputError> {
        let e = &list[k];
        let input = Input::from_name(&e.name).ok_or_else(|| {
            InputError::new(
                format!("axes[{k}].name"),
                format!("{:?}", e.name),
                format!("must be one of {}", Input::names()),
            )
        })?;
        Ok(Named {
            input,
            axis: e.axis(),
            path: format!("axes[{k}]"),
        })
    };
    let (x, y) = (named(0)?, named(1)?);
    if x.input == y.input {
        return Err(InputError::new(
            "axes[1].name",
            format!("{:?}", list[1].name),
            "must differ from axes[0].name",
        ));
    }
    Ok([x, y])
}

/// An axis: both ends in the input's range, 1 to 10000 points, from <= to, a single point
/// exactly when the ends are equal, and points further apart than the resolution.
pub(super) fn check_axis(a: &Named) -> Result<(), InputError> {
    let (p, ax) = (&a.path, &a.axis);
    let (lo, hi) = a.input.range();
    let check = match a.input.closed_below() {
        true => check_closed,
        false => check_open_closed,
    };
    check(&format!("{p}.from"), ax.from, lo, hi)?;
    check(&format!("{p}.to"), ax.to, lo, hi)?;
    check_count(&format!("{p}.count"), ax.count, 1, 10_000)?;
    if ax.from > ax.to {
        return Err(InputError::new(
            format!("{p}.from"),
            ax.from,
            format!("must be <= {p}.to = {}", show(ax.to)),
        ));
    }
    // Both ends are finite and non-negative here (zeta may be 0), so equal bits are equal values: the ends as
    // written, not within a tolerance.
    let same = ax.to.to_bits() == ax.from.to_bits();
    if ax.count > 1 && same {
        return Err(InputError::new(
            format!("{p}.to"),
            ax.to,
            format!("must be > {p}.from = {} when count > 1", show(ax.from)),
        ));
    }
    if ax.count == 1 && !same {
        return Err(InputError::new(
            format!("{p}.to"),
            ax.to,
            format!("must equal {p}.from = {} when count is 1", show(ax.from)),
        ));
    }
    let least = RESOLUTION * ax.to.abs().max(ax.from.abs());
    let values = ax.values();
    let distinct = values.windows(2).all(|w| w[1] - w[0] >= 0.5 * least);
    let spacing = (ax.to - ax.from) / (ax.count.max(2) - 1) as f64;
    if ax.count > 1 && (spacing < least || !distinct) {
        return Err(InputError::new(
            format!("{p}.to"),
            ax.to,
            format!(
                "must exceed {p}.from = {} by at least (count - 1) x {RESOLUTION:e} x {}, \
                 {RESOLUTION:e} of the larger end: closer grid points are not distinct inputs",
                show(ax.from),
                show(ax.to.abs().max(ax.from.abs()))
            ),
        ));
    }
    Ok(())
}

pub(super) fn check_size(axes: &[Named; 2]) -> Result<(), InputError> {
    let cells = axes[0].axis.count * axes[1].axis.count;
    if cells > MAX_CELLS {
        return Err(InputError::new(
            format!("{}.count * {}.count", axes[0].path, axes[1].path),
            cells,
            format!("must be at most {MAX_CELLS} (split a larger study into several sweeps)"),
        ));
    }
    Ok(())
}
