//! Exact real algebraic numbers.
//!
//! An [`AlgNum`] is a rational, or the unique root of a square-free integer
//! polynomial with no rational roots inside an open isolating interval with
//! rational endpoints that are not roots. Isolation is by Descartes' rule of
//! signs with bisection, in integers (see the `isolate` module). A root `r` of
//! an integer polynomial with leading coefficient `l` is rational only if
//! `l·r` is an integer, so refining an interval below width `1/|l|` leaves at
//! most one candidate `k/l` to test exactly: rational roots are always
//! recognised (a polynomial with no root modulo some small prime has no
//! rational root, which skips the refinement for most irreducible factors).

use std::cmp::Ordering;
use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use zplane_poly::coeff::q_to_f64;
use zplane_poly::expr::{Expr, Fence, NumFormat, Rel, SciStyle, format_real};
use zplane_poly::roots::quadratic_surd_expr;
use zplane_poly::{Poly, Q, Var};

/// An exact real algebraic number.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::region::AlgNum;
/// let p: Poly<Q> = "z^2 - 2".parse().unwrap();
/// let roots = AlgNum::real_roots(&p);
/// assert_eq!(roots.len(), 2);
/// assert_eq!(roots[1].to_string(), "sqrt(2)");
/// assert!((roots[1].to_f64() - 2f64.sqrt()).abs() < 1e-15);
/// ```
#[derive(Clone)]
pub enum AlgNum {
    /// A rational number.
    Rational(Q),
    /// The root of `poly` in the open interval `(lo, hi)`.
    Root {
        /// The minimal polynomial: irreducible over `Q` of degree at least 2,
        /// primitive with integer coefficients and a positive leading
        /// coefficient (its variable name is irrelevant). Built by
        /// [`AlgNum::root_in`], which makes it so.
        poly: Poly<Q>,
        /// Lower end of the isolating interval (not a root).
        lo: Q,
        /// Upper end of the isolating interval (not a root).
        hi: Q,
    },
    /// A real root of a polynomial whose coefficients contain known
    /// constants (`exp(-1)`): transcendental, so never equal to a rational
    /// or an algebraic number. See [`ConstRoot`](crate::region::ConstRoot).
    Const(Box<crate::constregion::ConstRoot>),
}

impl PartialEq for AlgNum {
    /// Equality of values (exact), whatever intervals isolate them.
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (AlgNum::Rational(a), AlgNum::Rational(b)) => a == b,
            (AlgNum::Root { poly: p1, .. }, AlgNum::Root { poly: p2, .. }) => {
                // Equal numbers have the same minimal polynomial.
                p1 == p2 && self.cmp_exact(other) == Ordering::Equal
            }
            (AlgNum::Const(a), AlgNum::Const(b)) => a.cmp_root(b) == Ordering::Equal,
            _ => false,
        }
    }
}

impl Eq for AlgNum {}

impl std::hash::Hash for AlgNum {
    /// Hashes the value's invariants (the rational, or the minimal
    /// polynomial), never the isolating interval, so equal numbers hash alike.
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        match self {
            AlgNum::Rational(q) => {
                0u8.hash(state);
                q.hash(state);
            }
            AlgNum::Root { poly, .. } => {
                1u8.hash(state);
                poly.coeffs().hash(state);
            }
            // Equal roots may come from different polynomials.
            AlgNum::Const(_) => 2u8.hash(state),
        }
    }
}

fn q_sign(x: &Q) -> i32 {
    if x.is_positive() {
        1
    } else if x.is_negative() {
        -1
    } else {
        0
    }
}

/// The sign of `p(x)`; `p` has integer coefficients (every polynomial an
/// [`AlgNum`] holds does), evaluated without rational arithmetic.
fn sign_at(p: &Poly<Q>, x: &Q) -> i32 {
    if p.coeffs().iter().all(|c| c.denom().is_one()) {
        let c: Vec<BigInt> = p.coeffs().iter().map(|c| c.numer().clone()).collect();
        return crate::isolate::sign_at(&c, x);
    }
    q_sign(&p.eval(x))
}

fn half() -> Q {
    Q::new(BigInt::one(), BigInt::from(2))
}

/// The primitive integer associate with a positive leading coefficient.
pub(crate) fn primitive_q(p: &Poly<Q>) -> Poly<Q> {
    if p.is_zero() {
        return p.clone();
    }
    let mut l = BigInt::one();
    for c in p.coeffs() {
        l = l.lcm(c.denom());
    }
    let mut g = BigInt::zero();
    for c in p.coeffs() {
        g = g.gcd(&(c.numer() * (&l / c.denom())));
    }
    let mut s = Q::new(l, g);
    if p.leading_coeff().is_negative() {
        s = -s;
    }
    p.map(|c| c * &s)
}

/// Bisects an isolating interval once (`p` changes sign on it). Returns the
/// rational root if the midpoint hits it.
pub(crate) fn bisect(p: &Poly<Q>, lo: &mut Q, hi: &mut Q) -> Option<Q> {
    crate::isolate::halve(|x| sign_at(p, x), lo, hi)
}

impl AlgNum {
    /// The distinct real roots of `p`, ascending; rational roots are
    /// [`AlgNum::Rational`], the others carry their minimal polynomial (an
    /// irreducible factor of `p`, from [`Poly::factor`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::AlgNum;
    /// let p: Poly<Q> = "z^2 - 4".parse().unwrap();
    /// let roots = AlgNum::real_roots(&p);
    /// assert_eq!(roots, [AlgNum::Rational("-2".parse().unwrap()), AlgNum::Rational("2".parse().unwrap())]);
    /// ```
    #[must_use]
    pub fn real_roots(p: &Poly<Q>) -> Vec<AlgNum> {
        use crate::isolate::{IsoRoot, isolate};
        if p.degree().unwrap_or(0) == 0 {
            return Vec::new();
        }
        let mut out = Vec::new();
        for (f, _) in p.factor().factors {
            if f.degree() == Some(1) {
                out.push(AlgNum::Rational(-f.coeff(0) / f.coeff(1)));
                continue;
            }
            let z: Vec<BigInt> = f.coeffs().iter().map(|c| c.numer().clone()).collect();
            for r in isolate(&z) {
                out.push(match r {
                    IsoRoot::Exact(x) => AlgNum::Rational(x),
                    IsoRoot::Between(lo, hi) => AlgNum::Root { poly: f.clone(), lo, hi },
                });
            }
        }
        out.sort_by(AlgNum::cmp_exact);
        out
    }

    /// The real root of a square-free `p` isolated by the open interval
    /// `(lo, hi)` (ends not roots, exactly one root of `p` inside), in
    /// canonical form: rational, or with its minimal polynomial, the one
    /// irreducible factor of `p` that changes sign on the interval.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::AlgNum;
    /// // x^4 - 2x^2 - 15 = (x^2 - 5)(x^2 + 3): the root in (0, 8) is sqrt(5).
    /// let p: Poly<Q> = "z^4 - 2z^2 - 15".parse().unwrap();
    /// let r = AlgNum::root_in(&p, Q::from_integer(0.into()), Q::from_integer(8.into()));
    /// assert_eq!(r.to_string(), "sqrt(5)");
    /// assert_eq!(r, AlgNum::real_roots(&"z^2 - 5".parse().unwrap())[1]);
    /// ```
    #[must_use]
    pub fn root_in(p: &Poly<Q>, lo: Q, hi: Q) -> AlgNum {
        let factors: Vec<Poly<Q>> = p.factor().factors.into_iter().map(|(f, _)| f).collect();
        AlgNum::root_among(&factors, p, lo, hi)
    }

    /// [`AlgNum::root_in`] with the irreducible factors of `p` given (so a
    /// polynomial with several isolated roots is factored once).
    pub(crate) fn root_among(factors: &[Poly<Q>], p: &Poly<Q>, lo: Q, hi: Q) -> AlgNum {
        let f = factors
            .iter()
            .find(|f| sign_at(f, &lo) * sign_at(f, &hi) < 0)
            .cloned()
            .unwrap_or_else(|| primitive_q(p));
        if f.degree() == Some(1) {
            return AlgNum::Rational(-f.coeff(0) / f.coeff(1));
        }
        AlgNum::Root { poly: f, lo, hi }
    }

    /// The rational value, if rational.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::AlgNum;
    /// let sqrt2 = AlgNum::real_roots(&"z^2 - 2".parse().unwrap())[1].clone();
    /// assert_eq!(sqrt2.as_rational(), None);
    /// let half: zplane_poly::Q = "1/2".parse().unwrap();
    /// assert_eq!(AlgNum::Rational(half.clone()).as_rational(), Some(&half));
    /// ```
    #[must_use]
    pub fn as_rational(&self) -> Option<&Q> {
        match self {
            AlgNum::Rational(q) => Some(q),
            AlgNum::Root { .. } | AlgNum::Const(_) => None,
        }
    }

    /// The nearest `f64` (correctly rounded): the isolating interval is
    /// bisected until both its ends round to the same double, which the
    /// value between them then rounds to as well (an irrational number is
    /// never halfway between two doubles).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::AlgNum;
    /// assert_eq!(AlgNum::Rational("1/4".parse().unwrap()).to_f64(), 0.25);
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> f64 {
        match self {
            AlgNum::Rational(q) => q_to_f64(q),
            AlgNum::Root { poly, lo, hi } => {
                let (mut lo, mut hi) = (lo.clone(), hi.clone());
                // 2,200 halvings take any interval of doubles to one ulp.
                for _ in 0..2200 {
                    let (a, b) = (q_to_f64(&lo), q_to_f64(&hi));
                    if a.to_bits() == b.to_bits() {
                        return a;
                    }
                    if let Some(r) = bisect(poly, &mut lo, &mut hi) {
                        return q_to_f64(&r);
                    }
                }
                q_to_f64(&((&lo + &hi) * half()))
            }
            AlgNum::Const(c) => c.to_f64(),
        }
    }

    /// Exact comparison.
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_sym::region::AlgNum;
    /// let sqrt2 = AlgNum::real_roots(&"z^2 - 2".parse().unwrap())[1].clone();
    /// assert_eq!(sqrt2.cmp_exact(&AlgNum::Rational("3/2".parse().unwrap())), Ordering::Less);
    /// ```
    #[must_use]
    pub fn cmp_exact(&self, other: &AlgNum) -> Ordering {
        match (self, other) {
            (AlgNum::Const(c), o) => c.cmp_alg(o),
            (o, AlgNum::Const(c)) => c.cmp_alg(o).reverse(),
            (AlgNum::Rational(a), AlgNum::Rational(b)) => a.cmp(b),
            (AlgNum::Rational(q), r @ AlgNum::Root { .. }) => r.cmp_q(q).reverse(),
            (r @ AlgNum::Root { .. }, AlgNum::Rational(q)) => r.cmp_q(q),
            (
                AlgNum::Root { poly: p1, lo: l1, hi: h1 },
                AlgNum::Root { poly: p2, lo: l2, hi: h2 },
            ) => {
                let g = p1.gcd(p2);
                let (mut l1, mut h1, mut l2, mut h2) =
                    (l1.clone(), h1.clone(), l2.clone(), h2.clone());
                loop {
                    if h1 <= l2 {
                        return Ordering::Less;
                    }
                    if h2 <= l1 {
                        return Ordering::Greater;
                    }
                    let (lo, hi) = (l1.clone().max(l2.clone()), h1.clone().min(h2.clone()));
                    // A common root in the overlap is the root of both.
                    if g.degree().unwrap_or(0) > 0 && sign_at(&g, &lo) * sign_at(&g, &hi) < 0 {
                        return Ordering::Equal;
                    }
                    // No rational roots, so bisection never hits one.
                    let _ = bisect(p1, &mut l1, &mut h1);
                    let _ = bisect(p2, &mut l2, &mut h2);
                }
            }
        }
    }

    /// Compares a root with a rational.
    fn cmp_q(&self, q: &Q) -> Ordering {
        match self {
            AlgNum::Rational(r) => r.cmp(q),
            AlgNum::Const(c) => c.cmp_q(q),
            AlgNum::Root { poly, lo, hi } => {
                if q <= lo {
                    return Ordering::Greater;
                }
                if q >= hi {
                    return Ordering::Less;
                }
                let s = sign_at(poly, q);
                if s == 0 {
                    return Ordering::Equal;
                }
                // Same sign as at `lo`: the root lies in (q, hi).
                if s == sign_at(poly, lo) { Ordering::Greater } else { Ordering::Less }
            }
        }
    }

    /// Compares with a rational, exactly.
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_sym::region::AlgNum;
    /// let sqrt2 = AlgNum::real_roots(&"z^2 - 2".parse().unwrap())[1].clone();
    /// assert_eq!(sqrt2.cmp_rational(&"7/5".parse().unwrap()), Ordering::Greater);
    /// ```
    #[must_use]
    pub fn cmp_rational(&self, q: &Q) -> Ordering {
        self.cmp_q(q)
    }

    /// `(a, b, c, d)` with the value `(a + b sqrt(d)) / c` for a root of a
    /// quadratic (`c > 0`, `d > 1` with its square part taken out by
    /// [`split_square`]).
    fn quadratic_surd(&self) -> Option<(BigInt, BigInt, BigInt, BigInt)> {
        let AlgNum::Root { poly, .. } = self else {
            return None;
        };
        if poly.degree() != Some(2) {
            return None;
        }
        let c2: Vec<BigInt> = poly.coeffs().iter().map(Q::to_integer).collect();
        let (c, b, a) = (&c2[0], &c2[1], &c2[2]);
        let disc: BigInt = b * b - BigInt::from(4) * a * c;
        let (k, d) = split_square(&disc);
        // The two roots are symmetric about -b/(2a).
        let centre = Q::new(-b.clone(), BigInt::from(2) * a);
        let plus = self.cmp_q(&centre) == Ordering::Greater;
        let (mut x, mut y, mut z) = (-b.clone(), if plus { k } else { -k }, BigInt::from(2) * a);
        if z.is_negative() {
            x = -x;
            y = -y;
            z = -z;
        }
        let g = x.gcd(&y).gcd(&z);
        Some((x / &g, y / &g, z / &g, d))
    }
}

/// `n = k^2 d` with the square part of `n` taken out by the workspace's
/// one square split, [`zplane_poly::bigint::square_split`] (`d` is
/// square-free unless a part above 2^64 stays unfactored, see there).
pub(crate) fn split_square(n: &BigInt) -> (BigInt, BigInt) {
    let s = zplane_poly::bigint::square_split(n);
    (s.root, s.free)
}

impl AlgNum {
    /// The number as a node of the presentation tree, the one spelling of
    /// its text, LaTeX and MathML: a rational as the tree writes exact
    /// numbers (`0.5`, `171/395`); a root of a quadratic in closed form
    /// `a ± b sqrt(d)`, built by [`quadratic_surd_expr`] as the roots'
    /// exact forms are (`0.5 + sqrt(5)/2`, `3 sqrt(2)/2`); another root as
    /// `root of x^3 - 2 in (0, 8) ≈ 1.25992`, its minimal polynomial, its
    /// isolating interval (exact) and its value to six significant digits;
    /// a root over known constants as [`ConstRoot::to_expr`](crate::region::ConstRoot::to_expr).
    ///
    /// Exact parts are exact; the value after `≈` is the double nearest the
    /// root ([`AlgNum::to_f64`]) rounded to six significant digits, and is
    /// stored so that the default [`NumFormat`] prints exactly those digits.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::expr::NumFormat;
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::AlgNum;
    /// let f = NumFormat::default();
    /// // z^2 - z - 1: (1 ± sqrt(5))/2, the golden ratio and its conjugate.
    /// let r = AlgNum::real_roots(&"z^2 - z - 1".parse::<Poly<Q>>().unwrap());
    /// assert_eq!(r[1].to_expr().text(&f), "0.5 + sqrt(5)/2");
    /// assert_eq!(r[0].to_expr().latex(&f), "0.5 - \\frac{\\sqrt{5}}{2}");
    /// // 1/2 is a finite decimal; 2^(1/3) = 1.259921049... (no closed form here).
    /// assert_eq!(AlgNum::Rational(Q::new(1.into(), 2.into())).to_expr().text(&f), "0.5");
    /// let c = AlgNum::real_roots(&"z^3 - 2".parse::<Poly<Q>>().unwrap());
    /// assert_eq!(c[0].to_expr().text(&f), "root of x^3 - 2 in (0, 8) ≈ 1.25992");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        match self {
            AlgNum::Rational(q) => Expr::exact(q.clone()),
            AlgNum::Root { poly, lo, hi } => {
                if let Some((a, b, c, d)) = self.quadratic_surd() {
                    // (a + b sqrt(d))/c = a/c ± (|b|/c) sqrt(d).
                    let (re, coef) = (Q::new(a, c.clone()), Q::new(b.abs(), c));
                    return quadratic_surd_expr(&re, &coef, &d, false, b.is_negative());
                }
                let interval = Expr::fenced(
                    Fence::Paren,
                    Expr::List(vec![Expr::exact(lo.clone()), Expr::exact(hi.clone())]),
                );
                let f = NumFormat::default();
                root_of_expr(
                    &poly.clone().with_var(Var::X).to_expr(),
                    (interval.text(&f), interval.latex(&f)),
                    approx_expr(self.to_f64()),
                )
            }
            AlgNum::Const(c) => c.to_expr(),
        }
    }
}

/// `v` to six significant digits, as a number node that the default
/// [`NumFormat`] prints with exactly those digits (`1.25992`, `2.5e-7`):
/// the approximate value of a number that has no closed form.
pub(crate) fn approx_expr(v: f64) -> Expr {
    let t = format_real(v, &NumFormat::significant(6)).text(SciStyle::E);
    Expr::real(t.parse().unwrap_or(v))
}

/// `root of f in R ≈ v`: the words, the polynomial `f`, the isolating
/// region `R` (its text and its LaTeX) and the approximation `v`, as the
/// relation node of the tree (the words and the region kept as written).
pub(crate) fn root_of_expr(f: &Expr, region: (String, String), v: Expr) -> Expr {
    let n = NumFormat::default();
    let what = Expr::Verbatim {
        text: format!("root of {} in {}", f.text_spaced(&n), region.0),
        latex: format!("\\text{{root of }} {} \\text{{ in }} {}", f.latex(&n), region.1),
        atomic: false,
    };
    Expr::relation(what, Rel::Approx, v)
}

impl fmt::Display for AlgNum {
    /// The text of [`AlgNum::to_expr`]: `171/395`, `-3`, `0.5`, `sqrt(2)`,
    /// `0.5 + sqrt(5)/2`, `root of x^3 - 2 in (0, 8) ≈ 1.25992`; a fraction
    /// of constants spaced as a rational function prints
    /// ([`Expr::text_spaced`]: `(exp(-1) - 1) / (2 exp(-1) - 1) ≈ 2.39221`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text_spaced(&NumFormat::default()))
    }
}

impl fmt::Debug for AlgNum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "AlgNum({self})")
    }
}

impl PartialOrd for AlgNum {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for AlgNum {
    fn cmp(&self, other: &Self) -> Ordering {
        self.cmp_exact(other)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn rational_and_irrational_roots() {
        // (2z - 1)(z^2 - 5): roots -sqrt(5), 1/2, sqrt(5); 1/2 is the finite
        // decimal 0.5, as the tree writes exact numbers.
        let r = AlgNum::real_roots(&p("(2z - 1)(z^2 - 5)"));
        let s: Vec<String> = r.iter().map(ToString::to_string).collect();
        assert_eq!(s, ["-sqrt(5)", "0.5", "sqrt(5)"]);
    }

    #[test]
    fn golden_ratio_and_cubic() {
        // z^2 - z - 1: (1 ± sqrt(5))/2 = 0.5 ± sqrt(5)/2, written as the
        // roots' exact forms are (a + b sqrt(d)).
        let r = AlgNum::real_roots(&p("z^2 - z - 1"));
        assert_eq!(r[0].to_string(), "0.5 - sqrt(5)/2");
        assert_eq!(r[1].to_string(), "0.5 + sqrt(5)/2");
        // 3z^2 - 6z - 1: 1 ± sqrt(36 + 12)/6 = 1 ± 2 sqrt(3)/3.
        let r = AlgNum::real_roots(&p("3z^2 - 6z - 1"));
        assert_eq!(r[1].to_string(), "1 + 2 sqrt(3)/3");
        // 7z^2 - 2z - 1: (2 ± sqrt(4 + 28))/14 = 1/7 ± 2 sqrt(2)/7.
        let r = AlgNum::real_roots(&p("7z^2 - 2z - 1"));
        assert_eq!(r[0].to_string(), "1/7 - 2 sqrt(2)/7");
        // 8z^2 - 1: ±sqrt(2)/4 (sqrt(8)/8 reduced).
        let r = AlgNum::real_roots(&p("8z^2 - 1"));
        assert_eq!(r[1].to_string(), "sqrt(2)/4");
        // z^3 - 2: one real root, 2^(1/3) = 1.259921...
        let r = AlgNum::real_roots(&p("z^3 - 2"));
        assert_eq!(r.len(), 1);
        assert!((r[0].to_f64() - 2f64.cbrt()).abs() < 1e-15);
        // 2^(1/3) = 1.25992104989... (mpmath), six significant digits.
        let t = r[0].to_string();
        assert!(t.starts_with("root of x^3 - 2 in (") && t.ends_with(") ≈ 1.25992"), "{t}");
        let latex = r[0].to_expr().latex(&NumFormat::default());
        assert!(latex.starts_with("\\text{root of } x^{3} - 2 \\text{ in } "), "{latex}");
        assert!(latex.ends_with(" \\approx 1.25992"), "{latex}");
    }

    #[test]
    fn repeated_and_rational_roots_found_exactly() {
        // Roots at 1/3 (double) and -7/2 = -3.5; midpoints of the bisection
        // may hit them.
        let r = AlgNum::real_roots(&p("(3z - 1)^2 (2z + 7) (z^2 + 1)"));
        let s: Vec<String> = r.iter().map(ToString::to_string).collect();
        assert_eq!(s, ["-3.5", "1/3"]);
        assert!(AlgNum::real_roots(&p("z^2 + 1")).is_empty());
        // 0 is the midpoint of the first interval (-B, B).
        assert_eq!(AlgNum::real_roots(&p("z^3 - z"))[1], AlgNum::Rational(Q::zero()));
    }

    #[test]
    fn comparisons() {
        let r2 = AlgNum::real_roots(&p("z^2 - 2"));
        let r3 = AlgNum::real_roots(&p("z^2 - 3"));
        assert!(r2[1] < r3[1]);
        assert!(r3[0] < r2[0]);
        assert_eq!(r2[1].cmp_exact(&AlgNum::real_roots(&p("z^4 - 4"))[1]), Ordering::Equal);
        assert_eq!(
            r2[1].cmp_rational(&Q::new(BigInt::from(141), BigInt::from(100))),
            Ordering::Greater
        );
        assert_eq!(
            r2[1].cmp_rational(&Q::new(BigInt::from(142), BigInt::from(100))),
            Ordering::Less
        );
    }
}
