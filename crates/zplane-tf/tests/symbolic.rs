//! Transfer functions over symbolic rational-function coefficients (`RatFn`):
//! the motor project's analytic forms (seed 000, problem A-1).

use zplane_sym::RatFn;
use zplane_tf::{Tf, Z};

fn sym(name: &str) -> Option<RatFn> {
    Some(RatFn::symbol(name))
}

#[test]
fn motor_a1_analytic_forms() {
    let t = Z::new(0.0002);
    let params = ["K_T", "T", "J_m"];
    let omega =
        Tf::<Z, RatFn>::parse_with_params("K_T T/J_m z^-1/(1 - z^-1)", t.clone(), &params, &sym)
            .unwrap();
    let theta_w =
        Tf::<Z, RatFn>::parse_with_params("T/2 (1 + z^-1)/(1 - z^-1)", t.clone(), &params, &sym)
            .unwrap();
    // Step 11 of A-1: Θ/I_a = Θ/W · W/I_a, which the seed writes
    // K_T T^2/(2 J_m) z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2).
    let theta = &theta_w * &omega;
    let direct = Tf::<Z, RatFn>::parse_with_params(
        "K_T T^2/(2 J_m) z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)",
        t,
        &params,
        &sym,
    )
    .unwrap();
    assert_eq!(theta, direct);
    let gain = direct.gain();
    let want = RatFn::symbol("K_T") * RatFn::symbol("T") * RatFn::symbol("T")
        / (RatFn::from(2) * RatFn::symbol("J_m"));
    assert_eq!(gain, want);
    let d = theta.difference_equation().unwrap().with_names("θ", "i_a");
    let text = d.to_string();
    assert!(text.starts_with("θ(k) = 2θ(k-1) - θ(k-2) + "), "{text}");
    assert!(text.ends_with("[i_a(k-1) + i_a(k-2)]"), "{text}");
    insta::assert_snapshot!(
        "motor_a1_analytic",
        format!(
            "theta zinv: {}\ntheta diff: {}\nomega zinv: {}\nomega diff: {}\ntheta zinv latex: {}\n",
            theta.zinv(),
            d,
            omega.zinv(),
            omega.difference_equation().unwrap().with_names("ω_m", "i_a"),
            theta.zinv().latex(),
        )
    );
}
