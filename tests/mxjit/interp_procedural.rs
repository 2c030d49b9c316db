//! Procedural, noise, shape, geometric, application and shader family interpreter tests.
//!
//! The `oracle_*` tests compare with values baked by the reference oracle
//! (`xvfb-run -a /opt/mxref/bin/python ../shared/oracle/mxref.py bake DOC --size N`) from the
//! documents below (written to /tmp/pp/gen/<name>.mtlx for the bakes): pixel (col, row) of
//! an N x N bake, its RGBA bits, whether our f32 result was bit-identical, and whether the
//! bake's screen derivatives are reproduced with a footprint (1/N, 0, 0, -1/N). Tolerance
//! 1e-5 * max(1, |ref|) for arithmetic, 1e-4 for noise, random, flake and atan; f32 results
//! marked bit-identical must match bit for bit. The degenerate-input tests follow the rows
//! of docs/semantics.md and docs/semantics.md, in f32 and f64.

use std::sync::Arc;

use mxjit::interp::{eval_str, Interp, V};
use mxjit::types::Value;
use mxjit_runtime::context::{GeomProp, GeomPropValue};
use mxjit_runtime::{Real, ShadingContext};

const PROC: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="ng">
    <ramplr name="rlr_f" type="float"><input name="valuel" type="float" value="0.123457" /><input name="valuer" type="float" value="2.71828" /></ramplr>
    <output name="ramplr_float" type="float" nodename="rlr_f" />
    <ramplr name="rlr_c3" type="color3"><input name="valuel" type="color3" value="0.1, 0.2, 0.3" /><input name="valuer" type="color3" value="0.9, -0.4, 3.3" /></ramplr>
    <output name="ramplr_color3" type="color3" nodename="rlr_c3" />
    <ramplr name="rlr_v4" type="vector4"><input name="valuel" type="vector4" value="0.1, 0.2, 0.3, 0.7" /><input name="valuer" type="vector4" value="0.9, -0.4, 3.3, -1.25" /></ramplr>
    <output name="ramplr_vector4" type="vector4" nodename="rlr_v4" />
    <ramptb name="rtb_v2" type="vector2"><input name="valuet" type="vector2" value="0.31, 0.77" /><input name="valueb" type="vector2" value="-1.9, 0.052" /></ramptb>
    <output name="ramptb_vector2" type="vector2" nodename="rtb_v2" />
    <ramptb name="rtb_c4" type="color4"><input name="valuet" type="color4" value="0.31, 0.77, 0.2, 1" /><input name="valueb" type="color4" value="-1.9, 0.052, 0.9, 0.3" /></ramptb>
    <output name="ramptb_color4" type="color4" nodename="rtb_c4" />
    <ramp4 name="r4_f" type="float"><input name="valuetl" type="float" value="0.11" /><input name="valuetr" type="float" value="0.73" /><input name="valuebl" type="float" value="1.37" /><input name="valuebr" type="float" value="-0.29" /></ramp4>
    <output name="ramp4_float" type="float" nodename="r4_f" />
    <ramp4 name="r4_c3" type="color3"><input name="valuetl" type="color3" value="0.11, 0.2, 0.3" /><input name="valuetr" type="color3" value="0.73, 0.1, 0.9" /><input name="valuebl" type="color3" value="1.37, 0.5, 0.5" /><input name="valuebr" type="color3" value="-0.29, 0.77, 0.123" /></ramp4>
    <output name="ramp4_color3" type="color3" nodename="r4_c3" />
    <ramp4 name="r4_v3" type="vector3"><input name="valuetl" type="vector3" value="0.11, 0.2, 0.3" /><input name="valuetr" type="vector3" value="0.73, 0.1, 0.9" /><input name="valuebl" type="vector3" value="1.37, 0.5, 0.5" /><input name="valuebr" type="vector3" value="-0.29, 0.77, 0.123" /></ramp4>
    <output name="ramp4_vector3" type="vector3" nodename="r4_v3" />
    <splitlr name="slr_f" type="float"><input name="valuel" type="float" value="0.123457" /><input name="valuer" type="float" value="2.71828" /><input name="center" type="float" value="0.4" /></splitlr>
    <output name="splitlr_float" type="float" nodename="slr_f" />
    <splitlr name="slr_f2" type="float"><input name="valuel" type="float" value="0.123457" /><input name="valuer" type="float" value="2.71828" /><input name="center" type="float" value="0.61" /></splitlr>
    <output name="splitlr_float2" type="float" nodename="slr_f2" />
    <splitlr name="slr_c3" type="color3"><input name="valuel" type="color3" value="0.1, 0.2, 0.3" /><input name="valuer" type="color3" value="0.9, -0.4, 3.3" /><input name="center" type="float" value="0.3" /></splitlr>
    <output name="splitlr_color3" type="color3" nodename="slr_c3" />
    <splittb name="stb_f" type="float"><input name="valuet" type="float" value="0.123457" /><input name="valueb" type="float" value="2.71828" /><input name="center" type="float" value="0.4" /></splittb>
    <output name="splittb_float" type="float" nodename="stb_f" />
    <splittb name="stb_v4" type="vector4"><input name="valuet" type="vector4" value="0.1, 0.2, 0.3, 0.7" /><input name="valueb" type="vector4" value="0.9, -0.4, 3.3, -1.25" /><input name="center" type="float" value="0.55" /></splittb>
    <output name="splittb_vector4" type="vector4" nodename="stb_v4" />
  </nodegraph>
</materialx>"#;

const NOISE: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="ng">
<texcoord name="tc" type="vector2" />
<multiply name="uv" type="vector2"><input name="in1" type="vector2" nodename="tc" /><input name="in2" type="float" value="7.3" /></multiply>
<position name="pos" type="vector3" />
<multiply name="p" type="vector3"><input name="in1" type="vector3" nodename="pos" /><input name="in2" type="float" value="5.7" /></multiply>
<noise2d name="n1" type="float"><input name="amplitude" type="float" value="0.75" /><input name="pivot" type="float" value="0.25" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_float_1" type="float" nodename="n1" />
<fractal2d name="n2" type="float"><input name="amplitude" type="float" value="0.75" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_float_2" type="float" nodename="n2" />
<noise2d name="n3" type="vector2"><input name="amplitude" type="vector2" value="0.75, 1.5" /><input name="pivot" type="float" value="0.25" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_vector2_3" type="vector2" nodename="n3" />
<noise2d name="n4" type="vector2"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_vector2_4" type="vector2" nodename="n4" />
<fractal2d name="n5" type="vector2"><input name="amplitude" type="vector2" value="0.75, 1.5" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_vector2_5" type="vector2" nodename="n5" />
<fractal2d name="n6" type="vector2"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_vector2_6" type="vector2" nodename="n6" />
<noise2d name="n7" type="vector3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="pivot" type="float" value="0.25" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_vector3_7" type="vector3" nodename="n7" />
<noise2d name="n8" type="vector3"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_vector3_8" type="vector3" nodename="n8" />
<fractal2d name="n9" type="vector3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_vector3_9" type="vector3" nodename="n9" />
<fractal2d name="n10" type="vector3"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_vector3_10" type="vector3" nodename="n10" />
<noise2d name="n11" type="vector4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="pivot" type="float" value="0.25" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_vector4_11" type="vector4" nodename="n11" />
<noise2d name="n12" type="vector4"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_vector4_12" type="vector4" nodename="n12" />
<fractal2d name="n13" type="vector4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_vector4_13" type="vector4" nodename="n13" />
<fractal2d name="n14" type="vector4"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_vector4_14" type="vector4" nodename="n14" />
<noise2d name="n15" type="color3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="pivot" type="float" value="0.25" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_color3_15" type="color3" nodename="n15" />
<noise2d name="n16" type="color3"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_color3_16" type="color3" nodename="n16" />
<fractal2d name="n17" type="color3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_color3_17" type="color3" nodename="n17" />
<fractal2d name="n18" type="color3"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_color3_18" type="color3" nodename="n18" />
<noise2d name="n19" type="color4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="pivot" type="float" value="0.25" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_color4_19" type="color4" nodename="n19" />
<noise2d name="n20" type="color4"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="texcoord" type="vector2" nodename="uv" /></noise2d>
<output name="noise2d_color4_20" type="color4" nodename="n20" />
<fractal2d name="n21" type="color4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_color4_21" type="color4" nodename="n21" />
<fractal2d name="n22" type="color4"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="texcoord" type="vector2" nodename="uv" /></fractal2d>
<output name="fractal2d_color4_22" type="color4" nodename="n22" />
<cellnoise2d name="n23" type="float"><input name="texcoord" type="vector2" nodename="uv" /></cellnoise2d>
<output name="cellnoise2d_float_23" type="float" nodename="n23" />
<worleynoise2d name="n24" type="float"><input name="jitter" type="float" value="0.8" /><input name="style" type="integer" value="0" /><input name="texcoord" type="vector2" nodename="uv" /></worleynoise2d>
<output name="worleynoise2d_float_24" type="float" nodename="n24" />
<worleynoise2d name="n25" type="float"><input name="jitter" type="float" value="1.2" /><input name="style" type="integer" value="1" /><input name="texcoord" type="vector2" nodename="uv" /></worleynoise2d>
<output name="worleynoise2d_float_25" type="float" nodename="n25" />
<worleynoise2d name="n26" type="vector2"><input name="jitter" type="float" value="0.8" /><input name="style" type="integer" value="0" /><input name="texcoord" type="vector2" nodename="uv" /></worleynoise2d>
<output name="worleynoise2d_vector2_26" type="vector2" nodename="n26" />
<worleynoise2d name="n27" type="vector2"><input name="jitter" type="float" value="1.2" /><input name="style" type="integer" value="1" /><input name="texcoord" type="vector2" nodename="uv" /></worleynoise2d>
<output name="worleynoise2d_vector2_27" type="vector2" nodename="n27" />
<worleynoise2d name="n28" type="vector3"><input name="jitter" type="float" value="0.8" /><input name="style" type="integer" value="0" /><input name="texcoord" type="vector2" nodename="uv" /></worleynoise2d>
<output name="worleynoise2d_vector3_28" type="vector3" nodename="n28" />
<worleynoise2d name="n29" type="vector3"><input name="jitter" type="float" value="1.2" /><input name="style" type="integer" value="1" /><input name="texcoord" type="vector2" nodename="uv" /></worleynoise2d>
<output name="worleynoise2d_vector3_29" type="vector3" nodename="n29" />
<unifiednoise2d name="n30" type="float"><input name="type" type="integer" value="0" /><input name="freq" type="vector2" value="1.5, 0.7" /><input name="offset" type="vector2" value="0.25, -0.5" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="texcoord" type="vector2" nodename="uv" /></unifiednoise2d>
<output name="unifiednoise2d_float_30" type="float" nodename="n30" />
<unifiednoise2d name="n31" type="float"><input name="type" type="integer" value="1" /><input name="freq" type="vector2" value="1.5, 0.7" /><input name="offset" type="vector2" value="0.25, -0.5" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="texcoord" type="vector2" nodename="uv" /></unifiednoise2d>
<output name="unifiednoise2d_float_31" type="float" nodename="n31" />
<unifiednoise2d name="n32" type="float"><input name="type" type="integer" value="2" /><input name="freq" type="vector2" value="1.5, 0.7" /><input name="offset" type="vector2" value="0.25, -0.5" /><input name="jitter" type="float" value="0.9" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="texcoord" type="vector2" nodename="uv" /></unifiednoise2d>
<output name="unifiednoise2d_float_32" type="float" nodename="n32" />
<unifiednoise2d name="n33" type="float"><input name="type" type="integer" value="3" /><input name="freq" type="vector2" value="1.5, 0.7" /><input name="offset" type="vector2" value="0.25, -0.5" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="texcoord" type="vector2" nodename="uv" /></unifiednoise2d>
<output name="unifiednoise2d_float_33" type="float" nodename="n33" />
<unifiednoise2d name="n34" type="float"><input name="type" type="integer" value="4" /><input name="freq" type="vector2" value="1.5, 0.7" /><input name="offset" type="vector2" value="0.25, -0.5" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="texcoord" type="vector2" nodename="uv" /></unifiednoise2d>
<output name="unifiednoise2d_float_34" type="float" nodename="n34" />
<unifiednoise2d name="n35" type="float"><input name="type" type="integer" value="1" /><input name="jitter" type="float" value="1.00002" /><input name="texcoord" type="vector2" nodename="uv" /></unifiednoise2d>
<output name="unifiednoise2d_float_35" type="float" nodename="n35" />
<noise3d name="n36" type="float"><input name="amplitude" type="float" value="0.75" /><input name="pivot" type="float" value="0.25" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_float_36" type="float" nodename="n36" />
<fractal3d name="n37" type="float"><input name="amplitude" type="float" value="0.75" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_float_37" type="float" nodename="n37" />
<noise3d name="n38" type="vector2"><input name="amplitude" type="vector2" value="0.75, 1.5" /><input name="pivot" type="float" value="0.25" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_vector2_38" type="vector2" nodename="n38" />
<noise3d name="n39" type="vector2"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_vector2_39" type="vector2" nodename="n39" />
<fractal3d name="n40" type="vector2"><input name="amplitude" type="vector2" value="0.75, 1.5" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_vector2_40" type="vector2" nodename="n40" />
<fractal3d name="n41" type="vector2"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_vector2_41" type="vector2" nodename="n41" />
<noise3d name="n42" type="vector3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="pivot" type="float" value="0.25" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_vector3_42" type="vector3" nodename="n42" />
<noise3d name="n43" type="vector3"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_vector3_43" type="vector3" nodename="n43" />
<fractal3d name="n44" type="vector3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_vector3_44" type="vector3" nodename="n44" />
<fractal3d name="n45" type="vector3"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_vector3_45" type="vector3" nodename="n45" />
<noise3d name="n46" type="vector4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="pivot" type="float" value="0.25" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_vector4_46" type="vector4" nodename="n46" />
<noise3d name="n47" type="vector4"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_vector4_47" type="vector4" nodename="n47" />
<fractal3d name="n48" type="vector4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_vector4_48" type="vector4" nodename="n48" />
<fractal3d name="n49" type="vector4"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_vector4_49" type="vector4" nodename="n49" />
<noise3d name="n50" type="color3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="pivot" type="float" value="0.25" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_color3_50" type="color3" nodename="n50" />
<noise3d name="n51" type="color3"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_color3_51" type="color3" nodename="n51" />
<fractal3d name="n52" type="color3"><input name="amplitude" type="vector3" value="0.75, 1.5, -2" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_color3_52" type="color3" nodename="n52" />
<fractal3d name="n53" type="color3"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_color3_53" type="color3" nodename="n53" />
<noise3d name="n54" type="color4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="pivot" type="float" value="0.25" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_color4_54" type="color4" nodename="n54" />
<noise3d name="n55" type="color4"><input name="amplitude" type="float" value="1.3" /><input name="pivot" type="float" value="-0.5" /><input name="position" type="vector3" nodename="p" /></noise3d>
<output name="noise3d_color4_55" type="color4" nodename="n55" />
<fractal3d name="n56" type="color4"><input name="amplitude" type="vector4" value="0.75, 1.5, -2, 0.3" /><input name="octaves" type="integer" value="4" /><input name="lacunarity" type="float" value="2.1" /><input name="diminish" type="float" value="0.45" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_color4_56" type="color4" nodename="n56" />
<fractal3d name="n57" type="color4"><input name="amplitude" type="float" value="1.3" /><input name="octaves" type="integer" value="2" /><input name="position" type="vector3" nodename="p" /></fractal3d>
<output name="fractal3d_color4_57" type="color4" nodename="n57" />
<cellnoise3d name="n58" type="float"><input name="position" type="vector3" nodename="p" /></cellnoise3d>
<output name="cellnoise3d_float_58" type="float" nodename="n58" />
<worleynoise3d name="n59" type="float"><input name="jitter" type="float" value="0.8" /><input name="style" type="integer" value="0" /><input name="position" type="vector3" nodename="p" /></worleynoise3d>
<output name="worleynoise3d_float_59" type="float" nodename="n59" />
<worleynoise3d name="n60" type="float"><input name="jitter" type="float" value="1.2" /><input name="style" type="integer" value="1" /><input name="position" type="vector3" nodename="p" /></worleynoise3d>
<output name="worleynoise3d_float_60" type="float" nodename="n60" />
<worleynoise3d name="n61" type="vector2"><input name="jitter" type="float" value="0.8" /><input name="style" type="integer" value="0" /><input name="position" type="vector3" nodename="p" /></worleynoise3d>
<output name="worleynoise3d_vector2_61" type="vector2" nodename="n61" />
<worleynoise3d name="n62" type="vector2"><input name="jitter" type="float" value="1.2" /><input name="style" type="integer" value="1" /><input name="position" type="vector3" nodename="p" /></worleynoise3d>
<output name="worleynoise3d_vector2_62" type="vector2" nodename="n62" />
<worleynoise3d name="n63" type="vector3"><input name="jitter" type="float" value="0.8" /><input name="style" type="integer" value="0" /><input name="position" type="vector3" nodename="p" /></worleynoise3d>
<output name="worleynoise3d_vector3_63" type="vector3" nodename="n63" />
<worleynoise3d name="n64" type="vector3"><input name="jitter" type="float" value="1.2" /><input name="style" type="integer" value="1" /><input name="position" type="vector3" nodename="p" /></worleynoise3d>
<output name="worleynoise3d_vector3_64" type="vector3" nodename="n64" />
<unifiednoise3d name="n65" type="float"><input name="type" type="integer" value="0" /><input name="freq" type="vector3" value="1.5, 0.7, 1.1" /><input name="offset" type="vector3" value="0.25, -0.5, 0.3" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="position" type="vector3" nodename="p" /></unifiednoise3d>
<output name="unifiednoise3d_float_65" type="float" nodename="n65" />
<unifiednoise3d name="n66" type="float"><input name="type" type="integer" value="1" /><input name="freq" type="vector3" value="1.5, 0.7, 1.1" /><input name="offset" type="vector3" value="0.25, -0.5, 0.3" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="position" type="vector3" nodename="p" /></unifiednoise3d>
<output name="unifiednoise3d_float_66" type="float" nodename="n66" />
<unifiednoise3d name="n67" type="float"><input name="type" type="integer" value="2" /><input name="freq" type="vector3" value="1.5, 0.7, 1.1" /><input name="offset" type="vector3" value="0.25, -0.5, 0.3" /><input name="jitter" type="float" value="0.9" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="position" type="vector3" nodename="p" /></unifiednoise3d>
<output name="unifiednoise3d_float_67" type="float" nodename="n67" />
<unifiednoise3d name="n68" type="float"><input name="type" type="integer" value="3" /><input name="freq" type="vector3" value="1.5, 0.7, 1.1" /><input name="offset" type="vector3" value="0.25, -0.5, 0.3" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="position" type="vector3" nodename="p" /></unifiednoise3d>
<output name="unifiednoise3d_float_68" type="float" nodename="n68" />
<unifiednoise3d name="n69" type="float"><input name="type" type="integer" value="4" /><input name="freq" type="vector3" value="1.5, 0.7, 1.1" /><input name="offset" type="vector3" value="0.25, -0.5, 0.3" /><input name="jitter" type="float" value="1.0" /><input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" /><input name="octaves" type="integer" value="3" /><input name="position" type="vector3" nodename="p" /></unifiednoise3d>
<output name="unifiednoise3d_float_69" type="float" nodename="n69" />
<unifiednoise3d name="n70" type="float"><input name="type" type="integer" value="1" /><input name="jitter" type="float" value="1.00002" /><input name="position" type="vector3" nodename="p" /></unifiednoise3d>
<output name="unifiednoise3d_float_70" type="float" nodename="n70" />
</nodegraph></materialx>"#;

const RAND: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="ng">
    <texcoord name="tc" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="tc" /><input name="index" type="integer" value="0" /></extract>
    <multiply name="u100" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="100" /></multiply>
    <floor name="ui" type="integer"><input name="in" type="float" nodename="u100" /></floor>
    <randomfloat name="rf1" type="float"><input name="in" type="float" nodename="u" /><input name="min" type="float" value="-2" /><input name="max" type="float" value="3" /><input name="seed" type="integer" value="7" /></randomfloat>
    <output name="randomfloat_float" type="float" nodename="rf1" />
    <randomfloat name="rf2" type="float"><input name="in" type="integer" nodename="ui" /><input name="seed" type="integer" value="-3" /></randomfloat>
    <output name="randomfloat_integer" type="float" nodename="rf2" />
    <randomfloat name="rf3" type="float"><input name="in" type="float" nodename="u" /><input name="min" type="float" value="3" /><input name="max" type="float" value="-2" /></randomfloat>
    <output name="randomfloat_minmax" type="float" nodename="rf3" />
    <randomcolor name="rc1" type="color3"><input name="in" type="float" nodename="u" /><input name="seed" type="integer" value="11" /></randomcolor>
    <output name="randomcolor_float" type="color3" nodename="rc1" />
    <randomcolor name="rc2" type="color3"><input name="in" type="integer" nodename="ui" /><input name="huelow" type="float" value="0.2" /><input name="huehigh" type="float" value="0.6" /><input name="saturationlow" type="float" value="0.3" /><input name="brightnesslow" type="float" value="0.5" /><input name="brightnesshigh" type="float" value="0.9" /></randomcolor>
    <output name="randomcolor_integer" type="color3" nodename="rc2" />
    <flake2d name="fl2" type="multioutput"><input name="size" type="float" value="0.07" /><input name="coverage" type="float" value="0.8" /><input name="roughness" type="float" value="0.3" /></flake2d>
    <output name="flake2d_id" type="integer" nodename="fl2" output="id" />
    <output name="flake2d_rand" type="float" nodename="fl2" output="rand" />
    <output name="flake2d_presence" type="float" nodename="fl2" output="presence" />
    <output name="flake2d_normal" type="vector3" nodename="fl2" output="flakenormal" />
    <flake3d name="fl3" type="multioutput"><input name="size" type="float" value="0.09" /><input name="coverage" type="float" value="0.6" /></flake3d>
    <output name="flake3d_id" type="integer" nodename="fl3" output="id" />
    <output name="flake3d_rand" type="float" nodename="fl3" output="rand" />
    <output name="flake3d_presence" type="float" nodename="fl3" output="presence" />
    <output name="flake3d_normal" type="vector3" nodename="fl3" output="flakenormal" />
  </nodegraph>
</materialx>"#;

const SHAPE: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="ng">
    <checkerboard name="cb" type="color3"><input name="color1" type="color3" value="0.9, 0.2, 0.1" /><input name="color2" type="color3" value="0.1, 0.3, 0.7" /><input name="uvtiling" type="vector2" value="5, 3" /><input name="uvoffset" type="vector2" value="0.25, -0.3" /></checkerboard>
    <output name="checkerboard" type="color3" nodename="cb" />
    <line name="ln" type="float"><input name="center" type="vector2" value="0.1, -0.05" /><input name="radius" type="float" value="0.15" /><input name="point1" type="vector2" value="0.1, 0.2" /><input name="point2" type="vector2" value="0.8, 0.6" /></line>
    <output name="line" type="float" nodename="ln" />
    <line name="ln0" type="float"><input name="radius" type="float" value="0.3" /><input name="point1" type="vector2" value="0.4, 0.5" /><input name="point2" type="vector2" value="0.4, 0.5" /></line>
    <output name="line_degenerate" type="float" nodename="ln0" />
    <circle name="ci" type="float"><input name="center" type="vector2" value="0.45, 0.55" /><input name="radius" type="float" value="0.33" /></circle>
    <output name="circle" type="float" nodename="ci" />
    <cloverleaf name="cl" type="float"><input name="center" type="vector2" value="0.5, 0.5" /><input name="radius" type="float" value="0.45" /></cloverleaf>
    <output name="cloverleaf" type="float" nodename="cl" />
    <hexagon name="hx" type="float"><input name="center" type="vector2" value="0.5, 0.45" /><input name="radius" type="float" value="0.35" /></hexagon>
    <output name="hexagon" type="float" nodename="hx" />
    <grid name="gr" type="color3"><input name="uvtiling" type="vector2" value="3, 2" /><input name="uvoffset" type="vector2" value="0.1, 0.2" /><input name="thickness" type="float" value="0.2" /></grid>
    <output name="grid" type="color3" nodename="gr" />
    <grid name="grs" type="color3"><input name="uvtiling" type="vector2" value="3, 2" /><input name="thickness" type="float" value="0.3" /><input name="staggered" type="boolean" value="true" /></grid>
    <output name="grid_staggered" type="color3" nodename="grs" />
    <crosshatch name="ch" type="color3"><input name="uvtiling" type="vector2" value="2, 3" /><input name="uvoffset" type="vector2" value="0.1, 0.2" /><input name="thickness" type="float" value="0.15" /></crosshatch>
    <output name="crosshatch" type="color3" nodename="ch" />
    <crosshatch name="chs" type="color3"><input name="uvtiling" type="vector2" value="2, 3" /><input name="thickness" type="float" value="0.2" /><input name="staggered" type="boolean" value="true" /></crosshatch>
    <output name="crosshatch_staggered" type="color3" nodename="chs" />
    <tiledcircles name="tc" type="color3"><input name="uvtiling" type="vector2" value="3, 3" /><input name="uvoffset" type="vector2" value="0.1, 0.2" /><input name="size" type="float" value="0.7" /></tiledcircles>
    <output name="tiledcircles" type="color3" nodename="tc" />
    <tiledcircles name="tcs" type="color3"><input name="uvtiling" type="vector2" value="3, 3" /><input name="size" type="float" value="0.8" /><input name="staggered" type="boolean" value="true" /></tiledcircles>
    <output name="tiledcircles_staggered" type="color3" nodename="tcs" />
    <tiledcloverleafs name="tl" type="color3"><input name="uvtiling" type="vector2" value="3, 3" /><input name="uvoffset" type="vector2" value="0.1, 0.2" /><input name="size" type="float" value="0.7" /></tiledcloverleafs>
    <output name="tiledcloverleafs" type="color3" nodename="tl" />
    <tiledcloverleafs name="tls" type="color3"><input name="uvtiling" type="vector2" value="3, 3" /><input name="size" type="float" value="0.8" /><input name="staggered" type="boolean" value="true" /></tiledcloverleafs>
    <output name="tiledcloverleafs_staggered" type="color3" nodename="tls" />
    <tiledhexagons name="th" type="color3"><input name="uvtiling" type="vector2" value="3, 3" /><input name="uvoffset" type="vector2" value="0.1, 0.2" /><input name="size" type="float" value="0.7" /></tiledhexagons>
    <output name="tiledhexagons" type="color3" nodename="th" />
    <tiledhexagons name="ths" type="color3"><input name="uvtiling" type="vector2" value="3, 3" /><input name="size" type="float" value="0.8" /><input name="staggered" type="boolean" value="true" /></tiledhexagons>
    <output name="tiledhexagons_staggered" type="color3" nodename="ths" />
  </nodegraph>
</materialx>"#;

const RAMP: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="ng">
<input name="i1" type="float" value="0.1" /><input name="c1" type="color4" value="0.1, 0.2, 0.3, 1" /><input name="i2" type="float" value="0.3" /><input name="c2" type="color4" value="0.9, 0.1, 0.2, 0.5" /><input name="i3" type="float" value="0.45" /><input name="c3" type="color4" value="0.2, 0.8, 0.4, 0.25" /><input name="i4" type="float" value="0.7" /><input name="c4" type="color4" value="0.7, 0.7, 0.1, 1" /><input name="i5" type="float" value="0.85" /><input name="c5" type="color4" value="0.05, 0.3, 0.95, 0.75" /><input name="i6" type="float" value="0.95" /><input name="c6" type="color4" value="1, 1, 1, 1" />
<ramp name="r1" type="color4"><input name="type" type="integer" value="0" /><input name="interpolation" type="integer" value="0" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t0_i0_n4" type="color4" nodename="r1" />
<ramp name="r2" type="color4"><input name="type" type="integer" value="0" /><input name="interpolation" type="integer" value="1" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t0_i1_n4" type="color4" nodename="r2" />
<ramp name="r3" type="color4"><input name="type" type="integer" value="0" /><input name="interpolation" type="integer" value="2" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t0_i2_n4" type="color4" nodename="r3" />
<ramp name="r4" type="color4"><input name="type" type="integer" value="0" /><input name="interpolation" type="integer" value="3" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t0_i3_n4" type="color4" nodename="r4" />
<ramp name="r5" type="color4"><input name="type" type="integer" value="0" /><input name="interpolation" type="integer" value="0" /><input name="num_intervals" type="integer" value="2" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t0_i0_n2" type="color4" nodename="r5" />
<ramp name="r6" type="color4"><input name="type" type="integer" value="0" /><input name="interpolation" type="integer" value="1" /><input name="num_intervals" type="integer" value="6" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t0_i1_n6" type="color4" nodename="r6" />
<ramp name="r7" type="color4"><input name="type" type="integer" value="0" /><input name="interpolation" type="integer" value="2" /><input name="num_intervals" type="integer" value="6" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t0_i2_n6" type="color4" nodename="r7" />
<ramp name="r8" type="color4"><input name="type" type="integer" value="1" /><input name="interpolation" type="integer" value="0" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t1_i0_n4" type="color4" nodename="r8" />
<ramp name="r9" type="color4"><input name="type" type="integer" value="1" /><input name="interpolation" type="integer" value="1" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t1_i1_n4" type="color4" nodename="r9" />
<ramp name="r10" type="color4"><input name="type" type="integer" value="1" /><input name="interpolation" type="integer" value="2" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t1_i2_n4" type="color4" nodename="r10" />
<ramp name="r11" type="color4"><input name="type" type="integer" value="2" /><input name="interpolation" type="integer" value="0" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t2_i0_n4" type="color4" nodename="r11" />
<ramp name="r12" type="color4"><input name="type" type="integer" value="2" /><input name="interpolation" type="integer" value="1" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t2_i1_n4" type="color4" nodename="r12" />
<ramp name="r13" type="color4"><input name="type" type="integer" value="2" /><input name="interpolation" type="integer" value="2" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t2_i2_n4" type="color4" nodename="r13" />
<ramp name="r14" type="color4"><input name="type" type="integer" value="3" /><input name="interpolation" type="integer" value="0" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t3_i0_n4" type="color4" nodename="r14" />
<ramp name="r15" type="color4"><input name="type" type="integer" value="3" /><input name="interpolation" type="integer" value="1" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t3_i1_n4" type="color4" nodename="r15" />
<ramp name="r16" type="color4"><input name="type" type="integer" value="3" /><input name="interpolation" type="integer" value="2" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t3_i2_n4" type="color4" nodename="r16" />
<ramp name="r17" type="color4"><input name="type" type="integer" value="4" /><input name="interpolation" type="integer" value="0" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t4_i0_n4" type="color4" nodename="r17" />
<ramp name="r18" type="color4"><input name="type" type="integer" value="4" /><input name="interpolation" type="integer" value="1" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t4_i1_n4" type="color4" nodename="r18" />
<ramp name="r19" type="color4"><input name="type" type="integer" value="4" /><input name="interpolation" type="integer" value="2" /><input name="num_intervals" type="integer" value="4" /><input name="interval1" type="float" interfacename="i1" /><input name="color1" type="color4" interfacename="c1" /><input name="interval2" type="float" interfacename="i2" /><input name="color2" type="color4" interfacename="c2" /><input name="interval3" type="float" interfacename="i3" /><input name="color3" type="color4" interfacename="c3" /><input name="interval4" type="float" interfacename="i4" /><input name="color4" type="color4" interfacename="c4" /><input name="interval5" type="float" interfacename="i5" /><input name="color5" type="color4" interfacename="c5" /><input name="interval6" type="float" interfacename="i6" /><input name="color6" type="color4" interfacename="c6" /></ramp>
<output name="ramp_t4_i2_n4" type="color4" nodename="r19" />
<texcoord name="tc" type="vector2" /><extract name="u" type="float"><input name="in" type="vector2" nodename="tc" /><input name="index" type="integer" value="0" /></extract>
<ramp_gradient name="g20" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="0" /><input name="interval_num" type="integer" value="1" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i0_1_2" type="color4" nodename="g20" />
<ramp_gradient name="g21" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="0" /><input name="interval_num" type="integer" value="2" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i0_2_2" type="color4" nodename="g21" />
<ramp_gradient name="g22" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="0" /><input name="interval_num" type="integer" value="3" /><input name="num_intervals" type="integer" value="5" /></ramp_gradient>
<output name="grad_i0_3_5" type="color4" nodename="g22" />
<ramp_gradient name="g23" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="1" /><input name="interval_num" type="integer" value="1" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i1_1_2" type="color4" nodename="g23" />
<ramp_gradient name="g24" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="1" /><input name="interval_num" type="integer" value="2" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i1_2_2" type="color4" nodename="g24" />
<ramp_gradient name="g25" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="1" /><input name="interval_num" type="integer" value="3" /><input name="num_intervals" type="integer" value="5" /></ramp_gradient>
<output name="grad_i1_3_5" type="color4" nodename="g25" />
<ramp_gradient name="g26" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="2" /><input name="interval_num" type="integer" value="1" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i2_1_2" type="color4" nodename="g26" />
<ramp_gradient name="g27" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="2" /><input name="interval_num" type="integer" value="2" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i2_2_2" type="color4" nodename="g27" />
<ramp_gradient name="g28" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="2" /><input name="interval_num" type="integer" value="3" /><input name="num_intervals" type="integer" value="5" /></ramp_gradient>
<output name="grad_i2_3_5" type="color4" nodename="g28" />
<ramp_gradient name="g29" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="3" /><input name="interval_num" type="integer" value="1" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i3_1_2" type="color4" nodename="g29" />
<ramp_gradient name="g30" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="3" /><input name="interval_num" type="integer" value="2" /><input name="num_intervals" type="integer" value="2" /></ramp_gradient>
<output name="grad_i3_2_2" type="color4" nodename="g30" />
<ramp_gradient name="g31" type="color4"><input name="x" type="float" nodename="u" /><input name="interval1" type="float" value="0.2" /><input name="interval2" type="float" value="0.7" /><input name="color1" type="color4" interfacename="c1" /><input name="color2" type="color4" interfacename="c2" /><input name="prev_color" type="color4" interfacename="c3" /><input name="interpolation" type="integer" value="3" /><input name="interval_num" type="integer" value="3" /><input name="num_intervals" type="integer" value="5" /></ramp_gradient>
<output name="grad_i3_3_5" type="color4" nodename="g31" />
</nodegraph></materialx>"#;

const UNLIT: &str = r#"<?xml version="1.0"?>
<materialx version="1.39">
  <texcoord name="tc" type="vector2" />
  <extract name="u" type="float"><input name="in" type="vector2" nodename="tc" /><input name="index" type="integer" value="0" /></extract>
  <extract name="v" type="float"><input name="in" type="vector2" nodename="tc" /><input name="index" type="integer" value="1" /></extract>
  <multiply name="e" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="2.5" /></multiply>
  <surface_unlit name="s1" type="surfaceshader"><input name="emission" type="float" nodename="e" /><input name="emission_color" type="color3" value="0.3, 0.6, 0.9" /><input name="opacity" type="float" nodename="v" /><input name="transmission" type="float" value="0.4" /><input name="transmission_color" type="color3" value="0.2, 0.5, 0.8" /></surface_unlit>
  <surfacematerial name="unlit_mtrl" type="material"><input name="surfaceshader" type="surfaceshader" nodename="s1" /></surfacematerial>
  <surface_unlit name="s2" type="surfaceshader" />
  <surfacematerial name="default_mtrl" type="material"><input name="surfaceshader" type="surfaceshader" nodename="s2" /></surfacematerial>
</materialx>"#;

/// (document, output, bake size, col, row, RGBA bits, f32 bit-exact, footprint)
type Row = (
    &'static str,
    &'static str,
    u32,
    u32,
    u32,
    [u32; 4],
    bool,
    bool,
);

#[rustfmt::skip]
const ORACLE: &[Row] = &[
    (PROC, "ng/ramp4_color3", 8, 0, 0, [0x3e5fd708, 0x3e5b147c, 0x3eb13efa, 0x3f800000], true, true),
    (PROC, "ng/ramp4_color3", 8, 5, 5, [0x3ea651eb, 0x3f032b85, 0x3ec6c418, 0x3f800000], true, true),
    (PROC, "ng/ramp4_float", 8, 0, 0, [0x3e5fd708, 0x3e5fd708, 0x3e5fd708, 0x3f800000], true, true),
    (PROC, "ng/ramp4_float", 8, 5, 5, [0x3ea651eb, 0x3ea651eb, 0x3ea651eb, 0x3f800000], true, true),
    (PROC, "ng/ramp4_vector3", 8, 0, 0, [0x3e5fd708, 0x3e5b147c, 0x3eb13efa, 0x3f800000], true, true),
    (PROC, "ng/ramp4_vector3", 8, 5, 5, [0x3ea651eb, 0x3f032b85, 0x3ec6c418, 0x3f800000], true, true),
    (PROC, "ng/ramplr_color3", 8, 0, 0, [0x3e19999a, 0x3e266666, 0x3ef9999a, 0x3f800000], true, true),
    (PROC, "ng/ramplr_color3", 8, 5, 5, [0x3f266666, 0xbe59999b, 0x40173333, 0x3f800000], true, true),
    (PROC, "ng/ramplr_float", 8, 0, 0, [0x3e923e8c, 0x3e923e8c, 0x3e923e8c, 0x3f800000], true, true),
    (PROC, "ng/ramplr_float", 8, 5, 5, [0x3ff4259d, 0x3ff4259d, 0x3ff4259d, 0x3f800000], true, true),
    (PROC, "ng/ramplr_vector4", 8, 0, 0, [0x3e19999a, 0x3e266666, 0x3ef9999a, 0x3f140000], true, true),
    (PROC, "ng/ramplr_vector4", 8, 5, 5, [0x3f266666, 0xbe59999b, 0x40173333, 0xbf240001], true, true),
    (PROC, "ng/ramptb_color4", 8, 0, 0, [0x3e300008, 0x3f39a1ca, 0x3e799998, 0x3f74cccd], true, true),
    (PROC, "ng/ramptb_color4", 8, 5, 5, [0xbf9acccc, 0x3e8d8106, 0x3f2e6666, 0x3f04cccd], true, true),
    (PROC, "ng/ramptb_vector2", 8, 0, 0, [0x3e300008, 0x3f39a1ca, 0x00000000, 0x3f800000], true, true),
    (PROC, "ng/ramptb_vector2", 8, 5, 5, [0xbf9acccc, 0x3e8d8106, 0x00000000, 0x3f800000], true, true),
    (PROC, "ng/splitlr_color3", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, true),
    (PROC, "ng/splitlr_color3", 8, 5, 5, [0x3f666666, 0xbeccccce, 0x40533333, 0x3f800000], true, true),
    (PROC, "ng/splitlr_float", 8, 0, 0, [0x3dfcd706, 0x3dfcd706, 0x3dfcd706, 0x3f800000], true, true),
    (PROC, "ng/splitlr_float", 8, 5, 5, [0x402df84d, 0x402df84d, 0x402df84d, 0x3f800000], true, true),
    (PROC, "ng/splitlr_float2", 8, 0, 0, [0x3dfcd706, 0x3dfcd706, 0x3dfcd706, 0x3f800000], true, true),
    (PROC, "ng/splitlr_float2", 8, 5, 5, [0x402c284e, 0x402c284e, 0x402c284e, 0x3f800000], true, true),
    (PROC, "ng/splittb_float", 8, 0, 0, [0x3dfcd700, 0x3dfcd700, 0x3dfcd700, 0x3f800000], true, true),
    (PROC, "ng/splittb_float", 8, 5, 5, [0x402df517, 0x402df517, 0x402df517, 0x3f800000], true, true),
    (PROC, "ng/splittb_vector4", 8, 0, 0, [0x3dccccd0, 0x3e4cccce, 0x3e999998, 0x3f333334], true, true),
    (PROC, "ng/splittb_vector4", 8, 5, 5, [0x3f666666, 0xbecccccd, 0x40533333, 0xbfa00000], true, true),
    (NOISE, "ng/cellnoise2d_float_23", 8, 0, 0, [0x3e34fd36, 0x3e34fd36, 0x3e34fd36, 0x3f800000], true, false),
    (NOISE, "ng/cellnoise2d_float_23", 8, 5, 5, [0x3f0b9cb0, 0x3f0b9cb0, 0x3f0b9cb0, 0x3f800000], true, false),
    (NOISE, "ng/cellnoise3d_float_58", 8, 0, 0, [0x3f056702, 0x3f056702, 0x3f056702, 0x3f800000], true, false),
    (NOISE, "ng/cellnoise3d_float_58", 8, 5, 5, [0x3f7eb9e0, 0x3f7eb9e0, 0x3f7eb9e0, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_color3_17", 8, 0, 0, [0x3f0cd646, 0x3edda99a, 0xbf0c81de, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_color3_17", 8, 5, 5, [0x3ead2893, 0xbf158daf, 0xbed46112, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_color3_18", 8, 0, 0, [0x3ef1b2c2, 0xbddc52a9, 0x3f004784, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_color3_18", 8, 5, 5, [0x3f272ead, 0xbf403f8e, 0x3ebce12b, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_color4_21", 8, 0, 0, [0x3f0cd646, 0x3edda99a, 0xbf0c81de, 0x3e785d92], true, false),
    (NOISE, "ng/fractal2d_color4_21", 8, 5, 5, [0x3ead2893, 0xbf158daf, 0xbed46112, 0xbd62459a], true, false),
    (NOISE, "ng/fractal2d_color4_22", 8, 0, 0, [0x3ef1b2c2, 0xbddc52a9, 0x3f004784, 0x3f7c37ad], true, false),
    (NOISE, "ng/fractal2d_color4_22", 8, 5, 5, [0x3f272ead, 0xbf403f8e, 0x3ebce12b, 0xbe4b66d5], true, false),
    (NOISE, "ng/fractal2d_float_2", 8, 0, 0, [0x3f0cd646, 0x3f0cd646, 0x3f0cd646, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_float_2", 8, 5, 5, [0x3ead2893, 0x3ead2893, 0x3ead2893, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector2_5", 8, 0, 0, [0x3f0cd646, 0x3f9b3a7b, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector2_5", 8, 5, 5, [0x3ead2893, 0xbe8d6b80, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector2_6", 8, 0, 0, [0x3ef1b2c2, 0x3f7c37ad, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector2_6", 8, 5, 5, [0x3f272ead, 0xbe4b66d5, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector3_10", 8, 0, 0, [0x3ef1b2c2, 0xbddc52a9, 0x3f004784, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector3_10", 8, 5, 5, [0x3f272ead, 0xbf403f8e, 0x3ebce12b, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector3_9", 8, 0, 0, [0x3f0cd646, 0x3edda99a, 0xbf0c81de, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector3_9", 8, 5, 5, [0x3ead2893, 0xbf158daf, 0xbed46112, 0x3f800000], true, false),
    (NOISE, "ng/fractal2d_vector4_13", 8, 0, 0, [0x3f0cd646, 0x3edda99a, 0xbf0c81de, 0x3e785d92], true, false),
    (NOISE, "ng/fractal2d_vector4_13", 8, 5, 5, [0x3ead2893, 0xbf158daf, 0xbed46112, 0xbd62459a], true, false),
    (NOISE, "ng/fractal2d_vector4_14", 8, 0, 0, [0x3ef1b2c2, 0xbddc52a9, 0x3f004784, 0x3f7c37ad], true, false),
    (NOISE, "ng/fractal2d_vector4_14", 8, 5, 5, [0x3f272ead, 0xbf403f8e, 0x3ebce12b, 0xbe4b66d5], true, false),
    (NOISE, "ng/fractal3d_color3_52", 8, 0, 0, [0xbd8166b8, 0x3eef4d5e, 0xbf1a3181, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_color3_52", 8, 5, 5, [0x3d6a0656, 0x3f148cf8, 0xbeaaa74e, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_color3_53", 8, 0, 0, [0x3d02b217, 0xbd037692, 0xbd026269, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_color3_53", 8, 5, 5, [0xbc3b4c8c, 0x3e91aaa0, 0x3ddc8ad6, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_color4_56", 8, 0, 0, [0xbd8166b8, 0x3eef4d5e, 0xbf1a3181, 0x3cd0a44b], true, false),
    (NOISE, "ng/fractal3d_color4_56", 8, 5, 5, [0x3d6a0656, 0x3f148cf8, 0xbeaaa74e, 0x3b88b376], true, false),
    (NOISE, "ng/fractal3d_color4_57", 8, 0, 0, [0x3d02b217, 0xbd037692, 0xbd026269, 0xbd02cc5c], true, false),
    (NOISE, "ng/fractal3d_color4_57", 8, 5, 5, [0xbc3b4c8c, 0x3e91aaa0, 0x3ddc8ad6, 0x3eac3525], true, false),
    (NOISE, "ng/fractal3d_float_37", 8, 0, 0, [0xbd8166b8, 0xbd8166b8, 0xbd8166b8, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_float_37", 8, 5, 5, [0x3d6a0656, 0x3d6a0656, 0x3d6a0656, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector2_40", 8, 0, 0, [0xbd8166b8, 0x3e0266ae, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector2_40", 8, 5, 5, [0x3d6a0656, 0x3caae053, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector2_41", 8, 0, 0, [0x3d02b217, 0xbd02cc5c, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector2_41", 8, 5, 5, [0xbc3b4c8c, 0x3eac3525, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector3_44", 8, 0, 0, [0xbd8166b8, 0x3eef4d5e, 0xbf1a3181, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector3_44", 8, 5, 5, [0x3d6a0656, 0x3f148cf8, 0xbeaaa74e, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector3_45", 8, 0, 0, [0x3d02b217, 0xbd037692, 0xbd026269, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector3_45", 8, 5, 5, [0xbc3b4c8c, 0x3e91aaa0, 0x3ddc8ad6, 0x3f800000], true, false),
    (NOISE, "ng/fractal3d_vector4_48", 8, 0, 0, [0xbd8166b8, 0x3eef4d5e, 0xbf1a3181, 0x3cd0a44b], true, false),
    (NOISE, "ng/fractal3d_vector4_48", 8, 5, 5, [0x3d6a0656, 0x3f148cf8, 0xbeaaa74e, 0x3b88b376], true, false),
    (NOISE, "ng/fractal3d_vector4_49", 8, 0, 0, [0x3d02b217, 0xbd037692, 0xbd026269, 0xbd02cc5c], true, false),
    (NOISE, "ng/fractal3d_vector4_49", 8, 5, 5, [0xbc3b4c8c, 0x3e91aaa0, 0x3ddc8ad6, 0x3eac3525], true, false),
    (NOISE, "ng/noise2d_color3_15", 8, 0, 0, [0x3f1cc823, 0x3e9b67d0, 0xbea484bc, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_color3_15", 8, 5, 5, [0x3ee77bad, 0xbdeea028, 0xbe8131ba, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_color3_16", 8, 0, 0, [0x3e034978, 0xbee83fa1, 0xbe03b9da, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_color3_16", 8, 5, 5, [0xbe194232, 0xbf51515a, 0xbe31a5c2, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_color4_19", 8, 0, 0, [0x3f1cc823, 0x3e9b67d0, 0xbea484bc, 0x3e25b17c], true, false),
    (NOISE, "ng/noise2d_color4_19", 8, 5, 5, [0x3ee77bad, 0xbdeea028, 0xbe8131ba, 0x3de22ff4], true, false),
    (NOISE, "ng/noise2d_color4_20", 8, 0, 0, [0x3e034978, 0xbee83fa1, 0xbe03b9da, 0xbf61d50f], true, false),
    (NOISE, "ng/noise2d_color4_20", 8, 5, 5, [0xbe194232, 0xbf51515a, 0xbe31a5c2, 0xbf8d6858], true, false),
    (NOISE, "ng/noise2d_float_1", 8, 0, 0, [0x3f1cc823, 0x3f1cc823, 0x3f1cc823, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_float_1", 8, 5, 5, [0x3ee77bad, 0x3ee77bad, 0x3ee77bad, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector2_3", 8, 0, 0, [0x3f1cc823, 0x3e9b67d0, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector2_3", 8, 5, 5, [0x3ee77bad, 0xbdeea028, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector2_4", 8, 0, 0, [0x3e034978, 0xbee83fa1, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector2_4", 8, 5, 5, [0xbe194232, 0xbf51515a, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector3_7", 8, 0, 0, [0x3f1cc823, 0x3e9b67d0, 0xbea484bc, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector3_7", 8, 5, 5, [0x3ee77bad, 0xbdeea028, 0xbe8131ba, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector3_8", 8, 0, 0, [0x3e034978, 0xbee83fa1, 0xbe03b9da, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector3_8", 8, 5, 5, [0xbe194232, 0xbf51515a, 0xbe31a5c2, 0x3f800000], true, false),
    (NOISE, "ng/noise2d_vector4_11", 8, 0, 0, [0x3f1cc823, 0x3e9b67d0, 0xbea484bc, 0x3e25b17c], true, false),
    (NOISE, "ng/noise2d_vector4_11", 8, 5, 5, [0x3ee77bad, 0xbdeea028, 0xbe8131ba, 0x3de22ff4], true, false),
    (NOISE, "ng/noise2d_vector4_12", 8, 0, 0, [0x3e034978, 0xbee83fa1, 0xbe03b9da, 0xbf61d50f], true, false),
    (NOISE, "ng/noise2d_vector4_12", 8, 5, 5, [0xbe194232, 0xbf51515a, 0xbe31a5c2, 0xbf8d6858], true, false),
    (NOISE, "ng/noise3d_color3_50", 8, 0, 0, [0x3e84b6aa, 0x3e800013, 0x3e8004ef, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_color3_50", 8, 5, 5, [0x3eea1178, 0x3ee7a749, 0x3e8fb2c9, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_color3_51", 8, 0, 0, [0xbef7d473, 0xbefffff0, 0xbf00019a, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_color3_51", 8, 5, 5, [0xbe104bfa, 0xbea62ac1, 0xbf051a1b, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_color4_54", 8, 0, 0, [0x3e84b6aa, 0x3e800013, 0x3e8004ef, 0x3e81e1f4], true, false),
    (NOISE, "ng/noise3d_color4_54", 8, 5, 5, [0x3eea1178, 0x3ee7a749, 0x3e8fb2c9, 0x3e93efe5], true, false),
    (NOISE, "ng/noise3d_color4_55", 8, 0, 0, [0xbef7d473, 0xbefffff0, 0xbf00019a, 0xbef7d789], true, false),
    (NOISE, "ng/noise3d_color4_55", 8, 5, 5, [0xbe104bfa, 0xbea62ac1, 0xbf051a1b, 0xbea99b1f], true, false),
    (NOISE, "ng/noise3d_float_36", 8, 0, 0, [0x3e84b6aa, 0x3e84b6aa, 0x3e84b6aa, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_float_36", 8, 5, 5, [0x3eea1178, 0x3eea1178, 0x3eea1178, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector2_38", 8, 0, 0, [0x3e84b6aa, 0x3e800013, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector2_38", 8, 5, 5, [0x3eea1178, 0x3ee7a749, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector2_39", 8, 0, 0, [0xbef7d473, 0xbefffff0, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector2_39", 8, 5, 5, [0xbe104bfa, 0xbea62ac1, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector3_42", 8, 0, 0, [0x3e84b6aa, 0x3e800013, 0x3e8004ef, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector3_42", 8, 5, 5, [0x3eea1178, 0x3ee7a749, 0x3e8fb2c9, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector3_43", 8, 0, 0, [0xbef7d473, 0xbefffff0, 0xbf00019a, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector3_43", 8, 5, 5, [0xbe104bfa, 0xbea62ac1, 0xbf051a1b, 0x3f800000], true, false),
    (NOISE, "ng/noise3d_vector4_46", 8, 0, 0, [0x3e84b6aa, 0x3e800013, 0x3e8004ef, 0x3e81e1f4], true, false),
    (NOISE, "ng/noise3d_vector4_46", 8, 5, 5, [0x3eea1178, 0x3ee7a749, 0x3e8fb2c9, 0x3e93efe5], true, false),
    (NOISE, "ng/noise3d_vector4_47", 8, 0, 0, [0xbef7d473, 0xbefffff0, 0xbf00019a, 0xbef7d789], true, false),
    (NOISE, "ng/noise3d_vector4_47", 8, 5, 5, [0xbe104bfa, 0xbea62ac1, 0xbf051a1b, 0xbea99b1f], true, false),
    (NOISE, "ng/unifiednoise2d_float_30", 8, 0, 0, [0x3f36a6d8, 0x3f36a6d8, 0x3f36a6d8, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_30", 8, 5, 5, [0x3f5c3804, 0x3f5c3804, 0x3f5c3804, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_31", 8, 0, 0, [0x3f13e9f6, 0x3f13e9f6, 0x3f13e9f6, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_31", 8, 5, 5, [0x3ec64788, 0x3ec64788, 0x3ec64788, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_32", 8, 0, 0, [0x3dfcbe10, 0x3dfcbe10, 0x3dfcbe10, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_32", 8, 5, 5, [0x3edec7f8, 0x3edec7f8, 0x3edec7f8, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_33", 8, 0, 0, [0x3e27646c, 0x3e27646c, 0x3e27646c, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_33", 8, 5, 5, [0xbf000000, 0xbf000000, 0xbf000000, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_34", 8, 0, 0, [0xbf000000, 0xbf000000, 0xbf000000, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_34", 8, 0, 4, [0xbf000000, 0xbf000000, 0xbf000000, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_35", 8, 0, 0, [0x3e34fd36, 0x3e34fd36, 0x3e34fd36, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise2d_float_35", 8, 5, 5, [0x3f0b9cb0, 0x3f0b9cb0, 0x3f0b9cb0, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_65", 8, 0, 0, [0x3e6115e0, 0x3e6115e0, 0x3e6115e0, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_65", 8, 5, 5, [0x3f3e80ca, 0x3f3e80ca, 0x3f3e80ca, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_66", 8, 0, 0, [0x3f0e3c32, 0x3f0e3c32, 0x3f0e3c32, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_66", 8, 5, 5, [0x3edbf5ca, 0x3edbf5ca, 0x3edbf5ca, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_67", 8, 0, 0, [0x3f47ab84, 0x3f47ab84, 0x3f47ab84, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_67", 8, 5, 5, [0x3f3a86f6, 0x3f3a86f6, 0x3f3a86f6, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_68", 8, 0, 0, [0xbf000000, 0xbf000000, 0xbf000000, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_68", 8, 5, 5, [0x3e29860c, 0x3e29860c, 0x3e29860c, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_69", 8, 0, 0, [0xbf000000, 0xbf000000, 0xbf000000, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_69", 8, 0, 4, [0xbf000000, 0xbf000000, 0xbf000000, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_70", 8, 0, 0, [0x3f6d6bd2, 0x3f6d6bd2, 0x3f6d6bd2, 0x3f800000], true, false),
    (NOISE, "ng/unifiednoise3d_float_70", 8, 5, 5, [0x3f7eb9e0, 0x3f7eb9e0, 0x3f7eb9e0, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_float_24", 8, 0, 0, [0x3eeb84ac, 0x3eeb84ac, 0x3eeb84ac, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_float_24", 8, 5, 5, [0x3e220a11, 0x3e220a11, 0x3e220a11, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_float_25", 8, 0, 0, [0x3e34fd36, 0x3e34fd36, 0x3e34fd36, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_float_25", 8, 5, 5, [0x3f0b9cb0, 0x3f0b9cb0, 0x3f0b9cb0, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector2_26", 8, 0, 0, [0x3eeb84ac, 0x3f2952a4, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector2_26", 8, 5, 5, [0x3e220a11, 0x3ef2f18f, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector2_27", 8, 0, 0, [0x3e22d937, 0x3edcaf6c, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector2_27", 8, 5, 5, [0x3dc4d9a2, 0x3e6f18a2, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector3_28", 8, 0, 0, [0x3eeb84ac, 0x3f2952a4, 0x3f68bf00, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector3_28", 8, 5, 5, [0x3e220a11, 0x3ef2f18f, 0x3f8ca0a0, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector3_29", 8, 0, 0, [0x3e22d937, 0x3edcaf6c, 0x3ef38375, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise2d_vector3_29", 8, 5, 5, [0x3dc4d9a2, 0x3e6f18a2, 0x3f672166, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_float_59", 8, 0, 0, [0x3f187727, 0x3f187727, 0x3f187727, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_float_59", 8, 5, 5, [0x3f3d0c9b, 0x3f3d0c9b, 0x3f3d0c9b, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_float_60", 8, 0, 0, [0x3f453e85, 0x3f453e85, 0x3f453e85, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_float_60", 8, 5, 5, [0x3ea46cf6, 0x3ea46cf6, 0x3ea46cf6, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector2_61", 8, 0, 0, [0x3f187727, 0x3f244e81, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector2_61", 8, 5, 5, [0x3f3d0c9b, 0x3f477b7c, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector2_62", 8, 0, 0, [0x3f4d727c, 0x3eaddeae, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector2_62", 8, 5, 5, [0x3f11e1b7, 0x3e1c1e73, 0x00000000, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector3_63", 8, 0, 0, [0x3f187727, 0x3f244e81, 0x3f333b53, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector3_63", 8, 5, 5, [0x3f3d0c9b, 0x3f477b7c, 0x3f49e08f, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector3_64", 8, 0, 0, [0x3f4d727c, 0x3eaddeae, 0x3f2ae163, 0x3f800000], true, false),
    (NOISE, "ng/worleynoise3d_vector3_64", 8, 5, 5, [0x3f11e1b7, 0x3e1c1e73, 0x3f70ac95, 0x3f800000], true, false),
    (RAND, "ng/flake2d_id", 8, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (RAND, "ng/flake2d_id", 8, 5, 5, [0x4b5647bd, 0x4b5647bd, 0x4b5647bd, 0x3f800000], true, false),
    (RAND, "ng/flake2d_normal", 8, 0, 0, [0x00000000, 0x00000000, 0x3f800000, 0x3f800000], true, false),
    (RAND, "ng/flake2d_normal", 8, 5, 5, [0x3c1e837c, 0x3d1589ea, 0x3f7fd13e, 0x3f800000], true, false),
    (RAND, "ng/flake2d_presence", 8, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (RAND, "ng/flake2d_presence", 8, 5, 5, [0x3f199233, 0x3f199233, 0x3f199233, 0x3f800000], true, false),
    (RAND, "ng/flake2d_rand", 8, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (RAND, "ng/flake2d_rand", 8, 5, 5, [0x3f5647be, 0x3f5647be, 0x3f5647be, 0x3f800000], true, false),
    (RAND, "ng/flake3d_id", 8, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (RAND, "ng/flake3d_id", 8, 5, 5, [0x4aaa4992, 0x4aaa4992, 0x4aaa4992, 0x3f800000], true, false),
    (RAND, "ng/flake3d_normal", 8, 0, 0, [0x00000000, 0x00000000, 0x3f800000, 0x3f800000], true, false),
    (RAND, "ng/flake3d_normal", 8, 5, 5, [0xb9815c42, 0x3a57bb68, 0x3f7ffffa, 0x3f800000], true, false),
    (RAND, "ng/flake3d_presence", 8, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (RAND, "ng/flake3d_presence", 8, 5, 5, [0x3f16862f, 0x3f16862f, 0x3f16862f, 0x3f800000], true, false),
    (RAND, "ng/flake3d_rand", 8, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (RAND, "ng/flake3d_rand", 8, 5, 5, [0x3eaa4994, 0x3eaa4994, 0x3eaa4994, 0x3f800000], true, false),
    (RAND, "ng/randomcolor_float", 8, 0, 0, [0x3f800000, 0x3ecb0cd0, 0x3c4608c0, 0x3f800000], true, false),
    (RAND, "ng/randomcolor_float", 8, 5, 5, [0x3f3adaee, 0x3dd52e20, 0x3f800000, 0x3f800000], true, false),
    (RAND, "ng/randomcolor_integer", 8, 0, 0, [0x3e793b8a, 0x3f0ef5d0, 0x3e5dd066, 0x3f800000], true, false),
    (RAND, "ng/randomcolor_integer", 8, 5, 5, [0x3f2482af, 0x3f42213c, 0x3ebf0016, 0x3f800000], true, false),
    (RAND, "ng/randomfloat_float", 8, 0, 0, [0xbf4a0eac, 0xbf4a0eac, 0xbf4a0eac, 0x3f800000], true, false),
    (RAND, "ng/randomfloat_float", 8, 5, 5, [0xbfbf152b, 0xbfbf152b, 0xbfbf152b, 0x3f800000], true, false),
    (RAND, "ng/randomfloat_integer", 8, 0, 0, [0x3ee6165e, 0x3ee6165e, 0x3ee6165e, 0x3f800000], true, false),
    (RAND, "ng/randomfloat_integer", 8, 5, 5, [0x3e4ef3f4, 0x3e4ef3f4, 0x3e4ef3f4, 0x3f800000], true, false),
    (RAND, "ng/randomfloat_minmax", 8, 0, 0, [0xc0000000, 0xc0000000, 0xc0000000, 0x3f800000], true, false),
    (RAND, "ng/randomfloat_minmax", 8, 0, 4, [0xc0000000, 0xc0000000, 0xc0000000, 0x3f800000], true, false),
    (SHAPE, "ng/checkerboard", 16, 0, 0, [0x3dcccccd, 0x3e99999a, 0x3f333333, 0x3f800000], true, false),
    (SHAPE, "ng/checkerboard", 16, 10, 5, [0x3f666666, 0x3e4ccccd, 0x3dccccd0, 0x3f800000], true, false),
    (SHAPE, "ng/circle", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/circle", 16, 10, 5, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/cloverleaf", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/cloverleaf", 16, 13, 10, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/crosshatch", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/crosshatch", 16, 10, 5, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/crosshatch_staggered", 16, 0, 0, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/crosshatch_staggered", 16, 13, 10, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/grid", 16, 0, 0, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/grid", 16, 13, 10, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/grid_staggered", 16, 0, 0, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/grid_staggered", 16, 13, 10, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/hexagon", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/hexagon", 16, 13, 10, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/line", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/line", 16, 4, 11, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/line_degenerate", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/line_degenerate", 16, 4, 11, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcircles", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcircles", 16, 13, 10, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcircles_staggered", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcircles_staggered", 16, 13, 10, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcloverleafs", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcloverleafs", 16, 13, 10, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcloverleafs_staggered", 16, 0, 0, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledcloverleafs_staggered", 16, 13, 10, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledhexagons", 16, 0, 0, [0x00000000, 0x00000000, 0x00000000, 0x3f800000], true, false),
    (SHAPE, "ng/tiledhexagons", 16, 13, 10, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (RAMP, "ng/grad_i0_1_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i0_1_2", 8, 5, 5, [0x3f6147ae, 0x3dd1eb85, 0x3e4f5c29, 0x3f033333], true, false),
    (RAMP, "ng/grad_i0_2_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i0_2_2", 8, 0, 4, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i0_3_5", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i0_3_5", 8, 5, 5, [0x3f6147ae, 0x3dd1eb85, 0x3e4f5c29, 0x3f033333], true, false),
    (RAMP, "ng/grad_i1_1_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i1_1_2", 8, 5, 5, [0x3f6605bc, 0x3dcd2d77, 0x3e4cfd22, 0x3f003c6a], true, false),
    (RAMP, "ng/grad_i1_2_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i1_2_2", 8, 0, 4, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i1_3_5", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i1_3_5", 8, 5, 5, [0x3f6605bc, 0x3dcd2d77, 0x3e4cfd22, 0x3f003c6a], true, false),
    (RAMP, "ng/grad_i2_1_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i2_1_2", 8, 5, 5, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/grad_i2_2_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i2_2_2", 8, 0, 4, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i2_3_5", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i2_3_5", 8, 5, 5, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/grad_i3_1_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i3_1_2", 8, 5, 5, [0x00000000, 0x00000000, 0x00000000, 0x00000000], true, false),
    (RAMP, "ng/grad_i3_2_2", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i3_2_2", 8, 0, 4, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i3_3_5", 8, 0, 0, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/grad_i3_3_5", 8, 5, 5, [0x00000000, 0x00000000, 0x00000000, 0x00000000], true, false),
    (RAMP, "ng/ramp_t0_i0_n2", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t0_i0_n2", 8, 5, 5, [0x3f666666, 0x3dcccccd, 0x3e4ccccd, 0x3f000000], true, false),
    (RAMP, "ng/ramp_t0_i0_n4", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t0_i0_n4", 8, 5, 5, [0x3f2ccccd, 0x3f347ae1, 0x3deb851c, 0x3f766667], true, false),
    (RAMP, "ng/ramp_t0_i1_n4", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t0_i1_n4", 8, 5, 5, [0x3f3245a2, 0x3f3362b6, 0x3dd14120, 0x3f7e9ba6], true, false),
    (RAMP, "ng/ramp_t0_i1_n6", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t0_i1_n6", 8, 5, 5, [0x3f3245a2, 0x3f3362b6, 0x3dd14120, 0x3f7e9ba6], true, false),
    (RAMP, "ng/ramp_t0_i2_n4", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t0_i2_n4", 8, 5, 5, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/ramp_t0_i2_n6", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t0_i2_n6", 8, 5, 5, [0x3e4ccccd, 0x3f4ccccd, 0x3ecccccd, 0x3e800000], true, false),
    (RAMP, "ng/ramp_t0_i3_n4", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t0_i3_n4", 8, 5, 5, [0x00000000, 0x00000000, 0x00000000, 0x00000000], true, false),
    (RAMP, "ng/ramp_t1_i0_n4", 8, 0, 0, [0x3f0ccc9c, 0x3ee666c8, 0x3e9999b6, 0x3ebfffdd], false, false),
    (RAMP, "ng/ramp_t1_i0_n4", 8, 5, 5, [0x3f333333, 0x3f333333, 0x3dcccccc, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t1_i1_n4", 8, 0, 0, [0x3f0ccc83, 0x3ee666f9, 0x3e9999c4, 0x3ebfffcc], false, false),
    (RAMP, "ng/ramp_t1_i1_n4", 8, 5, 5, [0x3f333333, 0x3f333333, 0x3dcccccc, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t1_i2_n4", 8, 0, 0, [0x3f666666, 0x3dcccccd, 0x3e4ccccd, 0x3f000000], true, false),
    (RAMP, "ng/ramp_t1_i2_n4", 8, 5, 5, [0x3f333333, 0x3f333333, 0x3dcccccd, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t2_i0_n4", 8, 0, 0, [0x3f333333, 0x3f333333, 0x3dcccccc, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t2_i0_n4", 8, 5, 5, [0x3f0cde1e, 0x3ee643c3, 0x3e998fb4, 0x3ec00c5f], true, false),
    (RAMP, "ng/ramp_t2_i1_n4", 8, 0, 0, [0x3f333333, 0x3f333333, 0x3dcccccc, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t2_i1_n4", 8, 5, 5, [0x3f0ce6c6, 0x3ee63272, 0x3e998ac2, 0x3ec0128e], true, false),
    (RAMP, "ng/ramp_t2_i2_n4", 8, 0, 0, [0x3f333333, 0x3f333333, 0x3dcccccd, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t2_i2_n4", 8, 5, 5, [0x3f666666, 0x3dcccccd, 0x3e4ccccd, 0x3f000000], true, false),
    (RAMP, "ng/ramp_t3_i0_n4", 8, 0, 0, [0x3f333333, 0x3f333333, 0x3dcccccc, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t3_i0_n4", 8, 5, 5, [0x3f0ccccc, 0x3ee66666, 0x3e99999a, 0x3ec00000], true, false),
    (RAMP, "ng/ramp_t3_i1_n4", 8, 0, 0, [0x3f333333, 0x3f333333, 0x3dcccccc, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t3_i1_n4", 8, 5, 5, [0x3f0ccccc, 0x3ee66666, 0x3e99999a, 0x3ec00000], true, false),
    (RAMP, "ng/ramp_t3_i2_n4", 8, 0, 0, [0x3f333333, 0x3f333333, 0x3dcccccd, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t3_i2_n4", 8, 5, 5, [0x3f666666, 0x3dcccccd, 0x3e4ccccd, 0x3f000000], true, false),
    (RAMP, "ng/ramp_t4_i0_n4", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t4_i0_n4", 8, 0, 4, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t4_i1_n4", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t4_i1_n4", 8, 0, 4, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t4_i2_n4", 8, 0, 0, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (RAMP, "ng/ramp_t4_i2_n4", 8, 0, 4, [0x3dcccccd, 0x3e4ccccd, 0x3e99999a, 0x3f800000], true, false),
    (UNLIT, "default_mtrl", 4, 0, 0, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (UNLIT, "default_mtrl", 4, 0, 2, [0x3f800000, 0x3f800000, 0x3f800000, 0x3f800000], true, false),
    (UNLIT, "unlit_mtrl", 4, 0, 0, [0x3da80000, 0x3e280000, 0x3e7c0000, 0x3f800000], true, false),
    (UNLIT, "unlit_mtrl", 4, 1, 3, [0x3d100000, 0x3d900000, 0x3dd80000, 0x3f800000], true, false),
];

// --- helpers -------------------------------------------------------------------------------

fn ng(body: &str) -> String {
    format!(
        r#"<?xml version="1.0"?><materialx version="1.39"><nodegraph name="ng">{body}</nodegraph></materialx>"#
    )
}

fn top(body: &str) -> String {
    format!(r#"<?xml version="1.0"?><materialx version="1.39">{body}</materialx>"#)
}

/// The value of `out` in precision `R` (fold off), as f32 lanes.
fn lanes<R: Real>(text: &str, out: &str, ctx: &ShadingContext) -> Vec<f32> {
    match eval_str::<R>(text, out, ctx, false) {
        Ok(Some(Value::Floats(_, l))) => l,
        Ok(Some(Value::Integer(i))) => vec![i as f32],
        Ok(Some(Value::Boolean(b))) => vec![b as u8 as f32],
        other => panic!("{out}: {other:?}"),
    }
}

fn both(text: &str, out: &str, ctx: &ShadingContext) -> [Vec<f32>; 2] {
    [lanes::<f32>(text, out, ctx), lanes::<f64>(text, out, ctx)]
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// `out` is exactly `want` in f32 and f64 (NaN equals NaN).
#[track_caller]
fn exact(text: &str, out: &str, ctx: &ShadingContext, want: &[f32]) {
    for (mode, got) in ["f32", "f64"].iter().zip(both(text, out, ctx)) {
        assert_eq!(got.len(), want.len(), "{out} ({mode}): {got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!(same(*g, *w), "{out} ({mode}): got {got:?}, want {want:?}");
        }
    }
}

/// `out` is within `tol * max(1, |want|)` of `want` in f32 and f64.
#[track_caller]
fn close(text: &str, out: &str, ctx: &ShadingContext, want: &[f32], tol: f32) {
    for (mode, got) in ["f32", "f64"].iter().zip(both(text, out, ctx)) {
        assert_eq!(got.len(), want.len(), "{out} ({mode}): {got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g - w).abs() <= tol * w.abs().max(1.0),
                "{out} ({mode}): got {got:?}, want {want:?}"
            );
        }
    }
}

fn at(u: f32, v: f32) -> ShadingContext {
    ShadingContext::bake(u, v)
}

fn with_uv(u: f32, v: f32) -> ShadingContext {
    ShadingContext {
        texcoord: [[u, v, 0.0]; 4],
        ..Default::default()
    }
}

fn with_prop(mut c: ShadingContext, name: &str, value: GeomPropValue) -> ShadingContext {
    c.geomprops.push(GeomProp {
        name: name.into(),
        value,
    });
    c
}

fn fprop(c: ShadingContext, name: &str, x: f32) -> ShadingContext {
    with_prop(c, name, GeomPropValue::Floats(vec![x]))
}

/// Builds `out` (fold off, with `params` as run-time parameters) and hands its value to `f`.
fn with_value<R: Real, T>(
    text: &str,
    out: &str,
    ctx: &ShadingContext,
    params: &[&str],
    f: impl FnOnce(V<'_, R>) -> T,
) -> T {
    let doc = Arc::new(mxjit::front::load_str(text, "<test>", &Default::default()).unwrap());
    let lib = mxjit::library::Library::stdlib()
        .for_document(&doc)
        .unwrap();
    let opts = mxjit::ir::BuildOptions {
        fold: false,
        params: params.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    };
    let req = mxjit::ir::Request::Paths(vec![out.to_string()]);
    let g = mxjit::ir::build(&lib, &doc, &req, &opts).unwrap();
    let mut it = Interp::<R>::new(&g).unwrap();
    let v = it.eval(ctx)[0];
    f(v)
}

/// The bake-convention RGBA of a result (a material: colour and alpha 1).
fn rgba(l: &[f32], material: bool) -> [f32; 4] {
    match l.len() {
        1 => [l[0], l[0], l[0], 1.0],
        2 => [l[0], l[1], 0.0, 1.0],
        3 => [l[0], l[1], l[2], 1.0],
        _ if material => [l[0], l[1], l[2], 1.0],
        _ => [l[0], l[1], l[2], l[3]],
    }
}

/// Checks every oracle row whose output name (without `ng/`) starts with `prefix`.
#[track_caller]
fn oracle(prefix: &str) {
    let mut n = 0;
    for &(text, out, size, col, row, bits, bit_exact, footprint) in ORACLE {
        let name = out.strip_prefix("ng/").unwrap_or(out);
        if !name.starts_with(prefix) {
            continue;
        }
        n += 1;
        let s = size as f32;
        let mut ctx = at((col as f32 + 0.5) / s, 1.0 - (row as f32 + 0.5) / s);
        if footprint {
            ctx.footprint = [1.0 / s, 0.0, 0.0, -1.0 / s];
        }
        let want = bits.map(f32::from_bits);
        let tol = if ["noise", "fractal", "flake", "random", "ramp_t1"]
            .iter()
            .any(|k| name.contains(k))
        {
            1e-4
        } else {
            1e-5
        };
        let material = name.contains("mtrl");
        for (mode, got) in ["f32", "f64"].iter().zip(both(text, out, &ctx)) {
            let got = rgba(&got, material);
            for k in 0..4 {
                let (g, w) = (got[k], want[k]);
                let ok = if bit_exact && *mode == "f32" {
                    same(g, w)
                } else {
                    same(g, w) || (g - w).abs() <= tol * w.abs().max(1.0)
                };
                assert!(
                    ok,
                    "{out} [{col},{row}] ({mode}): got {got:?}, oracle {want:?}"
                );
            }
        }
    }
    assert!(n > 0, "no oracle rows for {prefix}");
}

// --- ordinary values against the oracle ----------------------------------------------------

#[test]
fn oracle_ramplr() {
    oracle("ramplr");
}

#[test]
fn oracle_ramptb() {
    oracle("ramptb");
}

#[test]
fn oracle_ramp4() {
    oracle("ramp4");
}

#[test]
fn oracle_splitlr() {
    oracle("splitlr");
}

#[test]
fn oracle_splittb() {
    oracle("splittb");
}

#[test]
fn oracle_ramp() {
    oracle("ramp_t");
}

#[test]
fn oracle_ramp_gradient() {
    oracle("grad_");
}

#[test]
fn oracle_noise2d() {
    oracle("noise2d");
}

#[test]
fn oracle_noise3d() {
    oracle("noise3d");
}

#[test]
fn oracle_fractal2d() {
    oracle("fractal2d");
}

#[test]
fn oracle_fractal3d() {
    oracle("fractal3d");
}

#[test]
fn oracle_cellnoise() {
    oracle("cellnoise2d");
    oracle("cellnoise3d");
}

#[test]
fn oracle_worleynoise() {
    oracle("worleynoise2d");
    oracle("worleynoise3d");
}

#[test]
fn oracle_unifiednoise() {
    oracle("unifiednoise2d");
    oracle("unifiednoise3d");
}

#[test]
fn oracle_randomfloat() {
    oracle("randomfloat");
}

#[test]
fn oracle_randomcolor() {
    oracle("randomcolor");
}

#[test]
fn oracle_flake() {
    oracle("flake2d");
    oracle("flake3d");
}

#[test]
fn oracle_checkerboard() {
    oracle("checkerboard");
}

#[test]
fn oracle_line() {
    oracle("line");
}

#[test]
fn oracle_circle() {
    oracle("circle");
}

#[test]
fn oracle_cloverleaf() {
    oracle("cloverleaf");
}

#[test]
fn oracle_hexagon() {
    oracle("hexagon");
}

#[test]
fn oracle_grid() {
    oracle("grid");
}

#[test]
fn oracle_crosshatch() {
    oracle("crosshatch");
}

#[test]
fn oracle_tiledcircles() {
    oracle("tiledcircles");
}

#[test]
fn oracle_tiledcloverleafs() {
    oracle("tiledcloverleafs");
}

#[test]
fn oracle_tiledhexagons() {
    // The staggered variant is not compared: see `hexagon_inside_is_sqrt_of_negative`.
    oracle("tiledhexagons");
}

#[test]
fn oracle_surface_unlit_material() {
    oracle("unlit_mtrl");
    oracle("default_mtrl");
}

/// The split at a footprint from the oracle bake of a 4 x 4 image (pixel (1, 0), u = 0.375,
/// center 0.4, values 10 and 20): 13.9464111.
#[test]
fn split_footprint_width() {
    let d = ng(
        r#"<splitlr name="n_s" type="float"><input name="valuel" type="float" value="10" /><input name="valuer" type="float" value="20" /><input name="center" type="float" value="0.4" /></splitlr><output name="o" type="float" nodename="n_s" />"#,
    );
    let mut ctx = at(0.375, 0.875);
    ctx.footprint = [0.25, 0.0, 0.0, -0.25];
    let got = lanes::<f32>(&d, "ng/o", &ctx);
    assert_eq!(got[0].to_bits(), 0x415f2480, "{got:?}");
    close(&d, "ng/o", &ctx, &[f32::from_bits(0x415f2480)], 1e-5);
}

// --- procedural: degenerate inputs -----------------------------------------------------------

const RAMPS: &str = r#"
<ramplr name="n_lr" type="float"><input name="valuel" type="float" value="10" /><input name="valuer" type="float" value="20" /></ramplr>
<output name="lr" type="float" nodename="n_lr" />
<ramptb name="n_tb" type="vector2"><input name="valuet" type="vector2" value="1, 2" /><input name="valueb" type="vector2" value="3, 4" /></ramptb>
<output name="tb" type="vector2" nodename="n_tb" />
<ramp4 name="n_r4" type="color3"><input name="valuetl" type="color3" value="1, 1, 1" /><input name="valuetr" type="color3" value="2, 2, 2" /><input name="valuebl" type="color3" value="3, 3, 3" /><input name="valuebr" type="color3" value="4, 4, 4" /></ramp4>
<output name="r4" type="color3" nodename="n_r4" />
<splitlr name="n_slr" type="float"><input name="valuel" type="float" value="10" /><input name="valuer" type="float" value="20" /><input name="center" type="float" value="0.5" /></splitlr>
<output name="slr" type="float" nodename="n_slr" />
<splittb name="n_stb" type="color4"><input name="valuet" type="color4" value="1, 2, 3, 4" /><input name="valueb" type="color4" value="5, 6, 7, 8" /><input name="center" type="float" value="0.5" /></splittb>
<output name="stb" type="color4" nodename="n_stb" />
<geompropvalue name="n_c" type="float"><input name="geomprop" type="string" value="c" /></geompropvalue>
<splitlr name="n_slrc" type="float"><input name="valuel" type="float" value="10" /><input name="valuer" type="float" value="20" /><input name="center" type="float" nodename="n_c" /></splitlr>
<output name="slrc" type="float" nodename="n_slrc" />
"#;

#[test]
fn ramps_clamp_texcoord() {
    let d = ng(RAMPS);
    exact(&d, "ng/lr", &with_uv(1.5, 0.5), &[20.0]);
    exact(&d, "ng/lr", &with_uv(-2.0, 0.5), &[10.0]);
    exact(&d, "ng/tb", &with_uv(0.5, 7.0), &[1.0, 2.0]);
    exact(&d, "ng/r4", &with_uv(-1.0, -1.0), &[3.0, 3.0, 3.0]);
    exact(&d, "ng/r4", &with_uv(9.0, 9.0), &[2.0, 2.0, 2.0]);
}

#[test]
fn ramps_nan_texcoord() {
    let d = ng(RAMPS);
    let ctx = with_uv(f32::NAN, f32::NAN);
    exact(&d, "ng/lr", &ctx, &[10.0]);
    exact(&d, "ng/tb", &ctx, &[3.0, 4.0]);
    exact(&d, "ng/r4", &ctx, &[3.0, 3.0, 3.0]);
}

#[test]
fn split_hard_step_without_footprint() {
    let d = ng(RAMPS);
    exact(&d, "ng/slr", &with_uv(0.5, 0.5), &[10.0]);
    exact(&d, "ng/slr", &with_uv(0.4999, 0.5), &[10.0]);
    exact(&d, "ng/slr", &with_uv(0.5001, 0.5), &[20.0]);
    exact(&d, "ng/stb", &with_uv(0.5, 0.5), &[5.0, 6.0, 7.0, 8.0]);
    exact(&d, "ng/stb", &with_uv(0.5, 0.5001), &[1.0, 2.0, 3.0, 4.0]);
    exact(&d, "ng/stb", &with_uv(0.5, 0.4999), &[5.0, 6.0, 7.0, 8.0]);
}

#[test]
fn split_nonfinite_coordinate() {
    let d = ng(RAMPS);
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        for fp in [[0.0; 4], [0.1, 0.0, 0.0, 0.1]] {
            let mut ctx = with_uv(x, x);
            ctx.footprint = fp;
            exact(&d, "ng/slr", &ctx, &[10.0]);
            exact(&d, "ng/stb", &ctx, &[5.0, 6.0, 7.0, 8.0]);
        }
    }
}

#[test]
fn split_nonfinite_center_or_footprint() {
    let d = ng(RAMPS);
    for c in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        for fp in [[0.0; 4], [0.1, 0.0, 0.0, 0.1]] {
            let mut ctx = fprop(with_uv(0.7, 0.7), "c", c);
            ctx.footprint = fp;
            exact(&d, "ng/slrc", &ctx, &[10.0]);
        }
    }
    for f in [f32::NAN, f32::INFINITY] {
        let mut ctx = with_uv(0.7, 0.7);
        ctx.footprint = [f, 0.0, 0.0, f];
        exact(&d, "ng/slr", &ctx, &[10.0]);
        exact(&d, "ng/stb", &ctx, &[5.0, 6.0, 7.0, 8.0]);
    }
}

fn gradient(x: &str, i1: &str, i2: &str, interp: i32) -> String {
    ng(&format!(
        r#"<geompropvalue name="n_x" type="float"><input name="geomprop" type="string" value="x" /><input name="default" type="float" value="{x}" /></geompropvalue>
<ramp_gradient name="n_g" type="color4"><input name="x" type="float" nodename="n_x" /><input name="interval1" type="float" value="{i1}" /><input name="interval2" type="float" value="{i2}" />
<input name="color1" type="color4" value="0.1, 0.2, 0.3, 1" /><input name="color2" type="color4" value="0.9, 0.6, 0.25, 0.5" /><input name="prev_color" type="color4" value="0.3, 0.3, 0.3, 0.3" />
<input name="interpolation" type="integer" value="{interp}" /></ramp_gradient>
<output name="o" type="color4" nodename="n_g" />"#
    ))
}

const C1: [f32; 4] = [0.1, 0.2, 0.3, 1.0];
const C2: [f32; 4] = [0.9, 0.6, 0.25, 0.5];
const PREV: [f32; 4] = [0.3, 0.3, 0.3, 0.3];

#[test]
fn ramp_gradient_equal_intervals_linear() {
    exact(
        &gradient("0.5", "0.25", "0.25", 0),
        "ng/o",
        &at(0.5, 0.5),
        &C1,
    );
}

#[test]
fn ramp_gradient_reversed_intervals_linear() {
    // clamp(0.8, 0.7, 0.2) = 0.2, remap gives 1: mix(color1, color2, 1) = c1 + 1*(c2 - c1).
    let want = [0, 1, 2, 3].map(|i| C1[i] + (C2[i] - C1[i]));
    close(
        &gradient("0.8", "0.7", "0.2", 0),
        "ng/o",
        &at(0.5, 0.5),
        &want,
        1e-6,
    );
    let got = lanes::<f32>(&gradient("0.8", "0.7", "0.2", 0), "ng/o", &at(0.5, 0.5));
    assert!(got.iter().zip(want).all(|(g, w)| same(*g, w)), "{got:?}");
}

#[test]
fn ramp_gradient_interpolation_out_of_range() {
    let ctx = at(0.5, 0.5);
    // Below 0: linear (switch gives in1).
    assert_eq!(
        both(&gradient("0.4", "0.2", "0.7", -3), "ng/o", &ctx),
        both(&gradient("0.4", "0.2", "0.7", 0), "ng/o", &ctx)
    );
    // Above 2: the switch's unconnected inputs.
    exact(&gradient("0.4", "0.2", "0.7", 3), "ng/o", &ctx, &[0.0; 4]);
    exact(&gradient("0.4", "0.2", "0.7", 100), "ng/o", &ctx, &[0.0; 4]);
}

#[test]
fn ramp_gradient_nan_x() {
    let d = gradient("0.5", "0.2", "0.7", 0);
    for interp in [0, 1, 2] {
        let d2 = d.replace(
            r#"name="interpolation" type="integer" value="0""#,
            &format!(r#"name="interpolation" type="integer" value="{interp}""#),
        );
        exact(&d2, "ng/o", &fprop(at(0.5, 0.5), "x", f32::NAN), &PREV);
    }
}

fn ramp_doc(ty: i32, interp: i32, num: i32) -> String {
    ng(&format!(
        r#"<ramp name="n_r" type="color4"><input name="type" type="integer" value="{ty}" /><input name="interpolation" type="integer" value="{interp}" /><input name="num_intervals" type="integer" value="{num}" />
<input name="interval1" type="float" value="0.25" /><input name="color1" type="color4" value="0, 0, 0, 1" /><input name="interval2" type="float" value="0.75" /><input name="color2" type="color4" value="1, 0.5, 0.25, 0" />
<input name="interval3" type="float" value="0.9" /><input name="color3" type="color4" value="0.5, 0.5, 0.5, 0.5" /></ramp>
<output name="o" type="color4" nodename="n_r" />"#
    ))
}

#[test]
fn ramp_type_out_of_range() {
    let ctx = at(0.6, 0.3);
    assert_eq!(
        both(&ramp_doc(-2, 0, 3), "ng/o", &ctx),
        both(&ramp_doc(0, 0, 3), "ng/o", &ctx)
    );
    // Types above 3 give x = 0, below interval1: color1.
    exact(&ramp_doc(4, 0, 3), "ng/o", &ctx, &[0.0, 0.0, 0.0, 1.0]);
    exact(&ramp_doc(9, 1, 3), "ng/o", &ctx, &[0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn ramp_num_intervals_small() {
    let ctx = at(0.6, 0.3);
    for n in [-1, 0, 1] {
        exact(&ramp_doc(0, 0, n), "ng/o", &ctx, &[0.0, 0.0, 0.0, 1.0]);
    }
}

#[test]
fn ramp_radial_at_center() {
    // atan(0, 0) = 0: x = 0.5, halfway between intervals 0.25 and 0.75.
    exact(
        &ramp_doc(1, 0, 2),
        "ng/o",
        &at(0.5, 0.5),
        &[0.5, 0.25, 0.125, 0.5],
    );
}

#[test]
fn line_degenerate_segment() {
    let d = ng(
        r#"<line name="n_l" type="float"><input name="radius" type="float" value="0.3" /><input name="point1" type="vector2" value="0.4, 0.5" /><input name="point2" type="vector2" value="0.4, 0.5" /></line><output name="o" type="float" nodename="n_l" />"#,
    );
    exact(&d, "ng/o", &at(0.5, 0.5), &[1.0]);
    exact(&d, "ng/o", &at(0.6, 0.7), &[1.0]);
    exact(&d, "ng/o", &at(0.9, 0.9), &[0.0]);
}

#[test]
fn hexagon_inside_is_sqrt_of_negative() {
    let d = ng(
        r#"<hexagon name="n_h" type="float"><input name="center" type="vector2" value="0.5, 0.5" /><input name="radius" type="float" value="0.3" /></hexagon><output name="o" type="float" nodename="n_h" />
<hexagon name="n_h2" type="float"><input name="center" type="vector2" value="0.2, 0.2" /><input name="radius" type="float" value="0.1" /></hexagon>
<max name="n_m" type="float"><input name="in1" type="float" nodename="n_h" /><input name="in2" type="float" nodename="n_h2" /></max><output name="max" type="float" nodename="n_m" />
<tiledhexagons name="n_t" type="color3"><input name="size" type="float" value="0.8" /><input name="staggered" type="boolean" value="true" /></tiledhexagons><output name="t" type="color3" nodename="n_t" />"#,
    );
    exact(&d, "ng/o", &at(0.5, 0.5), &[1.0]);
    exact(&d, "ng/o", &at(0.6, 0.45), &[1.0]);
    exact(&d, "ng/o", &at(0.95, 0.5), &[0.0]);
    // Combining hexagons keeps them (the reference renderer loses them here).
    exact(&d, "ng/max", &at(0.5, 0.5), &[1.0]);
    exact(&d, "ng/max", &at(0.2, 0.2), &[1.0]);
    exact(&d, "ng/max", &at(0.95, 0.05), &[0.0]);
    exact(&d, "ng/t", &at(0.05, 0.05), &[1.0, 1.0, 1.0]);
}

#[test]
fn shapes_nonfinite_texcoord() {
    let d = ng(
        r#"<checkerboard name="n_c" type="color3" /><output name="c" type="color3" nodename="n_c" />
<circle name="n_ci" type="float"><input name="radius" type="float" value="100" /></circle><output name="ci" type="float" nodename="n_ci" />"#,
    );
    exact(&d, "ng/c", &with_uv(f32::NAN, 0.5), &[f32::NAN; 3]);
    exact(&d, "ng/c", &with_uv(f32::INFINITY, 0.5), &[f32::NAN; 3]);
    // NaN > r*r is false: the circle's "inside" branch.
    exact(&d, "ng/ci", &with_uv(f32::NAN, 0.5), &[1.0]);
    exact(&d, "ng/ci", &with_uv(f32::INFINITY, 0.5), &[0.0]);
}

// --- noise: degenerate inputs ----------------------------------------------------------------

const NOISES: &str = r#"
<noise2d name="n_n2" type="float"><input name="pivot" type="float" value="0.25" /></noise2d><output name="n2" type="float" nodename="n_n2" />
<noise2d name="n_n2v" type="vector3"><input name="amplitude" type="float" value="2" /><input name="pivot" type="float" value="-0.5" /></noise2d><output name="n2v" type="vector3" nodename="n_n2v" />
<geompropvalue name="n_p" type="vector3"><input name="geomprop" type="string" value="p" /></geompropvalue>
<noise3d name="n_n3" type="color4"><input name="pivot" type="float" value="0.125" /><input name="position" type="vector3" nodename="n_p" /></noise3d><output name="n3" type="color4" nodename="n_n3" />
<fractal2d name="n_f2" type="float" /><output name="f2" type="float" nodename="n_f2" />
<fractal3d name="n_f3" type="vector2"><input name="position" type="vector3" nodename="n_p" /></fractal3d><output name="f3" type="vector2" nodename="n_f3" />
<cellnoise2d name="n_c2" type="float" /><output name="c2" type="float" nodename="n_c2" />
<cellnoise3d name="n_c3" type="float"><input name="position" type="vector3" nodename="n_p" /></cellnoise3d><output name="c3" type="float" nodename="n_c3" />
<worleynoise2d name="n_w2" type="vector3" /><output name="w2" type="vector3" nodename="n_w2" />
<worleynoise3d name="n_w3" type="float"><input name="position" type="vector3" nodename="n_p" /><input name="style" type="integer" value="1" /></worleynoise3d><output name="w3" type="float" nodename="n_w3" />
<unifiednoise2d name="n_u2" type="float"><input name="type" type="integer" value="3" /></unifiednoise2d><output name="u2" type="float" nodename="n_u2" />
<unifiednoise3d name="n_u3" type="float"><input name="position" type="vector3" nodename="n_p" /><input name="type" type="integer" value="2" /></unifiednoise3d><output name="u3" type="float" nodename="n_u3" />
<flake2d name="n_fl" type="multioutput" /><output name="fl_id" type="integer" nodename="n_fl" output="id" /><output name="fl_n" type="vector3" nodename="n_fl" output="flakenormal" />
"#;

#[test]
fn noise_nonfinite_coordinates() {
    let d = ng(NOISES);
    // The cell at (0, 0): cellnoise2d(0.5, 0.5) (0.86031276 in the reference notes).
    let cell00 = lanes::<f32>(&d, "ng/c2", &with_uv(0.5, 0.5))[0];
    assert!((cell00 - 0.860_312_76).abs() < 1e-7, "{cell00}");
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 3e9, -3e9] {
        let ctx = with_prop(with_uv(x, x), "p", GeomPropValue::Floats(vec![x, x, x]));
        for out in ["n2v", "n3", "f3", "c3", "w2", "w3", "u2", "u3", "fl_n"] {
            for (mode, got) in ["f32", "f64"]
                .iter()
                .zip(both(&d, &format!("ng/{out}"), &ctx))
            {
                assert!(
                    got.iter().all(|g| g.is_finite()),
                    "{out} {x} ({mode}): {got:?}"
                );
            }
        }
        if x.is_nan() {
            exact(&d, "ng/n2", &ctx, &[0.25]);
            exact(&d, "ng/n2v", &ctx, &[-0.5; 3]);
            exact(&d, "ng/n3", &ctx, &[0.125; 4]);
            exact(&d, "ng/f2", &ctx, &[0.0]);
            exact(&d, "ng/c2", &ctx, &[cell00]);
        }
    }
}

#[test]
fn fractal_octaves_nonpositive() {
    for o in [0, -1, i32::MIN] {
        let d = ng(&format!(
            r#"<fractal2d name="n_f" type="color3"><input name="octaves" type="integer" value="{o}" /></fractal2d><output name="o" type="color3" nodename="n_f" />
<fractal3d name="n_g" type="float"><input name="octaves" type="integer" value="{o}" /></fractal3d><output name="g" type="float" nodename="n_g" />"#
        ));
        exact(&d, "ng/o", &at(0.3, 0.7), &[0.0; 3]);
        exact(&d, "ng/g", &at(0.3, 0.7), &[0.0]);
    }
}

#[test]
fn worley_large_jitter_is_finite() {
    let d = ng(
        r#"<worleynoise2d name="n_w" type="vector3"><input name="jitter" type="float" value="50" /></worleynoise2d><output name="o" type="vector3" nodename="n_w" />"#,
    );
    for (u, v) in [(0.1, 0.2), (3.7, -8.2)] {
        for got in both(&d, "ng/o", &with_uv(u, v)) {
            assert!(
                got.iter()
                    .all(|x| x.is_finite() && *x >= 0.0 && *x <= 1000.0),
                "{got:?}"
            );
        }
    }
}

fn unified(ty: i32, extra: &str) -> String {
    ng(&format!(
        r#"<unifiednoise2d name="n_u" type="float"><input name="type" type="integer" value="{ty}" />{extra}</unifiednoise2d><output name="o" type="float" nodename="n_u" />
<unifiednoise3d name="n_u3" type="float"><input name="type" type="integer" value="{ty}" />{extra}</unifiednoise3d><output name="o3" type="float" nodename="n_u3" />"#
    ))
}

#[test]
fn unifiednoise_type_out_of_range() {
    let ctx = at(0.3, 0.6);
    let range = r#"<input name="outmin" type="float" value="-0.5" /><input name="outmax" type="float" value="1.5" />"#;
    for ty in [4, 9, 10, 1000] {
        exact(&unified(ty, range), "ng/o", &ctx, &[-0.5]);
        exact(&unified(ty, range), "ng/o3", &ctx, &[-0.5]);
    }
    assert_eq!(
        both(&unified(-7, range), "ng/o", &ctx),
        both(&unified(0, range), "ng/o", &ctx)
    );
}

#[test]
fn random_min_above_max() {
    let d = ng(
        r#"<randomfloat name="n_r" type="float"><input name="in" type="float" value="0.37" /><input name="min" type="float" value="3" /><input name="max" type="float" value="-2" /></randomfloat><output name="o" type="float" nodename="n_r" />
<unifiednoise2d name="n_u" type="float"><input name="outmin" type="float" value="2" /><input name="outmax" type="float" value="1" /></unifiednoise2d><output name="u" type="float" nodename="n_u" />"#,
    );
    exact(&d, "ng/o", &at(0.5, 0.5), &[-2.0]);
    exact(&d, "ng/u", &at(0.3, 0.4), &[1.0]);
}

#[test]
fn random_nonfinite_inputs() {
    let d = ng(
        r#"<geompropvalue name="n_x" type="float"><input name="geomprop" type="string" value="x" /></geompropvalue>
<randomfloat name="n_r" type="float"><input name="in" type="float" nodename="n_x" /><input name="min" type="float" value="-1" /><input name="max" type="float" value="2" /></randomfloat><output name="o" type="float" nodename="n_r" />
<randomcolor name="n_c" type="color3"><input name="in" type="float" nodename="n_x" /></randomcolor><output name="c" type="color3" nodename="n_c" />
<randomcolor name="n_s" type="color3"><input name="in" type="integer" value="5" /><input name="seed" type="integer" value="2147483647" /></randomcolor><output name="s" type="color3" nodename="n_s" />
<randomfloat name="n_ri" type="float"><input name="in" type="integer" value="-2147483648" /><input name="seed" type="integer" value="2147483647" /></randomfloat><output name="ri" type="float" nodename="n_ri" />"#,
    );
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30] {
        let ctx = fprop(at(0.5, 0.5), "x", x);
        for got in both(&d, "ng/o", &ctx) {
            assert!(got[0] >= -1.0 && got[0] <= 2.0, "{x}: {got:?}");
        }
        for got in both(&d, "ng/c", &ctx) {
            assert!(got.iter().all(|c| c.is_finite()), "{x}: {got:?}");
        }
    }
    for out in ["ng/s", "ng/ri"] {
        for got in both(&d, out, &at(0.5, 0.5)) {
            assert!(got.iter().all(|c| c.is_finite()), "{out}: {got:?}");
        }
    }
}

const FLAKES: &str = r#"
<flake2d name="n_z" type="multioutput"><input name="size" type="float" value="0" /></flake2d>
<output name="z_id" type="integer" nodename="n_z" output="id" /><output name="z_rand" type="float" nodename="n_z" output="rand" />
<output name="z_presence" type="float" nodename="n_z" output="presence" /><output name="z_normal" type="vector3" nodename="n_z" output="flakenormal" />
<flake3d name="n_z3" type="multioutput"><input name="size" type="float" value="0" /></flake3d>
<output name="z3_id" type="integer" nodename="n_z3" output="id" /><output name="z3_normal" type="vector3" nodename="n_z3" output="flakenormal" />
<flake2d name="n_hi" type="multioutput"><input name="size" type="float" value="0.05" /><input name="coverage" type="float" value="7" /></flake2d><output name="hi" type="float" nodename="n_hi" output="presence" />
<flake2d name="n_one" type="multioutput"><input name="size" type="float" value="0.05" /><input name="coverage" type="float" value="1" /></flake2d><output name="one" type="float" nodename="n_one" output="presence" />
<flake3d name="n_lo" type="multioutput"><input name="size" type="float" value="0.05" /><input name="coverage" type="float" value="-3" /></flake3d><output name="lo" type="integer" nodename="n_lo" output="id" />
<flake3d name="n_zero" type="multioutput"><input name="size" type="float" value="0.05" /><input name="coverage" type="float" value="0" /></flake3d><output name="zero" type="integer" nodename="n_zero" output="id" />
"#;

#[test]
fn flake_size_zero_is_no_flake() {
    let d = ng(FLAKES);
    for (u, v) in [(0.5, 0.5), (0.0, 0.0), (0.13, 0.77)] {
        let ctx = at(u, v);
        exact(&d, "ng/z_id", &ctx, &[0.0]);
        exact(&d, "ng/z_rand", &ctx, &[0.0]);
        exact(&d, "ng/z_presence", &ctx, &[0.0]);
        exact(&d, "ng/z_normal", &ctx, &[0.0, 0.0, 1.0]);
        exact(&d, "ng/z3_id", &ctx, &[0.0]);
        exact(&d, "ng/z3_normal", &ctx, &[0.0, 0.0, 1.0]);
    }
}

#[test]
fn flake_coverage_is_clamped() {
    let d = ng(FLAKES);
    for (u, v) in [(0.5, 0.5), (0.21, 0.34), (0.8, 0.1)] {
        let ctx = at(u, v);
        assert_eq!(both(&d, "ng/hi", &ctx), both(&d, "ng/one", &ctx));
        assert_eq!(both(&d, "ng/lo", &ctx), both(&d, "ng/zero", &ctx));
    }
}

/// Cell (13010, 3335, 0) holds a flake whose `xi1` hash is 2^32 - 128 or more: 1.0 in f32
/// (found by searching the runtime's hash).
#[test]
fn flake_xi1_one_gives_nan_normal_in_f32() {
    let d = ng(
        r#"<constant name="p" type="vector3"><input name="value" type="vector3" value="13010.5, 3335.5, 0.5" /></constant><flake3d name="n_f" type="multioutput"><input name="size" type="float" value="1" /><input name="coverage" type="float" value="1" /><input name="position" type="vector3" nodename="p" /></flake3d>
<output name="id" type="integer" nodename="n_f" output="id" /><output name="presence" type="float" nodename="n_f" output="presence" /><output name="n" type="vector3" nodename="n_f" output="flakenormal" />"#,
    );
    let ctx = at(0.5, 0.5);
    exact(&d, "ng/id", &ctx, &[11118066.0]);
    let got = lanes::<f32>(&d, "ng/n", &ctx);
    assert!(got.iter().all(|x| x.is_nan()), "{got:?}");
    // In f64, bits / (2^32 - 1) stays below 1: a finite normal.
    let got = lanes::<f64>(&d, "ng/n", &ctx);
    assert!(got.iter().all(|x| x.is_finite()), "{got:?}");
}

// --- geometric and application nodes --------------------------------------------------------

fn frame_ctx() -> ShadingContext {
    ShadingContext {
        position_object: [1.0, 2.0, 3.0],
        position_world: [4.0, 5.0, 6.0],
        normal_object: [0.0, 1.0, 0.0],
        normal_world: [0.6, 0.0, 0.8],
        tangent_object: [0.0, 0.0, 1.0],
        tangent_world: [0.8, 0.0, -0.6],
        bitangent_object: [1.0, 0.0, 0.0],
        bitangent_world: [0.0, -1.0, 0.0],
        texcoord: [
            [0.1, 0.2, 0.3],
            [0.4, 0.5, 0.6],
            [0.7, 0.8, 0.9],
            [1.5, 2.5, 3.5],
        ],
        geomcolor: [[0.25, 0.5, 0.75, 1.0], [0.125, 0.375, 0.625, 0.875]],
        frame: 12.5,
        time: 0.75,
        ..Default::default()
    }
}

const GEOM: &str = r#"
<position name="n_po" type="vector3" /><output name="po" type="vector3" nodename="n_po" />
<position name="n_pw" type="vector3"><input name="space" type="string" value="world" /></position><output name="pw" type="vector3" nodename="n_pw" />
<position name="n_px" type="vector3"><input name="space" type="string" value="tangent" /></position><output name="px" type="vector3" nodename="n_px" />
<normal name="n_no" type="vector3"><input name="space" type="string" value="bogus" /></normal><output name="no" type="vector3" nodename="n_no" />
<normal name="n_nw" type="vector3"><input name="space" type="string" value="world" /></normal><output name="nw" type="vector3" nodename="n_nw" />
<tangent name="n_to" type="vector3"><input name="space" type="string" value="model" /><input name="index" type="integer" value="2" /></tangent><output name="to" type="vector3" nodename="n_to" />
<tangent name="n_tw" type="vector3"><input name="space" type="string" value="world" /><input name="index" type="integer" value="-1" /></tangent><output name="tw" type="vector3" nodename="n_tw" />
<bitangent name="n_bo" type="vector3"><input name="space" type="string" value="" /></bitangent><output name="bo" type="vector3" nodename="n_bo" />
<bitangent name="n_bw" type="vector3"><input name="space" type="string" value="world" /><input name="index" type="integer" value="3" /></bitangent><output name="bw" type="vector3" nodename="n_bw" />
<texcoord name="n_t2" type="vector2"><input name="index" type="integer" value="1" /></texcoord><output name="t2" type="vector2" nodename="n_t2" />
<texcoord name="n_t3" type="vector3"><input name="index" type="integer" value="3" /></texcoord><output name="t3" type="vector3" nodename="n_t3" />
<texcoord name="n_t30" type="vector3" /><output name="t30" type="vector3" nodename="n_t30" />
<texcoord name="n_tbad" type="vector2"><input name="index" type="integer" value="4" /></texcoord><output name="tbad" type="vector2" nodename="n_tbad" />
<texcoord name="n_tneg" type="vector2"><input name="index" type="integer" value="-1" /></texcoord><output name="tneg" type="vector2" nodename="n_tneg" />
<texcoord name="n_t3bad" type="vector3"><input name="index" type="integer" value="99" /></texcoord><output name="t3bad" type="vector3" nodename="n_t3bad" />
<geomcolor name="n_gf" type="float" /><output name="gf" type="float" nodename="n_gf" />
<geomcolor name="n_g3" type="color3"><input name="index" type="integer" value="1" /></geomcolor><output name="g3" type="color3" nodename="n_g3" />
<geomcolor name="n_g4" type="color4" /><output name="g4" type="color4" nodename="n_g4" />
<geomcolor name="n_gbad" type="color4"><input name="index" type="integer" value="2" /></geomcolor><output name="gbad" type="color4" nodename="n_gbad" />
<geomcolor name="n_gneg" type="color3"><input name="index" type="integer" value="-1" /></geomcolor><output name="gneg" type="color3" nodename="n_gneg" />
<frame name="n_fr" type="float" /><output name="fr" type="float" nodename="n_fr" />
<time name="n_ti" type="float"><input name="fps" type="float" value="60" /></time><output name="ti" type="float" nodename="n_ti" />
"#;

#[test]
fn position_normal_tangent_bitangent() {
    let d = ng(GEOM);
    let c = frame_ctx();
    exact(&d, "ng/po", &c, &[1.0, 2.0, 3.0]);
    exact(&d, "ng/pw", &c, &[4.0, 5.0, 6.0]);
    exact(&d, "ng/nw", &c, &[0.6, 0.0, 0.8]);
    exact(&d, "ng/tw", &c, &[0.8, 0.0, -0.6]);
    exact(&d, "ng/bw", &c, &[0.0, -1.0, 0.0]);
}

#[test]
fn geometric_space_not_world_is_object() {
    let d = ng(GEOM);
    let c = frame_ctx();
    exact(&d, "ng/px", &c, &[1.0, 2.0, 3.0]);
    exact(&d, "ng/no", &c, &[0.0, 1.0, 0.0]);
    exact(&d, "ng/to", &c, &[0.0, 0.0, 1.0]);
    exact(&d, "ng/bo", &c, &[1.0, 0.0, 0.0]);
}

#[test]
fn texcoord_sets() {
    let d = ng(GEOM);
    let c = frame_ctx();
    exact(&d, "ng/t2", &c, &[0.4, 0.5]);
    exact(&d, "ng/t3", &c, &[1.5, 2.5, 3.5]);
    exact(&d, "ng/t30", &c, &[0.1, 0.2, 0.3]);
}

#[test]
fn texcoord_index_out_of_range() {
    let d = ng(GEOM);
    let c = frame_ctx();
    exact(&d, "ng/tbad", &c, &[0.0, 0.0]);
    exact(&d, "ng/tneg", &c, &[0.0, 0.0]);
    exact(&d, "ng/t3bad", &c, &[0.0, 0.0, 0.0]);
}

#[test]
fn geomcolor_sets() {
    let d = ng(GEOM);
    let c = frame_ctx();
    exact(&d, "ng/gf", &c, &[0.25]);
    exact(&d, "ng/g3", &c, &[0.125, 0.375, 0.625]);
    exact(&d, "ng/g4", &c, &[0.25, 0.5, 0.75, 1.0]);
}

#[test]
fn geomcolor_index_out_of_range() {
    let d = ng(GEOM);
    let c = frame_ctx();
    exact(&d, "ng/gbad", &c, &[0.0; 4]);
    exact(&d, "ng/gneg", &c, &[0.0; 3]);
}

#[test]
fn frame_and_time() {
    let d = ng(GEOM);
    let c = frame_ctx();
    exact(&d, "ng/fr", &c, &[12.5]);
    // fps is ignored (the reference reads u_time).
    exact(&d, "ng/ti", &c, &[0.75]);
    exact(&d, "ng/fr", &ShadingContext::default(), &[1.0]);
    exact(&d, "ng/ti", &ShadingContext::default(), &[0.0]);
}

const PROPS: &str = r#"
<geompropvalue name="n_f" type="float"><input name="geomprop" type="string" value="f" /><input name="default" type="float" value="-1" /></geompropvalue><output name="f" type="float" nodename="n_f" />
<geompropvalue name="n_c3" type="color3"><input name="geomprop" type="string" value="c3" /><input name="default" type="color3" value="1, 2, 3" /></geompropvalue><output name="c3" type="color3" nodename="n_c3" />
<geompropvalue name="n_v2" type="vector2"><input name="geomprop" type="string" value="v2" /><input name="default" type="vector2" value="7, 8" /></geompropvalue><output name="v2" type="vector2" nodename="n_v2" />
<geompropvalue name="n_v4" type="vector4"><input name="geomprop" type="string" value="v4" /><input name="default" type="vector4" value="1, 1, 1, 1" /></geompropvalue><output name="v4" type="vector4" nodename="n_v4" />
<geompropvalue name="n_i" type="integer"><input name="geomprop" type="string" value="i" /><input name="default" type="integer" value="42" /></geompropvalue><output name="i" type="integer" nodename="n_i" />
<geompropvalue name="n_b" type="boolean"><input name="geomprop" type="string" value="b" /><input name="default" type="boolean" value="true" /></geompropvalue><output name="b" type="boolean" nodename="n_b" />
<geompropvalueuniform name="n_s" type="string"><input name="geomprop" type="string" value="s" /><input name="default" type="string" value="dflt" /></geompropvalueuniform><output name="s" type="string" nodename="n_s" />
"#;

#[test]
fn geompropvalue_present() {
    let d = ng(PROPS);
    let mut c = ShadingContext::default();
    for (n, v) in [
        ("f", GeomPropValue::Floats(vec![0.5])),
        ("c3", GeomPropValue::Floats(vec![0.1, 0.2, 0.3])),
        ("v2", GeomPropValue::Floats(vec![-4.0, 4.0])),
        ("v4", GeomPropValue::Floats(vec![0.0, 0.25, 0.5, 0.75])),
        ("i", GeomPropValue::Integer(-9)),
        ("b", GeomPropValue::Boolean(false)),
    ] {
        c = with_prop(c, n, v);
    }
    exact(&d, "ng/f", &c, &[0.5]);
    exact(&d, "ng/c3", &c, &[0.1, 0.2, 0.3]);
    exact(&d, "ng/v2", &c, &[-4.0, 4.0]);
    exact(&d, "ng/v4", &c, &[0.0, 0.25, 0.5, 0.75]);
    exact(&d, "ng/i", &c, &[-9.0]);
    exact(&d, "ng/b", &c, &[0.0]);
}

#[test]
fn geompropvalue_missing_or_mismatched_gives_default() {
    let d = ng(PROPS);
    let none = ShadingContext::default();
    exact(&d, "ng/f", &none, &[-1.0]);
    exact(&d, "ng/c3", &none, &[1.0, 2.0, 3.0]);
    exact(&d, "ng/i", &none, &[42.0]);
    exact(&d, "ng/b", &none, &[1.0]);
    let mut c = ShadingContext::default();
    for (n, v) in [
        ("f", GeomPropValue::Integer(3)),
        ("c3", GeomPropValue::Floats(vec![0.1])),
        ("v2", GeomPropValue::Floats(vec![1.0, 2.0, 3.0])),
        ("v4", GeomPropValue::String("x".into())),
        ("i", GeomPropValue::Floats(vec![1.0])),
        ("b", GeomPropValue::Integer(1)),
    ] {
        c = with_prop(c, n, v);
    }
    exact(&d, "ng/f", &c, &[-1.0]);
    exact(&d, "ng/c3", &c, &[1.0, 2.0, 3.0]);
    exact(&d, "ng/v2", &c, &[7.0, 8.0]);
    exact(&d, "ng/v4", &c, &[1.0; 4]);
    exact(&d, "ng/i", &c, &[42.0]);
    exact(&d, "ng/b", &c, &[1.0]);
}

#[test]
fn geompropvalueuniform_string_gives_default() {
    let d = ng(PROPS);
    let c = with_prop(
        ShadingContext::default(),
        "s",
        GeomPropValue::String("host".into()),
    );
    for ctx in [ShadingContext::default(), c] {
        let got = eval_str::<f32>(&d, "ng/s", &ctx, false).unwrap();
        match got {
            Some(Value::Str(_, s)) => assert_eq!(s, "dflt"),
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn constant_passes_through() {
    let d = ng(
        r#"<constant name="n_f" type="float"><input name="value" type="float" value="0.3" /></constant><output name="f" type="float" nodename="n_f" />
<constant name="n_c" type="color4"><input name="value" type="color4" value="0.1, 0.2, 0.3, 0.4" /></constant><output name="c" type="color4" nodename="n_c" />
<constant name="n_v" type="vector2"><input name="value" type="vector2" value="-1e30, 3" /></constant><output name="v" type="vector2" nodename="n_v" />
<constant name="n_i" type="integer"><input name="value" type="integer" value="-2147483648" /></constant><output name="i" type="integer" nodename="n_i" />
<constant name="n_b" type="boolean"><input name="value" type="boolean" value="true" /></constant><output name="b" type="boolean" nodename="n_b" />
<constant name="n_s" type="string"><input name="value" type="string" value="abc" /></constant><output name="s" type="string" nodename="n_s" />
<constant name="n_m" type="matrix33"><input name="value" type="matrix33" value="1, 2, 3, 4, 5, 6, 7, 8, 9" /></constant><output name="m" type="matrix33" nodename="n_m" />"#,
    );
    let c = ShadingContext::default();
    exact(&d, "ng/f", &c, &[0.3]);
    exact(&d, "ng/c", &c, &[0.1, 0.2, 0.3, 0.4]);
    exact(&d, "ng/v", &c, &[-1e30, 3.0]);
    exact(&d, "ng/i", &c, &[-2147483648.0]);
    exact(&d, "ng/b", &c, &[1.0]);
    exact(
        &d,
        "ng/m",
        &c,
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    );
    match eval_str::<f64>(&d, "ng/s", &c, false).unwrap() {
        Some(Value::Str(_, s)) => assert_eq!(s, "abc"),
        other => panic!("{other:?}"),
    }
}

// --- shader ----------------------------------------------------------------------------------

const SHADERS: &str = r#"
<geompropvalue name="n_e" type="float"><input name="geomprop" type="string" value="e" /><input name="default" type="float" value="0.8" /></geompropvalue>
<surface_unlit name="n_s" type="surfaceshader"><input name="emission" type="float" nodename="n_e" /><input name="emission_color" type="color3" value="0.3, 0.6, 0.9" /><input name="transmission" type="float" value="0.4" /><input name="transmission_color" type="color3" value="0.2, 0.5, 0.8" /><input name="opacity" type="float" value="0.7" /></surface_unlit>
<surfacematerial name="n_m" type="material"><input name="surfaceshader" type="surfaceshader" nodename="n_s" /></surfacematerial>
<surfacematerial name="n_empty" type="material" />
<nodedef name="ND_myshader" node="myshader"><input name="c" type="color3" value="1, 0, 0" /><output name="out" type="surfaceshader" /></nodedef>
<myshader name="n_ss" type="surfaceshader" />
<surfacematerial name="n_opaque" type="material"><input name="surfaceshader" type="surfaceshader" nodename="n_ss" /></surfacematerial>
<volumematerial name="n_vol" type="material" />
"#;

fn shader<R: Real>(ctx: &ShadingContext, out: &str) -> Option<([f32; 3], [f32; 3])> {
    with_value::<R, _>(&top(SHADERS), out, ctx, &[], |v| match v {
        V::Shader {
            color,
            transparency,
        } => Some((
            color.map(|x| x.to_f64() as f32),
            transparency.map(|x| x.to_f64() as f32),
        )),
        _ => None,
    })
}

#[test]
fn shader_surface_unlit() {
    let (e, op, tr) = (0.8f32, 0.7f32, 0.4f32);
    let ec = [0.3f32, 0.6, 0.9];
    let tc = [0.2f32, 0.5, 0.8];
    let color = ec.map(|c| e * c * op);
    let transparency = tc.map(|c| (1.0 - op) + tr * c * op);
    let ctx = ShadingContext::default();
    let got = shader::<f32>(&ctx, "n_m").unwrap();
    assert_eq!(got, (color, transparency));
    let got = shader::<f64>(&ctx, "n_m").unwrap();
    for k in 0..3 {
        assert!((got.0[k] - color[k]).abs() < 1e-7, "{got:?}");
        assert!((got.1[k] - transparency[k]).abs() < 1e-7, "{got:?}");
    }
}

#[test]
fn shader_surface_unlit_nan_emission() {
    let ctx = fprop(ShadingContext::default(), "e", f32::NAN);
    for got in [shader::<f32>(&ctx, "n_m"), shader::<f64>(&ctx, "n_m")] {
        let (c, t) = got.unwrap();
        assert!(c.iter().all(|x| x.is_nan()), "{c:?}");
        assert!(t.iter().all(|x| x.is_finite()), "{t:?}");
    }
}

#[test]
fn shader_materials_without_a_shader_are_null() {
    let d = top(SHADERS);
    let ctx = ShadingContext::default();
    for out in ["n_empty", "n_opaque", "n_vol"] {
        assert_eq!(eval_str::<f32>(&d, out, &ctx, false), Ok(None), "{out}");
        assert_eq!(eval_str::<f64>(&d, out, &ctx, false), Ok(None), "{out}");
    }
}

// --- more than 16 arguments, non-constant space -------------------------------------------------

/// A ramp with all ten control points (ND_ramp has 24 inputs).
#[test]
fn ramp_ten_intervals() {
    let mut inputs = String::new();
    for k in 1..=10 {
        let x = (k - 1) as f32 / 9.0;
        let c = if k % 2 == 0 {
            "1, 1, 1, 1"
        } else {
            "0, 0, 0, 0"
        };
        inputs += &format!(
            r#"<input name="interval{k}" type="float" value="{x:.6}" /><input name="color{k}" type="color4" value="{c}" />"#
        );
    }
    let d = ng(&format!(
        r#"<ramp name="n_r" type="color4"><input name="interpolation" type="integer" value="2" /><input name="num_intervals" type="integer" value="10" />{inputs}</ramp><output name="o" type="color4" nodename="n_r" />"#
    ));
    // Step interpolation: interval k (between x_k and x_k+1) gives color k+1 at or above x_k+1.
    exact(&d, "ng/o", &at(0.95, 0.5), &[0.0; 4]);
    exact(&d, "ng/o", &at(0.85, 0.5), &[1.0; 4]);
}

/// `space` as a run-time parameter reaches the op (the IR lowers only constant spaces).
#[test]
fn position_space_parameter() {
    let d = ng(
        r#"<position name="n_p" type="vector3"><input name="space" type="string" value="world" /></position><output name="o" type="vector3" nodename="n_p" />"#,
    );
    let got = with_value::<f32, _>(&d, "ng/o", &frame_ctx(), &["ng/n_p/space"], |v| {
        v.lanes().to_vec()
    });
    assert_eq!(got, vec![4.0, 5.0, 6.0]);
}
