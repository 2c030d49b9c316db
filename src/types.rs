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

/// Where a component of a value string had characters after its number, which MaterialX
/// ignores (its `std::istringstream >> T` stops at the first character that does not fit):
/// `0.5.0` is read as 0.5, the integer `1.5` as 1. The value is accepted; the IR builder
/// reports each such value once as a warning at its element.
#[derive(Clone, Debug, PartialEq)]
pub struct Ignored {
    /// The component as written (`0.5.0`).
    pub component: String,
    /// The characters ignored after the number (`.0`).
    pub rest: String,
}

impl Ignored {
    /// The warning's message for value `text` of type `ty` whose components `ignored` had
    /// trailing characters.
    pub fn message(ty: &Type, text: &str, ignored: &[Ignored]) -> String {
        let parts: Vec<String> = ignored.iter().map(|i| i.to_string()).collect();
        format!("{ty} value '{text}': {}", parts.join("; "))
    }
}

impl fmt::Display for Ignored {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "component '{}' is read as {} (MaterialX ignores the trailing '{}')",
            self.component,
            &self.component[..self.component.len() - self.rest.len()].trim_start(),
            self.rest
        )
    }
}

/// The separators of vector, color and matrix values (`ARRAY_VALID_SEPARATORS`): a comma
/// or a space, runs of them collapsing (empty pieces are dropped). A tab is not one (the
/// XML loader turns raw tabs and line breaks in attributes into spaces, as XML says).
fn split_components(text: &str) -> Vec<&str> {
    text.split([',', ' ']).filter(|s| !s.is_empty()).collect()
}

/// The elements of an array value: the pieces between commas, empty pieces dropped, each
/// trimmed of spaces (MaterialX's array reading).
fn split_array(text: &str) -> Vec<&str> {
    text.split(',')
        .filter(|s| !s.is_empty())
        .map(|s| s.trim_matches(' '))
        .collect()
}

/// `isspace` in the C locale: what `>>` skips before a number.
fn skip_c_space(s: &str) -> &str {
    s.trim_start_matches([' ', '\t', '\n', '\u{b}', '\u{c}', '\r'])
}

/// The longest prefix of `s` that libstdc++'s `num_get` collects for a float (after the
/// leading white space): a sign, digits, a point, digits, and an exponent (`e`, a sign,
/// digits) once a mantissa digit has been seen. Whether it is a number is for the caller.
fn float_prefix(s: &str) -> &str {
    let b = s.as_bytes();
    let mut i = 0;
    if matches!(b.first(), Some(b'+' | b'-')) {
        i += 1;
    }
    let mut digits = 0;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
        digits += 1;
    }
    if b.get(i) == Some(&b'.') {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
            digits += 1;
        }
    }
    if digits > 0 && matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
    }
    &s[..i]
}

/// Why one component did not read.
enum Bad {
    /// Not a number (nothing, or an incomplete number, before the first character that
    /// does not fit).
    NotNumber,
    /// A number outside the type's range.
    Range,
}

/// One component read as MaterialX reads it: the number and the ignored rest.
type Read<'a, T> = std::result::Result<(T, &'a str), Bad>;

/// A float as `std::istringstream >> float` (libstdc++) reads it: leading white space is
/// skipped, the longest number-shaped prefix is read (correctly rounded) and the rest is
/// ignored; no digits, an exponent without digits, `inf`/`nan` text and overflow fail;
/// underflow gives a subnormal or a signed zero. With `nonfinite`, `inf`, `infinity` and
/// `nan` (any case, signed) read as themselves (see [`Syntax::nonfinite`]).
fn read_f32(s: &str, nonfinite: bool) -> Read<'_, f32> {
    let t = skip_c_space(s);
    if nonfinite {
        let (neg, word) = match t.strip_prefix('-') {
            Some(r) => (true, r),
            None => (false, t.strip_prefix('+').unwrap_or(t)),
        };
        for (w, v) in [
            ("infinity", f32::INFINITY),
            ("inf", f32::INFINITY),
            ("nan", f32::NAN),
        ] {
            if word
                .get(..w.len())
                .is_some_and(|p| p.eq_ignore_ascii_case(w))
            {
                return Ok((if neg { -v } else { v }, &word[w.len()..]));
            }
        }
    }
    let num = float_prefix(t);
    let rest = &t[num.len()..];
    let unsigned = num.strip_prefix(['+', '-']).unwrap_or(num);
    let exponent_ok = match unsigned.find(['e', 'E']) {
        Some(k) => unsigned[k + 1..]
            .trim_start_matches(['+', '-'])
            .starts_with(|c: char| c.is_ascii_digit()),
        None => true,
    };
    let mantissa = unsigned.split(['e', 'E']).next().unwrap_or("");
    if !mantissa.bytes().any(|c| c.is_ascii_digit()) || !exponent_ok {
        return Err(Bad::NotNumber);
    }
    // Rust reads exactly this grammar but for a leading '+' before a point.
    let v: f32 = num
        .strip_prefix('+')
        .unwrap_or(num)
        .parse()
        .map_err(|_| Bad::NotNumber)?;
    if v.is_infinite() {
        return Err(Bad::Range);
    }
    Ok((v, rest))
}

/// An integer as `std::istringstream >> int` reads it: leading white space, a sign and
/// decimal digits; it stops at the first other character; outside i32 it fails.
fn read_i32(s: &str) -> Read<'_, i32> {
    let t = skip_c_space(s);
    let b = t.as_bytes();
    let sign = usize::from(matches!(b.first(), Some(b'+' | b'-')));
    let digits = b[sign..].iter().take_while(|c| c.is_ascii_digit()).count();
    if digits == 0 {
        return Err(Bad::NotNumber);
    }
    let num = &t[..sign + digits];
    let v = num
        .strip_prefix('+')
        .unwrap_or(num)
        .parse::<i32>()
        .map_err(|_| Bad::Range)?;
    Ok((v, &t[sign + digits..]))
}

/// What value strings may hold beyond MaterialX's syntax.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Syntax {
    /// Float components may be `inf`, `-inf` or `nan` (any case; `infinity` too). An mxjit
    /// extension for tests and tools that write non-finite values into documents:
    /// MaterialX rejects such values, and so does mxjit by default.
    pub nonfinite: bool,
}

impl Value {
    /// Parses a value string of type `ty` as MaterialX 1.39 reads it (`Value::
    /// createValueFromStrings`), dropping what [`Value::parse_noting`] reports.
    pub fn parse(ty: &Type, text: &str) -> Result<Value, ValueError> {
        Value::parse_noting(ty, text, Syntax::default()).map(|(v, _)| v)
    }

    /// Parses a value string of type `ty` as MaterialX 1.39 reads it, and returns the
    /// components whose trailing characters were ignored.
    ///
    /// - Vectors, colors and matrices split on commas and spaces (empty pieces dropped)
    ///   and need exactly their number of components; arrays split on commas only, each
    ///   piece trimmed of spaces; a scalar is not split (a float `1, 2` reads as 1).
    /// - Each number is read as C++ stream extraction reads it: white space before it is
    ///   skipped, the leading number is taken and anything after it is ignored (reported in
    ///   [`Ignored`] unless it is white space): `0.5.0` is 0.5, the integer `1.5` is 1,
    ///   `0x10` is 0.
    /// - Rejected, as MaterialX rejects them: no number (`abc`, `.`, `1e`, the empty
    ///   string for scalars and vectors), `inf` and `nan` in any spelling, floats that
    ///   overflow (`1e39`), integers outside i32, booleans other than exactly `true` and
    ///   `false`, and a wrong number of components. Tiny floats become subnormals or
    ///   signed zeros.
    /// - Strings are taken verbatim; the empty string is an empty array for array types.
    ///
    /// `color3array`, `vector2array` and the other vector arrays, which MaterialX 1.39 keeps
    /// as plain strings, are read as their lanes split like a vector's. `syntax` admits the
    /// extensions of [`Syntax`].
    pub fn parse_noting(
        ty: &Type,
        text: &str,
        syntax: Syntax,
    ) -> Result<(Value, Vec<Ignored>), ValueError> {
        let read_f32 = |c| read_f32(c, syntax.nonfinite);
        let bad = |component: &str, why: Bad, what: &'static str| ValueError::BadComponent {
            text: text.to_string(),
            ty: ty.clone(),
            component: component.to_string(),
            what: match why {
                Bad::NotNumber => what,
                Bad::Range => match what {
                    "an integer" => "an integer in the 32-bit range",
                    _ => "a number in the float range",
                },
            },
        };
        let mut ignored = vec![];
        // White space after a number changes nothing and is not reported.
        let mut note = |component: &str, rest: &str| {
            if !rest.trim().is_empty() {
                ignored.push(Ignored {
                    component: component.to_string(),
                    rest: rest.to_string(),
                });
            }
        };
        let value = match ty {
            Type::Boolean => match text {
                "true" => Value::Boolean(true),
                "false" => Value::Boolean(false),
                _ => return Err(bad(text, Bad::NotNumber, "true or false")),
            },
            Type::Integer => {
                let (v, rest) = read_i32(text).map_err(|b| bad(text, b, "an integer"))?;
                note(text, rest);
                Value::Integer(v)
            }
            Type::Float => {
                let (v, rest) = read_f32(text).map_err(|b| bad(text, b, "a number"))?;
                note(text, rest);
                Value::Floats(Type::Float, vec![v])
            }
            Type::String | Type::Filename | Type::Geomname => Value::Str(ty.clone(), text.into()),
            Type::IntegerArray => {
                let mut out = vec![];
                for c in split_array(text) {
                    let (v, rest) = read_i32(c).map_err(|b| bad(c, b, "an integer"))?;
                    note(c, rest);
                    out.push(v);
                }
                Value::IntegerArray(out)
            }
            Type::FloatArray => {
                let mut out = vec![];
                for c in split_array(text) {
                    let (v, rest) = read_f32(c).map_err(|b| bad(c, b, "a number"))?;
                    note(c, rest);
                    out.push(v);
                }
                Value::FloatArray(Type::Float, out)
            }
            Type::StringArray | Type::GeomnameArray => Value::StringArray(
                ty.clone(),
                split_array(text).into_iter().map(String::from).collect(),
            ),
            Type::Color3Array
            | Type::Color4Array
            | Type::Vector2Array
            | Type::Vector3Array
            | Type::Vector4Array => {
                let elem = array_element(ty).unwrap_or(Type::Float);
                let n = elem.lanes().unwrap_or(1);
                let mut out = vec![];
                for c in split_components(text) {
                    let (v, rest) = read_f32(c).map_err(|b| bad(c, b, "a number"))?;
                    note(c, rest);
                    out.push(v);
                }
                if out.len() % n != 0 {
                    return Err(ValueError::Count {
                        text: text.to_string(),
                        ty: ty.clone(),
                        expected: out.len().div_ceil(n) * n,
                        found: out.len(),
                    });
                }
                Value::FloatArray(elem, out)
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
                    let (v, rest) = read_f32(c).map_err(|b| bad(c, b, "a number"))?;
                    note(c, rest);
                    out.push(v);
                }
                Value::Floats(ty.clone(), out)
            }
        };
        Ok((value, ignored))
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
        // MaterialX reads the leading number; parse_noting reports the rest.
        assert_eq!(
            Value::parse(&Type::Integer, "1.5").unwrap(),
            Value::Integer(1)
        );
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
