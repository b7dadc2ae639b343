//! The constraint kinds' formulas, on the reference's frame poses: what `φ` and the contact
//! normals must be, written from the README's grammar (contacts are penetration depths along
//! the outward unit normal, which points to the robot's side). `statics-reference` has no
//! constraints, so [`super::check_robot`] compares the generated rows with these.

use constrained_statics::nalgebra::{Matrix3, Vector3};
use statics_reference::RefRobot;

/// One expected constraint row: `φ` and the contact normal (zero for rows that are not
/// contacts).
pub type Row = (f64, [f64; 3]);

/// For robots without constraint rows.
pub fn none(_: &RefRobot, _: &[f64]) -> Vec<Row> {
    Vec::new()
}

/// World origin of frame `name` of the reference at `q`.
pub fn pos(reference: &RefRobot, q: &[f64], name: &str) -> Vector3<f64> {
    reference
        .frame_pose(name, q)
        .expect("reference frame")
        .translation
        .vector
}

/// World orientation of frame `name` of the reference at `q` (columns: the frame's axes).
pub fn rot(reference: &RefRobot, q: &[f64], name: &str) -> Matrix3<f64> {
    *reference
        .frame_pose(name, q)
        .expect("reference frame")
        .rotation
        .to_rotation_matrix()
        .matrix()
}

/// `constraint(NAME = e)`: `φ = e`.
pub fn plain(phi: f64) -> Row {
    (phi, [0.0; 3])
}

/// `contact(..., plane = n, offset = d)`: the plane `n̂·x = d`, `n̂` towards the robot, so the
/// penetration depth is `φ = d − n̂·p` and the normal `n̂`.
pub fn plane(n: [f64; 3], d: f64, p: Vector3<f64>) -> Row {
    let n = Vector3::from(n).normalize();
    (d - n.dot(&p), n.into())
}

/// Penetration and normal from the radial vector `v` (point minus centre or axis): outside,
/// `φ = r − |v|` with `n̂ = v/|v|`; inside, `φ = |v| − r` with `n̂ = −v/|v|`.
fn radial(v: Vector3<f64>, r: f64, inside: bool) -> Row {
    let d = v.norm();
    if inside {
        (d - r, (-v / d).into())
    } else {
        (r - d, (v / d).into())
    }
}

/// `contact(..., sphere = c, radius = r [, inside])`.
pub fn sphere(c: [f64; 3], r: f64, inside: bool, p: Vector3<f64>) -> Row {
    radial(p - Vector3::from(c), r, inside)
}

/// `contact(..., cylinder = a, through = o, radius = r [, inside])`: the distance from the
/// axis through `o` along `a`.
pub fn cylinder(a: [f64; 3], o: [f64; 3], r: f64, inside: bool, p: Vector3<f64>) -> Row {
    let a = Vector3::from(a).normalize();
    let v = p - Vector3::from(o);
    radial(v - v.dot(&a) * a, r, inside)
}

/// `contact(..., surface = ψ)`: `φ = −ψ/|∇ψ|`, `n̂ = ∇ψ/|∇ψ|` (the generator differentiates
/// `ψ`).
pub fn surface(psi: f64, grad: [f64; 3]) -> Row {
    let g = Vector3::from(grad);
    let n = g.norm();
    (-psi / n, (g / n).into())
}

/// A position row `NAME_x` of `closure`: `p_A − p_B` along world axis `k`.
pub fn closure_position(a: Vector3<f64>, b: Vector3<f64>, k: usize) -> Row {
    (a[k] - b[k], [0.0; 3])
}

/// An orientation row `NAME_rx` of `closure`: `½ vee(M − Mᵀ)` about world axis `k`, with
/// `M = R_A R_Bᵀ`.
pub fn closure_rotation(ra: Matrix3<f64>, rb: Matrix3<f64>, k: usize) -> Row {
    let m = ra * rb.transpose();
    let (i, j) = [(2, 1), (0, 2), (1, 0)][k];
    (0.5 * (m[(i, j)] - m[(j, i)]), [0.0; 3])
}

/// `distance(NAME, frames = [A, B], length = d)`: `|p_A − p_B| − d`.
pub fn distance(a: Vector3<f64>, b: Vector3<f64>, d: f64) -> Row {
    ((a - b).norm() - d, [0.0; 3])
}

/// `coupling(NAME, joint = J, source = I, ratio = a, offset = b)`: `q_J − (a q_I + b)`.
pub fn coupling(q: &[f64], j: usize, i: usize, ratio: f64, offset: f64) -> Row {
    (q[j] - (ratio * q[i] + offset), [0.0; 3])
}
