//! The textbook's printing of polynomials and ratios whose coefficients are
//! exact rationals, `f64` or symbolic expressions (rational functions of
//! parameters and constants such as `exp(-1/10)`), in text and LaTeX.
//!
//! These are the printers the `zplane` command used to keep for itself; they
//! live here, in one place, so that every caller of [`AnyTf`](super::AnyTf)
//! prints alike. Conventions: a negative single term is subtracted
//! (`z - 0.5`, not `z + -0.5`), a sum is parenthesised where it multiplies a
//! power, a polynomial in `z^-1` runs upwards from the constant, and numeric
//! coefficients are rounded to six significant digits for reading.

use zplane_poly::expr::{Expr, NumFormat, Number};
use zplane_poly::{Coeff, Poly, Q, Var};
use zplane_sym::RatFn;

/// The polynomial over [`Q`] with the same coefficients and variable, when
/// every coefficient is a rational constant (no parameter, no known
/// constant such as `exp(-1)`); `None` otherwise. Exact: the coefficients
/// are the same numbers.
///
/// # Examples
/// ```
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::render::constant_poly;
/// let p = parse_poly_sym("z^2 - 0.5z + 1/3", &["K"]).unwrap();
/// assert_eq!(constant_poly(&p).unwrap().to_string(), "z^2 - 0.5z + 1/3");
/// assert!(constant_poly(&parse_poly_sym("z - K", &["K"]).unwrap()).is_none());
/// assert!(constant_poly(&parse_poly_sym("z - exp(-1)", &[]).unwrap()).is_none());
/// ```
#[must_use]
pub fn constant_poly(p: &Poly<RatFn>) -> Option<Poly<Q>> {
    let c: Option<Vec<Q>> = p.coeffs().iter().map(RatFn::as_constant).collect();
    Some(Poly::from_ascending(c?).with_var(p.var()))
}

/// The one-line text of a polynomial over a coefficient kind that
/// [`AnyTf`](super::AnyTf) carries, as its transfer functions print their
/// numerators and denominators: the presentation tree's form
/// ([`Poly`]'s `Display`) for exact rationals and floats, the textbook's
/// symbolic form ([`sym_poly_text`]) for rational functions of parameters
/// and constants. Results that hold a polynomial of any of these kinds (the
/// root locus' [`breakaway_text`](crate::analysis::RootLocus::breakaway_text))
/// print it through this, so a caller needs one path whatever the kind.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::render::PolyText;
/// let p: Poly<Q> = "-z^2 + 0.368".parse()?;
/// assert_eq!(Q::poly_text(&p), "-z^2 + 0.368");
/// let s = parse_poly_sym("-2z + exp(-1) + 1", &[])?;
/// assert_eq!(zplane_sym::RatFn::poly_text(&s), "-2z + exp(-1) + 1");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait PolyText: Coeff {
    /// The text of `p`; by default its `Display` (the presentation tree).
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::any::render::PolyText;
    /// assert_eq!(f64::poly_text(&Poly::from_descending([1.0, -0.5])), "z - 0.5");
    /// ```
    fn poly_text(p: &Poly<Self>) -> String {
        p.to_string()
    }
}

impl PolyText for Q {}
impl PolyText for f64 {}
impl PolyText for RatFn {
    fn poly_text(p: &Poly<Self>) -> String {
        sym_poly_text(p)
    }
}

/// A polynomial's coefficients, highest power first, in the shape of the
/// command's JSON polynomials: each coefficient's text, and its value as an
/// `f64` when every coefficient is a number (`None` when one depends on a
/// parameter or a known constant such as `exp(-1)`). The same for every
/// coefficient kind: both come from the coefficient's tree
/// ([`Coeff::to_expr`]), the text as printed ([`Expr::text_spaced`] under
/// the default format: exact rationals exactly, `171/395`), the value
/// correctly rounded from an exact rational.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q, Var};
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::render::CoeffRow;
/// let p: Poly<Q> = "z^2 - 1/3".parse()?;
/// let row = CoeffRow::of(&p);
/// assert_eq!(row.var, Var::Z);
/// assert_eq!(row.exact, ["1", "0", "-1/3"]);
/// assert_eq!(row.values, Some(vec![1.0, 0.0, -1.0 / 3.0]));
/// // A symbolic coefficient leaves the values out; a constant one does not.
/// let k = CoeffRow::of(&parse_poly_sym("K z - 0.5", &["K"])?);
/// assert_eq!((k.exact, k.values), (vec!["K".to_string(), "-0.5".to_string()], None));
/// assert_eq!(CoeffRow::of(&parse_poly_sym("z - 0.5", &["K"])?).values, Some(vec![1.0, -0.5]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CoeffRow {
    /// The polynomial's variable.
    pub var: Var,
    /// The coefficients' values, highest power first, when all are numbers.
    pub values: Option<Vec<f64>>,
    /// The coefficients as text, highest power first.
    pub exact: Vec<String>,
}

impl CoeffRow {
    /// The row of `p` (see [`CoeffRow`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::any::render::CoeffRow;
    /// let row = CoeffRow::of(&Poly::from_descending([2.0, -0.5]));
    /// assert_eq!((row.exact, row.values), (vec!["2".to_string(), "-0.5".to_string()], Some(vec![2.0, -0.5])));
    /// ```
    #[must_use]
    pub fn of<C: Coeff>(p: &Poly<C>) -> CoeffRow {
        let trees: Vec<Expr> = p.to_descending().iter().map(Coeff::to_expr).collect();
        let value = |e: &Expr| match e {
            Expr::Number(Number::Exact(q)) => Some(zplane_poly::coeff::q_to_f64(q)),
            Expr::Number(Number::Real(x)) => Some(*x),
            _ => None,
        };
        let f = NumFormat::default();
        CoeffRow {
            var: p.var(),
            values: trees.iter().map(value).collect(),
            exact: trees.iter().map(|e| e.text_spaced(&f)).collect(),
        }
    }
}

/// The polynomial rounded to six significant digits, for reading.
pub(crate) fn rounded_f64(p: &Poly<f64>) -> Poly<f64> {
    p.map(|&x| format!("{x:.5e}").parse().unwrap_or(x))
}

/// An exact polynomial's values rounded to six significant digits.
pub(crate) fn rounded_q(p: &Poly<Q>) -> Poly<f64> {
    p.map(|c| {
        let x = zplane_poly::coeff::q_to_f64(c);
        format!("{x:.5e}").parse().unwrap_or(x)
    })
}

/// Whether every coefficient prints as a decimal (no `p/q` fraction).
pub(crate) fn all_decimal(p: &Poly<Q>) -> bool {
    p.coeffs().iter().all(|c| !zplane_poly::coeff::q_to_string(c).contains('/'))
}

/// Whether a polynomial is the constant 1.
pub(crate) fn is_unit<C: Coeff>(p: &Poly<C>) -> bool {
    p.degree() == Some(0) && p.leading_coeff().is_one()
}

/// Whether a polynomial has more than one term (and so needs parentheses
/// as a factor).
fn is_compound<C: Coeff>(p: &Poly<C>) -> bool {
    p.coeffs().iter().filter(|c| !c.is_zero()).count() > 1
}

/// `num/den` in one line: `0.368/(z - 0.368)`, `(z + 1)/(z^2 - 1.4z + 0.4)`;
/// the numerator alone over 1; a sum or a printed fraction is
/// parenthesised, so the text reads back as the same ratio.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_tf::any::render::ratio_text;
/// let (n, d): (Poly<Q>, Poly<Q>) = ("1/3".parse().unwrap(), "z - 0.5".parse().unwrap());
/// assert_eq!(ratio_text(&n, &d), "(1/3)/(z - 0.5)");
/// ```
pub fn ratio_text<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> String {
    if is_unit(den) {
        return num.to_string();
    }
    // A sum, or a fraction such as 1/3, is parenthesised so the text reads back the same.
    let wrap = |p: &Poly<C>| {
        let s = p.to_string();
        if is_compound(p) || s.contains('/') { format!("({s})") } else { s }
    };
    format!("{}/{}", wrap(num), wrap(den))
}

/// `\frac{num}{den}` for any coefficient kind, or the numerator alone over 1.
pub(crate) fn latex_ratio<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> String {
    if is_unit(den) {
        num.to_latex()
    } else {
        format!("\\frac{{{}}}{{{}}}", num.to_latex(), den.to_latex())
    }
}

/// Numerator and denominator in powers of `z^-1`: both divided by `z^n`,
/// `n` the larger of the two degrees.
pub(crate) fn zinv<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> (Poly<C>, Poly<C>) {
    let n = num.degree().unwrap_or(0).max(den.degree().unwrap_or(0));
    (num.reverse_to(n).with_var(Var::ZInv), den.reverse_to(n).with_var(Var::ZInv))
}

/// Whether `s` has no `+` or `-` between terms outside parentheses (a
/// product or quotient, possibly with a leading sign).
fn is_product(s: &str) -> bool {
    let mut depth = 0i32;
    let b = s.as_bytes();
    for (i, &c) in b.iter().enumerate() {
        match c {
            b'(' => depth += 1,
            b')' => depth -= 1,
            b'+' | b'-' if depth == 0 && i > 0 && b[i - 1] == b' ' => return false,
            _ => {}
        }
    }
    true
}

/// Whether `c` reads as negative: it prints with a leading minus, or it is a
/// sum whose first term in the canonical order does (`-4.4 exp(-0.1) + 4`,
/// printed `4 - 4.4 exp(-0.1)`), so that as a later term of a polynomial it
/// is subtracted whole: `- (4.4 exp(-0.1) - 4)`, as the tree's renderer
/// does ([`Expr::free_sum`](zplane_poly::expr::Expr::free_sum)).
fn leads_negative(c: &RatFn) -> bool {
    use zplane_poly::expr::Expr;
    match c.to_expr() {
        Expr::Sum(t) | Expr::FreeSum(t) => t.first().is_some_and(|x| x.split_neg().is_some()),
        e => e.split_neg().is_some(),
    }
}

/// A polynomial with symbolic coefficients in the textbook's plain form:
/// `z^2 - (exp(-0.1) + 1)z + exp(-0.1)`, `K z - 0.5`; a negative single
/// term is subtracted, a sum is parenthesised where it multiplies a power.
///
/// # Examples
/// ```
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::render::sym_poly_text;
/// let p = parse_poly_sym("z^2 - (exp(-0.1) + 1)z + exp(-0.1)", &[])?;
/// assert_eq!(sym_poly_text(&p), "z^2 - (exp(-0.1) + 1)z + exp(-0.1)");
/// assert_eq!(sym_poly_text(&parse_poly_sym("K z - 0.5", &["K"])?), "K z - 0.5");
/// # Ok::<(), zplane_sym::SymError>(())
/// ```
pub fn sym_poly_text(p: &Poly<RatFn>) -> String {
    sym_poly(p, false)
}

/// [`sym_poly_text`] in LaTeX: `z^{2} - \left(e^{-0.1} + 1\right) z + e^{-0.1}`.
pub(crate) fn sym_poly_latex(p: &Poly<RatFn>) -> String {
    sym_poly(p, true)
}

fn sym_poly(p: &Poly<RatFn>, latex: bool) -> String {
    if let Some(q) = constant_poly(p) {
        return if latex { q.to_latex() } else { q.to_string() };
    }
    // A polynomial in z^-1 prints upwards from the constant, as the seeds
    // write it (1 - 2z^-1 + z^-2); others from the highest power down.
    let zinv = p.var() == Var::ZInv;
    let var = if zinv { "z" } else { p.var().name() };
    let show = |c: &RatFn| if latex { c.to_latex() } else { c.to_string() };
    let paren = |s: &str| if latex { format!("\\left({s}\\right)") } else { format!("({s})") };
    let mut out = String::new();
    let n = p.coeffs().len();
    let order: Vec<usize> = if zinv { (0..n).collect() } else { (0..n).rev().collect() };
    for k in order {
        let c = p.coeff(k);
        if c.is_zero() {
            continue;
        }
        let first = out.is_empty();
        // Sums are told apart on the plain text, whichever form is printed.
        let (s, ns) = (c.to_string(), (-c.clone()).to_string());
        // The first term keeps a sum as it prints; elsewhere a leading minus
        // (of the sum's canonical order, which the printed form may move to
        // the end) becomes the joining sign.
        let neg = leads_negative(&c) && !leads_negative(&-c.clone()) && (!first || is_product(&s));
        let (plain, body) = if neg { (ns, show(&-c.clone())) } else { (s, show(&c)) };
        let e = if zinv { format!("-{k}") } else { k.to_string() };
        let pw = match (k, latex) {
            (0, _) => String::new(),
            (1, _) if !zinv => var.to_string(),
            (_, false) => format!("{var}^{e}"),
            (_, true) => format!("{var}^{{{e}}}"),
        };
        let constant = RatFn::as_constant(&if neg { -c.clone() } else { c.clone() }).is_some();
        let term = if k == 0 {
            if neg && !is_product(&plain) { paren(&body) } else { body }
        } else if plain == "1" {
            pw
        } else if constant && !latex {
            format!("{body}{pw}")
        } else if is_product(&plain) && !plain.contains('/') || latex && is_product(&plain) {
            format!("{body} {pw}")
        } else {
            format!("{}{}{pw}", paren(&body), if latex { " " } else { "" })
        };
        match (first, neg) {
            (true, true) => out.push_str(&format!("-{term}")),
            (true, false) => out.push_str(&term),
            (false, true) => out.push_str(&format!(" - {term}")),
            (false, false) => out.push_str(&format!(" + {term}")),
        }
    }
    if out.is_empty() { "0".to_string() } else { out }
}

/// `num/den` in one line with [`sym_poly_text`], parenthesised where needed.
///
/// # Examples
/// ```
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::render::sym_ratio_text;
/// let p = |s: &str| parse_poly_sym(s, &["K"]);
/// assert_eq!(sym_ratio_text(&p("K")?, &p("z - 0.5")?), "K/(z - 0.5)");
/// assert_eq!(sym_ratio_text(&p("z + K")?, &p("z")?), "(z + K)/z");
/// assert_eq!(sym_ratio_text(&p("K z")?, &p("1")?), "K z");
/// # Ok::<(), zplane_sym::SymError>(())
/// ```
pub fn sym_ratio_text(num: &Poly<RatFn>, den: &Poly<RatFn>) -> String {
    let n = sym_poly_text(num);
    if is_unit(den) {
        return n;
    }
    let wrap = |p: &Poly<RatFn>, s: String| {
        let terms = p.coeffs().iter().filter(|c| !c.is_zero()).count();
        if terms > 1 || !is_product(&s) || s.contains('/') { format!("({s})") } else { s }
    };
    format!("{}/{}", wrap(num, n), wrap(den, sym_poly_text(den)))
}

/// `\frac{num}{den}` with symbolic coefficients, or the numerator alone over 1.
pub(crate) fn sym_latex_ratio(num: &Poly<RatFn>, den: &Poly<RatFn>) -> String {
    if is_unit(den) {
        sym_poly_latex(num)
    } else {
        format!("\\frac{{{}}}{{{}}}", sym_poly_latex(num), sym_poly_latex(den))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_sym::parse_poly_sym;

    #[test]
    fn symbolic_polynomials_print_like_the_textbook() {
        // Each expected string is the textbook's way of writing the input
        // polynomial (worked by hand: the coefficients are the input's).
        let p = parse_poly_sym("K z^2 - (a + 1)z - a", &["K", "a"]).unwrap();
        assert_eq!(sym_poly_text(&p), "K z^2 - (a + 1)z - a");
        let p = parse_poly_sym("z - 2K/3", &["K"]).unwrap();
        assert_eq!(sym_poly_text(&p), "z - 2K/3");
        let p = parse_poly_sym("(1 - a)z + a - 1", &["a"]).unwrap();
        assert_eq!(sym_poly_text(&p), "(1 - a)z + a - 1");
        // A later sum that leads negative in its canonical order
        // (-4.4 exp(-0.1) + 4, the input's constant) is subtracted whole.
        let p = parse_poly_sym("z - 4.4exp(-0.1) + 4", &[]).unwrap();
        assert_eq!(sym_poly_text(&p), "z - (4.4 exp(-0.1) - 4)");
        // In z^-1, upwards from the constant: Θ/I_a of seed 000, A-1.
        let p = parse_poly_sym("1 - 2a z^-1 + z^-2", &["a"]).unwrap();
        assert_eq!(p.var(), Var::ZInv);
        assert_eq!(sym_poly_text(&p), "1 - 2a z^-1 + z^-2");
        assert_eq!(sym_poly_latex(&p), "1 - 2 a z^{-1} + z^{-2}");
    }

    #[test]
    fn ratios_are_parenthesised_where_needed() {
        let n: Poly<Q> = "z + 1".parse().unwrap();
        let d: Poly<Q> = "z^2 - 1.4z + 0.4".parse().unwrap();
        assert_eq!(ratio_text(&n, &d), "(z + 1)/(z^2 - 1.4z + 0.4)");
        assert_eq!(ratio_text(&Poly::<Q>::one(), &Poly::one()), "1");
        assert_eq!(latex_ratio(&n, &Poly::one()), "z + 1");
    }
}
