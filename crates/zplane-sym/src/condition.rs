//! Sign conditions `f > 0`, `f >= 0`, `f < 0`, `f <= 0`, `f != 0` on rational
//! functions, and their simplification.
//!
//! A condition on `f = c · N / D` (with `N`, `D` integer-primitive) holds
//! where `D ≠ 0` and `c · N · D` satisfies the relation, since `N / D` and
//! `N · D` have the same sign. Simplification factors `N` and `D` square-free
//! (Yun's algorithm, recursively in each symbol), drops factors of constant
//! positive sign (`K^2 + 1`, `T^2 + a^2 + 1`: no real zero), keeps each factor
//! of odd multiplicity once, and turns factors of even multiplicity into
//! `q != 0` conditions for the strict relations. Every step is an
//! equivalence, so the simplified list holds exactly where the original does.

use std::cmp::Ordering;
use std::fmt;

use num_traits::Signed;

use crate::gcd::{content_in, gcd};
use crate::mpoly::MPoly;
use crate::ratfn::RatFn;

/// A relation of a value to zero.
///
/// # Examples
/// ```
/// use zplane_sym::region::Rel;
/// assert_eq!(Rel::Gt.flip(), Rel::Lt);
/// assert!(Rel::Ge.allows_zero() && !Rel::Gt.allows_zero());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Rel {
    /// `> 0`
    Gt,
    /// `>= 0`
    Ge,
    /// `< 0`
    Lt,
    /// `<= 0`
    Le,
    /// `!= 0`
    Ne,
}

impl Rel {
    /// Whether a value with this sign (against zero) satisfies the relation.
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_sym::region::Rel;
    /// assert!(Rel::Ge.holds(Ordering::Equal) && !Rel::Gt.holds(Ordering::Equal));
    /// assert!(Rel::Ne.holds(Ordering::Less));
    /// ```
    #[must_use]
    pub fn holds(self, sign: Ordering) -> bool {
        match self {
            Rel::Gt => sign == Ordering::Greater,
            Rel::Ge => sign != Ordering::Less,
            Rel::Lt => sign == Ordering::Less,
            Rel::Le => sign != Ordering::Greater,
            Rel::Ne => sign != Ordering::Equal,
        }
    }

    /// The relation for the negated value (`f > 0` ⟺ `-f < 0`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::Rel;
    /// assert_eq!(Rel::Ge.flip(), Rel::Le);
    /// assert_eq!(Rel::Ne.flip(), Rel::Ne);
    /// ```
    #[must_use]
    pub fn flip(self) -> Rel {
        match self {
            Rel::Gt => Rel::Lt,
            Rel::Ge => Rel::Le,
            Rel::Lt => Rel::Gt,
            Rel::Le => Rel::Ge,
            Rel::Ne => Rel::Ne,
        }
    }

    /// Whether zero itself satisfies the relation.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::Rel;
    /// assert!(Rel::Le.allows_zero() && !Rel::Ne.allows_zero());
    /// ```
    #[must_use]
    pub fn allows_zero(self) -> bool {
        matches!(self, Rel::Ge | Rel::Le)
    }

    /// The operator as text (`>`, `>=`, `<`, `<=`, `!=`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::Rel;
    /// assert_eq!(Rel::Ne.symbol(), "!=");
    /// assert_eq!(Rel::Ge.symbol(), ">=");
    /// ```
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Rel::Gt => ">",
            Rel::Ge => ">=",
            Rel::Lt => "<",
            Rel::Le => "<=",
            Rel::Ne => "!=",
        }
    }
}

/// The condition `expr rel 0`.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, region::{Condition, Rel}};
/// let c = Condition::new(parse_ratfn("2.736 - 6.32K", &["K"]).unwrap(), Rel::Gt);
/// assert_eq!(c.to_string(), "2.736 - 6.32K > 0");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Condition {
    /// The expression compared with zero.
    pub expr: RatFn,
    /// The relation.
    pub rel: Rel,
}

impl Condition {
    /// `expr rel 0`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{region::{Condition, Rel}, RatFn};
    /// let c = Condition::new(RatFn::symbol("K"), Rel::Ge);
    /// assert_eq!(c.rel, Rel::Ge);
    /// assert_eq!(c.to_string(), "K >= 0");
    /// ```
    #[must_use]
    pub fn new(expr: RatFn, rel: Rel) -> Condition {
        Condition { expr, rel }
    }
}

impl fmt::Display for Condition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {} 0", self.expr, self.rel.symbol())
    }
}

/// The square-free decomposition `[(f_1, 1), (f_2, 2), …]` of a non-zero
/// integer-primitive polynomial, up to a constant factor: recursively, the
/// content in the first symbol, then Yun's algorithm on the primitive part.
pub(crate) fn square_free(p: &MPoly) -> Vec<(MPoly, u32)> {
    let mut out: Vec<(MPoly, u32)> = Vec::new();
    let syms = p.symbols();
    let Some(&x) = syms.first() else {
        return out;
    };
    let c = content_in(p, x);
    if !c.is_constant() {
        out.extend(square_free(&c));
    }
    let f = p.div_exact(&c).unwrap_or_default();
    // Yun: a_i = gcd(b_i, d_i), b_{i+1} = b_i / a_i, d_{i+1} = d_i / a_i - b_{i+1}'.
    let df = f.partial(x);
    let a0 = gcd(&f, &df);
    let mut b = f.div_exact(&a0).unwrap_or_default();
    let mut d = &df.div_exact(&a0).unwrap_or_default() - &b.partial(x);
    let mut i = 1;
    while !b.is_constant() {
        let a = gcd(&b, &d);
        b = b.div_exact(&a).unwrap_or_default();
        d = &d.div_exact(&a).unwrap_or_default() - &b.partial(x);
        if !a.is_constant() {
            out.push((a.integer_primitive().1, i));
        }
        i += 1;
    }
    out
}

/// Whether a polynomial is positive for every real value of its symbols: in
/// one symbol, no real root and a positive value; in several, a sufficient
/// test — every exponent even, every coefficient positive, a constant term.
pub(crate) fn is_positive_definite(p: &MPoly) -> bool {
    let syms = p.symbols();
    match syms.as_slice() {
        [] => p.leading_coeff().is_positive(),
        [s] => {
            let Some(u) = p.to_univariate(*s) else {
                return false;
            };
            crate::algnum::AlgNum::real_roots(&u).is_empty() && u.coeff(0).is_positive()
        }
        _ => {
            p.terms()
                .iter()
                .all(|(m, c)| c.is_positive() && m.factors().iter().all(|f| f.1 % 2 == 0))
                && p.terms().last().is_some_and(|t| t.0.is_one())
        }
    }
}

/// Simplifies a list of conditions (see the module docs): each factor once,
/// positive factors dropped, duplicates and conditions that always hold
/// removed. A condition that never holds is kept (as a constant condition).
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, region::{simplify_conditions, Condition, Rel}};
/// let f = parse_ratfn("(K^2 + 1)(K - T)^3 / (2T^2)", &["K", "T"]).unwrap();
/// let s = simplify_conditions(&[Condition::new(f, Rel::Gt), Condition::new(1.into(), Rel::Gt)]);
/// let text: Vec<String> = s.iter().map(ToString::to_string).collect();
/// assert_eq!(text, ["K - T > 0", "T != 0"]);
/// ```
#[must_use]
pub fn simplify_conditions(conds: &[Condition]) -> Vec<Condition> {
    let mut out: Vec<Condition> = Vec::new();
    let push = |c: Condition, out: &mut Vec<Condition>| {
        if let Some(v) = c.expr.as_constant() {
            if c.rel.holds(v.cmp(&zplane_poly::Q::from_integer(0.into()))) {
                return;
            }
        }
        if !out.contains(&c) {
            out.push(c);
        }
    };
    for c in conds {
        if let Some(v) = c.expr.as_constant() {
            push(Condition::new(RatFn::constant(v), c.rel), &mut out);
            continue;
        }
        let mut rel = c.rel;
        // The sign of c·N·D: N and D have positive leading coefficients after
        // taking integer-primitive parts; their constants fold into `rel`.
        let (cn, n) = c.expr.num().integer_primitive();
        let (cd, d) = c.expr.den().integer_primitive();
        if (cn.is_negative()) != (cd.is_negative()) {
            rel = rel.flip();
        }
        let mut kept = MPoly::one();
        let mut nonzero: Vec<MPoly> = Vec::new();
        for (part, is_den) in [(&n, false), (&d, true)] {
            for (q, m) in square_free(part) {
                let (sq, qp) = q.integer_primitive();
                if sq.is_negative() && m % 2 == 1 {
                    rel = rel.flip();
                }
                if is_positive_definite(&qp) {
                    continue;
                }
                if m % 2 == 1 {
                    kept = &kept * &qp;
                    if rel.allows_zero() && is_den {
                        nonzero.push(qp);
                    }
                } else if rel.allows_zero() && !is_den {
                    kept = &kept * &qp.pow(2);
                } else {
                    nonzero.push(qp);
                }
            }
        }
        if kept.is_constant() {
            // Only a positive constant is left: the relation of 1 to zero.
            push(Condition::new(RatFn::one_value(), rel), &mut out);
        } else {
            push(Condition::new(RatFn::from_poly(kept), rel), &mut out);
        }
        for q in nonzero {
            push(Condition::new(RatFn::from_poly(q), Rel::Ne), &mut out);
        }
    }
    out
}
