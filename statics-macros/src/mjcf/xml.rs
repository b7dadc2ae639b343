//! The document walk shared by the reader's parts: the elements of a file with
//! `<include>`s replaced by the included files' contents, positions, and numbers read with
//! the position of the offending value.

use super::desc::{Diag, Pos};
use super::load::Files;
use roxmltree::{Document, Node};
use std::collections::BTreeMap;

/// An element of one of the files.
#[derive(Clone, Copy)]
pub struct El<'a, 'i> {
    pub file: usize,
    pub node: Node<'a, 'i>,
}

impl<'a, 'i> El<'a, 'i> {
    pub fn tag(&self) -> &'a str {
        self.node.tag_name().name()
    }

    pub fn attr(&self, name: &str) -> Option<&'a str> {
        self.node.attribute(name)
    }
}

/// What the reader's parts share: the documents, the messages, what was read past.
pub struct Doc<'a, 'i> {
    pub docs: &'a [Document<'i>],
    pub files: &'a Files,
    pub diag: Diag,
    pub ignored: BTreeMap<String, usize>,
}

impl<'a, 'i> Doc<'a, 'i> {
    /// The position of byte `byte` of file `file`.
    pub fn pos_in(&self, file: usize, byte: usize) -> Pos {
        let p = self.docs[file].text_pos_at(byte);
        Pos {
            file,
            row: p.row,
            col: p.col,
        }
    }

    pub fn pos(&self, el: El) -> Pos {
        self.pos_in(el.file, el.node.range().start)
    }

    /// The position of an attribute's value (or of its element).
    pub fn value_pos(&self, el: El, attribute: &str) -> Pos {
        match el.node.attribute_node(attribute) {
            Some(a) => self.pos_in(el.file, a.range_value().start),
            None => self.pos(el),
        }
    }

    /// The element children of `el`, an `<include>` replaced by the children of the
    /// included file's `<mujoco>`.
    pub fn kids(&self, el: El<'a, 'i>) -> Vec<El<'a, 'i>> {
        let mut out = Vec::new();
        for node in el.node.children().filter(Node::is_element) {
            if node.has_tag_name("include") {
                let key = (el.file, node.range().start);
                if let Some(&f) = self.files.includes.get(&key) {
                    if let Some(doc) = self.docs.get(f) {
                        out.extend(self.kids(El {
                            file: f,
                            node: doc.root_element(),
                        }));
                    }
                }
            } else {
                out.push(El {
                    file: el.file,
                    node,
                });
            }
        }
        out
    }

    /// Counts `<tag>` in `<parent>` as read past.
    pub fn ignore(&mut self, what: String) {
        *self.ignored.entry(what).or_insert(0) += 1;
    }

    pub fn error(&mut self, pos: Pos, message: impl std::fmt::Display) {
        self.diag.error(pos, message);
    }

    /// The numbers of attribute `name` of `el` (its value `text`), each finite.
    pub fn numbers(&mut self, el: El, name: &str, text: &str) -> Option<Vec<f64>> {
        let mut out = Vec::new();
        for part in text.split_whitespace() {
            match part.parse::<f64>() {
                Ok(v) if v.is_finite() => out.push(v),
                _ => {
                    let p = self.value_pos(el, name);
                    let tag = el.tag();
                    self.error(
                        p,
                        format!("<{tag} {name}=\"{text}\">: `{part}` is not a finite number"),
                    );
                    return None;
                }
            }
        }
        Some(out)
    }

    /// Exactly `n` numbers; `example` shows a valid value.
    pub fn exactly<const N: usize>(
        &mut self,
        el: El,
        name: &str,
        text: &str,
        example: &str,
    ) -> Option<[f64; N]> {
        let v = self.numbers(el, name, text)?;
        match <[f64; N]>::try_from(v.as_slice()) {
            Ok(a) => Some(a),
            Err(_) => {
                let p = self.value_pos(el, name);
                let tag = el.tag();
                let m = format!("<{tag} {name}=\"{text}\">: expected {N} numbers separated by spaces, found {}, e.g. {name}=\"{example}\"", v.len());
                self.error(p, m);
                None
            }
        }
    }
}
