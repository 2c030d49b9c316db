//! The catalogue of bad documents: every `tests/bad/*.mtlx` file must be rejected by
//! [`mxjit::check`] with the diagnostic its header announces.
//!
//! # Expectation format
//!
//! Each case file starts with one XML comment (no `<?xml?>` declaration before it) whose
//! lines are `key: value` pairs:
//!
//! ```text
//! <!-- expect: 8:5 a/in1: type mismatch
//!      message: color3
//!      note: candidate ND_
//!      file: includes/recursive_b.mtlx -->
//! ```
//!
//! * `expect: LINE:COL PATH: TEXT` (required, once) describes the **first** diagnostic: its
//!   1-based line and column, its element path exactly (`-` for an empty path, as for XML
//!   syntax errors), and a substring of its message. The path ends at the first `": "`.
//! * `message: TEXT` (any number) names another substring the message must contain.
//! * `note: TEXT` (any number) requires some note of the first diagnostic to contain TEXT.
//! * `file: RELPATH` says the span is in another file (relative to `tests/bad`, for errors
//!   found in an included file); by default it is the case file itself. The span's file
//!   must end with it.
//!
//! Lines of the comment that start with another word are free text. Matching is
//! case-sensitive. `tests/bad/includes/` holds helper files for the include cases; they are
//! not cases themselves.
//!
//! Each case runs in its own thread inside `catch_unwind`, with a time limit, so a panic or a
//! hang is reported as a failure of that case and the others still run. All mismatches are
//! printed before the test fails.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::{mpsc, Arc};
use std::time::Duration;

use mxjit::diag::Error;
use mxjit::front::LoadOptions;
use mxjit::library::Library;
use mxjit::CheckSummary;

/// The fewest cases the catalogue may hold.
const MIN_CASES: usize = 30;

/// How long one case may run before it counts as hung.
const TIME_LIMIT: Duration = Duration::from_secs(60);

/// What a case file's header announces about the first diagnostic.
#[derive(Debug, Default)]
struct Expect {
    line: u32,
    col: u32,
    /// Exact element path (empty for `-`).
    path: String,
    /// Substrings of the message.
    messages: Vec<String>,
    /// Substrings that some note must contain (each on its own).
    notes: Vec<String>,
    /// The span's file must end with this (relative to `tests/bad`).
    file: String,
}

fn bad_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("bad")
}

/// The case files, sorted by name (helper folders are skipped).
fn cases() -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(bad_dir())
        .expect("tests/bad exists")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_file() && p.extension().and_then(|s| s.to_str()) == Some("mtlx"))
        .collect();
    out.sort();
    out
}

/// Reads the expectation header of a case file.
fn parse_expect(text: &str, file_name: &str) -> Result<Expect, String> {
    let body = text.trim_start();
    let Some(rest) = body.strip_prefix("<!--") else {
        return Err("the file does not start with an XML comment holding `expect:`".into());
    };
    let Some(end) = rest.find("-->") else {
        return Err("the header comment is not closed".into());
    };
    let mut ex = Expect {
        file: file_name.to_string(),
        ..Default::default()
    };
    let mut seen_expect = false;
    for line in rest[..end].lines() {
        let line = line.trim();
        if let Some(v) = line.strip_prefix("expect:") {
            if seen_expect {
                return Err("more than one `expect:` line".into());
            }
            seen_expect = true;
            let v = v.trim();
            let (pos, after) = v
                .split_once(' ')
                .ok_or_else(|| format!("`expect: {v}`: want `LINE:COL PATH: TEXT`"))?;
            let (l, c) = pos
                .split_once(':')
                .ok_or_else(|| format!("`{pos}` is not LINE:COL"))?;
            ex.line = l.parse().map_err(|_| format!("bad line `{l}`"))?;
            ex.col = c.parse().map_err(|_| format!("bad column `{c}`"))?;
            let (path, msg) = after
                .trim_start()
                .split_once(": ")
                .ok_or_else(|| format!("`{after}`: want `PATH: TEXT`"))?;
            ex.path = if path == "-" {
                String::new()
            } else {
                path.to_string()
            };
            if msg.trim().is_empty() {
                return Err("the `expect:` line has no message text".into());
            }
            ex.messages.push(msg.trim().to_string());
        } else if let Some(v) = line.strip_prefix("message:") {
            ex.messages.push(v.trim().to_string());
        } else if let Some(v) = line.strip_prefix("note:") {
            ex.notes.push(v.trim().to_string());
        } else if let Some(v) = line.strip_prefix("file:") {
            ex.file = v.trim().to_string();
        }
    }
    if !seen_expect {
        return Err("the header comment has no `expect:` line".into());
    }
    Ok(ex)
}

/// True when `file` is `rel` or ends with `/rel` (either separator).
fn file_matches(file: &str, rel: &str) -> bool {
    let file = file.replace('\\', "/");
    let rel = rel.replace('\\', "/");
    file == rel || file.ends_with(&format!("/{rel}"))
}

/// Outcome of running one case.
enum Outcome {
    Done(Result<CheckSummary, Error>),
    Panicked(String),
    Hung,
}

fn run_case(path: &Path, lib: &Arc<Library>) -> Outcome {
    let (tx, rx) = mpsc::channel();
    let lib = lib.clone();
    let p = path.to_path_buf();
    std::thread::spawn(move || {
        let r = catch_unwind(AssertUnwindSafe(|| {
            mxjit::check(&p, &lib, &LoadOptions::default())
        }));
        let _ = tx.send(match r {
            Ok(r) => Outcome::Done(r),
            Err(payload) => {
                let msg = payload
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "(non-string panic payload)".into());
                Outcome::Panicked(msg)
            }
        });
    });
    // A hung case's thread is left behind; the test process ends it when it exits.
    rx.recv_timeout(TIME_LIMIT).unwrap_or(Outcome::Hung)
}

/// Compares the result of a case with its expectation; the problems found, if any.
fn compare(ex: &Expect, outcome: Outcome) -> Vec<String> {
    let err = match outcome {
        Outcome::Hung => return vec![format!("did not finish within {TIME_LIMIT:?}")],
        Outcome::Panicked(m) => return vec![format!("panicked: {m}")],
        Outcome::Done(Ok(s)) => return vec![format!("was accepted (Ok: {s:?})")],
        Outcome::Done(Err(e)) => e,
    };
    let Some(d) = err.diagnostics.first() else {
        return vec!["returned an Err without diagnostics".into()];
    };
    let mut problems = vec![];
    if !file_matches(&d.span.file, &ex.file) {
        problems.push(format!(
            "span file is `{}`, expected it to end with `{}`",
            d.span.file, ex.file
        ));
    }
    if (d.span.line, d.span.col) != (ex.line, ex.col) {
        problems.push(format!(
            "position is {}:{}, expected {}:{}",
            d.span.line, d.span.col, ex.line, ex.col
        ));
    }
    if d.path != ex.path {
        problems.push(format!("path is `{}`, expected `{}`", d.path, ex.path));
    }
    for m in &ex.messages {
        if !d.message.contains(m.as_str()) {
            problems.push(format!("message does not contain `{m}`"));
        }
    }
    for n in &ex.notes {
        if !d.notes.iter().any(|x| x.contains(n.as_str())) {
            problems.push(format!("no note contains `{n}`"));
        }
    }
    // The documented rendering: `file:line:col: error: message (at path)`.
    let shown = err.to_string();
    let mut head = format!("{}: error: {}", d.span, d.message);
    if !d.path.is_empty() {
        head.push_str(&format!(" (at {})", d.path));
    }
    if !shown.starts_with(&head) {
        problems.push(format!("Display does not start with `{head}`"));
    }
    if !problems.is_empty() {
        problems.push(format!(
            "actual diagnostics:\n      {}",
            shown.replace('\n', "\n      ")
        ));
    }
    problems
}

#[test]
fn bad_documents_give_their_diagnostics() {
    let files = cases();
    let lib = Arc::new(Library::stdlib());
    let mut failures: Vec<String> = vec![];
    let mut passed = 0usize;
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let bytes = std::fs::read(path).expect("case file readable");
        // Lossy: one case is deliberately not UTF-8.
        let text = String::from_utf8_lossy(&bytes);
        let problems = match parse_expect(&text, &name) {
            Ok(ex) => compare(&ex, run_case(path, &lib)),
            Err(e) => vec![format!("bad expectation header: {e}")],
        };
        if problems.is_empty() {
            passed += 1;
        } else {
            failures.push(format!("{name}:\n    {}", problems.join("\n    ")));
        }
    }
    eprintln!(
        "diagnostics catalogue: {} cases, {passed} pass, {} fail",
        files.len(),
        failures.len()
    );
    for f in &failures {
        eprintln!("FAIL {f}\n");
    }
    assert!(
        files.len() >= MIN_CASES,
        "the catalogue has {} cases, fewer than {MIN_CASES}",
        files.len()
    );
    assert!(
        failures.is_empty(),
        "{} of {} bad-document cases do not give their expected diagnostic (listed above)",
        failures.len(),
        files.len()
    );
}
