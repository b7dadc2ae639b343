//! `contact(..., friction = μ)`: the coefficients and frames the derive records, and the
//! friction contacts built from them for the run-time contact solvers.

mod common;

use common::assert_close;
use constrained_statics::contact::PointContact;
use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};

/// A two-legged planar walker's legs touching a floor (friction from a field and a number)
/// and a bilateral rail without friction.
#[derive(ConstrainedStatics)]
#[statics(
    link(base), link(thigh, mass = 2.0, com = [0.0, 0.0, -0.2]), link(shin, mass = 1.0),
    joint(x, prismatic, parent = base, child = thigh, axis = x),
    joint(knee, revolute, parent = thigh, child = shin, axis = y, xyz = [0.0, 0.0, -0.4]),
    frame(toe, link = shin, xyz = [0.1, 0.0, -0.4]),
    frame(heel, link = shin, xyz = [-0.1, 0.0, -0.4]),
    contact(toe_floor, frame = toe, plane = [0.0, 0.0, 1.0], offset = -0.8, friction = mu),
    contact(heel_floor, frame = heel, plane = [0.0, 0.0, 1.0], offset = -0.8, friction = 0.4),
    contact(rail, frame = shin, plane = [0.0, 1.0, 0.0], bilateral),
)]
struct Walker {
    mu: f64,
}

#[test]
fn the_coefficients_and_frames_are_recorded() {
    let w = Walker { mu: 0.7 };
    assert_eq!(Walker::FRICTION_FRAMES, [Some("toe"), Some("heel"), None]);
    let mu: SVector<f64, 3> = w.contact_friction();
    assert_close("mu", mu.as_slice(), &[0.7, 0.4, 0.0], 0.0);
    // Generic over the scalar, as the other generated functions.
    let mu32: SVector<f32, 3> = w.contact_friction();
    assert_eq!(mu32[0], 0.7f32);
}

#[test]
fn point_contacts_from_the_derive() {
    let w = Walker { mu: 0.5 };
    let q = SVector::<f64, 2>::new(0.2, 0.3);
    let normals = w.contact_normals(&q);
    let mu = w.contact_friction::<f64>();
    let contacts: Vec<PointContact> = Walker::FRICTION_FRAMES
        .iter()
        .enumerate()
        .filter_map(|(i, frame)| {
            let f = Walker::frame((*frame)?)?;
            let n: Vector3<f64> = normals.column(i).into();
            Some(PointContact::new(w.frame_position(f, &q), n, mu[i]).unwrap())
        })
        .collect();
    assert_eq!(contacts.len(), 2);
    let toe = w.frame_position(Walker::frame("toe").unwrap(), &q);
    assert_close(
        "position",
        contacts[0].position().as_slice(),
        toe.as_slice(),
        0.0,
    );
    assert_close(
        "normal",
        contacts[0].normal().as_slice(),
        &[0.0, 0.0, 1.0],
        1e-15,
    );
    // Pressing 10 N down with 4.5 N sideways is inside the toe's cone (μ 0.5), not the heel's.
    let push = Wrench::force(Vector3::new(4.5, 0.0, -10.0));
    assert!(contacts[0].contains(&push, 1e-12));
    assert!(!contacts[1].contains(&push, 1e-12));
}
