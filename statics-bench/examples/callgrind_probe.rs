//! Instruction counts as a second opinion on the timings (repeatable under load): each case
//! of the benchmarks is a `#[no_mangle] #[inline(never)]` function `probe_<case>` that
//! evaluates one side once on each of the benchmark's inputs; `callgrind.py` runs
//!
//! ```text
//! valgrind --tool=callgrind --collect-atstart=no --toggle-collect=probe_<case> \
//!     target/release/examples/callgrind_probe <case> <repetitions>
//! ```
//!
//! and divides the instructions collected inside `probe_<case>` (callees such as `sin` and
//! `cos` included) by the number of evaluations. The same functions are disassembled by
//! `check_no_panic.py`, which checks that the generated cases contain no call to a panic.
//!
//! `cargo run --release -p statics-bench --example callgrind_probe -- <case> <repetitions>`;
//! without arguments it lists the cases; with `formulas` it prints the Panda's
//! `FORMULAS_TEXT`.

#[path = "../benches/support/mod.rs"]
mod support;

use constrained_statics::nalgebra::SVector;
use constrained_statics::{F64x4, FrameId};
use statics_bench::panda::{
    evaluate_by_pieces, flange, flange_nomimic, panda_inputs, reference, tcp_on_plane, trig_floor,
    Panda, PandaInput, PandaNoMimic, PandaOnPlane, PandaRecursive,
};
use statics_bench::planar::{hand_written, planar_inputs, seed_numeric, PlanarInput, SEED_ARM};
use statics_bench::report::BATCH;
use statics_reference::RefRobot;
use std::hint::black_box;

// --- generated code (checked for panics by check_no_panic.py) ---

#[no_mangle]
#[inline(never)]
pub fn probe_2r_generated(inputs: &[PlanarInput]) {
    for x in inputs {
        black_box(SEED_ARM.actuator_torque(&x.q, &x.wrenches, &x.lambda));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_g(inputs: &[PandaInput]) {
    for x in inputs {
        black_box(Panda.gravity_torque(&x.q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_g_recursive(inputs: &[PandaInput]) {
    for x in inputs {
        black_box(PandaRecursive.gravity_torque(&x.q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_jac_recursive(inputs: &[PandaInput], f: FrameId<PandaRecursive>) {
    for x in inputs {
        black_box(PandaRecursive.frame_jacobian(f, &x.q));
    }
}

/// Four configurations per call (`F64x4`), packed outside the probe.
#[no_mangle]
#[inline(never)]
pub fn probe_panda_g_lanes(lanes: &[SVector<F64x4, 8>]) {
    for q in lanes {
        black_box(Panda.gravity_torque(q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_jac_lanes(lanes: &[SVector<F64x4, 8>], f: FrameId<Panda>) {
    for q in lanes {
        black_box(Panda.frame_jacobian(f, q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_g_nomimic(inputs: &[PandaInput]) {
    for x in inputs {
        black_box(PandaNoMimic.gravity_torque(&x.q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_jac(inputs: &[PandaInput], f: FrameId<Panda>) {
    for x in inputs {
        black_box(Panda.frame_jacobian(f, &x.q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_jac_nomimic(inputs: &[PandaInput], f: FrameId<PandaNoMimic>) {
    for x in inputs {
        black_box(PandaNoMimic.frame_jacobian(f, &x.q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_actuator_nomimic(inputs: &[PandaInput]) {
    for x in inputs {
        black_box(PandaNoMimic.actuator_torque(&x.q, &x.wrenches, &SVector::zeros()));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_stiffness(inputs: &[PandaInput]) {
    for x in inputs {
        black_box(Panda.gravity_stiffness(&x.q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_evaluate(inputs: &[PandaInput]) {
    for x in inputs {
        black_box(PandaOnPlane.evaluate(&x.q, &x.wrenches, &x.lambda));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_panda_pieces(inputs: &[PandaInput], tcp: FrameId<PandaOnPlane>) {
    for x in inputs {
        black_box(evaluate_by_pieces(&PandaOnPlane, tcp, x));
    }
}

// --- the other sides ---

#[no_mangle]
#[inline(never)]
pub fn probe_2r_hand(inputs: &[PlanarInput]) {
    for x in inputs {
        black_box(hand_written(&SEED_ARM, &x.q, &x.wrenches[0], x.lambda[0]));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_2r_numeric(inputs: &[PlanarInput]) {
    for x in inputs {
        black_box(seed_numeric::actuator_torque(
            &SEED_ARM,
            &x.q,
            &x.wrenches[0],
            x.lambda[0],
        ));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_trig_floor(inputs: &[PandaInput]) {
    for x in inputs {
        black_box(trig_floor(&x.q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_dynibo_g(d: &mut support::Dynibo, inputs: &[support::DyniboInput], out: &mut [f64]) {
    for y in inputs {
        d.robot.gravity(&y.q, &[], out).expect("gravity");
        black_box(&*out);
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_dynibo_jac(
    d: &mut support::Dynibo,
    link: dynibo::LinkId,
    inputs: &[support::DyniboInput],
    out: &mut [f64],
) {
    for y in inputs {
        d.robot.jacobian(&y.q, link, out).expect("jacobian");
        black_box(&*out);
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_dynibo_actuator(
    d: &mut support::Dynibo,
    inputs: &[support::DyniboInput],
    out: &mut [f64],
) {
    for y in inputs {
        d.robot
            .gravity(&y.q, &y.load, out)
            .expect("gravity with a load");
        black_box(&*out);
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_reference_g(r: &RefRobot, qs: &[Vec<f64>]) {
    for q in qs {
        black_box(r.gravity_torque(q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_reference_jac(r: &RefRobot, qs: &[Vec<f64>]) {
    for q in qs {
        black_box(r.frame_jacobian("panda_link8", q).expect("flange"));
    }
}

/// Every case: (name, whether it is generated code).
pub const CASES: [(&str, bool); 22] = [
    ("2r_generated", true),
    ("2r_hand", false),
    ("2r_numeric", false),
    ("panda_g", true),
    ("panda_g_nomimic", true),
    ("panda_g_recursive", true),
    ("panda_jac_recursive", true),
    ("panda_g_lanes", true),
    ("panda_jac_lanes", true),
    ("trig_floor", false),
    ("dynibo_g", false),
    ("reference_g", false),
    ("panda_jac", true),
    ("panda_jac_nomimic", true),
    ("dynibo_jac", false),
    ("reference_jac", false),
    ("panda_actuator_nomimic", true),
    ("dynibo_actuator", false),
    ("panda_stiffness", true),
    ("panda_evaluate", true),
    ("panda_pieces", true),
    ("none", false),
];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("formulas") {
        // What the generated Panda code computes (V, g, frame origins), common
        // subexpressions named: `callgrind_probe formulas`.
        print!("{}", Panda::FORMULAS_TEXT);
        return;
    }
    if args.len() < 3 {
        println!("usage: callgrind_probe <case> <repetitions>; cases (name generated):");
        for (c, g) in CASES {
            println!("{c} {g}");
        }
        println!("batch {BATCH}");
        return;
    }
    let case = args[1].as_str();
    let reps: usize = args[2].parse().expect("repetitions");
    let planar = planar_inputs(BATCH, 2024);
    let panda = panda_inputs(BATCH, 7);
    let (mut d, d_flange, d_inputs) = support::panda(&panda);
    let mut out_tau = vec![0.0; d.order.len()];
    let mut out_jac = vec![0.0; 6 * d.order.len()];
    let r = reference();
    let qs: Vec<Vec<f64>> = panda.iter().map(|x| x.q.as_slice().to_vec()).collect();
    let (fl, fl_nm, tcp) = (flange(), flange_nomimic(), tcp_on_plane());
    let lanes: Vec<SVector<F64x4, 8>> = panda
        .chunks_exact(4)
        .map(|c| F64x4::pack(&[c[0].q, c[1].q, c[2].q, c[3].q]))
        .collect();
    for _ in 0..reps {
        match case {
            "2r_generated" => probe_2r_generated(&planar),
            "2r_hand" => probe_2r_hand(&planar),
            "2r_numeric" => probe_2r_numeric(&planar),
            "panda_g" => probe_panda_g(&panda),
            "panda_g_recursive" => probe_panda_g_recursive(&panda),
            "panda_jac_recursive" => probe_panda_jac_recursive(
                &panda,
                PandaRecursive::frame("panda_hand_tcp").expect("the TCP"),
            ),
            "panda_g_lanes" => probe_panda_g_lanes(&lanes),
            "panda_jac_lanes" => probe_panda_jac_lanes(&lanes, fl),
            "panda_g_nomimic" => probe_panda_g_nomimic(&panda),
            "trig_floor" => probe_trig_floor(&panda),
            "dynibo_g" => probe_dynibo_g(&mut d, &d_inputs, &mut out_tau),
            "reference_g" => probe_reference_g(&r, &qs),
            "panda_jac" => probe_panda_jac(&panda, fl),
            "panda_jac_nomimic" => probe_panda_jac_nomimic(&panda, fl_nm),
            "dynibo_jac" => probe_dynibo_jac(&mut d, d_flange, &d_inputs, &mut out_jac),
            "reference_jac" => probe_reference_jac(&r, &qs),
            "panda_actuator_nomimic" => probe_panda_actuator_nomimic(&panda),
            "dynibo_actuator" => probe_dynibo_actuator(&mut d, &d_inputs, &mut out_tau),
            "panda_stiffness" => probe_panda_stiffness(&panda),
            "panda_evaluate" => probe_panda_evaluate(&panda),
            "panda_pieces" => probe_panda_pieces(&panda, tcp),
            "none" => {}
            other => panic!("unknown case {other}"),
        }
    }
}
