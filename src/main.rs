//! The `mxjit` command line.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use clap::{Parser, Subcommand};
use mxjit::front::LoadOptions;
use mxjit::ir::{BuildOptions, Request};
use mxjit::library::Library;

#[derive(Parser)]
#[command(
    name = "mxjit",
    version,
    about = "MaterialX stdlib graphs compiled to native code"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(clap::Args, Clone)]
struct LibArgs {
    /// Folder of extra library definitions (.mtlx nodedefs and nodegraphs), repeatable.
    #[arg(long = "library", value_name = "DIR")]
    library: Vec<PathBuf>,
    /// Folder searched for includes, repeatable.
    #[arg(long = "path", value_name = "DIR")]
    path: Vec<PathBuf>,
}

#[derive(Subcommand)]
enum Cmd {
    /// Load, resolve and build the IR of documents; print diagnostics or one summary line each.
    Check {
        /// Documents.
        #[arg(required = true)]
        docs: Vec<PathBuf>,
        #[command(flatten)]
        lib: LibArgs,
    },
    /// Print `node path<TAB>category<TAB>type<TAB>nodedef` for every node instance.
    Resolve {
        /// Document.
        doc: PathBuf,
        #[command(flatten)]
        lib: LibArgs,
    },
    /// Print every embedded nodedef: `name<TAB>node<TAB>type<TAB>input:type=default ...`.
    Library,
    /// Print the IR of a document's outputs.
    Ir {
        /// Document.
        doc: PathBuf,
        /// Output element path, repeatable (default: every renderable output).
        #[arg(long = "output", value_name = "PATH")]
        output: Vec<String>,
        /// Keep this input (element path, e.g. add1/in2) as a run-time parameter, repeatable.
        #[arg(long = "param", value_name = "PATH")]
        param: Vec<String>,
        /// Do not fold constants.
        #[arg(long)]
        no_fold: bool,
        /// Print the Cranelift IR (CLIF) the JIT generates, with node-name comments.
        #[arg(long)]
        clif: bool,
        #[command(flatten)]
        lib: LibArgs,
    },
}

fn load_options(lib: &LibArgs) -> LoadOptions {
    LoadOptions {
        search_paths: lib.path.clone(),
        ..LoadOptions::default()
    }
}

fn base_library(lib: &LibArgs, opts: &LoadOptions) -> Result<Library, mxjit::diag::Error> {
    let mut l = Library::stdlib();
    for dir in &lib.library {
        l.add_folder(dir, opts)?;
    }
    Ok(l)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<ExitCode, mxjit::diag::Error> {
    match cli.cmd {
        Cmd::Library => {
            for nd in Library::stdlib().nodedefs() {
                println!("{}", mxjit::library::library_line(nd));
            }
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Check { docs, lib } => {
            let opts = load_options(&lib);
            let base = base_library(&lib, &opts)?;
            let mut failed = false;
            for d in docs {
                match mxjit::check(&d, &base, &opts) {
                    Ok(s) => println!(
                        "{}: {} outputs, {} nodes in the document, {} nodes in the IR",
                        d.display(),
                        s.outputs,
                        s.document_nodes,
                        s.ir_nodes
                    ),
                    Err(e) => {
                        failed = true;
                        eprintln!("{e}");
                    }
                }
            }
            Ok(if failed {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            })
        }
        Cmd::Resolve { doc, lib } => {
            let opts = load_options(&lib);
            let base = base_library(&lib, &opts)?;
            let doc = Arc::new(mxjit::front::load_file(&doc, &opts)?);
            let l = base.for_document(&doc)?;
            for (path, category, ty, nd) in mxjit::resolve::resolve_table(&l, &doc) {
                println!("{path}\t{category}\t{ty}\t{}", nd.as_deref().unwrap_or("-"));
            }
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Ir {
            doc,
            output,
            param,
            no_fold,
            clif,
            lib,
        } => {
            let opts = load_options(&lib);
            let base = base_library(&lib, &opts)?;
            let doc = Arc::new(mxjit::front::load_file(&doc, &opts)?);
            let l = base.for_document(&doc)?;
            let req = if output.is_empty() {
                Request::All
            } else {
                Request::Paths(output)
            };
            let bopts = BuildOptions {
                params: param,
                fold: !no_fold,
                ..BuildOptions::default()
            };
            let g = mxjit::ir::build(&l, &doc, &req, &bopts)?;
            if clif {
                match mxjit::codegen::clif_text(&g) {
                    Ok(t) => print!("{t}"),
                    Err(e) => {
                        eprintln!("error: {e}");
                        return Ok(ExitCode::FAILURE);
                    }
                }
            } else {
                print!("{}", mxjit::ir::print(&g));
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
