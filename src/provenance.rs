//! Which program wrote a document, and in which layout: every JSON file this crate writes (the
//! run JSON, a sweep result, a shard file, a checkpoint's header) carries `format_version`
//! ([`FORMAT_VERSION`]) and `generator` ("plate-impact X.Y.Z"). The layouts are described by
//! the JSON Schemas in `docs/schema/` ([`crate::schema`]).

/// The layout of the JSON documents; raised whenever a field changes meaning or disappears.
/// 2 (issue 10): a map's axes may be any two inputs, its cells carry their coordinates under
/// the axes' names and the design fields, `plate` and `u_m_s` are absent when an axis sets
/// them.
/// 3 (issue 9): `dt` is null under error control, the numerics' `max_dc`, `c_exit`,
/// `jump_speed` are gone for `tolerance`, and runs and cells say whether their loads are
/// converged (`peak_force_converged`, `min_pressure_converged`, `impulse_kn_s_per_m`). Version
/// 2 was on main with the fixed-step solver, so its checkpoints and shards, whose cells another
/// integrator computed, are refused rather than mixed into a map of this one.
/// 4 (issue 25): each checkpoint line and each cell of a shard file carries `sha256`, the
/// digest of its bytes, checked on resume and merge; checkpoints and shards of version 3 have
/// none and are refused by version rather than as unreadable.
/// 5 (issue 27): `failure`, in the run JSON and each cell, is a record (`kind`, `stage`, `t`,
/// `c`, `message`; [`crate::failure::FailureRecord`]) instead of a string, and the sweep CSV's
/// `failure` column is the five `failure_*` columns; files of version 4 are refused by version.
pub const FORMAT_VERSION: u32 = 5;

/// "plate-impact X.Y.Z", the version of this build.
pub fn generator() -> String {
    format!("plate-impact {}", env!("CARGO_PKG_VERSION"))
}

/// "plate-impact X.Y.Z (format_version N)" of this build, for messages about documents of
/// another.
pub fn layout() -> String {
    format!("{} (format_version {FORMAT_VERSION})", generator())
}

/// "plate-impact X.Y.Z (format_version N)" of a document of another layout than this build's,
/// read as plain JSON before its fields are (they may not be this layout's); `None` for a
/// document of this layout. A document without `format_version` predates it (1 was the first).
pub fn other_layout(v: &serde_json::Value) -> Option<String> {
    let version = v.get("format_version").and_then(|f| f.as_u64());
    if version == Some(u64::from(FORMAT_VERSION)) {
        return None;
    }
    let generator = v
        .get("generator")
        .and_then(|g| g.as_str())
        .unwrap_or("an earlier version of plate-impact");
    Some(match version {
        Some(n) => format!("{generator} (format_version {n})"),
        None => format!("{generator} (no format_version)"),
    })
}
