//! The seed's 2R arm on a wall: `τ_a = g + J_eeᵀ w + J_φᵀ λ` with one wrench and one
//! constraint, generated vs the hand-written closed form vs the seed's numeric approach
//! (central differences of the potential, explicit Jacobians), on the same random inputs.
//!
//! `cargo bench -p statics-bench --bench seed_2r` (rounds: `STATICS_BENCH_ROUNDS`, default 7).

mod common;

use criterion::{BenchmarkId, Throughput};
use statics_bench::planar::{agreement, hand_written, planar_inputs, seed_numeric, SEED_ARM};
use statics_bench::report::{keep, round_id, rounds, Comparison, Session, Summary, BATCH};
use std::hint::black_box;

const GROUP: &str = "seed_2r";

fn main() {
    let session = Session::new(rounds(7));
    let mut c = common::criterion(&session);

    let inputs = planar_inputs(BATCH, 2024);
    let (hand, fd) = agreement(&inputs);
    assert!(hand < 1e-12, "generated vs hand-written: {hand}");
    assert!(fd < 1e-6, "generated vs finite differences: {fd}");
    println!("max |Δτ| over the inputs: hand-written {hand:.1e}, finite differences {fd:.1e}");

    for r in 0..session.rounds() {
        let round = round_id(r);
        let mut g = c.benchmark_group(GROUP);
        g.throughput(Throughput::Elements(BATCH as u64));
        g.bench_function(BenchmarkId::new("generated", &round), |b| {
            b.iter(|| {
                for x in black_box(&inputs) {
                    keep(SEED_ARM.actuator_torque(&x.q, &x.wrenches, &x.lambda));
                }
            })
        });
        g.bench_function(BenchmarkId::new("hand_written", &round), |b| {
            b.iter(|| {
                for x in black_box(&inputs) {
                    keep(hand_written(&SEED_ARM, &x.q, &x.wrenches[0], x.lambda[0]));
                }
            })
        });
        g.bench_function(BenchmarkId::new("seed_numeric", &round), |b| {
            b.iter(|| {
                for x in black_box(&inputs) {
                    keep(seed_numeric::actuator_torque(
                        &SEED_ARM,
                        &x.q,
                        &x.wrenches[0],
                        x.lambda[0],
                    ));
                }
            })
        });
        g.finish();
    }
    c.final_summary();

    let mut summary = Summary::new();
    summary.compare(
        &session,
        &Comparison {
            group: GROUP,
            what: "2R tau_a: generated / hand-written",
            side: "generated",
            baseline: "hand_written",
            target: "<= 1.05",
        },
    );
    summary.compare(
        &session,
        &Comparison {
            group: GROUP,
            what: "2R tau_a: generated / seed numeric (FD)",
            side: "generated",
            baseline: "seed_numeric",
            target: "<= 0.333 (3x faster)",
        },
    );
    summary.finish(GROUP);
}
