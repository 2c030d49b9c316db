//! `mxjit repl`: load a document, edit its graph, see values at once.
//!
//! A [`Repl`] holds the document being edited and a cache of compiled outputs (one
//! [`CompiledMaterial`] per output asked for). Every numeric, boolean and integer `value`
//! of the document's inputs is compiled as a run-time parameter ([`BuildOptions::params`]),
//! so a value edit (`set` of such an input) updates the compiled outputs in place with
//! `set_param`: no recompile. A topology edit (`connect`, `add`, `delete`, a `set` that
//! adds an input, replaces a connection or changes a string) recompiles only the cached
//! outputs whose upstream graph (before or after the edit) holds the edited element.
//! [`Repl::compiles`] counts compilations; `time` prints it with the last latencies.
//!
//! Errors are returned as text and the session goes on. [`Repl::run_line`] runs one
//! command; the binary reads lines with rustyline on a terminal and plainly from a pipe.

use std::collections::{BTreeMap, HashSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use mxjit_runtime::ShadingContext;

use crate::images::{parse_size, write_image, Format};
use mxjit::codegen::{CompiledMaterial, OptLevel};
use mxjit::diag::Span;
use mxjit::document::{Attr, Document, ElemId, Element};
use mxjit::front::LoadOptions;
use mxjit::ir::{BuildOptions, Graph};
use mxjit::library::Library;
use mxjit::texture::{StoreOptions, TextureStore};
use mxjit::types::{Type, Value};

/// The commands, for `help`.
pub const HELP: &str = "\
load FILE                     load a document (discards edits)
outputs                       list the outputs (* compiled)
nodes                         list the node instances: path, category, type, nodedef
show NODE                     a node's inputs: values, connections, defaults
eval OUTPUT [u v | at x y z]  evaluate at texture coordinate (u, v) (default 0.5 0.5)
                              or at position (x, y, z)
set NODE.INPUT VALUE          set an input's value (no recompile for numbers)
connect NODE.INPUT SRC[.OUT]  connect an input to a node (or nodegraph) output;
connect OUTPUT SRC[.OUT]      or point an output element at it
add NAME CATEGORY TYPE        add a node (NAME may be NODEGRAPH/NAME; CATEGORY output
                              adds an output element)
delete NODE                   delete a node; inputs it fed fall back to their defaults
bake OUTPUT SIZE FILE         bake to FILE (.png or .exr), SIZE N or WxH (as mxjit bake)
ir OUTPUT                     print the IR of an output
clif OUTPUT                   print the Cranelift IR of an output
time                          last compile and evaluation latency, compiles so far
undo                          undo the last edit
save FILE                     write the edited document as .mtlx
help                          this list
quit                          leave (also end of input)";

struct Entry {
    graph: Graph,
    cm: CompiledMaterial,
    /// The document elements (nodes, nodegraphs, outputs) the output reaches.
    reach: HashSet<ElemId>,
}

enum Undo {
    /// A value edit: the input and its previous value text.
    Value { input: ElemId, old: String },
    /// A topology edit: the document before it and the element it edited.
    Doc { doc: Box<Document>, touched: ElemId },
}

/// An interactive session.
pub struct Repl {
    base: Library,
    load: LoadOptions,
    search: Vec<PathBuf>,
    doc: Document,
    store: Arc<TextureStore>,
    cache: BTreeMap<String, Entry>,
    undo: Vec<Undo>,
    compiles: usize,
    last_compile: Option<Duration>,
    last_eval: Option<Duration>,
}

fn empty_doc() -> Document {
    mxjit::front::load_str(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\" />\n",
        "<repl>",
        &LoadOptions::default(),
    )
    .unwrap_or_else(|_| unreachable!("the empty document loads"))
}

impl Repl {
    /// A session over `base` (the stdlib plus `--library` folders), loading includes and
    /// textures from `search` too; no document (an empty one) until `load`.
    pub fn new(base: Library, search: Vec<PathBuf>) -> Repl {
        Repl {
            base,
            load: LoadOptions {
                search_paths: search.clone(),
                ..LoadOptions::default()
            },
            store: Self::new_store(&search),
            search,
            doc: empty_doc(),
            cache: BTreeMap::new(),
            undo: vec![],
            compiles: 0,
            last_compile: None,
            last_eval: None,
        }
    }

    fn new_store(search: &[PathBuf]) -> Arc<TextureStore> {
        TextureStore::new(StoreOptions {
            search_paths: search.to_vec(),
            ..Default::default()
        })
    }

    /// Compilations so far (each output compiled or recompiled counts one).
    pub fn compiles(&self) -> usize {
        self.compiles
    }

    /// The document as edited.
    pub fn document(&self) -> &Document {
        &self.doc
    }

    /// Loads a document, discarding the session's edits and compiled outputs.
    pub fn load(&mut self, path: &Path) -> Result<String, String> {
        let doc = mxjit::front::load_file(path, &self.load).map_err(|e| e.to_string())?;
        self.doc = doc;
        self.cache.clear();
        self.undo.clear();
        self.store = Self::new_store(&self.search);
        let outputs: Vec<String> = mxjit::resolve::outputs(&self.doc)
            .into_iter()
            .map(|r| r.path)
            .collect();
        // The document's warnings and notes, once: from one build of every output (the
        // IR only; outputs compile on first use).
        // (A library error shows when an output is used.)
        let mut msg = format!("loaded {} ({} outputs)", path.display(), outputs.len());
        if let Ok((doc, lib)) = self.library() {
            let built = mxjit::ir::build_each(&lib, &doc, &outputs, &BuildOptions::default());
            for d in lib.warnings.iter().chain(&built.warnings) {
                msg.push_str(&format!("\n{d}"));
            }
        }
        Ok(msg)
    }

    /// Runs one command line; `Ok` holds what to print (maybe empty).
    pub fn run_line(&mut self, line: &str) -> Result<String, String> {
        let words: Vec<&str> = line.split_whitespace().collect();
        let Some((&cmd, args)) = words.split_first() else {
            return Ok(String::new());
        };
        let want = |n: usize, usage: &str| {
            if args.len() == n {
                Ok(())
            } else {
                Err(format!("usage: {usage}"))
            }
        };
        match cmd {
            "help" | "?" => Ok(HELP.to_string()),
            "load" => {
                want(1, "load FILE")?;
                self.load(Path::new(args[0]))
            }
            "outputs" => Ok(self.outputs()),
            "nodes" => self.nodes(),
            "show" => {
                want(1, "show NODE")?;
                self.show(args[0])
            }
            "eval" => self.eval(args),
            "set" => {
                if args.len() < 2 {
                    return Err("usage: set NODE.INPUT VALUE".into());
                }
                // A value may contain spaces ("0.5, 0.25, 1").
                let value = line
                    .trim_start()
                    .strip_prefix("set")
                    .map(str::trim_start)
                    .and_then(|r| r.strip_prefix(args[0]))
                    .map(str::trim)
                    .unwrap_or("");
                self.set(args[0], value)
            }
            "connect" => {
                want(2, "connect NODE.INPUT SRC[.OUTPUT]")?;
                self.connect(args[0], args[1])
            }
            "add" => {
                want(3, "add NAME CATEGORY TYPE")?;
                self.add(args[0], args[1], args[2])
            }
            "delete" => {
                want(1, "delete NODE")?;
                self.delete(args[0])
            }
            "bake" => {
                want(3, "bake OUTPUT SIZE FILE")?;
                self.bake(args[0], args[1], Path::new(args[2]))
            }
            "ir" => {
                want(1, "ir OUTPUT")?;
                Ok(mxjit::ir::print(&self.entry(args[0])?.graph))
            }
            "clif" => {
                want(1, "clif OUTPUT")?;
                mxjit::codegen::clif_text(&self.entry(args[0])?.graph).map_err(|e| e.to_string())
            }
            "time" => Ok(self.time()),
            "undo" => self.undo(),
            "save" => {
                want(1, "save FILE")?;
                std::fs::write(args[0], self.doc.to_xml())
                    .map(|_| format!("saved {}", args[0]))
                    .map_err(|e| format!("{}: {e}", args[0]))
            }
            _ => Err(format!("unknown command '{cmd}' (help lists them)")),
        }
    }

    fn time(&self) -> String {
        let ms = |d: Option<Duration>| {
            d.map_or("-".to_string(), |d| {
                format!("{:.3} ms", d.as_secs_f64() * 1e3)
            })
        };
        let us = |d: Option<Duration>| {
            d.map_or("-".to_string(), |d| {
                format!("{:.2} us", d.as_secs_f64() * 1e6)
            })
        };
        format!(
            "last compile {}, last evaluation {}, compiles {}",
            ms(self.last_compile),
            us(self.last_eval),
            self.compiles
        )
    }

    fn outputs(&self) -> String {
        let mut s = String::new();
        for r in mxjit::resolve::outputs(&self.doc) {
            let star = if self.cache.contains_key(&r.path) {
                " *"
            } else {
                ""
            };
            let _ = writeln!(s, "{}\t{}{star}", r.path, r.ty);
        }
        s.trim_end().to_string()
    }

    fn library(&self) -> Result<(Arc<Document>, Library), String> {
        let doc = Arc::new(self.doc.clone());
        let lib = self.base.for_document(&doc).map_err(|e| e.to_string())?;
        Ok((doc, lib))
    }

    fn nodes(&self) -> Result<String, String> {
        let (doc, lib) = self.library()?;
        let mut s = String::new();
        for (path, category, ty, nd) in mxjit::resolve::resolve_table(&lib, &doc) {
            let _ = writeln!(
                s,
                "{path}\t{category}\t{ty}\t{}",
                nd.as_deref().unwrap_or("-")
            );
        }
        Ok(s.trim_end().to_string())
    }

    /// The element at a path of names (`ng/add1`).
    fn find(&self, path: &str) -> Result<ElemId, String> {
        let mut cur = Document::ROOT;
        for name in path.split('/') {
            cur = self
                .doc
                .children(cur)
                .find(|c| self.doc.get(*c).name == name)
                .ok_or_else(|| format!("no element '{path}'"))?;
        }
        Ok(cur)
    }

    fn show(&self, node: &str) -> Result<String, String> {
        let id = self.find(node)?;
        let (doc, lib) = self.library()?;
        let e = self.doc.get(id);
        let mut s = format!("{} {} {}", e.category, node, e.attr("type").unwrap_or(""));
        let nd = mxjit::resolve::nodedef_for(&lib, &doc, id)
            .ok()
            .map(|d| lib.get(d).clone());
        if let Some(nd) = &nd {
            let _ = write!(s, " ({})", nd.name);
        }
        let describe = |i: ElemId| {
            let e = self.doc.get(i);
            if let Some(n) = e.attr_nonempty("nodename") {
                match e.attr_nonempty("output") {
                    Some(o) => format!("<- {n}.{o}"),
                    None => format!("<- {n}"),
                }
            } else if let Some(g) = e.attr_nonempty("nodegraph") {
                format!("<- {g}.{}", e.attr("output").unwrap_or(""))
            } else if let Some(f) = e.attr_nonempty("interfacename") {
                format!("<- interface {f}")
            } else {
                format!("= {}", e.attr("value").unwrap_or(""))
            }
        };
        let mut seen = HashSet::new();
        for p in nd.iter().flat_map(|nd| &nd.inputs) {
            seen.insert(p.name.clone());
            match self.doc.child(id, &p.name) {
                Some(i) => {
                    let _ = write!(s, "\n  {} {} {}", p.name, p.ty, describe(i));
                }
                None => {
                    let d = match (&p.value, &p.defaultgeomprop) {
                        (_, Some(g)) => format!("geomprop {g}"),
                        (Some(v), _) => v.to_string(),
                        (None, _) => "0".into(),
                    };
                    let _ = write!(s, "\n  {} {} (default {d})", p.name, p.ty);
                }
            }
        }
        for i in self.doc.children_of(id, "input") {
            let e = self.doc.get(i);
            if !seen.contains(&e.name) {
                let ty = e.attr("type").unwrap_or("");
                let _ = write!(s, "\n  {} {ty} {}", e.name, describe(i));
            }
        }
        Ok(s)
    }

    /// Every input path whose value can be a run-time parameter.
    fn value_inputs(&self) -> Vec<String> {
        self.doc
            .descendants(Document::ROOT)
            .into_iter()
            .filter(|&i| {
                let e = self.doc.get(i);
                e.category == "input" && e.attr("value").is_some() && param_type(e)
            })
            .map(|i| self.doc.path(i))
            .collect()
    }

    /// The compiled output, compiling it if needed.
    fn entry(&mut self, output: &str) -> Result<&Entry, String> {
        if !self.cache.contains_key(output) {
            let e = self.compile(output)?;
            self.cache.insert(output.to_string(), e);
        }
        Ok(&self.cache[output])
    }

    fn compile(&mut self, output: &str) -> Result<Entry, String> {
        self.compile_many(&[output.to_string()])?.remove(0)
    }

    /// Compiles `outputs`, built together ([`mxjit::ir::build_each`]: what they share is
    /// built once); each compiles or fails on its own.
    fn compile_many(&mut self, outputs: &[String]) -> Result<Vec<Result<Entry, String>>, String> {
        let t = Instant::now();
        let (doc, lib) = self.library()?;
        let opts = BuildOptions {
            params: self.value_inputs(),
            ..Default::default()
        };
        let built = mxjit::ir::build_each(&lib, &doc, outputs, &opts);
        let mut entries = vec![];
        for (output, graph) in outputs.iter().zip(built.graphs) {
            entries.push((|| {
                let graph = graph.map_err(|e| e.to_string())?;
                let bound = mxjit::texture::bind(&graph, &self.store).map_err(|e| e.to_string())?;
                let cm = CompiledMaterial::compile_bound(&graph, OptLevel::Speed, &bound)
                    .map_err(|e| e.to_string())?;
                let reach = self
                    .find(output)
                    .map(|o| upstream(&self.doc, o))
                    .unwrap_or_default();
                self.compiles += 1;
                Ok(Entry { graph, cm, reach })
            })());
        }
        self.last_compile = Some(t.elapsed());
        Ok(entries)
    }

    fn eval(&mut self, args: &[&str]) -> Result<String, String> {
        let usage = "usage: eval OUTPUT [u v | at x y z]";
        let (&output, rest) = args.split_first().ok_or(usage)?;
        let nums = |v: &[&str]| -> Result<Vec<f32>, String> {
            v.iter()
                .map(|s| {
                    s.parse::<f32>()
                        .map_err(|_| format!("'{s}' is not a number"))
                })
                .collect()
        };
        let ctx = match rest {
            [] => ShadingContext::bake(0.5, 0.5),
            [u, v] => {
                let uv = nums(&[u, v])?;
                ShadingContext::bake(uv[0], uv[1])
            }
            ["at", x, y, z] => {
                let p = nums(&[x, y, z])?;
                let mut c = ShadingContext::bake(0.5, 0.5);
                c.position_object = [p[0], p[1], p[2]];
                c.position_world = c.position_object;
                c
            }
            _ => return Err(usage.into()),
        };
        let e = self.entry(output)?;
        let mut buf = vec![0.0f32; e.cm.lanes()];
        let t = Instant::now();
        e.cm.eval_into(&ctx, &mut buf);
        let dt = t.elapsed();
        let values = e.cm.eval(&ctx);
        let slot = &e.cm.outputs()[0];
        let text = match values.first().cloned().flatten() {
            Some(v) => format!("{} {} = {v}", slot.name, slot.ty),
            None => {
                let words = &buf[slot.offset..slot.offset + slot.lanes];
                if slot.ty.is_shader() && words.len() == 6 {
                    format!(
                        "{} {} = color ({}, {}, {}), transparency ({}, {}, {})",
                        slot.name,
                        slot.ty,
                        words[0],
                        words[1],
                        words[2],
                        words[3],
                        words[4],
                        words[5]
                    )
                } else {
                    format!("{} {} has no value", slot.name, slot.ty)
                }
            }
        };
        self.last_eval = Some(dt);
        Ok(text)
    }

    /// Splits `NODE.INPUT`.
    fn port<'a>(&self, s: &'a str) -> Result<(ElemId, &'a str), String> {
        let (node, input) = s
            .rsplit_once('.')
            .ok_or_else(|| format!("'{s}': expected NODE.INPUT"))?;
        Ok((self.find(node)?, input))
    }

    /// The declared type of input `name` of node `id` (its nodedef's, else the input
    /// element's).
    fn input_type(&self, id: ElemId, name: &str) -> Result<Type, String> {
        if let Some(i) = self.doc.child(id, name) {
            if let Some(t) = self.doc.get(i).attr_nonempty("type") {
                return Ok(Type::from_name(t));
            }
        }
        let (doc, lib) = self.library()?;
        if self.doc.get(id).category == "nodegraph" {
            return Err(format!(
                "nodegraph '{}' has no input '{name}'",
                self.doc.path(id)
            ));
        }
        let nd = mxjit::resolve::nodedef_for(&lib, &doc, id).map_err(|d| d.to_string())?;
        lib.get(nd)
            .inputs
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.ty.clone())
            .ok_or_else(|| {
                format!(
                    "{} has no input '{name}' ({})",
                    self.doc.path(id),
                    lib.get(nd).name
                )
            })
    }

    fn new_element(&self, category: &str, name: &str, ty: &str) -> Element {
        let span = Span {
            file: self.doc.file.clone(),
            line: 0,
            col: 0,
        };
        let attr = |n: &str, v: &str| Attr {
            name: n.into(),
            value: v.into(),
            span: span.clone(),
        };
        Element {
            category: category.into(),
            name: name.into(),
            attrs: vec![attr("name", name), attr("type", ty)],
            children: vec![],
            parent: None,
            span,
        }
    }

    fn set(&mut self, target: &str, text: &str) -> Result<String, String> {
        let (node, name) = self.port(target)?;
        if text.is_empty() {
            return Err("usage: set NODE.INPUT VALUE".into());
        }
        let ty = self.input_type(node, name)?;
        let value = Value::parse(&ty, text).map_err(|e| e.to_string())?;
        let input = self
            .doc
            .child(node, name)
            .filter(|&i| self.doc.get(i).category == "input");
        if let Some(i) = input {
            let e = self.doc.get(i);
            let connected = ["nodename", "nodegraph", "interfacename"]
                .iter()
                .any(|a| e.attr_nonempty(a).is_some());
            if !connected && e.attr("value").is_some() {
                let old = e.attr("value").unwrap_or("").to_string();
                let msg = self.set_value(i, text, &value)?;
                self.undo.push(Undo::Value { input: i, old });
                return Ok(msg);
            }
        }
        // A topology edit: a new input element, or a connection replaced by a value.
        let before = self.doc.clone();
        let i = match input {
            Some(i) => i,
            None => {
                let el = self.new_element("input", name, ty.name());
                self.doc.add_child(node, el)
            }
        };
        let e = self.doc.get_mut(i);
        for a in ["nodename", "nodegraph", "interfacename", "output"] {
            e.remove_attr(a);
        }
        e.set_attr("value", text);
        self.topology_edit(before, node)
    }

    /// Sets an input's value text: in place in every compiled output that has it as a
    /// parameter; outputs that reach it otherwise (a string) are recompiled.
    fn set_value(&mut self, input: ElemId, text: &str, value: &Value) -> Result<String, String> {
        self.doc.get_mut(input).set_attr("value", text);
        let path = self.doc.path(input);
        let node = self.doc.get(input).parent.unwrap_or(Document::ROOT);
        let (mut updated, mut stale) = (0, vec![]);
        for (name, e) in self.cache.iter_mut() {
            if !e.reach.contains(&node) {
                continue;
            }
            match e.graph.params.iter().position(|p| p.name == path) {
                Some(k) if e.cm.set_param(k, value).is_ok() => updated += 1,
                _ => stale.push(name.clone()),
            }
        }
        let recompiled = self.recompile(&stale)?;
        Ok(format!(
            "{path} = {text}: {updated} compiled outputs updated without recompiling{recompiled}"
        ))
    }

    /// Recompiles cached outputs; a failure drops the entry and is reported.
    fn recompile(&mut self, names: &[String]) -> Result<String, String> {
        if names.is_empty() {
            return Ok(String::new());
        }
        let mut errors = vec![];
        for n in names {
            self.cache.remove(n);
        }
        for (n, entry) in names.iter().zip(self.compile_many(names)?) {
            match entry {
                Ok(e) => {
                    self.cache.insert(n.clone(), e);
                }
                Err(e) => errors.push(format!("{n}: {e}")),
            }
        }
        let ok = names.len() - errors.len();
        if errors.is_empty() {
            Ok(format!(", {ok} recompiled ({})", names.join(", ")))
        } else {
            Err(format!("{ok} recompiled; failed: {}", errors.join("; ")))
        }
    }

    /// Records a topology edit of `touched` (the document was `before`) and recompiles the
    /// cached outputs that reached `touched` before or reach it now.
    fn topology_edit(&mut self, before: Document, touched: ElemId) -> Result<String, String> {
        self.undo.push(Undo::Doc {
            doc: Box::new(before),
            touched,
        });
        self.refresh(touched)
    }

    fn refresh(&mut self, touched: ElemId) -> Result<String, String> {
        let stale: Vec<String> = self
            .cache
            .iter()
            .filter(|(name, e)| {
                e.reach.contains(&touched)
                    || self
                        .find(name)
                        .is_ok_and(|o| upstream(&self.doc, o).contains(&touched))
            })
            .map(|(n, _)| n.clone())
            .collect();
        let kept = self.cache.len() - stale.len();
        let r = self.recompile(&stale)?;
        Ok(format!(
            "{} edited{r}; {kept} compiled outputs untouched",
            self.doc.path(touched)
        ))
    }

    fn connect(&mut self, target: &str, source: &str) -> Result<String, String> {
        let before = self.doc.clone();
        // The source: NODE, NODE.OUTPUT or NODEGRAPH.OUTPUT.
        let (src_name, src_out) = match source.rsplit_once('.') {
            Some((n, o)) => (n, Some(o)),
            None => (source, None),
        };
        let src = self.find(src_name)?;
        let src_is_graph = self.doc.get(src).category == "nodegraph";
        if src_is_graph && src_out.is_none() {
            return Err(format!(
                "'{source}': name the nodegraph's output (NODEGRAPH.OUTPUT)"
            ));
        }
        let (elem, touched) = match self.find(target) {
            Ok(o) if self.doc.get(o).category == "output" && !target.contains('.') => (o, o),
            _ => {
                let (node, name) = self.port(target)?;
                let ty = self.input_type(node, name)?;
                let i = match self.doc.child(node, name) {
                    Some(i) => i,
                    None => {
                        let el = self.new_element("input", name, ty.name());
                        self.doc.add_child(node, el)
                    }
                };
                (i, node)
            }
        };
        // Sources are looked up beside the node (or the output element).
        let scope = self.doc.get(touched).parent.unwrap_or(Document::ROOT);
        if !src_is_graph && self.doc.get(src).parent != Some(scope) {
            return Err(format!(
                "'{src_name}' is not in the same graph as '{target}' (connect nodes of one scope)"
            ));
        }
        let src_simple = self.doc.get(src).name.clone();
        let e = self.doc.get_mut(elem);
        for a in ["value", "nodename", "nodegraph", "interfacename", "output"] {
            e.remove_attr(a);
        }
        if src_is_graph {
            e.set_attr("nodegraph", &src_simple);
        } else {
            e.set_attr("nodename", &src_simple);
        }
        if let Some(o) = src_out {
            e.set_attr("output", o);
        }
        self.topology_edit(before, touched)
    }

    fn add(&mut self, path: &str, category: &str, ty: &str) -> Result<String, String> {
        let (parent, name) = match path.rsplit_once('/') {
            Some((p, n)) => (self.find(p)?, n),
            None => (Document::ROOT, path),
        };
        if name.is_empty()
            || !name
                .chars()
                .all(|c| c.is_alphanumeric() || c == '_' || c == ':')
        {
            return Err(format!("'{name}' is not a valid element name"));
        }
        if self.doc.child(parent, name).is_some() {
            return Err(format!("'{path}' exists already"));
        }
        let t = Type::from_name(ty);
        if t.name().is_empty() || matches!(t, Type::Custom(_)) {
            return Err(format!("unknown type '{ty}'"));
        }
        if category != "output" && self.base.by_category(category).is_empty() {
            let (_, lib) = self.library()?;
            if lib.by_category(category).is_empty() {
                return Err(format!("no nodedef for category '{category}'"));
            }
        }
        let before = self.doc.clone();
        let el = self.new_element(category, name, ty);
        let id = self.doc.add_child(parent, el);
        self.undo.push(Undo::Doc {
            doc: Box::new(before),
            touched: id,
        });
        Ok(format!("added {category} {path} ({ty})"))
    }

    fn delete(&mut self, path: &str) -> Result<String, String> {
        let id = self.find(path)?;
        let before = self.doc.clone();
        let name = self.doc.get(id).name.clone();
        let scope = self.doc.get(id).parent.unwrap_or(Document::ROOT);
        // Inputs and outputs of the scope that it fed lose the connection.
        let mut fed = vec![];
        for c in self.doc.children(scope).collect::<Vec<_>>() {
            let mut ports: Vec<ElemId> = self.doc.children_of(c, "input").collect();
            if self.doc.get(c).category == "output" {
                ports.push(c);
            }
            for p in ports {
                if self.doc.get(p).attr("nodename") == Some(&name) {
                    fed.push(p);
                }
            }
        }
        let refresh: Vec<String> = self
            .cache
            .iter()
            .filter(|(_, e)| e.reach.contains(&id))
            .map(|(n, _)| n.clone())
            .collect();
        for p in fed {
            let e = self.doc.get_mut(p);
            e.remove_attr("nodename");
            e.remove_attr("output");
            if e.category == "input" && e.attr("value").is_none() {
                self.doc.detach(p);
            }
        }
        self.doc.detach(id);
        self.undo.push(Undo::Doc {
            doc: Box::new(before),
            touched: id,
        });
        let kept = self.cache.len() - refresh.len();
        let r = self.recompile(&refresh)?;
        Ok(format!(
            "deleted {path}{r}; {kept} compiled outputs untouched"
        ))
    }

    fn undo(&mut self) -> Result<String, String> {
        match self.undo.pop() {
            None => Err("nothing to undo".into()),
            Some(Undo::Value { input, old }) => {
                let ty = Type::from_name(self.doc.get(input).attr("type").unwrap_or(""));
                let value = Value::parse(&ty, &old).map_err(|e| e.to_string())?;
                self.set_value(input, &old, &value)
                    .map(|m| format!("undone: {m}"))
            }
            Some(Undo::Doc { doc, touched }) => {
                // Outputs that reach the element now, or will after the restore.
                let stale: HashSet<String> = self
                    .cache
                    .iter()
                    .filter(|(_, e)| e.reach.contains(&touched))
                    .map(|(n, _)| n.clone())
                    .collect();
                self.doc = *doc;
                let mut stale: Vec<String> = stale.into_iter().collect();
                for (n, _) in self.cache.iter() {
                    if !stale.contains(n)
                        && self
                            .find(n)
                            .is_ok_and(|o| upstream(&self.doc, o).contains(&touched))
                    {
                        stale.push(n.clone());
                    }
                }
                stale.sort();
                let r = self.recompile(&stale)?;
                Ok(format!("undone{r}"))
            }
        }
    }

    fn bake(&mut self, output: &str, size: &str, file: &Path) -> Result<String, String> {
        let (w, h) = parse_size(size).ok_or(format!("size '{size}': expected N or WxH"))?;
        let format = Format::of_path(file);
        let e = self.entry(output)?;
        let ty = e.cm.outputs()[0].ty.clone();
        let nch = crate::bake::channels(&ty).ok_or(format!("a {ty} cannot be baked"))?;
        let t = Instant::now();
        let pixels = crate::bake::bake_compiled(&e.cm, 0, w, h, true, &|_| {});
        let dt = t.elapsed();
        let baked = crate::bake::Baked {
            name: output.to_string(),
            ty,
            status: "ok".into(),
            channels: nch,
            pixels,
            compile_ms: 0.0,
            eval_ms: dt.as_secs_f64() * 1e3,
        };
        write_image(file, &baked, w, h, format)?;
        Ok(format!(
            "baked {output} at {w} x {h} to {} in {:.1} ms ({:.2} Mpx/s)",
            file.display(),
            dt.as_secs_f64() * 1e3,
            (w * h) as f64 / dt.as_secs_f64().max(1e-9) / 1e6
        ))
    }
}

/// Whether an input's value can be a run-time parameter (numbers, vectors, colors,
/// matrices, integers, booleans; not strings or filenames).
fn param_type(e: &Element) -> bool {
    let t = Type::from_name(e.attr("type").unwrap_or(""));
    t.lanes().is_some() || matches!(t, Type::Integer | Type::Boolean)
}

/// The document elements upstream of `start` (an output, a node, a material, a
/// nodegraph): the nodes, outputs, nodegraph interface inputs and nodegraphs (whose
/// interface is reached) its connections lead to, `start` included.
pub fn upstream(doc: &Document, start: ElemId) -> HashSet<ElemId> {
    let mut seen = HashSet::new();
    let mut stack = vec![start];
    let top = |name: &str| doc.child(Document::ROOT, name);
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        let e = doc.get(id);
        let parent = e.parent.unwrap_or(Document::ROOT);
        // (port, the scope its `nodename` is looked up in).
        let ports: Vec<(ElemId, ElemId)> = match e.category.as_str() {
            "output" => vec![(id, parent)],
            "nodegraph" => {
                stack.extend(doc.children_of(id, "output"));
                vec![]
            }
            // A nodegraph's interface input: fed from the nodegraph's scope.
            "input" => {
                seen.insert(parent);
                let outer = doc.get(parent).parent.unwrap_or(Document::ROOT);
                vec![(id, outer)]
            }
            _ => doc.children_of(id, "input").map(|i| (i, parent)).collect(),
        };
        for (p, scope) in ports {
            let pe = doc.get(p);
            if let Some(n) = pe.attr_nonempty("nodename") {
                if let Some(c) = doc.child(scope, n) {
                    stack.push(c);
                }
            }
            if let Some(g) = pe.attr_nonempty("nodegraph").and_then(top) {
                match pe.attr_nonempty("output").and_then(|o| doc.child(g, o)) {
                    Some(o) => stack.push(o),
                    None => stack.push(g),
                }
            }
            if let Some(f) = pe.attr_nonempty("interfacename") {
                // `scope` is the enclosing nodegraph: its interface input `f`.
                if let Some(i) = doc.child(scope, f) {
                    stack.push(i);
                }
            }
        }
    }
    seen
}
