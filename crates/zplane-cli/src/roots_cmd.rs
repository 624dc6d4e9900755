//! `zplane roots <poly>`: roots with multiplicities, exact where they are
//! rational (or roots of a quadratic factor), with the factorization over
//! the rationals. The rows, each with its own certified algebraic number,
//! come from the library (`zplane::sym::roots::root_rows`); this module
//! only writes them as text, LaTeX or JSON.

use clap::{ArgMatches, Command};
use serde_json::{Value, json};
use zplane::poly::expr::NumFormat;
use zplane::poly::{Complex64, FieldCoeff, Poly, Var};
use zplane::sym::roots::{ExactRoot, root_rows};

use crate::error::CliError;
use crate::{Output, input, json, layout, num};

/// The `roots` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("roots").about("Roots of a polynomial, with multiplicities and exact forms").arg(
        input::expr_arg(
            "poly",
            "POLY",
            "polynomial in s, z, w or z^-1, e.g. \"z^3 - 2.4z^2 + z - 0.4\"",
        ),
    )
}

/// One root for output elsewhere (`show`, `pzmap`): the library's root
/// with its exact form.
pub(crate) use zplane::poly::roots::RootForm as RootRow;

/// Runs `roots`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "poly")?;
    let given = match input::poly("<poly>", text) {
        Ok(p) => p,
        // Known constants (exp(-1)) are not rational: numeric roots from
        // their certified values.
        Err(e) => return run_constants(text, out).unwrap_or(Err(e)),
    };
    if given.is_zero() {
        return Err(CliError::bad(
            "the polynomial is identically zero, so every number is a root; expected a non-zero polynomial",
        ));
    }
    let p = given.in_z();
    // One solve: the exact factorization, then the numeric roots of its
    // irreducible factors; fails only if the numeric solver does not
    // converge on a factor (exit 1).
    let e = p.try_exact_roots()?;
    let rows = root_rows(&e);
    if rows.iter().map(|r| r.multiplicity).sum::<usize>() != p.degree().unwrap_or(0) {
        return Err(CliError::Failed {
            message: "internal: the roots found do not number the degree".into(),
        });
    }
    let factored = zplane::poly::roots::factorization_text(&p, &e);
    if out.json {
        let roots: Vec<Value> = rows
            .iter()
            .map(|r| {
                json!({
                    "re": r.value.re,
                    "im": r.value.im,
                    "abs": r.value.norm(),
                    "multiplicity": r.multiplicity,
                    "exact": r.exact(),
                    "algebraic": r.algebraic().map_or(Value::Null, |a| json::algebraic(a, r.value)),
                })
            })
            .collect();
        let factors: Vec<Value> = e
            .rational
            .iter()
            .map(|(q, m)| (Poly::linear_root(q.clone()).with_var(p.var()), *m))
            .chain(e.factors.iter().map(|f| (f.poly.clone().with_var(p.var()), f.multiplicity)))
            .map(|(f, m)| json!({ "factor": json::poly_q(&f), "multiplicity": m }))
            .collect();
        let mut v = json!({
            "poly": json::poly_q(&p),
            "roots": roots,
            "leading": json::number(&p.leading_coeff()),
            "factors": factors,
            "factored": factored,
        });
        if given.var() == Var::ZInv {
            v["given"] = Value::from(given.to_string());
        }
        out.json(&v);
        return Ok(());
    }
    let values: Vec<Complex64> = rows.iter().map(|r| r.value).collect();
    let texts = num::distinct_complexes(&values);
    let same = num::same_doubles(&values);
    if out.latex {
        let items: Vec<String> =
            rows.iter().zip(&texts).zip(&same).map(|((r, t), &s)| latex_root(r, t, s)).collect();
        out.line(&format!("{} = 0", p.to_latex()));
        out.line(&items.join(", "));
        // Rows marked: the same double as another row's, no closed form.
        if rows.iter().zip(&same).any(|(r, &s)| s && r.exact_expr.is_none()) {
            out.line(LATEX_SAME_DOUBLE_NOTE);
        }
        return Ok(());
    }
    if given.var() == Var::ZInv {
        out.line(&format!("{given} = 0  <=>  {p} = 0"));
    }
    if rows.is_empty() {
        out.line(&format!("{p} has no roots"));
        return Ok(());
    }
    if factored == p.to_string() {
        out.line(&p.to_string());
    } else {
        out.line(&format!("{p} = {factored}"));
    }
    out.line("");
    let var = p.var().name();
    let mut table = vec![vec![
        "root".to_string(),
        format!("|{var}|"),
        "multiplicity".to_string(),
        "exact".to_string(),
    ]];
    for ((r, text), &shared) in rows.iter().zip(texts).zip(&same) {
        let algebraic = r.algebraic().map(ToString::to_string);
        table.push(vec![
            marked(text, shared),
            num::real(r.value.norm()),
            r.multiplicity.to_string(),
            exact_cell(r.exact(), algebraic, shared),
        ]);
    }
    out.text(&layout::table(&table));
    if same.contains(&true) {
        out.line("");
        out.line(SAME_DOUBLE_NOTE);
    }
    Ok(())
}

/// A value's text in a table of roots, marked ` *` when another row's
/// value is the same double.
pub(crate) fn marked(text: String, shared: bool) -> String {
    if shared { format!("{text} *") } else { text }
}

/// The exact column of a table of roots: the closed form where there is
/// one; for a row whose value is the same double as another row's (so
/// marked), its certified algebraic number, or that nothing tells it apart.
pub(crate) fn exact_cell(exact: Option<String>, algebraic: Option<String>, shared: bool) -> String {
    match (exact, algebraic, shared) {
        (Some(e), _, _) => e,
        (None, Some(a), true) => a,
        (None, None, true) => "numeric only, not told apart".into(),
        (None, _, false) => String::new(),
    }
}

/// The note under a table of roots with rows marked `*`.
pub(crate) const SAME_DOUBLE_NOTE: &str =
    "* distinct roots whose values are the same double: the exact column tells them apart";

/// `roots` of a polynomial whose coefficients contain known constants
/// (`z^2 - exp(-1)`): the numeric roots of their certified, correctly
/// rounded values, saying so. `None` when the text is not such a
/// polynomial (the caller reports its own parse error).
fn run_constants(text: &str, out: &mut Output) -> Option<Result<(), CliError>> {
    let g = input::any_tf("<poly>", text, &[], None).ok()?;
    let (num, den) = g.symbolic_parts()?;
    if den.degree() != Some(0) || num.is_zero() {
        return None;
    }
    let p = num.scale(&den.coeff(0).inv());
    let roots = zplane::tf::any::constant_roots(&p)?;
    let note = zplane::tf::any::CONSTANT_ROOTS_NOTE;
    if out.json {
        let rows: Vec<Value> = roots
            .iter()
            .map(|r| {
                json!({
                    "re": r.value.re,
                    "im": r.value.im + 0.0,
                    "abs": r.value.norm(),
                    "multiplicity": r.multiplicity,
                    "exact": Value::Null,
                    "algebraic": Value::Null,
                })
            })
            .collect();
        out.json(&json!({
            "poly": crate::show::poly_sym_json(&p),
            "roots": rows,
            "numeric": true,
            "note": note,
        }));
        return Some(Ok(()));
    }
    out.line(&format!("{p} = 0"));
    out.line("");
    if roots.is_empty() {
        out.line("no roots");
        return Some(Ok(()));
    }
    let var = p.var().name();
    let mut table = vec![vec!["root".to_string(), format!("|{var}|"), "multiplicity".to_string()]];
    for r in &roots {
        table.push(vec![
            num::complex(r.value),
            num::real(r.value.norm()),
            r.multiplicity.to_string(),
        ]);
    }
    out.text(&layout::table(&table));
    out.line("");
    out.line(&format!("roots {note}"));
    Some(Ok(()))
}

/// The line under `roots --latex` when some roots without a closed form
/// are the same double: a LaTeX comment, so the output stays valid LaTeX.
const LATEX_SAME_DOUBLE_NOTE: &str = "% (\\ast) distinct roots whose values are the same double: \
     the exact column of the text table tells them apart";

/// A root in LaTeX: the exact form's tree where known (with `\sqrt{}`),
/// else `value`, its text in the table, marked `(\ast)` when `shared` (its
/// value is the same double as another row's).
fn latex_root(r: &ExactRoot, value: &str, shared: bool) -> String {
    let body = match &r.exact_expr {
        Some(e) => e.latex(&NumFormat::default()),
        None if shared => format!("{value}\\ (\\ast)"),
        None => value.to_string(),
    };
    if r.multiplicity > 1 { format!("{body}\\ (\\times {})", r.multiplicity) } else { body }
}
