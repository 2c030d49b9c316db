//! The project's own interfaces of the common physically based surface shaders:
//! `standard_surface` (versions 1.0.1 and 1.0.0), `open_pbr_surface`, `gltf_pbr` and
//! `UsdPreviewSurface`.
//!
//! mxjit does not implement these shading models: a node using one resolves to its nodedef
//! here and stays opaque in the IR (`Expr::Opaque`, see `Library::implementation`), so the
//! host receives the evaluated inputs. Only the interface is declared: per input its name,
//! type, default value, `defaultgeomprop`, `uniform` and `enum`/`enumvalues`; the single
//! output `out` of type `surfaceshader`; node, nodegroup and version. UI metadata (`uiname`,
//! `uimin`, `doc`, ...) is left out, and so are the nodegraph implementations.
//!
//! The nodedefs carry [`DefOrigin::Pbr`]. A document or `--library` folder that defines a
//! nodedef of the same name does not replace these (the first definition of a name wins),
//! except a document's own definitions, which MaterialX searches first.

use crate::library::nodedef::{DefOrigin, NodeDef, PortDef};
use crate::types::{Type, Value};

/// The pbr shader nodedefs, in resolution order (the default version of a node first).
pub fn nodedefs() -> Vec<NodeDef> {
    vec![
        shader(
            "ND_standard_surface_surfaceshader",
            "standard_surface",
            ("1.0.1", true),
            standard_surface_101(),
        ),
        shader(
            "ND_standard_surface_surfaceshader_100",
            "standard_surface",
            ("1.0.0", false),
            standard_surface_100(),
        ),
        shader(
            "ND_open_pbr_surface_surfaceshader",
            "open_pbr_surface",
            ("1.1.1", true),
            open_pbr_surface(),
        ),
        shader(
            "ND_gltf_pbr_surfaceshader",
            "gltf_pbr",
            ("2.0.1", true),
            gltf_pbr(),
        ),
        shader(
            "ND_UsdPreviewSurface_surfaceshader",
            "UsdPreviewSurface",
            ("2.6", true),
            usd_preview_surface(),
        ),
    ]
}

/// A `pbr` nodedef with output `out: surfaceshader`; `version` is (version, isdefaultversion).
fn shader(name: &str, node: &str, version: (&str, bool), inputs: Vec<PortDef>) -> NodeDef {
    NodeDef {
        name: name.to_string(),
        node: node.to_string(),
        nodegroup: "pbr".to_string(),
        version: Some(version.0.to_string()),
        isdefaultversion: version.1,
        target: None,
        inputs,
        outputs: vec![PortDef::new("out", Type::SurfaceShader)],
        meta: vec![],
        origin: DefOrigin::Pbr,
    }
}

// ------------------------------------------------------------------------------------------
// Port builders
// ------------------------------------------------------------------------------------------

fn port(name: &str, ty: Type, value: Option<Value>) -> PortDef {
    let mut p = PortDef::new(name, ty);
    p.value = value;
    p
}

/// A float input.
fn f(name: &str, x: f32) -> PortDef {
    port(name, Type::Float, Some(Value::Floats(Type::Float, vec![x])))
}

/// A color3 input.
fn rgb(name: &str, c: [f32; 3]) -> PortDef {
    port(
        name,
        Type::Color3,
        Some(Value::Floats(Type::Color3, c.to_vec())),
    )
}

/// A color3 input with the same value in every channel.
fn grey(name: &str, x: f32) -> PortDef {
    rgb(name, [x; 3])
}

/// A boolean input.
fn flag(name: &str, b: bool) -> PortDef {
    port(name, Type::Boolean, Some(Value::Boolean(b)))
}

/// An integer input.
fn int(name: &str, i: i32) -> PortDef {
    port(name, Type::Integer, Some(Value::Integer(i)))
}

/// A vector3 input that defaults to a geometric property (`Nworld`, `Tworld`).
fn geom(name: &str, geomprop: &str) -> PortDef {
    let mut p = PortDef::new(name, Type::Vector3);
    p.defaultgeomprop = Some(geomprop.to_string());
    p
}

/// `uniform="true"`.
fn uniform(mut p: PortDef) -> PortDef {
    p.uniform = true;
    p
}

/// `enum` and `enumvalues`, as the attribute texts.
fn menu(mut p: PortDef, names: &str, values: &str) -> PortDef {
    p.enum_names = Some(names.to_string());
    p.enum_values = Some(values.to_string());
    p
}

// ------------------------------------------------------------------------------------------
// The interfaces
// ------------------------------------------------------------------------------------------

/// Autodesk Standard Surface 1.0.0.
fn standard_surface_100() -> Vec<PortDef> {
    vec![
        // Base
        f("base", 0.8),
        grey("base_color", 1.0),
        f("diffuse_roughness", 0.0),
        f("metalness", 0.0),
        // Specular
        f("specular", 1.0),
        grey("specular_color", 1.0),
        f("specular_roughness", 0.2),
        f("specular_IOR", 1.5),
        f("specular_anisotropy", 0.0),
        f("specular_rotation", 0.0),
        // Transmission
        f("transmission", 0.0),
        grey("transmission_color", 1.0),
        f("transmission_depth", 0.0),
        grey("transmission_scatter", 0.0),
        f("transmission_scatter_anisotropy", 0.0),
        f("transmission_dispersion", 0.0),
        f("transmission_extra_roughness", 0.0),
        // Subsurface
        f("subsurface", 0.0),
        grey("subsurface_color", 1.0),
        grey("subsurface_radius", 1.0),
        f("subsurface_scale", 1.0),
        f("subsurface_anisotropy", 0.0),
        // Sheen
        f("sheen", 0.0),
        grey("sheen_color", 1.0),
        f("sheen_roughness", 0.3),
        // Coat
        f("coat", 0.0),
        grey("coat_color", 1.0),
        f("coat_roughness", 0.1),
        f("coat_anisotropy", 0.0),
        f("coat_rotation", 0.0),
        f("coat_IOR", 1.5),
        geom("coat_normal", "Nworld"),
        f("coat_affect_color", 0.0),
        f("coat_affect_roughness", 0.0),
        // Thin film
        f("thin_film_thickness", 0.0),
        f("thin_film_IOR", 1.5),
        // Emission
        f("emission", 0.0),
        grey("emission_color", 1.0),
        // Geometry
        grey("opacity", 1.0),
        flag("thin_walled", false),
        geom("normal", "Nworld"),
        geom("tangent", "Tworld"),
    ]
}

/// Standard Surface 1.0.1: the 1.0.0 interface (the reference declares it by inheritance)
/// with a full-strength base of a lighter grey.
fn standard_surface_101() -> Vec<PortDef> {
    let mut inputs = standard_surface_100();
    for p in &mut inputs {
        match p.name.as_str() {
            "base" => *p = f("base", 1.0),
            "base_color" => *p = grey("base_color", 0.8),
            _ => {}
        }
    }
    inputs
}

/// OpenPBR Surface 1.1.1.
fn open_pbr_surface() -> Vec<PortDef> {
    vec![
        // Base
        f("base_weight", 1.0),
        grey("base_color", 0.8),
        f("base_diffuse_roughness", 0.0),
        f("base_metalness", 0.0),
        // Specular
        f("specular_weight", 1.0),
        grey("specular_color", 1.0),
        f("specular_roughness", 0.3),
        f("specular_ior", 1.5),
        f("specular_roughness_anisotropy", 0.0),
        // Transmission
        f("transmission_weight", 0.0),
        grey("transmission_color", 1.0),
        f("transmission_depth", 0.0),
        grey("transmission_scatter", 0.0),
        f("transmission_scatter_anisotropy", 0.0),
        f("transmission_dispersion_scale", 0.0),
        f("transmission_dispersion_abbe_number", 20.0),
        // Subsurface
        f("subsurface_weight", 0.0),
        grey("subsurface_color", 0.8),
        f("subsurface_radius", 1.0),
        rgb("subsurface_radius_scale", [1.0, 0.5, 0.25]),
        f("subsurface_scatter_anisotropy", 0.0),
        // Fuzz
        f("fuzz_weight", 0.0),
        grey("fuzz_color", 1.0),
        f("fuzz_roughness", 0.5),
        // Coat
        f("coat_weight", 0.0),
        grey("coat_color", 1.0),
        f("coat_roughness", 0.0),
        f("coat_roughness_anisotropy", 0.0),
        f("coat_ior", 1.6),
        f("coat_darkening", 1.0),
        // Thin film
        f("thin_film_weight", 0.0),
        f("thin_film_thickness", 0.5),
        f("thin_film_ior", 1.4),
        // Emission
        f("emission_luminance", 0.0),
        grey("emission_color", 1.0),
        // Geometry
        f("geometry_opacity", 1.0),
        uniform(flag("geometry_thin_walled", false)),
        geom("geometry_normal", "Nworld"),
        geom("geometry_coat_normal", "Nworld"),
        geom("geometry_tangent", "Tworld"),
        geom("geometry_coat_tangent", "Tworld"),
    ]
}

/// glTF PBR 2.0.1 (the glTF 2.0 metallic-roughness model with its extensions).
fn gltf_pbr() -> Vec<PortDef> {
    vec![
        // Base
        grey("base_color", 1.0),
        f("metallic", 1.0),
        f("roughness", 1.0),
        geom("normal", "Nworld"),
        geom("tangent", "Tworld"),
        f("occlusion", 1.0),
        f("transmission", 0.0),
        f("specular", 1.0),
        grey("specular_color", 1.0),
        uniform(f("ior", 1.5)),
        // Alpha
        f("alpha", 1.0),
        uniform(menu(int("alpha_mode", 0), "OPAQUE, MASK, BLEND", "0, 1, 2")),
        uniform(f("alpha_cutoff", 0.5)),
        // Iridescence
        f("iridescence", 0.0),
        uniform(f("iridescence_ior", 1.3)),
        f("iridescence_thickness", 100.0),
        // Sheen
        grey("sheen_color", 0.0),
        f("sheen_roughness", 0.0),
        // Clearcoat
        f("clearcoat", 0.0),
        f("clearcoat_roughness", 0.0),
        geom("clearcoat_normal", "Nworld"),
        // Emission
        grey("emissive", 0.0),
        uniform(f("emissive_strength", 1.0)),
        // Volume: the attenuation distance has no default (infinite, no attenuation).
        f("thickness", 0.0),
        uniform(port("attenuation_distance", Type::Float, None)),
        uniform(grey("attenuation_color", 1.0)),
        // Anisotropy
        f("anisotropy_strength", 0.0),
        f("anisotropy_rotation", 0.0),
        // Dispersion
        f("dispersion", 0.0),
    ]
}

/// UsdPreviewSurface 2.6.
fn usd_preview_surface() -> Vec<PortDef> {
    vec![
        grey("diffuseColor", 0.18),
        grey("emissiveColor", 0.0),
        int("useSpecularWorkflow", 0),
        grey("specularColor", 0.0),
        f("metallic", 0.0),
        f("roughness", 0.5),
        f("clearcoat", 0.0),
        f("clearcoatRoughness", 0.01),
        f("opacity", 1.0),
        menu(int("opacityMode", 0), "transparent,presence", "0,1"),
        f("opacityThreshold", 0.0),
        f("ior", 1.5),
        // A tangent-space normal, not a geometric property.
        port(
            "normal",
            Type::Vector3,
            Some(Value::Floats(Type::Vector3, vec![0.0, 0.0, 1.0])),
        ),
        f("displacement", 0.0),
        f("occlusion", 1.0),
    ]
}
