//! Front end: .mtlx files to a [`Document`]: XML parsing with spans, `xi:include`, the version
//! upgrade to 1.39.

mod upgrade;
pub(crate) mod xml;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::diag::{Diagnostic, Error, Result, Span};
use crate::document::{Document, ElemId, Element};

/// Where includes and library folders are searched, and the loader's limits.
#[derive(Clone, Debug)]
pub struct LoadOptions {
    /// `--path` folders, searched after the including file's folder.
    pub search_paths: Vec<PathBuf>,
    /// Also search the folders in `MATERIALX_SEARCH_PATH` (after `search_paths`).
    pub use_env_search_path: bool,
    /// Largest accepted document, in bytes: each file read (the document and each of its
    /// includes), and the text given to [`load_str`].
    pub max_file_bytes: u64,
    /// Deepest include chain.
    pub max_include_depth: usize,
    /// Most includes read in one load, all files together (a file included twice counts
    /// twice): bounds a document whose files each include the next one several times.
    pub max_includes: usize,
}

impl Default for LoadOptions {
    fn default() -> Self {
        LoadOptions {
            search_paths: vec![],
            use_env_search_path: true,
            max_file_bytes: 256 << 20,
            max_include_depth: 64,
            max_includes: 4096,
        }
    }
}

/// File names that name the built-in library: including them is a no-op (it is always loaded).
const BUILTIN_INCLUDES: &[&str] = &["stdlib_defs.mtlx", "stdlib_ng.mtlx"];

/// Every `.mtlx` file below `dir` (recursively), sorted by path.
pub fn mtlx_files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files = vec![];
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d)? {
            let p = entry?.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().and_then(|s| s.to_str()) == Some("mtlx") {
                files.push(p);
            }
        }
    }
    files.sort();
    Ok(files)
}

/// Loads a document from a file, merging its includes and upgrading it to 1.39.
pub fn load_file(path: &Path, opts: &LoadOptions) -> Result<Document> {
    let mut chain = vec![];
    let file: Arc<str> = Arc::from(path.display().to_string());
    let text = read_text(path, &file, None, opts)?;
    load_text(&text, file, Some(path), opts, &mut chain, &mut 0)
}

/// Loads a document from text; includes resolve against the current folder and the search paths.
pub fn load_str(text: &str, name: &str, opts: &LoadOptions) -> Result<Document> {
    if text.len() as u64 > opts.max_file_bytes {
        let span = Span {
            file: Arc::from(name),
            line: 1,
            col: 1,
        };
        return Err(Diagnostic::new(
            span,
            "",
            format!(
                "the document is {} bytes, more than the limit of {} bytes (LoadOptions::max_file_bytes)",
                text.len(),
                opts.max_file_bytes
            ),
        )
        .into());
    }
    let mut chain = vec![];
    load_text(text, Arc::from(name), None, opts, &mut chain, &mut 0)
}

fn read_text(
    path: &Path,
    file: &Arc<str>,
    at: Option<&Span>,
    opts: &LoadOptions,
) -> Result<String> {
    let span = at.cloned().unwrap_or(Span {
        file: file.clone(),
        line: 1,
        col: 1,
    });
    let meta = std::fs::metadata(path).map_err(|e| {
        Diagnostic::new(
            span.clone(),
            "",
            format!("cannot read {}: {e}", path.display()),
        )
    })?;
    if !meta.is_file() {
        return Err(Diagnostic::new(
            span,
            "",
            format!(
                "cannot read {}: not a regular file (a folder, device, pipe or socket)",
                path.display()
            ),
        )
        .into());
    }
    let too_big = |len: u64| {
        Diagnostic::new(
            span.clone(),
            "",
            format!(
                "{} is {len} bytes, more than the limit of {} bytes (LoadOptions::max_file_bytes)",
                path.display(),
                opts.max_file_bytes
            ),
        )
    };
    if meta.len() > opts.max_file_bytes {
        return Err(too_big(meta.len()).into());
    }
    // Read at most one byte past the limit: a file that grows after the check is caught too.
    let mut bytes = vec![];
    std::fs::File::open(path)
        .and_then(|f| {
            use std::io::Read;
            f.take(opts.max_file_bytes.saturating_add(1))
                .read_to_end(&mut bytes)
        })
        .map_err(|e| {
            Diagnostic::new(
                span.clone(),
                "",
                format!("cannot read {}: {e}", path.display()),
            )
        })?;
    if bytes.len() as u64 > opts.max_file_bytes {
        return Err(too_big(bytes.len() as u64).into());
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = good.iter().filter(|b| **b == b'\n').count() as u32 + 1;
        let line_start = good
            .iter()
            .rposition(|b| *b == b'\n')
            .map(|p| p + 1)
            .unwrap_or(0);
        let col = String::from_utf8_lossy(&good[line_start..]).chars().count() as u32 + 1;
        Diagnostic::new(
            Span {
                file: file.clone(),
                line,
                col,
            },
            "",
            format!(
                "{} is not UTF-8 text: invalid byte sequence here",
                path.display()
            ),
        )
        .into()
    })
}

fn load_text(
    text: &str,
    file: Arc<str>,
    path: Option<&Path>,
    opts: &LoadOptions,
    chain: &mut Vec<PathBuf>,
    includes: &mut usize,
) -> Result<Document> {
    let elements = xml::parse(text, file.clone())?;
    let mut doc = Document {
        elements,
        file: file.clone(),
        source_version: String::new(),
        names: Default::default(),
    };
    let root = doc.root();
    if root.category != "materialx" {
        return Err(Diagnostic::new(
            root.span.clone(),
            "",
            format!("the root element is <{}>, not <materialx>", root.category),
        )
        .into());
    }
    doc.source_version = root.attr("version").unwrap_or("").to_string();
    check_names(&doc)?;
    if let Some(p) = path {
        chain.push(std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf()));
    }
    merge_includes(&mut doc, path, opts, chain, includes)?;
    if path.is_some() {
        chain.pop();
    }
    upgrade::upgrade(&mut doc)?;
    doc.reindex();
    Ok(doc)
}

/// Duplicate names among siblings are an error (MaterialX requires unique names).
fn check_names(doc: &Document) -> Result<()> {
    let mut errors = vec![];
    for id in doc.descendants(Document::ROOT) {
        let mut seen: std::collections::HashMap<&str, ElemId> = Default::default();
        for c in doc.children(id) {
            let e = doc.get(c);
            if e.name.is_empty() || e.category == "xi:include" {
                continue;
            }
            if let Some(prev) = seen.insert(e.name.as_str(), c) {
                let p = doc.get(prev);
                errors.push(
                    Diagnostic::new(
                        e.span.clone(),
                        doc.path(c),
                        format!(
                            "duplicate name '{}': a sibling <{}> has it too",
                            e.name, p.category
                        ),
                    )
                    .note(format!("first defined at {}", p.span)),
                );
            }
        }
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Error {
            diagnostics: errors,
        })
    }
}

fn search_include(href: &str, base: Option<&Path>, opts: &LoadOptions) -> Option<PathBuf> {
    let h = Path::new(href);
    if h.is_absolute() {
        return h.is_file().then(|| h.to_path_buf());
    }
    let mut dirs: Vec<PathBuf> = vec![];
    match base.and_then(|b| b.parent()) {
        Some(d) => dirs.push(d.to_path_buf()),
        None => dirs.push(PathBuf::from(".")),
    }
    dirs.extend(opts.search_paths.iter().cloned());
    if opts.use_env_search_path {
        if let Some(v) = std::env::var_os("MATERIALX_SEARCH_PATH") {
            dirs.extend(std::env::split_paths(&v));
        }
    }
    dirs.into_iter().map(|d| d.join(h)).find(|p| p.is_file())
}

/// Replaces each `xi:include` child of the root with the included document's elements:
/// included content comes first (as in MaterialX), inherited root attributes (fileprefix,
/// geomprefix, colorspace, namespace) are copied onto each imported element that lacks them,
/// and elements whose name the document already has are skipped.
fn merge_includes(
    doc: &mut Document,
    path: Option<&Path>,
    opts: &LoadOptions,
    chain: &mut Vec<PathBuf>,
    read: &mut usize,
) -> Result<()> {
    let includes: Vec<ElemId> = doc.children_of(Document::ROOT, "xi:include").collect();
    if includes.is_empty() {
        return Ok(());
    }
    let mut imported: Vec<Element> = vec![];
    for inc in &includes {
        let e = doc.get(*inc).clone();
        let Some(href) = e.attr_nonempty("href") else {
            return Err(Diagnostic::new(
                e.span.clone(),
                "xi:include",
                "xi:include has no href attribute",
            )
            .into());
        };
        let file_name = Path::new(href)
            .file_name()
            .and_then(|s| s.to_str())
            .unwrap_or("");
        let found = search_include(href, path, opts);
        let Some(found) = found else {
            if BUILTIN_INCLUDES.contains(&file_name) {
                continue; // the built-in library is always present
            }
            return Err(Diagnostic::new(
                e.attr_span("href").clone(),
                "xi:include",
                format!("included file '{href}' not found"),
            )
            .note("searched the including file's folder, --path folders, MATERIALX_SEARCH_PATH")
            .into());
        };
        let canon = std::fs::canonicalize(&found).unwrap_or(found.clone());
        if chain.contains(&canon) {
            let mut d = Diagnostic::new(
                e.attr_span("href").clone(),
                "xi:include",
                format!("recursive include of '{href}'"),
            );
            for c in chain.iter() {
                d = d.note(format!("included from {}", c.display()));
            }
            return Err(d.into());
        }
        *read += 1;
        if *read > opts.max_includes {
            return Err(Diagnostic::new(
                e.attr_span("href").clone(),
                "xi:include",
                format!(
                    "more than {} includes in one load (LoadOptions::max_includes)",
                    opts.max_includes
                ),
            )
            .into());
        }
        if chain.len() >= opts.max_include_depth {
            return Err(Diagnostic::new(
                e.attr_span("href").clone(),
                "xi:include",
                format!(
                    "include depth exceeds the limit of {} (LoadOptions::max_include_depth)",
                    opts.max_include_depth
                ),
            )
            .into());
        }
        let file: Arc<str> = Arc::from(found.display().to_string());
        let text = read_text(&found, &file, Some(e.attr_span("href")), opts)?;
        let including = e.attr_span("href").clone();
        let sub = load_text(&text, file, Some(&found), opts, chain, read).map_err(|mut err| {
            for d in &mut err.diagnostics {
                d.notes.push(format!("in the file included at {including}"));
            }
            err
        })?;
        let sub_root = sub.root().clone();
        for child in sub.children(Document::ROOT) {
            let mut copy = subtree(&sub, child);
            for inherited in ["fileprefix", "geomprefix", "colorspace", "namespace"] {
                if let Some(v) = sub_root.attr(inherited) {
                    if copy[0].attr(inherited).is_none() {
                        copy[0].set_attr(inherited, v);
                    }
                }
            }
            imported.extend(copy);
        }
    }
    splice(doc, &includes, imported);
    Ok(())
}

/// Copies the subtree at `id` into a list whose first element is its root and whose
/// `children` indices are relative positions in the list.
fn subtree(doc: &Document, id: ElemId) -> Vec<Element> {
    let order = doc.descendants(id);
    let pos: std::collections::HashMap<ElemId, u32> = order
        .iter()
        .enumerate()
        .map(|(i, e)| (*e, i as u32))
        .collect();
    order
        .iter()
        .map(|e| {
            let mut el = doc.get(*e).clone();
            el.children = el.children.iter().map(|c| ElemId(pos[c])).collect();
            el.parent = el.parent.and_then(|p| pos.get(&p).map(|x| ElemId(*x)));
            el
        })
        .collect()
}

/// Puts imported subtrees (flattened by [`subtree`], roots have `parent == None`) before the
/// document's own children and removes the include elements.
fn splice(doc: &mut Document, includes: &[ElemId], imported: Vec<Element>) {
    for inc in includes {
        doc.detach(*inc);
    }
    let own: Vec<ElemId> = doc.get(Document::ROOT).children.clone();
    let existing: std::collections::HashSet<String> =
        own.iter().map(|c| doc.get(*c).name.clone()).collect();
    let mut names_seen = existing.clone();
    let mut new_roots = vec![];
    let mut i = 0;
    while i < imported.len() {
        // Group: a root and its following descendants (until the next root).
        let mut j = i + 1;
        while j < imported.len() && imported[j].parent.is_some() {
            j += 1;
        }
        let group = &imported[i..j];
        let name = group[0].name.clone();
        if name.is_empty() || names_seen.insert(name) {
            let base = doc.elements.len() as u32;
            for el in group {
                let mut el = el.clone();
                el.children = el.children.iter().map(|c| ElemId(base + c.0)).collect();
                el.parent = Some(match el.parent {
                    Some(p) => ElemId(base + p.0),
                    None => Document::ROOT,
                });
                doc.elements.push(el);
            }
            new_roots.push(ElemId(base));
        }
        i = j;
    }
    new_roots.extend(own);
    doc.get_mut(Document::ROOT).children = new_roots;
}
