//! The recursive form's bodies: a `const` table and one call into
//! `statics_runtime::recursive`, for `gravity_torque` and a fixed base's frame functions when
//! `form = recursive`, or when the straight-line body would be larger than
//! [`RECURSIVE_ABOVE_OPERATIONS`].
//!
//! Their `OPERATION_COUNTS` are what the runtime's loops do, counted per joint below.

use super::codegen::usize_lit;
use super::constant::plain;
use super::counts::OpCount;
use crate::geometry::snap;
use crate::model::Form;
use crate::recursive::{Iso, Masses, TableChain, TableJoint, TableStep, Tables};
use proc_macro2::TokenStream;
use quote::quote;

/// Above this many operations (of the straight-line body), `form = auto` writes a loop.
///
/// Measured on dense random chains (`docs/performance.md` §3): the straight-line code is the
/// faster below about 2 500 operations (n ≤ 16 joints), the loops above.
pub const RECURSIVE_ABOVE_OPERATIONS: usize = 4_000;

/// Whether a function whose straight-line body has `ops` operations is written as a loop.
pub fn chosen(form: Form, ops: &OpCount) -> bool {
    match form {
        Form::Recursive => true,
        Form::Straight => false,
        Form::Auto => ops.arithmetic() > RECURSIVE_ABOVE_OPERATIONS,
    }
}

/// `gravity_torque` as a loop over the tree, with its operation count.
pub fn gravity_body(tables: &Tables, masses: &Masses) -> (TokenStream, OpCount) {
    let count = tables.joints.len();
    let j = usize_lit(count);
    let joints = tables.joints.iter().map(joint);
    let bodies = masses.bodies.iter().map(|b| {
        let (c, s) = (vec3(&b.mass_moment), plain(b.subtree_mass));
        quote!(__cs::recursive::Body { mass_moment: #c, subtree_mass: #s })
    });
    let gravity = vec3(&masses.gravity);
    let body = quote! {
        const TREE: __cs::recursive::Tree<#j> = __cs::recursive::Tree {
            joints: [#(#joints),*],
            bodies: [#(#bodies),*],
            gravity: #gravity,
        };
        __cs::recursive::gravity_torque(&TREE, q)
    };
    let mut ops = OpCount::default();
    for j in &tables.joints {
        ops.add(&gravity_step_ops(j));
    }
    (body, ops)
}

/// A frame's pose (rotation and origin) as a loop over its chain.
pub fn pose_body(tables: &Tables, chain: &TableChain) -> (TokenStream, OpCount) {
    let table = chain_table(tables, chain);
    let body = quote! {
        #table
        __cs::recursive::frame_pose(&CHAIN, q)
    };
    let ops = sum(&[(chain_ops(tables, chain), 1), (FRAME_POSE, 1)]);
    (body, ops)
}

/// A frame's Jacobian as a loop over its chain.
pub fn jacobian_body(tables: &Tables, chain: &TableChain) -> (TokenStream, OpCount) {
    let table = chain_table(tables, chain);
    let body = quote! {
        #table
        __cs::recursive::frame_jacobian(&CHAIN, q)
    };
    let mut ops = chain_ops(tables, chain);
    ops.add(&FRAME_ORIGIN);
    for j in chain.joints.iter().map(|&k| &tables.joints[k]) {
        ops.add(&COLUMN);
        if j.multiplier != 1.0 {
            ops.add(&MULTIPLIED);
        }
        if j.revolute {
            ops.add(&LEVER_ARM);
        }
    }
    (body, ops)
}

/// `const CHAIN: Chain<K> = ...;`
fn chain_table(tables: &Tables, chain: &TableChain) -> TokenStream {
    let k = usize_lit(chain.joints.len());
    let joints = chain.joints.iter().map(|&i| joint(&tables.joints[i]));
    let Iso { r, t } = &chain.placement;
    let (r, t) = (mat3(r), vec3(t));
    quote! {
        const CHAIN: __cs::recursive::Chain<#k> = __cs::recursive::Chain {
            joints: [#(#joints),*],
            frame_rotation: #r,
            frame_translation: #t,
        };
    }
}

/// The loop over a chain: each joint's step to its child's world pose.
fn chain_ops(tables: &Tables, chain: &TableChain) -> OpCount {
    let mut total = OpCount::default();
    for j in chain.joints.iter().map(|&k| &tables.joints[k]) {
        total.add(&ANGLE);
        let step = match (&j.step, j.parent, j.revolute) {
            (TableStep::Twist { .. }, _, _) => TWIST_POSE,
            (TableStep::General(_), None, true) => TURN,
            (TableStep::General(_), None, false) => SHIFT,
            (TableStep::General(_), Some(_), true) => sum(&[(GENERAL_POSE, 1), (TURN, 1)]),
            (TableStep::General(_), Some(_), false) => sum(&[(GENERAL_POSE, 1), (SHIFT, 1)]),
        };
        total.add(&step);
    }
    total
}

/// One joint's share of `gravity_torque`: its angle, gravity carried into its link, its row,
/// and its subtree's moment carried into its parent's.
fn gravity_step_ops(j: &TableJoint) -> OpCount {
    let twist = matches!(j.step, TableStep::Twist { .. });
    let mut steps = vec![(ANGLE, 1)];
    steps.push(if twist {
        (TWIST_BACK, 1)
    } else {
        (GENERAL_BACK, 1)
    });
    if j.revolute {
        steps.extend([(TURN_BACK, 1), (REVOLUTE_ROW, 1)]);
    } else {
        steps.push((PRISMATIC_ROW, 1));
    }
    if j.parent.is_some() {
        steps.push(match (twist, j.revolute) {
            (true, _) => (TWIST_MOMENT, 1),
            (false, true) => (GENERAL_TURNED_MOMENT, 1),
            (false, false) => (GENERAL_SHIFTED_MOMENT, 1),
        });
    }
    sum(&steps)
}

/// The operations of the runtime's loops, step by step (multiplies, adds, negations): what
/// `OPERATION_COUNTS` reports for a function written as a loop.
const fn ops(muls: usize, adds: usize, negs: usize) -> OpCount {
    OpCount {
        adds,
        muls,
        divs: 0,
        negs,
        sqrts: 0,
        powi: 0,
        sin_cos: 0,
        trig: 0,
    }
}
/// `multiplier · q + offset`, and its `sin_cos` (counted apart).
const ANGLE: OpCount = OpCount {
    sin_cos: 1,
    ..ops(1, 1, 0)
};
/// A twist's child pose: `Rx(α)`, the shift `a x`, the turn `Rz(θ)` and `d z`.
const TWIST_POSE: OpCount = ops(12 + 3 + 12 + 3, 6 + 3 + 6 + 3, 0);
/// A general step after a moving parent: `R K` and `p + R t`.
const GENERAL_POSE: OpCount = ops(27 + 9, 18 + 6 + 3, 0);
/// A revolute joint's turn of two axes.
const TURN: OpCount = ops(12, 6, 0);
/// A prismatic joint's origin: `o + d z`.
const SHIFT: OpCount = ops(3, 3, 0);
/// Gravity into a twist's frame, `Rx(α)ᵀ γ`.
const TWIST_BACK: OpCount = ops(4, 2, 0);
/// Gravity into a general step's frame, `Kᵀ γ`.
const GENERAL_BACK: OpCount = ops(9, 6, 0);
/// Gravity turned back by the joint, `Rz(θ)ᵀ γ`.
const TURN_BACK: OpCount = ops(4, 2, 0);
/// `γₓ S_y − γ_y Sₓ`, times the multiplier, added to its row.
const REVOLUTE_ROW: OpCount = ops(2 + 1, 1 + 1, 0);
/// `−γ_z M`, times the multiplier, added to its row.
const PRISMATIC_ROW: OpCount = ops(1 + 1, 1, 1);
/// A twist's subtree moment into the parent's: `d`, `Rz(θ)`, `Rx(α)`, `a`, added.
const TWIST_MOMENT: OpCount = ops(1 + 4 + 4 + 1, 1 + 2 + 2 + 1 + 3, 0);
/// A general revolute step's: `K Rz(θ) S + M t`, added.
const GENERAL_TURNED_MOMENT: OpCount = ops(4 + 9 + 3, 2 + 6 + 3 + 3, 0);
/// A general prismatic step's: `K (S + M d e_z) + M t`, added.
const GENERAL_SHIFTED_MOMENT: OpCount = ops(1 + 9 + 3, 1 + 6 + 3 + 3, 0);
/// The frame's rotation and origin from the last link's.
const FRAME_POSE: OpCount = ops(27 + 9, 18 + 6 + 3, 0);
/// The frame's origin alone.
const FRAME_ORIGIN: OpCount = ops(9, 6 + 3, 0);
/// A column's six entries added (times the multiplier, when it is not 1: counted apart).
const COLUMN: OpCount = ops(0, 6, 0);
/// A column times a multiplier that is not 1.
const MULTIPLIED: OpCount = ops(6, 0, 0);
/// A revolute column's `z × (p − o)`.
const LEVER_ARM: OpCount = ops(6, 3 + 3, 0);

/// `Σ count · step`.
fn sum(steps: &[(OpCount, usize)]) -> OpCount {
    let mut total = OpCount::default();
    for (step, times) in steps {
        for _ in 0..*times {
            total.add(step);
        }
    }
    total
}

/// One `recursive::Joint`.
fn joint(j: &TableJoint) -> TokenStream {
    let parent = match j.parent {
        Some(p) => {
            let p = usize_lit(p);
            quote!(#p)
        }
        None => quote!(__cs::recursive::BASE),
    };
    let (revolute, coord) = (j.revolute, usize_lit(j.coord));
    let (multiplier, offset) = (plain(j.multiplier), plain(j.offset));
    let step = match &j.step {
        TableStep::General(Iso { r, t }) => {
            let (r, t) = (mat3(r), vec3(t));
            quote!(__cs::recursive::Step::General { rotation: #r, translation: #t })
        }
        TableStep::Twist { a, alpha, d } => {
            let (sa, ca) = alpha.sin_cos();
            let (a, ca, sa, d) = (plain(*a), plain(snap(ca)), plain(snap(sa)), plain(*d));
            quote!(__cs::recursive::Step::Twist { a: #a, cos_alpha: #ca, sin_alpha: #sa, d: #d })
        }
    };
    quote! {
        __cs::recursive::Joint {
            parent: #parent,
            revolute: #revolute,
            coord: #coord,
            multiplier: #multiplier,
            offset: #offset,
            step: #step,
        }
    }
}

fn vec3(v: &[f64; 3]) -> TokenStream {
    let v = v.map(plain);
    quote!([#(#v),*])
}

fn mat3(m: &[[f64; 3]; 3]) -> TokenStream {
    let rows = m.iter().map(vec3);
    quote!([#(#rows),*])
}
