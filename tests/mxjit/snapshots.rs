//! IR and CLIF snapshot tests: each `tests/in/NAME.mtlx` is built (every renderable output)
//! and printed; the text must equal `tests/out/NAME.ir`, and the CLIF the JIT generates for
//! it (`mxjit ir --clif`) must equal `tests/out/NAME.clif`. Review changes with `git diff`;
//! regenerate with `MXJIT_BLESS=1 cargo test --test mxjit snapshots::`.
//!
//! A document may start with `<!-- mxjit-test params: a/in2 b/in1 -->` to keep those inputs
//! as run-time parameters, and `<!-- mxjit-test outputs: ng/out material1 -->` to build only
//! those outputs.

use std::path::Path;
use std::sync::Arc;

use mxjit::ir::{self, BuildOptions, Request};
use mxjit::library::Library;

fn header(text: &str, key: &str) -> Vec<String> {
    let tag = format!("<!-- mxjit-test {key}:");
    text.lines()
        .find_map(|l| l.trim().strip_prefix(tag.as_str()))
        .map(|rest| {
            rest.trim_end_matches("-->")
                .split_whitespace()
                .map(String::from)
                .collect()
        })
        .unwrap_or_default()
}

fn build(path: &Path) -> ir::Graph {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = Arc::new(mxjit::front::load_file(path, &Default::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let opts = BuildOptions {
        params: header(&text, "params"),
        ..BuildOptions::default()
    };
    let outputs = header(&text, "outputs");
    let req = if outputs.is_empty() {
        Request::All
    } else {
        Request::Paths(outputs)
    };
    let g = ir::build(&lib, &doc, &req, &opts).unwrap();
    g.validate().unwrap();
    g
}

fn render(path: &Path) -> String {
    ir::print(&build(path))
}

#[test]
fn ir_snapshots() {
    snapshots("ir", render);
}

#[test]
fn clif_snapshots() {
    // A graph the JIT cannot compile yet snapshots its error.
    snapshots("clif", |p| {
        mxjit::codegen::clif_text(&build(p)).unwrap_or_else(|e| format!("error: {e}\n"))
    });
}

fn snapshots(ext: &str, render: impl Fn(&Path) -> String) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let bless = std::env::var_os("MXJIT_BLESS").is_some();
    let mut entries: Vec<_> = std::fs::read_dir(root.join("in"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mtlx"))
        .collect();
    entries.sort();
    assert!(entries.len() >= 6, "snapshot inputs missing");
    let mut failures = vec![];
    for input in entries {
        let got = render(&input);
        let out = root
            .join("out")
            .join(input.file_stem().unwrap())
            .with_extension(ext);
        if bless {
            std::fs::write(&out, &got).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&out).unwrap_or_default();
        if got != want {
            failures.push(format!(
                "{}: {ext} differs from {}\n--- got ---\n{got}--- want ---\n{want}",
                input.display(),
                out.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The dead-node test of issue 2: unused nodes, an unused nodegraph and an unused image node
/// are absent from the IR.
#[test]
fn unused_nodes_are_absent() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/in/dce.mtlx");
    let ir = render(&path);
    for absent in [
        "unused_graph",
        "unused_noise",
        "unused_image",
        "unused_mul",
        "image ",
        "never_opened",
    ] {
        assert!(!ir.contains(absent), "'{absent}' is in the IR:\n{ir}");
    }
    assert!(ir.contains("sin float ND_sin_float"), "{ir}");
}

/// A run-time parameter keeps its input out of folding; the same input without it folds.
#[test]
fn params_are_not_folded() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/in/params.mtlx");
    let ir = render(&path);
    assert!(ir.contains("param 0 gain/in2: float = 0.5"), "{ir}");
    assert!(ir.contains("multiply float ND_multiply_float"), "{ir}");
    // The other multiply, 2 * 0.5 with no parameter, folds away.
    assert_eq!(ir.matches("= multiply ").count(), 1, "{ir}");
}
