//! Wrenches (force and moment pairs) and their sign convention.

use crate::Real;
use nalgebra::{SVector, Vector3};

/// A wrench `[force; moment]` at a frame origin, in world axes, **exerted by the robot on its
/// environment** (the convention of `τ_a = g + Jᵀ w + J_φᵀ λ`).
///
/// A robot pushing down on a table with 20 N exerts `force = (0, 0, -20)`. A payload hanging from
/// the tool is a load applied *to* the robot; build it with [`Wrench::applied_to_robot`], which
/// stores the opposite wrench, so the formula stays the same.
///
/// ```
/// use statics_runtime::Wrench;
/// use nalgebra::Vector3;
/// let push = Wrench::exerted_by_robot(Vector3::new(0.0, -20.0, 0.0), Vector3::zeros());
/// let load = Wrench::applied_to_robot(Vector3::new(0.0, 20.0, 0.0), Vector3::zeros());
/// assert_eq!(push, load);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrench<T: nalgebra::Scalar = f64> {
    /// Force exerted by the robot, newtons, world axes.
    pub force: Vector3<T>,
    /// Moment exerted by the robot about the frame origin, newton-metres, world axes.
    pub moment: Vector3<T>,
}

impl<T: Real> Wrench<T> {
    /// No force, no moment.
    pub fn zero() -> Self {
        Wrench {
            force: Vector3::zeros(),
            moment: Vector3::zeros(),
        }
    }

    /// A wrench the robot exerts on its environment (the library's convention).
    pub fn exerted_by_robot(force: Vector3<T>, moment: Vector3<T>) -> Self {
        Wrench { force, moment }
    }

    /// A pure force the robot exerts on its environment.
    pub fn force(force: Vector3<T>) -> Self {
        Wrench::exerted_by_robot(force, Vector3::zeros())
    }

    /// A wrench the environment applies to the robot (a payload, a push): stored negated, since
    /// the robot then exerts the opposite wrench.
    pub fn applied_to_robot(force: Vector3<T>, moment: Vector3<T>) -> Self {
        // `0 − x` rather than `−x`, so a zero component stays `+0.0`.
        Wrench {
            force: Vector3::zeros() - force,
            moment: Vector3::zeros() - moment,
        }
    }

    /// The six components `[fx, fy, fz, mx, my, mz]`, the order of a frame Jacobian's rows.
    pub fn to_vector(&self) -> SVector<T, 6> {
        SVector::<T, 6>::new(
            self.force.x,
            self.force.y,
            self.force.z,
            self.moment.x,
            self.moment.y,
            self.moment.z,
        )
    }

    /// Builds a wrench from `[fx, fy, fz, mx, my, mz]` in the robot-exerts convention.
    pub fn from_vector(v: &SVector<T, 6>) -> Self {
        Wrench {
            force: Vector3::new(v[0], v[1], v[2]),
            moment: Vector3::new(v[3], v[4], v[5]),
        }
    }

    /// `true` when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.force
            .iter()
            .chain(self.moment.iter())
            .all(|x| x.is_finite())
    }
}

impl<T: Real> Default for Wrench<T> {
    fn default() -> Self {
        Wrench::zero()
    }
}
