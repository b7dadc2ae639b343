//! Workspace maps: one quantity (a payload capacity, the worst effort ratio, a joint torque)
//! evaluated at many configurations, in parallel when the `rayon` feature is on.
//!
//! [`evaluate`] writes `out[i] = quantity(&inputs[i])`. The quantity is any closure that
//! allocates nothing per configuration (every generated function and solver of this crate
//! qualifies), so the map's only memory is the caller's two slices. With the `rayon` feature
//! the configurations are split over rayon's global pool (in chunks of at least
//! [`MIN_CHUNK`], so a cheap quantity is not drowned by scheduling); without it, or with
//! [`evaluate_sequential`], they are evaluated in order on the calling thread. Both give the
//! same results bit for bit: each configuration is evaluated by the same code, independently.
//! `evaluate_with_threads` (with the `rayon` feature) runs on a pool of a given size (to
//! measure the scaling).
//!
//! ```
//! use statics_runtime::map;
//! let angles: Vec<f64> = (0..1000).map(|i| i as f64 * 1e-3).collect();
//! let mut torque = vec![0.0; angles.len()];
//! map::evaluate(&angles, &mut torque, |q| 9.81 * 0.5 * q.cos()).unwrap();
//! assert_eq!(torque[0], 9.81 * 0.5);
//! ```

use core::fmt;

/// The fewest configurations a parallel task takes.
pub const MIN_CHUNK: usize = 64;

/// Why a map was not evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapError {
    /// `inputs` and `out` have different lengths.
    LengthMismatch {
        /// `inputs.len()`.
        inputs: usize,
        /// `out.len()`.
        outputs: usize,
    },
    /// A pool of that many threads could not be built (0 threads, or the system refused).
    ThreadPool {
        /// The threads asked for.
        threads: usize,
    },
}

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MapError::LengthMismatch { inputs, outputs } => write!(
                f,
                "a map needs one output per input: {inputs} inputs, {outputs} outputs"
            ),
            MapError::ThreadPool { threads } => {
                write!(f, "cannot build a thread pool of {threads} threads")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for MapError {}

fn check<I, O>(inputs: &[I], out: &[O]) -> Result<(), MapError> {
    if inputs.len() == out.len() {
        Ok(())
    } else {
        Err(MapError::LengthMismatch {
            inputs: inputs.len(),
            outputs: out.len(),
        })
    }
}

/// `out[i] = quantity(&inputs[i])` for every `i`, on the calling thread.
///
/// # Errors
/// [`MapError::LengthMismatch`] when the slices differ in length.
pub fn evaluate_sequential<I, O>(
    inputs: &[I],
    out: &mut [O],
    quantity: impl Fn(&I) -> O,
) -> Result<(), MapError> {
    check(inputs, out)?;
    for (x, y) in inputs.iter().zip(out.iter_mut()) {
        *y = quantity(x);
    }
    Ok(())
}

/// `out[i] = quantity(&inputs[i])` for every `i`: on rayon's global pool with the `rayon`
/// feature, else on the calling thread.
///
/// # Errors
/// [`MapError::LengthMismatch`] when the slices differ in length.
#[cfg(feature = "rayon")]
pub fn evaluate<I: Sync, O: Send>(
    inputs: &[I],
    out: &mut [O],
    quantity: impl Fn(&I) -> O + Sync + Send,
) -> Result<(), MapError> {
    use rayon::prelude::*;
    check(inputs, out)?;
    inputs
        .par_iter()
        .zip(out.par_iter_mut())
        .with_min_len(MIN_CHUNK)
        .for_each(|(x, y)| *y = quantity(x));
    Ok(())
}

/// `out[i] = quantity(&inputs[i])` for every `i`: on rayon's global pool with the `rayon`
/// feature, else (as here) on the calling thread.
///
/// # Errors
/// [`MapError::LengthMismatch`] when the slices differ in length.
#[cfg(not(feature = "rayon"))]
pub fn evaluate<I, O>(
    inputs: &[I],
    out: &mut [O],
    quantity: impl Fn(&I) -> O,
) -> Result<(), MapError> {
    evaluate_sequential(inputs, out, quantity)
}

/// [`evaluate`] on a pool of `threads` threads (built for this call: for measurements of the
/// scaling, not for a control loop).
///
/// # Errors
/// [`MapError::LengthMismatch`], or [`MapError::ThreadPool`] when the pool cannot be built.
#[cfg(feature = "rayon")]
pub fn evaluate_with_threads<I: Sync, O: Send>(
    threads: usize,
    inputs: &[I],
    out: &mut [O],
    quantity: impl Fn(&I) -> O + Sync + Send,
) -> Result<(), MapError> {
    check(inputs, out)?;
    if threads == 0 {
        return Err(MapError::ThreadPool { threads });
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|_| MapError::ThreadPool { threads })?;
    pool.install(|| evaluate(inputs, out, quantity))
}
