//! The stdlib node families, in library order. Each family states its variants once and
//! how a variant's ports follow from its types (see the parent module for the vocabulary).
//! Every nodedef is named `ND_<node><variant suffix>`, except the `ND_logical_*` ones.

use super::D::*;
use super::*;

const ADDRESS_MODES: &str = "constant,clamp,periodic,mirror";
const FILTERS: &str = "closest,linear,cubic";
const INTERPOLATIONS: &str = "linear,smooth,step";
const SPACES: &str = "model,object,world";
const LUMA_SPACES: &str = "acescg, rec709, rec2020, rec2100";
const LUMA_COEFFS: &str = "0.2722287,0.6740818,0.0536895, 0.2126,0.7152,0.0722, \
                           0.2627,0.6780,0.0593, 0.2627,0.6780,0.0593";
/// The ACEScg luma coefficients (the `lumacoeffs` default).
const ACESCG: &[f32] = &[0.2722287, 0.6740818, 0.0536895];
/// A tangent-space normal pointing straight out, as a color (0.5, 0.5, 1).
const FLAT_NORMAL: &[f32] = &[0.5, 0.5, 1.0];
const OPAQUE_BLACK: &[f32] = &[0.0, 0.0, 0.0, 1.0];

/// Every family, in library order.
pub(super) fn define(lib: &mut Lib) {
    materials_and_shaders(lib);
    textures(lib);
    procedurals(lib);
    noises(lib);
    randoms_and_patterns(lib);
    geometric(lib);
    math(lib);
    adjustment(lib);
    compositing(lib);
    conditional(lib);
    channel(lib);
    convolution_logic_organization(lib);
}

// ---- shared port groups and shapes ----------------------------------------------------------

fn uv() -> PortDef {
    geom("texcoord", &V2, "UV0")
}

fn pobject() -> PortDef {
    geom("position", &V3, "Pobject")
}

/// A 2d or 3d flavour of a procedural: (name suffix, nodegroup, coordinate input).
type Dim = (&'static str, &'static str, fn() -> PortDef);

/// `noise2d` samples `texcoord`, `noise3d` `position`.
fn dims() -> [Dim; 2] {
    [("2d", "procedural2d", uv), ("3d", "procedural3d", pobject)]
}

/// The world-space shading frame.
fn world_frame() -> Vec<PortDef> {
    vec![
        geom("normal", &V3, "Nworld"),
        geom("tangent", &V3, "Tworld"),
        geom("bitangent", &V3, "Bworld"),
    ]
}

fn lumacoeffs() -> PortDef {
    let p = inp("lumacoeffs", &C3, L(ACESCG));
    p.menu(LUMA_SPACES).menu_values(LUMA_COEFFS)
}

/// The filtering and frame inputs that end the file-based texture nodes (`image` labels them).
fn file_tail(labels: bool) -> Vec<PortDef> {
    let label = |p: PortDef, name: &str| if labels { p.ui(name) } else { p };
    vec![
        label(inp("filtertype", &S, Str("linear")), "Filter Type").menu(FILTERS),
        label(inp("framerange", &S, Zero), "Frame Range"),
        label(inp("frameoffset", &I, Zero), "Frame Offset"),
        label(
            inp("frameendaction", &S, Str("constant")),
            "Frame End Action",
        )
        .menu(ADDRESS_MODES),
    ]
    .into_iter()
    .map(Tweak::uni)
    .collect()
}

/// The tile placement controls of the hex-tiling nodes.
fn hextile_controls() -> Vec<PortDef> {
    vec![
        inp("tiling", &V2, One),
        inp("rotation", &F, One),
        inp("rotationrange", &V2, L(&[0.0, 360.0])),
        inp("scale", &F, One),
        inp("scalerange", &V2, L(&[0.5, 2.0])),
        inp("offset", &F, One),
        inp("offsetrange", &V2, L(&[0.0, 1.0])),
        inp("falloff", &F, Splat(0.5)),
    ]
}

/// `in` (type u) -> `out` (type t), passing `in` through.
fn unary(lib: &mut Lib, node: &str, group: &str, vars: &[Var], d: D) {
    lib.fam(node, group, vars, |v| {
        (vec![inp("in", &v.u, d)], vec![pass(&v.t, "in")])
    });
}

/// `in1` (type t) op `in2` (type u), passing `in1` through.
fn binary(lib: &mut Lib, node: &str, vars: &[Var], d1: D, d2: D) {
    lib.fam(node, "math", vars, |v| {
        let ins = vec![inp("in1", &v.t, d1), inp("in2", &v.u, d2)];
        (ins, vec![pass(&v.t, "in1")])
    });
}

/// `in` (type t) adjusted by controls of type u, passing `in` through.
fn adjust(lib: &mut Lib, node: &str, group: &str, vars: &[Var], controls: &[(&str, D)]) {
    lib.fam(node, group, vars, |v| {
        let mut ins = vec![inp("in", &v.t, Zero)];
        ins.extend(controls.iter().map(|(name, d)| inp(name, &v.u, *d)));
        (ins, vec![pass(&v.t, "in")])
    });
}

/// The plain variants of the usual types followed by their FA variants.
fn with_fa() -> Vec<Var> {
    [each(&FCV), fa(&CV)].concat()
}

// ---- families -------------------------------------------------------------------------------

fn materials_and_shaders(lib: &mut Lib) {
    lib.fam("surfacematerial", "material", &only(&MAT), |v| {
        let ins = vec![
            inp("surfaceshader", &SURF, Zero),
            inp("backsurfaceshader", &SURF, Zero),
            inp("displacementshader", &DISP, Zero),
        ];
        (ins, vec![out(&v.t, No)])
    });
    lib.fam("volumematerial", "material", &only(&MAT), |v| {
        (vec![inp("volumeshader", &VOL, Zero)], vec![out(&v.t, No)])
    });
    lib.fam("surface_unlit", "shader", &only(&SURF), |v| {
        let ins = vec![
            inp("emission", &F, One),
            inp("emission_color", &C3, One),
            inp("transmission", &F, Zero),
            inp("transmission_color", &C3, One),
            inp("opacity", &F, One),
        ];
        (ins, vec![out(&v.t, No)])
    });
}

fn textures(lib: &mut Lib) {
    lib.fam("image", "texture2d", &each(&FCV), |v| {
        let address = |axis: &str| {
            let p = inp(&format!("{axis}addressmode"), &S, Str("periodic"));
            let label = format!("Address Mode {}", axis.to_uppercase());
            p.menu(ADDRESS_MODES).ui(&label).uni()
        };
        let head = vec![
            inp("file", &FILE, Zero).ui("Filename").uni(),
            inp("layer", &S, Zero).ui("Layer").uni(),
            inp("default", &v.t, Zero).ui("Default Color"),
            uv().ui("Texture Coordinates"),
            address("u"),
            address("v"),
        ];
        ([head, file_tail(true)].concat(), vec![out(&v.t, Zero)])
    });
    lib.fam("tiledimage", "texture2d", &each(&FCV), |v| {
        let head = vec![
            inp("file", &FILE, Zero).uni(),
            inp("default", &v.t, Zero),
            uv(),
            inp("uvtiling", &V2, One),
            inp("uvoffset", &V2, Zero),
            inp("realworldimagesize", &V2, One).unittype("distance"),
            inp("realworldtilesize", &V2, One).unittype("distance"),
        ];
        ([head, file_tail(false)].concat(), vec![out(&v.t, Zero)])
    });
    lib.fam("latlongimage", "texture2d", &only(&C3), |v| {
        let ins = vec![
            inp("file", &FILE, Zero).uni().ui("Filename"),
            inp("default", &v.t, Zero).ui("Default Color"),
            inp("viewdir", &V3, Axis(2)).ui("View Direction"),
            inp("rotation", &F, Zero)
                .degrees()
                .range("0", "360")
                .ui("Longitude Offset"),
        ];
        (ins, vec![out(&v.t, Zero)])
    });
    lib.fam("hextiledimage", "texture2d", &each(&[C3, C4]), |v| {
        let head = vec![
            inp("file", &FILE, Zero).uni(),
            inp("default", &v.t, Zero),
            uv(),
        ];
        let tail = vec![inp("falloffcontrast", &F, Splat(0.5)), lumacoeffs()];
        let ins = [head, hextile_controls(), tail].concat();
        (ins, vec![out(&v.t, Zero)])
    });
    lib.fam("triplanarprojection", "texture3d", &each(&FCV), |v| {
        let per_axis = |prefix: &str, ty: &Type| {
            ["x", "y", "z"].map(|a| inp(&format!("{prefix}{a}"), ty, Zero).uni())
        };
        let rest = vec![
            inp("default", &v.t, Zero),
            pobject(),
            geom("normal", &V3, "Nobject"),
            inp("upaxis", &I, Int(2))
                .menu("X,Y,Z")
                .menu_values("0,1,2")
                .uni(),
            inp("blend", &F, One).range("0.0", "1.0"),
        ];
        let files = [per_axis("file", &FILE), per_axis("layer", &S)].concat();
        (
            [files, rest, file_tail(false)].concat(),
            vec![out(&v.t, Zero)],
        )
    });
}

fn procedurals(lib: &mut Lib) {
    let constants = [F, C3, C4, V2, V3, V4, B, I, M3, M4, S, FILE];
    lib.fam("constant", "procedural", &each(&constants), |v| {
        let value = inp("value", &v.t, Base).uni_if(v.t.is_string());
        (vec![value], vec![out(&v.t, Base)])
    });

    // ramp: up to ten (interval, color) control points; ramp_gradient handles one of them.
    let unit = |p: PortDef| p.range("0", "1");
    let rgba = |p: PortDef| p.range("0,0,0,0", "1,1,1,1");
    let interpolation = || {
        let p = inp("interpolation", &I, Int(1));
        p.menu(INTERPOLATIONS).menu_values("0,1,2")
    };
    lib.fam("ramp", "procedural2d", &only(&C4), |v| {
        let kind = inp("type", &I, Zero).menu("standard,radial,circular,box");
        let mut ins = vec![
            uv(),
            kind.menu_values("0,1,2,3"),
            interpolation(),
            inp("num_intervals", &I, Int(2)).range("2", "10"),
        ];
        for k in 1..=10 {
            let (interval, color) = if k == 1 {
                (Zero, L(OPAQUE_BLACK))
            } else {
                (One, One)
            };
            ins.push(unit(inp(&format!("interval{k}"), &F, interval)));
            ins.push(rgba(inp(&format!("color{k}"), &v.t, color)));
        }
        (ins, vec![out(&v.t, No)])
    });
    lib.fam("ramp_gradient", "procedural2d", &only(&C4), |v| {
        let ins = vec![
            unit(inp("x", &F, Zero)),
            unit(inp("interval1", &F, Zero)),
            unit(inp("interval2", &F, One)),
            rgba(inp("color1", &v.t, L(OPAQUE_BLACK))),
            rgba(inp("color2", &v.t, One)),
            interpolation(),
            rgba(inp("prev_color", &v.t, L(OPAQUE_BLACK))),
            inp("interval_num", &I, Int(1)),
            inp("num_intervals", &I, Int(2)),
        ];
        (ins, vec![out(&v.t, No)])
    });

    // Gradients between values at the sides or corners of the texture space.
    let ramps: [(&str, &[&str]); 3] = [
        ("ramplr", &["valuel", "valuer"]),
        ("ramptb", &["valuet", "valueb"]),
        ("ramp4", &["valuetl", "valuetr", "valuebl", "valuebr"]),
    ];
    for (node, values) in ramps {
        lib.fam(node, "procedural2d", &each(&FCV), |v| {
            let mut ins: Vec<PortDef> = values.iter().map(|n| inp(n, &v.t, Zero)).collect();
            ins.push(uv());
            (ins, vec![out(&v.t, Zero)])
        });
    }
    let splits = [
        ("splitlr", [("valuel", "Left"), ("valuer", "Right")]),
        ("splittb", [("valuet", "Top"), ("valueb", "Bottom")]),
    ];
    for (node, sides) in splits {
        lib.fam(node, "procedural2d", &each(&FCV), |v| {
            let mut ins: Vec<PortDef> = sides
                .iter()
                .map(|(n, label)| inp(n, &v.t, Zero).ui(label))
                .collect();
            ins.push(
                inp("center", &F, Splat(0.5))
                    .ui("Center")
                    .range("0.0", "1.0"),
            );
            ins.push(uv());
            (ins, vec![out(&v.t, Zero)])
        });
    }
}

fn noises(lib: &mut Lib) {
    // Amplitudes are vectors of the output's lanes (a float for float and FA variants).
    let amplitude = |v: &Var| inp("amplitude", &as_vector(&v.u), One);
    for (dim, group, coord) in dims() {
        lib.fam(&format!("noise{dim}"), group, &with_fa(), |v| {
            let ins = vec![amplitude(v), inp("pivot", &F, Zero), coord()];
            (ins, vec![out(&v.t, Zero)])
        });
    }
    for (dim, group, coord) in dims() {
        lib.fam(&format!("fractal{dim}"), group, &with_fa(), |v| {
            let ins = vec![
                amplitude(v),
                inp("octaves", &I, Int(3)),
                inp("lacunarity", &F, Splat(2.0)),
                inp("diminish", &F, Splat(0.5)),
                coord(),
            ];
            (ins, vec![out(&v.t, Zero)])
        });
    }
    for (dim, group, coord) in dims() {
        lib.fam(&format!("cellnoise{dim}"), group, &each(&[F]), |v| {
            (vec![coord()], vec![out(&v.t, Zero)])
        });
    }
    let cell_style = || {
        inp("style", &I, Zero)
            .menu("Distance,Solid")
            .menu_values("0,1")
    };
    for (dim, group, coord) in dims() {
        lib.fam(
            &format!("worleynoise{dim}"),
            group,
            &each(&[F, V2, V3]),
            |v| {
                let ins = vec![
                    coord(),
                    inp("jitter", &F, One),
                    cell_style().ui("Cell Style"),
                ];
                (ins, vec![out(&v.t, Zero)])
            },
        );
    }
    for (dim, group, coord) in dims() {
        lib.fam(&format!("unifiednoise{dim}"), group, &each(&[F]), |v| {
            let space = coord().ty;
            let common = |p: PortDef| p.folder("Common");
            let post = |p: PortDef| p.folder("Post Process");
            let fractal = |p: PortDef| p.folder("Fractal");
            let kind = inp("type", &I, Zero).menu("Perlin,Cell,Worley,Fractal");
            let ins = vec![
                common(coord()),
                common(inp("freq", &space, One)).ui("Frequency"),
                common(inp("offset", &space, Zero)).ui("Offset"),
                common(inp("jitter", &F, One))
                    .ui("Jitter")
                    .soft("0.0", "1.0"),
                post(inp("outmin", &F, Zero)).ui("Output Min"),
                post(inp("outmax", &F, One)).ui("Output Max"),
                post(inp("clampoutput", &B, Bool(true))).ui("Clamp Output"),
                fractal(inp("octaves", &I, Int(3))).ui("Octaves"),
                fractal(inp("lacunarity", &F, Splat(2.0))).ui("Lacunarity"),
                fractal(inp("diminish", &F, Splat(0.5)))
                    .ui("Diminish")
                    .soft("0.0", "1.0"),
                common(kind.menu_values("0,1,2,3"))
                    .ui("Noise Type")
                    .soft("0", "3"),
                cell_style().ui("Worley Cell Style"),
            ];
            (ins, vec![out(&v.t, Zero)])
        });
    }
    for (dim, group, coord) in dims() {
        lib.fam(&format!("flake{dim}"), group, &only(&I), |v| {
            let head = vec![
                inp("size", &F, Splat(0.01)),
                inp("roughness", &F, Splat(0.1)),
                inp("coverage", &F, Splat(0.5)),
                coord(),
            ];
            let outs = vec![
                outp("id", &v.t, Zero),
                outp("rand", &F, Zero),
                outp("presence", &F, Zero),
                // The reference gives the geomprop name as this output's default; not being
                // a vector3 value, it is kept as metadata.
                outp("flakenormal", &V3, No).m("default", "Nworld"),
            ];
            ([head, world_frame()].concat(), outs)
        });
    }
}

fn randoms_and_patterns(lib: &mut Lib) {
    lib.fam("randomfloat", "procedural", &from(&[F, I], &F), |v| {
        let ins = vec![
            inp("in", &v.u, Zero).ui("Input"),
            inp("min", &F, Zero).ui("Minimum"),
            inp("max", &F, One).ui("Maximum"),
            inp("seed", &I, Zero).ui("Seed"),
        ];
        (ins, vec![out(&v.t, No)])
    });
    lib.fam("randomcolor", "procedural3d", &from(&[F, I], &C3), |v| {
        let unit = |name: &str, d: D, label: &str| inp(name, &F, d).ui(label).soft("0.0", "1.0");
        let ins = vec![
            inp("in", &v.u, Zero).ui("Input").soft("0", "10"),
            unit("huelow", Zero, "Hue Low"),
            unit("huehigh", One, "Hue High"),
            unit("saturationlow", Splat(0.825), "Saturation Low"),
            unit("saturationhigh", One, "Saturation High"),
            unit("brightnesslow", One, "Brightness Low"),
            unit("brightnesshigh", One, "Brightness High"),
            inp("seed", &I, Zero).ui("Seed"),
        ];
        (ins, vec![out(&v.t, No)])
    });
    lib.fam("checkerboard", "procedural2d", &each(&[C3]), |v| {
        let ins = vec![
            inp("color1", &v.t, One).ui("Color 1"),
            inp("color2", &v.t, Zero).ui("Color 2"),
            inp("uvtiling", &V2, Splat(8.0)).ui("UV Tiling"),
            inp("uvoffset", &V2, Zero).ui("UV Offset"),
            uv().ui("Texture Coordinates"),
        ];
        (ins, vec![out(&v.t, No)])
    });

    // Shapes: a float mask around `center`; the line runs between two points.
    for node in ["line", "circle", "cloverleaf", "hexagon"] {
        lib.fam(node, "procedural2d", &each(&[F]), |v| {
            let mut ins = vec![uv(), inp("center", &V2, Zero)];
            if node == "line" {
                ins.push(inp("radius", &F, Splat(0.1)));
                ins.push(inp("point1", &V2, Splat(0.25)));
                ins.push(inp("point2", &V2, Splat(0.75)));
            } else {
                ins.push(inp("radius", &F, Splat(0.5)));
            }
            (ins, vec![out(&v.t, No)])
        });
    }
    // Tiled patterns: a color3 mask of tiled shapes.
    let tiled = [
        ("grid", "thickness", 0.05),
        ("crosshatch", "thickness", 0.05),
        ("tiledcircles", "size", 0.5),
        ("tiledcloverleafs", "size", 0.5),
        ("tiledhexagons", "size", 0.5),
    ];
    for (node, size, d) in tiled {
        lib.fam(node, "procedural2d", &each(&[C3]), |v| {
            let ins = vec![
                uv(),
                inp("uvtiling", &V2, One),
                inp("uvoffset", &V2, Zero),
                inp(size, &F, Splat(d)),
                inp("staggered", &B, Zero),
            ];
            (ins, vec![out(&v.t, No)])
        });
    }
}

fn geometric(lib: &mut Lib) {
    let g = "geometric";
    let space = || inp("space", &S, Str("object")).menu(SPACES).uni();
    let index = || inp("index", &I, Zero).uni();
    let frame = [
        ("position", false, Zero),
        ("normal", false, Axis(1)),
        ("tangent", true, Axis(0)),
        ("bitangent", true, Axis(2)),
    ];
    for (node, indexed, d) in frame {
        lib.fam(node, g, &each(&[V3]), |v| {
            let ins = if indexed {
                vec![space(), index()]
            } else {
                vec![space()]
            };
            (ins, vec![out(&v.t, d)])
        });
    }
    for (node, types) in [("texcoord", &[V2, V3][..]), ("geomcolor", &[F, C3, C4][..])] {
        lib.fam(node, g, &each(types), |v| {
            (vec![index()], vec![out(&v.t, Zero)])
        });
    }
    let props = [I, B, F, C3, C4, V2, V3, V4];
    lib.fam("geompropvalue", g, &each(&props), |v| {
        let ins = vec![inp("geomprop", &S, Zero).uni(), inp("default", &v.t, Zero)];
        (ins, vec![out(&v.t, Zero)])
    });
    lib.fam("geompropvalueuniform", g, &each(&[S, FILE]), |v| {
        let ins = vec![
            inp("geomprop", &S, Zero).uni(),
            inp("default", &v.t, Zero).uni(),
        ];
        (ins, vec![out(&v.t, Zero).uni()])
    });
    lib.fam("bump", g, &each(&[V3]), |v| {
        let labels = ["Normal", "Tangent", "Bitangent"];
        let frame = world_frame().into_iter().zip(labels).map(|(p, l)| p.ui(l));
        let mut ins = vec![
            inp("height", &F, Zero).ui("Height").soft("0.0", "1.0"),
            inp("scale", &F, One).ui("Scale").soft("0.0", "1.0"),
        ];
        ins.extend(frame);
        (ins, vec![out(&v.t, No)])
    });

    // Application.
    lib.fam("frame", "application", &each(&[F]), |v| {
        (vec![], vec![out(&v.t, One)])
    });
    lib.fam("time", "application", &each(&[F]), |v| {
        (vec![inp("fps", &F, Splat(24.0))], vec![out(&v.t, Zero)])
    });
}

fn math(lib: &mut Lib) {
    // Arithmetic. Matrices start from the identity.
    let sums = [
        each(&[F, I, C3, C4, V2, V3, V4, M3, M4]),
        fa(&[C3, C4, V2, V3, V4, M3, M4]),
    ];
    let sums = sums.concat();
    binary(lib, "add", &sums, Base, Zero);
    binary(lib, "subtract", &sums, Base, Zero);
    let products = [each(&[F, C3, C4, V2, V3, V4, M3, M4]), fa(&CV)].concat();
    binary(lib, "multiply", &products, Base, One);
    binary(lib, "divide", &products, Base, One);
    binary(lib, "modulo", &with_fa(), Zero, One);
    unary(lib, "fract", "math", &each(&FCV), Zero);
    adjust(lib, "invert", "math", &with_fa(), &[("amount", One)]);
    unary(lib, "absval", "math", &each(&FCV), Zero);
    // Rounding; the integer variants round a float.
    let rounding = [each(&FCV), vec![var("_integer", &I, &F)]].concat();
    for node in ["floor", "ceil", "round"] {
        unary(lib, node, "math", &rounding, Zero);
    }
    binary(lib, "power", &with_fa(), Zero, One);
    binary(lib, "safepower", &with_fa(), Zero, One);

    // Elementary functions, grouped by type.
    let elementary = each(&[F, V2, V3, V4]);
    for one in elementary.chunks(1) {
        for node in ["sin", "cos", "tan", "asin", "acos"] {
            unary(lib, node, "math", one, Zero);
        }
        lib.fam("atan2", "math", one, |v| {
            let ins = vec![inp("iny", &v.t, Zero), inp("inx", &v.t, One)];
            (ins, vec![pass(&v.t, "iny")])
        });
    }
    for one in elementary.chunks(1) {
        for (node, d) in [("sqrt", Zero), ("ln", One), ("exp", Zero)] {
            unary(lib, node, "math", one, d);
        }
    }
    unary(lib, "sign", "math", &each(&FCV), Zero);
    adjust(
        lib,
        "clamp",
        "math",
        &with_fa(),
        &[("low", Zero), ("high", One)],
    );
    binary(lib, "min", &with_fa(), Zero, Zero);
    binary(lib, "max", &with_fa(), Zero, Zero);

    // Reductions to a float.
    for node in ["mincomponent", "maxcomponent"] {
        lib.fam(node, "math", &from(&CV, &F), |v| {
            (vec![inp("in", &v.u, Zero)], vec![out(&v.t, Zero)])
        });
    }

    // Vector math.
    let vectors = [V2, V3, V4];
    unary(lib, "normalize", "math", &each(&vectors), Zero);
    lib.fam("magnitude", "math", &from(&vectors, &F), |v| {
        (vec![inp("in", &v.u, Zero)], vec![out(&v.t, Zero)])
    });
    lib.fam("distance", "math", &from(&vectors, &F), |v| {
        let ins = vec![
            inp("in1", &v.u, Zero).ui("in1"),
            inp("in2", &v.u, Zero).ui("in2"),
        ];
        (ins, vec![out(&v.t, No)])
    });
    lib.fam("dotproduct", "math", &from(&vectors, &F), |v| {
        let ins = vec![inp("in1", &v.u, Zero), inp("in2", &v.u, Zero)];
        (ins, vec![out(&v.t, Zero)])
    });
    binary(lib, "crossproduct", &each(&[V3]), Zero, Zero);
    let transforms = [
        ("transformpoint", Zero),
        ("transformvector", Zero),
        ("transformnormal", Axis(2)),
    ];
    for (node, d) in transforms {
        lib.fam(node, "math", &each(&[V3]), |v| {
            let ins = vec![
                inp("in", &v.t, d),
                inp("fromspace", &S, Zero).uni(),
                inp("tospace", &S, Zero).uni(),
            ];
            (ins, vec![pass(&v.t, "in")])
        });
    }
    let matrix_transforms = [
        var("_vector2M3", &V2, &M3),
        var("_vector3", &V3, &M3),
        var("_vector3M4", &V3, &M4),
        var("_vector4", &V4, &M4),
    ];
    lib.fam("transformmatrix", "math", &matrix_transforms, |v| {
        let ins = vec![inp("in", &v.t, Zero), inp("mat", &v.u, Base)];
        (ins, vec![pass(&v.t, "in")])
    });
    // Normal maps; `u` is the type of the scale.
    let normalmaps = [var("_float", &V3, &F), var("_vector2", &V3, &V2)];
    lib.fam("normalmap", "math", &normalmaps, |v| {
        let ins = vec![inp("in", &v.t, L(FLAT_NORMAL)), inp("scale", &v.u, One)];
        ([ins, world_frame()].concat(), vec![pass(&v.t, "normal")])
    });
    lib.fam("hextilednormalmap", "math", &each(&[V3]), |v| {
        let head = vec![
            inp("file", &FILE, Zero).uni(),
            inp("default", &v.t, L(FLAT_NORMAL)),
            uv(),
        ];
        let tail = vec![inp("strength", &F, One), inp("flip_g", &B, Zero)];
        let ins = [head, hextile_controls(), tail, world_frame()].concat();
        (ins, vec![out(&v.t, L(FLAT_NORMAL))])
    });

    // Matrices.
    let matrices = [M3, M4];
    unary(lib, "transpose", "math", &each(&matrices), Base);
    lib.fam("determinant", "math", &from(&matrices, &F), |v| {
        (vec![inp("in", &v.u, Base)], vec![out(&v.t, One)])
    });
    unary(lib, "invertmatrix", "math", &each(&matrices), Base);

    // Transformations of coordinates.
    lib.fam("rotate2d", "math", &each(&[V2]), |v| {
        let ins = vec![inp("in", &v.t, Zero), inp("amount", &F, Zero).degrees()];
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("rotate3d", "math", &each(&[V3]), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("amount", &F, Zero).degrees(),
            inp("axis", &v.t, Axis(1)),
        ];
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("place2d", "math", &each(&[V2]), |v| {
        let order = inp("operationorder", &I, Zero).menu("SRT, TRS");
        let ins = vec![
            inp("texcoord", &v.t, Zero),
            inp("pivot", &v.t, Zero),
            inp("scale", &v.t, One),
            inp("rotate", &F, Zero).degrees(),
            inp("offset", &v.t, Zero),
            order.menu_values("0, 1"),
        ];
        (ins, vec![pass(&v.t, "texcoord")])
    });
    lib.fam("trianglewave", "math", &each(&[F]), |v| {
        (vec![inp("in", &v.t, Zero)], vec![out(&v.t, No)])
    });
    for node in ["reflect", "refract"] {
        lib.fam(node, "math", &each(&[V3]), |v| {
            let mut ins = vec![inp("in", &v.t, Axis(0)), geom("normal", &v.t, "Nworld")];
            if node == "refract" {
                ins.push(inp("ior", &F, One));
            }
            (ins, vec![out(&v.t, No)])
        });
    }
}

fn adjustment(lib: &mut Lib) {
    let g = "adjustment";
    let remap = [
        ("inlow", Zero),
        ("inhigh", One),
        ("outlow", Zero),
        ("outhigh", One),
    ];
    adjust(lib, "remap", g, &with_fa(), &remap);
    adjust(
        lib,
        "smoothstep",
        g,
        &with_fa(),
        &[("low", Zero), ("high", One)],
    );
    let colors = [C3, C4];
    lib.fam("luminance", g, &each(&colors), |v| {
        (
            vec![inp("in", &v.t, Zero), lumacoeffs()],
            vec![pass(&v.t, "in")],
        )
    });
    unary(lib, "rgbtohsv", g, &each(&colors), Zero);
    unary(lib, "hsvtorgb", g, &each(&colors), Zero);
    adjust(
        lib,
        "contrast",
        g,
        &with_fa(),
        &[("amount", One), ("pivot", Splat(0.5))],
    );
    lib.fam("range", g, &with_fa(), |v| {
        let mut ins = vec![inp("in", &v.t, Zero)];
        for (name, d) in [
            ("inlow", Zero),
            ("inhigh", One),
            ("gamma", One),
            ("outlow", Zero),
            ("outhigh", One),
        ] {
            ins.push(inp(name, &v.u, d));
        }
        ins.push(inp("doclamp", &B, Zero));
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("hsvadjust", g, &each(&colors), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("amount", &V3, L(&[0.0, 1.0, 1.0])),
        ];
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("saturate", g, &each(&colors), |v| {
        let ins = vec![inp("in", &v.t, Zero), inp("amount", &F, One), lumacoeffs()];
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("colorcorrect", g, &each(&colors), |v| {
        // White; the color4 variant has alpha 0.
        let white = if v.t == C4 {
            L(&[1.0, 1.0, 1.0, 0.0])
        } else {
            One
        };
        let controls = [
            ("hue", Zero, "Hue", "1.0"),
            ("saturation", One, "Saturation", "1.0"),
            ("gamma", One, "Gamma", "3.0"),
            ("lift", Zero, "Lift", "1.0"),
            ("gain", One, "Gain", "1.0"),
            ("contrast", One, "Contrast", "1.0"),
            ("contrastpivot", Splat(0.5), "Contrast Pivot", "1.0"),
        ];
        let mut ins = vec![inp("in", &v.t, white).ui("Input Color")];
        for (name, d, label, max) in controls {
            ins.push(inp(name, &F, d).ui(label).soft("0.0", max));
        }
        ins.push(inp("exposure", &F, Zero).ui("Exposure").soft("-1.0", "1.0"));
        (ins, vec![out(&v.t, No)])
    });
}

fn compositing(lib: &mut Lib) {
    let g = "compositing";
    unary(lib, "premult", g, &each(&[C4]), L(OPAQUE_BLACK));
    unary(lib, "unpremult", g, &each(&[C4]), L(OPAQUE_BLACK));
    // fg over bg, faded by mix; the output passes bg through.
    let blends = [
        (
            &[
                "plus",
                "minus",
                "difference",
                "burn",
                "dodge",
                "screen",
                "overlay",
            ][..],
            &[F, C3, C4][..],
        ),
        (
            &["disjointover", "in", "mask", "matte", "out", "over"][..],
            &[C4][..],
        ),
    ];
    for (nodes, types) in blends {
        for node in nodes {
            lib.fam(node, g, &each(types), |v| {
                let ins = vec![
                    inp("fg", &v.t, Zero),
                    inp("bg", &v.t, Zero),
                    inp("mix", &F, One),
                ];
                (ins, vec![pass(&v.t, "bg")])
            });
        }
    }
    for (node, mask) in [("inside", One), ("outside", Zero)] {
        lib.fam(node, g, &each(&[F, C3, C4]), |v| {
            let ins = vec![inp("in", &v.t, Zero), inp("mask", &F, mask)];
            (ins, vec![pass(&v.t, "in")])
        });
    }
    // mix: a float mix for every type, and a per-lane mix (`_<t>_<t>`) for colors and vectors.
    let mut mixes = tagged(&[F], "", &F);
    for t in CV {
        mixes.push(var(&format!("_{t}"), &t, &F));
        mixes.push(var(&format!("_{t}_{t}"), &t, &t));
    }
    mixes.extend(tagged(&[SURF, DISP, VOL], "", &F));
    lib.fam("mix", g, &mixes, |v| {
        let mix = inp("mix", &v.u, Zero).soft(&splat_text(&v.u, 0.0), &splat_text(&v.u, 1.0));
        let ins = vec![inp("fg", &v.t, Zero), inp("bg", &v.t, Zero), mix];
        (ins, vec![pass(&v.t, "bg")])
    });
}

fn conditional(lib: &mut Lib) {
    // The comparisons: variants per result type, comparing floats (no tag), integers (I) or,
    // for ifequal, booleans (B). A boolean result is the comparison itself.
    let results = [F, I, C3, C4, V2, V3, V4, M3, M4, B];
    for (node, value1) in [("ifgreater", One), ("ifgreatereq", One), ("ifequal", Zero)] {
        let mut vars = [tagged(&results, "", &F), tagged(&results, "I", &I)].concat();
        if node == "ifequal" {
            vars.extend(tagged(&results, "B", &B));
        }
        lib.fam(node, "conditional", &vars, |v| {
            let value1 = if v.t == B && v.u != B { One } else { value1 };
            let mut ins = vec![inp("value1", &v.u, value1), inp("value2", &v.u, Zero)];
            if v.t == B {
                return (ins, vec![out(&v.t, Zero)]);
            }
            ins.extend(numbered(2, &v.t, Zero));
            (ins, vec![pass(&v.t, "in1")])
        });
    }
    let switched = [F, C3, C4, V2, V3, V4, M3, M4];
    let vars = [tagged(&switched, "", &F), tagged(&switched, "I", &I)].concat();
    lib.fam("switch", "conditional", &vars, |v| {
        let mut ins = numbered(10, &v.t, Zero);
        ins.push(inp("which", &v.u, Zero));
        (ins, vec![pass(&v.t, "in1")])
    });
}

fn channel(lib: &mut Lib) {
    let g = "channel";
    // convert: `_<from>_<to>`; t is the target type, u the source type.
    let mut pairs = vec![];
    for from in FCV {
        for to in CV.iter().filter(|t| **t != from) {
            pairs.push(var(&format!("_{from}_{to}"), to, &from));
        }
    }
    for (from, other) in [(B, I), (I, B)] {
        for to in [F, C3, C4, V2, V3, V4, other] {
            pairs.push(var(&format!("_{from}_{to}"), &to, &from));
        }
    }
    for to in [C3, C4, F, V2, V3, V4, I, B] {
        pairs.push(var(&format!("_{to}_surfaceshader"), &SURF, &to));
    }
    lib.fam("convert", g, &pairs, |v| {
        (vec![inp("in", &v.u, Zero)], vec![out(&v.t, Zero)])
    });
    // The conversions to a shader are versioned, in their own group.
    for nd in lib
        .defs
        .iter_mut()
        .filter(|nd| nd.ty() == SURF && nd.node == "convert")
    {
        nd.nodegroup = "shader".to_string();
        nd.version = Some("1.0".to_string());
        nd.isdefaultversion = true;
    }

    let combine2 = [
        var("_vector2", &V2, &F),
        var("_color4CF", &C4, &C3),
        var("_vector4VF", &V4, &V3),
        var("_vector4VV", &V4, &V2),
    ];
    lib.fam("combine2", g, &combine2, |v| {
        // The second part fills the lanes the first leaves: a float, or the other half.
        let rest = if v.u == V2 && v.t == V4 { V2 } else { F };
        (
            vec![inp("in1", &v.u, Zero), inp("in2", &rest, Zero)],
            vec![out(&v.t, Zero)],
        )
    });
    for types in [[C3, V3], [C4, V4]] {
        lib.fam(
            &format!("combine{}", dim(&types[0])),
            g,
            &each(&types),
            |v| (numbered(dim(&v.t), &F, Zero), vec![out(&v.t, Zero)]),
        );
    }
    // creatematrix: rows of the identity (a vector3 fourth row is the zero translation).
    let creatematrix = [
        var("_vector3_matrix33", &M3, &V3),
        var("_vector3_matrix44", &M4, &V3),
        var("_vector4_matrix44", &M4, &V4),
    ];
    lib.fam("creatematrix", "math", &creatematrix, |v| {
        let row = |k: usize| if k < dim(&v.u) { Axis(k) } else { Zero };
        let rows = (0..dim(&v.t)).map(|k| inp(&format!("in{}", k + 1), &v.u, row(k)));
        (rows.collect(), vec![out(&v.t, Base)])
    });
    // extract: a lane of a vector, a row of a matrix.
    let mut extracts = from(&CV, &F);
    extracts.extend([var("_matrix33", &V3, &M3), var("_matrix44", &V4, &M4)]);
    lib.fam("extract", g, &extracts, |v| {
        let last = (dim(&v.u) - 1).to_string();
        let index = inp("index", &I, Zero).range("0", &last).uni();
        (vec![inp("in", &v.u, Zero), index], vec![out(&v.t, Zero)])
    });
    for types in [&[V2][..], &[C3, V3][..], &[C4, V4][..]] {
        let n = dim(&types[0]);
        lib.fam(&format!("separate{n}"), g, &from(types, &F), |v| {
            let lanes = if matches!(v.u, Type::Color3 | Type::Color4) {
                "rgba"
            } else {
                "xyzw"
            };
            let outs = lanes[..n]
                .chars()
                .map(|c| outp(&format!("out{c}"), &v.t, Zero));
            (vec![inp("in", &v.u, Zero)], outs.collect())
        });
    }
}

fn convolution_logic_organization(lib: &mut Lib) {
    lib.fam("blur", "convolution2d", &each(&FCV), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("size", &F, Zero),
            inp("filtertype", &S, Str("box")).menu("box,gaussian").uni(),
        ];
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("heighttonormal", "convolution2d", &each(&[V3]), |v| {
        let scale = inp("scale", &F, One)
            .m("uimin", "0.0")
            .m("uisoftmax", "5.0");
        (
            vec![inp("in", &F, Zero), scale, uv()],
            vec![out(&v.t, L(FLAT_NORMAL))],
        )
    });

    for node in ["and", "or", "xor"] {
        let ports = (numbered(2, &B, Zero), vec![pass(&B, "in1")]);
        lib.add(&format!("ND_logical_{node}"), node, "conditional", ports);
    }
    let not = (vec![inp("in", &B, Zero)], vec![out(&B, Bool(true))]);
    lib.add("ND_logical_not", "not", "conditional", not);

    let dotted = [
        F, C3, C4, V2, V3, V4, B, I, M3, M4, S, FILE, SURF, DISP, VOL, LIGHT,
    ];
    lib.fam("dot", "organization", &each(&dotted), |v| {
        let ins = vec![inp("in", &v.t, Base), inp("note", &S, Zero).uni()];
        (ins, vec![pass(&v.t, "in")])
    });
}
