//! The matrix exponential by scaling and squaring with Padé approximants.
//!
//! Method: Higham, "The scaling and squaring method for the matrix exponential
//! revisited", SIAM J. Matrix Anal. Appl. 26 (2005), Algorithm 2.3. The 1-norm
//! of `A` picks the lowest Padé degree `m ∈ {3, 5, 7, 9, 13}` whose backward
//! error bound `θ_m` (Table 2.3 of the paper) covers it; above `θ_13` the matrix
//! is scaled by `2^-s` so that `‖A/2^s‖₁ ≤ θ_13`, the [13/13] approximant is
//! formed, and the result is squared `s` times. The approximant
//! `r_m(A) = q_m(A)⁻¹ p_m(A)` is evaluated as `(V - U)⁻¹ (V + U)` with `U`
//! the odd and `V` the even part, by one LU solve with partial pivoting.
//!
//! In exact arithmetic the backward error is at most the unit roundoff; stiff
//! matrices (large norm) cost one squaring per doubling of the norm.

use faer::Mat;
use faer::linalg::solvers::Solve;

use super::C2dError;

/// Padé coefficients `b_0 … b_m` of degree 3, 5, 7, 9 (Higham 2005, eq. 2.4).
const B3: [f64; 4] = [120.0, 60.0, 12.0, 1.0];
const B5: [f64; 6] = [30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0];
const B7: [f64; 8] =
    [17_297_280.0, 8_648_640.0, 1_995_840.0, 277_200.0, 25200.0, 1512.0, 56.0, 1.0];
const B9: [f64; 10] = [
    17_643_225_600.0,
    8_821_612_800.0,
    2_075_673_600.0,
    302_702_400.0,
    30_270_240.0,
    2_162_160.0,
    110_880.0,
    3960.0,
    90.0,
    1.0,
];
/// Degree-13 coefficients; the two largest exceed 2^53, so they are given as
/// integers and rounded once to the nearest double (as every implementation does).
const B13_INT: [u64; 14] = [
    64_764_752_532_480_000,
    32_382_376_266_240_000,
    7_771_770_303_897_600,
    1_187_353_796_428_800,
    129_060_195_264_000,
    10_559_470_521_600,
    670_442_572_800,
    33_522_128_640,
    1_323_241_920,
    40_840_800,
    960_960,
    16380,
    182,
    1,
];
/// Backward-error thresholds θ_m for m = 3, 5, 7, 9, 13 (Higham 2005, Table 2.3).
const THETA: [f64; 5] = [
    1.495_585_217_958_292e-2,
    2.539_398_330_063_23e-1,
    9.504_178_996_162_932e-1,
    2.097_847_961_257_068,
    5.371_920_351_148_152,
];

/// The operator 1-norm `max_j Σ_i |a_ij|`.
fn norm1(a: &Mat<f64>) -> f64 {
    (0..a.ncols()).map(|j| (0..a.nrows()).map(|i| a[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// `Σ c_k M_k + c_I I` for square matrices of one size.
fn lin(n: usize, terms: &[(f64, &Mat<f64>)], identity: f64) -> Mat<f64> {
    Mat::from_fn(n, n, |i, j| {
        let mut s = if i == j { identity } else { 0.0 };
        for (c, m) in terms {
            s += c * m[(i, j)];
        }
        s
    })
}

/// The matrix exponential `e^A` of a square real matrix.
///
/// # Errors
/// [`C2dError::NotSquare`] when `a` is not square and
/// [`C2dError::NotFinite`] when an entry is NaN or infinite.
///
/// # Accuracy
/// Backward stable in the sense of Higham (2005): the computed value is
/// `e^(A + ΔA)` with `‖ΔA‖ ≲ u ‖A‖` in exact arithmetic, rounding in the
/// squaring phase aside. For normal matrices the relative error is a small
/// multiple of the unit roundoff.
///
/// # Examples
/// ```
/// use faer::Mat;
/// use zplane_tf::c2d::expm;
/// // e^[[0, 1], [0, 0]] = [[1, 1], [0, 1]] (a nilpotent matrix).
/// let a = Mat::from_fn(2, 2, |i, j| if i == 0 && j == 1 { 1.0 } else { 0.0 });
/// let e = expm(&a).unwrap();
/// assert!((e[(0, 1)] - 1.0).abs() < 1e-15 && (e[(1, 1)] - 1.0).abs() < 1e-15);
/// ```
///
/// # References
/// N. J. Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005, Algorithm 2.3.
pub fn expm(a: &Mat<f64>) -> Result<Mat<f64>, C2dError> {
    let n = a.nrows();
    if a.ncols() != n {
        return Err(C2dError::NotSquare { rows: n, cols: a.ncols() });
    }
    if (0..n).any(|i| (0..n).any(|j| !a[(i, j)].is_finite())) {
        return Err(C2dError::NotFinite { what: "matrix entry" });
    }
    if n == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    let a1 = norm1(a);
    let a2 = a * a;
    for (k, b) in [&B3[..], &B5[..], &B7[..], &B9[..]].iter().enumerate() {
        if a1 <= THETA[k] {
            return Ok(pade_low(a, &a2, b));
        }
    }
    // Scale so that ‖A/2^s‖₁ ≤ θ_13.
    let s = ((a1 / THETA[4]).log2().ceil()).max(0.0) as i32;
    let scale = 2f64.powi(-s);
    let a = lin(n, &[(scale, a)], 0.0);
    let a2 = lin(n, &[(scale * scale, &a2)], 0.0);
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let b: Vec<f64> = B13_INT.iter().map(|&x| x as f64).collect();
    let u_inner = lin(n, &[(b[13], &a6), (b[11], &a4), (b[9], &a2)], 0.0);
    let u_sum = &a6 * &u_inner;
    let u_sum = lin(n, &[(1.0, &u_sum), (b[7], &a6), (b[5], &a4), (b[3], &a2)], b[1]);
    let u = &a * &u_sum;
    let v_inner = lin(n, &[(b[12], &a6), (b[10], &a4), (b[8], &a2)], 0.0);
    let v = &a6 * &v_inner;
    let v = lin(n, &[(1.0, &v), (b[6], &a6), (b[4], &a4), (b[2], &a2)], b[0]);
    let mut r = solve_pade(&u, &v);
    for _ in 0..s {
        r = &r * &r;
    }
    Ok(r)
}

/// The [m/m] approximant for m ≤ 9: `U = A Σ b_{2k+1} A^{2k}`, `V = Σ b_{2k} A^{2k}`.
fn pade_low(a: &Mat<f64>, a2: &Mat<f64>, b: &[f64]) -> Mat<f64> {
    let n = a.nrows();
    let mut pows = vec![Mat::<f64>::identity(n, n), a2.clone()];
    while 2 * pows.len() < b.len() {
        let next = pows.last().map(|p| p * a2).unwrap_or_else(|| Mat::identity(n, n));
        pows.push(next);
    }
    let odd: Vec<(f64, &Mat<f64>)> = pows
        .iter()
        .enumerate()
        .filter(|(k, _)| 2 * k + 1 < b.len())
        .map(|(k, p)| (b[2 * k + 1], p))
        .collect();
    let even: Vec<(f64, &Mat<f64>)> = pows
        .iter()
        .enumerate()
        .filter(|(k, _)| 2 * k < b.len())
        .map(|(k, p)| (b[2 * k], p))
        .collect();
    let u_sum = lin(n, &odd, 0.0);
    let u = a * &u_sum;
    let v = lin(n, &even, 0.0);
    solve_pade(&u, &v)
}

/// `(V - U)⁻¹ (V + U)`.
fn solve_pade(u: &Mat<f64>, v: &Mat<f64>) -> Mat<f64> {
    let n = u.nrows();
    let p = lin(n, &[(1.0, v), (1.0, u)], 0.0);
    let q = lin(n, &[(1.0, v), (-1.0, u)], 0.0);
    q.partial_piv_lu().solve(&p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_abs_diff(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
        let mut m = 0.0f64;
        for i in 0..a.nrows() {
            for j in 0..a.ncols() {
                m = m.max((a[(i, j)] - b[(i, j)]).abs());
            }
        }
        m
    }

    #[test]
    fn diagonal_matrix_of_every_norm_range() {
        // e^diag(d) = diag(e^d): exercises m = 3 … 13 and the squaring phase.
        for d in [1e-3, 0.1, 0.5, 1.5, 3.0, 20.0, -50.0, 300.0] {
            let a = Mat::from_fn(2, 2, |i, j| if i == j { d * (i as f64 + 1.0) } else { 0.0 });
            let e = expm(&a).unwrap();
            for i in 0..2 {
                let want = (d * (i as f64 + 1.0)).exp();
                assert!(
                    (e[(i, i)] - want).abs() <= 1e-13 * want,
                    "d = {d}: {} vs {want}",
                    e[(i, i)]
                );
            }
        }
    }

    #[test]
    fn rotation_generator_gives_cos_sin() {
        // e^[[0, w], [-w, 0]] = [[cos w, sin w], [-sin w, cos w]].
        for w in [0.01, 1.0, 7.0, 100.0] {
            let a = Mat::from_fn(2, 2, |i, j| match (i, j) {
                (0, 1) => w,
                (1, 0) => -w,
                _ => 0.0,
            });
            let e = expm(&a).unwrap();
            let want = Mat::from_fn(2, 2, |i, j| match (i, j) {
                (0, 1) => w.sin(),
                (1, 0) => -w.sin(),
                _ => w.cos(),
            });
            assert!(max_abs_diff(&e, &want) < 1e-12 * w.max(1.0), "w = {w}");
        }
    }

    #[test]
    fn jordan_block_gives_t_e_t() {
        // e^[[p, 1], [0, p]] = e^p [[1, 1], [0, 1]].
        for p in [-0.3, -8.0, 2.0] {
            let a = Mat::from_fn(2, 2, |i, j| {
                if i == j {
                    p
                } else if j == i + 1 {
                    1.0
                } else {
                    0.0
                }
            });
            let e = expm(&a).unwrap();
            assert!((e[(0, 1)] - p.exp()).abs() < 1e-13 * p.exp().max(1.0));
            assert!(e[(1, 0)].abs() < 1e-15);
        }
    }

    #[test]
    fn errors_on_bad_input() {
        let a = Mat::<f64>::zeros(2, 3);
        assert!(matches!(expm(&a), Err(C2dError::NotSquare { rows: 2, cols: 3 })));
        let a = Mat::from_fn(1, 1, |_, _| f64::NAN);
        assert!(matches!(expm(&a), Err(C2dError::NotFinite { .. })));
    }
}
