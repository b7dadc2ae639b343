//! The tables of the recursive form (`statics_runtime::recursive`): the model's constant
//! kinematics and masses, numerically, with every fixed joint folded into the moving joint
//! before it, in frames placed as Denavit and Hartenberg did.
//!
//! Every moving joint's child link gets a frame of its own (its *table frame*) with `z` along
//! the joint axis and the origin on it, fixed to the link; its model frame, centres of mass and
//! declared frames are re-expressed in it. Where the link carries a next moving joint, the
//! frame's `x` axis is the common normal to that joint's axis and its origin the normal's foot
//! (modified DH): the next joint's step is then a shift along `x` and a turn about it
//! (`Step::Twist`), and the constant turn about `z` joins the joint's offset. Other steps (from
//! the base, a branch's other children, prismatic joints) are general rigid transforms. The
//! frames are found at the reference configuration (every joint at zero). Built only when every
//! number is a constant; the emitter writes the tables as `const` items.

use crate::geometry::{rpy_matrix, snap};
use crate::model::{Expr, JointKind, Model};

/// A rigid transform, numerically: `x ↦ r x + t` (row-major `r`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iso {
    pub r: [[f64; 3]; 3],
    pub t: [f64; 3],
}

impl Iso {
    const IDENTITY: Iso = Iso {
        r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        t: [0.0; 3],
    };

    /// `self · other`.
    fn then(&self, other: &Iso) -> Iso {
        Iso {
            r: mat_mat(&self.r, &other.r),
            t: add(&mat_vec(&self.r, &other.t), &self.t),
        }
    }
}

/// A moving joint of the tables (`recursive::Joint`).
#[derive(Clone, Debug, PartialEq)]
pub struct TableJoint {
    /// The moving joint whose child carries this one (`None`: the base).
    pub parent: Option<usize>,
    pub revolute: bool,
    pub coord: usize,
    pub multiplier: f64,
    pub offset: f64,
    /// The joint frame (axis along `z`) in the parent's table frame.
    pub step: TableStep,
}

/// `recursive::Step`.
#[derive(Clone, Debug, PartialEq)]
pub enum TableStep {
    General(Iso),
    Twist { a: f64, alpha: f64, d: f64 },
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

/// A moving joint at the reference configuration: its world axis line and what it moves.
struct Axis {
    /// The moving joint that carries it (`None`: the base).
    parent: Option<usize>,
    point: [f64; 3],
    direction: [f64; 3],
    model_joint: usize,
}

/// Below this, two axes are parallel (the sine of their angle) or a common normal has no length
/// (metres): the table frames are then chosen otherwise, and the tables stay exact.
const DEGENERATE: f64 = 1e-9;

/// The tables, or `None` when the kinematics read a field.
pub fn tables(model: &Model) -> Option<Tables> {
    if model.variable_kinematics().is_some() {
        return None;
    }
    // World poses of every link at the reference configuration, and each link's anchor: the
    // moving joint whose child it is fixed to (`None`: the base).
    let mut world = vec![Iso::IDENTITY; model.links.len()];
    let mut anchor: Vec<Option<usize>> = vec![None; model.links.len()];
    let mut axes: Vec<Axis> = Vec::new();
    for (index, j) in model.joints.iter().enumerate() {
        let origin = Iso {
            r: rpy_matrix(constants(&j.rpy)).map(|row| row.map(snap)),
            t: constants(&j.xyz),
        };
        let frame = world[j.parent].then(&origin);
        world[j.child] = frame;
        anchor[j.child] = match (&j.motion, j.kind) {
            (Some(_), JointKind::Revolute | JointKind::Prismatic) => {
                let norm = dot(&j.axis, &j.axis).sqrt();
                axes.push(Axis {
                    parent: anchor[j.parent],
                    point: frame.t,
                    direction: mat_vec(&frame.r, &j.axis.map(|a| a / norm)),
                    model_joint: index,
                });
                Some(axes.len() - 1)
            }
            _ => anchor[j.parent],
        };
    }
    let frames = table_frames(&axes);
    let joints: Vec<TableJoint> = axes
        .iter()
        .enumerate()
        .map(|(k, axis)| {
            let j = &model.joints[axis.model_joint];
            let revolute = j.kind == JointKind::Revolute;
            let parent_frame = axis.parent.map_or(Iso::IDENTITY, |p| frames[p]);
            let placement = inverse(&parent_frame).then(&frames[k]);
            let (mut offset, m) = j
                .motion
                .as_ref()
                .map_or((0.0, None), |m| (m.offset, Some(m)));
            let step = match twist(&placement).filter(|_| revolute && axis.parent.is_some()) {
                Some((a, alpha, theta, d)) => {
                    offset += theta;
                    TableStep::Twist { a, alpha, d }
                }
                None => TableStep::General(placement),
            };
            TableJoint {
                parent: axis.parent,
                revolute,
                coord: m.map_or(0, |m| m.coord),
                multiplier: m.map_or(1.0, |m| m.multiplier),
                offset,
                step,
            }
        })
        .collect();
    // A link's model frame in its anchor's table frame.
    let on_anchor = |l: usize| -> (Option<usize>, Iso) {
        let a = anchor[l];
        let f = a.map_or(Iso::IDENTITY, |k| frames[k]);
        (a, inverse(&f).then(&world[l]))
    };
    let chains = (0..model.links.len() + model.frames.len())
        .map(|f| {
            let (anchor, placement) = match f.checked_sub(model.links.len()) {
                None => on_anchor(f),
                Some(i) => {
                    let fr = &model.frames[i];
                    let (a, on) = on_anchor(fr.link);
                    let local = Iso {
                        r: rpy_matrix(constants(&fr.rpy)).map(|row| row.map(snap)),
                        t: constants(&fr.xyz),
                    };
                    (a, on.then(&local))
                }
            };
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
        for (l, link) in model.links.iter().enumerate() {
            // A link fixed to the base does not move: it adds nothing to `g`.
            let (Some(k), on) = on_anchor(l) else {
                continue;
            };
            let m = link.mass.as_constant().unwrap_or(0.0);
            let c = add(&mat_vec(&on.r, &constants(&link.com)), &on.t);
            let b = &mut bodies[k];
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

/// The world pose, at the reference configuration, of every moving joint's table frame: `z`
/// along its axis, and where the link carries a next moving joint (the first one, in model
/// order), `x` along the common normal to that joint's axis with the origin at its foot.
fn table_frames(axes: &[Axis]) -> Vec<Iso> {
    axes.iter()
        .enumerate()
        .map(|(k, axis)| {
            let z = axis.direction;
            let next = axes.iter().find(|c| c.parent == Some(k));
            let (origin, x) = match next.and_then(|c| common_normal(axis, c)) {
                Some(normal) => normal,
                None => {
                    let a = axis_to_z(z);
                    (axis.point, [a[0][0], a[1][0], a[2][0]])
                }
            };
            let y = cross(&z, &x);
            Iso {
                r: std::array::from_fn(|r| [x[r], y[r], z[r]]),
                t: origin,
            }
        })
        .collect()
}

/// The foot on `from`'s axis of the common normal to `to`'s axis, and the unit normal pointing
/// to it (`None` for coincident axes, where any frame is as good).
fn common_normal(from: &Axis, to: &Axis) -> Option<([f64; 3], [f64; 3])> {
    let (z, w) = (from.direction, to.direction);
    let between = sub(&to.point, &from.point);
    let n = cross(&z, &w);
    let sine = dot(&n, &n).sqrt();
    // Skew or intersecting: the foot solves (p + t z − (p' + u w)) ∥ n. For nearly parallel
    // axes that foot runs far out along the axis (t grows as 1/sin), and every lever arm
    // measured from it loses digits: those axes are treated as parallel below (and the step
    // then stays general unless it is exactly a twist).
    let t = dot(&cross(&between, &w), &n) / (sine * sine).max(f64::MIN_POSITIVE);
    let near = t.abs() <= 2.0 * dot(&between, &between).sqrt() + 1e-6;
    let (foot, normal) = if sine > DEGENERATE && near {
        let foot = add(&from.point, &z.map(|c| c * t));
        let other = {
            let u = dot(&cross(&between, &z), &n) / (sine * sine);
            add(&to.point, &w.map(|c| c * u))
        };
        let gap = sub(&other, &foot);
        let length = dot(&gap, &gap).sqrt();
        let normal = if length > DEGENERATE {
            gap.map(|c| c / length)
        } else {
            n.map(|c| c / sine)
        };
        (foot, normal)
    } else {
        // Parallel: the normal through this joint's own point.
        let along = dot(&between, &z);
        let gap = sub(&between, &z.map(|c| c * along));
        let length = dot(&gap, &gap).sqrt();
        if length <= DEGENERATE {
            return None;
        }
        (from.point, gap.map(|c| c / length))
    };
    Some((foot, normal.map(snap)))
}

/// `placement = Tx(a) Rx(α) Rz(θ) Tz(d)` read off a transform, when it has that form (to
/// 1e-12): the joint's step from a parent frame whose `x` is their common normal.
fn twist(placement: &Iso) -> Option<(f64, f64, f64, f64)> {
    let (r, t) = (&placement.r, &placement.t);
    // Rx(α) Rz(θ) = [[cθ, −sθ, 0], [cα sθ, cα cθ, −sα], [sα sθ, sα cθ, cα]].
    let alpha = (-r[1][2]).atan2(r[2][2]);
    let theta = (-r[0][1]).atan2(r[0][0]);
    let d = alpha.cos() * t[2] - alpha.sin() * t[1];
    let a = t[0];
    let rebuilt = Iso {
        r: mat_mat(&rx(alpha), &rz(theta)),
        t: [a, -alpha.sin() * d, alpha.cos() * d],
    };
    let close = (0..3).all(|i| {
        (rebuilt.t[i] - t[i]).abs() <= 1e-12 * (1.0 + t[i].abs())
            && (0..3).all(|k| (rebuilt.r[i][k] - r[i][k]).abs() <= 1e-12)
    });
    close.then_some((a, alpha, theta, d))
}

fn rx(alpha: f64) -> [[f64; 3]; 3] {
    let (s, c) = alpha.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

fn rz(theta: f64) -> [[f64; 3]; 3] {
    let (s, c) = theta.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

/// The inverse of a rigid transform.
fn inverse(iso: &Iso) -> Iso {
    let r = transpose(&iso.r);
    let t = mat_vec(&r, &iso.t).map(|c| -c);
    Iso { r, t }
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

fn mat_mat(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|r| std::array::from_fn(|c| (0..3).map(|k| a[r][k] * b[k][c]).sum()))
}

fn mat_vec(a: &[[f64; 3]; 3], v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|r| dot(&a[r], v))
}

fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|r| std::array::from_fn(|c| a[c][r]))
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] - b[i])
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
