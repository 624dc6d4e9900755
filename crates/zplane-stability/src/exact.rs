//! Exact Jury and Raible tables computed once, in integers.
//!
//! Both arrays are the Schur–Cohn recursion. On exact input the rows are
//! computed from the primitive integer multiple `s_0 = c · P`, `c > 0`, by the
//! division-free step made primitive:
//!
//! * Raible: `s_{j+1} = sgn(s_j[0]) (s_j[0] s_j[i] - s_j[k] s_j[k-i]) / g_j`
//!   (`k` the last index, `g_j > 0` the content), which is the textbook row
//!   `a^{(n-j-1)}` times `λ_{j+1} = λ_j |s_j[0]| / g_j`, `λ_0 = c`: since
//!   `a^{(k-1)} = T(a^{(k)}) / a_0^{(k)}` and `T(λ x) = λ^2 T(x)`;
//! * Jury: `L_{j+1} = (L_j[0] L_j[k] - L_j[m] L_j[m-k]) / g_j`, a positive
//!   multiple of the textbook's level `j + 1` (the determinants are
//!   homogeneous of degree two).
//!
//! Only integer products and one content per row are computed; a rational
//! is formed, and reduced once by Lehmer's gcd ([`crate::gcd`]), only for an
//! entry that is displayed: the textbook's own entries (for degrees up to
//! [`crate::TEXTBOOK_MAX_DEGREE`] while they stay short) are `s_j / λ_j` and
//! `L_j`'s unscaled twins `T^j(s_0) / c^{2^j} = L_j / λ_j` (with
//! `λ_{j+1} = λ_j^2 / g_{j+1}`), reduced from the last row up so that a table
//! too long to show is given up after one or two reductions; Raible's
//! multipliers are reduced when first asked for. The signs the criteria read
//! come from the integer rows, so the verdict of a regular table is read
//! from the table itself; a singular one (a zero first element) goes to the
//! shared exact path ([`crate::verdict::exact_verdict`]).

use num_bigint::{BigInt, Sign};
use num_traits::{One, Signed, Zero};
use zplane_poly::Q;

use crate::coeff::{LARGE_ENTRY_BITS, WorkCoeff};
use crate::gcd::{divide_out_content, gcd, primitive_row, reduced};

/// Rows of rationals as the working kind, when it runs the exact-rational
/// algorithms ([`zplane_poly::Coeff::from_rational`]: for [`Q`] the rows themselves).
pub(crate) fn rows_from_q<W: zplane_poly::Coeff>(rows: Vec<Vec<Q>>) -> Option<Vec<Vec<W>>> {
    rows.into_iter().map(|r| r.into_iter().map(W::from_rational).collect()).collect()
}

/// `x / y` (`y != 0`), with one reduction by Lehmer's gcd.
pub(crate) fn ratio(x: &Q, y: &Q) -> Q {
    reduced(x.numer() * y.denom(), x.denom() * y.numer())
}

/// `x^2 - y^2`, with one reduction.
pub(crate) fn sq_diff(x: &Q, y: &Q) -> Q {
    if x.denom().is_one() && y.denom().is_one() {
        let (a, b) = (x.numer(), y.numer());
        return Q::from_integer(a * a - b * b);
    }
    // (xn yd)^2 - (yn xd)^2 over (xd yd)^2
    let (u, v) = (x.numer() * y.denom(), y.numer() * x.denom());
    let d = x.denom() * y.denom();
    reduced(&u * &u - &v * &v, &d * &d)
}

/// `Σ ± x_k` (`negate(k)` says which are subtracted), with one reduction.
pub(crate) fn signed_sum(xs: &[Q], negate: impl Fn(usize) -> bool) -> Q {
    let (ints, c) = primitive_row(xs);
    let mut s = BigInt::zero();
    for (k, x) in ints.iter().enumerate() {
        if negate(k) {
            s -= x;
        } else {
            s += x;
        }
    }
    // Σ ±x = (Σ ±c x) / c
    reduced(s * c.denom(), c.numer().clone())
}

fn q_int(x: &BigInt) -> Q {
    Q::from_integer(x.clone())
}

/// Raible's array computed exactly; see the module docs.
#[derive(Debug, Clone)]
pub(crate) struct RaibleExact {
    /// The rows: the textbook's, or (when `scaled`) the input then the primitive rows.
    pub(crate) rows: Vec<Vec<Q>>,
    /// Whether the rows are scaled.
    pub(crate) scaled: bool,
    /// Roots outside, when no first element vanishes (the counting theorem).
    pub(crate) outside: Option<usize>,
}

/// Raible's array of `desc` (descending, `desc[0] > 0`); the textbook's own
/// rows when `textbook` and they stay short ([`WorkCoeff::is_large`]).
pub(crate) fn raible_exact(desc: &[Q], textbook: bool) -> RaibleExact {
    let (s0, c) = primitive_row(desc);
    let mut rows: Vec<Vec<BigInt>> = vec![s0];
    let mut lambdas: Vec<Q> = vec![c];
    loop {
        let row = &rows[rows.len() - 1];
        let k = row.len() - 1;
        if k == 0 || row[0].is_zero() {
            break;
        }
        let (r0, rk) = (&row[0], &row[k]);
        let neg = r0.sign() == Sign::Minus;
        let mut next: Vec<BigInt> = (0..k)
            .map(|i| {
                let x = r0 * &row[i] - rk * &row[k - i];
                if neg { -x } else { x }
            })
            .collect();
        let g = divide_out_content(&mut next);
        if textbook {
            let l = &lambdas[lambdas.len() - 1];
            let g = if g.is_zero() { BigInt::one() } else { g };
            lambdas.push(reduced(l.numer() * r0.abs(), l.denom() * g));
        }
        rows.push(next);
    }
    let n = desc.len() - 1;
    let regular = rows.len() == n + 1 && !rows[n][0].is_zero();
    let outside = regular.then(|| rows.iter().skip(1).filter(|r| r[0].is_negative()).count());
    if textbook {
        if let Some(shown) = textbook_rows(&rows[1..], &lambdas[1..]) {
            let mut out = vec![desc.to_vec()];
            out.extend(shown);
            return RaibleExact { rows: out, scaled: false, outside };
        }
    }
    let mut out = vec![desc.to_vec()];
    out.extend(rows.iter().skip(1).map(|r| r.iter().map(q_int).collect()));
    RaibleExact { rows: out, scaled: true, outside }
}

/// The textbook's rows `s_j / λ_j` of integer rows `s_j` with positive
/// scales `λ_j`, or `None` when an entry is too long to show. The last rows
/// hold the longest entries, so they are reduced first: a table that is
/// shown scaled costs one or two reductions, not one per entry.
fn textbook_rows(rows: &[Vec<BigInt>], scales: &[Q]) -> Option<Vec<Vec<Q>>> {
    let mut out: Vec<Vec<Q>> = Vec::with_capacity(rows.len());
    for (r, l) in rows.iter().zip(scales).rev() {
        if surely_large(r, l) {
            return None;
        }
        let mut shown = Vec::with_capacity(r.len());
        for x in r {
            let q = reduced(x * l.denom(), l.numer().clone());
            if q.is_large() {
                return None;
            }
            shown.push(q);
        }
        out.push(shown);
    }
    out.reverse();
    Some(out)
}

/// Whether some entry `x / λ` of the row is certainly too long to show
/// ([`WorkCoeff::is_large`]), without reducing it. With `λ = u/v` in lowest
/// terms and `h = gcd(x, u)`, the entry in lowest terms is
/// `((x/h) v) / (u/h)`: its numerator has at least the bits of `v`, its
/// denominator at least `bits(u) - bits(x)`; so an entry is large when
/// `bits(u) + bits(v) > LARGE_ENTRY_BITS + bits(x)` for some `x != 0`.
fn surely_large(r: &[BigInt], l: &Q) -> bool {
    let scale = l.numer().bits() + l.denom().bits();
    let shortest = r.iter().filter(|x| !x.is_zero()).map(BigInt::bits).min();
    shortest.is_some_and(|b| scale > LARGE_ENTRY_BITS + b)
}

/// Jury's array computed exactly; see the module docs.
#[derive(Debug, Clone)]
pub(crate) struct JuryExact {
    /// Levels `0 .. shown`: the textbook's, or (when `scaled`) the input then primitive rows.
    pub(crate) levels: Vec<Vec<Q>>,
    /// Whether the levels are scaled.
    pub(crate) scaled: bool,
    /// Roots outside, when no first entry of levels `1 ..= n` vanishes.
    pub(crate) outside: Option<usize>,
    /// `P(1)` and `(-1)^n P(-1)`, from the primitive row.
    pub(crate) ends: (Q, Q),
}

/// `x_k = x_0 x_k - x_m x_{m-k}`, `k = 0 … m-1`.
fn jury_step(l: &[BigInt]) -> Vec<BigInt> {
    let m = l.len() - 1;
    (0..m).map(|k| &l[0] * &l[k] - &l[m] * &l[m - k]).collect()
}

/// Jury's array of `asc` (ascending, `a_n > 0`) with `shown` levels; the
/// textbook's own levels when `textbook` and they stay short.
///
/// The primitive chain `L_j = T(L_{j-1}) / g_j` runs to level `n` for the
/// signs (to level `shown - 1` past a zero first entry, for the table); the
/// textbook's level `j` is `ν_j L_j` with `ν_0 = 1/c`, `ν_j = ν_{j-1}^2 g_j`
/// (the determinants are homogeneous of degree two), so it costs one
/// reduction per entry instead of the unreduced `T^j`, whose entries double
/// in length at every level, and a table too long to show is recognised from
/// `ν_j` alone ([`surely_large`]).
pub(crate) fn jury_exact(asc: &[Q], shown: usize, mut textbook: bool) -> JuryExact {
    let n = asc.len() - 1;
    let (s0, c) = primitive_row(asc);
    // Σ ± a_k = (Σ ± c a_k) / c, one reduction each.
    let ends = {
        let (mut p1, mut pm1) = (BigInt::zero(), BigInt::zero());
        for (k, x) in s0.iter().enumerate() {
            p1 += x;
            if (n - k) % 2 == 1 {
                pm1 -= x;
            } else {
                pm1 += x;
            }
        }
        (reduced(p1 * c.denom(), c.numer().clone()), reduced(pm1 * c.denom(), c.numer().clone()))
    };
    let mut chain: Vec<Vec<BigInt>> = vec![s0];
    // The divisors λ_j = 1/ν_j of the textbook's levels.
    let mut scales: Vec<Q> = vec![c];
    let mut singular = false;
    for j in 1..=n {
        if singular && j >= shown {
            break;
        }
        let mut next = jury_step(&chain[chain.len() - 1]);
        let g = divide_out_content(&mut next);
        if textbook && j < shown {
            // λ_j = 1/ν_j = λ_{j-1}^2 / g_j doubles in length at every
            // level: stop as soon as it makes an entry too long to show.
            // With λ_{j-1} = u/v in lowest terms, λ_j = (u^2/h) / (v^2 g/h),
            // h = gcd(u^2, g), is in lowest terms: a gcd at the size of g, not
            // of u^2.
            let l = &scales[scales.len() - 1];
            let g = if g.is_zero() { BigInt::one() } else { g };
            let u2 = l.numer() * l.numer();
            let h = gcd(&u2, &g);
            let l = if h.is_one() {
                Q::new_raw(u2, l.denom() * l.denom() * g)
            } else {
                Q::new_raw(u2 / &h, l.denom() * l.denom() * (g / &h))
            };
            textbook = !surely_large(&next, &l);
            scales.push(l);
        }
        singular |= next[0].is_zero();
        chain.push(next);
    }
    // Raible's a_0^{(i)} signs: s_1 = -a_n, s_{j+1} = s_j · sgn(first of level j).
    let outside = (!singular).then(|| {
        let mut s_neg = true; // s_1 < 0 since a_n > 0
        let mut out = 0;
        for l in chain.iter().skip(1) {
            let d_neg = l[0].is_negative();
            // sign of a_0^{(·)} = sign(first) · s: negative when they differ
            if d_neg != s_neg {
                out += 1;
            }
            s_neg = s_neg != d_neg;
        }
        out
    });
    let shown_chain = &chain[1..shown.min(chain.len())];
    if textbook {
        if let Some(tb) = textbook_rows(shown_chain, &scales[1..]) {
            let mut levels = vec![asc.to_vec()];
            levels.extend(tb);
            return JuryExact { levels, scaled: false, outside, ends };
        }
    }
    let mut levels = vec![asc.to_vec()];
    levels.extend(shown_chain.iter().map(|r| r.iter().map(q_int).collect()));
    JuryExact { levels, scaled: true, outside, ends }
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_poly::Poly;

    fn desc(s: &str) -> Vec<Q> {
        s.parse::<Poly<Q>>().unwrap().to_descending()
    }

    #[test]
    fn textbook_raible_rows_are_exact() {
        // Example 4.5.7 negated: z^3 + 0.7z^2 + 0.5z - 0.3; α_3 = -0.3,
        // a^{(2)} = (0.91, 0.85, 0.71) (1 - α^2 = 0.91, 0.7 + 0.3·0.5, 0.5 + 0.3·0.7).
        let r = raible_exact(&desc("z^3 + 0.7z^2 + 0.5z - 0.3"), true);
        assert!(!r.scaled);
        let row1: Vec<String> = r.rows[1].iter().map(WorkCoeff::text).collect();
        assert_eq!(row1, ["0.91", "0.85", "0.71"]);
        assert_eq!(r.outside, Some(0));
    }

    /// The textbook's arrays by their plain definitions over Q (rows reduced
    /// after every operation): Jury `x_k = x_0 x_k - x_m x_{m-k}`, Raible
    /// `a_i - α a_{k-i}`.
    fn plain_jury(asc: &[Q], shown: usize) -> Vec<Vec<Q>> {
        let mut levels = vec![asc.to_vec()];
        while levels.len() < shown {
            let l = &levels[levels.len() - 1];
            let m = l.len() - 1;
            let next = (0..m).map(|k| &l[0] * &l[k] - &l[m] * &l[m - k]).collect();
            levels.push(next);
        }
        levels
    }

    fn plain_raible(desc: &[Q]) -> Vec<Vec<Q>> {
        let mut rows = vec![desc.to_vec()];
        loop {
            let r = &rows[rows.len() - 1];
            let k = r.len() - 1;
            if k == 0 || r[0].is_zero() {
                return rows;
            }
            let a = &r[k] / &r[0];
            let next = (0..k).map(|i| &r[i] - &a * &r[k - i]).collect();
            rows.push(next);
        }
    }

    #[test]
    fn textbook_entries_are_the_plain_recurrences() {
        // Regular, singular (roots on the circle, a reciprocal pair, a zero
        // first entry) and tables at the edge of LARGE_ENTRY_BITS.
        let mut seen = std::collections::BTreeSet::new();
        for src in [
            "z^3 + 0.7z^2 + 0.5z - 0.3",
            "z^4 - 1",
            "(z - 2)(z - 0.5)(z + 0.3)",
            "z^2 + z - 1",
            "(z^2 + 1)(z - 0.25)(z + 1/3)",
            "z^6 + 0.1z^5 - 0.2z^4 + 0.3z^3 + 0.05z - 0.01",
            "(z - 0.999999999999)(z^2 + 2/3 z + 58/441)",
            "(z - 1/9)(z + 2/10)(z - 3/11)(z + 4/12)(z - 5/13)(z + 6/9)(z - 7/10)",
            "(z - 1/9)(z + 2/10)(z - 3/11)(z + 4/12)(z - 5/13)(z + 6/9)(z - 7/10)(z + 1/11)",
            "(z - 1/9)(z + 2/10)(z - 3/11)(z + 4/12)(z - 5/13)(z + 6/9)(z - 7/10)(z + 1/11)(z-2/12)(z+3/13)",
            // Above TEXTBOOK_MAX_DEGREE: scaled rows, one root outside.
            "(z - 1/9)(z + 2/10)(z - 3/11)(z + 4/12)(z - 5/13)(z + 6/9)(z - 7/10)(z + 1/11)(z-2/12)(z+3/13)(z - 1.5)(z + 0.25)(z - 0.5)(z + 0.75)",
        ] {
            let p: Poly<Q> = src.parse().unwrap();
            let n = p.degree().unwrap();
            seen.extend([(0, jury_exact(p.coeffs(), n.max(2) - 1, true).scaled)]);
            seen.extend([(1, raible_exact(&p.to_descending(), true).scaled)]);
            // (The plain Jury levels double in length: not above degree 10.)
            let shown = n.saturating_sub(2) + 1;
            if n <= 10 {
                let want = plain_jury(p.coeffs(), shown);
                let large = want.iter().skip(1).flatten().any(WorkCoeff::is_large);
                let j = jury_exact(p.coeffs(), shown, true);
                assert_eq!(j.scaled, large, "{src}");
                if !large {
                    assert_eq!(j.levels, want, "{src}");
                }
            }
            let want = plain_raible(&p.to_descending());
            // The multipliers (computed on request) are the plain ones.
            let alphas: Vec<Q> = want
                .iter()
                .filter(|r| r.len() > 1 && !r[0].is_zero())
                .map(|r| &r[r.len() - 1] / &r[0])
                .collect();
            assert_eq!(crate::raible(&p).unwrap().alphas(), alphas, "{src}");
            let large = want.iter().skip(1).flatten().any(WorkCoeff::is_large);
            let r = raible_exact(&p.to_descending(), true);
            assert_eq!(r.scaled, large, "{src}");
            if !large {
                assert_eq!(r.rows, want, "{src}");
            }
        }
        // Both tests met both a textbook table and a scaled one.
        assert_eq!(seen.len(), 4);
    }

    #[test]
    fn sums_and_squares() {
        let q = |n: i64, d: i64| Q::new(n.into(), d.into());
        assert_eq!(sq_diff(&q(1, 2), &q(1, 3)), q(5, 36));
        assert_eq!(signed_sum(&[q(1, 2), q(1, 3), q(1, 6)], |k| k == 1), q(1, 3));
    }
}
