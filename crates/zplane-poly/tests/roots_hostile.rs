//! The companion and Aberth root finders on hostile input: coefficients near
//! the ends of the `f64` range, tight clusters, roots on the unit circle,
//! high degree, a subnormal root, zero end coefficients and non-finite
//! coefficients. Each case gives the right roots within the finder's stated
//! bound, or a clear error. Reference roots come from
//! `benches/peers/companion_hostile_mpmath.py` (60-digit mpmath, printed as
//! a double pair `hi + lo`, with each root's condition number `κ`) or from
//! closed forms worked in the comments.

use num_complex::Complex64;
use zplane_poly::roots::backward_error;
use zplane_poly::{Poly, PolyError, Root, RootMethod, RootOptions, Tol};

/// The name of the default (Aberth) finder with grouping off in [`all_finders`].
const ABERTH_ALONE: &str = "roots_with, no grouping";

/// The companion-matrix finder, the exact-multiplicity finder by both
/// methods, and the default (Aberth) finder, each as a flat list of roots
/// (a root of multiplicity `m` listed `m` times).
fn all_finders(p: &Poly<f64>) -> Vec<(&'static str, Vec<Complex64>)> {
    let flat = |r: Vec<Root>| -> Vec<Complex64> {
        r.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect()
    };
    let simple = RootOptions { cluster: Tol::exact(), ..RootOptions::default() };
    vec![
        ("companion_roots", p.companion_roots().unwrap()),
        (
            "exact multiplicity, companion",
            flat(p.roots_exact_multiplicity(RootMethod::Companion).unwrap()),
        ),
        ("exact multiplicity, Aberth", flat(p.roots_exact_multiplicity(RootMethod::Auto).unwrap())),
        (ABERTH_ALONE, flat(p.roots_with(&simple).unwrap())),
    ]
}

/// The largest error of `got` against the references `(re_hi, re_lo,
/// im_hi, im_lo)` relative to each root's modulus, matching each reference
/// to the nearest computed root not yet used (so a root found twice and one
/// missed is an error, not a match).
fn worst_relative_error(got: &[Complex64], want: &[(f64, f64, f64, f64)]) -> f64 {
    assert_eq!(got.len(), want.len(), "{got:?}");
    let mut used = vec![false; got.len()];
    let mut worst: f64 = 0.0;
    for &(rh, rl, ih, il) in want {
        // (r - hi) is exact where r is near hi; then the low part is taken off.
        let (i, e) = got
            .iter()
            .enumerate()
            .filter(|&(i, _)| !used[i])
            .map(|(i, r)| (i, Complex64::new((r.re - rh) - rl, (r.im - ih) - il).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap();
        used[i] = true;
        worst = worst.max(e / Complex64::new(rh, ih).norm());
    }
    worst
}

/// How many roots are exactly real, and whether every other root has its
/// exact conjugate in the list.
fn shape(r: &[Complex64]) -> (usize, bool) {
    let real = r.iter().filter(|x| x.im == 0.0).count();
    let paired = r.iter().filter(|x| x.im != 0.0).all(|x| r.contains(&x.conj()));
    (real, paired)
}

/// A reference root `(re_hi, re_lo, im_hi, im_lo)`.
type Ref = (f64, f64, f64, f64);

/// The loop denominator of `companion.rs` (zplane-diagram's issue-7 loop).
const LOOP5: [f64; 6] = [0.9296300000000001, -2.2253, -4.707000000000001, 4.58, 5.0, 1.0];

#[test]
fn coefficients_scaled_by_two_to_the_pm_1000_give_the_same_roots() {
    // Multiplying every coefficient by 2^±1000 is exact and does not move
    // the roots; the scaled solve normalises by a power of two, so every
    // finder returns the very roots of the unscaled polynomial.
    let p = Poly::from_ascending(LOOP5.to_vec());
    for e in [1000, -1000] {
        let s = 2f64.powi(e);
        let q = Poly::from_ascending(LOOP5.iter().map(|c| c * s).collect::<Vec<f64>>());
        for ((name, want), (_, got)) in all_finders(&p).into_iter().zip(all_finders(&q)) {
            assert_eq!(got, want, "{name}, 2^{e}");
        }
    }
}

#[test]
fn coefficients_scaled_by_1e_pm_300_are_solved_to_rounding() {
    // LOOP5 times 1e300 and 1e-300, each product rounded once: the roots of
    // the stored polynomials, companion_hostile_mpmath.py cases "loop5e300"
    // and "loop5e-300". Every κ is at most 10.4, so the compensated Newton
    // steps of the companion method give each root to about ε (1 + κ ε);
    // the Aberth finder's stated bound is 8 ε κ.
    let cases: [([f64; 6], [Ref; 5]); 2] = [
        (
            [
                9.296300000000002e+299,
                -2.2253e+300,
                -4.707000000000001e+300,
                4.5800000000000004e+300,
                5e+300,
                1e+300,
            ],
            [
                (0.6991608883418039, -2.6263135710600616e-17, 0.0, 0.0),
                (0.30154862097658175, 5.652346958109094e-18, 0.0, 0.0),
                (-0.6313229688794717, 5.3812190275819995e-17, 0.0, 0.0),
                (-2.2121904236448855, 5.300880564722116e-17, 0.0, 0.0),
                (-3.1571961167940286, 2.4812095291966017e-17, 0.0, 0.0),
            ],
        ),
        (
            [
                9.2963e-301,
                -2.2252999999999998e-300,
                -4.707000000000001e-300,
                4.58e-300,
                5e-300,
                1e-300,
            ],
            [
                (0.6991608883418039, 2.0696974962749265e-17, 0.0, 0.0),
                (0.30154862097658175, -2.4285819256718e-17, 0.0, 0.0),
                (-0.6313229688794716, -3.1297129679686275e-17, 0.0, 0.0),
                (-2.212190423644886, 1.7272866539282334e-16, 0.0, 0.0),
                (-3.157196116794028, 2.7938229749993575e-17, 0.0, 0.0),
            ],
        ),
    ];
    for (c, want) in cases {
        let p = Poly::from_ascending(c.to_vec());
        for (name, got) in all_finders(&p) {
            assert_eq!(shape(&got), (5, true), "{name}: {got:?}");
            let e = worst_relative_error(&got, &want);
            let bound = if name.contains("companion") { 2.0 } else { 8.0 * 10.4 };
            assert!(e <= bound * f64::EPSILON, "{name}: {e:e}");
        }
    }
}

#[test]
fn variable_scaled_by_two_to_the_pm_330_is_solved_to_rounding() {
    // (x^2 + 0.6 x + 9.09)(x + 0.3) in doubles (coefficients 2.727, 9.27,
    // 0.8999999999999999, 1), with x = u / s for s = 2^±330: the coefficient
    // of u^k times s^(3-k), exactly (powers of two, all in the normal
    // range: 2.727 · 2^-990 ≈ 2.7e-298). The roots are s times those of the
    // unscaled cubic, companion_hostile_mpmath.py case "cubic" (κ at most
    // 2.08): near ±1e99 and ±1e-100.
    let base = [
        (-0.29999999999999993, -2.2845922684508777e-17, 3.0, -6.217248937900877e-17),
        (-0.29999999999999993, -2.2845922684508777e-17, -3.0, 6.217248937900877e-17),
        (-0.3, -9.819305862240274e-18, 0.0, 0.0),
    ];
    for e in [330, -330] {
        let s = 2f64.powi(e);
        let p = Poly::from_ascending(vec![
            2.727 * s * s * s,
            9.27 * s * s,
            0.8999999999999999 * s,
            1.0,
        ]);
        let want: Vec<_> = base.iter().map(|&(a, b, c, d)| (a * s, b * s, c * s, d * s)).collect();
        for (name, got) in all_finders(&p) {
            assert_eq!(shape(&got), (1, true), "{name}, 2^{e}: {got:?}");
            let err = worst_relative_error(&got, &want);
            assert!(err <= 8.0 * 2.08 * f64::EPSILON, "{name}, 2^{e}: {err:e}");
        }
    }
}

#[test]
fn a_subnormal_root_is_found_and_an_underflowed_one_is_an_error() {
    // (z - 1e-320)(z - 0.5) in doubles: z^2 - 0.5 z + 5e-321 (0.5 + 1e-320
    // rounds to 0.5; 5e-321 is 1012 units of 2^-1074). Its roots,
    // companion_hostile_mpmath.py case "underflow" (closed form at 60
    // digits): 0.5 - 1e-320 (0.5 to double precision) and 1e-320 to within
    // the subnormal grid (the nearest double is 1e-320 as printed). Before,
    // the companion finder's scaling overflowed here and its eigenvalue
    // solve did not return.
    let p = Poly::from_ascending(vec![5e-321, -0.5, 1.0]);
    for (name, got) in all_finders(&p) {
        let mut re: Vec<f64> = got.iter().map(|x| x.re).collect();
        re.sort_by(f64::total_cmp);
        assert!(got.iter().all(|x| x.im == 0.0), "{name}: {got:?}");
        assert_eq!(re[1].to_bits(), 0.5f64.to_bits(), "{name}");
        // Within one unit of the subnormal grid, 2^-1074.
        assert!((re[0] - 1e-320).abs() <= 5e-324, "{name}: {:e}", re[0]);
    }
    // z^2 - MAX z + MIN_POSITIVE: roots MAX (to rounding) and
    // MIN_POSITIVE / MAX ≈ 1.2e-616, which no double holds; reporting it
    // as 0 would be a wrong root (a_0 ≠ 0), so it is an error.
    let p = Poly::from_ascending(vec![f64::MIN_POSITIVE, -f64::MAX, 1.0]);
    assert_eq!(p.companion_roots(), Err(PolyError::RootOutOfRange));
    assert_eq!(p.roots(), Err(PolyError::RootOutOfRange));
    for method in [RootMethod::Companion, RootMethod::Auto] {
        assert_eq!(p.roots_exact_multiplicity(method), Err(PolyError::RootOutOfRange));
    }
}

#[test]
fn coefficients_at_the_largest_double_are_no_overflow() {
    // MAX (z^2 + z + 1): roots e^{±2πj/3} = -1/2 ± (√3/2) j; Horner on the
    // unscaled coefficients would overflow at |z| = 1.
    let p = Poly::from_ascending(vec![f64::MAX; 3]);
    let h = 3f64.sqrt() / 2.0;
    for (name, got) in all_finders(&p) {
        assert_eq!(shape(&got), (0, true), "{name}: {got:?}");
        for r in &got {
            let e = (*r - Complex64::new(-0.5, h.copysign(r.im))).norm();
            assert!(e <= 2.0 * f64::EPSILON, "{name}: {r}");
        }
    }
}

#[test]
fn exactly_repeated_roots_beside_a_close_one_are_decided_exactly() {
    // (z - 1)^k (z - c), c = 1.00000001 as a double, for k = 2, 3: the
    // coefficients the doubles -1.00000001, 3.00000002, -3.00000001, 1 and
    // 1.00000001, -4.00000003, 6.00000003, -4.00000001, 1 are exactly these
    // products (checked with SymPy's sqf_list on their exact rational
    // values; companion_hostile_mpmath.py cases "cluster2", "cluster3").
    // The exact split gives 1 with multiplicity k and c simple, exactly.
    let c = 1.00000001;
    let cases: [(Vec<f64>, usize); 2] = [
        (vec![-1.00000001, 3.00000002, -3.00000001, 1.0], 2),
        (vec![1.00000001, -4.00000003, 6.00000003, -4.00000001, 1.0], 3),
    ];
    for (coeffs, k) in cases {
        let p = Poly::from_ascending(coeffs);
        for method in [RootMethod::Companion, RootMethod::Auto] {
            let mut r = p.roots_exact_multiplicity(method).unwrap();
            r.sort_by(|a, b| a.value.re.total_cmp(&b.value.re));
            let got: Vec<(f64, f64, usize)> =
                r.iter().map(|r| (r.value.re, r.value.im, r.multiplicity)).collect();
            assert_eq!(got, [(1.0, 0.0, k), (c, 0.0, 1)], "{method:?}, k = {k}");
        }
        // As a float judgement the default finder groups all k + 1 roots,
        // within ε^(1/(k+1)) of the cluster (it says so in its docs).
        let r = p.roots().unwrap();
        assert_eq!((r.len(), r[0].multiplicity), (1, k + 1), "{r:?}");
        assert!((r[0].value.re - 1.0).abs() <= f64::EPSILON.powf(1.0 / (k + 1) as f64));
    }
}

#[test]
fn a_rounded_cluster_keeps_its_complex_pair() {
    // (z - 0.1)^3 (z - 0.1 - 1e-8) in doubles: 0.1 is not binary, so the
    // stored polynomial is square-free; its roots
    // (companion_hostile_mpmath.py case "cluster01") are two real roots
    // 0.1 ± 1.1e-5 and the pair 0.1000000009 ± 1.098e-5 j, each with
    // κ ≈ 3.0e12. Reading the pair as two real roots (backward error below
    // 8 ε there) would report the wrong shape of root set; the real-axis
    // test of the rule keeps it complex. Bound: the stated 8 ε κ.
    let p = Poly::from_ascending(vec![
        0.00010000001000000002,
        -0.004000000300000001,
        0.06000000300000001,
        -0.4000000100000001,
        1.0,
    ]);
    let want = [
        (0.10001098697838878, -5.293754319830545e-18, 0.0, 0.0),
        (0.1000000008892915, -6.402023450766099e-19, 1.0982865678544356e-05, 7.08197187580163e-22),
        (
            0.1000000008892915,
            -6.402023450766099e-19,
            -1.0982865678544356e-05,
            -7.08197187580163e-22,
        ),
        (0.0999890212430283, 6.574159009983765e-18, 0.0, 0.0),
    ];
    for (name, got) in all_finders(&p) {
        // The Aberth finder alone (one Newton correction per root) leaves
        // its values near the bound, 8 ε κ ≈ 5e-3 relative, far wider than
        // the cluster: the rule's count of real roots by compensated sign
        // changes, not the values, settles the shape.
        assert_eq!(shape(&got), (2, true), "{name}: {got:?}");
        let e = worst_relative_error(&got, &want);
        assert!(e <= 8.0 * 3.02e12 * f64::EPSILON, "{name}: {e:e}");
    }
}

#[test]
fn a_complex_pair_within_sqrt_eps_of_the_axis_stays_complex() {
    // (s + 1)^2 + 2^-52 = s^2 + 2 s + (1 + ε): roots -1 ± 2^-26 j exactly
    // (closed form), 1.5e-8 off the axis, κ ≈ 1.3e8. Alone and times
    // (s + 3) (root -3 exactly), so that the companion method meets the
    // pair in a dense eigenvalue solve. Bound: the stated 8 ε κ.
    let q = Poly::from_ascending(vec![1.0 + f64::EPSILON, 2.0, 1.0]);
    let h = 2f64.powi(-26);
    let kappa = (1.0 + 2.0 + 1.0) / (2.0 * h);
    for (p, real) in [(q.clone(), 0), (&q * &Poly::from_ascending(vec![3.0, 1.0]), 1)] {
        let mut want = vec![(-1.0, 0.0, h, 0.0), (-1.0, 0.0, -h, 0.0)];
        if real == 1 {
            want.push((-3.0, 0.0, 0.0, 0.0));
        }
        for (name, got) in all_finders(&p) {
            // The Aberth finder alone meets only the bound, so its pair
            // is paired within each root's own radius (from Horner's
            // running error bound), not within √ε.
            assert_eq!(shape(&got), (real, true), "{name}: {got:?}");
            let e = worst_relative_error(&got, &want);
            assert!(e <= 8.0 * kappa * f64::EPSILON, "{name}: {e:e}");
        }
    }
}

#[test]
fn roots_of_unity_up_to_degree_200() {
    // z^n - 1: roots e^{2πjk/n} (closed form), each simple with
    // κ = (1 + 1)/(1 · n) = 2/n, so both methods' bounds are below 2 ε; the
    // references' argument 2π k/n carries up to two ulps of 2π (8.9e-16)
    // and cos/sin an ulp each, so 8 ε is the test's bound. 1
    // (and -1 for even n) exactly real, the others exact conjugate pairs.
    for n in [2usize, 3, 5, 16, 63, 64, 200] {
        let mut c = vec![0.0; n + 1];
        c[0] = -1.0;
        c[n] = 1.0;
        let p = Poly::from_ascending(c);
        let want: Vec<Complex64> = (0..n)
            .map(|k| Complex64::from_polar(1.0, std::f64::consts::TAU * k as f64 / n as f64))
            .collect();
        for (name, got) in all_finders(&p) {
            assert_eq!(got.len(), n, "{name}");
            let (real, paired) = shape(&got);
            assert_eq!((real, paired), (2 - n % 2, true), "{name}, n = {n}");
            let mut used = vec![false; n];
            for w in &want {
                let (i, e) = got
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| !used[i])
                    .map(|(i, r)| (i, (r - w).norm()))
                    .min_by(|x, y| x.1.total_cmp(&y.1))
                    .unwrap();
                used[i] = true;
                assert!(e <= 8.0 * f64::EPSILON, "{name}, n = {n}: {w}: {e:e}");
            }
        }
    }
}

/// A linear congruential generator (Knuth's MMIX constants), uniform in
/// [0, 1): reproducible coefficients without a dependency.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn random_high_degree_roots_are_distinct_and_at_rounding_level() {
    // Uniform coefficients in [-1, 1): no reference roots, but the stated
    // bound is checkable directly: every root at componentwise backward
    // error below 50 ε (Poly::roots' documented constant), each found once
    // (no two within 1e-6: random roots of this degree are ~1e-3 apart).
    // Degree 1000 by the Aberth finder (exact multiplicities), degree 300
    // by the O(n³) companion finder (about a second in the test profile).
    for (n, method) in [(1000usize, RootMethod::Auto), (300, RootMethod::Companion)] {
        let mut rng = Lcg(n as u64);
        let c: Vec<f64> = (0..=n).map(|_| 2.0 * rng.next() - 1.0).collect();
        let a: Vec<Complex64> = c.iter().map(|&x| Complex64::new(x, 0.0)).collect();
        let r = Poly::from_ascending(c).roots_exact_multiplicity(method).unwrap();
        assert!(r.iter().all(|r| r.multiplicity == 1), "{method:?}");
        let mut z: Vec<Complex64> = r.iter().map(|r| r.value).collect();
        assert_eq!(z.len(), n);
        assert!(shape(&z).1, "{method:?}: a root without its exact conjugate");
        z.sort_by(|x, y| x.re.total_cmp(&y.re));
        for (i, x) in z.iter().enumerate() {
            assert!(backward_error(&a, *x) <= 50.0 * f64::EPSILON, "{method:?}: {x}");
            for y in z[i + 1..].iter().take_while(|y| y.re - x.re < 1e-6) {
                assert!((x - y).norm() > 1e-6, "{method:?}: {x} twice");
            }
        }
    }
}

#[test]
fn zero_end_coefficients() {
    // 0 + 0 z + 2 z^2 - 3 z^3 + z^4 (+ 0 z^5 + 0 z^6, trimmed) =
    // z^2 (z - 1)(z - 2): two roots at exactly 0, then 1 and 2 exactly.
    let p = Poly::from_ascending(vec![0.0, 0.0, 2.0, -3.0, 1.0, 0.0, 0.0]);
    assert_eq!(p.degree(), Some(4));
    let r = p.companion_roots().unwrap();
    assert_eq!(r[..2], [Complex64::new(0.0, 0.0); 2]);
    let mut rest: Vec<f64> = r[2..].iter().map(|x| x.re).collect();
    rest.sort_by(f64::total_cmp);
    assert_eq!(rest, [1.0, 2.0]);
    for method in [RootMethod::Companion, RootMethod::Auto] {
        let r = p.roots_exact_multiplicity(method).unwrap();
        assert_eq!((r[0].value, r[0].multiplicity), (Complex64::new(0.0, 0.0), 2));
        assert_eq!(r.len(), 3, "{r:?}");
    }
    // Only zeros: the zero polynomial is an error, not a list of roots.
    let zero = Poly::from_ascending(vec![0.0, 0.0, 0.0]);
    assert_eq!(zero.companion_roots(), Err(PolyError::ConstantPolynomial));
    assert_eq!(zero.roots(), Err(PolyError::ConstantPolynomial));
}

#[test]
fn non_finite_coefficients_are_errors() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for c in [vec![bad, 1.0, 1.0], vec![1.0, bad, 1.0], vec![1.0, 1.0, bad]] {
            let p = Poly::from_ascending(c);
            assert_eq!(p.companion_roots(), Err(PolyError::NotFinite), "{p:?}");
            assert_eq!(p.roots(), Err(PolyError::NotFinite), "{p:?}");
            let companion = RootOptions { method: RootMethod::Companion, ..RootOptions::default() };
            assert_eq!(p.roots_with(&companion), Err(PolyError::NotFinite), "{p:?}");
            for method in [RootMethod::Companion, RootMethod::Auto] {
                assert_eq!(p.roots_exact_multiplicity(method), Err(PolyError::NotFinite));
            }
        }
    }
}
