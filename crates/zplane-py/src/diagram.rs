//! Sampled block diagrams: the library's text format, the starred-transform
//! reduction, the pulse transfer function and its numeric value.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use zplane::diagram::{
    Diagram as LibDiagram, DiagramError, PulseTransfer, Reduction as LibReduction,
};

use zplane::tf::any::{AnyTf, Period, Plane};

use crate::errors;
use crate::input::check_size;

/// A diagram error; a parse error carries `line` and `column` (from 1) and
/// the offending line.
fn diagram_err(text: &str, e: DiagramError) -> PyErr {
    match &e {
        DiagramError::Parse { line, column, .. } => {
            let src = text.lines().nth(line.saturating_sub(1)).unwrap_or("");
            let caret = format!("{}^", " ".repeat(column.saturating_sub(1)));
            let (line, column) = (*line, *column);
            Python::attach(|py| {
                let err = errors::ParseError::new_err(format!("{e}\n  {src}\n  {caret}"));
                let v = err.value(py);
                let facts = v
                    .setattr("input", text)
                    .and_then(|()| v.setattr("line", line))
                    .and_then(|()| v.setattr("column", column))
                    .and_then(|()| v.setattr("message", e.to_string()));
                match facts {
                    Ok(()) => err,
                    Err(other) => other,
                }
            })
        }
        _ => errors::err(e.to_string()),
    }
}

/// A sampled block diagram (inputs, continuous blocks G(s), samplers, holds,
/// digital blocks D(z), sums), as the library's `Diagram`.
#[pyclass(module = "zplane", frozen)]
pub(crate) struct Diagram {
    text: String,
    d: LibDiagram,
}

/// The reduced output `Y(z)` of a diagram, symbolic in the starred atoms
/// (`GH(z)`, `RG(z)`), as the library's `Reduction`.
#[pyclass(module = "zplane", frozen)]
pub(crate) struct Reduction {
    text: String,
    d: LibDiagram,
    r: LibReduction,
}

#[pymethods]
impl Diagram {
    /// Reads a diagram in the text format (examples/diagrams/*.zpd).
    #[staticmethod]
    fn parse(text: &str) -> PyResult<Diagram> {
        errors::guard(|| {
            check_size("the diagram", text)?;
            let d: LibDiagram = text.parse().map_err(|e| diagram_err(text, e))?;
            Ok(Diagram { text: text.to_string(), d })
        })
    }

    /// Reduces the diagram for its output (or the output named).
    #[pyo3(signature = (output = None))]
    fn reduce(&self, output: Option<&str>) -> PyResult<Reduction> {
        errors::guard(|| {
            let r = match output {
                Some(n) => self.d.reduce_output(n),
                None => self.d.reduce(),
            }
            .map_err(|e| diagram_err(&self.text, e))?;
            Ok(Reduction { text: self.text.clone(), d: self.d.clone(), r })
        })
    }

    /// The input names.
    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.d.inputs().iter().map(|&i| self.d.node(i).name().to_string()).collect()
    }

    /// The output names.
    #[getter]
    fn outputs(&self) -> Vec<String> {
        self.d.outputs().iter().map(|&i| self.d.node(i).name().to_string()).collect()
    }

    /// The sample period as written, if the diagram gives one.
    #[getter]
    fn period(&self) -> Option<f64> {
        self.d.period()
    }

    fn __repr__(&self) -> String {
        format!("Diagram.parse({:?})", self.text)
    }
}

#[pymethods]
impl Reduction {
    fn __str__(&self) -> String {
        self.r.to_string()
    }

    fn __repr__(&self) -> String {
        format!("Reduction({})", self.r)
    }

    /// The output's name.
    #[getter]
    fn output(&self) -> String {
        self.r.output().to_string()
    }

    /// The reduction in LaTeX.
    fn latex(&self) -> String {
        self.r.latex()
    }

    fn _repr_latex_(&self) -> String {
        format!("$${}$$", self.r.latex())
    }

    fn _repr_html_(&self) -> String {
        crate::convert::html_math(&self.r.latex(), &self.r.to_string())
    }

    /// The starred atoms, sorted by name: `(name, definition, latex)`.
    #[getter]
    fn atoms(&self) -> Vec<(String, String, String)> {
        let mut a = self.r.atoms();
        a.sort_by(|x, y| x.name().cmp(y.name()));
        a.iter()
            .map(|a| (a.name().to_string(), a.definition().to_string(), a.latex().to_string()))
            .collect()
    }

    /// The pulse transfer function `Y(z)/R(z)` of the only input (or the one
    /// named): a dict with `text`, `latex`, `lhs`, `rhs`, and `numeric` (the
    /// value as descending float coefficients `(num, den)` when every block
    /// is concrete and the diagram has a period, else `None` with
    /// `numeric_note` saying why). Raises when no pulse transfer function
    /// exists (the input meets a continuous block before a sampler).
    #[pyo3(signature = (input = None))]
    fn pulse_tf<'py>(
        &self,
        py: Python<'py>,
        input: Option<String>,
    ) -> PyResult<Bound<'py, PyDict>> {
        errors::guard(|| {
            let names: Vec<String> =
                self.d.inputs().iter().map(|&i| self.d.node(i).name().to_string()).collect();
            let input = match (input, names.as_slice()) {
                (Some(i), _) => i,
                (None, [one]) => one.clone(),
                (None, []) => return Err(errors::err("the diagram has no input")),
                (None, _) => {
                    return Err(errors::err(format!(
                        "the diagram has several inputs ({}); name one",
                        names.join(", ")
                    )));
                }
            };
            let e = match self.r.pulse_transfer(&input).map_err(|e| diagram_err(&self.text, e))? {
                PulseTransfer::Exists(e) => e,
                PulseTransfer::None { input, atom } => {
                    return Err(errors::err(format!(
                        "no pulse transfer function {}(z)/{input}(z): the input meets a continuous \
                         block before a sampler, so only {atom}(z) exists",
                        self.r.output()
                    )));
                }
                _ => return Err(errors::err("no pulse transfer function")),
            };
            let d = PyDict::new(py);
            d.set_item("text", e.to_string())?;
            d.set_item("latex", e.latex())?;
            d.set_item("lhs", e.lhs())?;
            d.set_item("rhs", e.rhs())?;
            match e.evaluate(&[]) {
                Ok(v) => {
                    let (n, den, _) = v.tf.into_parts();
                    let desc = |p: &zplane::poly::Poly<f64>| -> Vec<f64> {
                        p.coeffs().iter().rev().copied().collect()
                    };
                    d.set_item("numeric", (desc(&n), desc(&den)))?;
                    // The value as a transfer function, its period exact as
                    // the diagram writes it (the shortest decimal of the f64).
                    let t = match self.d.period() {
                        Some(t) => Some(
                            Period::parse(&format!("{t}"), &[])
                                .map_err(|e| crate::tf::tf_err("period", e))?,
                        ),
                        None => None,
                    };
                    let v = AnyTf::from_f64(Plane::Z, t, n, den)
                        .map_err(|e| crate::tf::tf_err("", e))?;
                    d.set_item("tf", crate::tf::PyTf::new(v))?;
                    d.set_item("numeric_note", py.None())?;
                }
                Err(
                    err @ (DiagramError::SymbolicBlock { .. }
                    | DiagramError::NoPeriod
                    | DiagramError::C2d(_)),
                ) => {
                    d.set_item("numeric", py.None())?;
                    d.set_item("tf", py.None())?;
                    d.set_item("numeric_note", err.to_string())?;
                }
                Err(err) => return Err(diagram_err(&self.text, err)),
            }
            d.set_item("period", self.d.period())?;
            Ok(d)
        })
    }
}
