//! Which program wrote a document, and in which layout: every JSON file this crate writes (the
//! run JSON, a sweep result, a shard file, a checkpoint's header) carries `format_version`
//! ([`FORMAT_VERSION`]) and `generator` ("plate-impact X.Y.Z"). The layouts are described by
//! the JSON Schemas in `docs/schema/` ([`crate::schema`]).

/// The layout of the JSON documents; raised whenever a field changes meaning or disappears.
pub const FORMAT_VERSION: u32 = 2;

/// "plate-impact X.Y.Z", the version of this build.
pub fn generator() -> String {
    format!("plate-impact {}", env!("CARGO_PKG_VERSION"))
}
