//! One-parameter stability regions beyond the textbook's second-order
//! examples: the degree-6 polynomial of the region bench, whose upper end is
//! an irrational root of a quartic.

use std::cmp::Ordering;

use zplane_poly::{Poly, Q};
use zplane_stability::{Verdict, jury, raible, routh_z};
use zplane_sym::parse_poly_sym;
use zplane_sym::region::{AlgNum, Bound, Region};

/// The polynomial of `benches/stability.rs` (`REGION_6`).
const REGION_6: &str =
    "(z - 0.5)(z + 0.4)(z - 0.3)(z + 0.2)(z - 0.1)(z - 1) + K z (z + 0.5)(z - 0.25)";

fn at(p: &Poly<zplane_sym::RatFn>, k: &str) -> Poly<Q> {
    let k: Q = k.parse().unwrap();
    let sym = zplane_sym::Symbol::new("K");
    Poly::from_ascending(
        p.coeffs()
            .iter()
            .map(|c| c.subst_q(sym, &k).unwrap().as_constant().unwrap())
            .collect::<Vec<_>>(),
    )
}

fn single_interval(r: &Region) -> (AlgNum, AlgNum) {
    assert_eq!(r.intervals.len(), 1, "{r}");
    let iv = &r.intervals[0];
    assert!(matches!(iv.lo, Bound::Open(_)) && matches!(iv.hi, Bound::Open(_)), "{r}");
    (iv.lo.value().unwrap().clone(), iv.hi.value().unwrap().clone())
}

#[test]
fn degree_six_region_has_the_exact_irrational_end() {
    let p = parse_poly_sym(REGION_6, &["K"]).unwrap();
    // SymPy's reduce_inequalities on the same Jury conditions
    // (benches/peers/stability_sympy.py) gives
    // 0 < K < CRootOf(95367431640625x^4 + 2656433105468750x^3
    //   - 56281495345312500x^2 - 91218935054445000x + 27515080235811168, 2),
    // the third real root (ascending) of that quartic.
    let quartic: Poly<Q> = "95367431640625z^4 + 2656433105468750z^3 - 56281495345312500z^2 \
                            - 91218935054445000z + 27515080235811168"
        .parse()
        .unwrap();
    let roots = AlgNum::real_roots(&quartic);
    assert_eq!(roots.len(), 4);
    let sympy_end = &roots[2];
    for (name, region) in [
        ("jury", jury(&p).unwrap().region().unwrap()),
        ("raible", raible(&p).unwrap().region().unwrap()),
        ("routh", routh_z(&p).unwrap().region().unwrap()),
    ] {
        let (lo, hi) = single_interval(&region);
        assert_eq!(lo, AlgNum::Rational(Q::from_integer(0.into())), "{name}: {region}");
        assert_eq!(hi.cmp_exact(sympy_end), Ordering::Equal, "{name}: {region}");
        assert!((hi.to_f64() - 0.260339).abs() < 1e-6, "{name}: {region}");
    }
    // Independent check by exact verdicts at rational gains on either side
    // of each end (the end is 0.2603392…).
    for (k, stable) in
        [("-1/1000", false), ("1/1000", true), ("2603/10000", true), ("2604/10000", false)]
    {
        let v = jury(&at(&p, k)).unwrap().verdict().clone();
        assert_eq!(v == Verdict::Stable, stable, "K = {k}: {v:?}");
    }
}

#[test]
fn symbolic_tables_switch_to_fraction_free_rows() {
    let p = parse_poly_sym(REGION_6, &["K"]).unwrap();
    let j = jury(&p).unwrap();
    // The textbook's levels have degrees 1, 1, 2, 4, 8 in K (each level
    // squares the previous one's); the fraction-free level 4 is divided by
    // level 2's first entry, of degree 2 (level 3's divisor, level 1's first
    // entry a_0^2 - a_6^2, is constant here).
    assert!(j.scaled());
    let degrees: Vec<u32> = j
        .levels()
        .iter()
        .map(|l| l.iter().map(|e| e.num().total_degree().unwrap_or(0)).max().unwrap())
        .collect();
    assert_eq!(degrees, [1, 1, 2, 4, 6]);
    // Small degrees keep the textbook's entries (Example 4.5.5).
    let q = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    assert!(!jury(&q).unwrap().scaled());
}

/// The loop of Example 4.5.4 with its exact coefficients: G(s) = 1/(s(s+1))
/// behind a hold, T = 1, gives G(z) = (e^-1 z + 1 - 2e^-1)/((z - 1)(z - e^-1))
/// and the characteristic polynomial below. By hand (Jury): `P(1) = K(1 -
/// e^-1) > 0`, `P(-1) = 2 + 2e^-1 - K(3e^-1 - 1) > 0` and `|a_0| < 1`, that
/// is `e^-1 + K(1 - 2e^-1) < 1`, so `0 < K < (1 - e^-1)/(1 - 2e^-1)`, which
/// is 2.39221119117733281437... (mpmath, benches/peers/consts_mpmath.py); the
/// P(-1) bound `2(1 + e^-1)/(3e^-1 - 1)` = 26.4 is looser.
#[test]
fn region_with_an_exp_end_agrees_across_the_three_tests() {
    let text = "z^2 + (K exp(-1) - 1 - exp(-1))z + exp(-1) + K(1 - 2exp(-1))";
    let p = parse_poly_sym(text, &["K"]).unwrap();
    let regions = [
        ("jury", jury(&p).unwrap().region().unwrap()),
        ("raible", raible(&p).unwrap().region().unwrap()),
        ("routh", routh_z(&p).unwrap().region().unwrap()),
    ];
    for (name, region) in &regions {
        let (lo, hi) = single_interval(region);
        assert_eq!(lo, AlgNum::Rational(Q::from_integer(0.into())), "{name}: {region}");
        assert_eq!(hi.to_f64().to_bits(), 2.3922111911773327f64.to_bits(), "{name}: {region}");
        assert!(matches!(hi, AlgNum::Const(_)), "{name}: {region}");
        assert_eq!(
            region.to_string(),
            "0 < K < (exp(-1) - 1) / (2 exp(-1) - 1) ≈ 2.39221",
            "{name}"
        );
    }
    // Equal by value, whatever polynomial each test's end came from.
    assert_eq!(regions[0].1, regions[1].1);
    assert_eq!(regions[0].1, regions[2].1);
    // A dense scan (independent of the region solver): exact verdicts of the
    // polynomial at K = k/100 with e^-1 replaced by the rationals just below
    // and above it agree with the region away from its ends.
    let e_lo = Q::new(367_879_441_171_442_321u64.into(), 1_000_000_000_000_000_000u64.into());
    let e_hi = &e_lo + Q::new(1.into(), 1_000_000_000_000_000_000u64.into());
    let sym_k = zplane_sym::Symbol::new("K");
    let e_atom = zplane_sym::Symbol::atom(zplane_sym::AtomFn::Exp, (-1).into());
    for k in -50..=300 {
        let kq = Q::new(k.into(), 100.into());
        let inside = regions[0].1.contains(&kq);
        for e in [&e_lo, &e_hi] {
            let c: Vec<Q> = p
                .coeffs()
                .iter()
                .map(|c| {
                    let c = c.subst_q(sym_k, &kq).unwrap();
                    c.subst_q(e_atom, e).unwrap().as_constant().unwrap()
                })
                .collect();
            let v = jury(&Poly::from_ascending(c)).unwrap();
            assert_eq!(
                matches!(v.verdict(), Verdict::Stable),
                inside,
                "K = {k}/100: {:?}",
                v.verdict()
            );
        }
    }
}

/// The same loop with T = 0.5: G(z) = ((u - 0.5)z + 1 - 1.5u)/((z - 1)(z - u)),
/// u = e^-0.5. Jury's |a_0| < 1 gives the end (by hand, a_0 = u + K(1 - 1.5u)
/// = 1): K = (1 - u)/(1 - 1.5u) = (2u - 2)/(3u - 2) = 4.36199386709226907567...
/// (mpmath). Its condition x_0^2 - x_m^2 factors over Q(u) only at an odd
/// Kronecker point (at a power of two both factors' images share a 2).
#[test]
fn region_with_an_exp_half_end_is_a_closed_form() {
    let text = "(z - 1)(z - exp(-0.5)) + K((exp(-0.5) - 0.5)z + 1 - 1.5exp(-0.5))";
    let p = parse_poly_sym(text, &["K"]).unwrap();
    let rj = jury(&p).unwrap().region().unwrap();
    assert_eq!(rj.to_string(), "0 < K < (2 exp(-0.5) - 2) / (3 exp(-0.5) - 2) ≈ 4.36199");
    let (_, hi) = single_interval(&rj);
    assert_eq!(hi.to_f64().to_bits(), 4.361993867092269f64.to_bits());
    assert_eq!(rj, raible(&p).unwrap().region().unwrap());
    assert_eq!(rj, routh_z(&p).unwrap().region().unwrap());
}
