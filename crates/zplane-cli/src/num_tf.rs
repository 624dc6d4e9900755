//! Transfer functions with numeric coefficients (results of `c2d`, `d2c`),
//! optionally with their exact forms: coefficients that are exact
//! expressions in constants such as `exp(-1/10)`.

use serde_json::{Value, json};
use zplane::poly::roots::{Root, display_roots};
use zplane::poly::{Complex64, Poly, Q, Var};
use zplane::sym::RatFn;

use crate::error::CliError;
use crate::sym_tf::{latex_ratio, sym_latex_ratio, sym_poly_text, sym_ratio_text, zinv};
use crate::tf_cmd::ratio_text;
use crate::{Output, json, layout, num};

/// A transfer function with `f64` coefficients (monic denominator), and the
/// exact coefficients where the computation was exact.
#[derive(Debug, Clone)]
pub(crate) struct NumTf {
    /// The domain variable.
    pub(crate) domain: Var,
    /// The sample period, where it applies.
    pub(crate) t: Option<Q>,
    /// Numerator.
    pub(crate) num: Poly<f64>,
    /// Monic denominator.
    pub(crate) den: Poly<f64>,
    /// The exact numerator and denominator (same degrees), where known.
    pub(crate) exact: Option<(Poly<RatFn>, Poly<RatFn>)>,
    /// The poles with their multiplicities where they are known better than
    /// as the numeric roots of `den` (from an exact factorization: the
    /// images `e^{pT}` of exact continuous poles); their count is the
    /// degree of `den`.
    pub(crate) poles: Option<Vec<Root>>,
}

/// A root list of a numeric polynomial, each root repeated by its
/// multiplicity, sorted by decreasing real part then imaginary part.
fn roots(p: &Poly<f64>) -> Result<Vec<Root>, CliError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    let mut r = p.roots().map_err(|e| CliError::Failed { message: e.to_string() })?;
    r.sort_by(|a, b| b.value.re.total_cmp(&a.value.re).then(b.value.im.total_cmp(&a.value.im)));
    Ok(r)
}

fn root_list(r: &[Root]) -> Vec<Value> {
    r.iter()
        .flat_map(|r| {
            // A real root is printed with an imaginary part of 0, never -0.
            let z = Complex64::new(r.value.re, if r.value.im == 0.0 { 0.0 } else { r.value.im });
            std::iter::repeat_n(json::complex(z), r.multiplicity)
        })
        .collect()
}

/// The polynomial rounded to six significant digits, for reading.
pub(crate) fn rounded_f64(p: &Poly<f64>) -> Poly<f64> {
    p.map(|&x| format!("{x:.5e}").parse().unwrap_or(x))
}

/// A numeric polynomial as JSON; `exact` when the exact coefficients are known.
pub(crate) fn poly_f64_json(p: &Poly<f64>, exact: Option<&Poly<RatFn>>) -> Value {
    let mut v = json!({
        "var": json::var_name(p.var()),
        "coeffs": p.to_descending(),
    });
    if let Some(e) = exact {
        v["exact"] = json!(e.to_descending().iter().map(ToString::to_string).collect::<Vec<_>>());
    }
    v
}

impl NumTf {
    /// `num/den` made monic, in `domain`.
    pub(crate) fn new(domain: Var, t: Option<Q>, num: Poly<f64>, den: Poly<f64>) -> Self {
        let lc = den.leading_coeff();
        let (num, den) = (num.scale(&(1.0 / lc)), den.monic());
        NumTf {
            domain,
            t,
            num: num.with_var(domain),
            den: den.with_var(domain),
            exact: None,
            poles: None,
        }
    }

    /// The function with exact coefficients; the numeric ones are their values.
    pub(crate) fn from_exact(
        domain: Var,
        t: Option<Q>,
        num: Poly<RatFn>,
        den: Poly<RatFn>,
    ) -> Result<Self, CliError> {
        let value = |p: &Poly<RatFn>| -> Result<Poly<f64>, CliError> {
            let c: Result<Vec<f64>, _> =
                p.coeffs().iter().map(|c| c.eval_f64(&Default::default())).collect();
            Ok(Poly::from_ascending(c.map_err(|e| CliError::Failed { message: e.to_string() })?)
                .with_var(domain))
        };
        let (n, d) = (value(&num)?, value(&den)?);
        Ok(NumTf {
            domain,
            t,
            num: n,
            den: d,
            exact: Some((num.with_var(domain), den.with_var(domain))),
            poles: None,
        })
    }

    /// The same function with its poles known (with multiplicities); ignored
    /// unless their count is the degree of the denominator.
    pub(crate) fn with_poles(mut self, poles: Vec<Root>) -> Self {
        let n: usize = poles.iter().map(|r| r.multiplicity).sum();
        if n == self.den.degree().unwrap_or(0) {
            self.poles = Some(poles);
        }
        self
    }

    /// The poles: the known ones, else the numeric roots of the denominator.
    fn pole_list(&self) -> Result<Vec<Root>, CliError> {
        match &self.poles {
            Some(p) => Ok(p.clone()),
            None => roots(&self.den),
        }
    }

    /// Whether every exact coefficient is a rational number.
    fn exact_rational(&self) -> bool {
        self.exact.as_ref().is_some_and(|(n, d)| {
            n.coeffs().iter().chain(d.coeffs()).all(|c| c.as_constant().is_some())
        })
    }

    /// The `w_scale` of the contract (none outside the w-plane).
    fn w_scale(&self) -> Option<Q> {
        match (self.domain, &self.t) {
            (Var::W, Some(t)) => Some(Q::from_integer(2.into()) / t),
            (Var::W, None) => Some(Q::from_integer(1.into())),
            _ => None,
        }
    }

    /// The one-line text: exact where known, else rounded to six digits.
    pub(crate) fn text(&self) -> String {
        match &self.exact {
            Some((n, d)) => sym_ratio_text(n, d),
            None => self.approx_text(),
        }
    }

    /// The rounded numeric form.
    pub(crate) fn approx_text(&self) -> String {
        ratio_text(&rounded_f64(&self.num), &rounded_f64(&self.den))
    }

    /// LaTeX, exact where known.
    pub(crate) fn latex(&self) -> String {
        match &self.exact {
            Some((n, d)) => sym_latex_ratio(n, d),
            None => latex_ratio(&rounded_f64(&self.num), &rounded_f64(&self.den)),
        }
    }

    /// The transfer-function object of the contract.
    pub(crate) fn to_json(&self) -> Result<Value, CliError> {
        let (en, ed) = match &self.exact {
            Some((n, d)) => (Some(n), Some(d)),
            None => (None, None),
        };
        Ok(json!({
            "domain": self.domain.name(),
            "T": self.t.as_ref().map_or(Value::Null, json::number),
            "w_scale": self.w_scale().as_ref().map_or(Value::Null, json::number),
            "num": poly_f64_json(&self.num, en),
            "den": poly_f64_json(&self.den, ed),
            "zeros": root_list(&roots(&self.num)?),
            "poles": root_list(&self.pole_list()?),
            "gain": self.num.leading_coeff(),
            "text": self.text(),
            "latex": self.latex(),
        }))
    }

    /// Prints the stacked fraction (exact where known, with the rounded form
    /// below when they differ), then zeros, poles, gain and sample period.
    pub(crate) fn show(&self, lhs: &str, out: &mut Output) -> Result<(), CliError> {
        self.show_form(lhs, "poly", out)
    }

    /// The same function with numerator and denominator in powers of `z^-1`
    /// (for printing only: its roots are not the function's).
    fn zinv_view(&self) -> NumTf {
        let (num, den) = zinv(&self.num, &self.den);
        NumTf {
            domain: self.domain,
            t: self.t.clone(),
            num,
            den,
            exact: self.exact.as_ref().map(|(n, d)| zinv(n, d)),
            poles: None,
        }
    }

    /// Prints in the asked form: `poly` (powers of z) or `zinv` (powers of
    /// `z^-1`, the way the seeds write difference equations).
    pub(crate) fn show_form(
        &self,
        lhs: &str,
        form: &str,
        out: &mut Output,
    ) -> Result<(), CliError> {
        let view = if form == "zinv" { self.zinv_view() } else { self.clone() };
        if out.json {
            let mut v = self.to_json()?;
            if form == "zinv" {
                let (en, ed) = match &view.exact {
                    Some((n, d)) => (Some(n), Some(d)),
                    None => (None, None),
                };
                v["zinv"] = json!({
                    "num": poly_f64_json(&view.num, en),
                    "den": poly_f64_json(&view.den, ed),
                    "text": view.text(),
                });
            }
            out.json(&v);
            return Ok(());
        }
        if out.latex {
            out.line(&view.latex());
            return Ok(());
        }
        view.show_text(lhs, self, out)
    }

    /// The stacked fraction of `self` and the rows of `of` (the same function).
    fn show_text(&self, lhs: &str, of: &NumTf, out: &mut Output) -> Result<(), CliError> {
        let (n, d) = match &self.exact {
            Some((n, d)) => (sym_poly_text(n), sym_poly_text(d)),
            None => (rounded_f64(&self.num).to_string(), rounded_f64(&self.den).to_string()),
        };
        let unit = d == "1";
        out.text(&layout::fraction(lhs, &n, (!unit).then_some(d.as_str())));
        let approx = self.approx_text();
        if self.exact.is_some()
            && (!self.exact_rational() || self.text().contains('/'))
            && approx != self.text()
        {
            out.line(&format!("{}≈ {approx}", " ".repeat(lhs.chars().count() + 1)));
        }
        out.line("");
        let line = |r: Vec<Root>| {
            if r.is_empty() { "none".to_string() } else { display_roots(&r).to_string() }
        };
        let mut rows = vec![
            vec!["zeros".to_string(), line(roots(&of.num)?)],
            vec!["poles".to_string(), line(of.pole_list()?)],
            vec!["gain".to_string(), num::real(of.num.leading_coeff())],
        ];
        if let Some(t) = &self.t {
            rows.push(vec!["T".to_string(), format!("{} s", num::exact(t))]);
        }
        out.text(&layout::table(&rows));
        Ok(())
    }
}
