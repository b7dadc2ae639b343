//! The Panda's payload capacity map: for 4096 configurations drawn uniformly within the joint
//! limits (fixed seed), the largest payload at `panda_hand_tcp` (centre of mass at the TCP,
//! gravity `[0, 0, −9.81]`, the URDF effort limits of `JOINT_LIMITS`), i.e.
//! `map::evaluate*` with a closure calling `capacity::payload_capacity` and keeping `max`
//! (`NaN` where no payload can be held).
//!
//! Sides, each one criterion iteration over the whole map, in interleaved rounds:
//!
//! - `gravity_torque`, `frame_jacobian`, `frame_rotation`, `payload_capacity`: a plain loop
//!   calling `Panda.gravity_torque`, the TCP's `frame_jacobian` / `frame_rotation` (the
//!   three generated functions `payload_capacity` calls) or `payload_capacity` (whole report
//!   kept) per configuration, for context;
//! - `sequential`: `map::evaluate_sequential`;
//! - `with_threads_1`, `with_threads_2`: `map::evaluate_with_threads(1 | 2, ..)`, which
//!   builds its pool in every call;
//! - `pool_1`, `pool_2`: `map::evaluate` inside `ThreadPool::install` of a pool of 1 / 2
//!   threads built once, before the timing (the scaling without the pool's construction);
//! - `global`: `map::evaluate` on rayon's global pool (as a user calls it).
//!
//! `cargo bench -p statics-bench --bench capacity` (rounds: `STATICS_BENCH_ROUNDS`, default 7).

mod common;

use common::timed;

use constrained_statics::capacity::{payload_capacity, CapacityError, CapacityOptions};
use constrained_statics::map;
use constrained_statics::nalgebra::{DVector, SVector, Vector3};
use constrained_statics::FrameId;
use criterion::{SamplingMode, Throughput};
use statics_bench::panda::{reference, Panda};
use statics_bench::report::{keep, median, round_id, rounds, Comparison, Session, Summary};
use statics_reference::SplitMix64;
use std::hint::black_box;

/// Configurations in the map.
const CONFIGURATIONS: usize = 4096;
/// Seed of the configurations.
const SEED: u64 = 15;
/// The map's value where no payload `m ≥ 0` can be held.
const INFEASIBLE: f64 = f64::NAN;
/// The criterion group.
const GROUP: &str = "panda_capacity_map";

type Q = SVector<f64, 8>;

/// The map's quantity: the largest payload (kg) at the TCP, or [`INFEASIBLE`].
#[derive(Clone, Copy)]
struct Payload {
    tcp: FrameId<Panda>,
    gravity: Vector3<f64>,
    com: Vector3<f64>,
    options: CapacityOptions,
}

impl Payload {
    fn new() -> Payload {
        Payload {
            tcp: Panda::frame("panda_hand_tcp").expect("the Panda has a TCP"),
            gravity: Vector3::new(0.0, 0.0, -9.81),
            com: Vector3::zeros(),
            options: CapacityOptions::default(),
        }
    }

    #[inline]
    fn report(&self, q: &Q) -> Result<constrained_statics::capacity::Capacity<8>, CapacityError> {
        payload_capacity(&Panda, self.tcp, q, &self.gravity, &self.com, &self.options)
    }

    #[inline]
    fn max(&self, q: &Q) -> f64 {
        self.report(q).map_or(INFEASIBLE, |c| c.max)
    }
}

/// What the map holds: counts and quantiles, and an independent check of every entry against
/// statics-reference's gravity torque and TCP Jacobian.
fn describe_and_check(qs: &[Q], out: &[f64], payload: &Payload) -> Vec<String> {
    let reference = reference();
    let effort: Vec<f64> = Panda::JOINT_LIMITS.iter().map(|l| l.effort).collect();
    let gravity = payload.gravity;
    // g(q) and the torque per kilogram at the TCP, J_linᵀ (−gravity), from the reference.
    let parts = |q: &Q| {
        let q = q.as_slice();
        let g = reference.gravity_torque(q);
        let j = reference
            .frame_jacobian("panda_hand_tcp", q)
            .expect("the reference has the TCP");
        let t = j.rows(0, 3).transpose() * (-gravity);
        (g, t)
    };
    let within = |(g, t): &(DVector<f64>, DVector<f64>), m: f64, slack: f64| {
        (0..8).all(|i| (g[i] + m * t[i]).abs() <= effort[i] * (1.0 + slack))
    };
    let (mut infeasible, mut unlimited, mut counterweight) = (0, 0, 0);
    let mut finite = Vec::new();
    let mut limiting = [0usize; 8];
    for (q, &m) in qs.iter().zip(out) {
        let report = payload.report(q);
        match report {
            Err(CapacityError::Infeasible { .. }) => {
                assert!(m.is_nan());
                infeasible += 1;
                // The robot cannot hold itself, and no payload up to 100 kg helps.
                let p = parts(q);
                assert!(!within(&p, 0.0, 1e-9), "infeasible but holds itself");
                for k in 0..=1000 {
                    assert!(
                        !within(&p, 0.1 * f64::from(k), -1e-9),
                        "infeasible but holds"
                    );
                }
            }
            Err(e) => panic!("payload_capacity: {e}"),
            Ok(c) => {
                assert_eq!(m.to_bits(), c.max.to_bits());
                if c.min > 0.0 {
                    counterweight += 1;
                }
                if c.is_unlimited() {
                    unlimited += 1;
                    continue;
                }
                finite.push(m);
                limiting[c.max_limit.expect("a finite capacity has a limit").joint] += 1;
                // Held just below the capacity, over a limit just above it.
                let p = parts(q);
                assert!(within(&p, m * (1.0 - 1e-9), 1e-9), "below max: {m}");
                assert!(!within(&p, m * (1.0 + 1e-6) + 1e-9, 0.0), "above max: {m}");
                assert!(within(&p, c.min, 1e-9), "at min");
            }
        }
    }
    finite.sort_by(f64::total_cmp);
    let quantile = |p: f64| finite[((finite.len() - 1) as f64 * p).round() as usize];
    let mut lines = vec![format!(
        "map of {} configurations: {} finite capacities, {} unlimited, {} infeasible, {} needing a minimum payload",
        qs.len(),
        finite.len(),
        unlimited,
        infeasible,
        counterweight
    )];
    if !finite.is_empty() {
        lines.push(format!(
            "payload capacity (kg): min {:.3}, 10% {:.3}, median {:.3}, 90% {:.3}, max {:.3}",
            finite[0],
            quantile(0.1),
            quantile(0.5),
            quantile(0.9),
            finite[finite.len() - 1]
        ));
    }
    lines.push(format!(
        "limiting joint (1-based) of the finite capacities: {}",
        limiting
            .iter()
            .enumerate()
            .filter(|(_, &n)| n > 0)
            .map(|(j, n)| format!("q{}: {n}", j + 1))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    lines
}

fn main() {
    let session = Session::with_batch(rounds(7), CONFIGURATIONS);
    let mut c = common::criterion(&session);

    let reference = reference();
    let mut rng = SplitMix64::new(SEED);
    let qs: Vec<Q> = (0..CONFIGURATIONS)
        .map(|_| Q::from_column_slice(&reference.random_configuration(&mut rng)))
        .collect();
    for q in &qs {
        for (x, l) in q.iter().zip(&Panda::JOINT_LIMITS) {
            assert!(l.contains(*x), "configuration outside the joint limits");
        }
    }
    let payload = Payload::new();
    let quantity = |q: &Q| payload.max(q);

    // The pools of the pool-reusing sides, built once.
    let pools: Vec<rayon::ThreadPool> = [1, 2]
        .iter()
        .map(|&n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .expect("a thread pool")
        })
        .collect();
    let global_threads = rayon::current_num_threads();

    // Every side computes the same map, bit for bit; check it, and the map itself.
    let mut expected = vec![0.0; CONFIGURATIONS];
    map::evaluate_sequential(&qs, &mut expected, quantity).expect("lengths");
    let mut out = vec![0.0; CONFIGURATIONS];
    let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
    for threads in [1, 2] {
        out.fill(0.0);
        map::evaluate_with_threads(threads, &qs, &mut out, quantity).expect("pool");
        assert!(same(&out, &expected), "evaluate_with_threads({threads})");
    }
    for pool in &pools {
        out.fill(0.0);
        pool.install(|| map::evaluate(&qs, &mut out, quantity))
            .expect("lengths");
        assert!(
            same(&out, &expected),
            "pool of {}",
            pool.current_num_threads()
        );
    }
    out.fill(0.0);
    map::evaluate(&qs, &mut out, quantity).expect("lengths");
    assert!(same(&out, &expected), "global pool");
    let map_notes = describe_and_check(&qs, &expected, &payload);
    println!("sequential, rayon (1, 2 threads, pools reused, global pool of {global_threads}) give the same map bit for bit; checked against statics-reference");
    for line in &map_notes {
        println!("{line}");
    }

    for r in 0..session.rounds() {
        let round = round_id(r);
        let round = round.as_str();

        let mut g = c.benchmark_group(GROUP);
        g.throughput(Throughput::Elements(CONFIGURATIONS as u64));
        // An iteration is a whole map (~1 ms): equal iteration counts per sample.
        g.sampling_mode(SamplingMode::Flat);
        timed(&mut g, "gravity_torque", round, || {
            for q in black_box(&qs) {
                keep(Panda.gravity_torque(q));
            }
        });
        timed(&mut g, "frame_jacobian", round, || {
            for q in black_box(&qs) {
                keep(Panda.frame_jacobian(payload.tcp, q));
            }
        });
        timed(&mut g, "frame_rotation", round, || {
            for q in black_box(&qs) {
                keep(Panda.frame_rotation(payload.tcp, q));
            }
        });
        timed(&mut g, "payload_capacity", round, || {
            for q in black_box(&qs) {
                black_box(payload.report(q)).ok();
            }
        });
        timed(&mut g, "sequential", round, || {
            map::evaluate_sequential(black_box(&qs), &mut out, quantity).expect("lengths");
            black_box(&out);
        });
        for threads in [1, 2] {
            timed(&mut g, &format!("with_threads_{threads}"), round, || {
                map::evaluate_with_threads(threads, black_box(&qs), &mut out, quantity)
                    .expect("pool");
                black_box(&out);
            });
        }
        for pool in &pools {
            let side = format!("pool_{}", pool.current_num_threads());
            timed(&mut g, &side, round, || {
                pool.install(|| map::evaluate(black_box(&qs), &mut out, quantity))
                    .expect("lengths");
                black_box(&out);
            });
        }
        timed(&mut g, "global", round, || {
            map::evaluate(black_box(&qs), &mut out, quantity).expect("lengths");
            black_box(&out);
        });
        g.finish();
    }
    c.final_summary();

    let mut s = Summary::new();
    let rows = [
        (
            "payload_capacity / gravity_torque alone",
            "payload_capacity",
            "gravity_torque",
            "-",
        ),
        (
            "sequential map / payload_capacity loop",
            "sequential",
            "payload_capacity",
            "~1",
        ),
        (
            "with_threads(1) / sequential",
            "with_threads_1",
            "sequential",
            "~1",
        ),
        ("pool of 1 / sequential", "pool_1", "sequential", "~1"),
        (
            "with_threads(2) / sequential",
            "with_threads_2",
            "sequential",
            "-> 0.5",
        ),
        ("pool of 2 / sequential", "pool_2", "sequential", "-> 0.5"),
        ("pool of 2 / pool of 1", "pool_2", "pool_1", "-> 0.5"),
        (
            "with_threads(2) / with_threads(1)",
            "with_threads_2",
            "with_threads_1",
            "-> 0.5",
        ),
        ("global pool / sequential", "global", "sequential", "-> 0.5"),
        (
            "with_threads(2) / pool of 2 (pool build)",
            "with_threads_2",
            "pool_2",
            "-",
        ),
    ];
    for (what, side, baseline, target) in rows {
        s.compare(
            &session,
            &Comparison {
                group: GROUP,
                what,
                side,
                baseline,
                target,
            },
        );
    }
    s.note(&format!(
        "\n{:<18} {:>8} {:>14} {:>12} {:>18}",
        "side", "threads", "ns per config", "map (us)", "configs/s per core"
    ));
    let mut csv = String::from("side,threads,ns_per_configuration,map_us,configurations_per_s_per_core,per_core_min,per_core_max\n");
    let sides = [
        ("gravity_torque", 1),
        ("frame_jacobian", 1),
        ("frame_rotation", 1),
        ("payload_capacity", 1),
        ("sequential", 1),
        ("with_threads_1", 1),
        ("pool_1", 1),
        ("with_threads_2", 2),
        ("pool_2", 2),
        ("global", global_threads),
    ];
    for (side, threads) in sides {
        let per_round = session.per_call_ns(GROUP, side);
        let Some(ns) = median(per_round.clone()) else {
            s.note(&format!("{side:<18} not measured in this run"));
            continue;
        };
        let per_core = |ns: f64| 1e9 / ns / threads as f64;
        let lo = per_round.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = per_round.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        s.note(&format!(
            "{side:<18} {threads:>8} {ns:>14.2} {:>12.1} {:>18.3e}   (rounds {:.3e}..{:.3e})",
            ns * CONFIGURATIONS as f64 * 1e-3,
            per_core(ns),
            per_core(hi),
            per_core(lo)
        ));
        csv.push_str(&format!(
            "{side},{threads},{ns:.3},{:.3},{:.1},{:.1},{:.1}\n",
            ns * CONFIGURATIONS as f64 * 1e-3,
            per_core(ns),
            per_core(hi),
            per_core(lo)
        ));
    }
    if let (Some(g), Some(j), Some(r), Some(p)) = (
        session.median_ns(GROUP, "gravity_torque"),
        session.median_ns(GROUP, "frame_jacobian"),
        session.median_ns(GROUP, "frame_rotation"),
        session.median_ns(GROUP, "payload_capacity"),
    ) {
        s.note(&format!(
            "payload_capacity {p:.1} ns per configuration; the generated functions it calls, each alone: g {g:.1} + J_tcp {j:.1} + R_tcp {r:.1} = {:.1} ns",
            g + j + r
        ));
    }
    // Operation counts of the generated functions payload_capacity calls (`frame_pose`, rotation
    // and origin, stands for `frame_rotation`, which is not counted on its own).
    for (name, o) in Panda::OPERATION_COUNTS
        .iter()
        .filter(|(n, _)| *n == "gravity_torque" || n.contains("panda_hand_tcp"))
    {
        s.note(&format!(
            "Panda::{name}: {} arithmetic, {} sin_cos, {} sin/cos",
            o.arithmetic(),
            o.sin_cos,
            o.trig
        ));
    }
    s.note("");
    for line in &map_notes {
        s.note(line);
    }
    s.finish("capacity");
    statics_bench::report::write_results("capacity_sides.csv", &csv);
}
