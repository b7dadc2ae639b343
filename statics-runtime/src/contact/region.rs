//! The static-equilibrium region of the centre of mass, by iterative projection.

use super::load::Contact;
use super::num::abs;
use super::pyramid::Workspace;
use super::simplex::{cells, Outcome, Sense, Simplex};
use crate::solve::{Infeasibility, SolveError};
use crate::Wrench;
use nalgebra::Vector2;

/// Most vertices a region holds.
pub const MAX_VERTICES: usize = 64;

/// Options of [`com_region`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionOptions {
    /// Stop when the gap between the inner and outer polygons is below this area, m².
    pub area_tolerance: f64,
    /// Box `|cₓ|, |c_y| ≤ bound` (m) that keeps an unbounded region finite.
    pub bound: f64,
    /// Most LPs.
    pub max_lps: usize,
}

impl Default for RegionOptions {
    fn default() -> Self {
        RegionOptions {
            area_tolerance: 1e-12,
            bound: 100.0,
            max_lps: 200,
        }
    }
}

/// The centre-of-mass region: a convex polygon, counter-clockwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComRegion {
    vertices: [Vector2<f64>; MAX_VERTICES],
    normals: [Vector2<f64>; MAX_VERTICES],
    count: usize,
    /// Every edge closed (the polygon is exact, up to rounding).
    pub exact: bool,
    /// No vertex on the `bound` box (the region is bounded).
    pub bounded: bool,
    /// LPs solved.
    pub lps: usize,
    /// Simplex pivots over all LPs.
    pub pivots: usize,
}

impl ComRegion {
    /// The vertices `(cₓ, c_y)` (m), counter-clockwise.
    pub fn vertices(&self) -> &[Vector2<f64>] {
        &self.vertices[..self.count]
    }

    /// The LP direction whose optimum each vertex is.
    pub fn normals(&self) -> &[Vector2<f64>] {
        &self.normals[..self.count]
    }

    /// Area, m².
    pub fn area(&self) -> f64 {
        let v = self.vertices();
        let mut a = 0.0;
        for k in 0..v.len() {
            let (p, q) = (v[k], v[(k + 1) % v.len()]);
            a += p.x * q.y - p.y * q.x;
        }
        a / 2.0
    }

    /// `true` when `p` is inside or within `tol` (m) of the polygon.
    pub fn contains(&self, p: Vector2<f64>, tol: f64) -> bool {
        let v = self.vertices();
        (0..v.len()).all(|k| {
            let (a, b) = (v[k], v[(k + 1) % v.len()]);
            let e = b - a;
            let len = e.norm();
            len == 0.0 || (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / len >= -tol
        })
    }
}

/// The polygon of horizontal centre-of-mass positions at which the contacts (with their
/// inscribed friction pyramids) can hold the robot still under gravity along `−z`.
///
/// ```
/// use statics_runtime::contact::{com_region, Contact, PointContact, RegionOptions, Workspace};
/// use nalgebra::Vector3;
/// let feet = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| {
///     Contact::Point(PointContact::new(Vector3::new(x, y, 0.0), Vector3::z(), 1.0).unwrap())
/// });
/// let (mut cells, mut index) = ([0.0; 4096], [0usize; 32]);
/// let region = com_region(&feet, RegionOptions::default(),
///     &mut Workspace::new(&mut cells, &mut index)).unwrap();
/// assert!((region.area() - 1.0).abs() < 1e-9); // on flat ground: the support polygon
/// ```
///
/// # Errors
/// [`SolveError::ContactsInfeasible`] (`Unsupported`) when no position works;
/// [`SolveError::WrongLength`] for a short workspace ([`com_region_cells`]);
/// [`SolveError::InvalidOption`] for bad options.
///
/// # Method
///
/// Bretl & Lall, "Testing static equilibrium for legged robots", IEEE T-RO 24(4), 2008.
///
/// Under gravity along `−z`, the robot can stand still with its centre of mass at `c` when the
/// contacts can exert its weight `[w⃗; c × w⃗]` (`w⃗ = (0, 0, −1)` per unit weight). That is linear
/// in `(β, cₓ, c_y)` and independent of the height `c_z`, so the set of feasible `(cₓ, c_y)` is
/// the projection of a polytope onto the plane: a convex polygon. Iterative projection builds it
/// from LPs `max d·c`: an inner polygon (the optimal points found) and an outer one (their
/// supporting lines); each step asks the direction normal to the inner edge whose gap to the
/// outer polygon has the largest area, and an edge closes when the LP finds nothing beyond it.
/// With linearised (polyhedral) cones the polygon is exact once every edge is closed.
///
/// Every LP is the same polytope with a new cost, so each re-enters phase 2 of the simplex from
/// the last optimal basis (a warm start).
pub fn com_region(
    contacts: &[Contact],
    options: RegionOptions,
    ws: &mut Workspace<'_>,
) -> Result<ComRegion, SolveError> {
    let ok = options.area_tolerance >= 0.0 && options.bound > 0.0 && options.bound.is_finite();
    if !ok || options.max_lps < 3 {
        return Err(SolveError::InvalidOption {
            what: "region options",
        });
    }
    let (cells_ws, index) = ws.split();
    let mut lp = build(contacts, options.bound, cells_ws, index)?;
    let mut region = ComRegion {
        vertices: [Vector2::zeros(); MAX_VERTICES],
        normals: [Vector2::zeros(); MAX_VERTICES],
        count: 0,
        exact: false,
        bounded: true,
        lps: 0,
        pivots: 0,
    };
    let mut closed = [false; MAX_VERTICES];
    for k in 0..3 {
        let angle = 2.0 * core::f64::consts::PI * (k as f64) / 3.0;
        let d = Vector2::new(crate::math::cos(angle), crate::math::sin(angle));
        let v = support(&mut lp, contacts, d, &mut region)?;
        region.vertices[k] = v;
        region.normals[k] = d;
        region.count += 1;
    }
    loop {
        let Some((k, gap)) = widest_gap(&region, &closed) else {
            region.exact = true;
            break;
        };
        if gap <= options.area_tolerance {
            region.exact = true;
            break;
        }
        if region.count == MAX_VERTICES || region.lps >= options.max_lps {
            break;
        }
        let next = (k + 1) % region.count;
        let d = edge_normal(&region, k, next);
        let v = support(&mut lp, contacts, d, &mut region)?;
        let reach = d.dot(&v) - d.dot(&region.vertices[k]);
        if reach <= 1e-9 * (1.0 + v.norm()) {
            closed[k] = true;
            continue;
        }
        insert(&mut region, &mut closed, k + 1, v, d);
    }
    let b = options.bound * (1.0 - 1e-9);
    region.bounded = region
        .vertices()
        .iter()
        .all(|v| abs(v.x) < b && abs(v.y) < b);
    Ok(region)
}

/// Cells and index entries [`com_region`] needs for these contacts.
pub fn com_region_cells(contacts: &[Contact]) -> (usize, usize) {
    let n: usize = contacts.iter().map(Contact::edge_count).sum::<usize>() + 4;
    (cells(10, n), 20)
}

/// The LP: edges β, then `cₓ⁺, cₓ⁻, c_y⁺, c_y⁻`; rows: the six balance rows per unit weight,
/// then the box.
fn build<'w>(
    contacts: &[Contact],
    bound: f64,
    cells_ws: &'w mut [f64],
    index: &'w mut [usize],
) -> Result<Simplex<'w>, SolveError> {
    let edges: usize = contacts.iter().map(Contact::edge_count).sum();
    let mut lp = Simplex::new(cells_ws, index, 10, edges + 4)?;
    let mut col = 0;
    for c in contacts {
        for k in 0..c.edge_count() {
            let about = c.about_origin(&Wrench::from_vector(&c.edge(k)));
            for r in 0..6 {
                lp.set(r, col + k, about[r]);
            }
        }
        col += c.edge_count();
    }
    // Σ (about origin) = [0, 0, −1; −c_y, cₓ, 0] for a unit weight along −z.
    let c = edges;
    lp.set(3, c + 2, 1.0);
    lp.set(3, c + 3, -1.0);
    lp.set(4, c, -1.0);
    lp.set(4, c + 1, 1.0);
    for r in 0..6 {
        lp.row(r, Sense::Eq, if r == 2 { -1.0 } else { 0.0 });
    }
    for k in 0..4 {
        lp.set(6 + k, c + k, 1.0);
        lp.row(6 + k, Sense::Le, bound);
    }
    Ok(lp)
}

/// The optimum of `max d·c`: a vertex of the region.
fn support(
    lp: &mut Simplex<'_>,
    contacts: &[Contact],
    d: Vector2<f64>,
    region: &mut ComRegion,
) -> Result<Vector2<f64>, SolveError> {
    let c: usize = contacts.iter().map(Contact::edge_count).sum();
    let costs = [-d.x, d.x, -d.y, d.y];
    let outcome = if region.lps == 0 {
        for (k, cost) in costs.iter().enumerate() {
            lp.cost(c + k, *cost);
        }
        lp.solve()
    } else {
        lp.clear_cost();
        for (k, cost) in costs.iter().enumerate() {
            lp.resolve_cost(c + k, *cost);
        }
        lp.resolve()
    };
    region.lps += 1;
    region.pivots += lp.pivots;
    match outcome {
        Outcome::Optimal(_) => Ok(Vector2::new(
            lp.value(c) - lp.value(c + 1),
            lp.value(c + 2) - lp.value(c + 3),
        )),
        Outcome::Infeasible(v) => Err(SolveError::ContactsInfeasible {
            cause: Infeasibility::Unsupported,
            index: 2,
            violation: v,
        }),
        // The box bounds c and the weight bounds β, so `Unbounded` cannot happen: reported
        // rather than looped, like a spent pivot budget.
        Outcome::Unbounded | Outcome::Budget(_) => Err(SolveError::NotConverged {
            iterations: lp.pivots,
            residual: f64::INFINITY,
        }),
    }
}

/// The open edge `k → k+1` with the largest gap triangle (between the edge and the
/// intersection of the two vertices' supporting lines).
fn widest_gap(region: &ComRegion, closed: &[bool; MAX_VERTICES]) -> Option<(usize, f64)> {
    let n = region.count;
    let mut best: Option<(usize, f64)> = None;
    for k in (0..n).filter(|&k| !closed[k]) {
        let j = (k + 1) % n;
        let (a, b) = (region.vertices[k], region.vertices[j]);
        let (da, db) = (region.normals[k], region.normals[j]);
        let det = da.x * db.y - da.y * db.x;
        let gap = if abs(det) < 1e-15 {
            f64::INFINITY
        } else {
            let (ha, hb) = (da.dot(&a), db.dot(&b));
            let p = Vector2::new((ha * db.y - hb * da.y) / det, (da.x * hb - db.x * ha) / det);
            let (e, f) = (b - a, p - a);
            abs(e.x * f.y - e.y * f.x) / 2.0
        };
        if best.is_none_or(|(_, g)| gap > g) {
            best = Some((k, gap));
        }
    }
    best
}

/// Outward unit normal of the edge `k → j` (counter-clockwise), or the bisector of the two
/// supporting directions when the edge has no length.
fn edge_normal(region: &ComRegion, k: usize, j: usize) -> Vector2<f64> {
    let e = region.vertices[j] - region.vertices[k];
    let len = e.norm();
    if len > 1e-12 {
        Vector2::new(e.y / len, -e.x / len)
    } else {
        let s = region.normals[k] + region.normals[j];
        s / s.norm().max(1e-300)
    }
}

fn insert(
    region: &mut ComRegion,
    closed: &mut [bool; MAX_VERTICES],
    at: usize,
    v: Vector2<f64>,
    d: Vector2<f64>,
) {
    let n = region.count;
    for k in (at..n).rev() {
        region.vertices[k + 1] = region.vertices[k];
        region.normals[k + 1] = region.normals[k];
        closed[k + 1] = closed[k];
    }
    region.vertices[at] = v;
    region.normals[at] = d;
    closed[at] = false;
    closed[at - 1] = false;
    region.count += 1;
}
