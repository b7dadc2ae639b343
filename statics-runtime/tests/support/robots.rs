//! The test robots, implementing `ConstrainedStatics` by hand.

use super::chain;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use statics_runtime::{ConstrainedStatics, FrameId, JointLimits, Wrench};

/// Standard gravity used by every test robot.
pub const G: f64 = 9.81;

/// Pendulum on a rail: one revolute joint, point mass `m` at distance `l`, its tip held on the
/// vertical rail `x = x0`: `V = m g l sin q`, `φ = l cos q − x0`.
pub struct RailPendulum {
    /// Mass, kg.
    pub m: f64,
    /// Length, m.
    pub l: f64,
    /// Rail position, m.
    pub x0: f64,
}

impl ConstrainedStatics<1, 1, 0> for RailPendulum {
    const JOINT_NAMES: [&'static str; 1] = ["q"];
    const JOINT_LIMITS: [JointLimits; 1] = [JointLimits::UNBOUNDED; 1];
    const FRAME_NAMES: &'static [&'static str] = &["link", "tip"];
    const CONSTRAINT_NAMES: [&'static str; 1] = ["rail"];
    const UNILATERAL: [bool; 1] = [false];
    const WRENCH_FRAMES: [&'static str; 0] = [];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        Self::FRAME_NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| FrameId::__new(i as u16))
    }
    fn potential(&self, q: &SVector<f64, 1>) -> f64 {
        self.m * G * self.l * q[0].sin()
    }
    fn gravity_torque(&self, q: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(self.m * G * self.l * q[0].cos())
    }
    fn gravity_stiffness(&self, q: &SVector<f64, 1>) -> SMatrix<f64, 1, 1> {
        SMatrix::<f64, 1, 1>::new(-self.m * G * self.l * q[0].sin())
    }
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, 1>) -> Vector3<f64> {
        chain::frame(q, &[self.l], 0, self.d(f)).0
    }
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, 1>) -> Matrix3<f64> {
        chain::frame(q, &[self.l], 0, self.d(f)).1
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, 1>) -> SMatrix<f64, 6, 1> {
        chain::frame(q, &[self.l], 0, self.d(f)).2
    }
    fn constraints(&self, q: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(self.l * q[0].cos() - self.x0)
    }
    fn constraint_jacobian(&self, q: &SVector<f64, 1>) -> SMatrix<f64, 1, 1> {
        SMatrix::<f64, 1, 1>::new(-self.l * q[0].sin())
    }
    fn contact_normals(&self, _q: &SVector<f64, 1>) -> SMatrix<f64, 3, 1> {
        SMatrix::zeros()
    }

    fn constraint_curvature(
        &self,
        q: &SVector<f64, 1>,
        lambda: &SVector<f64, 1>,
    ) -> SMatrix<f64, 1, 1> {
        SMatrix::<f64, 1, 1>::new(-lambda[0] * self.l * q[0].cos())
    }
    fn wrench_torque(&self, _q: &SVector<f64, 1>, _w: &[Wrench; 0]) -> SVector<f64, 1> {
        SVector::<f64, 1>::zeros()
    }
    fn wrench_stiffness(&self, _q: &SVector<f64, 1>, _w: &[Wrench; 0]) -> SMatrix<f64, 1, 1> {
        SMatrix::<f64, 1, 1>::zeros()
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 1>,
        _w: &[Wrench; 0],
        lambda: &SVector<f64, 1>,
    ) -> SVector<f64, 1> {
        self.gravity_torque(q) + self.constraint_jacobian(q).transpose() * lambda
    }
}

impl RailPendulum {
    fn d(&self, f: FrameId<Self>) -> f64 {
        if f.index() == 0 {
            0.0
        } else {
            self.l
        }
    }
}

/// A plane `n · p_ee = c` in the xy-plane touched by the 2R arm's end effector.
#[derive(Clone, Copy, Debug)]
pub struct Plane {
    /// Normal `(nx, ny)`.
    pub normal: [f64; 2],
    /// Offset `c`.
    pub offset: f64,
}

impl Plane {
    /// The wall `x = x0`.
    pub fn wall(x0: f64) -> Self {
        Plane {
            normal: [1.0, 0.0],
            offset: x0,
        }
    }
}

/// Planar 2R arm: l1 = 1.0, l2 = 0.7, m1 = 2, m2 = 1, g = 9.81 along −y, centres of mass at
/// mid-link, frames `link1`, `link2`, `ee` (the tip), one wrench site at `ee`, and `K` contact
/// planes for the end effector: `φᵢ = nᵢ · p_ee − cᵢ`, all unilateral.
pub struct Arm2R<const K: usize> {
    /// The contact planes.
    pub planes: [Plane; K],
}

/// Link lengths of [`Arm2R`].
pub const ARM_L: [f64; 2] = [1.0, 0.7];
/// Link masses of [`Arm2R`].
pub const ARM_M: [f64; 2] = [2.0, 1.0];

impl<const K: usize> Arm2R<K> {
    fn site(f: FrameId<Self>) -> (usize, f64) {
        match f.index() {
            0 => (0, 0.0),
            1 => (1, 0.0),
            _ => (1, ARM_L[1]),
        }
    }
    fn tip(q: &SVector<f64, 2>) -> chain::Point<2> {
        chain::point(q, &ARM_L, 1, ARM_L[1])
    }
}

impl<const K: usize> ConstrainedStatics<2, K, 1> for Arm2R<K> {
    const JOINT_NAMES: [&'static str; 2] = ["shoulder", "elbow"];
    const JOINT_LIMITS: [JointLimits; 2] = [JointLimits::UNBOUNDED; 2];
    const FRAME_NAMES: &'static [&'static str] = &["link1", "link2", "ee"];
    const CONSTRAINT_NAMES: [&'static str; K] = ["plane"; K];
    const UNILATERAL: [bool; K] = [true; K];
    const WRENCH_FRAMES: [&'static str; 1] = ["ee"];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        Self::FRAME_NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| FrameId::__new(i as u16))
    }
    fn potential(&self, q: &SVector<f64, 2>) -> f64 {
        chain::gravity(q, &ARM_L, &ARM_M, G).0
    }
    fn gravity_torque(&self, q: &SVector<f64, 2>) -> SVector<f64, 2> {
        chain::gravity(q, &ARM_L, &ARM_M, G).1
    }
    fn gravity_stiffness(&self, q: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        chain::gravity(q, &ARM_L, &ARM_M, G).2
    }
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, 2>) -> Vector3<f64> {
        let (k, d) = Self::site(f);
        chain::frame(q, &ARM_L, k, d).0
    }
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, 2>) -> Matrix3<f64> {
        let (k, d) = Self::site(f);
        chain::frame(q, &ARM_L, k, d).1
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, 2>) -> SMatrix<f64, 6, 2> {
        let (k, d) = Self::site(f);
        chain::frame(q, &ARM_L, k, d).2
    }
    fn constraints(&self, q: &SVector<f64, 2>) -> SVector<f64, K> {
        let p = Self::tip(q);
        SVector::<f64, K>::from_fn(|i, _| {
            let n = self.planes[i].normal;
            n[0] * p.pos[0] + n[1] * p.pos[1] - self.planes[i].offset
        })
    }
    fn constraint_jacobian(&self, q: &SVector<f64, 2>) -> SMatrix<f64, K, 2> {
        let p = Self::tip(q);
        SMatrix::<f64, K, 2>::from_fn(|i, j| {
            let n = self.planes[i].normal;
            n[0] * p.jac[j][0] + n[1] * p.jac[j][1]
        })
    }
    fn contact_normals(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 3, K> {
        SMatrix::zeros()
    }

    fn constraint_curvature(
        &self,
        q: &SVector<f64, 2>,
        lambda: &SVector<f64, K>,
    ) -> SMatrix<f64, 2, 2> {
        let p = Self::tip(q);
        let mut n = [0.0; 2];
        for i in 0..K {
            n[0] += lambda[i] * self.planes[i].normal[0];
            n[1] += lambda[i] * self.planes[i].normal[1];
        }
        SMatrix::<f64, 2, 2>::from_fn(|a, b| n[0] * p.hess[a][b][0] + n[1] * p.hess[a][b][1])
    }
    fn wrench_torque(&self, q: &SVector<f64, 2>, w: &[Wrench; 1]) -> SVector<f64, 2> {
        let p = Self::tip(q);
        let (f, m) = (w[0].force, w[0].moment);
        SVector::<f64, 2>::from_fn(|j, _| f.x * p.jac[j][0] + f.y * p.jac[j][1] + m.z)
    }
    fn wrench_stiffness(&self, q: &SVector<f64, 2>, w: &[Wrench; 1]) -> SMatrix<f64, 2, 2> {
        let p = Self::tip(q);
        let f = w[0].force;
        SMatrix::<f64, 2, 2>::from_fn(|a, b| f.x * p.hess[a][b][0] + f.y * p.hess[a][b][1])
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 2>,
        w: &[Wrench; 1],
        lambda: &SVector<f64, K>,
    ) -> SVector<f64, 2> {
        self.gravity_torque(q)
            + self.wrench_torque(q, w)
            + self.constraint_jacobian(q).transpose() * lambda
    }
}

/// Four-bar linkage as a closed 3R chain: crank (joint 0, driven), coupler, rocker, whose tip is
/// pinned to the ground pivot `(d, 0)`: `φ = p_tip − (d, 0)` (2 rows). Links are uniform bars
/// (centres of mass at mid-link) under g along −y; one wrench site at the coupler's midpoint.
pub struct FourBar {
    /// Crank, coupler, rocker lengths.
    pub lengths: [f64; 3],
    /// Link masses.
    pub masses: [f64; 3],
    /// Ground pivot distance.
    pub ground: f64,
}

impl FourBar {
    /// A Grashof crank-rocker: crank 0.3, coupler 1.0, rocker 0.8, ground 1.0.
    pub fn crank_rocker() -> Self {
        FourBar {
            lengths: [0.3, 1.0, 0.8],
            masses: [0.5, 1.5, 1.2],
            ground: 1.0,
        }
    }
    fn site(&self, f: FrameId<Self>) -> (usize, f64) {
        match f.index() {
            i @ 0..=2 => (i, 0.0),
            3 => (1, 0.5 * self.lengths[1]),
            _ => (2, self.lengths[2]),
        }
    }
    fn tip(&self, q: &SVector<f64, 3>) -> chain::Point<3> {
        chain::point(q, &self.lengths, 2, self.lengths[2])
    }
    fn mid(&self, q: &SVector<f64, 3>) -> chain::Point<3> {
        chain::point(q, &self.lengths, 1, 0.5 * self.lengths[1])
    }
}

impl ConstrainedStatics<3, 2, 1> for FourBar {
    const JOINT_NAMES: [&'static str; 3] = ["crank", "coupler", "rocker"];
    const JOINT_LIMITS: [JointLimits; 3] = [JointLimits::UNBOUNDED; 3];
    const FRAME_NAMES: &'static [&'static str] = &["crank", "coupler", "rocker", "mid", "tip"];
    const CONSTRAINT_NAMES: [&'static str; 2] = ["close_x", "close_y"];
    const UNILATERAL: [bool; 2] = [false, false];
    const WRENCH_FRAMES: [&'static str; 1] = ["mid"];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        Self::FRAME_NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| FrameId::__new(i as u16))
    }
    fn potential(&self, q: &SVector<f64, 3>) -> f64 {
        chain::gravity(q, &self.lengths, &self.masses, G).0
    }
    fn gravity_torque(&self, q: &SVector<f64, 3>) -> SVector<f64, 3> {
        chain::gravity(q, &self.lengths, &self.masses, G).1
    }
    fn gravity_stiffness(&self, q: &SVector<f64, 3>) -> SMatrix<f64, 3, 3> {
        chain::gravity(q, &self.lengths, &self.masses, G).2
    }
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, 3>) -> Vector3<f64> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).0
    }
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, 3>) -> Matrix3<f64> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).1
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, 3>) -> SMatrix<f64, 6, 3> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).2
    }
    fn constraints(&self, q: &SVector<f64, 3>) -> SVector<f64, 2> {
        let p = self.tip(q);
        SVector::<f64, 2>::new(p.pos[0] - self.ground, p.pos[1])
    }
    fn constraint_jacobian(&self, q: &SVector<f64, 3>) -> SMatrix<f64, 2, 3> {
        let p = self.tip(q);
        SMatrix::<f64, 2, 3>::from_fn(|i, j| p.jac[j][i])
    }
    fn contact_normals(&self, _q: &SVector<f64, 3>) -> SMatrix<f64, 3, 2> {
        SMatrix::zeros()
    }

    fn constraint_curvature(
        &self,
        q: &SVector<f64, 3>,
        lambda: &SVector<f64, 2>,
    ) -> SMatrix<f64, 3, 3> {
        let p = self.tip(q);
        SMatrix::<f64, 3, 3>::from_fn(|a, b| {
            lambda[0] * p.hess[a][b][0] + lambda[1] * p.hess[a][b][1]
        })
    }
    fn wrench_torque(&self, q: &SVector<f64, 3>, w: &[Wrench; 1]) -> SVector<f64, 3> {
        let p = self.mid(q);
        let (f, m) = (w[0].force, w[0].moment);
        SVector::<f64, 3>::from_fn(|j, _| {
            let ang = if j <= 1 { m.z } else { 0.0 };
            f.x * p.jac[j][0] + f.y * p.jac[j][1] + ang
        })
    }
    fn wrench_stiffness(&self, q: &SVector<f64, 3>, w: &[Wrench; 1]) -> SMatrix<f64, 3, 3> {
        let p = self.mid(q);
        let f = w[0].force;
        SMatrix::<f64, 3, 3>::from_fn(|a, b| f.x * p.hess[a][b][0] + f.y * p.hess[a][b][1])
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 3>,
        w: &[Wrench; 1],
        lambda: &SVector<f64, 2>,
    ) -> SVector<f64, 3> {
        self.gravity_torque(q)
            + self.wrench_torque(q, w)
            + self.constraint_jacobian(q).transpose() * lambda
    }
}

/// `(x, y)` of the 2R arm's end effector.
pub fn arm_tip(q: &SVector<f64, 2>) -> [f64; 2] {
    chain::point(q, &ARM_L, 1, ARM_L[1]).pos
}

/// Degrees to radians.
pub fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// Three planes through the end effector's point at q = (40°, 30°): the wall x = x_c, the floor
/// y = y_c and the diagonal x + y = x_c + y_c. k = 3 > n = 2, so J_φᵀ (2×3) has nullity 1.
pub fn corner_arm() -> (Arm2R<3>, SVector<f64, 2>) {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let [xc, yc] = arm_tip(&q);
    let s = 0.5_f64.sqrt();
    let arm = Arm2R {
        planes: [
            Plane::wall(xc),
            Plane {
                normal: [0.0, 1.0],
                offset: yc,
            },
            Plane {
                normal: [s, s],
                offset: s * (xc + yc),
            },
        ],
    };
    (arm, q)
}
