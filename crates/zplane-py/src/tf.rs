//! The transfer-function value of the Python package: a thin shell around
//! the library's run-time value [`AnyTf`] (plane S/Z/W × exact, symbolic or
//! `f64` coefficients, exact sample period).
//!
//! Parsing, printing, c2d/d2c (the library plans the route) and the z^-1 and
//! zero-pole-gain forms, the connections (series, parallel, feedback) and
//! the w-plane map are `AnyTf`'s own. The analyses that `AnyTf` does not
//! offer yet (step information, Bode, margins, root locus, inverse Z) go
//! through the typed API underneath (`Tf<D, C>`), in the value's own
//! coefficient kind where it is exact; this is the one place to change
//! when it does.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use zplane::poly::{Poly, Q};
use zplane::tf::analysis::{
    MarginOptions, Num, StepInfoOptions, bode, inverse_z, margins, root_locus, step_info,
};
use zplane::tf::any::{AnyTf, CoeffKind, Parse, Period, Plane, Route};
use zplane::tf::c2d::{C2dMethod, C2dOptions};
use zplane::tf::{Sign, Tf, TfError, Z};

use crate::convert;
use crate::errors;
use crate::input::{MAX_DEGREE, check_size, params as check_params};

/// Longest dead time `c2d` accepts, in sample periods: the command's bound.
/// Each sample of delay is a power of z in the result, so the bound keeps
/// its degree (and memory) in proportion to the input.
const MAX_DELAY_SAMPLES: u32 = 1000;

/// Most bits the exact samples of one `inverse_z` call may hold (2^28, the
/// tables' work limit).
const MAX_SAMPLE_BITS: u128 = 1 << 28;

/// A library error: positioned when it is a parse error of `input`.
pub(crate) fn tf_err(input: &str, e: TfError) -> PyErr {
    match e {
        TfError::Parse(p) => errors::parse(input, &p),
        TfError::DegreeLimit { .. } => errors::limit(e.to_string()),
        other => errors::err(other.to_string()),
    }
}

/// A transfer function in s, z or w with exact, symbolic or numeric
/// coefficients and an exact sample period.
#[pyclass(name = "TransferFunction", module = "zplane", frozen)]
#[derive(Clone)]
pub(crate) struct PyTf {
    pub(crate) v: AnyTf,
    /// Whether a coefficient was given as a Python float (then `c2d` takes
    /// the numeric route by default); kept through the connections.
    floats: bool,
    /// The route of the `c2d` that made this value, if one did.
    route: Option<&'static str>,
}

impl PyTf {
    /// A value of no c2d, from exact input (or carrying `floats`).
    pub(crate) fn new(v: AnyTf) -> PyTf {
        PyTf { v, floats: false, route: None }
    }

    fn derived(&self, v: AnyTf, other: Option<&PyTf>) -> PyTf {
        PyTf { v, floats: self.floats || other.is_some_and(|o| o.floats), route: None }
    }
}

/// Reads a sample period: a decimal or rational string (exact), or a
/// symbol among the parameters.
fn period(text: &str, params: &[String]) -> PyResult<Period> {
    let refs: Vec<&str> = params.iter().map(String::as_str).collect();
    Period::parse(text, &refs).map_err(|e| tf_err(text, e))
}

/// `_tf(text, params, dt)`: parses a transfer function (a ratio in s, z or
/// w, or a difference or differential equation).
/// `floats` says that the text was written from Python floats (by their
/// shortest repr): the value is exact, but `c2d` takes the numeric route by
/// default, as for a numeric value.
#[pyfunction]
#[pyo3(signature = (text, params = Vec::new(), dt = None, floats = false))]
pub(crate) fn tf(
    text: &str,
    params: Vec<String>,
    dt: Option<String>,
    floats: bool,
) -> PyResult<PyTf> {
    errors::guard(|| {
        check_size("the transfer function", text)?;
        check_params(&params)?;
        let refs: Vec<&str> = params.iter().map(String::as_str).collect();
        let t = dt.as_deref().map(|d| period(d, &params)).transpose()?;
        let spec = Parse { params: &refs, period: t, domain: None, max_degree: Some(MAX_DEGREE) };
        let v = AnyTf::parse(text, &spec).map_err(|e| tf_err(text, e))?;
        Ok(PyTf { v, floats, route: None })
    })
}

/// `_tf_f64(num, den, plane, dt)`: a transfer function with `f64`
/// coefficients (highest power first), kept numeric.
#[pyfunction]
#[pyo3(signature = (num, den, plane = "z", dt = None))]
pub(crate) fn tf_f64(
    num: Vec<f64>,
    den: Vec<f64>,
    plane: &str,
    dt: Option<String>,
) -> PyResult<PyTf> {
    errors::guard(|| {
        if num.iter().chain(&den).any(|x| !x.is_finite()) {
            return Err(errors::err("a coefficient is not finite; expected finite numbers"));
        }
        let plane = match plane {
            "s" => Plane::S,
            "z" => Plane::Z,
            "w" => Plane::W,
            other => return Err(errors::err(format!("plane '{other}'; expected 's', 'z' or 'w'"))),
        };
        for (what, p) in [("numerator", &num), ("denominator", &den)] {
            crate::input::check_degree(&format!("the {what}"), p.len().checked_sub(1))?;
        }
        let t = dt.as_deref().map(|d| period(d, &[])).transpose()?;
        let v = plane.var();
        let n = Poly::from_descending(num).with_var(v);
        let d = Poly::from_descending(den).with_var(v);
        Ok(PyTf::new(AnyTf::from_f64(plane, t, n, d).map_err(|e| tf_err("", e))?))
    })
}

fn method(name: &str) -> PyResult<C2dMethod> {
    Ok(match name {
        "zoh" => C2dMethod::Zoh,
        "impulse" => C2dMethod::Impulse,
        "foh" => C2dMethod::Foh,
        "tustin" | "bilinear" => C2dMethod::Tustin,
        "matched" => C2dMethod::Matched,
        other => {
            return Err(errors::err(format!(
                "unknown method '{other}'; expected 'zoh', 'impulse', 'foh', 'tustin' or 'matched'"
            )));
        }
    })
}

/// The route's name for Python, as the docs list them.
fn route_name(r: Route) -> &'static str {
    match r {
        Route::Exact => "exact",
        Route::ExactFormsFactoredValues => "exact_forms_factored_values",
        Route::Symbolic => "symbolic",
        Route::Factored => "factored",
        Route::Numeric => "numeric",
        _ => "other",
    }
}

fn roots_list(rs: Vec<zplane::poly::Root>) -> Vec<num_complex_like::C> {
    let mut out = Vec::new();
    for r in rs {
        for _ in 0..r.multiplicity {
            out.push(num_complex_like::C { re: r.value.re, im: r.value.im });
        }
    }
    out
}

/// A complex number for Python (`complex`).
mod num_complex_like {
    use pyo3::prelude::*;
    pub(crate) struct C {
        pub(crate) re: f64,
        pub(crate) im: f64,
    }
    impl<'py> IntoPyObject<'py> for C {
        type Target = pyo3::types::PyComplex;
        type Output = Bound<'py, pyo3::types::PyComplex>;
        type Error = std::convert::Infallible;
        fn into_pyobject(self, py: Python<'py>) -> Result<Self::Output, Self::Error> {
            Ok(pyo3::types::PyComplex::from_doubles(py, self.re, self.im))
        }
    }
}

/// The period as the typed API's, `1 s` where there is none (forms and
/// responses count samples then).
fn typed_z(v: &AnyTf) -> PyResult<Z> {
    match v.period() {
        Some(p) => Ok(Z::with_period(p.sample_period().map_err(|e| tf_err("", e))?)),
        None => Ok(Z::new(1.0)),
    }
}

impl PyTf {
    fn need_z(&self, what: &str) -> PyResult<()> {
        if self.v.plane() != Plane::Z {
            return Err(errors::err(format!(
                "{what} is for a function of z; this one is of {}",
                self.v.plane()
            )));
        }
        Ok(())
    }

    fn numeric_z(&self) -> PyResult<Tf<Z, f64>> {
        let (n, d) = self.v.to_f64_parts().map_err(|e| tf_err("", e))?;
        Tf::try_new(n, d, typed_z(&self.v)?).map_err(|e| tf_err("", e))
    }
}

#[pymethods]
impl PyTf {
    fn __str__(&self) -> String {
        self.v.to_string()
    }

    fn __repr__(&self) -> String {
        match self.v.period() {
            Some(t) => format!("TransferFunction({}, dt={t})", self.v),
            None => format!("TransferFunction({})", self.v),
        }
    }

    /// LaTeX of the textbook's form.
    fn latex(&self) -> String {
        self.v.latex()
    }

    fn _repr_latex_(&self) -> String {
        format!("${}$", self.v.latex())
    }

    /// HTML for notebooks: the LaTeX in MathJax delimiters (typeset by
    /// Jupyter), the text as the fallback title.
    fn _repr_html_(&self) -> String {
        crate::convert::html_math(&self.v.latex(), &self.v.to_string())
    }

    /// `"s"`, `"z"` or `"w"`.
    #[getter]
    fn plane(&self) -> &'static str {
        self.v.plane().name()
    }

    /// `"exact"`, `"symbolic"` or `"numeric"`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.v.kind() {
            CoeffKind::Exact => "exact",
            CoeffKind::Symbolic => "symbolic",
            CoeffKind::Numeric => "numeric",
        }
    }

    /// The declared parameters the coefficients use.
    #[getter]
    fn params(&self) -> Vec<String> {
        self.v.params().to_vec()
    }

    /// The sample period: a `Fraction` (exact), the symbol's text, or `None`.
    #[getter]
    fn dt<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        match self.v.period() {
            None => Ok(None),
            Some(p) => match p.as_exact() {
                Some(q) => Ok(Some(convert::fraction(py, q)?)),
                None => Ok(Some(p.to_string().into_pyobject(py)?.into_any())),
            },
        }
    }

    /// The numerator's coefficients, highest power first: `Fraction` for
    /// exact, the text of each rational function for symbolic, `float`.
    fn num_coeffs<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.coeffs(py, true)
    }

    /// The denominator's coefficients, as num_coeffs.
    fn den_coeffs<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.coeffs(py, false)
    }

    /// The numerator's text (`None` for the denominator when it is 1).
    fn num_text(&self) -> String {
        self.v.num_text()
    }

    /// The denominator's text; `"1"` when it is 1.
    fn den_text(&self) -> String {
        self.v.den_text().unwrap_or_else(|| "1".to_string())
    }

    /// Both parts as `float` lists, highest power first.
    fn to_f64(&self) -> PyResult<(Vec<f64>, Vec<f64>)> {
        let (n, d) = self.v.to_f64_parts().map_err(|e| tf_err("", e))?;
        Ok((n.coeffs().iter().rev().copied().collect(), d.coeffs().iter().rev().copied().collect()))
    }

    /// The poles with multiplicity (complex), from the exact factorization
    /// for exact coefficients, the known poles or the roots of the
    /// denominator otherwise.
    fn poles(&self) -> PyResult<Vec<num_complex_like::C>> {
        errors::guard(|| {
            let rs = match self.v.exact_parts() {
                Some((_, d)) => d.roots().map_err(|e| errors::err(e.to_string()))?,
                None => self.v.numeric_poles().map_err(|e| tf_err("", e))?,
            };
            Ok(roots_list(rs))
        })
    }

    /// The zeros with multiplicity (complex), as poles.
    fn zeros(&self) -> PyResult<Vec<num_complex_like::C>> {
        errors::guard(|| {
            let rs = match self.v.exact_parts() {
                Some((n, _)) if n.degree().unwrap_or(0) == 0 => Vec::new(),
                Some((n, _)) => n.roots().map_err(|e| errors::err(e.to_string()))?,
                None => self.v.numeric_zeros().map_err(|e| tf_err("", e))?,
            };
            Ok(roots_list(rs))
        })
    }

    /// The exact poles in the textbook's words (`2; 0.2 ± 0.4j (roots of
    /// z^2 - 0.4z + 0.2)`), for exact coefficients.
    fn exact_poles(&self) -> PyResult<Option<String>> {
        Ok(self.v.exact_parts().map(|(_, d)| d.exact_roots().to_string()))
    }

    /// The pulse transfer function for the sample period `dt` (text: exact
    /// decimal, or a parameter) and the route taken. `numeric`: `None`
    /// plans by the input — the numeric route for float input (a numeric
    /// value, or exact coefficients written from Python floats), else the
    /// library's plan (exact, symbolic, or an accurate numeric one);
    /// `True` takes the numeric route on the coefficients' `f64` values;
    /// `False` the library's plan whatever the input.
    #[pyo3(signature = (dt, method = "zoh", delay = 0.0, prewarp = None, numeric = None))]
    fn c2d(
        &self,
        dt: &str,
        method: &str,
        delay: f64,
        prewarp: Option<f64>,
        numeric: Option<bool>,
    ) -> PyResult<(PyTf, &'static str)> {
        errors::guard(|| {
            if !delay.is_finite() || prewarp.is_some_and(|w| !w.is_finite()) {
                return Err(errors::err(
                    "the delay or the prewarp frequency is not finite; expected finite numbers",
                ));
            }
            let t = period(dt, self.v.params())?;
            if let (Some(tq), Some(theta)) = (t.as_exact(), Q::from_float(delay))
                && tq > &Q::from_integer(0.into())
                && theta.clone() / tq > Q::from_integer(MAX_DELAY_SAMPLES.into())
            {
                return Err(errors::limit(format!(
                    "a delay of {delay} s is {} sample periods of T = {dt}, above the delay limit of \
                     {MAX_DELAY_SAMPLES} sample periods; expected a shorter dead time or a longer T",
                    (theta / tq).ceil().to_integer()
                )));
            }
            let opts = C2dOptions { method: self::method(method)?, prewarp, delay };
            let by_type = self.floats && self.v.kind() == CoeffKind::Exact;
            let g = if numeric.unwrap_or(by_type) && self.v.kind() != CoeffKind::Numeric {
                let (n, d) = self.v.to_f64_parts().map_err(|e| tf_err("", e))?;
                AnyTf::from_f64(self.v.plane(), self.v.period().cloned(), n, d)
                    .map_err(|e| tf_err("", e))?
            } else {
                self.v.clone()
            };
            let (v, route) = g.c2d_with_route(&t, &opts).map_err(|e| tf_err(dt, e))?;
            let route = route_name(route);
            Ok((PyTf { v, floats: self.floats, route: Some(route) }, route))
        })
    }

    /// The route of the `c2d` that made this function: `"exact"`,
    /// `"exact_forms_factored_values"`, `"symbolic"`, `"factored"` or
    /// `"numeric"`; `None` for a function no `c2d` made.
    #[getter]
    fn route(&self) -> Option<&'static str> {
        self.route
    }

    /// Whether a coefficient was given as a Python float (`c2d` then takes
    /// the numeric route unless told otherwise).
    #[getter(from_floats)]
    fn float_input(&self) -> bool {
        self.floats
    }

    /// The continuous function of this pulse transfer function (`zoh` or
    /// `tustin`).
    #[pyo3(signature = (method = "zoh"))]
    fn d2c(&self, method: &str) -> PyResult<PyTf> {
        errors::guard(|| {
            let opts = C2dOptions { method: self::method(method)?, ..C2dOptions::default() };
            Ok(self.derived(self.v.d2c(&opts).map_err(|e| tf_err("", e))?, None))
        })
    }

    /// `self · other`.
    fn series(&self, other: &PyTf) -> PyResult<PyTf> {
        errors::guard(|| {
            Ok(self.derived(self.v.series(&other.v).map_err(|e| tf_err("", e))?, Some(other)))
        })
    }

    fn __mul__(&self, other: &PyTf) -> PyResult<PyTf> {
        self.series(other)
    }

    fn __add__(&self, other: &PyTf) -> PyResult<PyTf> {
        self.parallel(other)
    }

    /// `self + other`.
    fn parallel(&self, other: &PyTf) -> PyResult<PyTf> {
        errors::guard(|| {
            Ok(self.derived(self.v.parallel(&other.v).map_err(|e| tf_err("", e))?, Some(other)))
        })
    }

    /// `self/(1 + self·other)` (`sign = -1`, negative feedback, python-control's
    /// default) or `self/(1 - self·other)` (`sign = 1`).
    #[pyo3(signature = (other, sign = -1))]
    fn feedback(&self, other: &PyTf, sign: i32) -> PyResult<PyTf> {
        errors::guard(|| {
            if sign != 1 && sign != -1 {
                return Err(errors::err(format!(
                    "sign {sign}; expected -1 (negative) or 1 (positive)"
                )));
            }
            let sign = if sign < 0 { Sign::Negative } else { Sign::Positive };
            Ok(self
                .derived(self.v.feedback(&other.v, sign).map_err(|e| tf_err("", e))?, Some(other)))
        })
    }

    /// The function in powers of `z^-1`, as text.
    fn zinv_text(&self) -> PyResult<String> {
        Ok(self.v.zinv().map_err(|e| tf_err("", e))?.to_string())
    }

    /// The numeric text rounded to six significant digits.
    fn rounded_text(&self) -> String {
        self.v.rounded_text()
    }

    /// The zero-pole-gain form (four decimals), text or LaTeX.
    #[pyo3(signature = (latex = false))]
    fn zpk_text(&self, latex: bool) -> PyResult<String> {
        errors::guard(|| self.v.zpk_text(latex).map_err(|e| tf_err("", e)))
    }

    /// The w-plane function: Tustin's `w = (2/T)(z - 1)/(z + 1)` with an
    /// exact period, the unit map `z = (1 + w)/(1 - w)` without one (or
    /// with `unit=True`). Exact for exact coefficients.
    #[pyo3(signature = (unit = false))]
    fn w_plane(&self, unit: bool) -> PyResult<PyTf> {
        errors::guard(|| {
            self.need_z("the w-plane map")?;
            let e = |e| tf_err("", e);
            let g = if unit && self.v.period().is_some() {
                // The same function without its period: the unit map.
                let z = Plane::Z;
                if let Some((n, d)) = self.v.exact_parts() {
                    AnyTf::from_exact(z, None, n.clone(), d.clone()).map_err(e)?
                } else if let Some((n, d)) = self.v.symbolic_parts() {
                    AnyTf::from_symbolic(z, None, self.v.params(), n.clone(), d.clone())
                        .map_err(e)?
                } else {
                    let (n, d) = self.v.to_f64_parts().map_err(e)?;
                    AnyTf::from_f64(z, None, n, d).map_err(e)?
                }
            } else {
                self.v.clone()
            };
            Ok(self.derived(g.to_w().map_err(e)?, None))
        })
    }

    /// The unit-step response `y(0) … y(n-1)` of a function of z.
    fn step(&self, n: usize) -> PyResult<Vec<f64>> {
        errors::guard(|| {
            self.need_z("the step response")?;
            if n > 10_000_000 {
                return Err(errors::limit(format!("{n} samples, above the limit of 10000000")));
            }
            self.v.step(n).map_err(|e| tf_err("", e))
        })
    }

    /// The step response's figures: steady state, peak, overshoot (%),
    /// rise and settling (samples and seconds).
    fn step_info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        errors::guard(|| {
            self.need_z("step_info")?;
            let i = step_info(&self.numeric_z()?, StepInfoOptions::default())
                .map_err(|e| tf_err("", e))?;
            let d = PyDict::new(py);
            d.set_item("steady_state", i.steady_state)?;
            d.set_item("peak", i.peak)?;
            d.set_item("peak_sample", i.peak_sample)?;
            d.set_item("peak_time", i.peak_time())?;
            d.set_item("overshoot", i.overshoot)?;
            d.set_item("rise_samples", i.rise_samples)?;
            d.set_item("settling_sample", i.settling_sample)?;
            d.set_item("period", i.period)?;
            Ok(d)
        })
    }

    /// Magnitude (dB) and phase (degrees) at the angular frequencies given.
    fn bode(&self, omega: Vec<f64>) -> PyResult<(Vec<f64>, Vec<f64>)> {
        errors::guard(|| {
            if omega.iter().any(|w| !w.is_finite() || *w < 0.0) {
                return Err(errors::err("frequencies must be finite and non-negative"));
            }
            let b = match self.v.plane() {
                Plane::Z => bode(&self.numeric_z()?, &omega),
                _ => {
                    let (n, d) = self.v.to_f64_parts().map_err(|e| tf_err("", e))?;
                    let g = Tf::try_new(n, d, zplane::tf::S).map_err(|e| tf_err("", e))?;
                    bode(&g, &omega)
                }
            }
            .map_err(|e| tf_err("", e))?;
            Ok((b.mag_db, b.phase_deg))
        })
    }

    /// The root locus of `1 + K L(z)` for this open loop `L(z)`, by the
    /// rules: branches, centroid, asymptotes, break points, unit-circle
    /// crossings and the stable gain intervals (exact for exact input).
    fn root_locus<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        errors::guard(|| {
            self.need_z("the root locus")?;
            match self.exact_z()? {
                Some(g) => locus_dict(py, &root_locus(&g).map_err(|e| tf_err("", e))?),
                None => locus_dict(py, &root_locus(&self.numeric_z()?).map_err(|e| tf_err("", e))?),
            }
        })
    }

    /// The inverse Z-transform `y(k)` by partial fractions: its closed form
    /// as text, and the first `n` samples (exact as `Fraction` when the
    /// terms are rational, else floats).
    #[pyo3(signature = (n = 10))]
    fn inverse_z<'py>(&self, py: Python<'py>, n: usize) -> PyResult<Bound<'py, PyDict>> {
        errors::guard(|| {
            self.need_z("the inverse Z-transform")?;
            if n > 1_000_000 {
                return Err(errors::limit(format!("{n} samples, above the limit of 1000000")));
            }
            let r = match self.exact_z()? {
                Some(g) => inverse_z(&g),
                None => inverse_z(&self.numeric_z()?),
            }
            .map_err(|e| tf_err("", e))?;
            // Exact samples grow (0.5^k has k bits): refuse a request whose
            // samples would hold more than MAX_SAMPLE_BITS, estimated from
            // the last one, instead of working for minutes.
            if let Some(last) = n.checked_sub(1).and_then(|k| r.eval_exact(k)) {
                let bits = (last.numer().bits() + last.denom().bits()) as u128;
                if bits * n as u128 / 2 > MAX_SAMPLE_BITS {
                    return Err(errors::limit(format!(
                        "{n} exact samples would hold about {} bits (the last one {bits}), above the \
                         limit of 2^28 bits; expected fewer samples, or a numeric function \
                         (exact=False)",
                        bits * n as u128 / 2
                    )));
                }
            }
            let d = PyDict::new(py);
            d.set_item("text", r.to_string())?;
            d.set_item("latex", r.latex().to_string())?;
            d.set_item("exact", r.is_exact())?;
            let samples: PyResult<Vec<Bound<'py, PyAny>>> = (0..n)
                .map(|k| match r.eval_exact(k) {
                    Some(q) => convert::fraction(py, &q),
                    None => Ok(r.eval(k).into_pyobject(py)?.into_any()),
                })
                .collect();
            d.set_item("samples", samples?)?;
            Ok(d)
        })
    }

    /// An SVG figure: `"pzmap"` (poles and zeros with the stability
    /// boundary), `"step"` (`n` samples, with the step-response figures),
    /// or `"bode"` (over `omega`, rad/s), from zplane-plot.
    #[pyo3(signature = (kind, n = 50, omega = None))]
    fn svg(&self, kind: &str, n: usize, omega: Option<Vec<f64>>) -> PyResult<String> {
        errors::guard(|| {
            let opts = zplane_plot::PlotOptions::default();
            let plot = |e: zplane_plot::PlotError| errors::err(e.to_string());
            let c = |v: Vec<num_complex_like::C>| -> Vec<zplane::poly::Complex64> {
                v.into_iter().map(|c| zplane::poly::Complex64::new(c.re, c.im)).collect()
            };
            match kind {
                "pzmap" => {
                    let plane = match self.v.plane() {
                        Plane::S => zplane_plot::Plane::S,
                        Plane::Z => zplane_plot::Plane::Z,
                        Plane::W => zplane_plot::Plane::W,
                    };
                    zplane_plot::pole_zero_map_svg(
                        &c(self.poles()?),
                        &c(self.zeros()?),
                        plane,
                        &opts,
                    )
                    .map_err(plot)
                }
                "step" => {
                    let y = self.step(n)?;
                    let t = self.v.period().and_then(Period::to_f64);
                    let info = step_info(&self.numeric_z()?, StepInfoOptions::default()).ok();
                    let band = StepInfoOptions::default().settling_band;
                    zplane_plot::step_response_svg(
                        &zplane_plot::Series::new("y(k)", y),
                        t,
                        info.as_ref(),
                        band,
                        &opts,
                    )
                    .map_err(plot)
                }
                "bode" => {
                    let omega = omega.ok_or_else(|| errors::err("a Bode figure needs omega"))?;
                    let (n_, d_) = self.v.to_f64_parts().map_err(|e| tf_err("", e))?;
                    let (b, nyq) = match self.v.plane() {
                        Plane::Z => {
                            let t = self.v.period().and_then(Period::to_f64).unwrap_or(1.0);
                            (bode(&self.numeric_z()?, &omega), Some(std::f64::consts::PI / t))
                        }
                        _ => (
                            bode(
                                &Tf::try_new(n_, d_, zplane::tf::S).map_err(|e| tf_err("", e))?,
                                &omega,
                            ),
                            None,
                        ),
                    };
                    zplane_plot::bode_svg(&b.map_err(|e| tf_err("", e))?, nyq, &opts).map_err(plot)
                }
                other => Err(errors::err(format!(
                    "unknown figure '{other}'; expected 'pzmap', 'step' or 'bode'"
                ))),
            }
        })
    }

    /// Gain margin (dB) and phase crossover, phase margin (degrees) and
    /// gain crossover (rad/s); `None` where there is none.
    fn margins<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        errors::guard(|| {
            let m = match self.v.plane() {
                Plane::Z => margins(&self.numeric_z()?, MarginOptions::default()),
                _ => {
                    let (n, d) = self.v.to_f64_parts().map_err(|e| tf_err("", e))?;
                    let g = Tf::try_new(n, d, zplane::tf::S).map_err(|e| tf_err("", e))?;
                    margins(&g, MarginOptions::default())
                }
            }
            .map_err(|e| tf_err("", e))?;
            let d = PyDict::new(py);
            d.set_item("gain_margin_db", m.gain_margin_db)?;
            d.set_item("phase_crossover", m.phase_crossover)?;
            d.set_item("phase_margin_deg", m.phase_margin_deg)?;
            d.set_item("gain_crossover", m.gain_crossover)?;
            Ok(d)
        })
    }
}

fn num_py<'py>(py: Python<'py>, n: &Num) -> PyResult<Bound<'py, PyAny>> {
    match n {
        Num::Exact(q) => convert::fraction(py, q),
        other => Ok(other.to_f64().into_pyobject(py)?.into_any()),
    }
}

fn point_dict<'py>(
    py: Python<'py>,
    p: &zplane::tf::analysis::rlocus::LocusPoint,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("point", num_complex_like::C { re: p.point.re, im: p.point.im })?;
    d.set_item("exact", p.exact.as_ref().map(|q| convert::fraction(py, q)).transpose()?)?;
    d.set_item("gain", num_py(py, &p.gain)?)?;
    d.set_item("text", p.algebraic.as_ref().map(ToString::to_string))?;
    d.set_item("gain_text", p.gain_algebraic.as_ref().map(ToString::to_string))?;
    Ok(d)
}

fn locus_dict<'py, C: zplane::poly::FieldCoeff>(
    py: Python<'py>,
    r: &zplane::tf::analysis::rlocus::RootLocus<C>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("branches", r.branches)?;
    d.set_item("centroid", r.centroid.as_ref().map(|c| num_py(py, c)).transpose()?)?;
    d.set_item("asymptote_angles", r.asymptote_angles.clone())?;
    d.set_item("breakaway_poly", r.breakaway_poly.to_string())?;
    let bp: PyResult<Vec<_>> = r
        .breakpoints
        .iter()
        .map(|b| {
            let x = point_dict(py, &b.at)?;
            x.set_item("kind", format!("{:?}", b.kind).to_lowercase())?;
            Ok(x)
        })
        .collect();
    d.set_item("breakpoints", bp?)?;
    let cr: PyResult<Vec<_>> = r.crossings.iter().map(|c| point_dict(py, c)).collect();
    d.set_item("crossings", cr?)?;
    let sg: PyResult<Vec<_>> = r
        .stable_gains
        .iter()
        .map(|(lo, hi)| Ok((num_py(py, lo)?, hi.as_ref().map(|h| num_py(py, h)).transpose()?)))
        .collect();
    d.set_item("stable_gains", sg?)?;
    Ok(d)
}

impl PyTf {
    fn exact_z(&self) -> PyResult<Option<Tf<Z, Q>>> {
        match self.v.exact_parts() {
            Some((n, d)) => Ok(Some(
                Tf::try_new(n.clone(), d.clone(), typed_z(&self.v)?).map_err(|e| tf_err("", e))?,
            )),
            None => Ok(None),
        }
    }

    fn coeffs<'py>(&self, py: Python<'py>, num: bool) -> PyResult<Vec<Bound<'py, PyAny>>> {
        fn pick<T>(num: bool, a: T, b: T) -> T {
            if num { a } else { b }
        }
        if let Some((n, d)) = self.v.exact_parts() {
            return pick(num, n, d)
                .coeffs()
                .iter()
                .rev()
                .map(|c| convert::fraction(py, c))
                .collect();
        }
        if let Some((n, d)) = self.v.symbolic_parts() {
            return pick(num, n, d)
                .coeffs()
                .iter()
                .rev()
                .map(|c| Ok(c.to_string().into_pyobject(py)?.into_any()))
                .collect();
        }
        let (n, d) = self.v.to_f64_parts().map_err(|e| tf_err("", e))?;
        pick(num, &n, &d)
            .coeffs()
            .iter()
            .rev()
            .map(|c| Ok((*c).into_pyobject(py)?.into_any()))
            .collect()
    }
}
