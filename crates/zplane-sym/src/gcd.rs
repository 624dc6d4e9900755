//! Multivariate gcd over Q: Brown's dense modular algorithm, with the
//! recursive primitive remainder sequence as the reference and fallback.
//!
//! [`gcd`] takes, in order:
//! * the trivial cases (zero, constants) and monomial factors (`K`, `T^2`);
//! * polynomials in one common symbol: the modular univariate gcd of the
//!   `dense` module;
//! * everything else: Brown's dense modular algorithm (the `brown` module;
//!   W. S. Brown, J. ACM 18, 1971; Geddes, Czapor and Labahn, *Algorithms for
//!   Computer Algebra*, 1992, §7.4): images modulo word-size primes, computed
//!   by evaluation and interpolation in every variable but one, combined by
//!   Chinese remaindering and certified by exact division — which also yields
//!   the cofactors that cancellation needs. Its work is in word arithmetic on
//!   images of fixed size, where the remainder sequence works on polynomials
//!   whose coefficients grow with every step.
//!
//! Both modular algorithms run first in machine words (`i64` inputs,
//! `i128` results, `u128` Chinese remaindering, bounds checked) and switch to
//! `BigInt` only when a value does not fit; the result is the same either
//! way (see the crate's *Algorithms* section).
//!
//! [`gcd_prs`] is the primitive PRS (Geddes, Czapor and Labahn, §7.3): view
//! both polynomials in a main symbol `x` with coefficients in Q[other
//! symbols]; split each into its content (the gcd of its coefficients,
//! computed recursively) and primitive part; run the pseudo-remainder sequence
//! on the primitive parts, taking the primitive part of every remainder; the
//! gcd is gcd(contents) · pp(last non-zero remainder). [`gcd`] falls back to
//! it when the exponents are too large for the packed representation of the
//! modular algorithm (with `n` symbols, an exponent of `2^(64/n)` or more:
//! 256 with 8 symbols; more than 64 symbols) or, in theory, when its primes
//! run out.
//!
//! Results are normalised: integer coefficients, content 1, positive leading
//! coefficient (the gcd over a field is defined up to a unit).

use num_bigint::BigInt;
use num_traits::{One, Zero};
use zplane_poly::{Poly, Q};

use crate::dense;
use crate::error::SymError;
use crate::mpoly::{MPoly, Monomial};

/// The greatest common divisor, normalised (integer coefficients, content 1,
/// positive leading coefficient); `gcd(0, 0) = 0`, and `gcd(a, 0)` is `a`
/// normalised.
///
/// # Examples
/// ```
/// use zplane_sym::{gcd::gcd, MPoly};
/// let (k, t) = (MPoly::symbol("K"), MPoly::symbol("T"));
/// let a = &(&k + &t) * &(&k - &t);
/// let b = &(&k + &t) * &k;
/// assert_eq!(gcd(&a, &b).to_string(), "K + T");
/// ```
#[must_use]
pub fn gcd(a: &MPoly, b: &MPoly) -> MPoly {
    gcd_impl(a, b, Method::Modular)
}

/// The greatest common divisor by the recursive primitive PRS alone,
/// normalised as [`gcd`] (which gives the same result faster, and uses this as
/// its fallback); kept as the reference algorithm.
///
/// # Examples
/// ```
/// use zplane_sym::{gcd::{gcd, gcd_prs}, MPoly};
/// let (k, t) = (MPoly::symbol("K"), MPoly::symbol("T"));
/// let a = &(&k * &t - &MPoly::one()) * &(&k + &t);
/// let b = &(&k * &t - &MPoly::one()) * &(&k - &t);
/// assert_eq!(gcd_prs(&a, &b).to_string(), "K T - 1");
/// assert_eq!(gcd_prs(&a, &b), gcd(&a, &b));
/// ```
#[must_use]
pub fn gcd_prs(a: &MPoly, b: &MPoly) -> MPoly {
    gcd_impl(a, b, Method::Prs)
}

/// A gcd with its cofactors in integer form: `a = ca · qa · g` and
/// `b = cb · qb · g`, with `g` normalised as [`gcd`] and `qa`, `qb` integer
/// polynomials of content 1 (either sign).
pub(crate) struct Cofactors {
    pub(crate) g: MPoly,
    pub(crate) ca: Q,
    pub(crate) qa: MPoly,
    pub(crate) cb: Q,
    pub(crate) qb: MPoly,
}

/// The gcd of two non-zero polynomials with the cofactors (see
/// [`Cofactors`]); the modular algorithms compute them on the way.
pub(crate) fn cofactors(a: &MPoly, b: &MPoly) -> Cofactors {
    if !a.is_constant() && !b.is_constant() {
        if let Some(s) = dense::common_symbol(a, b) {
            return dense::cofactors_univariate(a, b, s);
        }
        if let Some(c) = crate::brown::gcd_cofactors(a, b) {
            return c;
        }
    }
    let g = gcd(a, b);
    let (qa, qb) = if g.is_one() {
        (a.clone(), b.clone())
    } else {
        (a.div_exact(&g).unwrap_or_default(), b.div_exact(&g).unwrap_or_default())
    };
    let (ca, qa) = qa.integer_primitive();
    let (cb, qb) = qb.integer_primitive();
    Cofactors { g, ca, qa, cb, qb }
}

/// The gcd `g` of `a` and `b` (normalised as [`gcd`]) with the cofactors
/// `a / g` and `b / g`.
pub(crate) fn gcd_cofactors(a: &MPoly, b: &MPoly) -> (MPoly, MPoly, MPoly) {
    if a.is_zero() || b.is_zero() || a.is_constant() || b.is_constant() {
        let g = gcd(a, b);
        if g.is_one() {
            return (g, a.clone(), b.clone());
        }
        let qa = a.div_exact(&g).unwrap_or_default();
        let qb = b.div_exact(&g).unwrap_or_default();
        return (g, qa, qb);
    }
    let c = cofactors(a, b);
    let scaled = |q: MPoly, k: &Q| if k.is_one() { q } else { q.scale(k) };
    (c.g, scaled(c.qa, &c.ca), scaled(c.qb, &c.cb))
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Method {
    Modular,
    Prs,
}

fn gcd_impl(a: &MPoly, b: &MPoly, method: Method) -> MPoly {
    if a.is_zero() {
        return b.integer_primitive().1;
    }
    if b.is_zero() {
        return a.integer_primitive().1;
    }
    if a.is_constant() || b.is_constant() {
        return MPoly::one();
    }
    if let Some(s) = dense::common_symbol(a, b) {
        return dense::gcd_univariate(a, b, s);
    }
    if method == Method::Modular {
        if let Some(c) = crate::brown::gcd_cofactors(a, b) {
            return c.g;
        }
    }
    // Monomial factors (K, T^2, ...) are common and cheap to split off.
    let (ma, mb) = (monomial_content(a), monomial_content(b));
    if !ma.is_one() || !mb.is_one() {
        let m = monomial_gcd(&ma, &mb);
        let a1 = a.div_exact(&MPoly::term(Q::one(), ma)).unwrap_or_default();
        let b1 = b.div_exact(&MPoly::term(Q::one(), mb)).unwrap_or_default();
        return gcd_impl(&a1, &b1, method).mul_term(&m, &Q::one());
    }
    let (sa, sb) = (a.symbols(), b.symbols());
    // The main variable: of the symbols in both, the one of least degree
    // (the shortest remainder sequence). With none in common, a common
    // divisor is free of every symbol: a constant.
    let Some(&x) = sa
        .iter()
        .filter(|s| sb.contains(s))
        .min_by_key(|&&s| a.degree_in(s).unwrap_or(0).min(b.degree_in(s).unwrap_or(0)))
    else {
        return MPoly::one();
    };
    // A symbol of one that the other lacks: a common divisor is free of it,
    // so it divides every coefficient in that symbol.
    if let Some(&y) = sa.iter().find(|s| !sb.contains(s)) {
        return gcd_impl(&content_with(a, y, method), b, method);
    }
    if let Some(&y) = sb.iter().find(|s| !sa.contains(s)) {
        return gcd_impl(a, &content_with(b, y, method), method);
    }
    let (ca, cb) = (content_with(a, x, method), content_with(b, x, method));
    let pa = a.div_exact(&ca).unwrap_or_default();
    let pb = b.div_exact(&cb).unwrap_or_default();
    let c = gcd_impl(&ca, &cb, method);
    if coprime_in_image(&pa, &pb, x) {
        return c;
    }
    let g = prs(&pa, &pb, x, method);
    (&c * &g).integer_primitive().1
}

/// A fast sufficient test that `gcd(a, b)` has degree 0 in `x`: substitute
/// integers for the other symbols at which neither leading coefficient in `x`
/// vanishes; the degree of the gcd of the images bounds the degree of the
/// true gcd from above (the image of a common factor is a common factor of the
/// images). Most gcds met in rational-function arithmetic are trivial, and
/// this settles them without a remainder sequence.
fn coprime_in_image(a: &MPoly, b: &MPoly, x: crate::Symbol) -> bool {
    const POINTS: [i64; 6] = [7, -11, 19, 29, -37, 43];
    let (la, lb) = (a.lc_in(x), b.lc_in(x));
    for shift in 0..3 {
        let val = |s: crate::Symbol| -> Result<Q, SymError> {
            // A small integer chosen from the name, so the test is deterministic.
            let k = s.name().bytes().fold(shift, |h, c| (h * 31 + usize::from(c)) % POINTS.len());
            Ok(Q::from_integer(BigInt::from(POINTS[k] + shift as i64)))
        };
        let (Ok(va), Ok(vb)) = (
            la.eval_with(&mut |s| val(s), &|q| q.clone()),
            lb.eval_with(&mut |s| val(s), &|q| q.clone()),
        ) else {
            return false;
        };
        if va.is_zero() || vb.is_zero() {
            continue;
        }
        let img = |p: &MPoly| -> Option<MPoly> {
            let cs: Result<Vec<Q>, SymError> = p
                .coeffs_in(x)
                .iter()
                .map(|c| c.eval_with(&mut |s| val(s), &|q| q.clone()))
                .collect();
            Some(MPoly::from_univariate(x, &Poly::from_ascending(cs.ok()?)))
        };
        let (Some(ia), Some(ib)) = (img(a), img(b)) else {
            return false;
        };
        return dense::gcd_univariate(&ia, &ib, x).is_constant();
    }
    false
}

/// The largest monomial dividing every term of `p`.
fn monomial_content(p: &MPoly) -> Monomial {
    let mut it = p.terms().iter();
    let Some((first, _)) = it.next() else {
        return Monomial::one();
    };
    let mut m = first.clone();
    for (n, _) in it {
        m = monomial_gcd(&m, n);
        if m.is_one() {
            break;
        }
    }
    m
}

/// The gcd of two monomials: each symbol to its smaller exponent.
fn monomial_gcd(a: &Monomial, b: &Monomial) -> Monomial {
    let mut out = Monomial::one();
    for &(s, e) in a.factors() {
        let f = b.exponent(s).min(e);
        if f > 0 {
            out = out.mul(&Monomial::power(s, f));
        }
    }
    out
}

/// The content of `p` as a polynomial in `x`: the gcd of its coefficients.
pub(crate) fn content_in(p: &MPoly, x: crate::Symbol) -> MPoly {
    content_with(p, x, Method::Modular)
}

fn content_with(p: &MPoly, x: crate::Symbol, method: Method) -> MPoly {
    let cs = p.coeffs_in(x);
    let mut g = MPoly::zero();
    for c in cs.iter().filter(|c| !c.is_zero()) {
        g = gcd_impl(&g, c, method);
        if g.is_constant() {
            return MPoly::one();
        }
    }
    g
}

fn primitive_in(p: &MPoly, x: crate::Symbol, method: Method) -> MPoly {
    let c = content_with(p, x, method);
    p.div_exact(&c).unwrap_or_default()
}

/// The primitive PRS gcd of two polynomials primitive in `x`.
fn prs(a: &MPoly, b: &MPoly, x: crate::Symbol, method: Method) -> MPoly {
    let (mut f, mut g) = (a.clone(), b.clone());
    if f.degree_in(x) < g.degree_in(x) {
        std::mem::swap(&mut f, &mut g);
    }
    loop {
        if g.degree_in(x) == Some(0) {
            return MPoly::one();
        }
        let r = prem(&f, &g, x);
        if r.is_zero() {
            return primitive_in(&g, x, method).integer_primitive().1;
        }
        f = g;
        g = primitive_in(&r, x, method);
    }
}

/// A pseudo-remainder of `f` by `g` in `x`: `l^k f - q g` with `l = lc_x(g)`,
/// of degree in `x` below that of `g`.
pub(crate) fn prem(f: &MPoly, g: &MPoly, x: crate::Symbol) -> MPoly {
    let dg = g.degree_in(x).unwrap_or(0);
    let l = g.lc_in(x);
    let mut r = f.clone();
    while let Some(dr) = r.degree_in(x) {
        if r.is_zero() || dr < dg {
            break;
        }
        let lr = r.lc_in(x);
        let shift = MPoly::var(x).pow(dr - dg);
        r = &(&l * &r) - &(&(&lr * &shift) * g);
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testutil::{c, s};

    #[test]
    fn bivariate_common_factor() {
        // gcd((K + T)(K - 2), (K + T)(T + 3)) = K + T
        let (k, t) = (s("K"), s("T"));
        let common = &k + &t;
        let a = &common * &(&k - &c(2));
        let b = &common * &(&t + &c(3));
        assert_eq!(gcd(&a, &b), common);
    }

    #[test]
    fn trivariate_with_contents() {
        // gcd(a^2 T (K - 1), 2 a T^2 (K - 1)(K + 1)) = a T (K - 1)
        let (k, t, a) = (s("K"), s("T"), s("a"));
        let km1 = &k - &c(1);
        let x = &(&(&a * &a) * &t) * &km1;
        let y = &(&(&(&a * &t) * &t) * &km1) * &(&k + &c(1));
        let y = y.scale(&crate::mpoly::q_int(2));
        assert_eq!(gcd(&x, &y), &(&a * &t) * &km1);
    }

    #[test]
    fn coprime_and_zero_cases() {
        let (k, t) = (s("K"), s("T"));
        assert!(gcd(&(&k + &t), &(&k - &t)).is_one());
        assert_eq!(gcd(&MPoly::zero(), &(&k * &c(-3))), k);
        assert!(gcd(&MPoly::zero(), &MPoly::zero()).is_zero());
    }
}
