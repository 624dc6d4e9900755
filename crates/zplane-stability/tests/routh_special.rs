//! Routh's special cases in s and through w: tables that meet a zero first
//! element or a row of zeros complete, with exact root counts (right half
//! plane, imaginary axis), and the w-transform's lost degree and root at
//! the origin rule out stability for every value of a parameter.
//!
//! The truths are independent of the tables: for the named polynomials,
//! SymPy (`Poly.nroots` at 50 digits, and `gcd(P(s), P(-s))` for the exact
//! axis roots); for the property test, polynomials built from chosen factors
//! whose roots are known in closed form.

use proptest::prelude::*;
use zplane_poly::{Coeff, Poly, Q, Var};
use zplane_stability::{Verdict, routh, routh_z};
use zplane_sym::parse_poly_sym;

fn s_poly(text: &str) -> Poly<Q> {
    text.parse::<Poly<Q>>().unwrap().with_var(Var::S)
}

/// (right half plane, imaginary axis) from a verdict.
fn counts(v: &Verdict) -> (usize, usize) {
    (v.outside().unwrap(), v.on_boundary().unwrap())
}

#[test]
fn singular_tables_in_s_complete_with_exact_counts() {
    // (polynomial, roots in the RHP, on the axis, in the LHP), by SymPy:
    // nroots(n=50) and gcd(P(s), P(-s)) (the axis roots: s^6 + 1 has the
    // factor s^2 + 1; the others only s = 0 where it divides P).
    let cases = [
        ("s^5 + 1", 2, 0, 3),
        ("s^6 + 1", 2, 2, 2),
        ("s^5 + s + 1", 2, 0, 3),
        ("s^10 + s^2 + s", 4, 1, 5),
        ("s^9 + s + 1", 4, 0, 5),
        ("s^6 + s^2 + s", 2, 1, 3),
        ("s^10 + s^9 + s", 4, 1, 5),
    ];
    for (text, rhp, axis, lhp) in cases {
        let p = s_poly(text);
        let t = routh(&p).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert_eq!(counts(t.verdict()), (rhp, axis), "{text}");
        assert_eq!(p.degree().unwrap() - rhp - axis, lhp, "{text}");
        // The table completes: rows down to the limit tables' s^0 rows.
        let table = t.table();
        assert!(table.rows.iter().any(|r| r.label == "s^0"), "{text}: {}", table.to_text());
        assert!(t.criteria().iter().any(|c| c.holds() == Some(false)), "{text}");
    }
}

#[test]
fn s5_plus_1_shows_the_limit_tables() {
    // s^5 + 1: rows s^5 = [1, 0, 0], s^4 = [0, 0, 1]; the reversed polynomial
    // is the same and (s + a)(s^5 + 1) stalls too, so the counts come from
    // P(s ± ε): 2 roots with Re s > 0 (e^{±jπ/5}), none on the axis.
    let t = routh(&s_poly("s^5 + 1")).unwrap();
    let text = t.table().to_text();
    assert!(text.contains("P(s + ε)") && text.contains("P(s - ε)"), "{text}");
    assert!(text.contains("sign changes: 2 for P(s + ε)"), "{text}");
    assert_eq!(t.verdict(), &Verdict::Unstable { outside: 2, on_boundary: 0 });
}

/// A factor with known roots, and its (RHP, axis, LHP) counts.
#[derive(Debug, Clone)]
enum Factor {
    /// `s - b`.
    Real(i64),
    /// `s^2 + a`: `±j sqrt(a)` for `a > 0`, `±sqrt(-a)` for `a < 0`, `0, 0` for `a = 0`.
    Square(i64),
    /// `(s - c)^2 + d^2`, `d != 0`: `c ± jd`.
    Pair(i64, i64),
    /// `s^4 + e`, `e > 0`: four roots `e^{1/4} e^{jπ(2k+1)/4}`, two on each side.
    Quartic(i64),
}

impl Factor {
    fn poly(&self) -> Poly<Q> {
        let q = |v: &[i64]| {
            Poly::from_descending(v.iter().map(|&x| Q::from_i64(x)).collect::<Vec<_>>())
                .with_var(Var::S)
        };
        match *self {
            Factor::Real(b) => q(&[1, -b]),
            Factor::Square(a) => q(&[1, 0, a]),
            Factor::Pair(c, d) => q(&[1, -2 * c, c * c + d * d]),
            Factor::Quartic(e) => q(&[1, 0, 0, 0, e]),
        }
    }

    fn counts(&self) -> [usize; 3] {
        let side = |x: i64| match x.signum() {
            1 => [1, 0, 0],
            0 => [0, 1, 0],
            _ => [0, 0, 1],
        };
        match *self {
            Factor::Real(b) => side(b),
            Factor::Square(a) if a > 0 => [0, 2, 0],
            Factor::Square(0) => [0, 2, 0],
            Factor::Square(_) => [1, 0, 1],
            Factor::Pair(c, _) => side(c).map(|x| 2 * x),
            Factor::Quartic(_) => [2, 0, 2],
        }
    }

    /// The roots on the imaginary axis, as keys (for repeated-root detection):
    /// `jy` with `y^2` given.
    fn axis_keys(&self) -> Vec<String> {
        match *self {
            Factor::Real(0) => vec!["0".into()],
            Factor::Square(0) => vec!["0".into(), "0".into()],
            Factor::Square(a) if a > 0 => vec![format!("+{a}"), format!("-{a}")],
            Factor::Pair(0, d) => vec![format!("+{}", d * d), format!("-{}", d * d)],
            _ => vec![],
        }
    }
}

fn factor() -> impl Strategy<Value = Factor> {
    prop_oneof![
        (-3i64..=3).prop_map(Factor::Real),
        (-4i64..=4).prop_map(Factor::Square),
        ((-2i64..=2), (1i64..=3)).prop_map(|(c, d)| Factor::Pair(c, d)),
        (1i64..=3).prop_map(Factor::Quartic),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Routh's counts against the known roots of products of factors with
    /// zero coefficients and symmetric roots (`s^2 + a`, `(s - b)(s + b)`,
    /// `s^4 + e`, imaginary pairs), times a leading factor of either sign.
    #[test]
    fn routh_counts_match_the_known_roots(
        fs in prop::collection::vec(factor(), 1..=5),
        lead in prop_oneof![Just(1i64), Just(-3), Just(2)],
    ) {
        let mut p = Poly::constant(Q::from_i64(lead)).with_var(Var::S);
        let mut c = [0usize; 3];
        let mut keys = Vec::new();
        for f in &fs {
            p = &p * &f.poly();
            for (a, b) in c.iter_mut().zip(f.counts()) {
                *a += b;
            }
            keys.extend(f.axis_keys());
        }
        let t = routh(&p).map_err(|e| TestCaseError::fail(format!("{p}: {e}")))?;
        let v = t.verdict();
        prop_assert_eq!(counts(v), (c[0], c[1]), "{}", p);
        let n = keys.len();
        keys.sort();
        keys.dedup();
        let repeated = keys.len() < n;
        let want = zplane_stability::Verdict::from_count(
            zplane_stability::Count { outside: c[0], on_boundary: c[1] },
            repeated,
        );
        prop_assert_eq!(v, &want, "{}", p);
    }
}

#[test]
fn routh_in_s_counts_x_to_the_k_plus_minus_one() {
    // s^k ± 1: roots e^{jπ m / k} with m odd (+1) or even (-1); a root is in
    // the RHP when its angle is within a quarter turn of 0, on the axis at
    // exactly a quarter turn: with the angle m/(2k) of a full turn, compare
    // 4m mod 8k with 2k and 6k.
    for k in 1..=9i64 {
        for sign in [1i64, -1] {
            let mut c = (0, 0);
            for j in 0..k {
                let m = if sign > 0 { 2 * j + 1 } else { 2 * j };
                let r = (4 * m) % (8 * k);
                if r < 2 * k || r > 6 * k {
                    c.0 += 1;
                } else if r == 2 * k || r == 6 * k {
                    c.1 += 1;
                }
            }
            let mut v = vec![Q::from_i64(0); (k + 1) as usize];
            v[0] = Q::from_i64(1);
            v[k as usize] = Q::from_i64(sign);
            let p = Poly::from_descending(v).with_var(Var::S);
            let t = routh(&p).unwrap_or_else(|e| panic!("{p}: {e}"));
            assert_eq!(counts(t.verdict()), c, "{p}");
        }
    }
}

#[test]
fn routh_through_w_rules_out_roots_on_the_circle_for_every_k() {
    // z^2 + K z + 1: the roots' product is 1, so they are never both inside
    // (on the circle for |K| < 2); the w-polynomial (2 - K)w^2 + (2 + K) has
    // a row of zeros for every K. (z - 1)(z - K): a root at z = 1 for every
    // K; the w-polynomial has no constant term. No K is stable.
    for text in ["z^2 + K z + 1", "(z - 1)(z - K)"] {
        let p = parse_poly_sym(text, &["K"]).unwrap();
        let r = routh_z(&p).unwrap().region().unwrap();
        assert!(r.is_empty(), "{text}: {r}");
        // The same at sample values, exactly.
        for k in ["-3", "-1", "0", "1/2", "1", "3"] {
            let kq: Q = k.parse().unwrap();
            let sym = zplane_sym::Symbol::new("K");
            let pk = Poly::from_ascending(
                p.coeffs()
                    .iter()
                    .map(|c| c.subst_q(sym, &kq).unwrap().as_constant().unwrap())
                    .collect::<Vec<_>>(),
            );
            let v = routh_z(&pk).unwrap().verdict().clone();
            assert_ne!(v, Verdict::Stable, "{text} at K = {k}");
        }
    }
    // (z + 1)(z - K): a root at z = -1 (the w-polynomial loses its degree).
    let p = parse_poly_sym("(z + 1)(z - K)", &["K"]).unwrap();
    let r = routh_z(&p).unwrap().region().unwrap();
    assert!(r.is_empty(), "{r}");
}

/// LaTeX of the boundary criteria and of the row-of-zeros note is set in
/// math mode: prose in `\text{…}`, the auxiliary polynomial from its tree.
/// `s^11 + s^10 + s + 1 = (s + 1)(s^10 + 1)`: the `s^11` and `s^10` rows are
/// both `1 0 0 0 0 1`, so the `s^9` row is zero and `A(s) = s^10 + 1` (the
/// row above, read with powers 10, 8, …, 0). A two-digit power must be
/// braced (`s^{10}`; `s^10` sets as s¹0).
#[test]
fn row_of_zeros_latex_is_math_with_prose_in_text() {
    let t = routh(&s_poly("s^11 + s^10 + s + 1")).unwrap();
    assert_eq!(t.aux_polys(), ["s^10 + 1"]);
    let crit = t
        .criteria()
        .iter()
        .find(|c| c.text().starts_with("no row of zeros"))
        .expect("a row-of-zeros criterion");
    assert_eq!(
        crit.latex(),
        "\\text{no row of zeros (}A(s) = s^{10} + 1\\text{: 10 roots symmetric about the origin)}"
    );
    let l = t.table().to_latex();
    assert!(
        l.contains("\\text{row of zeros next: } A(s) = s^{10} + 1\\text{, replaced by } A'(s)"),
        "{l}"
    );
}
