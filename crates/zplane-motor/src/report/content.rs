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
use zplane_poly::expr::{Digits, Expr, NumFormat};
use zplane_tf::analysis::{bode, log_grid};
use zplane_tf::{Domain, Tf, TfError, Z, ZpkOptions};

use super::doc::{Block, Document, Figure, Section};
use super::error::ReportError;
use super::format::fmt_sig;
use super::json::param_unit;
use crate::exam::{Exam, Loop, Response};
use crate::project::{C1Input, ProblemA1, ProblemA2, ProblemB1, ProblemB2, ProblemB3, ProblemC1};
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

/// The sections in reading order: anchor and heading.
const SECTIONS: [(&str, &str); 13] = [
    ("A-1", "Problem A-1: position and speed from the armature current (method #1)"),
    ("A-2", "Problem A-2: the electrical subsystem $NSD(z)$ with a hold (method #2)"),
    ("B-1", "Problem B-1: the whole motor with back EMF, equations (4) and (5)"),
    ("B-2", "Problem B-2: the blocks of Fig. 4"),
    ("B-3", "Problem B-3: why Fig. 2 and Fig. 3 in cascade are not Fig. 4"),
    ("C-1", "Problem C-1: Fig. 4 against Fig. 5 in time"),
    ("NSD", "Exam: the plant $NSD(z)$"),
    ("P1", "Exam problem 1: PI control by direct design"),
    ("P2", "Exam problem 2: deadbeat control"),
    ("P3", "Exam problem 3: the one-step delay"),
    ("P4", "Exam problem 4: command tracking with feedforward"),
    ("P5", "Exam problem 5: disturbance rejection"),
    ("P6", "Exam problem 6: parameter sensitivity, $\\hat{R}_p = 4 R_p$"),
];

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
    caption: String,
    series: Vec<Series>,
    period: f64,
) -> Result<Figure, MotorError> {
    let svg = overlay_svg(&series, Some(period), &time_opts()).map_err(plot_error(id))?;
    Ok(Figure { id: id.to_string(), caption, svg })
}

/// A Bode figure of one or several functions of the same domain.
fn bode_figure<D: Domain, C: FieldCoeff + zplane_poly::ToComplex>(
    id: &str,
    caption: String,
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
        format!("{what}: command $i_a^*(k)$ and current $i_a(k)$ (A)."),
        vec![
            Series::new("i_a*(k), command", r.input.clone()),
            Series::new("i_a(k), current", r.output.clone()),
        ],
        t,
    )?);
    s.figure(time_figure(
        &format!("{id}-error"),
        format!("{what}: tracking error $i_{{err}}(k) = i_a^*(k) - i_a(k)$ (A)."),
        vec![Series::new("i_err(k)", r.error.clone())],
        t,
    )?);
    Ok(())
}

/// `name(z)`: a signal or a transfer function of `z`.
fn of_z(name: &str) -> Expr {
    Expr::apply(name, vec![Expr::symbol("z")])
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

/// A small number as inline LaTeX with two significant digits
/// (`$2.0 \times 10^{-14}$`).
fn sci_tex(x: f64) -> String {
    let s = fmt_sig(x, 2);
    match s.split_once('e') {
        Some((m, e)) => format!("${m} \\times 10^{{{e}}}$"),
        None => s,
    }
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
/// ```no_run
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
    for (id, title) in SECTIONS {
        let mut s = Section::new(id, title);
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
    let mut blocks = vec![Block::Text(
        "The discrete-time models of a permanent-magnet DC motor (the course project, seed 000) \
         and the digital control of its armature current (the final exam, seed 001), derived \
         by zplane. Each problem gives its analytic result, the numeric value for the motor \
         below, the value the seed prints and whether the two agree; where the seed is wrong, \
         the table says why. Values are shown to 10 significant digits."
            .to_string(),
    )];
    if !seed_motor {
        blocks.push(Block::Notice(
            "This motor is not the seeds' motor: every value is derived for the parameters \
             below, while the columns headed “seed prints” quote the seeds, which refer to \
             their own motor ($R_p = 2.6\\,\\Omega$, $L_p = 4.3\\,\\mathrm{mH}$, \
             $K_T = K_e = 0.14$, $J_m = 0.015 \\times 10^{-3}\\,\\mathrm{kg\\,m^2}$, \
             $T = 0.2\\,\\mathrm{ms}$); no agreement is claimed."
                .to_string(),
        ));
    }
    let tex = |p: ParamName| match p {
        ParamName::Rp => "R_p",
        ParamName::Lp => "L_p",
        ParamName::Kt => "K_T",
        ParamName::Ke => "K_e",
        ParamName::Jm => "J_m",
        ParamName::T => "T",
    };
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
            let mut row = vec![
                format!("${}$", tex(p)),
                m.param(p).to_string(),
                fmt_sig(m.get_f64(p), 10),
                param_unit(p).to_string(),
            ];
            if !seed_motor {
                row.push(changed(p));
            }
            row
        })
        .collect();
    let mut header: Vec<String> =
        ["Parameter", "Exact", "Decimal", "Unit"].iter().map(|s| s.to_string()).collect();
    if !seed_motor {
        header.push("Note".into());
    }
    blocks.push(Block::Heading("The motor".to_string()));
    blocks.push(Block::Table { header, rows });
    blocks
}

fn a1(s: &mut Section, a: &ProblemA1) -> Result<(), MotorError> {
    s.text(
        "Method #1 holds the armature current over each sample period. Integrating \
         $J_m \\ddot\\theta = K_T i_a$ over one period gives the difference equations of the \
         position and the speed, and their Z-transforms the blocks of Fig. 2.",
    );
    s.heading("Difference equations");
    s.math(format!("{}", a.theta_eq_sym.latex()));
    s.math(format!("{}", a.theta_eq.latex()));
    s.math(format!("{}", a.omega_eq_sym.latex()));
    s.math(format!("{}", a.omega_eq.latex()));
    s.heading("Pulse transfer functions");
    equation(s, ratio("Theta", "I_a"), zinv_form(&a.theta_over_ia_sym, None));
    equation(s, ratio("Theta", "I_a"), zinv_form(&a.theta_over_ia, Some(6)));
    equation(s, ratio("Omega_m", "I_a"), zinv_form(&a.omega_over_ia_sym, None));
    equation(s, ratio("Omega_m", "I_a"), zinv_form(&a.omega_over_ia, Some(6)));
    equation(s, ratio("Theta", "Omega_m"), zinv_form(&a.theta_over_omega_sym, None));
    Ok(())
}

fn a2(s: &mut Section, a: &ProblemA2) -> Result<(), MotorError> {
    s.text(
        "Method #2 puts a zero-order hold in front of the RL circuit alone, \
         $\\frac{1 - e^{-sT}}{s} \\cdot \\frac{1}{L_p s + R_p}$, with the back EMF $e_b$ \
         treated as a second input: the block of Fig. 3.",
    );
    let lhs = Expr::equation(
        of_z("NSD"),
        Expr::frac(of_z("I_a"), Expr::sum(vec![of_z("E_a"), of_z("E_b").negate()])),
    );
    s.formula(Expr::equation(lhs, a.nsd_sym.to_expr()), NumFormat::default());
    equation(s, of_z("NSD"), zinv_form(&a.nsd, Some(6)));
    s.heading("Difference equation");
    s.math(format!("{}", a.eq_sym.latex()));
    s.math(format!("{:.6}", a.eq.latex()));
    Ok(())
}

fn b1(s: &mut Section, b: &ProblemB1) -> Result<(), MotorError> {
    s.text(
        "With the back EMF in the loop the motor is a second-order system, \
         $s^2 + 2\\zeta\\omega_n s + \\omega_n^2$ with \
         $\\omega_n = \\sqrt{K_e K_T/(J_m L_p)}$ and $\\zeta = R_p/(2 \\omega_n L_p)$. \
         Holding $e_a$ over a period and inverting the Laplace transforms at $t = T$ gives the \
         coefficients $C_{1T}$, $C_{2T}$, $C_{3T}$ of equations (4) and (5). The seed's \
         erratum of the handout is right: the leading factor of $C_{3t}$ is 1, not \
         $\\omega_n$.",
    );
    for i in 1..=3 {
        s.math(b.c_latex(i));
    }
    s.heading("Equations (4) and (5)");
    s.math(b.eq4.latex_symbolic());
    s.math(b.eq4.latex(4));
    s.math(b.eq5.latex_symbolic());
    s.math(b.eq5.latex(4));
    s.text(
        "Cross-check: the same coefficients are the entries of the exact zero-order-hold \
         matrices $\\Phi = e^{\\mathbf{A} T}$ and \
         $\\Gamma = \\int_0^T e^{\\mathbf{A}\\tau}\\,d\\tau\\;\\mathbf{b}$ of the two-state \
         model $x = [i_a, \\omega_m]$.",
    );
    Ok(())
}

fn b2(s: &mut Section, b: &ProblemB2) -> Result<(), MotorError> {
    s.text(
        "Equations (4) and (5), Z-transformed, are the blocks of Fig. 4: the electrical block \
         $\\frac{I_a}{E_a - K_e \\Omega_m} = \\frac{B_1 z^{-1}}{1 - A_1 z^{-1}}$ and the \
         mechanical block $\\frac{\\Omega_m}{I_a}$; closing the back-EMF loop reproduces the \
         exact pulse transfer functions of the motor.",
    );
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
        format!(
            "Speed $\\omega_m(kT)$ (rad/s) for a unit step of $e_a$: the cascade of Fig. 3 and \
             Fig. 2 against the exact model of Fig. 4. Largest difference: {} of the peak.",
            sci_tex(b.max_step_difference)
        ),
        vec![
            Series::new("cascade of Fig. 3 and Fig. 2", b.step_cascade.clone()),
            Series::new("exact (Fig. 4)", b.step_exact.clone()),
        ],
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
            C1Input::StepFrom2T => "$e_a(kT) = 1$ from $kT = 2T$".to_string(),
            C1Input::Cosine { hz } => {
                format!("$e_a(kT) = \\cos(2\\pi \\cdot {hz} \\,\\mathrm{{Hz}} \\cdot kT)$")
            }
        };
        let tag = ["a", "b", "c"].get(i).copied().unwrap_or("x");
        let diff = sci_tex(r.max_difference);
        for (sig, unit, f4, f5) in
            [("i_a", "A", &r.fig4_ia, &r.fig5.ia), ("\\omega_m", "rad/s", &r.fig4_w, &r.fig5.w)]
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
                caption: format!(
                    "({tag}) {what}: ${sig}$ ({unit}) of Fig. 5 between the samples and of \
                     Fig. 4 at the sampling instants; largest difference at $t = kT$: {diff} \
                     of the peak."
                ),
                svg,
            });
        }
    }
    Ok(())
}

fn nsd(s: &mut Section, e: &Exam) {
    s.text(
        "The exam's plant is the electrical block of Fig. 4, \
         $NSD(z) = \\frac{B_1 z^{-1}}{1 - A_1 z^{-1}}$ with $A_1 = \\Phi_{11}$ and \
         $B_1 = \\Gamma_1$ of the exact hold, the back EMF acting as an outer path; not the \
         RL-only model of A-2 (its numbers, 0.8861 and 0.0438, are ruled out by the exam's \
         0.8805 and 22.8725).",
    );
    equation(s, of_z("NSD"), zinv_form(&e.nsd.tf, Some(6)));
}

fn p1(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    s.text(
        "Direct design: the closed loop $I_a/I_a^*$ is to be the first-order low-pass \
         $G_{dr}(z) = \\frac{K}{z - (1 - K)}$ with $K = 1 - e^{-BW \\cdot T}$, \
         $BW = 2\\pi \\cdot 100\\,\\mathrm{rad/s}$; then \
         $C_{LP} = NSD^{-1} \\frac{G_{dr}}{1 - G_{dr}}$ is a PI controller.",
    );
    s.math(format!("C_{{LP}}(z) = {}", e.pi.latex));
    equation(s, of_z("C_LP"), zpk4(&e.pi.controller)?);
    equation(s, of_z("G_dr"), zpk4(&e.pi.closed_loop)?);
    let bw = e.pi.bandwidth.map_or_else(|| "none".to_string(), |b| fmt_sig(b, 6));
    s.figure(bode_figure(
        "P1-bode",
        format!(
            "Bode diagram of the closed loop $C_{{LP}} NSD/(1 + C_{{LP}} NSD)$; its −3 dB \
             bandwidth is {bw} rad/s."
        ),
        &[("closed loop", &e.pi.closed_loop)],
        &z_grid(t),
        Some(PI / t),
    )?);
    Ok(())
}

fn p2(s: &mut Section, e: &Exam) {
    s.text(
        "Deadbeat: the closed loop is to be $G_{dr}(z) = z^{-1}$, the fastest response a \
         sampled loop can have. The controller has the PI controller's pole and zero and a \
         larger gain.",
    );
    s.math(format!("C_{{db}}(z) = {}", e.deadbeat.latex));
    if let Ok(z) = zpk4(&e.deadbeat.controller) {
        equation(s, of_z("C_db"), z);
    }
    let open = || Expr::product(vec![Expr::symbol("C_db"), Expr::symbol("NSD")]);
    let lhs = Expr::frac(open(), Expr::sum(vec![Expr::int(1), open()]));
    equation(s, lhs, (e.deadbeat.closed_loop.to_expr(), NumFormat::default()));
}

fn p3(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let d = &e.one_step_delay;
    s.text(
        "With deadbeat control the current follows a 1 A / 100 Hz sine command one sample \
         late. Removing that delay would need $G_{dr}(z) = 1$, which no feedback controller \
         can give:",
    );
    s.math(d.latex);
    s.text(format!(
        "zplane's direct design says so as an error value: “{}”. A delay-free target other \
         than 1 fails too: “{}”.",
        d.error, d.faster_than_plant
    ));
    tracking_figures(s, "P3", "Deadbeat control, 1 A / 100 Hz command", &d.deadbeat_response, t)
}

fn p4(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let f = &e.feedforward;
    s.text(
        "The ideal feedforward $NSD(z)^{-1} = \\frac{z - A_1}{B_1}$ is not causal (it needs \
         $i_a^*(k+1)$); delayed by one sample it is the current feedforward $CFF(z)$, added \
         to the PI loop.",
    );
    s.math(format!("CFF(z) = {}", f.latex));
    if let Ok(z) = zpk4(&f.controller) {
        equation(s, of_z("CFF"), z);
    }
    let tr = &e.nominal.tracking;
    s.math(format!("\\text{{PI + CFF:}}\\quad \\frac{{I_a}}{{I_a^*}} = {}", tr.pi_cff.latex));
    s.math(format!("\\text{{deadbeat:}}\\quad \\frac{{I_a}}{{I_a^*}} = {}", tr.deadbeat.latex));
    let at = |l: &Loop| {
        let p = &l.at_test_frequency;
        vec![
            fmt_sig(p.magnitude(), 6),
            format!("{}°", fmt_sig(p.phase().to_degrees(), 4)),
            fmt_sig(p.error_magnitude(), 6),
            fmt_sig(steady_amplitude(&l.response.error, t, p.hz), 4),
        ]
    };
    let mut rows = Vec::new();
    for (name, l) in [("PI + CFF", &tr.pi_cff), ("deadbeat", &tr.deadbeat)] {
        let mut r = vec![name.to_string()];
        r.extend(at(l));
        rows.push(r);
    }
    s.text("At the command's frequency:");
    s.blocks.push(Block::Table {
        header: vec![
            "Control".into(),
            "$|I_a/I_a^*|$".into(),
            "phase".into(),
            "$|1 - I_a/I_a^*|$".into(),
            "simulated error amplitude (A)".into(),
        ],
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
        "Tracking error $i_{err}(k)$ (A) of PI + CFF and of deadbeat control.".to_string(),
        vec![
            Series::new("PI + CFF", tr.pi_cff.response.error.clone()),
            Series::new("deadbeat", tr.deadbeat.response.error.clone()),
        ],
        t,
    )?);
    s.figure(bode_figure(
        "P4-bode",
        "Bode diagrams of the tracking functions $I_a/I_a^*$ of PI + CFF and of deadbeat \
         control."
            .to_string(),
        &[("PI + CFF", &tr.pi_cff.z), ("deadbeat", &tr.deadbeat.z)],
        &z_grid(t),
        Some(PI / t),
    )?);
    Ok(())
}

fn w_forms(s: &mut Section, label: &str, l: &Loop) {
    s.math(format!("\\text{{{label}:}}\\quad {}", l.w.latex));
}

fn p5(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let d = &e.nominal.disturbance;
    s.text(
        "A 1 V / 100 Hz voltage disturbance $e_{dis}$ enters at the plant input: \
         $\\frac{I_a}{e_{dis}} = \\frac{NSD}{1 + C_c NSD}$ (the feedforward does not act on \
         it). In the w-plane, $w = \\frac{2}{T} \\frac{z - 1}{z + 1}$, the functions are \
         rational in $w = jv$ again, with $v = \\frac{2}{T} \\tan\\frac{\\omega T}{2} \\approx \
         \\omega$ for $\\omega \\ll \\pi/T$:",
    );
    w_forms(s, "deadbeat", &d.deadbeat);
    w_forms(s, "PI", &d.pi);
    s.text(
        "The seed's (5.5)–(5.8) print the factor $(w/10000 - 1)$ in the denominator of the \
         deadbeat form and $(w/635.51 - 1)$ in the PI form: both are sign errors (the \
         closed-loop poles are stable, at $w = -2/T$ and $w = -635.51$), as the coefficient \
         table notes.",
    );
    let rows = vec![
        vec![
            "deadbeat".to_string(),
            fmt_sig(d.deadbeat.at_test_frequency.magnitude(), 6),
            fmt_sig(steady_amplitude(&d.deadbeat.response.output, t, 100.0), 4),
        ],
        vec![
            "PI (+ CFF)".to_string(),
            fmt_sig(d.pi.at_test_frequency.magnitude(), 6),
            fmt_sig(steady_amplitude(&d.pi.response.output, t, 100.0), 4),
        ],
    ];
    s.blocks.push(Block::Table {
        header: vec![
            "Control".into(),
            "$|I_a/e_{dis}|$ at 100 Hz (A/V)".into(),
            "simulated $i_a$ amplitude (A)".into(),
        ],
        rows,
    });
    s.text(
        "At low frequencies deadbeat rejects the disturbance better (its gain lacks the \
         factor $e^{BW T}/(e^{BW T} - 1) > 1$); at high frequencies PI does (its corners are \
         lower). At 100 Hz deadbeat is better, as the simulation confirms.",
    );
    s.figure(bode_figure(
        "P5-bode",
        "Bode diagrams of $I_a(w)/e_{dis}(w)$ in the w-plane (frequency axis $v$, rad/s) \
         with deadbeat and with PI control."
            .to_string(),
        &[("deadbeat", &d.deadbeat.w.tf), ("PI", &d.pi.w.tf)],
        &w_grid(t),
        None,
    )?);
    s.figure(time_figure(
        "P5-response",
        "Armature current $i_a(k)$ (A) caused by the 1 V / 100 Hz disturbance, with deadbeat \
         and with PI control."
            .to_string(),
        vec![
            Series::new("deadbeat", d.deadbeat.response.output.clone()),
            Series::new("PI", d.pi.response.output.clone()),
        ],
        t,
    )?);
    s.figure(time_figure(
        "P5-disturbance",
        "The disturbance $e_{dis}(k)$ (V).".to_string(),
        vec![Series::new("e_dis(k)", d.deadbeat.response.input.clone())],
        t,
    )?);
    Ok(())
}

fn p6(s: &mut Section, e: &Exam, t: f64) -> Result<(), MotorError> {
    let p = &e.sensitivity;
    let l = &p.loops;
    s.text(format!(
        "The controllers are designed from a model with $\\hat{{R}}_p = 4 R_p$ \
         ($\\hat{{A}}_1 = {}$, $\\hat{{B}}_1 = {}$, $\\hat\\zeta = {}$: overdamped), while the \
         plant keeps $A_1, B_1$. The loops are the same code as problems 4 and 5.",
        fmt_sig(l.model.a1, 6),
        fmt_sig(l.model.b1, 6),
        fmt_sig(p.zeta_hat, 4)
    ));
    s.heading("Command tracking, (6.1) and (6.2)");
    w_forms(s, "deadbeat", &l.tracking.deadbeat);
    w_forms(s, "PI + CFF", &l.tracking.pi_cff);
    s.heading("Disturbance rejection, (6.3) and (6.4)");
    w_forms(s, "deadbeat", &l.disturbance.deadbeat);
    w_forms(s, "PI", &l.disturbance.pi);
    s.text(
        "Both tracking functions keep a DC gain of exactly 1 (the integrator stays in the \
         loop), so their Bode-form gain is exactly −1 in the exam's notation; the seed's \
         −0.9998 and −1.0006 come from rounded corner frequencies. The feedforward relies on \
         the model and suffers most: with the wrong $\\hat{R}_p$ deadbeat tracks better, and \
         it also rejects the disturbance better.",
    );
    let tr = |l: &Loop| {
        let p = &l.at_test_frequency;
        vec![
            fmt_sig(p.magnitude(), 6),
            format!("{}°", fmt_sig(p.phase().to_degrees(), 4)),
            fmt_sig(p.error_magnitude(), 6),
        ]
    };
    let mut rows = Vec::new();
    for (name, a, b) in [
        ("deadbeat", &l.tracking.deadbeat, &l.disturbance.deadbeat),
        ("PI + CFF", &l.tracking.pi_cff, &l.disturbance.pi),
    ] {
        let mut r = vec![name.to_string()];
        r.extend(tr(a));
        r.push(fmt_sig(b.at_test_frequency.magnitude(), 6));
        rows.push(r);
    }
    s.blocks.push(Block::Table {
        header: vec![
            "Control".into(),
            "$|I_a/I_a^*|$".into(),
            "phase".into(),
            "$|1 - I_a/I_a^*|$".into(),
            "$|I_a/e_{dis}|$ (A/V)".into(),
        ],
        rows,
    });
    let grid = w_grid(t);
    s.figure(bode_figure(
        "P6-track-bode",
        "Tracking $I_a(w)/I_a^*(w)$ with $\\hat{R}_p = 4 R_p$, w-plane: (6.1) deadbeat and \
         (6.2) PI + CFF."
            .to_string(),
        &[
            ("deadbeat (6.1)", &l.tracking.deadbeat.w.tf),
            ("PI + CFF (6.2)", &l.tracking.pi_cff.w.tf),
        ],
        &grid,
        None,
    )?);
    s.figure(bode_figure(
        "P6-dist-bode",
        "Disturbance $I_a(w)/e_{dis}(w)$ with $\\hat{R}_p = 4 R_p$, w-plane: (6.3) deadbeat \
         and (6.4) PI."
            .to_string(),
        &[("deadbeat (6.3)", &l.disturbance.deadbeat.w.tf), ("PI (6.4)", &l.disturbance.pi.w.tf)],
        &grid,
        None,
    )?);
    s.figure(time_figure(
        "P6-error",
        "Tracking error $i_{err}(k)$ (A) with $\\hat{R}_p = 4 R_p$ (the seed asks for no \
         simulation; this one confirms the frequency-domain argument)."
            .to_string(),
        vec![
            Series::new("deadbeat", l.tracking.deadbeat.response.error.clone()),
            Series::new("PI + CFF", l.tracking.pi_cff.response.error.clone()),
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
