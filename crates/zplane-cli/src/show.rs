//! Output of a transfer-function value ([`AnyTf`]): the contract's JSON
//! object, LaTeX, or the stacked fraction with its table of zeros, poles,
//! gain and sample period. The value prints itself (text, LaTeX, exact and
//! rounded forms come from the library); this module lays it out.

use serde_json::{Value, json};
use zplane::poly::roots::{Root, display_roots};
use zplane::poly::{Complex64, Poly, Q, coeff::q_to_f64};
use zplane::sym::RatFn;
use zplane::sym::roots::root_rows;
use zplane::tf::any::render::CoeffRow;
use zplane::tf::any::{AnyTf, CONSTANT_ROOTS_NOTE, CoeffKind, KnownRoots, Plane};
use zplane::tf::{Period, TfError};

use crate::error::CliError;
use crate::roots_cmd::RootRow;
use crate::{Output, json, layout, num};

/// A library error of a value's operation: bad input where the user's value
/// is at fault, a failure otherwise.
pub(crate) fn tf_err(e: TfError) -> CliError {
    match e {
        TfError::Parse(p) => CliError::bad(p.to_string()),
        other => CliError::Failed { message: other.to_string() },
    }
}

/// The value in one line as the library's generic printer gives it
/// ([`zplane::tf::any::render::ratio_text`]): for symbolic coefficients,
/// each coefficient as a whole (`(T/exp(-T a) z)`), as `invz` and `iztrans`
/// print their `Y(z)`; other kinds as they print themselves.
pub(crate) fn ratio_line(g: &AnyTf) -> String {
    match g.symbolic_parts() {
        Some((n, d)) => zplane::tf::any::render::ratio_text(n, d),
        None => g.to_string(),
    }
}

/// The left-hand side the textbook writes: `G(z)`, `G(s)`, `G(w)`.
pub(crate) fn lhs(g: &AnyTf) -> String {
    format!("G({})", g.plane().name())
}

/// The roots of an exact numerator or denominator with their exact forms
/// ([`Poly::root_forms`]), none for a constant; each with the text of its
/// certified algebraic number where one was needed. Where some values
/// would print alike at six digits (so that more digits, or the exact
/// forms, must tell them apart), the rows are instead those of `roots`
/// ([`root_rows`] of the exact factorization: certified values, correctly
/// rounded, so the extra digits are right), with their algebraic numbers.
pub(crate) fn roots_of(p: &Poly<Q>) -> (Vec<RootRow>, Vec<Option<String>>) {
    let rows = p.root_forms();
    let values: Vec<Complex64> = rows.iter().map(|r| r.value).collect();
    let alike =
        num::distinct_complexes(&values).iter().zip(&values).any(|(t, &z)| *t != num::complex(z))
            || num::same_doubles(&values).contains(&true);
    if alike && let Ok(e) = p.try_exact_roots() {
        let exact = root_rows(&e);
        let algebraic = exact.iter().map(|r| r.algebraic().map(ToString::to_string)).collect();
        return (exact.into_iter().map(|r| r.form).collect(), algebraic);
    }
    let none = vec![None; rows.len()];
    (rows, none)
}

/// The roots as one line: `2, 0.2 ± 0.4j`, or `none`. Different values
/// never print alike (the library's [`display_roots`]); roots whose values
/// are the same double as another's are written by their exact form, else
/// their certified algebraic number (`algebraic`), which tell them apart
/// (`1 + sqrt(2)/10^20, 1`), or said not to be told apart.
pub(crate) fn roots_line(rows: &[RootRow], algebraic: &[Option<String>]) -> String {
    if rows.is_empty() {
        return "none".to_string();
    }
    let values: Vec<Complex64> = rows.iter().map(|r| r.value).collect();
    let same = num::same_doubles(&values);
    if !same.contains(&true) {
        let roots: Vec<Root> =
            rows.iter().map(|r| Root { value: r.value, multiplicity: r.multiplicity }).collect();
        return display_roots(&roots).to_string();
    }
    let texts = num::distinct_complexes(&values);
    let items: Vec<String> = rows
        .iter()
        .zip(texts)
        .zip(&same)
        .zip(algebraic)
        .map(|(((r, text), &shared), a)| {
            let body = match (shared, r.exact(), a) {
                (true, Some(e), _) => e,
                (true, None, Some(a)) => a.clone(),
                (true, None, None) => format!("{text} (the same double as another root)"),
                (false, _, _) => text,
            };
            if r.multiplicity > 1 { format!("{body} (×{})", r.multiplicity) } else { body }
        })
        .collect();
    items.join(", ")
}

/// Numeric roots as one line, or `none`.
pub(crate) fn numeric_line(r: &[Root]) -> String {
    if r.is_empty() { "none".to_string() } else { display_roots(r).to_string() }
}

/// Exact root rows as the contract's list of complex numbers, each repeated
/// by its multiplicity.
fn rows_json(rows: &[RootRow]) -> Vec<Value> {
    rows.iter().flat_map(|r| std::iter::repeat_n(json::complex(r.value), r.multiplicity)).collect()
}

/// Numeric roots as the contract's list (a real root with imaginary part 0, never -0).
fn roots_json(r: &[Root]) -> Vec<Value> {
    r.iter()
        .flat_map(|r| {
            let z = Complex64::new(r.value.re, if r.value.im == 0.0 { 0.0 } else { r.value.im });
            std::iter::repeat_n(json::complex(z), r.multiplicity)
        })
        .collect()
}

/// A numeric polynomial as JSON; `exact` when the exact coefficients are known.
fn poly_f64_json(p: &Poly<f64>, exact: Option<&Poly<RatFn>>) -> Value {
    let mut v = json!({ "var": json::var_name(p.var()), "coeffs": p.to_descending() });
    if let Some(e) = exact {
        v["exact"] = json!(e.to_descending().iter().map(ToString::to_string).collect::<Vec<_>>());
    }
    v
}

/// A polynomial with symbolic coefficients: `coeffs` is `null` (unless
/// every coefficient is a rational constant) and `exact` holds each
/// coefficient as text, highest power first.
pub(crate) fn poly_sym_json(p: &Poly<RatFn>) -> Value {
    row_json(&CoeffRow::of(p))
}

/// The contract's polynomial object of a library coefficient row: `var`,
/// `coeffs` (`null` when a coefficient is not a number) and `exact`.
pub(crate) fn row_json(r: &CoeffRow) -> Value {
    json!({
        "var": json::var_name(r.var),
        "coeffs": r.values,
        "exact": r.exact,
    })
}

/// The numerator and denominator of any kind as the contract's polynomials.
pub(crate) fn parts_json(g: &AnyTf) -> Result<(Value, Value), CliError> {
    if let Some((n, d)) = g.exact_parts() {
        return Ok((json::poly_q(n), json::poly_q(d)));
    }
    if let Some((n, d)) = g.symbolic_parts() {
        return Ok((poly_sym_json(n), poly_sym_json(d)));
    }
    let (n, d) = g.to_f64_parts().map_err(tf_err)?;
    let (en, ed) = g.exact_forms().map_or((None, None), |(n, d)| (Some(n), Some(d)));
    Ok((poly_f64_json(&n, en), poly_f64_json(&d, ed)))
}

/// The exact period as the contract's number, or null.
fn period_json(t: Option<&Period>) -> Value {
    t.and_then(Period::as_exact).map_or(Value::Null, json::number)
}

/// Known roots as the contract's list of complex numbers (`null` where they
/// depend on the parameters).
fn known_json(r: &KnownRoots) -> Value {
    match r {
        KnownRoots::Exact(rows) => json!(rows_json(rows)),
        KnownRoots::Numeric(r) | KnownRoots::Certified(r) => json!(roots_json(r)),
        _ => Value::Null,
    }
}

/// Known roots as one line; `names` are the parameters they depend on,
/// `exact` the exact polynomial whose roots they are, if known (its rows
/// from [`roots_of`], told apart).
fn known_line(r: &KnownRoots, names: &str, exact: Option<&Poly<Q>>) -> String {
    match r {
        KnownRoots::Exact(_) if let Some(p) = exact => {
            let (rows, algebraic) = roots_of(p);
            roots_line(&rows, &algebraic)
        }
        KnownRoots::Exact(rows) => roots_line(rows, &vec![None; rows.len()]),
        KnownRoots::Numeric(r) => numeric_line(r),
        KnownRoots::Certified(r) if r.is_empty() => "none".to_string(),
        KnownRoots::Certified(r) => format!("{} ({CONSTANT_ROOTS_NOTE})", display_roots(r)),
        _ => format!("depend on {names}"),
    }
}

/// The transfer-function object of the contract.
pub(crate) fn to_json(g: &AnyTf) -> Result<Value, CliError> {
    let (num, den) = parts_json(g)?;
    let w_scale = g.w_scale().as_ref().map_or(Value::Null, json::number);
    let mut v = json!({
        "domain": g.plane().name(),
        "T": period_json(g.period()),
        "w_scale": w_scale,
        "num": num,
        "den": den,
        "text": g.to_string(),
        "latex": g.latex(),
    });
    let (zeros, poles) = (g.zeros().map_err(tf_err)?, g.poles().map_err(tf_err)?);
    v["zeros"] = known_json(&zeros);
    v["poles"] = known_json(&poles);
    match g.kind() {
        CoeffKind::Exact => {
            let (n, _) = g.exact_parts().expect("exact");
            v["gain"] = json!(q_to_f64(&n.leading_coeff()));
        }
        CoeffKind::Symbolic => {
            let (n, _) = g.symbolic_parts().expect("symbolic");
            if [&zeros, &poles].iter().any(|r| matches!(r, KnownRoots::Certified(_))) {
                v["roots_note"] = json!(CONSTANT_ROOTS_NOTE);
            }
            let gain = n.leading_coeff();
            v["gain"] = gain.as_constant().as_ref().map_or(Value::Null, json::number);
            v["gain_exact"] = json!(gain.to_string());
            v["params"] = json!(g.params());
            v["T_exact"] = g
                .period()
                .and_then(Period::as_symbol)
                .map_or(Value::Null, |t| json!(t.to_string()));
        }
        CoeffKind::Numeric => {
            let (n, _) = g.to_f64_parts().map_err(tf_err)?;
            v["gain"] = json!(n.leading_coeff());
        }
    }
    Ok(v)
}

/// The forms of the value's printing other than the ratio of polynomials.
fn zpk_text(g: &AnyTf, latex: bool) -> Result<String, CliError> {
    g.zpk_text(latex).map_err(tf_err)
}

fn bode_text(g: &AnyTf, latex: bool) -> Result<String, CliError> {
    g.bode_text(latex).map_err(|e| match e {
        TfError::WrongDomain { .. } => CliError::bad(
            "the Bode form is for functions of s or w; map a z-domain function with `zplane w` first",
        ),
        other => tf_err(other),
    })
}

/// Prints a transfer function in the asked form: `poly` (polynomials in the
/// variable), `zinv` (powers of `z^-1`, the way the seeds write difference
/// equations), `zpk` (zero-pole-gain) or `bode` (normalised Bode form).
pub(crate) fn show(g: &AnyTf, form: &str, out: &mut Output) -> Result<(), CliError> {
    if g.kind() == CoeffKind::Symbolic && matches!(form, "zpk" | "bode") {
        if g.params().is_empty() {
            return Err(CliError::bad(format!(
                "--form {form} is given for rational coefficients, and these contain known \
                 constants; use --form poly or zinv"
            )));
        }
        return Err(CliError::bad(format!(
            "--form {form} needs numeric roots, but the coefficients depend on {}; \
             use --form poly or zinv, or give numbers for the parameters",
            g.params().join(", ")
        )));
    }
    if form == "zinv" && g.plane() != Plane::Z {
        return Err(CliError::bad(format!(
            "--form zinv needs a z-domain function, found one in {}",
            g.plane().name()
        )));
    }
    let view = if form == "zinv" { g.zinv().map_err(tf_err)? } else { g.clone() };
    if out.json {
        let mut v = to_json(g)?;
        match form {
            "zinv" => {
                let (n, d) = parts_json(&view)?;
                v["zinv"] = json!({ "num": n, "den": d, "text": view.to_string() });
            }
            "zpk" => v["zpk"] = json!({ "text": zpk_text(g, false)?, "latex": zpk_text(g, true)? }),
            "bode" => {
                v["bode"] = json!({ "text": bode_text(g, false)?, "latex": bode_text(g, true)? });
            }
            _ => {}
        }
        out.json(&v);
        return Ok(());
    }
    if out.latex {
        match form {
            "zpk" => out.line(&zpk_text(g, true)?),
            "bode" => out.line(&bode_text(g, true)?),
            _ => out.line(&view.latex()),
        }
        return Ok(());
    }
    show_text(g, &view, form, &lhs(g), out)
}

/// Prints a value under a given left-hand side (`G(z)`, `Y(z)`) as a stacked
/// fraction in powers of the variable, with its table.
pub(crate) fn show_as(g: &AnyTf, lhs: &str, out: &mut Output) -> Result<(), CliError> {
    show_text(g, g, "poly", lhs, out)
}

/// The stacked fraction of `view` (or the one-line zpk/Bode form), then the
/// rows of `g` (the same function).
fn show_text(
    g: &AnyTf,
    view: &AnyTf,
    form: &str,
    lhs: &str,
    out: &mut Output,
) -> Result<(), CliError> {
    match form {
        "zpk" => out.line(&format!("{lhs} = {}", zpk_text(g, false)?)),
        "bode" => out.line(&format!("{lhs} = {}", bode_text(g, false)?)),
        _ => {
            let den = view.den_text();
            out.text(&layout::fraction(lhs, &view.num_text(), den.as_deref()));
            if let Some(approx) = view.approx_text() {
                out.line(&format!("{}≈ {approx}", " ".repeat(lhs.chars().count() + 1)));
            }
        }
    }
    out.line("");
    out.text(&layout::table(&rows(g)?));
    Ok(())
}

/// The rows under a function: zeros, poles, gain (and the parameters), and
/// the sample period.
fn rows(g: &AnyTf) -> Result<Vec<Vec<String>>, CliError> {
    let row = |k: &str, v: String| vec![k.to_string(), v];
    let names = g.params().join(", ");
    let (num, den) = g.exact_parts().map_or((None, None), |(n, d)| (Some(n), Some(d)));
    let mut rows = vec![
        row("zeros", known_line(&g.zeros().map_err(tf_err)?, &names, num)),
        row("poles", known_line(&g.poles().map_err(tf_err)?, &names, den)),
    ];
    match g.kind() {
        CoeffKind::Exact => {
            let (n, _) = g.exact_parts().expect("exact");
            rows.push(row("gain", num::exact(&n.leading_coeff())));
        }
        CoeffKind::Symbolic => {
            let (n, _) = g.symbolic_parts().expect("symbolic");
            rows.push(row("gain", n.leading_coeff().to_string()));
            if !names.is_empty() {
                rows.push(row("params", names.clone()));
            }
        }
        CoeffKind::Numeric => {
            let (n, _) = g.to_f64_parts().map_err(tf_err)?;
            rows.push(row("gain", num::real(n.leading_coeff())));
        }
    }
    // An exact value prints only an exact period (as before: a symbolic one
    // belongs to a symbolic value).
    let t = match g.kind() {
        CoeffKind::Symbolic => g.period(),
        _ => g.period().filter(|t| t.as_exact().is_some()),
    };
    if let Some(t) = t {
        rows.push(row("T", format!("{t} s")));
    }
    Ok(rows)
}
