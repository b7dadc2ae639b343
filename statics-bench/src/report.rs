//! Running comparisons with criterion and turning its medians into ratios and CSV files.
//!
//! Every comparison runs its sides one after the other inside one criterion run, on the same
//! pre-generated inputs, and repeats that in `rounds` rounds (side A, side B, ..., side A, side
//! B, ...), so that a burst of load from other processes hits every side alike. A side's
//! figure is the median over rounds of criterion's median; a ratio is the median over rounds
//! of the ratio of the two sides' medians within the round.
//!
//! Criterion writes each benchmark's estimates to
//! `<target>/criterion/<group>/<side>/r<round>/new/estimates.json`; [`Session`] reads back the
//! ones written during this run only (files older than the session are ignored, so a filtered
//! run never reports stale figures).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::SystemTime;

/// Inputs per criterion iteration: each iteration evaluates the function on all of them, so a
/// per-call figure is the iteration's median divided by this (a [`Session`] made with
/// [`Session::with_batch`] divides by its own batch instead).
pub const BATCH: usize = 256;

/// Keeps a timed call's result in memory, where the libraries' sides keep theirs.
///
/// dynibo and the reference write into a buffer the bench passes and the bench then hands
/// `black_box` a reference to it; handing `black_box` a returned matrix *by value* instead
/// would add a copy of it to our side alone (a 6 × 18 Jacobian is 864 bytes: a `memmove`
/// that was 14% of the A1 foot Jacobian's measured time). Here the value is built in place
/// (the call's return slot is `value` itself) and only its address escapes, so every store of
/// the result still has to happen.
#[inline(always)]
pub fn keep<T>(value: T) {
    std::hint::black_box(&value);
}

mod criterion_paths {
    use std::path::PathBuf;

    /// The cargo target directory: `$CARGO_TARGET_DIR`, else the workspace's `target/`.
    pub fn target_dir() -> PathBuf {
        match std::env::var_os("CARGO_TARGET_DIR") {
            Some(d) => PathBuf::from(d),
            None => PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("..")
                .join("target"),
        }
    }

    /// Where the benchmarks write their CSV files: `statics-bench/results/`.
    pub fn results_dir() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("results")
    }
}

pub use criterion_paths::{results_dir, target_dir};

/// The number of rounds: `$STATICS_BENCH_ROUNDS`, else `default`.
pub fn rounds(default: usize) -> usize {
    std::env::var("STATICS_BENCH_ROUNDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .filter(|&n| n > 0)
        .unwrap_or(default)
}

/// The criterion parameter naming round `r`.
pub fn round_id(r: usize) -> String {
    format!("r{r}")
}

/// One benchmark run: where criterion writes, and when the run started.
pub struct Session {
    start: SystemTime,
    dir: PathBuf,
    rounds: usize,
    batch: usize,
}

impl Session {
    /// A session starting now, with `rounds` rounds, whose iterations each cover [`BATCH`]
    /// inputs.
    pub fn new(rounds: usize) -> Session {
        Session::with_batch(rounds, BATCH)
    }

    /// A session starting now, with `rounds` rounds, whose iterations each cover `batch`
    /// inputs (the per-call figures divide by it).
    pub fn with_batch(rounds: usize, batch: usize) -> Session {
        Session {
            start: SystemTime::now(),
            dir: target_dir().join("criterion"),
            rounds,
            batch: batch.max(1),
        }
    }

    /// Inputs per criterion iteration.
    pub fn batch(&self) -> usize {
        self.batch
    }

    /// Criterion's output directory for this session (pass it to `output_directory`).
    pub fn criterion_dir(&self) -> &Path {
        &self.dir
    }

    /// Rounds of this session.
    pub fn rounds(&self) -> usize {
        self.rounds
    }

    /// Criterion's median time of one iteration (the whole batch), ns, if it was measured in
    /// this session.
    pub fn iteration_median_ns(&self, group: &str, side: &str, round: usize) -> Option<f64> {
        let path = self
            .dir
            .join(group)
            .join(side)
            .join(round_id(round))
            .join("new")
            .join("estimates.json");
        let modified = std::fs::metadata(&path).ok()?.modified().ok()?;
        if modified < self.start {
            return None;
        }
        let text = std::fs::read_to_string(&path).ok()?;
        let json: serde_json::Value = serde_json::from_str(&text).ok()?;
        json["median"]["point_estimate"].as_f64()
    }

    /// Median per call (ns) of `side` in each round that was measured.
    pub fn per_call_ns(&self, group: &str, side: &str) -> Vec<f64> {
        (0..self.rounds)
            .filter_map(|r| self.iteration_median_ns(group, side, r))
            .map(|t| t / self.batch as f64)
            .collect()
    }

    /// Median over rounds of the per-call median of `side`, ns.
    pub fn median_ns(&self, group: &str, side: &str) -> Option<f64> {
        median(self.per_call_ns(group, side))
    }

    /// Median over rounds of `time(a) / time(b)` within each round.
    pub fn ratio(&self, group: &str, a: &str, b: &str) -> Option<f64> {
        let ratios: Vec<f64> = (0..self.rounds)
            .filter_map(|r| {
                let ta = self.iteration_median_ns(group, a, r)?;
                let tb = self.iteration_median_ns(group, b, r)?;
                Some(ta / tb)
            })
            .collect();
        median(ratios)
    }

    /// Smallest and largest per-round ratio `time(a) / time(b)` (the spread over rounds).
    pub fn ratio_range(&self, group: &str, a: &str, b: &str) -> Option<(f64, f64)> {
        let ratios: Vec<f64> = (0..self.rounds)
            .filter_map(|r| {
                Some(
                    self.iteration_median_ns(group, a, r)?
                        / self.iteration_median_ns(group, b, r)?,
                )
            })
            .collect();
        let lo = ratios.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (!ratios.is_empty()).then_some((lo, hi))
    }
}

/// Median of a list (mean of the middle two for an even count); `None` when empty.
pub fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

/// A comparison of one side against a baseline side, for the summary table.
pub struct Comparison<'a> {
    /// Criterion group.
    pub group: &'a str,
    /// What is being compared (a row label).
    pub what: &'a str,
    /// The side whose time is the numerator.
    pub side: &'a str,
    /// The side whose time is the denominator.
    pub baseline: &'a str,
    /// The target, as text (for the table).
    pub target: &'a str,
}

/// The summary of a run: a table on stdout and a CSV file in [`results_dir`].
pub struct Summary {
    csv: String,
    text: String,
}

impl Default for Summary {
    fn default() -> Self {
        Summary::new()
    }
}

impl Summary {
    /// An empty summary.
    pub fn new() -> Summary {
        Summary {
            csv: String::from(
                "group,comparison,side,baseline,side_ns,baseline_ns,ratio,ratio_min,ratio_max,baseline_over_side,target\n",
            ),
            text: String::new(),
        }
    }

    /// Adds a comparison row (skipped, with a note, when a side was not measured this run).
    pub fn compare(&mut self, s: &Session, c: &Comparison) {
        let (Some(ta), Some(tb), Some(ratio), Some((lo, hi))) = (
            s.median_ns(c.group, c.side),
            s.median_ns(c.group, c.baseline),
            s.ratio(c.group, c.side, c.baseline),
            s.ratio_range(c.group, c.side, c.baseline),
        ) else {
            let _ = writeln!(
                self.text,
                "{:<44} not measured in this run ({}/{} vs {})",
                c.what, c.group, c.side, c.baseline
            );
            return;
        };
        let _ = writeln!(
            self.csv,
            "{},{},{},{},{:.3},{:.3},{:.4},{:.4},{:.4},{:.3},{}",
            c.group,
            c.what,
            c.side,
            c.baseline,
            ta,
            tb,
            ratio,
            lo,
            hi,
            1.0 / ratio,
            c.target
        );
        let _ = writeln!(
            self.text,
            "{:<44} {:>10.2} ns vs {:>10.2} ns  ratio {:>7.3} (rounds {:.3}..{:.3}) = {:>6.2}x faster   [{}]",
            c.what,
            ta,
            tb,
            ratio,
            lo,
            hi,
            1.0 / ratio,
            c.target
        );
    }

    /// Adds a free-form line to the printed table (not to the CSV).
    pub fn note(&mut self, line: &str) {
        self.text.push_str(line);
        self.text.push('\n');
    }

    /// Prints the table and writes the CSV to `results/<name>.csv`.
    pub fn finish(&self, name: &str) {
        println!("\n==== {name}: medians per call (median over rounds) ====");
        print!("{}", self.text);
        write_results(&format!("{name}.csv"), &self.csv);
    }
}

/// Writes `text` to `results/<file>` and says where.
pub fn write_results(file: &str, text: &str) {
    let dir = results_dir();
    let path = dir.join(file);
    match std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(&path, text)) {
        Ok(()) => println!("wrote {}", path.display()),
        Err(e) => eprintln!("cannot write {}: {e}", path.display()),
    }
}
