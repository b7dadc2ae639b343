//! Zero overhead: no generated function and no runtime solver touches the heap.
//!
//! A counting global allocator counts every allocation (and reallocation) made by the current
//! thread. Each call below is made with the counter armed and must leave it at zero:
//!
//! - every function the derive writes (`potential`, `gravity_torque`, `gravity_stiffness`,
//!   `frame_position` / `frame_rotation` / `frame_jacobian` / `frame_wrench_torque` of every
//!   frame, `constraints`, `contact_normals`, `constraint_jacobian`, `constraint_curvature`,
//!   `wrench_torque`, `wrench_stiffness`, `actuator_torque`, `evaluate`, `frame`, `formulas`)
//!   on the seed's 2R arm, the three Panda variants, a four-bar linkage and a contact arm;
//! - the solvers `multipliers`, `multipliers_least_squares`, `reaction_torques`,
//!   `check_unilateral`, `feasible_internal_force`, `equilibrium`, `project` and
//!   `driven_torques` on their fixed-size path (each call is checked to succeed, so the path
//!   measured is the real one, not an early error return).

use constrained_statics::nalgebra::{SVector, Vector1, Vector2, Vector3};
use constrained_statics::solve::{
    check_unilateral, driven_torques, equilibrium, feasible_internal_force, multipliers,
    multipliers_least_squares, project, reaction_torques, EquilibriumOptions, MultiplierOptions,
    ProjectionOptions,
};
use constrained_statics::{ConstrainedStatics, Notation, Wrench};
use statics_bench::panda::{panda_inputs, Panda, PandaNoMimic, PandaOnPlane};
use statics_bench::planar::{planar_inputs, Planar2R, SEED_ARM};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;

struct Counting;

thread_local! {
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn record() {
    // `try_with`: the allocator can run while thread-locals are being torn down.
    let armed = ARMED.try_with(Cell::get).unwrap_or(false);
    if armed {
        let _ = COUNT.try_with(|c| c.set(c.get() + 1));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        record();
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        record();
        // SAFETY: as above.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        record();
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Runs `f` with the counter armed; returns its value and the allocations it made.
fn allocations<R>(f: impl FnOnce() -> R) -> (R, usize) {
    COUNT.with(|c| c.set(0));
    ARMED.with(|a| a.set(true));
    let r = black_box(f());
    ARMED.with(|a| a.set(false));
    (r, COUNT.with(Cell::get))
}

/// Asserts that `f` allocates nothing, naming `what` otherwise.
#[track_caller]
fn assert_no_alloc<R>(what: &str, f: impl FnOnce() -> R) -> R {
    let (r, n) = allocations(f);
    assert_eq!(n, 0, "{what} made {n} heap allocation(s)");
    r
}

/// Every trait function at `q`, for every frame; returns the number of calls made.
fn every_generated_function<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    lambda: &SVector<f64, K>,
) -> usize
where
    R: ConstrainedStatics<N, K, W>,
{
    let mut calls = 0;
    let mut call = |what: &str, f: &mut dyn FnMut()| {
        assert_no_alloc(what, f);
        calls += 1;
    };
    call("potential", &mut || {
        black_box(robot.potential(q));
    });
    call("gravity_torque", &mut || {
        black_box(robot.gravity_torque(q));
    });
    call("gravity_stiffness", &mut || {
        black_box(robot.gravity_stiffness(q));
    });
    call("constraints", &mut || {
        black_box(robot.constraints(q));
    });
    call("contact_normals", &mut || {
        black_box(robot.contact_normals(q));
    });
    call("constraint_jacobian", &mut || {
        black_box(robot.constraint_jacobian(q));
    });
    call("constraint_curvature", &mut || {
        black_box(robot.constraint_curvature(q, lambda));
    });
    call("wrench_torque", &mut || {
        black_box(robot.wrench_torque(q, wrenches));
    });
    call("wrench_stiffness", &mut || {
        black_box(robot.wrench_stiffness(q, wrenches));
    });
    call("actuator_torque", &mut || {
        black_box(robot.actuator_torque(q, wrenches, lambda));
    });
    call("evaluate", &mut || {
        black_box(robot.evaluate(q, wrenches, lambda));
    });
    let probe =
        Wrench::exerted_by_robot(Vector3::new(1.0, -2.0, 3.0), Vector3::new(0.5, 0.1, -0.2));
    for name in R::FRAME_NAMES {
        let f = assert_no_alloc("frame lookup", || R::frame(name)).expect("frame");
        call("frame_position", &mut || {
            black_box(robot.frame_position(f, q));
        });
        call("frame_rotation", &mut || {
            black_box(robot.frame_rotation(f, q));
        });
        call("frame_jacobian", &mut || {
            black_box(robot.frame_jacobian(f, q));
        });
        call("frame_wrench_torque", &mut || {
            black_box(robot.frame_wrench_torque(f, q, &probe));
        });
        call("frame_name", &mut || {
            black_box(R::frame_name(f));
        });
    }
    calls
}

#[test]
fn the_counter_counts() {
    let (_, n) = allocations(|| vec![1.0_f64; 8]);
    assert_eq!(n, 1);
    let (_, n) = allocations(SVector::<f64, 8>::zeros);
    assert_eq!(n, 0);
}

#[test]
fn generated_functions_of_the_seed_arm_do_not_allocate() {
    for x in planar_inputs(20, 5) {
        let calls = every_generated_function(&SEED_ARM, &x.q, &x.wrenches, &x.lambda);
        assert_eq!(calls, 11 + 5 * Planar2R::FRAME_NAMES.len());
    }
    assert_no_alloc("formulas", || Planar2R::formulas(Notation::Latex));
    assert_no_alloc("OPERATION_COUNTS", || {
        black_box(Planar2R::OPERATION_COUNTS.len())
    });
}

#[test]
fn generated_functions_of_the_pandas_do_not_allocate() {
    let inputs = panda_inputs(10, 3);
    let none = SVector::<f64, 0>::zeros();
    for x in &inputs {
        every_generated_function(&Panda, &x.q, &x.wrenches, &none);
        every_generated_function(&PandaNoMimic, &x.q, &x.wrenches, &none);
        every_generated_function(&PandaOnPlane, &x.q, &x.wrenches, &x.lambda);
        // The inherent methods too (the trait forwards to them, but they are what users call).
        assert_no_alloc("inherent evaluate", || {
            PandaOnPlane.evaluate(&x.q, &x.wrenches, &x.lambda)
        });
        assert_no_alloc("inherent gravity_torque", || Panda.gravity_torque(&x.q));
        // Other scalars take the same path: f32.
        let q32 = x.q.map(|v| v as f32);
        assert_no_alloc("gravity_torque::<f32>", || {
            Panda.gravity_torque::<f32>(&q32)
        });
        assert_no_alloc("gravity_stiffness::<f32>", || {
            Panda.gravity_stiffness::<f32>(&q32)
        });
    }
    assert_no_alloc("formulas", || Panda::formulas(Notation::Text));
}

/// A planar four-bar closed by a loop closure, driven at the crank (as `examples/four_bar.rs`).
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(
    link(ground),
    link(crank, mass = 1.0, com = [0.15, 0.0, 0.0]),
    link(coupler, mass = 2.0, com = [0.5, 0.0, 0.0]),
    link(rocker, mass = 1.5, com = [0.4, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = ground, child = crank, axis = z))]
#[statics(joint(q2, revolute, parent = crank, child = coupler, axis = z, xyz = [0.3, 0.0, 0.0]))]
#[statics(joint(q3, revolute, parent = ground, child = rocker, axis = z, xyz = [1.1, 0.0, 0.0]))]
#[statics(
    frame(coupler_end, link = coupler, xyz = [1.0, 0.0, 0.0]),
    frame(rocker_end, link = rocker, xyz = [0.8, 0.0, 0.0]),
    frame(load, link = coupler, xyz = [0.6, 0.2, 0.0]),
    wrench(load)
)]
#[statics(closure(pin, frames = [coupler_end, rocker_end], axes = [x, y]))]
struct FourBar;

/// A yaw–shoulder–elbow arm whose tip touches a sphere (a unilateral contact).
#[derive(ConstrainedStatics)]
#[statics(
    link(base),
    link(turret, mass = 4.0, com = [0.0, 0.0, 0.1]),
    link(upper, mass = 2.5, com = [0.2, 0.0, 0.0]),
    link(fore, mass = 1.5, com = [0.15, 0.0, 0.0])
)]
#[statics(joint(yaw, revolute, parent = base, child = turret, axis = z, xyz = [0.0, 0.0, 0.4]))]
#[statics(joint(shoulder, revolute, parent = turret, child = upper, axis = y, xyz = [0.0, 0.0, 0.1]))]
#[statics(joint(elbow, revolute, parent = upper, child = fore, axis = y, xyz = [0.4, 0.0, 0.0]))]
#[statics(frame(tip, link = fore, xyz = [0.3, 0.0, 0.0]), wrench(tip))]
#[statics(contact(ball, frame = tip, sphere = [0.5, 0.0, 0.2], radius = 0.15))]
struct SphereArm;

#[test]
fn generated_functions_of_constrained_mechanisms_do_not_allocate() {
    let q = SVector::<f64, 3>::new(1.0, -0.4, 1.6);
    let w = [Wrench::force(Vector3::new(0.0, 20.0, 0.0))];
    every_generated_function(&FourBar, &q, &w, &Vector2::new(3.0, -1.0));
    every_generated_function(&SphereArm, &q, &w, &Vector1::new(10.0));
}

#[test]
fn solvers_do_not_allocate_on_their_fixed_size_path() {
    // The 2R arm on its wall: onto the wall, torques for a known λ, λ back, equilibrium.
    let arm = &SEED_ARM;
    let push = [Wrench::force(Vector3::new(0.0, -20.0, 0.0))];
    let guess = Vector2::new(40f64.to_radians(), 30f64.to_radians());
    let on_wall = assert_no_alloc("project", || {
        project(arm, &guess, &ProjectionOptions::default())
    })
    .expect("project converges");
    let q = on_wall.q;
    assert!(arm.constraints(&q)[0].abs() < 1e-10);
    let tau = arm.actuator_torque(&q, &push, &Vector1::new(50.0));
    let sol =
        assert_no_alloc("multipliers", || multipliers(arm, &q, &tau, &push)).expect("balanced");
    assert!((sol.lambda[0] - 50.0).abs() < 1e-8);
    let ls = assert_no_alloc("multipliers_least_squares", || {
        multipliers_least_squares(arm, &q, &tau, &push, &MultiplierOptions::default())
    })
    .expect("least squares");
    assert!((ls.lambda[0] - 50.0).abs() < 1e-8);
    let rt = assert_no_alloc("reaction_torques", || {
        reaction_torques(arm, &q, &sol.lambda)
    })
    .expect("reaction torques");
    assert!(rt[0].norm() > 0.0);
    let start = q + Vector2::new(0.05, -0.05);
    let eq = assert_no_alloc("equilibrium", || {
        equilibrium(
            arm,
            &tau,
            &push,
            &start,
            &Vector1::zeros(),
            &EquilibriumOptions::default(),
        )
    })
    .expect("equilibrium converges");
    assert!(eq.residual_norm < 1e-9);

    // The sphere contact: the unilateral check and the internal-force LP.
    let sq = assert_no_alloc("project (sphere)", || {
        project(
            &SphereArm,
            &SVector::<f64, 3>::new(0.1, 0.3, 0.9),
            &ProjectionOptions::default(),
        )
    })
    .expect("onto the sphere")
    .q;
    let w = [Wrench::force(Vector3::new(0.0, 0.0, 10.0))];
    let tau = SphereArm.actuator_torque(&sq, &w, &Vector1::new(8.0));
    let sol = assert_no_alloc("multipliers (sphere)", || {
        multipliers(&SphereArm, &sq, &tau, &w)
    })
    .expect("balanced");
    assert_eq!(
        assert_no_alloc("check_unilateral", || check_unilateral(&sol)),
        [false]
    );
    assert_no_alloc("feasible_internal_force", || {
        feasible_internal_force(&sol, 100.0)
    })
    .expect("internal force");

    // The four-bar: close the loop, then the crank torque with the other joints passive.
    let closed = assert_no_alloc("project (four-bar)", || {
        project(
            &FourBar,
            &SVector::<f64, 3>::new(60f64.to_radians(), -20f64.to_radians(), 95f64.to_radians()),
            &ProjectionOptions::default(),
        )
    })
    .expect("the loop closes");
    let payload = [Wrench::applied_to_robot(
        Vector3::new(0.0, -49.05, 0.0),
        Vector3::zeros(),
    )];
    let driven = assert_no_alloc("driven_torques", || {
        driven_torques(
            &FourBar,
            &closed.q,
            &payload,
            [true, false, false],
            &SVector::<f64, 3>::zeros(),
        )
    })
    .expect("crank torque");
    assert!(driven.torques[0].is_finite() && driven.rank == driven.unknowns);
}
