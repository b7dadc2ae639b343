//! Kinematics of a planar serial chain of revolute joints (rotations about world z), with exact
//! first and second derivatives.
//!
//! Joint `i` adds `qᵢ` to the absolute angle: `θᵢ = Σ_{j≤i} qⱼ`. A point at distance `d` along
//! link `k` is `p = Σ_{i<k} lᵢ (cos θᵢ, sin θᵢ) + d (cos θₖ, sin θₖ)`, so
//! `∂p/∂qⱼ = Σ_{i≥j} lenᵢ (−sin θᵢ, cos θᵢ)` and
//! `∂²p/∂qₐ∂q_b = Σ_{i≥max(a,b)} lenᵢ (−cos θᵢ, −sin θᵢ)`.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Position, Jacobian and Hessian of a point of the chain.
pub struct Point<const N: usize> {
    /// `(x, y)`.
    pub pos: [f64; 2],
    /// `jac[j] = ∂(x, y)/∂qⱼ`.
    pub jac: [[f64; 2]; N],
    /// `hess[a][b] = ∂²(x, y)/∂qₐ∂q_b`.
    pub hess: [[[f64; 2]; N]; N],
}

/// Absolute link angles.
pub fn angles<const N: usize>(q: &SVector<f64, N>) -> [f64; N] {
    let mut th = [0.0; N];
    let mut acc = 0.0;
    for i in 0..N {
        acc += q[i];
        th[i] = acc;
    }
    th
}

/// The point at distance `d` along link `link` of a chain with link lengths `lengths`.
pub fn point<const N: usize>(
    q: &SVector<f64, N>,
    lengths: &[f64; N],
    link: usize,
    d: f64,
) -> Point<N> {
    let th = angles(q);
    let mut p = Point {
        pos: [0.0; 2],
        jac: [[0.0; 2]; N],
        hess: [[[0.0; 2]; N]; N],
    };
    for i in 0..=link {
        let len = if i == link { d } else { lengths[i] };
        let (s, c) = th[i].sin_cos();
        p.pos[0] += len * c;
        p.pos[1] += len * s;
        for j in 0..=i {
            p.jac[j][0] -= len * s;
            p.jac[j][1] += len * c;
            for b in 0..=i {
                p.hess[j][b][0] -= len * c;
                p.hess[j][b][1] -= len * s;
            }
        }
    }
    p
}

/// Gravity along −y: `V = Σₖ mₖ g y_com,k` with the centre of mass of link `k` at mid-link.
pub fn gravity<const N: usize>(
    q: &SVector<f64, N>,
    lengths: &[f64; N],
    masses: &[f64; N],
    g: f64,
) -> (f64, SVector<f64, N>, SMatrix<f64, N, N>) {
    let mut v = 0.0;
    let mut t = SVector::<f64, N>::zeros();
    let mut h = SMatrix::<f64, N, N>::zeros();
    for k in 0..N {
        let p = point(q, lengths, k, 0.5 * lengths[k]);
        let w = masses[k] * g;
        v += w * p.pos[1];
        for a in 0..N {
            t[a] += w * p.jac[a][1];
            for b in 0..N {
                h[(a, b)] += w * p.hess[a][b][1];
            }
        }
    }
    (v, t, h)
}

/// Frame at distance `d` along link `link`: origin, rotation about z by `θ_link`, geometric
/// Jacobian (linear rows 0–1, angular row 5 = 1 for joints `j ≤ link`).
pub fn frame<const N: usize>(
    q: &SVector<f64, N>,
    lengths: &[f64; N],
    link: usize,
    d: f64,
) -> (Vector3<f64>, Matrix3<f64>, SMatrix<f64, 6, N>) {
    let p = point(q, lengths, link, d);
    let th = angles(q)[link];
    let (s, c) = th.sin_cos();
    let rot = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    let mut jac = SMatrix::<f64, 6, N>::zeros();
    for j in 0..N {
        jac[(0, j)] = p.jac[j][0];
        jac[(1, j)] = p.jac[j][1];
        if j <= link {
            jac[(5, j)] = 1.0;
        }
    }
    (Vector3::new(p.pos[0], p.pos[1], 0.0), rot, jac)
}
