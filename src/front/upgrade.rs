//! Upgrade of documents written for older MaterialX versions to 1.39, following MaterialX's
//! own `Document::upgradeVersion`.

use crate::diag::{Diagnostic, Result};
use crate::document::Document;

/// Parses "1.38" into (1, 38); an absent version counts as current.
pub(crate) fn parse_version(v: &str) -> Option<(u32, u32)> {
    let mut it = v.trim().split('.');
    let major = it.next()?.trim().parse().ok()?;
    let minor = it.next().unwrap_or("0").trim().parse().ok()?;
    Some((major, minor))
}

/// Upgrades `doc` in place to 1.39.
pub(crate) fn upgrade(doc: &mut Document) -> Result<()> {
    let root = doc.root();
    let Some(v) = root.attr("version").map(str::to_string) else {
        return Ok(());
    };
    let Some(ver) = parse_version(&v) else {
        return Err(Diagnostic::new(
            root.attr_span("version").clone(),
            "",
            format!("version '{v}' is not a MaterialX version number"),
        )
        .into());
    };
    if ver >= (1, 39) {
        return Ok(());
    }
    doc.get_mut(Document::ROOT).set_attr("version", "1.39");
    Ok(())
}
