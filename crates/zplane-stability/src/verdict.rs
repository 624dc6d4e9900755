//! Verdicts, criteria, root counts, and the exact steps every test shares.
//!
//! A test first *counts*: `outside` roots (outside the unit circle, or in the
//! open right half plane for polynomials in s) and `on_boundary` roots (on the
//! circle / the imaginary axis), with multiplicity. The verdict follows the
//! command-line contract: `stable` when every root is inside; `unstable` when
//! some root is outside or a boundary root is repeated; `marginal` when none
//! is outside and every boundary root is simple. Whether a boundary root is
//! repeated is decided exactly: it is one iff `gcd(P, P')` has a root on the
//! boundary, which the same test counts.

use std::fmt;

use zplane_poly::{Coeff, Poly, Q};

use crate::coeff::{Decision, WorkCoeff};
use crate::error::StabilityError;

/// The outcome of a stability test.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{raible, Verdict};
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// assert_eq!(raible(&p).unwrap().verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Verdict {
    /// Every root strictly inside the unit circle (left half plane).
    Stable,
    /// Some root outside, or a repeated root on the boundary.
    Unstable {
        /// Roots outside, with multiplicity.
        outside: usize,
        /// Roots on the boundary, with multiplicity.
        on_boundary: usize,
    },
    /// No root outside; simple roots on the boundary.
    Marginal {
        /// Roots on the boundary.
        on_boundary: usize,
    },
    /// Floating point cannot settle a criterion: it is within rounding of its boundary.
    TooCloseToCall {
        /// The test.
        test: &'static str,
        /// The criterion or table entry that could not be decided.
        criterion: String,
    },
    /// The verdict depends on parameters: see the test's conditions and region.
    Conditional,
}

impl Verdict {
    /// The name used in JSON output: `stable`, `unstable`, `marginal`,
    /// `too_close_to_call`, `conditional`.
    ///
    /// # Examples
    /// Example 4.5.3: `(z - 2)(z^2 - 0.4z + 0.2)` has one root outside, none on the circle; `z^2 - 1` has both on it (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{jury, Verdict};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let v = jury(&p).unwrap().verdict().clone();
    /// assert_eq!(v.name(), "unstable");
    /// assert_eq!(Verdict::Stable.name(), "stable");
    /// ```
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Verdict::Stable => "stable",
            Verdict::Unstable { .. } => "unstable",
            Verdict::Marginal { .. } => "marginal",
            Verdict::TooCloseToCall { .. } => "too_close_to_call",
            Verdict::Conditional => "conditional",
        }
    }

    /// Roots outside, where known.
    ///
    /// # Examples
    /// Example 4.5.3: `(z - 2)(z^2 - 0.4z + 0.2)` has one root outside, none on the circle; `z^2 - 1` has both on it (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{jury, Verdict};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let v = jury(&p).unwrap().verdict().clone();
    /// assert_eq!(v.outside(), Some(1));
    /// assert_eq!(Verdict::Conditional.outside(), None);
    /// ```
    #[must_use]
    pub fn outside(&self) -> Option<usize> {
        match self {
            Verdict::Stable | Verdict::Marginal { .. } => Some(0),
            Verdict::Unstable { outside, .. } => Some(*outside),
            _ => None,
        }
    }

    /// Roots on the boundary, where known.
    ///
    /// # Examples
    /// Example 4.5.3: `(z - 2)(z^2 - 0.4z + 0.2)` has one root outside, none on the circle; `z^2 - 1` has both on it (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{jury, Verdict};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let v = jury(&p).unwrap().verdict().clone();
    /// assert_eq!(v.on_boundary(), Some(0));
    /// assert_eq!(Verdict::Marginal { on_boundary: 2 }.on_boundary(), Some(2));
    /// ```
    #[must_use]
    pub fn on_boundary(&self) -> Option<usize> {
        match self {
            Verdict::Stable => Some(0),
            Verdict::Unstable { on_boundary, .. } | Verdict::Marginal { on_boundary } => {
                Some(*on_boundary)
            }
            _ => None,
        }
    }

    /// The verdict for exact counts, given whether a boundary root is repeated.
    ///
    /// # Examples
    /// ```
    /// use zplane_stability::{Count, Verdict};
    /// let c = Count { outside: 0, on_boundary: 2 };
    /// assert_eq!(Verdict::from_count(c, false), Verdict::Marginal { on_boundary: 2 });
    /// assert_eq!(Verdict::from_count(c, true), Verdict::Unstable { outside: 0, on_boundary: 2 });
    /// assert_eq!(Verdict::from_count(Count::default(), false), Verdict::Stable);
    /// ```
    #[must_use]
    pub fn from_count(c: Count, repeated_boundary_root: bool) -> Self {
        if c.outside > 0 || (c.on_boundary > 0 && repeated_boundary_root) {
            Verdict::Unstable { outside: c.outside, on_boundary: c.on_boundary }
        } else if c.on_boundary > 0 {
            Verdict::Marginal { on_boundary: c.on_boundary }
        } else {
            Verdict::Stable
        }
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let roots = |n: usize| if n == 1 { "1 root".to_string() } else { format!("{n} roots") };
        match self {
            Verdict::Stable => f.write_str("stable"),
            Verdict::Unstable { outside, on_boundary: 0 } => {
                write!(f, "unstable: {} outside", roots(*outside))
            }
            Verdict::Unstable { outside, on_boundary } => write!(
                f,
                "unstable: {} outside, {} on the boundary (a repeated one among them)",
                roots(*outside),
                roots(*on_boundary)
            ),
            Verdict::Marginal { on_boundary } => {
                write!(f, "marginal: {} on the boundary, none outside", roots(*on_boundary))
            }
            Verdict::TooCloseToCall { test, criterion } => {
                write!(f, "too close to call in floating point ({test}: {criterion})")
            }
            Verdict::Conditional => f.write_str("conditional on the parameters"),
        }
    }
}

/// Root counts with multiplicity.
///
/// # Examples
/// ```
/// use zplane_stability::{Count, Verdict};
/// let c = Count { outside: 1, on_boundary: 0 };
/// assert_eq!(Verdict::from_count(c, false).outside(), Some(c.outside));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Count {
    /// Outside the unit circle (open right half plane).
    pub outside: usize,
    /// On the unit circle (imaginary axis).
    pub on_boundary: usize,
}

/// One criterion of a test, with whether it holds.
///
/// The criterion is `expr > 0` for the working value `expr`; `text` is the
/// textbook's form (`|a_0| < |a_n|`) and `detail` the same with numbers
/// (`0.4 < 1`).
///
/// # Examples
/// Example 4.5.5 at `K = 2`: Jury's third criterion for `z^2 + 0.6z + 0.4` is
/// `|a_0| < |a_2|`, `0.4 < 1`, read as `a_2^2 - a_0^2 = 1 - 0.16 = 0.84 > 0` (by hand).
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{jury, Decision};
/// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
/// let j = jury(&p).unwrap();
/// let c = &j.criteria()[2];
/// assert_eq!((c.text(), c.detail()), ("|a_0| < |a_2|", "|0.4| < |1|"));
/// assert_eq!(c.expr(), &Q::new(21.into(), 25.into()));
/// assert_eq!((c.decision(), c.holds()), (Decision::Positive, Some(true)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Criterion<W> {
    pub(crate) text: String,
    pub(crate) latex: String,
    pub(crate) detail: String,
    pub(crate) expr: W,
    pub(crate) decision: Decision,
}

impl<W: WorkCoeff> Criterion<W> {
    pub(crate) fn new(text: String, latex: String, detail: String, expr: W) -> Self {
        let decision = expr.decide();
        Criterion { text, latex, detail, expr, decision }
    }

    /// The criterion as the textbook writes it (`P(1) > 0`, `|b_0| > |b_2|`).
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `P(1) = 1 + 0.6 + 0.4 = 2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let c = &j.criteria()[0];
    /// assert_eq!(c.text(), "P(1) > 0");
    /// ```
    #[must_use]
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The criterion in LaTeX.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `P(1) = 1 + 0.6 + 0.4 = 2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// assert!(j.criteria()[0].latex().contains("P(1)"));
    /// ```
    #[must_use]
    pub fn latex(&self) -> &str {
        &self.latex
    }

    /// The criterion with the table's values filled in.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `P(1) = 1 + 0.6 + 0.4 = 2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let c = &j.criteria()[0];
    /// assert_eq!(c.detail(), "P(1) = 2 > 0");
    /// ```
    #[must_use]
    pub fn detail(&self) -> &str {
        &self.detail
    }

    /// The quantity that must be positive for the criterion to hold.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `P(1) = 1 + 0.6 + 0.4 = 2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let c = &j.criteria()[0];
    /// assert_eq!(c.expr().to_string(), "2");
    /// ```
    #[must_use]
    pub fn expr(&self) -> &W {
        &self.expr
    }

    /// `Some(true)` or `Some(false)` when decided; `None` when it depends on a
    /// parameter or is within floating-point rounding of its boundary.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `P(1) = 1 + 0.6 + 0.4 = 2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let c = &j.criteria()[0];
    /// assert_eq!(c.holds(), Some(true));
    /// // Symbolic: P(1) = K > 0 depends on K.
    /// let s = zplane_sym::parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    /// assert_eq!(zplane_stability::jury(&s).unwrap().criteria()[0].holds(), None);
    /// ```
    #[must_use]
    pub fn holds(&self) -> Option<bool> {
        match self.decision {
            Decision::Positive => Some(true),
            Decision::Zero | Decision::Negative => Some(false),
            _ => None,
        }
    }

    /// How the criterion's quantity was decided.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `P(1) = 1 + 0.6 + 0.4 = 2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::Decision;
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// assert_eq!(j.criteria()[0].decision(), Decision::Positive);
    /// ```
    #[must_use]
    pub fn decision(&self) -> Decision {
        self.decision
    }

    /// `{"text", "detail", "holds"}` for JSON output (`holds` null when undecided).
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `P(1) = 1 + 0.6 + 0.4 = 2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let v = j.criteria()[0].to_json();
    /// assert_eq!(v["text"], "P(1) > 0");
    /// assert_eq!(v["holds"], true);
    /// ```
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({ "text": self.text, "detail": self.detail, "holds": self.holds() })
    }
}

/// Which test a count is computed by (for the repeated-root step).
pub(crate) type CountFn = fn(&Poly<Q>) -> Result<Count, StabilityError>;

/// The exact verdict: count, then decide whether a boundary root is repeated
/// by counting the boundary roots of `gcd(P, P')` with the same test.
pub(crate) fn exact_verdict(p: &Poly<Q>, count: CountFn) -> Result<Verdict, StabilityError> {
    // A primitive integer polynomial (a positive factor: the same roots and
    // the same signs in every table) keeps the arithmetic in integers.
    let mut c = p.coeffs().to_vec();
    crate::coeff::WorkCoeff::normalise_row(&mut c);
    let p = &Poly::from_ascending(c).with_var(p.var());
    let c = count(p)?;
    let repeated = if c.outside == 0 && c.on_boundary > 0 {
        let d = p.gcd(&p.derivative());
        d.degree().unwrap_or(0) > 0 && count(&d)?.on_boundary > 0
    } else {
        false
    };
    Ok(Verdict::from_count(c, repeated))
}

/// Checks the input: non-zero and finite.
pub(crate) fn check_input<C: crate::StabCoeff>(p: &Poly<C>) -> Result<usize, StabilityError> {
    let Some(n) = p.degree() else {
        return Err(StabilityError::ZeroPolynomial);
    };
    if C::KIND == crate::Kind::Float {
        for (k, a) in p.coeffs().iter().enumerate() {
            // A float is exact (a binary rational) unless it is infinite or
            // NaN; the rational itself is not needed here (building it
            // reduces by a big-integer gcd, half of a degree-10 float table).
            let finite = match a.as_f64() {
                Some(v) => v.is_finite(),
                None => a.to_exact().is_some(),
            };
            if !finite {
                return Err(StabilityError::NotFinite { power: k });
            }
        }
    }
    Ok(n)
}

/// The exact coefficients of a numeric polynomial.
pub(crate) fn to_exact<C: crate::StabCoeff>(p: &Poly<C>) -> Result<Poly<Q>, StabilityError> {
    let c: Option<Vec<Q>> = p.coeffs().iter().map(crate::StabCoeff::to_exact).collect();
    match c {
        Some(c) => Ok(Poly::from_ascending(c).with_var(p.var())),
        None => Err(StabilityError::NeedsNumeric { what: "an exact verdict" }),
    }
}

/// The coefficients of `P((1 + σε) z)` (ascending), as series with `prec` terms:
/// `a_k (1 + σε)^k`.
pub(crate) fn eps_scaled(p: &Poly<Q>, sigma: i64, prec: usize) -> Vec<crate::eps::Eps> {
    let mut pow = vec![Q::from_i64(1)]; // (1 + σε)^k as a polynomial in ε
    let mut out = Vec::new();
    for a in p.coeffs() {
        let c: Vec<Q> = pow.iter().map(|x| x * a).collect();
        out.push(crate::eps::Eps::from_poly(&c, prec));
        let mut next = vec![Q::from_i64(0); pow.len() + 1];
        for (i, x) in pow.iter().enumerate() {
            next[i] += x;
            next[i + 1] += x * Q::from_i64(sigma);
        }
        pow = next;
    }
    out
}

/// The count for a singular Schur–Cohn array: split off `g = gcd(P, P^*)`
/// (every root on the circle and every pair `r, 1/r`), count its circle roots
/// exactly ([`crate::circle`]), give it one outside root per pair, and count
/// `P / g` with the same test; a singular array without such a factor goes to
/// Jury's limit `z → (1 ± ε) z`.
pub(crate) fn singular_count(
    p: &Poly<Q>,
    test: &'static str,
    count: CountFn,
    count_eps: fn(Vec<crate::eps::Eps>) -> Result<Option<usize>, StabilityError>,
) -> Result<Count, StabilityError> {
    let (_, pp) = p.strip_zero_roots();
    let g = pp.gcd(&pp.reverse());
    let dg = g.degree().unwrap_or(0);
    if dg == 0 {
        // No root on the circle: two certified counts on circles around it
        // usually decide (fast); the exact limit method otherwise.
        if let Some(outside) = crate::quick::annulus_count(&pp) {
            return Ok(Count { outside, on_boundary: 0 });
        }
        return limit_count(p, test, count_eps);
    }
    let h =
        pp.div_exact(&g).map_err(|e| StabilityError::Unresolved { test, what: e.to_string() })?;
    let on = crate::circle::circle_roots(&g);
    let rest = count(&h)?;
    Ok(Count { outside: (dg - on) / 2 + rest.outside, on_boundary: on + rest.on_boundary })
}

/// The work budget of each run of the limit method's recursion, in the
/// units of [`crate::eps::with_budget`] (products of 64-bit words): `10^8`,
/// about two seconds in the test profile (10^9 took 21 s at degree 40; the
/// series' rational coefficients grow with every level: degree 10 with 16
/// terms took 1.9 s and degree 20 with 4 terms 6 s before the budget).
pub(crate) const MAX_EPS_WORK: u64 = 100_000_000;

/// Jury's limit method for a singular Schur–Cohn table: roots strictly outside
/// stay outside under `z → (1 + ε) z` and the boundary roots move inside; under
/// `z → (1 - ε) z` they move outside. `count_eps` counts the roots outside for
/// a regular table over series (`Ok(None)` when its precision ran out).
pub(crate) fn limit_count(
    p: &Poly<Q>,
    test: &'static str,
    count_eps: fn(Vec<crate::eps::Eps>) -> Result<Option<usize>, StabilityError>,
) -> Result<Count, StabilityError> {
    let n = p.degree().unwrap_or(0);
    let mut out = [0usize; 2];
    for (slot, sigma) in [(0usize, 1i64), (1, -1)] {
        // Most limits are decided by the first terms of each series: start
        // short and double (a cancellation to the known precision is detected,
        // never guessed).
        let mut prec = 4;
        loop {
            let (c, spent) =
                crate::eps::with_budget(MAX_EPS_WORK, || count_eps(eps_scaled(p, sigma, prec)));
            if spent {
                return Err(StabilityError::WorkLimit {
                    test,
                    what: format!(
                        "the singular table's z -> (1 ± ε)z limit at degree {n} with {prec} series \
                         terms ran past the limit-method work limit of 10^8 word products; no \
                         pair of circles 1 ± 2^-k (k = 8, 16, 32, 64) decided the count either"
                    ),
                });
            }
            if let Some(c) = c? {
                out[slot] = c;
                break;
            }
            prec *= 2;
            if prec > 16 * (n + 8) {
                return Err(StabilityError::Unresolved {
                    test,
                    what: format!(
                        "the z -> (1 ± ε)z limit needed more than {} series terms",
                        prec / 2
                    ),
                });
            }
        }
    }
    Ok(Count { outside: out[0], on_boundary: out[1].saturating_sub(out[0]) })
}

/// `x^2 - y^2` (`|x| > |y|` as a ring expression).
pub(crate) fn abs_gt<W: Coeff>(x: &W, y: &W) -> W {
    // Exact rationals: one reduction instead of one per operation.
    if let (Some(a), Some(b)) = (x.as_rational(), y.as_rational()) {
        if let Some(d) = W::from_rational(crate::exact::sq_diff(a, b)) {
            return d;
        }
    }
    x.clone() * x.clone() - y.clone() * y.clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A NaN or infinite float coefficient is an error naming its power, in
    /// every test; a finite one (however large or small) is not.
    #[test]
    fn non_finite_float_coefficients_are_errors() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            // z^2 + bad z + 0.25: the coefficient of z^1.
            let p = Poly::from_descending([1.0, bad, 0.25]);
            let want: Result<(), _> = Err(StabilityError::NotFinite { power: 1 });
            assert_eq!(check_input(&p).map(|_| ()), want);
            assert_eq!(crate::jury(&p).map(|_| ()), want);
            assert_eq!(crate::raible(&p).map(|_| ()), want);
            assert_eq!(crate::routh_z(&p).map(|_| ()), want);
        }
        let p = Poly::from_descending([1.0, f64::MAX, 5e-324]);
        assert_eq!(check_input(&p), Ok(2));
    }
}
