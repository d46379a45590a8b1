//! JSON Schemas (draft 2020-12) of the documents this crate writes, generated from the Rust
//! types that serialise them (`schemars`), so that the data contract cannot drift from the
//! code: the run JSON ([`RunReport`]), a sweep result ([`SweepResult`]) and a shard file
//! ([`ShardFile`]); and of the one file users write, the sweep file ([`SweepFile`], as it is
//! read). The generated files are committed in `docs/schema/`, each with an `$id`;
//! `tests/schema.rs` fails when they are stale (`PLATE_IMPACT_BLESS=1 cargo test --test
//! schema` rewrites them), validates every kind of output against them, and every shipped
//! sweep file and the sweep of every map the tests make against the sweep file's schema.

use crate::report::RunReport;
use crate::sweep::result::SweepResult;
use crate::sweep::shard::ShardFile;
use crate::sweep::spec::SweepFile;
use schemars::generate::SchemaSettings;
use schemars::JsonSchema;

/// One schema file: its name in `docs/schema/` and its generator.
pub struct SchemaFile {
    pub file: &'static str,
    pub schema: fn() -> serde_json::Value,
}

/// Every schema, by file name in `docs/schema/`.
pub const FILES: [SchemaFile; 4] = [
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
    SchemaFile {
        file: "sweep.schema.json",
        schema: sweep_file,
    },
];

/// Where the schemas are published: the `$id` of `docs/schema/<file>` is this followed by the
/// file name (the repository's copy, which `"$schema"` in a sweep file may name instead).
pub const ID_BASE: &str =
    "https://raw.githubusercontent.com/plate-impact/plate-impact/main/docs/schema/";

/// The schema of the serialised form of `T` (`docs/schema/<file>`), with its `$id`, a title
/// and the format version it describes.
fn schema_of<T: JsonSchema>(file: &str, title: &str) -> serde_json::Value {
    let schema = SchemaSettings::draft2020_12()
        .for_serialize()
        .into_generator()
        .into_root_schema_for::<T>();
    annotated(schema, file, title)
}

/// `schema` with `$id`, `title` and a `$comment` saying how it is made.
fn annotated(schema: schemars::Schema, file: &str, title: &str) -> serde_json::Value {
    let mut v = serde_json::to_value(schema).expect("a schema serialises");
    plain_descriptions(&mut v);
    if let Some(o) = v.as_object_mut() {
        o.insert("$id".into(), format!("{ID_BASE}{file}").into());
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

/// The sweep file as `sweep`, `check` and Python's `sweep()` read it (unknown fields are
/// refused, so an editor completes the names). What the schema cannot say (ranges, which
/// inputs go together) the program checks, naming the field.
pub fn sweep_file() -> serde_json::Value {
    let schema = SchemaSettings::draft2020_12()
        .for_deserialize()
        .into_generator()
        .into_root_schema_for::<SweepFile>();
    annotated(schema, "sweep.schema.json", "plate-impact sweep file")
}

/// `run --json`. Every number may be `null`: serde_json writes a value that is not finite as
/// `null`, and a failed run has such values (its energy terms, its pressure minimum).
pub fn run() -> serde_json::Value {
    let mut v = schema_of::<RunReport>("run.schema.json", "plate-impact run result");
    nullable_numbers(&mut v);
    v
}

/// The descriptions (doc comments) as plain text: `\[P\]`, escaped for rustdoc so that it is
/// not taken for a link, reads `[P]`.
fn plain_descriptions(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(o) => {
            if let Some(serde_json::Value::String(d)) = o.get_mut("description") {
                *d = d.replace("\\[", "[").replace("\\]", "]");
            }
            o.values_mut().for_each(plain_descriptions);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(plain_descriptions),
        _ => {}
    }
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
    schema_of::<SweepResult>(
        "sweep-result.schema.json",
        "plate-impact sweep result (regime map)",
    )
}

/// `DIR/<name>.shard-K-of-N.json` of `sweep --shard`.
pub fn shard() -> serde_json::Value {
    schema_of::<ShardFile>("shard.schema.json", "plate-impact shard file")
}
