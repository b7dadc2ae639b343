//! The constraints of a slice of the wrench polytope, shared by the 2-D and 3-D slices.

use super::common::{
    abs, check_axes, check_input, holds_unloaded, infeasible, scaled_effort, sqrt, torque_map,
    CapacityOptions, Limit, Side,
};
use super::CapacityError;
use nalgebra::{SMatrix, SVector};

/// The strips `|τ₀ᵢ + nᵢ · s| ≤ eᵢ` of a `D`-dimensional slice `w = Σₖ sₖ aₖ`, with
/// `nᵢₖ = (Jᵀ aₖ)ᵢ`.
pub(crate) struct Slice<const N: usize, const D: usize> {
    /// `nᵢ` of every joint (entries at rounding level set to zero).
    pub normals: [[f64; D]; N],
    /// `τ₀`.
    pub base: SVector<f64, N>,
    /// The scaled effort limits.
    pub effort: SVector<f64, N>,
    /// The limited joints with `nᵢ ≠ 0`, first `count` entries.
    pub joints: [usize; N],
    /// How many.
    pub count: usize,
    /// Whether `s = 0` is feasible.
    pub holds_unloaded: bool,
    /// `options.feasibility_tolerance`.
    pub slack: f64,
    /// `options.sensitivity_tolerance`.
    pub parallel: f64,
}

impl<const N: usize, const D: usize> Slice<N, D> {
    /// Checks the arguments and builds the strips.
    ///
    /// A limited joint that feels nothing in the slice (`nᵢ = 0`) only has to hold `τ₀ᵢ`:
    /// when it cannot, the slice is empty ([`CapacityError::Infeasible`]).
    pub fn new(
        base: &SVector<f64, N>,
        jacobian: &SMatrix<f64, 6, N>,
        axes: &[SVector<f64, 6>; D],
        effort: &SVector<f64, N>,
        options: &CapacityOptions,
    ) -> Result<Self, CapacityError> {
        options.validate()?;
        check_input(base, "base torque")?;
        check_input(jacobian, "jacobian")?;
        check_axes(axes)?;
        let effort = scaled_effort(effort, options.effort_scale)?;
        let mut normals = [[0.0; D]; N];
        for (k, a) in axes.iter().enumerate() {
            let t = torque_map(jacobian, a, options.sensitivity_tolerance);
            for i in 0..N {
                normals[i][k] = t[i];
            }
        }
        let mut joints = [0usize; N];
        let mut count = 0;
        for i in 0..N {
            if effort[i] == f64::INFINITY {
                continue;
            }
            if normals[i].iter().all(|x| *x == 0.0) {
                if abs(base[i]) > effort[i] {
                    return Err(infeasible(base, &effort, i));
                }
                continue;
            }
            joints[count] = i;
            count += 1;
        }
        Ok(Slice {
            normals,
            base: *base,
            holds_unloaded: holds_unloaded(base, &effort),
            effort,
            joints,
            count,
            slack: options.feasibility_tolerance,
            parallel: options.sensitivity_tolerance,
        })
    }

    /// `‖nᵢ‖`.
    pub fn norm(&self, i: usize) -> f64 {
        sqrt(self.normals[i].iter().map(|x| x * x).sum())
    }

    /// `nᵢ · s`.
    pub fn dot(&self, i: usize, s: &[f64; D]) -> f64 {
        self.normals[i].iter().zip(s).map(|(a, b)| a * b).sum()
    }

    /// The right-hand side `b` of `nᵢ · s = b` on a side of joint `i`'s limit: `σ eᵢ − τ₀ᵢ`.
    pub fn level(&self, limit: Limit) -> f64 {
        limit.side.sign() * self.effort[limit.joint] - self.base[limit.joint]
    }

    /// The slack of joint `i` at `s`: `slack · (eᵢ + |τ₀ᵢ| + ‖nᵢ‖ ‖s‖)`.
    pub fn tolerance(&self, i: usize, s: &[f64; D]) -> f64 {
        let ns = sqrt(s.iter().map(|x| x * x).sum());
        self.slack * (self.effort[i] + abs(self.base[i]) + self.norm(i) * ns)
    }

    /// How far `s` violates side `limit` (`σ (τ₀ᵢ + nᵢ · s) − eᵢ`; `≤ 0` inside).
    pub fn excess(&self, limit: Limit, s: &[f64; D]) -> f64 {
        let i = limit.joint;
        limit.side.sign() * (self.base[i] + self.dot(i, s)) - self.effort[i]
    }

    /// Whether `s` satisfies every limit of the slice within the slack.
    pub fn feasible(&self, s: &[f64; D]) -> bool {
        self.joints[..self.count].iter().all(|&i| {
            let tol = self.tolerance(i, s);
            [Side::Upper, Side::Lower]
                .into_iter()
                .all(|side| self.excess(Limit { joint: i, side }, s) <= tol)
        })
    }
}

impl<const N: usize, const D: usize> Slice<N, D> {
    /// Whether the slice is empty when every normal is parallel to the unit vector `u` (rank
    /// 1): the strips then constrain `x = u · s` only, to intervals whose intersection is
    /// checked in closed form.
    pub fn empty_along(&self, u: &[f64; D]) -> bool {
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for &i in &self.joints[..self.count] {
            let c = self.dot(i, u);
            if c == 0.0 {
                continue;
            }
            let a = self.level(Limit {
                joint: i,
                side: Side::Lower,
            }) / c;
            let b = self.level(Limit {
                joint: i,
                side: Side::Upper,
            }) / c;
            lo = lo.max(a.min(b));
            hi = hi.min(a.max(b));
        }
        if lo <= hi {
            return false;
        }
        let mid = 0.5 * (lo + hi);
        !self.feasible(&u.map(|x| x * mid))
    }

    /// Whether the slice is empty when every normal lies in the plane of the orthonormal `u`,
    /// `w` (rank 2): the strips then constrain `(u · s, w · s)` only, a bounded polygon, which
    /// is non-empty iff one of its candidate vertices (two strips' lines meeting) is feasible.
    pub fn empty_in_plane(&self, u: &[f64; D], w: &[f64; D]) -> bool {
        let joints = &self.joints[..self.count];
        let p = |i: usize| (self.dot(i, u), self.dot(i, w));
        for (a, &i) in joints.iter().enumerate() {
            for &j in &joints[a + 1..] {
                let ((xi, yi), (xj, yj)) = (p(i), p(j));
                let det = xi * yj - yi * xj;
                let scale = sqrt((xi * xi + yi * yi) * (xj * xj + yj * yj));
                if abs(det) <= self.parallel * scale {
                    continue;
                }
                for si in [Side::Upper, Side::Lower] {
                    for sj in [Side::Upper, Side::Lower] {
                        let bi = self.level(Limit { joint: i, side: si });
                        let bj = self.level(Limit { joint: j, side: sj });
                        let (x, y) = ((bi * yj - bj * yi) / det, (bj * xi - bi * xj) / det);
                        let mut s = [0.0; D];
                        for k in 0..D {
                            s[k] = x * u[k] + y * w[k];
                        }
                        if self.feasible(&s) {
                            return false;
                        }
                    }
                }
            }
        }
        true
    }
}
