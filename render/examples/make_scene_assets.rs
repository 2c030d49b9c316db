//! Writes the path tracer scenes' assets into examples/scenes, the same bytes every run:
//!
//! - `torus.obj`: a torus (major radius 1, minor 0.35, 40 x 20 quads split into triangles)
//!   with positions, normals and uvs (u around the ring, v around the tube);
//! - `sky.exr`: a 128 x 64 latitude-longitude sky (linear RGB, float, ZIP compressed): a
//!   blue gradient over a grey-brown ground, with a small warm sun at 35 degrees elevation.
//!
//! Run it with `cargo run --example make_scene_assets`.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;

fn torus_obj() -> String {
    let (nu, nv) = (40usize, 20usize);
    let (big, small) = (1.0f64, 0.35f64);
    let mut s = String::from(
        "# A torus for the mxjit path tracer examples (examples/make_scene_assets.rs).\n",
    );
    for j in 0..=nv {
        for i in 0..=nu {
            let (u, v) = (i as f64 / nu as f64, j as f64 / nv as f64);
            let (a, b) = (2.0 * PI * u, 2.0 * PI * v);
            let r = big + small * b.cos();
            let _ = writeln!(
                s,
                "v {:.5} {:.5} {:.5}",
                r * a.cos(),
                small * b.sin(),
                -r * a.sin()
            );
        }
    }
    for j in 0..=nv {
        for i in 0..=nu {
            let (u, v) = (i as f64 / nu as f64, j as f64 / nv as f64);
            let (a, b) = (2.0 * PI * u, 2.0 * PI * v);
            let _ = writeln!(
                s,
                "vn {:.5} {:.5} {:.5}",
                b.cos() * a.cos(),
                b.sin(),
                -b.cos() * a.sin()
            );
        }
    }
    for j in 0..=nv {
        for i in 0..=nu {
            let _ = writeln!(
                s,
                "vt {:.5} {:.5}",
                i as f64 / nu as f64,
                j as f64 / nv as f64
            );
        }
    }
    let idx = |i: usize, j: usize| j * (nu + 1) + i + 1;
    for j in 0..nv {
        for i in 0..nu {
            let (a, b, c, d) = (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1));
            let _ = writeln!(s, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}");
            let _ = writeln!(s, "f {a}/{a}/{a} {c}/{c}/{c} {d}/{d}/{d}");
        }
    }
    s
}

/// The sky's radiance in direction (elevation `el`, azimuth `az`), radians.
fn sky(el: f64, az: f64) -> [f32; 3] {
    let (sun_el, sun_az) = (35f64.to_radians(), 40f64.to_radians());
    let d = [el.cos() * az.cos(), el.sin(), el.cos() * az.sin()];
    let s = [
        sun_el.cos() * sun_az.cos(),
        sun_el.sin(),
        sun_el.cos() * sun_az.sin(),
    ];
    let cos = d[0] * s[0] + d[1] * s[1] + d[2] * s[2];
    let mut c = if el >= 0.0 {
        let t = el / (PI / 2.0);
        [0.55 - 0.35 * t, 0.7 - 0.3 * t, 1.0 - 0.1 * t]
    } else {
        [0.25, 0.22, 0.2]
    };
    // The sun: a disc of about 4 degrees, and a soft glow around it.
    if cos > (2f64.to_radians()).cos() {
        c = [c[0] + 60.0, c[1] + 50.0, c[2] + 35.0];
    } else {
        let g = cos.max(0.0).powi(64) * 0.8;
        c = [c[0] + g, c[1] + 0.8 * g, c[2] + 0.5 * g];
    }
    c.map(|x| x as f32)
}

fn main() {
    let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/scenes"));
    std::fs::create_dir_all(&dir).expect("examples/scenes");
    std::fs::write(dir.join("torus.obj"), torus_obj()).expect("torus.obj");
    let (w, h) = (128usize, 64usize);
    let px = |x: usize, y: usize| {
        // Row 0 is the top (elevation +90 degrees); column 0 is azimuth 0.
        let el = PI / 2.0 - (y as f64 + 0.5) / h as f64 * PI;
        let az = (x as f64 + 0.5) / w as f64 * 2.0 * PI;
        let c = sky(el, az);
        (c[0], c[1], c[2])
    };
    use exr::prelude::*;
    let layer = Layer::new(
        (w, h),
        LayerAttributes::named("sky"),
        Encoding {
            compression: Compression::ZIP16,
            ..Encoding::default()
        },
        SpecificChannels::rgb(|p: Vec2<usize>| px(p.0, p.1)),
    );
    Image::from_layer(layer)
        .write()
        .to_file(dir.join("sky.exr"))
        .expect("sky.exr");
    println!(
        "wrote {} and {}",
        dir.join("torus.obj").display(),
        dir.join("sky.exr").display()
    );
}
