//! A serde error of a sweep file in words.

/// A serde error in words: malformed JSON, not a sweep at all, or a bad field (with its path).
pub(super) fn serde_message(e: serde_path_to_error::Error<serde_json::Error>) -> String {
    let path = e.path().to_string();
    let inner = e.into_inner();
    let syntax = matches!(
        inner.classify(),
        serde_json::error::Category::Syntax | serde_json::error::Category::Eof
    );
    let top = path == "." || path.is_empty();
    if syntax {
        let at = if top {
            String::new()
        } else {
            format!(" in field `{path}`")
        };
        format!("malformed JSON{at}: {inner}")
    } else if top {
        format!("not a sweep file: {inner}")
    } else {
        format!("field `{path}`: {inner}")
    }
}
