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
    /// Bake outputs to float RGBA EXR files, one per output, laid out as ../shared/oracle
    /// writes them (OUTDIR/<output with / as __>.exr and an index.json), with its
    /// convention (row 0 at the top, a footprint of one pixel).
    Bake {
        /// Document.
        doc: PathBuf,
        /// Output element path, repeatable (default: every renderable output).
        #[arg(long = "output", value_name = "PATH")]
        output: Vec<String>,
        /// N or WxH.
        #[arg(long, default_value = "512")]
        size: String,
        /// Folder for the images and index.json.
        #[arg(long, default_value = "bake")]
        outdir: PathBuf,
        /// jit, interp or interp64.
        #[arg(long, default_value = "jit")]
        engine: String,
        /// Threads (default: the machine's).
        #[arg(long)]
        threads: Option<usize>,
        #[command(flatten)]
        lib: LibArgs,
    },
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

fn parse_size(s: &str) -> Option<(usize, usize)> {
    let (w, h) = match s.split_once(['x', 'X']) {
        Some((w, h)) => (w.parse().ok()?, h.parse().ok()?),
        None => {
            let n = s.parse().ok()?;
            (n, n)
        }
    };
    (w > 0 && h > 0 && w <= 65536 && h <= 65536).then_some((w, h))
}

fn write_exr(path: &std::path::Path, w: usize, h: usize, px: &[[f32; 4]]) -> Result<(), String> {
    exr::prelude::write_rgba_file(path, w, h, |x, y| {
        let p = px[y * w + x];
        (p[0], p[1], p[2], p[3])
    })
    .map_err(|e| format!("{}: {e}", path.display()))
}

fn json_str(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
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
        Cmd::Bake {
            doc,
            output,
            size,
            outdir,
            engine,
            threads,
            lib,
        } => {
            let Some((w, h)) = parse_size(&size) else {
                eprintln!("error: --size {size}: expected N or WxH (1 to 65536)");
                return Ok(ExitCode::FAILURE);
            };
            let engine = match engine.as_str() {
                "jit" => mxjit::bake::Engine::Jit,
                "interp" => mxjit::bake::Engine::Interp,
                "interp64" => mxjit::bake::Engine::Interp64,
                other => {
                    eprintln!("error: --engine {other}: expected jit, interp or interp64");
                    return Ok(ExitCode::FAILURE);
                }
            };
            let opts = load_options(&lib);
            let base = base_library(&lib, &opts)?;
            let doc = Arc::new(mxjit::front::load_file(&doc, &opts)?);
            let l = base.for_document(&doc)?;
            let paths: Vec<String> = if output.is_empty() {
                mxjit::resolve::renderables(&doc)
                    .into_iter()
                    .map(|r| r.path)
                    .collect()
            } else {
                output
            };
            let store = mxjit::texture::TextureStore::new(mxjit::texture::StoreOptions {
                search_paths: lib.path.clone(),
                ..Default::default()
            });
            let threads = threads
                .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
            let t0 = std::time::Instant::now();
            let baked = mxjit::bake::bake(&doc, &l, &paths, w, h, engine, threads, &store);
            let secs = t0.elapsed().as_secs_f64();
            if let Err(e) = std::fs::create_dir_all(&outdir) {
                eprintln!("error: {}: {e}", outdir.display());
                return Ok(ExitCode::FAILURE);
            }
            let mut index = String::from("{\n");
            let mut failed = false;
            for (i, b) in baked.iter().enumerate() {
                if b.status == "ok" {
                    let f = outdir.join(format!("{}.exr", mxjit::bake::file_stem(&b.name)));
                    if let Err(e) = write_exr(&f, w, h, &b.pixels) {
                        eprintln!("error: {e}");
                        failed = true;
                    }
                } else {
                    eprintln!("{}: {}", b.name, b.status);
                }
                index += &format!(
                    "  {}: {{\"type\": {}, \"status\": {}}}{}\n",
                    json_str(&b.name),
                    json_str(b.ty.name()),
                    json_str(&b.status),
                    if i + 1 < baked.len() { "," } else { "" }
                );
            }
            index += "}\n";
            if let Err(e) = std::fs::write(outdir.join("index.json"), index) {
                eprintln!("error: {e}");
                return Ok(ExitCode::FAILURE);
            }
            for warning in store.warnings() {
                eprintln!("warning: {warning}");
            }
            let ok = baked.iter().filter(|b| b.status == "ok").count();
            println!(
                "{ok}/{} outputs baked at {w} x {h} in {secs:.2} s ({:.1} Mpx/s) to {}",
                baked.len(),
                (ok * w * h) as f64 / secs.max(1e-9) / 1e6,
                outdir.display()
            );
            Ok(if failed {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            })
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
