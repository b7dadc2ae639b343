//! The seed's planar 2R arm pressing on a wall, three ways: the derive, the closed form a
//! careful engineer types by hand, and the seed's numeric approach ported to Rust.

use constrained_statics::nalgebra::{Vector1, Vector2, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};
use statics_reference::SplitMix64;

/// The lesson's arm (as in `tests/seed.rs`): links `l1`, `l2` with masses `m1`, `m2` at
/// mid-link, gravity `g` along −y, tip `ee` with one wrench site, held on the wall `x = x0`.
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
#[statics(constraint(wall = ee.x - x0))]
pub struct Planar2R {
    /// Upper-arm length, m.
    pub l1: f64,
    /// Forearm length, m.
    pub l2: f64,
    /// Upper-arm mass, kg.
    pub m1: f64,
    /// Forearm mass, kg.
    pub m2: f64,
    /// Gravitational acceleration, m/s².
    pub g: f64,
    /// Wall position, m.
    pub x0: f64,
}

/// The seed's numbers.
pub const SEED_ARM: Planar2R = Planar2R {
    l1: 1.0,
    l2: 0.7,
    m1: 2.0,
    m2: 1.0,
    g: 9.81,
    x0: 1.0,
};

/// One benchmark input: a configuration, the wrench the tip exerts, the wall multiplier.
#[derive(Clone, Copy, Debug)]
pub struct PlanarInput {
    /// Joint angles.
    pub q: Vector2<f64>,
    /// The wrench exerted by the robot at `ee` (all six components random).
    pub wrenches: [Wrench; 1],
    /// The wall's multiplier.
    pub lambda: Vector1<f64>,
}

/// `count` random inputs (angles in `[−π, π)`, forces up to 50 N, moments up to 10 N·m).
pub fn planar_inputs(count: usize, seed: u64) -> Vec<PlanarInput> {
    let mut rng = SplitMix64::new(seed);
    let pi = std::f64::consts::PI;
    (0..count)
        .map(|_| {
            let q = Vector2::new(rng.uniform(-pi, pi), rng.uniform(-pi, pi));
            let mut v = || rng.uniform(-50.0, 50.0);
            let force = Vector3::new(v(), v(), v());
            let moment = Vector3::new(v(), v(), v()) / 5.0;
            PlanarInput {
                q,
                wrenches: [Wrench::exerted_by_robot(force, moment)],
                lambda: Vector1::new(rng.uniform(-80.0, 80.0)),
            }
        })
        .collect()
}

/// The closed form a careful engineer writes for `τ_a = g + J_eeᵀ w + J_φᵀ λ`: analytic
/// gravity, one `sin_cos` per angle, the Jacobian rows that a planar arm has (x, y and the
/// rotation about z; the other three rows of `J_ee` are zero, so `f_z`, `m_x`, `m_y` do not
/// enter).
#[inline]
pub fn hand_written(a: &Planar2R, q: &Vector2<f64>, w: &Wrench, lambda: f64) -> Vector2<f64> {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    // Gravity: V = g (m1 l1/2 sin q1 + m2 (l1 sin q1 + l2/2 sin q12)).
    let g12 = a.m2 * a.l2 * 0.5 * a.g * c12;
    let g1 = (a.m1 * 0.5 + a.m2) * a.l1 * a.g * c1 + g12;
    // Tip Jacobian: x = l1 c1 + l2 c12, y = l1 s1 + l2 s12.
    let (dx2, dy2) = (-a.l2 * s12, a.l2 * c12);
    let (dx1, dy1) = (dx2 - a.l1 * s1, dy2 + a.l1 * c1);
    let (fx, fy, mz) = (w.force.x, w.force.y, w.moment.z);
    // J_φ = ∂x/∂q (the wall row).
    let fx_total = fx + lambda;
    Vector2::new(
        g1 + dx1 * fx_total + dy1 * fy + mz,
        g12 + dx2 * fx_total + dy2 * fy + mz,
    )
}

/// The seed's numeric approach (the lesson's Python) ported to Rust: the potential `V(q)`, its
/// gradient by central differences with `ε = 1e-6`, and the explicit Jacobians `J_xy` of the
/// tip and `J_φ` of the wall, each a function of its own, as written in the lesson.
pub mod seed_numeric {
    use super::Planar2R;
    use constrained_statics::nalgebra::{Matrix1x2, Matrix2, Vector2};
    use constrained_statics::Wrench;

    /// The step of the central differences.
    pub const EPS: f64 = 1e-6;

    /// `V(q) = g (m1 y1 + m2 y2)` with the centres of mass at mid-link.
    #[inline]
    pub fn potential(a: &Planar2R, q: &Vector2<f64>) -> f64 {
        let y1 = a.l1 / 2.0 * q[0].sin();
        let y2 = a.l1 * q[0].sin() + a.l2 / 2.0 * (q[0] + q[1]).sin();
        a.g * (a.m1 * y1 + a.m2 * y2)
    }

    /// `g(q) ≈ ∂V/∂q` by central differences.
    #[inline]
    pub fn gravity(a: &Planar2R, q: &Vector2<f64>) -> Vector2<f64> {
        let mut g = Vector2::zeros();
        for i in 0..2 {
            let mut e = Vector2::zeros();
            e[i] = EPS;
            g[i] = (potential(a, &(q + e)) - potential(a, &(q - e))) / (2.0 * EPS);
        }
        g
    }

    /// `J_xy` of the tip.
    #[inline]
    pub fn jacobian_xy(a: &Planar2R, q: &Vector2<f64>) -> Matrix2<f64> {
        let (s1, c1) = (q[0].sin(), q[0].cos());
        let (s12, c12) = ((q[0] + q[1]).sin(), (q[0] + q[1]).cos());
        Matrix2::new(
            -a.l1 * s1 - a.l2 * s12,
            -a.l2 * s12,
            a.l1 * c1 + a.l2 * c12,
            a.l2 * c12,
        )
    }

    /// `J_φ` of the wall `φ = x − x0`.
    #[inline]
    pub fn jacobian_phi(a: &Planar2R, q: &Vector2<f64>) -> Matrix1x2<f64> {
        let (s1, s12) = (q[0].sin(), (q[0] + q[1]).sin());
        Matrix1x2::new(-a.l1 * s1 - a.l2 * s12, -a.l2 * s12)
    }

    /// `τ_a = g + J_xyᵀ f_xy + m_z (1, 1) + J_φᵀ λ`.
    #[inline]
    pub fn actuator_torque(
        a: &Planar2R,
        q: &Vector2<f64>,
        w: &Wrench,
        lambda: f64,
    ) -> Vector2<f64> {
        let f = Vector2::new(w.force.x, w.force.y);
        gravity(a, q)
            + jacobian_xy(a, q).transpose() * f
            + Vector2::repeat(w.moment.z)
            + jacobian_phi(a, q).transpose() * lambda
    }
}

/// Largest difference of the three implementations over `inputs` (generated vs hand-written,
/// generated vs finite differences).
pub fn agreement(inputs: &[PlanarInput]) -> (f64, f64) {
    let mut worst = (0.0_f64, 0.0_f64);
    for x in inputs {
        let generated = SEED_ARM.actuator_torque(&x.q, &x.wrenches, &x.lambda);
        let hand = hand_written(&SEED_ARM, &x.q, &x.wrenches[0], x.lambda[0]);
        let fd = seed_numeric::actuator_torque(&SEED_ARM, &x.q, &x.wrenches[0], x.lambda[0]);
        worst.0 = worst.0.max((generated - hand).amax());
        worst.1 = worst.1.max((generated - fd).amax());
    }
    worst
}
