//! Large and deep documents load and build without recursion (no stack overflow).
//! These are correctness tests; their timing is measured in `benches/load.rs`.

use std::sync::Arc;

use mxjit::front::{load_str, LoadOptions};
use mxjit::ir::{self, BuildOptions, Request};
use mxjit::library::Library;
use mxjit_cli::synth::{chain_doc, nested_doc};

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
