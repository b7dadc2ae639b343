//! Instruction counts of the `sympy_cse` bench's sides (a load-independent second opinion, as
//! `callgrind_probe.rs` is for the other benches): each side is a `#[no_mangle]
//! #[inline(never)]` function `probe_<case>` that evaluates it once on each of the bench's 256
//! inputs. Run
//!
//! ```text
//! cargo build --release -p statics-bench --example sympy_probe
//! valgrind --tool=callgrind --collect-atstart=no --toggle-collect=probe_<case> \
//!     --callgrind-out-file=/dev/null target/release/examples/sympy_probe <case> 100
//! ```
//!
//! and divide the instructions collected by 100 × 256 (sin, cos and sincos included).
//! Without arguments it lists the cases.

use constrained_statics::nalgebra::SVector;
use constrained_statics::FrameId;
use statics_bench::panda::{panda_inputs, Panda};
use statics_bench::report::BATCH;
use statics_bench::sympy_panda::{
    gravity_torque_sympy, gravity_torque_sympy_default, hand_tcp_jacobian_sympy,
    hand_tcp_jacobian_sympy_default,
};
use std::hint::black_box;

#[no_mangle]
#[inline(never)]
pub fn probe_g_generated(qs: &[SVector<f64, 8>]) {
    for q in qs {
        black_box(Panda.gravity_torque(q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_g_sympy_basic(qs: &[SVector<f64, 8>]) {
    for q in qs {
        black_box(gravity_torque_sympy(q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_g_sympy_default(qs: &[SVector<f64, 8>]) {
    for q in qs {
        black_box(gravity_torque_sympy_default(q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_j_generated(qs: &[SVector<f64, 8>], tcp: FrameId<Panda>) {
    for q in qs {
        black_box(Panda.frame_jacobian(tcp, q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_j_sympy_basic(qs: &[SVector<f64, 8>]) {
    for q in qs {
        black_box(hand_tcp_jacobian_sympy(q));
    }
}

#[no_mangle]
#[inline(never)]
pub fn probe_j_sympy_default(qs: &[SVector<f64, 8>]) {
    for q in qs {
        black_box(hand_tcp_jacobian_sympy_default(q));
    }
}

const CASES: [&str; 6] = [
    "g_generated",
    "g_sympy_basic",
    "g_sympy_default",
    "j_generated",
    "j_sympy_basic",
    "j_sympy_default",
];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        println!("usage: sympy_probe <case> <repetitions>; cases:");
        for c in CASES {
            println!("{c}");
        }
        println!("batch {BATCH}");
        return;
    }
    let reps: usize = args[2].parse().expect("repetitions");
    let qs: Vec<SVector<f64, 8>> = panda_inputs(BATCH, 7).iter().map(|x| x.q).collect();
    let tcp = Panda::frame("panda_hand_tcp").expect("the Panda has a TCP");
    for _ in 0..reps {
        match args[1].as_str() {
            "g_generated" => probe_g_generated(&qs),
            "g_sympy_basic" => probe_g_sympy_basic(&qs),
            "g_sympy_default" => probe_g_sympy_default(&qs),
            "j_generated" => probe_j_generated(&qs, tcp),
            "j_sympy_basic" => probe_j_sympy_basic(&qs),
            "j_sympy_default" => probe_j_sympy_default(&qs),
            other => panic!("unknown case {other}"),
        }
    }
}
