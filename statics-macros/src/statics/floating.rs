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
//! antisymmetric part of `R_bᵀ ∂/∂R_b`). The weight's part of `g` is the exception: it is built
//! by a pass down and a pass up the tree in link axes (`weight_torque`), several times
//! cheaper than that gradient.

use super::energy::{spring_energy, weight_energy};
use super::frames::{cross, dot, FrameSym};
use super::rows::{constraint_rows, ConstraintRows};
use crate::kinematics::{
    axis_rotation, lower, mat_vec, rpy_rotation, Env, Kinematics, Vars, M3, V3,
};
use crate::model::{JointKind, Model};
use crate::sym::{gradient, Graph, Id, Node, VarId};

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
    // The weight's part of g by the recursion of `weight_torque`; the springs' (which read
    // the world poses of frames) as the derivative of their energy.
    let poses: Vec<(V3, M3)> = frames.iter().map(|f| (f.position, f.rotation)).collect();
    let springs = spring_energy(g, vars, model, &poses);
    let mut spring_torque = base.twist_gradient(g, vars, springs).to_vec();
    spring_torque.extend(gradient(g, springs, &vars.coord_vars()));
    let gravity_torque = weight_torque(g, vars, model, &base)
        .into_iter()
        .zip(spring_torque)
        .map(|(w, s)| g.add(w, s))
        .collect::<Vec<_>>();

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

/// The weight's part of `g = ∂V/∂ν` (6 + n rows), by one pass down the tree and one up, in
/// each link's own axes (the recursive Newton–Euler pass at rest) rather than as the gradient
/// of the world potential.
///
/// With `u = −R_bᵀ g⃗` (gravity's opposite in base axes), `u_L` the same in the axes of link
/// `L`, and `h_L = Σ mᵢ xᵢ` the first mass moment of the subtree of `L` about `L`'s origin in
/// `L`'s axes (`M_L` its mass): a revolute joint between parent `P` and child `L`, with joint
/// frame `(t, R_o)` in `P` and `R_L = R_o Rot(a, θ)`, has `∂V/∂θ = (R_oᵀ u_P) · (a × Rot(a, θ)
/// h_L)` and passes `h_P += M_L t + R_L h_L` up; a prismatic one `∂V/∂s = M_L (R_oᵀ u_P) · a`.
/// The base rows are `M u` (force) and `h_b × u` (moment about the base origin), base axes.
///
/// Why not the gradient: the gradient of `−Σ mᵢ g⃗ · (p_b + R_b xᵢ)` reads every link's centre of
/// mass in base axes, whose rotation products it expands again for each of the three
/// directions of `R_bᵀ g⃗` (a fixed base needs only the vertical one); here a revolute joint
/// costs two rotations about its axis (four products each when the axis is a coordinate axis)
/// and one triple product, whatever the direction of gravity. The same values up to rounding.
fn weight_torque(g: &mut Graph, vars: &Vars, model: &Model, base: &Base) -> Vec<Id> {
    // A constant gravity `s ĝ` is split into its largest component's size `s`, carried by
    // the masses (where it folds into their constants), and a direction `ĝ`, so that `u`
    // is read off `R_b` with no multiplication for gravity along a coordinate axis; a symbolic
    // gravity stays whole (`s = 1`).
    let constant = model.gravity.clone().map(|e| e.as_constant());
    let (weight, gravity): (Id, V3) = match constant {
        [Some(x), Some(y), Some(z)] if x != 0.0 || y != 0.0 || z != 0.0 => {
            let s = x.abs().max(y.abs()).max(z.abs());
            (g.constant(s), [x, y, z].map(|v| g.constant(v / s)))
        }
        _ => (
            Graph::ONE,
            model
                .gravity
                .clone()
                .map(|e| lower(g, vars, &e, &Env::EMPTY)),
        ),
    };
    let g_base = mat_t_vec(g, &base.rotation, &gravity);
    let up_base = g_base.map(|x| g.neg(x));

    // Down the tree: each joint's constant frame and motion, and `u` in the joint frame (before
    // its motion) and in the child's axes.
    struct Placed {
        r_o: M3,
        t: V3,
        /// `Rot(a, θ)` of a revolute joint, the displacement of a prismatic one.
        rotation: Option<M3>,
        shift: Option<Id>,
        up: V3,
    }
    let mut up_link = vec![[Graph::ZERO; 3]; model.links.len()];
    up_link[model.root] = up_base;
    let mut placed = Vec::with_capacity(model.joints.len());
    for j in &model.joints {
        let r_o = rpy_rotation(g, vars, &j.rpy);
        let t = j.xyz.clone().map(|e| lower(g, vars, &e, &Env::EMPTY));
        let up = mat_t_vec(g, &r_o, &up_link[j.parent]);
        let amount = j.motion.as_ref().map(|m| {
            let q = g.var(vars.coord(m.coord));
            let k = g.constant(m.multiplier);
            let b = g.constant(m.offset);
            let kq = g.mul(k, q);
            g.add(kq, b)
        });
        let (rotation, shift) = match (j.kind, amount) {
            (JointKind::Revolute, Some(angle)) => (Some(axis_rotation(g, j.axis, angle)), None),
            (JointKind::Prismatic, Some(d)) => (None, Some(d)),
            _ => (None, None),
        };
        up_link[j.child] = match &rotation {
            Some(r) => mat_t_vec(g, r, &up),
            None => up,
        };
        placed.push(Placed {
            r_o,
            t,
            rotation,
            shift,
            up,
        });
    }

    // Up the tree. A link's moment is kept in two parts until its own joint reads it: the
    // terms that do not move (its own `m c` and its children's `M t`, summed into constants
    // for a numeric model) and its children's rotated moments (kept whole: each is shared
    // with the row of the child's joint).
    let mut mass = Vec::with_capacity(model.links.len());
    let mut fixed = Vec::with_capacity(model.links.len());
    for link in &model.links {
        let m = lower(g, vars, &link.mass, &Env::EMPTY);
        let m = g.mul(weight, m);
        let c = link.com.clone().map(|e| lower(g, vars, &e, &Env::EMPTY));
        mass.push(m);
        fixed.push(c.map(|c| g.mul(m, c)));
    }
    let mut moving = vec![[Graph::ZERO; 3]; model.links.len()];
    let moment = |g: &mut Graph, fixed: &V3, moving: &V3| -> V3 {
        [0, 1, 2].map(|k| g.add_grouped(fixed[k], moving[k]))
    };
    let mut torque = vec![Graph::ZERO; 6 + vars.coords];
    for (j, p) in model.joints.iter().zip(&placed).rev() {
        let m = mass[j.child];
        let h = moment(g, &fixed[j.child], &moving[j.child]);
        if m == Graph::ZERO && h == [Graph::ZERO; 3] {
            continue;
        }
        let axis = j.axis.map(|a| g.constant(a));
        // The child's subtree in the joint frame, and the joint's row.
        let (h, row) = match (&p.rotation, p.shift) {
            (Some(r), _) => {
                let h = mat_vec(g, r, &h);
                let lever = cross(g, &axis, &h);
                (h, dot(g, &p.up, &lever))
            }
            (None, Some(d)) => {
                let along = axis.map(|a| g.mul(a, d));
                let shift = along.map(|x| g.mul(m, x));
                let h = [0, 1, 2].map(|k| g.add_grouped(h[k], shift[k]));
                let up_axis = dot(g, &p.up, &axis);
                (h, g.mul(m, up_axis))
            }
            (None, None) => (h, Graph::ZERO),
        };
        if let Some(motion) = &j.motion {
            let k = g.constant(motion.multiplier);
            let row = g.mul(k, row);
            let col = 6 + motion.coord;
            torque[col] = g.add_grouped(torque[col], row);
        }
        // Into the parent's axes.
        let h = mat_vec(g, &p.r_o, &h);
        let parent = j.parent;
        for k in 0..3 {
            let mt = g.mul(m, p.t[k]);
            // A component the rotation passed through unchanged still carries the child's
            // constant part: it joins the parent's constants.
            let (c, rest) = split_constant(g, h[k]);
            let mtc = g.add(mt, c);
            fixed[parent][k] = g.add(fixed[parent][k], mtc);
            moving[parent][k] = g.add_grouped(moving[parent][k], rest);
        }
        mass[parent] = g.add(mass[parent], m);
    }
    let h = moment(g, &fixed[model.root], &moving[model.root]);
    let m = mass[model.root];
    for k in 0..3 {
        torque[k] = g.mul(m, up_base[k]);
    }
    let moment_row = cross(g, &h, &up_base);
    torque[3..6].copy_from_slice(&moment_row);
    torque
}

/// `x` as a constant and the rest, when it is a sum with a constant term (`(0, x)` otherwise).
fn split_constant(g: &Graph, x: Id) -> (Id, Id) {
    if let Node::Add(a, b) = g.node(x) {
        if g.as_const(a).is_some() {
            return (a, b);
        }
        if g.as_const(b).is_some() {
            return (b, a);
        }
    }
    match g.as_const(x) {
        Some(_) => (x, Graph::ZERO),
        None => (Graph::ZERO, x),
    }
}

/// `Mᵀ v`.
fn mat_t_vec(g: &mut Graph, m: &M3, v: &V3) -> V3 {
    let t = [0, 1, 2].map(|r| [0, 1, 2].map(|c| m[c][r]));
    mat_vec(g, &t, v)
}
