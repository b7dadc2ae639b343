//! `<equality>`: `connect` and `weld` (between bodies or sites) and `joint` couplings; the
//! other kinds (tendon, flex, distance) are refused, and inactive constraints are read past.

use super::desc::{Ends, Equality, Named};
use super::reader::Reader;
use super::xml::El;

/// Reads every child of `<equality>`.
pub fn read<'a, 'i>(r: &mut Reader<'a, 'i>, el: El<'a, 'i>) {
    for kid in r.doc.kids(el) {
        if kid.attr("active") == Some("false") {
            r.doc
                .ignore(format!("inactive <{}> in <equality>", kid.tag()));
            continue;
        }
        let pos = r.doc.pos(kid);
        let name = kid.attr("name").map(str::to_string);
        let eq = match kid.tag() {
            "connect" => ends(r, kid).map(|ends| Equality::Connect { name, pos, ends }),
            "weld" => weld(r, kid).map(|(ends, relpose)| Equality::Weld {
                name,
                pos,
                ends,
                relpose,
            }),
            "joint" => coupling(r, kid).map(|(joint1, joint2, coef)| Equality::Joint {
                name,
                pos,
                joint1,
                joint2,
                coef,
            }),
            other => {
                r.doc.error(pos, format!("<{other}> equality constraints are not supported (connect, weld and joint are): remove it, or set active=\"false\" to read past it"));
                None
            }
        };
        r.desc.equalities.extend(eq);
    }
}

fn named(r: &Reader, el: El, attribute: &str) -> Option<Named> {
    el.attr(attribute).map(|n| Named {
        name: n.to_string(),
        pos: r.doc.value_pos(el, attribute),
    })
}

/// `body1`/`body2`/`anchor`, or `site1`/`site2`.
fn ends(r: &mut Reader, el: El) -> Option<Ends> {
    let tag = el.tag();
    if let (Some(site1), Some(site2)) = (named(r, el, "site1"), named(r, el, "site2")) {
        return Some(Ends::Sites { site1, site2 });
    }
    let Some(body1) = named(r, el, "body1") else {
        let p = r.doc.pos(el);
        r.doc.error(p, format!("<{tag}> names no bodies: write body1=\"...\" (and body2, the world when absent), or site1=\"...\" site2=\"...\""));
        return None;
    };
    let anchor = match el.attr("anchor") {
        Some(t) => r.doc.exactly::<3>(el, "anchor", t, "0 0 0")?,
        None if tag == "connect" => {
            let p = r.doc.pos(el);
            r.doc.error(p, "<connect body1=...> is missing the required attribute `anchor`: write anchor=\"x y z\" (in body1's frame)");
            return None;
        }
        None => [0.0; 3],
    };
    Some(Ends::Bodies {
        body1,
        body2: named(r, el, "body2"),
        anchor,
    })
}

type Relpose = Option<([f64; 3], [f64; 4])>;

/// A weld's ends and its `relpose` (`None` when its quaternion is zero: the pose at qpos0).
fn weld(r: &mut Reader, el: El) -> Option<(Ends, Relpose)> {
    let ends = ends(r, el)?;
    let relpose = match el.attr("relpose") {
        None => None,
        Some(t) => {
            let v = r.doc.exactly::<7>(el, "relpose", t, "0 0 0 1 0 0 0")?;
            let q = [v[3], v[4], v[5], v[6]];
            match super::orient::normalised(q) {
                Some(q) => Some(([v[0], v[1], v[2]], q)),
                None if q.iter().all(|x| *x == 0.0) => None,
                None => {
                    let p = r.doc.value_pos(el, "relpose");
                    r.doc.error(p, "the relpose quaternion is not a rotation");
                    return None;
                }
            }
        }
    };
    Some((ends, relpose))
}

/// `<joint joint1 joint2 polycoef>`: only the linear part (c2, c3, c4 zero).
fn coupling(r: &mut Reader, el: El) -> Option<(Named, Option<Named>, [f64; 2])> {
    let Some(joint1) = named(r, el, "joint1") else {
        let p = r.doc.pos(el);
        r.doc.error(
            p,
            "<joint> in <equality> is missing the required attribute `joint1`",
        );
        return None;
    };
    let c = match el.attr("polycoef") {
        Some(t) => r.doc.exactly::<5>(el, "polycoef", t, "0 1 0 0 0")?,
        None => [0.0, 1.0, 0.0, 0.0, 0.0],
    };
    if c[2..].iter().any(|x| *x != 0.0) {
        let p = r.doc.value_pos(el, "polycoef");
        r.doc.error(p, "only linear joint couplings are supported: the polycoef's c2, c3 and c4 must be 0 (q1 − ref1 = c0 + c1·(q2 − ref2))");
        return None;
    }
    Some((joint1, named(r, el, "joint2"), [c[0], c[1]]))
}
