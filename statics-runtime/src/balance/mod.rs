//! Counterbalance design: spring (and counterweight) parameters that minimise the holding
//! torque over a set of poses, in least squares.
//!
//! # Problem
//!
//! A robot's springs are declared on its struct, so their parameters — stiffness, rest angle,
//! rest length, attachment offsets — are struct fields, and the holding torque
//! `τ(θ, q) = g(q; θ) = ∂V/∂q` (with `V` the gravitational plus spring potential) depends on
//! the design parameters `θ ∈ Rᴾ` through them. A design routine changes `θ` by rebuilding the
//! struct inside a closure and evaluating it at the poses `q₁ … q_M`. The best counterbalance in
//! least squares minimises
//!
//! ```text
//! F(θ) = ½ Σ_m Σ_i (wᵢ τᵢ(θ, q_m))²
//! ```
//!
//! with per-joint weights `wᵢ ≥ 0` (default 1; `wᵢ = 1/τᵢ,rated` balances relative to actuator
//! ratings, `wᵢ = 0` leaves joint `i` out, so only selected joints are balanced).
//!
//! | parameters enter `τ` | function | method |
//! |---|---|---|
//! | affinely | [`balance_linear`] | one least-squares solve (streaming Givens QR, SVD) |
//! | nonlinearly | [`balance_nonlinear`] | Levenberg–Marquardt with the exact Jacobian |
//!
//! # Conventions
//!
//! * `τ(θ, q)` is the library's holding torque: `g(q) = ∂V/∂q`, the actuator torque that holds
//!   the robot still (`τ_a = g(q) + Σ Jᵀw + J_φᵀλ` without wrenches or constraints), so the
//!   closure is typically `|θ, q| Robot { k: θ[0], ..base }.gravity_torque(q)` (the derived
//!   gravity torque includes the declared springs). Any torque that should vanish works — for
//!   a closed chain, the driven-joint torques of [`driven_torques`](crate::solve::driven_torques).
//! * Example sign: a pendulum of mass `m` at distance `l`, `q` measured from upright, has
//!   `V = m g l cos q` and `τ = −m g l sin q`; a zero-length spring of stiffness `k` from a
//!   point at height `a` above the pivot to a point at distance `b` along the link adds
//!   `V = ½ k (a² + b² − 2ab cos q)`, so `τ = (k a b − m g l) sin q`, balanced for every `q` by
//!   `k = m g l / (a b)`.
//! * Statistics ("torque" in the reports) are of the weighted torques `wᵢ τᵢ` of the joints
//!   with `wᵢ > 0`: RMS `= (Σ_m Σ_i (wᵢ τᵢ)² / (M · n_active))^{1/2}`, max `= max |wᵢ τᵢ|`.
//!   With the default weights they are plain torques.
//! * Scales `sⱼ` (the options' `probe_scales` / `scales`) are the parameters' units: the
//!   routines work in `uⱼ = θⱼ/sⱼ`, which fixes the minimum-norm choice of a rank-deficient
//!   design and the condition numbers reported. Set them near the expected magnitudes.
//! * Bounds on `θ` (a positive stiffness, an attachment inside the link) are **not**
//!   supported: check the answer, or reparametrise (`k = e^κ`) and use the nonlinear design.
//!
//! # Linear design
//!
//! [`balance_linear`] requires `τ` to be **affine** in `θ`: `τ(θ, q) = τ(0, q) + A(q) θ`. Many
//! spring parameters are, once written in the right variables (recover the physical values
//! afterwards, e.g. `q₀ = θ₁/θ₀`):
//!
//! | element | potential | affine in |
//! |---|---|---|
//! | joint spring | `½ k (q_j − q₀)²` | `(k, k q₀)` |
//! | spring between two frames | `½ k (‖p_A − p_B‖ − L₀)²` | `(k, k L₀)` |
//! | zero-length spring, anchor `A` fixed in the world, `B = p + R b` on a link | `½ k ‖A − B‖²` | `(k, k A)` at fixed `b`, or `(k, k b)` at fixed `A` (not both) |
//! | constant-force spring | `F ‖p_A − p_B‖` | `F` |
//! | counterweight at a fixed place on a link | `m g·c(q)` | `m` |
//!
//! `k` and `q₀` separately, or an anchor and an offset together, are not affine: use
//! [`balance_nonlinear`].
//!
//! The closure is evaluated at `θ = 0` and at the probes `sⱼ eⱼ`, which need not be physical
//! springs (`θ = (0, 1)` is "stiffness 0, `k L₀ = 1`"), so do not pass `L₀ = θ₁/θ₀` to the
//! struct (that is `0/0` at `θ = 0`, reported as [`BalanceError::NonFiniteEvaluation`]).
//! Build the affine torque from physical robots at unit parameters instead:
//!
//! ```text
//! // V = ½ k (d − L₀)² = k ·(½ d²) − k L₀ · d + const, so with θ = (k, k L₀):
//! let robot = |k: f64, l0: f64| Arm { k, l0, ..base };
//! let torque = |th: &SVector<f64, 2>, q: &SVector<f64, 1>| {
//!     let grav = robot(0.0, 0.0).gravity_torque(q); // gravity alone
//!     let t00 = robot(1.0, 0.0).gravity_torque(q) - grav; // ∂(½ d²)/∂q
//!     let t01 = robot(1.0, 1.0).gravity_torque(q) - grav; // ∂(½ (d − 1)²)/∂q
//!     grav + t00 * th[0] + (t01 - t00) * th[1]
//! };
//! ```
//!
//! The method:
//!
//! 1. **Columns by probing.** For an affine closure `τ(sⱼ eⱼ, q) − τ(0, q) = sⱼ A(q) eⱼ`
//!    exactly, so the columns of the design matrix in the scaled parameters are read from
//!    `P + 1` evaluations per pose.
//! 2. **Streaming least squares.** The stacked problem `min_u ‖A u + b‖` (rows
//!    `wᵢ (τ(sⱼeⱼ, q_m) − τ(0, q_m))ᵢ`, right-hand side `−wᵢ τᵢ(0, q_m)`, one row per pose and
//!    active joint) is reduced row by row by Givens rotations to `Qᵀ[A −b] = [R z; 0 e]`:
//!    `R` is `P × P` upper triangular, and `‖A u + b‖² = ‖R u − z‖² + ‖e‖²`. The storage is
//!    `P(P+1)/2 + P + 1` numbers whatever the number of poses, with no allocation. The
//!    normal equations `AᵀA u = −Aᵀb` would store as little, but `κ(AᵀA) = κ(A)²`: a design
//!    with `κ = 10⁶` (easy to reach: `k` and `k q₀` over a small range of `q` give nearly
//!    parallel columns) would lose twelve digits instead of six, and singular values below
//!    `√ε σ₀` would vanish in rounding, so the rank could not be revealed. Rotations are
//!    orthogonal: `R` has the singular values of `A` to working precision.
//! 3. **Rank-revealing solve.** The crate's [`svd()`](crate::solve::svd()) of `R = U Σ Vᵀ`, the
//!    numerical rank (singular values above `max(rows, P) · ε · σ₀` plus 10 × the estimated
//!    rounding of the probed columns, or `rank_tolerance`), and the minimum-norm solution
//!    `u* = Σ_{i<rank} vᵢ (uᵢᵀz)/σᵢ`, `θ* = s ∘ u*`. A rank below `P` is reported
//!    (`minimum_norm`, with the unidentifiable combinations in the trailing `directions`);
//!    rank 0 is [`BalanceError::NoSensitivity`].
//! 4. **Affinity checks.** The probes alone cannot see interactions between parameters (a
//!    term `θ₀θ₁` vanishes at `0` and at every `sⱼeⱼ`), nor curvature along one parameter.
//!    So, when `P > 1`, `τ(s, q)` (every parameter at its probe scale at once) is compared
//!    with `τ(0) + Σⱼ (τ(sⱼeⱼ) − τ(0))` while the rows are accumulated; and at the solution
//!    `θ*` the closure is evaluated again at every pose and compared with the affine
//!    prediction `τ(0) + Σⱼ uⱼ* (τ(sⱼeⱼ) − τ(0))`. A deviation above `affinity_tolerance` ×
//!    the magnitudes that entered the prediction (`|τ(0)| + |τ(θ*)| + Σⱼ |uⱼ*| (|τ(sⱼeⱼ)| +
//!    |τ(0)|)`, so rounding stays far below it) is [`BalanceError::NotAffine`]. A
//!    nonlinearity that vanishes at `0`, at the probes, at `s` and at `θ*` alike cannot be
//!    seen. The columns are recomputed rather than stored: `(2P + 3) · M` evaluations in all,
//!    plus `M` when `P > 1`.
//!
//! ```
//! use statics_runtime::balance::{balance_linear, LinearBalanceOptions};
//! use statics_runtime::nalgebra::{SVector, Vector1};
//!
//! // A pendulum (m = 2 kg, l = 0.5 m, q from upright) with a joint spring ½ k (q − q0)²:
//! // τ = −m g l sin q + k q − k q0, affine in θ = (k, k q0).
//! let (m, g, l) = (2.0, 9.81, 0.5);
//! let torque = |th: &SVector<f64, 2>, q: &Vector1<f64>| {
//!     Vector1::new(-m * g * l * q[0].sin() + th[0] * q[0] - th[1])
//! };
//! // Hold it between 0.2 and 0.8 rad.
//! let poses: Vec<Vector1<f64>> = (0..=30).map(|i| Vector1::new(0.2 + 0.02 * i as f64)).collect();
//! let b = balance_linear(&poses, torque, &LinearBalanceOptions::default()).unwrap();
//! assert_eq!(b.rank, 2);
//! let (k, q0) = (b.theta[0], b.theta[1] / b.theta[0]);
//! assert!((k - 8.52683).abs() < 1e-5 && (q0 + 0.042789).abs() < 1e-6); // N·m/rad, rad
//! assert!((b.rms_before - 4.8736).abs() < 1e-4 && (b.rms_after - 0.067047).abs() < 1e-6);
//! assert!(b.reduction < 0.014); // 98.6 % of the RMS torque balanced
//! ```
//!
//! # Nonlinear design
//!
//! [`balance_nonlinear`] takes a closure that returns the torque **and its exact Jacobian**
//! `∂τ/∂θ` (`N × P`). The intended source is the generated code evaluated with forward-mode
//! dual numbers, through a robot struct generic over its scalar: with num-dual's
//! `DualSVec64<P>` (which implements nalgebra's `RealField`), seed `θⱼ` with the unit
//! derivative `j`, and read the value and the `P` derivatives of each torque:
//!
//! ```text
//! use num_dual::DualSVec64;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -g, 0.0])]
//! #[statics(link(base), link(arm, mass = m, com = [0.0, l, 0.0]))]
//! #[statics(joint(q, revolute, parent = base, child = arm, axis = z))]
//! #[statics(frame(anchor, link = base, xyz = [0.0, a, 0.0]), frame(hook, link = arm, xyz = [0.0, b, 0.0]))]
//! #[statics(spring(lift, between = [anchor, hook], stiffness = k, rest_length = l0))]
//! struct Pendulum<T> { m: T, l: T, g: T, a: T, b: T, k: T, l0: T }
//!
//! // θ = (a, l0): the anchor height and the rest length.
//! let residual = |th: &SVector<f64, 2>, q: &SVector<f64, 1>| {
//!     let d = |j: usize| DualSVec64::<2>::from_re(th[j]).derivative(j);
//!     let c = DualSVec64::<2>::from_re;
//!     let p = Pendulum { m: c(2.0), l: c(0.5), g: c(9.81), a: d(0), b: c(0.6), k: c(150.0), l0: d(1) };
//!     let tau = p.gravity_torque(&q.map(c));
//!     let jac = SMatrix::<f64, 1, 2>::from_fn(|i, j| tau[i].eps.unwrap_generic(U2, U1)[j]);
//!     (tau.map(|t| t.re), jac)
//! };
//! let r = balance_nonlinear(&poses, &SVector::<f64, 2>::new(1.0, 0.1), residual, &options)?;
//! // a = m g l / (k b) = 0.109, l0 = 0 (exact balance), in 11 iterations.
//! ```
//!
//! The iteration works in the scaled parameters `u = θ/s`. Each evaluation streams the rows
//! of the scaled weighted Jacobian `A = W (∂τ/∂θ) S` and the residual `r = W τ` through the
//! same Givens QR as the linear design (`R`, `z` with `Aᵀr = −Rᵀz`), without allocation. One
//! SVD `R = U Σ Vᵀ` per iteration gives, for every damping `μ` tried, the Levenberg–Marquardt
//! step and its predicted decrease
//!
//! ```text
//! δ(μ) = Σ_{i<rank} vᵢ σᵢ cᵢ / (σᵢ² + μ),     ΔF_pred = Σ_{i<rank} cᵢ² σᵢ² (σᵢ² + 2μ) / (2 (σᵢ² + μ)²),
//! ```
//!
//! `c = Uᵀz` — the minimiser of `‖A δ + r‖² + μ ‖δ‖²` in the identifiable directions (singular
//! values above `max(rows, P) · ε · σ₀`, or `rank_tolerance`). A step is accepted when the gain
//! ratio `ρ = ΔF / ΔF_pred` is positive, and the damping adapts (Nielsen):
//! `μ ← μ · max(1/3, 1 − (2ρ − 1)³)` after an accepted step, `μ ← μ ν`, `ν ← 2ν` after a
//! rejected one (`μ₀ = initial_damping · σ₀²`, never below `(ε σ₀)²`). A trial that evaluates
//! to non-finite values is rejected like one that increases `F`.
//!
//! When only a combination of parameters matters (an anchor height `a` and an offset `b`
//! entering as `a b`), the Jacobian is rank deficient at every point: the steps have no
//! component along the trailing singular vectors, so the iteration neither drifts nor
//! diverges along the unseen direction, and the report gives `rank < P` and that direction.
//!
//! It stops, reporting which test passed ([`Convergence`]), when every weighted torque is zero;
//! when the residual is orthogonal to the Jacobian (`max_j |aⱼᵀr| / (‖aⱼ‖‖r‖) ≤
//! gradient_tolerance`, scale-free); when an accepted step changed `F` by at most
//! `decrease_tolerance · F`, as predicted; or when a step is below `step_tolerance` relative to
//! `‖u‖` (the usual end of a problem balanced exactly, whose residual reaches the rounding
//! floor). It fails with [`BalanceError::Stalled`] when `max_rejections` damping increases
//! give no decrease (typically a Jacobian that is not the derivative of the torque) and with
//! [`BalanceError::NotConverged`] when `max_iterations` steps do not suffice.
//!
//! ```
//! use statics_runtime::balance::{balance_nonlinear, NonlinearBalanceOptions};
//! use statics_runtime::nalgebra::{SMatrix, SVector, Vector1};
//!
//! // The pendulum with a zero-length spring (k = 400 N/m) from height a above the pivot to
//! // b = 0.2 m along the link: τ = −m g l sin q + k a b sin q, ∂τ/∂a = k b sin q.
//! let (m, g, l, k, b) = (2.0, 9.81, 0.5, 400.0, 0.2);
//! let residual = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
//!     let s = q[0].sin();
//!     let tau = Vector1::new(-m * g * l * s + k * th[0] * b * s);
//!     (tau, SMatrix::<f64, 1, 1>::new(k * b * s))
//! };
//! let poses: Vec<Vector1<f64>> = (0..50)
//!     .map(|i| Vector1::new(-3.1 + 6.2 * i as f64 / 49.0))
//!     .collect();
//! let start = SVector::<f64, 1>::new(0.05);
//! let r = balance_nonlinear(&poses, &start, residual, &NonlinearBalanceOptions::default())
//!     .unwrap();
//! let a = m * g * l / (k * b);
//! assert!((r.theta[0] - a).abs() < 1e-12 * a);
//! assert!(r.final_rms < 1e-12 * r.initial_rms);
//! ```

mod accumulate;
mod error;
mod linear;
mod nonlinear;

pub use error::BalanceError;
pub use linear::{balance_linear, LinearBalance, LinearBalanceOptions};
pub use nonlinear::{balance_nonlinear, Convergence, NonlinearBalance, NonlinearBalanceOptions};
