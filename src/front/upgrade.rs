//! Upgrade of documents written for older MaterialX versions to 1.39, following MaterialX's
//! own `Document::upgradeVersion` step by step: 1.22 → 1.23 → 1.24 → 1.25 → 1.26 → 1.34 →
//! 1.35 → 1.36 → 1.37 → 1.38 → 1.39. A document runs every step whose target is above its
//! version (so a `1.30` document, a version that never existed, gets the steps from 1.34 on).
//!
//! What each step does:
//! * **1.23**: `type="vector"` → `vector3`.
//! * **1.24**: `shader` `shadername` → `node`; `assign` → `materialassign`.
//! * **1.25**: input `graphname` → `opgraph`.
//! * **1.26**: the `constant` parameter `color` → `value`.
//! * **1.34**: `opgraph` → `nodegraph`; `shader` → a legacy shader nodedef (`shadertype` gives
//!   the type, `shaderprogram` the node category); `<parameter type="opgraphnode">` under an
//!   output → the output's `nodename`; shaderrefs get the legacy nodedef of their name; the
//!   legacy shader's `opgraph`/`graphoutput` connections → bind inputs of the shaderrefs; the
//!   same attributes on other inputs → `nodegraph`/`output`.
//! * **1.35**: `type="matrix"` → `matrix44`; `default` → `value`; materialassign `material`.
//! * **1.36**: geomname `*` → `/`; `%UDIM`/`%UVTILE` → `<UDIM>`/`<UVTILE>`; material
//!   `override`s → bind inputs/params of the inputs whose `publicname` they name;
//!   `materialinherit`/`lookinherit` → `inherit`; `publicname` removed.
//! * **1.37**: nodedef `type` → an `out` output; legacy shader nodedefs removed (their values
//!   move to the shaderrefs that use them, see below); `geomattr` → `geomprop`;
//!   `geomattrvalue` → `geompropvalue`; matrix `invert` → `invertmatrix`; `rotate` →
//!   `rotate2d`/`rotate3d`; `compare` → `ifgreatereq`; `transformpoint`/`vector`/`normal`
//!   without spaces → `transformmatrix`; `combine` → `combine2/3/4`; `separate` →
//!   `separate2/3/4`; the `require` attribute removed.
//! * **1.38**: `color2` → `vector2` (channel letters and `separate2` outputs follow);
//!   `parameter` → `input` (`uniform` on nodedefs); `material` + `shaderref` → shader nodes and
//!   a `surfacematerial`/`volumematerial` node; BSDF renames and `base` layering → `layer`;
//!   `conductor_brdf` → `conductor_bsdf` + `artistic_ior`; `atan2` inputs swapped;
//!   `geompropvalue` `geomprop` attribute → input.
//! * **1.39**: `channels` attributes → swizzle nodes, and every swizzle → `constant`,
//!   `extract`, `convert`, `combineN` or `separateN` + `combineN`; `layer` over
//!   `thin_film_bsdf` → thin-film inputs on the BSDFs below; `subsurface_bsdf` vector3 radius
//!   → `convert`; `switch` `which` ≥ 5 → 0; `atan2` `in1`/`in2` → `iny`/`inx`; `normalmap`
//!   `space` removed (object space becomes `normalize(in * 2 - 1)`), `ND_normalmap` →
//!   `ND_normalmap_float`.
//!
//! Where MaterialX's own upgrade loses meaning or builds a broken graph, this one keeps the
//! meaning (each place says "MaterialX" in the code): legacy shader values stay on the shader
//! nodes instead of vanishing with the legacy nodedef, and an unreferenced legacy shader
//! becomes a shader node; `compare` swaps `in1`/`in2` even when only one is given; swizzle
//! separate outputs are named for the source type (a color's `outr`, never `outx`) and a
//! letter outside the source reads its first channel; the type a `channels` string selects
//! from comes from the upstream declaration (node, multi-output output, nodegraph output,
//! interface input), MaterialX's guess being used only when nothing declares it; `channels`
//! "0"/"1" on a float-to-float connection is a constant; the `geompropvalue` geomprop becomes
//! an input; materials without shaders still give a material node; elements merged from
//! included files (already upgraded when their file was read) are not upgraded a second
//! time. Constructs with no 1.39 form are errors at their element rather than left in place.
//! `backdrop` elements never reach the upgrade (the reader skips them), and the 1.26 → 1.34
//! merging of `udim` geominfo values into `udimset` (geometry metadata only) is not done.

use std::collections::{HashMap, HashSet};

use crate::diag::{Diagnostic, Error, Result};
use crate::document::{Attr, Document, ElemId, Element};

/// Parses "1.38" into (1, 38); an absent version counts as current.
pub(crate) fn parse_version(v: &str) -> Option<(u32, u32)> {
    let mut it = v.trim().split('.');
    let major = it.next()?.trim().parse().ok()?;
    let minor = it.next().unwrap_or("0").trim().parse().ok()?;
    Some((major, minor))
}

/// Upgrades `doc` in place to 1.39.
pub(crate) fn upgrade(doc: &mut Document) -> Result<()> {
    let root = doc.root();
    let Some(v) = root.attr("version").map(str::to_string) else {
        return Ok(());
    };
    let Some(ver) = parse_version(&v) else {
        return Err(Diagnostic::new(
            root.attr_span("version").clone(),
            "",
            format!("version '{v}' is not a MaterialX version number"),
        )
        .into());
    };
    if ver >= (1, 39) {
        return Ok(());
    }
    if ver < (1, 22) {
        return Err(Diagnostic::new(
            root.attr_span("version").clone(),
            "",
            format!(
                "MaterialX version {v} is older than 1.22, the oldest version that can be upgraded"
            ),
        )
        .into());
    }
    let mut up = Up {
        doc,
        errors: vec![],
        removed: HashSet::new(),
        shader_types: HashMap::new(),
    };
    let steps: [((u32, u32), Step); 10] = [
        ((1, 23), |u| u.step_1_23()),
        ((1, 24), |u| u.step_1_24()),
        ((1, 25), |u| u.step_1_25()),
        ((1, 26), |u| u.step_1_26()),
        ((1, 34), |u| u.step_1_34()),
        ((1, 35), |u| u.step_1_35()),
        ((1, 36), |u| u.step_1_36()),
        ((1, 37), |u| u.step_1_37()),
        ((1, 38), |u| u.step_1_38()),
        ((1, 39), |u| u.step_1_39()),
    ];
    for (target, step) in steps {
        if ver < target {
            step(&mut up);
            if !up.errors.is_empty() {
                return Err(Error {
                    diagnostics: std::mem::take(&mut up.errors),
                });
            }
        }
    }
    up.doc.get_mut(Document::ROOT).set_attr("version", "1.39");
    Ok(())
}

/// One version step.
type Step = fn(&mut Up<'_>);

/// Categories that were never nodes (legacy elements the steps convert away).
const LEGACY: &[&str] = &[
    "material",
    "shaderref",
    "bindinput",
    "bindparam",
    "bindtoken",
    "override",
    "materialinherit",
    "lookinherit",
    "shader",
    "opgraph",
    "assign",
    "geomattr",
];

/// Attributes that make a port a connection.
const CONNECTION: &[&str] = &["nodename", "nodegraph", "output", "interfacename"];

/// Channel counts of the types a swizzle can read or write.
fn channel_count(ty: &str) -> Option<usize> {
    Some(match ty {
        "float" => 1,
        "vector2" => 2,
        "color3" | "vector3" => 3,
        "color4" | "vector4" => 4,
        _ => return None,
    })
}

/// A channel letter's index.
fn channel_index(c: char) -> Option<usize> {
    Some(match c {
        'r' | 'x' => 0,
        'g' | 'y' => 1,
        'b' | 'z' => 2,
        'a' | 'w' => 3,
        _ => return None,
    })
}

/// The (channels, source channel count) pairs MaterialX turns into a `convert` node.
const CONVERT_PATTERNS: &[(&str, usize)] = &[
    ("rgb", 3),
    ("rgb", 4),
    ("rgba", 4),
    ("xyz", 3),
    ("xyz", 4),
    ("xyzw", 4),
    ("rr", 1),
    ("rrr", 1),
    ("rrrr", 1),
    ("xx", 1),
    ("xxx", 1),
    ("xxxx", 1),
];

/// MaterialX's guess at the type a `channels` string selects from when the connected output
/// is not known (a dangling connection, an interface of a nodedef outside the document).
fn guess_source_type(channels: &str, dest: &str) -> &'static str {
    match channels {
        "xx" | "xxx" | "xxxx" => "float",
        "xyz" | "x" | "y" | "z" => "vector3",
        "rgba" | "a" => "color4",
        _ if dest == "color3" => "color4",
        _ => "color3",
    }
}

/// The output types of the multi-output stdlib/pbrlib nodes.
fn known_output_type(category: &str, output: &str) -> Option<&'static str> {
    Some(match (category, output) {
        ("separate2" | "separate3" | "separate4", o) if o.starts_with("out") => "float",
        ("artistic_ior", "ior" | "extinction") => "color3",
        ("flake2d" | "flake3d", "id") => "integer",
        ("flake2d" | "flake3d", "rand" | "presence") => "float",
        ("flake2d" | "flake3d", "flakenormal") => "vector3",
        ("chiang_hair_roughness", "roughness_R" | "roughness_TT" | "roughness_TRT") => "vector2",
        _ => return None,
    })
}

/// The shader type a legacy `shadertype` names.
fn shader_type(shadertype: &str) -> Option<&'static str> {
    Some(match shadertype {
        "surface" | "surfaceshader" => "surfaceshader",
        "displacement" | "displacementshader" => "displacementshader",
        "volume" | "volumeshader" => "volumeshader",
        "light" | "lightshader" => "lightshader",
        _ => return None,
    })
}

/// The type of a shader node whose nodedef is not in the document.
fn known_shader_node_type(category: &str) -> Option<&'static str> {
    Some(match category {
        "displacement" => "displacementshader",
        "volume" => "volumeshader",
        "light" | "point_light" | "directional_light" | "spot_light" => "lightshader",
        _ => return None,
    })
}

/// MaterialX's `incrementName`: `foo` → `foo2`, `foo2` → `foo3`.
fn increment_name(name: &str) -> String {
    let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    if digits > 0 {
        let (prefix, num) = name.split_at(name.len() - digits);
        if let Ok(n) = num.parse::<u64>() {
            return format!("{prefix}{}", n + 1);
        }
    }
    format!("{name}2")
}

/// The value tokens of a vector value string.
fn tokens(value: &str) -> Vec<String> {
    value
        .split(',')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(str::to_string)
        .collect()
}

/// One channel of a swizzle's result.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Chan {
    /// The constant 0 or 1.
    Const(&'static str),
    /// A channel of the source.
    Index(usize),
}

/// The upgrade in progress.
struct Up<'d> {
    doc: &'d mut Document,
    errors: Vec<Diagnostic>,
    /// Elements detached by the upgrade (with their subtrees).
    removed: HashSet<ElemId>,
    /// Shader types of shaderrefs whose legacy shader nodedef was removed.
    shader_types: HashMap<ElemId, String>,
}

// ------------------------------------------------------------------------------------------
// Tree helpers
// ------------------------------------------------------------------------------------------

impl Up<'_> {
    fn el(&self, id: ElemId) -> &Element {
        self.doc.get(id)
    }

    fn cat(&self, id: ElemId) -> &str {
        &self.doc.get(id).category
    }

    fn name(&self, id: ElemId) -> String {
        self.doc.get(id).name.clone()
    }

    fn attr(&self, id: ElemId, name: &str) -> Option<&str> {
        self.doc.get(id).attr(name)
    }

    fn attr_s(&self, id: ElemId, name: &str) -> Option<String> {
        self.doc.get(id).attr(name).map(str::to_string)
    }

    fn has(&self, id: ElemId, name: &str) -> bool {
        self.doc.get(id).attr_nonempty(name).is_some()
    }

    fn set(&mut self, id: ElemId, name: &str, value: &str) {
        self.doc.get_mut(id).set_attr(name, value);
    }

    fn del(&mut self, id: ElemId, name: &str) -> Option<String> {
        self.doc.get_mut(id).remove_attr(name)
    }

    /// Renames an attribute, keeping its position and span.
    fn rename_attr(&mut self, id: ElemId, from: &str, to: &str) {
        if self.attr(id, to).is_some() {
            self.del(id, from);
            return;
        }
        if let Some(a) = self
            .doc
            .get_mut(id)
            .attrs
            .iter_mut()
            .find(|a| a.name == from)
        {
            a.name = to.to_string();
        }
    }

    fn type_of(&self, id: ElemId) -> String {
        self.attr(id, "type").unwrap_or("").to_string()
    }

    /// A node's type (MaterialX's default is `color3`).
    fn node_type(&self, id: ElemId) -> String {
        self.doc
            .get(id)
            .attr_nonempty("type")
            .unwrap_or("color3")
            .to_string()
    }

    fn parent(&self, id: ElemId) -> Option<ElemId> {
        self.doc.get(id).parent
    }

    fn kids(&self, id: ElemId) -> Vec<ElemId> {
        self.doc.get(id).children.clone()
    }

    fn kids_of(&self, id: ElemId, category: &str) -> Vec<ElemId> {
        self.doc.children_of(id, category).collect()
    }

    fn child(&self, id: ElemId, name: &str) -> Option<ElemId> {
        self.doc.child(id, name)
    }

    fn input(&self, id: ElemId, name: &str) -> Option<ElemId> {
        self.doc
            .children(id)
            .find(|c| self.cat(*c) == "input" && self.doc.get(*c).name == name)
    }

    fn root_child(&self, category: &str, name: &str) -> Option<ElemId> {
        self.doc
            .children(Document::ROOT)
            .find(|c| self.cat(*c) == category && self.doc.get(*c).name == name)
    }

    /// Every element below the root in document order (a snapshot), except those merged in
    /// from included files: those were upgraded when their own file was loaded, and running
    /// older steps on 1.39 content again would change it (MaterialX does, e.g. resetting a
    /// 1.39 `switch` whose `which` is 5 or more).
    fn tree(&self) -> Vec<ElemId> {
        let file = &self.doc.file;
        let mut all = self.doc.descendants(Document::ROOT);
        all.remove(0);
        all.retain(|id| self.el(*id).span.file == *file);
        all
    }

    /// `true` while `id` is still in the tree.
    fn alive(&self, id: ElemId) -> bool {
        let mut cur = Some(id);
        while let Some(c) = cur {
            if self.removed.contains(&c) {
                return false;
            }
            cur = self.parent(c);
        }
        true
    }

    fn remove(&mut self, id: ElemId) {
        self.doc.detach(id);
        self.removed.insert(id);
    }

    /// A node instance: a non-structural element directly in the document or a graph.
    fn is_node(&self, id: ElemId) -> bool {
        let Some(p) = self.parent(id) else {
            return false;
        };
        let cat = self.cat(id);
        matches!(self.cat(p), "materialx" | "nodegraph" | "opgraph")
            && crate::resolve::is_node_category(cat)
            && !LEGACY.contains(&cat)
    }

    fn is_connected(&self, port: ElemId) -> bool {
        CONNECTION
            .iter()
            .filter(|a| **a != "output")
            .any(|a| self.has(port, a))
    }

    fn fail(&mut self, id: ElemId, message: impl Into<String>) {
        let d = Diagnostic::new(self.el(id).span.clone(), self.doc.path(id), message);
        self.errors.push(d);
    }

    /// A new element carrying the span of `from`.
    fn make(&self, category: &str, name: &str, from: ElemId) -> Element {
        let mut e = Element {
            category: category.to_string(),
            name: String::new(),
            attrs: vec![],
            children: vec![],
            parent: None,
            span: self.el(from).span.clone(),
        };
        e.set_attr("name", name);
        e
    }

    /// Adds `elem` under `parent`, before `before` when given (else last).
    fn add(&mut self, parent: ElemId, elem: Element, before: Option<ElemId>) -> ElemId {
        let id = self.doc.add_child(parent, elem);
        if let Some(b) = before {
            let kids = &mut self.doc.get_mut(parent).children;
            if let Some(pos) = kids.iter().position(|c| *c == b) {
                kids.pop();
                kids.insert(pos, id);
            }
        }
        id
    }

    /// Adds an input `name` of type `ty` to `node`, spanned like `from`.
    fn add_input(&mut self, node: ElemId, name: &str, ty: &str, from: ElemId) -> ElemId {
        let mut e = self.make("input", name, from);
        e.set_attr("type", ty);
        self.add(node, e, None)
    }

    /// Adds (or replaces) an input holding a value.
    fn set_input_value(&mut self, node: ElemId, name: &str, ty: &str, value: &str, from: ElemId) {
        let id = match self.input(node, name) {
            Some(id) => {
                for a in CONNECTION {
                    self.del(id, a);
                }
                self.set(id, "type", ty);
                id
            }
            None => self.add_input(node, name, ty, from),
        };
        self.set(id, "value", value);
    }

    /// Copies the attributes of `from` (with their spans) onto `to`, except `skip`.
    fn copy_attrs(&mut self, from: ElemId, to: ElemId, skip: &[&str]) {
        let attrs: Vec<Attr> = self
            .el(from)
            .attrs
            .iter()
            .filter(|a| a.name != "name" && !skip.contains(&a.name.as_str()))
            .cloned()
            .collect();
        let dest = self.doc.get_mut(to);
        for a in attrs {
            if let Some(d) = dest.attrs.iter_mut().find(|d| d.name == a.name) {
                *d = a;
            } else {
                dest.attrs.push(a);
            }
        }
    }

    /// MaterialX's `createValidChildName`.
    fn unique(&self, parent: ElemId, base: &str) -> String {
        let mut name: String = base
            .chars()
            .map(|c| {
                if c.is_alphanumeric() || c == '_' || c == ':' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let taken: HashSet<&str> = self
            .doc
            .children(parent)
            .map(|c| self.el(c).name.as_str())
            .collect();
        while taken.contains(name.as_str()) {
            name = increment_name(&name);
        }
        name
    }

    fn rename(&mut self, id: ElemId, name: &str) {
        self.set(id, "name", name);
    }

    /// Changes a node's category; a `nodedef` attribute naming the old definition is dropped
    /// (the new category resolves by type and inputs).
    fn recategorize(&mut self, id: ElemId, category: &str) {
        if self.cat(id) != category {
            self.doc.get_mut(id).category = category.to_string();
            self.del(id, "nodedef");
        }
    }

    /// The scope in which a port's `nodename` is looked up.
    fn graph_of_port(&self, port: ElemId) -> Option<ElemId> {
        let p = self.parent(port)?;
        match self.cat(port) {
            "output" if matches!(self.cat(p), "nodegraph" | "materialx") => Some(p),
            "input" | "parameter" if self.is_node(p) => self.parent(p),
            "input" if self.cat(p) == "nodegraph" => self.parent(p),
            "bindinput" => Some(Document::ROOT),
            _ => None,
        }
    }

    /// The node a port's `nodename` names.
    fn connected_node(&self, port: ElemId) -> Option<ElemId> {
        let name = self.el(port).attr_nonempty("nodename")?;
        let graph = self.graph_of_port(port)?;
        self.child(graph, name).filter(|n| self.is_node(*n))
    }

    /// Ports in `graph`'s scope whose `nodename` is `node_name`.
    fn downstream_ports(&self, graph: ElemId, node_name: &str) -> Vec<ElemId> {
        let mut out = vec![];
        for c in self.kids(graph) {
            let mut ports = vec![];
            match c_str(self, c).as_str() {
                "output" => ports.push(c),
                "nodegraph" => ports.extend(self.kids_of(c, "input")),
                _ if self.is_node(c) => ports.extend(self.kids_of(c, "input")),
                _ => {}
            }
            for p in ports {
                if self.attr(p, "nodename") == Some(node_name) {
                    out.push(p);
                }
            }
        }
        out
    }

    /// The type of what a connected port reads, when it can be known.
    fn source_type(&self, port: ElemId) -> Option<String> {
        let e = self.el(port);
        if e.attr_nonempty("nodename").is_some() {
            let node = self.connected_node(port)?;
            let ne = self.el(node);
            if let Some(out) = e.attr_nonempty("output") {
                if let Some(o) = self
                    .doc
                    .children(node)
                    .find(|c| self.cat(*c) == "output" && self.el(*c).name == out)
                {
                    return self.attr_s(o, "type");
                }
                if let Some(t) = known_output_type(&ne.category, out) {
                    return Some(t.to_string());
                }
                let t = self.node_type(node);
                return (t != "multioutput").then_some(t);
            }
            let t = self.node_type(node);
            return (t != "multioutput").then_some(t);
        }
        if let Some(g) = e.attr_nonempty("nodegraph") {
            let g = self.root_child("nodegraph", g)?;
            let outs = self.kids_of(g, "output");
            let o = match e.attr_nonempty("output") {
                Some(name) => outs.into_iter().find(|o| self.el(*o).name == name)?,
                None if outs.len() == 1 => outs[0],
                None => return None,
            };
            return self.attr_s(o, "type");
        }
        if let Some(iface) = e.attr_nonempty("interfacename") {
            let mut g = self.parent(port)?;
            if self.cat(g) != "nodegraph" {
                g = self.parent(g)?;
            }
            if self.cat(g) != "nodegraph" {
                return None;
            }
            if let Some(i) = self.input(g, iface) {
                return self.attr_s(i, "type");
            }
            let nd = self.root_child("nodedef", self.el(g).attr_nonempty("nodedef")?)?;
            let i = self.doc.children(nd).find(|c| {
                matches!(self.cat(*c), "input" | "parameter") && self.el(*c).name == iface
            })?;
            return self.attr_s(i, "type");
        }
        None
    }
}

/// The category of an element as an owned string (keeps borrows short in loops).
fn c_str(up: &Up, id: ElemId) -> String {
    up.cat(id).to_string()
}

// ------------------------------------------------------------------------------------------
// 1.22 … 1.36
// ------------------------------------------------------------------------------------------

impl Up<'_> {
    /// 1.22 → 1.23.
    fn step_1_23(&mut self) {
        for id in self.tree() {
            if self.attr(id, "type") == Some("vector") {
                self.set(id, "type", "vector3");
            }
        }
    }

    /// 1.23 → 1.24.
    fn step_1_24(&mut self) {
        for id in self.tree() {
            if self.cat(id) == "shader" && self.has(id, "shadername") {
                let v = self.del(id, "shadername").unwrap_or_default();
                self.set(id, "node", &v);
            }
            if self.cat(id) == "assign" {
                // MaterialX looks for `assign` children of the document only (never present).
                self.doc.get_mut(id).category = "materialassign".into();
            }
        }
    }

    /// 1.24 → 1.25.
    fn step_1_25(&mut self) {
        for id in self.tree() {
            if self.cat(id) == "input" && self.attr(id, "graphname").is_some() {
                self.rename_attr(id, "graphname", "opgraph");
            }
        }
    }

    /// 1.25 → 1.26.
    fn step_1_26(&mut self) {
        for id in self.tree() {
            if self.cat(id) == "constant" {
                if let Some(c) = self.child(id, "color") {
                    self.rename(c, "value");
                }
            }
        }
    }

    /// 1.26 → 1.34.
    fn step_1_34(&mut self) {
        for id in self.tree() {
            if !self.alive(id) {
                continue;
            }
            match self.cat(id) {
                "opgraph" => self.doc.get_mut(id).category = "nodegraph".into(),
                "shader" => {
                    self.doc.get_mut(id).category = "nodedef".into();
                    if let Some(st) = self.attr_s(id, "shadertype") {
                        match shader_type(&st) {
                            Some(t) => self.set(id, "type", t),
                            None => self.fail(
                                id,
                                format!("shader type '{st}' of a legacy <shader> is not supported"),
                            ),
                        }
                    } else {
                        self.set(id, "shadertype", "surface");
                        self.set(id, "type", "surfaceshader");
                    }
                    if let Some(p) = self.del(id, "shaderprogram") {
                        self.set(id, "node", &p);
                    }
                    if !self.has(id, "node") {
                        self.fail(id, "legacy <shader> names no shader program");
                    }
                }
                "parameter" if self.attr(id, "type") == Some("opgraphnode") => {
                    let parent = self.parent(id).expect("parameter has a parent");
                    let value = self.attr_s(id, "value").unwrap_or_default();
                    if self.cat(parent) == "output" {
                        if !value.is_empty() {
                            self.set(parent, "nodename", &value);
                        }
                        self.remove(id);
                    } else {
                        // A connection written as a parameter: an input naming the node.
                        let graph = self.parent(parent);
                        let target = graph
                            .and_then(|g| self.child(g, &value))
                            .filter(|n| *n != parent);
                        match target {
                            Some(n) => {
                                let t = self.node_type(n);
                                self.doc.get_mut(id).category = "input".into();
                                self.del(id, "value");
                                self.set(id, "type", &t);
                                self.set(id, "nodename", &value);
                            }
                            None => self.fail(
                                id,
                                format!(
                                    "opgraphnode parameter names '{value}', which is not a node in the same graph"
                                ),
                            ),
                        }
                    }
                }
                _ => {}
            }
        }

        // Shaderrefs refer to the legacy shader nodedef of their name.
        let shaderrefs = self.shaderrefs();
        for sr in &shaderrefs {
            let sr = *sr;
            if self.has(sr, "nodedef") || self.has(sr, "node") {
                continue;
            }
            let name = self.name(sr);
            if let Some(nd) = self.root_child("nodedef", &name) {
                self.set(sr, "nodedef", &name);
                if let Some(node) = self.attr_s(nd, "node") {
                    self.set(sr, "node", &node);
                }
            }
        }

        // Connections of legacy shader inputs move to bind inputs of the shaderrefs.
        for nd in self.kids_of(Document::ROOT, "nodedef") {
            let nd_name = self.name(nd);
            for input in self.kids_of(nd, "input") {
                if !(self.has(input, "opgraph") && self.has(input, "graphoutput")) {
                    continue;
                }
                let users: Vec<ElemId> = shaderrefs
                    .iter()
                    .copied()
                    .filter(|sr| self.attr(*sr, "nodedef") == Some(nd_name.as_str()))
                    .collect();
                if users.is_empty() {
                    // Kept: the shader becomes a node in 1.37 and this a nodegraph connection.
                    continue;
                }
                let iname = self.name(input);
                let ty = self.type_of(input);
                let graph = self.attr_s(input, "opgraph").unwrap_or_default();
                let output = self.attr_s(input, "graphoutput").unwrap_or_default();
                for sr in &users {
                    if self.child(*sr, &iname).is_none() {
                        let mut b = self.make("bindinput", &iname, input);
                        b.set_attr("type", &ty);
                        b.set_attr("nodegraph", &graph);
                        b.set_attr("output", &output);
                        self.add(*sr, b, None);
                    }
                }
                self.del(input, "opgraph");
                self.del(input, "graphoutput");
            }
        }

        // The same attributes elsewhere are plain nodegraph connections (MaterialX leaves
        // them as unknown attributes).
        for id in self.tree() {
            if self.alive(id) && self.cat(id) == "input" && self.has(id, "opgraph") {
                self.rename_attr(id, "opgraph", "nodegraph");
                if self.has(id, "graphoutput") {
                    self.rename_attr(id, "graphoutput", "output");
                }
            }
        }
    }

    /// Every shaderref of every material, in document order.
    fn shaderrefs(&self) -> Vec<ElemId> {
        self.kids_of(Document::ROOT, "material")
            .into_iter()
            .flat_map(|m| self.kids_of(m, "shaderref"))
            .collect()
    }

    /// 1.34 → 1.35.
    fn step_1_35(&mut self) {
        const VALUE_ELEMENTS: &[&str] = &[
            "input",
            "output",
            "parameter",
            "token",
            "bindinput",
            "bindparam",
            "bindtoken",
            "override",
            "geomattr",
            "geomprop",
            "property",
        ];
        for id in self.tree() {
            if self.attr(id, "type") == Some("matrix") {
                self.set(id, "type", "matrix44");
            }
            if VALUE_ELEMENTS.contains(&self.cat(id))
                && self.attr(id, "default").is_some()
                && self.attr(id, "value").is_none()
            {
                self.rename_attr(id, "default", "value");
            }
            if self.cat(id) == "materialassign" && !self.has(id, "material") {
                let n = self.name(id);
                self.set(id, "material", &n);
            }
        }
    }

    /// 1.35 → 1.36.
    fn step_1_36(&mut self) {
        for id in self.tree() {
            match self.attr(id, "type") {
                Some("geomname") if self.attr(id, "value") == Some("*") => {
                    self.set(id, "value", "/")
                }
                Some("filename") => {
                    if let Some(v) = self.attr_s(id, "value") {
                        let nv = v.replace("%UDIM", "<UDIM>").replace("%UVTILE", "<UVTILE>");
                        if nv != v {
                            self.set(id, "value", &nv);
                        }
                    }
                }
                _ => {}
            }
        }
        for mat in self.kids_of(Document::ROOT, "material") {
            for child in self.kids(mat) {
                match self.cat(child) {
                    "override" => self.apply_override(mat, child),
                    "materialinherit" => {
                        let m = self.attr_s(child, "material").unwrap_or_default();
                        self.set(mat, "inherit", &m);
                        self.remove(child);
                    }
                    _ => {}
                }
            }
        }
        for look in self.kids_of(Document::ROOT, "look") {
            for child in self.kids_of(look, "lookinherit") {
                let l = self.attr_s(child, "look").unwrap_or_default();
                self.set(look, "inherit", &l);
                self.remove(child);
            }
        }
        for id in self.tree() {
            if self.alive(id) {
                self.del(id, "publicname");
            }
        }
    }

    /// A material `override`: binds the value to the shader inputs whose `publicname` it
    /// names.
    fn apply_override(&mut self, mat: ElemId, ov: ElemId) {
        let public = self.name(ov);
        let value = self.attr_s(ov, "value").unwrap_or_default();
        let mut matched = false;
        for sr in self.kids_of(mat, "shaderref") {
            let Some(nd) = self
                .attr_s(sr, "nodedef")
                .and_then(|n| self.root_child("nodedef", &n))
            else {
                continue;
            };
            for v in self.kids(nd) {
                let bind = match self.cat(v) {
                    "input" => "bindinput",
                    "parameter" => "bindparam",
                    _ => continue,
                };
                if self.attr(v, "publicname") != Some(public.as_str()) {
                    continue;
                }
                matched = true;
                let vname = self.name(v);
                if self.child(sr, &vname).is_some() {
                    continue;
                }
                let mut b = self.make(bind, &vname, ov);
                b.set_attr("type", &self.type_of(v));
                b.set_attr("value", &value);
                self.add(sr, b, None);
            }
        }
        if !matched {
            // A public name on a node inside a graph: its value would change for every
            // material using the graph, which 1.39 cannot express per material.
            let target = self.tree().into_iter().find(|id| {
                self.attr(*id, "publicname") == Some(public.as_str())
                    && matches!(self.cat(*id), "input" | "parameter")
                    && self.parent(*id).is_some_and(|p| self.is_node(p))
            });
            if let Some(t) = target {
                let path = self.doc.path(t);
                self.fail(
                    ov,
                    format!(
                        "material override '{public}' of the graph input '{path}' is not supported (1.39 has no per-material overrides of graph values)"
                    ),
                );
            }
        }
        self.remove(ov);
    }
}

// ------------------------------------------------------------------------------------------
// 1.37
// ------------------------------------------------------------------------------------------

impl Up<'_> {
    /// 1.36 → 1.37.
    fn step_1_37(&mut self) {
        for id in self.tree() {
            self.del(id, "require");
        }
        self.del(Document::ROOT, "require");

        // Nodedef types become outputs.
        for nd in self.kids_of(Document::ROOT, "nodedef") {
            let Some(ty) = self.attr_s(nd, "type") else {
                continue;
            };
            let mut out = None;
            if !ty.is_empty() && ty != "multioutput" {
                out = self.child(nd, "out").filter(|o| self.cat(*o) == "output");
                if out.is_none() {
                    let mut o = self.make("output", "out", nd);
                    o.set_attr("type", &ty);
                    out = Some(self.add(nd, o, None));
                }
            }
            self.del(nd, "type");
            if let Some(di) = self.del(nd, "defaultinput") {
                if let Some(o) = out {
                    self.set(o, "defaultinput", &di);
                }
            }
        }

        self.remove_legacy_shaders();

        for gi in self.kids_of(Document::ROOT, "geominfo") {
            for c in self.kids_of(gi, "geomattr") {
                self.doc.get_mut(c).category = "geomprop".into();
            }
        }

        for id in self.tree() {
            if !self.alive(id) || !self.is_node(id) {
                continue;
            }
            let ty = self.node_type(id);
            match self.cat(id) {
                "geomattrvalue" => {
                    self.recategorize(id, "geompropvalue");
                    if self.attr(id, "attrname").is_some() {
                        self.rename_attr(id, "attrname", "geomprop");
                    }
                    if let Some(c) = self.child(id, "attrname") {
                        self.rename(c, "geomprop");
                    }
                }
                "invert" if ty == "matrix33" || ty == "matrix44" => {
                    self.recategorize(id, "invertmatrix")
                }
                "rotate" => {
                    let c = if ty == "vector2" {
                        "rotate2d"
                    } else {
                        "rotate3d"
                    };
                    self.recategorize(id, c);
                }
                "compare" => {
                    self.recategorize(id, "ifgreatereq");
                    if let Some(c) = self.child(id, "intest") {
                        self.rename(c, "value1");
                    }
                    if let Some(c) = self.child(id, "cutoff") {
                        self.rename(c, "value2");
                    }
                    // compare gives in1 when intest <= cutoff; ifgreatereq gives in1 when
                    // value1 >= value2. MaterialX swaps only when both are given.
                    let in1 = self.child(id, "in1");
                    let in2 = self.child(id, "in2");
                    if let Some(c) = in1 {
                        self.rename(c, "in2");
                    }
                    if let Some(c) = in2 {
                        self.rename(c, "in1");
                    }
                }
                "transformpoint" | "transformvector" | "transformnormal"
                    if self.child(id, "fromspace").is_none()
                        && self.child(id, "tospace").is_none() =>
                {
                    self.recategorize(id, "transformmatrix");
                }
                "combine" => {
                    let c = if self.child(id, "in4").is_some() {
                        "combine4"
                    } else if self.child(id, "in3").is_some() {
                        "combine3"
                    } else {
                        "combine2"
                    };
                    self.recategorize(id, c);
                }
                "separate" => {
                    let in_ty = self.child(id, "in").map(|i| self.type_of(i));
                    match in_ty.as_deref() {
                        Some("color4" | "vector4") => self.recategorize(id, "separate4"),
                        Some("color3" | "vector3") => self.recategorize(id, "separate3"),
                        Some("color2" | "vector2") => self.recategorize(id, "separate2"),
                        _ => self.fail(
                            id,
                            "separate node without an 'in' input of a vector or color type cannot be upgraded",
                        ),
                    }
                }
                _ => {}
            }
        }
    }

    /// Removes the legacy shader nodedefs made from 1.2x `<shader>` elements. MaterialX drops
    /// their values with them; here the values and connections of each one move to the
    /// shaderrefs that use it, and one no material uses becomes a shader node.
    fn remove_legacy_shaders(&mut self) {
        let shaderrefs = self.shaderrefs();
        for nd in self.kids_of(Document::ROOT, "nodedef") {
            if self.attr(nd, "shadertype").is_none() {
                continue;
            }
            let nd_name = self.name(nd);
            let ty = self
                .kids_of(nd, "output")
                .first()
                .map(|o| self.type_of(*o))
                .or_else(|| self.attr_s(nd, "type"))
                .unwrap_or_else(|| "surfaceshader".into());
            let users: Vec<ElemId> = shaderrefs
                .iter()
                .copied()
                .filter(|sr| self.attr(*sr, "nodedef") == Some(nd_name.as_str()))
                .collect();
            if users.is_empty() {
                let Some(category) = self.attr_s(nd, "node").filter(|c| !c.is_empty()) else {
                    self.fail(nd, "legacy shader names no shader program");
                    continue;
                };
                let e = self.doc.get_mut(nd);
                e.category = category;
                e.attrs
                    .retain(|a| !matches!(a.name.as_str(), "node" | "shadertype" | "nodegroup"));
                self.set(nd, "type", &ty);
                for o in self.kids_of(nd, "output") {
                    self.remove(o);
                }
                continue;
            }
            let values: Vec<ElemId> = self
                .kids(nd)
                .into_iter()
                .filter(|c| matches!(self.cat(*c), "input" | "parameter" | "token"))
                .collect();
            for sr in users {
                for v in &values {
                    let vname = self.name(*v);
                    let meaningful = self.attr(*v, "value").is_some() || self.is_connected(*v);
                    if !meaningful || self.child(sr, &vname).is_some() {
                        continue;
                    }
                    let bind = match self.cat(*v) {
                        "input" => "bindinput",
                        "parameter" => "bindparam",
                        _ => "bindtoken",
                    };
                    let b = self.make(bind, &vname, *v);
                    let b = self.add(sr, b, None);
                    self.copy_attrs(*v, b, &["publicname", "uniform"]);
                }
                self.del(sr, "nodedef");
                self.shader_types.insert(sr, ty.clone());
            }
            self.remove(nd);
        }
    }
}

// ------------------------------------------------------------------------------------------
// 1.38
// ------------------------------------------------------------------------------------------

impl Up<'_> {
    /// 1.37 → 1.38.
    fn step_1_38(&mut self) {
        self.color2_to_vector2();

        // Parameters become inputs (uniform ones on nodedefs).
        for id in self.tree() {
            if self.cat(id) == "parameter" {
                self.doc.get_mut(id).category = "input".into();
                let p = self.parent(id);
                if p.is_some_and(|p| self.cat(p) == "nodedef") && self.attr(id, "uniform").is_none()
                {
                    self.set(id, "uniform", "true");
                }
            }
        }

        self.materials_to_nodes();

        for id in self.tree() {
            if !self.alive(id) || !self.is_node(id) {
                continue;
            }
            match self.cat(id) {
                "atan2" => {
                    let in1 = self.input(id, "in1");
                    let in2 = self.input(id, "in2");
                    if let Some(c) = in1 {
                        self.rename(c, "in2");
                    }
                    if let Some(c) = in2 {
                        self.rename(c, "in1");
                    }
                }
                "dielectric_brdf" => {
                    self.recategorize(id, "dielectric_bsdf");
                    self.bsdf_layering(id);
                }
                "dielectric_btdf" => {
                    self.recategorize(id, "dielectric_bsdf");
                    if let Some(i) = self.input(id, "interior") {
                        self.remove(i);
                    }
                    self.set_input_value(id, "scatter_mode", "string", "T", id);
                }
                "generalized_schlick_brdf" => {
                    self.recategorize(id, "generalized_schlick_bsdf");
                    self.bsdf_layering(id);
                }
                "sheen_brdf" => {
                    self.recategorize(id, "sheen_bsdf");
                    self.bsdf_layering(id);
                }
                "thin_film_brdf" => {
                    self.recategorize(id, "thin_film_bsdf");
                    self.bsdf_layering(id);
                }
                "conductor_brdf" => self.conductor(id),
                "diffuse_brdf" => self.recategorize(id, "oren_nayar_diffuse_bsdf"),
                "burley_brdf" => self.recategorize(id, "burley_diffuse_bsdf"),
                "diffuse_btdf" => self.recategorize(id, "translucent_bsdf"),
                "subsurface_brdf" => self.recategorize(id, "subsurface_bsdf"),
                "artistic_ior" => {
                    for o in self.kids_of(id, "output") {
                        if matches!(self.el(o).name.as_str(), "ior" | "extinction") {
                            self.set(o, "type", "color3");
                        }
                    }
                }
                "geompropvalue" | "geompropvalueuniform" => {
                    // 1.37's geomprop attribute is an input from 1.38 on.
                    if let Some(gp) = self.attr_s(id, "geomprop") {
                        if self.child(id, "geomprop").is_none() {
                            self.set_input_value(id, "geomprop", "string", &gp, id);
                        }
                        self.del(id, "geomprop");
                    }
                }
                _ => {}
            }
        }
    }

    /// `color2` → `vector2`: channel letters r/a → x/y where a color2 is read, and the
    /// outputs of color2 `separate2` nodes.
    fn color2_to_vector2(&mut self) {
        let all = self.tree();
        let map = |s: &str| s.replace('r', "x").replace('a', "y");
        for id in &all {
            let id = *id;
            if matches!(self.cat(id), "input" | "output" | "bindinput")
                && self.has(id, "channels")
                && self.source_type(id).as_deref() == Some("color2")
            {
                let ch = map(self.attr(id, "channels").unwrap_or(""));
                self.set(id, "channels", &ch);
            }
            if self.is_node(id) && self.cat(id) == "swizzle" {
                let in_ty = self.child(id, "in").map(|i| self.type_of(i));
                if in_ty.as_deref() == Some("color2") {
                    if let Some(c) = self.child(id, "channels") {
                        let ch = map(self.attr(c, "value").unwrap_or(""));
                        self.set(c, "value", &ch);
                    }
                }
            }
            if self.is_node(id) && self.cat(id) == "separate2" {
                let in_ty = self.child(id, "in").map(|i| self.type_of(i));
                if in_ty.as_deref() == Some("color2") {
                    let graph = self.parent(id).expect("node has a parent");
                    let name = self.name(id);
                    for p in self.downstream_ports(graph, &name) {
                        match self.attr(p, "output") {
                            Some("outr") => self.set(p, "output", "outx"),
                            Some("outa") => self.set(p, "output", "outy"),
                            _ => {}
                        }
                    }
                }
            }
        }
        for id in all {
            if self.attr(id, "type") == Some("color2") {
                self.set(id, "type", "vector2");
            }
        }
    }

    /// `material` elements with `shaderref`s → shader nodes and a material node.
    fn materials_to_nodes(&mut self) {
        for mat in self.kids_of(Document::ROOT, "material") {
            let mut material_node: Option<ElemId> = None;
            for sr in self.kids_of(mat, "shaderref") {
                let Some((category, ty)) = self.shader_category_and_type(sr) else {
                    continue;
                };
                let name = self.unique(Document::ROOT, &self.name(sr));
                let mut node = self.make(&category, &name, sr);
                node.set_attr("type", &ty);
                let node = self.add(Document::ROOT, node, Some(mat));
                self.copy_attrs(sr, node, &["node", "shadertype", "type"]);
                for c in self.kids(sr) {
                    let cat = match self.cat(c) {
                        "bindinput" | "bindparam" => "input",
                        "bindtoken" => "token",
                        _ => continue,
                    };
                    let e = self.make(cat, &self.name(c), c);
                    let n = self.add(node, e, None);
                    self.copy_attrs(c, n, &[]);
                }
                let input_name = ty.clone();
                match material_node {
                    None => {
                        let mcat = if ty == "volumeshader" {
                            "volumematerial"
                        } else {
                            "surfacematerial"
                        };
                        if !matches!(
                            ty.as_str(),
                            "surfaceshader" | "displacementshader" | "volumeshader"
                        ) {
                            self.fail(
                                sr,
                                format!("a shader of type '{ty}' in a material is not supported"),
                            );
                            continue;
                        }
                        let tmp = self.unique(Document::ROOT, "temp");
                        let mut m = self.make(mcat, &tmp, mat);
                        m.set_attr("type", "material");
                        let m = self.add(Document::ROOT, m, Some(mat));
                        let i = self.add_input(m, &input_name, &ty, sr);
                        self.set(i, "nodename", &name);
                        material_node = Some(m);
                    }
                    Some(m) => {
                        let allowed: &[&str] = if self.cat(m) == "volumematerial" {
                            &["volumeshader"]
                        } else {
                            &["surfaceshader", "displacementshader"]
                        };
                        if !allowed.contains(&ty.as_str()) {
                            let mcat = c_str(self, m);
                            self.fail(
                                sr,
                                format!("a shader of type '{ty}' in a {mcat} is not supported"),
                            );
                        } else if self.input(m, &input_name).is_some() {
                            self.fail(
                                sr,
                                format!(
                                    "a second shader reference of type '{ty}' in one material is not supported"
                                ),
                            );
                        } else {
                            let i = self.add_input(m, &input_name, &ty, sr);
                            self.set(i, "nodename", &name);
                        }
                    }
                }
            }
            // A material without shaders still gives a (shaderless) material node, so that
            // looks naming it keep a target (MaterialX drops it).
            let m = match material_node {
                Some(m) => m,
                None => {
                    let tmp = self.unique(Document::ROOT, "temp");
                    let mut m = self.make("surfacematerial", &tmp, mat);
                    m.set_attr("type", "material");
                    self.add(Document::ROOT, m, Some(mat))
                }
            };
            self.copy_attrs(mat, m, &["type"]);
            let name = self.name(mat);
            self.remove(mat);
            self.rename(m, &name);
        }
    }

    /// The category and type of the shader node a shaderref becomes.
    fn shader_category_and_type(&mut self, sr: ElemId) -> Option<(String, String)> {
        let nodedef = self
            .attr_s(sr, "nodedef")
            .filter(|n| !n.is_empty())
            .and_then(|n| self.root_child("nodedef", &n))
            .or_else(|| {
                let node = self.el(sr).attr_nonempty("node")?;
                self.kids_of(Document::ROOT, "nodedef")
                    .into_iter()
                    .find(|nd| self.attr(*nd, "node") == Some(node))
            });
        let nd_type = nodedef.and_then(|nd| {
            let outs = self.kids_of(nd, "output");
            match outs.len() {
                0 => self.el(nd).attr_nonempty("type").map(str::to_string),
                1 => self.attr_s(outs[0], "type"),
                _ => Some("multioutput".to_string()),
            }
        });
        let category = nodedef
            .and_then(|nd| self.el(nd).attr_nonempty("node").map(str::to_string))
            .or_else(|| self.el(sr).attr_nonempty("node").map(str::to_string))
            .or_else(|| {
                // A library nodedef named ND_<category>_<type>.
                let nd = self.el(sr).attr_nonempty("nodedef")?;
                let rest = nd.strip_prefix("ND_")?;
                [
                    "surfaceshader",
                    "displacementshader",
                    "volumeshader",
                    "lightshader",
                ]
                .iter()
                .find_map(|t| rest.strip_suffix(&format!("_{t}")))
                .map(str::to_string)
            });
        let Some(category) = category else {
            self.fail(
                sr,
                "shaderref names no shader node (no node attribute and no nodedef in the document)",
            );
            return None;
        };
        let ty = nd_type
            .or_else(|| self.shader_types.get(&sr).cloned())
            .or_else(|| {
                let st = self.el(sr).attr_nonempty("shadertype")?;
                shader_type(st).map(str::to_string)
            })
            .or_else(|| {
                let nd = self.el(sr).attr_nonempty("nodedef")?;
                [
                    "surfaceshader",
                    "displacementshader",
                    "volumeshader",
                    "lightshader",
                ]
                .iter()
                .find(|t| nd.ends_with(&format!("_{t}")))
                .map(|t| t.to_string())
            })
            .or_else(|| known_shader_node_type(&category).map(str::to_string))
            .unwrap_or_else(|| "surfaceshader".to_string());
        Some((category, ty))
    }

    /// MaterialX's `upgradeBsdfLayering`: a BSDF with a connected `base` becomes the top of a
    /// `layer` node that takes its name (so downstream connections reach the layer).
    fn bsdf_layering(&mut self, node: ElemId) {
        let Some(base) = self.input(node, "base") else {
            return;
        };
        if self.is_connected(base) {
            let graph = self.parent(node).expect("node has a parent");
            let name = self.name(node);
            let top_name = self.unique(graph, &format!("{name}__layer_top"));
            self.rename(node, &top_name);
            let mut layer = self.make("layer", &name, node);
            layer.set_attr("type", "BSDF");
            let layer = self.add(graph, layer, None);
            let top = self.add_input(layer, "top", "BSDF", node);
            self.set(top, "nodename", &top_name);
            let lb = self.add_input(layer, "base", "BSDF", base);
            self.copy_attrs(base, lb, &["type", "value"]);
        }
        self.remove(base);
    }

    /// `conductor_brdf` → `conductor_bsdf` fed by an `artistic_ior` node.
    fn conductor(&mut self, node: ElemId) {
        self.recategorize(node, "conductor_bsdf");
        let graph = self.parent(node).expect("node has a parent");
        let name = self.unique(graph, &format!("{}__artistic_ior", self.name(node)));
        let mut art = self.make("artistic_ior", &name, node);
        art.set_attr("type", "multioutput");
        let art = self.add(graph, art, None);
        for o in ["ior", "extinction"] {
            let mut e = self.make("output", o, node);
            e.set_attr("type", "color3");
            self.add(art, e, None);
        }
        for i in ["reflectivity", "edge_color"] {
            if let Some(src) = self.input(node, i) {
                let dst = self.add_input(art, i, "color3", src);
                self.copy_attrs(src, dst, &["type"]);
                self.remove(src);
            }
        }
        for o in ["ior", "extinction"] {
            let i = self.add_input(node, o, "color3", node);
            self.set(i, "nodename", &name);
            self.set(i, "output", o);
        }
    }
}

// ------------------------------------------------------------------------------------------
// 1.39
// ------------------------------------------------------------------------------------------

impl Up<'_> {
    /// 1.38 → 1.39.
    fn step_1_39(&mut self) {
        self.channels_to_swizzles();
        if !self.errors.is_empty() {
            return;
        }
        let mut thin_films = vec![];
        for id in self.tree() {
            if !self.alive(id) || !self.is_node(id) {
                continue;
            }
            match self.cat(id) {
                "layer" => self.thin_film_layer(id),
                "thin_film_bsdf" => thin_films.push(id),
                "subsurface_bsdf" => self.subsurface_radius(id),
                "switch" => {
                    if let Some(w) = self.input(id, "which") {
                        if !self.is_connected(w) {
                            let big = self
                                .attr(w, "value")
                                .and_then(|v| v.trim().parse::<f64>().ok())
                                .is_some_and(|v| v >= 5.0);
                            if big {
                                self.set(w, "value", "0");
                            }
                        }
                    }
                }
                "swizzle" => self.swizzle(id),
                "atan2" => {
                    if let Some(c) = self.input(id, "in1") {
                        self.rename(c, "iny");
                    }
                    if let Some(c) = self.input(id, "in2") {
                        self.rename(c, "inx");
                    }
                }
                "normalmap" => self.normalmap(id),
                _ => {}
            }
        }
        for t in thin_films {
            if self.alive(t) {
                self.fail(
                    t,
                    "thin_film_bsdf is not supported outside the top of a layer over dielectric or generalized_schlick BSDFs (1.39 has thin-film inputs on those BSDFs instead)",
                );
            }
        }
    }

    /// `channels` attributes become swizzle nodes, converted with the others afterwards.
    fn channels_to_swizzles(&mut self) {
        for port in self.tree() {
            if !self.alive(port)
                || !matches!(self.cat(port), "input" | "output")
                || self.attr(port, "channels").is_none()
            {
                continue;
            }
            let channels = self.attr_s(port, "channels").unwrap_or_default();
            if channels.is_empty() {
                self.del(port, "channels");
                continue;
            }
            let connected = self.is_connected(port);
            let has_value = self.attr(port, "value").is_some();
            let graph = self.graph_of_port(port);
            let Some(graph) = graph.filter(|_| connected || has_value) else {
                // Neither a connection nor a value (or not a port of a graph): nothing is
                // selected from, so the attribute has no meaning.
                self.del(port, "channels");
                continue;
            };
            let dest = self.type_of(port);
            let src = if connected {
                let known = self.source_type(port);
                let constant = matches!(channels.chars().next(), Some('0' | '1'));
                if known.as_deref() == Some("float") && dest == "float" && !constant {
                    // float to float: any letter is the value itself (MaterialX drops these).
                    self.del(port, "channels");
                    continue;
                }
                known.unwrap_or_else(|| guess_source_type(&channels, &dest).to_string())
            } else {
                dest.clone()
            };
            // The swizzle goes before the element that holds the port.
            let mut holder = port;
            while self.parent(holder).is_some_and(|p| p != graph) {
                holder = self.parent(holder).expect("checked");
            }
            let before = (self.parent(holder) == Some(graph)).then_some(holder);
            let name = self.unique(graph, "swizzle");
            let mut sw = self.make("swizzle", &name, port);
            sw.set_attr("type", &dest);
            let sw = self.add(graph, sw, before);
            let input = self.add_input(sw, "in", &src, port);
            self.copy_attrs(port, input, &["type", "channels"]);
            self.set(input, "type", &src);
            self.set_input_value(sw, "channels", "string", &channels, port);
            for a in ["value", "nodegraph", "output", "interfacename", "channels"] {
                self.del(port, a);
            }
            self.set(port, "nodename", &name);
        }
    }

    /// A 1.38 swizzle node → `constant`, `extract`, `dot`, `convert`, `combineN` or
    /// `separateN` + `combineN`, as MaterialX's 1.39 upgrade does. Like MaterialX, a missing
    /// or invalid channel letter reads the first channel; unlike it, a letter outside the
    /// source (`z` of a vector2) does too, and separate outputs are named after the source
    /// type (`outr` of a color, `outx` of a vector) whichever letters the string uses.
    fn swizzle(&mut self, node: ElemId) {
        let dest = self.node_type(node);
        let Some(input) = self.input(node, "in") else {
            self.fail(
                node,
                "swizzle node without an 'in' input cannot be upgraded",
            );
            return;
        };
        let src = self.type_of(input);
        let (Some(src_n), Some(dest_n)) = (channel_count(&src), channel_count(&dest)) else {
            self.fail(
                node,
                format!(
                    "swizzle from '{src}' to '{dest}' is not supported (1.39 has no swizzle node)"
                ),
            );
            return;
        };
        let ch_input = self.child(node, "channels");
        if let Some(c) = ch_input {
            if self.is_connected(c) {
                self.fail(c, "a connected swizzle 'channels' input cannot be upgraded");
                return;
            }
        }
        let channels = ch_input
            .and_then(|c| self.attr_s(c, "value"))
            .unwrap_or_default();
        let chars: Vec<char> = channels.chars().collect();
        let plan: Vec<Chan> = (0..dest_n)
            .map(|i| match chars.get(i) {
                Some('0') => Chan::Const("0"),
                Some('1') => Chan::Const("1"),
                Some(c) => match channel_index(*c) {
                    Some(k) if k < src_n => Chan::Index(k),
                    _ => Chan::Index(0),
                },
                None => Chan::Index(0),
            })
            .collect();
        let connected = self.is_connected(input);
        if connected {
            // Both a connection and a value: the connection wins.
            self.del(input, "value");
        }
        let had_nodedef = self.has(node, "nodedef");
        let graph = self.parent(node).expect("node has a parent");
        let all_const = plan.iter().all(|c| matches!(c, Chan::Const(_)));
        let nodedef;
        if !connected || all_const {
            // A value (or constant channels): the swizzled value as a constant.
            let toks = match self.attr_s(input, "value") {
                Some(v) if !tokens(&v).is_empty() => tokens(&v),
                _ => vec!["0".to_string(); src_n],
            };
            let out: Vec<String> = plan
                .iter()
                .map(|c| match c {
                    Chan::Const(k) => k.to_string(),
                    Chan::Index(i) => toks.get(*i).unwrap_or(&toks[0]).clone(),
                })
                .collect();
            self.recategorize(node, "constant");
            self.remove(input);
            self.set_input_value(node, "value", &dest, &out.join(", "), node);
            nodedef = format!("ND_constant_{dest}");
        } else if dest_n == 1 {
            let Chan::Index(i) = plan[0] else {
                unreachable!("constant channels are handled above")
            };
            if src_n == 1 {
                // float to float: a pass-through (MaterialX makes an extract, which has no
                // float variant).
                self.recategorize(node, "dot");
                nodedef = format!("ND_dot_{dest}");
            } else {
                self.recategorize(node, "extract");
                self.set_input_value(node, "index", "integer", &i.to_string(), node);
                nodedef = format!("ND_extract_{src}");
            }
        } else if src != dest && CONVERT_PATTERNS.contains(&(channels.as_str(), src_n)) {
            self.recategorize(node, "convert");
            nodedef = format!("ND_convert_{src}_{dest}");
        } else {
            let combine = format!("combine{dest_n}");
            self.recategorize(node, &combine);
            nodedef = format!("ND_{combine}_{dest}");
            let separate = if src_n == 1 {
                None
            } else {
                let name = self.unique(graph, "separate");
                let mut s = self.make(&format!("separate{src_n}"), &name, node);
                s.set_attr("type", "multioutput");
                let s = self.add(graph, s, Some(node));
                let si = self.add_input(s, "in", &src, input);
                self.copy_attrs(input, si, &[]);
                Some(name)
            };
            let letters: &[u8] = if src.starts_with("color") {
                b"rgba"
            } else {
                b"xyzw"
            };
            for (k, c) in plan.iter().enumerate() {
                let cin = self.add_input(node, &format!("in{}", k + 1), "float", node);
                match (c, &separate) {
                    (Chan::Const(v), _) => self.set(cin, "value", v),
                    (Chan::Index(i), Some(s)) => {
                        self.set(cin, "nodename", s);
                        self.set(cin, "output", &format!("out{}", letters[*i] as char));
                    }
                    (Chan::Index(_), None) => self.copy_attrs(input, cin, &["type"]),
                }
            }
            self.remove(input);
        }
        if let Some(c) = ch_input {
            self.remove(c);
        }
        if had_nodedef {
            self.set(node, "nodedef", &nodedef);
        }
    }

    /// A `layer` whose top is a `thin_film_bsdf`: the thin film becomes inputs of the
    /// dielectric and generalized_schlick BSDFs of the base, and the layer is bypassed.
    fn thin_film_layer(&mut self, layer: ElemId) {
        let Some(top) = self
            .input(layer, "top")
            .and_then(|t| self.connected_node(t))
        else {
            return;
        };
        if self.cat(top) != "thin_film_bsdf" {
            return;
        }
        let base = self
            .input(layer, "base")
            .and_then(|b| self.connected_node(b));
        let Some(base) = base else {
            self.fail(
                layer,
                "a thin_film_bsdf layered over something that is not a node of the same graph cannot be upgraded",
            );
            return;
        };
        let graph = self.parent(layer).expect("node has a parent");
        // The BSDFs upstream of base, base included.
        let mut seen = HashSet::new();
        let mut stack = vec![base];
        while let Some(n) = stack.pop() {
            if !seen.insert(n) {
                continue;
            }
            if matches!(self.cat(n), "dielectric_bsdf" | "generalized_schlick_bsdf") {
                for (from, to, default) in [
                    ("thickness", "thinfilm_thickness", "1000"),
                    ("ior", "thinfilm_ior", "1.5"),
                ] {
                    let dst = match self.input(n, to) {
                        Some(d) => d,
                        None => self.add_input(n, to, "float", top),
                    };
                    match self.input(top, from) {
                        Some(src) => self.copy_attrs(src, dst, &["type"]),
                        None => self.set(dst, "value", default),
                    }
                }
            }
            for i in self.kids_of(n, "input") {
                if let Some(up) = self.connected_node(i) {
                    stack.push(up);
                }
            }
        }
        let layer_name = self.name(layer);
        let base_name = self.name(base);
        for p in self.downstream_ports(graph, &layer_name) {
            self.set(p, "nodename", &base_name);
        }
        self.remove(layer);
        let top_name = self.name(top);
        if self.downstream_ports(graph, &top_name).is_empty() {
            self.remove(top);
        }
    }

    /// A vector3 `radius` of `subsurface_bsdf` is color3 from 1.39 on.
    fn subsurface_radius(&mut self, node: ElemId) {
        let Some(radius) = self.input(node, "radius") else {
            return;
        };
        if self.type_of(radius) != "vector3" {
            return;
        }
        let graph = self.parent(node).expect("node has a parent");
        let name = self.unique(graph, "convert");
        let mut c = self.make("convert", &name, radius);
        c.set_attr("type", "color3");
        let c = self.add(graph, c, None);
        let ci = self.add_input(c, "in", "vector3", radius);
        self.copy_attrs(radius, ci, &[]);
        for a in ["value", "nodegraph", "output", "interfacename"] {
            self.del(radius, a);
        }
        self.set(radius, "type", "color3");
        self.set(radius, "nodename", &name);
    }

    /// 1.39's normalmap has no `space` input; an object-space map becomes
    /// `normalize(in * 2 - 1)`.
    fn normalmap(&mut self, node: ElemId) {
        if self.attr(node, "nodedef") == Some("ND_normalmap") {
            self.set(node, "nodedef", "ND_normalmap_float");
        }
        let Some(space) = self.input(node, "space") else {
            return;
        };
        if self.is_connected(space) {
            self.fail(
                space,
                "a connected normalmap 'space' input cannot be upgraded",
            );
            return;
        }
        if self.attr(space, "value") == Some("object") {
            let graph = self.parent(node).expect("node has a parent");
            let mname = self.unique(graph, "multiply");
            let mut m = self.make("multiply", &mname, node);
            m.set_attr("type", "vector3");
            let m = self.add(graph, m, None);
            let in1 = self.add_input(m, "in1", "vector3", node);
            match self.input(node, "in") {
                Some(src) => self.copy_attrs(src, in1, &["type"]),
                None => self.set(in1, "value", "0.5, 0.5, 1.0"),
            }
            self.set_input_value(m, "in2", "float", "2", node);
            let sname = self.unique(graph, "subtract");
            let mut s = self.make("subtract", &sname, node);
            s.set_attr("type", "vector3");
            let s = self.add(graph, s, None);
            let sin1 = self.add_input(s, "in1", "vector3", node);
            self.set(sin1, "nodename", &mname);
            self.set_input_value(s, "in2", "float", "1", node);
            let had_nodedef = self.has(node, "nodedef");
            self.recategorize(node, "normalize");
            for i in self.kids_of(node, "input") {
                self.remove(i);
            }
            let ni = self.add_input(node, "in", "vector3", node);
            self.set(ni, "nodename", &sname);
            if had_nodedef {
                self.set(node, "nodedef", "ND_normalize_vector3");
            }
        } else {
            self.remove(space);
        }
    }
}
