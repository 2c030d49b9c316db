//! The document: a tree of MaterialX elements with source spans, as the loader read it.
//!
//! Elements live in one arena ([`Document::elements`]) and refer to each other by [`ElemId`].
//! The tree keeps every element and attribute a document has (looks, collections and unknown
//! attributes too, for hosts); typed meaning is given later by `resolve`.

use crate::diag::Span;

/// Handle of an element in [`Document::elements`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ElemId(pub u32);

/// One attribute: name, unescaped value, where it was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Attr {
    /// Attribute name (`type`, `nodename`, `xi:include`'s `href`, ...).
    pub name: String,
    /// Unescaped value.
    pub value: String,
    /// Position of the attribute name.
    pub span: Span,
}

/// One element.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// The element's category: its tag (`nodegraph`, `input`, `add`, ...).
    pub category: String,
    /// Its `name` attribute ("" when absent).
    pub name: String,
    /// Attributes in source order (including `name`).
    pub attrs: Vec<Attr>,
    /// Children in source order.
    pub children: Vec<ElemId>,
    /// The parent (`None` for the root).
    pub parent: Option<ElemId>,
    /// Position of the start tag.
    pub span: Span,
}

impl Element {
    /// The value of attribute `name`.
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|a| a.name == name)
            .map(|a| a.value.as_str())
    }

    /// The value of attribute `name`, treating an empty value as absent.
    pub fn attr_nonempty(&self, name: &str) -> Option<&str> {
        self.attr(name).filter(|v| !v.is_empty())
    }

    /// The attribute record `name`.
    pub fn attr_rec(&self, name: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.name == name)
    }

    /// The span of attribute `name`, or of the element when it has none.
    pub fn attr_span(&self, name: &str) -> &Span {
        self.attr_rec(name).map(|a| &a.span).unwrap_or(&self.span)
    }

    /// Sets (or adds) an attribute; used by the version upgrade.
    pub fn set_attr(&mut self, name: &str, value: &str) {
        if let Some(a) = self.attrs.iter_mut().find(|a| a.name == name) {
            a.value = value.to_string();
        } else {
            self.attrs.push(Attr {
                name: name.to_string(),
                value: value.to_string(),
                span: self.span.clone(),
            });
        }
        if name == "name" {
            self.name = value.to_string();
        }
    }

    /// Removes an attribute, returning its value.
    pub fn remove_attr(&mut self, name: &str) -> Option<String> {
        let i = self.attrs.iter().position(|a| a.name == name)?;
        Some(self.attrs.remove(i).value)
    }

    /// `true` when `attr` is `"true"`.
    pub fn flag(&self, name: &str) -> bool {
        self.attr(name) == Some("true")
    }
}

/// A loaded document (after includes are merged and the version is upgraded to 1.39).
#[derive(Clone, Debug)]
pub struct Document {
    /// The element arena; index 0 is the `materialx` root.
    pub elements: Vec<Element>,
    /// The file it was read from (or `<string>`).
    pub file: std::sync::Arc<str>,
    /// The `version` the document declared before the upgrade.
    pub source_version: String,
    /// (parent, name) -> child, built by [`Document::reindex`]; empty means "scan".
    pub(crate) names: std::collections::HashMap<(ElemId, String), ElemId>,
}

impl Document {
    /// The root element's handle.
    pub const ROOT: ElemId = ElemId(0);

    /// The element behind a handle.
    pub fn get(&self, id: ElemId) -> &Element {
        &self.elements[id.0 as usize]
    }

    /// Mutable access to an element.
    pub fn get_mut(&mut self, id: ElemId) -> &mut Element {
        &mut self.elements[id.0 as usize]
    }

    /// The root element.
    pub fn root(&self) -> &Element {
        self.get(Self::ROOT)
    }

    /// Children of `id`.
    pub fn children(&self, id: ElemId) -> impl Iterator<Item = ElemId> + '_ {
        self.get(id).children.iter().copied()
    }

    /// The child of `id` named `name`.
    pub fn child(&self, id: ElemId, name: &str) -> Option<ElemId> {
        if !self.names.is_empty() {
            // Avoid allocating a key String for the lookup in the common case.
            return self.names.get(&(id, name.to_string())).copied();
        }
        self.children(id).find(|c| self.get(*c).name == name)
    }

    /// Rebuilds the name index that makes [`Document::child`] constant time; call after
    /// editing names or children.
    pub fn reindex(&mut self) {
        let mut names = std::collections::HashMap::with_capacity(self.elements.len());
        for id in self.descendants(Self::ROOT) {
            for c in &self.get(id).children {
                let n = &self.get(*c).name;
                if !n.is_empty() {
                    names.entry((id, n.clone())).or_insert(*c);
                }
            }
        }
        self.names = names;
    }

    /// The children of `id` of one category.
    pub fn children_of<'a>(
        &'a self,
        id: ElemId,
        category: &'a str,
    ) -> impl Iterator<Item = ElemId> + 'a {
        self.children(id)
            .filter(move |c| self.get(*c).category == category)
    }

    /// Adds an element as the last child of `parent`.
    pub fn add_child(&mut self, parent: ElemId, mut elem: Element) -> ElemId {
        let id = ElemId(self.elements.len() as u32);
        if !self.names.is_empty() && !elem.name.is_empty() {
            self.names.entry((parent, elem.name.clone())).or_insert(id);
        }
        elem.parent = Some(parent);
        self.elements.push(elem);
        self.get_mut(parent).children.push(id);
        id
    }

    /// Detaches `id` from its parent (the element stays in the arena, unreachable).
    pub fn detach(&mut self, id: ElemId) {
        if let Some(p) = self.get(id).parent {
            self.get_mut(p).children.retain(|c| *c != id);
            let key = (p, self.get(id).name.clone());
            if self.names.get(&key) == Some(&id) {
                self.names.remove(&key);
            }
        }
    }

    /// The element's path of names from the root (`nodegraph1/add1/in2`).
    pub fn path(&self, id: ElemId) -> String {
        let mut names = vec![];
        let mut cur = Some(id);
        while let Some(c) = cur {
            if c == Self::ROOT {
                break;
            }
            let e = self.get(c);
            names.push(if e.name.is_empty() {
                format!("<{}>", e.category)
            } else {
                e.name.clone()
            });
            cur = e.parent;
        }
        names.reverse();
        names.join("/")
    }

    /// An inherited attribute: the nearest value of `name` on `id` or an ancestor
    /// (`fileprefix`, `geomprefix`, `colorspace`, `namespace`).
    pub fn inherited(&self, id: ElemId, name: &str) -> Option<&str> {
        let mut cur = Some(id);
        while let Some(c) = cur {
            let e = self.get(c);
            if let Some(v) = e.attr(name) {
                return Some(v);
            }
            cur = e.parent;
        }
        None
    }

    /// Walks every element below `id` (pre-order, iterative).
    pub fn descendants(&self, id: ElemId) -> Vec<ElemId> {
        let mut out = vec![];
        let mut stack = vec![id];
        while let Some(c) = stack.pop() {
            out.push(c);
            for ch in self.get(c).children.iter().rev() {
                stack.push(*ch);
            }
        }
        out
    }

    /// The document as .mtlx text: every element reachable from the root, attributes in
    /// their order, values escaped, two spaces of indent per level (elements that came from
    /// included files are written in place: the result stands alone).
    pub fn to_xml(&self) -> String {
        let mut out = String::from("<?xml version=\"1.0\"?>\n");
        // Iterative: (element, depth, closing?).
        let mut stack = vec![(Self::ROOT, 0usize, false)];
        while let Some((id, depth, closing)) = stack.pop() {
            let e = self.get(id);
            let indent = "  ".repeat(depth);
            if closing {
                out += &format!("{indent}</{}>\n", e.category);
                continue;
            }
            out += &format!("{indent}<{}", e.category);
            for a in &e.attrs {
                out += &format!(" {}=\"{}\"", a.name, xml_escape(&a.value));
            }
            if e.children.is_empty() {
                out += " />\n";
            } else {
                out += ">\n";
                stack.push((id, depth, true));
                for c in e.children.iter().rev() {
                    stack.push((*c, depth + 1, false));
                }
            }
        }
        out
    }
}

/// Escapes an attribute value for XML (`& < > "` and control characters).
fn xml_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            c if (c as u32) < 0x20 => o.push_str(&format!("&#{};", c as u32)),
            c => o.push(c),
        }
    }
    o
}
