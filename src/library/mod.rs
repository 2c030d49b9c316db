//! The node library: the project's embedded stdlib and definitions loaded from files.
//!
//! A [`Library`] is an ordered list of nodedefs (resolution takes the first match in this
//! order) with one [`Impl`] each, chosen in one place ([`Library::implementation`]).

pub mod cmlib;
pub mod nodedef;
pub mod pbr;
pub mod stdlib;

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

use crate::diag::{Diagnostic, Error, Result};
use crate::document::{Document, ElemId};
use crate::front::{self, LoadOptions};
use crate::ops::Op;
use crate::types::{Type, Value};
use nodedef::{DefOrigin, NodeDef, PortDef};

/// How a nodedef is implemented.
#[derive(Clone, Debug)]
pub enum Impl {
    /// A native operation of the evaluators.
    Native(Op),
    /// A functional nodegraph (`<nodegraph nodedef=...>`) in a document.
    Graph {
        /// The document holding the nodegraph.
        doc: Arc<Document>,
        /// The nodegraph element.
        elem: ElemId,
    },
    /// A cmlib color-space node: the runtime's transform from this space to the node's
    /// target ([`cmlib::TARGET`]).
    ColorTransform(mxjit_runtime::cm::ColorSpace),
    /// A shader or material node with no implementation here (for example `standard_surface`
    /// from a pbr library): its inputs are evaluated and handed to the host.
    Opaque,
}

/// Handle of a nodedef in a [`Library`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct DefId(pub u32);

/// Nodedefs in resolution order, their implementations, geompropdefs and typedefs.
#[derive(Clone, Debug, Default)]
pub struct Library {
    defs: Vec<Arc<NodeDef>>,
    by_name: HashMap<String, DefId>,
    by_category: HashMap<String, Vec<DefId>>,
    graphs: HashMap<String, (Arc<Document>, ElemId)>,
    /// Geompropdef name -> (type, geomprop, space, index).
    pub geompropdefs: HashMap<String, stdlib::GeomPropDef>,
    /// Custom typedefs (struct types) declared by documents: name -> where.
    pub custom_types: HashMap<String, crate::diag::Span>,
    /// Nodedefs defined by the document itself (see [`Library::for_document`]).
    document_defs: std::collections::HashSet<String>,
    /// Warnings about the definitions read from documents (default values whose trailing
    /// characters are ignored).
    pub warnings: Vec<Diagnostic>,
}

impl Library {
    /// The embedded stdlib, the color-management nodes ([`cmlib`], which MaterialX loads
    /// with its standard libraries), then the embedded interfaces of the pbr surface shaders
    /// ([`pbr`]: opaque, the host receives their inputs).
    pub fn stdlib() -> Library {
        let mut lib = Library::default();
        for nd in stdlib::nodedefs()
            .into_iter()
            .chain(cmlib::nodedefs())
            .chain(pbr::nodedefs())
        {
            lib.push(nd);
        }
        for g in stdlib::geompropdefs() {
            lib.geompropdefs.insert(g.name.clone(), g);
        }
        // The stdlib nodes implemented as nodegraphs (tiledimage, triplanarprojection,
        // latlongimage): parsed once per process.
        static GRAPHS: std::sync::OnceLock<Arc<Document>> = std::sync::OnceLock::new();
        let doc = GRAPHS.get_or_init(|| {
            let text = stdlib::graphs::document_text();
            let doc =
                crate::front::load_str(&text, "<builtin texture graphs>", &Default::default())
                    .expect("the built-in texture graphs parse");
            Arc::new(doc)
        });
        lib.add_document(doc)
            .expect("the built-in texture graphs are valid");
        lib
    }

    fn push(&mut self, nd: NodeDef) -> bool {
        if self.by_name.contains_key(&nd.name) {
            return false;
        }
        let id = DefId(self.defs.len() as u32);
        self.by_name.insert(nd.name.clone(), id);
        self.by_category
            .entry(nd.node.clone())
            .or_default()
            .push(id);
        self.defs.push(Arc::new(nd));
        true
    }

    /// Every nodedef in resolution order.
    pub fn nodedefs(&self) -> &[Arc<NodeDef>] {
        &self.defs
    }

    /// The nodedef behind a handle.
    pub fn get(&self, id: DefId) -> &Arc<NodeDef> {
        &self.defs[id.0 as usize]
    }

    /// The nodedef named `name`.
    pub fn by_name(&self, name: &str) -> Option<DefId> {
        self.by_name.get(name).copied()
    }

    /// Nodedefs of a category, in resolution order.
    pub fn by_category(&self, category: &str) -> &[DefId] {
        self.by_category
            .get(category)
            .map(|v| v.as_slice())
            .unwrap_or(&[])
    }

    /// The implementation of a nodedef: a functional nodegraph from a document or library
    /// file wins; then a native op of the embedded stdlib; shader-typed nodedefs without
    /// either are opaque. `None`: nothing implements it here.
    pub fn implementation(&self, id: DefId) -> Option<Impl> {
        let nd = self.get(id);
        let builtin = nd.origin == DefOrigin::Builtin;
        // Shaders and closures from other libraries (standard_surface, BSDFs) are not
        // flattened: the host receives their evaluated inputs. A shader the document defines
        // itself with a nodegraph is flattened like any other definition.
        let own_graph = self.document_defs.contains(&nd.name) && self.graphs.contains_key(&nd.name);
        if !builtin
            && !own_graph
            && !nd.outputs.is_empty()
            && nd.outputs.iter().all(|o| is_closure(&o.ty))
        {
            return Some(Impl::Opaque);
        }
        if let Some((doc, elem)) = self.graphs.get(&nd.name) {
            return Some(Impl::Graph {
                doc: doc.clone(),
                elem: *elem,
            });
        }
        if nd.origin == DefOrigin::Cmlib {
            return cmlib::source_space(&nd.node).map(Impl::ColorTransform);
        }
        if nd.origin == DefOrigin::Builtin {
            if let Some(op) = Op::from_category(&nd.node) {
                return Some(Impl::Native(op));
            }
        }
        None
    }

    /// Adds the definitions of a document: its nodedefs (after those already present, names
    /// already defined are kept as they are), its functional nodegraphs, geompropdefs and
    /// typedefs. Returns the diagnostics of malformed definitions.
    pub fn add_document(&mut self, doc: &Arc<Document>) -> Result<()> {
        let mut errors = vec![];
        for id in doc.children(Document::ROOT) {
            let e = doc.get(id);
            match e.category.as_str() {
                "nodedef" => match nodedef_from_element(doc, id, &mut self.warnings) {
                    Ok(nd) => {
                        self.push(nd);
                    }
                    Err(d) => errors.push(d),
                },
                "nodegraph" => {
                    if let Some(nd) = e.attr_nonempty("nodedef") {
                        self.graphs
                            .entry(nd.to_string())
                            .or_insert((doc.clone(), id));
                    }
                }
                "implementation" => {
                    if let (Some(nd), Some(ng)) =
                        (e.attr_nonempty("nodedef"), e.attr_nonempty("nodegraph"))
                    {
                        if let Some(g) = doc.child(Document::ROOT, ng) {
                            self.graphs
                                .entry(nd.to_string())
                                .or_insert((doc.clone(), g));
                        }
                    }
                }
                "geompropdef" => {
                    let g = stdlib::GeomPropDef {
                        name: e.name.clone(),
                        ty: Type::from_name(e.attr("type").unwrap_or("")),
                        geomprop: e.attr("geomprop").unwrap_or("").to_string(),
                        space: e.attr_nonempty("space").map(String::from),
                        index: e.attr("index").and_then(|s| s.trim().parse().ok()),
                    };
                    self.geompropdefs.entry(g.name.clone()).or_insert(g);
                }
                "typedef" => {
                    let known = !matches!(Type::from_name(&e.name), Type::Custom(_));
                    if !known {
                        self.custom_types.insert(e.name.clone(), e.span.clone());
                    }
                }
                _ => {}
            }
        }
        self.resolve_inherits();
        if errors.is_empty() {
            Ok(())
        } else {
            Err(Error {
                diagnostics: errors,
            })
        }
    }

    /// Applies `inherit`: a nodedef gets the inputs of the nodedef it inherits from (its own
    /// inputs override by name) and its outputs when it declares none.
    fn resolve_inherits(&mut self) {
        for i in 0..self.defs.len() {
            let mut nd = (*self.defs[i]).clone();
            let mut seen = vec![nd.name.clone()];
            let mut changed = false;
            while let Some(pos) = nd.meta.iter().position(|(k, _)| k == "inherit") {
                let base_name = nd.meta[pos].1.clone();
                let Some(base) = self
                    .by_name
                    .get(&base_name)
                    .map(|d| self.defs[d.0 as usize].clone())
                else {
                    break; // the base may come with a later file
                };
                nd.meta.remove(pos);
                changed = true;
                if seen.contains(&base.name) {
                    break;
                }
                seen.push(base.name.clone());
                let mut inputs = base.inputs.clone();
                for p in nd.inputs.drain(..) {
                    match inputs.iter_mut().find(|q| q.name == p.name) {
                        Some(q) => *q = p,
                        None => inputs.push(p),
                    }
                }
                nd.inputs = inputs;
                if nd.outputs.is_empty() {
                    nd.outputs = base.outputs.clone();
                }
                // Continue up the chain through the base's own inherit.
                if let Some((_, up)) = base.meta.iter().find(|(k, _)| k == "inherit") {
                    nd.meta.push(("inherit".into(), up.clone()));
                }
            }
            if changed {
                self.defs[i] = Arc::new(nd);
            }
        }
    }

    /// The library a document sees: the document's own definitions first (MaterialX searches
    /// the document before its data library), then everything in `self`.
    pub fn for_document(&self, doc: &Arc<Document>) -> Result<Library> {
        let mut lib = Library::default();
        lib.add_document(doc)?;
        lib.document_defs = lib.defs.iter().map(|d| d.name.clone()).collect();
        for nd in &self.defs {
            if !lib.by_name.contains_key(&nd.name) {
                let id = DefId(lib.defs.len() as u32);
                lib.by_name.insert(nd.name.clone(), id);
                lib.by_category.entry(nd.node.clone()).or_default().push(id);
                lib.defs.push(nd.clone());
            }
        }
        for (k, v) in &self.graphs {
            lib.graphs.entry(k.clone()).or_insert_with(|| v.clone());
        }
        for (k, v) in &self.geompropdefs {
            lib.geompropdefs
                .entry(k.clone())
                .or_insert_with(|| v.clone());
        }
        for (k, v) in &self.custom_types {
            lib.custom_types
                .entry(k.clone())
                .or_insert_with(|| v.clone());
        }
        lib.resolve_inherits();
        Ok(lib)
    }

    /// Loads every `.mtlx` file below `dir` (sorted by path) as library definitions.
    pub fn add_folder(&mut self, dir: &Path, opts: &LoadOptions) -> Result<()> {
        let mut files = front::mtlx_files(dir).map_err(|e| {
            Diagnostic::new(
                crate::diag::Span {
                    file: Arc::from(dir.display().to_string()),
                    line: 0,
                    col: 0,
                },
                "",
                format!("cannot read library folder {}: {e}", dir.display()),
            )
        })?;
        // Definition files first, then nodegraph files, as MaterialX libraries are laid out.
        files.sort_by_key(|p| !p.to_string_lossy().ends_with("_defs.mtlx"));
        for f in files {
            let doc = Arc::new(front::load_file(&f, opts)?);
            self.add_document(&doc)?;
        }
        Ok(())
    }
}

/// Shader, material and closure (BSDF, EDF, VDF) types.
pub fn is_closure(ty: &Type) -> bool {
    ty.is_shader() || matches!(ty, Type::Custom(n) if matches!(n.as_str(), "BSDF" | "EDF" | "VDF"))
}

fn port_from_element(
    doc: &Document,
    id: ElemId,
    is_output: bool,
    warnings: &mut Vec<Diagnostic>,
) -> std::result::Result<PortDef, Diagnostic> {
    let e = doc.get(id);
    let ty = Type::from_name(e.attr("type").unwrap_or(""));
    let mut p = PortDef::new(&e.name, ty.clone());
    let value_attr = if is_output { "default" } else { "value" };
    let mut value_in_meta = false;
    if let Some(text) = e.attr(value_attr) {
        let has_syntax = !matches!(ty, Type::Custom(_)) && !ty.is_shader();
        let empty_means_none = text.is_empty() && !ty.is_string() && !ty.is_array();
        if has_syntax && !empty_means_none {
            match Value::parse_noting(&ty, text, Default::default()) {
                Ok((v, ignored)) => {
                    if !ignored.is_empty() {
                        warnings.push(
                            Diagnostic::new(
                                e.attr_span(value_attr).clone(),
                                doc.path(id),
                                crate::types::Ignored::message(&ty, text, &ignored),
                            )
                            .with_severity(crate::diag::Severity::Warning),
                        );
                    }
                    p.value = Some(v)
                }
                // An output default may name a geomprop (flake's `default="Nworld"`).
                Err(_) if is_output && !text.contains(',') => value_in_meta = true,
                Err(err) => {
                    return Err(Diagnostic::new(
                        e.attr_span(value_attr).clone(),
                        doc.path(id),
                        err.to_string(),
                    ))
                }
            }
        }
    }
    for a in &e.attrs {
        match a.name.as_str() {
            "name" | "type" => {}
            "value" | "default" if a.name == value_attr && !value_in_meta => {}
            "uniform" => p.uniform = a.value == "true",
            "defaultgeomprop" => p.defaultgeomprop = Some(a.value.clone()),
            "defaultinput" => p.defaultinput = Some(a.value.clone()),
            "enum" => p.enum_names = Some(a.value.clone()),
            "enumvalues" => p.enum_values = Some(a.value.clone()),
            "unittype" => p.unittype = Some(a.value.clone()),
            "unit" => p.unit = Some(a.value.clone()),
            "colorspace" => p.colorspace = Some(a.value.clone()),
            _ => p.meta.push((a.name.clone(), a.value.clone())),
        }
    }
    Ok(p)
}

/// Reads a `<nodedef>` element.
/// Reads a `<nodedef>` element; default values whose trailing characters MaterialX ignores
/// add a warning to `warnings`.
pub fn nodedef_from_element(
    doc: &Document,
    id: ElemId,
    warnings: &mut Vec<Diagnostic>,
) -> std::result::Result<NodeDef, Diagnostic> {
    let e = doc.get(id);
    // A nodedef without `node` matches no instance (MaterialX accepts it the same way).
    let node = e.attr("node").unwrap_or("");
    let mut nd = NodeDef {
        name: e.name.clone(),
        node: node.to_string(),
        nodegroup: e.attr("nodegroup").unwrap_or("").to_string(),
        version: e.attr_nonempty("version").map(String::from),
        isdefaultversion: e.flag("isdefaultversion"),
        target: e.attr_nonempty("target").map(String::from),
        inputs: vec![],
        outputs: vec![],
        meta: vec![],
        origin: DefOrigin::Source(e.span.clone()),
    };
    for a in &e.attrs {
        if !matches!(
            a.name.as_str(),
            "name" | "node" | "nodegroup" | "version" | "isdefaultversion" | "target"
        ) {
            nd.meta.push((a.name.clone(), a.value.clone()));
        }
    }
    for c in doc.children(id) {
        match doc.get(c).category.as_str() {
            "input" | "token" => nd.inputs.push(port_from_element(doc, c, false, warnings)?),
            "output" => nd.outputs.push(port_from_element(doc, c, true, warnings)?),
            _ => {}
        }
    }
    if nd.outputs.is_empty() {
        // MaterialX: a nodedef without outputs has one output "out" of the nodedef's type.
        if let Some(t) = e.attr_nonempty("type") {
            nd.outputs.push(PortDef::new("out", Type::from_name(t)));
        }
    }
    Ok(nd)
}

/// One line of `mxjit library`: `name<TAB>node<TAB>type<TAB>input:type=default ...`.
pub fn library_line(nd: &NodeDef) -> String {
    let inputs: Vec<String> = nd
        .inputs
        .iter()
        .map(|p| {
            let v = match (&p.value, &p.defaultgeomprop) {
                (_, Some(g)) => format!("@{g}"),
                (Some(v), None) => v.to_string().replace(' ', ""),
                (None, None) => String::new(),
            };
            format!("{}:{}={}", p.name, p.ty, v)
        })
        .collect();
    format!(
        "{}\t{}\t{}\t{}",
        nd.name,
        nd.node,
        nd.ty(),
        inputs.join(" ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The implementation coverage list: every embedded nodedef has exactly one
    /// implementation kind, chosen by `Library::implementation`: a native op, or one of the
    /// built-in nodegraphs (tiledimage, triplanarprojection, latlongimage); the cmlib nodes
    /// are the runtime's color transforms; the embedded pbr shader interfaces are opaque.
    #[test]
    fn every_stdlib_nodedef_has_an_implementation() {
        let lib = Library::stdlib();
        let graphs = ["tiledimage", "triplanarprojection", "latlongimage"];
        let missing: Vec<&str> = (0..lib.nodedefs().len() as u32)
            .filter(|i| {
                let nd = lib.get(DefId(*i));
                match lib.implementation(DefId(*i)) {
                    Some(Impl::Opaque) => nd.origin != DefOrigin::Pbr,
                    _ if nd.origin == DefOrigin::Pbr => true,
                    Some(Impl::ColorTransform(_)) => nd.origin != DefOrigin::Cmlib,
                    _ if nd.origin == DefOrigin::Cmlib => true,
                    Some(Impl::Native(_)) => graphs.contains(&nd.node.as_str()),
                    Some(Impl::Graph { .. }) => !graphs.contains(&nd.node.as_str()),
                    _ => true,
                }
            })
            .map(|i| lib.get(DefId(i)).name.as_str())
            .collect();
        assert!(
            missing.is_empty(),
            "nodedefs without an implementation: {missing:?}"
        );
        let builtin = lib
            .nodedefs()
            .iter()
            .filter(|d| d.origin == DefOrigin::Builtin);
        assert_eq!(builtin.count(), 703);
        assert_eq!(cmlib::nodedefs().len(), 20);
        assert_eq!(
            lib.nodedefs().len(),
            703 + cmlib::nodedefs().len() + pbr::nodedefs().len()
        );
    }
}
