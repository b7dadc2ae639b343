//! A bench-only copy of two functions the derive writes for [`Panda`](crate::panda::Panda) —
//! `gravity_torque` and `frame_jacobian(panda_link8)` — as they were before the angles of a
//! function were gathered into one `math::sin_cos_array` call: the same statements, each
//! `sin_cos` a libm call (`f64::sin_cos`, glibc's `sincos`). The Panda benchmark times them
//! beside the generated code, so that the SIMD kernel's gain is measured in the same run; the
//! benchmark checks first that both agree to rounding. Copied from the expansion of `Panda`
//! (the emitter's only change is that statement), not written by hand.

#![allow(clippy::all, clippy::pedantic, unused_variables)]

use constrained_statics::nalgebra::{SMatrix, SVector};

#[inline(always)]
fn num(x: f64) -> f64 {
    x
}

/// libm's `sincos`, as the generated code called it before (through `ComplexField::sin_cos`).
#[inline(always)]
fn libm_sin_cos(x: f64) -> (f64, f64) {
    x.sin_cos()
}

/// `Panda.gravity_torque(q)` with one libm `sincos` per angle.
pub fn gravity_torque_libm(q: &SVector<f64, 8>) -> SVector<f64, 8> {
    let [[_, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, _]] =
        q.data.0;

    let (s_panda_joint2, c_panda_joint2) = libm_sin_cos(panda_joint2);
    let (s_panda_joint3, c_panda_joint3) = libm_sin_cos(panda_joint3);
    let (s_panda_joint4, c_panda_joint4) = libm_sin_cos(panda_joint4);
    let (s_panda_joint5, c_panda_joint5) = libm_sin_cos(panda_joint5);
    let (s_panda_joint6, c_panda_joint6) = libm_sin_cos(panda_joint6);
    let (s_panda_joint7, c_panda_joint7) = libm_sin_cos(panda_joint7);
    let t0 = s_panda_joint2 * c_panda_joint3;
    let t1 = s_panda_joint2 * s_panda_joint3;
    let t2 = c_panda_joint2 * s_panda_joint4 - t0 * c_panda_joint4;
    let t3 = t0 * s_panda_joint4 + c_panda_joint2 * c_panda_joint4;
    let t4 = t2 * c_panda_joint5 + t1 * s_panda_joint5;
    let t5 = t1 * c_panda_joint5 - t2 * s_panda_joint5;
    let t6 = t4 * c_panda_joint6 + t3 * s_panda_joint6;
    let t7 = num(0.17194142915235)
        - num(14.37677082)
            * (num(0.001756101492395339) * s_panda_joint7
                + num(0.001388201581867619) * c_panda_joint7);
    let t8 = num(1.29105423216)
        + num(14.37677082)
            * (num(0.001756101492395339) * c_panda_joint7
                - num(0.001388201581867619) * s_panda_joint7);
    let t9 = num(1.47422667609954) * s_panda_joint6
        + num(16.34890455) * (num(0.014117) * s_panda_joint6 + num(0.060149) * c_panda_joint6)
        + c_panda_joint6 * t8;
    let t10 = num(12.026530260000001)
        * (num(0.041065) * c_panda_joint5 - num(0.011953) * s_panda_joint5)
        - num(0.9663053001273)
        + c_panda_joint5 * t7
        + s_panda_joint5 * t9;
    let t11 = num(16.067594418316382) - num(1.47422667609954) * c_panda_joint6
        + num(16.34890455) * (num(0.060149) * s_panda_joint6 - num(0.014117) * c_panda_joint6)
        + s_panda_joint6 * t8;
    let t12 = num(12.026530260000001)
        * (-num(0.041065) * s_panda_joint5 - num(0.011953) * c_panda_joint5)
        - num(3.551336714475)
        - s_panda_joint5 * t7
        + c_panda_joint5 * t9;
    let t13 = s_panda_joint4 * t11
        - num(6.45510983535)
        - num(35.19724995) * (-num(0.104419) * s_panda_joint4 - num(0.05317) * c_panda_joint4)
        - c_panda_joint4 * t12;
    let zero = num(0.0);
    constrained_statics::__private::math::vector([
        zero,
        c_panda_joint2
            * (num(0.019933866692460004)
                - num(31.67260524)
                    * (num(0.027518) * c_panda_joint3 - num(0.039252) * s_panda_joint3)
                + s_panda_joint3 * t10
                + c_panda_joint3 * t13)
            - s_panda_joint2
                * (num(32.80954542685272)
                    + num(35.19724995)
                        * (num(0.104419) * c_panda_joint4 - num(0.05317) * s_panda_joint4)
                    + c_panda_joint4 * t11
                    + s_panda_joint4 * t12),
        c_panda_joint3 * (num(1.24321310088048) * s_panda_joint2 + s_panda_joint2 * t10)
            - s_panda_joint3 * (s_panda_joint2 * t13 - num(0.87156675099432) * s_panda_joint2),
        c_panda_joint4
            * (num(3.67526164252905) * t0 - num(1.8714377798415) * c_panda_joint2
                + t0 * t11
                + c_panda_joint2 * t12)
            - s_panda_joint4
                * (num(3.67526164252905) * c_panda_joint2
                    + num(1.8714377798415) * t0
                    + c_panda_joint2 * t11
                    - t0 * t12),
        c_panda_joint5
            * (t1 * t9 - num(0.14375311619778003) * t1 - num(0.4938694651269) * t2 - t2 * t7)
            - s_panda_joint5
                * (num(0.4938694651269) * t1 - num(0.14375311619778003) * t2 + t1 * t7 + t2 * t9),
        c_panda_joint6 * (num(0.98337025977795) * t3 + num(1.70502416163189) * t4 + t3 * t8)
            - s_panda_joint6 * (num(0.98337025977795) * t4 - num(1.70502416163189) * t3 + t4 * t8),
        c_panda_joint7 * (-num(0.025247068692827765) * t5 - num(0.019957855994472227) * t6)
            - s_panda_joint7 * (num(0.025247068692827765) * t6 - num(0.019957855994472227) * t5),
        zero,
    ])
}

/// `Panda.frame_jacobian(panda_link8, q)` with one libm `sincos` per angle.
pub fn flange_jacobian_libm(q: &SVector<f64, 8>) -> SMatrix<f64, 6, 8> {
    let [[panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, _, _]] =
        q.data.0;

    let (s_panda_joint1, c_panda_joint1) = libm_sin_cos(panda_joint1);
    let (s_panda_joint2, c_panda_joint2) = libm_sin_cos(panda_joint2);
    let (s_panda_joint3, c_panda_joint3) = libm_sin_cos(panda_joint3);
    let (s_panda_joint4, c_panda_joint4) = libm_sin_cos(panda_joint4);
    let (s_panda_joint5, c_panda_joint5) = libm_sin_cos(panda_joint5);
    let (s_panda_joint6, c_panda_joint6) = libm_sin_cos(panda_joint6);
    let t0 = c_panda_joint1 * c_panda_joint2;
    let t1 = c_panda_joint1 * s_panda_joint2;
    let t2 = s_panda_joint1 * c_panda_joint2;
    let t3 = s_panda_joint1 * s_panda_joint2;
    let t4 = t0 * c_panda_joint3 - s_panda_joint1 * s_panda_joint3;
    let t5 = -t0 * s_panda_joint3 - s_panda_joint1 * c_panda_joint3;
    let t6 = t2 * c_panda_joint3 + c_panda_joint1 * s_panda_joint3;
    let t7 = c_panda_joint1 * c_panda_joint3 - t2 * s_panda_joint3;
    let t8 = s_panda_joint2 * c_panda_joint3;
    let t9 = s_panda_joint2 * s_panda_joint3;
    let t10 = t4 * c_panda_joint4 + t1 * s_panda_joint4;
    let t11 = t1 * c_panda_joint4 - t4 * s_panda_joint4;
    let t12 = t6 * c_panda_joint4 + t3 * s_panda_joint4;
    let t13 = t3 * c_panda_joint4 - t6 * s_panda_joint4;
    let t14 = c_panda_joint2 * s_panda_joint4 - t8 * c_panda_joint4;
    let t15 = t8 * s_panda_joint4 + c_panda_joint2 * c_panda_joint4;
    let t16 = t10 * c_panda_joint5 + t5 * s_panda_joint5;
    let t17 = t5 * c_panda_joint5 - t10 * s_panda_joint5;
    let t18 = t12 * c_panda_joint5 + t7 * s_panda_joint5;
    let t19 = t7 * c_panda_joint5 - t12 * s_panda_joint5;
    let t20 = t14 * c_panda_joint5 + t9 * s_panda_joint5;
    let t21 = t9 * c_panda_joint5 - t14 * s_panda_joint5;
    let t22 = t11 * c_panda_joint6 - t16 * s_panda_joint6;
    let t23 = t13 * c_panda_joint6 - t18 * s_panda_joint6;
    let t24 = t15 * c_panda_joint6 - t20 * s_panda_joint6;
    let t25 = num(0.088) * (t16 * c_panda_joint6 + t11 * s_panda_joint6) - num(0.107) * t22;
    let t26 = num(0.088) * (t18 * c_panda_joint6 + t13 * s_panda_joint6) - num(0.107) * t23;
    let t27 = num(0.088) * (t20 * c_panda_joint6 + t15 * s_panda_joint6) - num(0.107) * t24;
    let t28 = num(0.384) * t11 - num(0.0825) * t10 + t25;
    let t29 = num(0.384) * t13 - num(0.0825) * t12 + t26;
    let t30 = num(0.384) * t15 - num(0.0825) * t14 + t27;
    let t31 = num(0.0825) * t4 + t28;
    let t32 = num(0.0825) * t6 + t29;
    let t33 = t30 - num(0.0825) * t8;
    let t34 = num(0.316) * t1 + t31;
    let t35 = num(0.316) * t3 + t32;
    let t36 = num(0.316) * c_panda_joint2 + t33;
    let zero = num(0.0);
    constrained_statics::__private::math::matrix([
        [
            -t35,
            c_panda_joint1 * t36,
            t3 * t33 - c_panda_joint2 * t32,
            t9 * t29 - t7 * t30,
            t13 * t27 - t15 * t26,
            t21 * t26 - t19 * t27,
            zero,
            zero,
        ],
        [
            t34,
            s_panda_joint1 * t36,
            c_panda_joint2 * t31 - t1 * t33,
            t5 * t30 - t9 * t28,
            t15 * t25 - t11 * t27,
            t17 * t27 - t21 * t25,
            zero,
            zero,
        ],
        [
            zero,
            -s_panda_joint1 * t35 - c_panda_joint1 * t34,
            t1 * t32 - t3 * t31,
            t7 * t28 - t5 * t29,
            t11 * t26 - t13 * t25,
            t19 * t25 - t17 * t26,
            zero,
            zero,
        ],
        [zero, -s_panda_joint1, t1, -t5, t11, -t17, -t22, zero],
        [zero, c_panda_joint1, t3, -t7, t13, -t19, -t23, zero],
        [num(1.0), zero, c_panda_joint2, -t9, t15, -t21, -t24, zero],
    ])
}
