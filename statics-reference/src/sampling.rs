//! Reproducible random configurations, without a dependency on a random-number crate.

use std::f64::consts::PI;

use crate::model::{JointType, RefRobot};

/// The SplitMix64 generator: tiny, deterministic for a given seed, good enough to draw
/// test configurations.
#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator with the given seed.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lower, upper)`.
    pub fn uniform(&mut self, lower: f64, upper: f64) -> f64 {
        lower + (upper - lower) * self.next_f64()
    }
}

impl RefRobot {
    /// A random configuration: each coordinate uniform within its joint limits, or in
    /// `[−π, π)` for rotational joints without limits and `[−0.5, 0.5)` for prismatic
    /// joints without limits.
    pub fn random_configuration(&self, rng: &mut SplitMix64) -> Vec<f64> {
        self.coordinates
            .iter()
            .map(|&j| {
                let joint = &self.joints[j];
                match (joint.limits, joint.joint_type) {
                    (Some((lower, upper)), _) if lower < upper => rng.uniform(lower, upper),
                    (_, JointType::Prismatic) => rng.uniform(-0.5, 0.5),
                    _ => rng.uniform(-PI, PI),
                }
            })
            .collect()
    }
}
