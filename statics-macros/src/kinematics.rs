//! Forward kinematics of the validated model as symbolic expressions: world pose of every link
//! and frame, joint axes in world coordinates, centres of mass.
//!
//! Consecutive revolute joints about the same axis (with no rotation between them) are merged
//! into one rotation by the sum of their angles, so a planar arm reads `sin(q1 + q2)` as in a
//! hand derivation instead of a product of rotations. Constant rotation entries within
//! [`SNAP_TOLERANCE`](crate::geometry::SNAP_TOLERANCE) of 0 or ±1 (the rounding noise of `cos(π/2)` written as
//! `1.5707963267948966`) are snapped to exact values.

use crate::geometry::{rpy_matrix, snap};
use crate::model::{Expr, Joint, JointKind, Model};
use crate::sym::{Graph, Id, VarId};

/// A symbolic 3-vector.
pub type V3 = [Id; 3];
/// A symbolic 3×3 matrix, row-major.
pub type M3 = [[Id; 3]; 3];

/// Variable numbering shared by every stage: parameters, then joint coordinates, then
/// multipliers, then wrench components (six per site), then, on a floating base, the base
/// pose (its rotation row by row, then its translation).
#[derive(Clone, Debug)]
pub struct Vars {
    pub params: usize,
    pub coords: usize,
    pub constraints: usize,
    pub wrench_sites: usize,
    /// Whether the base floats (twelve base-pose variables).
    pub base: bool,
}

impl Vars {
    pub fn param(&self, i: usize) -> VarId {
        VarId(i as u32)
    }
    pub fn coord(&self, i: usize) -> VarId {
        VarId((self.params + i) as u32)
    }
    pub fn multiplier(&self, i: usize) -> VarId {
        VarId((self.params + self.coords + i) as u32)
    }
    pub fn wrench(&self, site: usize, component: usize) -> VarId {
        VarId((self.params + self.coords + self.constraints + 6 * site + component) as u32)
    }
    pub fn coord_vars(&self) -> Vec<VarId> {
        (0..self.coords).map(|i| self.coord(i)).collect()
    }
    /// Entry `(i, j)` of the base rotation `R_b` (world ← base).
    pub fn base_rotation(&self, i: usize, j: usize) -> VarId {
        VarId((self.before_base() + 3 * i + j) as u32)
    }
    /// Coordinate `k` of the base origin `p_b` in world coordinates.
    pub fn base_translation(&self, k: usize) -> VarId {
        VarId((self.before_base() + 9 + k) as u32)
    }
    fn before_base(&self) -> usize {
        self.params + self.coords + self.constraints + 6 * self.wrench_sites
    }
    pub fn count(&self) -> usize {
        self.before_base() + if self.base { 12 } else { 0 }
    }
}

/// The world pose of a link: `R = fixed · Rot(axis, angle)`, origin `position`.
#[derive(Clone, Copy, Debug)]
struct Pose {
    fixed: M3,
    pending: Option<([f64; 3], Id)>,
    position: V3,
}

/// Symbolic kinematics of a model.
pub struct Kinematics {
    link_pose: Vec<Pose>,
    /// World rotation and position of each declared frame.
    frame_pose: Vec<(M3, V3)>,
    /// For each link, the joints from the root down to it.
    ancestors: Vec<Vec<usize>>,
    /// World axis of each joint (after its own motion).
    joint_axis: Vec<V3>,
    /// World vector from the parent link's origin to the child link's origin, per joint.
    joint_segment: Vec<V3>,
    /// World vector from its link's origin to each declared frame's origin.
    frame_offset: Vec<V3>,
    /// World centre of mass of each link.
    pub com: Vec<V3>,
}

/// What frame coordinates and surface points stand for while lowering an expression.
pub struct Env<'a> {
    /// World position and rotation of every frame (empty before kinematics exist).
    pub frames: &'a [(V3, M3)],
    /// The contact point of a surface expression.
    pub point: V3,
}

impl Env<'static> {
    /// For expressions that name no frame (masses, offsets, gravity).
    pub const EMPTY: Env<'static> = Env {
        frames: &[],
        point: [Graph::ZERO; 3],
    };
}

/// Symbolic form of a model expression.
pub fn lower(g: &mut Graph, vars: &Vars, e: &Expr, env: &Env) -> Id {
    e.fold(|node, args: Vec<Id>| {
        let x = args.first().copied().unwrap_or(Graph::ZERO);
        let y = args.get(1).copied().unwrap_or(Graph::ZERO);
        match node {
            Expr::Num(v) => g.constant(*v),
            Expr::Param(i) => g.var(vars.param(*i)),
            Expr::Coord(i) => g.var(vars.coord(*i)),
            Expr::FramePos(f, k) => env
                .frames
                .get(*f)
                .map_or(Graph::ZERO, |fr| fr.0[*k as usize]),
            Expr::FrameRot(f, i, j) => env
                .frames
                .get(*f)
                .map_or(Graph::ZERO, |fr| fr.1[*i as usize][*j as usize]),
            Expr::Point(k) => env.point[*k as usize],
            Expr::Neg(_) => g.neg(x),
            Expr::Add(..) => g.add(x, y),
            Expr::Sub(..) => g.sub(x, y),
            Expr::Mul(..) => g.mul(x, y),
            Expr::Div(..) => g.div(x, y),
            Expr::Sin(_) => g.sin(x),
            Expr::Cos(_) => g.cos(x),
            Expr::Sqrt(_) => g.sqrt(x),
            Expr::Powi(_, n) => g.powi(x, *n),
        }
    })
}

fn identity() -> M3 {
    [
        [Graph::ONE, Graph::ZERO, Graph::ZERO],
        [Graph::ZERO, Graph::ONE, Graph::ZERO],
        [Graph::ZERO, Graph::ZERO, Graph::ONE],
    ]
}

fn is_identity(m: &M3) -> bool {
    *m == identity()
}

pub fn mat_vec(g: &mut Graph, m: &M3, v: &V3) -> V3 {
    let mut out = [Graph::ZERO; 3];
    for (i, row) in m.iter().enumerate() {
        let mut acc = Graph::ZERO;
        for k in 0..3 {
            let t = g.mul(row[k], v[k]);
            acc = g.add(acc, t);
        }
        out[i] = acc;
    }
    out
}

fn mat_mat(g: &mut Graph, a: &M3, b: &M3) -> M3 {
    if is_identity(a) {
        return *b;
    }
    if is_identity(b) {
        return *a;
    }
    let mut out = [[Graph::ZERO; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let mut acc = Graph::ZERO;
            for k in 0..3 {
                let t = g.mul(a[i][k], b[k][j]);
                acc = g.add(acc, t);
            }
            out[i][j] = acc;
        }
    }
    out
}

pub fn add3(g: &mut Graph, a: &V3, b: &V3) -> V3 {
    [g.add(a[0], b[0]), g.add(a[1], b[1]), g.add(a[2], b[2])]
}

/// Rotation about a constant unit `axis` by `angle` (Rodrigues' formula, entry by entry, with
/// the constant coefficients folded so an axis-aligned rotation has only `c` and `s` entries).
pub fn axis_rotation(g: &mut Graph, axis: [f64; 3], angle: Id) -> M3 {
    let s = g.sin(angle);
    let c = g.cos(angle);
    let mut out = [[Graph::ZERO; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let delta = if i == j { 1.0 } else { 0.0 };
            let aa = axis[i] * axis[j];
            // −ε_ijk a_k
            let cross = match (i, j) {
                (0, 1) => -axis[2],
                (1, 0) => axis[2],
                (0, 2) => axis[1],
                (2, 0) => -axis[1],
                (1, 2) => -axis[0],
                (2, 1) => axis[0],
                _ => 0.0,
            };
            let k0 = g.constant(snap(aa));
            let k1 = g.constant(snap(delta - aa));
            let k2 = g.constant(snap(cross));
            let t1 = g.mul(k1, c);
            let t2 = g.mul(k2, s);
            let sum = g.add(k0, t1);
            out[i][j] = g.add(sum, t2);
        }
    }
    out
}

/// `Rz(yaw) · Ry(pitch) · Rx(roll)`, numerically (and snapped) when the angles are constants.
pub fn rpy_rotation(g: &mut Graph, vars: &Vars, rpy: &[Expr; 3]) -> M3 {
    if let (Some(r), Some(p), Some(y)) = (
        rpy[0].as_constant(),
        rpy[1].as_constant(),
        rpy[2].as_constant(),
    ) {
        if r == 0.0 && p == 0.0 && y == 0.0 {
            return identity();
        }
        return rpy_matrix([r, p, y]).map(|row| row.map(|v| g.constant(snap(v))));
    }
    let angles = rpy.clone().map(|e| lower(g, vars, &e, &Env::EMPTY));
    let rx = axis_rotation(g, [1.0, 0.0, 0.0], angles[0]);
    let ry = axis_rotation(g, [0.0, 1.0, 0.0], angles[1]);
    let rz = axis_rotation(g, [0.0, 0.0, 1.0], angles[2]);
    let zy = mat_mat(g, &rz, &ry);
    mat_mat(g, &zy, &rx)
}

impl Pose {
    fn rotation(&self, g: &mut Graph) -> M3 {
        match self.pending {
            None => self.fixed,
            Some((axis, angle)) => {
                let r = axis_rotation(g, axis, angle);
                mat_mat(g, &self.fixed, &r)
            }
        }
    }

    /// `R · v` without materialising `R`.
    fn rotate(&self, g: &mut Graph, v: &V3) -> V3 {
        let v = match self.pending {
            None => *v,
            Some((axis, angle)) => {
                let r = axis_rotation(g, axis, angle);
                mat_vec(g, &r, v)
            }
        };
        mat_vec(g, &self.fixed, &v)
    }
}

/// The child link's pose after joint `j` moved by `amount` (its angle or displacement), from
/// the parent's pose, the joint frame's constant rotation `r_o` and origin; and the joint's
/// segment (the world vector from the parent's origin to the child's).
fn child_pose(
    g: &mut Graph,
    j: &Joint,
    parent: &Pose,
    r_o: &M3,
    origin: V3,
    offset: V3,
    amount: Option<Id>,
) -> (Pose, V3) {
    match (j.kind, amount) {
        (JointKind::Revolute, Some(angle)) => {
            let mergeable = is_identity(r_o)
                && match parent.pending {
                    None => true,
                    Some((axis, _)) => axis == j.axis,
                };
            let pose = if mergeable {
                let total = match parent.pending {
                    Some((_, a)) => g.add(a, angle),
                    None => angle,
                };
                Pose {
                    fixed: parent.fixed,
                    pending: Some((j.axis, total)),
                    position: origin,
                }
            } else {
                let rp = parent.rotation(g);
                let fixed = mat_mat(g, &rp, r_o);
                Pose {
                    fixed,
                    pending: Some((j.axis, angle)),
                    position: origin,
                }
            };
            (pose, offset)
        }
        (JointKind::Prismatic, Some(d)) => {
            let (fixed, pending) = if is_identity(r_o) {
                (parent.fixed, parent.pending)
            } else {
                let rp = parent.rotation(g);
                (mat_mat(g, &rp, r_o), None)
            };
            let pose = Pose {
                fixed,
                pending,
                position: origin,
            };
            let axis = j.axis.map(|a| g.constant(a));
            let along = pose.rotate(g, &axis);
            let shift = along.map(|a| g.mul(a, d));
            let segment = add3(g, &offset, &shift);
            let pose = Pose {
                position: add3(g, &origin, &shift),
                ..pose
            };
            (pose, segment)
        }
        _ => {
            let pose = if is_identity(r_o) {
                Pose {
                    position: origin,
                    ..*parent
                }
            } else {
                let rp = parent.rotation(g);
                Pose {
                    fixed: mat_mat(g, &rp, r_o),
                    pending: None,
                    position: origin,
                }
            };
            (pose, offset)
        }
    }
}

impl Kinematics {
    /// Builds the symbolic poses of every link and frame.
    pub fn new(g: &mut Graph, vars: &Vars, model: &Model) -> Kinematics {
        let n_links = model.links.len();
        let root = Pose {
            fixed: identity(),
            pending: None,
            position: [Graph::ZERO; 3],
        };
        let mut kin = Kinematics {
            link_pose: vec![root; n_links],
            frame_pose: Vec::new(),
            ancestors: vec![Vec::new(); n_links],
            joint_axis: vec![[Graph::ZERO; 3]; model.joints.len()],
            joint_segment: vec![[Graph::ZERO; 3]; model.joints.len()],
            frame_offset: Vec::new(),
            com: Vec::new(),
        };
        for (ji, j) in model.joints.iter().enumerate() {
            kin.place_joint(g, vars, ji, j);
        }
        kin.com = model
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let c = l.com.clone().map(|e| lower(g, vars, &e, &Env::EMPTY));
                let off = kin.link_pose[i].rotate(g, &c);
                add3(g, &kin.link_pose[i].position, &off)
            })
            .collect();
        for f in &model.frames {
            let pose = kin.link_pose[f.link];
            let t = f.xyz.clone().map(|e| lower(g, vars, &e, &Env::EMPTY));
            let off = pose.rotate(g, &t);
            kin.frame_offset.push(off);
            let position = add3(g, &pose.position, &off);
            let r_o = rpy_rotation(g, vars, &f.rpy);
            let rl = pose.rotation(g);
            kin.frame_pose.push((mat_mat(g, &rl, &r_o), position));
        }
        kin
    }

    /// The pose of joint `ji`'s child link, the joint's world axis and segment.
    fn place_joint(&mut self, g: &mut Graph, vars: &Vars, ji: usize, j: &Joint) {
        let parent = self.link_pose[j.parent];
        let t = j.xyz.clone().map(|e| lower(g, vars, &e, &Env::EMPTY));
        let r_o = rpy_rotation(g, vars, &j.rpy);
        // When the child's pose needs the parent's rotation as a matrix anyway, the offset
        // reads its columns (a multiple of one column for an offset along one axis);
        // otherwise the pending joint rotation is applied to the offset first.
        let materialized = match (j.kind, j.motion.is_some()) {
            (JointKind::Revolute, true) => {
                !is_identity(&r_o) || parent.pending.is_some_and(|(axis, _)| axis != j.axis)
            }
            _ => !is_identity(&r_o),
        };
        let offset = if materialized {
            let rp = parent.rotation(g);
            mat_vec(g, &rp, &t)
        } else {
            parent.rotate(g, &t)
        };
        let origin = add3(g, &parent.position, &offset);
        let amount = j.motion.as_ref().map(|m| {
            let q = g.var(vars.coord(m.coord));
            let k = g.constant(m.multiplier);
            let b = g.constant(m.offset);
            let kq = g.mul(k, q);
            g.add(kq, b)
        });
        let (child, segment) = child_pose(g, j, &parent, &r_o, origin, offset, amount);
        self.joint_segment[ji] = segment;
        let axis = j.axis.map(|a| g.constant(a));
        match (j.kind, child.pending) {
            (JointKind::Fixed, _) => {}
            // A rotation about the joint's own axis leaves that axis alone: the world axis
            // is the fixed part applied to it, exactly.
            (JointKind::Revolute, Some((pending_axis, _))) if pending_axis == j.axis => {
                self.joint_axis[ji] = mat_vec(g, &child.fixed, &axis);
            }
            _ => self.joint_axis[ji] = child.rotate(g, &axis),
        }
        self.link_pose[j.child] = child;
        let mut chain = self.ancestors[j.parent].clone();
        chain.push(ji);
        self.ancestors[j.child] = chain;
    }

    /// World position of frame `f` (links first, then declared frames).
    pub fn position(&self, f: usize) -> V3 {
        match self.link_pose.get(f) {
            Some(p) => p.position,
            None => self.frame_pose[f - self.link_pose.len()].1,
        }
    }

    /// World rotation of frame `f` (columns are its axes).
    pub fn rotation(&self, g: &mut Graph, f: usize) -> M3 {
        match self.link_pose.get(f) {
            Some(p) => p.rotation(g),
            None => self.frame_pose[f - self.link_pose.len()].0,
        }
    }

    /// The link a frame is attached to.
    pub fn link_of(&self, model: &Model, f: usize) -> usize {
        if f < self.link_pose.len() {
            f
        } else {
            model.frames[f - self.link_pose.len()].link
        }
    }

    /// Joints between the root and link `l`.
    pub fn ancestors(&self, l: usize) -> &[usize] {
        &self.ancestors[l]
    }

    /// World axis of joint `j`.
    pub fn joint_axis(&self, j: usize) -> V3 {
        self.joint_axis[j]
    }

    /// World vector from the origin of joint `j`'s parent link to its child link's origin.
    pub fn joint_segment(&self, j: usize) -> V3 {
        self.joint_segment[j]
    }

    /// World vector from the origin of frame `f`'s link to the frame's origin (zero for a link).
    pub fn frame_offset(&self, f: usize) -> V3 {
        match f.checked_sub(self.link_pose.len()) {
            Some(i) => self.frame_offset[i],
            None => [Graph::ZERO; 3],
        }
    }
}
