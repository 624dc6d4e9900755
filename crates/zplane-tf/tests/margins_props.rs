//! Margins of random stable and unstable systems in s and z against a dense
//! frequency scan (issue 22): every reported crossing is a genuine one (`G`
//! real and negative there, or `|G| = 1`), and no crossing the scan sees —
//! sign changes between neighbouring points of 20000, and the ends `ω = 0`
//! and `π/T` — has a smaller margin than the one reported. Exact input and
//! its `f64` image are both checked.

use num_complex::Complex64;
use proptest::prelude::*;
use zplane_poly::{Poly, Q, ToComplex};
use zplane_tf::analysis::{FreqEval, MarginOptions, Margins, log_grid, margins};

use zplane_tf::{Domain, S, Tf, Z};

fn q(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

/// `(x - r)` or, for `im != 0`, `(x - r)(x - conj r)`, with `r = (re + j im)/den`.
fn factor(re: i64, im: i64, den: i64) -> Poly<Q> {
    if im == 0 {
        Poly::from_ascending(vec![q(-re, den), Q::from_integer(1.into())])
    } else {
        Poly::from_ascending(vec![
            q(re * re + im * im, den * den),
            q(-2 * re, den),
            Q::from_integer(1.into()),
        ])
    }
}

fn product(roots: &[(i64, i64)], den: i64) -> Poly<Q> {
    roots.iter().fold(Poly::one(), |p, &(re, im)| &p * &factor(re, im, den))
}

/// The margin values of a grid point: `-20 log10 |G|` and `180° + ∠G`.
fn gm_at(h: Complex64) -> f64 {
    -20.0 * h.norm().log10()
}
fn pm_at(h: Complex64) -> f64 {
    let p = 180.0 + h.arg().to_degrees();
    if p > 180.0 { p - 360.0 } else { p }
}

/// Checks `m` against the scan of `f` on `grid`, and the ends' values.
fn check<D: Domain, C: zplane_poly::FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    grid: &[f64],
    ends: &[Option<f64>],
) -> Result<(), TestCaseError> {
    let m: Margins = margins(g, MarginOptions::default()).unwrap();
    let f = FreqEval::new(g).unwrap();
    // Every reported crossing is genuine.
    if let (Some(gm), Some(w)) = (m.gain_margin_db, m.phase_crossover) {
        let h = f.at(w);
        prop_assert!(h.re < 0.0 && h.im.abs() <= 1e-7 * h.norm(), "{g:?}: G({w}) = {h}");
        prop_assert!((gm - gm_at(h)).abs() < 1e-9 * gm.abs().max(1.0));
    }
    if let (Some(pm), Some(w)) = (m.phase_margin_deg, m.gain_crossover) {
        let h = f.at(w);
        prop_assert!((h.norm() - 1.0).abs() < 1e-9, "{g:?}: |G({w})| = {}", h.norm());
        prop_assert!((pm - pm_at(h)).abs() < 1e-6);
    }
    // No crossing of the scan is smaller.
    let h: Vec<Complex64> = grid.iter().map(|&w| f.at(w)).collect();
    let finite = |v: &Complex64| v.re.is_finite() && v.im.is_finite() && v.norm() > 0.0;
    for i in 0..h.len() - 1 {
        let (a, b) = (h[i], h[i + 1]);
        if !finite(&a) || !finite(&b) {
            continue;
        }
        if m.real_on_axis {
            // Documented: G real at every frequency reports no phase
            // crossover. The scan checks that claim instead.
            prop_assert!(
                a.im.abs() <= 1e-9 * a.norm(),
                "{g:?}: real_on_axis, G({}) = {a}",
                grid[i]
            );
        } else if a.re < 0.0 && b.re < 0.0 && (a.im > 0.0) != (b.im > 0.0) {
            let Some(gm) = m.gain_margin_db else {
                return Err(TestCaseError::fail(format!(
                    "{g:?}: scan crossing near {} missed",
                    grid[i]
                )));
            };
            let bound = gm_at(a).abs().max(gm_at(b).abs());
            prop_assert!(gm.abs() <= bound + 1e-6, "{g:?}: gm {gm}, scan {bound} at {}", grid[i]);
        }
        let (la, lb) = (a.norm().ln(), b.norm().ln());
        if (la > 0.0) != (lb > 0.0) && la != 0.0 && lb != 0.0 {
            let Some(pm) = m.phase_margin_deg else {
                return Err(TestCaseError::fail(format!(
                    "{g:?}: scan gain crossing near {} missed",
                    grid[i]
                )));
            };
            // Where the phase of G passes 0 between the samples, the margin
            // wraps from 180 to -180 inside the step, and the true |pm| is
            // 180 (-0.75/(z^2 + 0.6z + 0.25) at T = 0.1: G is real positive
            // at its crossover, 18.7549 rad/s by mpmath findroot).
            // Where the phase is stationary at the crossover, both samples'
            // margins fall short of the true one by a second-order amount
            // (1.5/(s(s - 1.5)(s + 0.5)): pm = -120° at ω = √3/2, where
            // d∠G/dω = 0; the samples give 119.999997°). So the bound also
            // takes the margin at the crossing located by bisection between
            // the samples, |G| = 1 to rounding.
            let (pa, pb) = (pm_at(a), pm_at(b));
            let wraps = (pa > 90.0 && pb < -90.0) || (pa < -90.0 && pb > 90.0);
            let (mut lo, mut hi) = (grid[i], grid[i + 1]);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if (f.at(mid).norm().ln() > 0.0) == (la > 0.0) { lo = mid } else { hi = mid }
            }
            let refined = pm_at(f.at(0.5 * (lo + hi))).abs();
            let bound = if wraps { 180.0 } else { pa.abs().max(pb.abs()).max(refined) };
            prop_assert!(pm.abs() <= bound + 1e-6, "{g:?}: pm {pm}, scan {bound} at {}", grid[i]);
        }
    }
    // The ends of the axis: a finite negative value is a phase crossover.
    if m.real_on_axis {
        prop_assert!(m.gain_margin_db.is_none() && m.phase_crossover.is_none());
        return Ok(());
    }
    for v in ends.iter().flatten() {
        if *v < 0.0 {
            let gm = m.gain_margin_db.unwrap_or(f64::NAN);
            prop_assert!(
                gm.abs() <= (20.0 * v.abs().log10()).abs() + 1e-9,
                "{g:?}: end value {v}, gm {gm}"
            );
        }
    }
    Ok(())
}

/// The value of `num/den` at a point, exactly, `None` where infinite.
fn value_at(num: &Poly<Q>, den: &Poly<Q>, x: &Q) -> Option<f64> {
    let d = den.eval(x);
    (d != Q::from_integer(0.into())).then(|| zplane_poly::coeff::q_to_f64(&(num.eval(x) / d)))
}

/// Roots `(re, im)` over a denominator of 10: real parts away from the
/// imaginary axis (so no pole sits on it), both half planes.
fn s_roots(n: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Vec<(i64, i64)>> {
    prop::collection::vec(
        (prop_oneof![-30i64..=-1, 1i64..=30], prop_oneof![Just(0i64), 1i64..=30]),
        n,
    )
}

/// Roots `(re, im)` over a denominator of 10 inside or outside the unit
/// circle (|r| != 1).
fn z_roots(n: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Vec<(i64, i64)>> {
    prop::collection::vec((-13i64..=13, prop_oneof![Just(0i64), 1i64..=13]), n)
        .prop_filter("off the unit circle", |v| v.iter().all(|&(a, b)| a * a + b * b != 100))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn s_margins_agree_with_a_dense_scan(
        poles in s_roots(1..=4),
        zeros in s_roots(0..=3),
        integrators in 0usize..=2,
        k in prop_oneof![-40i64..=-1, 1i64..=40],
    ) {
        let den = &product(&poles, 10) * &Poly::monomial(Q::from_integer(1.into()), integrators);
        let num = product(&zeros, 10).scale(&q(k, 4));
        prop_assume!(num.degree() <= den.degree());
        let g = Tf::new(num.clone(), den.clone(), S);
        let mods: Vec<f64> = poles.iter().chain(&zeros)
            .map(|&(a, b)| ((a * a + b * b) as f64).sqrt() / 10.0).collect();
        let lo = mods.iter().copied().fold(f64::INFINITY, f64::min) * 1e-4;
        let hi = mods.iter().copied().fold(0.0, f64::max) * 1e4;
        let grid = log_grid(lo, hi, 20000);
        let ends = [value_at(&num, &den, &Q::from_integer(0.into()))];
        check(&g, &grid, &ends)?;
        check(&g.to_f64(), &grid, &ends)?;
    }

    #[test]
    fn z_margins_agree_with_a_dense_scan(
        poles in z_roots(1..=4),
        zeros in z_roots(0..=3),
        integrators in 0usize..=1,
        k in prop_oneof![-40i64..=-1, 1i64..=40],
    ) {
        let one = Poly::from_ascending(vec![q(-1, 1), q(1, 1)]);
        let den = &product(&poles, 10) * &one.pow(integrators as u32);
        let num = product(&zeros, 10).scale(&q(k, 8));
        prop_assume!(num.degree() <= den.degree());
        let t = 0.1;
        let g = Tf::new(num.clone(), den.clone(), Z::new(t));
        let wn = std::f64::consts::PI / t;
        let mut grid = log_grid(wn * 1e-5, wn, 10000);
        grid.extend((1..10000).map(|i| wn * i as f64 / 10000.0));
        grid.sort_by(f64::total_cmp);
        let ends = [value_at(&num, &den, &q(1, 1)), value_at(&num, &den, &q(-1, 1))];
        check(&g, &grid, &ends)?;
        check(&g.to_f64(), &grid, &ends)?;
    }
}

/// Found by the property test above: for `-1.25/(z^2 - 2.4z + 2.65)`,
/// `T = 0.1`, the f64 image has `G(1) = -1` exactly (the doubles of 2.4 and
/// 2.65 differ by exactly 0.25), and the filter of rounding-level crossings
/// beside an end at `|G| = 1` dropped the genuine gain crossover too. The
/// crossover and phase margin are mpmath's (`findroot` of `|G(e^{jωT})| = 1`
/// at 30 digits from 8.5948, the start a dense numpy scan gave):
/// ω = 8.594816757543780, PM = 41.54235833939105°.
#[test]
fn z_margins_of_the_f64_image_keep_a_crossing_beside_a_unit_end() {
    let num = Poly::from_ascending(vec![q(-5, 4)]);
    let den = Poly::from_ascending(vec![q(53, 20), q(-12, 5), q(1, 1)]);
    let g = Tf::new(num.clone(), den.clone(), Z::new(0.1));
    let wn = std::f64::consts::PI / 0.1;
    let grid: Vec<f64> = (1..20000).map(|i| wn * f64::from(i) / 20000.0).collect();
    let ends = [value_at(&num, &den, &q(1, 1)), value_at(&num, &den, &q(-1, 1))];
    check(&g, &grid, &ends).expect("the exact route");
    check(&g.to_f64(), &grid, &ends).expect("the f64 route");
    for m in [margins(&g, MarginOptions::default()), margins(&g.to_f64(), MarginOptions::default())]
    {
        let m = m.unwrap();
        assert!((m.gain_crossover.unwrap() - 8.594_816_757_543_78).abs() < 1e-12, "{m:?}");
        assert!((m.phase_margin_deg.unwrap() - 41.542_358_339_391_05).abs() < 1e-9, "{m:?}");
    }
}

/// Found by the property test above: `1.5/(s(s - 1.5)(s + 0.5))` has its gain
/// crossover at ω = √3/2 with ∠G = 60° (worked by hand: |G|² =
/// 2.25/(ω²(ω² + 2.25)(ω² + 0.25)) = 1 there, and the phase
/// -90° - (180° - atan(ω/1.5)) - atan(ω/0.5) = -300° ≡ 60°), so pm = -120°,
/// at a point where the phase is stationary: the scan's samples alone fall
/// short of 120° by 3e-6.
#[test]
fn s_margins_at_a_stationary_phase_crossover() {
    let den = &product(&[(15, 0), (-5, 0)], 10) * &Poly::monomial(q(1, 1), 1);
    let num = Poly::from_ascending(vec![q(3, 2)]);
    let g = Tf::new(num.clone(), den.clone(), S);
    let m = margins(&g, MarginOptions::default()).unwrap();
    let pm = m.phase_margin_deg.expect("a gain crossover");
    assert!((pm + 120.0).abs() < 1e-9, "pm {pm}");
    let w = m.gain_crossover.expect("a gain crossover");
    assert!((w - 3f64.sqrt() / 2.0).abs() < 1e-12, "ω {w}");
    let grid = log_grid(1.5e-5, 1.5e4, 20000);
    let ends = [value_at(&num, &den, &q(0, 1))];
    check(&g, &grid, &ends).expect("the exact route");
    check(&g.to_f64(), &grid, &ends).expect("the f64 route");
}

/// Found by the property test above: `0.25/(s^2 - 1.96)` is real (and
/// negative) at every frequency, `G(jω) = -0.25/(ω^2 + 1.96)`; by the
/// documented rule of `Margins::real_on_axis` no phase crossover is
/// reported, where the scan's end check expected the margin at `ω = 0`.
#[test]
fn a_transfer_function_real_on_the_whole_axis_reports_no_phase_crossover() {
    let den = product(&[(14, 0), (-14, 0)], 10);
    let g = Tf::new(Poly::constant(q(1, 4)), den.clone(), S);
    let m = margins(&g, MarginOptions::default()).unwrap();
    assert!(m.real_on_axis);
    assert_eq!((m.gain_margin_db, m.phase_crossover), (None, None));
    let grid = log_grid(1e-4, 1e4, 2000);
    check(&g, &grid, &[value_at(&Poly::constant(q(1, 4)), &den, &q(0, 1))]).unwrap();
}
