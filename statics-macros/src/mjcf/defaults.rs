//! `<default>` classes: nested classes inherit from their parent, an element takes its
//! `class` or the `childclass` of the nearest body above it (else `main`), and an attribute
//! it does not write comes from the nearest class on that chain that sets it for its tag.

use super::xml::{Doc, El};
use crate::ctxt::suggestion;
use std::collections::BTreeMap;

/// One default class.
pub struct Class<'a, 'i> {
    pub name: String,
    pub parent: Option<usize>,
    /// The class's element per tag (`joint`, `geom`, `site`, ...).
    pub elems: BTreeMap<&'a str, El<'a, 'i>>,
}

/// Every class; index 0 is `main`.
pub struct Classes<'a, 'i> {
    pub list: Vec<Class<'a, 'i>>,
}

impl Default for Classes<'_, '_> {
    fn default() -> Self {
        Classes {
            list: vec![Class {
                name: "main".to_string(),
                parent: None,
                elems: BTreeMap::new(),
            }],
        }
    }
}

impl<'a, 'i> Classes<'a, 'i> {
    fn index(&self, name: &str) -> Option<usize> {
        self.list.iter().position(|c| c.name == name)
    }

    /// The value of attribute `name` for an element of tag `tag` in class `class`, with the
    /// default element that sets it.
    pub fn get(&self, class: usize, tag: &str, name: &str) -> Option<(El<'a, 'i>, &'a str)> {
        let mut c = Some(class);
        while let Some(i) = c {
            let class = self.list.get(i)?;
            if let Some(el) = class.elems.get(tag) {
                if let Some(v) = el.attr(name) {
                    return Some((*el, v));
                }
            }
            c = class.parent;
        }
        None
    }
}

/// Reads a top-level `<default>` (class `main`) and the classes nested in it.
pub fn read<'a, 'i>(doc: &mut Doc<'a, 'i>, classes: &mut Classes<'a, 'i>, el: El<'a, 'i>) {
    class_body(doc, classes, el, 0);
}

/// The children of the `<default>` of class `class`: its elements and nested classes.
fn class_body<'a, 'i>(
    doc: &mut Doc<'a, 'i>,
    classes: &mut Classes<'a, 'i>,
    el: El<'a, 'i>,
    class: usize,
) {
    for kid in doc.kids(el) {
        if kid.tag() != "default" {
            classes.list[class].elems.insert(kid.tag(), kid);
            continue;
        }
        let Some(name) = kid.attr("class") else {
            let p = doc.pos(kid);
            doc.error(
                p,
                "a nested <default> needs a `class` attribute: write <default class=\"name\">",
            );
            continue;
        };
        if let Some(first) = classes.index(name) {
            let p = doc.value_pos(kid, "class");
            let what = if first == 0 {
                " (the top-level class)"
            } else {
                ""
            };
            doc.error(
                p,
                format!(
                    "default class `{name}` is defined twice{what}: class names must be unique"
                ),
            );
            continue;
        }
        classes.list.push(Class {
            name: name.to_string(),
            parent: Some(class),
            elems: BTreeMap::new(),
        });
        let index = classes.list.len() - 1;
        class_body(doc, classes, kid, index);
    }
}

/// The class an element uses: its own `class` attribute (`attribute` is `class`, or
/// `childclass` on a body), else `inherited`.
pub fn class_of(
    doc: &mut Doc,
    classes: &Classes,
    el: El,
    attribute: &str,
    inherited: usize,
) -> Option<usize> {
    let Some(name) = el.attr(attribute) else {
        return Some(inherited);
    };
    match classes.index(name) {
        Some(i) => Some(i),
        None => {
            let p = doc.value_pos(el, attribute);
            let names: Vec<String> = classes.list.iter().map(|c| c.name.clone()).collect();
            let hint = suggestion(name, names.iter().map(String::as_str));
            let tag = el.tag();
            doc.error(p, format!("<{tag} {attribute}=\"{name}\">: there is no default class `{name}`: define it with <default class=\"{name}\"> inside <default>, or correct the name{hint}"));
            None
        }
    }
}

/// An attribute of `el`: written on it, or from its class chain.
pub fn value<'a, 'i>(
    classes: &Classes<'a, 'i>,
    el: El<'a, 'i>,
    class: usize,
    name: &str,
) -> Option<(El<'a, 'i>, &'a str)> {
    match el.attr(name) {
        Some(v) => Some((el, v)),
        None => classes.get(class, el.tag(), name),
    }
}
