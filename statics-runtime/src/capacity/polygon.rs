//! Plane slices of the wrench polytope: a convex polygon by exact half-plane clipping.

use super::common::{abs, combine, effort_limits, infeasible, CapacityOptions, Limit, Side};
use super::line::holding;
use super::slice::Slice;
use super::CapacityError;
use crate::{ConstrainedStatics, FrameId};
use nalgebra::{SMatrix, SVector, Vector2};

/// A plane slice `{s ∈ R² : |τ₀ + Jᵀ (s₁ a₁ + s₂ a₂)| ≤ e}` of the wrench polytope, with at
/// most `M` vertices, from [`wrench_polytope_2d`] (see the
/// [module docs](super#slices-of-the-wrench-polytope)).
///
/// The vertices are in counterclockwise order in the coordinates `(s₁, s₂)`; edge `k` runs
/// from vertex `k` to vertex `k + 1` (cyclically) on the limit [`edges`](Self::edges)`[k]`. A
/// degenerate slice (a passive joint, `eᵢ = 0`, or limits that just touch) has fewer than three
/// vertices: a segment or a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polygon<const M: usize> {
    vertices: [Vector2<f64>; M],
    edges: [Limit; M],
    len: usize,
    axes: [SVector<f64, 6>; 2],
    holds_unloaded: bool,
}

impl<const M: usize> Polygon<M> {
    /// The number of vertices.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no vertex (never, for a polygon returned by this module).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The vertices `(s₁, s₂)`, counterclockwise.
    pub fn vertices(&self) -> &[Vector2<f64>] {
        &self.vertices[..self.len]
    }

    /// The limit that carries each edge: `edges()[k]` is reached all along the edge from vertex
    /// `k` to vertex `(k + 1) mod len`.
    pub fn edges(&self) -> &[Limit] {
        &self.edges[..self.len]
    }

    /// The axes `a₁, a₂` of the slice.
    pub fn axes(&self) -> &[SVector<f64, 6>; 2] {
        &self.axes
    }

    /// Whether the slice contains the zero wrench (the robot holds its own weight).
    pub fn holds_unloaded(&self) -> bool {
        self.holds_unloaded
    }

    /// The wrench `s₁ a₁ + s₂ a₂` exerted by the robot at a point of the slice.
    pub fn wrench(&self, s: &Vector2<f64>) -> SVector<f64, 6> {
        SVector::from(combine(&self.axes, &[s.x, s.y]))
    }

    /// The area in the coordinates `(s₁, s₂)` (shoelace formula).
    pub fn area(&self) -> f64 {
        let v = self.vertices();
        let mut twice = 0.0;
        for k in 0..v.len() {
            let (p, q) = (v[k], v[(k + 1) % v.len()]);
            twice += p.x * q.y - p.y * q.x;
        }
        0.5 * twice
    }
}

/// The vertices and edge labels of a convex polygon under construction.
struct Ring<const M: usize> {
    pts: [Vector2<f64>; M],
    labels: [Limit; M],
    len: usize,
}

impl<const M: usize> Ring<M> {
    const NONE: Limit = Limit {
        joint: 0,
        side: Side::Upper,
    };

    fn new() -> Self {
        Ring {
            pts: [Vector2::zeros(); M],
            labels: [Self::NONE; M],
            len: 0,
        }
    }

    /// Appends a vertex whose outgoing edge lies on `label`; a vertex within `merge` of the
    /// previous one replaces the previous one's outgoing edge instead (the edge between them
    /// has no length).
    fn push(&mut self, p: Vector2<f64>, label: Limit, merge: f64) -> Result<(), CapacityError> {
        if self.len > 0 {
            let last = self.pts[self.len - 1];
            if (p - last).amax() <= merge {
                self.labels[self.len - 1] = label;
                return Ok(());
            }
        }
        if self.len == M {
            return Err(CapacityError::VertexCapacity {
                capacity: M,
                required: M + 1,
            });
        }
        self.pts[self.len] = p;
        self.labels[self.len] = label;
        self.len += 1;
        Ok(())
    }

    /// Drops a closing vertex that repeats the first.
    fn close(&mut self, merge: f64) {
        while self.len >= 2 && (self.pts[self.len - 1] - self.pts[0]).amax() <= merge {
            self.len -= 1;
        }
    }
}

/// The plane slice `{s : |τ₀ + Jᵀ (s₁ a₁ + s₂ a₂)| ≤ e}` from its parts: the layer that
/// [`wrench_polytope_2d`] calls.
///
/// `base` is `τ₀` (`g(q)`, or any actuator torque with other loads included), `jacobian` the
/// frame Jacobian, `axes` two linearly independent wrench directions exerted by the robot (any
/// lengths: the coordinates `s` are their coefficients), `effort` the limits (`+∞` unlimited,
/// scaled by `options.effort_scale`). `M` must be at least `2 L`, `L` the number of limited
/// joints that feel the slice (`M = 2N` always suffices).
///
/// # Errors
/// [`CapacityError::Unbounded`] when fewer than two non-parallel strips bound the slice;
/// [`CapacityError::Infeasible`] when the slice is empty; [`CapacityError::VertexCapacity`] when
/// `M < 2 L`; [`CapacityError::DegenerateDirection`] for dependent axes;
/// [`CapacityError::NonFiniteInput`], [`CapacityError::InvalidLimit`],
/// [`CapacityError::InvalidOption`].
pub fn wrench_polytope_2d_from_parts<const N: usize, const M: usize>(
    base: &SVector<f64, N>,
    jacobian: &SMatrix<f64, 6, N>,
    axes: &[SVector<f64, 6>; 2],
    effort: &SVector<f64, N>,
    options: &CapacityOptions,
) -> Result<Polygon<M>, CapacityError> {
    let slice = Slice::<N, 2>::new(base, jacobian, axes, effort, options)?;
    let joints = &slice.joints[..slice.count];
    // The best-conditioned pair of strips: the largest sine between their normals.
    let mut best: Option<(usize, usize, f64)> = None;
    for (a, &i) in joints.iter().enumerate() {
        for &j in &joints[a + 1..] {
            let (ni, nj) = (slice.normals[i], slice.normals[j]);
            let sine = abs(ni[0] * nj[1] - ni[1] * nj[0]) / (slice.norm(i) * slice.norm(j));
            if best.is_none_or(|(_, _, b)| sine > b) {
                best = Some((i, j, sine));
            }
        }
    }
    let (i, j) = match best {
        Some((i, j, sine)) if sine > slice.parallel => (i, j),
        _ => return Err(unbounded(&slice, axes)),
    };
    if M < 2 * slice.count {
        return Err(CapacityError::VertexCapacity {
            capacity: M,
            required: 2 * slice.count,
        });
    }
    let limit = |joint, side| Limit { joint, side };
    let (ni, nj) = (slice.normals[i], slice.normals[j]);
    let det = ni[0] * nj[1] - ni[1] * nj[0];
    // The corner with nᵢ · s = α, nⱼ · s = β.
    let corner = |alpha: f64, beta: f64| {
        Vector2::new(
            (alpha * nj[1] - beta * ni[1]) / det,
            (beta * ni[0] - alpha * nj[0]) / det,
        )
    };
    let (li, ui) = (
        slice.level(limit(i, Side::Lower)),
        slice.level(limit(i, Side::Upper)),
    );
    let (lj, uj) = (
        slice.level(limit(j, Side::Lower)),
        slice.level(limit(j, Side::Upper)),
    );
    // The rectangle [lᵢ, uᵢ] × [lⱼ, uⱼ] counterclockwise, mapped by A⁻¹, which keeps the
    // orientation when det A > 0 and reverses it otherwise.
    let start = if det > 0.0 {
        [
            (corner(li, lj), limit(j, Side::Lower)),
            (corner(ui, lj), limit(i, Side::Upper)),
            (corner(ui, uj), limit(j, Side::Upper)),
            (corner(li, uj), limit(i, Side::Lower)),
        ]
    } else {
        [
            (corner(li, lj), limit(i, Side::Lower)),
            (corner(li, uj), limit(j, Side::Upper)),
            (corner(ui, uj), limit(i, Side::Upper)),
            (corner(ui, lj), limit(j, Side::Lower)),
        ]
    };
    let size = start.iter().fold(0.0_f64, |m, (p, _)| m.max(p.amax()));
    let merge = slice.slack * size;
    let mut ring = Ring::<M>::new();
    for (p, label) in start {
        ring.push(p, label, merge)?;
    }
    ring.close(merge);
    for &k in joints {
        if k == i || k == j {
            continue;
        }
        for side in [Side::Upper, Side::Lower] {
            ring = clip(&ring, &slice, limit(k, side), merge)?;
            if ring.len == 0 {
                return Err(infeasible(base, &slice.effort, k));
            }
        }
    }
    Ok(Polygon {
        vertices: ring.pts,
        edges: ring.labels,
        len: ring.len,
        axes: *axes,
        holds_unloaded: slice.holds_unloaded,
    })
}

/// Sutherland–Hodgman step: the part of the convex ring on the inside of one limit (within the
/// slack); the new edge lies on that limit.
fn clip<const N: usize, const M: usize>(
    ring: &Ring<M>,
    slice: &Slice<N, 2>,
    limit: Limit,
    merge: f64,
) -> Result<Ring<M>, CapacityError> {
    let mut out = Ring::<M>::new();
    let n = ring.len;
    let value = |p: &Vector2<f64>| {
        let s = [p.x, p.y];
        let v = slice.excess(limit, &s);
        (v, v <= slice.tolerance(limit.joint, &s))
    };
    for k in 0..n {
        let (p, q) = (ring.pts[k], ring.pts[(k + 1) % n]);
        let ((vp, p_in), (vq, q_in)) = (value(&p), value(&q));
        if p_in {
            out.push(p, ring.labels[k], merge)?;
        }
        if p_in != q_in {
            let t = (vp / (vp - vq)).clamp(0.0, 1.0);
            let cut = p + (q - p) * t;
            // Leaving the half-plane the new edge follows the limit; entering it, the old edge.
            let label = if p_in { limit } else { ring.labels[k] };
            out.push(cut, label, merge)?;
        }
    }
    out.close(merge);
    Ok(out)
}

/// The error of a slice that fewer than two non-parallel strips bound: a direction of the
/// slice along which no strip constrains it, or [`CapacityError::Infeasible`] when the
/// (unbounded) slice is nevertheless empty.
fn unbounded<const N: usize>(slice: &Slice<N, 2>, axes: &[SVector<f64, 6>; 2]) -> CapacityError {
    let joints = &slice.joints[..slice.count];
    let widest = joints
        .iter()
        .copied()
        .max_by(|&a, &b| slice.norm(a).total_cmp(&slice.norm(b)));
    let dir = match widest {
        Some(i) => {
            let (n, len) = (slice.normals[i], slice.norm(i));
            if slice.empty_along(&[n[0] / len, n[1] / len]) {
                return infeasible(&slice.base, &slice.effort, i);
            }
            [-n[1] / len, n[0] / len]
        }
        None => [1.0, 0.0],
    };
    CapacityError::Unbounded {
        wrench: combine(axes, &dir),
    }
}

/// The plane slice of the set of wrenches `w = s₁ a₁ + s₂ a₂` that the robot can exert at the
/// origin of frame `frame` (world axes) while holding its own weight:
/// `|g(q) + J(q)ᵀ w| ≤ e` joint by joint, `e` from `R::JOINT_LIMITS` (see
/// [`wrench_polytope_2d_from_parts`] for the arguments, the bound on `M` and the errors).
///
/// # Errors
/// As [`wrench_polytope_2d_from_parts`]; also [`CapacityError::NonFiniteInput`] for a
/// non-finite `q` and [`CapacityError::NonFiniteEvaluation`] when the robot's gravity torque or
/// Jacobian is not finite.
pub fn wrench_polytope_2d<R, const N: usize, const K: usize, const W: usize, const M: usize>(
    robot: &R,
    frame: FrameId<R>,
    q: &SVector<f64, N>,
    axes: &[SVector<f64, 6>; 2],
    options: &CapacityOptions,
) -> Result<Polygon<M>, CapacityError>
where
    R: ConstrainedStatics<N, K, W>,
{
    let (base, jacobian) = holding(robot, frame, q)?;
    wrench_polytope_2d_from_parts(&base, &jacobian, axes, &effort_limits(robot), options)
}
