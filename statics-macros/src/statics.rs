//! The quantities of constrained statics as symbolic expressions: potential (weight and
//! springs), gravity torque and stiffness, frame poses and Jacobians, constraints, their
//! Jacobian and curvature, wrench torques and the actuator torque.

use crate::kinematics::{lower, Env, Kinematics, Vars, M3, V3};
use crate::model::{ConstraintKind, JointKind, Model};
use crate::regressor::Regressor;
use crate::sym::{gradient, hessian, substitute, Graph, Id, VarId};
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
    /// `V = V_weight + V_springs`.
    pub potential: Id,
    /// `g = ∂V/∂q`, both parts.
    pub gravity_torque: Vec<Id>,
    /// `∂g/∂q = ∇²V`, both parts.
    pub gravity_stiffness: Vec<Vec<Id>>,
    /// The potential of the links' weight alone, and its gradient.
    pub weight_potential: Id,
    pub weight_torque: Vec<Id>,
    /// The potential of the springs alone, and its gradient.
    pub spring_potential: Id,
    pub spring_torque: Vec<Id>,
    pub spring_stiffness: Vec<Vec<Id>>,
    pub frames: Vec<FrameSym>,
    pub constraints: Vec<Id>,
    /// Outward unit normal of each contact row (zero for other rows).
    pub contact_normals: Vec<V3>,
    pub constraint_jacobian: Vec<Vec<Id>>,
    pub constraint_curvature: Vec<Vec<Id>>,
    pub wrench_torque: Vec<Id>,
    pub wrench_stiffness: Vec<Vec<Id>>,
    pub actuator_torque: Vec<Id>,
    /// `π`: `(m, m·cx, m·cy, m·cz)` of every link.
    pub inertial: Vec<Id>,
    /// `y(q)`, `Y(q)` and the base columns.
    pub regressor: Regressor,
    /// `M = Σ mᵢ`, the robot's total mass.
    pub total_mass: Id,
    /// `c(q) = Σ mᵢ cᵢ(q) / M`, the whole robot's centre of mass in world coordinates.
    pub center_of_mass: Vec<Id>,
    /// `∂c/∂q`, 3 × n, row by row.
    pub center_of_mass_jacobian: Vec<Vec<Id>>,
}

fn dot(g: &mut Graph, a: &V3, b: &V3) -> Id {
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
fn cross(g: &mut Graph, a: &V3, b: &V3) -> V3 {
    let mut out = [Graph::ZERO; 3];
    for (i, o) in out.iter_mut().enumerate() {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let x = g.mul(a[j], b[k]);
        let y = g.mul(a[k], b[j]);
        *o = g.sub(x, y);
    }
    out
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
        g.var(VarId(v as u32));
    }
    let kin = Kinematics::new(&mut g, &vars, model);

    let energy = weight_energy(&mut g, &vars, model, &kin);
    let weight = Part::of(&mut g, energy, &coords);

    let n_frames = model.links.len() + model.frames.len();
    let frames: Vec<FrameSym> = (0..n_frames)
        .map(|f| FrameSym {
            position: kin.position(f),
            rotation: kin.rotation(&mut g, f),
            jacobian: frame_jacobian(&mut g, &vars, model, &kin, f),
        })
        .collect();

    // The springs read the frame origins; their energy is differentiated apart from the
    // weight's, so a robot without springs keeps the weight's expressions unchanged.
    // The frames' poses, read by the springs and the regressor.
    let poses: Vec<(V3, M3)> = frames.iter().map(|f| (f.position, f.rotation)).collect();
    let energy = spring_energy(&mut g, &vars, model, &poses);
    let springs = Part::of(&mut g, energy, &coords);
    let whole = weight.plus(&mut g, &springs);

    let ConstraintRows {
        values: constraints,
        normals: contact_normals,
        jacobian: constraint_jacobian,
    } = constraint_rows(&mut g, &vars, model, &frames);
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
        let mut tau = g.add(whole.torque[col], wrench_torque[col]);
        for (i, row) in constraint_jacobian.iter().enumerate() {
            let l = g.var(vars.multiplier(i));
            let t = g.mul(row[col], l);
            tau = g.add(tau, t);
        }
        actuator_torque.push(tau);
    }

    // Last, so that the nodes of every other quantity keep their order.
    let regressor = crate::regressor::build(&mut g, &vars, model, &poses);
    let inertial = inertial_parameters(&mut g, &vars, model);
    let (total_mass, center_of_mass) = center_of_mass(&mut g, &vars, model, &kin);
    let center_of_mass_jacobian = center_of_mass
        .iter()
        .map(|&c| match g.as_const(c) {
            // No mass: no centre of mass, and no motion of it either.
            Some(v) if v.is_nan() => vec![c; coords.len()],
            _ => gradient(&mut g, c, &coords),
        })
        .collect();

    Symbolic {
        graph: g,
        vars,
        potential: whole.energy,
        gravity_torque: whole.torque,
        gravity_stiffness: whole.stiffness,
        weight_potential: weight.energy,
        weight_torque: weight.torque,
        spring_potential: springs.energy,
        spring_torque: springs.torque,
        spring_stiffness: springs.stiffness,
        frames,
        constraints,
        contact_normals,
        constraint_jacobian,
        constraint_curvature,
        wrench_torque,
        wrench_stiffness,
        actuator_torque,
        inertial,
        regressor,
        total_mass,
        center_of_mass,
        center_of_mass_jacobian,
    }
}

/// `M = Σ mᵢ` and `c = Σ mᵢ cᵢ / M` over the links (world centres of mass). With no mass at
/// all, `c` is `0/0`: NaN, as the centre of mass of nothing is undefined.
fn center_of_mass(g: &mut Graph, vars: &Vars, model: &Model, kin: &Kinematics) -> (Id, Vec<Id>) {
    let mut mass = Graph::ZERO;
    let mut moment = [Graph::ZERO; 3];
    for (i, link) in model.links.iter().enumerate() {
        let m = lower(g, vars, &link.mass, &Env::EMPTY);
        if m == Graph::ZERO {
            continue;
        }
        mass = g.add(mass, m);
        for (k, acc) in moment.iter_mut().enumerate() {
            let t = g.mul(m, kin.com[i][k]);
            *acc = g.add(*acc, t);
        }
    }
    if mass == Graph::ZERO {
        // `0/0` would fold to 0: say that there is no centre of mass.
        let nan = g.constant(f64::NAN);
        return (mass, vec![nan; 3]);
    }
    let com = moment.iter().map(|&mk| g.div(mk, mass)).collect();
    (mass, com)
}

/// `(m, m·cx, m·cy, m·cz)` of every link, from its mass and centre of mass.
fn inertial_parameters(g: &mut Graph, vars: &Vars, model: &Model) -> Vec<Id> {
    let mut out = Vec::with_capacity(4 * model.links.len());
    for link in &model.links {
        let m = lower(g, vars, &link.mass, &Env::EMPTY);
        out.push(m);
        for c in &link.com {
            let c = lower(g, vars, c, &Env::EMPTY);
            out.push(g.mul(m, c));
        }
    }
    out
}

/// A part of the potential with its gradient and Hessian.
struct Part {
    energy: Id,
    torque: Vec<Id>,
    stiffness: Vec<Vec<Id>>,
}

impl Part {
    fn of(g: &mut Graph, energy: Id, coords: &[VarId]) -> Part {
        Part {
            energy,
            torque: gradient(g, energy, coords),
            stiffness: hessian(g, energy, coords),
        }
    }

    /// The sum of two parts, term by term.
    fn plus(&self, g: &mut Graph, other: &Part) -> Part {
        let n = self.torque.len();
        Part {
            energy: g.add(self.energy, other.energy),
            torque: (0..n)
                .map(|i| g.add(self.torque[i], other.torque[i]))
                .collect(),
            stiffness: (0..n)
                .map(|i| {
                    (0..n)
                        .map(|j| g.add(self.stiffness[i][j], other.stiffness[i][j]))
                        .collect()
                })
                .collect(),
        }
    }
}

/// `V_weight = −Σ mᵢ gravity · cᵢ`.
fn weight_energy(g: &mut Graph, vars: &Vars, model: &Model, kin: &Kinematics) -> Id {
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
        let h = dot(g, &gravity, &kin.com[i]);
        let mh = g.mul(m, h);
        potential = g.sub(potential, mh);
    }
    potential
}

/// `V_springs`: the sum of the springs' energies, over the frames' poses.
fn spring_energy(g: &mut Graph, vars: &Vars, model: &Model, poses: &[(V3, M3)]) -> Id {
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

/// The constraint rows: `φ`, the contact normals and `J_φ`.
struct ConstraintRows {
    values: Vec<Id>,
    normals: Vec<V3>,
    jacobian: Vec<Vec<Id>>,
}

/// Placeholder variables for the pose entries of every frame (12 per frame: position, then
/// the rotation row by row), numbered after everything else.
struct PosePlaceholders {
    first: u32,
}

impl PosePlaceholders {
    fn position(&self, f: usize, k: usize) -> VarId {
        VarId(self.first + (12 * f + k) as u32)
    }
    fn rotation(&self, f: usize, i: usize, j: usize) -> VarId {
        VarId(self.first + (12 * f + 3 + 3 * i + j) as u32)
    }
}

/// `φ`, the contact normal and `J_φ` of every constraint row.
///
/// Each row is first built over placeholder variables standing for the frame poses it reads;
/// `J_φ` is then the chain rule `∂φ/∂q + Σ ∂φ/∂p · J_p + Σ ∂φ/∂R · ∂R/∂q`, with the frames'
/// geometric Jacobians (`∂R[:, m]/∂q_c = ω_c × R[:, m]`). This shares the lever arms and axes
/// with the frame Jacobians instead of differentiating the poses again.
fn constraint_rows(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    frames: &[FrameSym],
) -> ConstraintRows {
    let surface_first = vars.count() as u32;
    let holders = PosePlaceholders {
        first: surface_first + 3,
    };
    let placeholder_poses: Vec<(V3, M3)> = (0..frames.len())
        .map(|f| {
            let p = [0, 1, 2].map(|k| g.var(holders.position(f, k)));
            let r = [0, 1, 2].map(|i| [0, 1, 2].map(|j| g.var(holders.rotation(f, i, j))));
            (p, r)
        })
        .collect();
    let (rows, normals) = rows_over_placeholders(g, vars, model, &placeholder_poses, surface_first);
    let n = vars.coords;
    let mut wrt: Vec<VarId> = vars.coord_vars();
    for f in 0..frames.len() {
        wrt.extend((0..3).map(|k| holders.position(f, k)));
        wrt.extend((0..9).map(|e| holders.rotation(f, e / 3, e % 3)));
    }
    let mut map: BTreeMap<VarId, Id> = BTreeMap::new();
    for (f, frame) in frames.iter().enumerate() {
        for k in 0..3 {
            map.insert(holders.position(f, k), frame.position[k]);
            for j in 0..3 {
                map.insert(holders.rotation(f, k, j), frame.rotation[k][j]);
            }
        }
    }
    let mut jacobian = Vec::with_capacity(rows.len());
    for &row in &rows {
        let partial = gradient(g, row, &wrt);
        let partial = substitute(g, &partial, &map);
        let mut jrow: Vec<Id> = partial[..n].to_vec();
        for (f, frame) in frames.iter().enumerate() {
            let base = n + 12 * f;
            let dp = &partial[base..base + 3];
            let dr = &partial[base + 3..base + 12];
            if dp.iter().chain(dr).all(|&d| d == Graph::ZERO) {
                continue;
            }
            let jac = &frame.jacobian;
            let reads_rotation = dr.iter().any(|&d| d != Graph::ZERO);
            for (c, entry) in jrow.iter_mut().enumerate() {
                for k in 0..3 {
                    let t = g.mul(dp[k], jac[k][c]);
                    *entry = g.add(*entry, t);
                }
                if !reads_rotation {
                    continue;
                }
                let omega = [jac[3][c], jac[4][c], jac[5][c]];
                for m in 0..3 {
                    let column = [0, 1, 2].map(|i| frame.rotation[i][m]);
                    let rate = cross(g, &omega, &column);
                    for i in 0..3 {
                        let t = g.mul(dr[3 * i + m], rate[i]);
                        *entry = g.add(*entry, t);
                    }
                }
            }
        }
        jacobian.push(jrow);
    }
    let everything = [rows.as_slice(), &normals.concat()].concat();
    let resolved = substitute(g, &everything, &map);
    let (values, flat_normals) = resolved.split_at(rows.len());
    ConstraintRows {
        values: values.to_vec(),
        normals: flat_normals.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(),
        jacobian,
    }
}

/// `φ` and the contact normal of every row over the placeholder poses (a general surface's
/// `ψ` over placeholder point variables numbered from `surface_first`, its gradient there,
/// then the point replaced by the frame's placeholder origin).
fn rows_over_placeholders(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    placeholder_poses: &[(V3, M3)],
    surface_first: u32,
) -> (Vec<Id>, Vec<V3>) {
    let env = Env {
        frames: placeholder_poses,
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
                let (phi, n) = surface_row(g, vars, placeholder_poses, surface_first, *frame, psi);
                rows.push(phi);
                normals.push(n);
            }
        }
    }
    (rows, normals)
}

/// `φ = −ψ/|∇ψ|` and `n̂ = ∇ψ/|∇ψ|` of a contact on the surface `ψ = 0` at frame `frame`:
/// `ψ` over placeholder point variables, its gradient there, then the point replaced by the
/// frame's (placeholder) origin.
fn surface_row(
    g: &mut Graph,
    vars: &Vars,
    placeholder_poses: &[(V3, M3)],
    surface_first: u32,
    frame: usize,
    psi: &crate::model::Expr,
) -> (Id, V3) {
    let placeholders = [0, 1, 2].map(|k| VarId(surface_first + k));
    let point = placeholders.map(|v| g.var(v));
    let local = Env {
        frames: placeholder_poses,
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
    let map: BTreeMap<VarId, Id> = placeholders
        .iter()
        .copied()
        .zip(placeholder_poses[frame].0)
        .collect();
    let out = substitute(g, &[phi, n[0], n[1], n[2]], &map);
    (out[0], [out[1], out[2], out[3]])
}
