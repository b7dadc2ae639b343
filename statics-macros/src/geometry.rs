//! Numeric rigid-body geometry shared by the stages that work with constant rotations: the
//! rounding of entries that are 0 or ±1 up to rounding noise, and the roll-pitch-yaw matrix.

/// Constant rotation entries closer than this to 0, 1 or −1 are snapped to it. Real angles
/// smaller than about 1e-14 rad are not distinguishable from rounding noise in `f64`.
pub const SNAP_TOLERANCE: f64 = 1e-14;

/// `v`, or 0, 1 or −1 when it is within [`SNAP_TOLERANCE`] of it (the rounding noise of
/// `cos(π/2)` written as `1.5707963267948966`).
pub fn snap(v: f64) -> f64 {
    for t in [0.0, 1.0, -1.0] {
        if (v - t).abs() < SNAP_TOLERANCE {
            return t;
        }
    }
    v
}

/// `Rz(y)·Ry(p)·Rx(r)` (URDF's convention), row-major, not snapped.
pub fn rpy_matrix([r, p, y]: [f64; 3]) -> [[f64; 3]; 3] {
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}
