//! Image decoding: [`decode_file`] turns a texture file into an [`Image`] of `f32` texels.
//!
//! # Formats, channels and depths
//!
//! The format is recognised by the file's first bytes (its signature); the extension is used
//! only when the content matches no signature (TGA has none, and old Radiance files may lack
//! `#?`). A file whose extension names a format with a mandatory signature (PNG, JPEG, GIF,
//! BMP, TIFF, EXR) but whose content has no known signature is [`DecodeError::Corrupt`].
//!
//! | format | feature | `channels` | `depth` |
//! |---|---|---|---|
//! | PNG gray / gray+alpha / RGB / RGBA | `image-formats` | 1 / 2 / 3 / 4 | `U8`, or `U16` for 16-bit files |
//! | PNG palette | `image-formats` | 3, or 4 when it has a `tRNS` chunk | `U8` |
//! | PNG 1/2/4-bit gray | `image-formats` | 1 (2 with `tRNS`), expanded to 8 bits | `U8` |
//! | JPEG | `image-formats` | 1 (gray) or 3 (YCbCr and CMYK are converted to RGB) | `U8` |
//! | TGA | `image-formats` | 1, 2, 3 or 4 (colour-mapped: 3 or 4) | `U8` |
//! | BMP | `image-formats` | 3, or 4 for 32-bit and alpha-carrying files; palette files give 3 | `U8` |
//! | GIF | `image-formats` | always 4 (palette expanded to RGBA, transparent index = alpha 0); first frame only | `U8` |
//! | TIFF | `image-formats` | 1, 2, 3 or 4 (CMYK converted to RGB) | `U8`, `U16`, or `F32` for 32-bit float RGB/RGBA |
//! | Radiance HDR | `image-formats` | 3 | `F32` |
//! | OpenEXR | `openexr` | 1 to 4, see below | `F16` when every chosen channel is half, else `F32` |
//!
//! Texels are row-major with row 0 the top row as displayed (bottom-up BMP and TGA files are
//! flipped; EXR rows are placed by their `y`), channels interleaved. Integer samples are
//! normalised (`v / 255`, `v / 65535`, exactly as `f32` division), float samples are kept as
//! stored (half widened exactly). No colour conversion, gamma, premultiplication or
//! EXIF/TIFF orientation is applied (the reference's stb_image loader applies none either).
//!
//! # OpenEXR
//!
//! * **Layers.** A channel named `a.b.R` belongs to the layer `a.b` with the base name `R`;
//!   unprefixed channels form the default layer. In multi-part files a part's name also names
//!   a layer. `layer = ""` takes the unprefixed channels of the first part that has any, else
//!   the first layer (alphabetically) of the first part. A non-empty `layer` takes the first
//!   part whose name it is (its unprefixed channels, else its channels prefixed `layer.`, else
//!   its first layer), else the first part that has channels prefixed `layer.`; otherwise
//!   [`DecodeError::NoLayer`] lists the available names (part names and channel prefixes).
//! * **Channels of the chosen layer** (base names compared case-insensitively): if it has
//!   more than one channel and any of `R`, `G`, `B`, the image is RGB (RGBA when `A` exists)
//!   with a missing colour channel filled with 0; else with `Y` and `A` it is gray+alpha; a
//!   single channel (whatever its name: `Y`, `Z`, `A`...) gives a 1-channel image; otherwise
//!   the first four channels in the file's (alphabetical) order are taken (so `normal.X`,
//!   `normal.Y`, `normal.Z` give X, Y, Z). `uint` channels are converted to `f32` by value,
//!   not normalised, and make the depth `F32`.
//! * **Windows.** The image is the data window at full resolution (mip/rip level 0); the
//!   display window and the data window's origin are ignored, so texel (0, 0) is the data
//!   window's top-left corner.
//! * Deep data and sub-sampled (chroma) channels are [`DecodeError::Unsupported`].
//!
//! For non-EXR formats, which have a single layer, `layer` is ignored (the reference GLSL
//! renderer ignores it for every format).
//!
//! # Robustness
//!
//! The header is read and its size checked against [`Limits`] before any pixel buffer is
//! allocated; buffers are reserved fallibly. Decoding never panics: the third-party decoders
//! are additionally run under `catch_unwind`, and a panic in one of them is reported as
//! [`DecodeError::Corrupt`].

use std::fmt;
use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::Path;

/// Storage depth of the samples in the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Depth {
    /// 8-bit unsigned integer, normalised by 255.
    U8,
    /// 16-bit unsigned integer, normalised by 65535.
    U16,
    /// 16-bit float (EXR half), widened exactly.
    F16,
    /// 32-bit float (HDR, float TIFF, EXR float and uint channels).
    F32,
}

impl Depth {
    /// True for the float depths (`F16`, `F32`), whose values are not normalised to [0, 1].
    pub fn is_float(self) -> bool {
        matches!(self, Depth::F16 | Depth::F32)
    }

    /// Bits per sample in the file.
    pub fn bits(self) -> u32 {
        match self {
            Depth::U8 => 8,
            Depth::U16 | Depth::F16 => 16,
            Depth::F32 => 32,
        }
    }
}

/// A decoded image: `width * height * channels` texels as `f32`.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in texels (at least 1).
    pub width: u32,
    /// Height in texels (at least 1).
    pub height: u32,
    /// Channels per texel, 1..=4, as stored in the file: gray = 1, gray+alpha = 2, rgb = 3,
    /// rgba = 4 (see the module table for palette, GIF and EXR files).
    pub channels: u32,
    /// Storage depth of the file's samples.
    pub depth: Depth,
    /// Row-major texels, row 0 the top row as displayed, channels interleaved. Integer
    /// depths are normalised (`v / 255`, `v / 65535`); float depths are as stored.
    pub texels: Vec<f32>,
}

impl Image {
    /// The channels of texel (`x`, `y`), `y` counted from the top row; `None` outside.
    pub fn texel(&self, x: u32, y: u32) -> Option<&[f32]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let c = self.channels as usize;
        let start = (y as usize * self.width as usize + x as usize) * c;
        self.texels.get(start..start + c)
    }
}

/// Size limits checked against the file's header before any pixel buffer is allocated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest accepted width in texels.
    pub max_width: u32,
    /// Largest accepted height in texels.
    pub max_height: u32,
    /// Largest accepted `width * height`.
    pub max_texels: u64,
}

impl Default for Limits {
    /// 32768 x 32768 texels at most, and at most 2^28 texels in all.
    fn default() -> Self {
        Limits {
            max_width: 32768,
            max_height: 32768,
            max_texels: 1 << 28,
        }
    }
}

impl Limits {
    /// Checks a header's size: zero width or height is [`DecodeError::Empty`], a size beyond
    /// the limits is [`DecodeError::TooLarge`].
    pub fn check(&self, width: u64, height: u64) -> Result<(), DecodeError> {
        if width == 0 || height == 0 {
            return Err(DecodeError::Empty);
        }
        let too_large = width > u64::from(self.max_width)
            || height > u64::from(self.max_height)
            || width
                .checked_mul(height)
                .is_none_or(|n| n > self.max_texels);
        if too_large {
            return Err(DecodeError::TooLarge { width, height });
        }
        Ok(())
    }
}

/// Why a file could not be decoded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DecodeError {
    /// The file does not exist.
    NotFound,
    /// The file could not be opened or read (permissions, a directory, an I/O failure).
    Io(String),
    /// The format, or a feature of this file, is not supported (or its decoder not built in).
    Unsupported(String),
    /// The file is not a valid image of its format, or is truncated.
    Corrupt(String),
    /// The file has no bytes, or its image has zero width or height.
    Empty,
    /// The header's size exceeds the [`Limits`]; nothing was allocated for the pixels.
    TooLarge {
        /// Width claimed by the header.
        width: u64,
        /// Height claimed by the header.
        height: u64,
    },
    /// An EXR file has no layer of the requested name.
    NoLayer {
        /// The requested layer.
        layer: String,
        /// The layer names the file has (part names and channel prefixes).
        available: Vec<String>,
    },
}

impl fmt::Display for DecodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DecodeError::NotFound => write!(f, "the image file does not exist"),
            DecodeError::Io(msg) => write!(f, "the image file could not be read: {msg}"),
            DecodeError::Unsupported(msg) => write!(f, "unsupported image: {msg}"),
            DecodeError::Corrupt(msg) => write!(f, "corrupt image file: {msg}"),
            DecodeError::Empty => write!(
                f,
                "the image is empty: the file has no bytes or the image has zero width or height"
            ),
            DecodeError::TooLarge { width, height } => write!(
                f,
                "the image is too large: its header claims {width} x {height} texels, \
                 beyond the decoding limits"
            ),
            DecodeError::NoLayer { layer, available } => {
                write!(f, "the image has no layer named \"{layer}\"")?;
                if available.is_empty() {
                    write!(f, " (it has no named layers)")
                } else {
                    let names: Vec<String> = available.iter().map(|n| format!("\"{n}\"")).collect();
                    write!(f, " (available: {})", names.join(", "))
                }
            }
        }
    }
}

impl std::error::Error for DecodeError {}

/// Decodes the image file at `path`.
///
/// `layer` selects an EXR layer (`""` for the default one) and is ignored for other formats.
/// The header is checked against `limits` before any pixel buffer is allocated.
pub fn decode_file(path: &Path, layer: &str, limits: &Limits) -> Result<Image, DecodeError> {
    let meta = std::fs::metadata(path).map_err(open_error)?;
    if meta.is_dir() {
        return Err(DecodeError::Io(
            "the path is a directory, not an image file".into(),
        ));
    }
    if !meta.is_file() {
        return Err(DecodeError::Io(
            "the path is not a regular file (a device, socket or pipe)".into(),
        ));
    }
    if meta.len() == 0 {
        return Err(DecodeError::Empty);
    }
    let file = File::open(path).map_err(open_error)?;
    let mut reader = BufReader::new(file);
    let mut head = [0u8; 16];
    let n = read_head(&mut reader, &mut head)?;
    if n == 0 {
        return Err(DecodeError::Empty);
    }
    reader
        .seek(SeekFrom::Start(0))
        .map_err(|e| DecodeError::Io(e.to_string()))?;
    let format = detect(&head[..n], path)?;
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        decode_format(format, reader, layer, limits)
    }));
    match result {
        Ok(r) => r,
        Err(_) => Err(DecodeError::Corrupt(format!(
            "the {} decoder failed on this file (internal panic)",
            format.name()
        ))),
    }
}

fn open_error(e: std::io::Error) -> DecodeError {
    match e.kind() {
        std::io::ErrorKind::NotFound => DecodeError::NotFound,
        _ => DecodeError::Io(e.to_string()),
    }
}

/// Reads up to `buf.len()` bytes (fewer only at the end of the file).
fn read_head(r: &mut impl Read, buf: &mut [u8]) -> Result<usize, DecodeError> {
    let mut n = 0;
    while n < buf.len() {
        match r.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(DecodeError::Io(e.to_string())),
        }
    }
    Ok(n)
}

/// The file formats `decode_file` knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Png,
    Jpeg,
    Gif,
    Bmp,
    Tiff,
    Hdr,
    Tga,
    Exr,
}

impl Format {
    fn name(self) -> &'static str {
        match self {
            Format::Png => "PNG",
            Format::Jpeg => "JPEG",
            Format::Gif => "GIF",
            Format::Bmp => "BMP",
            Format::Tiff => "TIFF",
            Format::Hdr => "Radiance HDR",
            Format::Tga => "TGA",
            Format::Exr => "OpenEXR",
        }
    }

    /// Formats whose files always start with a signature.
    fn has_signature(self) -> bool {
        !matches!(self, Format::Tga | Format::Hdr)
    }
}

fn sniff(head: &[u8]) -> Option<Format> {
    const SIGNATURES: &[(&[u8], Format)] = &[
        (b"\x89PNG\r\n\x1a\n", Format::Png),
        (&[0xff, 0xd8, 0xff], Format::Jpeg),
        (b"GIF87a", Format::Gif),
        (b"GIF89a", Format::Gif),
        (b"II*\0", Format::Tiff),
        (b"MM\0*", Format::Tiff),
        (b"II+\0", Format::Tiff),
        (b"MM\0+", Format::Tiff),
        (&[0x76, 0x2f, 0x31, 0x01], Format::Exr),
        (b"#?", Format::Hdr),
        (b"BM", Format::Bmp),
    ];
    SIGNATURES
        .iter()
        .find(|(sig, _)| head.starts_with(sig))
        .map(|&(_, f)| f)
}

fn from_extension(path: &Path) -> Option<Format> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    Some(match ext.as_str() {
        "png" => Format::Png,
        "jpg" | "jpeg" | "jpe" | "jfif" => Format::Jpeg,
        "gif" => Format::Gif,
        "bmp" | "dib" => Format::Bmp,
        "tif" | "tiff" => Format::Tiff,
        "hdr" | "pic" | "rgbe" => Format::Hdr,
        "tga" | "icb" | "vda" | "vst" => Format::Tga,
        "exr" => Format::Exr,
        _ => return None,
    })
}

fn detect(head: &[u8], path: &Path) -> Result<Format, DecodeError> {
    if let Some(f) = sniff(head) {
        return Ok(f);
    }
    match from_extension(path) {
        Some(f) if f.has_signature() => Err(DecodeError::Corrupt(format!(
            "the file's extension says {} but its content does not start with the {} signature",
            f.name(),
            f.name()
        ))),
        Some(f) => Ok(f),
        None => Err(DecodeError::Unsupported(
            "unknown image format: the content matches no supported signature and the \
             extension is not one of png, jpg, tga, bmp, gif, tif, hdr, exr"
                .into(),
        )),
    }
}

#[cfg_attr(
    not(all(feature = "image-formats", feature = "openexr")),
    allow(unused_variables)
)]
fn decode_format(
    format: Format,
    reader: BufReader<File>,
    layer: &str,
    limits: &Limits,
) -> Result<Image, DecodeError> {
    match format {
        Format::Exr => {
            #[cfg(feature = "openexr")]
            {
                exr_codec::decode(reader, layer, limits)
            }
            #[cfg(not(feature = "openexr"))]
            {
                Err(DecodeError::Unsupported(
                    "OpenEXR files need the runtime's \"openexr\" feature, which is not built in"
                        .into(),
                ))
            }
        }
        _ => {
            #[cfg(feature = "image-formats")]
            {
                image_codec::decode(format, reader, limits)
            }
            #[cfg(not(feature = "image-formats"))]
            {
                Err(DecodeError::Unsupported(format!(
                    "{} files need the runtime's \"image-formats\" feature, which is not built in",
                    format.name()
                )))
            }
        }
    }
}

/// Allocates a zeroed buffer of `len` elements, fallibly.
#[cfg(any(feature = "image-formats", feature = "openexr"))]
fn try_zeroed<T: Clone + Default>(
    len: usize,
    width: u64,
    height: u64,
) -> Result<Vec<T>, DecodeError> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| DecodeError::TooLarge { width, height })?;
    v.resize(len, T::default());
    Ok(v)
}

#[cfg(feature = "image-formats")]
mod image_codec {
    //! PNG, JPEG, GIF, BMP, TIFF, TGA and HDR through the `image` crate.

    use super::{try_zeroed, DecodeError, Depth, Format, Image, Limits};
    use image::codecs::{bmp, gif, hdr, jpeg, png, tga, tiff};
    use image::{ColorType, ImageDecoder, ImageError};
    use std::fs::File;
    use std::io::BufReader;

    /// Allocation budget of a decoder beyond its output buffer (metadata, ICC profiles,
    /// intermediate rows).
    const SLACK_BYTES: u64 = 512 << 20;

    pub(super) fn decode(
        format: Format,
        reader: BufReader<File>,
        limits: &Limits,
    ) -> Result<Image, DecodeError> {
        // While the header is read no size limit is set: the size is checked by `finish`,
        // which reports it, before the decoder allocates anything for the pixels.
        let mut header_limits = image::Limits::default();
        header_limits.max_image_width = None;
        header_limits.max_image_height = None;
        header_limits.max_alloc = Some(SLACK_BYTES);
        let e = |err| map_error(err, None);
        match format {
            Format::Png => finish(
                png::PngDecoder::with_limits(reader, header_limits).map_err(e)?,
                limits,
            ),
            Format::Jpeg => finish(jpeg::JpegDecoder::new(reader).map_err(e)?, limits),
            Format::Gif => finish(gif::GifDecoder::new(reader).map_err(e)?, limits),
            Format::Bmp => finish(bmp::BmpDecoder::new(reader).map_err(e)?, limits),
            Format::Tiff => finish(tiff::TiffDecoder::new(reader).map_err(e)?, limits),
            Format::Tga => finish(tga::TgaDecoder::new(reader).map_err(e)?, limits),
            // Non-strict: accepts `#?RADIANCE`, `#?RGBE` and signature-less files.
            Format::Hdr => finish(hdr::HdrDecoder::new_nonstrict(reader).map_err(e)?, limits),
            Format::Exr => Err(DecodeError::Unsupported(
                "OpenEXR is not an image-crate format here".into(),
            )),
        }
    }

    fn finish(mut decoder: impl ImageDecoder, limits: &Limits) -> Result<Image, DecodeError> {
        let (width, height) = decoder.dimensions();
        let (w64, h64) = (u64::from(width), u64::from(height));
        limits.check(w64, h64)?;
        let e = |err| map_error(err, Some((w64, h64)));

        let (channels, depth) = match decoder.color_type() {
            ColorType::L8 => (1, Depth::U8),
            ColorType::La8 => (2, Depth::U8),
            ColorType::Rgb8 => (3, Depth::U8),
            ColorType::Rgba8 => (4, Depth::U8),
            ColorType::L16 => (1, Depth::U16),
            ColorType::La16 => (2, Depth::U16),
            ColorType::Rgb16 => (3, Depth::U16),
            ColorType::Rgba16 => (4, Depth::U16),
            ColorType::Rgb32F => (3, Depth::F32),
            ColorType::Rgba32F => (4, Depth::F32),
            other => {
                return Err(DecodeError::Unsupported(format!(
                    "the pixel layout {other:?} is not supported"
                )))
            }
        };
        let total = decoder.total_bytes();
        let mut image_limits = image::Limits::default();
        image_limits.max_image_width = Some(limits.max_width);
        image_limits.max_image_height = Some(limits.max_height);
        image_limits.max_alloc = Some(total.saturating_add(SLACK_BYTES));
        decoder.set_limits(image_limits).map_err(e)?;

        let too_large = DecodeError::TooLarge {
            width: w64,
            height: h64,
        };
        let texel_count = usize::try_from(w64 * h64).map_err(|_| too_large.clone())?;
        let count = texel_count
            .checked_mul(channels)
            .ok_or_else(|| too_large.clone())?;
        let sample_bytes = match depth {
            Depth::U8 => 1,
            Depth::U16 => 2,
            Depth::F16 | Depth::F32 => 4,
        };
        let needed = count
            .checked_mul(sample_bytes)
            .ok_or_else(|| too_large.clone())?;
        let total_usize = usize::try_from(total).map_err(|_| too_large.clone())?;
        if total_usize < needed {
            return Err(DecodeError::Corrupt(format!(
                "the decoder reports {total} bytes for {width} x {height} x {channels} samples"
            )));
        }
        let mut buf: Vec<u8> = try_zeroed(total_usize, w64, h64)?;
        decoder.read_image(&mut buf).map_err(e)?;

        let mut texels: Vec<f32> = Vec::new();
        texels
            .try_reserve_exact(count)
            .map_err(|_| too_large.clone())?;
        let bytes = &buf[..needed];
        match depth {
            Depth::U8 => texels.extend(bytes.iter().map(|&v| f32::from(v) / 255.0)),
            Depth::U16 => texels.extend(
                bytes
                    .chunks_exact(2)
                    .map(|b| f32::from(u16::from_ne_bytes([b[0], b[1]])) / 65535.0),
            ),
            Depth::F16 | Depth::F32 => texels.extend(
                bytes
                    .chunks_exact(4)
                    .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]])),
            ),
        }
        Ok(Image {
            width,
            height,
            channels: channels as u32,
            depth,
            texels,
        })
    }

    fn map_error(err: ImageError, size: Option<(u64, u64)>) -> DecodeError {
        match err {
            ImageError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
                DecodeError::Corrupt("the file is truncated (unexpected end of file)".into())
            }
            ImageError::IoError(io) => DecodeError::Io(io.to_string()),
            ImageError::Unsupported(u) => DecodeError::Unsupported(u.to_string()),
            ImageError::Limits(l) => match size {
                Some((width, height)) => DecodeError::TooLarge { width, height },
                None => DecodeError::Corrupt(format!("the header exceeds a decoder limit: {l}")),
            },
            other => {
                let msg = other.to_string();
                if msg.to_ascii_lowercase().contains("eof") || msg.contains("end of file") {
                    DecodeError::Corrupt(format!("the file is truncated: {msg}"))
                } else {
                    DecodeError::Corrupt(msg)
                }
            }
        }
    }
}

#[cfg(feature = "openexr")]
mod exr_codec {
    //! OpenEXR through the `exr` crate's block-level reader, so that only the chosen part's
    //! chunks at level 0 are decompressed and only the chosen channels are stored.

    use super::{try_zeroed, DecodeError, Depth, Image, Limits};
    use exr::block::chunk::TileCoordinates;
    use exr::block::reader::ChunksReader;
    use exr::block::{BlockIndex, UncompressedBlock};
    use exr::meta::attribute::{ChannelDescription, SampleType};
    use exr::meta::header::Header;
    use exr::meta::MetaData;
    use exr::prelude::{f16, Vec2};
    use std::fs::File;
    use std::io::BufReader;

    /// The part and the channels (indices into its channel list, `None` = fill with 0) that
    /// make the output texels.
    struct Selection {
        part: usize,
        slots: Vec<Option<usize>>,
    }

    /// A group of channels sharing a prefix within one part: (channel index, base name).
    struct Group {
        prefix: String,
        channels: Vec<(usize, String)>,
    }

    fn groups(header: &Header) -> Vec<Group> {
        let mut out: Vec<Group> = Vec::new();
        for (i, ch) in header.channels.list.iter().enumerate() {
            let name = ch.name.to_string();
            let (prefix, base) = match name.rfind('.') {
                Some(dot) => (name[..dot].to_string(), name[dot + 1..].to_string()),
                None => (String::new(), name.clone()),
            };
            match out.iter_mut().find(|g| g.prefix == prefix) {
                Some(g) => g.channels.push((i, base)),
                None => out.push(Group {
                    prefix,
                    channels: vec![(i, base)],
                }),
            }
        }
        out
    }

    fn part_name(header: &Header) -> Option<String> {
        header
            .own_attributes
            .layer_name
            .as_ref()
            .map(|t| t.to_string())
    }

    fn available(headers: &[Header]) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for h in headers {
            let mut push = |n: String| {
                if !n.is_empty() && !names.contains(&n) {
                    names.push(n);
                }
            };
            if let Some(p) = part_name(h) {
                push(p);
            }
            for g in groups(h) {
                push(g.prefix);
            }
        }
        names
    }

    fn select(headers: &[Header], layer: &str) -> Result<Selection, DecodeError> {
        let chosen: Option<(usize, Group)> = if layer.is_empty() {
            headers
                .iter()
                .enumerate()
                .find_map(|(i, h)| {
                    groups(h)
                        .into_iter()
                        .find(|g| g.prefix.is_empty())
                        .map(|g| (i, g))
                })
                .or_else(|| {
                    headers
                        .first()
                        .and_then(|h| groups(h).into_iter().next())
                        .map(|g| (0, g))
                })
        } else {
            let by_part = headers.iter().enumerate().find_map(|(i, h)| {
                if part_name(h).as_deref() != Some(layer) {
                    return None;
                }
                let gs = groups(h);
                let pick = gs
                    .iter()
                    .position(|g| g.prefix.is_empty())
                    .or_else(|| gs.iter().position(|g| g.prefix == layer))
                    .or(if gs.is_empty() { None } else { Some(0) });
                pick.and_then(|p| gs.into_iter().nth(p)).map(|g| (i, g))
            });
            by_part.or_else(|| {
                headers.iter().enumerate().find_map(|(i, h)| {
                    groups(h)
                        .into_iter()
                        .find(|g| g.prefix == layer)
                        .map(|g| (i, g))
                })
            })
        };
        let Some((part, group)) = chosen else {
            if layer.is_empty() {
                return Err(DecodeError::Corrupt("the EXR file has no channels".into()));
            }
            return Err(DecodeError::NoLayer {
                layer: layer.to_string(),
                available: available(headers),
            });
        };
        Ok(Selection {
            part,
            slots: channel_slots(&group),
        })
    }

    fn channel_slots(group: &Group) -> Vec<Option<usize>> {
        let find = |name: &str| {
            group
                .channels
                .iter()
                .find(|(_, base)| base.eq_ignore_ascii_case(name))
                .map(|&(i, _)| i)
        };
        let (r, g, b, a, y) = (find("R"), find("G"), find("B"), find("A"), find("Y"));
        let n = group.channels.len();
        if n == 1 {
            return vec![Some(group.channels[0].0)];
        }
        if r.is_some() || g.is_some() || b.is_some() {
            let mut slots = vec![r, g, b];
            if a.is_some() {
                slots.push(a);
            }
            return slots;
        }
        if let (Some(y), Some(a)) = (y, a) {
            return vec![Some(y), Some(a)];
        }
        group
            .channels
            .iter()
            .take(4)
            .map(|&(i, _)| Some(i))
            .collect()
    }

    fn map_error(err: exr::error::Error) -> DecodeError {
        match err {
            exr::error::Error::NotSupported(m) => DecodeError::Unsupported(format!(
                "the OpenEXR file uses a feature that is not supported ({m})"
            )),
            exr::error::Error::Invalid(m) => {
                DecodeError::Corrupt(format!("invalid or truncated OpenEXR data ({m})"))
            }
            exr::error::Error::Io(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
                DecodeError::Corrupt("the file is truncated (unexpected end of file)".into())
            }
            exr::error::Error::Io(io) => DecodeError::Io(io.to_string()),
            exr::error::Error::Aborted => {
                DecodeError::Corrupt("OpenEXR decoding was aborted".into())
            }
        }
    }

    pub(super) fn decode(
        reader: BufReader<File>,
        layer: &str,
        limits: &Limits,
    ) -> Result<Image, DecodeError> {
        let pedantic = false;
        let reader = exr::block::read(reader, pedantic).map_err(map_error)?;
        let headers = reader.headers();
        let sel = select(headers, layer)?;
        let header = &headers[sel.part];
        if header.deep {
            return Err(DecodeError::Unsupported(
                "deep OpenEXR data is not supported".into(),
            ));
        }
        let Vec2(w, h) = header.layer_size;
        let (w64, h64) = (w as u64, h as u64);
        limits.check(w64, h64)?;
        let list: &[ChannelDescription] = &header.channels.list;
        if list.iter().any(|c| c.sampling != Vec2(1, 1)) {
            return Err(DecodeError::Unsupported(
                "sub-sampled OpenEXR channels (luminance/chroma images) are not supported".into(),
            ));
        }
        let depth = if sel
            .slots
            .iter()
            .flatten()
            .all(|&i| list[i].sample_type == SampleType::F16)
        {
            Depth::F16
        } else {
            Depth::F32
        };
        let channels = sel.slots.len();
        // For each channel of the part, where it goes in the output texel (if chosen).
        let mut dest: Vec<Option<usize>> = vec![None; list.len()];
        for (slot, c) in sel.slots.iter().enumerate() {
            if let Some(i) = *c {
                dest[i] = Some(slot);
            }
        }
        let sample_types: Vec<SampleType> = list.iter().map(|c| c.sample_type).collect();
        let bytes_per_pixel: usize = sample_types.iter().map(|t| t.bytes_per_sample()).sum();

        let too_large = || DecodeError::TooLarge {
            width: w64,
            height: h64,
        };
        let count = w
            .checked_mul(h)
            .and_then(|n| n.checked_mul(channels))
            .ok_or_else(too_large)?;
        let mut texels: Vec<f32> = try_zeroed(count, w64, h64)?;

        let part = sel.part;
        let chunks = reader
            .filter_chunks(
                pedantic,
                |_: &MetaData, _: TileCoordinates, block: BlockIndex| {
                    block.layer == part && block.level == Vec2(0, 0)
                },
            )
            .map_err(map_error)?;
        let mut failure: Option<DecodeError> = None;
        let result =
            chunks.decompress_sequential(
                pedantic,
                |_, block: UncompressedBlock| match insert_block(
                    &block,
                    &sample_types,
                    bytes_per_pixel,
                    &dest,
                    (w, h, channels),
                    &mut texels,
                ) {
                    Ok(()) => Ok(()),
                    Err(e) => {
                        failure = Some(e);
                        Err(exr::error::Error::Aborted)
                    }
                },
            );
        if let Some(e) = failure {
            return Err(e);
        }
        result.map_err(map_error)?;
        Ok(Image {
            width: w as u32,
            height: h as u32,
            channels: channels as u32,
            depth,
            texels,
        })
    }

    /// Copies the chosen channels of one uncompressed block into the texels. A block holds,
    /// for each of its lines, each channel's samples of that line (native endian).
    fn insert_block(
        block: &UncompressedBlock,
        sample_types: &[SampleType],
        bytes_per_pixel: usize,
        dest: &[Option<usize>],
        (width, height, channels): (usize, usize, usize),
        texels: &mut [f32],
    ) -> Result<(), DecodeError> {
        let Vec2(x0, y0) = block.index.pixel_position;
        let Vec2(bw, bh) = block.index.pixel_size;
        let corrupt = |what: &str| DecodeError::Corrupt(format!("invalid OpenEXR block: {what}"));
        if x0.checked_add(bw).is_none_or(|e| e > width)
            || y0.checked_add(bh).is_none_or(|e| e > height)
        {
            return Err(corrupt("it lies outside the data window"));
        }
        let line_bytes = bw * bytes_per_pixel;
        if block.data.len() != line_bytes * bh {
            return Err(corrupt("its size does not match its pixel count"));
        }
        for (ly, line) in block
            .data
            .chunks_exact(line_bytes.max(1))
            .enumerate()
            .take(bh)
        {
            let row = (y0 + ly) * width;
            let mut offset = 0;
            for (ci, &st) in sample_types.iter().enumerate() {
                let size = st.bytes_per_sample();
                let samples = &line[offset..offset + bw * size];
                offset += bw * size;
                let Some(slot) = dest[ci] else { continue };
                for (x, s) in samples.chunks_exact(size).enumerate() {
                    let v = match st {
                        SampleType::F16 => {
                            f16::from_bits(u16::from_ne_bytes([s[0], s[1]])).to_f32()
                        }
                        SampleType::F32 => f32::from_ne_bytes([s[0], s[1], s[2], s[3]]),
                        SampleType::U32 => u32::from_ne_bytes([s[0], s[1], s[2], s[3]]) as f32,
                    };
                    texels[(row + x0 + x) * channels + slot] = v;
                }
            }
        }
        Ok(())
    }
}
