//! Python bindings of zplane: the native module `zplane._zplane` under the
//! pure-Python package `zplane` (python/zplane), built by maturin.
//!
//! The Rust side is a thin layer over the library: each function reads its
//! arguments, calls the library, and hands back Python values — exact
//! rationals as `fractions.Fraction`, results as small classes that hold the
//! library's value. The Python side names things as python-control does,
//! turns lists into numpy arrays when numpy is importable, and does the
//! interop with python-control and SymPy. Every entry point runs under
//! `errors::guard`, so a defect of the library raises `zplane.InternalError`
//! instead of ending the interpreter.

mod convert;
mod diagram;
mod errors;
mod input;
mod motor;
mod stability;
mod tf;

use pyo3::prelude::*;

/// The native module.
#[pymodule]
fn _zplane(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    m.add_function(wrap_pyfunction!(stability::stability, m)?)?;
    m.add_class::<stability::Region>()?;
    m.add_class::<stability::AlgebraicNumber>()?;
    m.add_function(wrap_pyfunction!(tf::tf, m)?)?;
    m.add_function(wrap_pyfunction!(tf::tf_f64, m)?)?;
    m.add_class::<stability::TableView>()?;
    m.add_class::<tf::PyTf>()?;
    m.add_class::<diagram::Diagram>()?;
    m.add_class::<diagram::Reduction>()?;
    m.add_class::<motor::Motor>()?;
    Ok(())
}
