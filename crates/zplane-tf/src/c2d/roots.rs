//! Continuous poles (and zeros) with multiplicities, for the residue method.
//!
//! Roots at `s = 0` are counted exactly (low zero coefficients). The other
//! roots are the eigenvalues of the companion matrix of the monic polynomial
//! in a scaled variable `s = σ u` (σ the geometric mean of the root moduli,
//! `|a_0/a_n|^(1/n)`), polished by Newton steps on the original polynomial
//! that are kept only when they reduce the residual.
//!
//! Multiplicities are exact where the input decides them: when two computed
//! roots are cluster candidates (the clustering rule of `zplane-poly`), the square-free decomposition (Yun) is run in
//! exact arithmetic on the exact binary values of the coefficients, and each
//! square-free factor is solved on its own. Roots that are merely close are
//! then kept as simple roots.

use faer::Mat;
use num_complex::Complex64;
use zplane_poly::coeff::{f64_to_q, q_to_f64};
use zplane_poly::roots::{CLUSTER_TOL, has_cluster_candidates};
use zplane_poly::{Poly, Q, RootOptions, Tol};

use super::C2dError;

/// The roots of `p` with multiplicities: zero roots first (exact count), then
/// the others.
pub(crate) fn roots_with_mult(p: &Poly<f64>) -> Result<Vec<(Complex64, usize)>, C2dError> {
    with_mult(p, simple_roots)
}

/// [`roots_with_mult`] with `solve` finding the simple roots of the part
/// without zero roots; clusters are decided exactly as there.
fn with_mult(
    p: &Poly<f64>,
    solve: fn(&Poly<f64>) -> Result<Vec<Complex64>, C2dError>,
) -> Result<Vec<(Complex64, usize)>, C2dError> {
    if p.coeffs().iter().any(|a| !a.is_finite()) {
        return Err(C2dError::NotFinite { what: "polynomial coefficient" });
    }
    let (v, rest) = p.strip_zero_roots();
    let mut out = Vec::new();
    if v > 0 {
        out.push((Complex64::new(0.0, 0.0), v));
    }
    if rest.degree().unwrap_or(0) == 0 {
        return Ok(out);
    }
    let simple = solve(&rest)?;
    if !has_cluster(&simple) {
        out.extend(simple.into_iter().map(|r| (r, 1)));
        return Ok(out);
    }
    // Close roots: let exact arithmetic decide whether they are repeated.
    let exact: Option<Vec<Q>> = rest.coeffs().iter().map(|&a| f64_to_q(a)).collect();
    let Some(exact) = exact else {
        return Err(C2dError::NotFinite { what: "polynomial coefficient" });
    };
    let pq = Poly::from_ascending(exact);
    let sf = pq.square_free();
    if sf.len() == 1 && sf[0].1 == 1 {
        out.extend(simple.into_iter().map(|r| (r, 1)));
        return Ok(out);
    }
    for (f, m) in sf {
        let fp = f.map(q_to_f64);
        for r in solve(&fp)? {
            out.push((r, m));
        }
    }
    Ok(out)
}

/// Whether two roots are candidates for one repeated root under the
/// clustering rule of `zplane-poly` (relative distance below
/// [`CLUSTER_TOL`]`.rel`): a root of multiplicity `m` computed in floating
/// point splits by about `ε^(1/m)`, so closer roots may be one repeated root,
/// which the exact test then decides.
fn has_cluster(r: &[Complex64]) -> bool {
    has_cluster_candidates(r, CLUSTER_TOL)
}

/// All roots of a polynomial with non-zero constant term, as simple roots.
pub(crate) fn simple_roots(p: &Poly<f64>) -> Result<Vec<Complex64>, C2dError> {
    let n = p.degree().unwrap_or(0);
    if n == 0 {
        return Ok(Vec::new());
    }
    let c = p.coeffs();
    let lead = c[n];
    if n == 1 {
        return Ok(vec![Complex64::new(-c[0] / lead, 0.0)]);
    }
    let sigma = if c[0] != 0.0 { (c[0] / lead).abs().powf(1.0 / n as f64) } else { 1.0 };
    let sigma = if sigma.is_finite() && sigma > 0.0 { sigma } else { 1.0 };
    // Monic coefficients in u = s/σ: b_k = a_k σ^k / (a_n σ^n).
    let b: Vec<f64> = (0..n).map(|k| c[k] / lead * sigma.powi(k as i32 - n as i32)).collect();
    // Companion matrix with the coefficients in the last row.
    let comp = Mat::from_fn(n, n, |i, j| {
        if i + 1 == j {
            1.0
        } else if i == n - 1 {
            -b[j]
        } else {
            0.0
        }
    });
    let eig = comp.eigenvalues().map_err(|_| {
        C2dError::Poly(zplane_poly::PolyError::NoConvergence {
            what: "companion eigenvalue iteration",
        })
    })?;
    let pc = p.to_complex_poly();
    let dpc = pc.derivative();
    let mut roots: Vec<Complex64> = eig.into_iter().map(|u| u * sigma).collect();
    for r in &mut roots {
        for _ in 0..3 {
            let f = pc.eval(r);
            let d = dpc.eval(r);
            if d.norm() == 0.0 {
                break;
            }
            let cand = *r - f / d;
            if pc.eval(&cand).norm() < f.norm() {
                *r = cand;
            } else {
                break;
            }
        }
    }
    // Real polynomials: snap tiny imaginary parts and pair conjugates exactly.
    pair_conjugates(&mut roots);
    Ok(roots)
}

/// Makes a real polynomial's roots exactly conjugate-symmetric: roots whose
/// imaginary part is within rounding of zero become real, and each complex
/// root is paired with the conjugate of its nearest partner.
fn pair_conjugates(roots: &mut [Complex64]) {
    let n = roots.len();
    let mut used = vec![false; n];
    for i in 0..n {
        if used[i] {
            continue;
        }
        let r = roots[i];
        if r.im.abs() <= 1e-13 * r.norm() {
            roots[i] = Complex64::new(r.re, 0.0);
            used[i] = true;
            continue;
        }
        let mut best: Option<(usize, f64)> = None;
        for j in (i + 1)..n {
            if !used[j] && roots[j].im * r.im < 0.0 {
                let d = (roots[j] - r.conj()).norm_sqr();
                if best.is_none_or(|(_, bd)| d < bd) {
                    best = Some((j, d));
                }
            }
        }
        used[i] = true;
        if let Some((j, _)) = best {
            used[j] = true;
            let avg = (r + roots[j].conj()) * 0.5;
            roots[i] = avg;
            roots[j] = avg.conj();
        }
    }
}

/// The zeros of a discrete numerator with multiplicities: as
/// [`roots_with_mult`], but the roots of each factor come from the
/// Aberth–Ehrlich solver of `zplane-poly` (O(n²) per sweep, polished, no
/// grouping) instead of a dense companion eigenvalue problem — a degree-30
/// ZOH numerator costs a fraction of the time. The continuous poles keep the
/// companion path, whose residual-checked Newton steps split a rounded
/// double pole least (the residue method divides by that split).
pub(crate) fn zeros_with_mult(p: &Poly<f64>) -> Result<Vec<(Complex64, usize)>, C2dError> {
    with_mult(p, aberth_simple_roots)
}

/// All roots of a polynomial with non-zero constant term as simple roots, by
/// Aberth–Ehrlich with cluster grouping off.
fn aberth_simple_roots(p: &Poly<f64>) -> Result<Vec<Complex64>, C2dError> {
    let n = p.degree().unwrap_or(0);
    if n == 0 {
        return Ok(Vec::new());
    }
    let c = p.coeffs();
    if n == 1 {
        return Ok(vec![Complex64::new(-c[0] / c[1], 0.0)]);
    }
    let opts = RootOptions { cluster: Tol::exact(), ..RootOptions::default() };
    let mut roots: Vec<Complex64> = Vec::with_capacity(n);
    for r in p.roots_with(&opts)? {
        roots.extend(std::iter::repeat_n(r.value, r.multiplicity));
    }
    pair_conjugates(&mut roots);
    Ok(roots)
}

/// The roots of `p` with multiplicities as numerically verified clusters
/// (the poly crate's default grouping: a cluster counts as one multiple root
/// only if its refined centroid is a root of `p^(m-1)` to rounding level).
/// For rounded coefficients of a repeated root, where the exact test of
/// [`roots_with_mult`] sees distinct roots: the discrete poles of `d2c`.
pub(crate) fn clustered_roots(p: &Poly<f64>) -> Result<Vec<(Complex64, usize)>, C2dError> {
    if p.coeffs().iter().any(|a| !a.is_finite()) {
        return Err(C2dError::NotFinite { what: "polynomial coefficient" });
    }
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    Ok(p.roots()?.into_iter().map(|r| (r.value, r.multiplicity)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_roots_are_found_exactly() {
        // (s + 1)^2 (s + 2) s = s^4 + 4 s^3 + 5 s^2 + 2 s
        let p = Poly::from_descending([1.0, 4.0, 5.0, 2.0, 0.0]);
        let r = roots_with_mult(&p).unwrap();
        assert_eq!(r.len(), 3);
        assert_eq!(r[0].1, 1);
        assert!(r[0].0.norm() == 0.0);
        let m2 = r.iter().find(|x| x.1 == 2).unwrap();
        assert!((m2.0 - Complex64::new(-1.0, 0.0)).norm() < 1e-14);
        let m1 = r.iter().find(|x| x.1 == 1 && x.0.norm() > 0.0).unwrap();
        assert!((m1.0 - Complex64::new(-2.0, 0.0)).norm() < 1e-14);
    }

    #[test]
    fn complex_pair_is_conjugate_exactly() {
        // s^2 + 2 s + 5: roots -1 ± 2j
        let p = Poly::from_descending([1.0, 2.0, 5.0]);
        let r = simple_roots(&p).unwrap();
        assert_eq!(r[0], r[1].conj());
        assert!((r[0].re + 1.0).abs() < 1e-14 && (r[0].im.abs() - 2.0).abs() < 1e-14);
    }
}
