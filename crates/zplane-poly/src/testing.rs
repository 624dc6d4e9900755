//! Law suites and proptest strategies shared by the crates above (feature
//! `testing`).
//!
//! Each `check_*` function states one algebraic law, is generic over the
//! coefficient kind, and returns `Err(description)` when the law fails on the
//! given values, so that any crate can run it from its own property tests
//! (`prop_assert!(check_ring_laws(&a, &b, &c, &eq).is_ok())`). Equality is a
//! parameter: `==` for exact kinds, a tolerance for floats ([`close_f64`],
//! [`close_poly_f64`]).
//!
//! ```
//! use zplane_poly::testing::{check_ring_laws, close_f64};
//! use zplane_poly::Q;
//! let q = |n: i64, d: i64| Q::new(n.into(), d.into());
//! assert!(check_ring_laws(&q(1, 2), &q(-3, 4), &q(5, 7), &|a: &Q, b: &Q| a == b).is_ok());
//! assert!(check_ring_laws(&0.1, &0.2, &0.3, &close_f64(1e-12)).is_ok());
//! ```

use std::ops::{Add, Mul, Neg};

use proptest::prelude::*;

use crate::coeff::{Coeff, FieldCoeff, Q};
use crate::poly::Poly;
use crate::subst::Mobius;

/// Big integers from machine integers (integer-polynomial coefficients in tests).
///
/// ```
/// use zplane_poly::testing::ints;
/// assert_eq!(ints(&[-2, 0, 1])[0], (-2).into());
/// ```
#[must_use]
pub fn ints(v: &[i64]) -> Vec<num_bigint::BigInt> {
    v.iter().map(|&x| num_bigint::BigInt::from(x)).collect()
}

/// The rational `n/d` (`d != 0`).
///
/// ```
/// use zplane_poly::testing::ratio;
/// assert_eq!(ratio(2, 4).to_string(), "1/2");
/// ```
#[must_use]
pub fn ratio(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

/// An equality judgement used by the law checks.
///
/// ```
/// use zplane_poly::testing::{Eq, close_f64};
/// let exact: Eq<'_, i32> = &|a, b| a == b;
/// assert!(exact(&3, &3) && !exact(&3, &4));
/// let near = close_f64(1e-9);
/// let loose: Eq<'_, f64> = &near;
/// assert!(loose(&1.0, &(1.0 + 1e-12)));
/// ```
pub type Eq<'a, T> = &'a dyn Fn(&T, &T) -> bool;

fn law<T: std::fmt::Debug>(ok: bool, name: &str, l: &T, r: &T) -> Result<(), String> {
    if ok { Ok(()) } else { Err(format!("{name}: left {l:?}, right {r:?}")) }
}

/// `|a - b| <= tol · max(1, |a|, |b|)` for `f64`.
///
/// ```
/// use zplane_poly::testing::close_f64;
/// let eq = close_f64(1e-12);
/// // Relative for large values, absolute (scale 1) for small ones.
/// assert!(eq(&1e6, &(1e6 + 1e-7)));
/// assert!(!eq(&1.0, &(1.0 + 1e-9)));
/// assert!(eq(&0.0, &1e-13));
/// ```
pub fn close_f64(tol: f64) -> impl Fn(&f64, &f64) -> bool {
    move |a, b| (a - b).abs() <= tol * 1f64.max(a.abs()).max(b.abs())
}

/// Coefficientwise [`close_f64`], relative to the larger coefficient size of the two.
///
/// ```
/// use zplane_poly::Poly;
/// use zplane_poly::testing::close_poly_f64;
/// let eq = close_poly_f64(1e-12);
/// let a = Poly::from_descending([1.0, -0.1 - 0.2]);
/// let b = Poly::from_descending([1.0, -0.3]);
/// assert!(eq(&a, &b));
/// assert!(!eq(&a, &Poly::from_descending([1.0, -0.3001])));
/// ```
pub fn close_poly_f64(tol: f64) -> impl Fn(&Poly<f64>, &Poly<f64>) -> bool {
    move |a, b| {
        let n = a.coeffs().len().max(b.coeffs().len());
        let scale = a.max_magnitude().max(b.max_magnitude()).max(1.0);
        (0..n).all(|k| (a.coeff(k) - b.coeff(k)).abs() <= tol * scale)
    }
}

/// The commutative ring laws of [`Coeff`] on three values:
/// `a + 0 = a, a·1 = a, a + (-a) = 0, a + b = b + a, a·b = b·a,
/// (a + b) + c = a + (b + c), (a·b)·c = a·(b·c), a·(b + c) = a·b + a·c`.
///
/// # Errors
/// A description of the first law that fails.
///
/// ```
/// use zplane_poly::testing::{check_ring_laws, ratio};
/// let (a, b, c) = (ratio(1, 2), ratio(-3, 4), ratio(5, 7));
/// assert!(check_ring_laws(&a, &b, &c, &|x, y| x == y).is_ok());
/// // A judgement that never agrees fails the first law, and says which.
/// let e = check_ring_laws(&a, &b, &c, &|_, _| false).unwrap_err();
/// assert!(e.starts_with("a + 0 = a"), "{e}");
/// ```
pub fn check_ring_laws<C: Coeff>(a: &C, b: &C, c: &C, eq: Eq<'_, C>) -> Result<(), String> {
    ring_laws(a, b, c, &C::zero(), &C::one(), eq)
}

fn ring_laws<T>(a: &T, b: &T, c: &T, z: &T, one: &T, eq: Eq<'_, T>) -> Result<(), String>
where
    T: Clone + std::fmt::Debug + Add<Output = T> + Mul<Output = T> + Neg<Output = T>,
{
    let (a, b, c, z, one) = (a.clone(), b.clone(), c.clone(), z.clone(), one.clone());
    let s = a.clone() + z.clone();
    law(eq(&s, &a), "a + 0 = a", &s, &a)?;
    let s = a.clone() * one;
    law(eq(&s, &a), "a * 1 = a", &s, &a)?;
    let s = a.clone() + (-a.clone());
    law(eq(&s, &z), "a + (-a) = 0", &s, &z)?;
    let (l, r) = (a.clone() + b.clone(), b.clone() + a.clone());
    law(eq(&l, &r), "a + b = b + a", &l, &r)?;
    let (l, r) = (a.clone() * b.clone(), b.clone() * a.clone());
    law(eq(&l, &r), "a * b = b * a", &l, &r)?;
    let (l, r) = ((a.clone() + b.clone()) + c.clone(), a.clone() + (b.clone() + c.clone()));
    law(eq(&l, &r), "(a + b) + c = a + (b + c)", &l, &r)?;
    let (l, r) = ((a.clone() * b.clone()) * c.clone(), a.clone() * (b.clone() * c.clone()));
    law(eq(&l, &r), "(a b) c = a (b c)", &l, &r)?;
    let (l, r) = (a.clone() * (b.clone() + c.clone()), a.clone() * b + a * c);
    law(eq(&l, &r), "a (b + c) = a b + a c", &l, &r)
}

/// The field law `a · a⁻¹ = 1` and `a / b = a · b⁻¹` for non-zero `b`
/// (skipped where the value is zero).
///
/// # Errors
/// A description of the first law that fails.
///
/// ```
/// use zplane_poly::testing::{check_field_laws, close_f64, ratio};
/// assert!(check_field_laws(&ratio(2, 3), &ratio(-7, 5), &|x, y| x == y).is_ok());
/// // Zero is skipped rather than inverted.
/// assert!(check_field_laws(&0.0, &0.0, &|x: &f64, y: &f64| x == y).is_ok());
/// assert!(check_field_laws(&3.0, &7.0, &close_f64(1e-15)).is_ok());
/// ```
pub fn check_field_laws<C: FieldCoeff>(a: &C, b: &C, eq: Eq<'_, C>) -> Result<(), String> {
    if !a.is_zero() {
        let l = a.clone() * a.inv();
        law(eq(&l, &C::one()), "a * a^-1 = 1", &l, &C::one())?;
    }
    if !b.is_zero() {
        let (l, r) = (a.clone() / b.clone(), a.clone() * b.inv());
        law(eq(&l, &r), "a / b = a * b^-1", &l, &r)?;
    }
    Ok(())
}

/// The ring laws for polynomials `p, q, r` over `C` (the same laws as
/// [`check_ring_laws`], with `Poly` operations), and `deg(p q) = deg p + deg q`
/// for exact kinds.
///
/// # Errors
/// A description of the first law that fails.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_poly::testing::check_poly_ring_laws;
/// let p: Poly<Q> = "z^2 - 1/3".parse().unwrap();
/// let q: Poly<Q> = "2z + 5".parse().unwrap();
/// let r: Poly<Q> = "z^3".parse().unwrap();
/// assert!(check_poly_ring_laws(&p, &q, &r, &|a, b| a == b).is_ok());
/// assert!(check_poly_ring_laws(&p, &q, &r, &|a, b| a.degree() == b.degree() && a != b).is_err());
/// ```
pub fn check_poly_ring_laws<C: Coeff>(
    p: &Poly<C>,
    q: &Poly<C>,
    r: &Poly<C>,
    eq: Eq<'_, Poly<C>>,
) -> Result<(), String> {
    ring_laws(p, q, r, &Poly::zero(), &Poly::one(), eq)?;
    if C::EXACT && !p.is_zero() && !q.is_zero() {
        let d = (p * q).degree();
        let want = Some(p.degree().unwrap_or(0) + q.degree().unwrap_or(0));
        law(d == want, "deg(p q) = deg p + deg q", &d, &want)?;
    }
    Ok(())
}

/// Division with remainder: `a = q b + r` and `deg r < deg b` (for `b ≠ 0`).
///
/// # Errors
/// A description of the first law that fails.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_poly::testing::check_div_rem;
/// let a: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let b: Poly<Q> = "z - 1/3".parse().unwrap();
/// assert!(check_div_rem(&a, &b, &|x, y| x == y).is_ok());
/// // Division by zero must be an error, and is.
/// assert!(check_div_rem(&a, &Poly::zero(), &|x, y| x == y).is_ok());
/// ```
pub fn check_div_rem<C: FieldCoeff>(
    a: &Poly<C>,
    b: &Poly<C>,
    eq: Eq<'_, Poly<C>>,
) -> Result<(), String> {
    if b.is_zero() {
        return law(a.div_rem(b).is_err(), "division by zero is an error", &a, &b);
    }
    let (q, r) = a.div_rem(b).map_err(|e| e.to_string())?;
    let back = &(&q * b) + &r;
    law(eq(&back, a), "a = q b + r", &back, a)?;
    law(r.degree_i() < b.degree_i(), "deg r < deg b", &r, b)
}

/// Exact gcd: `g = gcd(a, b)` divides both, is monic (or zero when both are
/// zero), and `gcd(a·h, b·h)` is divisible by `h` for `h = a + b`.
///
/// # Errors
/// A description of the first law that fails.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_poly::testing::check_gcd;
/// let a: Poly<Q> = "(z - 1)^2 (z + 2)".parse().unwrap();
/// let b: Poly<Q> = "(z - 1)(z - 3)".parse().unwrap();
/// assert!(check_gcd(&a, &b).is_ok());
/// assert!(check_gcd(&Poly::<Q>::zero(), &Poly::zero()).is_ok());
/// ```
pub fn check_gcd<C: FieldCoeff>(a: &Poly<C>, b: &Poly<C>) -> Result<(), String> {
    let g = a.gcd(b);
    if a.is_zero() && b.is_zero() {
        return law(g.is_zero(), "gcd(0, 0) = 0", &g, &Poly::zero());
    }
    law(g.leading_coeff().is_one(), "gcd is monic", &g, &Poly::one())?;
    for (x, name) in [(a, "gcd divides a"), (b, "gcd divides b")] {
        let r = x.div_rem(&g).map_err(|e| e.to_string())?.1;
        law(r.is_zero(), name, &g, x)?;
    }
    let h = a + b;
    if !h.is_zero() {
        let gh = (a * &h).gcd(&(b * &h));
        let r = gh.div_rem(&h).map_err(|e| e.to_string())?.1;
        law(r.is_zero(), "h divides gcd(a h, b h)", &gh, &h)?;
    }
    Ok(())
}

/// Square-free decomposition (exact kinds): `p = lc · ∏ f_i^i`, every `f_i`
/// monic with `gcd(f_i, f_i') = 1`, and the `f_i` pairwise coprime.
///
/// # Errors
/// A description of the first law that fails.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_poly::testing::check_square_free;
/// let p: Poly<Q> = "3(z - 1)^3 (z + 1/2)^2 (z^2 + 1)".parse().unwrap();
/// assert!(check_square_free(&p).is_ok());
/// ```
pub fn check_square_free<C: FieldCoeff>(p: &Poly<C>) -> Result<(), String> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(());
    }
    let sf = p.square_free();
    let mut prod = Poly::constant(p.leading_coeff());
    for (f, i) in &sf {
        law(f.leading_coeff().is_one(), "factor is monic", f, &Poly::one())?;
        let g = f.gcd(&f.derivative());
        law(g == Poly::one(), "factor is square-free", f, &g)?;
        prod *= f.pow(*i as u32);
    }
    for (x, (f, _)) in sf.iter().enumerate() {
        for (g, _) in &sf[x + 1..] {
            let c = f.gcd(g);
            law(c == Poly::one(), "factors are coprime", f, g)?;
        }
    }
    law(prod == *p, "p = lc * prod f_i^i", &prod, p)
}

/// Möbius substitution composes and inverts: with `n = deg p`,
/// `p.mobius(m1).mobius_deg(m2, n) = p.mobius_deg(m1 ∘ m2, n)`, and
/// `p.mobius_deg(m, n).mobius_deg(m⁻¹, n) = det(m)^n · p` (`m⁻¹` as returned
/// by [`Mobius::inverse`], the adjugate).
///
/// # Errors
/// A description of the first law that fails.
///
/// ```
/// use zplane_poly::{Mobius, Poly, Q};
/// use zplane_poly::testing::{check_mobius, ratio};
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let w = Mobius::new(ratio(1, 1), ratio(1, 1), ratio(-1, 1), ratio(1, 1));
/// let t = Mobius::new(ratio(2, 1), ratio(0, 1), ratio(1, 3), ratio(1, 1));
/// assert!(check_mobius(&p, &w, &t, &|a, b| a == b).is_ok());
/// // Equality that ignores the constant det^n would still pass; one that
/// // demands a different degree fails.
/// assert!(check_mobius(&p, &w, &t, &|a, b| a.degree() != b.degree()).is_err());
/// ```
pub fn check_mobius<C: FieldCoeff>(
    p: &Poly<C>,
    m1: &Mobius<C>,
    m2: &Mobius<C>,
    eq: Eq<'_, Poly<C>>,
) -> Result<(), String> {
    let n = p.degree().unwrap_or(0);
    let map = |q: &Poly<C>, m: &Mobius<C>| q.mobius_deg(m, n).map_err(|e| e.to_string());
    let l = map(&map(p, m1)?, m2)?;
    let r = map(p, &m1.compose(m2))?;
    law(eq(&l, &r), "p.m1.m2 = p.(m1 o m2)", &l, &r)?;
    let back = map(&map(p, m1)?, &m1.inverse())?;
    let mut det_n = C::one();
    for _ in 0..n {
        det_n = det_n * m1.det();
    }
    let want = p.scale(&det_n);
    law(eq(&back, &want), "p.m.m^-1 = det^n p", &back, &want)
}

/// Parse round trip for exact polynomials: `Display` then `parse` gives the
/// same value (a constant prints without its variable and parses back in `z`).
///
/// # Errors
/// The printed text and the parse error, or the two different values.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_poly::testing::check_parse_round_trip;
/// let p: Poly<Q> = "z^2 - 171/395z + 0.368".parse().unwrap();
/// assert!(check_parse_round_trip(&p).is_ok());
/// assert!(check_parse_round_trip(&Poly::zero()).is_ok());
/// ```
pub fn check_parse_round_trip(p: &Poly<Q>) -> Result<(), String> {
    let s = p.to_string();
    let back: Poly<Q> = s.parse().map_err(|e| format!("{s:?}: {e}"))?;
    law(back == *p, "parse(display(p)) = p", &back, p)
}

// ---------------------------------------------------------------- strategies

/// Small exact rationals `n/d` with `|n| <= 50`, `1 <= d <= 12`.
///
/// ```
/// use proptest::strategy::{Strategy, ValueTree};
/// use proptest::test_runner::TestRunner;
/// use zplane_poly::testing::arb_q;
/// let mut runner = TestRunner::deterministic();
/// for _ in 0..100 {
///     let x = arb_q().new_tree(&mut runner).unwrap().current();
///     // Reduced, the denominator still divides one of 1..=12 and |n| <= 50.
///     assert!(x.denom() <= &12.into() && x.numer().magnitude() <= &50u32.into());
/// }
/// ```
pub fn arb_q() -> impl Strategy<Value = Q> {
    (-50i64..=50, 1i64..=12).prop_map(|(n, d)| Q::new(n.into(), d.into()))
}

/// Exact rationals of very different sizes (numerators and denominators up to
/// about `10^12`, including finite decimals), for printer and parser tests.
///
/// ```
/// use proptest::strategy::{Strategy, ValueTree};
/// use proptest::test_runner::TestRunner;
/// use zplane_poly::testing::arb_q_wide;
/// let mut runner = TestRunner::deterministic();
/// let big = zplane_poly::BigInt::from(1_000_000_000_000i64);
/// for _ in 0..100 {
///     let x = arb_q_wide().new_tree(&mut runner).unwrap().current();
///     assert!(x.denom() <= &big && x.numer().magnitude() <= big.magnitude());
/// }
/// ```
pub fn arb_q_wide() -> impl Strategy<Value = Q> {
    prop_oneof![
        arb_q(),
        (-1_000_000_000_000i64..=1_000_000_000_000, 1i64..=1_000_000_000_000)
            .prop_map(|(n, d)| Q::new(n.into(), d.into())),
        (-100_000i64..=100_000, 0u32..=6).prop_map(|(n, e)| Q::new(n.into(), 10i64.pow(e).into())),
    ]
}

/// Exact polynomials of degree below `max_len` (sometimes zero, often sparse).
///
/// ```
/// use proptest::strategy::{Strategy, ValueTree};
/// use proptest::test_runner::TestRunner;
/// use zplane_poly::testing::arb_poly_q;
/// let mut runner = TestRunner::deterministic();
/// for _ in 0..100 {
///     let p = arb_poly_q(5).new_tree(&mut runner).unwrap().current();
///     assert!(p.degree().is_none_or(|d| d < 5));
/// }
/// ```
pub fn arb_poly_q(max_len: usize) -> impl Strategy<Value = Poly<Q>> {
    prop::collection::vec(
        prop_oneof![3 => arb_q(), 1 => Just(Q::from_integer(0.into()))],
        0..max_len,
    )
    .prop_map(Poly::from_ascending)
}

/// Float polynomials with coefficients in `[-10, 10]` and degree below `max_len`.
///
/// ```
/// use proptest::strategy::{Strategy, ValueTree};
/// use proptest::test_runner::TestRunner;
/// use zplane_poly::testing::arb_poly_f64;
/// let mut runner = TestRunner::deterministic();
/// for _ in 0..100 {
///     let p = arb_poly_f64(4).new_tree(&mut runner).unwrap().current();
///     assert!(p.degree().is_none_or(|d| d < 4) && p.max_magnitude() <= 10.0);
/// }
/// ```
pub fn arb_poly_f64(max_len: usize) -> impl Strategy<Value = Poly<f64>> {
    prop::collection::vec(-10.0f64..10.0, 0..max_len).prop_map(Poly::from_ascending)
}

/// Möbius maps with small rational entries and non-zero determinant.
///
/// ```
/// use proptest::strategy::{Strategy, ValueTree};
/// use proptest::test_runner::TestRunner;
/// use zplane_poly::testing::arb_mobius_q;
/// let mut runner = TestRunner::deterministic();
/// for _ in 0..100 {
///     let m = arb_mobius_q().new_tree(&mut runner).unwrap().current();
///     assert!(m.det() != zplane_poly::Q::from_integer(0.into()));
/// }
/// ```
pub fn arb_mobius_q() -> impl Strategy<Value = Mobius<Q>> {
    (arb_q(), arb_q(), arb_q(), arb_q())
        .prop_filter("invertible", |(a, b, c, d)| a * d != b * c)
        .prop_map(|(a, b, c, d)| Mobius::new(a, b, c, d))
}
