//! The recursive form's bodies: a `const` table and one call into
//! `statics_runtime::recursive`, for `gravity_torque` and a fixed base's frame functions when
//! `form = recursive`, or by size without `form` (see [`chosen`]).
//!
//! Their `OPERATION_COUNTS` are what the runtime's loops do, counted per joint below.

use super::constant::plain;
use super::counts::OpCount;
use crate::model::Form;
use crate::recursive::{Iso, Masses, TableChain, TableJoint, Tables};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// Without `form`, a function is a loop when the loop does at most this fraction of the
/// straight-line body's operations: a loop's operation costs more than straight-line code's
/// (it reads its constants from the table and cannot drop zeros), by 1.3–1.6× on the dense
/// chains of `docs/performance.md` §3.
pub const RECURSIVE_AT_MOST: f64 = 0.6;

/// Without `form`, a function is also a loop when the straight-line body is larger than this
/// and the loop does fewer operations: straight-line code of this size stops fitting the
/// instruction cache. It was 4 000 (a dense 32-joint chain's `g` and last Jacobian); on an AMD
/// EPYC the dense 16-joint chain's last Jacobian (2 404 operations straight, 1 538 as a loop)
/// took 514 ns straight and 286 ns as a loop (1.29× and 2.34× dynibo's 669 ns,
/// `docs/performance.md` §3), so from 2 000 on.
pub const STRAIGHT_AT_MOST_OPERATIONS: usize = 2_000;

/// Whether a function is written as a loop, from the operations of its two forms.
pub fn chosen(form: Form, straight: &OpCount, recursive: &OpCount) -> bool {
    let (s, r) = (straight.arithmetic(), recursive.arithmetic());
    match form {
        Form::Recursive => true,
        Form::Straight => false,
        Form::Auto => {
            (r as f64) <= RECURSIVE_AT_MOST * s as f64 || (s > STRAIGHT_AT_MOST_OPERATIONS && r < s)
        }
    }
}

/// `gravity_torque` as a loop over the tree, with its operation count.
pub fn gravity_body(tables: &Tables, masses: &Masses) -> (TokenStream, OpCount) {
    let count = tables.joints.len();
    let j = Literal::usize_unsuffixed(count);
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
    let (revolute, prismatic) = kinds(tables.joints.iter());
    let with_parent = tables.joints.iter().filter(|j| j.parent.is_some()).count();
    let ops = sum(&[
        (ANGLE, count),
        (MOTION, revolute),
        (GRAVITY_INTO_LINK, count),
        (REVOLUTE_ROW, revolute),
        (PRISMATIC_ROW, prismatic),
        (SHIFT_MOMENT, prismatic),
        (ADD_TO_PARENT, with_parent),
    ]);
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
    let (revolute, _) = kinds(chain.joints.iter().map(|&k| &tables.joints[k]));
    let multiplied = chain
        .joints
        .iter()
        .filter(|&&k| tables.joints[k].multiplier != 1.0)
        .count();
    // A chain whose joints have consecutive coordinates and no multiplier writes each column
    // once (`recursive::frame_jacobian`'s path for it); any other sums into its columns.
    let summed = if in_order(tables, chain) {
        0
    } else {
        chain.joints.len()
    };
    let ops = sum(&[
        (chain_ops(tables, chain), 1),
        (FRAME_ORIGIN, 1),
        (COLUMN, summed),
        (MULTIPLIED, multiplied),
        (LEVER_ARM, revolute),
    ]);
    (body, ops)
}

/// Whether the chain's joints have consecutive coordinates, all with multiplier 1: the case
/// in which `recursive::frame_jacobian` gives each joint its own column (the rule of the
/// runtime's `in_order`, which `Chain::new` applies when the table is compiled; the macro
/// cannot call it, and needs it here only to count the operations; the coordinates are
/// valid, so they end within `N`).
fn in_order(tables: &Tables, chain: &TableChain) -> bool {
    let first = chain.joints.first().map_or(0, |&k| tables.joints[k].coord);
    chain
        .joints
        .iter()
        .zip(first..)
        .all(|(&k, c)| tables.joints[k].coord == c && tables.joints[k].multiplier == 1.0)
}

/// `const CHAIN: Chain<K> = ...;`
fn chain_table(tables: &Tables, chain: &TableChain) -> TokenStream {
    let k = Literal::usize_unsuffixed(chain.joints.len());
    let joints = chain.joints.iter().map(|&i| joint(&tables.joints[i]));
    let Iso { r, t } = &chain.placement;
    let (r, t) = (mat3(r), vec3(t));
    quote! {
        const CHAIN: __cs::recursive::Chain<#k> =
            __cs::recursive::Chain::new([#(#joints),*], #r, #t);
    }
}

/// The loop over a chain (as in `gravity_body`).
fn chain_ops(tables: &Tables, chain: &TableChain) -> OpCount {
    let (revolute, prismatic) = kinds(chain.joints.iter().map(|&k| &tables.joints[k]));
    let joints = revolute + prismatic;
    sum(&[
        (ANGLE, joints),
        (MOTION, revolute),
        (CHILD_POSE, joints),
        (SHIFT, prismatic),
    ])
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
/// A revolute joint's `K Rz(θ)`: two columns turned.
const MOTION: OpCount = ops(12, 6, 0);
/// A link's world pose from its parent's: `R (K Rz)` and `p + R t`.
const CHILD_POSE: OpCount = ops(27 + 9, 18 + 6 + 3, 0);
/// A prismatic joint's origin: `o + d z`.
const SHIFT: OpCount = ops(3, 3, 0);
/// Gravity in the child's axes, `(K Rz)ᵀ γ`.
const GRAVITY_INTO_LINK: OpCount = ops(9, 6, 0);
/// `γₓ S_y − γ_y Sₓ`, times the multiplier, added to its row.
const REVOLUTE_ROW: OpCount = ops(2 + 1, 1 + 1, 0);
/// `−γ_z M`, times the multiplier, added to its row.
const PRISMATIC_ROW: OpCount = ops(1 + 1, 1, 1);
/// A subtree's moment about the joint's origin, `S + M d e_z`.
const SHIFT_MOMENT: OpCount = ops(1, 1, 0);
/// The subtree's moment added to its parent's: `(K Rz) S + M t`.
const ADD_TO_PARENT: OpCount = ops(9 + 3, 6 + 3 + 3, 0);
/// The frame's rotation and origin from the last link's.
const FRAME_POSE: OpCount = ops(27 + 9, 18 + 6 + 3, 0);
/// The frame's origin alone.
const FRAME_ORIGIN: OpCount = ops(9, 6 + 3, 0);
/// A column's six entries added into its coordinate's (times the multiplier, when it is not
/// 1: counted apart); not counted for a chain in order, whose columns are written once.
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

fn kinds<'a>(joints: impl Iterator<Item = &'a TableJoint>) -> (usize, usize) {
    joints.fold(
        (0, 0),
        |(r, p), j| {
            if j.revolute {
                (r + 1, p)
            } else {
                (r, p + 1)
            }
        },
    )
}

/// One `recursive::Joint`.
fn joint(j: &TableJoint) -> TokenStream {
    let parent = match j.parent {
        Some(p) => {
            let p = Literal::usize_unsuffixed(p);
            quote!(#p)
        }
        None => quote!(__cs::recursive::BASE),
    };
    let (revolute, coord) = (j.revolute, Literal::usize_unsuffixed(j.coord));
    let (multiplier, offset) = (plain(j.multiplier), plain(j.offset));
    let (r, t) = (mat3(&j.placement.r), vec3(&j.placement.t));
    quote! {
        __cs::recursive::Joint {
            parent: #parent,
            revolute: #revolute,
            coord: #coord,
            multiplier: #multiplier,
            offset: #offset,
            rotation: #r,
            translation: #t,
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
