//! The op registry (src/registry.rs): every type variant of every op compiles and lowers as
//! its entry declares, and the tolerance classes are those of tests/probes/tolerances.tsv.

use mxjit::ops::Op;
use mxjit::registry::{self, Lowering, Outcome};

#[test]
fn every_type_variant_lowers_as_declared() {
    let v = registry::variants().unwrap_or_else(|e| panic!("{e}"));
    let line = registry::summary(&v);
    println!("{line}");
    // Every op with a nodedef has a variant, and the outcomes add up.
    let lowered = |o: &Outcome| matches!(o, Outcome::Lowered(_));
    assert!(v.len() > 600, "{line}");
    for x in &v {
        match (&x.outcome, x.op.info().lowering) {
            (Outcome::Lowered(Lowering::Native(a)), Lowering::Native(b)) => assert_eq!(*a, b),
            (Outcome::Lowered(Lowering::Runtime(sym)), Lowering::Runtime(stem)) => {
                assert!(sym.starts_with(&format!("{stem}_")), "{}: {sym}", x.nodedef)
            }
            (Outcome::Expanded, Lowering::Expanded) => {}
            (Outcome::ContextRead, _) => assert!(x.op.info().reads_context, "{}", x.nodedef),
            (o, l) => panic!("{}: {o:?} but declared {l:?}", x.nodedef),
        }
    }
    // The ops whose every variant is a context read or expanded: the geometric and
    // application reads (with their default inputs), blur and bump (tiledimage,
    // latlongimage and triplanarprojection are built-in nodegraphs, not ops' variants).
    let mut never_lowered: Vec<&str> = Op::ALL
        .iter()
        .filter(|op| v.iter().any(|x| x.op == **op))
        .filter(|op| !v.iter().any(|x| x.op == **op && lowered(&x.outcome)))
        .map(|op| op.name())
        .collect();
    never_lowered.sort();
    assert_eq!(
        never_lowered,
        [
            "bitangent",
            "blur",
            "bump",
            "frame",
            "geomcolor",
            "normal",
            "position",
            "tangent",
            "texcoord",
            "time"
        ],
        "{line}"
    );
    assert!(line.ends_with("0 host kernels"));
}

#[test]
fn every_tolerance_class_has_a_row() {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/probes/tolerances.tsv"),
    )
    .unwrap();
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| l.split('\t').next().unwrap())
        .collect();
    for op in Op::ALL {
        let c = op.info().tolerance.name();
        assert!(rows.contains(&c), "{}: class {c} has no row", op.name());
    }
}

#[test]
fn the_table_is_indexed_by_declaration_order() {
    // `Op::info` reads a table indexed by the discriminant, built from `Op::ALL`.
    for (i, op) in Op::ALL.iter().enumerate() {
        assert_eq!(*op as usize, i, "{}", op.name());
    }
    assert_eq!(Op::Image.info().files, &[(0, Some(1))]);
    assert!(Op::Sin.info().approximated && !Op::Add.info().approximated);
    assert!(Op::Position.info().reads_context);
    assert_eq!(Op::Blur.info().lowering, Lowering::Expanded);
}
