//! The base parameters of a robot's gravity regressor, at run time.
//!
//! A derived robot's weight torque is linear in the inertial parameters `π` of its links,
//! `(m, m·cx, m·cy, m·cz)` per link in the link's own frame: `g_weight(q) = Y(q) π`
//! (`gravity_regressor`). Some columns of `Y` never change `g` (a link that does not move) or
//! are combinations of others (a link's mass acts like first moments of its parent), so only
//! combinations of `π` can be identified. The derive finds at compile time which columns are
//! independent (`BASE_PARAMETERS`, with the base regressor `Y_b = Y[:, I]`); the combinations
//! themselves may depend on the robot's lengths, so [`base_parameter_map`] computes the map
//! `M` with `Y(q) π = Y_b(q) (M π)` for the robot at hand, from the regressor at fixed sample
//! configurations (`M[:, I]` is the identity, `M[:, d] = k_d` with `Y[:, d] = Y_b k_d`).
//!
//! The least-squares solve for `K` is streamed through Givens rotations into a `B × B`
//! triangle (no stacked matrix is stored: the storage is `B(B + P)` numbers), because the
//! normal equations would square the condition number of `Y_b`.

use nalgebra::{SMatrix, SVector};

/// The map `M` (`B × P`) from the inertial parameters to the base parameters, `π_b = M π`,
/// from the regressor `Y(q_s)` at `samples` configurations (`regressor(s)` for `s` in
/// `0..samples`) and the base columns `base`. Generated robots call it from their
/// `base_parameter_map()` with the configurations the derive sampled; the entries are exact to
/// rounding when `Y(q_s)[:, base]` stacked has full column rank, which the derive checked at
/// those configurations for generic parameter values. A column of zeros in the stack (a base
/// column that vanishes at these particular lengths) gives a zero row of `M`.
pub fn base_parameter_map<const N: usize, const P: usize, const B: usize>(
    samples: usize,
    base: &[usize; B],
    regressor: impl Fn(usize) -> SMatrix<f64, N, P>,
) -> SMatrix<f64, B, P> {
    // R (upper triangular) and Z = Qᵀ C, C the whole stacked regressor.
    let mut r = SMatrix::<f64, B, B>::zeros();
    let mut z = SMatrix::<f64, B, P>::zeros();
    for s in 0..samples {
        let y = regressor(s);
        for row in 0..N {
            let mut a = SVector::<f64, B>::from_fn(|i, _| y[(row, base[i])]);
            let mut c = y.row(row).transpose();
            for j in 0..B {
                if a[j] == 0.0 {
                    continue;
                }
                let (x, w) = (r[(j, j)], a[j]);
                let h = crate::lsq::hypot(x, w);
                let (cs, sn) = (x / h, w / h);
                for k in j..B {
                    let (u, v) = (r[(j, k)], a[k]);
                    r[(j, k)] = cs * u + sn * v;
                    a[k] = cs * v - sn * u;
                }
                for k in 0..P {
                    let (u, v) = (z[(j, k)], c[k]);
                    z[(j, k)] = cs * u + sn * v;
                    c[k] = cs * v - sn * u;
                }
            }
        }
    }
    // Back substitution R K = Z, column by column; a zero pivot leaves its row zero.
    let scale = r.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let mut k = SMatrix::<f64, B, P>::zeros();
    for col in 0..P {
        for i in (0..B).rev() {
            let mut acc = z[(i, col)];
            for j in i + 1..B {
                acc -= r[(i, j)] * k[(j, col)];
            }
            let pivot = r[(i, i)];
            k[(i, col)] = if pivot.abs() > 1e-13 * scale {
                acc / pivot
            } else {
                0.0
            };
        }
    }
    for (i, &c) in base.iter().enumerate() {
        for b in 0..B {
            k[(b, c)] = if b == i { 1.0 } else { 0.0 };
        }
    }
    k
}
