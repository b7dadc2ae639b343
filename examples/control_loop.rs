//! A 1 kHz force-control loop: the lesson's 2R arm slides its tip up and down the wall
//! `x = x0` while pressing on it with 20 N. Each tick computes the feed-forward torques
//!
//! ```text
//! τ = g(q) + J_φ(q)ᵀ λ,   λ = 20 N
//! ```
//!
//! with one call of the generated `evaluate` (gravity compensation plus the contact force, in
//! one pass of shared trigonometry), without allocating. The clock is simulated — 2000 ticks of
//! 1 ms, run back to back without sleeping — and each tick's computation is timed.
//! A counting allocator checks that the loop allocates nothing.
//!
//! Run with `cargo run --release --example control_loop` (debug builds are several times
//! slower).

use constrained_statics::nalgebra::{SVector, Vector2};
use constrained_statics::solve::multipliers;
use constrained_statics::{ConstrainedStatics, Wrench};
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Counts heap allocations (all threads) and forwards to the system allocator.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call unchanged to `System`, which upholds the `GlobalAlloc` contract.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: same layout, same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by `System` with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: as for `dealloc`, and `new_size` is the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The lesson's 2R arm (lengths m, masses kg at mid-link, gravity m/s² along −y); its tip `ee`
/// touches the wall `x = x0` from the left. The contact's outward normal is `−x̂` (towards the
/// robot), `φ` is the penetration depth `x − x0`, and `λ ≥ 0` is the force in newtons with
/// which the tip pushes into the wall.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(contact(wall, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0))]
struct WallArm {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

const ARM: WallArm = WallArm {
    l1: 1.0,
    l2: 0.7,
    m1: 2.0,
    m2: 1.0,
    g: 9.81,
    x0: 1.2,
};

/// Loop rate, Hz, and number of ticks (2 s of simulated time).
const RATE_HZ: f64 = 1000.0;
const TICKS: usize = 2000;
/// Desired contact force, N.
const PRESS_N: f64 = 20.0;

/// The joint angles (elbow up, `q2 < 0`) that put the tip at `(x, y)`: closed-form 2R inverse kinematics,
/// standing in for the encoders of a real arm.
fn measured_q(x: f64, y: f64) -> Vector2<f64> {
    let (l1, l2) = (ARM.l1, ARM.l2);
    let c2 = ((x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let q2 = -c2.acos();
    let q1 = y.atan2(x) - (l2 * q2.sin()).atan2(l1 + l2 * q2.cos());
    Vector2::new(q1, q2)
}

fn main() {
    let dt = 1.0 / RATE_HZ;
    let no_load = [Wrench::zero()];
    let press = SVector::<f64, 1>::new(PRESS_N);
    let mut tau = Vector2::zeros();
    let mut q = Vector2::zeros();
    let mut max_phi = 0.0f64;
    let (mut total, mut worst) = (Duration::ZERO, Duration::ZERO);

    let allocations_before = ALLOCATIONS.load(Ordering::Relaxed);
    for tick in 0..TICKS {
        // The tip slides along the wall, 0.2 m up and down at 0.5 Hz.
        let t = tick as f64 * dt;
        q = measured_q(ARM.x0, 0.2 * (std::f64::consts::PI * t).sin());

        let start = Instant::now();
        let e = black_box(&ARM).evaluate(black_box(&q), &no_load, &press);
        let elapsed = start.elapsed();

        tau = e.actuator_torque;
        max_phi = max_phi.max(e.constraints[0].abs());
        total += elapsed;
        worst = worst.max(elapsed);
    }
    let allocations = ALLOCATIONS.load(Ordering::Relaxed) - allocations_before;

    // What the clock itself costs: the same pair of reads around nothing.
    let mut clock = Duration::ZERO;
    for _ in 0..TICKS {
        let start = Instant::now();
        clock += black_box(start).elapsed();
    }

    let mean_ns = total.as_nanos() as f64 / TICKS as f64;
    println!(
        "2R arm pressing the wall x0 = {} m with λ = {PRESS_N} N while sliding along it",
        ARM.x0
    );
    println!(
        "{TICKS} ticks at {RATE_HZ} Hz ({} s simulated, no sleeping), τ = g(q) + J_φᵀλ from evaluate()",
        TICKS as f64 * dt
    );
    println!(
        "time per tick: mean {mean_ns:.0} ns, max {} ns, of which ~{:.0} ns reading the clock ({} build)",
        worst.as_nanos(),
        clock.as_nanos() as f64 / TICKS as f64,
        if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        }
    );
    println!("heap allocations in the loop: {allocations}");
    println!("largest |φ| (tip off the wall) = {max_phi:.1e} m");
    println!(
        "final q = ({:.4}°, {:.4}°), τ = ({:.6}, {:.6}) N·m",
        q[0].to_degrees(),
        q[1].to_degrees(),
        tau[0],
        tau[1]
    );

    // Cross-checks, outside the loop: the torques are exactly g + J_φᵀλ, and the multiplier
    // solver recovers the 20 N from them.
    let check = ARM.gravity_torque(&q) + ARM.constraint_jacobian(&q).transpose() * press;
    assert!((tau - check).norm() <= 1e-12 * (1.0 + tau.norm()));
    let lambda = multipliers(&ARM, &q, &tau, &no_load)
        .expect("balanced")
        .lambda[0];
    println!("multipliers() recovers λ = {lambda:.9} N from the final torques");
    assert!((lambda - PRESS_N).abs() < 1e-9);
    assert_eq!(allocations, 0, "the control loop allocated");
}
