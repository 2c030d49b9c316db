//! `texture::decode`: every format, decoded from files generated at run time (hand-written
//! bytes where the format is simple enough, so the expected texels do not come from the
//! decoder's own library), and the bad-file catalogue. With a decoder feature off, files of
//! that kind must give `DecodeError::Unsupported`.
//!
//! A counting global allocator records the largest single allocation of the current thread,
//! so the "huge header" cases can check that nothing big was allocated.
// Some helpers serve only the tests of one decoder feature.
#![cfg_attr(
    not(all(feature = "image-formats", feature = "openexr")),
    allow(dead_code)
)]

use mxjit_runtime::texture::decode::{decode_file, DecodeError, Depth, Image, Limits};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

// ---------------------------------------------------------------------------------------------
// Allocation tracking (test only).

struct Tracking;

thread_local! {
    static LARGEST: Cell<usize> = const { Cell::new(0) };
}

fn note(size: usize) {
    let _ = LARGEST.try_with(|c| {
        if size > c.get() {
            c.set(size)
        }
    });
}

// SAFETY: every call is forwarded unchanged to the system allocator; the bookkeeping only
// touches a const-initialised thread-local `Cell`, which never allocates.
unsafe impl GlobalAlloc for Tracking {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note(layout.size());
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note(layout.size());
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note(new_size);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Tracking = Tracking;

/// Runs `f` and returns its result with the largest single allocation it made on this thread.
fn largest_allocation<T>(f: impl FnOnce() -> T) -> (T, usize) {
    LARGEST.with(|c| c.set(0));
    let r = f();
    (r, LARGEST.with(|c| c.get()))
}

// ---------------------------------------------------------------------------------------------
// Scratch folder.

struct Scratch(PathBuf);

impl Scratch {
    fn new(tag: &str) -> Scratch {
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let dir = std::env::temp_dir().join(format!(
            "mxjit-decode-{}-{}-{}",
            std::process::id(),
            tag,
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create scratch folder");
        Scratch(dir)
    }

    fn write(&self, name: &str, bytes: &[u8]) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, bytes).expect("write test file");
        p
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn decode(p: &Path) -> Result<Image, DecodeError> {
    decode_file(p, "", &Limits::default())
}

fn decode_ok(p: &Path) -> Image {
    match decode(p) {
        Ok(img) => img,
        Err(e) => panic!("{} should decode: {e} ({e:?})", p.display()),
    }
}

// ---------------------------------------------------------------------------------------------
// Expected data.

/// A small deterministic generator (64-bit LCG).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) as u32
    }
}

/// `w * h * c` 8-bit samples, all different in the first texel of each corner.
fn pattern8(w: u32, h: u32, c: u32) -> Vec<u8> {
    let mut v = Vec::new();
    for y in 0..h {
        for x in 0..w {
            for ch in 0..c {
                v.push(((x * 41 + y * 97 + ch * 59 + 13) % 256) as u8);
            }
        }
    }
    v[0] = 255; // the top-left texel is distinct
    if v.len() > 1 {
        v[1] = 0;
    }
    v
}

fn pattern16(w: u32, h: u32, c: u32) -> Vec<u16> {
    let mut v = Vec::new();
    for y in 0..h {
        for x in 0..w {
            for ch in 0..c {
                v.push(((x * 7919 + y * 40503 + ch * 1201 + 3) % 65536) as u16);
            }
        }
    }
    v[0] = 65535;
    if v.len() > 1 {
        v[1] = 1;
    }
    v
}

/// Float samples that f16 represents exactly (multiples of 1/16 below 64, some negative).
fn pattern_f(w: u32, h: u32, c: u32) -> Vec<f32> {
    let mut v = Vec::new();
    for y in 0..h {
        for x in 0..w {
            for ch in 0..c {
                let k = (x * 13 + y * 29 + ch * 7) % 97;
                v.push(k as f32 / 16.0 - 2.0);
            }
        }
    }
    v[0] = 40.5;
    v
}

fn norm8(v: &[u8]) -> Vec<f32> {
    v.iter().map(|&x| x as f32 / 255.0).collect()
}

fn norm16(v: &[u16]) -> Vec<f32> {
    v.iter().map(|&x| x as f32 / 65535.0).collect()
}

/// Checks size, channels, depth and every texel exactly (bit for bit).
fn check_exact(img: &Image, w: u32, h: u32, c: u32, depth: Depth, want: &[f32], what: &str) {
    assert_eq!(
        (img.width, img.height, img.channels, img.depth),
        (w, h, c, depth),
        "{what}: size/channels/depth"
    );
    assert_eq!(img.texels.len(), want.len(), "{what}: texel count");
    // The pattern's top-left texel differs from the bottom-left one, so a flipped decode fails.
    let cu = c as usize;
    let bottom_left = (h as usize - 1) * w as usize * cu;
    assert_ne!(
        want[..cu],
        want[bottom_left..bottom_left + cu],
        "{what}: pattern"
    );
    for (i, (g, e)) in img.texels.iter().zip(want).enumerate() {
        let (t, ch) = (i / cu, i % cu);
        assert!(
            g.to_bits() == e.to_bits(),
            "{what}: texel ({}, {}) channel {ch}: got {g}, want {e}",
            t % w as usize,
            t / w as usize
        );
    }
}

fn check_close(img: &Image, want: &[f32], tol: f32, what: &str) {
    assert_eq!(img.texels.len(), want.len(), "{what}: texel count");
    let worst = img
        .texels
        .iter()
        .zip(want)
        .map(|(g, e)| (g - e).abs())
        .fold(0.0f32, f32::max);
    assert!(worst <= tol, "{what}: max error {worst} > {tol}");
}

// ---------------------------------------------------------------------------------------------
// Hand-written files.

fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xffff_ffffu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                0xedb8_8320 ^ (crc >> 1)
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

fn adler32(bytes: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for &x in bytes {
        a = (a + u32::from(x)) % 65521;
        b = (b + a) % 65521;
    }
    (b << 16) | a
}

/// A zlib stream of stored (uncompressed) deflate blocks.
fn zlib_stored(data: &[u8]) -> Vec<u8> {
    let mut out = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = if data.is_empty() {
        vec![&[]]
    } else {
        data.chunks(65535).collect()
    };
    for (i, blk) in blocks.iter().enumerate() {
        out.push(u8::from(i + 1 == blocks.len()));
        let len = blk.len() as u16;
        out.extend_from_slice(&len.to_le_bytes());
        out.extend_from_slice(&(!len).to_le_bytes());
        out.extend_from_slice(blk);
    }
    out.extend_from_slice(&adler32(data).to_be_bytes());
    out
}

fn png_chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let mut body = kind.to_vec();
    body.extend_from_slice(data);
    out.extend_from_slice(&body);
    out.extend_from_slice(&crc32(&body).to_be_bytes());
}

fn png_ihdr(w: u32, h: u32, bit_depth: u8, color_type: u8) -> Vec<u8> {
    let mut d = Vec::new();
    d.extend_from_slice(&w.to_be_bytes());
    d.extend_from_slice(&h.to_be_bytes());
    d.extend_from_slice(&[bit_depth, color_type, 0, 0, 0]);
    d
}

/// A PNG with filter type 0 on every row; `rows` are the raw (big-endian) sample bytes.
fn png_file(
    w: u32,
    h: u32,
    bit_depth: u8,
    color_type: u8,
    extra: &[(&[u8; 4], Vec<u8>)],
    rows: &[Vec<u8>],
) -> Vec<u8> {
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    png_chunk(&mut out, b"IHDR", &png_ihdr(w, h, bit_depth, color_type));
    for (kind, data) in extra {
        png_chunk(&mut out, kind, data);
    }
    let mut raw = Vec::new();
    for r in rows {
        raw.push(0);
        raw.extend_from_slice(r);
    }
    png_chunk(&mut out, b"IDAT", &zlib_stored(&raw));
    png_chunk(&mut out, b"IEND", &[]);
    out
}

fn png8(w: u32, h: u32, color_type: u8, samples: &[u8]) -> Vec<u8> {
    let per_row = samples.len() / h as usize;
    let rows: Vec<Vec<u8>> = samples.chunks(per_row).map(|r| r.to_vec()).collect();
    png_file(w, h, 8, color_type, &[], &rows)
}

fn png16(w: u32, h: u32, color_type: u8, samples: &[u16]) -> Vec<u8> {
    let per_row = samples.len() / h as usize;
    let rows: Vec<Vec<u8>> = samples
        .chunks(per_row)
        .map(|r| r.iter().flat_map(|v| v.to_be_bytes()).collect())
        .collect();
    png_file(w, h, 16, color_type, &[], &rows)
}

/// An uncompressed TGA (type 2 true-colour or 3 gray); `rows` top to bottom, samples in
/// file order (BGR(A) or gray). `top_left` sets the origin bit, else rows are stored bottom-up.
fn tga_file(
    w: u16,
    h: u16,
    image_type: u8,
    bits: u8,
    alpha_bits: u8,
    top_left: bool,
    rows: &[Vec<u8>],
) -> Vec<u8> {
    let mut out = vec![0u8, 0, image_type, 0, 0, 0, 0, 0, 0, 0, 0, 0];
    out.extend_from_slice(&w.to_le_bytes());
    out.extend_from_slice(&h.to_le_bytes());
    out.push(bits);
    out.push(alpha_bits | if top_left { 0x20 } else { 0 });
    if top_left {
        rows.iter().for_each(|r| out.extend_from_slice(r));
    } else {
        rows.iter().rev().for_each(|r| out.extend_from_slice(r));
    }
    out
}

/// A 24-bit BMP; `rows` top to bottom in BGR order; `top_down` stores a negative height.
fn bmp_file(w: u32, h: u32, top_down: bool, rows: &[Vec<u8>]) -> Vec<u8> {
    let stride = (w as usize * 3).div_ceil(4) * 4;
    let size = 54 + stride * h as usize;
    let mut out = b"BM".to_vec();
    out.extend_from_slice(&(size as u32).to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&54u32.to_le_bytes());
    out.extend_from_slice(&40u32.to_le_bytes());
    out.extend_from_slice(&(w as i32).to_le_bytes());
    let hh = if top_down { -(h as i32) } else { h as i32 };
    out.extend_from_slice(&hh.to_le_bytes());
    out.extend_from_slice(&1u16.to_le_bytes());
    out.extend_from_slice(&24u16.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&((stride * h as usize) as u32).to_le_bytes());
    out.extend_from_slice(&[0u8; 16]);
    let mut put = |r: &Vec<u8>| {
        out.extend_from_slice(r);
        out.resize(out.len() + stride - r.len(), 0);
    };
    if top_down {
        rows.iter().for_each(&mut put);
    } else {
        rows.iter().rev().for_each(&mut put);
    }
    out
}

/// A flat (not run-length encoded) Radiance file; `pixels` are RGBE quadruples, top row first.
fn hdr_file(signature: &str, w: u32, h: u32, pixels: &[[u8; 4]]) -> Vec<u8> {
    let mut out = format!("{signature}\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n").into_bytes();
    pixels.iter().for_each(|p| out.extend_from_slice(p));
    out
}

/// Radiance's (and stb_image's) RGBE decoding: `m * 2^(e - 136)`, 0 for e = 0.
fn rgbe_value(m: u8, e: u8) -> f32 {
    if e == 0 {
        0.0
    } else {
        m as f32 * (2.0f64.powi(e as i32 - 136) as f32)
    }
}

/// A scan-line, uncompressed, single-part OpenEXR with the given half channels (sorted by
/// name) and data window; `lines` holds, per line, per channel, the half bits of its samples.
/// With `lines` empty, only the header and no offset table is written.
fn exr_file(channels: &[&str], window: (i32, i32, i32, i32), lines: &[Vec<Vec<u16>>]) -> Vec<u8> {
    fn attr(out: &mut Vec<u8>, name: &str, kind: &str, value: &[u8]) {
        out.extend_from_slice(name.as_bytes());
        out.push(0);
        out.extend_from_slice(kind.as_bytes());
        out.push(0);
        out.extend_from_slice(&(value.len() as i32).to_le_bytes());
        out.extend_from_slice(value);
    }
    let boxi = |(a, b, c, d): (i32, i32, i32, i32)| -> Vec<u8> {
        [a, b, c, d].iter().flat_map(|v| v.to_le_bytes()).collect()
    };
    let mut out = vec![0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0];
    let mut chlist = Vec::new();
    for name in channels {
        chlist.extend_from_slice(name.as_bytes());
        chlist.push(0);
        chlist.extend_from_slice(&1i32.to_le_bytes()); // HALF
        chlist.extend_from_slice(&[0, 0, 0, 0]);
        chlist.extend_from_slice(&1i32.to_le_bytes());
        chlist.extend_from_slice(&1i32.to_le_bytes());
    }
    chlist.push(0);
    attr(&mut out, "channels", "chlist", &chlist);
    attr(&mut out, "compression", "compression", &[0]);
    attr(&mut out, "dataWindow", "box2i", &boxi(window));
    attr(&mut out, "displayWindow", "box2i", &boxi(window));
    attr(&mut out, "lineOrder", "lineOrder", &[0]);
    attr(&mut out, "pixelAspectRatio", "float", &1.0f32.to_le_bytes());
    attr(&mut out, "screenWindowCenter", "v2f", &[0u8; 8]);
    attr(
        &mut out,
        "screenWindowWidth",
        "float",
        &1.0f32.to_le_bytes(),
    );
    out.push(0);
    if lines.is_empty() {
        return out;
    }
    let table_at = out.len();
    out.resize(table_at + 8 * lines.len(), 0);
    for (i, line) in lines.iter().enumerate() {
        let at = out.len() as u64;
        out[table_at + 8 * i..table_at + 8 * i + 8].copy_from_slice(&at.to_le_bytes());
        let data: Vec<u8> = line
            .iter()
            .flatten()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        out.extend_from_slice(&(window.1 + i as i32).to_le_bytes());
        out.extend_from_slice(&(data.len() as i32).to_le_bytes());
        out.extend_from_slice(&data);
    }
    out
}

/// f16 bits of a value that half represents exactly (|v| a multiple of 2^-10 in [2^-4, 64)).
fn half_bits(v: f32) -> u16 {
    if v == 0.0 {
        return 0;
    }
    let bits = v.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    let exp = ((bits >> 23) & 0xff) as i32 - 127 + 15;
    let mant = ((bits >> 13) & 0x3ff) as u16;
    assert!(
        (1..31).contains(&exp) && bits & 0x1fff == 0,
        "{v} is not an exact half"
    );
    sign | ((exp as u16) << 10) | mant
}

// ---------------------------------------------------------------------------------------------
// PNG (hand-written files: the expected values are the bytes written).

#[cfg(feature = "image-formats")]
mod png {
    use super::*;

    #[test]
    fn png_8_bit_gray_gray_alpha_rgb_rgba() {
        let s = Scratch::new("png8");
        for (color_type, c, name) in [
            (0u8, 1u32, "gray"),
            (4, 2, "gray+alpha"),
            (2, 3, "rgb"),
            (6, 4, "rgba"),
        ] {
            let (w, h) = (5, 3);
            let samples = pattern8(w, h, c);
            let p = s.write(&format!("{name}.png"), &png8(w, h, color_type, &samples));
            check_exact(
                &decode_ok(&p),
                w,
                h,
                c,
                Depth::U8,
                &norm8(&samples),
                &format!("png 8-bit {name}"),
            );
        }
    }

    #[test]
    fn png_16_bit_stays_u16() {
        let s = Scratch::new("png16");
        for (color_type, c, name) in [
            (0u8, 1u32, "gray"),
            (4, 2, "gray+alpha"),
            (2, 3, "rgb"),
            (6, 4, "rgba"),
        ] {
            let (w, h) = (4, 3);
            let samples = pattern16(w, h, c);
            let p = s.write(&format!("{name}16.png"), &png16(w, h, color_type, &samples));
            check_exact(
                &decode_ok(&p),
                w,
                h,
                c,
                Depth::U16,
                &norm16(&samples),
                &format!("png 16-bit {name}"),
            );
        }
    }

    #[test]
    fn png_palette_expands_to_rgb_or_rgba() {
        let s = Scratch::new("pngpal");
        let palette = vec![255u8, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30];
        let indices = [vec![0u8, 1, 2], vec![3, 3, 1]];
        let want_rgb: Vec<u8> = indices
            .iter()
            .flatten()
            .flat_map(|&i| palette[i as usize * 3..i as usize * 3 + 3].to_vec())
            .collect();
        let p = s.write(
            "pal.png",
            &png_file(3, 2, 8, 3, &[(b"PLTE", palette.clone())], &indices),
        );
        check_exact(
            &decode_ok(&p),
            3,
            2,
            3,
            Depth::U8,
            &norm8(&want_rgb),
            "png palette",
        );

        let alpha = vec![128u8, 255, 0]; // entry 3 has no tRNS value: opaque
        let want_rgba: Vec<u8> = indices
            .iter()
            .flatten()
            .flat_map(|&i| {
                let i = i as usize;
                let mut t = palette[i * 3..i * 3 + 3].to_vec();
                t.push(*alpha.get(i).unwrap_or(&255));
                t
            })
            .collect();
        let p = s.write(
            "paltrns.png",
            &png_file(
                3,
                2,
                8,
                3,
                &[(b"PLTE", palette), (b"tRNS", alpha)],
                &indices,
            ),
        );
        check_exact(
            &decode_ok(&p),
            3,
            2,
            4,
            Depth::U8,
            &norm8(&want_rgba),
            "png palette + tRNS",
        );
    }

    #[test]
    fn png_content_wins_over_extension() {
        let s = Scratch::new("pngext");
        let samples = pattern8(2, 2, 3);
        let p = s.write("really_a_png.jpg", &png8(2, 2, 2, &samples));
        check_exact(
            &decode_ok(&p),
            2,
            2,
            3,
            Depth::U8,
            &norm8(&samples),
            "png named .jpg",
        );
        let p = s.write("no_extension", &png8(2, 2, 2, &samples));
        check_exact(
            &decode_ok(&p),
            2,
            2,
            3,
            Depth::U8,
            &norm8(&samples),
            "png without extension",
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Formats written with the `image` crate's encoders, and hand-written TGA/BMP/HDR.

#[cfg(feature = "image-formats")]
mod others {
    use super::*;
    use image::{ExtendedColorType, ImageEncoder};

    fn encode(enc: impl ImageEncoder, bytes: &[u8], w: u32, h: u32, ct: ExtendedColorType) {
        enc.write_image(bytes, w, h, ct).expect("encode test image");
    }

    #[test]
    fn jpeg_rgb_and_gray() {
        let s = Scratch::new("jpeg");
        // 16 x 16: the top half red, the bottom half blue; a white 8 x 8 block at the top left.
        let (w, h) = (16u32, 16u32);
        let mut rgb = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let t = if x < 8 && y < 8 {
                    [255u8, 255, 255]
                } else if y < 8 {
                    [255, 0, 0]
                } else {
                    [0, 0, 255]
                };
                rgb.extend_from_slice(&t);
            }
        }
        let mut buf = Vec::new();
        encode(
            image::codecs::jpeg::JpegEncoder::new_with_quality(&mut buf, 100),
            &rgb,
            w,
            h,
            ExtendedColorType::Rgb8,
        );
        let img = decode_ok(&s.write("rgb.jpg", &buf));
        assert_eq!(
            (img.width, img.height, img.channels, img.depth),
            (16, 16, 3, Depth::U8)
        );
        check_close(&img, &norm8(&rgb), 0.1, "jpeg rgb");

        let gray: Vec<u8> = (0..h)
            .flat_map(|y| (0..w).map(move |x| if x < 8 && y < 8 { 250 } else { 10 }))
            .collect();
        let mut buf = Vec::new();
        encode(
            image::codecs::jpeg::JpegEncoder::new_with_quality(&mut buf, 100),
            &gray,
            w,
            h,
            ExtendedColorType::L8,
        );
        let img = decode_ok(&s.write("gray.jpeg", &buf));
        assert_eq!(
            (img.width, img.height, img.channels, img.depth),
            (16, 16, 1, Depth::U8)
        );
        check_close(&img, &norm8(&gray), 0.05, "jpeg gray");
    }

    #[test]
    fn tga_encoder_round_trip() {
        let s = Scratch::new("tga");
        for (ct, c) in [
            (ExtendedColorType::L8, 1u32),
            (ExtendedColorType::Rgb8, 3),
            (ExtendedColorType::Rgba8, 4),
        ] {
            let (w, h) = (5, 4);
            let samples = pattern8(w, h, c);
            let mut buf = Vec::new();
            encode(
                image::codecs::tga::TgaEncoder::new(&mut buf),
                &samples,
                w,
                h,
                ct,
            );
            let p = s.write(&format!("enc{c}.tga"), &buf);
            check_exact(
                &decode_ok(&p),
                w,
                h,
                c,
                Depth::U8,
                &norm8(&samples),
                &format!("tga {ct:?}"),
            );
        }
    }

    #[test]
    fn tga_hand_written_both_origins() {
        let s = Scratch::new("tgah");
        let (w, h) = (3u16, 2u16);
        let rgb = pattern8(3, 2, 3);
        let bgr_rows: Vec<Vec<u8>> = rgb
            .chunks(9)
            .map(|r| r.chunks(3).flat_map(|t| [t[2], t[1], t[0]]).collect())
            .collect();
        for top_left in [true, false] {
            let p = s.write(
                &format!("rgb_{top_left}.tga"),
                &tga_file(w, h, 2, 24, 0, top_left, &bgr_rows),
            );
            check_exact(
                &decode_ok(&p),
                3,
                2,
                3,
                Depth::U8,
                &norm8(&rgb),
                &format!("tga rgb top_left={top_left}"),
            );
        }
        let gray = pattern8(3, 2, 1);
        let rows: Vec<Vec<u8>> = gray.chunks(3).map(|r| r.to_vec()).collect();
        let p = s.write("gray.tga", &tga_file(w, h, 3, 8, 0, false, &rows));
        check_exact(
            &decode_ok(&p),
            3,
            2,
            1,
            Depth::U8,
            &norm8(&gray),
            "tga gray bottom-up",
        );
        // TGA has no signature: without a TGA extension the file is of unknown format.
        let p = s.write("gray.dat", &tga_file(w, h, 3, 8, 0, false, &rows));
        assert!(
            matches!(decode(&p), Err(DecodeError::Unsupported(_))),
            "tga without extension"
        );
    }

    #[test]
    fn bmp_both_row_orders_and_encoder() {
        let s = Scratch::new("bmp");
        let (w, h) = (5u32, 3u32); // 15-byte rows: padded to 16
        let rgb = pattern8(w, h, 3);
        let bgr_rows: Vec<Vec<u8>> = rgb
            .chunks(w as usize * 3)
            .map(|r| r.chunks(3).flat_map(|t| [t[2], t[1], t[0]]).collect())
            .collect();
        for top_down in [false, true] {
            let p = s.write(
                &format!("h{top_down}.bmp"),
                &bmp_file(w, h, top_down, &bgr_rows),
            );
            check_exact(
                &decode_ok(&p),
                w,
                h,
                3,
                Depth::U8,
                &norm8(&rgb),
                &format!("bmp top_down={top_down}"),
            );
        }
        for (ct, c) in [
            (ExtendedColorType::Rgb8, 3u32),
            (ExtendedColorType::Rgba8, 4),
        ] {
            let samples = pattern8(w, h, c);
            let mut buf = Vec::new();
            encode(
                image::codecs::bmp::BmpEncoder::new(&mut buf),
                &samples,
                w,
                h,
                ct,
            );
            let p = s.write(&format!("enc{c}.bmp"), &buf);
            check_exact(
                &decode_ok(&p),
                w,
                h,
                c,
                Depth::U8,
                &norm8(&samples),
                &format!("bmp {ct:?}"),
            );
        }
    }

    #[test]
    fn gif_is_rgba() {
        let s = Scratch::new("gif");
        // Few colours, so the palette is exact; one texel transparent.
        let colours = [
            [255u8, 0, 0, 255],
            [0, 255, 0, 255],
            [0, 0, 255, 255],
            [0, 0, 0, 0],
            [200, 100, 50, 255],
        ];
        let (w, h) = (4u32, 3u32);
        let mut rgba = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let k = if (x, y) == (0, 0) {
                    4
                } else if (x, y) == (3, 2) {
                    3
                } else {
                    ((x + y) % 3) as usize
                };
                rgba.extend_from_slice(&colours[k]);
            }
        }
        let mut buf = Vec::new();
        encode(
            image::codecs::gif::GifEncoder::new(&mut buf),
            &rgba,
            w,
            h,
            ExtendedColorType::Rgba8,
        );
        let img = decode_ok(&s.write("t.gif", &buf));
        assert_eq!(
            (img.width, img.height, img.channels, img.depth),
            (w, h, 4, Depth::U8)
        );
        let got = img.texels.chunks(4).map(|t| {
            t.iter()
                .map(|v| (v * 255.0).round() as u8)
                .collect::<Vec<_>>()
        });
        for (i, (g, e)) in got.zip(rgba.chunks(4)).enumerate() {
            // A transparent texel's colour is unspecified; its alpha is 0.
            if e[3] == 0 {
                assert_eq!(g[3], 0, "gif texel {i} alpha");
            } else {
                assert_eq!(g, e, "gif texel {i}");
            }
        }
    }

    #[test]
    fn tiff_8_16_and_float() {
        let s = Scratch::new("tiff");
        let (w, h) = (4u32, 3u32);
        for (ct, c) in [
            (ExtendedColorType::L8, 1u32),
            (ExtendedColorType::Rgb8, 3),
            (ExtendedColorType::Rgba8, 4),
        ] {
            let samples = pattern8(w, h, c);
            let mut cur = std::io::Cursor::new(Vec::new());
            encode(
                image::codecs::tiff::TiffEncoder::new(&mut cur),
                &samples,
                w,
                h,
                ct,
            );
            let p = s.write(&format!("u8_{c}.tif"), cur.get_ref());
            check_exact(
                &decode_ok(&p),
                w,
                h,
                c,
                Depth::U8,
                &norm8(&samples),
                &format!("tiff {ct:?}"),
            );
        }
        for (ct, c) in [
            (ExtendedColorType::L16, 1u32),
            (ExtendedColorType::Rgb16, 3),
            (ExtendedColorType::Rgba16, 4),
        ] {
            let samples = pattern16(w, h, c);
            let bytes: Vec<u8> = samples.iter().flat_map(|v| v.to_ne_bytes()).collect();
            let mut cur = std::io::Cursor::new(Vec::new());
            encode(
                image::codecs::tiff::TiffEncoder::new(&mut cur),
                &bytes,
                w,
                h,
                ct,
            );
            let p = s.write(&format!("u16_{c}.tiff"), cur.get_ref());
            check_exact(
                &decode_ok(&p),
                w,
                h,
                c,
                Depth::U16,
                &norm16(&samples),
                &format!("tiff {ct:?}"),
            );
        }
        for (ct, c) in [
            (ExtendedColorType::Rgb32F, 3u32),
            (ExtendedColorType::Rgba32F, 4),
        ] {
            let mut samples = pattern_f(w, h, c);
            samples[1] = 1.0e-7; // not representable as half: kept as f32
            samples[2] = -3.5e6;
            let bytes: Vec<u8> = samples.iter().flat_map(|v| v.to_ne_bytes()).collect();
            let mut cur = std::io::Cursor::new(Vec::new());
            encode(
                image::codecs::tiff::TiffEncoder::new(&mut cur),
                &bytes,
                w,
                h,
                ct,
            );
            let p = s.write(&format!("f32_{c}.tif"), cur.get_ref());
            check_exact(
                &decode_ok(&p),
                w,
                h,
                c,
                Depth::F32,
                &samples,
                &format!("tiff {ct:?}"),
            );
        }
    }

    #[test]
    fn hdr_is_f32_rgb() {
        let s = Scratch::new("hdr");
        let (w, h) = (3u32, 2u32);
        let pixels: Vec<[u8; 4]> = vec![
            [200, 17, 3, 140],
            [128, 64, 32, 129],
            [0, 0, 0, 0],
            [255, 255, 255, 100],
            [1, 2, 3, 160],
            [90, 180, 45, 128],
        ];
        let want: Vec<f32> = pixels
            .iter()
            .flat_map(|p| (0..3).map(move |c| rgbe_value(p[c], p[3])))
            .collect();
        for sig in ["#?RADIANCE", "#?RGBE"] {
            let p = s.write("t.hdr", &hdr_file(sig, w, h, &pixels));
            check_exact(
                &decode_ok(&p),
                w,
                h,
                3,
                Depth::F32,
                &want,
                &format!("hdr {sig}"),
            );
        }
        // The encoder's output decodes too (values exactly representable in RGBE).
        let vals: Vec<f32> = vec![
            1.0, 0.5, 0.25, 2.0, 3.0, 1.0, 0.0, 0.0, 0.0, 8.0, 4.0, 6.0, 0.75, 0.5, 0.125, 16.0,
            1.0, 2.0,
        ];
        let bytes: Vec<u8> = vals.iter().flat_map(|v| v.to_ne_bytes()).collect();
        let mut buf = Vec::new();
        encode(
            image::codecs::hdr::HdrEncoder::new(&mut buf),
            &bytes,
            w,
            h,
            ExtendedColorType::Rgb32F,
        );
        check_exact(
            &decode_ok(&s.write("enc.hdr", &buf)),
            w,
            h,
            3,
            Depth::F32,
            &vals,
            "hdr encoder",
        );
    }
}

// ---------------------------------------------------------------------------------------------
// OpenEXR (the exr crate's writer, and one hand-written file).

#[cfg(feature = "openexr")]
mod openexr {
    use super::*;
    use exr::prelude::{
        f16, AnyChannel, AnyChannels, Blocks, Compression, Encoding, FlatSamples,
        Image as ExrImage, ImageAttributes, IntegerBounds, Layer, LayerAttributes, LineOrder,
        SmallVec, Vec2, WritableImage,
    };

    /// One channel of `w * h` samples: F16 when `half`, else F32.
    fn channel(name: &str, values: &[f32], half: bool) -> AnyChannel<FlatSamples> {
        let data = if half {
            FlatSamples::F16(values.iter().map(|&v| f16::from_f32(v)).collect())
        } else {
            FlatSamples::F32(values.to_vec())
        };
        AnyChannel::new(name, data)
    }

    fn layer(
        size: (usize, usize),
        attrs: LayerAttributes,
        encoding: Encoding,
        channels: Vec<AnyChannel<FlatSamples>>,
    ) -> Layer<AnyChannels<FlatSamples>> {
        Layer::new(
            Vec2(size.0, size.1),
            attrs,
            encoding,
            AnyChannels::sort(SmallVec::from_vec(channels)),
        )
    }

    fn write(s: &Scratch, name: &str, layers: Vec<Layer<AnyChannels<FlatSamples>>>) -> PathBuf {
        let size = layers[0].size;
        let img = ExrImage::from_layers(
            ImageAttributes::new(IntegerBounds::from_dimensions(size)),
            SmallVec::from_vec(layers),
        );
        let p = s.0.join(name);
        img.write().to_file(&p).expect("write test exr");
        p
    }

    /// The `c`-th plane of an interleaved pattern.
    fn plane(v: &[f32], c: usize, n: usize) -> Vec<f32> {
        v.iter().skip(c).step_by(n).copied().collect()
    }

    fn named_channels(names: &[&str], values: &[f32], half: bool) -> Vec<AnyChannel<FlatSamples>> {
        names
            .iter()
            .enumerate()
            .map(|(i, n)| channel(n, &plane(values, i, names.len()), half))
            .collect()
    }

    #[test]
    fn exr_half_and_float_rgba_rgb_single() {
        let s = Scratch::new("exr");
        let (w, h) = (5u32, 3u32);
        for half in [true, false] {
            let depth = if half { Depth::F16 } else { Depth::F32 };
            for names in [
                &["R", "G", "B", "A"][..],
                &["R", "G", "B"],
                &["Y"],
                &["Z"],
                &["Y", "A"],
            ] {
                let c = names.len() as u32;
                let values = pattern_f(w, h, c);
                let l = layer(
                    (w as usize, h as usize),
                    LayerAttributes::default(),
                    Encoding::FAST_LOSSLESS,
                    named_channels(names, &values, half),
                );
                let p = write(&s, &format!("{half}_{}.exr", names.join("")), vec![l]);
                check_exact(
                    &decode_ok(&p),
                    w,
                    h,
                    c,
                    depth,
                    &values,
                    &format!("exr half={half} {names:?}"),
                );
            }
        }
    }

    #[test]
    fn exr_compressions_tiles_and_line_orders() {
        let s = Scratch::new("exrenc");
        let (w, h) = (7u32, 5u32); // partial tiles and scan-line blocks
        let values = pattern_f(w, h, 4);
        let encodings = [
            (
                Compression::Uncompressed,
                Blocks::ScanLines,
                LineOrder::Increasing,
            ),
            (Compression::RLE, Blocks::ScanLines, LineOrder::Decreasing),
            (
                Compression::ZIP16,
                Blocks::Tiles(Vec2(2, 2)),
                LineOrder::Increasing,
            ),
            (
                Compression::PIZ,
                Blocks::Tiles(Vec2(4, 3)),
                LineOrder::Unspecified,
            ),
            (Compression::ZIP1, Blocks::ScanLines, LineOrder::Increasing),
        ];
        for (i, (compression, blocks, line_order)) in encodings.into_iter().enumerate() {
            let enc = Encoding {
                compression,
                blocks,
                line_order,
            };
            let l = layer(
                (w as usize, h as usize),
                LayerAttributes::default(),
                enc,
                named_channels(&["R", "G", "B", "A"], &values, true),
            );
            let p = write(&s, &format!("e{i}.exr"), vec![l]);
            check_exact(
                &decode_ok(&p),
                w,
                h,
                4,
                Depth::F16,
                &values,
                &format!("exr {compression:?} {blocks:?} {line_order:?}"),
            );
        }
    }

    #[test]
    fn exr_mixed_uint_and_missing_colour_channels() {
        let s = Scratch::new("exrmix");
        let (w, h) = (3u32, 2u32);
        let r: Vec<f32> = (0..6).map(|i| i as f32 * 0.25).collect();
        let g: Vec<f32> = (0..6).map(|i| 1.0e-7 * (i + 1) as f32).collect();
        // R half + G float: depth F32, and B (absent) reads 0.
        let l = layer(
            (3, 2),
            LayerAttributes::default(),
            Encoding::UNCOMPRESSED,
            vec![channel("R", &r, true), channel("G", &g, false)],
        );
        let p = write(&s, "rg.exr", vec![l]);
        let want: Vec<f32> = (0..6).flat_map(|i| [r[i], g[i], 0.0]).collect();
        check_exact(
            &decode_ok(&p),
            w,
            h,
            3,
            Depth::F32,
            &want,
            "exr R half + G float",
        );

        let ids: Vec<u32> = vec![7, 70000, 0, 1 << 24, 3, 5];
        let l = layer(
            (3, 2),
            LayerAttributes::default(),
            Encoding::UNCOMPRESSED,
            vec![AnyChannel::new("id", FlatSamples::U32(ids.clone()))],
        );
        let p = write(&s, "id.exr", vec![l]);
        let want: Vec<f32> = ids.iter().map(|&v| v as f32).collect();
        check_exact(
            &decode_ok(&p),
            w,
            h,
            1,
            Depth::F32,
            &want,
            "exr uint channel",
        );

        let z: Vec<f32> = (0..6).map(|i| 50.0 + i as f32).collect();
        // Neither colour nor Y: the first channels in alphabetical order.
        let l = layer(
            (3, 2),
            LayerAttributes::default(),
            Encoding::UNCOMPRESSED,
            vec![channel("v", &r, false), channel("u", &z, false)],
        );
        let p = write(&s, "uv.exr", vec![l]);
        let want: Vec<f32> = (0..6).flat_map(|i| [z[i], r[i]]).collect();
        check_exact(&decode_ok(&p), w, h, 2, Depth::F32, &want, "exr u, v");
    }

    #[test]
    fn exr_data_window_not_display_window() {
        let s = Scratch::new("exrwin");
        let (w, h) = (4u32, 3u32);
        let values = pattern_f(w, h, 3);
        let attrs = LayerAttributes {
            layer_position: Vec2(5, -3),
            ..LayerAttributes::default()
        };
        let l = layer(
            (4, 3),
            attrs,
            Encoding::FAST_LOSSLESS,
            named_channels(&["R", "G", "B"], &values, false),
        );
        let img = ExrImage::from_layers(
            ImageAttributes::new(IntegerBounds::new(Vec2(0, 0), Vec2(16, 16))),
            SmallVec::from_vec(vec![l]),
        );
        let p = s.0.join("win.exr");
        img.write().to_file(&p).expect("write");
        check_exact(
            &decode_ok(&p),
            w,
            h,
            3,
            Depth::F32,
            &values,
            "exr data window",
        );
    }

    #[test]
    fn exr_layers_by_prefix() {
        let s = Scratch::new("exrlayers");
        let (w, h) = (3u32, 2u32);
        let diffuse = pattern_f(w, h, 3);
        let specular: Vec<f32> = pattern_f(w, h, 4).iter().map(|v| v * 0.5).collect();
        let mut chans = named_channels(&["diffuse.R", "diffuse.G", "diffuse.B"], &diffuse, true);
        chans.extend(named_channels(
            &["specular.R", "specular.G", "specular.B", "specular.A"],
            &specular,
            true,
        ));
        let p = write(
            &s,
            "two.exr",
            vec![layer(
                (3, 2),
                LayerAttributes::default(),
                Encoding::FAST_LOSSLESS,
                chans,
            )],
        );
        let lim = Limits::default();
        // No unprefixed channels: "" falls back to the first layer.
        check_exact(
            &decode_file(&p, "", &lim).unwrap(),
            w,
            h,
            3,
            Depth::F16,
            &diffuse,
            "exr layer \"\"",
        );
        check_exact(
            &decode_file(&p, "diffuse", &lim).unwrap(),
            w,
            h,
            3,
            Depth::F16,
            &diffuse,
            "exr layer diffuse",
        );
        check_exact(
            &decode_file(&p, "specular", &lim).unwrap(),
            w,
            h,
            4,
            Depth::F16,
            &specular,
            "exr layer specular",
        );
        match decode_file(&p, "emission", &lim) {
            Err(e @ DecodeError::NoLayer { .. }) => {
                assert_eq!(
                    e,
                    DecodeError::NoLayer {
                        layer: "emission".into(),
                        available: vec!["diffuse".into(), "specular".into()]
                    }
                );
                let msg = e.to_string();
                assert!(
                    msg.contains("\"emission\"")
                        && msg.contains("\"diffuse\"")
                        && msg.contains("\"specular\""),
                    "{msg}"
                );
            }
            other => panic!("wrong layer name should give NoLayer, got {other:?}"),
        }

        // With unprefixed channels, "" takes them; a layer of other names takes up to 4 in order.
        let rgb = pattern_f(w, h, 3);
        let normal = pattern_f(w, h, 3).iter().map(|v| -v).collect::<Vec<_>>();
        let mut chans = named_channels(&["R", "G", "B"], &rgb, false);
        chans.extend(named_channels(
            &["normal.X", "normal.Y", "normal.Z"],
            &normal,
            false,
        ));
        let p = write(
            &s,
            "beauty_normal.exr",
            vec![layer(
                (3, 2),
                LayerAttributes::default(),
                Encoding::FAST_LOSSLESS,
                chans,
            )],
        );
        check_exact(
            &decode_file(&p, "", &lim).unwrap(),
            w,
            h,
            3,
            Depth::F32,
            &rgb,
            "exr unprefixed",
        );
        check_exact(
            &decode_file(&p, "normal", &lim).unwrap(),
            w,
            h,
            3,
            Depth::F32,
            &normal,
            "exr normal.XYZ",
        );
    }

    #[test]
    fn exr_multi_part_by_part_name() {
        let s = Scratch::new("exrparts");
        let (w, h) = (3u32, 2u32);
        let beauty = pattern_f(w, h, 4);
        let depth: Vec<f32> = (0..6).map(|i| 100.0 + i as f32 * 1.5).collect();
        let l1 = layer(
            (3, 2),
            LayerAttributes::named("beauty"),
            Encoding::FAST_LOSSLESS,
            named_channels(&["R", "G", "B", "A"], &beauty, true),
        );
        let l2 = layer(
            (3, 2),
            LayerAttributes::named("depth"),
            Encoding::FAST_LOSSLESS,
            vec![channel("Z", &depth, false)],
        );
        let p = write(&s, "parts.exr", vec![l1, l2]);
        let lim = Limits::default();
        check_exact(
            &decode_file(&p, "", &lim).unwrap(),
            w,
            h,
            4,
            Depth::F16,
            &beauty,
            "exr part \"\"",
        );
        check_exact(
            &decode_file(&p, "beauty", &lim).unwrap(),
            w,
            h,
            4,
            Depth::F16,
            &beauty,
            "exr part beauty",
        );
        check_exact(
            &decode_file(&p, "depth", &lim).unwrap(),
            w,
            h,
            1,
            Depth::F32,
            &depth,
            "exr part depth",
        );
        assert_eq!(
            decode_file(&p, "Depth", &lim),
            Err(DecodeError::NoLayer {
                layer: "Depth".into(),
                available: vec!["beauty".into(), "depth".into()]
            })
        );
    }

    #[test]
    fn exr_hand_written_file() {
        let s = Scratch::new("exrhand");
        // 2 x 2, channels A and Y (sorted), data window (-1, 4)-(0, 5).
        let y = [[0.5f32, 1.0], [2.0, -0.25]];
        let a = [[1.0f32, 0.75], [0.125, 0.0]];
        let lines: Vec<Vec<Vec<u16>>> = (0..2)
            .map(|r| {
                vec![
                    a[r].iter().map(|&v| half_bits(v)).collect(),
                    y[r].iter().map(|&v| half_bits(v)).collect(),
                ]
            })
            .collect();
        let p = s.write("hand.exr", &exr_file(&["A", "Y"], (-1, 4, 0, 5), &lines));
        let want = [
            y[0][0], a[0][0], y[0][1], a[0][1], y[1][0], a[1][0], y[1][1], a[1][1],
        ];
        check_exact(
            &decode_ok(&p),
            2,
            2,
            2,
            Depth::F16,
            &want,
            "hand-written exr Y+A",
        );
    }

    #[test]
    fn exr_huge_header_is_refused_before_allocating() {
        let s = Scratch::new("exrhuge");
        let p = s.write(
            "huge.exr",
            &exr_file(&["B", "G", "R"], (0, 0, 99_999, 99_999), &[]),
        );
        let start = std::time::Instant::now();
        let (r, largest) = largest_allocation(|| decode(&p));
        assert_eq!(
            r,
            Err(DecodeError::TooLarge {
                width: 100_000,
                height: 100_000
            })
        );
        assert!(largest < 16 << 20, "largest allocation {largest} bytes");
        assert!(
            start.elapsed().as_secs_f64() < 2.0,
            "took {:?}",
            start.elapsed()
        );
    }

    #[test]
    fn exr_truncated_is_corrupt() {
        let s = Scratch::new("exrtrunc");
        let values = pattern_f(16, 16, 4);
        let l = layer(
            (16, 16),
            LayerAttributes::default(),
            Encoding::UNCOMPRESSED,
            named_channels(&["R", "G", "B", "A"], &values, false),
        );
        let p = write(&s, "full.exr", vec![l]);
        let bytes = std::fs::read(&p).unwrap();
        for cut in [bytes.len() / 2, 40, 9] {
            let t = s.write("cut.exr", &bytes[..cut]);
            match decode(&t) {
                Err(e @ DecodeError::Corrupt(_)) => println!("exr cut at {cut}: {e}"),
                other => panic!("exr cut at {cut}: want Corrupt, got {other:?}"),
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The bad-file catalogue.

#[test]
fn missing_file_is_not_found() {
    let s = Scratch::new("missing");
    let e = decode(&s.0.join("nope.png")).unwrap_err();
    assert_eq!(e, DecodeError::NotFound);
    assert!(e.to_string().contains("does not exist"), "{e}");
}

#[test]
fn directory_is_io_error() {
    let s = Scratch::new("dir");
    std::fs::create_dir_all(s.0.join("folder.png")).unwrap();
    match decode(&s.0.join("folder.png")) {
        Err(e @ DecodeError::Io(_)) => assert!(e.to_string().contains("directory"), "{e}"),
        other => panic!("a directory should give Io, got {other:?}"),
    }
}

#[test]
fn device_is_io_error() {
    let p = Path::new("/dev/null");
    if !p.exists() {
        println!("SKIP device_is_io_error: no /dev/null here");
        return;
    }
    match decode(p) {
        Err(e @ DecodeError::Io(_)) => assert!(e.to_string().contains("not a regular file"), "{e}"),
        other => panic!("/dev/null should give Io, got {other:?}"),
    }
}

#[test]
fn zero_byte_file_is_empty() {
    let s = Scratch::new("zero");
    for name in ["zero.png", "zero.exr", "zero"] {
        let e = decode(&s.write(name, &[])).unwrap_err();
        assert_eq!(e, DecodeError::Empty, "{name}");
        assert!(e.to_string().contains("empty"), "{e}");
    }
}

#[test]
fn random_garbage() {
    let s = Scratch::new("garbage");
    let mut rng = Lcg(12345);
    let mut bytes: Vec<u8> = (0..4096).map(|_| rng.next() as u8).collect();
    bytes[0] = 0x00; // matches no signature

    // Unknown extension: the format is unknown.
    match decode(&s.write("garbage.bin", &bytes)) {
        Err(e @ DecodeError::Unsupported(_)) => {
            assert!(e.to_string().contains("unknown image format"), "{e}")
        }
        other => panic!("garbage.bin: want Unsupported, got {other:?}"),
    }
    // A format extension whose signature is missing: corrupt, and the message says why.
    for (name, fmt) in [
        ("garbage.png", "PNG"),
        ("garbage.jpg", "JPEG"),
        ("garbage.exr", "OpenEXR"),
        ("garbage.tif", "TIFF"),
    ] {
        match decode(&s.write(name, &bytes)) {
            Err(e @ DecodeError::Corrupt(_)) => {
                let m = e.to_string();
                assert!(m.contains(fmt) && m.contains("signature"), "{name}: {m}");
            }
            other => panic!("{name}: want Corrupt, got {other:?}"),
        }
    }
}

/// Garbage after a valid signature, and mutated or truncated valid files of every format,
/// return an error or an image (never panic, never a decoder panic caught as "internal").
#[cfg(all(feature = "image-formats", feature = "openexr"))]
#[test]
fn garbage_after_signatures_and_mutated_files() {
    use image::{ExtendedColorType, ImageEncoder};
    let s = Scratch::new("mutate");
    let mut rng = Lcg(777);
    let lim = Limits {
        max_width: 512,
        max_height: 512,
        max_texels: 1 << 16,
    };
    let signatures: [&[u8]; 10] = [
        b"\x89PNG\r\n\x1a\n",
        &[0xff, 0xd8, 0xff],
        b"GIF89a",
        b"II*\0",
        b"MM\0*",
        &[0x76, 0x2f, 0x31, 0x01],
        b"#?RADIANCE\n",
        b"BM",
        &[0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0],
        &[0x76, 0x2f, 0x31, 0x01, 2, 0x12, 0, 0],
    ];
    for sig in signatures {
        for _ in 0..20 {
            let mut bytes = sig.to_vec();
            let n = (rng.next() % 300) as usize;
            bytes.extend((0..n).map(|_| rng.next() as u8));
            match decode_file(&s.write("sig.dat", &bytes), "", &lim) {
                Err(DecodeError::Corrupt(m)) => assert!(!m.contains("panic"), "{sig:?}: {m}"),
                Err(_) => {}
                Ok(img) => assert_eq!(
                    img.texels.len(),
                    (img.width * img.height * img.channels) as usize
                ),
            }
        }
    }

    // Valid small files of every format, then flipped bytes and truncations.
    let mut valid: Vec<(&str, Vec<u8>)> = Vec::new();
    let rgba = pattern8(6, 5, 4);
    valid.push(("png", png8(6, 5, 6, &rgba)));
    let mut b = Vec::new();
    image::codecs::jpeg::JpegEncoder::new(&mut b)
        .write_image(&pattern8(6, 5, 3), 6, 5, ExtendedColorType::Rgb8)
        .unwrap();
    valid.push(("jpg", b));
    let mut b = Vec::new();
    image::codecs::gif::GifEncoder::new(&mut b)
        .write_image(&rgba, 6, 5, ExtendedColorType::Rgba8)
        .unwrap();
    valid.push(("gif", b));
    let mut b = Vec::new();
    image::codecs::bmp::BmpEncoder::new(&mut b)
        .write_image(&rgba, 6, 5, ExtendedColorType::Rgba8)
        .unwrap();
    valid.push(("bmp", b));
    let mut b = Vec::new();
    image::codecs::tga::TgaEncoder::new(&mut b)
        .write_image(&rgba, 6, 5, ExtendedColorType::Rgba8)
        .unwrap();
    valid.push(("tga", b));
    let mut c = std::io::Cursor::new(Vec::new());
    image::codecs::tiff::TiffEncoder::new(&mut c)
        .write_image(&rgba, 6, 5, ExtendedColorType::Rgba8)
        .unwrap();
    valid.push(("tif", c.into_inner()));
    let px: Vec<[u8; 4]> = (0..30).map(|i| [i as u8, 2 * i as u8, 3, 130]).collect();
    valid.push(("hdr", hdr_file("#?RADIANCE", 6, 5, &px)));
    let lines: Vec<Vec<Vec<u16>>> = (0..5)
        .map(|_| vec![(0..6).map(|i| half_bits(i as f32 + 1.0)).collect()])
        .collect();
    valid.push(("exr", exr_file(&["Y"], (0, 0, 5, 4), &lines)));
    for (ext, good) in &valid {
        let name = format!("m.{ext}");
        assert!(
            decode_file(&s.write(&name, good), "", &lim).is_ok(),
            "valid {ext}"
        );
        for round in 0..150 {
            let mut bytes = good.clone();
            if round % 5 == 0 {
                bytes.truncate((rng.next() as usize) % bytes.len());
            } else {
                for _ in 0..1 + rng.next() % 4 {
                    let i = (rng.next() as usize) % bytes.len();
                    bytes[i] = rng.next() as u8;
                }
            }
            match decode_file(&s.write(&name, &bytes), "", &lim) {
                Err(DecodeError::Corrupt(m)) => {
                    assert!(!m.contains("panic"), "{ext} round {round}: {m}")
                }
                Err(_) => {}
                Ok(img) => assert_eq!(
                    img.texels.len(),
                    (img.width * img.height * img.channels) as usize
                ),
            }
        }
    }
}

#[test]
fn error_messages_are_sentences() {
    let all = [
        DecodeError::NotFound,
        DecodeError::Io("permission denied".into()),
        DecodeError::Unsupported("x".into()),
        DecodeError::Corrupt("y".into()),
        DecodeError::Empty,
        DecodeError::TooLarge {
            width: 7,
            height: 9,
        },
        DecodeError::NoLayer {
            layer: "a".into(),
            available: vec![],
        },
    ];
    for e in &all {
        let m = e.to_string();
        assert!(
            m.len() > 15 && !m.ends_with('.') && !m.contains('\n'),
            "{m:?}"
        );
        let _: &dyn std::error::Error = e;
    }
    assert!(all[5].to_string().contains("7 x 9"));
    assert!(all[6].to_string().contains("no named layers"));
}

#[test]
fn limits_check() {
    let d = Limits::default();
    assert_eq!(
        (d.max_width, d.max_height, d.max_texels),
        (32768, 32768, 1 << 28)
    );
    assert_eq!(d.check(1, 1), Ok(()));
    assert_eq!(d.check(16384, 16384), Ok(()));
    assert_eq!(d.check(0, 5), Err(DecodeError::Empty));
    assert_eq!(d.check(5, 0), Err(DecodeError::Empty));
    assert_eq!(
        d.check(32769, 1),
        Err(DecodeError::TooLarge {
            width: 32769,
            height: 1
        })
    );
    assert_eq!(
        d.check(1, 32769),
        Err(DecodeError::TooLarge {
            width: 1,
            height: 32769
        })
    );
    assert_eq!(
        d.check(32768, 16385),
        Err(DecodeError::TooLarge {
            width: 32768,
            height: 16385
        })
    );
    assert_eq!(
        d.check(u64::MAX, u64::MAX),
        Err(DecodeError::TooLarge {
            width: u64::MAX,
            height: u64::MAX
        })
    );
}

#[cfg(feature = "image-formats")]
mod bad_images {
    use super::*;

    #[test]
    fn truncated_png_is_corrupt() {
        let s = Scratch::new("pngtrunc");
        let samples = pattern8(64, 64, 3);
        let full = png8(64, 64, 2, &samples);
        for cut in [full.len() / 2, full.len() - 13, 40, 20, 9] {
            match decode(&s.write("cut.png", &full[..cut])) {
                Err(e @ DecodeError::Corrupt(_)) => {
                    let m = e.to_string();
                    println!("png cut at {cut}: {m}");
                    assert!(
                        m.contains("truncated") || m.contains("end of file") || m.contains("EOF"),
                        "cut {cut}: {m}"
                    );
                }
                other => panic!("png cut at {cut}: want Corrupt, got {other:?}"),
            }
        }
        // A wrong CRC is corrupt too.
        let mut bad = full.clone();
        bad[29] ^= 0xff; // IHDR's CRC
        assert!(matches!(
            decode(&s.write("crc.png", &bad)),
            Err(DecodeError::Corrupt(_))
        ));
    }

    #[test]
    fn png_header_claiming_100000_squared_fails_fast_with_too_large() {
        let s = Scratch::new("pnghuge");
        // Valid signature, IHDR (correct CRC) claiming 100000 x 100000 RGBA, one small IDAT.
        let mut bytes = b"\x89PNG\r\n\x1a\n".to_vec();
        png_chunk(&mut bytes, b"IHDR", &png_ihdr(100_000, 100_000, 8, 6));
        png_chunk(&mut bytes, b"IDAT", &zlib_stored(&[0u8; 64]));
        png_chunk(&mut bytes, b"IEND", &[]);
        let p = s.write("huge.png", &bytes);
        let start = std::time::Instant::now();
        let (r, largest) = largest_allocation(|| decode(&p));
        let e = r.unwrap_err();
        assert_eq!(
            e,
            DecodeError::TooLarge {
                width: 100_000,
                height: 100_000
            }
        );
        assert!(e.to_string().contains("100000 x 100000"), "{e}");
        assert!(largest < 16 << 20, "largest allocation {largest} bytes");
        assert!(
            start.elapsed().as_secs_f64() < 2.0,
            "took {:?}",
            start.elapsed()
        );
        // The tracker sees pixel buffers: a header within the limits (4000 x 4000 RGBA, with
        // too little data) gets its buffer allocated before the data runs out.
        let mut bytes = b"\x89PNG\r\n\x1a\n".to_vec();
        png_chunk(&mut bytes, b"IHDR", &png_ihdr(4000, 4000, 8, 6));
        png_chunk(&mut bytes, b"IDAT", &zlib_stored(&[0u8; 64]));
        png_chunk(&mut bytes, b"IEND", &[]);
        let p = s.write("big.png", &bytes);
        let (r, largest) = largest_allocation(|| decode(&p));
        assert!(matches!(r, Err(DecodeError::Corrupt(_))), "{r:?}");
        assert!(
            largest >= 4000 * 4000 * 4,
            "largest allocation {largest} bytes"
        );
    }

    #[test]
    fn zero_width_png_is_refused() {
        let s = Scratch::new("pngzero");
        let bytes = png_file(0, 3, 8, 0, &[], &[vec![], vec![], vec![]]);
        match decode(&s.write("w0.png", &bytes)) {
            Err(DecodeError::Empty) | Err(DecodeError::Corrupt(_)) => {}
            other => panic!("zero-width png: want Empty or Corrupt, got {other:?}"),
        }
    }

    #[test]
    fn custom_limits() {
        let s = Scratch::new("pnglim");
        let p = s.write("4x4.png", &png8(4, 4, 0, &pattern8(4, 4, 1)));
        let lim = |w, h, t| Limits {
            max_width: w,
            max_height: h,
            max_texels: t,
        };
        assert!(decode_file(&p, "", &lim(4, 4, 16)).is_ok());
        assert_eq!(
            decode_file(&p, "", &lim(3, 4, 16)),
            Err(DecodeError::TooLarge {
                width: 4,
                height: 4
            })
        );
        assert_eq!(
            decode_file(&p, "", &lim(4, 3, 16)),
            Err(DecodeError::TooLarge {
                width: 4,
                height: 4
            })
        );
        assert_eq!(
            decode_file(&p, "", &lim(4, 4, 15)),
            Err(DecodeError::TooLarge {
                width: 4,
                height: 4
            })
        );
    }

    #[test]
    fn layer_is_ignored_for_single_layer_formats() {
        let s = Scratch::new("pnglayer");
        let samples = pattern8(2, 2, 1);
        let p = s.write("g.png", &png8(2, 2, 0, &samples));
        let img = decode_file(&p, "diffuse", &Limits::default()).unwrap();
        check_exact(
            &img,
            2,
            2,
            1,
            Depth::U8,
            &norm8(&samples),
            "png with a layer name",
        );
    }
}

#[test]
fn texel_accessor() {
    let img = Image {
        width: 2,
        height: 1,
        channels: 2,
        depth: Depth::U8,
        texels: vec![1.0, 2.0, 3.0, 4.0],
    };
    assert_eq!(img.texel(1, 0), Some(&[3.0, 4.0][..]));
    assert_eq!(img.texel(2, 0), None);
    assert_eq!(img.texel(0, 1), None);
    assert!(Depth::F16.is_float() && !Depth::U16.is_float());
    assert_eq!(
        [Depth::U8, Depth::U16, Depth::F16, Depth::F32].map(Depth::bits),
        [8, 16, 16, 32]
    );
}

// ---------------------------------------------------------------------------------------------
// Without a decoder feature, its formats are Unsupported (the files are hand-written).

#[cfg(not(feature = "image-formats"))]
#[test]
fn image_formats_off_gives_unsupported() {
    let s = Scratch::new("noimg");
    let p = s.write("g.png", &png8(2, 2, 0, &pattern8(2, 2, 1)));
    match decode(&p) {
        Err(e @ DecodeError::Unsupported(_)) => {
            assert!(e.to_string().contains("image-formats"), "{e}")
        }
        other => panic!("want Unsupported, got {other:?}"),
    }
    let tga = tga_file(1, 1, 3, 8, 0, true, &[vec![7]]);
    assert!(matches!(
        decode(&s.write("g.tga", &tga)),
        Err(DecodeError::Unsupported(_))
    ));
}

#[cfg(not(feature = "openexr"))]
#[test]
fn openexr_off_gives_unsupported() {
    let s = Scratch::new("noexr");
    let lines = vec![vec![vec![half_bits(0.5)]]];
    let p = s.write("y.exr", &exr_file(&["Y"], (0, 0, 0, 0), &lines));
    match decode(&p) {
        Err(e @ DecodeError::Unsupported(_)) => assert!(e.to_string().contains("openexr"), "{e}"),
        other => panic!("want Unsupported, got {other:?}"),
    }
}

// ---------------------------------------------------------------------------------------------
// The reference test suite's images.

#[test]
fn testsuite_images() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/testsuite/resources/Images");
    let dir = if dir.is_dir() {
        dir
    } else {
        PathBuf::from("/work/shared/testsuite/resources/Images")
    };
    if !dir.is_dir() {
        println!("SKIP testsuite_images: {} is absent", dir.display());
        return;
    }
    let mut files = Vec::new();
    let mut stack = vec![dir.clone()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(!files.is_empty());
    let mut decoded = 0;
    for p in &files {
        let name = p.strip_prefix(&dir).unwrap().display().to_string();
        let ext = p
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        const EXR_BUILT: bool = cfg!(feature = "openexr");
        const IMAGE_BUILT: bool = cfg!(feature = "image-formats");
        let enabled = if ext == "exr" { EXR_BUILT } else { IMAGE_BUILT };
        let start = std::time::Instant::now();
        match decode(p) {
            Ok(img) => {
                println!(
                    "{name}: {} x {}, {} channels, {:?} ({:.0} ms)",
                    img.width,
                    img.height,
                    img.channels,
                    img.depth,
                    start.elapsed().as_secs_f64() * 1e3
                );
                assert_eq!(
                    img.texels.len(),
                    (img.width * img.height * img.channels) as usize
                );
                assert!(
                    img.texels.iter().all(|v| v.is_finite()),
                    "{name}: non-finite texel"
                );
                decoded += 1;
            }
            Err(e) => {
                println!("{name}: {e}");
                assert!(!enabled, "{name} should decode: {e}");
                assert!(matches!(e, DecodeError::Unsupported(_)), "{name}: {e:?}");
            }
        }
    }
    println!("decoded {decoded} of {} files", files.len());

    // cloth.png, .bmp and .tga hold the same picture (the BMP exactly; the TGA, which adds
    // alpha, within 2/255). The three store their rows in different orders (PNG top-down,
    // BMP bottom-up, TGA per its origin bit), so agreeing with the PNG, and disagreeing with
    // the PNG upside down, checks each row order on real files.
    if cfg!(feature = "image-formats") {
        let png = decode_ok(&dir.join("cloth.png"));
        let (w, h) = (png.width as usize, png.height as usize);
        let mean_diff = |o: &Image, flip: bool| -> f64 {
            let mut sum = 0.0f64;
            for y in 0..h {
                let oy = if flip { h - 1 - y } else { y };
                for x in 0..w {
                    let a = png.texel(x as u32, y as u32).unwrap();
                    let b = o.texel(x as u32, oy as u32).unwrap();
                    sum += (0..3).map(|c| f64::from((a[c] - b[c]).abs())).sum::<f64>();
                }
            }
            sum / (3 * w * h) as f64
        };
        for (other, tol) in [("cloth.bmp", 0.0), ("cloth.tga", 2.0 / 255.0)] {
            let o = decode_ok(&dir.join(other));
            assert_eq!((o.width, o.height), (png.width, png.height), "{other}");
            let max = png
                .texels
                .chunks(png.channels as usize)
                .zip(o.texels.chunks(o.channels as usize))
                .map(|(a, b)| (0..3).map(|c| (a[c] - b[c]).abs()).fold(0.0f32, f32::max))
                .fold(0.0f32, f32::max);
            let (same, flipped) = (mean_diff(&o, false), mean_diff(&o, true));
            println!("cloth.png vs {other}: max rgb difference {max}, mean {same:.2e} (upside down: {flipped:.2e})");
            assert!(max <= tol + 1e-6, "{other} differs from cloth.png by {max}");
            assert!(
                flipped > 0.01 && flipped > 100.0 * same,
                "{other}: upside-down comparison should differ"
            );
        }
    }
}
