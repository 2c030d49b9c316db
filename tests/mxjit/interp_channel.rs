//! Interpreter tests for the channel nodes (src/interp/ops/channel.rs): the degenerate rows
//! of docs/semantics.md, and ordinary values against the reference.
//!
//! Reference values come from an oracle bake of the nodegraphs below (MaterialX 1.39.5 GLSL on llvmpipe, `mxref.py bake --size 1`); every case here is one nodegraph of
//! that document (the reference bakes a surface shader as its colour). These nodes only move
//! channels (and convert integers and booleans), so the comparison is exact.

use crate::common::*;

// ---- reference cases (generated from the oracle bake) ----

const EXTRACT: &[Case] = &[
    (
        "extract_color3_0",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="color3" value="0.1, 0.25, 0.9"/><input name="index" type="integer" value="0"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[0.1],
    ),
    (
        "extract_color3_1",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="color3" value="0.1, 0.25, 0.9"/><input name="index" type="integer" value="1"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "extract_color3_2",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="color3" value="0.1, 0.25, 0.9"/><input name="index" type="integer" value="2"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[0.9],
    ),
    (
        "extract_color4_0",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/><input name="index" type="integer" value="0"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[0.1],
    ),
    (
        "extract_color4_1",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/><input name="index" type="integer" value="1"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[0.25],
    ),
    (
        "extract_color4_2",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/><input name="index" type="integer" value="2"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[0.9],
    ),
    (
        "extract_color4_3",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/><input name="index" type="integer" value="3"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[0.45],
    ),
    (
        "extract_vector2_0",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector2" value="1.5, -2.25"/><input name="index" type="integer" value="0"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[1.5],
    ),
    (
        "extract_vector2_1",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector2" value="1.5, -2.25"/><input name="index" type="integer" value="1"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[-2.25],
    ),
    (
        "extract_vector3_0",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/><input name="index" type="integer" value="0"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[1.5],
    ),
    (
        "extract_vector3_1",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/><input name="index" type="integer" value="1"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[-2.25],
    ),
    (
        "extract_vector3_2",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/><input name="index" type="integer" value="2"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[3.125],
    ),
    (
        "extract_vector4_0",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/><input name="index" type="integer" value="0"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[1.5],
    ),
    (
        "extract_vector4_1",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/><input name="index" type="integer" value="1"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[-2.25],
    ),
    (
        "extract_vector4_2",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/><input name="index" type="integer" value="2"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[3.125],
    ),
    (
        "extract_vector4_3",
        "float",
        r#"<extract name="n" type="float"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/><input name="index" type="integer" value="3"/></extract><output name="out" type="float" nodename="n"/>"#,
        &[-0.75],
    ),
    (
        "extract_matrix33_0",
        "vector3",
        r#"<extract name="n" type="vector3"><input name="in" type="matrix33" value="1, 2, 3, 4, 5, 6, 7, 8, 9.5"/><input name="index" type="integer" value="0"/></extract><output name="out" type="vector3" nodename="n"/>"#,
        &[1.0, 2.0, 3.0],
    ),
    (
        "extract_matrix33_1",
        "vector3",
        r#"<extract name="n" type="vector3"><input name="in" type="matrix33" value="1, 2, 3, 4, 5, 6, 7, 8, 9.5"/><input name="index" type="integer" value="1"/></extract><output name="out" type="vector3" nodename="n"/>"#,
        &[4.0, 5.0, 6.0],
    ),
    (
        "extract_matrix33_2",
        "vector3",
        r#"<extract name="n" type="vector3"><input name="in" type="matrix33" value="1, 2, 3, 4, 5, 6, 7, 8, 9.5"/><input name="index" type="integer" value="2"/></extract><output name="out" type="vector3" nodename="n"/>"#,
        &[7.0, 8.0, 9.5],
    ),
    (
        "extract_matrix44_0",
        "vector4",
        r#"<extract name="n" type="vector4"><input name="in" type="matrix44" value="1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.5"/><input name="index" type="integer" value="0"/></extract><output name="out" type="vector4" nodename="n"/>"#,
        &[1.0, 2.0, 3.0, 4.0],
    ),
    (
        "extract_matrix44_1",
        "vector4",
        r#"<extract name="n" type="vector4"><input name="in" type="matrix44" value="1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.5"/><input name="index" type="integer" value="1"/></extract><output name="out" type="vector4" nodename="n"/>"#,
        &[5.0, 6.0, 7.0, 8.0],
    ),
    (
        "extract_matrix44_2",
        "vector4",
        r#"<extract name="n" type="vector4"><input name="in" type="matrix44" value="1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.5"/><input name="index" type="integer" value="2"/></extract><output name="out" type="vector4" nodename="n"/>"#,
        &[9.0, 10.0, 11.0, 12.0],
    ),
    (
        "extract_matrix44_3",
        "vector4",
        r#"<extract name="n" type="vector4"><input name="in" type="matrix44" value="1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.5"/><input name="index" type="integer" value="3"/></extract><output name="out" type="vector4" nodename="n"/>"#,
        &[13.0, 14.0, 15.0, 16.5],
    ),
];
const CONVERT: &[Case] = &[
    (
        "convert_float_color3",
        "color3",
        r#"<convert name="n" type="color3"><input name="in" type="float" value="0.35"/></convert><output name="out" type="color3" nodename="n"/>"#,
        &[0.35, 0.35, 0.35],
    ),
    (
        "convert_float_color4",
        "color4",
        r#"<convert name="n" type="color4"><input name="in" type="float" value="0.35"/></convert><output name="out" type="color4" nodename="n"/>"#,
        &[0.35, 0.35, 0.35, 0.35],
    ),
    (
        "convert_float_vector2",
        "vector2",
        r#"<convert name="n" type="vector2"><input name="in" type="float" value="0.35"/></convert><output name="out" type="vector2" nodename="n"/>"#,
        &[0.35, 0.35],
    ),
    (
        "convert_float_vector3",
        "vector3",
        r#"<convert name="n" type="vector3"><input name="in" type="float" value="0.35"/></convert><output name="out" type="vector3" nodename="n"/>"#,
        &[0.35, 0.35, 0.35],
    ),
    (
        "convert_float_vector4",
        "vector4",
        r#"<convert name="n" type="vector4"><input name="in" type="float" value="0.35"/></convert><output name="out" type="vector4" nodename="n"/>"#,
        &[0.35, 0.35, 0.35, 0.35],
    ),
    (
        "convert_color3_color4",
        "color4",
        r#"<convert name="n" type="color4"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></convert><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.25, 0.9, 1.0],
    ),
    (
        "convert_color3_vector2",
        "vector2",
        r#"<convert name="n" type="vector2"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></convert><output name="out" type="vector2" nodename="n"/>"#,
        &[0.1, 0.25],
    ),
    (
        "convert_color3_vector3",
        "vector3",
        r#"<convert name="n" type="vector3"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></convert><output name="out" type="vector3" nodename="n"/>"#,
        &[0.1, 0.25, 0.9],
    ),
    (
        "convert_color3_vector4",
        "vector4",
        r#"<convert name="n" type="vector4"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></convert><output name="out" type="vector4" nodename="n"/>"#,
        &[0.1, 0.25, 0.9, 1.0],
    ),
    (
        "convert_color4_color3",
        "color3",
        r#"<convert name="n" type="color3"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></convert><output name="out" type="color3" nodename="n"/>"#,
        &[0.1, 0.25, 0.9],
    ),
    (
        "convert_color4_vector2",
        "vector2",
        r#"<convert name="n" type="vector2"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></convert><output name="out" type="vector2" nodename="n"/>"#,
        &[0.1, 0.25],
    ),
    (
        "convert_color4_vector3",
        "vector3",
        r#"<convert name="n" type="vector3"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></convert><output name="out" type="vector3" nodename="n"/>"#,
        &[0.1, 0.25, 0.9],
    ),
    (
        "convert_color4_vector4",
        "vector4",
        r#"<convert name="n" type="vector4"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></convert><output name="out" type="vector4" nodename="n"/>"#,
        &[0.1, 0.25, 0.9, 0.45],
    ),
    (
        "convert_vector2_color3",
        "color3",
        r#"<convert name="n" type="color3"><input name="in" type="vector2" value="1.5, -2.25"/></convert><output name="out" type="color3" nodename="n"/>"#,
        &[1.5, -2.25, 0.0],
    ),
    (
        "convert_vector2_color4",
        "color4",
        r#"<convert name="n" type="color4"><input name="in" type="vector2" value="1.5, -2.25"/></convert><output name="out" type="color4" nodename="n"/>"#,
        &[1.5, -2.25, 0.0, 1.0],
    ),
    (
        "convert_vector2_vector3",
        "vector3",
        r#"<convert name="n" type="vector3"><input name="in" type="vector2" value="1.5, -2.25"/></convert><output name="out" type="vector3" nodename="n"/>"#,
        &[1.5, -2.25, 0.0],
    ),
    (
        "convert_vector2_vector4",
        "vector4",
        r#"<convert name="n" type="vector4"><input name="in" type="vector2" value="1.5, -2.25"/></convert><output name="out" type="vector4" nodename="n"/>"#,
        &[1.5, -2.25, 0.0, 1.0],
    ),
    (
        "convert_vector3_color3",
        "color3",
        r#"<convert name="n" type="color3"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></convert><output name="out" type="color3" nodename="n"/>"#,
        &[1.5, -2.25, 3.125],
    ),
    (
        "convert_vector3_color4",
        "color4",
        r#"<convert name="n" type="color4"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></convert><output name="out" type="color4" nodename="n"/>"#,
        &[1.5, -2.25, 3.125, 1.0],
    ),
    (
        "convert_vector3_vector2",
        "vector2",
        r#"<convert name="n" type="vector2"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></convert><output name="out" type="vector2" nodename="n"/>"#,
        &[1.5, -2.25],
    ),
    (
        "convert_vector3_vector4",
        "vector4",
        r#"<convert name="n" type="vector4"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></convert><output name="out" type="vector4" nodename="n"/>"#,
        &[1.5, -2.25, 3.125, 1.0],
    ),
    (
        "convert_vector4_color3",
        "color3",
        r#"<convert name="n" type="color3"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></convert><output name="out" type="color3" nodename="n"/>"#,
        &[1.5, -2.25, 3.125],
    ),
    (
        "convert_vector4_color4",
        "color4",
        r#"<convert name="n" type="color4"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></convert><output name="out" type="color4" nodename="n"/>"#,
        &[1.5, -2.25, 3.125, -0.75],
    ),
    (
        "convert_vector4_vector2",
        "vector2",
        r#"<convert name="n" type="vector2"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></convert><output name="out" type="vector2" nodename="n"/>"#,
        &[1.5, -2.25],
    ),
    (
        "convert_vector4_vector3",
        "vector3",
        r#"<convert name="n" type="vector3"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></convert><output name="out" type="vector3" nodename="n"/>"#,
        &[1.5, -2.25, 3.125],
    ),
    (
        "convert_boolean_float",
        "float",
        r#"<convert name="n" type="float"><input name="in" type="boolean" value="true"/></convert><output name="out" type="float" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "convert_boolean_color3",
        "color3",
        r#"<convert name="n" type="color3"><input name="in" type="boolean" value="true"/></convert><output name="out" type="color3" nodename="n"/>"#,
        &[1.0, 1.0, 1.0],
    ),
    (
        "convert_boolean_color4",
        "color4",
        r#"<convert name="n" type="color4"><input name="in" type="boolean" value="true"/></convert><output name="out" type="color4" nodename="n"/>"#,
        &[1.0, 1.0, 1.0, 1.0],
    ),
    (
        "convert_boolean_vector2",
        "vector2",
        r#"<convert name="n" type="vector2"><input name="in" type="boolean" value="true"/></convert><output name="out" type="vector2" nodename="n"/>"#,
        &[1.0, 1.0],
    ),
    (
        "convert_boolean_vector3",
        "vector3",
        r#"<convert name="n" type="vector3"><input name="in" type="boolean" value="true"/></convert><output name="out" type="vector3" nodename="n"/>"#,
        &[1.0, 1.0, 1.0],
    ),
    (
        "convert_boolean_vector4",
        "vector4",
        r#"<convert name="n" type="vector4"><input name="in" type="boolean" value="true"/></convert><output name="out" type="vector4" nodename="n"/>"#,
        &[1.0, 1.0, 1.0, 1.0],
    ),
    (
        "convert_boolean_integer",
        "integer",
        r#"<convert name="n" type="integer"><input name="in" type="boolean" value="true"/></convert><output name="out" type="integer" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "convert_integer_float",
        "float",
        r#"<convert name="n" type="float"><input name="in" type="integer" value="-7"/></convert><output name="out" type="float" nodename="n"/>"#,
        &[-7.0],
    ),
    (
        "convert_integer_color3",
        "color3",
        r#"<convert name="n" type="color3"><input name="in" type="integer" value="-7"/></convert><output name="out" type="color3" nodename="n"/>"#,
        &[-7.0, -7.0, -7.0],
    ),
    (
        "convert_integer_color4",
        "color4",
        r#"<convert name="n" type="color4"><input name="in" type="integer" value="-7"/></convert><output name="out" type="color4" nodename="n"/>"#,
        &[-7.0, -7.0, -7.0, -7.0],
    ),
    (
        "convert_integer_vector2",
        "vector2",
        r#"<convert name="n" type="vector2"><input name="in" type="integer" value="-7"/></convert><output name="out" type="vector2" nodename="n"/>"#,
        &[-7.0, -7.0],
    ),
    (
        "convert_integer_vector3",
        "vector3",
        r#"<convert name="n" type="vector3"><input name="in" type="integer" value="-7"/></convert><output name="out" type="vector3" nodename="n"/>"#,
        &[-7.0, -7.0, -7.0],
    ),
    (
        "convert_integer_vector4",
        "vector4",
        r#"<convert name="n" type="vector4"><input name="in" type="integer" value="-7"/></convert><output name="out" type="vector4" nodename="n"/>"#,
        &[-7.0, -7.0, -7.0, -7.0],
    ),
    (
        "convert_integer_boolean",
        "boolean",
        r#"<convert name="n" type="boolean"><input name="in" type="integer" value="-7"/></convert><output name="out" type="boolean" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "convert_color3_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[0.1, 0.25, 0.9],
    ),
    (
        "convert_color4_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[0.044999998, 0.1125, 0.40499997],
    ),
    (
        "convert_float_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="float" value="0.35"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[0.35, 0.35, 0.35],
    ),
    (
        "convert_vector2_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="vector2" value="1.5, -2.25"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[1.5, -2.25, 0.0],
    ),
    (
        "convert_vector3_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[1.5, -2.25, 3.125],
    ),
    (
        "convert_vector4_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[-1.125, 1.6875, -2.34375],
    ),
    (
        "convert_integer_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="integer" value="-7"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[-7.0, -7.0, -7.0],
    ),
    (
        "convert_boolean_surfaceshader",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="boolean" value="true"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[1.0, 1.0, 1.0],
    ),
    (
        "convert_boolean_float_f",
        "float",
        r#"<convert name="n" type="float"><input name="in" type="boolean" value="false"/></convert><output name="out" type="float" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "convert_boolean_integer_f",
        "integer",
        r#"<convert name="n" type="integer"><input name="in" type="boolean" value="false"/></convert><output name="out" type="integer" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "convert_integer_boolean_0",
        "boolean",
        r#"<convert name="n" type="boolean"><input name="in" type="integer" value="0"/></convert><output name="out" type="boolean" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "convert_boolean_surfaceshader_f",
        "surfaceshader",
        r#"<convert name="n" type="surfaceshader"><input name="in" type="boolean" value="false"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
];
const COMBINE: &[Case] = &[
    (
        "combine2_vector2",
        "vector2",
        r#"<combine2 name="n" type="vector2"><input name="in1" type="float" value="0.3"/><input name="in2" type="float" value="-1.7"/></combine2><output name="out" type="vector2" nodename="n"/>"#,
        &[0.3, -1.7],
    ),
    (
        "combine2_color4CF",
        "color4",
        r#"<combine2 name="n" type="color4"><input name="in1" type="color3" value="0.1, 0.2, 0.3"/><input name="in2" type="float" value="0.4"/></combine2><output name="out" type="color4" nodename="n"/>"#,
        &[0.1, 0.2, 0.3, 0.4],
    ),
    (
        "combine2_vector4VF",
        "vector4",
        r#"<combine2 name="n" type="vector4"><input name="in1" type="vector3" value="1.1, 2.2, 3.3"/><input name="in2" type="float" value="-4.4"/></combine2><output name="out" type="vector4" nodename="n"/>"#,
        &[1.1, 2.2, 3.3, -4.4],
    ),
    (
        "combine2_vector4VV",
        "vector4",
        r#"<combine2 name="n" type="vector4"><input name="in1" type="vector2" value="1.1, 2.2"/><input name="in2" type="vector2" value="3.3, -4.4"/></combine2><output name="out" type="vector4" nodename="n"/>"#,
        &[1.1, 2.2, 3.3, -4.4],
    ),
    (
        "combine3_color3",
        "color3",
        r#"<combine3 name="n" type="color3"><input name="in1" type="float" value="0.3"/><input name="in2" type="float" value="0.6"/><input name="in3" type="float" value="0.9"/></combine3><output name="out" type="color3" nodename="n"/>"#,
        &[0.3, 0.6, 0.9],
    ),
    (
        "combine3_vector3",
        "vector3",
        r#"<combine3 name="n" type="vector3"><input name="in1" type="float" value="-0.3"/><input name="in2" type="float" value="0.6"/><input name="in3" type="float" value="9.5"/></combine3><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.3, 0.6, 9.5],
    ),
    (
        "combine4_color4",
        "color4",
        r#"<combine4 name="n" type="color4"><input name="in1" type="float" value="0.3"/><input name="in2" type="float" value="0.6"/><input name="in3" type="float" value="0.9"/><input name="in4" type="float" value="0.25"/></combine4><output name="out" type="color4" nodename="n"/>"#,
        &[0.3, 0.6, 0.9, 0.25],
    ),
    (
        "combine4_vector4",
        "vector4",
        r#"<combine4 name="n" type="vector4"><input name="in1" type="float" value="-0.3"/><input name="in2" type="float" value="0.6"/><input name="in3" type="float" value="9.5"/><input name="in4" type="float" value="-12.0"/></combine4><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.3, 0.6, 9.5, -12.0],
    ),
];
const SEPARATE: &[Case] = &[
    (
        "separate2_vector2_outx",
        "float",
        r#"<separate2 name="n" type="multioutput"><input name="in" type="vector2" value="1.5, -2.25"/></separate2><output name="out" type="float" nodename="n" output="outx"/>"#,
        &[1.5],
    ),
    (
        "separate2_vector2_outy",
        "float",
        r#"<separate2 name="n" type="multioutput"><input name="in" type="vector2" value="1.5, -2.25"/></separate2><output name="out" type="float" nodename="n" output="outy"/>"#,
        &[-2.25],
    ),
    (
        "separate3_color3_outr",
        "float",
        r#"<separate3 name="n" type="multioutput"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></separate3><output name="out" type="float" nodename="n" output="outr"/>"#,
        &[0.1],
    ),
    (
        "separate3_color3_outg",
        "float",
        r#"<separate3 name="n" type="multioutput"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></separate3><output name="out" type="float" nodename="n" output="outg"/>"#,
        &[0.25],
    ),
    (
        "separate3_color3_outb",
        "float",
        r#"<separate3 name="n" type="multioutput"><input name="in" type="color3" value="0.1, 0.25, 0.9"/></separate3><output name="out" type="float" nodename="n" output="outb"/>"#,
        &[0.9],
    ),
    (
        "separate3_vector3_outx",
        "float",
        r#"<separate3 name="n" type="multioutput"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></separate3><output name="out" type="float" nodename="n" output="outx"/>"#,
        &[1.5],
    ),
    (
        "separate3_vector3_outy",
        "float",
        r#"<separate3 name="n" type="multioutput"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></separate3><output name="out" type="float" nodename="n" output="outy"/>"#,
        &[-2.25],
    ),
    (
        "separate3_vector3_outz",
        "float",
        r#"<separate3 name="n" type="multioutput"><input name="in" type="vector3" value="1.5, -2.25, 3.125"/></separate3><output name="out" type="float" nodename="n" output="outz"/>"#,
        &[3.125],
    ),
    (
        "separate4_color4_outr",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></separate4><output name="out" type="float" nodename="n" output="outr"/>"#,
        &[0.1],
    ),
    (
        "separate4_color4_outg",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></separate4><output name="out" type="float" nodename="n" output="outg"/>"#,
        &[0.25],
    ),
    (
        "separate4_color4_outb",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></separate4><output name="out" type="float" nodename="n" output="outb"/>"#,
        &[0.9],
    ),
    (
        "separate4_color4_outa",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="color4" value="0.1, 0.25, 0.9, 0.45"/></separate4><output name="out" type="float" nodename="n" output="outa"/>"#,
        &[0.45],
    ),
    (
        "separate4_vector4_outx",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></separate4><output name="out" type="float" nodename="n" output="outx"/>"#,
        &[1.5],
    ),
    (
        "separate4_vector4_outy",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></separate4><output name="out" type="float" nodename="n" output="outy"/>"#,
        &[-2.25],
    ),
    (
        "separate4_vector4_outz",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></separate4><output name="out" type="float" nodename="n" output="outz"/>"#,
        &[3.125],
    ),
    (
        "separate4_vector4_outw",
        "float",
        r#"<separate4 name="n" type="multioutput"><input name="in" type="vector4" value="1.5, -2.25, 3.125, -0.75"/></separate4><output name="out" type="float" nodename="n" output="outw"/>"#,
        &[-0.75],
    ),
];

// ---- ordinary values against the reference ----

#[test]
fn extract_reference() {
    oracle(EXTRACT, 0.0);
}

#[test]
fn convert_reference() {
    oracle(CONVERT, 0.0);
}

#[test]
fn combine_reference() {
    oracle(COMBINE, 0.0);
}

#[test]
fn separate_reference() {
    oracle(SEPARATE, 0.0);
}

/// Every one of the 47 convert nodedefs is exercised.
#[test]
fn convert_covers_every_nodedef() {
    let names: std::collections::BTreeSet<&str> = CONVERT.iter().map(|c| c.0).collect();
    let mut n = 0;
    for (from, to) in [
        ("float", "color3"),
        ("float", "color4"),
        ("float", "vector2"),
        ("float", "vector3"),
        ("float", "vector4"),
        ("color3", "color4"),
        ("color3", "vector2"),
        ("color3", "vector3"),
        ("color3", "vector4"),
        ("color4", "color3"),
        ("color4", "vector2"),
        ("color4", "vector3"),
        ("color4", "vector4"),
        ("vector2", "color3"),
        ("vector2", "color4"),
        ("vector2", "vector3"),
        ("vector2", "vector4"),
        ("vector3", "color3"),
        ("vector3", "color4"),
        ("vector3", "vector2"),
        ("vector3", "vector4"),
        ("vector4", "color3"),
        ("vector4", "color4"),
        ("vector4", "vector2"),
        ("vector4", "vector3"),
        ("boolean", "float"),
        ("boolean", "color3"),
        ("boolean", "color4"),
        ("boolean", "vector2"),
        ("boolean", "vector3"),
        ("boolean", "vector4"),
        ("boolean", "integer"),
        ("integer", "float"),
        ("integer", "color3"),
        ("integer", "color4"),
        ("integer", "vector2"),
        ("integer", "vector3"),
        ("integer", "vector4"),
        ("integer", "boolean"),
        ("color3", "surfaceshader"),
        ("color4", "surfaceshader"),
        ("float", "surfaceshader"),
        ("vector2", "surfaceshader"),
        ("vector3", "surfaceshader"),
        ("vector4", "surfaceshader"),
        ("integer", "surfaceshader"),
        ("boolean", "surfaceshader"),
    ] {
        assert!(
            names.contains(format!("convert_{from}_{to}").as_str()),
            "{from} -> {to}"
        );
        n += 1;
    }
    assert_eq!(n, 47);
}

/// The surfaceshader conversions are `surface_unlit(emission_color = rgb, opacity = alpha
/// or 1)`: transparency is `1 - opacity` (the reference bakes only the colour).
#[test]
fn convert_to_surfaceshader_transparency() {
    for (ty, v, want) in [
        ("color4", "0.25, 0.5, 0.75, 0.4", [0.1, 0.2, 0.3, 0.6]),
        ("vector4", "0.25, 0.5, 0.75, 0.4", [0.1, 0.2, 0.3, 0.6]),
        ("color3", "0.25, 0.5, 0.75", [0.25, 0.5, 0.75, 0.0]),
        ("vector2", "0.25, 0.5", [0.25, 0.5, 0.0, 0.0]),
        ("float", "0.25", [0.25, 0.25, 0.25, 0.0]),
        ("integer", "3", [3.0, 3.0, 3.0, 0.0]),
        ("boolean", "true", [1.0, 1.0, 1.0, 0.0]),
    ] {
        let body = format!(
            r#"<convert name="n" type="surfaceshader"><input name="in" type="{ty}" value="{v}"/></convert><output name="out" type="surfaceshader" nodename="n"/>"#
        );
        // f32 products, exact in both precisions after rounding to f32 for these values
        // except the 0.4 alpha ones, computed in each precision below.
        if ty.ends_with('4') {
            fn go<R: Real>(body: &str) {
                let l = |x: f64| R::lit(x as f32 as f64);
                let a = l(0.4);
                check::<R>(
                    body,
                    &[
                        R::ONE * l(0.25) * a,
                        R::ONE * l(0.5) * a,
                        R::ONE * l(0.75) * a,
                        R::ONE + a * (R::ZERO - R::ONE),
                    ],
                );
            }
            go::<f32>(&body);
            go::<f64>(&body);
        } else {
            exact(&body, &want);
        }
    }
}

// ---- docs/semantics.md ----

fn extract(ty: &str, v: &str, index: &str, out: &str) -> String {
    format!(
        r#"<extract name="n" type="{out}"><input name="in" type="{ty}" value="{v}"/><input name="index" type="integer" value="{index}"/></extract><output name="out" type="{out}" nodename="n"/>"#
    )
}

#[test]
fn extract_out_of_range_index_gives_zero() {
    for index in ["-1", "3", "5", "-2147483648", "2147483647"] {
        exact(&extract("vector3", "1, 2, 3", index, "float"), &[0.0]);
        exact(
            &extract(
                "color4",
                "1, 2, 3, 4",
                if index == "3" { "4" } else { index },
                "float",
            ),
            &[0.0],
        );
    }
    exact(&extract("vector2", "1, 2", "2", "float"), &[0.0]);
    exact(
        &extract("matrix33", "1, 2, 3, 4, 5, 6, 7, 8, 9", "3", "vector3"),
        &[0.0; 3],
    );
    exact(
        &extract("matrix33", "1, 2, 3, 4, 5, 6, 7, 8, 9", "-1", "vector3"),
        &[0.0; 3],
    );
    exact(
        &extract(
            "matrix44",
            "1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16",
            "4",
            "vector4",
        ),
        &[0.0; 4],
    );
}

#[test]
fn extract_matrix_gives_a_row() {
    // Reference (oracle): row 1 of (1..9) is (4, 5, 6); row 2 of (1..16) is (9, 10, 11, 12).
    exact(
        &extract("matrix33", "1, 2, 3, 4, 5, 6, 7, 8, 9", "1", "vector3"),
        &[4.0, 5.0, 6.0],
    );
    exact(
        &extract(
            "matrix44",
            "1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16",
            "2",
            "vector4",
        ),
        &[9.0, 10.0, 11.0, 12.0],
    );
}

#[test]
fn convert_large_integer_rounds_to_nearest_float() {
    let conv = |v: &str, to: &str| {
        format!(
            r#"<convert name="n" type="{to}"><input name="in" type="integer" value="{v}"/></convert><output name="out" type="{to}" nodename="n"/>"#
        )
    };
    exact(&conv("16777217", "float"), &[16777216.0]);
    exact(&conv("2147483647", "float"), &[2147483648.0]);
    exact(&conv("-2147483648", "color3"), &[-2147483648.0; 3]);
    exact(&conv("-2147483648", "boolean"), &[1.0]);
}

#[test]
fn convert_non_finite_floats_broadcast() {
    let conv = |v: &str, to: &str| {
        format!(
            r#"<convert name="n" type="{to}"><input name="in" type="float" value="{v}"/></convert><output name="out" type="{to}" nodename="n"/>"#
        )
    };
    exact(&conv("NaN", "color4"), &[f64::NAN; 4]);
    exact(&conv("-inf", "vector2"), &[f64::NEG_INFINITY; 2]);
}
