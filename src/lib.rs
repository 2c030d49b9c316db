//! mxjit: MaterialX standard-library node graphs compiled to native code.
//!
//! The pipeline: [`front`] reads a .mtlx file into a [`document::Document`] (with source
//! spans, includes merged, older versions upgraded); [`library`] holds the embedded stdlib
//! nodedefs and any loaded from files; [`resolve`] picks each node's nodedef; [`ir`] builds
//! the typed graph of what the requested outputs reach, folded and pruned.
//!
//! [`codegen`] compiles a graph with Cranelift into a [`CompiledMaterial`]: native code that
//! is `Send + Sync`, evaluates every output at a [`ShadingContext`] and never traps.
//! [`interp`] evaluates the same graph in f32 or f64 as the reference the JIT is tested
//! against.
//!
//! ```
//! use std::sync::Arc;
//! use mxjit::{front, ir, library::Library, CompileOptions, ShadingContext};
//! use mxjit::types::{Type, Value};
//!
//! let text = r#"<?xml version="1.0"?>
//! <materialx version="1.39">
//!   <texcoord name="uv" type="vector2" />
//!   <extract name="u" type="float">
//!     <input name="in" type="vector2" nodename="uv" />
//!     <input name="index" type="integer" value="0" />
//!   </extract>
//!   <multiply name="m" type="float">
//!     <input name="in1" type="float" nodename="u" />
//!     <input name="in2" type="float" value="0.5" />
//!   </multiply>
//!   <output name="out" type="float" nodename="m" />
//! </materialx>"#;
//! let doc = Arc::new(front::load_str(text, "example.mtlx", &Default::default()).unwrap());
//! let lib = Library::stdlib().for_document(&doc).unwrap();
//!
//! // The IR keeps what `out` reaches; `m/in2` stays a run-time parameter.
//! let opts = CompileOptions {
//!     build: ir::BuildOptions { params: vec!["m/in2".into()], ..Default::default() },
//!     ..Default::default()
//! };
//! let mut out = mxjit::compile(&doc, &lib, &["out"], &opts).unwrap().remove(0);
//! assert_eq!(out.outputs()[0].name, "out");
//! assert_eq!(out.outputs()[0].ty, Type::Float);
//!
//! // Evaluate at a shading point: typed values, or lanes into a buffer without allocating.
//! let ctx = ShadingContext::bake(0.25, 0.75);
//! assert_eq!(out.eval(&ctx), vec![Some(Value::Floats(Type::Float, vec![0.125]))]);
//! let mut buf = vec![0f32; out.lanes()];
//! out.eval_into(&ctx, &mut buf);
//! assert_eq!(buf, [0.125]);
//!
//! // A value edit does not recompile.
//! out.set_param(0, &Value::Floats(Type::Float, vec![2.0])).unwrap();
//! out.eval_into(&ctx, &mut buf);
//! assert_eq!(buf, [0.5]);
//!
//! // Many points at once.
//! let points: Vec<_> = (0..4).map(|i| ShadingContext::bake(i as f32 / 4.0, 0.0)).collect();
//! let mut many = vec![0f32; points.len() * out.lanes()];
//! out.eval_batch(&points, &mut many);
//! assert_eq!(many, [0.0, 0.5, 1.0, 1.5]);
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
pub mod registry;
pub mod resolve;
pub mod sem;
pub mod texture;
pub mod types;

pub use codegen::{CompiledMaterial, OptLevel};
/// The runtime crate: the [`ShadingContext`] and the helpers generated code calls.
pub use mxjit_runtime as runtime;
pub use mxjit_runtime::ShadingContext;

use std::path::Path;
use std::sync::Arc;

/// An error of building or compiling a graph.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The document is invalid (the diagnostics name the file, line, column and element).
    #[error(transparent)]
    Document(#[from] diag::Error),
    /// Code generation failed (the message names the node).
    #[error(transparent)]
    Codegen(#[from] codegen::CodegenError),
}

/// Options of [`compile`].
#[derive(Clone, Debug, Default)]
pub struct CompileOptions {
    /// IR build options (run-time parameters, folding, limits).
    pub build: ir::BuildOptions,
    /// Cranelift's optimisation level.
    pub opt: OptLevel,
    /// The texture store the materials read files through (shared, so each file is decoded
    /// once); `None`: a store of their own that allows the document's folder only.
    pub textures: Option<Arc<texture::TextureStore>>,
}

/// Compiles one native closure per element path of `doc` (a material, a top-level output, a
/// nodegraph output or a node; see [`resolve::renderables`] for a document's list). Each
/// closure holds only the nodes its path reaches; the paths are built together
/// ([`ir::build_each`]), so what they share is built once.
pub fn compile(
    doc: &Arc<document::Document>,
    lib: &library::Library,
    paths: &[&str],
    opts: &CompileOptions,
) -> Result<Vec<CompiledMaterial>, Error> {
    let paths: Vec<String> = paths.iter().map(|p| p.to_string()).collect();
    let built = ir::build_each(lib, doc, &paths, &opts.build);
    let store = opts
        .textures
        .clone()
        .unwrap_or_else(|| texture::TextureStore::new(Default::default()));
    built
        .graphs
        .into_iter()
        .map(|g| {
            let g = g?;
            let bound = texture::bind(&g, &store)?;
            Ok(CompiledMaterial::compile_bound(&g, opts.opt, &bound)?)
        })
        .collect()
}

/// What `mxjit check` reports for a document.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckSummary {
    /// Renderable outputs.
    pub outputs: usize,
    /// Node instances in the document (top level and in nodegraphs).
    pub document_nodes: usize,
    /// IR nodes after folding and dead-node elimination.
    pub ir_nodes: usize,
    /// Warnings and notes about the document (each place once).
    pub warnings: Vec<diag::Diagnostic>,
}

/// Loads a document, resolves it against `base` plus its own definitions, builds the IR of
/// every renderable output and binds its texture files (paths checked, nothing opened).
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
    // Texture files are bound (names resolved and confined to the document's folder and
    // the search paths) but not opened.
    let store = texture::TextureStore::new(texture::StoreOptions {
        search_paths: opts.search_paths.clone(),
        ..Default::default()
    });
    texture::bind(&g, &store)?;
    let mut warnings = lib.warnings.clone();
    warnings.extend(g.warnings.iter().cloned());
    Ok(CheckSummary {
        outputs: g.outputs.len(),
        document_nodes: resolve::node_instances(&doc).len(),
        ir_nodes: g.nodes.len(),
        warnings,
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
