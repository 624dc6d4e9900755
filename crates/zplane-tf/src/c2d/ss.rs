//! State-space realizations and their discretization by the matrix exponential.
//!
//! The independent twin of the residue method: G(s) is realized in
//! controllable canonical form `(A, B, C, D)`, the augmented matrix
//! `[[A, B], [0, 0]] T` is exponentiated (Padé [13/13], see [`expm`]) to give
//! `Φ = e^{AT}` and `Γ = ∫_0^T e^{Aτ} dτ B` in one step (Van Loan 1978), and
//! the discrete transfer function is read back from determinants:
//!
//! ```text
//! den(z) = det(zI - Φ),   num(z) = det(zI - Φ + Γ C) - det(zI - Φ) + D det(zI - Φ)
//! ```
//!
//! (the SISO matrix determinant lemma), each polynomial interpolated from its
//! values at `n + 1` points on a circle by an inverse discrete Fourier
//! transform, which is well conditioned (unitary) for moderate orders. This is
//! the route of scipy and python-control; it is accurate for low orders and
//! loses the poles of high-order companion realizations, which is why [`c2d`](super::c2d)
//! maps poles exactly instead.
//!
//! # References
//! C. F. Van Loan, "Computing integrals involving the matrix exponential",
//! IEEE Trans. Automat. Control 23 (1978); foh: Franklin, Powell, Workman,
//! *Digital Control of Dynamic Systems*, 3rd ed., §6.3.

use faer::Mat;
use num_complex::Complex64;
use zplane_poly::Poly;

use super::error::check_period;
use super::expm::expm;
use super::{C2dError, C2dMethod};

/// A single-input single-output state-space model `x' = A x + B u`, `y = C x + D u`
/// (or its discrete twin `x[k+1] = Φ x[k] + Γ u[k]`).
///
/// # Examples
/// `x' = -x + u`, `y = 2x` is `G(s) = 2/(s + 1)`.
/// ```
/// use faer::Mat;
/// use zplane_tf::c2d::{StateSpace, ss_to_tf};
/// let m = |v: f64| Mat::from_fn(1, 1, |_, _| v);
/// let ss = StateSpace { a: m(-1.0), b: m(1.0), c: m(2.0), d: 0.0 };
/// let (n, d) = ss_to_tf(&ss);
/// assert!((n.coeff(0) - 2.0).abs() < 1e-14 && n.degree() == Some(0));
/// assert!((d.coeff(0) - 1.0).abs() < 1e-14 && d.coeff(1) == 1.0);
/// ```
#[derive(Debug, Clone)]
pub struct StateSpace {
    /// State matrix `n × n`.
    pub a: Mat<f64>,
    /// Input column `n × 1`.
    pub b: Mat<f64>,
    /// Output row `1 × n`.
    pub c: Mat<f64>,
    /// Direct feedthrough.
    pub d: f64,
}

impl StateSpace {
    /// The controllable canonical realization of a proper `num/den`.
    ///
    /// # Errors
    /// [`C2dError::ZeroDenominator`] and [`C2dError::Improper`] (reported for `zoh`).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::c2d::StateSpace;
    /// // 1/(s^2 + 3s + 2)
    /// let ss = StateSpace::from_tf(&Poly::constant(1.0), &Poly::from_descending([1.0, 3.0, 2.0])).unwrap();
    /// assert_eq!(ss.a[(1, 0)], -2.0);
    /// assert_eq!(ss.a[(1, 1)], -3.0);
    /// ```
    pub fn from_tf(num: &Poly<f64>, den: &Poly<f64>) -> Result<Self, C2dError> {
        let Some(n) = den.degree() else {
            return Err(C2dError::ZeroDenominator);
        };
        let nd = num.degree().unwrap_or(0);
        if nd > n && !num.is_zero() {
            return Err(C2dError::Improper {
                method: C2dMethod::Zoh,
                num_degree: nd,
                den_degree: n,
            });
        }
        let lc = den.leading_coeff();
        let a_k: Vec<f64> = den.coeffs().iter().map(|x| x / lc).collect();
        let b_k: Vec<f64> = (0..=n).map(|k| num.coeff(k) / lc).collect();
        // Direct term d = b_n; strictly proper remainder b_k - d a_k.
        let d = b_k[n];
        let a = Mat::from_fn(n, n, |i, j| {
            if i + 1 == j {
                1.0
            } else if i + 1 == n {
                -a_k[j]
            } else {
                0.0
            }
        });
        let b = Mat::from_fn(n, 1, |i, _| if i + 1 == n { 1.0 } else { 0.0 });
        let c = Mat::from_fn(1, n, |_, j| b_k[j] - d * a_k[j]);
        Ok(StateSpace { a, b, c, d })
    }

    fn n(&self) -> usize {
        self.a.nrows()
    }

    /// The series connection `next ∘ self` (self's output drives next's input).
    fn series(&self, next: &StateSpace) -> StateSpace {
        let (n1, n2) = (self.n(), next.n());
        let a = Mat::from_fn(n1 + n2, n1 + n2, |i, j| match (i < n1, j < n1) {
            (true, true) => self.a[(i, j)],
            (true, false) => 0.0,
            (false, true) => next.b[(i - n1, 0)] * self.c[(0, j)],
            (false, false) => next.a[(i - n1, j - n1)],
        });
        let b = Mat::from_fn(n1 + n2, 1, |i, _| {
            if i < n1 { self.b[(i, 0)] } else { next.b[(i - n1, 0)] * self.d }
        });
        let c = Mat::from_fn(1, n1 + n2, |_, j| {
            if j < n1 { next.d * self.c[(0, j)] } else { next.c[(0, j - n1)] }
        });
        StateSpace { a, b, c, d: next.d * self.d }
    }

    /// A cascade realization from factors, `k ∏(s - z)/∏(s - p)`: first- and
    /// second-order sections (complex pairs as real quadratics), each in
    /// controllable form, in series. Its state matrix is block lower
    /// triangular with the poles on the diagonal blocks, which keeps the
    /// matrix exponential well conditioned where a companion matrix of the
    /// expanded denominator is not. Roots come with multiplicities; complex
    /// roots must come in conjugate pairs (only the one with positive
    /// imaginary part is used).
    pub(crate) fn cascade(
        k: f64,
        zeros: &[(Complex64, usize)],
        poles: &[(Complex64, usize)],
    ) -> StateSpace {
        // Section denominators (ascending, monic) and their numerator factors.
        let expand = |v: &[(Complex64, usize)]| -> (Vec<f64>, Vec<Complex64>) {
            let (mut re, mut cx) = (Vec::new(), Vec::new());
            for &(r, m) in v {
                for _ in 0..m {
                    if r.im == 0.0 {
                        re.push(r.re);
                    } else if r.im > 0.0 {
                        cx.push(r);
                    }
                }
            }
            (re, cx)
        };
        let (rp, cp) = expand(poles);
        let (rz, cz) = expand(zeros);
        let quad = |r: Complex64| vec![r.norm_sqr(), -2.0 * r.re, 1.0];
        let lin = |r: f64| vec![-r, 1.0];
        // (denominator, numerator) per section.
        let mut secs: Vec<(Poly<f64>, Poly<f64>)> =
            cp.iter().map(|&p| (Poly::from_ascending(quad(p)), Poly::one())).collect();
        let mut singles: Vec<Poly<f64>> =
            rp.iter().map(|&p| Poly::from_ascending(lin(p))).collect();
        for &z in &cz {
            let nz = Poly::from_ascending(quad(z));
            if let Some(sec) = secs.iter_mut().find(|(_, n)| n.degree() == Some(0)) {
                sec.1 = nz;
            } else if singles.len() >= 2 {
                let (a, b) = (singles.remove(0), singles.remove(0));
                secs.push((&a * &b, nz));
            }
        }
        let mut secs_all: Vec<(Poly<f64>, Poly<f64>)> = secs;
        secs_all.extend(singles.into_iter().map(|d| (d, Poly::one())));
        for &z in &rz {
            if let Some(sec) = secs_all.iter_mut().find(|(d, n)| n.degree() < d.degree()) {
                sec.1 = &sec.1 * &Poly::from_ascending(lin(z));
            }
        }
        let mut acc =
            StateSpace { a: Mat::zeros(0, 0), b: Mat::zeros(0, 1), c: Mat::zeros(1, 0), d: 1.0 };
        for (d, n) in &secs_all {
            // Sections are proper by construction; from_tf cannot fail here.
            if let Ok(sec) = StateSpace::from_tf(n, d) {
                acc = acc.series(&sec);
            }
        }
        acc.d *= k;
        for j in 0..acc.n() {
            acc.c[(0, j)] *= k;
        }
        acc
    }
}

/// The zero-order-hold matrices `(Φ, Γ)` of `x' = A x + B u`: the blocks of
/// `exp([[A, B], [0, 0]] T)`.
///
/// # Errors
/// [`C2dError::BadSamplePeriod`], [`C2dError::NotSquare`] and
/// [`C2dError::NotFinite`].
///
/// # Examples
/// The motor of seed 000 (golden `000.B1.zoh_Phi`): `Φ_11 = 0.880492433`.
/// ```
/// use faer::Mat;
/// use zplane_tf::c2d::zoh_matrices;
/// let (rp, lp, k, jm) = (2.6, 0.0043, 0.14, 0.015e-3);
/// let a = Mat::from_fn(2, 2, |i, j| [[-rp / lp, -k / lp], [k / jm, 0.0]][i][j]);
/// let b = Mat::from_fn(2, 1, |i, _| [1.0 / lp, 0.0][i]);
/// let (phi, _gamma) = zoh_matrices(&a, &b, 0.0002).unwrap();
/// assert!((phi[(0, 0)] - 0.880492433).abs() < 1e-9);
/// ```
pub fn zoh_matrices(a: &Mat<f64>, b: &Mat<f64>, t: f64) -> Result<(Mat<f64>, Mat<f64>), C2dError> {
    check_period(t)?;
    let n = a.nrows();
    if a.ncols() != n {
        return Err(C2dError::NotSquare { rows: n, cols: a.ncols() });
    }
    let m = b.ncols();
    let big = Mat::from_fn(n + m, n + m, |i, j| {
        if i < n && j < n {
            a[(i, j)] * t
        } else if i < n {
            b[(i, j - n)] * t
        } else {
            0.0
        }
    });
    let e = expm(&big)?;
    let phi = Mat::from_fn(n, n, |i, j| e[(i, j)]);
    let gamma = Mat::from_fn(n, m, |i, j| e[(i, n + j)]);
    Ok((phi, gamma))
}

/// Discretizes a state-space model: zoh (Van Loan), foh (triangle hold, the
/// augmented exponential of Franklin–Powell–Workman), or impulse (the
/// textbook's `Z{G}`, no factor T). Other methods are not state-space methods here.
///
/// # Errors
/// As [`zoh_matrices`]; [`C2dError::Unsupported`] for tustin and matched.
///
/// # Examples
/// `1/(s + 1)` at `T = 0.1`, by hand: zoh gives `Φ = e^{-T}`,
/// `Γ = 1 - e^{-T}`; impulse gives `Φ = e^{-T}`, `b = Φ B = e^{-T}` and
/// `d = C B = 1`, so `G(z) = 1 + e^{-T}/(z - e^{-T}) = z/(z - e^{-T})`, the
/// table's `Z{1/(s + 1)}`. `e^{-0.1} = 0.904837418035959573…` (mpmath).
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::c2d::{C2dMethod, StateSpace, c2d_ss};
/// let ss = StateSpace::from_tf(&Poly::one(), &Poly::from_descending([1.0, 1.0]))?;
/// let e = 0.904_837_418_035_959_6;
/// let zoh = c2d_ss(&ss, 0.1, C2dMethod::Zoh)?;
/// assert!((zoh.a[(0, 0)] - e).abs() < 1e-15 && (zoh.b[(0, 0)] * zoh.c[(0, 0)] - (1.0 - e)).abs() < 1e-15);
/// let imp = c2d_ss(&ss, 0.1, C2dMethod::Impulse)?;
/// assert!((imp.b[(0, 0)] * imp.c[(0, 0)] - e).abs() < 1e-15 && (imp.d - 1.0).abs() < 1e-15);
/// assert!(c2d_ss(&ss, 0.1, C2dMethod::Tustin).is_err());
/// # Ok::<(), zplane_tf::C2dError>(())
/// ```
pub fn c2d_ss(ss: &StateSpace, t: f64, method: C2dMethod) -> Result<StateSpace, C2dError> {
    check_period(t)?;
    let n = ss.n();
    match method {
        C2dMethod::Zoh => {
            let (phi, gamma) = zoh_matrices(&ss.a, &ss.b, t)?;
            Ok(StateSpace { a: phi, b: gamma, c: ss.c.clone(), d: ss.d })
        }
        C2dMethod::Impulse => {
            let phi = expm(&Mat::from_fn(n, n, |i, j| ss.a[(i, j)] * t))?;
            let b = &phi * &ss.b;
            let cb = (0..n).map(|i| ss.c[(0, i)] * ss.b[(i, 0)]).sum::<f64>();
            Ok(StateSpace { a: phi, b, c: ss.c.clone(), d: cb })
        }
        C2dMethod::Foh => {
            // exp([[A T, B T, 0], [0, 0, I], [0, 0, 0]]) = [[Φ, Γ1, Γ2], …]
            let big = Mat::from_fn(n + 2, n + 2, |i, j| {
                if i < n && j < n {
                    ss.a[(i, j)] * t
                } else if i < n && j == n {
                    ss.b[(i, 0)] * t
                } else if i == n && j == n + 1 {
                    1.0
                } else {
                    0.0
                }
            });
            let e = expm(&big)?;
            let phi = Mat::from_fn(n, n, |i, j| e[(i, j)]);
            let g1 = Mat::from_fn(n, 1, |i, _| e[(i, n)]);
            let g2 = Mat::from_fn(n, 1, |i, _| e[(i, n + 1)]);
            let pg2 = &phi * &g2;
            let b = Mat::from_fn(n, 1, |i, _| g1[(i, 0)] - g2[(i, 0)] + pg2[(i, 0)]);
            let d = ss.d + (0..n).map(|i| ss.c[(0, i)] * g2[(i, 0)]).sum::<f64>();
            Ok(StateSpace { a: phi, b, c: ss.c.clone(), d })
        }
        _ => Err(C2dError::Unsupported { method, reason: "not a state-space method here" }),
    }
}

/// Gaussian elimination with partial pivoting of a small complex matrix
/// `m` (row-major, `n × n`) in place: `m` becomes upper triangular and the
/// same row operations are applied to `rhs` (empty when there is no right
/// side). Returns `det(M)`, the signed product of the pivots, or `None`
/// (and stops) at an exactly zero pivot column: `M` is singular.
fn eliminate(m: &mut [Complex64], rhs: &mut [Complex64], n: usize) -> Option<Complex64> {
    let mut d = Complex64::new(1.0, 0.0);
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| m[i * n + k].norm().total_cmp(&m[j * n + k].norm()))
            .unwrap_or(k);
        if m[p * n + k].norm() == 0.0 {
            return None;
        }
        if p != k {
            for j in 0..n {
                m.swap(k * n + j, p * n + j);
            }
            if !rhs.is_empty() {
                rhs.swap(k, p);
            }
            d = -d;
        }
        let piv = m[k * n + k];
        d *= piv;
        for i in (k + 1)..n {
            let f = m[i * n + k] / piv;
            if f.norm() != 0.0 {
                for j in k..n {
                    let v = m[k * n + j];
                    m[i * n + j] -= f * v;
                }
                if !rhs.is_empty() {
                    let bk = rhs[k];
                    rhs[i] -= f * bk;
                }
            }
        }
    }
    Some(d)
}

/// `det(M)` of a small complex matrix (row-major) by [`eliminate`]
/// (exactly `0` for an exactly zero pivot column).
fn det(mut m: Vec<Complex64>, n: usize) -> Complex64 {
    eliminate(&mut m, &mut [], n).unwrap_or(Complex64::new(0.0, 0.0))
}

/// The diagonal blocks (start, size 1 or 2) when the state matrix is block
/// lower triangular with blocks of at most two (a cascade realization and
/// its matrix exponential, whose zeros above the blocks are exact zeros);
/// `None` otherwise.
fn diagonal_blocks(ss: &StateSpace) -> Option<Vec<(usize, usize)>> {
    let n = ss.n();
    for i in 0..n {
        for j in i + 2..n {
            if ss.a[(i, j)] != 0.0 {
                return None;
            }
        }
    }
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < n {
        if i + 1 < n && ss.a[(i, i + 1)] != 0.0 {
            if i + 2 < n && ss.a[(i + 1, i + 2)] != 0.0 {
                return None;
            }
            blocks.push((i, 2));
            i += 2;
        } else {
            blocks.push((i, 1));
            i += 1;
        }
    }
    Some(blocks)
}

/// Solves `M x = b` for a block lower triangular `M` (row-major, diagonal
/// blocks of one or two) by block forward substitution: `O(n²)`, the
/// backward-stable solve of a triangular system, and it keeps the structure
/// of a cascade (no row exchanges across blocks).
fn solve_block_lower(
    m: &[Complex64],
    mut b: Vec<Complex64>,
    n: usize,
    blocks: &[(usize, usize)],
) -> Option<Vec<Complex64>> {
    let zero = Complex64::new(0.0, 0.0);
    for &(s, size) in blocks {
        for i in s..s + size {
            let mut acc = b[i];
            for j in 0..s {
                acc -= m[i * n + j] * b[j];
            }
            b[i] = acc;
        }
        if size == 1 {
            let d = m[s * n + s];
            if d == zero {
                return None;
            }
            b[s] /= d;
        } else {
            // [p q; r t] x = [u; v] by Cramer's rule.
            let (p, q, r, t) =
                (m[s * n + s], m[s * n + s + 1], m[(s + 1) * n + s], m[(s + 1) * n + s + 1]);
            let det = p * t - q * r;
            if det == zero {
                return None;
            }
            let (u, v) = (b[s], b[s + 1]);
            b[s] = (u * t - q * v) / det;
            b[s + 1] = (p * v - r * u) / det;
        }
    }
    Some(b)
}

/// Solves `M x = b` for a small complex matrix (row-major) by [`eliminate`]
/// and back substitution; `None` when a pivot column is exactly zero.
fn solve(mut m: Vec<Complex64>, mut b: Vec<Complex64>, n: usize) -> Option<Vec<Complex64>> {
    eliminate(&mut m, &mut b, n)?;
    for k in (0..n).rev() {
        let mut acc = b[k];
        for j in (k + 1)..n {
            acc -= m[k * n + j] * b[j];
        }
        b[k] = acc / m[k * n + k];
    }
    Some(b)
}

/// The transfer function value `C (zI - A)^-1 B + D` at a complex point.
pub(crate) fn eval_ss(ss: &StateSpace, z: Complex64) -> Option<Complex64> {
    let n = ss.n();
    let mut m = vec![Complex64::new(0.0, 0.0); n * n];
    for i in 0..n {
        for j in 0..n {
            m[i * n + j] = Complex64::new(-ss.a[(i, j)], 0.0)
                + if i == j { z } else { Complex64::new(0.0, 0.0) };
        }
    }
    let b: Vec<Complex64> = (0..n).map(|i| Complex64::new(ss.b[(i, 0)], 0.0)).collect();
    let x = match diagonal_blocks(ss) {
        Some(blocks) => solve_block_lower(&m, b, n, &blocks)?,
        None => solve(m, b, n)?,
    };
    Some((0..n).map(|j| x[j] * ss.c[(0, j)]).sum::<Complex64>() + ss.d)
}

/// The numerator `N(z) = G(z) D(z)` of a discrete state-space model whose
/// denominator `D(z) = ∏ (z - q)^m` is known from its roots, interpolated from
/// values on the circle `|z| = ρ` (ρ above every root, so no point is a pole).
pub(crate) fn numerator_on_circle(
    ss: &StateSpace,
    roots: &[(Complex64, usize)],
    degree: usize,
) -> Option<Poly<f64>> {
    let rmax = roots.iter().map(|(r, _)| r.norm()).fold(1.0, f64::max);
    let rho = 1.25 * rmax;
    let mut ok = true;
    let p = interpolate_circle(degree, rho, |z| {
        let d = roots
            .iter()
            .fold(Complex64::new(1.0, 0.0), |acc, &(r, m)| acc * (z - r).powi(m as i32));
        match eval_ss(ss, z) {
            Some(g) => g * d,
            None => {
                ok = false;
                Complex64::new(0.0, 0.0)
            }
        }
    });
    ok.then_some(p)
}

/// The polynomial of degree ≤ n with values `f(z_k)` at `z_k = ρ e^{2πik/(n+1)}`.
fn interpolate_circle(n: usize, rho: f64, mut f: impl FnMut(Complex64) -> Complex64) -> Poly<f64> {
    let np = n + 1;
    let pts: Vec<Complex64> = (0..np)
        .map(|k| Complex64::from_polar(rho, 2.0 * std::f64::consts::PI * k as f64 / np as f64))
        .collect();
    let vals: Vec<Complex64> = pts.iter().map(|&z| f(z)).collect();
    let coeffs: Vec<f64> = (0..np)
        .map(|j| {
            let s: Complex64 = (0..np)
                .map(|k| {
                    vals[k]
                        * Complex64::from_polar(
                            1.0,
                            -2.0 * std::f64::consts::PI * (j * k) as f64 / np as f64,
                        )
                })
                .sum();
            (s / (np as f64 * rho.powi(j as i32))).re
        })
        .collect();
    Poly::from_ascending(coeffs)
}

/// The transfer function `num/den` (monic den) of a SISO state-space model,
/// by determinants interpolated on a circle (see the module docs).
///
/// # Examples
/// The canonical realization of `(2s + 1)/(s^2 + 3s + 2)` and back.
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::c2d::{StateSpace, ss_to_tf};
/// let (num, den) = (Poly::from_descending([2.0, 1.0]), Poly::from_descending([1.0, 3.0, 2.0]));
/// let (n, d) = ss_to_tf(&StateSpace::from_tf(&num, &den)?);
/// let close = |p: &Poly<f64>, q: &Poly<f64>| (0..3).all(|k| (p.coeff(k) - q.coeff(k)).abs() < 1e-13);
/// assert!(close(&n, &num) && close(&d, &den));
/// # Ok::<(), zplane_tf::C2dError>(())
/// ```
#[must_use]
pub fn ss_to_tf(ss: &StateSpace) -> (Poly<f64>, Poly<f64>) {
    let n = ss.n();
    if n == 0 {
        return (Poly::constant(ss.d), Poly::one());
    }
    let norm: f64 =
        (0..n).map(|i| (0..n).map(|j| ss.a[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max);
    let rho = norm.clamp(1e-3, 1e3);
    let zi_minus = |z: Complex64, with_bc: bool| -> Vec<Complex64> {
        let mut m = vec![Complex64::new(0.0, 0.0); n * n];
        for i in 0..n {
            for j in 0..n {
                let mut v = -ss.a[(i, j)];
                if with_bc {
                    v += ss.b[(i, 0)] * ss.c[(0, j)];
                }
                m[i * n + j] =
                    Complex64::new(v, 0.0) + if i == j { z } else { Complex64::new(0.0, 0.0) };
            }
        }
        m
    };
    let den = interpolate_circle(n, rho, |z| det(zi_minus(z, false), n));
    let num = interpolate_circle(n, rho, |z| {
        let d0 = det(zi_minus(z, false), n);
        det(zi_minus(z, true), n) - d0 + d0 * ss.d
    });
    // The denominator is monic by construction; make it exactly so.
    let mut dc = den.into_ascending();
    dc.truncate(n + 1);
    dc[n] = 1.0;
    (num, Poly::from_ascending(dc))
}

/// c2d through the state space: realize, discretize by [`expm`], read back.
/// The twin of [`c2d_parts`](super::c2d_parts) used to check it; accurate for
/// low orders only (the companion realization is ill-conditioned at high order).
///
/// # Errors
/// As [`StateSpace::from_tf`] and [`c2d_ss`].
///
/// # Examples
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::c2d::{c2d_via_expm, C2dMethod};
/// // Example 4.7.1: 2/(s + 1), T = 0.1 → 0.190325/(z - 0.904837)
/// let (n, d) = c2d_via_expm(&Poly::constant(2.0), &Poly::from_descending([1.0, 1.0]), 0.1, C2dMethod::Zoh).unwrap();
/// assert!((n.coeff(0) - 0.1903251639).abs() < 1e-9);
/// assert!((d.coeff(0) + 0.904837418).abs() < 1e-9);
/// ```
pub fn c2d_via_expm(
    num: &Poly<f64>,
    den: &Poly<f64>,
    t: f64,
    method: C2dMethod,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    let ss = StateSpace::from_tf(num, den)?;
    let dss = c2d_ss(&ss, t, method)?;
    Ok(ss_to_tf(&dss))
}
