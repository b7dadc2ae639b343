//! roxmltree's parsing options for MJCF files and its errors as positioned messages.

use super::desc::{Diag, Pos};
use roxmltree::ParsingOptions;

/// The most XML nodes read per file.
pub const MAX_NODES: u32 = 4_000_000;

/// roxmltree's options: no DTD (so no entity expansion), a cap on nodes.
pub fn options<'input>() -> ParsingOptions<'input> {
    ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    }
}

/// A roxmltree error of file `file`, with its position and a hint.
pub fn xml_error(text: &str, e: &roxmltree::Error, file: usize, diag: &mut Diag) {
    use roxmltree::Error as E;
    let p = e.pos();
    let message = e.to_string().replace(&format!(" at {p}"), "");
    let mut pos = Pos {
        file,
        row: p.row,
        col: p.col,
    };
    let hint = match e {
        E::DtdDetected => "an MJCF file must not contain a DTD (<!DOCTYPE ...>): remove it",
        E::UnexpectedEndOfStream | E::UnclosedRootNode => {
            let before = text;
            pos.row = before.matches('\n').count() as u32 + 1;
            pos.col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) as u32 + 1;
            "the file ends inside an element: close every <tag> with </tag>, or end it with />"
        }
        E::UnexpectedCloseTag(..) => "the tags are not nested properly: an element is closed by the wrong end tag, or one is left unclosed",
        E::NodesLimitReached => "the file has too many XML nodes for a robot description",
        E::UnknownEntityReference(..) | E::EntityReferenceLoop(..) => "only the predefined XML entities (&lt; &gt; &amp; &quot; &apos;) and character references are accepted",
        _ => "the file is not well-formed XML",
    };
    diag.error(pos, format!("invalid XML: {message}; {hint}"));
}
