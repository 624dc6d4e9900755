//! The exact zero-order-hold equivalent of one pole of high multiplicity,
//! `1/(s + 1)^n` at `T = 1/10` (issue 18: order 100 took 10 s by the residue
//! rule over rational functions, and 17 s in the command; now milliseconds).
//!
//! Reference values: `benches/peers/c2d_order100_mpmath.py`, which sums the
//! sampled step response `y(t) = 1 - e^{-t} Σ_{k<n} t^k/k!` (the regularized
//! lower incomplete gamma function `P(n, t)`) at 80 digits
//! (`G(z) = Σ_l (y(lT) - y((l-1)T)) z^-l`: no residues, no Eulerian
//! numbers). The exact result is evaluated at the same points exactly and
//! rounded once ([`to_f64`]).

use zplane_poly::{Poly, Q};
use zplane_sym::RatFn;
use zplane_sym::real::to_f64;
use zplane_tf::any::{AnyTf, Parse, Period};
use zplane_tf::c2d::{C2dOptions, c2d_exact};
use zplane_tf::{S, Tf};

fn check(n: u32, want: &[(Q, f64)]) {
    let g: Tf<S, Q> = Tf::parse(&format!("1/(s + 1)^{n}"), S).unwrap();
    let gz = c2d_exact(&g, &Q::new(1.into(), 10.into()), &C2dOptions::default()).unwrap();
    // The poles: e^{-1/10}, n times, exactly.
    let u = RatFn::exp(RatFn::from(Q::new((-1).into(), 10.into())));
    assert_eq!(gz.den(), &Poly::linear_root(u).pow(n));
    assert_eq!(gz.num().degree(), Some(n as usize - 1));
    // The zero-order hold keeps the DC gain G(0) = 1: G(z = 1) = 1 exactly.
    let one = RatFn::one_value();
    assert_eq!(gz.num().eval(&one), gz.den().eval(&one));
    for (z0, v) in want {
        // Numerator and denominator each exact, then rounded once: the
        // quotient is within two roundings of the value.
        let z = RatFn::from(z0.clone());
        let x = to_f64(&gz.num().eval(&z)).unwrap() / to_f64(&gz.den().eval(&z)).unwrap();
        assert!((x - v).abs() <= 1e-14 * v.abs(), "n = {n}, z = {z0}: {x:e} vs {v:e}");
    }
}

fn q(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

/// Order 100: the structure exactly (poles, degree, DC gain); the values at
/// points are checked at order 40 below (their certified rounding of a
/// degree-100 expression in `e^{-1/10}` takes minutes in the test profile).
#[test]
fn zoh_of_a_pole_of_multiplicity_100_is_exact() {
    check(100, &[]);
}

#[test]
fn zoh_of_a_pole_of_multiplicity_40_is_exact() {
    check(
        40,
        &[
            (q(2, 1), 7.655_845_363_751_246e-37),
            (q(-3, 2), 1.841_013_156_551_379_4e-61),
            (q(11, 10), 2.241_159_845_061_726e-12),
        ],
    );
}

/// The planned conversion of the same input: the exact forms are kept, the
/// poles are listed once with their multiplicity (`e^{-0.1}` = 0.904837…).
#[test]
fn planned_conversion_of_order_100_lists_one_pole() {
    let g = AnyTf::parse("1/(s + 1)^100", &Parse::default()).unwrap();
    let gz = g.c2d(&Period::parse("0.1", &[]).unwrap(), &C2dOptions::default()).unwrap();
    let poles = gz.numeric_poles().unwrap();
    assert_eq!(poles.len(), 1);
    assert_eq!(poles[0].multiplicity, 100);
    assert_eq!(poles[0].value.re.to_bits(), (-0.1f64).exp().to_bits());
}
