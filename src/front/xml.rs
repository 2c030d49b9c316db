//! XML text to an element tree with spans (quick-xml).

use std::sync::Arc;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::diag::{Diagnostic, Span};
use crate::document::{Attr, ElemId, Element};

/// Maps byte offsets to 1-based line and column.
pub(crate) struct LineIndex<'a> {
    text: &'a str,
    starts: Vec<usize>,
    file: Arc<str>,
}

impl<'a> LineIndex<'a> {
    pub(crate) fn new(text: &'a str, file: Arc<str>) -> Self {
        let mut starts = vec![0];
        for (i, b) in text.bytes().enumerate() {
            if b == b'\n' {
                starts.push(i + 1);
            }
        }
        LineIndex { text, starts, file }
    }

    pub(crate) fn span(&self, offset: usize) -> Span {
        let offset = offset.min(self.text.len());
        let line = self.starts.partition_point(|s| *s <= offset) - 1;
        let start = self.starts[line];
        let col = self
            .text
            .get(start..offset)
            .map(|s| s.chars().count())
            .unwrap_or(offset - start);
        Span {
            file: self.file.clone(),
            line: line as u32 + 1,
            col: col as u32 + 1,
        }
    }
}

/// XML's attribute-value normalization (XML 1.0, 3.3.3, after end-of-line handling): a raw
/// tab, line feed, carriage return or CR LF pair becomes one space. Character references
/// (`&#9;`) are expanded afterwards and keep their character, as in MaterialX's parser
/// (pugixml), so `value="1<TAB>2<TAB>3"` is three components and `value="1&#9;2&#9;3"` one.
fn normalize_attribute_whitespace(raw: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(raw.len());
    let mut i = 0;
    while i < raw.len() {
        match raw[i] {
            b'\r' => {
                out.push(b' ');
                if raw.get(i + 1) == Some(&b'\n') {
                    i += 1;
                }
            }
            b'\t' | b'\n' => out.push(b' '),
            b => out.push(b),
        }
        i += 1;
    }
    out
}

/// Finds the byte offset of each attribute name inside a start tag's raw text.
fn attr_offsets(raw: &[u8], keys: &[Vec<u8>]) -> Vec<usize> {
    let mut out = Vec::with_capacity(keys.len());
    let mut from = 0;
    for key in keys {
        let mut found = None;
        let mut i = from;
        while i + key.len() <= raw.len() {
            if &raw[i..i + key.len()] == key.as_slice()
                && i > 0
                && raw[i - 1].is_ascii_whitespace()
                && raw[i + key.len()..]
                    .iter()
                    .find(|b| !b.is_ascii_whitespace())
                    .is_some_and(|b| *b == b'=')
            {
                found = Some(i);
                break;
            }
            // Skip quoted values so a key-like text inside a value does not match.
            if raw[i] == b'"' || raw[i] == b'\'' {
                let q = raw[i];
                i += 1;
                while i < raw.len() && raw[i] != q {
                    i += 1;
                }
            }
            i += 1;
        }
        let at = found.unwrap_or(from);
        out.push(at);
        from = at + key.len();
    }
    out
}

/// Parses XML text into elements. The first element is the document root.
pub(crate) fn parse(text: &str, file: Arc<str>) -> Result<Vec<Element>, Diagnostic> {
    let index = LineIndex::new(text, file.clone());
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(false);
    reader.config_mut().check_end_names = true;

    let mut elements: Vec<Element> = Vec::new();
    let mut stack: Vec<ElemId> = Vec::new();
    // Depth of ignored subtrees (backdrop elements are dropped with their content).
    let mut skip_depth = 0usize;

    let err = |offset: usize, msg: String| Diagnostic::new(index.span(offset), "", msg);

    loop {
        let pos = reader.buffer_position() as usize;
        let event = match reader.read_event() {
            Ok(ev) => ev,
            Err(e) => {
                let at = reader.error_position() as usize;
                return Err(err(at, format!("malformed XML: {e}")));
            }
        };
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let is_empty = matches!(event, Event::Empty(_));
                if skip_depth > 0 {
                    if !is_empty {
                        skip_depth += 1;
                    }
                    continue;
                }
                let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                if tag == "backdrop" {
                    if !is_empty {
                        skip_depth = 1;
                    }
                    continue;
                }
                let elem = element(e, pos, text, &index, &reader)?;
                if stack.is_empty() && !elements.is_empty() {
                    return Err(err(
                        pos,
                        format!("malformed XML: a second root element <{tag}>"),
                    ));
                }
                let id = ElemId(elements.len() as u32);
                let mut elem = elem;
                elem.parent = stack.last().copied();
                if let Some(p) = stack.last() {
                    elements[p.0 as usize].children.push(id);
                }
                elements.push(elem);
                if !is_empty {
                    stack.push(id);
                }
            }
            Event::End(_) => {
                if skip_depth > 0 {
                    skip_depth -= 1;
                    continue;
                }
                stack.pop();
            }
            Event::Eof => break,
            Event::Text(t) if skip_depth == 0 && stack.is_empty() => {
                let raw: &[u8] = t.as_ref();
                if let Some(first) = raw.iter().position(|b| !b.is_ascii_whitespace()) {
                    return Err(err(
                        pos + first,
                        "malformed XML: text outside the root element".into(),
                    ));
                }
            }
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        let e = &elements[open.0 as usize];
        return Err(Diagnostic::new(
            e.span.clone(),
            "",
            format!(
                "malformed XML: element <{}> is not closed before the end of the file",
                e.category
            ),
        ));
    }
    if elements.is_empty() {
        return Err(err(0, "malformed XML: the file has no root element".into()));
    }
    Ok(elements)
}

fn element(
    e: &BytesStart<'_>,
    pos: usize,
    text: &str,
    index: &LineIndex<'_>,
    reader: &Reader<&[u8]>,
) -> Result<Element, Diagnostic> {
    let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let span = index.span(pos);
    let mut raw_attrs = vec![];
    for a in e.attributes() {
        let a = a.map_err(|x| {
            use quick_xml::events::attributes::AttrError;
            // Positions in attribute errors count from the start of the tag's name.
            let (at, what) = match &x {
                AttrError::ExpectedEq(p) => (*p, "an attribute name must be followed by '='"),
                AttrError::ExpectedValue(p) => (*p, "an attribute has no value"),
                AttrError::UnquotedValue(p) => (*p, "an attribute value must be in quotes"),
                AttrError::ExpectedQuote(p, _) => {
                    (*p, "an attribute value is not closed by its quote")
                }
                AttrError::Duplicated(p, _) => (*p, "an attribute is given twice"),
            };
            // Step back to the start of the attribute the error is in.
            let tag_raw = text.as_bytes().get(pos + 1..).unwrap_or(&[]);
            let mut start = at.min(tag_raw.len());
            while start > 0 && !tag_raw[start - 1].is_ascii_whitespace() {
                start -= 1;
            }
            Diagnostic::new(
                index.span(pos + 1 + start),
                "",
                format!("malformed XML: bad attribute in <{tag}>: {what}"),
            )
        })?;
        let mut a = a;
        if a.value.iter().any(|b| matches!(b, b'\t' | b'\n' | b'\r')) {
            a.value = std::borrow::Cow::Owned(normalize_attribute_whitespace(&a.value));
        }
        let value = a
            .decode_and_unescape_value(reader.decoder())
            .map_err(|x| {
                Diagnostic::new(
                    span.clone(),
                    "",
                    format!("malformed XML: bad attribute value in <{tag}>: {x}"),
                )
            })?
            .into_owned();
        raw_attrs.push((a.key.as_ref().to_vec(), value));
    }
    // Raw tag text starts after '<'.
    let tag_raw = text.as_bytes().get(pos + 1..).unwrap_or(&[]);
    let tag_end = tag_raw
        .iter()
        .position(|b| *b == b'>')
        .map(|p| p + 1)
        .unwrap_or(tag_raw.len());
    let keys: Vec<Vec<u8>> = raw_attrs.iter().map(|(k, _)| k.clone()).collect();
    let offsets = attr_offsets(&tag_raw[..tag_end.min(tag_raw.len())], &keys);
    let mut attrs = Vec::with_capacity(raw_attrs.len());
    let mut name = String::new();
    for ((k, v), off) in raw_attrs.into_iter().zip(offsets) {
        let key = String::from_utf8_lossy(&k).into_owned();
        if key == "name" {
            name = v.clone();
        }
        attrs.push(Attr {
            name: key,
            value: v,
            span: index.span(pos + 1 + off),
        });
    }
    Ok(Element {
        category: tag,
        name,
        attrs,
        children: vec![],
        parent: None,
        span,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_of_elements_and_attributes() {
        let text = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <add name=\"a\" type=\"float\"/>\n</materialx>\n";
        let els = parse(text, Arc::from("t.mtlx")).unwrap();
        assert_eq!(els.len(), 2);
        assert_eq!((els[1].span.line, els[1].span.col), (3, 3));
        let ty = els[1].attr_rec("type").unwrap();
        assert_eq!((ty.span.line, ty.span.col), (3, 17));
        assert_eq!(els[0].children, vec![ElemId(1)]);
    }

    #[test]
    fn malformed_reports_position() {
        let text = "<materialx>\n  <add name=\"a\">\n</materialx>\n";
        let e = parse(text, Arc::from("t.mtlx")).unwrap_err();
        assert!(e.message.contains("malformed XML"), "{}", e.message);
        let e = parse("<materialx>\n<a>", Arc::from("t.mtlx")).unwrap_err();
        assert!(e.message.contains("not closed"), "{}", e.message);
    }
}
