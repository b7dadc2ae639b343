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

/// A constant rigid transform, numerically: `x ↦ r x + t` (row-major `r`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iso {
    pub r: [[f64; 3]; 3],
    pub t: [f64; 3],
}

impl Iso {
    pub const IDENTITY: Iso = Iso {
        r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        t: [0.0; 3],
    };

    /// A URDF origin: `xyz`, and `rpy` as [`rpy_matrix`] snapped.
    pub fn origin(xyz: [f64; 3], rpy: [f64; 3]) -> Iso {
        Iso {
            r: rpy_matrix(rpy).map(|row| row.map(snap)),
            t: xyz,
        }
    }

    /// A rotation alone.
    pub fn rotation(r: [[f64; 3]; 3]) -> Iso {
        Iso { r, t: [0.0; 3] }
    }

    /// `r v + t`.
    pub fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        let mut out = self.t;
        for (i, o) in out.iter_mut().enumerate() {
            *o += (0..3).map(|k| self.r[i][k] * v[k]).sum::<f64>();
        }
        out
    }

    /// `self · inner`.
    pub fn then(&self, inner: &Iso) -> Iso {
        let mut r = [[0.0; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = (0..3).map(|k| self.r[i][k] * inner.r[k][j]).sum();
            }
        }
        Iso {
            r,
            t: self.apply(inner.t),
        }
    }

    /// `rᵀ (v − t)`.
    pub fn apply_inverse(&self, v: [f64; 3]) -> [f64; 3] {
        let d = [v[0] - self.t[0], v[1] - self.t[1], v[2] - self.t[2]];
        [0, 1, 2].map(|j| (0..3).map(|k| self.r[k][j] * d[k]).sum())
    }
}
