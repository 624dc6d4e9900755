//! The zero-pole-gain form: `2.7010 (z - 0.8805)/(z - 1)`, i.e.
//! `k ∏(x - z_i)/∏(x - p_i)` with `k` the ratio of leading coefficients.
//!
//! Roots are numeric (see [`Tf::poles`]); the gain is exact for exact kinds
//! unless digits are asked for. Conjugate pairs print as real quadratics
//! (`(z^2 - 0.4z + 0.2)`) or as pairs of complex factors. The formatter's
//! precision is a number of *decimal places* (`{:.4}`: `2.7010`, `0.8805`, as
//! the exam prints), and a value that rounds to an integer prints as one
//! (`z - 1`).

use std::fmt;

use zplane_poly::{FieldCoeff, Poly, Root, ToComplex, Var};

use crate::domain::Domain;
use crate::error::TfError;
use crate::factors::{self, Group};
use crate::numfmt::{Digits, NumStyle, SciStyle};
use crate::tf::Tf;
use zplane_poly::expr::{Expr, NumFormat};

/// How conjugate pairs of roots print.
///
/// # Examples
/// ```
/// use zplane_tf::{ComplexFactors, Tf, ZpkOptions, S};
/// use zplane_poly::Q;
/// // s^2 + 2s + 5 = (s + 1)^2 + 4 has the roots -1 ± 2i.
/// let h: Tf<S, Q> = "(s^2 + 2s + 5)/s^2".parse().unwrap();
/// let pairs = ZpkOptions { complex: ComplexFactors::Pairs, ..ZpkOptions::default() };
/// assert_eq!(h.zpk_with(pairs).unwrap().to_string(), "(s - (-1+2i))(s - (-1-2i))/s^2");
/// assert_eq!(h.zpk().unwrap().to_string(), "(s^2 + 2s + 5)/s^2");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ComplexFactors {
    /// As one real quadratic: `(z^2 - 0.4z + 0.2)`.
    #[default]
    Quadratic,
    /// As two complex factors: `(z - (0.2+0.4i))(z - (0.2-0.4i))`.
    Pairs,
}

/// Options of the zero-pole-gain form.
///
/// # Examples
/// ```
/// use zplane_tf::{Digits, Tf, ZpkOptions, Z};
/// use zplane_poly::Q;
/// // 1/3 and 2/3 to two decimal places.
/// let g = Tf::<Z, Q>::parse("(1/3)(z - 2/3)/(z - 1)", Z::new(0.1)).unwrap();
/// let opts = ZpkOptions { digits: Some(Digits::Decimals(2)), ..ZpkOptions::default() };
/// assert_eq!(g.zpk_with(opts).unwrap().to_string(), "0.33 (z - 0.67)/(z - 1)");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ZpkOptions {
    /// How conjugate pairs print.
    pub complex: ComplexFactors,
    /// Digits of every number; `None` takes the formatter's precision as
    /// decimal places, or prints numbers in full.
    pub digits: Option<Digits>,
}

/// The zero-pole-gain form as a display adapter, from [`Tf::zpk`].
///
/// # Examples
/// ```
/// use zplane_tf::{Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("-3 (z + 0.5)^2/((z - 1)(z - 0.25))", Z::new(1.0)).unwrap();
/// assert_eq!(g.zpk().unwrap().to_string(), "-3 (z + 0.5)^2/((z - 1)(z - 0.25))");
/// ```
pub struct ZpkForm<'a, D, C> {
    tf: &'a Tf<D, C>,
    zeros: Vec<Root>,
    poles: Vec<Root>,
    opts: ZpkOptions,
    latex: bool,
}

/// `(x - r)`, as a sum node: `z - 0.8805`, `z + 0.5`.
fn linear(var: Var, r: f64) -> Expr {
    Expr::sum(vec![var.power_expr(1), Expr::real(-r)])
}

/// `(x - (a+bi))`: a complex root in the compact notation of
/// [`Expr::Complex`].
fn complex_linear(var: Var, v: num_complex::Complex64) -> Expr {
    Expr::sum(vec![var.power_expr(1), Expr::complex(v.re, v.im).negate()])
}

/// The factors of the roots, each a sum or a power of one; roots at the
/// origin first, as a power of the variable.
fn factor_list(roots: &[Root], var: Var, opts: &ZpkOptions) -> Vec<Expr> {
    let (at_zero, groups) = factors::group(roots);
    let pow = |e: Expr, m: usize| Expr::pow(e, i64::try_from(m).unwrap_or(i64::MAX));
    let mut out = Vec::new();
    if at_zero > 0 {
        out.push(var.power_expr(at_zero));
    }
    for g in groups {
        match g {
            Group::Real(r, m) => out.push(pow(linear(var, r), m)),
            Group::Pair(r, m) => match opts.complex {
                ComplexFactors::Quadratic => {
                    let q = Poly::from_descending([1.0, -2.0 * r.re, r.norm_sqr()]).with_var(var);
                    out.push(pow(q.to_expr(), m));
                }
                ComplexFactors::Pairs => {
                    for v in [r, r.conj()] {
                        out.push(pow(complex_linear(var, v), m));
                    }
                }
            },
            Group::Lone(v, m) => out.push(pow(complex_linear(var, v), m)),
        }
    }
    out
}

/// A product of factors that is never simplified away (`Expr::product`
/// would flatten or drop): one factor alone, or `1` for none.
fn factors_product(f: Vec<Expr>) -> Expr {
    match f.len() {
        0 => Expr::int(1),
        1 => f.into_iter().next().unwrap_or_else(|| Expr::int(1)),
        _ => Expr::Product(f),
    }
}

impl<D: Domain, C: FieldCoeff + ToComplex> ZpkForm<'_, D, C> {
    /// The form as a presentation tree under the given digits: the gain
    /// before the fraction of the factors (`2.7010 (z - 0.8805)/(z - 1)`).
    fn expr(&self, digits: Option<Digits>) -> Expr {
        let st = NumStyle::new(digits, SciStyle::E, self.latex);
        if self.tf.is_zero() {
            return Expr::int(0);
        }
        let nf = factor_list(&self.zeros, D::VAR, &self.opts);
        let df = factor_list(&self.poles, D::VAR, &self.opts);
        let k = self.tf.gain().to_expr();
        let (neg, mag) = match k.split_neg() {
            Some(m) => (true, m),
            None => (false, k),
        };
        // A gain that prints as 1 at the requested digits is left out.
        let unit = mag.text(&st.format()) == "1";
        let gain = if unit && !nf.is_empty() { None } else { Some(mag) };
        let has_num = !nf.is_empty();
        let num = factors_product(nf);
        let e = match (gain, df.is_empty()) {
            (None, true) => num,
            (Some(g), true) => Expr::product(vec![g, num]),
            (None, false) => Expr::frac(num, factors_product(df)),
            // Text writes a gain over the poles as one fraction (`3/(z - 1)`);
            // LaTeX keeps the gain in front, as the seeds print it.
            (Some(g), false) if !has_num && !self.latex => Expr::frac(g, factors_product(df)),
            (Some(g), false) => Expr::Product(vec![g, Expr::frac(num, factors_product(df))]),
        };
        if neg { e.negate() } else { e }
    }
}

impl<D: Domain, C: FieldCoeff + ToComplex> ZpkForm<'_, D, C> {
    /// The form as a presentation tree, at the digits of its options, for
    /// the notation it was made for (LaTeX after [`ZpkForm::latex`]); render
    /// it with [`ZpkForm::number_format`]: its MathML is then the same
    /// formula as its LaTeX.
    ///
    /// ```
    /// use zplane_poly::expr::Digits;
    /// use zplane_tf::ZpkOptions;
    /// use zplane_tf::{Tf, Z};
    /// // Seed 001 (1.3): C_LP = 2.7010 (z - 0.8805)/(z - 1), to four decimals.
    /// let g = Tf::<Z, f64>::parse("2.700981024 (z - 0.880492433)/(z - 1)", Z::new(2e-4)).unwrap();
    /// let opts = ZpkOptions { digits: Some(Digits::Decimals(4)), ..Default::default() };
    /// let form = g.zpk_with(opts).unwrap().latex();
    /// let e = form.to_expr();
    /// assert_eq!(e.latex(&form.number_format()), "2.7010 \\frac{z - 0.8805}{z - 1}");
    /// assert!(e.mathml(&form.number_format()).contains("<mn>2.7010</mn>"));
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        self.expr(self.opts.digits)
    }

    /// The number format the form prints its tree with: the digits of its
    /// options, exponents spelled `e-05` in text.
    ///
    /// ```
    /// use zplane_poly::expr::{Digits, NumFormat, SciStyle};
    /// use zplane_tf::{Tf, ZpkOptions, Z};
    /// let g = Tf::<Z, f64>::parse("2/(z - 0.5)", Z::new(0.1)).unwrap();
    /// let opts = ZpkOptions { digits: Some(Digits::Decimals(4)), ..Default::default() };
    /// assert_eq!(g.zpk_with(opts).unwrap().number_format(), NumFormat::decimals(4).sci(SciStyle::E));
    /// ```
    #[must_use]
    pub fn number_format(&self) -> NumFormat {
        NumStyle::new(self.opts.digits, SciStyle::E, self.latex).format()
    }
}

impl<D: Domain, C: FieldCoeff + ToComplex> fmt::Display for ZpkForm<'_, D, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = self.opts.digits.or(f.precision().map(Digits::Decimals));
        let st = NumStyle::new(digits, SciStyle::E, self.latex);
        let e = self.expr(digits);
        f.write_str(&if self.latex { e.latex(&st.format()) } else { e.text(&st.format()) })
    }
}

impl<'a, D: Domain, C: FieldCoeff + ToComplex> ZpkForm<'a, D, C> {
    /// The LaTeX form of the same view (`2.7010 \frac{z - 0.8805}{z - 1}`).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("-3 (z + 0.5)^2/((z - 1)(z - 0.25))", Z::new(1.0)).unwrap();
    /// assert_eq!(
    ///     g.zpk().unwrap().latex().to_string(),
    ///     "-3 \\frac{(z + 0.5)^{2}}{(z - 1)(z - 0.25)}"
    /// );
    /// ```
    #[must_use]
    pub fn latex(&self) -> ZpkForm<'a, D, C> {
        ZpkForm {
            tf: self.tf,
            zeros: self.zeros.clone(),
            poles: self.poles.clone(),
            opts: self.opts,
            latex: true,
        }
    }

    /// The zeros the form shows.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// // A double zero at -0.5.
    /// let g = Tf::<Z, Q>::parse("(z + 0.5)^2/((z - 1)(z - 0.25))", Z::new(1.0)).unwrap();
    /// let form = g.zpk().unwrap();
    /// let z = form.zeros();
    /// assert_eq!(z.len(), 1);
    /// assert_eq!(z[0].multiplicity, 2);
    /// assert!((z[0].value.re + 0.5).abs() < 1e-12 && z[0].value.im == 0.0);
    /// ```
    #[must_use]
    pub fn zeros(&self) -> &[Root] {
        &self.zeros
    }

    /// The poles the form shows.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("(z + 0.5)^2/((z - 1)(z - 0.25))", Z::new(1.0)).unwrap();
    /// let form = g.zpk().unwrap();
    /// let mut p: Vec<f64> = form.poles().iter().map(|r| r.value.re).collect();
    /// p.sort_by(f64::total_cmp);
    /// assert!((p[0] - 0.25).abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn poles(&self) -> &[Root] {
        &self.poles
    }
}

impl<D: Domain, C: FieldCoeff + ToComplex> Tf<D, C> {
    /// The zero-pole-gain form with default options.
    ///
    /// # Errors
    /// As [`Tf::poles`].
    ///
    /// # Examples
    /// The exam's PI controller (golden `001.P1.CLP`), from rounded inputs here:
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let c = Tf::<Z, Q>::parse("2.700981 (z - 0.880492)/(z - 1)", Z::new(0.0002)).unwrap();
    /// assert_eq!(format!("{:.4}", c.zpk().unwrap()), "2.7010 (z - 0.8805)/(z - 1)");
    /// let g = Tf::<Z, Q>::parse("1/(z (z^2 - 0.4z + 0.2))", Z::new(1.0)).unwrap();
    /// // The quadratic comes from the numeric roots 0.2 ± 0.4j, hence the rounding.
    /// assert_eq!(format!("{:.1}", g.zpk().unwrap()), "1/(z (z^2 - 0.4z + 0.2))");
    /// ```
    pub fn zpk(&self) -> Result<ZpkForm<'_, D, C>, TfError> {
        self.zpk_with(ZpkOptions::default())
    }

    /// The zero-pole-gain form with the given options.
    ///
    /// # Errors
    /// As [`Tf::poles`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{ComplexFactors, Tf, ZpkOptions, Z};
    /// use zplane_poly::Q;
    /// // z^2 - 0.4z + 0.2 has the roots 0.2 ± 0.4i.
    /// let g = Tf::<Z, Q>::parse("1/(z^2 - 0.4z + 0.2)", Z::new(1.0)).unwrap();
    /// let pairs = ZpkOptions { complex: ComplexFactors::Pairs, ..ZpkOptions::default() };
    /// assert_eq!(format!("{:.1}", g.zpk_with(pairs)?), "1/((z - (0.2+0.4i))(z - (0.2-0.4i)))");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn zpk_with(&self, opts: ZpkOptions) -> Result<ZpkForm<'_, D, C>, TfError> {
        Ok(ZpkForm { tf: self, zeros: self.zeros()?, poles: self.poles()?, opts, latex: false })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{S, Z};
    use zplane_poly::Q;

    #[test]
    fn shapes() {
        let g = Tf::<Z, Q>::parse("-3 (z + 0.5)^2/((z - 1)(z - 0.25))", Z::new(1.0)).unwrap();
        assert_eq!(g.zpk().unwrap().to_string(), "-3 (z + 0.5)^2/((z - 1)(z - 0.25))");
        assert_eq!(
            g.zpk().unwrap().latex().to_string(),
            "-3 \\frac{(z + 0.5)^{2}}{(z - 1)(z - 0.25)}"
        );
        let h: Tf<S, Q> = "(s^2 + 2s + 5)/s^2".parse().unwrap();
        let pairs = ZpkOptions { complex: ComplexFactors::Pairs, ..Default::default() };
        assert_eq!(h.zpk_with(pairs).unwrap().to_string(), "(s - (-1+2i))(s - (-1-2i))/s^2");
        assert_eq!(h.zpk().unwrap().to_string(), "(s^2 + 2s + 5)/s^2");
    }
}
