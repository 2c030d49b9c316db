//! The `mxjit` command line.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use std::io::IsTerminal;

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use mxjit::document::Document;
use mxjit::front::LoadOptions;
use mxjit::ir::{BuildOptions, Request};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit_cli::bake::{BakeOptions, Engine};
use mxjit_cli::images::{parse_size, write_bakes, Format};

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
    Library {
        /// Instead, compile every type variant of every op and print how it lowers
        /// (`nodedef<TAB>op<TAB>lowering`), then the summary line.
        #[arg(long)]
        lowering: bool,
    },
    /// Bake outputs to images, one per output, laid out as ../shared/oracle writes them
    /// (OUTDIR/<output with / as __>.exr and an index.json), with its convention (row 0 at
    /// the top, a footprint of one pixel). Default: every renderable output.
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
        /// exr (float RGBA) or png (8-bit RGBA, colors sRGB-encoded).
        #[arg(long, default_value = "exr")]
        format: String,
        /// jit, jit-none (no Cranelift optimisation), jit-fast (inline approximations of
        /// transcendental functions), interp or interp64.
        #[arg(long, default_value = "jit")]
        engine: String,
        /// Threads (default: one per core).
        #[arg(long)]
        threads: Option<usize>,
        /// The instruction set the JIT compiles for: host (every feature of this CPU) or
        /// baseline (x86-64: SSE2 only). The images are the same bits.
        #[arg(long, default_value = "host")]
        isa: String,
        /// Screen derivatives: quad (differences across 2 x 2 pixel quads, as a GPU and the
        /// reference's bakes have them) or forward (to the next pixel right and down).
        #[arg(long, default_value = "quad")]
        derivatives: String,
        /// Keep the files' colors: no color-space conversion of textures and values (as the
        /// reference oracle, which has no color management).
        #[arg(long)]
        no_color_management: bool,
        /// Texture filter of footprints: ewa (the reference's elliptical weighted average)
        /// or trilinear (cheaper, further from the reference).
        #[arg(long, default_value = "ewa")]
        texture_filter: String,
        #[command(flatten)]
        lib: LibArgs,
    },
    /// Compare the JIT with the f32 and f64 interpreters at random and extreme shading
    /// points: per output the largest absolute, relative and ULP differences (see
    /// `mxjit_cli::diff`). Exit status 1 when an output fails: any difference from the f32
    /// interpreter, or beyond --tol of the f64 one at the random points.
    Diff {
        /// Document.
        doc: PathBuf,
        /// Output element path, repeatable (default: every renderable output).
        #[arg(long = "output", value_name = "PATH")]
        output: Vec<String>,
        /// Random shading points (the fixed extreme points come on top).
        #[arg(long, default_value_t = 1000)]
        points: usize,
        /// Seed of the random points.
        #[arg(long, default_value_t = mxjit_cli::diff::DiffOptions::default().seed)]
        seed: u64,
        /// Largest difference from the f64 interpreter at the random points, relative to
        /// max(1, |f64 value|).
        #[arg(long, default_value_t = mxjit_cli::diff::DiffOptions::default().f64_tol)]
        tol: f64,
        /// Print JSON instead of the table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        lib: LibArgs,
    },
    /// Error against run time: time every evaluation mode of each document's renderable
    /// outputs on one thread over a fixed set of shading points, and measure its error
    /// against the f64 interpreter (see `mxjit_cli::bench`). Prints a table.
    Bench {
        /// Documents (default: benches/graphs/*.mtlx under the current folder, with
        /// examples/materials/textures as a texture search path).
        docs: Vec<PathBuf>,
        /// Modes, comma-separated: interp64, interp32, jit-none, jit, jit-fast, jit-batch,
        /// jit-fast-batch (four points per call in f32x4 vectors), jit-soa (jit-batch on
        /// points kept as arrays, `eval_soa`), jit-trilinear (the
        /// cheaper trilinear texture filter instead of the reference's EWA), jit-bake (the
        /// loop of `mxjit bake` on one thread, the points as a square image; graphs of one
        /// output), rust (the hand-written peers, for the graphs that have one).
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "interp64,interp32,jit-none,jit,jit-fast,jit-batch,jit-fast-batch,jit-soa,jit-trilinear,jit-bake,rust"
        )]
        modes: Vec<String>,
        /// Shading points (the pixels of a square bake).
        #[arg(long, default_value_t = 65_536)]
        points: usize,
        /// Timed runs per mode (after a warm-up run); the median is reported.
        #[arg(long, default_value_t = 5)]
        runs: usize,
        /// Also write the report as JSON to FILE.
        #[arg(long, value_name = "FILE")]
        json: Option<PathBuf>,
        /// Also plot error against run time (log-log, Pareto front per graph) to FILE.svg.
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
        #[command(flatten)]
        lib: LibArgs,
    },
    /// Path-trace a scene file (`mxjit_render::scene` documents the format): each material
    /// an object uses is compiled once and called at every hit; prints what was loaded and
    /// compiled against what the documents hold, and the material closures' share of the
    /// render time. Writes PNG (sRGB) or EXR (linear) by the output's extension.
    Render {
        /// The scene file.
        scene: PathBuf,
        /// Output image (.png or .exr).
        #[arg(short, long, default_value = "render.png")]
        output: PathBuf,
        /// Samples per pixel (overrides the scene's).
        #[arg(long)]
        samples: Option<u32>,
        /// Random seed (overrides the scene's).
        #[arg(long)]
        seed: Option<u64>,
        /// Worker threads (default: one per core).
        #[arg(long)]
        threads: Option<usize>,
        /// Evaluate materials with the f32 interpreter instead of the JIT (slow; the image
        /// is the JIT's bit for bit).
        #[arg(long)]
        interp: bool,
        /// Shade every hit alone; by default the first hits of a tile's camera rays are
        /// shaded together, material by material (four points per call; the same image).
        #[arg(long)]
        per_hit_shading: bool,
        #[command(flatten)]
        lib: LibArgs,
    },
    /// Numerical stability: run a table of stiff and extreme single-node cases through the
    /// f64 and f32 interpreters and the JIT, and the special-value sweep of every nodedef
    /// (see `mxjit_cli::stability`); print a table, the sweep's problems and a last line `N
    /// cases: P pass, F fail, K non-finite where finite expected`. The exit status is 1 when
    /// a case marked stable fails or a sweep point breaks a rule.
    Stability {
        /// The case table.
        #[arg(long, default_value = "tests/stability/cases.tsv")]
        cases: PathBuf,
        /// Print JSON instead of the table.
        #[arg(long)]
        json: bool,
        /// Run only the table, not the special-value sweep over every nodedef.
        #[arg(long)]
        no_sweep: bool,
    },
    /// Edit and evaluate a graph interactively (`help` lists the commands). Reads commands
    /// from a pipe too; then the exit status is 1 if any command failed.
    Repl {
        /// Document to load first.
        doc: Option<PathBuf>,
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
        /// With --clif: the batch function's (four points per call in f32x4 vectors).
        #[arg(long, requires = "clif")]
        batch: bool,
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

/// The REPL's loop: rustyline on a terminal, plain lines from a pipe.
fn repl(mut r: mxjit_cli::repl::Repl, doc: Option<PathBuf>) -> ExitCode {
    let mut failed = false;
    let mut run = |r: &mut mxjit_cli::repl::Repl, line: &str| -> bool {
        let line = line.trim();
        if line == "quit" || line == "exit" {
            return false;
        }
        match r.run_line(line) {
            Ok(s) if s.is_empty() => {}
            Ok(s) => println!("{s}"),
            Err(e) => {
                println!("error: {e}");
                failed = true;
            }
        }
        true
    };
    if let Some(d) = doc {
        run(&mut r, &format!("load {}", d.display()));
    }
    let terminal = std::io::stdin().is_terminal();
    if terminal {
        println!("mxjit repl: help lists the commands, quit (or Ctrl-D) leaves");
        let Ok(mut ed) = rustyline::DefaultEditor::new() else {
            eprintln!("error: cannot open the terminal for line editing");
            return ExitCode::FAILURE;
        };
        while let Ok(line) = ed.readline("mxjit> ") {
            let _ = ed.add_history_entry(line.as_str());
            if !run(&mut r, &line) {
                break;
            }
        }
        ExitCode::SUCCESS
    } else {
        for line in std::io::stdin().lines() {
            let Ok(line) = line else { break };
            if !run(&mut r, &line) {
                break;
            }
        }
        if failed {
            ExitCode::FAILURE
        } else {
            ExitCode::SUCCESS
        }
    }
}

/// A document opened for `bake` and `diff`.
struct Opened {
    doc: Arc<Document>,
    lib: Library,
    /// The paths asked for (default: the renderable elements).
    paths: Vec<String>,
    /// A texture store searching `--path`.
    store: Arc<TextureStore>,
}

fn open(
    doc: &std::path::Path,
    output: Vec<String>,
    lib: &LibArgs,
) -> Result<Opened, mxjit::diag::Error> {
    let opts = load_options(lib);
    let base = base_library(lib, &opts)?;
    let doc = Arc::new(mxjit::front::load_file(doc, &opts)?);
    let l = base.for_document(&doc)?;
    let paths: Vec<String> = if output.is_empty() {
        mxjit::resolve::renderables(&doc)
            .into_iter()
            .map(|r| r.path)
            .collect()
    } else {
        output
    };
    let store = TextureStore::new(StoreOptions {
        search_paths: lib.path.clone(),
        ..Default::default()
    });
    Ok(Opened {
        doc,
        lib: l,
        paths,
        store,
    })
}

fn bench(
    docs: Vec<PathBuf>,
    modes: &[String],
    points: usize,
    runs: usize,
    json: Option<PathBuf>,
    plot: Option<PathBuf>,
    lib: &LibArgs,
) -> Result<ExitCode, mxjit::diag::Error> {
    use mxjit_cli::bench::{BenchOptions, Mode};
    let mut ms = vec![];
    for m in modes {
        match Mode::parse(m.trim()) {
            Some(m) => ms.push(m),
            None => {
                eprintln!("error: --modes {m}: expected interp64, interp32, jit-none, jit, jit-fast, jit-batch, jit-fast-batch, jit-soa, jit-trilinear, jit-bake or rust");
                return Ok(ExitCode::FAILURE);
            }
        }
    }
    if points == 0 || runs == 0 {
        eprintln!("error: --points and --runs must be at least 1");
        return Ok(ExitCode::FAILURE);
    }
    let mut lib = lib.clone();
    // The benchmark set's texture graph reads the example materials' textures, also when
    // it is given explicitly.
    let textures = PathBuf::from("examples/materials/textures");
    if textures.is_dir() {
        lib.path.push(textures);
    }
    let docs = if docs.is_empty() {
        let dir = PathBuf::from("benches/graphs");
        let mut found: Vec<PathBuf> = std::fs::read_dir(&dir)
            .map(|rd| {
                rd.filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|x| x == "mtlx"))
                    .collect()
            })
            .unwrap_or_default();
        found.sort();
        if found.is_empty() {
            eprintln!(
                "error: no documents given and no benches/graphs/*.mtlx under the current folder"
            );
            return Ok(ExitCode::FAILURE);
        }
        found
    } else {
        docs
    };
    let opts = BenchOptions {
        points,
        runs,
        modes: ms,
        ..Default::default()
    };
    let mut results = vec![];
    let mut failed = false;
    for d in &docs {
        let name = d
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let Opened {
            doc, lib: l, store, ..
        } = open(d, vec![], &lib)?;
        eprintln!("{name}: measuring {} modes ...", opts.modes.len());
        match mxjit_cli::bench::bench_document(&name, &doc, &l, &store, &opts) {
            Ok(r) => results.push(r),
            Err(e) => {
                eprintln!("error: {}: {e}", d.display());
                failed = true;
            }
        }
        for warning in store.warnings() {
            eprintln!("warning: {warning}");
        }
    }
    print!("{}", mxjit_cli::bench::table(&results));
    if let Some(path) = json {
        if let Err(e) = std::fs::write(&path, mxjit_cli::bench::json(&results, runs)) {
            eprintln!("error: {}: {e}", path.display());
            failed = true;
        }
    }
    if let Some(path) = plot {
        if let Err(e) = mxjit_cli::plot::error_vs_time(&results, &path) {
            eprintln!("error: {}: {e}", path.display());
            failed = true;
        }
    }
    Ok(if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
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
        Cmd::Library { lowering: false } => {
            for nd in Library::stdlib().nodedefs() {
                println!("{}", mxjit::library::library_line(nd));
            }
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Library { lowering: true } => match mxjit::registry::variants() {
            Ok(v) => {
                use mxjit::registry::{Lowering, Outcome};
                for x in &v {
                    let how = match &x.outcome {
                        Outcome::Lowered(Lowering::Native(f)) => format!("native ({f:?})"),
                        Outcome::Lowered(Lowering::Runtime(sym)) => format!("runtime {sym}"),
                        Outcome::Lowered(Lowering::Expanded) | Outcome::Expanded => {
                            "expanded by the builder".to_string()
                        }
                        Outcome::ContextRead => "context read".to_string(),
                    };
                    println!("{}\t{}\t{how}", x.nodedef, x.op.name());
                }
                println!("{}", mxjit::registry::summary(&v));
                Ok(ExitCode::SUCCESS)
            }
            Err(e) => {
                eprintln!("error: {e}");
                Ok(ExitCode::FAILURE)
            }
        },
        Cmd::Bake {
            doc,
            output,
            size,
            outdir,
            format,
            engine,
            threads,
            isa,
            derivatives,
            no_color_management,
            texture_filter,
            lib,
        } => {
            let trilinear = match texture_filter.as_str() {
                "ewa" => false,
                "trilinear" => true,
                other => {
                    eprintln!("error: --texture-filter {other}: expected ewa or trilinear");
                    return Ok(ExitCode::FAILURE);
                }
            };
            let isa = match isa.as_str() {
                "host" => mxjit::codegen::Isa::Host,
                "baseline" => mxjit::codegen::Isa::Baseline,
                other => {
                    eprintln!("error: --isa {other}: expected host or baseline");
                    return Ok(ExitCode::FAILURE);
                }
            };
            let Some((width, height)) = parse_size(&size) else {
                eprintln!("error: --size {size}: expected N or WxH (1 to 65536)");
                return Ok(ExitCode::FAILURE);
            };
            let Some(engine) = Engine::parse(&engine) else {
                eprintln!("error: --engine {engine}: expected jit, jit-none, jit-fast, interp or interp64");
                return Ok(ExitCode::FAILURE);
            };
            let Some(format) = Format::parse(&format) else {
                eprintln!("error: --format {format}: expected exr or png");
                return Ok(ExitCode::FAILURE);
            };
            let quad = match derivatives.as_str() {
                "quad" => true,
                "forward" => false,
                other => {
                    eprintln!("error: --derivatives {other}: expected quad or forward");
                    return Ok(ExitCode::FAILURE);
                }
            };
            let Opened {
                doc,
                lib: l,
                paths,
                store,
            } = open(&doc, output, &lib)?;
            let store = if trilinear {
                TextureStore::new(StoreOptions {
                    trilinear,
                    ..store.options().clone()
                })
            } else {
                store
            };
            let bopts = BakeOptions {
                width,
                height,
                engine,
                threads: threads.unwrap_or(0),
                quad,
                build: BuildOptions {
                    color_management: !no_color_management,
                    ..Default::default()
                },
                isa,
            };
            let bar = if std::io::stdout().is_terminal() && width * height >= 1 << 16 {
                let bar = ProgressBar::new((paths.len() * height) as u64);
                if let Ok(style) = ProgressStyle::with_template(
                    "{bar:40} {pos}/{len} rows, {elapsed} elapsed, {eta} left",
                ) {
                    bar.set_style(style);
                }
                bar
            } else {
                ProgressBar::hidden()
            };
            let t0 = std::time::Instant::now();
            let bakes =
                mxjit_cli::bake::bake(&doc, &l, &paths, &bopts, &store, &|n| bar.inc(n as u64));
            let secs = t0.elapsed().as_secs_f64();
            bar.finish_and_clear();
            for w in &bakes.warnings {
                eprintln!("{w}");
            }
            let baked = bakes.outputs;
            let errors = write_bakes(&outdir, &baked, width, height, format);
            for b in baked.iter().filter(|b| !b.ok()) {
                eprintln!("{}: {}", b.name, b.status);
            }
            for e in &errors {
                eprintln!("error: {e}");
            }
            for warning in store.warnings() {
                eprintln!("warning: {warning}");
            }
            let ok: Vec<_> = baked.iter().filter(|b| b.ok()).collect();
            let compile_ms: f64 = ok.iter().map(|b| b.compile_ms).sum();
            let eval_s: f64 = ok.iter().map(|b| b.eval_ms).sum::<f64>() / 1e3;
            println!(
                "{}/{} outputs baked at {width} x {height} to {} in {secs:.2} s: compile {compile_ms:.1} ms, evaluation {eval_s:.3} s ({:.2} Mpx/s, {})",
                ok.len(),
                baked.len(),
                outdir.display(),
                (ok.len() * width * height) as f64 / eval_s.max(1e-9) / 1e6,
                match if bopts.threads == 0 {
                    rayon_threads()
                } else {
                    bopts.threads
                } {
                    1 => "1 thread".to_string(),
                    n => format!("{n} threads"),
                },
            );
            Ok(if errors.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            })
        }
        Cmd::Diff {
            doc,
            output,
            points,
            seed,
            tol,
            json,
            lib,
        } => {
            if tol.is_nan() || tol < 0.0 {
                eprintln!("error: --tol {tol}: expected a number >= 0");
                return Ok(ExitCode::FAILURE);
            }
            let Opened {
                doc,
                lib: l,
                paths,
                store,
            } = open(&doc, output, &lib)?;
            let dopts = mxjit_cli::diff::DiffOptions {
                points,
                seed,
                f64_tol: tol,
                ..Default::default()
            };
            let diffs = mxjit_cli::diff::diff(&doc, &l, &paths, &store, &dopts);
            if json {
                print!("{}", mxjit_cli::diff::json(&diffs));
            } else {
                print!("{}", mxjit_cli::diff::table(&diffs));
            }
            for warning in store.warnings() {
                eprintln!("warning: {warning}");
            }
            Ok(if diffs.iter().all(|d| d.pass) {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            })
        }
        Cmd::Bench {
            docs,
            modes,
            points,
            runs,
            json,
            plot,
            lib,
        } => bench(docs, &modes, points, runs, json, plot, &lib),
        Cmd::Render {
            scene,
            output,
            samples,
            seed,
            threads,
            interp,
            per_hit_shading,
            lib,
        } => {
            use mxjit_render::bind::{self, Engine, Materials};
            let opts = load_options(&lib);
            let base = base_library(&lib, &opts)?;
            let engine = if interp { Engine::Interp } else { Engine::Jit };
            let mut materials = Materials::new(base, engine, lib.path.clone());
            let bar = std::io::stderr().is_terminal().then(|| {
                let bar = ProgressBar::new(0);
                if let Ok(style) = ProgressStyle::with_template(
                    "{bar:40} {pos}/{len} tiles, {elapsed} elapsed, {eta} left",
                ) {
                    bar.set_style(style);
                }
                bar
            });
            let progress = |done: usize, all: usize| {
                if let Some(b) = &bar {
                    b.set_length(all as u64);
                    b.set_position(done as u64);
                }
            };
            let ropts = mxjit_render::RenderOptions {
                threads,
                samples,
                seed,
                progress: Some(&progress),
                per_hit_shading,
            };
            let (out, summary) = match bind::render_file(&scene, &mut materials, &ropts) {
                Ok(x) => x,
                Err(e) => {
                    eprintln!("error: {e}");
                    return Ok(ExitCode::FAILURE);
                }
            };
            if let Some(b) = &bar {
                b.finish_and_clear();
            }
            let written = match output.extension().and_then(|e| e.to_str()) {
                Some("exr") => out.write_exr(&output),
                _ => out.write_png(&output),
            };
            if let Err(e) = written {
                eprintln!("error: {e}");
                return Ok(ExitCode::FAILURE);
            }
            println!(
                "rendered {} at {} x {}, {} spp, {} threads, in {:.2} s to {}",
                scene.display(),
                out.width,
                out.height,
                out.stats.samples_per_pixel,
                out.stats.threads,
                out.stats.wall_time.as_secs_f64(),
                output.display()
            );
            println!("{}", bind::summary_line(&summary, &out.stats));
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Stability {
            cases,
            json,
            no_sweep,
        } => {
            let text = match std::fs::read_to_string(&cases) {
                Ok(t) => t,
                Err(e) => {
                    eprintln!("error: {}: {e}", cases.display());
                    return Ok(ExitCode::FAILURE);
                }
            };
            let table = match mxjit_cli::stability::parse(&text, &cases.display().to_string()) {
                Ok(t) => t,
                Err(e) => {
                    eprintln!("error: {e}");
                    return Ok(ExitCode::FAILURE);
                }
            };
            let lib = Library::stdlib();
            let out = mxjit_cli::stability::run(&table, &lib);
            let sweep = if no_sweep {
                None
            } else {
                use mxjit_cli::stability::sweep;
                let rows = match sweep::absorbing_table(sweep::SEMANTICS_MD) {
                    Ok(r) => r,
                    Err(e) => {
                        eprintln!("error: {e}");
                        return Ok(ExitCode::FAILURE);
                    }
                };
                Some(sweep::run(&lib, &rows))
            };
            if json {
                print!("{}", mxjit_cli::stability::json(&out, sweep.as_ref()));
            } else {
                print!("{}", mxjit_cli::stability::table(&out, sweep.as_ref()));
            }
            let bad = out.iter().any(|o| !o.pass && !o.case.unstable)
                || sweep
                    .as_ref()
                    .is_some_and(|s| s.failed_points > 0 || !s.stale_rows.is_empty());
            Ok(if bad {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            })
        }
        Cmd::Repl { doc, lib } => {
            let opts = load_options(&lib);
            let base = base_library(&lib, &opts)?;
            Ok(repl(
                mxjit_cli::repl::Repl::new(base, lib.path.clone()),
                doc,
            ))
        }
        Cmd::Check { docs, lib } => {
            let opts = load_options(&lib);
            let base = base_library(&lib, &opts)?;
            let mut failed = false;
            for d in docs {
                match mxjit::check(&d, &base, &opts) {
                    Ok(s) => {
                        for w in &s.warnings {
                            eprintln!("{w}");
                        }
                        println!(
                            "{}: {} outputs, {} nodes in the document, {} nodes in the IR",
                            d.display(),
                            s.outputs,
                            s.document_nodes,
                            s.ir_nodes
                        )
                    }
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
            batch,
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
                let text = if batch {
                    mxjit::codegen::clif_text_batch(&g)
                } else {
                    mxjit::codegen::clif_text(&g)
                };
                match text {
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
