//! The texture store: one per host, shared by every compiled material and interpreter.
//!
//! * **Binding** ([`TextureStore::bind`]) happens when a graph is compiled, for the texture
//!   nodes that survived dead-node elimination only. It resolves the file name (relative
//!   names against the document's folder, then the search paths), checks that the path lies
//!   inside the allowed folders (the document's folder and the search paths, unless the
//!   store allows any path) and opens nothing.
//! * **Decoding** happens on the first lookup that needs the file, once per (path, layer)
//!   for the whole store, whichever material asks. A missing or unreadable file is decoded
//!   once too: its lookups give the node's `default`, and the store records one warning.
//! * **File-name tokens** are resolved per lookup: `<UDIM>` (1001 + floor(u) + 10 floor(v)),
//!   `<UVTILE>` (`u<U+1>_v<V+1>`), `{frame}` and `{0Nframe}` (the frame number, zero-padded
//!   to N digits). A tile lookup samples the tile at the coordinates within the tile.
//!   Tiles exist for 0 <= u, v < 10; other coordinates give the default and open nothing.

use std::collections::HashMap;
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, OnceLock, RwLock};

use super::decode::{self, Limits};
use super::sample::Texture;

/// How the store finds and reads files.
#[derive(Clone, Debug)]
pub struct StoreOptions {
    /// Folders searched after the document's folder; they are also allowed roots.
    pub search_paths: Vec<PathBuf>,
    /// Accept any path (an absolute path anywhere, `..` out of the roots).
    pub allow_any_path: bool,
    /// Size limits checked before a file's pixels are allocated.
    pub limits: Limits,
    /// Most bytes of texel data the store holds, all files together, counting each file's
    /// full mip chain (level 0 in its storage, the mip levels in f32) from the moment it
    /// decodes, whether or not its mip levels are ever built. A file that would go beyond it
    /// is not kept: its lookups give the node's default and the store records a warning that
    /// names the file and the limit. Before decoding, a file with more texels than could fit
    /// (at one byte per texel) is refused without allocating its pixels. The decoders'
    /// transient buffers (up to about 24 bytes per texel while a file decodes) are not
    /// counted. Which files fit, once the budget runs out, depends on the order of first
    /// lookups.
    pub max_total_bytes: u64,
    /// Filter footprints trilinearly instead of with the reference-matching elliptical
    /// weighted average (EWA, the default): cheaper, at a larger difference from the
    /// reference (`mxjit bench`'s `jit-trilinear` mode measures both). Applies to every
    /// texture node bound to the store.
    pub trilinear: bool,
}

impl Default for StoreOptions {
    /// No search paths, paths confined to the roots, [`Limits::default`], and 8 GiB of
    /// texel data at most.
    fn default() -> Self {
        StoreOptions {
            search_paths: vec![],
            allow_any_path: false,
            limits: Limits::default(),
            max_total_bytes: 8 << 30,
            trilinear: false,
        }
    }
}

/// Counters of what the store has done (see [`TextureStore::stats`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Distinct (path, layer) files bound by compiled graphs.
    pub bound: u64,
    /// Files opened for decoding (each at most once).
    pub opened: u64,
    /// Files that decoded successfully.
    pub decoded: u64,
    /// Files that were missing or could not be decoded.
    pub failed: u64,
    /// Bytes of texel data held (level 0 plus the mip levels built so far).
    pub bytes: u64,
}

/// Why a file name cannot be bound.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathError {
    /// The resolved path lies outside every allowed folder.
    OutsideRoots {
        /// The name as the document gives it.
        name: String,
        /// Where it resolves.
        resolved: PathBuf,
        /// The allowed folders.
        roots: Vec<PathBuf>,
    },
    /// The name has a malformed token (`{0frame}`, an unclosed `<`...).
    BadToken {
        /// The name as the document gives it.
        name: String,
        /// What is wrong.
        why: String,
    },
}

impl std::fmt::Display for PathError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PathError::OutsideRoots {
                name,
                resolved,
                roots,
            } => {
                let roots: Vec<String> = roots.iter().map(|r| r.display().to_string()).collect();
                write!(
                    f,
                    "texture file '{name}' resolves to {}, which is outside the allowed folders ({}); add its folder to the search paths or allow any path",
                    resolved.display(),
                    if roots.is_empty() { "none".to_string() } else { roots.join(", ") }
                )
            }
            PathError::BadToken { name, why } => write!(f, "texture file '{name}': {why}"),
        }
    }
}

impl std::error::Error for PathError {}

/// One (path, layer) file: decoded at most once.
#[derive(Debug)]
struct FileSlot {
    path: PathBuf,
    layer: String,
    tex: OnceLock<Option<Texture>>,
}

/// The texture store. Create one with [`TextureStore::new`] and share the `Arc`.
#[derive(Debug)]
pub struct TextureStore {
    opts: StoreOptions,
    roots: Vec<PathBuf>,
    files: Mutex<HashMap<(PathBuf, String), Arc<FileSlot>>>,
    opened: AtomicU64,
    decoded: AtomicU64,
    failed: AtomicU64,
    /// Bytes reserved against [`StoreOptions::max_total_bytes`] by the files decoded so far.
    reserved: AtomicU64,
    warnings: Mutex<Vec<String>>,
}

#[derive(Clone, Debug, PartialEq)]
enum Part {
    Lit(String),
    Udim,
    UvTile,
    Frame(usize),
}

/// A file name split at its tokens.
#[derive(Clone, Debug, PartialEq)]
struct Template {
    parts: Vec<Part>,
}

impl Template {
    fn parse(name: &str) -> Result<Template, PathError> {
        let bad = |why: &str| PathError::BadToken {
            name: name.to_string(),
            why: why.to_string(),
        };
        let mut parts = vec![];
        let mut lit = String::new();
        let mut rest = name;
        while !rest.is_empty() {
            if let Some(r) = rest.strip_prefix("<UDIM>") {
                parts.push(Part::Lit(std::mem::take(&mut lit)));
                parts.push(Part::Udim);
                rest = r;
            } else if let Some(r) = rest.strip_prefix("<UVTILE>") {
                parts.push(Part::Lit(std::mem::take(&mut lit)));
                parts.push(Part::UvTile);
                rest = r;
            } else if rest.starts_with('{') && rest[1..].contains("frame}") {
                let end = rest.find('}').ok_or_else(|| bad("unclosed '{'"))?;
                let tok = &rest[1..end];
                let width = if tok == "frame" {
                    0
                } else if let Some(n) = tok.strip_suffix("frame").and_then(|t| t.strip_prefix('0'))
                {
                    let w: usize = n.parse().map_err(|_| {
                        bad(&format!("'{{{tok}}}' is not {{frame}} or {{0Nframe}}"))
                    })?;
                    if !(1..=9).contains(&w) {
                        return Err(bad(&format!("'{{{tok}}}' pads to {w} digits (1 to 9)")));
                    }
                    w
                } else {
                    lit.push('{');
                    rest = &rest[1..];
                    continue;
                };
                parts.push(Part::Lit(std::mem::take(&mut lit)));
                parts.push(Part::Frame(width));
                rest = &rest[end + 1..];
            } else {
                let c = rest.chars().next().expect("non-empty");
                lit.push(c);
                rest = &rest[c.len_utf8()..];
            }
        }
        parts.push(Part::Lit(lit));
        parts.retain(|p| !matches!(p, Part::Lit(s) if s.is_empty()));
        Ok(Template { parts })
    }

    fn has_tiles(&self) -> bool {
        self.parts
            .iter()
            .any(|p| matches!(p, Part::Udim | Part::UvTile))
    }

    fn has_frame(&self) -> bool {
        self.parts.iter().any(|p| matches!(p, Part::Frame(_)))
    }

    /// The name with tile (tu, tv) (0-based) and `frame` substituted.
    fn expand(&self, tu: i32, tv: i32, frame: i32) -> String {
        let mut s = String::new();
        for p in &self.parts {
            match p {
                Part::Lit(l) => s.push_str(l),
                Part::Udim => s.push_str(&(1001 + tu + 10 * tv).to_string()),
                Part::UvTile => s.push_str(&format!("u{}_v{}", tu + 1, tv + 1)),
                Part::Frame(0) => s.push_str(&frame.to_string()),
                Part::Frame(w) => {
                    if frame < 0 {
                        s.push_str(&format!("-{:0w$}", frame.unsigned_abs(), w = *w))
                    } else {
                        s.push_str(&format!("{frame:0w$}", w = *w))
                    }
                }
            }
        }
        s
    }
}

/// Lexical normalization: removes `.` and resolves `..` against the preceding component.
fn normalize(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                // `..` at the root stays at the root; a relative path keeps leading `..`s.
                let ends_in_parent = out.components().next_back() == Some(Component::ParentDir);
                if ends_in_parent || (!out.pop() && !out.has_root()) {
                    out.push("..");
                }
            }
            c => out.push(c.as_os_str()),
        }
    }
    out
}

fn absolute(p: &Path) -> PathBuf {
    let p = if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir().unwrap_or_default().join(p)
    };
    let n = normalize(&p);
    std::fs::canonicalize(&n).unwrap_or(n)
}

impl TextureStore {
    /// The options the store was made with.
    pub fn options(&self) -> &StoreOptions {
        &self.opts
    }

    /// A new, empty store.
    pub fn new(opts: StoreOptions) -> Arc<TextureStore> {
        let roots = opts.search_paths.iter().map(|p| absolute(p)).collect();
        Arc::new(TextureStore {
            opts,
            roots,
            files: Mutex::new(HashMap::new()),
            opened: AtomicU64::new(0),
            decoded: AtomicU64::new(0),
            failed: AtomicU64::new(0),
            reserved: AtomicU64::new(0),
            warnings: Mutex::new(vec![]),
        })
    }

    /// Resolves `name` (after token substitution) for a document in `base_dir`: absolute
    /// names as they are, relative ones against `base_dir` and then each search path (the
    /// first that exists; `base_dir` when none does). Checks the roots.
    fn resolve(&self, name: &str, base_dir: Option<&Path>) -> Result<PathBuf, PathError> {
        let p = Path::new(name);
        let mut roots: Vec<PathBuf> = base_dir.map(absolute).into_iter().collect();
        roots.extend(self.roots.iter().cloned());
        let resolved = if p.is_absolute() {
            absolute(p)
        } else {
            let cands: Vec<PathBuf> = roots.iter().map(|r| absolute(&r.join(p))).collect();
            cands
                .iter()
                .find(|c| c.exists())
                .or(cands.first())
                .cloned()
                .unwrap_or_else(|| absolute(p))
        };
        if self.opts.allow_any_path || roots.iter().any(|r| resolved.starts_with(r)) {
            Ok(resolved)
        } else {
            Err(PathError::OutsideRoots {
                name: name.to_string(),
                resolved,
                roots,
            })
        }
    }

    fn slot(&self, path: PathBuf, layer: &str) -> Arc<FileSlot> {
        let mut files = self.files.lock().unwrap_or_else(|e| e.into_inner());
        files
            .entry((path.clone(), layer.to_string()))
            .or_insert_with(|| {
                Arc::new(FileSlot {
                    path,
                    layer: layer.to_string(),
                    tex: OnceLock::new(),
                })
            })
            .clone()
    }

    fn warn(&self, msg: String) {
        self.warnings
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(msg);
    }

    /// The decoded texture of a slot, decoding it on first use.
    fn texture<'s>(&self, slot: &'s FileSlot) -> Option<&'s Texture> {
        slot.tex
            .get_or_init(|| {
                self.opened.fetch_add(1, Ordering::Relaxed);
                // What is left of the memory budget bounds the texels of this file (at the
                // least one byte each, with 4/3 of that for the mip chain).
                let left = self
                    .opts
                    .max_total_bytes
                    .saturating_sub(self.reserved.load(Ordering::Relaxed));
                let limits = Limits {
                    max_texels: self.opts.limits.max_texels.min(left / 4 * 3),
                    ..self.opts.limits
                };
                let r = decode::decode_file(&slot.path, &slot.layer, &limits)
                    .map_err(|e| match e {
                        decode::DecodeError::TooLarge { width, height }
                            if self.opts.limits.check(width, height).is_ok()
                                && limits.check(width, height).is_err() =>
                        {
                            self.over_budget(width * height, left)
                        }
                        e => e.to_string(),
                    })
                    .and_then(|img| {
                        // 8- and 16-bit files keep their integers (v / 255 and v / 65535
                        // round back exactly).
                        let texels = match img.depth {
                            decode::Depth::U8 => super::Texels::U8(
                                img.texels
                                    .iter()
                                    .map(|v| (v * 255.0).round() as u8)
                                    .collect(),
                            ),
                            decode::Depth::U16 => super::Texels::U16(
                                img.texels
                                    .iter()
                                    .map(|v| (v * 65535.0).round() as u16)
                                    .collect(),
                            ),
                            _ => super::Texels::F32(img.texels),
                        };
                        Texture::from_texels(
                            img.width as usize,
                            img.height as usize,
                            img.channels as usize,
                            texels,
                        )
                        .ok_or_else(|| "the decoded image is empty".to_string())
                    })
                    .and_then(|t| self.reserve(&t).map(|()| t));
                match r {
                    Ok(t) => {
                        self.decoded.fetch_add(1, Ordering::Relaxed);
                        Some(t)
                    }
                    Err(e) => {
                        self.failed.fetch_add(1, Ordering::Relaxed);
                        let layer = if slot.layer.is_empty() {
                            String::new()
                        } else {
                            format!(" (layer '{}')", slot.layer)
                        };
                        self.warn(format!(
                            "texture {}{layer}: {e}; its nodes give their default",
                            slot.path.display()
                        ));
                        None
                    }
                }
            })
            .as_ref()
    }

    /// Reserves a decoded texture's bytes (level 0 and a full mip chain) against
    /// [`StoreOptions::max_total_bytes`], or says why it does not fit.
    fn reserve(&self, t: &Texture) -> Result<(), String> {
        let need = t.full_bytes() as u64;
        let limit = self.opts.max_total_bytes;
        self.reserved
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |held| {
                held.checked_add(need).filter(|&n| n <= limit)
            })
            .map(|_| ())
            .map_err(|held| {
                format!(
                    "the texture memory limit is reached: this file needs {need} bytes with its \
                     mip levels and the store holds {held} of its {limit} (StoreOptions::max_total_bytes)"
                )
            })
    }

    fn over_budget(&self, texels: u64, left: u64) -> String {
        format!(
            "the texture memory limit is reached: this file's {texels} texels do not fit in the \
             {left} bytes left of {} (StoreOptions::max_total_bytes)",
            self.opts.max_total_bytes
        )
    }

    /// Binds a texture node's `file` (and `layer`) for a document in `base_dir`. Opens
    /// nothing. An empty name binds to no file (lookups give the default).
    pub fn bind(
        self: &Arc<Self>,
        name: &str,
        layer: &str,
        base_dir: Option<&Path>,
    ) -> Result<Binding, PathError> {
        let template = Template::parse(name)?;
        let plain = if name.is_empty() {
            None
        } else if !template.has_tiles() && !template.has_frame() {
            let path = self.resolve(name, base_dir)?;
            Some(self.slot(path, layer))
        } else {
            // Check the roots with a representative expansion: tokens expand to digits and
            // `u`/`_v`, never to a separator or `..`, so every expansion stays where it is.
            self.resolve(&template.expand(0, 0, 1), base_dir)?;
            None
        };
        Ok(Binding {
            store: self.clone(),
            empty: name.is_empty(),
            template,
            layer: layer.to_string(),
            base_dir: base_dir.map(Path::to_path_buf),
            plain,
            expanded: RwLock::new(HashMap::new()),
        })
    }

    /// What the store has done so far.
    pub fn stats(&self) -> Stats {
        let files = self.files.lock().unwrap_or_else(|e| e.into_inner());
        let bytes = files
            .values()
            .filter_map(|s| s.tex.get().and_then(|t| t.as_ref()))
            .map(|t| t.bytes() as u64)
            .sum();
        Stats {
            bound: files.len() as u64,
            opened: self.opened.load(Ordering::Relaxed),
            decoded: self.decoded.load(Ordering::Relaxed),
            failed: self.failed.load(Ordering::Relaxed),
            bytes,
        }
    }

    /// The warnings recorded so far (one per file that could not be used).
    pub fn warnings(&self) -> Vec<String> {
        self.warnings
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }
}

/// Token expansions of a binding: (tile u, tile v, frame) to slot.
type Expansions = HashMap<(i32, i32, i32), Option<Arc<FileSlot>>>;

/// A texture node's file, bound to a store.
#[derive(Debug)]
pub struct Binding {
    store: Arc<TextureStore>,
    empty: bool,
    template: Template,
    layer: String,
    base_dir: Option<PathBuf>,
    plain: Option<Arc<FileSlot>>,
    /// Token expansions seen so far: (tile u, tile v, frame) to slot (`None`: outside the
    /// roots, which a symlink could cause).
    expanded: RwLock<Expansions>,
}

impl Binding {
    /// The file of a binding without `<UDIM>`, `<UVTILE>` or frame tokens when it does
    /// not exist (an empty name binds no file and is never missing).
    pub fn missing_file(&self) -> Option<&Path> {
        let slot = self.plain.as_ref()?;
        (!slot.path.exists()).then_some(slot.path.as_path())
    }

    /// Calls `f` with the texture for a lookup at `uv` in frame `frame` (`None` when the
    /// file is missing, unreadable or the name is empty) and the tile's origin, which the
    /// caller subtracts from `uv` to sample within the tile (`[0, 0]` unless the name has
    /// `<UDIM>`/`<UVTILE>`).
    pub fn with<R>(
        &self,
        uv: [f64; 2],
        frame: i32,
        f: impl FnOnce(Option<&Texture>, [f64; 2]) -> R,
    ) -> R {
        if self.empty {
            return f(None, [0.0; 2]);
        }
        if let Some(slot) = &self.plain {
            return f(self.store.texture(slot), [0.0; 2]);
        }
        let (mut tu, mut tv, mut origin) = (0, 0, [0.0; 2]);
        if self.template.has_tiles() {
            let (fu, fv) = (uv[0].floor(), uv[1].floor());
            if !(0.0..10.0).contains(&fu) || !(0.0..10.0).contains(&fv) {
                return f(None, [0.0; 2]);
            }
            tu = fu as i32;
            tv = fv as i32;
            origin = [fu, fv];
        }
        let fr = if self.template.has_frame() { frame } else { 0 };
        let key = (tu, tv, fr);
        let hit = self
            .expanded
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .get(&key)
            .cloned();
        let slot = match hit {
            Some(s) => s,
            None => {
                let name = self.template.expand(tu, tv, fr);
                let s = match self.store.resolve(&name, self.base_dir.as_deref()) {
                    Ok(p) => Some(self.store.slot(p, &self.layer)),
                    Err(e) => {
                        self.store
                            .warn(format!("{e}; its nodes give their default"));
                        None
                    }
                };
                self.expanded
                    .write()
                    .unwrap_or_else(|e| e.into_inner())
                    .entry(key)
                    .or_insert(s)
                    .clone()
            }
        };
        match slot {
            Some(s) => f(self.store.texture(&s), origin),
            None => f(None, origin),
        }
    }
}

/// What `frameendaction` does outside `framerange`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EndAction {
    /// The node's default.
    Constant,
    /// Hold the end frames.
    Clamp,
    /// Loop.
    Periodic,
    /// Ping-pong.
    Mirror,
}

/// A node's `framerange` and `frameendaction`, parsed once when the node is bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Frames {
    range: Option<(i64, i64)>,
    action: EndAction,
}

impl Default for Frames {
    fn default() -> Self {
        Frames {
            range: None,
            action: EndAction::Constant,
        }
    }
}

impl Frames {
    /// Parses `framerange` ("min-max"; empty or malformed: unbounded) and
    /// `frameendaction` (`constant`, `clamp`, `periodic`, `mirror`; anything else is
    /// `constant`).
    pub fn parse(framerange: &str, frameendaction: &str) -> Frames {
        let range = framerange.split_once('-').and_then(|(a, b)| {
            let (a, b) = (a.trim().parse::<i64>().ok()?, b.trim().parse::<i64>().ok()?);
            (a <= b).then_some((a, b))
        });
        let action = match frameendaction {
            "clamp" => EndAction::Clamp,
            "periodic" => EndAction::Periodic,
            "mirror" => EndAction::Mirror,
            _ => EndAction::Constant,
        };
        Frames { range, action }
    }

    /// The image frame for shading-context frame `frame` (truncated toward minus
    /// infinity; NaN is 0) with `frameoffset` added, mapped into the range by the end
    /// action: `constant` gives `None` outside the range (the node's default), `clamp`
    /// holds the end frames, `periodic` loops, `mirror` ping-pongs.
    pub fn frame(&self, frame: f32, frameoffset: i32) -> Option<i32> {
        let base = if frame.is_nan() {
            0
        } else {
            frame.floor().clamp(-1e9, 1e9) as i64
        };
        let f = base + frameoffset as i64;
        let Some((lo, hi)) = self.range else {
            return Some(f.clamp(i32::MIN as i64, i32::MAX as i64) as i32);
        };
        if (lo..=hi).contains(&f) {
            return Some(f as i32);
        }
        let n = hi - lo + 1;
        let r = match self.action {
            EndAction::Clamp => f.clamp(lo, hi),
            EndAction::Periodic => lo + (f - lo).rem_euclid(n),
            EndAction::Mirror => {
                let m = (f - lo).rem_euclid(2 * n);
                lo + if m >= n { 2 * n - 1 - m } else { m }
            }
            EndAction::Constant => return None,
        };
        Some(r as i32)
    }
}

/// [`Frames::parse`] then [`Frames::frame`].
pub fn image_frame(
    frame: f32,
    framerange: &str,
    frameoffset: i32,
    frameendaction: &str,
) -> Option<i32> {
    Frames::parse(framerange, frameendaction).frame(frame, frameoffset)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn templates() {
        let t = Template::parse("a/grid.<UDIM>.png").unwrap();
        assert!(t.has_tiles() && !t.has_frame());
        assert_eq!(t.expand(1, 1, 0), "a/grid.1012.png");
        let t = Template::parse("x_<UVTILE>_{04frame}.exr").unwrap();
        assert_eq!(t.expand(0, 2, 7), "x_u1_v3_0007.exr");
        let t = Template::parse("f.{frame}.tif").unwrap();
        assert_eq!(t.expand(0, 0, -3), "f.-3.tif");
        assert!(Template::parse("f.{0frame}.tif").is_err());
        assert_eq!(
            Template::parse("{not a token}.png")
                .unwrap()
                .expand(0, 0, 0),
            "{not a token}.png"
        );
    }

    #[test]
    fn frames() {
        assert_eq!(image_frame(5.7, "", 2, "constant"), Some(7));
        assert_eq!(image_frame(12.0, "1-10", 0, "constant"), None);
        assert_eq!(image_frame(12.0, "1-10", 0, "clamp"), Some(10));
        assert_eq!(image_frame(0.0, "1-10", 0, "clamp"), Some(1));
        assert_eq!(image_frame(11.0, "1-10", 0, "periodic"), Some(1));
        assert_eq!(image_frame(11.0, "1-10", 0, "mirror"), Some(10));
        assert_eq!(image_frame(21.0, "1-10", 0, "mirror"), Some(1));
        assert_eq!(image_frame(f32::NAN, "1-10", 1, "constant"), Some(1));
        assert_eq!(
            image_frame(f32::INFINITY, "", i32::MAX, "x"),
            Some(i32::MAX)
        );
    }

    #[test]
    fn normalization() {
        assert_eq!(
            normalize(Path::new("/a/b/../c/./d")),
            PathBuf::from("/a/c/d")
        );
        assert_eq!(normalize(Path::new("/a/../../etc")), PathBuf::from("/etc"));
    }
}
