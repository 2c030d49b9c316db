//! The reference interpreter over the IR, generic over f32 and f64.
//!
//! One forward pass over the graph's nodes (arguments precede users). Constants are
//! converted once; run-time parameters can change between evaluations without a rebuild.
//! Node semantics live in `ops/`, one file per node family, behind `ops::eval`; the JIT
//! reproduces the f32 results exactly.

pub(crate) mod ops;
mod value;

pub use value::{MAX_LANES, V};

use mxjit_runtime::{Real, ShadingContext};

use crate::ir::{Expr, Geom, Graph, Space};
use crate::types::{Type, Value};

/// An interpreter for one graph at precision `R` (f32 or f64).
pub struct Interp<'g, R: Real> {
    graph: &'g Graph,
    slots: Vec<V<'g, R>>,
    params: Vec<V<'g, R>>,
    textures: crate::texture::Bindings,
}

/// Why an interpreter cannot be made for a graph.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{node}: {message}")]
pub struct InterpError {
    /// The IR node's name.
    pub node: String,
    /// What is not supported.
    pub message: String,
}

impl<'g, R: Real> Interp<'g, R> {
    /// An interpreter for `graph`, with a texture store of its own that allows the
    /// document's folder only (see [`Interp::with_store`]). Fails when the graph has a
    /// node the interpreter does not implement or a texture file that cannot be bound.
    pub fn new(graph: &'g Graph) -> Result<Self, InterpError> {
        let store = crate::texture::TextureStore::new(Default::default());
        Self::with_store(graph, &store)
    }

    /// An interpreter for `graph` whose texture nodes read through `store` (shared with
    /// other interpreters and compiled materials: each file is decoded once).
    pub fn with_store(
        graph: &'g Graph,
        store: &std::sync::Arc<crate::texture::TextureStore>,
    ) -> Result<Self, InterpError> {
        let textures = crate::texture::bind(graph, store).map_err(|e| InterpError {
            node: e
                .diagnostics
                .first()
                .map(|d| d.path.clone())
                .unwrap_or_default(),
            message: e.to_string(),
        })?;
        let mut slots = Vec::with_capacity(graph.nodes.len());
        for n in &graph.nodes {
            if let Expr::Op { op, nodedef, .. } = &n.expr {
                if !ops::supported(*op) {
                    return Err(InterpError {
                        node: n.name.to_string(),
                        message: format!("{nodedef} is not implemented by the interpreter"),
                    });
                }
            }
            slots.push(match &n.expr {
                Expr::Const(v) => V::from_value(v),
                _ => V::Null,
            });
        }
        let params = graph
            .params
            .iter()
            .map(|p| V::from_value(&p.default))
            .collect();
        Ok(Interp {
            graph,
            slots,
            params,
            textures,
        })
    }

    /// Sets run-time parameter `index` (see [`crate::ir::Param`]) to a float-based,
    /// integer or boolean value; no rebuild. String parameters are fixed at build time.
    pub fn set_param(&mut self, index: usize, value: &Value) -> Result<(), InterpError> {
        let p = self.graph.params.get(index).ok_or_else(|| InterpError {
            node: format!("param {index}"),
            message: "no such parameter".into(),
        })?;
        if value.ty() != p.ty {
            return Err(InterpError {
                node: p.name.clone(),
                message: format!("parameter is {} but the value is {}", p.ty, value.ty()),
            });
        }
        self.params[index] = V::from_owned(value).ok_or_else(|| InterpError {
            node: p.name.clone(),
            message: "string parameters are fixed at build time".into(),
        })?;
        Ok(())
    }

    /// Evaluates every node at `ctx`; returns the outputs in [`Graph::outputs`] order.
    pub fn eval(&mut self, ctx: &ShadingContext) -> Vec<V<'g, R>> {
        let g = self.graph;
        for (i, n) in g.nodes.iter().enumerate() {
            let v = match &n.expr {
                Expr::Const(_) => continue,
                Expr::Null | Expr::Opaque { .. } => V::Null,
                Expr::Param(p) => self.params[*p as usize],
                Expr::Geom(geom) => read_geom(geom, &n.ty, ctx),
                Expr::Op {
                    op, output, args, ..
                } => {
                    // The arguments by reference, on the stack for up to 8 of them.
                    let args: smallvec::SmallVec<[&V<'g, R>; 8]> =
                        args.iter().map(|h| &self.slots[h.0 as usize]).collect();
                    let cx = ops::Cx {
                        args: &args,
                        ty: &n.ty,
                        output: *output,
                        ctx,
                        tex: self.textures.get(i).map(|t| &**t),
                    };
                    ops::eval(*op, &cx)
                }
            };
            self.slots[i] = v;
        }
        g.outputs
            .iter()
            .map(|o| self.slots[o.value.0 as usize])
            .collect()
    }
}

fn space_pick<'a>(s: Space, object: &'a [f32; 3], world: &'a [f32; 3]) -> &'a [f32; 3] {
    match s {
        Space::World => world,
        Space::Object | Space::Model => object,
    }
}

fn read_geom<'g, R: Real>(geom: &Geom, ty: &Type, ctx: &ShadingContext) -> V<'g, R> {
    let v3 = |a: &[f32; 3]| {
        V::f(&[
            R::lit(a[0] as f64),
            R::lit(a[1] as f64),
            R::lit(a[2] as f64),
        ])
    };
    match geom {
        Geom::Position(s) => v3(space_pick(*s, &ctx.position_object, &ctx.position_world)),
        Geom::Normal(s) => v3(space_pick(*s, &ctx.normal_object, &ctx.normal_world)),
        Geom::Tangent(s, _) => v3(space_pick(*s, &ctx.tangent_object, &ctx.tangent_world)),
        Geom::Bitangent(s, _) => v3(space_pick(*s, &ctx.bitangent_object, &ctx.bitangent_world)),
        Geom::Texcoord(i) => {
            let t = ctx.texcoord.get(*i as usize).copied().unwrap_or([0.0; 3]);
            let n = ty.lanes().unwrap_or(2).min(3);
            V::from_fn(n, |k| R::lit(t[k] as f64))
        }
        Geom::GeomColor(i) => {
            let c = ctx.geomcolor.get(*i as usize).copied().unwrap_or([0.0; 4]);
            let n = ty.lanes().unwrap_or(3).min(4);
            V::from_fn(n, |k| R::lit(c[k] as f64))
        }
        Geom::TexcoordDeriv(a) => {
            let f = ctx.footprint;
            let d = if *a == 0 {
                [f[0], f[1], 0.0]
            } else {
                [f[2], f[3], 0.0]
            };
            let n = ty.lanes().unwrap_or(2).min(3);
            V::from_fn(n, |k| R::lit(d[k] as f64))
        }
        Geom::PositionDeriv(s, a) => {
            let w = matches!(s, Space::World) as usize;
            v3(&ctx.position_derivs[2 * w + (*a as usize & 1)])
        }
        Geom::Frame => V::scalar(R::lit(ctx.frame as f64)),
        Geom::Time => V::scalar(R::lit(ctx.time as f64)),
    }
}

/// Builds one output of a document given as text and evaluates it at `ctx` in precision `R`
/// (a convenience for tests and tools). `fold` chooses whether the IR is constant-folded.
/// Float values may be written `inf` and `nan` ([`crate::ir::BuildOptions::nonfinite_literals`]).
pub fn eval_str<R: Real>(
    text: &str,
    output: &str,
    ctx: &ShadingContext,
    fold: bool,
) -> Result<Option<Value>, String> {
    let doc = std::sync::Arc::new(
        crate::front::load_str(text, "<string>", &Default::default()).map_err(|e| e.to_string())?,
    );
    let lib = crate::library::Library::stdlib()
        .for_document(&doc)
        .map_err(|e| e.to_string())?;
    let opts = crate::ir::BuildOptions {
        fold,
        nonfinite_literals: true,
        ..Default::default()
    };
    let req = crate::ir::Request::Paths(vec![output.to_string()]);
    let g = crate::ir::build(&lib, &doc, &req, &opts).map_err(|e| e.to_string())?;
    let mut it = Interp::<R>::new(&g).map_err(|e| e.to_string())?;
    let out = it.eval(ctx);
    Ok(out[0].to_value(&g.outputs[0].ty))
}
