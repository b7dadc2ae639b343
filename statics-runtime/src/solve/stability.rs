//! Stability of a static equilibrium: the second-order test of the total potential on the
//! tangent space of the constraints.
//!
//! # Convention
//!
//! With constant actuator torques `τ_a` and constant world wrenches `wᵢ = [fᵢ; mᵢ]` (exerted by
//! the robot, as everywhere in the crate), the total potential and the Lagrangian are
//!
//! ```text
//! Π(q) = V(q) + Σᵢ fᵢ·pᵢ(q) − τ_aᵀq,        ℒ(q, λ) = Π(q) + λᵀφ(q),
//! ```
//!
//! with `V` the robot's whole potential (`gravity_torque = ∂V/∂q` and `gravity_stiffness = ∇²V`,
//! springs included when the robot has them) and `pᵢ` the origin of wrench site `i`. Then
//! `∂ℒ/∂q = 0` is the equilibrium relation `τ_a = g + Σ Jᵢᵀwᵢ + J_φᵀλ` (`λ` the force the robot
//! exerts on the constraint), and the Hessian of `ℒ` in `q` at fixed `λ` is
//!
//! ```text
//! H = gravity_stiffness(q) + wrench_stiffness(q, w) + constraint_curvature(q, λ),
//! ```
//!
//! exactly the matrix of the Newton step of [`equilibrium()`](super::equilibrium()). The
//! admissible first-order displacements form the tangent space `T = ker J_φ(q)`; with `Z` an
//! orthonormal basis of `T` (`d = n − rank J_φ` columns) the test matrix is the reduced Hessian
//!
//! ```text
//! M = Zᵀ H_s Z   (d × d),      H_s = ½ (H + Hᵀ),
//! ```
//!
//! whose smallest eigenvalue `μ_min` gives the verdict, with `τ` the critical tolerance:
//!
//! | [`Verdict`] | when | meaning |
//! |---|---|---|
//! | `Stable` | `μ_min > τ` | every admissible displacement raises `Π` to second order: a strict local minimum of `Π` on `φ = 0` |
//! | `Stable` | `d = 0` | the constraints leave no admissible motion (a rigid structure): there is nothing to be unstable in, and there is no eigenvalue (`None`) |
//! | `Unstable` | `μ_min < −τ` | moving along the reported mode lowers `Π` to second order |
//! | `Critical` | `−τ ≤ μ_min ≤ τ` | the second-order test is inconclusive: neutral along the mode (a mechanism with constant potential), or decided by higher-order terms |
//!
//! `τ` is [`StabilityOptions::critical_tolerance`] when given, else `1e-9 · max(S,
//! f64::MIN_POSITIVE)` with `S` the size of the terms that make `H`:
//! `S = max(‖∇²V_weight‖_F + ‖∇²V_springs‖_F + ‖wrench_stiffness‖_F + ‖Σλᵢ∇²φᵢ‖_F, ‖H‖_F)`
//! (`∇²V_weight = gravity_stiffness − spring_stiffness`). Measured against the terms rather than
//! their sum, a spring that cancels the weight exactly (a torsion spring with `k = m g l` on an
//! inverted pendulum, a gravity balancer) leaves a reduced Hessian of rounding size and is
//! `Critical`, whatever the sign of the rounding; the floor keeps `τ > 0`, so `H = 0` is
//! `Critical`, not `Stable`.
//!
//! A world **moment** is not conservative in general (a constant moment on a body whose rotation
//! axes turn with `q` does work that depends on the path): then `wrench_stiffness` and `H` are
//! not symmetric, and no `Π` exists. The test uses the symmetric part `H_s`, i.e. the sign of the
//! second-order work `tᵀ H t = tᵀ H_s t` of every admissible displacement `t` (Hill's criterion),
//! and reports the asymmetry `‖H − Hᵀ‖_F / 2` ([`StabilityReport::asymmetry`]). When it is not
//! negligible, `Stable` excludes static divergence under these loads but not flutter, which is a
//! dynamic question outside statics. With forces only, `H` is symmetric and `Π` is the potential
//! written above.
//!
//! The function does **not** check that `(q, λ)` is an equilibrium: it evaluates the second-order
//! form of `ℒ(·, λ)` at `q` for whatever `λ` it is given. Pass an equilibrium (from
//! [`equilibrium()`](super::equilibrium()), whose report carries this analysis, or from
//! [`multipliers()`](super::multipliers()) at a balanced `q`) for the verdict to mean stability.
//! Every row of `φ` is taken as active at `q` (`φ(q) = 0`).
//!
//! # Unilateral contacts
//!
//! A unilateral row (`R::UNILATERAL[i]`; `φᵢ` is a penetration depth, so the contact holds
//! `φᵢ ≤ 0` with `λᵢ ≥ 0`) whose multiplier is **on the boundary**, `|λᵢ| ≤ boundary_tolerance`,
//! carries no load and may open (move along `J_φ,ᵢ t < 0`) at no first-order cost. The true
//! second-order test is then over the critical cone
//!
//! ```text
//! C = { t : J_φ,ⱼ t = 0 for every row j not on the boundary,
//!           J_φ,ᵢ t ≤ 0 for every boundary row i },
//! ```
//!
//! which lies between the tangent space with every row held, `T = ker J_φ`, and the released
//! tangent space `T_r = { t : J_φ,ⱼ t = 0 for the rows j not on the boundary }`: `T ⊂ C ⊂ T_r`.
//!
//! - [`StabilityReport::verdict`] holds every row (as if bilateral): the test on `T`. `Unstable`
//!   there is unstable with the contacts too (`T ⊂ C`); `Stable` there is only necessary when a
//!   contact is on the boundary, since opening it may lower `Π`.
//! - [`StabilityReport::boundary_contacts`] flags the unilateral rows on the boundary.
//! - [`StabilityReport::released`] is the same test on `T_r` (the boundary rows removed from
//!   `J_φ` before its nullspace is taken), `None` when no row is on the boundary. `Stable` there
//!   is sufficient for a strict minimum on `C`. With exactly one boundary row it is also the
//!   verdict on `C` itself: `T_r = C ∪ (−C)` and a quadratic form is even. With two or more,
//!   `Unstable` or `Critical` there is inconclusive (the descending directions may all point into
//!   a surface; positivity on a polyhedral cone is not an eigenvalue problem).
//!
//! A unilateral row that is separated at `q` (`φᵢ < 0`) must have `λᵢ = 0`, so it is flagged and
//! released, which is right: it does not constrain small motions. Contacts that **pull**
//! (`λᵢ < −boundary_tolerance`) are not this module's concern: they are held like bilateral rows
//! here, and such a `(q, λ)` is not an equilibrium of the unilateral system at all; find them
//! with [`check_unilateral`](super::check_unilateral) or
//! [`unilateral_violations`](super::unilateral_violations).
//!
//! # Method
//!
//! nalgebra's `SymmetricEigen` needs `DimSub<U1>` bounds that generic const-size code cannot
//! state (the [`svd`](mod@super::svd) module explains the same for its SVD), and the matrix to
//! decompose is `d × d` with `d` known only at run time. So the eigenvalues come from the crate's
//! own allocation-free [`svd()`], on an `n × n` array that holds `M`:
//!
//! 1. `J_φᵀ = U Σ Vᵀ` ([`svd()`], full factors); numerical rank `p` = the singular values above
//!    [`StabilityOptions::rank_tolerance`] (default `max(n, k) · ε · σ_max`, the rank rule of the
//!    other solvers); `Z` = columns `p..n` of `U`, `d = n − p`.
//! 2. Scale by `s = max |Hᵢⱼ|` (1 when `H = 0`), so nothing overflows and the padding below has
//!    the units of `H`: `S = H_s / s`, and the shift `c = ‖S‖_F`, which bounds every eigenvalue
//!    of `Zᵀ S Z` in magnitude.
//! 3. `B = [Zᵀ S Z + c I_d, 0; 0, (3c + 1) I_{n−d}]`: the tangent block is symmetric positive
//!    semidefinite with its eigenvalues in `[0, 2c]`, and the unused `n − d` diagonal entries are
//!    padded with `3c + 1`, above all of them.
//! 4. The SVD of a symmetric positive semidefinite matrix is its eigendecomposition
//!    (`B = V Σ Vᵀ`). Without the shift the SVD of the indefinite `M` would give only `|μ|`,
//!    losing the sign that is the whole question. The `d` smallest singular values therefore
//!    belong to the tangent block: `μⱼ = s (σ_{n−1−j} − c)`, ascending in `j`, and the right
//!    singular vector of the smallest, mapped back by `Z`, is the mode. The one-sided Jacobi
//!    iteration never rotates a tangent column with a padding column (they are exactly
//!    orthogonal), so the padding stays exact and the mode has no component outside `T` beyond
//!    rounding in `Z`.
//!
//! Each `μⱼ` is accurate to a small multiple of `ε · s (3c + 1) ≤ 4 ε ‖H‖_F` in absolute terms
//! (`s c ≤ ‖H‖_F` and `s ≤ ‖H‖_F`), far below the default critical tolerance. The cost is two SVDs (of `J_φᵀ` and of `B`), and two
//! more for the released test when a contact is on the boundary.

use super::error::SolveError;
use super::num::{abs, check_eval, check_input, check_wrenches, finite};
use super::svd::svd;
use crate::{ConstrainedStatics, Wrench};
use nalgebra::{SMatrix, SVector};

/// The outcome of the second-order test (see the [module docs](self) for what each means).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// The reduced Hessian is positive definite beyond the tolerance (`μ_min > τ`), or there is
    /// no admissible motion at all (`d = 0`).
    Stable,
    /// The reduced Hessian has an eigenvalue below `−τ`.
    Unstable,
    /// The smallest eigenvalue is within the tolerance of zero (`|μ_min| ≤ τ`): second order
    /// does not decide.
    Critical,
}

/// Tolerances of [`stability()`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StabilityOptions {
    /// `τ`: an eigenvalue `|μ| ≤ τ` is `Critical`. `None` (the default) uses `1e-9` times the
    /// size of the terms of the Hessian of the Lagrangian (see the [module docs](self)).
    pub critical_tolerance: Option<f64>,
    /// Singular values of `J_φ` at or below this count as zero when the tangent space is taken.
    /// `None` (the default) uses `max(n, k) · ε · σ_max(J_φ)`.
    pub rank_tolerance: Option<f64>,
    /// A unilateral row with `|λᵢ| ≤ boundary_tolerance` is on the boundary (it carries no load
    /// and may open). Absolute, in the units of `λ` (newtons for a contact); default `1e-9`.
    pub boundary_tolerance: f64,
}

impl Default for StabilityOptions {
    fn default() -> Self {
        StabilityOptions {
            critical_tolerance: None,
            rank_tolerance: None,
            boundary_tolerance: 1e-9,
        }
    }
}

impl StabilityOptions {
    fn validate(&self) -> Result<(), SolveError> {
        let ok = |t: f64| t.is_finite() && t >= 0.0;
        if matches!(self.critical_tolerance, Some(t) if !ok(t)) {
            return Err(SolveError::InvalidOption {
                what: "critical_tolerance must be finite and >= 0",
            });
        }
        if matches!(self.rank_tolerance, Some(t) if !ok(t)) {
            return Err(SolveError::InvalidOption {
                what: "rank_tolerance must be finite and >= 0",
            });
        }
        if !ok(self.boundary_tolerance) {
            return Err(SolveError::InvalidOption {
                what: "boundary_tolerance must be finite and >= 0",
            });
        }
        Ok(())
    }
}

/// The second-order analysis of a configuration and its multipliers, from [`stability()`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StabilityReport<const N: usize, const K: usize> {
    /// The verdict with every constraint row held (as if bilateral): the test on
    /// `T = ker J_φ`.
    pub verdict: Verdict,
    /// `μ_min`, the smallest eigenvalue of the reduced Hessian `Zᵀ H_s Z`; `None` when
    /// `tangent_dimension = 0`.
    pub smallest_eigenvalue: Option<f64>,
    /// The unit eigenvector of `μ_min` in joint coordinates (`Z y`, inside `T`, so
    /// `J_φ mode ≈ 0`), signed so that its entry of largest magnitude (the first such) is
    /// positive; `None` when `tangent_dimension = 0`. Moving along it lowers `Π` fastest (or
    /// raises it slowest).
    pub mode: Option<SVector<f64, N>>,
    /// The eigenvalues of the reduced Hessian, ascending, in the first `tangent_dimension`
    /// entries; the other entries are zero padding ([`eigenvalues()`](Self::eigenvalues())
    /// gives the real ones).
    pub eigenvalues: SVector<f64, N>,
    /// `d = n − rank J_φ`, the dimension of the tangent space (`n` without constraints).
    pub tangent_dimension: usize,
    /// The critical tolerance `τ` the eigenvalues were compared with.
    pub tolerance: f64,
    /// `‖H − Hᵀ‖_F / 2`, the size of the non-conservative part of the Hessian (zero with
    /// forces only; see the [module docs](self)).
    pub asymmetry: f64,
    /// For each row, `true` when it is unilateral and `|λᵢ| ≤ boundary_tolerance`.
    pub boundary_contacts: [bool; K],
    /// The verdict and `μ_min` with the boundary rows released (removed from `J_φ`): sufficient
    /// for stability on the critical cone, and exact with one boundary row (see the
    /// [module docs](self)). `None` when no row is on the boundary.
    pub released: Option<(Verdict, Option<f64>)>,
}

impl<const N: usize, const K: usize> StabilityReport<N, K> {
    /// The `tangent_dimension` eigenvalues of the reduced Hessian, ascending (the field
    /// `eigenvalues` without its zero padding; empty for a rigid structure).
    pub fn eigenvalues(&self) -> &[f64] {
        &self.eigenvalues.as_slice()[..self.tangent_dimension.min(N)]
    }
}

/// The stability of the equilibrium `(q, λ)` under constant actuator torques and the constant
/// world wrenches `wrenches`, from the reduced Hessian of the Lagrangian (see the
/// [module docs](self) for the convention, the unilateral cases and the method).
///
/// `τ_a` does not enter: it is constant, so it adds nothing to the Hessian.
///
/// # Example
///
/// A bead of mass `m` on a circular wire `x² + y² = R²` under gravity along `−y` (`q = (x, y)`,
/// two prismatic joints). The balance `J_φᵀλ = −g` gives `λ = ±m g / (2R)` at the bottom and the
/// top, and the reduced Hessian `2λ` is `±m g / R`:
///
/// ```
/// # use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
/// # use statics_runtime::{ConstrainedStatics, FrameId, JointLimits, Wrench};
/// # struct Bead { m: f64, r: f64 }
/// # const G: f64 = 9.81;
/// # impl ConstrainedStatics<2, 1, 0> for Bead {
/// #     const JOINT_NAMES: [&'static str; 2] = ["x", "y"];
/// #     const JOINT_LIMITS: [JointLimits; 2] = [JointLimits::UNBOUNDED; 2];
/// #     const FRAME_NAMES: &'static [&'static str] = &["bead"];
/// #     const CONSTRAINT_NAMES: [&'static str; 1] = ["wire"];
/// #     const UNILATERAL: [bool; 1] = [false];
/// #     const WRENCH_FRAMES: [&'static str; 0] = [];
/// #     fn frame(name: &str) -> Option<FrameId<Self>> {
/// #         (name == "bead").then(|| FrameId::__new(0))
/// #     }
/// #     fn potential(&self, q: &SVector<f64, 2>) -> f64 { self.m * G * q[1] }
/// #     fn gravity_torque(&self, _q: &SVector<f64, 2>) -> SVector<f64, 2> {
/// #         SVector::from([0.0, self.m * G])
/// #     }
/// #     fn gravity_stiffness(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
/// #         SMatrix::zeros()
/// #     }
/// #     fn frame_position(&self, _f: FrameId<Self>, q: &SVector<f64, 2>) -> Vector3<f64> {
/// #         Vector3::new(q[0], q[1], 0.0)
/// #     }
/// #     fn frame_rotation(&self, _f: FrameId<Self>, _q: &SVector<f64, 2>) -> Matrix3<f64> {
/// #         Matrix3::identity()
/// #     }
/// #     fn frame_jacobian(&self, _f: FrameId<Self>, _q: &SVector<f64, 2>) -> SMatrix<f64, 6, 2> {
/// #         SMatrix::<f64, 6, 2>::identity()
/// #     }
/// #     fn constraints(&self, q: &SVector<f64, 2>) -> SVector<f64, 1> {
/// #         SVector::from([q.norm_squared() - self.r * self.r])
/// #     }
/// #     fn contact_normals(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 3, 1> {
/// #         SMatrix::zeros()
/// #     }
/// #     fn constraint_jacobian(&self, q: &SVector<f64, 2>) -> SMatrix<f64, 1, 2> {
/// #         (q * 2.0).transpose()
/// #     }
/// #     fn constraint_curvature(&self, _q: &SVector<f64, 2>, l: &SVector<f64, 1>)
/// #         -> SMatrix<f64, 2, 2> {
/// #         SMatrix::<f64, 2, 2>::identity() * (2.0 * l[0])
/// #     }
/// #     fn wrench_torque(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SVector<f64, 2> {
/// #         SVector::zeros()
/// #     }
/// #     fn wrench_stiffness(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SMatrix<f64, 2, 2> {
/// #         SMatrix::zeros()
/// #     }
/// #     fn actuator_torque(&self, q: &SVector<f64, 2>, _w: &[Wrench; 0], l: &SVector<f64, 1>)
/// #         -> SVector<f64, 2> {
/// #         self.gravity_torque(q) + self.constraint_jacobian(q).transpose() * l
/// #     }
/// # }
/// use nalgebra::{Vector1, Vector2};
/// use statics_runtime::solve::{stability, StabilityOptions, Verdict};
///
/// let bead = Bead { m: 0.5, r: 0.2 };
/// let weight = bead.m * 9.81;
/// let options = StabilityOptions::default();
///
/// let bottom = Vector2::new(0.0, -bead.r);
/// let lambda = Vector1::new(weight / (2.0 * bead.r));
/// let rep = stability(&bead, &bottom, &[], &lambda, &options).unwrap();
/// assert_eq!((rep.verdict, rep.tangent_dimension), (Verdict::Stable, 1));
/// let mu = rep.smallest_eigenvalue.unwrap();
/// assert!((mu - weight / bead.r).abs() < 1e-12); // N/m: m g / R
/// assert!((rep.mode.unwrap() - Vector2::new(1.0, 0.0)).norm() < 1e-12); // along the wire
///
/// let top = Vector2::new(0.0, bead.r);
/// let rep = stability(&bead, &top, &[], &(-lambda), &options).unwrap();
/// assert_eq!(rep.verdict, Verdict::Unstable);
/// assert!((rep.smallest_eigenvalue.unwrap() + weight / bead.r).abs() < 1e-12);
/// assert_eq!((rep.asymmetry, rep.released), (0.0, None));
/// ```
///
/// # Errors
/// [`SolveError::NonFiniteInput`] for non-finite `q`, `lambda` or wrenches;
/// [`SolveError::NonFiniteEvaluation`] when the robot's stiffnesses or constraint Jacobian are
/// non-finite at `q`; [`SolveError::InvalidOption`] for a negative or non-finite tolerance;
/// [`SolveError::NotConverged`] if an SVD does not converge (not observed in practice).
pub fn stability<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    lambda: &SVector<f64, K>,
    options: &StabilityOptions,
) -> Result<StabilityReport<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    options.validate()?;
    check_input(q, "q")?;
    check_wrenches(wrenches)?;
    check_input(lambda, "lambda")?;
    let potential = robot.gravity_stiffness(q);
    let springs = robot.spring_stiffness(q);
    let loads = robot.wrench_stiffness(q, wrenches);
    let curvature = robot.constraint_curvature(q, lambda);
    let h = potential + loads + curvature;
    check_eval(&h, "stiffness (gravity, wrench or constraint curvature)")?;
    check_eval(&springs, "spring_stiffness")?;
    // The size of the terms that add up to H: a spring that cancels the weight exactly gives
    // a reduced Hessian of rounding size, which this scale calls critical.
    let terms = term_size(&[potential - springs, springs, loads, curvature]);
    let jphi = robot.constraint_jacobian(q);
    check_eval(&jphi, "constraint_jacobian")?;

    let hessian = ScaledHessian::new(&h);
    let tolerance = options
        .critical_tolerance
        .unwrap_or(1e-9 * terms.max(hessian.norm).max(f64::MIN_POSITIVE));
    let held = tangent_spectrum(&hessian, &jphi, options.rank_tolerance)?;
    let smallest = held.smallest();

    let mut boundary_contacts = [false; K];
    for (i, flag) in boundary_contacts.iter_mut().enumerate() {
        *flag = R::UNILATERAL[i] && abs(lambda[i]) <= options.boundary_tolerance;
    }
    let released = if boundary_contacts.iter().any(|&b| b) {
        let mut kept = jphi;
        for (i, &b) in boundary_contacts.iter().enumerate() {
            if b {
                kept.row_mut(i).fill(0.0);
            }
        }
        let free = tangent_spectrum(&hessian, &kept, options.rank_tolerance)?;
        let mu = free.smallest();
        Some((classify(mu, tolerance), mu))
    } else {
        None
    };

    Ok(StabilityReport {
        verdict: classify(smallest, tolerance),
        smallest_eigenvalue: smallest,
        mode: held.mode,
        eigenvalues: held.eigenvalues,
        tangent_dimension: held.dimension,
        tolerance,
        asymmetry: hessian.asymmetry,
        boundary_contacts,
        released,
    })
}

/// `Σ ‖Xᵢ‖_F`, each norm taken after scaling by the largest entry of all (no overflow of the
/// squares for entries near `1e300`).
fn term_size<const N: usize>(terms: &[SMatrix<f64, N, N>]) -> f64 {
    let big = terms
        .iter()
        .flat_map(|t| t.iter())
        .fold(0.0_f64, |m, x| m.max(abs(*x)));
    if big == 0.0 {
        return 0.0;
    }
    big * terms.iter().map(|t| (t / big).norm()).sum::<f64>()
}

/// `Stable` for no eigenvalue or `μ > τ`, `Unstable` for `μ < −τ`, else `Critical`.
fn classify(smallest: Option<f64>, tolerance: f64) -> Verdict {
    match smallest {
        None => Verdict::Stable,
        Some(mu) if mu > tolerance => Verdict::Stable,
        Some(mu) if mu < -tolerance => Verdict::Unstable,
        Some(_) => Verdict::Critical,
    }
}

/// The symmetric part of `H`, scaled by `s = max |Hᵢⱼ|`, with the figures of `H` the report needs.
struct ScaledHessian<const N: usize> {
    /// `½ (H + Hᵀ) / s`.
    sym: SMatrix<f64, N, N>,
    /// `s` (1 when `H = 0`).
    scale: f64,
    /// `c = ‖½ (H + Hᵀ) / s‖_F`.
    shift: f64,
    /// `‖H‖_F`.
    norm: f64,
    /// `‖H − Hᵀ‖_F / 2`.
    asymmetry: f64,
}

impl<const N: usize> ScaledHessian<N> {
    fn new(h: &SMatrix<f64, N, N>) -> Self {
        let big = h.iter().fold(0.0_f64, |m, x| m.max(abs(*x)));
        let scale = if big > 0.0 { big } else { 1.0 };
        let hs = h / scale;
        let ht = hs.transpose();
        let sym = (hs + ht) * 0.5;
        ScaledHessian {
            shift: sym.norm(),
            norm: scale * hs.norm(),
            asymmetry: scale * (hs - ht).norm() * 0.5,
            sym,
            scale,
        }
    }
}

/// The spectrum of the reduced Hessian on one tangent space.
struct Spectrum<const N: usize> {
    /// `d`.
    dimension: usize,
    /// Ascending eigenvalues in the first `d` entries, zeros after.
    eigenvalues: SVector<f64, N>,
    /// Unit eigenvector of the smallest, in joint coordinates (`None` when `d = 0`).
    mode: Option<SVector<f64, N>>,
}

impl<const N: usize> Spectrum<N> {
    fn smallest(&self) -> Option<f64> {
        (self.dimension > 0).then(|| self.eigenvalues[0])
    }
}

/// Eigenvalues of `Zᵀ H_s Z` on `ker jphi` by the shifted, padded SVD (module docs, Method).
fn tangent_spectrum<const N: usize, const K: usize>(
    hessian: &ScaledHessian<N>,
    jphi: &SMatrix<f64, K, N>,
    rank_tolerance: Option<f64>,
) -> Result<Spectrum<N>, SolveError> {
    let a = svd(&jphi.transpose())?;
    let tol = rank_tolerance.unwrap_or_else(|| a.default_tolerance());
    let rank = a.rank(tol).min(N);
    let d = N - rank;
    let mut out = Spectrum {
        dimension: d,
        eigenvalues: SVector::zeros(),
        mode: None,
    };
    if d == 0 {
        return Ok(out);
    }
    // Z in the first d columns, zero after: Zᵀ S Z is then zero outside its leading d × d block.
    let mut z = SMatrix::<f64, N, N>::zeros();
    for j in 0..d {
        z.set_column(j, &a.u.column(rank + j));
    }
    let m = z.transpose() * hessian.sym * z;
    let c = hessian.shift;
    let mut b = SMatrix::<f64, N, N>::zeros();
    for i in 0..d {
        for j in 0..d {
            // Symmetric to the last bit, so the SVD's right vectors are eigenvectors.
            b[(i, j)] = 0.5 * (m[(i, j)] + m[(j, i)]);
        }
        b[(i, i)] += c;
    }
    for i in d..N {
        b[(i, i)] = 3.0 * c + 1.0;
    }
    let e = svd(&b)?;
    for j in 0..d {
        out.eigenvalues[j] = hessian.scale * (e.singular_values[N - 1 - j] - c);
    }
    // Tangent coordinates of the smallest eigenvalue's vector (its padding entries are zero).
    let mut mode = SVector::<f64, N>::zeros();
    for j in 0..d {
        mode += z.column(j) * e.v[(j, N - 1)];
    }
    let n = mode.norm();
    if n > 0.0 && finite(&mode) {
        mode /= n;
    } else {
        // Unreachable: that column of the orthogonal V lives in the tangent block.
        mode = z.column(0).into_owned();
    }
    let lead = mode.iter().fold(
        0.0_f64,
        |best, x| {
            if abs(*x) > abs(best) {
                *x
            } else {
                best
            }
        },
    );
    if lead < 0.0 {
        mode = -mode;
    }
    out.mode = Some(mode);
    Ok(out)
}
