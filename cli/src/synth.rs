//! Synthetic documents of any size, for benchmarks and scale tests, and the pieces that
//! random-document generators (tests/mxjit/jit_random.rs, `mxjit_cli::fuzzing`) write with.

use mxjit::library::nodedef::NodeDef;
use mxjit::types::Type;

/// The `output` attribute a connection to output `out` of `nd` needs: `None` when `nd` has
/// one output.
pub fn port<'a>(nd: &NodeDef, out: &'a str) -> Option<&'a str> {
    (nd.outputs.len() > 1).then_some(out)
}

/// `<output name="o<k>" type=".." nodename="<node>" [output="<port>"] />`.
pub fn output_tag(k: usize, ty: &Type, node: &str, port: Option<&str>) -> String {
    let port = port.map(|p| format!(" output=\"{p}\"")).unwrap_or_default();
    format!(
        "<output name=\"o{k}\" type=\"{}\" nodename=\"{node}\"{port} />",
        ty.name()
    )
}

/// The entries of an `enum` or `enumvalues` list, trimmed, empty ones dropped.
pub fn split_menu(s: &str) -> Vec<&str> {
    s.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect()
}

/// A chain of `n` add nodes: add_i = add_{i-1} + texcoord.x, so nothing folds.
pub fn chain_doc(n: usize) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    s.push_str("  <texcoord name=\"tc\" type=\"vector2\" />\n");
    s.push_str("  <extract name=\"x\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /></extract>\n");
    for i in 0..n {
        let prev = if i == 0 {
            "x".to_string()
        } else {
            format!("n{}", i - 1)
        };
        s.push_str(&format!(
            "  <add name=\"n{i}\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"{prev}\" /><input name=\"in2\" type=\"float\" nodename=\"x\" /></add>\n"
        ));
    }
    s.push_str(&format!(
        "  <output name=\"out\" type=\"float\" nodename=\"n{}\" />\n</materialx>\n",
        n - 1
    ));
    s
}

/// `depth` functional nodegraphs, each instantiating the previous one.
pub fn nested_doc(depth: usize) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n");
    for i in 0..depth {
        s.push_str(&format!(
            "  <nodedef name=\"ND_level{i}\" node=\"level{i}\"><input name=\"in\" type=\"float\" value=\"0\" /><output name=\"out\" type=\"float\" /></nodedef>\n"
        ));
        let inner = if i == 0 {
            "<add name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" interfacename=\"in\" /><input name=\"in2\" type=\"float\" value=\"1\" /></add>".to_string()
        } else {
            format!(
                "<level{} name=\"a\" type=\"float\"><input name=\"in\" type=\"float\" interfacename=\"in\" /></level{}>",
                i - 1,
                i - 1
            )
        };
        s.push_str(&format!(
            "  <nodegraph name=\"NG_level{i}\" nodedef=\"ND_level{i}\">{inner}<output name=\"out\" type=\"float\" nodename=\"a\" /></nodegraph>\n"
        ));
    }
    s.push_str("  <texcoord name=\"tc\" type=\"vector2\" />\n");
    s.push_str("  <extract name=\"x\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /></extract>\n");
    s.push_str(&format!(
        "  <level{d} name=\"top\" type=\"float\"><input name=\"in\" type=\"float\" nodename=\"x\" /></level{d}>\n",
        d = depth - 1
    ));
    s.push_str("  <output name=\"out\" type=\"float\" nodename=\"top\" />\n</materialx>\n");
    s
}
