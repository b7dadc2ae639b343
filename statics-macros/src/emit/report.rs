//! `MODEL_REPORT`: what the derive made of the description, in words (a proc macro cannot
//! print warnings on stable Rust, so this is how a user sees what was read).

use crate::model::{Limits, Model};
use std::fmt::Write;

/// The report of robot `name`.
pub fn report(name: &str, model: &Model) -> String {
    let r = &model.report;
    let mut out = String::new();
    let frames = model.links.len() + model.frames.len();
    let _ = writeln!(
        out,
        "{name}, from {}: {} coordinates, {frames} frames, {} constraint rows, {} wrench sites",
        r.source,
        model.coords.len(),
        model.constraints.len(),
        model.wrenches.len()
    );
    match (model.links.get(model.root), &model.floating) {
        (Some(base), None) => {
            let _ = writeln!(
                out,
                "base link, fixed to the world: {} ({})",
                base.name, r.root_rule
            );
        }
        (Some(base), Some(f)) => {
            let _ = writeln!(
                out,
                "base link, floating (its pose is the `base` argument of the floating_* functions; {}): {} ({})",
                f.said_by, base.name, r.root_rule
            );
        }
        (None, _) => {}
    }
    let _ = writeln!(out, "\ncoordinates, in the order of q:");
    let width = model.coords.iter().map(String::len).max().unwrap_or(0);
    for (i, c) in model.coords.iter().enumerate() {
        let kind = r.kinds.get(i).copied().unwrap_or("revolute");
        // The coordinate's own joint (the one it moves with multiplier 1 and no offset).
        let axis = model
            .joints
            .iter()
            .find(|j| {
                j.motion
                    .as_ref()
                    .is_some_and(|m| m.coord == i && m.multiplier == 1.0 && m.offset == 0.0)
            })
            .map(|j| format!("axis [{}, {}, {}]", j.axis[0], j.axis[1], j.axis[2]))
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "  {i:>2} {c:<width$}  {kind:<10} {axis:<24} {}",
            limits(&model.limits[i])
        );
    }
    let fixed: Vec<&str> = model
        .joints
        .iter()
        .filter(|j| j.motion.is_none())
        .map(|j| j.name.as_str())
        .collect();
    if !fixed.is_empty() {
        let _ = writeln!(
            out,
            "\nfixed joints ({}): {}",
            fixed.len(),
            fixed.join(", ")
        );
    }
    section(&mut out, "masses merged across fixed joints", &r.merged);
    section(&mut out, "mimic joints", &r.mimics);
    if !model.constraints.is_empty() {
        let rows: Vec<String> = model
            .constraints
            .iter()
            .map(|c| {
                let kind = if c.unilateral {
                    "unilateral contact"
                } else {
                    "bilateral"
                };
                format!("{} ({kind})", c.name)
            })
            .collect();
        section(&mut out, "constraint rows, in the order of φ and λ", &rows);
    }
    let springs: Vec<String> = model
        .springs
        .iter()
        .map(|s| format!("{}: {}", s.name, s.description))
        .collect();
    section(&mut out, "springs (terms of V)", &springs);
    if !r.ignored.is_empty() {
        let items: Vec<String> = r
            .ignored
            .iter()
            .map(|(what, n)| format!("{n} × {what}"))
            .collect();
        section(&mut out, "read past (not used for statics)", &items);
    }
    out
}

fn section(out: &mut String, title: &str, lines: &[String]) {
    if lines.is_empty() {
        return;
    }
    let _ = writeln!(out, "\n{title}:");
    for l in lines {
        let _ = writeln!(out, "  {l}");
    }
}

/// `limits [lo, hi], effort e, velocity v`, leaving out what is unbounded.
fn limits(l: &Limits) -> String {
    let mut parts = Vec::new();
    if l.lower.is_finite() || l.upper.is_finite() {
        parts.push(format!("limits [{}, {}]", l.lower, l.upper));
    }
    if l.effort.is_finite() {
        parts.push(format!("effort {}", l.effort));
    }
    if l.velocity.is_finite() {
        parts.push(format!("velocity {}", l.velocity));
    }
    if parts.is_empty() {
        "unbounded".to_string()
    } else {
        parts.join(", ")
    }
}
