//! Three-dimensional slices of the wrench polytope: vertices by enumeration of plane triples.

use super::common::{abs, combine, effort_limits, infeasible, CapacityOptions, Limit, Side};
use super::line::holding;
use super::slice::Slice;
use super::CapacityError;
use crate::{ConstrainedStatics, FrameId};
use nalgebra::{SMatrix, SVector, Vector3};

/// A 3-D slice `{s ∈ R³ : |τ₀ + Jᵀ (s₁ a₁ + s₂ a₂ + s₃ a₃)| ≤ e}` of the wrench polytope, as
/// its vertices (at most `M`), from [`wrench_polytope_3d`] (see the
/// [module docs](super#slices-of-the-wrench-polytope)).
///
/// The vertices come in the order of enumeration (no facet structure is built); each carries
/// the three limits whose planes define it (more may be active at a degenerate vertex). The
/// slice is their convex hull.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polytope<const M: usize> {
    vertices: [Vector3<f64>; M],
    limits: [[Limit; 3]; M],
    len: usize,
    axes: [SVector<f64, 6>; 3],
    holds_unloaded: bool,
}

impl<const M: usize> Polytope<M> {
    /// The number of vertices.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no vertex (never, for a polytope returned by this module).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The vertices `(s₁, s₂, s₃)`.
    pub fn vertices(&self) -> &[Vector3<f64>] {
        &self.vertices[..self.len]
    }

    /// For each vertex, the three limits whose planes meet there.
    pub fn defining_limits(&self) -> &[[Limit; 3]] {
        &self.limits[..self.len]
    }

    /// The axes `a₁, a₂, a₃` of the slice.
    pub fn axes(&self) -> &[SVector<f64, 6>; 3] {
        &self.axes
    }

    /// Whether the slice contains the zero wrench (the robot holds its own weight).
    pub fn holds_unloaded(&self) -> bool {
        self.holds_unloaded
    }

    /// The wrench `s₁ a₁ + s₂ a₂ + s₃ a₃` exerted by the robot at a point of the slice.
    pub fn wrench(&self, s: &Vector3<f64>) -> SVector<f64, 6> {
        SVector::from(combine(&self.axes, &[s.x, s.y, s.z]))
    }

    /// `max_k u · vₖ`, the support function of the slice in direction `u` (the largest load
    /// along `u`, in the coordinates `s`).
    pub fn support(&self, u: &Vector3<f64>) -> f64 {
        self.vertices()
            .iter()
            .fold(f64::NEG_INFINITY, |m, v| m.max(u.dot(v)))
    }
}

/// The 3-D slice from its parts: the layer that [`wrench_polytope_3d`] calls. Arguments as
/// [`wrench_polytope_2d_from_parts`](super::wrench_polytope_2d_from_parts), with three axes.
///
/// `M` must be at least `4 L − 4`, `L ≥ 3` the number of limited joints that feel the slice
/// (`M = 4N` always suffices): a 3-polytope with `F` facets has at most `2F − 4` vertices, and
/// here `F ≤ 2L`. The enumeration solves `8 · C(L, 3)` systems of three planes (by Cramer's
/// rule) and checks each solution against the `2L` limits: `O(L⁴)` work, a few thousand
/// operations for `L ≤ 8`.
///
/// # Errors
/// [`CapacityError::Unbounded`] when the normals of the limited joints do not span R³;
/// [`CapacityError::Infeasible`] when the slice is empty; [`CapacityError::VertexCapacity`] when
/// `M < 4 L − 4`; as the 2-D slice otherwise.
pub fn wrench_polytope_3d_from_parts<const N: usize, const M: usize>(
    base: &SVector<f64, N>,
    jacobian: &SMatrix<f64, 6, N>,
    axes: &[SVector<f64, 6>; 3],
    effort: &SVector<f64, N>,
    options: &CapacityOptions,
) -> Result<Polytope<M>, CapacityError> {
    let slice = Slice::<N, 3>::new(base, jacobian, axes, effort, options)?;
    let joints = &slice.joints[..slice.count];
    let n = |i: usize| Vector3::from(slice.normals[i]);
    // Bounded iff some triple of normals is independent.
    let independent = |i: usize, j: usize, k: usize| {
        let det = n(i).dot(&n(j).cross(&n(k)));
        let scale = slice.norm(i) * slice.norm(j) * slice.norm(k);
        (abs(det) > slice.parallel * scale).then_some(det)
    };
    let mut spans = false;
    'outer: for (a, &i) in joints.iter().enumerate() {
        for (b, &j) in joints.iter().enumerate().skip(a + 1) {
            for &k in &joints[b + 1..] {
                if independent(i, j, k).is_some() {
                    spans = true;
                    break 'outer;
                }
            }
        }
    }
    if !spans {
        return Err(unbounded(&slice, axes));
    }
    let required = 4 * slice.count - 4;
    if M < required {
        return Err(CapacityError::VertexCapacity {
            capacity: M,
            required,
        });
    }
    let mut out = Polytope {
        vertices: [Vector3::zeros(); M],
        limits: [[Limit {
            joint: 0,
            side: Side::Upper,
        }; 3]; M],
        len: 0,
        axes: *axes,
        holds_unloaded: slice.holds_unloaded,
    };
    const SIDES: [Side; 2] = [Side::Upper, Side::Lower];
    let mut size = 0.0_f64;
    for (a, &i) in joints.iter().enumerate() {
        for (b, &j) in joints.iter().enumerate().skip(a + 1) {
            for &k in &joints[b + 1..] {
                let Some(det) = independent(i, j, k) else {
                    continue;
                };
                let (jk, ki, ij) = (n(j).cross(&n(k)), n(k).cross(&n(i)), n(i).cross(&n(j)));
                for si in SIDES {
                    for sj in SIDES {
                        for sk in SIDES {
                            let l = [
                                Limit { joint: i, side: si },
                                Limit { joint: j, side: sj },
                                Limit { joint: k, side: sk },
                            ];
                            // Cramer: nᵢ · s = bᵢ, nⱼ · s = bⱼ, nₖ · s = bₖ.
                            let s = (jk * slice.level(l[0])
                                + ki * slice.level(l[1])
                                + ij * slice.level(l[2]))
                                / det;
                            let sa = [s.x, s.y, s.z];
                            if !s.iter().all(|x| x.is_finite()) || !slice.feasible(&sa) {
                                continue;
                            }
                            size = size.max(s.amax());
                            let merge = slice.slack * size;
                            let seen = out.vertices[..out.len]
                                .iter()
                                .any(|v| (v - s).amax() <= merge);
                            if seen {
                                continue;
                            }
                            if out.len == M {
                                return Err(CapacityError::VertexCapacity {
                                    capacity: M,
                                    required: M + 1,
                                });
                            }
                            out.vertices[out.len] = s;
                            out.limits[out.len] = l;
                            out.len += 1;
                        }
                    }
                }
            }
        }
    }
    if out.len == 0 {
        return Err(infeasible(base, &slice.effort, joints[0]));
    }
    Ok(out)
}

/// The error of a slice whose normals do not span R³: a direction orthogonal to them all, or
/// [`CapacityError::Infeasible`] when the (unbounded) slice is nevertheless empty.
fn unbounded<const N: usize>(slice: &Slice<N, 3>, axes: &[SVector<f64, 6>; 3]) -> CapacityError {
    let joints = &slice.joints[..slice.count];
    let n = |i: usize| Vector3::from(slice.normals[i]);
    let arr = |v: Vector3<f64>| [v.x, v.y, v.z];
    // Rank 2: the best-conditioned pair spans the normals; its cross product is orthogonal.
    let mut best: Option<(usize, usize, f64)> = None;
    for (a, &i) in joints.iter().enumerate() {
        for &j in &joints[a + 1..] {
            let sine = n(i).cross(&n(j)).norm() / (slice.norm(i) * slice.norm(j));
            if best.is_none_or(|(_, _, b)| sine > b) {
                best = Some((i, j, sine));
            }
        }
    }
    let widest = joints
        .iter()
        .copied()
        .max_by(|&a, &b| slice.norm(a).total_cmp(&slice.norm(b)));
    let dir = match (best, widest) {
        (Some((i, j, sine)), _) if sine > slice.parallel => {
            let u = n(i) / slice.norm(i);
            let c = u.cross(&n(j));
            let c = c / c.norm();
            if slice.empty_in_plane(&arr(u), &arr(c.cross(&u))) {
                return infeasible(&slice.base, &slice.effort, i);
            }
            c
        }
        (_, Some(i)) => {
            // Rank 1: orthogonal to the widest normal.
            let u = n(i) / slice.norm(i);
            if slice.empty_along(&arr(u)) {
                return infeasible(&slice.base, &slice.effort, i);
            }
            let c = u.cross(&Vector3::ith(u.iamin(), 1.0));
            c / c.norm()
        }
        // Rank 0: no limited joint feels the slice.
        (_, None) => Vector3::x(),
    };
    CapacityError::Unbounded {
        wrench: combine(axes, &arr(dir)),
    }
}

/// The 3-D slice of the set of wrenches `w = s₁ a₁ + s₂ a₂ + s₃ a₃` that the robot can exert
/// at the origin of frame `frame` while holding its own weight (`|g(q) + J(q)ᵀ w| ≤ e`, `e`
/// from `R::JOINT_LIMITS`), as its vertices (see [`wrench_polytope_3d_from_parts`] for the
/// method, the bound on `M` and the errors).
///
/// # Errors
/// As [`wrench_polytope_3d_from_parts`]; also [`CapacityError::NonFiniteInput`] for a
/// non-finite `q` and [`CapacityError::NonFiniteEvaluation`] when the robot's gravity torque or
/// Jacobian is not finite.
pub fn wrench_polytope_3d<R, const N: usize, const K: usize, const W: usize, const M: usize>(
    robot: &R,
    frame: FrameId<R>,
    q: &SVector<f64, N>,
    axes: &[SVector<f64, 6>; 3],
    options: &CapacityOptions,
) -> Result<Polytope<M>, CapacityError>
where
    R: ConstrainedStatics<N, K, W>,
{
    let (base, jacobian) = holding(robot, frame, q)?;
    wrench_polytope_3d_from_parts(&base, &jacobian, axes, &effort_limits(robot), options)
}
