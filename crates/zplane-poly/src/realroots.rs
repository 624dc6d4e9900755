//! Exact real-root isolation and exact root counts in the unit disk.
//!
//! Everything here works over [`Q`] with exact arithmetic: no root is
//! approximated and no tolerance is involved.
//!
//! * [`Poly::isolate_real_roots`]: disjoint rational intervals, one per
//!   distinct real root, with multiplicities. Multiplicities come from the
//!   square-free decomposition; each square-free factor is isolated by
//!   Descartes' rule of signs with bisection, on its primitive integer
//!   multiple (additions and shifts of integers only).
//! * [`Poly::count_roots_in_unit_disk`]: how many roots (with multiplicity)
//!   lie inside, on and outside the unit circle, by the Möbius map
//!   `z = (1 + w)/(1 - w)` to the left half plane, the Cauchy index of
//!   `F(iy)` (argument principle, a generalised Sturm sequence) and an exact
//!   count of the roots on the imaginary axis (real roots of
//!   `gcd(Re F(iy), Im F(iy))`).
//!
//! A polynomial in `z^-1` is read as the equation in `z` (its roots are those
//! of `z^n P(z^-1)`), as in [`Poly::roots`].

use std::cmp::Ordering;
use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use crate::coeff::{Q, q_to_f64};
use crate::descartes::IsoRoot;
use crate::poly::Poly;
use crate::subst::Mobius;

/// An isolating interval of one real root: the open interval `(lo, hi)`
/// containing exactly one root and no other root of the polynomial, or the
/// exact root `lo = hi`.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "z^2 - 2".parse().unwrap();
/// let mut r = p.isolate_real_roots();
/// assert_eq!(r.len(), 2);
/// r[1].refine(&"1/1000000".parse::<Q>().unwrap());
/// assert!((r[1].to_f64() - 2f64.sqrt()).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RealRootInterval {
    lo: Q,
    hi: Q,
    multiplicity: usize,
    /// Integer primitive square-free factor that has the root (positive scaling).
    factor: Vec<BigInt>,
}

impl RealRootInterval {
    /// The lower end.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // z^2 - 2: the ends of the positive root's interval bracket sqrt(2).
    /// let p: Poly<Q> = "z^2 - 2".parse().unwrap();
    /// let mut r = p.isolate_real_roots().remove(1);
    /// r.refine(&Q::new(1.into(), 10.into()));
    /// let two = Q::from_integer(2.into());
    /// assert!(r.lo().clone() > Q::from_integer(0.into()));
    /// assert!(r.lo() * r.lo() < two && r.hi() * r.hi() > two);
    /// ```
    #[must_use]
    pub fn lo(&self) -> &Q {
        &self.lo
    }
    /// The upper end.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // z - 3 has the one root 3: the interval holds it, whether exact or not.
    /// let p: Poly<Q> = "z - 3".parse().unwrap();
    /// let r = &p.isolate_real_roots()[0];
    /// let three = Q::from_integer(3.into());
    /// assert!(r.lo() <= &three && &three <= r.hi());
    /// ```
    #[must_use]
    pub fn hi(&self) -> &Q {
        &self.hi
    }
    /// The multiplicity of the root.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "(z - 3)^2 (z + 1)".parse().unwrap();
    /// let r = p.isolate_real_roots();
    /// assert_eq!(r.iter().map(|i| i.multiplicity()).collect::<Vec<_>>(), [1, 2]);
    /// ```
    #[must_use]
    pub fn multiplicity(&self) -> usize {
        self.multiplicity
    }
    /// Whether the root is known exactly (`lo = hi`, a rational root).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // The root 0 of z (z^2 - 2) is found exactly; sqrt(2) is not rational.
    /// let p: Poly<Q> = "z (z^2 - 2)".parse().unwrap();
    /// let r = p.isolate_real_roots();
    /// assert_eq!(r.len(), 3);
    /// assert!(r[1].is_exact() && r[1].lo() == &Q::from_integer(0.into()));
    /// assert!(!r[2].is_exact());
    /// ```
    #[must_use]
    pub fn is_exact(&self) -> bool {
        self.lo == self.hi
    }
    /// `hi - lo`.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 - 2".parse().unwrap();
    /// let mut r = p.isolate_real_roots().remove(1);
    /// let w = Q::new(1.into(), 1000.into());
    /// r.refine(&w);
    /// assert!(r.width() <= w && r.width() > Q::from_integer(0.into()));
    /// ```
    #[must_use]
    pub fn width(&self) -> Q {
        &self.hi - &self.lo
    }
    /// The square-free factor (integer, primitive) whose root this is, as a polynomial.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // The root sqrt(2) of (z^2 - 2)(z - 1/3)^2 belongs to the factor z^2 - 2;
    /// // 1/3 to 3z - 1 (integer and primitive).
    /// let p: Poly<Q> = "(z^2 - 2)(z - 1/3)^2".parse().unwrap();
    /// let r = p.isolate_real_roots();
    /// let third = r.iter().find(|i| i.multiplicity() == 2).unwrap();
    /// assert_eq!(third.factor().to_string(), "3z - 1");
    /// assert_eq!(r.last().unwrap().factor().to_string(), "z^2 - 2");
    /// ```
    #[must_use]
    pub fn factor(&self) -> Poly<Q> {
        Poly::from_ascending(
            self.factor.iter().map(|c| Q::from_integer(c.clone())).collect::<Vec<_>>(),
        )
    }

    /// Bisects until `hi - lo <= width` (or the root is hit exactly).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // z^2 - 3 to within 2^-20: the midpoint is sqrt(3) to 1e-6.
    /// let p: Poly<Q> = "z^2 - 3".parse().unwrap();
    /// let mut r = p.isolate_real_roots().remove(1);
    /// r.refine(&Q::new(1.into(), (1 << 20).into()));
    /// let mid = zplane_poly::coeff::q_to_f64(&((r.lo() + r.hi()) / Q::from_integer(2.into())));
    /// assert!((mid - 3f64.sqrt()).abs() < 1e-6);
    /// ```
    pub fn refine(&mut self, width: &Q) {
        if self.is_exact() {
            return;
        }
        let slo = sign_at(&self.factor, &self.lo);
        while &self.hi - &self.lo > *width {
            let mid = (&self.lo + &self.hi) / Q::from_integer(2.into());
            let s = sign_at(&self.factor, &mid);
            if s == Ordering::Equal {
                self.lo = mid.clone();
                self.hi = mid;
                return;
            }
            if s == slo {
                self.lo = mid;
            } else {
                self.hi = mid;
            }
        }
    }

    /// Whether the (open, or degenerate) interval overlaps another.
    fn overlaps(&self, o: &Self) -> bool {
        match (self.is_exact(), o.is_exact()) {
            (true, true) => self.lo == o.lo,
            (true, false) => o.lo < self.lo && self.lo < o.hi,
            (false, true) => self.lo < o.lo && o.lo < self.hi,
            (false, false) => self.lo < o.hi && o.lo < self.hi,
        }
    }

    /// The root to about `f64` precision (the interval is refined on a copy).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // The golden ratio, the positive root of z^2 - z - 1, to full precision.
    /// let p: Poly<Q> = "z^2 - z - 1".parse().unwrap();
    /// let phi = p.isolate_real_roots()[1].to_f64();
    /// assert!((phi - (1.0 + 5f64.sqrt()) / 2.0).abs() <= 2.0 * f64::EPSILON);
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> f64 {
        let mut r = self.clone();
        let scale = r.lo.abs().max(r.hi.abs());
        let tiny = Q::new(BigInt::one(), BigInt::one() << 1100);
        let w = (scale * Q::new(BigInt::one(), BigInt::one() << 60)).max(tiny);
        r.refine(&w);
        q_to_f64(&((&r.lo + &r.hi) / Q::from_integer(2.into())))
    }

    /// Whether the closed interval `[lo, hi]` contains `x`.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "(z - 1/2)(z + 5)".parse().unwrap();
    /// let r = p.isolate_real_roots();
    /// assert!(r[1].contains(&Q::new(1.into(), 2.into())));
    /// assert!(!r[1].contains(&Q::from_integer((-5).into())));
    /// ```
    #[must_use]
    pub fn contains(&self, x: &Q) -> bool {
        self.lo <= *x && *x <= self.hi
    }
}

impl fmt::Display for RealRootInterval {
    /// `(lo, hi)` with exact ends, `x` for an exact root, then ` (×m)` when multiple.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_exact() {
            write!(f, "{}", crate::coeff::q_to_string(&self.lo))?;
        } else {
            write!(
                f,
                "({}, {})",
                crate::coeff::q_to_string(&self.lo),
                crate::coeff::q_to_string(&self.hi)
            )?;
        }
        if self.multiplicity > 1 {
            write!(f, " (×{})", self.multiplicity)?;
        }
        Ok(())
    }
}

/// Exact counts of roots (with multiplicity) inside, on and outside the unit circle.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// // (z - 1/2)(z + 1)(z - 2)^2: one root inside, one on, two (one double) outside.
/// let p: Poly<Q> = "(z - 1/2)(z + 1)(z - 2)^2".parse().unwrap();
/// let c = p.count_roots_in_unit_disk();
/// assert_eq!((c.inside, c.on, c.outside), (1, 1, 2));
/// assert_eq!(c.to_string(), "1 inside, 1 on, 2 outside the unit circle");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct UnitCircleCount {
    /// Roots with `|z| < 1`.
    pub inside: usize,
    /// Roots with `|z| = 1`.
    pub on: usize,
    /// Roots with `|z| > 1`.
    pub outside: usize,
}

impl fmt::Display for UnitCircleCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} inside, {} on, {} outside the unit circle",
            self.inside, self.on, self.outside
        )
    }
}

// ---------------------------------------------------------------- integer helpers

/// The integer primitive polynomial `c · p` with `c > 0` (ascending).
pub(crate) fn primitive_int(p: &Poly<Q>) -> Vec<BigInt> {
    let mut l = BigInt::one();
    for a in p.coeffs() {
        l = l.lcm(a.denom());
    }
    let mut v: Vec<BigInt> =
        p.coeffs().iter().map(|a| (a * Q::from_integer(l.clone())).to_integer()).collect();
    let mut g = BigInt::zero();
    for a in &v {
        g = g.gcd(a);
    }
    if !g.is_zero() && !g.is_one() {
        for a in &mut v {
            *a = &*a / &g;
        }
    }
    v
}

/// The sign of `p(x)`, exactly, for an integer polynomial `c` (ascending)
/// and a rational `x`: the sign of the integer `d^n p(n/d)` (`d > 0`). The
/// zero polynomial has sign `Equal` everywhere.
///
/// ```
/// use std::cmp::Ordering;
/// use zplane_poly::{BigInt, Q};
/// use zplane_poly::realroots::sign_at;
/// // x^2 - 2 at 3/2: 9/4 - 2 > 0; at 7/5: 49/25 - 2 < 0.
/// let p = [BigInt::from(-2), BigInt::from(0), BigInt::from(1)];
/// assert_eq!(sign_at(&p, &Q::new(3.into(), 2.into())), Ordering::Greater);
/// assert_eq!(sign_at(&p, &Q::new(7.into(), 5.into())), Ordering::Less);
/// ```
#[must_use]
pub fn sign_at(c: &[BigInt], x: &Q) -> Ordering {
    sign_at_nd(c, x.numer(), x.denom())
}

/// The sign of `p(n/d)` for `d > 0`, from `d^deg p(n/d)` in integers (no
/// fraction formed), as [`sign_at`]: for bisections that keep a common
/// denominator.
///
/// ```
/// use std::cmp::Ordering;
/// use zplane_poly::BigInt;
/// use zplane_poly::realroots::sign_at_nd;
/// // x - 1/2 at 2/4 is zero.
/// let p = [BigInt::from(-1), BigInt::from(2)];
/// assert_eq!(sign_at_nd(&p, &BigInt::from(2), &BigInt::from(4)), Ordering::Equal);
/// ```
#[must_use]
pub fn sign_at_nd(c: &[BigInt], n: &BigInt, d: &BigInt) -> Ordering {
    let Some(last) = c.last() else { return Ordering::Equal };
    let mut acc = last.clone();
    let mut dpow = BigInt::one();
    for a in c.iter().rev().skip(1) {
        acc *= n;
        if d.is_one() {
            acc += a;
        } else {
            dpow *= d;
            acc += a * &dpow;
        }
    }
    acc.sign_ord()
}

trait SignOrd {
    fn sign_ord(&self) -> Ordering;
}
impl SignOrd for BigInt {
    fn sign_ord(&self) -> Ordering {
        if self.is_negative() {
            Ordering::Less
        } else if self.is_zero() {
            Ordering::Equal
        } else {
            Ordering::Greater
        }
    }
}

/// A (generalised) Sturm sequence `f0, f1, -rem(f0, f1), …` with every
/// member scaled by a positive constant to an integer primitive polynomial.
fn sturm_chain(f0: &Poly<Q>, f1: &Poly<Q>) -> Vec<Vec<BigInt>> {
    let mut out = vec![primitive_int(f0)];
    let (mut a, mut b) = (f0.clone(), f1.clone());
    while !b.is_zero() {
        out.push(primitive_int(&b));
        let r = a.div_rem(&b).map(|(_, r)| r).unwrap_or_default();
        a = b;
        // Scale by a positive constant only, to keep coefficient sizes down.
        b = -normalize_positive(&r);
    }
    out
}

fn normalize_positive(p: &Poly<Q>) -> Poly<Q> {
    Poly::from_ascending(primitive_int(p).into_iter().map(Q::from_integer).collect::<Vec<_>>())
}

fn variations(signs: impl Iterator<Item = Ordering>) -> usize {
    let mut last = Ordering::Equal;
    let mut v = 0;
    for s in signs {
        if s == Ordering::Equal {
            continue;
        }
        if last != Ordering::Equal && s != last {
            v += 1;
        }
        last = s;
    }
    v
}

/// Sign variations at `+∞` (`neg = false`) or `-∞`.
fn var_inf(chain: &[Vec<BigInt>], neg: bool) -> usize {
    variations(chain.iter().map(|c| {
        let lead = c.last().map_or(Ordering::Equal, SignOrd::sign_ord);
        if neg && c.len() % 2 == 0 { lead.reverse() } else { lead }
    }))
}

/// Isolating intervals of the real roots of a square-free polynomial
/// (Descartes' rule of signs with bisection, [`crate::descartes`]).
fn isolate_square_free(f: &Poly<Q>, multiplicity: usize) -> Vec<RealRootInterval> {
    let fi = primitive_int(f);
    if fi.len() <= 1 {
        return Vec::new();
    }
    crate::descartes::isolate(&fi)
        .into_iter()
        .map(|r| {
            let (lo, hi) = match r {
                IsoRoot::Exact(x) => (x.clone(), x),
                IsoRoot::Between(lo, hi) => (lo, hi),
            };
            RealRootInterval { lo, hi, multiplicity, factor: fi.clone() }
        })
        .collect()
}

impl Poly<Q> {
    /// Exact isolating intervals of the distinct real roots, ascending and
    /// pairwise disjoint, each with its multiplicity.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // Example 4.3.11: one real pole (2), and a complex pair.
    /// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let r = d.isolate_real_roots();
    /// assert_eq!(r.len(), 1);
    /// assert!(r[0].contains(&Q::from_integer(2.into())));
    /// ```
    #[must_use]
    pub fn isolate_real_roots(&self) -> Vec<RealRootInterval> {
        let p = self.in_z();
        if p.degree().unwrap_or(0) == 0 {
            return Vec::new();
        }
        let mut all = Vec::new();
        for (f, m) in p.square_free() {
            all.extend(isolate_square_free(&f, m));
        }
        // Refine until intervals of different factors are disjoint.
        loop {
            all.sort_by(|a, b| a.lo.cmp(&b.lo).then(a.hi.cmp(&b.hi)));
            let mut clash = None;
            for i in 0..all.len() {
                for j in i + 1..all.len() {
                    if all[j].lo >= all[i].hi && !all[i].is_exact() {
                        break;
                    }
                    if all[i].overlaps(&all[j]) {
                        clash = Some((i, j));
                        break;
                    }
                }
                if clash.is_some() {
                    break;
                }
            }
            let Some((i, j)) = clash else { break };
            for k in [i, j] {
                let w = all[k].width() / Q::from_integer(2.into());
                all[k].refine(&w);
            }
        }
        all
    }

    /// The number of distinct real roots (exact, by Descartes' rule of signs
    /// with bisection).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "(z - 1)^2 (z^2 + 1)(z + 3)".parse().unwrap();
    /// assert_eq!(p.count_distinct_real_roots(), 2);
    /// ```
    #[must_use]
    pub fn count_distinct_real_roots(&self) -> usize {
        let p = self.in_z();
        if p.degree().unwrap_or(0) == 0 {
            return 0;
        }
        crate::descartes::isolate(&primitive_int(&p.square_free_part())).len()
    }

    /// Exact numbers of roots, with multiplicity, inside, on and outside the
    /// unit circle. The zero polynomial and constants count nothing.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // Example 4.3.11: the pole 2 is outside; 0.2 ± 0.4j are inside.
    /// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let c = d.count_roots_in_unit_disk();
    /// assert_eq!((c.inside, c.on, c.outside), (2, 0, 1));
    /// ```
    ///
    /// # References
    /// The Cauchy index form of the Routh–Hurwitz theorem: Gantmacher, The
    /// Theory of Matrices, vol. 2, ch. XV.
    #[must_use]
    pub fn count_roots_in_unit_disk(&self) -> UnitCircleCount {
        let p = self.in_z();
        let mut out = UnitCircleCount::default();
        if p.degree().unwrap_or(0) == 0 {
            return out;
        }
        for (f, m) in p.square_free() {
            let c = unit_disk_square_free(&f);
            out.inside += m * c.inside;
            out.on += m * c.on;
            out.outside += m * c.outside;
        }
        out
    }
}

fn unit_disk_square_free(f: &Poly<Q>) -> UnitCircleCount {
    let mut out = UnitCircleCount::default();
    let mut f = f.clone();
    // z = ±1 are on the circle; remove them so that the map keeps the degree
    // (z = -1 is w = ∞) and F(0) ≠ 0 (z = 1 is w = 0).
    for r in [1i64, -1] {
        let lin = Poly::linear_root(Q::from_integer(BigInt::from(r)));
        if f.eval(&Q::from_integer(BigInt::from(r))).is_zero() {
            f = f.div_exact(&lin).unwrap_or_default();
            out.on += 1;
        }
    }
    let n = f.degree().unwrap_or(0);
    if n == 0 {
        return out;
    }
    let one = Q::one();
    let big_f = f.mobius(&Mobius::new(one.clone(), one.clone(), -one.clone(), one));
    // F(iy) = A(y) + i B(y).
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for (k, c) in big_f.coeffs().iter().enumerate() {
        let sign = if (k / 2) % 2 == 0 { c.clone() } else { -c.clone() };
        if k % 2 == 0 {
            a.resize(k + 1, Q::zero());
            a[k] = sign;
        } else {
            b.resize(k + 1, Q::zero());
            b[k] = sign;
        }
    }
    let (a, b) = (Poly::from_ascending(a), Poly::from_ascending(b));
    // Roots on the imaginary axis: common real roots of A and B (all simple).
    let g = if b.is_zero() { a.monic() } else { a.gcd(&b) };
    let on_axis = if g.degree().unwrap_or(0) > 0 { g.count_distinct_real_roots() } else { 0 };
    let n1 = n - on_axis;
    // Δ arg F(iy) / π = n_L - n_R: −I(B/A) for even degree, I(A/B) for odd.
    let d: i64 = if b.is_zero() {
        0
    } else if n % 2 == 0 {
        let ch = sturm_chain(&a, &b);
        -(var_inf(&ch, true) as i64 - var_inf(&ch, false) as i64)
    } else {
        let ch = sturm_chain(&b, &a);
        var_inf(&ch, true) as i64 - var_inf(&ch, false) as i64
    };
    let inside = (n1 as i64 + d) / 2;
    out.inside += inside.max(0) as usize;
    out.outside += (n1 as i64 - inside).max(0) as usize;
    out.on += on_axis;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn unit_disk_small_cases() {
        // Each case built from known roots.
        let cases = [
            ("z + 0.5", (1, 0, 0)),
            ("z - 2", (0, 0, 1)),
            ("(z - 0.5)(z - 1.5)", (1, 0, 1)),
            ("z^2 + 1", (0, 2, 0)),
            ("(z - 1)(z + 1)(z - 0.5)", (1, 2, 0)),
            ("(z - 2)(z - 0.5)", (1, 0, 1)),
            ("(z^2 + 1)(z - 3)^2 (z + 0.25)", (1, 2, 2)),
            ("2z^2 - 2z + 1", (2, 0, 0)),
        ];
        for (s, (i, o, u)) in cases {
            let c = q(s).count_roots_in_unit_disk();
            assert_eq!((c.inside, c.on, c.outside), (i, o, u), "{s}");
        }
    }

    #[test]
    fn isolation_of_rational_roots() {
        let r = q("(z - 0.5)(z + 0.25)(z - 3)^2").isolate_real_roots();
        assert_eq!(r.len(), 3);
        assert_eq!(r[2].multiplicity(), 2);
        for w in r.windows(2) {
            assert!(w[0].hi <= w[1].lo);
        }
    }
}
