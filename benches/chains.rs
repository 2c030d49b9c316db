//! Load and check time, and peak memory, of chains of functional nodegraph definitions:
//! N nodedefs, each implemented by a nodegraph that instantiates the previous one (every
//! nodegraph output renderable), plus a top-level instance of the last one fed by a texture
//! coordinate, so the instances are built once with the definitions' defaults and once
//! with the top's binding. `cargo bench --bench chains` prints one row per N.
//!
//! Each N runs in a child process of this binary (peak memory is a process's high-water
//! mark, VmHWM); the row gives the median of 3 runs' time and their largest peak.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use mxjit::front::LoadOptions;
use mxjit::library::Library;

const SIZES: [usize; 5] = [500, 1_000, 2_000, 4_000, 16_000];
const RUNS: usize = 3;

/// The peak resident memory of this process in bytes (Linux; 0 elsewhere).
fn peak_rss() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
        })
        .map_or(0, |kb| kb * 1024)
}

/// The child: writes the chain of `n` definitions, loads and checks it, prints
/// `seconds peak_bytes outputs`.
fn child(n: usize) {
    let dir = std::env::temp_dir().join(format!("mxjit-chains-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("chain{n}.mtlx"));
    std::fs::write(&path, mxjit_cli::synth::nested_doc(n)).unwrap();
    let lib = Library::stdlib();
    let t = Instant::now();
    let s = mxjit::check(Path::new(&path), &lib, &LoadOptions::default()).unwrap();
    let secs = t.elapsed().as_secs_f64();
    println!("{secs} {} {}", peak_rss(), s.outputs);
    let _ = std::fs::remove_dir_all(&dir);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--child") {
        return child(args[i + 1].parse().unwrap());
    }
    // `cargo bench` passes `--bench`; `cargo test --benches` runs this with no `--bench`:
    // then one small size only, as a smoke test.
    let sizes: &[usize] = if args.iter().any(|a| a == "--bench") {
        &SIZES
    } else {
        &SIZES[..1]
    };
    let exe = std::env::current_exe().unwrap();
    println!("chain of N nodegraph definitions: load + check (median of {RUNS}), peak memory");
    println!(
        "{:>8} {:>10} {:>10} {:>12} {:>14}",
        "N", "outputs", "time s", "peak MB", "us per def"
    );
    for &n in sizes {
        let mut times = vec![];
        let mut peak = 0u64;
        let mut outputs = String::new();
        for _ in 0..RUNS {
            let out = Command::new(&exe)
                .args(["--child", &n.to_string()])
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            let text = String::from_utf8(out.stdout).unwrap();
            let f: Vec<&str> = text.split_whitespace().collect();
            times.push(f[0].parse::<f64>().unwrap());
            peak = peak.max(f[1].parse().unwrap());
            outputs = f[2].to_string();
        }
        times.sort_by(f64::total_cmp);
        let t = times[RUNS / 2];
        println!(
            "{n:>8} {outputs:>10} {t:>10.3} {:>12.1} {:>14.1}",
            peak as f64 / 1e6,
            t * 1e6 / n as f64
        );
    }
}
