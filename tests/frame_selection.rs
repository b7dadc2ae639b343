//! `frames = [...]`: only the listed frames (and the wrench sites and friction contacts'
//! frames) get frame functions; everything else, constraints on other frames included, is as
//! without the item.

mod common;

use common::assert_close;
use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};

macro_rules! chain {
    ($name:ident $(, $extra:meta)?) => {
        #[derive(ConstrainedStatics)]
        #[statics(
            link(l0), link(l1, mass = 1.0, com = [0.2, 0.0, 0.0]), link(l2, mass = 1.0, com = [0.2, 0.0, 0.0]),
            link(l3, mass = 1.0, com = [0.2, 0.0, 0.0]), link(l4, mass = 1.0, com = [0.2, 0.0, 0.0]),
            joint(q1, revolute, parent = l0, child = l1, axis = z),
            joint(q2, revolute, parent = l1, child = l2, axis = y, xyz = [0.4, 0.0, 0.0]),
            joint(q3, revolute, parent = l2, child = l3, axis = x, xyz = [0.4, 0.0, 0.0]),
            joint(q4, revolute, parent = l3, child = l4, axis = y, xyz = [0.4, 0.0, 0.0]),
            frame(tip, link = l4, xyz = [0.4, 0.0, 0.0]), frame(elbow, link = l2),
            wrench(elbow),
            contact(floor, frame = tip, plane = [0.0, 0.0, 1.0], offset = -1.0, friction = 0.5),
            constraint(level = l3.z - 0.1),
        )]
        $(#[statics($extra)])?
        struct $name;
    };
}

chain!(Every);
chain!(Selected, frames = [l3]);

#[test]
fn only_the_listed_frames_and_those_the_robot_needs_have_functions() {
    assert_eq!(Every::FRAME_NAMES.len(), 7);
    // `l3` as listed, `elbow` (a wrench site) and `tip` (a friction contact), in frame order.
    assert_eq!(Selected::FRAME_NAMES, ["l3", "tip", "elbow"]);
    assert!(Selected::frame("l1").is_none());
    let q = SVector::<f64, 4>::new(0.3, -0.5, 0.7, 0.2);
    for name in Selected::FRAME_NAMES {
        let (a, b) = (Selected::frame(name).unwrap(), Every::frame(name).unwrap());
        assert_close(
            name,
            Selected.frame_jacobian(a, &q).as_slice(),
            Every.frame_jacobian(b, &q).as_slice(),
            0.0,
        );
        assert_close(
            name,
            Selected.frame_position(a, &q).as_slice(),
            Every.frame_position(b, &q).as_slice(),
            0.0,
        );
    }
    // Everything else is unchanged, the rows on unlisted frames included.
    assert_close(
        "g",
        Selected.gravity_torque(&q).as_slice(),
        Every.gravity_torque(&q).as_slice(),
        0.0,
    );
    let jphi = Selected.constraint_jacobian(&q);
    assert_close(
        "J_phi",
        jphi.as_slice(),
        Every.constraint_jacobian(&q).as_slice(),
        0.0,
    );
    let w = [Wrench::force(Vector3::new(1.0, 2.0, -3.0))];
    let l = SVector::<f64, 2>::new(4.0, -1.0);
    let tau = Selected.actuator_torque(&q, &w, &l);
    assert_close(
        "tau",
        tau.as_slice(),
        Every.actuator_torque(&q, &w, &l).as_slice(),
        0.0,
    );
}
