//! One probe of the compiler: AVX-512F's intrinsics are stable from Rust 1.89, above the
//! workspace's minimum (1.85), so the kernel's 8-lane run-time path (`math/simd/x86/avx512.rs`)
//! is compiled only by compilers that have them (`cfg(statics_avx512)`).

fn main() {
    println!("cargo::rustc-check-cfg=cfg(statics_avx512)");
    if autocfg::new().probe_rustc_version(1, 89) {
        println!("cargo::rustc-cfg=statics_avx512");
    }
}
