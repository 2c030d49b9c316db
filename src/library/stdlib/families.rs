//! The stdlib node families, in library order. Each family states its variants once and
//! how a variant's ports follow from its types (see the parent module for the vocabulary).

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
const DOC_UV: &str = "The input 2d space. Default is the first texture coordinates.";
const DOC_P: &str = "The input 3d space. Default is position in object-space.";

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

// ---- shared port groups -------------------------------------------------------------------

fn uv() -> PortDef {
    geom("texcoord", &V2, "UV0")
}

fn pobject() -> PortDef {
    geom("position", &V3, "Pobject")
}

/// A 2d or 3d flavour of a procedural: `noise2d` samples `texcoord`, `noise3d` `position`.
struct Dim {
    suffix: &'static str,
    group: &'static str,
    coord: fn() -> PortDef,
    coord_doc: &'static str,
    /// The vector type of the space.
    vec: Type,
}

fn dims() -> [Dim; 2] {
    [
        Dim {
            suffix: "2d",
            group: "procedural2d",
            coord: uv,
            coord_doc: DOC_UV,
            vec: V2,
        },
        Dim {
            suffix: "3d",
            group: "procedural3d",
            coord: pobject,
            coord_doc: DOC_P,
            vec: V3,
        },
    ]
}

/// The world-space shading frame an input set defaults to.
fn world_frame() -> Vec<PortDef> {
    vec![
        geom("normal", &V3, "Nworld"),
        geom("tangent", &V3, "Tworld"),
        geom("bitangent", &V3, "Bworld"),
    ]
}

fn documented_world_frame() -> Vec<PortDef> {
    let docs = [
        "Surface normal; defaults to the current world-space normal.",
        "Surface tangent vector, defaults to the current world-space tangent vector.",
        "Surface bitangent vector, defaults to the current world-space bitangent vector.",
    ];
    world_frame()
        .into_iter()
        .zip(docs)
        .map(|(p, d)| p.doc(d))
        .collect()
}

fn lumacoeffs() -> PortDef {
    inp("lumacoeffs", &C3, L(ACESCG))
        .menu(LUMA_SPACES)
        .menu_values(LUMA_COEFFS)
}

/// The filtering and frame inputs that end the file-based texture nodes (`image` labels them).
fn file_tail(labels: bool) -> Vec<PortDef> {
    let label = |p: PortDef, name: &str| if labels { p.ui(name) } else { p };
    vec![
        label(
            inp("filtertype", &S, Str("linear")).menu(FILTERS),
            "Filter Type",
        )
        .uni(),
        label(inp("framerange", &S, Zero), "Frame Range").uni(),
        label(inp("frameoffset", &I, Zero), "Frame Offset").uni(),
        label(
            inp("frameendaction", &S, Str("constant")).menu(ADDRESS_MODES),
            "Frame End Action",
        )
        .uni(),
    ]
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

/// `in` -> `out` of the variant's types, passing `in` through.
fn unary(lib: &mut Lib, node: &str, group: &str, vars: &[Var], d: D) {
    lib.fam(node, group, vars, |v| {
        (vec![inp("in", &v.u, d)], vec![pass(&v.t, "in")])
    });
}

/// `in1` (type t) op `in2` (type u), passing `in1` through.
fn binary(lib: &mut Lib, node: &str, vars: &[Var], d1: D, d2: D) {
    lib.fam(node, "math", vars, |v| {
        (
            vec![inp("in1", &v.t, d1), inp("in2", &v.u, d2)],
            vec![pass(&v.t, "in1")],
        )
    });
}

/// The plain variants of the usual types followed by their FA variants.
fn with_fa() -> Vec<Var> {
    [each(&FCV), fa(&CV)].concat()
}

// ---- families -------------------------------------------------------------------------------

fn materials_and_shaders(lib: &mut Lib) {
    let shaders = vec![
        inp("surfaceshader", &SURF, Zero),
        inp("backsurfaceshader", &SURF, Zero),
        inp("displacementshader", &DISP, Zero),
    ];
    let material = || vec![out(&MAT, No)];
    lib.add(
        "ND_surfacematerial",
        "surfacematerial",
        "material",
        (shaders, material()),
    );
    let volume = vec![inp("volumeshader", &VOL, Zero)];
    lib.add(
        "ND_volumematerial",
        "volumematerial",
        "material",
        (volume, material()),
    );
    let unlit = vec![
        inp("emission", &F, One).doc("Surface emission amount."),
        inp("emission_color", &C3, One).doc("Surface emission color."),
        inp("transmission", &F, Zero).doc("Surface transmission amount."),
        inp("transmission_color", &C3, One).doc("Surface transmission color."),
        inp("opacity", &F, One).doc("Surface cutout opacity."),
    ];
    lib.add(
        "ND_surface_unlit",
        "surface_unlit",
        "shader",
        (unlit, vec![out(&SURF, No)]),
    )
    .doc("Construct a surface shader from emission and transmission values.");
}

fn textures(lib: &mut Lib) {
    lib.fam("image", "texture2d", &each(&FCV), |v| {
        let address = |axis: &str| {
            inp(&format!("{axis}addressmode"), &S, Str("periodic"))
                .menu(ADDRESS_MODES)
                .ui(&format!("Address Mode {}", axis.to_uppercase()))
                .uni()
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
    let latlong = vec![
        inp("file", &FILE, Zero).uni().ui("Filename"),
        inp("default", &C3, Zero).ui("Default Color"),
        inp("viewdir", &V3, Axis(2)).ui("View Direction"),
        inp("rotation", &F, Zero)
            .degrees()
            .range("0", "360")
            .ui("Longitude Offset"),
    ];
    lib.add(
        "ND_latlongimage",
        "latlongimage",
        "texture2d",
        (latlong, vec![out(&C3, Zero)]),
    );
    lib.fam("hextiledimage", "texture2d", &each(&[C3, C4]), |v| {
        let head = vec![
            inp("file", &FILE, Zero).uni(),
            inp("default", &v.t, Zero),
            uv(),
        ];
        let tail = vec![inp("falloffcontrast", &F, Splat(0.5)), lumacoeffs()];
        (
            [head, hextile_controls(), tail].concat(),
            vec![out(&v.t, Zero)],
        )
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
        let ins = [
            per_axis("file", &FILE).to_vec(),
            per_axis("layer", &S).to_vec(),
            rest,
            file_tail(false),
        ];
        (ins.concat(), vec![out(&v.t, Zero)])
    });
}

fn procedurals(lib: &mut Lib) {
    let constants = [F, C3, C4, V2, V3, V4, B, I, M3, M4, S, FILE];
    lib.fam("constant", "procedural", &each(&constants), |v| {
        let value = inp("value", &v.t, Base).uni_if(v.t.is_string());
        (vec![value], vec![out(&v.t, Base)])
    });

    // ramp: up to ten (interval, color) control points.
    let unit = |p: PortDef| p.range("0", "1");
    let rgba = |p: PortDef| p.range("0,0,0,0", "1,1,1,1");
    let interpolation = || {
        inp("interpolation", &I, Int(1))
            .menu(INTERPOLATIONS)
            .menu_values("0,1,2")
    };
    let mut ramp = vec![
        uv(),
        inp("type", &I, Zero)
            .menu("standard,radial,circular,box")
            .menu_values("0,1,2,3"),
        interpolation(),
        inp("num_intervals", &I, Int(2)).range("2", "10"),
    ];
    for k in 1..=10 {
        let first = k == 1;
        ramp.push(unit(inp(
            &format!("interval{k}"),
            &F,
            if first { Zero } else { One },
        )));
        let color = if first { L(OPAQUE_BLACK) } else { One };
        ramp.push(rgba(inp(&format!("color{k}"), &C4, color)));
    }
    lib.add(
        "ND_ramp",
        "ramp",
        "procedural2d",
        (ramp, vec![out(&C4, No)]),
    );
    let gradient = vec![
        unit(inp("x", &F, Zero)),
        unit(inp("interval1", &F, Zero)),
        unit(inp("interval2", &F, One)),
        rgba(inp("color1", &C4, L(OPAQUE_BLACK))),
        rgba(inp("color2", &C4, One)),
        interpolation(),
        rgba(inp("prev_color", &C4, L(OPAQUE_BLACK))),
        inp("interval_num", &I, Int(1)),
        inp("num_intervals", &I, Int(2)),
    ];
    lib.add(
        "ND_ramp_gradient",
        "ramp_gradient",
        "procedural2d",
        (gradient, vec![out(&C4, No)]),
    );

    let corners: [(&str, &[&str]); 3] = [
        ("ramplr", &["valuel", "valuer"]),
        ("ramptb", &["valuet", "valueb"]),
        ("ramp4", &["valuetl", "valuetr", "valuebl", "valuebr"]),
    ];
    for (node, values) in corners {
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
    for d in dims() {
        lib.fam(&format!("noise{}", d.suffix), d.group, &with_fa(), |v| {
            let ins = vec![amplitude(v), inp("pivot", &F, Zero), (d.coord)()];
            (ins, vec![out(&v.t, Zero)])
        });
    }
    for d in dims() {
        lib.fam(&format!("fractal{}", d.suffix), d.group, &with_fa(), |v| {
            let ins = vec![
                amplitude(v),
                inp("octaves", &I, Int(3)),
                inp("lacunarity", &F, Splat(2.0)),
                inp("diminish", &F, Splat(0.5)),
                (d.coord)(),
            ];
            (ins, vec![out(&v.t, Zero)])
        });
    }
    for d in dims() {
        lib.fam(
            &format!("cellnoise{}", d.suffix),
            d.group,
            &each(&[F]),
            |v| (vec![(d.coord)()], vec![out(&v.t, Zero)]),
        );
    }
    let cell_style = || {
        inp("style", &I, Zero)
            .menu("Distance,Solid")
            .menu_values("0,1")
    };
    for d in dims() {
        lib.fam(
            &format!("worleynoise{}", d.suffix),
            d.group,
            &each(&[F, V2, V3]),
            |v| {
                let ins = vec![
                    (d.coord)(),
                    inp("jitter", &F, One),
                    cell_style().ui("Cell Style"),
                ];
                (ins, vec![out(&v.t, Zero)])
            },
        );
    }
    for d in dims() {
        let n = d.vec.lanes().unwrap();
        let tuple = |x: &str| vec![x; n].join(",");
        let common = |p: PortDef| p.folder("Common");
        let post = |p: PortDef| p.folder("Post Process");
        let fractal = |p: PortDef| p.folder("Fractal");
        let ins = vec![
            common((d.coord)()).doc(d.coord_doc),
            common(inp("freq", &d.vec, One))
                .ui("Frequency")
                .doc(&format!(
                    "Adjusts the noise frequency, with higher values producing smaller noise \
                 shapes. Default is ({}).",
                    tuple("1")
                )),
            common(inp("offset", &d.vec, Zero))
                .ui("Offset")
                .doc(&format!(
                    "Shift the noise in {} space. Default is ({}).",
                    d.suffix,
                    tuple("0")
                )),
            common(inp("jitter", &F, One))
                .ui("Jitter")
                .soft("0.0", "1.0")
                .doc(
                    "Adjust uniformity of Worley noise; for other noise types jitters the results.",
                ),
            post(inp("outmin", &F, Zero))
                .ui("Output Min")
                .doc("The lowest values fit to the noise. Default is 0.0."),
            post(inp("outmax", &F, One))
                .ui("Output Max")
                .doc("The highest values fit to the noise. Default is 1.0."),
            post(inp("clampoutput", &B, Bool(true)))
                .ui("Clamp Output")
                .doc("Clamp the output to the min and max output values."),
            fractal(inp("octaves", &I, Int(3)))
                .ui("Octaves")
                .doc("The number of octaves of Fractal noise to be generated. Default is 3."),
            fractal(inp("lacunarity", &F, Splat(2.0)))
                .ui("Lacunarity")
                .doc(
                    "The exponential scale between successive octaves of Fractal noise. \
                 Default is 2.0.",
                ),
            fractal(inp("diminish", &F, Splat(0.5)))
                .ui("Diminish")
                .soft("0.0", "1.0")
                .doc(
                    "The rate at which noise amplitude is diminished for each octave of \
                     Fractal noise. Default is 0.5.",
                ),
            common(inp("type", &I, Zero))
                .ui("Noise Type")
                .soft("0", "3")
                .menu("Perlin,Cell,Worley,Fractal")
                .menu_values("0,1,2,3")
                .doc(
                    "Menu to select the type of noise: Perlin, Cell, Worley, or Fractal. \
                     Default is Perlin.",
                ),
            cell_style()
                .ui("Worley Cell Style")
                .doc("Sets the style of cell used when Noise Type is set to Worley."),
        ];
        let name = format!("ND_unifiednoise{}_float", d.suffix);
        let node = format!("unifiednoise{}", d.suffix);
        lib.add(&name, &node, d.group, (ins, vec![out(&F, Zero)]));
    }
    for d in dims() {
        let ins = [
            vec![
                inp("size", &F, Splat(0.01)).doc("Size of individual flakes."),
                inp("roughness", &F, Splat(0.1)).doc("Roughness of the flake normal distribution."),
                inp("coverage", &F, Splat(0.5))
                    .doc("Density of flake coverage (0 = no flakes, 1 = full coverage)."),
                (d.coord)().doc(d.coord_doc),
            ],
            documented_world_frame(),
        ];
        let outs = vec![
            outp("id", &I, Zero).doc(
                "Stable pseudo-random integer label for the selected flake, not guaranteed \
                 to be unique (0 for no flake).",
            ),
            outp("rand", &F, Zero)
                .doc("Random value per flake for additional variation (0 for no flake)."),
            outp("presence", &F, Zero).doc(
                "Depth-based presence value per flake for additional variation (0 for no \
                 flake).",
            ),
            // The reference writes the geomprop name as the default of this output; it is not
            // a vector3 value, so it is kept as metadata.
            outp("flakenormal", &V3, No)
                .m("default", "Nworld")
                .doc("The computed flake normal (base normal if no flake present)."),
        ];
        let node = format!("flake{}", d.suffix);
        lib.add(&format!("ND_{node}"), &node, d.group, (ins.concat(), outs));
    }
}

fn randoms_and_patterns(lib: &mut Lib) {
    lib.fam("randomfloat", "procedural", &from(&[F, I], &F), |v| {
        // Only the float-seeded variant documents its inputs.
        let doc = |p: PortDef, d: &str| if v.u == F { p.doc(d) } else { p };
        let ins = vec![
            doc(
                inp("in", &v.u, Zero).ui("Input"),
                "Initial randomization seed.",
            ),
            doc(
                inp("min", &F, Zero).ui("Minimum"),
                "The minimum output value.",
            ),
            doc(
                inp("max", &F, One).ui("Maximum"),
                "The maximum output value.",
            ),
            doc(inp("seed", &I, Zero).ui("Seed"), "Additional seed."),
        ];
        (ins, vec![out(&F, No)])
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
        (ins, vec![out(&C3, No)])
    });
    let checker = vec![
        inp("color1", &C3, One)
            .ui("Color 1")
            .doc("The first color used in the checkerboard pattern."),
        inp("color2", &C3, Zero)
            .ui("Color 2")
            .doc("The second color used in the checkerboard pattern."),
        inp("uvtiling", &V2, Splat(8.0)).ui("UV Tiling").doc(
            "The tiling of the checkerboard pattern along each axis, with higher values \
             producing smaller squares. Default is (8, 8).",
        ),
        inp("uvoffset", &V2, Zero)
            .ui("UV Offset")
            .doc("The offset of the checkerboard pattern along each axis. Default is (0, 0)."),
        uv().ui("Texture Coordinates").doc(DOC_UV),
    ];
    lib.add(
        "ND_checkerboard_color3",
        "checkerboard",
        "procedural2d",
        (checker, vec![out(&C3, No)]),
    );

    // Shapes: a float mask around `center`.
    lib.fam("line", "procedural2d", &each(&[F]), |v| {
        let ins = vec![
            uv(),
            inp("center", &V2, Zero),
            inp("radius", &F, Splat(0.1)),
            inp("point1", &V2, Splat(0.25)),
            inp("point2", &V2, Splat(0.75)),
        ];
        (ins, vec![out(&v.t, No)])
    });
    for node in ["circle", "cloverleaf", "hexagon"] {
        lib.fam(node, "procedural2d", &each(&[F]), |v| {
            let ins = vec![
                uv(),
                inp("center", &V2, Zero),
                inp("radius", &F, Splat(0.5)),
            ];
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
    let space = || inp("space", &S, Str("object")).menu(SPACES).uni();
    let index = || inp("index", &I, Zero).uni();
    let frame = [
        ("position", false, Zero),
        ("normal", false, Axis(1)),
        ("tangent", true, Axis(0)),
        ("bitangent", true, Axis(2)),
    ];
    for (node, indexed, d) in frame {
        lib.fam(node, "geometric", &each(&[V3]), |v| {
            let ins = if indexed {
                vec![space(), index()]
            } else {
                vec![space()]
            };
            (ins, vec![out(&v.t, d)])
        });
    }
    for (node, types) in [("texcoord", &[V2, V3][..]), ("geomcolor", &[F, C3, C4][..])] {
        lib.fam(node, "geometric", &each(types), |v| {
            (vec![index()], vec![out(&v.t, Zero)])
        });
    }
    let props = [I, B, F, C3, C4, V2, V3, V4];
    lib.fam("geompropvalue", "geometric", &each(&props), |v| {
        let ins = vec![inp("geomprop", &S, Zero).uni(), inp("default", &v.t, Zero)];
        (ins, vec![out(&v.t, Zero)])
    });
    lib.fam(
        "geompropvalueuniform",
        "geometric",
        &each(&[S, FILE]),
        |v| {
            let ins = vec![
                inp("geomprop", &S, Zero).uni(),
                inp("default", &v.t, Zero).uni(),
            ];
            (ins, vec![out(&v.t, Zero).uni()])
        },
    );
    let labels = ["Normal", "Tangent", "Bitangent"];
    let bump = [
        vec![
            inp("height", &F, Zero)
                .ui("Height")
                .soft("0.0", "1.0")
                .doc("Amount to offset the surface normal."),
            inp("scale", &F, One)
                .ui("Scale")
                .soft("0.0", "1.0")
                .doc("Scalar to adjust the height amount."),
        ],
        documented_world_frame()
            .into_iter()
            .zip(labels)
            .map(|(p, l)| p.ui(l))
            .collect(),
    ];
    let bumped =
        out(&V3, No).doc("Offset surface normal; connect this to a shader's 'normal' input.");
    lib.add(
        "ND_bump_vector3",
        "bump",
        "geometric",
        (bump.concat(), vec![bumped]),
    );

    // Application.
    lib.add(
        "ND_frame_float",
        "frame",
        "application",
        (vec![], vec![out(&F, One)]),
    );
    let fps = vec![inp("fps", &F, Splat(24.0))];
    lib.add(
        "ND_time_float",
        "time",
        "application",
        (fps, vec![out(&F, Zero)]),
    );
}

fn math(lib: &mut Lib) {
    // Arithmetic. Matrices start from the identity.
    let sums = [
        each(&[F, I, C3, C4, V2, V3, V4, M3, M4]),
        fa(&[C3, C4, V2, V3, V4, M3, M4]),
    ]
    .concat();
    binary(lib, "add", &sums, Base, Zero);
    binary(lib, "subtract", &sums, Base, Zero);
    let products = [each(&[F, C3, C4, V2, V3, V4, M3, M4]), fa(&CV)].concat();
    binary(lib, "multiply", &products, Base, One);
    binary(lib, "divide", &products, Base, One);
    binary(lib, "modulo", &with_fa(), Zero, One);
    unary(lib, "fract", "math", &each(&FCV), Zero);
    lib.fam("invert", "math", &with_fa(), |v| {
        let ins = vec![inp("in", &v.t, Zero), inp("amount", &v.u, One)];
        (ins, vec![pass(&v.t, "in")])
    });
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
    lib.fam("clamp", "math", &with_fa(), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("low", &v.u, Zero),
            inp("high", &v.u, One),
        ];
        (ins, vec![pass(&v.t, "in")])
    });
    binary(lib, "min", &with_fa(), Zero, Zero);
    binary(lib, "max", &with_fa(), Zero, Zero);

    // Reductions to a float.
    for node in ["mincomponent", "maxcomponent"] {
        lib.fam(node, "math", &from(&CV, &F), |v| {
            (vec![inp("in", &v.u, Zero)], vec![out(&F, Zero)])
        });
    }

    // Vector math.
    let vectors = [V2, V3, V4];
    unary(lib, "normalize", "math", &each(&vectors), Zero);
    lib.fam("magnitude", "math", &from(&vectors, &F), |v| {
        (vec![inp("in", &v.u, Zero)], vec![out(&F, Zero)])
    });
    lib.fam("distance", "math", &from(&vectors, &F), |v| {
        let ins = vec![
            inp("in1", &v.u, Zero).ui("in1"),
            inp("in2", &v.u, Zero).ui("in2"),
        ];
        (ins, vec![out(&F, No)])
    });
    lib.fam("dotproduct", "math", &from(&vectors, &F), |v| {
        let ins = vec![inp("in1", &v.u, Zero), inp("in2", &v.u, Zero)];
        (ins, vec![out(&F, Zero)])
    });
    binary(lib, "crossproduct", &each(&[V3]), Zero, Zero);
    for (node, d) in [
        ("transformpoint", Zero),
        ("transformvector", Zero),
        ("transformnormal", Axis(2)),
    ] {
        lib.fam(node, "math", &each(&[V3]), |v| {
            let ins = vec![
                inp("in", &v.t, d),
                inp("fromspace", &S, Zero).uni(),
                inp("tospace", &S, Zero).uni(),
            ];
            (ins, vec![pass(&v.t, "in")])
        });
    }
    let transforms = [
        var("_vector2M3", &V2, &M3),
        var("_vector3", &V3, &M3),
        var("_vector3M4", &V3, &M4),
        var("_vector4", &V4, &M4),
    ];
    lib.fam("transformmatrix", "math", &transforms, |v| {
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
        (vec![inp("in", &v.u, Base)], vec![out(&F, One)])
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
        let ins = vec![
            inp("texcoord", &v.t, Zero),
            inp("pivot", &v.t, Zero),
            inp("scale", &v.t, One),
            inp("rotate", &F, Zero).degrees(),
            inp("offset", &v.t, Zero),
            inp("operationorder", &I, Zero)
                .menu("SRT, TRS")
                .menu_values("0, 1"),
        ];
        (ins, vec![pass(&v.t, "texcoord")])
    });
    lib.fam("trianglewave", "math", &each(&[F]), |v| {
        (vec![inp("in", &v.t, Zero)], vec![out(&v.t, No)])
    });
    for (node, what) in [("reflect", "reflection"), ("refract", "refraction")] {
        let mut ins = vec![
            inp("in", &V3, Axis(0)).doc("Incident vector"),
            geom("normal", &V3, "Nworld").doc("Surface normal"),
        ];
        if node == "refract" {
            ins.push(inp("ior", &F, One).doc("Index of refraction"));
        }
        lib.add(
            &format!("ND_{node}_vector3"),
            node,
            "math",
            (ins, vec![out(&V3, No)]),
        )
        .doc(&format!("Compute the {what} vector"));
    }
}

fn adjustment(lib: &mut Lib) {
    let g = "adjustment";
    lib.fam("remap", g, &with_fa(), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("inlow", &v.u, Zero),
            inp("inhigh", &v.u, One),
            inp("outlow", &v.u, Zero),
            inp("outhigh", &v.u, One),
        ];
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("smoothstep", g, &with_fa(), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("low", &v.u, Zero),
            inp("high", &v.u, One),
        ];
        (ins, vec![pass(&v.t, "in")])
    });
    let colors = [C3, C4];
    lib.fam("luminance", g, &each(&colors), |v| {
        (
            vec![inp("in", &v.t, Zero), lumacoeffs()],
            vec![pass(&v.t, "in")],
        )
    });
    unary(lib, "rgbtohsv", g, &each(&colors), Zero);
    unary(lib, "hsvtorgb", g, &each(&colors), Zero);
    lib.fam("contrast", g, &with_fa(), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("amount", &v.u, One),
            inp("pivot", &v.u, Splat(0.5)),
        ];
        (ins, vec![pass(&v.t, "in")])
    });
    lib.fam("range", g, &with_fa(), |v| {
        let ins = vec![
            inp("in", &v.t, Zero),
            inp("inlow", &v.u, Zero),
            inp("inhigh", &v.u, One),
            inp("gamma", &v.u, One),
            inp("outlow", &v.u, Zero),
            inp("outhigh", &v.u, One),
            inp("doclamp", &B, Zero),
        ];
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
        let control = |name: &str, d: D, label: &str, (min, max): (&str, &str), doc: &str| {
            inp(name, &F, d).ui(label).soft(min, max).doc(doc)
        };
        let unit = ("0.0", "1.0");
        let ins = vec![
            inp("in", &v.t, white)
                .ui("Input Color")
                .doc("The input color to be adjusted."),
            control(
                "hue",
                Zero,
                "Hue",
                unit,
                "Rotates the color hue, with values wrapping at 0-1 boundaries.",
            ),
            control(
                "saturation",
                One,
                "Saturation",
                unit,
                "Adjusts the input color saturation level.",
            ),
            control(
                "gamma",
                One,
                "Gamma",
                ("0.0", "3.0"),
                "Applies a gamma correction to the color.",
            ),
            control(
                "lift",
                Zero,
                "Lift",
                unit,
                "Raise the dark color values, leaving the white values unchanged.",
            ),
            control(
                "gain",
                One,
                "Gain",
                unit,
                "Multiplier increases lighter color values, leaving black values unchanged.",
            ),
            control(
                "contrast",
                One,
                "Contrast",
                unit,
                "Linearly increase or decrease the color contrast.",
            ),
            control(
                "contrastpivot",
                Splat(0.5),
                "Contrast Pivot",
                unit,
                "Pivot value around which contrast applies. This value will not change as \
                 contrast is adjusted.",
            ),
            control(
                "exposure",
                Zero,
                "Exposure",
                ("-1.0", "1.0"),
                "Multiplier which increases or decreases color brightness by 2^value.",
            ),
        ];
        (ins, vec![out(&v.t, No)])
    });
}

fn compositing(lib: &mut Lib) {
    let g = "compositing";
    unary(lib, "premult", g, &each(&[C4]), L(OPAQUE_BLACK));
    unary(lib, "unpremult", g, &each(&[C4]), L(OPAQUE_BLACK));
    // fg over bg, faded by mix; the output passes bg through.
    let blend = |lib: &mut Lib, node: &str, types: &[Type]| {
        lib.fam(node, g, &each(types), |v| {
            let ins = vec![
                inp("fg", &v.t, Zero),
                inp("bg", &v.t, Zero),
                inp("mix", &F, One),
            ];
            (ins, vec![pass(&v.t, "bg")])
        });
    };
    for node in [
        "plus",
        "minus",
        "difference",
        "burn",
        "dodge",
        "screen",
        "overlay",
    ] {
        blend(lib, node, &[F, C3, C4]);
    }
    for node in ["disjointover", "in", "mask", "matte", "out", "over"] {
        blend(lib, node, &[C4]);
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
    // The comparisons: variants per result type, compared values float (no tag), integer (I)
    // or, for ifequal, boolean (B). A boolean result is the comparison itself.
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
                return (ins, vec![out(&B, Zero)]);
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
    lib.fam("convert", g, &pairs, |v| {
        (vec![inp("in", &v.u, Zero)], vec![out(&v.t, Zero)])
    });
    for from in [C3, C4, F, V2, V3, V4, I, B] {
        // The reference's doc strings, verbatim.
        let doc = match from.name() {
            "color4" => "Convert color4  to shader".to_string(),
            "vector3" => "Convert vector2 to shader".to_string(),
            n => format!("Convert {n} to shader"),
        };
        let name = format!("ND_convert_{from}_surfaceshader");
        let ports = (vec![inp("in", &from, Zero)], vec![out(&SURF, No)]);
        lib.add(&name, "convert", "shader", ports)
            .version("1.0", true)
            .doc(&doc);
    }

    let combine2 = [
        ("_vector2", V2, F, F),
        ("_color4CF", C4, C3, F),
        ("_vector4VF", V4, V3, F),
        ("_vector4VV", V4, V2, V2),
    ];
    for (suffix, t, a, b) in combine2 {
        let ins = vec![inp("in1", &a, Zero), inp("in2", &b, Zero)];
        lib.add(
            &format!("ND_combine2{suffix}"),
            "combine2",
            g,
            (ins, vec![out(&t, Zero)]),
        );
    }
    for (n, types) in [(3, [C3, V3]), (4, [C4, V4])] {
        lib.fam(&format!("combine{n}"), g, &each(&types), |v| {
            (numbered(n, &F, Zero), vec![out(&v.t, Zero)])
        });
    }
    // creatematrix: rows of the identity (a vector3 fourth row is the zero translation).
    let creatematrix = [
        var("_vector3_matrix33", &M3, &V3),
        var("_vector3_matrix44", &M4, &V3),
        var("_vector4_matrix44", &M4, &V4),
    ];
    lib.fam("creatematrix", "math", &creatematrix, |v| {
        let rows = (0..dim(&v.t))
            .map(|k| {
                let row = if k < dim(&v.u) { Axis(k) } else { Zero };
                inp(&format!("in{}", k + 1), &v.u, row)
            })
            .collect();
        (rows, vec![out(&v.t, Base)])
    });
    // extract: a lane of a vector, a row of a matrix.
    let mut extracts = from(&CV, &F);
    extracts.push(var("_matrix33", &V3, &M3));
    extracts.push(var("_matrix44", &V4, &M4));
    lib.fam("extract", g, &extracts, |v| {
        let last = (dim(&v.u) - 1).to_string();
        let ins = vec![
            inp("in", &v.u, Zero),
            inp("index", &I, Zero).range("0", &last).uni(),
        ];
        (ins, vec![out(&v.t, Zero)])
    });
    for (n, types) in [(2, &[V2][..]), (3, &[C3, V3][..]), (4, &[C4, V4][..])] {
        lib.fam(&format!("separate{n}"), g, &from(types, &F), |v| {
            let lanes = if matches!(v.u, Type::Color3 | Type::Color4) {
                "rgba"
            } else {
                "xyzw"
            };
            let outs = lanes[..n]
                .chars()
                .map(|c| outp(&format!("out{c}"), &F, Zero))
                .collect();
            (vec![inp("in", &v.u, Zero)], outs)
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
    let height = vec![
        inp("in", &F, Zero),
        inp("scale", &F, One)
            .m("uimin", "0.0")
            .m("uisoftmax", "5.0"),
        uv(),
    ];
    let normal = vec![out(&V3, L(FLAT_NORMAL))];
    lib.add(
        "ND_heighttonormal_vector3",
        "heighttonormal",
        "convolution2d",
        (height, normal),
    );

    for node in ["and", "or", "xor"] {
        let ins = numbered(2, &B, Zero);
        lib.add(
            &format!("ND_logical_{node}"),
            node,
            "conditional",
            (ins, vec![pass(&B, "in1")]),
        );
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
