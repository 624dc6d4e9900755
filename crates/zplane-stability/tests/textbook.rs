//! Every worked stability example of textbook section 4.5 (and Example 4.6.2,
//! Problem 5 of section 4.9), checked against the golden records `002.4.5.*`,
//! `002.4.6.2.*` and `002.4.9.P5*`.

use zplane_poly::{Coeff, Poly, Q};
use zplane_stability::{Verdict, WorkCoeff, jury, raible, routh_z};
use zplane_sym::parse_poly_sym;

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

fn texts<W: WorkCoeff>(v: &[W]) -> Vec<String> {
    v.iter().map(WorkCoeff::text).collect()
}

/// All three tests, exactly.
fn all_three(p: &Poly<Q>) -> [Verdict; 3] {
    [
        jury(p).unwrap().verdict().clone(),
        raible(p).unwrap().verdict().clone(),
        routh_z(p).unwrap().verdict().clone(),
    ]
}

fn unstable(outside: usize) -> Verdict {
    Verdict::Unstable { outside, on_boundary: 0 }
}

#[test]
fn example_4_5_1_stable_in_z_inverse_form() {
    // Golden 002.4.5.1: roots 1/4 and 1/2, stable. Given in powers of z^-1.
    let p = q("1 - 3/4z^-1 + 1/8z^-2");
    assert_eq!(all_three(&p), [Verdict::Stable, Verdict::Stable, Verdict::Stable]);
}

#[test]
fn example_4_5_2_unstable_pair() {
    // Golden 002.4.5.2: roots 1 ± j/2, |z| = sqrt(5)/2 > 1: both outside.
    let p = q("z^2 - 2z + 5/4");
    assert_eq!(all_three(&p), [unstable(2), unstable(2), unstable(2)]);
}

#[test]
fn example_4_5_3_routh_through_w() {
    // Golden 002.4.5.3.w_poly and .routh: 4.8w^3 + 3.2w^2 + 0.8w - 0.8, rows
    // 4.8 0.8 / 3.2 -0.8 / 2 0 / -0.8, one sign change; poles 2, 0.2 ± 0.4j.
    let p = q("z^3 - 2.4z^2 + z - 0.4");
    let r = routh_z(&p).unwrap();
    assert_eq!(r.poly().to_string(), "4.8w^3 + 3.2w^2 + 0.8w - 0.8");
    let t = r.table();
    assert_eq!(
        t.rows_text(),
        [vec!["4.8", "0.8"], vec!["3.2", "-0.8"], vec!["2", "0"], vec!["-0.8"]]
    );
    assert_eq!(texts(&r.first_column()), ["4.8", "3.2", "2", "-0.8"]);
    assert_eq!(r.sign_changes(), Some(1));
    assert_eq!(all_three(&p), [unstable(1), unstable(1), unstable(1)]);
}

#[test]
fn example_4_5_4_w_polynomial_and_checks() {
    // Golden 002.4.5.4.w_poly: (2.736 - 6.32K)w^2 + 1.264w + 6.32K (the seed's
    // constant term 6.32K - 1 is wrong: P(1) = 6.32K).
    let p = parse_poly_sym("z^2 + z(6.32K - 1.368) + 0.368", &["K"]).unwrap();
    let r = routh_z(&p).unwrap();
    assert_eq!(texts(&r.poly().to_descending()), ["2.736 - 6.32K", "1.264", "6.32K"]);
    assert_eq!(r.verdict(), &Verdict::Conditional);
    let crit: Vec<&str> = r.criteria().iter().map(|c| c.detail()).collect();
    assert_eq!(crit, ["2.736 - 6.32K > 0", "6.32K > 0"]);
    // Golden 002.4.5.4.roots: K = 0.2 gives z^2 - 0.104z + 0.368 (|z| = 0.6066,
    // stable); K = 1 gives z^2 + 4.952z + 0.368 (root -4.8765: one outside).
    assert_eq!(
        all_three(&q("z^2 - 0.104z + 0.368")),
        [Verdict::Stable, Verdict::Stable, Verdict::Stable]
    );
    assert_eq!(all_three(&q("z^2 + 4.952z + 0.368")), [unstable(1), unstable(1), unstable(1)]);
    // K = 0.1 (below the seed's wrong lower bound 0.158) is stable: golden check of the lower bound.
    assert_eq!(
        all_three(&q("z^2 - 0.736z + 0.368")),
        [Verdict::Stable, Verdict::Stable, Verdict::Stable]
    );
}

#[test]
fn example_4_5_5_jury_conditions() {
    // Golden 002.4.5.5.jury: z^2 + (K - 1.4)z + 0.4; P(1) = K, P(-1) = 2.8 - K, |a_0| = 0.4 < 1.
    let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    let j = jury(&p).unwrap();
    let c: Vec<(&str, &str, Option<bool>)> =
        j.criteria().iter().map(|c| (c.text(), c.detail(), c.holds())).collect();
    assert_eq!(
        c,
        [
            ("P(1) > 0", "P(1) = K > 0", None),
            ("P(-1) > 0", "P(-1) = 2.8 - K > 0", None),
            ("|a_0| < |a_2|", "|0.4| < |1|", Some(true)),
        ]
    );
    // Golden 002.4.5.5.roots: K = 2 gives z^2 + 0.6z + 0.4, |z| = 0.6325: stable.
    assert_eq!(
        all_three(&q("z^2 + 0.6z + 0.4")),
        [Verdict::Stable, Verdict::Stable, Verdict::Stable]
    );
}

// The criteria read as the textbook writes them (Example 4.5.4: `6.32K - 1 >
// 0`, `2.736 - 6.32K > 0`): a side of a relation without parentheses, a
// sum that multiplies another in parentheses.
#[test]
fn symbolic_criteria_print_as_the_textbook_writes_them() {
    // z^2 + (K - 0.5)z + 0.1: P(1) = 1 + (K - 0.5) + 0.1 = K + 0.6 and
    // P(-1) = 1 - (K - 0.5) + 0.1 = 1.6 - K (by hand).
    let p = parse_poly_sym("z^2 + (K - 0.5)z + 0.1", &["K"]).unwrap();
    let j = jury(&p).unwrap();
    let d: Vec<&str> = j.criteria().iter().map(|c| c.detail()).take(2).collect();
    assert_eq!(d, ["P(1) = K + 0.6 > 0", "P(-1) = 1.6 - K > 0"]);
    // z + K: on z = (1 + w)/(1 - w), (1 + w) + K(1 - w) = (1 - K)w + (1 + K)
    // (by hand); no first-column entry has a known sign, so the two must
    // agree: (1 - K)(1 + K) > 0, i.e. |K| < 1, the root z = -K inside the
    // unit circle.
    let p = parse_poly_sym("z + K", &["K"]).unwrap();
    let r = routh_z(&p).unwrap();
    assert_eq!(texts(&r.poly().to_descending()), ["1 - K", "K + 1"]);
    let c = &r.criteria()[0];
    assert_eq!(c.detail(), "(1 - K) · (K + 1) > 0");
    // LaTeX fences a sum with plain parentheses, `\left(` only around a
    // fraction (the presentation tree's convention).
    assert_eq!(c.latex(), "(1 - K) \\cdot (K + 1) > 0");
}

#[test]
fn example_4_5_7_raible_array() {
    // Golden 002.4.5.7.raible_rows / raible_alphas: the array of -P(z) =
    // z^3 + 0.7z^2 + 0.5z - 0.3; the seed prints alpha1 = 0.53 from rounded
    // entries, the rule gives 85/162 = 0.5247.
    let p = q("-z^3 - 0.7z^2 - 0.5z + 0.3");
    let r = raible(&p).unwrap();
    assert!(r.negated());
    let rows: Vec<Vec<String>> = r.rows().iter().map(|row| texts(row)).collect();
    assert_eq!(
        rows,
        [
            vec!["1", "0.7", "0.5", "-0.3"],
            vec!["0.91", "0.85", "0.71"],
            vec!["162/455", "17/91"],
            vec!["209/810"]
        ]
    );
    assert_eq!(texts(&r.alphas()), ["-0.3", "71/91", "85/162"]);
    assert!(r.criteria().iter().all(|c| c.holds() == Some(true)));
    // Golden 002.4.5.7.roots: max |root| = 0.9294, stable.
    assert_eq!(all_three(&p), [Verdict::Stable, Verdict::Stable, Verdict::Stable]);
}

#[test]
fn problem_5_of_section_4_9() {
    // Golden 002.4.9.P5a-d: first elements of Raible's array and verdicts.
    let cases: [(&str, &[f64], Verdict); 4] = [
        (
            "z^3 + 0.8z^2 + 0.17z + 0.01",
            &[1.0, 0.9999, 0.9736533753, 0.5140331526],
            Verdict::Stable,
        ),
        (
            "z^4 + 1.4z^3 + 0.65z^2 + 0.112z + 0.006",
            &[1.0, 0.999964, 0.9892306536, 0.7353710876, 0.1476252669],
            Verdict::Stable,
        ),
        (
            "z^5 + 2.39z^4 + 2.036z^3 + 0.7555z^2 + 0.1169z + 0.0059",
            &[1.0, 0.99996519, 0.9893971877, 0.7388760397, 0.1513583979, 0.0004403958578],
            Verdict::Stable,
        ),
        // (z+10)(z+0.1)(z+0.2)(z+0.5)(z+0.6): the array is singular (a_0^(1) = 0,
        // a reciprocal pair -10, -0.1); the limit method counts the root -10.
        (
            "z^5 + 11.4z^4 + 14.65z^3 + 6.6120z^2 + 1.126z + 0.06",
            &[1.0, 0.9964, 0.8003301485, 0.1776053393, 0.0],
            unstable(1),
        ),
    ];
    for (i, (s, firsts, v)) in cases.into_iter().enumerate() {
        let p = q(s);
        let r = raible(&p).unwrap();
        let got: Vec<f64> = r.first_elements().iter().map(|x| x.value().unwrap()).collect();
        assert_eq!(got.len(), firsts.len(), "{s}");
        for (g, w) in got.iter().zip(firsts) {
            assert!((g - w).abs() <= 1e-8 * w.abs().max(1.0), "{s}: {g} vs {w}");
        }
        assert_eq!(all_three(&p), [v.clone(), v.clone(), v.clone()], "{s}");
        // The float path agrees for (a)-(c), far from the boundary; for (d) the
        // rounded coefficients put a_0^(1) within rounding of zero, and it says so.
        let f = p.map(zplane_poly::coeff::q_to_f64);
        let fv = if i < 3 {
            v.clone()
        } else {
            Verdict::TooCloseToCall { test: "raible", criterion: "a_0^(1) > 0".into() }
        };
        assert_eq!(raible(&f).unwrap().verdict(), &fv, "{s}");
    }
    // P5d by Jury: n = 5 is odd but P(-1) = 1.296 > 0 (golden note), so that condition fails.
    let j = jury(&q("z^5 + 11.4z^4 + 14.65z^3 + 6.6120z^2 + 1.126z + 0.06")).unwrap();
    assert_eq!(j.criteria()[1].detail(), "P(-1) = 1.296 < 0");
    assert_eq!(j.criteria()[1].holds(), Some(false));
}

#[test]
fn parameter_regions() {
    use zplane_sym::RatFn;
    // Golden 002.4.5.4.K_range: 0 < K < 171/395 (the seed's 0.158 < K < 0.4349 is wrong), by all three.
    let p = parse_poly_sym("z^2 + z(6.32K - 1.368) + 0.368", &["K"]).unwrap();
    assert_eq!(routh_z(&p).unwrap().region().unwrap().to_string(), "0 < K < 171/395");
    assert_eq!(jury(&p).unwrap().region().unwrap().to_string(), "0 < K < 171/395");
    assert_eq!(raible(&p).unwrap().region().unwrap().to_string(), "0 < K < 171/395");
    // Golden 002.4.5.5.jury: 0 < K < 2.8.
    let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    assert_eq!(jury(&p).unwrap().region().unwrap().to_string(), "0 < K < 2.8");
    assert_eq!(routh_z(&p).unwrap().region().unwrap().to_string(), "0 < K < 2.8");
    // Golden 002.4.6.2.crossing: with the rounded 0.368, 0 < K < 2.736 = 342/125 exactly.
    let p = parse_poly_sym("(z - 1)(z - 0.368) + K z", &["K"]).unwrap();
    assert_eq!(jury(&p).unwrap().region().unwrap().to_string(), "0 < K < 2.736");
    // With e^{-1}: the exact binary rational of the f64 value exp(-1) (a rational
    // approximation, stated): the critical gain is 2(1 + e^{-1}) = 2.735758882 (golden;
    // the seed prints 2.738).
    let e1 = Q::from_float((-1f64).exp()).unwrap();
    let k = RatFn::symbol("K");
    let one = RatFn::from(1);
    let c = RatFn::constant(e1.clone());
    let p = Poly::from_descending(vec![one.clone(), k - one - c.clone(), c]);
    let region = jury(&p).unwrap().region().unwrap();
    let hi = region.intervals[0].hi.value().unwrap().to_f64();
    assert!((hi - 2.735758882).abs() <= 1e-9 * 2.735758882, "{hi}");
    assert_eq!(
        region.intervals[0].hi.value().unwrap().as_rational(),
        Some(&(Q::from_i64(2) * (Q::from_i64(1) + e1)))
    );
}
