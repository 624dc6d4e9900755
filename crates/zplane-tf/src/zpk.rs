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
use crate::numfmt::{self, Digits, NumStyle, SciStyle};
use crate::tf::Tf;

/// How conjugate pairs of roots print.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ComplexFactors {
    /// As one real quadratic: `(z^2 - 0.4z + 0.2)`.
    #[default]
    Quadratic,
    /// As two complex factors: `(z - (0.2+0.4i))(z - (0.2-0.4i))`.
    Pairs,
}

/// Options of the zero-pole-gain form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ZpkOptions {
    /// How conjugate pairs print.
    pub complex: ComplexFactors,
    /// Digits of every number; `None` takes the formatter's precision as
    /// decimal places, or prints numbers in full.
    pub digits: Option<Digits>,
}

/// The zero-pole-gain form as a display adapter, from [`Tf::zpk`].
pub struct ZpkForm<'a, D, C> {
    tf: &'a Tf<D, C>,
    zeros: Vec<Root>,
    poles: Vec<Root>,
    opts: ZpkOptions,
    latex: bool,
}

fn linear(var: &str, r: f64, st: &NumStyle) -> String {
    let mag = numfmt::real(r.abs(), st);
    if r < 0.0 { format!("({var} + {mag})") } else { format!("({var} - {mag})") }
}

fn factor_list(roots: &[Root], var: Var, opts: &ZpkOptions, st: &NumStyle) -> Vec<String> {
    let x = var.name().to_string();
    let (at_zero, groups) = factors::group(roots);
    let mut out = Vec::new();
    for g in groups {
        match g {
            Group::Real(r, m) => out.push(factors::with_power(linear(&x, r, st), m, st.latex)),
            Group::Pair(r, m) => match opts.complex {
                ComplexFactors::Quadratic => {
                    let q = Poly::from_descending([1.0, -2.0 * r.re, r.norm_sqr()]).with_var(var);
                    out.push(factors::with_power(
                        format!("({})", numfmt::poly(&q, st)),
                        m,
                        st.latex,
                    ));
                }
                ComplexFactors::Pairs => {
                    for v in [r, r.conj()] {
                        let f = format!("({x} - ({}))", numfmt::complex(v, st));
                        out.push(factors::with_power(f, m, st.latex));
                    }
                }
            },
            Group::Lone(v, m) => {
                let f = format!("({x} - ({}))", numfmt::complex(v, st));
                out.push(factors::with_power(f, m, st.latex));
            }
        }
    }
    if at_zero > 0 {
        let p = match (at_zero, st.latex) {
            (1, _) => x.clone(),
            (k, false) => format!("{x}^{k}"),
            (k, true) => format!("{x}^{{{k}}}"),
        };
        out.insert(0, p);
    }
    out
}

impl<D: Domain, C: FieldCoeff + ToComplex> fmt::Display for ZpkForm<'_, D, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = self.opts.digits.or(f.precision().map(Digits::Decimals));
        let st = NumStyle::new(digits, SciStyle::E, self.latex);
        if self.tf.is_zero() {
            return f.write_str("0");
        }
        let k = self.tf.gain();
        let nf = factor_list(&self.zeros, D::VAR, &self.opts, &st);
        let df = factor_list(&self.poles, D::VAR, &self.opts, &st);
        let neg = !k.needs_parens() && k.is_negative_display();
        let mag = if neg { -k.clone() } else { k.clone() };
        let gain = if mag.is_one() && !nf.is_empty() {
            String::new()
        } else if mag.needs_parens() {
            format!("({})", numfmt::coeff(&mag, &st))
        } else {
            numfmt::coeff(&mag, &st)
        };
        let sign = if neg { "-" } else { "" };
        // A gain that prints as 1 at the requested digits is left out.
        let gain = if gain == "1" && !nf.is_empty() { String::new() } else { gain };
        let num = factors::join(&nf);
        let numerator = match (gain.is_empty(), num.is_empty()) {
            (true, _) => format!("{sign}{num}"),
            (false, true) => format!("{sign}{gain}"),
            (false, false) => format!("{sign}{gain} {num}"),
        };
        if df.is_empty() {
            return f.write_str(&numerator);
        }
        let den = factors::join(&df);
        if self.latex {
            // The gain stays in front of the fraction, as the seeds print it.
            let body = if num.is_empty() { "1".to_string() } else { num };
            let lead = if gain.is_empty() { sign.to_string() } else { format!("{sign}{gain} ") };
            return write!(f, "{lead}\\frac{{{body}}}{{{den}}}");
        }
        if factors::is_product(&df) || df[0].contains(' ') && !df[0].starts_with('(') {
            write!(f, "{numerator}/({den})")
        } else {
            write!(f, "{numerator}/{den}")
        }
    }
}

impl<'a, D: Domain, C: FieldCoeff + ToComplex> ZpkForm<'a, D, C> {
    /// The LaTeX form of the same view (`2.7010 \frac{(z - 0.8805)}{(z - 1)}`).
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
    #[must_use]
    pub fn zeros(&self) -> &[Root] {
        &self.zeros
    }

    /// The poles the form shows.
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
