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
//! (the exam's (6.1)) or as the real quadratic `((w/ωn)^2 + 2ζ(w/ωn) + 1)`.
//! The formatter's precision is a number of *significant* digits (`{:.5}`),
//! since corner frequencies span decades. Factors are whatever the stored
//! numerator and denominator hold: a float function that was never passed
//! through [`minreal`](crate::Tf::minreal) shows its near-cancelling pairs.

use std::fmt;

use num_complex::Complex64;
use zplane_poly::{FieldCoeff, Root, ToComplex};

use crate::domain::{Domain, S, W};
use crate::error::TfError;
use crate::factors::{self, Group};
use crate::numfmt::{self, Digits, NumStyle, SciStyle};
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

fn frac(x: &str, d: &str, latex: bool) -> String {
    if d == "1" {
        x.to_string()
    } else if latex {
        format!("\\frac{{{x}}}{{{d}}}")
    } else {
        format!("{x}/{d}")
    }
}

fn paren(s: String, latex: bool) -> String {
    if latex { format!("\\left({s}\\right)") } else { format!("({s})") }
}

fn real_factor(x: &str, r: f64, opts: &BodeOptions, st: &NumStyle) -> String {
    let lhp = r < 0.0;
    let a = numfmt::real(r.abs(), st);
    let s = match (opts.style, lhp) {
        (BodeStyle::Corner, true) => format!("{} + 1", frac(x, &a, st.latex)),
        (BodeStyle::Corner, false) => format!("{} - 1", frac(x, &a, st.latex)),
        (BodeStyle::UnitFirst, true) => format!("1 + {}", frac(x, &a, st.latex)),
        (BodeStyle::UnitFirst, false) => format!("1 - {}", frac(x, &a, st.latex)),
        (BodeStyle::TimeConstant, l) => {
            let tau = numfmt::real(1.0 / r.abs(), st);
            let t = numfmt::term(if tau == "1" { "" } else { &tau }, x, st.latex);
            format!("1 {} {t}", if l { '+' } else { '-' })
        }
    };
    paren(s, st.latex)
}

fn complex_factor(x: &str, r: Complex64, opts: &BodeOptions, st: &NumStyle) -> String {
    // 1 - w/r = w/(-r) + 1: the exam writes -r in the divisor for a LHP root.
    let lhp = r.re < 0.0;
    let s = match (opts.style, lhp) {
        (BodeStyle::UnitFirst, true) | (BodeStyle::TimeConstant, true) => {
            format!("1 + {}", frac(x, &format!("({})", numfmt::complex(-r, st)), st.latex))
        }
        (BodeStyle::UnitFirst, false) | (BodeStyle::TimeConstant, false) => {
            format!("1 - {}", frac(x, &format!("({})", numfmt::complex(r, st)), st.latex))
        }
        (BodeStyle::Corner, true) => {
            format!("{} + 1", frac(x, &format!("({})", numfmt::complex(-r, st)), st.latex))
        }
        (BodeStyle::Corner, false) => {
            format!("{} - 1", frac(x, &format!("({})", numfmt::complex(r, st)), st.latex))
        }
    };
    paren(s, st.latex)
}

fn quadratic(x: &str, r: Complex64, st: &NumStyle) -> String {
    // (1 - w/r)(1 - w/conj r) = (w/ωn)^2 - 2 Re(r)/ωn · (w/ωn) + 1.
    let wn = r.norm();
    let two_zeta = -2.0 * r.re / wn;
    let wn_s = numfmt::real(wn, st);
    let u = frac(x, &wn_s, st.latex);
    let sq = if st.latex { format!("\\left({u}\\right)^{{2}}") } else { format!("({u})^2") };
    let lin = if st.latex { u.clone() } else { format!("({u})") };
    let c = numfmt::real(two_zeta.abs(), st);
    let sign = if two_zeta < 0.0 { '-' } else { '+' };
    let mid = if c == "1" { lin } else { format!("{c}{}{lin}", if st.latex { " " } else { "" }) };
    paren(format!("{sq} {sign} {mid} + 1"), st.latex)
}

fn magnitude(g: &Group) -> f64 {
    match g {
        Group::Real(r, _) => r.abs(),
        Group::Pair(v, _) | Group::Lone(v, _) => v.norm(),
    }
}

/// Factor strings and the number of right-half-plane real roots.
fn factor_list(roots: &[Root], x: &str, opts: &BodeOptions, st: &NumStyle) -> (Vec<String>, usize) {
    let (_, mut groups) = factors::group(roots);
    // The exam lists factors by decreasing root magnitude (corner frequency).
    groups.sort_by(|a, b| magnitude(b).total_cmp(&magnitude(a)));
    let mut out = Vec::new();
    let mut rhp = 0;
    for g in groups {
        match g {
            Group::Real(r, m) => {
                if r > 0.0 {
                    rhp += m;
                }
                out.push(factors::with_power(real_factor(x, r, opts, st), m, st.latex));
            }
            Group::Pair(top, m) => match opts.complex {
                ComplexFactors::Quadratic => {
                    out.push(factors::with_power(quadratic(x, top, st), m, st.latex));
                }
                ComplexFactors::Pairs => {
                    // The exam lists the root whose -r has positive imaginary part first.
                    let (a, b) = if top.re < 0.0 { (top.conj(), top) } else { (top, top.conj()) };
                    for v in [a, b] {
                        out.push(factors::with_power(complex_factor(x, v, opts, st), m, st.latex));
                    }
                }
            },
            Group::Lone(v, m) => {
                out.push(factors::with_power(complex_factor(x, v, opts, st), m, st.latex));
            }
        }
    }
    (out, rhp)
}

fn w_pow(x: &str, k: usize, latex: bool) -> String {
    match (k, latex) {
        (1, _) => x.to_string(),
        (k, false) => format!("{x}^{k}"),
        (k, true) => format!("{x}^{{{k}}}"),
    }
}

impl<D: BodeDomain, C: FieldCoeff + ToComplex> fmt::Display for BodeForm<'_, D, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = self.opts.digits.or(f.precision().map(Digits::Significant));
        let st = NumStyle::new(digits, SciStyle::E, self.latex);
        if self.tf.is_zero() {
            return f.write_str("0");
        }
        let x = D::VAR.name();
        let (mut nf, rhp_z) = factor_list(&self.zeros, x, &self.opts, &st);
        let (mut df, rhp_p) = factor_list(&self.poles, x, &self.opts, &st);
        if self.w_power > 0 {
            nf.insert(0, w_pow(x, self.w_power as usize, st.latex));
        } else if self.w_power < 0 {
            df.insert(0, w_pow(x, self.w_power.unsigned_abs(), st.latex));
        }
        let flip = self.opts.style == BodeStyle::Corner && (rhp_z + rhp_p) % 2 == 1;
        let k = if flip { -self.low_gain.clone() } else { self.low_gain.clone() };
        let neg = !k.needs_parens() && k.is_negative_display();
        let mag = if neg { -k.clone() } else { k };
        let sign = if neg { "-" } else { "" };
        let gain = if mag.is_one() && !nf.is_empty() {
            String::new()
        } else if mag.needs_parens() {
            format!("({})", numfmt::coeff(&mag, &st))
        } else {
            numfmt::coeff(&mag, &st)
        };
        // A gain that prints as 1 at the requested digits is left out.
        let gain = if gain == "1" && !nf.is_empty() { String::new() } else { gain };
        let dot = if self.latex { " \\cdot " } else { " · " };
        let num = factors::join(&nf);
        let den = factors::join(&df);
        let lead = if gain.is_empty() { sign.to_string() } else { format!("{sign}{gain}") };
        if self.latex {
            let body = if df.is_empty() {
                num
            } else {
                format!("\\frac{{{}}}{{{den}}}", if num.is_empty() { "1" } else { &num })
            };
            return match (gain.is_empty(), body.is_empty()) {
                (_, true) => f.write_str(&lead),
                (true, false) => write!(f, "{lead}{body}"),
                (false, false) => write!(f, "{lead}{dot}{body}"),
            };
        }
        let numerator = match (gain.is_empty(), num.is_empty()) {
            (true, _) => format!("{lead}{num}"),
            (false, true) => lead.clone(),
            (false, false) => format!("{lead}{dot}{num}"),
        };
        if df.is_empty() {
            return f.write_str(&numerator);
        }
        if factors::is_product(&df) {
            write!(f, "{numerator}/({den})")
        } else {
            write!(f, "{numerator}/{den}")
        }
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
    ///     "0.5 \\cdot \\frac{1}{\\left(\\frac{s}{4} + 1\\right)}"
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
        let (_, z) = factor_list(
            &self.zeros,
            "w",
            &BodeOptions::default(),
            &NumStyle::new(None, SciStyle::E, false),
        );
        let (_, p) = factor_list(
            &self.poles,
            "w",
            &BodeOptions::default(),
            &NumStyle::new(None, SciStyle::E, false),
        );
        if (z + p) % 2 == 1 { -self.low_gain.clone() } else { self.low_gain.clone() }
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
        assert_eq!(
            g.bode_form().unwrap().to_string(),
            "4 · s (s/2 - 1)/(((s/2.23606797749979)^2 + 0.8944271909999159(s/2.23606797749979) + 1)(s + 1))"
        );
        let pairs = BodeOptions { complex: ComplexFactors::Pairs, ..Default::default() };
        assert_eq!(
            format!("{:.3}", g.bode_form_with(pairs).unwrap()),
            "4 · s (s/2 - 1)/((s/(1+2i) + 1)(s/(1-2i) + 1)(s + 1))"
        );
        let unit = BodeOptions { style: BodeStyle::UnitFirst, ..Default::default() };
        assert_eq!(
            format!("{:.3}", g.bode_form_with(unit).unwrap().latex()),
            "-4 \\cdot \\frac{s \\left(1 - \\frac{s}{2}\\right)}{\\left(\\left(\\frac{s}{2.24}\\right)^{2} + 0.894 \\frac{s}{2.24} + 1\\right)\\left(1 + s\\right)}"
        );
        let bf = g.bode_form().unwrap();
        assert_eq!(bf.low_frequency_gain().to_string(), "-4");
        assert_eq!(bf.corner_gain().to_string(), "4");
        assert_eq!(bf.w_power(), 1);
    }
}
