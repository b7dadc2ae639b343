//! Merging of masses across fixed joints, at compile time.
//!
//! A *rigid group* is a link reached by a moving joint (or the root) together with every link
//! below it through fixed joints only. Every link with a constant mass in a group is merged
//! into one body: mass `M = Σ mᵢ` at the centre of mass `Σ mᵢ cᵢ / M`, expressed in the frame
//! of the group's first constant-mass link in depth-first order (its top link unless that
//! one's mass is symbolic, see `urdf_mass`). The potential then has one term per group instead
//! of one per link. Links with a symbolic mass keep their own term; all links stay frames.

use crate::geometry::Iso;
use crate::model::{Expr, Joint, JointKind, Link};

fn constants(v: &[Expr; 3]) -> Option<[f64; 3]> {
    Some([
        v[0].as_constant()?,
        v[1].as_constant()?,
        v[2].as_constant()?,
    ])
}

/// A rigid group whose masses were merged.
pub struct Merged {
    /// The link that carries the merged mass.
    pub carrier: usize,
    /// Every link whose mass went into it (the carrier first).
    pub members: Vec<usize>,
    pub mass: f64,
}

/// Merges constant masses within rigid groups. `joints` are in parent-first order, with
/// constant origins (as read from URDF).
pub fn merge_fixed(links: &mut [Link], joints: &[Joint], root: usize) -> Vec<Merged> {
    let mut merged = Vec::new();
    let n = links.len();
    // Top link of each link's group, and the link's pose in the top link's frame.
    let mut top: Vec<usize> = (0..n).collect();
    let mut in_top = vec![Iso::IDENTITY; n];
    let mut order = vec![root];
    for j in joints {
        order.push(j.child);
        if j.kind == JointKind::Fixed {
            let (Some(xyz), Some(rpy)) = (constants(&j.xyz), constants(&j.rpy)) else {
                continue;
            };
            // Snapped like the kinematics' constant rotations.
            let origin = Iso::origin(xyz, rpy);
            top[j.child] = top[j.parent];
            in_top[j.child] = in_top[j.parent].then(&origin);
        }
    }
    for &group in order.iter().filter(|&&l| top[l] == l) {
        let members: Vec<usize> = order
            .iter()
            .copied()
            .filter(|&l| top[l] == group)
            .filter(|&l| {
                links[l].mass.as_constant().is_some() && constants(&links[l].com).is_some()
            })
            .collect();
        let Some(&carrier) = members.first() else {
            continue;
        };
        if members.len() < 2 {
            continue;
        }
        let mut total = 0.0;
        let mut moment = [0.0; 3];
        for &l in &members {
            let m = links[l].mass.as_constant().unwrap_or(0.0);
            let c = constants(&links[l].com).unwrap_or([0.0; 3]);
            let c = in_top[l].apply(c);
            total += m;
            for k in 0..3 {
                moment[k] += m * c[k];
            }
        }
        for &l in &members {
            links[l].mass = Expr::Num(0.0);
            links[l].com = Expr::vec3([0.0; 3]);
        }
        if total > 0.0 {
            let com_top = moment.map(|x| x / total);
            links[carrier].mass = Expr::Num(total);
            links[carrier].com = Expr::vec3(in_top[carrier].apply_inverse(com_top));
        }
        merged.push(Merged {
            carrier,
            members,
            mass: total,
        });
    }
    merged
}
