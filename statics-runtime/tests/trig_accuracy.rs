//! Accuracy of the SIMD `sin_cos` kernel (`math::sin_cos_simd`, what `math::sin_cos_array`
//! runs with AVX) against a double-double reference, over |x| ≤ `TRIG_KERNEL_BOUND`, and the
//! determinism of both (on any build).
//!
//! CI evaluates 10⁶ arguments; `STATICS_TRIG_ARGS=100000000 cargo test --release -p
//! statics-runtime --test trig_accuracy -- --nocapture` runs the 10⁸ of `docs/performance.md`.
//! Both print the largest error in ulps.

use statics_runtime::math::{
    self, sin_cos_array, sin_cos_build_lanes, sin_cos_simd, TRIG_KERNEL_BOUND,
};

/// A double-double number `hi + lo`, |lo| ≤ ulp(hi)/2.
#[derive(Clone, Copy, Debug)]
struct Dd {
    hi: f64,
    lo: f64,
}

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    let lo = (a - (s - bb)) + (b - bb);
    Dd { hi: s, lo }
}

fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

/// `a · b` exactly (the correctly rounded fused multiply-add of std is exact here).
fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd {
        hi: p,
        lo: a.mul_add(b, -p),
    }
}

impl Dd {
    fn from(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.hi, o.hi);
        let t = two_sum(self.lo, o.lo);
        let s = quick_two_sum(s.hi, s.lo + t.hi);
        quick_two_sum(s.hi, s.lo + t.lo)
    }
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
    fn mul(self, o: Dd) -> Dd {
        let p = two_prod(self.hi, o.hi);
        quick_two_sum(p.hi, p.lo + (self.hi * o.lo + self.lo * o.hi))
    }
    fn div_f64(self, b: f64) -> Dd {
        let q1 = self.hi / b;
        let p = two_prod(q1, b);
        let r = two_sum(self.hi, -p.hi);
        let q2 = (r.hi + (r.lo - p.lo + self.lo)) / b;
        quick_two_sum(q1, q2)
    }
}

// π/2 in three parts of 33 bits and a tail (fdlibm's `pio2_1`, `pio2_2`, `pio2_3`, `pio2_3t`):
// `k · part` is exact for the k of |x| ≤ 10⁴ (k < 2¹³), so the reduced argument is accurate
// to about k · 10⁻³¹.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487111665e-21;
const PIO2_3T: f64 = 8.4784276603689e-32;

/// `(sin x, cos x)` in double-double: `x − k·π/2` in double-double, then Taylor series to
/// well below 10⁻³² (|r| ≤ π/4 + a little: 30 terms).
fn reference(x: f64) -> (Dd, Dd) {
    let k = (x / core::f64::consts::FRAC_PI_2).round();
    let mut r = Dd::from(x).add(two_prod(k, PIO2_1).neg());
    r = r.add(two_prod(k, PIO2_2).neg());
    r = r.add(two_prod(k, PIO2_3).neg());
    r = r.add(Dd::from(-k * PIO2_3T));
    let r2 = r.mul(r);
    // sin r = Σ (−1)ⁿ r²ⁿ⁺¹/(2n+1)!, cos r = Σ (−1)ⁿ r²ⁿ/(2n)!
    let (mut s, mut ts) = (r, r);
    let (mut c, mut tc) = (Dd::from(1.0), Dd::from(1.0));
    for n in 1..=15 {
        let n = n as f64;
        ts = ts.mul(r2).div_f64(-(2.0 * n) * (2.0 * n + 1.0));
        tc = tc.mul(r2).div_f64(-(2.0 * n - 1.0) * (2.0 * n));
        s = s.add(ts);
        c = c.add(tc);
    }
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, s.neg()),
        2 => (s.neg(), c.neg()),
        _ => (c.neg(), s),
    }
}

/// The unit in the last place of an f64 of the reference's magnitude.
fn ulp(v: f64) -> f64 {
    let a = v.abs();
    if a < f64::MIN_POSITIVE {
        return f64::from_bits(1);
    }
    let exponent = a.to_bits() & 0x7ff0_0000_0000_0000;
    f64::from_bits(exponent) * f64::EPSILON
}

/// |computed − reference| in ulps of the reference.
fn ulps(computed: f64, exact: Dd) -> f64 {
    let d = two_sum(computed, -exact.hi);
    ((d.hi + (d.lo - exact.lo)) / ulp(exact.hi)).abs()
}

/// SplitMix64: the same arguments on every run.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [−1, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// Arguments: a quarter uniform on |x| ≤ bound, a quarter uniform on |x| ≤ π (joint angles), a
/// quarter log-uniform from 10⁻⁸ to the bound, and a quarter within 64 ulps of a multiple of
/// π/2 (where the reduction loses most: the result's relative error is largest there).
fn argument(rng: &mut SplitMix, i: u64) -> f64 {
    let u = rng.unit();
    match i % 4 {
        0 => u * TRIG_KERNEL_BOUND,
        1 => u * core::f64::consts::PI,
        2 => u.signum() * 10f64.powf(-8.0 + 12.0 * u.abs()),
        _ => {
            let k = (u * TRIG_KERNEL_BOUND / core::f64::consts::FRAC_PI_2).round();
            let near = k * core::f64::consts::FRAC_PI_2;
            let step = (rng.next() % 129) as i64 - 64;
            let x = f64::from_bits((near.abs().to_bits() as i64 + step).max(0) as u64);
            x.copysign(near)
                .clamp(-TRIG_KERNEL_BOUND, TRIG_KERNEL_BOUND)
        }
    }
}

/// A kernel on arrays of `M` angles.
type KernelOf<const M: usize> = fn([f64; M]) -> ([f64; M], [f64; M]);

/// A run of [`max_error`] on some number of arguments: the worst (ulps, argument) of sine and
/// cosine.
type MaxError = fn(u64) -> [(f64, f64); 2];

/// The largest error in ulps of sine and cosine of `kernel` over `n` arguments (in arrays of
/// `M`), with its argument.
fn max_error<const M: usize>(n: u64, kernel: KernelOf<M>) -> [(f64, f64); 2] {
    let mut rng = SplitMix(0x5eed_0016);
    let mut worst = [(0.0f64, 0.0f64); 2];
    let mut i = 0;
    while i < n {
        let x: [f64; M] = core::array::from_fn(|j| argument(&mut rng, i + j as u64));
        let (s, c) = kernel(x);
        for j in 0..M {
            let (rs, rc) = reference(x[j]);
            for (w, e) in worst.iter_mut().zip([ulps(s[j], rs), ulps(c[j], rc)]) {
                if e > w.0 {
                    *w = (e, x[j]);
                }
            }
        }
        i += M as u64;
    }
    worst
}

/// Both variants of the kernel: `sin_cos_simd` runs the fused one (FMA) on a machine or build
/// that has FMA, and `sin_cos_build_lanes` the build's own lanes, unfused on a build without
/// FMA (the default x86-64 build). `sin_cos_simd` twice: in arrays of 4 (one quad) and of 8
/// (one AVX-512 vector where the build or the machine has AVX-512F, two quads elsewhere).
#[test]
fn the_kernel_is_within_one_ulp_of_a_double_double_reference() {
    let n: u64 = std::env::var("STATICS_TRIG_ARGS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1_000_000);
    let runs: [(&str, MaxError); 3] = [
        ("sin_cos_simd, arrays of 4", |n| {
            max_error::<4>(n, sin_cos_simd)
        }),
        ("sin_cos_simd, arrays of 8", |n| {
            max_error::<8>(n, sin_cos_simd)
        }),
        ("sin_cos_build_lanes, arrays of 4", |n| {
            max_error::<4>(n, sin_cos_build_lanes)
        }),
    ];
    for (name, run) in runs {
        let [(es, xs), (ec, xc)] = run(n);
        println!(
            "{name}, {n} arguments, |x| <= {TRIG_KERNEL_BOUND}: max error sin {es:.3} ulp \
             (x = {xs:e}), cos {ec:.3} ulp (x = {xc:e})"
        );
        assert!(
            es <= 1.0 && ec <= 1.0,
            "{name}: sin {es} ulp at {xs}, cos {ec} ulp at {xc}"
        );
    }
}

#[test]
fn the_reference_agrees_with_libm() {
    // The reference itself, against glibc (< 1 ulp): a wrong reference would fail here too.
    let mut rng = SplitMix(7);
    for i in 0..10_000 {
        let x = argument(&mut rng, i);
        let (s, c) = reference(x);
        assert!(ulps(x.sin(), s) < 1.0, "sin {x}");
        assert!(ulps(x.cos(), c) < 1.0, "cos {x}");
    }
}

/// Asserts that `$f` gives the angle `$x` the bits `($s, $c)` in every position of arrays of
/// 2, 3, 4 and 5.
macro_rules! same_bits_in_every_position {
    ($f:ident, $x:expr, $s:expr, $c:expr) => {{
        let x: f64 = $x;
        let (s2, c2) = $f([1.0f64, x]);
        let (s3, c3) = $f([x, 1.0, 2.0]);
        let (s5, c5) = $f([0.1, 0.2, 0.3, 0.4, x]);
        let (s4, c4) = $f([0.1, 0.2, x, 0.4]);
        for (a, b) in [
            (s2[1], c2[1]),
            (s3[0], c3[0]),
            (s5[4], c5[4]),
            (s4[2], c4[2]),
        ] {
            assert_eq!(
                (a.to_bits(), b.to_bits()),
                ($s.to_bits(), $c.to_bits()),
                "{x}"
            );
        }
    }};
}

#[test]
fn an_angle_gets_the_same_bits_in_any_lane_array_or_function() {
    let xs: [f64; 9] = [
        0.3,
        -1.2,
        2.9,
        1.0e3,
        -7.5,
        0.0,
        core::f64::consts::FRAC_PI_2,
        -3.0e-9,
        9999.0,
    ];
    let (s9, c9) = sin_cos_array(xs);
    for (i, &x) in xs.iter().enumerate() {
        let (s, c) = math::sin_cos(x);
        assert_eq!(
            (s.to_bits(), c.to_bits()),
            (s9[i].to_bits(), c9[i].to_bits()),
            "{x}"
        );
        assert_eq!(math::sin(x).to_bits(), s.to_bits());
        assert_eq!(math::cos(x).to_bits(), c.to_bits());
        // Every position of an array of 2, 3, 4 and 5 (the f64x2 and f64x4 paths).
        same_bits_in_every_position!(sin_cos_array, x, s, c);
        // The kernel itself (what `sin_cos_array` runs with AVX), on any build.
        let ([ks], [kc]) = sin_cos_simd([x]);
        same_bits_in_every_position!(sin_cos_simd, x, ks, kc);
        if math::SIMD_TRIG {
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (ks.to_bits(), kc.to_bits()),
                "{x}"
            );
        }
    }
}

/// `f` gives `x` libm's bits in every position of an array of `M` angles.
fn libm_at_every_position<const M: usize>(name: &str, f: KernelOf<M>, x: f64) {
    for at in 0..M {
        let mut a: [f64; M] = core::array::from_fn(|i| 0.1 * (i + 1) as f64);
        a[at] = x;
        let (s, c) = f(a);
        assert_eq!(
            (s[at].to_bits(), c[at].to_bits()),
            (x.sin().to_bits(), x.cos().to_bits()),
            "{name} at {at} of {M}: {x}"
        );
    }
}

/// Beyond the bound libm answers, through `sin_cos_array` (libm on the default build anyway)
/// and through the kernel itself (`sin_cos_simd`, `kernel::sin_cos_array`), in every position
/// of arrays of 2 and 5 angles (the 2- and 4-lane paths).
#[test]
fn beyond_the_bound_and_for_non_finite_arguments_libm_answers() {
    macro_rules! libm_at_every_position {
        ($f:path, $x:expr) => {{
            libm_at_every_position::<2>(stringify!($f), $f, $x);
            libm_at_every_position::<5>(stringify!($f), $f, $x);
        }};
    }
    for x in [1.0e4 + 0.5, -2.0e5, 1.0e300, f64::MAX] {
        libm_at_every_position!(sin_cos_array, x);
        libm_at_every_position!(sin_cos_simd, x);
        libm_at_every_position!(math::kernel::sin_cos_array, x);
    }
    for f in [sin_cos_array, sin_cos_simd, math::kernel::sin_cos_array] {
        let (s, c) = f([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
        assert!(s.iter().chain(&c).all(|v| v.is_nan()));
    }
}

#[test]
fn f32_goes_through_the_f64_kernel() {
    // f32: the f64 kernel rounded, so within an ulp of f32 of libm's f64 value rounded.
    let mut rng = SplitMix(3);
    for i in 0..100_000 {
        let x = argument(&mut rng, i) as f32;
        let ([s], [c]) = sin_cos_array([x]);
        let (rs, rc) = (f64::from(x).sin() as f32, f64::from(x).cos() as f32);
        assert!(
            (s - rs).abs() <= f32::EPSILON * rs.abs().max(f32::MIN_POSITIVE),
            "sin {x}"
        );
        assert!(
            (c - rc).abs() <= f32::EPSILON * rc.abs().max(f32::MIN_POSITIVE),
            "cos {x}"
        );
    }
}
