//! Interpreter tests for the compositing nodes (src/interp/ops/compositing.rs): the
//! degenerate rows of docs/semantics.md, and ordinary values against the
//! reference.
//!
//! Reference values come from an oracle bake of the nodegraphs below (compositing.mtlx
//! (MaterialX 1.39.5 GLSL on llvmpipe, `mxref.py bake --size 1`); every case here is one
//! nodegraph of that document. Tolerance 1e-5 * max(1, |ref|) (all arithmetic).

use crate::common::*;

// ---- reference cases (generated from the oracle bake) ----

const PLUS: &[Case] = &[
    (
        "plus_float",
        "float",
        r#"<plus name="n" type="float"><input name="fg" type="float" value="0.63"/><input name="bg" type="float" value="0.34"/><input name="mix" type="float" value="0.7"/></plus><output name="out" type="float" nodename="n"/>"#,
        &[0.781],
    ),
    (
        "plus_color3",
        "color3",
        r#"<plus name="n" type="color3"><input name="fg" type="color3" value="0.63, 0.2, 0.9"/><input name="bg" type="color3" value="0.34, 0.75, 0.1"/><input name="mix" type="float" value="0.7"/></plus><output name="out" type="color3" nodename="n"/>"#,
        &[0.781, 0.89, 0.73],
    ),
    (
        "plus_color4",
        "color4",
        r#"<plus name="n" type="color4"><input name="fg" type="color4" value="0.63, 0.2, 0.9, 0.55"/><input name="bg" type="color4" value="0.34, 0.75, 0.1, 0.8"/><input name="mix" type="float" value="0.7"/></plus><output name="out" type="color4" nodename="n"/>"#,
        &[0.781, 0.89, 0.73, 1.185],
    ),
    (
        "plus_float_b",
        "float",
        r#"<plus name="n" type="float"><input name="fg" type="float" value="-1.3"/><input name="bg" type="float" value="2.45"/></plus><output name="out" type="float" nodename="n"/>"#,
        &[1.1500001],
    ),
];
const MINUS: &[Case] = &[
    (
        "minus_float",
        "float",
        r#"<minus name="n" type="float"><input name="fg" type="float" value="0.63"/><input name="bg" type="float" value="0.34"/><input name="mix" type="float" value="0.7"/></minus><output name="out" type="float" nodename="n"/>"#,
        &[-0.10099999],
    ),
    (
        "minus_color3",
        "color3",
        r#"<minus name="n" type="color3"><input name="fg" type="color3" value="0.63, 0.2, 0.9"/><input name="bg" type="color3" value="0.34, 0.75, 0.1"/><input name="mix" type="float" value="0.7"/></minus><output name="out" type="color3" nodename="n"/>"#,
        &[-0.10099999, 0.61, -0.53],
    ),
    (
        "minus_color4",
        "color4",
        r#"<minus name="n" type="color4"><input name="fg" type="color4" value="0.63, 0.2, 0.9, 0.55"/><input name="bg" type="color4" value="0.34, 0.75, 0.1, 0.8"/><input name="mix" type="float" value="0.7"/></minus><output name="out" type="color4" nodename="n"/>"#,
        &[-0.10099999, 0.61, -0.53, 0.41500002],
    ),
    (
        "minus_float_b",
        "float",
        r#"<minus name="n" type="float"><input name="fg" type="float" value="-1.3"/><input name="bg" type="float" value="2.45"/></minus><output name="out" type="float" nodename="n"/>"#,
        &[3.75],
    ),
];
const DIFFERENCE: &[Case] = &[
    (
        "difference_float",
        "float",
        r#"<difference name="n" type="float"><input name="fg" type="float" value="0.63"/><input name="bg" type="float" value="0.34"/><input name="mix" type="float" value="0.7"/></difference><output name="out" type="float" nodename="n"/>"#,
        &[0.305],
    ),
    (
        "difference_color3",
        "color3",
        r#"<difference name="n" type="color3"><input name="fg" type="color3" value="0.63, 0.2, 0.9"/><input name="bg" type="color3" value="0.34, 0.75, 0.1"/><input name="mix" type="float" value="0.7"/></difference><output name="out" type="color3" nodename="n"/>"#,
        &[0.305, 0.61, 0.5899999],
    ),
    (
        "difference_color4",
        "color4",
        r#"<difference name="n" type="color4"><input name="fg" type="color4" value="0.63, 0.2, 0.9, 0.55"/><input name="bg" type="color4" value="0.34, 0.75, 0.1, 0.8"/><input name="mix" type="float" value="0.7"/></difference><output name="out" type="color4" nodename="n"/>"#,
        &[0.305, 0.61, 0.5899999, 0.41500002],
    ),
    (
        "difference_float_b",
        "float",
        r#"<difference name="n" type="float"><input name="fg" type="float" value="-1.3"/><input name="bg" type="float" value="2.45"/></difference><output name="out" type="float" nodename="n"/>"#,
        &[3.75],
    ),
];
const BURN: &[Case] = &[
    (
        "burn_float",
        "float",
        r#"<burn name="n" type="float"><input name="fg" type="float" value="0.63"/><input name="bg" type="float" value="0.34"/><input name="mix" type="float" value="0.7"/></burn><output name="out" type="float" nodename="n"/>"#,
        &[0.06866671],
    ),
    (
        "burn_color3",
        "color3",
        r#"<burn name="n" type="color3"><input name="fg" type="color3" value="0.63, 0.2, 0.9"/><input name="bg" type="color3" value="0.34, 0.75, 0.1"/><input name="mix" type="float" value="0.7"/></burn><output name="out" type="color3" nodename="n"/>"#,
        &[0.06866671, 0.050000012, 0.030000001],
    ),
    (
        "burn_color4",
        "color4",
        r#"<burn name="n" type="color4"><input name="fg" type="color4" value="0.63, 0.2, 0.9, 0.55"/><input name="bg" type="color4" value="0.34, 0.75, 0.1, 0.8"/><input name="mix" type="float" value="0.7"/></burn><output name="out" type="color4" nodename="n"/>"#,
        &[0.06866671, 0.050000012, 0.030000001, 0.68545455],
    ),
    (
        "burn_float_b",
        "float",
        r#"<burn name="n" type="float"><input name="fg" type="float" value="-1.3"/><input name="bg" type="float" value="2.45"/></burn><output name="out" type="float" nodename="n"/>"#,
        &[-0.1153847],
    ),
];
const DODGE: &[Case] = &[
    (
        "dodge_float",
        "float",
        r#"<dodge name="n" type="float"><input name="fg" type="float" value="0.63"/><input name="bg" type="float" value="0.34"/><input name="mix" type="float" value="0.7"/></dodge><output name="out" type="float" nodename="n"/>"#,
        &[0.74524325],
    ),
    (
        "dodge_color3",
        "color3",
        r#"<dodge name="n" type="color3"><input name="fg" type="color3" value="0.63, 0.2, 0.9"/><input name="bg" type="color3" value="0.34, 0.75, 0.1"/><input name="mix" type="float" value="0.7"/></dodge><output name="out" type="color3" nodename="n"/>"#,
        &[0.74524325, 0.88125, 0.7299998],
    ),
    (
        "dodge_color4",
        "color4",
        r#"<dodge name="n" type="color4"><input name="fg" type="color4" value="0.63, 0.2, 0.9, 0.55"/><input name="bg" type="color4" value="0.34, 0.75, 0.1, 0.8"/><input name="mix" type="float" value="0.7"/></dodge><output name="out" type="color4" nodename="n"/>"#,
        &[0.74524325, 0.88125, 0.7299998, 1.4844445],
    ),
    (
        "dodge_float_b",
        "float",
        r#"<dodge name="n" type="float"><input name="fg" type="float" value="-1.3"/><input name="bg" type="float" value="2.45"/></dodge><output name="out" type="float" nodename="n"/>"#,
        &[1.0652174],
    ),
];
const SCREEN: &[Case] = &[
    (
        "screen_float",
        "float",
        r#"<screen name="n" type="float"><input name="fg" type="float" value="0.63"/><input name="bg" type="float" value="0.34"/><input name="mix" type="float" value="0.7"/></screen><output name="out" type="float" nodename="n"/>"#,
        &[0.63106],
    ),
    (
        "screen_color3",
        "color3",
        r#"<screen name="n" type="color3"><input name="fg" type="color3" value="0.63, 0.2, 0.9"/><input name="bg" type="color3" value="0.34, 0.75, 0.1"/><input name="mix" type="float" value="0.7"/></screen><output name="out" type="color3" nodename="n"/>"#,
        &[0.63106, 0.785, 0.66699994],
    ),
    (
        "screen_color4",
        "color4",
        r#"<screen name="n" type="color4"><input name="fg" type="color4" value="0.63, 0.2, 0.9, 0.55"/><input name="bg" type="color4" value="0.34, 0.75, 0.1, 0.8"/><input name="mix" type="float" value="0.7"/></screen><output name="out" type="color4" nodename="n"/>"#,
        &[0.63106, 0.785, 0.66699994, 0.87700003],
    ),
    (
        "screen_float_b",
        "float",
        r#"<screen name="n" type="float"><input name="fg" type="float" value="-1.3"/><input name="bg" type="float" value="2.45"/></screen><output name="out" type="float" nodename="n"/>"#,
        &[4.335],
    ),
];
const OVERLAY: &[Case] = &[
    (
        "overlay_float",
        "float",
        r#"<overlay name="n" type="float"><input name="fg" type="float" value="0.63"/><input name="bg" type="float" value="0.34"/><input name="mix" type="float" value="0.7"/></overlay><output name="out" type="float" nodename="n"/>"#,
        &[0.40188],
    ),
    (
        "overlay_color3",
        "color3",
        r#"<overlay name="n" type="color3"><input name="fg" type="color3" value="0.63, 0.2, 0.9"/><input name="bg" type="color3" value="0.34, 0.75, 0.1"/><input name="mix" type="float" value="0.7"/></overlay><output name="out" type="color3" nodename="n"/>"#,
        &[0.40188, 0.64500004, 0.15599999],
    ),
    (
        "overlay_color4",
        "color4",
        r#"<overlay name="n" type="color4"><input name="fg" type="color4" value="0.63, 0.2, 0.9, 0.55"/><input name="bg" type="color4" value="0.34, 0.75, 0.1, 0.8"/><input name="mix" type="float" value="0.7"/></overlay><output name="out" type="color4" nodename="n"/>"#,
        &[0.40188, 0.64500004, 0.15599999, 0.814],
    ),
    (
        "overlay_float_b",
        "float",
        r#"<overlay name="n" type="float"><input name="fg" type="float" value="-1.3"/><input name="bg" type="float" value="2.45"/></overlay><output name="out" type="float" nodename="n"/>"#,
        &[7.67],
    ),
    (
        "overlay_color3_hi",
        "color3",
        r#"<overlay name="n" type="color3"><input name="fg" type="color3" value="0.2, 0.7, 0.4"/><input name="bg" type="color3" value="0.5, 0.49, 0.8"/><input name="mix" type="float" value="0.6"/></overlay><output name="out" type="color3" nodename="n"/>"#,
        &[0.32, 0.6076, 0.776],
    ),
];
const PREMULT: &[Case] = &[(
    "premult_color4",
    "color4",
    r#"<premult name="n" type="color4"><input name="in" type="color4" value="0.3, 0.7, 1.3, 0.45"/></premult><output name="out" type="color4" nodename="n"/>"#,
    &[0.135, 0.315, 0.585, 0.45],
)];
const UNPREMULT: &[Case] = &[(
    "unpremult_color4",
    "color4",
    r#"<unpremult name="n" type="color4"><input name="in" type="color4" value="0.3, 0.7, 1.3, 0.45"/></unpremult><output name="out" type="color4" nodename="n"/>"#,
    &[0.6666667, 1.5555556, 2.8888888, 0.45],
)];
const DISJOINTOVER: &[Case] = &[
    (
        "disjointover_color4",
        "color4",
        r#"<disjointover name="n" type="color4"><input name="fg" type="color4" value="0.6, 0.3, 0.2, 0.7"/><input name="bg" type="color4" value="0.1, 0.5, 0.8, 0.6"/><input name="mix" type="float" value="0.8"/></disjointover><output name="out" type="color4" nodename="n"/>"#,
        &[0.54, 0.54, 0.64, 0.92],
    ),
    (
        "disjointover_color4_b",
        "color4",
        r#"<disjointover name="n" type="color4"><input name="fg" type="color4" value="0.2, 0.9, 0.4, 0.3"/><input name="bg" type="color4" value="0.7, 0.2, 0.5, 0.4"/></disjointover><output name="out" type="color4" nodename="n"/>"#,
        &[0.9, 1.1, 0.9, 0.70000005],
    ),
    (
        "disjointover_color4_low",
        "color4",
        r#"<disjointover name="n" type="color4"><input name="fg" type="color4" value="0.2, 0.3, 0.1, 0.25"/><input name="bg" type="color4" value="0.4, 0.1, 0.6, 0.5"/><input name="mix" type="float" value="0.9"/></disjointover><output name="out" type="color4" nodename="n"/>"#,
        &[0.58000004, 0.36999997, 0.69000006, 0.72499996],
    ),
];
const IN: &[Case] = &[
    (
        "in_color4",
        "color4",
        r#"<in name="n" type="color4"><input name="fg" type="color4" value="0.6, 0.3, 0.2, 0.7"/><input name="bg" type="color4" value="0.1, 0.5, 0.8, 0.6"/><input name="mix" type="float" value="0.8"/></in><output name="out" type="color4" nodename="n"/>"#,
        &[0.30800003, 0.244, 0.256, 0.45600003],
    ),
    (
        "in_color4_b",
        "color4",
        r#"<in name="n" type="color4"><input name="fg" type="color4" value="0.2, 0.9, 0.4, 0.3"/><input name="bg" type="color4" value="0.7, 0.2, 0.5, 0.4"/></in><output name="out" type="color4" nodename="n"/>"#,
        &[0.080000006, 0.35999998, 0.16000001, 0.120000005],
    ),
];
const MASK: &[Case] = &[
    (
        "mask_color4",
        "color4",
        r#"<mask name="n" type="color4"><input name="fg" type="color4" value="0.6, 0.3, 0.2, 0.7"/><input name="bg" type="color4" value="0.1, 0.5, 0.8, 0.6"/><input name="mix" type="float" value="0.8"/></mask><output name="out" type="color4" nodename="n"/>"#,
        &[0.076000005, 0.38, 0.60800004, 0.45600003],
    ),
    (
        "mask_color4_b",
        "color4",
        r#"<mask name="n" type="color4"><input name="fg" type="color4" value="0.2, 0.9, 0.4, 0.3"/><input name="bg" type="color4" value="0.7, 0.2, 0.5, 0.4"/></mask><output name="out" type="color4" nodename="n"/>"#,
        &[0.21000001, 0.060000002, 0.15, 0.120000005],
    ),
];
const MATTE: &[Case] = &[
    (
        "matte_color4",
        "color4",
        r#"<matte name="n" type="color4"><input name="fg" type="color4" value="0.6, 0.3, 0.2, 0.7"/><input name="bg" type="color4" value="0.1, 0.5, 0.8, 0.6"/><input name="mix" type="float" value="0.8"/></matte><output name="out" type="color4" nodename="n"/>"#,
        &[0.38000003, 0.388, 0.464, 0.824],
    ),
    (
        "matte_color4_b",
        "color4",
        r#"<matte name="n" type="color4"><input name="fg" type="color4" value="0.2, 0.9, 0.4, 0.3"/><input name="bg" type="color4" value="0.7, 0.2, 0.5, 0.4"/></matte><output name="out" type="color4" nodename="n"/>"#,
        &[0.54999995, 0.41000003, 0.47, 0.58000004],
    ),
];
const OUT: &[Case] = &[
    (
        "out_color4",
        "color4",
        r#"<out name="n" type="color4"><input name="fg" type="color4" value="0.6, 0.3, 0.2, 0.7"/><input name="bg" type="color4" value="0.1, 0.5, 0.8, 0.6"/><input name="mix" type="float" value="0.8"/></out><output name="out" type="color4" nodename="n"/>"#,
        &[0.212, 0.196, 0.224, 0.34399998],
    ),
    (
        "out_color4_b",
        "color4",
        r#"<out name="n" type="color4"><input name="fg" type="color4" value="0.2, 0.9, 0.4, 0.3"/><input name="bg" type="color4" value="0.7, 0.2, 0.5, 0.4"/></out><output name="out" type="color4" nodename="n"/>"#,
        &[0.120000005, 0.54, 0.24000001, 0.18],
    ),
];
const OVER: &[Case] = &[
    (
        "over_color4",
        "color4",
        r#"<over name="n" type="color4"><input name="fg" type="color4" value="0.6, 0.3, 0.2, 0.7"/><input name="bg" type="color4" value="0.1, 0.5, 0.8, 0.6"/><input name="mix" type="float" value="0.8"/></over><output name="out" type="color4" nodename="n"/>"#,
        &[0.524, 0.46, 0.51199996, 0.824],
    ),
    (
        "over_color4_b",
        "color4",
        r#"<over name="n" type="color4"><input name="fg" type="color4" value="0.2, 0.9, 0.4, 0.3"/><input name="bg" type="color4" value="0.7, 0.2, 0.5, 0.4"/></over><output name="out" type="color4" nodename="n"/>"#,
        &[0.69, 1.04, 0.75, 0.58000004],
    ),
];
const INSIDE: &[Case] = &[
    (
        "inside_float",
        "float",
        r#"<inside name="n" type="float"><input name="in" type="float" value="0.77"/><input name="mask" type="float" value="0.3"/></inside><output name="out" type="float" nodename="n"/>"#,
        &[0.231],
    ),
    (
        "inside_color3",
        "color3",
        r#"<inside name="n" type="color3"><input name="in" type="color3" value="0.77, 1.2, -0.4"/><input name="mask" type="float" value="0.3"/></inside><output name="out" type="color3" nodename="n"/>"#,
        &[0.231, 0.36, -0.120000005],
    ),
    (
        "inside_color4",
        "color4",
        r#"<inside name="n" type="color4"><input name="in" type="color4" value="0.77, 1.2, -0.4, 0.6"/><input name="mask" type="float" value="0.65"/></inside><output name="out" type="color4" nodename="n"/>"#,
        &[0.50049996, 0.78000003, -0.26, 0.39000002],
    ),
];
const OUTSIDE: &[Case] = &[
    (
        "outside_float",
        "float",
        r#"<outside name="n" type="float"><input name="in" type="float" value="0.77"/><input name="mask" type="float" value="0.3"/></outside><output name="out" type="float" nodename="n"/>"#,
        &[0.539],
    ),
    (
        "outside_color3",
        "color3",
        r#"<outside name="n" type="color3"><input name="in" type="color3" value="0.77, 1.2, -0.4"/><input name="mask" type="float" value="0.3"/></outside><output name="out" type="color3" nodename="n"/>"#,
        &[0.539, 0.84000003, -0.28],
    ),
    (
        "outside_color4",
        "color4",
        r#"<outside name="n" type="color4"><input name="in" type="color4" value="0.77, 1.2, -0.4, 0.6"/><input name="mask" type="float" value="0.65"/></outside><output name="out" type="color4" nodename="n"/>"#,
        &[0.26950002, 0.42000005, -0.14000002, 0.21000002],
    ),
];
const MIX: &[Case] = &[
    (
        "mix_float",
        "float",
        r#"<mix name="n" type="float"><input name="fg" type="float" value="0.3"/><input name="bg" type="float" value="1.7"/><input name="mix" type="float" value="0.37"/></mix><output name="out" type="float" nodename="n"/>"#,
        &[1.1819999],
    ),
    (
        "mix_color3",
        "color3",
        r#"<mix name="n" type="color3"><input name="fg" type="color3" value="0.3, 0.71, 1.12"/><input name="bg" type="color3" value="1.7, 1.17, 0.64"/><input name="mix" type="float" value="0.37"/></mix><output name="out" type="color3" nodename="n"/>"#,
        &[1.1819999, 0.99979997, 0.8176],
    ),
    (
        "mix_color3_color3",
        "color3",
        r#"<mix name="n" type="color3"><input name="fg" type="color3" value="0.3, 0.71, 1.12"/><input name="bg" type="color3" value="1.7, 1.17, 0.64"/><input name="mix" type="color3" value="0.15, 0.35, 0.55"/></mix><output name="out" type="color3" nodename="n"/>"#,
        &[1.49, 1.009, 0.90400004],
    ),
    (
        "mix_color4",
        "color4",
        r#"<mix name="n" type="color4"><input name="fg" type="color4" value="0.3, 0.71, 1.12, 1.53"/><input name="bg" type="color4" value="1.7, 1.17, 0.64, 0.11"/><input name="mix" type="float" value="0.37"/></mix><output name="out" type="color4" nodename="n"/>"#,
        &[1.1819999, 0.99979997, 0.8176, 0.6354],
    ),
    (
        "mix_color4_color4",
        "color4",
        r#"<mix name="n" type="color4"><input name="fg" type="color4" value="0.3, 0.71, 1.12, 1.53"/><input name="bg" type="color4" value="1.7, 1.17, 0.64, 0.11"/><input name="mix" type="color4" value="0.15, 0.35, 0.55, 0.75"/></mix><output name="out" type="color4" nodename="n"/>"#,
        &[1.49, 1.009, 0.90400004, 1.175],
    ),
    (
        "mix_vector2",
        "vector2",
        r#"<mix name="n" type="vector2"><input name="fg" type="vector2" value="0.3, 0.71"/><input name="bg" type="vector2" value="1.7, 1.17"/><input name="mix" type="float" value="0.37"/></mix><output name="out" type="vector2" nodename="n"/>"#,
        &[1.1819999, 0.99979997],
    ),
    (
        "mix_vector2_vector2",
        "vector2",
        r#"<mix name="n" type="vector2"><input name="fg" type="vector2" value="0.3, 0.71"/><input name="bg" type="vector2" value="1.7, 1.17"/><input name="mix" type="vector2" value="0.15, 0.35"/></mix><output name="out" type="vector2" nodename="n"/>"#,
        &[1.49, 1.009],
    ),
    (
        "mix_vector3",
        "vector3",
        r#"<mix name="n" type="vector3"><input name="fg" type="vector3" value="0.3, 0.71, 1.12"/><input name="bg" type="vector3" value="1.7, 1.17, 0.64"/><input name="mix" type="float" value="0.37"/></mix><output name="out" type="vector3" nodename="n"/>"#,
        &[1.1819999, 0.99979997, 0.8176],
    ),
    (
        "mix_vector3_vector3",
        "vector3",
        r#"<mix name="n" type="vector3"><input name="fg" type="vector3" value="0.3, 0.71, 1.12"/><input name="bg" type="vector3" value="1.7, 1.17, 0.64"/><input name="mix" type="vector3" value="0.15, 0.35, 0.55"/></mix><output name="out" type="vector3" nodename="n"/>"#,
        &[1.49, 1.009, 0.90400004],
    ),
    (
        "mix_vector4",
        "vector4",
        r#"<mix name="n" type="vector4"><input name="fg" type="vector4" value="0.3, 0.71, 1.12, 1.53"/><input name="bg" type="vector4" value="1.7, 1.17, 0.64, 0.11"/><input name="mix" type="float" value="0.37"/></mix><output name="out" type="vector4" nodename="n"/>"#,
        &[1.1819999, 0.99979997, 0.8176, 0.6354],
    ),
    (
        "mix_vector4_vector4",
        "vector4",
        r#"<mix name="n" type="vector4"><input name="fg" type="vector4" value="0.3, 0.71, 1.12, 1.53"/><input name="bg" type="vector4" value="1.7, 1.17, 0.64, 0.11"/><input name="mix" type="vector4" value="0.15, 0.35, 0.55, 0.75"/></mix><output name="out" type="vector4" nodename="n"/>"#,
        &[1.49, 1.009, 0.90400004, 1.175],
    ),
    (
        "mix_float_out",
        "float",
        r#"<mix name="n" type="float"><input name="fg" type="float" value="-2.3"/><input name="bg" type="float" value="4.1"/><input name="mix" type="float" value="1.6"/></mix><output name="out" type="float" nodename="n"/>"#,
        &[-6.14],
    ),
];

// ---- ordinary values against the reference ----

#[test]
fn plus_reference() {
    oracle(PLUS, 1e-5);
}

#[test]
fn minus_reference() {
    oracle(MINUS, 1e-5);
}

#[test]
fn difference_reference() {
    oracle(DIFFERENCE, 1e-5);
}

#[test]
fn burn_reference() {
    oracle(BURN, 1e-5);
}

#[test]
fn dodge_reference() {
    oracle(DODGE, 1e-5);
}

#[test]
fn screen_reference() {
    oracle(SCREEN, 1e-5);
}

#[test]
fn overlay_reference() {
    oracle(OVERLAY, 1e-5);
}

#[test]
fn premult_reference() {
    oracle(PREMULT, 1e-5);
}

#[test]
fn unpremult_reference() {
    oracle(UNPREMULT, 1e-5);
}

#[test]
fn disjointover_reference() {
    oracle(DISJOINTOVER, 1e-5);
}

#[test]
fn in_reference() {
    oracle(IN, 1e-5);
}

#[test]
fn mask_reference() {
    oracle(MASK, 1e-5);
}

#[test]
fn matte_reference() {
    oracle(MATTE, 1e-5);
}

#[test]
fn out_reference() {
    oracle(OUT, 1e-5);
}

#[test]
fn over_reference() {
    oracle(OVER, 1e-5);
}

#[test]
fn inside_reference() {
    oracle(INSIDE, 1e-5);
}

#[test]
fn outside_reference() {
    oracle(OUTSIDE, 1e-5);
}

#[test]
fn mix_reference() {
    oracle(MIX, 1e-5);
}

/// The reference's `mix` on llvmpipe is `bg + mix * (fg - bg)`: bit for bit in f32.
#[test]
fn mix_is_the_fast_lerp() {
    fn go<R: Real>() {
        let body = r#"<mix name="n" type="float"><input name="fg" type="float" value="2.7028"/><input name="bg" type="float" value="0.0709"/><input name="mix" type="float" value="-2.135"/></mix><output name="out" type="float" nodename="n"/>"#;
        let (fg, bg, m) = (
            R::lit(2.7028f32 as f64),
            R::lit(0.0709f32 as f64),
            R::lit(-2.135f32 as f64),
        );
        check::<R>(body, &[bg + m * (fg - bg)]);
    }
    go::<f32>();
    go::<f64>();
}

// ---- docs/semantics.md ----

fn c4(name: &str, v: &str) -> String {
    format!(r#"<input name="{name}" type="color4" value="{v}"/>"#)
}

fn f(name: &str, v: &str) -> String {
    format!(r#"<input name="{name}" type="float" value="{v}"/>"#)
}

fn node(cat: &str, ty: &str, inputs: &str) -> String {
    format!(
        r#"<{cat} name="n" type="{ty}">{inputs}</{cat}><output name="out" type="{ty}" nodename="n"/>"#
    )
}

#[test]
fn unpremult_zero_alpha_gives_zero_rgb() {
    exact(
        &node("unpremult", "color4", &c4("in", "0.5, 0.2, 0, 0")),
        &[0.0, 0.0, 0.0, 0.0],
    );
    exact(
        &node("unpremult", "color4", &c4("in", "NaN, inf, -3, -0")),
        &[0.0, 0.0, 0.0, -0.0],
    );
}

#[test]
fn burn_near_zero_fg_gives_zero() {
    exact(
        &node(
            "burn",
            "float",
            &[f("fg", "0"), f("bg", "0.7"), f("mix", "0.3")].concat(),
        ),
        &[0.0],
    );
    exact(
        &node(
            "burn",
            "float",
            &[f("fg", "-9e-9"), f("bg", "0.7")].concat(),
        ),
        &[0.0],
    );
    // Per channel, alpha included; 2e-8 is above the 1e-8 threshold.
    fn go<R: Real>() {
        let ins = [
            c4("fg", "0, 0.5, 1e-9, 2e-8"),
            c4("bg", "0.2, 0.4, 0.6, 0.5"),
            f("mix", "1"),
        ]
        .concat();
        let l = |x: f32| R::lit(x as f64);
        let (one, z) = (R::ONE, R::ZERO);
        let burn = |fg: R, bg: R| one * (one - ((one - bg) / fg)) + ((one - one) * bg);
        let _ = z;
        check::<R>(
            &node("burn", "color4", &ins),
            &[z, burn(l(0.5), l(0.4)), z, burn(l(2e-8), l(0.5))],
        );
    }
    go::<f32>();
    go::<f64>();
}

#[test]
fn dodge_fg_near_one_gives_zero() {
    exact(
        &node(
            "dodge",
            "float",
            &[f("fg", "1"), f("bg", "0.7"), f("mix", "0.3")].concat(),
        ),
        &[0.0],
    );
    fn go<R: Real>() {
        let ins = [
            c4("fg", "1, 0.5, 1.000000001, 1"),
            c4("bg", "0.2, 0.4, 0.6, 0.5"),
            f("mix", "1"),
        ]
        .concat();
        let l = |x: f32| R::lit(x as f64);
        let (one, z) = (R::ONE, R::ZERO);
        let dodge = one * (l(0.4) / (one - l(0.5))) + ((one - one) * l(0.4));
        check::<R>(&node("dodge", "color4", &ins), &[z, dodge, z, z]);
    }
    go::<f32>();
    go::<f64>();
}

#[test]
fn disjointover_zero_bg_alpha_over_one_gives_zero_rgb() {
    // fg.a + bg.a > 1 with bg.a = 0: rgb 0, alpha min(sum, 1); then mixed with bg.
    let ins = [
        c4("fg", "0.5, 0.6, 0.7, 1.5"),
        c4("bg", "0.2, 0.3, 0.4, 0"),
        f("mix", "1"),
    ]
    .concat();
    exact(&node("disjointover", "color4", &ins), &[0.0, 0.0, 0.0, 1.0]);
    fn go<R: Real>() {
        let ins = [
            c4("fg", "0.5, 0.6, 0.7, 1.5"),
            c4("bg", "0.2, 0.3, 0.4, 0"),
            f("mix", "0.5"),
        ]
        .concat();
        let l = |x: f32| R::lit(x as f64);
        let h = R::HALF;
        let m = |x: R, bg: R| x * h + (R::ONE - h) * bg;
        check::<R>(
            &node("disjointover", "color4", &ins),
            &[
                m(R::ZERO, l(0.2)),
                m(R::ZERO, l(0.3)),
                m(R::ZERO, l(0.4)),
                m(R::ONE, R::ZERO),
            ],
        );
    }
    go::<f32>();
    go::<f64>();
}

/// fg: color (0.1, 0.2, 0.3), transparency 0.6 (from convert_color4_surfaceshader).
const SHADER_FG: &str = r#"<convert name="s1" type="surfaceshader"><input name="in" type="color4" value="0.25, 0.5, 0.75, 0.4"/></convert>"#;
/// bg: color (0.9, 0.8, 0.7), transparency 0.
const SHADER_BG: &str = r#"<convert name="s2" type="surfaceshader"><input name="in" type="color3" value="0.9, 0.8, 0.7"/></convert>"#;

fn shader_mix(fg: bool, bg: bool, w: &str) -> String {
    let mut s = String::from(SHADER_FG) + SHADER_BG + r#"<mix name="n" type="surfaceshader">"#;
    if fg {
        s += r#"<input name="fg" type="surfaceshader" nodename="s1"/>"#;
    }
    if bg {
        s += r#"<input name="bg" type="surfaceshader" nodename="s2"/>"#;
    }
    s + &f("mix", w) + r#"</mix><output name="out" type="surfaceshader" nodename="n"/>"#
}

fn shader_case<R: Real>(fg: bool, bg: bool) {
    let l = |x: f32| R::lit(x as f64);
    let lerp = |x: R, y: R, a: R| x + a * (y - x);
    let w = l(0.3);
    let al = l(0.4);
    let (c1, t1) = (
        [l(0.25) * al, l(0.5) * al, l(0.75) * al],
        R::ONE + al * (R::ZERO - R::ONE),
    );
    let (c2, t2) = ([l(0.9), l(0.8), l(0.7)], R::ZERO);
    let z = R::ZERO;
    let (c1, t1) = if fg { (c1, t1) } else { ([z; 3], z) };
    let (c2, t2) = if bg { (c2, t2) } else { ([z; 3], z) };
    let want = [
        lerp(c2[0], c1[0], w),
        lerp(c2[1], c1[1], w),
        lerp(c2[2], c1[2], w),
        lerp(t2, t1, w),
    ];
    check::<R>(&shader_mix(fg, bg, "0.3"), &want);
}

#[test]
fn mix_surfaceshader_lerps_color_and_transparency() {
    // Output lanes: colour, then transparency.x.
    shader_case::<f32>(true, true);
    shader_case::<f64>(true, true);
}

#[test]
fn mix_surfaceshader_unconnected_side_is_the_zero_shader() {
    for (fg, bg) in [(true, false), (false, true)] {
        shader_case::<f32>(fg, bg);
        shader_case::<f64>(fg, bg);
    }
}

#[test]
fn mix_surfaceshader_without_inputs_has_no_value() {
    let body = doc(&shader_mix(false, false, "0.3"));
    let ctx = ShadingContext::bake(0.5, 0.5);
    assert_eq!(eval_str::<f32>(&body, "ng/out", &ctx, false), Ok(None));
    assert_eq!(eval_str::<f64>(&body, "ng/out", &ctx, false), Ok(None));
}

#[test]
fn mix_displacement_and_volume_shaders_have_no_value() {
    let ctx = ShadingContext::bake(0.5, 0.5);
    for ty in ["displacementshader", "volumeshader"] {
        let body = doc(&format!(
            r#"<mix name="n" type="{ty}"><input name="mix" type="float" value="0.5"/></mix><output name="out" type="{ty}" nodename="n"/>"#
        ));
        assert_eq!(
            eval_str::<f32>(&body, "ng/out", &ctx, false),
            Ok(None),
            "{ty}"
        );
        assert_eq!(
            eval_str::<f64>(&body, "ng/out", &ctx, false),
            Ok(None),
            "{ty}"
        );
    }
}
