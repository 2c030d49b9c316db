//! Reading golden bakes: EXR pixels, the tolerance table, the relative error.

use std::collections::HashMap;
use std::path::Path;

/// The pixels of an RGBA EXR (rows top to bottom) and its width.
pub fn read_exr(path: &Path) -> Result<(usize, Vec<[f32; 4]>), String> {
    let img = exr::prelude::read_first_rgba_layer_from_file(
        path,
        |res, _| (res.width(), vec![[0f32; 4]; res.width() * res.height()]),
        |(w, px), pos, (r, g, b, a): (f32, f32, f32, f32)| {
            px[pos.y() * *w + pos.x()] = [r, g, b, a]
        },
    )
    .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(img.layer_data.channel_data.pixels)
}

/// Every op's node category -> (its registry tolerance class, the class's tolerance in
/// tests/probes/tolerances.tsv).
pub fn read_tolerances(path: &Path) -> HashMap<String, (String, f64)> {
    let text = std::fs::read_to_string(path).expect("tests/probes/tolerances.tsv");
    let mut class = HashMap::new();
    for l in text
        .lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
    {
        let f: Vec<&str> = l.split('\t').collect();
        let tol: f64 = f[1].parse().expect("tolerance");
        class.insert(f[0].to_string(), tol);
    }
    // Every op's class is its registry entry.
    mxjit::ops::Op::ALL
        .iter()
        .map(|op| {
            let c = op.info().tolerance.name();
            let tol = *class
                .get(c)
                .unwrap_or_else(|| panic!("tolerances.tsv has no class {c}"));
            (op.name().to_string(), (c.to_string(), tol))
        })
        .collect()
}

/// |got - ref| / max(1, |ref|), with NaN equal only to NaN and infinities only to themselves.
pub fn rel_err(got: f64, reference: f64) -> f64 {
    if reference.is_nan() || got.is_nan() {
        if reference.is_nan() && got.is_nan() {
            0.0
        } else {
            f64::INFINITY
        }
    } else if reference.is_infinite() || got.is_infinite() {
        if got == reference {
            0.0
        } else {
            f64::INFINITY
        }
    } else {
        (got - reference).abs() / reference.abs().max(1.0)
    }
}

/// For each 4 x 4 pixel block (aligned to multiples of 4; row-major, `size / 4` per row) of
/// a `size` x `size` bake, whether one of its 2 x 2 quads has pixels in different hex tiles
/// of hextiledimage / hextilednormalmap at the nodedef defaults (`hextile_coord(...)
/// .rotations` differ). llvmpipe takes the footprint from the quad's coordinate
/// differences, ignoring textureGrad's gradients, and (as measured at 32 x 32:
/// masking 2 x 2 quads leaves errors up to 0.39, masking the 4 x 4 blocks leaves 5e-3)
/// applies one footprint per 4 x 4 block; so it samples a coarse mip level there, where
/// mxjit uses the gradients the shader passes.
pub fn hex_seam_blocks(size: usize) -> Vec<bool> {
    use mxjit_runtime::texture::hextile::hextile_coord;
    let tiles = |c: usize, r: usize| {
        let u = (c as f32 + 0.5) / size as f32;
        let v = 1.0 - (r as f32 + 0.5) / size as f32;
        let z = [0.0f32; 2];
        let t = hextile_coord(
            [u, 1.0 - v],
            z,
            z,
            1.0,
            [0.0, 360.0],
            1.0,
            [0.5, 2.0],
            1.0,
            [0.0, 1.0],
        );
        t.rotations.map(f32::to_bits)
    };
    let blocks = size / 4;
    (0..blocks * blocks)
        .map(|b| {
            let (c0, r0) = (b % blocks * 4, b / blocks * 4);
            (r0..r0 + 4).step_by(2).any(|qr| {
                (c0..c0 + 4).step_by(2).any(|qc| {
                    let me = tiles(qc, qr);
                    [(qc + 1, qr), (qc, qr + 1), (qc + 1, qr + 1)]
                        .iter()
                        .any(|&(c, r)| tiles(c, r) != me)
                })
            })
        })
        .collect()
}
