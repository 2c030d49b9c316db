//! The project's own definitions of the MaterialX 1.39 standard library: its nodedefs (their
//! interfaces: ports, types, defaults and UI metadata), geompropdefs and units.
//!
//! The nodedefs are not listed one by one. Each node family is declared once in
//! `stdlib/families.rs` as the list of its type variants and a function from a variant to
//! its ports; this module provides the small vocabulary those tables are written in:
//!
//! * type shorthands (`F`, `C3`, `V2`, `M4`, ...) and variant lists (`each`, `fa`,
//!   `tagged`, `from`); a variant has a main type `t` (usually the output type) and a
//!   second type `u` (the float of an `FA` variant, the input type of a conversion, ...);
//! * default specs (`D`) that become a `Value` of the port's own type (zero, one, identity,
//!   a splat, an axis, ...);
//! * port builders (`inp`, `out`, `pass`, `geom`) and the `Tweak` modifiers for the
//!   interface attributes (`uniform`, `enum`, units) and the UI metadata.
//!
//! The `doc` strings live in a separate text table (`stdlib/docs.rs`), applied after
//! expansion.
//!
//! The definitions are expanded in library order (the order of the MaterialX `stdlib_defs`
//! document), which matters because nodedef resolution picks the first match.

mod docs;
mod families;
pub(crate) mod graphs;

use crate::library::nodedef::{DefOrigin, NodeDef, PortDef};
use crate::types::{Type, Value};

/// The project's stdlib nodedefs, in library order (the reference's document order).
pub fn nodedefs() -> Vec<NodeDef> {
    let mut lib = Lib::default();
    families::define(&mut lib);
    docs::apply(&mut lib.defs);
    lib.defs
}

/// A stdlib `<geompropdef>`: a named geometric property that inputs can default to
/// (`defaultgeomprop="UV0"`).
#[derive(Clone, Debug, PartialEq)]
pub struct GeomPropDef {
    /// `Pobject`, `UV0`, ...
    pub name: String,
    /// The property's type (`vector3`, `vector2`).
    pub ty: Type,
    /// The geometric property: `position`, `normal`, `tangent`, `bitangent`, `texcoord`.
    pub geomprop: String,
    /// The space (`object`, `world`), if any.
    pub space: Option<String>,
    /// The property index (texture coordinate set, tangent set), if any.
    pub index: Option<u32>,
}

/// The stdlib geompropdefs: P, N, T, B in object then world space, then `UV0`.
pub fn geompropdefs() -> Vec<GeomPropDef> {
    let mut out = vec![];
    for space in ["object", "world"] {
        for (letter, geomprop, index) in [
            ("P", "position", None),
            ("N", "normal", None),
            ("T", "tangent", Some(0)),
            ("B", "bitangent", Some(0)),
        ] {
            out.push(GeomPropDef {
                name: format!("{letter}{space}"),
                ty: Type::Vector3,
                geomprop: geomprop.to_string(),
                space: Some(space.to_string()),
                index,
            });
        }
    }
    out.push(GeomPropDef {
        name: "UV0".to_string(),
        ty: Type::Vector2,
        geomprop: "texcoord".to_string(),
        space: None,
        index: Some(0),
    });
    out
}

/// Distance (in meters) and angle (in degrees) unit scales: (unittype, unit name, scale).
pub fn units() -> &'static [(&'static str, &'static str, f64)] {
    &[
        ("distance", "nanometer", 1e-9),
        ("distance", "micron", 1e-6),
        ("distance", "millimeter", 0.001),
        ("distance", "centimeter", 0.01),
        ("distance", "inch", 0.0254),
        ("distance", "foot", 0.3048),
        ("distance", "yard", 0.9144),
        ("distance", "meter", 1.0),
        ("distance", "kilometer", 1000.0),
        ("distance", "mile", 1609.344),
        ("angle", "degree", 1.0),
        ("angle", "radian", 57.295779513),
    ]
}

// ------------------------------------------------------------------------------------------
// The vocabulary of the tables
// ------------------------------------------------------------------------------------------

const B: Type = Type::Boolean;
const I: Type = Type::Integer;
const F: Type = Type::Float;
const C3: Type = Type::Color3;
const C4: Type = Type::Color4;
const V2: Type = Type::Vector2;
const V3: Type = Type::Vector3;
const V4: Type = Type::Vector4;
const M3: Type = Type::Matrix33;
const M4: Type = Type::Matrix44;
const S: Type = Type::String;
const FILE: Type = Type::Filename;
const SURF: Type = Type::SurfaceShader;
const DISP: Type = Type::DisplacementShader;
const VOL: Type = Type::VolumeShader;
const LIGHT: Type = Type::LightShader;
const MAT: Type = Type::Material;

/// float, the colors and the vectors: the most common variant set.
const FCV: [Type; 6] = [F, C3, C4, V2, V3, V4];
/// The colors and the vectors: the types that also get `FA` (float operand) variants.
const CV: [Type; 5] = [C3, C4, V2, V3, V4];

/// A default as written in the tables; [`value`] turns it into a value of the port's type.
#[derive(Clone, Copy, Debug)]
enum D {
    /// No default at all.
    No,
    /// The type's zero: 0 in every lane, `false`, `0`, `""`; nothing for shaders.
    Zero,
    /// Zero, except the identity for matrices (a constant, the start of a sum, a pass-through).
    Base,
    /// 1 in every lane (integer 1); the identity for matrices.
    One,
    /// This number in every lane (or as the integer).
    Splat(f32),
    /// The unit vector along this lane.
    Axis(usize),
    /// These lanes.
    L(&'static [f32]),
    /// A boolean.
    Bool(bool),
    /// An integer.
    Int(i32),
    /// A string.
    Str(&'static str),
}

fn is_matrix(ty: &Type) -> bool {
    matches!(ty, Type::Matrix33 | Type::Matrix44)
}

/// Number of components a channel operation sees: lanes, or rows for a matrix.
fn dim(ty: &Type) -> usize {
    match ty {
        Type::Matrix33 => 3,
        Type::Matrix44 => 4,
        t => t.lanes().unwrap_or(1),
    }
}

/// The vector type with the lanes of a color (noise amplitudes are vectors).
fn as_vector(ty: &Type) -> Type {
    match ty {
        Type::Color3 => V3,
        Type::Color4 => V4,
        t => t.clone(),
    }
}

fn floats(ty: &Type, f: impl Fn(usize) -> f32) -> Value {
    let n = ty
        .lanes()
        .unwrap_or_else(|| panic!("{ty} is not float-based"));
    Value::Floats(ty.clone(), (0..n).map(f).collect())
}

fn identity(ty: &Type) -> Value {
    let n = dim(ty);
    floats(ty, |i| if i / n == i % n { 1.0 } else { 0.0 })
}

/// The value of default `d` for a port of type `ty`.
fn value(ty: &Type, d: D) -> Option<Value> {
    let splat = |x: f32| match ty {
        Type::Integer => Value::Integer(x as i32),
        Type::Boolean => Value::Boolean(x != 0.0),
        _ => floats(ty, |_| x),
    };
    Some(match d {
        D::No => return None,
        D::Zero => return Value::zero(ty),
        D::Base | D::One if is_matrix(ty) => identity(ty),
        D::Base => return Value::zero(ty),
        D::One => splat(1.0),
        D::Splat(x) => splat(x),
        D::Axis(k) => floats(ty, |i| if i == k { 1.0 } else { 0.0 }),
        D::L(lanes) => {
            assert_eq!(ty.lanes(), Some(lanes.len()), "{lanes:?} for a {ty}");
            Value::Floats(ty.clone(), lanes.to_vec())
        }
        D::Bool(b) => Value::Boolean(b),
        D::Int(i) => Value::Integer(i),
        D::Str(s) => Value::Str(ty.clone(), s.to_string()),
    })
}

/// The text of a splat of `x` for type `ty` (for UI ranges).
fn splat_text(ty: &Type, x: f32) -> String {
    value(ty, D::Splat(x)).unwrap().to_string()
}

/// An input with a default.
fn inp(name: &str, ty: &Type, d: D) -> PortDef {
    let mut p = PortDef::new(name, ty.clone());
    p.value = value(ty, d);
    p
}

/// An input that defaults to a geometric property (`UV0`, `Pobject`, `Nworld`, ...).
fn geom(name: &str, ty: &Type, geomprop: &str) -> PortDef {
    let mut p = PortDef::new(name, ty.clone());
    p.defaultgeomprop = Some(geomprop.to_string());
    p
}

/// The output `out` with a default.
fn out(ty: &Type, d: D) -> PortDef {
    outp("out", ty, d)
}

/// A named output with a default.
fn outp(name: &str, ty: &Type, d: D) -> PortDef {
    inp(name, ty, d)
}

/// The output `out` that passes `input` through when the node is disabled.
fn pass(ty: &Type, input: &str) -> PortDef {
    let mut p = PortDef::new("out", ty.clone());
    p.defaultinput = Some(input.to_string());
    p
}

/// `in1`, `in2`, ... `in<n>` of one type and default.
fn numbered(n: usize, ty: &Type, d: D) -> Vec<PortDef> {
    (1..=n).map(|k| inp(&format!("in{k}"), ty, d)).collect()
}

/// Modifiers for the ports of the tables.
trait Tweak: Sized {
    /// Access to the port.
    fn port(&mut self) -> &mut PortDef;
    /// `uniform="true"`.
    fn uni(mut self) -> Self {
        self.port().uniform = true;
        self
    }
    /// `uniform="true"` when `cond`.
    fn uni_if(self, cond: bool) -> Self {
        if cond {
            self.uni()
        } else {
            self
        }
    }
    /// `enum`: the menu names.
    fn menu(mut self, names: &str) -> Self {
        self.port().enum_names = Some(names.to_string());
        self
    }
    /// `enumvalues`: what the menu names stand for.
    fn menu_values(mut self, values: &str) -> Self {
        self.port().enum_values = Some(values.to_string());
        self
    }
    /// `unittype`.
    fn unittype(mut self, unittype: &str) -> Self {
        self.port().unittype = Some(unittype.to_string());
        self
    }
    /// An angle in degrees.
    fn degrees(mut self) -> Self {
        self.port().unit = Some("degree".to_string());
        self.unittype("angle")
    }
    /// Any metadata attribute.
    fn m(mut self, key: &str, value: &str) -> Self {
        self.port().meta.push((key.to_string(), value.to_string()));
        self
    }
    /// `uiname`.
    fn ui(self, name: &str) -> Self {
        self.m("uiname", name)
    }
    /// `uimin`, `uimax`.
    fn range(self, min: &str, max: &str) -> Self {
        self.m("uimin", min).m("uimax", max)
    }
    /// `uisoftmin`, `uisoftmax`.
    fn soft(self, min: &str, max: &str) -> Self {
        self.m("uisoftmin", min).m("uisoftmax", max)
    }
    /// `uifolder`.
    fn folder(self, folder: &str) -> Self {
        self.m("uifolder", folder)
    }
}

impl Tweak for PortDef {
    fn port(&mut self) -> &mut PortDef {
        self
    }
}

/// One type variant of a family: nodedef `ND_<node><suffix>`.
#[derive(Clone, Debug)]
struct Var {
    suffix: String,
    /// The main type (the output type, or the type that names the variant).
    t: Type,
    /// The second type: `t` itself for plain variants, float for `FA`, integer for `I`, the
    /// input type of conversions and reductions.
    u: Type,
}

fn var(suffix: &str, t: &Type, u: &Type) -> Var {
    Var {
        suffix: suffix.to_string(),
        t: t.clone(),
        u: u.clone(),
    }
}

/// `_<type>` for each type, with `u == t`.
fn each(ts: &[Type]) -> Vec<Var> {
    ts.iter().map(|t| var(&format!("_{t}"), t, t)).collect()
}

/// The single unsuffixed variant of a one-off node (`ND_ramp`) with main type `t`.
fn only(t: &Type) -> Vec<Var> {
    vec![var("", t, t)]
}

/// `_<type><tag>` for each type, with second type `u`.
fn tagged(ts: &[Type], tag: &str, u: &Type) -> Vec<Var> {
    ts.iter()
        .map(|t| var(&format!("_{t}{tag}"), t, u))
        .collect()
}

/// `_<type>FA`: the variants whose second operand is a float.
fn fa(ts: &[Type]) -> Vec<Var> {
    tagged(ts, "FA", &F)
}

/// `_<input type>` for each input type `u`, all with main (output) type `t`.
fn from(us: &[Type], t: &Type) -> Vec<Var> {
    us.iter().map(|u| var(&format!("_{u}"), t, u)).collect()
}

/// A nodedef's ports: (inputs, outputs).
type Ports = (Vec<PortDef>, Vec<PortDef>);

/// The library under construction.
#[derive(Default)]
struct Lib {
    defs: Vec<NodeDef>,
}

impl Lib {
    /// One nodedef.
    fn add(&mut self, name: &str, node: &str, group: &str, ports: Ports) -> &mut NodeDef {
        self.defs.push(NodeDef {
            name: name.to_string(),
            node: node.to_string(),
            nodegroup: group.to_string(),
            version: None,
            isdefaultversion: false,
            target: None,
            inputs: ports.0,
            outputs: ports.1,
            meta: vec![],
            origin: DefOrigin::Builtin,
        });
        self.defs.last_mut().unwrap()
    }

    /// A family: one nodedef `ND_<node><suffix>` per variant, in the variants' order.
    fn fam(&mut self, node: &str, group: &str, vars: &[Var], ports: impl Fn(&Var) -> Ports) {
        for v in vars {
            self.add(&format!("ND_{node}{}", v.suffix), node, group, ports(v));
        }
    }
}
