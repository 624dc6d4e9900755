//! The DC-motor case study of the seeds: every derived quantity by name,
//! the text table, and the self-contained HTML report, all read from one
//! study derived when the motor is made.

use pyo3::prelude::*;
use zplane::motor::{DcMotor, Study};

use crate::convert;
use crate::errors;

/// The motor of the seeds, with parameters changed by name (`Rp`, `Lp`,
/// `Kt`, `Ke`, `Jm`, `T`; values as exact decimal strings or numbers), and
/// its case study derived once: the JSON, the table and the report read it.
#[pyclass(module = "zplane", frozen)]
pub(crate) struct Motor {
    study: Study,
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
            let study = Study::derive(&m).map_err(|e| errors::err(e.to_string()))?;
            let bad = study.not_finite();
            if !bad.is_empty() {
                let shown: Vec<&str> = bad.iter().take(3).copied().collect();
                return Err(errors::err(format!(
                    "{} derived quantities are not finite ({}{}): the derivation overflows; \
                     expected parameters closer to the seeds' motor",
                    bad.len(),
                    shown.join(", "),
                    if bad.len() > 3 {
                        format!(" and {} more", bad.len() - 3)
                    } else {
                        String::new()
                    }
                )));
            }
            Ok(Motor { study })
        })
    }

    /// Everything the command's `motor --json` gives: `motor` (the
    /// parameters, exact and as floats), `quantities` by name (`value`,
    /// `text`, `latex`, `unit`, `seed` with `printed`, `agrees`, `note`),
    /// `digits`, `seed_motor`.
    fn to_json<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        errors::guard(|| convert::json(py, &self.study.json()))
    }

    /// The text table of the command's `motor`.
    fn table(&self) -> PyResult<String> {
        errors::guard(|| Ok(self.study.text_table()))
    }

    /// The self-contained HTML report (typeset formulas, figures inline).
    fn report_html(&self) -> PyResult<String> {
        errors::guard(|| self.study.render_html().map_err(|e| errors::err(e.to_string())))
    }

    fn __repr__(&self) -> String {
        "Motor(...)".to_string()
    }
}
