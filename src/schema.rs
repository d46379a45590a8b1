//! JSON Schemas (draft 2020-12) of the documents this crate writes, generated from the Rust
//! types that serialise them (`schemars`), so that the data contract cannot drift from the
//! code: the run JSON ([`RunReport`]), a sweep result ([`SweepResult`]) and a shard file
//! ([`ShardFile`]). The generated files are committed in `docs/schema/`; `tests/schema.rs`
//! fails when they are stale (`PLATE_IMPACT_BLESS=1 cargo test --test schema` rewrites them)
//! and validates every kind of output against them.

use crate::report::RunReport;
use crate::sweep::result::SweepResult;
use crate::sweep::shard::ShardFile;
use schemars::generate::SchemaSettings;
use schemars::JsonSchema;

/// One schema file: its name in `docs/schema/` and its generator.
pub struct SchemaFile {
    pub file: &'static str,
    pub schema: fn() -> serde_json::Value,
}

/// Every schema, by file name in `docs/schema/`.
pub const FILES: [SchemaFile; 3] = [
    SchemaFile {
        file: "run.schema.json",
        schema: run,
    },
    SchemaFile {
        file: "sweep-result.schema.json",
        schema: sweep_result,
    },
    SchemaFile {
        file: "shard.schema.json",
        schema: shard,
    },
];

/// The schema of the serialised form of `T`, with a title and the format version it describes.
fn schema_of<T: JsonSchema>(title: &str) -> serde_json::Value {
    let schema = SchemaSettings::draft2020_12()
        .for_serialize()
        .into_generator()
        .into_root_schema_for::<T>();
    let mut v = serde_json::to_value(schema).expect("a schema serialises");
    if let Some(o) = v.as_object_mut() {
        o.insert("title".into(), title.into());
        o.insert(
            "$comment".into(),
            format!(
                "format_version {}; generated from the Rust types by `cargo test --test schema` \
                 with PLATE_IMPACT_BLESS=1",
                crate::provenance::FORMAT_VERSION
            )
            .into(),
        );
    }
    v
}

/// `run --json`. Every number may be `null`: serde_json writes a value that is not finite as
/// `null`, and a failed run has such values (its energy terms, its pressure minimum).
pub fn run() -> serde_json::Value {
    let mut v = schema_of::<RunReport>("plate-impact run result");
    nullable_numbers(&mut v);
    v
}

/// Turns every `"type": "number"` below `v` into `["number", "null"]`.
fn nullable_numbers(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(o) => {
            if o.get("type").and_then(|t| t.as_str()) == Some("number") {
                o.insert("type".into(), serde_json::json!(["number", "null"]));
            }
            o.values_mut().for_each(nullable_numbers);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(nullable_numbers),
        _ => {}
    }
}

/// `DIR/<name>.json` of `sweep` and `merge`.
pub fn sweep_result() -> serde_json::Value {
    schema_of::<SweepResult>("plate-impact sweep result (regime map)")
}

/// `DIR/<name>.shard-K-of-N.json` of `sweep --shard`.
pub fn shard() -> serde_json::Value {
    schema_of::<ShardFile>("plate-impact shard file")
}
