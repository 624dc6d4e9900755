//! Regions in one symbol over coefficients that contain known constants
//! (`K exp(-1) - 1.368 > 0`).
//!
//! # Method
//! The constants are first written over algebraically independent
//! transcendental atoms ([`canonical_all`]: one exponential generator, at
//! most one sine or cosine of a rational), so the coefficient field is
//! `Q(t)`, a field of rational functions in which a non-zero normal form is
//! a non-zero number (Lindemann–Weierstrass), and every sign is decided by
//! refining an enclosure ([`real::sign`](crate::real::sign)).
//!
//! Each numerator and denominator, a polynomial in the symbol `K` over
//! `Q[t]`, splits into its content in `K` (a non-zero constant), its content
//! in `t` (a polynomial over `Q`, whose roots are algebraic numbers, exactly
//! as in the rational case) and the rest. The rest has no algebraic roots
//! (at an algebraic root it would be a non-zero polynomial in `t` vanishing
//! at a transcendental number), so the two kinds of roots never coincide.
//! The rests are square-freed and refined into a coprime basis by
//! multivariate gcds; the real roots of each basis element are isolated by
//! its Sturm sequence over `Q(t)` (exact; only the signs of its values at
//! rational points are evaluated, by refinement) and refined by bisection.
//! The sorted roots cut the line into cells; each condition's sign on a cell
//! is its certified sign at a rational point of the cell, and at a root it
//! is zero (or undefined) exactly when the root's polynomial divides the
//! numerator (or denominator).
//!
//! A root of a basis element of degree one is `-b_0/b_1`, a rational
//! function of the atoms, and prints as such (`(exp(-1) - 1) / (2 exp(-1) -
//! 1) ≈ 2.39221`); others print as `root of … in (lo, hi) ≈ value`.

use std::cmp::Ordering;
use std::fmt;

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use zplane_poly::expr::{Expr, Fence, NumFormat, Rel};
use zplane_poly::{Poly, Q, Var};

use crate::algnum::{AlgNum, approx_expr, root_of_expr};
use crate::condition::Condition;
use crate::error::SymError;
use crate::gcd::{content_in, gcd};
use crate::mpoly::MPoly;
use crate::ratfn::RatFn;
use crate::real::{self, canonical_all, transcendental_basis};
use crate::solve::{Interval, Region};
use crate::symbol::Symbol;

/// Most bisections spent separating two roots or rounding one; roots of
/// different polynomials are distinct, so this only bounds pathological
/// inputs (a difference below `2^-4000`).
const MAX_BISECTIONS: usize = 4000;

/// A real root of a square-free polynomial whose coefficients are rational
/// functions of known constants, isolated by an open interval with rational
/// ends that are not roots.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, region::{solve_region, AlgNum, Condition, Rel}};
/// let c = Condition::new(parse_ratfn("K - exp(-1)", &["K"]).unwrap(), Rel::Gt);
/// let r = solve_region(&[c]).unwrap();
/// let Some(AlgNum::Const(root)) = r.intervals[0].lo.value() else { panic!() };
/// assert!((root.to_f64() - (-1f64).exp()).abs() < 1e-15);
/// ```
#[derive(Clone)]
pub struct ConstRoot {
    /// The polynomial (its variable is irrelevant), coefficients constants.
    pub(crate) poly: Poly<RatFn>,
    /// Lower end of the isolating interval.
    pub(crate) lo: Q,
    /// Upper end of the isolating interval.
    pub(crate) hi: Q,
    /// The sign of the polynomial at `lo` (never zero).
    pub(crate) sign_lo: Ordering,
}

fn sign_at(p: &Poly<RatFn>, x: &Q) -> Result<Ordering, SymError> {
    real::sign(&p.eval(&RatFn::constant(x.clone())))
}

fn two() -> Q {
    Q::from_integer(BigInt::from(2))
}

impl ConstRoot {
    /// The value as a rational function of the constants, when the
    /// polynomial has degree one.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, region::{solve_region, AlgNum, Condition, Rel}};
    /// let c = Condition::new(parse_ratfn("K - exp(-1)", &["K"]).unwrap(), Rel::Gt);
    /// let r = solve_region(&[c]).unwrap();
    /// let Some(AlgNum::Const(root)) = r.intervals[0].lo.value() else { panic!() };
    /// assert_eq!(root.closed_form(), Some(parse_ratfn("exp(-1)", &[]).unwrap()));
    /// ```
    #[must_use]
    pub fn closed_form(&self) -> Option<RatFn> {
        if self.poly.degree() != Some(1) {
            return None;
        }
        (-self.poly.coeff(0)).checked_div(&self.poly.coeff(1)).ok()
    }

    /// The isolating interval.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, region::{solve_region, AlgNum, Condition, Rel}};
    /// let c = Condition::new(parse_ratfn("K - exp(-1)", &["K"]).unwrap(), Rel::Gt);
    /// let r = solve_region(&[c]).unwrap();
    /// let Some(AlgNum::Const(root)) = r.intervals[0].lo.value() else { panic!() };
    /// let (lo, hi) = root.interval();
    /// assert!(zplane_poly::coeff::q_to_f64(lo) < 0.3679 && 0.3678 < zplane_poly::coeff::q_to_f64(hi));
    /// ```
    #[must_use]
    pub fn interval(&self) -> (&Q, &Q) {
        (&self.lo, &self.hi)
    }

    /// Halves the interval once.
    fn bisect(&mut self) -> Result<(), SymError> {
        let m = (&self.lo + &self.hi) / two();
        // No rational root: the polynomial has none (see the module docs).
        if sign_at(&self.poly, &m)? == self.sign_lo {
            self.lo = m;
        } else {
            self.hi = m;
        }
        Ok(())
    }

    /// Compares with a rational.
    pub(crate) fn cmp_q(&self, q: &Q) -> Ordering {
        if *q <= self.lo {
            return Ordering::Greater;
        }
        if *q >= self.hi {
            return Ordering::Less;
        }
        match sign_at(&self.poly, q) {
            Ok(Ordering::Equal) => Ordering::Equal,
            Ok(s) if s == self.sign_lo => Ordering::Greater,
            Ok(_) => Ordering::Less,
            // Signs of values of these polynomials are always decided; keep
            // the order total if an enclosure failed.
            Err(_) => self
                .approx()
                .partial_cmp(&zplane_poly::coeff::q_to_f64(q))
                .unwrap_or(Ordering::Equal),
        }
    }

    /// The nearest `f64` (correctly rounded for closed forms; otherwise the
    /// interval is halved until both ends round alike).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, region::{solve_region, AlgNum, Condition, Rel}};
    /// let c = Condition::new(parse_ratfn("K - exp(-1)", &["K"]).unwrap(), Rel::Gt);
    /// let r = solve_region(&[c]).unwrap();
    /// let Some(AlgNum::Const(root)) = r.intervals[0].lo.value() else { panic!() };
    /// assert_eq!(root.to_f64(), 0.36787944117144233); // e^-1, correctly rounded
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> f64 {
        if let Some(c) = self.closed_form() {
            if let Ok(v) = real::to_f64(&c) {
                return v;
            }
        }
        self.approx()
    }

    fn approx(&self) -> f64 {
        let to = zplane_poly::coeff::q_to_f64;
        let mut r = self.clone();
        for _ in 0..MAX_BISECTIONS {
            if to(&r.lo).to_bits() == to(&r.hi).to_bits() || r.bisect().is_err() {
                break;
            }
        }
        to(&((&r.lo + &r.hi) / two()))
    }

    /// Exact comparison with another such root.
    pub(crate) fn cmp_root(&self, other: &ConstRoot) -> Ordering {
        let (mut a, mut b) = (self.clone(), other.clone());
        // One generator for both, so that a common factor is seen.
        let n = a.poly.coeffs().len();
        let all: Vec<RatFn> = a.poly.coeffs().iter().chain(b.poly.coeffs()).cloned().collect();
        if let Ok(c) = canonical_all(&all) {
            a.poly = Poly::from_ascending(c[..n].to_vec());
            b.poly = Poly::from_ascending(c[n..].to_vec());
        }
        let g = a.poly.gcd(&b.poly);
        for _ in 0..MAX_BISECTIONS {
            if a.hi <= b.lo {
                return Ordering::Less;
            }
            if b.hi <= a.lo {
                return Ordering::Greater;
            }
            let (lo, hi) = (a.lo.clone().max(b.lo.clone()), a.hi.clone().min(b.hi.clone()));
            if g.degree().unwrap_or(0) > 0 {
                if let (Ok(s1), Ok(s2)) = (sign_at(&g, &lo), sign_at(&g, &hi)) {
                    if s1 != s2 && s1 != Ordering::Equal && s2 != Ordering::Equal {
                        return Ordering::Equal;
                    }
                }
            }
            if a.bisect().is_err() || b.bisect().is_err() {
                break;
            }
        }
        a.approx().partial_cmp(&b.approx()).unwrap_or(Ordering::Equal)
    }

    /// Exact comparison with an algebraic number (never equal: these roots
    /// are transcendental).
    pub(crate) fn cmp_alg(&self, other: &AlgNum) -> Ordering {
        match other {
            AlgNum::Rational(q) => self.cmp_q(q),
            AlgNum::Const(c) => self.cmp_root(c),
            AlgNum::Root { poly, lo, hi } => {
                let mut a = self.clone();
                let (mut l2, mut h2) = (lo.clone(), hi.clone());
                let z: Vec<BigInt> = poly.coeffs().iter().map(Q::to_integer).collect();
                for _ in 0..MAX_BISECTIONS {
                    if a.hi <= l2 {
                        return Ordering::Less;
                    }
                    if h2 <= a.lo {
                        return Ordering::Greater;
                    }
                    if a.bisect().is_err() {
                        break;
                    }
                    let _ = crate::isolate::bisect(&z, &mut l2, &mut h2);
                }
                a.approx().partial_cmp(&other.to_f64()).unwrap_or(Ordering::Equal)
            }
        }
    }
}

impl ConstRoot {
    /// The root as a node of the presentation tree: its closed form as a
    /// rational function of the constants with its value,
    /// `(exp(-1) - 1) / (2 exp(-1) - 1) ≈ 2.39221` (as text spaced), or `root of x^2 - exp(1)
    /// in (lo, hi) ≈ value`; the value is [`ConstRoot::to_f64`] rounded to
    /// six significant digits, the rest exact. The one spelling of
    /// [`AlgNum::to_expr`] for roots over known constants.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::expr::NumFormat;
    /// use zplane_sym::{parse_ratfn, region::{solve_region, AlgNum, Condition, Rel}};
    /// let c = Condition::new(parse_ratfn("K - exp(-1)", &["K"]).unwrap(), Rel::Gt);
    /// let r = solve_region(&[c]).unwrap();
    /// let Some(AlgNum::Const(root)) = r.intervals[0].lo.value() else { panic!() };
    /// // exp(-1) = 0.36787944... (six digits by hand: 0.367879).
    /// assert_eq!(root.to_expr().text(&NumFormat::default()), "exp(-1) ≈ 0.367879");
    /// assert_eq!(root.to_string(), "exp(-1) ≈ 0.367879");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        let v = approx_expr(self.to_f64());
        if let Some(c) = self.closed_form() {
            return Expr::relation(zplane_poly::Coeff::to_expr(&c), Rel::Approx, v);
        }
        let f = NumFormat::default();
        let interval = Expr::fenced(
            Fence::Paren,
            Expr::List(vec![Expr::exact(self.lo.clone()), Expr::exact(self.hi.clone())]),
        );
        let x = self.poly.clone().with_var(Var::X).to_expr();
        root_of_expr(&x, (interval.text(&f), interval.latex(&f)), v)
    }
}

impl fmt::Display for ConstRoot {
    /// The text of [`ConstRoot::to_expr`], a fraction of constants spaced
    /// as a rational function prints ([`Expr::text_spaced`]):
    /// `(exp(-1) - 1) / (2 exp(-1) - 1) ≈ 2.39221`, or
    /// `root of x^2 - exp(1) in (lo, hi) ≈ value`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text_spaced(&NumFormat::default()))
    }
}

/// Whether the conditions involve known constants besides `symbol` (and
/// nothing else), so that [`solve`] applies.
pub(crate) fn applies(conds: &[Condition], symbol: Option<Symbol>) -> bool {
    let mut any = false;
    for c in conds {
        for s in c.expr.symbols() {
            if Some(s) == symbol {
                continue;
            }
            if !real::is_constant(&RatFn::var(s)) {
                return false;
            }
            any = true;
        }
    }
    any
}

/// A root during the solve: algebraic (from a content over `Q`) or over the
/// constants (from a basis element).
enum Point {
    Alg(AlgNum),
    Tr(usize, ConstRoot),
}

impl Point {
    fn ends(&self) -> (Q, Q) {
        match self {
            Point::Alg(AlgNum::Rational(q)) => (q.clone(), q.clone()),
            Point::Alg(AlgNum::Root { lo, hi, .. }) => (lo.clone(), hi.clone()),
            Point::Alg(AlgNum::Const(c)) => (c.lo.clone(), c.hi.clone()),
            Point::Tr(_, c) => (c.lo.clone(), c.hi.clone()),
        }
    }

    fn number(&self) -> AlgNum {
        match self {
            Point::Alg(a) => a.clone(),
            Point::Tr(_, c) => AlgNum::Const(Box::new(c.clone())),
        }
    }

    /// Refines until disjoint from `other` and says which is smaller.
    fn order(&mut self, other: &mut Point) -> Result<Ordering, SymError> {
        for _ in 0..MAX_BISECTIONS {
            // Strictly apart, so that the midpoint between two neighbours
            // is a root of neither (an end shared with a rational root is
            // refined away: the root of the other lies strictly beyond it).
            let ((l1, h1), (l2, h2)) = (self.ends(), other.ends());
            if h1 < l2 {
                return Ok(Ordering::Less);
            }
            if h2 < l1 {
                return Ok(Ordering::Greater);
            }
            if let (Point::Alg(a), Point::Alg(b)) = (&*self, &*other) {
                let o = a.cmp_exact(b);
                if o == Ordering::Equal {
                    return Ok(o);
                }
            }
            self.bisect()?;
            other.bisect()?;
        }
        Err(SymError::UndecidedSign {
            expr: "the order of two region ends".to_string(),
            bits: MAX_BISECTIONS as u32,
        })
    }

    fn bisect(&mut self) -> Result<(), SymError> {
        match self {
            Point::Alg(AlgNum::Root { poly, lo, hi }) => {
                let z: Vec<BigInt> = poly.coeffs().iter().map(Q::to_integer).collect();
                let _ = crate::isolate::bisect(&z, lo, hi);
                Ok(())
            }
            Point::Alg(AlgNum::Const(c)) => c.bisect(),
            Point::Tr(_, c) => c.bisect(),
            Point::Alg(AlgNum::Rational(_)) => Ok(()),
        }
    }
}

/// The pieces of a numerator or denominator: its content over `Q` (as a
/// univariate polynomial in the symbol) and its square-free rest over the
/// constants.
struct Pieces {
    rational: Poly<Q>,
    rest: MPoly,
}

fn pieces(p: &MPoly, k: Symbol, atoms: &[Symbol]) -> Result<Pieces, SymError> {
    // The content in K is a non-zero constant: drop it.
    let mut prim = p.clone();
    if !atoms.is_empty() && prim.degree_in(k).unwrap_or(0) > 0 {
        // Content in K: gcd of the coefficients of the powers of K.
        let cs = prim.coeffs_in(k);
        let mut g = MPoly::zero();
        for x in cs.iter().filter(|x| !x.is_zero()) {
            g = gcd(&g, x);
        }
        if !g.is_constant() {
            prim = prim.div_exact(&g)?;
        }
        // The content over Q: the gcd of the coefficients in the atoms.
        let mut c = prim.clone();
        for &t in atoms {
            if c.degree_in(t).unwrap_or(0) > 0 {
                c = content_in(&c, t);
            }
        }
        let rest = prim.div_exact(&c)?;
        let rational = c.to_univariate(k).unwrap_or_else(Poly::one);
        let rest = if rest.degree_in(k).unwrap_or(0) > 0 {
            let d = gcd(&rest, &rest.partial(k));
            if d.degree_in(k).unwrap_or(0) > 0 { rest.div_exact(&d)? } else { rest }
        } else {
            MPoly::one()
        };
        return Ok(Pieces { rational, rest });
    }
    let rational = prim.to_univariate(k).unwrap_or_else(Poly::one);
    Ok(Pieces { rational, rest: MPoly::one() })
}

/// Refines square-free polynomials (degree at least one in `k`) into a
/// pairwise coprime basis by gcds.
fn coprime_basis(polys: &[MPoly], k: Symbol) -> Result<Vec<MPoly>, SymError> {
    let mut basis: Vec<MPoly> = Vec::new();
    for p in polys {
        if p.degree_in(k).unwrap_or(0) == 0 {
            continue;
        }
        let mut rest = p.clone();
        let mut next = Vec::new();
        for b in basis {
            let g = gcd(&b, &rest);
            if g.degree_in(k).unwrap_or(0) > 0 {
                let b1 = b.div_exact(&g)?;
                rest = rest.div_exact(&g)?;
                if b1.degree_in(k).unwrap_or(0) > 0 {
                    next.push(b1);
                }
                next.push(g);
            } else {
                next.push(b);
            }
        }
        if rest.degree_in(k).unwrap_or(0) > 0 {
            next.push(rest);
        }
        basis = next;
    }
    Ok(basis)
}

/// `x` in balanced base `n`: digits in `(-n/2, n/2]`, lowest first.
fn balanced_digits(x: &BigInt, n: &BigInt) -> Vec<BigInt> {
    use num_integer::Integer;
    let half = n / 2;
    let mut x = x.clone();
    let mut out = Vec::new();
    while !x.is_zero() {
        let mut r = x.mod_floor(n);
        if r > half {
            r -= n;
        }
        x = (&x - &r) / n;
        out.push(r);
    }
    out
}

/// Splits off the factors of degree one in `k` of a polynomial over one
/// atom `t`, found by Kronecker's substitution: `t = N` (odd, `2^b + 1` and
/// two more) with `N` larger than twice every coefficient, the integer polynomial in `k`
/// factored over Q ([`Poly::factor`]), each linear factor's coefficients read
/// back as polynomials in `t` from their balanced base-`N` digits, and kept
/// only when it divides exactly. A factor whose image has lost a common
/// integer factor is missed (the root is then printed as a root of the
/// larger polynomial: still exact, only less readable).
fn split_linear(b: &MPoly, k: Symbol, atoms: &[Symbol]) -> Vec<MPoly> {
    let [t] = atoms else { return vec![b.clone()] };
    if b.degree_in(k).unwrap_or(0) < 2 || b.degree_in(*t).unwrap_or(0) == 0 {
        return vec![b.clone()];
    }
    let (_, bi) = b.integer_primitive();
    let bits = bi.terms().iter().map(|(_, c)| c.numer().bits()).max().unwrap_or(1);
    let mut rest = b.clone();
    let mut out = Vec::new();
    // Odd evaluation points: a power of two would give the images of
    // 2(t - 1) and 3t - 2 a common factor 2 (lost in the primitive factor).
    // A factor missed at one point is looked for at the next.
    for extra in [1u32, 3, 5] {
        if rest.degree_in(k).unwrap_or(0) < 2 {
            break;
        }
        let n = (BigInt::one() << (bits as usize + 24)) + BigInt::from(extra);
        let image = bi.subst(*t, &MPoly::constant(Q::from_integer(n.clone())));
        let Some(image) = image.to_univariate(k) else { break };
        for (g, _) in image.factor().factors {
            if g.degree() != Some(1) || rest.degree_in(k).unwrap_or(0) < 2 {
                continue;
            }
            let g = crate::algnum::primitive_q(&g);
            let poly_t = |x: &Q| -> MPoly {
                let digits = balanced_digits(&x.to_integer(), &n);
                MPoly::from_coeffs_in(
                    *t,
                    &digits
                        .into_iter()
                        .map(|d| MPoly::constant(Q::from_integer(d)))
                        .collect::<Vec<_>>(),
                )
            };
            let cand = MPoly::from_coeffs_in(k, &[poly_t(&g.coeff(0)), poly_t(&g.coeff(1))]);
            if cand.degree_in(k) != Some(1) {
                continue;
            }
            if let Ok(q) = rest.div_exact(&cand) {
                rest = q;
                out.push(cand);
            }
        }
    }
    if rest.degree_in(k).unwrap_or(0) > 0 {
        out.push(rest);
    }
    out
}

/// The polynomial in `k` over the constants.
fn univariate(p: &MPoly, k: Symbol) -> Poly<RatFn> {
    Poly::from_ascending(p.coeffs_in(k).into_iter().map(RatFn::from_poly).collect::<Vec<_>>())
}

/// The real roots of a square-free polynomial over the constants, isolated
/// by its Sturm sequence.
fn isolate(p: &Poly<RatFn>) -> Result<Vec<ConstRoot>, SymError> {
    let n = p.degree().unwrap_or(0);
    if n == 0 {
        return Ok(Vec::new());
    }
    // Cauchy's bound: every root has |x| < 1 + max |p_i / p_n|.
    let lead = p.leading_coeff();
    let mut m = Q::zero();
    for c in &p.coeffs()[..n] {
        let r = c.checked_div(&lead)?;
        let e = enclose_hi(&r)?;
        m = m.max(e);
    }
    let b = (m + Q::one()).ceil() + Q::one();
    let mut seq = vec![p.clone(), p.derivative()];
    while seq.last().is_some_and(|s| s.degree().unwrap_or(0) > 0) {
        let k = seq.len();
        let (_, r) = seq[k - 2].div_rem(&seq[k - 1])?;
        if r.is_zero() {
            break;
        }
        seq.push(-r);
    }
    let changes = |x: &Q| -> Result<usize, SymError> {
        let mut last = Ordering::Equal;
        let mut count = 0;
        for s in &seq {
            let v = sign_at(s, x)?;
            if v == Ordering::Equal {
                continue;
            }
            if last != Ordering::Equal && v != last {
                count += 1;
            }
            last = v;
        }
        Ok(count)
    };
    let mut out = Vec::new();
    let mut stack = vec![(-b.clone(), b.clone(), changes(&-b.clone())?, changes(&b)?)];
    while let Some((lo, hi, vl, vh)) = stack.pop() {
        let count = vl.saturating_sub(vh);
        if count == 0 {
            continue;
        }
        if count == 1 {
            out.push(ConstRoot { poly: p.clone(), sign_lo: sign_at(p, &lo)?, lo, hi });
            continue;
        }
        if out.len() + stack.len() > 4 * n + MAX_BISECTIONS {
            return Err(SymError::UndecidedSign {
                expr: format!("the real roots of {p}"),
                bits: MAX_BISECTIONS as u32,
            });
        }
        let mid = (&lo + &hi) / two();
        let vm = changes(&mid)?;
        stack.push((mid.clone(), hi, vm, vh));
        stack.push((lo, mid, vl, vm));
    }
    Ok(out)
}

/// An upper bound on `|r|` for the constant `r`.
fn enclose_hi(r: &RatFn) -> Result<Q, SymError> {
    let mut prec = 32;
    loop {
        if let Some(i) = real::enclose(r, prec)? {
            return Ok(i.lo.abs().max(i.hi.abs()));
        }
        if prec > real::MAX_BITS {
            return Err(SymError::UndecidedSign { expr: r.to_string(), bits: prec });
        }
        prec *= 2;
    }
}

/// Whether the algebraic number `a` is a root of the rational polynomial `p`.
fn alg_is_root(a: &AlgNum, p: &Poly<Q>) -> bool {
    if p.degree().unwrap_or(0) == 0 {
        return false;
    }
    match a {
        AlgNum::Rational(q) => p.eval(q).is_zero(),
        AlgNum::Root { poly, .. } => p.div_rem(poly).is_ok_and(|(_, r)| r.is_zero()),
        AlgNum::Const(_) => false,
    }
}

/// Whether the constants are two exponentials of rationals `exp(x1)`,
/// `exp(x2)` that [`canonical_all`] left apart (their ratio `x1/x2 = a/b` in
/// lowest terms has `max(|a|, |b|) > 1000`: `exp(-0.1234)` and
/// `exp(-0.5678)`, `a/b = 617/2839`) and the conditions are small enough for
/// the exact zero tests to be sound over them as if independent.
///
/// With `u = exp(g)`, `g = gcd(x1, x2)`, the atoms are `t1 = u^a`, `t2 = u^b`,
/// and `u` is transcendental: a polynomial `R(t1, t2)` vanishes at the
/// values only if two of its monomials collide, `a Δi = -b Δj`, which needs
/// `|Δi| ≥ |b|` and `|Δj| ≥ |a|`. Every zero test of the method (a gcd, a
/// divisibility, the distinctness of two roots) is witnessed by a resultant
/// whose degree in each atom is at most `2 n m`, `n` the total degree in the
/// symbol and `m` the largest degree in an atom of the conditions; below
/// `max(|a|, |b|)` no collision is possible and the tests are sound.
/// Signs of values are certified by [`real::sign`] in any case (an
/// undecided one is an error, never a guess).
fn two_exponentials(atoms: &[Symbol], exprs: &[RatFn], k: Symbol) -> bool {
    let [s1, s2] = atoms else { return false };
    let arg = |s: &Symbol| {
        let a = s.atom_def()?;
        (a.func == crate::symbol::AtomFn::Exp).then_some(())?;
        a.arg.as_constant()
    };
    let (Some(x1), Some(x2)) = (arg(s1), arg(s2)) else { return false };
    if x1.is_zero() || x2.is_zero() {
        return false;
    }
    let r = &x1 / &x2;
    let big = r.numer().abs().max(r.denom().abs());
    let (mut n, mut m) = (0u64, 0u64);
    for e in exprs.iter().filter(|e| e.depends_on(k)) {
        for p in [e.num(), e.den()] {
            n += u64::from(p.degree_in(k).unwrap_or(0));
            m = m.max(u64::from(p.degree_in(*s1).unwrap_or(0)));
            m = m.max(u64::from(p.degree_in(*s2).unwrap_or(0)));
        }
    }
    BigInt::from(2 * n * m) < big
}

/// Solves sign conditions in `symbol` whose coefficients contain known
/// constants (see the module documentation).
///
/// Square roots (`sqrt(2)`, `sqrt(2)` with `sqrt(3)`, after
/// [`canonical_all`]) are solved exactly over `Q(sqrt(d_1), …)` (the
/// `sqrtregion` module), and two exponentials of rationals that have no
/// common generator of small powers as if independent when that is sound
/// ([`two_exponentials`]).
///
/// # Errors
/// [`SymError::UnsupportedConstants`] when the constants beside the symbol
/// are not an exponential generator and at most one sine or cosine, square
/// roots with pairwise coprime radicands, or two exponentials as above
/// (square roots with a common factor, square roots beside other constants,
/// logarithms and several trigonometric constants are refused: their
/// relations would make the exact zero tests unsound), and the errors of
/// [`real::sign`].
pub(crate) fn solve(conds: &[Condition], symbol: Option<Symbol>) -> Result<Region, SymError> {
    let k = symbol.unwrap_or_else(|| Symbol::new("x"));
    let exprs: Vec<RatFn> = conds.iter().map(|c| c.expr.clone()).collect();
    let exprs = canonical_all(&exprs)?;
    // Constant conditions are decided first: their signs are sound over any
    // constants (square roots included).
    let mut atoms: Vec<Symbol> = Vec::new();
    for (i, e) in exprs.iter().enumerate() {
        if !e.depends_on(k) {
            if !conds[i].rel.holds(real::sign(e)?) {
                return Ok(Region { symbol, intervals: Vec::new() });
            }
            continue;
        }
        atoms.extend(e.symbols().into_iter().filter(|&s| s != k));
    }
    atoms.sort();
    atoms.dedup();
    if let Some(roots) = crate::sqrtregion::square_roots(&atoms) {
        return crate::sqrtregion::solve(conds, &exprs, symbol, k, &roots);
    }
    if !transcendental_basis(&atoms) && !two_exponentials(&atoms, &exprs, k) {
        return Err(SymError::UnsupportedConstants {
            atoms: atoms.iter().map(ToString::to_string).collect(),
        });
    }
    // Constant conditions are decided at once.
    let mut live: Vec<(usize, Pieces, Pieces)> = Vec::new();
    for (i, e) in exprs.iter().enumerate() {
        if !e.depends_on(k) {
            continue;
        }
        live.push((i, pieces(e.num(), k, &atoms)?, pieces(e.den(), k, &atoms)?));
    }
    if live.is_empty() {
        return Ok(whole_line(symbol));
    }
    // Algebraic roots: of the rational contents, exactly.
    let mut points: Vec<Point> = Vec::new();
    let mut algebraic: Vec<AlgNum> = Vec::new();
    for (_, n, d) in &live {
        for p in [&n.rational, &d.rational] {
            if p.degree().unwrap_or(0) > 0 {
                for a in AlgNum::real_roots(p) {
                    if !algebraic.contains(&a) {
                        algebraic.push(a);
                    }
                }
            }
        }
    }
    points.extend(algebraic.into_iter().map(Point::Alg));
    // Roots over the constants: of a coprime basis of the rests.
    let rests: Vec<MPoly> =
        live.iter().flat_map(|(_, n, d)| [n.rest.clone(), d.rest.clone()]).collect();
    let basis: Vec<MPoly> =
        coprime_basis(&rests, k)?.iter().flat_map(|b| split_linear(b, k, &atoms)).collect();
    for (j, b) in basis.iter().enumerate() {
        for r in isolate(&univariate(b, k))? {
            points.push(Point::Tr(j, r));
        }
    }
    // Sort by insertion, refining neighbours apart.
    let mut sorted: Vec<Point> = Vec::with_capacity(points.len());
    for mut p in points {
        let mut pos = sorted.len();
        while pos > 0 {
            if sorted[pos - 1].order(&mut p)? == Ordering::Less {
                break;
            }
            pos -= 1;
        }
        // Make sure it is apart from its right neighbour too.
        if pos < sorted.len() {
            sorted[pos].order(&mut p)?;
        }
        sorted.insert(pos, p);
    }
    // A pass over neighbours: every adjacent pair disjoint.
    for i in 1..sorted.len() {
        let (a, b) = sorted.split_at_mut(i);
        a[i - 1].order(&mut b[0])?;
    }
    let cuts = ConstCuts { k, points: sorted, live: &live, basis: &basis };
    let cols: Vec<usize> = live.iter().map(|(i, _, _)| *i).collect();
    decide_cells(conds, &exprs, &cols, k, symbol, &cuts)
}

/// The sorted cut points of [`solve`]: algebraic, or roots of the coprime
/// basis over the constants, pairwise disjoint.
struct ConstCuts<'a> {
    k: Symbol,
    points: Vec<Point>,
    live: &'a [(usize, Pieces, Pieces)],
    basis: &'a [MPoly],
}

impl CutPoints for ConstCuts<'_> {
    fn numbers(&self) -> Vec<AlgNum> {
        self.points.iter().map(Point::number).collect()
    }

    fn sample(&self, c: usize) -> Result<Q, SymError> {
        let (p, n) = (&self.points, self.points.len());
        Ok(if n == 0 {
            Q::zero()
        } else if c == 0 {
            p[0].ends().0 - Q::one()
        } else if c == n {
            p[n - 1].ends().1 + Q::one()
        } else {
            (p[c - 1].ends().1 + p[c].ends().0) / two()
        })
    }

    fn vanishes(&self, col: usize, den: bool, r: usize) -> Result<bool, SymError> {
        let (_, num, d) = &self.live[col];
        let pc = if den { d } else { num };
        Ok(match &self.points[r] {
            Point::Alg(a) => alg_is_root(a, &pc.rational),
            Point::Tr(j, _) => {
                pc.rest.degree_in(self.k).unwrap_or(0) > 0
                    && gcd(&self.basis[*j], &pc.rest).degree_in(self.k).unwrap_or(0) > 0
            }
        })
    }
}

/// The cut points of a cell decomposition of the line in one symbol `k`,
/// over a field of constants (the constants of [`solve`], or the square
/// roots of the `sqrtregion` module): the real roots, in increasing
/// order, of every numerator and denominator of the conditions that depend
/// on `k`, so that no condition changes sign inside a cell.
pub(crate) trait CutPoints {
    /// The points, in increasing order, as region ends.
    fn numbers(&self) -> Vec<AlgNum>;

    /// A rational point of cell `c` of `0..=n` (`n` points): below the
    /// first point for `c = 0`, above the last for `c = n`, strictly
    /// between points `c - 1` and `c` otherwise (any rational when `n = 0`).
    ///
    /// # Errors
    /// When no such rational is found within the refinement limits.
    fn sample(&self, c: usize) -> Result<Q, SymError>;

    /// Whether the denominator (`den`) or the numerator of the live
    /// condition `col` vanishes at point `r`, decided exactly.
    ///
    /// # Errors
    /// When a sign needed for the decision is not certified.
    fn vanishes(&self, col: usize, den: bool, r: usize) -> Result<bool, SymError>;
}

/// The whole line in `symbol`: every condition holds everywhere.
pub(crate) fn whole_line(symbol: Option<Symbol>) -> Region {
    Region {
        symbol,
        intervals: vec![Interval {
            lo: crate::solve::Bound::NegInf,
            hi: crate::solve::Bound::PosInf,
        }],
    }
}

/// The region where the conditions `live` (indices into `conds` and their
/// canonical expressions `exprs`, each depending on `k`) all hold, from the
/// cut points `cuts`: a condition's sign on a cell is its certified sign
/// ([`real::sign`]) at the cell's rational sample; at a cut point it fails
/// where its denominator vanishes, allows equality where its numerator
/// vanishes, and otherwise has the sign of the cell before the point (it is
/// continuous and non-zero there).
///
/// # Errors
/// The errors of [`CutPoints`] and of [`real::sign`].
pub(crate) fn decide_cells(
    conds: &[Condition],
    exprs: &[RatFn],
    live: &[usize],
    k: Symbol,
    symbol: Option<Symbol>,
    cuts: &dyn CutPoints,
) -> Result<Region, SymError> {
    let numbers = cuts.numbers();
    let n = numbers.len();
    let samples = (0..=n).map(|c| cuts.sample(c)).collect::<Result<Vec<Q>, SymError>>()?;
    let mut cell_sign: Vec<Vec<Ordering>> = Vec::with_capacity(n + 1);
    for x in &samples {
        let mut row = Vec::with_capacity(live.len());
        for i in live {
            row.push(real::sign(&exprs[*i].subst_q(k, x)?)?);
        }
        cell_sign.push(row);
    }
    let cell_ok: Vec<bool> = cell_sign
        .iter()
        .map(|row| live.iter().zip(row).all(|(i, s)| conds[*i].rel.holds(*s)))
        .collect();
    let mut point_ok = Vec::with_capacity(n);
    for (r, signs) in cell_sign.iter().take(n).enumerate() {
        let mut ok = true;
        for (col, i) in live.iter().enumerate() {
            let holds = if cuts.vanishes(col, true, r)? {
                false
            } else if cuts.vanishes(col, false, r)? {
                conds[*i].rel.allows_zero()
            } else {
                conds[*i].rel.holds(signs[col])
            };
            ok &= holds;
        }
        point_ok.push(ok);
    }
    Ok(Region { symbol, intervals: crate::solve::assemble(&numbers, &cell_ok, &point_ok) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_ratfn;
    use crate::region::{Rel, solve_region, solve_region_in};

    fn k(s: &str) -> RatFn {
        parse_ratfn(s, &["K"]).unwrap()
    }

    #[test]
    fn linear_ends_print_in_the_atoms() {
        // (1 - 2e^-1) K < 1 - e^-1 with 1 - 2e^-1 = 0.2642 > 0:
        // K < (1 - e^-1)/(1 - 2e^-1) = 2.392211191177... (mpmath, consts_mpmath.py).
        let c = Condition::new(k("(1 - exp(-1)) - (1 - 2exp(-1))K"), Rel::Gt);
        let r = solve_region(&[c, Condition::new(k("K"), Rel::Gt)]).unwrap();
        assert_eq!(r.intervals.len(), 1);
        let hi = r.intervals[0].hi.value().unwrap();
        assert_eq!(hi.to_f64().to_bits(), 2.3922111911773327f64.to_bits());
        // The closed form spaced as RatFn prints it, the value to six digits.
        assert_eq!(r.to_string(), "0 < K < (exp(-1) - 1) / (2 exp(-1) - 1) ≈ 2.39221");
        let q = |s: &str| k(s).as_constant().unwrap();
        assert!(r.contains(&q("2.3922")));
        assert!(!r.contains(&q("2.3923")));
    }

    #[test]
    fn constant_conditions_over_square_roots_are_decided() {
        // 1 - sqrt(2)/2 = 0.2929 > 0 holds everywhere; sqrt(2) - 1.5 < 0 fails.
        let c = Condition::new(k("1 - sqrt(2)/2"), Rel::Gt);
        assert_eq!(
            solve_region_in(std::slice::from_ref(&c), Some(Symbol::new("K"))).unwrap().to_string(),
            "all real K"
        );
        let d = Condition::new(k("sqrt(2) - 1.5"), Rel::Gt);
        assert!(solve_region_in(&[c, d], Some(Symbol::new("K"))).unwrap().is_empty());
        // In K over sqrt(2): exact (the sqrtregion module).
        let r = solve_region(&[Condition::new(k("K - sqrt(2)"), Rel::Gt)]).unwrap();
        assert_eq!(r.to_string(), "K > sqrt(2)");
        // Over two square roots: exact (the sqrtregion module); over a
        // square root and an exponential: refused with a clear error, not
        // guessed.
        let r = solve_region(&[Condition::new(k("K - sqrt(2) - sqrt(3)"), Rel::Gt)]).unwrap();
        assert_eq!(r.intervals.len(), 1, "{r}");
        let e = solve_region(&[Condition::new(k("K - sqrt(2) exp(-1)"), Rel::Gt)]).unwrap_err();
        assert!(matches!(e, SymError::UnsupportedConstants { .. }), "{e}");
    }

    #[test]
    fn two_exponentials_without_a_small_generator() {
        // exp(-0.1234) and exp(-0.5678): exponents in the ratio 617/2839, left
        // apart by canonical_all. K - e1 - e2 > 0 and 2 - K e1 > 0:
        // e1 + e2 < K < 2/e1; e1 + e2 = 1.450680992..., 2/e1 = 2.262673730...
        // (benches/peers/consts_mpmath.py, 60 digits).
        let c1 = Condition::new(k("K - exp(-0.1234) - exp(-0.5678)"), Rel::Gt);
        let c2 = Condition::new(k("2 - K exp(-0.1234)"), Rel::Gt);
        let r = solve_region(&[c1, c2]).unwrap();
        assert_eq!(r.intervals.len(), 1, "{r}");
        let lo = r.intervals[0].lo.value().unwrap().to_f64();
        let hi = r.intervals[0].hi.value().unwrap().to_f64();
        let f = |s: &str| s.parse::<f64>().unwrap();
        assert_eq!(lo.to_bits(), f(E1_PLUS_E2).to_bits(), "{r}");
        assert_eq!(hi.to_bits(), f(TWO_OVER_E1).to_bits(), "{r}");
        assert!(r.to_string().starts_with("exp(-0.1234) + exp(-0.5678) ≈ 1.45068 < K < "), "{r}");
        // A product of the two inside: K^2 < e1 e2 (|K| < sqrt(e1 e2) =
        // exp(-0.3456) = 0.707795...).
        let r =
            solve_region(&[Condition::new(k("K^2 - exp(-0.1234) exp(-0.5678)"), Rel::Lt)]).unwrap();
        let hi = r.intervals[0].hi.value().unwrap().to_f64();
        assert_eq!(hi.to_bits(), f(SQRT_E1_E2).to_bits(), "{r}");
        // Degrees past the soundness bound are refused: the ratio's larger
        // term 2839 against 2 n m.
        let big = Condition::new(k("K^40 exp(-0.1234)^40 - exp(-0.5678)"), Rel::Gt);
        let e = solve_region(&[big]).unwrap_err();
        assert!(matches!(e, SymError::UnsupportedConstants { .. }), "{e}");
    }

    /// 60-digit values from benches/peers/consts_mpmath.py.
    const E1_PLUS_E2: &str = "1.45068099206786745074096170631337555762677346591670535478205";
    const TWO_OVER_E1: &str = "2.26267373039737193809487850308055662682092798089960487779943";
    const SQRT_E1_E2: &str = "0.707795548709890808902885362181700287082961847077374021408094";

    #[test]
    fn quadratic_in_k_over_exp() {
        // K^2 - exp(1) < 0: |K| < sqrt(e) = 1.6487212707001282 (mpmath).
        let c = Condition::new(k("K^2 - exp(1)"), Rel::Lt);
        let r = solve_region(&[c]).unwrap();
        assert_eq!(r.intervals.len(), 1);
        let hi = r.intervals[0].hi.value().unwrap();
        assert!((hi.to_f64() - 1.6487212707001282).abs() < 1e-15, "{r}");
        assert!(r.to_string().starts_with("root of x^2 - exp(1) in ("), "{r}");
        // A rational end beside a transcendental one: (K - 2)(K - e) < 0.
        let c = Condition::new(k("(K - 2)(K - exp(1))"), Rel::Lt);
        let r = solve_region(&[c]).unwrap();
        // e = 2.718281828...: 2.71828 to six significant digits.
        assert_eq!(r.to_string(), "2 < K < exp(1) ≈ 2.71828");
    }
}
