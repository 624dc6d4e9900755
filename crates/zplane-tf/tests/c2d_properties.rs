//! Properties of the conversions: the ZOH equivalent is step invariant (also
//! with dead time), d2c inverts c2d, prewarped Tustin matches the frequency
//! response at the prewarping frequency, matched keeps the DC gain, and a
//! degree-30 conversion keeps exact poles and DC gain.

use num_complex::Complex64;
use zplane_poly::Poly;
use zplane_tf::c2d::{C2dMethod, C2dOptions, StateSpace, Zpk, c2d_parts, c2d_zpk, d2c_parts};

fn opts(method: C2dMethod) -> C2dOptions {
    C2dOptions { method, ..Default::default() }
}

/// The continuous unit-step response at the given times by classical RK4 on
/// the companion realization with step `h` (independent of the matrix
/// exponential); the input is 1 for t ≥ 0.
fn step_rk4(num: &Poly<f64>, den: &Poly<f64>, times: &[f64], h: f64) -> Vec<f64> {
    let ss = StateSpace::from_tf(num, den).unwrap();
    let n = ss.a.nrows();
    let f = |x: &[f64]| -> Vec<f64> {
        (0..n).map(|i| (0..n).map(|j| ss.a[(i, j)] * x[j]).sum::<f64>() + ss.b[(i, 0)]).collect()
    };
    let mut x = vec![0.0; n];
    let mut t = 0.0;
    let mut out = Vec::new();
    for &target in times {
        if target < 0.0 {
            out.push(0.0);
            continue;
        }
        while t < target - 1e-12 {
            let dt = h.min(target - t);
            let k1 = f(&x);
            let x2: Vec<f64> = (0..n).map(|i| x[i] + 0.5 * dt * k1[i]).collect();
            let k2 = f(&x2);
            let x3: Vec<f64> = (0..n).map(|i| x[i] + 0.5 * dt * k2[i]).collect();
            let k3 = f(&x3);
            let x4: Vec<f64> = (0..n).map(|i| x[i] + dt * k3[i]).collect();
            let k4 = f(&x4);
            for i in 0..n {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            t += dt;
        }
        out.push((0..n).map(|j| ss.c[(0, j)] * x[j]).sum::<f64>() + ss.d);
    }
    out
}

/// The discrete unit-step response y(0..n) of num/den (monic den).
fn step_discrete(num: &Poly<f64>, den: &Poly<f64>, n: usize) -> Vec<f64> {
    let nd = den.degree().unwrap();
    let a = den.coeffs();
    let mut y = vec![0.0; n];
    for k in 0..n {
        let mut acc = 0.0;
        #[allow(clippy::needless_range_loop)] // j indexes both num and den coefficients
        for j in 0..=nd {
            let idx = k as isize - nd as isize + j as isize;
            if idx >= 0 {
                acc += num.coeff(j);
                if j < nd {
                    acc -= a[j] * y[idx as usize];
                }
            }
        }
        y[k] = acc;
    }
    y
}

const PLANTS: [(&[f64], &[f64]); 6] = [
    (&[1.0], &[1.0, 1.0]),
    (&[1.0, 3.0], &[1.0, 0.4, 4.0]),
    (&[2.0], &[2.0, 1.0, 0.0]),
    (&[1.0], &[1.0, 3.0, 3.0, 1.0]),
    (&[1.0, 2.0], &[1.0, 1.0]),
    (&[-1.0, 1.0], &[1.0, 2.0, 1.0]),
];

#[test]
fn zoh_is_step_invariant_with_and_without_dead_time() {
    // y_d(k) = y(kT - θ): the continuous step response at the sampling instants.
    let t = 0.1;
    for (nd, dd) in PLANTS {
        let (num, den) = (Poly::from_descending(nd.to_vec()), Poly::from_descending(dd.to_vec()));
        for delay in [0.0, 0.2, 0.05, 0.27] {
            let o = C2dOptions { delay, ..Default::default() };
            let (zn, zd) = c2d_parts(&num, &den, t, &o).unwrap();
            let yd = step_discrete(&zn, &zd, 40);
            let times: Vec<f64> = (0..40).map(|k| k as f64 * t - delay).collect();
            let yc = step_rk4(&num, &den, &times, 1e-4);
            for k in 0..40 {
                // RK4 with h = 1e-4 is accurate to ~1e-12 here.
                assert!(
                    (yd[k] - yc[k]).abs() < 1e-9,
                    "{nd:?}/{dd:?} θ = {delay}: y({k}) = {} vs {}",
                    yd[k],
                    yc[k]
                );
            }
        }
    }
}

#[test]
fn d2c_inverts_c2d_for_zoh_and_tustin() {
    for (nd, dd) in PLANTS {
        // The triple pole (plant 3) has rounded discrete coefficients whose
        // computed roots split by about ε^(1/3); d2c groups them as one
        // verified triple root (refined centroid), so it comes back to
        // rounding level like the others.
        let tol = 1e-9;
        let (num, den) = (Poly::from_descending(nd.to_vec()), Poly::from_descending(dd.to_vec()));
        let lc = den.leading_coeff();
        let (num, den) = (num.scale(&(1.0 / lc)), den.monic());
        for m in [C2dMethod::Zoh, C2dMethod::Tustin] {
            let (zn, zd) = c2d_parts(&num, &den, 0.1, &opts(m)).unwrap();
            let (sn, sd) = d2c_parts(&zn, &zd, 0.1, &opts(m)).unwrap();
            for k in 0..=den.degree().unwrap() {
                assert!((sd.coeff(k) - den.coeff(k)).abs() < tol, "{m} {dd:?}: {sd:?}");
                assert!((sn.coeff(k) - num.coeff(k)).abs() < tol, "{m} {nd:?}/{dd:?}: {sn:?}");
            }
        }
    }
}

#[test]
fn d2c_rejects_poles_without_a_continuous_preimage() {
    use zplane_tf::c2d::C2dError;
    let e = d2c_parts(
        &Poly::constant(1.0),
        &Poly::from_descending([1.0, 0.5]),
        0.1,
        &opts(C2dMethod::Zoh),
    )
    .unwrap_err();
    assert!(matches!(e, C2dError::NoContinuousEquivalent { .. }), "{e:?}");
    let e = d2c_parts(
        &Poly::constant(1.0),
        &Poly::from_descending([1.0, 1.0]),
        0.1,
        &opts(C2dMethod::Tustin),
    )
    .unwrap_err();
    assert!(matches!(e, C2dError::NoContinuousEquivalent { .. }), "{e:?}");
}

#[test]
fn prewarped_tustin_matches_at_the_prewarping_frequency() {
    let (num, den) = (Poly::from_descending([1.0, 3.0]), Poly::from_descending([1.0, 0.4, 4.0]));
    let (t, w) = (0.1, 2.0);
    let o = C2dOptions { method: C2dMethod::Tustin, prewarp: Some(w), ..Default::default() };
    let (zn, zd) = c2d_parts(&num, &den, t, &o).unwrap();
    let z = Complex64::from_polar(1.0, w * t);
    let gd = zn.eval_complex(z) / zd.eval_complex(z);
    let s = Complex64::new(0.0, w);
    let gc = num.eval_complex(s) / den.eval_complex(s);
    assert!((gd - gc).norm() < 1e-12 * gc.norm(), "{gd} vs {gc}");
}

#[test]
fn matched_maps_poles_and_keeps_dc_gain() {
    // (s + 3)/(s^2 + 0.4 s + 4): G(0) = 0.75; poles e^{pT}; one zero e^{-3T}
    // and r - 1 = 0 zeros at -1.
    let (num, den) = (Poly::from_descending([1.0, 3.0]), Poly::from_descending([1.0, 0.4, 4.0]));
    let (zn, zd) = c2d_parts(&num, &den, 0.1, &opts(C2dMethod::Matched)).unwrap();
    assert!((zn.eval(&1.0) / zd.eval(&1.0) - 0.75).abs() < 1e-12);
    assert!((-zn.coeff(0) / zn.coeff(1) - (-0.3f64).exp()).abs() < 1e-15);
    // 1/(s(s+1)^2): integrator; low-frequency gain lim s G = 1 ↔ lim ((z-1)/T) G(z) = 1,
    // and r - 1 = 2 zeros at z = -1.
    let (zn, zd) = c2d_parts(
        &Poly::constant(1.0),
        &Poly::from_descending([1.0, 2.0, 1.0, 0.0]),
        0.1,
        &opts(C2dMethod::Matched),
    )
    .unwrap();
    assert_eq!(zn.degree(), Some(2));
    assert!(zn.eval(&-1.0).abs() < 1e-15);
    let (q, _) = zd.div_rem(&Poly::from_descending([1.0, -1.0])).unwrap();
    assert!((zn.eval(&1.0) / q.eval(&1.0) / 0.1 - 1.0).abs() < 1e-12);
}

#[test]
fn degree_30_keeps_exact_poles_and_dc_gain() {
    // 15 pairs ω_k (-ζ ± j sqrt(1 - ζ^2)), ω_k = k, ζ = 0.3, gain making G(0) = 1;
    // T = 0.01. Acceptance: pole errors below 1e-12, DC-gain error below 1e-10.
    let zeta: f64 = 0.3;
    let mut poles = Vec::new();
    for k in 1..=15 {
        let w = k as f64;
        let p = Complex64::new(-zeta * w, w * (1.0 - zeta * zeta).sqrt());
        poles.push(p);
        poles.push(p.conj());
    }
    let gain = poles.iter().fold(Complex64::new(1.0, 0.0), |a, p| a * (-p)).re;
    let g = Zpk::new(vec![], poles.clone(), gain);
    let t = 0.01;
    for m in [C2dMethod::Zoh, C2dMethod::Foh] {
        let gz = c2d_zpk(&g, t, &opts(m)).unwrap();
        let mut worst: f64 = 0.0;
        for p in &poles {
            let want = (p * t).exp();
            let err = gz.poles.iter().map(|q| (q - want).norm()).fold(f64::INFINITY, f64::min);
            worst = worst.max(err);
        }
        assert!(worst < 1e-12, "{m}: pole error {worst:e}");
        let dc = gz.eval(Complex64::new(1.0, 0.0));
        assert!((dc.re - 1.0).abs() < 1e-10 && dc.im.abs() < 1e-10, "{m}: DC gain {dc}");
        assert_eq!(gz.poles.len(), 30);
    }
}

/// The bench system of order `n` (`benches/c2d.rs`): pole pairs
/// `k(-0.3 ± j sqrt(0.91))`, `k = 1 … n/2`, no zeros, `G(0) = 1`.
fn bench_system(n: usize) -> Zpk {
    let mut poles = Vec::new();
    for k in 1..=n / 2 {
        let w = k as f64;
        let p = Complex64::new(-0.3 * w, w * 0.91f64.sqrt());
        poles.push(p);
        poles.push(p.conj());
    }
    let gain = poles.iter().fold(Complex64::new(1.0, 0.0), |a, p| a * (-p)).re;
    Zpk::new(vec![], poles, gain)
}

#[test]
fn sampling_zeros_at_a_short_sample_period() {
    // The zoh zeros of the order-6, 10 and 30 bench systems at T = 0.01,
    // from the 250-digit residue sum of benches/peers/c2d_zeros_mpmath.py
    // (run with 6, 10 and 30). The double-precision partial-fraction sum
    // cancels to ~eps/prod|p T| (4e-11 at order 6, 1e-16 at order 10) and
    // gave zeros wrong by 2 % (order 6) or complex noise (order 10); a
    // numerator read on a circle keeps only the middle zeros at order 30
    // (its coefficients span 1e-69 to 1e-37, the zeros -1e9 to -1e-9). The
    // chain route (c2d/chain.rs) has every coefficient to relative accuracy.
    let cases: [(usize, &[f64], f64); 3] = [
        (
            6,
            &[
                -50.952837425547806,
                -4.518431020728047,
                -0.9948702501738161,
                -0.21905102915002958,
                -0.019425161749275378,
            ],
            1e-12,
        ),
        (
            10,
            &[
                -955.8992351150583,
                -37.23040285708038,
                -7.468245187999501,
                -2.4947755423045264,
                -0.9918511873273576,
                -0.394331689256646,
                -0.13172701013605093,
                -0.026423832517715393,
                -0.0010291563981501095,
            ],
            1e-12,
        ),
        (
            30,
            &[
                -1048554927.2064229,
                -181666.3393567487,
                -4715.496981205484,
                -590.1970487873042,
                -150.80436276590012,
                -56.50268471490319,
                -26.591819230371417,
                -14.477986731374203,
                -8.69135724217637,
                -5.581964516825661,
                -3.758860203819905,
                -2.616413474642336,
                -1.862528930708854,
                -1.3444798896049865,
                -0.9770334582417395,
                -0.7100107763559602,
                -0.5125276578645447,
                -0.3648510461032264,
                -0.25396143493791457,
                -0.17101685764730998,
                -0.1098348734270771,
                -0.06593577824698187,
                -0.03589898452616745,
                -0.016895125603624633,
                -0.006330183974387796,
                -0.001617456084009743,
                -0.00020244222857921726,
                -5.254763054979845e-06,
                -9.10407070986814e-10,
            ],
            // The middle zeros (-3.8 … -0.25, neighbours 1.4x apart) are
            // the ill-conditioned ones: 1.3e-7 measured there, 1e-15 at
            // both ends.
            3e-7,
        ),
    ];
    for (n, want, tol) in cases {
        let gz = c2d_zpk(&bench_system(n), 0.01, &opts(C2dMethod::Zoh)).unwrap();
        assert_eq!(gz.zeros.len(), want.len(), "order {n}");
        for w in want {
            let best =
                gz.zeros.iter().map(|z| (z - w).norm() / w.abs()).fold(f64::INFINITY, f64::min);
            assert!(best < tol, "order {n}: zero {w} off by {best:e} relative: {:?}", gz.zeros);
        }
        // The DC gain stays matched.
        assert!((gz.eval(Complex64::new(1.0, 0.0)).re - 1.0).abs() < 1e-12, "order {n}");
    }
}

#[test]
fn zoh_numerator_coefficients_have_relative_accuracy() {
    // The order-10 bench system at T = 0.01 by c2d (polynomials in and out)
    // and by c2d_zpk_parts: every numerator coefficient against the 250-digit
    // values of `benches/peers/c2d_zeros_mpmath.py 10 --coeffs` (descending;
    // they span 3.7e-23 to 5.0e-17, so a numerator accurate only to rounding
    // of its largest coefficient would get the outer ones wrong in the
    // sixth digit).
    let want = [
        3.935773537041839e-23,
        3.9540277396330697e-20,
        1.851878818269747e-18,
        1.7475099650450584e-17,
        4.989275444363334e-17,
        4.948619511630367e-17,
        1.7051376946926805e-17,
        1.777647710780467e-18,
        3.733931379449044e-20,
        3.6563706502450716e-23,
    ];
    let g = bench_system(10);
    let (num, _) = c2d_parts(&g.num(), &g.den(), 0.01, &opts(C2dMethod::Zoh)).unwrap();
    let (num2, _) = zplane_tf::c2d::c2d_zpk_parts(&g, 0.01, &opts(C2dMethod::Zoh)).unwrap();
    for (name, p) in [("c2d_parts", num), ("c2d_zpk_parts", num2)] {
        let got = p.to_descending();
        assert_eq!(got.len(), want.len(), "{name}");
        for (k, (a, w)) in got.iter().zip(&want).enumerate() {
            assert!((a - w).abs() <= 1e-13 * w, "{name} z^{}: {a:e} vs {w:e}", 9 - k);
        }
    }
}

mod chain_vs_state_space {
    //! The zoh of random factored systems (orders 1–6: real and complex
    //! poles, repeated poles, integrators, unstable and undamped poles,
    //! zeros, biproper) by the factored route (chain realization) against an
    //! independent one: a cascade of first- and second-order sections in
    //! controllable form, discretized by the matrix exponential
    //! (`c2d_ss`), evaluated on the unit circle by a dense complex solve.
    //! (The companion realization of the expanded polynomials,
    //! `c2d_via_expm`, is off by 1e-4 on some of these.)
    use super::*;
    use faer::Mat;
    use proptest::prelude::*;
    use zplane_tf::c2d::{c2d_ss, c2d_zpk_parts};

    /// Roots in groups: a real root, a conjugate pair, an integrator, a
    /// double real root.
    fn groups(max: usize) -> impl Strategy<Value = Vec<Vec<Complex64>>> {
        let one = prop_oneof![
            (-4.0f64..1.0).prop_map(|x| vec![Complex64::new(x, 0.0)]),
            ((-2.0f64..0.5), (0.2f64..3.0))
                .prop_map(|(a, b)| vec![Complex64::new(a, b), Complex64::new(a, -b)]),
            Just(vec![Complex64::new(0.0, 0.0)]),
            (-3.0f64..-0.2).prop_map(|x| vec![Complex64::new(x, 0.0); 2]),
        ];
        prop::collection::vec(one, 1..=max).prop_map(move |v| {
            let mut out = Vec::new();
            let mut n = 0;
            for g in v {
                if n + g.len() <= max {
                    n += g.len();
                    out.push(g);
                }
            }
            out
        })
    }

    /// The section polynomial of a group member: `s - r`, or the real
    /// quadratic of a pair.
    fn factor(g: &[Complex64]) -> Vec<Poly<f64>> {
        if g.len() == 2 && g[0].im != 0.0 {
            vec![Poly::from_descending([1.0, -2.0 * g[0].re, g[0].norm_sqr()])]
        } else {
            g.iter().map(|r| Poly::from_descending([1.0, -r.re])).collect()
        }
    }

    fn series(a: &StateSpace, b: &StateSpace) -> StateSpace {
        let (n1, n2) = (a.a.nrows(), b.a.nrows());
        StateSpace {
            a: Mat::from_fn(n1 + n2, n1 + n2, |i, j| match (i < n1, j < n1) {
                (true, true) => a.a[(i, j)],
                (true, false) => 0.0,
                (false, true) => b.b[(i - n1, 0)] * a.c[(0, j)],
                (false, false) => b.a[(i - n1, j - n1)],
            }),
            b: Mat::from_fn(
                n1 + n2,
                1,
                |i, _| if i < n1 { a.b[(i, 0)] } else { b.b[(i - n1, 0)] * a.d },
            ),
            c: Mat::from_fn(
                1,
                n1 + n2,
                |_, j| if j < n1 { b.d * a.c[(0, j)] } else { b.c[(0, j - n1)] },
            ),
            d: a.d * b.d,
        }
    }

    /// `C (zI - A)^{-1} B + D` by Gaussian elimination with partial pivoting.
    fn eval(ss: &StateSpace, z: Complex64) -> Complex64 {
        let n = ss.a.nrows();
        let mut m: Vec<Vec<Complex64>> = (0..n)
            .map(|i| {
                let mut row: Vec<Complex64> =
                    (0..n).map(|j| Complex64::new(-ss.a[(i, j)], 0.0)).collect();
                row[i] += z;
                row.push(Complex64::new(ss.b[(i, 0)], 0.0));
                row
            })
            .collect();
        for k in 0..n {
            let p = (k..n).max_by(|&x, &y| m[x][k].norm().total_cmp(&m[y][k].norm())).unwrap();
            m.swap(k, p);
            let (top, rest) = m.split_at_mut(k + 1);
            let pivot = &top[k];
            for row in rest {
                let f = row[k] / pivot[k];
                for (x, &v) in row[k..].iter_mut().zip(&pivot[k..]) {
                    *x -= f * v;
                }
            }
        }
        let mut x = vec![Complex64::new(0.0, 0.0); n];
        for k in (0..n).rev() {
            let s: Complex64 = (k + 1..n).map(|j| m[k][j] * x[j]).sum();
            x[k] = (m[k][n] - s) / m[k][k];
        }
        (0..n).map(|j| x[j] * ss.c[(0, j)]).sum::<Complex64>() + ss.d
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        #[test]
        fn agrees_on_the_unit_circle(
            poles in groups(6),
            zeros in groups(6),
            gain in 0.2f64..4.0,
            t in 0.05f64..0.8,
        ) {
            // Sections: the pole factors, each taking zero factors while its
            // numerator stays proper.
            let mut secs: Vec<(Poly<f64>, Poly<f64>)> =
                poles.iter().flat_map(|g| factor(g)).map(|d| (d, Poly::one())).collect();
            let npoles: usize = poles.iter().map(Vec::len).sum();
            let mut placed = Vec::new();
            for g in &zeros {
                for f in factor(g) {
                    if let Some(sec) = secs.iter_mut().find(|(d, n)| {
                        n.degree().unwrap_or(0) + f.degree().unwrap_or(0) <= d.degree().unwrap_or(0)
                    }) {
                        sec.1 = &sec.1 * &f;
                        placed.extend(g.iter().copied().take(f.degree().unwrap_or(0)));
                    }
                }
            }
            // Leave out zeros on a pole (not minimal).
            let flat: Vec<Complex64> = poles.iter().flatten().copied().collect();
            prop_assume!(placed.iter().all(|z| flat.iter().all(|p| (z - p).norm() > 1e-3)));
            let g = Zpk::new(placed, flat, gain);
            let mut ss = StateSpace { a: Mat::zeros(0, 0), b: Mat::zeros(0, 1), c: Mat::zeros(1, 0), d: gain };
            for (d, n) in &secs {
                ss = series(&ss, &StateSpace::from_tf(n, d).unwrap());
            }
            let dss = c2d_ss(&ss, t, C2dMethod::Zoh).unwrap();
            let (num, zp) = c2d_zpk_parts(&g, t, &opts(C2dMethod::Zoh)).unwrap();
            prop_assert_eq!(zp.len(), npoles);
            let den = Zpk::new(vec![], zp, 1.0).den();
            for k in 0..8 {
                let z = Complex64::from_polar(1.0, 0.3 + 0.77 * k as f64);
                let a = num.eval_complex(z) / den.eval_complex(z);
                let b = eval(&dss, z);
                prop_assert!((a - b).norm() <= 1e-9 * (1.0 + b.norm()), "z = {}: {} vs {}", z, a, b);
            }
        }
    }
}

#[test]
fn clustered_zeros_near_one_keep_the_numerator() {
    // Found by the property test above: 0.2 (s + 0.2)^6/(s^2 + 0.04)^3 at
    // T = 0.05. The numerator's value at z = 1 is a sum that cancels, and
    // matching the low-frequency gain through it scaled an accurate
    // numerator by 0.994. Reference: benches/peers/c2d_clustered_zeros_mpmath.py.
    let want = Complex64::new(0.19136962357610343, -0.03928692975535839);
    let c = |re: f64, im: f64| Complex64::new(re, im);
    let poles =
        vec![c(0.0, 0.2), c(0.0, -0.2), c(0.0, 0.2), c(0.0, -0.2), c(0.0, 0.2), c(0.0, -0.2)];
    let g = Zpk::new(vec![c(-0.2, 0.0); 6], poles, 0.2);
    let z = Complex64::from_polar(1.0, 0.3);
    let o = opts(C2dMethod::Zoh);
    let (num, zp) = zplane_tf::c2d::c2d_zpk_parts(&g, 0.05, &o).unwrap();
    let got = num.eval_complex(z) / Zpk::new(vec![], zp, 1.0).den().eval_complex(z);
    assert!((got - want).norm() <= 1e-10 * want.norm(), "c2d_zpk_parts: {got}");
    // From expanded polynomials the triple pole pair is rounded apart by
    // about ε^(1/3) (the f64 coefficients of (s^2 + 0.04)^3 are not an exact
    // cube), which moves G(z) by about 1e-8 here; the numerator itself is
    // taken from the coefficients, where the six-fold zero stays exact.
    let (n2, d2) = c2d_parts(&g.num(), &g.den(), 0.05, &o).unwrap();
    let got = n2.eval_complex(z) / d2.eval_complex(z);
    assert!((got - want).norm() <= 1e-7 * want.norm(), "c2d_parts: {got}");
}
