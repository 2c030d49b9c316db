//! `mxjit diff`: the JIT against the reference interpreter, in f32 and in f64, at many
//! shading points; per output the largest absolute, relative and ULP differences.
//!
//! The requested paths are built in one build, a graph each (`mxjit::ir::build_each`, with
//! [`DiffOptions::build`]: by default folded and color-managed, as `mxjit bake` builds; a
//! path that reaches an opaque shader yields one output per input it hands to the host).
//! Their texture nodes are bound through the caller's [`TextureStore`].
//! Then the JIT ([`OptLevel::Speed`]), `Interp::<f32>` and `Interp::<f64>` are evaluated at
//! the same points.
//!
//! # Points
//!
//! [`points`] gives them, the same for every output:
//!
//! - **random** (ordinary): [`DiffOptions::points`] points of a fixed-seed generator
//!   (splitmix64 from [`DiffOptions::seed`]): every texture-coordinate set in
//!   [-0.25, 1.25]² (w in [0, 1]), positions in [-2, 2]³ (world = object, identity
//!   transforms), a random unit normal, a unit tangent orthogonal to it and their cross
//!   product as bitangent, geometric colors in [0, 1], frame in [1, 100], time in [0, 10],
//!   and a footprint as [`ShadingContext::bake_pixel`] gives a bake of 16 to 1024 pixels
//!   (a size drawn log-uniformly, so not a power of two: see the f64 tolerance below);
//! - **extreme**: the default context; for each value x of [`EXTREMES`] (±0, ±1, ±1e-38,
//!   ±1e-45, ±1e30, ±Inf, NaN, `i32::MIN` and `i32::MAX` as floats) the context whose every
//!   field is x (footprint, transforms, frame and time included), and pixel (5, 11) of a
//!   16 x 16 bake with only its texture coordinates and positions set to x.
//!
//! Named geometric properties that the graph reads (`geompropvalue` with a constant name)
//! are set at every point but the default context: random values of their type at random
//! points (integers in [-10, 10], floats in [0, 1]), x at extreme points.
//!
//! # Metrics
//!
//! An output's lanes are laid out as [`CompiledMaterial::outputs`] says (float-based types
//! and matrices their lanes, integers their i32 bits, booleans 1.0/0.0, shaders color then
//! transparency; a shader with no value is six zeros). Strings have no lanes: such an
//! output is not compared. Per lane:
//!
//! - integer and boolean lanes must be equal ([`Stats::exact_mismatch`] counts the others);
//! - float lanes: two NaNs are equal, as are equal infinities and ±0. A lane where the
//!   reference (rounded to f32) is finite and the JIT is not is counted in
//!   [`Stats::nonfinite_jit`]; one where the reference is not finite and the JIT differs in
//!   [`Stats::nonfinite_ref`]. Where both are finite: the absolute difference
//!   |jit - ref| ([`Stats::max_abs`]), that relative to max(1, |ref|) as
//!   tests/probes/tolerances.tsv measures it ([`Stats::max_rel`]), and the distance in
//!   units in the last place between the JIT's f32 and the reference rounded to f32
//!   ([`Stats::max_ulp`]; adjacent floats are 1 apart, across zero too, and ±0 are 0
//!   apart). [`Stats::worst`] describes the lane that decides the comparison: a mismatch
//!   of the kinds counted, else the largest ULP distance (f32) or relative difference
//!   (f64), the first such point on ties.
//!
//! # Tolerances
//!
//! - **JIT against `Interp::<f32>`, at every point**: the two are designed to agree bit
//!   for bit (the JIT's native lowerings repeat the interpreter's f32 formulas in their
//!   order, and everything else runs the interpreter's own code), so the default
//!   [`DiffOptions::f32_ulps`] is 0; any mismatch counted above fails.
//! - **JIT against `Interp::<f64>`, at the random points**: the relative difference must
//!   be at most [`DiffOptions::f64_tol`] (default 1e-3), no lane may be finite in f64 and
//!   not in the JIT, and integer and boolean lanes must be equal. A single f32 operation is
//!   within 6e-8 of the exact result; tests/probes/tolerances.tsv allows 1e-5 (arithmetic)
//!   to 5e-4 (llvmpipe's asin/acos) between the interpreter and the reference GPU, and
//!   rounding grows along a graph's depth (fractal octaves, coordinates scaled before a
//!   lookup). Over the renderable outputs of the MaterialX test suite (1000 points) the
//!   largest difference is 2.8e-4 (fractal2d); the nodegraph output of units/texture_units
//!   reaches 4.8e-4 (grid.png behind a 10x scale: its sharp lines turn f32 coordinate
//!   rounding into bilinear weight differences). 1e-3 leaves that room and still fails a
//!   wrong formula, a dropped term or catastrophic cancellation, which differ by orders of
//!   magnitude more. Lanes where the
//!   f64 value is not finite (as f32) are reported, not failed: the f64 result is no
//!   yardstick there. Nor is it across a discontinuity, where f32 and f64 rounding put
//!   the inputs on either side of a step and the results differ by the jump: a comparison,
//!   `floor` or a cell boundary (rare at random points, but they do fail, and
//!   [`Stats::worst`] names them); the mip level of a texture lookup, the truncated level
//!   of detail of the footprint (runtime/src/texture/sample.rs), which a power-of-two
//!   footprint on a power-of-two texture puts exactly on a step, hence the random points'
//!   sizes that are not powers of two; and the hex-tiling hash of `hextiledimage` and
//!   `hextilednormalmap`, which is defined by its f32 rounding
//!   (runtime/src/texture/hextile.rs): those two fail the f64 comparison by design.
//! - **JIT against `Interp::<f64>`, at the extreme points**: reported in
//!   [`OutputDiff::vs_interp64_extreme`], never failed. There f32 overflows, underflows and
//!   loses every digit where f64 does not, so the two legitimately differ.
//!
//! An output passes when both failing comparisons pass; one that cannot be built, bound,
//! interpreted or compiled fails with its error as status.

use std::borrow::Cow;
use std::fmt::Write as _;
use std::sync::Arc;

use mxjit_runtime::context::{GeomProp, GeomPropValue, MAX_TEXCOORDS};
use mxjit_runtime::{Real, ShadingContext};

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::document::Document;
use mxjit::interp::{Interp, V};
use mxjit::ir::{BuildOptions, Expr, Graph};
use mxjit::library::Library;
use mxjit::ops::Op;
use mxjit::texture::TextureStore;
use mxjit::types::{Type, Value};

/// The values of the extreme points' context fields.
pub const EXTREMES: [f32; 15] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e-38,
    -1e-38,
    1e-45,
    -1e-45,
    1e30,
    -1e30,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
    i32::MIN as f32,
    i32::MAX as f32,
];

/// What [`diff`] evaluates and what it accepts.
#[derive(Clone, Debug)]
pub struct DiffOptions {
    /// Random (ordinary) shading points (default 1000).
    pub points: usize,
    /// Seed of the random points (default `0x006d_786a_6974`, "mxjit" in ASCII).
    pub seed: u64,
    /// Largest difference from the f64 interpreter at the random points, relative to
    /// max(1, |f64 value|) (default 1e-3; see the module documentation).
    pub f64_tol: f64,
    /// Largest ULP distance from the f32 interpreter (default 0: bit-identical).
    pub f32_ulps: u64,
    /// Whether the extreme points are evaluated too (default true).
    pub extremes: bool,
    /// How each path's graph is built (default: folded, color-managed, as `mxjit bake`).
    pub build: BuildOptions,
}

impl Default for DiffOptions {
    fn default() -> Self {
        DiffOptions {
            points: 1000,
            seed: 0x006d_786a_6974,
            f64_tol: 1e-3,
            f32_ulps: 0,
            extremes: true,
            build: BuildOptions::default(),
        }
    }
}

/// One shading point of a diff.
#[derive(Clone, Debug)]
pub struct Point {
    /// How a report names it (`random 17: uv (...)`, `every field = NaN`, ...).
    pub label: String,
    /// A random point (compared with the f64 interpreter under the tolerance).
    pub ordinary: bool,
    /// The value of an extreme point's fields (named geometric properties get it too).
    pub extreme: Option<f32>,
    /// The context (without named properties: [`diff`] adds those the graph reads).
    pub ctx: ShadingContext,
}

/// The differences of one comparison of one output.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// Points compared.
    pub points: usize,
    /// Lanes compared (points times the output's lanes).
    pub lanes: usize,
    /// Largest |jit - ref| over lanes where both are finite (and over differing integer
    /// and boolean lanes).
    pub max_abs: f64,
    /// Largest |jit - ref| / max(1, |ref|) over lanes where both are finite.
    pub max_rel: f64,
    /// Largest ULP distance between the JIT's f32 and the reference rounded to f32, over
    /// lanes where both are finite.
    pub max_ulp: u64,
    /// Lanes where the reference is finite (as f32) and the JIT is not.
    pub nonfinite_jit: usize,
    /// Lanes where the reference is not finite (as f32) and the JIT differs from it.
    pub nonfinite_ref: usize,
    /// Integer and boolean lanes that differ (and points where the interpreter gives no
    /// value or another number of lanes than the JIT).
    pub exact_mismatch: usize,
    /// The point and lane that decide the comparison (empty when nothing differs).
    pub worst: String,
}

/// The diff of one output.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputDiff {
    /// The output's name (element path, or `shader/input` for an opaque shader's input).
    pub name: String,
    /// Its type (`None` when the path does not build).
    pub ty: Option<Type>,
    /// `ok` (compared), `not compared: ...` (no lanes) or `error: ...`.
    pub status: String,
    /// JIT against `Interp::<f32>` at every point.
    pub vs_interp32: Stats,
    /// JIT against `Interp::<f64>` at the random points.
    pub vs_interp64: Stats,
    /// JIT against `Interp::<f64>` at the extreme points (reported, never failed).
    pub vs_interp64_extreme: Stats,
    /// `vs_interp32` is within [`DiffOptions::f32_ulps`] with no mismatch.
    pub pass32: bool,
    /// `vs_interp64` is within [`DiffOptions::f64_tol`] with no mismatch that fails.
    pub pass64: bool,
    /// Compared and both pass, or not compared because it has no lanes.
    pub pass: bool,
}

impl OutputDiff {
    fn failed(name: &str, ty: Option<Type>, status: String) -> OutputDiff {
        OutputDiff {
            name: name.to_string(),
            ty,
            status,
            vs_interp32: Stats::default(),
            vs_interp64: Stats::default(),
            vs_interp64_extreme: Stats::default(),
            pass32: false,
            pass64: false,
            pass: false,
        }
    }
}

/// Distance in units in the last place between two finite (or infinite) f32 values: the
/// number of representable floats from one to the other; ±0 are 0 apart, the smallest
/// subnormals either side of 0 are 2 apart. Meaningless for NaN.
pub fn ulp_distance(a: f32, b: f32) -> u64 {
    // Map the sign-magnitude bits onto a line of integers: -0 and +0 both become 0.
    let key = |x: f32| {
        let b = x.to_bits();
        let mag = (b & 0x7fff_ffff) as i64;
        if b >> 31 == 1 {
            -mag
        } else {
            mag
        }
    };
    key(a).abs_diff(key(b))
}

// ---------------------------------------------------------------------------------------------
// Points
// ---------------------------------------------------------------------------------------------

/// splitmix64: a small, well-mixed generator with a fixed sequence per seed (the state is
/// the seed).
pub struct SplitMix(pub u64);

impl SplitMix {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        (lo as f64 + (hi as f64 - lo as f64) * unit) as f32
    }

    /// A random unit vector (rejection sampling in the unit ball).
    pub fn unit_vector(&mut self) -> [f32; 3] {
        for _ in 0..64 {
            let v = [0; 3].map(|_| self.range(-1.0, 1.0));
            let l2 = dot(v, v);
            if l2 > 1e-4 && l2 <= 1.0 {
                return v.map(|x| x / l2.sqrt());
            }
        }
        [0.0, 0.0, 1.0]
    }
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn random_point(rng: &mut SplitMix, i: usize) -> Point {
    let mut ctx = ShadingContext::default();
    for t in ctx.texcoord.iter_mut() {
        *t = [
            rng.range(-0.25, 1.25),
            rng.range(-0.25, 1.25),
            rng.range(0.0, 1.0),
        ];
    }
    let p = [0; 3].map(|_| rng.range(-2.0, 2.0));
    let n = rng.unit_vector();
    // A tangent orthogonal to the normal (Gram-Schmidt on another random direction).
    let r = rng.unit_vector();
    let d = dot(r, n);
    let t = [r[0] - d * n[0], r[1] - d * n[1], r[2] - d * n[2]];
    let tl = dot(t, t).sqrt();
    let t = if tl > 1e-3 {
        t.map(|x| x / tl)
    } else {
        cross(n, [n[1], n[2], n[0]])
    };
    let b = cross(n, t);
    (ctx.position_object, ctx.position_world) = (p, p);
    (ctx.normal_object, ctx.normal_world) = (n, n);
    (ctx.tangent_object, ctx.tangent_world) = (t, t);
    (ctx.bitangent_object, ctx.bitangent_world) = (b, b);
    for c in ctx.geomcolor.iter_mut() {
        *c = [0; 4].map(|_| rng.range(0.0, 1.0));
    }
    ctx.frame = rng.range(1.0, 100.0);
    ctx.time = rng.range(0.0, 10.0);
    // The footprint of a bake of 16 to 1024 pixels, as `ShadingContext::bake_pixel` sets
    // it, with a size drawn log-uniformly: a power of two would put the texture lookups'
    // level of detail exactly on a mip level, where f32 and f64 rounding pick different
    // levels (see the module documentation).
    let size = 2f64.powf(rng.range(4.0, 10.0) as f64) as f32;
    ctx.footprint = [1.0 / size, 0.0, 0.0, -1.0 / size];
    let (dx, dy) = ([2.0 / size, 0.0, 0.0], [0.0, -2.0 / size, 0.0]);
    ctx.position_derivs = [dx, dy, dx, dy];
    let uv = ctx.texcoord[0];
    Point {
        label: format!(
            "random {i}: uv ({:.4}, {:.4}), position ({:.3}, {:.3}, {:.3})",
            uv[0], uv[1], p[0], p[1], p[2]
        ),
        ordinary: true,
        extreme: None,
        ctx,
    }
}

/// The points of a diff: [`DiffOptions::points`] random ones, then (with
/// [`DiffOptions::extremes`]) the extreme ones; see the module documentation.
pub fn points(opts: &DiffOptions) -> Vec<Point> {
    let mut rng = SplitMix(opts.seed);
    let mut v: Vec<Point> = (0..opts.points)
        .map(|i| random_point(&mut rng, i))
        .collect();
    if opts.extremes {
        v.push(Point {
            label: "default context".into(),
            ordinary: false,
            extreme: None,
            ctx: ShadingContext::default(),
        });
        for x in EXTREMES {
            v.push(Point {
                label: format!("every field = {x:e}"),
                ordinary: false,
                extreme: Some(x),
                ctx: ShadingContext::filled(x),
            });
        }
        for x in EXTREMES {
            let mut ctx = ShadingContext::bake_pixel(5, 11, 16, 16);
            ctx.texcoord = [[x; 3]; MAX_TEXCOORDS];
            (ctx.position_object, ctx.position_world) = ([x; 3], [x; 3]);
            v.push(Point {
                label: format!("texcoords and positions = {x:e} (pixel (5, 11) of 16 x 16)"),
                ordinary: false,
                extreme: Some(x),
                ctx,
            });
        }
    }
    v
}

/// The named properties `g` reads (`geompropvalue` nodes with a constant name).
fn geomprop_reads(g: &Graph) -> Vec<(String, Type)> {
    let mut reads: Vec<(String, Type)> = vec![];
    for n in &g.nodes {
        if let Expr::Op { op, args, .. } = &n.expr {
            if !matches!(op, Op::GeomPropValue | Op::GeomPropValueUniform) {
                continue;
            }
            let name = args.first().map(|h| &g.node(*h).expr);
            if let Some(Expr::Const(Value::Str(_, name))) = name {
                let read = (name.clone(), n.ty.clone());
                if !reads.contains(&read) {
                    reads.push(read);
                }
            }
        }
    }
    reads
}

/// `points` with the named properties of `reads` set (random values at random points, the
/// extreme value at extreme points, none at the default context).
fn with_geomprops<'p>(
    points: &'p [Point],
    reads: &[(String, Type)],
    seed: u64,
) -> Cow<'p, [Point]> {
    if reads.is_empty() {
        return Cow::Borrowed(points);
    }
    let mut rng = SplitMix(seed ^ 0x6765_6f6d_7072_6f70);
    let with = points
        .iter()
        .map(|p| {
            let mut p = p.clone();
            if !p.ordinary && p.extreme.is_none() {
                return p;
            }
            for (name, ty) in reads {
                let x = p.extreme;
                let value = match ty {
                    Type::Integer => GeomPropValue::Integer(match x {
                        Some(x) => x as i32,
                        None => (rng.next_u64() % 21) as i32 - 10,
                    }),
                    Type::Boolean => GeomPropValue::Boolean(match x {
                        Some(x) => x != 0.0,
                        None => rng.next_u64() & 1 == 1,
                    }),
                    t => match t.lanes() {
                        Some(n) if n <= 4 => GeomPropValue::Floats(
                            (0..n)
                                .map(|_| x.unwrap_or_else(|| rng.range(0.0, 1.0)))
                                .collect(),
                        ),
                        // Strings and matrices: the node gives its default.
                        _ => continue,
                    },
                };
                p.ctx.geomprops.push(GeomProp {
                    name: name.clone(),
                    value,
                });
            }
            p
        })
        .collect();
    Cow::Owned(with)
}

// ---------------------------------------------------------------------------------------------
// Comparison
// ---------------------------------------------------------------------------------------------

#[derive(Clone, Copy, PartialEq)]
enum Lane {
    /// A float lane.
    Float,
    /// An integer or boolean lane (compared exactly).
    Exact,
}

#[derive(Clone, Copy, PartialEq)]
enum Against {
    F32,
    F64,
}

/// Stats being gathered, with the score of the worst lane so far.
struct Acc {
    stats: Stats,
    score: f64,
    against: Against,
}

impl Acc {
    fn new(against: Against) -> Acc {
        Acc {
            stats: Stats::default(),
            score: 0.0,
            against,
        }
    }

    /// Compares lane `k` at point `at`: the JIT's value (an f32, an i32 or 0/1) with the
    /// reference's.
    fn lane(&mut self, at: &str, k: usize, kind: Lane, jit: f64, reference: f64) {
        let s = &mut self.stats;
        s.lanes += 1;
        let score = match kind {
            Lane::Exact => {
                if jit == reference {
                    return;
                }
                s.exact_mismatch += 1;
                s.max_abs = s.max_abs.max((jit - reference).abs());
                f64::INFINITY
            }
            Lane::Float => {
                let (j, r) = (jit as f32, reference as f32);
                if !j.is_finite() || !r.is_finite() {
                    if (j.is_nan() && r.is_nan()) || j == r {
                        return;
                    }
                    if r.is_finite() {
                        s.nonfinite_jit += 1;
                        f64::INFINITY
                    } else {
                        s.nonfinite_ref += 1;
                        f64::MAX
                    }
                } else {
                    let abs = (jit - reference).abs();
                    let rel = abs / reference.abs().max(1.0);
                    let ulp = ulp_distance(j, r);
                    s.max_abs = s.max_abs.max(abs);
                    s.max_rel = s.max_rel.max(rel);
                    s.max_ulp = s.max_ulp.max(ulp);
                    match self.against {
                        Against::F32 => ulp as f64,
                        Against::F64 => rel,
                    }
                }
            }
        };
        if score > self.score {
            self.score = score;
            let reference = match (kind, self.against) {
                (Lane::Exact, _) => format!("{reference}"),
                (Lane::Float, Against::F32) => show32(reference as f32),
                (Lane::Float, Against::F64) => format!("{reference:e}"),
            };
            let jit = match kind {
                Lane::Exact => format!("{jit}"),
                Lane::Float => show32(jit as f32),
            };
            let name = match self.against {
                Against::F32 => "interp32",
                Against::F64 => "interp64",
            };
            s.worst = format!("{at}: lane {k}: jit {jit}, {name} {reference}");
        }
    }

    /// Compares one output's JIT words with an interpreter's value at one point.
    fn output<R: Real>(&mut self, at: &str, ty: &Type, jit: &[f32], reference: Option<&V<'_, R>>) {
        self.stats.points += 1;
        let Some(want) = reference.and_then(|v| v.lanes_f64(ty)) else {
            self.stats.exact_mismatch += 1;
            self.score = f64::INFINITY;
            self.stats.worst = format!("{at}: the interpreter gives no value");
            return;
        };
        if want.len() != jit.len() {
            self.stats.exact_mismatch += 1;
            self.score = f64::INFINITY;
            self.stats.worst = format!(
                "{at}: the JIT gives {} lanes, the interpreter {}",
                jit.len(),
                want.len()
            );
            return;
        }
        for (k, (j, r)) in jit.iter().zip(&want).enumerate() {
            match ty {
                Type::Integer => self.lane(at, k, Lane::Exact, j.to_bits() as i32 as f64, *r),
                Type::Boolean => self.lane(at, k, Lane::Exact, *j as f64, *r),
                _ => self.lane(at, k, Lane::Float, *j as f64, *r),
            }
        }
    }
}

fn show32(x: f32) -> String {
    format!("{x:e} ({:#010x})", x.to_bits())
}

/// Diffs each path of `doc`: the JIT against the f32 and f64 interpreters at the points of
/// `opts` (see the module documentation), textures read through `store`. One entry per
/// output of each path's graph, in order.
pub fn diff(
    doc: &Arc<Document>,
    lib: &Library,
    paths: &[String],
    store: &Arc<TextureStore>,
    opts: &DiffOptions,
) -> Vec<OutputDiff> {
    let base = points(opts);
    // One build for every path (what they share is built once), then a graph each.
    let built = mxjit::ir::build_each(lib, doc, paths, &opts.build);
    paths
        .iter()
        .zip(built.graphs)
        .flat_map(|(p, g)| match g {
            Ok(g) => diff_path(&g, p, store, opts, &base),
            Err(e) => vec![OutputDiff::failed(p, None, format!("error: {e}"))],
        })
        .collect()
}

fn diff_path(
    g: &Graph,
    path: &str,
    store: &Arc<TextureStore>,
    opts: &DiffOptions,
    base: &[Point],
) -> Vec<OutputDiff> {
    if g.outputs.is_empty() {
        return vec![OutputDiff {
            status: "not compared: the path has no outputs".into(),
            pass: true,
            ..OutputDiff::failed(path, None, String::new())
        }];
    }
    let all_fail = |status: String| {
        g.outputs
            .iter()
            .map(|o| OutputDiff::failed(&o.name, Some(o.ty.clone()), status.clone()))
            .collect::<Vec<_>>()
    };
    let mut it32 = match Interp::<f32>::with_store(g, store) {
        Ok(i) => i,
        Err(e) => return all_fail(format!("error: interpreter: {e}")),
    };
    let mut it64 = match Interp::<f64>::with_store(g, store) {
        Ok(i) => i,
        Err(e) => return all_fail(format!("error: interpreter: {e}")),
    };
    let cm = match mxjit::texture::bind(g, store)
        .map_err(|e| e.to_string())
        .and_then(|b| {
            CompiledMaterial::compile_bound(g, OptLevel::Speed, &b).map_err(|e| e.to_string())
        }) {
        Ok(c) => c,
        Err(e) => return all_fail(format!("error: JIT: {e}")),
    };
    let pts = with_geomprops(base, &geomprop_reads(g), opts.seed);
    let n = cm.outputs().len();
    let mut acc: Vec<[Acc; 3]> = (0..n)
        .map(|_| {
            [
                Acc::new(Against::F32),
                Acc::new(Against::F64),
                Acc::new(Against::F64),
            ]
        })
        .collect();
    let mut buf = vec![0f32; cm.lanes()];
    for p in pts.iter() {
        // A NaN pattern, so that a lane the code does not write shows.
        buf.fill(f32::from_bits(0x7fc0_dead));
        cm.eval_into(&p.ctx, &mut buf);
        let (r32, r64) = (it32.eval(&p.ctx), it64.eval(&p.ctx));
        for (k, slot) in cm.outputs().iter().enumerate() {
            if slot.lanes == 0 {
                continue;
            }
            let jit = &buf[slot.offset..slot.offset + slot.lanes];
            let [a32, a64, a64x] = &mut acc[k];
            a32.output(&p.label, &slot.ty, jit, r32.get(k));
            let a = if p.ordinary { a64 } else { a64x };
            a.output(&p.label, &slot.ty, jit, r64.get(k));
        }
    }
    cm.outputs()
        .iter()
        .zip(acc)
        .map(|(slot, [a32, a64, a64x])| {
            if slot.lanes == 0 {
                return OutputDiff {
                    status: format!("not compared: {} output (no lanes)", slot.ty),
                    pass: true,
                    ..OutputDiff::failed(&slot.name, Some(slot.ty.clone()), String::new())
                };
            }
            let (s32, s64) = (&a32.stats, &a64.stats);
            let pass32 = s32.exact_mismatch == 0
                && s32.nonfinite_jit == 0
                && s32.nonfinite_ref == 0
                && s32.max_ulp <= opts.f32_ulps;
            let pass64 =
                s64.exact_mismatch == 0 && s64.nonfinite_jit == 0 && s64.max_rel <= opts.f64_tol;
            OutputDiff {
                name: slot.name.clone(),
                ty: Some(slot.ty.clone()),
                status: "ok".into(),
                vs_interp32: a32.stats,
                vs_interp64: a64.stats,
                vs_interp64_extreme: a64x.stats,
                pass32,
                pass64,
                pass: pass32 && pass64,
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Reports
// ---------------------------------------------------------------------------------------------

/// The summary line: `N outputs: P pass, F fail` (`, S not compared` when some have no
/// lanes).
fn summary(diffs: &[OutputDiff]) -> (usize, usize, usize, String) {
    let fail = diffs.iter().filter(|d| !d.pass).count();
    let skipped = diffs.iter().filter(|d| d.pass && d.status != "ok").count();
    let pass = diffs.len() - fail - skipped;
    let mut line = format!("{} outputs: {pass} pass, {fail} fail", diffs.len());
    if skipped > 0 {
        let _ = write!(line, ", {skipped} not compared");
    }
    (pass, fail, skipped, line)
}

fn sci(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.2e}")
    }
}

/// The counted mismatches of a comparison, e.g. `2 NaN/Inf in the JIT only`.
fn counts(s: &Stats) -> String {
    let mut parts = vec![];
    if s.exact_mismatch > 0 {
        parts.push(format!("{} integer/boolean lanes differ", s.exact_mismatch));
    }
    if s.nonfinite_jit > 0 {
        parts.push(format!(
            "{} lanes not finite in the JIT only",
            s.nonfinite_jit
        ));
    }
    if s.nonfinite_ref > 0 {
        parts.push(format!(
            "{} lanes not finite in the interpreter, different in the JIT",
            s.nonfinite_ref
        ));
    }
    parts.join(", ")
}

/// A human-readable report: one aligned row per output (points, f32 ULP and absolute
/// difference, f64 relative, absolute and ULP difference at the random points, the f64
/// relative difference at the extreme points, the result), then a line per failure with
/// its worst point, then the summary line `N outputs: P pass, F fail`.
pub fn table(diffs: &[OutputDiff]) -> String {
    let header = [
        "output",
        "type",
        "points",
        "f32 ulp",
        "f32 abs",
        "f64 rel",
        "f64 abs",
        "f64 ulp",
        "extreme f64 rel",
        "result",
    ];
    let mut rows: Vec<Vec<String>> = vec![header.iter().map(|h| h.to_string()).collect()];
    let mut notes = vec![];
    for d in diffs {
        let ty = d.ty.as_ref().map_or("-".to_string(), |t| t.to_string());
        if d.status != "ok" {
            let mut row = vec![d.name.clone(), ty];
            row.extend(std::iter::repeat_n("-".to_string(), 7));
            row.push(if d.pass { "not compared" } else { "FAIL" }.into());
            rows.push(row);
            let status = d.status.replace('\n', "\n    ");
            notes.push(format!("{}: {status}", d.name));
            continue;
        }
        let (s32, s64, sx) = (&d.vs_interp32, &d.vs_interp64, &d.vs_interp64_extreme);
        let result = match (d.pass32, d.pass64) {
            (true, true) => "pass",
            (false, true) => "FAIL (f32)",
            (true, false) => "FAIL (f64)",
            (false, false) => "FAIL (f32, f64)",
        };
        rows.push(vec![
            d.name.clone(),
            ty,
            s32.points.to_string(),
            s32.max_ulp.to_string(),
            sci(s32.max_abs),
            sci(s64.max_rel),
            sci(s64.max_abs),
            s64.max_ulp.to_string(),
            sci(sx.max_rel),
            result.into(),
        ]);
        for (what, s, failed) in [
            ("vs interp32", s32, !d.pass32),
            ("vs interp64", s64, !d.pass64),
        ] {
            if failed {
                let c = counts(s);
                let sep = if c.is_empty() { "" } else { "; " };
                notes.push(format!("{}: {what}: {c}{sep}worst at {}", d.name, s.worst));
            } else if s.nonfinite_ref > 0 {
                notes.push(format!("{}: {what} (not failed): {}", d.name, counts(s)));
            }
        }
    }
    let widths: Vec<usize> = (0..header.len())
        .map(|c| rows.iter().map(|r| r[c].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for r in &rows {
        let mut line = String::new();
        for (c, cell) in r.iter().enumerate() {
            if c + 1 == r.len() {
                line.push_str(cell);
            } else {
                let _ = write!(line, "{cell:<w$}  ", w = widths[c]);
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    for n in notes {
        out.push_str(&n);
        out.push('\n');
    }
    out.push_str(&summary(diffs).3);
    out.push('\n');
    out
}

fn json_stats(s: &Stats) -> serde_json::Value {
    serde_json::json!({
        "points": s.points,
        "lanes": s.lanes,
        "max_abs": s.max_abs,
        "max_rel": s.max_rel,
        "max_ulp": s.max_ulp,
        "nonfinite_jit": s.nonfinite_jit,
        "nonfinite_ref": s.nonfinite_ref,
        "exact_mismatch": s.exact_mismatch,
        "worst": s.worst,
    })
}

/// The diffs as JSON: `{"outputs": [{"name", "type" (null when unknown), "status", "pass",
/// "pass32", "pass64", "vs_interp32", "vs_interp64", "vs_interp64_extreme"}...],
/// "summary": {"outputs", "pass", "fail", "not_compared"}}`, each comparison an object of
/// [`Stats`]' fields (a non-finite number as `null`).
pub fn json(diffs: &[OutputDiff]) -> String {
    let outputs: Vec<serde_json::Value> = diffs
        .iter()
        .map(|d| {
            serde_json::json!({
                "name": d.name,
                "type": d.ty.as_ref().map(|t| t.name()),
                "status": d.status,
                "pass": d.pass,
                "pass32": d.pass32,
                "pass64": d.pass64,
                "vs_interp32": json_stats(&d.vs_interp32),
                "vs_interp64": json_stats(&d.vs_interp64),
                "vs_interp64_extreme": json_stats(&d.vs_interp64_extreme),
            })
        })
        .collect();
    let (pass, fail, skipped, _) = summary(diffs);
    let report = serde_json::json!({
        "outputs": outputs,
        "summary": {"outputs": diffs.len(), "pass": pass, "fail": fail, "not_compared": skipped},
    });
    crate::report::to_text(&report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulp_distance_counts_floats_between() {
        assert_eq!(ulp_distance(1.0, 1.0), 0);
        assert_eq!(ulp_distance(0.0, -0.0), 0);
        assert_eq!(ulp_distance(1.0, f32::from_bits(1.0f32.to_bits() + 1)), 1);
        assert_eq!(ulp_distance(f32::from_bits(1.0f32.to_bits() + 3), 1.0), 3);
        // Across zero: -min, (±0), +min.
        let min = f32::from_bits(1);
        assert_eq!(ulp_distance(-min, min), 2);
        assert_eq!(ulp_distance(-1.0, 1.0), 2 * 1.0f32.to_bits() as u64);
        assert_eq!(ulp_distance(f32::MAX, f32::INFINITY), 1);
        assert_eq!(
            ulp_distance(f32::NEG_INFINITY, f32::INFINITY),
            2 * 0x7f80_0000
        );
    }

    fn stats32(pairs: &[(f32, f32)]) -> Stats {
        let mut a = Acc::new(Against::F32);
        for (i, (j, r)) in pairs.iter().enumerate() {
            a.lane(&format!("p{i}"), 0, Lane::Float, *j as f64, *r as f64);
        }
        a.stats
    }

    #[test]
    fn f32_lanes_equal_only_bit_for_bit_up_to_nan_and_zero() {
        let s = stats32(&[
            (f32::NAN, -f32::NAN),
            (0.0, -0.0),
            (f32::INFINITY, f32::INFINITY),
            (2.5, 2.5),
        ]);
        assert_eq!((s.lanes, s.max_ulp, s.max_abs), (4, 0, 0.0));
        assert_eq!(counts(&s), "");
        assert!(s.worst.is_empty());

        let next = f32::from_bits(2.5f32.to_bits() + 1);
        let s = stats32(&[(2.5, 2.5), (next, 2.5)]);
        assert_eq!(s.max_ulp, 1);
        assert_eq!(s.max_abs, (next - 2.5) as f64);
        assert!(
            s.worst.starts_with("p1: lane 0: jit 2.5000002e0"),
            "{}",
            s.worst
        );

        let s = stats32(&[
            (f32::NAN, 1.0),
            (1.0, f32::NAN),
            (f32::INFINITY, f32::NEG_INFINITY),
        ]);
        assert_eq!((s.nonfinite_jit, s.nonfinite_ref, s.max_ulp), (1, 2, 0));
        assert!(s.worst.starts_with("p0:"), "{}", s.worst);
    }

    #[test]
    fn exact_and_f64_lanes() {
        let mut a = Acc::new(Against::F64);
        a.lane("p", 0, Lane::Exact, 3.0, 3.0);
        a.lane("q", 1, Lane::Exact, 3.0, 4.0);
        assert_eq!((a.stats.exact_mismatch, a.stats.max_abs), (1, 1.0));
        assert_eq!(a.stats.worst, "q: lane 1: jit 3, interp64 4");

        let mut a = Acc::new(Against::F64);
        a.lane("p", 0, Lane::Float, 1.0, 1.0 + 4e-4);
        a.lane("q", 0, Lane::Float, 1000.0, 1000.0 + 0.5);
        a.lane("r", 0, Lane::Float, 1e-4, 2e-4);
        let s = &a.stats;
        // Relative to max(1, |ref|): q's 0.5 / 1000.5 is the largest.
        assert!((s.max_rel - 0.5 / 1000.5).abs() < 1e-12, "{}", s.max_rel);
        assert_eq!(s.max_abs, 0.5);
        assert!(s.worst.starts_with("q:"), "{}", s.worst);
        // Between 512 and 1024 an f32 ulp is 2^-14: 1000 and 1000.5 are 8192 apart.
        let mut q = Acc::new(Against::F64);
        q.lane("q", 0, Lane::Float, 1000.0, 1000.5);
        assert_eq!(q.stats.max_ulp, 8192);

        // An f64 value beyond f32's range rounds to Inf: a JIT Inf matches it; a finite f64
        // value against a JIT Inf does not.
        let mut a = Acc::new(Against::F64);
        a.lane("p", 0, Lane::Float, f64::INFINITY, 1e39);
        assert_eq!(a.stats.nonfinite_jit + a.stats.nonfinite_ref, 0);
        a.lane("q", 0, Lane::Float, f64::INFINITY, 1e30);
        assert_eq!(a.stats.nonfinite_jit, 1);
    }

    #[test]
    fn points_are_deterministic_and_as_documented() {
        let o = DiffOptions {
            points: 50,
            ..Default::default()
        };
        let (a, b) = (points(&o), points(&o));
        assert_eq!(a.len(), 50 + 1 + 2 * EXTREMES.len());
        assert!(a
            .iter()
            .zip(&b)
            .all(|(x, y)| x.ctx == y.ctx || x.extreme.is_some_and(f32::is_nan)));
        let c = points(&DiffOptions {
            seed: 7,
            ..o.clone()
        });
        assert_ne!(a[0].ctx, c[0].ctx);
        for p in a.iter().filter(|p| p.ordinary) {
            let c = &p.ctx;
            for t in c.texcoord {
                assert!(t[..2].iter().all(|x| (-0.25..1.25).contains(x)), "{t:?}");
            }
            assert!((dot(c.normal_object, c.normal_object) - 1.0).abs() < 1e-5);
            assert!(dot(c.normal_object, c.tangent_object).abs() < 1e-5);
            assert!(c.footprint[0] > 0.0 && c.footprint[0] <= 1.0 / 16.0);
        }
        assert_eq!(a.iter().filter(|p| p.ordinary).count(), 50);
        let no = points(&DiffOptions {
            extremes: false,
            ..o
        });
        assert_eq!(no.len(), 50);
    }
}
