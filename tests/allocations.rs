//! Zero heap allocations: every generated function (of the 2R on a wall contact, the pendulum on
//! its rail, and the Franka Panda read from URDF) and every solver, counted by a global allocator
//! that wraps `System` and counts the allocations of the current thread (so the test harness's
//! other threads do not interfere).
//!
//! Each check runs many "ticks" — the first one included, so lazy initialisation would show —
//! and requires the count to be exactly zero. `counter_sees_allocations` proves the counter
//! works.

#[allow(dead_code)]
#[path = "../examples/four_bar.rs"]
mod four_bar;

#[allow(dead_code)]
#[path = "../examples/redundant_contacts.rs"]
mod redundant_contacts;

use constrained_statics::nalgebra::{SMatrix, SVector, Vector1, Vector2, Vector3};
use constrained_statics::solve::{
    check_unilateral, driven_torques, equilibrium, feasible_internal_force, kkt_step, multipliers,
    multipliers_least_squares, project, reaction_torques, svd, EquilibriumOptions,
    MultiplierOptions, ProjectionOptions,
};
use constrained_statics::{ConstrainedStatics, Notation, SolveError, Wrench};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;

/// Forwards to `System`, counting `alloc`, `alloc_zeroed` and `realloc` calls per thread.
struct Counting;

thread_local! {
    // `const` initialisation and no destructor: reading it never allocates.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn bump() {
    // `try_with`: the slot may be gone while the thread shuts down.
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

// SAFETY: every call is forwarded unchanged to `System`, which upholds the `GlobalAlloc`
// contract; the counter touches no allocator.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump();
        // SAFETY: the caller's layout and contract.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        bump();
        // SAFETY: as for `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump();
        // SAFETY: as for `dealloc`; `new_size` is the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Ticks per check.
const TICKS: usize = 200;

/// Heap allocations made on this thread by `TICKS` calls of `tick`.
fn allocations(mut tick: impl FnMut()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    for _ in 0..TICKS {
        tick();
    }
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn counter_sees_allocations() {
    assert_eq!(
        allocations(|| drop(black_box(Box::new(1u64)))),
        TICKS,
        "one Box per tick"
    );
    assert!(allocations(|| drop(black_box(format!("{}", black_box(7))))) >= TICKS);
}

/// The seed's 2R arm, its tip on the wall as a unilateral plane contact, with a wrench site.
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

/// The lesson's Problem 4: a pendulum whose end slides on the rail `x = x0`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(rail = tip.x - x0))]
struct Pendulum {
    l: f64,
    m: f64,
    g: f64,
    x0: f64,
}

/// The Panda from URDF, with a symbolic hand mass, a wrench site and an extra constraint.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand))]
#[statics(wrench(panda_hand_tcp), constraint(flange_height = panda_link8.z - 0.3))]
struct Panda {
    m_hand: f64,
}

const ARM: WallArm = WallArm {
    l1: 1.0,
    l2: 0.7,
    m1: 2.0,
    m2: 1.0,
    g: 9.81,
    x0: 1.0,
};

const PENDULUM: Pendulum = Pendulum {
    l: 0.8,
    m: 1.5,
    g: 9.81,
    x0: 0.3,
};

fn seed_q() -> Vector2<f64> {
    Vector2::new(40f64.to_radians(), 30f64.to_radians())
}

fn seed_push() -> [Wrench; 1] {
    [Wrench::force(Vector3::new(0.0, -20.0, 0.0))]
}

/// One tick of every inherent generated function and constant of a derived robot (every frame
/// for the frame functions); results go through `black_box`.
macro_rules! every_generated_function {
    ($robot:expr, $ty:ty, $q:expr, $wrenches:expr, $lambda:expr) => {{
        let (robot, q, wrenches, lambda) = (black_box(&$robot), &$q, &$wrenches, &$lambda);
        black_box(robot.potential(q));
        black_box(robot.gravity_torque(q));
        black_box(robot.gravity_stiffness(q));
        black_box((robot.weight_potential(q), robot.weight_torque(q)));
        black_box((robot.spring_potential(q), robot.spring_torque(q)));
        black_box(robot.spring_stiffness(q));
        black_box(<$ty>::SPRING_NAMES);
        black_box((<$ty>::INERTIAL_PARAMETERS, <$ty>::BASE_PARAMETERS));
        black_box(robot.inertial_parameters::<f64>());
        black_box(robot.potential_regressor(q));
        black_box(robot.gravity_regressor(q));
        black_box(robot.base_regressor(q));
        black_box(robot.base_parameter_map());
        for name in <$ty>::FRAME_NAMES {
            let f = <$ty>::frame(black_box(name)).expect("every listed frame resolves");
            black_box(robot.frame_position(f, q));
            black_box(robot.frame_rotation(f, q));
            black_box(robot.frame_jacobian(f, q));
        }
        black_box(robot.constraints(q));
        black_box(robot.contact_normals(q));
        black_box(robot.constraint_jacobian(q));
        black_box(robot.constraint_curvature(q, lambda));
        black_box(robot.wrench_torque(q, wrenches));
        black_box(robot.wrench_stiffness(q, wrenches));
        black_box(robot.actuator_torque(q, wrenches, lambda));
        black_box(robot.evaluate(q, wrenches, lambda));
        black_box(<$ty>::formulas(black_box(Notation::Text)));
        black_box(<$ty>::formulas(black_box(Notation::Latex)));
        black_box((
            <$ty>::FORMULAS_TEXT,
            <$ty>::FORMULAS_LATEX,
            <$ty>::OPERATION_COUNTS,
        ));
        black_box((
            <$ty>::JOINT_NAMES,
            <$ty>::CONSTRAINT_NAMES,
            <$ty>::UNILATERAL,
        ));
        black_box((<$ty>::WRENCH_FRAMES, <$ty>::DOF, <$ty>::CONSTRAINTS));
    }};
}

/// The same through the trait, with its provided methods.
fn through_the_trait<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    lambda: &SVector<f64, K>,
) where
    R: ConstrainedStatics<N, K, W>,
{
    let robot = black_box(robot);
    black_box(robot.potential(q));
    black_box(robot.gravity_torque(q));
    black_box(robot.gravity_stiffness(q));
    black_box((robot.weight_potential(q), robot.weight_torque(q)));
    black_box((robot.spring_potential(q), robot.spring_torque(q)));
    black_box((robot.spring_stiffness(q), R::SPRING_NAMES));
    for name in R::FRAME_NAMES {
        let f = R::frame(black_box(name)).expect("every listed frame resolves");
        black_box(robot.frame_position(f, q));
        black_box(robot.frame_rotation(f, q));
        black_box(robot.frame_jacobian(f, q));
        black_box(robot.frame_wrench_torque(f, q, &Wrench::force(Vector3::z())));
        black_box(R::frame_name(f));
    }
    black_box(robot.constraints(q));
    black_box(robot.contact_normals(q));
    black_box(robot.constraint_jacobian(q));
    black_box(robot.constraint_curvature(q, lambda));
    black_box(robot.wrench_torque(q, wrenches));
    black_box(robot.wrench_stiffness(q, wrenches));
    black_box(robot.actuator_torque(q, wrenches, lambda));
    black_box(robot.evaluate(q, wrenches, lambda));
}

#[test]
fn planar_2r_generated_functions_allocate_nothing() {
    let (q, push, lambda) = (seed_q(), seed_push(), Vector1::new(50.0));
    let tau = ARM.actuator_torque(&q, &push, &lambda);
    assert!(
        (tau[0] - (-68.93367494466963)).abs() < 1e-12,
        "the seed's arm"
    );
    let n = allocations(|| every_generated_function!(ARM, WallArm, q, push, lambda));
    assert_eq!(n, 0, "inherent functions, f64");
    let n = allocations(|| through_the_trait(&ARM, &q, &push, &lambda));
    assert_eq!(n, 0, "through the trait, f64");
    let (qf, pushf, lambdaf) = (
        q.cast::<f32>(),
        [Wrench::force(Vector3::new(0.0f32, -20.0, 0.0))],
        Vector1::new(50.0f32),
    );
    let n = allocations(|| every_generated_function!(ARM, WallArm, qf, pushf, lambdaf));
    assert_eq!(n, 0, "inherent functions, f32");
}

#[test]
fn pendulum_generated_functions_allocate_nothing() {
    let (q, lambda) = (Vector1::new(1.2), Vector1::new(3.0));
    let n = allocations(|| every_generated_function!(PENDULUM, Pendulum, q, [], lambda));
    assert_eq!(n, 0, "inherent functions");
    let n = allocations(|| through_the_trait(&PENDULUM, &q, &[], &lambda));
    assert_eq!(n, 0, "through the trait");
}

/// A pendulum with a spring of each kind.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(link(base), link(bob, mass = 1.0, com = [0.5, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(post, link = base, xyz = [0.0, 0.3, 0.0]), frame(tip, link = bob, xyz = [0.5, 0.0, 0.0]))]
#[statics(spring(torsion, joint = q, stiffness = k, rest = 0.2))]
#[statics(spring(balancer, between = [post, tip], stiffness = 30.0, rest_length = 0.0))]
#[statics(spring(coil, between = [post, tip], stiffness = 30.0, rest_length = 0.1))]
#[statics(spring(gas, between = [post, tip], force = -5.0))]
struct SprungPendulum {
    k: f64,
}

#[test]
fn sprung_generated_functions_and_stability_allocate_nothing() {
    let robot = SprungPendulum { k: 4.0 };
    let (q, lambda) = (Vector1::new(0.4), SVector::<f64, 0>::zeros());
    let n = allocations(|| every_generated_function!(robot, SprungPendulum, q, [], lambda));
    assert_eq!(n, 0, "inherent functions");
    let n = allocations(|| through_the_trait(&robot, &q, &[], &lambda));
    assert_eq!(n, 0, "through the trait");
    let options = constrained_statics::solve::StabilityOptions::default();
    let n = allocations(|| {
        let s =
            constrained_statics::solve::stability(black_box(&robot), &q, &[], &lambda, &options);
        black_box(s.expect("finite"));
    });
    assert_eq!(n, 0, "stability");
}

#[test]
fn urdf_panda_generated_functions_allocate_nothing() {
    let panda = Panda { m_hand: 0.73 };
    let q = SVector::<f64, 8>::from([0.1, -0.4, 0.2, -2.0, 0.1, 1.6, 0.7, 0.02]);
    let tcp = [Wrench::force(Vector3::new(0.0, 0.0, -5.0))];
    let lambda = Vector1::new(2.0);
    assert_eq!(Panda::FRAME_NAMES.len(), 13);
    let n = allocations(|| every_generated_function!(panda, Panda, q, tcp, lambda));
    assert_eq!(n, 0, "inherent functions");
    let n = allocations(|| through_the_trait(&panda, &q, &tcp, &lambda));
    assert_eq!(n, 0, "through the trait");
}

#[test]
fn multiplier_solvers_allocate_nothing() {
    let (q, push) = (seed_q(), seed_push());
    let tau = ARM.actuator_torque(&q, &push, &Vector1::new(50.0));
    let n = allocations(|| {
        let sol = multipliers(black_box(&ARM), &q, &tau, &push).expect("balanced");
        assert!((sol.lambda[0] - 50.0).abs() < 1e-9);
        black_box(check_unilateral(&sol));
        black_box(feasible_internal_force(&sol, 100.0).expect("λ = 50 N pushes"));
        black_box(reaction_torques(&ARM, &q, &sol.lambda).expect("finite"));
        black_box(
            multipliers_least_squares(&ARM, &q, &tau, &push, &MultiplierOptions::default())
                .expect("finite"),
        );
        // A failure path: torques no multiplier can balance.
        let err = multipliers(&ARM, &q, &(tau + Vector2::new(1.0, 1.0)), &push);
        assert!(matches!(err, Err(SolveError::Unbalanceable { .. })));
    });
    assert_eq!(n, 0, "multipliers on the 2R");

    // Three contacts on two joints: a one-dimensional internal-force nullspace and the simplex.
    let arm = redundant_contacts::corner_arm();
    let cq = redundant_contacts::corner_q();
    let ctau = redundant_contacts::corner_torques();
    let n = allocations(|| {
        let sol = multipliers(black_box(&arm), &cq, &ctau, &[]).expect("balanced");
        assert_eq!(sol.nullity, 1);
        let squeeze =
            feasible_internal_force(&sol, redundant_contacts::ETA_BOUND).expect("a squeeze exists");
        assert!(squeeze.pivots > 0 && squeeze.margin >= 0.0);
        black_box(squeeze);
    });
    assert_eq!(
        n, 0,
        "multipliers and feasible_internal_force on the corner"
    );
}

#[test]
fn equilibrium_projection_and_driven_torques_allocate_nothing() {
    let options = EquilibriumOptions::default();
    let n = allocations(|| {
        let root = equilibrium(
            black_box(&PENDULUM),
            &Vector1::new(2.0),
            &[],
            &Vector1::new(1.0),
            &Vector1::zeros(),
            &options,
        )
        .expect("converges");
        assert!(root.iterations > 0);
        black_box(root);
    });
    assert_eq!(n, 0, "equilibrium on the pendulum");

    let guess = SVector::<f64, 3>::from(four_bar::GUESS_DEG.map(f64::to_radians));
    let passive = SVector::<f64, 3>::zeros();
    let payload = [four_bar::payload()];
    let n = allocations(|| {
        let fb = black_box(&four_bar::FOUR_BAR);
        let closed = project(fb, &guess, &ProjectionOptions::default()).expect("closes");
        assert!(closed.iterations > 0);
        let driven =
            driven_torques(fb, &closed.q, &payload, four_bar::DRIVEN, &passive).expect("unique");
        black_box(driven);
    });
    assert_eq!(n, 0, "project and driven_torques on the four-bar");

    let (q, push) = (seed_q(), seed_push());
    let n = allocations(|| {
        let jt: SMatrix<f64, 2, 1> = ARM.constraint_jacobian(&q).transpose();
        black_box(svd(black_box(&jt)).expect("finite"));
        let h = ARM.gravity_stiffness(&q) + ARM.wrench_stiffness(&q, &push);
        let step = kkt_step(
            &h,
            &ARM.constraint_jacobian(&q),
            &Vector2::new(0.1, -0.2),
            &Vector1::new(0.01),
            None,
        );
        black_box(step.expect("regular"));
    });
    assert_eq!(n, 0, "svd and kkt_step");
}

/// A floating robot: a torso with a leg whose foot touches the ground (a contact that reads
/// the base pose) and a wrench site.
#[derive(ConstrainedStatics)]
#[statics(base = floating)]
#[statics(link(torso, mass = 10.0, com = [0.0, 0.0, 0.1]), link(leg, mass = 2.0, com = [0.0, 0.0, -0.2]))]
#[statics(joint(hip, revolute, parent = torso, child = leg, axis = y))]
#[statics(frame(foot, link = leg, xyz = [0.0, 0.0, -0.4]), wrench(foot))]
#[statics(contact(ground, frame = foot, plane = [0.0, 0.0, 1.0], friction = 0.6))]
struct Hopper;

/// Every `FloatingBase` function through the trait.
fn floating_functions<R, const N: usize, const V: usize, const K: usize, const W: usize>(
    robot: &R,
    base: &constrained_statics::nalgebra::Isometry3<f64>,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    lambda: &SVector<f64, K>,
) -> f64
where
    R: constrained_statics::FloatingBase<N, V, K, W>,
{
    let mut s = robot.floating_potential(base, q) + robot.floating_gravity_torque(base, q).sum();
    s += robot.floating_center_of_mass(base, q).sum();
    s += robot.floating_center_of_mass_jacobian(base, q).sum();
    s += robot.floating_constraints(base, q).sum() + robot.floating_contact_normals(base, q).sum();
    s += robot.floating_constraint_jacobian(base, q).sum();
    s += robot.floating_wrench_torque(base, q, wrenches).sum();
    s += robot
        .floating_actuator_torque(base, q, wrenches, lambda)
        .sum();
    for name in R::FRAME_NAMES {
        if let Some(f) = R::frame(name) {
            s += robot.floating_frame_position(f, base, q).sum();
            s += robot.floating_frame_rotation(f, base, q).sum();
            s += robot.floating_frame_jacobian(f, base, q).sum();
        }
    }
    s
}

#[test]
fn floating_base_functions_allocate_nothing() {
    let base = constrained_statics::nalgebra::Isometry3::new(
        Vector3::new(0.1, 0.2, 0.9),
        Vector3::new(0.1, -0.2, 0.3),
    );
    let (q, w, lambda) = (
        SVector::<f64, 1>::new(0.3),
        [Wrench::force(Vector3::new(1.0, 0.0, -50.0))],
        Vector1::new(10.0),
    );
    let n = allocations(|| {
        black_box(floating_functions(&Hopper, &base, &q, &w, &lambda));
        black_box(Hopper.contact_friction::<f64>());
    });
    assert_eq!(n, 0, "floating-base functions, f64");
}
