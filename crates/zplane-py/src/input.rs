//! Reading the expressions given from Python: size and degree bounds, and
//! the declared parameters.

use pyo3::prelude::*;
use zplane::poly::{Poly, Q};
use zplane::sym::{RatFn, parse_poly_sym};

use crate::errors;

/// Most bytes read from one expression (1 MiB), as the command's limit.
pub(crate) const MAX_INPUT_BYTES: usize = 1 << 20;

/// Highest degree of a polynomial the bindings accept, as the command's.
pub(crate) const MAX_DEGREE: usize = 1000;

/// Refuses an expression longer than [`MAX_INPUT_BYTES`].
pub(crate) fn check_size(what: &str, text: &str) -> PyResult<()> {
    if text.len() > MAX_INPUT_BYTES {
        return Err(errors::limit(format!(
            "{what} is {} bytes, above the input limit of {MAX_INPUT_BYTES} bytes (1 MiB); expected a shorter input",
            text.len()
        )));
    }
    Ok(())
}

/// Refuses a polynomial of degree above [`MAX_DEGREE`].
pub(crate) fn check_degree(what: &str, degree: Option<usize>) -> PyResult<()> {
    match degree {
        Some(d) if d > MAX_DEGREE => Err(errors::limit(format!(
            "{what} has degree {d}, above the degree limit of {MAX_DEGREE}; expected degree at most {MAX_DEGREE}"
        ))),
        _ => Ok(()),
    }
}

/// Checks declared parameter names: identifiers other than s, z and w, each once.
pub(crate) fn params(names: &[String]) -> PyResult<()> {
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(errors::err(format!(
                "parameter '{n}' is declared twice; expected each parameter once"
            )));
        }
        let ok = n.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_')
            && n.chars().all(|c| c.is_alphanumeric() || c == '_');
        if !ok || matches!(n.as_str(), "s" | "z" | "w") {
            return Err(errors::err(format!(
                "'{n}' is not a parameter name; expected identifiers such as K or Kp, other than s, z and w"
            )));
        }
    }
    Ok(())
}

/// A characteristic polynomial as read: exact rational coefficients, or
/// coefficients in the declared parameters (or known constants such as
/// `exp(-1)`, which need the symbolic field without being parameters).
pub(crate) enum CharPoly {
    /// Rational coefficients.
    Exact(Poly<Q>),
    /// Coefficients in the parameters or known constants; `constants` when
    /// no parameter was declared (a verdict, not a region, is the answer).
    Sym { poly: Poly<RatFn>, constants: bool },
}

/// Reads a characteristic polynomial (in z, z^-1 or s); one in `z^-1` is
/// turned into the polynomial in z with the same roots.
pub(crate) fn char_poly(text: &str, names: &[String]) -> PyResult<CharPoly> {
    check_size("the polynomial", text)?;
    params(names)?;
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let out = if names.is_empty() {
        match text.parse::<Poly<Q>>() {
            Ok(p) => CharPoly::Exact(p.in_z()),
            Err(e) => match parse_poly_sym(text, &[]) {
                Ok(p) => CharPoly::Sym { poly: p.in_z(), constants: true },
                Err(_) => return Err(errors::parse(text, &e)),
            },
        }
    } else {
        let p = parse_poly_sym(text, &refs).map_err(|e| errors::sym(text, e))?;
        CharPoly::Sym { poly: p.in_z(), constants: false }
    };
    let (zero, degree) = match &out {
        CharPoly::Exact(p) => (p.is_zero(), p.degree()),
        CharPoly::Sym { poly, .. } => (poly.is_zero(), poly.degree()),
    };
    if zero {
        return Err(errors::err(
            "the characteristic polynomial is identically zero; expected a non-zero polynomial",
        ));
    }
    check_degree("the polynomial", degree)?;
    Ok(out)
}
