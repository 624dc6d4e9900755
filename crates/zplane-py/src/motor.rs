//! The DC-motor case study of the seeds: every derived quantity by name,
//! the text table, and the self-contained HTML report.

use pyo3::prelude::*;
use zplane::motor::{DcMotor, report};

use crate::convert;
use crate::errors;

/// The motor of the seeds, with parameters changed by name (`Rp`, `Lp`,
/// `Kt`, `Ke`, `Jm`, `T`; values as exact decimal strings or numbers).
#[pyclass(module = "zplane", frozen)]
pub(crate) struct Motor {
    m: DcMotor,
}

#[pymethods]
impl Motor {
    #[new]
    #[pyo3(signature = (**set))]
    fn new(set: Option<&Bound<'_, pyo3::types::PyDict>>) -> PyResult<Motor> {
        errors::guard(|| {
            let mut m = DcMotor::default();
            if let Some(set) = set {
                for (k, v) in set.iter() {
                    let name: String = k.extract()?;
                    let value: String = match v.extract::<String>() {
                        Ok(s) => s,
                        Err(_) => v.str()?.to_string(),
                    };
                    m.set(&name, &value).map_err(|e| errors::err(e.to_string()))?;
                }
            }
            Ok(Motor { m })
        })
    }

    /// Everything the command's `motor --json` gives: `motor` (the
    /// parameters, exact and as floats), `quantities` by name (`value`,
    /// `text`, `latex`, `unit`, `seed` with `printed`, `agrees`, `note`),
    /// `digits`, `seed_motor`.
    fn to_json<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        errors::guard(|| {
            let v = report::json(&self.m).map_err(|e| errors::err(e.to_string()))?;
            convert::json(py, &v)
        })
    }

    /// The text table of the command's `motor`.
    fn table(&self) -> PyResult<String> {
        errors::guard(|| {
            let qs = report::quantities(&self.m).map_err(|e| errors::err(e.to_string()))?;
            Ok(report::text_table(&qs))
        })
    }

    /// The self-contained HTML report (typeset formulas, figures inline).
    fn report_html(&self) -> PyResult<String> {
        errors::guard(|| report::render_html(&self.m).map_err(|e| errors::err(e.to_string())))
    }

    fn __repr__(&self) -> String {
        "Motor(...)".to_string()
    }
}
