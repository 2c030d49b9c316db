//! The project's own definitions of MaterialX's color-management nodes (cmlib): one
//! `<space>_to_lin_rec709` node per color space of [`ColorSpace::ALL`] but the working space,
//! in `color3` and `color4`, with the interfaces of MaterialX's `cmlib_defs.mtlx` (input
//! `in`, output `out`, nodegroup `colortransform`).
//!
//! MaterialX loads cmlib with its standard libraries, so documents may use these nodes
//! directly. Their implementation is the runtime's transform ([`mxjit_runtime::cm`]), the
//! same one the IR builder inserts for `colorspace` attributes
//! ([`crate::library::Impl::ColorTransform`]); the alpha of `color4` passes through.

use mxjit_runtime::cm::ColorSpace;

use crate::library::nodedef::{DefOrigin, NodeDef, PortDef};
use crate::types::{Type, Value};

/// The space every cmlib node converts to.
pub const TARGET: ColorSpace = ColorSpace::LinRec709;

/// The source spaces: every space but the target, in `cmlib_defs.mtlx` order.
fn sources() -> impl Iterator<Item = ColorSpace> {
    ColorSpace::ALL.iter().copied().filter(|c| *c != TARGET)
}

/// The cmlib nodedefs, in `cmlib_defs.mtlx` order.
pub fn nodedefs() -> Vec<NodeDef> {
    let mut out = vec![];
    for from in sources() {
        let node = format!("{}_to_{}", from.name(), TARGET.name());
        for (ty, zero) in [
            (Type::Color3, vec![0.0, 0.0, 0.0]),
            (Type::Color4, vec![0.0, 0.0, 0.0, 1.0]),
        ] {
            let mut input = PortDef::new("in", ty.clone());
            input.value = Some(Value::Floats(ty.clone(), zero));
            out.push(NodeDef {
                name: format!("ND_{node}_{}", ty.name()),
                node: node.clone(),
                nodegroup: "colortransform".to_string(),
                version: None,
                isdefaultversion: false,
                target: None,
                inputs: vec![input],
                outputs: vec![PortDef::new("out", ty)],
                meta: vec![],
                origin: DefOrigin::Cmlib,
            });
        }
    }
    out
}

/// The color space a cmlib node category converts from (`srgb_texture_to_lin_rec709`:
/// `srgb_texture`).
pub fn source_space(node: &str) -> Option<ColorSpace> {
    let from = node.strip_suffix(&format!("_to_{}", TARGET.name()))?;
    sources().find(|c| c.name() == from)
}
