//! A scripted `mxjit repl` session over tests/data/repl/edit.mtlx that uses every command:
//! in process through `Repl::run_line` (each reply checked, and the compile counter: a value
//! edit does not recompile, a topology edit recompiles only the outputs it touches), then
//! the same script piped into the binary.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use mxjit::library::Library;
use mxjit_cli::repl::Repl;

/// A file in this test's own folder (`session`: the two tests run at once and must not
/// write each other's files).
fn tmp(session: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mxjit-repl-{}-{session}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// (command, text the reply must contain, compiles after it). `Err` replies start with
/// `error: `.
fn script(session: &str) -> Vec<(String, &'static str, usize)> {
    let doc = Path::new(crate::ROOT).join("tests/data/repl/edit.mtlx");
    let (png, exr, saved) = (
        tmp(session, "a.png"),
        tmp(session, "b.exr"),
        tmp(session, "saved.mtlx"),
    );
    let s = |c: &str| c.to_string();
    vec![
        (s("help"), "undo the last edit", 0),
        (format!("load {}", doc.display()), "(2 outputs)", 0),
        (s("outputs"), "ng/a\tfloat\nng/b\tcolor3", 0),
        (s("nodes"), "ng/m\tmultiply\tfloat\tND_multiply_float", 0),
        (s("show ng/m"), "in2 float = 0.5", 0),
        // u = 0.25: 0.25 * 0.5 * gain 2.
        (s("eval ng/a 0.25 0.75"), "ng/a float = 0.25", 1),
        (s("eval ng/b"), "ng/b color3 = 0.1, 0.2, 0.3", 2),
        (s("outputs"), "ng/a\tfloat *\nng/b\tcolor3 *", 2),
        (s("time"), "compiles 2", 2),
        // Value edits: parameters updated in place, no compile.
        (
            s("set ng/m.in2 2"),
            "1 compiled outputs updated without recompiling",
            2,
        ),
        (s("eval ng/a 0.25 0.75"), "ng/a float = 1", 2),
        (
            s("set ng.gain 3"),
            "1 compiled outputs updated without recompiling",
            2,
        ),
        (s("eval ng/a 0.25 0.75"), "ng/a float = 1.5", 2),
        (
            s("set ng/c.value 1, 0.5, 0"),
            "updated without recompiling",
            2,
        ),
        (s("eval ng/b"), "ng/b color3 = 1, 0.5, 0", 2),
        (s("eval ng/a at 0.5 0 0"), "ng/a float = 3", 2),
        (s("time"), "compiles 2", 2),
        (s("undo"), "undone: ng/c/value = 0.1, 0.2, 0.3", 2),
        (s("eval ng/b"), "ng/b color3 = 0.1, 0.2, 0.3", 2),
        // Topology edits: only ng/a reaches ng/m.
        (
            s("add ng/k constant float"),
            "added constant ng/k (float)",
            2,
        ),
        (
            s("set ng/k.value 0.125"),
            "ng/k edited; 2 compiled outputs untouched",
            2,
        ),
        (
            s("connect ng/m.in2 ng/k"),
            "1 recompiled (ng/a); 1 compiled outputs untouched",
            3,
        ),
        (s("show ng/m"), "in2 float <- k", 3),
        // u = 0.25: 0.25 * 0.125 * 3.
        (s("eval ng/a 0.25 0.75"), "ng/a float = 0.09375", 3),
        // k's value is now a parameter of ng/a.
        (
            s("set ng/k.value 0.5"),
            "1 compiled outputs updated without recompiling",
            3,
        ),
        (s("eval ng/a 0.25 0.75"), "ng/a float = 0.375", 3),
        (s("time"), "compiles 3", 3),
        (s("ir ng/a"), "param float", 3),
        (s("clif ng/a"), "function", 3),
        (
            format!("bake ng/a 16x8 {}", png.display()),
            "baked ng/a at 16 x 8",
            3,
        ),
        (
            format!("bake ng/b 4 {}", exr.display()),
            "baked ng/b at 4 x 4",
            3,
        ),
        (s("add ng/out3 output float"), "added output ng/out3", 3),
        (s("connect ng/out3 ng/u"), "ng/out3 edited", 3),
        (s("eval ng/out3 0.75 0"), "ng/out3 float = 0.75", 4),
        (s("delete ng/k"), "deleted ng/k, 1 recompiled (ng/a)", 5),
        // in2 lost its connection and has no value: the nodedef default (1).
        (s("eval ng/a 0.25 0.75"), "ng/a float = 0.75", 5),
        (s("undo"), "undone, 1 recompiled (ng/a)", 6),
        (s("eval ng/a 0.25 0.75"), "ng/a float = 0.375", 6),
        (format!("save {}", saved.display()), "saved", 6),
        // Errors print and the session goes on.
        (
            s("set ng/m.in2 abc"),
            "error: 'abc' is not a valid float value",
            6,
        ),
        (s("set ng/m.nope 1"), "error: ng/m has no input 'nope'", 6),
        (s("eval ng/zzz"), "error: ", 6),
        (
            s("connect ng/m.in2 nowhere"),
            "error: no element 'nowhere'",
            6,
        ),
        (
            s("add ng/m multiply float"),
            "error: 'ng/m' exists already",
            6,
        ),
        (
            s("add x notacategory float"),
            "error: no nodedef for category",
            6,
        ),
        (s("frobnicate"), "error: unknown command 'frobnicate'", 6),
        (s("eval ng/a 0.25 0.75"), "ng/a float = 0.375", 6),
    ]
}

#[test]
fn scripted_session_in_process() {
    let mut r = Repl::new(Library::stdlib(), vec![]);
    let script = script("in-process");
    eprintln!("repl session: {} commands", script.len());
    for (cmd, want, compiles) in script {
        let reply = match r.run_line(&cmd) {
            Ok(s) => s,
            Err(e) => format!("error: {e}"),
        };
        assert!(
            reply.contains(want),
            "`{cmd}` replied\n{reply}\nwanted `{want}`"
        );
        assert_eq!(r.compiles(), compiles, "compiles after `{cmd}` ({reply})");
    }
    // The PNG is 16 x 8, ng/a = u * 0.5 * 3 in 8 bits (not a color: no sRGB encoding).
    let png = image::open(tmp("in-process", "a.png")).unwrap().to_rgba8();
    assert_eq!(png.dimensions(), (16, 8));
    let u = (3.0f32 + 0.5) / 16.0;
    assert_eq!(
        png.get_pixel(3, 0).0[0],
        ((u * 0.375 * 4.0).min(1.0) * 255.0).round() as u8
    );
    // The saved document loads and gives the edited values.
    let mut again = Repl::new(Library::stdlib(), vec![]);
    again
        .run_line(&format!(
            "load {}",
            tmp("in-process", "saved.mtlx").display()
        ))
        .unwrap();
    let v = again.run_line("eval ng/a 0.25 0.75").unwrap();
    assert!(v.contains("ng/a float = 0.375"), "{v}");
    assert!(again
        .run_line("eval ng/out3 0.75 0")
        .unwrap()
        .contains("= 0.75"));
}

#[test]
fn scripted_session_through_a_pipe() {
    let lines: Vec<String> = script("pipe").into_iter().map(|(c, _, _)| c).collect();
    let mut child = Command::new(env!("CARGO_BIN_EXE_mxjit"))
        .arg("repl")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        writeln!(stdin, "{}", lines.join("\n")).unwrap();
    }
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    // Every reply, in order.
    let mut at = 0;
    for (cmd, want, _) in script("pipe") {
        let found = stdout[at..]
            .find(want)
            .unwrap_or_else(|| panic!("`{cmd}`: `{want}` not in the rest of\n{}", &stdout[at..]));
        at += found + want.len();
    }
    // The script has failing commands: a piped session then exits with 1.
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("compiles 3"));
}
