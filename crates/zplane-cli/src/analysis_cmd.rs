//! `zplane step`, `invz`, `rlocus` and `bode`: responses, inverse
//! Z-transforms, root loci and frequency responses, on top of
//! `zplane_tf::analysis`, with SVG figures from `zplane-plot`.
//!
//! The sample period matters only where time or frequency is printed in
//! seconds or rad/s: `step` gives times (`t`, `rise_time`, `settling_time`)
//! only with `--T` (they are `null` without it, and the sample counts are
//! given instead); `bode` of a z- or w-domain function needs `--T`; `invz`
//! and `rlocus` do not depend on it.

use clap::{Arg, ArgAction, ArgMatches, Command, value_parser};
use serde_json::{Value, json};
use zplane::poly::coeff::q_to_f64;
use zplane::poly::expr::{NumFormat, SciStyle, format_real};
use zplane::poly::{Complex64, Q};
use zplane::tf::TfError;
use zplane::tf::analysis::{
    BreakKind, FinalValue, InvzTerm, MarginOptions, Num, StepInfoOptions, TraceOptions,
};

use crate::error::CliError;
use crate::{Output, input, json, layout, num};
use zplane::tf::Period;
use zplane::tf::any::{AnyTf, Plane};

/// Most samples `--n` asks for (the table of 100,000 samples is ~3 MB of text).
pub(crate) const MAX_SAMPLES: u32 = 100_000;

/// Most exact samples (`step --exact`, `invz`): exact samples of a stable
/// pole grow by a digit or so per sample, so their cost grows with the square
/// of N; 1000 take well under a second.
pub(crate) const MAX_EXACT_SAMPLES: usize = 1000;

/// Up to this many samples, `step` gives them exactly without being asked.
pub(crate) const AUTO_EXACT_SAMPLES: usize = 100;

fn n_arg() -> Arg {
    Arg::new("n")
        .long("n")
        .value_name("N")
        .value_parser(value_parser!(u32).range(1..=i64::from(MAX_SAMPLES)))
        .default_value("20")
        .help("number of samples, k = 0 … N-1")
}

fn svg_arg(what: &'static str) -> Arg {
    Arg::new("svg").long("svg").value_name("FILE").help(what)
}

/// The `step` subcommand's arguments.
pub(crate) fn command_step() -> Command {
    Command::new("step")
        .about("Step response of a pulse transfer function: samples, closed form, figures of merit")
        .arg(input::expr_arg("expr", "EXPR", "rational function of z, e.g. \"0.1/(z - 0.9)\""))
        .arg(input::period_arg(
            "sample period in seconds: gives times t, rise and settling time in s",
        ))
        .arg(n_arg())
        .arg(
            Arg::new("exact")
                .long("exact")
                .action(ArgAction::SetTrue)
                .help("exact samples (up to 1000) even when N > 100"),
        )
        .arg(svg_arg("write the response as an SVG stem plot with the settling band"))
}

/// The `invz` subcommand's arguments.
pub(crate) fn command_invz() -> Command {
    Command::new("invz")
        .about("Inverse Z-transform in closed form, with the first samples by long division")
        .arg(input::expr_arg("expr", "EXPR", "Y(z), e.g. \"0.1z/((z - 1)(z - 0.9))\""))
        .arg(n_arg())
        .arg(input::param_arg())
}

/// The `rlocus` subcommand's arguments.
pub(crate) fn command_rlocus() -> Command {
    Command::new("rlocus")
        .about("Root locus of 1 + K L(z) = 0: asymptotes, break points, unit-circle crossings")
        .arg(input::expr_arg("expr", "EXPR", "open loop L(z), e.g. \"z/((z - 1)(z - 0.368))\", or with --param K the characteristic polynomial P0(z) + K P1(z), e.g. \"z^2 + (K - 1.6)z + 0.6\""))
        .arg(
            Arg::new("param")
                .long("param")
                .value_name("K")
                .help("read <expr> as the characteristic polynomial P0(z) + K P1(z), affine in this gain: the locus of 1 + K P1/P0 = 0"),
        )
        .arg(svg_arg("write the traced locus with the unit circle and the gains at break points and crossings as SVG"))
}

/// The `bode` subcommand's arguments.
pub(crate) fn command_bode() -> Command {
    Command::new("bode")
        .about("Frequency response: magnitude, phase, margins and bandwidth")
        .arg(input::expr_arg(
            "expr",
            "EXPR",
            "G(z) (needs --T), G(s), or G(w) (needs --T: Tustin's w)",
        ))
        .arg(input::period_arg("sample period in seconds (frequencies in rad/s up to π/T)"))
        .arg(
            Arg::new("w-plane").long("w-plane").action(ArgAction::SetTrue).help(
                "map G(z) to Tustin's w-plane and use the warped frequency v = (2/T) tan(ωT/2)",
            ),
        )
        .arg(
            Arg::new("points")
                .long("points")
                .value_name("N")
                .value_parser(value_parser!(u32).range(2..=100_000))
                .default_value("60")
                .help("number of frequencies in the printed grid (log-spaced)"),
        )
        .arg(svg_arg("write the Bode diagram with the margins marked as SVG"))
}

fn tf_err(e: TfError) -> CliError {
    match e {
        TfError::NonCausal { .. } | TfError::ZeroPlant | TfError::ZeroDenominator { .. } => {
            CliError::bad(e.to_string())
        }
        other => CliError::Failed { message: other.to_string() },
    }
}

/// Reads an exact function of `z` (or a constant), with the sample period
/// where given.
fn read_z(m: &ArgMatches, t: Option<&Q>) -> Result<AnyTf, CliError> {
    z_from(&input::expr_text(m, "expr")?, t)
}

/// An exact function of `z` (or a constant) read from `text`, with the
/// sample period where given.
fn z_from(text: &str, t: Option<&Q>) -> Result<AnyTf, CliError> {
    with_period(input::any_tf("<expr>", text, &[], Some(Plane::Z))?, t)
}

/// The value with the sample period, where given.
fn with_period(g: AnyTf, t: Option<&Q>) -> Result<AnyTf, CliError> {
    match t {
        Some(t) => g
            .with_period(Period::exact(t.clone()).map_err(|e| CliError::bad(e.to_string()))?)
            .map_err(crate::show::tf_err),
        None => Ok(g),
    }
}

fn period(m: &ArgMatches) -> Result<Option<Q>, CliError> {
    m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()
}

fn samples(m: &ArgMatches) -> usize {
    m.get_one::<u32>("n").copied().unwrap_or(20) as usize
}

/// A number for JSON: exact rationals as numbers too.
fn num_value(n: &Num) -> Value {
    json!(n.to_f64())
}

/// A complex point; a real one has `im` exactly 0.
fn point(z: Complex64) -> Value {
    json::complex(Complex64::new(z.re, if z.im == 0.0 { 0.0 } else { z.im }))
}

/// Figure options with a title.
fn titled(title: String) -> zplane_plot::PlotOptions {
    zplane_plot::PlotOptions { title: Some(title), ..Default::default() }
}

/// Writes an SVG file and says where.
fn write_svg(path: &str, svg: &str, out: &mut Output) -> Result<(), CliError> {
    std::fs::write(path, svg)
        .map_err(|e| CliError::Failed { message: format!("cannot write {path}: {e}") })?;
    if !out.json {
        out.line(&format!("figure written to {path}"));
    }
    Ok(())
}

/// One closed-form term as JSON.
fn term_json(t: &InvzTerm) -> Value {
    let mut v = match t {
        InvzTerm::Impulse { delay, coeff } => {
            json!({"kind": "impulse", "delay": delay, "coeff": num_value(coeff)})
        }
        InvzTerm::Geometric { pole, coeffs } => json!({
            "kind": "geometric",
            "pole": num_value(pole),
            "coeffs": coeffs.iter().map(num_value).collect::<Vec<_>>(),
            "exact": t.is_exact(),
        }),
        InvzTerm::Oscillation { radius, angle, amplitudes, phases } => json!({
            "kind": "oscillation",
            "radius": radius,
            "angle": angle,
            "amplitudes": amplitudes,
            "phases": phases,
        }),
        other => json!({"kind": "other", "debug": format!("{other:?}")}),
    };
    v["text"] = json!(t.to_string());
    v
}

/// Runs `invz`.
pub(crate) fn run_invz(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let names = input::params(m)?;
    let text = &input::expr_text(m, "expr")?;
    if !names.is_empty() {
        let y = input::any_tf("<expr>", text, &names, Some(Plane::Z))?;
        return run_invz_sym(&y, &names, samples(m), out);
    }
    let y = z_from(text, None)?;
    // Known constants (exp(-1)) are kept exact by the symbolic route.
    if y.kind() == zplane::tf::any::CoeffKind::Symbolic {
        return run_invz_sym(&y, &[], samples(m), out);
    }
    let n = samples(m);
    if n > MAX_EXACT_SAMPLES {
        return Err(CliError::bad(format!(
            "--n {n}: invz gives its samples exactly, and the exact-samples limit is {MAX_EXACT_SAMPLES}; expected N at most {MAX_EXACT_SAMPLES} (step gives more in floating point)"
        )));
    }
    let inv = y.inverse_z().map_err(tf_err)?;
    let approx = y.inverse_z_rounded(&inv).map_err(tf_err)?;
    let (exact, values) = y.exact_samples(n).map_err(tf_err)?;
    if out.json {
        out.json(&json!({
            "closed_form": inv.to_string(),
            "closed_form_approx": approx.as_ref().unwrap_or(&inv).to_string(),
            "latex": inv.latex().to_string(),
            "exact": inv.is_exact(),
            "terms": inv.terms().iter().map(term_json).collect::<Vec<_>>(),
            "first": values,
            "first_exact": exact,
        }));
        return Ok(());
    }
    if out.latex {
        out.line(&inv.latex().to_string());
        return Ok(());
    }
    out.line(&format!("Y(z) = {y}"));
    out.line(&inv.to_string());
    if let Some(a) = &approx {
        out.line(&format!("     ≈ {}", a.expr(6)));
    }
    out.line("");
    out.text(&sample_table(&exact, &values, None));
    Ok(())
}

/// `invz` over symbolic coefficients (declared parameters, known constants
/// such as `exp(-a T)`): the closed form from the symbolic poles, and the
/// first samples by long division, exact (with values where they are
/// constants).
fn run_invz_sym(y: &AnyTf, names: &[String], n: usize, out: &mut Output) -> Result<(), CliError> {
    const MAX_SYMBOLIC_SAMPLES: usize = 12;
    let inv = y.inverse_z_sym().map_err(tf_err)?;
    let (exact, values) = sym_samples(y, n.min(MAX_SYMBOLIC_SAMPLES))?;
    if out.json {
        out.json(&json!({
            "closed_form": format!("y(k) = {}", inv.expr()),
            "latex": inv.latex(),
            "exact": true,
            "params": names,
            "first": values,
            "first_exact": exact,
        }));
        return Ok(());
    }
    if out.latex {
        out.line(&inv.latex());
        return Ok(());
    }
    out.line(&format!("Y(z) = {}", crate::show::ratio_line(y)));
    out.line(&format!("y(k) = {}", inv.expr()));
    out.line("");
    let mut rows = vec![vec!["k".to_string(), "y(k)".to_string()]];
    let with_values = values.iter().all(Option::is_some);
    if with_values {
        rows[0].push("value".to_string());
    }
    for (k, e) in exact.iter().enumerate() {
        let mut row = vec![k.to_string(), e.clone()];
        if with_values {
            row.push(values[k].map_or(String::new(), num::real));
        }
        rows.push(row);
    }
    out.text(&layout::table(&rows));
    Ok(())
}

/// The first `n` samples of an exact or symbolic `Y(z)` by long division:
/// their exact text, and their values where they are free of parameters
/// (known constants evaluated from their certified values).
pub(crate) fn sym_samples(
    y: &AnyTf,
    n: usize,
) -> Result<(Vec<String>, Vec<Option<f64>>), CliError> {
    use zplane::poly::ToComplex;
    let series = y.power_series_sym(n).map_err(tf_err)?;
    let exact = series.iter().map(ToString::to_string).collect();
    let values = series
        .iter()
        .map(|c| zplane::sym::real::is_constant(c).then(|| c.to_complex().re))
        .collect();
    Ok((exact, values))
}

/// The sample table: k, (t), y(k) and its exact value (the exact column is
/// left out when the exact values are long fractions nobody reads).
fn sample_table(exact: &[String], values: &[f64], t: Option<&Q>) -> String {
    let show_exact = !exact.is_empty() && exact.iter().all(|e| e.len() <= 14);
    let mut rows = vec![vec!["k".to_string()]];
    if t.is_some() {
        rows[0].push("t (s)".to_string());
    }
    rows[0].push("y(k)".to_string());
    if show_exact {
        rows[0].push("exact".to_string());
    }
    for (k, v) in values.iter().enumerate() {
        let mut r = vec![k.to_string()];
        if let Some(t) = t {
            r.push(num::exact(&(t * Q::from_integer(k.into()))));
        }
        r.push(num::real(*v));
        if show_exact {
            r.push(exact[k].clone());
        }
        rows.push(r);
    }
    layout::table(&rows)
}

/// Runs `step`.
pub(crate) fn run_step(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let t = period(m)?;
    let g = read_z(m, t.as_ref())?;
    let n = samples(m);
    let y = g.step_transform().map_err(tf_err)?;
    let inv = y.inverse_z().map_err(tf_err)?;
    let approx = y.inverse_z_rounded(&inv).map_err(tf_err)?;
    let exact_asked = m.get_flag("exact");
    if exact_asked && n > MAX_EXACT_SAMPLES {
        return Err(CliError::bad(format!(
            "--n {n} with --exact: the exact-samples limit is {MAX_EXACT_SAMPLES}; expected N at most {MAX_EXACT_SAMPLES}, or no --exact for samples in floating point with an error bound"
        )));
    }
    // Exact samples when asked for or few; otherwise f64 with a bound.
    let (exact, values, bound) = if exact_asked || n <= AUTO_EXACT_SAMPLES {
        let (e, v) = y.exact_samples(n).map_err(tf_err)?;
        (Some(e), v, None)
    } else {
        let (v, b) = y.power_series_f64(n).map_err(|e| match e {
            TfError::SeriesOverflow { index } => {
                CliError::bad(format!("{e}; expected --n at most {index}"))
            }
            other => tf_err(other),
        })?;
        (None, v, Some(b))
    };
    let fv = y.final_value().map_err(tf_err)?;
    let steady = match &fv {
        FinalValue::Value(v) => Some(v.clone()),
        _ => None,
    };
    // Figures of merit from a long enough response, read at the samples.
    let info = match &steady {
        Some(v) if v.to_f64() != 0.0 => {
            let opts = StepInfoOptions::default();
            let opts = StepInfoOptions { samples: opts.samples.max(n), ..opts };
            Some(g.step_info(opts).map_err(tf_err)?)
        }
        _ => None,
    };
    let tf64 = t.as_ref().map(q_to_f64);
    let secs = |k: Option<usize>| -> Value {
        match (k, tf64) {
            (Some(k), Some(t)) => json!(k as f64 * t),
            _ => Value::Null,
        }
    };
    if let Some(path) = m.get_one::<String>("svg") {
        let s = zplane_plot::step_response_svg(
            &zplane_plot::Series::new(approx.as_ref().unwrap_or(&inv).to_string(), values.clone()),
            tf64,
            info.as_ref(),
            StepInfoOptions::default().settling_band,
            &titled(format!("step response of G(z) = {g}")),
        )
        .map_err(|e| CliError::Failed { message: e.to_string() })?;
        write_svg(path, &s, out)?;
    }
    if out.json {
        let mut v = json!({
            "k": (0..n).collect::<Vec<_>>(),
            "y": values,
            "y_exact": exact,
            "y_error_bound": bound.filter(|b| b.is_finite()),
            "closed_form": inv.to_string(),
            "closed_form_approx": approx.as_ref().unwrap_or(&inv).to_string(),
            "closed_form_latex": inv.latex().to_string(),
            "steady_state": steady.as_ref().map_or(Value::Null, num_value),
            "steady_state_exact": steady.as_ref().and_then(|v| v.as_exact().map(num::exact)),
            "overshoot": info.as_ref().map_or(Value::Null, |i| json!(i.overshoot)),
            "peak": info.as_ref().map_or(Value::Null, |i| json!(i.peak)),
            "peak_sample": info.as_ref().map_or(Value::Null, |i| json!(i.peak_sample)),
            "rise_samples": info.as_ref().and_then(|i| i.rise_samples),
            "settling_samples": info.as_ref().and_then(|i| i.settling_sample),
            "rise_time": secs(info.as_ref().and_then(|i| i.rise_samples)),
            "settling_time": secs(info.as_ref().and_then(|i| i.settling_sample)),
            "T": t.as_ref().map_or(Value::Null, json::number),
        });
        if let Some(t) = tf64 {
            v["t"] = json!((0..n).map(|k| k as f64 * t).collect::<Vec<_>>());
        }
        if let Some(note) = g.numeric_note() {
            v["numeric"] = json!(true);
            v["note"] = json!(note);
        }
        out.json(&v);
        return Ok(());
    }
    if out.latex {
        out.line(&inv.latex().to_string());
        return Ok(());
    }
    out.line(&format!("G(z) = {g}"));
    out.line(&format!("Y(z) = G(z) z/(z - 1) = {y}"));
    out.line(&inv.to_string());
    if let Some(a) = &approx {
        out.line(&format!("     ≈ {}", a.expr(6)));
    }
    out.line("");
    match (&exact, bound) {
        (Some(e), _) => out.text(&sample_table(e, &values, t.as_ref())),
        (None, b) => {
            out.text(&sample_table(&[], &values, t.as_ref()));
            let b = b
                .filter(|b| b.is_finite())
                .map_or("with an error bound too large for floating point".to_string(), |b| {
                    format!("within ±{}", num::real(b))
                });
            out.line(&format!(
                "samples in floating point, each {b} (a first-order error bound); --exact for exact samples"
            ));
        }
    }
    out.line("");
    let mut rows = vec![vec![
        "steady state".to_string(),
        match &fv {
            FinalValue::Value(v) => v.to_string(),
            other => other.to_string(),
        },
    ]];
    if let Some(i) = &info {
        let when = |k: Option<usize>, what: &str| match (k, tf64) {
            (Some(k), Some(t)) => format!("{} s ({k} samples)", num::real(k as f64 * t)),
            (Some(k), None) => format!("{k} samples (give --T for seconds)"),
            (None, _) => {
                format!("not {what} within {} samples", StepInfoOptions::default().samples)
            }
        };
        rows.push(vec!["overshoot".to_string(), format!("{} %", num::real(i.overshoot))]);
        rows.push(vec!["rise time".to_string(), when(i.rise_samples, "reached")]);
        rows.push(vec!["settling (2 %)".to_string(), when(i.settling_sample, "settled")]);
    }
    out.text(&layout::table(&rows));
    if let Some(note) = g.numeric_note() {
        out.line("");
        out.line(&format!("note: {note}"));
    }
    Ok(())
}

fn break_kind(k: BreakKind) -> &'static str {
    match k {
        BreakKind::BreakAway => "break-away",
        BreakKind::BreakIn => "break-in",
        _ => "other",
    }
}

/// A point with its exact value where rational.
fn point_text(z: Complex64, exact: Option<&Q>) -> String {
    match exact {
        Some(q) => num::exact(q),
        None => num::complex(z),
    }
}

/// Runs `rlocus`.
pub(crate) fn run_rlocus(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    // The locus does not depend on the sample period.
    let g = match m.get_one::<String>("param") {
        // P(z, K) = P0 + K P1: the locus of L = P1/P0.
        Some(k) => {
            let names = input::params(m)?;
            if names.len() != 1 {
                return Err(CliError::bad(format!(
                    "--param {k}: rlocus takes one gain; expected one name, e.g. --param K"
                )));
            }
            let text = &input::expr_text(m, "expr")?;
            let p = input::any_tf("<expr>", text, &names, Some(Plane::Z))?;
            p.locus_open_loop(k).map_err(|e| CliError::bad(format!("in <expr>: {e}")))?
        }
        None => read_z(m, None)?,
    };
    // Known constants (exp(-1)) are not rational: the library's locus of
    // their certified values.
    if g.symbolic_parts().is_some() && g.params().is_empty() {
        let rl = g.root_locus_constants().map_err(tf_err)?;
        return show_locus(m, &g, &rl, true, out);
    }
    let rl = g.root_locus().map_err(tf_err)?;
    if g.exact_parts().is_none() {
        return Err(CliError::bad("expected exact coefficients"));
    }
    show_locus(m, &g, &rl, false, out)
}

/// What `rlocus` says of a locus computed from known constants.
const NUMERIC_NOTE: &str = "L(z) has known constants: points, gains and stable ranges are computed numerically from their certified values (each coefficient correctly rounded)";

/// Prints a locus (text, JSON, SVG); `numeric` when it was computed from
/// the certified values of known constants.
fn show_locus<C>(
    m: &ArgMatches,
    g: &AnyTf,
    rl: &zplane::tf::analysis::RootLocus<C>,
    numeric: bool,
    out: &mut Output,
) -> Result<(), CliError>
where
    C: zplane::poly::FieldCoeff,
{
    if let Some(path) = m.get_one::<String>("svg") {
        let tr = g.locus_trace(TraceOptions::default()).map_err(tf_err)?;
        let roots =
            |r: Result<Vec<zplane::poly::Root>, TfError>| -> Result<Vec<Complex64>, CliError> {
                Ok(r.map_err(tf_err)?
                    .iter()
                    .flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity))
                    .collect())
            };
        let (p, z) = (roots(g.numeric_poles())?, roots(g.numeric_zeros())?);
        let marks = zplane_plot::GainMark::from_locus(rl);
        let s = zplane_plot::root_locus_marked_svg(
            &tr,
            &p,
            &z,
            &marks,
            &titled(format!("root locus of 1 + K L(z), L(z) = {g}")),
        )
        .map_err(|e| CliError::Failed { message: e.to_string() })?;
        write_svg(path, &s, out)?;
    }
    let gain_text = |g: &Num| g.to_string();
    if out.json {
        let pt = |p: &zplane::tf::analysis::LocusPoint| {
            json!({
                "point": point(p.point),
                "point_exact": p.exact_text(),
                "gain": num_value(&p.gain),
                "gain_exact": p.gain.as_exact().map(num::exact)
                    .or_else(|| p.gain_algebraic.as_ref().map(ToString::to_string)),
                "algebraic": p.point_algebraic.as_ref()
                    .filter(|a| a.as_real().and_then(|r| r.as_rational()).is_none())
                    .map_or(Value::Null, |a| json::algebraic(a, a.to_c64())),
            })
        };
        let mut v = json!({
            "branches": rl.branches,
            "asymptotes": {
                "centroid": rl.centroid.as_ref().map_or(Value::Null, num_value),
                "angles": rl.asymptote_angles,
            },
            "breakaway_poly": crate::show::row_json(&rl.breakaway_row()),
            "breakaway": rl.breakpoints.iter().map(|b| {
                let mut v = pt(&b.at);
                v["kind"] = json!(break_kind(b.kind));
                v
            }).collect::<Vec<_>>(),
            "crossings": rl.crossings.iter().map(pt).collect::<Vec<_>>(),
            "departures": rl.departures.iter().map(|d| json!({
                "point": point(d.point),
                "angles": d.angles_deg.iter().map(|a| if *a == 0.0 { 0.0 } else { *a }).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "stable_gains": rl.stable_gains.iter().map(|(lo, hi)| json!({
                "lo": num_value(lo),
                "hi": hi.as_ref().map_or(Value::Null, num_value),
            })).collect::<Vec<_>>(),
        });
        if numeric {
            v["numeric"] = json!(true);
            v["note"] = json!(NUMERIC_NOTE);
        }
        out.json(&v);
        return Ok(());
    }
    out.line(&format!("1 + K L(z) = 0,  L(z) = {g}"));
    out.line("");
    let mut rows = vec![vec!["branches".to_string(), rl.branches.to_string()]];
    match &rl.centroid {
        Some(c) => {
            let angles: Vec<String> =
                rl.asymptote_angles.iter().map(|a| format!("{}°", num::real(*a))).collect();
            rows.push(vec![
                "asymptotes".to_string(),
                format!("centroid {c}, angles {}", angles.join(", ")),
            ]);
        }
        None => {
            rows.push(vec!["asymptotes".to_string(), "none (as many zeros as poles)".to_string()])
        }
    }
    rows.push(vec!["dK/dz = 0".to_string(), format!("{} = 0", rl.breakaway_text())]);
    out.text(&layout::table(&rows));
    out.line("");
    if rl.breakpoints.is_empty() {
        out.line("break points: none on the locus");
    } else {
        let mut t = vec![vec!["break point".to_string(), "K".to_string(), "kind".to_string()]];
        for b in &rl.breakpoints {
            t.push(vec![
                point_text(b.at.point, b.at.exact.as_ref()),
                gain_text(&b.at.gain),
                break_kind(b.kind).to_string(),
            ]);
        }
        out.text(&layout::table(&t));
    }
    out.line("");
    if rl.crossings.is_empty() {
        out.line("unit circle: the locus does not cross it for K > 0");
    } else {
        let mut t = vec![vec!["unit-circle crossing".to_string(), "K".to_string()]];
        for c in &rl.crossings {
            let at =
                c.complex_closed_form().unwrap_or_else(|| point_text(c.point, c.exact.as_ref()));
            t.push(vec![at, gain_text(&c.gain)]);
        }
        out.text(&layout::table(&t));
    }
    out.line("");
    if rl.stable_gains.is_empty() {
        out.line("stable for: no K > 0");
    } else {
        let parts: Vec<String> = rl
            .stable_gains
            .iter()
            .map(|(lo, hi)| match hi {
                Some(hi) => format!("{lo} < K < {hi}"),
                None => format!("K > {lo}"),
            })
            .collect();
        out.line(&format!("stable for: {}", parts.join(", ")));
    }
    if numeric {
        out.line("");
        out.line(&format!("note: {NUMERIC_NOTE}"));
    }
    Ok(())
}

/// The frequency data of `bode`: grid, response, margins, bandwidth.
struct BodeData {
    /// The name of the frequency axis (`ω` or the w-plane's `v`).
    axis: &'static str,
    b: zplane::tf::analysis::Bode,
    m: zplane::tf::analysis::Margins,
    /// The -3 dB bandwidth (MATLAB's and python-control's).
    bw: Option<f64>,
    /// The half-power (`1/√2`, -3.0103 dB) bandwidth.
    bw_half: Option<f64>,
    nyquist: Option<f64>,
    what: String,
    /// The note of an analysis of known constants ([`AnyTf::numeric_note`]).
    note: Option<&'static str>,
}

fn bode_of(g: &AnyTf, n: usize, what: String) -> Result<BodeData, CliError> {
    let grid = g.bode_grid(n).map_err(tf_err)?;
    let b = g.bode(&grid).map_err(tf_err)?;
    let m = g.margins(MarginOptions::default()).map_err(|e| match e {
        TfError::DegreeLimit { part: "order", degree, limit } => CliError::bad(format!(
            "the margins and bandwidth of a function of order {degree} are above the margin order \
             limit of {limit} (docs/cli.md, Limits: they solve equations of degree 2n \
             on the frequency axis exactly); expected a function of order at most {limit}"
        )),
        other => tf_err(other),
    })?;
    let bw = g.bandwidth(MarginOptions::default()).map_err(tf_err)?;
    let bw_half = g.bandwidth_half_power(MarginOptions::default()).map_err(tf_err)?;
    let nyquist = g.nyquist().map_err(tf_err)?;
    let axis = if what.contains("w-plane") { "v" } else { "ω" };
    Ok(BodeData { axis, b, m, bw, bw_half, nyquist, what, note: g.numeric_note() })
}

/// Runs `bode`.
pub(crate) fn run_bode(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let t = period(m)?;
    let text = &input::expr_text(m, "expr")?;
    let n = m.get_one::<u32>("points").copied().unwrap_or(60) as usize;
    let w_plane = m.get_flag("w-plane");
    let g = input::any_tf("<expr>", text, &[], None)?;
    let title = format!("Bode diagram of G({}) = {g}", g.plane().name());
    let need_t = |what: &str| {
        CliError::bad(format!(
            "{what} needs --T: frequencies are in rad/s, and the sample period sets them"
        ))
    };
    let d = match g.plane() {
        Plane::S => {
            if t.is_some() || w_plane {
                return Err(CliError::bad(
                    "--T and --w-plane are for functions of z or w; a function of s has its own frequency axis",
                ));
            }
            bode_of(&g, n, "G(jω)".into())?
        }
        Plane::W => {
            let t = t.as_ref().ok_or_else(|| need_t("a function of w"))?;
            bode_of(&with_period(g, Some(t))?, n, "G(jv), v the w-plane frequency (rad/s)".into())?
        }
        Plane::Z => {
            let t = t.as_ref().ok_or_else(|| need_t("a function of z"))?;
            let g = with_period(g, Some(t))?;
            if w_plane {
                let gw = g.to_w().map_err(crate::show::tf_err)?;
                bode_of(&gw, n, "G(jv) in the w-plane, v = (2/T) tan(ωT/2) (rad/s)".into())?
            } else {
                bode_of(&g, n, "G(e^{jωT}) up to the Nyquist frequency π/T".into())?
            }
        }
    };
    if let Some(path) = m.get_one::<String>("svg") {
        let s = zplane_plot::bode_margins_svg(&d.b, &d.m, d.nyquist, &titled(title))
            .map_err(|e| CliError::Failed { message: e.to_string() })?;
        write_svg(path, &s, out)?;
    }
    let opt = |x: Option<f64>| x.map_or(Value::Null, |v| json!(v));
    if out.json {
        let mut v = json!({
            "freq": d.b.freq,
            "mag_db": d.b.mag_db,
            "phase_deg": d.b.phase_deg,
            "gain_margin_db": opt(d.m.gain_margin_db),
            "phase_crossover": opt(d.m.phase_crossover),
            "phase_margin_deg": opt(d.m.phase_margin_deg),
            "gain_crossover": opt(d.m.gain_crossover),
            "bandwidth": opt(d.bw),
            "bandwidth_half_power": opt(d.bw_half),
            "real_on_axis": d.m.real_on_axis,
            "unit_gain": d.m.unit_gain,
            "nyquist": opt(d.nyquist),
        });
        if let Some(note) = d.note {
            v["numeric"] = json!(true);
            v["note"] = json!(note);
        }
        out.json(&v);
        return Ok(());
    }
    let show = |x: Option<f64>, unit: &str, why: &str| match x {
        Some(v) => format!("{} {unit}", num::real(v)),
        None => why.to_string(),
    };
    let no_phase_x =
        if d.m.real_on_axis { "none (G is real at every frequency)" } else { "none (no crossing)" };
    let no_gain_x =
        if d.m.unit_gain { "none (|G| = 1 at every frequency)" } else { "none (no crossing)" };
    out.line(&d.what);
    out.line("");
    let mut rows =
        vec![vec![format!("{} (rad/s)", d.axis), "|G| (dB)".to_string(), "phase (°)".to_string()]];
    let len = d.b.freq.len();
    let step = (len / 10).max(1);
    // dB and degrees to two places, zeros kept (`-3.00`), a rounded zero unsigned.
    let places = NumFormat::decimals(2).keep_zeros(true);
    let two = |x: f64| format_real(x, &places).text(SciStyle::E);
    for i in (0..len).filter(|i| i % step == 0 || *i + 1 == len) {
        rows.push(vec![num::real(d.b.freq[i]), two(d.b.mag_db[i]), two(d.b.phase_deg[i])]);
    }
    out.text(&layout::table(&rows));
    out.line("");
    let mut rows = vec![
        vec!["gain margin".to_string(), show(d.m.gain_margin_db, "dB", no_phase_x)],
        vec!["  at phase crossover".to_string(), show(d.m.phase_crossover, "rad/s", no_phase_x)],
        vec![
            "phase margin".to_string(),
            show(d.m.phase_margin_deg, "°", no_gain_x).replace(" °", "°"),
        ],
        vec!["  at gain crossover".to_string(), show(d.m.gain_crossover, "rad/s", no_gain_x)],
        vec![
            "bandwidth (-3 dB)".to_string(),
            match d.bw {
                Some(v) => format!("{} rad/s", num::real(v)),
                None => "none in the range".to_string(),
            },
        ],
        vec![
            "half-power (1/√2)".to_string(),
            match d.bw_half {
                Some(v) => format!("{} rad/s", num::real(v)),
                None => "none in the range".to_string(),
            },
        ],
    ];
    if let Some(ny) = d.nyquist {
        rows.push(vec!["Nyquist frequency".to_string(), format!("{} rad/s", num::real(ny))]);
    }
    out.text(&layout::table(&rows));
    if let Some(note) = d.note {
        out.line("");
        out.line(&format!("note: {note}"));
    }
    Ok(())
}
