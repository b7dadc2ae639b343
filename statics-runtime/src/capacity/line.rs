//! The largest load along one direction: payload, force and wrench capacity (closed form).

use super::common::{
    abs, check_eval, check_input, effort_limits, infeasible, norm3, scaled_effort, torque_map,
    CapacityOptions, Limit, Side,
};
use super::CapacityError;
use crate::{ConstrainedStatics, FrameId};
use nalgebra::{SMatrix, SVector, Vector3};

/// The loads `s ≥ 0` along one direction that the joints can hold within their effort limits,
/// `min ≤ s ≤ max` (see the [module docs](super#capacity-along-one-direction)).
///
/// Units of `s`: kilograms for [`payload_capacity`], newtons for [`force_capacity`], multiples
/// of the given wrench for [`wrench_capacity`] and [`capacity_from_parts`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capacity<const N: usize> {
    /// The largest load, `+∞` when no joint limits it.
    pub max: f64,
    /// The limit reached at `max` (`None` when `max = ∞`).
    pub max_limit: Option<Limit>,
    /// The smallest load: `0` when the robot holds itself unloaded; `> 0` when it needs at
    /// least that much load to bring every joint within its limit (a load that counterbalances
    /// its weight).
    pub min: f64,
    /// The limit reached at `min` (`None` when `min = 0`).
    pub min_limit: Option<Limit>,
    /// The joint torques at zero load, `τ₀` (for the robot-level functions, `g(q)`).
    pub base_torque: SVector<f64, N>,
    /// The joint torques per unit load, `t = Jᵀ d` (entries at rounding level set to zero).
    pub torque_per_unit: SVector<f64, N>,
    /// The wrench `d = [f; m]` the robot exerts at the frame origin per unit load, world axes.
    pub wrench_per_unit: SVector<f64, 6>,
    /// The (scaled) effort limits used.
    pub effort: SVector<f64, N>,
}

impl<const N: usize> Capacity<N> {
    /// Whether no joint limits the load (`max = ∞`).
    pub fn is_unlimited(&self) -> bool {
        self.max == f64::INFINITY
    }

    /// Whether the robot holds itself at zero load (`min = 0`).
    pub fn holds_unloaded(&self) -> bool {
        self.min == 0.0
    }

    /// Whether the load `s` lies in `[min, max]`.
    pub fn contains(&self, s: f64) -> bool {
        self.min <= s && s <= self.max
    }

    /// The joint torques at load `s`, `τ₀ + s t`.
    pub fn torque_at(&self, s: f64) -> SVector<f64, N> {
        self.base_torque + self.torque_per_unit * s
    }
}

/// The interval of loads `s ≥ 0` with `|τ₀ᵢ + s tᵢ| ≤ eᵢ` for every joint, `t = Jᵀ d`: the
/// layer that [`payload_capacity`], [`force_capacity`] and [`wrench_capacity`] call.
///
/// `base` is the torque at zero load `τ₀` (`g(q)`, or any actuator torque with other loads
/// included), `jacobian` the frame Jacobian (`6 × N`, linear rows first), `direction` the
/// wrench `d` exerted by the robot per unit load, `effort` the limits (`+∞` unlimited, `0` a
/// passive joint), scaled by `options.effort_scale`.
///
/// # Errors
/// [`CapacityError::Infeasible`] when no `s ≥ 0` is feasible; [`CapacityError::NonFiniteInput`],
/// [`CapacityError::InvalidLimit`], [`CapacityError::InvalidOption`] for bad arguments.
pub fn capacity_from_parts<const N: usize>(
    base: &SVector<f64, N>,
    jacobian: &SMatrix<f64, 6, N>,
    direction: &SVector<f64, 6>,
    effort: &SVector<f64, N>,
    options: &CapacityOptions,
) -> Result<Capacity<N>, CapacityError> {
    options.validate()?;
    check_input(base, "base torque")?;
    check_input(jacobian, "jacobian")?;
    check_input(direction, "direction")?;
    let effort = scaled_effort(effort, options.effort_scale)?;
    let t = torque_map(jacobian, direction, options.sensitivity_tolerance);
    let mut cap = Capacity {
        max: f64::INFINITY,
        max_limit: None,
        min: 0.0,
        min_limit: None,
        base_torque: *base,
        torque_per_unit: t,
        wrench_per_unit: *direction,
        effort,
    };
    for i in 0..N {
        let (g, ti, e) = (base[i], t[i], effort[i]);
        if e == f64::INFINITY {
            continue;
        }
        if ti == 0.0 {
            if abs(g) > e {
                return Err(infeasible(base, &effort, i));
            }
            continue;
        }
        // −e ≤ g + s t ≤ e: s runs from the side τ = −sign(t) e to the side τ = sign(t) e.
        let (lo, lo_side, hi, hi_side) = if ti > 0.0 {
            ((-e - g) / ti, Side::Lower, (e - g) / ti, Side::Upper)
        } else {
            ((e - g) / ti, Side::Upper, (-e - g) / ti, Side::Lower)
        };
        if hi < cap.max {
            cap.max = hi;
            cap.max_limit = Some(Limit {
                joint: i,
                side: hi_side,
            });
        }
        if lo > cap.min {
            cap.min = lo;
            cap.min_limit = Some(Limit {
                joint: i,
                side: lo_side,
            });
        }
    }
    if cap.min > cap.max || cap.max < 0.0 {
        let fallback = cap.max_limit.map_or(0, |l| l.joint);
        return Err(infeasible(base, &effort, fallback));
    }
    Ok(cap)
}

/// The largest payload mass `m` (kg) the joints can hold at frame `frame` against gravity,
/// with the robot's own weight included: `τ(m) = g(q) + m t(q)`, `t = −J_pᵀ gravity` the
/// holding torque per kilogram (see the [module docs](super#payload)).
///
/// `gravity` is the robot's gravity vector (its `gravity = [...]`, m/s², world axes; the trait
/// does not expose it), `com_offset` the payload's centre of mass in the frame's axes, from its
/// origin (m). A robot that cannot hold itself but is brought within its limits by a payload
/// (a counterweight) gives `min > 0`.
///
/// # Errors
/// [`CapacityError::Infeasible`] when no mass `m ≥ 0` can be held (in particular when the
/// robot cannot hold itself and the payload makes it worse); [`CapacityError::NonFiniteInput`]
/// for non-finite `q`, `gravity` or `com_offset`; [`CapacityError::NonFiniteEvaluation`] when
/// the robot's gravity torque, frame rotation or Jacobian is not finite;
/// [`CapacityError::InvalidLimit`], [`CapacityError::InvalidOption`].
pub fn payload_capacity<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    frame: FrameId<R>,
    q: &SVector<f64, N>,
    gravity: &Vector3<f64>,
    com_offset: &Vector3<f64>,
    options: &CapacityOptions,
) -> Result<Capacity<N>, CapacityError>
where
    R: ConstrainedStatics<N, K, W>,
{
    check_input(q, "q")?;
    check_input(gravity, "gravity")?;
    check_input(com_offset, "com_offset")?;
    let (base, jacobian) = holding(robot, frame, q)?;
    let rotation = robot.frame_rotation(frame, q);
    check_eval(&rotation, "frame_rotation")?;
    // Per kilogram the robot exerts f = −gravity at p = origin + R c, i.e. at the origin the
    // force f and the moment (R c) × f.
    let f = -gravity;
    let m = (rotation * com_offset).cross(&f);
    let direction = SVector::<f64, 6>::new(f.x, f.y, f.z, m.x, m.y, m.z);
    capacity_from_parts(&base, &jacobian, &direction, &effort_limits(robot), options)
}

/// The largest force magnitude `s` (N) the robot can exert at the origin of frame `frame`
/// along `direction` (world axes; normalised here), `f = s d̂`, while holding its own weight.
///
/// # Errors
/// [`CapacityError::DegenerateDirection`] for a zero direction; otherwise as
/// [`wrench_capacity`].
pub fn force_capacity<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    frame: FrameId<R>,
    q: &SVector<f64, N>,
    direction: &Vector3<f64>,
    options: &CapacityOptions,
) -> Result<Capacity<N>, CapacityError>
where
    R: ConstrainedStatics<N, K, W>,
{
    check_input(direction, "direction")?;
    let n = norm3(direction.x, direction.y, direction.z);
    if n == 0.0 {
        return Err(CapacityError::DegenerateDirection {
            what: "the force direction is zero",
        });
    }
    let d = direction / n;
    let wrench = SVector::<f64, 6>::new(d.x, d.y, d.z, 0.0, 0.0, 0.0);
    wrench_capacity(robot, frame, q, &wrench, options)
}

/// The largest multiple `s` of a wrench `d = [f; m]` (exerted by the robot at the origin of
/// frame `frame`, world axes, not normalised: its units fix those of `s`) that the robot can
/// exert while holding its own weight, `τ(s) = g(q) + s Jᵀ d`.
///
/// # Errors
/// [`CapacityError::Infeasible`] when no `s ≥ 0` is feasible; [`CapacityError::NonFiniteInput`]
/// for non-finite `q` or `direction`; [`CapacityError::NonFiniteEvaluation`] when the robot's
/// gravity torque or Jacobian is not finite; [`CapacityError::InvalidLimit`],
/// [`CapacityError::InvalidOption`].
pub fn wrench_capacity<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    frame: FrameId<R>,
    q: &SVector<f64, N>,
    direction: &SVector<f64, 6>,
    options: &CapacityOptions,
) -> Result<Capacity<N>, CapacityError>
where
    R: ConstrainedStatics<N, K, W>,
{
    check_input(q, "q")?;
    check_input(direction, "direction")?;
    let (base, jacobian) = holding(robot, frame, q)?;
    capacity_from_parts(&base, &jacobian, direction, &effort_limits(robot), options)
}

/// `g(q)` and the frame Jacobian, checked.
pub(crate) fn holding<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    frame: FrameId<R>,
    q: &SVector<f64, N>,
) -> Result<(SVector<f64, N>, SMatrix<f64, 6, N>), CapacityError>
where
    R: ConstrainedStatics<N, K, W>,
{
    check_input(q, "q")?;
    let base = robot.gravity_torque(q);
    check_eval(&base, "gravity_torque")?;
    let jacobian = robot.frame_jacobian(frame, q);
    check_eval(&jacobian, "frame_jacobian")?;
    Ok((base, jacobian))
}
