//! Resource limits (issue 10, part 2): each limit is configurable, the default accepts
//! ordinary documents, and going past it gives an error that names the file, line, column
//! and element (or, for textures, which decode lazily, a store warning that names the file
//! while the node gives its default). Deep graphs build, compile and evaluate on a thread
//! with a small stack, so no stage recurses per node or per nesting level.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::diag::Error;
use mxjit::front::{load_file, load_str, LoadOptions};
use mxjit::interp::Interp;
use mxjit::ir::{self, BuildOptions, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit::{CompileOptions, ShadingContext};
use mxjit_cli::synth::{chain_doc, nested_doc};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mxjit-limits-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The first diagnostic of `e`, asserting that it names `file` with a line and column.
fn placed(e: &Error, file: &str) -> String {
    let d = &e.diagnostics[0];
    assert!(
        d.span.file.ends_with(file) && d.span.line >= 1 && d.span.col >= 1,
        "not placed in {file}: {e}"
    );
    e.to_string()
}

fn build(text: &str, opts: &BuildOptions) -> Result<ir::Graph, Error> {
    let doc = Arc::new(load_str(text, "gen.mtlx", &LoadOptions::default())?);
    let lib = Library::stdlib().for_document(&doc)?;
    ir::build(&lib, &doc, &Request::Paths(vec!["out".into()]), opts)
}

/// Runs `f` on a thread with a 256 KiB stack: recursion proportional to the input fails.
fn small_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap()
}

#[test]
fn document_size() {
    let text = chain_doc(10);
    let opts = LoadOptions {
        max_file_bytes: 100,
        ..Default::default()
    };
    let e = load_str(&text, "big.mtlx", &opts).unwrap_err();
    let msg = placed(&e, "big.mtlx");
    assert!(msg.contains("more than the limit of 100 bytes"), "{msg}");
    assert!(msg.contains("max_file_bytes"), "{msg}");
    assert!(load_str(&text, "big.mtlx", &LoadOptions::default()).is_ok());

    // A file, and a file included by a small one.
    let dir = tmp("size");
    std::fs::write(dir.join("big.mtlx"), &text).unwrap();
    let e = load_file(&dir.join("big.mtlx"), &opts).unwrap_err();
    let msg = placed(&e, "big.mtlx");
    assert!(msg.contains("more than the limit of 100 bytes"), "{msg}");
    // Not a regular file: refused before reading (a device would never end).
    let e = load_file(Path::new("/dev/zero"), &LoadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("not a regular file"), "{e}");
    std::fs::write(
        dir.join("top.mtlx"),
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <xi:include href=\"big.mtlx\" />\n</materialx>\n",
    )
    .unwrap();
    let e = load_file(
        &dir.join("top.mtlx"),
        &LoadOptions {
            max_file_bytes: 200,
            ..Default::default()
        },
    )
    .unwrap_err();
    // The error points at the include's href in top.mtlx, line 3.
    let msg = placed(&e, "top.mtlx");
    assert_eq!(e.diagnostics[0].span.line, 3, "{msg}");
    assert!(msg.contains("big.mtlx is"), "{msg}");
}

#[test]
fn include_depth() {
    let dir = tmp("include");
    let depth = 6;
    for i in 0..depth {
        let body = if i + 1 < depth {
            format!("  <xi:include href=\"f{}.mtlx\" />\n", i + 1)
        } else {
            "  <constant name=\"c\" type=\"float\" />\n".to_string()
        };
        std::fs::write(
            dir.join(format!("f{i}.mtlx")),
            format!("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{body}</materialx>\n"),
        )
        .unwrap();
    }
    let top = dir.join("f0.mtlx");
    assert!(load_file(&top, &LoadOptions::default()).is_ok());
    let opts = LoadOptions {
        max_include_depth: 3,
        ..Default::default()
    };
    let e = load_file(&top, &opts).unwrap_err();
    // f0 includes f1 includes f2, whose include of f3 is one too many.
    let msg = placed(&e, "f2.mtlx");
    assert_eq!(e.diagnostics[0].span.line, 3);
    assert!(
        msg.contains("include depth exceeds the limit of 3"),
        "{msg}"
    );
    assert!(msg.contains("(at xi:include)"), "{msg}");
}

#[test]
fn include_count() {
    // Each file includes the next one twice: 2 + 4 + ... + 2^13 = 16382 reads without a
    // limit on the total.
    let dir = tmp("bomb");
    let depth = 13;
    for i in 0..=depth {
        let body = if i < depth {
            format!(
                "  <xi:include href=\"b{0}.mtlx\" />\n  <xi:include href=\"b{0}.mtlx\" />\n",
                i + 1
            )
        } else {
            "  <constant name=\"c\" type=\"float\" />\n".to_string()
        };
        std::fs::write(
            dir.join(format!("b{i}.mtlx")),
            format!("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{body}</materialx>\n"),
        )
        .unwrap();
    }
    let e = load_file(&dir.join("b0.mtlx"), &LoadOptions::default()).unwrap_err();
    let msg = placed(&e, ".mtlx");
    assert!(msg.contains("more than 4096 includes in one load"), "{msg}");
    assert!(msg.contains("max_includes"), "{msg}");
    let opts = LoadOptions {
        max_includes: 1 << 15,
        ..Default::default()
    };
    assert!(load_file(&dir.join("b0.mtlx"), &opts).is_ok());
}

#[test]
fn node_count() {
    let text = chain_doc(1000);
    assert!(build(&text, &BuildOptions::default()).is_ok());
    let opts = BuildOptions {
        max_nodes: 500,
        ..Default::default()
    };
    let e = build(&text, &opts).unwrap_err();
    let msg = placed(&e, "gen.mtlx");
    assert!(msg.contains("more than 500 nodes"), "{msg}");
    assert!(msg.contains("max_nodes"), "{msg}");
    // It names the node element being built, at its line (the chain's node i is on line
    // i + 5).
    let d = &e.diagnostics[0];
    let i: u32 = d
        .path
        .trim_start_matches('n')
        .parse()
        .unwrap_or_else(|_| panic!("{msg}"));
    assert_eq!(d.span.line, i + 5, "{msg}");
}

#[test]
fn nesting_depth() {
    let text = nested_doc(100);
    assert!(build(&text, &BuildOptions::default()).is_ok());
    let opts = BuildOptions {
        max_nesting: 50,
        ..Default::default()
    };
    let e = build(&text, &opts).unwrap_err();
    let msg = placed(&e, "gen.mtlx");
    assert!(msg.contains("nest deeper than 50"), "{msg}");
    assert!(msg.contains("max_nesting"), "{msg}");
    assert!(!e.diagnostics[0].path.is_empty(), "{msg}");
}

/// A document with one color3 image node per file name, every output named `o<i>`.
fn image_doc(files: &[&str]) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    for (i, f) in files.iter().enumerate() {
        s += &format!(
            "  <image name=\"i{i}\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"{f}\" /><input name=\"default\" type=\"color3\" value=\"0.25, 0.5, 0.75\" /></image>\n  <output name=\"o{i}\" type=\"color3\" nodename=\"i{i}\" />\n"
        );
    }
    s + "</materialx>\n"
}

fn write_png(path: &Path, w: u32, h: u32) {
    image::RgbaImage::from_pixel(w, h, image::Rgba([255, 0, 0, 255]))
        .save(path)
        .unwrap();
}

/// Each output of `doc` evaluated once through `store`.
fn eval_images(doc: &str, n: usize, store: &Arc<TextureStore>) -> Vec<Vec<f32>> {
    eval_images_at(doc, n, store, &ShadingContext::bake(0.5, 0.5))
}

fn eval_images_at(
    doc: &str,
    n: usize,
    store: &Arc<TextureStore>,
    ctx: &ShadingContext,
) -> Vec<Vec<f32>> {
    let doc = Arc::new(load_str(doc, "tex.mtlx", &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let paths: Vec<String> = (0..n).map(|i| format!("o{i}")).collect();
    let paths: Vec<&str> = paths.iter().map(String::as_str).collect();
    let opts = CompileOptions {
        textures: Some(store.clone()),
        ..Default::default()
    };
    mxjit::compile(&doc, &lib, &paths, &opts)
        .unwrap()
        .iter()
        .map(|cm| {
            let mut out = vec![0f32; cm.lanes()];
            cm.eval_into(ctx, &mut out);
            out
        })
        .collect()
}

const RED: [f32; 3] = [1.0, 0.0, 0.0];
const DEFAULT: [f32; 3] = [0.25, 0.5, 0.75];

#[test]
fn texture_dimensions() {
    let dir = tmp("dims");
    write_png(&dir.join("wide.png"), 64, 8);
    let doc = image_doc(&["wide.png"]);
    let store = |limits| {
        TextureStore::new(StoreOptions {
            search_paths: vec![dir.clone()],
            limits,
            ..Default::default()
        })
    };
    let ok = store(Default::default());
    assert_eq!(eval_images(&doc, 1, &ok), vec![RED.to_vec()]);
    assert!(ok.warnings().is_empty());

    for limits in [
        mxjit::texture::Limits {
            max_width: 32,
            ..Default::default()
        },
        mxjit::texture::Limits {
            max_height: 4,
            ..Default::default()
        },
        mxjit::texture::Limits {
            max_texels: 511,
            ..Default::default()
        },
    ] {
        let s = store(limits);
        assert_eq!(
            eval_images(&doc, 1, &s),
            vec![DEFAULT.to_vec()],
            "{limits:?}"
        );
        let w = s.warnings();
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].contains("wide.png") && w[0].contains("64 x 8"),
            "{w:?}"
        );
        assert!(w[0].contains("too large"), "{w:?}");
        assert_eq!(s.stats().bytes, 0);
    }
}

#[test]
fn total_texture_memory() {
    let dir = tmp("memory");
    for f in ["a.png", "b.png", "c.png"] {
        write_png(&dir.join(f), 32, 32);
    }
    let doc = image_doc(&["a.png", "b.png", "c.png"]);
    // Each file holds 32 x 32 x 4 bytes = 4096 at level 0, and its f32 mip levels 16^2 + 8^2
    // + 4^2 + 2^2 + 1^2 = 341 texels of 16 bytes: 9552 bytes reserved.
    let full = 4096 + 341 * 16;
    let store = |max_total_bytes| {
        TextureStore::new(StoreOptions {
            search_paths: vec![dir.clone()],
            max_total_bytes,
            ..Default::default()
        })
    };
    let all = store(StoreOptions::default().max_total_bytes);
    assert_eq!(eval_images(&doc, 3, &all), vec![RED.to_vec(); 3]);
    assert!(all.warnings().is_empty());

    // Room for two and 5000 bytes more: the third passes the check before decoding (its
    // 1024 texels could fit at one byte each) and is refused once its size is known.
    let two = store(2 * full as u64 + 5000);
    // A footprint of half the texture: the lookups build the mip levels.
    let mut wide = ShadingContext::bake(0.5, 0.5);
    wide.footprint = [0.5, 0.0, 0.0, 0.5];
    assert_eq!(
        eval_images_at(&doc, 3, &two, &wide),
        vec![RED.to_vec(), RED.to_vec(), DEFAULT.to_vec()]
    );
    let w = two.warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("c.png"), "{w:?}");
    assert!(w[0].contains("texture memory limit"), "{w:?}");
    assert!(w[0].contains("max_total_bytes"), "{w:?}");
    assert!(w[0].contains(&format!("needs {full} bytes")), "{w:?}");
    assert_eq!(two.stats().decoded, 2);
    // The mip chains were built, and the store holds exactly what it reserved.
    assert_eq!(two.stats().bytes, 2 * full as u64);

    // Refused before decoding when the texels cannot fit at all.
    let tiny = store(1000);
    assert_eq!(eval_images(&doc, 1, &tiny), vec![DEFAULT.to_vec()]);
    let w = tiny.warnings();
    assert!(
        w.len() == 1 && w[0].contains("a.png") && w[0].contains("1024 texels do not fit"),
        "{w:?}"
    );
    assert_eq!(tiny.stats().bytes, 0);
}

/// 100,000 chained nodes: built, compiled, evaluated by the JIT and both interpreters,
/// with a 256 KiB stack.
#[test]
fn chain_of_100k_nodes_compiles_and_evaluates_on_a_small_stack() {
    let (jit, interp) = small_stack(|| {
        let g = build(&chain_doc(100_000), &BuildOptions::default()).unwrap();
        assert_eq!(g.nodes.len(), 100_003);
        let cm = CompiledMaterial::compile(&g, OptLevel::Speed).unwrap();
        let ctx = ShadingContext::bake(0.5, 0.25);
        let mut out = [0f32];
        cm.eval_into(&ctx, &mut out);
        let mut it = Interp::<f32>::new(&g).unwrap();
        let v = it.eval(&ctx)[0].output_words().unwrap();
        let mut it64 = Interp::<f64>::new(&g).unwrap();
        let v64 = it64.eval(&ctx)[0].output_words().unwrap();
        assert_eq!(v64, [50_000.5]);
        (out[0], v[0])
    });
    // x + 100,000 x with x = 0.5: every partial sum is a multiple of 0.5 below 2^24.
    assert_eq!(jit, 50_000.5);
    assert_eq!(interp.to_bits(), jit.to_bits());
}

/// Nodegraph instances nested 10,000 deep, on a 256 KiB stack.
#[test]
fn nesting_10k_deep_compiles_and_evaluates_on_a_small_stack() {
    let out = small_stack(|| {
        let g = build(&nested_doc(10_000), &BuildOptions::default()).unwrap();
        assert_eq!(g.validate(), Ok(()));
        let cm = CompiledMaterial::compile(&g, OptLevel::Speed).unwrap();
        let mut out = [0f32];
        cm.eval_into(&ShadingContext::bake(0.5, 0.25), &mut out);
        out[0]
    });
    // The innermost add: x + 1.
    assert_eq!(out, 1.5);
}

/// 100,000 nested XML elements: the loader refuses or accepts them without recursing.
#[test]
fn xml_nested_100k_deep_loads_on_a_small_stack() {
    let r = small_stack(|| {
        let n = 100_000;
        let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
        s += &"<nodegraph name=\"g\">".repeat(n);
        s += &"</nodegraph>".repeat(n);
        s += "</materialx>\n";
        match load_str(&s, "deep.mtlx", &LoadOptions::default()) {
            Ok(doc) => {
                let doc = Arc::new(doc);
                let lib = Library::stdlib().for_document(&doc);
                let built =
                    lib.and_then(|lib| ir::build(&lib, &doc, &Request::All, &Default::default()));
                built.map(|_| ()).map_err(|e| e.to_string())
            }
            Err(e) => Err(e.to_string()),
        }
    });
    if let Err(msg) = r {
        assert!(msg.starts_with("deep.mtlx:"), "{msg}");
    }
}

/// A graph of more nodes than one function takes (the JIT compiles it as parts, values
/// crossing parts through a buffer): a boolean, an integer, a vector3 and a float defined
/// first and used only by the outputs, after a 6000-node chain. Scalar and batch results
/// equal the f32 interpreter's bits at 17 points (a partial batch at the end).
#[test]
fn a_graph_compiled_in_parts_gives_the_interpreter_bits() {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    s.push_str("  <texcoord name=\"tc\" type=\"vector2\" />\n");
    for (n, i) in [("x", 0), ("y", 1)] {
        s.push_str(&format!("  <extract name=\"{n}\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /><input name=\"index\" type=\"integer\" value=\"{i}\" /></extract>\n"));
    }
    s.push_str("  <ifgreater name=\"b\" type=\"boolean\" nodedef=\"ND_ifgreater_boolean\"><input name=\"value1\" type=\"float\" nodename=\"x\" /><input name=\"value2\" type=\"float\" nodename=\"y\" /></ifgreater>\n");
    s.push_str("  <multiply name=\"m\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"x\" /><input name=\"in2\" type=\"float\" value=\"37.5\" /></multiply>\n");
    s.push_str("  <floor name=\"i\" type=\"integer\" nodedef=\"ND_floor_integer\"><input name=\"in\" type=\"float\" nodename=\"m\" /></floor>\n");
    s.push_str("  <combine3 name=\"v\" type=\"vector3\"><input name=\"in1\" type=\"float\" nodename=\"x\" /><input name=\"in2\" type=\"float\" nodename=\"y\" /><input name=\"in3\" type=\"float\" nodename=\"m\" /></combine3>\n");
    let n = 6000;
    for k in 0..n {
        let prev = if k == 0 {
            "m".to_string()
        } else {
            format!("c{}", k - 1)
        };
        let (cat, other) = [("add", "x"), ("multiply", "y"), ("subtract", "m")][k % 3];
        s.push_str(&format!("  <{cat} name=\"c{k}\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"{prev}\" /><input name=\"in2\" type=\"float\" nodename=\"{other}\" /></{cat}>\n"));
    }
    s.push_str(&format!(
        "  <output name=\"f\" type=\"float\" nodename=\"c{}\" />\n",
        n - 1
    ));
    s.push_str("  <add name=\"ii\" type=\"integer\" nodedef=\"ND_add_integer\"><input name=\"in1\" type=\"integer\" nodename=\"i\" /><input name=\"in2\" type=\"integer\" nodename=\"i\" /></add>\n");
    s.push_str("  <output name=\"oi\" type=\"integer\" nodename=\"ii\" />\n");
    s.push_str("  <output name=\"ob\" type=\"boolean\" nodename=\"b\" />\n");
    s.push_str("  <output name=\"ov\" type=\"vector3\" nodename=\"v\" />\n");
    s.push_str("</materialx>\n");
    let doc = Arc::new(load_str(&s, "gen.mtlx", &LoadOptions::default()).unwrap());
    let lib = Library::stdlib().for_document(&doc).unwrap();
    let g = ir::build(&lib, &doc, &Request::All, &BuildOptions::default()).unwrap();
    assert!(g.nodes.len() > 6000, "{}", g.nodes.len());
    assert_eq!(g.outputs.len(), 4);
    let cm = CompiledMaterial::compile(&g, OptLevel::Speed).unwrap();
    let lanes = cm.lanes();
    let ctxs: Vec<ShadingContext> = (0..17)
        .map(|k| ShadingContext::bake(0.03 + 0.057 * k as f32, 0.91 - 0.05 * k as f32))
        .collect();
    let mut batch = vec![0f32; 17 * lanes];
    cm.eval_batch(&ctxs, &mut batch);
    let mut it = Interp::<f32>::new(&g).unwrap();
    for (k, ctx) in ctxs.iter().enumerate() {
        let mut one = vec![0f32; lanes];
        cm.eval_into(ctx, &mut one);
        let want: Vec<u32> = it
            .eval(ctx)
            .iter()
            .flat_map(|v| v.output_words().unwrap())
            .map(f32::to_bits)
            .collect();
        let got: Vec<u32> = one.iter().map(|x| x.to_bits()).collect();
        let got4: Vec<u32> = batch[k * lanes..][..lanes]
            .iter()
            .map(|x| x.to_bits())
            .collect();
        assert_eq!(got, want, "point {k}: scalar");
        assert_eq!(got4, want, "point {k}: batch");
    }
}
