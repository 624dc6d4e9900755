//! Roots at extreme scales (issue 18): coefficients from `1e-600` to
//! `1e2400`, through the float path ([`Poly::roots`] of `Poly<f64>`) and
//! the exact path (the numeric solve of an exact factor). Expected values
//! are closed forms worked in each test's comment, or the known roots the
//! property test builds its polynomials from.

use num_complex::Complex64;
use proptest::prelude::*;
use zplane_poly::{Poly, Q, Root};

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

/// Every root of `want` is matched by one computed root (multiplicities
/// expanded) to relative error `rel`, and the counts agree.
fn assert_roots(got: &[Root], want: &[Complex64], rel: f64) {
    let mut got: Vec<Complex64> =
        got.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect();
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for w in want {
        let (i, d) = got
            .iter()
            .enumerate()
            .map(|(i, g)| (i, (g - w).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(d <= rel * w.norm(), "{w} vs {}: {d}", got[i]);
        got.remove(i);
    }
}

/// `r (-1/2 ± j sqrt(3)/2)`: the roots of `z^2 + r z + r^2`.
fn third_roots(r: f64) -> Vec<Complex64> {
    let h = 3f64.sqrt() / 2.0;
    vec![Complex64::new(-0.5 * r, h * r), Complex64::new(-0.5 * r, -h * r)]
}

#[test]
fn quadratics_at_1e_pm_100_and_1e200() {
    // z^2 + r z + r^2 = r^2 ((z/r)^2 + z/r + 1): roots r e^{±2πj/3}.
    for r in [1e-100, 1e100] {
        let p = Poly::from_descending([1.0, r, r * r]);
        assert_roots(&p.roots().unwrap(), &third_roots(r), 4e-16);
    }
    for (text, r) in [
        ("z^2 + 1e-100z + 1e-200", 1e-100),
        ("z^2 + 1e100z + 1e200", 1e100),
        ("z^2 + 1e200z + 1e400", 1e200),
    ] {
        assert_roots(&q(text).roots().unwrap(), &third_roots(r), 4e-16);
    }
}

#[test]
fn cubics_at_1e_pm_300() {
    // z^3 + c^3 = (z + c)(z^2 - c z + c^2): roots -c and c e^{±πj/3};
    // z^3 - c^3: c and c e^{±2πj/3}.
    let h = 3f64.sqrt() / 2.0;
    for c in [1e-100, 1e100] {
        let plus = [
            Complex64::new(-c, 0.0),
            Complex64::new(0.5 * c, h * c),
            Complex64::new(0.5 * c, -h * c),
        ];
        let mut minus = third_roots(c);
        minus.push(Complex64::new(c, 0.0));
        let c3 = c * c * c;
        assert_roots(&Poly::from_descending([1.0, 0.0, 0.0, c3]).roots().unwrap(), &plus, 4e-16);
        assert_roots(&Poly::from_descending([1.0, 0.0, 0.0, -c3]).roots().unwrap(), &minus, 4e-16);
    }
    let plus = [1e-100, 1e100].map(|c| {
        vec![
            Complex64::new(-c, 0.0),
            Complex64::new(0.5 * c, h * c),
            Complex64::new(0.5 * c, -h * c),
        ]
    });
    assert_roots(&q("z^3 + 1e-300").roots().unwrap(), &plus[0], 4e-16);
    assert_roots(&q("z^3 + 1e300").roots().unwrap(), &plus[1], 4e-16);
}

#[test]
fn quartic_with_roots_450_decades_apart() {
    // z^4 + 1e300 z^2 + 1e-300: with y = z^2, y = -1e300 (1 + O(1e-600)) and
    // y = -1e-600 (1 + O(1e-600)), so z = ±1e150 j and z = ±1e-300 j: four
    // roots (the float path listed three).
    let want = [1e150, -1e150, 1e-300, -1e-300].map(|y| Complex64::new(0.0, y));
    assert_roots(&q("z^4 + 1e300z^2 + 1e-300").roots().unwrap(), &want, 4e-16);
    let p = Poly::from_descending([1.0, 0.0, 1e300, 0.0, 1e-300]);
    assert_roots(&p.roots().unwrap(), &want, 4e-16);
}

/// The condition number `Σ|a_k||r|^k / (|r||p'(r)|)` of a simple root.
fn condition(a: &[f64], r: Complex64) -> f64 {
    let (mut s, mut d) = (0.0, Complex64::new(0.0, 0.0));
    for (k, &c) in a.iter().enumerate() {
        s += c.abs() * r.norm().powi(k as i32);
        if k > 0 {
            d += c * k as f64 * r.powi(k as i32 - 1);
        }
    }
    s / (r.norm() * d.norm())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Products of quadratics `z^2 - 2 S u z + S^2 (u^2 + v^2)` with complex
    /// roots `S (u ± j v)` (irreducible over Q, so the exact path solves them
    /// numerically), `S = 10^e`, `|e|` from 100 to 300: the roots agree with
    /// the known ones to `16 n ε κ`, `κ` the condition number of the root in
    /// the unscaled polynomial (scaling leaves it unchanged).
    #[test]
    fn known_roots_scaled_by_1e_pm_100_to_300(
        pairs in prop::collection::vec((1i64..20, 1i64..20), 1..4),
        e in 100i32..=300,
        neg in any::<bool>(),
    ) {
        let e = if neg { -e } else { e };
        let scale = if e >= 0 {
            Q::from_integer(zplane_poly::BigInt::from(10).pow(e as u32))
        } else {
            Q::new(1.into(), zplane_poly::BigInt::from(10).pow((-e) as u32))
        };
        let mut p: Poly<Q> = Poly::one();
        let mut unscaled: Poly<Q> = Poly::one();
        let mut want = Vec::new();
        for (i, &(u, v)) in pairs.iter().enumerate() {
            // Distinct pairs: u = u + 20 i keeps them apart.
            let u = Q::new((u + 20 * i as i64).into(), 8.into());
            let v = Q::new(v.into(), 8.into());
            let f = |s: &Q| {
                Poly::from_descending([
                    Q::from_integer(1.into()),
                    -Q::from_integer(2.into()) * &u * s,
                    s * s * (&u * &u + &v * &v),
                ])
            };
            p = &p * &f(&scale);
            unscaled = &unscaled * &f(&Q::from_integer(1.into()));
            let (uf, vf) = (zplane_poly::coeff::q_to_f64(&u), zplane_poly::coeff::q_to_f64(&v));
            want.push(Complex64::new(uf, vf));
            want.push(Complex64::new(uf, -vf));
        }
        let n = want.len();
        let a: Vec<f64> = unscaled.coeffs().iter().map(zplane_poly::coeff::q_to_f64).collect();
        let kappa = want.iter().map(|&r| condition(&a, r)).fold(1.0, f64::max);
        let tol = 16.0 * n as f64 * f64::EPSILON * kappa;
        let s = 10f64.powi(e);
        let scaled: Vec<Complex64> = want.iter().map(|w| w * s).collect();
        // The exact path: one square-free factor without rational roots.
        let got = p.roots().unwrap();
        let all: Vec<Complex64> = got.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect();
        prop_assert_eq!(all.len(), n);
        for w in &scaled {
            let d = all.iter().map(|g| (g - w).norm()).fold(f64::INFINITY, f64::min);
            prop_assert!(d <= tol * w.norm(), "{} : {} > {}", w, d / w.norm(), tol);
        }
        // The float path where the coefficients are representable.
        if e.unsigned_abs() as usize * n <= 300 {
            let pf = p.map(zplane_poly::coeff::q_to_f64);
            let got = pf.roots().unwrap();
            let all: Vec<Complex64> = got.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect();
            prop_assert_eq!(all.len(), n);
            for w in &scaled {
                let d = all.iter().map(|g| (g - w).norm()).fold(f64::INFINITY, f64::min);
                prop_assert!(d <= tol * w.norm(), "f64 {} : {} > {}", w, d / w.norm(), tol);
            }
        }
    }
}
