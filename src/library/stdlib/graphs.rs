//! The stdlib nodes that the project implements as nodegraphs over other stdlib nodes:
//! `tiledimage`, `triplanarprojection` and `latlongimage`, written (for every type
//! variant) as MaterialX text and loaded into the built-in library. They follow the
//! specification's definitions in the reference's operation order, so that the image
//! lookups inside them see the same coordinates, and their screen derivatives (which pick
//! mip levels) come from the coordinates as the graph computes them.

/// The type variants of the texture graphs.
const TYPES: [&str; 6] = ["float", "color3", "color4", "vector2", "vector3", "vector4"];

fn tiledimage(t: &str) -> String {
    format!(
        r#"  <nodegraph name="NG_tiledimage_{t}" nodedef="ND_tiledimage_{t}">
    <multiply name="tiled" type="vector2">
      <input name="in1" type="vector2" interfacename="texcoord" />
      <input name="in2" type="vector2" interfacename="uvtiling" />
    </multiply>
    <subtract name="offset" type="vector2">
      <input name="in1" type="vector2" nodename="tiled" />
      <input name="in2" type="vector2" interfacename="uvoffset" />
    </subtract>
    <divide name="per_image" type="vector2">
      <input name="in1" type="vector2" nodename="offset" />
      <input name="in2" type="vector2" interfacename="realworldimagesize" />
    </divide>
    <multiply name="per_tile" type="vector2">
      <input name="in1" type="vector2" nodename="per_image" />
      <input name="in2" type="vector2" interfacename="realworldtilesize" />
    </multiply>
    <image name="image" type="{t}">
      <input name="file" type="filename" interfacename="file" />
      <input name="default" type="{t}" interfacename="default" />
      <input name="texcoord" type="vector2" nodename="per_tile" />
      <input name="uaddressmode" type="string" value="periodic" />
      <input name="vaddressmode" type="string" value="periodic" />
      <input name="filtertype" type="string" interfacename="filtertype" />
      <input name="framerange" type="string" interfacename="framerange" />
      <input name="frameoffset" type="integer" interfacename="frameoffset" />
      <input name="frameendaction" type="string" interfacename="frameendaction" />
    </image>
    <output name="out" type="{t}" nodename="image" />
  </nodegraph>
"#
    )
}

fn triplanar(t: &str) -> String {
    let image = |axis: &str, uv: &str| {
        format!(
            r#"    <image name="image_{axis}" type="{t}">
      <input name="file" type="filename" interfacename="file{axis}" />
      <input name="layer" type="string" interfacename="layer{axis}" />
      <input name="default" type="{t}" interfacename="default" />
      <input name="texcoord" type="vector2" nodename="{uv}" />
      <input name="uaddressmode" type="string" value="periodic" />
      <input name="vaddressmode" type="string" value="periodic" />
      <input name="filtertype" type="string" interfacename="filtertype" />
      <input name="framerange" type="string" interfacename="framerange" />
      <input name="frameoffset" type="integer" interfacename="frameoffset" />
      <input name="frameendaction" type="string" interfacename="frameendaction" />
    </image>
"#
        )
    };
    let combine = |name: &str, a: (&str, &str), b: (&str, &str)| {
        format!(
            r#"    <combine2 name="{name}" type="vector2">
      <input name="in1" type="float" nodename="{}" output="{}" />
      <input name="in2" type="float" nodename="{}" output="{}" />
    </combine2>
"#,
            a.0, a.1, b.0, b.1
        )
    };
    let switch = |name: &str, a: &str, b: &str, c: &str| {
        format!(
            r#"    <switch name="{name}" type="vector2">
      <input name="in1" type="vector2" nodename="{a}" />
      <input name="in2" type="vector2" nodename="{b}" />
      <input name="in3" type="vector2" nodename="{c}" />
      <input name="which" type="integer" interfacename="upaxis" />
    </switch>
"#
        )
    };
    let weight = |axis: &str, out: &str| {
        format!(
            r#"    <multiply name="weighted_{axis}" type="{t}">
      <input name="in1" type="{t}" nodename="image_{axis}" />
      <input name="in2" type="float" nodename="weights" output="{out}" />
    </multiply>
"#
        )
    };
    let p = ("position", "outx");
    let (px, py, pz) = (p, ("position", "outy"), ("position", "outz"));
    let mut s = format!(
        r#"  <nodegraph name="NG_triplanarprojection_{t}" nodedef="ND_triplanarprojection_{t}">
    <separate3 name="position" type="multioutput">
      <input name="in" type="vector3" interfacename="position" />
    </separate3>
    <multiply name="minus_y" type="float">
      <input name="in1" type="float" nodename="position" output="outy" />
      <input name="in2" type="float" value="-1" />
    </multiply>
"#
    );
    s += &combine("yz", py, pz);
    s += &combine("xz", px, pz);
    s += &combine("xy", px, py);
    s += &combine("xy_x_up", ("minus_y", "out"), px);
    s += &combine("xz_x_up", pz, px);
    s += &combine("yz_y_up", pz, py);
    s += &switch("uv_x", "yz_y_up", "yz_y_up", "yz");
    s += &switch("uv_y", "xz_x_up", "xz", "xz");
    s += &switch("uv_z", "xy_x_up", "xy", "xy");
    s += &image("x", "uv_x");
    s += &image("y", "uv_y");
    s += &image("z", "uv_z");
    s += r#"    <normalize name="n" type="vector3">
      <input name="in" type="vector3" interfacename="normal" />
    </normalize>
    <absval name="abs_n" type="vector3">
      <input name="in" type="vector3" nodename="n" />
    </absval>
    <dotproduct name="abs_n_sum" type="float">
      <input name="in1" type="vector3" nodename="abs_n" />
      <input name="in2" type="vector3" value="1.0, 1.0, 1.0" />
    </dotproduct>
    <divide name="abs_n_weights" type="vector3">
      <input name="in1" type="vector3" nodename="abs_n" />
      <input name="in2" type="float" nodename="abs_n_sum" />
    </divide>
    <clamp name="blend" type="float">
      <input name="in" type="float" interfacename="blend" />
      <input name="low" type="float" value="0.03" />
    </clamp>
    <divide name="one_over_blend" type="float">
      <input name="in1" type="float" value="1.0" />
      <input name="in2" type="float" nodename="blend" />
    </divide>
    <power name="sharpened" type="vector3">
      <input name="in1" type="vector3" nodename="abs_n_weights" />
      <input name="in2" type="float" nodename="one_over_blend" />
    </power>
    <dotproduct name="sharpened_sum" type="float">
      <input name="in1" type="vector3" nodename="sharpened" />
      <input name="in2" type="vector3" value="1.0, 1.0, 1.0" />
    </dotproduct>
    <divide name="blend_weights" type="vector3">
      <input name="in1" type="vector3" nodename="sharpened" />
      <input name="in2" type="float" nodename="sharpened_sum" />
    </divide>
    <separate3 name="weights" type="multioutput">
      <input name="in" type="vector3" nodename="blend_weights" />
    </separate3>
"#;
    s += &weight("x", "outx");
    s += &weight("y", "outy");
    s += &weight("z", "outz");
    s += &format!(
        r#"    <add name="sum_xy" type="{t}">
      <input name="in1" type="{t}" nodename="weighted_x" />
      <input name="in2" type="{t}" nodename="weighted_y" />
    </add>
    <add name="sum" type="{t}">
      <input name="in1" type="{t}" nodename="sum_xy" />
      <input name="in2" type="{t}" nodename="weighted_z" />
    </add>
    <output name="out" type="{t}" nodename="sum" />
  </nodegraph>
"#
    );
    s
}

const LATLONG: &str = r#"  <nodegraph name="NG_latlongimage" nodedef="ND_latlongimage">
    <separate3 name="dir" type="multioutput">
      <input name="in" type="vector3" interfacename="viewdir" />
    </separate3>
    <atan2 name="azimuth" type="float">
      <input name="iny" type="float" nodename="dir" output="outx" />
      <input name="inx" type="float" nodename="dir" output="outz" />
    </atan2>
    <multiply name="azimuth_turns" type="float">
      <input name="in1" type="float" nodename="azimuth" />
      <input name="in2" type="float" value="-0.15915494" />
    </multiply>
    <add name="longitude" type="float">
      <input name="in1" type="float" nodename="azimuth_turns" />
      <input name="in2" type="float" value="0.5" />
    </add>
    <multiply name="rotation_turns" type="float">
      <input name="in1" type="float" interfacename="rotation" />
      <input name="in2" type="float" value="0.00277778" />
    </multiply>
    <add name="rotated_longitude" type="float">
      <input name="in1" type="float" nodename="rotation_turns" />
      <input name="in2" type="float" nodename="longitude" />
    </add>
    <asin name="elevation" type="float">
      <input name="in" type="float" nodename="dir" output="outy" />
    </asin>
    <multiply name="elevation_halfturns" type="float">
      <input name="in1" type="float" nodename="elevation" />
      <input name="in2" type="float" value="0.31830989" />
    </multiply>
    <add name="latitude" type="float">
      <input name="in1" type="float" nodename="elevation_halfturns" />
      <input name="in2" type="float" value="0.5" />
    </add>
    <combine2 name="uv" type="vector2">
      <input name="in1" type="float" nodename="rotated_longitude" />
      <input name="in2" type="float" nodename="latitude" />
    </combine2>
    <image name="image" type="color3">
      <input name="file" type="filename" interfacename="file" />
      <input name="default" type="color3" interfacename="default" />
      <input name="texcoord" type="vector2" nodename="uv" />
      <input name="uaddressmode" type="string" value="periodic" />
      <input name="vaddressmode" type="string" value="mirror" />
      <input name="filtertype" type="string" value="linear" />
    </image>
    <output name="out" type="color3" nodename="image" />
  </nodegraph>
"#;

/// The document of the built-in texture graphs.
pub(crate) fn document_text() -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    for t in TYPES {
        s += &tiledimage(t);
        s += &triplanar(t);
    }
    s += LATLONG;
    s += "</materialx>\n";
    s
}
