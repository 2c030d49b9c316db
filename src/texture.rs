//! Binding a graph's texture nodes to a [`TextureStore`].
//!
//! Both evaluators bind before they run: for every texture node that survived dead-node
//! elimination ([`crate::ir::Graph::textures`]) the file names are resolved and checked
//! against the store's allowed folders; nothing is opened until a lookup needs it (see
//! `mxjit_runtime::texture::store`). A node removed from the graph is never bound, so its
//! file is never opened.

use std::sync::Arc;

pub use mxjit_runtime::texture::{
    Binding, Frames, Limits, NodeTextures, Sampler, Stats, StoreOptions, TextureStore,
};

use mxjit_runtime::texture::{Address, Filter};

use crate::diag::{Diagnostic, Result};
use crate::ir::{Expr, Graph};
use crate::ops::Op;
use crate::types::Value;

/// The bound files of a graph's texture nodes, by node index (a slot per node, so the
/// interpreter's per-node lookup is an index, not a hash).
#[derive(Debug, Default, Clone)]
pub struct Bindings {
    nodes: Vec<Option<Arc<NodeTextures>>>,
    bound: usize,
}

impl Bindings {
    /// The bindings of node `index`, if it reads files.
    pub fn get(&self, index: usize) -> Option<&Arc<NodeTextures>> {
        self.nodes.get(index).and_then(Option::as_ref)
    }

    /// Every bound texture node's files.
    pub fn iter(&self) -> impl Iterator<Item = &Arc<NodeTextures>> {
        self.nodes.iter().flatten()
    }

    /// Bound texture nodes.
    pub fn len(&self) -> usize {
        self.bound
    }

    /// Whether no node reads files.
    pub fn is_empty(&self) -> bool {
        self.bound == 0
    }
}

/// Binds every texture node of `graph` to `store`. Fails, naming the element and its
/// position, for a file outside the allowed folders, a malformed file-name token, or a
/// `file`/`layer` input that is not a constant string.
pub fn bind(graph: &Graph, store: &Arc<TextureStore>) -> Result<Bindings> {
    // No slots at all for a graph without texture nodes.
    let mut nodes: Vec<Option<Arc<NodeTextures>>> = if graph.textures.is_empty() {
        vec![]
    } else {
        vec![None; graph.nodes.len()]
    };
    let mut bound = 0;
    let mut errors = vec![];
    for site in &graph.textures {
        let node = graph.node(site.node);
        let Expr::Op { op, args, .. } = &node.expr else {
            continue;
        };
        let text = |i: usize| match &graph.node(args[i]).expr {
            Expr::Const(Value::Str(_, s)) => Some(s.as_str()),
            _ => None,
        };
        let mut files = vec![];
        for &(f, layer) in crate::ir::texture_file_args(*op) {
            let (Some(name), Some(layer)) = (text(f), layer.map_or(Some(""), text)) else {
                errors.push(Diagnostic::new(
                    site.span.clone(),
                    site.element.clone(),
                    format!(
                        "{}: the file and layer inputs must be constant strings",
                        op.name()
                    ),
                ));
                continue;
            };
            match store.bind(name, layer, site.base_dir.as_deref()) {
                Ok(b) => files.push(b),
                Err(e) => errors.push(Diagnostic::new(
                    site.span.clone(),
                    site.element.clone(),
                    e.to_string(),
                )),
            }
        }
        // image: uaddressmode, vaddressmode, filtertype, framerange, frameendaction.
        let trilinear = store.options().trilinear;
        let (mut sampler, mut frames) = (
            Sampler {
                trilinear,
                ..Sampler::default()
            },
            Frames::default(),
        );
        if *op == Op::Image {
            let s = |i: usize| text(i).unwrap_or("");
            sampler = Sampler {
                u: Address::parse(s(4)),
                v: Address::parse(s(5)),
                filter: Filter::parse(s(6)),
                trilinear,
            };
            frames = Frames::parse(s(7), s(9));
        }
        let slot = &mut nodes[site.node.0 as usize];
        if slot.is_none() {
            bound += 1;
        }
        *slot = Some(Arc::new(NodeTextures {
            files,
            sampler,
            frames,
        }));
    }
    if !errors.is_empty() {
        return Err(crate::diag::Error {
            diagnostics: errors,
        });
    }
    Ok(Bindings { nodes, bound })
}

/// Whether `op` reads texture files.
pub fn reads_files(op: Op) -> bool {
    !crate::ir::texture_file_args(op).is_empty()
}
