//! Central finite-difference checks of a robot's hand-written derivatives.

use nalgebra::{SMatrix, SVector};
use statics_runtime::{ConstrainedStatics, Wrench};

/// Largest deviation between each derivative and its central finite difference (step `h`).
pub fn max_derivative_error<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    lambda: &SVector<f64, K>,
) -> f64
where
    R: ConstrainedStatics<N, K, W>,
{
    let h = 1e-6;
    let mut worst = 0.0_f64;
    let g = robot.gravity_torque(q);
    let gs = robot.gravity_stiffness(q);
    let jp = robot.constraint_jacobian(q);
    let cc = robot.constraint_curvature(q, lambda);
    let wt = robot.wrench_torque(q, wrenches);
    let ws = robot.wrench_stiffness(q, wrenches);
    // Jᵀw assembled from the frame Jacobians must equal wrench_torque.
    let mut jtw = SVector::<f64, N>::zeros();
    for (i, name) in R::WRENCH_FRAMES.iter().enumerate() {
        let f = R::frame(name).expect("wrench frame exists");
        jtw += robot.frame_wrench_torque(f, q, &wrenches[i]);
    }
    worst = worst.max((jtw - wt).amax());
    let at = robot.actuator_torque(q, wrenches, lambda);
    worst = worst.max((at - (g + wt + jp.transpose() * lambda)).amax());
    for j in 0..N {
        let mut qp = *q;
        let mut qm = *q;
        qp[j] += h;
        qm[j] -= h;
        let dv = (robot.potential(&qp) - robot.potential(&qm)) / (2.0 * h);
        worst = worst.max((dv - g[j]).abs());
        let dg: SVector<f64, N> =
            (robot.gravity_torque(&qp) - robot.gravity_torque(&qm)) / (2.0 * h);
        worst = worst.max((dg - gs.column(j)).amax());
        let dphi: SVector<f64, K> = (robot.constraints(&qp) - robot.constraints(&qm)) / (2.0 * h);
        worst = worst.max((dphi - jp.column(j)).amax());
        let djl: SVector<f64, N> = (robot.constraint_jacobian(&qp).transpose() * lambda
            - robot.constraint_jacobian(&qm).transpose() * lambda)
            / (2.0 * h);
        worst = worst.max((djl - cc.column(j)).amax());
        let dw: SVector<f64, N> =
            (robot.wrench_torque(&qp, wrenches) - robot.wrench_torque(&qm, wrenches)) / (2.0 * h);
        worst = worst.max((dw - ws.column(j)).amax());
        for &name in R::FRAME_NAMES {
            let f = R::frame(name).expect("frame exists");
            let jf: SMatrix<f64, 6, N> = robot.frame_jacobian(f, q);
            let dp = (robot.frame_position(f, &qp) - robot.frame_position(f, &qm)) / (2.0 * h);
            for r in 0..3 {
                worst = worst.max((dp[r] - jf[(r, j)]).abs());
            }
            // Angular velocity from dR/dq Rᵀ (a skew matrix).
            let dr = (robot.frame_rotation(f, &qp) - robot.frame_rotation(f, &qm)) / (2.0 * h);
            let w = dr * robot.frame_rotation(f, q).transpose();
            let omega = [w[(2, 1)], w[(0, 2)], w[(1, 0)]];
            for r in 0..3 {
                worst = worst.max((omega[r] - jf[(3 + r, j)]).abs());
            }
        }
    }
    worst
}
