//! The Panda from URDF: generated gravity torque, flange Jacobian, actuator torque with one
//! wrench, gravity stiffness and the fused `evaluate`, against dynibo 0.5.3 (on
//! `panda_nomimic.urdf`: dynibo rejects `<mimic>`; the generated code is benchmarked on the
//! same file for that comparison), against statics-reference (recursive numeric kinematics),
//! against the trigonometric floor (the six `sin_cos` that `g(q)` needs, nothing else: libm
//! and the SIMD kernel), and against a copy of the generated code as it was with one libm call
//! per angle (`statics_bench::libm_copy`).
//!
//! `cargo bench -p statics-bench --bench panda` (rounds: `STATICS_BENCH_ROUNDS`, default 7).

mod common;

use common::timed;
mod support;

use constrained_statics::nalgebra::SVector;
use constrained_statics::{Evaluation, F64x4, FrameId, Wrench};
use criterion::Throughput;
use statics_bench::libm_copy::{flange_jacobian_libm, gravity_torque_libm};
use statics_bench::panda::{
    evaluate_by_pieces, flange, flange_nomimic, kernel_floor, panda_inputs, reference,
    tcp_on_plane, trig_floor, Panda, PandaInput, PandaNoMimic, PandaOnPlane,
};
use statics_bench::report::{keep, round_id, rounds, Comparison, Session, Summary, BATCH};
use std::hint::black_box;

// The pieces of `evaluate` as calls the optimiser cannot merge (as when they are made from
// different places of a program).
#[inline(never)]
fn potential_alone(r: &PandaOnPlane, q: &SVector<f64, 8>) -> f64 {
    r.potential(q)
}
#[inline(never)]
fn gravity_alone(r: &PandaOnPlane, q: &SVector<f64, 8>) -> SVector<f64, 8> {
    r.gravity_torque(q)
}
#[inline(never)]
fn constraints_alone(r: &PandaOnPlane, q: &SVector<f64, 8>) -> SVector<f64, 1> {
    r.constraints(q)
}
#[inline(never)]
fn constraint_jacobian_alone(
    r: &PandaOnPlane,
    q: &SVector<f64, 8>,
) -> constrained_statics::nalgebra::SMatrix<f64, 1, 8> {
    r.constraint_jacobian(q)
}
#[inline(never)]
fn jacobian_alone(
    r: &PandaOnPlane,
    f: FrameId<PandaOnPlane>,
    q: &SVector<f64, 8>,
) -> constrained_statics::nalgebra::SMatrix<f64, 6, 8> {
    r.frame_jacobian(f, q)
}
#[inline(never)]
fn actuator_alone(
    r: &PandaOnPlane,
    q: &SVector<f64, 8>,
    w: &[Wrench; 1],
    l: &SVector<f64, 1>,
) -> SVector<f64, 8> {
    r.actuator_torque(q, w, l)
}

fn pieces_separately(
    r: &PandaOnPlane,
    tcp: FrameId<PandaOnPlane>,
    x: &PandaInput,
) -> Evaluation<f64, 8, 1, 1> {
    Evaluation {
        potential: potential_alone(r, &x.q),
        gravity_torque: gravity_alone(r, &x.q),
        constraints: constraints_alone(r, &x.q),
        constraint_jacobian: constraint_jacobian_alone(r, &x.q),
        site_jacobians: [jacobian_alone(r, tcp, &x.q)],
        actuator_torque: actuator_alone(r, &x.q, &x.wrenches, &x.lambda),
    }
}

fn main() {
    let session = Session::new(rounds(7));
    let mut c = common::criterion(&session);

    let inputs = panda_inputs(BATCH, 7);
    let (mut dyn_robot, dyn_flange, dyn_inputs) = support::panda(&inputs);
    support::check_panda(&mut dyn_robot, dyn_flange, &inputs, &dyn_inputs);
    let reference = reference();
    let reference_q: Vec<Vec<f64>> = inputs.iter().map(|x| x.q.as_slice().to_vec()).collect();
    let (fl, fl_nm, tcp) = (flange(), flange_nomimic(), tcp_on_plane());
    let no_lambda = SVector::<f64, 0>::zeros();
    {
        // The reference agrees with the generated code on the mimic file.
        let mut worst = 0.0_f64;
        for (x, q) in inputs.iter().zip(&reference_q) {
            let g = reference.gravity_torque(q);
            worst = worst.max(
                (Panda.gravity_torque(&x.q) - SVector::<f64, 8>::from_column_slice(g.as_slice()))
                    .amax(),
            );
            let j = reference.frame_jacobian("panda_link8", q).expect("flange");
            let jg = Panda.frame_jacobian(fl, &x.q);
            for (a, b) in jg.iter().zip(j.iter()) {
                worst = worst.max((a - b).abs());
            }
            // The fused pass associates some sums differently: equal to rounding.
            let e = PandaOnPlane.evaluate(&x.q, &x.wrenches, &x.lambda);
            let p = evaluate_by_pieces(&PandaOnPlane, tcp, x);
            worst = worst
                .max((e.potential - p.potential).abs())
                .max((e.gravity_torque - p.gravity_torque).amax())
                .max((e.constraints - p.constraints).amax())
                .max((e.constraint_jacobian - p.constraint_jacobian).amax())
                .max((e.site_jacobians[0] - p.site_jacobians[0]).amax())
                .max((e.actuator_torque - p.actuator_torque).amax());
        }
        assert!(worst < 1e-10, "reference vs generated: {worst}");
        // The libm copy: the same statements, other sines and cosines (within an ulp or so).
        let mut libm = 0.0_f64;
        for x in &inputs {
            libm = libm
                .max((Panda.gravity_torque(&x.q) - gravity_torque_libm(&x.q)).amax())
                .max((Panda.frame_jacobian(fl, &x.q) - flange_jacobian_libm(&x.q)).amax());
            let (k, l) = (kernel_floor(&x.q), trig_floor(&x.q));
            for (a, b) in k.iter().zip(&l) {
                libm = libm.max((a - b).abs());
            }
        }
        assert!(libm < 1e-12, "generated vs its libm copy: {libm}");
        println!("generated (SIMD sin_cos) vs the libm copy, max |Δ|: {libm:.1e}");
        println!("statics-reference vs generated (panda.urdf) and evaluate vs its pieces, max |Δ|: {worst:.1e}");
    }
    // Four configurations per call: the same 256 inputs, packed in fours outside the timed
    // code (per configuration = iteration / 256, as for the other sides).
    let lanes: Vec<SVector<F64x4, 8>> = inputs
        .chunks_exact(4)
        .map(|c| F64x4::pack(&[c[0].q, c[1].q, c[2].q, c[3].q]))
        .collect();
    for (c, q) in inputs.chunks_exact(4).zip(&lanes) {
        let (g, j) = (
            F64x4::unpack(&Panda.gravity_torque(q)),
            F64x4::unpack(&Panda.frame_jacobian(fl, q)),
        );
        // The lanes' sines are the SIMD kernel's, the scalar's libm's on the default build:
        // equal to rounding, not bit for bit (`tests/lanes.rs` checks the bits).
        for i in 0..4 {
            let dg = (g[i] - Panda.gravity_torque(&c[i].q)).abs().max();
            let dj = (j[i] - Panda.frame_jacobian(fl, &c[i].q)).abs().max();
            assert!(dg < 1e-12 && dj < 1e-12, "lanes: |Δg| {dg:e}, |ΔJ| {dj:e}");
        }
    }
    let n = dyn_robot.order.len();
    let mut out_tau = vec![0.0; n];
    let mut out_jac = vec![0.0; 6 * n];

    for r in 0..session.rounds() {
        let round = round_id(r);
        let round = round.as_str();

        let mut g = c.benchmark_group("panda_gravity");
        g.throughput(Throughput::Elements(BATCH as u64));
        timed(&mut g, "generated", round, || {
            for x in black_box(&inputs) {
                keep(Panda.gravity_torque(&x.q));
            }
        });
        timed(&mut g, "generated_nomimic", round, || {
            for x in black_box(&inputs) {
                keep(PandaNoMimic.gravity_torque(&x.q));
            }
        });
        timed(&mut g, "dynibo", round, || {
            for y in black_box(&dyn_inputs) {
                dyn_robot
                    .robot
                    .gravity(&y.q, &[], &mut out_tau)
                    .expect("gravity");
                black_box(&out_tau);
            }
        });
        timed(&mut g, "reference", round, || {
            for q in black_box(&reference_q) {
                keep(reference.gravity_torque(q));
            }
        });
        timed(&mut g, "generated_libm", round, || {
            for x in black_box(&inputs) {
                keep(gravity_torque_libm(&x.q));
            }
        });
        timed(&mut g, "generated_lanes", round, || {
            for q in black_box(&lanes) {
                keep(Panda.gravity_torque(q));
            }
        });
        timed(&mut g, "trig_floor", round, || {
            for x in black_box(&inputs) {
                keep(trig_floor(&x.q));
            }
        });
        timed(&mut g, "kernel_floor", round, || {
            for x in black_box(&inputs) {
                keep(kernel_floor(&x.q));
            }
        });
        g.finish();

        let mut g = c.benchmark_group("panda_jacobian");
        g.throughput(Throughput::Elements(BATCH as u64));
        timed(&mut g, "generated", round, || {
            for x in black_box(&inputs) {
                keep(Panda.frame_jacobian(fl, &x.q));
            }
        });
        timed(&mut g, "generated_nomimic", round, || {
            for x in black_box(&inputs) {
                keep(PandaNoMimic.frame_jacobian(fl_nm, &x.q));
            }
        });
        timed(&mut g, "generated_libm", round, || {
            for x in black_box(&inputs) {
                keep(flange_jacobian_libm(&x.q));
            }
        });
        timed(&mut g, "generated_lanes", round, || {
            for q in black_box(&lanes) {
                keep(Panda.frame_jacobian(fl, q));
            }
        });
        timed(&mut g, "dynibo", round, || {
            for y in black_box(&dyn_inputs) {
                dyn_robot
                    .robot
                    .jacobian(&y.q, dyn_flange, &mut out_jac)
                    .expect("jacobian");
                black_box(&out_jac);
            }
        });
        timed(&mut g, "reference", round, || {
            for q in black_box(&reference_q) {
                keep(reference.frame_jacobian("panda_link8", q).expect("flange"));
            }
        });
        g.finish();

        let mut g = c.benchmark_group("panda_actuator");
        g.throughput(Throughput::Elements(BATCH as u64));
        timed(&mut g, "generated", round, || {
            for x in black_box(&inputs) {
                keep(Panda.actuator_torque(&x.q, &x.wrenches, &no_lambda));
            }
        });
        timed(&mut g, "generated_nomimic", round, || {
            for x in black_box(&inputs) {
                keep(PandaNoMimic.actuator_torque(&x.q, &x.wrenches, &no_lambda));
            }
        });
        timed(&mut g, "dynibo", round, || {
            for y in black_box(&dyn_inputs) {
                dyn_robot
                    .robot
                    .gravity(&y.q, &y.load, &mut out_tau)
                    .expect("gravity with a load");
                black_box(&out_tau);
            }
        });
        g.finish();

        let mut g = c.benchmark_group("panda_stiffness");
        g.throughput(Throughput::Elements(BATCH as u64));
        timed(&mut g, "generated", round, || {
            for x in black_box(&inputs) {
                keep(Panda.gravity_stiffness(&x.q));
            }
        });
        timed(&mut g, "reference_fd", round, || {
            for q in black_box(&reference_q) {
                keep(reference.gravity_stiffness_fd(q));
            }
        });
        g.finish();

        let mut g = c.benchmark_group("panda_evaluate");
        g.throughput(Throughput::Elements(BATCH as u64));
        timed(&mut g, "evaluate", round, || {
            for x in black_box(&inputs) {
                keep(PandaOnPlane.evaluate(&x.q, &x.wrenches, &x.lambda));
            }
        });
        timed(&mut g, "pieces_inlined", round, || {
            for x in black_box(&inputs) {
                keep(evaluate_by_pieces(&PandaOnPlane, tcp, x));
            }
        });
        timed(&mut g, "pieces_separate", round, || {
            for x in black_box(&inputs) {
                keep(pieces_separately(&PandaOnPlane, tcp, x));
            }
        });
        g.finish();
    }
    c.final_summary();

    let mut s = Summary::new();
    let rows = [
        (
            "panda_gravity",
            "g(q) nomimic: generated / dynibo",
            "generated_nomimic",
            "dynibo",
            "<= 0.167 (6x faster)",
        ),
        (
            "panda_gravity",
            "g(q): generated / statics-reference",
            "generated",
            "reference",
            "-",
        ),
        (
            "panda_gravity",
            "g(q): generated / trig floor (6 sin_cos)",
            "generated",
            "trig_floor",
            "-> 1",
        ),
        (
            "panda_gravity",
            "g(q) nomimic: generated / trig floor",
            "generated_nomimic",
            "trig_floor",
            "-> 1",
        ),
        (
            "panda_gravity",
            "g(q): generated (SIMD sin_cos) / its libm copy",
            "generated",
            "generated_libm",
            "< 1",
        ),
        (
            "panda_gravity",
            "g(q) per configuration: F64x4 lanes / scalar generated",
            "generated_lanes",
            "generated",
            "< 1",
        ),
        (
            "panda_gravity",
            "g(q) per configuration: F64x4 lanes / dynibo (nomimic)",
            "generated_lanes",
            "dynibo",
            "-",
        ),
        (
            "panda_gravity",
            "6 sin_cos: SIMD kernel / libm",
            "kernel_floor",
            "trig_floor",
            "< 1",
        ),
        (
            "panda_gravity",
            "g(q): generated / kernel floor (6 angles, one sin_cos_array)",
            "generated",
            "kernel_floor",
            "-",
        ),
        (
            "panda_gravity",
            "g(q): mimic file / nomimic file (generated)",
            "generated",
            "generated_nomimic",
            "-",
        ),
        (
            "panda_jacobian",
            "J flange nomimic: generated / dynibo",
            "generated_nomimic",
            "dynibo",
            "<= 0.25 (4x faster)",
        ),
        (
            "panda_jacobian",
            "J flange: generated (SIMD sin_cos) / its libm copy",
            "generated",
            "generated_libm",
            "< 1",
        ),
        (
            "panda_jacobian",
            "J flange per configuration: F64x4 lanes / scalar generated",
            "generated_lanes",
            "generated",
            "< 1",
        ),
        (
            "panda_jacobian",
            "J flange: generated / statics-reference",
            "generated",
            "reference",
            "-",
        ),
        (
            "panda_actuator",
            "tau_a 1 wrench nomimic: generated / dynibo",
            "generated_nomimic",
            "dynibo",
            "-",
        ),
        (
            "panda_stiffness",
            "dg/dq: generated / reference FD",
            "generated",
            "reference_fd",
            "-",
        ),
        (
            "panda_evaluate",
            "evaluate / pieces inlined",
            "evaluate",
            "pieces_inlined",
            "< 1",
        ),
        (
            "panda_evaluate",
            "evaluate / pieces not inlined",
            "evaluate",
            "pieces_separate",
            "< 1",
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
    for (group, side) in [
        ("panda_gravity", "generated"),
        ("panda_gravity", "generated_nomimic"),
        ("panda_gravity", "generated_libm"),
        ("panda_gravity", "generated_lanes"),
        ("panda_jacobian", "generated_lanes"),
        ("panda_gravity", "dynibo"),
        ("panda_gravity", "kernel_floor"),
        ("panda_gravity", "trig_floor"),
        ("panda_jacobian", "generated"),
        ("panda_jacobian", "generated_nomimic"),
        ("panda_jacobian", "generated_libm"),
        ("panda_evaluate", "evaluate"),
        ("panda_actuator", "generated"),
        ("panda_stiffness", "generated"),
        ("panda_jacobian", "dynibo"),
    ] {
        if let Some(t) = session.median_ns(group, side) {
            s.note(&format!(
                "{group}/{side}: {t:.2} ns per call (per configuration for generated_lanes)"
            ));
        }
    }
    // Operation counts of the generated functions (OPERATION_COUNTS), for the table.
    let pieces = [
        "potential",
        "gravity_torque",
        "constraints",
        "constraint_jacobian",
        "frame_jacobian(panda_hand_tcp)",
        "actuator_torque",
    ];
    let count = |table: &[(&str, constrained_statics::OperationCount)], name: &str| {
        table
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, o)| *o)
            .unwrap_or_default()
    };
    for (robot, table) in [
        ("Panda", &Panda::OPERATION_COUNTS[..]),
        ("PandaNoMimic", &PandaNoMimic::OPERATION_COUNTS[..]),
        ("PandaOnPlane", &PandaOnPlane::OPERATION_COUNTS[..]),
    ] {
        for name in [
            "gravity_torque",
            "frame_jacobian(panda_link8)",
            "actuator_torque",
            "gravity_stiffness",
            "evaluate",
        ] {
            let o = count(table, name);
            s.note(&format!(
                "{robot}::{name}: {} arithmetic ({} add, {} mul, {} neg, {} div), {} sin_cos, {} sin/cos",
                o.arithmetic(),
                o.adds,
                o.muls,
                o.negs,
                o.divs,
                o.sin_cos,
                o.trig
            ));
        }
    }
    let separate: u32 = pieces
        .iter()
        .map(|p| count(&PandaOnPlane::OPERATION_COUNTS, p).arithmetic())
        .sum();
    let trig: u32 = pieces
        .iter()
        .map(|p| count(&PandaOnPlane::OPERATION_COUNTS, p).sin_cos)
        .sum();
    s.note(&format!(
        "PandaOnPlane pieces of evaluate one by one: {separate} arithmetic, {trig} sin_cos in total"
    ));
    s.finish("panda");
}
