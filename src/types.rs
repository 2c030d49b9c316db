//! MaterialX data types and values, with value-string parsing as tolerant as MaterialX's own.

use std::fmt;

/// A MaterialX data type (the `type` attribute).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Type {
    /// `boolean`
    Boolean,
    /// `integer` (32-bit)
    Integer,
    /// `float` (32-bit)
    Float,
    /// `color3`
    Color3,
    /// `color4`
    Color4,
    /// `vector2`
    Vector2,
    /// `vector3`
    Vector3,
    /// `vector4`
    Vector4,
    /// `matrix33` (row-major)
    Matrix33,
    /// `matrix44` (row-major)
    Matrix44,
    /// `string`
    String,
    /// `filename`
    Filename,
    /// `geomname`
    Geomname,
    /// `surfaceshader`
    SurfaceShader,
    /// `displacementshader`
    DisplacementShader,
    /// `volumeshader`
    VolumeShader,
    /// `lightshader`
    LightShader,
    /// `material`
    Material,
    /// `none`
    None,
    /// `integerarray`
    IntegerArray,
    /// `floatarray`
    FloatArray,
    /// `color3array`
    Color3Array,
    /// `color4array`
    Color4Array,
    /// `vector2array`
    Vector2Array,
    /// `vector3array`
    Vector3Array,
    /// `vector4array`
    Vector4Array,
    /// `stringarray`
    StringArray,
    /// `geomnamearray`
    GeomnameArray,
    /// `multioutput`: the type of a node with more than one output.
    Multioutput,
    /// Any other name: a document typedef (for example a struct), kept so that the stage that
    /// meets it can report it.
    Custom(String),
}

const NAMES: &[(&str, Type)] = &[
    ("boolean", Type::Boolean),
    ("integer", Type::Integer),
    ("float", Type::Float),
    ("color3", Type::Color3),
    ("color4", Type::Color4),
    ("vector2", Type::Vector2),
    ("vector3", Type::Vector3),
    ("vector4", Type::Vector4),
    ("matrix33", Type::Matrix33),
    ("matrix44", Type::Matrix44),
    ("string", Type::String),
    ("filename", Type::Filename),
    ("geomname", Type::Geomname),
    ("surfaceshader", Type::SurfaceShader),
    ("displacementshader", Type::DisplacementShader),
    ("volumeshader", Type::VolumeShader),
    ("lightshader", Type::LightShader),
    ("material", Type::Material),
    ("none", Type::None),
    ("integerarray", Type::IntegerArray),
    ("floatarray", Type::FloatArray),
    ("color3array", Type::Color3Array),
    ("color4array", Type::Color4Array),
    ("vector2array", Type::Vector2Array),
    ("vector3array", Type::Vector3Array),
    ("vector4array", Type::Vector4Array),
    ("stringarray", Type::StringArray),
    ("geomnamearray", Type::GeomnameArray),
    ("multioutput", Type::Multioutput),
];

impl Type {
    /// The type for a `type` attribute; unknown names become [`Type::Custom`].
    pub fn from_name(name: &str) -> Type {
        NAMES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, t)| t.clone())
            .unwrap_or_else(|| Type::Custom(name.to_string()))
    }

    /// The MaterialX name of the type.
    pub fn name(&self) -> &str {
        match self {
            Type::Custom(s) => s,
            t => NAMES.iter().find(|(_, x)| x == t).map(|(n, _)| *n).unwrap(),
        }
    }

    /// Number of f32 lanes for float-based types (float 1, color3 3, matrix44 16, ...);
    /// `None` for other types.
    pub fn lanes(&self) -> Option<usize> {
        Some(match self {
            Type::Float => 1,
            Type::Vector2 => 2,
            Type::Color3 | Type::Vector3 => 3,
            Type::Color4 | Type::Vector4 => 4,
            Type::Matrix33 => 9,
            Type::Matrix44 => 16,
            _ => return None,
        })
    }

    /// True for the shader and material types (`surfaceshader`, ..., `material`).
    pub fn is_shader(&self) -> bool {
        matches!(
            self,
            Type::SurfaceShader
                | Type::DisplacementShader
                | Type::VolumeShader
                | Type::LightShader
                | Type::Material
        )
    }

    /// True for the array types.
    pub fn is_array(&self) -> bool {
        matches!(
            self,
            Type::IntegerArray
                | Type::FloatArray
                | Type::Color3Array
                | Type::Color4Array
                | Type::Vector2Array
                | Type::Vector3Array
                | Type::Vector4Array
                | Type::StringArray
                | Type::GeomnameArray
        )
    }

    /// True for string-like types (string, filename, geomname).
    pub fn is_string(&self) -> bool {
        matches!(self, Type::String | Type::Filename | Type::Geomname)
    }
}

impl fmt::Display for Type {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A typed MaterialX value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// `boolean`
    Boolean(bool),
    /// `integer`
    Integer(i32),
    /// A float-based type: `float`, `color3/4`, `vector2/3/4`, `matrix33/44`, with its lanes
    /// (matrices row-major).
    Floats(Type, Vec<f32>),
    /// `string`, `filename` or `geomname`.
    Str(Type, String),
    /// `integerarray`
    IntegerArray(Vec<i32>),
    /// `floatarray`, `color3array`, ... : the element type and the flattened lanes.
    FloatArray(Type, Vec<f32>),
    /// `stringarray` or `geomnamearray`
    StringArray(Type, Vec<String>),
}

/// Why a value string did not parse.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ValueError {
    /// A component is not a number (or not `true`/`false`).
    #[error("'{text}' is not a valid {ty} value: component '{component}' is not {what}")]
    BadComponent {
        /// The whole value text.
        text: String,
        /// The type it was parsed as.
        ty: Type,
        /// The offending component.
        component: String,
        /// What was expected ("a number", "an integer", "a boolean").
        what: &'static str,
    },
    /// The number of components is wrong.
    #[error("'{text}' is not a valid {ty} value: expected {expected} components, found {found}")]
    Count {
        /// The whole value text.
        text: String,
        /// The type it was parsed as.
        ty: Type,
        /// Components the type has.
        expected: usize,
        /// Components found.
        found: usize,
    },
    /// The type has no value syntax (shaders, custom types).
    #[error("values of type {0} cannot be written as text")]
    NoSyntax(Type),
}

/// MaterialX splits value strings on any of ", " (`ARRAY_VALID_SEPARATORS`) and drops empty
/// pieces, so "1,2", "1, 2" and "1 2" are the same vector2.
fn split_components(text: &str) -> Vec<&str> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .collect()
}

/// Parse one float as MaterialX does (C++ stream extraction: leading number, `inf`/`nan` too).
fn parse_f32(s: &str) -> Option<f32> {
    let t = s.trim();
    if t.is_empty() {
        return None;
    }
    if let Ok(v) = t.parse::<f32>() {
        return Some(v);
    }
    // Rust rejects a leading '+' followed by '.', and forms like "1." are accepted; handle "+.5".
    if let Some(rest) = t.strip_prefix('+') {
        return rest.parse::<f32>().ok();
    }
    None
}

fn parse_i32(s: &str) -> Option<i32> {
    let t = s.trim();
    t.parse::<i32>()
        .ok()
        .or_else(|| t.strip_prefix('+').and_then(|r| r.parse().ok()))
}

fn parse_bool(s: &str) -> Option<bool> {
    match s.trim() {
        "true" => Some(true),
        "false" => Some(false),
        _ => None,
    }
}

impl Value {
    /// Parse a value string of type `ty` (components separated by commas, spaces around them
    /// allowed). An empty string parses as an empty array for array types and as an empty
    /// string for string types; for the other types the caller treats it as "no value".
    pub fn parse(ty: &Type, text: &str) -> Result<Value, ValueError> {
        let bad = |component: &str, what: &'static str| ValueError::BadComponent {
            text: text.to_string(),
            ty: ty.clone(),
            component: component.to_string(),
            what,
        };
        match ty {
            Type::Boolean => parse_bool(text)
                .map(Value::Boolean)
                .ok_or_else(|| bad(text.trim(), "a boolean")),
            Type::Integer => parse_i32(text)
                .map(Value::Integer)
                .ok_or_else(|| bad(text.trim(), "an integer")),
            Type::String | Type::Filename | Type::Geomname => {
                Ok(Value::Str(ty.clone(), text.to_string()))
            }
            Type::IntegerArray => {
                if text.trim().is_empty() {
                    return Ok(Value::IntegerArray(vec![]));
                }
                let mut out = vec![];
                for c in split_components(text) {
                    out.push(parse_i32(c).ok_or_else(|| bad(c, "an integer"))?);
                }
                Ok(Value::IntegerArray(out))
            }
            Type::StringArray | Type::GeomnameArray => Ok(Value::StringArray(
                ty.clone(),
                text.split(',')
                    .map(|s| s.trim())
                    .filter(|s| !s.is_empty())
                    .map(String::from)
                    .collect(),
            )),
            Type::FloatArray
            | Type::Color3Array
            | Type::Color4Array
            | Type::Vector2Array
            | Type::Vector3Array
            | Type::Vector4Array => {
                let elem = array_element(ty).unwrap();
                let n = elem.lanes().unwrap();
                let mut out = vec![];
                if !text.trim().is_empty() {
                    for c in split_components(text) {
                        out.push(parse_f32(c).ok_or_else(|| bad(c, "a number"))?);
                    }
                }
                if out.len() % n != 0 {
                    return Err(ValueError::Count {
                        text: text.to_string(),
                        ty: ty.clone(),
                        expected: out.len().div_ceil(n) * n,
                        found: out.len(),
                    });
                }
                Ok(Value::FloatArray(elem, out))
            }
            _ => {
                let Some(n) = ty.lanes() else {
                    return Err(ValueError::NoSyntax(ty.clone()));
                };
                let comps = split_components(text);
                if comps.len() != n {
                    return Err(ValueError::Count {
                        text: text.to_string(),
                        ty: ty.clone(),
                        expected: n,
                        found: comps.len(),
                    });
                }
                let mut out = Vec::with_capacity(n);
                for c in comps {
                    out.push(parse_f32(c).ok_or_else(|| bad(c, "a number"))?);
                }
                Ok(Value::Floats(ty.clone(), out))
            }
        }
    }

    /// The type of the value.
    pub fn ty(&self) -> Type {
        match self {
            Value::Boolean(_) => Type::Boolean,
            Value::Integer(_) => Type::Integer,
            Value::Floats(t, _) | Value::Str(t, _) | Value::StringArray(t, _) => t.clone(),
            Value::IntegerArray(_) => Type::IntegerArray,
            Value::FloatArray(t, _) => array_of(t).unwrap_or(Type::FloatArray),
        }
    }

    /// The f32 lanes of a float-based value.
    pub fn floats(&self) -> Option<&[f32]> {
        match self {
            Value::Floats(_, v) => Some(v),
            _ => None,
        }
    }

    /// A float-based value from lanes.
    pub fn from_floats(ty: Type, lanes: &[f32]) -> Value {
        debug_assert_eq!(ty.lanes(), Some(lanes.len()));
        Value::Floats(ty, lanes.to_vec())
    }

    /// The zero value of a type (MaterialX's default when an input has no value):
    /// `None` for shader and custom types.
    pub fn zero(ty: &Type) -> Option<Value> {
        Some(match ty {
            Type::Boolean => Value::Boolean(false),
            Type::Integer => Value::Integer(0),
            t if t.lanes().is_some() => Value::Floats(t.clone(), vec![0.0; t.lanes().unwrap()]),
            t if t.is_string() => Value::Str(t.clone(), String::new()),
            Type::IntegerArray => Value::IntegerArray(vec![]),
            t if t.is_array() => match array_element(t) {
                Some(e) => Value::FloatArray(e, vec![]),
                None => Value::StringArray(t.clone(), vec![]),
            },
            _ => return None,
        })
    }
}

/// The element type of a float-based array type.
pub fn array_element(ty: &Type) -> Option<Type> {
    Some(match ty {
        Type::FloatArray => Type::Float,
        Type::Color3Array => Type::Color3,
        Type::Color4Array => Type::Color4,
        Type::Vector2Array => Type::Vector2,
        Type::Vector3Array => Type::Vector3,
        Type::Vector4Array => Type::Vector4,
        _ => return None,
    })
}

fn array_of(elem: &Type) -> Option<Type> {
    Some(match elem {
        Type::Float => Type::FloatArray,
        Type::Color3 => Type::Color3Array,
        Type::Color4 => Type::Color4Array,
        Type::Vector2 => Type::Vector2Array,
        Type::Vector3 => Type::Vector3Array,
        Type::Vector4 => Type::Vector4Array,
        _ => return None,
    })
}

/// Format an f32 the shortest way that reads back to the same bits (MaterialX style: `1`, `0.5`).
pub fn fmt_f32(v: f32) -> String {
    if v.is_nan() {
        return "nan".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let s = format!("{v}");
    // `{}` of f32 is shortest-roundtrip but never uses exponents; keep it unless absurdly long.
    if s.len() > 16 {
        format!("{v:e}")
    } else {
        s
    }
}

impl fmt::Display for Value {
    /// The MaterialX value string (`0.5, 0.5, 1`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Boolean(b) => write!(f, "{b}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Floats(_, v) | Value::FloatArray(_, v) => {
                let parts: Vec<String> = v.iter().map(|x| fmt_f32(*x)).collect();
                f.write_str(&parts.join(", "))
            }
            Value::Str(_, s) => f.write_str(s),
            Value::IntegerArray(v) => {
                let parts: Vec<String> = v.iter().map(|x| x.to_string()).collect();
                f.write_str(&parts.join(", "))
            }
            Value::StringArray(_, v) => f.write_str(&v.join(", ")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_with_spaces() {
        assert_eq!(
            Value::parse(&Type::Color3, " 0.5 ,1,  2 ").unwrap(),
            Value::Floats(Type::Color3, vec![0.5, 1.0, 2.0])
        );
        assert_eq!(
            Value::parse(&Type::Integer, " 3 ").unwrap(),
            Value::Integer(3)
        );
        assert_eq!(
            Value::parse(&Type::Boolean, "true").unwrap(),
            Value::Boolean(true)
        );
    }

    #[test]
    fn rejects_bad_values() {
        assert!(matches!(
            Value::parse(&Type::Color3, "1, 2"),
            Err(ValueError::Count {
                expected: 3,
                found: 2,
                ..
            })
        ));
        assert!(Value::parse(&Type::Float, "abc").is_err());
        assert!(Value::parse(&Type::Boolean, "yes").is_err());
        assert!(Value::parse(&Type::Integer, "1.5").is_err());
        assert_eq!(
            Value::parse(&Type::Vector2, "0.5 0.5").unwrap(),
            Value::Floats(Type::Vector2, vec![0.5, 0.5])
        );
    }

    #[test]
    fn type_names_round_trip() {
        for (n, t) in NAMES {
            assert_eq!(Type::from_name(n), *t);
            assert_eq!(t.name(), *n);
        }
        assert_eq!(Type::from_name("mystruct"), Type::Custom("mystruct".into()));
    }

    #[test]
    fn display_round_trips() {
        let v = Value::parse(&Type::Vector3, "0.1, -2, 1e-7").unwrap();
        assert_eq!(Value::parse(&Type::Vector3, &v.to_string()).unwrap(), v);
    }
}
