//! Identification of mass parameters from static measurements: least-squares base parameters
//! with their standard deviations, the mass and centre of mass of a payload, and the choice of
//! poses that identify them well.
//!
//! | question | function |
//! |---|---|
//! | which mass parameters explain the torques measured at rest? | [`identify`], [`identify_with_known`] |
//! | what does the tool carry (mass, centre of mass)? | [`identify_payload`] |
//! | at which poses should I measure? | [`select_poses`], [`select_poses_with_options`] |
//!
//! All routines take closures or a robot, work on fixed-size matrices, allocate nothing
//! (`no_std`), and return `Result<_, `[`IdentifyError`]`>`.
//!
//! # Model
//!
//! The weight torque is linear in the mass parameters: `g(q) = Y(q) π`, with
//! `π = (m, m·cx, m·cy, m·cz)` per link (mass and first moments in the link's frame). Only
//! combinations of `π` change `g` — a link that never moves is invisible, a link's mass acts
//! like first moments of its parent — so identification is of the **base parameters**
//! `π_b` with the base regressor `Y_b(q)` (`N × B`, full column rank over generic poses),
//! `g(q) = Y_b(q) π_b`. A derived robot writes them: `base_regressor(q)`,
//! `BASE_PARAMETERS` (the names, in column order) and `base_parameter_map()` (`π_b = M π`).
//! Here the regressor is any closure `q ↦ Y_b(q)`.
//!
//! The torque `τ` is the library's: the **holding torque the actuators supply**,
//! `τ_a = g(q) + Σ Jᵢᵀ wᵢ + J_φᵀ λ` (wrenches exerted by the robot), so at rest and without
//! contacts `τ = g(q)`. Measured motor torques (after the gear ratios) are in this
//! convention; a sensor that reads the torque the links exert on the joint is its negative.
//!
//! The samples are `K` static poses with their measured torques, `(q_k, τ_k)`, and the model is
//!
//! ```text
//! τ_k = τ_known(q_k) + Y_b(q_k) π + ε_k,     E ε = 0,   Var ε_k,i = σ² / wᵢ²,
//! ```
//!
//! independent across poses and joints, with per-joint weights `wᵢ` (default 1; `wᵢ = 1/σᵢ`
//! with the noise level `σᵢ` of joint `i` gives `σ² = 1`; `wᵢ = 0` leaves joint `i` out) and a
//! known part `τ_known` ([`identify_with_known`]; zero for [`identify`]) — the springs of a
//! derived robot (its regressor is of the weight alone), a tool of known mass, a sensor
//! offset. The model is static: at rest, joint friction makes the measured torque anywhere in
//! a band around `g(q)`; reach each pose from both sides and average, or count the friction
//! in the noise.
//!
//! ## Example: a planar 2R arm
//!
//! Joints about `z`, gravity `g` along `−y`, link angles `θ₁ = q₁`, `θ₂ = q₁ + q₂`, link 1 of
//! length `l₁`, centres of mass `(cxₖ, cyₖ)` in the link frames. The potential is
//!
//! ```text
//! V = g [(m₁cx₁ + m₂l₁) sin θ₁ + m₁cy₁ cos θ₁ + m₂cx₂ sin θ₂ + m₂cy₂ cos θ₂],
//! ```
//!
//! so there are four base parameters `π = (m₁cx₁ + m₂l₁, m₁cy₁, m₂cx₂, m₂cy₂)` (`m₁`, `m₂`
//! alone are not identifiable from static torques: `m₂` only enters with `l₁` next to `m₁cx₁`,
//! `m₁` not at all), and `τ = ∂V/∂q = Y(q) π` with
//!
//! ```text
//! Y(q) = g [ cos θ₁  −sin θ₁  cos θ₂  −sin θ₂ ]
//!          [   0        0     cos θ₂  −sin θ₂ ].
//! ```
//!
//! ```
//! use statics_runtime::identify::{identify, IdentifyOptions};
//! use statics_runtime::nalgebra::{SMatrix, Vector2, Vector4};
//!
//! let g = 9.81;
//! let regressor = |q: &Vector2<f64>| {
//!     let (s1, c1) = q[0].sin_cos();
//!     let (s2, c2) = (q[0] + q[1]).sin_cos();
//!     SMatrix::<f64, 2, 4>::new(g * c1, -g * s1, g * c2, -g * s2, 0.0, 0.0, g * c2, -g * s2)
//! };
//! // m₁ = 2 kg, l₁ = 1 m, c₁ = (0.45, 0.02) m, m₂ = 1 kg, c₂ = (0.3, −0.01) m.
//! let truth = Vector4::new(2.0 * 0.45 + 1.0, 2.0 * 0.02, 0.3, -0.01);
//! // Twelve poses; the torques a little noisy (±1 mN·m, a fixed pattern here).
//! let samples: Vec<_> = (0..12)
//!     .map(|k| {
//!         let q = Vector2::new(-1.2 + 0.2 * k as f64, 2.0 - 0.35 * k as f64);
//!         let wiggle = if k % 2 == 0 { 1e-3 } else { -1e-3 };
//!         (q, regressor(&q) * truth + Vector2::new(wiggle, -wiggle))
//!     })
//!     .collect();
//! let fit = identify(&samples, regressor, &IdentifyOptions::default()).unwrap();
//! assert_eq!(fit.degrees_of_freedom, 24 - 4);
//! for j in 0..4 {
//!     assert!((fit.parameters[j] - truth[j]).abs() < 3.0 * fit.std_devs[j]);
//! }
//! assert!(fit.unweighted_residual_rms < 1e-3 && fit.condition_number < 10.0);
//!
//! // With the shoulder held at 0, m₁cy₁ (index 1) acts at zero lever arm: not excited.
//! let flat: Vec<_> = samples.iter().map(|(q, t)| (Vector2::new(0.0, q[1]), *t)).collect();
//! let err = identify(&flat, regressor, &IdentifyOptions::default()).unwrap_err();
//! assert!(matches!(
//!     err,
//!     statics_runtime::identify::IdentifyError::NotExcited { rank: 3, unexcited: 1, .. }
//! ));
//! ```
//!
//! # Estimate
//!
//! [`identify`] minimises the weighted sum of squares
//!
//! ```text
//! Σ_k Σ_{i: wᵢ>0} wᵢ² (τ_k,i − τ_known,i(q_k) − Y_b,i(q_k) π)²  =  ‖A u − y‖²,
//! ```
//!
//! in scaled parameters `u = S⁻¹ π` (`S = diag(scales)`, the parameters' units), where `A`
//! stacks the rows `wᵢ Y_b,i(q_k) S` and `y` the entries `wᵢ (τ_k − τ_known(q_k))ᵢ`:
//! `E = K · n_active` equations (`n_active` joints with `wᵢ > 0`) for `B` unknowns, so
//! `E < B` is [`IdentifyError::TooFewEquations`].
//!
//! 1. **Streaming QR.** The rows are rotated one at a time into `Qᵀ [A y] = [R z; 0 e]` by
//!    Givens rotations (the accumulator of [`balance_linear`](crate::balance::balance_linear)):
//!    `R` is `B × B` upper triangular and the storage is `B(B+1)/2 + B + 1` numbers whatever
//!    `K`. Rotations are orthogonal, so `R` has the singular values of `A` to working precision
//!    (the normal equations `AᵀA` would square the condition number).
//! 2. **Rank.** The crate's [`svd()`](crate::solve::svd()) of `R = U Σ Vᵀ` gives the singular
//!    values `σ₀ ≥ … ≥ σ_{B−1}` and right-singular vectors `V` of `A`. A singular value
//!    `σⱼ ≤ t · σ₀` is zero, with `t = rank_tolerance` or by default `max(E, B) · ε`. When the
//!    rank is below `B`, some combination `v_{B−1}` of the (scaled) parameters changes no
//!    stacked torque: [`IdentifyError::NotExcited`] reports the rank, the smallest singular
//!    value and `unexcited = argmax_j |(v_{B−1})ⱼ|`, the parameter that combination is mostly
//!    made of (with poses that keep a link at one angle to gravity, a first moment of that
//!    link).
//! 3. **Solve.** `u = V Σ⁻¹ Uᵀ z`, `π̂ = S u`, and the **condition number**
//!    `κ = σ₀ / σ_{B−1}` of the stacked weighted, scaled regressor: a relative error `δ` in the
//!    torques moves `π̂` by up to `κ δ` relatively. It depends on the poses (see
//!    [`select_poses`]) and on the units `S`.
//!
//! # Statistics
//!
//! The residuals `r_k = τ_k − τ_known(q_k) − Y_b(q_k) π̂` are evaluated in a second pass over
//! the samples (the regressor is called `2K` times). With `RSS_w = Σ (wᵢ r_k,i)²` and
//! `ν = E − B` degrees of freedom,
//!
//! ```text
//! σ̂² = RSS_w / ν,     C = (AᵀA)⁻¹ (in π's units) = S V Σ⁻² Vᵀ S,
//! Cov π̂ = σ̂² C,      std(π̂ⱼ) = √(σ̂² Cⱼⱼ),
//! ```
//!
//! `C` built from `R`'s SVD (no inverse formed, nothing allocated). For Gaussian noise,
//! `(π̂ⱼ − πⱼ)/std(π̂ⱼ)` is Student-t with `ν` degrees of freedom: within ±2 about 95 % of the
//! time once `ν ≳ 30`. With `ν = 0` (`E = B`, an exact fit) the noise cannot be estimated
//! and the variances are `+∞`; `C` is still exact, and with weights `1/σᵢ` from a known
//! noise model `C` itself is the covariance. A `σ̂²` far above 1 with such weights says the
//! model misses something (friction, a payload, a flexible joint) — the worst sample is
//! reported. These are the statistics of a correct model: they do not see a bias.
//!
//! # Payload
//!
//! [`identify_payload`] knows the robot's own parameters and fits a point mass `m` at offset
//! `c` (frame axes) from the origin `o(q)` of a frame with rotation `R(q)`: it sits at
//! `p = o + R c`. With gravity `γ` (world axes, e.g. `(0, 0, −9.81)`) its potential is
//! `V_p = −m γ·p`, so, in the library's convention `τ = ∂V/∂q`,
//!
//! ```text
//! τ_p = −J_pᵀ (m γ),     J_p = ∂p/∂q = J_lin − [R c]× J_ang
//! ```
//!
//! (`ṗ = v + ω × Rc`), the same as the wrench `Jᵀ w` of the weight `m γ` **applied to** the
//! robot at `p`: force `−m γ`, moment `Rc × (−m γ)` about `o`. Expanding,
//! `J_pᵀ γ = J_linᵀ γ + J_angᵀ (Rc × γ)` and `Rc × γ = −γ × Rc`, so `τ_p` is linear in the
//! four unknowns `(m, h = m c)`:
//!
//! ```text
//! τ_p = [ −J_linᵀ γ  |  J_angᵀ [γ]× R ] (m, h),
//! ```
//!
//! fitted as above to `τ_measured − g(q)` with `g = robot.gravity_torque(q)` (its weight and
//! springs). The report gives `m`, `h`, `c = h/m` (only when `m` is significantly non-zero)
//! and first-order standard deviations of `c` from the covariance of `(m, h)`. Exciting all
//! four needs the frame to tilt about more than one horizontal axis: a planar robot never sees
//! the offset along its joint axes, `hz` (reported as [`IdentifyError::NotExcited`] with
//! `unexcited = 3`): fit a planar robot's payload with [`identify_with_known`], the first
//! three columns of [`payload_regressor`] and `known = robot.gravity_torque`.
//!
//! # Pose selection
//!
//! How well the poses excite the parameters is `κ` of the stacked regressor: [`select_poses`]
//! chooses `count` of `M` candidate poses to make it small (the indices go to a slice the
//! caller gives, so nothing is allocated).
//!
//! 1. **Greedy forward selection.** Poses are added one at a time. While the stack is rank
//!    deficient (fewer than `B` singular values above the tolerance) the candidate chosen is
//!    the one that maximises the rank and then the log pseudo-determinant `Σ_{i<rank} ln σᵢ`
//!    (D-optimal: the volume of the excited directions); once the stack has full rank, the
//!    one that gives the smallest condition number.
//! 2. **Exchange.** Then sweeps over the chosen poses: for each, the unchosen candidate whose
//!    swap gives the best stack replaces it if that lowers `κ` (by more than a relative
//!    `10⁻⁹`, so rounding cannot cycle), until a sweep makes no swap or `max_sweeps` run out.
//!
//! The result is a local optimum (no single swap improves it); the exact optimum is a
//! combinatorial search. The report gives its `κ`, the greedy stage's, and `κ` of the naive
//! choice (the first `count` candidates) for comparison. The regressor is re-evaluated rather
//! than stored: about `count · M` calls for the greedy stage and `count · (count + M)` per
//! sweep.
//!
//! ```
//! use statics_runtime::identify::select_poses;
//! use statics_runtime::nalgebra::{SMatrix, Vector2};
//!
//! let regressor = |q: &Vector2<f64>| {
//!     let (s1, c1) = q[0].sin_cos();
//!     let (s2, c2) = (q[0] + q[1]).sin_cos();
//!     SMatrix::<f64, 2, 4>::new(c1, -s1, c2, -s2, 0.0, 0.0, c2, -s2)
//! };
//! // A 7 × 7 grid of candidates, listed shoulder-major: the first few barely move the shoulder.
//! let candidates: Vec<_> = (0..49)
//!     .map(|i| Vector2::new(-1.5 + 0.5 * (i / 7) as f64, -1.5 + 0.5 * (i % 7) as f64))
//!     .collect();
//! let mut chosen = [0usize; 4];
//! let s = select_poses(&candidates, regressor, 4, &mut chosen).unwrap();
//! assert!(s.condition_number < 3.0 && s.condition_number <= s.greedy_condition_number);
//! assert!(s.naive_condition_number > 100.0 * s.condition_number);
//! ```

mod error;
mod fit;
mod payload;
mod select;

pub use error::IdentifyError;
pub use fit::{identify, identify_with_known, Identification, IdentifyOptions, Sample};
pub use payload::{identify_payload, payload_regressor, PayloadEstimate, PayloadOptions};
pub use select::{select_poses, select_poses_with_options, PoseSelection, SelectionOptions};
