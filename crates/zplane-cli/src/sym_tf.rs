//! Transfer functions whose coefficients are rational functions of declared
//! parameters (`--param K,a`): reduced exactly, printed, and written as the
//! contract's JSON with symbolic coefficients as strings.

use serde_json::{Value, json};
use zplane::poly::parse::Ratio;
use zplane::poly::{Coeff, FieldCoeff, Poly, Q, Var};
use zplane::sym::RatFn;

use crate::error::CliError;
use crate::tf_cmd::ExactTf;
use crate::{Output, json, layout, num};

/// Cancels the gcd of `num/den` exactly and makes `den` monic; a zero
/// numerator comes back over `1`.
pub(crate) fn reduce_parts<C: FieldCoeff>(num: Poly<C>, den: Poly<C>) -> (Poly<C>, Poly<C>) {
    if num.is_zero() {
        return (num, Poly::one());
    }
    let g = num.gcd(&den);
    let (num, den) = if g.degree().unwrap_or(0) > 0 {
        (num.div_exact(&g).unwrap_or(num), den.div_exact(&g).unwrap_or(den))
    } else {
        (num, den)
    };
    let lc = den.leading_coeff();
    (num.scale(&lc.inv()), den.monic())
}

/// The polynomial with constant (parameter-free) coefficients, if it has them.
pub(crate) fn constant_poly(p: &Poly<RatFn>) -> Option<Poly<Q>> {
    let c: Option<Vec<Q>> = p.coeffs().iter().map(RatFn::as_constant).collect();
    Some(Poly::from_ascending(c?).with_var(p.var()))
}

/// A polynomial with symbolic coefficients: `coeffs` is `null` and `exact`
/// holds each coefficient as text, highest power first.
pub(crate) fn poly_sym_json(p: &Poly<RatFn>) -> Value {
    if let Some(q) = constant_poly(p) {
        return json::poly_q(&q);
    }
    json!({
        "var": json::var_name(p.var()),
        "coeffs": Value::Null,
        "exact": p.to_descending().iter().map(ToString::to_string).collect::<Vec<_>>(),
    })
}

/// A transfer function over Q(parameters), reduced: `num` and `den`
/// coprime, `den` monic.
#[derive(Debug, Clone)]
pub(crate) struct SymTf {
    /// The domain variable (`s`, `z` or `w`).
    pub(crate) domain: Var,
    /// The sample period, where given.
    pub(crate) t: Option<Q>,
    /// Numerator.
    pub(crate) num: Poly<RatFn>,
    /// Monic denominator.
    pub(crate) den: Poly<RatFn>,
    /// The declared parameters.
    pub(crate) params: Vec<String>,
    /// A symbolic sample period (`--T T` with `T` declared), where given.
    pub(crate) t_sym: Option<RatFn>,
}

impl SymTf {
    /// Reduces a parsed ratio.
    pub(crate) fn reduce(r: Ratio<RatFn>, domain: Var, t: Option<Q>, params: &[String]) -> Self {
        let (num, den) = reduce_parts(r.num, r.den);
        SymTf {
            domain,
            t,
            num: num.with_var(domain),
            den: den.with_var(domain),
            params: params.to_vec(),
            t_sym: None,
        }
    }

    /// The same function with exact rational coefficients, when no
    /// coefficient depends on a parameter.
    pub(crate) fn to_exact(&self) -> Option<ExactTf> {
        Some(ExactTf {
            domain: self.domain,
            t: self.t.clone(),
            num: constant_poly(&self.num)?,
            den: constant_poly(&self.den)?,
        })
    }

    /// `w_scale` of the contract, as for [`ExactTf::w_scale`].
    fn w_scale(&self) -> Option<Q> {
        ExactTf { domain: self.domain, t: self.t.clone(), num: Poly::one(), den: Poly::one() }
            .w_scale()
    }

    /// Plain one-line text.
    pub(crate) fn text(&self) -> String {
        sym_ratio_text(&self.num, &self.den)
    }

    /// LaTeX: `\frac{num}{den}`.
    pub(crate) fn latex(&self) -> String {
        sym_latex_ratio(&self.num, &self.den)
    }

    /// The gain: the numerator's leading coefficient (the denominator is monic).
    fn gain(&self) -> RatFn {
        self.num.leading_coeff()
    }

    /// The zeros when the monic numerator has constant coefficients (a
    /// parameter only in the gain, as in `K z/(z - 1)`), else `None`.
    fn zeros(&self) -> Option<ExactTf> {
        let lc = self.num.leading_coeff();
        let monic = if lc.is_zero() { Poly::one() } else { self.num.scale(&lc.inv()) };
        Some(ExactTf {
            domain: self.domain,
            t: None,
            num: constant_poly(&monic)?,
            den: Poly::one(),
        })
    }

    /// The poles when the denominator has constant coefficients.
    fn poles(&self) -> Option<ExactTf> {
        Some(ExactTf {
            domain: self.domain,
            t: None,
            num: constant_poly(&self.den)?,
            den: Poly::one(),
        })
    }

    /// The transfer-function object of the contract: symbolic coefficients as
    /// strings (`coeffs` null), `zeros`/`poles` as complex lists where they
    /// do not depend on a parameter and `null` where they do, `gain` a number
    /// when constant (else `null`, with the text in `gain_exact`).
    pub(crate) fn to_json(&self) -> Value {
        let roots = |e: Option<ExactTf>, p: &Poly<RatFn>| match (e, constant_roots(p)) {
            (Some(e), _) => e.to_json()["zeros"].clone(),
            (None, Some(r)) => r
                .iter()
                .flat_map(|r| {
                    // A real root has `im` exactly 0 (never -0).
                    let z = zplane::poly::Complex64::new(r.value.re, r.value.im + 0.0);
                    std::iter::repeat_n(json::complex(z), r.multiplicity)
                })
                .collect(),
            (None, None) => Value::Null,
        };
        let numeric = self.zeros().is_none() && constant_roots(&self.num).is_some()
            || self.poles().is_none() && constant_roots(&self.den).is_some();
        let g = self.gain();
        let mut v = json!({
            "domain": self.domain.name(),
            "T": self.t.as_ref().map_or(Value::Null, json::number),
            "w_scale": self.w_scale().as_ref().map_or(Value::Null, json::number),
            "num": poly_sym_json(&self.num),
            "den": poly_sym_json(&self.den),
            "zeros": roots(self.zeros(), &self.num),
            "poles": roots(self.poles(), &self.den),
            "gain": g.as_constant().as_ref().map_or(Value::Null, json::number),
            "gain_exact": g.to_string(),
            "params": self.params,
            "T_exact": self.t_sym.as_ref().map_or(Value::Null, |t| json!(t.to_string())),
            "text": self.text(),
            "latex": self.latex(),
        });
        if numeric {
            v["roots_note"] = json!(CONSTANT_ROOTS_NOTE);
        }
        v
    }
}

/// `\frac{num}{den}` with symbolic coefficients, or the numerator alone over 1.
pub(crate) fn sym_latex_ratio(num: &Poly<RatFn>, den: &Poly<RatFn>) -> String {
    if den.degree() == Some(0) && den.leading_coeff().is_one() {
        sym_poly_latex(num)
    } else {
        format!("\\frac{{{}}}{{{}}}", sym_poly_latex(num), sym_poly_latex(den))
    }
}

/// `\frac{num}{den}` for any coefficient kind, or the numerator alone over 1.
pub(crate) fn latex_ratio<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> String {
    if den.degree() == Some(0) && den.leading_coeff().is_one() {
        num.to_latex()
    } else {
        format!("\\frac{{{}}}{{{}}}", num.to_latex(), den.to_latex())
    }
}

/// The roots of a polynomial whose coefficients are known constants
/// (`exp(-1)`, no parameter), computed numerically from their certified,
/// correctly rounded values; `None` where a coefficient depends on a
/// parameter or the numeric solver fails.
pub(crate) fn constant_roots(p: &Poly<RatFn>) -> Option<Vec<zplane::poly::Root>> {
    if !p.coeffs().iter().all(zplane::sym::real::is_constant) {
        return None;
    }
    if p.degree().unwrap_or(0) == 0 {
        return Some(Vec::new());
    }
    p.roots().ok()
}

/// What is said of roots computed by [`constant_roots`].
pub(crate) const CONSTANT_ROOTS_NOTE: &str = "numeric, from the certified values of the constants";

/// The rows under a symbolic function: zeros and poles where they are
/// constant (numeric where the coefficients are known constants), the gain,
/// the parameters and the sample period.
fn rows(tf: &SymTf) -> Vec<Vec<String>> {
    let roots = |e: Option<ExactTf>, p: &Poly<RatFn>, which: &str| match (e, constant_roots(p)) {
        (Some(e), _) => crate::tf_cmd::roots_line(&e.zeros()),
        (None, Some(r)) if r.is_empty() => "none".to_string(),
        (None, Some(r)) => {
            format!("{} ({CONSTANT_ROOTS_NOTE})", zplane::poly::roots::display_roots(&r))
        }
        (None, None) => format!("depend on {which}"),
    };
    let names = tf.params.join(", ");
    let mut rows = vec![
        vec!["zeros".to_string(), roots(tf.zeros(), &tf.num, &names)],
        vec!["poles".to_string(), roots(tf.poles(), &tf.den, &names)],
        vec!["gain".to_string(), tf.gain().to_string()],
    ];
    if !names.is_empty() {
        rows.push(vec!["params".to_string(), names.clone()]);
    }
    if let Some(t) = &tf.t {
        rows.push(vec!["T".to_string(), format!("{} s", num::exact(t))]);
    } else if let Some(t) = &tf.t_sym {
        rows.push(vec!["T".to_string(), format!("{t} s")]);
    }
    rows
}

/// Prints a symbolic transfer function in the asked form (`poly` or `zinv`;
/// `zpk` and `bode` need numeric roots). A function that turns out not to
/// depend on the parameters prints as an exact one.
pub(crate) fn show_sym(tf: &SymTf, form: &str, out: &mut Output) -> Result<(), CliError> {
    if let Some(e) = tf.to_exact() {
        return crate::tf_cmd::show(&e, form, out);
    }
    if matches!(form, "zpk" | "bode") {
        if tf.params.is_empty() {
            return Err(CliError::bad(format!(
                "--form {form} is given for rational coefficients, and these contain known \
                 constants; use --form poly or zinv"
            )));
        }
        return Err(CliError::bad(format!(
            "--form {form} needs numeric roots, but the coefficients depend on {}; \
             use --form poly or zinv, or give numbers for the parameters",
            tf.params.join(", ")
        )));
    }
    if form == "zinv" && tf.domain != Var::Z {
        return Err(CliError::bad(format!(
            "--form zinv needs a z-domain function, found one in {}",
            tf.domain.name()
        )));
    }
    let (n, d) =
        if form == "zinv" { zinv(&tf.num, &tf.den) } else { (tf.num.clone(), tf.den.clone()) };
    if out.json {
        let mut v = tf.to_json();
        if form == "zinv" {
            v["zinv"] = json!({ "num": poly_sym_json(&n), "den": poly_sym_json(&d),
                                "text": sym_ratio_text(&n, &d) });
        }
        out.json(&v);
        return Ok(());
    }
    if out.latex {
        out.line(&sym_latex_ratio(&n, &d));
        return Ok(());
    }
    let lhs = format!("G({})", tf.domain.name());
    let den = (!(d.degree() == Some(0) && d.leading_coeff().is_one())).then(|| sym_poly_text(&d));
    out.text(&layout::fraction(&lhs, &sym_poly_text(&n), den.as_deref()));
    out.line("");
    out.text(&layout::table(&rows(tf)));
    Ok(())
}

/// Numerator and denominator in powers of `z^-1`.
pub(crate) fn zinv<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> (Poly<C>, Poly<C>) {
    let n = num.degree().unwrap_or(0).max(den.degree().unwrap_or(0));
    (num.reverse_to(n).with_var(Var::ZInv), den.reverse_to(n).with_var(Var::ZInv))
}

/// Whether `s` has no `+` or `-` between terms outside parentheses (a
/// product or quotient, possibly with a leading sign).
fn is_product(s: &str) -> bool {
    let mut depth = 0i32;
    let b = s.as_bytes();
    for (i, &c) in b.iter().enumerate() {
        match c {
            b'(' => depth += 1,
            b')' => depth -= 1,
            b'+' | b'-' if depth == 0 && i > 0 && b[i - 1] == b' ' => return false,
            _ => {}
        }
    }
    true
}

/// A polynomial with symbolic coefficients in the textbook's plain form:
/// `z^2 - (exp(-0.1) + 1)z + exp(-0.1)`, `K z - 0.5`; a negative single
/// term is subtracted, a sum is parenthesised where it multiplies a power.
pub(crate) fn sym_poly_text(p: &Poly<RatFn>) -> String {
    sym_poly(p, false)
}

/// [`sym_poly_text`] in LaTeX: `z^{2} - \left(e^{-0.1} + 1\right) z + e^{-0.1}`.
pub(crate) fn sym_poly_latex(p: &Poly<RatFn>) -> String {
    sym_poly(p, true)
}

fn sym_poly(p: &Poly<RatFn>, latex: bool) -> String {
    if let Some(q) = constant_poly(p) {
        return if latex { q.to_latex() } else { q.to_string() };
    }
    // A polynomial in z^-1 prints upwards from the constant, as the seeds
    // write it (1 - 2z^-1 + z^-2); others from the highest power down.
    let zinv = p.var() == Var::ZInv;
    let var = if zinv { "z" } else { p.var().name() };
    let show = |c: &RatFn| if latex { c.to_latex() } else { c.to_string() };
    let paren = |s: &str| if latex { format!("\\left({s}\\right)") } else { format!("({s})") };
    let mut out = String::new();
    let n = p.coeffs().len();
    let order: Vec<usize> = if zinv { (0..n).collect() } else { (0..n).rev().collect() };
    for k in order {
        let c = p.coeff(k);
        if c.is_zero() {
            continue;
        }
        let first = out.is_empty();
        // Sums are told apart on the plain text, whichever form is printed.
        let (s, ns) = (c.to_string(), (-c.clone()).to_string());
        // The first term keeps a sum as it prints; elsewhere a leading minus
        // becomes the joining sign.
        let neg = s.starts_with('-') && !ns.starts_with('-') && (!first || is_product(&s));
        let (plain, body) = if neg { (ns, show(&-c.clone())) } else { (s, show(&c)) };
        let e = if zinv { format!("-{k}") } else { k.to_string() };
        let pw = match (k, latex) {
            (0, _) => String::new(),
            (1, _) if !zinv => var.to_string(),
            (_, false) => format!("{var}^{e}"),
            (_, true) => format!("{var}^{{{e}}}"),
        };
        let constant = RatFn::as_constant(&if neg { -c.clone() } else { c.clone() }).is_some();
        let term = if k == 0 {
            if neg && !is_product(&plain) { paren(&body) } else { body }
        } else if plain == "1" {
            pw
        } else if constant && !latex {
            format!("{body}{pw}")
        } else if is_product(&plain) && !plain.contains('/') || latex && is_product(&plain) {
            format!("{body} {pw}")
        } else {
            format!("{}{}{pw}", paren(&body), if latex { " " } else { "" })
        };
        match (first, neg) {
            (true, true) => out.push_str(&format!("-{term}")),
            (true, false) => out.push_str(&term),
            (false, true) => out.push_str(&format!(" - {term}")),
            (false, false) => out.push_str(&format!(" + {term}")),
        }
    }
    if out.is_empty() { "0".to_string() } else { out }
}

/// `num/den` in one line with [`sym_poly_text`], parenthesised where needed.
pub(crate) fn sym_ratio_text(num: &Poly<RatFn>, den: &Poly<RatFn>) -> String {
    let one = den.degree() == Some(0) && den.leading_coeff().is_one();
    let n = sym_poly_text(num);
    if one {
        return n;
    }
    let wrap = |p: &Poly<RatFn>, s: String| {
        let terms = p.coeffs().iter().filter(|c| !c.is_zero()).count();
        if terms > 1 || !is_product(&s) || s.contains('/') { format!("({s})") } else { s }
    };
    format!("{}/{}", wrap(num, n), wrap(den, sym_poly_text(den)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane::sym::parse_poly_sym;

    #[test]
    fn symbolic_polynomials_print_like_the_textbook() {
        let p = parse_poly_sym("K z^2 - (a + 1)z - a", &["K", "a"]).unwrap();
        assert_eq!(sym_poly_text(&p), "K z^2 - (a + 1)z - a");
        let p = parse_poly_sym("z - 2K/3", &["K"]).unwrap();
        assert_eq!(sym_poly_text(&p), "z - 2K/3");
        let p = parse_poly_sym("(1 - a)z + a - 1", &["a"]).unwrap();
        assert_eq!(sym_poly_text(&p), "(-a + 1)z + a - 1");
        // In z^-1, upwards from the constant: Θ/I_a of seed 000, A-1.
        let p = parse_poly_sym("1 - 2a z^-1 + z^-2", &["a"]).unwrap();
        assert_eq!(p.var(), Var::ZInv);
        assert_eq!(sym_poly_text(&p), "1 - 2a z^-1 + z^-2");
        assert_eq!(sym_poly_latex(&p), "1 - 2 a z^{-1} + z^{-2}");
    }
}
