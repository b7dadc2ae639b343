//! The limits of a joint coordinate.

/// What a joint coordinate may do: its range, and the effort and speed of its actuator, in the
/// coordinate's units (radians or metres; newton-metres or newtons; per second).
///
/// From URDF `<limit lower upper effort velocity>`; from the attributes `joint(..., limits =
/// [lower, upper], effort = e, velocity = v)`. An absent bound is infinite (`lower = −∞`,
/// `upper`, `effort` and `velocity` `= +∞`): a joint without `<limit>` or without those
/// settings, and the range of a `continuous` joint, are unbounded. Only one exception follows
/// urdfdom (and so Pinocchio): inside a `<limit>` element, a missing `lower` or `upper` is 0.
///
/// ```
/// use statics_runtime::JointLimits;
/// let elbow = JointLimits::new(-2.0, 2.0, 87.0, 2.175);
/// assert!(elbow.contains(1.5) && !elbow.contains(2.5));
/// assert!(JointLimits::UNBOUNDED.contains(1e9));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// The smallest value of the coordinate.
    pub lower: f64,
    /// The largest value of the coordinate.
    pub upper: f64,
    /// The largest magnitude of the actuator's torque or force.
    pub effort: f64,
    /// The largest magnitude of the coordinate's rate.
    pub velocity: f64,
}

impl JointLimits {
    /// No limit at all.
    pub const UNBOUNDED: JointLimits = JointLimits {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        effort: f64::INFINITY,
        velocity: f64::INFINITY,
    };

    /// The limits `lower ≤ q ≤ upper`, `|τ| ≤ effort`, `|q̇| ≤ velocity`.
    pub const fn new(lower: f64, upper: f64, effort: f64, velocity: f64) -> JointLimits {
        JointLimits {
            lower,
            upper,
            effort,
            velocity,
        }
    }

    /// Whether `q` lies in `[lower, upper]`.
    pub fn contains(&self, q: f64) -> bool {
        self.lower <= q && q <= self.upper
    }
}
