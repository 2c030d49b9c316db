//! Interpreter tests for the adjustment nodes (src/interp/ops/adjust.rs): the degenerate
//! rows of docs/semantics.md, and ordinary values against the reference.
//!
//! Reference values come from an oracle bake of the nodegraphs below (adjust.mtlx (MaterialX 1.39.5
//! GLSL on llvmpipe, `mxref.py bake --size 1`); every case here is one nodegraph of that
//! document. Tolerance 1e-5 * max(1, |ref|) for arithmetic, 1e-4 where pow is involved
//! (range, colorcorrect).

use crate::common::*;

// ---- reference cases (generated from the oracle bake) ----

const CONTRAST: &[Case] = &[
    (
        "contrast_float",
        "float",
        r#"<contrast name="n" type="float"><input name="in" type="float" value="0.8"/><input name="amount" type="float" value="1.7"/><input name="pivot" type="float" value="0.35"/></contrast><output name="out" type="float" nodename="n"/>"#,
        &[1.115],
    ),
    (
        "contrast_color3",
        "color3",
        r#"<contrast name="n" type="color3"><input name="in" type="color3" value="0.8, 1.06, 1.1"/><input name="amount" type="color3" value="1.7, 1.96, 2.0"/><input name="pivot" type="color3" value="0.35, 0.61, 0.65"/></contrast><output name="out" type="color3" nodename="n"/>"#,
        &[1.115, 1.4919999, 1.5500001],
    ),
    (
        "contrast_color4",
        "color4",
        r#"<contrast name="n" type="color4"><input name="in" type="color4" value="0.8, 1.06, 1.1, 0.92"/><input name="amount" type="color4" value="1.7, 1.96, 2.0, 1.82"/><input name="pivot" type="color4" value="0.35, 0.61, 0.65, 0.47"/></contrast><output name="out" type="color4" nodename="n"/>"#,
        &[1.115, 1.4919999, 1.5500001, 1.289],
    ),
    (
        "contrast_vector2",
        "vector2",
        r#"<contrast name="n" type="vector2"><input name="in" type="vector2" value="0.8, 1.06"/><input name="amount" type="vector2" value="1.7, 1.96"/><input name="pivot" type="vector2" value="0.35, 0.61"/></contrast><output name="out" type="vector2" nodename="n"/>"#,
        &[1.115, 1.4919999],
    ),
    (
        "contrast_vector3",
        "vector3",
        r#"<contrast name="n" type="vector3"><input name="in" type="vector3" value="0.8, 1.06, 1.1"/><input name="amount" type="vector3" value="1.7, 1.96, 2.0"/><input name="pivot" type="vector3" value="0.35, 0.61, 0.65"/></contrast><output name="out" type="vector3" nodename="n"/>"#,
        &[1.115, 1.4919999, 1.5500001],
    ),
    (
        "contrast_vector4",
        "vector4",
        r#"<contrast name="n" type="vector4"><input name="in" type="vector4" value="0.8, 1.06, 1.1, 0.92"/><input name="amount" type="vector4" value="1.7, 1.96, 2.0, 1.82"/><input name="pivot" type="vector4" value="0.35, 0.61, 0.65, 0.47"/></contrast><output name="out" type="vector4" nodename="n"/>"#,
        &[1.115, 1.4919999, 1.5500001, 1.289],
    ),
    (
        "contrast_color3FA",
        "color3",
        r#"<contrast name="n" type="color3"><input name="in" type="color3" value="-0.3, -0.04, 0.0"/><input name="amount" type="float" value="2.3"/><input name="pivot" type="float" value="0.6"/></contrast><output name="out" type="color3" nodename="n"/>"#,
        &[-1.4699999, -0.8720001, -0.78],
    ),
    (
        "contrast_color4FA",
        "color4",
        r#"<contrast name="n" type="color4"><input name="in" type="color4" value="-0.3, -0.04, 0.0, -0.18"/><input name="amount" type="float" value="2.3"/><input name="pivot" type="float" value="0.6"/></contrast><output name="out" type="color4" nodename="n"/>"#,
        &[-1.4699999, -0.8720001, -0.78, -1.194],
    ),
    (
        "contrast_vector2FA",
        "vector2",
        r#"<contrast name="n" type="vector2"><input name="in" type="vector2" value="-0.3, -0.04"/><input name="amount" type="float" value="2.3"/><input name="pivot" type="float" value="0.6"/></contrast><output name="out" type="vector2" nodename="n"/>"#,
        &[-1.4699999, -0.8720001],
    ),
    (
        "contrast_vector3FA",
        "vector3",
        r#"<contrast name="n" type="vector3"><input name="in" type="vector3" value="-0.3, -0.04, 0.0"/><input name="amount" type="float" value="2.3"/><input name="pivot" type="float" value="0.6"/></contrast><output name="out" type="vector3" nodename="n"/>"#,
        &[-1.4699999, -0.8720001, -0.78],
    ),
    (
        "contrast_vector4FA",
        "vector4",
        r#"<contrast name="n" type="vector4"><input name="in" type="vector4" value="-0.3, -0.04, 0.0, -0.18"/><input name="amount" type="float" value="2.3"/><input name="pivot" type="float" value="0.6"/></contrast><output name="out" type="vector4" nodename="n"/>"#,
        &[-1.4699999, -0.8720001, -0.78, -1.194],
    ),
];
const REMAP: &[Case] = &[
    (
        "remap_float",
        "float",
        r#"<remap name="n" type="float"><input name="in" type="float" value="0.3"/><input name="inlow" type="float" value="-0.2"/><input name="inhigh" type="float" value="1.9"/><input name="outlow" type="float" value="0.7"/><input name="outhigh" type="float" value="-1.3"/></remap><output name="out" type="float" nodename="n"/>"#,
        &[0.22380948],
    ),
    (
        "remap_color3",
        "color3",
        r#"<remap name="n" type="color3"><input name="in" type="color3" value="0.3, 0.56, 0.6"/><input name="inlow" type="color3" value="-0.2, 0.06, 0.1"/><input name="inhigh" type="color3" value="1.9, 2.16, 2.2"/><input name="outlow" type="color3" value="0.7, 0.96, 1.0"/><input name="outhigh" type="color3" value="-1.3, -1.04, -1.0"/></remap><output name="out" type="color3" nodename="n"/>"#,
        &[0.22380948, 0.48380953, 0.52380955],
    ),
    (
        "remap_color4",
        "color4",
        r#"<remap name="n" type="color4"><input name="in" type="color4" value="0.3, 0.56, 0.6, 0.42"/><input name="inlow" type="color4" value="-0.2, 0.06, 0.1, -0.08"/><input name="inhigh" type="color4" value="1.9, 2.16, 2.2, 2.02"/><input name="outlow" type="color4" value="0.7, 0.96, 1.0, 0.82"/><input name="outhigh" type="color4" value="-1.3, -1.04, -1.0, -1.18"/></remap><output name="out" type="color4" nodename="n"/>"#,
        &[0.22380948, 0.48380953, 0.52380955, 0.3438095],
    ),
    (
        "remap_vector2",
        "vector2",
        r#"<remap name="n" type="vector2"><input name="in" type="vector2" value="0.3, 0.56"/><input name="inlow" type="vector2" value="-0.2, 0.06"/><input name="inhigh" type="vector2" value="1.9, 2.16"/><input name="outlow" type="vector2" value="0.7, 0.96"/><input name="outhigh" type="vector2" value="-1.3, -1.04"/></remap><output name="out" type="vector2" nodename="n"/>"#,
        &[0.22380948, 0.48380953],
    ),
    (
        "remap_vector3",
        "vector3",
        r#"<remap name="n" type="vector3"><input name="in" type="vector3" value="0.3, 0.56, 0.6"/><input name="inlow" type="vector3" value="-0.2, 0.06, 0.1"/><input name="inhigh" type="vector3" value="1.9, 2.16, 2.2"/><input name="outlow" type="vector3" value="0.7, 0.96, 1.0"/><input name="outhigh" type="vector3" value="-1.3, -1.04, -1.0"/></remap><output name="out" type="vector3" nodename="n"/>"#,
        &[0.22380948, 0.48380953, 0.52380955],
    ),
    (
        "remap_vector4",
        "vector4",
        r#"<remap name="n" type="vector4"><input name="in" type="vector4" value="0.3, 0.56, 0.6, 0.42"/><input name="inlow" type="vector4" value="-0.2, 0.06, 0.1, -0.08"/><input name="inhigh" type="vector4" value="1.9, 2.16, 2.2, 2.02"/><input name="outlow" type="vector4" value="0.7, 0.96, 1.0, 0.82"/><input name="outhigh" type="vector4" value="-1.3, -1.04, -1.0, -1.18"/></remap><output name="out" type="vector4" nodename="n"/>"#,
        &[0.22380948, 0.48380953, 0.52380955, 0.3438095],
    ),
    (
        "remap_color3FA",
        "color3",
        r#"<remap name="n" type="color3"><input name="in" type="color3" value="0.45, 0.71, 0.75"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.9"/><input name="outlow" type="float" value="-2.0"/><input name="outhigh" type="float" value="3.3"/></remap><output name="out" type="color3" nodename="n"/>"#,
        &[0.31875014, 2.0412502, 2.30625],
    ),
    (
        "remap_color4FA",
        "color4",
        r#"<remap name="n" type="color4"><input name="in" type="color4" value="0.45, 0.71, 0.75, 0.57"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.9"/><input name="outlow" type="float" value="-2.0"/><input name="outhigh" type="float" value="3.3"/></remap><output name="out" type="color4" nodename="n"/>"#,
        &[0.31875014, 2.0412502, 2.30625, 1.1137505],
    ),
    (
        "remap_vector2FA",
        "vector2",
        r#"<remap name="n" type="vector2"><input name="in" type="vector2" value="0.45, 0.71"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.9"/><input name="outlow" type="float" value="-2.0"/><input name="outhigh" type="float" value="3.3"/></remap><output name="out" type="vector2" nodename="n"/>"#,
        &[0.31875014, 2.0412502],
    ),
    (
        "remap_vector3FA",
        "vector3",
        r#"<remap name="n" type="vector3"><input name="in" type="vector3" value="0.45, 0.71, 0.75"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.9"/><input name="outlow" type="float" value="-2.0"/><input name="outhigh" type="float" value="3.3"/></remap><output name="out" type="vector3" nodename="n"/>"#,
        &[0.31875014, 2.0412502, 2.30625],
    ),
    (
        "remap_vector4FA",
        "vector4",
        r#"<remap name="n" type="vector4"><input name="in" type="vector4" value="0.45, 0.71, 0.75, 0.57"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.9"/><input name="outlow" type="float" value="-2.0"/><input name="outhigh" type="float" value="3.3"/></remap><output name="out" type="vector4" nodename="n"/>"#,
        &[0.31875014, 2.0412502, 2.30625, 1.1137505],
    ),
];
const RANGE: &[Case] = &[
    (
        "range_float_n",
        "float",
        r#"<range name="n" type="float"><input name="in" type="float" value="0.63"/><input name="inlow" type="float" value="0.05"/><input name="inhigh" type="float" value="0.9"/><input name="gamma" type="float" value="2.2"/><input name="outlow" type="float" value="0.1"/><input name="outhigh" type="float" value="0.8"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="float" nodename="n"/>"#,
        &[0.68836606],
    ),
    (
        "range_float_c",
        "float",
        r#"<range name="n" type="float"><input name="in" type="float" value="0.63"/><input name="inlow" type="float" value="0.05"/><input name="inhigh" type="float" value="0.9"/><input name="gamma" type="float" value="2.2"/><input name="outlow" type="float" value="0.1"/><input name="outhigh" type="float" value="0.8"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="float" nodename="n"/>"#,
        &[0.68836606],
    ),
    (
        "range_color3_n",
        "color3",
        r#"<range name="n" type="color3"><input name="in" type="color3" value="0.63, 0.89, 0.93"/><input name="inlow" type="color3" value="0.05, 0.31, 0.35"/><input name="inhigh" type="color3" value="0.9, 1.16, 1.2"/><input name="gamma" type="color3" value="2.2, 2.46, 2.5"/><input name="outlow" type="color3" value="0.1, 0.36, 0.4"/><input name="outhigh" type="color3" value="0.8, 1.06, 1.1"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="color3" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609],
    ),
    (
        "range_color3_c",
        "color3",
        r#"<range name="n" type="color3"><input name="in" type="color3" value="0.63, 0.89, 0.93"/><input name="inlow" type="color3" value="0.05, 0.31, 0.35"/><input name="inhigh" type="color3" value="0.9, 1.16, 1.2"/><input name="gamma" type="color3" value="2.2, 2.46, 2.5"/><input name="outlow" type="color3" value="0.1, 0.36, 0.4"/><input name="outhigh" type="color3" value="0.8, 1.06, 1.1"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="color3" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609],
    ),
    (
        "range_color4_n",
        "color4",
        r#"<range name="n" type="color4"><input name="in" type="color4" value="0.63, 0.89, 0.93, 0.75"/><input name="inlow" type="color4" value="0.05, 0.31, 0.35, 0.17"/><input name="inhigh" type="color4" value="0.9, 1.16, 1.2, 1.02"/><input name="gamma" type="color4" value="2.2, 2.46, 2.5, 2.32"/><input name="outlow" type="color4" value="0.1, 0.36, 0.4, 0.22"/><input name="outhigh" type="color4" value="0.8, 1.06, 1.1, 0.92"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="color4" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609, 0.8136771],
    ),
    (
        "range_color4_c",
        "color4",
        r#"<range name="n" type="color4"><input name="in" type="color4" value="0.63, 0.89, 0.93, 0.75"/><input name="inlow" type="color4" value="0.05, 0.31, 0.35, 0.17"/><input name="inhigh" type="color4" value="0.9, 1.16, 1.2, 1.02"/><input name="gamma" type="color4" value="2.2, 2.46, 2.5, 2.32"/><input name="outlow" type="color4" value="0.1, 0.36, 0.4, 0.22"/><input name="outhigh" type="color4" value="0.8, 1.06, 1.1, 0.92"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="color4" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609, 0.8136771],
    ),
    (
        "range_vector2_n",
        "vector2",
        r#"<range name="n" type="vector2"><input name="in" type="vector2" value="0.63, 0.89"/><input name="inlow" type="vector2" value="0.05, 0.31"/><input name="inhigh" type="vector2" value="0.9, 1.16"/><input name="gamma" type="vector2" value="2.2, 2.46"/><input name="outlow" type="vector2" value="0.1, 0.36"/><input name="outhigh" type="vector2" value="0.8, 1.06"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="vector2" nodename="n"/>"#,
        &[0.68836606, 0.9592693],
    ),
    (
        "range_vector2_c",
        "vector2",
        r#"<range name="n" type="vector2"><input name="in" type="vector2" value="0.63, 0.89"/><input name="inlow" type="vector2" value="0.05, 0.31"/><input name="inhigh" type="vector2" value="0.9, 1.16"/><input name="gamma" type="vector2" value="2.2, 2.46"/><input name="outlow" type="vector2" value="0.1, 0.36"/><input name="outhigh" type="vector2" value="0.8, 1.06"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="vector2" nodename="n"/>"#,
        &[0.68836606, 0.9592693],
    ),
    (
        "range_vector3_n",
        "vector3",
        r#"<range name="n" type="vector3"><input name="in" type="vector3" value="0.63, 0.89, 0.93"/><input name="inlow" type="vector3" value="0.05, 0.31, 0.35"/><input name="inhigh" type="vector3" value="0.9, 1.16, 1.2"/><input name="gamma" type="vector3" value="2.2, 2.46, 2.5"/><input name="outlow" type="vector3" value="0.1, 0.36, 0.4"/><input name="outhigh" type="vector3" value="0.8, 1.06, 1.1"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="vector3" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609],
    ),
    (
        "range_vector3_c",
        "vector3",
        r#"<range name="n" type="vector3"><input name="in" type="vector3" value="0.63, 0.89, 0.93"/><input name="inlow" type="vector3" value="0.05, 0.31, 0.35"/><input name="inhigh" type="vector3" value="0.9, 1.16, 1.2"/><input name="gamma" type="vector3" value="2.2, 2.46, 2.5"/><input name="outlow" type="vector3" value="0.1, 0.36, 0.4"/><input name="outhigh" type="vector3" value="0.8, 1.06, 1.1"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="vector3" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609],
    ),
    (
        "range_vector4_n",
        "vector4",
        r#"<range name="n" type="vector4"><input name="in" type="vector4" value="0.63, 0.89, 0.93, 0.75"/><input name="inlow" type="vector4" value="0.05, 0.31, 0.35, 0.17"/><input name="inhigh" type="vector4" value="0.9, 1.16, 1.2, 1.02"/><input name="gamma" type="vector4" value="2.2, 2.46, 2.5, 2.32"/><input name="outlow" type="vector4" value="0.1, 0.36, 0.4, 0.22"/><input name="outhigh" type="vector4" value="0.8, 1.06, 1.1, 0.92"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="vector4" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609, 0.8136771],
    ),
    (
        "range_vector4_c",
        "vector4",
        r#"<range name="n" type="vector4"><input name="in" type="vector4" value="0.63, 0.89, 0.93, 0.75"/><input name="inlow" type="vector4" value="0.05, 0.31, 0.35, 0.17"/><input name="inhigh" type="vector4" value="0.9, 1.16, 1.2, 1.02"/><input name="gamma" type="vector4" value="2.2, 2.46, 2.5, 2.32"/><input name="outlow" type="vector4" value="0.1, 0.36, 0.4, 0.22"/><input name="outhigh" type="vector4" value="0.8, 1.06, 1.1, 0.92"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="vector4" nodename="n"/>"#,
        &[0.68836606, 0.9592693, 1.0007609, 0.8136771],
    ),
    (
        "range_color3FA_n",
        "color3",
        r#"<range name="n" type="color3"><input name="in" type="color3" value="-0.2, 0.06, 0.1"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="color3" nodename="n"/>"#,
        &[-0.9286221, -0.5048696, -0.5],
    ),
    (
        "range_color3FA_c",
        "color3",
        r#"<range name="n" type="color3"><input name="in" type="color3" value="-0.2, 0.06, 0.1"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="color3" nodename="n"/>"#,
        &[-0.5, -0.5, -0.5],
    ),
    (
        "range_color4FA_n",
        "color4",
        r#"<range name="n" type="color4"><input name="in" type="color4" value="-0.2, 0.06, 0.1, -0.08"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="color4" nodename="n"/>"#,
        &[-0.9286221, -0.5048696, -0.5, -0.6377455],
    ),
    (
        "range_color4FA_c",
        "color4",
        r#"<range name="n" type="color4"><input name="in" type="color4" value="-0.2, 0.06, 0.1, -0.08"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="color4" nodename="n"/>"#,
        &[-0.5, -0.5, -0.5, -0.5],
    ),
    (
        "range_vector2FA_n",
        "vector2",
        r#"<range name="n" type="vector2"><input name="in" type="vector2" value="-0.2, 0.06"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.9286221, -0.5048696],
    ),
    (
        "range_vector2FA_c",
        "vector2",
        r#"<range name="n" type="vector2"><input name="in" type="vector2" value="-0.2, 0.06"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="vector2" nodename="n"/>"#,
        &[-0.5, -0.5],
    ),
    (
        "range_vector3FA_n",
        "vector3",
        r#"<range name="n" type="vector3"><input name="in" type="vector3" value="-0.2, 0.06, 0.1"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.9286221, -0.5048696, -0.5],
    ),
    (
        "range_vector3FA_c",
        "vector3",
        r#"<range name="n" type="vector3"><input name="in" type="vector3" value="-0.2, 0.06, 0.1"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="vector3" nodename="n"/>"#,
        &[-0.5, -0.5, -0.5],
    ),
    (
        "range_vector4FA_n",
        "vector4",
        r#"<range name="n" type="vector4"><input name="in" type="vector4" value="-0.2, 0.06, 0.1, -0.08"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="false"/></range><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.9286221, -0.5048696, -0.5, -0.6377455],
    ),
    (
        "range_vector4FA_c",
        "vector4",
        r#"<range name="n" type="vector4"><input name="in" type="vector4" value="-0.2, 0.06, 0.1, -0.08"/><input name="inlow" type="float" value="0.1"/><input name="inhigh" type="float" value="0.7"/><input name="gamma" type="float" value="0.45"/><input name="outlow" type="float" value="-0.5"/><input name="outhigh" type="float" value="1.5"/><input name="doclamp" type="boolean" value="true"/></range><output name="out" type="vector4" nodename="n"/>"#,
        &[-0.5, -0.5, -0.5, -0.5],
    ),
    (
        "range_float_neg",
        "float",
        r#"<range name="n" type="float"><input name="in" type="float" value="-0.4"/><input name="gamma" type="float" value="1.8"/></range><output name="out" type="float" nodename="n"/>"#,
        &[-0.60106605],
    ),
    (
        "range_float_defaults",
        "float",
        r#"<range name="n" type="float"><input name="in" type="float" value="0.37"/></range><output name="out" type="float" nodename="n"/>"#,
        &[0.37000003],
    ),
];
const SMOOTHSTEP: &[Case] = &[
    (
        "smoothstep_float_0",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="-0.5"/><input name="low" type="float" value="0.0"/><input name="high" type="float" value="1.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "smoothstep_float_1",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="0.0"/><input name="low" type="float" value="0.0"/><input name="high" type="float" value="1.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[0.0],
    ),
    (
        "smoothstep_float_2",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="0.1234"/><input name="low" type="float" value="0.0"/><input name="high" type="float" value="1.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[0.04192452],
    ),
    (
        "smoothstep_float_3",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="0.5"/><input name="low" type="float" value="0.0"/><input name="high" type="float" value="1.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[0.5],
    ),
    (
        "smoothstep_float_4",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="0.77"/><input name="low" type="float" value="0.0"/><input name="high" type="float" value="1.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[0.86563396],
    ),
    (
        "smoothstep_float_5",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="1.0"/><input name="low" type="float" value="0.0"/><input name="high" type="float" value="1.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "smoothstep_float_6",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="1.5"/><input name="low" type="float" value="0.0"/><input name="high" type="float" value="1.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "smoothstep_float_r",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="2.7"/><input name="low" type="float" value="-1.3"/><input name="high" type="float" value="4.1"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[0.8332064],
    ),
    (
        "smoothstep_float_inv",
        "float",
        r#"<smoothstep name="n" type="float"><input name="in" type="float" value="0.5"/><input name="low" type="float" value="1.0"/><input name="high" type="float" value="0.0"/></smoothstep><output name="out" type="float" nodename="n"/>"#,
        &[1.0],
    ),
    (
        "smoothstep_color3",
        "color3",
        r#"<smoothstep name="n" type="color3"><input name="in" type="color3" value="0.4, 0.66, 0.7"/><input name="low" type="color3" value="0.1, 0.36, 0.4"/><input name="high" type="color3" value="0.9, 1.16, 1.2"/></smoothstep><output name="out" type="color3" nodename="n"/>"#,
        &[0.3164063, 0.3164063, 0.31640616],
    ),
    (
        "smoothstep_color3FA",
        "color3",
        r#"<smoothstep name="n" type="color3"><input name="in" type="color3" value="0.2, 0.46, 0.5"/><input name="low" type="float" value="-0.1"/><input name="high" type="float" value="0.6"/></smoothstep><output name="out" type="color3" nodename="n"/>"#,
        &[0.39358595, 0.89599997, 0.9446064],
    ),
    (
        "smoothstep_color4",
        "color4",
        r#"<smoothstep name="n" type="color4"><input name="in" type="color4" value="0.4, 0.66, 0.7, 0.52"/><input name="low" type="color4" value="0.1, 0.36, 0.4, 0.22"/><input name="high" type="color4" value="0.9, 1.16, 1.2, 1.02"/></smoothstep><output name="out" type="color4" nodename="n"/>"#,
        &[0.3164063, 0.3164063, 0.31640616, 0.31640625],
    ),
    (
        "smoothstep_color4FA",
        "color4",
        r#"<smoothstep name="n" type="color4"><input name="in" type="color4" value="0.2, 0.46, 0.5, 0.32"/><input name="low" type="float" value="-0.1"/><input name="high" type="float" value="0.6"/></smoothstep><output name="out" type="color4" nodename="n"/>"#,
        &[0.39358595, 0.89599997, 0.9446064, 0.64799994],
    ),
    (
        "smoothstep_vector2",
        "vector2",
        r#"<smoothstep name="n" type="vector2"><input name="in" type="vector2" value="0.4, 0.66"/><input name="low" type="vector2" value="0.1, 0.36"/><input name="high" type="vector2" value="0.9, 1.16"/></smoothstep><output name="out" type="vector2" nodename="n"/>"#,
        &[0.3164063, 0.3164063],
    ),
    (
        "smoothstep_vector2FA",
        "vector2",
        r#"<smoothstep name="n" type="vector2"><input name="in" type="vector2" value="0.2, 0.46"/><input name="low" type="float" value="-0.1"/><input name="high" type="float" value="0.6"/></smoothstep><output name="out" type="vector2" nodename="n"/>"#,
        &[0.39358595, 0.89599997],
    ),
    (
        "smoothstep_vector3",
        "vector3",
        r#"<smoothstep name="n" type="vector3"><input name="in" type="vector3" value="0.4, 0.66, 0.7"/><input name="low" type="vector3" value="0.1, 0.36, 0.4"/><input name="high" type="vector3" value="0.9, 1.16, 1.2"/></smoothstep><output name="out" type="vector3" nodename="n"/>"#,
        &[0.3164063, 0.3164063, 0.31640616],
    ),
    (
        "smoothstep_vector3FA",
        "vector3",
        r#"<smoothstep name="n" type="vector3"><input name="in" type="vector3" value="0.2, 0.46, 0.5"/><input name="low" type="float" value="-0.1"/><input name="high" type="float" value="0.6"/></smoothstep><output name="out" type="vector3" nodename="n"/>"#,
        &[0.39358595, 0.89599997, 0.9446064],
    ),
    (
        "smoothstep_vector4",
        "vector4",
        r#"<smoothstep name="n" type="vector4"><input name="in" type="vector4" value="0.4, 0.66, 0.7, 0.52"/><input name="low" type="vector4" value="0.1, 0.36, 0.4, 0.22"/><input name="high" type="vector4" value="0.9, 1.16, 1.2, 1.02"/></smoothstep><output name="out" type="vector4" nodename="n"/>"#,
        &[0.3164063, 0.3164063, 0.31640616, 0.31640625],
    ),
    (
        "smoothstep_vector4FA",
        "vector4",
        r#"<smoothstep name="n" type="vector4"><input name="in" type="vector4" value="0.2, 0.46, 0.5, 0.32"/><input name="low" type="float" value="-0.1"/><input name="high" type="float" value="0.6"/></smoothstep><output name="out" type="vector4" nodename="n"/>"#,
        &[0.39358595, 0.89599997, 0.9446064, 0.64799994],
    ),
];
const LUMINANCE: &[Case] = &[
    (
        "luminance_color3",
        "color3",
        r#"<luminance name="n" type="color3"><input name="in" type="color3" value="0.25, 0.6, 0.9"/></luminance><output name="out" type="color3" nodename="n"/>"#,
        &[0.5208265, 0.5208265, 0.5208265],
    ),
    (
        "luminance_color3_coeffs",
        "color3",
        r#"<luminance name="n" type="color3"><input name="in" type="color3" value="0.25, -0.6, 1.9"/><input name="lumacoeffs" type="color3" value="0.2126, 0.7152, 0.0722"/></luminance><output name="out" type="color3" nodename="n"/>"#,
        &[-0.23879004, -0.23879004, -0.23879004],
    ),
    (
        "luminance_color4",
        "color4",
        r#"<luminance name="n" type="color4"><input name="in" type="color4" value="0.7, 0.2, 0.4, 0.35"/></luminance><output name="out" type="color4" nodename="n"/>"#,
        &[0.34685227, 0.34685227, 0.34685227, 0.35],
    ),
];
const RGBTOHSV: &[Case] = &[
    (
        "rgbtohsv_color3_0",
        "color3",
        r#"<rgbtohsv name="n" type="color3"><input name="in" type="color3" value="0.8, 0.3, 0.1"/></rgbtohsv><output name="out" type="color3" nodename="n"/>"#,
        &[0.047619056, 0.875, 0.8],
    ),
    (
        "rgbtohsv_color3_1",
        "color3",
        r#"<rgbtohsv name="n" type="color3"><input name="in" type="color3" value="0.1, 0.9, 0.4"/></rgbtohsv><output name="out" type="color3" nodename="n"/>"#,
        &[0.39583334, 0.88888884, 0.9],
    ),
    (
        "rgbtohsv_color3_2",
        "color3",
        r#"<rgbtohsv name="n" type="color3"><input name="in" type="color3" value="0.2, 0.3, 0.95"/></rgbtohsv><output name="out" type="color3" nodename="n"/>"#,
        &[0.64444447, 0.7894737, 0.95],
    ),
    (
        "rgbtohsv_color3_3",
        "color3",
        r#"<rgbtohsv name="n" type="color3"><input name="in" type="color3" value="0.5, 0.5, 0.5"/></rgbtohsv><output name="out" type="color3" nodename="n"/>"#,
        &[0.0, 0.0, 0.5],
    ),
    (
        "rgbtohsv_color3_4",
        "color3",
        r#"<rgbtohsv name="n" type="color3"><input name="in" type="color3" value="0.0, 0.0, 0.0"/></rgbtohsv><output name="out" type="color3" nodename="n"/>"#,
        &[0.0, 0.0, 0.0],
    ),
    (
        "rgbtohsv_color3_5",
        "color3",
        r#"<rgbtohsv name="n" type="color3"><input name="in" type="color3" value="0.9, 0.2, 0.6"/></rgbtohsv><output name="out" type="color3" nodename="n"/>"#,
        &[0.9047619, 0.7777778, 0.9],
    ),
    (
        "rgbtohsv_color3_6",
        "color3",
        r#"<rgbtohsv name="n" type="color3"><input name="in" type="color3" value="1.5, -0.2, 0.3"/></rgbtohsv><output name="out" type="color3" nodename="n"/>"#,
        &[0.9509804, 1.1333333, 1.5],
    ),
    (
        "rgbtohsv_color4",
        "color4",
        r#"<rgbtohsv name="n" type="color4"><input name="in" type="color4" value="0.3, 0.6, 0.2, 0.7"/></rgbtohsv><output name="out" type="color4" nodename="n"/>"#,
        &[0.2916667, 0.6666667, 0.6, 0.7],
    ),
];
const HSVTORGB: &[Case] = &[
    (
        "hsvtorgb_color3_0",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="0.05, 0.8, 0.9"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.9, 0.396, 0.17999998],
    ),
    (
        "hsvtorgb_color3_1",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="0.2, 0.5, 0.6"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.54, 0.6, 0.3],
    ),
    (
        "hsvtorgb_color3_2",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="0.45, 0.9, 0.3"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.030000009, 0.3, 0.21899997],
    ),
    (
        "hsvtorgb_color3_3",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="0.6, 0.7, 1.0"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.3, 0.5799999, 1.0],
    ),
    (
        "hsvtorgb_color3_4",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="0.75, 0.4, 0.8"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.64000005, 0.48000002, 0.8],
    ),
    (
        "hsvtorgb_color3_5",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="0.95, 1.0, 0.5"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.5, 0.0, 0.1500001],
    ),
    (
        "hsvtorgb_color3_6",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="1.3, 0.6, 0.7"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.3640001, 0.7, 0.27999997],
    ),
    (
        "hsvtorgb_color3_7",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="-0.2, 0.6, 0.7"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.61600006, 0.27999997, 0.7],
    ),
    (
        "hsvtorgb_color3_8",
        "color3",
        r#"<hsvtorgb name="n" type="color3"><input name="in" type="color3" value="0.3, 5e-05, 0.8"/></hsvtorgb><output name="out" type="color3" nodename="n"/>"#,
        &[0.8, 0.8, 0.8],
    ),
    (
        "hsvtorgb_color4",
        "color4",
        r#"<hsvtorgb name="n" type="color4"><input name="in" type="color4" value="0.55, 0.6, 0.9, 0.25"/></hsvtorgb><output name="out" type="color4" nodename="n"/>"#,
        &[0.35999995, 0.73799986, 0.9, 0.25],
    ),
];
const HSVADJUST: &[Case] = &[
    (
        "hsvadjust_color3",
        "color3",
        r#"<hsvadjust name="n" type="color3"><input name="in" type="color3" value="0.8, 0.3, 0.1"/><input name="amount" type="vector3" value="0.25, 0.7, 1.2"/></hsvadjust><output name="out" type="color3" nodename="n"/>"#,
        &[0.49800003, 0.96000004, 0.372],
    ),
    (
        "hsvadjust_color3_default",
        "color3",
        r#"<hsvadjust name="n" type="color3"><input name="in" type="color3" value="0.2, 0.6, 0.4"/></hsvadjust><output name="out" type="color3" nodename="n"/>"#,
        &[0.2, 0.6, 0.4],
    ),
    (
        "hsvadjust_color4",
        "color4",
        r#"<hsvadjust name="n" type="color4"><input name="in" type="color4" value="0.1, 0.5, 0.9, 0.6"/><input name="amount" type="vector3" value="-0.4, 1.3, 0.8"/></hsvadjust><output name="out" type="color4" nodename="n"/>"#,
        &[0.6367999, 0.71999997, -0.111999944, 0.6],
    ),
];
const SATURATE: &[Case] = &[
    (
        "saturate_color3",
        "color3",
        r#"<saturate name="n" type="color3"><input name="in" type="color3" value="0.8, 0.3, 0.1"/><input name="amount" type="float" value="0.4"/></saturate><output name="out" type="color3" nodename="n"/>"#,
        &[0.57522607, 0.37522605, 0.29522604],
    ),
    (
        "saturate_color3_coeffs",
        "color3",
        r#"<saturate name="n" type="color3"><input name="in" type="color3" value="0.2, 0.9, 0.5"/><input name="amount" type="float" value="1.6"/><input name="lumacoeffs" type="color3" value="0.3, 0.59, 0.11"/></saturate><output name="out" type="color3" nodename="n"/>"#,
        &[-0.06759998, 1.0523999, 0.4124],
    ),
    (
        "saturate_color4",
        "color4",
        r#"<saturate name="n" type="color4"><input name="in" type="color4" value="0.1, 0.5, 0.9, 0.6"/><input name="amount" type="float" value="0.3"/></saturate><output name="out" type="color4" nodename="n"/>"#,
        &[0.3188088, 0.4388088, 0.5588088, 0.6],
    ),
    (
        "saturate_color4_coeffs",
        "color4",
        r#"<saturate name="n" type="color4"><input name="in" type="color4" value="0.7, -0.2, 1.4, 0.35"/><input name="amount" type="float" value="2.2"/><input name="lumacoeffs" type="color3" value="0.25, 0.5, 0.25"/></saturate><output name="out" type="color4" nodename="n"/>"#,
        &[1.03, -0.95000005, 2.57, 0.35],
    ),
];
const COLORCORRECT: &[Case] = &[
    (
        "colorcorrect_color3_default",
        "color3",
        r#"<colorcorrect name="n" type="color3"><input name="in" type="color3" value="0.8, 0.3, 0.1"/></colorcorrect><output name="out" type="color3" nodename="n"/>"#,
        &[0.79999995, 0.3, 0.099999994],
    ),
    (
        "colorcorrect_color3",
        "color3",
        r#"<colorcorrect name="n" type="color3"><input name="in" type="color3" value="0.8, 0.3, 0.1"/><input name="hue" type="float" value="0.1"/><input name="saturation" type="float" value="0.7"/><input name="gamma" type="float" value="1.8"/><input name="lift" type="float" value="0.05"/><input name="gain" type="float" value="1.2"/><input name="contrast" type="float" value="1.3"/><input name="contrastpivot" type="float" value="0.4"/><input name="exposure" type="float" value="0.5"/></colorcorrect><output name="out" type="color3" nodename="n"/>"#,
        &[1.7565345, 1.6821845, 0.97912085],
    ),
    (
        "colorcorrect_color3_b",
        "color3",
        r#"<colorcorrect name="n" type="color3"><input name="in" type="color3" value="0.2, 0.6, 0.9"/><input name="hue" type="float" value="-0.3"/><input name="saturation" type="float" value="1.4"/><input name="gamma" type="float" value="0.6"/><input name="lift" type="float" value="0.2"/><input name="gain" type="float" value="0.9"/><input name="contrast" type="float" value="0.8"/><input name="contrastpivot" type="float" value="0.6"/><input name="exposure" type="float" value="-1.25"/></colorcorrect><output name="out" type="color3" nodename="n"/>"#,
        &[0.15248455, 0.33840558, 0.11072466],
    ),
    (
        "colorcorrect_color4",
        "color4",
        r#"<colorcorrect name="n" type="color4"><input name="in" type="color4" value="0.4, 0.7, 0.2, 0.45"/><input name="hue" type="float" value="0.45"/><input name="saturation" type="float" value="0.5"/><input name="gamma" type="float" value="2.2"/><input name="lift" type="float" value="0.1"/><input name="gain" type="float" value="1.1"/><input name="contrast" type="float" value="1.5"/><input name="contrastpivot" type="float" value="0.5"/><input name="exposure" type="float" value="1.0"/></colorcorrect><output name="out" type="color4" nodename="n"/>"#,
        &[1.5710723, 1.3642669, 1.9652016, 0.45],
    ),
];

// ---- ordinary values against the reference ----

#[test]
fn contrast_reference() {
    oracle(CONTRAST, 1e-5);
}

#[test]
fn remap_reference() {
    oracle(REMAP, 1e-5);
}

#[test]
fn range_reference() {
    oracle(RANGE, 1e-4);
}

#[test]
fn smoothstep_reference() {
    oracle(SMOOTHSTEP, 1e-5);
}

#[test]
fn luminance_reference() {
    oracle(LUMINANCE, 1e-5);
}

#[test]
fn rgbtohsv_reference() {
    oracle(RGBTOHSV, 1e-5);
}

#[test]
fn hsvtorgb_reference() {
    oracle(HSVTORGB, 1e-5);
}

#[test]
fn hsvadjust_reference() {
    oracle(HSVADJUST, 1e-5);
}

#[test]
fn saturate_reference() {
    oracle(SATURATE, 1e-5);
}

#[test]
fn colorcorrect_reference() {
    oracle(COLORCORRECT, 1e-4);
}

// ---- docs/semantics.md ----

fn node(cat: &str, ty: &str, inputs: &str) -> String {
    format!(
        r#"<{cat} name="n" type="{ty}">{inputs}</{cat}><output name="out" type="{ty}" nodename="n"/>"#
    )
}

fn f(name: &str, v: &str) -> String {
    format!(r#"<input name="{name}" type="float" value="{v}"/>"#)
}

#[test]
fn remap_empty_input_range_gives_outlow() {
    let ins = [
        f("in", "0.3"),
        f("inlow", "0.5"),
        f("inhigh", "0.5"),
        f("outlow", "0.25"),
        f("outhigh", "0.9"),
    ]
    .concat();
    exact(&node("remap", "float", &ins), &[0.25]);
    let ins = r#"<input name="in" type="vector3" value="0.3, NaN, inf"/><input name="inlow" type="float" value="-1"/><input name="inhigh" type="float" value="-1"/><input name="outlow" type="float" value="2"/><input name="outhigh" type="float" value="3"/>"#;
    exact(&node("remap", "vector3", ins), &[2.0, 2.0, 2.0]);
}

#[test]
fn range_empty_input_range_gives_outlow() {
    let ins = [
        f("in", "0.3"),
        f("inlow", "0.5"),
        f("inhigh", "0.5"),
        f("outlow", "0.2"),
        f("outhigh", "0.8"),
    ]
    .concat();
    exact(&node("range", "float", &ins), &[0.2]);
}

#[test]
fn range_gamma_zero_gives_sign() {
    for (x, want) in [("0.3", 1.0), ("-0.3", -1.0), ("0", 0.0), ("0.99", 1.0)] {
        exact(
            &node("range", "float", &[f("in", x), f("gamma", "0")].concat()),
            &[want],
        );
    }
    // With an output range: outlow + sign * (outhigh - outlow).
    let ins = [
        f("in", "0.3"),
        f("gamma", "0"),
        f("outlow", "0.5"),
        f("outhigh", "2"),
    ]
    .concat();
    exact(&node("range", "float", &ins), &[2.0]);
}

#[test]
fn range_negative_gamma_at_zero_gives_outlow() {
    let ins = [
        f("in", "0"),
        f("gamma", "-2"),
        f("outlow", "0.2"),
        f("outhigh", "0.8"),
    ]
    .concat();
    exact(&node("range", "float", &ins), &[0.2]);
}

#[test]
fn range_clamp_with_inverted_output_gives_outhigh() {
    // Reference (oracle): 0 for in 0.3, outlow 1, outhigh 0, doclamp.
    let ins = [f("in", "0.3"), f("outlow", "1"), f("outhigh", "0")].concat()
        + r#"<input name="doclamp" type="boolean" value="true"/>"#;
    exact(&node("range", "float", &ins), &[0.0]);
    let ins = [f("in", "0.9"), f("outlow", "1"), f("outhigh", "0.5")].concat()
        + r#"<input name="doclamp" type="boolean" value="true"/>"#;
    exact(&node("range", "float", &ins), &[0.5]);
}

#[test]
fn smoothstep_inverted_or_empty_range_is_a_step_at_high() {
    let ss = |x: &str, lo: &str, hi: &str| {
        node(
            "smoothstep",
            "float",
            &[f("in", x), f("low", lo), f("high", hi)].concat(),
        )
    };
    exact(&ss("0.5", "1", "0"), &[1.0]);
    exact(&ss("-0.5", "1", "0"), &[0.0]);
    exact(&ss("0.5", "0.5", "0.5"), &[1.0]);
    exact(&ss("0.4999", "0.5", "0.5"), &[0.0]);
    let ins = r#"<input name="in" type="vector2" value="0.7, 0.2"/><input name="low" type="float" value="0.6"/><input name="high" type="float" value="0.3"/>"#;
    exact(&node("smoothstep", "vector2", ins), &[1.0, 0.0]);
}

#[test]
fn smoothstep_nan_gives_zero() {
    // Reference (oracle, NaN from 0/0): 0 for (0, 1) and for (1, 0).
    let ss = |lo: &str, hi: &str| {
        node(
            "smoothstep",
            "float",
            &[f("in", "NaN"), f("low", lo), f("high", hi)].concat(),
        )
    };
    exact(&ss("0", "1"), &[0.0]);
    exact(&ss("1", "0"), &[0.0]);
    let ins = r#"<input name="in" type="color3" value="NaN, 0.5, inf"/>"#;
    exact(&node("smoothstep", "color3", ins), &[0.0, 0.5, 1.0]);
}

#[test]
fn hsvtorgb_nan_hue_takes_sextant_zero() {
    let ins = r#"<input name="in" type="color3" value="NaN, 0.5, 0.8"/>"#;
    exact(&node("hsvtorgb", "color3", ins), &[0.8, f64::NAN, 0.4]);
    let ins = r#"<input name="in" type="color3" value="inf, 0.5, 0.8"/>"#;
    exact(&node("hsvtorgb", "color3", ins), &[0.8, f64::NAN, 0.4]);
}

#[test]
fn rgbtohsv_nonpositive_max_gives_zero_saturation() {
    let ins = r#"<input name="in" type="color3" value="-0.2, -0.5, 0"/>"#;
    exact(&node("rgbtohsv", "color3", ins), &[0.0, 0.0, 0.0]);
    let ins = r#"<input name="in" type="color3" value="-0.2, -0.5, -0.1"/>"#;
    exact(&node("rgbtohsv", "color3", ins), &[0.0, 0.0, -0.1]);
    let ins = r#"<input name="in" type="color4" value="0.4, 0.4, 0.4, 0.5"/>"#;
    exact(&node("rgbtohsv", "color4", ins), &[0.0, 0.0, 0.4, 0.5]);
}

#[test]
fn colorcorrect_gamma_zero_follows_range() {
    // gamma 0: each channel becomes sign(channel) after saturate, so 1 for positive ones.
    let ins = r#"<input name="in" type="color3" value="0.8, 0.3, 0.1"/><input name="gamma" type="float" value="0"/>"#;
    exact(&node("colorcorrect", "color3", ins), &[1.0, 1.0, 1.0]);
}

/// saturate: llvmpipe's strict mix `gray*(1-a) + c*a` on the grey lanes (they share `bg`
/// and the weight), the fast `alpha + a*(alpha - alpha)` on alpha; `dot` as
/// `x.x*w.x + (x.y*w.y + x.z*w.z)`. Bit for bit in both precisions.
#[test]
fn saturate_mix_forms() {
    fn go<R: Real>() {
        let body = r#"<saturate name="n" type="color4"><input name="in" type="color4" value="0.7, -0.2, 1.4, 0.35"/><input name="amount" type="float" value="2.2"/><input name="lumacoeffs" type="color3" value="0.25, 0.5, 0.25"/></saturate><output name="out" type="color4" nodename="n"/>"#;
        let l = |x: f64| R::lit(x as f32 as f64);
        let c = [l(0.7), l(-0.2), l(1.4), l(0.35)];
        let w = [l(0.25), l(0.5), l(0.25)];
        let a = l(2.2);
        let g = c[0] * w[0] + (c[1] * w[1] + c[2] * w[2]);
        let s = |x: R| g * (R::ONE - a) + x * a;
        check::<R>(body, &[s(c[0]), s(c[1]), s(c[2]), c[3] + a * (c[3] - c[3])]);
    }
    go::<f32>();
    go::<f64>();
}
