//! The texture catalogue: every texture feature, tested on images that the tests write into a
//! fresh temporary folder (nothing from ../shared). Every document is evaluated with the f32
//! interpreter and with the JIT at both optimisation levels, which must agree bit for bit on
//! every evaluation; values are checked against expectations computed here from the texels
//! the test wrote (a hand-written model of the GL sampling rules, cmlib's `convert`, the
//! frame tables of the specification).
//!
//! 1. Dead-node elimination never binds or opens a file; a file shared by two materials and
//!    two nodes is opened and decoded once, also under concurrent first use.
//! 2. Missing and unreadable files give the node's default exactly, one warning, one open.
//! 3. Path confinement: bind errors with file:line:col and element; search paths; any path.
//! 4. Sampling: address modes, filters, channel rules, depths, orientation, mip selection.
//! 5. File-name tokens (`<UDIM>`, `<UVTILE>`, `{frame}`, `{0Nframe}`, `[token]`), frame ranges.
//! 6. Color management end to end.
//! 7. Extreme coordinates and footprints through every texture and convolution node: finite
//!    results, unit normals, JIT equal to the interpreter.
//! 8. JIT against the interpreter over every document of this file (16 x 16 bake with a
//!    footprint, both opt levels), and the f64 interpreter against the f32 one (within 1e-5
//!    except where f64 is documented not to be a yardstick, see `f64_exempt`).
//!
//! Tests that fail on a bug of src/ or runtime/ say so in their panic message ("FINDING").

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Barrier};
use std::time::Instant;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::interp::{Interp, V};
use mxjit::ir::{self, BuildOptions, Graph, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_runtime::cm::{self, ColorSpace};
use mxjit_runtime::ShadingContext;

// ---------------------------------------------------------------------------------------------
// Temporary folders and test images
// ---------------------------------------------------------------------------------------------

/// A fresh folder under the system's temp dir, removed (with its files) on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        static N: AtomicUsize = AtomicUsize::new(0);
        let p = std::env::temp_dir().join(format!(
            "mxjit-textures-{}-{}-{tag}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("create a temp folder");
        TempDir(p)
    }

    fn join(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Writes an 8-bit PNG of `channels` (1 gray, 2 gray+alpha, 3 RGB, 4 RGBA) with sample
/// `f(x, y, c)`, row 0 the top row.
fn png8(path: &Path, w: u32, h: u32, channels: u32, f: impl Fn(u32, u32, u32) -> u8) {
    let mut bytes = vec![];
    for y in 0..h {
        for x in 0..w {
            for c in 0..channels {
                bytes.push(f(x, y, c));
            }
        }
    }
    use image::ExtendedColorType as E;
    let ct = match channels {
        1 => E::L8,
        2 => E::La8,
        3 => E::Rgb8,
        _ => E::Rgba8,
    };
    image::save_buffer_with_format(path, &bytes, w, h, ct, image::ImageFormat::Png)
        .unwrap_or_else(|e| panic!("write {}: {e}", path.display()));
}

/// Writes a 16-bit gray (`channels` 1) or RGB (3) PNG with sample `f(x, y, c)`.
fn png16(path: &Path, w: u32, h: u32, channels: u32, f: impl Fn(u32, u32, u32) -> u16) {
    let mut vals = vec![];
    for y in 0..h {
        for x in 0..w {
            for c in 0..channels {
                vals.push(f(x, y, c));
            }
        }
    }
    let r = if channels == 1 {
        image::ImageBuffer::<image::Luma<u16>, _>::from_raw(w, h, vals)
            .expect("buffer size")
            .save(path)
    } else {
        image::ImageBuffer::<image::Rgb<u16>, _>::from_raw(w, h, vals)
            .expect("buffer size")
            .save(path)
    };
    r.unwrap_or_else(|e| panic!("write {}: {e}", path.display()));
}

/// A 2 x 2 RGB PNG of one color.
fn solid(path: &Path, rgb: [u8; 3]) {
    png8(path, 2, 2, 3, |_, _, c| rgb[c as usize]);
}

/// Writes a float RGBA EXR, `f(x, y)` per texel.
fn exr_rgba(path: &Path, w: usize, h: usize, f: impl Fn(usize, usize) -> [f32; 4] + Sync) {
    exr::prelude::write_rgba_file(path, w, h, |x, y| {
        let p = f(x, y);
        (p[0], p[1], p[2], p[3])
    })
    .unwrap_or_else(|e| panic!("write {}: {e}", path.display()));
}

/// The 2 x 2 two-layer (two-part) EXR: layer `diffuse` has (0.25 + x, 0.5 + y, 0.75),
/// layer `specular` (10 + x, 20 + y, 30.5), float RGB.
fn exr_two_layers(path: &Path) {
    use exr::prelude::*;
    let size = Vec2(2, 2);
    let layer = |name: &str, base: [f32; 3]| {
        Layer::new(
            size,
            LayerAttributes::named(name),
            Encoding::FAST_LOSSLESS,
            SpecificChannels::rgb(move |p: Vec2<usize>| {
                (base[0] + p.0 as f32, base[1] + p.1 as f32, base[2])
            }),
        )
    };
    Image::empty(ImageAttributes::new(IntegerBounds::from_dimensions(size)))
        .with_layer(layer("diffuse", DIFFUSE))
        .with_layer(layer("specular", SPECULAR))
        .write()
        .to_file(path)
        .unwrap_or_else(|e| panic!("write {}: {e}", path.display()));
}
const DIFFUSE: [f32; 3] = [0.25, 0.5, 0.75];
const SPECULAR: [f32; 3] = [10.0, 20.0, 30.5];

/// The CRC-32 of PNG chunks (ISO 3309).
fn crc32(data: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in data {
        crc ^= b as u32;
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

fn png_chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend((data.len() as u32).to_be_bytes());
    out.extend(kind);
    out.extend(data);
    let mut c = kind.to_vec();
    c.extend(data);
    out.extend(crc32(&c).to_be_bytes());
}

/// A well-formed PNG whose IHDR claims `w` x `h` 8-bit RGB texels (with correct CRCs), an
/// IDAT holding an empty zlib stream, and IEND.
fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    let mut out = vec![137, 80, 78, 71, 13, 10, 26, 10];
    let mut ihdr = vec![];
    ihdr.extend(w.to_be_bytes());
    ihdr.extend(h.to_be_bytes());
    ihdr.extend([8, 2, 0, 0, 0]);
    png_chunk(&mut out, b"IHDR", &ihdr);
    png_chunk(
        &mut out,
        b"IDAT",
        &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
    );
    png_chunk(&mut out, b"IEND", &[]);
    out
}

// Texel contents of the generated images (the tests' expectations are computed from these).

/// rgb8.png: 5 x 3 RGB (odd, non-power-of-two sizes).
const RGB8: (u32, u32) = (5, 3);
fn rgb8(x: u32, y: u32, c: u32) -> u8 {
    ((37 * x + 91 * y + 53 * c + 11) % 256) as u8
}
/// gray8.png and ga8.png (gray, alpha), rgba8.png, rgb16.png, gray16.png, float.exr: 4 x 2.
fn gray8(x: u32, y: u32) -> u8 {
    (30 + 50 * x + 20 * y) as u8
}
fn alpha8(x: u32, y: u32) -> u8 {
    (255 - 40 * x - 10 * y) as u8
}
fn rgba8(x: u32, y: u32, c: u32) -> u8 {
    ((20 + 60 * x + 25 * y + 7 * c) % 256) as u8
}
fn rgb16(x: u32, y: u32, c: u32) -> u16 {
    (1000 + 15000 * x + 7000 * y + 333 * c) as u16
}
fn gray16(x: u32, y: u32) -> u16 {
    (123 + 20000 * x + 3 * y) as u16
}
/// float.exr texel values: negative, tiny, huge, non-8-bit.
const EXR_VALUES: [f32; 12] = [
    -2.5, 1e-3, 123.456, 65504.0, 1e-30, 0.1, 3.0e5, 7.0, -0.375, 1e20, 0.333, 2.0,
];
fn exr_texel(x: usize, y: usize) -> [f32; 4] {
    std::array::from_fn(|c| EXR_VALUES[(x * 5 + y * 3 + c * 7) % EXR_VALUES.len()])
}
/// smooth.png: 16 x 16 RGB with structure at every scale (hex tiling, blur, heights).
fn smooth(x: u32, y: u32, c: u32) -> u8 {
    ((x * 13 + y * 7 + c * 50 + (x * y) % 11 * 9) % 256) as u8
}
/// normal.png: 8 x 8 RGB tangent-space normals around (0.5, 0.5, 1).
fn normal8(x: u32, y: u32, c: u32) -> u8 {
    match c {
        0 => (88 + (x * 37) % 80) as u8,
        1 => (88 + (y * 53) % 80) as u8,
        _ => 220,
    }
}
/// shared.png: 4 x 4 RGB.
fn shared8(x: u32, y: u32, c: u32) -> u8 {
    (16 + 40 * x + 9 * y + 70 * c) as u8
}
const UDIM_TILES: [(&str, [u8; 3]); 3] = [
    ("1001", [200, 10, 10]),
    ("1002", [10, 200, 10]),
    ("1011", [10, 10, 200]),
];
const UVTILE_TILES: [(&str, [u8; 3]); 3] = [
    ("u1_v1", [120, 30, 60]),
    ("u2_v1", [30, 120, 60]),
    ("u1_v2", [60, 30, 120]),
];
/// f.N.png and g.000N.png for N = 1..3.
fn frame_color(prefix: char, n: u32) -> [u8; 3] {
    match prefix {
        'f' => [50 * n as u8, 7, 9],
        _ => [5, 40 * n as u8, 11],
    }
}
const SECRET: [u8; 3] = [250, 128, 3];
const TOKEN: [u8; 3] = [17, 34, 51];

/// Writes every image the documents of this file read.
fn fixture(dir: &TempDir) {
    let j = |n: &str| dir.join(n);
    png8(&j("rgb8.png"), RGB8.0, RGB8.1, 3, rgb8);
    png8(&j("gray8.png"), 4, 2, 1, |x, y, _| gray8(x, y));
    png8(&j("ga8.png"), 4, 2, 2, |x, y, c| {
        if c == 0 {
            gray8(x, y)
        } else {
            alpha8(x, y)
        }
    });
    png8(&j("rgba8.png"), 4, 2, 4, rgba8);
    png16(&j("rgb16.png"), 4, 2, 3, rgb16);
    png16(&j("gray16.png"), 4, 2, 1, |x, y, _| gray16(x, y));
    exr_rgba(&j("float.exr"), 4, 2, exr_texel);
    exr_two_layers(&j("layers.exr"));
    png8(&j("tb.png"), 1, 2, 3, |_, y, c| match (y, c) {
        (0, 0) | (1, 2) => 255,
        _ => 0,
    });
    png8(&j("checker64.png"), 64, 64, 1, |x, y, _| {
        if (x + y) % 2 == 0 {
            0
        } else {
            255
        }
    });
    png8(&j("solid.png"), 4, 4, 3, |_, _, c| {
        [90, 160, 230][c as usize]
    });
    png8(&j("smooth.png"), 16, 16, 3, smooth);
    png8(&j("normal.png"), 8, 8, 3, normal8);
    png8(&j("shared.png"), 4, 4, 3, shared8);
    png8(&j("dead.png"), 2, 2, 3, |x, y, c| {
        (x * 100 + y * 50 + c) as u8
    });
    for (tile, rgb) in UDIM_TILES {
        solid(&j(&format!("udim.{tile}.png")), rgb);
    }
    for (tile, rgb) in UVTILE_TILES {
        solid(&j(&format!("uvt_{tile}.png")), rgb);
    }
    for n in 1..=3 {
        solid(&j(&format!("f.{n}.png")), frame_color('f', n));
        solid(&j(&format!("g.{n:04}.png")), frame_color('g', n));
    }
    solid(&j("tex_2k.png"), TOKEN);
    // Unreadable files.
    let full = std::fs::read(j("smooth.png")).expect("read smooth.png");
    std::fs::write(j("trunc.png"), &full[..full.len() / 2]).expect("write trunc.png");
    std::fs::write(j("empty.png"), b"").expect("write empty.png");
    std::fs::write(j("huge.png"), png_claiming(100_000, 100_000)).expect("write huge.png");
    let mut x = 0x9E37_79B9_7F4A_7C15u64;
    let garbage: Vec<u8> = (0..4096)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 24) as u8
        })
        .collect();
    std::fs::write(j("garbage.png"), &garbage).expect("write garbage.png");
    // Garbage after a PNG signature (reaches the PNG decoder), and as a TGA (no signature).
    let mut sig = vec![137, 80, 78, 71, 13, 10, 26, 10];
    sig.extend(&garbage);
    std::fs::write(j("garbage_sig.png"), sig).expect("write garbage_sig.png");
    std::fs::write(j("garbage.tga"), &garbage).expect("write garbage.tga");
}

/// 8-bit and 16-bit samples as the decoder normalises them (f32 division).
fn n8(b: u8) -> f32 {
    b as f32 / 255.0
}
fn n16(v: u16) -> f32 {
    v as f32 / 65535.0
}

// ---------------------------------------------------------------------------------------------
// Documents
// ---------------------------------------------------------------------------------------------

fn doc(root_attrs: &str, body: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\"{root_attrs}>\n{body}</materialx>\n"
    )
}

/// An input with a value.
fn iv(name: &str, ty: &str, value: &str) -> String {
    format!(r#"<input name="{name}" type="{ty}" value="{value}" />"#)
}

/// An input connected to a node.
fn ic(name: &str, ty: &str, node: &str) -> String {
    format!(r#"<input name="{name}" type="{ty}" nodename="{node}" />"#)
}

fn node(cat: &str, name: &str, ty: &str, inputs: &[String]) -> String {
    format!(
        "    <{cat} name=\"{name}\" type=\"{ty}\">{}</{cat}>\n",
        inputs.concat()
    )
}

/// An `image` node reading `file`, with more inputs.
fn image(name: &str, ty: &str, file: &str, more: &[String]) -> String {
    let mut ins = vec![iv("file", "filename", file)];
    ins.extend_from_slice(more);
    node("image", name, ty, &ins)
}

fn output(name: &str, ty: &str, node: &str) -> String {
    format!("    <output name=\"{name}\" type=\"{ty}\" nodename=\"{node}\" />\n")
}

fn nodegraph(name: &str, body: &str) -> String {
    format!("  <nodegraph name=\"{name}\">\n{body}  </nodegraph>\n")
}

/// A nodegraph `ng` of `nodes`, each (node text, node name, type) with an output `o_<name>`.
fn outputs_graph(attrs: &str, nodes: &[(String, String, String)]) -> String {
    let mut body = String::new();
    for (text, name, ty) in nodes {
        body += text;
        body += &output(&format!("o_{name}"), ty, name);
    }
    doc(attrs, &nodegraph("ng", &body))
}

const MODES: [&str; 4] = ["constant", "clamp", "periodic", "mirror"];
const FILTERS: [&str; 3] = ["closest", "linear", "cubic"];

/// Test 1: image nodes that no requested output reaches (`live/out` is requested).
fn dead_doc() -> String {
    let img = |name: &str| image(name, "color3", "dead.png", &[]);
    let body = nodegraph(
        "dead_graph",
        &format!("{}{}", img("img"), output("out", "color3", "img")),
    ) + &img("dead_image").replace("    <", "  <")
        + r#"  <surface_unlit name="dead_shader" type="surfaceshader"><input name="emission_color" type="color3" nodegraph="dead_graph" output="out" /></surface_unlit>
  <surfacematerial name="dead_material" type="material"><input name="surfaceshader" type="surfaceshader" nodename="dead_shader" /></surfacematerial>
"# + &nodegraph(
        "live",
        &[
            img("orphan"),
            img("pruned"),
            node(
                "constant",
                "c",
                "color3",
                &[iv("value", "color3", "0.1, 0.2, 0.3")],
            ),
            node(
                "switch",
                "sw",
                "color3",
                &[
                    ic("in1", "color3", "c"),
                    ic("in2", "color3", "pruned"),
                    iv("which", "integer", "0"),
                ],
            ),
            output("out", "color3", "sw"),
        ]
        .concat(),
    );
    doc("", &body)
}

/// Test 1: one file read by two materials, and by two image nodes of the first.
fn shared_doc() -> String {
    let ng1 = [
        node("texcoord", "uv", "vector2", &[]),
        node(
            "multiply",
            "uv2",
            "vector2",
            &[ic("in1", "vector2", "uv"), iv("in2", "float", "2")],
        ),
        image(
            "a",
            "color3",
            "shared.png",
            &[iv("filtertype", "string", "closest")],
        ),
        image(
            "b",
            "color3",
            "shared.png",
            &[ic("texcoord", "vector2", "uv2")],
        ),
        node(
            "add",
            "sum",
            "color3",
            &[ic("in1", "color3", "a"), ic("in2", "color3", "b")],
        ),
        output("out", "color3", "sum"),
    ]
    .concat();
    // The same file under another spelling.
    let ng2 = image("c", "color3", "./sub/../shared.png", &[]) + &output("out", "color3", "c");
    let mat = |k: u32| {
        format!(
            r#"  <surface_unlit name="s{k}" type="surfaceshader"><input name="emission_color" type="color3" nodegraph="ng{k}" output="out" /></surface_unlit>
  <surfacematerial name="m{k}" type="material"><input name="surfaceshader" type="surfaceshader" nodename="s{k}" /></surfacematerial>
"#
        )
    };
    doc(
        "",
        &(nodegraph("ng1", &ng1) + &nodegraph("ng2", &ng2) + &mat(1) + &mat(2)),
    )
}

/// Test 2: a color3 and a float image node reading `file` (layer `layer`).
fn broken_doc(file: &str, layer: &str) -> String {
    outputs_graph(
        "",
        &[
            (
                image(
                    "c",
                    "color3",
                    file,
                    &[
                        iv("layer", "string", layer),
                        iv("default", "color3", "0.3, 0.6, 0.9"),
                    ],
                ),
                "c".into(),
                "color3".into(),
            ),
            (
                image(
                    "f",
                    "float",
                    file,
                    &[
                        iv("layer", "string", layer),
                        iv("default", "float", "0.7"),
                        iv("filtertype", "string", "closest"),
                    ],
                ),
                "f".into(),
                "float".into(),
            ),
        ],
    )
}

/// Test 3: the image node is on line 4, column 5 (its `<`).
fn confined_doc(category: &str, file: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <nodegraph name=\"ng\">\n    <{category} name=\"img\" type=\"color3\">\n      <input name=\"file\" type=\"filename\" value=\"{file}\" />\n    </{category}>\n    <output name=\"out\" type=\"color3\" nodename=\"img\" />\n  </nodegraph>\n</materialx>\n"
    )
}

/// Test 4: rgb8.png through every (u mode, v mode, filter); default (0.2, 0.4, 0.6).
fn sampling_doc() -> String {
    let mut nodes = vec![];
    for mu in MODES {
        for mv in MODES {
            for f in FILTERS {
                let name = format!("{mu}_{mv}_{f}");
                let text = image(
                    &name,
                    "color3",
                    "rgb8.png",
                    &[
                        iv("default", "color3", "0.2, 0.4, 0.6"),
                        iv("uaddressmode", "string", mu),
                        iv("vaddressmode", "string", mv),
                        iv("filtertype", "string", f),
                    ],
                );
                nodes.push((text, name, "color3".to_string()));
            }
        }
    }
    outputs_graph("", &nodes)
}

/// Test 4: channel rules, depths, EXR values and layers, orientation; (name, file, type,
/// layer, filter).
const CHANNEL_NODES: [(&str, &str, &str, &str, &str); 18] = [
    ("gray_c3", "gray8.png", "color3", "", "closest"),
    ("gray_c4", "gray8.png", "color4", "", "closest"),
    ("gray_f", "gray8.png", "float", "", "closest"),
    ("gray_v2", "gray8.png", "vector2", "", "linear"),
    ("ga_c4", "ga8.png", "color4", "", "closest"),
    ("ga_v3", "ga8.png", "vector3", "", "linear"),
    ("rgba_f", "rgba8.png", "float", "", "closest"),
    ("rgba_c3", "rgba8.png", "color3", "", "linear"),
    ("rgba_c4", "rgba8.png", "color4", "", "closest"),
    ("rgba_v2", "rgba8.png", "vector2", "", "closest"),
    ("rgb16_c3", "rgb16.png", "color3", "", "closest"),
    ("rgb16_c4", "rgb16.png", "color4", "", "linear"),
    ("gray16_f", "gray16.png", "float", "", "linear"),
    ("exr_c4", "float.exr", "color4", "", "closest"),
    ("exr_v4", "float.exr", "vector4", "", "linear"),
    (
        "exr_specular",
        "layers.exr",
        "color3",
        "specular",
        "closest",
    ),
    ("exr_default_layer", "layers.exr", "color3", "", "linear"),
    ("tb", "tb.png", "color3", "", "closest"),
];

/// The filter of a node of [`CHANNEL_NODES`].
fn filter_of(name: &str) -> &'static str {
    CHANNEL_NODES
        .iter()
        .find(|n| n.0 == name)
        .map_or("", |n| n.4)
}

fn channels_doc() -> String {
    let nodes: Vec<_> = CHANNEL_NODES
        .iter()
        .map(|&(name, file, ty, layer, filter)| {
            let text = image(
                name,
                ty,
                file,
                &[
                    iv("layer", "string", layer),
                    iv("filtertype", "string", filter),
                ],
            );
            (text, name.to_string(), ty.to_string())
        })
        .collect();
    outputs_graph("", &nodes)
}

/// Test 4: mip selection (checker64.png, solid.png).
fn mip_doc() -> String {
    let mut nodes = vec![];
    for f in FILTERS {
        for file in ["checker64", "solid"] {
            let name = format!("{file}_{f}");
            let ty = if file == "solid" { "color3" } else { "float" };
            let text = image(
                &name,
                ty,
                &format!("{file}.png"),
                &[iv("filtertype", "string", f)],
            );
            nodes.push((text, name, ty.to_string()));
        }
    }
    outputs_graph("", &nodes)
}

/// Test 5: `<UDIM>` or `<UVTILE>` tiles; default (0.01, 0.02, 0.03).
fn tiles_doc(file: &str) -> String {
    outputs_graph(
        "",
        &[(
            image(
                "img",
                "color3",
                file,
                &[iv("default", "color3", "0.01, 0.02, 0.03")],
            ),
            "img".into(),
            "color3".into(),
        )],
    )
}

/// Test 5: f.{frame}.png with framerange 1-3 and each end action; g.{04frame}.png without a
/// range; f.{frame}.png with frameoffset 1 and clamp. Default (0.5, 0.25, 0.125).
fn frames_doc() -> String {
    let mut nodes = vec![];
    let d = iv("default", "color3", "0.5, 0.25, 0.125");
    for action in MODES {
        let name = format!("f_{action}");
        let text = image(
            &name,
            "color3",
            "f.{frame}.png",
            &[
                d.clone(),
                iv("framerange", "string", "1-3"),
                iv("frameendaction", "string", action),
            ],
        );
        nodes.push((text, name, "color3".to_string()));
    }
    nodes.push((
        image("g", "color3", "g.{04frame}.png", std::slice::from_ref(&d)),
        "g".into(),
        "color3".into(),
    ));
    nodes.push((
        image(
            "f_offset",
            "color3",
            "f.{frame}.png",
            &[
                d.clone(),
                iv("framerange", "string", "1-3"),
                iv("frameoffset", "integer", "1"),
                iv("frameendaction", "string", "clamp"),
            ],
        ),
        "f_offset".into(),
        "color3".into(),
    ));
    outputs_graph("", &nodes)
}

/// Test 5: `[res]` from the nodegraph's token; `[nope]` is unknown.
fn tokens_doc() -> String {
    let body = r#"    <token name="res" type="string" value="2k" />
"#
    .to_string()
        + &image(
            "known",
            "color3",
            "tex_[res].png",
            &[iv("default", "color3", "0.9, 0.8, 0.7")],
        )
        + &image(
            "unknown",
            "color3",
            "tex_[nope].png",
            &[iv("default", "color3", "0.9, 0.8, 0.7")],
        )
        + &output("o_known", "color3", "known")
        + &output("o_unknown", "color3", "unknown");
    doc("", &nodegraph("ng", &body))
}

/// Test 6: color textures with a file color space (on the input, or inherited from the
/// nodegraph), a float one (never transformed), a color4 (alpha kept), an unknown space and
/// the working space itself (not transformed); `root` holds the document's colorspace.
fn cm_doc(root: &str) -> String {
    let cs = |name: &str, ty: &str, file: &str, space: &str| {
        format!(
            "    <image name=\"{name}\" type=\"{ty}\"><input name=\"file\" type=\"filename\" value=\"{file}\" colorspace=\"{space}\" /><input name=\"filtertype\" type=\"string\" value=\"linear\" /></image>\n"
        )
    };
    let mut body = String::new();
    for (name, ty, file, space) in [
        ("srgb", "color3", "rgb8.png", "srgb_texture"),
        ("srgb4", "color4", "rgba8.png", "srgb_texture"),
        ("srgb_float", "float", "rgb8.png", "srgb_texture"),
        ("acescg", "color3", "smooth.png", "acescg"),
        ("g22", "color3", "smooth.png", "g22_rec709"),
        ("unknown", "color3", "rgb8.png", "not_a_space"),
    ] {
        body += &cs(name, ty, file, space);
        body += &output(&format!("o_{name}"), ty, name);
    }
    let inherited = image("img", "color3", "rgb8.png", &[]) + &output("o_img", "color3", "img");
    doc(
        root,
        &(nodegraph("ng", &body)
            + &format!(
                "  <nodegraph name=\"ng_cs\" colorspace=\"srgb_texture\">\n{inherited}  </nodegraph>\n"
            )),
    )
}

/// Tests 7 and 8: every texture and convolution node.
fn nodes_doc() -> String {
    let mut n: Vec<(String, String, String)> = vec![];
    let mut add = |text: String, name: &str, ty: &str| n.push((text, name.into(), ty.into()));
    let mut helpers = node("position", "pos", "vector3", &[]);
    helpers += &node("normalize", "dir", "vector3", &[ic("in", "vector3", "pos")]);
    for (k, mode) in MODES.iter().enumerate() {
        for f in FILTERS {
            let name = format!("img_{mode}_{f}");
            let text = image(
                &name,
                "color4",
                "smooth.png",
                &[
                    iv("default", "color4", "0.1, 0.2, 0.3, 0.4"),
                    iv("uaddressmode", "string", mode),
                    iv("vaddressmode", "string", MODES[(k + 1) % 4]),
                    iv("filtertype", "string", f),
                ],
            );
            add(text, &name, "color4");
        }
    }
    for f in FILTERS {
        let name = format!("tiled_{f}");
        let text = node(
            "tiledimage",
            &name,
            "color3",
            &[
                iv("file", "filename", "smooth.png"),
                iv("uvtiling", "vector2", "3, 2"),
                iv("uvoffset", "vector2", "0.1, 0.2"),
                iv("realworldimagesize", "vector2", "2, 1"),
                iv("realworldtilesize", "vector2", "1, 0.5"),
                iv("filtertype", "string", f),
            ],
        );
        add(text, &name, "color3");
        let name = format!("tri_{f}");
        let text = node(
            "triplanarprojection",
            &name,
            "color3",
            &[
                iv("filex", "filename", "smooth.png"),
                iv("filey", "filename", "rgb8.png"),
                iv("filez", "filename", "gray8.png"),
                iv("blend", "float", "0.5"),
                iv("filtertype", "string", f),
            ],
        );
        add(text, &name, "color3");
    }
    add(
        node(
            "latlongimage",
            "latlong",
            "color3",
            &[
                iv("file", "filename", "smooth.png"),
                ic("viewdir", "vector3", "dir"),
                iv("rotation", "float", "30"),
            ],
        ),
        "latlong",
        "color3",
    );
    add(
        node(
            "hextiledimage",
            "hex",
            "color3",
            &[
                iv("file", "filename", "smooth.png"),
                iv("tiling", "vector2", "2, 2"),
            ],
        ),
        "hex",
        "color3",
    );
    add(
        node(
            "hextiledimage",
            "hex4",
            "color4",
            &[
                iv("file", "filename", "smooth.png"),
                iv("tiling", "vector2", "3, 1.5"),
                iv("falloffcontrast", "float", "0.8"),
            ],
        ),
        "hex4",
        "color4",
    );
    add(
        node(
            "hextilednormalmap",
            "hexn",
            "vector3",
            &[
                iv("file", "filename", "normal.png"),
                iv("tiling", "vector2", "2, 2"),
                iv("strength", "float", "0.8"),
            ],
        ),
        "hexn",
        "vector3",
    );
    add(
        image("nimg", "vector3", "normal.png", &[]),
        "nimg",
        "vector3",
    );
    add(
        node(
            "normalmap",
            "nm",
            "vector3",
            &[ic("in", "vector3", "nimg"), iv("scale", "float", "0.7")],
        ),
        "nm",
        "vector3",
    );
    add(
        node(
            "normalmap",
            "nm_hexn",
            "vector3",
            &[ic("in", "vector3", "hexn")],
        ),
        "nm_hexn",
        "vector3",
    );
    // Normal maps through tiledimage and triplanarprojection.
    add(
        node(
            "tiledimage",
            "tiled_n",
            "vector3",
            &[
                iv("file", "filename", "normal.png"),
                iv("uvtiling", "vector2", "2, 3"),
            ],
        ),
        "tiled_n",
        "vector3",
    );
    add(
        node(
            "normalmap",
            "nm_tiled",
            "vector3",
            &[ic("in", "vector3", "tiled_n")],
        ),
        "nm_tiled",
        "vector3",
    );
    add(
        node(
            "triplanarprojection",
            "tri_n",
            "vector3",
            &[
                iv("filex", "filename", "normal.png"),
                iv("filey", "filename", "normal.png"),
                iv("filez", "filename", "normal.png"),
            ],
        ),
        "tri_n",
        "vector3",
    );
    add(
        node(
            "normalmap",
            "nm_tri",
            "vector3",
            &[ic("in", "vector3", "tri_n")],
        ),
        "nm_tri",
        "vector3",
    );
    add(
        node("convert", "hexv", "vector3", &[ic("in", "color3", "hex")]),
        "hexv",
        "vector3",
    );
    add(
        node(
            "normalmap",
            "nm_hex",
            "vector3",
            &[ic("in", "vector3", "hexv")],
        ),
        "nm_hex",
        "vector3",
    );
    add(
        image("height", "float", "smooth.png", &[]),
        "height",
        "float",
    );
    add(image("col", "color3", "smooth.png", &[]), "col", "color3");
    for f in ["box", "gaussian"] {
        for (k, size) in ["0", "0.2", "0.5", "0.9"].iter().enumerate() {
            let name = format!("blur_{f}_{k}");
            let text = node(
                "blur",
                &name,
                "color3",
                &[
                    ic("in", "color3", "col"),
                    iv("size", "float", size),
                    iv("filtertype", "string", f),
                ],
            );
            add(text, &name, "color3");
        }
    }
    add(
        node(
            "heighttonormal",
            "h2n",
            "vector3",
            &[ic("in", "float", "height"), iv("scale", "float", "2")],
        ),
        "h2n",
        "vector3",
    );
    add(
        node(
            "bump",
            "bump",
            "vector3",
            &[ic("height", "float", "height"), iv("scale", "float", "0.5")],
        ),
        "bump",
        "vector3",
    );
    let text = outputs_graph("", &n);
    text.replacen(
        "<nodegraph name=\"ng\">\n",
        &format!("<nodegraph name=\"ng\">\n{helpers}"),
        1,
    )
}

/// Every document of this file that binds, with the outputs to build (empty: all).
fn all_documents() -> Vec<(String, String)> {
    let mut v = vec![
        ("dead".to_string(), dead_doc()),
        ("shared".into(), shared_doc()),
        ("sampling".into(), sampling_doc()),
        ("channels".into(), channels_doc()),
        ("mips".into(), mip_doc()),
        ("udim".into(), tiles_doc("udim.<UDIM>.png")),
        ("uvtile".into(), tiles_doc("uvt_<UVTILE>.png")),
        ("frames".into(), frames_doc()),
        ("tokens".into(), tokens_doc()),
        ("cm lin_rec709".into(), cm_doc(" colorspace=\"lin_rec709\"")),
        ("cm acescg".into(), cm_doc(" colorspace=\"acescg\"")),
        ("cm default".into(), cm_doc("")),
        ("nodes".into(), nodes_doc()),
        (
            "confined inside".into(),
            confined_doc("image", "./x/../rgb8.png"),
        ),
        (
            "confined tiledimage".into(),
            confined_doc("tiledimage", "rgb8.png"),
        ),
    ];
    for (file, layer) in BROKEN_FILES {
        v.push((format!("broken {file} {layer}"), broken_doc(file, layer)));
    }
    v
}

/// The unreadable files of test 2 (file, layer).
const BROKEN_FILES: [(&str, &str); 8] = [
    ("missing.png", ""),
    ("trunc.png", ""),
    ("empty.png", ""),
    ("huge.png", ""),
    ("garbage.png", ""),
    ("garbage_sig.png", ""),
    ("garbage.tga", ""),
    ("layers.exr", "normal"),
];

// ---------------------------------------------------------------------------------------------
// Building and evaluating
// ---------------------------------------------------------------------------------------------

/// Builds `outputs` (empty: every renderable element) of a document named `dir/doc_name`.
fn build_named(
    dir: &Path,
    doc_name: &str,
    text: &str,
    outputs: &[&str],
    opts: &BuildOptions,
) -> Graph {
    let name = dir.join(doc_name).display().to_string();
    let doc = Arc::new(
        mxjit::front::load_str(text, &name, &Default::default())
            .unwrap_or_else(|e| panic!("load: {e}\n{text}")),
    );
    let lib = Library::stdlib()
        .for_document(&doc)
        .unwrap_or_else(|e| panic!("library: {e}"));
    let req = if outputs.is_empty() {
        Request::All
    } else {
        Request::Paths(outputs.iter().map(|s| s.to_string()).collect())
    };
    ir::build(&lib, &doc, &req, opts).unwrap_or_else(|e| panic!("build: {e}\n{text}"))
}

fn build(dir: &Path, text: &str, outputs: &[&str]) -> Graph {
    build_named(dir, "doc.mtlx", text, outputs, &BuildOptions::default())
}

fn same(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// The words the JIT must write for an interpreter value (an unconnected shader: zeros).
fn words_of(v: &V<'_, f32>, lanes: usize, shader: bool) -> Vec<f32> {
    match v {
        V::Null if shader => vec![0.0; lanes],
        _ => v.output_words().unwrap_or_default(),
    }
}

fn describe(ctx: &ShadingContext) -> String {
    format!(
        "texcoord ({:e}, {:e}), position {:?}, footprint {:?}, position_derivs[0] {:?}, frame {}",
        ctx.texcoord[0][0],
        ctx.texcoord[0][1],
        ctx.position_object,
        ctx.footprint,
        ctx.position_derivs[0],
        ctx.frame
    )
}

/// One graph under the f32 interpreter and the JIT at both opt levels, both on one
/// store. Every [`Mat::eval`] checks that both compiled versions write the f32
/// interpreter's words bit for bit (panicking, or collecting when `strict` is off).
struct Mat<'g> {
    g: &'g Graph,
    it: Interp<'g, f32>,
    jit: Vec<(OptLevel, CompiledMaterial)>,
    buf: Vec<f32>,
    strict: bool,
    mismatches: Vec<String>,
    /// Words compared with the JIT.
    words: usize,
}

impl<'g> Mat<'g> {
    fn new(g: &'g Graph, store: &Arc<TextureStore>) -> Mat<'g> {
        let it = Interp::<f32>::with_store(g, store).unwrap_or_else(|e| panic!("interpreter: {e}"));
        let bound = mxjit::texture::bind(g, store).unwrap_or_else(|e| panic!("bind: {e}"));
        let jit: Vec<_> = [OptLevel::Speed, OptLevel::None]
            .into_iter()
            .map(|o| {
                let cm = CompiledMaterial::compile_bound(g, o, &bound)
                    .unwrap_or_else(|e| panic!("compile ({o:?}): {e}"));
                (o, cm)
            })
            .collect();
        assert_eq!(
            jit[0].1.outputs().len(),
            g.outputs.len(),
            "one output slot per output"
        );
        let lanes = jit[0].1.lanes();
        Mat {
            g,
            it,
            jit,
            buf: vec![0.0; lanes],
            strict: true,
            mismatches: vec![],
            words: 0,
        }
    }

    /// The index of output `name` (`ng/o_x`).
    fn out(&self, name: &str) -> usize {
        self.g
            .outputs
            .iter()
            .position(|o| o.name == name)
            .unwrap_or_else(|| {
                let names: Vec<_> = self.g.outputs.iter().map(|o| o.name.as_str()).collect();
                panic!("no output {name} among {names:?}")
            })
    }

    /// The f32 interpreter's words of every output at `ctx`, checked against the JIT.
    fn eval(&mut self, ctx: &ShadingContext) -> Vec<Vec<f32>> {
        let want = self.it.eval(ctx);
        let words: Vec<Vec<f32>> = want
            .iter()
            .zip(self.jit[0].1.outputs())
            .map(|(v, s)| words_of(v, s.lanes, s.ty.is_shader()))
            .collect();
        for (level, cm) in &self.jit {
            // Poison the buffer so that a word the code does not write cannot pass.
            self.buf.fill(f32::from_bits(0x7fc0_dead));
            cm.eval_into(ctx, &mut self.buf);
            for (s, w) in cm.outputs().iter().zip(&words) {
                let got = &self.buf[s.offset..s.offset + s.lanes];
                self.words += w.len();
                if got.len() == w.len() && got.iter().zip(w).all(|(a, b)| same(*a, *b)) {
                    continue;
                }
                let msg = format!(
                    "JIT ({level:?}) differs from the f32 interpreter: output {} at {}: jit {got:?} (bits {:08x?}), interp {w:?} (bits {:08x?})",
                    s.name,
                    describe(ctx),
                    got.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    w.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
                );
                assert!(!self.strict, "{msg}");
                self.mismatches.push(msg);
            }
        }
        words
    }
}

fn assert_words(got: &[f32], want: &[f32], what: &str) {
    assert!(
        got.len() == want.len() && got.iter().zip(want).all(|(a, b)| same(*a, *b)),
        "{what}: got {got:?}, want {want:?}"
    );
}

fn assert_close(got: &[f32], want: &[f64], tol: f64, what: &str) {
    assert!(
        got.len() == want.len()
            && got
                .iter()
                .zip(want)
                .all(|(a, b)| (*a as f64 - b).abs() <= tol),
        "{what}: got {got:?}, want {want:?} (tolerance {tol:e})"
    );
}

/// The bake convention's texture coordinates of pixel (`col`, `row`) of an `n` x `n` bake.
fn pixel_uv(col: usize, row: usize, n: usize) -> (f32, f32) {
    let c = ShadingContext::bake_pixel(col, row, n, n);
    (c.texcoord[0][0], c.texcoord[0][1])
}

// ---------------------------------------------------------------------------------------------
// 1. Dead-node elimination and sharing
// ---------------------------------------------------------------------------------------------

#[test]
fn dead_texture_nodes_never_bind_or_open_their_files() {
    let dir = TempDir::new("dead");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &dead_doc(), &["live/out"]);
    let mut m = Mat::new(&g, &store);
    let mut evals = 0;
    for row in 0..16 {
        for col in 0..16 {
            let (u, v) = pixel_uv(col, row, 16);
            for ctx in [
                ShadingContext::bake_pixel(col, row, 16, 16),
                ShadingContext::bake(u * 3.0 - 1.0, v * 3.0 - 1.0),
            ] {
                let w = m.eval(&ctx);
                assert_words(&w[0], &[0.1, 0.2, 0.3], "live/out is the constant");
                evals += 1;
            }
        }
    }
    let st = store.stats();
    assert_eq!(
        (st.bound, st.opened, st.decoded, st.failed, st.bytes),
        (0, 0, 0, 0, 0),
        "image nodes that no requested output reaches (an orphan, a branch pruned by a constant switch, an unused nodegraph and material, a top-level node) must never be bound or opened; after {evals} evaluations: {st:?}"
    );
    assert!(store.warnings().is_empty(), "{:?}", store.warnings());
    // Control: the file is readable, and requesting the unused material does open it, once.
    let g2 = build(&dir.0, &dead_doc(), &["dead_material"]);
    let mut m2 = Mat::new(&g2, &store);
    for k in 0..10 {
        m2.eval(&ShadingContext::bake(0.1 * k as f32, 0.5));
    }
    let st = store.stats();
    assert_eq!(
        (st.bound, st.opened, st.decoded),
        (1, 1, 1),
        "control: the requested material reads dead.png: {st:?}"
    );
    println!("dead nodes: {evals} evaluations, nothing bound or opened");
}

#[test]
fn a_shared_file_is_opened_and_decoded_once() {
    let dir = TempDir::new("shared");
    fixture(&dir);
    let text = shared_doc();
    let g1 = build(&dir.0, &text, &["m1"]);
    let g2 = build(&dir.0, &text, &["m2"]);

    // One thread: two materials (two compiled graphs and their interpreters), one store.
    let store = TextureStore::new(StoreOptions::default());
    let mut m1 = Mat::new(&g1, &store);
    let mut m2 = Mat::new(&g2, &store);
    let st = store.stats();
    assert_eq!(
        (st.bound, st.opened),
        (1, 0),
        "three spellings of one file bind one slot and binding opens nothing: {st:?}"
    );
    for y in 0..4u32 {
        for x in 0..4u32 {
            let ctx = ShadingContext::bake((x as f32 + 0.5) / 4.0, 1.0 - (y as f32 + 0.5) / 4.0);
            let w2 = m2.eval(&ctx);
            // A material's words: the emitted color, then the transparency.
            let want: Vec<f32> = (0..3).map(|c| n8(shared8(x, y, c))).collect();
            assert_words(&w2[0][..3], &want, "m2 emits the texel of shared.png");
            let w1 = m1.eval(&ctx);
            assert!(
                w1[0][..3].iter().all(|v| *v > 0.0),
                "m1 emits the sum of two lookups: {:?}",
                w1[0]
            );
        }
    }
    for k in 0..200 {
        m1.eval(&ShadingContext::bake_pixel(k % 16, k / 16, 16, 16));
        m2.eval(&ShadingContext::bake_pixel(k % 16, k / 16, 16, 16));
    }
    let st = store.stats();
    assert_eq!(
        (st.bound, st.opened, st.decoded, st.failed),
        (1, 1, 1, 0),
        "shared.png read by two materials (and two nodes of one) must be opened and decoded once: {st:?}"
    );
    // An 8-bit file keeps a byte per channel at level 0 (4 x 4 RGB), plus its f32 mips.
    assert!(st.bytes >= 4 * 4 * 3, "level 0 held: {st:?}");

    // Several threads at once, on a fresh store: the first decode races.
    const THREADS: usize = 4;
    let store = TextureStore::new(StoreOptions::default());
    let compile = |g: &Graph| {
        let b = mxjit::texture::bind(g, &store).expect("bind");
        CompiledMaterial::compile_bound(g, OptLevel::Speed, &b).expect("compile")
    };
    let (cm1, cm2) = (compile(&g1), compile(&g2));
    let barrier = Barrier::new(THREADS);
    let results: Vec<Vec<Vec<u32>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let (cm1, cm2, store, barrier, g1) = (&cm1, &cm2, &store, &barrier, &g1);
                s.spawn(move || {
                    // Odd threads also run an interpreter on the same store.
                    let mut it = (t % 2 == 1)
                        .then(|| Interp::<f32>::with_store(g1, store).expect("interpreter"));
                    barrier.wait();
                    let mut out = vec![];
                    for k in 0..64 {
                        let ctx = ShadingContext::bake_pixel(k % 8, k / 8, 8, 8);
                        let mut o1 = vec![0f32; cm1.lanes()];
                        let mut o2 = vec![0f32; cm2.lanes()];
                        cm1.eval_into(&ctx, &mut o1);
                        cm2.eval_into(&ctx, &mut o2);
                        if let Some(it) = it.as_mut() {
                            let w = it.eval(&ctx)[0].output_words().expect("words");
                            assert_words(&o1[..w.len()], &w, "thread: jit against interpreter");
                        }
                        out.push(o1.iter().chain(&o2).map(|x| x.to_bits()).collect());
                    }
                    out
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a thread panicked"))
            .collect()
    });
    for (t, r) in results.iter().enumerate() {
        assert_eq!(r, &results[0], "thread {t} saw other values than thread 0");
    }
    // The threads' values are the single-threaded ones.
    let mut m1 = Mat::new(&g1, &store);
    let mut m2 = Mat::new(&g2, &store);
    for (k, threaded) in results[0].iter().enumerate() {
        let ctx = ShadingContext::bake_pixel(k % 8, k / 8, 8, 8);
        let w: Vec<u32> = m1.eval(&ctx)[0]
            .iter()
            .chain(&m2.eval(&ctx)[0])
            .map(|x| x.to_bits())
            .collect();
        assert_eq!(&w, threaded, "threaded value at pixel {k}");
    }
    let st = store.stats();
    assert_eq!(
        (st.bound, st.opened, st.decoded, st.failed),
        (1, 1, 1, 0),
        "{THREADS} threads evaluating two materials at once must open and decode shared.png once: {st:?}"
    );
    println!("shared file: opened once by 2 materials x 2 nodes, sequentially and from {THREADS} threads");
}

// ---------------------------------------------------------------------------------------------
// 2. Missing and unreadable files
// ---------------------------------------------------------------------------------------------

#[test]
fn unreadable_files_give_the_default_with_one_warning() {
    let dir = TempDir::new("broken");
    fixture(&dir);
    // The PNG writer of this test is right: IEND's CRC is the well-known one.
    assert_eq!(
        &png_claiming(1, 1)[png_claiming(1, 1).len() - 4..],
        &[0xAE, 0x42, 0x60, 0x82]
    );
    let cases: [(&str, &[&str]); 8] = [
        ("missing file", &["does not exist"]),
        ("truncated PNG", &["corrupt"]),
        ("zero-byte file", &["empty"]),
        ("IHDR of 100000 x 100000", &["too large", "100000 x 100000"]),
        ("random garbage", &["corrupt"]),
        ("garbage after a PNG signature", &["corrupt"]),
        ("garbage named .tga", &[]),
        (
            "wrong EXR layer",
            &["no layer named \"normal\"", "\"diffuse\"", "\"specular\""],
        ),
    ];
    let mut report = vec![];
    for ((label, says), (file, layer)) in cases.iter().zip(BROKEN_FILES) {
        let store = TextureStore::new(StoreOptions::default());
        let g = build(&dir.0, &broken_doc(file, layer), &[]);
        let mut m = Mat::new(&g, &store);
        let (oc, of) = (m.out("ng/o_c"), m.out("ng/o_f"));
        let t0 = Instant::now();
        m.eval(&ShadingContext::bake(0.5, 0.5));
        let first = t0.elapsed().as_secs_f64();
        let mut evals = 1;
        for k in 0..100 {
            for ctx in [
                ShadingContext::bake_pixel(k % 10, k / 10, 10, 10),
                ShadingContext::bake(k as f32 * 0.37 - 5.0, 2.0 - k as f32 * 0.11),
            ] {
                let w = m.eval(&ctx);
                assert_words(
                    &w[oc],
                    &[0.3, 0.6, 0.9],
                    &format!("{label} ({file}): color3 default, exactly"),
                );
                assert_words(
                    &w[of],
                    &[0.7],
                    &format!("{label} ({file}): float default, exactly"),
                );
                evals += 1;
            }
        }
        let st = store.stats();
        assert_eq!(
            (st.bound, st.opened, st.decoded, st.failed, st.bytes),
            (1, 1, 0, 1, 0),
            "{label} ({file}): two nodes, {evals} evaluations x 3 evaluators: one file bound, opened once, failed once: {st:?}"
        );
        let warnings = store.warnings();
        assert_eq!(
            warnings.len(),
            1,
            "{label} ({file}): exactly one warning: {warnings:?}"
        );
        let w = &warnings[0];
        assert!(w.contains(file), "{label}: the warning names the file: {w}");
        for s in *says {
            assert!(
                w.to_lowercase().contains(&s.to_lowercase()),
                "{label} ({file}): the warning should say {s:?}: {w}"
            );
        }
        if file == "huge.png" {
            assert!(
                first < 1.0,
                "{label}: the first lookup must fail fast without allocating the pixels, took {first:.3} s"
            );
        }
        report.push(format!("{label}: {first:.4} s: {w}"));
    }
    println!("{}", report.join("\n"));
}

// ---------------------------------------------------------------------------------------------
// 3. Path confinement
// ---------------------------------------------------------------------------------------------

#[test]
fn texture_paths_are_confined_to_the_allowed_folders() {
    let root = TempDir::new("confine");
    let docdir = root.join("a/b");
    std::fs::create_dir_all(&docdir).expect("create a/b");
    solid(&root.join("secret.png"), SECRET);
    png8(&docdir.join("inside.png"), 2, 2, 3, |_, _, c| 10 + c as u8);
    let secret: Vec<f32> = SECRET.iter().map(|b| n8(*b)).collect();
    let mut cases = vec![
        ("image", "/etc/passwd".to_string()),
        ("image", "../../secret.png".to_string()),
        ("tiledimage", "../../secret.png".to_string()),
        ("image", root.join("secret.png").display().to_string()),
    ];
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(root.join("secret.png"), docdir.join("link.png"))
            .expect("symlink");
        cases.push(("image", "link.png".to_string()));
    }
    let doc_path = docdir.join("doc.mtlx").display().to_string();
    for (category, file) in &cases {
        let g = build_named(
            &docdir,
            "doc.mtlx",
            &confined_doc(category, file),
            &[],
            &BuildOptions::default(),
        );
        let store = TextureStore::new(StoreOptions::default());
        let e1 = match Interp::<f32>::with_store(&g, &store) {
            Ok(_) => panic!("{category} file={file:?} outside the document folder must not bind (Interp::with_store)"),
            Err(e) => e.to_string(),
        };
        let e2 = match mxjit::texture::bind(&g, &store) {
            Ok(_) => panic!("{category} file={file:?} outside the document folder must not bind (texture::bind)"),
            Err(e) => e.to_string(),
        };
        assert!(
            CompiledMaterial::compile(&g, OptLevel::Speed).is_err(),
            "{file:?}: CompiledMaterial::compile (a default store) must refuse it too"
        );
        for (api, e) in [("Interp::with_store", &e1), ("texture::bind", &e2)] {
            for want in [
                format!("{doc_path}:4:5"),
                "ng/img".to_string(),
                "outside the allowed folders".to_string(),
            ] {
                assert!(
                    e.contains(&want),
                    "{api} error for {category} file={file:?} should contain {want:?}: {e}"
                );
            }
        }
        assert_eq!(store.stats().opened, 0, "a refused file is never opened");
        // A search path makes the folder allowed; so does allow_any_path.
        let allowing = [
            StoreOptions {
                search_paths: vec![if file.starts_with("/etc") {
                    PathBuf::from("/etc")
                } else {
                    root.0.clone()
                }],
                ..Default::default()
            },
            StoreOptions {
                allow_any_path: true,
                ..Default::default()
            },
        ];
        for opts in allowing {
            let what = format!("{category} file={file:?} with {opts:?}");
            let store = TextureStore::new(opts);
            let mut m = Mat::new(&g, &store);
            let w = m.eval(&ShadingContext::bake(0.5, 0.5));
            if file.starts_with("/etc") {
                // Allowed, but not an image: the default, one warning.
                assert_words(&w[0], &[0.0, 0.0, 0.0], &what);
                assert_eq!(store.warnings().len(), 1, "{what}: {:?}", store.warnings());
            } else {
                assert_words(&w[0], &secret, &format!("{what}: reads secret.png"));
            }
        }
    }
    // Relative names that stay inside bind with the default store.
    let g = build_named(
        &docdir,
        "doc.mtlx",
        &confined_doc("image", "./x/../inside.png"),
        &[],
        &BuildOptions::default(),
    );
    let store = TextureStore::new(StoreOptions::default());
    let w = Mat::new(&g, &store).eval(&ShadingContext::bake(0.5, 0.5));
    assert_words(
        &w[0],
        &[n8(10), n8(11), n8(12)],
        "./x/../inside.png stays in the document folder",
    );
    println!(
        "path confinement: {} refused names, each allowed by a search path and by allow_any_path",
        cases.len()
    );
}

// ---------------------------------------------------------------------------------------------
// 4. Sampling semantics
// ---------------------------------------------------------------------------------------------

/// Texels as f64 RGBA (missing channels 0, alpha 1), row 0 the top row.
struct Texels {
    w: i64,
    h: i64,
    px: Vec<[f64; 4]>,
}

impl Texels {
    fn rgb8() -> Texels {
        let (w, h) = RGB8;
        let mut px = vec![];
        for y in 0..h {
            for x in 0..w {
                px.push([
                    n8(rgb8(x, y, 0)) as f64,
                    n8(rgb8(x, y, 1)) as f64,
                    n8(rgb8(x, y, 2)) as f64,
                    1.0,
                ]);
            }
        }
        Texels {
            w: w as i64,
            h: h as i64,
            px,
        }
    }
}

/// GL's wrap of texel index `i` on an axis of `n` texels; `None`: the border.
fn wrap(mode: &str, i: i64, n: i64) -> Option<i64> {
    match mode {
        "constant" => (0..n).contains(&i).then_some(i),
        "clamp" => Some(i.clamp(0, n - 1)),
        "periodic" => Some(i.rem_euclid(n)),
        "mirror" => {
            let m = i.rem_euclid(2 * n);
            Some(if m < n { m } else { 2 * n - 1 - m })
        }
        _ => unreachable!(),
    }
}

/// The uniform cubic B-spline weights of the texels at offsets -1, 0, 1, 2 from the one
/// below the sample, for fraction `f`.
fn bspline(f: f64) -> [f64; 4] {
    [
        (1.0 - f).powi(3) / 6.0,
        (3.0 * f.powi(3) - 6.0 * f * f + 4.0) / 6.0,
        (-3.0 * f.powi(3) + 3.0 * f * f + 3.0 * f + 1.0) / 6.0,
        f.powi(3) / 6.0,
    ]
}

/// A level-0 lookup computed by hand: s = u * w, t = (1 - v) * h (v = 1 is the top row);
/// closest reads texel floor(s), floor(t); linear and cubic weigh the texels around
/// (s - 1/2, t - 1/2) bilinearly or by the B-spline; the border is `border`.
fn model(
    tex: &Texels,
    u: f64,
    v: f64,
    mu: &str,
    mv: &str,
    filter: &str,
    border: [f64; 4],
) -> [f64; 4] {
    let s = u * tex.w as f64;
    let t = (1.0 - v) * tex.h as f64;
    let fetch = |i: i64, j: i64| match (wrap(mu, i, tex.w), wrap(mv, j, tex.h)) {
        (Some(x), Some(y)) => tex.px[(y * tex.w + x) as usize],
        _ => border,
    };
    let mut acc = [0.0; 4];
    match filter {
        "closest" => return fetch(s.floor() as i64, t.floor() as i64),
        "linear" => {
            let (x0, y0) = ((s - 0.5).floor(), (t - 0.5).floor());
            let (fx, fy) = (s - 0.5 - x0, t - 0.5 - y0);
            for (j, wy) in [(0, 1.0 - fy), (1, fy)] {
                for (i, wx) in [(0, 1.0 - fx), (1, fx)] {
                    let p = fetch(x0 as i64 + i, y0 as i64 + j);
                    for k in 0..4 {
                        acc[k] += wx * wy * p[k];
                    }
                }
            }
        }
        _ => {
            let (x0, y0) = ((s - 0.5).floor(), (t - 0.5).floor());
            let (wx, wy) = (bspline(s - 0.5 - x0), bspline(t - 0.5 - y0));
            for (j, wyj) in wy.iter().enumerate() {
                for (i, wxi) in wx.iter().enumerate() {
                    let p = fetch(x0 as i64 - 1 + i as i64, y0 as i64 - 1 + j as i64);
                    for k in 0..4 {
                        acc[k] += wxi * wyj * p[k];
                    }
                }
            }
        }
    }
    acc
}

#[test]
fn address_modes_and_filters_match_hand_computed_lookups() {
    let dir = TempDir::new("sampling");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &sampling_doc(), &[]);
    let mut m = Mat::new(&g, &store);
    let tex = Texels::rgb8();
    let border = [0.2f32 as f64, 0.4f32 as f64, 0.6f32 as f64, 1.0];
    let coords = [-0.25f32, 1.25, 2.75, -1.0, 0.0, 0.1, 0.5, 0.9, 1.0];
    let mut checked = 0;
    let mut check = |m: &mut Mat, ctx: &ShadingContext, closest_only: bool| {
        let (u, v) = (ctx.texcoord[0][0] as f64, ctx.texcoord[0][1] as f64);
        let w = m.eval(ctx);
        for mu in MODES {
            for mv in MODES {
                for f in FILTERS {
                    if closest_only && f != "closest" {
                        continue;
                    }
                    let o = m.out(&format!("ng/o_{mu}_{mv}_{f}"));
                    let want = model(&tex, u, v, mu, mv, f, border);
                    let what = format!(
                        "rgb8.png (5 x 3) at uv ({u}, {v}), uaddressmode {mu}, vaddressmode {mv}, filtertype {f}{}",
                        if closest_only { ", pixel footprint (level 0)" } else { ", no footprint" }
                    );
                    if f == "closest" {
                        let want: Vec<f32> = want[..3].iter().map(|x| *x as f32).collect();
                        assert_words(&w[o], &want, &what);
                    } else {
                        assert_close(&w[o], &want[..3], 1e-6, &what);
                    }
                    checked += 1;
                }
            }
        }
    };
    for &u in &coords {
        for &v in &coords {
            check(&mut m, &ShadingContext::bake(u, v), false);
        }
    }
    // With a pixel footprint magnifying the image, closest still reads level 0 exactly.
    for row in 0..16 {
        for col in 0..16 {
            check(&mut m, &ShadingContext::bake_pixel(col, row, 16, 16), true);
        }
    }
    // The constant mode's border is the default exactly, in both axes.
    for (u, v) in [(-0.25f32, 0.5f32), (1.25, 0.5), (0.5, -0.25), (0.5, 2.75)] {
        let w = m.eval(&ShadingContext::bake(u, v));
        for f in ["closest", "linear"] {
            let o = m.out(&format!("ng/o_constant_constant_{f}"));
            assert_words(
                &w[o],
                &[0.2, 0.4, 0.6],
                &format!("constant mode, {f}, uv ({u}, {v}) outside [0, 1]: the default"),
            );
        }
    }
    println!("sampling: {checked} lookups against the hand-computed model");
}

#[test]
fn image_channels_depths_and_orientation() {
    let dir = TempDir::new("channels");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &channels_doc(), &[]);
    let mut m = Mat::new(&g, &store);
    let mut checked = 0;
    for pixel in [false, true] {
        for y in 0..2u32 {
            for x in 0..4u32 {
                let (u, v) = ((x as f32 + 0.5) / 4.0, 1.0 - (y as f32 + 0.5) / 2.0);
                let mut ctx = ShadingContext::bake(u, v);
                if pixel {
                    // A footprint smaller than a texel: level 0.
                    ctx.footprint = [1.0 / 64.0, 0.0, 0.0, -1.0 / 64.0];
                }
                let w = m.eval(&ctx);
                let g8 = n8(gray8(x, y));
                let e = exr_texel(x as usize, y as usize);
                let rgba: [f32; 4] = std::array::from_fn(|c| n8(rgba8(x, y, c as u32)));
                let r16: [f32; 3] = std::array::from_fn(|c| n16(rgb16(x, y, c as u32)));
                let expect: Vec<(&str, Vec<f32>)> = vec![
                    // The specification's rule: zeros past the file's channels, alpha 1.
                    // (The reference oracle replicates a 1-channel file: (g, g, g, 1).)
                    ("gray_c3", vec![g8, 0.0, 0.0]),
                    ("gray_c4", vec![g8, 0.0, 0.0, 1.0]),
                    ("gray_f", vec![g8]),
                    ("gray_v2", vec![g8, 0.0]),
                    ("ga_c4", vec![g8, n8(alpha8(x, y)), 0.0, 1.0]),
                    ("ga_v3", vec![g8, n8(alpha8(x, y)), 0.0]),
                    ("rgba_f", vec![rgba[0]]),
                    ("rgba_c3", rgba[..3].to_vec()),
                    ("rgba_c4", rgba.to_vec()),
                    ("rgba_v2", rgba[..2].to_vec()),
                    ("rgb16_c3", r16.to_vec()),
                    ("rgb16_c4", vec![r16[0], r16[1], r16[2], 1.0]),
                    ("gray16_f", vec![n16(gray16(x, y))]),
                    ("exr_c4", e.to_vec()),
                    ("exr_v4", e.to_vec()),
                ];
                for (name, want) in &expect {
                    // With a footprint, linear is the EWA, which weighs the neighbours even
                    // when it magnifies (as llvmpipe does): only closest reads the texel.
                    if pixel && filter_of(name) != "closest" {
                        continue;
                    }
                    let o = m.out(&format!("ng/o_{name}"));
                    // Texel centers: linear reads the texel exactly too (weights 1 and 0).
                    assert!(
                        w[o].len() == want.len() && w[o].iter().zip(want).all(|(a, b)| a == b),
                        "{name} at texel ({x}, {y}) (uv {u}, {v}{}): got {:?}, want {want:?}",
                        if pixel { ", footprint" } else { "" },
                        w[o]
                    );
                    checked += 1;
                }
            }
        }
        // layers.exr (2 x 2): the named layer and the default layer (the first part's).
        for y in 0..2 {
            for x in 0..2 {
                let (u, v) = ((x as f32 + 0.5) / 2.0, 1.0 - (y as f32 + 0.5) / 2.0);
                let mut ctx = ShadingContext::bake(u, v);
                if pixel {
                    ctx.footprint = [1.0 / 64.0, 0.0, 0.0, -1.0 / 64.0];
                }
                let w = m.eval(&ctx);
                for (name, base) in [("exr_specular", SPECULAR), ("exr_default_layer", DIFFUSE)] {
                    if pixel && filter_of(name) != "closest" {
                        continue;
                    }
                    let want = [base[0] + x as f32, base[1] + y as f32, base[2]];
                    assert_words(
                        &w[m.out(&format!("ng/o_{name}"))],
                        &want,
                        &format!("{name} at texel ({x}, {y})"),
                    );
                    checked += 1;
                }
            }
        }
    }
    // Orientation: v = 1 is the top row of the file (tb.png: red on top, blue below).
    for (v, want) in [
        (0.75f32, [1.0f32, 0.0, 0.0]),
        (0.25, [0.0, 0.0, 1.0]),
        (0.99, [1.0, 0.0, 0.0]),
        (0.01, [0.0, 0.0, 1.0]),
    ] {
        let w = m.eval(&ShadingContext::bake(0.5, v));
        assert_words(
            &w[m.out("ng/o_tb")],
            &want,
            &format!("tb.png at v = {v}: v = 1 is the file's top row"),
        );
        checked += 1;
    }
    println!("channels: {checked} texel checks");
}

#[test]
fn footprints_select_mip_levels() {
    let dir = TempDir::new("mips");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &mip_doc(), &[]);
    let mut m = Mat::new(&g, &store);
    let solid = [90.0 / 255.0, 160.0 / 255.0, 230.0 / 255.0];
    let mut checked = 0;
    for row in 0..16 {
        for col in 0..16 {
            let (u, v) = pixel_uv(col, row, 16);
            // No footprint: level 0 of the 1-texel checker (texel (4 col + 2, 4 row + 2)).
            let w = m.eval(&ShadingContext::bake(u, v));
            let parity = ((4 * col + 2 + 4 * row + 2) % 2) as f32;
            assert_words(
                &w[m.out("ng/o_checker64_closest")],
                &[parity],
                "checker64 closest, no footprint: level 0",
            );
            // A footprint of 4 texels: level 2, where the checker is 0.5 everywhere.
            let w = m.eval(&ShadingContext::bake_pixel(col, row, 16, 16));
            assert_words(
                &w[m.out("ng/o_checker64_closest")],
                &[0.5],
                &format!("checker64 closest at pixel ({col}, {row}) of 16 x 16: level 2"),
            );
            for f in ["linear", "cubic"] {
                assert_close(
                    &w[m.out(&format!("ng/o_checker64_{f}"))],
                    &[0.5],
                    1e-6,
                    &format!(
                        "checker64 {f} at pixel ({col}, {row}) of 16 x 16: the EWA of level 2"
                    ),
                );
                assert_close(
                    &w[m.out(&format!("ng/o_solid_{f}"))],
                    &solid,
                    1e-6,
                    &format!(
                        "solid.png {f} at pixel ({col}, {row}): a solid image filters to its color"
                    ),
                );
            }
            checked += 7;
        }
    }
    // Minifying a 4 x 4 solid image at 2 x 2 and 1 x 1 bakes.
    for n in [1, 2] {
        for row in 0..n {
            for col in 0..n {
                let w = m.eval(&ShadingContext::bake_pixel(col, row, n, n));
                for f in FILTERS {
                    assert_close(
                        &w[m.out(&format!("ng/o_solid_{f}"))],
                        &solid,
                        1e-6,
                        &format!("solid.png {f}, {n} x {n} bake"),
                    );
                    checked += 1;
                }
            }
        }
    }
    println!("mips: {checked} checks");
}

// ---------------------------------------------------------------------------------------------
// 5. Tokens and frames
// ---------------------------------------------------------------------------------------------

fn rgb_of(b: [u8; 3]) -> Vec<f32> {
    b.iter().map(|x| n8(*x)).collect()
}

fn check_tiles(token: &str, file: &str, tiles: &[(&str, [u8; 3]); 3], missing: &str) {
    let dir = TempDir::new("tiles");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &tiles_doc(file), &[]);
    let mut m = Mat::new(&g, &store);
    let default = [0.01f32, 0.02, 0.03];
    // Outside [0, 10) in u or v: the default, nothing opened.
    let outside = [
        (-0.5f32, 0.5f32),
        (10.5, 0.5),
        (0.5, -0.01),
        (0.5, 10.0),
        (10.0, 10.0),
        (-1e30, 0.5),
        (f32::NAN, 0.5),
        (0.5, f32::INFINITY),
    ];
    for _ in 0..3 {
        for (u, v) in outside {
            let w = m.eval(&ShadingContext::bake(u, v));
            assert_words(
                &w[0],
                &default,
                &format!("{token} at uv ({u}, {v}) outside the tiles"),
            );
        }
    }
    let st = store.stats();
    assert_eq!(
        (st.opened, store.warnings().len()),
        (0, 0),
        "{token}: lookups outside [0, 10) must open nothing: {st:?} {:?}",
        store.warnings()
    );
    // Inside each tile, at several points: its color.
    let origin = [(0.0f32, 0.0f32), (1.0, 0.0), (0.0, 1.0)];
    for ((tile, rgb), (ou, ov)) in tiles.iter().zip(origin) {
        for (fu, fv) in [(0.5f32, 0.5f32), (0.1, 0.9), (0.75, 0.25), (0.0, 0.0)] {
            let what = format!("{token} tile {tile} at uv ({}, {})", ou + fu, ov + fv);
            let mut ctx = ShadingContext::bake(ou + fu, ov + fv);
            assert_words(&m.eval(&ctx)[0], &rgb_of(*rgb), &what);
            // With a footprint (the EWA of a solid tile: its color up to rounding).
            ctx.footprint = [0.01, 0.0, 0.0, -0.01];
            let want: Vec<f64> = rgb_of(*rgb).iter().map(|x| *x as f64).collect();
            assert_close(&m.eval(&ctx)[0], &want, 1e-6, &format!("{what}, footprint"));
        }
    }
    let st = store.stats();
    assert_eq!(
        (st.opened, st.decoded, st.failed),
        (3, 3, 0),
        "{token}: three tiles opened once each: {st:?}"
    );
    // A missing tile: the default, one warning however many lookups.
    for (u, v) in [(1.5f32, 1.5f32), (1.1, 1.9), (1.9, 1.01)] {
        for _ in 0..5 {
            let w = m.eval(&ShadingContext::bake(u, v));
            assert_words(
                &w[0],
                &default,
                &format!("{token}: missing tile {missing} at uv ({u}, {v})"),
            );
        }
    }
    let st = store.stats();
    let warnings = store.warnings();
    assert_eq!(
        (st.opened, st.failed),
        (4, 1),
        "{token}: the missing tile is tried once: {st:?}"
    );
    assert_eq!(
        warnings.len(),
        1,
        "{token}: one warning for the missing tile: {warnings:?}"
    );
    assert!(
        warnings[0].contains(missing),
        "{token}: the warning names {missing}: {}",
        warnings[0]
    );
}

#[test]
fn udim_and_uvtile_tokens_select_tiles() {
    check_tiles("<UDIM>", "udim.<UDIM>.png", &UDIM_TILES, "udim.1012.png");
    check_tiles(
        "<UVTILE>",
        "uvt_<UVTILE>.png",
        &UVTILE_TILES,
        "uvt_u2_v2.png",
    );
    println!("tiles: <UDIM> and <UVTILE>, 3 tiles, a missing one and 8 outside points each");
}

#[test]
fn frame_tokens_and_frame_ranges() {
    let dir = TempDir::new("frames");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &frames_doc(), &[]);
    let mut m = Mat::new(&g, &store);
    let default = vec![0.5f32, 0.25, 0.125];
    // The image frame for frames 0..=8 with framerange 1-3, by end action (None: the
    // default), as the specification describes them (mirror: back and forth, repeating the
    // end frames as GL's MIRRORED_REPEAT does).
    let table: [(&str, [Option<u32>; 9]); 4] = [
        (
            "constant",
            [
                None,
                Some(1),
                Some(2),
                Some(3),
                None,
                None,
                None,
                None,
                None,
            ],
        ),
        (
            "clamp",
            [
                Some(1),
                Some(1),
                Some(2),
                Some(3),
                Some(3),
                Some(3),
                Some(3),
                Some(3),
                Some(3),
            ],
        ),
        (
            "periodic",
            [
                Some(3),
                Some(1),
                Some(2),
                Some(3),
                Some(1),
                Some(2),
                Some(3),
                Some(1),
                Some(2),
            ],
        ),
        (
            "mirror",
            [
                Some(1),
                Some(1),
                Some(2),
                Some(3),
                Some(3),
                Some(2),
                Some(1),
                Some(1),
                Some(2),
            ],
        ),
    ];
    let mut checked = 0;
    for _ in 0..2 {
        for frame in 0..=8u32 {
            for frac in [0.0f32, 0.5, 0.99] {
                let mut ctx = ShadingContext::bake(0.3, 0.6);
                ctx.frame = frame as f32 + frac;
                let w = m.eval(&ctx);
                for (action, frames) in &table {
                    let want = frames[frame as usize]
                        .map_or(default.clone(), |n| rgb_of(frame_color('f', n)));
                    assert_words(
                        &w[m.out(&format!("ng/o_f_{action}"))],
                        &want,
                        &format!(
                            "f.{{frame}}.png, framerange 1-3, frameendaction {action}, frame {}",
                            ctx.frame
                        ),
                    );
                }
                let want = if (1..=3).contains(&frame) {
                    rgb_of(frame_color('g', frame))
                } else {
                    default.clone()
                };
                assert_words(
                    &w[m.out("ng/o_g")],
                    &want,
                    &format!("g.{{04frame}}.png at frame {}", ctx.frame),
                );
                let want = rgb_of(frame_color('f', (frame + 1).clamp(1, 3)));
                assert_words(
                    &w[m.out("ng/o_f_offset")],
                    &want,
                    &format!("frameoffset 1, clamp, frame {}", ctx.frame),
                );
                checked += 6;
            }
        }
    }
    let st = store.stats();
    let warnings = store.warnings();
    // g.0000.png and g.0004.png .. g.0008.png are missing: one warning each.
    assert_eq!(
        warnings.len(),
        6,
        "one warning per missing frame file: {warnings:#?}"
    );
    for f in [0, 4, 5, 6, 7, 8] {
        let name = format!("g.{f:04}.png");
        assert_eq!(
            warnings.iter().filter(|w| w.contains(&name)).count(),
            1,
            "one warning names {name}: {warnings:#?}"
        );
    }
    assert_eq!(
        (st.opened, st.decoded, st.failed),
        (12, 6, 6),
        "f.1-3, g.0001-0003 decoded once each; 6 missing g frames tried once: {st:?}"
    );
    println!("frames: {checked} checks over frames 0..8");
}

#[test]
fn nodegraph_tokens_substitute_into_file_names() {
    let dir = TempDir::new("tokens");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &tokens_doc(), &[]);
    let mut m = Mat::new(&g, &store);
    for k in 0..20 {
        let w = m.eval(&ShadingContext::bake(k as f32 * 0.05, 0.5));
        assert_words(
            &w[m.out("ng/o_known")],
            &rgb_of(TOKEN),
            "tex_[res].png with <token name=\"res\" value=\"2k\"> reads tex_2k.png",
        );
        assert_words(
            &w[m.out("ng/o_unknown")],
            &[0.9, 0.8, 0.7],
            "tex_[nope].png (no such token): the default",
        );
    }
    let warnings = store.warnings();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("tex_[nope].png"),
        "an unknown token stays in the name: {}",
        warnings[0]
    );
}

// ---------------------------------------------------------------------------------------------
// 6. Color management
// ---------------------------------------------------------------------------------------------

#[test]
fn color_management_converts_color_textures() {
    let dir = TempDir::new("cm");
    fixture(&dir);
    let mut checked = 0;
    for (root, working) in [
        (" colorspace=\"lin_rec709\"", ColorSpace::LinRec709),
        ("", ColorSpace::LinRec709),
        (" colorspace=\"acescg\"", ColorSpace::Acescg),
    ] {
        let text = cm_doc(root);
        let store = TextureStore::new(StoreOptions::default());
        let g_on = build(&dir.0, &text, &[]);
        let off = BuildOptions {
            color_management: false,
            ..Default::default()
        };
        let g_off = build_named(&dir.0, "doc.mtlx", &text, &[], &off);
        let mut on = Mat::new(&g_on, &store);
        let mut raw = Mat::new(&g_off, &store);
        // Without color management a color texture gives its file's values.
        for y in 0..2u32 {
            for x in 0..4u32 {
                let ctx =
                    ShadingContext::bake((x as f32 + 0.5) / 4.0, 1.0 - (y as f32 + 0.5) / 2.0);
                let want: Vec<f32> = (0..4).map(|c| n8(rgba8(x, y, c))).collect();
                let w = raw.eval(&ctx);
                assert_words(
                    &w[raw.out("ng/o_srgb4")],
                    &want,
                    &format!("color_management: false, rgba8.png texel ({x}, {y}): the raw texel"),
                );
                checked += 1;
            }
        }
        for row in 0..8 {
            for col in 0..8 {
                for ctx in [
                    ShadingContext::bake_pixel(col, row, 8, 8),
                    ShadingContext::bake(col as f32 * 0.3 - 0.7, row as f32 * 0.2),
                ] {
                    let (w_on, w_raw) = (on.eval(&ctx), raw.eval(&ctx));
                    let conv = |from: ColorSpace, r: &[f32]| -> Vec<f32> {
                        let mut c = r.to_vec();
                        c[..3].copy_from_slice(&cm::convert::<f32>(
                            from,
                            working,
                            [r[0], r[1], r[2]],
                        ));
                        c
                    };
                    let mut expect: Vec<(&str, Vec<f32>)> = vec![];
                    for (name, from) in [
                        ("srgb", Some(ColorSpace::SrgbTexture)),
                        ("srgb4", Some(ColorSpace::SrgbTexture)),
                        ("img", Some(ColorSpace::SrgbTexture)),
                        ("acescg", Some(ColorSpace::Acescg)),
                        ("g22", Some(ColorSpace::G22Rec709)),
                        ("srgb_float", None),
                        ("unknown", None),
                    ] {
                        let o = if name == "img" {
                            "ng_cs/o_img".to_string()
                        } else {
                            format!("ng/o_{name}")
                        };
                        let r = &w_raw[raw.out(&o)];
                        let want = match from {
                            Some(f) if f != working => conv(f, r),
                            _ => r.clone(),
                        };
                        expect.push((name, want.clone()));
                        assert_words(
                            &w_on[on.out(&o)],
                            &want,
                            &format!(
                                "{o} in a document{root} ({}): cm::convert of the raw lookup {r:?}",
                                working.name()
                            ),
                        );
                        checked += 1;
                    }
                    // The transform is not the identity where it should act.
                    if working == ColorSpace::LinRec709 {
                        let r = &w_raw[raw.out("ng/o_srgb")];
                        assert!(
                            expect[0].1[0] < r[0] || r[0] == 0.0,
                            "srgb_texture darkens mid-tones: {r:?} -> {:?}",
                            expect[0].1
                        );
                    }
                }
            }
        }
    }
    println!("color management: {checked} converted lookups");
}

// ---------------------------------------------------------------------------------------------
// 7. Extreme coordinates
// ---------------------------------------------------------------------------------------------

/// Outputs of [`nodes_doc`] that are unit normals, and whether encoded to [0, 1]:
/// `heighttonormal` (flat (0, 0, 1) for a degenerate gradient) and `bump` (a normalmap of it).
const UNIT_NORMALS: [(&str, bool); 2] = [("ng/o_h2n", true), ("ng/o_bump", false)];

#[test]
fn extreme_coordinates_and_footprints_stay_finite_and_agree() {
    let dir = TempDir::new("extreme");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let g = build(&dir.0, &nodes_doc(), &[]);
    let mut m = Mat::new(&g, &store);
    let vals = [
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        1e30,
        -1e30,
        3e9,
        0.3,
    ];
    // Footprint sizes (none, one pixel of a 16 x 16 bake, huge, non-finite) in two shapes:
    // the bake's axis-aligned one and a sheared one.
    let derivs = [
        None,
        Some(1.0 / 16.0),
        Some(1e10),
        Some(1e30),
        Some(f32::NAN),
        Some(f32::INFINITY),
    ];
    let unit: Vec<(usize, bool)> = UNIT_NORMALS
        .iter()
        .map(|(name, encoded)| (m.out(name), *encoded))
        .collect();
    // Per output: contexts with a non-finite result, with a non-unit normal; the first.
    let mut bad: std::collections::BTreeMap<String, (usize, String)> = Default::default();
    let mut evals = 0;
    for &u in &vals {
        for &v in &vals {
            for d in derivs {
                for sheared in [false, true] {
                    if d.is_none() && sheared {
                        continue;
                    }
                    let mut ctx = ShadingContext::bake(0.5, 0.5);
                    ctx.texcoord = [[u, v, 0.0]; 4];
                    ctx.position_object = [u, v, u];
                    ctx.position_world = [v, u, v];
                    if let Some(d) = d {
                        if sheared {
                            ctx.footprint = [d, 0.0, d * 0.5, -d];
                            ctx.position_derivs =
                                [[d, 0.0, d], [0.0, -d, 0.0], [d, d, 0.0], [0.0, d, -d]];
                        } else {
                            let (dx, dy) = ([2.0 * d, 0.0, 0.0], [0.0, -2.0 * d, 0.0]);
                            ctx.footprint = [d, 0.0, 0.0, -d];
                            ctx.position_derivs = [dx, dy, dx, dy];
                        }
                    }
                    let w = m.eval(&ctx);
                    evals += 1;
                    let mut note = |k: usize, what: &str| {
                        let e = bad
                            .entry(format!("{} ({what})", g.outputs[k].name))
                            .or_insert((0, format!("{:?} at {}", w[k], describe(&ctx))));
                        e.0 += 1;
                    };
                    for (k, words) in w.iter().enumerate() {
                        if words.iter().any(|x| !x.is_finite()) {
                            note(k, "non-finite");
                        }
                    }
                    for &(k, encoded) in &unit {
                        let n: Vec<f64> = w[k]
                            .iter()
                            .map(|x| {
                                if encoded {
                                    *x as f64 * 2.0 - 1.0
                                } else {
                                    *x as f64
                                }
                            })
                            .collect();
                        let len = n.iter().map(|x| x * x).sum::<f64>().sqrt();
                        if len.is_finite() && (len - 1.0).abs() > 1e-3 {
                            note(k, "not a unit normal");
                        }
                    }
                }
            }
        }
    }
    println!(
        "extreme: {evals} contexts x {} outputs, JIT (Speed, None) == interpreter on {} words",
        g.outputs.len(),
        m.words
    );
    let lines: Vec<String> = bad
        .iter()
        .map(|(o, (n, first))| format!("  {o}: {n} of {evals} contexts, first {first}"))
        .collect();
    assert!(
        lines.is_empty(),
        "FINDINGS (src/ or runtime/ bugs, not test errors): texture and convolution results that are not finite, or normals that are not unit. \
         Known causes: hextiledimage gives NaN for a non-finite texture coordinate (runtime/src/texture/hextile.rs: fract(NaN) reaches the blend weights); \
         heighttonormal (src/interp/ops/texture.rs height_to_normal) squares the cross product in f32, which overflows for footprints past ~4e9 \
         (zero normal, encoded (0.5, 0.5, 0.5)) and gives NaN past ~1e19 or for an infinite footprint; bump inherits it.\n{}",
        lines.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// 8. JIT against the interpreter, f64 against f32, over every document of this file
// ---------------------------------------------------------------------------------------------

/// The bake of test 8: N x N pixels with a one-pixel footprint.
const N8: usize = 16;

#[test]
fn every_document_jit_matches_the_interpreter_bit_for_bit() {
    let dir = TempDir::new("all-jit");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let mut mismatches = vec![];
    let (mut docs, mut outputs, mut words) = (0, 0, 0);
    for (label, text) in all_documents() {
        let g = build(&dir.0, &text, &[]);
        let mut m = Mat::new(&g, &store);
        m.strict = false;
        for row in 0..N8 {
            for col in 0..N8 {
                m.eval(&ShadingContext::bake_pixel(col, row, N8, N8));
            }
        }
        docs += 1;
        outputs += g.outputs.len();
        words += m.words;
        mismatches.extend(m.mismatches.iter().take(5).map(|s| format!("{label}: {s}")));
        if m.mismatches.len() > 5 {
            mismatches.push(format!(
                "{label}: ... {} mismatching output-pixels in all",
                m.mismatches.len()
            ));
        }
    }
    println!(
        "jit: {docs} documents, {outputs} outputs, {N8} x {N8} bake with a footprint: {words} words equal bit for bit (Speed and None)"
    );
    assert!(
        mismatches.is_empty(),
        "JIT differs from the f32 interpreter:\n{}",
        mismatches.join("\n")
    );
}

/// Why an output's f64 value is not a yardstick for its f32 value at pixel column `col`
/// (`None`: it is one).
fn f64_exempt(doc: &str, output: &str, col: usize) -> Option<&'static str> {
    let hex = ["hex", "hex4", "hexv", "nm_hex", "hexn", "nm_hexn"];
    if doc == "nodes" && hex.iter().any(|h| output == format!("ng/o_{h}")) {
        return Some("the hex-tile hash is defined by its f32 rounding (runtime/src/texture/hextile.rs, Precision)");
    }
    if doc == "nodes" && output == "ng/o_latlong" && col == N8 / 2 - 1 {
        return Some("the finite-difference derivative of the longitude across atan2's branch cut (x = 0, between the middle columns) is a jump of 0.5, a long EWA ellipse whose edge texels (weight e^-2) come and go with rounding");
    }
    None
}

#[test]
fn every_document_f64_interpreter_is_within_1e5_of_f32() {
    let dir = TempDir::new("all-f64");
    fixture(&dir);
    let store = TextureStore::new(StoreOptions::default());
    let mut report = vec![];
    let mut exempt: std::collections::BTreeMap<String, (f64, &str)> = Default::default();
    let mut fail = vec![];
    let (mut outputs, mut overall) = (0, 0.0f64);
    for (label, text) in all_documents() {
        let g = build(&dir.0, &text, &[]);
        let mut it = Interp::<f32>::with_store(&g, &store).expect("interpreter");
        let mut it64 = Interp::<f64>::with_store(&g, &store).expect("interpreter");
        let mut max = vec![0.0f64; g.outputs.len()];
        // Per output: pixels beyond 1e-5, and the first.
        let mut over: Vec<(usize, Option<String>)> = vec![(0, None); g.outputs.len()];
        for row in 0..N8 {
            for col in 0..N8 {
                let ctx = ShadingContext::bake_pixel(col, row, N8, N8);
                let (w32, w64) = (it.eval(&ctx), it64.eval(&ctx));
                for (k, (a, b)) in w32.iter().zip(&w64).enumerate() {
                    let (a, b) = (a.lanes(), b.lanes());
                    let e = a
                        .iter()
                        .zip(b)
                        .map(|(x, y)| {
                            if x.is_nan() && y.is_nan() {
                                0.0
                            } else {
                                let e = (*x as f64 - y).abs() / y.abs().max(1.0);
                                if e.is_nan() {
                                    f64::INFINITY
                                } else {
                                    e
                                }
                            }
                        })
                        .fold(0.0, f64::max);
                    let name = &g.outputs[k].name;
                    if let Some(why) = f64_exempt(&label, name, col) {
                        let x = exempt
                            .entry(format!("{label}: {name}"))
                            .or_insert((0.0, why));
                        x.0 = x.0.max(e);
                        continue;
                    }
                    max[k] = max[k].max(e);
                    if e > 1e-5 {
                        over[k].0 += 1;
                        if over[k].1.is_none() {
                            over[k].1 = Some(format!("pixel ({col}, {row}): f32 {a:?}, f64 {b:?}"));
                        }
                    }
                }
            }
        }
        outputs += g.outputs.len();
        let (worst, at) =
            max.iter().enumerate().fold(
                (0.0, 0),
                |acc, (k, e)| if *e > acc.0 { (*e, k) } else { acc },
            );
        overall = overall.max(worst);
        report.push(format!(
            "  {label}: {worst:.2e} ({})",
            g.outputs.get(at).map_or("", |o| o.name.as_str())
        ));
        for (k, e) in max.iter().enumerate() {
            if *e > 1e-5 {
                fail.push(format!(
                    "  {label}: {} differs by {e:.3e} at {} of {} pixels; first {}",
                    g.outputs[k].name,
                    over[k].0,
                    N8 * N8,
                    over[k].1.as_deref().unwrap_or("")
                ));
            }
        }
    }
    println!(
        "f64 against f32, max relative difference per document:\n{}",
        report.join("\n")
    );
    for (o, (e, why)) in &exempt {
        println!("  exempt {o}: {e:.2e} ({why})");
    }
    println!(
        "f64: {outputs} outputs of {} documents, {N8} x {N8} bake with a footprint: max relative difference {overall:.3e} outside the exemptions",
        all_documents().len()
    );
    assert!(
        fail.is_empty(),
        "f64 interpreter more than 1e-5 from f32. FINDING (runtime/src/texture/sample.rs, Address::nearest, periodic on a non-power-of-two axis, used by the EWA footprint filter): \
         the texel of a fetch at integer index i is taken from the fraction of i / n (llvmpipe's arithmetic, which f32 reproduces: checked against the oracle), so the texel depends on \
         the precision's rounding of i / n: for n = 3, f32 reads row 1 for i = -1 and f64 row 2 (f32 is wrong at i = -8, -4, -2, -1, 5, 7, f64 at -7, -5, 4, 8); every lookup of \
         rgb8.png (5 x 3, vaddressmode periodic) with a footprint then differs by up to 0.27, so f64 is no yardstick there:\n{}",
        fail.join("\n")
    );
}

#[test]
fn the_trilinear_filter_differs_from_ewa_and_both_evaluators_agree() {
    let dir = TempDir::new("trilinear");
    fixture(&dir);
    // The 64 x 64 checkerboard at about 1.5 texels per pixel: between mip levels 0 and 1,
    // where the two filters weigh the texels differently.
    let body = nodegraph(
        "ng",
        &[
            node("texcoord", "tc", "vector2", &[]),
            node(
                "multiply",
                "uv",
                "vector2",
                &[ic("in1", "vector2", "tc"), iv("in2", "float", "0.19")],
            ),
            image(
                "img",
                "color3",
                "checker64.png",
                &[ic("texcoord", "vector2", "uv")],
            ),
            output("out", "color3", "img"),
        ]
        .concat(),
    );
    let g = build(&dir.0, &doc("", &body), &["ng/out"]);
    let ewa = TextureStore::new(StoreOptions::default());
    let tri = TextureStore::new(StoreOptions {
        trilinear: true,
        ..StoreOptions::default()
    });
    // Mat checks the JIT (both opt levels) against the interpreter bit for bit.
    let (mut a, mut b) = (Mat::new(&g, &ewa), Mat::new(&g, &tri));
    let (mut differ, mut worst) = (0, 0f32);
    for row in 0..8 {
        for col in 0..8 {
            let ctx = ShadingContext::bake_pixel(col, row, 8, 8);
            let (x, y) = (a.eval(&ctx)[0].clone(), b.eval(&ctx)[0].clone());
            for (x, y) in x.iter().zip(&y) {
                assert!(y.is_finite() && (0.0..=1.0).contains(y), "trilinear {y}");
                worst = worst.max((x - y).abs());
            }
            if x != y {
                differ += 1;
            }
        }
    }
    println!("trilinear against EWA, minified: {differ} of 64 pixels differ, at most {worst:.3e}");
    assert!(differ > 0, "the store option selects another filter");
    // Both are averages of the same texels.
    assert!(worst < 0.25, "{worst}");
}
