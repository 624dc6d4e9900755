//! Every worked example of the textbook chapter (seed 002) that the library
//! reaches, through the facade, with the golden values
//! (`seed-golden.md`, by record id). Where the seed prints another value,
//! the comment says so.

use zplane::prelude::traits::Coeff;
use zplane::prelude::*;
use zplane_tests::close;

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

fn rat(n: i64, d: i64) -> Q {
    Q::from_i64(n) / Q::from_i64(d)
}

/// Example 4.3.11: D(z) = z^3 - 2.4z^2 + z - 0.4 = (z - 2)(z^2 - 0.4z + 0.2),
/// exactly (golden `002.4.3.11.poles`, closed form 2, 1/5 ± 2j/5).
#[test]
fn ex_4_3_11_denominator_factors_exactly() {
    let d = q("z^3 - 2.4z^2 + z - 0.4");
    let (quot, r) = d.div_rem(&q("z - 2")).unwrap();
    assert!(r.is_zero());
    assert_eq!(quot, q("z^2 - 0.4z + 0.2"));
    let e = d.exact_roots();
    assert_eq!(e.rational, vec![(Q::from_i64(2), 1)]);
    assert_eq!(e.factors.len(), 1);
    assert_eq!(e.factors[0].poly, q("z^2 - 0.4z + 0.2"));
    // The quadratic's discriminant b^2/4 - c = -(2/5)^2: the poles are 1/5 ± 2j/5 exactly.
    let f = &e.factors[0].poly;
    assert_eq!(-f.coeff(1) / Q::from_i64(2), rat(1, 5));
    assert_eq!(f.coeff(1) * f.coeff(1) / Q::from_i64(4) - f.coeff(0), -(rat(2, 5) * rat(2, 5)));
}

/// Example 4.3.11, the poles numerically (golden `002.4.3.11.poles`:
/// [2, 0.2 + 0.4j, 0.2 - 0.4j], |0.2 ± 0.4j| = 0.4472135955, rel 1e-6).
#[test]
#[allow(clippy::float_cmp)] // Exactly real and exactly conjugate are exact promises of `roots`.
fn ex_4_3_11_poles() {
    let poles = q("z^3 - 2.4z^2 + z - 0.4").roots().unwrap();
    let want = [(2.0, 0.0), (0.2, 0.4), (0.2, -0.4)];
    assert_eq!(poles.len(), 3);
    for (p, (re, im)) in poles.iter().zip(want) {
        assert!(close(p.value.re, re, 1e-6) && close(p.value.im, im, 1e-6), "{p}");
        assert_eq!(p.multiplicity, 1);
    }
    // A real root is exactly real; the complex pair is exactly conjugate.
    assert_eq!(poles[0].value.im, 0.0);
    assert_eq!(poles[1].value, poles[2].value.conj());
    assert!(close(poles[1].value.norm(), 0.4472135955, 1e-6));
    // One pole outside the unit circle (the pole at 2), counted exactly.
    let c = q("z^3 - 2.4z^2 + z - 0.4").count_roots_in_unit_disk();
    assert_eq!((c.inside, c.on, c.outside), (2, 0, 1));
}

/// Example 4.3.11, the zeros of N(z) = z^2 - z + 0.02 (golden
/// `002.4.3.11.zeros`: 0.9795831523 and 0.02041684767, closed form
/// 1/2 ± sqrt(23)/10). The seed prints 0.1 ± 0.1j, which is wrong: those are
/// the zeros of z^2 - 0.2z + 0.02. Its conclusion (inside the unit circle) holds.
#[test]
fn ex_4_3_11_zeros_are_real_not_as_the_seed_prints() {
    let n = q("z^2 - z + 0.02");
    // No rational zeros: the factor is the whole quadratic.
    assert!(n.rational_roots().is_empty());
    let zeros = n.roots().unwrap();
    assert_eq!(zeros.len(), 2);
    assert!(zeros.iter().all(|z| z.value.im == 0.0 && z.multiplicity == 1));
    assert!(close(zeros[0].value.re, 0.9795831523, 1e-6));
    assert!(close(zeros[1].value.re, 0.02041684767, 1e-6));
    // Exact discriminant 23/100.
    assert_eq!(n.coeff(1) * n.coeff(1) / Q::from_i64(4) - n.coeff(0), rat(23, 100));
    // The seed's value is not a zero.
    let seed = Complex64::new(0.1, 0.1);
    assert!(n.eval_complex(seed).norm() > 0.08);
    assert!(q("z^2 - 0.2z + 0.02").eval_complex(seed).norm() < 1e-16);
    assert_eq!(n.count_roots_in_unit_disk().inside, 2);
}

/// Example 4.5.1: 1 - 3/4 z^-1 + 1/8 z^-2 = 0 has the roots 1/4 and 1/2,
/// exactly (golden `002.4.5.1`; the seed agrees: 1/2, 1/4, stable).
#[test]
fn ex_4_5_1_roots_in_the_backward_shift() {
    let p = q("1 - 3/4 z^-1 + 1/8 z^-2");
    assert_eq!(p.var(), Var::ZInv);
    assert_eq!(p.rational_roots(), vec![(rat(1, 4), 1), (rat(1, 2), 1)]);
    let r = p.roots().unwrap();
    assert_eq!(r.len(), 2);
    assert!(close(r[0].value.re, 0.5, 1e-6) && close(r[1].value.re, 0.25, 1e-6));
    assert_eq!(p.count_roots_in_unit_disk().inside, 2);
}

/// Example 4.5.2: z^2 - 2z + 5/4 has the roots 1 ± j/2 with |z| = sqrt(5)/2 =
/// 1.118033989 > 1: unstable (golden `002.4.5.2`; the seed agrees).
#[test]
#[allow(clippy::float_cmp)] // Exactly conjugate is an exact promise of `roots`.
fn ex_4_5_2_complex_roots_outside_the_unit_circle() {
    let p = q("z^2 - 2z + 5/4");
    let r = p.roots().unwrap();
    assert_eq!(r.len(), 2);
    assert!(close(r[0].value.re, 1.0, 1e-6) && close(r[0].value.im, 0.5, 1e-6));
    assert_eq!(r[1].value, r[0].value.conj());
    assert!(close(r[0].value.norm(), 1.118033989, 1e-6));
    // |z|^2 = c = 5/4 exactly for a monic quadratic with complex roots.
    assert_eq!(p.coeff(0), rat(5, 4));
    let c = p.count_roots_in_unit_disk();
    assert_eq!((c.inside, c.on, c.outside), (0, 0, 2));
}
