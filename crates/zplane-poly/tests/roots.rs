//! Roots: the textbook's examples, exact multiplicities, float accuracy, bad input.

use num_complex::Complex64;
use zplane_poly::roots::{backward_error, display_roots};
use zplane_poly::{Poly, PolyError, Q, Root, RootMethod, RootOptions, Tol};

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

fn rel_close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(f64::MIN_POSITIVE)
}

/// Golden `002.4.3.11.poles`: 2, 0.2 ± 0.4j, with (z - 2)(z^2 - 0.4z + 0.2) exact.
#[test]
fn example_4_3_11_poles() {
    let d = q("z^3 - 2.4z^2 + z - 0.4");
    let e = d.exact_roots();
    assert_eq!(e.rational, vec![(Q::from_integer(2.into()), 1)]);
    assert_eq!(e.factors.len(), 1);
    assert_eq!(e.factors[0].poly, q("z^2 - 0.4z + 0.2"));
    let r = d.roots().unwrap();
    assert_eq!(r.len(), 3);
    assert_eq!(r[0].value, Complex64::new(2.0, 0.0));
    for (root, want) in r[1..].iter().zip([(0.2, 0.4), (0.2, -0.4)]) {
        assert!(rel_close(root.value.re, want.0, 1e-6) && rel_close(root.value.im, want.1, 1e-6));
        // Golden abs_complex: 0.4472135955.
        assert!(rel_close(root.value.norm(), 0.4472135955, 1e-6));
    }
    assert_eq!(display_roots(&r).to_string(), "2, 0.2 ± 0.4j");
    assert_eq!(e.to_string(), "2; 0.2 ± 0.4j (roots of z^2 - 0.4z + 0.2)");
}

/// Golden `002.4.3.11.zeros`: 0.02041684767 and 0.9795831523. The seed prints
/// 0.1 ± 0.1j, which are the zeros of z^2 - 0.2z + 0.02, not of z^2 - z + 0.02.
#[test]
fn example_4_3_11_zeros() {
    let n = q("z^2 - z + 0.02");
    let r = n.roots().unwrap();
    assert_eq!(r.len(), 2);
    assert!(r.iter().all(|x| x.value.im == 0.0 && x.multiplicity == 1));
    assert!(rel_close(r[0].value.re, 0.9795831523, 1e-6));
    assert!(rel_close(r[1].value.re, 0.02041684767, 1e-6));
    assert_eq!(display_roots(&r).to_string(), "0.979583, 0.0204168");
    // No rational roots: the whole quadratic stays as an exact factor.
    assert!(n.rational_roots().is_empty());
}

/// Golden `002.4.5.1`: roots 1/4 and 1/2 of 1 - 3/4 z^-1 + 1/8 z^-2 = 0, exact.
#[test]
fn example_4_5_1() {
    let p = q("1 - 3/4 z^-1 + 1/8 z^-2");
    let want = vec![(q_frac(1, 4), 1), (q_frac(1, 2), 1)];
    assert_eq!(p.rational_roots(), want);
    // The same equation multiplied out in z.
    assert_eq!(q("z^2 - 3/4 z + 1/8").rational_roots(), want);
    let r = p.roots().unwrap();
    assert_eq!(display_roots(&r).to_string(), "0.5, 0.25");
}

/// Golden `002.4.5.2`: 1 ± j/2, |z| = 1.118033989 (= √5/2).
#[test]
fn example_4_5_2() {
    let p = q("z^2 - 2z + 5/4");
    let r = p.roots().unwrap();
    assert_eq!(r.len(), 2);
    assert!(rel_close(r[0].value.re, 1.0, 1e-6) && rel_close(r[0].value.im, 0.5, 1e-6));
    assert_eq!(r[1].value, r[0].value.conj());
    assert!(rel_close(r[0].value.norm(), 1.118033989, 1e-6));
    assert_eq!(display_roots(&r).to_string(), "1 ± 0.5j");
    let c = p.count_roots_in_unit_disk();
    assert_eq!((c.inside, c.on, c.outside), (0, 0, 2));
}

fn q_frac(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

#[test]
fn exact_triple_root_once_with_multiplicity_three() {
    // (z - 1/3)^3 (z^2 + z + 1): the triple root is rational, the quadratic is not.
    let p = q("(z - 1/3)^3 (z^2 + z + 1)");
    let e = p.exact_roots();
    assert_eq!(e.rational, vec![(q_frac(1, 3), 3)]);
    let r = p.roots().unwrap();
    assert_eq!(r.len(), 3);
    let third = r.iter().find(|x| x.value.im == 0.0).unwrap();
    assert_eq!(third.multiplicity, 3);
    assert!((third.value.re - 1.0 / 3.0).abs() < 1e-16);
    // An irrational triple pair: (z^2 - 2)^3 gives ±√2, each of multiplicity 3.
    let r = q("(z^2 - 2)^3").roots().unwrap();
    assert_eq!(r.len(), 2);
    assert!(r.iter().all(|x| x.multiplicity == 3));
    assert!((r[0].value.re - 2f64.sqrt()).abs() < 1e-15);
}

#[test]
fn zero_roots_and_constants() {
    let r = q("z^3 (z - 1)").roots().unwrap();
    assert_eq!(
        r,
        vec![
            Root { value: Complex64::new(1.0, 0.0), multiplicity: 1 },
            Root { value: Complex64::new(0.0, 0.0), multiplicity: 3 }
        ]
    );
    assert!(q("5").roots().unwrap().is_empty());
    assert!(Poly::<f64>::constant(2.0).roots().unwrap().is_empty());
}

#[test]
fn bad_input_is_an_error() {
    assert_eq!(Poly::<Q>::zero().roots(), Err(PolyError::ConstantPolynomial));
    assert_eq!(Poly::<f64>::zero().roots(), Err(PolyError::ConstantPolynomial));
    assert_eq!(Poly::from_descending([1.0, f64::NAN, 2.0]).roots(), Err(PolyError::NotFinite));
    assert_eq!(Poly::from_descending([f64::INFINITY, 1.0]).roots(), Err(PolyError::NotFinite));
    let c = Poly::from_descending([Complex64::new(1.0, 0.0), Complex64::new(0.0, f64::NAN)]);
    assert_eq!(c.roots(), Err(PolyError::NotFinite));
}

/// Deterministic pseudo-random numbers (splitmix64), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Matches each computed root to the nearest unused reference root; returns
/// the largest relative distance.
fn max_match_error(got: &[Root], want: &[Complex64]) -> f64 {
    let mut vals: Vec<Complex64> =
        got.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect();
    assert_eq!(vals.len(), want.len());
    let mut worst: f64 = 0.0;
    for w in want {
        let (k, d) = vals
            .iter()
            .enumerate()
            .map(|(k, v)| (k, (v - w).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        vals.swap_remove(k);
        worst = worst.max(d / w.norm());
    }
    worst
}

/// The relative condition number of a simple root `w` of `Σ a_k x^k` under
/// componentwise relative coefficient perturbations: `Σ|a_k||w|^k / (|w||p'(w)|)`.
fn condition(a: &[f64], w: Complex64) -> f64 {
    let (mut p, mut d, mut s) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0), 0.0);
    for &c in a.iter().rev() {
        d = d * w + p;
        p = p * w + c;
        s = s * w.norm() + c.abs();
    }
    s / (w.norm() * d.norm())
}

/// Degree 20, roots in conjugate pairs on circles of radius 0.5 to 0.99 (the
/// pole sets of stable digital filters). The polynomial is built exactly over
/// Q from the nominal roots and rounded once to f64, so the nominal roots are
/// the roots of a polynomial within one rounding (relative ε per coefficient)
/// of the one solved: each computed root must be within `8 ε κ` (relative) of
/// its nominal root, `κ` its condition number (the bound of `Poly::roots`
/// # Accuracy), for both methods. Independently of conditioning, the largest
/// error seen is also bounded by 1e-9 (the worst trial has 1.4e-10).
#[test]
fn degree_20_roots_on_circles() {
    let mut rng = Rng(20);
    for trial in 0..20 {
        let mut want = Vec::new();
        let mut exact = Poly::<Q>::one();
        for _ in 0..10 {
            let r = 0.5 + 0.49 * rng.next();
            let th = 0.1 + 3.0 * rng.next();
            let z = Complex64::from_polar(r, th);
            let (a, b) = (Q::from_float(z.re).unwrap(), Q::from_float(z.im).unwrap());
            // (x - z)(x - conj z) = x^2 - 2a x + a^2 + b^2, exactly.
            let two = Q::from_integer(2.into());
            exact *= Poly::from_ascending(vec![
                &a * &a + &b * &b,
                -(two * &a),
                Q::from_integer(1.into()),
            ]);
            want.push(z);
            want.push(z.conj());
        }
        let p = exact.map(zplane_poly::coeff::q_to_f64);
        for method in [RootMethod::Auto, RootMethod::Companion] {
            let opts = RootOptions { method, cluster: Tol::exact(), ..Default::default() };
            let got = p.roots_with(&opts).unwrap();
            assert!(max_match_error(&got, &want) < 1e-9, "trial {trial} {method:?}");
            for w in &want {
                let d = got.iter().map(|r| (r.value - w).norm()).fold(f64::INFINITY, f64::min)
                    / w.norm();
                let bound = 8.0 * f64::EPSILON * condition(p.coeffs(), *w);
                assert!(d <= bound, "trial {trial} {method:?}: error {d:e} above 8εκ = {bound:e}");
            }
        }
    }
}

/// Backward error (componentwise, `|p(r)| / Σ|a_k||r|^k`) at rounding level for
/// random normal-ish coefficients up to degree 100.
#[test]
fn backward_error_up_to_degree_100() {
    let mut rng = Rng(7);
    for n in [2, 3, 5, 10, 20, 50, 100] {
        for _ in 0..3 {
            let c: Vec<f64> = (0..=n).map(|_| rng.next() * 2.0 - 1.0).collect();
            let p = Poly::from_ascending(c.clone());
            let a: Vec<Complex64> = c.iter().map(|&x| Complex64::new(x, 0.0)).collect();
            let got =
                p.roots_with(&RootOptions { cluster: Tol::exact(), ..Default::default() }).unwrap();
            assert_eq!(got.len(), n);
            for r in &got {
                let be = backward_error(&a, r.value);
                assert!(be < 1e-14, "degree {n}: backward error {be:e} at {}", r.value);
            }
        }
    }
}

#[test]
fn float_double_root_grouped() {
    // (z - 0.5)^2 (z + 0.3) in floats: 0.5 is found once with multiplicity 2.
    let p = Poly::from_roots(&[0.5, 0.5, -0.3]);
    let r = p.roots().unwrap();
    assert_eq!(r.len(), 2);
    assert_eq!(r[0].multiplicity, 2);
    // The centroid is refined as a root of p' (see `RootOptions::cluster`).
    assert!((r[0].value.re - 0.5).abs() < 1e-14);
    // Two distinct close roots are not merged: ±1e-6.
    let p = Poly::from_descending([1.0, 0.0, -1e-12]);
    assert_eq!(p.roots().unwrap().len(), 2);
}

#[test]
fn complex_coefficients() {
    let j = Complex64::new(0.0, 1.0);
    let want = [j * 0.5, Complex64::new(0.3, -0.2), Complex64::new(-1.5, 0.0)];
    let p = Poly::from_roots(&want);
    let got = p.roots().unwrap();
    assert!(max_match_error(&got, &want) < 1e-14);
}

/// The exact product of `(x - r)` over the real roots and of
/// `x^2 - 2 Re z x + |z|^2` over the pairs, rounded once to f64 (as in
/// `degree_20_roots_on_circles`), with the list of all nominal roots.
fn real_poly(reals: &[f64], pairs: &[Complex64]) -> (Poly<f64>, Vec<Complex64>) {
    let mut exact = Poly::<Q>::one();
    let mut want = Vec::new();
    for &r in reals {
        exact *= Poly::from_ascending(vec![-Q::from_float(r).unwrap(), Q::from_integer(1.into())]);
        want.push(Complex64::new(r, 0.0));
    }
    for z in pairs {
        let (a, b) = (Q::from_float(z.re).unwrap(), Q::from_float(z.im).unwrap());
        let two = Q::from_integer(2.into());
        exact *=
            Poly::from_ascending(vec![&a * &a + &b * &b, -(two * &a), Q::from_integer(1.into())]);
        want.extend([*z, z.conj()]);
    }
    (exact.map(zplane_poly::coeff::q_to_f64), want)
}

/// Real coefficients: every mix of real roots and conjugate pairs (all real,
/// odd degree, real roots spread over nine orders of magnitude as in the
/// zeros of sampled systems, pairs close to the real axis) gives real roots
/// with a zero imaginary part, pairs as exact conjugates, and each root within
/// `8 ε κ` of its nominal value (`κ` its condition number, the bound of
/// `Poly::roots` # Accuracy; the nominal roots are those of a polynomial one
/// rounding away from the one solved). The first three cases make the
/// conjugate-pair iteration release pairs to the general one.
#[test]
fn real_roots_and_pairs_of_real_polynomials() {
    let c = Complex64::new;
    let wilkinson: Vec<f64> = (1..=10).map(|k| k as f64 / 10.0).collect();
    let spread: Vec<f64> = (0..12).map(|k| -(10f64.powf(-0.75 * k as f64))).collect();
    let cases: Vec<(Vec<f64>, Vec<Complex64>)> = vec![
        (wilkinson, vec![]),
        (vec![-0.9, 0.3, 1e-3], vec![c(0.5, 0.5), c(-0.2, 0.9)]),
        (spread, vec![c(0.8, 0.1)]),
        (vec![0.7], vec![c(0.6, 1e-3), c(-0.4, 0.3), c(0.1, 0.95)]),
        (vec![], (1..=8).map(|k| Complex64::from_polar(0.95, 0.35 * k as f64)).collect()),
    ];
    for (t, (reals, pairs)) in cases.iter().enumerate() {
        let (p, want) = real_poly(reals, pairs);
        let opts = RootOptions { cluster: Tol::exact(), ..Default::default() };
        let got = p.roots_with(&opts).unwrap();
        assert_eq!(got.len(), want.len(), "case {t}");
        let nreal = got.iter().filter(|r| r.value.im == 0.0).count();
        assert_eq!(nreal, reals.len(), "case {t}: real roots");
        for r in got.iter().filter(|r| r.value.im > 0.0) {
            let n = got.iter().filter(|s| s.value == r.value.conj()).count();
            assert_eq!(n, 1, "case {t}: {} without its exact conjugate", r.value);
        }
        for w in &want {
            let d =
                got.iter().map(|r| (r.value - w).norm()).fold(f64::INFINITY, f64::min) / w.norm();
            let bound = 8.0 * f64::EPSILON * condition(p.coeffs(), *w);
            assert!(d <= bound, "case {t}: root {w}: error {d:e} above 8εκ = {bound:e}");
        }
    }
}

/// Degree 1000, standard normal coefficients (the bench's `normal` family,
/// seed 2000, Box–Muller): two approximations of the conjugate-pair iteration
/// met at one root there (and another root was missed); every root must be
/// distinct and at rounding-level backward error, whichever iteration runs.
#[test]
fn degree_1000_roots_are_distinct() {
    let mut rng = Rng(2000);
    let c: Vec<f64> = (0..=1000)
        .map(|_| {
            let u1 = 1.0 - rng.next();
            let u2 = rng.next();
            (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
        })
        .collect();
    let a: Vec<Complex64> = c.iter().map(|&x| Complex64::new(x, 0.0)).collect();
    let p = Poly::from_ascending(c);
    let got = p.roots_with(&RootOptions { cluster: Tol::exact(), ..Default::default() }).unwrap();
    assert_eq!(got.len(), 1000);
    let mut z: Vec<Complex64> = got.iter().map(|r| r.value).collect();
    z.sort_by(|x, y| x.re.total_cmp(&y.re));
    for (i, x) in z.iter().enumerate() {
        assert!(backward_error(&a, *x) < 1e-14, "backward error at {x}");
        for y in z[i + 1..].iter().take_while(|y| y.re - x.re < 1e-6) {
            assert!((x - y).norm() > 1e-6, "{x} twice");
        }
    }
}
