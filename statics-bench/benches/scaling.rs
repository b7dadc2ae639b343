//! Scaling with the number of joints: serial chains of 2, 4, 8, 16, 32 and 48 revolute joints
//! with random axes and origins (`robots/chain_N.urdf`, written by `gen_chains.py`). For each:
//! the operation counts of `gravity_torque` and of the last link's `frame_jacobian` (from
//! `OPERATION_COUNTS`), and the time of one `g(q)` and one 6×n Jacobian of the last link,
//! generated vs dynibo vs statics-reference. Each round times every side of one chain before
//! the next round (as `panda.rs` does), so load from another process hits the sides of a round
//! alike; the speed-ups over dynibo are medians over rounds of the ratio within each round,
//! with their smallest and largest round. Writes `results/scaling.csv` (`plot_scaling.py`
//! draws it).
//!
//! The generated side covers n ≤ 16 by default. With `--features large-chains` it adds the 32-
//! and 48-joint chains, whose release build takes minutes (one function per frame keeps each
//! function bounded, but there are n + 1 of them, each O(n); see docs/performance.md). dynibo
//! and the reference are measured at every n.
//!
//! `cargo bench -p statics-bench --bench scaling [--features large-chains]`
//! (rounds: `STATICS_BENCH_ROUNDS`, default 1).

mod common;
mod support;

use constrained_statics::nalgebra::{SMatrix, SVector};
use constrained_statics::{ConstrainedStatics, FrameId, OperationCount};
use criterion::{BenchmarkId, Criterion, Throughput};
use statics_bench::report::{keep, round_id, rounds, write_results, Session, BATCH};
use statics_reference::{RefRobot, SplitMix64};
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::PathBuf;

// Each chain three times: as the derive writes it by default (`form` chosen per function by
// size) and in each form, forced.
macro_rules! chains {
    ($($(#[$cfg:meta])* $auto:ident, $straight:ident, $recursive:ident = $file:literal;)*) => {
        $(
            $(#[$cfg])*
            #[derive(ConstrainedStatics)]
            #[statics(urdf = $file)]
            struct $auto;

            $(#[$cfg])*
            #[derive(ConstrainedStatics)]
            #[statics(urdf = $file, form = straight)]
            struct $straight;

            $(#[$cfg])*
            #[derive(ConstrainedStatics)]
            #[statics(urdf = $file, form = recursive)]
            struct $recursive;
        )*
    };
}

chains! {
    Chain2, Chain2Straight, Chain2Recursive = "robots/chain_2.urdf";
    Chain4, Chain4Straight, Chain4Recursive = "robots/chain_4.urdf";
    Chain8, Chain8Straight, Chain8Recursive = "robots/chain_8.urdf";
    Chain16, Chain16Straight, Chain16Recursive = "robots/chain_16.urdf";
    #[cfg(feature = "large-chains")]
    Chain32, Chain32Straight, Chain32Recursive = "robots/chain_32.urdf";
    #[cfg(feature = "large-chains")]
    Chain48, Chain48Straight, Chain48Recursive = "robots/chain_48.urdf";
}

const SIZES: [usize; 6] = [2, 4, 8, 16, 32, 48];

/// The generated sides and functions whose speed-up over dynibo the CSV reports.
const SPEEDUPS: [(&str, &str); 6] = [
    ("generated", "g"),
    ("generated", "jac"),
    ("straight", "g"),
    ("straight", "jac"),
    ("recursive", "g"),
    ("recursive", "jac"),
];

fn chain_path(n: usize) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("robots")
        .join(format!("chain_{n}.urdf"))
}

fn group(n: usize) -> String {
    format!("scaling_n{n:02}")
}

fn ops(table: &[(&str, OperationCount)], name: &str) -> Option<OperationCount> {
    table.iter().find(|(n, _)| *n == name).map(|(_, o)| *o)
}

/// The random configurations of chain `n` (the same for every side).
fn configurations(reference: &RefRobot, n: usize) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64::new(n as u64);
    (0..BATCH)
        .map(|_| reference.random_configuration(&mut rng))
        .collect()
}

fn reference(n: usize) -> RefRobot {
    let text = std::fs::read_to_string(chain_path(n)).expect("chain file");
    RefRobot::from_urdf(&text).expect("reference reads the chain")
}

/// One timed side of a chain: its criterion name and one batch of calls.
type Side<'a> = (String, Box<dyn FnMut() + 'a>);

/// Every side of chain `n` in interleaved rounds: dynibo and the reference (g and the last
/// link's Jacobian), then the `generated` sides, all of them in each round before the next
/// round starts, so that a burst of load from another process hits every side of the round
/// alike (a per-round ratio cancels it).
fn bench_chain(c: &mut Criterion, session: &Session, n: usize, mut generated: Vec<Side<'_>>) {
    let last = format!("link_{n}");
    let mut reference = reference(n);
    let qs = configurations(&reference, n);
    let names: Vec<String> = (1..=n).map(|i| format!("joint_{i}")).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut d = support::Dynibo::load(&chain_path(n), &names);
    let d_last = d.link(&last);
    let dq: Vec<Vec<f64>> = qs.iter().map(|q| d.q(q)).collect();
    {
        // dynibo agrees with the reference (at dynibo's gravity, 9.80665).
        reference.set_gravity(constrained_statics::nalgebra::Vector3::new(
            0.0, 0.0, -9.80665,
        ));
        let mut tau = vec![0.0; n];
        let mut jac = vec![0.0; 6 * n];
        let mut worst = 0.0_f64;
        for (q, y) in qs.iter().zip(&dq) {
            d.robot.gravity(y, &[], &mut tau).expect("dynibo gravity");
            let g = reference.gravity_torque(q);
            d.robot
                .jacobian(y, d_last, &mut jac)
                .expect("dynibo jacobian");
            let j = reference.frame_jacobian(&last, q).expect("last link");
            for (i, &k) in d.order.iter().enumerate() {
                worst = worst.max((g[k] - tau[i]).abs());
                for r in 0..3 {
                    worst = worst
                        .max((j[(r, k)] - jac[6 * i + 3 + r]).abs())
                        .max((j[(3 + r, k)] - jac[6 * i + r]).abs());
                }
            }
        }
        assert!(worst < 1e-9, "chain_{n}: dynibo vs reference {worst}");
        reference.set_gravity(constrained_statics::nalgebra::Vector3::new(0.0, 0.0, -9.81));
    }
    let mut tau = vec![0.0; n];
    let mut jac = vec![0.0; 6 * n];
    for r in 0..session.rounds() {
        let round = round_id(r);
        let mut g = c.benchmark_group(group(n));
        g.throughput(Throughput::Elements(BATCH as u64));
        g.bench_function(BenchmarkId::new("dynibo_g", &round), |b| {
            b.iter(|| {
                for q in black_box(&dq) {
                    d.robot.gravity(q, &[], &mut tau).expect("gravity");
                    black_box(&tau);
                }
            })
        });
        g.bench_function(BenchmarkId::new("dynibo_jac", &round), |b| {
            b.iter(|| {
                for q in black_box(&dq) {
                    d.robot.jacobian(q, d_last, &mut jac).expect("jacobian");
                    black_box(&jac);
                }
            })
        });
        g.bench_function(BenchmarkId::new("reference_g", &round), |b| {
            b.iter(|| {
                for q in black_box(&qs) {
                    keep(reference.gravity_torque(q));
                }
            })
        });
        g.bench_function(BenchmarkId::new("reference_jac", &round), |b| {
            b.iter(|| {
                for q in black_box(&qs) {
                    keep(reference.frame_jacobian(&last, q).expect("last link"));
                }
            })
        });
        for (side, batch) in &mut generated {
            g.bench_function(BenchmarkId::new(side.as_str(), &round), |b| {
                b.iter(&mut *batch)
            });
        }
        g.finish();
    }
}

/// The generated g of chain `N` and, when `jacobian` is given, the last link's Jacobian
/// (checked against the reference first), as timed sides for [`bench_chain`]; and the
/// operation counts.
fn generated_sides<'a, R, J, const N: usize>(
    side: &str,
    robot: &'a R,
    op_table: &[(&str, OperationCount)],
    jacobian: Option<J>,
) -> (Counts, Vec<Side<'a>>)
where
    R: ConstrainedStatics<N, 0, 0>,
    J: Fn(&R, FrameId<R>, &SVector<f64, N>) -> SMatrix<f64, 6, N> + Copy + 'a,
{
    let last = format!("link_{N}");
    let reference = reference(N);
    let qs = configurations(&reference, N);
    let qv: Vec<SVector<f64, N>> = qs.iter().map(|q| SVector::from_column_slice(q)).collect();
    let f = R::frame(&last).expect("last link");
    let mut worst = 0.0_f64;
    for (q, v) in qs.iter().zip(&qv) {
        let g = reference.gravity_torque(q);
        for k in 0..N {
            worst = worst.max((robot.gravity_torque(v)[k] - g[k]).abs());
        }
        if let Some(jac) = jacobian {
            let j = reference.frame_jacobian(&last, q).expect("last link");
            for (a, b) in jac(robot, f, v).iter().zip(j.iter()) {
                worst = worst.max((a - b).abs());
            }
        }
    }
    assert!(worst < 1e-9, "chain_{N}: generated vs reference {worst}");
    let mut sides: Vec<Side<'a>> = Vec::new();
    let inputs = qv.clone();
    sides.push((
        format!("{side}_g"),
        Box::new(move || {
            for q in black_box(&inputs) {
                keep(robot.gravity_torque(q));
            }
        }),
    ));
    if let Some(jac) = jacobian {
        sides.push((
            format!("{side}_jac"),
            Box::new(move || {
                for q in black_box(&qv) {
                    keep(jac(robot, f, q));
                }
            }),
        ));
    }
    let all_jacobians = op_table
        .iter()
        .filter(|(name, _)| name.starts_with("frame_jacobian("))
        .map(|(_, o)| o.arithmetic())
        .sum();
    let counts = Counts {
        n: N,
        side: side.to_string(),
        g: ops(op_table, "gravity_torque"),
        jac: ops(op_table, &format!("frame_jacobian({last})")),
        all_jacobians,
        stiffness: ops(op_table, "gravity_stiffness").map(|o| o.arithmetic()),
    };
    (counts, sides)
}

/// Operation counts of one derived chain.
struct Counts {
    n: usize,
    /// `generated` (the derive's choice of form), `straight` or `recursive`.
    side: String,
    g: Option<OperationCount>,
    jac: Option<OperationCount>,
    /// Summed over the `frame_jacobian` of every frame (one generated function per frame).
    all_jacobians: u32,
    stiffness: Option<u32>,
}

/// Least-squares slope of `ln y` against `ln n` over the points with `n >= from`.
fn exponent(points: &[(usize, f64)], from: usize) -> Option<f64> {
    let p: Vec<(f64, f64)> = points
        .iter()
        .filter(|(n, y)| *n >= from && y.is_finite() && *y > 0.0)
        .map(|&(n, y)| ((n as f64).ln(), y.ln()))
        .collect();
    if p.len() < 2 {
        return None;
    }
    let k = p.len() as f64;
    let mx = p.iter().map(|a| a.0).sum::<f64>() / k;
    let my = p.iter().map(|a| a.1).sum::<f64>() / k;
    let sxy: f64 = p.iter().map(|a| (a.0 - mx) * (a.1 - my)).sum();
    let sxx: f64 = p.iter().map(|a| (a.0 - mx).powi(2)).sum();
    Some(sxy / sxx)
}

fn main() {
    let session = Session::new(rounds(1));
    let mut c = common::criterion(&session);

    // Chain by chain, each with its three derived forms: the last link's Jacobian through the
    // trait.
    let mut counts: Vec<Counts> = Vec::new();
    macro_rules! chain {
        ($n:literal: $($side:literal: $robot:ident),* $(,)?) => {{
            let mut sides: Vec<Side<'_>> = Vec::new();
            $(
                let (k, s) = generated_sides(
                    $side,
                    &$robot,
                    &$robot::OPERATION_COUNTS,
                    Some(|r: &_, f, q: &_| ConstrainedStatics::frame_jacobian(r, f, q)),
                );
                counts.push(k);
                sides.extend(s);
            )*
            bench_chain(&mut c, &session, $n, sides);
        }};
    }
    chain!(2: "generated": Chain2, "straight": Chain2Straight, "recursive": Chain2Recursive);
    chain!(4: "generated": Chain4, "straight": Chain4Straight, "recursive": Chain4Recursive);
    chain!(8: "generated": Chain8, "straight": Chain8Straight, "recursive": Chain8Recursive);
    chain!(16: "generated": Chain16, "straight": Chain16Straight, "recursive": Chain16Recursive);
    #[cfg(feature = "large-chains")]
    {
        chain!(32: "generated": Chain32, "straight": Chain32Straight, "recursive": Chain32Recursive);
        chain!(48: "generated": Chain48, "straight": Chain48Straight, "recursive": Chain48Recursive);
    }
    #[cfg(not(feature = "large-chains"))]
    for n in [32, 48] {
        bench_chain(&mut c, &session, n, Vec::new());
    }
    c.final_summary();

    let sides = [
        "generated_g",
        "generated_jac",
        "dynibo_g",
        "dynibo_jac",
        "reference_g",
        "reference_jac",
        "straight_g",
        "straight_jac",
        "recursive_g",
        "recursive_jac",
    ];
    let mut csv = String::from(
        "n,g_arith,g_sin_cos,g_trig,jac_arith,jac_sin_cos,jac_trig,all_jac_arith,stiffness_arith,generated_g_ns,generated_jac_ns,dynibo_g_ns,dynibo_jac_ns,reference_g_ns,reference_jac_ns,straight_g_ns,straight_jac_ns,recursive_g_ns,recursive_jac_ns,g_form,jac_form,straight_g_arith,straight_jac_arith,recursive_g_arith,recursive_jac_arith",
    );
    // dynibo's time over each generated side's: the median over rounds of the ratio within
    // each round, and its smallest and largest round.
    for (side, f) in SPEEDUPS {
        let _ = write!(
            csv,
            ",dynibo_over_{side}_{f},dynibo_over_{side}_{f}_min,dynibo_over_{side}_{f}_max"
        );
    }
    csv.push('\n');
    let mut series: Vec<Vec<(usize, f64)>> = vec![Vec::new(); sides.len() + 2];
    println!("\n==== scaling: operation counts and medians per call (ns) ====");
    println!(
        "{:>3} | {:>9} {:>7} {:>9} | {:>9} {:>7} {:>9} | {:>9} {:>9} | straight {:>6} {:>6} {:>9} {:>9} | recursive {:>6} {:>6} {:>9} {:>9}",
        "n", "g form", "ops", "ns", "J form", "ops", "ns", "dynibo g", "dynibo J", "g ops", "J ops", "g", "J", "g ops", "J ops", "g", "J"
    );
    let mut speedup_lines: Vec<String> = Vec::new();
    let arithmetic =
        |o: Option<OperationCount>| o.map(|o| o.arithmetic().to_string()).unwrap_or_default();
    for n in SIZES {
        let t: Vec<f64> = sides
            .iter()
            .map(|s| session.median_ns(&group(n), s).unwrap_or(f64::NAN))
            .collect();
        let side = |name: &str| counts.iter().find(|c| c.n == n && c.side == name);
        let (found, straight, recursive) = (side("generated"), side("straight"), side("recursive"));
        let (g, j) = found.map(|c| (c.g, c.jac)).unwrap_or((None, None));
        let all_j = found
            .map(|c| c.all_jacobians.to_string())
            .unwrap_or_default();
        let stiffness = found
            .and_then(|c| c.stiffness)
            .map(|s| s.to_string())
            .unwrap_or_default();
        // Which form the derive chose for each function: the forced form with its count.
        let form = |ours: Option<OperationCount>, of: fn(&Counts) -> Option<OperationCount>| match (
            ours,
            recursive.and_then(of),
        ) {
            (Some(a), Some(b)) if a == b => "recursive",
            (Some(_), _) => "straight",
            _ => "",
        };
        let (g_form, j_form) = (form(g, |c| c.g), form(j, |c| c.jac));
        let cell = |o: Option<OperationCount>, f: fn(&OperationCount) -> u32| {
            o.map(|o| f(&o).to_string()).unwrap_or_default()
        };
        let _ = write!(
            csv,
            "{n},{},{},{},{},{},{},{all_j},{stiffness}",
            cell(g, OperationCount::arithmetic),
            cell(g, |o| o.sin_cos),
            cell(g, |o| o.trig),
            cell(j, OperationCount::arithmetic),
            cell(j, |o| o.sin_cos),
            cell(j, |o| o.trig)
        );
        let ns = |v: f64| {
            if v.is_finite() {
                format!("{v:.3}")
            } else {
                String::new()
            }
        };
        for v in &t {
            let _ = write!(csv, ",{}", ns(*v));
        }
        let counts_of = |c: Option<&Counts>| {
            (
                arithmetic(c.and_then(|c| c.g)),
                arithmetic(c.and_then(|c| c.jac)),
            )
        };
        let (sg, sj) = counts_of(straight);
        let (rg, rj) = counts_of(recursive);
        let _ = write!(csv, ",{g_form},{j_form},{sg},{sj},{rg},{rj}");
        let mut speedups = String::new();
        for (side, f) in SPEEDUPS {
            let ours = format!("{side}_{f}");
            let theirs = format!("dynibo_{f}");
            let ratio = session.ratio(&group(n), &theirs, &ours);
            let range = session.ratio_range(&group(n), &theirs, &ours);
            match (ratio, range) {
                (Some(x), Some((lo, hi))) => {
                    let _ = write!(csv, ",{x:.4},{lo:.4},{hi:.4}");
                    let _ = write!(speedups, " {ours} {x:.2}x ({lo:.2}..{hi:.2})");
                }
                _ => csv.push_str(",,,"),
            }
        }
        csv.push('\n');
        speedup_lines.push(format!("{n:>3} |{speedups}"));
        println!(
            "{n:>3} | {g_form:>9} {:>7} {:>9.1} | {j_form:>9} {:>7} {:>9.1} | {:>9.1} {:>9.1} | straight {sg:>6} {sj:>6} {:>9.1} {:>9.1} | recursive {rg:>6} {rj:>6} {:>9.1} {:>9.1}",
            cell(g, OperationCount::arithmetic),
            t[0],
            cell(j, OperationCount::arithmetic),
            t[1],
            t[2],
            t[3],
            t[6],
            t[7],
            t[8],
            t[9]
        );
        if let Some(g) = g {
            series[0].push((n, g.arithmetic() as f64));
        }
        if let Some(j) = j {
            series[1].push((n, j.arithmetic() as f64));
        }
        for (k, v) in t.iter().enumerate() {
            series[k + 2].push((n, *v));
        }
    }
    println!(
        "\ndynibo / generated, median over rounds of the per-round ratio (range over rounds):"
    );
    for line in &speedup_lines {
        println!("{line}");
    }
    println!("\nlog-log slope (exponent of n): all n / n >= 8");
    let labels = ["g ops", "J ops"]
        .into_iter()
        .chain(sides)
        .collect::<Vec<_>>();
    for (label, s) in labels.iter().zip(&series) {
        let all = exponent(s, 0).unwrap_or(f64::NAN);
        let big = exponent(s, 8).unwrap_or(f64::NAN);
        println!("  {label:<14} {all:>5.2} / {big:>5.2}");
    }
    write_results("scaling.csv", &csv);
}
