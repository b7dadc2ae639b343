//! SymPy's straight-line code (`statics-bench/src/sympy_panda.rs`, written by
//! `statics-bench/sympy/gen_panda_cse.py` from the URDF, independently of the derive) against
//! the derive's `gravity_torque` and `frame_jacobian(panda_hand_tcp)` of the same file, on
//! random configurations within the joint limits: two derivations of the same statics checked
//! against each other, and the baseline of the `sympy_cse` bench checked before it is timed.

use constrained_statics::nalgebra::SVector;
use statics_bench::panda::Panda;
use statics_bench::sympy_panda::{
    gravity_torque_sympy, gravity_torque_sympy_default, hand_tcp_jacobian_sympy,
    hand_tcp_jacobian_sympy_default, JOINT_LIMITS, JOINT_NAMES, OPERATION_COUNTS, URDF_SHA256,
};
use statics_reference::SplitMix64;

/// Relative tolerance: the largest entry of the difference over the largest entry of the
/// derive's value (or 1, for a value near zero).
const TOLERANCE: f64 = 1e-12;
const CONFIGURATIONS: usize = 1000;

/// SHA-256 (FIPS 180-4), to check that the generated file is the one of the URDF in the tree.
fn sha256(data: &[u8]) -> String {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2,
    ];
    let mut h: [u32; 8] = [
        0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab,
        0x5be0cd19,
    ];
    let mut msg = data.to_vec();
    msg.push(0x80);
    while msg.len() % 64 != 56 {
        msg.push(0);
    }
    msg.extend_from_slice(&((data.len() as u64) * 8).to_be_bytes());
    for block in msg.chunks_exact(64) {
        let mut w = [0u32; 64];
        for (i, word) in block.chunks_exact(4).enumerate() {
            w[i] = u32::from_be_bytes([word[0], word[1], word[2], word[3]]);
        }
        for i in 16..64 {
            let s0 = w[i - 15].rotate_right(7) ^ w[i - 15].rotate_right(18) ^ (w[i - 15] >> 3);
            let s1 = w[i - 2].rotate_right(17) ^ w[i - 2].rotate_right(19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16]
                .wrapping_add(s0)
                .wrapping_add(w[i - 7])
                .wrapping_add(s1);
        }
        let [mut a, mut b, mut c, mut d, mut e, mut f, mut g, mut hh] = h;
        for i in 0..64 {
            let s1 = e.rotate_right(6) ^ e.rotate_right(11) ^ e.rotate_right(25);
            let ch = (e & f) ^ (!e & g);
            let t1 = hh
                .wrapping_add(s1)
                .wrapping_add(ch)
                .wrapping_add(K[i])
                .wrapping_add(w[i]);
            let s0 = a.rotate_right(2) ^ a.rotate_right(13) ^ a.rotate_right(22);
            let maj = (a & b) ^ (a & c) ^ (b & c);
            let t2 = s0.wrapping_add(maj);
            (hh, g, f, e, d, c, b, a) = (g, f, e, d.wrapping_add(t1), c, b, a, t1.wrapping_add(t2));
        }
        for (x, y) in h.iter_mut().zip([a, b, c, d, e, f, g, hh]) {
            *x = x.wrapping_add(y);
        }
    }
    h.iter().map(|x| format!("{x:08x}")).collect()
}

#[test]
fn sha256_is_right() {
    assert_eq!(
        sha256(b"abc"),
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    );
    assert_eq!(
        sha256(&[b'a'; 1000]),
        "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3"
    );
}

#[test]
fn generated_from_the_urdf_in_the_tree() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/robots/panda.urdf");
    let bytes = std::fs::read(path).expect("tests/robots/panda.urdf");
    assert_eq!(
        sha256(&bytes),
        URDF_SHA256,
        "panda.urdf changed: run python3 statics-bench/sympy/gen_panda_cse.py"
    );
}

#[test]
fn same_coordinates_and_limits_as_the_derive() {
    assert_eq!(JOINT_NAMES, Panda::JOINT_NAMES);
    for (i, (lower, upper)) in JOINT_LIMITS.iter().enumerate() {
        assert_eq!(*lower, Panda::JOINT_LIMITS[i].lower, "{}", JOINT_NAMES[i]);
        assert_eq!(*upper, Panda::JOINT_LIMITS[i].upper, "{}", JOINT_NAMES[i]);
    }
}

/// `max |a − b| / max(max |a|, 1)` over the entries.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    let diff = a
        .iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    diff / scale
}

#[test]
fn sympy_equals_the_derive_on_random_configurations() {
    let tcp = Panda::frame("panda_hand_tcp").expect("the Panda has a TCP");
    let mut rng = SplitMix64::new(16);
    let (mut worst_g, mut worst_j) = (0.0_f64, 0.0_f64);
    for k in 0..CONFIGURATIONS {
        let q = SVector::<f64, 8>::from_fn(|i, _| {
            let (lower, upper) = JOINT_LIMITS[i];
            rng.uniform(lower, upper)
        });
        let g = Panda.gravity_torque(&q);
        let j = Panda.frame_jacobian(tcp, &q);
        for (name, gs) in [
            ("basic", gravity_torque_sympy(&q)),
            ("default", gravity_torque_sympy_default(&q)),
        ] {
            let e = relative(g.as_slice(), gs.as_slice());
            assert!(
                e <= TOLERANCE,
                "g, cse {name}, configuration {k}: relative {e:.2e}\nq = {q:?}\nderive {g:?}\nsympy {gs:?}"
            );
            worst_g = worst_g.max(e);
        }
        for (name, js) in [
            ("basic", hand_tcp_jacobian_sympy(&q)),
            ("default", hand_tcp_jacobian_sympy_default(&q)),
        ] {
            let e = relative(j.as_slice(), js.as_slice());
            assert!(
                e <= TOLERANCE,
                "J, cse {name}, configuration {k}: relative {e:.2e}\nq = {q:?}\nderive {j}\nsympy {js}"
            );
            worst_j = worst_j.max(e);
        }
    }
    println!(
        "{CONFIGURATIONS} configurations: worst relative difference g {worst_g:.2e}, J {worst_j:.2e}"
    );
}

/// The operation counts §8 of `docs/performance.md` states are those of the derive and of the
/// checked-in SymPy file (a change to either fails here until the table says the new figures).
#[test]
fn operation_counts_in_the_docs_are_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/performance.md");
    let text = std::fs::read_to_string(path).expect("docs/performance.md");
    let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
    let derive = |name: &str| {
        Panda::OPERATION_COUNTS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, o)| *o)
            .expect("an operation count")
    };
    let sympy = |name: &str| {
        let (_, temporaries, ops) = OPERATION_COUNTS
            .iter()
            .find(|(n, _, _)| *n == name)
            .expect("a SymPy operation count");
        let op = |k: &str| ops.iter().find(|(o, _)| *o == k).map_or(0, |(_, n)| *n);
        let arithmetic = op("ADD") + op("SUB") + op("MUL") + op("NEG") + op("DIV");
        format!(
            "{arithmetic} ({} add, {} sub, {} mul, {} neg) + {} sin + {} cos; {temporaries} temporaries",
            op("ADD"),
            op("SUB"),
            op("MUL"),
            op("NEG"),
            op("SIN"),
            op("COS")
        )
    };
    for (label, ours, theirs) in [
        ("`g`", "gravity_torque", "gravity_torque_sympy"),
        (
            "hand-TCP `J`",
            "frame_jacobian(panda_hand_tcp)",
            "hand_tcp_jacobian_sympy",
        ),
    ] {
        let o = derive(ours);
        let row = format!(
            "| {label} | **{}** arithmetic ({} add, {} mul, {} neg) + {} `sin_cos` | {} | {} |",
            o.arithmetic(),
            o.adds,
            o.muls,
            o.negs,
            o.sin_cos,
            sympy(theirs),
            sympy(&format!("{theirs}_default"))
        );
        assert!(
            flat.contains(&row),
            "docs/performance.md §8 must state the current counts: `{row}`"
        );
    }
}
