//! Transfer functions from the command line's expression language.
//!
//! An input is any expression of [`zplane_poly::parse`]: a ratio of
//! polynomials in the domain's variable, with `z^-1` allowed (`1.867 z^-1/(1 -
//! z^-1)`), decimal literals read exactly. The result is reduced exactly (gcd
//! over the rationals) before it is converted to the coefficient kind asked for.

use std::str::FromStr;

use zplane_poly::parse::{ParseOptions, parse_expr};
use zplane_poly::{FieldCoeff, ParseError, Q};

use crate::domain::{Domain, S};
use crate::error::TfError;
use crate::tf::Tf;

impl<D: Domain, C: FieldCoeff> Tf<D, C> {
    /// Parses `input` in the domain's variable (`s`, `z` or `w`); the ratio is
    /// reduced exactly, then each coefficient is mapped into `C`
    /// ([`Coeff::from_q`](zplane_poly::Coeff::from_q), rounding for floats).
    ///
    /// # Errors
    /// [`TfError::Parse`] with the byte span and what was expected: a syntax
    /// error, the wrong variable (`s` in a z-domain input), a name that is not
    /// the variable, a denominator that is identically zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// // The motor's speed model of seed A-1, in z^-1 as the seed prints it.
    /// let g = Tf::<Z, Q>::parse("1.867 z^-1/(1 - z^-1)", Z::new(0.0002)).unwrap();
    /// assert_eq!(g.to_string(), "1.867/(z - 1)");
    /// let e = Tf::<Z, Q>::parse("1/(s + 1)", Z::new(0.1)).unwrap_err();
    /// assert!(e.to_string().contains("expected the variable z"));
    /// ```
    pub fn parse(input: &str, domain: D) -> Result<Self, TfError> {
        let opts = ParseOptions { var: Some(D::VAR), params: Vec::new() };
        let parsed = parse_expr(input, &opts)?;
        let r = parsed.expr.eval_ratio(&|q: &Q| q.clone(), &|_| None)?;
        let exact: Tf<D, Q> = Tf::try_new(r.num, r.den, domain)?;
        exact.try_map(C::from_q)
    }

    /// Parses `input` with named parameters (`K`, `a`, …), evaluating directly
    /// over `C`: `value` gives each parameter's value in `C` (for symbolic
    /// coefficients, the symbol itself). Exact kinds are reduced by their gcd.
    ///
    /// # Errors
    /// As [`parse`](Self::parse); also a parameter for which `value` returns `None`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let k = Q::from_integer(3.into());
    /// let g = Tf::<Z, Q>::parse_with_params("K/(z - 0.5)", Z::new(0.1), &["K"], &|_| Some(k.clone()))
    ///     .unwrap();
    /// assert_eq!(g.to_string(), "3/(z - 0.5)");
    /// ```
    pub fn parse_with_params(
        input: &str,
        domain: D,
        params: &[&str],
        value: &dyn Fn(&str) -> Option<C>,
    ) -> Result<Self, TfError> {
        let opts = ParseOptions {
            var: Some(D::VAR),
            params: params.iter().map(|p| (*p).to_string()).collect(),
        };
        let parsed = parse_expr(input, &opts)?;
        let r = parsed.expr.eval_ratio(&C::from_q, value)?;
        if r.den.is_zero() {
            return Err(
                ParseError::new(0, input.len(), "the denominator is identically zero").into()
            );
        }
        Tf::try_new(r.num, r.den, domain)
    }
}

impl FromStr for Tf<S, Q> {
    type Err = TfError;
    /// Parses an exact s-domain function (`2/(s + 1)`).
    fn from_str(s: &str) -> Result<Self, TfError> {
        Tf::parse(s, S)
    }
}

impl FromStr for Tf<S, f64> {
    type Err = TfError;
    /// Parses exactly, reduces, then rounds each coefficient to `f64`.
    fn from_str(s: &str) -> Result<Self, TfError> {
        Tf::parse(s, S)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{W, Z};

    #[test]
    fn z_inverse_forms_and_exact_cancellation() {
        let g = Tf::<Z, Q>::parse("(1 - 0.5z^-1)/(1 - 1.5z^-1 + 0.5z^-2)", Z::new(0.1)).unwrap();
        assert_eq!(g.to_string(), "z/(z - 1)");
    }

    #[test]
    fn errors_carry_spans() {
        let e = Tf::<Z, Q>::parse("1/(z - 1", Z::new(0.1)).unwrap_err();
        let TfError::Parse(p) = e else { panic!("expected a parse error") };
        assert_eq!(p.start, 8);
        let e = Tf::<W, Q>::parse("1/(w - w)", W::unit()).unwrap_err();
        assert!(e.to_string().contains("identically zero"));
        let e = Tf::<S, Q>::from_str("K/(s+1)").unwrap_err();
        assert!(e.to_string().contains("unknown name 'K'"));
    }
}
