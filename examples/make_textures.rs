//! Writes the small textures that the example materials (`examples/materials/*.mtlx`) read,
//! into `examples/materials/textures/`:
//!
//! - `pebbles.png`: 128 x 128 sRGB pebbles on sand, tileable (hextiled.mtlx).
//! - `pebbles_height.png`: 128 x 128 8-bit grayscale height of the same pebbles.
//! - `pebbles_normal.png`: 128 x 128 tangent-space normal map of that height (0.5 + 0.5 n).
//! - `marbled_paper.png`: 128 x 128 sRGB marbled paper, tileable (colorcorrect.mtlx).
//!
//! ```text
//! cargo run --example make_textures            # writes the files
//! cargo run --example make_textures -- DIR     # writes them to DIR instead
//! ```
//!
//! Everything is computed with integer hashing and IEEE `+ - * /`, `sqrt` and `floor` only (no
//! library transcendental functions), so the files come out bit-identical on every machine.
//! Every pattern is periodic over the image, so each texture tiles without seams.

use std::path::{Path, PathBuf};

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder};

/// Image side in pixels.
const N: usize = 128;

/// A 32-bit integer hash (lowbias32, by Chris Wellons) of a lattice point and a seed.
fn hash(x: i64, y: i64, seed: u32) -> u32 {
    let mut h = (x as u32)
        .wrapping_mul(0x8da6_b343)
        .wrapping_add((y as u32).wrapping_mul(0xd816_3841))
        .wrapping_add(seed.wrapping_mul(0xcb1a_b31f));
    h ^= h >> 16;
    h = h.wrapping_mul(0x7feb_352d);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846c_a68b);
    h ^= h >> 16;
    h
}

/// A hash mapped to [0, 1).
fn unit(x: i64, y: i64, seed: u32) -> f64 {
    f64::from(hash(x, y, seed) >> 8) / f64::from(1u32 << 24)
}

/// `p` modulo `period` in [0, period).
fn wrap(p: i64, period: i64) -> i64 {
    p.rem_euclid(period)
}

/// Smooth value noise in [0, 1) at (x, y), periodic with `period` lattice cells on each axis.
fn value_noise(x: f64, y: f64, period: i64, seed: u32) -> f64 {
    let (fx, fy) = (x.floor(), y.floor());
    let (ix, iy) = (fx as i64, fy as i64);
    let fade = |t: f64| t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
    let (tx, ty) = (fade(x - fx), fade(y - fy));
    let at = |dx: i64, dy: i64| unit(wrap(ix + dx, period), wrap(iy + dy, period), seed);
    let a = at(0, 0) + (at(1, 0) - at(0, 0)) * tx;
    let b = at(0, 1) + (at(1, 1) - at(0, 1)) * tx;
    a + (b - a) * ty
}

/// Fractal sum of `octaves` value noises in [0, 1); `u`, `v` in [0, 1), `period` cells at the
/// first octave, doubling each octave (so the sum keeps the image's period).
fn fbm(u: f64, v: f64, period: i64, octaves: u32, seed: u32) -> f64 {
    let (mut sum, mut amp, mut norm, mut p) = (0.0, 1.0, 0.0, period);
    for o in 0..octaves {
        let f = p as f64;
        sum += amp * value_noise(u * f, v * f, p, seed.wrapping_add(o * 7919));
        norm += amp;
        amp *= 0.5;
        p *= 2;
    }
    sum / norm
}

/// Nearest and second-nearest feature distances of a periodic jittered grid of `cells` x
/// `cells` points at (u, v) in [0, 1), and the nearest point's cell (for its colour).
fn voronoi(u: f64, v: f64, cells: i64, seed: u32) -> (f64, f64, (i64, i64)) {
    let (x, y) = (u * cells as f64, v * cells as f64);
    let (cx, cy) = (x.floor() as i64, y.floor() as i64);
    let (mut f1, mut f2, mut id) = (f64::MAX, f64::MAX, (0, 0));
    for dy in -2..=2 {
        for dx in -2..=2 {
            let (gx, gy) = (cx + dx, cy + dy);
            let (wx, wy) = (wrap(gx, cells), wrap(gy, cells));
            let px = gx as f64 + 0.1 + 0.8 * unit(wx, wy, seed);
            let py = gy as f64 + 0.1 + 0.8 * unit(wx, wy, seed ^ 0x5bd1_e995);
            let d = ((px - x) * (px - x) + (py - y) * (py - y)).sqrt();
            if d < f1 {
                f2 = f1;
                f1 = d;
                id = (wx, wy);
            } else if d < f2 {
                f2 = d;
            }
        }
    }
    (f1, f2, id)
}

/// `x` clamped to [0, 1].
fn sat(x: f64) -> f64 {
    x.clamp(0.0, 1.0)
}

/// Hermite smoothstep of `x` between `a` and `b`.
fn smooth(a: f64, b: f64, x: f64) -> f64 {
    let t = sat((x - a) / (b - a));
    t * t * (3.0 - 2.0 * t)
}

/// Linear interpolation of colours.
fn lerp3(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
    ]
}

/// A display value in [0, 1] to an 8-bit code.
fn byte(x: f64) -> u8 {
    (sat(x) * 255.0 + 0.5).floor() as u8
}

/// Pebble height in [0, 1] and colour (display values) at (u, v).
fn pebble(u: f64, v: f64) -> (f64, [f64; 3]) {
    // Warp the cell lookup a little so the pebbles are not convex polygons.
    let wu = u + 0.025 * (fbm(u, v, 4, 3, 11) - 0.5);
    let wv = v + 0.025 * (fbm(u, v, 4, 3, 12) - 0.5);
    let (f1, f2, (ix, iy)) = voronoi(wu, wv, 6, 3);
    // Distance to the cell border, in cells: 0 on the border.
    let edge = (f2 - f1) * 0.5;
    // A rounded cap: a circular profile rising from the border.
    let e = sat((edge - 0.03) / 0.3);
    let dome = (e * (2.0 - e)).sqrt();
    let sand = fbm(u, v, 16, 2, 21);
    let grain = fbm(u, v, 8, 3, 31);
    let height = sat(0.12 * sand + 0.88 * dome * (0.9 + 0.1 * grain));
    // Per-pebble colour from a small palette of stones.
    const STONES: [[f64; 3]; 6] = [
        [0.62, 0.58, 0.53],
        [0.47, 0.43, 0.40],
        [0.71, 0.62, 0.49],
        [0.55, 0.47, 0.41],
        [0.36, 0.35, 0.35],
        [0.66, 0.55, 0.45],
    ];
    let k = (hash(ix, iy, 77) % STONES.len() as u32) as usize;
    let tint = 0.85 + 0.3 * unit(ix, iy, 78);
    let stone = STONES[k].map(|c| c * tint * (0.85 + 0.25 * grain) * (0.7 + 0.3 * dome));
    let sand_col = lerp3([0.30, 0.25, 0.19], [0.52, 0.45, 0.35], sand);
    (height, lerp3(sand_col, stone, smooth(0.02, 0.06, edge)))
}

/// Marbled paper (display values) at (u, v): domain-warped bands through a palette.
fn marbled(u: f64, v: f64) -> [f64; 3] {
    let w1 = fbm(u, v, 3, 4, 101);
    let w2 = fbm(u, v, 3, 4, 102);
    let (su, sv) = (u + 0.35 * w1, v + 0.35 * w2);
    let b = fbm(su - su.floor(), sv - sv.floor(), 2, 5, 103);
    // Bands: a triangle wave of the warped noise.
    let t = b * 4.0;
    let t = t - t.floor();
    const PALETTE: [[f64; 3]; 6] = [
        [0.93, 0.89, 0.80],
        [0.16, 0.22, 0.42],
        [0.90, 0.85, 0.74],
        [0.66, 0.27, 0.17],
        [0.92, 0.87, 0.76],
        [0.78, 0.60, 0.30],
    ];
    let x = t * PALETTE.len() as f64;
    let i = x.floor() as usize % PALETTE.len();
    let j = (i + 1) % PALETTE.len();
    let f = smooth(0.8, 1.0, x - x.floor());
    lerp3(PALETTE[i], PALETTE[j], f)
}

fn write_png(path: &Path, data: &[u8], ty: ExtendedColorType) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let enc = PngEncoder::new_with_quality(
        std::io::BufWriter::new(file),
        CompressionType::Best,
        FilterType::Adaptive,
    );
    enc.write_image(data, N as u32, N as u32, ty)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

fn main() -> Result<(), String> {
    let dir = std::env::args().nth(1).map_or_else(
        || {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/examples/materials/textures"
            ))
        },
        PathBuf::from,
    );
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    // Pixel (x, y) is uv ((x + 0.5)/N, 1 - (y + 0.5)/N) as MaterialX maps images (row 0 is the
    // top); the patterns are periodic so the orientation only matters for the normal map.
    let uv = |x: usize, y: usize| {
        (
            (x as f64 + 0.5) / N as f64,
            1.0 - (y as f64 + 0.5) / N as f64,
        )
    };

    let mut height = vec![0.0f64; N * N];
    let mut color = Vec::with_capacity(N * N * 3);
    for y in 0..N {
        for x in 0..N {
            let (u, v) = uv(x, y);
            let (h, c) = pebble(u, v);
            height[y * N + x] = h;
            color.extend(c.map(byte));
        }
    }
    write_png(&dir.join("pebbles.png"), &color, ExtendedColorType::Rgb8)?;
    let gray: Vec<u8> = height.iter().map(|&h| byte(h)).collect();
    write_png(
        &dir.join("pebbles_height.png"),
        &gray,
        ExtendedColorType::L8,
    )?;

    // Normal map: central differences of the height (wrapping), +u right and +v up.
    let strength = 3.0;
    let mut normal = Vec::with_capacity(N * N * 3);
    let h = |x: usize, y: usize| height[(y % N) * N + (x % N)];
    for y in 0..N {
        for x in 0..N {
            let du = (h(x + 1, y) - h(x + N - 1, y)) * 0.5 * strength;
            // Row y + 1 is lower v.
            let dv = (h(x, y + N - 1) - h(x, y + 1)) * 0.5 * strength;
            let (nx, ny, nz) = (-du, -dv, 1.0);
            let len = (nx * nx + ny * ny + nz * nz).sqrt();
            normal.extend([nx / len, ny / len, nz / len].map(|c| byte(0.5 + 0.5 * c)));
        }
    }
    write_png(
        &dir.join("pebbles_normal.png"),
        &normal,
        ExtendedColorType::Rgb8,
    )?;

    let mut paper = Vec::with_capacity(N * N * 3);
    for y in 0..N {
        for x in 0..N {
            let (u, v) = uv(x, y);
            paper.extend(marbled(u, v).map(byte));
        }
    }
    write_png(
        &dir.join("marbled_paper.png"),
        &paper,
        ExtendedColorType::Rgb8,
    )?;
    Ok(())
}
