//! The mass and centre of mass MuJoCo's compiler infers from a body's geoms
//! (`inertiafromgeom`): each geom's mass is its `mass`, or `density` (default 1000 kg/m³)
//! times its volume, at the geom's centre (`pos`, or the middle of `fromto`).

use std::f64::consts::PI;

/// The shapes whose volume is known in closed form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Sphere,
    Capsule,
    Cylinder,
    Ellipsoid,
    Box,
}

impl Shape {
    /// The shape of a geom `type`; `None` for the others (mesh, plane, hfield, sdf).
    pub fn of(name: &str) -> Option<Shape> {
        Some(match name {
            "sphere" => Shape::Sphere,
            "capsule" => Shape::Capsule,
            "cylinder" => Shape::Cylinder,
            "ellipsoid" => Shape::Ellipsoid,
            "box" => Shape::Box,
            _ => return None,
        })
    }

    /// How many `size` numbers the volume reads, without and with `fromto` (which gives
    /// the length along the shape's z axis, and leaves one number: as MuJoCo 3 does, a box
    /// or ellipsoid given by `fromto` has the first size as both of its other half-widths).
    pub fn sizes(self, fromto: bool) -> usize {
        match (self, fromto) {
            (Shape::Sphere, _) | (_, true) => 1,
            (Shape::Capsule | Shape::Cylinder, false) => 2,
            (Shape::Ellipsoid | Shape::Box, false) => 3,
        }
    }

    /// The volume for `size` (radius, half-lengths) and, with `fromto`, the half-length
    /// `half` along z (then only the first size is read).
    pub fn volume(self, size: [f64; 3], half: Option<f64>) -> f64 {
        let [a, b, c] = size;
        let b = if half.is_some() { a } else { b };
        match self {
            Shape::Sphere => 4.0 / 3.0 * PI * a.powi(3),
            Shape::Capsule => {
                let h = half.unwrap_or(b);
                4.0 / 3.0 * PI * a.powi(3) + 2.0 * PI * a * a * h
            }
            Shape::Cylinder => 2.0 * PI * a * a * half.unwrap_or(b),
            Shape::Ellipsoid => 4.0 / 3.0 * PI * a * b * half.unwrap_or(c),
            Shape::Box => 8.0 * a * b * half.unwrap_or(c),
        }
    }
}

/// Sums point masses `(m, centre)`: the total and its centre (the body origin when the
/// total is zero).
pub fn combine(parts: &[(f64, [f64; 3])]) -> (f64, [f64; 3]) {
    let total: f64 = parts.iter().map(|p| p.0).sum();
    if total <= 0.0 {
        return (total.max(0.0), [0.0; 3]);
    }
    let mut c = [0.0; 3];
    for (m, x) in parts {
        for k in 0..3 {
            c[k] += m * x[k] / total;
        }
    }
    (total, c)
}
