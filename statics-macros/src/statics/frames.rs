//! Frame poses and geometric Jacobians as symbolic expressions, and the small vector algebra
//! the quantities share.

use crate::kinematics::{Kinematics, Vars, M3, V3};
use crate::model::{JointKind, Model};
use crate::sym::{Graph, Id};

/// Pose and Jacobian of one frame.
pub struct FrameSym {
    pub position: V3,
    pub rotation: M3,
    /// `jacobian[row][column]`, rows 0–2 linear, 3–5 angular velocity.
    pub jacobian: Vec<Vec<Id>>,
}

pub fn dot(g: &mut Graph, a: &V3, b: &V3) -> Id {
    let mut acc = Graph::ZERO;
    for k in 0..3 {
        let t = g.mul(a[k], b[k]);
        acc = g.add(acc, t);
    }
    acc
}

/// The geometric frame Jacobian, column by column from the joints between the root and the
/// frame: a revolute joint with world axis `z` through `o` contributes `z × (p − o)` (linear) and
/// `z` (angular), a prismatic joint `z` (linear), each scaled by the joint's multiplier of its
/// coordinate. The lever arms `p − o` are accumulated from the frame back to the root out of
/// the per-joint segments, so the axes and segments that the pose already computes are shared
/// (cheaper than differentiating the position, which expands the same products again).
pub fn frame_jacobian(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    kin: &Kinematics,
    f: usize,
) -> Vec<Vec<Id>> {
    let n = vars.coords;
    let mut jac = vec![vec![Graph::ZERO; n]; 6];
    // p − (origin of the frame's link), then of each joint's child link on the way down.
    let mut lever = kin.frame_offset(f);
    for &j in kin.ancestors(kin.link_of(model, f)).iter().rev() {
        let joint = &model.joints[j];
        if let Some(m) = &joint.motion {
            let axis = kin.joint_axis(j);
            let k = g.constant(m.multiplier);
            let (linear, angular) = match joint.kind {
                JointKind::Revolute => (cross(g, &axis, &lever), Some(axis)),
                JointKind::Prismatic => (axis, None),
                JointKind::Fixed => ([Graph::ZERO; 3], None),
            };
            for r in 0..3 {
                let t = g.mul(k, linear[r]);
                jac[r][m.coord] = g.add(jac[r][m.coord], t);
                if let Some(a) = angular {
                    let t = g.mul(k, a[r]);
                    jac[3 + r][m.coord] = g.add(jac[3 + r][m.coord], t);
                }
            }
        }
        let segment = kin.joint_segment(j);
        lever = [0, 1, 2].map(|k| g.add_grouped(segment[k], lever[k]));
    }
    jac
}

/// `a × b`.
pub fn cross(g: &mut Graph, a: &V3, b: &V3) -> V3 {
    let mut out = [Graph::ZERO; 3];
    for (i, o) in out.iter_mut().enumerate() {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let x = g.mul(a[j], b[k]);
        let y = g.mul(a[k], b[j]);
        *o = g.sub(x, y);
    }
    out
}
