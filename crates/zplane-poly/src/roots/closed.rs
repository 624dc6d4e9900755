//! Exact descriptions of roots for display: each root with its exact form
//! where known (rational roots exactly, the roots of quadratic factors in
//! closed form, `0.5 + sqrt(23)/10`), and the factorization over the
//! rationals as text.

use num_bigint::BigInt;
use num_complex::Complex64;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::{ExactRoots, RootOptions};
use crate::coeff::{Q, Tol, q_to_f64, q_to_string};
use crate::expr::{Expr, NumFormat};
use crate::poly::Poly;

/// A root with its multiplicity and, where known, its exact form.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "(z - 2)(z^2 - 0.4z + 0.2)".parse().unwrap();
/// let r = p.root_forms();
/// assert_eq!(r[0].exact.as_deref(), Some("2"));
/// assert_eq!(r[1].exact.as_deref(), Some("0.2 + 0.4j"));
/// // The same form as a presentation tree, for LaTeX and MathML.
/// let f = zplane_poly::expr::NumFormat::default();
/// assert_eq!(r[1].exact_expr.as_ref().unwrap().latex(&f), "0.2 + 0.4 j");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RootForm {
    /// The value (exactly real for a real root).
    pub value: Complex64,
    /// Exact multiplicity.
    pub multiplicity: usize,
    /// The exact value as text, where known: [`exact_expr`](Self::exact_expr)
    /// written by [`Expr::text`] with the default format (`0.2 + 0.4j`,
    /// `0.5 + sqrt(23)/10`, `(sqrt(3)/2)j`).
    pub exact: Option<String>,
    /// The exact value as a presentation tree, where known: the text,
    /// LaTeX and MathML render from it.
    pub exact_expr: Option<Expr>,
}

/// The degree above which [`Poly::root_forms`] does not factor over Q: the
/// factorization's modular and Hensel work grows steeply (0.5 s at degree
/// 300, 8 s at degree 600 for random rational coefficients).
///
/// ```
/// use zplane_poly::roots::FACTOR_ROOTS_DEGREE;
/// use zplane_poly::{Poly, Q};
/// // At or below the limit the rational root 1 is found exactly ...
/// let small: Poly<Q> = "(z - 1)(z^2 + 1/2)".parse().unwrap();
/// assert!(small.root_forms().iter().any(|r| r.exact.as_deref() == Some("1")));
/// // ... above it every root is numeric (and still all there).
/// let big: Poly<Q> = format!("(z - 1)(z^{FACTOR_ROOTS_DEGREE} + 1/2)").parse().unwrap();
/// let forms = big.root_forms();
/// assert_eq!(forms.len(), FACTOR_ROOTS_DEGREE + 1);
/// assert!(forms.iter().all(|r| r.exact.is_none()));
/// assert!(forms.iter().any(|r| (r.value.re - 1.0).abs() < 1e-12 && r.value.im == 0.0));
/// ```
pub const FACTOR_ROOTS_DEGREE: usize = 300;

/// Sorts by decreasing real part, then decreasing imaginary part.
fn sort_forms(rows: &mut [RootForm]) {
    rows.sort_by(|a, b| b.value.re.total_cmp(&a.value.re).then(b.value.im.total_cmp(&a.value.im)));
}

impl ExactRoots {
    /// The roots with their exact forms: rational roots exactly, the roots
    /// of quadratic factors in closed form, the others numeric only. Sorted
    /// by decreasing real part, then decreasing imaginary part. The text
    /// [`RootForm::exact`] is the tree [`RootForm::exact_expr`] written by
    /// [`Expr::text`] with the default format.
    ///
    /// A quadratic factor's two numeric roots are sorted as [`Poly::roots`]
    /// sorts, the larger real part (or the positive imaginary part) first,
    /// which is the order of [`quadratic_root_exprs`]: the first takes the
    /// `+` form, the second the `-` form, so two roots whose values round
    /// alike still get the two distinct forms.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 - z + 0.02".parse().unwrap();
    /// let r = p.exact_roots().forms();
    /// assert_eq!(r[0].exact.as_deref(), Some("0.5 + sqrt(23)/10"));
    /// assert_eq!(r[1].exact.as_deref(), Some("0.5 - sqrt(23)/10"));
    /// ```
    #[must_use]
    pub fn forms(&self) -> Vec<RootForm> {
        let mut rows: Vec<RootForm> = self
            .rational
            .iter()
            .map(|(q, m)| RootForm::with_tree(q_to_f64(q).into(), *m, Some(Expr::exact(q.clone()))))
            .collect();
        for f in &self.factors {
            let trees = quadratic_root_exprs(&f.poly);
            for (i, &value) in f.roots.iter().enumerate() {
                let tree = trees.as_ref().and_then(|t| t.get(i)).cloned();
                rows.push(RootForm::with_tree(value, f.multiplicity, tree));
            }
        }
        sort_forms(&mut rows);
        rows
    }
}

impl RootForm {
    /// The row of `value` with its exact tree, if any, and the tree's text
    /// (the one printer of exact forms).
    fn with_tree(value: Complex64, multiplicity: usize, exact_expr: Option<Expr>) -> RootForm {
        let exact = exact_expr.as_ref().map(|e| e.text(&NumFormat::default()));
        RootForm { value, multiplicity, exact, exact_expr }
    }
}

impl Poly<Q> {
    /// The roots with their exact forms (none for a constant or zero): from
    /// the exact factorization ([`ExactRoots::forms`]) up to
    /// [`FACTOR_ROOTS_DEGREE`]; above it from the exact square-free
    /// decomposition (multiplicities exact), each part solved numerically,
    /// without exact forms; the exact route after all if a part leaves the
    /// `f64` range or its solve fails.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "(z - 0.5)^2".parse().unwrap();
    /// let r = p.root_forms();
    /// assert_eq!((r.len(), r[0].multiplicity, r[0].exact.as_deref()), (1, 2, Some("0.5")));
    /// assert!(Poly::<Q>::constant(Q::from_integer(3.into())).root_forms().is_empty());
    /// ```
    #[must_use]
    pub fn root_forms(&self) -> Vec<RootForm> {
        let n = self.degree().unwrap_or(0);
        if n == 0 {
            return Vec::new();
        }
        if n <= FACTOR_ROOTS_DEGREE {
            return self.exact_roots().forms();
        }
        let mut rows = Vec::new();
        for (f, m) in self.square_free() {
            let opts = RootOptions { cluster: Tol::exact(), ..Default::default() };
            for r in f.map(q_to_f64).roots_with(&opts).unwrap_or_default() {
                for _ in 0..r.multiplicity {
                    rows.push(RootForm {
                        value: r.value,
                        multiplicity: m,
                        exact: None,
                        exact_expr: None,
                    });
                }
            }
        }
        if rows.len() != n
            || rows.iter().any(|r| !(r.value.re.is_finite() && r.value.im.is_finite()))
        {
            return self.exact_roots().forms();
        }
        sort_forms(&mut rows);
        rows
    }
}

/// The factorization of `p` over the rationals as text, from its exact
/// roots: the leading coefficient, linear factors for the rational roots and
/// the remaining square-free factors, each with its power:
/// `(z - 2)(z^2 - 0.4z + 0.2)`, `2(z - 0.5)^2(z + 1)`.
///
/// # Examples
/// Example 4.3.11: `D(z) = (z - 2)(z^2 - 0.4z + 0.2)` (golden `002.4.3.11.poles`).
/// ```
/// use zplane_poly::{Poly, Q, roots::factorization_text};
/// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// assert_eq!(factorization_text(&d, &d.exact_roots()), "(z - 2)(z^2 - 0.4z + 0.2)");
/// ```
#[must_use]
pub fn factorization_text(p: &Poly<Q>, e: &ExactRoots) -> String {
    let var = p.var();
    let mut parts: Vec<(Poly<Q>, usize)> = Vec::new();
    // A root at zero first (`z(z - 1)`), then the rational roots in
    // descending order, matching the root table.
    let mut rational: Vec<&(Q, usize)> = e.rational.iter().rev().collect();
    rational.sort_by_key(|(q, _)| !q.is_zero());
    for (q, m) in rational {
        parts.push((Poly::linear_root(q.clone()).with_var(var), *m));
    }
    for f in &e.factors {
        parts.push((f.poly.clone().with_var(var), f.multiplicity));
    }
    let lc = p.leading_coeff();
    let mut s = String::new();
    if lc == -Q::one() {
        s.push('-');
    } else if !lc.is_one() {
        s.push_str(&q_to_string(&lc));
    }
    let single = parts.len() == 1 && parts[0].1 == 1 && s.is_empty();
    for (f, m) in &parts {
        let text = f.to_string();
        // A bare variable (`z`) needs no parentheses.
        if text.len() == 1 || single {
            s.push_str(&text);
        } else {
            s.push('(');
            s.push_str(&text);
            s.push(')');
        }
        if *m > 1 {
            s.push_str(&format!("^{m}"));
        }
    }
    if parts.is_empty() {
        s = q_to_string(&lc);
    }
    s
}

/// Splits a non-negative rational `d` as `(a, r)` with `sqrt(d) = a sqrt(r)`,
/// `a` rational and `r` a square-free integer (`r = 1` when `d` is a
/// square). `None` when the numbers are too large to factor by trial
/// division quickly.
fn sqrt_parts(d: &Q) -> Option<(Q, BigInt)> {
    // sqrt(p/q) = sqrt(p q)/q.
    let (p, q) = (d.numer().clone(), d.denom().clone());
    let mut n = &p * &q;
    if n.bits() > 64 {
        // Too large to factor by trial division, but a perfect square (as
        // `1e-40 = (1e-20)^2`) still has an exact root.
        let s = n.sqrt();
        return (&s * &s == n).then(|| (Q::new(s, q), BigInt::one()));
    }
    let mut outside = BigInt::one();
    let mut inside = BigInt::one();
    let mut k = BigInt::from(2);
    while &k * &k <= n {
        let k2 = &k * &k;
        while (&n % &k2).is_zero() {
            n /= &k2;
            outside *= &k;
        }
        if (&n % &k).is_zero() {
            n /= &k;
            inside *= &k;
        }
        k += 1;
        if k > BigInt::from(1_000_000) {
            return None;
        }
    }
    inside *= n;
    // A perfect square left over (cannot happen after the loop, but keep it exact).
    let s = inside.sqrt();
    if &s * &s == inside {
        outside *= s;
        inside = BigInt::one();
    }
    Some((Q::new(outside, q), inside))
}

/// The closed-form parts of a monic quadratic `z^2 + b z + c`'s roots
/// `re ± a sqrt(r)` (times `j` when `disc < 0`): `re = -b/2`,
/// `disc = b^2/4 - c`, `sqrt(|disc|) = a sqrt(r)`. The common work of
/// the trees and the values of [`quadratic_roots`]; `None` as there.
struct QuadParts {
    re: Q,
    disc: Q,
    a: Q,
    r: BigInt,
}

fn quad_parts(f: &Poly<Q>) -> Option<QuadParts> {
    if f.degree() != Some(2) || !f.leading_coeff().is_one() {
        return None;
    }
    let (b, c) = (f.coeff(1), f.coeff(0));
    let re = -&b / Q::from_integer(2.into());
    let disc = &b * &b / Q::from_integer(4.into()) - &c;
    let (a, r) = sqrt_parts(&disc.abs())?;
    Some(QuadParts { re, disc, a, r })
}

/// `a sqrt(r)` as a presentation tree: `sqrt(23)/10`, `3 sqrt(2)/4`, or the
/// rational `a` alone when `r = 1`.
fn surd_expr(a: &Q, r: &BigInt) -> Expr {
    if r.is_one() {
        return Expr::exact(a.clone());
    }
    let root = Expr::call("sqrt", Expr::exact(Q::from_integer(r.clone())));
    let (n, d) = (a.numer(), a.denom());
    let head = Expr::product(vec![Expr::exact(Q::from_integer(n.clone())), root]);
    Expr::frac(head, Expr::exact(Q::from_integer(d.clone())))
}

/// The two closed forms of [`quadratic_roots`] as presentation trees, in the
/// same order: `-b/2 ± a sqrt(r)` for a real pair, `-b/2 ± a sqrt(r) j`
/// for a complex one. `None` where [`quadratic_roots`] gives `None`.
///
/// # Examples
/// The zeros of Example 4.3.11, `1/2 ± sqrt(23)/10` (golden `002.4.3.11.zeros`),
/// and the poles `0.2 ± 0.4j` (golden `002.4.3.11.poles`).
/// ```
/// use zplane_poly::expr::NumFormat;
/// use zplane_poly::{Poly, Q, roots::quadratic_root_exprs};
/// let f = NumFormat::default();
/// let [p, m] = quadratic_root_exprs(&"z^2 - z + 0.02".parse::<Poly<Q>>()?).unwrap();
/// assert_eq!(p.latex(&f), "0.5 + \\frac{\\sqrt{23}}{10}");
/// assert_eq!(m.latex(&f), "0.5 - \\frac{\\sqrt{23}}{10}");
/// let [p, _] = quadratic_root_exprs(&"z^2 - 0.4z + 0.2".parse::<Poly<Q>>()?).unwrap();
/// assert_eq!(p.latex(&f), "0.2 + 0.4 j");
/// # Ok::<(), zplane_poly::ParseError>(())
/// ```
#[must_use]
pub fn quadratic_root_exprs(f: &Poly<Q>) -> Option<[Expr; 2]> {
    quad_parts(f).map(|q| root_exprs(&q))
}

/// The trees of [`quadratic_root_exprs`] from the split parts.
fn root_exprs(q: &QuadParts) -> [Expr; 2] {
    let QuadParts { re, disc, a, r } = q;
    let form = |minus| quadratic_surd_expr(re, a, r, disc.is_negative(), minus);
    [form(false), form(true)]
}

/// The closed form `re + a sqrt(r)` (`re - a sqrt(r)` when `minus`), the
/// surd times `j` when `imaginary`, as a presentation tree: `re = 0` is left
/// out, `r = 1` leaves the rational `a` alone. The one tree of the roots of
/// quadratics, for [`quadratic_root_exprs`] and for callers that split the
/// discriminant themselves; `a` is taken as positive (its sign is `minus`),
/// `r` as a square-free integer.
///
/// # Examples
/// ```
/// use num_bigint::BigInt;
/// use zplane_poly::expr::NumFormat;
/// use zplane_poly::{Q, roots::quadratic_surd_expr};
/// let f = NumFormat::default();
/// let (half, three) = (Q::new(1.into(), 2.into()), BigInt::from(3));
/// let e = quadratic_surd_expr(&half, &half, &three, true, true);
/// assert_eq!(e.text(&f), "0.5 - (sqrt(3)/2)j");
/// assert_eq!(e.latex(&f), "0.5 - \\frac{\\sqrt{3}}{2} j");
/// let zero = Q::from_integer(0.into());
/// let e = quadratic_surd_expr(&zero, &Q::from_integer(2.into()), &BigInt::from(1), true, false);
/// assert_eq!(e.text(&f), "2j");
/// ```
#[must_use]
pub fn quadratic_surd_expr(re: &Q, a: &Q, r: &BigInt, imaginary: bool, minus: bool) -> Expr {
    let mut s = surd_expr(a, r);
    if imaginary {
        s = Expr::product(vec![s, Expr::symbol("j")]);
    }
    if minus {
        s = s.negate();
    }
    if re.is_zero() { s } else { Expr::sum(vec![Expr::exact(re.clone()), s]) }
}

/// The two roots of a monic quadratic `z^2 + b z + c` in closed form, each
/// with its value: `-b/2 ± sqrt(b^2/4 - c)`. The first has the larger real
/// part, or the positive imaginary part. `None` for another polynomial, or
/// when the discriminant's numbers are too large to split off their square
/// part by trial division (more than 64 bits, or a factor above 10^6).
///
/// # Examples
/// The zeros of Example 4.3.11, `1/2 ± sqrt(23)/10` (golden `002.4.3.11.zeros`).
/// ```
/// use zplane_poly::{Poly, Q, roots::quadratic_roots};
/// let f: Poly<Q> = "z^2 - z + 0.02".parse().unwrap();
/// let [(p, pv), (m, _)] = quadratic_roots(&f).unwrap();
/// assert_eq!((p.as_str(), m.as_str()), ("0.5 + sqrt(23)/10", "0.5 - sqrt(23)/10"));
/// assert!((pv.re - 0.9795831523).abs() < 1e-9);
/// ```
#[must_use]
pub fn quadratic_roots(f: &Poly<Q>) -> Option<[(String, Complex64); 2]> {
    let parts = quad_parts(f)?;
    let [pv, mv] = root_values(&parts)?;
    let text = |e: &Expr| e.text(&NumFormat::default());
    let [p, m] = root_exprs(&parts);
    Some([(text(&p), pv), (text(&m), mv)])
}

/// The values of the two roots of [`quadratic_roots`] from the split
/// parts, in `f64` arithmetic (a few units of rounding).
fn root_values(q: &QuadParts) -> Option<[Complex64; 2]> {
    let QuadParts { re, disc, a, r } = q;
    let re_f = q_to_f64(re);
    let mag = q_to_f64(a) * r.to_f64()?.sqrt();
    Some(if disc.is_negative() {
        [Complex64::new(re_f, mag), Complex64::new(re_f, -mag)]
    } else {
        [Complex64::new(re_f + mag, 0.0), Complex64::new(re_f - mag, 0.0)]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn factorization_of_example_4_3_11() {
        // D(z) = (z - 2)(z^2 - 0.4z + 0.2) (golden 002.4.3.11.poles).
        let d = q("z^3 - 2.4z^2 + z - 0.4");
        assert_eq!(factorization_text(&d, &d.exact_roots()), "(z - 2)(z^2 - 0.4z + 0.2)");
        let p = q("2(z - 0.5)^2 (z + 1) z");
        assert_eq!(factorization_text(&p, &p.exact_roots()), "2z(z - 0.5)^2(z + 1)");
        let p = q("-(z^2 + 1)");
        assert_eq!(factorization_text(&p, &p.exact_roots()), "-(z^2 + 1)");
        let p = q("z^2 + 1");
        assert_eq!(factorization_text(&p, &p.exact_roots()), "z^2 + 1");
    }

    #[test]
    fn huge_perfect_square_discriminants_keep_their_closed_form() {
        // z^2 + 10^-40 is irreducible over Q and its roots are exactly
        // ±10^-20 j (closed form: sqrt(10^-40) = 10^-20); p*q = 10^40 is past
        // the trial-division bound, but a perfect square. z^2 + 10^-640:
        // ±10^-320 j, whose float is subnormal. z^2 + 2*10^-40 has the
        // non-square p*q = 2*10^40 and no closed form (numeric only).
        let [(p, pv), (m, _)] = quadratic_roots(&q("z^2 + 1e-40")).unwrap();
        let tenth20 = format!("1/1{}", "0".repeat(20));
        assert_eq!((p, m), (format!("({tenth20})j"), format!("-({tenth20})j")));
        assert_eq!((pv.re, pv.im), (0.0, 1e-20));
        let [(p, pv), _] = quadratic_roots(&q("z^2 + 1e-640")).unwrap();
        assert_eq!(p, format!("(1/1{})j", "0".repeat(320)));
        assert_eq!(pv.im.to_bits(), 1e-320f64.to_bits());
        assert!(quadratic_roots(&q("z^2 + 2e-40")).is_none());
    }

    #[test]
    fn a_quadratic_s_roots_take_its_two_forms_by_rank() {
        // The factor z^2 - z + 0.02 with both numeric roots given as the same
        // value (as two roots that round alike would be): the rows still
        // carry the two forms 0.5 ± sqrt(23)/10, + first, and the text is
        // the tree's.
        use crate::roots::ExactFactor;
        let v = Complex64::new(0.5, 0.0);
        let e = ExactRoots {
            rational: Vec::new(),
            factors: vec![ExactFactor {
                poly: q("z^2 - z + 0.02"),
                multiplicity: 1,
                roots: vec![v, v],
            }],
        };
        let rows = e.forms();
        let t: Vec<&str> = rows.iter().map(|r| r.exact.as_deref().unwrap()).collect();
        assert_eq!(t, ["0.5 + sqrt(23)/10", "0.5 - sqrt(23)/10"]);
        let f = NumFormat::default();
        assert!(rows.iter().all(|r| r.exact_expr.as_ref().map(|x| x.text(&f)) == r.exact));
    }

    #[test]
    fn closed_forms_of_quadratic_roots() {
        // Zeros of Example 4.3.11: 1/2 ± sqrt(23)/10 (golden 002.4.3.11.zeros).
        let [(p, pv), (m, mv)] = quadratic_roots(&q("z^2 - z + 0.02")).unwrap();
        assert_eq!((p.as_str(), m.as_str()), ("0.5 + sqrt(23)/10", "0.5 - sqrt(23)/10"));
        assert!((pv.re - 0.9795831523).abs() < 1e-9 && (mv.re - 0.02041684767).abs() < 1e-9);
        // Poles 0.2 ± 0.4j, exactly (golden 002.4.3.11.poles).
        let [(p, _), (m, _)] = quadratic_roots(&q("z^2 - 0.4z + 0.2")).unwrap();
        assert_eq!((p.as_str(), m.as_str()), ("0.2 + 0.4j", "0.2 - 0.4j"));
        // Example 4.5.2: 1 ± j/2 (golden 002.4.5.2).
        let [(p, _), _] = quadratic_roots(&q("z^2 - 2z + 5/4")).unwrap();
        assert_eq!(p, "1 + 0.5j");
        // An irrational imaginary part, and a purely imaginary pair.
        let [(p, pv), _] = quadratic_roots(&q("z^2 - z + 1")).unwrap();
        assert_eq!(p, "0.5 + (sqrt(3)/2)j");
        assert!((pv.im - 3f64.sqrt() / 2.0).abs() < 1e-15);
        let [(p, _), (m, _)] = quadratic_roots(&q("z^2 + 8")).unwrap();
        assert_eq!((p.as_str(), m.as_str()), ("(2 sqrt(2))j", "-(2 sqrt(2))j"));
    }
}
