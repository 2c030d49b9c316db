//! Large and deep documents load and build without recursion (no stack overflow).
//! These are correctness tests; their timing is measured in `benches/load.rs`.

use std::sync::Arc;

use mxjit::front::{load_str, LoadOptions};
use mxjit::ir::{self, BuildOptions, Request};
use mxjit::library::Library;

/// A chain of `n` add nodes: add_i = add_{i-1} + texcoord.x, so nothing folds.
pub fn chain_doc(n: usize) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    s.push_str("  <texcoord name=\"tc\" type=\"vector2\" />\n");
    s.push_str("  <extract name=\"x\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /></extract>\n");
    for i in 0..n {
        let prev = if i == 0 {
            "x".to_string()
        } else {
            format!("n{}", i - 1)
        };
        s.push_str(&format!(
            "  <add name=\"n{i}\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"{prev}\" /><input name=\"in2\" type=\"float\" nodename=\"x\" /></add>\n"
        ));
    }
    s.push_str(&format!(
        "  <output name=\"out\" type=\"float\" nodename=\"n{}\" />\n</materialx>\n",
        n - 1
    ));
    s
}

/// `depth` functional nodegraphs, each instantiating the previous one.
pub fn nested_doc(depth: usize) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    for i in 0..depth {
        s.push_str(&format!(
            "  <nodedef name=\"ND_level{i}\" node=\"level{i}\"><input name=\"in\" type=\"float\" value=\"0\" /><output name=\"out\" type=\"float\" /></nodedef>\n"
        ));
        let inner = if i == 0 {
            "<add name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" interfacename=\"in\" /><input name=\"in2\" type=\"float\" value=\"1\" /></add>".to_string()
        } else {
            format!(
                "<level{} name=\"a\" type=\"float\"><input name=\"in\" type=\"float\" interfacename=\"in\" /></level{}>",
                i - 1,
                i - 1
            )
        };
        s.push_str(&format!(
            "  <nodegraph name=\"NG_level{i}\" nodedef=\"ND_level{i}\">{inner}<output name=\"out\" type=\"float\" nodename=\"a\" /></nodegraph>\n"
        ));
    }
    s.push_str("  <texcoord name=\"tc\" type=\"vector2\" />\n");
    s.push_str("  <extract name=\"x\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /></extract>\n");
    s.push_str(&format!(
        "  <level{d} name=\"top\" type=\"float\"><input name=\"in\" type=\"float\" nodename=\"x\" /></level{d}>\n",
        d = depth - 1
    ));
    s.push_str("  <output name=\"out\" type=\"float\" nodename=\"top\" />\n</materialx>\n");
    s
}

fn build(text: &str) -> ir::Graph {
    let doc = Arc::new(load_str(text, "gen.mtlx", &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    // Only the top-level output: every functional nodegraph is renderable on its own too,
    // and building all 1000 of them standalone is quadratic by nature.
    let req = Request::Paths(vec!["out".into()]);
    ir::build(&lib, &doc, &req, &BuildOptions::default()).unwrap()
}

/// Runs on a thread with a small stack, so that recursion proportional to the input fails.
fn small_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap();
}

#[test]
fn chain_of_100k_nodes() {
    small_stack(|| {
        let g = build(&chain_doc(100_000));
        // texcoord, the extract index, extract, 100k adds
        assert_eq!(g.nodes.len(), 100_003);
        assert_eq!(g.validate(), Ok(()));
    });
}

#[test]
fn nesting_1000_deep() {
    small_stack(|| {
        let g = build(&nested_doc(1000));
        // texcoord, extract, one constant 1 and 1000 levels of nothing but the innermost add.
        let adds = g
            .nodes
            .iter()
            .filter(|n| {
                matches!(
                    n.expr,
                    ir::Expr::Op {
                        op: mxjit::ops::Op::Add,
                        ..
                    }
                )
            })
            .count();
        assert_eq!(adds, 1);
        assert_eq!(g.outputs.len(), 1);
        assert!(g.node(g.outputs[0].value).name.ends_with("/a"));
    });
}
