//! Interpreter tests of the math family (src/interp/ops/math.rs and linalg.rs): every row
//! of docs/semantics.md in f32 and f64, ordinary values of every op against the
//! reference oracle, and bit-exact checks of the formula orders against the oracle.

use mxjit::interp::eval_str;
use mxjit::types::Value;
use mxjit_runtime::ShadingContext;

/// A document with one nodegraph `g` holding `nodes` and output `out` from node `n`.
fn doc(nodes: &str, ty: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n<nodegraph name=\"g\">\n{nodes}\n\
         <output name=\"out\" type=\"{ty}\" nodename=\"n\"/>\n</nodegraph>\n</materialx>\n"
    )
}

/// One node `n` of category `cat` and type `ty` with value inputs `(name, type, value)`.
/// A node `n` with the given input values. Inputs with a geometric default (normal,
/// tangent, bitangent) take a literal only through a connection (MaterialX ignores literals
/// on them), so their values come from `constant` nodes.
fn node(cat: &str, ty: &str, inputs: &[(&str, &str, &str)]) -> String {
    let mut consts = String::new();
    let mut s = format!("<{cat} name=\"n\" type=\"{ty}\">");
    for (n, t, v) in inputs {
        if matches!(*n, "normal" | "tangent" | "bitangent") {
            consts += &format!("<constant name=\"c_{n}\" type=\"{t}\"><input name=\"value\" type=\"{t}\" value=\"{v}\"/></constant>");
            s += &format!("<input name=\"{n}\" type=\"{t}\" nodename=\"c_{n}\"/>");
        } else {
            s += &format!("<input name=\"{n}\" type=\"{t}\" value=\"{v}\"/>");
        }
    }
    consts + &s + &format!("</{cat}>")
}

fn ctx() -> ShadingContext {
    ShadingContext::bake(0.5, 0.5)
}

/// Evaluates `out` of `text` unfolded in f32 (`wide` false) or f64.
fn eval_at(text: &str, wide: bool, ctx: &ShadingContext) -> Value {
    let r = if wide {
        eval_str::<f64>(text, "g/out", ctx, false)
    } else {
        eval_str::<f32>(text, "g/out", ctx, false)
    };
    match r {
        Ok(Some(v)) => v,
        other => panic!("evaluation failed: {other:?}\n{text}"),
    }
}

/// The value as lanes (integers and booleans as one lane).
fn lanes(v: &Value) -> Vec<f32> {
    match v {
        Value::Floats(_, l) => l.clone(),
        Value::Integer(i) => vec![*i as f32],
        Value::Boolean(b) => vec![*b as u8 as f32],
        other => panic!("not a numeric value: {other:?}"),
    }
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// Checks `text` in both precisions: f32 bit for bit against `want` (NaN equals NaN; +0 and
/// -0 differ), f64 (rounded to f32) within `tol64` relative (0: exactly).
fn check_ctx(text: &str, want: &[f32], tol64: f32, ctx: &ShadingContext) {
    let got = lanes(&eval_at(text, false, ctx));
    assert_eq!(got.len(), want.len(), "{text}");
    for (g, w) in got.iter().zip(want) {
        assert!(same(*g, *w), "f32: got {got:?}, want {want:?}\n{text}");
    }
    let got = lanes(&eval_at(text, true, ctx));
    for (g, w) in got.iter().zip(want) {
        let ok = if tol64 == 0.0 {
            same(*g, *w) || (*g == 0.0 && *w == 0.0)
        } else {
            same(*g, *w) || (g - w).abs() <= tol64 * w.abs().max(1.0)
        };
        assert!(ok, "f64: got {got:?}, want {want:?}\n{text}");
    }
}

/// As [`check`] but +0 equals -0 (for results whose zero signs follow the cofactor
/// expansion).
fn check_val(text: &str, want: &[f32]) {
    for wide in [false, true] {
        let got = lanes(&eval_at(text, wide, &ctx()));
        assert!(
            got.len() == want.len() && got.iter().zip(want).all(|(g, w)| g == w || same(*g, *w)),
            "wide {wide}: got {got:?}, want {want:?}\n{text}"
        );
    }
}

fn check(text: &str, want: &[f32]) {
    check_ctx(text, want, 0.0, &ctx());
}

/// One node with value inputs, checked exactly.
fn check_node(cat: &str, ty: &str, inputs: &[(&str, &str, &str)], want: &[f32]) {
    check(&doc(&node(cat, ty, inputs), ty), want);
}

/// Nodes computing NaN, +inf or -inf at run time (exp overflow in both precisions;
/// nothing is folded with fold=false); the last node is `name`.
fn special(which: &str, name: &str) -> String {
    let exp = |n: &str, x: &str| {
        format!("<exp name=\"{n}\" type=\"float\"><input name=\"in\" type=\"float\" value=\"{x}\"/></exp>")
    };
    match which {
        "inf" => exp(name, "1000"),
        "-inf" => format!(
            "{}<subtract name=\"{name}\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"0\"/>\
             <input name=\"in2\" type=\"float\" nodename=\"{name}_i\"/></subtract>",
            exp(&format!("{name}_i"), "1000")
        ),
        _ => format!(
            "{}{}<subtract name=\"{name}\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"{name}_a\"/>\
             <input name=\"in2\" type=\"float\" nodename=\"{name}_b\"/></subtract>",
            exp(&format!("{name}_a"), "1000"),
            exp(&format!("{name}_b"), "1001")
        ),
    }
}

/// A float node `n` of category `cat` whose input `input` is the special value `which`,
/// with further value inputs.
fn with_special(
    cat: &str,
    ty: &str,
    input: &str,
    which: &str,
    rest: &[(&str, &str, &str)],
) -> String {
    let mut s = special(which, "x");
    s += &format!(
        "<{cat} name=\"n\" type=\"{ty}\"><input name=\"{input}\" type=\"float\" nodename=\"x\"/>"
    );
    for (n, t, v) in rest {
        s += &format!("<input name=\"{n}\" type=\"{t}\" value=\"{v}\"/>");
    }
    s += &format!("</{cat}>");
    doc(&s, ty)
}

const NAN: f32 = f32::NAN;
const PI2: f32 = std::f32::consts::FRAC_PI_2;

// ---------------------------------------------------------------------------------------
// docs/semantics.md rows

#[test]
fn divide_by_zero_is_zero_per_lane() {
    check_node(
        "divide",
        "float",
        &[("in1", "float", "1"), ("in2", "float", "0")],
        &[0.0],
    );
    check_node(
        "divide",
        "float",
        &[("in1", "float", "0"), ("in2", "float", "-0")],
        &[0.0],
    );
    check_node(
        "divide",
        "vector3",
        &[("in1", "vector3", "1,2,3"), ("in2", "vector3", "2,0,-4")],
        &[0.5, 0.0, -0.75],
    );
    check_node(
        "divide",
        "color4",
        &[("in1", "color4", "1,2,3,4"), ("in2", "float", "0")],
        &[0.0; 4],
    );
    check_node(
        "divide",
        "vector2",
        &[("in1", "vector2", "1,2"), ("in2", "float", "0")],
        &[0.0; 2],
    );
}

#[test]
fn divide_matrix_by_singular_gives_in1() {
    check_node(
        "divide",
        "matrix33",
        &[
            ("in1", "matrix33", "1,2,3,4,5,6,7,8,9"),
            ("in2", "matrix33", "1,2,3,2,4,6,1,1,1"),
        ],
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    );
    let m: Vec<f32> = (1..=16).map(|i| i as f32).collect();
    check_node(
        "divide",
        "matrix44",
        &[
            ("in1", "matrix44", "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16"),
            ("in2", "matrix44", "0,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1"),
        ],
        &m,
    );
}

#[test]
fn invertmatrix_singular_is_identity() {
    check_node(
        "invertmatrix",
        "matrix33",
        &[("in", "matrix33", "1,2,3,2,4,6,1,1,1")],
        &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
    );
    let mut id = [0.0f32; 16];
    for i in 0..4 {
        id[i * 5] = 1.0;
    }
    check_node(
        "invertmatrix",
        "matrix44",
        &[("in", "matrix44", "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0")],
        &id,
    );
    check_node(
        "invertmatrix",
        "matrix44",
        &[("in", "matrix44", "1,2,3,4,2,4,6,8,0,1,0,0,0,0,1,0")],
        &id,
    );
}

#[test]
fn modulo_by_zero_is_in1() {
    check_node(
        "modulo",
        "float",
        &[("in1", "float", "5.5"), ("in2", "float", "0")],
        &[5.5],
    );
    check_node(
        "modulo",
        "float",
        &[("in1", "float", "-5.5"), ("in2", "float", "-0")],
        &[-5.5],
    );
    check_node(
        "modulo",
        "vector3",
        &[
            ("in1", "vector3", "5.5,-1.25,3"),
            ("in2", "vector3", "0,0,2"),
        ],
        &[5.5, -1.25, 1.0],
    );
    check_node(
        "modulo",
        "color3",
        &[("in1", "color3", "5.5,-1.25,3"), ("in2", "float", "0")],
        &[5.5, -1.25, 3.0],
    );
}

#[test]
fn modulo_takes_the_sign_of_the_divisor() {
    check_node(
        "modulo",
        "float",
        &[("in1", "float", "5.5"), ("in2", "float", "-2")],
        &[-0.5],
    );
    check_node(
        "modulo",
        "float",
        &[("in1", "float", "-5.5"), ("in2", "float", "2")],
        &[0.5],
    );
}

#[test]
fn modulo_and_fract_of_infinity_are_nan() {
    check(
        &with_special("modulo", "float", "in1", "inf", &[("in2", "float", "1")]),
        &[NAN],
    );
    check(&with_special("fract", "float", "in", "inf", &[]), &[NAN]);
    check(&with_special("fract", "float", "in", "-inf", &[]), &[NAN]);
}

#[test]
fn trianglewave_of_huge_input_is_zero() {
    check_node("trianglewave", "float", &[("in", "float", "1e30")], &[0.0]);
    check_node(
        "trianglewave",
        "float",
        &[("in", "float", "-16777216")],
        &[0.0],
    );
}

#[test]
fn sign_of_nan_and_negative_zero_is_positive_zero() {
    check(&with_special("sign", "float", "in", "nan", &[]), &[0.0]);
    check_node("sign", "float", &[("in", "float", "-0")], &[0.0]);
    check_node(
        "sign",
        "vector3",
        &[("in", "vector3", "-0,0,-7")],
        &[0.0, 0.0, -1.0],
    );
}

#[test]
fn round_halves_to_even() {
    check_node("round", "float", &[("in", "float", "2.5")], &[2.0]);
    check_node("round", "float", &[("in", "float", "-0.5")], &[-0.0]);
    check_node(
        "round",
        "vector4",
        &[("in", "vector4", "0.5,1.5,-2.5,3.5")],
        &[0.0, 2.0, -2.0, 4.0],
    );
    check_node("round", "integer", &[("in", "float", "2.5")], &[2.0]);
    check_node("round", "integer", &[("in", "float", "-3.5")], &[-4.0]);
}

fn int_of(text: &str) -> (i32, i32) {
    let a = eval_at(text, false, &ctx());
    let b = eval_at(text, true, &ctx());
    match (a, b) {
        (Value::Integer(a), Value::Integer(b)) => (a, b),
        other => panic!("{other:?}"),
    }
}

#[test]
fn float_to_integer_nan_is_zero() {
    for cat in ["floor", "ceil", "round"] {
        assert_eq!(
            int_of(&with_special(cat, "integer", "in", "nan", &[])),
            (0, 0),
            "{cat}"
        );
    }
}

#[test]
fn float_to_integer_saturates() {
    for cat in ["floor", "ceil", "round"] {
        let t = with_special(cat, "integer", "in", "inf", &[]);
        assert_eq!(int_of(&t), (i32::MAX, i32::MAX), "{cat}");
        let t = with_special(cat, "integer", "in", "-inf", &[]);
        assert_eq!(int_of(&t), (i32::MIN, i32::MIN), "{cat}");
        let t = doc(&node(cat, "integer", &[("in", "float", "3e9")]), "integer");
        assert_eq!(int_of(&t), (i32::MAX, i32::MAX), "{cat}");
        let t = doc(&node(cat, "integer", &[("in", "float", "-3e9")]), "integer");
        assert_eq!(int_of(&t), (i32::MIN, i32::MIN), "{cat}");
    }
    let t = doc(
        &node("floor", "integer", &[("in", "float", "-2.5")]),
        "integer",
    );
    assert_eq!(int_of(&t), (-3, -3));
}

#[test]
fn integer_add_and_subtract_wrap() {
    let t = doc(
        &node(
            "add",
            "integer",
            &[("in1", "integer", "2147483647"), ("in2", "integer", "1")],
        ),
        "integer",
    );
    assert_eq!(int_of(&t), (i32::MIN, i32::MIN));
    let t = doc(
        &node(
            "subtract",
            "integer",
            &[("in1", "integer", "-2147483648"), ("in2", "integer", "1")],
        ),
        "integer",
    );
    assert_eq!(int_of(&t), (i32::MAX, i32::MAX));
}

#[test]
fn power_zero_exponent_is_one() {
    check_node(
        "power",
        "float",
        &[("in1", "float", "0"), ("in2", "float", "0")],
        &[1.0],
    );
    check_node(
        "power",
        "float",
        &[("in1", "float", "-3"), ("in2", "float", "0")],
        &[1.0],
    );
    check(
        &with_special("power", "float", "in1", "nan", &[("in2", "float", "0")]),
        &[1.0],
    );
    check_node(
        "power",
        "vector2",
        &[("in1", "vector2", "0,5"), ("in2", "float", "0")],
        &[1.0, 1.0],
    );
}

#[test]
fn power_zero_base_is_zero() {
    check_node(
        "power",
        "float",
        &[("in1", "float", "0"), ("in2", "float", "-1")],
        &[0.0],
    );
    check_node(
        "power",
        "float",
        &[("in1", "float", "0"), ("in2", "float", "2.5")],
        &[0.0],
    );
    check_node(
        "power",
        "color3",
        &[("in1", "color3", "0,0,0"), ("in2", "color3", "-2,0.5,3")],
        &[0.0; 3],
    );
}

#[test]
fn power_negative_base() {
    check_node(
        "power",
        "float",
        &[("in1", "float", "-2"), ("in2", "float", "0.5")],
        &[0.0],
    );
    check_node(
        "power",
        "float",
        &[("in1", "float", "-2"), ("in2", "float", "3")],
        &[-8.0],
    );
    check_node(
        "power",
        "float",
        &[("in1", "float", "-2"), ("in2", "float", "-2")],
        &[0.25],
    );
    check_node(
        "power",
        "vector3",
        &[
            ("in1", "vector3", "-2,-2,-8"),
            ("in2", "vector3", "0.5,2,-1"),
        ],
        &[0.0, 4.0, -0.125],
    );
}

#[test]
fn power_overflow_is_infinity() {
    check_node(
        "power",
        "float",
        &[("in1", "float", "10"), ("in2", "float", "50")],
        &[f32::INFINITY],
    );
}

#[test]
fn safepower_zero_base_is_zero() {
    check_node(
        "safepower",
        "float",
        &[("in1", "float", "0"), ("in2", "float", "-1")],
        &[0.0],
    );
    check_node(
        "safepower",
        "float",
        &[("in1", "float", "0"), ("in2", "float", "0")],
        &[0.0],
    );
    check_node(
        "safepower",
        "vector2",
        &[("in1", "vector2", "0,-0"), ("in2", "float", "-3")],
        &[0.0, 0.0],
    );
}

#[test]
fn safepower_negative_base_keeps_the_sign() {
    check_node(
        "safepower",
        "float",
        &[("in1", "float", "-4"), ("in2", "float", "0.5")],
        &[-2.0],
    );
    check_node(
        "safepower",
        "color3",
        &[("in1", "color3", "-8,4,-1"), ("in2", "color3", "1,0.5,3")],
        &[-8.0, 2.0, -1.0],
    );
}

#[test]
fn sqrt_of_negative_is_zero() {
    check_node("sqrt", "float", &[("in", "float", "-1")], &[0.0]);
    check_node(
        "sqrt",
        "vector3",
        &[("in", "vector3", "-4,4,0")],
        &[0.0, 2.0, 0.0],
    );
}

#[test]
fn ln_of_non_positive_is_ln_flt_min() {
    let want = f32::MIN_POSITIVE.ln();
    assert!((want + 87.33654).abs() < 1e-4);
    check_ctx(
        &doc(&node("ln", "float", &[("in", "float", "0")]), "float"),
        &[want],
        1e-6,
        &ctx(),
    );
    check_ctx(
        &doc(&node("ln", "float", &[("in", "float", "-0")]), "float"),
        &[want],
        1e-6,
        &ctx(),
    );
    check_ctx(
        &doc(
            &node("ln", "vector2", &[("in", "vector2", "-1,1")]),
            "vector2",
        ),
        &[want, 0.0],
        1e-6,
        &ctx(),
    );
}

#[test]
fn asin_acos_clamp_their_argument() {
    check_node("asin", "float", &[("in", "float", "2")], &[PI2]);
    check_node("asin", "float", &[("in", "float", "-1.5")], &[-PI2]);
    check_node(
        "acos",
        "vector2",
        &[("in", "vector2", "2,-2")],
        &[0.0, std::f32::consts::PI],
    );
}

#[test]
fn atan2_of_zero_zero_is_zero() {
    check_node(
        "atan2",
        "float",
        &[("iny", "float", "0"), ("inx", "float", "0")],
        &[0.0],
    );
    check_node(
        "atan2",
        "vector3",
        &[("iny", "vector3", "0,-0,0"), ("inx", "vector3", "-0,0,-0")],
        &[0.0; 3],
    );
}

#[test]
fn exp_overflow_is_infinity() {
    check_node("exp", "float", &[("in", "float", "100")], &[f32::INFINITY]);
}

#[test]
fn clamp_low_above_high_gives_high() {
    check_node(
        "clamp",
        "float",
        &[
            ("in", "float", "0.5"),
            ("low", "float", "1"),
            ("high", "float", "0"),
        ],
        &[0.0],
    );
    check_node(
        "clamp",
        "vector3",
        &[
            ("in", "vector3", "-5,0.5,5"),
            ("low", "float", "2"),
            ("high", "float", "1"),
        ],
        &[1.0; 3],
    );
}

#[test]
fn clamp_of_nan_is_low() {
    check(&with_special("clamp", "float", "in", "nan", &[]), &[0.0]);
}

#[test]
fn min_max_with_nan() {
    check(
        &with_special("min", "float", "in1", "nan", &[("in2", "float", "1")]),
        &[1.0],
    );
    check(
        &with_special("max", "float", "in1", "nan", &[("in2", "float", "1")]),
        &[1.0],
    );
    check(
        &with_special("min", "float", "in2", "nan", &[("in1", "float", "1")]),
        &[1.0],
    );
    check(
        &with_special("max", "float", "in2", "nan", &[("in1", "float", "1")]),
        &[1.0],
    );
}

#[test]
fn normalize_zero_is_zero() {
    check_node(
        "normalize",
        "vector2",
        &[("in", "vector2", "0,0")],
        &[0.0; 2],
    );
    check_node(
        "normalize",
        "vector3",
        &[("in", "vector3", "0,-0,0")],
        &[0.0; 3],
    );
    check_node(
        "normalize",
        "vector4",
        &[("in", "vector4", "0,0,0,0")],
        &[0.0; 4],
    );
}

#[test]
fn transformnormal_of_zero_is_zero() {
    check_node(
        "transformnormal",
        "vector3",
        &[("in", "vector3", "0,0,0")],
        &[0.0; 3],
    );
    check_node(
        "transformnormal",
        "vector3",
        &[
            ("in", "vector3", "0,0,0"),
            ("fromspace", "string", "object"),
            ("tospace", "string", "world"),
        ],
        &[0.0; 3],
    );
}

/// A context whose object-to-world matrix is `diag(2, 4, 8)` plus a translation (1, 2, 3).
fn scaled_ctx() -> ShadingContext {
    let mut c = ctx();
    c.object_to_world = [
        2.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 8.0, 0.0, 1.0, 2.0, 3.0, 1.0,
    ];
    c.world_to_object = [
        0.5, 0.0, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0, 0.0, 0.0, 0.125, 0.0, -0.5, -0.5, -0.375, 1.0,
    ];
    c
}

#[test]
fn transforms_without_a_space_pair_pass_through() {
    let c = scaled_ctx();
    for (from, to) in [
        ("", ""),
        ("object", "object"),
        ("world", "world"),
        ("camera", "world"),
        ("world", "screen"),
    ] {
        let io = |cat: &str| {
            doc(
                &node(
                    cat,
                    "vector3",
                    &[
                        ("in", "vector3", "1,2,2"),
                        ("fromspace", "string", from),
                        ("tospace", "string", to),
                    ],
                ),
                "vector3",
            )
        };
        check_ctx(&io("transformpoint"), &[1.0, 2.0, 2.0], 0.0, &c);
        check_ctx(&io("transformvector"), &[1.0, 2.0, 2.0], 0.0, &c);
        // A normal is still normalized: (1, 2, 2) / 3.
        let s = 1.0f32 / 9.0f32.sqrt();
        check_ctx(&io("transformnormal"), &[s, 2.0 * s, 2.0 * s], 0.0, &c);
    }
}

#[test]
fn transforms_use_the_context_matrices() {
    let c = scaled_ctx();
    let t = |cat: &str, from: &str, to: &str| {
        doc(
            &node(
                cat,
                "vector3",
                &[
                    ("in", "vector3", "1,1,1"),
                    ("fromspace", "string", from),
                    ("tospace", "string", to),
                ],
            ),
            "vector3",
        )
    };
    check_ctx(
        &t("transformpoint", "object", "world"),
        &[3.0, 6.0, 11.0],
        0.0,
        &c,
    );
    check_ctx(
        &t("transformpoint", "model", "world"),
        &[3.0, 6.0, 11.0],
        0.0,
        &c,
    );
    check_ctx(
        &t("transformvector", "object", "world"),
        &[2.0, 4.0, 8.0],
        0.0,
        &c,
    );
    check_ctx(
        &t("transformpoint", "world", "object"),
        &[0.0, -0.25, -0.25],
        0.0,
        &c,
    );
    check_ctx(
        &t("transformvector", "world", "model"),
        &[0.5, 0.25, 0.125],
        0.0,
        &c,
    );
    // Normals by the inverse transpose: object -> world scales by (1/2, 1/4, 1/8), then
    // normalizes; world -> object by (2, 4, 8).
    let n = |v: [f32; 3]| {
        let d = v[2] * v[2] + v[1] * v[1] + v[0] * v[0];
        let s = 1.0 / d.sqrt();
        [v[0] * s, v[1] * s, v[2] * s]
    };
    check_ctx(
        &t("transformnormal", "object", "world"),
        &n([0.5, 0.25, 0.125]),
        1e-6,
        &c,
    );
    check_ctx(
        &t("transformnormal", "world", "object"),
        &n([2.0, 4.0, 8.0]),
        1e-6,
        &c,
    );
}

#[test]
fn rotate3d_zero_axis_scales_by_cosine() {
    let c = 60.0f32 * (std::f64::consts::PI / 180.0) as f32;
    let c = c.cos();
    let n = node(
        "rotate3d",
        "vector3",
        &[
            ("in", "vector3", "1,2,3"),
            ("amount", "float", "60"),
            ("axis", "vector3", "0,0,0"),
        ],
    );
    check_ctx(&doc(&n, "vector3"), &[c, 2.0 * c, 3.0 * c], 1e-6, &ctx());
}

#[test]
fn refract_total_internal_reflection_is_zero() {
    check_node(
        "refract",
        "vector3",
        &[
            ("in", "vector3", "0.6,0,-0.8"),
            ("normal", "vector3", "0,0,1"),
            ("ior", "float", "2"),
        ],
        &[0.0; 3],
    );
}

#[test]
fn refract_nan_k_takes_the_refraction_branch() {
    check(
        &with_special(
            "refract",
            "vector3",
            "ior",
            "nan",
            &[("in", "vector3", "0.6,0,-0.8")],
        ),
        &[NAN; 3],
    );
}

#[test]
fn place2d_zero_scale_lane_is_zero() {
    check_node(
        "place2d",
        "vector2",
        &[
            ("texcoord", "vector2", "0.3,0.7"),
            ("scale", "vector2", "0,2"),
        ],
        &[0.0, 0.35],
    );
    check_node(
        "place2d",
        "vector2",
        &[
            ("texcoord", "vector2", "0.3,0.7"),
            ("scale", "vector2", "2,0"),
            ("operationorder", "integer", "1"),
        ],
        &[0.15, 0.0],
    );
}

#[test]
fn place2d_operationorder_out_of_range() {
    let p = |o: &str| {
        node(
            "place2d",
            "vector2",
            &[
                ("texcoord", "vector2", "0.3,0.7"),
                ("scale", "vector2", "2,2"),
                ("operationorder", "integer", o),
            ],
        )
    };
    check(&doc(&p("-1"), "vector2"), &[0.15, 0.35]);
    check(&doc(&p("-2147483648"), "vector2"), &[0.15, 0.35]);
    check(&doc(&p("2"), "vector2"), &[0.0, 0.0]);
    check(&doc(&p("2147483647"), "vector2"), &[0.0, 0.0]);
}

#[test]
fn normalmap_zero_input_is_the_normal() {
    check_node(
        "normalmap",
        "vector3",
        &[("in", "vector3", "0,0,0"), ("scale", "float", "2")],
        &[0.0, 0.0, 1.0],
    );
    check_node(
        "normalmap",
        "vector3",
        &[
            ("in", "vector3", "0,0,0"),
            ("scale", "vector2", "3,4"),
            ("normal", "vector3", "0,3,4"),
        ],
        &[0.0, 0.6, 0.8],
    );
}

#[test]
fn normalmap_zero_result_is_zero() {
    check_node(
        "normalmap",
        "vector3",
        &[
            ("in", "vector3", "0.5,0.5,0.5"),
            ("normal", "vector3", "0,0,0"),
            ("tangent", "vector3", "1,0,0"),
            ("bitangent", "vector3", "0,1,0"),
        ],
        &[0.0; 3],
    );
}

#[test]
fn normalmap_float_scale_is_factored() {
    // (T*v.x + B*v.y)*s + N*v.z with T, B, N all (1, 1, 1) and v = (0.2, 0.6, 0.9)*2 - 1.
    let v = [0.2f32 * 2.0 - 1.0, 0.6f32 * 2.0 - 1.0, 0.9f32 * 2.0 - 1.0];
    let s = 1.7f32;
    let x = (v[0] + v[1]) * s + v[2];
    let f = 1.0 / (x * x + x * x + x * x).sqrt();
    check_node(
        "normalmap",
        "vector3",
        &[
            ("in", "vector3", "0.2,0.6,0.9"),
            ("scale", "float", "1.7"),
            ("normal", "vector3", "1,1,1"),
            ("tangent", "vector3", "1,1,1"),
            ("bitangent", "vector3", "1,1,1"),
        ],
        &[x * f; 3],
    );
}

#[test]
fn dot_passes_every_type_through() {
    let pass = |ty: &str, v: &str| {
        doc(
            &node("dot", ty, &[("in", ty, v), ("note", "string", "hi")]),
            ty,
        )
    };
    for wide in [false, true] {
        assert_eq!(
            eval_at(&pass("string", "abc"), wide, &ctx()),
            Value::Str(mxjit::types::Type::String, "abc".into())
        );
        assert_eq!(
            eval_at(&pass("filename", "a/b.png"), wide, &ctx()),
            Value::Str(mxjit::types::Type::Filename, "a/b.png".into())
        );
        assert_eq!(
            eval_at(&pass("boolean", "true"), wide, &ctx()),
            Value::Boolean(true)
        );
        assert_eq!(
            eval_at(&pass("integer", "-7"), wide, &ctx()),
            Value::Integer(-7)
        );
    }
    check(&pass("float", "0.7"), &[0.7]);
    check(&pass("vector4", "1,2,3,4"), &[1.0, 2.0, 3.0, 4.0]);
    check(
        &pass("matrix33", "1,2,3,4,5,6,7,8,9"),
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    );
    let m: Vec<f32> = (1..=16).map(|i| i as f32).collect();
    check(
        &pass("matrix44", "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16"),
        &m,
    );
}

#[test]
fn dot_of_an_unconnected_shader_is_no_value() {
    let t = doc("<dot name=\"n\" type=\"surfaceshader\"/>", "surfaceshader");
    assert_eq!(eval_str::<f32>(&t, "g/out", &ctx(), false), Ok(None));
}

// ---------------------------------------------------------------------------------------
// Ordinary values against the reference oracle

/// Arithmetic: 1e-5 relative (to max(1, |ref|)).
const ARITH: f32 = 1e-5;
/// Transcendentals (trig, exp, ln, pow, sqrt): 1e-4.
const TRANS: f32 = 1e-4;
/// asin/acos: llvmpipe's approximations differ from the correctly rounded values by up to
/// about 3.5e-4 relative (for example asin(0.5): 0.5233885 against 0.5235988).
const ASINCOS: f32 = 5e-4;

/// (case, node `n`, output type, oracle value, tolerance). The values came from the oracle
/// bake (size 1) of /tmp/m/cases/cases.mtlx: one nodegraph with each of these nodes (renamed
/// `n_<case>`) and an output `o_<case>` per case
/// (`xvfb-run -a /opt/mxref/bin/python /work/shared/oracle/mxref.py bake cases.mtlx --size 1`).
/// Inputs with a defaultgeomprop (reflect/refract/normalmap normal, tangent, bitangent) are
/// left unconnected: the reference generator uses the geomprop even when the instance gives
/// a value, so the cases read the bake frame (N (0,0,1), T (1,0,0), B (0,1,0)).
#[rustfmt::skip]
#[allow(clippy::approx_constant)] // oracle values, not approximations of constants
const ORACLE: &[(&str, &str, &str, &[f32], f32)] = &[
    ("add_float", "<add name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"1.25\"/><input name=\"in2\" type=\"float\" value=\"2.5\"/></add>", "float", &[3.75], ARITH),
    ("add_integer", "<add name=\"n\" type=\"integer\"><input name=\"in1\" type=\"integer\" value=\"7\"/><input name=\"in2\" type=\"integer\" value=\"-3\"/></add>", "integer", &[4.0], ARITH),
    ("add_color3", "<add name=\"n\" type=\"color3\"><input name=\"in1\" type=\"color3\" value=\"0.1,0.2,0.3\"/><input name=\"in2\" type=\"color3\" value=\"1,2,3\"/></add>", "color3", &[1.1, 2.2, 3.3], ARITH),
    ("add_color4FA", "<add name=\"n\" type=\"color4\"><input name=\"in1\" type=\"color4\" value=\"0.1,0.2,0.3,0.4\"/><input name=\"in2\" type=\"float\" value=\"0.5\"/></add>", "color4", &[0.6, 0.7, 0.8, 0.9], ARITH),
    ("add_vector2", "<add name=\"n\" type=\"vector2\"><input name=\"in1\" type=\"vector2\" value=\"1.5,-2\"/><input name=\"in2\" type=\"vector2\" value=\"0.25,4\"/></add>", "vector2", &[1.75, 2.0], ARITH),
    ("subtract_float", "<subtract name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"1.25\"/><input name=\"in2\" type=\"float\" value=\"2.5\"/></subtract>", "float", &[-1.25], ARITH),
    ("subtract_integer", "<subtract name=\"n\" type=\"integer\"><input name=\"in1\" type=\"integer\" value=\"7\"/><input name=\"in2\" type=\"integer\" value=\"10\"/></subtract>", "integer", &[-3.0], ARITH),
    ("subtract_vector3FA", "<subtract name=\"n\" type=\"vector3\"><input name=\"in1\" type=\"vector3\" value=\"1,2,3\"/><input name=\"in2\" type=\"float\" value=\"0.75\"/></subtract>", "vector3", &[0.25, 1.25, 2.25], ARITH),
    ("subtract_vector4", "<subtract name=\"n\" type=\"vector4\"><input name=\"in1\" type=\"vector4\" value=\"1,2,3,4\"/><input name=\"in2\" type=\"vector4\" value=\"0.5,-1,2,8\"/></subtract>", "vector4", &[0.5, 3.0, 1.0, -4.0], ARITH),
    ("multiply_float", "<multiply name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"1.5\"/><input name=\"in2\" type=\"float\" value=\"-2.25\"/></multiply>", "float", &[-3.375], ARITH),
    ("multiply_color3", "<multiply name=\"n\" type=\"color3\"><input name=\"in1\" type=\"color3\" value=\"0.5,0.25,2\"/><input name=\"in2\" type=\"color3\" value=\"3,4,0.1\"/></multiply>", "color3", &[1.5, 1.0, 0.2], ARITH),
    ("multiply_vector3FA", "<multiply name=\"n\" type=\"vector3\"><input name=\"in1\" type=\"vector3\" value=\"1,-2,3\"/><input name=\"in2\" type=\"float\" value=\"0.3\"/></multiply>", "vector3", &[0.3, -0.6, 0.90000004], ARITH),
    ("divide_float", "<divide name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"1\"/><input name=\"in2\" type=\"float\" value=\"3\"/></divide>", "float", &[0.33333334], ARITH),
    ("divide_color4", "<divide name=\"n\" type=\"color4\"><input name=\"in1\" type=\"color4\" value=\"1,2,3,4\"/><input name=\"in2\" type=\"color4\" value=\"3,7,0.5,-8\"/></divide>", "color4", &[0.33333334, 0.2857143, 6.0, -0.5], ARITH),
    ("divide_vector2FA", "<divide name=\"n\" type=\"vector2\"><input name=\"in1\" type=\"vector2\" value=\"1,-2\"/><input name=\"in2\" type=\"float\" value=\"0.3\"/></divide>", "vector2", &[3.3333333, -6.6666665], ARITH),
    ("modulo_float", "<modulo name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"5.5\"/><input name=\"in2\" type=\"float\" value=\"2\"/></modulo>", "float", &[1.5], ARITH),
    ("modulo_float_neg", "<modulo name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"-5.5\"/><input name=\"in2\" type=\"float\" value=\"2\"/></modulo>", "float", &[0.5], ARITH),
    ("modulo_float_negdiv", "<modulo name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"5.5\"/><input name=\"in2\" type=\"float\" value=\"-2\"/></modulo>", "float", &[-0.5], ARITH),
    ("modulo_vector3", "<modulo name=\"n\" type=\"vector3\"><input name=\"in1\" type=\"vector3\" value=\"7.25,-1.5,3\"/><input name=\"in2\" type=\"vector3\" value=\"2,0.7,1.1\"/></modulo>", "vector3", &[1.25, 0.5999999, 0.79999995], ARITH),
    ("modulo_color3FA", "<modulo name=\"n\" type=\"color3\"><input name=\"in1\" type=\"color3\" value=\"7.25,-1.5,3\"/><input name=\"in2\" type=\"float\" value=\"0.7\"/></modulo>", "color3", &[0.25, 0.5999999, 0.20000005], ARITH),
    ("fract_float", "<fract name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"-2.25\"/></fract>", "float", &[0.75], ARITH),
    ("fract_vector2", "<fract name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"3.75,-0.1\"/></fract>", "vector2", &[0.75, 0.9], ARITH),
    ("invert_float", "<invert name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"0.3\"/></invert>", "float", &[0.7], ARITH),
    ("invert_color3", "<invert name=\"n\" type=\"color3\"><input name=\"in\" type=\"color3\" value=\"0.1,0.5,2\"/><input name=\"amount\" type=\"color3\" value=\"1,2,3\"/></invert>", "color3", &[0.9, 1.5, 1.0], ARITH),
    ("invert_vector4FA", "<invert name=\"n\" type=\"vector4\"><input name=\"in\" type=\"vector4\" value=\"0.1,0.5,2,-1\"/><input name=\"amount\" type=\"float\" value=\"2\"/></invert>", "vector4", &[1.9, 1.5, 0.0, 3.0], ARITH),
    ("absval_float", "<absval name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"-3.5\"/></absval>", "float", &[3.5], ARITH),
    ("absval_vector3", "<absval name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"-1,2,-0.5\"/></absval>", "vector3", &[1.0, 2.0, 0.5], ARITH),
    ("sign_float", "<sign name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"-3.5\"/></sign>", "float", &[-1.0], ARITH),
    ("sign_color4", "<sign name=\"n\" type=\"color4\"><input name=\"in\" type=\"color4\" value=\"-2,0,0.1,5\"/></sign>", "color4", &[-1.0, 0.0, 1.0, 1.0], ARITH),
    ("floor_float", "<floor name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"-2.5\"/></floor>", "float", &[-3.0], ARITH),
    ("floor_vector2", "<floor name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"2.7,-0.2\"/></floor>", "vector2", &[2.0, -1.0], ARITH),
    ("floor_integer", "<floor name=\"n\" type=\"integer\"><input name=\"in\" type=\"float\" value=\"-2.5\"/></floor>", "integer", &[-3.0], ARITH),
    ("ceil_float", "<ceil name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"-2.5\"/></ceil>", "float", &[-2.0], ARITH),
    ("ceil_color3", "<ceil name=\"n\" type=\"color3\"><input name=\"in\" type=\"color3\" value=\"2.1,-0.7,3\"/></ceil>", "color3", &[3.0, -0.0, 3.0], ARITH),
    ("ceil_integer", "<ceil name=\"n\" type=\"integer\"><input name=\"in\" type=\"float\" value=\"2.1\"/></ceil>", "integer", &[3.0], ARITH),
    ("round_float", "<round name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"2.5\"/></round>", "float", &[2.0], ARITH),
    ("round_float2", "<round name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"-3.5\"/></round>", "float", &[-4.0], ARITH),
    ("round_vector3", "<round name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1.4,1.6,-0.5\"/></round>", "vector3", &[1.0, 2.0, -0.0], ARITH),
    ("round_integer", "<round name=\"n\" type=\"integer\"><input name=\"in\" type=\"float\" value=\"3.5\"/></round>", "integer", &[4.0], ARITH),
    ("power_float", "<power name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"2\"/><input name=\"in2\" type=\"float\" value=\"0.5\"/></power>", "float", &[1.4142138], TRANS),
    ("power_vector3", "<power name=\"n\" type=\"vector3\"><input name=\"in1\" type=\"vector3\" value=\"2,3,0.5\"/><input name=\"in2\" type=\"vector3\" value=\"3,0.5,2.2\"/></power>", "vector3", &[8.0, 1.7320508, 0.21763764], TRANS),
    ("power_color3FA", "<power name=\"n\" type=\"color3\"><input name=\"in1\" type=\"color3\" value=\"2,3,0.5\"/><input name=\"in2\" type=\"float\" value=\"1.5\"/></power>", "color3", &[2.8284276, 5.196153, 0.35355344], TRANS),
    ("safepower_float", "<safepower name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"-2\"/><input name=\"in2\" type=\"float\" value=\"0.5\"/></safepower>", "float", &[-1.4142138], TRANS),
    ("safepower_vector3", "<safepower name=\"n\" type=\"vector3\"><input name=\"in1\" type=\"vector3\" value=\"-2,3,0.5\"/><input name=\"in2\" type=\"vector3\" value=\"3,0.5,2.2\"/></safepower>", "vector3", &[-8.0, 1.7320508, 0.21763764], TRANS),
    ("safepower_vector2FA", "<safepower name=\"n\" type=\"vector2\"><input name=\"in1\" type=\"vector2\" value=\"-8,4\"/><input name=\"in2\" type=\"float\" value=\"0.333333\"/></safepower>", "vector2", &[-1.9999985, 1.5874003], TRANS),
    ("sin_float", "<sin name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"0.5\"/></sin>", "float", &[0.47942555], TRANS),
    ("sin_vector3", "<sin name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"0.5,2,-4\"/></sin>", "vector3", &[0.47942555, 0.9092974, 0.7568025], TRANS),
    ("cos_float", "<cos name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"0.5\"/></cos>", "float", &[0.87758255], TRANS),
    ("cos_vector2", "<cos name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"1,-3\"/></cos>", "vector2", &[0.5403023, -0.9899925], TRANS),
    ("tan_float", "<tan name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"0.5\"/></tan>", "float", &[0.5463025], TRANS),
    ("tan_vector4", "<tan name=\"n\" type=\"vector4\"><input name=\"in\" type=\"vector4\" value=\"0.5,1,-1.2,3\"/></tan>", "vector4", &[0.5463025, 1.5574077, -2.5721517, -0.14254653], TRANS),
    ("asin_float", "<asin name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"0.5\"/></asin>", "float", &[0.5233885], ASINCOS),
    ("asin_vector2", "<asin name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"-0.9,0.2\"/></asin>", "vector2", &[-1.1201233, 0.20134747], ASINCOS),
    ("acos_float", "<acos name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"0.5\"/></acos>", "float", &[1.047135], ASINCOS),
    ("acos_vector3", "<acos name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"-0.9,0.2,0.99\"/></acos>", "vector3", &[2.6905575, 1.3693143, 0.14151144], ASINCOS),
    ("atan2_float", "<atan2 name=\"n\" type=\"float\"><input name=\"iny\" type=\"float\" value=\"1\"/><input name=\"inx\" type=\"float\" value=\"-2\"/></atan2>", "float", &[2.6779463], TRANS),
    ("atan2_vector3", "<atan2 name=\"n\" type=\"vector3\"><input name=\"iny\" type=\"vector3\" value=\"1,-1,0.5\"/><input name=\"inx\" type=\"vector3\" value=\"2,-2,-0.1\"/></atan2>", "vector3", &[0.46364644, -2.6779463, 1.7681913], TRANS),
    ("sqrt_float", "<sqrt name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"2\"/></sqrt>", "float", &[1.4142135], TRANS),
    ("sqrt_vector4", "<sqrt name=\"n\" type=\"vector4\"><input name=\"in\" type=\"vector4\" value=\"2,9,0.25,100\"/></sqrt>", "vector4", &[1.4142135, 3.0, 0.5, 10.0], TRANS),
    ("ln_float", "<ln name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"2\"/></ln>", "float", &[0.6931472], TRANS),
    ("ln_vector2", "<ln name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"0.1,10\"/></ln>", "vector2", &[-2.3025851, 2.3025851], TRANS),
    ("exp_float", "<exp name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"1\"/></exp>", "float", &[2.718282], TRANS),
    ("exp_vector3", "<exp name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"-1,0.5,3\"/></exp>", "vector3", &[0.36787948, 1.6487212, 20.085535], TRANS),
    ("clamp_float", "<clamp name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"1.5\"/></clamp>", "float", &[1.0], ARITH),
    ("clamp_color3", "<clamp name=\"n\" type=\"color3\"><input name=\"in\" type=\"color3\" value=\"-1,0.5,3\"/><input name=\"low\" type=\"color3\" value=\"0,0.6,0\"/><input name=\"high\" type=\"color3\" value=\"1,1,2\"/></clamp>", "color3", &[0.0, 0.6, 2.0], ARITH),
    ("clamp_vector3FA", "<clamp name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"-1,0.5,3\"/><input name=\"low\" type=\"float\" value=\"0.1\"/><input name=\"high\" type=\"float\" value=\"2\"/></clamp>", "vector3", &[0.1, 0.5, 2.0], ARITH),
    ("trianglewave_float", "<trianglewave name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"2.3\"/></trianglewave>", "float", &[0.29999995], ARITH),
    ("trianglewave_neg", "<trianglewave name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"-0.8\"/></trianglewave>", "float", &[0.19999999], ARITH),
    ("min_float", "<min name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"1\"/><input name=\"in2\" type=\"float\" value=\"-2\"/></min>", "float", &[-2.0], ARITH),
    ("min_color3", "<min name=\"n\" type=\"color3\"><input name=\"in1\" type=\"color3\" value=\"1,2,3\"/><input name=\"in2\" type=\"color3\" value=\"3,2,1\"/></min>", "color3", &[1.0, 2.0, 1.0], ARITH),
    ("min_vector2FA", "<min name=\"n\" type=\"vector2\"><input name=\"in1\" type=\"vector2\" value=\"1,3\"/><input name=\"in2\" type=\"float\" value=\"2\"/></min>", "vector2", &[1.0, 2.0], ARITH),
    ("max_float", "<max name=\"n\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"1\"/><input name=\"in2\" type=\"float\" value=\"-2\"/></max>", "float", &[1.0], ARITH),
    ("max_color4", "<max name=\"n\" type=\"color4\"><input name=\"in1\" type=\"color4\" value=\"1,2,3,4\"/><input name=\"in2\" type=\"color4\" value=\"4,3,2,1\"/></max>", "color4", &[4.0, 3.0, 3.0, 4.0], ARITH),
    ("max_vector3FA", "<max name=\"n\" type=\"vector3\"><input name=\"in1\" type=\"vector3\" value=\"1,3,2.5\"/><input name=\"in2\" type=\"float\" value=\"2\"/></max>", "vector3", &[2.0, 3.0, 2.5], ARITH),
    ("dot_float", "<dot name=\"n\" type=\"float\"><input name=\"in\" type=\"float\" value=\"0.7\"/></dot>", "float", &[0.7], ARITH),
    ("dot_color3", "<dot name=\"n\" type=\"color3\"><input name=\"in\" type=\"color3\" value=\"0.1,0.2,0.3\"/></dot>", "color3", &[0.1, 0.2, 0.3], ARITH),
    ("dot_integer", "<dot name=\"n\" type=\"integer\"><input name=\"in\" type=\"integer\" value=\"42\"/></dot>", "integer", &[42.0], ARITH),
    ("dot_boolean", "<dot name=\"n\" type=\"boolean\"><input name=\"in\" type=\"boolean\" value=\"true\"/></dot>", "boolean", &[1.0], ARITH),
    ("normalize_vector2", "<normalize name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"3,4\"/></normalize>", "vector2", &[0.6, 0.8], ARITH),
    ("normalize_vector3", "<normalize name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,2,-2\"/></normalize>", "vector3", &[0.33333334, 0.6666667, -0.6666667], ARITH),
    ("normalize_vector4", "<normalize name=\"n\" type=\"vector4\"><input name=\"in\" type=\"vector4\" value=\"1,-1,2,0.5\"/></normalize>", "vector4", &[0.4, -0.4, 0.8, 0.2], ARITH),
    ("magnitude_vector2", "<magnitude name=\"n\" type=\"float\"><input name=\"in\" type=\"vector2\" value=\"3,4\"/></magnitude>", "float", &[5.0], ARITH),
    ("magnitude_vector3", "<magnitude name=\"n\" type=\"float\"><input name=\"in\" type=\"vector3\" value=\"1,2,-2.5\"/></magnitude>", "float", &[3.354102], ARITH),
    ("magnitude_vector4", "<magnitude name=\"n\" type=\"float\"><input name=\"in\" type=\"vector4\" value=\"1,-1,2,0.5\"/></magnitude>", "float", &[2.5], ARITH),
    ("distance_vector2", "<distance name=\"n\" type=\"float\"><input name=\"in1\" type=\"vector2\" value=\"3,4\"/><input name=\"in2\" type=\"vector2\" value=\"-1,1\"/></distance>", "float", &[5.0], ARITH),
    ("distance_vector3", "<distance name=\"n\" type=\"float\"><input name=\"in1\" type=\"vector3\" value=\"1,2,3\"/><input name=\"in2\" type=\"vector3\" value=\"0.5,-1,2\"/></distance>", "float", &[3.2015622], ARITH),
    ("distance_vector4", "<distance name=\"n\" type=\"float\"><input name=\"in1\" type=\"vector4\" value=\"1,2,3,4\"/><input name=\"in2\" type=\"vector4\" value=\"0,0,1,-1\"/></distance>", "float", &[5.8309517], ARITH),
    ("dotproduct_vector2", "<dotproduct name=\"n\" type=\"float\"><input name=\"in1\" type=\"vector2\" value=\"3,4\"/><input name=\"in2\" type=\"vector2\" value=\"-1,0.5\"/></dotproduct>", "float", &[-1.0], ARITH),
    ("dotproduct_vector3", "<dotproduct name=\"n\" type=\"float\"><input name=\"in1\" type=\"vector3\" value=\"1,2,3\"/><input name=\"in2\" type=\"vector3\" value=\"0.5,-1,2\"/></dotproduct>", "float", &[4.5], ARITH),
    ("dotproduct_vector4", "<dotproduct name=\"n\" type=\"float\"><input name=\"in1\" type=\"vector4\" value=\"1,2,3,4\"/><input name=\"in2\" type=\"vector4\" value=\"0.1,0.2,0.3,0.4\"/></dotproduct>", "float", &[3.0], ARITH),
    ("crossproduct_vector3", "<crossproduct name=\"n\" type=\"vector3\"><input name=\"in1\" type=\"vector3\" value=\"1,2,3\"/><input name=\"in2\" type=\"vector3\" value=\"0.5,-1,2\"/></crossproduct>", "vector3", &[7.0, -0.5, -2.0], ARITH),
    ("transformpoint_vector3", "<transformpoint name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,2,3\"/><input name=\"fromspace\" type=\"string\" value=\"object\"/><input name=\"tospace\" type=\"string\" value=\"world\"/></transformpoint>", "vector3", &[1.0, 2.0, 3.0], ARITH),
    ("transformvector_vector3", "<transformvector name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,2,3\"/><input name=\"fromspace\" type=\"string\" value=\"world\"/><input name=\"tospace\" type=\"string\" value=\"object\"/></transformvector>", "vector3", &[1.0, 2.0, 3.0], ARITH),
    ("transformnormal_vector3", "<transformnormal name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,2,3\"/><input name=\"fromspace\" type=\"string\" value=\"object\"/><input name=\"tospace\" type=\"string\" value=\"world\"/></transformnormal>", "vector3", &[0.26726124, 0.5345225, 0.8017837], ARITH),
    ("transformmatrix_vector3", "<transformmatrix name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,2,3\"/><input name=\"mat\" type=\"matrix33\" value=\"1,2,3,4,5,6,7,8,10\"/></transformmatrix>", "vector3", &[30.0, 36.0, 45.0], ARITH),
    ("transformmatrix_vector2M3", "<transformmatrix name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"1,2\"/><input name=\"mat\" type=\"matrix33\" value=\"1,2,3,4,5,6,7,8,10\"/></transformmatrix>", "vector2", &[16.0, 20.0], ARITH),
    ("transformmatrix_vector3M4", "<transformmatrix name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,2,3\"/><input name=\"mat\" type=\"matrix44\" value=\"1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,17\"/></transformmatrix>", "vector3", &[51.0, 58.0, 65.0], ARITH),
    ("transformmatrix_vector4", "<transformmatrix name=\"n\" type=\"vector4\"><input name=\"in\" type=\"vector4\" value=\"1,2,3,4\"/><input name=\"mat\" type=\"matrix44\" value=\"1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,17\"/></transformmatrix>", "vector4", &[90.0, 100.0, 110.0, 124.0], ARITH),
    ("determinant_matrix33", "<determinant name=\"n\" type=\"float\"><input name=\"in\" type=\"matrix33\" value=\"2,1,0.5,1,3,1,0,1,4\"/></determinant>", "float", &[18.5], ARITH),
    ("determinant_matrix44", "<determinant name=\"n\" type=\"float\"><input name=\"in\" type=\"matrix44\" value=\"2,1,0.5,0,1,3,1,0.25,0,1,4,1,1,0,0.5,2\"/></determinant>", "float", &[36.125], ARITH),
    ("rotate2d_vector2", "<rotate2d name=\"n\" type=\"vector2\"><input name=\"in\" type=\"vector2\" value=\"1,2\"/><input name=\"amount\" type=\"float\" value=\"30\"/></rotate2d>", "vector2", &[1.8660254, 1.2320508], TRANS),
    ("rotate3d_vector3", "<rotate3d name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,2,3\"/><input name=\"amount\" type=\"float\" value=\"45\"/><input name=\"axis\" type=\"vector3\" value=\"1,1,0\"/></rotate3d>", "vector3", &[-0.3535534, 3.3535535, 1.6213202], TRANS),
    ("reflect_vector3", "<reflect name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"1,-1,0.5\"/></reflect>", "vector3", &[1.0, -1.0, -0.5], ARITH),
    ("refract_vector3", "<refract name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"0.6,0,-0.8\"/><input name=\"ior\" type=\"float\" value=\"0.75\"/></refract>", "vector3", &[0.45000002, 0.0, -0.89302856], TRANS),
    ("place2d_vector2", "<place2d name=\"n\" type=\"vector2\"><input name=\"texcoord\" type=\"vector2\" value=\"0.3,0.7\"/><input name=\"pivot\" type=\"vector2\" value=\"0.5,0.5\"/><input name=\"scale\" type=\"vector2\" value=\"2,0.5\"/><input name=\"rotate\" type=\"float\" value=\"30\"/><input name=\"offset\" type=\"vector2\" value=\"0.1,-0.2\"/></place2d>", "vector2", &[0.51339746, 1.0964102], TRANS),
    ("place2d_order1", "<place2d name=\"n\" type=\"vector2\"><input name=\"texcoord\" type=\"vector2\" value=\"0.3,0.7\"/><input name=\"pivot\" type=\"vector2\" value=\"0.5,0.5\"/><input name=\"scale\" type=\"vector2\" value=\"2,0.5\"/><input name=\"rotate\" type=\"float\" value=\"30\"/><input name=\"offset\" type=\"vector2\" value=\"0.1,-0.2\"/><input name=\"operationorder\" type=\"integer\" value=\"1\"/></place2d>", "vector2", &[0.4700962, 1.4928203], TRANS),
    ("normalmap_float", "<normalmap name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"0.6,0.4,0.9\"/><input name=\"scale\" type=\"float\" value=\"1.5\"/></normalmap>", "vector3", &[0.33129466, -0.33129457, 0.8834522], ARITH),
    ("normalmap_vector2", "<normalmap name=\"n\" type=\"vector3\"><input name=\"in\" type=\"vector3\" value=\"0.6,0.4,0.9\"/><input name=\"scale\" type=\"vector2\" value=\"1.5,0.5\"/></normalmap>", "vector3", &[0.34874302, -0.11624763, 0.92998105], ARITH),
];

#[test]
fn ordinary_values_match_the_oracle() {
    let mut bad = vec![];
    for (name, xml, ty, want, tol) in ORACLE {
        let text = doc(xml, ty);
        for wide in [false, true] {
            let got = lanes(&eval_at(&text, wide, &ctx()));
            let ok = got.len() == want.len()
                && got
                    .iter()
                    .zip(want.iter())
                    .all(|(g, w)| (g - w).abs() <= tol * w.abs().max(1.0));
            if !ok {
                bad.push(format!(
                    "{name} ({}): got {got:?}, oracle {want:?}",
                    if wide { "f64" } else { "f32" }
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

// ---------------------------------------------------------------------------------------
// Exact formulas where the oracle cannot render the type (matrices) or lacks the node

const M3: &str = "1,2,3,4,5,6,7,8,10";
const M3B: &str = "2,0,1,1,3,0,0,1,4";
const M4: &str = "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,17";
const M4B: &str = "2,0,1,0,1,3,0,1,0,1,4,0,1,0,0,2";

fn mat(s: &str) -> Vec<f32> {
    s.split(',').map(|x| x.parse().unwrap()).collect()
}

fn matmul(a: &[f32], b: &[f32], n: usize) -> Vec<f32> {
    (0..n * n)
        .map(|idx| {
            let (i, j) = (idx / n, idx % n);
            (1..n).fold(a[i * n] * b[j], |s, k| s + a[i * n + k] * b[k * n + j])
        })
        .collect()
}

#[test]
fn matrix_add_subtract_lanewise() {
    let (a, b) = (mat(M3), mat(M3B));
    let sum: Vec<f32> = a.iter().zip(&b).map(|(x, y)| x + y).collect();
    check_node(
        "add",
        "matrix33",
        &[("in1", "matrix33", M3), ("in2", "matrix33", M3B)],
        &sum,
    );
    let (a4, b4) = (mat(M4), mat(M4B));
    let diff: Vec<f32> = a4.iter().zip(&b4).map(|(x, y)| x - y).collect();
    check_node(
        "subtract",
        "matrix44",
        &[("in1", "matrix44", M4), ("in2", "matrix44", M4B)],
        &diff,
    );
    let fa: Vec<f32> = a.iter().map(|x| x + 0.5).collect();
    check_node(
        "add",
        "matrix33",
        &[("in1", "matrix33", M3), ("in2", "float", "0.5")],
        &fa,
    );
    let fa: Vec<f32> = a4.iter().map(|x| x - 0.25).collect();
    check_node(
        "subtract",
        "matrix44",
        &[("in1", "matrix44", M4), ("in2", "float", "0.25")],
        &fa,
    );
}

#[test]
fn matrix_multiply_is_in1_times_in2() {
    let p = matmul(&mat(M3), &mat(M3B), 3);
    check_node(
        "multiply",
        "matrix33",
        &[("in1", "matrix33", M3), ("in2", "matrix33", M3B)],
        &p,
    );
    let p = matmul(&mat(M4), &mat(M4B), 4);
    check_node(
        "multiply",
        "matrix44",
        &[("in1", "matrix44", M4), ("in2", "matrix44", M4B)],
        &p,
    );
}

#[test]
fn matrix_divide_and_invert() {
    // diag(2, 4, 8) and a translation: exact inverses.
    let d3 = "2,0,0,0,4,0,0,0,8";
    let inv3 = [0.5, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0, 0.0, 0.125];
    let n = |cat: &str, inputs: &[(&str, &str, &str)], ty: &str| doc(&node(cat, ty, inputs), ty);
    check_val(
        &n("invertmatrix", &[("in", "matrix33", d3)], "matrix33"),
        &inv3,
    );
    check_val(
        &n(
            "divide",
            &[("in1", "matrix33", M3), ("in2", "matrix33", d3)],
            "matrix33",
        ),
        &matmul(&mat(M3), &inv3, 3),
    );
    let t4 = "2,0,0,0,0,4,0,0,0,0,8,0,1,2,3,1";
    let inv4 = [
        0.5, 0.0, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0, 0.0, 0.0, 0.125, 0.0, -0.5, -0.5, -0.375, 1.0,
    ];
    check_val(
        &n("invertmatrix", &[("in", "matrix44", t4)], "matrix44"),
        &inv4,
    );
    check_val(
        &n(
            "divide",
            &[("in1", "matrix44", M4), ("in2", "matrix44", t4)],
            "matrix44",
        ),
        &matmul(&mat(M4), &inv4, 4),
    );
    // A general 3x3: M3 * M3^-1 is the identity within rounding.
    let text = doc(
        &node("invertmatrix", "matrix33", &[("in", "matrix33", M3)]),
        "matrix33",
    );
    let inv = lanes(&eval_at(&text, false, &ctx()));
    let id = matmul(&mat(M3), &inv, 3);
    for (i, x) in id.iter().enumerate() {
        let want = if i % 4 == 0 { 1.0 } else { 0.0 };
        assert!((x - want).abs() < 1e-5, "{id:?}");
    }
}

#[test]
fn transpose_creatematrix() {
    check_node(
        "transpose",
        "matrix33",
        &[("in", "matrix33", M3)],
        &mat("1,4,7,2,5,8,3,6,10"),
    );
    check_node(
        "transpose",
        "matrix44",
        &[("in", "matrix44", M4)],
        &mat("1,5,9,13,2,6,10,14,3,7,11,15,4,8,12,17"),
    );
    check_node(
        "creatematrix",
        "matrix33",
        &[
            ("in1", "vector3", "1,2,3"),
            ("in2", "vector3", "4,5,6"),
            ("in3", "vector3", "7,8,9"),
        ],
        &mat("1,2,3,4,5,6,7,8,9"),
    );
    check_node(
        "creatematrix",
        "matrix44",
        &[
            ("in1", "vector3", "1,2,3"),
            ("in2", "vector3", "4,5,6"),
            ("in3", "vector3", "7,8,9"),
            ("in4", "vector3", "10,11,12"),
        ],
        &mat("1,2,3,0,4,5,6,0,7,8,9,0,10,11,12,1"),
    );
    check_node(
        "creatematrix",
        "matrix44",
        &[
            ("in1", "vector4", "1,2,3,4"),
            ("in2", "vector4", "5,6,7,8"),
            ("in3", "vector4", "9,10,11,12"),
            ("in4", "vector4", "13,14,15,16"),
        ],
        &mat("1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16"),
    );
    // Defaults: the identity.
    let mut id = [0.0f32; 16];
    for i in 0..4 {
        id[i * 5] = 1.0;
    }
    check_node("creatematrix", "matrix44", &[], &id);
}

#[test]
fn min_max_component() {
    for (ty, v, lo, hi) in [
        ("vector2", "3,-1", -1.0, 3.0),
        ("vector3", "3,-1,7", -1.0, 7.0),
        ("vector4", "3,-1,7,-4", -4.0, 7.0),
        ("color3", "0.5,0.25,2", 0.25, 2.0),
        ("color4", "0.5,0.25,2,3", 0.25, 3.0),
    ] {
        check(
            &doc(&node("mincomponent", "float", &[("in", ty, v)]), "float"),
            &[lo],
        );
        check(
            &doc(&node("maxcomponent", "float", &[("in", ty, v)]), "float"),
            &[hi],
        );
    }
}

// ---------------------------------------------------------------------------------------
// Every nodedef of the family: defaults, and special values that must not panic

const CATEGORIES: &[&str] = &[
    "add",
    "subtract",
    "multiply",
    "divide",
    "modulo",
    "fract",
    "invert",
    "absval",
    "sign",
    "floor",
    "ceil",
    "round",
    "power",
    "safepower",
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan2",
    "sqrt",
    "ln",
    "exp",
    "clamp",
    "trianglewave",
    "min",
    "max",
    "mincomponent",
    "maxcomponent",
    "dot",
    "normalize",
    "magnitude",
    "distance",
    "dotproduct",
    "crossproduct",
    "transformpoint",
    "transformvector",
    "transformnormal",
    "transformmatrix",
    "creatematrix",
    "transpose",
    "determinant",
    "invertmatrix",
    "rotate2d",
    "rotate3d",
    "reflect",
    "refract",
    "place2d",
    "normalmap",
];

fn nodedefs() -> Vec<std::sync::Arc<mxjit::library::nodedef::NodeDef>> {
    let lib = mxjit::library::Library::stdlib();
    let mut out = vec![];
    for cat in CATEGORIES {
        for id in lib.by_category(cat) {
            out.push(lib.get(*id).clone());
        }
    }
    out
}

#[test]
fn every_nodedef_evaluates_its_defaults() {
    let nds = nodedefs();
    assert_eq!(nds.len(), 273, "the Math section minus hextilednormalmap");
    for nd in &nds {
        let ty = nd.ty();
        let text = doc(
            &format!(
                "<{} name=\"n\" type=\"{ty}\" nodedef=\"{}\"/>",
                nd.node, nd.name
            ),
            ty.name(),
        );
        for wide in [false, true] {
            let r = if wide {
                eval_str::<f64>(&text, "g/out", &ctx(), false)
            } else {
                eval_str::<f32>(&text, "g/out", &ctx(), false)
            };
            match r {
                Ok(None) => assert!(ty.is_shader(), "{}: no value", nd.name),
                Ok(Some(v)) => assert_eq!(v.ty(), ty, "{}", nd.name),
                Err(e) => panic!("{}: {e}", nd.name),
            }
        }
    }
}

#[test]
fn special_inputs_never_panic() {
    use mxjit::types::Type;
    let floats = [
        "nan", "inf", "-inf", "0", "-0", "3.4e38", "-3.4e38", "1e-45", "-2.5",
    ];
    let ints = ["-2147483648", "2147483647", "0", "1", "-1"];
    let strings = ["world", "object", "model", ""];
    let lib = mxjit::library::Library::stdlib();
    for nd in nodedefs() {
        let ty = nd.ty();
        // One output per special-value pattern.
        let mut body = String::new();
        for k in 0..floats.len() {
            body += &format!(
                "<{} name=\"n{k}\" type=\"{ty}\" nodedef=\"{}\">",
                nd.node, nd.name
            );
            for (i, p) in nd.inputs.iter().enumerate() {
                let v = match &p.ty {
                    Type::Integer => ints[(k + i) % ints.len()].to_string(),
                    Type::Boolean => "true".to_string(),
                    Type::String | Type::Filename => strings[(k + i) % strings.len()].to_string(),
                    t => match t.lanes() {
                        Some(n) => (0..n)
                            .map(|j| floats[(k + i + j) % floats.len()])
                            .collect::<Vec<_>>()
                            .join(","),
                        None => continue,
                    },
                };
                body += &format!(
                    "<input name=\"{}\" type=\"{}\" value=\"{v}\"/>",
                    p.name, p.ty
                );
            }
            body += &format!(
                "</{}>\n<output name=\"o{k}\" type=\"{ty}\" nodename=\"n{k}\"/>\n",
                nd.node
            );
        }
        let text = format!(
            "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n<nodegraph name=\"g\">\n{body}</nodegraph>\n</materialx>\n"
        );
        let d = std::sync::Arc::new(
            mxjit::front::load_str(&text, "<special>", &Default::default()).unwrap(),
        );
        let l = lib.for_document(&d).unwrap();
        for fold in [false, true] {
            let opts = mxjit::ir::BuildOptions {
                fold,
                nonfinite_literals: true,
                ..Default::default()
            };
            let g = mxjit::ir::build(&l, &d, &mxjit::ir::Request::All, &opts)
                .unwrap_or_else(|e| panic!("{}: {e}", nd.name));
            mxjit::interp::Interp::<f32>::new(&g).unwrap().eval(&ctx());
            mxjit::interp::Interp::<f64>::new(&g).unwrap().eval(&ctx());
        }
    }
}

// ---------------------------------------------------------------------------------------
// Formula order, bit for bit against the oracle on varying inputs

/// Builds tree-shaped documents (every use of a value is a fresh copy of its subgraph; the
/// IR's CSE merges the copies).
struct Tree {
    xml: String,
    k: usize,
}

enum In<'a> {
    V(&'a str),
    N(String),
}

impl Tree {
    fn node(&mut self, cat: &str, ty: &str, inputs: &[(&str, &str, In)]) -> String {
        self.k += 1;
        let name = format!("t{}", self.k);
        let mut s = format!("<{cat} name=\"{name}\" type=\"{ty}\">");
        for (n, t, v) in inputs {
            match v {
                In::V(v) => s += &format!("<input name=\"{n}\" type=\"{t}\" value=\"{v}\"/>"),
                In::N(v) => s += &format!("<input name=\"{n}\" type=\"{t}\" nodename=\"{v}\"/>"),
            }
        }
        self.xml += &s;
        self.xml += &format!("</{cat}>\n");
        name
    }

    /// u or v of the texture coordinate (`dotproduct(texcoord, (1, 0))`).
    fn coord(&mut self, axis: &str) -> String {
        let tc = self.node("texcoord", "vector2", &[]);
        self.node(
            "dotproduct",
            "float",
            &[
                ("in1", "vector2", In::N(tc)),
                ("in2", "vector2", In::V(axis)),
            ],
        )
    }

    /// 1.0 computed at run time (`dot(N, N)`), so that the reference compiler cannot fold or
    /// reassociate the constants it multiplies.
    fn one(&mut self) -> String {
        let n = self.node("normal", "vector3", &[]);
        let n2 = self.node("normal", "vector3", &[]);
        self.node(
            "dotproduct",
            "float",
            &[("in1", "vector3", In::N(n)), ("in2", "vector3", In::N(n2))],
        )
    }

    fn scaled(&mut self, ty: &str, c: &str, x: String) -> String {
        self.node(
            "multiply",
            ty,
            &[("in1", ty, In::V(c)), ("in2", "float", In::N(x))],
        )
    }

    /// `(c0*u + c1*v + c2) * (c3*v + c4*u + c5)` lane-wise: a varying vector.
    fn vary(&mut self, ty: &str, c: [&str; 6]) -> String {
        let half = |t: &mut Tree, a: &str, b: &str, k: &str, first: &str, second: &str| {
            let x = t.coord(first);
            let p = t.scaled(ty, a, x);
            let y = t.coord(second);
            let q = t.scaled(ty, b, y);
            let s = t.node("add", ty, &[("in1", ty, In::N(p)), ("in2", ty, In::N(q))]);
            let o = t.one();
            let r = t.scaled(ty, k, o);
            t.node("add", ty, &[("in1", ty, In::N(s)), ("in2", ty, In::N(r))])
        };
        let a = half(self, c[0], c[1], c[2], "1,0", "0,1");
        let b = half(self, c[3], c[4], c[5], "0,1", "1,0");
        self.node(
            "multiply",
            ty,
            &[("in1", ty, In::N(a)), ("in2", ty, In::N(b))],
        )
    }
}

const V3: [[&str; 6]; 4] = [
    [
        "1.25,-0.5,0.75",
        "0.3,1.1,-1.7",
        "-0.2,0.4,0.9",
        "1.9,-0.8,0.6",
        "0.1,0.5,-1.3",
        "0.7,-1.2,0.35",
    ],
    [
        "-1.4,0.65,0.2",
        "0.9,-0.3,1.6",
        "0.55,-0.75,0.15",
        "-0.6,1.3,0.8",
        "1.2,0.45,-0.9",
        "-0.35,0.25,1.05",
    ],
    [
        "0.8,1.5,-0.45",
        "-1.1,0.2,0.7",
        "0.3,-0.6,-1.2",
        "0.25,-1.6,1.4",
        "-0.7,0.95,0.5",
        "1.15,0.05,-0.4",
    ],
    [
        "-0.3,-1.2,1.7",
        "1.6,0.75,-0.25",
        "-0.9,0.1,0.6",
        "0.45,0.3,-1.5",
        "1.0,-0.55,0.2",
        "-0.15,1.35,0.85",
    ],
];

const V4: [[&str; 6]; 4] = [
    [
        "1.25,-0.5,0.75,0.3",
        "0.3,1.1,-1.7,0.6",
        "-0.2,0.4,0.9,-1.1",
        "1.9,-0.8,0.6,0.2",
        "0.1,0.5,-1.3,1.4",
        "0.7,-1.2,0.35,-0.5",
    ],
    [
        "-1.4,0.65,0.2,1.1",
        "0.9,-0.3,1.6,-0.4",
        "0.55,-0.75,0.15,0.8",
        "-0.6,1.3,0.8,-1.2",
        "1.2,0.45,-0.9,0.3",
        "-0.35,0.25,1.05,0.6",
    ],
    [
        "0.8,1.5,-0.45,-0.7",
        "-1.1,0.2,0.7,1.3",
        "0.3,-0.6,-1.2,0.45",
        "0.25,-1.6,1.4,-0.2",
        "-0.7,0.95,0.5,0.9",
        "1.15,0.05,-0.4,-1.0",
    ],
    [
        "-0.3,-1.2,1.7,0.5",
        "1.6,0.75,-0.25,-0.9",
        "-0.9,0.1,0.6,1.2",
        "0.45,0.3,-1.5,0.7",
        "1.0,-0.55,0.2,-0.3",
        "-0.15,1.35,0.85,0.4",
    ],
];

/// One case: the node `n` built by `f`, and its output type.
fn bit_case(f: fn(&mut Tree) -> (String, &'static str)) -> String {
    let mut t = Tree {
        xml: String::new(),
        k: 0,
    };
    let (last, ty) = f(&mut t);
    let xml = t.xml.replace(&format!("name=\"{last}\""), "name=\"n\"");
    doc(&xml, ty)
}

fn m44(t: &mut Tree) -> String {
    let rows: Vec<String> = (0..4).map(|i| t.vary("vector4", V4[i])).collect();
    let mut inputs = vec![];
    for (i, r) in rows.into_iter().enumerate() {
        inputs.push((["in1", "in2", "in3", "in4"][i], "vector4", In::N(r)));
    }
    t.node("creatematrix", "matrix44", &inputs)
}

fn m44b(t: &mut Tree) -> String {
    let rows: Vec<String> = [2, 0, 3, 1]
        .iter()
        .map(|i| t.vary("vector4", V4[*i]))
        .collect();
    let mut inputs = vec![];
    for (i, r) in rows.into_iter().enumerate() {
        inputs.push((["in1", "in2", "in3", "in4"][i], "vector4", In::N(r)));
    }
    t.node("creatematrix", "matrix44", &inputs)
}

/// Row `r` of a matrix44 as `e_r * M`.
fn row(t: &mut Tree, m: String, r: usize) -> String {
    let e = ["1,0,0,0", "0,1,0,0", "0,0,1,0", "0,0,0,1"][r];
    t.node(
        "transformmatrix",
        "vector4",
        &[("in", "vector4", In::V(e)), ("mat", "matrix44", In::N(m))],
    )
}

type Case = (&'static str, fn(&mut Tree) -> (String, &'static str));

const BIT_CASES: &[Case] = &[
    ("dot4", |t| {
        let a = t.vary("vector4", V4[0]);
        let b = t.vary("vector4", V4[1]);
        (
            t.node(
                "dotproduct",
                "float",
                &[("in1", "vector4", In::N(a)), ("in2", "vector4", In::N(b))],
            ),
            "float",
        )
    }),
    ("normalize3", |t| {
        let a = t.vary("vector3", V3[0]);
        (
            t.node("normalize", "vector3", &[("in", "vector3", In::N(a))]),
            "vector3",
        )
    }),
    ("distance4", |t| {
        let a = t.vary("vector4", V4[2]);
        let b = t.vary("vector4", V4[3]);
        (
            t.node(
                "distance",
                "float",
                &[("in1", "vector4", In::N(a)), ("in2", "vector4", In::N(b))],
            ),
            "float",
        )
    }),
    ("det44", |t| {
        let m = m44(t);
        (
            t.node("determinant", "float", &[("in", "matrix44", In::N(m))]),
            "float",
        )
    }),
    ("inv44_row1", |t| {
        let m = m44(t);
        let i = t.node("invertmatrix", "matrix44", &[("in", "matrix44", In::N(m))]);
        (row(t, i, 1), "vector4")
    }),
    ("mul44_row2", |t| {
        let a = m44(t);
        let b = m44b(t);
        let p = t.node(
            "multiply",
            "matrix44",
            &[("in1", "matrix44", In::N(a)), ("in2", "matrix44", In::N(b))],
        );
        (row(t, p, 2), "vector4")
    }),
    ("div44_row3", |t| {
        let a = m44(t);
        let b = m44b(t);
        let p = t.node(
            "divide",
            "matrix44",
            &[("in1", "matrix44", In::N(a)), ("in2", "matrix44", In::N(b))],
        );
        (row(t, p, 3), "vector4")
    }),
    ("det33", |t| {
        let r: Vec<String> = (0..3).map(|i| t.vary("vector3", V3[i])).collect();
        let [a, b, c]: [String; 3] = r.try_into().unwrap();
        let m = t.node(
            "creatematrix",
            "matrix33",
            &[
                ("in1", "vector3", In::N(a)),
                ("in2", "vector3", In::N(b)),
                ("in3", "vector3", In::N(c)),
            ],
        );
        (
            t.node("determinant", "float", &[("in", "matrix33", In::N(m))]),
            "float",
        )
    }),
    ("inv33_row0", |t| {
        let r: Vec<String> = (0..3).map(|i| t.vary("vector3", V3[i + 1])).collect();
        let [a, b, c]: [String; 3] = r.try_into().unwrap();
        let m = t.node(
            "creatematrix",
            "matrix33",
            &[
                ("in1", "vector3", In::N(a)),
                ("in2", "vector3", In::N(b)),
                ("in3", "vector3", In::N(c)),
            ],
        );
        let i = t.node("invertmatrix", "matrix33", &[("in", "matrix33", In::N(m))]);
        (
            t.node(
                "transformmatrix",
                "vector3",
                &[
                    ("in", "vector3", In::V("1,0,0")),
                    ("mat", "matrix33", In::N(i)),
                ],
            ),
            "vector3",
        )
    }),
    ("transformmatrix4", |t| {
        let v = t.vary("vector4", V4[3]);
        let m = m44(t);
        (
            t.node(
                "transformmatrix",
                "vector4",
                &[("in", "vector4", In::N(v)), ("mat", "matrix44", In::N(m))],
            ),
            "vector4",
        )
    }),
    ("reflect", |t| {
        let a = t.vary("vector3", V3[1]);
        let b = t.vary("vector3", V3[2]);
        (
            t.node(
                "reflect",
                "vector3",
                &[("in", "vector3", In::N(a)), ("normal", "vector3", In::N(b))],
            ),
            "vector3",
        )
    }),
    ("normalmap_float", |t| {
        let v = t.vary("vector3", V3[0]);
        let n = t.vary("vector3", V3[1]);
        let tg = t.vary("vector3", V3[2]);
        let b = t.vary("vector3", V3[3]);
        let s = t.coord("1,0");
        (
            t.node(
                "normalmap",
                "vector3",
                &[
                    ("in", "vector3", In::N(v)),
                    ("scale", "float", In::N(s)),
                    ("normal", "vector3", In::N(n)),
                    ("tangent", "vector3", In::N(tg)),
                    ("bitangent", "vector3", In::N(b)),
                ],
            ),
            "vector3",
        )
    }),
    ("modulo3", |t| {
        let a = t.vary("vector3", V3[0]);
        let b = t.vary("vector3", V3[3]);
        (
            t.node(
                "modulo",
                "vector3",
                &[("in1", "vector3", In::N(a)), ("in2", "vector3", In::N(b))],
            ),
            "vector3",
        )
    }),
];

/// Pixels (row, col) of an 8x8 bake that the expectations are for.
const PIXELS: [(usize, usize); 4] = [(0, 0), (2, 5), (5, 3), (7, 6)];

fn bake_ctx(row: usize, col: usize) -> ShadingContext {
    ShadingContext::bake((col as f32 + 0.5) / 8.0, 1.0 - (row as f32 + 0.5) / 8.0)
}

/// Oracle bits (f32 lanes) per case and pixel, from the 8x8 oracle bake of the document
/// that `write_bit_exact_doc` writes (/tmp/m/bit/bit.mtlx).
#[rustfmt::skip]
const BITS: &[(&str, [&[u32]; 4])] = &[
    ("dot4", [&[0x3ffb14f3], &[0x3f54e9fa], &[0x3e71a825], &[0xbf868681]]),
    ("normalize3", [&[0x3e12a866, 0xbf786eb6, 0xbe46eafd], &[0x3f57f9ef, 0xbf0962f4, 0xbc795a53], &[0x3f2c6c0b, 0xbf3d1e7e, 0xbccbe273], &[0x3f1fcd7c, 0xbd338db8, 0xbf47aec4]]),
    ("distance4", [&[0x40276d46], &[0x3fb064be], &[0x3fb351f0], &[0x402872fe]]),
    ("det44", [&[0x3f969f32], &[0x3fac292c], &[0xbb262bd4], &[0x3f4aa992]]),
    ("inv44_row1", [&[0xbf17b0cc, 0xbe4fc046, 0xbe282aec, 0xbf347d22], &[0x3d597fe5, 0xbf50b592, 0xbf90df7b, 0xbf515f89], &[0xc04dd3c1, 0xc0e356e1, 0x41b037c2, 0x4198c1d8], &[0xbfaeb1ab, 0xbedab69c, 0x3f5dc2e3, 0xbf1aced9]]),
    ("mul44_row2", [&[0x403a9fcb, 0x3f00b7ec, 0xc09df48f, 0x3ffc9081], &[0xbeccd4e8, 0x3f4d1677, 0xbf1c34aa, 0xbf0a84ca], &[0x3e167f64, 0x3e7c2926, 0xbf029462, 0xbed82ac8], &[0x3f37ea23, 0x3ea54793, 0xbf423979, 0xbe890adb]]),
    ("div44_row3", [&[0xb3000000, 0xb4000000, 0x3f800000, 0xb3800000], &[0x33000000, 0x00000000, 0x3f800001, 0x32800000], &[0x00000000, 0xb5100000, 0x3f7fffd0, 0xb6400000], &[0x34200000, 0x345c0000, 0x3f800002, 0x33000000]]),
    ("det33", [&[0x4117ebe0], &[0x3fd38954], &[0xbd1b13d4], &[0x3c716aa0]]),
    ("inv33_row0", [&[0xbe1b530d, 0xbf61fe38, 0x3e1287d5], &[0x40b18f42, 0x4120bb44, 0xc1cebe0b], &[0xc1a59713, 0x421600ca, 0x42299ba8], &[0xc0f88d7b, 0xc001fc60, 0x3efcce88]]),
    ("transformmatrix4", [&[0xbf61ea13, 0xbff23da0, 0x40534c67, 0x3ebb0eeb], &[0xbcb01b3c, 0x3d4e5fc8, 0xbea0ddd4, 0x3edb6bc8], &[0xbdbc814a, 0x3e01e92f, 0x3acad300, 0x3cd45770], &[0x3ed8c990, 0x3f40964e, 0x3f5cc900, 0xbef610a4]]),
    ("reflect", [&[0xc054f535, 0xbecc3520, 0x3fca20dc], &[0x3e3ed039, 0xbf9e5562, 0xbf306e8e], &[0x3de25f1d, 0xbef52c6b, 0x3f0c17f4], &[0xbd143c88, 0x3d921fd8, 0x3d9e3e06]]),
    ("normalmap_float", [&[0x3ea56f8b, 0x3ec3bbc3, 0xbf5d9efa], &[0x3d37178d, 0x3e9b9dbc, 0xbf739eda], &[0x3e29eb0b, 0x3ef44ff8, 0xbf5cedad], &[0x3f12d22a, 0x3ee1ea60, 0xbf30b137]]),
    ("modulo3", [&[0x3bfd7040, 0x3f4d4ae8, 0xbcc91ee0], &[0xbb609a00, 0xbe1fa3c4, 0xbd04b84b], &[0xbdbe70a0, 0xbe40384a, 0x3f124cce], &[0xbf30d47a, 0xbd580001, 0x3f5e199d]]),
];

#[test]
fn formula_orders_match_the_oracle_bit_for_bit() {
    let mut bad = vec![];
    for (name, f) in BIT_CASES {
        let text = bit_case(*f);
        let want = BITS.iter().find(|(n, _)| n == name).expect(name).1;
        for (k, (row, col)) in PIXELS.iter().enumerate() {
            let got = lanes(&eval_at(&text, false, &bake_ctx(*row, *col)));
            let bits: Vec<u32> = got.iter().map(|x| x.to_bits()).collect();
            if bits != want[k] {
                bad.push(format!(
                    "{name} at ({row}, {col}): got {bits:08x?}, oracle {:08x?}",
                    want[k]
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The document of the bit-exact cases (one output per case) must load and build; with
/// `MXJIT_BIT_DOC=/tmp/m/bit/bit.mtlx cargo test --test mxjit interp_math::bit_exact_doc` it is also
/// written out for the oracle.
#[test]
fn bit_exact_doc() {
    let mut body = String::new();
    let mut outs = String::new();
    for (name, f) in BIT_CASES {
        let mut t = Tree {
            xml: String::new(),
            k: 0,
        };
        let (last, ty) = f(&mut t);
        // Prefix the generated node names (`"t<digits>"`) with the case name.
        let mut xml = String::new();
        let mut rest = t.xml.as_str();
        while let Some(i) = rest.find("=\"t") {
            let digit = rest[i + 3..].starts_with(|c: char| c.is_ascii_digit());
            xml += &rest[..i + 2];
            if digit {
                xml += &format!("{name}_");
            }
            rest = &rest[i + 2..];
        }
        body += &xml;
        body += rest;
        outs += &format!("<output name=\"o_{name}\" type=\"{ty}\" nodename=\"{name}_{last}\"/>\n");
    }
    let text = format!(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n<nodegraph name=\"g\">\n{body}{outs}</nodegraph>\n</materialx>\n"
    );
    let doc = std::sync::Arc::new(
        mxjit::front::load_str(&text, "bit.mtlx", &Default::default()).unwrap(),
    );
    let lib = mxjit::library::Library::stdlib()
        .for_document(&doc)
        .unwrap();
    let g = mxjit::ir::build(&lib, &doc, &mxjit::ir::Request::All, &Default::default()).unwrap();
    assert_eq!(g.outputs.len(), BIT_CASES.len());
    if let Ok(path) = std::env::var("MXJIT_BIT_DOC") {
        std::fs::write(path, text).unwrap();
    }
}
