//! The sine-and-cosine kernel (`math::sin_cos_simd`, what generated loops and AVX builds call)
//! against libm's `sincos` per angle and against the kernel in the build's own lanes only
//! (`math::sin_cos_build_lanes`: 2 on the SSE2 baseline), for arrays of 2 to 8, 12, 29 and 48
//! angles (a short chain, an A1 foot, a G1 ankle, the Panda, an A1, a G1, the longest chain of
//! the scaling bench). On an x86-64 `std` build for the baseline the kernel runs arrays of 3
//! angles or more in 4 lanes when the machine has AVX (`statics-runtime/src/math/simd/x86.rs`),
//! so for 2 the two kernel sides are the same code. The `*_chained` sides make each array wait
//! for the previous one (latency); the others let consecutive arrays overlap (throughput).
//!
//! Inputs: 256 arrays of angles uniform in ±π (SplitMix64, fixed seed); each side produces
//! the same values on both kernel sides (checked before timing: the same bits, or within an ulp
//! where the machine runs the fused kernel and the build's lanes are not fused). Interleaved
//! rounds as in every
//! bench here.
//!
//! `cargo bench -p statics-bench --bench trig` (rounds: `STATICS_BENCH_ROUNDS`, default 7).

mod common;

use common::timed;

use constrained_statics::math::{sin_cos_build_lanes, sin_cos_simd};
use criterion::Throughput;
use statics_bench::report::{keep, round_id, rounds, Comparison, Session, Summary, BATCH};
use statics_reference::SplitMix64;
use std::hint::black_box;

fn libm<const M: usize>(x: [f64; M]) -> ([f64; M], [f64; M]) {
    let (mut s, mut c) = ([0.0; M], [0.0; M]);
    for i in 0..M {
        (s[i], c[i]) = x[i].sin_cos();
    }
    (s, c)
}

/// Every array through `f`, each shifted by a millionth of the previous array's first sine, so
/// that no call can start before the previous one has finished.
#[inline(always)]
fn chained<const M: usize>(x: &[[f64; M]], f: impl Fn([f64; M]) -> ([f64; M], [f64; M])) {
    let mut carry = 0.0;
    for a in black_box(x) {
        let (s, c) = f(a.map(|v| v + carry));
        carry = s[0] * 1e-6;
        keep((s, c));
    }
}

fn inputs<const M: usize>(seed: u64) -> Vec<[f64; M]> {
    let mut rng = SplitMix64::new(seed);
    let x: Vec<[f64; M]> = (0..BATCH)
        .map(|_| core::array::from_fn(|_| (rng.next_f64() * 2.0 - 1.0) * core::f64::consts::PI))
        .collect();
    for a in &x {
        let ((s, c), (sb, cb)) = (sin_cos_simd(*a), sin_cos_build_lanes(*a));
        for (v, w) in s.iter().chain(&c).zip(sb.iter().chain(&cb)) {
            assert!(
                (v - w).abs() <= f64::EPSILON * w.abs(),
                "kernel {v} against {w}"
            );
        }
    }
    x
}

fn group<const M: usize>(c: &mut criterion::Criterion, name: &str, round: &str, x: &[[f64; M]]) {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(BATCH as u64));
    timed(&mut g, "kernel", round, || {
        for a in black_box(x) {
            keep(sin_cos_simd(*a));
        }
    });
    timed(&mut g, "build_lanes", round, || {
        for a in black_box(x) {
            keep(sin_cos_build_lanes(*a));
        }
    });
    timed(&mut g, "libm", round, || {
        for a in black_box(x) {
            keep(libm(*a));
        }
    });
    // Latency: each array waits for the previous one's sines (as a loop of generated code
    // waits for its angles before anything else), instead of overlapping with it.
    timed(&mut g, "kernel_chained", round, || chained(x, sin_cos_simd));
    timed(&mut g, "build_lanes_chained", round, || {
        chained(x, sin_cos_build_lanes)
    });
    timed(&mut g, "libm_chained", round, || chained(x, libm));
    g.finish();
}

fn main() {
    let session = Session::new(rounds(7));
    let mut c = common::criterion(&session);
    let (x2, x3, x4, x5) = (
        inputs::<2>(2),
        inputs::<3>(3),
        inputs::<4>(4),
        inputs::<5>(5),
    );
    let (x6, x7, x8, x12) = (
        inputs::<6>(6),
        inputs::<7>(7),
        inputs::<8>(8),
        inputs::<12>(12),
    );
    let (x29, x48) = (inputs::<29>(29), inputs::<48>(48));
    for r in 0..session.rounds() {
        let round = round_id(r);
        group(&mut c, "trig_2", &round, &x2);
        group(&mut c, "trig_3", &round, &x3);
        group(&mut c, "trig_4", &round, &x4);
        group(&mut c, "trig_5", &round, &x5);
        group(&mut c, "trig_6", &round, &x6);
        group(&mut c, "trig_7", &round, &x7);
        group(&mut c, "trig_8", &round, &x8);
        group(&mut c, "trig_12", &round, &x12);
        group(&mut c, "trig_29", &round, &x29);
        group(&mut c, "trig_48", &round, &x48);
    }
    c.final_summary();

    let mut s = Summary::new();
    let groups = [
        ("trig_2", "2 angles"),
        ("trig_3", "3 angles"),
        ("trig_4", "4 angles"),
        ("trig_5", "5 angles"),
        ("trig_6", "6 angles"),
        ("trig_7", "7 angles"),
        ("trig_8", "8 angles"),
        ("trig_12", "12 angles"),
        ("trig_29", "29 angles"),
        ("trig_48", "48 angles"),
    ];
    for (group, what) in groups {
        for (side, baseline, label) in [
            ("kernel", "libm", "libm"),
            ("kernel", "build_lanes", "build's lanes"),
            ("kernel_chained", "libm_chained", "libm, chained"),
            (
                "kernel_chained",
                "build_lanes_chained",
                "build's lanes, chained",
            ),
        ] {
            let what = format!("{what}: {side} / {label}");
            s.compare(
                &session,
                &Comparison {
                    group,
                    what: &what,
                    side,
                    baseline,
                    target: "-",
                },
            );
        }
    }
    s.finish("trig");
}
