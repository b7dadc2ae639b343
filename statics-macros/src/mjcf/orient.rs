//! MJCF's orientation forms as rotation matrices, exactly as MuJoCo's compiler turns them
//! into quaternions: `quat` (w x y z, normalised), `axisangle`, `euler` (with `compiler
//! eulerseq`: a lower-case axis rotates with the frame, an upper-case one stays fixed),
//! `xyaxes` (y made orthogonal to x) and `zaxis` (the smallest rotation taking z there).

use super::desc::{Rot, IDENTITY};

/// A unit quaternion `[w, x, y, z]` as a rotation matrix.
pub fn quat_matrix(q: [f64; 4]) -> Rot {
    let [w, x, y, z] = q;
    [
        [
            w * w + x * x - y * y - z * z,
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            w * w - x * x + y * y - z * z,
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            w * w - x * x - y * y + z * z,
        ],
    ]
}

/// `q` normalised; `None` for a zero (or non-finite) quaternion.
pub fn normalised(q: [f64; 4]) -> Option<[f64; 4]> {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    (n.is_finite() && n > 1e-14).then(|| q.map(|x| x / n))
}

fn unit3(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = dot(v, v).sqrt();
    (n.is_finite() && n > 1e-14).then(|| v.map(|x| x / n))
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The quaternion of a rotation by `angle` (radians) about `axis` (any length > 0).
pub fn axis_angle_quat(axis: [f64; 3], angle: f64) -> Option<[f64; 4]> {
    let a = unit3(axis)?;
    let (s, c) = (angle / 2.0).sin_cos();
    Some([c, a[0] * s, a[1] * s, a[2] * s])
}

/// The Hamilton product `a·b`.
pub fn quat_mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// `euler` angles (radians) in the sequence `seq` (three of `xyzXYZ`, checked by the
/// reader): lower case post-multiplies (intrinsic), upper case pre-multiplies (extrinsic).
pub fn euler_quat(angles: [f64; 3], seq: [u8; 3]) -> [f64; 4] {
    let mut q = [1.0, 0.0, 0.0, 0.0];
    for (angle, axis) in angles.into_iter().zip(seq) {
        let v = match axis.to_ascii_lowercase() {
            b'x' => [1.0, 0.0, 0.0],
            b'y' => [0.0, 1.0, 0.0],
            _ => [0.0, 0.0, 1.0],
        };
        let r = axis_angle_quat(v, angle).unwrap_or([1.0, 0.0, 0.0, 0.0]);
        q = if axis.is_ascii_lowercase() {
            quat_mul(q, r)
        } else {
            quat_mul(r, q)
        };
    }
    q
}

/// `xyaxes`: x normalised, y made orthogonal to it and normalised, z = x × y (the columns
/// of the matrix); `None` when x is zero or y is parallel to it.
pub fn xyaxes_matrix(v: [f64; 6]) -> Option<Rot> {
    let x = unit3([v[0], v[1], v[2]])?;
    let y = [v[3], v[4], v[5]];
    let d = dot(x, y);
    let y = unit3([y[0] - d * x[0], y[1] - d * x[1], y[2] - d * x[2]])?;
    let z = cross(x, y);
    Some([0, 1, 2].map(|i| [x[i], y[i], z[i]]))
}

/// `zaxis`: the smallest rotation taking (0, 0, 1) to `z` (a half turn about x when `z`
/// points down); `None` for a zero vector.
pub fn zaxis_quat(z: [f64; 3]) -> Option<[f64; 4]> {
    let z = unit3(z)?;
    let axis = cross([0.0, 0.0, 1.0], z);
    let s = dot(axis, axis).sqrt();
    if s < 1e-10 {
        return Some(if z[2] < 0.0 {
            [0.0, 1.0, 0.0, 0.0]
        } else {
            [1.0, 0.0, 0.0, 0.0]
        });
    }
    axis_angle_quat(axis, s.atan2(z[2]))
}

/// `a·b`.
pub fn mat_mul(a: &Rot, b: &Rot) -> Rot {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    r
}

/// `aᵀ`.
pub fn transpose(a: &Rot) -> Rot {
    [0, 1, 2].map(|i| [a[0][i], a[1][i], a[2][i]])
}

/// `r·v`.
pub fn apply(r: &Rot, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| r[i][k] * v[k]).sum())
}

/// Roll, pitch, yaw with `r = Rz(y)·Ry(p)·Rx(r)` (the model's convention). Roll comes from
/// the last row, yaw from `r·Rx(roll)ᵀ` and pitch from what is left, so the angles rebuild
/// `r` to rounding also at gimbal lock (where `asin` would lose half the digits).
pub fn rpy(r: &Rot) -> [f64; 3] {
    let roll = r[2][1].atan2(r[2][2]);
    let rx = axis_angle_quat([1.0, 0.0, 0.0], roll).map_or(IDENTITY, quat_matrix);
    let a = mat_mul(r, &transpose(&rx));
    let yaw = (-a[0][1]).atan2(a[1][1]);
    let rz = axis_angle_quat([0.0, 0.0, 1.0], yaw).map_or(IDENTITY, quat_matrix);
    let b = mat_mul(&transpose(&rz), &a);
    let pitch = (-b[2][0]).atan2(b[0][0]);
    [roll, pitch, yaw]
}
