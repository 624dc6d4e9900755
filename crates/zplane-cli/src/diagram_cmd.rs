//! `zplane diagram FILE`: reduce a sampled block diagram (the text format of
//! `zplane-diagram`) by the starred-transform algebra, and evaluate it
//! numerically when every block is concrete.

use clap::{Arg, ArgMatches, Command};
use serde_json::{Value, json};
use zplane_diagram::{Diagram, DiagramError, PulseTransfer, Reduction};

use crate::error::CliError;
use crate::show::{show_as, tf_err, to_json};
use crate::{Output, input, layout};
use zplane::tf::Period;
use zplane::tf::any::{AnyTf, Plane};

/// The `diagram` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("diagram")
        .about("Reduce a sampled block diagram: Y(z), the pulse transfer function, numeric values")
        .arg(Arg::new("file").value_name("FILE").required(true).help(
            "diagram in the text format (examples/diagrams/*.zpd); - reads it from standard input",
        ))
        .arg(
            Arg::new("output")
                .long("output")
                .value_name("NAME")
                .help("the output to solve for, when the diagram has several"),
        )
}

/// A diagram error: the diagram's fault (exit 2) unless a computation on a
/// well-posed diagram failed.
fn diagram_err(file: &str, text: &str, e: DiagramError) -> CliError {
    match e {
        DiagramError::Parse { line, column, .. } => {
            let src = text.lines().nth(line.saturating_sub(1)).unwrap_or("");
            let caret = format!("{}^", " ".repeat(column.saturating_sub(1)));
            CliError::bad(format!("in {file}, {e}\n  {src}\n  {caret}"))
        }
        DiagramError::Tf(_) | DiagramError::C2d(_) => {
            CliError::Failed { message: format!("in {file}: {e}") }
        }
        other => CliError::bad(format!("in {file}: {other}")),
    }
}

/// Runs `diagram`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let file = m.get_one::<String>("file").map_or("", String::as_str);
    let text = if file == "-" {
        input::read_stdin("a diagram")?
    } else {
        input::read_file(file, "a diagram file")?
    };
    let file = if file == "-" { "stdin" } else { file };
    let d: Diagram = text.parse().map_err(|e| diagram_err(file, &text, e))?;
    let red: Reduction = match m.get_one::<String>("output") {
        Some(name) => d.reduce_output(name),
        None => d.reduce(),
    }
    .map_err(|e| diagram_err(file, &text, e))?;
    let input_names: Vec<String> =
        d.inputs().iter().map(|&i| d.node(i).name().to_string()).collect();
    // The pulse transfer function of the only input, or why there is none.
    let (pulse, why) = match input_names.as_slice() {
        [r] => match red.pulse_transfer(r).map_err(|e| diagram_err(file, &text, e))? {
            PulseTransfer::Exists(e) => (Some(e), None),
            PulseTransfer::None { input, atom } => (
                None,
                Some(format!(
                    "no pulse transfer function {}(z)/{input}(z): the input meets a continuous \
                     block before a sampler, so only {atom}(z) exists",
                    red.output()
                )),
            ),
            _ => (None, Some("no pulse transfer function".to_string())),
        },
        [] => (None, Some("the diagram has no input".to_string())),
        _ => (None, Some("several inputs: no single pulse transfer function".to_string())),
    };
    // The file writes the period as a decimal: the exact value it means.
    let t = d.period().and_then(|t| Period::from_decimal_f64(t).ok());
    // Numeric with concrete blocks and a period; otherwise why not.
    let numeric: Result<AnyTf, String> = match &pulse {
        Some(p) => match p.evaluate(&[]) {
            Ok(v) => {
                let (n, den, _) = v.tf.into_parts();
                let f = AnyTf::from_f64(Plane::Z, t.clone(), n, den).map_err(tf_err)?;
                Ok(match v.poles {
                    Some(poles) => f.with_known_poles(poles),
                    None => f,
                })
            }
            Err(
                e @ (DiagramError::SymbolicBlock { .. }
                | DiagramError::NoPeriod
                | DiagramError::C2d(_)),
            ) => Err(e.to_string()),
            Err(e) => return Err(diagram_err(file, &text, e)),
        },
        None => Err(why.clone().unwrap_or_default()),
    };
    // Atoms sorted by name, so the output does not depend on the order the
    // reduction met them in.
    let mut sorted = red.atoms();
    sorted.sort_by(|a, b| a.name().cmp(b.name()));
    let atoms: Vec<Value> = sorted
        .iter()
        .map(|a| json!({"name": a.name(), "definition": a.definition(), "latex": a.latex()}))
        .collect();
    if out.json {
        let pulse_json = pulse.as_ref().map_or(Value::Null, |p| {
            json!({
                "domain": "z",
                "T": t.as_ref().and_then(Period::as_exact).map_or(Value::Null, crate::json::number),
                "w_scale": Value::Null,
                "lhs": p.lhs(),
                "rhs": p.rhs(),
                "text": p.to_string(),
                "latex": p.latex(),
            })
        });
        let numeric_json = match &numeric {
            Ok(n) => to_json(n)?,
            Err(_) => Value::Null,
        };
        out.json(&json!({
            "output": red.to_string(),
            "latex": red.latex(),
            "atoms": atoms,
            "pulse_tf": pulse_json,
            "no_pulse_tf": why,
            "numeric": numeric_json,
            "numeric_note": numeric.as_ref().err(),
        }));
        return Ok(());
    }
    if out.latex {
        out.line(&red.latex());
        if let Some(p) = &pulse {
            out.line(&p.latex());
        }
        return Ok(());
    }
    out.line(&red.to_string());
    match (&pulse, &why) {
        (Some(p), _) => out.line(&p.to_string()),
        (None, Some(w)) => out.line(w),
        (None, None) => {}
    }
    out.line("");
    let rows: Vec<Vec<String>> = sorted
        .iter()
        .map(|a| vec![format!("{}(z)", a.name()), "=".to_string(), a.definition().to_string()])
        .collect();
    if !rows.is_empty() {
        out.text(&layout::table(&rows));
    }
    if let (Ok(n), Some(p)) = (&numeric, &pulse) {
        out.line("");
        show_as(n, p.lhs(), out)?;
    }
    Ok(())
}
