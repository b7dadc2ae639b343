//! The hand-written test robots' derivatives agree with finite differences.

#[allow(dead_code)]
mod support;

use nalgebra::{SVector, Vector3};
use statics_runtime::Wrench;
use support::*;

#[test]
fn rail_pendulum_derivatives_match_finite_differences() {
    let r = RailPendulum {
        m: 1.3,
        l: 0.8,
        x0: 0.4,
    };
    for q in [-2.0, -0.3, 0.7, 1.9] {
        let e = fd::max_derivative_error(&r, &SVector::from([q]), &[], &SVector::from([2.5]));
        assert!(e < 1e-7, "error {e} at q = {q}");
    }
}

#[test]
fn arm_2r_derivatives_match_finite_differences() {
    let arm = Arm2R {
        planes: [
            Plane::wall(1.2),
            Plane {
                normal: [0.6, 0.8],
                offset: 0.3,
            },
        ],
    };
    let w = [Wrench::exerted_by_robot(
        Vector3::new(3.0, -20.0, 1.0),
        Vector3::new(0.2, -0.1, 1.5),
    )];
    for q in [[0.7, 0.5], [-1.2, 2.0], [2.5, -0.4]] {
        let e = fd::max_derivative_error(&arm, &SVector::from(q), &w, &SVector::from([50.0, -7.0]));
        assert!(e < 1e-6, "error {e} at q = {q:?}");
    }
}

#[test]
fn four_bar_derivatives_match_finite_differences() {
    let fb = FourBar::crank_rocker();
    let w = [Wrench::exerted_by_robot(
        Vector3::new(-4.0, 10.0, 0.0),
        Vector3::new(0.0, 0.0, 2.0),
    )];
    for q in [[0.4, 0.9, -1.7], [2.0, -1.0, 0.3]] {
        let e = fd::max_derivative_error(&fb, &SVector::from(q), &w, &SVector::from([3.0, -11.0]));
        assert!(e < 1e-6, "error {e} at q = {q:?}");
    }
}
