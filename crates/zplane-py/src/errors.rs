//! The exception hierarchy, the mapping of library errors onto it, and the
//! panic guard at the boundary.
//!
//! Every exception derives from `zplane.ZplaneError`, itself a `ValueError`:
//! bad input is a value error in Python's terms. `ParseError` carries the
//! position (`start`, `end`, byte offsets into `input`); `LimitError` says an
//! input passed a documented bound; `InternalError` is a panic of the library
//! caught at the boundary (a bug to report), so no input ends the interpreter.

use std::panic::{AssertUnwindSafe, catch_unwind};

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    zplane,
    ZplaneError,
    PyValueError,
    "Base of every zplane error: bad input or a computation that cannot be done."
);
create_exception!(
    zplane,
    ParseError,
    ZplaneError,
    "An expression that does not parse; `start`, `end` are byte offsets into `input`."
);
create_exception!(
    zplane,
    LimitError,
    ZplaneError,
    "An input above a documented bound (bytes, degree, table work)."
);
create_exception!(
    zplane,
    InternalError,
    ZplaneError,
    "A defect of zplane caught at the boundary (a panic); please report it."
);

/// A plain zplane error with a message.
pub(crate) fn err(message: impl Into<String>) -> PyErr {
    ZplaneError::new_err(message.into())
}

/// An input-limit error with a message.
pub(crate) fn limit(message: impl Into<String>) -> PyErr {
    LimitError::new_err(message.into())
}

/// A parse error at bytes `start..end` of `input`: the message shows the
/// input with a caret under the place, and the exception carries the facts.
pub(crate) fn parse(input: &str, e: &zplane::poly::ParseError) -> PyErr {
    let text = format!("{e}\n{}", e.render(input));
    Python::attach(|py| {
        let err = ParseError::new_err(text);
        let v = err.value(py);
        let facts = v
            .setattr("input", input)
            .and_then(|()| v.setattr("start", e.start))
            .and_then(|()| v.setattr("end", e.end))
            .and_then(|()| v.setattr("message", e.message.as_str()));
        match facts {
            Ok(()) => err,
            Err(other) => other,
        }
    })
}

/// A symbolic-parser error: positioned when it is a parse error.
pub(crate) fn sym(input: &str, e: zplane::sym::SymError) -> PyErr {
    match e {
        zplane::sym::SymError::Parse(p) => parse(input, &p),
        other => err(other.to_string()),
    }
}

/// Runs `f`, turning a panic into [`InternalError`] so that it reaches
/// Python as an exception (with the panic's message) and the interpreter
/// goes on.
pub(crate) fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".to_string());
            Err(InternalError::new_err(format!(
                "internal error in zplane (please report it): {what}"
            )))
        }
    }
}

/// Registers the exceptions on the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ZplaneError", py.get_type::<ZplaneError>())?;
    m.add("ParseError", py.get_type::<ParseError>())?;
    m.add("LimitError", py.get_type::<LimitError>())?;
    m.add("InternalError", py.get_type::<InternalError>())?;
    Ok(())
}
