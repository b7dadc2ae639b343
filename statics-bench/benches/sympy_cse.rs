//! The Panda's generated gravity torque and hand-TCP Jacobian against SymPy's `cse`
//! straight-line code of the same file (`statics_bench::sympy_panda`, written by
//! `statics-bench/sympy/gen_panda_cse.py`): issue 16's "at least 2x faster than SymPy-cse
//! straight-line code, same compiler flags on both sides". Both sides are compiled in this
//! crate with the same flags, take the same `SVector<f64, 8>` and return the same nalgebra
//! types, and are timed in one run on the same inputs. SymPy's side comes in two variants,
//! `cse(exprs, optimizations='basic')` and SymPy's default `cse(exprs)`.
//!
//! `cargo bench -p statics-bench --bench sympy_cse` (rounds: `STATICS_BENCH_ROUNDS`, default
//! 7); for the native build, `RUSTFLAGS="-C target-cpu=native"
//! CARGO_TARGET_DIR=target-native cargo bench -p statics-bench --bench sympy_cse`.

mod common;

use common::timed;

use constrained_statics::nalgebra::SVector;
use constrained_statics::OperationCount;
use criterion::Throughput;
use statics_bench::panda::{panda_inputs, Panda};
use statics_bench::report::{keep, round_id, rounds, Comparison, Session, Summary, BATCH};
use statics_bench::sympy_panda::{
    gravity_torque_sympy, gravity_torque_sympy_default, hand_tcp_jacobian_sympy,
    hand_tcp_jacobian_sympy_default, OPERATION_COUNTS,
};
use std::hint::black_box;

/// The 1-, 5- and 15-minute load averages, if the system says.
fn load() -> Option<String> {
    let text = std::fs::read_to_string("/proc/loadavg").ok()?;
    Some(
        text.split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" "),
    )
}

fn main() {
    let load_before = load();
    let session = Session::new(rounds(7));
    let mut c = common::criterion(&session);

    let inputs = panda_inputs(BATCH, 7);
    let qs: Vec<SVector<f64, 8>> = inputs.iter().map(|x| x.q).collect();
    let tcp = Panda::frame("panda_hand_tcp").expect("the Panda has a TCP");
    {
        // The sides compute the same thing (tests/sympy_panda.rs checks it on 1000 more).
        let mut worst = 0.0_f64;
        for q in &qs {
            let (g, j) = (Panda.gravity_torque(q), Panda.frame_jacobian(tcp, q));
            for gs in [gravity_torque_sympy(q), gravity_torque_sympy_default(q)] {
                worst = worst.max((g - gs).amax() / g.amax().max(1.0));
            }
            for js in [
                hand_tcp_jacobian_sympy(q),
                hand_tcp_jacobian_sympy_default(q),
            ] {
                worst = worst.max((j - js).amax() / j.amax().max(1.0));
            }
        }
        assert!(worst < 1e-12, "generated vs SymPy: {worst}");
        println!("generated vs SymPy cse, max relative |Δ|: {worst:.1e}");
    }

    for r in 0..session.rounds() {
        let round = round_id(r);
        let round = round.as_str();

        let mut g = c.benchmark_group("sympy_gravity");
        g.throughput(Throughput::Elements(BATCH as u64));
        timed(&mut g, "generated", round, || {
            for q in black_box(&qs) {
                keep(Panda.gravity_torque(q));
            }
        });
        timed(&mut g, "sympy_basic", round, || {
            for q in black_box(&qs) {
                keep(gravity_torque_sympy(q));
            }
        });
        timed(&mut g, "sympy_default", round, || {
            for q in black_box(&qs) {
                keep(gravity_torque_sympy_default(q));
            }
        });
        g.finish();

        let mut g = c.benchmark_group("sympy_jacobian");
        g.throughput(Throughput::Elements(BATCH as u64));
        timed(&mut g, "generated", round, || {
            for q in black_box(&qs) {
                keep(Panda.frame_jacobian(tcp, q));
            }
        });
        timed(&mut g, "sympy_basic", round, || {
            for q in black_box(&qs) {
                keep(hand_tcp_jacobian_sympy(q));
            }
        });
        timed(&mut g, "sympy_default", round, || {
            for q in black_box(&qs) {
                keep(hand_tcp_jacobian_sympy_default(q));
            }
        });
        g.finish();
    }
    c.final_summary();

    let mut s = Summary::new();
    let rows = [
        (
            "sympy_gravity",
            "g(q): generated / SymPy cse 'basic'",
            "generated",
            "sympy_basic",
            "<= 0.5 (2x faster)",
        ),
        (
            "sympy_gravity",
            "g(q): generated / SymPy cse default",
            "generated",
            "sympy_default",
            "<= 0.5 (2x faster)",
        ),
        (
            "sympy_jacobian",
            "J hand TCP: generated / SymPy cse 'basic'",
            "generated",
            "sympy_basic",
            "<= 0.5 (2x faster)",
        ),
        (
            "sympy_jacobian",
            "J hand TCP: generated / SymPy cse default",
            "generated",
            "sympy_default",
            "<= 0.5 (2x faster)",
        ),
    ];
    for (group, what, side, baseline, target) in rows {
        s.compare(
            &session,
            &Comparison {
                group,
                what,
                side,
                baseline,
                target,
            },
        );
    }
    for group in ["sympy_gravity", "sympy_jacobian"] {
        for side in ["generated", "sympy_basic", "sympy_default"] {
            if let Some(t) = session.median_ns(group, side) {
                s.note(&format!("{group}/{side}: {t:.2} ns per call"));
            }
        }
    }
    let derive = |name: &str| {
        Panda::OPERATION_COUNTS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, o)| *o)
            .unwrap_or_default()
    };
    for name in ["gravity_torque", "frame_jacobian(panda_hand_tcp)"] {
        let o: OperationCount = derive(name);
        s.note(&format!(
            "derive Panda::{name}: {} arithmetic ({} add, {} mul, {} neg, {} div), {} sin_cos, {} sin/cos",
            o.arithmetic(),
            o.adds,
            o.muls,
            o.negs,
            o.divs,
            o.sin_cos,
            o.trig
        ));
    }
    for (name, temporaries, ops) in OPERATION_COUNTS {
        let arithmetic: u32 = ops
            .iter()
            .filter(|(op, _)| !matches!(*op, "SIN" | "COS"))
            .map(|(_, n)| n)
            .sum();
        let list: Vec<String> = ops.iter().map(|(op, n)| format!("{n} {op}")).collect();
        s.note(&format!(
            "SymPy {name}: {arithmetic} arithmetic ({}), {temporaries} cse temporaries",
            list.join(", ")
        ));
    }
    if let (Some(before), Some(after)) = (load_before, load()) {
        s.note(&format!(
            "load average (1, 5, 15 min): {before} before, {after} after"
        ));
    }
    s.finish("sympy_cse");
}
