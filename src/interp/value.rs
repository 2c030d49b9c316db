//! The interpreter's run-time values.

use mxjit_runtime::Real;

use crate::types::{Type, Value};

/// Lanes of a float-based value (at most 16: a matrix44).
pub const MAX_LANES: usize = 16;

/// A run-time value of precision `R`. Strings borrow from the graph (they are always
/// constants or parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum V<'g, R: Real> {
    /// A float-based value: `n` lanes used of `l` (float 1, vector2 2, color3 3, ...,
    /// matrix44 16; matrices row-major).
    F {
        /// Lanes used.
        n: u8,
        /// The lanes.
        l: [R; MAX_LANES],
    },
    /// An integer.
    I(i32),
    /// A boolean.
    B(bool),
    /// A string or filename.
    S(&'g str),
    /// A surface shader as the reference's GLSL closure struct: emitted color and
    /// transparency (a material is its surface shader).
    Shader {
        /// Emitted color.
        color: [R; 3],
        /// Transparency.
        transparency: [R; 3],
    },
    /// No value (an unconnected shader input, an opaque shader).
    Null,
}

impl<'g, R: Real> V<'g, R> {
    /// A float-based value from lanes.
    pub fn f(lanes: &[R]) -> Self {
        let mut l = [R::ZERO; MAX_LANES];
        l[..lanes.len()].copy_from_slice(lanes);
        V::F {
            n: lanes.len() as u8,
            l,
        }
    }

    /// A float.
    pub fn scalar(x: R) -> Self {
        Self::f(&[x])
    }

    /// `n` lanes computed by `f(lane index)`.
    pub fn from_fn(n: usize, f: impl FnMut(usize) -> R) -> Self {
        let mut l = [R::ZERO; MAX_LANES];
        l.iter_mut().take(n).enumerate().for_each({
            let mut f = f;
            move |(i, x)| *x = f(i)
        });
        V::F { n: n as u8, l }
    }

    /// The lanes (empty for non-float values).
    pub fn lanes(&self) -> &[R] {
        match self {
            V::F { n, l } => &l[..*n as usize],
            _ => &[],
        }
    }

    /// Lane `i`; a one-lane value broadcasts (FA variants); missing lanes are 0.
    pub fn lane(&self, i: usize) -> R {
        match self {
            V::F { n: 1, l } => l[0],
            V::F { n, l } if i < *n as usize => l[i],
            V::I(x) => R::from_i32(*x),
            V::B(b) => {
                if *b {
                    R::ONE
                } else {
                    R::ZERO
                }
            }
            _ => R::ZERO,
        }
    }

    /// Lane 0.
    pub fn x(&self) -> R {
        self.lane(0)
    }

    /// The integer (0 for other values).
    pub fn int(&self) -> i32 {
        match self {
            V::I(i) => *i,
            _ => 0,
        }
    }

    /// The boolean (false for other values).
    pub fn bool(&self) -> bool {
        matches!(self, V::B(true))
    }

    /// The string ("" for other values).
    pub fn str(&self) -> &'g str {
        match self {
            V::S(s) => s,
            _ => "",
        }
    }

    /// Converts a document value.
    pub fn from_value(v: &'g Value) -> Self {
        match v {
            Value::Boolean(b) => V::B(*b),
            Value::Integer(i) => V::I(*i),
            Value::Floats(_, l) => V::from_fn(l.len(), |i| R::lit(l[i] as f64)),
            Value::Str(_, s) => V::S(s),
            // Arrays have no stdlib consumer outside ramps of later issues.
            _ => V::Null,
        }
    }

    /// The value as an RGBA pixel of the bake convention (../shared/oracle/README.md): float,
    /// integer and boolean give (x, x, x, 1); vector2 (x, y, 0, 1); three lanes (x, y, z, 1);
    /// four lanes as they are; a surface shader its color with alpha 1, as the reference
    /// renders it. `None` for values with no pixel (matrices, strings, no value).
    pub fn bake_rgba(&self) -> Option<[f64; 4]> {
        Some(match self {
            V::F { .. } => {
                let l: Vec<f64> = self.lanes().iter().map(|x| x.to_f64()).collect();
                match l.len() {
                    1 => [l[0], l[0], l[0], 1.0],
                    2 => [l[0], l[1], 0.0, 1.0],
                    3 => [l[0], l[1], l[2], 1.0],
                    4 => [l[0], l[1], l[2], l[3]],
                    _ => return None,
                }
            }
            V::I(i) => {
                let x = *i as f32 as f64;
                [x, x, x, 1.0]
            }
            V::B(b) => {
                let x = if *b { 1.0 } else { 0.0 };
                [x, x, x, 1.0]
            }
            V::Shader { color, .. } => {
                [color[0].to_f64(), color[1].to_f64(), color[2].to_f64(), 1.0]
            }
            _ => return None,
        })
    }

    /// The value in the word layout of a compiled material's result buffer
    /// ([`crate::codegen::OutputSlot`]): lanes rounded to f32, an integer's i32 bits
    /// (`f32::from_bits`), a boolean 1.0 or 0.0, a shader's color then transparency; `None`
    /// for values with no lanes (strings, no value).
    pub fn output_words(&self) -> Option<Vec<f32>> {
        match self {
            V::I(i) => Some(vec![f32::from_bits(*i as u32)]),
            // A non-shader type: a value-less shader has no words here.
            _ => self
                .lanes_f64(&Type::Float)
                .map(|l| l.into_iter().map(|x| x as f32).collect()),
        }
    }

    /// The value in the JIT's word layout, unrounded, for an output of type `ty`: float
    /// lanes, an integer's value, a boolean 1 or 0, a shader's color then transparency (six
    /// zeros for a shader with no value); `None` for strings and other values.
    pub fn lanes_f64(&self, ty: &Type) -> Option<Vec<f64>> {
        Some(match self {
            V::F { .. } => self.lanes().iter().map(|x| x.to_f64()).collect(),
            V::I(i) => vec![*i as f64],
            V::B(b) => vec![*b as u8 as f64],
            V::Shader {
                color,
                transparency,
            } => color
                .iter()
                .chain(transparency)
                .map(|x| x.to_f64())
                .collect(),
            V::Null if ty.is_shader() => vec![0.0; 6],
            V::S(_) | V::Null => return None,
        })
    }

    /// Converts a document value that borrows nothing (not a string).
    pub fn from_owned(v: &Value) -> Option<V<'static, R>> {
        Some(match v {
            Value::Boolean(b) => V::B(*b),
            Value::Integer(i) => V::I(*i),
            Value::Floats(_, l) => V::from_fn(l.len(), |i| R::lit(l[i] as f64)),
            _ => return None,
        })
    }

    /// Converts to a document value of type `ty` (lanes rounded to f32).
    pub fn to_value(&self, ty: &Type) -> Option<Value> {
        Some(match self {
            V::F { .. } => Value::Floats(
                ty.clone(),
                self.lanes().iter().map(|x| x.to_f64() as f32).collect(),
            ),
            V::I(i) => Value::Integer(*i),
            V::B(b) => Value::Boolean(*b),
            V::S(s) => Value::Str(ty.clone(), s.to_string()),
            V::Shader {
                color,
                transparency,
            } => Value::Floats(
                Type::Vector4,
                color
                    .iter()
                    .chain(transparency.iter().take(1))
                    .map(|x| x.to_f64() as f32)
                    .collect(),
            ),
            V::Null => return None,
        })
    }
}
