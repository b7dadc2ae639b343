//! The quantities of constrained statics as symbolic expressions: potential (weight and
//! springs), gravity torque and stiffness, frame poses and Jacobians, constraints, their
//! Jacobian and curvature, wrench torques and the actuator torque.

//!
//! One module per part: `frames` (poses, geometric Jacobians, vector algebra), `rows` (the
//! constraint rows by the chain rule), `floating` (the floating base's quantities).

mod energy;
mod floating;
mod frames;
mod rows;

pub use floating::FloatingSym;
pub use frames::{frame_jacobian, FrameSym};

use crate::kinematics::{lower, Env, Kinematics, Vars, M3, V3};
use crate::model::Model;
use crate::regressor::Regressor;
use crate::sym::{gradient, hessian, Graph, Id, VarId};
use energy::{spring_energy, weight_energy};
use rows::{constraint_rows, ConstraintRows};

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
    /// On a floating base, every quantity with the base pose (`None` for a fixed base).
    pub floating: Option<FloatingSym>,
    /// The friction coefficient of each constraint row (0 without friction).
    pub friction: Vec<Id>,
}

/// Builds every quantity for `model`.
pub fn build(model: &Model) -> Symbolic {
    let mut g = Graph::new();
    let vars = Vars {
        params: model.params.len(),
        coords: model.coords.len(),
        constraints: model.constraints.len(),
        wrench_sites: model.wrenches.len(),
        base: model.floating.is_some(),
    };
    let coords = vars.coord_vars();
    // Variables first, so that they sort before derived terms in products (`l1 * s1`).
    for v in 0..vars.count() {
        g.var(VarId(v as u32));
    }
    let kin = Kinematics::new(&mut g, &vars, model);

    let energy = weight_energy(&mut g, &vars, model, |_, i| kin.com[i]);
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
    } = constraint_rows(&mut g, &vars, model, &frames, 0);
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
    let center_of_mass_jacobian: Vec<Vec<Id>> = center_of_mass
        .iter()
        .map(|&c| match g.as_const(c) {
            // No mass: no centre of mass, and no motion of it either.
            Some(v) if v.is_nan() => vec![c; coords.len()],
            _ => gradient(&mut g, c, &coords),
        })
        .collect();
    let floating = model.floating.as_ref().map(|_| {
        let fixed = floating::FixedBase {
            kin: &kin,
            frames: &frames,
            center_of_mass: &center_of_mass,
            center_of_mass_jacobian: &center_of_mass_jacobian,
        };
        floating::build(&mut g, &vars, model, &fixed)
    });
    let friction = friction_coefficients(&mut g, &vars, model);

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
        floating,
        friction,
    }
}

/// The friction coefficient of each constraint row (0 for a row without friction).
fn friction_coefficients(g: &mut Graph, vars: &Vars, model: &Model) -> Vec<Id> {
    model
        .constraints
        .iter()
        .map(|c| match &c.friction {
            Some(f) => lower(g, vars, &f.mu, &Env::EMPTY),
            None => Graph::ZERO,
        })
        .collect()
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
