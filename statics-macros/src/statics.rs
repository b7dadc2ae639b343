//! The quantities of constrained statics as symbolic expressions: potential, gravity torque and
//! stiffness, frame poses and Jacobians, constraints, their Jacobian and curvature, wrench
//! torques and the actuator torque.

use crate::kinematics::{lower, Env, Kinematics, Vars, M3, V3};
use crate::model::{ConstraintKind, JointKind, Model};
use crate::sym::{gradient, hessian, substitute, Graph, Id};
use std::collections::BTreeMap;

/// Pose and Jacobian of one frame.
pub struct FrameSym {
    pub position: V3,
    pub rotation: M3,
    /// `jacobian[row][column]`, rows 0–2 linear, 3–5 angular velocity.
    pub jacobian: Vec<Vec<Id>>,
}

/// Every generated quantity, sharing one graph.
pub struct Symbolic {
    pub graph: Graph,
    pub vars: Vars,
    pub potential: Id,
    pub gravity_torque: Vec<Id>,
    pub gravity_stiffness: Vec<Vec<Id>>,
    pub frames: Vec<FrameSym>,
    pub constraints: Vec<Id>,
    /// Outward unit normal of each contact row (zero for other rows).
    pub contact_normals: Vec<V3>,
    pub constraint_jacobian: Vec<Vec<Id>>,
    pub constraint_curvature: Vec<Vec<Id>>,
    pub wrench_torque: Vec<Id>,
    pub wrench_stiffness: Vec<Vec<Id>>,
    pub actuator_torque: Vec<Id>,
}

fn dot(g: &mut Graph, a: &V3, b: &V3) -> Id {
    let mut acc = Graph::ZERO;
    for k in 0..3 {
        let t = g.mul(a[k], b[k]);
        acc = g.add(acc, t);
    }
    acc
}

/// The frame Jacobian: linear rows by differentiating the origin, angular rows from the world
/// axes of the revolute joints between the root and the frame.
pub fn frame_jacobian(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    kin: &Kinematics,
    f: usize,
) -> Vec<Vec<Id>> {
    let n = vars.coords;
    let coords = vars.coord_vars();
    let mut jac = vec![vec![Graph::ZERO; n]; 6];
    let p = kin.position(f);
    for k in 0..3 {
        jac[k] = gradient(g, p[k], &coords);
    }
    for &j in kin.ancestors(kin.link_of(model, f)) {
        let joint = &model.joints[j];
        if joint.kind != JointKind::Revolute {
            continue;
        }
        let Some(m) = &joint.motion else { continue };
        let axis = kin.joint_axis(j);
        let k = g.constant(m.multiplier);
        for r in 0..3 {
            let t = g.mul(k, axis[r]);
            jac[3 + r][m.coord] = g.add(jac[3 + r][m.coord], t);
        }
    }
    jac
}

/// Builds every quantity for `model`.
pub fn build(model: &Model) -> Symbolic {
    let mut g = Graph::new();
    let vars = Vars {
        params: model.params.len(),
        coords: model.coords.len(),
        constraints: model.constraints.len(),
        wrench_sites: model.wrenches.len(),
    };
    let coords = vars.coord_vars();
    // Variables first, so that they sort before derived terms in products (`l1 * s1`).
    for v in 0..vars.count() {
        g.var(v as u32);
    }
    let kin = Kinematics::new(&mut g, &vars, model);

    // V = −Σ mᵢ gravity · cᵢ
    let gravity: V3 = model
        .gravity
        .clone()
        .map(|e| lower(&mut g, &vars, &e, &Env::EMPTY));
    let mut potential = Graph::ZERO;
    for (i, link) in model.links.iter().enumerate() {
        let m = lower(&mut g, &vars, &link.mass, &Env::EMPTY);
        if m == Graph::ZERO {
            continue;
        }
        let h = dot(&mut g, &gravity, &kin.com[i]);
        let mh = g.mul(m, h);
        potential = g.sub(potential, mh);
    }
    let gravity_torque = gradient(&mut g, potential, &coords);
    let gravity_stiffness = hessian(&mut g, potential, &coords);

    let n_frames = model.links.len() + model.frames.len();
    let frames: Vec<FrameSym> = (0..n_frames)
        .map(|f| FrameSym {
            position: kin.position(f),
            rotation: kin.rotation(&mut g, f),
            jacobian: frame_jacobian(&mut g, &vars, model, &kin, f),
        })
        .collect();

    let (constraints, contact_normals) = constraint_rows(&mut g, &vars, model, &frames);
    let constraint_jacobian: Vec<Vec<Id>> = constraints
        .iter()
        .map(|&c| gradient(&mut g, c, &coords))
        .collect();
    // Σ λᵢ φᵢ, whose Hessian is the curvature term of the equilibrium Jacobian.
    let mut weighted = Graph::ZERO;
    for (i, &c) in constraints.iter().enumerate() {
        let l = g.var(vars.multiplier(i));
        let t = g.mul(l, c);
        weighted = g.add(weighted, t);
    }
    let constraint_curvature = hessian(&mut g, weighted, &coords);

    // Σ Jᵢᵀ wᵢ over the declared wrench sites.
    let mut wrench_torque = vec![Graph::ZERO; vars.coords];
    for (site, &f) in model.wrenches.iter().enumerate() {
        let w: Vec<Id> = (0..6).map(|k| g.var(vars.wrench(site, k))).collect();
        for (col, tau) in wrench_torque.iter_mut().enumerate() {
            for (row, &wk) in w.iter().enumerate() {
                let t = g.mul(frames[f].jacobian[row][col], wk);
                *tau = g.add(*tau, t);
            }
        }
    }
    let wrench_stiffness: Vec<Vec<Id>> = wrench_torque
        .iter()
        .map(|&t| gradient(&mut g, t, &coords))
        .collect();

    let mut actuator_torque = Vec::with_capacity(vars.coords);
    for col in 0..vars.coords {
        let mut tau = g.add(gravity_torque[col], wrench_torque[col]);
        for (i, row) in constraint_jacobian.iter().enumerate() {
            let l = g.var(vars.multiplier(i));
            let t = g.mul(row[col], l);
            tau = g.add(tau, t);
        }
        actuator_torque.push(tau);
    }

    Symbolic {
        graph: g,
        vars,
        potential,
        gravity_torque,
        gravity_stiffness,
        frames,
        constraints,
        contact_normals,
        constraint_jacobian,
        constraint_curvature,
        wrench_torque,
        wrench_stiffness,
        actuator_torque,
    }
}

/// `φ` and the contact normal of every constraint row.
fn constraint_rows(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    frames: &[FrameSym],
) -> (Vec<Id>, Vec<V3>) {
    let poses: Vec<(V3, M3)> = frames.iter().map(|f| (f.position, f.rotation)).collect();
    let env = Env {
        frames: &poses,
        point: [Graph::ZERO; 3],
    };
    let mut rows = Vec::new();
    let mut normals = Vec::new();
    for c in &model.constraints {
        match &c.kind {
            ConstraintKind::Plain => {
                rows.push(lower(g, vars, &c.expr, &env));
                normals.push([Graph::ZERO; 3]);
            }
            ConstraintKind::Contact { normal } => {
                rows.push(lower(g, vars, &c.expr, &env));
                normals.push(normal.clone().map(|e| lower(g, vars, &e, &env)));
            }
            ConstraintKind::Surface { frame, psi } => {
                // ψ over placeholder point variables, its gradient there, then the point
                // substituted by the frame origin: φ = −ψ/|∇ψ|, n̂ = ∇ψ/|∇ψ|.
                let first = vars.count() as u32;
                let placeholders = [first, first + 1, first + 2];
                let point = placeholders.map(|v| g.var(v));
                let local = Env {
                    frames: &poses,
                    point,
                };
                let psi = lower(g, vars, psi, &local);
                let grad = gradient(g, psi, &placeholders);
                let mut n2 = Graph::ZERO;
                for &d in &grad {
                    let t = g.mul(d, d);
                    n2 = g.add(n2, t);
                }
                let length = g.sqrt(n2);
                let ratio = g.div(psi, length);
                let phi = g.neg(ratio);
                let n: Vec<Id> = grad.iter().map(|&d| g.div(d, length)).collect();
                let map: BTreeMap<u32, Id> =
                    placeholders.iter().copied().zip(poses[*frame].0).collect();
                let out = substitute(g, &[phi, n[0], n[1], n[2]], &map);
                rows.push(out[0]);
                normals.push([out[1], out[2], out[3]]);
            }
        }
    }
    (rows, normals)
}
