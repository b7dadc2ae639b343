//! Planar arms with effort limits for the capacity tests, implementing `ConstrainedStatics` by
//! hand on the chain kinematics of `support::chain` (joints about world z, gravity along −y,
//! centres of mass at mid-link, one wrench site at the tip, no constraints).

use crate::support::chain;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use statics_runtime::{ConstrainedStatics, FrameId, JointLimits, Wrench};
use std::marker::PhantomData;

/// Standard gravity of the test robots (along −y).
pub const G: f64 = 9.81;

/// A set of effort limits (a type, since `JOINT_LIMITS` is an associated constant).
pub trait Efforts<const N: usize> {
    /// The effort limit of each joint (`f64::INFINITY` for none).
    const EFFORT: [f64; N];
}

/// `JointLimits` with range ±π, velocity 2 and the given efforts.
pub const fn limits<const N: usize>(effort: [f64; N]) -> [JointLimits; N] {
    let mut out = [JointLimits::UNBOUNDED; N];
    let mut i = 0;
    while i < N {
        out[i] = JointLimits::new(-std::f64::consts::PI, std::f64::consts::PI, effort[i], 2.0);
        i += 1;
    }
    out
}

/// A planar serial chain of `N` revolute joints with link lengths `lengths`, masses `masses`,
/// effort limits `E::EFFORT`; frames `link0 … link{N−1}` (at the joints) and `tip` (the end of
/// the last link; it is frame 8 whatever `N`, so `FRAME_NAMES` is one list), the one wrench
/// site at `tip`.
pub struct Planar<const N: usize, E> {
    /// Link lengths, m.
    pub lengths: [f64; N],
    /// Link masses, kg.
    pub masses: [f64; N],
    effort: PhantomData<E>,
}

impl<const N: usize, E> Planar<N, E> {
    /// A chain with these lengths and masses.
    pub fn new(lengths: [f64; N], masses: [f64; N]) -> Self {
        Planar {
            lengths,
            masses,
            effort: PhantomData,
        }
    }

    fn site(&self, f: FrameId<Self>) -> (usize, f64) {
        if f.index() < N {
            (f.index(), 0.0)
        } else {
            (N - 1, self.lengths[N - 1])
        }
    }
}

/// The 2R arm of `support::robots::Arm2R` (l = 1.0, 0.7; m = 2, 1) with effort limits `E`.
pub fn arm<E: Efforts<2>>() -> Planar<2, E> {
    Planar::new([1.0, 0.7], [2.0, 1.0])
}

/// A 3R arm (l = 0.8, 0.6, 0.4; m = 1.5, 1.0, 0.5) with effort limits `E`.
pub fn arm3<E: Efforts<3>>() -> Planar<3, E> {
    Planar::new([0.8, 0.6, 0.4], [1.5, 1.0, 0.5])
}

const NAMES: [&str; 8] = ["j0", "j1", "j2", "j3", "j4", "j5", "j6", "j7"];
const FRAMES: [&str; 9] = [
    "link0", "link1", "link2", "link3", "link4", "link5", "link6", "link7", "tip",
];

impl<const N: usize, E: Efforts<N>> ConstrainedStatics<N, 0, 1> for Planar<N, E> {
    const JOINT_NAMES: [&'static str; N] = {
        let mut out = [""; N];
        let mut i = 0;
        while i < N {
            out[i] = NAMES[i];
            i += 1;
        }
        out
    };
    const JOINT_LIMITS: [JointLimits; N] = limits(E::EFFORT);
    const FRAME_NAMES: &'static [&'static str] = &FRAMES;
    const CONSTRAINT_NAMES: [&'static str; 0] = [];
    const UNILATERAL: [bool; 0] = [];
    const WRENCH_FRAMES: [&'static str; 1] = ["tip"];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        if name == "tip" {
            return Some(FrameId::__new(8));
        }
        FRAMES[..N]
            .iter()
            .position(|n| *n == name)
            .map(|i| FrameId::__new(i as u16))
    }
    fn potential(&self, q: &SVector<f64, N>) -> f64 {
        chain::gravity(q, &self.lengths, &self.masses, G).0
    }
    fn gravity_torque(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        chain::gravity(q, &self.lengths, &self.masses, G).1
    }
    fn gravity_stiffness(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        chain::gravity(q, &self.lengths, &self.masses, G).2
    }
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> Vector3<f64> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).0
    }
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> Matrix3<f64> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).1
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).2
    }
    fn constraints(&self, _q: &SVector<f64, N>) -> SVector<f64, 0> {
        SVector::zeros()
    }
    fn constraint_jacobian(&self, _q: &SVector<f64, N>) -> SMatrix<f64, 0, N> {
        SMatrix::zeros()
    }
    fn contact_normals(&self, _q: &SVector<f64, N>) -> SMatrix<f64, 3, 0> {
        SMatrix::zeros()
    }
    fn constraint_curvature(
        &self,
        _q: &SVector<f64, N>,
        _lambda: &SVector<f64, 0>,
    ) -> SMatrix<f64, N, N> {
        SMatrix::zeros()
    }
    fn wrench_torque(&self, q: &SVector<f64, N>, w: &[Wrench; 1]) -> SVector<f64, N> {
        let tip = Self::frame("tip").unwrap();
        self.frame_jacobian(tip, q).transpose() * w[0].to_vector()
    }
    fn wrench_stiffness(&self, q: &SVector<f64, N>, w: &[Wrench; 1]) -> SMatrix<f64, N, N> {
        let p = chain::point(q, &self.lengths, N - 1, self.lengths[N - 1]);
        let f = w[0].force;
        SMatrix::<f64, N, N>::from_fn(|a, b| f.x * p.hess[a][b][0] + f.y * p.hess[a][b][1])
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, N>,
        w: &[Wrench; 1],
        _lambda: &SVector<f64, 0>,
    ) -> SVector<f64, N> {
        self.gravity_torque(q) + self.wrench_torque(q, w)
    }
}
