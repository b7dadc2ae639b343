//! A grasp: fingertip point contacts on a held object, its grasp matrix and squeezing forces.

use super::point::PointContact;
use crate::solve::{svd, SolveError};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Fingertips (point contacts with friction on the object's surface, outward normals of the
/// object) holding an object, with the object's reference point `o`.
///
/// The fingertip forces `fᵢ` are those the hand exerts on the object (the [module
/// convention](super)), stacked `f = [f₁; …; f_k]`. The **grasp matrix** `G` (6 × 3k) maps them
/// to the total wrench on the object about `o`, `G f = Σᵢ [fᵢ; (pᵢ − o) × fᵢ]`; the object is
/// held when `G f + w_ext = 0` for the external wrench `w_ext` on it (its weight, a tool load)
/// with each `fᵢ` in its cone. The **internal forces** are `ker G`: squeezes that change no
/// wrench on the object (one for two fingers, `3k − 6` for `k ≥ 3` fingers not on a line).
///
/// To find holding forces, hand the fingertips and [`Grasp::load`] to
/// [`distribute`](super::distribute) (or `socp::distribute`).
///
/// ```
/// use statics_runtime::contact::{Grasp, PointContact};
/// use nalgebra::Vector3;
/// // Two fingers pinching a box across x.
/// let a = PointContact::new(Vector3::new(-0.05, 0.0, 0.0), -Vector3::x(), 0.5).unwrap();
/// let b = PointContact::new(Vector3::new(0.05, 0.0, 0.0), Vector3::x(), 0.5).unwrap();
/// let fingers = [a, b];
/// let grasp = Grasp::new(&fingers, Vector3::zeros()).unwrap();
/// let (basis, count) = grasp.internal_forces::<6>().unwrap();
/// assert_eq!(count, 1);
/// let squeeze = basis.column(0);
/// // The squeeze pushes the two fingers toward each other along x.
/// assert!((squeeze[0].abs() - 0.5f64.sqrt()).abs() < 1e-12 && squeeze[0] * squeeze[3] < 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grasp<'a> {
    fingers: &'a [PointContact],
    origin: Vector3<f64>,
}

impl<'a> Grasp<'a> {
    /// The fingertips and the object's reference point `origin` (m, world).
    ///
    /// # Errors
    /// [`SolveError::NonFiniteInput`] for a non-finite origin, [`SolveError::InvalidOption`]
    /// without fingers.
    pub fn new(fingers: &'a [PointContact], origin: Vector3<f64>) -> Result<Self, SolveError> {
        if !origin.iter().all(|x| x.is_finite()) {
            return Err(SolveError::NonFiniteInput {
                what: "grasp origin",
            });
        }
        if fingers.is_empty() {
            return Err(SolveError::InvalidOption {
                what: "a grasp needs a finger",
            });
        }
        Ok(Grasp { fingers, origin })
    }

    /// The fingertips.
    pub fn fingers(&self) -> &'a [PointContact] {
        self.fingers
    }

    /// Block `i` of `G` (6 × 3): `[I; [pᵢ − o]×]`.
    pub fn block(&self, i: usize) -> SMatrix<f64, 6, 3> {
        let r = self.fingers[i].position() - self.origin;
        let mut g = SMatrix::<f64, 6, 3>::zeros();
        g.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        g.fixed_view_mut::<3, 3>(3, 0).copy_from(&r.cross_matrix());
        g
    }

    /// The grasp matrix `G` (6 × M) for `M = 3k` columns.
    ///
    /// # Errors
    /// [`SolveError::WrongLength`] when `M ≠ 3k`.
    pub fn matrix<const M: usize>(&self) -> Result<SMatrix<f64, 6, M>, SolveError> {
        if M != 3 * self.fingers.len() {
            return Err(SolveError::WrongLength {
                what: "grasp matrix columns (3 per finger)",
                expected: 3 * self.fingers.len(),
                found: M,
            });
        }
        let mut g = SMatrix::<f64, 6, M>::zeros();
        for i in 0..self.fingers.len() {
            g.fixed_view_mut::<6, 3>(0, 3 * i).copy_from(&self.block(i));
        }
        Ok(g)
    }

    /// `G f`: the total wrench of the fingertip forces on the object about `o`.
    pub fn wrench_on_object(&self, forces: &[Vector3<f64>]) -> SVector<f64, 6> {
        let mut w = SVector::<f64, 6>::zeros();
        for (i, f) in forces.iter().enumerate().take(self.fingers.len()) {
            w += self.block(i) * f;
        }
        w
    }

    /// An orthonormal basis of the internal forces `ker G` (its first `count` columns, each a
    /// stacked `3k` force vector) from the SVD of `G`, with `M = 3k`.
    ///
    /// # Errors
    /// [`SolveError::WrongLength`] when `M ≠ 3k`; SVD failures.
    pub fn internal_forces<const M: usize>(
        &self,
    ) -> Result<(SMatrix<f64, M, M>, usize), SolveError> {
        let g = self.matrix::<M>()?;
        let s = svd(&g)?;
        let rank = s.rank(s.default_tolerance());
        let count = M - rank;
        let mut basis = SMatrix::<f64, M, M>::zeros();
        for c in 0..count {
            basis.set_column(c, &s.v.column(rank + c));
        }
        Ok((basis, count))
    }

    /// The load the fingertips must exert, about the world origin, for an external wrench
    /// `w_ext = [f; m]` on the object about `o` (its weight: `[m g⃗; 0]` about the centre of
    /// mass): `Σ fᵢ = −f_ext`, moments alike. Feed it to [`distribute`](super::distribute).
    ///
    /// # Errors
    /// [`SolveError::NonFiniteInput`] for a non-finite wrench.
    pub fn load(&self, external: SVector<f64, 6>) -> Result<super::Load, SolveError> {
        let f = Vector3::new(external[0], external[1], external[2]);
        let m = Vector3::new(external[3], external[4], external[5]) + self.origin.cross(&f);
        super::Load::about_origin(-SVector::<f64, 6>::new(f.x, f.y, f.z, m.x, m.y, m.z))
    }
}
