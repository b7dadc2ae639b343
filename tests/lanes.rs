//! Lane types as the scalar of generated code: one call with `F64x4` (`F32x8`) is four (eight)
//! scalar calls, on the Panda from its URDF file (gravity torque, the TCP Jacobian, the
//! actuator torque with a wrench, the potential).
//!
//! Lanes take every sine and cosine from the SIMD kernel (all lanes of all angles at once); the
//! scalar path does too with AVX (`math::SIMD_TRIG`) and in robots with a loop form, but calls
//! libm per angle in straight-line code on the default build. So: bit for bit where both use the
//! kernel, to rounding where they do not, and always the same bits for a configuration in
//! whichever lane it is.

use constrained_statics::math::SIMD_TRIG;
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

/// The same file with `gravity_torque` and the frame functions as loops: every function of it
/// takes its sines from the kernel on every build.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf", form = recursive)]
struct PandaLoops;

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

/// Lanes against the scalar call: the same bits where the scalar path uses the kernel
/// (`exact`), else within `1e-13 (1 + |scalar|)` entry by entry (a sine or cosine of each
/// differs by at most 2 ulp; the Panda's sums carry that to a few ulp of their terms).
fn agree<const R: usize, const C: usize>(
    lanes: &SMatrix<f64, R, C>,
    scalar: &SMatrix<f64, R, C>,
    exact: bool,
    what: &str,
) {
    if exact {
        assert_eq!(bits(lanes), bits(scalar), "{what}");
    } else {
        for (a, b) in lanes.iter().zip(scalar.iter()) {
            assert!(
                (a - b).abs() <= 1e-13 * (1.0 + b.abs()),
                "{what}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn a_4_lane_panda_evaluation_is_four_scalar_evaluations() {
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
            agree(&g[i], &PANDA.gravity_torque(&qs[i]), SIMD_TRIG, "g");
            agree(&j[i], &PANDA.frame_jacobian(tcp, &qs[i]), SIMD_TRIG, "J");
            let scalar_v = SMatrix::<f64, 1, 1>::new(PANDA.potential(&qs[i]));
            agree(
                &SMatrix::<f64, 1, 1>::new(v.lane(i)),
                &scalar_v,
                SIMD_TRIG,
                "V",
            );
            let wi = Wrench::force(Vector3::new(
                w.force.x.lane(i),
                w.force.y.lane(i),
                w.force.z.lane(i),
            ));
            let scalar = PANDA.actuator_torque(&qs[i], &[wi], &SVector::zeros());
            agree(&tau[i], &scalar, SIMD_TRIG, "τ");
        }
    }
}

#[test]
fn lanes_equal_the_scalar_call_bit_for_bit_where_both_take_the_kernel() {
    let tcp = PandaLoops::frame("panda_hand_tcp").expect("tcp");
    for seed in 100..150 {
        let qs = configurations::<4>(seed);
        let q = F64x4::pack(&qs);
        let g = F64x4::unpack(&PandaLoops.gravity_torque(&q));
        let j = F64x4::unpack(&PandaLoops.frame_jacobian(tcp, &q));
        for i in 0..4 {
            agree(&g[i], &PandaLoops.gravity_torque(&qs[i]), true, "g");
            agree(&j[i], &PandaLoops.frame_jacobian(tcp, &qs[i]), true, "J");
        }
    }
}

#[test]
fn a_configuration_gets_the_same_bits_in_every_lane() {
    let tcp = Panda::frame("panda_hand_tcp").expect("tcp");
    for seed in 200..220 {
        let qs = configurations::<4>(seed);
        let turned = [qs[3], qs[0], qs[1], qs[2]];
        let (a, b) = (F64x4::pack(&qs), F64x4::pack(&turned));
        let (ga, gb) = (
            F64x4::unpack(&PANDA.gravity_torque(&a)),
            F64x4::unpack(&PANDA.gravity_torque(&b)),
        );
        let (ja, jb) = (
            F64x4::unpack(&PANDA.frame_jacobian(tcp, &a)),
            F64x4::unpack(&PANDA.frame_jacobian(tcp, &b)),
        );
        for i in 0..4 {
            assert_eq!(bits(&ga[i]), bits(&gb[(i + 1) % 4]), "g, lane {i}");
            assert_eq!(bits(&ja[i]), bits(&jb[(i + 1) % 4]), "J, lane {i}");
        }
    }
}

#[test]
fn an_8_lane_f32_evaluation_is_eight_f32_evaluations() {
    let tcp = Panda::frame("panda_hand_tcp").expect("tcp");
    let qs = configurations::<8>(99).map(|q| q.cast::<f32>());
    let q = F32x8::pack(&qs);
    let g = F32x8::unpack(&PANDA.gravity_torque(&q));
    let j = F32x8::unpack(&PANDA.frame_jacobian(tcp, &q));
    for i in 0..8 {
        let (gs, js) = (
            PANDA.gravity_torque(&qs[i]),
            PANDA.frame_jacobian(tcp, &qs[i]),
        );
        if SIMD_TRIG {
            assert_eq!(g[i], gs, "g, lane {i}");
            assert_eq!(j[i], js, "J, lane {i}");
        } else {
            // f32 sines from the f64 kernel rounded, or f32 libm: 1 ulp apart at most.
            for (a, b) in g[i]
                .iter()
                .chain(j[i].iter())
                .zip(gs.iter().chain(js.iter()))
            {
                assert!(
                    (a - b).abs() <= 1e-4 * (1.0 + b.abs()),
                    "lane {i}: {a} vs {b}"
                );
            }
        }
    }
    let loops_tcp = PandaLoops::frame("panda_hand_tcp").expect("tcp");
    let gl = F32x8::unpack(&PandaLoops.gravity_torque(&q));
    let jl = F32x8::unpack(&PandaLoops.frame_jacobian(loops_tcp, &q));
    for i in 0..8 {
        assert_eq!(
            gl[i],
            PandaLoops.gravity_torque(&qs[i]),
            "loops g, lane {i}"
        );
        assert_eq!(
            jl[i],
            PandaLoops.frame_jacobian(loops_tcp, &qs[i]),
            "loops J, lane {i}"
        );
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

#[test]
fn lanes_beyond_the_kernel_bound_are_libm() {
    use constrained_statics::nalgebra::ComplexField;
    let x = [2.0e4, f64::NAN, 0.5, -3.0e5];
    let (s, c) = ComplexField::sin_cos(F64x4::from_lanes(x));
    for i in [0, 3] {
        assert_eq!(s.lane(i).to_bits(), x[i].sin().to_bits(), "sin lane {i}");
        assert_eq!(c.lane(i).to_bits(), x[i].cos().to_bits(), "cos lane {i}");
    }
    assert!(s.lane(1).is_nan() && c.lane(1).is_nan());
    let (s32, _) = ComplexField::sin_cos(F32x8::splat(3.0e4));
    assert_eq!(s32.lane(5), (3.0e4_f64).sin() as f32);
}
