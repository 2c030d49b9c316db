//! MaterialX materials as the renderer's [`Shade`]: each material an object uses is compiled
//! once (one native closure, or the f32 interpreter for differential renders), built with
//! [`BuildOptions::shader_inputs`] so that the inputs of its opaque surface shader are its
//! outputs, and read into [`SurfaceInputs`] at every hit.
//!
//! Only what the scene needs is touched: documents are loaded when an object's material
//! names them, only the materials objects use are built and compiled, the IR holds only the
//! nodes those materials reach, and the texture store decodes a file the first time a
//! compiled material samples it. Texture names are looked up in the document's folder, then
//! in the folders of the files it includes (their names are relative to those), then in the
//! search paths. [`Materials::summary`] counts each against the documents.
//!
//! How each shader's inputs become [`SurfaceInputs`] (inputs a document leaves out take the
//! shader's defaults, which the IR carries):
//!
//! | shader | base_color | metalness | roughness | specular | ior | normal | emission | opacity |
//! |---|---|---|---|---|---|---|---|---|
//! | `standard_surface` | `base * base_color` | `metalness` | `specular_roughness` | `specular` | `specular_IOR` | `normal` | `emission * emission_color` | mean of `opacity` |
//! | `open_pbr_surface` | `base_weight * base_color` | `base_metalness` | `specular_roughness` | `specular_weight` | `specular_ior` | `geometry_normal` | `emission_luminance / 1000 * emission_color` (nits to the renderer's unit) | `geometry_opacity` |
//! | `gltf_pbr` | `base_color` | `metallic` | `roughness` | `specular` | `ior` | `normal` | `emissive_strength * emissive` | `alpha` by `alpha_mode` (0 opaque, 1 `alpha >= alpha_cutoff`, 2 `alpha`) |
//! | `UsdPreviewSurface` | `diffuseColor` | `metallic` | `roughness` | 1 | `ior` | `normal` (tangent space, mapped by the hit's frame) | `emissiveColor` | `opacity`, 0 below `opacityThreshold` when that is positive |
//! | `surface_unlit` | | | | | | | the shader's color (exact) | 1 - mean of its transparency |

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use mxjit::ShadingContext;

use super::{Shade, SurfaceInputs};
use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::Document;
use mxjit::front::LoadOptions;
use mxjit::interp::Interp;
use mxjit::ir::{BuildOptions, Graph, Request};
use mxjit::library::Library;
use mxjit::texture::TextureStore;
use mxjit::types::Type;

/// How materials are evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Engine {
    /// Native code (Cranelift, `OptLevel::Speed`).
    Jit,
    /// `Interp::<f32>`, for renders that must equal the JIT's bit for bit (slow: an
    /// interpreter is set up per call).
    Interp,
}

/// What the scene's materials cost, against what their documents hold.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// Documents loaded.
    pub documents: usize,
    /// Materials (`surfacematerial` and other material nodes) in those documents.
    pub materials_in_documents: usize,
    /// Materials compiled (those objects use).
    pub materials_compiled: usize,
    /// Node instances in those documents (top level and in nodegraphs).
    pub nodes_in_documents: usize,
    /// Document node instances the compiled materials compute (an IR node named by the
    /// instance or by a node of its nodegraph implementation; folded constants and
    /// unreached nodes are not counted).
    pub nodes_reached: usize,
    /// IR nodes of the compiled materials (stdlib nodegraphs flattened, derivative
    /// subgraphs of bump and texture nodes included).
    pub nodes_compiled: usize,
    /// Distinct texture file names the documents' `filename` inputs give.
    pub textures_referenced: usize,
    /// Texture files decoded so far (a file is decoded when first sampled).
    pub textures_decoded: u64,
    /// Milliseconds spent building and compiling.
    pub compile_ms: f64,
}

/// Loads and compiles the materials a scene uses (the renderer's loader callback).
pub struct Materials {
    base: Library,
    load: LoadOptions,
    search_paths: Vec<PathBuf>,
    engine: Engine,
    /// Each document with its library and its texture store (searching the document's
    /// folder, the folders of the files it includes, then the search paths).
    docs: HashMap<PathBuf, (Arc<Document>, Library, Arc<TextureStore>)>,
    /// Per document, the node instance paths and whether a compiled material reached each.
    reached: HashMap<PathBuf, HashMap<String, bool>>,
    compiled: HashMap<(PathBuf, String), Arc<dyn Shade>>,
    summary: Summary,
}

impl Materials {
    /// Materials resolved against `base` (normally [`Library::stdlib`], which embeds the
    /// pbr shader interfaces), with texture files found through `search_paths` as well as
    /// each document's folder.
    pub fn new(base: Library, engine: Engine, search_paths: Vec<PathBuf>) -> Materials {
        Materials {
            base,
            load: LoadOptions {
                search_paths: search_paths.clone(),
                ..Default::default()
            },
            search_paths,
            engine,
            docs: HashMap::new(),
            reached: HashMap::new(),
            compiled: HashMap::new(),
            summary: Summary::default(),
        }
    }

    /// The material `name` of the document at `path`, compiled on first use.
    pub fn load(&mut self, path: &Path, name: &str) -> Result<Arc<dyn Shade>, String> {
        let key = (path.to_path_buf(), name.to_string());
        if let Some(s) = self.compiled.get(&key) {
            return Ok(s.clone());
        }
        let start = Instant::now();
        if !self.docs.contains_key(path) {
            let doc =
                Arc::new(mxjit::front::load_file(path, &self.load).map_err(|e| e.to_string())?);
            let lib = self.base.for_document(&doc).map_err(|e| e.to_string())?;
            self.summary.documents += 1;
            self.summary.materials_in_documents += mxjit::resolve::outputs(&doc)
                .iter()
                .filter(|o| {
                    let e = doc.get(o.elem);
                    e.attr("type") == Some("material") && e.category != "output"
                })
                .count();
            let instances = mxjit::resolve::node_instances(&doc);
            self.summary.nodes_in_documents += instances.len();
            self.reached.insert(
                path.to_path_buf(),
                instances.iter().map(|id| (doc.path(*id), false)).collect(),
            );
            self.summary.textures_referenced += texture_names(&doc);
            // An included document's texture names are relative to its own folder.
            let mut search = include_dirs(path, 8);
            search.extend(self.search_paths.iter().cloned());
            let store = TextureStore::new(mxjit::texture::StoreOptions {
                search_paths: search,
                ..Default::default()
            });
            self.docs.insert(path.to_path_buf(), (doc, lib, store));
        }
        let (doc, lib, store) = &self.docs[path];
        let opts = BuildOptions {
            shader_inputs: true,
            ..Default::default()
        };
        let g = mxjit::ir::build(lib, doc, &Request::Paths(vec![name.to_string()]), &opts)
            .map_err(|e| e.to_string())?;
        let kind = shader_kind(&g, name)?;
        let eval = match self.engine {
            Engine::Jit => {
                let bound = mxjit::texture::bind(&g, store).map_err(|e| e.to_string())?;
                Eval::Jit(
                    CompiledMaterial::compile_bound(&g, OptLevel::Speed, &bound)
                        .map_err(|e| e.to_string())?,
                )
            }
            Engine::Interp => {
                // Fail now rather than at the first hit.
                Interp::<f32>::with_store(&g, store).map_err(|e| e.to_string())?;
                Eval::Interp(Arc::new(g.clone()), store.clone())
            }
        };
        let layout = match &eval {
            Eval::Jit(cm) => Layout::of_slots(cm.outputs(), name, kind),
            Eval::Interp(..) => Layout::of(&g, name, kind),
        };
        self.summary.materials_compiled += 1;
        self.summary.nodes_compiled += g.nodes.len();
        if let Some(r) = self.reached.get_mut(path) {
            for n in &g.nodes {
                // `instance/inner...` names a node of an implementation: its instance.
                let mut name: &str = &n.name;
                loop {
                    if let Some(seen) = r.get_mut(name) {
                        if !*seen {
                            *seen = true;
                            self.summary.nodes_reached += 1;
                        }
                        break;
                    }
                    match name.rfind('/') {
                        Some(k) => name = &name[..k],
                        None => break,
                    }
                }
            }
        }
        self.summary.compile_ms += start.elapsed().as_secs_f64() * 1e3;
        let s: Arc<dyn Shade> = Arc::new(MxShade { kind, eval, layout });
        self.compiled.insert(key, s.clone());
        Ok(s)
    }

    /// The counts so far (textures decoded as of now).
    pub fn summary(&self) -> Summary {
        Summary {
            textures_decoded: self.docs.values().map(|d| d.2.stats().decoded).sum(),
            ..self.summary.clone()
        }
    }
}

/// The folders of the files `path` includes (`xi:include href`), recursively to `depth`.
fn include_dirs(path: &Path, depth: usize) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = vec![];
    let (Some(dir), Ok(text)) = (path.parent(), std::fs::read_to_string(path)) else {
        return out;
    };
    if depth == 0 {
        return out;
    }
    for part in text.split("<xi:include").skip(1) {
        let Some(rest) = part.split("href=\"").nth(1) else {
            continue;
        };
        let Some(href) = rest.split('"').next() else {
            continue;
        };
        let inc = dir.join(href);
        if let Some(d) = inc.parent() {
            if d != dir && !out.iter().any(|o| o == d) {
                out.push(d.to_path_buf());
            }
        }
        for d in include_dirs(&inc, depth - 1) {
            if !out.contains(&d) {
                out.push(d);
            }
        }
    }
    out
}

/// Distinct non-empty `filename` values in a document.
fn texture_names(doc: &Document) -> usize {
    let mut names = std::collections::HashSet::new();
    for id in doc.descendants(Document::ROOT) {
        let e = doc.get(id);
        if e.category == "input" && e.attr("type") == Some("filename") {
            if let Some(v) = e.attr_nonempty("value") {
                names.insert(v.to_string());
            }
        }
    }
    names.len()
}

/// Which shader a material's surface is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    StandardSurface,
    OpenPbr,
    Gltf,
    UsdPreview,
    /// A shader the stdlib computes (`surface_unlit`, a mix or conversion of it): the
    /// material's own color and transparency.
    Computed,
}

fn shader_kind(g: &Graph, name: &str) -> Result<Kind, String> {
    let has = |input: &str| {
        g.outputs
            .iter()
            .any(|o| o.name == format!("{name}/{input}"))
    };
    let nodedef = g.nodes.iter().find_map(|n| match &n.expr {
        mxjit::ir::Expr::Opaque { nodedef, .. } if mxjit::library::is_closure(&n.ty) => {
            Some(nodedef.to_string())
        }
        _ => None,
    });
    Ok(match nodedef.as_deref() {
        None => Kind::Computed,
        Some(n) if n.starts_with("ND_standard_surface") => Kind::StandardSurface,
        Some(n) if n.starts_with("ND_open_pbr_surface") => Kind::OpenPbr,
        Some(n) if n.starts_with("ND_gltf_pbr") => Kind::Gltf,
        Some(n) if n.starts_with("ND_UsdPreviewSurface") => Kind::UsdPreview,
        Some(n) if has("base_color") => {
            return Err(format!(
                "{name}: shader {n} is not one the renderer maps (standard_surface, open_pbr_surface, gltf_pbr, UsdPreviewSurface)"
            ))
        }
        Some(n) => return Err(format!("{name}: shader {n} is not one the renderer maps")),
    })
}

/// Where an output's words are in the result buffer: (offset, lanes).
type Slot = Option<(usize, usize)>;

// The roles of a shader's inputs in `SurfaceInputs`, indices into `Layout::roles`.
const BASE_COLOR: usize = 0;
const BASE_WEIGHT: usize = 1;
const METALNESS: usize = 2;
const ROUGHNESS: usize = 3;
const SPECULAR: usize = 4;
const IOR: usize = 5;
const NORMAL: usize = 6;
const EMISSION_COLOR: usize = 7;
const EMISSION_WEIGHT: usize = 8;
const OPACITY: usize = 9;
const ALPHA_MODE: usize = 10;
const THRESHOLD: usize = 11;
const ROLES: usize = 12;

/// The input of each role, per shader ("" where it has none): the table of the module docs.
fn role_inputs(kind: Kind) -> [&'static str; ROLES] {
    match kind {
        Kind::StandardSurface => [
            "base_color",
            "base",
            "metalness",
            "specular_roughness",
            "specular",
            "specular_IOR",
            "normal",
            "emission_color",
            "emission",
            "opacity",
            "",
            "",
        ],
        Kind::OpenPbr => [
            "base_color",
            "base_weight",
            "base_metalness",
            "specular_roughness",
            "specular_weight",
            "specular_ior",
            "geometry_normal",
            "emission_color",
            "emission_luminance",
            "geometry_opacity",
            "",
            "",
        ],
        Kind::Gltf => [
            "base_color",
            "",
            "metallic",
            "roughness",
            "specular",
            "ior",
            "normal",
            "emissive",
            "emissive_strength",
            "alpha",
            "alpha_mode",
            "alpha_cutoff",
        ],
        Kind::UsdPreview => [
            "diffuseColor",
            "",
            "metallic",
            "roughness",
            "",
            "ior",
            "normal",
            "emissiveColor",
            "",
            "opacity",
            "",
            "opacityThreshold",
        ],
        Kind::Computed => [""; ROLES],
    }
}

/// Where the material's own words and each role's shader input are in the result buffer,
/// resolved once when the material is compiled (nothing is looked up by name at a hit).
struct Layout {
    own: Slot,
    roles: [Slot; ROLES],
    lanes: usize,
}

impl Layout {
    /// The compiled material's own layout.
    fn of_slots(slots: &[mxjit::codegen::OutputSlot], name: &str, kind: Kind) -> Layout {
        Layout::from_words(
            name,
            kind,
            slots.iter().map(|s| (s.name.as_str(), s.offset, s.lanes)),
        )
    }

    fn from_words<'a>(
        name: &str,
        kind: Kind,
        outputs: impl Iterator<Item = (&'a str, usize, usize)>,
    ) -> Layout {
        let prefix = format!("{name}/");
        let inputs = role_inputs(kind);
        let mut l = Layout {
            own: None,
            roles: [None; ROLES],
            lanes: 0,
        };
        for (n, offset, lanes) in outputs {
            if n == name {
                l.own = Some((offset, lanes));
            } else if let Some(input) = n.strip_prefix(&prefix) {
                for (role, want) in inputs.iter().enumerate() {
                    if !want.is_empty() && *want == input {
                        l.roles[role] = Some((offset, lanes));
                    }
                }
            }
            l.lanes = l.lanes.max(offset + lanes);
        }
        l
    }

    /// The same layout computed from the graph (for the interpreter).
    fn of(g: &Graph, name: &str, kind: Kind) -> Layout {
        let mut at = 0;
        let words: Vec<(&str, usize, usize)> = g
            .outputs
            .iter()
            .map(|o| {
                let n = words(&o.ty);
                at += n;
                (o.name.as_str(), at - n, n)
            })
            .collect();
        Layout::from_words(name, kind, words.into_iter())
    }

    /// Lanes of the input in `role` (empty when the shader has none).
    fn input<'a>(&self, w: &'a [f32], role: usize) -> &'a [f32] {
        match self.roles[role] {
            Some((o, n)) => &w[o..o + n],
            None => &[],
        }
    }

    fn f(&self, w: &[f32], role: usize, default: f32) -> f32 {
        self.input(w, role).first().copied().unwrap_or(default)
    }

    fn int(&self, w: &[f32], role: usize, default: i32) -> i32 {
        self.input(w, role)
            .first()
            .map(|x| x.to_bits() as i32)
            .unwrap_or(default)
    }

    fn v3(&self, w: &[f32], role: usize, default: [f32; 3]) -> [f32; 3] {
        match self.input(w, role) {
            [a, b, c, ..] => [*a, *b, *c],
            _ => default,
        }
    }

    /// The material's own words (a computed shader: color then transparency).
    fn own<'a>(&self, w: &'a [f32]) -> &'a [f32] {
        match self.own {
            Some((o, n)) => &w[o..o + n],
            None => &[],
        }
    }
}

/// The words an output of this type writes (the compiled material's layout).
fn words(ty: &Type) -> usize {
    match ty {
        t if t.is_shader() || *t == Type::Material => 6,
        Type::Integer | Type::Boolean => 1,
        t => t.lanes().unwrap_or(0),
    }
}

enum Eval {
    Jit(CompiledMaterial),
    Interp(Arc<Graph>, Arc<TextureStore>),
}

struct MxShade {
    kind: Kind,
    eval: Eval,
    layout: Layout,
}

fn scale(c: [f32; 3], k: f32) -> [f32; 3] {
    [c[0] * k, c[1] * k, c[2] * k]
}

impl MxShade {
    /// The interpreter's result words (the JIT's go to a buffer on the stack in `shade`).
    fn interp_words(&self, ctx: &ShadingContext) -> Vec<f32> {
        match &self.eval {
            Eval::Jit(cm) => {
                let mut buf = vec![0f32; cm.lanes()];
                cm.eval_into(ctx, &mut buf);
                buf
            }
            Eval::Interp(g, store) => {
                let mut out = vec![0f32; self.layout.lanes];
                let Ok(mut it) = Interp::<f32>::with_store(g, store) else {
                    return out;
                };
                let mut at = 0;
                for (v, o) in it.eval(ctx).iter().zip(&g.outputs) {
                    let n = words(&o.ty);
                    if let Some(w) = v.output_words() {
                        for (k, x) in w.into_iter().take(n).enumerate() {
                            out[at + k] = x;
                        }
                    }
                    at += n;
                }
                out
            }
        }
    }

    fn inputs(&self, ctx: &ShadingContext, w: &[f32]) -> SurfaceInputs {
        let l = &self.layout;
        let mut s = SurfaceInputs::default();
        let normal = || {
            let n = l.input(w, NORMAL);
            (n.len() >= 3).then(|| [n[0], n[1], n[2]])
        };
        match self.kind {
            Kind::StandardSurface => {
                s.base_color = scale(l.v3(w, BASE_COLOR, [0.8; 3]), l.f(w, BASE_WEIGHT, 1.0));
                s.metalness = l.f(w, METALNESS, 0.0);
                s.roughness = l.f(w, ROUGHNESS, 0.2);
                s.specular = l.f(w, SPECULAR, 1.0);
                s.ior = l.f(w, IOR, 1.5);
                s.normal = normal();
                s.emission = scale(
                    l.v3(w, EMISSION_COLOR, [1.0; 3]),
                    l.f(w, EMISSION_WEIGHT, 0.0),
                );
                let o = l.v3(w, OPACITY, [1.0; 3]);
                s.opacity = (o[0] + o[1] + o[2]) / 3.0;
            }
            Kind::OpenPbr => {
                s.base_color = scale(l.v3(w, BASE_COLOR, [0.8; 3]), l.f(w, BASE_WEIGHT, 1.0));
                s.metalness = l.f(w, METALNESS, 0.0);
                s.roughness = l.f(w, ROUGHNESS, 0.3);
                s.specular = l.f(w, SPECULAR, 1.0);
                s.ior = l.f(w, IOR, 1.5);
                s.normal = normal();
                s.emission = scale(
                    l.v3(w, EMISSION_COLOR, [1.0; 3]),
                    l.f(w, EMISSION_WEIGHT, 0.0) / 1000.0,
                );
                s.opacity = l.f(w, OPACITY, 1.0);
            }
            Kind::Gltf => {
                s.base_color = l.v3(w, BASE_COLOR, [1.0; 3]);
                s.metalness = l.f(w, METALNESS, 1.0);
                s.roughness = l.f(w, ROUGHNESS, 1.0);
                s.specular = l.f(w, SPECULAR, 1.0);
                s.ior = l.f(w, IOR, 1.5);
                s.normal = normal();
                s.emission = scale(
                    l.v3(w, EMISSION_COLOR, [0.0; 3]),
                    l.f(w, EMISSION_WEIGHT, 1.0),
                );
                let alpha = l.f(w, OPACITY, 1.0);
                s.opacity = match l.int(w, ALPHA_MODE, 0) {
                    1 => (alpha >= l.f(w, THRESHOLD, 0.5)) as u8 as f32,
                    2 => alpha,
                    _ => 1.0,
                };
            }
            Kind::UsdPreview => {
                s.base_color = l.v3(w, BASE_COLOR, [0.18; 3]);
                s.metalness = l.f(w, METALNESS, 0.0);
                s.roughness = l.f(w, ROUGHNESS, 0.5);
                s.specular = 1.0;
                s.ior = l.f(w, IOR, 1.5);
                // A tangent-space normal: (T, B, N) of the hit.
                let t = l.v3(w, NORMAL, [0.0, 0.0, 1.0]);
                let (tw, bw, nw) = (ctx.tangent_world, ctx.bitangent_world, ctx.normal_world);
                s.normal = Some([0, 1, 2].map(|k| tw[k] * t[0] + bw[k] * t[1] + nw[k] * t[2]));
                s.emission = l.v3(w, EMISSION_COLOR, [0.0; 3]);
                let o = l.f(w, OPACITY, 1.0);
                let th = l.f(w, THRESHOLD, 0.0);
                s.opacity = if th > 0.0 && o < th { 0.0 } else { o };
            }
            Kind::Computed => {
                let own = l.own(w);
                if own.len() >= 6 {
                    s.emission = [own[0], own[1], own[2]];
                    s.opacity = 1.0 - (own[3] + own[4] + own[5]) / 3.0;
                }
                s.unlit = true;
            }
        }
        s
    }
}

impl Shade for MxShade {
    fn shade_batch(&self, ctxs: &[ShadingContext], out: &mut [SurfaceInputs]) {
        match &self.eval {
            Eval::Jit(cm) if cm.has_batch_function() && cm.lanes() > 0 => {
                let lanes = cm.lanes();
                let mut buf = vec![0f32; ctxs.len() * lanes];
                cm.eval_batch(ctxs, &mut buf);
                for ((c, o), w) in ctxs.iter().zip(out).zip(buf.chunks_exact(lanes)) {
                    *o = self.inputs(c, w);
                }
            }
            _ => {
                for (c, o) in ctxs.iter().zip(out) {
                    *o = self.shade(c);
                }
            }
        }
    }

    fn shade(&self, ctx: &ShadingContext) -> SurfaceInputs {
        match &self.eval {
            // No allocation per hit for the usual result sizes.
            Eval::Jit(cm) if cm.lanes() <= 256 => {
                let mut buf = [0f32; 256];
                cm.eval_into(ctx, &mut buf);
                self.inputs(ctx, &buf[..cm.lanes()])
            }
            _ => {
                let w = self.interp_words(ctx);
                self.inputs(ctx, &w)
            }
        }
    }
}

/// The summary a render prints: what the scene's materials cost against their documents,
/// and how much of the render the material closures took.
pub fn summary_line(m: &Summary, stats: &super::RenderStats) -> String {
    let wall = stats.wall_time.as_secs_f64();
    let share = if wall > 0.0 && stats.threads > 0 {
        stats.shade_time.as_secs_f64() / (wall * stats.threads as f64)
    } else {
        0.0
    };
    format!(
        "documents {}; materials {} in documents, {} compiled; nodes {} in documents, {} of them compiled ({} IR nodes); textures {} referenced, {} decoded; compile {:.1} ms; material closures {:.1}% of render time ({} calls, {:.2} M calls/s)",
        m.documents,
        m.materials_in_documents,
        m.materials_compiled,
        m.nodes_in_documents,
        m.nodes_reached,
        m.nodes_compiled,
        m.textures_referenced,
        m.textures_decoded,
        m.compile_ms,
        share * 100.0,
        stats.shade_calls,
        if wall > 0.0 { stats.shade_calls as f64 / wall / 1e6 } else { 0.0 },
    )
}

/// Loads the scene at `path` with its materials compiled by `materials`, and renders it.
pub fn render_file(
    path: &Path,
    materials: &mut Materials,
    opts: &super::RenderOptions,
) -> Result<(super::RenderOutput, Summary), String> {
    let scene = super::load_scene(path, &mut |doc, name| materials.load(doc, name))
        .map_err(|e| e.to_string())?;
    let out = super::render(&scene, opts);
    Ok((out, materials.summary()))
}
