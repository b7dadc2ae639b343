//! The fixed-size Jacobi SVD against nalgebra's dynamic SVD.

#[allow(dead_code)]
mod support;

use nalgebra::{DMatrix, SMatrix};
use statics_runtime::solve::{svd, SolveError};
use support::Rng;

/// Random `R × C` matrix of rank at most `rank` (product of random factors).
fn random<const R: usize, const C: usize>(rng: &mut Rng, rank: usize) -> SMatrix<f64, R, C> {
    let mut a = SMatrix::<f64, R, C>::zeros();
    for _ in 0..rank {
        let x = SMatrix::<f64, R, 1>::from_fn(|_, _| rng.next());
        let y = SMatrix::<f64, 1, C>::from_fn(|_, _| rng.next());
        a += x * y * (1.0 + 3.0 * rng.next().abs());
    }
    a
}

/// nalgebra's dynamic SVD, or (when that fails to reproduce `A`: nalgebra issue #1172, seen on
/// rank-deficient matrices) nalgebra's SVD of `Aᵀ` transposed back. Panics if neither is exact.
fn trusted_reference(dm: &DMatrix<f64>) -> nalgebra::SVD<f64, nalgebra::Dyn, nalgebra::Dyn> {
    let scale = dm.amax().max(1e-300);
    let direct = dm.clone().svd(true, true);
    let err = (direct.clone().recompose().unwrap() - dm).amax();
    if err <= 1e-12 * scale {
        return direct;
    }
    let t = dm.transpose().svd(true, true);
    let err_t = (t.clone().recompose().unwrap() - dm.transpose()).amax();
    assert!(err_t <= 1e-12 * scale, "nalgebra SVD inexact both ways");
    nalgebra::SVD {
        u: t.v_t.map(|v| v.transpose()),
        v_t: t.u.map(|u| u.transpose()),
        singular_values: t.singular_values,
    }
}

fn check<const R: usize, const C: usize>(a: &SMatrix<f64, R, C>, expected_rank: usize) {
    let d = svd(a).expect("svd");
    let scale = a.amax().max(1e-300);
    // Orthogonality of the full factors.
    assert!((d.u.transpose() * d.u - SMatrix::<f64, R, R>::identity()).amax() < 1e-13);
    assert!((d.v.transpose() * d.v - SMatrix::<f64, C, C>::identity()).amax() < 1e-13);
    // Reconstruction and pairing A vⱼ = σⱼ uⱼ.
    assert!((d.recompose() - a).amax() < 1e-13 * scale);
    for j in 0..C {
        let av = a * d.v.column(j);
        let expect = if j < R {
            d.u.column(j) * d.singular_values[j]
        } else {
            av * 0.0
        };
        assert!(
            (av - expect).amax() < 1e-13 * scale,
            "pairing of column {j}"
        );
    }
    // Decreasing, and zero past min(R, C).
    for j in 1..C {
        assert!(d.singular_values[j] <= d.singular_values[j - 1]);
    }
    for j in d.len()..C {
        assert_eq!(d.singular_values[j], 0.0);
    }
    // Against nalgebra's (thin) dynamic SVD.
    let dm = DMatrix::from_fn(R, C, |i, j| a[(i, j)]);
    let reference = trusted_reference(&dm);
    if scale > 1e-100 && scale < 1e100 {
        // Independent check: σⱼ² are the eigenvalues of AᵀA (or AAᵀ), up to ε σ_max².
        let gram = if R >= C {
            dm.transpose() * &dm
        } else {
            &dm * dm.transpose()
        };
        let mut eig: Vec<f64> = gram.symmetric_eigenvalues().iter().copied().collect();
        eig.sort_by(|x, y| y.partial_cmp(x).unwrap());
        for (j, e) in eig.iter().enumerate() {
            let s2 = d.singular_values[j] * d.singular_values[j];
            assert!(
                (s2 - e).abs() <= 1e-12 * scale * scale * 16.0,
                "σ{j}² {s2} vs λ {e}"
            );
        }
    }
    let mut sv: Vec<f64> = reference.singular_values.iter().copied().collect();
    sv.sort_by(|x, y| y.partial_cmp(x).unwrap());
    for (j, s) in sv.iter().enumerate() {
        assert!(
            (d.singular_values[j] - s).abs() < 1e-12 * scale,
            "{R}x{C} σ{j}: {} vs {s}",
            d.singular_values[j]
        );
    }
    let rank = d.rank(d.default_tolerance());
    assert_eq!(rank, expected_rank, "rank of {R}×{C}");
    let ref_rank = reference.rank(d.default_tolerance());
    assert_eq!(rank, ref_rank);
    // Nullspace and left nullspace.
    for j in rank..C {
        assert!((a * d.v.column(j)).amax() < 1e-12 * scale);
    }
    for j in rank..R {
        assert!((a.transpose() * d.u.column(j)).amax() < 1e-12 * scale);
    }
    // Same range projector as nalgebra's U.
    if rank > 0 {
        let u_ref = reference.u.as_ref().unwrap();
        let cols: Vec<usize> = {
            let mut idx: Vec<usize> = (0..reference.singular_values.len()).collect();
            idx.sort_by(|&x, &y| {
                reference.singular_values[y]
                    .partial_cmp(&reference.singular_values[x])
                    .unwrap()
            });
            idx.truncate(rank);
            idx
        };
        let ur = DMatrix::from_fn(R, rank, |i, j| u_ref[(i, cols[j])]);
        let p_ref = &ur * ur.transpose();
        let u1 = DMatrix::from_fn(R, rank, |i, j| d.u[(i, j)]);
        let p = &u1 * u1.transpose();
        assert!((p - p_ref).amax() < 1e-10);
    }
}

#[test]
fn square_tall_and_wide_full_rank() {
    let mut rng = Rng(0x1234_5678);
    for _ in 0..20 {
        check(&random::<3, 3>(&mut rng, 3), 3);
        check(&random::<5, 2>(&mut rng, 2), 2);
        check(&random::<2, 5>(&mut rng, 2), 2);
        check(&random::<6, 6>(&mut rng, 6), 6);
        check(&random::<1, 4>(&mut rng, 1), 1);
        check(&random::<4, 1>(&mut rng, 1), 1);
    }
}

#[test]
fn rank_deficient_matrices() {
    let mut rng = Rng(0xdead_beef);
    for _ in 0..20 {
        check(&random::<4, 4>(&mut rng, 2), 2);
        check(&random::<6, 3>(&mut rng, 1), 1);
        check(&random::<3, 7>(&mut rng, 2), 2);
        check(&random::<5, 5>(&mut rng, 4), 4);
        check(&random::<2, 3>(&mut rng, 1), 1);
    }
}

#[test]
fn zero_empty_and_graded_matrices() {
    check(&SMatrix::<f64, 3, 2>::zeros(), 0);
    check(&SMatrix::<f64, 2, 4>::zeros(), 0);
    let d = svd(&SMatrix::<f64, 3, 0>::zeros()).unwrap();
    assert_eq!(d.u, SMatrix::<f64, 3, 3>::identity());
    let d = svd(&SMatrix::<f64, 0, 2>::zeros()).unwrap();
    assert_eq!(d.v, SMatrix::<f64, 2, 2>::identity());
    // Widely graded singular values survive.
    let a = SMatrix::<f64, 3, 3>::from_diagonal(&nalgebra::Vector3::new(1e8, 1.0, 1e-6));
    let d = svd(&a).unwrap();
    assert!((d.singular_values[2] - 1e-6).abs() < 1e-20);
    check(&(a * 1e-150), 3);
    check(&(a * 1e150), 3);
}

/// A rank-2 matrix on which nalgebra 0.35's `svd` returns factors that do not reproduce it
/// (recomposition error 0.14, σ₀ off by 5e-3; nalgebra issue #1172). Ours is exact.
#[test]
fn matrix_where_nalgebra_svd_is_inexact() {
    let cols = [
        [
            0.7034441235026083,
            0.7934753649875195,
            1.2899856724543368,
            -0.1950729376983711,
        ],
        [
            -0.7827932434525087,
            0.9817138909621876,
            -2.064661807805928,
            -0.26587156984862936,
        ],
        [
            -1.0822112597689006,
            -0.8921879910371425,
            -2.0954236538045268,
            0.21502084607527577,
        ],
        [
            0.1193188584724108,
            2.3062149697619487,
            -0.5139172946975729,
            -0.59553135466878,
        ],
    ];
    let a = SMatrix::<f64, 4, 4>::from_fn(|i, j| cols[j][i]);
    let dm = DMatrix::from_fn(4, 4, |i, j| a[(i, j)]);
    let naive = dm.clone().svd(true, true).recompose().unwrap();
    let nalgebra_error = (naive - &dm).amax();
    check(&a, 2);
    let d = svd(&a).unwrap();
    assert!((d.recompose() - a).amax() < 1e-14 * 4.0);
    // Documented, not required: if nalgebra fixes this, the check above still holds.
    eprintln!("nalgebra 0.35 recomposition error on this matrix: {nalgebra_error:e}");
}

#[test]
fn non_finite_matrix_is_rejected() {
    let mut a = SMatrix::<f64, 2, 3>::zeros();
    a[(1, 2)] = f64::NAN;
    assert_eq!(
        svd(&a).unwrap_err(),
        SolveError::NonFiniteInput { what: "matrix" }
    );
}
