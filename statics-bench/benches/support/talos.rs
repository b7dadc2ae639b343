//! The contacts of `examples/humanoid_multicontact.rs` for the contact benchmark: Talos
//! (`tests/robots/corpus/talos_reduced.urdf`, 32 joints, the pelvis as the base, as in the
//! example) in its leaning pose, two flat soles (0.204 × 0.124 m, μ = 0.7) and the left hand
//! on a vertical wall (a point contact, normal −y, μ = 0.5), its weight through its centre of
//! mass, and the joint rows (`τ = g + Σ J_cᵀ w_c` within the URDF effort limits). The minimal
//! setup of the example, copied (the example is not imported); the example explains each
//! constant.

use constrained_statics::contact::{Contact, Load, PointContact, SoleContact};
use constrained_statics::nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "../tests/robots/corpus/talos_reduced.urdf")]
pub struct Talos;

type Q = SVector<f64, 32>;

const GRAVITY: f64 = 9.81;
const FLOOR_MU: f64 = 0.7;
const WALL_MU: f64 = 0.5;
const SOLE_OFFSET: f64 = -0.0056;
const SOLE_HALF_LENGTH: f64 = 0.102;
const SOLE_HALF_WIDTH: f64 = 0.062;
const LEAN: f64 = 0.25;
const BEND: f64 = 0.25;
const REACH: f64 = 1.5;

fn pose() -> Q {
    let mut q = Q::zeros();
    let set = |q: &mut Q, name: &str, value: f64| {
        let i = Talos::JOINT_NAMES
            .iter()
            .position(|n| *n == name)
            .expect("a joint of the file");
        q[i] = value;
    };
    for leg in ["leg_left", "leg_right"] {
        set(&mut q, &format!("{leg}_2_joint"), -LEAN);
        set(&mut q, &format!("{leg}_3_joint"), -BEND);
        set(&mut q, &format!("{leg}_4_joint"), 2.0 * BEND);
        set(&mut q, &format!("{leg}_5_joint"), -BEND);
        set(&mut q, &format!("{leg}_6_joint"), LEAN);
    }
    set(&mut q, "arm_left_2_joint", REACH);
    set(&mut q, "arm_left_4_joint", -0.1);
    set(&mut q, "arm_right_2_joint", -0.1);
    q
}

/// The Jacobian of the point `frame origin + r`: linear rows `J_v − [r]× J_ω`.
fn shifted(j: SMatrix<f64, 6, 32>, r: Vector3<f64>) -> SMatrix<f64, 6, 32> {
    let mut out = j;
    let linear = j.fixed_rows::<3>(0) - r.cross_matrix() * j.fixed_rows::<3>(3);
    out.fixed_rows_mut::<3>(0).copy_from(&linear);
    out
}

/// Everything a force-distribution problem of the example needs, owned.
pub struct TalosStance {
    /// Left sole, right sole, left hand on the wall.
    pub contacts: Vec<Contact>,
    /// The robot's weight at its centre of mass (g = 9.81 m/s²).
    pub load: Load,
    /// Its weight, N (the example's per-contact pressing limit for `MaxMargin`).
    pub weight: f64,
    /// `g(q)`, for [`JointRows`](constrained_statics::contact::JointRows).
    pub tau0: Vec<f64>,
    /// The URDF effort limits.
    pub limit: Vec<f64>,
    /// `columns[i · 32 + j]`: column `j` of contact `i`'s Jacobian.
    pub columns: Vec<[f64; 6]>,
}

/// The example's stance (its `pose`, `stance(q, true)` and `columns`).
pub fn stance() -> TalosStance {
    let q = pose();
    let mut contacts = Vec::new();
    let mut jacobians = Vec::new();
    for frame in ["left_sole_link", "right_sole_link"] {
        let f = Talos::frame(frame).expect("a sole frame");
        let r = Talos.frame_rotation(f, &q);
        assert!(
            (r - Matrix3::identity()).norm() <= 1e-12,
            "{frame} not flat"
        );
        let offset = r * Vector3::new(SOLE_OFFSET, 0.0, 0.0);
        let centre = Talos.frame_position(f, &q) + offset;
        contacts.push(Contact::Sole(
            SoleContact::new(
                centre,
                Rotation3::from_matrix_unchecked(r),
                SOLE_HALF_LENGTH,
                SOLE_HALF_WIDTH,
                FLOOR_MU,
            )
            .expect("a sole"),
        ));
        jacobians.push(shifted(Talos.frame_jacobian(f, &q), offset));
    }
    let f = Talos::frame("gripper_left_base_link").expect("the left hand");
    contacts.push(Contact::Point(
        PointContact::new(Talos.frame_position(f, &q), -Vector3::y(), WALL_MU).expect("the hand"),
    ));
    jacobians.push(Talos.frame_jacobian(f, &q));
    let mass = Talos.total_mass::<f64>();
    let load = Load::gravity(
        mass,
        Talos.center_of_mass(&q),
        Vector3::new(0.0, 0.0, -GRAVITY),
    )
    .expect("a load");
    TalosStance {
        contacts,
        load,
        weight: mass * GRAVITY,
        tau0: Talos.gravity_torque(&q).as_slice().to_vec(),
        limit: Talos::JOINT_LIMITS.iter().map(|l| l.effort).collect(),
        columns: jacobians
            .iter()
            .flat_map(|j| (0..32).map(move |c| core::array::from_fn(|r| j[(r, c)])))
            .collect(),
    }
}
