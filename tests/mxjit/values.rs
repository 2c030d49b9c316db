//! Value strings read as MaterialX 1.39.5 reads them: every row of tests/data/values.tsv
//! (measured with MaterialX's own reader by scripts/make_value_table.py) through
//! `Value::parse_noting`, and the XML layer's white-space normalization.

use mxjit::types::{Type, Value};

/// Undoes the table's escapes (`\\`, `\t`, `\n`, `\r`, `\v`, `\f`).
fn unescape(s: &str) -> String {
    let mut out = String::new();
    let mut it = s.chars();
    while let Some(c) = it.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        out.push(match it.next() {
            Some('t') => '\t',
            Some('n') => '\n',
            Some('r') => '\r',
            Some('v') => '\u{b}',
            Some('f') => '\u{c}',
            Some('\\') => '\\',
            other => panic!("bad escape \\{other:?} in {s:?}"),
        });
    }
    out
}

/// The value's components as the table writes them (floats compared by bits).
fn components(v: &Value) -> Vec<String> {
    let float = |x: &f32| format!("{:#010x}", x.to_bits());
    match v {
        Value::Boolean(b) => vec![b.to_string()],
        Value::Integer(i) => vec![i.to_string()],
        Value::Floats(_, l) | Value::FloatArray(_, l) => l.iter().map(float).collect(),
        Value::IntegerArray(l) => l.iter().map(|i| i.to_string()).collect(),
        Value::Str(_, s) => vec![s.clone()],
        Value::StringArray(_, l) => vec![l.join(",")],
    }
}

fn expected(ty: &Type, result: &str) -> Vec<String> {
    if ty.is_string() || matches!(ty, Type::StringArray) {
        return vec![unescape(result)];
    }
    if result.is_empty() {
        return vec![];
    }
    result
        .split(',')
        .map(|c| match ty {
            Type::Boolean | Type::Integer | Type::IntegerArray => c.to_string(),
            _ => {
                let x: f32 = c.parse().unwrap_or_else(|_| panic!("bad float {c:?}"));
                format!("{:#010x}", x.to_bits())
            }
        })
        .collect()
}

#[test]
fn every_table_row_reads_as_materialx_reads_it() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/values.tsv");
    let table = std::fs::read_to_string(path).expect("tests/data/values.tsv");
    let mut rows = 0;
    let mut failures = vec![];
    let mut warned = 0;
    for line in table.lines().skip(1) {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 4, "bad row {line:?}");
        let ty = Type::from_name(f[0]);
        let text = unescape(f[1]);
        let got = Value::parse_noting(&ty, &text, Default::default());
        rows += 1;
        let ok = match (f[2], &got) {
            ("reject", Err(_)) => true,
            ("reject", Ok(_)) | (_, Err(_)) => false,
            (result, Ok((v, ignored))) => {
                warned += usize::from(!ignored.is_empty());
                v.ty() == ty
                    && components(v) == expected(&ty, result)
                    && (f[3] == "yes") != ignored.is_empty()
            }
        };
        if !ok {
            failures.push(format!(
                "{} {:?}: want {} (warning {}), got {got:?}",
                f[0], text, f[2], f[3]
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {rows} rows differ:\n{}",
        failures.len(),
        failures.join("\n")
    );
    // The table covers every kind of case.
    assert!(
        rows >= 500 && warned >= 50,
        "{rows} rows, {warned} with warnings"
    );
}

#[test]
fn rejections_and_warnings_say_what_was_read() {
    let (v, ignored) = Value::parse_noting(
        &Type::Matrix44,
        "1,0,0,0, 0,0.5.0,0,0, 0,0,1,0, 0,0,0,1",
        Default::default(),
    )
    .unwrap();
    assert_eq!(v.floats().unwrap()[5], 0.5);
    assert_eq!(
        ignored.iter().map(|i| i.to_string()).collect::<Vec<_>>(),
        ["component '0.5.0' is read as 0.5 (MaterialX ignores the trailing '.0')"]
    );
    let e = Value::parse(&Type::Float, "1e39").unwrap_err().to_string();
    assert_eq!(
        e,
        "'1e39' is not a valid float value: component '1e39' is not a number in the float range"
    );
    let e = Value::parse(&Type::Integer, "2147483648")
        .unwrap_err()
        .to_string();
    assert!(e.contains("an integer in the 32-bit range"), "{e}");
    let e = Value::parse(&Type::Color3, "nan, 0, 0")
        .unwrap_err()
        .to_string();
    assert!(e.contains("component 'nan' is not a number"), "{e}");
}

/// A raw tab or line break inside an attribute is a space (XML attribute normalization, as
/// MaterialX's pugixml reads it), so it separates components; a character reference keeps
/// its tab, which is not a separator.
#[test]
fn raw_white_space_in_attributes_is_a_space() {
    let doc = |value: &str| {
        format!(
            "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <constant name=\"c\" type=\"color3\">\n    <input name=\"value\" type=\"color3\" value=\"{value}\" />\n  </constant>\n  <output name=\"out\" type=\"color3\" nodename=\"c\" />\n</materialx>\n"
        )
    };
    let value_of = |text: &str| {
        let d = mxjit::front::load_str(text, "ws.mtlx", &Default::default()).unwrap();
        let c = d.child(mxjit::document::Document::ROOT, "c").unwrap();
        let i = d.child(c, "value").unwrap();
        d.get(i).attr("value").unwrap().to_string()
    };
    assert_eq!(value_of(&doc("0.25\t0.5\r\n0.75")), "0.25 0.5 0.75");
    assert_eq!(value_of(&doc("0.25&#9;0.5&#9;0.75")), "0.25\t0.5\t0.75");
    assert!(Value::parse(&Type::Color3, "0.25 0.5 0.75").is_ok());
    assert!(Value::parse(&Type::Color3, "0.25\t0.5\t0.75").is_err());
}

/// A value whose trailing characters MaterialX ignores builds with MaterialX's value and a
/// warning at the value's file:line:col that names the element, once per place, even when
/// a nodegraph definition holding it is instantiated several times.
#[test]
fn trailing_characters_give_one_warning_at_the_element() {
    use mxjit::diag::Severity;
    let text = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodedef name="ND_twice_float" node="twice">
    <input name="in" type="float" value="0" />
    <output name="out" type="float" />
  </nodedef>
  <nodegraph name="NG_twice_float" nodedef="ND_twice_float">
    <multiply name="m" type="float">
      <input name="in1" type="float" interfacename="in" />
      <input name="in2" type="float" value="2.0.0" />
    </multiply>
    <output name="out" type="float" nodename="m" />
  </nodegraph>
  <twice name="a" type="float"><input name="in" type="float" value="1" /></twice>
  <twice name="b" type="float"><input name="in" type="float" value="3" /></twice>
  <transformmatrix name="t" type="vector3">
    <input name="in" type="vector3" value="1, 1, 1" />
    <input name="mat" type="matrix44" value="1,0,0,0, 0,0.5.0,0,0, 0,0,1,0, 0,0,0,1" />
  </transformmatrix>
  <output name="oa" type="float" nodename="a" />
  <output name="ob" type="float" nodename="b" />
  <output name="ot" type="vector3" nodename="t" />
</materialx>
"#;
    let doc =
        std::sync::Arc::new(mxjit::front::load_str(text, "w.mtlx", &Default::default()).unwrap());
    let lib = mxjit::library::Library::stdlib()
        .for_document(&doc)
        .unwrap();
    let paths = ["oa", "ob", "ot"].map(String::from);
    let built = mxjit::ir::build_each(&lib, &doc, &paths, &Default::default());
    let got: Vec<String> = built.warnings.iter().map(|d| d.to_string()).collect();
    assert_eq!(
        got,
        [
            "w.mtlx:10:38: warning: float value '2.0.0': component '2.0.0' is read as 2.0 (MaterialX ignores the trailing '.0') (at NG_twice_float/m/in2)\n  note: inside the nodegraph instance a",
            "w.mtlx:18:39: warning: matrix44 value '1,0,0,0, 0,0.5.0,0,0, 0,0,1,0, 0,0,0,1': component '0.5.0' is read as 0.5 (MaterialX ignores the trailing '.0') (at t/mat)",
        ]
    );
    assert!(built
        .warnings
        .iter()
        .all(|d| d.severity == Severity::Warning));
    let value = |i: usize| {
        let g = built.graphs[i].as_ref().unwrap();
        mxjit::CompiledMaterial::compile(g, mxjit::OptLevel::Speed)
            .unwrap()
            .eval(&mxjit::ShadingContext::default())
            .remove(0)
            .unwrap()
    };
    assert_eq!(value(0), Value::Floats(Type::Float, vec![2.0]));
    assert_eq!(value(1), Value::Floats(Type::Float, vec![6.0]));
    // Row-vector convention: (1, 1, 1, 1) M, with M[1][1] = 0.5.
    assert_eq!(value(2), Value::Floats(Type::Vector3, vec![1.0, 0.5, 1.0]));
}
