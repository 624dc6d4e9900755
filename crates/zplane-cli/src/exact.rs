//! Exact descriptions of roots: factorizations over the rationals and
//! closed forms for the roots of quadratic factors.

use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};
use zplane::poly::{Complex64, Poly, Q, roots::ExactRoots};

use crate::num;

/// The factorization of `p` over the rationals as text, from its exact
/// roots: the leading coefficient, linear factors for the rational roots and
/// the remaining square-free factors, each with its power:
/// `(z - 2)(z^2 - 0.4z + 0.2)`, `2(z - 0.5)^2(z + 1)`.
pub(crate) fn factorization(p: &Poly<Q>, e: &ExactRoots) -> String {
    let var = p.var();
    let mut parts: Vec<(Poly<Q>, usize)> = Vec::new();
    // A root at zero first (`z(z - 1)`), then the rational roots in
    // descending order, matching the root table.
    let mut rational: Vec<&(Q, usize)> = e.rational.iter().rev().collect();
    rational.sort_by_key(|(q, _)| !q.is_zero());
    for (q, m) in rational {
        parts.push((Poly::linear_root(q.clone()).with_var(var), *m));
    }
    for f in &e.factors {
        parts.push((f.poly.clone().with_var(var), f.multiplicity));
    }
    let lc = p.leading_coeff();
    let mut s = String::new();
    if lc == -Q::one() {
        s.push('-');
    } else if !lc.is_one() {
        s.push_str(&num::exact(&lc));
    }
    let single = parts.len() == 1 && parts[0].1 == 1 && s.is_empty();
    for (f, m) in &parts {
        let text = f.to_string();
        // A bare variable (`z`) needs no parentheses.
        if text.len() == 1 || single {
            s.push_str(&text);
        } else {
            s.push('(');
            s.push_str(&text);
            s.push(')');
        }
        if *m > 1 {
            s.push_str(&format!("^{m}"));
        }
    }
    if parts.is_empty() {
        s = num::exact(&lc);
    }
    s
}

/// Splits a non-negative rational `d` as `(a, r)` with `sqrt(d) = a sqrt(r)`,
/// `a` rational and `r` a square-free integer (`r = 1` when `d` is a
/// square). `None` when the numbers are too large to factor by trial
/// division quickly.
fn sqrt_parts(d: &Q) -> Option<(Q, BigInt)> {
    // sqrt(p/q) = sqrt(p q)/q.
    let (p, q) = (d.numer().clone(), d.denom().clone());
    let mut n = &p * &q;
    if n.bits() > 64 {
        return None;
    }
    let mut outside = BigInt::one();
    let mut inside = BigInt::one();
    let mut k = BigInt::from(2);
    while &k * &k <= n {
        let k2 = &k * &k;
        while (&n % &k2).is_zero() {
            n /= &k2;
            outside *= &k;
        }
        if (&n % &k).is_zero() {
            n /= &k;
            inside *= &k;
        }
        k += 1;
        if k > BigInt::from(1_000_000) {
            return None;
        }
    }
    inside *= n;
    // A perfect square left over (cannot happen after the loop, but keep it exact).
    let s = inside.sqrt();
    if &s * &s == inside {
        outside *= s;
        inside = BigInt::one();
    }
    Some((Q::new(outside, q), inside))
}

/// `a sqrt(r)` as text: `sqrt(23)/10`, `3 sqrt(2)/4`, or the rational `a`
/// alone when `r = 1`.
fn surd_text(a: &Q, r: &BigInt) -> String {
    if r.is_one() {
        return num::exact(a);
    }
    let (n, d) = (a.numer(), a.denom());
    let head = if n.is_one() { format!("sqrt({r})") } else { format!("{n} sqrt({r})") };
    if d.is_one() { head } else { format!("{head}/{d}") }
}

/// The two roots of a monic quadratic `z^2 + b z + c` in closed form, each
/// with its value: `-b/2 ± sqrt(b^2/4 - c)`. The first has the larger real
/// part, or the positive imaginary part.
pub(crate) fn quadratic_roots(f: &Poly<Q>) -> Option<[(String, Complex64); 2]> {
    if f.degree() != Some(2) || !f.leading_coeff().is_one() {
        return None;
    }
    let (b, c) = (f.coeff(1), f.coeff(0));
    let two = Q::from_integer(2.into());
    let re = -&b / &two;
    let disc = &b * &b / Q::from_integer(4.into()) - &c;
    let (a, r) = sqrt_parts(&disc.abs())?;
    let s = surd_text(&a, &r);
    let re_f = zplane::poly::coeff::q_to_f64(&re);
    let mag = zplane::poly::coeff::q_to_f64(&a) * r.to_f64()?.sqrt();
    let re_text = if re.is_zero() { None } else { Some(num::exact(&re)) };
    let join = |sign: &str| -> String {
        if disc.is_negative() {
            let im = if r.is_one() { format!("{s}j") } else { format!("({s})j") };
            match &re_text {
                Some(t) => format!("{t} {sign} {im}"),
                None if sign == "-" => format!("-{im}"),
                None => im,
            }
        } else {
            match &re_text {
                Some(t) => format!("{t} {sign} {s}"),
                None if sign == "-" => format!("-{s}"),
                None => s.clone(),
            }
        }
    };
    let (plus, minus) = if disc.is_negative() {
        (Complex64::new(re_f, mag), Complex64::new(re_f, -mag))
    } else {
        (Complex64::new(re_f + mag, 0.0), Complex64::new(re_f - mag, 0.0))
    };
    Some([(join("+"), plus), (join("-"), minus)])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn factorization_of_example_4_3_11() {
        // D(z) = (z - 2)(z^2 - 0.4z + 0.2) (golden 002.4.3.11.poles).
        let d = q("z^3 - 2.4z^2 + z - 0.4");
        assert_eq!(factorization(&d, &d.exact_roots()), "(z - 2)(z^2 - 0.4z + 0.2)");
        let p = q("2(z - 0.5)^2 (z + 1) z");
        assert_eq!(factorization(&p, &p.exact_roots()), "2z(z - 0.5)^2(z + 1)");
        let p = q("-(z^2 + 1)");
        assert_eq!(factorization(&p, &p.exact_roots()), "-(z^2 + 1)");
        let p = q("z^2 + 1");
        assert_eq!(factorization(&p, &p.exact_roots()), "z^2 + 1");
    }

    #[test]
    fn closed_forms_of_quadratic_roots() {
        // Zeros of Example 4.3.11: 1/2 ± sqrt(23)/10 (golden 002.4.3.11.zeros).
        let [(p, pv), (m, mv)] = quadratic_roots(&q("z^2 - z + 0.02")).unwrap();
        assert_eq!((p.as_str(), m.as_str()), ("0.5 + sqrt(23)/10", "0.5 - sqrt(23)/10"));
        assert!((pv.re - 0.9795831523).abs() < 1e-9 && (mv.re - 0.02041684767).abs() < 1e-9);
        // Poles 0.2 ± 0.4j, exactly (golden 002.4.3.11.poles).
        let [(p, _), (m, _)] = quadratic_roots(&q("z^2 - 0.4z + 0.2")).unwrap();
        assert_eq!((p.as_str(), m.as_str()), ("0.2 + 0.4j", "0.2 - 0.4j"));
        // Example 4.5.2: 1 ± j/2 (golden 002.4.5.2).
        let [(p, _), _] = quadratic_roots(&q("z^2 - 2z + 5/4")).unwrap();
        assert_eq!(p, "1 + 0.5j");
        // An irrational imaginary part, and a purely imaginary pair.
        let [(p, pv), _] = quadratic_roots(&q("z^2 - z + 1")).unwrap();
        assert_eq!(p, "0.5 + (sqrt(3)/2)j");
        assert!((pv.im - 3f64.sqrt() / 2.0).abs() < 1e-15);
        let [(p, _), (m, _)] = quadratic_roots(&q("z^2 + 8")).unwrap();
        assert_eq!((p.as_str(), m.as_str()), ("(2 sqrt(2))j", "-(2 sqrt(2))j"));
    }
}
