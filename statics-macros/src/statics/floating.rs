//! The quantities of a floating base: every frame, the potential and the constraint rows in
//! world coordinates for a base pose `X_b = (R_b, p_b)` (twelve variables of the engine), with
//! six base rows or columns before the joints'.
//!
//! Conventions (the facade's docs state them for users):
//! - generalized velocity `ν = [v_b; ω_b; q̇]`, the base twist in **base axes** at the base
//!   origin: `ṗ_b = R_b v_b`, `Ṙ_b = R_b [ω_b]×` (Pinocchio's free-flyer convention);
//! - frame Jacobians `6 × (6 + n)`: linear velocity of the frame origin, then angular velocity,
//!   **world axes**, columns in the order of `ν`;
//! - `g = ∂V/∂ν`: the base rows are the derivative of `V` along the base twist, so rows 0–2 are
//!   `−M R_bᵀ g⃗` (the force the supports must supply, base axes) and rows 3–5 the moment about
//!   the base origin.
//!
//! Everything is built from the fixed-base quantities (the base frame standing for the world):
//! a point `x` of the robot is at `p_b + R_b x`, and a derivative along the base twist is read
//! off the gradient in `R_b` and `p_b` (`∂/∂v_b = R_bᵀ ∂/∂p_b`, and for `∂/∂ω_b` the
//! antisymmetric part of `R_bᵀ ∂/∂R_b`).

use super::energy::{spring_energy, weight_energy};
use super::frames::FrameSym;
use super::rows::{constraint_rows, ConstraintRows};
use crate::kinematics::{mat_vec, Kinematics, Vars, M3, V3};
use crate::model::Model;
use crate::sym::{gradient, Graph, Id, VarId};

/// Every quantity of a floating base (see the module's conventions).
pub struct FloatingSym {
    /// `V(X_b, q)`: the links' weight in the world, and the springs.
    pub potential: Id,
    /// `∂V/∂ν`, 6 + n rows.
    pub gravity_torque: Vec<Id>,
    /// World poses and `6 × (6 + n)` Jacobians, in the order of the fixed-base frames.
    pub frames: Vec<FrameSym>,
    /// The whole robot's centre of mass in world coordinates.
    pub center_of_mass: Vec<Id>,
    /// Its `3 × (6 + n)` Jacobian, row by row.
    pub center_of_mass_jacobian: Vec<Vec<Id>>,
    /// `φ(X_b, q)`.
    pub constraints: Vec<Id>,
    /// Outward unit normals in world axes.
    pub contact_normals: Vec<V3>,
    /// `K × (6 + n)`.
    pub constraint_jacobian: Vec<Vec<Id>>,
    /// `Σ Jᵢᵀ wᵢ`, 6 + n rows.
    pub wrench_torque: Vec<Id>,
    /// `g + Σ Jᵢᵀ wᵢ + J_φᵀ λ`, 6 + n rows; the base rows are what the contacts must supply.
    pub actuator_torque: Vec<Id>,
}

/// The base pose as engine variables.
struct Base {
    rotation: M3,
    translation: V3,
}

impl Base {
    fn new(g: &mut Graph, vars: &Vars) -> Base {
        Base {
            rotation: [0, 1, 2].map(|i| [0, 1, 2].map(|j| g.var(vars.base_rotation(i, j)))),
            translation: [0, 1, 2].map(|k| g.var(vars.base_translation(k))),
        }
    }

    /// `p_b + R_b x`.
    fn point(&self, g: &mut Graph, x: &V3) -> V3 {
        let rx = mat_vec(g, &self.rotation, x);
        [0, 1, 2].map(|k| g.add(self.translation[k], rx[k]))
    }

    /// `R_b M`.
    fn rotate_matrix(&self, g: &mut Graph, m: &M3) -> M3 {
        let columns = [0, 1, 2].map(|c| {
            let col = [m[0][c], m[1][c], m[2][c]];
            mat_vec(g, &self.rotation, &col)
        });
        [0, 1, 2].map(|r| [0, 1, 2].map(|c| columns[c][r]))
    }

    /// The `rows × (6 + n)` Jacobian of the world point `p_b + R_b x` whose fixed-base
    /// Jacobian (3 rows: linear) is `linear`, and, when `angular` is given, the angular rows.
    fn jacobian(
        &self,
        g: &mut Graph,
        x: &V3,
        linear: &[Vec<Id>],
        angular: Option<&[Vec<Id>]>,
    ) -> Vec<Vec<Id>> {
        let n = linear.first().map_or(0, Vec::len);
        let rows = if angular.is_some() { 6 } else { 3 };
        let mut out = vec![vec![Graph::ZERO; 6 + n]; rows];
        let r = self.rotation;
        for c in 0..3 {
            // ∂/∂v_b: the base axes; ∂/∂ω_b: R_b (e_c × x).
            let mut lever = [Graph::ZERO; 3];
            let (j, k) = ((c + 1) % 3, (c + 2) % 3);
            lever[j] = g.neg(x[k]);
            lever[k] = x[j];
            let moved = mat_vec(g, &r, &lever);
            for row in 0..3 {
                out[row][c] = r[row][c];
                out[row][3 + c] = moved[row];
                if angular.is_some() {
                    out[3 + row][3 + c] = r[row][c];
                }
            }
        }
        for col in 0..n {
            let v = [linear[0][col], linear[1][col], linear[2][col]];
            let v = mat_vec(g, &r, &v);
            for row in 0..3 {
                out[row][6 + col] = v[row];
            }
            if let Some(a) = angular {
                let w = [a[0][col], a[1][col], a[2][col]];
                let w = mat_vec(g, &r, &w);
                for row in 0..3 {
                    out[3 + row][6 + col] = w[row];
                }
            }
        }
        out
    }

    /// A frame in the world.
    fn frame(&self, g: &mut Graph, f: &FrameSym) -> FrameSym {
        let position = self.point(g, &f.position);
        let rotation = self.rotate_matrix(g, &f.rotation);
        let jacobian = self.jacobian(g, &f.position, &f.jacobian[..3], Some(&f.jacobian[3..]));
        FrameSym {
            position,
            rotation,
            jacobian,
        }
    }

    /// `∂e/∂ν`'s six base entries, from the gradient of `e` in `p_b` and `R_b`.
    fn twist_gradient(&self, g: &mut Graph, vars: &Vars, e: Id) -> [Id; 6] {
        let wrt: Vec<VarId> = (0..3)
            .map(|k| vars.base_translation(k))
            .chain((0..9).map(|i| vars.base_rotation(i / 3, i % 3)))
            .collect();
        let d = gradient(g, e, &wrt);
        let r = self.rotation;
        let mut out = [Graph::ZERO; 6];
        // R_bᵀ ∂e/∂p_b.
        for (k, o) in out.iter_mut().take(3).enumerate() {
            for row in 0..3 {
                let t = g.mul(r[row][k], d[row]);
                *o = g.add(*o, t);
            }
        }
        // A = R_bᵀ ∂e/∂R_b; ∂e/∂ω_b = (A₂₁ − A₁₂, A₀₂ − A₂₀, A₁₀ − A₀₁).
        let mut a = [[Graph::ZERO; 3]; 3];
        for (l, a_row) in a.iter_mut().enumerate() {
            for (k, entry) in a_row.iter_mut().enumerate() {
                for j in 0..3 {
                    let t = g.mul(r[j][l], d[3 + 3 * j + k]);
                    *entry = g.add(*entry, t);
                }
            }
        }
        for (c, (p, m)) in [((2, 1), (1, 2)), ((0, 2), (2, 0)), ((1, 0), (0, 1))]
            .into_iter()
            .enumerate()
        {
            out[3 + c] = g.sub(a[p.0][p.1], a[m.0][m.1]);
        }
        out
    }
}

/// The fixed-base quantities a floating base is built from.
pub struct FixedBase<'a> {
    pub kin: &'a Kinematics,
    pub frames: &'a [FrameSym],
    /// The centre of mass and its Jacobian in base coordinates.
    pub center_of_mass: &'a [Id],
    pub center_of_mass_jacobian: &'a [Vec<Id>],
}

/// Every floating-base quantity of `model` (whose `vars` have the base pose).
pub fn build(g: &mut Graph, vars: &Vars, model: &Model, fixed: &FixedBase) -> FloatingSym {
    let base = Base::new(g, vars);
    let n = vars.coords;
    let frames: Vec<FrameSym> = fixed.frames.iter().map(|f| base.frame(g, f)).collect();

    let potential = potential(g, vars, model, fixed.kin, &base, &frames);
    let mut gravity_torque = base.twist_gradient(g, vars, potential).to_vec();
    gravity_torque.extend(gradient(g, potential, &vars.coord_vars()));

    // No mass: no centre of mass (NaN, as for the fixed base), and no motion of it either.
    let (center_of_mass, center_of_mass_jacobian) =
        match g.as_const(fixed.center_of_mass[0]).filter(|v| v.is_nan()) {
            Some(_) => {
                let nan = fixed.center_of_mass[0];
                (vec![nan; 3], vec![vec![nan; 6 + n]; 3])
            }
            None => {
                let c = [0, 1, 2].map(|k| fixed.center_of_mass[k]);
                let world = base.point(g, &c).to_vec();
                (
                    world,
                    base.jacobian(g, &c, fixed.center_of_mass_jacobian, None),
                )
            }
        };

    let ConstraintRows {
        values: constraints,
        normals: contact_normals,
        jacobian: constraint_jacobian,
    } = constraint_rows(g, vars, model, &frames, 6);

    let mut wrench_torque = vec![Graph::ZERO; 6 + n];
    for (site, &f) in model.wrenches.iter().enumerate() {
        for (col, tau) in wrench_torque.iter_mut().enumerate() {
            for row in 0..6 {
                let w = g.var(vars.wrench(site, row));
                let t = g.mul(frames[f].jacobian[row][col], w);
                *tau = g.add(*tau, t);
            }
        }
    }
    let actuator_torque = (0..6 + n)
        .map(|col| {
            let mut tau = g.add(gravity_torque[col], wrench_torque[col]);
            for (i, row) in constraint_jacobian.iter().enumerate() {
                let l = g.var(vars.multiplier(i));
                let t = g.mul(row[col], l);
                tau = g.add(tau, t);
            }
            tau
        })
        .collect();
    FloatingSym {
        potential,
        gravity_torque,
        frames,
        center_of_mass,
        center_of_mass_jacobian,
        constraints,
        contact_normals,
        constraint_jacobian,
        wrench_torque,
        actuator_torque,
    }
}

/// `V = −Σ mᵢ g⃗ · (p_b + R_b cᵢ) + V_springs` over the world poses (a spring between frames
/// or a constant force reads them; a joint spring only `q`).
fn potential(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    kin: &Kinematics,
    base: &Base,
    frames: &[FrameSym],
) -> Id {
    let weight = weight_energy(g, vars, model, |g, i| base.point(g, &kin.com[i]));
    let poses: Vec<(V3, M3)> = frames.iter().map(|f| (f.position, f.rotation)).collect();
    let springs = spring_energy(g, vars, model, &poses);
    g.add(weight, springs)
}
