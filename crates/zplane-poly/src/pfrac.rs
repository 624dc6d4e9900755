//! Partial fractions of a rational function `N(x)/D(x)`.
//!
//! `N/D = P + Σ_i Σ_{j=1}^{m_i} A_{i,j} / (x - p_i)^j`, with `P` the
//! polynomial part (zero for a proper function), `p_i` the poles with
//! multiplicities `m_i`. An improper function is not an error: its polynomial
//! part is returned separately in `polynomial`.
//!
//! The coefficients at a pole `p` of multiplicity `m` are the first `m`
//! Taylor coefficients of `N(x) / D_p(x)` at `p`, where
//! `D(x) = (x - p)^m D_p(x)`: `A_{m-k} = [t^k] N(p + t) / D_p(p + t)`, computed
//! by a power-series division (no derivative formulas, no cancellation
//! between poles). Numerically `D_p(p + t)` is the product of
//! `(t + p - q)^{m_q}` over the other poles `q`.
//!
//! Over [`Q`], [`partial_fractions_exact`] gives the terms of every rational
//! pole exactly, and gathers the poles that are not rational into one exact
//! proper remainder `S/R` (`R` the product of the factors without rational
//! roots): the inverse Z-transform needs exact residues where poles are
//! rational. [`partial_fractions`] over [`Q`] uses it and also returns it.

use std::fmt;

use num_complex::Complex64;

use crate::coeff::{Coeff, FieldCoeff, Q, ToComplex, q_to_f64};
use crate::error::PolyError;
use crate::expr::{ComplexStyle, Expr, NumFormat};
use crate::poly::Poly;
use crate::roots::root_format;

type C64 = Complex64;

/// The terms `Σ_j coeffs[j-1] / (x - pole)^j` of one pole.
///
/// ```
/// use zplane_poly::{pfrac::partial_fractions, Poly};
/// // 1/(z - 3)^2 is one pole of multiplicity 2 with A_1 = 0, A_2 = 1.
/// let pf = partial_fractions(&Poly::constant(1.0), &Poly::from_roots(&[3.0, 3.0])).unwrap();
/// let t = &pf.terms[0];
/// assert_eq!((t.pole.re, t.multiplicity), (3.0, 2));
/// assert!(t.coeffs[0].norm() < 1e-9 && (t.coeffs[1].re - 1.0).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PoleTerms {
    /// The pole.
    pub pole: Complex64,
    /// Its multiplicity `m` (the length of `coeffs`).
    pub multiplicity: usize,
    /// `A_1, …, A_m`: the coefficient of `1/(x - pole)^j` is `coeffs[j - 1]`.
    pub coeffs: Vec<Complex64>,
}

/// The partial fraction expansion of `N/D` (numeric).
///
/// ```
/// use zplane_poly::{pfrac::partial_fractions, Poly};
/// // (z^2 + 1)/((z - 1)(z - 2)) = 1 + 5/(z - 2) - 2/(z - 1): residues
/// // (1 + 1)/(1 - 2) = -2 at 1 and (4 + 1)/(2 - 1) = 5 at 2.
/// let num = Poly::from_descending([1.0, 0.0, 1.0]);
/// let pf = partial_fractions(&num, &Poly::from_roots(&[1.0, 2.0])).unwrap();
/// assert_eq!(pf.polynomial.degree(), Some(0));
/// assert!((pf.polynomial.coeff(0).re - 1.0).abs() < 1e-12);
/// let at = |p: f64| pf.terms.iter().find(|t| (t.pole.re - p).abs() < 1e-9).unwrap().coeffs[0];
/// assert!((at(1.0).re + 2.0).abs() < 1e-9 && (at(2.0).re - 5.0).abs() < 1e-9);
/// // Float input has no exact expansion.
/// assert!(pf.exact.is_none());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PartialFractions {
    /// The polynomial part `P` (zero when `deg N < deg D`).
    pub polynomial: Poly<Complex64>,
    /// One entry per distinct pole, sorted as [`Poly::roots`] sorts.
    pub terms: Vec<PoleTerms>,
    /// For exact input ([`Q`]): the exact expansion, of which these terms are
    /// the numeric image.
    pub exact: Option<PartialFractionsExact>,
}

/// The terms `Σ_j coeffs[j-1] / (x - pole)^j` of one rational pole, exact.
///
/// ```
/// use zplane_poly::{pfrac::partial_fractions_exact, Poly, Q};
/// // (z + 1)/(z - 1/2)^2 = 1/(z - 1/2) + (3/2)/(z - 1/2)^2.
/// let n: Poly<Q> = "z + 1".parse().unwrap();
/// let d: Poly<Q> = "(z - 1/2)^2".parse().unwrap();
/// let t = &partial_fractions_exact(&n, &d).unwrap().terms[0];
/// assert_eq!(t.pole, Q::new(1.into(), 2.into()));
/// assert_eq!(t.coeffs, [Q::from_integer(1.into()), Q::new(3.into(), 2.into())]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ExactPoleTerms {
    /// The pole.
    pub pole: Q,
    /// `A_1, …, A_m` exactly.
    pub coeffs: Vec<Q>,
}

/// The exact partial fraction expansion over [`Q`]:
/// `N/D = polynomial + Σ rational pole terms + rest.0 / rest.1`.
///
/// ```
/// use zplane_poly::{pfrac::partial_fractions_exact, Poly, Q};
/// // 1/((z - 1)(z^2 + 1)) = (1/2)/(z - 1) - (z + 1)/2 / (z^2 + 1): the residue
/// // at 1 is 1/(1 + 1); the rest is what remains over z^2 + 1.
/// let n: Poly<Q> = "1".parse().unwrap();
/// let d: Poly<Q> = "(z - 1)(z^2 + 1)".parse().unwrap();
/// let pf = partial_fractions_exact(&n, &d).unwrap();
/// assert_eq!(pf.terms[0].coeffs, [Q::new(1.into(), 2.into())]);
/// let (s, r) = pf.rest.clone().unwrap();
/// assert_eq!((s.to_string(), r.to_string()), ("-0.5z - 0.5".into(), "z^2 + 1".into()));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PartialFractionsExact {
    /// The polynomial part, exact.
    pub polynomial: Poly<Q>,
    /// The terms of each rational pole, ascending by pole.
    pub terms: Vec<ExactPoleTerms>,
    /// The part with the poles that are not rational, as a proper fraction
    /// `S/R` with `R` monic (the product of the factors of `D` without rational
    /// roots, with multiplicity); `None` when every pole is rational.
    pub rest: Option<(Poly<Q>, Poly<Q>)>,
}

impl PartialFractions {
    /// Evaluates the expansion at a complex point (for checks).
    ///
    /// ```
    /// use zplane_poly::{pfrac::partial_fractions, Complex64, Poly};
    /// // 1/((z - 1)(z - 2)) at z = 3 is 1/2.
    /// let pf = partial_fractions(&Poly::constant(1.0), &Poly::from_roots(&[1.0, 2.0])).unwrap();
    /// assert!((pf.eval(Complex64::new(3.0, 0.0)) - 0.5).norm() < 1e-12);
    /// ```
    #[must_use]
    pub fn eval(&self, x: Complex64) -> Complex64 {
        let mut s = self.polynomial.eval_complex(x);
        for t in &self.terms {
            let d = x - t.pole;
            let mut dp = C64::new(1.0, 0.0);
            for a in &t.coeffs {
                dp *= d;
                s += a / dp;
            }
        }
        s
    }
}

fn check_finite<C: ToComplex>(p: &Poly<C>) -> Result<(), PolyError> {
    if p.coeffs().iter().any(|a| {
        let c = a.to_complex();
        !c.re.is_finite() || !c.im.is_finite()
    }) {
        return Err(PolyError::NotFinite);
    }
    Ok(())
}

/// The partial fraction expansion of `num/den`.
///
/// Poles and their multiplicities come from [`Poly::roots`] (exact
/// multiplicities for exact input). Over [`Q`] the rational poles' terms are
/// computed exactly (see [`partial_fractions_exact`], returned in `exact`).
///
/// # Errors
/// [`PolyError::DivisionByZero`] for a zero denominator,
/// [`PolyError::NotFinite`] for a non-finite coefficient, and the errors of
/// [`Poly::roots`].
///
/// # Examples
/// Example 4.4.2 of the textbook (golden `002.4.4.2.y`, `K1 = 0.4, K2 = -4,
/// K3 = 4`): `Y(z)/z = (b1 z + b0)/((z - 1)^2 (z - e^{-0.1}))`.
/// ```
/// use zplane_poly::{pfrac::partial_fractions, Poly};
/// let e = (-0.1f64).exp();
/// let (b1, b0) = (2.0 * (2.0 * e - 1.8), 2.0 * (2.0 - 2.2 * e));
/// let num = Poly::from_descending([b1, b0]);
/// let den = Poly::from_roots(&[1.0, 1.0, e]);
/// let pf = partial_fractions(&num, &den).unwrap();
/// let at_one = &pf.terms[0];
/// assert_eq!(at_one.multiplicity, 2);
/// assert!((at_one.coeffs[1].re - 0.4).abs() < 1e-6); // K1/(z-1)^2
/// assert!((at_one.coeffs[0].re + 4.0).abs() < 1e-6); // K2/(z-1)
/// assert!((pf.terms[1].coeffs[0].re - 4.0).abs() < 1e-6); // K3/(z-e^{-0.1})
/// ```
pub fn partial_fractions<C: ToComplex + FieldCoeff>(
    num: &Poly<C>,
    den: &Poly<C>,
) -> Result<PartialFractions, PolyError> {
    if den.is_zero() {
        return Err(PolyError::DivisionByZero);
    }
    check_finite(num)?;
    check_finite(den)?;
    if let (Some(n), Some(d)) = (num.as_rational(), den.as_rational()) {
        let ex = partial_fractions_exact(&n, &d)?;
        let mut terms: Vec<PoleTerms> = ex
            .terms
            .iter()
            .map(|t| PoleTerms {
                pole: C64::new(q_to_f64(&t.pole), 0.0),
                multiplicity: t.coeffs.len(),
                coeffs: t.coeffs.iter().map(|a| C64::new(q_to_f64(a), 0.0)).collect(),
            })
            .collect();
        if let Some((s, r)) = &ex.rest {
            let poles = r.try_exact_roots()?.to_roots();
            terms.extend(numeric_terms(&s.to_complex_coeffs(), C64::new(1.0, 0.0), &poles));
        }
        sort_terms(&mut terms);
        return Ok(PartialFractions {
            polynomial: ex.polynomial.to_complex_poly(),
            terms,
            exact: Some(ex),
        });
    }
    let (p, r) = num.div_rem(den)?;
    let poles = den.roots()?;
    let lead = den.leading_coeff().to_complex();
    let mut terms = numeric_terms(&r.to_complex_coeffs(), lead, &poles);
    sort_terms(&mut terms);
    Ok(PartialFractions { polynomial: p.to_complex_poly(), terms, exact: None })
}

fn sort_terms(t: &mut [PoleTerms]) {
    t.sort_by(|a, b| b.pole.re.total_cmp(&a.pole.re).then(b.pole.im.total_cmp(&a.pole.im)));
}

/// Taylor coefficients `[t^0 .. t^(m-1)]` of `Σ a_k x^k` at `x = p`, by
/// repeated synthetic division.
fn taylor_at(a: &[C64], p: C64, m: usize) -> Vec<C64> {
    let mut c = a.to_vec();
    let mut out = Vec::with_capacity(m);
    for _ in 0..m {
        if c.is_empty() {
            out.push(C64::new(0.0, 0.0));
            continue;
        }
        // c(x) = (x - p) q(x) + c(p).
        let n = c.len() - 1;
        let mut q = vec![C64::new(0.0, 0.0); n];
        let mut acc = c[n];
        for k in (0..n).rev() {
            q[k] = acc;
            acc = acc * p + c[k];
        }
        out.push(acc);
        c = q;
    }
    out
}

/// Power-series quotient `a / b` to `m` terms (`b[0] ≠ 0`), each term
/// divided by `b[0]` with `div`.
fn series_div<T: FieldCoeff>(a: &[T], b: &[T], m: usize, div: fn(T, &T) -> T) -> Vec<T> {
    let mut out: Vec<T> = Vec::with_capacity(m);
    for k in 0..m {
        let mut s = a.get(k).cloned().unwrap_or_else(T::zero);
        for j in 1..=k {
            if let Some(bj) = b.get(j) {
                s = s - bj.clone() * out[k - j].clone();
            }
        }
        out.push(div(s, &b[0]));
    }
    out
}

/// `a / b` without the range loss of `|b|^2` ([`crate::coeff::complex_div`]).
fn cdiv(a: C64, b: &C64) -> C64 {
    crate::coeff::complex_div(a, *b)
}

/// Terms of `N/D` with `D = lead · ∏ (x - p_i)^{m_i}` (proper `N`, ascending).
fn numeric_terms(n: &[C64], lead: C64, poles: &[crate::roots::Root]) -> Vec<PoleTerms> {
    let mut out = Vec::new();
    for (i, pr) in poles.iter().enumerate() {
        let (p, m) = (pr.value, pr.multiplicity);
        // D_p(p + t) = lead ∏_{q ≠ p} (t + (p - q))^{m_q}, truncated to m terms.
        let mut d = vec![C64::new(0.0, 0.0); m];
        d[0] = lead;
        for (j, qr) in poles.iter().enumerate() {
            if j == i {
                continue;
            }
            let c = p - qr.value;
            for _ in 0..qr.multiplicity {
                for k in (0..m).rev() {
                    d[k] = d[k] * c + if k > 0 { d[k - 1] } else { C64::new(0.0, 0.0) };
                }
            }
        }
        let nt = taylor_at(n, p, m);
        let c = series_div(&nt, &d, m, cdiv);
        // A_{m-k} = c_k, stored as coeffs[j - 1] = A_j.
        let coeffs: Vec<C64> = (1..=m).map(|j| c[m - j]).collect();
        out.push(PoleTerms { pole: p, multiplicity: m, coeffs });
    }
    out
}

/// `u` with `u · l ≡ 1 (mod r)` by the extended Euclidean algorithm, when
/// `gcd(l, r) = 1`.
fn inverse_mod(l: &Poly<Q>, r: &Poly<Q>) -> Option<Poly<Q>> {
    // Invariant: s_i · l ≡ a_i (mod r).
    let (mut a0, mut a1) = (r.clone(), l.div_rem(r).ok()?.1);
    let (mut s0, mut s1) = (Poly::<Q>::zero(), Poly::<Q>::one());
    while !a1.is_zero() {
        let (q, rem) = a0.div_rem(&a1).ok()?;
        let s2 = &s0 - &(&q * &s1);
        a0 = std::mem::replace(&mut a1, rem);
        s0 = std::mem::replace(&mut s1, s2);
    }
    if a0.degree() != Some(0) {
        return None;
    }
    let inv = a0.leading_coeff().inv();
    Some(s0.scale(&inv).div_rem(r).ok()?.1)
}

/// The exact partial fraction expansion over [`Q`]: exact terms at every
/// rational pole and one exact proper remainder for the other poles.
///
/// # Errors
/// [`PolyError::DivisionByZero`] for a zero denominator.
///
/// # Examples
/// ```
/// use zplane_poly::{pfrac::partial_fractions_exact, Poly, Q};
/// // z/((z - 1)^2 (z - 1/2)) = 2/(z - 1/2) - 2/(z - 1) + 2/(z - 1)^2.
/// let n: Poly<Q> = "z".parse().unwrap();
/// let d: Poly<Q> = "(z - 1)^2 (z - 1/2)".parse().unwrap();
/// let pf = partial_fractions_exact(&n, &d).unwrap();
/// assert_eq!(pf.to_string(), "2/(z - 0.5) - 2/(z - 1) + 2/(z - 1)^2");
/// ```
pub fn partial_fractions_exact(
    num: &Poly<Q>,
    den: &Poly<Q>,
) -> Result<PartialFractionsExact, PolyError> {
    let (p, n) = num.div_rem(den)?;
    let var = den.var();
    let ex = den.clone().with_var(crate::poly::Var::Z).exact_roots_no_numeric();
    // R: the factors without rational roots; L = D / R.
    let mut r = Poly::<Q>::one();
    for f in &ex.factors {
        r *= f.poly.pow(f.multiplicity as u32);
    }
    let l = den.div_exact(&r)?;
    let mut terms = Vec::new();
    for (root, m) in &ex.rational {
        let lin = Poly::linear_root(root.clone());
        let dp = den.div_exact(&lin.pow(*m as u32))?;
        let shift = Poly::from_ascending(vec![root.clone(), Q::one()]);
        let (ns, ds) = (n.compose(&shift), dp.compose(&shift));
        let nt: Vec<Q> = (0..*m).map(|k| ns.coeff(k)).collect();
        let dt: Vec<Q> = (0..*m).map(|k| ds.coeff(k)).collect();
        let c = series_div(&nt, &dt, *m, |s, b| s / b.clone());
        terms.push(ExactPoleTerms {
            pole: root.clone(),
            coeffs: (1..=*m).map(|j| c[m - j].clone()).collect(),
        });
    }
    let rest = if r.degree().unwrap_or(0) > 0 {
        let u = inverse_mod(&l, &r).ok_or(PolyError::NotDivisible)?;
        let s = (&n * &u).div_rem(&r)?.1;
        (!s.is_zero()).then(|| (s.with_var(var), r.with_var(var)))
    } else {
        None
    };
    Ok(PartialFractionsExact { polynomial: p.with_var(var), terms, rest })
}

impl PartialFractionsExact {
    /// Evaluates the expansion at a rational point that is not a pole.
    ///
    /// ```
    /// use zplane_poly::{pfrac::partial_fractions_exact, Poly, Q};
    /// // 1/((z - 1)(z^2 + 1)) at z = 0 is -1, and at z = 2 it is 1/5.
    /// let n: Poly<Q> = "1".parse().unwrap();
    /// let d: Poly<Q> = "(z - 1)(z^2 + 1)".parse().unwrap();
    /// let pf = partial_fractions_exact(&n, &d).unwrap();
    /// assert_eq!(pf.eval(&Q::from_integer(0.into())), Q::from_integer((-1).into()));
    /// assert_eq!(pf.eval(&Q::from_integer(2.into())), Q::new(1.into(), 5.into()));
    /// ```
    #[must_use]
    pub fn eval(&self, x: &Q) -> Q {
        let mut s = self.polynomial.eval(x);
        for t in &self.terms {
            let d = x - &t.pole;
            let mut dp = Q::one();
            for a in &t.coeffs {
                dp = &dp * &d;
                s += a / &dp;
            }
        }
        if let Some((n, r)) = &self.rest {
            s += n.eval(x) / r.eval(x);
        }
        s
    }
}

impl PartialFractionsExact {
    /// The expansion as a presentation tree: `P + A/(z - p) + B/(z - p)^2 +
    /// … + S/R`, exact coefficients, a negative term subtracted (`a - b`,
    /// never `+ -b`), zero coefficients left out. [`Display`](fmt::Display)
    /// prints its text; its LaTeX and MathML come from the same tree.
    ///
    /// ```
    /// use zplane_poly::{pfrac::partial_fractions_exact, Poly, Q};
    /// use zplane_poly::expr::NumFormat;
    /// // -1/((z - 1)(z - 2)) = 1/(z - 1) - 1/(z - 2) (by hand: the residues
    /// // at 1 and 2 are -1/(1 - 2) = 1 and -1/(2 - 1) = -1).
    /// let n: Poly<Q> = "-1".parse().unwrap();
    /// let d: Poly<Q> = "(z - 1)(z - 2)".parse().unwrap();
    /// let pf = partial_fractions_exact(&n, &d).unwrap();
    /// let e = pf.to_expr();
    /// let f = NumFormat::default();
    /// assert_eq!(pf.to_string(), "1/(z - 1) - 1/(z - 2)");
    /// assert_eq!(e.latex(&f), "\\frac{1}{z - 1} - \\frac{1}{z - 2}");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        let x = self.polynomial.var().power_expr(1);
        let mut terms = vec![self.polynomial.to_expr()];
        for t in &self.terms {
            let base = Expr::sum(vec![x.clone(), Expr::exact(-t.pole.clone())]);
            for (j, a) in t.coeffs.iter().enumerate() {
                if num_traits::Zero::is_zero(a) {
                    continue;
                }
                let k = i64::try_from(j + 1).unwrap_or(i64::MAX);
                terms.push(Expr::frac(Expr::exact(a.clone()), Expr::pow(base.clone(), k)));
            }
        }
        if let Some((n, r)) = &self.rest {
            terms.push(Expr::frac(n.to_expr(), r.to_expr()));
        }
        Expr::sum(terms)
    }
}

impl fmt::Display for PartialFractionsExact {
    /// The text of [`PartialFractionsExact::to_expr`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text(&NumFormat::default()))
    }
}

impl PartialFractions {
    /// The expansion as a presentation tree: `P + A/(z - p) + B/(z - p)^2 +
    /// …`, complex values through the complex node (`(0.2 - 0.4j)`), a
    /// negative real term subtracted (`a - b`, never `+ -b`), zero
    /// coefficients left out. [`Display`](fmt::Display) prints its text in
    /// six significant digits (or the formatter's precision as decimals).
    ///
    /// ```
    /// use zplane_poly::{pfrac::partial_fractions, Poly};
    /// use zplane_poly::expr::NumFormat;
    /// // 1/((z - 1)(z - 2)) = -1/(z - 1) + 1/(z - 2), residues by hand.
    /// let pf = partial_fractions(&Poly::constant(1.0), &Poly::from_roots(&[1.0, 2.0])).unwrap();
    /// // The pole at 2 comes first.
    /// assert_eq!(pf.to_expr().text(&NumFormat::significant(6)), "1/(z - 2) - 1/(z - 1)");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        let x = self.polynomial.var().power_expr(1);
        let cx = |z: C64| Expr::complex_with(z.re, z.im, ComplexStyle::Spaced);
        let mut terms = vec![self.polynomial.to_expr()];
        for t in &self.terms {
            let base = Expr::sum(vec![x.clone(), cx(-t.pole)]);
            for (j, a) in t.coeffs.iter().enumerate() {
                if *a == C64::new(0.0, 0.0) {
                    continue;
                }
                let k = i64::try_from(j + 1).unwrap_or(i64::MAX);
                terms.push(Expr::frac(cx(*a), Expr::pow(base.clone(), k)));
            }
        }
        Expr::sum(terms)
    }
}

impl fmt::Display for PartialFractions {
    /// The text of [`PartialFractions::to_expr`] in six significant digits
    /// (or the formatter's precision as decimals).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text(&root_format(f)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complex_terms_print_through_the_complex_node() {
        // Hand-built terms: -0.5j/(z - (0.2 + 0.4j)) and (1 - 2j)/(z - 3)^2.
        let c = Complex64::new;
        let pf = PartialFractions {
            polynomial: Poly::zero(),
            terms: vec![
                PoleTerms { pole: c(0.2, 0.4), multiplicity: 1, coeffs: vec![c(0.0, -0.5)] },
                PoleTerms {
                    pole: c(3.0, 0.0),
                    multiplicity: 2,
                    coeffs: vec![c(0.0, 0.0), c(1.0, -2.0)],
                },
            ],
            exact: None,
        };
        // The zero coefficient at (z - 3) is left out.
        // A lone imaginary numerator needs no group: -0.5j/(z - (0.2 + 0.4j)).
        assert_eq!(pf.to_string(), "-0.5j/(z - (0.2 + 0.4j)) + (1 - 2j)/(z - 3)^2");
    }

    #[test]
    fn negative_terms_are_subtracted_not_added() {
        // 1/((z - 1)(z - 2)) = 1/(z - 2) - 1/(z - 1), by hand: the residue
        // at 2 is 1/(2 - 1) = 1, at 1 it is 1/(1 - 2) = -1; the pole at 2
        // comes first. The printer before the tree wrote `+ -1/(z - 1)`.
        let pf = partial_fractions(&Poly::constant(1.0), &Poly::from_roots(&[1.0, 2.0])).unwrap();
        let text = pf.to_string();
        assert!(!text.contains("+ -"), "{text}");
        assert_eq!(text, "1/(z - 2) - 1/(z - 1)");
        // Exact, rational coefficients; by hand
        // (z + 3)/((z - 1)(z + 1/2)) = (8/3)/(z - 1) - (5/3)/(z + 1/2)
        // (residue at 1: 4/(3/2) = 8/3; at -1/2: (5/2)/(-3/2) = -5/3).
        let n: Poly<Q> = "z + 3".parse().unwrap();
        let d: Poly<Q> = "(z - 1)(z + 0.5)".parse().unwrap();
        let pe = partial_fractions_exact(&n, &d).unwrap();
        let text = pe.to_string();
        assert!(!text.contains("+ -"), "{text}");
        // The pole -1/2 comes first; a rational coefficient as a numerator
        // is grouped, so it cannot be read as 5/(3(z + 0.5)).
        assert_eq!(text, "-(5/3)/(z + 0.5) + (8/3)/(z - 1)");
        let latex = pe.to_expr().latex(&NumFormat::default());
        assert!(latex.contains("\\frac{8}{3}") && latex.contains("\\frac{5}{3}"), "{latex}");
    }

    #[test]
    fn inverse_mod_works() {
        let l: Poly<Q> = "(z - 1)^2".parse().unwrap();
        let r: Poly<Q> = "z^2 + 1".parse().unwrap();
        let u = inverse_mod(&l, &r).unwrap();
        let one = (&u * &l).div_rem(&r).unwrap().1;
        assert_eq!(one, Poly::one());
    }
}
