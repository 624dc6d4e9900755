//! Exact descriptions of roots for display: each root with its exact form
//! where known (rational roots exactly, the roots of quadratic factors in
//! closed form, `0.5 + sqrt(23)/10`), and the factorization over the
//! rationals as text.

use num_bigint::BigInt;
use num_complex::Complex64;
use num_traits::{One, Signed, Zero};

use super::exact::q_sqrt_f64;
use super::{ExactRoots, RootOptions};
use crate::bigint::square_split;
use crate::coeff::{Q, Tol, q_to_f64, q_to_string};
use crate::expr::{Expr, NumFormat};
use crate::poly::Poly;

/// A root with its multiplicity and, where known, its exact form.
///
/// The exact form is held once, as a presentation tree
/// ([`exact_expr`](Self::exact_expr)); its text ([`exact`](Self::exact)),
/// LaTeX and MathML are written from it, so they cannot disagree.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "(z - 2)(z^2 - 0.4z + 0.2)".parse().unwrap();
/// let r = p.root_forms();
/// assert_eq!(r[0].exact().as_deref(), Some("2"));
/// assert_eq!(r[1].exact().as_deref(), Some("0.2 + 0.4j"));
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
    /// The exact value as a presentation tree, where known (`0.2 + 0.4j`,
    /// `0.5 + sqrt(23)/10`, `(sqrt(3)/2)j`): the text, LaTeX and MathML
    /// render from it.
    pub exact_expr: Option<Expr>,
}

impl RootForm {
    /// The exact value as text, where known: [`exact_expr`](Self::exact_expr)
    /// written by [`Expr::text`] with the default format (`0.2 + 0.4j`,
    /// `0.5 + sqrt(23)/10`, `(sqrt(3)/2)j`).
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::{Q, expr::Expr, roots::RootForm};
    /// let half = Q::new(1.into(), 2.into());
    /// let r = RootForm { value: Complex64::new(0.5, 0.0), multiplicity: 2, exact_expr: Some(Expr::exact(half)) };
    /// assert_eq!(r.exact().as_deref(), Some("0.5"));
    /// let numeric = RootForm { exact_expr: None, ..r };
    /// assert_eq!(numeric.exact(), None);
    /// ```
    #[must_use]
    pub fn exact(&self) -> Option<String> {
        self.exact_expr.as_ref().map(|e| e.text(&NumFormat::default()))
    }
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
/// assert!(small.root_forms().iter().any(|r| r.exact().as_deref() == Some("1")));
/// // ... above it every root is numeric (and still all there).
/// let big: Poly<Q> = format!("(z - 1)(z^{FACTOR_ROOTS_DEGREE} + 1/2)").parse().unwrap();
/// let forms = big.root_forms();
/// assert_eq!(forms.len(), FACTOR_ROOTS_DEGREE + 1);
/// assert!(forms.iter().all(|r| r.exact_expr.is_none()));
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
    /// by decreasing real part, then decreasing imaginary part.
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
    /// assert_eq!(r[0].exact().as_deref(), Some("0.5 + sqrt(23)/10"));
    /// assert_eq!(r[1].exact().as_deref(), Some("0.5 - sqrt(23)/10"));
    /// ```
    #[must_use]
    pub fn forms(&self) -> Vec<RootForm> {
        let mut rows: Vec<RootForm> = self
            .rational
            .iter()
            .map(|(q, m)| RootForm {
                value: q_to_f64(q).into(),
                multiplicity: *m,
                exact_expr: Some(Expr::exact(q.clone())),
            })
            .collect();
        for f in &self.factors {
            let trees = quadratic_root_exprs(&f.poly);
            for (i, &value) in f.roots.iter().enumerate() {
                let tree = trees.as_ref().and_then(|t| t.get(i)).cloned();
                rows.push(RootForm { value, multiplicity: f.multiplicity, exact_expr: tree });
            }
        }
        sort_forms(&mut rows);
        rows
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
    /// assert_eq!((r.len(), r[0].multiplicity, r[0].exact().as_deref()), (1, 2, Some("0.5")));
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
                    rows.push(RootForm { value: r.value, multiplicity: m, exact_expr: None });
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

/// Splits a non-negative rational `d` as `(a, r)` with `sqrt(d) = a sqrt(r)`
/// exactly, `a` rational and `r` a positive integer (`r = 1` when `d` is a
/// square): `sqrt(p/q) = sqrt(p q)/q` and the square part of `p q` taken out
/// by [`square_split`], so `r` is square-free except where that leaves part
/// of it unfactored (a part above 2^64 with no prime factor up to
/// [`SQUARE_TRIAL_BOUND`](crate::bigint::SQUARE_TRIAL_BOUND): then the form
/// is exact but `r` may keep a square of a larger prime).
fn sqrt_parts(d: &Q) -> (Q, BigInt) {
    let s = square_split(&(d.numer() * d.denom()));
    (Q::new(s.root, d.denom().clone()), s.free)
}

/// The closed-form parts of a monic quadratic `z^2 + b z + c`'s roots
/// `re ± a sqrt(r)` (times `j` when `disc < 0`): `re = -b/2`,
/// `disc = b^2/4 - c`, `sqrt(|disc|) = a sqrt(r)`. The common work of
/// the trees and the values of [`quadratic_roots`]; `None` as there.
struct QuadParts {
    re: Q,
    c: Q,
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
    let (a, r) = sqrt_parts(&disc.abs());
    Some(QuadParts { re, c, disc, a, r })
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
    let QuadParts { re, disc, a, r, .. } = q;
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
/// with its value: `-b/2 ± sqrt(b^2/4 - c)`, the square part of the
/// discriminant taken out exactly (as [`quadratic_root_exprs`] writes them).
/// The first has the larger real part, or the positive imaginary part.
/// `None` for another polynomial.
///
/// The values are within a few units of rounding of the exact roots, each
/// part relative to itself (where it is in the range of `f64`): the square
/// root of the discriminant is correctly rounded, the root of larger
/// magnitude of a real pair is `-b/2 ± sqrt(disc)` without cancellation and
/// the other is `c` divided by it, so a tiny root keeps its digits.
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
    let [pv, mv] = root_values(&parts);
    let text = |e: &Expr| e.text(&NumFormat::default());
    let [p, m] = root_exprs(&parts);
    Some([(text(&p), pv), (text(&m), mv)])
}

/// The values of the two roots of [`quadratic_roots`] from the split
/// parts, `+` first (accuracy as documented there).
fn root_values(q: &QuadParts) -> [Complex64; 2] {
    let QuadParts { re, c, disc, .. } = q;
    let re_f = q_to_f64(re);
    let mag = q_sqrt_f64(&disc.abs());
    if disc.is_negative() {
        return [Complex64::new(re_f, mag), Complex64::new(re_f, -mag)];
    }
    // Vieta: the product of the roots is c.
    let big = if re.is_negative() { re_f - mag } else { re_f + mag };
    let small = if big == 0.0 { 0.0 } else { q_to_f64(c) / big };
    let (plus, minus) = if re.is_negative() { (small, big) } else { (big, small) };
    [Complex64::new(plus, 0.0), Complex64::new(minus, 0.0)]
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
        // ±10^-320 j, whose float is subnormal. z^2 + 2*10^-40: p*q =
        // 2*10^40 = (10^20)^2 * 2, so ±sqrt(2)*10^-20 j, the imaginary part
        // 1.414213562373095e-20 correctly rounded (mpmath,
        // benches/peers/square_split_sympy.py).
        let [(p, pv), (m, _)] = quadratic_roots(&q("z^2 + 1e-40")).unwrap();
        let tenth20 = format!("1/1{}", "0".repeat(20));
        assert_eq!((p, m), (format!("({tenth20})j"), format!("-({tenth20})j")));
        assert_eq!((pv.re, pv.im), (0.0, 1e-20));
        let [(p, pv), _] = quadratic_roots(&q("z^2 + 1e-640")).unwrap();
        assert_eq!(p, format!("(1/1{})j", "0".repeat(320)));
        assert_eq!(pv.im.to_bits(), 1e-320f64.to_bits());
        let [(p, pv), (m, mv)] = quadratic_roots(&q("z^2 + 2e-40")).unwrap();
        let surd = format!("sqrt(2)/1{}", "0".repeat(20));
        assert_eq!((p, m), (format!("({surd})j"), format!("-({surd})j")));
        assert_eq!((pv, mv), (Complex64::new(0.0, 1.414213562373095e-20), pv.conj()));
    }

    #[test]
    fn closed_forms_past_the_old_trial_division_bound() {
        // z^2 - 2z + 1 - 2*10^-40 = (z - 1)^2 - 2*10^-40: the roots
        // 1 ± sqrt(2)*10^-20 (by hand), whose values both round to 1.0
        // (mpmath, benches/peers/square_split_sympy.py); the closed forms
        // still tell them apart.
        let [(p, pv), (m, mv)] = quadratic_roots(&q("z^2 - 2z + 1 - 2e-40")).unwrap();
        let surd = format!("sqrt(2)/1{}", "0".repeat(20));
        assert_eq!((p, m), (format!("1 + {surd}"), format!("1 - {surd}")));
        assert_eq!((pv.re, mv.re), (1.0, 1.0));
        // z^2 - 2z + 10^-40: disc = 1 - 10^-40, whose p*q = (10^40 - 1)10^40
        // splits as (3 * 10^20)^2 * r, r = 11...1 (forty ones, square-free:
        // SymPy's factorint), so the roots are 1 ± 3 sqrt(r)/10^20; the
        // small one is 5e-41 (mpmath) by Vieta, where 1 - sqrt(disc) in f64
        // would be 0.
        let [(p, pv), (m, mv)] = quadratic_roots(&q("z^2 - 2z + 1e-40")).unwrap();
        let ones = "1".repeat(40);
        let surd = format!("3 sqrt({ones})/1{}", "0".repeat(20));
        assert_eq!((p, m), (format!("1 + {surd}"), format!("1 - {surd}")));
        assert_eq!((pv.re, mv.re), (2.0, 5e-41));
        // z^2 + 10^10 z + 1: roots -1e-10 and -1e10 (mpmath), the small
        // one by Vieta again, on the negative side.
        let [(_, pv), (_, mv)] = quadratic_roots(&q("z^2 + 1e10z + 1")).unwrap();
        assert_eq!((pv.re, mv.re), (-1e-10, -1e10));
    }

    #[test]
    fn a_quadratic_s_roots_take_its_two_forms_by_rank() {
        // The factor z^2 - z + 0.02 with both numeric roots given as the same
        // value (as two roots that round alike would be): the rows still
        // carry the two forms 0.5 ± sqrt(23)/10, + first.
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
        let t: Vec<String> = rows.iter().map(|r| r.exact().unwrap()).collect();
        assert_eq!(t, ["0.5 + sqrt(23)/10", "0.5 - sqrt(23)/10"]);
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
