//! Build check: robots derived with `#[derive(ConstrainedStatics)]` and the solvers of
//! `constrained-statics`, compiled against `core` only.
//!
//! This crate is `#![no_std]` and depends on the facade with `default-features = false,
//! features = ["libm"]`. [`run`] is a non-generic public function, so building the crate
//! type-checks **and** generates machine code for every generated function of four robots (a
//! planar 2R pressing a wall contact with a wrench site, the same arm generic over its scalar in
//! `f32`, a pendulum on a rail, and the Franka Panda read from URDF) and for the main solvers.
//!
//! Checks (see `.ci/run`):
//!
//! ```sh
//! # a target without std: there is no std to link, so success proves the point
//! cargo build -p statics-nostd-check --target thumbv7em-none-eabihf
//! # the host: this crate defines a #[panic_handler], which collides with std's if std is linked
//! cargo build -p statics-nostd-check --features prove-no-std
//! # nalgebra must not get its std feature through feature unification
//! cargo tree -p statics-nostd-check -e features
//! ```
//!
//! Build it alone (`-p`): `cargo build --workspace` unifies features across members, and the
//! facade's default `std` feature is then on for this crate too.
#![no_std]
#![warn(missing_docs)]

use constrained_statics::nalgebra::{SMatrix, SVector, Vector1, Vector2, Vector3};
type Vector0 = SVector<f64, 0>;
use constrained_statics::solve::{
    check_unilateral, driven_torques, equilibrium, feasible_internal_force, kkt_step, multipliers,
    multipliers_least_squares, project, reaction_torques, svd, EquilibriumOptions,
    MultiplierOptions, ProjectionOptions,
};
use constrained_statics::{ConstrainedStatics, Notation, SolveError, Wrench};

/// The planar 2R arm of the lesson, its tip `ee` pressing the wall `x = x0` (a unilateral plane
/// contact whose outward normal `−x̂` points back to the robot), with a wrench site at `ee`.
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
pub struct WallArm {
    /// Upper-arm length, m.
    pub l1: f64,
    /// Forearm length, m.
    pub l2: f64,
    /// Upper-arm mass, kg.
    pub m1: f64,
    /// Forearm mass, kg.
    pub m2: f64,
    /// Gravity along −y, m/s².
    pub g: f64,
    /// Wall position, m.
    pub x0: f64,
}

/// [`WallArm`] generic over its scalar: with `T = f32` every parameter and every operation is
/// single precision (a microcontroller's FPU).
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
pub struct WallArmT<T> {
    /// Upper-arm length, m.
    pub l1: T,
    /// Forearm length, m.
    pub l2: T,
    /// Upper-arm mass, kg.
    pub m1: T,
    /// Forearm mass, kg.
    pub m2: T,
    /// Gravity along −y, m/s².
    pub g: T,
    /// Wall position, m.
    pub x0: T,
}

/// The lesson's Problem 4: a pendulum whose end slides on the vertical rail `x = x0`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(rail = tip.x - x0))]
pub struct Pendulum {
    /// Rod length, m.
    pub l: f64,
    /// Bob mass, kg.
    pub m: f64,
    /// Gravity along −y, m/s².
    pub g: f64,
    /// Rail position, m.
    pub x0: f64,
}

/// A pendulum held by the three kinds of spring: a torsion spring, a zero-length spring from
/// above the pivot and a gas spring (whose square root is libm's under `no_std`).
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(link(base), link(bob, mass = 1.0, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(post, link = base, xyz = [0.0, 0.3, 0.0]), frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
#[statics(spring(torsion, joint = q, stiffness = k, rest = 0.2))]
#[statics(spring(balancer, between = [post, tip], stiffness = 30.0, rest_length = 0.0))]
#[statics(spring(gas, between = [post, tip], force = -5.0))]
pub struct SprungPendulum {
    /// Rod length, m.
    pub l: f64,
    /// Torsion stiffness, N·m/rad.
    pub k: f64,
}

/// A robot whose base floats: a torso with one leg, its foot on the ground with friction.
#[derive(ConstrainedStatics)]
#[statics(base = floating)]
#[statics(link(torso, mass = 10.0, com = [0.0, 0.0, 0.1]), link(leg, mass = 2.0, com = [0.0, 0.0, -0.2]))]
#[statics(joint(hip, revolute, parent = torso, child = leg, axis = y))]
#[statics(frame(foot, link = leg, xyz = [0.0, 0.0, -0.4]))]
#[statics(contact(ground, frame = foot, plane = [0.0, 0.0, 1.0], friction = 0.6))]
pub struct Hopper;

/// The Franka Panda read from the repository's URDF fixture, with a payload mass on the hand,
/// a wrench site at the tool centre point and a height constraint on the flange.
#[derive(ConstrainedStatics)]
#[statics(urdf = "../tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand))]
#[statics(wrench(panda_hand_tcp), constraint(flange_height = panda_link8.z - 0.3))]
pub struct Panda {
    /// Hand mass, kg.
    pub m_hand: f64,
}

/// Calls every generated function of a derived robot (inherent methods and constants) and
/// folds the results into one number, so none of them is optimised away.
macro_rules! every_generated_function {
    ($robot:expr, $ty:ty, $q:expr, $wrenches:expr, $lambda:expr) => {{
        let (robot, q, wrenches, lambda) = (&$robot, &$q, &$wrenches, &$lambda);
        let mut s = robot.potential(q);
        s += robot.gravity_torque(q).sum();
        s += robot.gravity_stiffness(q).sum();
        s += robot.weight_potential(q) + robot.weight_torque(q).sum();
        s += robot.spring_potential(q) + robot.spring_torque(q).sum();
        for name in <$ty>::FRAME_NAMES {
            let Some(f) = <$ty>::frame(name) else {
                continue;
            };
            s += robot.frame_position(f, q).sum();
            s += robot.frame_rotation(f, q).sum();
            s += robot.frame_jacobian(f, q).sum();
        }
        s += robot.constraints(q).sum();
        s += robot.contact_normals(q).sum();
        s += robot.constraint_jacobian(q).sum();
        s += robot.constraint_curvature(q, lambda).sum();
        s += robot.wrench_torque(q, wrenches).sum();
        s += robot.wrench_stiffness(q, wrenches).sum();
        s += robot.actuator_torque(q, wrenches, lambda).sum();
        let e = robot.evaluate(q, wrenches, lambda);
        s += e.potential + e.gravity_torque.sum() + e.constraints.sum();
        s += e.constraint_jacobian.sum() + e.actuator_torque.sum();
        for j in &e.site_jacobians {
            s += j.sum();
        }
        let sizes = <$ty>::DOF
            + <$ty>::CONSTRAINTS
            + <$ty>::JOINT_NAMES.len()
            + <$ty>::CONSTRAINT_NAMES.len()
            + <$ty>::UNILATERAL.len()
            + <$ty>::WRENCH_FRAMES.len()
            + <$ty>::SPRING_NAMES.len()
            + <$ty>::OPERATION_COUNTS.len()
            + <$ty>::FORMULAS_TEXT.len()
            + <$ty>::FORMULAS_LATEX.len()
            + <$ty>::formulas(Notation::Text).len()
            + <$ty>::formulas(Notation::Latex).len();
        (s, sizes)
    }};
}

/// The same through the trait, as code generic over robots calls it (including the provided
/// methods `frame_wrench_torque` and `frame_name`).
fn through_the_trait<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    lambda: &SVector<f64, K>,
) -> f64
where
    R: ConstrainedStatics<N, K, W>,
{
    let mut s = robot.potential(q) + robot.gravity_torque(q).sum();
    s += robot.weight_potential(q) + robot.weight_torque(q).sum();
    s += robot.spring_potential(q) + robot.spring_torque(q).sum() + R::SPRING_NAMES.len() as f64;
    s += robot.gravity_stiffness(q).sum() + robot.constraints(q).sum();
    s += robot.contact_normals(q).sum() + robot.constraint_jacobian(q).sum();
    s += robot.constraint_curvature(q, lambda).sum() + robot.wrench_torque(q, wrenches).sum();
    s += robot.wrench_stiffness(q, wrenches).sum();
    s += robot.actuator_torque(q, wrenches, lambda).sum();
    s += robot.evaluate(q, wrenches, lambda).actuator_torque.sum();
    for name in R::FRAME_NAMES {
        if let Some(f) = R::frame(name) {
            s += robot.frame_position(f, q).sum() + robot.frame_rotation(f, q).sum();
            s += robot.frame_jacobian(f, q).sum();
            let push = Wrench::force(Vector3::new(0.0, 0.0, -1.0));
            s += robot.frame_wrench_torque(f, q, &push).sum();
            s += R::frame_name(f).len() as f64;
        }
    }
    s
}

/// What [`run`] computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// The seed example's torques `τ_a` (N·m) of the 2R pressing the wall with λ = 50 N while
    /// pushing down with 20 N, in `f64`.
    pub tau: Vector2<f64>,
    /// The same in `f32` with [`WallArmT<f32>`].
    pub tau_f32: Vector2<f32>,
    /// `λ` recovered from `tau` by [`multipliers()`] (N).
    pub lambda: f64,
    /// Crank torque of the 2R with its elbow passive, from [`driven_torques`] (N·m).
    pub driven_shoulder: f64,
    /// Pendulum angle on the rail under τ_a = 2 N·m, from [`equilibrium()`] (rad).
    pub pendulum_q: f64,
    /// Sum of every generated function's outputs (meaningless, keeps them all alive).
    pub checksum: f64,
    /// Sum of the sizes of every generated constant and formula string.
    pub sizes: usize,
}

/// Evaluates every generated function of [`WallArm`], [`WallArmT<f32>`], [`Pendulum`] and
/// [`Panda`], and runs the solvers: [`multipliers()`], [`multipliers_least_squares`],
/// [`reaction_torques`], [`check_unilateral`], [`feasible_internal_force`], [`equilibrium()`],
/// [`project()`], [`driven_torques`], [`svd()`] and [`kkt_step`].
///
/// # Errors
/// Whatever a solver reports (none does for these robots).
pub fn run() -> Result<Summary, SolveError> {
    // 40° and 30° in radians (no `to_radians` in core).
    let q = Vector2::new(0.6981317007977318, 0.5235987755982988);
    let mut arm = WallArm {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
        x0: 0.0,
    };
    let ee = WallArm::frame("ee").ok_or(SolveError::InvalidOption {
        what: "no frame ee",
    })?;
    arm.x0 = arm.frame_position(ee, &q).x; // the wall where the tip is
    let push = [Wrench::force(Vector3::new(0.0, -20.0, 0.0))];
    let lambda = Vector1::new(50.0);

    // Every generated function, f64, inherent and through the trait.
    let (mut checksum, mut sizes) = every_generated_function!(arm, WallArm, q, push, lambda);
    checksum += through_the_trait(&arm, &q, &push, &lambda);
    let tau = arm.actuator_torque(&q, &push, &lambda);

    // f64 parameters, f32 coordinates (the struct converts its parameters).
    let qf: Vector2<f32> = q.cast();
    let pushf = [Wrench::force(Vector3::new(0.0f32, -20.0, 0.0))];
    let lambdaf = Vector1::new(50.0f32);
    let (s, n) = every_generated_function!(arm, WallArm, qf, pushf, lambdaf);
    checksum += f64::from(s);
    sizes += n;

    // A struct generic over its scalar, all in f32.
    let arm32 = WallArmT::<f32> {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
        x0: arm.x0 as f32,
    };
    let (s, n) = every_generated_function!(arm32, WallArmT<f32>, qf, pushf, lambdaf);
    checksum += f64::from(s);
    sizes += n;
    let tau_f32 = arm32.actuator_torque(&qf, &pushf, &lambdaf);

    // A floating base, its contact with the ground read at a base pose.
    let base = constrained_statics::nalgebra::Isometry3::new(
        Vector3::new(0.0, 0.0, 0.9),
        Vector3::new(0.0, 0.2, 0.0),
    );
    let qh = Vector1::new(-0.2);
    checksum += Hopper.floating_gravity_torque(&base, &qh).sum();
    checksum += Hopper.floating_constraint_jacobian(&base, &qh).sum();
    let foot = Hopper::frame("foot").ok_or(SolveError::InvalidOption {
        what: "no frame foot",
    })?;
    checksum += Hopper.floating_frame_jacobian(foot, &base, &qh).sum();
    checksum += Hopper.contact_friction::<f64>().sum();

    // Springs of every kind.
    let sprung = SprungPendulum { l: 0.5, k: 4.0 };
    let qs = Vector1::new(0.4);
    let (s, n) = every_generated_function!(sprung, SprungPendulum, qs, [], Vector0::zeros());
    checksum += s + through_the_trait(&sprung, &qs, &[], &Vector0::zeros());
    sizes += n;
    // Pendulum (no wrench sites) and the Panda from URDF.
    let pendulum = Pendulum {
        l: 0.8,
        m: 1.5,
        g: 9.81,
        x0: 0.3,
    };
    let qp = Vector1::new(1.0);
    let (s, n) = every_generated_function!(pendulum, Pendulum, qp, [], Vector1::new(3.0));
    checksum += s + through_the_trait(&pendulum, &qp, &[], &Vector1::new(3.0));
    sizes += n;
    let panda = Panda { m_hand: 0.73 };
    let qa = SVector::<f64, 8>::from([0.1, -0.4, 0.2, -2.0, 0.1, 1.6, 0.7, 0.02]);
    let tcp = [Wrench::force(Vector3::new(0.0, 0.0, -5.0))];
    let (s, n) = every_generated_function!(panda, Panda, qa, tcp, Vector1::new(2.0));
    checksum += s + through_the_trait(&panda, &qa, &tcp, &Vector1::new(2.0));
    sizes += n;

    // Solvers.
    let sol = multipliers(&arm, &q, &tau, &push)?;
    let fit = multipliers_least_squares(&arm, &q, &tau, &push, &MultiplierOptions::default())?;
    checksum += fit.residual_norm + sol.singular_values.sum();
    let rows = reaction_torques(&arm, &q, &sol.lambda)?;
    checksum += rows[0].sum();
    let pulling = check_unilateral(&sol);
    let squeeze = feasible_internal_force(&sol, 100.0)?;
    checksum += squeeze.margin + f64::from(u8::from(pulling[0]));
    let driven = driven_torques(&arm, &q, &push, [true, false], &SVector::zeros())?;
    let off_wall = q + Vector2::new(0.05, -0.02);
    let on_wall = project(&arm, &off_wall, &ProjectionOptions::default())?;
    checksum += on_wall.q.sum();
    let settled = equilibrium(
        &pendulum,
        &Vector1::new(2.0),
        &[],
        &Vector1::new(1.0),
        &Vector1::zeros(),
        &EquilibriumOptions::default(),
    )?;
    let a = svd(&arm.constraint_jacobian(&q).transpose())?;
    checksum += a.recompose().sum() + a.rank(a.default_tolerance()) as f64;
    let h: SMatrix<f64, 2, 2> = arm.gravity_stiffness(&q);
    let (dq, dl) = kkt_step(
        &h,
        &arm.constraint_jacobian(&q),
        &Vector2::new(0.1, -0.2),
        &arm.constraints(&off_wall),
        None,
    )?;
    checksum += dq.sum() + dl.sum();
    checksum += contacts()?;

    Ok(Summary {
        tau,
        tau_f32,
        lambda: sol.lambda[0],
        driven_shoulder: driven.torques[0],
        pendulum_q: settled.q[0],
        checksum,
        sizes,
    })
}

/// Contact force distribution and the centre-of-mass region on a stack workspace: two soles
/// holding 60 kg, then the region of four feet. Returns the sum of the figures.
fn contacts() -> Result<f64, SolveError> {
    use constrained_statics::contact::{
        com_region, distribute, Contact, ContactProblem, Load, Objective, PointContact,
        RegionOptions, SoleContact, Workspace,
    };
    use constrained_statics::nalgebra::Rotation3;
    let sole = |y: f64| {
        SoleContact::new(
            Vector3::new(0.0, y, 0.0),
            Rotation3::identity(),
            0.1,
            0.05,
            0.7,
        )
        .map(Contact::Sole)
    };
    let soles = [sole(0.1)?, sole(-0.1)?];
    let load = Load::gravity(
        60.0,
        Vector3::new(0.02, 0.0, 0.9),
        Vector3::new(0.0, 0.0, -9.81),
    )?;
    let problem = ContactProblem::new(&soles, load);
    let (mut cells, mut index) = ([0.0; 6144], [0usize; 32]);
    let mut out = [Wrench::zero(); 2];
    let objective = Objective::MaxMargin {
        normal_force_limit: 600.0,
    };
    let d = distribute(
        &problem,
        objective,
        &mut Workspace::new(&mut cells, &mut index),
        &mut out,
    )?;
    let foot = |x: f64, y: f64| {
        PointContact::new(Vector3::new(x, y, 0.0), Vector3::z(), 0.6).map(Contact::Point)
    };
    let feet = [
        foot(0.3, 0.2)?,
        foot(0.3, -0.2)?,
        foot(-0.3, 0.2)?,
        foot(-0.3, -0.2)?,
    ];
    let region = com_region(
        &feet,
        RegionOptions::default(),
        &mut Workspace::new(&mut cells, &mut index),
    )?;
    Ok(d.objective + d.residual + out[0].force.z + region.area())
}

/// With the `prove-no-std` feature this library defines the panic handler, which `std` also
/// defines: linking `std` anywhere in the graph is then the compile error
/// "found duplicate lang item `panic_impl`". Never enabled by a workspace build (see the
/// feature's comment in `Cargo.toml`).
#[cfg(all(feature = "prove-no-std", not(test)))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {
        core::hint::spin_loop();
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_no_std_build_computes_the_seed_numbers() {
        let s = super::run().expect("the solvers succeed");
        assert!((s.tau[0] - (-68.93367494466963)).abs() < 1e-12);
        assert!((s.tau[1] - (-36.50319757195747)).abs() < 1e-12);
        assert!((s.tau_f32[0] - (-68.93367)).abs() < 1e-3);
        assert!((s.lambda - 50.0).abs() < 1e-9);
        assert!(s.driven_shoulder.is_finite());
        assert!(s.pendulum_q > 0.0 && s.pendulum_q < 1.6); // the root above the pivot
        assert!(s.checksum.is_finite() && s.sizes > 0);
    }
}
