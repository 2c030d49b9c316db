//! Texture nodes, screen derivatives and convolutions in the IR builder.
//!
//! Derivatives and convolutions need the value of a subgraph at other shading points: at
//! the next pixel (screen derivatives, for mip selection and `heighttonormal`) or at
//! texture coordinates offset within a kernel (`blur`). The builder instantiates the
//! subgraph again with its texture coordinates (and, for screen derivatives, positions)
//! shifted ([`Builder::shifted`]): every node that depends on a shifted read is created
//! again, the rest is shared. The shifted reads are ordinary nodes (`add` of the read and
//! an offset), so both evaluators run the instances as any other nodes, and folding makes
//! the derivative of a constant 0.
//!
//! Texture nodes get two extra arguments after their nodedef inputs: the screen derivatives
//! (along x, then y) of their coordinate input, as the finite difference between the input
//! at the next pixel and at this one. `heighttonormal` gets its height at the next pixel in
//! x and in y, then the derivatives of its texture coordinates.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use mxjit_runtime::cm::ColorSpace;

use super::Builder;
use crate::diag::Diagnostic;
use crate::document::ElemId;
use crate::ir::{Expr, Geom, Handle, TextureSite};
use crate::library::nodedef::NodeDef;
use crate::ops::Op;
use crate::types::{Type, Value};

use super::ScopeId;

type R<T> = std::result::Result<T, Diagnostic>;

/// What a shifted instance moves.
#[derive(Clone, Copy, Debug)]
pub(super) enum Shift {
    /// One pixel along screen axis 0 (x) or 1 (y): texture coordinates by the footprint,
    /// positions by their derivatives.
    Pixel(u8),
    /// Texture coordinates by a constant (u, v) offset.
    Uv([f32; 2]),
}

/// The argument index of a texture op's coordinate input (the one whose screen
/// derivatives pick mip levels), in nodedef input order.
pub(crate) fn coordinate_arg(op: Op) -> Option<usize> {
    match op {
        Op::Image => Some(3),
        Op::HexTiledImage | Op::HexTiledNormalMap => Some(2),
        // The antialiased step of splitlr/splittb (mx_aastep) takes dFdx/dFdy of texcoord.
        Op::SplitLr | Op::SplitTb => Some(3),
        _ => None,
    }
}

/// The arguments of a texture op that name files, and the `layer` argument of each (the
/// registry's `files`; `tiledimage`, `triplanarprojection` and `latlongimage` are nodegraphs
/// over `image`: see library/stdlib/graphs.rs).
pub(crate) fn file_args(op: Op) -> &'static [(usize, Option<usize>)] {
    op.info().files
}

fn vec_suffix(ty: &Type) -> &'static str {
    match ty {
        Type::Float => "float",
        Type::Vector2 => "vector2",
        Type::Vector3 => "vector3",
        Type::Vector4 => "vector4",
        Type::Color3 => "color3",
        Type::Color4 => "color4",
        _ => "float",
    }
}

impl Builder<'_> {
    fn binop(&mut self, op: Op, a: Handle, b: Handle, name: &str) -> R<Handle> {
        let ty = self.graph.node(a).ty.clone();
        let nodedef = format!("ND_{}_{}", op.name(), vec_suffix(&ty));
        let expr = Expr::Op {
            op,
            nodedef: Arc::from(nodedef.as_str()),
            output: 0,
            args: vec![a, b],
        };
        self.add(expr, ty, name)
    }

    fn lanes_const(&mut self, ty: &Type, lanes: &[f32], name: &str) -> R<Handle> {
        let n = ty.lanes().unwrap_or(1);
        let v: Vec<f32> = (0..n)
            .map(|k| lanes.get(k).copied().unwrap_or(0.0))
            .collect();
        self.constant(Value::Floats(ty.clone(), v), name)
    }

    /// `root` evaluated with its texture coordinates (and positions) moved by `shift`.
    pub(super) fn shifted(&mut self, root: Handle, shift: Shift, tag: &str) -> R<Handle> {
        let mut cone = vec![];
        let mut seen = HashSet::new();
        let mut stack = vec![root];
        while let Some(h) = stack.pop() {
            if !seen.insert(h) {
                continue;
            }
            cone.push(h);
            stack.extend_from_slice(self.graph.node(h).expr.args());
        }
        cone.sort();
        let mut map: HashMap<Handle, Handle> = HashMap::new();
        for h in cone {
            let node = self.graph.node(h).clone();
            let name = format!("{}@{tag}", node.name);
            let is_texcoord = matches!(node.expr, Expr::Geom(Geom::Texcoord(_)))
                || matches!(
                    node.expr,
                    Expr::Op {
                        op: Op::Texcoord,
                        ..
                    }
                );
            let new = if is_texcoord {
                let d = match shift {
                    Shift::Pixel(a) => {
                        self.add_raw(Expr::Geom(Geom::TexcoordDeriv(a)), node.ty.clone(), &name)?
                    }
                    Shift::Uv(o) => self.lanes_const(&node.ty, &o, &name)?,
                };
                Some(self.binop(Op::Add, h, d, &name)?)
            } else if let (Expr::Geom(Geom::Position(s)), Shift::Pixel(a)) = (&node.expr, shift) {
                let d = self.add_raw(
                    Expr::Geom(Geom::PositionDeriv(*s, a)),
                    node.ty.clone(),
                    &name,
                )?;
                Some(self.binop(Op::Add, h, d, &name)?)
            } else if node.expr.args().iter().any(|a| map.contains_key(a)) {
                let mut expr = node.expr.clone();
                for a in expr.args_mut() {
                    if let Some(m) = map.get(a) {
                        *a = *m;
                    }
                }
                let nh = self.add(expr, node.ty.clone(), &name)?;
                // A shifted texture node reads the same files.
                if let Some(&i) = self.texture_sites.get(&h) {
                    if !self.texture_sites.contains_key(&nh) {
                        let site = self.graph.textures[i].clone();
                        self.texture_sites.insert(nh, self.graph.textures.len());
                        self.graph.textures.push(TextureSite { node: nh, ..site });
                    }
                }
                Some(nh)
            } else {
                None
            };
            if let Some(nh) = new {
                if nh != h {
                    map.insert(h, nh);
                }
            }
        }
        Ok(map.get(&root).copied().unwrap_or(root))
    }

    /// The screen derivatives of `h` along x and y: `h` at the next pixel minus `h` (for a
    /// texture-coordinate or position read, the context's derivative itself).
    fn derivatives(&mut self, h: Handle) -> R<[Handle; 2]> {
        let node = self.graph.node(h).clone();
        let name = node.name.to_string();
        let mut out = [h; 2];
        for (a, o) in out.iter_mut().enumerate() {
            let tag = ["dx", "dy"][a];
            let direct = match node.expr {
                Expr::Geom(Geom::Texcoord(_)) => Some(Geom::TexcoordDeriv(a as u8)),
                Expr::Geom(Geom::Position(s)) => Some(Geom::PositionDeriv(s, a as u8)),
                _ => None,
            };
            if let Some(g) = direct {
                *o = self.add_raw(Expr::Geom(g), node.ty.clone(), &format!("{name}@{tag}"))?;
                continue;
            }
            let s = self.shifted(h, Shift::Pixel(a as u8), tag)?;
            *o = self.binop(Op::Subtract, s, h, &format!("{name}@{tag}"))?;
        }
        Ok(out)
    }

    /// Builds a native node, with what texture and convolution ops need besides their
    /// nodedef inputs (see the module documentation).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn native(
        &mut self,
        scope: ScopeId,
        elem: ElemId,
        op: Op,
        nd: &NodeDef,
        mut args: Vec<Handle>,
        out_index: u32,
        ty: &Type,
        name: &str,
    ) -> R<Handle> {
        match op {
            Op::Blur => return self.blur(scope, elem, nd, &args, ty, name),
            Op::Bump => return self.bump(&args, name),
            Op::HeightToNormal => {
                let extra = self.height_to_normal_args(args[0], args[2])?;
                args.extend(extra);
            }
            _ => {}
        }
        if let Some(c) = coordinate_arg(op) {
            let [dx, dy] = self.derivatives(args[c])?;
            args.extend([dx, dy]);
        }
        let expr = Expr::Op {
            op,
            nodedef: Arc::from(nd.name.as_str()),
            output: out_index,
            args,
        };
        let h = self.add(expr, ty.clone(), name)?;
        if !file_args(op).is_empty() && !self.texture_sites.contains_key(&h) {
            let s = &self.scopes[0];
            let base_dir = std::path::Path::new(&*s.doc.root().span.file)
                .parent()
                .map(|p| p.to_path_buf());
            // Inside a built-in graph (tiledimage...), errors name the user's instance.
            let (mut sc, mut el) = (scope, elem);
            while self.scopes[sc as usize]
                .doc
                .get(el)
                .span
                .file
                .starts_with('<')
            {
                match self.instance_of(sc) {
                    Some(up) => (sc, el) = up,
                    None => break,
                }
            }
            let doc = self.scopes[sc as usize].doc.clone();
            self.texture_sites.insert(h, self.graph.textures.len());
            self.graph.textures.push(TextureSite {
                node: h,
                span: doc.get(el).span.clone(),
                element: doc.path(el),
                base_dir,
            });
        }
        if !file_args(op).is_empty() && matches!(ty, Type::Color3 | Type::Color4) {
            return self.color_transform(scope, elem, op, h, ty, name);
        }
        Ok(h)
    }

    /// Replaces `[name]` in a filename by the value of the nearest `<token name=...>`: on
    /// the element holding the input, then its enclosing elements below the document
    /// (top-level tokens do not apply, as in MaterialX), then the nodedef that the
    /// enclosing nodegraph implements. Unknown tokens stay as they are.
    pub(super) fn substitute_tokens(&self, scope: ScopeId, elem: ElemId, s: &str) -> String {
        let doc = &self.scopes[scope as usize].doc;
        let lookup = |name: &str| -> Option<String> {
            let mut cur = doc.get(elem).parent;
            let mut graph = None;
            while let Some(e) = cur {
                let el = doc.get(e);
                if el.parent.is_none() {
                    break;
                }
                if let Some(t) = doc
                    .children_of(e, "token")
                    .find(|t| doc.get(*t).name == name)
                {
                    return doc.get(t).attr("value").map(str::to_string);
                }
                if el.category == "nodegraph" {
                    graph = Some(e);
                }
                cur = el.parent;
            }
            let nd = doc.get(graph?).attr_nonempty("nodedef")?;
            let nd = doc.child(crate::document::Document::ROOT, nd)?;
            let t = doc
                .children_of(nd, "token")
                .find(|t| doc.get(*t).name == name)?;
            doc.get(t).attr("value").map(str::to_string)
        };
        let mut out = String::new();
        let mut rest = s;
        while let Some(i) = rest.find('[') {
            out.push_str(&rest[..i]);
            let after = &rest[i + 1..];
            match after.find(']') {
                Some(j) => {
                    let name = &after[..j];
                    match lookup(name) {
                        Some(v) => out.push_str(&v),
                        None => {
                            out.push('[');
                            out.push_str(name);
                            out.push(']');
                        }
                    }
                    rest = &after[j + 1..];
                }
                None => {
                    out.push_str(&rest[i..]);
                    rest = "";
                }
            }
        }
        out.push_str(rest);
        out
    }

    /// The (scope, element) of the node instance that scope `s` implements.
    fn instance_of(&self, s: ScopeId) -> Option<(ScopeId, ElemId)> {
        let sc = &self.scopes[s as usize];
        match sc.kind {
            super::ScopeKind::Instance { .. } => sc.parent.zip(sc.instance),
            _ => None,
        }
    }

    /// The color space of a texture node's file: the file input's `colorspace`, else the
    /// nearest enclosing element's (node, nodegraph, document).
    /// A file connected to a nodegraph's interface (`interfacename`) takes the color space
    /// of the instance's input, or of the instance's enclosing elements.
    fn file_colorspace(&self, scope: ScopeId, elem: ElemId, _op: Op) -> Option<String> {
        let (mut scope, mut elem, mut input) = (scope, elem, "file".to_string());
        loop {
            let doc = &self.scopes[scope as usize].doc;
            let mut iface = None;
            if let Some(c) = doc
                .children_of(elem, "input")
                .find(|c| doc.get(*c).name == input)
            {
                let ce = doc.get(c);
                if let Some(cs) = ce.attr_nonempty("colorspace") {
                    return Some(cs.to_string());
                }
                iface = ce.attr_nonempty("interfacename").map(str::to_string);
            }
            let mut cur = Some(elem);
            while let Some(e) = cur {
                let el = doc.get(e);
                if let Some(cs) = el.attr_nonempty("colorspace") {
                    return Some(cs.to_string());
                }
                cur = el.parent;
            }
            match (iface, self.instance_of(scope)) {
                (Some(i), Some((s, e))) => (scope, elem, input) = (s, e, i),
                (None, Some((s, e))) => (scope, elem) = (s, e),
                _ => return None,
            }
        }
    }

    /// Converts a color3/color4 input value whose element (or an enclosing one) names a
    /// `colorspace` to the working color space, as MaterialX does for input values (the
    /// transform of a constant folds away).
    pub(super) fn value_colorspace(
        &mut self,
        scope: ScopeId,
        elem: ElemId,
        h: Handle,
        ty: &Type,
        name: &str,
    ) -> R<Handle> {
        if !matches!(ty, Type::Color3 | Type::Color4) || !self.opts.color_management {
            return Ok(h);
        }
        let doc = self.scopes[scope as usize].doc.clone();
        let Some(src) = doc.inherited(elem, "colorspace").map(str::to_string) else {
            return Ok(h);
        };
        self.transform_to_working(&src, h, ty, name)
    }

    fn transform_to_working(&mut self, src: &str, h: Handle, ty: &Type, name: &str) -> R<Handle> {
        let working = self.scopes[0]
            .doc
            .root()
            .attr_nonempty("colorspace")
            .unwrap_or("lin_rec709")
            .to_string();
        let (Some(from), Some(to)) = (ColorSpace::parse(src), ColorSpace::parse(&working)) else {
            return Ok(h);
        };
        self.transform(from, to, h, ty, name)
    }

    /// `h` (color3 or color4) converted from color space `from` to `to` (the alpha of
    /// color4 passes through): a cmlib node, or what a `colorspace` attribute inserts.
    pub(super) fn transform(
        &mut self,
        from: ColorSpace,
        to: ColorSpace,
        h: Handle,
        ty: &Type,
        name: &str,
    ) -> R<Handle> {
        if from == to {
            return Ok(h);
        }
        let idx = |c: ColorSpace| ColorSpace::ALL.iter().position(|x| *x == c).unwrap_or(0) as i32;
        let a = self.constant(Value::Integer(idx(from)), &format!("{name}/colorspace"))?;
        let b = self.constant(
            Value::Integer(idx(to)),
            &format!("{name}/working_colorspace"),
        )?;
        let nodedef = format!("ND_mxjit_colortransform_{}", vec_suffix(ty));
        let expr = Expr::Op {
            op: Op::ColorTransform,
            nodedef: Arc::from(nodedef.as_str()),
            output: 0,
            args: vec![h, a, b],
        };
        self.add(
            expr,
            ty.clone(),
            &format!("{name}@{}_to_{}", from.name(), to.name()),
        )
    }

    /// Converts a color texture's result from its file's color space to the working color
    /// space (the document's `colorspace`, lin_rec709 by default). Names that are not cmlib
    /// color spaces (OCIO names, `raw`) are not transformed, as the reference's default
    /// color management system does.
    fn color_transform(
        &mut self,
        scope: ScopeId,
        elem: ElemId,
        op: Op,
        h: Handle,
        ty: &Type,
        name: &str,
    ) -> R<Handle> {
        if !self.opts.color_management {
            return Ok(h);
        }
        let Some(src) = self.file_colorspace(scope, elem, op) else {
            return Ok(h);
        };
        self.transform_to_working(&src, h, ty, name)
    }

    /// What `heighttonormal` needs after its nodedef inputs: the height at the next pixel in
    /// x and in y, then the screen derivatives of its texture coordinates.
    fn height_to_normal_args(&mut self, height: Handle, texcoord: Handle) -> R<[Handle; 4]> {
        let hx = self.shifted(height, Shift::Pixel(0), "dx")?;
        let hy = self.shifted(height, Shift::Pixel(1), "dy")?;
        let [dx, dy] = self.derivatives(texcoord)?;
        Ok([hx, hy, dx, dy])
    }

    /// `bump` as the reference's nodegraph: `normalmap(heighttonormal(height), scale, ...)`.
    fn bump(&mut self, args: &[Handle], name: &str) -> R<Handle> {
        let one = self.constant(
            Value::Floats(Type::Float, vec![1.0]),
            &format!("{name}/h2n_scale"),
        )?;
        let uv = self.add_raw(
            Expr::Geom(Geom::Texcoord(0)),
            Type::Vector2,
            &format!("{name}/texcoord"),
        )?;
        let (h, tc) = (args[0], uv);
        let [hx, hy, dx, dy] = self.height_to_normal_args(h, tc)?;
        let h2n = self.add(
            Expr::Op {
                op: Op::HeightToNormal,
                nodedef: Arc::from("ND_heighttonormal_vector3"),
                output: 0,
                args: vec![h, one, tc, hx, hy, dx, dy],
            },
            Type::Vector3,
            &format!("{name}/heighttonormal"),
        )?;
        self.add(
            Expr::Op {
                op: Op::NormalMap,
                nodedef: Arc::from("ND_normalmap_float"),
                output: 0,
                args: vec![h2n, args[1], args[2], args[3], args[4]],
            },
            Type::Vector3,
            name,
        )
    }

    /// `blur`: the weighted sum of `in` instantiated at a W x W grid of texture-coordinate
    /// offsets covering `size` in UV space (docs/semantics.md gives W and the weights).
    fn blur(
        &mut self,
        scope: ScopeId,
        elem: ElemId,
        _nd: &NodeDef,
        args: &[Handle],
        ty: &Type,
        name: &str,
    ) -> R<Handle> {
        let (input, size, filter) = (args[0], args[1], args[2]);
        let size = match &self.graph.node(size).expr {
            Expr::Const(Value::Floats(_, l)) => l[0],
            _ => {
                return Err(self.diag(
                    scope,
                    elem,
                    "blur: 'size' must be a constant (it decides the kernel's sample count)".into(),
                ))
            }
        };
        let gaussian = match &self.graph.node(filter).expr {
            Expr::Const(Value::Str(_, s)) => s == "gaussian",
            _ => {
                return Err(self.diag(scope, elem, "blur: 'filtertype' must be a constant".into()))
            }
        };
        let kernel = mxjit_runtime::texture::blur_kernel(size, gaussian);
        if kernel.len() <= 1 {
            return Ok(input);
        }
        let mut acc: Option<Handle> = None;
        for (k, (off, w)) in kernel.iter().enumerate() {
            let s = self.shifted(input, Shift::Uv(*off), &format!("blur{k}"))?;
            let wn = self.lanes_const(&Type::Float, &[*w], &format!("{name}/w{k}"))?;
            // A vector times a float weight: ND_multiply_<type>FA (float times float has no FA).
            let nodedef = match ty {
                Type::Float => "ND_multiply_float".to_string(),
                _ => format!("ND_multiply_{}FA", vec_suffix(ty)),
            };
            let term = self.add(
                Expr::Op {
                    op: Op::Multiply,
                    nodedef: Arc::from(nodedef.as_str()),
                    output: 0,
                    args: vec![s, wn],
                },
                ty.clone(),
                &format!("{name}/term{k}"),
            )?;
            acc = Some(match acc {
                None => term,
                Some(a) => self.binop(Op::Add, a, term, name)?,
            });
        }
        Ok(acc.unwrap_or(input))
    }
}
