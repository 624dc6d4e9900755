//! Rational functions of a real algebraic number: `β = A(α)/B(α)` exactly.
//!
//! `β` lies in the field `Q(α) = Q[x]/(m)`, `m` the minimal polynomial of
//! `α`, of degree `d`. It is computed there as the residue `A · B^{-1} mod m`
//! (the inverse by the extended Euclidean algorithm over `Q`, which exists
//! because `m` is irreducible and does not divide `B`). Its minimal
//! polynomial is the first linear dependence among `1, β, β^2, …` written in
//! the basis `1, x, …, x^(d-1)` (exact Gaussian elimination over `Q`); its
//! degree divides `d`. The root of that polynomial which is `β` is then
//! isolated by interval evaluation of `A` and `B` over `α`'s isolating
//! interval, bisected until the enclosure meets exactly one of the candidate
//! roots' isolating intervals (candidates are refined alongside, so the loop
//! ends: distinct roots separate). Everything is exact; no floating point
//! decides anything.

use num_traits::{One, Signed, Zero};
use zplane_poly::{Poly, Q};

use crate::algnum::AlgNum;

/// Above this degree of `α` the linear algebra (`O(d^3)` operations on
/// growing rationals) is not attempted.
const MAX_DEGREE: usize = 64;

/// `p mod m` over `Q` (`m` of degree at least 1).
fn rem(p: &Poly<Q>, m: &Poly<Q>) -> Poly<Q> {
    match p.div_rem(m) {
        Ok((_, r)) => r,
        Err(_) => p.clone(),
    }
}

/// `b^{-1} mod m` by the extended Euclidean algorithm; `None` when
/// `gcd(b, m) ≠ 1`.
fn inverse_mod(b: &Poly<Q>, m: &Poly<Q>) -> Option<Poly<Q>> {
    // Invariant: r0 = s0 b (mod m), r1 = s1 b (mod m).
    let (mut r0, mut r1) = (m.clone(), rem(b, m));
    let (mut s0, mut s1) = (Poly::<Q>::zero(), Poly::<Q>::one());
    while !r1.is_zero() {
        let (q, r) = r0.div_rem(&r1).ok()?;
        let s = &s0 - &(&q * &s1);
        r0 = std::mem::replace(&mut r1, r);
        s0 = std::mem::replace(&mut s1, s);
    }
    if r0.degree() != Some(0) {
        return None;
    }
    let c = r0.coeff(0);
    Some(rem(&s0.map(|x| x / &c), m))
}

/// Coefficients of `p` (degree `< d`) as a vector of length `d`.
fn vector(p: &Poly<Q>, d: usize) -> Vec<Q> {
    (0..d).map(|k| p.coeff(k)).collect()
}

/// The minimal polynomial over `Q` of the element `beta` of `Q[x]/(m)`
/// (`m` irreducible of degree `d`): the first dependence among its powers.
fn minimal_polynomial(beta: &Poly<Q>, m: &Poly<Q>, d: usize) -> Poly<Q> {
    // Rows of an echelon basis, each with the combination of powers of β
    // that produces it, and its pivot column.
    let mut basis: Vec<(Vec<Q>, Vec<Q>, usize)> = Vec::new();
    let mut power = Poly::<Q>::one();
    for k in 0..=d {
        let mut v = vector(&power, d);
        let mut comb = vec![Q::zero(); d + 1];
        comb[k] = Q::one();
        for (row, rc, piv) in &basis {
            if v[*piv].is_zero() {
                continue;
            }
            let f = &v[*piv] / &row[*piv];
            for (a, b) in v.iter_mut().zip(row) {
                *a -= &f * b;
            }
            for (a, b) in comb.iter_mut().zip(rc) {
                *a -= &f * b;
            }
        }
        match v.iter().position(|c| !c.is_zero()) {
            Some(piv) => basis.push((v, comb, piv)),
            None => {
                comb.truncate(k + 1);
                return Poly::from_ascending(comb);
            }
        }
        power = rem(&(&power * beta), m);
    }
    // d + 1 vectors in a space of dimension d are dependent.
    unreachable!("the powers of an element of a field of degree d are dependent by d")
}

/// `[lo, hi]` of `p` over the interval `[a, b]` by Horner's scheme in
/// interval arithmetic (exact rational ends; an enclosure, not the range).
fn horner_interval(p: &Poly<Q>, a: &Q, b: &Q) -> (Q, Q) {
    let mut lo = Q::zero();
    let mut hi = Q::zero();
    for c in p.coeffs().iter().rev() {
        let prods = [&lo * a, &lo * b, &hi * a, &hi * b];
        let mut mn = prods[0].clone();
        let mut mx = prods[0].clone();
        for x in &prods[1..] {
            if *x < mn {
                mn = x.clone();
            }
            if *x > mx {
                mx = x.clone();
            }
        }
        lo = mn + c;
        hi = mx + c;
    }
    (lo, hi)
}

/// An enclosure of `num/den` over `[a, b]`, or `None` while the enclosure
/// of `den` contains 0.
fn quotient_interval(num: &Poly<Q>, den: &Poly<Q>, a: &Q, b: &Q) -> Option<(Q, Q)> {
    let (nl, nh) = horner_interval(num, a, b);
    let (dl, dh) = horner_interval(den, a, b);
    if !(dl.is_positive() || dh.is_negative()) {
        return None;
    }
    let prods = [&nl / &dl, &nl / &dh, &nh / &dl, &nh / &dh];
    let mn = prods.iter().min().cloned()?;
    let mx = prods.iter().max().cloned()?;
    Some((mn, mx))
}

impl AlgNum {
    /// The value `num(α)/den(α)` at this number `α`, exactly: a rational, or
    /// a root of its own minimal polynomial with an isolating interval.
    /// `None` when `den(α) = 0`, or when `α` has degree above 64 (the exact
    /// linear algebra is not attempted there).
    ///
    /// The gain of a root locus at a break point `α` is such a value,
    /// `K = -D(α)/N(α)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::AlgNum;
    /// let a = AlgNum::real_roots(&"z^3 - 2".parse().unwrap()).remove(0); // 2^(1/3)
    /// // α^3 = 2 exactly, and (α^2 + 1)/α = α + 1/α = α + α^2/2.
    /// let cube = a.map_rational(&"z^3".parse().unwrap(), &Poly::one()).unwrap();
    /// assert_eq!(cube, AlgNum::Rational(Q::from_integer(2.into())));
    /// let b = a.map_rational(&"z^2 + 1".parse().unwrap(), &"z".parse().unwrap()).unwrap();
    /// assert!((b.to_f64() - (2f64.cbrt() + 2f64.cbrt().recip())).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn map_rational(&self, num: &Poly<Q>, den: &Poly<Q>) -> Option<AlgNum> {
        let (m, lo, hi) = match self {
            AlgNum::Rational(q) => {
                let d = den.eval(q);
                return (!d.is_zero()).then(|| AlgNum::Rational(num.eval(q) / d));
            }
            AlgNum::Root { poly, lo, hi } => (poly, lo, hi),
            // Numbers defined over transcendental constants have no minimal
            // polynomial over Q.
            AlgNum::Const(_) => return None,
        };
        let d = m.degree()?;
        if d > MAX_DEGREE {
            return None;
        }
        let inv = inverse_mod(den, m)?;
        let beta = rem(&(&rem(num, m) * &inv), m);
        if beta.degree().unwrap_or(0) == 0 {
            return Some(AlgNum::Rational(beta.coeff(0)));
        }
        let mp = minimal_polynomial(&beta, m, d);
        if mp.degree() == Some(1) {
            return Some(AlgNum::Rational(-mp.coeff(0) / mp.coeff(1)));
        }
        let mut candidates: Vec<(Q, Q)> = AlgNum::real_roots(&mp)
            .into_iter()
            .filter_map(|c| match c {
                AlgNum::Root { lo, hi, .. } => Some((lo, hi)),
                AlgNum::Rational(_) | AlgNum::Const(_) => None,
            })
            .collect();
        let mp = crate::algnum::primitive_q(&mp);
        let (mut lo, mut hi) = (lo.clone(), hi.clone());
        loop {
            if let Some((el, eh)) = quotient_interval(num, den, &lo, &hi) {
                // Candidates whose interval misses the enclosure are not β.
                candidates.retain(|(cl, ch)| !(ch < &el || cl > &eh));
                if candidates.len() == 1 {
                    let (cl, ch) = candidates.swap_remove(0);
                    return Some(AlgNum::Root { poly: mp, lo: cl, hi: ch });
                }
                if candidates.is_empty() {
                    // Not reachable: β is a real root of mp inside the enclosure.
                    return None;
                }
                for (cl, ch) in &mut candidates {
                    let _ = crate::algnum::bisect(&mp, cl, ch);
                }
            }
            if let Some(r) = crate::algnum::bisect(m, &mut lo, &mut hi) {
                // α is irreducible of degree ≥ 2, so no midpoint is its root;
                // kept for safety: evaluate at the exact point.
                return AlgNum::Rational(r).map_rational(num, den);
            }
        }
    }
}

impl AlgNum {
    /// The isolating interval's ends (`(q, q)` for a rational `q`): the value
    /// lies in the closed interval.
    fn bounds(&self) -> (Q, Q) {
        match self {
            AlgNum::Rational(q) => (q.clone(), q.clone()),
            AlgNum::Root { lo, hi, .. } => (lo.clone(), hi.clone()),
            AlgNum::Const(c) => {
                let (lo, hi) = c.interval();
                (lo.clone(), hi.clone())
            }
        }
    }

    /// A rational strictly between this number and a larger one (`None` when
    /// `other` is not larger): bisection of the hull of their isolating
    /// intervals, each midpoint compared exactly with both numbers; the hull
    /// always contains `[self, other]` and halves, so a midpoint falls
    /// between them once it is shorter than twice their distance.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::AlgNum;
    /// let r = AlgNum::real_roots(&"z^2 - 2".parse().unwrap());
    /// let q = r[0].rational_between(&r[1]).unwrap();
    /// assert!(r[0].cmp_rational(&q).is_lt() && r[1].cmp_rational(&q).is_gt());
    /// ```
    #[must_use]
    pub fn rational_between(&self, other: &AlgNum) -> Option<Q> {
        if self.cmp_exact(other) != std::cmp::Ordering::Less {
            return None;
        }
        let (mut lo, _) = self.bounds();
        let (_, mut hi) = other.bounds();
        loop {
            let m = (&lo + &hi) / Q::from_integer(2.into());
            if self.cmp_rational(&m).is_ge() {
                lo = m;
            } else if other.cmp_rational(&m).is_le() {
                hi = m;
            } else {
                return Some(m);
            }
        }
    }

    /// A rational strictly above this number (the upper end of its
    /// isolating interval plus one).
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_sym::region::AlgNum;
    /// let sqrt2 = AlgNum::real_roots(&"z^2 - 2".parse().unwrap())[1].clone();
    /// assert_eq!(sqrt2.cmp_rational(&sqrt2.rational_above()), Ordering::Less);
    /// ```
    #[must_use]
    pub fn rational_above(&self) -> Q {
        self.bounds().1 + Q::one()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn values_in_a_cubic_field() {
        // α = 2^(1/3) = 1.2599210498948732 (mpmath, 30 digits:
        // 1.25992104989487316476721060728). β = 1/(α - 1) has minimal
        // polynomial (1/β + 1)^3 = 2, i.e. β^3 - 3β^2 - 3β - 1 = 0.
        let a = AlgNum::real_roots(&p("z^3 - 2")).remove(0);
        let b = a.map_rational(&Poly::one(), &p("z - 1")).unwrap();
        let AlgNum::Root { poly, .. } = &b else { panic!("irrational") };
        assert_eq!(poly, &p("z^3 - 3z^2 - 3z - 1"));
        // 1/(2^(1/3) - 1) = 3.847322101863072 (mpmath).
        assert!((b.to_f64() - 3.847_322_101_863_072).abs() < 1e-14);
        // α^2 · α = 2, and α^2/α = α (the same number, so equal by value).
        let sq = a.map_rational(&p("z^2"), &Poly::one()).unwrap();
        assert_eq!(sq.map_rational(&p("z^3"), &Poly::one()).unwrap().to_string(), "4");
        assert_eq!(a.map_rational(&p("z^2"), &p("z")).unwrap(), a);
        // den(α) = 0 has no value.
        assert!(a.map_rational(&Poly::one(), &p("z^3 - 2")).is_none());
    }

    #[test]
    fn conjugates_are_told_apart() {
        // α = ±sqrt(2): β = α + 1 is 1 ± sqrt(2); the isolation picks the
        // conjugate that belongs to each α.
        let r = AlgNum::real_roots(&p("z^2 - 2"));
        let lo = r[0].map_rational(&p("z + 1"), &Poly::one()).unwrap();
        let hi = r[1].map_rational(&p("z + 1"), &Poly::one()).unwrap();
        assert_eq!(lo.to_string(), "1 - sqrt(2)");
        assert_eq!(hi.to_string(), "1 + sqrt(2)");
        // A cyclic field: the roots of x^3 - 3x + 1 are 2cos(40°), 2cos(80°)
        // and 2cos(160°), and β = α^2 - 2 = 2cos(2θ) permutes them, so the
        // three images are the three roots again, each a different one.
        let r = AlgNum::real_roots(&p("z^3 - 3z + 1"));
        let images: Vec<AlgNum> =
            r.iter().map(|a| a.map_rational(&p("z^2 - 2"), &Poly::one()).unwrap()).collect();
        for (a, b) in r.iter().zip(&images) {
            let (x, y) = (a.to_f64(), b.to_f64());
            assert!((x * x - 2.0 - y).abs() < 1e-14, "{x} -> {y}");
            assert!(r.contains(b));
        }
        assert!(images[0] != images[1] && images[1] != images[2] && images[0] != images[2]);
    }

    #[test]
    fn rationals_between() {
        let r = AlgNum::real_roots(&p("z^2 - 2"));
        let third = AlgNum::Rational(Q::new(1.into(), 3.into()));
        // sqrt(2) = 1.41421356..., so 1.4142 < q < sqrt(2) must come out
        // between the rational 1.4142 and sqrt(2) (close: refinement needed).
        let close = AlgNum::Rational(Q::new(14142.into(), 10000.into()));
        let q = close.rational_between(&r[1]).unwrap();
        assert!(q > Q::new(14142.into(), 10000.into()) && r[1].cmp_rational(&q).is_gt());
        assert!(r[1].rational_between(&third).is_none());
        assert!(r[1].rational_between(&r[1].clone()).is_none());
        let q = third.rational_between(&AlgNum::Rational(Q::one())).unwrap();
        assert_eq!(q, Q::new(2.into(), 3.into()));
        assert!(r[1].cmp_rational(&r[1].rational_above()).is_lt());
    }

    #[test]
    fn rational_arguments() {
        let a = AlgNum::Rational(Q::new(1.into(), 2.into()));
        assert_eq!(a.map_rational(&p("z + 1"), &p("z")).unwrap().to_string(), "3");
        assert!(a.map_rational(&Poly::one(), &p("2z - 1")).is_none());
    }
}
