//! Load a document, build the IR of its renderable outputs and print it.
//!
//! `cargo run --example print_ir -- tests/in/material.mtlx`

use std::sync::Arc;

use mxjit::{front, ir, library::Library};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "tests/in/material.mtlx".into());
    let doc = Arc::new(front::load_file(path.as_ref(), &Default::default())?);
    let lib = Library::stdlib().for_document(&doc)?;
    let graph = ir::build(&lib, &doc, &ir::Request::All, &Default::default())?;
    for o in &graph.outputs {
        println!("output {} ({})", o.name, o.ty);
    }
    print!("{}", ir::print(&graph));
    Ok(())
}
