//! The IR: a typed graph of what the requested outputs reach.
//!
//! Nodes live in one arena ([`Graph::nodes`]) and refer to their arguments by [`Handle`].
//! Architecture invariant: an argument always precedes its users (`arg.0 < user.0`), so a
//! single forward pass evaluates a graph and no pass needs recursion.

mod build;
mod fold;
mod print;

pub(crate) use build::texture_file_args;
pub use build::{build, build_each, BuildOptions, Built, Request};
pub use print::print;

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use crate::ops::Op;
use crate::types::{Type, Value};

/// Handle of a node in [`Graph::nodes`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Handle(pub u32);

/// Coordinate space of a geometric input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Space {
    /// Object space.
    Object,
    /// World space.
    World,
    /// Model space (treated as object space by hosts that have no separate model transform).
    Model,
}

impl Space {
    /// Parses a `space` value (`object`, `world`, `model`).
    pub fn parse(s: &str) -> Option<Space> {
        match s {
            "object" => Some(Space::Object),
            "world" => Some(Space::World),
            "model" => Some(Space::Model),
            _ => None,
        }
    }
}

/// A value read from the shading context.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Geom {
    /// Position.
    Position(Space),
    /// Shading normal.
    Normal(Space),
    /// Tangent of texture-coordinate set `index`.
    Tangent(Space, u32),
    /// Bitangent of texture-coordinate set `index`.
    Bitangent(Space, u32),
    /// Texture coordinates of set `index` (vector2, or vector3 with z = 0).
    Texcoord(u32),
    /// Geometric color of set `index`.
    GeomColor(u32),
    /// The screen derivative (axis 0: x, 1: y) of texture-coordinate set 0, from the
    /// context's footprint: (du, dv) for vector2, (du, dv, 0) for vector3. It is read by
    /// the shifted instances that derivatives and convolutions build.
    TexcoordDeriv(u8),
    /// The screen derivative (axis 0: x, 1: y) of the position in a space.
    PositionDeriv(Space, u8),
    /// The frame number.
    Frame,
    /// The time in seconds.
    Time,
}

/// What a node computes.
#[derive(Clone, Debug)]
pub enum Expr {
    /// A constant.
    Const(Value),
    /// No value: an unconnected shader-typed input.
    Null,
    /// Run-time parameter `index` of [`Graph::params`].
    Param(u32),
    /// A shading-context read.
    Geom(Geom),
    /// A native operation; `output` selects the output of multi-output nodes.
    Op {
        /// The operation.
        op: Op,
        /// The nodedef it came from (for type variants and diagnostics).
        nodedef: Arc<str>,
        /// Which nodedef output this node is.
        output: u32,
        /// Arguments in nodedef input order.
        args: Vec<Handle>,
    },
    /// A shader node with no implementation here: its evaluated inputs go to the host.
    Opaque {
        /// The nodedef.
        nodedef: Arc<str>,
        /// Input names, parallel to `args`.
        names: Arc<[String]>,
        /// Arguments in nodedef input order.
        args: Vec<Handle>,
    },
}

impl Expr {
    /// The arguments of the node.
    pub fn args(&self) -> &[Handle] {
        match self {
            Expr::Op { args, .. } | Expr::Opaque { args, .. } => args,
            _ => &[],
        }
    }

    fn args_mut(&mut self) -> &mut [Handle] {
        match self {
            Expr::Op { args, .. } | Expr::Opaque { args, .. } => args,
            _ => &mut [],
        }
    }
}

/// Structural equality with floats compared by bits (so `NaN == NaN` and `0 != -0`): the
/// key of common-subexpression elimination.
fn value_key<H: Hasher>(v: &Value, h: &mut H) {
    std::mem::discriminant(v).hash(h);
    match v {
        Value::Boolean(b) => b.hash(h),
        Value::Integer(i) => i.hash(h),
        Value::Floats(t, l) | Value::FloatArray(t, l) => {
            t.hash(h);
            for x in l {
                x.to_bits().hash(h);
            }
        }
        Value::Str(t, s) => {
            t.hash(h);
            s.hash(h);
        }
        Value::IntegerArray(l) => l.hash(h),
        Value::StringArray(t, l) => {
            t.hash(h);
            l.hash(h);
        }
    }
}

fn value_eq(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Floats(t1, l1), Value::Floats(t2, l2))
        | (Value::FloatArray(t1, l1), Value::FloatArray(t2, l2)) => {
            t1 == t2
                && l1.len() == l2.len()
                && l1.iter().zip(l2).all(|(x, y)| x.to_bits() == y.to_bits())
        }
        _ => a == b,
    }
}

impl PartialEq for Expr {
    fn eq(&self, other: &Expr) -> bool {
        match (self, other) {
            (Expr::Const(a), Expr::Const(b)) => value_eq(a, b),
            (Expr::Null, Expr::Null) => true,
            (Expr::Param(a), Expr::Param(b)) => a == b,
            (Expr::Geom(a), Expr::Geom(b)) => a == b,
            (
                Expr::Op {
                    op: o1,
                    nodedef: n1,
                    output: x1,
                    args: a1,
                },
                Expr::Op {
                    op: o2,
                    nodedef: n2,
                    output: x2,
                    args: a2,
                },
            ) => o1 == o2 && n1 == n2 && x1 == x2 && a1 == a2,
            (
                Expr::Opaque {
                    nodedef: n1,
                    args: a1,
                    ..
                },
                Expr::Opaque {
                    nodedef: n2,
                    args: a2,
                    ..
                },
            ) => n1 == n2 && a1 == a2,
            _ => false,
        }
    }
}

impl Eq for Expr {}

impl Hash for Expr {
    fn hash<H: Hasher>(&self, h: &mut H) {
        std::mem::discriminant(self).hash(h);
        match self {
            Expr::Const(v) => value_key(v, h),
            Expr::Null => {}
            Expr::Param(i) => i.hash(h),
            Expr::Geom(g) => g.hash(h),
            Expr::Op {
                op,
                nodedef,
                output,
                args,
            } => {
                op.hash(h);
                nodedef.hash(h);
                output.hash(h);
                args.hash(h);
            }
            Expr::Opaque { nodedef, args, .. } => {
                nodedef.hash(h);
                args.hash(h);
            }
        }
    }
}

/// One IR node.
#[derive(Clone, Debug)]
pub struct Node {
    /// What it computes.
    pub expr: Expr,
    /// Its type.
    pub ty: Type,
    /// The element path of the document node it came from (for diagnostics and CLIF
    /// comments); nodes from nodegraph implementations carry `instance/inner`.
    pub name: Arc<str>,
}

/// A requested output of the graph.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    /// The element path (`nodegraph1/out`, `material1`), or `shader/input` for the inputs
    /// handed to the host from an opaque shader.
    pub name: String,
    /// Its type.
    pub ty: Type,
    /// The node computing it.
    pub value: Handle,
}

/// A run-time parameter: an input kept out of folding so that it can change without a
/// recompile.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// The input's element path (`add1/in2`).
    pub name: String,
    /// Its type.
    pub ty: Type,
    /// Its value at build time.
    pub default: Value,
}

/// A node that reads texture files, and where it came from: evaluators bind its files
/// (see `texture::bind`) and name this element in errors.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureSite {
    /// The node.
    pub node: Handle,
    /// The document element's position.
    pub span: crate::diag::Span,
    /// The element path.
    pub element: String,
    /// The folder that relative file names resolve against (the main document's).
    pub base_dir: Option<std::path::PathBuf>,
}

/// A typed graph, its outputs and run-time parameters.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    /// Nodes, arguments before users.
    pub nodes: Vec<Node>,
    /// Requested outputs.
    pub outputs: Vec<Output>,
    /// Run-time parameters.
    pub params: Vec<Param>,
    /// The nodes that read texture files, in node order.
    pub textures: Vec<TextureSite>,
    /// Warnings and notes about the document that the build met, each place once (values
    /// whose trailing characters are ignored, literals on inputs that take their geometric
    /// default).
    pub warnings: Vec<crate::diag::Diagnostic>,
}

impl Graph {
    /// The node behind a handle.
    pub fn node(&self, h: Handle) -> &Node {
        &self.nodes[h.0 as usize]
    }

    /// The nodes that `roots` reach (themselves included), in node order. The cost is that
    /// of what is reached, not of the whole graph.
    pub fn reached(&self, roots: &[Handle]) -> Vec<Handle> {
        let mut seen = std::collections::HashSet::new();
        let mut stack: Vec<Handle> = roots.to_vec();
        let mut out = vec![];
        while let Some(h) = stack.pop() {
            if seen.insert(h) {
                out.push(h);
                stack.extend_from_slice(self.node(h).expr.args());
            }
        }
        out.sort_unstable();
        out
    }

    /// The graph of some of this graph's outputs (indices of [`Graph::outputs`]): only the
    /// nodes, parameters and texture sites they reach, in the same order; no warnings. The
    /// cost is that of the extracted graph (plus one pass over the parameters and texture
    /// sites).
    pub fn extract(&self, outputs: &[usize]) -> Graph {
        let roots: Vec<Handle> = outputs.iter().map(|&i| self.outputs[i].value).collect();
        let live = self.reached(&roots);
        let remap: std::collections::HashMap<Handle, Handle> = live
            .iter()
            .enumerate()
            .map(|(i, h)| (*h, Handle(i as u32)))
            .collect();
        let mut params = vec![];
        let mut param_map = std::collections::HashMap::new();
        let mut nodes = Vec::with_capacity(live.len());
        for h in &live {
            let mut node = self.node(*h).clone();
            for a in node.expr.args_mut() {
                *a = remap[a];
            }
            if let Expr::Param(p) = &mut node.expr {
                let next = param_map.len() as u32;
                let k = *param_map.entry(*p).or_insert(next);
                if k == next {
                    params.push(self.params[*p as usize].clone());
                }
                *p = k;
            }
            nodes.push(node);
        }
        Graph {
            nodes,
            outputs: outputs
                .iter()
                .map(|&i| {
                    let o = &self.outputs[i];
                    Output {
                        value: remap[&o.value],
                        ..o.clone()
                    }
                })
                .collect(),
            params,
            textures: self
                .textures
                .iter()
                .filter_map(|t| {
                    remap.get(&t.node).map(|n| TextureSite {
                        node: *n,
                        ..t.clone()
                    })
                })
                .collect(),
            warnings: vec![],
        }
    }

    /// Removes every node that no output reaches, keeping order (dead-node elimination).
    pub fn eliminate_dead(&mut self) {
        let mut live = vec![false; self.nodes.len()];
        for o in &self.outputs {
            live[o.value.0 as usize] = true;
        }
        for i in (0..self.nodes.len()).rev() {
            if live[i] {
                for a in self.nodes[i].expr.args() {
                    live[a.0 as usize] = true;
                }
            }
        }
        let mut remap = vec![u32::MAX; self.nodes.len()];
        let mut kept = Vec::with_capacity(self.nodes.len());
        for (i, node) in std::mem::take(&mut self.nodes).into_iter().enumerate() {
            if live[i] {
                remap[i] = kept.len() as u32;
                let mut node = node;
                for a in node.expr.args_mut() {
                    *a = Handle(remap[a.0 as usize]);
                }
                kept.push(node);
            }
        }
        self.nodes = kept;
        for o in &mut self.outputs {
            o.value = Handle(remap[o.value.0 as usize]);
        }
        self.textures.retain_mut(|t| {
            t.node = Handle(remap[t.node.0 as usize]);
            t.node.0 != u32::MAX
        });
    }

    /// Checks the architecture invariant (arguments precede users, outputs in range).
    pub fn validate(&self) -> Result<(), String> {
        for (i, n) in self.nodes.iter().enumerate() {
            for a in n.expr.args() {
                if a.0 as usize >= i {
                    return Err(format!("node %{i} uses %{} which does not precede it", a.0));
                }
            }
            if let Expr::Param(p) = n.expr {
                if p as usize >= self.params.len() {
                    return Err(format!(
                        "node %{i} reads parameter {p} of {}",
                        self.params.len()
                    ));
                }
            }
        }
        for o in &self.outputs {
            if o.value.0 as usize >= self.nodes.len() {
                return Err(format!("output {} is out of range", o.name));
            }
        }
        for t in &self.textures {
            if t.node.0 as usize >= self.nodes.len() {
                return Err(format!("texture site {} is out of range", t.element));
            }
        }
        Ok(())
    }
}
