//! A serde error of a sweep file in words.

/// A serde error in words: malformed JSON, not a sweep at all, or a bad field (with its path).
/// `text` is the file's text, to tell a malformed file from a well-formed one with a value of
/// the wrong kind (serde_json reports `"separation": 1` as a syntax error).
pub(super) fn serde_message(
    e: serde_path_to_error::Error<serde_json::Error>,
    text: &str,
) -> String {
    let path = e.path().to_string();
    let inner = e.into_inner();
    let top = path == "." || path.is_empty();
    let parsed = serde_json::from_str::<serde_json::Value>(text);
    match (inner.classify(), &parsed) {
        // A truncated file: the path is where the text stopped, no field of the file.
        (serde_json::error::Category::Eof, _) => {
            format!("malformed JSON: the text ends early (truncated?): {inner}")
        }
        (serde_json::error::Category::Syntax, Err(_)) => {
            let at = match top {
                true => String::new(),
                false => format!(" in field `{path}`"),
            };
            format!("malformed JSON{at}: {inner}")
        }
        (_, Ok(v)) if !v.is_object() => format!(
            "not a sweep file: the text is a JSON {}, where a sweep file is an object {{\"name\", \"plate\", \"modes\", ...}}",
            kind(v)
        ),
        (_, Ok(v)) if !top => {
            let value = at_path(v, &path).map_or("?".to_string(), |x| x.to_string());
            let why = match path.as_str() {
                "separation" => "must be \"trailing_edge\" or \"brillouin_villat\"".to_string(),
                _ => unplaced(&inner.to_string()),
            };
            format!("field `{path}` = {value}: {why}")
        }
        _ if top => format!("not a sweep file: {inner}"),
        _ => format!("field `{path}`: {inner}"),
    }
}

/// "array", "number", ...: the kind of a JSON value.
fn kind(v: &serde_json::Value) -> &'static str {
    match v {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "boolean",
        serde_json::Value::Number(_) => "number",
        serde_json::Value::String(_) => "string",
        serde_json::Value::Array(_) => "array",
        serde_json::Value::Object(_) => "object",
    }
}

/// The value at a serde_path_to_error path (`a.b[2].c`) of a parsed document.
fn at_path<'a>(v: &'a serde_json::Value, path: &str) -> Option<&'a serde_json::Value> {
    let mut cur = v;
    for part in path.split('.') {
        let (key, indices) = part.split_once('[').map_or((part, ""), |(k, r)| (k, r));
        if !key.is_empty() {
            cur = cur.get(key)?;
        }
        for i in indices.split('[').filter(|s| !s.is_empty()) {
            cur = cur.get(i.trim_end_matches(']').parse::<usize>().ok()?)?;
        }
    }
    Some(cur)
}

/// A serde message without its " at line L column C" (the field's path says where).
fn unplaced(msg: &str) -> String {
    match msg.rfind(" at line ") {
        Some(i) => msg[..i].to_string(),
        None => msg.to_string(),
    }
}
