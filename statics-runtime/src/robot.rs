//! The trait every derived robot implements.

use crate::{Evaluation, FrameId, JointLimits, Real, Wrench};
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
///
/// `T` is the scalar: `f64` by default (the solvers use it), or any [`Real`] type — `f32` on a
/// microcontroller, a dual number for exact sensitivities. A robot struct with `f64` fields
/// implements the trait for every `T` (its parameters are converted); a struct generic over its
/// scalar, `struct Arm<T> { l1: T, .. }`, implements it for its own `T`.
pub trait ConstrainedStatics<const N: usize, const K: usize, const W: usize, T: Real = f64>:
    Sized
{
    /// Number of joint coordinates `n`.
    const DOF: usize = N;
    /// Number of scalar constraints `k` (rows of `φ`).
    const CONSTRAINTS: usize = K;
    /// Joint coordinate names, in the order of `q`.
    const JOINT_NAMES: [&'static str; N];
    /// The limits of each joint coordinate, in the order of `q` (see [`JointLimits`] for
    /// absent values).
    const JOINT_LIMITS: [JointLimits; N];
    /// Frame names (links first, then declared frames), in `FrameId::index` order.
    const FRAME_NAMES: &'static [&'static str];
    /// Constraint row names, in the order of `φ` and `λ`.
    const CONSTRAINT_NAMES: [&'static str; K];
    /// For each constraint row, `true` when it is a unilateral contact (it can only push, so its
    /// multiplier must be `≥ 0` for the contact to hold).
    const UNILATERAL: [bool; K];
    /// The frame at which each declared wrench site acts, in the order of the `wrenches` array.
    const WRENCH_FRAMES: [&'static str; W];
    /// The springs of the robot, in declaration order (none by default).
    const SPRING_NAMES: &'static [&'static str] = &[];

    /// Looks a frame up by name (every link, and every declared frame).
    fn frame(name: &str) -> Option<FrameId<Self>>;

    /// Potential energy `V(q) = V_weight(q) + V_springs(q)`, joules: the links' weight and the
    /// energy stored in the springs.
    fn potential(&self, q: &SVector<T, N>) -> T;

    /// Gravity torque `g(q) = ∂V/∂q`: the actuator torque that holds the robot still against
    /// its weight **and its springs** (the lesson's `g`, of the whole potential). Its parts are
    /// [`weight_torque`](Self::weight_torque) and [`spring_torque`](Self::spring_torque).
    fn gravity_torque(&self, q: &SVector<T, N>) -> SVector<T, N>;

    /// Gravity stiffness `∂g/∂q = ∇²V` (symmetric `n × n`), weight and springs.
    fn gravity_stiffness(&self, q: &SVector<T, N>) -> SMatrix<T, N, N>;

    /// The part of `V` due to the links' weight. The default, for a robot without springs,
    /// is [`potential`](Self::potential).
    fn weight_potential(&self, q: &SVector<T, N>) -> T {
        self.potential(q)
    }

    /// The part of `g` due to the links' weight, `∂V_weight/∂q`. The default, for a robot
    /// without springs, is [`gravity_torque`](Self::gravity_torque).
    fn weight_torque(&self, q: &SVector<T, N>) -> SVector<T, N> {
        self.gravity_torque(q)
    }

    /// The energy stored in the springs, `V_springs(q)` (see the facade's spring conventions).
    /// The default, for a robot without springs, is 0.
    fn spring_potential(&self, q: &SVector<T, N>) -> T {
        let _ = q;
        T::zero()
    }

    /// The part of `g` due to the springs, `∂V_springs/∂q`: the torque the actuators supply
    /// to hold the springs where they are (the springs themselves push the other way). The
    /// default, for a robot without springs, is 0.
    fn spring_torque(&self, q: &SVector<T, N>) -> SVector<T, N> {
        let _ = q;
        SVector::zeros()
    }

    /// The part of `∂g/∂q` due to the springs, `∇²V_springs` (symmetric `n × n`). The
    /// default, for a robot without springs, is 0.
    fn spring_stiffness(&self, q: &SVector<T, N>) -> SMatrix<T, N, N> {
        let _ = q;
        SMatrix::zeros()
    }

    /// Origin of frame `f` in world coordinates.
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<T, N>) -> Vector3<T>;

    /// Orientation of frame `f`: columns are the frame's axes in world coordinates.
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<T, N>) -> Matrix3<T>;

    /// Geometric Jacobian of frame `f`: rows 0–2 the linear velocity of its origin, rows 3–5 its
    /// angular velocity, both in world axes.
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<T, N>) -> SMatrix<T, 6, N>;

    /// Constraint values `φ(q)`; zero on admissible configurations.
    fn constraints(&self, q: &SVector<T, N>) -> SVector<T, K>;

    /// Outward unit normal of each contact row at `q`, as columns (the normal points to the
    /// robot's side of the surface; a multiplier `λᵢ ≥ 0` pushes into it along `−n̂ᵢ`). Columns
    /// of rows that are not contacts are zero.
    fn contact_normals(&self, q: &SVector<T, N>) -> SMatrix<T, 3, K>;

    /// Constraint Jacobian `J_φ = ∂φ/∂q`.
    fn constraint_jacobian(&self, q: &SVector<T, N>) -> SMatrix<T, K, N>;

    /// Curvature of the constraints weighted by multipliers: `Σᵢ λᵢ ∇²φᵢ` (symmetric `n × n`),
    /// i.e. `∂(J_φᵀ λ)/∂q` at fixed `λ`.
    fn constraint_curvature(&self, q: &SVector<T, N>, lambda: &SVector<T, K>) -> SMatrix<T, N, N>;

    /// Joint torque produced by the declared wrench sites: `Σᵢ Jᵢᵀ wᵢ`.
    fn wrench_torque(&self, q: &SVector<T, N>, wrenches: &[Wrench<T>; W]) -> SVector<T, N>;

    /// `∂(Σᵢ Jᵢᵀ wᵢ)/∂q` for wrenches fixed in world axes.
    fn wrench_stiffness(&self, q: &SVector<T, N>, wrenches: &[Wrench<T>; W]) -> SMatrix<T, N, N>;

    /// Required actuator torques `τ_a = g(q) + Σᵢ Jᵢᵀ wᵢ + J_φᵀ λ`.
    fn actuator_torque(
        &self,
        q: &SVector<T, N>,
        wrenches: &[Wrench<T>; W],
        lambda: &SVector<T, K>,
    ) -> SVector<T, N>;

    /// Potential, gravity torque, constraints, their Jacobian, the Jacobians of the wrench
    /// sites and the actuator torque at one `q`. Derived robots compute them in one pass that
    /// shares trigonometry and common subexpressions, cheaper than the calls one by one; this
    /// default makes the calls one by one.
    fn evaluate(
        &self,
        q: &SVector<T, N>,
        wrenches: &[Wrench<T>; W],
        lambda: &SVector<T, K>,
    ) -> Evaluation<T, N, K, W> {
        let site_jacobians = core::array::from_fn(|i| match Self::frame(Self::WRENCH_FRAMES[i]) {
            Some(f) => self.frame_jacobian(f, q),
            None => SMatrix::zeros(),
        });
        Evaluation {
            potential: self.potential(q),
            gravity_torque: self.gravity_torque(q),
            constraints: self.constraints(q),
            constraint_jacobian: self.constraint_jacobian(q),
            site_jacobians,
            actuator_torque: self.actuator_torque(q, wrenches, lambda),
        }
    }

    /// Joint torque `Jᵀ w` of a wrench exerted by the robot at the origin of any frame `f`.
    fn frame_wrench_torque(
        &self,
        f: FrameId<Self>,
        q: &SVector<T, N>,
        wrench: &Wrench<T>,
    ) -> SVector<T, N> {
        self.frame_jacobian(f, q).transpose() * wrench.to_vector()
    }

    /// Name of frame `f`.
    fn frame_name(f: FrameId<Self>) -> &'static str {
        Self::FRAME_NAMES[f.index()]
    }
}
