//! The gravity regressor `g_weight(q) = Y(q) π`, the potential regressor `V_weight = y(q)·π`
//! and the base parameters, on attribute and URDF robots: against the generated weight torque
//! and potential (which the reference checks elsewhere), against central differences, and the
//! base map `Y(q) π = Y_b(q) (M π)` for random `π`.

mod common;

use common::{assert_close, fd_columns};
use constrained_statics::nalgebra::{SMatrix, SVector, Vector2};
use constrained_statics::ConstrainedStatics;
use statics_reference::SplitMix64;

#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]), link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]))]
struct Planar2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
}

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf")]
struct Panda;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/mixed_joints.urdf")]
struct MixedJoints;

/// Every regressor identity at random configurations, and the base map for random `π`.
/// `y(q)`, `Y(q)` and `Y_b(q)` of one robot.
type Regressors<'a, const N: usize, const P: usize, const B: usize> = (
    &'a dyn Fn(&SVector<f64, N>) -> SMatrix<f64, 1, P>,
    &'a dyn Fn(&SVector<f64, N>) -> SMatrix<f64, N, P>,
    &'a dyn Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
);

fn check<const N: usize, const P: usize, const B: usize>(
    name: &str,
    rng: &mut SplitMix64,
    weight: impl Fn(&SVector<f64, N>) -> (f64, SVector<f64, N>),
    (y, gravity, base): Regressors<N, P, B>,
    pi: &SVector<f64, P>,
    map: &SMatrix<f64, B, P>,
) {
    for _ in 0..100 {
        let q = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-2.5, 2.5));
        let (v, g) = weight(&q);
        assert_close(
            &format!("{name}: y·π = V_weight"),
            (y(&q) * pi).as_slice(),
            &[v],
            1e-12,
        );
        let yq = gravity(&q);
        assert_close(
            &format!("{name}: Y π = g_weight"),
            (yq * pi).as_slice(),
            g.as_slice(),
            1e-12,
        );
        let fd = fd_columns(&q, |q| y(q).transpose());
        assert_close(
            &format!("{name}: Y = ∂y/∂q"),
            yq.transpose().as_slice(),
            fd.as_slice(),
            1e-6,
        );
        let other = SVector::<f64, P>::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        assert_close(
            &format!("{name}: Y π = Y_b (M π)"),
            (yq * other).as_slice(),
            (base(&q) * (map * other)).as_slice(),
            1e-10,
        );
    }
}

#[test]
fn planar_2r_has_four_base_parameters_with_the_textbook_grouping() {
    let arm = Planar2R {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
    };
    assert_eq!(Planar2R::INERTIAL_PARAMETERS.len(), 12);
    assert_eq!(
        Planar2R::BASE_PARAMETERS,
        ["upper.mx", "upper.my", "fore.mx", "fore.my"]
    );
    let pi: SVector<f64, 12> = arm.inertial_parameters();
    let map = arm.base_parameter_map();
    // upper.mx grouped with the forearm's mass at the elbow: m1 l1/2 + m2 l1.
    let fore_m = Planar2R::INERTIAL_PARAMETERS
        .iter()
        .position(|n| *n == "fore.m")
        .unwrap();
    assert!(
        (map[(0, fore_m)] - arm.l1).abs() < 1e-12,
        "{}",
        map[(0, fore_m)]
    );
    assert!(((map * pi)[0] - (2.0 * 0.5 + 1.0 * 1.0)).abs() < 1e-12);
    // The map follows the struct's lengths.
    let longer = Planar2R { l1: 1.4, ..arm };
    assert!((longer.base_parameter_map()[(0, fore_m)] - 1.4).abs() < 1e-12);
    let mut rng = SplitMix64::new(3);
    check(
        "planar 2R",
        &mut rng,
        |q| (arm.weight_potential(q), arm.weight_torque(q)),
        (
            &|q| arm.potential_regressor(q),
            &|q| arm.gravity_regressor(q),
            &|q| arm.base_regressor(q),
        ),
        &pi,
        &map,
    );
    let _: Vector2<f64> = arm.base_regressor(&Vector2::new(0.1, 0.2)) * (map * pi);
}

#[test]
fn panda_regressor_and_base_parameters() {
    let pi: SVector<f64, { Panda::INERTIAL_PARAMETERS.len() }> = Panda.inertial_parameters();
    let map = Panda.base_parameter_map();
    let mut rng = SplitMix64::new(5);
    check(
        "Panda",
        &mut rng,
        |q| (Panda.weight_potential(q), Panda.weight_torque(q)),
        (
            &|q| Panda.potential_regressor(q),
            &|q| Panda.gravity_regressor(q),
            &|q| Panda.base_regressor(q),
        ),
        &pi,
        &map,
    );
    if std::env::var_os("STATICS_FIGURES").is_some() {
        eprintln!(
            "Panda: {} inertial parameters, {} base parameters: {:?}",
            Panda::INERTIAL_PARAMETERS.len(),
            Panda::BASE_PARAMETERS.len(),
            Panda::BASE_PARAMETERS
        );
    }
}

#[test]
fn mixed_joints_regressor_and_base_parameters() {
    let pi: SVector<f64, { MixedJoints::INERTIAL_PARAMETERS.len() }> =
        MixedJoints.inertial_parameters();
    let map = MixedJoints.base_parameter_map();
    let mut rng = SplitMix64::new(7);
    check(
        "mixed joints",
        &mut rng,
        |q| {
            (
                MixedJoints.weight_potential(q),
                MixedJoints.weight_torque(q),
            )
        },
        (
            &|q| MixedJoints.potential_regressor(q),
            &|q| MixedJoints.gravity_regressor(q),
            &|q| MixedJoints.base_regressor(q),
        ),
        &pi,
        &map,
    );
}

/// A normal variate from two uniforms (Box–Muller).
fn normal(rng: &mut SplitMix64) -> f64 {
    let (u, v) = (rng.uniform(1e-12, 1.0), rng.uniform(0.0, 1.0));
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// The Panda's base parameters identified from simulated static measurements: torques from
/// the generated weight torque with 0.05 N·m of noise at 24 poses chosen from 100 candidates;
/// every parameter within four of its reported standard deviations of `M π`, and to rounding
/// without noise.
#[test]
fn panda_base_parameters_are_identified_from_static_torques() {
    use constrained_statics::identify::{
        identify, select_poses_with_options, IdentifyOptions, SelectionOptions,
    };
    const N: usize = 8;
    let mut rng = SplitMix64::new(11);
    let limits = Panda::JOINT_LIMITS;
    let candidates: Vec<SVector<f64, N>> = (0..100)
        .map(|_| SVector::from_fn(|i, _| rng.uniform(limits[i].lower, limits[i].upper)))
        .collect();
    let regressor = |q: &SVector<f64, N>| Panda.base_regressor(q);
    let mut chosen = [0usize; 24];
    // Two exchange sweeps: most of the improvement, in a debug build's test time.
    let selection_options = SelectionOptions {
        max_sweeps: 2,
        ..SelectionOptions::default()
    };
    let selection =
        select_poses_with_options(&candidates, regressor, 24, &mut chosen, &selection_options)
            .expect("selection");
    assert!(selection.condition_number < selection.naive_condition_number);
    let pi: SVector<f64, 52> = Panda.inertial_parameters();
    let truth = Panda.base_parameter_map() * pi;
    for noise in [0.0, 0.05] {
        let samples: Vec<(SVector<f64, N>, SVector<f64, N>)> = chosen
            .iter()
            .map(|&c| {
                let q = candidates[c];
                let tau =
                    Panda.weight_torque(&q) + SVector::from_fn(|_, _| noise * normal(&mut rng));
                (q, tau)
            })
            .collect();
        let mut options = IdentifyOptions::default();
        options.weights[0] = 0.0; // joint 1 is vertical: its torque carries no information
        let fit = identify(&samples, regressor, &options).expect("identified");
        for b in 0..truth.len() {
            let error = (fit.parameters[b] - truth[b]).abs();
            if noise == 0.0 {
                assert!(error < 1e-10, "{}: {error}", Panda::BASE_PARAMETERS[b]);
            } else {
                assert!(
                    error < 4.0 * fit.std_devs[b],
                    "{}",
                    Panda::BASE_PARAMETERS[b]
                );
            }
        }
        if std::env::var_os("STATICS_FIGURES").is_some() {
            let worst = (0..truth.len())
                .map(|b| (fit.parameters[b] - truth[b]).abs())
                .fold(0.0, f64::max);
            eprintln!(
                "Panda identification, noise {noise} N·m: κ = {:.1} (naive {:.1}), worst error {worst:.2e} kg·m, largest σ {:.2e}",
                fit.condition_number,
                selection.naive_condition_number,
                fit.std_devs.max()
            );
        }
    }
}

/// A 1.5 kg payload at the Panda's tool centre point, 3 cm off its axis, from 12 poses.
#[test]
fn panda_payload_is_identified() {
    use constrained_statics::identify::{identify_payload, PayloadOptions};
    use constrained_statics::nalgebra::Vector3;
    use constrained_statics::Wrench;
    let tcp = Panda::frame("panda_hand_tcp").unwrap();
    let gravity = Vector3::new(0.0, 0.0, -9.81);
    let (mass, com) = (1.5, Vector3::new(0.03, 0.0, 0.02));
    let mut rng = SplitMix64::new(13);
    let limits = Panda::JOINT_LIMITS;
    let samples: Vec<(SVector<f64, 8>, SVector<f64, 8>)> = (0..12)
        .map(|_| {
            let q = SVector::from_fn(|i, _| rng.uniform(limits[i].lower, limits[i].upper));
            // The payload's weight, applied to the robot at its centre of mass: a force at
            // the frame origin and the moment of its offset.
            let r = Panda.frame_rotation(tcp, &q) * com;
            let weight = mass * gravity;
            let load = Wrench::applied_to_robot(weight, r.cross(&weight));
            (
                q,
                Panda.gravity_torque(&q) + Panda.frame_wrench_torque(tcp, &q, &load),
            )
        })
        .collect();
    let estimate = identify_payload(&Panda, tcp, &gravity, &samples, &PayloadOptions::default())
        .expect("identified");
    assert!(
        (estimate.mass - mass).abs() < 1e-10,
        "mass {}",
        estimate.mass
    );
    let c = estimate.com.expect("a payload");
    assert!((c - com).amax() < 1e-10, "com {c}");
}

/// The regressors are generic over the scalar like every generated function: in `f32` they
/// agree with `f64` to single precision.
#[test]
fn regressors_in_f32() {
    let mut rng = SplitMix64::new(17);
    for _ in 0..50 {
        let q = SVector::<f64, 8>::from_fn(|_, _| rng.uniform(-2.5, 2.5));
        let y64 = Panda.gravity_regressor(&q);
        let y32 = Panda.gravity_regressor(&q.cast::<f32>());
        let scale = y64.amax().max(1.0);
        assert!((y32.cast::<f64>() - y64).amax() < 1e-5 * scale);
        let b32 = Panda.base_regressor(&q.cast::<f32>()).cast::<f64>();
        assert!((b32 - Panda.base_regressor(&q)).amax() < 1e-5 * scale);
    }
}
