//! Lane types as the scalar of generated code: one call with `F64x4` (`F32x8`) equals four
//! (eight) scalar calls bit for bit, on the Panda from its URDF file (gravity torque, the TCP
//! Jacobian, the actuator torque with a wrench, the potential) and on an arm with parameters.

use constrained_statics::nalgebra::{SMatrix, SVector, Vector3};
use constrained_statics::{ConstrainedStatics, F32x8, F64x4, Wrench};
use statics_reference::SplitMix64;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand))]
#[statics(wrench(panda_hand_tcp))]
struct Panda {
    m_hand: f64,
}

const PANDA: Panda = Panda { m_hand: 0.73 };

fn configurations<const K: usize>(seed: u64) -> [SVector<f64, 8>; K] {
    let mut rng = SplitMix64::new(seed);
    core::array::from_fn(|_| {
        SVector::from_fn(|i, _| {
            let l = Panda::JOINT_LIMITS[i];
            rng.uniform(l.lower, l.upper)
        })
    })
}

fn bits<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Vec<u64> {
    m.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn a_4_lane_panda_evaluation_is_four_scalar_evaluations_bit_for_bit() {
    let tcp = Panda::frame("panda_hand_tcp").expect("tcp");
    for seed in 0..50 {
        let qs = configurations::<4>(seed);
        let q = F64x4::pack(&qs);
        let g = F64x4::unpack(&PANDA.gravity_torque(&q));
        let j = F64x4::unpack(&PANDA.frame_jacobian(tcp, &q));
        let v = PANDA.potential(&q);
        let w = Wrench::force(Vector3::new(
            F64x4::from_lanes([1.0, -2.0, 0.5, 0.0]),
            F64x4::splat(3.0),
            F64x4::from_lanes([-9.0, 4.0, 0.0, 1.5]),
        ));
        let tau = F64x4::unpack(&PANDA.actuator_torque(&q, &[w], &SVector::zeros()));
        for i in 0..4 {
            assert_eq!(
                bits(&g[i]),
                bits(&PANDA.gravity_torque(&qs[i])),
                "g, lane {i}"
            );
            assert_eq!(
                bits(&j[i]),
                bits(&PANDA.frame_jacobian(tcp, &qs[i])),
                "J, lane {i}"
            );
            assert_eq!(v.lane(i).to_bits(), PANDA.potential(&qs[i]).to_bits());
            let wi = Wrench::force(Vector3::new(
                w.force.x.lane(i),
                w.force.y.lane(i),
                w.force.z.lane(i),
            ));
            let scalar = PANDA.actuator_torque(&qs[i], &[wi], &SVector::zeros());
            assert_eq!(bits(&tau[i]), bits(&scalar), "τ, lane {i}");
        }
    }
}

#[test]
fn an_8_lane_f32_evaluation_is_eight_f32_evaluations_bit_for_bit() {
    let tcp = Panda::frame("panda_hand_tcp").expect("tcp");
    let qs = configurations::<8>(99).map(|q| q.cast::<f32>());
    let q = F32x8::pack(&qs);
    let g = F32x8::unpack(&PANDA.gravity_torque(&q));
    let j = F32x8::unpack(&PANDA.frame_jacobian(tcp, &q));
    for i in 0..8 {
        assert_eq!(g[i], PANDA.gravity_torque(&qs[i]), "g, lane {i}");
        assert_eq!(j[i], PANDA.frame_jacobian(tcp, &qs[i]), "J, lane {i}");
    }
}

#[test]
fn pack_and_unpack_are_inverse() {
    let qs = configurations::<4>(3);
    let q = F64x4::pack(&qs);
    assert_eq!(F64x4::unpack(&q), qs);
    assert_eq!(q[5].lanes(), [qs[0][5], qs[1][5], qs[2][5], qs[3][5]]);
    assert_eq!(q[5].lane(3), qs[3][5]);
}

#[test]
fn comparisons_hold_only_when_they_hold_in_every_lane() {
    let a = F64x4::from_lanes([1.0, 2.0, 3.0, 4.0]);
    let b = F64x4::from_lanes([2.0, 3.0, 4.0, 5.0]);
    let mixed = F64x4::from_lanes([0.0, 3.0, 4.0, 5.0]);
    assert!(a < b);
    assert_ne!(a, mixed);
    assert_eq!(a.partial_cmp(&mixed), None);
    assert_eq!(
        constrained_statics::nalgebra::RealField::max(a, mixed).lanes(),
        [1.0, 3.0, 4.0, 5.0]
    );
    assert_eq!(format!("{a}"), "[1, 2, 3, 4]");
}
