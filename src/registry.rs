//! The op registry: one entry per op, the one place that says how the op lowers and the
//! properties the builder, the evaluators and the tests read (node group, reads the
//! shading context, file arguments, approximated in fast mode, tolerance class against the
//! reference).
//!
//! Architecture invariant: every [`Op`] has exactly one entry (the registry is an
//! exhaustive `match`, so an op without one does not build), and every evaluator
//! dispatches through it: a [`Lowering::Native`] op is its `sem` family's function (CLIF
//! in the JIT, [`crate::sem::Scalar`] in the interpreter), a [`Lowering::Runtime`] op calls
//! the runtime's node entry (the interpreter calls the function the entry wraps), and an
//! [`Lowering::Expanded`] op never reaches an evaluator. `tests/mxjit/registry.rs` compiles
//! every type variant and checks that it lowers as declared.

use crate::ops::Op;
use crate::sem::Family;

/// How an op is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lowering {
    /// A function of a `sem` family: native CLIF in the JIT, `sem::Scalar` in the
    /// interpreter.
    Native(Family),
    /// The runtime node entries whose names start with this stem (`mxr_noise2d_float_f32`
    /// for `mxr_noise2d`), in `mxjit_runtime::abi`; the interpreter calls the functions
    /// they wrap.
    Runtime(&'static str),
    /// Expanded by the IR builder into other ops (a built-in nodegraph, or instances at
    /// shifted shading points); never reaches an evaluator.
    Expanded,
}

/// The MaterialX node group of an op (the specification's sections).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Group {
    /// Texture nodes.
    Texture,
    /// Procedural nodes.
    Procedural,
    /// Noise nodes.
    Noise,
    /// Shape nodes.
    Shape,
    /// Geometric nodes.
    Geometric,
    /// Application nodes.
    Application,
    /// Math nodes.
    Math,
    /// Logical operator nodes.
    Logical,
    /// Adjustment nodes.
    Adjustment,
    /// Compositing nodes.
    Compositing,
    /// Conditional nodes.
    Conditional,
    /// Channel nodes.
    Channel,
    /// Convolution nodes.
    Convolution,
    /// Shader nodes.
    Shader,
    /// The colour-space transform the builder inserts.
    ColorManagement,
}

/// The tolerance class of an op's results against the reference renderer: its value and
/// the measurements behind it are in tests/probes/tolerances.tsv.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Tolerance {
    /// Exact IEEE f32 arithmetic in the reference's operation order.
    Arithmetic,
    /// sqrt, length, normalize.
    Sqrt,
    /// The shape nodegraphs.
    Shape,
    /// llvmpipe's sin/cos/tan/exp/log/pow/atan.
    Transcendental,
    /// llvmpipe's asin/acos.
    InverseTrig,
    /// Hash-based noise.
    Noise,
    /// Texture lookups.
    Texture,
}

impl Tolerance {
    /// The class's name in tests/probes/tolerances.tsv.
    pub fn name(self) -> &'static str {
        match self {
            Tolerance::Arithmetic => "arithmetic",
            Tolerance::Sqrt => "sqrt",
            Tolerance::Shape => "shape",
            Tolerance::Transcendental => "transcendental",
            Tolerance::InverseTrig => "inverse-trig",
            Tolerance::Noise => "noise",
            Tolerance::Texture => "texture",
        }
    }
}

/// An op's registry entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OpInfo {
    /// Its node group.
    pub group: Group,
    /// How it is evaluated.
    pub lowering: Lowering,
    /// Its tolerance class against the reference.
    pub tolerance: Tolerance,
    /// Its result depends on the shading context, not only on its arguments (never
    /// folded).
    pub reads_context: bool,
    /// Fast mode replaces its transcendental functions by `mxjit_runtime::approx`'s.
    pub approximated: bool,
    /// The arguments that name files, each with its `layer` argument (if the nodedef has
    /// one).
    pub files: &'static [(usize, Option<usize>)],
}

macro_rules! registry {
    ($($op:ident => $group:ident, $low:expr, $tol:ident $(, $flag:ident $(($arg:expr))?)*;)*) => {
        /// Every op's entry, indexed by the op's position in [`Op::ALL`] (its discriminant).
        const TABLE: [OpInfo; Op::ALL.len()] = {
            let mut t = [entry(Op::ALL[0]); Op::ALL.len()];
            let mut i = 1;
            while i < Op::ALL.len() {
                t[i] = entry(Op::ALL[i]);
                i += 1;
            }
            t
        };

        impl Op {
            /// The op's registry entry.
            #[inline]
            pub fn info(self) -> OpInfo {
                TABLE[self as usize]
            }
        }

        /// The entry of `op` (evaluated at compile time into [`TABLE`]).
        const fn entry(op: Op) -> OpInfo {
                use Lowering::{Expanded, Native, Runtime};
                #[allow(unused_imports)]
                use Family::*;
                match op {
                    $(Op::$op => {
                        #[allow(unused_mut)]
                        let mut i = OpInfo {
                            group: Group::$group,
                            lowering: $low,
                            tolerance: Tolerance::$tol,
                            reads_context: false,
                            approximated: false,
                            files: &[],
                        };
                        $( registry!(@flag i, $flag $(($arg))?); )*
                        i
                    })*
                }
        }
    };
    (@flag $i:ident, reads_context) => { $i.reads_context = true; };
    (@flag $i:ident, approximated) => { $i.approximated = true; };
    (@flag $i:ident, files($a:expr)) => { $i.files = $a; };
}

registry! {
    // op => group, lowering, tolerance class, flags
    // Texture
    Image => Texture, Native(Texture), Texture, reads_context, files(&[(0, Some(1))]);
    TiledImage => Texture, Expanded, Texture;
    LatLongImage => Texture, Expanded, Texture;
    HexTiledImage => Texture, Native(Texture), Texture, files(&[(0, None)]);
    TriplanarProjection => Texture, Expanded, Texture;
    // Procedural
    Constant => Procedural, Native(Channel), Arithmetic;
    RampLr => Procedural, Native(Procedural), Arithmetic;
    RampTb => Procedural, Native(Procedural), Arithmetic;
    Ramp4 => Procedural, Native(Procedural), Arithmetic;
    Ramp => Procedural, Native(Procedural), Arithmetic;
    RampGradient => Procedural, Native(Procedural), Arithmetic;
    SplitLr => Procedural, Native(Procedural), Arithmetic, reads_context;
    SplitTb => Procedural, Native(Procedural), Arithmetic, reads_context;
    RandomFloat => Procedural, Native(Procedural), Noise;
    RandomColor => Procedural, Native(Procedural), Noise;
    // Noise
    Noise2d => Noise, Runtime("mxr_noise2d"), Noise;
    Noise3d => Noise, Runtime("mxr_noise3d"), Noise;
    Fractal2d => Noise, Runtime("mxr_fractal2d"), Noise;
    Fractal3d => Noise, Runtime("mxr_fractal3d"), Noise;
    CellNoise2d => Noise, Runtime("mxr_cellnoise2d"), Noise;
    CellNoise3d => Noise, Runtime("mxr_cellnoise3d"), Noise;
    WorleyNoise2d => Noise, Runtime("mxr_worleynoise2d"), Noise;
    WorleyNoise3d => Noise, Runtime("mxr_worleynoise3d"), Noise;
    UnifiedNoise2d => Noise, Runtime("mxr_unifiednoise2d"), Noise;
    UnifiedNoise3d => Noise, Runtime("mxr_unifiednoise3d"), Noise;
    Flake2d => Noise, Runtime("mxr_flake2d"), Noise;
    Flake3d => Noise, Runtime("mxr_flake3d"), Noise;
    // Shape
    Checkerboard => Shape, Native(Procedural), Shape;
    Line => Shape, Native(Procedural), Shape;
    Circle => Shape, Native(Procedural), Shape;
    Cloverleaf => Shape, Native(Procedural), Shape;
    Hexagon => Shape, Native(Procedural), Shape;
    Grid => Shape, Native(Procedural), Shape;
    Crosshatch => Shape, Native(Procedural), Shape;
    TiledCircles => Shape, Native(Procedural), Shape;
    TiledCloverleafs => Shape, Native(Procedural), Shape;
    TiledHexagons => Shape, Native(Procedural), Shape;
    // Geometric
    Position => Geometric, Native(Geometric), Arithmetic, reads_context;
    Normal => Geometric, Native(Geometric), Arithmetic, reads_context;
    Tangent => Geometric, Native(Geometric), Arithmetic, reads_context;
    Bitangent => Geometric, Native(Geometric), Arithmetic, reads_context;
    Bump => Geometric, Expanded, Texture;
    Texcoord => Geometric, Native(Geometric), Arithmetic, reads_context;
    GeomColor => Geometric, Native(Geometric), Arithmetic, reads_context;
    GeomPropValue => Geometric, Native(Geometric), Arithmetic, reads_context;
    GeomPropValueUniform => Geometric, Native(Geometric), Arithmetic, reads_context;
    // Application
    Frame => Application, Native(Geometric), Arithmetic, reads_context;
    Time => Application, Native(Geometric), Arithmetic, reads_context;
    // Math
    Add => Math, Native(Math), Arithmetic;
    Subtract => Math, Native(Math), Arithmetic;
    Multiply => Math, Native(Math), Arithmetic;
    Divide => Math, Native(Math), Arithmetic;
    Modulo => Math, Native(Math), Arithmetic;
    Fract => Math, Native(Math), Arithmetic;
    Invert => Math, Native(Math), Arithmetic;
    AbsVal => Math, Native(Math), Arithmetic;
    Sign => Math, Native(Math), Arithmetic;
    Floor => Math, Native(Math), Arithmetic;
    Ceil => Math, Native(Math), Arithmetic;
    Round => Math, Native(Math), Arithmetic;
    Power => Math, Native(Math), Transcendental, approximated;
    SafePower => Math, Native(Math), Transcendental;
    Sin => Math, Native(Math), Transcendental, approximated;
    Cos => Math, Native(Math), Transcendental, approximated;
    Tan => Math, Native(Math), Transcendental, approximated;
    Asin => Math, Native(Math), InverseTrig, approximated;
    Acos => Math, Native(Math), InverseTrig, approximated;
    Atan2 => Math, Native(Math), Transcendental, approximated;
    Sqrt => Math, Native(Math), Sqrt;
    Ln => Math, Native(Math), Transcendental, approximated;
    Exp => Math, Native(Math), Transcendental, approximated;
    Clamp => Math, Native(Math), Arithmetic;
    TriangleWave => Math, Native(Math), Arithmetic;
    Min => Math, Native(Math), Arithmetic;
    Max => Math, Native(Math), Arithmetic;
    MinComponent => Math, Native(Math), Arithmetic;
    MaxComponent => Math, Native(Math), Arithmetic;
    Normalize => Math, Native(Linalg), Sqrt;
    Magnitude => Math, Native(Linalg), Sqrt;
    Distance => Math, Native(Linalg), Sqrt;
    DotProduct => Math, Native(Linalg), Arithmetic;
    CrossProduct => Math, Native(Linalg), Arithmetic;
    TransformPoint => Math, Native(Linalg), Arithmetic, reads_context;
    TransformVector => Math, Native(Linalg), Arithmetic, reads_context;
    TransformNormal => Math, Native(Linalg), Arithmetic, reads_context;
    TransformMatrix => Math, Native(Linalg), Arithmetic;
    NormalMap => Math, Native(Linalg), Sqrt;
    HexTiledNormalMap => Math, Native(Texture), Texture, files(&[(0, None)]);
    CreateMatrix => Math, Native(Linalg), Arithmetic;
    Transpose => Math, Native(Linalg), Arithmetic;
    Determinant => Math, Native(Linalg), Arithmetic;
    InvertMatrix => Math, Native(Linalg), Arithmetic;
    Rotate2d => Math, Native(Linalg), Transcendental;
    Rotate3d => Math, Native(Linalg), Transcendental;
    Reflect => Math, Native(Linalg), Arithmetic;
    Refract => Math, Native(Linalg), Sqrt;
    Place2d => Math, Native(Linalg), Transcendental;
    Dot => Math, Native(Channel), Arithmetic;
    // Logical
    And => Logical, Native(Conditional), Arithmetic;
    Or => Logical, Native(Conditional), Arithmetic;
    Xor => Logical, Native(Conditional), Arithmetic;
    Not => Logical, Native(Conditional), Arithmetic;
    // Adjustment
    Contrast => Adjustment, Native(Adjust), Arithmetic;
    Remap => Adjustment, Native(Adjust), Arithmetic;
    Range => Adjustment, Native(Adjust), Transcendental;
    Smoothstep => Adjustment, Native(Adjust), Arithmetic;
    Luminance => Adjustment, Native(Adjust), Arithmetic;
    RgbToHsv => Adjustment, Native(Adjust), Arithmetic;
    HsvToRgb => Adjustment, Native(Adjust), Arithmetic;
    HsvAdjust => Adjustment, Native(Adjust), Arithmetic;
    Saturate => Adjustment, Native(Adjust), Arithmetic;
    ColorCorrect => Adjustment, Native(Adjust), Transcendental;
    // Compositing
    Premult => Compositing, Native(Compositing), Arithmetic;
    Unpremult => Compositing, Native(Compositing), Arithmetic;
    Plus => Compositing, Native(Compositing), Arithmetic;
    Minus => Compositing, Native(Compositing), Arithmetic;
    Difference => Compositing, Native(Compositing), Arithmetic;
    Burn => Compositing, Native(Compositing), Arithmetic;
    Dodge => Compositing, Native(Compositing), Arithmetic;
    Screen => Compositing, Native(Compositing), Arithmetic;
    Overlay => Compositing, Native(Compositing), Arithmetic;
    DisjointOver => Compositing, Native(Compositing), Arithmetic;
    In => Compositing, Native(Compositing), Arithmetic;
    Mask => Compositing, Native(Compositing), Arithmetic;
    Matte => Compositing, Native(Compositing), Arithmetic;
    Out => Compositing, Native(Compositing), Arithmetic;
    Over => Compositing, Native(Compositing), Arithmetic;
    Inside => Compositing, Native(Compositing), Arithmetic;
    Outside => Compositing, Native(Compositing), Arithmetic;
    Mix => Compositing, Native(Compositing), Arithmetic;
    // Conditional
    IfGreater => Conditional, Native(Conditional), Arithmetic;
    IfGreaterEq => Conditional, Native(Conditional), Arithmetic;
    IfEqual => Conditional, Native(Conditional), Arithmetic;
    Switch => Conditional, Native(Conditional), Arithmetic;
    // Channel
    Extract => Channel, Native(Channel), Arithmetic;
    Convert => Channel, Native(Channel), Arithmetic;
    Combine2 => Channel, Native(Channel), Arithmetic;
    Combine3 => Channel, Native(Channel), Arithmetic;
    Combine4 => Channel, Native(Channel), Arithmetic;
    Separate2 => Channel, Native(Channel), Arithmetic;
    Separate3 => Channel, Native(Channel), Arithmetic;
    Separate4 => Channel, Native(Channel), Arithmetic;
    // Convolution
    Blur => Convolution, Expanded, Texture;
    HeightToNormal => Convolution, Native(Texture), Texture;
    // ColorManagement
    ColorTransform => ColorManagement, Native(Texture), Texture;
    SurfaceUnlit => ColorManagement, Native(Shader), Arithmetic;
    SurfaceMaterial => ColorManagement, Native(Shader), Arithmetic;
    VolumeMaterial => ColorManagement, Native(Shader), Arithmetic;
}

/// How one type variant (nodedef) of an op was compiled by [`variants`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Its node was lowered so (the JIT's record, [`crate::codegen::CompiledMaterial::lowerings`]);
    /// a runtime entry is named by its full symbol.
    Lowered(Lowering),
    /// The builder made it a read of the shading context (`position`, `texcoord` with a
    /// constant set, ...): no op node remains.
    ContextRead,
    /// The builder expanded it into other ops.
    Expanded,
}

/// A type variant's outcome.
#[derive(Clone, Debug)]
pub struct Variant {
    /// The nodedef (`ND_add_float`).
    pub nodedef: String,
    /// Its op.
    pub op: Op,
    /// How it compiled.
    pub outcome: Outcome,
}

/// Compiles every type variant of every op (each embedded stdlib nodedef implemented by an
/// op, as a one-node graph with its default inputs, unfolded) and reports how its node
/// lowered. An error names the nodedef that does not build or compile, or whose node
/// lowered otherwise than its registry entry declares.
pub fn variants() -> Result<Vec<Variant>, String> {
    use crate::codegen::{CompiledMaterial, OptLevel};
    use crate::ir::{self, Expr, Request};
    use crate::library::{Impl, Library};
    let std = Library::stdlib();
    let mut out = vec![];
    for (k, nd) in std.nodedefs().iter().enumerate() {
        let Some(Impl::Native(op)) = std.implementation(crate::library::DefId(k as u32)) else {
            continue;
        };
        let multi = nd.outputs.len() > 1;
        let mut text = format!(
            "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <nodegraph name=\"g\">\n    \
             <{} name=\"n\" type=\"{}\" nodedef=\"{}\" />\n",
            nd.node,
            nd.ty().name(),
            nd.name
        );
        for o in &nd.outputs {
            let sel = if multi {
                format!(" output=\"{}\"", o.name)
            } else {
                String::new()
            };
            text.push_str(&format!(
                "    <output name=\"o_{}\" type=\"{}\" nodename=\"n\"{sel} />\n",
                o.name,
                o.ty.name()
            ));
        }
        text.push_str("  </nodegraph>\n</materialx>\n");
        let fail = |e: String| format!("{}: {e}", nd.name);
        let doc = std::sync::Arc::new(
            crate::front::load_str(&text, &nd.name, &Default::default())
                .map_err(|e| fail(e.to_string()))?,
        );
        let lib = std.for_document(&doc).map_err(|e| fail(e.to_string()))?;
        let opts = ir::BuildOptions {
            fold: false,
            ..Default::default()
        };
        let g = ir::build(&lib, &doc, &Request::All, &opts).map_err(|e| fail(e.to_string()))?;
        let cm = CompiledMaterial::compile(&g, OptLevel::Speed).map_err(|e| fail(e.to_string()))?;
        let declared = op.info().lowering;
        let has_node = g
            .nodes
            .iter()
            .any(|n| matches!(&n.expr, Expr::Op { op: o, .. } if *o == op));
        let outcome = match cm.lowerings().iter().find(|(o, _)| *o == op) {
            Some((_, l)) => {
                let ok = match (declared, l) {
                    (Lowering::Native(a), Lowering::Native(b)) => a == *b,
                    (Lowering::Runtime(stem), Lowering::Runtime(sym)) => {
                        sym.strip_prefix(stem).is_some_and(|r| r.starts_with('_'))
                    }
                    _ => false,
                };
                if !ok {
                    return Err(fail(format!("declared {declared:?}, lowered {l:?}")));
                }
                Outcome::Lowered(*l)
            }
            None if has_node => return Err(fail("its node was not lowered".into())),
            None if declared == Lowering::Expanded => Outcome::Expanded,
            None if g.nodes.iter().any(|n| matches!(n.expr, Expr::Geom(_))) => Outcome::ContextRead,
            None => return Err(fail(format!("declared {declared:?}, no node remains"))),
        };
        out.push(Variant {
            nodedef: nd.name.clone(),
            op,
            outcome,
        });
    }
    Ok(out)
}

/// The one-line summary of [`variants`]: `N ops, V type variants: A native, B runtime
/// entries, C context reads, D expanded by the builder, 0 host kernels` (the JIT has no
/// other lowering).
pub fn summary(v: &[Variant]) -> String {
    let count = |f: &dyn Fn(&Outcome) -> bool| v.iter().filter(|x| f(&x.outcome)).count();
    format!(
        "{} ops, {} type variants: {} native, {} runtime entries, {} context reads, {} expanded by the builder, 0 host kernels",
        Op::ALL.len(),
        v.len(),
        count(&|o| matches!(o, Outcome::Lowered(Lowering::Native(_)))),
        count(&|o| matches!(o, Outcome::Lowered(Lowering::Runtime(_)))),
        count(&|o| *o == Outcome::ContextRead),
        count(&|o| *o == Outcome::Expanded),
    )
}
