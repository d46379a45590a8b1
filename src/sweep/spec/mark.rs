//! A sweep file's `marks`: points drawn on its maps with their labels.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A point marked on the maps: `{"<x name>": x, "<y name>": y, "label": "[P] case"}`, the
/// coordinates under the axes' names (checked in `validate/extras.rs`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Mark {
    #[serde(flatten)]
    pub at: BTreeMap<String, f64>,
    pub label: String,
}
