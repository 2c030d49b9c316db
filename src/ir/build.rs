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
use crate::diag::{Diagnostic, Error, Result};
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
    /// Deepest nesting of nodegraph instances.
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
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            params: vec![],
            fold: true,
            max_nesting: 10_000,
            max_nodes: 10_000_000,
            color_management: true,
            shader_inputs: false,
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
}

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
    instances: HashMap<(ScopeId, ElemId), ScopeId>,
    done: HashMap<Want, Handle>,
    visiting: HashSet<Want>,
    defs: HashMap<(usize, ElemId), DefId>,
    /// Data-typed opaque nodes and the error to give if anything but a closure uses them.
    opaque_data: HashMap<Handle, Diagnostic>,
    /// Index in `graph.textures` of each texture node's site.
    texture_sites: HashMap<Handle, usize>,
}

/// Builds the IR of the requested outputs of `doc`.
pub fn build(
    lib: &Library,
    doc: &Arc<Document>,
    req: &Request,
    opts: &BuildOptions,
) -> Result<Graph> {
    let mut b = Builder {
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
        }],
        compound: HashMap::new(),
        instances: HashMap::new(),
        done: HashMap::new(),
        visiting: HashSet::new(),
        defs: HashMap::new(),
        opaque_data: HashMap::new(),
        texture_sites: HashMap::new(),
    };
    let targets: Vec<(String, ElemId)> = match req {
        Request::All => resolve::outputs(doc)
            .into_iter()
            .map(|r| (r.path, r.elem))
            .collect(),
        Request::Paths(paths) => {
            let mut out = vec![];
            for p in paths {
                let id = find_path(doc, p).ok_or_else(|| {
                    Error::from(Diagnostic::new(
                        doc.root().span.clone(),
                        p.clone(),
                        format!("no element '{p}' in the document"),
                    ))
                })?;
                out.push((p.clone(), id));
            }
            out
        }
    };
    let mut errors = vec![];
    for (name, elem) in targets {
        let e = doc.get(elem);
        let want = if e.category == "output" {
            let scope = if e.parent == Some(Document::ROOT) {
                0
            } else {
                b.compound_scope(e.parent.unwrap())
            };
            Want::Port(scope, elem)
        } else if resolve::is_node_category(&e.category) {
            let scope = match e.parent {
                Some(p) if p != Document::ROOT => b.compound_scope(p),
                _ => 0,
            };
            Want::Node(scope, elem, String::new())
        } else {
            errors.push(Diagnostic::new(
                e.span.clone(),
                name.clone(),
                format!("<{}> is not an output or a node", e.category),
            ));
            continue;
        };
        match b.run(want) {
            Ok(h) => {
                let ty = b.graph.node(h).ty.clone();
                b.graph.outputs.push(Output { name, ty, value: h })
            }
            Err(d) => errors.push(d),
        }
    }
    if !errors.is_empty() {
        return Err(Error {
            diagnostics: errors,
        });
    }
    b.check_opaque_data()?;
    if opts.shader_inputs {
        b.add_shader_inputs();
    }
    let mut g = b.graph;
    g.eliminate_dead();
    debug_assert_eq!(g.validate(), Ok(()));
    Ok(g)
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
    /// The outputs of [`BuildOptions::shader_inputs`].
    fn add_shader_inputs(&mut self) {
        let mut extra = vec![];
        for o in &self.graph.outputs {
            let mut h = o.value;
            if let Expr::Op {
                op: Op::SurfaceMaterial,
                args,
                ..
            } = &self.graph.node(h).expr
            {
                match args.first() {
                    Some(a) => h = *a,
                    None => continue,
                }
            }
            let n = self.graph.node(h);
            let Expr::Opaque { names, args, .. } = &n.expr else {
                continue;
            };
            if !crate::library::is_closure(&n.ty) {
                continue;
            }
            for (input, a) in names.iter().zip(args.iter()) {
                let ty = self.graph.node(*a).ty.clone();
                if ty.lanes().is_some() || matches!(ty, Type::Integer | Type::Boolean) {
                    extra.push(Output {
                        name: format!("{}/{input}", o.name),
                        ty,
                        value: *a,
                    });
                }
            }
        }
        self.graph.outputs.extend(extra);
    }

    /// A data-typed opaque node may only feed closure-typed opaque nodes (never an output
    /// or an evaluated node).
    fn check_opaque_data(&self) -> Result<()> {
        if self.opaque_data.is_empty() {
            return Ok(());
        }
        let g = &self.graph;
        let mut bad: Vec<Handle> = vec![];
        for o in &g.outputs {
            if self.opaque_data.contains_key(&o.value) {
                bad.push(o.value);
            }
        }
        // Only live users count: walk from the outputs.
        let mut live = vec![false; g.nodes.len()];
        for o in &g.outputs {
            live[o.value.0 as usize] = true;
        }
        for i in (0..g.nodes.len()).rev() {
            if !live[i] {
                continue;
            }
            let n = &g.nodes[i];
            let closure_user =
                matches!(n.expr, Expr::Opaque { .. }) && crate::library::is_closure(&n.ty);
            for a in n.expr.args() {
                live[a.0 as usize] = true;
                if !closure_user && self.opaque_data.contains_key(a) {
                    bad.push(*a);
                }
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
        // Name the instance chain for errors inside nodegraph implementations.
        let mut cur = Some(scope);
        while let Some(c) = cur {
            let sc = &self.scopes[c as usize];
            if let ScopeKind::Instance { .. } = sc.kind {
                d = d.note(format!(
                    "inside the nodegraph instance {}",
                    sc.prefix.trim_end_matches('/')
                ));
            }
            cur = sc.parent;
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
            let mut v = Value::parse(&ty, text).map_err(|err| {
                let mut d = self.diag(scope, elem, err.to_string());
                d.span = e.attr_span("value").clone();
                d
            })?;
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
                    self.source(scope, c)?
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
        if let Some(s) = self.instances.get(&(scope, elem)) {
            return Ok(*s);
        }
        let depth = self.scopes[scope as usize].depth + 1;
        if depth > self.opts.max_nesting {
            return Err(self.diag(
                scope,
                elem,
                format!(
                    "nodegraph instances nest deeper than {} (the limit, BuildOptions::max_nesting)",
                    self.opts.max_nesting
                ),
            ));
        }
        // A definition that instantiates itself (directly or through others) never ends.
        let mut cur = Some(scope);
        while let Some(c) = cur {
            if let ScopeKind::Instance { def, .. } = self.scopes[c as usize].kind {
                if def == def_id {
                    return Err(self.diag(
                        scope,
                        elem,
                        format!(
                            "nodegraph definition {} instantiates itself",
                            gdoc.get(gelem).name
                        ),
                    ));
                }
            }
            cur = self.scopes[c as usize].parent;
        }
        let bindings = nd
            .inputs
            .iter()
            .map(|p| p.name.clone())
            .zip(args.iter().copied())
            .collect();
        let id = self.scopes.len() as ScopeId;
        let prefix = format!("{}/", self.name_of(scope, elem));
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
        });
        self.instances.insert((scope, elem), id);
        Ok(id)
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
                _ => Err(()),
            }
        };
        let space = || match konst("space") {
            Ok(Some(Value::Str(_, s))) => Space::parse(&s),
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
            Op::Tangent => space().zip(index()).map(|(s, i)| Geom::Tangent(s, i)),
            Op::Bitangent => space().zip(index()).map(|(s, i)| Geom::Bitangent(s, i)),
            Op::Texcoord if *ty == Type::Vector2 => index().map(Geom::Texcoord),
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
