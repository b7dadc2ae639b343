//! Stability of equilibria of derived robots against hand results: an inverted pendulum with a
//! torsion spring (stable iff `k > m g l`), a bead on a circular wire (bottom stable, top
//! unstable), and the 2R arm with its tip on a frictionless horizontal rail. The solver's own
//! tests (`statics-runtime/tests/stability.rs`) check the method against finite differences
//! and a dense eigensolver on hand-written robots; these check it through generated code.

use constrained_statics::nalgebra::{SVector, Vector1, Vector2};
use constrained_statics::solve::{
    equilibrium, stability, EquilibriumOptions, StabilityOptions, Verdict,
};
use constrained_statics::ConstrainedStatics;

/// `V = m g l cos q + ½ k q²`: upright at `q = 0`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, 0.0, -g])]
#[statics(link(base), link(rod, mass = m, com = [0.0, 0.0, l]))]
#[statics(joint(q, revolute, parent = base, child = rod, axis = y))]
#[statics(spring(torsion, joint = q, stiffness = k, rest = 0.0))]
struct InvertedPendulum {
    m: f64,
    l: f64,
    g: f64,
    k: f64,
}

#[test]
fn inverted_pendulum_with_a_torsion_spring() {
    let (m, l, g) = (1.5, 0.4, 9.81);
    let mgl = m * g * l;
    let q = Vector1::new(0.0);
    for (k, verdict) in [
        (1.3 * mgl, Verdict::Stable),
        (0.7 * mgl, Verdict::Unstable),
        (mgl, Verdict::Critical),
    ] {
        let p = InvertedPendulum { m, l, g, k };
        let r = stability(&p, &q, &[], &SVector::zeros(), &StabilityOptions::default())
            .expect("stability");
        assert_eq!(r.verdict, verdict, "k = {k}");
        let mu = r.smallest_eigenvalue.expect("one tangent direction");
        assert!(
            (mu - (k - mgl)).abs() <= 1e-14 * mgl,
            "μ = {mu}, k − mgl = {}",
            k - mgl
        );
        // Solved from a nearby start with no torque, the upright pose is found when it is
        // stable, and the report says so.
        if verdict == Verdict::Stable {
            let e = equilibrium(
                &p,
                &Vector1::zeros(),
                &[],
                &Vector1::new(0.3),
                &SVector::zeros(),
                &EquilibriumOptions::default(),
            )
            .expect("equilibrium");
            assert!(e.q[0].abs() < 1e-10);
            assert_eq!(e.stability.expect("stability").verdict, Verdict::Stable);
        }
    }
}

/// A point mass on two prismatic joints `(x, y)` constrained to the circle `x² + y² = R²`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(slider), link(bead, mass = m))]
#[statics(joint(x, prismatic, parent = base, child = slider, axis = x))]
#[statics(joint(y, prismatic, parent = slider, child = bead, axis = y))]
#[statics(constraint(wire = x * x + y * y - r * r))]
struct Bead {
    m: f64,
    g: f64,
    r: f64,
}

#[test]
fn bead_on_a_wire_bottom_stable_top_unstable() {
    let bead = Bead {
        m: 0.3,
        g: 9.81,
        r: 0.5,
    };
    let (mg, r) = (bead.m * bead.g, bead.r);
    // Balance τ = 0 = (0, m g) + (2x, 2y) λ: λ = −m g / (2y). On the tangent (1, 0) the
    // Hessian of the Lagrangian is 2λ: m g / R at the bottom, −m g / R at the top.
    for (y, verdict, mu) in [
        (-r, Verdict::Stable, mg / r),
        (r, Verdict::Unstable, -mg / r),
    ] {
        let start = Vector2::new(0.05, y * 0.98);
        let e = equilibrium(
            &bead,
            &Vector2::zeros(),
            &[],
            &start,
            &Vector1::new(-mg / (2.0 * y) * 0.5),
            &EquilibriumOptions::default(),
        )
        .expect("equilibrium");
        assert!((e.q - Vector2::new(0.0, y)).amax() < 1e-10, "q = {}", e.q);
        assert!((e.lambda[0] + mg / (2.0 * y)).abs() < 1e-10);
        let s = e.stability.expect("stability");
        assert_eq!((s.verdict, s.tangent_dimension), (verdict, 1));
        let got = s.smallest_eigenvalue.expect("one tangent direction");
        assert!((got - mu).abs() < 1e-12, "μ = {got} vs {mu}");
        let mode = s.mode.expect("mode");
        assert!((mode[0].abs() - 1.0).abs() < 1e-12 && mode[1].abs() < 1e-12);
    }
}

/// The lesson's 2R arm (masses at mid-link) with its tip on the frictionless rail `y = h`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]), link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]))]
#[statics(constraint(rail = ee.y - h))]
struct RailArm {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    h: f64,
}

/// By hand: on the rail `l1 sin θ1 + l2 sin(θ1 + q2) = h`, so
/// `V = g [m1 l1/2 sin θ1 + m2 (l1 sin θ1 + l2/2 sin(θ1 + q2))] = C sin θ1 + m2 g h / 2` with
/// `C = g l1 (m1 + m2) / 2`: the potential along the rail depends on the shoulder angle alone.
/// Its equilibria under gravity alone are `θ1 = ±π/2` (each with two elbow branches where the
/// tip reaches the rail, `|h ∓ l1| ≤ l2`): `θ1 = −π/2` a minimum, `θ1 = +π/2` a maximum. There
/// `J_φ = [l2 cos θ12, l2 cos θ12]` (as `cos θ1 = 0`), the tangent is `(1, −1)/√2`, and the
/// reduced Hessian is `(dθ1/ds)² d²V/dθ1² = ½ · (∓C sin θ1)`: `μ = +C/2` at the bottom and
/// `−C/2` at the top.
#[test]
fn arm_on_a_rail_stable_below_unstable_above() {
    let arm = RailArm {
        l1: 0.6,
        l2: 1.0,
        m1: 2.0,
        m2: 1.5,
        g: 9.81,
        h: 0.2,
    };
    let c = arm.g * arm.l1 * (arm.m1 + arm.m2) / 2.0;
    let half_pi = std::f64::consts::FRAC_PI_2;
    for (theta1, verdict, mu) in [
        (-half_pi, Verdict::Stable, c / 2.0),
        (half_pi, Verdict::Unstable, -c / 2.0),
    ] {
        // Both elbow branches: sin(θ1 + q2) = (h − l1 sin θ1) / l2.
        let s12 = (arm.h - arm.l1 * theta1.sin()) / arm.l2;
        for branch in [s12.asin(), std::f64::consts::PI - s12.asin()] {
            let q2 = branch - theta1;
            let start = Vector2::new(theta1 + 0.05, q2 - 0.05);
            let e = equilibrium(
                &arm,
                &Vector2::zeros(),
                &[],
                &start,
                &Vector1::zeros(),
                &EquilibriumOptions::default(),
            )
            .expect("equilibrium");
            let wrapped = (e.q[0] - theta1 + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(wrapped.abs() < 1e-9, "θ1 = {} (want {theta1})", e.q[0]);
            let s = e.stability.expect("stability");
            assert_eq!(s.verdict, verdict);
            let got = s.smallest_eigenvalue.expect("one tangent direction");
            assert!((got - mu).abs() < 1e-10 * c, "μ = {got} vs {mu}");
        }
    }
}
