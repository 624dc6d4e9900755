//! Snapshots of every form, in text and LaTeX, for the seeds' transfer
//! functions. Each snapshot is at fixed precision or exact; the key facts
//! behind them are asserted against the golden file in `golden.rs`.

use zplane_poly::{Poly, Q};
use zplane_tf::{
    BodeOptions, BodeStyle, ComplexFactors, Sign, Tf, Z, ZpkOptions, direct_design, feedback,
    feedforward_inverse, first_order_loop,
};

const T: f64 = 0.0002;
// Golden `001.NSD`.
const A1: f64 = 0.880492433;
const B1: f64 = 0.043720641;

fn nsd() -> Tf<Z> {
    Tf::new(Poly::constant(B1), Poly::from_descending([1.0, -A1]), Z::new(T))
}

/// Every z-plane form of `g`, plain and LaTeX, at `p` digits.
fn z_forms<C>(g: &Tf<Z, C>, p: usize) -> String
where
    C: zplane_poly::FieldCoeff + zplane_poly::ToComplex,
{
    let zpk = g.zpk().unwrap();
    let mut s = String::new();
    s += &format!("poly:        {g:.p$}\npoly latex:  {:.p$}\n", g.latex());
    s += &format!("zinv:        {:.p$}\nzinv latex:  {:.p$}\n", g.zinv(), g.zinv().latex());
    s += &format!("zpk:         {zpk:.p$}\nzpk latex:   {:.p$}\n", zpk.latex());
    if g.is_causal() {
        let d = g.difference_equation().unwrap();
        s += &format!("diff eq:     {d:.p$}\ndiff latex:  {:.p$}\n", d.latex());
    }
    s
}

/// Every Bode notation of the w-plane image of `g`, plain and LaTeX, at `p` significant digits.
fn w_forms(g: &Tf<Z>, p: usize) -> String {
    let gw = g.to_w_tustin();
    let mut s = String::new();
    for (name, style) in [
        ("corner", BodeStyle::Corner),
        ("unit", BodeStyle::UnitFirst),
        ("tau", BodeStyle::TimeConstant),
    ] {
        for (cname, complex) in
            [("quad", ComplexFactors::Quadratic), ("pairs", ComplexFactors::Pairs)]
        {
            let bf = gw.bode_form_with(BodeOptions { style, complex, digits: None }).unwrap();
            s += &format!("{name}/{cname}:  {bf:.p$}\n{name}/{cname} latex:  {:.p$}\n", bf.latex());
        }
    }
    s
}

#[test]
fn textbook_4_3_4() {
    let t = Z::new(0.1);
    let g = Tf::<Z, Q>::parse("z/(z - 0.904837)", t.clone()).unwrap();
    let h = Tf::<Z, Q>::parse("z/(z - 1)", t).unwrap();
    let y = feedback(&g, &h, Sign::Negative).unwrap();
    insta::assert_snapshot!("textbook_4_3_4", z_forms(&y, 4));
}

#[test]
fn textbook_4_7_1() {
    let g = Tf::<Z>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap();
    insta::assert_snapshot!("textbook_4_7_1", format!("{}{}", z_forms(&g, 4), w_forms(&g, 5)));
}

#[test]
fn exam_controllers() {
    let k = 1.0 - (-2.0 * std::f64::consts::PI * 100.0 * T).exp();
    let c_lp = direct_design(&nsd(), &first_order_loop(k, Z::new(T))).unwrap();
    let c_db = direct_design(&nsd(), &Tf::parse("z^-1", Z::new(T)).unwrap()).unwrap();
    let (cff, _) = feedforward_inverse(&nsd()).unwrap();
    let s = format!(
        "NSD\n{}\nC_LP\n{}\nC_db\n{}\nCFF\n{}",
        z_forms(&nsd(), 4),
        z_forms(&c_lp, 4),
        z_forms(&c_db, 4),
        z_forms(&cff, 4)
    );
    insta::assert_snapshot!("exam_controllers", s);
    let pairs = ZpkOptions { complex: ComplexFactors::Pairs, ..Default::default() };
    let track = feedback(&(&c_db * &nsd()), &Tf::one(Z::new(T)), Sign::Negative).unwrap();
    insta::assert_snapshot!(
        "exam_db_tracking_zpk_pairs",
        format!("{:.4}", track.zpk_with(pairs).unwrap())
    );
}

#[test]
fn exam_disturbance_in_w() {
    let k = 1.0 - (-2.0 * std::f64::consts::PI * 100.0 * T).exp();
    let c_lp = direct_design(&nsd(), &first_order_loop(k, Z::new(T))).unwrap();
    let c_db = direct_design(&nsd(), &Tf::parse("z^-1", Z::new(T)).unwrap()).unwrap();
    let db = feedback(&nsd(), &c_db, Sign::Negative).unwrap();
    let pi = feedback(&nsd(), &c_lp, Sign::Negative).unwrap();
    insta::assert_snapshot!("exam_5_6", w_forms(&db, 5));
    insta::assert_snapshot!("exam_5_8", w_forms(&pi, 5));
}

#[test]
fn exam_6_1_complex_poles() {
    // Golden `001.P6.db_track_w` z-domain coefficients.
    let g = Tf::new(
        Poly::from_descending([1.187994709, -0.7271220098]),
        Poly::from_descending([1.0, -0.6924977239, 0.1533704233]),
        Z::new(T),
    );
    insta::assert_snapshot!("exam_6_1", w_forms(&g, 5));
}

#[test]
fn motor_a1() {
    let theta = Tf::<Z, Q>::parse("7/37500 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)", Z::new(T)).unwrap();
    let omega = Tf::<Z, Q>::parse("28/15 z^-1/(1 - z^-1)", Z::new(T)).unwrap();
    let exact = format!(
        "theta exact: {}\n  {}\n  {}\nomega exact: {}\n  {}\n",
        theta.zinv(),
        theta.difference_equation().unwrap().with_names("θ", "i_a"),
        theta.zinv().latex(),
        omega.zinv(),
        omega.difference_equation().unwrap().with_names("ω_m", "i_a"),
    );
    insta::assert_snapshot!(
        "motor_a1",
        format!("{exact}{}\n{}", z_forms(&theta, 4), z_forms(&omega, 4))
    );
}
