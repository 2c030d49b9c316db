//! A stable text form of the IR, for snapshot tests and `mxjit ir`.

use std::fmt::Write;

use super::{Expr, Geom, Graph, Space};

fn space(s: Space) -> &'static str {
    match s {
        Space::Object => "object",
        Space::World => "world",
        Space::Model => "model",
    }
}

fn geom(g: &Geom) -> String {
    match g {
        Geom::Position(s) => format!("position({})", space(*s)),
        Geom::Normal(s) => format!("normal({})", space(*s)),
        Geom::Tangent(s, i) => format!("tangent({}, {i})", space(*s)),
        Geom::Bitangent(s, i) => format!("bitangent({}, {i})", space(*s)),
        Geom::Texcoord(i) => format!("texcoord({i})"),
        Geom::GeomColor(i) => format!("geomcolor({i})"),
        Geom::TexcoordDeriv(a) => format!("d_texcoord/d{}", ["x", "y"][*a as usize & 1]),
        Geom::PositionDeriv(s, a) => {
            format!("d_position({})/d{}", space(*s), ["x", "y"][*a as usize & 1])
        }
        Geom::Frame => "frame".into(),
        Geom::Time => "time".into(),
    }
}

/// Prints a graph: parameters, one line per node (`%3 = add color3 ND_add_color3(%1, %2)`
/// with the source node name as a comment), then the outputs.
pub fn print(g: &Graph) -> String {
    let mut s = String::new();
    for (i, p) in g.params.iter().enumerate() {
        let _ = writeln!(s, "param {i} {}: {} = {}", p.name, p.ty, p.default);
    }
    for (i, n) in g.nodes.iter().enumerate() {
        let rhs = match &n.expr {
            Expr::Const(v) => format!("const {} {:?}", n.ty, v.to_string()),
            Expr::Null => format!("null {}", n.ty),
            Expr::Param(p) => format!("param {} {p}", n.ty),
            Expr::Geom(gm) => format!("geom {} {}", n.ty, geom(gm)),
            Expr::Op {
                op,
                nodedef,
                output,
                args,
            } => {
                let a: Vec<String> = args.iter().map(|h| format!("%{}", h.0)).collect();
                let out = if *output > 0 {
                    format!(".{output}")
                } else {
                    String::new()
                };
                format!("{} {} {nodedef}{out}({})", op.name(), n.ty, a.join(", "))
            }
            Expr::Opaque {
                nodedef,
                names,
                args,
            } => {
                let a: Vec<String> = names
                    .iter()
                    .zip(args)
                    .map(|(nm, h)| format!("{nm}=%{}", h.0))
                    .collect();
                format!("opaque {} {nodedef}({})", n.ty, a.join(", "))
            }
        };
        let _ = writeln!(s, "%{i} = {rhs}  ; {}", n.name);
    }
    for o in &g.outputs {
        let _ = writeln!(s, "output {}: {} = %{}", o.name, o.ty, o.value.0);
    }
    s
}
