//! The normalised Bode form of an s- or w-plane function:
//! `K · w^m ∏(factors of the zeros)/∏(factors of the poles)`, each factor
//! worth 1 at `w = 0`, so `K` is the low-frequency gain after `w^m`.
//!
//! Three notations (golden file, conventions section):
//! * [`BodeStyle::Corner`], the exam's: a left-half-plane root `r` as
//!   `(w/|r| + 1)`, a right-half-plane one as `(w/r - 1) = -(1 - w/r)`, so the
//!   printed constant is `K` times `(-1)^(RHP zeros - RHP poles)`:
//!   `-7.3168e-05 · w (w/10000 - 1)/((w/10000 + 1)(w/635.51 + 1))`;
//! * [`BodeStyle::UnitFirst`]: `(1 + w/|r|)`, `(1 - w/r)`, constant `K`;
//! * [`BodeStyle::TimeConstant`], the textbook's Example 4.7.1:
//!   `2 · (1 - 0.05w)/(1 + 1.0008w)`.
//!
//! Conjugate pairs print as `(w/(4586.6+1982.6i) + 1)(w/(4586.6-1982.6i) + 1)`
//! (the exam's (6.1)) or as the real quadratic `((w/ωn)^2 + 2ζ w/ωn + 1)`.
//! Every notation renders from one presentation tree ([`BodeForm::to_expr`]),
//! so the text, LaTeX and MathML forms are the same formula.
//! The formatter's precision is a number of *significant* digits (`{:.5}`),
//! since corner frequencies span decades. Factors are whatever the stored
//! numerator and denominator hold: a float function that was never passed
//! through [`minreal`](crate::Tf::minreal) shows its near-cancelling pairs.

use std::fmt;

use num_complex::Complex64;
use zplane_poly::expr::{Expr, NumFormat};
use zplane_poly::{FieldCoeff, Root, ToComplex};

use crate::domain::{Domain, S, W};
use crate::error::TfError;
use crate::factors::{self, Group};
use crate::numfmt::{Digits, NumStyle, SciStyle};
use crate::tf::Tf;
use crate::zpk::ComplexFactors;

/// The domains with a Bode form: [`S`] and [`W`].
///
/// # Examples
/// ```
/// use zplane_tf::{BodeDomain, Tf, S};
/// use zplane_poly::Q;
/// // Generic over the s- and w-planes: the low-frequency gain of 10/(s + 5) is 2.
/// fn k<D: BodeDomain>(g: &Tf<D, Q>) -> String {
///     g.bode_form().unwrap().low_frequency_gain().to_string()
/// }
/// assert_eq!(k(&"10/(s + 5)".parse::<Tf<S, Q>>().unwrap()), "2");
/// ```
pub trait BodeDomain: Domain {}
impl BodeDomain for S {}
impl BodeDomain for W {}

/// The notation of the Bode form's factors.
///
/// # Examples
/// ```
/// use zplane_tf::{BodeOptions, BodeStyle, Tf, S};
/// use zplane_poly::Q;
/// // 2/(s + 4) = 0.5/(1 + s/4) = 0.5/(1 + 0.25s).
/// let g: Tf<S, Q> = "2/(s + 4)".parse().unwrap();
/// let with = |style| {
///     g.bode_form_with(BodeOptions { style, ..Default::default() }).unwrap().to_string()
/// };
/// assert_eq!(with(BodeStyle::Corner), "0.5/(s/4 + 1)");
/// assert_eq!(with(BodeStyle::UnitFirst), "0.5/(1 + s/4)");
/// assert_eq!(with(BodeStyle::TimeConstant), "0.5/(1 + 0.25s)");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BodeStyle {
    /// `(w/|r| + 1)` and `(w/r - 1)`, the exam's.
    #[default]
    Corner,
    /// `(1 + w/|r|)` and `(1 - w/r)`.
    UnitFirst,
    /// `(1 + τw)` and `(1 - τw)` with `τ = 1/|r|`, the textbook's.
    TimeConstant,
}

/// Options of the Bode form.
///
/// # Examples
/// ```
/// use zplane_tf::{BodeOptions, Digits, Tf, S};
/// use zplane_poly::Q;
/// // 1/(s + 3) = (1/3)/(s/3 + 1); three significant digits.
/// let g: Tf<S, Q> = "1/(s + 3)".parse().unwrap();
/// let opts = BodeOptions { digits: Some(Digits::Significant(3)), ..BodeOptions::default() };
/// assert_eq!(g.bode_form_with(opts).unwrap().to_string(), "0.333/(s/3 + 1)");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BodeOptions {
    /// The factor notation.
    pub style: BodeStyle,
    /// How conjugate pairs print.
    pub complex: ComplexFactors,
    /// Digits of every number; `None` takes the formatter's precision as
    /// significant digits, or prints numbers in full.
    pub digits: Option<Digits>,
}

/// The Bode form as a display adapter, from [`Tf::bode_form`].
///
/// # Examples
/// ```
/// use zplane_tf::{Tf, S};
/// use zplane_poly::Q;
/// // 10 s/(s + 10) = s/(s/10 + 1): K = 1, one zero at the origin.
/// let g: Tf<S, Q> = "10 s/(s + 10)".parse().unwrap();
/// let b = g.bode_form().unwrap();
/// assert_eq!(b.to_string(), "s/(s/10 + 1)");
/// assert_eq!(b.w_power(), 1);
/// ```
pub struct BodeForm<'a, D, C> {
    tf: &'a Tf<D, C>,
    zeros: Vec<Root>,
    poles: Vec<Root>,
    w_power: isize,
    low_gain: C,
    opts: BodeOptions,
    latex: bool,
}

/// `x/a`, or `x` when `a` prints as 1 under `nf`.
fn over(x: &Expr, a: Expr, nf: &NumFormat) -> Expr {
    if a.text(nf) == "1" { x.clone() } else { Expr::frac(x.clone(), a) }
}

/// The factor of a real root `r`: `w/|r| + 1`, `1 - w/r`, `1 + τw`, … as a
/// sum node.
fn real_factor(x: &Expr, r: f64, opts: &BodeOptions, nf: &NumFormat) -> Expr {
    let lhp = r < 0.0;
    let u = over(x, Expr::real(r.abs()), nf);
    let one = Expr::int(1);
    match (opts.style, lhp) {
        (BodeStyle::Corner, true) => Expr::sum(vec![u, one]),
        (BodeStyle::Corner, false) => Expr::sum(vec![u, one.negate()]),
        (BodeStyle::UnitFirst, true) => Expr::sum(vec![one, u]),
        (BodeStyle::UnitFirst, false) => Expr::sum(vec![one, u.negate()]),
        (BodeStyle::TimeConstant, l) => {
            let tau = Expr::real(1.0 / r.abs());
            let t =
                if tau.text(nf) == "1" { x.clone() } else { Expr::product(vec![tau, x.clone()]) };
            Expr::sum(vec![one, if l { t } else { t.negate() }])
        }
    }
}

/// The factor of a complex root `r`: `w/(-r) + 1` for a left-half-plane
/// root (the exam writes `-r` in the divisor), `w/r - 1` otherwise; `1 ± …`
/// in the unit-first and time-constant styles.
fn complex_factor(x: &Expr, r: Complex64, opts: &BodeOptions) -> Expr {
    let lhp = r.re < 0.0;
    let v = if lhp { -r } else { r };
    let u = Expr::frac(x.clone(), Expr::complex(v.re, v.im));
    let one = Expr::int(1);
    match (opts.style, lhp) {
        (BodeStyle::UnitFirst | BodeStyle::TimeConstant, true) => Expr::sum(vec![one, u]),
        (BodeStyle::UnitFirst | BodeStyle::TimeConstant, false) => Expr::sum(vec![one, u.negate()]),
        (BodeStyle::Corner, true) => Expr::sum(vec![u, one]),
        (BodeStyle::Corner, false) => Expr::sum(vec![u, one.negate()]),
    }
}

/// `(w/ωn)^2 + 2ζ w/ωn + 1`, the real quadratic of the pair `r`, `conj r`.
fn quadratic(x: &Expr, r: Complex64, nf: &NumFormat) -> Expr {
    // (1 - w/r)(1 - w/conj r) = (w/ωn)^2 - 2 Re(r)/ωn · (w/ωn) + 1.
    let wn = r.norm();
    let two_zeta = -2.0 * r.re / wn;
    let u = over(x, Expr::real(wn), nf);
    let c = Expr::real(two_zeta.abs());
    let mid = if c.text(nf) == "1" { u.clone() } else { Expr::product(vec![c, u.clone()]) };
    let mid = if two_zeta < 0.0 { mid.negate() } else { mid };
    Expr::sum(vec![Expr::pow(u, 2), mid, Expr::int(1)])
}

fn magnitude(g: &Group) -> f64 {
    match g {
        Group::Real(r, _) => r.abs(),
        Group::Pair(v, _) | Group::Lone(v, _) => v.norm(),
    }
}

/// The factors of the roots, by decreasing root magnitude (corner
/// frequency), as the exam lists them.
fn factor_list(roots: &[Root], x: &Expr, opts: &BodeOptions, nf: &NumFormat) -> Vec<Expr> {
    let (_, mut groups) = factors::group(roots);
    groups.sort_by(|a, b| magnitude(b).total_cmp(&magnitude(a)));
    let pow = |e: Expr, m: usize| Expr::pow(e, i64::try_from(m).unwrap_or(i64::MAX));
    let mut out = Vec::new();
    for g in groups {
        match g {
            Group::Real(r, m) => out.push(pow(real_factor(x, r, opts, nf), m)),
            Group::Pair(top, m) => match opts.complex {
                ComplexFactors::Quadratic => out.push(pow(quadratic(x, top, nf), m)),
                ComplexFactors::Pairs => {
                    // The exam lists the root whose -r has positive imaginary part first.
                    let (a, b) = if top.re < 0.0 { (top.conj(), top) } else { (top, top.conj()) };
                    for v in [a, b] {
                        out.push(pow(complex_factor(x, v, opts), m));
                    }
                }
            },
            Group::Lone(v, m) => out.push(pow(complex_factor(x, v, opts), m)),
        }
    }
    out
}

/// The number of right-half-plane real roots (each flips the sign of the
/// corner notation's constant).
fn rhp_real(roots: &[Root]) -> usize {
    let (_, groups) = factors::group(roots);
    groups
        .iter()
        .map(|g| if let Group::Real(r, m) = *g { if r > 0.0 { m } else { 0 } } else { 0 })
        .sum()
}

/// A product of factors that is never simplified away: one factor alone,
/// or `1` for none.
fn factors_product(f: Vec<Expr>) -> Expr {
    match f.len() {
        0 => Expr::int(1),
        1 => f.into_iter().next().unwrap_or_else(|| Expr::int(1)),
        _ => Expr::Product(f),
    }
}

impl<D: BodeDomain, C: FieldCoeff + ToComplex> BodeForm<'_, D, C> {
    /// The form as a presentation tree, numbers judged (a gain or a corner
    /// that prints as 1 is left out) under `nf`.
    fn tree(&self, nf: &NumFormat) -> Expr {
        if self.tf.is_zero() {
            return Expr::int(0);
        }
        let x = Expr::symbol(D::VAR.name());
        let mut num = factor_list(&self.zeros, &x, &self.opts, nf);
        let mut den = factor_list(&self.poles, &x, &self.opts, nf);
        let m = i64::try_from(self.w_power.unsigned_abs()).unwrap_or(i64::MAX);
        match self.w_power.signum() {
            1 => num.insert(0, Expr::pow(x, m)),
            -1 => den.insert(0, Expr::pow(x, m)),
            _ => {}
        }
        let k = self.shown_gain().to_expr();
        let (neg, mag) = match k.split_neg() {
            Some(m) => (true, m),
            None => (false, k.clone()),
        };
        let has_num = !num.is_empty();
        // A gain that prints as 1 at the requested digits is left out.
        let unit = has_num && mag.text(nf) == "1";
        let gain = if unit { None } else { Some(k) };
        let has_den = !den.is_empty();
        let (n, d) = (factors_product(num), factors_product(den));
        let e = match (gain, has_den) {
            (None, false) => n,
            (Some(g), false) if !has_num => g,
            (Some(g), false) => Expr::Dot(vec![g, n]),
            (None, true) => Expr::frac(n, d),
            // Text writes a gain over the poles as one fraction (`0.5/(s/4 + 1)`);
            // LaTeX keeps the gain in front, as the seeds print it.
            (Some(g), true) if !has_num && !self.latex => Expr::frac(g, d),
            (Some(g), true) => Expr::Dot(vec![g, Expr::frac(n, d)]),
        };
        // A unit gain left out keeps its sign in front: `-(w/10000 - 1)…`.
        if unit && neg { e.negate() } else { e }
    }

    /// The constant the form prints: `K`, or in the corner notation `K`
    /// times `(-1)^(RHP zeros + RHP poles)`.
    fn shown_gain(&self) -> C {
        let flip = self.opts.style == BodeStyle::Corner
            && (rhp_real(&self.zeros) + rhp_real(&self.poles)) % 2 == 1;
        if flip { -self.low_gain.clone() } else { self.low_gain.clone() }
    }

    /// The form as a presentation tree at the digits of its options, for
    /// the notation it was made for (LaTeX after [`BodeForm::latex`]): the
    /// gain, the power `w^m` and the factors of the roots, `(w/|r| + 1)`,
    /// `(1 + τw)`, `((w/ωn)^2 + 2ζ w/ωn + 1)` or `(w/(a+bi) + 1)`. Render it
    /// with [`BodeForm::number_format`]; its text and LaTeX are the form's
    /// `Display` and [`BodeForm::latex`], its MathML the same formula.
    ///
    /// # Examples
    /// Example 4.7.1 (golden `002.4.7.1.Gw`), five significant digits:
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_tf::{BodeOptions, Digits, SamplePeriod, Tf, W};
    /// let g = Tf::<W, Q>::parse("2(1 - 0.05w)/(1 + 1.000833w)", W::tustin(&SamplePeriod::new(0.1)))?;
    /// let opts = BodeOptions { digits: Some(Digits::Significant(5)), ..Default::default() };
    /// let form = g.bode_form_with(opts)?;
    /// let e = form.to_expr();
    /// assert_eq!(e.text(&form.number_format()), "-2 · (w/20 - 1)/(w/0.99917 + 1)");
    /// let tex = form.latex().to_expr().latex(&form.number_format());
    /// assert_eq!(tex, "-2 \\cdot \\frac{\\frac{w}{20} - 1}{\\frac{w}{0.99917} + 1}");
    /// assert!(e.mathml(&form.number_format()).contains("<mn>0.99917</mn>"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        self.tree(&self.number_format())
    }

    /// The number format the form prints its tree with: the digits of its
    /// options as significant digits, exponents spelled `e-05` in text.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::expr::{Digits, NumFormat};
    /// use zplane_tf::{BodeOptions, Tf, S};
    /// let g: Tf<S, f64> = "2/(s + 4)".parse()?;
    /// let opts = BodeOptions { digits: Some(Digits::Significant(5)), ..Default::default() };
    /// assert_eq!(g.bode_form_with(opts)?.number_format(), NumFormat::significant(5));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn number_format(&self) -> NumFormat {
        NumStyle::new(self.opts.digits, SciStyle::E, self.latex).format()
    }
}

impl<D: BodeDomain, C: FieldCoeff + ToComplex> fmt::Display for BodeForm<'_, D, C> {
    /// The form's tree as text (LaTeX after [`BodeForm::latex`]); a
    /// precision (`{:.5}`) is a number of significant digits, unless the
    /// options fix the digits.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = self.opts.digits.or(f.precision().map(Digits::Significant));
        let nf = NumStyle::new(digits, SciStyle::E, self.latex).format();
        let e = self.tree(&nf);
        f.write_str(&if self.latex { e.latex(&nf) } else { e.text(&nf) })
    }
}
impl<'a, D: BodeDomain, C: FieldCoeff + ToComplex> BodeForm<'a, D, C> {
    /// The LaTeX form of the same view.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "2/(s + 4)".parse().unwrap();
    /// assert_eq!(
    ///     g.bode_form().unwrap().latex().to_string(),
    ///     "0.5 \\cdot \\frac{1}{\\frac{s}{4} + 1}"
    /// );
    /// ```
    #[must_use]
    pub fn latex(&self) -> BodeForm<'a, D, C> {
        BodeForm {
            tf: self.tf,
            zeros: self.zeros.clone(),
            poles: self.poles.clone(),
            w_power: self.w_power,
            low_gain: self.low_gain.clone(),
            opts: self.opts,
            latex: true,
        }
    }

    /// The low-frequency gain `K` of `K w^m ∏(1 - w/z_i)/∏(1 - w/p_i)` (the
    /// golden file's `Kb`; exact for exact kinds).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// // K = G(s)/s^m at s = 0: 6 (s - 2)/(s (s + 3)) has K = 6 · (-2)/3 = -4, m = -1.
    /// let g: Tf<S, Q> = "6 (s - 2)/(s (s + 3))".parse().unwrap();
    /// let b = g.bode_form().unwrap();
    /// assert_eq!(b.low_frequency_gain().to_string(), "-4");
    /// assert_eq!(b.w_power(), -1);
    /// ```
    #[must_use]
    pub fn low_frequency_gain(&self) -> &C {
        &self.low_gain
    }

    /// The constant the exam's notation prints: `K (-1)^(RHP zeros - RHP poles)`
    /// (the golden file's `gain_in_seed_notation`).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// // One right-half-plane zero: K (-1)^1 = 4, printed as 4 · (s/2 - 1)/….
    /// let g: Tf<S, Q> = "6 (s - 2)/(s (s + 3))".parse().unwrap();
    /// let b = g.bode_form().unwrap();
    /// assert_eq!(b.corner_gain().to_string(), "4");
    /// assert_eq!(b.to_string(), "4 · (s/2 - 1)/(s (s/3 + 1))");
    /// ```
    #[must_use]
    pub fn corner_gain(&self) -> C {
        let flip = (rhp_real(&self.zeros) + rhp_real(&self.poles)) % 2 == 1;
        if flip { -self.low_gain.clone() } else { self.low_gain.clone() }
    }

    /// The power `m` of `w^m` (negative for poles at the origin).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "s^2/(s + 1)".parse().unwrap();
    /// assert_eq!(g.bode_form().unwrap().w_power(), 2);
    /// ```
    #[must_use]
    pub fn w_power(&self) -> isize {
        self.w_power
    }

    /// The zeros other than at the origin.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// // The zero at the origin is w_power, not a zero of the form.
    /// let g: Tf<S, Q> = "s (s + 2)/(s + 1)".parse().unwrap();
    /// let b = g.bode_form().unwrap();
    /// assert_eq!(b.zeros().len(), 1);
    /// assert!((b.zeros()[0].value.re + 2.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn zeros(&self) -> &[Root] {
        &self.zeros
    }

    /// The poles other than at the origin.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "1/(s (s + 5))".parse().unwrap();
    /// let b = g.bode_form().unwrap();
    /// assert_eq!(b.poles().len(), 1);
    /// assert!((b.poles()[0].value.re + 5.0).abs() < 1e-12);
    /// assert_eq!(b.w_power(), -1);
    /// ```
    #[must_use]
    pub fn poles(&self) -> &[Root] {
        &self.poles
    }
}

impl<D: BodeDomain, C: FieldCoeff + ToComplex> Tf<D, C> {
    /// The Bode form with default options (the exam's corner notation).
    ///
    /// # Errors
    /// As [`Tf::poles`].
    ///
    /// # Examples
    /// Example 4.7.1 (golden `002.4.7.1.Gw`): `G(w) = 2(1 - 0.05w)/(1 + 1.000833w)`.
    /// ```
    /// use zplane_tf::{BodeOptions, BodeStyle, Tf, W, SamplePeriod};
    /// use zplane_poly::Q;
    /// let w = W::tustin(&SamplePeriod::new(0.1));
    /// let g = Tf::<W, Q>::parse("2(1 - 0.05w)/(1 + 1.000833w)", w).unwrap();
    /// let tc = BodeOptions { style: BodeStyle::TimeConstant, ..Default::default() };
    /// assert_eq!(format!("{:.5}", g.bode_form_with(tc).unwrap()), "2 · (1 - 0.05w)/(1 + 1.0008w)");
    /// assert_eq!(format!("{:.5}", g.bode_form().unwrap()), "-2 · (w/20 - 1)/(w/0.99917 + 1)");
    /// ```
    pub fn bode_form(&self) -> Result<BodeForm<'_, D, C>, TfError> {
        self.bode_form_with(BodeOptions::default())
    }

    /// The Bode form with the given options.
    ///
    /// # Errors
    /// As [`Tf::poles`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{BodeOptions, BodeStyle, Tf, S};
    /// use zplane_poly::Q;
    /// // 5/(s + 10) = 0.5/(1 + 0.1s).
    /// let g: Tf<S, Q> = "5/(s + 10)".parse().unwrap();
    /// let tc = BodeOptions { style: BodeStyle::TimeConstant, ..Default::default() };
    /// assert_eq!(g.bode_form_with(tc).unwrap().to_string(), "0.5/(1 + 0.1s)");
    /// ```
    pub fn bode_form_with(&self, opts: BodeOptions) -> Result<BodeForm<'_, D, C>, TfError> {
        let (kn, n) = self.num.strip_zero_roots();
        let (kd, d) = self.den.strip_zero_roots();
        let low_gain = if n.is_zero() { C::zero() } else { n.coeff(0) / d.coeff(0) };
        let roots = |p: &zplane_poly::Poly<C>| -> Result<Vec<Root>, TfError> {
            if p.degree().unwrap_or(0) == 0 { Ok(Vec::new()) } else { Ok(p.roots()?) }
        };
        Ok(BodeForm {
            tf: self,
            zeros: roots(&n)?,
            poles: roots(&d)?,
            w_power: kn as isize - kd as isize,
            low_gain,
            opts,
            latex: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_poly::Q;

    #[test]
    fn styles_and_pairs() {
        let g: Tf<S, Q> = "10 s (s - 2)/((s + 1)(s^2 + 2s + 5))".parse().unwrap();
        // K = 10 · (-2)/5 = -4; one RHP zero flips the corner constant to +4.
        // The pair -1 ± 2i: ωn = √5 = 2.23606797749979, 2ζ = 2/√5 = 0.894427190999916
        // (f64 prints its shortest round trip, 0.8944271909999159).
        assert_eq!(
            g.bode_form().unwrap().to_string(),
            "4 · s (s/2 - 1)/(((s/2.23606797749979)^2 + 0.8944271909999159 s/2.23606797749979 + 1)(s + 1))"
        );
        let pairs = BodeOptions { complex: ComplexFactors::Pairs, ..Default::default() };
        assert_eq!(
            format!("{:.3}", g.bode_form_with(pairs).unwrap()),
            "4 · s (s/2 - 1)/((s/(1+2i) + 1)(s/(1-2i) + 1)(s + 1))"
        );
        let unit = BodeOptions { style: BodeStyle::UnitFirst, ..Default::default() };
        assert_eq!(
            format!("{:.3}", g.bode_form_with(unit).unwrap().latex()),
            "-4 \\cdot \\frac{s \\left(1 - \\frac{s}{2}\\right)}{\\left(\\left(\\frac{s}{2.24}\\right)^{2} + 0.894 \\frac{s}{2.24} + 1\\right)(1 + s)}"
        );
        let bf = g.bode_form().unwrap();
        assert_eq!(bf.low_frequency_gain().to_string(), "-4");
        assert_eq!(bf.corner_gain().to_string(), "4");
        assert_eq!(bf.w_power(), 1);
    }
}
