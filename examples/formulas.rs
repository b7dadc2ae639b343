//! Prints the closed-form formulas a derived robot computes — the lesson's 2R arm on a wall and
//! the pendulum on a rail — as plain text and as LaTeX, with common subexpressions named.
//!
//! Run with `cargo run --example formulas`.

use constrained_statics::{ConstrainedStatics, Notation};

#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(constraint(wall = ee.x - x0))]
#[allow(dead_code)]
struct Planar2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(rail = tip.x - x0))]
#[allow(dead_code)]
struct Pendulum {
    l: f64,
    m: f64,
    g: f64,
    x0: f64,
}

fn main() {
    println!("{}", Planar2R::formulas(Notation::Text));
    println!("{}", Pendulum::FORMULAS_TEXT);
    println!("----- LaTeX -----\n");
    println!("{}", Planar2R::formulas(Notation::Latex));
}
