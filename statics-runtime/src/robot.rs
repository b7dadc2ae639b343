//! The trait every derived robot implements.

use crate::{FrameId, Wrench};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// The closed-form statics of a robot with `N` joint coordinates, `K` holonomic constraints and
/// `W` declared wrench sites, as written by `#[derive(ConstrainedStatics)]`.
///
/// Every function is exact (symbolic derivatives, no finite differences), allocation-free and
/// free of panicking branches. The derive also writes inherent methods and constants of the same
/// names, so the trait is only needed for code that is generic over robots.
///
/// The equilibrium relation is `τ_a = g(q) + Σ Jᵢᵀ wᵢ + J_φᵀ λ`, with each wrench **exerted by
/// the robot** (see [`Wrench`]).
pub trait ConstrainedStatics<const N: usize, const K: usize, const W: usize>: Sized {
    /// Number of joint coordinates `n`.
    const DOF: usize = N;
    /// Number of scalar constraints `k` (rows of `φ`).
    const CONSTRAINTS: usize = K;
    /// Joint coordinate names, in the order of `q`.
    const JOINT_NAMES: [&'static str; N];
    /// Frame names (links first, then declared frames), in `FrameId::index` order.
    const FRAME_NAMES: &'static [&'static str];
    /// Constraint row names, in the order of `φ` and `λ`.
    const CONSTRAINT_NAMES: [&'static str; K];
    /// For each constraint row, `true` when it is a unilateral contact (it can only push, so its
    /// multiplier must be `≥ 0` for the contact to hold).
    const UNILATERAL: [bool; K];
    /// The frame at which each declared wrench site acts, in the order of the `wrenches` array.
    const WRENCH_FRAMES: [&'static str; W];

    /// Looks a frame up by name (every link, and every declared frame).
    fn frame(name: &str) -> Option<FrameId<Self>>;

    /// Gravitational potential energy `V(q)`, joules.
    fn potential(&self, q: &SVector<f64, N>) -> f64;

    /// Gravity torque `g(q) = ∂V/∂q`: the actuator torque that holds the robot against gravity.
    fn gravity_torque(&self, q: &SVector<f64, N>) -> SVector<f64, N>;

    /// Gravity stiffness `∂g/∂q = ∇²V` (symmetric `n × n`).
    fn gravity_stiffness(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N>;

    /// Origin of frame `f` in world coordinates.
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> Vector3<f64>;

    /// Orientation of frame `f`: columns are the frame's axes in world coordinates.
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> Matrix3<f64>;

    /// Geometric Jacobian of frame `f`: rows 0–2 the linear velocity of its origin, rows 3–5 its
    /// angular velocity, both in world axes.
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> SMatrix<f64, 6, N>;

    /// Constraint values `φ(q)`; zero on admissible configurations.
    fn constraints(&self, q: &SVector<f64, N>) -> SVector<f64, K>;

    /// Outward unit normal of each contact row at `q`, as columns (the normal points to the
    /// robot's side of the surface; a multiplier `λᵢ ≥ 0` pushes into it along `−n̂ᵢ`). Columns
    /// of rows that are not contacts are zero.
    fn contact_normals(&self, q: &SVector<f64, N>) -> SMatrix<f64, 3, K>;

    /// Constraint Jacobian `J_φ = ∂φ/∂q`.
    fn constraint_jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, K, N>;

    /// Curvature of the constraints weighted by multipliers: `Σᵢ λᵢ ∇²φᵢ` (symmetric `n × n`),
    /// i.e. `∂(J_φᵀ λ)/∂q` at fixed `λ`.
    fn constraint_curvature(
        &self,
        q: &SVector<f64, N>,
        lambda: &SVector<f64, K>,
    ) -> SMatrix<f64, N, N>;

    /// Joint torque produced by the declared wrench sites: `Σᵢ Jᵢᵀ wᵢ`.
    fn wrench_torque(&self, q: &SVector<f64, N>, wrenches: &[Wrench; W]) -> SVector<f64, N>;

    /// `∂(Σᵢ Jᵢᵀ wᵢ)/∂q` for wrenches fixed in world axes.
    fn wrench_stiffness(&self, q: &SVector<f64, N>, wrenches: &[Wrench; W]) -> SMatrix<f64, N, N>;

    /// Required actuator torques `τ_a = g(q) + Σᵢ Jᵢᵀ wᵢ + J_φᵀ λ`.
    fn actuator_torque(
        &self,
        q: &SVector<f64, N>,
        wrenches: &[Wrench; W],
        lambda: &SVector<f64, K>,
    ) -> SVector<f64, N>;

    /// Joint torque `Jᵀ w` of a wrench exerted by the robot at the origin of any frame `f`.
    fn frame_wrench_torque(
        &self,
        f: FrameId<Self>,
        q: &SVector<f64, N>,
        wrench: &Wrench,
    ) -> SVector<f64, N> {
        self.frame_jacobian(f, q).transpose() * wrench.to_vector()
    }

    /// Name of frame `f`.
    fn frame_name(f: FrameId<Self>) -> &'static str {
        Self::FRAME_NAMES[f.index()]
    }
}
