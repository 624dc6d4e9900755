//! Parsing the expression language of the command line with parameters.
//!
//! The grammar and the domain variable are those of
//! [`zplane_poly::parse`]; declared parameters become symbols, so
//! `z^2 + (K - 1.4)z + 0.4` is a polynomial in `z` whose coefficients are in
//! Q(K). Undeclared names are errors with the position of the name.

use zplane_poly::parse::{Expr, ExprKind, ParseOptions, Ratio, parse_expr, ratio_to_poly};
use zplane_poly::{Coeff, Poly, Var};

use crate::error::SymError;
use crate::ratfn::RatFn;
use crate::symbol::Symbol;

fn options(params: &[&str], var: Option<Var>) -> Result<ParseOptions, SymError> {
    for p in params {
        Symbol::try_new(p)?;
    }
    Ok(ParseOptions { var, params: params.iter().map(|s| (*s).to_string()).collect() })
}

/// Parses with explicit options, returning the ratio and the domain variable
/// that occurred.
///
/// # Errors
/// [`SymError::Parse`] with the position and what was expected (unknown
/// names included), [`SymError::InvalidName`] for a declared parameter that is
/// not an identifier.
///
/// # Examples
/// ```
/// use zplane_poly::{parse::ParseOptions, Var};
/// use zplane_sym::parse_ratio_sym_with;
/// let opts = ParseOptions { var: None, params: vec!["K".into()] };
/// let (r, var) = parse_ratio_sym_with("K/(z - 1)", &opts).unwrap();
/// assert_eq!(var, Some(Var::Z));
/// assert_eq!((r.num.degree(), r.den.degree()), (Some(0), Some(1)));
/// ```
pub fn parse_ratio_sym_with(
    input: &str,
    opts: &ParseOptions,
) -> Result<(Ratio<RatFn>, Option<Var>), SymError> {
    for p in &opts.params {
        Symbol::try_new(p)?;
    }
    let parsed = parse_expr(input, opts)?;
    let ratio = parsed.expr.eval_ratio(&|q| RatFn::constant(q.clone()), &|name| {
        Symbol::try_new(name).ok().map(RatFn::var)
    })?;
    // Exact simplification of the atoms (exp(a T) exp(-a T) = 1,
    // sqrt(2)^2 = 2), over numerator and denominator together.
    let (nn, nd) = (ratio.num.coeffs().len(), ratio.den.coeffs().len());
    let all: Vec<RatFn> = ratio.num.coeffs().iter().chain(ratio.den.coeffs()).cloned().collect();
    let all = crate::real::canonical_all(&all)?;
    let (vn, vd) = (ratio.num.var(), ratio.den.var());
    let ratio = Ratio {
        num: Poly::from_ascending(all[..nn].to_vec()).with_var(vn),
        den: Poly::from_ascending(all[nn..nn + nd].to_vec()).with_var(vd),
    };
    if ratio.den.is_zero() {
        return Err(SymError::DivisionByZero);
    }
    Ok((ratio, parsed.var))
}

/// Parses a ratio of polynomials in the domain variable with coefficients
/// rational in the declared parameters (not reduced).
///
/// # Errors
/// As [`parse_ratio_sym_with`].
///
/// # Examples
/// ```
/// use zplane_sym::parse_ratio_sym;
/// let r = parse_ratio_sym("K z/((z - 1)(z - 0.4))", &["K"]).unwrap();
/// assert_eq!(r.num.to_string(), "K z");
/// assert_eq!(r.den.to_string(), "z^2 - 1.4z + 0.4");
/// ```
pub fn parse_ratio_sym(input: &str, params: &[&str]) -> Result<Ratio<RatFn>, SymError> {
    Ok(parse_ratio_sym_with(input, &options(params, None)?)?.0)
}

/// Parses a polynomial in the domain variable (or in `z^-1`) with
/// coefficients rational in the declared parameters.
///
/// # Errors
/// As [`parse_ratio_sym_with`], and [`SymError::Parse`] over the whole input
/// when the expression is not a polynomial.
///
/// # Examples
/// ```
/// use zplane_sym::parse_poly_sym;
/// // Example 4.5.5 of the textbook.
/// let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
/// assert_eq!(p.degree(), Some(2));
/// assert_eq!(p.to_string(), "z^2 + (K - 1.4)z + 0.4");
/// ```
pub fn parse_poly_sym(input: &str, params: &[&str]) -> Result<Poly<RatFn>, SymError> {
    let (r, var) = parse_ratio_sym_with(input, &options(params, None)?)?;
    Ok(ratio_to_poly(r, var, input.len())?)
}

fn first_var(e: &Expr) -> Option<usize> {
    match &e.kind {
        ExprKind::Var => Some(e.start),
        ExprKind::Num(_) | ExprKind::Param(_) | ExprKind::Signal(..) => None,
        ExprKind::Add(a, b) | ExprKind::Sub(a, b) | ExprKind::Mul(a, b) | ExprKind::Div(a, b) => {
            first_var(a).or_else(|| first_var(b))
        }
        ExprKind::Neg(a) | ExprKind::Pow(a, _) | ExprKind::Call(_, a) => first_var(a),
    }
}

/// Parses an expression in the declared parameters only (no domain
/// variable) to a rational function.
///
/// # Errors
/// [`SymError::Parse`] for syntax errors, unknown names and division by an
/// expression that is identically zero; [`SymError::DomainVariable`] when
/// `s`, `z` or `w` occurs undeclared.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, SymError};
/// let f = parse_ratfn("K_T T^2/(2 J_m)", &["K_T", "T", "J_m"]).unwrap();
/// assert_eq!(f.to_string(), "K_T T^2 / (2 J_m)");
/// assert_eq!(f.to_latex(), "\\frac{K_{T} T^{2}}{2 J_{m}}");
/// assert!(matches!(parse_ratfn("1/(K - K)", &["K"]), Err(SymError::Parse(_))));
/// assert!(matches!(parse_ratfn("K + b", &["K"]), Err(SymError::Parse(_))));
/// ```
pub fn parse_ratfn(input: &str, params: &[&str]) -> Result<RatFn, SymError> {
    let opts = options(params, None)?;
    let parsed = parse_expr(input, &opts)?;
    if let Some(at) = first_var(&parsed.expr) {
        return Err(SymError::DomainVariable { at });
    }
    let r = parsed.expr.eval_ratio(&|q| RatFn::constant(q.clone()), &|name| {
        Symbol::try_new(name).ok().map(RatFn::var)
    })?;
    let (n, d) = (r.num.coeff(0), r.den.coeff(0));
    if d.is_zero() {
        return Err(SymError::DivisionByZero);
    }
    crate::real::canonical_constants(&n.checked_div(&d)?)
}
