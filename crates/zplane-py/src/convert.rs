//! Values crossing the boundary: exact rationals as `fractions.Fraction`,
//! JSON-shaped results as dicts and lists.

use num_bigint::BigInt;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyList};
use zplane::poly::Q;

static FRACTION: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

/// `q` as a `fractions.Fraction` (exact: numerator and denominator are
/// Python integers of any size).
pub(crate) fn fraction<'py>(py: Python<'py>, q: &Q) -> PyResult<Bound<'py, PyAny>> {
    let cls = FRACTION.get_or_try_init(py, || -> PyResult<Py<PyAny>> {
        Ok(py.import("fractions")?.getattr("Fraction")?.unbind())
    })?;
    let n: &BigInt = q.numer();
    let d: &BigInt = q.denom();
    cls.bind(py).call1((n.clone(), d.clone()))
}

/// A Python rational (`Fraction`, `int`, or a string such as `"0.368"` or
/// `"171/395"`) as an exact `Q`. A `float` is taken at its exact binary value.
pub(crate) fn to_q(v: &Bound<'_, PyAny>) -> PyResult<Q> {
    if let Ok(i) = v.extract::<BigInt>() {
        return Ok(Q::from_integer(i));
    }
    if let Ok(s) = v.extract::<String>() {
        let p: zplane::poly::Poly<Q> = s.parse().map_err(|e| crate::errors::parse(&s, &e))?;
        return match p.degree() {
            None => Ok(Q::from_integer(0.into())),
            Some(0) => Ok(p.coeffs()[0].clone()),
            Some(_) => {
                Err(crate::errors::err(format!("'{s}' is not a number; expected a rational")))
            }
        };
    }
    if let Ok(x) = v.extract::<f64>() {
        if v.hasattr("numerator")? && v.hasattr("denominator")? {
            let n: BigInt = v.getattr("numerator")?.extract()?;
            let d: BigInt = v.getattr("denominator")?.extract()?;
            if d == BigInt::from(0) {
                return Err(crate::errors::err("a rational with denominator 0"));
            }
            return Ok(Q::new(n, d));
        }
        return Q::from_float(x).ok_or_else(|| {
            crate::errors::err(format!("{x} is not finite; expected a finite number"))
        });
    }
    Err(crate::errors::err(format!(
        "{} is not a rational number; expected a Fraction, an int or a decimal string",
        v.repr()?
    )))
}

/// A JSON value as the Python value of the same shape (dict, list, str,
/// int, float, bool, None).
pub(crate) fn json<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use pyo3::IntoPyObjectExt;
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_bound_py_any(py)?,
        Value::Number(n) => match n.as_i64() {
            Some(i) => i.into_bound_py_any(py)?,
            None => n.as_f64().unwrap_or(f64::NAN).into_bound_py_any(py)?,
        },
        Value::String(s) => s.into_bound_py_any(py)?,
        Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(json(py, x)?)?;
            }
            l.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, json(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// HTML for notebooks: `latex` in MathJax display delimiters (Jupyter
/// typesets it), `text` as the element's title; both escaped.
pub(crate) fn html_math(latex: &str, text: &str) -> String {
    let esc = |s: &str| {
        s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
    };
    format!("<div class=\"zplane\" title=\"{}\">\\[{}\\]</div>", esc(text), esc(latex))
}
