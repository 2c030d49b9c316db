//! Resolution: which nodedef each node instance uses, and which elements are renderable.
//!
//! Nodedef choice follows MaterialX's `Node::getNodeDef` exactly (see
//! `ARCHITECTURE.md`): an explicit `nodedef` attribute wins; otherwise the candidates of the
//! (namespace-qualified, then plain) category in library order, filtered by version and
//! output type, and the first whose inputs match the instance's input types exactly.

use crate::diag::Diagnostic;
use crate::document::{Document, ElemId};
use crate::library::{DefId, Library};
use crate::types::Type;

/// Element categories that are structure, not node instances.
const STRUCTURAL: &[&str] = &[
    "input",
    "output",
    "token",
    "parameter",
    "nodedef",
    "nodegraph",
    "implementation",
    "typedef",
    "member",
    "geompropdef",
    "geominfo",
    "geomprop",
    "look",
    "lookgroup",
    "materialassign",
    "visibility",
    "propertyassign",
    "propertysetassign",
    "propertyset",
    "property",
    "collection",
    "variant",
    "variantset",
    "variantassign",
    "unitdef",
    "unit",
    "unittypedef",
    "targetdef",
    "attributedef",
    "xi:include",
    "comment",
    "backdrop",
];

/// True when an element of this category is a node instance.
pub fn is_node_category(category: &str) -> bool {
    !STRUCTURAL.contains(&category)
}

/// The node instances of a document, in document order: top-level nodes and the nodes of
/// every nodegraph (functional or not).
pub fn node_instances(doc: &Document) -> Vec<ElemId> {
    let mut out = vec![];
    for id in doc.descendants(Document::ROOT) {
        if id == Document::ROOT {
            continue;
        }
        let e = doc.get(id);
        let parent = e.parent.map(|p| doc.get(p).category.as_str());
        if is_node_category(&e.category) && matches!(parent, Some("materialx") | Some("nodegraph"))
        {
            out.push(id);
        }
    }
    out
}

/// The declared type of a node instance (its `type` attribute; MaterialX's default is
/// `color3`).
pub fn node_type(doc: &Document, id: ElemId) -> Type {
    Type::from_name(doc.get(id).attr_nonempty("type").unwrap_or("color3"))
}

/// The nodedef a node instance resolves to.
pub fn nodedef_for(lib: &Library, doc: &Document, id: ElemId) -> Result<DefId, Diagnostic> {
    let e = doc.get(id);
    let path = doc.path(id);
    if let Some(name) = e.attr_nonempty("nodedef") {
        return lib.by_name(name).ok_or_else(|| {
            Diagnostic::new(
                e.attr_span("nodedef").clone(),
                path.clone(),
                format!(
                    "node '{}' names nodedef '{name}', which is not defined",
                    e.name
                ),
            )
        });
    }
    let ty = node_type(doc, id);
    let version = e.attr_nonempty("version");
    let namespace = doc.inherited(id, "namespace").filter(|s| !s.is_empty());
    let mut candidates: Vec<DefId> = vec![];
    if let Some(ns) = namespace {
        candidates.extend(lib.by_category(&format!("{ns}:{}", e.category)));
    }
    candidates.extend(lib.by_category(&e.category));
    let inputs: Vec<(&str, &str)> = doc
        .children_of(id, "input")
        .map(|c| {
            let ce = doc.get(c);
            (ce.name.as_str(), ce.attr("type").unwrap_or(""))
        })
        .collect();
    for c in &candidates {
        let nd = lib.get(*c);
        let version_ok = match version {
            Some(v) => nd.version.as_deref() == Some(v),
            None => nd.version.is_none() || nd.isdefaultversion,
        };
        if !version_ok || nd.ty() != ty {
            continue;
        }
        let exact = inputs
            .iter()
            .all(|(name, t)| nd.input(name).is_some_and(|p| p.ty.name() == *t));
        if exact {
            return Ok(*c);
        }
    }
    let mut d = Diagnostic::new(
        e.span.clone(),
        path,
        if candidates.is_empty() {
            format!("no nodedef for category '{}'", e.category)
        } else {
            let sig: Vec<String> = inputs.iter().map(|(n, t)| format!("{n}:{t}")).collect();
            format!(
                "no nodedef of '{}' matches type {ty}{} and inputs ({})",
                e.category,
                version.map(|v| format!(" version {v}")).unwrap_or_default(),
                sig.join(", ")
            )
        },
    );
    if candidates.is_empty() {
        d = d.note("unknown category: is a library missing (--library DIR)?");
    }
    for c in candidates.iter().take(24) {
        let nd = lib.get(*c);
        let sig: Vec<String> = nd
            .inputs
            .iter()
            .map(|p| format!("{}:{}", p.name, p.ty))
            .collect();
        d = d.note(format!(
            "candidate {} -> {}{}: ({})",
            nd.name,
            nd.ty(),
            nd.version
                .as_ref()
                .map(|v| format!(" version {v}"))
                .unwrap_or_default(),
            sig.join(", ")
        ));
    }
    Err(d)
}

/// One renderable element: a top-level material node or an output (MaterialX's
/// `findRenderableElements`).
#[derive(Clone, Debug, PartialEq)]
pub struct Renderable {
    /// The element path (`nodegraph1/out`, `material1`).
    pub path: String,
    /// The element.
    pub elem: ElemId,
    /// Its type.
    pub ty: Type,
}

/// The renderable elements of a document, as MaterialX 1.39's `findRenderableElements`
/// chooses them (what the reference bakes and `mxjit bake` bakes by default):
///
/// - the top-level material nodes that have a shader (a `surfacematerial` or
///   `volumematerial` with a shader input connected, or a material node of another
///   category, whose nodegraph implementation holds the shader); if there is at least one,
///   these are all;
/// - otherwise every output connected to a node that is not a light shader: the outputs
///   of the top-level nodegraphs (nodedef implementations too), then the top-level outputs.
///
/// Elements read from included files are never renderable. [`outputs`] lists more.
pub fn renderables(doc: &Document) -> Vec<Renderable> {
    let mut out = vec![];
    let root = Document::ROOT;
    let own = |id: ElemId| *doc.get(id).span.file == *doc.file;
    for id in doc.children(root) {
        let e = doc.get(id);
        if own(id)
            && is_node_category(&e.category)
            && node_type(doc, id) == Type::Material
            && has_shader(doc, id)
        {
            out.push(Renderable {
                path: doc.path(id),
                elem: id,
                ty: Type::Material,
            });
        }
    }
    if !out.is_empty() {
        return out;
    }
    let mut candidates = vec![];
    for g in doc.children_of(root, "nodegraph") {
        if own(g) {
            candidates.extend(doc.children_of(g, "output"));
        }
    }
    candidates.extend(doc.children_of(root, "output"));
    for o in candidates {
        let oe = doc.get(o);
        let scope = oe.parent.unwrap_or(root);
        let node = oe
            .attr_nonempty("nodename")
            .and_then(|n| doc.child(scope, n))
            .filter(|&n| is_node_category(&doc.get(n).category));
        if own(o) && node.is_some_and(|n| node_type(doc, n) != Type::LightShader) {
            out.push(Renderable {
                path: doc.path(o),
                elem: o,
                ty: Type::from_name(oe.attr("type").unwrap_or("")),
            });
        }
    }
    out
}

/// Whether a material node has a shader (MaterialX's `getShaderNodes` is not empty): a
/// shader input with a connection, or a category other than the stdlib's two material
/// nodes (a custom material node's implementation graph holds its shader).
fn has_shader(doc: &Document, material: ElemId) -> bool {
    let category = doc.get(material).category.as_str();
    if !matches!(category, "surfacematerial" | "volumematerial") {
        return true;
    }
    doc.children_of(material, "input").any(|i| {
        let e = doc.get(i);
        let shader = matches!(
            Type::from_name(e.attr("type").unwrap_or("")),
            Type::SurfaceShader | Type::VolumeShader | Type::DisplacementShader
        );
        shader && (e.attr_nonempty("nodename").is_some() || e.attr_nonempty("nodegraph").is_some())
    })
}

/// Every element a host may evaluate: the top-level material nodes, the outputs of the
/// top-level nodegraphs (nodedef implementations too: evaluated with their interface's
/// defaults) and the top-level outputs, in document order (a superset of [`renderables`]).
pub fn outputs(doc: &Document) -> Vec<Renderable> {
    let mut out = vec![];
    let root = Document::ROOT;
    for id in doc.children(root) {
        let e = doc.get(id);
        let mut push = |o: ElemId| {
            out.push(Renderable {
                path: doc.path(o),
                elem: o,
                ty: Type::from_name(doc.get(o).attr("type").unwrap_or("")),
            })
        };
        if e.category == "output" {
            push(id);
        } else if e.category == "nodegraph" {
            doc.children_of(id, "output").for_each(&mut push);
        } else if is_node_category(&e.category) && node_type(doc, id) == Type::Material {
            out.push(Renderable {
                path: doc.path(id),
                elem: id,
                ty: Type::Material,
            });
        }
    }
    out
}

/// Every node instance with its resolution: (node path, category, type, nodedef name or
/// `None`), the columns of `mxjit resolve`.
pub fn resolve_table(
    lib: &Library,
    doc: &Document,
) -> Vec<(String, String, String, Option<String>)> {
    node_instances(doc)
        .into_iter()
        .map(|id| {
            let e = doc.get(id);
            let nd = nodedef_for(lib, doc, id)
                .ok()
                .map(|d| lib.get(d).name.clone());
            (
                doc.path(id),
                e.category.clone(),
                e.attr("type").unwrap_or("").to_string(),
                nd,
            )
        })
        .collect()
}
