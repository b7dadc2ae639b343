//! Effort limits and payload capacity: hand numbers on planar arms with effort limits, and
//! brute force (scans of `actuator_torque`, Monte Carlo, independent vertex enumeration).

#[allow(dead_code)]
#[path = "support/limited.rs"]
mod limited;
#[allow(dead_code)]
mod support;

use limited::{arm, arm3, Efforts, Planar, G};
use nalgebra::{Matrix2, Matrix3, SMatrix, SVector, Vector2, Vector3};
use statics_runtime::capacity::{
    capacity_from_parts, effort_limits, effort_margin, effort_margin_from_parts, force_capacity,
    payload_capacity, wrench_capacity, wrench_polytope_2d, wrench_polytope_2d_from_parts,
    wrench_polytope_3d, wrench_polytope_3d_from_parts, Capacity, CapacityError, CapacityOptions,
    EffortStatus, Limit, Polygon, Polytope, Side,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use std::f64::consts::PI;
use support::Rng;

struct E60x20;
impl Efforts<2> for E60x20 {
    const EFFORT: [f64; 2] = [60.0, 20.0];
}
struct E20x20;
impl Efforts<2> for E20x20 {
    const EFFORT: [f64; 2] = [20.0, 20.0];
}
struct E10x20;
impl Efforts<2> for E10x20 {
    const EFFORT: [f64; 2] = [10.0, 20.0];
}
struct E20x8;
impl Efforts<2> for E20x8 {
    const EFFORT: [f64; 2] = [20.0, 8.0];
}
struct EInfx20;
impl Efforts<2> for EInfx20 {
    const EFFORT: [f64; 2] = [f64::INFINITY, 20.0];
}
struct EInf;
impl Efforts<2> for EInf {
    const EFFORT: [f64; 2] = [f64::INFINITY; 2];
}
struct E3;
impl Efforts<3> for E3 {
    const EFFORT: [f64; 3] = [25.0, 12.0, 5.0];
}

fn opts() -> CapacityOptions {
    CapacityOptions::default()
}

fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, -G, 0.0)
}

fn q2(a: f64, b: f64) -> SVector<f64, 2> {
    SVector::from([a, b])
}

fn rel(x: f64, y: f64) -> f64 {
    (x - y).abs() / y.abs().max(1.0)
}

/// Whether every joint of `robot` is within its effort limit under the wrench `w` exerted by
/// the robot at its tip, straight from `actuator_torque`.
fn holds<const N: usize, E: Efforts<N>>(
    robot: &Planar<N, E>,
    q: &SVector<f64, N>,
    w: Wrench,
) -> bool {
    let tau = robot.actuator_torque(q, &[w], &SVector::zeros());
    (0..N).all(|i| tau[i].abs() <= E::EFFORT[i])
}

/// The wrench a payload `m` at offset `c` (tip axes) makes the robot exert at its tip: the
/// load `m gravity` applied to the robot at `p = o + R c`, moved to the origin.
fn payload_wrench<const N: usize, E: Efforts<N>>(
    robot: &Planar<N, E>,
    q: &SVector<f64, N>,
    c: &Vector3<f64>,
    m: f64,
) -> Wrench {
    let tip = Planar::<N, E>::frame("tip").unwrap();
    let r = robot.frame_rotation(tip, q) * c;
    let f = gravity() * m;
    Wrench::applied_to_robot(f, r.cross(&f))
}

/// Points of the brute-force scans (the ends are then bisected to full precision).
const STEPS: usize = 4000;

/// The feasible set of `ok` on `[0, hi]`: a scan of `steps + 1` points (which must find one
/// piece at most), then 200 bisections at each end that lies inside `(0, hi)`.
fn scan(ok: impl Fn(f64) -> bool, hi: f64, steps: usize) -> Option<(f64, f64)> {
    let at = |k: usize| hi * k as f64 / steps as f64;
    let (mut first, mut last, mut pieces, mut prev) = (None, None, 0, false);
    for k in 0..=steps {
        let good = ok(at(k));
        if good && !prev {
            pieces += 1;
        }
        if good {
            first.get_or_insert(k);
            last = Some(k);
        }
        prev = good;
    }
    assert!(pieces <= 1, "the feasible set is not one interval");
    let (a, b) = (first?, last?);
    let bisect = |mut good: f64, mut bad: f64| {
        for _ in 0..200 {
            let mid = 0.5 * (good + bad);
            if ok(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        good
    };
    let lo = if a == 0 {
        0.0
    } else {
        bisect(at(a), at(a - 1))
    };
    let hi_end = if b == steps {
        hi
    } else {
        bisect(at(b), at(b + 1))
    };
    Some((lo, hi_end))
}

/// Compares a capacity with the brute-force interval of `ok`; returns the largest error
/// relative to `max(1, |x|)`.
fn check_against_scan(cap: &Result<Capacity<2>, CapacityError>, ok: impl Fn(f64) -> bool) -> f64 {
    match cap {
        Ok(c) if c.is_unlimited() => {
            assert!(
                ok(1e3) && ok(1e6),
                "unlimited capacity but a large load fails"
            );
            0.0
        }
        Ok(c) => {
            let hi = 1.5 * c.max + 1.0;
            let (lo, up) = scan(&ok, hi, STEPS).unwrap_or_else(|| {
                // The interval is narrower than the scan's step: its middle must hold.
                assert!(c.max - c.min < 2.0 * hi / STEPS as f64);
                let mid = 0.5 * (c.min + c.max);
                assert!(ok(mid));
                (c.min, c.max)
            });
            let err = rel(c.max, up).max(rel(c.min, lo));
            assert!(err < 1e-9, "capacity {c:?} vs brute force [{lo}, {up}]");
            err
        }
        Err(CapacityError::Infeasible { .. }) => {
            assert!(
                scan(&ok, 100.0, STEPS).is_none(),
                "infeasible, but a load holds"
            );
            0.0
        }
        Err(e) => panic!("unexpected error {e:?}"),
    }
}

// ---------------------------------------------------------------------------------------------
// Effort margin

#[test]
fn effort_margin_matches_hand_numbers() {
    // 2R arm, l = (1, 0.7), m = (2, 1), stretched along x (q = 0):
    //   g₁ = 9.81 (2·0.5 + 1·1.35) = 23.0535 N·m, g₂ = 9.81 · 0.35 = 3.4335 N·m,
    //   J_y of the tip = (1.7, 0.7) (J_x = 0).
    // Pushing down with 10 N (exerted by the robot): τ = g − 10 (1.7, 0.7) = (6.0535, −3.5665);
    // against e = (60, 20): ratios 0.100892, 0.178325 (the elbow is the worst), margins
    // 53.9465, 16.4335.
    let robot = arm::<E60x20>();
    let q = q2(0.0, 0.0);
    let down = Wrench::force(Vector3::new(0.0, -10.0, 0.0));
    let r = effort_margin(&robot, &q, &[down], &SVector::zeros()).unwrap();
    assert!((r.joints[0].torque - 6.0535).abs() < 1e-12);
    assert!((r.joints[1].torque + 3.5665).abs() < 1e-12);
    assert!((r.joints[0].ratio - 6.0535 / 60.0).abs() < 1e-14);
    assert!((r.joints[1].ratio - 3.5665 / 20.0).abs() < 1e-14);
    assert!((r.joints[0].margin - 53.9465).abs() < 1e-12);
    assert!((r.min_margin - 16.4335).abs() < 1e-12);
    assert_eq!(r.worst, Some(1));
    assert!(r.is_within() && !r.any_over);
    assert_eq!(r.joints[0].status, EffortStatus::Within);
    // Pulling up with 30 N: τ = (23.0535 + 51, 3.4335 + 21) = (74.0535, 24.4335): both over,
    // ratios 1.234225 and 1.221675, the shoulder the worst.
    let up = Wrench::force(Vector3::new(0.0, 30.0, 0.0));
    let r = effort_margin(&robot, &q, &[up], &SVector::zeros()).unwrap();
    assert!(r.any_over && !r.is_within());
    assert_eq!(r.worst, Some(0));
    assert!((r.max_ratio - 74.0535 / 60.0).abs() < 1e-14);
    assert!((r.joints[1].margin + 4.4335).abs() < 1e-12);
    assert_eq!(r.joints[1].status, EffortStatus::Over);
    // Unlimited shoulder: ratio 0, margin ∞, never the worst.
    let r = effort_margin(&arm::<EInfx20>(), &q, &[up], &SVector::zeros()).unwrap();
    assert_eq!(r.joints[0].status, EffortStatus::Unlimited);
    assert_eq!(
        (r.joints[0].ratio, r.joints[0].margin),
        (0.0, f64::INFINITY)
    );
    assert_eq!(r.worst, Some(1));
    let r = effort_margin(&arm::<EInf>(), &q, &[up], &SVector::zeros()).unwrap();
    assert_eq!(
        (r.worst, r.max_ratio, r.min_margin, r.any_over),
        (None, 0.0, f64::INFINITY, false)
    );
    // A passive joint (e = 0): within at zero torque, over (ratio ∞) otherwise.
    let e = SVector::from([0.0, 0.0]);
    let r = effort_margin_from_parts(&SVector::from([0.0, -1e-300]), &e).unwrap();
    assert_eq!(r.joints[0].status, EffortStatus::Within);
    assert_eq!(
        (r.joints[1].status, r.joints[1].ratio),
        (EffortStatus::Over, f64::INFINITY)
    );
    assert_eq!(r.worst, Some(1));
}

// ---------------------------------------------------------------------------------------------
// Payload, force and wrench capacity by hand

#[test]
fn payload_of_the_stretched_2r_arm_by_hand() {
    // q = 0 (see effort_margin_matches_hand_numbers): g = (23.0535, 3.4335) N·m. A payload at
    // the tip weighs m·9.81 N down at x = 1.7 m from the shoulder and 0.7 m from the elbow:
    //   t = −J_pᵀ gravity = 9.81 (1.7, 0.7) = (16.677, 6.867) N·m/kg,
    //   shoulder: 23.0535 + 16.677 m ≤ 60  →  m ≤ 36.9465 / 16.677 = 2.215416 kg,
    //   elbow:    3.4335 + 6.867 m ≤ 20    →  m ≤ 16.5665 / 6.867  = 2.412480 kg,
    // so 2.2154 kg, the shoulder at +60 N·m.
    let robot = arm::<E60x20>();
    let tip = Planar::<2, E60x20>::frame("tip").unwrap();
    let q = q2(0.0, 0.0);
    let cap = payload_capacity(&robot, tip, &q, &gravity(), &Vector3::zeros(), &opts()).unwrap();
    let m = 36.9465 / 16.677;
    eprintln!("stretched 2R payload: {} kg (hand {m})", cap.max);
    assert!(rel(cap.max, m) < 1e-14);
    assert_eq!(
        cap.max_limit,
        Some(Limit {
            joint: 0,
            side: Side::Upper
        })
    );
    assert_eq!((cap.min, cap.min_limit), (0.0, None));
    assert!(cap.holds_unloaded() && !cap.is_unlimited() && cap.contains(1.0));
    assert!((cap.torque_at(cap.max)[0] - 60.0).abs() < 1e-12);
    assert!((cap.torque_per_unit - SVector::from([16.677, 6.867])).amax() < 1e-13);
    // With the centre of mass 0.1 m beyond the tip along the tip's x axis (= world x at q = 0),
    // the lever arms are 1.8 and 0.8 m: m ≤ min(36.9465 / 17.658, 16.5665 / 7.848)
    // = min(2.092338, 2.110920) = 2.0923 kg.
    let c = Vector3::new(0.1, 0.0, 0.0);
    let cap = payload_capacity(&robot, tip, &q, &gravity(), &c, &opts()).unwrap();
    assert!(rel(cap.max, 36.9465 / (9.81 * 1.8)) < 1e-14);
    // The same payload as a force: the robot pulls up with m·9.81 N.
    let up = force_capacity(&robot, tip, &q, &Vector3::new(0.0, 2.0, 0.0), &opts()).unwrap();
    let c0 = payload_capacity(&robot, tip, &q, &gravity(), &Vector3::zeros(), &opts()).unwrap();
    assert!(rel(up.max, 9.81 * c0.max) < 1e-14);
    // Pushing down, the weight helps the shoulder and the elbow reverses:
    //   3.4335 − 0.7 f ≥ −20  →  f ≤ 23.4335 / 0.7 = 33.4764 N (shoulder: 83.0535 / 1.7 = 48.86).
    let down = force_capacity(&robot, tip, &q, &-Vector3::y(), &opts()).unwrap();
    assert!(rel(down.max, 23.4335 / 0.7) < 1e-14);
    assert_eq!(
        down.max_limit,
        Some(Limit {
            joint: 1,
            side: Side::Lower
        })
    );
    // A pure moment about z at the tip: τ = g + (1, 1) m_z; the elbow at 20: m_z ≤ 16.5665.
    let mz = SVector::<f64, 6>::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    let cap = wrench_capacity(&robot, tip, &q, &mz, &opts()).unwrap();
    assert!(rel(cap.max, 16.5665) < 1e-14);
}

#[test]
fn counterweight_payload_gives_an_interval_away_from_zero() {
    // q = (0, π): link 2 folds back, the tip at x = 0.3, and the tip's x axis points along −x.
    //   g₁ = 9.81 (2·0.5 + 1·(1 − 0.35)) = 16.1865 N·m,  g₂ = 9.81 · 0.35 · cos π = −3.4335.
    // With e = (10, 20) the shoulder cannot hold the arm (16.19 > 10). A payload whose centre of
    // mass is 1 m along the tip's x axis sits at x = 0.3 − 1 = −0.7: lever arms −0.7 (shoulder)
    // and −1.7 (elbow, at x = 1), so t = 9.81 (−0.7, −1.7) = (−6.867, −16.677) N·m/kg:
    //   shoulder: −10 ≤ 16.1865 − 6.867 m ≤ 10    →  0.900903 ≤ m ≤ 3.813383,
    //   elbow:    −20 ≤ −3.4335 − 16.677 m ≤ 20  →  m ≤ 16.5665 / 16.677 = 0.993374,
    // so the payload must lie in [0.900903, 0.993374] kg: the shoulder at +10 at the light
    // end, the elbow at −20 at the heavy end.
    let robot = arm::<E10x20>();
    let tip = Planar::<2, E10x20>::frame("tip").unwrap();
    let q = q2(0.0, PI);
    let c = Vector3::new(1.0, 0.0, 0.0);
    let cap = payload_capacity(&robot, tip, &q, &gravity(), &c, &opts()).unwrap();
    eprintln!("counterweight: [{}, {}] kg", cap.min, cap.max);
    assert!(rel(cap.min, 6.1865 / 6.867) < 1e-12);
    assert!(rel(cap.max, 16.5665 / 16.677) < 1e-12);
    assert_eq!(
        cap.min_limit,
        Some(Limit {
            joint: 0,
            side: Side::Upper
        })
    );
    assert_eq!(
        cap.max_limit,
        Some(Limit {
            joint: 1,
            side: Side::Lower
        })
    );
    assert!(!cap.holds_unloaded() && !cap.contains(0.0) && cap.contains(0.95));
    let ok = |m: f64| holds(&robot, &q, payload_wrench(&robot, &q, &c, m));
    assert!(!ok(0.0) && ok(0.95) && !ok(0.85) && !ok(1.05));
    check_against_scan(&Ok(cap), ok);
}

#[test]
fn robot_that_cannot_hold_itself_is_infeasible() {
    // e = (20, 20) at q = 0: the shoulder needs 23.0535 > 20 N·m unloaded, and a payload at the
    // tip only adds to it.
    let robot = arm::<E20x20>();
    let tip = Planar::<2, E20x20>::frame("tip").unwrap();
    let q = q2(0.0, 0.0);
    let err =
        payload_capacity(&robot, tip, &q, &gravity(), &Vector3::zeros(), &opts()).unwrap_err();
    match err {
        CapacityError::Infeasible {
            joint,
            torque,
            effort,
        } => {
            assert_eq!(joint, 0);
            assert!((torque - 23.0535).abs() < 1e-12 && effort == 20.0);
        }
        other => panic!("expected Infeasible, got {other:?}"),
    }
    assert!(err.to_string().contains("infeasible"));
    // Pushing down helps: τ = (23.0535 − 1.7 f, 3.4335 − 0.7 f) within ±20 needs
    // f ≥ 3.0535 / 1.7 = 1.796 (shoulder at +20) and f ≤ min(43.0535 / 1.7, 23.4335 / 0.7)
    // = 25.326 N (shoulder at −20).
    let down = force_capacity(&robot, tip, &q, &-Vector3::y(), &opts()).unwrap();
    assert!(rel(down.min, 3.0535 / 1.7) < 1e-13 && rel(down.max, 43.0535 / 1.7) < 1e-13);
    assert_eq!(
        down.min_limit,
        Some(Limit {
            joint: 0,
            side: Side::Upper
        })
    );
    assert_eq!(
        down.max_limit,
        Some(Limit {
            joint: 0,
            side: Side::Lower
        })
    );
    // The effort margin says the same.
    let r = effort_margin(&robot, &q, &[Wrench::zero()], &SVector::zeros()).unwrap();
    assert!(r.any_over && r.worst == Some(0));
}

#[test]
fn payload_is_unlimited_when_no_joint_feels_it() {
    // Straight up (q = (π/2, 0)): the weight of a tip payload passes through both joints, so
    // t = 9.81 · (x_tip, x_tip − x_elbow) = 9.81 · (1.7 cos(π/2), 0.7 cos(π/2)) ≈ 1e-16:
    // rounding, set to zero, so the capacity is infinite rather than 1e17 kg.
    let robot = arm::<E60x20>();
    let tip = Planar::<2, E60x20>::frame("tip").unwrap();
    let q = q2(PI / 2.0, 0.0);
    let cap = payload_capacity(&robot, tip, &q, &gravity(), &Vector3::zeros(), &opts()).unwrap();
    assert!(cap.is_unlimited() && cap.max_limit.is_none());
    assert_eq!(cap.torque_per_unit, SVector::<f64, 2>::zeros());
    // Without the rounding guard the figure is astronomical.
    let raw = CapacityOptions {
        sensitivity_tolerance: 0.0,
        ..opts()
    };
    let cap = payload_capacity(&robot, tip, &q, &gravity(), &Vector3::zeros(), &raw).unwrap();
    eprintln!("straight up without the guard: {:e} kg", cap.max);
    assert!(cap.max > 1e15);
    // A robot without effort limits, and zero gravity, are unlimited too.
    let free = arm::<EInf>();
    let tipf = Planar::<2, EInf>::frame("tip").unwrap();
    let cap = payload_capacity(
        &free,
        tipf,
        &q2(0.3, 0.4),
        &gravity(),
        &Vector3::zeros(),
        &opts(),
    );
    assert!(cap.unwrap().is_unlimited());
    let cap = payload_capacity(
        &robot,
        tip,
        &q2(0.3, 0.4),
        &Vector3::zeros(),
        &Vector3::zeros(),
        &opts(),
    );
    assert!(cap.unwrap().is_unlimited());
    // A force along z reaches no joint of a planar arm (J_z = 0 exactly).
    let cap = force_capacity(&robot, tip, &q2(0.3, 0.4), &Vector3::z(), &opts()).unwrap();
    assert!(cap.is_unlimited());
}

#[test]
fn effort_scale_scales_the_limits() {
    let robot = arm::<E60x20>();
    let tip = Planar::<2, E60x20>::frame("tip").unwrap();
    let q = q2(0.0, 0.0);
    let o = CapacityOptions {
        effort_scale: 0.5,
        ..opts()
    };
    let cap = payload_capacity(&robot, tip, &q, &gravity(), &Vector3::zeros(), &o).unwrap();
    // Shoulder at 30: (30 − 23.0535) / 16.677 = 0.416532; elbow at 10: 6.5665 / 6.867 = 0.956.
    assert!(rel(cap.max, 6.9465 / 16.677) < 1e-13);
    assert_eq!(cap.effort, SVector::from([30.0, 10.0]));
}

// ---------------------------------------------------------------------------------------------
// Capacity against brute force

#[test]
fn payload_capacity_matches_a_scan_of_actuator_torque() {
    let mut rng = Rng(0x5eed_ca9a);
    let mut worst = 0.0_f64;
    let (mut limited, mut unloaded_infeasible, mut infeasible) = (0, 0, 0);
    fn one<E: Efforts<2>>(rng: &mut Rng, counts: &mut (usize, usize, usize)) -> f64 {
        let robot = arm::<E>();
        let tip = Planar::<2, E>::frame("tip").unwrap();
        let q = q2(PI * rng.next(), PI * rng.next());
        let c = Vector3::new(1.5 * rng.next(), 1.5 * rng.next(), 1.5 * rng.next());
        let cap = payload_capacity(&robot, tip, &q, &gravity(), &c, &opts());
        match &cap {
            Ok(k) if !k.holds_unloaded() => counts.1 += 1,
            Ok(_) => counts.0 += 1,
            Err(_) => counts.2 += 1,
        }
        check_against_scan(&cap, |m| {
            holds(&robot, &q, payload_wrench(&robot, &q, &c, m))
        })
    }
    let mut counts = (0, 0, 0);
    for _ in 0..60 {
        worst = worst.max(one::<E60x20>(&mut rng, &mut counts));
        worst = worst.max(one::<E20x8>(&mut rng, &mut counts));
    }
    (limited, unloaded_infeasible, infeasible) = (
        limited + counts.0,
        unloaded_infeasible + counts.1,
        infeasible + counts.2,
    );
    eprintln!(
        "payload vs scan: {limited} holding, {unloaded_infeasible} needing a counterweight, {infeasible} infeasible; worst relative error {worst:e}"
    );
    assert!(limited > 20 && infeasible > 0);
}

#[test]
fn force_and_wrench_capacity_match_a_scan_of_actuator_torque() {
    let mut rng = Rng(0xf0_4ce);
    let robot = arm::<E20x8>();
    let tip = Planar::<2, E20x8>::frame("tip").unwrap();
    let mut worst = 0.0_f64;
    let mut cases = [0usize; 3];
    for _ in 0..80 {
        let q = q2(PI * rng.next(), PI * rng.next());
        let d = Vector3::new(rng.next(), rng.next(), 0.0);
        let cap = force_capacity(&robot, tip, &q, &d, &opts());
        cases[match &cap {
            Ok(c) if c.holds_unloaded() => 0,
            Ok(_) => 1,
            Err(_) => 2,
        }] += 1;
        let u = d.normalize();
        worst = worst.max(check_against_scan(&cap, |s| {
            holds(&robot, &q, Wrench::force(u * s))
        }));
        // A wrench with a moment: f = (dx, dy), m_z = dz (N·m per unit).
        let w = SVector::<f64, 6>::new(rng.next(), rng.next(), 0.0, 0.0, 0.0, rng.next());
        let cap = wrench_capacity(&robot, tip, &q, &w, &opts());
        worst = worst.max(check_against_scan(&cap, |s| {
            holds(&robot, &q, Wrench::from_vector(&(w * s)))
        }));
    }
    eprintln!("force/wrench vs scan: cases (holding, counterbalanced, infeasible) {cases:?}, worst relative error {worst:e}");
    assert!(cases[0] > 10);
}

/// A random `6 × N` Jacobian, base torque and limits (`e ∈ [0.5, 2.5]`, one in five joints
/// unlimited when `unlimited`).
fn random_parts<const N: usize>(
    rng: &mut Rng,
    base_scale: f64,
    unlimited: bool,
) -> (SVector<f64, N>, SMatrix<f64, 6, N>, SVector<f64, N>) {
    let j = SMatrix::<f64, 6, N>::from_fn(|_, _| rng.next());
    let g = SVector::<f64, N>::from_fn(|_, _| base_scale * rng.next());
    let e = SVector::<f64, N>::from_fn(|_, _| {
        let x = 1.5 + rng.next();
        if unlimited && rng.next() > 0.6 {
            f64::INFINITY
        } else {
            x
        }
    });
    (g, j, e)
}

/// `|τ₀ + Jᵀ w| ≤ e` joint by joint (the brute-force feasibility of the parts layer).
fn feasible_parts<const N: usize>(
    g: &SVector<f64, N>,
    j: &SMatrix<f64, 6, N>,
    e: &SVector<f64, N>,
    w: &SVector<f64, 6>,
    slack: f64,
) -> bool {
    let tau = g + j.transpose() * w;
    (0..N).all(|i| tau[i].abs() <= e[i] + slack)
}

#[test]
fn capacity_from_parts_matches_a_scan() {
    let mut rng = Rng(0x0bad_cafe);
    let mut worst = 0.0_f64;
    let mut n_ok = 0;
    for _ in 0..200 {
        let (g, j, e) = random_parts::<6>(&mut rng, 2.0, true);
        let d = SVector::<f64, 6>::from_fn(|_, _| rng.next());
        let cap = capacity_from_parts(&g, &j, &d, &e, &opts());
        if cap.is_ok() {
            n_ok += 1;
        }
        // Reuse the 2-joint scan on the 6-joint parts through a closure.
        let ok = |s: f64| feasible_parts(&g, &j, &e, &(d * s), 0.0);
        match &cap {
            Ok(c) if c.is_unlimited() => assert!(ok(1e6)),
            Ok(c) => {
                let range = 1.5 * c.max + 1.0;
                let (lo, hi) = scan(ok, range, STEPS).unwrap_or_else(|| {
                    assert!(
                        c.max - c.min < 2.0 * range / STEPS as f64 && ok(0.5 * (c.min + c.max))
                    );
                    (c.min, c.max)
                });
                let err = rel(c.max, hi).max(rel(c.min, lo));
                assert!(err < 1e-9, "{c:?} vs [{lo}, {hi}]");
                worst = worst.max(err);
            }
            Err(CapacityError::Infeasible {
                joint,
                torque,
                effort,
            }) => {
                assert!(torque.abs() > *effort && g[*joint] == *torque);
                assert!(scan(ok, 100.0, STEPS).is_none());
            }
            Err(other) => panic!("{other:?}"),
        }
    }
    eprintln!("capacity_from_parts vs scan: {n_ok}/200 feasible, worst relative error {worst:e}");
    assert!(n_ok > 50);
}

// ---------------------------------------------------------------------------------------------
// 2-D slices

/// The signed distance of `p` inside edge `k` of a counterclockwise polygon (positive inside).
fn edge_distance(v: &[Vector2<f64>], k: usize, p: &Vector2<f64>) -> f64 {
    let (a, b) = (v[k], v[(k + 1) % v.len()]);
    let e = b - a;
    (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / e.norm()
}

/// Checks a polygon against the brute-force constraints `|τ₀ + Jᵀ(s₁a₁ + s₂a₂)| ≤ e`: each
/// vertex feasible and on at least two limits, each edge's limit reached at both ends, the
/// order counterclockwise and convex; then Monte Carlo: inside ⇔ feasible away from the
/// boundary, the area, and rays from the centroid. Returns (relative area error, its σ).
fn check_polygon<const N: usize, const M: usize>(
    poly: &Polygon<M>,
    g: &SVector<f64, N>,
    j: &SMatrix<f64, 6, N>,
    e: &SVector<f64, N>,
    rng: &mut Rng,
    samples: usize,
) -> (f64, f64) {
    let [a1, a2] = *poly.axes();
    let tau = |s: &Vector2<f64>| g + j.transpose() * (a1 * s.x + a2 * s.y);
    let v = poly.vertices();
    let size = v.iter().fold(0.0_f64, |m, p| m.max(p.amax()));
    let scale = e
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0_f64, |m, x| m.max(*x))
        + g.amax();
    let on = |s: &Vector2<f64>, l: Limit| {
        (l.side.sign() * tau(s)[l.joint] - e[l.joint]).abs() <= 1e-9 * scale
    };
    for (k, p) in v.iter().enumerate() {
        let t = tau(p);
        for i in 0..N {
            assert!(
                t[i].abs() <= e[i] + 1e-9 * scale,
                "vertex {k} violates joint {i}"
            );
        }
        let active = (0..N)
            .flat_map(|i| [Side::Upper, Side::Lower].map(|side| Limit { joint: i, side }))
            .filter(|l| on(p, *l))
            .count();
        assert!(
            active >= 2 || v.len() < 3,
            "vertex {k} is on {active} limits"
        );
        let l = poly.edges()[k];
        assert!(
            on(p, l) && on(&v[(k + 1) % v.len()], l),
            "edge {k} is not on {l:?}"
        );
        // Convex, counterclockwise: each next vertex is on the left of the edge.
        if v.len() >= 3 {
            assert!(edge_distance(v, k, &v[(k + 2) % v.len()]) > -1e-9 * size);
        }
    }
    assert!(poly.area() > 0.0);
    let (mut lo, mut hi) = (
        Vector2::repeat(f64::INFINITY),
        Vector2::repeat(f64::NEG_INFINITY),
    );
    for p in v {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let pad = (hi - lo) * 0.05;
    let (lo, hi) = (lo - pad, hi + pad);
    let boundary = 1e-7 * size;
    let mut hits = 0usize;
    for _ in 0..samples {
        let s = Vector2::new(
            lo.x + (hi.x - lo.x) * 0.5 * (rng.next() + 1.0),
            lo.y + (hi.y - lo.y) * 0.5 * (rng.next() + 1.0),
        );
        let t = tau(&s);
        let feasible = (0..N).all(|i| t[i].abs() <= e[i]);
        let depth = (0..v.len())
            .map(|k| edge_distance(v, k, &s))
            .fold(f64::INFINITY, f64::min);
        if depth.abs() > boundary {
            assert_eq!(feasible, depth > 0.0, "sample {s:?} at depth {depth:e}");
        }
        hits += feasible as usize;
    }
    let box_area = (hi.x - lo.x) * (hi.y - lo.y);
    let p = hits as f64 / samples as f64;
    let mc = p * box_area;
    let sigma = box_area * (p * (1.0 - p) / samples as f64).sqrt();
    assert!(
        (mc - poly.area()).abs() <= 5.0 * sigma,
        "area {} vs Monte Carlo {mc} ± {sigma}",
        poly.area()
    );
    // Rays from the centroid: just inside the boundary feasible, just outside infeasible.
    let c = v.iter().fold(Vector2::zeros(), |a, p| a + p) / v.len() as f64;
    for _ in 0..64 {
        let th = PI * rng.next();
        let u = Vector2::new(th.cos(), th.sin());
        // Exit distance: the smallest positive r with c + r u on an edge line.
        let r = (0..v.len())
            .filter_map(|k| {
                let (a, b) = (v[k], v[(k + 1) % v.len()]);
                let n = Vector2::new(b.y - a.y, a.x - b.x); // outward normal
                let un = n.dot(&u);
                (un > 0.0).then(|| n.dot(&(a - c)) / un)
            })
            .fold(f64::INFINITY, f64::min);
        let inside = tau(&(c + u * r * (1.0 - 1e-6)));
        let outside = tau(&(c + u * r * (1.0 + 1e-6)));
        assert!((0..N).all(|i| inside[i].abs() <= e[i]));
        assert!((0..N).any(|i| outside[i].abs() > e[i]));
    }
    ((mc - poly.area()).abs() / poly.area(), sigma / poly.area())
}

#[test]
fn force_slice_of_the_bent_2r_arm_is_the_hand_parallelogram() {
    // At q = (40°, 30°) the slice (f_x, f_y) is {f : |g + J_xyᵀ f| ≤ e}, a parallelogram with
    // corners f = J_xy⁻ᵀ (±e − g) and area (2e₁)(2e₂) / |det J_xy| = 4 · 60 · 20 / (l₁ l₂ sin q₂)
    // = 4800 / 0.35 = 13714.29 N².
    let robot = arm::<E60x20>();
    let tip = Planar::<2, E60x20>::frame("tip").unwrap();
    let q = q2(40f64.to_radians(), 30f64.to_radians());
    let axes = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(1, 1.0),
    ];
    let poly: Polygon<4> = wrench_polytope_2d(&robot, tip, &q, &axes, &opts()).unwrap();
    assert_eq!(poly.len(), 4);
    assert!(poly.holds_unloaded());
    eprintln!(
        "bent 2R force slice: area {} N² (hand {})",
        poly.area(),
        4800.0 / 0.35
    );
    assert!(rel(poly.area(), 4800.0 / 0.35) < 1e-12);
    let j = robot.frame_jacobian(tip, &q);
    let jxy = Matrix2::new(j[(0, 0)], j[(0, 1)], j[(1, 0)], j[(1, 1)]);
    let inv_t = jxy.transpose().try_inverse().unwrap();
    let g = robot.gravity_torque(&q);
    for s1 in [-1.0, 1.0] {
        for s2 in [-1.0, 1.0] {
            let f = inv_t * (Vector2::new(s1 * 60.0, s2 * 20.0) - g);
            let near = poly.vertices().iter().any(|v| (v - f).amax() < 1e-10);
            assert!(near, "corner {f:?} missing from {:?}", poly.vertices());
        }
    }
    // Every vertex through actuator_torque: a force exerted by the robot at the tip, at the
    // limit of the edges' joints.
    for (k, v) in poly.vertices().iter().enumerate() {
        let w = Wrench::from_vector(&poly.wrench(v));
        let tau = robot.actuator_torque(&q, &[w], &SVector::zeros());
        for l in [poly.edges()[k], poly.edges()[(k + 3) % 4]] {
            assert!((tau[l.joint] - l.side.sign() * E60x20::EFFORT[l.joint]).abs() < 1e-10);
        }
    }
    let mut rng = Rng(7);
    let (e, sigma) = check_polygon(&poly, &g, &j, &effort_limits(&robot), &mut rng, 100_000);
    eprintln!("  Monte Carlo area error {e:.2e} (σ {sigma:.2e})");
}

#[test]
fn force_slice_of_the_3r_arm_against_independent_vertex_enumeration() {
    // Three strips in the plane: up to a hexagon. Compare with every pairwise intersection of
    // the six lines that satisfies all limits (computed by nalgebra's inverse).
    let robot = arm3::<E3>();
    let tip = Planar::<3, E3>::frame("tip").unwrap();
    let axes = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(1, 1.0),
    ];
    let mut rng = Rng(33);
    let mut counts = [0usize; 7];
    for trial in 0..40 {
        let q = SVector::<f64, 3>::from_fn(|_, _| 2.5 * rng.next());
        let res: Result<Polygon<6>, _> = wrench_polytope_2d(&robot, tip, &q, &axes, &opts());
        let Ok(poly) = res else {
            assert!(
                matches!(res, Err(CapacityError::Infeasible { .. })),
                "{res:?}"
            );
            continue;
        };
        let j = robot.frame_jacobian(tip, &q);
        let g = robot.gravity_torque(&q);
        let mut brute: Vec<Vector2<f64>> = Vec::new();
        for a in 0..3 {
            for b in a + 1..3 {
                let m = Matrix2::new(j[(0, a)], j[(1, a)], j[(0, b)], j[(1, b)]);
                let Some(inv) = m.try_inverse() else { continue };
                for sa in [-1.0, 1.0] {
                    for sb in [-1.0, 1.0] {
                        let f = inv
                            * Vector2::new(sa * E3::EFFORT[a] - g[a], sb * E3::EFFORT[b] - g[b]);
                        let w = Wrench::force(Vector3::new(f.x, f.y, 0.0));
                        let tau = robot.actuator_torque(&q, &[w], &SVector::zeros());
                        if (0..3).all(|i| tau[i].abs() <= E3::EFFORT[i] * (1.0 + 1e-12))
                            && !brute.iter().any(|p| (p - f).amax() < 1e-9)
                        {
                            brute.push(f);
                        }
                    }
                }
            }
        }
        assert_eq!(
            poly.len(),
            brute.len(),
            "trial {trial}: {:?} vs {brute:?}",
            poly.vertices()
        );
        for f in &brute {
            assert!(poly.vertices().iter().any(|v| (v - f).amax() < 1e-9));
        }
        counts[poly.len()] += 1;
        if trial < 4 {
            check_polygon(&poly, &g, &j, &effort_limits(&robot), &mut rng, 20_000);
        }
    }
    eprintln!("3R force slices by vertex count: {counts:?}");
    assert!(counts[6] > 0);
}

#[test]
fn random_slices_match_brute_force() {
    let mut rng = Rng(0xdead_beef);
    let (mut worst_area, mut n, mut without_origin, mut vertices) = (0.0_f64, 0, 0, [0usize; 11]);
    for trial in 0..60 {
        let (g, j, e) = random_parts::<5>(&mut rng, if trial % 3 == 0 { 2.5 } else { 0.8 }, true);
        let axes = [
            SVector::<f64, 6>::from_fn(|_, _| rng.next()),
            SVector::<f64, 6>::from_fn(|_, _| rng.next()),
        ];
        let res: Result<Polygon<10>, _> = wrench_polytope_2d_from_parts(&g, &j, &axes, &e, &opts());
        let poly = match res {
            Ok(p) => p,
            Err(CapacityError::Infeasible { .. }) => continue,
            Err(CapacityError::Unbounded { wrench }) => {
                // Fewer than two limited joints: the wrench reaches no limited joint.
                let w = SVector::from(wrench);
                let t = j.transpose() * w;
                assert!((0..5).all(|i| e[i].is_infinite() || t[i].abs() < 1e-12));
                continue;
            }
            Err(other) => panic!("{other:?}"),
        };
        if !poly.holds_unloaded() {
            without_origin += 1;
            assert!(!feasible_parts(&g, &j, &e, &SVector::zeros(), 0.0));
        }
        vertices[poly.len()] += 1;
        let (err, sigma) = check_polygon(&poly, &g, &j, &e, &mut rng, 20_000);
        assert!(err <= 5.0 * sigma);
        worst_area = worst_area.max(err);
        n += 1;
    }
    eprintln!(
        "random 2-D slices: {n} checked ({without_origin} without the origin), by vertex count {vertices:?}, worst Monte Carlo area error {worst_area:.2e}"
    );
    assert!(n > 30);
}

#[test]
fn stretched_arm_force_slice_is_unbounded_along_the_arm() {
    // q = 0: J_x = 0, so a force along x reaches no joint.
    let robot = arm::<E60x20>();
    let tip = Planar::<2, E60x20>::frame("tip").unwrap();
    let axes = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(1, 1.0),
    ];
    let res: Result<Polygon<4>, _> = wrench_polytope_2d(&robot, tip, &q2(0.0, 0.0), &axes, &opts());
    match res {
        Err(CapacityError::Unbounded { wrench }) => {
            assert!((wrench[0].abs() - 1.0).abs() < 1e-15 && wrench[1..].iter().all(|x| *x == 0.0));
        }
        other => panic!("expected Unbounded, got {other:?}"),
    }
    // So is a slice that only an unlimited joint feels strongly enough… with both unlimited.
    let free = arm::<EInf>();
    let tipf = Planar::<2, EInf>::frame("tip").unwrap();
    let res: Result<Polygon<4>, _> = wrench_polytope_2d(&free, tipf, &q2(0.7, 0.5), &axes, &opts());
    assert!(matches!(res, Err(CapacityError::Unbounded { .. })));
    // The 3-D slice (f_x, f_y, m_z) of a 2R arm is unbounded: two joints, three directions. The
    // direction reported moves the tip with no joint torque: J_xyφᵀ w = 0.
    let axes3 = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(1, 1.0),
        SVector::<f64, 6>::ith(5, 1.0),
    ];
    let q = q2(0.7, 0.5);
    let res: Result<Polytope<8>, _> = wrench_polytope_3d(&robot, tip, &q, &axes3, &opts());
    let Err(CapacityError::Unbounded { wrench }) = res else {
        panic!("expected Unbounded, got {res:?}")
    };
    let t = robot.frame_jacobian(tip, &q).transpose() * SVector::from(wrench);
    assert!(t.amax() < 1e-14);
}

#[test]
fn infeasible_and_counterbalanced_slices() {
    // e = (20, 20) at q = 0: the shoulder cannot hold the arm. The slice (f_y, m_z) is the
    // parallelogram |23.0535 + 1.7 f + m| ≤ 20, |3.4335 + 0.7 f + m| ≤ 20: non-empty, without
    // the origin.
    let robot = arm::<E20x20>();
    let tip = Planar::<2, E20x20>::frame("tip").unwrap();
    let q = q2(0.0, 0.0);
    let axes = [
        SVector::<f64, 6>::ith(1, 1.0),
        SVector::<f64, 6>::ith(5, 1.0),
    ];
    let poly: Polygon<4> = wrench_polytope_2d(&robot, tip, &q, &axes, &opts()).unwrap();
    assert!(!poly.holds_unloaded());
    assert!(rel(poly.area(), 1600.0 / 1.0) < 1e-12);
    // A slice the shoulder does not feel (f_x, f_z): it must hold 23.05 > 20 itself: empty.
    let axes = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(2, 1.0),
    ];
    let res: Result<Polygon<4>, _> = wrench_polytope_2d(&robot, tip, &q, &axes, &opts());
    assert!(
        matches!(res, Err(CapacityError::Infeasible { joint: 0, .. })),
        "{res:?}"
    );
    // An empty slice that every joint feels: |−10 + s₁| ≤ 1 (joint 0) and |s₁| ≤ 1 (joint 1)
    // do not meet; joint 2 bounds s₂ (|s₂| ≤ 1).
    let g = SVector::<f64, 3>::new(-10.0, 0.0, 0.0);
    let j = SMatrix::<f64, 6, 3>::from_fn(|r, c| match (r, c) {
        (0, 0) | (0, 1) | (1, 2) => 1.0,
        _ => 0.0,
    });
    let e = SVector::<f64, 3>::repeat(1.0);
    let axes = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(1, 1.0),
    ];
    let res: Result<Polygon<6>, _> = wrench_polytope_2d_from_parts(&g, &j, &axes, &e, &opts());
    assert!(
        matches!(res, Err(CapacityError::Infeasible { joint: 0, .. })),
        "{res:?}"
    );
    // The same conflict in 3-D, with a fourth joint (m_z) so the normals span R³.
    let g4 = SVector::<f64, 4>::new(-10.0, 0.0, 0.0, 0.0);
    let j4 = SMatrix::<f64, 6, 4>::from_fn(|r, c| match (r, c) {
        (0, 0) | (0, 1) | (1, 2) | (5, 3) => 1.0,
        _ => 0.0,
    });
    let e4 = SVector::<f64, 4>::repeat(1.0);
    let axes3 = [axes[0], axes[1], SVector::<f64, 6>::ith(5, 1.0)];
    let res: Result<Polytope<12>, _> =
        wrench_polytope_3d_from_parts(&g4, &j4, &axes3, &e4, &opts());
    assert!(
        matches!(res, Err(CapacityError::Infeasible { joint: 0, .. })),
        "{res:?}"
    );
    // Empty and unbounded: without the m_z joint (rank 2), and with only the two conflicting
    // joints (rank 1), the slice is unbounded but still empty, reported as Infeasible.
    let res: Result<Polytope<12>, _> = wrench_polytope_3d_from_parts(&g, &j, &axes3, &e, &opts());
    assert!(
        matches!(res, Err(CapacityError::Infeasible { joint: 0, .. })),
        "{res:?}"
    );
    let e2 = SVector::<f64, 3>::new(1.0, 1.0, f64::INFINITY);
    let res: Result<Polytope<12>, _> = wrench_polytope_3d_from_parts(&g, &j, &axes3, &e2, &opts());
    assert!(
        matches!(res, Err(CapacityError::Infeasible { joint: 0, .. })),
        "{res:?}"
    );
    let res: Result<Polygon<6>, _> = wrench_polytope_2d_from_parts(&g, &j, &axes, &e2, &opts());
    assert!(
        matches!(res, Err(CapacityError::Infeasible { joint: 0, .. })),
        "{res:?}"
    );
    // … while overlapping strips of the same joints are unbounded.
    let gz = SVector::<f64, 3>::new(-1.5, 0.0, 0.0);
    let res: Result<Polygon<6>, _> = wrench_polytope_2d_from_parts(&gz, &j, &axes, &e2, &opts());
    assert!(
        matches!(res, Err(CapacityError::Unbounded { wrench }) if wrench[1].abs() == 1.0),
        "{res:?}"
    );
    let res: Result<Polytope<12>, _> = wrench_polytope_3d_from_parts(&gz, &j, &axes3, &e, &opts());
    assert!(
        matches!(res, Err(CapacityError::Unbounded { .. })),
        "{res:?}"
    );
    // A passive joint (e = 0) flattens the slice to a segment.
    let g = SVector::<f64, 2>::zeros();
    let j = SMatrix::<f64, 6, 2>::from_fn(|r, c| if r == c { 1.0 } else { 0.0 });
    let e = SVector::<f64, 2>::new(0.0, 1.0);
    let poly: Polygon<4> = wrench_polytope_2d_from_parts(&g, &j, &axes, &e, &opts()).unwrap();
    assert_eq!(poly.len(), 2);
    assert_eq!(poly.area(), 0.0);
    let mut ends: Vec<_> = poly.vertices().iter().map(|v| (v.x, v.y)).collect();
    ends.sort_by(|a, b| a.1.total_cmp(&b.1));
    assert_eq!(ends, vec![(0.0, -1.0), (0.0, 1.0)]);
}

// ---------------------------------------------------------------------------------------------
// 3-D slices

/// The volume of the convex hull of `verts`, facet by facet: the vertices on each limit plane,
/// ordered by angle about their centroid, as a fan of triangles; each facet a pyramid with
/// apex at the vertices' mean. Also checks each vertex lies on ≥ 3 limit planes.
fn hull_volume<const N: usize>(
    verts: &[Vector3<f64>],
    normals: &[Vector3<f64>; N],
    g: &SVector<f64, N>,
    e: &SVector<f64, N>,
) -> f64 {
    let tol = 1e-9
        * (e.iter()
            .filter(|x| x.is_finite())
            .fold(0.0_f64, |m, x| m.max(*x))
            + g.amax());
    let center = verts.iter().fold(Vector3::zeros(), |a, v| a + v) / verts.len() as f64;
    let mut active = vec![0usize; verts.len()];
    let mut volume = 0.0;
    for i in 0..N {
        if !e[i].is_finite() {
            continue;
        }
        for sign in [1.0, -1.0] {
            let n = normals[i];
            let on: Vec<usize> = (0..verts.len())
                .filter(|&k| (sign * (g[i] + n.dot(&verts[k])) - e[i]).abs() <= tol)
                .collect();
            for &k in &on {
                active[k] += 1;
            }
            if on.len() < 3 {
                continue;
            }
            let c = on.iter().fold(Vector3::zeros(), |a, &k| a + verts[k]) / on.len() as f64;
            let u = (verts[on[0]] - c).normalize();
            let w = n.normalize().cross(&u);
            let mut ang: Vec<(f64, Vector3<f64>)> = on
                .iter()
                .map(|&k| {
                    let d = verts[k] - c;
                    (d.dot(&w).atan2(d.dot(&u)), verts[k])
                })
                .collect();
            ang.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut area = 0.0;
            for k in 0..ang.len() {
                let (p, q) = (ang[k].1 - c, ang[(k + 1) % ang.len()].1 - c);
                area += 0.5 * p.cross(&q).norm();
            }
            let height = (e[i] - sign * (g[i] + n.dot(&center))) / n.norm();
            volume += area * height / 3.0;
        }
    }
    for (k, a) in active.iter().enumerate() {
        assert!(*a >= 3, "vertex {k} is on {a} limit planes");
    }
    volume
}

#[test]
fn polytope_3d_of_the_3r_arm_is_a_parallelepiped() {
    // (f_x, f_y, m_z) at the tip of a planar 3R arm: three strips in R³, a parallelepiped of
    // 8 vertices and volume (2e₁)(2e₂)(2e₃) / |det| with det = l₁ l₂ sin q₂ (the tip's
    // (x, y, φ) Jacobian of a planar 3R arm).
    let robot = arm3::<E3>();
    let tip = Planar::<3, E3>::frame("tip").unwrap();
    let q = SVector::<f64, 3>::new(0.4, 0.9, -0.6);
    let axes = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(1, 1.0),
        SVector::<f64, 6>::ith(5, 1.0),
    ];
    let poly: Polytope<8> = wrench_polytope_3d(&robot, tip, &q, &axes, &opts()).unwrap();
    assert_eq!(poly.len(), 8);
    for (v, l) in poly.vertices().iter().zip(poly.defining_limits()) {
        let w = Wrench::from_vector(&poly.wrench(v));
        let tau = robot.actuator_torque(&q, &[w], &SVector::zeros());
        for limit in l {
            assert!((tau[limit.joint] - limit.side.sign() * E3::EFFORT[limit.joint]).abs() < 1e-10);
        }
    }
    let j = robot.frame_jacobian(tip, &q);
    let g = robot.gravity_torque(&q);
    let normals: [Vector3<f64>; 3] =
        std::array::from_fn(|i| Vector3::new(j[(0, i)], j[(1, i)], j[(5, i)]));
    let volume = hull_volume(poly.vertices(), &normals, &g, &effort_limits(&robot));
    let hand = 8.0 * 25.0 * 12.0 * 5.0 / (0.8 * 0.6 * 0.9f64.sin()).abs();
    eprintln!("3R (f_x, f_y, m_z) slice: volume {volume} (hand {hand})");
    assert!(rel(volume, hand) < 1e-10);
}

#[test]
fn random_polytopes_3d_match_brute_force() {
    let mut rng = Rng(0x3d_5eed);
    let (mut checked, mut worst_volume, mut counts) = (0, 0.0_f64, Vec::new());
    for trial in 0..30 {
        let (g, j, e) = random_parts::<6>(
            &mut rng,
            if trial % 3 == 0 { 2.5 } else { 0.8 },
            trial % 2 == 0,
        );
        let axes: [SVector<f64, 6>; 3] =
            std::array::from_fn(|_| SVector::from_fn(|_, _| rng.next()));
        let res: Result<Polytope<24>, _> =
            wrench_polytope_3d_from_parts(&g, &j, &axes, &e, &opts());
        let normals: [Vector3<f64>; 6] = std::array::from_fn(|i| {
            Vector3::new(
                j.column(i).dot(&axes[0]),
                j.column(i).dot(&axes[1]),
                j.column(i).dot(&axes[2]),
            )
        });
        let feasible = |s: &Vector3<f64>, slack: f64| {
            (0..6).all(|i| (g[i] + normals[i].dot(s)).abs() <= e[i] + slack)
        };
        // Independent enumeration: every triple of the 2L limit planes, by LU.
        let planes: Vec<(usize, f64)> = (0..6)
            .filter(|&i| e[i].is_finite())
            .flat_map(|i| [(i, 1.0), (i, -1.0)])
            .collect();
        let mut brute: Vec<Vector3<f64>> = Vec::new();
        for a in 0..planes.len() {
            for b in a + 1..planes.len() {
                for c in b + 1..planes.len() {
                    let rows = [planes[a], planes[b], planes[c]];
                    let m = Matrix3::from_rows(&rows.map(|(i, _)| normals[i].transpose()));
                    if m.determinant().abs() < 1e-9 {
                        continue;
                    }
                    let rhs = Vector3::from(rows.map(|(i, s)| s * e[i] - g[i]));
                    let Some(s) = m.lu().solve(&rhs) else {
                        continue;
                    };
                    if feasible(&s, 1e-9) && !brute.iter().any(|p| (p - s).amax() < 1e-7) {
                        brute.push(s);
                    }
                }
            }
        }
        let poly = match res {
            Ok(p) => p,
            Err(CapacityError::Infeasible { .. }) => {
                assert!(brute.is_empty());
                continue;
            }
            Err(CapacityError::Unbounded { wrench }) => {
                let t = j.transpose() * SVector::from(wrench);
                assert!((0..6).all(|i| e[i].is_infinite() || t[i].abs() < 1e-12));
                continue;
            }
            Err(other) => panic!("{other:?}"),
        };
        assert_eq!(poly.len(), brute.len(), "trial {trial}");
        for s in &brute {
            assert!(poly.vertices().iter().any(|v| (v - s).amax() < 1e-7));
        }
        for v in poly.vertices() {
            assert!(feasible(v, 1e-9));
        }
        counts.push(poly.len());
        // Monte Carlo: every feasible sample is inside the hull (u·x ≤ support(u) for many u),
        // and the hull's volume matches the fraction of feasible samples.
        let (mut lo, mut hi) = (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        );
        for v in poly.vertices() {
            lo = lo.inf(v);
            hi = hi.sup(v);
        }
        let pad = (hi - lo) * 0.05;
        let (lo, hi) = (lo - pad, hi + pad);
        let dirs: Vec<(Vector3<f64>, f64)> = (0..200)
            .map(|_| {
                let u = Vector3::new(rng.next(), rng.next(), rng.next()).normalize();
                (u, poly.support(&u))
            })
            .collect();
        let samples = 30_000;
        let mut hits = 0;
        for _ in 0..samples {
            let s = lo
                + (hi - lo).component_mul(&Vector3::new(
                    0.5 * (rng.next() + 1.0),
                    0.5 * (rng.next() + 1.0),
                    0.5 * (rng.next() + 1.0),
                ));
            if feasible(&s, 0.0) {
                hits += 1;
                for (u, h) in &dirs {
                    assert!(u.dot(&s) <= h + 1e-9 * h.abs().max(1.0));
                }
            }
        }
        let box_volume = (hi - lo).product();
        let p = hits as f64 / samples as f64;
        let mc = p * box_volume;
        let sigma = box_volume * (p * (1.0 - p) / samples as f64).sqrt();
        let volume = hull_volume(poly.vertices(), &normals, &g, &e);
        assert!(
            (volume - mc).abs() <= 5.0 * sigma,
            "volume {volume} vs Monte Carlo {mc} ± {sigma}"
        );
        worst_volume = worst_volume.max((volume - mc).abs() / volume);
        checked += 1;
    }
    counts.sort();
    eprintln!("random 3-D slices: {checked} checked, vertex counts {counts:?}, worst Monte Carlo volume error {worst_volume:.2e}");
    assert!(checked > 10);
}

// ---------------------------------------------------------------------------------------------
// Failure modes

#[test]
fn non_finite_inputs_are_errors() {
    let robot = arm::<E60x20>();
    let tip = Planar::<2, E60x20>::frame("tip").unwrap();
    let q = q2(0.3, 0.4);
    let nan_q = q2(f64::NAN, 0.4);
    let z = Vector3::zeros();
    let nan3 = Vector3::new(0.0, f64::INFINITY, 0.0);
    let input = |what| CapacityError::NonFiniteInput { what };
    let o = opts();
    assert_eq!(
        payload_capacity(&robot, tip, &nan_q, &gravity(), &z, &o),
        Err(input("q"))
    );
    assert_eq!(
        payload_capacity(&robot, tip, &q, &nan3, &z, &o),
        Err(input("gravity"))
    );
    assert_eq!(
        payload_capacity(&robot, tip, &q, &gravity(), &nan3, &o),
        Err(input("com_offset"))
    );
    assert_eq!(
        force_capacity(&robot, tip, &q, &nan3, &o),
        Err(input("direction"))
    );
    assert_eq!(
        force_capacity(&robot, tip, &nan_q, &Vector3::x(), &o),
        Err(input("q"))
    );
    let nan6 = SVector::<f64, 6>::repeat(f64::NAN);
    assert_eq!(
        wrench_capacity(&robot, tip, &q, &nan6, &o),
        Err(input("direction"))
    );
    let axes = [SVector::<f64, 6>::ith(0, 1.0), nan6];
    let res: Result<Polygon<4>, _> = wrench_polytope_2d(&robot, tip, &q, &axes, &o);
    assert_eq!(res, Err(input("axes")));
    let res: Result<Polygon<4>, _> = wrench_polytope_2d(&robot, tip, &nan_q, &axes, &o);
    assert_eq!(res, Err(input("q")));
    let w = [Wrench::force(nan3)];
    assert_eq!(
        effort_margin(&robot, &q, &w, &SVector::zeros()),
        Err(input("wrenches"))
    );
    assert_eq!(
        effort_margin(&robot, &nan_q, &[Wrench::zero()], &SVector::zeros()),
        Err(input("q"))
    );
    let (g, j) = (
        SVector::<f64, 2>::new(f64::NAN, 0.0),
        SMatrix::<f64, 6, 2>::zeros(),
    );
    let e = SVector::<f64, 2>::repeat(1.0);
    let d = SVector::<f64, 6>::ith(0, 1.0);
    assert_eq!(
        capacity_from_parts(&g, &j, &d, &e, &o),
        Err(input("base torque"))
    );
    let mut jn = j;
    jn[(3, 1)] = f64::NEG_INFINITY;
    assert_eq!(
        capacity_from_parts(&e, &jn, &d, &e, &o),
        Err(input("jacobian"))
    );
    assert_eq!(effort_margin_from_parts(&g, &e), Err(input("torque")));
    assert!(input("q").to_string().contains("non-finite"));
}

#[test]
fn invalid_options_limits_and_directions_are_errors() {
    let robot = arm::<E60x20>();
    let tip = Planar::<2, E60x20>::frame("tip").unwrap();
    let q = q2(0.3, 0.4);
    for bad in [
        CapacityOptions {
            effort_scale: 0.0,
            ..opts()
        },
        CapacityOptions {
            effort_scale: f64::INFINITY,
            ..opts()
        },
        CapacityOptions {
            sensitivity_tolerance: -1.0,
            ..opts()
        },
        CapacityOptions {
            sensitivity_tolerance: 1.0,
            ..opts()
        },
        CapacityOptions {
            feasibility_tolerance: f64::NAN,
            ..opts()
        },
    ] {
        assert!(matches!(
            bad.validate(),
            Err(CapacityError::InvalidOption { .. })
        ));
        let res = payload_capacity(&robot, tip, &q, &gravity(), &Vector3::zeros(), &bad);
        assert!(matches!(res, Err(CapacityError::InvalidOption { .. })));
    }
    assert_eq!(opts().validate(), Ok(()));
    let (g, j) = (SVector::<f64, 2>::zeros(), SMatrix::<f64, 6, 2>::identity());
    let d = SVector::<f64, 6>::ith(0, 1.0);
    for bad in [f64::NAN, -1.0] {
        let e = SVector::<f64, 2>::new(1.0, bad);
        let res = capacity_from_parts(&g, &j, &d, &e, &opts());
        assert!(
            matches!(res, Err(CapacityError::InvalidLimit { joint: 1, .. })),
            "{res:?}"
        );
        assert!(matches!(
            effort_margin_from_parts(&g, &e),
            Err(CapacityError::InvalidLimit { joint: 1, .. })
        ));
    }
    let zero = force_capacity(&robot, tip, &q, &Vector3::zeros(), &opts());
    assert!(matches!(
        zero,
        Err(CapacityError::DegenerateDirection { .. })
    ));
    let a = SVector::<f64, 6>::new(1.0, 2.0, 0.0, 0.0, 0.0, 0.5);
    let res: Result<Polygon<4>, _> = wrench_polytope_2d(&robot, tip, &q, &[a, a * -3.0], &opts());
    assert!(matches!(
        res,
        Err(CapacityError::DegenerateDirection { .. })
    ));
    let axes3 = [a, SVector::ith(0, 1.0), a + SVector::ith(0, 2.0)];
    let res: Result<Polytope<8>, _> = wrench_polytope_3d(&robot, tip, &q, &axes3, &opts());
    assert!(matches!(
        res,
        Err(CapacityError::DegenerateDirection { .. })
    ));
    let res: Result<Polygon<4>, _> =
        wrench_polytope_2d(&robot, tip, &q, &[a, SVector::zeros()], &opts());
    assert!(matches!(
        res,
        Err(CapacityError::DegenerateDirection { .. })
    ));
}

#[test]
fn too_small_vertex_capacity_is_an_error() {
    let robot = arm3::<E3>();
    let tip = Planar::<3, E3>::frame("tip").unwrap();
    let q = SVector::<f64, 3>::new(0.4, 0.9, -0.6);
    let axes = [
        SVector::<f64, 6>::ith(0, 1.0),
        SVector::<f64, 6>::ith(1, 1.0),
    ];
    let res: Result<Polygon<5>, _> = wrench_polytope_2d(&robot, tip, &q, &axes, &opts());
    assert_eq!(
        res,
        Err(CapacityError::VertexCapacity {
            capacity: 5,
            required: 6
        })
    );
    let axes3 = [axes[0], axes[1], SVector::<f64, 6>::ith(5, 1.0)];
    let res: Result<Polytope<7>, _> = wrench_polytope_3d(&robot, tip, &q, &axes3, &opts());
    assert_eq!(
        res,
        Err(CapacityError::VertexCapacity {
            capacity: 7,
            required: 8
        })
    );
}
