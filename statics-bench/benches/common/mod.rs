//! The criterion configuration every benchmark uses: short warm-up and measurement, because
//! each comparison is repeated in interleaved rounds (`Session`) instead of one long sample.

use criterion::{BenchmarkGroup, BenchmarkId, Criterion};
use statics_bench::report::Session;
use std::time::Duration;

/// Criterion writing into the session's directory, 40 samples of ~1 s after 0.3 s of warm-up.
pub fn criterion(session: &Session) -> Criterion {
    Criterion::default()
        .output_directory(session.criterion_dir())
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .sample_size(40)
        .without_plots()
        .configure_from_args()
}

/// Times `f` as side `side` of round `round` in the group (a benchmark id `side/round`).
#[allow(dead_code)] // the benches that time every side in their own loops do not call it
pub fn timed<F: FnMut()>(
    g: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>,
    side: &str,
    round: &str,
    mut f: F,
) {
    g.bench_function(BenchmarkId::new(side, round), |b| b.iter(&mut f));
}
