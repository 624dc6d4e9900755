//! Every number of the exam by name, golden id and the seed's printed value.
//!
//! Agreement with a printed number is computed, not asserted: a printed
//! value agrees when the derived one rounds to it at the printed digits
//! ([`agrees_printed`]). Where the seed makes a claim rather than printing a
//! number ("deadbeat rejects the disturbance better"), the claim is checked
//! against the derived numbers. Seed values are attached only for the seed's
//! own motor and exam ([`Exam::is_seed_case`]).

use num_complex::Complex64;
use zplane_poly::Q;
use zplane_tf::{Tf, W, Z};

use super::Exam;
use super::problems::{Loop, WPlane};
use super::sim::Response;
use crate::prose::m::{
    abs, call, dot, ejwt, eq, exp, frac, hat, hold_integral, lower, n, of_k, of_w, of_z, one_minus,
    plus_one, pow, pr, s as sym, sub,
};
use crate::{Formula, Quantity, Value};
use zplane_poly::expr::{Expr, Fence};

/// The half-unit of the last printed digit of a real number, and its value.
fn parse_real(s: &str) -> Option<(f64, f64)> {
    let s = s.trim();
    let v: f64 = s.parse().ok()?;
    let (mant, exp) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], s[i + 1..].parse::<i32>().ok()?),
        None => (s, 0),
    };
    let decimals = mant.find('.').map_or(0, |i| mant.len() - i - 1) as i32;
    Some((v, 0.5 * 10f64.powi(exp - decimals)))
}

/// Whether `value` rounds to the number printed as `printed` (a real such
/// as `22.8833`, `7.3168e-05`, `-2406`, or a complex `-4586.6+1982.6i`), at
/// the printed digits; `None` when `printed` is not a number.
#[must_use]
pub(crate) fn agrees_printed(value: Complex64, printed: &str) -> Option<bool> {
    // The slack covers the binary representation of the printed decimal.
    let close = |v: f64, (p, half): (f64, f64)| (v - p).abs() <= half * (1.0 + 1e-9);
    if let Some(body) = printed.trim().strip_suffix('i') {
        let cut = body
            .char_indices()
            .skip(1)
            .filter(|&(i, c)| (c == '+' || c == '-') && !body[..i].ends_with(['e', 'E']))
            .map(|(i, _)| i)
            .last()?;
        let (re, im) = (parse_real(&body[..cut])?, parse_real(&body[cut..])?);
        return Some(close(value.re, re) && close(value.im, im));
    }
    let re = parse_real(printed)?;
    Some(close(value.re, re) && value.im.abs() <= re.1)
}

/// The quantity list under construction.
struct List {
    out: Vec<Quantity>,
    seed_case: bool,
}

impl List {
    fn push(&mut self, q: Quantity) {
        self.out.push(q);
    }

    fn real(
        &mut self,
        id: &'static str,
        name: &str,
        analytic: impl Into<Formula>,
        v: f64,
    ) -> &mut Quantity {
        self.out.push(Quantity::new(id, name, analytic, Value::Real(v)));
        self.out.last_mut().unwrap_or_else(|| unreachable!("just pushed"))
    }

    /// Attaches the seed's printed number to the last quantity, agreement computed.
    fn seed(&mut self, printed: &str, note_if_wrong: Option<&str>) {
        if !self.seed_case {
            return;
        }
        let Some(q) = self.out.last_mut() else { return };
        let v = match q.value {
            Value::Real(x) => Complex64::new(x, 0.0),
            Value::Complex { re, im } => Complex64::new(re, im),
            _ => return,
        };
        let agrees = agrees_printed(v, printed).unwrap_or(false);
        let note = if agrees { None } else { note_if_wrong };
        *q = q.clone().seed(printed, agrees, note);
    }

    /// Attaches a seed claim checked by the caller.
    fn claim(&mut self, printed: &str, agrees: bool, note: Option<&str>) {
        if !self.seed_case {
            return;
        }
        if let Some(q) = self.out.last_mut() {
            *q = q.clone().seed(printed, agrees, note);
        }
    }

    fn unit(&mut self, unit: &'static str) {
        if let Some(q) = self.out.last_mut() {
            q.unit = Some(unit);
        }
    }

    fn coeffs(
        &mut self,
        id: &'static str,
        name: &str,
        analytic: &Expr,
        var: &'static str,
        v: Vec<f64>,
    ) {
        self.push(Quantity::new(id, name, analytic.clone(), Value::Coeffs { var, values: v }));
    }

    /// Numerator and denominator of a z-domain function, highest power first.
    fn z_tf(&mut self, id: &'static str, name: &str, analytic: &Expr, g: &Tf<Z, f64>) {
        self.coeffs(id, &format!("{name}.num"), analytic, "z", descending(g.num().coeffs()));
        self.coeffs(id, &format!("{name}.den"), analytic, "z", descending(g.den().coeffs()));
    }

    fn w_tf(&mut self, id: &'static str, name: &str, analytic: &Expr, g: &Tf<W, f64>) {
        self.coeffs(id, &format!("{name}.num_w"), analytic, "w", descending(g.num().coeffs()));
        self.coeffs(id, &format!("{name}.den_w"), analytic, "w", descending(g.den().coeffs()));
    }

    fn series(&mut self, id: &'static str, name: &str, r: &Response, tracking: bool) {
        let (inp, signal) = if tracking { ("ia_ref", "i_a*") } else { ("e_dis", "e_dis") };
        self.push(Quantity::new(
            id,
            &format!("{name}.{inp}"),
            of_k(signal),
            Value::Series(r.input.clone()),
        ));
        self.push(Quantity::new(
            id,
            &format!("{name}.ia"),
            of_k("i_a"),
            Value::Series(r.output.clone()),
        ));
        self.push(Quantity::new(
            id,
            &format!("{name}.ierr"),
            eq(of_k("i_err"), sub(of_k("i_a*"), of_k("i_a"))),
            Value::Series(r.error.clone()),
        ));
    }
}

/// `|G(e^{jωT})|`.
fn g_mag() -> Expr {
    abs(Expr::apply("G", vec![ejwt()]))
}

/// `arg G(e^{jωT})`.
fn g_arg() -> Expr {
    call("arg", Expr::apply("G", vec![ejwt()]))
}

/// `|1 - G(e^{jωT})|`.
fn g_err() -> Expr {
    abs(one_minus(Expr::apply("G", vec![ejwt()])))
}

/// `|(I_a/e_dis)(e^{jωT})|`.
fn dist_mag() -> Expr {
    abs(Expr::apply_expr(frac(sym("I_a"), sym("e_dis")), vec![ejwt()]))
}

/// `[∫_0^T e^{A τ} dτ b]_1`, the first entry of the hold's input matrix.
fn gamma_entry() -> Expr {
    lower(Expr::fenced(Fence::Bracket, hold_integral()), n(1))
}

fn descending(c: &[f64]) -> Vec<f64> {
    c.iter().rev().copied().collect()
}

/// Real roots and the upper member of each conjugate pair, by decreasing
/// magnitude (the exam's order of factors).
fn listed_roots(r: &[Complex64]) -> Vec<Value> {
    let mut v: Vec<Complex64> = r.iter().copied().filter(|x| x.im >= 0.0).collect();
    v.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    v.into_iter()
        .map(
            |x| {
                if x.im == 0.0 { Value::Real(x.re) } else { Value::Complex { re: x.re, im: x.im } }
            },
        )
        .collect()
}

/// The seed's text for one root, with the note for a wrong one.
type RootSeed<'a> = Option<(&'a str, Option<&'a str>)>;

/// The w-plane quantities of one loop: `Kb`, the exam-notation constant,
/// `w^m`, the roots and the coefficients.
struct WSeed<'a> {
    kb: Option<&'a str>,
    kb_note: Option<&'a str>,
    corner: Option<&'a str>,
    corner_note: Option<&'a str>,
    zeros: &'a [RootSeed<'a>],
    poles: &'a [RootSeed<'a>],
}

fn w_quantities(
    l: &mut List,
    id: &'static str,
    name: &str,
    analytic: &Expr,
    w: &WPlane,
    s: &WSeed<'_>,
) {
    // A list (`G(z) = …, I_a(w)/e_dis(w) = G(z)|_{z = …}`) extends its last
    // relation: `… = G(z)|_{z = …} = K w (…)/(…)`.
    // The whole formula prints with the Bode form's number format; the
    // analytic side holds exact numbers only, which it prints as written.
    let form = match analytic.clone() {
        Expr::List(mut items) if !items.is_empty() => {
            let last = items.pop().unwrap_or_else(|| unreachable!("not empty"));
            items.push(eq(last, w.form.expr.clone()));
            Expr::List(items)
        }
        a => eq(a, w.form.expr.clone()),
    };
    l.real(id, &format!("{name}.Kb"), Formula::new(form, w.form.format), w.low_frequency_gain);
    if let Some(p) = s.kb {
        l.seed(p, s.kb_note);
    }
    l.real(id, &format!("{name}.corner_gain"), w.form.clone(), w.corner_gain);
    if let Some(p) = s.corner {
        l.seed(p, s.corner_note);
    }
    l.real(id, &format!("{name}.w_power"), sym("m"), w.w_power as f64);
    for (kind, roots, seeds) in [("zero", &w.zeros, s.zeros), ("pole", &w.poles, s.poles)] {
        for (i, v) in listed_roots(roots).into_iter().enumerate() {
            l.push(Quantity::new(
                id,
                &format!("{name}.{kind}{}", i + 1),
                sym(&format!("{}_{}", if kind == "zero" { "z" } else { "p" }, i + 1)),
                v,
            ));
            if let Some(Some((p, note))) = seeds.get(i) {
                l.seed(p, *note);
            }
            l.unit("rad/s");
        }
    }
    l.w_tf(id, name, analytic, &w.tf);
}

fn loop_quantities(
    l: &mut List,
    id: &'static str,
    name: &str,
    lp: &Loop,
    analytic: &Expr,
    s: &WSeed<'_>,
) {
    l.z_tf(id, name, &lp.analytic, &lp.z);
    w_quantities(l, id, name, analytic, &lp.w, s);
}

/// `x π` (`π/25`, `2π`, `3π/4`).
fn pi_times(x: &Q) -> Expr {
    let numer = Expr::exact(Q::from_integer(x.numer().clone()));
    frac(pr(vec![numer, sym("pi")]), Expr::exact(Q::from_integer(x.denom().clone())))
}

/// `G(z)|_{z = (1 + wT/2)/(1 - wT/2)}`, Tustin's substitution.
fn tustin() -> Expr {
    let half = || frac(pr(vec![sym("w"), sym("T")]), n(2));
    let z = frac(plus_one_first(half()), one_minus(half()));
    lower(Expr::fenced(Fence::Evaluated, of_z("G")), eq(sym("z"), z))
}

/// `1 + x`.
fn plus_one_first(x: Expr) -> Expr {
    Expr::sum(vec![n(1), x])
}

/// `w/c + 1` and `w/c - 1`, the exam's corner factors.
fn corner(c: Expr, plus: bool) -> Expr {
    let f = frac(sym("w"), c);
    if plus { plus_one(f) } else { sub(f, n(1)) }
}

impl Exam {
    /// Every number of the exam by name (`exam.…`), with its golden id, its
    /// analytic form and, for the seed's own motor, the seed's printed value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{exam::{Exam, ExamParams}, DcMotor, Value};
    /// let e = Exam::new(&DcMotor::default(), &ExamParams::default())?;
    /// let q = e.quantities();
    /// let a1 = q.iter().find(|q| q.name == "exam.A1").unwrap();
    /// assert_eq!(a1.id, "001.NSD");
    /// assert!(matches!(a1.value, Value::Real(x) if (x - 0.880492433).abs() < 1e-9));
    /// assert!(a1.seed.as_ref().unwrap().agrees);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let mut l = List { out: Vec::new(), seed_case: self.is_seed_case() };
        self.nsd_quantities(&mut l);
        self.design_quantities(&mut l);
        self.tracking_quantities(&mut l);
        self.disturbance_quantities(&mut l);
        self.sensitivity_quantities(&mut l);
        l.out
    }

    fn nsd_quantities(&self, l: &mut List) {
        let p = &self.nsd;
        let entry = lower(Expr::fenced(Fence::Bracket, exp(pr(vec![sym("A"), sym("T")]))), n(11));
        l.real("001.NSD", "exam.A1", eq(eq(sym("A_1"), sym("Phi_11")), entry), p.a1);
        l.seed("0.8805", None);
        l.real("001.NSD", "exam.B1", eq(eq(sym("B_1"), sym("Gamma_1")), gamma_entry()), p.b1);
        l.real("001.NSD", "exam.B1_inv", frac(n(1), sym("B_1")), 1.0 / p.b1);
        l.seed("22.8725", None);
        let zi = || pow(sym("z"), -1);
        let nsd = frac(pr(vec![sym("B_1"), zi()]), one_minus(pr(vec![sym("A_1"), zi()])));
        l.z_tf("001.NSD", "exam.NSD", &eq(of_z("NSD"), nsd), &p.tf);
    }

    fn design_quantities(&self, l: &mut List) {
        let (pi, db, ff) = (&self.pi, &self.deadbeat, &self.feedforward);
        let ft = &self.params.bandwidth_hz * &self.motor.t * Q::from_integer(2.into());
        let bwt = pr(vec![sym("BW"), sym("T")]);
        let k =
            eq(eq(sym("K"), one_minus(exp(bwt.negate()))), one_minus(exp(pi_times(&ft).negate())));
        l.real("001.P1.K", "exam.P1.K", k, pi.k);
        let gain = |g: &Tf<Z, f64>| g.num().coeffs().last().copied().unwrap_or(0.0);
        let root = |g: &Tf<Z, f64>, num: bool| {
            let p = if num { g.num() } else { g.den() };
            // Both controllers are first order over first order: -c0/c1.
            -p.coeff(0) / p.coeff(1)
        };
        let clp = eq(of_z("C_LP"), pi.analytic.clone());
        l.real("001.P1.CLP", "exam.P1.CLP.gain", frac(sym("K"), sym("B_1")), gain(&pi.controller));
        l.seed("2.7010", None);
        l.real("001.P1.CLP", "exam.P1.CLP.zero", sym("A_1"), root(&pi.controller, true));
        l.seed("0.8805", None);
        l.real("001.P1.CLP", "exam.P1.CLP.pole", n(1), root(&pi.controller, false));
        l.seed("1", None);
        l.z_tf("001.P1.CLP", "exam.P1.CLP", &clp, &pi.controller);
        let gdr = frac(sym("K"), sub(sym("z"), one_minus(sym("K"))));
        l.z_tf("001.P1.CLP", "exam.P1.Gdr", &eq(of_z("G_dr"), gdr), &pi.closed_loop);
        if let Some(bw) = pi.bandwidth {
            l.real(
                "001.P1.bandwidth",
                "exam.P1.bandwidth",
                eq(
                    abs(Expr::apply(
                        "G_dr",
                        vec![exp(pr(vec![sym("j"), sym("omega_BW"), sym("T")]))],
                    )),
                    frac(n(1), call("sqrt", n(2))),
                ),
                bw,
            );
            l.unit("rad/s");
            // The seed reads the bandwidth off a Bode plot: "628 rad/s (about 100 Hz)".
            let hz = bw / (2.0 * std::f64::consts::PI);
            l.claim(
                "628 rad/s (about 100 Hz)",
                (hz - 100.0).abs() < 1.0,
                Some(
                    "read off a Bode plot; the exact -3 dB frequency is 629.147 rad/s = 100.13 Hz",
                ),
            );
        }
        let cdb = eq(of_z("C_db"), db.analytic.clone());
        l.real("001.P2.Cdb", "exam.P2.Cdb.gain", frac(n(1), sym("B_1")), gain(&db.controller));
        l.seed("22.8725", None);
        l.real("001.P2.Cdb", "exam.P2.Cdb.zero", sym("A_1"), root(&db.controller, true));
        l.seed("0.8805", None);
        l.real("001.P2.Cdb", "exam.P2.Cdb.pole", n(1), root(&db.controller, false));
        l.seed("1", None);
        l.z_tf("001.P2.Cdb", "exam.P2.Cdb", &cdb, &db.controller);
        l.series("001.P3.response", "exam.P3.db", &self.one_step_delay.deadbeat_response, true);
        let inverse = pr(vec![pow(sym("z"), -1), pow(of_z("NSD"), -1)]);
        let cff = eq(eq(of_z("CFF"), inverse), ff.analytic.clone());
        l.real("001.P4.CFF", "exam.P4.CFF.gain", frac(n(1), sym("B_1")), gain(&ff.controller));
        l.seed(
            "22.8833",
            Some("22.8833 = 1/0.0437, B1 rounded to three digits; the deadbeat gain, the same 1/B1, is printed right as 22.8725"),
        );
        l.real("001.P4.CFF", "exam.P4.CFF.zero", sym("A_1"), root(&ff.controller, true));
        l.seed("0.8805", None);
        l.real("001.P4.CFF", "exam.P4.CFF.delay", sym("d"), ff.delay as f64);
        l.z_tf("001.P4.CFF", "exam.P4.CFF", &cff, &ff.controller);
    }

    fn tracking_quantities(&self, l: &mut List) {
        let tr = &self.nominal.tracking;
        let (db, pc) = (tr.deadbeat.at_test_frequency, tr.pi_cff.at_test_frequency);
        let id = "001.P4.track_100Hz";
        for (name, f) in [("exam.P4.track.db", db), ("exam.P4.track.picff", pc)] {
            l.real(id, &format!("{name}.mag"), g_mag(), f.magnitude());
            l.real(id, &format!("{name}.phase"), g_arg(), f.phase());
            l.unit("rad");
            l.real(id, &format!("{name}.err"), g_err(), f.error_magnitude());
        }
        let better = pc.magnitude() > db.magnitude()
            && pc.phase().abs() < db.phase().abs()
            && pc.error_magnitude() < db.error_magnitude();
        l.claim(
            "PI+CFF: larger amplitude, less phase lag, smaller error than deadbeat",
            better,
            None,
        );
        l.z_tf(
            id,
            "exam.P4.track.db",
            &eq(frac(sym("I_a"), sym("I_a*")), tr.deadbeat.analytic.clone()),
            &tr.deadbeat.z,
        );
        l.z_tf(
            id,
            "exam.P4.track.picff",
            &eq(frac(sym("I_a"), sym("I_a*")), tr.pi_cff.analytic.clone()),
            &tr.pi_cff.z,
        );
        l.series("001.P4.response", "exam.P4.picff", &tr.pi_cff.response, true);
        l.series("001.P4.response", "exam.P4.db", &tr.deadbeat.response, true);
    }

    fn disturbance_quantities(&self, l: &mut List) {
        let t = &self.motor.t;
        let two_t = Q::from_integer(2.into()) / t;
        l.real(
            "001.P5.constants",
            "exam.P5.2_over_T",
            frac(n(2), sym("T")),
            zplane_poly::coeff::q_to_f64(&two_t),
        );
        l.unit("rad/s");
        l.seed("10000", None);
        let nyq = std::f64::consts::PI / zplane_poly::coeff::q_to_f64(t);
        l.real("001.P5.constants", "exam.P5.pi_over_T", frac(sym("pi"), sym("T")), nyq);
        l.unit("rad/s");
        l.seed("15708", None);
        let d = &self.nominal.disturbance;
        let (a1, tt) = (self.nsd.a1, zplane_poly::coeff::q_to_f64(t));
        let wa = 2.0 * (1.0 - a1) / (tt * (1.0 + a1));
        let bw = self.params.bandwidth();
        let wp = (2.0 / tt) * (bw * tt / 2.0).tanh();
        let wa_form = frac(
            pr(vec![n(2), one_minus(sym("A_1"))]),
            pr(vec![sym("T"), plus_one_first(sym("A_1"))]),
        );
        l.real("001.P5.db_dist_w", "exam.P5.wA", eq(sym("omega_A"), wa_form), wa);
        l.unit("rad/s");
        l.seed("635.51", None);
        l.real(
            "001.P5.pi_dist_w",
            "exam.P5.wp",
            eq(
                sym("omega_p"),
                pr(vec![
                    frac(n(2), sym("T")),
                    call("tanh", frac(pr(vec![sym("BW"), sym("T")]), n(2))),
                ]),
            ),
            wp,
        );
        l.unit("rad/s");
        l.seed("627.49", None);
        let two_over_t = || frac(n(2), sym("T"));
        let lhs = || frac(of_w("I_a"), of_w("e_dis"));
        let b1t = || pr(vec![sym("B_1"), sym("T")]);
        let num = || pr(vec![sym("w"), corner(two_over_t(), false)]);
        let db_tex = eq(
            lhs(),
            dot(vec![
                frac(b1t(), one_minus(sym("A_1"))).negate(),
                frac(num(), pr(vec![corner(two_over_t(), true), corner(sym("omega_A"), true)])),
            ]),
        );
        let pi_gain = frac(
            b1t(),
            pr(vec![one_minus(sym("A_1")), one_minus(exp(pr(vec![sym("BW"), sym("T")]).negate()))]),
        );
        let pi_tex = eq(
            lhs(),
            dot(vec![
                pi_gain.negate(),
                frac(num(), pr(vec![corner(sym("omega_A"), true), corner(sym("omega_p"), true)])),
            ]),
        );
        let p10000 = "the closed-loop pole at z = 0 maps to w = -2/T: the factor is (w/10000 + 1), the seed's (w/10000 - 1) cancels its numerator";
        loop_quantities(
            l,
            "001.P5.db_dist_w",
            "exam.P5.db",
            &d.deadbeat,
            &db_tex,
            &WSeed {
                kb: Some("7.3168e-05"),
                kb_note: None,
                corner: Some("7.3168e-05"),
                corner_note: Some(
                    "the seed prints 7.3168e-05 w(w/10000 - 1)/((w/10000 - 1)(w/635.51 + 1)); with the pole at w = -10000 the constant of this notation is -7.3168e-05",
                ),
                zeros: &[Some(("10000", None))],
                poles: &[Some(("10000", Some(p10000))), Some(("-635.51", None))],
            },
        );
        let p635 = "both closed-loop poles are stable (z = A1 maps to w = -635.51); the seed's (w/635.51 - 1) is a sign error";
        loop_quantities(
            l,
            "001.P5.pi_dist_w",
            "exam.P5.pi",
            &d.pi,
            &pi_tex,
            &WSeed {
                kb: Some("6.1961e-04"),
                kb_note: Some(
                    "6.19602e-04 rounds to 6.1960e-04: the seed's last digit is off by one",
                ),
                corner: Some("6.1961e-04"),
                corner_note: Some(
                    "the seed prints 6.1961e-04 w(w/10000 - 1)/((w/635.51 - 1)(w/627.49 + 1)); with both poles stable the constant is -6.1960e-04",
                ),
                zeros: &[Some(("10000", None))],
                poles: &[Some(("635.51", Some(p635))), Some(("-627.49", None))],
            },
        );
        let id = "001.P5.dist_100Hz";
        let (mdb, mpi) =
            (d.deadbeat.at_test_frequency.magnitude(), d.pi.at_test_frequency.magnitude());
        l.real(id, "exam.P5.dist.db.mag", dist_mag(), mdb);
        l.unit("A/V");
        l.real(id, "exam.P5.dist.pi.mag", dist_mag(), mpi);
        l.unit("A/V");
        l.claim("deadbeat rejects the 100 Hz disturbance better", mdb < mpi, None);
        l.series("001.P5.response", "exam.P5.db", &d.deadbeat.response, false);
        l.series("001.P5.response", "exam.P5.pi", &d.pi.response, false);
    }

    fn sensitivity_quantities(&self, l: &mut List) {
        let s = &self.sensitivity;
        let id = "001.P6.model_hat";
        l.real(
            id,
            "exam.P6.Rp_hat",
            eq(hat("R_p"), pr(vec![Expr::exact(self.params.rp_hat_factor.clone()), sym("R_p")])),
            zplane_poly::coeff::q_to_f64(&s.model_motor.rp),
        );
        l.unit("ohm");
        let at_hat = |f: &str| Expr::apply(f, vec![hat("R_p")]);
        l.real(id, "exam.P6.A1_hat", eq(hat("A_1"), at_hat("Phi_11")), s.loops.model.a1);
        l.real(id, "exam.P6.B1_hat", eq(hat("B_1"), at_hat("Gamma_1")), s.loops.model.b1);
        l.real(id, "exam.P6.B1_hat_inv", frac(n(1), hat("B_1")), 1.0 / s.loops.model.b1);
        l.real(
            id,
            "exam.P6.zeta_hat",
            eq(hat("zeta"), frac(hat("R_p"), pr(vec![n(2), sym("L_p"), sym("omega_n")]))),
            s.zeta_hat,
        );
        let (tr, di) = (&s.loops.tracking, &s.loops.disturbance);
        let dc1 = "the loop keeps its integrator, so the DC gain is exactly 1 and this constant exactly -1; the seed's value comes from putting the rounded zeros and poles back into the gain";
        let tex = |lp: &Loop, out: &str| {
            Expr::List(vec![
                eq(of_z("G"), lp.analytic.clone()),
                eq(frac(of_w("I_a"), of_w(out)), tustin()),
            ])
        };
        loop_quantities(
            l,
            "001.P6.db_track_w",
            "exam.P6.track.db",
            &tr.deadbeat,
            &tex(&tr.deadbeat, "I_a*"),
            &WSeed {
                kb: None,
                kb_note: None,
                corner: Some("-0.9998"),
                corner_note: Some(dc1),
                zeros: &[Some(("10000", None)), Some(("-2406", None))],
                poles: &[Some(("-4586.6+1982.6i", None))],
            },
        );
        loop_quantities(
            l,
            "001.P6.picff_track_w",
            "exam.P6.track.picff",
            &tr.pi_cff,
            &tex(&tr.pi_cff, "I_a*"),
            &WSeed {
                kb: None,
                kb_note: None,
                corner: Some("-1.0006"),
                corner_note: Some(dc1),
                zeros: &[Some(("10000", None)), Some(("-2406", None)), Some(("-558", None))],
                poles: &[Some(("-10000", None)), Some(("-581+1096i", None))],
            },
        );
        let sign = "magnitude right; with the factor (w/10000 - 1) = -(1 - w/10000) the constant of this notation is negative (the response is +B1 T w at low frequency)";
        loop_quantities(
            l,
            "001.P6.db_dist_w",
            "exam.P6.dist.db",
            &di.deadbeat,
            &tex(&di.deadbeat, "e_dis"),
            &WSeed {
                kb: Some("1.8973e-05"),
                kb_note: None,
                corner: Some("1.8973e-05"),
                corner_note: Some(sign),
                zeros: &[Some(("10000", None))],
                poles: &[Some(("-4586.6+1982.6i", None))],
            },
        );
        loop_quantities(
            l,
            "001.P6.pi_dist_w",
            "exam.P6.dist.pi",
            &di.pi,
            &tex(&di.pi, "e_dis"),
            &WSeed {
                kb: Some("1.6067e-04"),
                kb_note: None,
                corner: Some("1.6067e-04"),
                corner_note: Some(sign),
                zeros: &[Some(("10000", None))],
                poles: &[Some(("-581+1096.4i", None))],
            },
        );
        let id = "001.P6.100Hz";
        let (db, pc) = (tr.deadbeat.at_test_frequency, tr.pi_cff.at_test_frequency);
        for (name, f) in [("exam.P6.track.db", db), ("exam.P6.track.picff", pc)] {
            l.real(id, &format!("{name}.mag"), g_mag(), f.magnitude());
            l.real(id, &format!("{name}.phase"), g_arg(), f.phase());
            l.unit("rad");
            l.real(id, &format!("{name}.err"), g_err(), f.error_magnitude());
        }
        let (mdb, mpi) =
            (di.deadbeat.at_test_frequency.magnitude(), di.pi.at_test_frequency.magnitude());
        l.real(id, "exam.P6.dist.db.mag", dist_mag(), mdb);
        l.unit("A/V");
        l.real(id, "exam.P6.dist.pi.mag", dist_mag(), mpi);
        l.unit("A/V");
        l.claim(
            "deadbeat better for both tracking and disturbance rejection",
            db.error_magnitude() < pc.error_magnitude() && mdb < mpi,
            None,
        );
        l.series("001.P6.response", "exam.P6.track.picff", &tr.pi_cff.response, true);
        l.series("001.P6.response", "exam.P6.track.db", &tr.deadbeat.response, true);
        l.series("001.P6.response", "exam.P6.dist.pi", &di.pi.response, false);
        l.series("001.P6.response", "exam.P6.dist.db", &di.deadbeat.response, false);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_digits_decide_agreement() {
        let c = |x: f64| Complex64::new(x, 0.0);
        assert_eq!(agrees_printed(c(22.87249174), "22.8725"), Some(true));
        assert_eq!(agrees_printed(c(22.87249174), "22.8833"), Some(false));
        assert_eq!(agrees_printed(c(6.196023523e-4), "6.1961e-04"), Some(false));
        assert_eq!(agrees_printed(c(6.196023523e-4), "6.1960e-04"), Some(true));
        assert_eq!(agrees_printed(c(-2406.499274), "-2406"), Some(true));
        assert_eq!(agrees_printed(c(-10000.0), "10000"), Some(false));
        let p = Complex64::new(-4586.620003, 1982.604016);
        assert_eq!(agrees_printed(p, "-4586.6+1982.6i"), Some(true));
        assert_eq!(agrees_printed(p.conj(), "-4586.6+1982.6i"), Some(false));
        assert_eq!(agrees_printed(c(1.0), "about 1"), None);
    }
}
