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
//! `L_j`'s unscaled twins `T^j(s_0) / c^{2^j}`. The signs the criteria read
//! come from the integer rows, so the verdict of a regular table is read
//! from the table itself; a singular one (a zero first element) goes to the
//! shared exact path ([`crate::verdict::exact_verdict`]).

use std::any::Any;

use num_bigint::{BigInt, Sign};
use num_traits::{One, Signed, Zero};
use zplane_poly::Q;

use crate::coeff::WorkCoeff;
use crate::gcd::{divide_out_content, primitive_row, reduced};

/// The working values as rationals, when the working kind is [`Q`].
// A `&Vec` because the downcast needs a sized type.
#[allow(clippy::ptr_arg)]
pub(crate) fn as_q<W: 'static>(v: &Vec<W>) -> Option<&[Q]> {
    let any: &dyn Any = v;
    any.downcast_ref::<Vec<Q>>().map(Vec::as_slice)
}

/// A copy of the working values as rationals, when the working kind is [`Q`].
pub(crate) fn q_vec<W: 'static>(v: &[W]) -> Option<Vec<Q>> {
    v.iter().map(|x| (x as &dyn Any).downcast_ref::<Q>().cloned()).collect()
}

/// Rationals as the working kind, when it is [`Q`].
pub(crate) fn from_q<W: 'static>(q: Q) -> Option<W> {
    let b: Box<dyn Any> = Box::new(q);
    b.downcast::<W>().ok().map(|b| *b)
}

/// Rows of rationals as the working kind, when it is [`Q`].
pub(crate) fn rows_from_q<W: 'static>(rows: Vec<Vec<Q>>) -> Option<Vec<Vec<W>>> {
    let b: Box<dyn Any> = Box::new(rows);
    b.downcast::<Vec<Vec<W>>>().ok().map(|b| *b)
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

/// Divides a row by its content (a positive factor).
fn make_primitive(row: &mut [BigInt]) {
    divide_out_content(row);
}

fn q_int(x: &BigInt) -> Q {
    Q::from_integer(x.clone())
}

/// Raible's array computed exactly; see the module docs.
#[derive(Debug, Clone)]
pub(crate) struct RaibleExact {
    /// The rows: the textbook's, or (when `scaled`) the input then the primitive rows.
    pub(crate) rows: Vec<Vec<Q>>,
    /// `α_n, α_{n-1}, …`.
    pub(crate) alphas: Vec<Q>,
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
    let alphas: Vec<Q> = rows
        .iter()
        .filter(|r| r.len() > 1 && !r[0].is_zero())
        .map(|r| reduced(r[r.len() - 1].clone(), r[0].clone()))
        .collect();
    if textbook {
        // a^{(n-j)} = s_j / λ_j
        let shown: Vec<Vec<Q>> = rows
            .iter()
            .zip(&lambdas)
            .skip(1)
            .map(|(r, l)| r.iter().map(|x| reduced(x * l.denom(), l.numer().clone())).collect())
            .collect();
        if !shown.iter().flatten().any(WorkCoeff::is_large) {
            let mut out = vec![desc.to_vec()];
            out.extend(shown);
            return RaibleExact { rows: out, alphas, scaled: false, outside };
        }
    }
    let mut out = vec![desc.to_vec()];
    out.extend(rows.iter().skip(1).map(|r| r.iter().map(q_int).collect()));
    RaibleExact { rows: out, alphas, scaled: true, outside }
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
}

/// `x_k = x_0 x_k - x_m x_{m-k}`, `k = 0 … m-1`.
fn jury_step(l: &[BigInt]) -> Vec<BigInt> {
    let m = l.len() - 1;
    (0..m).map(|k| &l[0] * &l[k] - &l[m] * &l[m - k]).collect()
}

/// Jury's array of `asc` (ascending, `a_n > 0`) with `shown` levels; the
/// textbook's own levels when `textbook` and they stay short.
pub(crate) fn jury_exact(asc: &[Q], shown: usize, textbook: bool) -> JuryExact {
    let n = asc.len() - 1;
    let (s0, c) = primitive_row(asc);
    // The primitive chain to level n, for the signs.
    let mut chain: Vec<Vec<BigInt>> = vec![s0.clone()];
    let mut singular = false;
    for _ in 1..=n {
        let mut next = jury_step(&chain[chain.len() - 1]);
        make_primitive(&mut next);
        if next[0].is_zero() {
            singular = true;
            chain.push(next);
            break;
        }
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
    if textbook {
        // Level j = T^j(s_0) / c^{2^j}.
        let mut levels = vec![asc.to_vec()];
        let mut raw = s0;
        let mut d = c;
        let mut ok = true;
        while levels.len() < shown && raw.len() > 1 {
            raw = jury_step(&raw);
            d = reduced(d.numer() * d.numer(), d.denom() * d.denom());
            let lv: Vec<Q> =
                raw.iter().map(|x| reduced(x * d.denom(), d.numer().clone())).collect();
            if lv.iter().any(WorkCoeff::is_large) {
                ok = false;
                break;
            }
            levels.push(lv);
        }
        if ok {
            return JuryExact { levels, scaled: false, outside };
        }
    }
    let mut levels = vec![asc.to_vec()];
    levels.extend(
        chain.iter().skip(1).take(shown.saturating_sub(1)).map(|r| r.iter().map(q_int).collect()),
    );
    // A singular chain stops early; the shown levels continue from there.
    while levels.len() < shown {
        let last: Vec<BigInt> =
            levels[levels.len() - 1].iter().map(|x| x.numer().clone()).collect();
        if last.len() <= 1 {
            break;
        }
        let mut next = jury_step(&last);
        make_primitive(&mut next);
        levels.push(next.iter().map(q_int).collect());
    }
    JuryExact { levels, scaled: true, outside }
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
        assert_eq!(r.alphas[0].to_string(), "-3/10");
        assert_eq!(r.outside, Some(0));
    }

    #[test]
    fn sums_and_squares() {
        let q = |n: i64, d: i64| Q::new(n.into(), d.into());
        assert_eq!(sq_diff(&q(1, 2), &q(1, 3)), q(5, 36));
        assert_eq!(signed_sum(&[q(1, 2), q(1, 3), q(1, 6)], |k| k == 1), q(1, 3));
    }
}
