//! Interpreter tests for the conditional and logical nodes (src/interp/ops/conditional.rs):
//! the degenerate rows of docs/semantics.md, and ordinary values against the
//! reference.
//!
//! Reference values come from an oracle bake of the nodegraphs below (conditional.mtlx
//! (MaterialX 1.39.5 GLSL on llvmpipe, `mxref.py bake --size 1`); every case here is one
//! nodegraph of that document. These nodes only select, so the comparison is exact.

use crate::common::*;

// ---- reference cases (generated from the oracle bake) ----

const IFGREATER: &[Case] = &[
    (
        "ifgreater_float_0",
        "float",
        r#"<ifgreater name="n" type="float"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreater><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifgreater_float_1",
        "float",
        r#"<ifgreater name="n" type="float"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreater><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifgreater_float_2",
        "float",
        r#"<ifgreater name="n" type="float"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreater><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifgreater_integer_0",
        "integer",
        r#"<ifgreater name="n" type="integer"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreater><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifgreater_integer_1",
        "integer",
        r#"<ifgreater name="n" type="integer"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreater><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifgreater_integer_2",
        "integer",
        r#"<ifgreater name="n" type="integer"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreater><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifgreater_color3_0",
        "color3",
        r#"<ifgreater name="n" type="color3"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreater><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifgreater_color3_1",
        "color3",
        r#"<ifgreater name="n" type="color3"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreater><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifgreater_color3_2",
        "color3",
        r#"<ifgreater name="n" type="color3"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreater><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifgreater_color4_0",
        "color4",
        r#"<ifgreater name="n" type="color4"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreater><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifgreater_color4_1",
        "color4",
        r#"<ifgreater name="n" type="color4"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreater><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifgreater_color4_2",
        "color4",
        r#"<ifgreater name="n" type="color4"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreater><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifgreater_vector2_0",
        "vector2",
        r#"<ifgreater name="n" type="vector2"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreater><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifgreater_vector2_1",
        "vector2",
        r#"<ifgreater name="n" type="vector2"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreater><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifgreater_vector2_2",
        "vector2",
        r#"<ifgreater name="n" type="vector2"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreater><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifgreater_vector3_0",
        "vector3",
        r#"<ifgreater name="n" type="vector3"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreater><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifgreater_vector3_1",
        "vector3",
        r#"<ifgreater name="n" type="vector3"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreater><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifgreater_vector3_2",
        "vector3",
        r#"<ifgreater name="n" type="vector3"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreater><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifgreater_vector4_0",
        "vector4",
        r#"<ifgreater name="n" type="vector4"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreater><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifgreater_vector4_1",
        "vector4",
        r#"<ifgreater name="n" type="vector4"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreater><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifgreater_vector4_2",
        "vector4",
        r#"<ifgreater name="n" type="vector4"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreater><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifgreater_boolean_0",
        "boolean",
        r#"<ifgreater name="n" type="boolean"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/></ifgreater><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifgreater_boolean_1",
        "boolean",
        r#"<ifgreater name="n" type="boolean"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/></ifgreater><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifgreater_boolean_2",
        "boolean",
        r#"<ifgreater name="n" type="boolean"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/></ifgreater><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifgreater_floatI_0",
        "float",
        r#"<ifgreater name="n" type="float"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreater><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifgreater_floatI_1",
        "float",
        r#"<ifgreater name="n" type="float"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreater><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifgreater_floatI_2",
        "float",
        r#"<ifgreater name="n" type="float"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreater><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifgreater_integerI_0",
        "integer",
        r#"<ifgreater name="n" type="integer"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreater><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifgreater_integerI_1",
        "integer",
        r#"<ifgreater name="n" type="integer"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreater><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifgreater_integerI_2",
        "integer",
        r#"<ifgreater name="n" type="integer"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreater><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifgreater_color3I_0",
        "color3",
        r#"<ifgreater name="n" type="color3"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreater><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifgreater_color3I_1",
        "color3",
        r#"<ifgreater name="n" type="color3"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreater><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifgreater_color3I_2",
        "color3",
        r#"<ifgreater name="n" type="color3"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreater><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifgreater_color4I_0",
        "color4",
        r#"<ifgreater name="n" type="color4"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreater><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifgreater_color4I_1",
        "color4",
        r#"<ifgreater name="n" type="color4"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreater><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifgreater_color4I_2",
        "color4",
        r#"<ifgreater name="n" type="color4"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreater><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifgreater_vector2I_0",
        "vector2",
        r#"<ifgreater name="n" type="vector2"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreater><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifgreater_vector2I_1",
        "vector2",
        r#"<ifgreater name="n" type="vector2"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreater><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifgreater_vector2I_2",
        "vector2",
        r#"<ifgreater name="n" type="vector2"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreater><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifgreater_vector3I_0",
        "vector3",
        r#"<ifgreater name="n" type="vector3"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreater><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifgreater_vector3I_1",
        "vector3",
        r#"<ifgreater name="n" type="vector3"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreater><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifgreater_vector3I_2",
        "vector3",
        r#"<ifgreater name="n" type="vector3"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreater><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifgreater_vector4I_0",
        "vector4",
        r#"<ifgreater name="n" type="vector4"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreater><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifgreater_vector4I_1",
        "vector4",
        r#"<ifgreater name="n" type="vector4"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreater><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifgreater_vector4I_2",
        "vector4",
        r#"<ifgreater name="n" type="vector4"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreater><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifgreater_booleanI_0",
        "boolean",
        r#"<ifgreater name="n" type="boolean"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/></ifgreater><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifgreater_booleanI_1",
        "boolean",
        r#"<ifgreater name="n" type="boolean"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/></ifgreater><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifgreater_booleanI_2",
        "boolean",
        r#"<ifgreater name="n" type="boolean"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/></ifgreater><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
];
const IFGREATEREQ: &[Case] = &[
    (
        "ifgreatereq_float_0",
        "float",
        r#"<ifgreatereq name="n" type="float"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreatereq><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifgreatereq_float_1",
        "float",
        r#"<ifgreatereq name="n" type="float"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreatereq><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifgreatereq_float_2",
        "float",
        r#"<ifgreatereq name="n" type="float"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreatereq><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifgreatereq_integer_0",
        "integer",
        r#"<ifgreatereq name="n" type="integer"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreatereq><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifgreatereq_integer_1",
        "integer",
        r#"<ifgreatereq name="n" type="integer"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreatereq><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifgreatereq_integer_2",
        "integer",
        r#"<ifgreatereq name="n" type="integer"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreatereq><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifgreatereq_color3_0",
        "color3",
        r#"<ifgreatereq name="n" type="color3"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreatereq><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifgreatereq_color3_1",
        "color3",
        r#"<ifgreatereq name="n" type="color3"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreatereq><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifgreatereq_color3_2",
        "color3",
        r#"<ifgreatereq name="n" type="color3"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreatereq><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifgreatereq_color4_0",
        "color4",
        r#"<ifgreatereq name="n" type="color4"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreatereq><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifgreatereq_color4_1",
        "color4",
        r#"<ifgreatereq name="n" type="color4"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreatereq><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifgreatereq_color4_2",
        "color4",
        r#"<ifgreatereq name="n" type="color4"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreatereq><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifgreatereq_vector2_0",
        "vector2",
        r#"<ifgreatereq name="n" type="vector2"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreatereq><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifgreatereq_vector2_1",
        "vector2",
        r#"<ifgreatereq name="n" type="vector2"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreatereq><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifgreatereq_vector2_2",
        "vector2",
        r#"<ifgreatereq name="n" type="vector2"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreatereq><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifgreatereq_vector3_0",
        "vector3",
        r#"<ifgreatereq name="n" type="vector3"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreatereq><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifgreatereq_vector3_1",
        "vector3",
        r#"<ifgreatereq name="n" type="vector3"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreatereq><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifgreatereq_vector3_2",
        "vector3",
        r#"<ifgreatereq name="n" type="vector3"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreatereq><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifgreatereq_vector4_0",
        "vector4",
        r#"<ifgreatereq name="n" type="vector4"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreatereq><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifgreatereq_vector4_1",
        "vector4",
        r#"<ifgreatereq name="n" type="vector4"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreatereq><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifgreatereq_vector4_2",
        "vector4",
        r#"<ifgreatereq name="n" type="vector4"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreatereq><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifgreatereq_boolean_0",
        "boolean",
        r#"<ifgreatereq name="n" type="boolean"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/></ifgreatereq><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifgreatereq_boolean_1",
        "boolean",
        r#"<ifgreatereq name="n" type="boolean"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/></ifgreatereq><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifgreatereq_boolean_2",
        "boolean",
        r#"<ifgreatereq name="n" type="boolean"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/></ifgreatereq><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifgreatereq_floatI_0",
        "float",
        r#"<ifgreatereq name="n" type="float"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreatereq><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifgreatereq_floatI_1",
        "float",
        r#"<ifgreatereq name="n" type="float"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreatereq><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifgreatereq_floatI_2",
        "float",
        r#"<ifgreatereq name="n" type="float"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifgreatereq><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifgreatereq_integerI_0",
        "integer",
        r#"<ifgreatereq name="n" type="integer"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreatereq><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifgreatereq_integerI_1",
        "integer",
        r#"<ifgreatereq name="n" type="integer"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreatereq><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifgreatereq_integerI_2",
        "integer",
        r#"<ifgreatereq name="n" type="integer"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifgreatereq><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifgreatereq_color3I_0",
        "color3",
        r#"<ifgreatereq name="n" type="color3"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreatereq><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifgreatereq_color3I_1",
        "color3",
        r#"<ifgreatereq name="n" type="color3"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreatereq><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifgreatereq_color3I_2",
        "color3",
        r#"<ifgreatereq name="n" type="color3"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifgreatereq><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifgreatereq_color4I_0",
        "color4",
        r#"<ifgreatereq name="n" type="color4"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreatereq><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifgreatereq_color4I_1",
        "color4",
        r#"<ifgreatereq name="n" type="color4"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreatereq><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifgreatereq_color4I_2",
        "color4",
        r#"<ifgreatereq name="n" type="color4"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifgreatereq><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifgreatereq_vector2I_0",
        "vector2",
        r#"<ifgreatereq name="n" type="vector2"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreatereq><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifgreatereq_vector2I_1",
        "vector2",
        r#"<ifgreatereq name="n" type="vector2"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreatereq><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifgreatereq_vector2I_2",
        "vector2",
        r#"<ifgreatereq name="n" type="vector2"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifgreatereq><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifgreatereq_vector3I_0",
        "vector3",
        r#"<ifgreatereq name="n" type="vector3"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreatereq><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifgreatereq_vector3I_1",
        "vector3",
        r#"<ifgreatereq name="n" type="vector3"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreatereq><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifgreatereq_vector3I_2",
        "vector3",
        r#"<ifgreatereq name="n" type="vector3"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifgreatereq><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifgreatereq_vector4I_0",
        "vector4",
        r#"<ifgreatereq name="n" type="vector4"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreatereq><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifgreatereq_vector4I_1",
        "vector4",
        r#"<ifgreatereq name="n" type="vector4"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreatereq><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifgreatereq_vector4I_2",
        "vector4",
        r#"<ifgreatereq name="n" type="vector4"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifgreatereq><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifgreatereq_booleanI_0",
        "boolean",
        r#"<ifgreatereq name="n" type="boolean"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/></ifgreatereq><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifgreatereq_booleanI_1",
        "boolean",
        r#"<ifgreatereq name="n" type="boolean"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/></ifgreatereq><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifgreatereq_booleanI_2",
        "boolean",
        r#"<ifgreatereq name="n" type="boolean"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/></ifgreatereq><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
];
const IFEQUAL: &[Case] = &[
    (
        "ifequal_float_0",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifequal_float_1",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifequal_float_2",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifequal_integer_0",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifequal_integer_1",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifequal_integer_2",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifequal_color3_0",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifequal_color3_1",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifequal_color3_2",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifequal_color4_0",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifequal_color4_1",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifequal_color4_2",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifequal_vector2_0",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifequal_vector2_1",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifequal_vector2_2",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifequal_vector3_0",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifequal_vector3_1",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifequal_vector3_2",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifequal_vector4_0",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifequal_vector4_1",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifequal_vector4_2",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifequal_boolean_0",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="float" value="1.5"/><input name="value2" type="float" value="0.5"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifequal_boolean_1",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="float" value="0.5"/><input name="value2" type="float" value="0.5"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifequal_boolean_2",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="float" value="0.25"/><input name="value2" type="float" value="1.0"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifequal_floatI_0",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifequal_floatI_1",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifequal_floatI_2",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifequal_integerI_0",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifequal_integerI_1",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifequal_integerI_2",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifequal_color3I_0",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifequal_color3I_1",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifequal_color3I_2",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifequal_color4I_0",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifequal_color4I_1",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifequal_color4I_2",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifequal_vector2I_0",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifequal_vector2I_1",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifequal_vector2I_2",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifequal_vector3I_0",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifequal_vector3I_1",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifequal_vector3I_2",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifequal_vector4I_0",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifequal_vector4I_1",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifequal_vector4I_2",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifequal_booleanI_0",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="integer" value="3"/><input name="value2" type="integer" value="2"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifequal_booleanI_1",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="integer" value="2"/><input name="value2" type="integer" value="2"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifequal_booleanI_2",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="integer" value="-4"/><input name="value2" type="integer" value="1"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifequal_floatB_0",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifequal_floatB_1",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[-1.5],
    ),
    (
        "ifequal_floatB_2",
        "float",
        r#"<ifequal name="n" type="float"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/><input name="in1" type="float" value="0.25"/><input name="in2" type="float" value="-1.5"/></ifequal><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "ifequal_integerB_0",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifequal_integerB_1",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[-3.0],
    ),
    (
        "ifequal_integerB_2",
        "integer",
        r#"<ifequal name="n" type="integer"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/><input name="in1" type="integer" value="7"/><input name="in2" type="integer" value="-3"/></ifequal><output name="out" type="integer" nodename="n"/>"#,
        &[7.0],
    ),
    (
        "ifequal_color3B_0",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifequal_color3B_1",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.8, 0.7],
    ),
    (
        "ifequal_color3B_2",
        "color3",
        r#"<ifequal name="n" type="color3"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="color3" value="0.9, 0.8, 0.7"/></ifequal><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.2, 0.3],
    ),
    (
        "ifequal_color4B_0",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifequal_color4B_1",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 0.8, 0.7, 0.6],
    ),
    (
        "ifequal_color4B_2",
        "color4",
        r#"<ifequal name="n" type="color4"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/><input name="in1" type="color4" value="0.1, 0.2, 0.3, 0.4"/><input name="in2" type="color4" value="0.9, 0.8, 0.7, 0.6"/></ifequal><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "ifequal_vector2B_0",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifequal_vector2B_1",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.6],
    ),
    (
        "ifequal_vector2B_2",
        "vector2",
        r#"<ifequal name="n" type="vector2"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/><input name="in1" type="vector2" value="0.5, 0.6"/><input name="in2" type="vector2" value="-0.5, -0.6"/></ifequal><output name="out" type="vector2" nodename="n"/>"#,
        &[0.5, 0.6],
    ),
    (
        "ifequal_vector3B_0",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifequal_vector3B_1",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7],
    ),
    (
        "ifequal_vector3B_2",
        "vector3",
        r#"<ifequal name="n" type="vector3"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/><input name="in1" type="vector3" value="0.5, 0.6, 0.7"/><input name="in2" type="vector3" value="-0.5, -0.6, -0.7"/></ifequal><output name="out" type="vector3" nodename="n"/>"#,
        &[0.5, 0.6, 0.7],
    ),
    (
        "ifequal_vector4B_0",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifequal_vector4B_1",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.6, -0.7, -0.8],
    ),
    (
        "ifequal_vector4B_2",
        "vector4",
        r#"<ifequal name="n" type="vector4"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/><input name="in1" type="vector4" value="0.5, 0.6, 0.7, 0.8"/><input name="in2" type="vector4" value="-0.5, -0.6, -0.7, -0.8"/></ifequal><output name="out" type="vector4" nodename="n"/>"#,
        &[0.5, 0.6, 0.7, 0.8],
    ),
    (
        "ifequal_booleanB_0",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="true"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifequal_booleanB_1",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="boolean" value="true"/><input name="value2" type="boolean" value="false"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "ifequal_booleanB_2",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="false"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "ifequal_booleanB_3",
        "boolean",
        r#"<ifequal name="n" type="boolean"><input name="value1" type="boolean" value="false"/><input name="value2" type="boolean" value="true"/></ifequal><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
];
const SWITCH: &[Case] = &[
    (
        "switch_float_0",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="-2.0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[1.25],
    ),
    (
        "switch_float_1",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="0.0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[1.25],
    ),
    (
        "switch_float_2",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="0.5"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[1.25],
    ),
    (
        "switch_float_3",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="1.0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[2.25],
    ),
    (
        "switch_float_4",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="2.7"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[3.25],
    ),
    (
        "switch_float_5",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="5.0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[6.25],
    ),
    (
        "switch_float_6",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="8.99"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[9.25],
    ),
    (
        "switch_float_7",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="9.0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[10.25],
    ),
    (
        "switch_float_8",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="9.5"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[10.25],
    ),
    (
        "switch_float_9",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="10.0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "switch_float_10",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="float" value="12.0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "switch_floatI_0",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="-5"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[1.25],
    ),
    (
        "switch_floatI_1",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="0"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[1.25],
    ),
    (
        "switch_floatI_2",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="1"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[2.25],
    ),
    (
        "switch_floatI_3",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="2"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[3.25],
    ),
    (
        "switch_floatI_4",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="6"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[7.25],
    ),
    (
        "switch_floatI_5",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="9"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[10.25],
    ),
    (
        "switch_floatI_6",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="10"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "switch_floatI_7",
        "float",
        r#"<switch name="n" type="float"><input name="in1" type="float" value="1.25"/><input name="in2" type="float" value="2.25"/><input name="in3" type="float" value="3.25"/><input name="in4" type="float" value="4.25"/><input name="in5" type="float" value="5.25"/><input name="in6" type="float" value="6.25"/><input name="in7" type="float" value="7.25"/><input name="in8" type="float" value="8.25"/><input name="in9" type="float" value="9.25"/><input name="in10" type="float" value="10.25"/><input name="which" type="integer" value="11"/></switch><output name="out" type="float" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "switch_color3_0",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="-2.0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[1.1, 1.2, 1.3],
    ),
    (
        "switch_color3_1",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="0.0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[1.1, 1.2, 1.3],
    ),
    (
        "switch_color3_2",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="0.5"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[1.1, 1.2, 1.3],
    ),
    (
        "switch_color3_3",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="1.0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[2.1, 2.2, 2.3],
    ),
    (
        "switch_color3_4",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="2.7"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[3.1, 3.2, 3.3],
    ),
    (
        "switch_color3_5",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="5.0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[6.1, 6.2, 6.3],
    ),
    (
        "switch_color3_6",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="8.99"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[9.1, 9.2, 9.3],
    ),
    (
        "switch_color3_7",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="9.0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[10.1, 10.2, 10.3],
    ),
    (
        "switch_color3_8",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="9.5"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[10.1, 10.2, 10.3],
    ),
    (
        "switch_color3_9",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="10.0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_color3_10",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="float" value="12.0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_color3I_0",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="-5"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[1.1, 1.2, 1.3],
    ),
    (
        "switch_color3I_1",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="0"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[1.1, 1.2, 1.3],
    ),
    (
        "switch_color3I_2",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="1"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[2.1, 2.2, 2.3],
    ),
    (
        "switch_color3I_3",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="2"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[3.1, 3.2, 3.3],
    ),
    (
        "switch_color3I_4",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="6"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[7.1, 7.2, 7.3],
    ),
    (
        "switch_color3I_5",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="9"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[10.1, 10.2, 10.3],
    ),
    (
        "switch_color3I_6",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="10"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_color3I_7",
        "color3",
        r#"<switch name="n" type="color3"><input name="in1" type="color3" value="1.1, 1.2, 1.3"/><input name="in2" type="color3" value="2.1, 2.2, 2.3"/><input name="in3" type="color3" value="3.1, 3.2, 3.3"/><input name="in4" type="color3" value="4.1, 4.2, 4.3"/><input name="in5" type="color3" value="5.1, 5.2, 5.3"/><input name="in6" type="color3" value="6.1, 6.2, 6.3"/><input name="in7" type="color3" value="7.1, 7.2, 7.3"/><input name="in8" type="color3" value="8.1, 8.2, 8.3"/><input name="in9" type="color3" value="9.1, 9.2, 9.3"/><input name="in10" type="color3" value="10.1, 10.2, 10.3"/><input name="which" type="integer" value="11"/></switch><output name="out" type="color3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_color4_0",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="-2.0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[1.1, 1.2, 1.3, 1.4],
    ),
    (
        "switch_color4_1",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="0.0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[1.1, 1.2, 1.3, 1.4],
    ),
    (
        "switch_color4_2",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="0.5"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[1.1, 1.2, 1.3, 1.4],
    ),
    (
        "switch_color4_3",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="1.0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[2.1, 2.2, 2.3, 2.4],
    ),
    (
        "switch_color4_4",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="2.7"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[3.1, 3.2, 3.3, 3.4],
    ),
    (
        "switch_color4_5",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="5.0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[6.1, 6.2, 6.3, 6.4],
    ),
    (
        "switch_color4_6",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="8.99"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[9.1, 9.2, 9.3, 9.4],
    ),
    (
        "switch_color4_7",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="9.0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[10.1, 10.2, 10.3, 10.4],
    ),
    (
        "switch_color4_8",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="9.5"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[10.1, 10.2, 10.3, 10.4],
    ),
    (
        "switch_color4_9",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="10.0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
    (
        "switch_color4_10",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="float" value="12.0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
    (
        "switch_color4I_0",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="-5"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[1.1, 1.2, 1.3, 1.4],
    ),
    (
        "switch_color4I_1",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="0"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[1.1, 1.2, 1.3, 1.4],
    ),
    (
        "switch_color4I_2",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="1"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[2.1, 2.2, 2.3, 2.4],
    ),
    (
        "switch_color4I_3",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="2"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[3.1, 3.2, 3.3, 3.4],
    ),
    (
        "switch_color4I_4",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="6"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[7.1, 7.2, 7.3, 7.4],
    ),
    (
        "switch_color4I_5",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="9"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[10.1, 10.2, 10.3, 10.4],
    ),
    (
        "switch_color4I_6",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="10"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
    (
        "switch_color4I_7",
        "color4",
        r#"<switch name="n" type="color4"><input name="in1" type="color4" value="1.1, 1.2, 1.3, 1.4"/><input name="in2" type="color4" value="2.1, 2.2, 2.3, 2.4"/><input name="in3" type="color4" value="3.1, 3.2, 3.3, 3.4"/><input name="in4" type="color4" value="4.1, 4.2, 4.3, 4.4"/><input name="in5" type="color4" value="5.1, 5.2, 5.3, 5.4"/><input name="in6" type="color4" value="6.1, 6.2, 6.3, 6.4"/><input name="in7" type="color4" value="7.1, 7.2, 7.3, 7.4"/><input name="in8" type="color4" value="8.1, 8.2, 8.3, 8.4"/><input name="in9" type="color4" value="9.1, 9.2, 9.3, 9.4"/><input name="in10" type="color4" value="10.1, 10.2, 10.3, 10.4"/><input name="which" type="integer" value="11"/></switch><output name="out" type="color4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
    (
        "switch_vector2_0",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="-2.0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[1.5, 1.6],
    ),
    (
        "switch_vector2_1",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="0.0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[1.5, 1.6],
    ),
    (
        "switch_vector2_2",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="0.5"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[1.5, 1.6],
    ),
    (
        "switch_vector2_3",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="1.0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[2.5, 2.6],
    ),
    (
        "switch_vector2_4",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="2.7"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[3.5, 3.6],
    ),
    (
        "switch_vector2_5",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="5.0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[6.5, 6.6],
    ),
    (
        "switch_vector2_6",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="8.99"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[9.5, 9.6],
    ),
    (
        "switch_vector2_7",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="9.0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[10.5, 10.6],
    ),
    (
        "switch_vector2_8",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="9.5"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[10.5, 10.6],
    ),
    (
        "switch_vector2_9",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="10.0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[0.0, 0.0],
    ),
    (
        "switch_vector2_10",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="float" value="12.0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[0.0, 0.0],
    ),
    (
        "switch_vector2I_0",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="-5"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[1.5, 1.6],
    ),
    (
        "switch_vector2I_1",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="0"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[1.5, 1.6],
    ),
    (
        "switch_vector2I_2",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="1"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[2.5, 2.6],
    ),
    (
        "switch_vector2I_3",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="2"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[3.5, 3.6],
    ),
    (
        "switch_vector2I_4",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="6"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[7.5, 7.6],
    ),
    (
        "switch_vector2I_5",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="9"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[10.5, 10.6],
    ),
    (
        "switch_vector2I_6",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="10"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[0.0, 0.0],
    ),
    (
        "switch_vector2I_7",
        "vector2",
        r#"<switch name="n" type="vector2"><input name="in1" type="vector2" value="1.5, 1.6"/><input name="in2" type="vector2" value="2.5, 2.6"/><input name="in3" type="vector2" value="3.5, 3.6"/><input name="in4" type="vector2" value="4.5, 4.6"/><input name="in5" type="vector2" value="5.5, 5.6"/><input name="in6" type="vector2" value="6.5, 6.6"/><input name="in7" type="vector2" value="7.5, 7.6"/><input name="in8" type="vector2" value="8.5, 8.6"/><input name="in9" type="vector2" value="9.5, 9.6"/><input name="in10" type="vector2" value="10.5, 10.6"/><input name="which" type="integer" value="11"/></switch><output name="out" type="vector2" nodename="n"/>"#,
        &[0.0, 0.0],
    ),
    (
        "switch_vector3_0",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="-2.0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[1.5, 1.6, 1.7],
    ),
    (
        "switch_vector3_1",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="0.0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[1.5, 1.6, 1.7],
    ),
    (
        "switch_vector3_2",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="0.5"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[1.5, 1.6, 1.7],
    ),
    (
        "switch_vector3_3",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="1.0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[2.5, 2.6, 2.7],
    ),
    (
        "switch_vector3_4",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="2.7"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[3.5, 3.6, 3.7],
    ),
    (
        "switch_vector3_5",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="5.0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[6.5, 6.6, 6.7],
    ),
    (
        "switch_vector3_6",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="8.99"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[9.5, 9.6, 9.7],
    ),
    (
        "switch_vector3_7",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="9.0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[10.5, 10.6, 10.7],
    ),
    (
        "switch_vector3_8",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="9.5"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[10.5, 10.6, 10.7],
    ),
    (
        "switch_vector3_9",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="10.0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_vector3_10",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="float" value="12.0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_vector3I_0",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="-5"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[1.5, 1.6, 1.7],
    ),
    (
        "switch_vector3I_1",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="0"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[1.5, 1.6, 1.7],
    ),
    (
        "switch_vector3I_2",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="1"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[2.5, 2.6, 2.7],
    ),
    (
        "switch_vector3I_3",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="2"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[3.5, 3.6, 3.7],
    ),
    (
        "switch_vector3I_4",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="6"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[7.5, 7.6, 7.7],
    ),
    (
        "switch_vector3I_5",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="9"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[10.5, 10.6, 10.7],
    ),
    (
        "switch_vector3I_6",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="10"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_vector3I_7",
        "vector3",
        r#"<switch name="n" type="vector3"><input name="in1" type="vector3" value="1.5, 1.6, 1.7"/><input name="in2" type="vector3" value="2.5, 2.6, 2.7"/><input name="in3" type="vector3" value="3.5, 3.6, 3.7"/><input name="in4" type="vector3" value="4.5, 4.6, 4.7"/><input name="in5" type="vector3" value="5.5, 5.6, 5.7"/><input name="in6" type="vector3" value="6.5, 6.6, 6.7"/><input name="in7" type="vector3" value="7.5, 7.6, 7.7"/><input name="in8" type="vector3" value="8.5, 8.6, 8.7"/><input name="in9" type="vector3" value="9.5, 9.6, 9.7"/><input name="in10" type="vector3" value="10.5, 10.6, 10.7"/><input name="which" type="integer" value="11"/></switch><output name="out" type="vector3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "switch_vector4_0",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="-2.0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[1.5, 1.6, 1.7, 1.8],
    ),
    (
        "switch_vector4_1",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="0.0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[1.5, 1.6, 1.7, 1.8],
    ),
    (
        "switch_vector4_2",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="0.5"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[1.5, 1.6, 1.7, 1.8],
    ),
    (
        "switch_vector4_3",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="1.0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[2.5, 2.6, 2.7, 2.8],
    ),
    (
        "switch_vector4_4",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="2.7"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[3.5, 3.6, 3.7, 3.8],
    ),
    (
        "switch_vector4_5",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="5.0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[6.5, 6.6, 6.7, 6.8],
    ),
    (
        "switch_vector4_6",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="8.99"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[9.5, 9.6, 9.7, 9.8],
    ),
    (
        "switch_vector4_7",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="9.0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[10.5, 10.6, 10.7, 10.8],
    ),
    (
        "switch_vector4_8",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="9.5"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[10.5, 10.6, 10.7, 10.8],
    ),
    (
        "switch_vector4_9",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="10.0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
    (
        "switch_vector4_10",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="float" value="12.0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
    (
        "switch_vector4I_0",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="-5"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[1.5, 1.6, 1.7, 1.8],
    ),
    (
        "switch_vector4I_1",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="0"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[1.5, 1.6, 1.7, 1.8],
    ),
    (
        "switch_vector4I_2",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="1"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[2.5, 2.6, 2.7, 2.8],
    ),
    (
        "switch_vector4I_3",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="2"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[3.5, 3.6, 3.7, 3.8],
    ),
    (
        "switch_vector4I_4",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="6"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[7.5, 7.6, 7.7, 7.8],
    ),
    (
        "switch_vector4I_5",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="9"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[10.5, 10.6, 10.7, 10.8],
    ),
    (
        "switch_vector4I_6",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="10"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
    (
        "switch_vector4I_7",
        "vector4",
        r#"<switch name="n" type="vector4"><input name="in1" type="vector4" value="1.5, 1.6, 1.7, 1.8"/><input name="in2" type="vector4" value="2.5, 2.6, 2.7, 2.8"/><input name="in3" type="vector4" value="3.5, 3.6, 3.7, 3.8"/><input name="in4" type="vector4" value="4.5, 4.6, 4.7, 4.8"/><input name="in5" type="vector4" value="5.5, 5.6, 5.7, 5.8"/><input name="in6" type="vector4" value="6.5, 6.6, 6.7, 6.8"/><input name="in7" type="vector4" value="7.5, 7.6, 7.7, 7.8"/><input name="in8" type="vector4" value="8.5, 8.6, 8.7, 8.8"/><input name="in9" type="vector4" value="9.5, 9.6, 9.7, 9.8"/><input name="in10" type="vector4" value="10.5, 10.6, 10.7, 10.8"/><input name="which" type="integer" value="11"/></switch><output name="out" type="vector4" nodename="n"/>"#,
        &[0.0, 0.0, 0.0, 0.0],
    ),
];
const LOGICAL: &[Case] = &[
    (
        "and_00",
        "boolean",
        r#"<and name="n" type="boolean"><input name="in1" type="boolean" value="false"/><input name="in2" type="boolean" value="false"/></and><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "and_01",
        "boolean",
        r#"<and name="n" type="boolean"><input name="in1" type="boolean" value="false"/><input name="in2" type="boolean" value="true"/></and><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "and_10",
        "boolean",
        r#"<and name="n" type="boolean"><input name="in1" type="boolean" value="true"/><input name="in2" type="boolean" value="false"/></and><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "and_11",
        "boolean",
        r#"<and name="n" type="boolean"><input name="in1" type="boolean" value="true"/><input name="in2" type="boolean" value="true"/></and><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "or_00",
        "boolean",
        r#"<or name="n" type="boolean"><input name="in1" type="boolean" value="false"/><input name="in2" type="boolean" value="false"/></or><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "or_01",
        "boolean",
        r#"<or name="n" type="boolean"><input name="in1" type="boolean" value="false"/><input name="in2" type="boolean" value="true"/></or><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "or_10",
        "boolean",
        r#"<or name="n" type="boolean"><input name="in1" type="boolean" value="true"/><input name="in2" type="boolean" value="false"/></or><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "or_11",
        "boolean",
        r#"<or name="n" type="boolean"><input name="in1" type="boolean" value="true"/><input name="in2" type="boolean" value="true"/></or><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "xor_00",
        "boolean",
        r#"<xor name="n" type="boolean"><input name="in1" type="boolean" value="false"/><input name="in2" type="boolean" value="false"/></xor><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "xor_01",
        "boolean",
        r#"<xor name="n" type="boolean"><input name="in1" type="boolean" value="false"/><input name="in2" type="boolean" value="true"/></xor><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "xor_10",
        "boolean",
        r#"<xor name="n" type="boolean"><input name="in1" type="boolean" value="true"/><input name="in2" type="boolean" value="false"/></xor><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "xor_11",
        "boolean",
        r#"<xor name="n" type="boolean"><input name="in1" type="boolean" value="true"/><input name="in2" type="boolean" value="true"/></xor><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "not_0",
        "boolean",
        r#"<not name="n" type="boolean"><input name="in" type="boolean" value="false"/></not><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "not_1",
        "boolean",
        r#"<not name="n" type="boolean"><input name="in" type="boolean" value="true"/></not><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
];

// ---- ordinary values against the reference ----

#[test]
fn ifgreater_reference() {
    oracle(IFGREATER, 0.0);
}

#[test]
fn ifgreatereq_reference() {
    oracle(IFGREATEREQ, 0.0);
}

#[test]
fn ifequal_reference() {
    oracle(IFEQUAL, 0.0);
}

#[test]
fn switch_reference() {
    oracle(SWITCH, 0.0);
}

#[test]
fn logical_reference() {
    oracle(LOGICAL, 0.0);
}

// ---- matrices (not renderable by the reference: selection is exact) ----

fn m33(k: usize) -> String {
    (0..9)
        .map(|i| format!("{}", (k * 10 + i) as f64 * 0.5))
        .collect::<Vec<_>>()
        .join(", ")
}

fn m33_lanes(k: usize) -> Vec<f64> {
    (0..9).map(|i| (k * 10 + i) as f64 * 0.5).collect()
}

#[test]
fn conditionals_select_matrices() {
    for (cat, sel, v1, v2, first) in [
        ("ifgreater", "float", "2", "1", true),
        ("ifgreater", "integer", "1", "1", false),
        ("ifgreatereq", "float", "1", "1", true),
        ("ifgreatereq", "integer", "0", "1", false),
        ("ifequal", "float", "1", "1", true),
        ("ifequal", "integer", "2", "1", false),
        ("ifequal", "boolean", "true", "true", true),
    ] {
        for (ty, n) in [("matrix33", 9), ("matrix44", 16)] {
            let m = |k: usize| {
                (0..n)
                    .map(|i| format!("{}", k * 100 + i))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let body = format!(
                r#"<{cat} name="n" type="{ty}"><input name="value1" type="{sel}" value="{v1}"/><input name="value2" type="{sel}" value="{v2}"/><input name="in1" type="{ty}" value="{}"/><input name="in2" type="{ty}" value="{}"/></{cat}><output name="out" type="{ty}" nodename="n"/>"#,
                m(1),
                m(2)
            );
            let k = if first { 1 } else { 2 };
            let want: Vec<f64> = (0..n).map(|i| (k * 100 + i) as f64).collect();
            exact(&body, &want);
        }
    }
}

#[test]
fn switch_selects_matrices() {
    for (wt, w, k) in [("float", "3.5", 4), ("integer", "7", 8), ("float", "-1", 1)] {
        let ins: String = (1..=10)
            .map(|k| {
                format!(
                    r#"<input name="in{k}" type="matrix33" value="{}"/>"#,
                    m33(k)
                )
            })
            .collect();
        let body = format!(
            r#"<switch name="n" type="matrix33">{ins}<input name="which" type="{wt}" value="{w}"/></switch><output name="out" type="matrix33" nodename="n"/>"#
        );
        exact(&body, &m33_lanes(k));
    }
}

// ---- docs/semantics.md ----

fn cond(cat: &str, ty: &str, sel: &str, v1: &str, v2: &str) -> String {
    let (a, b) = match ty {
        "float" => ("1", "2"),
        "integer" => ("1", "2"),
        _ => ("1, 1, 1", "2, 2, 2"),
    };
    let ins = if ty == "boolean" {
        String::new()
    } else {
        format!(
            r#"<input name="in1" type="{ty}" value="{a}"/><input name="in2" type="{ty}" value="{b}"/>"#
        )
    };
    format!(
        r#"<{cat} name="n" type="{ty}"><input name="value1" type="{sel}" value="{v1}"/><input name="value2" type="{sel}" value="{v2}"/>{ins}</{cat}><output name="out" type="{ty}" nodename="n"/>"#
    )
}

#[test]
fn nan_selector_takes_in2() {
    // Reference (oracle, NaN from 0/0): ifgreater(NaN, 0), ifgreater(0, NaN) and
    // ifequal(NaN, NaN) all give in2.
    for cat in ["ifgreater", "ifgreatereq", "ifequal"] {
        for (v1, v2) in [("NaN", "0"), ("0", "NaN"), ("NaN", "NaN")] {
            exact(&cond(cat, "float", "float", v1, v2), &[2.0]);
            exact(&cond(cat, "color3", "float", v1, v2), &[2.0, 2.0, 2.0]);
            exact(&cond(cat, "integer", "float", v1, v2), &[2.0]);
            exact(&cond(cat, "boolean", "float", v1, v2), &[0.0]);
        }
    }
}

#[test]
fn signed_zeros_and_infinities_compare_as_ieee() {
    exact(&cond("ifequal", "float", "float", "-0", "0"), &[1.0]);
    exact(&cond("ifgreater", "float", "float", "-0", "0"), &[2.0]);
    exact(&cond("ifgreatereq", "float", "float", "-0", "0"), &[1.0]);
    exact(
        &cond("ifgreater", "float", "float", "inf", "3.4e38"),
        &[1.0],
    );
    exact(&cond("ifequal", "float", "float", "inf", "inf"), &[1.0]);
    exact(
        &cond("ifgreater", "float", "float", "-inf", "-3.4e38"),
        &[2.0],
    );
}

#[test]
fn integer_selectors_compare_exactly() {
    exact(
        &cond("ifgreater", "float", "integer", "2147483647", "-2147483648"),
        &[1.0],
    );
    exact(
        &cond("ifgreater", "float", "integer", "-2147483648", "2147483647"),
        &[2.0],
    );
    exact(
        &cond("ifequal", "float", "integer", "16777217", "16777216"),
        &[2.0],
    );
    exact(
        &cond("ifgreatereq", "boolean", "integer", "16777217", "16777216"),
        &[1.0],
    );
}

fn switch_doc(wt: &str, w: &str) -> String {
    let ins: String = (1..=10)
        .map(|k| format!(r#"<input name="in{k}" type="vector2" value="{k}, -{k}"/>"#))
        .collect();
    format!(
        r#"<switch name="n" type="vector2">{ins}<input name="which" type="{wt}" value="{w}"/></switch><output name="out" type="vector2" nodename="n"/>"#
    )
}

fn sel(k: u32) -> [f64; 2] {
    if k == 0 {
        [0.0, 0.0]
    } else {
        [k as f64, -(k as f64)]
    }
}

#[test]
fn switch_below_one_takes_in1() {
    for w in ["0.999", "0", "-0", "-5", "-inf", "-3.4e38"] {
        exact(&switch_doc("float", w), &sel(1));
    }
    for w in ["0", "-1", "-2147483648"] {
        exact(&switch_doc("integer", w), &sel(1));
    }
}

#[test]
fn switch_fractional_which_takes_the_floor() {
    for (w, k) in [("1", 2), ("1.999", 2), ("2.5", 3), ("9", 10), ("9.999", 10)] {
        exact(&switch_doc("float", w), &sel(k));
    }
}

#[test]
fn switch_ten_or_more_gives_zero() {
    // Reference (oracle): which = +inf gives 0.
    for w in ["10", "10.5", "1e9", "inf"] {
        exact(&switch_doc("float", w), &sel(0));
    }
    for w in ["10", "11", "2147483647"] {
        exact(&switch_doc("integer", w), &sel(0));
    }
}

#[test]
fn switch_nan_gives_zero() {
    // Reference (oracle, NaN from 0/0): 0.
    exact(&switch_doc("float", "NaN"), &sel(0));
}
