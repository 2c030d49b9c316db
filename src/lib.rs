//! mxjit: MaterialX standard-library node graphs compiled to native code.
//!
//! The pipeline: [`front`] reads a .mtlx file into a [`document::Document`] (with source
//! spans, includes merged, older versions upgraded); [`library`] holds the embedded stdlib
//! nodedefs and any loaded from files; [`resolve`] picks each node's nodedef; [`ir`] builds
//! the typed graph of what the requested outputs reach, folded and pruned.
//!
//! ```
//! use std::sync::Arc;
//! use mxjit::{front, ir, library::Library};
//!
//! let text = r#"<?xml version="1.0"?>
//! <materialx version="1.39">
//!   <add name="a" type="float">
//!     <input name="in1" type="float" value="1" />
//!     <input name="in2" type="float" value="2" />
//!   </add>
//!   <multiply name="m" type="float">
//!     <input name="in1" type="float" nodename="a" />
//!     <input name="in2" type="float" value="0.5" />
//!   </multiply>
//!   <output name="out" type="float" nodename="m" />
//! </materialx>"#;
//! let doc = Arc::new(front::load_str(text, "example.mtlx", &Default::default()).unwrap());
//! let lib = Library::stdlib().for_document(&doc).unwrap();
//! let graph = ir::build(&lib, &doc, &ir::Request::All, &Default::default()).unwrap();
//! // (1 + 2) * 0.5 folds to one constant.
//! assert_eq!(graph.nodes.len(), 1);
//! assert_eq!(ir::print(&graph), "%0 = const float \"1.5\"  ; m\noutput out: float = %0\n");
//! ```
#![deny(missing_docs)]

pub mod codegen;
pub mod diag;
pub mod document;
pub mod front;
pub mod interp;
pub mod ir;
pub mod library;
pub mod ops;
pub mod resolve;
pub mod synth;
pub mod types;

use std::path::Path;
use std::sync::Arc;

/// What `mxjit check` reports for a document.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckSummary {
    /// Renderable outputs.
    pub outputs: usize,
    /// Node instances in the document (top level and in nodegraphs).
    pub document_nodes: usize,
    /// IR nodes after folding and dead-node elimination.
    pub ir_nodes: usize,
}

/// Loads a document, resolves it against `base` plus its own definitions, and builds the IR
/// of every renderable output.
pub fn check(
    path: &Path,
    base: &library::Library,
    opts: &front::LoadOptions,
) -> diag::Result<CheckSummary> {
    let doc = Arc::new(front::load_file(path, opts)?);
    let lib = base.for_document(&doc)?;
    check_custom_types(&doc, &lib)?;
    check_geomprops(&doc, &lib)?;
    let g = ir::build(&lib, &doc, &ir::Request::All, &Default::default())?;
    Ok(CheckSummary {
        outputs: g.outputs.len(),
        document_nodes: resolve::node_instances(&doc).len(),
        ir_nodes: g.nodes.len(),
    })
}

/// Struct typedefs are not supported (MaterialX's own generators reject them too).
fn check_custom_types(doc: &document::Document, lib: &library::Library) -> diag::Result<()> {
    for id in doc.children_of(document::Document::ROOT, "typedef") {
        let e = doc.get(id);
        if lib.custom_types.contains_key(&e.name) {
            return Err(diag::Diagnostic::new(
                e.span.clone(),
                doc.path(id),
                format!(
                    "typedef '{}' declares a struct type; mxjit does not support struct types",
                    e.name
                ),
            )
            .into());
        }
    }
    Ok(())
}

/// Every `defaultgeomprop` of a document's nodedefs names a known geompropdef.
fn check_geomprops(doc: &document::Document, lib: &library::Library) -> diag::Result<()> {
    for nd in doc.children_of(document::Document::ROOT, "nodedef") {
        for input in doc.children(nd) {
            let e = doc.get(input);
            if let Some(g) = e.attr_nonempty("defaultgeomprop") {
                if !lib.geompropdefs.contains_key(g) {
                    return Err(diag::Diagnostic::new(
                        e.attr_span("defaultgeomprop").clone(),
                        doc.path(input),
                        format!("defaultgeomprop '{g}' is not a defined geompropdef"),
                    )
                    .into());
                }
            }
        }
    }
    Ok(())
}
