//! The numerical stability suite (tests/stability/cases.tsv, src/stability.rs): every case
//! marked stable passes in both engines; every case marked unstable (a known failure, listed
//! in docs/semantics.md) still fails, so that a fix has to update the table. The
//! special-value sweep (src/stability/sweep.rs) covers every nodedef and breaks none of the
//! rules of docs/semantics.md, whose NaN-absorbing table has no stale row.

use mxjit::library::Library;
use mxjit_cli::stability;

#[test]
fn the_stability_suite_holds() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/stability/cases.tsv");
    let text = std::fs::read_to_string(path).unwrap();
    let cases = stability::parse(&text, path).unwrap();
    let out = stability::run(&cases, &Library::stdlib());
    print!("{}", stability::table(&out, None));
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

#[test]
fn the_special_value_sweep_breaks_no_rule() {
    use stability::sweep;
    let lib = Library::stdlib();
    let rows = sweep::absorbing_table(sweep::SEMANTICS_MD).unwrap();
    let sw = sweep::run(&lib, &rows);
    let report = sweep::report(&sw);
    println!("{report}");
    // Every stdlib nodedef (the embedded pbr shader interfaces are opaque: the host's).
    let stdlib = lib
        .nodedefs()
        .iter()
        .filter(|nd| nd.origin == mxjit::library::nodedef::DefOrigin::Builtin)
        .count();
    assert_eq!((sw.nodedefs, stdlib), (703, 703));
    assert!(sw.unbuilt.is_empty(), "{:?}", sw.unbuilt);
    assert!(
        sw.problems.is_empty() && sw.stale_rows.is_empty(),
        "{report}"
    );
    // Rule S5 has something to judge: NaN is absorbed where the table says, and a table
    // without a row would make those points fail.
    assert!(sw.absorbed.len() >= 10, "{:?}", sw.absorbed);
    let row = sw.absorbed.iter().next().unwrap().clone();
    let fewer: Vec<_> = rows.iter().filter(|r| **r != row).cloned().collect();
    let sw2 = sweep::run_only(&lib, &fewer, |nd| nd.node == row.node);
    assert!(
        sw2.problems.iter().any(|p| p.rule == "S5"),
        "without the row {row:?} no point failed"
    );
}

#[test]
fn the_absorbing_table_parser_reads_rows_and_rejects_short_ones() {
    use stability::sweep::{absorbing_table, Absorbing};
    let md = "# x\n## NaN-absorbing inputs\n\ntext\n\n| node | inputs | result | reason |\n|---|---|---|---|\n| `clamp` | `in`, `low` | low | minNum |\n\n## Next\n| a | b | c | d |\n";
    let rows = absorbing_table(md).unwrap();
    assert_eq!(
        rows,
        vec![
            Absorbing {
                node: "clamp".into(),
                input: "in".into()
            },
            Absorbing {
                node: "clamp".into(),
                input: "low".into()
            },
        ]
    );
    let bad = "## NaN-absorbing inputs\n| node | inputs | result | reason |\n|---|---|---|---|\n| clamp | in |\n";
    assert!(absorbing_table(bad).unwrap_err().contains(":4:"));
    assert!(absorbing_table("## Other\n").is_err());
}
