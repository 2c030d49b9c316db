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

/// tests/probes/tolerances.tsv: node category -> (class, tolerance).
pub fn read_tolerances(path: &Path) -> HashMap<String, (String, f64)> {
    let text = std::fs::read_to_string(path).expect("tests/probes/tolerances.tsv");
    let mut map = HashMap::new();
    for l in text
        .lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
    {
        let f: Vec<&str> = l.split('\t').collect();
        let tol: f64 = f[1].parse().expect("tolerance");
        for cat in f[2].split(',').filter(|s| !s.is_empty()) {
            map.insert(cat.to_string(), (f[0].to_string(), tol));
        }
    }
    map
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
