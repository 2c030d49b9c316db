//! The command line: `library`, `check`, `resolve`, `ir`, `bake`, and include search paths.

use std::path::Path;
use std::process::Command;

fn mxjit(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_mxjit"))
        .args(args)
        .current_dir(crate::ROOT)
        .env_remove("MATERIALX_SEARCH_PATH")
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn library_lists_the_703_stdlib_nodedefs_the_20_cmlib_and_the_5_pbr_shader_interfaces() {
    let (ok, out, _) = mxjit(&["library"]);
    assert!(ok);
    assert_eq!(out.lines().count(), 703 + 20 + 5);
    assert!(out.lines().any(|l| l
        == "ND_srgb_texture_to_lin_rec709_color4\tsrgb_texture_to_lin_rec709\tcolor4\tin:color4=0,0,0,1"));
    assert!(out.lines().any(
        |l| l.starts_with("ND_standard_surface_surfaceshader	standard_surface	surfaceshader	")
    ));
    assert!(out
        .lines()
        .any(|l| l == "ND_add_color3FA\tadd\tcolor3\tin1:color3=0,0,0 in2:float=0"));
    assert!(out
        .lines()
        .any(|l| l.starts_with("ND_image_color3\timage\tcolor3\tfile:filename= ")));
    assert!(out.contains("texcoord:vector2=@UV0"));
}

#[test]
fn library_lowering_prints_every_variant_and_the_summary() {
    let (ok, out, err) = mxjit(&["library", "--lowering"]);
    assert!(ok, "{err}");
    let last = out.lines().last().unwrap();
    let variants = out.lines().count() - 1;
    assert_eq!(
        last,
        mxjit::registry::summary(&mxjit::registry::variants().unwrap())
    );
    assert!(last.starts_with(&format!(
        "{} ops, {variants} type variants: ",
        mxjit::ops::Op::ALL.len()
    )));
    assert!(last.ends_with(", 0 host kernels"), "{last}");
    assert!(out.lines().any(|l| l == "ND_add_float\tadd\tnative (Math)"));
    assert!(out
        .lines()
        .any(|l| l == "ND_noise2d_float\tnoise2d\truntime mxr_noise2d_float_f32"));
    assert!(out
        .lines()
        .any(|l| l == "ND_image_color3\timage\tnative (Texture)"));
}

#[test]
fn check_prints_a_summary_or_diagnostics() {
    let (ok, out, _) = mxjit(&["check", "tests/in/material.mtlx", "tests/in/fold.mtlx"]);
    assert!(ok);
    assert!(
        out.contains(
            "tests/in/material.mtlx: 1 outputs, 7 nodes in the document, 15 nodes in the IR"
        ),
        "{out}"
    );
    assert!(
        out.contains("tests/in/fold.mtlx: 2 outputs, 6 nodes in the document, 2 nodes in the IR"),
        "{out}"
    );
    let (ok, _, err) = mxjit(&["check", "tests/bad/dangling_nodename.mtlx"]);
    assert!(!ok);
    assert!(err.contains("tests/bad/dangling_nodename.mtlx:"), "{err}");
    assert!(err.contains("does not exist"), "{err}");
}

#[test]
fn resolve_prints_the_choice_table() {
    let (ok, out, _) = mxjit(&["resolve", "tests/in/flatten.mtlx"]);
    assert!(ok);
    let lines: Vec<&str> = out.lines().collect();
    assert!(
        lines.contains(&"NG_bias_float/m\tmultiply\tfloat\tND_multiply_float"),
        "{out}"
    );
    assert!(lines.contains(&"b2\tbias\tfloat\tND_bias_float"), "{out}");
}

#[test]
fn ir_prints_selected_outputs() {
    let (ok, out, _) = mxjit(&["ir", "tests/in/fold.mtlx", "--output", "g/picked"]);
    assert!(ok);
    assert_eq!(
        out,
        "%0 = const float \"2\"  ; g/two\noutput g/picked: float = %0\n"
    );
    let (ok, out, _) = mxjit(&[
        "ir",
        "tests/in/params.mtlx",
        "--output",
        "out",
        "--param",
        "gain/in2",
    ]);
    assert!(ok);
    assert!(out.starts_with("param 0 gain/in2: float = 0.5\n"), "{out}");
}

#[test]
fn includes_use_the_search_paths() {
    let doc = "tests/data/include/main.mtlx";
    // Without a search path the second include is missing.
    let (ok, _, err) = mxjit(&["check", doc]);
    assert!(!ok);
    assert!(
        err.contains("included file 'searched.mtlx' not found"),
        "{err}"
    );
    let (ok, out, err) = mxjit(&["ir", doc, "--path", "tests/data/include/lib"]);
    assert!(ok, "{err}");
    // 0.25 * 2 * 3, folded; the included graph's fileprefix applies to its filename.
    assert!(out.contains("const float \"1.5\""), "{out}");
    assert!(
        out.contains("const filename \"sub/textures/wood.png\""),
        "{out}"
    );
    // The same through MATERIALX_SEARCH_PATH.
    let lib = Path::new(crate::ROOT).join("tests/data/include/lib");
    let out = Command::new(env!("CARGO_BIN_EXE_mxjit"))
        .args(["check", doc])
        .current_dir(crate::ROOT)
        .env("MATERIALX_SEARCH_PATH", lib)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Reads an EXR's channels (name, samples), sorted by name.
fn read_channels(path: &Path) -> Vec<(String, Vec<f32>)> {
    use exr::prelude::*;
    let img = read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .from_file(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    img.layer_data
        .channel_data
        .list
        .iter()
        .map(|c| {
            let v = c.sample_data.values_as_f32().collect();
            (c.name.to_string(), v)
        })
        .collect()
}

/// Reads a bake's EXR as RGBA rows.
fn read_rgba(path: &Path) -> (usize, usize, Vec<[f32; 4]>) {
    use exr::prelude::*;
    let img = read_first_rgba_layer_from_file(
        path,
        |res, _| {
            (
                res.width(),
                res.height(),
                vec![[0.0f32; 4]; res.width() * res.height()],
            )
        },
        |(w, _, px): &mut (usize, usize, Vec<[f32; 4]>),
         pos,
         (r, g, b, a): (f32, f32, f32, f32)| {
            px[pos.y() * *w + pos.x()] = [r, g, b, a];
        },
    )
    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    img.layer_data.channel_data.pixels
}

#[test]
fn bake_writes_the_oracle_layout_with_the_bake_convention() {
    let dir = std::env::temp_dir().join(format!("mxjit-cli-bake-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let doc = dir.join("b.mtlx");
    std::fs::write(
        &doc,
        r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="ng">
    <texcoord name="tc" type="vector2" />
    <output name="uv" type="vector2" nodename="tc" />
    <noise2d name="n" type="float" />
    <output name="noise" type="float" nodename="n" />
  </nodegraph>
  <constant name="m" type="matrix33">
    <input name="value" type="matrix33" value="1, 2, 3, 4, 5, 6, 7, 8, 9" />
  </constant>
  <output name="mat" type="matrix33" nodename="m" />
  <constant name="c" type="color3">
    <input name="value" type="color3" value="0.5, 0.25, 0" />
  </constant>
  <output name="col" type="color3" nodename="c" />
</materialx>
"#,
    )
    .unwrap();
    let mut bakes = vec![];
    for engine in ["jit", "interp", "interp64"] {
        let out = dir.join(engine);
        let (ok, stdout, stderr) = mxjit(&[
            "bake",
            doc.to_str().unwrap(),
            "--size",
            "8x4",
            "--engine",
            engine,
            "--threads",
            "3",
            "--outdir",
            out.to_str().unwrap(),
        ]);
        assert!(ok, "{engine}: {stderr}");
        assert!(stdout.contains("4/4 outputs baked at 8 x 4"), "{stdout}");
        assert!(stdout.contains("Mpx/s, 3 threads)"), "{stdout}");
        let text = std::fs::read_to_string(out.join("index.json")).unwrap();
        let index: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(
            index["ng/uv"],
            serde_json::json!({"type": "vector2", "status": "ok"}),
            "{text}"
        );
        assert_eq!(
            index["mat"],
            serde_json::json!({"type": "matrix33", "status": "ok"}),
            "{text}"
        );
        // A matrix bakes to its 9 values, channels m00 .. m22.
        assert_eq!(
            read_channels(&out.join("mat.exr")),
            (1..=9)
                .map(|k| (
                    format!("m{}{}", (k - 1) / 3, (k - 1) % 3),
                    vec![k as f32; 32]
                ))
                .collect::<Vec<_>>()
        );
        let (w, h, uv) = read_rgba(&out.join("ng__uv.exr"));
        assert_eq!((w, h), (8, 4));
        for row in 0..4 {
            for col in 0..8 {
                let u = (col as f32 + 0.5) / 8.0;
                let v = 1.0 - (row as f32 + 0.5) / 4.0;
                assert_eq!(
                    uv[row * 8 + col],
                    [u, v, 0.0, 1.0],
                    "{engine} ({col}, {row})"
                );
            }
        }
        bakes.push(read_rgba(&out.join("ng__noise.exr")).2);
    }
    // PNG: 8 bits, colors sRGB-encoded, other types as they are.
    let out = dir.join("png");
    let (ok, stdout, stderr) = mxjit(&[
        "bake",
        doc.to_str().unwrap(),
        "--size",
        "4",
        "--format",
        "png",
        "--outdir",
        out.to_str().unwrap(),
    ]);
    assert!(!ok, "a matrix cannot be a PNG: {stdout}");
    assert!(
        stderr.contains("a matrix33 output cannot be written as PNG"),
        "{stderr}"
    );
    let col = image::open(out.join("col.png")).unwrap().to_rgba8();
    // sRGB(0.5) = 0.7354, sRGB(0.25) = 0.5371: 188 and 137 of 255.
    assert_eq!(col.get_pixel(1, 2).0, [188, 137, 0, 255]);
    let uv = image::open(out.join("ng__uv.png")).unwrap().to_rgba8();
    // Texel (0, 0) has uv (0.125, 0.875): linear, 32 and 223 of 255.
    assert_eq!(uv.get_pixel(0, 0).0, [32, 223, 0, 255]);
    // The baseline ISA gives the host ISA's bits; an unknown ISA is an error.
    let out = dir.join("baseline");
    let (ok, _, stderr) = mxjit(&[
        "bake",
        doc.to_str().unwrap(),
        "--size",
        "8x4",
        "--isa",
        "baseline",
        "--outdir",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert_eq!(read_rgba(&out.join("ng__noise.exr")).2, bakes[0]);
    let (ok, _, stderr) = mxjit(&["bake", doc.to_str().unwrap(), "--isa", "avx512"]);
    assert!(
        !ok && stderr.contains("--isa avx512: expected host or baseline"),
        "{stderr}"
    );
    // The JIT and the f32 interpreter agree bit for bit; f64 is close.
    assert_eq!(bakes[0], bakes[1]);
    for (a, b) in bakes[1].iter().zip(&bakes[2]) {
        assert!((a[0] - b[0]).abs() < 1e-5, "{a:?} {b:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `mxjit bake` of every ../shared/testsuite document (at 8 x 8, with the reference's pbr
/// definitions as `--library`, as the reference has them built in) writes the files and
/// index.json keys of ../shared/reference/testsuite-bakes. The one difference allowed: the
/// reference fails on outputs that read vertex colors, a second texture coordinate set or
/// geometric properties (its quad has no such buffers: "Geometry buffer could not be
/// retrieved"), which mxjit bakes with the bake convention's values.
#[test]
fn bake_writes_the_reference_file_set_for_the_testsuite() {
    let root = Path::new(crate::ROOT).join("../shared");
    let (suite, bakes) = (
        root.join("testsuite/stdlib"),
        root.join("reference/testsuite-bakes/stdlib"),
    );
    if !suite.is_dir() || !bakes.is_dir() {
        eprintln!("skipped: ../shared/testsuite or ../shared/reference is absent");
        return;
    }
    let out = std::env::temp_dir().join(format!("mxjit-cli-suite-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let list = |dir: &Path| -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .map(|r| {
                r.filter_map(|e| e.ok()?.file_name().into_string().ok())
                    .collect()
            })
            .unwrap_or_default();
        v.sort();
        v
    };
    let (mut docs, mut files, mut extra_geometry) = (0, 0, 0);
    for family in list(&suite) {
        for name in list(&suite.join(&family))
            .iter()
            .filter(|n| n.ends_with(".mtlx"))
        {
            let stem = name.trim_end_matches(".mtlx");
            let (want_dir, got_dir) =
                (bakes.join(&family).join(stem), out.join(&family).join(stem));
            let (_, _, stderr) = mxjit(&[
                "bake",
                suite.join(&family).join(name).to_str().unwrap(),
                "--size",
                "8",
                "--outdir",
                got_dir.to_str().unwrap(),
                "--path",
                root.join("testsuite").to_str().unwrap(),
                "--library",
                root.join("reference/pbr").to_str().unwrap(),
            ]);
            docs += 1;
            let want_index = std::fs::read_to_string(want_dir.join("index.json")).unwrap();
            let got_index = std::fs::read_to_string(got_dir.join("index.json"))
                .unwrap_or_else(|_| panic!("{family}/{name}: no index.json: {stderr}"));
            let keys = |index: &str| -> Vec<String> {
                let v: serde_json::Value = serde_json::from_str(index).unwrap();
                let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
                k.sort();
                k
            };
            assert_eq!(
                keys(&got_index),
                keys(&want_index),
                "{family}/{name}: outputs"
            );
            let (want, got) = (list(&want_dir), list(&got_dir));
            for f in &got {
                if !want.contains(f) {
                    // Allowed only where the reference failed for want of geometry buffers.
                    let key = f.trim_end_matches(".exr").replace("__", "/");
                    let at = want_index.find(&format!("\"{key}\"")).unwrap();
                    let entry = &want_index[at..want_index[at..].find('}').unwrap() + at];
                    assert!(
                        entry.contains("Geometry buffer could not be retrieved"),
                        "{family}/{name}: mxjit wrote {f}, the reference did not: {entry}"
                    );
                    extra_geometry += 1;
                }
            }
            for f in &want {
                assert!(got.contains(f), "{family}/{name}: missing {f}: {stderr}");
            }
            files += want.len();
        }
    }
    eprintln!(
        "bake_testsuite: {docs} documents; all {files} files of the reference's bakes written \
         (images and index.json, the same output keys), and {extra_geometry} images more where \
         the reference has no geometry buffers"
    );
    let reference_docs: usize = list(&bakes)
        .iter()
        .map(|f| list(&bakes.join(f)).len())
        .sum();
    assert_eq!(docs, reference_docs, "every document the reference baked");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn diff_reports_per_output_and_fails_past_the_tolerance() {
    let dir = std::env::temp_dir().join(format!("mxjit-cli-diff-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let doc = |name: &str, body: &str| {
        let p = dir.join(name);
        std::fs::write(
            &p,
            format!(
                "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n{body}\n</materialx>\n"
            ),
        )
        .unwrap();
        p.to_str().unwrap().to_string()
    };
    let good = doc(
        "good.mtlx",
        r#"<noise3d name="n" type="float" />
  <output name="noise" type="float" nodename="n" />
  <texcoord name="tc" type="vector2" />
  <output name="uv" type="vector2" nodename="tc" />"#,
    );
    let (ok, out, err) = mxjit(&["diff", &good, "--points", "64"]);
    assert!(ok, "{out}{err}");
    assert!(out.contains("2 outputs: 2 pass, 0 fail"), "{out}");
    assert!(out.lines().any(|l| l.starts_with("noise ")), "{out}");
    // (u + 1e8) - 1e8 cancels in f32: far from the f64 interpreter.
    let bad = doc(
        "bad.mtlx",
        r#"<texcoord name="tc" type="vector2" />
  <extract name="u" type="float"><input name="in" type="vector2" nodename="tc" /></extract>
  <add name="a" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="1e8" /></add>
  <subtract name="s" type="float"><input name="in1" type="float" nodename="a" /><input name="in2" type="float" value="1e8" /></subtract>
  <output name="cancel" type="float" nodename="s" />"#,
    );
    let (ok, out, _) = mxjit(&["diff", &bad, "--points", "64", "--json"]);
    assert!(!ok, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["summary"]["fail"], 1, "{out}");
    assert_eq!(v["outputs"][0]["pass32"], true, "{out}");
    assert_eq!(v["outputs"][0]["pass64"], false, "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}
