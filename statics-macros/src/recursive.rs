//! The tables of the recursive form (`statics_runtime::recursive`): the model's constant
//! kinematics and masses, numerically, with every fixed joint folded into the moving joint
//! before it and every moving joint's frame turned so that its axis is `z`.
//!
//! A link's frame in the tables (its *internal* frame) is its model frame turned by the
//! rotation `A` of the joint that moves it, `A e_z = axis`: then the joint's rotation
//! `Rot(axis, θ) = A Rz(θ) Aᵀ` becomes `Rz(θ)` and the constant part `Aᵀ` moves into what the
//! link carries (its centres of mass, its children's origins, its frames). Built only when
//! every number is a constant; the emitter writes the tables as `const` items.

use crate::geometry::snap;
pub use crate::geometry::Iso;
use crate::model::{Expr, JointKind, Model};

/// A moving joint of the tables (`recursive::Joint`).
#[derive(Clone, Debug, PartialEq)]
pub struct TableJoint {
    /// The moving joint whose child carries this one (`None`: the base).
    pub parent: Option<usize>,
    pub revolute: bool,
    pub coord: usize,
    pub multiplier: f64,
    pub offset: f64,
    /// The joint frame (axis along `z`) in the parent's internal frame.
    pub placement: Iso,
}

/// What a moving joint's child link carries (`recursive::Body`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TableBody {
    /// The child link's own mass (with what is fixed to it).
    pub mass: f64,
    pub mass_moment: [f64; 3],
    pub subtree_mass: f64,
}

/// A frame's chain (`recursive::Chain`): the moving joints from the base, and the frame's
/// placement on the last one's child (on the base when the list is empty).
#[derive(Clone, Debug, PartialEq)]
pub struct TableChain {
    pub joints: Vec<usize>,
    pub placement: Iso,
}

/// The kinematic tables of a robot whose joint origins and frames are constants.
#[derive(Clone, Debug)]
pub struct Tables {
    pub joints: Vec<TableJoint>,
    /// Every frame's chain, by frame index (links, then declared frames).
    pub chains: Vec<TableChain>,
    /// `Some` when the masses, centres of mass and gravity are constants too.
    pub masses: Option<Masses>,
}

/// The masses of the tables, for `gravity_torque`.
#[derive(Clone, Debug)]
pub struct Masses {
    /// One per moving joint.
    pub bodies: Vec<TableBody>,
    pub gravity: [f64; 3],
}

fn constants(v: &[Expr; 3]) -> [f64; 3] {
    v.each_ref().map(|e| e.as_constant().unwrap_or(0.0))
}

/// The tables, or `None` when the kinematics read a field.
pub fn tables(model: &Model) -> Option<Tables> {
    if model.variable_kinematics().is_some() {
        return None;
    }
    // Each link's anchor: the moving joint whose child it is fixed to (`None`: the base), and
    // its model frame in that child's internal frame.
    let mut anchors: Vec<(Option<usize>, Iso)> = vec![(None, Iso::IDENTITY); model.links.len()];
    let mut joints: Vec<TableJoint> = Vec::new();
    for j in &model.joints {
        let (anchor, on_anchor) = anchors[j.parent];
        let origin = Iso::origin(constants(&j.xyz), constants(&j.rpy));
        let placed = on_anchor.then(&origin);
        anchors[j.child] = match (&j.motion, j.kind) {
            (Some(m), JointKind::Revolute | JointKind::Prismatic) => {
                let a = axis_to_z(j.axis);
                joints.push(TableJoint {
                    parent: anchor,
                    revolute: j.kind == JointKind::Revolute,
                    coord: m.coord,
                    multiplier: m.multiplier,
                    offset: m.offset,
                    placement: placed.then(&Iso::rotation(a)),
                });
                (Some(joints.len() - 1), Iso::rotation(transpose(&a)))
            }
            _ => (anchor, placed),
        };
    }
    let frame_anchor = |f: usize| -> (Option<usize>, Iso) {
        match f.checked_sub(model.links.len()) {
            None => anchors[f],
            Some(i) => {
                let fr = &model.frames[i];
                let (a, on) = anchors[fr.link];
                let placement = Iso::origin(constants(&fr.xyz), constants(&fr.rpy));
                (a, on.then(&placement))
            }
        }
    };
    let chains = (0..model.links.len() + model.frames.len())
        .map(|f| {
            let (anchor, placement) = frame_anchor(f);
            let mut path = Vec::new();
            let mut at = anchor;
            while let Some(k) = at {
                path.push(k);
                at = joints[k].parent;
            }
            path.reverse();
            TableChain {
                joints: path,
                placement,
            }
        })
        .collect();
    let masses = model.variable_masses().is_none().then(|| {
        let mut bodies = vec![TableBody::default(); joints.len()];
        for (l, (anchor, on)) in model.links.iter().zip(&anchors) {
            // A link fixed to the base does not move: it adds nothing to `g`.
            let Some(k) = anchor else { continue };
            let m = l.mass.as_constant().unwrap_or(0.0);
            let c = on.apply(constants(&l.com));
            let b = &mut bodies[*k];
            b.mass += m;
            b.mass_moment = add(&b.mass_moment, &c.map(|x| m * x));
        }
        for k in (0..joints.len()).rev() {
            bodies[k].subtree_mass += bodies[k].mass;
            if let Some(p) = joints[k].parent {
                bodies[p].subtree_mass += bodies[k].subtree_mass;
            }
        }
        Masses {
            bodies,
            gravity: constants(&model.gravity),
        }
    });
    Some(Tables {
        joints,
        chains,
        masses,
    })
}

/// A rotation `A` with `A e_z = axis` (its columns are an orthonormal frame whose `z` is the
/// axis): exact for the coordinate axes.
fn axis_to_z(axis: [f64; 3]) -> [[f64; 3]; 3] {
    let norm = dot(&axis, &axis).sqrt();
    let z = axis.map(|a| a / norm);
    // The coordinate axis least along `z` (the first such), made orthogonal to it.
    let least = (0..3)
        .min_by(|&a, &b| z[a].abs().total_cmp(&z[b].abs()))
        .unwrap_or(0);
    let mut e = [0.0; 3];
    e[least] = 1.0;
    let along = dot(&e, &z);
    let x = {
        let v = [
            e[0] - along * z[0],
            e[1] - along * z[1],
            e[2] - along * z[2],
        ];
        let n = dot(&v, &v).sqrt();
        v.map(|c| snap(c / n))
    };
    let y = cross(&z, &x).map(snap);
    // Columns x, y, z.
    std::array::from_fn(|r| [x[r], y[r], z[r]])
}

fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|r| std::array::from_fn(|c| a[c][r]))
}

fn add(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] + b[i])
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
