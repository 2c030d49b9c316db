//! The numerical stability suite (tests/stability/cases.tsv, src/stability.rs): every case
//! marked stable passes in both engines; every case marked unstable (a known failure, listed
//! in docs/semantics.md) still fails, so that a fix has to update the table.

use mxjit::library::Library;
use mxjit::stability;

#[test]
fn the_stability_suite_holds() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/stability/cases.tsv");
    let text = std::fs::read_to_string(path).unwrap();
    let cases = stability::parse(&text, path).unwrap();
    let out = stability::run(&cases, &Library::stdlib());
    print!("{}", stability::table(&out));
    let mut wrong = vec![];
    for o in &out {
        if let Some(e) = &o.failure {
            wrong.push(format!("{}: could not run: {e}", o.case.name));
        } else if o.pass == o.case.unstable {
            wrong.push(format!(
                "{}: {} (line {})",
                o.case.name,
                if o.pass {
                    "marked unstable but passes: mark it stable"
                } else {
                    "fails"
                },
                o.case.line
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn the_table_parser_names_the_line_and_column() {
    let e = stability::parse("# c\nx\tstiff\tND_exp_float\tin=1\tf64\n", "t.tsv").unwrap_err();
    assert!(e.starts_with("t.tsv:2:1:"), "{e}");
    let e = stability::parse("x\thard\tND_exp_float\tin=1\tf64\tabs:1\n", "t.tsv").unwrap_err();
    assert!(e.starts_with("t.tsv:1:3:") && e.contains("hard"), "{e}");
    let e = stability::parse("x\tstiff\tND_exp_float\tin=1\tf64\tnear\n", "t.tsv").unwrap_err();
    assert!(e.contains("tol") && e.starts_with("t.tsv:1:"), "{e}");
}
