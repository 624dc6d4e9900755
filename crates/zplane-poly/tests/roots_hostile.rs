//! The companion and Aberth root finders on hostile input: coefficients near
//! the ends of the `f64` range, tight clusters, roots on the unit circle,
//! high degree, a subnormal root, zero end coefficients and non-finite
//! coefficients. Each case gives the right roots within the finder's stated
//! bound, or a clear error. Reference roots come from
//! `benches/peers/companion_hostile_mpmath.py` (60-digit mpmath, printed as
//! a double pair `hi + lo`, with each root's condition number `κ`) or from
//! closed forms worked in the comments. The `shape_` tests check which
//! roots are real on clusters at the real axis against the exact count of
//! real roots and 60-digit roots of `benches/peers/aberth_shape_mpmath.py`.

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

/// A reference root `(re_hi, re_lo, im_hi, im_lo, κ)` of
/// `benches/peers/aberth_shape_mpmath.py`.
type Ref5 = (f64, f64, f64, f64, f64);

/// The schoolbook product of ascending coefficient lists in doubles, in the
/// order `aberth_shape_mpmath.py` sums it (so the binary coefficients are
/// the script's).
fn pmul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// The product of the factors, from 1 ([`pmul`] in order).
fn prod(fs: &[Vec<f64>]) -> Vec<f64> {
    fs.iter().fold(vec![1.0], |p, f| pmul(&p, f))
}

/// `z - x`.
fn lin(x: f64) -> Vec<f64> {
    vec![-x, 1.0]
}

/// `(z - x)^2 + b^2`, rounded as the script rounds it.
fn quad(x: f64, b: f64) -> Vec<f64> {
    vec![x * x + b * b, -2.0 * x, 1.0]
}

/// Every finder of [`all_finders`] on `coeffs` (ascending) gives `real`
/// exactly real roots and exact conjugates for the others (the script's
/// exact count: SymPy's Sturm count on the binary values), and each root
/// within the stated `8 ε κ` of its reference (matched to the nearest
/// computed root not yet used).
fn check_shape(name: &str, coeffs: Vec<f64>, real: usize, want: &[Ref5]) {
    let p = Poly::from_ascending(coeffs);
    for (finder, got) in all_finders(&p) {
        assert_eq!(shape(&got), (real, true), "{name}, {finder}: {got:?}");
        assert_eq!(got.len(), want.len(), "{name}, {finder}");
        let mut used = vec![false; got.len()];
        for &(rh, rl, ih, il, kappa) in want {
            let (i, e) = got
                .iter()
                .enumerate()
                .filter(|&(i, _)| !used[i])
                .map(|(i, r)| (i, Complex64::new((r.re - rh) - rl, (r.im - ih) - il).norm()))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .unwrap();
            used[i] = true;
            let e = e / Complex64::new(rh, ih).norm();
            assert!(e <= 8.0 * kappa * f64::EPSILON, "{name}, {finder}: {e:e} at {rh}");
        }
    }
}

#[test]
fn shape_of_close_real_roots_and_near_real_pairs() {
    // Rounded clusters of width 1e-9 to 1e-4 at the axis
    // (aberth_shape_mpmath.py). Before each root's radius came from its
    // error bound, the Aberth finder with grouping off (one Newton
    // correction per root, values only within 8 ε κ, wider than the
    // cluster) reported: for "triple1" two real roots and an unpaired
    // complex one (want one real and a pair); for "realpair" two complex
    // roots without partners (want two real roots and a pair); for
    // "cube01" three real roots (want one and a pair); and the companion
    // finder for "square01" two real roots (want a pair 9.1e-10 off the
    // axis). "double07" (two real roots 3e-9 apart) is right either way;
    // it caught a rule that sampled the sign of p only at the values.
    check_shape("double07", prod(&[lin(-0.7), lin(-0.7)]), 2, DOUBLE07);
    check_shape("square01", prod(&[lin(0.1), lin(0.1)]), 0, SQUARE01);
    check_shape("triple1", vec![-1.0 + 1e-16, 3.0, -3.0, 1.0], 1, TRIPLE1);
    check_shape("cube01", prod(&[lin(0.1), lin(0.1), lin(0.1)]), 1, CUBE01);
    let realpair = prod(&[lin(1.0), lin(1.0 + 1e-6), quad(1.0, 1e-4)]);
    check_shape("realpair", realpair, 2, REALPAIR);
    // ((z - 0.1)^2 + 1e-12)((z - 0.1001)^2 + 1e-12): rounding makes all
    // four roots real; the companion finder gave two pairs.
    let twopairs = prod(&[quad(0.1, 1e-6), quad(0.1 + 1e-4, 1e-6)]);
    check_shape("twopairs01", twopairs, 4, TWOPAIRS01);
    // (z - 1)^7 + 1e-14: one real root and three pairs on a circle of
    // radius 1e-2 (Aberth gave five real roots).
    let mut seventh = prod(&vec![lin(1.0); 7]);
    seventh[0] += 1e-14;
    check_shape("seventh", seventh, 1, SEVENTH);
}

#[test]
fn shape_of_clusters_scaled_by_1e_pm_300() {
    // The cases above with every coefficient times 1e-300 or 1e300 (each
    // rounded once, so the roots move; aberth_shape_mpmath.py). Before:
    // Aberth two real roots and a lone complex one for "triple1e-300",
    // four real roots for "realpair1e300" (the companion finder none).
    let triple: Vec<f64> = [-1.0 + 1e-16, 3.0, -3.0, 1.0].iter().map(|x| x * 1e-300).collect();
    check_shape("triple1e-300", triple, 1, TRIPLE1EM300);
    let realpair: Vec<f64> =
        prod(&[lin(1.0), lin(1.0 + 1e-6), quad(1.0, 1e-4)]).iter().map(|x| x * 1e300).collect();
    check_shape("realpair1e300", realpair, 2, REALPAIR1E300);
}

#[test]
fn shape_of_wilkinson_like_polynomials() {
    // prod (z - j/10), j = 1..20, in doubles: twenty real roots, κ up to
    // 5e13 (Aberth gave nineteen and a lone complex root). Wilkinson's
    // prod (z - j) with 2^-23 taken from the z^19 coefficient: ten real
    // roots and five pairs (Aberth left pairs without partners).
    let w10 = prod(&(1..=20).map(|j| lin(f64::from(j) / 10.0)).collect::<Vec<_>>());
    check_shape("wilkinson10", w10, 20, WILKINSON10);
    let mut w = prod(&(1..=20).map(|j| lin(f64::from(j))).collect::<Vec<_>>());
    w[19] -= 2f64.powi(-23);
    check_shape("wilkinson_pert", w, 10, WILKINSON_PERT);
}

/// `double07` of `aberth_shape_mpmath.py`.
const DOUBLE07: &[Ref5] = &[
    (-0.6999999985098838, -2.220445983075864e-17, 0.0, 0.0, 9.395e+08),
    (-0.7000000014901161, 2.220445983075864e-17, 0.0, 0.0, 9.395e+08),
];

/// `triple1` of `aberth_shape_mpmath.py`.
const TRIPLE1: &[Ref5] = &[
    (
        1.000002403108692,
        -7.084800268977664e-17,
        4.162306350600133e-06,
        2.0180902033313726e-22,
        1.154e+11,
    ),
    (
        1.000002403108692,
        -7.084800268977664e-17,
        -4.162306350600133e-06,
        -2.0180902033313726e-22,
        1.154e+11,
    ),
    (0.999995193782616, 3.067370291703763e-17, 0.0, 0.0, 1.154e+11),
];

/// `triple1e-300` of `aberth_shape_mpmath.py`.
const TRIPLE1EM300: &[Ref5] = &[
    (
        1.0000027467279644,
        1.0532717482262134e-16,
        4.75745496576703e-06,
        3.273808604577179e-22,
        8.836e+10,
    ),
    (
        1.0000027467279644,
        1.0532717482262134e-16,
        -4.75745496576703e-06,
        -3.273808604577179e-22,
        8.836e+10,
    ),
    (0.9999945065440712, -4.48734284760808e-17, 0.0, 0.0, 8.836e+10),
];

/// `realpair` of `aberth_shape_mpmath.py`.
const REALPAIR: &[Ref5] = &[
    (1.0000009769984632, -7.80765714180126e-17, 0.0, 0.0, 1.638e+15),
    (
        1.0000000115007686,
        -7.198401675350935e-17,
        9.999988667239248e-05,
        -2.8801847550987183e-22,
        8.000e+12,
    ),
    (
        1.0000000115007686,
        -7.198401675350935e-17,
        -9.999988667239248e-05,
        2.8801847550987183e-22,
        8.000e+12,
    ),
    (1.0, 0.0, 0.0, 0.0, 1.638e+15),
];

/// `realpair1e300` of `aberth_shape_mpmath.py`.
const REALPAIR1E300: &[Ref5] = &[
    (1.0001413608688599, 9.452733694959589e-17, 0.0, 0.0, 1.138e+12),
    (
        1.000000192694966,
        -5.803022578410259e-18,
        0.000172903843209671,
        -9.727764386211764e-21,
        9.292e+11,
    ),
    (
        1.000000192694966,
        -5.803022578410259e-18,
        -0.000172903843209671,
        9.727764386211764e-21,
        9.292e+11,
    ),
    (0.9998592537412082, 2.5675445977001973e-19, 0.0, 0.0, 1.140e+12),
];

/// `twopairs01` of `aberth_shape_mpmath.py`.
const TWOPAIRS01: &[Ref5] = &[
    (0.10010059341626959, -4.5966996860499185e-18, 0.0, 0.0, 1.305e+12),
    (0.1000993791829866, -3.493002011023791e-18, 0.0, 0.0, 1.337e+12),
    (0.10000062288026362, 1.3267808905581914e-18, 0.0, 0.0, 1.332e+12),
    (0.09999940452048019, 6.7629208065155174e-18, 0.0, 0.0, 1.299e+12),
];

/// `cube01` of `aberth_shape_mpmath.py`.
const CUBE01: &[Ref5] = &[
    (0.10000046242052682, 6.617119929521335e-18, 0.0, 0.0, 1.247e+11),
    (
        0.09999976878973661,
        -3.3085599647606675e-18,
        4.0046411149985205e-07,
        -8.58615779471091e-24,
        1.247e+11,
    ),
    (
        0.09999976878973661,
        -3.3085599647606675e-18,
        -4.0046411149985205e-07,
        8.58615779471091e-24,
        1.247e+11,
    ),
];

/// `seventh` of `aberth_shape_mpmath.py`.
const SEVENTH: &[Ref5] = &[
    (
        1.0090086595772423,
        1.9095197726304386e-17,
        0.004338341801877255,
        -3.6440930923736773e-19,
        1.871e+13,
    ),
    (
        1.0090086595772423,
        1.9095197726304386e-17,
        -0.004338341801877255,
        3.6440930923736773e-19,
        1.871e+13,
    ),
    (
        1.002224955172413,
        -7.736375503785306e-17,
        0.009748165542773074,
        3.617698218769725e-19,
        1.840e+13,
    ),
    (
        1.002224955172413,
        -7.736375503785306e-17,
        -0.009748165542773074,
        -3.617698218769725e-19,
        1.840e+13,
    ),
    (
        0.9937658141419422,
        1.8818959624049988e-17,
        0.007817421803622182,
        -7.53426360391748e-19,
        1.802e+13,
    ),
    (
        0.9937658141419422,
        1.8818959624049988e-17,
        -0.007817421803622182,
        7.53426360391748e-19,
        1.802e+13,
    ),
    (0.9900011422168052, -3.2123107087518284e-17, 0.0, 0.0, 1.785e+13),
];

/// `wilkinson10` of `aberth_shape_mpmath.py`.
const WILKINSON10: &[Ref5] = &[
    (1.9999982551533164, -9.957737924773801e-17, 0.0, 0.0, 1.379e+11),
    (1.9000169081553748, -1.0063564185684332e-16, 0.0, 0.0, 1.378e+12),
    (1.7999265016088732, -6.107270714595276e-17, 0.0, 0.0, 6.391e+12),
    (1.7001894327678548, -9.475536692883452e-17, 0.0, 0.0, 1.808e+13),
    (1.5996721672463134, 1.0988938260453343e-16, 0.0, 0.0, 3.551e+13),
    (1.5004045941538673, -4.651024698519303e-17, 0.0, 0.0, 5.030e+13),
    (1.399620448968969, 6.962169954825809e-17, 0.0, 0.0, 5.391e+13),
    (1.3002891675464934, -4.5435238283022434e-17, 0.0, 0.0, 4.452e+13),
    (1.1998101867770237, 1.4008951714447836e-17, 0.0, 0.0, 2.839e+13),
    (1.1001111033972888, 8.137164173099003e-17, 0.0, 0.0, 1.424e+13),
    (0.9999443142043082, 2.2293610441155773e-17, 0.0, 0.0, 5.545e+12),
    (0.900022472366974, -4.483288168013958e-17, 0.0, 0.0, 1.683e+12),
    (0.7999931512126414, 7.845642184830699e-18, 0.0, 0.0, 3.914e+11),
    (0.7000015004976355, 3.079140183903081e-17, 0.0, 0.0, 6.884e+10),
    (0.5999997757724548, 5.3622221297857316e-17, 0.0, 0.0, 8.924e+09),
    (0.5000000212742126, 1.6718402121086206e-17, 0.0, 0.0, 8.237e+08),
    (0.39999999887154697, 4.0015719616906035e-18, 0.0, 0.0, 5.148e+07),
    (0.3000000000248976, 4.12325158890215e-18, 0.0, 0.0, 2.019e+06),
    (0.19999999999995013, -6.278507907213005e-18, 0.0, 0.0, 4.389e+04),
    (0.10000000000000053, 1.543466155266969e-18, 0.0, 0.0, 4.200e+02),
];

/// `wilkinson_pert` of `aberth_shape_mpmath.py`.
const WILKINSON_PERT: &[Ref5] = &[
    (20.846908110276342, 1.2935194003885273e-15, 0.0, 0.0, 6.971e+09),
    (
        19.502439424895027,
        -1.3203182655951315e-15,
        1.940330341242062,
        3.805513639711234e-17,
        1.380e+10,
    ),
    (
        19.502439424895027,
        -1.3203182655951315e-15,
        -1.940330341242062,
        -3.805513639711234e-17,
        1.380e+10,
    ),
    (
        16.730737595188153,
        -1.2088022852530874e-16,
        2.812624817633834,
        -1.4094074880240876e-16,
        3.768e+10,
    ),
    (
        16.730737595188153,
        -1.2088022852530874e-16,
        -2.812624817633834,
        1.4094074880240876e-16,
        3.768e+10,
    ),
    (
        13.99235922178327,
        4.621987380170572e-16,
        2.5188296801086154,
        6.261727022751045e-17,
        1.235e+11,
    ),
    (
        13.99235922178327,
        4.621987380170572e-16,
        -2.5188296801086154,
        -6.261727022751045e-17,
        1.235e+11,
    ),
    (
        11.79364186142253,
        6.284370322147411e-17,
        1.6523325483758218,
        5.024182802631172e-18,
        4.412e+11,
    ),
    (
        11.79364186142253,
        6.284370322147411e-17,
        -1.6523325483758218,
        -5.024182802631172e-18,
        4.412e+11,
    ),
    (
        10.09527707102379,
        5.072880993405478e-17,
        0.6435510980612104,
        -1.1462382061734334e-17,
        1.559e+12,
    ),
    (
        10.09527707102379,
        5.072880993405478e-17,
        -0.6435510980612104,
        1.1462382061734334e-17,
        1.559e+12,
    ),
    (8.917190765523307, 4.167939388019538e-16, 0.0, 0.0, 1.291e+12),
    (8.007291020760658, 7.767450697644556e-16, 0.0, 0.0, 4.047e+11),
    (6.9996923453892235, -1.0206782338426357e-16, 0.0, 0.0, 6.873e+10),
    (6.000007662842583, -1.5044099727006773e-16, 0.0, 0.0, 8.924e+09),
    (4.999999862678147, 1.1668826006391168e-16, 0.0, 0.0, 8.237e+08),
    (4.000000003132278, -1.3420041308492973e-16, 0.0, 0.0, 5.148e+07),
    (2.9999999999828018, -2.1766556397615994e-16, 0.0, 0.0, 2.019e+06),
    (1.9999999999984006, -9.74229480520545e-18, 0.0, 0.0, 4.389e+04),
    (1.0000000000000098, -3.6730485677482146e-17, 0.0, 0.0, 4.200e+02),
];

/// `square01` of `aberth_shape_mpmath.py`.
const SQUARE01: &[Ref5] = &[
    (0.1, 0.0, 9.125060374972142e-10, 2.2543476583110174e-26, 2.192e+08),
    (0.1, 0.0, -9.125060374972142e-10, -2.2543476583110174e-26, 2.192e+08),
];
