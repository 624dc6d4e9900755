//! Roots as eigenvalues of the balanced companion matrix
//! (Parlett–Reinsch balancing, then faer's dense eigenvalues): the crate's
//! one companion-matrix root finder, both the fallback of
//! [`Poly::roots`](crate::Poly::roots) (on coefficients its caller already
//! scaled) and the method of [`RootMethod::Companion`] and the public
//! [`Poly::companion_roots`] (eigenvalues of the scaled polynomial,
//! residual-checked Newton steps; realness and conjugate pairs by the
//! clustering rule).

use std::borrow::Cow;

use super::polish::newton_polish;
use super::scale::solve_windows;
use super::{C64, RootMethod, RootOptions};
use crate::coeff::Tol;
use crate::error::PolyError;
use crate::poly::{Poly, Var};

/// Parlett–Reinsch balancing (radix 2, no permutation) of a dense matrix
/// stored row-major, in place: `D^-1 A D` with `D` diagonal powers of two,
/// which leaves the eigenvalues exactly unchanged.
pub(super) fn balance<T: Copy + std::ops::MulAssign<f64>>(
    m: &mut [T],
    n: usize,
    abs: impl Fn(T) -> f64,
) {
    let radix = 2.0;
    let mut done = false;
    let mut sweeps = 0;
    while !done && sweeps < 100 {
        done = true;
        sweeps += 1;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += abs(m[j * n + i]);
                    r += abs(m[i * n + j]);
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / radix;
            while c < g {
                f *= radix;
                c *= radix * radix;
            }
            g = r * radix;
            while c > g {
                f /= radix;
                c /= radix * radix;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                let gi = 1.0 / f;
                for j in 0..n {
                    m[i * n + j] *= gi;
                    m[j * n + i] *= f;
                }
            }
        }
    }
}

/// Eigenvalues of the balanced companion matrix of `Σ a_k x^k` (`a` of
/// length at least 2, `a_n ≠ 0`); `real` when every `a_k` is real.
pub(super) fn companion_eigenvalues(a: &[C64], real: bool) -> Result<Vec<C64>, PolyError> {
    let n = a.len() - 1;
    let lead = a[n];
    let fail = |_| PolyError::NoConvergence { what: "companion eigenvalues" };
    if real {
        let mut m = vec![0.0f64; n * n];
        for j in 0..n {
            m[j] = -(a[n - 1 - j] / lead).re;
        }
        for i in 1..n {
            m[i * n + i - 1] = 1.0;
        }
        balance(&mut m, n, f64::abs);
        let mat = faer::Mat::<f64>::from_fn(n, n, |i, j| m[i * n + j]);
        let ev = mat.eigenvalues().map_err(fail)?;
        Ok(ev.into_iter().map(|c| C64::new(c.re, c.im)).collect())
    } else {
        let mut m = vec![C64::new(0.0, 0.0); n * n];
        for j in 0..n {
            m[j] = -(a[n - 1 - j] / lead);
        }
        for i in 1..n {
            m[i * n + i - 1] = C64::new(1.0, 0.0);
        }
        balance(&mut m, n, |c: C64| c.norm());
        let mat = faer::Mat::<faer::c64>::from_fn(n, n, |i, j| {
            let c = m[i * n + j];
            faer::c64::new(c.re, c.im)
        });
        let ev = mat.eigenvalues().map_err(fail)?;
        Ok(ev.into_iter().map(|c| C64::new(c.re, c.im)).collect())
    }
}

impl Poly<f64> {
    /// Every root of the polynomial as an eigenvalue of its companion matrix,
    /// each listed once per multiplicity (no grouping): roots at zero first,
    /// counted exactly from the zero low coefficients, then the others in
    /// the order the eigenvalue solver gives them.
    ///
    /// # Method
    /// The variable and the coefficients are scaled by powers of two
    /// (exactly) from the Newton polygon of the coefficient moduli, as
    /// [`Poly::roots`] scales them, so that the roots of the scaled
    /// polynomial have moduli near 1 and no coefficient overflows (roots of
    /// moduli too far apart for one scale, `1e-300` beside `1e150`, are
    /// split off and solved on their own scale). The companion matrix of
    /// the scaled polynomial is balanced (Parlett–Reinsch, radix 2, which
    /// leaves the eigenvalues exactly unchanged) and its eigenvalues come
    /// from faer's dense real Schur decomposition (for degree 2 from the
    /// closed form of the quadratic, the same eigenvalues). Each eigenvalue
    /// then takes up to eight Newton steps, each kept only if it lowers
    /// `|p(x)|` evaluated by compensated Horner
    /// ([`eval_compensated`](super::eval_compensated), as accurate as Horner
    /// in twice the working precision, so the test still decides where plain
    /// Horner's residual is rounding noise); a step that changes nothing ends
    /// the polishing of that root. Which roots are real and which are
    /// conjugate pairs is then decided by the crate's one clustering rule
    /// (its conjugate pairing and its real-axis test, whose radius comes from
    /// the running error bound of Horner's rule at the root; see the module
    /// [`roots`](super)), and the roots are made exactly real or exactly
    /// conjugate accordingly. That decision is a floating-point judgement.
    ///
    /// This is the method of [`RootMethod::Companion`](super::RootMethod::Companion)
    /// in [`Poly::roots_with`], there followed by its clustering. It costs
    /// `O(n³)`; the Aberth iteration of [`Poly::roots`] costs `O(n²)` per
    /// sweep. The continuous poles of `c2d`'s residue method use it: a
    /// rounded double pole splits least under its residual-checked steps.
    ///
    /// # Accuracy
    /// The eigenvalues of the balanced companion matrix are those of a
    /// matrix within a small multiple of `ε ‖C‖` (backward stable Schur
    /// decomposition); the compensated Newton steps then bring a simple root
    /// to a relative forward error of about `ε (1 + κ ε)`, `κ` its condition
    /// number `Σ|a_k||x|^k / (|x| |p'(x)|)`: within an ulp or so of the
    /// exact root of the stored coefficients when `κ ε` is small (checked
    /// against 50-digit mpmath roots in the tests). A root of multiplicity
    /// `m` is only determined to about `ε^(1/m)`: see
    /// [`Poly::roots_exact_multiplicity`] for multiplicities decided exactly.
    /// A root below the normal range (`|x| < 2^-1022`) is rounded to the
    /// subnormal grid, so its relative error grows to half a unit of `2^-1074`
    /// over `|x|`.
    ///
    /// # Errors
    /// [`PolyError::ConstantPolynomial`] for the zero polynomial,
    /// [`PolyError::NotFinite`] for a NaN or infinite coefficient,
    /// [`PolyError::RootOutOfRange`] if a root's modulus is beyond `f64`,
    /// [`PolyError::NoConvergence`] if the eigenvalue iteration fails.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// // s (s^2 + 2s + 5): a root at 0 (exactly), and -1 ± 2j.
    /// let p = Poly::from_descending([1.0, 2.0, 5.0, 0.0]);
    /// let r = p.companion_roots().unwrap();
    /// assert_eq!(r.len(), 3);
    /// assert_eq!(r[0], zplane_poly::Complex64::new(0.0, 0.0));
    /// assert_eq!(r[1], r[2].conj());
    /// assert!((r[1].re + 1.0).abs() < 1e-15 && (r[1].im.abs() - 2.0).abs() < 1e-15);
    /// ```
    pub fn companion_roots(&self) -> Result<Vec<C64>, PolyError> {
        let p = checked_in_z(self)?;
        let c = p.coeffs();
        let k = c.iter().take_while(|&&a| a == 0.0).count();
        let mut out = vec![C64::new(0.0, 0.0); k];
        out.extend(simple_roots(&c[k..], RootMethod::Companion)?);
        Ok(out)
    }
}

/// The polynomial in `z` whose roots are asked for (for input in `z^-1`, the
/// reversed polynomial, copied only then), checked to be finite and not
/// zero: the common entry of [`Poly::companion_roots`] and
/// [`Poly::roots_exact_multiplicity`].
pub(super) fn checked_in_z(p: &Poly<f64>) -> Result<Cow<'_, Poly<f64>>, PolyError> {
    let p = if p.var() == Var::ZInv { Cow::Owned(p.in_z()) } else { Cow::Borrowed(p) };
    if p.coeffs().iter().any(|a| !a.is_finite()) {
        return Err(PolyError::NotFinite);
    }
    if p.is_zero() {
        return Err(PolyError::ConstantPolynomial);
    }
    Ok(p)
}

/// The roots of the real `Σ c_k x^k` (ascending, finite, `c_0 ≠ 0` unless
/// `c` is empty) as simple roots by `method`, each listed once per
/// multiplicity, in the solver's order: the scaled solve of
/// [`Poly::roots_with`] with grouping off and unsorted, so realness and
/// conjugate pairs are the clustering rule's (the common core of
/// [`Poly::companion_roots`] and [`Poly::roots_exact_multiplicity`]).
pub(super) fn simple_roots(c: &[f64], method: RootMethod) -> Result<Vec<C64>, PolyError> {
    if c.len() <= 1 {
        return Ok(Vec::new());
    }
    let opts = RootOptions { method, cluster: Tol::exact(), ..RootOptions::default() };
    let a: Vec<(C64, i64)> = c.iter().map(|&x| (C64::new(x, 0.0), 0)).collect();
    let mut roots = Vec::with_capacity(c.len() - 1);
    for r in solve_windows(&a, true, &opts)? {
        roots.extend(std::iter::repeat_n(r.value, r.multiplicity));
    }
    Ok(roots)
}

/// The roots of `Σ a_k u^k` (scaled as [`solve_unit`](super::solve_unit)
/// takes them, degree at least 2) as the companion method computes them
/// before polishing: for a real quadratic in closed form, otherwise the
/// eigenvalues of the balanced companion matrix.
pub(super) fn companion_start(a: &[C64], real: bool) -> Result<Vec<C64>, PolyError> {
    match quadratic_eigenvalues(a, real) {
        Some(r) => Ok(r.to_vec()),
        None => companion_eigenvalues(a, real),
    }
}

/// The eigenvalues of the 2 × 2 companion matrix of the real
/// `b_2 u^2 + b_1 u + b_0` (`b` ascending, length 3, `real`) in closed
/// form, where the discriminant is finite; `None` otherwise (and for other
/// degrees). Real roots as `q = -(b_1 + sign(b_1) √d)/2`, `q / b_2` and
/// `b_0/q` (no cancellation between `b_1` and `√d`), complex ones as
/// `(-b_1 ± j √(-d))/(2 b_2)`, exact conjugates. These are the roots of the
/// same polynomial as the dense eigenvalue solve, at a fraction of its
/// cost, and the same Newton steps follow.
fn quadratic_eigenvalues(b: &[C64], real: bool) -> Option<[C64; 2]> {
    if b.len() != 3 || !real {
        return None;
    }
    let (b0, b1, b2) = (b[0].re, b[1].re, b[2].re);
    let d = b1 * b1 - 4.0 * b0 * b2;
    if !d.is_finite() {
        return None;
    }
    if d >= 0.0 {
        let q = -0.5 * (b1 + d.sqrt().copysign(b1));
        if q == 0.0 {
            return None;
        }
        Some([C64::new(q / b2, 0.0), C64::new(b0 / q, 0.0)])
    } else {
        let (re, im) = (-0.5 * b1 / b2, 0.5 * (-d).sqrt() / b2.abs());
        Some([C64::new(re, im), C64::new(re, -im)])
    }
}

/// Up to [`POLISH_STEPS`] Newton corrections of `z` as a root of `Σ a_k x^k`,
/// each by [`newton_polish`] (compensated evaluation, so the residual
/// decides below Horner's rounding level; a step is kept only where it
/// lowers the residual), stopping when one changes nothing: the polish of
/// the companion method.
pub(super) fn polish(a: &[C64], mut z: C64) -> C64 {
    for _ in 0..POLISH_STEPS {
        let z1 = newton_polish(a, z);
        if z1 == z {
            break;
        }
        z = z1;
    }
    z
}

/// The most Newton corrections [`polish`] takes per root. An
/// eigenvalue of a well-separated root has a relative error of a small
/// multiple of `ε`, which one or two steps remove (the next changes
/// nothing and ends the loop); a root within `√ε` of another starts at an
/// error of its distance to the other and converges linearly (halving)
/// until Newton's quadratic phase, which `(s + 1)^2 - 2^-52` reached
/// within eight steps.
const POLISH_STEPS: usize = 8;
