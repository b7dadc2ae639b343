//! Pose selection: the `count` candidate poses whose stacked regressor is best conditioned
//! (see the [module docs](super) for the method).

use super::fit::{add_rows, check_common, check_equations, spectrum, Spectrum};
use super::IdentifyError;
use crate::lsq::{finite, Triangle};
use nalgebra::{ComplexField, SMatrix, SVector};

/// Smallest change of `ln κ` (or of the log pseudo-determinant) that counts as an improvement
/// in the exchange pass, so that swaps that differ by rounding do not cycle.
const IMPROVEMENT: f64 = 1e-9;

/// Options of [`select_poses_with_options`] (and their defaults, which [`select_poses`]
/// uses).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SelectionOptions<const N: usize, const B: usize> {
    /// Joint weights, as in [`IdentifyOptions::weights`](super::IdentifyOptions::weights):
    /// use the ones the identification will use, so that the condition number minimised is
    /// the one it sees. Finite, `≥ 0`, at least one `> 0`; default all 1.
    pub weights: SVector<f64, N>,
    /// Parameter scales, as in [`IdentifyOptions::scales`](super::IdentifyOptions::scales)
    /// (the condition number depends on the parameters' units). Finite, `> 0`; default all 1.
    pub scales: SVector<f64, B>,
    /// Relative rank tolerance, as in
    /// [`IdentifyOptions::rank_tolerance`](super::IdentifyOptions::rank_tolerance): it decides
    /// when the greedy stage switches from the determinant to the condition number, and
    /// whether the final selection excites every parameter.
    pub rank_tolerance: Option<f64>,
    /// Budget of exchange sweeps (default 50; 0 keeps the greedy selection).
    pub max_sweeps: usize,
}

impl<const N: usize, const B: usize> Default for SelectionOptions<N, B> {
    fn default() -> Self {
        SelectionOptions {
            weights: SVector::repeat(1.0),
            scales: SVector::repeat(1.0),
            rank_tolerance: None,
            max_sweeps: 50,
        }
    }
}

impl<const N: usize, const B: usize> SelectionOptions<N, B> {
    /// Checks every option's range (and that there is at least one parameter, `B ≥ 1`).
    ///
    /// # Errors
    /// [`IdentifyError::InvalidOption`] naming the first option out of range.
    pub fn validate(&self) -> Result<(), IdentifyError> {
        check_common(&self.weights, &self.scales, self.rank_tolerance)
    }
}

/// What [`select_poses`] achieved, with the naive choice for comparison.
///
/// Condition numbers are `σ₀ / σ_{B−1}` of the stacked weighted, scaled regressor of the
/// poses (`∞` when the smallest singular value is exactly zero).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseSelection {
    /// Condition number of the selected poses.
    pub condition_number: f64,
    /// Condition number after the greedy stage, before the exchange pass.
    pub greedy_condition_number: f64,
    /// Condition number of the naive choice, the first `count` candidates.
    pub naive_condition_number: f64,
    /// Smallest singular value of the selected poses' stacked regressor.
    pub smallest_singular_value: f64,
    /// Swaps the exchange pass made.
    pub exchanges: usize,
    /// Exchange sweeps run.
    pub sweeps: usize,
    /// `true` when the last sweep found no improving swap (the selection is a local optimum:
    /// no single swap lowers the condition number); `false` when `max_sweeps` ran out first
    /// (or was 0).
    pub converged: bool,
    /// Calls of the regressor.
    pub evaluations: usize,
}

/// How good a stack is: full rank beats deficient, then the larger `value`
/// (`−ln κ` at full rank, `Σ_{i<rank} ln σᵢ` below).
#[derive(Clone, Copy, Debug)]
struct Score {
    rank: usize,
    value: f64,
}

impl Score {
    fn of<const B: usize>(spec: &Spectrum<B>) -> Score {
        let value = if spec.rank >= B {
            -ComplexField::ln(spec.condition_number)
        } else {
            (0..spec.rank)
                .map(|i| ComplexField::ln(spec.svd.singular_values[i]))
                .sum()
        };
        Score {
            rank: spec.rank,
            value,
        }
    }

    fn better(&self, other: &Score, margin: f64) -> bool {
        self.rank > other.rank || (self.rank == other.rank && self.value > other.value + margin)
    }
}

/// Stacks candidates' rows, counting the regressor's calls.
struct Stacker<'a, F, const N: usize, const B: usize> {
    candidates: &'a [SVector<f64, N>],
    regressor: F,
    weights: SVector<f64, N>,
    scales: SVector<f64, B>,
    rank_tolerance: Option<f64>,
    evaluations: usize,
}

impl<F, const N: usize, const B: usize> Stacker<'_, F, N, B>
where
    F: Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
{
    fn add(&mut self, tri: &mut Triangle<B>, candidate: usize) -> Result<(), IdentifyError> {
        self.evaluations += 1;
        let y = (self.regressor)(&self.candidates[candidate]);
        if !finite(&y) {
            return Err(IdentifyError::NonFiniteEvaluation {
                sample: candidate,
                what: "regressor",
            });
        }
        add_rows(tri, &y, &SVector::zeros(), &self.weights, &self.scales);
        Ok(())
    }

    fn stack(
        &mut self,
        chosen: &[usize],
        skip: Option<usize>,
    ) -> Result<Triangle<B>, IdentifyError> {
        let mut tri = Triangle::new();
        for (p, &c) in chosen.iter().enumerate() {
            if Some(p) != skip {
                self.add(&mut tri, c)?;
            }
        }
        Ok(tri)
    }

    fn spectrum(&self, tri: &Triangle<B>) -> Result<Spectrum<B>, IdentifyError> {
        spectrum(tri, self.rank_tolerance)
    }
}

/// [`select_poses_with_options`] with the default options (unit weights and scales).
///
/// # Errors
/// As [`select_poses_with_options`].
pub fn select_poses<const N: usize, const B: usize>(
    candidates: &[SVector<f64, N>],
    regressor: impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    count: usize,
    out: &mut [usize],
) -> Result<PoseSelection, IdentifyError> {
    select_poses_with_options(
        candidates,
        regressor,
        count,
        out,
        &SelectionOptions::default(),
    )
}

/// Chooses `count` of the `candidates` whose stacked regressor has a small condition number,
/// writing their indices (distinct, in the order chosen, then exchanged in place) to
/// `out[..count]`.
///
/// The method (see the [module docs](super)): greedy forward selection — while the stack is
/// rank deficient, the candidate that most increases its log pseudo-determinant (D-optimal),
/// then the one that gives the smallest condition number — followed by an exchange pass that
/// swaps a chosen pose for an unchosen one while that lowers the condition number. The
/// result is a local optimum (no single swap improves it), not necessarily the best subset.
///
/// The regressor is re-evaluated rather than stored (no allocation): about
/// `count · M` calls for the greedy stage and `count · (count + M)` per exchange sweep, for
/// `M` candidates, each call followed by an `N`-row update of a `B × B` triangle and a
/// `B × B` SVD.
///
/// # Errors
/// [`IdentifyError::InvalidOption`]; [`IdentifyError::NoSamples`] without candidates;
/// [`IdentifyError::TooFewCandidates`] when `count > candidates.len()`;
/// [`IdentifyError::OutputTooShort`]; [`IdentifyError::TooFewEquations`] when
/// `count · n_active < B` (including `count = 0`); [`IdentifyError::NonFiniteSample`] for a
/// non-finite candidate; [`IdentifyError::NonFiniteEvaluation`];
/// [`IdentifyError::NotExcited`] when the selection found does not excite every parameter
/// (typically because no subset — or no candidate at all — does; `out` then holds that
/// selection).
pub fn select_poses_with_options<const N: usize, const B: usize>(
    candidates: &[SVector<f64, N>],
    regressor: impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    count: usize,
    out: &mut [usize],
    options: &SelectionOptions<N, B>,
) -> Result<PoseSelection, IdentifyError> {
    options.validate()?;
    let m = candidates.len();
    if m == 0 {
        return Err(IdentifyError::NoSamples);
    }
    if count > m {
        return Err(IdentifyError::TooFewCandidates {
            count,
            candidates: m,
        });
    }
    if out.len() < count {
        return Err(IdentifyError::OutputTooShort {
            count,
            len: out.len(),
        });
    }
    check_equations::<N, B>(count, &options.weights)?;
    if let Some(sample) = candidates.iter().position(|q| !finite(q)) {
        return Err(IdentifyError::NonFiniteSample { sample });
    }
    let out = &mut out[..count];
    let mut st = Stacker {
        candidates,
        regressor,
        weights: options.weights,
        scales: options.scales,
        rank_tolerance: options.rank_tolerance,
        evaluations: 0,
    };

    // The naive choice, for comparison.
    let mut naive = Triangle::<B>::new();
    for c in 0..count {
        st.add(&mut naive, c)?;
    }
    let naive_condition_number = st.spectrum(&naive)?.condition_number;

    // Greedy forward selection.
    let mut tri = Triangle::<B>::new();
    for step in 0..count {
        let mut best: Option<(usize, Score, Triangle<B>)> = None;
        for c in 0..m {
            if out[..step].contains(&c) {
                continue;
            }
            let mut t = tri;
            st.add(&mut t, c)?;
            let score = Score::of(&st.spectrum(&t)?);
            if best.as_ref().is_none_or(|b| score.better(&b.1, 0.0)) {
                best = Some((c, score, t));
            }
        }
        match best {
            Some((c, _, t)) => {
                out[step] = c;
                tri = t;
            }
            // Unreachable: count ≤ m leaves an unchosen candidate at every step.
            None => {
                return Err(IdentifyError::TooFewCandidates {
                    count,
                    candidates: m,
                })
            }
        }
    }
    let greedy = st.spectrum(&tri)?;
    let greedy_condition_number = greedy.condition_number;
    let mut current = Score::of(&greedy);

    // Exchange pass.
    let (mut sweeps, mut exchanges) = (0, 0);
    let mut converged = count == m;
    while !converged && sweeps < options.max_sweeps {
        sweeps += 1;
        let mut swapped = false;
        for i in 0..count {
            let minus = st.stack(out, Some(i))?;
            let mut best: Option<(usize, Score)> = None;
            for c in 0..m {
                if out.contains(&c) {
                    continue;
                }
                let mut t = minus;
                st.add(&mut t, c)?;
                let score = Score::of(&st.spectrum(&t)?);
                if best.as_ref().is_none_or(|b| score.better(&b.1, 0.0)) {
                    best = Some((c, score));
                }
            }
            if let Some((c, score)) = best {
                if score.better(&current, IMPROVEMENT) {
                    out[i] = c;
                    current = score;
                    exchanges += 1;
                    swapped = true;
                }
            }
        }
        converged = !swapped;
    }

    let chosen = st.stack(out, None)?;
    let spec = st.spectrum(&chosen)?;
    spec.require_full_rank()?;
    Ok(PoseSelection {
        condition_number: spec.condition_number,
        greedy_condition_number,
        naive_condition_number,
        smallest_singular_value: spec.svd.singular_values[B - 1],
        exchanges,
        sweeps,
        converged,
        evaluations: st.evaluations,
    })
}
