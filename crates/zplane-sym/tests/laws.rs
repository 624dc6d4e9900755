//! Algebraic laws of `MPoly` and `RatFn`, by property testing over a few
//! symbols with small coefficients.

use num_bigint::BigInt;
use proptest::prelude::*;
use zplane_poly::Q;
use zplane_sym::{
    MPoly, Monomial, RatFn, Symbol,
    gcd::{gcd, gcd_prs},
    parse_ratfn,
};

const NAMES: [&str; 3] = ["K", "T", "a"];

fn q(n: i64) -> Q {
    Q::from_integer(BigInt::from(n))
}

/// A polynomial in K, T, a: up to `terms` terms, exponents 0..=2, small
/// rational coefficients.
fn mpoly(terms: usize) -> impl Strategy<Value = MPoly> {
    prop::collection::vec(((-6i64..=6), (1i64..=3), (0u32..=2), (0u32..=2), (0u32..=1)), 0..=terms)
        .prop_map(|ts| {
            MPoly::from_terms(ts.into_iter().map(|(n, d, e1, e2, e3)| {
                let m = Monomial::power(Symbol::new("K"), e1)
                    .mul(&Monomial::power(Symbol::new("T"), e2))
                    .mul(&Monomial::power(Symbol::new("a"), e3));
                (m, Q::new(BigInt::from(n), BigInt::from(d)))
            }))
        })
}

fn nonzero_mpoly(terms: usize) -> impl Strategy<Value = MPoly> {
    mpoly(terms).prop_filter("non-zero", |p| !p.is_zero())
}

fn ratfn() -> impl Strategy<Value = RatFn> {
    (mpoly(3), nonzero_mpoly(2)).prop_map(|(n, d)| RatFn::try_new(n, d).unwrap())
}

fn nonzero_ratfn() -> impl Strategy<Value = RatFn> {
    ratfn().prop_filter("non-zero", |r| !r.is_zero_value())
}

fn config() -> ProptestConfig {
    ProptestConfig { cases: 48, ..ProptestConfig::default() }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn field_laws(a in ratfn(), b in ratfn(), c in ratfn()) {
        let zero = RatFn::zero_value();
        let one = RatFn::one_value();
        prop_assert_eq!(&a + &zero, a.clone());
        prop_assert_eq!(&a * &one, a.clone());
        prop_assert!((&a - &a).is_zero_value());
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!(&(&a + &b) + &c, &a + &(&b + &c));
        prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
        prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
        prop_assert_eq!(-(-a.clone()), a.clone());
    }

    #[test]
    fn division_inverts_multiplication(a in ratfn(), b in nonzero_ratfn()) {
        let q = a.checked_div(&b).unwrap();
        prop_assert_eq!(&q * &b, a.clone());
        prop_assert_eq!(b.checked_div(&b).unwrap(), RatFn::one_value());
        prop_assert!(a.checked_div(&RatFn::zero_value()).is_err());
    }

    /// a/b built from (a c)/(b c) has the same representation and text.
    #[test]
    fn reduced_form_is_unique(n in mpoly(3), d in nonzero_mpoly(2), c in nonzero_mpoly(2), s in -3i64..=3) {
        prop_assume!(s != 0);
        let r1 = RatFn::try_new(n.clone(), d.clone()).unwrap();
        let r2 = RatFn::try_new((&n * &c).scale(&q(s)), (&d * &c).scale(&q(s))).unwrap();
        prop_assert_eq!(r1.to_string(), r2.to_string());
        prop_assert_eq!(r1.num(), r2.num());
        prop_assert_eq!(r1.den(), r2.den());
        // Lowest terms: numerator and denominator are coprime.
        prop_assert!(gcd(r1.num(), r1.den()).is_one() || r1.is_zero_value());
    }

    #[test]
    fn gcd_properties(a in nonzero_mpoly(3), b in nonzero_mpoly(3), c in nonzero_mpoly(2)) {
        let g = gcd(&a, &b);
        prop_assert!(a.div_exact(&g).is_ok());
        prop_assert!(b.div_exact(&g).is_ok());
        prop_assert_eq!(gcd(&a, &b), gcd(&b, &a));
        // gcd(a c, b c) = gcd(a, b) c, both normalised.
        let gc = gcd(&(&a * &c), &(&b * &c));
        prop_assert_eq!(gc, (&g * &c).integer_primitive().1);
        // The cofactors are coprime.
        let (a1, b1) = (a.div_exact(&g).unwrap(), b.div_exact(&g).unwrap());
        prop_assert!(gcd(&a1, &b1).is_one());
    }

    /// The modular gcd and the primitive remainder sequence agree (both are
    /// normalised, so up to units means equal), on inputs with a common
    /// factor of up to three terms and on the coprime cofactors.
    #[test]
    fn modular_gcd_equals_prs(a in nonzero_mpoly(4), b in nonzero_mpoly(4), c in nonzero_mpoly(3)) {
        let (x, y) = (&a * &c, &b * &c);
        let g = gcd(&x, &y);
        prop_assert_eq!(&g, &gcd_prs(&x, &y));
        prop_assert_eq!(gcd(&a, &b), gcd_prs(&a, &b));
        // And the result is a common divisor with coprime cofactors.
        let (x1, y1) = (x.div_exact(&g).unwrap(), y.div_exact(&g).unwrap());
        prop_assert!(gcd_prs(&x1, &y1).is_one());
    }

    #[test]
    fn substitution_commutes_with_arithmetic(a in ratfn(), b in ratfn(), by in ratfn(), num in -4i64..=4) {
        let k = Symbol::new("K");
        let s = |r: &RatFn| r.subst(k, &by);
        // Substitution may hit a pole; only compare where both sides exist.
        if let (Ok(sa), Ok(sb)) = (s(&a), s(&b)) {
            prop_assert_eq!(s(&(&a + &b)).unwrap(), &sa + &sb);
            prop_assert_eq!(s(&(&a * &b)).unwrap(), &sa * &sb);
        }
        let v = q(num);
        if let (Ok(sa), Ok(sb)) = (a.subst_q(k, &v), b.subst_q(k, &v)) {
            prop_assert_eq!((&a * &b).subst_q(k, &v).unwrap(), &sa * &sb);
            prop_assert!(!sa.depends_on(k));
        }
    }

    #[test]
    fn derivative_rules(a in ratfn(), b in nonzero_ratfn()) {
        let t = Symbol::new("T");
        let (da, db) = (a.derivative(t), b.derivative(t));
        // (a b)' = a' b + a b'
        prop_assert_eq!((&a * &b).derivative(t), &(&da * &b) + &(&a * &db));
        // (a / b)' = (a' b - a b') / b^2
        let lhs = a.checked_div(&b).unwrap().derivative(t);
        let rhs = (&(&da * &b) - &(&a * &db)).checked_div(&b.pow(2)).unwrap();
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn evaluation_is_a_homomorphism(a in ratfn(), b in ratfn(), x in -3i64..=3, y in -3i64..=3, z in 1i64..=3) {
        let vals = std::collections::HashMap::from([
            (Symbol::new("K"), q(x)), (Symbol::new("T"), q(y)), (Symbol::new("a"), Q::new(BigInt::from(1), BigInt::from(z))),
        ]);
        if let (Ok(va), Ok(vb)) = (a.eval_q(&vals), b.eval_q(&vals)) {
            if let Ok(vab) = (&a * &b).eval_q(&vals) {
                prop_assert_eq!(vab, &va * &vb);
            }
            if let Ok(vs) = (&a + &b).eval_q(&vals) {
                prop_assert_eq!(vs, &va + &vb);
            }
        }
    }

    /// Printing then parsing gives the same value.
    #[test]
    fn display_parses_back(a in ratfn()) {
        let text = a.to_string();
        let back = parse_ratfn(&text, &NAMES).unwrap();
        prop_assert_eq!(back, a, "text: {}", text);
    }

    /// A polynomial in z (or z^-1) with rational-function coefficients,
    /// printed through the presentation tree, parses back to the same
    /// polynomial; so does a ratio of two of them written as one fraction.
    #[test]
    fn poly_over_ratfn_display_parses_back(
        c in prop::collection::vec(ratfn(), 1..4),
        d in prop::collection::vec(ratfn(), 1..3),
        inv in any::<bool>(),
    ) {
        use zplane_poly::expr::{Expr, NumFormat};
        use zplane_poly::{Poly, Var};
        let p = Poly::from_ascending(c);
        let p = if inv { p.with_var(Var::ZInv) } else { p };
        prop_assume!(p.degree().is_some_and(|k| k > 0));
        let text = p.to_string();
        let back = zplane_sym::parse_poly_sym(&text, &NAMES).unwrap();
        prop_assert_eq!(&back, &p, "text: {}", text);
        let q = Poly::from_ascending(d);
        prop_assume!(!q.is_zero());
        let pz = p.clone().with_var(Var::Z);
        let e = Expr::frac(pz.to_expr(), q.to_expr());
        let text = e.text(&NumFormat::default());
        let r = zplane_sym::parse_ratio_sym(&text, &NAMES).unwrap();
        prop_assert_eq!(&r.num * &q, &r.den * &pz, "text: {}", text);
    }
}

/// The same laws for `Poly<RatFn>`: a polynomial in z over Q(K).
#[test]
fn poly_over_ratfn_ring_laws() {
    use zplane_poly::Poly;
    let k = RatFn::symbol("K");
    let one = RatFn::one_value();
    let p = Poly::from_descending(vec![one.clone(), &k - &one, k.clone()]);
    let r = Poly::from_descending(vec![k.clone(), one.clone()]);
    // Euclid over Q(K): gcd((z + K)(z - 1), (z + K)) = z + K.
    let a = &p * &r;
    assert_eq!(a.gcd(&r), r.monic());
    let (qq, rem) = a.div_rem(&r).unwrap();
    assert!(rem.is_zero());
    assert_eq!(qq, p);
}

/// A rational function of K alone (for the polynomial-level suites, which
/// run Euclid over Q(K)).
fn ratfn_k() -> impl Strategy<Value = RatFn> {
    let poly_k = |n: usize| {
        prop::collection::vec((-5i64..=5, 1i64..=3), 0..=n).prop_map(|cs| {
            MPoly::from_terms(cs.into_iter().enumerate().map(|(e, (a, b))| {
                (
                    Monomial::power(Symbol::new("K"), e as u32),
                    Q::new(BigInt::from(a), BigInt::from(b)),
                )
            }))
        })
    };
    (poly_k(2), poly_k(1).prop_filter("non-zero", |p| !p.is_zero()))
        .prop_map(|(n, d)| RatFn::try_new(n, d).unwrap())
}

fn poly_ratfn() -> impl Strategy<Value = zplane_poly::Poly<RatFn>> {
    prop::collection::vec(ratfn_k(), 0..=3).prop_map(zplane_poly::Poly::from_ascending)
}

proptest! {
    #![proptest_config(config())]

    /// zplane-poly's generic law suites, run on RatFn and Poly<RatFn>.
    #[test]
    fn generic_law_suites(a in ratfn(), b in ratfn(), c in ratfn(),
                          p in poly_ratfn(), q in poly_ratfn(), r in poly_ratfn()) {
        use zplane_poly::testing::*;
        let eq = |x: &RatFn, y: &RatFn| x == y;
        let peq = |x: &zplane_poly::Poly<RatFn>, y: &zplane_poly::Poly<RatFn>| x == y;
        prop_assert_eq!(check_ring_laws(&a, &b, &c, &eq), Ok(()));
        prop_assert_eq!(check_field_laws(&a, &b, &eq), Ok(()));
        prop_assert_eq!(check_poly_ring_laws(&p, &q, &r, &peq), Ok(()));
        prop_assert_eq!(check_div_rem(&p, &q, &peq), Ok(()));
        prop_assert_eq!(check_gcd(&p, &q), Ok(()));
        prop_assert_eq!(check_square_free(&(&p * &p)), Ok(()));
    }
}
