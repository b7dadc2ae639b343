//! Hand-written robots (exact derivatives written out) shared by the solver tests, and checks of
//! those derivatives against finite differences.

pub mod chain;
pub mod fd;
pub mod robots;
pub mod stable;

#[allow(unused_imports)]
pub use robots::*;

/// A small deterministic generator (xorshift64*) for random test matrices.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in `[-1, 1)`.
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}
