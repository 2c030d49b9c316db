//! The scene file: a line-based text format, and its loader.
//!
//! One statement per line. Tokens are separated by blanks; a token that holds blanks is
//! written in double quotes (`"my file.obj"`, no escapes). `#` starts a comment that runs to
//! the end of the line (outside quotes). Statements may come in any order; a material may
//! be declared after the objects that use it. Relative paths resolve against the scene
//! file's folder. Numbers are decimal (`1`, `-0.5`, `2e-3`); counts are non-negative
//! integers.
//!
//! ```text
//! # A sphere on a floor under a quad light and a sky.
//! camera position 0 1.5 5  look_at 0 0.8 0  up 0 1 0  fov 35  width 320  height 240
//! samples 64
//! seed 1
//! max_depth 6
//! environment file sky.hdr  intensity 1.5  rotation 90
//!
//! material ground  materials/ground.mtlx  M_ground
//! material gold    materials/metals.mtlx  M_gold
//! material spare   materials/metals.mtlx  M_silver   # no object uses it: never loaded
//!
//! quad   material ground  size 10 10  rotate 1 0 0 -90
//! sphere material gold    radius 0.8  translate 0 0.8 0
//! mesh   material ground  file "models/tea pot.obj"  scale 0.5  rotate 0 1 0 30  translate 1.5 0 0
//! light  quad  size 2 2  radiance 8 8 8  rotate 1 0 0 90  translate 0 4 0
//! ```
//!
//! # Statements
//!
//! | statement | meaning |
//! |---|---|
//! | `camera OPTIONS` | the pinhole camera, exactly once: `position X Y Z` and `look_at X Y Z` (required), `up X Y Z` (default `0 1 0`), `fov DEGREES` (vertical field of view, default 45), `width N`, `height N` (image size in pixels, 1 to 32768, default 256 x 256) |
//! | `samples N` | samples per pixel (default 16, at least 1) |
//! | `seed S` | the random seed (default 0) |
//! | `max_depth D` | the number of times a path may scatter (default 8; 1 is direct lighting only, 0 shows emission and the environment only) |
//! | `material NAME DOCUMENT MATERIAL` | declares `NAME` as the material `MATERIAL` of the MaterialX document `DOCUMENT` |
//! | `sphere material NAME [radius R] TRANSFORMS` | a sphere of radius `R` (default 1) about the object's origin |
//! | `quad material NAME [size W H] TRANSFORMS` | the rectangle `[-W/2, W/2] x [-H/2, H/2]` (default 1 x 1) of the object's xy plane, facing +z |
//! | `mesh material NAME file PATH TRANSFORMS` | the triangles of a Wavefront OBJ file (every model in it; faces are triangulated; its .mtl materials are ignored) |
//! | `light quad [size W H] radiance R G B [two_sided] TRANSFORMS` | a quad area light (the quad of `quad`) emitting radiance `R G B` from its +z side, or from both sides with `two_sided` |
//! | `environment color R G B [intensity K]` | a constant environment |
//! | `environment file PATH [intensity K] [rotation DEGREES]` | a latitude-longitude environment map (`.exr` through the exr crate, its first RGBA layer; `.hdr` through the image crate, which also reads the other formats it was built with, their values taken as linear), scaled by `K` (default 1), rotated about +y by `DEGREES` (default 0) (see below) |
//!
//! At most one `environment` (none: black). Options of a statement may come in any order
//! and each at most once, except the transform operations, which may repeat:
//!
//! * `translate X Y Z`
//! * `rotate AX AY AZ DEGREES`: about the axis (AX, AY, AZ), counter-clockwise looking
//!   down the axis toward the origin (right-handed); `rotate 1 0 0 -90` turns +z into +y
//!   (a floor quad), `rotate 1 0 0 90` turns it into -y (a ceiling light)
//! * `scale S` or `scale X Y Z` (no zero factor)
//!
//! They apply in the order written: the first is applied to the object first.
//!
//! # Geometry conventions
//!
//! Y is up. A sphere's uv: `u = phi / 2pi` with `phi = atan2(-z, x)` (object space, so the
//! +phi tangent points along +x at the point facing +z), `v = theta / pi` from the bottom
//! pole (-y) to the top. A quad's uv runs from (0, 0) at its (-W/2, -H/2) corner to (1, 1);
//! its tangent is +x, its bitangent +y. A mesh's tangent follows its uvs (dP/du made
//! orthogonal to the normal, the bitangent on the side of dP/dv); a mesh without uvs has uv
//! (0, 0) and an arbitrary tangent frame. A mesh's normals are interpolated where the
//! file has them for every vertex of a model, else the faces are flat.
//!
//! # The environment map
//!
//! A direction `d` (y up) is rotated by `-rotation` about +y, then looked up at
//! `u = 0.5 + atan2(d.x, -d.z) / 2pi` (the map's middle column looks down -z, +x is a
//! quarter of the width to its right) and `v = acos(d.y) / pi` (the top row looks straight
//! up), at the nearest texel (no filtering: the light sampling's density matches the
//! radiance exactly).
//!
//! # Materials
//!
//! [`load_scene`] calls its loader once per distinct pair of (resolved document path,
//! material name) that an object uses, in the order objects first use them; two names
//! declaring the same pair share one [`Shade`]. Declared materials that no object uses are
//! never loaded (a `light` has no material).
//!
//! # Errors
//!
//! Every error is a [`SceneError`] that names the file, line and column (1-based; the
//! column is a character column) and the statement's keyword; errors that concern the
//! file as a whole (it cannot be read; it has no camera) have line and column 0.

use std::collections::HashMap;
use std::fmt;
use std::fs::File;
use std::io::BufReader;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::env::Environment;
use super::geom::{Geometry, Mesh, Object, QuadLight, Shape};
use super::integrator::Camera;
use glam::{vec3, Affine3A, Vec3};

use super::math::{rotation, Transform};
use super::Shade;

/// An error of a scene file: where it is and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The scene file.
    pub file: PathBuf,
    /// The 1-based line (0: the file as a whole).
    pub line: usize,
    /// The 1-based character column (0: the file or line as a whole).
    pub column: usize,
    /// The statement's keyword (`sphere`, `camera`, ...; empty for the file as a whole).
    pub statement: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file.display(), self.message)
        } else if self.statement.is_empty() {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file.display(),
                self.line,
                self.column,
                self.message
            )
        } else {
            write!(
                f,
                "{}:{}:{}: {}: {}",
                self.file.display(),
                self.line,
                self.column,
                self.statement,
                self.message
            )
        }
    }
}

impl std::error::Error for SceneError {}

/// A material that the scene loaded: the document and material name passed to the loader.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneMaterial {
    /// The scene's names for this pair that objects use (in order of first use).
    pub names: Vec<String>,
    /// The document's path (resolved against the scene file's folder).
    pub document: PathBuf,
    /// The material's name in the document.
    pub material: String,
}

/// A loaded scene, ready for [`render`](super::render).
pub struct Scene {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// Samples per pixel.
    pub samples: u32,
    /// The random seed.
    pub seed: u64,
    /// The number of times a path may scatter.
    pub max_depth: u32,
    pub(crate) camera: Camera,
    pub(crate) geometry: Geometry,
    pub(crate) env: Environment,
    pub(crate) shaders: Vec<Arc<dyn Shade>>,
    materials: Vec<SceneMaterial>,
}

impl fmt::Debug for Scene {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Scene")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("samples", &self.samples)
            .field("seed", &self.seed)
            .field("max_depth", &self.max_depth)
            .field("objects", &self.geometry.objects.len())
            .field("lights", &self.geometry.lights.len())
            .field("primitives", &self.geometry.prim_count())
            .field("materials", &self.materials)
            .finish()
    }
}

impl Scene {
    /// The materials loaded, in the order the loader was called for them.
    pub fn materials(&self) -> &[SceneMaterial] {
        &self.materials
    }

    /// The number of objects (each model of a mesh file counts once).
    pub fn object_count(&self) -> usize {
        self.geometry.objects.len()
    }

    /// The number of quad lights.
    pub fn light_count(&self) -> usize {
        self.geometry.lights.len()
    }

    /// The number of primitives in the BVH (triangles, spheres, quads and lights).
    pub fn primitive_count(&self) -> usize {
        self.geometry.prim_count()
    }
}

/// The loader [`load_scene`] calls per material: (document path, material name) to a
/// [`Shade`], or a message.
pub type MaterialLoader<'a> = dyn FnMut(&Path, &str) -> Result<Arc<dyn Shade>, String> + 'a;

/// Reads and loads the scene file at `path`, calling `loader` once per distinct
/// (document, material) pair that an object uses (see the [module docs](self)).
pub fn load_scene(path: &Path, loader: &mut MaterialLoader) -> Result<Scene, SceneError> {
    let text = std::fs::read_to_string(path).map_err(|e| SceneError {
        file: path.to_path_buf(),
        line: 0,
        column: 0,
        statement: String::new(),
        message: format!("cannot read the scene: {e}"),
    })?;
    load_scene_str(&text, path, loader)
}

/// [`load_scene`] of a scene's text; `path` names it in errors, and relative paths in it
/// resolve against `path`'s folder.
pub fn load_scene_str(
    text: &str,
    path: &Path,
    loader: &mut MaterialLoader,
) -> Result<Scene, SceneError> {
    Parser::new(path).parse(text)?.load(loader)
}

#[derive(Clone, Debug)]
struct Tok {
    text: String,
    col: usize,
}

/// Splits a line into tokens (comments dropped, quotes removed).
fn tokenize(line: &str) -> Result<Vec<Tok>, (usize, String)> {
    let mut toks = vec![];
    let chars: Vec<char> = line.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c == '#' {
            break;
        } else if c == '"' {
            let start = i;
            i += 1;
            let mut s = String::new();
            while i < chars.len() && chars[i] != '"' {
                s.push(chars[i]);
                i += 1;
            }
            if i >= chars.len() {
                return Err((start + 1, "unterminated quoted string".into()));
            }
            i += 1;
            toks.push(Tok {
                text: s,
                col: start + 1,
            });
        } else {
            let start = i;
            let mut s = String::new();
            while i < chars.len() && !chars[i].is_whitespace() && chars[i] != '#' && chars[i] != '"'
            {
                s.push(chars[i]);
                i += 1;
            }
            toks.push(Tok {
                text: s,
                col: start + 1,
            });
        }
    }
    Ok(toks)
}

/// The kind of value an option takes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Nums(usize),
    Count,
    Str,
    Flag,
}

#[derive(Clone, Debug)]
enum Val {
    Nums(Vec<f32>),
    Count(u64),
    Str(String),
    Flag,
}

/// A statement's options.
#[derive(Clone, Debug, Default)]
struct Opts {
    vals: HashMap<&'static str, (Val, usize)>,
    xf: Transform,
}

impl Opts {
    fn nums(&self, name: &str) -> Option<(&[f32], usize)> {
        match self.vals.get(name) {
            Some((Val::Nums(v), c)) => Some((v, *c)),
            _ => None,
        }
    }
    fn vec3(&self, name: &str) -> Option<(Vec3, usize)> {
        self.nums(name).map(|(v, c)| (vec3(v[0], v[1], v[2]), c))
    }
    fn num(&self, name: &str) -> Option<(f32, usize)> {
        self.nums(name).map(|(v, c)| (v[0], c))
    }
    fn count(&self, name: &str) -> Option<(u64, usize)> {
        match self.vals.get(name) {
            Some((Val::Count(v), c)) => Some((*v, *c)),
            _ => None,
        }
    }
    fn str(&self, name: &str) -> Option<(&str, usize)> {
        match self.vals.get(name) {
            Some((Val::Str(v), c)) => Some((v, *c)),
            _ => None,
        }
    }
    fn flag(&self, name: &str) -> bool {
        matches!(self.vals.get(name), Some((Val::Flag, _)))
    }
}

/// Where a statement is.
#[derive(Clone, Debug)]
struct Loc {
    line: usize,
    statement: &'static str,
}

#[derive(Clone, Debug)]
struct MaterialDecl {
    name: String,
    document: PathBuf,
    material: String,
    loc: Loc,
    /// Column of the document token.
    doc_col: usize,
}

#[derive(Clone, Debug)]
enum ObjKind {
    Sphere(f32),
    Quad(f32, f32),
    Mesh(PathBuf, usize),
}

#[derive(Clone, Debug)]
struct ObjDecl {
    kind: ObjKind,
    xf: Transform,
    material: String,
    /// Column of the material name.
    mat_col: usize,
    loc: Loc,
}

#[derive(Clone, Debug)]
enum EnvDecl {
    Color(Vec3, f32),
    File(PathBuf, f32, f32, usize),
}

/// A parsed scene before its files and materials are loaded.
struct Parsed {
    file: PathBuf,
    camera: Option<(Camera, usize, usize)>,
    samples: u32,
    seed: u64,
    max_depth: u32,
    materials: Vec<MaterialDecl>,
    objects: Vec<ObjDecl>,
    lights: Vec<QuadLight>,
    env: Option<(EnvDecl, Loc)>,
}

struct Parser {
    file: PathBuf,
    dir: PathBuf,
}

const TRANSFORM_OPS: [&str; 3] = ["translate", "rotate", "scale"];

impl Parser {
    fn new(path: &Path) -> Parser {
        Parser {
            file: path.to_path_buf(),
            dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
        }
    }

    fn err(&self, line: usize, col: usize, statement: &str, msg: impl Into<String>) -> SceneError {
        SceneError {
            file: self.file.clone(),
            line,
            column: col,
            statement: statement.to_string(),
            message: msg.into(),
        }
    }

    fn resolve(&self, p: &str) -> PathBuf {
        let p = Path::new(p);
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.dir.join(p)
        }
    }

    fn parse_f32(&self, t: &Tok, line: usize, stmt: &str, what: &str) -> Result<f32, SceneError> {
        match t.text.parse::<f32>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(self.err(
                line,
                t.col,
                stmt,
                format!("{what}: expected a number, found '{}'", t.text),
            )),
        }
    }

    fn parse_count(&self, t: &Tok, line: usize, stmt: &str, what: &str) -> Result<u64, SceneError> {
        t.text.parse::<u64>().map_err(|_| {
            self.err(
                line,
                t.col,
                stmt,
                format!(
                    "{what}: expected a non-negative integer, found '{}'",
                    t.text
                ),
            )
        })
    }

    /// Parses `toks[start..]` as options of `allowed` (plus transforms with `xf`).
    fn options(
        &self,
        toks: &[Tok],
        start: usize,
        line: usize,
        stmt: &'static str,
        allowed: &[(&'static str, Kind)],
        xf: bool,
    ) -> Result<Opts, SceneError> {
        let mut o = Opts::default();
        let mut i = start;
        let missing = |i: usize, name: &str, what: &str| {
            let col = toks
                .get(i - 1)
                .map_or(1, |t| t.col + t.text.chars().count());
            self.err(
                line,
                col,
                stmt,
                format!("'{name}' needs {what}, found the end of the line"),
            )
        };
        while i < toks.len() {
            let t = &toks[i];
            i += 1;
            if xf && TRANSFORM_OPS.contains(&t.text.as_str()) {
                let name = t.text.as_str();
                let want = if name == "rotate" { 4 } else { 3 };
                let mut nums = vec![];
                while nums.len() < want && i < toks.len() {
                    if name == "scale" && nums.len() == 1 && toks[i].text.parse::<f32>().is_err() {
                        break; // `scale S`
                    }
                    nums.push(self.parse_f32(&toks[i], line, stmt, name)?);
                    i += 1;
                }
                let ok = nums.len() == want || (name == "scale" && nums.len() == 1);
                if !ok {
                    let what = match name {
                        "rotate" => "4 numbers (axis x y z, degrees)",
                        "scale" => "1 or 3 numbers",
                        _ => "3 numbers",
                    };
                    return Err(missing(i, name, what));
                }
                let (m, inv) = match name {
                    "translate" => {
                        let v = vec3(nums[0], nums[1], nums[2]);
                        (
                            Affine3A::from_translation(v),
                            Affine3A::from_translation(-v),
                        )
                    }
                    "rotate" => {
                        let Some(axis) = vec3(nums[0], nums[1], nums[2]).try_normalize() else {
                            return Err(self.err(
                                line,
                                t.col,
                                stmt,
                                "'rotate' needs a nonzero axis",
                            ));
                        };
                        (rotation(axis, nums[3]), rotation(axis, -nums[3]))
                    }
                    _ => {
                        let s = if nums.len() == 1 {
                            Vec3::splat(nums[0])
                        } else {
                            vec3(nums[0], nums[1], nums[2])
                        };
                        if s.x == 0.0 || s.y == 0.0 || s.z == 0.0 {
                            return Err(self.err(
                                line,
                                t.col,
                                stmt,
                                "'scale' needs nonzero factors",
                            ));
                        }
                        (Affine3A::from_scale(s), Affine3A::from_scale(s.recip()))
                    }
                };
                o.xf = o.xf.then(m, inv);
                continue;
            }
            let Some(&(name, kind)) = allowed.iter().find(|(n, _)| *n == t.text) else {
                let mut names: Vec<&str> = allowed.iter().map(|(n, _)| *n).collect();
                if xf {
                    names.extend(TRANSFORM_OPS);
                }
                return Err(self.err(
                    line,
                    t.col,
                    stmt,
                    format!(
                        "unknown option '{}' (expected one of: {})",
                        t.text,
                        names.join(", ")
                    ),
                ));
            };
            if o.vals.contains_key(name) {
                return Err(self.err(line, t.col, stmt, format!("'{name}' given twice")));
            }
            let val = match kind {
                Kind::Flag => Val::Flag,
                Kind::Nums(n) => {
                    let mut v = vec![];
                    for _ in 0..n {
                        let Some(tok) = toks.get(i) else {
                            let what = if n == 1 {
                                "a number".to_string()
                            } else {
                                format!("{n} numbers")
                            };
                            return Err(missing(i, name, &what));
                        };
                        v.push(self.parse_f32(tok, line, stmt, name)?);
                        i += 1;
                    }
                    Val::Nums(v)
                }
                Kind::Count => {
                    let Some(tok) = toks.get(i) else {
                        return Err(missing(i, name, "an integer"));
                    };
                    i += 1;
                    Val::Count(self.parse_count(tok, line, stmt, name)?)
                }
                Kind::Str => {
                    let Some(tok) = toks.get(i) else {
                        return Err(missing(i, name, "a value"));
                    };
                    i += 1;
                    Val::Str(tok.text.clone())
                }
            };
            let col = if kind == Kind::Flag {
                t.col
            } else {
                toks[i - 1].col
            };
            let col = match kind {
                Kind::Nums(n) if n > 0 => toks[i - n].col,
                _ => col,
            };
            o.vals.insert(name, (val, col));
        }
        Ok(o)
    }

    fn parse(&self, text: &str) -> Result<Parsed, SceneError> {
        let mut p = Parsed {
            file: self.file.clone(),
            camera: None,
            samples: 16,
            seed: 0,
            max_depth: 8,
            materials: vec![],
            objects: vec![],
            lights: vec![],
            env: None,
        };
        let mut seen: HashMap<&'static str, usize> = HashMap::new();
        for (k, raw) in text.lines().enumerate() {
            let line = k + 1;
            let toks = tokenize(raw).map_err(|(col, m)| self.err(line, col, "", m))?;
            let Some(first) = toks.first() else {
                continue;
            };
            let kw_col = first.col;
            let stmt: &'static str = match first.text.as_str() {
                "camera" => "camera",
                "samples" => "samples",
                "seed" => "seed",
                "max_depth" => "max_depth",
                "material" => "material",
                "sphere" => "sphere",
                "quad" => "quad",
                "mesh" => "mesh",
                "light" => "light",
                "environment" => "environment",
                other => {
                    return Err(self.err(
                        line,
                        kw_col,
                        "",
                        format!(
                            "unknown statement '{other}' (expected camera, samples, seed, \
                             max_depth, material, sphere, quad, mesh, light or environment)"
                        ),
                    ))
                }
            };
            let loc = Loc {
                line,
                statement: stmt,
            };
            if matches!(
                stmt,
                "camera" | "samples" | "seed" | "max_depth" | "environment"
            ) {
                if let Some(prev) = seen.insert(stmt, line) {
                    return Err(self.err(
                        line,
                        kw_col,
                        stmt,
                        format!("given twice (first at line {prev})"),
                    ));
                }
            }
            let end_col = |toks: &[Tok]| toks.last().map_or(1, |t| t.col + t.text.chars().count());
            match stmt {
                "samples" | "seed" | "max_depth" => {
                    if toks.len() != 2 {
                        let col = toks.get(2).map_or_else(|| end_col(&toks), |t| t.col);
                        return Err(self.err(
                            line,
                            col,
                            stmt,
                            format!("expected '{stmt} N' (one integer)"),
                        ));
                    }
                    let n = self.parse_count(&toks[1], line, stmt, stmt)?;
                    match stmt {
                        "samples" => {
                            if n == 0 || n > u32::MAX as u64 {
                                return Err(self.err(
                                    line,
                                    toks[1].col,
                                    stmt,
                                    "needs at least 1 (and at most 2^32 - 1)",
                                ));
                            }
                            p.samples = n as u32;
                        }
                        "seed" => p.seed = n,
                        _ => {
                            if n > 10_000 {
                                return Err(self.err(line, toks[1].col, stmt, "at most 10000"));
                            }
                            p.max_depth = n as u32;
                        }
                    }
                }
                "camera" => {
                    let o = self.options(
                        &toks,
                        1,
                        line,
                        stmt,
                        &[
                            ("position", Kind::Nums(3)),
                            ("look_at", Kind::Nums(3)),
                            ("up", Kind::Nums(3)),
                            ("fov", Kind::Nums(1)),
                            ("width", Kind::Count),
                            ("height", Kind::Count),
                        ],
                        false,
                    )?;
                    let need = |name: &str| {
                        o.vec3(name).map(|(v, _)| v).ok_or_else(|| {
                            self.err(line, kw_col, stmt, format!("needs '{name} X Y Z'"))
                        })
                    };
                    let pos = need("position")?;
                    let at = need("look_at")?;
                    let (up, up_col) = o.vec3("up").unwrap_or((Vec3::Y, kw_col));
                    let (fov, fov_col) = o.num("fov").unwrap_or((45.0, kw_col));
                    if !(fov > 0.0 && fov < 180.0) {
                        return Err(self.err(
                            line,
                            fov_col,
                            stmt,
                            "'fov' must be in (0, 180) degrees",
                        ));
                    }
                    let mut size = [256usize; 2];
                    for (k, name) in ["width", "height"].iter().enumerate() {
                        if let Some((n, col)) = o.count(name) {
                            if n == 0 || n > 32_768 {
                                return Err(self.err(
                                    line,
                                    col,
                                    stmt,
                                    format!("'{name}' must be in 1..=32768"),
                                ));
                            }
                            size[k] = n as usize;
                        }
                    }
                    let Some(fwd) = (at - pos).try_normalize() else {
                        return Err(self.err(
                            line,
                            kw_col,
                            stmt,
                            "'look_at' must differ from 'position'",
                        ));
                    };
                    let Some(right) = fwd.cross(up).try_normalize() else {
                        return Err(self.err(
                            line,
                            up_col,
                            stmt,
                            "'up' must not be parallel to the view direction",
                        ));
                    };
                    let up = right.cross(fwd);
                    let tan_half = (fov.to_radians() * 0.5).tan();
                    p.camera = Some((
                        Camera {
                            pos,
                            fwd,
                            right,
                            up,
                            tan_half,
                        },
                        size[0],
                        size[1],
                    ));
                }
                "material" => {
                    if toks.len() != 4 {
                        let col = toks.get(4).map_or_else(|| end_col(&toks), |t| t.col);
                        return Err(self.err(
                            line,
                            col,
                            stmt,
                            "expected 'material NAME DOCUMENT MATERIAL'",
                        ));
                    }
                    let name = toks[1].text.clone();
                    if let Some(prev) = p.materials.iter().find(|m| m.name == name) {
                        return Err(self.err(
                            line,
                            toks[1].col,
                            stmt,
                            format!(
                                "material '{name}' declared twice (first at line {})",
                                prev.loc.line
                            ),
                        ));
                    }
                    p.materials.push(MaterialDecl {
                        name,
                        document: self.resolve(&toks[2].text),
                        material: toks[3].text.clone(),
                        loc,
                        doc_col: toks[2].col,
                    });
                }
                "sphere" | "quad" | "mesh" => {
                    let shape_opts: &[(&'static str, Kind)] = match stmt {
                        "sphere" => &[("material", Kind::Str), ("radius", Kind::Nums(1))],
                        "quad" => &[("material", Kind::Str), ("size", Kind::Nums(2))],
                        _ => &[("material", Kind::Str), ("file", Kind::Str)],
                    };
                    let o = self.options(&toks, 1, line, stmt, shape_opts, true)?;
                    let Some((mat, mat_col)) = o.str("material") else {
                        return Err(self.err(line, kw_col, stmt, "needs 'material NAME'"));
                    };
                    let kind = match stmt {
                        "sphere" => {
                            let (r, col) = o.num("radius").unwrap_or((1.0, kw_col));
                            if r <= 0.0 {
                                return Err(self.err(line, col, stmt, "'radius' must be positive"));
                            }
                            ObjKind::Sphere(r)
                        }
                        "quad" => {
                            let (w, h) = self.size(&o, line, stmt)?;
                            ObjKind::Quad(w, h)
                        }
                        _ => {
                            let Some((f, col)) = o.str("file") else {
                                return Err(self.err(line, kw_col, stmt, "needs 'file PATH'"));
                            };
                            ObjKind::Mesh(self.resolve(f), col)
                        }
                    };
                    p.objects.push(ObjDecl {
                        kind,
                        xf: o.xf,
                        material: mat.to_string(),
                        mat_col,
                        loc,
                    });
                }
                "light" => {
                    match toks.get(1) {
                        Some(t) if t.text == "quad" => {}
                        Some(t) => {
                            return Err(self.err(
                                line,
                                t.col,
                                stmt,
                                format!("unknown light shape '{}' (expected 'quad')", t.text),
                            ))
                        }
                        None => {
                            return Err(self.err(
                                line,
                                end_col(&toks),
                                stmt,
                                "expected 'light quad ...'",
                            ))
                        }
                    }
                    let o = self.options(
                        &toks,
                        2,
                        line,
                        stmt,
                        &[
                            ("size", Kind::Nums(2)),
                            ("radiance", Kind::Nums(3)),
                            ("two_sided", Kind::Flag),
                        ],
                        true,
                    )?;
                    let (w, h) = self.size(&o, line, stmt)?;
                    let Some((radiance, rcol)) = o.vec3("radiance") else {
                        return Err(self.err(line, kw_col, stmt, "needs 'radiance R G B'"));
                    };
                    if radiance.x < 0.0 || radiance.y < 0.0 || radiance.z < 0.0 {
                        return Err(self.err(line, rcol, stmt, "'radiance' must not be negative"));
                    }
                    let (p0, e1, e2, n) = quad_world(&o.xf, w, h);
                    let area = e1.cross(e2).length();
                    p.lights.push(QuadLight {
                        p0,
                        e1,
                        e2,
                        n,
                        area,
                        radiance,
                        two_sided: o.flag("two_sided"),
                    });
                }
                "environment" => {
                    let o = self.options(
                        &toks,
                        1,
                        line,
                        stmt,
                        &[
                            ("color", Kind::Nums(3)),
                            ("file", Kind::Str),
                            ("intensity", Kind::Nums(1)),
                            ("rotation", Kind::Nums(1)),
                        ],
                        false,
                    )?;
                    let intensity = o.num("intensity").map_or(1.0, |x| x.0);
                    let decl = match (o.vec3("color"), o.str("file")) {
                        (Some((c, col)), None) => {
                            if c.x < 0.0 || c.y < 0.0 || c.z < 0.0 {
                                return Err(self.err(
                                    line,
                                    col,
                                    stmt,
                                    "'color' must not be negative",
                                ));
                            }
                            if let Some((_, col)) = o.num("rotation") {
                                return Err(self.err(line, col, stmt, "'rotation' needs 'file'"));
                            }
                            EnvDecl::Color(c, intensity)
                        }
                        (None, Some((f, col))) => EnvDecl::File(
                            self.resolve(f),
                            intensity,
                            o.num("rotation").map_or(0.0, |x| x.0),
                            col,
                        ),
                        (Some(_), Some((_, col))) => {
                            return Err(self.err(
                                line,
                                col,
                                stmt,
                                "give 'color' or 'file', not both",
                            ))
                        }
                        (None, None) => {
                            return Err(self.err(
                                line,
                                kw_col,
                                stmt,
                                "needs 'color R G B' or 'file PATH'",
                            ))
                        }
                    };
                    if intensity < 0.0 {
                        let col = o.num("intensity").map_or(kw_col, |x| x.1);
                        return Err(self.err(line, col, stmt, "'intensity' must not be negative"));
                    }
                    p.env = Some((decl, loc));
                }
                _ => unreachable!("every statement keyword is matched above"),
            }
        }
        Ok(p)
    }

    /// The `size W H` option (default 1 x 1).
    fn size(&self, o: &Opts, line: usize, stmt: &str) -> Result<(f32, f32), SceneError> {
        match o.nums("size") {
            Some((v, col)) if v[0] <= 0.0 || v[1] <= 0.0 => {
                Err(self.err(line, col, stmt, "'size' must be positive"))
            }
            Some((v, _)) => Ok((v[0], v[1])),
            None => Ok((1.0, 1.0)),
        }
    }
}

/// The world-space corner, edges and unit normal of a `w` x `h` quad under `xf`.
fn quad_world(xf: &Transform, w: f32, h: f32) -> (Vec3, Vec3, Vec3, Vec3) {
    let p0 = xf.to_world.transform_point3(vec3(-0.5 * w, -0.5 * h, 0.0));
    let e1 = xf.to_world.transform_vector3(vec3(w, 0.0, 0.0));
    let e2 = xf.to_world.transform_vector3(vec3(0.0, h, 0.0));
    let nz = Vec3::Z;
    let n = xf.normal_to_world(nz).normalize_or(nz);
    (p0, e1, e2, n)
}

/// Loads the models of an OBJ file as meshes in world space.
fn load_obj(path: &Path, xf: &Transform) -> Result<Vec<Mesh>, String> {
    let file = File::open(path).map_err(|e| format!("cannot open '{}': {e}", path.display()))?;
    // `..Default::default()` covers the fields of tobj's optional features.
    #[allow(clippy::needless_update)]
    let opts = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let (models, _materials) = tobj::load_obj_buf(&mut BufReader::new(file), &opts, |_| {
        // The .mtl materials are not used.
        Ok((vec![], Default::default()))
    })
    .map_err(|e| format!("cannot load '{}': {e}", path.display()))?;
    let mut meshes = vec![];
    for m in models {
        let mesh = m.mesh;
        let nv = mesh.positions.len() / 3;
        let positions: Vec<Vec3> = mesh
            .positions
            .chunks_exact(3)
            .map(|p| xf.to_world.transform_point3(vec3(p[0], p[1], p[2])))
            .collect();
        let normals = (mesh.normals.len() == nv * 3).then(|| {
            mesh.normals
                .chunks_exact(3)
                .map(|n| {
                    let n = vec3(n[0], n[1], n[2]);
                    xf.normal_to_world(n).normalize_or(Vec3::ZERO)
                })
                .collect::<Vec<Vec3>>()
        });
        let uvs = (mesh.texcoords.len() == nv * 2).then(|| {
            mesh.texcoords
                .chunks_exact(2)
                .map(|t| [t[0], t[1]])
                .collect::<Vec<[f32; 2]>>()
        });
        let mut tris = Vec::with_capacity(mesh.indices.len() / 3);
        for t in mesh.indices.chunks_exact(3) {
            if t.iter().any(|&i| i as usize >= nv) {
                return Err(format!(
                    "'{}': model '{}' has a vertex index out of range",
                    path.display(),
                    m.name
                ));
            }
            tris.push([t[0], t[1], t[2]]);
        }
        if !positions.iter().all(|p| p.is_finite()) {
            return Err(format!(
                "'{}': model '{}' has a non-finite position",
                path.display(),
                m.name
            ));
        }
        if !tris.is_empty() {
            meshes.push(Mesh {
                positions,
                normals,
                uvs,
                tris,
            });
        }
    }
    if meshes.is_empty() {
        return Err(format!("'{}' has no triangles", path.display()));
    }
    Ok(meshes)
}

impl Parsed {
    fn err(&self, loc: &Loc, col: usize, msg: impl Into<String>) -> SceneError {
        SceneError {
            file: self.file.clone(),
            line: loc.line,
            column: col,
            statement: loc.statement.to_string(),
            message: msg.into(),
        }
    }

    fn load(self, loader: &mut MaterialLoader) -> Result<Scene, SceneError> {
        let Some((camera, width, height)) = self.camera.clone() else {
            return Err(SceneError {
                file: self.file.clone(),
                line: 0,
                column: 0,
                statement: String::new(),
                message: "the scene has no 'camera' statement".into(),
            });
        };
        // Every object's material is declared.
        let by_name: HashMap<&str, usize> = self
            .materials
            .iter()
            .enumerate()
            .map(|(i, m)| (m.name.as_str(), i))
            .collect();
        let mut decl_of = Vec::with_capacity(self.objects.len());
        for o in &self.objects {
            let Some(&d) = by_name.get(o.material.as_str()) else {
                return Err(self.err(
                    &o.loc,
                    o.mat_col,
                    format!("unknown material '{}'", o.material),
                ));
            };
            decl_of.push(d);
        }
        // Files first (geometry, environment), then materials.
        let mut objects = vec![];
        let mut pending: Vec<(Shape, Transform, usize)> = vec![]; // (shape, xf, decl)
        for (o, &d) in self.objects.iter().zip(&decl_of) {
            match &o.kind {
                ObjKind::Sphere(r) => pending.push((Shape::Sphere { radius: *r }, o.xf, d)),
                ObjKind::Quad(w, h) => {
                    let (p0, e1, e2, n) = quad_world(&o.xf, *w, *h);
                    pending.push((Shape::Quad { p0, e1, e2, n }, o.xf, d));
                }
                ObjKind::Mesh(path, col) => {
                    let meshes = load_obj(path, &o.xf).map_err(|m| self.err(&o.loc, *col, m))?;
                    pending.extend(meshes.into_iter().map(|m| (Shape::Mesh(m), o.xf, d)));
                }
            }
        }
        let env = match &self.env {
            None => Environment::default(),
            Some((EnvDecl::Color(c, k), _)) => Environment::constant(*c * *k),
            Some((EnvDecl::File(path, k, rot, col), loc)) => Environment::load(path, *k, *rot)
                .map_err(|m| {
                    self.err(loc, *col, format!("cannot load '{}': {m}", path.display()))
                })?,
        };
        // One loader call per distinct (document, material) pair, in order of first use.
        let mut pair_index: HashMap<(PathBuf, String), usize> = HashMap::new();
        let mut shaders: Vec<Arc<dyn Shade>> = vec![];
        let mut materials: Vec<SceneMaterial> = vec![];
        let mut shader_of_decl: HashMap<usize, usize> = HashMap::new();
        for (shape, xf, d) in pending {
            let si = match shader_of_decl.get(&d) {
                Some(&s) => s,
                None => {
                    let m = &self.materials[d];
                    let key = (m.document.clone(), m.material.clone());
                    let s = match pair_index.get(&key) {
                        Some(&s) => {
                            materials[s].names.push(m.name.clone());
                            s
                        }
                        None => {
                            let shade = loader(&m.document, &m.material).map_err(|e| {
                                self.err(
                                    &m.loc,
                                    m.doc_col,
                                    format!(
                                        "material '{}' ('{}' of '{}'): {e}",
                                        m.name,
                                        m.material,
                                        m.document.display()
                                    ),
                                )
                            })?;
                            shaders.push(shade);
                            materials.push(SceneMaterial {
                                names: vec![m.name.clone()],
                                document: m.document.clone(),
                                material: m.material.clone(),
                            });
                            pair_index.insert(key, shaders.len() - 1);
                            shaders.len() - 1
                        }
                    };
                    shader_of_decl.insert(d, s);
                    s
                }
            };
            objects.push(Object {
                shape,
                xf,
                shader: si,
            });
        }
        Ok(Scene {
            width,
            height,
            samples: self.samples,
            seed: self.seed,
            max_depth: self.max_depth,
            camera,
            geometry: Geometry::new(objects, self.lights),
            env,
            shaders,
            materials,
        })
    }
}
