//! The Franka Emika Panda from the workspace's URDF fixtures.

use constrained_statics::nalgebra::{SVector, Vector1, Vector3};
use constrained_statics::{ConstrainedStatics, Evaluation, FrameId, Wrench};
use statics_reference::{load_fixture, RefRobot, SplitMix64};

/// `tests/robots/panda.urdf` (8 coordinates: 7 arm joints and the finger, whose twin is a
/// `<mimic>`), with one wrench site at the flange `panda_link8`. Gravity 9.81 m/s².
#[derive(ConstrainedStatics)]
#[statics(urdf = "../tests/robots/panda.urdf")]
#[statics(wrench(panda_link8))]
pub struct Panda;

/// [`Panda`] with `form = recursive`: `gravity_torque` and the frame functions as loops over
/// tables (`check_no_panic.py` checks their machine code too).
#[derive(ConstrainedStatics)]
#[statics(urdf = "../tests/robots/panda.urdf", form = recursive)]
#[statics(wrench(panda_link8))]
pub struct PandaRecursive;

/// `tests/robots/panda_nomimic.urdf` (the right finger welded instead of mimicking: 8
/// coordinates), for the comparison with dynibo, which rejects `<mimic>`. Gravity 9.80665
/// m/s², dynibo's fixed value. One wrench site at the flange.
#[derive(ConstrainedStatics)]
#[statics(urdf = "../tests/robots/panda_nomimic.urdf")]
#[statics(gravity = [0.0, 0.0, -9.80665], wrench(panda_link8))]
pub struct PandaNoMimic;

/// The Panda with a wrench site at the tool centre point and its flange held on the plane
/// `z = 0.3` (as in `tests/urdf.rs`): the robot of the `evaluate` comparison.
#[derive(ConstrainedStatics)]
#[statics(urdf = "../tests/robots/panda.urdf")]
#[statics(wrench(panda_hand_tcp), constraint(flange_height = panda_link8.z - 0.3))]
pub struct PandaOnPlane;

/// The flange of [`Panda`].
pub fn flange() -> FrameId<Panda> {
    Panda::frame("panda_link8").expect("the Panda has a flange")
}

/// The flange of [`PandaNoMimic`].
pub fn flange_nomimic() -> FrameId<PandaNoMimic> {
    PandaNoMimic::frame("panda_link8").expect("the Panda has a flange")
}

/// The tool centre point of [`PandaOnPlane`].
pub fn tcp_on_plane() -> FrameId<PandaOnPlane> {
    PandaOnPlane::frame("panda_hand_tcp").expect("the Panda has a TCP")
}

/// The reference robot of `panda.urdf` (gravity 9.81).
pub fn reference() -> RefRobot {
    load_fixture("panda.urdf")
}

/// The reference robot of `panda_nomimic.urdf`, with dynibo's gravity 9.80665.
pub fn reference_nomimic() -> RefRobot {
    let mut r = load_fixture("panda_nomimic.urdf");
    r.set_gravity(constrained_statics::nalgebra::Vector3::new(
        0.0, 0.0, -9.80665,
    ));
    r
}

/// One benchmark input.
#[derive(Clone, Copy, Debug)]
pub struct PandaInput {
    /// A configuration within the joint limits.
    pub q: SVector<f64, 8>,
    /// A wrench exerted by the robot at its wrench site, world axes (forces up to 50 N,
    /// moments up to 5 N·m).
    pub wrenches: [Wrench; 1],
    /// A multiplier for [`PandaOnPlane`]'s constraint.
    pub lambda: Vector1<f64>,
}

/// `count` random inputs, each coordinate uniform within its limits (both fixtures have the
/// same coordinates and limits, in the same order).
pub fn panda_inputs(count: usize, seed: u64) -> Vec<PandaInput> {
    let reference = reference();
    let mut rng = SplitMix64::new(seed);
    (0..count)
        .map(|_| {
            let q = SVector::<f64, 8>::from_column_slice(&reference.random_configuration(&mut rng));
            let mut v = |s: f64| rng.uniform(-s, s);
            let force = Vector3::new(v(50.0), v(50.0), v(50.0));
            let moment = Vector3::new(v(5.0), v(5.0), v(5.0));
            PandaInput {
                q,
                wrenches: [Wrench::exerted_by_robot(force, moment)],
                lambda: Vector1::new(v(40.0)),
            }
        })
        .collect()
}

/// The trigonometric floor of the Panda's `g(q)`: the six `sin_cos` it needs (joints 2–7; the
/// vertical first joint does not change the potential), and nothing else.
#[inline]
pub fn trig_floor(q: &SVector<f64, 8>) -> [f64; 12] {
    let mut out = [0.0; 12];
    for i in 0..6 {
        let (s, c) = q[i + 1].sin_cos();
        out[2 * i] = s;
        out[2 * i + 1] = c;
    }
    out
}

/// The same six angles through the generated code's kernel: one `math::kernel::sin_cos_array`
/// call (SIMD lanes), as `g(q)` evaluates them. (Until 2026-12-24 this called
/// `math::sin_cos_array`, which is libm on the default build, so on that build it timed libm
/// once robots of 3 angles or more had moved to `math::kernel::`.)
#[inline]
pub fn kernel_floor(q: &SVector<f64, 8>) -> [f64; 12] {
    let [[_, a2, a3, a4, a5, a6, a7, _]] = q.data.0;
    let (s, c) = constrained_statics::math::kernel::sin_cos_array([a2, a3, a4, a5, a6, a7]);
    let mut out = [0.0; 12];
    for (i, (s, c)) in s.into_iter().zip(c).enumerate() {
        out[2 * i] = s;
        out[2 * i + 1] = c;
    }
    out
}

/// What [`PandaOnPlane::evaluate`] returns, computed by calling the pieces one by one.
#[inline]
pub fn evaluate_by_pieces(
    r: &PandaOnPlane,
    tcp: FrameId<PandaOnPlane>,
    x: &PandaInput,
) -> Evaluation<f64, 8, 1, 1> {
    Evaluation {
        potential: r.potential(&x.q),
        gravity_torque: r.gravity_torque(&x.q),
        constraints: r.constraints(&x.q),
        constraint_jacobian: r.constraint_jacobian(&x.q),
        site_jacobians: [r.frame_jacobian(tcp, &x.q)],
        actuator_torque: r.actuator_torque(&x.q, &x.wrenches, &x.lambda),
    }
}
