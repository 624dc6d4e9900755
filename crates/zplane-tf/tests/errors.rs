//! Bad input gives a `TfError` value with a clear message, never a panic.

use zplane_poly::{Poly, Q};
use zplane_tf::{
    DiffEq, SamplePeriod, Sign, Tf, TfError, W, WScale, Z, direct_design, feedback, series,
};

#[test]
fn mismatched_sample_periods() {
    let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
    let h = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.05)).unwrap();
    let e = series(&g, &h).unwrap_err();
    assert_eq!(e.to_string(), "sample periods differ: 0.1 s and 0.05 s");
    assert!(feedback(&g, &h, Sign::Negative).is_err());
    assert!(direct_design(&g, &h).is_err());
    let a = g.to_w_tustin();
    let b = h.to_w_tustin();
    assert_eq!(
        a.try_add(&b).unwrap_err().to_string(),
        "w-plane scales differ: w = 20 (z-1)/(z+1) and w = 40 (z-1)/(z+1)"
    );
}

#[test]
fn zero_denominators() {
    let e = Tf::try_new(Poly::<Q>::one(), Poly::zero(), Z::new(0.1)).unwrap_err();
    assert_eq!(e.to_string(), "the denominator is the zero polynomial (constructor)");
    let e = Tf::<Z, Q>::parse("1/(z - z)", Z::new(0.1)).unwrap_err();
    let TfError::Parse(p) = &e else { panic!("{e:?}") };
    assert_eq!((p.start, p.end), (2, 9));
    assert!(e.to_string().contains("identically zero"));
    let zero = Tf::<Z, Q>::zero(Z::new(0.1));
    assert_eq!(Tf::one(Z::new(0.1)).try_div(&zero).unwrap_err(), TfError::ZeroInverse);
}

#[test]
fn non_causal_designs() {
    let t = Z::new(0.0002);
    let nsd = Tf::<Z, Q>::parse("0.0437 z^-1/(1 - 0.8805 z^-1)", t.clone()).unwrap();
    // G_dr = 1: the exam's "1 = 0".
    assert_eq!(direct_design(&nsd, &Tf::one(t.clone())).unwrap_err(), TfError::UnityClosedLoop);
    // A closed loop faster than the plant's delay.
    let plant = Tf::<Z, Q>::parse("0.0437 z^-2/(1 - 0.8805 z^-1)", t.clone()).unwrap();
    let e = direct_design(&plant, &Tf::parse("z^-1", t.clone()).unwrap()).unwrap_err();
    assert!(matches!(e, TfError::NonCausalController { plant_delay: 2, desired_delay: 1, .. }));
    // The difference equation of a non-causal function.
    let inv = nsd.inv();
    assert_eq!(
        inv.difference_equation().unwrap_err(),
        TfError::NonCausal { num_degree: 1, den_degree: 0 }
    );
    assert!(direct_design(&Tf::zero(t.clone()), &nsd).is_err());
}

#[test]
fn invalid_scales_and_periods() {
    assert_eq!(
        WScale::try_new(0.0).unwrap_err().to_string(),
        "w-plane scale c in w = c (z-1)/(z+1) must be non-zero and finite, found 0"
    );
    assert!(WScale::try_new(f64::INFINITY).is_err());
    assert_eq!(
        Z::try_new(-0.1).unwrap_err().to_string(),
        "sample period must be a positive finite number of seconds, found -0.1"
    );
    assert!(SamplePeriod::try_exact(Q::from_integer(0.into())).is_err());
    let gw = Tf::<W, Q>::parse("1/(w + 1)", W::unit()).unwrap();
    assert_eq!(gw.to_z().unwrap_err(), TfError::NoSamplePeriod);
}

#[test]
fn parse_errors_name_what_was_expected() {
    let e = Tf::<Z, Q>::parse("1/(s + 1)", Z::new(0.1)).unwrap_err();
    assert!(e.to_string().contains("expected the variable z, found s"), "{e}");
    let e = DiffEq::parse("y(k) = 2 y(k-1) * u(k)").unwrap_err();
    assert!(e.to_string().contains("product of two signals"), "{e}");
    let e = DiffEq::parse("y(k) = u(k) # 2").unwrap_err();
    assert!(e.to_string().contains("unexpected character '#'"), "{e}");
}
