//! Snapshots of the text and LaTeX tables of every textbook example, each
//! with its key facts asserted against the golden records.

use insta::assert_snapshot;
use zplane_poly::{Poly, Q};
use zplane_stability::{Verdict, jury, raible, routh_z};
use zplane_sym::parse_poly_sym;

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

fn both(t: &zplane_stability::Table) -> String {
    format!("{}\n{}\n", t.to_text(), t.to_latex())
}

#[test]
fn ex_4_5_3_routh() {
    // Golden 002.4.5.3.routh: first column 4.8, 3.2, 2, -0.8; one sign change.
    let r = routh_z(&q("z^3 - 2.4z^2 + z - 0.4")).unwrap();
    assert_eq!(r.sign_changes(), Some(1));
    assert_snapshot!("ex_4_5_3_routh", both(&r.table()));
}

#[test]
fn ex_4_5_3_jury_and_raible() {
    // Poles 2 and 0.2 ± 0.4j (golden 002.4.5.3): one outside.
    let p = q("z^3 - 2.4z^2 + z - 0.4");
    let j = jury(&p).unwrap();
    let r = raible(&p).unwrap();
    assert_eq!(j.verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
    assert_eq!(r.verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
    assert_snapshot!("ex_4_5_3_jury", both(&j.table()));
    assert_snapshot!("ex_4_5_3_raible", both(&r.table()));
}

#[test]
fn ex_4_5_4_routh_symbolic() {
    // Golden 002.4.5.4.w_poly: (2.736 - 6.32K)w^2 + 1.264w + 6.32K.
    let p = parse_poly_sym("z^2 + z(6.32K - 1.368) + 0.368", &["K"]).unwrap();
    let r = routh_z(&p).unwrap();
    assert_eq!(r.table().rows_text()[2], ["6.32K"]);
    assert_snapshot!("ex_4_5_4_routh", both(&r.table()));
}

#[test]
fn ex_4_5_5_jury_symbolic() {
    // Golden 002.4.5.5.jury: P(1) = K, P(-1) = 2.8 - K.
    let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    let j = jury(&p).unwrap();
    assert_eq!(j.criteria()[0].detail(), "P(1) = K > 0");
    assert_snapshot!("ex_4_5_5_jury", both(&j.table()));
}

#[test]
fn ex_4_5_7_raible() {
    // Golden 002.4.5.7.raible_alphas: -3/10, 71/91, 85/162 (the seed's 0.53 is from rounded entries).
    let r = raible(&q("-z^3 - 0.7z^2 - 0.5z + 0.3")).unwrap();
    assert_eq!(r.verdict(), &Verdict::Stable);
    assert_snapshot!("ex_4_5_7_raible", both(&r.table()));
}

#[test]
fn problem_5d_singular_raible() {
    // Golden 002.4.9.P5d: a zero leading element; unstable (root -10).
    let r = raible(&q("z^5 + 11.4z^4 + 14.65z^3 + 6.6120z^2 + 1.126z + 0.06")).unwrap();
    assert_eq!(r.verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
    assert_snapshot!("p5d_raible", both(&r.table()));
}

#[test]
fn routh_special_cases() {
    // (z^2 + 1)(z - 0.5): roots ±j on the circle give a row of zeros in w.
    let r = routh_z(&q("(z^2 + 1)(z - 0.5)")).unwrap();
    assert_eq!(r.verdict(), &Verdict::Marginal { on_boundary: 2 });
    assert_snapshot!("routh_row_of_zeros", both(&r.table()));
    // s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10: a zero first element; two roots on the right.
    let p = q("z^5 + 2z^4 + 2z^3 + 4z^2 + 11z + 10").with_var(zplane_poly::Var::S);
    let r = zplane_stability::routh(&p).unwrap();
    assert_eq!(r.verdict(), &Verdict::Unstable { outside: 2, on_boundary: 0 });
    assert_snapshot!("routh_first_column_zero", both(&r.table()));
}
