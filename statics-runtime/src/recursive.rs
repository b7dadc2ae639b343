//! The recursive form of generated code: loops over tables of constants that the derive writes
//! when a straight-line function would be too large (`form = recursive`, or chosen by size).
//!
//! Straight-line code is fastest while it fits the instruction cache: on the Panda it is
//! 8.6× faster than a general recursive library. A dense 48-joint chain's `gravity_torque` is
//! 76 KB of machine code, and half of it loads the random constants; there a loop that reads
//! the same constants from a table runs from a few hundred bytes of code. The derive folds
//! fixed joints, and turns every moving joint's frame so that its axis is `z`, at compile time,
//! so each step of the loop is one constant rotation product and one rotation about `z`.
//!
//! The conventions are the straight-line code's (see the crate docs): world axes, `g = ∂V/∂q`
//! with `V = −Σ mᵢ g⃗·cᵢ`, Jacobian rows `[linear; angular]` at the frame's origin, and a joint's
//! angle `multiplier · q[coord] + offset` (a mimic joint shares its leader's coordinate). The
//! tables are `const` items of `f64`; each entry passes through [`num`] once per call, so any
//! [`Real`] scalar works (dual numbers keep their exact derivatives). The functions have no
//! panicking branch: every index into a table is read with `get`.
//!
//! The functions here are called by generated code; their tables are the derive's to write. A
//! hand-made table works too, as long as every joint's parent comes before it:
//!
//! ```
//! use statics_runtime::nalgebra::SVector;
//! use statics_runtime::recursive::{gravity_torque, Body, Joint, Tree, BASE};
//!
//! // A pendulum: one revolute joint about y (turned to z by the joint's rotation), 2 kg at
//! // 0.5 m below the joint, gravity −9.81 z.
//! const PENDULUM: Tree<1> = Tree {
//!     joints: [Joint {
//!         parent: BASE,
//!         revolute: true,
//!         coord: 0,
//!         multiplier: 1.0,
//!         offset: 0.0,
//!         // Columns of the joint frame in the parent's axes: x, then y = −z of the parent…
//!         rotation: [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]],
//!         translation: [0.0, 0.0, 0.0],
//!     }],
//!     // …so the centre of mass, at −0.5 along the parent's z, is at +0.5 along the joint's y.
//!     bodies: [Body { mass_moment: [0.0, 1.0, 0.0], subtree_mass: 2.0 }],
//!     gravity: [0.0, 0.0, -9.81],
//! };
//! let g = gravity_torque(&PENDULUM, &SVector::<f64, 1>::new(0.3));
//! // V = −m g l cos θ: ∂V/∂θ = m g l sin θ.
//! assert!((g[0] - 2.0 * 9.81 * 0.5 * 0.3f64.sin()).abs() < 1e-12);
//! ```
//!
//! [`num`]: crate::math::num

use crate::math::{kernel, num, Real};
use nalgebra::{ArrayStorage, Matrix3, SMatrix, SVector, Vector3};

/// The `parent` of a joint whose parent link is the base.
pub const BASE: usize = usize::MAX;

/// A moving joint: where its frame sits on its parent's frame, and how it moves.
///
/// The joint's frame has the joint axis as its `z` axis; its child link's frame is the joint
/// frame turned by the angle about `z` (revolute) or moved by it along `z` (prismatic).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// The joint whose child link is this joint's parent link ([`BASE`] for the base); it comes
    /// earlier in the table.
    pub parent: usize,
    /// `true`: a rotation about `z`; `false`: a translation along `z`.
    pub revolute: bool,
    /// Index of its coordinate in `q`.
    pub coord: usize,
    /// The angle is `multiplier · q[coord] + offset` (radians or metres).
    pub multiplier: f64,
    /// See `multiplier`.
    pub offset: f64,
    /// The joint frame's axes in the parent's frame: row `r` holds entries `(r, 0..3)` of the
    /// rotation parent ← joint.
    pub rotation: [[f64; 3]; 3],
    /// The joint frame's origin in the parent's frame.
    pub translation: [f64; 3],
}

/// The mass a moving joint carries in its own child link (with every link fixed to it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// `Σ m c`: its mass times its centre of mass, in the child link's frame (kg·m).
    pub mass_moment: [f64; 3],
    /// The mass of the child link and of everything beyond it (kg).
    pub subtree_mass: f64,
}

/// A kinematic tree with masses: what `gravity_torque` reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tree<const J: usize> {
    /// The moving joints, every parent before its children.
    pub joints: [Joint; J],
    /// The mass each joint moves in its child link (`bodies[i]` belongs to `joints[i]`).
    pub bodies: [Body; J],
    /// g⃗ in world axes (m/s²).
    pub gravity: [f64; 3],
}

/// The moving joints from the base to a frame, and the frame's place on the last joint's child
/// link (or on the base, when no joint moves it): what the frame functions read. Made by
/// [`Chain::new`], a `const fn`, so generated code's `const` tables carry what it works out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chain<const K: usize> {
    /// The moving joints from the base outwards; each one's parent is the one before it
    /// (`parent` is not read).
    pub joints: [Joint; K],
    /// The frame's axes in the last link's frame (row-major rotation link ← frame).
    pub frame_rotation: [[f64; 3]; 3],
    /// The frame's origin in the last link's frame.
    pub frame_translation: [f64; 3],
    /// [`in_order`] of the joints, worked out once by [`Chain::new`] (at compile time for a
    /// `const` table) instead of on every [`frame_jacobian`] call.
    in_order: Option<usize>,
}

impl<const K: usize> Chain<K> {
    /// The chain of `joints` (from the base outwards) to a frame at `frame_rotation`,
    /// `frame_translation` on the last joint's child link.
    pub const fn new(
        joints: [Joint; K],
        frame_rotation: [[f64; 3]; 3],
        frame_translation: [f64; 3],
    ) -> Self {
        Chain {
            in_order: in_order(&joints),
            joints,
            frame_rotation,
            frame_translation,
        }
    }
}

/// What a joint does at the current `q`: the child link's axes in the parent's,
/// `K Rz(θ)` (revolute) or `K` (prismatic), and its displacement along the joint axis.
///
/// Formed for every joint first, from the constants and `sin_cos` alone, so the passes along
/// the tree multiply by one matrix per joint: their chains of dependent products are half as
/// long as turning the axes after the constant rotation.
#[derive(Clone, Copy)]
struct Motion<T> {
    rotation: Matrix3<T>,
    displacement: T,
}

/// Every joint's angle (or displacement) and its sine and cosine, from the SIMD kernel on
/// every build ([`kernel::sin_cos_array`]): measured on the SSE2 baseline with random angles
/// (tables of the random chains, `docs/performance.md` §3), libm's `sincos` costs 7–14 ns an
/// angle (more when a call has many: its data-dependent branches mispredict), the kernel ~7 ns;
/// the last link's Jacobian is 5–7% faster with it at 8–16 joints, 15–25% at 31–48. The derive
/// then takes every other function of the robot's trigonometry from the kernel too, so that
/// all of them agree bit for bit.
fn angles<T: Real, const N: usize, const J: usize>(
    joints: &[Joint; J],
    q: &SVector<T, N>,
) -> [(T, T, T); J] {
    let angle: [T; J] = core::array::from_fn(|i| {
        let j = &joints[i];
        let x = q.as_slice().get(j.coord).copied().unwrap_or_else(T::zero);
        x * num(j.multiplier) + num(j.offset)
    });
    let (s, c) = kernel::sin_cos_array(angle);
    core::array::from_fn(|i| (angle[i], s[i], c[i]))
}

impl<T: Real> Motion<T> {
    /// The joint's motion at `(angle, sin, cos)`.
    #[inline(always)]
    fn of(j: &Joint, (angle, s, c): (T, T, T)) -> Motion<T> {
        let k = matrix::<T>(&j.rotation);
        if j.revolute {
            let (x, y) = (k.column(0), k.column(1));
            Motion {
                rotation: Matrix3::from_columns(&[
                    x * c + y * s,
                    y * c - x * s,
                    k.column(2).into_owned(),
                ]),
                displacement: T::zero(),
            }
        } else {
            Motion {
                rotation: k,
                displacement: angle,
            }
        }
    }
}

/// A link's world pose: rotation (columns are its axes) and origin.
#[derive(Clone, Copy)]
struct Pose<T> {
    rotation: Matrix3<T>,
    origin: Vector3<T>,
}

impl<T: Real> Pose<T> {
    fn base() -> Self {
        Pose {
            rotation: Matrix3::identity(),
            origin: Vector3::zeros(),
        }
    }

    /// The child link's pose, and the joint's world axis and origin.
    #[inline(always)]
    fn child(&self, j: &Joint, m: &Motion<T>) -> (Pose<T>, Vector3<T>, Vector3<T>) {
        let joint_origin = self.origin + self.rotation * vector::<T>(&j.translation);
        let rotation = self.rotation * m.rotation;
        let axis = rotation.column(2).into_owned();
        let origin = if j.revolute {
            joint_origin
        } else {
            joint_origin + axis * m.displacement
        };
        (Pose { rotation, origin }, axis, joint_origin)
    }
}

#[inline(always)]
fn matrix<T: Real>(m: &[[f64; 3]; 3]) -> Matrix3<T> {
    Matrix3::from_fn(|r, c| num(m[r][c]))
}

#[inline(always)]
fn vector<T: Real>(v: &[f64; 3]) -> Vector3<T> {
    Vector3::new(num(v[0]), num(v[1]), num(v[2]))
}

/// `g(q) = ∂V/∂q` of the tree, in each link's own axes (no world rotation is ever formed):
/// one pass out carries gravity into every link's frame, `γ_child = Rz(θ)ᵀ Kᵀ γ_parent`; one
/// pass in gathers every subtree's mass moment about its link's origin, `S`, into its parent's,
/// `S_parent += K (Rz(θ) S) + M t`. A revolute joint's row is `e_z · (γ × S) = γₓ S_y − γ_y Sₓ`
/// (the world `a · (g⃗ × (S − M o))`), a prismatic one's `−M γ_z`, times its multiplier.
pub fn gravity_torque<T: Real, const N: usize, const J: usize>(
    tree: &Tree<J>,
    q: &SVector<T, N>,
) -> SVector<T, N> {
    let angles = angles(&tree.joints, q);
    let base: Vector3<T> = vector(&tree.gravity);
    let mut gravity = [base; J];
    let mut motion = [Motion {
        rotation: Matrix3::identity(),
        displacement: T::zero(),
    }; J];
    for (i, j) in tree.joints.iter().enumerate() {
        let parent = gravity.get(j.parent).copied().unwrap_or(base);
        motion[i] = Motion::of(j, angles[i]);
        gravity[i] = motion[i].rotation.tr_mul(&parent);
    }
    let mut moments: [Vector3<T>; J] =
        core::array::from_fn(|i| vector(&tree.bodies[i].mass_moment));
    let mut g = SVector::<T, N>::zeros();
    for (i, j) in tree.joints.iter().enumerate().rev() {
        let (moment, gamma, m) = (moments[i], gravity[i], &motion[i]);
        let mass: T = num(tree.bodies[i].subtree_mass);
        let (row, about_joint) = if j.revolute {
            (gamma.x * moment.y - gamma.y * moment.x, moment)
        } else {
            let shifted = Vector3::new(moment.x, moment.y, moment.z + mass * m.displacement);
            (-(gamma.z * mass), shifted)
        };
        if let Some(out) = g.as_mut_slice().get_mut(j.coord) {
            *out += row * num(j.multiplier);
        }
        if let Some(up) = moments.get_mut(j.parent) {
            *up += m.rotation * about_joint + vector::<T>(&j.translation) * mass;
        }
    }
    g
}

/// The frame's world pose: rotation and origin.
pub fn frame_pose<T: Real, const N: usize, const K: usize>(
    chain: &Chain<K>,
    q: &SVector<T, N>,
) -> (Matrix3<T>, Vector3<T>) {
    let angles = angles(&chain.joints, q);
    let mut link = Pose::base();
    for (j, &a) in chain.joints.iter().zip(&angles) {
        link = link.child(j, &Motion::of(j, a)).0;
    }
    (
        link.rotation * matrix::<T>(&chain.frame_rotation),
        link.origin + link.rotation * vector::<T>(&chain.frame_translation),
    )
}

/// The frame's 6 × N geometric Jacobian in world axes, rows `[linear; angular]` at its
/// origin: a revolute joint adds `[zᵢ × (p − oᵢ); zᵢ]`, a prismatic one `[zᵢ; 0]`, times its
/// multiplier, to its coordinate's column.
///
/// A chain whose joints have consecutive coordinates and no multiplier (a serial arm's) takes
/// a shorter path: each joint's axis and origin go straight into its own column, which the
/// second pass turns into the column in place (no array of axes, no sums; 5–8% faster on the
/// random chains of 15–48 joints).
pub fn frame_jacobian<T: Real, const N: usize, const K: usize>(
    chain: &Chain<K>,
    q: &SVector<T, N>,
) -> SMatrix<T, 6, N> {
    let angles = angles(&chain.joints, q);
    // In order, and the columns within the N of `q`.
    match chain
        .in_order
        .filter(|first| first.checked_add(K).is_some_and(|end| end <= N))
    {
        Some(first) => jacobian_in_order(chain, &angles, first),
        None => jacobian_any(chain, &angles),
    }
}

/// [`frame_jacobian`] of a chain whose joint `i` has its own column `first + i`, multiplier 1.
#[inline(always)]
fn jacobian_in_order<T: Real, const N: usize, const K: usize>(
    chain: &Chain<K>,
    angles: &[(T, T, T); K],
    first: usize,
) -> SMatrix<T, 6, N> {
    let mut columns = [[T::zero(); 6]; N];
    {
        // Each joint has a column of its own, in order: the first pass writes its origin and
        // axis into that column, the second turns them into the column, with neither an
        // array of axes nor a sum into the columns.
        let mut link = Link::base();
        for ((j, &a), col) in chain
            .joints
            .iter()
            .zip(angles)
            .zip(columns.iter_mut().skip(first))
        {
            let (child, z, o) = link.child(j, a);
            link = child;
            *col = [o[0], o[1], o[2], z[0], z[1], z[2]];
        }
        let origin = add(link.origin, turn(&link.axes, &chain.frame_translation));
        for (j, col) in chain.joints.iter().zip(columns.iter_mut().skip(first)) {
            let (o, z) = ([col[0], col[1], col[2]], [col[3], col[4], col[5]]);
            *col = if j.revolute {
                let l = cross(z, sub(origin, o));
                [l[0], l[1], l[2], z[0], z[1], z[2]]
            } else {
                [z[0], z[1], z[2], T::zero(), T::zero(), T::zero()]
            };
        }
    }
    SMatrix::from_array_storage(ArrayStorage(columns))
}

/// [`frame_jacobian`] of any chain: every column summed into its coordinate's, times the
/// joint's multiplier.
#[inline(always)]
fn jacobian_any<T: Real, const N: usize, const K: usize>(
    chain: &Chain<K>,
    angles: &[(T, T, T); K],
) -> SMatrix<T, 6, N> {
    let mut link = Pose::base();
    let mut axes = [(Vector3::zeros(), Vector3::zeros()); K];
    for ((j, &a), axis) in chain.joints.iter().zip(angles).zip(&mut axes) {
        let (child, z, o) = link.child(j, &Motion::of(j, a));
        link = child;
        *axis = (z, o);
    }
    let origin = link.origin + link.rotation * vector::<T>(&chain.frame_translation);
    let mut columns = [[T::zero(); 6]; N];
    for (j, &(z, o)) in chain.joints.iter().zip(&axes) {
        let (linear, angular) = if j.revolute {
            (z.cross(&(origin - o)), z)
        } else {
            (z, Vector3::zeros())
        };
        // Most joints have no multiplier: six products saved (a branch taken the same way
        // by every joint of most robots).
        let (linear, angular) = if j.multiplier == 1.0 {
            (linear, angular)
        } else {
            let m: T = num(j.multiplier);
            (linear * m, angular * m)
        };
        if let Some(col) = columns.get_mut(j.coord) {
            for (entry, v) in col.iter_mut().zip(linear.iter().chain(angular.iter())) {
                *entry += *v;
            }
        }
    }
    SMatrix::from_array_storage(ArrayStorage(columns))
}

/// When the joints have consecutive coordinates `first, first + 1, …`, all with multiplier 1
/// (a serial arm's chains), `first` (0 for an empty chain): each joint's column is then its
/// own, in order. `None` otherwise (a mimic joint, a chain that skips a coordinate,
/// coordinates out of order). The derive's operation counts follow the same rule
/// (`statics-macros/src/emit/recursive.rs`, `in_order`).
const fn in_order<const K: usize>(joints: &[Joint; K]) -> Option<usize> {
    let Some(first) = joints.first() else {
        return Some(0);
    };
    let first = first.coord;
    let mut i = 0;
    while i < K {
        let j = &joints[i];
        match first.checked_add(i) {
            Some(k) if j.coord == k && j.multiplier == 1.0 => i += 1,
            _ => return None,
        }
    }
    Some(first)
}

/// A vector as three scalars (what the Jacobian's fast path works in).
type V3<T> = [T; 3];

/// A link's world pose as three axis columns and an origin: [`Pose`] for the Jacobian's fast
/// path, whose step is `(R K) Rz(θ)` (the axes turned after the constant rotation, no
/// [`Motion`]). Written with [`Pose`] and [`Motion`], the same path measured up to 15% slower
/// (32 joints: 1 000 against 860 ns per Jacobian on the SSE2 baseline).
#[derive(Clone, Copy)]
struct Link<T> {
    axes: [V3<T>; 3],
    origin: V3<T>,
}

impl<T: Real> Link<T> {
    fn base() -> Self {
        let (o, l) = (T::zero(), T::one());
        Link {
            axes: [[l, o, o], [o, l, o], [o, o, l]],
            origin: [o, o, o],
        }
    }

    /// The child link's pose, and the joint's world axis and origin.
    #[inline(always)]
    fn child(&self, j: &Joint, (angle, s, c): (T, T, T)) -> (Link<T>, V3<T>, V3<T>) {
        let k = &j.rotation;
        let joint_origin = add(self.origin, turn(&self.axes, &j.translation));
        // R K, column by column: column c of K is (k[0][c], k[1][c], k[2][c]).
        // (not `[0, 1, 2].map(..)`: measured slower, as `array::from_fn` is.)
        let x = turn(&self.axes, &[k[0][0], k[1][0], k[2][0]]);
        let y = turn(&self.axes, &[k[0][1], k[1][1], k[2][1]]);
        let z = turn(&self.axes, &[k[0][2], k[1][2], k[2][2]]);
        if j.revolute {
            let link = Link {
                axes: [axpy(scale(x, c), s, y), axpy(scale(y, c), -s, x), z],
                origin: joint_origin,
            };
            (link, z, joint_origin)
        } else {
            let link = Link {
                axes: [x, y, z],
                origin: axpy(joint_origin, angle, z),
            };
            (link, z, joint_origin)
        }
    }
}

/// `R v` for a constant `v` and `R` given by its columns.
#[inline(always)]
fn turn<T: Real>(r: &[V3<T>; 3], v: &[f64; 3]) -> V3<T> {
    axpy(
        axpy(scale(r[0], num(v[0])), num(v[1]), r[1]),
        num(v[2]),
        r[2],
    )
}

/// `a + k b`.
#[inline(always)]
fn axpy<T: Real>(a: V3<T>, k: T, b: V3<T>) -> V3<T> {
    [a[0] + b[0] * k, a[1] + b[1] * k, a[2] + b[2] * k]
}

#[inline(always)]
fn scale<T: Real>(b: V3<T>, k: T) -> V3<T> {
    [b[0] * k, b[1] * k, b[2] * k]
}

#[inline(always)]
fn add<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline(always)]
fn sub<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline(always)]
fn cross<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
