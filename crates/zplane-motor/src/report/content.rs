//! What the report says: the sections of the seeds, filled from the
//! derivations of [`project`](crate::project) and [`exam`](crate::exam).
//!
//! Every coefficient table comes from the derivations' `quantities()`, in
//! their order, grouped by the golden record id (`000.B1.*` goes to B-1,
//! `001.P4.*` to exam problem 4); a quantity whose id names no section goes
//! to a last section, so nothing derived is left out. The equations and
//! figures come from the typed results.

use std::f64::consts::PI;

use zplane_plot::{
    PlotError, PlotOptions, Series, Trace, bode_overlay_svg, bode_svg, overlay_svg, sampled_svg,
};
use zplane_poly::FieldCoeff;
use zplane_poly::expr::{Accent, Digits, Expr, NumFormat, Rel};
use zplane_tf::analysis::{bode, log_grid};
use zplane_tf::{Domain, Tf, TfError, Z, ZpkOptions};

use super::doc::{Block, Document, Figure, Section};
use super::error::ReportError;
use super::format::{fmt_sig, number_format};
use super::json::param_unit;
use crate::exam::{Exam, Loop, Response};
use crate::project::{
    C1Input, ProblemA1, ProblemA2, ProblemB1, ProblemB2, ProblemB3, ProblemC1, motor_symbol,
};
use crate::prose::m::{
    abs, bracket, call, dot, eq, exp, frac, hat, hold_integral, n, of_k, of_w, of_z, one_minus,
    paren, plus_one, pow, pr, rel, s as sym, sub, sum, unit, x,
};
use crate::prose::{Formula, Inline, Prose, prose};
use crate::{DcMotor, MotorError, ParamName, Quantity, Study, Value};

/// The file name [`write_report`](super::write_report) writes in its
/// directory.
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::report::REPORT_FILE, "index.html");
/// ```
pub const REPORT_FILE: &str = "index.html";

/// Series longer than this are drawn, not tabulated.
const TABLE_SERIES_MAX: usize = 10;

/// Every derived quantity of the case study: the course project (A-1 …
/// C-1), then the exam (problems 1–6), in reading order.
///
/// # Errors
/// The errors of the derivations.
///
/// # Examples
/// ```
/// let qs = zplane_motor::report::quantities(&zplane_motor::DcMotor::default())?;
/// assert!(qs.iter().any(|q| q.id == "000.B1.wn"));
/// assert!(qs.iter().any(|q| q.id.starts_with("001.P4")));
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn quantities(motor: &DcMotor) -> Result<Vec<Quantity>, MotorError> {
    Ok(Study::derive(motor)?.quantities().to_vec())
}

/// The sections in reading order: anchor and heading (a formula, if any,
/// follows the words: see [`title`]).
const SECTIONS: [(&str, &str); 13] = [
    ("A-1", "Problem A-1: position and speed from the armature current (method #1)"),
    ("A-2", "Problem A-2: the electrical subsystem "),
    ("B-1", "Problem B-1: the whole motor with back EMF, equations (4) and (5)"),
    ("B-2", "Problem B-2: the blocks of Fig. 4"),
    ("B-3", "Problem B-3: why Fig. 2 and Fig. 3 in cascade are not Fig. 4"),
    ("C-1", "Problem C-1: Fig. 4 against Fig. 5 in time"),
    ("NSD", "Exam: the plant "),
    ("P1", "Exam problem 1: PI control by direct design"),
    ("P2", "Exam problem 2: deadbeat control"),
    ("P3", "Exam problem 3: the one-step delay"),
    ("P4", "Exam problem 4: command tracking with feedforward"),
    ("P5", "Exam problem 5: disturbance rejection"),
    ("P6", "Exam problem 6: parameter sensitivity, "),
];

/// A section's heading: its words, and the formula of the three that end
/// in one.
fn title(id: &str, words: &str) -> Prose {
    match id {
        "A-2" => prose![words, of_z("NSD"), " with a hold (method #2)"],
        "NSD" => prose![words, of_z("NSD")],
        "P6" => prose![words, rp_hat()],
        _ => words.into(),
    }
}

/// `R̂_p = 4 R_p`, the model of problem 6.
fn rp_hat() -> Expr {
    eq(hat("R_p"), pr(vec![n(4), sym("R_p")]))
}

/// `I_a/I_a*`, the tracking function.
fn track() -> Expr {
    frac(sym("I_a"), sym("I_a*"))
}

/// The golden-id prefix of a section's quantities.
fn section_prefix(id: &str) -> String {
    match id {
        "NSD" => "001.NSD".to_string(),
        p if p.starts_with('P') => format!("001.{p}"),
        p => format!("000.{}", p.replace('-', "")),
    }
}

/// Whether a quantity belongs in a coefficient table (long series are
/// figures instead).
fn tabulated(q: &Quantity) -> bool {
    !matches!(&q.value, Value::Series(y) if y.len() > TABLE_SERIES_MAX)
}

fn plot_error(figure: &str) -> impl Fn(PlotError) -> MotorError + '_ {
    move |error| MotorError::Report(ReportError::Plot { figure: figure.to_string(), error })
}

fn time_opts() -> PlotOptions {
    PlotOptions { width: 900, height: 400, title: None }
}

/// A time figure: sampled signals drawn as lines through their samples.
fn time_figure(
    id: &str,
    caption: Prose,
    curves: &[(&str, &Vec<f64>)],
    period: f64,
) -> Result<Figure, MotorError> {
    let series: Vec<Series> = curves.iter().map(|(l, y)| Series::new(*l, y.to_vec())).collect();
    let svg = overlay_svg(&series, Some(period), &time_opts()).map_err(plot_error(id))?;
    Ok(Figure { id: id.to_string(), caption, svg })
}

/// A Bode figure of one or several functions of the same domain.
fn bode_figure<D: Domain, C: FieldCoeff + zplane_poly::ToComplex>(
    id: &str,
    caption: Prose,
    curves: &[(&str, &Tf<D, C>)],
    grid: &[f64],
    nyquist: Option<f64>,
) -> Result<Figure, MotorError> {
    let data = curves
        .iter()
        .map(|(label, g)| Ok((*label, bode(*g, grid)?)))
        .collect::<Result<Vec<_>, MotorError>>()?;
    let opts = PlotOptions { width: 900, height: 620, title: None };
    let svg = if let [(_, b)] = data.as_slice() {
        bode_svg(b, nyquist, &opts)
    } else {
        let refs: Vec<(&str, &zplane_tf::analysis::Bode)> =
            data.iter().map(|(l, b)| (*l, b)).collect();
        bode_overlay_svg(&refs, nyquist, &opts)
    }
    .map_err(plot_error(id))?;
    Ok(Figure { id: id.to_string(), caption, svg })
}

/// Tracking figures of one loop: command and current overlaid, then the
/// error.
fn tracking_figures(
    s: &mut Section,
    id: &str,
    what: &str,
    r: &Response,
    t: f64,
) -> Result<(), MotorError> {
    s.figure(time_figure(
        &format!("{id}-track"),
        prose![what, ": command ", of_k("i_a*"), " and current ", of_k("i_a"), " (A)."],
        &[("i_a*(k), command", &r.input), ("i_a(k), current", &r.output)],
        t,
    )?);
    s.figure(time_figure(
        &format!("{id}-error"),
        prose![
            what,
            ": tracking error ",
            eq(of_k("i_err"), sub(of_k("i_a*"), of_k("i_a"))),
            " (A)."
        ],
        &[("i_err(k)", &r.error)],
        t,
    )?);
    Ok(())
}

/// `num(z)/den(z)`, the left side of a pulse transfer function.
fn ratio(num: &str, den: &str) -> Expr {
    Expr::frac(of_z(num), of_z(den))
}

/// The `z^-1` form of `g` and its number format: `digits` significant
/// digits, or every digit of exact and symbolic coefficients for `None`.
fn zinv_form<C: FieldCoeff>(g: &Tf<Z, C>, digits: Option<usize>) -> (Expr, NumFormat) {
    let form = g.zinv().latex();
    (form.to_expr(), form.number_format(digits))
}

/// The zero-pole-gain form of `g` to four decimals, as the exam prints it.
fn zpk4(g: &Tf<Z, f64>) -> Result<(Expr, NumFormat), TfError> {
    let opts = ZpkOptions { digits: Some(Digits::Decimals(4)), ..Default::default() };
    let form = g.zpk_with(opts)?.latex();
    Ok((form.to_expr(), form.number_format()))
}

/// `lhs = rhs` as a displayed formula.
fn equation(s: &mut Section, lhs: Expr, (rhs, format): (Expr, NumFormat)) {
    s.formula(Expr::equation(lhs, rhs), format);
}

/// `label  lhs = rhs` as a displayed formula.
fn labelled(s: &mut Section, label: &str, lhs: Expr, (rhs, format): (Expr, NumFormat)) {
    s.formula(Expr::labelled(label, Expr::equation(lhs, rhs)), format);
}

/// A small number with two significant digits: words when it prints in
/// fixed point, an inline formula in scientific notation (`2.0 × 10^-14`).
fn sci(v: f64) -> Inline {
    let f = number_format(2);
    let s = fmt_sig(v, 2);
    if s.contains('e') { Inline::Math(Formula::new(x(v), f)) } else { Inline::Text(s) }
}

/// `B_1 z^-1/(1 - A_1 z^-1)`, the electrical block.
fn nsd_form() -> Expr {
    let zi = || pow(sym("z"), -1);
    frac(pr(vec![sym("B_1"), zi()]), one_minus(pr(vec![sym("A_1"), zi()])))
}

/// `kT`, the sampling instants.
fn kt() -> Expr {
    pr(vec![sym("k"), sym("T")])
}

fn peak(y: &[f64]) -> f64 {
    y.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// The amplitude of a sampled response over its last period of `hz` (its
/// steady state), or over the whole record when it is shorter.
fn steady_amplitude(y: &[f64], t: f64, hz: f64) -> f64 {
    let n = ((1.0 / (hz * t)).round() as usize).clamp(1, y.len().max(1));
    peak(&y[y.len().saturating_sub(n)..])
}

/// The frequency grid of the report's Bode plots: 10 rad/s to just below
/// `π/T` for z-domain functions.
fn z_grid(t: f64) -> Vec<f64> {
    log_grid(10.0, 0.999 * PI / t, 400)
}

/// The grid of the w-plane plots, in the w-plane frequency `v`, up to
/// `10 · 2/T`.
fn w_grid(t: f64) -> Vec<f64> {
    log_grid(10.0, 20.0 / t, 400)
}

/// The report as a [`Document`]: the motor, then one section per problem
/// ([`Study::document`] for a study already derived).
///
/// # Errors
/// The errors of the derivations and of drawing the figures.
///
/// # Examples
/// ```
/// let doc = zplane_motor::report::document(&zplane_motor::DcMotor::default())?;
/// assert!(doc.sections.iter().any(|s| s.id == "B-3"));
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn document(motor: &DcMotor) -> Result<Document, MotorError> {
    Study::derive(motor)?.document()
}

/// The report of a derived study: every table, equation and figure read
/// from it, nothing derived again.
pub(crate) fn document_of(study: &Study) -> Result<Document, MotorError> {
    let (motor, project, exam) = (study.motor(), study.project(), study.exam());
    let qs = study.quantities();
    let seed_motor = *motor == DcMotor::default();
    let mut doc = Document {
        title: "The DC-motor case study".to_string(),
        intro: intro(motor, seed_motor),
        sections: Vec::new(),
    };
    let t = motor.get_f64(ParamName::T);
    let mut used = vec![false; qs.len()];
    for (id, words) in SECTIONS {
        let mut s = Section::new(id, title(id, words));
        let prefix = section_prefix(id);
        let mine: Vec<Quantity> = qs
            .iter()
            .zip(used.iter_mut())
            .filter(|(q, _)| q.id == prefix || q.id.starts_with(&format!("{prefix}.")))
            .map(|(q, u)| {
                *u = true;
                q.clone()
            })
            .filter(tabulated)
            .collect();
        match id {
            "A-1" => a1(&mut s, &project.a1)?,
            "A-2" => a2(&mut s, &project.a2)?,
            "B-1" => b1(&mut s, project.b1())?,
            "B-2" => b2(&mut s, &project.b2)?,
            "B-3" => b3(&mut s, &project.b3, t)?,
            "C-1" => {}
            "NSD" => nsd(&mut s, exam),
            "P1" => p1(&mut s, exam, t)?,
            "P2" => p2(&mut s, exam),
            "P3" => p3(&mut s, exam, t)?,
            "P4" => p4(&mut s, exam, t)?,
            "P5" => p5(&mut s, exam, t)?,
            "P6" => p6(&mut s, exam, t)?,
            _ => {}
        }
        if !mine.is_empty() {
            s.heading("Coefficients");
            s.quantities(mine);
        }
        if id == "C-1" {
            c1(&mut s, &project.c1, t)?;
        }
        if !s.blocks.is_empty() {
            doc.sections.push(s);
        }
    }
    let rest: Vec<Quantity> = qs
        .iter()
        .zip(&used)
        .filter(|(q, u)| !**u && tabulated(q))
        .map(|(q, _)| q.clone())
        .collect();
    if !rest.is_empty() {
        let mut s = Section::new("other", "Other results");
        s.quantities(rest);
        doc.sections.push(s);
    }
    Ok(doc)
}

fn intro(m: &DcMotor, seed_motor: bool) -> Vec<Block> {
    let mut blocks = vec![Block::Text(Prose::from(
        "The discrete-time models of a permanent-magnet DC motor (the course project, seed 000) \
         and the digital control of its armature current (the final exam, seed 001), derived \
         by zplane. Each problem gives its analytic result, the numeric value for the motor \
         below, the value the seed prints and whether the two agree; where the seed is wrong, \
         the table says why. Values are shown to 10 significant digits.",
    ))];
    if !seed_motor {
        let jm = dot(vec![x(0.015), pow(n(10), -3)]);
        blocks.push(Block::Notice(prose![
            "This motor is not the seeds' motor: every value is derived for the parameters \
             below, while the columns headed “seed prints” quote the seeds, which refer to \
             their own motor (",
            eq(sym("R_p"), unit(x(2.6), "Ω")),
            ", ",
            eq(sym("L_p"), unit(x(4.3), "mH")),
            ", ",
            eq(eq(sym("K_T"), sym("K_e")), x(0.14)),
            ", ",
            eq(sym("J_m"), unit(jm, "kg m²")),
            ", ",
            eq(sym("T"), unit(x(0.2), "ms")),
            "); no agreement is claimed.",
        ]));
    }
    let changed = |p: ParamName| {
        if m.param(p) == DcMotor::default().param(p) {
            String::new()
        } else {
            format!("changed (seeds: {})", DcMotor::default().param(p))
        }
    };
    let rows = ParamName::ALL
        .iter()
        .map(|&p| {
            let mut row: Vec<Prose> = vec![
                sym(motor_symbol(p).name()).into(),
                m.param(p).to_string().into(),
                fmt_sig(m.get_f64(p), 10).into(),
                param_unit(p).into(),
            ];
            if !seed_motor {
                row.push(changed(p).into());
            }
            row
        })
        .collect();
    let mut header: Vec<Prose> =
        ["Parameter", "Exact", "Decimal", "Unit"].iter().map(|&s| s.into()).collect();
    if !seed_motor {
        header.push("Note".into());
    }
    blocks.push(Block::Heading("The motor".into()));
    blocks.push(Block::Table { header, rows });
    blocks
}

fn a1(s: &mut Section, a: &ProblemA1) -> Result<(), MotorError> {
    let newton = eq(
        pr(vec![sym("J_m"), Expr::accent(Accent::Ddot, sym("theta"))]),
        pr(vec![sym("K_T"), sym("i_a")]),
    );
    s.text(prose![
        "Method #1 holds the armature current over each sample period. Integrating ",
        newton,
        " over one period gives the difference equations of the position and the speed, and \
         their Z-transforms the blocks of Fig. 2.",
    ]);
    s.heading("Difference equations");
    for e in [
        a.theta_eq_sym.to_expr(),
        a.theta_eq.to_expr(),
        a.omega_eq_sym.to_expr(),
        a.omega_eq.to_expr(),
    ] {
        s.formula(e, NumFormat::default());
    }
    s.heading("Pulse transfer functions");
    equation(s, ratio("Theta", "I_a"), zinv_form(&a.theta_over_ia_sym, None));
    equation(s, ratio("Theta", "I_a"), zinv_form(&a.theta_over_ia, Some(6)));
    equation(s, ratio("Omega_m", "I_a"), zinv_form(&a.omega_over_ia_sym, None));
    equation(s, ratio("Omega_m", "I_a"), zinv_form(&a.omega_over_ia, Some(6)));
    equation(s, ratio("Theta", "Omega_m"), zinv_form(&a.theta_over_omega_sym, None));
    Ok(())
}

fn a2(s: &mut Section, a: &ProblemA2) -> Result<(), MotorError> {
    let hold = frac(one_minus(exp(pr(vec![sym("s"), sym("T")]).negate())), sym("s"));
    let rl = frac(n(1), sum(vec![pr(vec![sym("L_p"), sym("s")]), sym("R_p")]));
    s.text(prose![
        "Method #2 puts a zero-order hold in front of the RL circuit alone, ",
        dot(vec![hold, rl]),
        ", with the back EMF ",
        sym("e_b"),
        " treated as a second input: the block of Fig. 3.",
    ]);
    let lhs = Expr::equation(
        of_z("NSD"),
        Expr::frac(of_z("I_a"), Expr::sum(vec![of_z("E_a"), of_z("E_b").negate()])),
    );
    s.formula(Expr::equation(lhs, a.nsd_sym.to_expr()), NumFormat::default());
    equation(s, of_z("NSD"), zinv_form(&a.nsd, Some(6)));
    s.heading("Difference equation");
    let (ia, input) = (sym("i_a"), paren(sub(sym("e_a"), sym("e_b"))));
    s.formula(a.eq_sym.to_expr_with(&ia, &input), NumFormat::default());
    s.formula(a.eq.to_expr_with(&ia, &input), a.eq.number_format(Some(6)));
    Ok(())
}

fn b1(s: &mut Section, b: &ProblemB1) -> Result<(), MotorError> {
    let wn = || sym("omega_n");
    let char_poly =
        sum(vec![pow(sym("s"), 2), pr(vec![n(2), sym("zeta"), wn(), sym("s")]), pow(wn(), 2)]);
    let wn_form =
        call("sqrt", frac(pr(vec![sym("K_e"), sym("K_T")]), pr(vec![sym("J_m"), sym("L_p")])));
    s.text(prose![
        "With the back EMF in the loop the motor is a second-order system, ",
        char_poly,
        " with ",
        eq(wn(), wn_form),
        " and ",
        eq(sym("zeta"), frac(sym("R_p"), pr(vec![n(2), wn(), sym("L_p")]))),
        ". Holding ",
        sym("e_a"),
        " over a period and inverting the Laplace transforms at ",
        eq(sym("t"), sym("T")),
        " gives the coefficients ",
        sym("C_1T"),
        ", ",
        sym("C_2T"),
        ", ",
        sym("C_3T"),
        " of equations (4) and (5). The seed's erratum of the handout is right: the leading \
         factor of ",
        sym("C_3t"),
        " is 1, not ",
        wn(),
        ".",
    ]);
    for i in 1..=3 {
        s.formula(eq(sym(&format!("C_{i}T")), b.c_expr(i)), NumFormat::default());
    }
    s.heading("Equations (4) and (5)");
    for e in [&b.eq4, &b.eq5] {
        s.formula(e.to_expr_symbolic(), NumFormat::default());
        s.formula(e.to_expr(), number_format(4));
    }
    let state = bracket(Expr::List(vec![sym("i_a"), sym("omega_m")]));
    s.text(prose![
        "Cross-check: the same coefficients are the entries of the exact zero-order-hold \
         matrices ",
        eq(sym("Phi"), exp(pr(vec![sym("A"), sym("T")]))),
        " and ",
        eq(sym("Gamma"), hold_integral()),
        " of the two-state model ",
        eq(sym("x"), state),
        ".",
    ]);
    Ok(())
}

fn b2(s: &mut Section, b: &ProblemB2) -> Result<(), MotorError> {
    let block =
        eq(frac(sym("I_a"), sub(sym("E_a"), pr(vec![sym("K_e"), sym("Omega_m")]))), nsd_form());
    s.text(prose![
        "Equations (4) and (5), Z-transformed, are the blocks of Fig. 4: the electrical block ",
        block,
        " and the mechanical block ",
        frac(sym("Omega_m"), sym("I_a")),
        "; closing the back-EMF loop reproduces the exact pulse transfer functions of the motor.",
    ]);
    equation(s, ratio("I_a", "E_a"), zinv_form(&b.ia_over_ea, Some(6)));
    equation(s, ratio("Omega_m", "E_a"), zinv_form(&b.w_over_ea, Some(6)));
    Ok(())
}

fn b3(s: &mut Section, b: &ProblemB3, t: f64) -> Result<(), MotorError> {
    s.text(b.explanation);
    labelled(s, "cascade:", ratio("Omega_m", "E_a"), zinv_form(&b.cascade_w_over_ea, Some(6)));
    labelled(s, "exact:", ratio("Omega_m", "E_a"), zinv_form(&b.exact_w_over_ea, Some(6)));
    s.figure(time_figure(
        "B3-step",
        prose![
            "Speed ",
            Expr::apply("omega_m", vec![kt()]),
            " (rad/s) for a unit step of ",
            sym("e_a"),
            ": the cascade of Fig. 3 and Fig. 2 against the exact model of Fig. 4. Largest \
             difference: ",
            sci(b.max_step_difference),
            " of the peak.",
        ],
        &[("cascade of Fig. 3 and Fig. 2", &b.step_cascade), ("exact (Fig. 4)", &b.step_exact)],
        t,
    )?);
    Ok(())
}

fn c1(s: &mut Section, c: &ProblemC1, t: f64) -> Result<(), MotorError> {
    s.heading("Responses");
    s.text(
        "Fig. 4 (the discrete model) and Fig. 5 (the continuous motor driven through a \
         sampler and a zero-order hold, integrated on a fine grid) are run on the seed's three \
         inputs. The lines are Fig. 5's continuous signals, the stems Fig. 4's samples: \
         they meet at every sampling instant.",
    );
    for (i, r) in c.runs.iter().enumerate() {
        let what = match r.input {
            C1Input::StepFrom2T => prose![
                eq(Expr::apply("e_a", vec![kt()]), n(1)),
                " from ",
                eq(kt(), pr(vec![n(2), sym("T")]))
            ],
            C1Input::Cosine { .. } => r.input.to_expr().into(),
        };
        let tag = ["a", "b", "c"].get(i).copied().unwrap_or("x");
        let diff = sci(r.max_difference);
        for (sig, unit, f4, f5) in
            [("i_a", "A", &r.fig4_ia, &r.fig5.ia), ("omega_m", "rad/s", &r.fig4_w, &r.fig5.w)]
        {
            let plain = if sig == "i_a" { "i_a" } else { "ω_m" };
            let id = format!("C1-{tag}-{}", if sig == "i_a" { "ia" } else { "wm" });
            let svg = sampled_svg(
                &[Trace::new(
                    format!("{plain}(t), Fig. 5 (continuous motor, hold)"),
                    r.fig5.t.clone(),
                    f5.clone(),
                )],
                &[Series::new(format!("{plain}(kT), Fig. 4 (discrete model)"), f4.clone())],
                t,
                &time_opts(),
            )
            .map_err(plot_error(&id))?;
            s.figure(Figure {
                id,
                caption: Prose(
                    [
                        vec![Inline::from(format!("({tag}) "))],
                        what.0.clone(),
                        prose![
                            ": ",
                            sym(sig),
                            format!(
                                " ({unit}) of Fig. 5 between the samples and of Fig. 4 at the \
                                 sampling instants; largest difference at "
                            ),
                            eq(sym("t"), kt()),
                            ": ",
                            diff.clone(),
                            " of the peak."
                        ]
                        .0,
                    ]
                    .concat(),
                ),
                svg,
            });
        }
    }
    Ok(())
}

fn nsd(s: &mut Section, e: &Exam) {
    s.text(prose![
        "The exam's plant is the electrical block of Fig. 4, ",
        eq(of_z("NSD"), nsd_form()),
        " with ",
        eq(sym("A_1"), sym("Phi_11")),
        " and ",
        eq(sym("B_1"), sym("Gamma_1")),
        " of the exact hold, the back EMF acting as an outer path; not the RL-only model of A-2 \
         (its numbers, 0.8861 and 0.0438, are ruled out by the exam's 0.8805 and 22.8725).",
    ]);
    equation(s, of_z("NSD"), zinv_form(&e.nsd.tf, Some(6)));
}

fn p1(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let k = || sym("K");
    let bw = dot(vec![pr(vec![n(2), sym("pi")]), unit(n(100), "rad/s")]);
    let clp = pr(vec![pow(sym("NSD"), -1), frac(sym("G_dr"), one_minus(sym("G_dr")))]);
    s.text(prose![
        "Direct design: the closed loop ",
        track(),
        " is to be the first-order low-pass ",
        eq(of_z("G_dr"), frac(k(), sub(sym("z"), one_minus(k())))),
        " with ",
        eq(k(), one_minus(exp(dot(vec![sym("BW"), sym("T")]).negate()))),
        ", ",
        eq(sym("BW"), bw),
        "; then ",
        eq(sym("C_LP"), clp),
        " is a PI controller.",
    ]);
    s.formula(eq(of_z("C_LP"), e.pi.analytic.clone()), NumFormat::default());
    equation(s, of_z("C_LP"), zpk4(&e.pi.controller)?);
    equation(s, of_z("G_dr"), zpk4(&e.pi.closed_loop)?);
    let bw = e.pi.bandwidth.map_or_else(|| "none".to_string(), |b| fmt_sig(b, 6));
    let open = || pr(vec![sym("C_LP"), sym("NSD")]);
    s.figure(bode_figure(
        "P1-bode",
        prose![
            "Bode diagram of the closed loop ",
            frac(open(), sum(vec![n(1), open()])),
            format!("; its −3 dB bandwidth is {bw} rad/s."),
        ],
        &[("closed loop", &e.pi.closed_loop)],
        &z_grid(t),
        Some(PI / t),
    )?);
    Ok(())
}

fn p2(s: &mut Section, e: &Exam) {
    s.text(prose![
        "Deadbeat: the closed loop is to be ",
        eq(of_z("G_dr"), pow(sym("z"), -1)),
        ", the fastest response a sampled loop can have. The controller has the PI \
         controller's pole and zero and a larger gain.",
    ]);
    s.formula(eq(of_z("C_db"), e.deadbeat.analytic.clone()), NumFormat::default());
    if let Ok(z) = zpk4(&e.deadbeat.controller) {
        equation(s, of_z("C_db"), z);
    }
    let open = || Expr::product(vec![Expr::symbol("C_db"), Expr::symbol("NSD")]);
    let lhs = Expr::frac(open(), Expr::sum(vec![Expr::int(1), open()]));
    equation(s, lhs, (e.deadbeat.closed_loop.to_expr(), NumFormat::default()));
}

fn p3(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let d = &e.one_step_delay;
    s.text(prose![
        "With deadbeat control the current follows a 1 A / 100 Hz sine command one sample \
         late. Removing that delay would need ",
        eq(of_z("G_dr"), n(1)),
        ", which no feedback controller can give:",
    ]);
    s.formula(d.argument.clone(), NumFormat::default());
    s.text(format!(
        "zplane's direct design says so as an error value: “{}”. A delay-free target other \
         than 1 fails too: “{}”.",
        d.error, d.faster_than_plant
    ));
    tracking_figures(s, "P3", "Deadbeat control, 1 A / 100 Hz command", &d.deadbeat_response, t)
}

fn p4(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let f = &e.feedforward;
    s.text(prose![
        "The ideal feedforward ",
        eq(pow(of_z("NSD"), -1), frac(sub(sym("z"), sym("A_1")), sym("B_1"))),
        " is not causal (it needs ",
        Expr::apply("i_a*", vec![plus_one(sym("k"))]),
        "); delayed by one sample it is the current feedforward ",
        of_z("CFF"),
        ", added to the PI loop.",
    ]);
    s.formula(eq(of_z("CFF"), f.analytic.clone()), NumFormat::default());
    if let Ok(z) = zpk4(&f.controller) {
        equation(s, of_z("CFF"), z);
    }
    let tr = &e.nominal.tracking;
    for (label, l) in [("PI + CFF:", &tr.pi_cff), ("deadbeat:", &tr.deadbeat)] {
        s.formula(Expr::labelled(label, eq(track(), l.analytic.clone())), NumFormat::default());
    }
    let rows = [("PI + CFF", &tr.pi_cff), ("deadbeat", &tr.deadbeat)]
        .into_iter()
        .map(|(name, l)| {
            let amplitude = steady_amplitude(&l.response.error, t, l.at_test_frequency.hz);
            tracking_row(name, l, fmt_sig(amplitude, 4))
        })
        .collect();
    s.text("At the command's frequency:");
    s.blocks.push(Block::Table {
        header: tracking_header("simulated error amplitude (A)".into()),
        rows,
    });
    s.text(
        "PI + CFF has the larger amplitude but the smaller phase lag and the smaller error; a \
         delay remains, because the causal CFF carries one sample of delay and the feedback \
         loop cannot remove it (problem 3).",
    );
    tracking_figures(s, "P4", "PI + CFF, 1 A / 100 Hz command", &tr.pi_cff.response, t)?;
    s.figure(time_figure(
        "P4-error-compare",
        prose!["Tracking error ", of_k("i_err"), " (A) of PI + CFF and of deadbeat control."],
        &[("PI + CFF", &tr.pi_cff.response.error), ("deadbeat", &tr.deadbeat.response.error)],
        t,
    )?);
    s.figure(bode_figure(
        "P4-bode",
        prose![
            "Bode diagrams of the tracking functions ",
            track(),
            " of PI + CFF and of deadbeat control."
        ],
        &[("PI + CFF", &tr.pi_cff.z), ("deadbeat", &tr.deadbeat.z)],
        &z_grid(t),
        Some(PI / t),
    )?);
    Ok(())
}

/// The header of a table of tracking loops at the test frequency: the
/// control, `|T|`, its phase, `|1 - T|`, then `last`.
fn tracking_header(last: Prose) -> Vec<Prose> {
    vec![
        "Control".into(),
        abs(track()).into(),
        "phase".into(),
        abs(one_minus(track())).into(),
        last,
    ]
}

/// A row of [`tracking_header`]'s table: `name`, the tracking function's
/// magnitude (6 digits), phase (degrees, 4 digits) and error magnitude
/// (6 digits) at the test frequency, then `last`.
fn tracking_row(name: &str, l: &Loop, last: String) -> Vec<Prose> {
    let p = &l.at_test_frequency;
    [
        name.to_string(),
        fmt_sig(p.magnitude(), 6),
        format!("{}°", fmt_sig(p.phase().to_degrees(), 4)),
        fmt_sig(p.error_magnitude(), 6),
        last,
    ]
    .into_iter()
    .map(Prose::from)
    .collect()
}

fn w_forms(s: &mut Section, label: &str, l: &Loop) {
    s.formula(Expr::labelled(&format!("{label}:"), l.w.form.expr.clone()), l.w.form.format);
}

fn p5(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let d = &e.nominal.disturbance;
    let two_t = || frac(n(2), sym("T"));
    let v = rel(
        eq(sym("v"), pr(vec![two_t(), call("tan", frac(pr(vec![sym("omega"), sym("T")]), n(2)))])),
        Rel::Approx,
        sym("omega"),
    );
    s.text(prose![
        "A 1 V / 100 Hz voltage disturbance ",
        sym("e_dis"),
        " enters at the plant input: ",
        eq(
            frac(sym("I_a"), sym("e_dis")),
            frac(sym("NSD"), sum(vec![n(1), pr(vec![sym("C_c"), sym("NSD")])]))
        ),
        " (the feedforward does not act on it). In the w-plane, ",
        eq(sym("w"), pr(vec![two_t(), frac(sub(sym("z"), n(1)), plus_one(sym("z")))])),
        ", the functions are rational in ",
        eq(sym("w"), pr(vec![sym("j"), sym("v")])),
        " again, with ",
        v,
        " for ",
        rel(sym("omega"), Rel::MuchLess, frac(sym("pi"), sym("T"))),
        ":",
    ]);
    w_forms(s, "deadbeat", &d.deadbeat);
    w_forms(s, "PI", &d.pi);
    let corner = |c: Expr| paren(sub(frac(sym("w"), c), n(1)));
    s.text(prose![
        "The seed's (5.5)–(5.8) print the factor ",
        corner(x(10000.0)),
        " in the denominator of the deadbeat form and ",
        corner(x(635.51)),
        " in the PI form: both are sign errors (the closed-loop poles are stable, at ",
        eq(sym("w"), two_t().negate()),
        " and ",
        eq(sym("w"), x(-635.51)),
        "), as the coefficient table notes.",
    ]);
    let rows = [("deadbeat", &d.deadbeat), ("PI (+ CFF)", &d.pi)]
        .into_iter()
        .map(|(name, l)| {
            vec![
                name.into(),
                fmt_sig(l.at_test_frequency.magnitude(), 6).into(),
                fmt_sig(steady_amplitude(&l.response.output, t, 100.0), 4).into(),
            ]
        })
        .collect();
    s.blocks.push(Block::Table {
        header: vec![
            "Control".into(),
            prose![abs(frac(sym("I_a"), sym("e_dis"))), " at 100 Hz (A/V)"],
            prose!["simulated ", sym("i_a"), " amplitude (A)"],
        ],
        rows,
    });
    let ebt = || exp(pr(vec![sym("BW"), sym("T")]));
    s.text(prose![
        "At low frequencies deadbeat rejects the disturbance better (its gain lacks the factor ",
        rel(frac(ebt(), sub(ebt(), n(1))), Rel::Gt, n(1)),
        "); at high frequencies PI does (its corners are lower). At 100 Hz deadbeat is better, \
         as the simulation confirms.",
    ]);
    s.figure(bode_figure(
        "P5-bode",
        prose![
            "Bode diagrams of ",
            frac(of_w("I_a"), of_w("e_dis")),
            " in the w-plane (frequency axis ",
            sym("v"),
            ", rad/s) with deadbeat and with PI control."
        ],
        &[("deadbeat", &d.deadbeat.w.tf), ("PI", &d.pi.w.tf)],
        &w_grid(t),
        None,
    )?);
    s.figure(time_figure(
        "P5-response",
        prose![
            "Armature current ",
            of_k("i_a"),
            " (A) caused by the 1 V / 100 Hz disturbance, with deadbeat and with PI control."
        ],
        &[("deadbeat", &d.deadbeat.response.output), ("PI", &d.pi.response.output)],
        t,
    )?);
    s.figure(time_figure(
        "P5-disturbance",
        prose!["The disturbance ", of_k("e_dis"), " (V)."],
        &[("e_dis(k)", &d.deadbeat.response.input)],
        t,
    )?);
    Ok(())
}

fn p6(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let p = &e.sensitivity;
    let l = &p.loops;
    let value = |name: &str, v: f64, digits: usize| {
        Formula::new(eq(hat(name), x(v)), number_format(digits))
    };
    s.text(prose![
        "The controllers are designed from a model with ",
        rp_hat(),
        " (",
        value("A_1", l.model.a1, 6),
        ", ",
        value("B_1", l.model.b1, 6),
        ", ",
        value("zeta", p.zeta_hat, 4),
        ": overdamped), while the plant keeps ",
        Expr::List(vec![sym("A_1"), sym("B_1")]),
        ". The loops are the same code as problems 4 and 5.",
    ]);
    s.heading("Command tracking, (6.1) and (6.2)");
    w_forms(s, "deadbeat", &l.tracking.deadbeat);
    w_forms(s, "PI + CFF", &l.tracking.pi_cff);
    s.heading("Disturbance rejection, (6.3) and (6.4)");
    w_forms(s, "deadbeat", &l.disturbance.deadbeat);
    w_forms(s, "PI", &l.disturbance.pi);
    s.text(prose![
        "Both tracking functions keep a DC gain of exactly 1 (the integrator stays in the \
         loop), so their Bode-form gain is exactly −1 in the exam's notation; the seed's \
         −0.9998 and −1.0006 come from rounded corner frequencies. The feedforward relies on \
         the model and suffers most: with the wrong ",
        hat("R_p"),
        " deadbeat tracks better, and it also rejects the disturbance better.",
    ]);
    let rows = [
        ("deadbeat", &l.tracking.deadbeat, &l.disturbance.deadbeat),
        ("PI + CFF", &l.tracking.pi_cff, &l.disturbance.pi),
    ]
    .into_iter()
    .map(|(name, a, b)| tracking_row(name, a, fmt_sig(b.at_test_frequency.magnitude(), 6)))
    .collect();
    s.blocks.push(Block::Table {
        header: tracking_header(prose![abs(frac(sym("I_a"), sym("e_dis"))), " (A/V)"]),
        rows,
    });
    let grid = w_grid(t);
    s.figure(bode_figure(
        "P6-track-bode",
        prose![
            "Tracking ",
            frac(of_w("I_a"), of_w("I_a*")),
            " with ",
            rp_hat(),
            ", w-plane: (6.1) deadbeat and (6.2) PI + CFF."
        ],
        &[
            ("deadbeat (6.1)", &l.tracking.deadbeat.w.tf),
            ("PI + CFF (6.2)", &l.tracking.pi_cff.w.tf),
        ],
        &grid,
        None,
    )?);
    s.figure(bode_figure(
        "P6-dist-bode",
        prose![
            "Disturbance ",
            frac(of_w("I_a"), of_w("e_dis")),
            " with ",
            rp_hat(),
            ", w-plane: (6.3) deadbeat and (6.4) PI."
        ],
        &[("deadbeat (6.3)", &l.disturbance.deadbeat.w.tf), ("PI (6.4)", &l.disturbance.pi.w.tf)],
        &grid,
        None,
    )?);
    s.figure(time_figure(
        "P6-error",
        prose![
            "Tracking error ",
            of_k("i_err"),
            " (A) with ",
            rp_hat(),
            " (the seed asks for no simulation; this one confirms the frequency-domain argument)."
        ],
        &[
            ("deadbeat", &l.tracking.deadbeat.response.error),
            ("PI + CFF", &l.tracking.pi_cff.response.error),
        ],
        t,
    )?);
    Ok(())
}

/// Tables of the `z` transfer functions that a test in this module checks
/// against the exam's structs.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prefixes() {
        assert_eq!(section_prefix("A-1"), "000.A1");
        assert_eq!(section_prefix("NSD"), "001.NSD");
        assert_eq!(section_prefix("P6"), "001.P6");
    }

    #[test]
    fn steady_amplitude_reads_the_last_period() {
        // A sine that grows for one period, then has amplitude 2.
        let t = 1e-3;
        let y: Vec<f64> = (0..40)
            .map(|k| {
                let a = if k < 20 { 1.0 } else { 2.0 };
                a * (2.0 * PI * 50.0 * k as f64 * t + 0.3).sin()
            })
            .collect();
        let a = steady_amplitude(&y, t, 50.0);
        assert!(a > 1.9 && a <= 2.0, "{a}");
        assert!(steady_amplitude(&[], t, 50.0).abs() < f64::MIN_POSITIVE);
    }
}
