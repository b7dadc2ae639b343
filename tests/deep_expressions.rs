//! An expression 10,000 operators deep compiles (the derive reads, simplifies and emits it
//! without recursing once per level) and its compiled value and derivative are right.

use constrained_statics::nalgebra::Vector1;
use constrained_statics::ConstrainedStatics;

include!("deep/chain.rs");

#[test]
fn a_chain_ten_thousand_operators_deep_is_its_value() {
    assert_eq!(DEPTH, 10_000);
    let arm = DeepChain { l: 0.8, m: 1.5 };
    for k in 0..20 {
        // q1 in (−1.4, 1.4): tip.x = l cos q1 stays away from zero.
        let q = Vector1::new(-1.4 + 0.14 * f64::from(k) + 0.01);
        // q1 · (x / x)^5000 is q1; each of the 10,000 roundings is at most half an ulp.
        let phi = arm.constraints(&q)[0];
        assert!(
            (phi - q[0]).abs() <= 1e-11 * q[0].abs().max(1.0),
            "φ = {phi} at q = {}",
            q[0]
        );
        let jac = arm.constraint_jacobian(&q)[(0, 0)];
        assert!((jac - 1.0).abs() <= 1e-9, "∂φ/∂q1 = {jac} at q = {}", q[0]);
    }
}
