//! The native operations: one per stdlib node category that the project implements natively.
//!
//! The IR names an operation by [`Op`] and gives it typed arguments in nodedef input order;
//! the meaning of an op for each type variant (broadcast of `FA` operands, per-lane
//! application) is defined by the evaluators (the interpreter and codegen), not here.

macro_rules! ops {
    ($($variant:ident = $name:literal),* $(,)?) => {
        /// A native operation (a stdlib node category).
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Op {
            $(
                #[doc = concat!("The `", $name, "` node.")]
                $variant,
            )*
        }

        impl Op {
            /// Every op, in declaration order.
            pub const ALL: &'static [Op] = &[$(Op::$variant),*];

            /// The op for a node category.
            pub fn from_category(category: &str) -> Option<Op> {
                match category {
                    $($name => Some(Op::$variant),)*
                    _ => None,
                }
            }

            /// The node category.
            pub fn name(self) -> &'static str {
                match self {
                    $(Op::$variant => $name,)*
                }
            }
        }
    };
}

ops! {
    // texture
    Image = "image", TiledImage = "tiledimage", LatLongImage = "latlongimage",
    HexTiledImage = "hextiledimage", TriplanarProjection = "triplanarprojection",
    // procedural
    Constant = "constant", RampLr = "ramplr", RampTb = "ramptb", Ramp4 = "ramp4", Ramp = "ramp",
    RampGradient = "ramp_gradient", SplitLr = "splitlr", SplitTb = "splittb",
    RandomFloat = "randomfloat", RandomColor = "randomcolor",
    // noise
    Noise2d = "noise2d", Noise3d = "noise3d", Fractal2d = "fractal2d", Fractal3d = "fractal3d",
    CellNoise2d = "cellnoise2d", CellNoise3d = "cellnoise3d", WorleyNoise2d = "worleynoise2d",
    WorleyNoise3d = "worleynoise3d", UnifiedNoise2d = "unifiednoise2d",
    UnifiedNoise3d = "unifiednoise3d", Flake2d = "flake2d", Flake3d = "flake3d",
    // shape
    Checkerboard = "checkerboard", Line = "line", Circle = "circle", Cloverleaf = "cloverleaf",
    Hexagon = "hexagon", Grid = "grid", Crosshatch = "crosshatch", TiledCircles = "tiledcircles",
    TiledCloverleafs = "tiledcloverleafs", TiledHexagons = "tiledhexagons",
    // geometric
    Position = "position", Normal = "normal", Tangent = "tangent", Bitangent = "bitangent",
    Bump = "bump", Texcoord = "texcoord", GeomColor = "geomcolor",
    GeomPropValue = "geompropvalue", GeomPropValueUniform = "geompropvalueuniform",
    // application
    Frame = "frame", Time = "time",
    // math
    Add = "add", Subtract = "subtract", Multiply = "multiply", Divide = "divide",
    Modulo = "modulo", Fract = "fract", Invert = "invert", AbsVal = "absval", Sign = "sign",
    Floor = "floor", Ceil = "ceil", Round = "round", Power = "power", SafePower = "safepower",
    Sin = "sin", Cos = "cos", Tan = "tan", Asin = "asin", Acos = "acos", Atan2 = "atan2",
    Sqrt = "sqrt", Ln = "ln", Exp = "exp", Clamp = "clamp", TriangleWave = "trianglewave",
    Min = "min", Max = "max", MinComponent = "mincomponent", MaxComponent = "maxcomponent",
    Normalize = "normalize", Magnitude = "magnitude", Distance = "distance",
    DotProduct = "dotproduct", CrossProduct = "crossproduct",
    TransformPoint = "transformpoint", TransformVector = "transformvector",
    TransformNormal = "transformnormal", TransformMatrix = "transformmatrix",
    NormalMap = "normalmap", HexTiledNormalMap = "hextilednormalmap",
    CreateMatrix = "creatematrix", Transpose = "transpose", Determinant = "determinant",
    InvertMatrix = "invertmatrix", Rotate2d = "rotate2d", Rotate3d = "rotate3d",
    Reflect = "reflect", Refract = "refract", Place2d = "place2d", Dot = "dot",
    // logical
    And = "and", Or = "or", Xor = "xor", Not = "not",
    // adjustment
    Contrast = "contrast", Remap = "remap", Range = "range", Smoothstep = "smoothstep",
    Luminance = "luminance", RgbToHsv = "rgbtohsv", HsvToRgb = "hsvtorgb",
    HsvAdjust = "hsvadjust", Saturate = "saturate", ColorCorrect = "colorcorrect",
    // compositing
    Premult = "premult", Unpremult = "unpremult", Plus = "plus", Minus = "minus",
    Difference = "difference", Burn = "burn", Dodge = "dodge", Screen = "screen",
    Overlay = "overlay", DisjointOver = "disjointover", In = "in", Mask = "mask",
    Matte = "matte", Out = "out", Over = "over", Inside = "inside", Outside = "outside",
    Mix = "mix",
    // conditional
    IfGreater = "ifgreater", IfGreaterEq = "ifgreatereq", IfEqual = "ifequal", Switch = "switch",
    // channel
    Extract = "extract", Convert = "convert", Combine2 = "combine2", Combine3 = "combine3",
    Combine4 = "combine4", Separate2 = "separate2", Separate3 = "separate3",
    Separate4 = "separate4",
    // convolution
    Blur = "blur", HeightToNormal = "heighttonormal",
    // shader
    // color management (inserted by the IR builder for `colorspace`; not a document category)
    ColorTransform = "mxjit:colortransform",
    SurfaceUnlit = "surface_unlit", SurfaceMaterial = "surfacematerial",
    VolumeMaterial = "volumematerial",
}

impl Op {
    /// The texture, convolution and bump ops: the nodes that read files or need values at
    /// other shading points (tests count the graphs that have them; the random-graph test
    /// leaves them out, tests/mxjit/textures.rs covers them).
    pub const TEXTURE_AND_CONVOLUTION: &'static [Op] = &[
        Op::Image,
        Op::TiledImage,
        Op::LatLongImage,
        Op::HexTiledImage,
        Op::TriplanarProjection,
        Op::HexTiledNormalMap,
        Op::Blur,
        Op::HeightToNormal,
        Op::Bump,
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for op in Op::ALL {
            assert_eq!(Op::from_category(op.name()), Some(*op));
        }
        assert_eq!(Op::ALL.len(), 148);
    }
}
