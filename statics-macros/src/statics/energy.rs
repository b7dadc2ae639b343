//! The potential's two parts: the links' weight and the springs.

use super::frames::dot;
use crate::kinematics::{lower, Env, Vars, M3, V3};
use crate::model::Model;
use crate::sym::{Graph, Id};

/// `V_weight = −Σ mᵢ gravity · cᵢ`, `com(g, i)` the centre of mass of link `i` (asked for only
/// for links with mass, in link order).
pub fn weight_energy(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    mut com: impl FnMut(&mut Graph, usize) -> V3,
) -> Id {
    let gravity: V3 = model
        .gravity
        .clone()
        .map(|e| lower(g, vars, &e, &Env::EMPTY));
    let mut potential = Graph::ZERO;
    for (i, link) in model.links.iter().enumerate() {
        let m = lower(g, vars, &link.mass, &Env::EMPTY);
        if m == Graph::ZERO {
            continue;
        }
        let c = com(g, i);
        let h = dot(g, &gravity, &c);
        let mh = g.mul(m, h);
        potential = g.sub(potential, mh);
    }
    potential
}

/// `V_springs`: the sum of the springs' energies, over the frames' poses.
pub fn spring_energy(g: &mut Graph, vars: &Vars, model: &Model, poses: &[(V3, M3)]) -> Id {
    let env = Env {
        frames: poses,
        point: [Graph::ZERO; 3],
    };
    let mut energy = Graph::ZERO;
    for s in &model.springs {
        let e = lower(g, vars, &s.energy, &env);
        energy = g.add(energy, e);
    }
    energy
}
