//! Node definitions: the interface of a node (inputs, outputs, defaults) and how it is
//! implemented.

use crate::diag::Span;
use crate::types::{Type, Value};

/// One input or output of a nodedef (or of a nodegraph's interface).
#[derive(Clone, Debug, PartialEq)]
pub struct PortDef {
    /// Port name (`in1`, `texcoord`, `out`, ...).
    pub name: String,
    /// Port type.
    pub ty: Type,
    /// For inputs the `value` default; for outputs the `default` attribute.
    /// `None` when the definition gives none (the type's zero applies).
    pub value: Option<Value>,
    /// `uniform="true"`.
    pub uniform: bool,
    /// `defaultgeomprop` (inputs): `UV0`, `Pobject`, ...
    pub defaultgeomprop: Option<String>,
    /// `defaultinput` (outputs): the input that passes through when the node is disabled.
    pub defaultinput: Option<String>,
    /// `enum`: the comma-separated names.
    pub enum_names: Option<String>,
    /// `enumvalues`: the comma-separated values that the names map to.
    pub enum_values: Option<String>,
    /// `unittype` (distance, angle).
    pub unittype: Option<String>,
    /// `unit`.
    pub unit: Option<String>,
    /// `colorspace`.
    pub colorspace: Option<String>,
    /// Other metadata attributes, in source order (`uiname`, `uimin`, `doc`, ...).
    pub meta: Vec<(String, String)>,
}

impl PortDef {
    /// A port with a name and a type and nothing else.
    pub fn new(name: &str, ty: Type) -> PortDef {
        PortDef {
            name: name.to_string(),
            ty,
            value: None,
            uniform: false,
            defaultgeomprop: None,
            defaultinput: None,
            enum_names: None,
            enum_values: None,
            unittype: None,
            unit: None,
            colorspace: None,
            meta: Vec::new(),
        }
    }
}

/// Where a nodedef comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum DefOrigin {
    /// The project's embedded stdlib.
    Builtin,
    /// The project's embedded interfaces of pbr surface shaders (`standard_surface`, ...,
    /// see `library::pbr`): no implementation, so they stay opaque.
    Pbr,
    /// The project's embedded color-management nodes (`library::cmlib`).
    Cmlib,
    /// A document or library file, at this element.
    Source(Span),
}

/// A `<nodedef>`.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeDef {
    /// `ND_add_color3`
    pub name: String,
    /// The node category (`add`).
    pub node: String,
    /// `nodegroup` (`math`, `texture2d`, ...).
    pub nodegroup: String,
    /// `version`, if any.
    pub version: Option<String>,
    /// `isdefaultversion="true"`.
    pub isdefaultversion: bool,
    /// `target`, if any.
    pub target: Option<String>,
    /// Inputs in declaration order.
    pub inputs: Vec<PortDef>,
    /// Outputs in declaration order (one for most nodes; several for multi-output nodes).
    pub outputs: Vec<PortDef>,
    /// Other attributes (`doc`, `uiname`, ...).
    pub meta: Vec<(String, String)>,
    /// Where it was defined.
    pub origin: DefOrigin,
}

impl NodeDef {
    /// The nodedef's type: its single output's type, or `multioutput`.
    pub fn ty(&self) -> Type {
        if self.outputs.len() == 1 {
            self.outputs[0].ty.clone()
        } else {
            Type::Multioutput
        }
    }

    /// The input named `name`.
    pub fn input(&self, name: &str) -> Option<&PortDef> {
        self.inputs.iter().find(|p| p.name == name)
    }

    /// The output named `name`.
    pub fn output(&self, name: &str) -> Option<&PortDef> {
        self.outputs.iter().find(|p| p.name == name)
    }
}
