//! JSON text for the reports mxjit writes by hand (a bake's index.json, `mxjit diff --json`).

use std::fmt::Write as _;

/// A JSON string literal: `"`, `\` and control characters escaped.
pub fn string(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}
