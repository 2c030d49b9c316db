//! The command line: `library`, `check`, `resolve`, `ir`, and include search paths.

use std::path::Path;
use std::process::Command;

fn mxjit(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_mxjit"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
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
fn library_lists_703_nodedefs() {
    let (ok, out, _) = mxjit(&["library"]);
    assert!(ok);
    assert_eq!(out.lines().count(), 703);
    assert!(out
        .lines()
        .any(|l| l == "ND_add_color3FA\tadd\tcolor3\tin1:color3=0,0,0 in2:float=0"));
    assert!(out
        .lines()
        .any(|l| l.starts_with("ND_image_color3\timage\tcolor3\tfile:filename= ")));
    assert!(out.contains("texcoord:vector2=@UV0"));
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
    let lib = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/include/lib");
    let out = Command::new(env!("CARGO_BIN_EXE_mxjit"))
        .args(["check", doc])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("MATERIALX_SEARCH_PATH", lib)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
