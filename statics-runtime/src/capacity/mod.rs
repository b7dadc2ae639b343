//! Effort limits and payload capacity: each joint's torque against its effort limit, the
//! largest payload, force or wrench a robot can hold in a pose, and slices of the polytope of
//! the wrenches it can exert — closed forms and exact polygon clipping, no allocation.
//!
//! | question | function | method |
//! |---|---|---|
//! | is every joint within its effort limit? | [`effort_margin`], [`effort_margin_from_parts`] | `|τᵢ| / eᵢ` |
//! | heaviest payload at a frame | [`payload_capacity`] | interval, closed form |
//! | largest force along a direction | [`force_capacity`] | interval, closed form |
//! | largest multiple of a wrench | [`wrench_capacity`], [`capacity_from_parts`] | interval, closed form |
//! | the wrenches in a plane it can exert | [`wrench_polytope_2d`], [`wrench_polytope_2d_from_parts`] | half-plane clipping |
//! | … in a 3-D subspace | [`wrench_polytope_3d`], [`wrench_polytope_3d_from_parts`] | enumeration of plane triples |
//!
//! Each robot-level function evaluates the robot and calls its `*_from_parts` layer, which
//! takes the torque at zero load `τ₀`, the frame Jacobian `J` and the effort limits `e`
//! directly (for a torque that is not `g(q)`, for several frames, for tests).
//!
//! # Conventions
//!
//! The library's relation `τ_a = g(q) + Σᵢ Jᵢᵀ wᵢ + J_φᵀ λ`, with `g = ∂V/∂q` the holding
//! torque and every wrench `w = [f; m]` **exerted by the robot** at a frame origin, in world
//! axes (a load applied *to* the robot is `−w`, see [`Wrench::applied_to_robot`]).
//!
//! Effort limits are `eᵢ = R::JOINT_LIMITS[i].effort` ([`effort_limits`]), scaled by
//! [`CapacityOptions::effort_scale`]. An absent limit is `+∞` (see
//! [`JointLimits`](crate::JointLimits)): such a joint never limits anything. `eᵢ = 0` is a
//! passive joint, which can hold only zero torque; a `NaN` or negative limit is
//! [`CapacityError::InvalidLimit`].
//!
//! The robot-level functions take the robot's gravity vector explicitly where they need it
//! (`gravity`, the `gravity = [...]` of the robot's description, m/s² in world axes; the trait
//! does not expose it), and use `τ₀ = g(q)` (its [`gravity_torque`], weight and springs): the
//! robot holds its own weight and the load, nothing else. They do **not** re-solve constraint
//! multipliers, so for a closed chain pass the torques you need to the `*_from_parts` layer.
//! Only statics: no accelerations.
//!
//! # Effort margin
//!
//! [`effort_margin`] compares each joint's required torque `τ_a` (the robot's
//! [`actuator_torque`]) with its limit: ratio `|τᵢ| / eᵢ`, margin `eᵢ − |τᵢ|`, a status
//! ([`EffortStatus`]: within, over, unlimited), the worst joint and whether any is over.
//!
//! # Capacity along one direction
//!
//! A load of size `s ≥ 0` along a fixed wrench `d` (exerted by the robot at a frame, per unit
//! `s`) needs the torques `τ(s) = τ₀ + s t`, `t = Jᵀ d`, affine in `s`. Each limited joint
//! requires `−eᵢ ≤ τ₀ᵢ + s tᵢ ≤ eᵢ`, an interval of `s`:
//!
//! ```text
//! tᵢ > 0:   (−eᵢ − τ₀ᵢ)/tᵢ ≤ s ≤ (eᵢ − τ₀ᵢ)/tᵢ        (τᵢ = −eᵢ at the lower end, +eᵢ at the upper)
//! tᵢ < 0:   (eᵢ − τ₀ᵢ)/tᵢ ≤ s ≤ (−eᵢ − τ₀ᵢ)/tᵢ        (τᵢ = +eᵢ at the lower end, −eᵢ at the upper)
//! tᵢ = 0:   every s if |τ₀ᵢ| ≤ eᵢ, none otherwise
//! ```
//!
//! so the feasible loads are the intersection `[min, max]` of these intervals with `s ≥ 0`
//! ([`Capacity`]), with the joint and side that set each end. `max = ∞` when no limited joint
//! feels the load ([`Capacity::is_unlimited`]; `max_limit` is then `None`). When the robot
//! cannot hold itself (some `|τ₀ᵢ| > eᵢ`):
//!
//! * if a load brings every joint within its limit (it counterbalances the weight), the
//!   report is returned with `min > 0` and [`Capacity::holds_unloaded`] `false`: only loads in
//!   `[min, max]` can be held — **check `min`** before reading `max` as "up to";
//! * otherwise the interval is empty and the result is [`CapacityError::Infeasible`], naming
//!   the joint most over its limit at zero load.
//!
//! A joint whose torque per unit load is at rounding level (`|tᵢ|` below
//! [`CapacityOptions::sensitivity_tolerance`] × the size of the terms, e.g. a payload on an
//! arm pointing straight up) counts as `tᵢ = 0`, so such a pose gives `max = ∞` rather than
//! `10¹⁷ kg`.
//!
//! ## Payload
//!
//! A mass `m` at frame `F`, its centre of mass at offset `c` in `F`'s axes, sits at
//! `p = o + R c` (`o`, `R` the frame's origin and rotation). Its potential is
//! `V_m = −m gravity · p`, so its holding torque is
//!
//! ```text
//! ∂V_m/∂q = −m J_pᵀ gravity,    J_p = J_lin − [R c]× J_ang
//! ```
//!
//! (the velocity of `p` is `v_o + ω × R c`). That is the torque of the wrench
//! `m [−gravity; (R c) × (−gravity)]` exerted by the robot at `o` (`J_linᵀ f + J_angᵀ (r × f)
//! = J_pᵀ f`), so [`payload_capacity`] is the capacity along `d = [−gravity; (R c) ×
//! (−gravity)]`, in kilograms: `τ(m) = g(q) + m t(q)`, `t = −J_pᵀ gravity`. The capacity for a
//! payload equals the force capacity straight up (against gravity) divided by `|gravity|` when
//! `c = 0`.
//!
//! ## Force and wrench
//!
//! [`force_capacity`] is the capacity along `d = [d̂; 0]` (a force the robot exerts, `d̂` the
//! normalised direction), in newtons; [`wrench_capacity`] along any `d = [f; m]`, in multiples
//! of `d`.
//!
//! # Slices of the wrench polytope
//!
//! The wrenches the robot can exert at a frame while holding its weight form the convex
//! polytope `P = {w ∈ R⁶ : |τ₀ + Jᵀ w| ≤ e}` (each limited joint a pair of parallel
//! half-spaces). Its slice by the subspace `w = Σₖ sₖ aₖ` spanned by `D` linearly independent
//! axes (two or three; e.g. force x and force z) is
//!
//! ```text
//! {s ∈ R^D : −eᵢ ≤ τ₀ᵢ + nᵢ · s ≤ eᵢ for every limited joint i},    nᵢₖ = (Jᵀ aₖ)ᵢ,
//! ```
//!
//! an intersection of `L` strips, `L` the number of limited joints with `nᵢ ≠ 0` (a limited
//! joint with `nᵢ = 0` only has to hold `τ₀ᵢ`; if it cannot, the slice is empty).
//!
//! * It is **bounded** iff the normals `nᵢ` span `R^D`. Otherwise some direction of the slice
//!   reaches no limited joint — the frame Jacobian has a nullspace there (a force along a
//!   stretched arm), or only unlimited joints feel it — and the result is
//!   [`CapacityError::Unbounded`] with such a direction (as a wrench). An unbounded slice can
//!   still be empty (two parallel strips that do not overlap): that is decided exactly in the
//!   span of the normals (an interval intersection in rank 1, the candidate vertices of the
//!   projected polygon in rank 2) and reported as [`CapacityError::Infeasible`] instead.
//! * It is **empty** only if the robot cannot hold itself: [`CapacityError::Infeasible`].
//!   When the robot cannot hold itself but some loads help, the slice is returned without the
//!   origin (`holds_unloaded()` is `false`).
//!
//! **2-D** ([`wrench_polytope_2d`] → [`Polygon`]): a convex polygon with at most `2L` edges
//! (each strip contributes at most its two lines; each line at most one edge), so its vertex
//! capacity `M` (a const generic chosen by the caller) must be at least `2L`; `M = 2N`
//! always suffices, and a smaller `M` is [`CapacityError::VertexCapacity`]. The method is
//! exact half-plane intersection: start from the parallelogram of the two strips whose normals
//! are farthest from parallel (its four corners solve two 2 × 2 systems), then clip it by each
//! remaining half-plane `±(τ₀ᵢ + nᵢ · s) ≤ eᵢ` (Sutherland–Hodgman, one pass over the vertices
//! each). No iteration, no LP: `O(L · M)` work. The vertices come counterclockwise, and each
//! edge is labelled with the [`Limit`] (joint and side) that carries it, so a vertex is where
//! its two edges' limits are both reached.
//!
//! **3-D** ([`wrench_polytope_3d`] → [`Polytope`]): every triple of planes from three
//! different joints (`8 · C(L, 3)` systems, Cramer's rule) whose normals are independent gives
//! a candidate vertex, kept when it satisfies all `2L` limits and is not a repeat. A
//! 3-polytope with `F ≤ 2L` facets has at most `2F − 4` vertices, so `M ≥ 4L − 4` is required
//! (`M = 4N` always suffices). The work is `O(L⁴)`: fine for the arms this crate targets
//! (`N ≤ 8`: at most 448 solves). The vertices are returned without facets; the slice is their
//! convex hull ([`Polytope::support`] gives its support function).
//!
//! Points within [`CapacityOptions::feasibility_tolerance`] (relative) of a limit count as on
//! it; vertices closer than that (relative to the slice's size) are merged, so a vertex where
//! more than two (2-D) or three (3-D) limits meet appears once.
//!
//! # Example
//!
//! A planar 2R arm (links 1 m and 0.7 m of 2 kg and 1 kg, centres of mass mid-link, gravity
//! `−9.81 ŷ`) with effort limits 60 N·m and 20 N·m, stretched horizontally (`q = 0`):
//! `g = (23.0535, 3.4335)` N·m, and at the tip `t = −J_pᵀ gravity = 9.81 (1.7, 0.7)` N·m/kg,
//! so the payload is limited by the shoulder at `(60 − 23.0535) / 16.677 = 2.2154` kg.
//!
//! ```
//! use statics_runtime::capacity::{
//!     effort_margin, force_capacity, payload_capacity, wrench_polytope_2d, CapacityOptions,
//!     EffortStatus, Limit, Polygon, Side,
//! };
//! use statics_runtime::nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};
//! use statics_runtime::{ConstrainedStatics, FrameId, JointLimits, Wrench};
//!
//! /// Planar 2R arm in the xy-plane, joints about z; the frame `tip` at the end of link 2.
//! struct Arm;
//! const L: [f64; 2] = [1.0, 0.7];
//! const MASS: [f64; 2] = [2.0, 1.0];
//! const G: f64 = 9.81;
//!
//! impl ConstrainedStatics<2, 0, 0> for Arm {
//!     const JOINT_NAMES: [&'static str; 2] = ["shoulder", "elbow"];
//!     const JOINT_LIMITS: [JointLimits; 2] = [
//!         JointLimits::new(-3.0, 3.0, 60.0, 2.0),
//!         JointLimits::new(-3.0, 3.0, 20.0, 2.0),
//!     ];
//!     const FRAME_NAMES: &'static [&'static str] = &["tip"];
//!     const CONSTRAINT_NAMES: [&'static str; 0] = [];
//!     const UNILATERAL: [bool; 0] = [];
//!     const WRENCH_FRAMES: [&'static str; 0] = [];
//!     fn frame(name: &str) -> Option<FrameId<Self>> {
//!         (name == "tip").then(|| FrameId::__new(0))
//!     }
//!     fn potential(&self, q: &SVector<f64, 2>) -> f64 {
//!         let (s1, s12) = (q[0].sin(), (q[0] + q[1]).sin());
//!         G * (MASS[0] * 0.5 * L[0] * s1 + MASS[1] * (L[0] * s1 + 0.5 * L[1] * s12))
//!     }
//!     fn gravity_torque(&self, q: &SVector<f64, 2>) -> SVector<f64, 2> {
//!         let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
//!         let elbow = G * MASS[1] * 0.5 * L[1] * c12;
//!         SVector::from([G * (MASS[0] * 0.5 + MASS[1]) * L[0] * c1 + elbow, elbow])
//!     }
//!     fn frame_position(&self, _f: FrameId<Self>, q: &SVector<f64, 2>) -> Vector3<f64> {
//!         let (a, b) = (q[0], q[0] + q[1]);
//!         Vector3::new(L[0] * a.cos() + L[1] * b.cos(), L[0] * a.sin() + L[1] * b.sin(), 0.0)
//!     }
//!     fn frame_rotation(&self, _f: FrameId<Self>, q: &SVector<f64, 2>) -> Matrix3<f64> {
//!         Rotation3::from_axis_angle(&Vector3::z_axis(), q[0] + q[1]).into_inner()
//!     }
//!     fn frame_jacobian(&self, _f: FrameId<Self>, q: &SVector<f64, 2>) -> SMatrix<f64, 6, 2> {
//!         let (a, b) = (q[0], q[0] + q[1]);
//!         let (x2, y2) = (L[1] * b.cos(), L[1] * b.sin());
//!         let (x, y) = (L[0] * a.cos() + x2, L[0] * a.sin() + y2);
//!         SMatrix::<f64, 6, 2>::from_column_slice(&[-y, x, 0.0, 0.0, 0.0, 1.0, -y2, x2, 0.0, 0.0, 0.0, 1.0])
//!     }
//!     fn actuator_torque(&self, q: &SVector<f64, 2>, _w: &[Wrench; 0], _l: &SVector<f64, 0>) -> SVector<f64, 2> {
//!         self.gravity_torque(q)
//!     }
//! #   fn gravity_stiffness(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> { SMatrix::zeros() }
//! #   fn constraints(&self, _q: &SVector<f64, 2>) -> SVector<f64, 0> { SVector::zeros() }
//! #   fn contact_normals(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 3, 0> { SMatrix::zeros() }
//! #   fn constraint_jacobian(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 0, 2> { SMatrix::zeros() }
//! #   fn constraint_curvature(&self, _q: &SVector<f64, 2>, _l: &SVector<f64, 0>) -> SMatrix<f64, 2, 2> { SMatrix::zeros() }
//! #   fn wrench_torque(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SVector<f64, 2> { SVector::zeros() }
//! #   fn wrench_stiffness(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SMatrix<f64, 2, 2> { SMatrix::zeros() }
//!     // (the remaining required methods — constraints, stiffnesses — return zeros here)
//! }
//!
//! let (arm, tip, q) = (Arm, Arm::frame("tip").unwrap(), SVector::<f64, 2>::zeros());
//! let gravity = Vector3::new(0.0, -G, 0.0); // the robot's gravity vector
//! let options = CapacityOptions::default();
//!
//! // Holding itself: 38 % and 17 % of the limits.
//! let margin = effort_margin(&arm, &q, &[], &SVector::zeros()).unwrap();
//! assert_eq!(margin.worst, Some(0));
//! assert!((margin.max_ratio - 23.0535 / 60.0).abs() < 1e-12);
//! assert_eq!(margin.joints[1].status, EffortStatus::Within);
//!
//! // The heaviest payload at the tip: the shoulder reaches +60 N·m at 2.2154 kg.
//! let payload = payload_capacity(&arm, tip, &q, &gravity, &Vector3::zeros(), &options).unwrap();
//! assert!((payload.max - (60.0 - 23.0535) / (9.81 * 1.7)).abs() < 1e-12);
//! assert_eq!(payload.max_limit, Some(Limit { joint: 0, side: Side::Upper }));
//! assert!(payload.holds_unloaded());
//!
//! // The same as the largest upward force, over |gravity|.
//! let up = force_capacity(&arm, tip, &q, &Vector3::y(), &options).unwrap();
//! assert!((up.max - 9.81 * payload.max).abs() < 1e-11);
//!
//! // Pushing down is limited by the elbow: 3.4335 − 0.7 f ≥ −20 N·m.
//! let down = force_capacity(&arm, tip, &q, &-Vector3::y(), &options).unwrap();
//! assert!((down.max - 23.4335 / 0.7).abs() < 1e-11);
//!
//! // Force y and moment z at the tip: a parallelogram (two joints, two strips).
//! let axes = [SVector::<f64, 6>::ith(1, 1.0), SVector::<f64, 6>::ith(5, 1.0)];
//! let slice: Polygon<4> = wrench_polytope_2d(&arm, tip, &q, &axes, &options).unwrap();
//! assert_eq!(slice.len(), 4);
//! // Its area: (2 e₁)(2 e₂) / |det [1.7 1; 0.7 1]| = 4800 / 1.0 (N · N·m).
//! assert!((slice.area() - 4800.0).abs() < 1e-9);
//! ```
//!
//! A force along the stretched arm (`x`) reaches no joint, so the slice in force x and y is
//! unbounded there; at a bent pose it is bounded.
//!
//! [`gravity_torque`]: crate::ConstrainedStatics::gravity_torque
//! [`actuator_torque`]: crate::ConstrainedStatics::actuator_torque
//! [`Wrench::applied_to_robot`]: crate::Wrench::applied_to_robot

mod common;
mod effort;
mod error;
mod line;
mod polygon;
mod polytope;
mod slice;

pub use common::{effort_limits, CapacityOptions, Limit, Side};
pub use effort::{
    effort_margin, effort_margin_from_parts, EffortReport, EffortStatus, JointEffort,
};
pub use error::CapacityError;
pub use line::{capacity_from_parts, force_capacity, payload_capacity, wrench_capacity, Capacity};
pub use polygon::{wrench_polytope_2d, wrench_polytope_2d_from_parts, Polygon};
pub use polytope::{wrench_polytope_3d, wrench_polytope_3d_from_parts, Polytope};
