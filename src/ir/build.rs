//! Building the IR from a document: nodedef resolution, defaults and defaultgeomprops,
//! interface bindings, nodegraph flattening, constant folding and common-subexpression
//! elimination as nodes are created, dead-node elimination at the end.
//!
//! The walk from the requested outputs to their sources uses an explicit work stack, so a
//! 100,000-node chain or deeply nested nodegraphs cannot overflow the native stack.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

mod derive;

pub(crate) use derive::file_args as texture_file_args;

use super::fold::{self, Folded};
use super::{Expr, Geom, Graph, Handle, Node, Output, Param, Space};
use crate::diag::{Diagnostic, Error, Result, Severity, Span};
use crate::document::{Document, ElemId};
use crate::library::{DefId, Impl, Library};
use crate::ops::Op;
use crate::resolve;
use crate::types::{Type, Value};

/// Which outputs to build.
#[derive(Clone, Debug, PartialEq)]
pub enum Request {
    /// Every element a host may evaluate ([`resolve::outputs`]: materials, nodegraph
    /// outputs, top-level outputs).
    All,
    /// These element paths (`nodegraph1/out`, `material1`, a node path for its sole output).
    Paths(Vec<String>),
}

/// Options of [`build`].
#[derive(Clone, Debug)]
pub struct BuildOptions {
    /// Input element paths (`add1/in2`) kept as run-time parameters instead of constants.
    pub params: Vec<String>,
    /// Fold constant subgraphs (default true).
    pub fold: bool,
    /// Deepest nesting of nodegraph instances (default 100,000). A definition cannot
    /// instantiate itself, so nesting is at most as deep as the document has definitions.
    pub max_nesting: usize,
    /// Most IR nodes created.
    pub max_nodes: usize,
    /// Convert color textures from their file's `colorspace` to the document's working
    /// color space (default true). Off, color textures give their files' values, as a
    /// shader generator without a color management system does (the reference oracle).
    pub color_management: bool,
    /// Hand the inputs of opaque surface shaders to the host (default false): for every
    /// requested output that is an opaque shader (standard_surface, open_pbr_surface,
    /// gltf_pbr, UsdPreviewSurface, ...), or a `surfacematerial` whose `surfaceshader` is
    /// one, each of the shader's value inputs (float-based, integer, boolean; not closures
    /// or strings) becomes one more output, named `<output>/<input>` (`M_marble/base_color`),
    /// after the requested outputs. Those are what a renderer's own BSDF reads.
    pub shader_inputs: bool,
    /// Read `inf`, `-inf` and `nan` in the document's float values (default false: an error,
    /// as in MaterialX). For tests and tools that write non-finite values into documents
    /// ([`crate::types::Syntax::nonfinite`]).
    pub nonfinite_literals: bool,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            params: vec![],
            fold: true,
            max_nesting: 100_000,
            max_nodes: 10_000_000,
            color_management: true,
            shader_inputs: false,
            nonfinite_literals: false,
        }
    }
}

type ScopeId = u32;

enum ScopeKind {
    /// The document's top level (interface: the root's `<input>` children).
    Document,
    /// A compound nodegraph of the document (interface: its `<input>` children).
    Compound,
    /// An instance of a functional nodegraph: the instance's inputs bound by name.
    Instance {
        bindings: HashMap<String, Handle>,
        def: DefId,
    },
}

struct Scope {
    doc: Arc<Document>,
    graph: ElemId,
    parent: Option<ScopeId>,
    /// For an instance scope: the node instance (in `parent`) it implements.
    instance: Option<ElemId>,
    kind: ScopeKind,
    prefix: String,
    depth: usize,
    /// The color-space environment the scope's texture nodes read (see
    /// [`Builder::colorspace_env`]).
    colorspaces: u32,
}

/// What an instance of a nodegraph definition computes depends on: the definition, the
/// handles bound to its inputs, and the color-space environment of the instance.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct InstanceKey {
    def: DefId,
    args: Vec<Handle>,
    colorspaces: u32,
}

/// A color-space environment: the `colorspace` an instance element inherits, the
/// `colorspace` of each of its inputs, and the environment of the instance it is in.
type ColorspaceEnv = (Option<String>, Vec<(String, String)>, u32);

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum Want {
    /// Output `out` (empty: the sole output) of node instance `elem`.
    Node(ScopeId, ElemId, String),
    /// What an `<output>` element (or a nodegraph `<input>` with a connection) is connected to.
    Port(ScopeId, ElemId),
}

enum Src {
    Ready(Handle),
    Need(Want),
    /// No connection and no value.
    None,
}

struct Builder<'a> {
    lib: &'a Library,
    opts: &'a BuildOptions,
    params: HashSet<&'a str>,
    graph: Graph,
    cse: HashMap<(Expr, Type), Handle>,
    scopes: Vec<Scope>,
    compound: HashMap<ElemId, ScopeId>,
    /// Every instance scope, shared by all instances with the same key.
    instances: HashMap<InstanceKey, ScopeId>,
    /// Interned color-space environments (0: none).
    colorspace_envs: HashMap<ColorspaceEnv, u32>,
    done: HashMap<Want, Handle>,
    visiting: HashSet<Want>,
    defs: HashMap<(usize, ElemId), DefId>,
    /// Data-typed opaque nodes and the error to give if anything but a closure uses them.
    opaque_data: HashMap<Handle, Diagnostic>,
    /// Index in `graph.textures` of each texture node's site.
    texture_sites: HashMap<Handle, usize>,
    /// Where a warning or note was given already (each place is reported once).
    warned: HashSet<(Span, String)>,
}

/// Builds the IR of the requested outputs of `doc`: one graph with every output, or the
/// errors of the outputs that failed.
pub fn build(
    lib: &Library,
    doc: &Arc<Document>,
    req: &Request,
    opts: &BuildOptions,
) -> Result<Graph> {
    let targets: Vec<(String, ElemId)> = match req {
        Request::All => resolve::outputs(doc)
            .into_iter()
            .map(|r| (r.path, r.elem))
            .collect(),
        Request::Paths(paths) => {
            let mut out = vec![];
            for p in paths {
                out.push((p.clone(), target(doc, p)?));
            }
            out
        }
    };
    let mut b = Builder::new(lib, doc, opts);
    let mut errors = vec![];
    for (name, elem) in targets {
        if let Err(d) = b.output(name, elem) {
            errors.push(d);
        }
    }
    if !errors.is_empty() {
        return Err(Error {
            diagnostics: errors,
        });
    }
    let all: Vec<usize> = (0..b.graph.outputs.len()).collect();
    b.check_opaque_data(&all)?;
    let mut g = b.graph;
    if opts.shader_inputs {
        add_shader_inputs(&mut g);
    }
    g.eliminate_dead();
    debug_assert_eq!(g.validate(), Ok(()));
    Ok(g)
}

/// What [`build_each`] gives.
#[derive(Debug)]
pub struct Built {
    /// One graph per requested path, holding only what that path reaches, or the errors
    /// of building it.
    pub graphs: Vec<Result<Graph>>,
    /// The warnings and notes of the whole build, each place once (the graphs carry none).
    pub warnings: Vec<Diagnostic>,
}

/// Builds one graph per path of `doc` in one build: what the paths share (nodes,
/// nodegraph instances with the same definition and bound inputs) is built once, so the
/// work is that of one graph with every output; each graph then holds only what its path
/// reaches. A path that fails to build leaves the others unaffected.
pub fn build_each(
    lib: &Library,
    doc: &Arc<Document>,
    paths: &[String],
    opts: &BuildOptions,
) -> Built {
    let mut b = Builder::new(lib, doc, opts);
    let slots: Vec<Result<usize>> = paths
        .iter()
        .map(|p| {
            let elem = target(doc, p)?;
            b.output(p.clone(), elem)?;
            let i = b.graph.outputs.len() - 1;
            b.check_opaque_data(&[i])?;
            Ok(i)
        })
        .collect();
    let warnings = std::mem::take(&mut b.graph.warnings);
    let whole = b.graph;
    let graphs = slots
        .into_iter()
        .map(|slot| {
            let mut g = whole.extract(&[slot?]);
            if opts.shader_inputs {
                add_shader_inputs(&mut g);
            }
            debug_assert_eq!(g.validate(), Ok(()));
            Ok(g)
        })
        .collect();
    Built { graphs, warnings }
}

/// The element a requested path names.
fn target(doc: &Document, p: &str) -> Result<ElemId> {
    find_path(doc, p).ok_or_else(|| {
        Error::from(Diagnostic::new(
            doc.root().span.clone(),
            p,
            format!("no element '{p}' in the document"),
        ))
    })
}

/// The outputs of [`BuildOptions::shader_inputs`].
fn add_shader_inputs(g: &mut Graph) {
    let mut extra = vec![];
    for o in &g.outputs {
        let mut h = o.value;
        if let Expr::Op {
            op: Op::SurfaceMaterial,
            args,
            ..
        } = &g.node(h).expr
        {
            match args.first() {
                Some(a) => h = *a,
                None => continue,
            }
        }
        let n = g.node(h);
        let Expr::Opaque { names, args, .. } = &n.expr else {
            continue;
        };
        if !crate::library::is_closure(&n.ty) {
            continue;
        }
        for (input, a) in names.iter().zip(args.iter()) {
            let ty = g.node(*a).ty.clone();
            if ty.lanes().is_some() || matches!(ty, Type::Integer | Type::Boolean) {
                extra.push(Output {
                    name: format!("{}/{input}", o.name),
                    ty,
                    value: *a,
                });
            }
        }
    }
    g.outputs.extend(extra);
}

/// The most `/`-separated segments a scope prefix (and so an IR node name) keeps: deeper
/// instances keep the outermost and innermost halves around a `…`, so that names stay
/// short and a chain of N nested instances costs O(N), not O(N²).
const NAME_SEGMENTS: usize = 16;

/// `prefix` (ending in `/`) with at most [`NAME_SEGMENTS`] segments besides `…`.
fn elide(prefix: String) -> String {
    let segs: Vec<&str> = prefix.trim_end_matches('/').split('/').collect();
    let kept: Vec<&str> = segs.iter().copied().filter(|s| *s != "…").collect();
    if kept.len() <= NAME_SEGMENTS {
        return prefix;
    }
    let half = NAME_SEGMENTS / 2;
    let mut out = kept[..half].join("/");
    out.push_str("/…/");
    out.push_str(&kept[kept.len() - half..].join("/"));
    out.push('/');
    out
}

/// Finds an element by its name path.
pub(crate) fn find_path(doc: &Document, path: &str) -> Option<ElemId> {
    let mut cur = Document::ROOT;
    for part in path.split('/') {
        cur = doc.child(cur, part)?;
    }
    Some(cur)
}

impl<'a> Builder<'a> {
    fn new(lib: &'a Library, doc: &Arc<Document>, opts: &'a BuildOptions) -> Builder<'a> {
        Builder {
            lib,
            opts,
            params: opts.params.iter().map(|s| s.as_str()).collect(),
            graph: Graph::default(),
            cse: HashMap::new(),
            scopes: vec![Scope {
                doc: doc.clone(),
                graph: Document::ROOT,
                parent: None,
                instance: None,
                kind: ScopeKind::Document,
                prefix: String::new(),
                depth: 0,
                colorspaces: 0,
            }],
            compound: HashMap::new(),
            instances: HashMap::new(),
            colorspace_envs: HashMap::new(),
            done: HashMap::new(),
            visiting: HashSet::new(),
            defs: HashMap::new(),
            opaque_data: HashMap::new(),
            texture_sites: HashMap::new(),
            warned: HashSet::new(),
        }
    }

    /// Builds output `name`, the element `elem` (an `<output>` or a node), and appends it
    /// to the graph's outputs.
    fn output(&mut self, name: String, elem: ElemId) -> std::result::Result<(), Diagnostic> {
        let doc = self.scopes[0].doc.clone();
        let e = doc.get(elem);
        let want = if e.category == "output" {
            let scope = match e.parent {
                Some(p) if p != Document::ROOT => self.compound_scope(p),
                _ => 0,
            };
            Want::Port(scope, elem)
        } else if resolve::is_node_category(&e.category) {
            let scope = match e.parent {
                Some(p) if p != Document::ROOT => self.compound_scope(p),
                _ => 0,
            };
            Want::Node(scope, elem, String::new())
        } else {
            return Err(Diagnostic::new(
                e.span.clone(),
                name,
                format!("<{}> is not an output or a node", e.category),
            ));
        };
        let h = self.run(want)?;
        let ty = self.graph.node(h).ty.clone();
        self.graph.outputs.push(Output { name, ty, value: h });
        Ok(())
    }

    /// Records a warning or note about the document, once per place and message (a
    /// nodegraph definition instantiated many times is reported once).
    fn warn(&mut self, d: Diagnostic) {
        if self.warned.insert((d.span.clone(), d.message.clone())) {
            self.graph.warnings.push(d);
        }
    }

    /// A data-typed opaque node may only feed closure-typed opaque nodes (never an output
    /// or an evaluated node): checked over what `outputs` (indices of `graph.outputs`) reach.
    fn check_opaque_data(&self, outputs: &[usize]) -> Result<()> {
        if self.opaque_data.is_empty() {
            return Ok(());
        }
        let g = &self.graph;
        let roots: Vec<Handle> = outputs.iter().map(|&i| g.outputs[i].value).collect();
        let mut bad: Vec<Handle> = roots
            .iter()
            .copied()
            .filter(|h| self.opaque_data.contains_key(h))
            .collect();
        for h in g.reached(&roots) {
            let n = g.node(h);
            let closure_user =
                matches!(n.expr, Expr::Opaque { .. }) && crate::library::is_closure(&n.ty);
            if !closure_user {
                bad.extend(
                    n.expr
                        .args()
                        .iter()
                        .filter(|a| self.opaque_data.contains_key(a)),
                );
            }
        }
        match bad.first() {
            Some(h) => Err(self.opaque_data[h].clone().into()),
            None => Ok(()),
        }
    }

    fn compound_scope(&mut self, graph: ElemId) -> ScopeId {
        if let Some(s) = self.compound.get(&graph) {
            return *s;
        }
        let doc = self.scopes[0].doc.clone();
        let id = self.scopes.len() as ScopeId;
        self.scopes.push(Scope {
            prefix: format!("{}/", doc.path(graph)),
            doc,
            graph,
            parent: Some(0),
            instance: None,
            kind: ScopeKind::Compound,
            depth: 1,
            colorspaces: 0,
        });
        self.compound.insert(graph, id);
        id
    }

    /// The IR name of an element: the scope's prefix and the element's name; an input of a
    /// node is named `node/input`.
    fn name_of(&self, scope: ScopeId, elem: ElemId) -> String {
        let s = &self.scopes[scope as usize];
        let e = s.doc.get(elem);
        match e.parent.map(|p| s.doc.get(p)) {
            Some(p) if e.category == "input" && resolve::is_node_category(&p.category) => {
                format!("{}{}/{}", s.prefix, p.name, e.name)
            }
            _ => format!("{}{}", s.prefix, e.name),
        }
    }

    fn diag(&self, scope: ScopeId, elem: ElemId, msg: String) -> Diagnostic {
        let s = &self.scopes[scope as usize];
        let e = s.doc.get(elem);
        let mut d = Diagnostic::new(e.span.clone(), s.doc.path(elem), msg);
        // Name the instance chain for errors inside nodegraph implementations (the
        // innermost ones, then how many more).
        const SHOWN: usize = 8;
        let mut cur = Some(scope);
        let mut more = 0;
        while let Some(c) = cur {
            let sc = &self.scopes[c as usize];
            if let ScopeKind::Instance { .. } = sc.kind {
                if d.notes.len() < SHOWN {
                    d = d.note(format!(
                        "inside the nodegraph instance {}",
                        sc.prefix.trim_end_matches('/')
                    ));
                } else {
                    more += 1;
                }
            }
            cur = sc.parent;
        }
        if more > 0 {
            d = d.note(format!("inside {more} more enclosing nodegraph instances"));
        }
        d
    }

    fn add(&mut self, expr: Expr, ty: Type, name: &str) -> std::result::Result<Handle, Diagnostic> {
        if self.opts.fold {
            if let Expr::Op {
                op,
                ref nodedef,
                output,
                ref args,
            } = expr
            {
                match fold::fold(op, nodedef, output, &ty, args, &self.graph) {
                    Folded::Const(v) => return self.add_raw(Expr::Const(v), ty, name),
                    Folded::Forward(h) => return Ok(h),
                    Folded::No => {}
                }
            }
        }
        self.add_raw(expr, ty, name)
    }

    fn add_raw(
        &mut self,
        expr: Expr,
        ty: Type,
        name: &str,
    ) -> std::result::Result<Handle, Diagnostic> {
        let key = (expr, ty);
        if let Some(h) = self.cse.get(&key) {
            return Ok(*h);
        }
        if self.graph.nodes.len() >= self.opts.max_nodes {
            return Err(Diagnostic::new(
                crate::diag::Span::builtin(),
                name,
                format!(
                    "the graph has more than {} nodes (the limit, BuildOptions::max_nodes)",
                    self.opts.max_nodes
                ),
            ));
        }
        let h = Handle(self.graph.nodes.len() as u32);
        self.graph.nodes.push(Node {
            expr: key.0.clone(),
            ty: key.1.clone(),
            name: Arc::from(name),
        });
        self.cse.insert(key, h);
        Ok(h)
    }

    fn constant(&mut self, v: Value, name: &str) -> std::result::Result<Handle, Diagnostic> {
        let ty = v.ty();
        self.add_raw(Expr::Const(v), ty, name)
    }

    /// Runs the work stack until `root` is built.
    fn run(&mut self, root: Want) -> std::result::Result<Handle, Diagnostic> {
        if let Some(h) = self.done.get(&root) {
            return Ok(*h);
        }
        // `visiting` holds the wants that have asked for their sources and wait for them:
        // the current path. A want that is only pushed may be pushed again (a diamond);
        // meeting a want of the current path again is a cycle.
        // A run that failed leaves its path behind: start clean, or a later output reading a
        // node of that path would see a cycle.
        self.visiting.clear();
        let mut stack = vec![root.clone()];
        while let Some(w) = stack.last().cloned() {
            if self.done.contains_key(&w) {
                stack.pop();
                continue;
            }
            let stepped = match self.step(&w) {
                Ok(r) => r,
                Err(d) => return Err(self.place(d, &w)),
            };
            match stepped {
                Ok(h) => {
                    self.done.insert(w.clone(), h);
                    self.visiting.remove(&w);
                    stack.pop();
                }
                Err(mut needs) => {
                    self.visiting.insert(w.clone());
                    // The same source may feed several inputs (x * x): want it once.
                    let mut seen = HashSet::new();
                    needs.retain(|n| seen.insert(n.clone()));
                    for n in needs {
                        if self.done.contains_key(&n) {
                            continue;
                        }
                        if self.visiting.contains(&n) {
                            let path: Vec<Want> = stack
                                .iter()
                                .filter(|x| self.visiting.contains(*x))
                                .cloned()
                                .collect();
                            return Err(self.cycle_error(&path, &n));
                        }
                        stack.push(n);
                    }
                }
            }
        }
        self.done.get(&root).copied().ok_or_else(|| {
            Diagnostic::new(crate::diag::Span::builtin(), "", "internal: unbuilt output")
        })
    }

    /// An error raised where no element was at hand (a limit of [`BuildOptions`]) placed at
    /// the element `w` builds.
    fn place(&self, d: Diagnostic, w: &Want) -> Diagnostic {
        if &*d.span.file != "<builtin>" {
            return d;
        }
        let (s, e) = match w {
            Want::Node(s, e, _) | Want::Port(s, e) => (*s, *e),
        };
        let mut placed = self.diag(s, e, d.message);
        placed.notes.extend(d.notes);
        placed
    }

    fn want_label(&self, w: &Want) -> String {
        match w {
            Want::Node(s, e, _) | Want::Port(s, e) => {
                let sc = &self.scopes[*s as usize];
                if sc.prefix.is_empty() || matches!(sc.kind, ScopeKind::Compound) {
                    sc.doc.path(*e)
                } else {
                    self.name_of(*s, *e)
                }
            }
        }
    }

    fn cycle_error(&mut self, stack: &[Want], again: &Want) -> Diagnostic {
        let start = stack.iter().position(|w| w == again).unwrap_or(0);
        let chain: Vec<String> = stack[start..]
            .iter()
            .filter(|w| matches!(w, Want::Node(..)))
            .map(|w| self.want_label(w))
            .collect();
        let (s, e) = match again {
            Want::Node(s, e, _) | Want::Port(s, e) => (*s, *e),
        };
        let mut d = self.diag(
            s,
            e,
            format!("cycle: {} depends on itself", self.want_label(again)),
        );
        if !chain.is_empty() {
            d = d.note(format!("through {}", chain.join(" -> ")));
        }
        d
    }

    /// One step: the handle of `w`, or the wants it still needs.
    #[allow(clippy::type_complexity)]
    fn step(
        &mut self,
        w: &Want,
    ) -> std::result::Result<std::result::Result<Handle, Vec<Want>>, Diagnostic> {
        match w {
            Want::Port(scope, elem) => {
                let scope = *scope;
                let elem = *elem;
                match self.source(scope, elem)? {
                    Src::Ready(h) => Ok(Ok(h)),
                    Src::Need(n) => Ok(Err(vec![n])),
                    Src::None => {
                        let s = &self.scopes[scope as usize];
                        let e = s.doc.get(elem);
                        let ty = Type::from_name(e.attr("type").unwrap_or(""));
                        match Value::zero(&ty) {
                            Some(v) => Ok(Ok(self.constant(v, &self.name_of(scope, elem))?)),
                            None => Ok(Ok(self.add_raw(
                                Expr::Null,
                                ty,
                                &self.name_of(scope, elem),
                            )?)),
                        }
                    }
                }
            }
            Want::Node(scope, elem, out) => self.node(*scope, *elem, out),
        }
    }

    /// The source of an input or output element: a connection, a value, or nothing.
    fn source(&mut self, scope: ScopeId, elem: ElemId) -> std::result::Result<Src, Diagnostic> {
        let sc = &self.scopes[scope as usize];
        let doc = sc.doc.clone();
        let e = doc.get(elem);
        let graph = sc.graph;
        let ty = Type::from_name(e.attr("type").unwrap_or(""));
        // The graph the connection names are looked up in: an interface input of a
        // nodegraph connects to the graph's parent (the document).
        let owner = e.parent.unwrap_or(Document::ROOT);
        let is_interface_input = e.category == "input"
            && (owner == graph)
            && matches!(
                self.scopes[scope as usize].kind,
                ScopeKind::Compound | ScopeKind::Document
            );
        // `nodename` naming a nodegraph (with `output`) is accepted as a nodegraph connection.
        let graph_by_nodename = e
            .attr_nonempty("nodename")
            .filter(|_| graph == Document::ROOT && (e.category == "output" || owner != graph))
            .filter(|n| {
                doc.child(Document::ROOT, n)
                    .is_some_and(|g| doc.get(g).category == "nodegraph")
            });
        if let Some(n) = e
            .attr_nonempty("nodename")
            .filter(|_| graph_by_nodename.is_none())
        {
            let (look_in, look_scope) = if e.category == "output" {
                (graph, scope)
            } else if is_interface_input {
                (
                    doc.get(graph).parent.unwrap_or(Document::ROOT),
                    self.scopes[scope as usize].parent.unwrap_or(0),
                )
            } else {
                // An input of a node: siblings of the node.
                (doc.get(owner).parent.unwrap_or(graph), scope)
            };
            let Some(target) = doc
                .child(look_in, n)
                .filter(|t| resolve::is_node_category(&doc.get(*t).category))
            else {
                return Err(self.diag(
                    scope,
                    elem,
                    format!("'{}' connects to node '{n}', which does not exist", e.name),
                ));
            };
            let out = e.attr("output").unwrap_or("").to_string();
            // Check the output name here, where the error can point at the connection.
            if let Ok(def) = self.nodedef(look_scope, target) {
                let nd = self.lib.get(def);
                let names: Vec<&str> = nd.outputs.iter().map(|o| o.name.as_str()).collect();
                if out.is_empty() && names.len() > 1 {
                    return Err(self.diag(
                        scope,
                        elem,
                        format!(
                            "'{}' connects to node '{n}', which has several outputs ({}); name one with output=",
                            e.name,
                            names.join(", ")
                        ),
                    ));
                }
                if !out.is_empty() && !names.contains(&out.as_str()) {
                    return Err(self.diag(
                        scope,
                        elem,
                        format!(
                            "'{}' connects to output '{out}' of node '{n}' ({}), which has only {}",
                            e.name,
                            nd.name,
                            names.join(", ")
                        ),
                    ));
                }
            }
            let w = Want::Node(look_scope, target, out);
            return Ok(match self.done.get(&w) {
                Some(h) => Src::Ready(self.check_type(scope, elem, &ty, *h)?),
                None => Src::Need(w),
            });
        }
        if let Some(gname) = e.attr_nonempty("nodegraph").or(graph_by_nodename) {
            let Some(g) = doc
                .child(Document::ROOT, gname)
                .filter(|g| doc.get(*g).category == "nodegraph")
            else {
                return Err(self.diag(
                    scope,
                    elem,
                    format!(
                        "'{}' connects to nodegraph '{gname}', which does not exist",
                        e.name
                    ),
                ));
            };
            let outs: Vec<ElemId> = doc.children_of(g, "output").collect();
            let o = match e.attr_nonempty("output") {
                Some(on) => outs.iter().copied().find(|o| doc.get(*o).name == on),
                None if outs.len() == 1 => Some(outs[0]),
                None => None,
            };
            let Some(o) = o else {
                if e.attr_nonempty("output").is_none() {
                    let names: Vec<&str> = outs.iter().map(|o| doc.get(*o).name.as_str()).collect();
                    return Err(self.diag(
                        scope,
                        elem,
                        format!(
                            "'{}' connects to nodegraph '{gname}', which has several outputs ({}); name one with output=",
                            e.name,
                            names.join(", ")
                        ),
                    ));
                }
                return Err(self.diag(
                    scope,
                    elem,
                    format!(
                        "'{}' connects to output '{}' of nodegraph '{gname}', which does not exist",
                        e.name,
                        e.attr("output").unwrap_or("")
                    ),
                ));
            };
            let gs = self.compound_scope(g);
            let w = Want::Port(gs, o);
            return Ok(match self.done.get(&w) {
                Some(h) => Src::Ready(self.check_type(scope, elem, &ty, *h)?),
                None => Src::Need(w),
            });
        }
        if let Some(iname) = e.attr_nonempty("interfacename") {
            let sc = &self.scopes[scope as usize];
            match &sc.kind {
                ScopeKind::Instance { bindings, def } => {
                    let Some(h) = bindings.get(iname).copied() else {
                        let nd = self.lib.get(*def).name.clone();
                        return Err(self.diag(
                            scope,
                            elem,
                            format!("interfacename '{iname}' names no input of {nd}"),
                        ));
                    };
                    return Ok(Src::Ready(self.check_type(scope, elem, &ty, h)?));
                }
                ScopeKind::Compound | ScopeKind::Document => {
                    let g = sc.graph;
                    let iface = doc
                        .children_of(g, "input")
                        .find(|i| doc.get(*i).name == iname);
                    // A functional nodegraph built on its own: its interface is its nodedef's.
                    if iface.is_none() {
                        if let Some(def) = doc
                            .get(g)
                            .attr_nonempty("nodedef")
                            .and_then(|n| self.lib.by_name(n))
                        {
                            let nd = self.lib.get(def).clone();
                            if let Some(p) = nd.input(iname) {
                                let name = self.name_of(scope, elem);
                                let h = if let Some(gp) = &p.defaultgeomprop {
                                    self.geomprop(scope, elem, gp, &p.ty, &name)?
                                } else if let Some(v) =
                                    p.value.clone().or_else(|| Value::zero(&p.ty))
                                {
                                    self.constant(v, &name)?
                                } else {
                                    self.add_raw(Expr::Null, p.ty.clone(), &name)?
                                };
                                return Ok(Src::Ready(self.check_type(scope, elem, &ty, h)?));
                            }
                        }
                    }
                    let Some(iface) = iface else {
                        let gname = if g == Document::ROOT {
                            "the document".to_string()
                        } else {
                            format!("nodegraph '{}'", doc.get(g).name)
                        };
                        return Err(self.diag(
                            scope,
                            elem,
                            format!("interfacename '{iname}' names no input of {gname}"),
                        ));
                    };
                    if iface == elem {
                        return Err(self.diag(
                            scope,
                            elem,
                            format!("input '{iname}' is its own interface"),
                        ));
                    }
                    let w = Want::Port(scope, iface);
                    return Ok(match self.done.get(&w) {
                        Some(h) => Src::Ready(self.check_type(scope, elem, &ty, *h)?),
                        None => Src::Need(w),
                    });
                }
            }
        }
        if e.category == "output" {
            return Ok(Src::None);
        }
        // A nodegraph input that declares a geometric default gives that property when it
        // is unconnected, whatever value it writes (as MaterialX's shader generation).
        if let Some(gp) = e
            .attr_nonempty("defaultgeomprop")
            .filter(|_| is_interface_input)
        {
            if let Some(text) = e.attr_nonempty("value") {
                let mut d = self.diag(
                    scope,
                    elem,
                    format!(
                        "the value '{text}' of input '{}' is ignored: it declares the geometric default {gp}, which MaterialX gives it when it is unconnected",
                        e.name
                    ),
                );
                d.span = e.attr_span("value").clone();
                self.warn(d.with_severity(Severity::Note));
            }
            let name = self.name_of(scope, elem);
            let gp = gp.to_string();
            return Ok(Src::Ready(self.geomprop(scope, elem, &gp, &ty, &name)?));
        }
        if let Some(text) = e.attr("value") {
            if text.is_empty() && !ty.is_string() && !ty.is_array() {
                return Ok(Src::None);
            }
            if ty.is_shader() || matches!(ty, Type::Custom(_) | Type::Multioutput) {
                return Err(self.diag(
                    scope,
                    elem,
                    format!("input '{}' of type {ty} cannot have a value", e.name),
                ));
            }
            let syntax = crate::types::Syntax {
                nonfinite: self.opts.nonfinite_literals,
            };
            let (mut v, ignored) = Value::parse_noting(&ty, text, syntax).map_err(|err| {
                let mut d = self.diag(scope, elem, err.to_string());
                d.span = e.attr_span("value").clone();
                d
            })?;
            if !ignored.is_empty() {
                let msg = crate::types::Ignored::message(&ty, text, &ignored);
                let mut d = self.diag(scope, elem, msg);
                d.span = e.attr_span("value").clone();
                self.warn(d.with_severity(Severity::Warning));
            }
            // fileprefix / geomprefix, inherited from the element or its ancestors, prefix
            // filename and geomname values (MaterialX's resolved value string).
            let prefix_attr = match ty {
                Type::Filename => Some("fileprefix"),
                Type::Geomname => Some("geomprefix"),
                _ => None,
            };
            if let (Some(attr), Value::Str(t, s)) = (prefix_attr, &v) {
                if let Some(prefix) = doc.inherited(elem, attr).filter(|p| !p.is_empty()) {
                    if !s.is_empty() {
                        v = Value::Str(t.clone(), format!("{prefix}{s}"));
                    }
                }
            }
            if let Value::Str(Type::Filename, s) = &v {
                if s.contains('[') {
                    v = Value::Str(Type::Filename, self.substitute_tokens(scope, elem, s));
                }
            }
            let path = doc.path(elem);
            let name = self.name_of(scope, elem);
            let in_doc = !matches!(self.scopes[scope as usize].kind, ScopeKind::Instance { .. });
            if in_doc && self.params.contains(path.as_str()) {
                let idx = match self.graph.params.iter().position(|p| p.name == path) {
                    Some(i) => i,
                    None => {
                        self.graph.params.push(Param {
                            name: path.clone(),
                            ty: ty.clone(),
                            default: v,
                        });
                        self.graph.params.len() - 1
                    }
                };
                let h = self.add_raw(Expr::Param(idx as u32), ty.clone(), &name)?;
                return Ok(Src::Ready(
                    self.value_colorspace(scope, elem, h, &ty, &name)?,
                ));
            }
            let h = self.constant(v, &name)?;
            return Ok(Src::Ready(
                self.value_colorspace(scope, elem, h, &ty, &name)?,
            ));
        }
        Ok(Src::None)
    }

    fn check_type(
        &self,
        scope: ScopeId,
        elem: ElemId,
        want: &Type,
        h: Handle,
    ) -> std::result::Result<Handle, Diagnostic> {
        let got = &self.graph.node(h).ty;
        if want == got || want.name().is_empty() {
            return Ok(h);
        }
        let e = self.scopes[scope as usize].doc.get(elem);
        Err(self.diag(
            scope,
            elem,
            format!(
                "type mismatch: '{}' is {want} but what it connects to is {got}",
                e.name
            ),
        ))
    }

    fn nodedef(&mut self, scope: ScopeId, elem: ElemId) -> std::result::Result<DefId, Diagnostic> {
        let doc = self.scopes[scope as usize].doc.clone();
        let key = (Arc::as_ptr(&doc) as usize, elem);
        if let Some(d) = self.defs.get(&key) {
            return Ok(*d);
        }
        let d = resolve::nodedef_for(self.lib, &doc, elem)?;
        self.defs.insert(key, d);
        Ok(d)
    }

    #[allow(clippy::type_complexity)]
    fn node(
        &mut self,
        scope: ScopeId,
        elem: ElemId,
        out: &str,
    ) -> std::result::Result<std::result::Result<Handle, Vec<Want>>, Diagnostic> {
        let doc = self.scopes[scope as usize].doc.clone();
        let e = doc.get(elem);
        let def_id = self.nodedef(scope, elem)?;
        let nd = self.lib.get(def_id).clone();
        let out_index = if out.is_empty() {
            if nd.outputs.len() != 1 {
                let names: Vec<&str> = nd.outputs.iter().map(|o| o.name.as_str()).collect();
                return Err(self.diag(scope, elem, format!("node '{}' has several outputs ({}); the connection must name one with output=", e.name, names.join(", "))));
            }
            0
        } else {
            match nd.outputs.iter().position(|o| o.name == out) {
                Some(i) => i,
                None => {
                    return Err(self.diag(
                        scope,
                        elem,
                        format!("node '{}' ({}) has no output '{out}'", e.name, nd.name),
                    ))
                }
            }
        };
        // Inputs the instance sets that its nodedef lacks.
        for c in doc.children_of(elem, "input") {
            let ce = doc.get(c);
            if nd.input(&ce.name).is_none() {
                return Err(self.diag(scope, c, format!("{} has no input '{}'", nd.name, ce.name)));
            }
        }
        // Sources of every nodedef input, in order.
        let mut args = Vec::with_capacity(nd.inputs.len());
        let mut needs = vec![];
        for p in &nd.inputs {
            let inst = doc
                .children_of(elem, "input")
                .find(|c| doc.get(*c).name == p.name);
            let src = match inst {
                Some(c) => {
                    let ce = doc.get(c);
                    if let Some(t) = ce.attr_nonempty("type") {
                        if t != p.ty.name() {
                            return Err(self.diag(
                                scope,
                                c,
                                format!(
                                    "type mismatch: input '{}' is declared {t} but {} wants {}",
                                    p.name, nd.name, p.ty
                                ),
                            ));
                        }
                    }
                    let connected = ["nodename", "nodegraph", "interfacename"]
                        .iter()
                        .any(|a| ce.attr_nonempty(a).is_some());
                    match &p.defaultgeomprop {
                        // MaterialX's shader generation gives an unconnected input with a
                        // geometric default that property, whatever value the instance writes
                        // (ShaderGraph::createNode); say so where a value is ignored.
                        Some(g) if !connected => {
                            if let Some(text) = ce.attr_nonempty("value") {
                                let mut d = self.diag(
                                    scope,
                                    c,
                                    format!(
                                        "the value '{text}' of input '{}' is ignored: {} gives an unconnected '{}' the geometric property {g}, as MaterialX does",
                                        p.name, nd.name, p.name
                                    ),
                                );
                                d.span = ce.attr_span("value").clone();
                                self.warn(d.with_severity(Severity::Note));
                            }
                            Src::None
                        }
                        _ => self.source(scope, c)?,
                    }
                }
                None => Src::None,
            };
            match src {
                Src::Ready(h) => args.push(h),
                Src::Need(w) => {
                    needs.push(w);
                    args.push(Handle(u32::MAX));
                }
                Src::None => {
                    let name = format!("{}/{}", self.name_of(scope, elem), p.name);
                    let h = if let Some(g) = &p.defaultgeomprop {
                        self.geomprop(scope, elem, g, &p.ty, &name)?
                    } else if let Some(v) = p.value.clone().or_else(|| Value::zero(&p.ty)) {
                        self.constant(v, &name)?
                    } else {
                        self.add_raw(Expr::Null, p.ty.clone(), &name)?
                    };
                    args.push(h);
                }
            }
        }
        if !needs.is_empty() {
            return Ok(Err(needs));
        }
        let name = self.name_of(scope, elem);
        let out_ty = nd.outputs[out_index].ty.clone();
        match self.lib.implementation(def_id) {
            Some(Impl::Native(op)) => {
                if let Some(h) = self.lower_geometric(op, &nd, &args, &out_ty, &name)? {
                    return Ok(Ok(h));
                }
                Ok(Ok(self.native(scope, elem, op, &nd, args, out_index as u32, &out_ty, &name)?))
            }
            Some(Impl::ColorTransform(from)) => Ok(Ok(self.transform(
                from,
                crate::library::cmlib::TARGET,
                args[0],
                &out_ty,
                &name,
            )?)),
            Some(Impl::Opaque) => {
                let names: Arc<[String]> = nd.inputs.iter().map(|p| p.name.clone()).collect();
                let expr = Expr::Opaque { nodedef: Arc::from(nd.name.as_str()), names, args };
                Ok(Ok(self.add_raw(expr, out_ty, &name)?))
            }
            Some(Impl::Graph { doc: gdoc, elem: gelem }) => {
                let child = self.instance_scope(scope, elem, def_id, &nd, &args, gdoc.clone(), gelem)?;
                let outname = &nd.outputs[out_index].name;
                let Some(o) = gdoc.children_of(gelem, "output").find(|o| gdoc.get(*o).name == *outname) else {
                    return Err(self.diag(scope, elem, format!("nodegraph {} has no output '{outname}' for {}", gdoc.get(gelem).name, nd.name)));
                };
                let w = Want::Port(child, o);
                match self.done.get(&w) {
                    Some(h) => Ok(Ok(*h)),
                    // The shared instance is the one being built: the definition
                    // instantiates itself with the same arguments.
                    None if self.visiting.contains(&w) => {
                        Err(self.self_instantiation(scope, elem, &gdoc, gelem))
                    }
                    None => Ok(Err(vec![w])),
                }
            }
            None if nd.origin != crate::library::nodedef::DefOrigin::Builtin => {
                // A library data node with only target-specific code (for example pbrlib's
                // roughness_anisotropy): usable only inside a closure network that the host
                // receives whole; checked once the graph is complete.
                let d = self.diag(scope, elem, format!("{} has no implementation that mxjit can use (only target-specific source code)", nd.name));
                let names: Arc<[String]> = nd.inputs.iter().map(|p| p.name.clone()).collect();
                let expr = Expr::Opaque { nodedef: Arc::from(nd.name.as_str()), names, args };
                let h = self.add_raw(expr, out_ty, &name)?;
                self.opaque_data.entry(h).or_insert(d);
                Ok(Ok(h))
            }
            None => Err(self.diag(scope, elem, format!("{} has no implementation that mxjit can use (only target-specific source code)", nd.name))),
        }
    }

    /// The color-space environment of an instance of a definition at `elem` in `scope`:
    /// what the texture nodes inside may read through `file_colorspace` (the instance's
    /// inherited `colorspace`, its inputs' `colorspace`, and the enclosing instance's
    /// environment). Interned: instances in equal environments share one id.
    fn colorspace_env(&mut self, scope: ScopeId, elem: ElemId) -> u32 {
        let sc = &self.scopes[scope as usize];
        let doc = &sc.doc;
        let inherited = doc.inherited(elem, "colorspace").map(str::to_string);
        let inputs: Vec<(String, String)> = doc
            .children_of(elem, "input")
            .filter_map(|c| {
                let ce = doc.get(c);
                ce.attr_nonempty("colorspace")
                    .map(|cs| (ce.name.clone(), cs.to_string()))
            })
            .collect();
        let outer = match sc.kind {
            ScopeKind::Instance { .. } => sc.colorspaces,
            _ => 0,
        };
        if inherited.is_none() && inputs.is_empty() && outer == 0 {
            return 0;
        }
        let next = self.colorspace_envs.len() as u32 + 1;
        *self
            .colorspace_envs
            .entry((inherited, inputs, outer))
            .or_insert(next)
    }

    /// The scope of an instance of definition `def_id` at `elem` in `scope`, bound to
    /// `args`: an existing one when an instance with the same definition, arguments and
    /// color-space environment was built before (anywhere in this build), so a definition
    /// used many times, or a chain of definitions each using the previous one, is built
    /// once per distinct binding.
    #[allow(clippy::too_many_arguments)]
    fn instance_scope(
        &mut self,
        scope: ScopeId,
        elem: ElemId,
        def_id: DefId,
        nd: &crate::library::nodedef::NodeDef,
        args: &[Handle],
        gdoc: Arc<Document>,
        gelem: ElemId,
    ) -> std::result::Result<ScopeId, Diagnostic> {
        let key = InstanceKey {
            def: def_id,
            args: args.to_vec(),
            colorspaces: self.colorspace_env(scope, elem),
        };
        if let Some(s) = self.instances.get(&key) {
            return Ok(*s);
        }
        let depth = self.scopes[scope as usize].depth + 1;
        if depth > self.opts.max_nesting {
            // A definition that instantiates itself with other arguments at each level
            // nests without end (with the same arguments it meets its own instance, which
            // `node` reports); say so rather than only naming the limit. The walk is on
            // this error path only, so building stays linear in the nesting depth.
            let mut cur = Some(scope);
            while let Some(c) = cur {
                if let ScopeKind::Instance { def, .. } = self.scopes[c as usize].kind {
                    if def == def_id {
                        return Err(self.self_instantiation(scope, elem, &gdoc, gelem));
                    }
                }
                cur = self.scopes[c as usize].parent;
            }
            return Err(self.diag(
                scope,
                elem,
                format!(
                    "nodegraph instances nest deeper than {} (the limit, BuildOptions::max_nesting)",
                    self.opts.max_nesting
                ),
            ));
        }
        let bindings = nd
            .inputs
            .iter()
            .map(|p| p.name.clone())
            .zip(args.iter().copied())
            .collect();
        let id = self.scopes.len() as ScopeId;
        let prefix = elide(format!("{}/", self.name_of(scope, elem)));
        let colorspaces = key.colorspaces;
        self.scopes.push(Scope {
            doc: gdoc,
            graph: gelem,
            parent: Some(scope),
            instance: Some(elem),
            kind: ScopeKind::Instance {
                bindings,
                def: def_id,
            },
            prefix,
            depth,
            colorspaces,
        });
        self.instances.insert(key, id);
        Ok(id)
    }

    fn self_instantiation(
        &self,
        scope: ScopeId,
        elem: ElemId,
        gdoc: &Document,
        gelem: ElemId,
    ) -> Diagnostic {
        self.diag(
            scope,
            elem,
            format!(
                "nodegraph definition {} instantiates itself",
                gdoc.get(gelem).name
            ),
        )
    }

    fn geomprop(
        &mut self,
        scope: ScopeId,
        elem: ElemId,
        name: &str,
        ty: &Type,
        node_name: &str,
    ) -> std::result::Result<Handle, Diagnostic> {
        let Some(g) = self.lib.geompropdefs.get(name).cloned() else {
            return Err(self.diag(
                scope,
                elem,
                format!("defaultgeomprop '{name}' is not a defined geompropdef"),
            ));
        };
        let space = g
            .space
            .as_deref()
            .and_then(Space::parse)
            .unwrap_or(Space::Object);
        let index = g.index.unwrap_or(0);
        let geom = match g.geomprop.as_str() {
            "position" => Geom::Position(space),
            "normal" => Geom::Normal(space),
            "tangent" => Geom::Tangent(space, index),
            "bitangent" => Geom::Bitangent(space, index),
            "texcoord" => Geom::Texcoord(index),
            "geomcolor" => Geom::GeomColor(index),
            other => {
                return Err(self.diag(
                    scope,
                    elem,
                    format!("geompropdef '{name}' reads '{other}', which mxjit does not provide"),
                ))
            }
        };
        let gty = g.ty.clone();
        let h = self.add_raw(Expr::Geom(geom), gty.clone(), node_name)?;
        if &gty != ty {
            return Err(self.diag(
                scope,
                elem,
                format!("defaultgeomprop '{name}' is {gty} but the input is {ty}"),
            ));
        }
        Ok(h)
    }

    /// Geometric and application nodes with constant space/index inputs read the shading
    /// context directly.
    fn lower_geometric(
        &mut self,
        op: Op,
        nd: &crate::library::nodedef::NodeDef,
        args: &[Handle],
        ty: &Type,
        name: &str,
    ) -> std::result::Result<Option<Handle>, Diagnostic> {
        // Ok(None): the nodedef has no such input; Err: the input is not a constant.
        let konst = |n: &str| -> std::result::Result<Option<Value>, ()> {
            let Some(i) = nd.inputs.iter().position(|p| p.name == n) else {
                return Ok(None);
            };
            match &self.graph.node(args[i]).expr {
                Expr::Const(v) => Ok(Some(v.clone())),
                // String parameters are fixed when the graph is built.
                Expr::Param(p) => match &self.graph.params[*p as usize].default {
                    v @ Value::Str(..) => Ok(Some(v.clone())),
                    _ => Err(()),
                },
                _ => Err(()),
            }
        };
        // Any space but `world` reads the object-space value (as the evaluators read an
        // unknown space name).
        let space = || match konst("space") {
            Ok(Some(Value::Str(_, s))) => Some(Space::parse(&s).unwrap_or(Space::Object)),
            Ok(None) => Some(Space::Object),
            _ => None,
        };
        let index = || match konst("index") {
            Ok(Some(Value::Integer(i))) if i >= 0 => Some(i as u32),
            Ok(None) => Some(0),
            _ => None,
        };
        let geom = match op {
            Op::Position => space().map(Geom::Position),
            Op::Normal => space().map(Geom::Normal),
            // The context has one tangent frame: the index does not select.
            Op::Tangent => space().map(|s| Geom::Tangent(s, index().unwrap_or(0))),
            Op::Bitangent => space().map(|s| Geom::Bitangent(s, index().unwrap_or(0))),
            Op::Texcoord => index().map(Geom::Texcoord),
            Op::GeomColor => index().map(Geom::GeomColor),
            Op::Frame => Some(Geom::Frame),
            Op::Time => Some(Geom::Time),
            _ => None,
        };
        match geom {
            Some(g) => Ok(Some(self.add_raw(Expr::Geom(g), ty.clone(), name)?)),
            None => Ok(None),
        }
    }
}
