//! The path tracer's core (`mxjit_render`) with test-only materials: convergence to
//! analytic radiance (a white furnace, a quad light over a floor), unlit surfaces, stochastic
//! opacity, determinism across thread counts and seeds, the scene parser's errors, OBJ
//! meshes and what reaches the shading context, the material loader's calls, image output.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use mxjit::ShadingContext;
use mxjit_render::{
    self, load_scene, RenderOptions, RenderOutput, Scene, SceneError, Shade, SurfaceInputs,
};

/// A constant material.
struct Const(SurfaceInputs);
impl Shade for Const {
    fn shade(&self, _: &ShadingContext) -> SurfaceInputs {
        self.0
    }
}

/// An unlit material that shows its uv: emission (u, v, 0).
struct UvColor;
impl Shade for UvColor {
    fn shade(&self, ctx: &ShadingContext) -> SurfaceInputs {
        let [u, v, _] = ctx.texcoord[0];
        SurfaceInputs {
            emission: [u, v, 0.0],
            unlit: true,
            ..SurfaceInputs::default()
        }
    }
}

/// An unlit black material that records the contexts it is called with.
#[derive(Default)]
struct Probe(Mutex<Vec<ShadingContext>>);
impl Shade for Probe {
    fn shade(&self, ctx: &ShadingContext) -> SurfaceInputs {
        self.0.lock().unwrap().push(ctx.clone());
        SurfaceInputs {
            emission: [0.0; 3],
            unlit: true,
            ..SurfaceInputs::default()
        }
    }
}

fn diffuse(a: f32) -> SurfaceInputs {
    SurfaceInputs {
        base_color: [a; 3],
        metalness: 0.0,
        specular: 0.0,
        ..SurfaceInputs::default()
    }
}

fn unlit(e: [f32; 3]) -> SurfaceInputs {
    SurfaceInputs {
        emission: e,
        unlit: true,
        ..SurfaceInputs::default()
    }
}

/// A fresh directory for one test's files.
fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mxjit_render_core_{}_{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `text` as `dir/name` and returns its path.
fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Loads a scene whose materials (by material name in the document) come from `shaders`;
/// returns the scene and the loader's calls.
fn load_with(
    path: &Path,
    shaders: &HashMap<&str, Arc<dyn Shade>>,
) -> (Result<Scene, SceneError>, Vec<(PathBuf, String)>) {
    let mut calls = vec![];
    let scene = load_scene(path, &mut |doc: &Path, mat: &str| {
        calls.push((doc.to_path_buf(), mat.to_string()));
        shaders
            .get(mat)
            .cloned()
            .ok_or_else(|| format!("no test material '{mat}'"))
    });
    (scene, calls)
}

fn load_ok(path: &Path, shaders: &HashMap<&str, Arc<dyn Shade>>) -> Scene {
    let (s, _) = load_with(path, shaders);
    s.unwrap_or_else(|e| panic!("{e}"))
}

fn shaders(list: Vec<(&'static str, Arc<dyn Shade>)>) -> HashMap<&'static str, Arc<dyn Shade>> {
    list.into_iter().collect()
}

fn render_with(scene: &Scene, threads: usize, seed: Option<u64>) -> RenderOutput {
    mxjit_render::render(
        scene,
        &RenderOptions {
            threads: Some(threads),
            seed,
            ..Default::default()
        },
    )
}

/// A pixel's (column, row).
type Pixel = (usize, usize);

/// Pixels whose whole footprint sees the centered sphere of angular radius `ang` (inside),
/// or misses it (outside), for a square image of `n` pixels with vertical fov `fov`.
fn sphere_pixels(n: usize, fov_deg: f32, ang: f32) -> (Vec<Pixel>, Vec<Pixel>) {
    let t = (fov_deg.to_radians() / 2.0).tan();
    let r_px = ang.tan() / t * n as f32 / 2.0;
    let (mut inside, mut outside) = (vec![], vec![]);
    for y in 0..n {
        for x in 0..n {
            let dx = x as f32 + 0.5 - n as f32 / 2.0;
            let dy = y as f32 + 0.5 - n as f32 / 2.0;
            let r = (dx * dx + dy * dy).sqrt();
            if r + 1.0 < r_px * 0.97 {
                inside.push((x, y));
            } else if r - 1.0 > r_px * 1.03 {
                outside.push((x, y));
            }
        }
    }
    (inside, outside)
}

/// A diffuse sphere of albedo a inside a constant white environment: every ray it
/// reflects escapes (it is convex), so it shows exactly a; the background shows 1.
/// Tolerance for 256 samples per pixel (a pixel's standard deviation is about 0.008):
/// each pixel within 0.05, the mean over the sphere's pixels within 0.003.
fn furnace(env_line: &str, dir: &Path, max_depth: u32) {
    let a = 0.5f32;
    let n = 32;
    let scene = write(
        dir,
        "furnace.txt",
        &format!(
            "camera position 0 0 4 look_at 0 0 0 fov 40 width {n} height {n}\n\
             samples 256\nmax_depth {max_depth}\n{env_line}\n\
             material grey grey.mtlx M_grey\n\
             sphere material grey radius 1\n"
        ),
    );
    let s = load_ok(
        &scene,
        &shaders(vec![("M_grey", Arc::new(Const(diffuse(a))))]),
    );
    let out = render_with(&s, 2, None);
    let (inside, outside) = sphere_pixels(n, 40.0, (1f32 / 4.0).asin());
    assert!(
        inside.len() > 200 && outside.len() > 200,
        "{} {}",
        inside.len(),
        outside.len()
    );
    let mut sum = 0f64;
    let mut worst = 0f32;
    for &(x, y) in &inside {
        let p = out.pixel(x, y);
        for c in p {
            worst = worst.max((c - a).abs());
            assert!((c - a).abs() < 0.05, "pixel ({x}, {y}) = {p:?}, want {a}");
            sum += c as f64;
        }
    }
    let mean = sum / (3 * inside.len()) as f64;
    eprintln!(
        "furnace ({env_line}, max_depth {max_depth}): mean {mean}, worst pixel error {worst}"
    );
    assert!((mean - a as f64).abs() < 0.003, "mean {mean}, want {a}");
    for &(x, y) in &outside {
        let p = out.pixel(x, y);
        for c in p {
            assert!((c - 1.0).abs() < 1e-6, "background ({x}, {y}) = {p:?}");
        }
    }
    assert_eq!(out.stats.nonfinite_samples, 0);
}

#[test]
fn furnace_constant_environment() {
    let dir = temp_dir("furnace_const");
    furnace("environment color 1 1 1", &dir, 8);
    // Convex: one bounce is all there is.
    furnace("environment color 0.5 0.5 0.5 intensity 2", &dir, 1);
}

#[test]
fn furnace_environment_map() {
    let dir = temp_dir("furnace_map");
    // A constant map through the exr reader and the map's importance sampling.
    exr::prelude::write_rgb_file(dir.join("white.exr"), 16, 8, |_, _| {
        (1.0f32, 1.0f32, 1.0f32)
    })
    .unwrap();
    furnace("environment file white.exr rotation 37", &dir, 4);
    // And a Radiance .hdr through image (1.0 is exact in RGBE), scaled by its intensity.
    let file = std::fs::File::create(dir.join("half.hdr")).unwrap();
    image::codecs::hdr::HdrEncoder::new(std::io::BufWriter::new(file))
        .encode(&[image::Rgb([0.5f32; 3]); 12 * 6], 12, 6)
        .unwrap();
    furnace("environment file half.hdr intensity 2", &dir, 4);
}

/// A diffuse floor under a non-uniform environment map (a dim sky, a small bright sun,
/// something else below the horizon): it shows albedo / pi x its irradiance, summed over
/// the upper hemisphere's texels (each texel's cosine-weighted solid angle is exact:
/// dphi (sin^2 theta1 - sin^2 theta0) / 2). Exercises the map's importance sampling and
/// MIS; 256 samples x 256 pixels, the mean within 1 %.
#[test]
fn floor_under_an_environment_map() {
    let dir = temp_dir("env_floor");
    let (w, h) = (32usize, 16usize);
    let texel = |x: usize, y: usize| -> f32 {
        if y >= h / 2 {
            0.3
        } else if (x, y) == (5, 3) {
            200.0
        } else {
            0.5 + 0.02 * x as f32
        }
    };
    exr::prelude::write_rgb_file(dir.join("sky.exr"), w, h, |x, y| {
        let t = texel(x, y);
        (t, t, t)
    })
    .unwrap();
    let mut irradiance = 0f64;
    let pi = std::f64::consts::PI;
    for y in 0..h / 2 {
        let (t0, t1) = (pi * y as f64 / h as f64, pi * (y + 1) as f64 / h as f64);
        let band = (t1.sin().powi(2) - t0.sin().powi(2)) / 2.0 * (2.0 * pi / w as f64);
        for x in 0..w {
            irradiance += texel(x, y) as f64 * band;
        }
    }
    let a = 0.5f64;
    let want = a / pi * irradiance;
    let scene = write(
        &dir,
        "env_floor.txt",
        "camera position 0 0.5 0 look_at 0 0 0 up 0 0 -1 fov 6 width 16 height 16\n\
         samples 256\n\
         environment file sky.exr rotation 45\n\
         material floor floor.mtlx M_floor\n\
         quad material floor size 20 20 rotate 1 0 0 -90\n",
    );
    let s = load_ok(
        &scene,
        &shaders(vec![("M_floor", Arc::new(Const(diffuse(a as f32))))]),
    );
    let out = render_with(&s, 2, None);
    let mean: f64 = out.pixels.iter().map(|p| p[0] as f64).sum::<f64>() / out.pixels.len() as f64;
    eprintln!("floor under a map: mean {mean}, want {want}");
    assert!((mean - want).abs() < 0.01 * want, "got {mean}, want {want}");
}

/// The corner form factor of a point under the corner of an a x b rectangle at height c.
fn corner_form_factor(a: f64, b: f64, c: f64) -> f64 {
    let (x, y) = (a / c, b / c);
    let (sx, sy) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
    (x / sx * (y / sx).atan() + y / sy * (x / sy).atan()) / (2.0 * std::f64::consts::PI)
}

/// A diffuse floor under a square quad light: the floor's center shows albedo x radiance x
/// form factor (light sampling and BSDF sampling combined by MIS; the light absorbs, so
/// there is no interreflection). 256 samples per pixel over a 16 x 16 patch of pixels;
/// the mean within 1.5 %.
#[test]
fn quad_light_over_a_floor() {
    let dir = temp_dir("quad_light");
    let (a, l, s, h) = (0.5f64, 2.0f64, 1.0f64, 1.0f64);
    let want = a * l * 4.0 * corner_form_factor(s, s, h);
    let map = shaders(vec![("M_floor", Arc::new(Const(diffuse(a as f32))))]);
    let mean_of = |light: &str| {
        let scene = write(
            &dir,
            "light.txt",
            &format!(
                "camera position 0 0.5 0 look_at 0 0 0 up 0 0 -1 fov 6 width 16 height 16\n\
                 samples 256\nmax_depth 4\n\
                 material floor floor.mtlx M_floor\n\
                 quad material floor size 20 20 rotate 1 0 0 -90\n\
                 {light}\n"
            ),
        );
        let out = render_with(&load_ok(&scene, &map), 2, None);
        let sum: f64 = out.pixels.iter().map(|p| p[1] as f64).sum();
        let mean = sum / out.pixels.len() as f64;
        eprintln!("quad light ({light}): mean {mean}");
        mean
    };
    eprintln!("quad light: want {want}");
    let down = mean_of("light quad size 2 2 radiance 2 2 2 rotate 1 0 0 90 translate 0 1 0");
    assert!(
        (down - want).abs() < 0.015 * want,
        "got {down}, want {want}"
    );
    // Facing away from the floor: dark; two-sided: lit again.
    let up = mean_of("light quad size 2 2 radiance 2 2 2 rotate 1 0 0 -90 translate 0 1 0");
    assert_eq!(up, 0.0);
    let both =
        mean_of("light quad size 2 2 radiance 2 2 2 two_sided rotate 1 0 0 -90 translate 0 1 0");
    assert!(
        (both - want).abs() < 0.015 * want,
        "got {both}, want {want}"
    );
}

/// An unlit surface shows exactly its emission: no lights, no environment, no BSDF.
#[test]
fn unlit_is_exactly_its_emission() {
    let dir = temp_dir("unlit");
    let e = [0.3f32, 0.7, 0.11];
    let scene = write(
        &dir,
        "unlit.txt",
        "camera position 0 0 2 look_at 0 0 0 fov 40 width 24 height 20\n\
         samples 5\n\
         environment color 5 5 5\n\
         material flat flat.mtlx M_flat\n\
         quad material flat size 10 10\n\
         light quad size 1 1 radiance 50 50 50 rotate 1 0 0 180 translate 0 0 3\n",
    );
    let s = load_ok(
        &scene,
        &shaders(vec![("M_flat", Arc::new(Const(unlit(e))))]),
    );
    let out = render_with(&s, 2, None);
    for (i, p) in out.pixels.iter().enumerate() {
        assert_eq!(*p, e, "pixel {i}");
    }
    // Camera rays only: one call per sample.
    assert_eq!(out.stats.shade_calls, 24 * 20 * 5);
}

/// A ray passes a surface of opacity o with probability 1 - o: an unlit white quad of
/// opacity 0.3 before a black background averages 0.3 (64 samples x 256 pixels: the
/// mean within 0.01).
#[test]
fn stochastic_opacity() {
    let dir = temp_dir("opacity");
    let scene = write(
        &dir,
        "opacity.txt",
        "camera position 0 0 2 look_at 0 0 0 fov 40 width 16 height 16\n\
         samples 64\n\
         material veil veil.mtlx M_veil\n\
         quad material veil size 10 10\n",
    );
    let veil = SurfaceInputs {
        opacity: 0.3,
        ..unlit([1.0; 3])
    };
    let s = load_ok(&scene, &shaders(vec![("M_veil", Arc::new(Const(veil)))]));
    let out = render_with(&s, 2, None);
    let mean: f64 = out.pixels.iter().map(|p| p[0] as f64).sum::<f64>() / out.pixels.len() as f64;
    assert!((mean - 0.3).abs() < 0.01, "mean {mean}");
}

/// A scene with every feature: spheres, a floor, a mesh, a light, an environment map,
/// a semi-transparent and a glossy material.
fn busy_scene(dir: &Path) -> PathBuf {
    exr::prelude::write_rgb_file(dir.join("sky.exr"), 16, 8, |x, y| {
        (0.2 + x as f32 * 0.05, 0.3 + y as f32 * 0.1, 0.8f32)
    })
    .unwrap();
    write(
        dir,
        "tri.obj",
        "v -1 0 0\nv 1 0 0\nv 0 1.5 0\nvt 0 0\nvt 1 0\nvt 0.5 1\nf 1/1 2/2 3/3\n",
    );
    write(
        dir,
        "busy.txt",
        "camera position 0 1 4 look_at 0 0.5 0 fov 45 width 40 height 24\n\
         samples 4\nseed 3\nmax_depth 6\n\
         environment file sky.exr intensity 0.5 rotation 20\n\
         material floor d.mtlx M_floor\n\
         material glossy d.mtlx M_glossy\n\
         material veil d.mtlx M_veil\n\
         quad material floor size 8 8 rotate 1 0 0 -90\n\
         sphere material glossy radius 0.5 translate -0.8 0.5 0\n\
         sphere material veil radius 0.4 scale 1 1.5 1 translate 0.8 0.6 0.3\n\
         mesh material floor file tri.obj rotate 0 1 0 20 translate 0 0 -1\n\
         light quad size 1 1 radiance 6 6 6 rotate 1 0 0 90 translate 0 2.5 0\n",
    )
}

fn busy_shaders() -> HashMap<&'static str, Arc<dyn Shade>> {
    shaders(vec![
        ("M_floor", Arc::new(Const(diffuse(0.6)))),
        (
            "M_glossy",
            Arc::new(Const(SurfaceInputs {
                base_color: [0.9, 0.6, 0.2],
                metalness: 1.0,
                roughness: 0.3,
                ..SurfaceInputs::default()
            })),
        ),
        (
            "M_veil",
            Arc::new(Const(SurfaceInputs {
                base_color: [0.2, 0.4, 0.8],
                opacity: 0.5,
                emission: [0.1, 0.0, 0.0],
                ..SurfaceInputs::default()
            })),
        ),
    ])
}

/// Bit-identical for 1 and 2 threads and for the same seed; different for another seed.
#[test]
fn deterministic_across_threads_and_seeds() {
    let dir = temp_dir("determinism");
    let s = load_ok(&busy_scene(&dir), &busy_shaders());
    let a = render_with(&s, 1, None);
    let b = render_with(&s, 2, None);
    let c = render_with(&s, 2, Some(3));
    let d = render_with(&s, 2, Some(4));
    assert_eq!(a.stats.threads, 1);
    assert_eq!(b.stats.threads, 2);
    let bits = |o: &RenderOutput| -> Vec<[u32; 3]> {
        o.pixels.iter().map(|p| p.map(f32::to_bits)).collect()
    };
    assert_eq!(bits(&a), bits(&b), "1 vs 2 threads");
    assert_eq!(bits(&a), bits(&c), "the scene's seed 3 given explicitly");
    assert_ne!(bits(&a), bits(&d), "another seed");
    assert_eq!(a.stats.shade_calls, b.stats.shade_calls);
    assert!(a.stats.shade_calls > 0);
    assert_eq!(a.stats.nonfinite_samples, 0);
    // Something was lit, and the image is finite and non-negative.
    assert!(a
        .pixels
        .iter()
        .all(|p| p.iter().all(|c| c.is_finite() && *c >= 0.0)));
    assert!(a.pixels.iter().any(|p| p[0] > 0.05));
}

/// The progress callback sees every tile; an override of the samples applies.
#[test]
fn progress_and_sample_override() {
    let dir = temp_dir("progress");
    let s = load_ok(&busy_scene(&dir), &busy_shaders());
    let calls = AtomicUsize::new(0);
    let last = Mutex::new((0, 0));
    let progress = |done: usize, total: usize| {
        calls.fetch_add(1, Ordering::Relaxed);
        let mut l = last.lock().unwrap();
        if done > l.0 {
            *l = (done, total);
        }
    };
    let out = mxjit_render::render(
        &s,
        &RenderOptions {
            threads: Some(2),
            samples: Some(1),
            progress: Some(&progress),
            ..Default::default()
        },
    );
    // 40 x 24 pixels in 16 x 16 tiles: 3 x 2.
    assert_eq!(calls.load(Ordering::Relaxed), 6);
    assert_eq!(*last.lock().unwrap(), (6, 6));
    assert_eq!(out.stats.samples_per_pixel, 1);
    assert_eq!((out.width, out.height, out.pixels.len()), (40, 24, 960));
}

/// Loads `text` as a scene file and returns its error.
fn scene_error(dir: &Path, text: &str) -> SceneError {
    let p = write(dir, "bad.txt", text);
    let map = shaders(vec![("M_grey", Arc::new(Const(diffuse(0.5))))]);
    match load_with(&p, &map) {
        (Ok(_), _) => panic!("no error for:\n{text}"),
        (Err(e), _) => e,
    }
}

#[test]
fn parser_reports_file_line_column() {
    let dir = temp_dir("parser");
    let cam = "camera position 0 0 5 look_at 0 0 0\nmaterial grey g.mtlx M_grey\n";
    let file = dir.join("bad.txt");
    let cases: &[(&str, usize, usize, &str, &str)] = &[
        // (text after the camera and material lines, line, column, statement, message part)
        (
            "sphere material grey radius x",
            3,
            29,
            "sphere",
            "expected a number, found 'x'",
        ),
        ("sphre material grey", 3, 1, "", "unknown statement 'sphre'"),
        (
            "  sphere material grey radius 1 bogus 3",
            3,
            33,
            "sphere",
            "unknown option 'bogus'",
        ),
        (
            "sphere material nope",
            3,
            17,
            "sphere",
            "unknown material 'nope'",
        ),
        ("sphere radius 2", 3, 1, "sphere", "needs 'material NAME'"),
        (
            "light quad size 1 1 radiance 1 1",
            3,
            33,
            "light",
            "'radiance' needs 3 numbers",
        ),
        (
            "light disk radiance 1 1 1",
            3,
            7,
            "light",
            "unknown light shape 'disk'",
        ),
        (
            "mesh material grey file \"no such.obj\"",
            3,
            25,
            "mesh",
            "cannot open",
        ),
        ("samples 0", 3, 9, "samples", "at least 1"),
        ("samples 4 4", 3, 11, "samples", "one integer"),
        (
            "quad material grey rotate 0 0 0 45",
            3,
            20,
            "quad",
            "nonzero axis",
        ),
        (
            "sphere material grey scale 0",
            3,
            22,
            "sphere",
            "nonzero factors",
        ),
        (
            "sphere material grey radius 1 radius 2",
            3,
            31,
            "sphere",
            "'radius' given twice",
        ),
        (
            "camera position 1 1 1 look_at 0 0 0",
            3,
            1,
            "camera",
            "given twice (first at line 1)",
        ),
        (
            "environment file \"missing.hdr\"",
            3,
            18,
            "environment",
            "cannot load",
        ),
        (
            "environment color 1 1 1 file x.exr",
            3,
            30,
            "environment",
            "not both",
        ),
        (
            "material grey g.mtlx M_other",
            3,
            10,
            "material",
            "declared twice (first at line 2)",
        ),
        (
            "sphere material \"grey",
            3,
            17,
            "",
            "unterminated quoted string",
        ),
        (
            "material m2 g.mtlx",
            3,
            19,
            "material",
            "expected 'material NAME DOCUMENT MATERIAL'",
        ),
    ];
    for &(text, line, column, statement, msg) in cases {
        let e = scene_error(&dir, &format!("{cam}{text}\n"));
        let case = format!("{text:?}: {e}");
        assert_eq!(e.file, file, "{case}");
        assert_eq!((e.line, e.column), (line, column), "{case}");
        assert_eq!(e.statement, statement, "{case}");
        assert!(e.message.contains(msg), "{case}");
        let shown = e.to_string();
        let prefix = format!("{}:{line}:{column}: ", file.display());
        assert!(shown.starts_with(&prefix), "{shown}");
        if !statement.is_empty() {
            assert!(shown.contains(&format!(": {statement}: ")), "{shown}");
        }
    }
    // The camera's own errors.
    let e = scene_error(&dir, "camera position 0 0 5\n");
    assert_eq!(
        (e.line, e.column, e.statement.as_str()),
        (1, 1, "camera"),
        "{e}"
    );
    assert!(e.message.contains("look_at"), "{e}");
    let e = scene_error(&dir, "camera position 0 0 5 look_at 0 0 0 fov 200\n");
    assert_eq!((e.line, e.column), (1, 41), "{e}");
    // The file as a whole.
    let e = scene_error(&dir, "material grey g.mtlx M_grey\nsphere material grey\n");
    assert_eq!((e.line, e.column), (0, 0), "{e}");
    assert!(e.to_string().contains("no 'camera' statement"), "{e}");
    let e = load_scene(&dir.join("absent.txt"), &mut |_: &Path, _: &str| {
        Err::<Arc<dyn Shade>, String>("never called".into())
    })
    .unwrap_err();
    assert!(e.to_string().contains("cannot read the scene"), "{e}");
}

/// A loader error names the material statement; the parser never panics on junk.
#[test]
fn loader_errors_and_junk() {
    let dir = temp_dir("loader_errors");
    let e = scene_error(
        &dir,
        "camera position 0 0 5 look_at 0 0 0\n\
         # comment line\n\
         material odd odd.mtlx M_unknown   # trailing comment\n\
         sphere material odd\n",
    );
    assert_eq!(
        (e.line, e.column, e.statement.as_str()),
        (3, 14, "material"),
        "{e}"
    );
    assert!(e.message.contains("no test material 'M_unknown'"), "{e}");
    for junk in [
        "\u{0}\u{1}\u{2}",
        "camera position",
        "camera position 0 0 5 look_at 0 0 0 width -3",
        "camera position 0 0 5 look_at 0 0 5",
        "camera position 0 0 5 look_at 0 0 0 up 0 0 1",
        "camera position 0 0 5 look_at 0 0 0 width 99999999999999999999",
        "camera position nan 0 5 look_at 0 0 0",
        "camera position 1e39 0 5 look_at 0 0 0",
        "\"",
        "light quad radiance 1 1 1 two_sided two_sided",
        "sphere material grey translate 1 2",
        "sphere material grey rotate 1 2 3",
        "max_depth 99999999",
        "environment",
        "environment color 1 1 1 rotation 3",
        "environment color 1 1 -1",
        "environment file",
        "é sphere",
    ] {
        let p = write(&dir, "junk.txt", junk);
        let e = load_scene(&p, &mut |_: &Path, _: &str| {
            Ok::<Arc<dyn Shade>, String>(Arc::new(Const(diffuse(0.5))))
        })
        .expect_err(junk);
        assert!(e.line <= 1 && !e.message.is_empty(), "{junk:?}: {e}");
    }
}

/// An OBJ quad of two triangles: its uv reaches the material (an unlit material showing
/// uv renders the uv of each pixel's center: the quad is parallel to the image plane, so
/// uv is linear in the film position and the jittered samples average to the center's;
/// 64 samples of a pixel 0.023 wide in u: their mean is within 0.006 of the center's).
#[test]
fn obj_mesh_uv_reaches_the_material() {
    let dir = temp_dir("obj_uv");
    write(
        &dir,
        "quad.obj",
        "# a 2 x 2 quad at z = 0\n\
         v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n\
         vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
         vn 0 0 1\n\
         f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n",
    );
    let (w, h, d, fov) = (32usize, 24usize, 2.0f32, 40.0f32);
    let scene = write(
        &dir,
        "obj.txt",
        &format!(
            "camera position 0 0 {d} look_at 0 0 0 fov {fov} width {w} height {h}\n\
             samples 64\n\
             material uv uv.mtlx M_uv\n\
             mesh material uv file quad.obj\n"
        ),
    );
    let s = load_ok(&scene, &shaders(vec![("M_uv", Arc::new(UvColor))]));
    assert_eq!((s.object_count(), s.primitive_count()), (1, 2));
    let out = render_with(&s, 2, None);
    let t = (fov.to_radians() / 2.0).tan();
    let aspect = w as f32 / h as f32;
    for y in 0..h {
        for x in 0..w {
            let sx = (2.0 * (x as f32 + 0.5) / w as f32 - 1.0) * t * aspect;
            let sy = (1.0 - 2.0 * (y as f32 + 0.5) / h as f32) * t;
            let (u, v) = ((sx * d + 1.0) / 2.0, (sy * d + 1.0) / 2.0);
            let p = out.pixel(x, y);
            assert!(
                (p[0] - u).abs() < 0.006 && (p[1] - v).abs() < 0.006 && p[2] == 0.0,
                "pixel ({x}, {y}) = {p:?}, want uv ({u}, {v})"
            );
        }
    }
}

fn close(a: [f32; 3], b: [f32; 3], tol: f32) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

fn row_mul(p: [f32; 3], m: &[f32; 16]) -> [f32; 3] {
    let mut r = [0f32; 3];
    for (j, rj) in r.iter_mut().enumerate() {
        *rj = p[0] * m[j] + p[1] * m[4 + j] + p[2] * m[8 + j] + m[12 + j];
    }
    r
}

/// What reaches the shading context on a transformed OBJ quad: positions in both spaces
/// with the matrices that relate them, the frame of its uvs, uv from the position, and the
/// footprint of one pixel (du/dx and dv/dy of a plane parallel to the film).
#[test]
fn mesh_shading_context() {
    let dir = temp_dir("mesh_ctx");
    write(
        &dir,
        "quad.obj",
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
         f 1/1 2/2 3/3 4/4\n",
    );
    let (w, h, fov) = (16usize, 16usize, 30.0f32);
    let scene = write(
        &dir,
        "ctx.txt",
        &format!(
            "camera position 0.5 0 3 look_at 0.5 0 0 fov {fov} width {w} height {h}\n\
             samples 2\n\
             material probe p.mtlx M_probe\n\
             mesh material probe file quad.obj scale 2 translate 0.5 0 0\n"
        ),
    );
    let probe = Arc::new(Probe::default());
    let s = load_ok(&scene, &shaders(vec![("M_probe", probe.clone())]));
    assert_eq!(s.primitive_count(), 2, "the quad face is triangulated");
    render_with(&s, 2, None);
    let ctxs = probe.0.lock().unwrap();
    assert_eq!(ctxs.len(), w * h * 2);
    // One pixel spans 2 tan(fov/2) * 3 / h world units; uv spans 4 world units.
    let px = 2.0 * (fov.to_radians() / 2.0).tan() * 3.0 / h as f32;
    for c in ctxs.iter() {
        let pw = c.position_world;
        assert!(pw[2].abs() < 1e-5, "{pw:?}");
        assert!(close(
            row_mul(c.position_object, &c.object_to_world),
            pw,
            1e-5
        ));
        assert!(close(
            row_mul(pw, &c.world_to_object),
            c.position_object,
            1e-5
        ));
        let want_obj = [(pw[0] - 0.5) / 2.0, pw[1] / 2.0, 0.0];
        assert!(close(c.position_object, want_obj, 1e-5), "{c:?}");
        let [u, v, _] = c.texcoord[0];
        assert!(close(
            [u, v, 0.0],
            [(want_obj[0] + 1.0) / 2.0, (want_obj[1] + 1.0) / 2.0, 0.0],
            1e-5
        ));
        assert!(close(c.normal_world, [0.0, 0.0, 1.0], 1e-6), "{c:?}");
        assert!(close(c.normal_object, [0.0, 0.0, 1.0], 1e-6), "{c:?}");
        assert!(close(c.tangent_world, [1.0, 0.0, 0.0], 1e-5), "{c:?}");
        assert!(close(c.bitangent_world, [0.0, 1.0, 0.0], 1e-5), "{c:?}");
        assert!(close(c.tangent_object, [1.0, 0.0, 0.0], 1e-5), "{c:?}");
        assert!(close(c.bitangent_object, [0.0, 1.0, 0.0], 1e-5), "{c:?}");
        assert_eq!((c.frame, c.time), (0.0, 0.0));
        // Screen y grows downward: dv/dy < 0.
        let f = c.footprint;
        let want = [px / 4.0, 0.0, 0.0, -px / 4.0];
        for k in 0..4 {
            assert!(
                (f[k] - want[k]).abs() < 2e-3 * px,
                "footprint {f:?}, want {want:?}"
            );
        }
        let [dox, doy, dwx, dwy] = c.position_derivs;
        assert!(
            close(dwx, [px, 0.0, 0.0], 2e-3 * px),
            "{:?}",
            c.position_derivs
        );
        assert!(
            close(dwy, [0.0, -px, 0.0], 2e-3 * px),
            "{:?}",
            c.position_derivs
        );
        assert!(
            close(dox, [px / 2.0, 0.0, 0.0], 2e-3 * px),
            "{:?}",
            c.position_derivs
        );
        assert!(
            close(doy, [0.0, -px / 2.0, 0.0], 2e-3 * px),
            "{:?}",
            c.position_derivs
        );
    }
}

/// What reaches the shading context on a transformed sphere: object position on the
/// sphere, the outward normal, the +phi tangent, uv from the object position.
#[test]
fn sphere_shading_context() {
    let dir = temp_dir("sphere_ctx");
    let scene = write(
        &dir,
        "sphere.txt",
        "camera position 0 0 6 look_at 0 0 0 fov 30 width 16 height 16\n\
         samples 1\n\
         material probe p.mtlx M_probe\n\
         sphere material probe radius 0.5 scale 2 rotate 0 1 0 90 translate 0.1 0.2 -0.3\n",
    );
    let probe = Arc::new(Probe::default());
    let s = load_ok(&scene, &shaders(vec![("M_probe", probe.clone())]));
    render_with(&s, 1, None);
    let ctxs = probe.0.lock().unwrap();
    assert!(ctxs.len() > 50, "{}", ctxs.len());
    let center = [0.1f32, 0.2, -0.3];
    let norm = |v: [f32; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let dot = |a: [f32; 3], b: [f32; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    for c in ctxs.iter() {
        let po = c.position_object;
        assert!((norm(po) - 0.5).abs() < 1e-5, "{po:?}");
        assert!(close(
            row_mul(po, &c.object_to_world),
            c.position_world,
            1e-5
        ));
        let rel = [
            c.position_world[0] - center[0],
            c.position_world[1] - center[1],
            c.position_world[2] - center[2],
        ];
        assert!((norm(rel) - 1.0).abs() < 1e-5);
        assert!(close(c.normal_world, rel, 1e-5), "{c:?}");
        assert!(close(c.normal_object, po.map(|x| x * 2.0), 1e-5), "{c:?}");
        // The tangent is dP/dphi: (z, 0, -x) in object space.
        let phi_dir = [po[2], 0.0, -po[0]];
        let want_t = phi_dir.map(|x| x / norm(phi_dir));
        assert!(close(c.tangent_object, want_t, 1e-4), "{c:?}");
        assert!(dot(c.tangent_world, c.normal_world).abs() < 1e-5);
        assert!(dot(c.bitangent_world, c.normal_world).abs() < 1e-5);
        assert!(dot(c.bitangent_world, c.tangent_world).abs() < 1e-5);
        // Bitangent toward +v (the top pole).
        assert!(c.bitangent_object[1] >= -1e-6, "{c:?}");
        let mut phi = (-po[2]).atan2(po[0]);
        if phi < 0.0 {
            phi += 2.0 * std::f32::consts::PI;
        }
        let theta = (-po[1] / 0.5).clamp(-1.0, 1.0).acos();
        let [u, v, _] = c.texcoord[0];
        let du = (u - phi / (2.0 * std::f32::consts::PI)).abs();
        assert!(du.min(1.0 - du) < 1e-5 && (v - theta / std::f32::consts::PI).abs() < 1e-5);
        assert!(c.footprint.iter().any(|x| *x != 0.0), "{c:?}");
    }
}

/// The loader is called once per distinct (document, material) pair that an object uses,
/// with the document resolved against the scene's folder; declared but unused materials
/// are never loaded.
#[test]
fn unused_materials_are_never_loaded() {
    let dir = temp_dir("unused");
    let scene = write(
        &dir,
        "materials.txt",
        "camera position 0 0 5 look_at 0 0 0 width 16 height 16\n\
         samples 1\n\
         sphere material b radius 0.5 translate 1 0 0\n\
         material a docs/lib.mtlx M_a\n\
         material b docs/lib.mtlx M_b\n\
         material b_again docs/lib.mtlx M_b\n\
         material unused docs/lib.mtlx M_unused\n\
         material unused_file missing/nowhere.mtlx M_x\n\
         sphere material a radius 0.5 translate -1 0 0\n\
         sphere material b_again radius 0.5\n\
         quad material a size 0.2 0.2 translate 0 1 0\n\
         light quad radiance 1 1 1 translate 0 0 3\n",
    );
    let map = shaders(vec![
        ("M_a", Arc::new(Const(diffuse(0.2)))),
        ("M_b", Arc::new(Const(diffuse(0.4)))),
    ]);
    let (s, calls) = load_with(&scene, &map);
    let s = s.unwrap_or_else(|e| panic!("{e}"));
    let doc = dir.join("docs/lib.mtlx");
    assert_eq!(
        calls,
        vec![
            (doc.clone(), "M_b".to_string()),
            (doc.clone(), "M_a".to_string())
        ]
    );
    let m = s.materials();
    assert_eq!(m.len(), 2);
    assert_eq!(
        (m[0].names.clone(), m[0].material.as_str()),
        (vec!["b".to_string(), "b_again".to_string()], "M_b")
    );
    assert_eq!(
        (m[1].names.clone(), m[1].document.clone()),
        (vec!["a".to_string()], doc)
    );
    assert_eq!((s.object_count(), s.light_count()), (4, 1));
}

/// The outputs: EXR keeps the linear floats, PNG is sRGB-encoded and clamped.
#[test]
fn image_outputs() {
    let dir = temp_dir("outputs");
    let out = RenderOutput {
        width: 3,
        height: 2,
        pixels: vec![
            [0.0, 0.5, 1.0],
            [2.0, -1.0, 0.18],
            [0.25, 0.75, 0.0031],
            [1e-4, 0.9, 0.3],
            [f32::NAN, 0.0, 0.0],
            [0.04, 0.6, 10.0],
        ],
        stats: Default::default(),
    };
    let exr_path = dir.join("out.exr");
    out.write_exr(&exr_path).unwrap();
    use exr::prelude::*;
    let img = read_first_rgba_layer_from_file(
        &exr_path,
        |res: Vec2<usize>, _| vec![[0f32; 3]; res.0 * res.1],
        |px: &mut Vec<[f32; 3]>, pos: Vec2<usize>, (r, g, b, _a): (f32, f32, f32, f32)| {
            px[pos.1 * 3 + pos.0] = [r, g, b];
        },
    )
    .unwrap();
    let got = &img.layer_data.channel_data.pixels;
    for (a, b) in got.iter().zip(&out.pixels) {
        for k in 0..3 {
            assert!(
                a[k] == b[k] || (a[k].is_nan() && b[k].is_nan()),
                "{a:?} vs {b:?}"
            );
        }
    }
    let png_path = dir.join("out.png");
    out.write_png(&png_path).unwrap();
    let png = image::open(&png_path).unwrap().into_rgb8();
    assert_eq!(png.dimensions(), (3, 2));
    let encode = |x: f32| {
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        let s = if x <= 0.0031308 {
            12.92 * x
        } else {
            1.055 * x.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0).round() as u8
    };
    for (i, p) in png.pixels().enumerate() {
        let want = out.pixels[i].map(encode);
        assert_eq!(p.0, want, "pixel {i}");
    }
    assert_eq!(png.get_pixel(0, 0).0, [0, 188, 255]);
}
