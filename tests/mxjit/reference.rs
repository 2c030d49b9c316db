//! Agreement with the MaterialX reference on ../shared: nodedef choices for every node
//! instance of the test suite, and `check` of every test-suite document. Skipped with a
//! message when ../shared is absent.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mxjit::front::{load_file, LoadOptions};
use mxjit::library::Library;

fn shared() -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared");
    if p.join("reference/nodedef-choices.tsv").is_file() {
        Some(p)
    } else {
        eprintln!("skipped: ../shared not present");
        None
    }
}

fn library(shared: &Path, opts: &LoadOptions) -> Library {
    let mut lib = Library::stdlib();
    lib.add_folder(&shared.join("reference/pbr"), opts).unwrap();
    lib
}

#[test]
fn nodedef_choices_match_the_reference() {
    let Some(shared) = shared() else { return };
    let opts = LoadOptions::default();
    let base = library(&shared, &opts);
    let tsv = std::fs::read_to_string(shared.join("reference/nodedef-choices.tsv")).unwrap();
    let mut expected: Vec<Vec<String>> = tsv
        .lines()
        .filter(|l| !l.is_empty())
        .map(|l| l.split('\t').map(String::from).collect())
        .collect();
    expected.sort();
    let mut docs: Vec<&str> = expected.iter().map(|r| r[0].as_str()).collect();
    docs.dedup();
    let mut got: Vec<Vec<String>> = vec![];
    for d in docs {
        let doc = Arc::new(load_file(&shared.join("testsuite").join(d), &opts).unwrap());
        let lib = base.for_document(&doc).unwrap();
        for (path, cat, ty, nd) in mxjit::resolve::resolve_table(&lib, &doc) {
            got.push(vec![
                d.to_string(),
                path,
                cat,
                ty,
                nd.unwrap_or_else(|| "-".into()),
            ]);
        }
    }
    got.sort();
    let missing: Vec<_> = expected.iter().filter(|r| !got.contains(r)).collect();
    let extra: Vec<_> = got.iter().filter(|r| !expected.contains(r)).collect();
    println!(
        "rows compared: {}, mismatches: {} missing, {} extra",
        expected.len(),
        missing.len(),
        extra.len()
    );
    assert!(
        missing.is_empty() && extra.is_empty(),
        "missing: {missing:#?}\nextra: {extra:#?}"
    );
    assert_eq!(expected.len(), 910);
}

#[test]
fn every_testsuite_document_checks() {
    let Some(shared) = shared() else { return };
    let opts = LoadOptions::default();
    let base = library(&shared, &opts);
    let stdlib_only = Library::stdlib();
    let files = mxjit::front::mtlx_files(&shared.join("testsuite/stdlib")).unwrap();
    let (mut ok_plain, mut ok_pbr, mut rejected) = (0, 0, 0);
    let mut failures = vec![];
    for f in &files {
        let name = f.to_string_lossy();
        let is_struct = name.contains("/structs/");
        match mxjit::check(f, &stdlib_only, &opts) {
            Ok(_) => {
                ok_plain += 1;
                continue;
            }
            Err(_) if !is_struct => {}
            Err(e) => {
                // The reference rejects struct types too; the error must name them.
                let msg = e.to_string();
                if msg.contains("struct type") && msg.contains(".mtlx:") {
                    rejected += 1;
                } else {
                    failures.push(format!("{name}: unclear error: {msg}"));
                }
                continue;
            }
        }
        match mxjit::check(f, &base, &opts) {
            Ok(_) => ok_pbr += 1,
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    println!(
        "{} documents: {ok_plain} pass with stdlib alone, {ok_pbr} more with --library pbr, {rejected} rejected (structs)",
        files.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(rejected, 2);
    assert_eq!(ok_plain + ok_pbr + rejected, files.len());
}
