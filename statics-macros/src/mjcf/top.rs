//! The top of an MJCF model: `<mujoco>`, `<compiler>` (angle unit, Euler sequence, how
//! masses are inferred, automatic limits), `<option gravity>`, `<default>`, then
//! `<worldbody>` and `<equality>`; every other section is read past and counted.

use super::body;
use super::defaults::{self, Classes};
use super::desc::{Description, Diag};
use super::equality;
use super::load::Files;
use super::reader::{Compiler, FromGeom, Reader};
use super::text::{options, xml_error};
use super::xml::{Doc, El};
use roxmltree::Document;

/// Reads the parsed files into a description; the messages when something is wrong.
pub fn parse(files: &Files) -> Result<Description, Vec<String>> {
    let mut diag = Diag::new(files.written.clone());
    let mut docs = Vec::new();
    for (i, text) in files.texts.iter().enumerate() {
        match Document::parse_with_options(text, options()) {
            Ok(d) => docs.push(d),
            Err(e) => {
                xml_error(text, &e, i, &mut diag);
                return Err(diag.errors);
            }
        }
    }
    let mut r = Reader {
        doc: Doc {
            docs: &docs,
            files,
            diag,
            ignored: Default::default(),
        },
        classes: Classes::default(),
        compiler: Compiler::default(),
        desc: Description {
            files: files.written.clone(),
            gravity: [0.0, 0.0, -9.81],
            ..Description::default()
        },
        gravity_off: false,
    };
    model(&mut r);
    let mut desc = r.desc;
    desc.ignored = std::mem::take(&mut r.doc.ignored);
    if r.doc.diag.errors.is_empty() {
        Ok(desc)
    } else {
        Err(r.doc.diag.errors)
    }
}

/// `<mujoco>`: settings first (MuJoCo applies them wherever they are written), then the
/// bodies, then the equality constraints that name them.
fn model(r: &mut Reader) {
    let root = El {
        file: 0,
        node: r.doc.docs[0].root_element(),
    };
    r.desc.model = r.doc.pos(root);
    if root.tag() != "mujoco" {
        let p = r.doc.pos(root);
        let tag = root.tag();
        r.doc.error(p, format!("the root element is <{tag}>; an MJCF file has one <mujoco> element (a URDF file is read with `urdf = \"...\"`)"));
        return;
    }
    let kids = r.doc.kids(root);
    for &el in &kids {
        match el.tag() {
            "compiler" => compiler(r, el),
            "option" => option(r, el),
            _ => {}
        }
    }
    if r.gravity_off {
        r.desc.gravity = [0.0; 3];
    }
    for &el in kids.iter().filter(|e| e.tag() == "default") {
        defaults::read(&mut r.doc, &mut r.classes, el);
    }
    // MuJoCo merges every <worldbody> (an included file may bring its own) into one.
    let worlds: Vec<El> = kids
        .iter()
        .copied()
        .filter(|e| e.tag() == "worldbody")
        .collect();
    body::world(r, &worlds);
    for &el in &kids {
        match el.tag() {
            "compiler" | "default" | "option" | "worldbody" => {}
            "equality" => equality::read(r, el),
            other => r.doc.ignore(format!("<{other}> in <mujoco>")),
        }
    }
    if worlds.is_empty() && r.doc.diag.errors.is_empty() {
        let p = r.doc.pos(root);
        r.doc.error(
            p,
            "the model has no <worldbody>: add <worldbody> with the robot's <body> elements",
        );
    }
}

/// `<compiler>`.
fn compiler(r: &mut Reader, el: El) {
    let c = &mut r.compiler;
    let mut bad: Vec<(&str, &str)> = Vec::new();
    for a in el.node.attributes() {
        let v = a.value();
        match (a.name(), v) {
            ("angle", "degree") => c.degree = true,
            ("angle", "radian") => c.degree = false,
            ("angle", _) => bad.push(("angle", "`degree` or `radian`")),
            ("eulerseq", s) if valid_seq(s) => {
                c.eulerseq = [s.as_bytes()[0], s.as_bytes()[1], s.as_bytes()[2]]
            }
            ("eulerseq", _) => bad.push((
                "eulerseq",
                "three of x, y, z, X, Y, Z, e.g. `xyz` (lower case: axes that move with the frame)",
            )),
            ("inertiafromgeom", "auto") => c.from_geom = FromGeom::Auto,
            ("inertiafromgeom", "true") => c.from_geom = FromGeom::Always,
            ("inertiafromgeom", "false") => c.from_geom = FromGeom::Never,
            ("inertiafromgeom", _) => bad.push(("inertiafromgeom", "`auto`, `true` or `false`")),
            ("autolimits", "true") => c.autolimits = true,
            ("autolimits", "false") => c.autolimits = false,
            ("autolimits", _) => bad.push(("autolimits", "`true` or `false`")),
            ("coordinate", "local") => {}
            ("coordinate", _) => bad.push((
                "coordinate",
                "`local` (MuJoCo 3 removed global coordinates)",
            )),
            _ => {}
        }
    }
    for (name, expected) in bad {
        let p = r.doc.value_pos(el, name);
        let v = el.attr(name).unwrap_or("");
        r.doc
            .error(p, format!("<compiler {name}=\"{v}\">: expected {expected}"));
    }
    if let Some(t) = el.attr("inertiagrouprange") {
        if let Some([a, b]) = r.doc.exactly::<2>(el, "inertiagrouprange", t, "0 5") {
            r.compiler.groups = (a as i64, b as i64);
        }
    }
    if let Some(t) = el.attr("boundmass") {
        if let Some([m]) = r.doc.exactly::<1>(el, "boundmass", t, "0") {
            r.compiler.boundmass = m;
        }
    }
    if let Some(t) = el.attr("settotalmass") {
        if let Some([m]) = r.doc.exactly::<1>(el, "settotalmass", t, "10") {
            r.desc.total_mass = (m > 0.0).then_some(m);
        }
    }
    if el.attr("fitaabb") == Some("true") || el.attr("shellinertia").is_some() {
        r.doc.ignore("<compiler> mesh-inertia settings".to_string());
    }
}

fn valid_seq(s: &str) -> bool {
    s.len() == 3 && s.bytes().all(|b| b"xyzXYZ".contains(&b))
}

/// `<option gravity>` and `<flag gravity="disable">`; the other flags are read past.
fn option(r: &mut Reader, el: El) {
    if let Some(t) = el.attr("gravity") {
        if let Some(g) = r.doc.exactly::<3>(el, "gravity", t, "0 0 -9.81") {
            r.desc.gravity = g;
        }
    }
    for kid in r.doc.kids(el) {
        match (kid.tag(), kid.attr("gravity")) {
            ("flag", Some("disable")) => r.gravity_off = true,
            ("flag", Some("enable") | None) => {}
            ("flag", Some(v)) => {
                let p = r.doc.value_pos(kid, "gravity");
                r.doc.error(
                    p,
                    format!("<flag gravity=\"{v}\">: expected `enable` or `disable`"),
                );
            }
            _ => {}
        }
        r.doc.ignore(format!("<{}> in <option>", kid.tag()));
    }
}
