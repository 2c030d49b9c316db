//! The JSON reports the tools write (a bake's index.json, `mxjit diff --json`, `mxjit bench
//! --json`, `mxjit stability --json`), built as `serde_json` values.

/// A report as pretty-printed JSON text with a final line break. Non-finite numbers are
/// `null` (JSON has none), unless a report spells them out as strings.
pub fn to_text(report: &serde_json::Value) -> String {
    let mut s = serde_json::to_string_pretty(report).expect("a JSON value always serializes");
    s.push('\n');
    s
}
