//! dynibo's side of the comparisons (dynibo is a dev-dependency, so this module is shared by
//! the benches and the callgrind probe through `#[path]`, not by the library).
//!
//! dynibo's conventions (see `statics-reference/tests/dynibo_cross_check.rs`): coordinates are
//! its non-fixed joints in breadth-first order (matched here by name), gravity is fixed at
//! 9.80665 m/s², `gravity(q, loads, out)` writes the holding torque, `jacobian` writes a
//! column-major 6×n matrix with the angular rows first, and a load is the wrench resisted at a
//! link's origin expressed in that link's axes.

#![allow(dead_code)]

use constrained_statics::nalgebra::{Matrix3, SMatrix, SVector};
use statics_bench::panda::{flange_nomimic, PandaInput, PandaNoMimic};
use statics_reference::fixture_path;

type V3 = nalgebra034::Vector3<f64>;

/// dynibo's robot with a workspace, and where our coordinates go in its order.
pub struct Dynibo {
    /// The robot (it owns its workspace; calls take `&mut`).
    pub robot: dynibo::Robot,
    /// `order[i]` is the index in our `q` of dynibo's coordinate `i`.
    pub order: Vec<usize>,
}

impl Dynibo {
    /// Loads `path`, matching its coordinates to `joint_names` (ours) by name.
    pub fn load(path: &std::path::Path, joint_names: &[&str]) -> Dynibo {
        let robot = dynibo::Robot::from_urdf(path).expect("dynibo loads the file");
        assert_eq!(robot.joint_count(), joint_names.len(), "coordinate count");
        let order = (0..robot.joint_count())
            .map(|i| {
                let name = robot.joint_name(i).expect("joint");
                joint_names
                    .iter()
                    .position(|n| *n == name)
                    .unwrap_or_else(|| panic!("dynibo joint {name} is not ours"))
            })
            .collect();
        Dynibo { robot, order }
    }

    /// Our configuration in dynibo's order.
    pub fn q(&self, q: &[f64]) -> Vec<f64> {
        self.order.iter().map(|&k| q[k]).collect()
    }

    /// The link id of `name`.
    pub fn link(&self, name: &str) -> dynibo::LinkId {
        self.robot.link_id(name).expect("link")
    }
}

/// One input of the Panda comparisons in dynibo's terms.
pub struct DyniboInput {
    /// The configuration, dynibo's order.
    pub q: Vec<f64>,
    /// The input's wrench, at the flange's origin in the flange's axes.
    pub load: [dynibo::IndexedLoad; 1],
}

fn v3(v: &constrained_statics::nalgebra::Vector3<f64>) -> V3 {
    V3::new(v.x, v.y, v.z)
}

/// dynibo on `panda_nomimic.urdf`, and the inputs in its terms. The wrench of each input is
/// rotated into the flange's axes with the flange's rotation at that input, outside the timed
/// code, so dynibo gets exactly what it needs (a caller with world-axis wrenches would pay
/// for one more forward-kinematics pass).
pub fn panda(inputs: &[PandaInput]) -> (Dynibo, dynibo::LinkId, Vec<DyniboInput>) {
    let d = Dynibo::load(
        &fixture_path("panda_nomimic.urdf"),
        &PandaNoMimic::JOINT_NAMES,
    );
    let flange = d.link("panda_link8");
    let f = flange_nomimic();
    let converted = inputs
        .iter()
        .map(|x| {
            let r: Matrix3<f64> = PandaNoMimic.frame_rotation(f, &x.q);
            let w = &x.wrenches[0];
            let wrench = dynibo::Wrench::new(
                v3(&(r.transpose() * w.moment)),
                v3(&(r.transpose() * w.force)),
            );
            DyniboInput {
                q: d.q(x.q.as_slice()),
                load: [dynibo::IndexedLoad {
                    link: flange,
                    wrench,
                }],
            }
        })
        .collect();
    (d, flange, converted)
}

/// Checks that dynibo and the generated code agree on every input (gravity, the flange's
/// Jacobian, gravity plus the flange load), so that the benchmarks compare equal work.
pub fn check_panda(
    d: &mut Dynibo,
    flange: dynibo::LinkId,
    inputs: &[PandaInput],
    di: &[DyniboInput],
) {
    let n = d.order.len();
    let mut tau = vec![0.0; n];
    let mut jac = vec![0.0; 6 * n];
    let f = flange_nomimic();
    let mut worst = [0.0_f64; 3];
    for (x, y) in inputs.iter().zip(di) {
        let g: SVector<f64, 8> = PandaNoMimic.gravity_torque(&x.q);
        d.robot
            .gravity(&y.q, &[], &mut tau)
            .expect("dynibo gravity");
        for (i, &k) in d.order.iter().enumerate() {
            worst[0] = worst[0].max((g[k] - tau[i]).abs());
        }
        let j: SMatrix<f64, 6, 8> = PandaNoMimic.frame_jacobian(f, &x.q);
        d.robot
            .jacobian(&y.q, flange, &mut jac)
            .expect("dynibo jacobian");
        for (i, &k) in d.order.iter().enumerate() {
            for r in 0..3 {
                // dynibo: [angular; linear]; ours: [linear; angular].
                worst[1] = worst[1]
                    .max((j[(r, k)] - jac[6 * i + 3 + r]).abs())
                    .max((j[(3 + r, k)] - jac[6 * i + r]).abs());
            }
        }
        let t = PandaNoMimic.actuator_torque(&x.q, &x.wrenches, &SVector::zeros());
        d.robot
            .gravity(&y.q, &y.load, &mut tau)
            .expect("dynibo gravity with a load");
        for (i, &k) in d.order.iter().enumerate() {
            worst[2] = worst[2].max((t[k] - tau[i]).abs());
        }
    }
    println!(
        "dynibo vs generated (panda_nomimic.urdf), max |Δ|: gravity {:.1e}, flange Jacobian {:.1e}, gravity + load {:.1e}",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] < 1e-9 && worst[1] < 1e-9 && worst[2] < 1e-9,
        "{worst:?}"
    );
}
