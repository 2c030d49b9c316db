//! Image files for bakes (the command line's `bake` and the REPL's): EXR and 8-bit PNG.

use std::path::{Path, PathBuf};

use crate::bake::{self, Baked};

/// An image file format for bakes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// OpenEXR, float32 channels (RGBA; matrices `m00` ..).
    Exr,
    /// PNG, 8-bit RGBA, colors sRGB-encoded ([`bake::rgba8`]).
    Png,
}

impl Format {
    /// Parses `exr` or `png`.
    pub fn parse(s: &str) -> Option<Format> {
        match s {
            "exr" => Some(Format::Exr),
            "png" => Some(Format::Png),
            _ => None,
        }
    }

    /// The file extension.
    pub fn ext(self) -> &'static str {
        match self {
            Format::Exr => "exr",
            Format::Png => "png",
        }
    }

    /// The format a file name asks for (by extension; default EXR).
    pub fn of_path(p: &Path) -> Format {
        match p.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("png") => Format::Png,
            _ => Format::Exr,
        }
    }
}

/// Writes a baked output as a `width` x `height` image file.
pub fn write_image(
    path: &Path,
    b: &Baked,
    width: usize,
    height: usize,
    format: Format,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    if b.pixels.len() != width * height * b.channels || b.channels == 0 {
        return Err(err(&"nothing baked to write"));
    }
    match format {
        Format::Png => {
            let Some(px) = bake::rgba8(b) else {
                return Err(err(&format!("a {} output cannot be written as PNG", b.ty)));
            };
            use image::codecs::png::{CompressionType, FilterType, PngEncoder};
            use image::ImageEncoder;
            let file = std::fs::File::create(path).map_err(|e| err(&e))?;
            let encoder = PngEncoder::new_with_quality(
                std::io::BufWriter::new(file),
                CompressionType::Best,
                FilterType::Adaptive,
            );
            encoder
                .write_image(
                    &px,
                    width as u32,
                    height as u32,
                    image::ExtendedColorType::Rgba8,
                )
                .map_err(|e| err(&e))
        }
        Format::Exr if b.channels <= 4 => {
            let n = b.channels;
            exr::prelude::write_rgba_file(path, width, height, |x, y| {
                let [r, g, bl, a] = bake::rgba(&b.pixels[(y * width + x) * n..][..n]);
                (r, g, bl, a)
            })
            .map_err(|e| err(&e))
        }
        Format::Exr => {
            use exr::prelude::*;
            let n = if b.channels == 9 { 3 } else { 4 };
            let list: Vec<AnyChannel<FlatSamples>> = (0..b.channels)
                .map(|k| {
                    let samples = b.pixels.iter().skip(k).step_by(b.channels).copied();
                    AnyChannel::new(
                        format!("m{}{}", k / n, k % n).as_str(),
                        FlatSamples::F32(samples.collect()),
                    )
                })
                .collect();
            let layer = Layer::new(
                (width, height),
                LayerAttributes::default(),
                Encoding::FAST_LOSSLESS,
                AnyChannels::sort(SmallVec::from_vec(list)),
            );
            Image::from_layer(layer)
                .write()
                .to_file(path)
                .map_err(|e| err(&e))
        }
    }
}

/// Writes each baked output to `outdir/<output with / as __>.<ext>` and the oracle's
/// index.json; returns the errors (the index is written in any case).
pub fn write_bakes(
    outdir: &Path,
    baked: &[Baked],
    width: usize,
    height: usize,
    format: Format,
) -> Vec<String> {
    let mut errors = vec![];
    if let Err(e) = std::fs::create_dir_all(outdir) {
        return vec![format!("{}: {e}", outdir.display())];
    }
    for b in baked.iter().filter(|b| b.ok()) {
        let f: PathBuf = outdir.join(format!("{}.{}", bake::file_stem(&b.name), format.ext()));
        if let Err(e) = write_image(&f, b, width, height, format) {
            errors.push(e);
        }
    }
    let index = outdir.join("index.json");
    if let Err(e) = std::fs::write(&index, bake::index_json(baked)) {
        errors.push(format!("{}: {e}", index.display()));
    }
    errors
}

/// Parses `N` or `WxH` (1 to 65536 each).
pub fn parse_size(s: &str) -> Option<(usize, usize)> {
    let (w, h) = match s.split_once(['x', 'X']) {
        Some((w, h)) => (w.trim().parse().ok()?, h.trim().parse().ok()?),
        None => {
            let n = s.trim().parse().ok()?;
            (n, n)
        }
    };
    (w > 0 && h > 0 && w <= 65536 && h <= 65536).then_some((w, h))
}
