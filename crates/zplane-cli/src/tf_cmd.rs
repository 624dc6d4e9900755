//! `zplane tf <expr>`: parse, cancel common factors exactly, show a form.

use clap::{Arg, ArgMatches, Command};
use serde_json::{Value, json};
use zplane::poly::parse::Ratio;
use zplane::poly::roots::{Root, display_roots};
use zplane::poly::{Coeff, Poly, Q, Var, coeff::q_to_f64};

use zplane::tf::{S, SamplePeriod, Tf, TfError, W, Z};

use crate::error::CliError;
use crate::roots_cmd::{RootRow, root_rows};
use crate::sym_tf::{SymTf, show_sym};
use crate::{Output, input, json, layout, num};

/// The `tf` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("tf")
        .about("Parse a transfer function, cancel common factors exactly, and print it")
        .arg(
            Arg::new("expr")
                .value_name("EXPR")
                .help("rational expression in one variable s, z or w, e.g. \"0.368/(z - 0.368)\"")
                .required(true)
                .allow_hyphen_values(true),
        )
        .arg(
            Arg::new("T")
                .long("T")
                .value_name("T")
                .allow_hyphen_values(true)
                .help("sample period in seconds (exact decimal or fraction)"),
        )
        .arg(input::param_arg())
        .arg(
            Arg::new("form")
                .long("form")
                .value_name("FORM")
                .value_parser(["poly", "zinv", "zpk", "bode"])
                .default_value("poly")
                .help(
                    "poly: ratio of polynomials; zinv: polynomials in z^-1; \
                     zpk: zero-pole-gain; bode: normalised Bode form (s or w)",
                ),
        )
}

/// A transfer function with exact coefficients, reduced: `num` and `den`
/// coprime, `den` monic.
#[derive(Debug, Clone)]
pub(crate) struct ExactTf {
    /// The domain variable (`s`, `z` or `w`).
    pub(crate) domain: Var,
    /// The sample period, where given.
    pub(crate) t: Option<Q>,
    /// Numerator.
    pub(crate) num: Poly<Q>,
    /// Monic denominator.
    pub(crate) den: Poly<Q>,
}

impl ExactTf {
    /// Cancels the exact gcd of a ratio and makes the denominator monic.
    pub(crate) fn reduce(r: Ratio<Q>, domain: Var, t: Option<Q>) -> Self {
        let g = r.num.gcd(&r.den);
        let (num, den) = if g.degree().unwrap_or(0) > 0 {
            (r.num.div_exact(&g).unwrap_or(r.num), r.den.div_exact(&g).unwrap_or(r.den))
        } else {
            (r.num, r.den)
        };
        let (num, den) = if num.is_zero() {
            (num, Poly::one())
        } else {
            let lc = den.leading_coeff();
            (num.scale(&lc.recip()), den.monic())
        };
        ExactTf { domain, t, num: num.with_var(domain), den: den.with_var(domain) }
    }

    /// The left-hand side the textbook writes: `G(z)`, `G(s)`, `G(w)`.
    pub(crate) fn lhs(&self) -> String {
        format!("G({})", self.domain.name())
    }

    /// The numerator and denominator in powers of `z^-1`: both divided by
    /// `z^n`, `n` the larger of the two degrees.
    pub(crate) fn zinv(&self) -> (Poly<Q>, Poly<Q>) {
        let n = self.num.degree().unwrap_or(0).max(self.den.degree().unwrap_or(0));
        let flip = |p: &Poly<Q>| p.reverse_to(n).with_var(Var::ZInv);
        (flip(&self.num), flip(&self.den))
    }

    /// `w_scale` of the contract: `2/T` for a w-domain function with a sample
    /// period (Tustin), `1` without one (the unit map); none elsewhere.
    pub(crate) fn w_scale(&self) -> Option<Q> {
        match (self.domain, &self.t) {
            (Var::W, Some(t)) => Some(Q::from_i64(2) / t),
            (Var::W, None) => Some(Q::one()),
            _ => None,
        }
    }

    /// Plain one-line text: `num/den`, with parentheses where needed.
    pub(crate) fn text(&self) -> String {
        ratio_text(&self.num, &self.den)
    }

    /// LaTeX: `\frac{num}{den}`, or the numerator alone over `1`.
    pub(crate) fn latex(&self) -> String {
        if is_unit(&self.den) {
            self.num.to_latex()
        } else {
            format!("\\frac{{{}}}{{{}}}", self.num.to_latex(), self.den.to_latex())
        }
    }

    /// The gain: the numerator's leading coefficient over the (monic)
    /// denominator's.
    pub(crate) fn gain(&self) -> Q {
        self.num.leading_coeff()
    }

    /// The zeros, each repeated by its multiplicity, sorted by decreasing
    /// real part.
    pub(crate) fn zeros(&self) -> Vec<RootRow> {
        roots_of(&self.num)
    }

    /// The poles, each repeated by its multiplicity.
    pub(crate) fn poles(&self) -> Vec<RootRow> {
        roots_of(&self.den)
    }

    /// The transfer-function JSON object of the contract.
    pub(crate) fn to_json(&self) -> Value {
        let list = |rows: Vec<RootRow>| -> Vec<Value> {
            rows.iter()
                .flat_map(|r| std::iter::repeat_n(json::complex(r.value), r.multiplicity))
                .collect()
        };
        json!({
            "zeros": list(self.zeros()),
            "poles": list(self.poles()),
            "domain": self.domain.name(),
            "T": self.t.as_ref().map_or(Value::Null, json::number),
            "w_scale": self.w_scale().as_ref().map_or(Value::Null, json::number),
            "num": json::poly_q(&self.num),
            "den": json::poly_q(&self.den),
            "gain": q_to_f64(&self.gain()),
            "text": self.text(),
            "latex": self.latex(),
        })
    }
}

/// The period given to the typed z-domain value when `--T` is absent. Only
/// the zero-pole-gain form reads the typed value, and it prints no period;
/// the JSON `T` is `null` and the text prints no `T` row, so nothing shown
/// depends on this number.
const UNSHOWN_T: f64 = 1.0;

impl ExactTf {
    /// The sample period as the typed library value ([`UNSHOWN_T`] when unknown).
    fn period(&self) -> Result<SamplePeriod, CliError> {
        match &self.t {
            Some(t) => SamplePeriod::try_exact(t.clone()).map_err(|e| CliError::bad(e.to_string())),
            None => Ok(SamplePeriod::new(UNSHOWN_T)),
        }
    }

    /// The w-plane of this function: Tustin's with a sample period, else the unit map.
    fn w_domain(&self) -> Result<W, CliError> {
        Ok(match &self.t {
            Some(_) => W::tustin(&self.period()?),
            None => W::unit(),
        })
    }

    /// The zero-pole-gain form, four decimals (as the exam prints it).
    pub(crate) fn zpk_text(&self, latex: bool) -> Result<String, CliError> {
        let (n, d) = (self.num.clone().with_var(Var::Z), self.den.clone().with_var(Var::Z));
        let text = match self.domain {
            Var::S => {
                let g = Tf::<S, Q>::try_new(n.with_var(Var::S), d.with_var(Var::S), S)
                    .map_err(tf_err)?;
                let f = g.zpk().map_err(tf_err)?;
                if latex { format!("{:.4}", f.latex()) } else { format!("{f:.4}") }
            }
            Var::W => {
                let w = self.w_domain()?;
                let g = Tf::<W, Q>::try_new(n.with_var(Var::W), d.with_var(Var::W), w)
                    .map_err(tf_err)?;
                let f = g.zpk().map_err(tf_err)?;
                if latex { format!("{:.4}", f.latex()) } else { format!("{f:.4}") }
            }
            _ => {
                let z = Z::with_period(self.period()?);
                let g = Tf::<Z, Q>::try_new(n, d, z).map_err(tf_err)?;
                let f = g.zpk().map_err(tf_err)?;
                if latex { format!("{:.4}", f.latex()) } else { format!("{f:.4}") }
            }
        };
        Ok(text)
    }

    /// The normalised Bode form (s or w only), five significant digits.
    pub(crate) fn bode_text(&self, latex: bool) -> Result<String, CliError> {
        let (n, d) = (self.num.clone(), self.den.clone());
        match self.domain {
            Var::S => {
                let g = Tf::<S, Q>::try_new(n, d, S).map_err(tf_err)?;
                let f = g.bode_form().map_err(tf_err)?;
                Ok(if latex { format!("{:.5}", f.latex()) } else { format!("{f:.5}") })
            }
            Var::W => {
                let g = Tf::<W, Q>::try_new(n, d, self.w_domain()?).map_err(tf_err)?;
                let f = g.bode_form().map_err(tf_err)?;
                Ok(if latex { format!("{:.5}", f.latex()) } else { format!("{f:.5}") })
            }
            _ => Err(CliError::bad(
                "the Bode form is for functions of s or w; map a z-domain function with `zplane w` first",
            )),
        }
    }
}

/// A transfer-function error: bad input where the user's value is at fault.
pub(crate) fn tf_err(e: TfError) -> CliError {
    match e {
        TfError::Parse(p) => CliError::bad(p.to_string()),
        other => CliError::Failed { message: other.to_string() },
    }
}

/// The degree above which `tf` does not factor a numerator or denominator
/// over Q to show its roots: the factorization's modular and Hensel work
/// grows steeply (0.5 s at degree 300, 8 s at degree 600 for random
/// rational coefficients), and the zeros and poles are only shown.
pub(crate) const FACTOR_ROOTS_DEGREE: usize = 300;

/// The roots of a numerator or denominator (none for a constant or zero):
/// from the exact factorization ([`Poly::exact_roots`]: rational roots
/// exactly, multiplicities exact) up to [`FACTOR_ROOTS_DEGREE`]; above it
/// from the exact square-free decomposition (multiplicities exact), each
/// part solved numerically (its roots simple), without exact values; the
/// exact route after all if a part leaves the `f64` range or its solve
/// fails.
fn roots_of(p: &Poly<Q>) -> Vec<RootRow> {
    let n = p.degree().unwrap_or(0);
    if n == 0 {
        return Vec::new();
    }
    if n <= FACTOR_ROOTS_DEGREE {
        return root_rows(&p.exact_roots());
    }
    let mut rows = Vec::new();
    for (f, m) in p.square_free() {
        let opts =
            zplane::poly::RootOptions { cluster: zplane::poly::Tol::exact(), ..Default::default() };
        for r in f.map(q_to_f64).roots_with(&opts).unwrap_or_default() {
            for _ in 0..r.multiplicity {
                rows.push(RootRow { value: r.value, multiplicity: m, exact: None });
            }
        }
    }
    if rows.len() != n || rows.iter().any(|r| !(r.value.re.is_finite() && r.value.im.is_finite())) {
        // A part out of the f64 range or a failed solve: the exact route.
        return root_rows(&p.exact_roots());
    }
    rows.sort_by(|a, b| b.value.re.total_cmp(&a.value.re).then(b.value.im.total_cmp(&a.value.im)));
    rows
}

/// The roots as one line: `2, 0.2 ± 0.4j`, or `none`.
pub(crate) fn roots_line(rows: &[RootRow]) -> String {
    if rows.is_empty() {
        return "none".to_string();
    }
    let roots: Vec<Root> =
        rows.iter().map(|r| Root { value: r.value, multiplicity: r.multiplicity }).collect();
    display_roots(&roots).to_string()
}

/// Whether a polynomial is the constant 1.
pub(crate) fn is_unit(p: &Poly<Q>) -> bool {
    p.degree() == Some(0) && p.leading_coeff().is_one()
}

/// Whether a polynomial has more than one term (and so needs parentheses
/// as a factor).
fn is_compound<C: Coeff>(p: &Poly<C>) -> bool {
    p.coeffs().iter().filter(|c| !c.is_zero()).count() > 1
}

/// Whether every coefficient prints as a decimal (no `p/q` fraction).
fn all_decimal(p: &Poly<Q>) -> bool {
    p.coeffs().iter().all(|c| !num::exact(c).contains('/'))
}

/// The polynomial with each coefficient rounded to six significant digits.
fn rounded(p: &Poly<Q>) -> Poly<f64> {
    p.map(|c| {
        let x = q_to_f64(c);
        format!("{x:.5e}").parse().unwrap_or(x)
    })
}

/// `num/den` in one line: `0.368/(z - 0.368)`, `(z + 1)/(z^2 - 1.4z + 0.4)`.
pub(crate) fn ratio_text<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> String {
    if den.degree() == Some(0) && den.leading_coeff().is_one() {
        return num.to_string();
    }
    // A sum, or a fraction such as 1/3, is parenthesised so the text reads back the same.
    let wrap = |p: &Poly<C>| {
        let s = p.to_string();
        if is_compound(p) || s.contains('/') { format!("({s})") } else { s }
    };
    format!("{}/{}", wrap(num), wrap(den))
}

/// Runs `tf`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = m.get_one::<String>("expr").map_or("", String::as_str);
    let t = m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()?;
    let form = m.get_one::<String>("form").map_or("poly", String::as_str);
    let names = input::params(m)?;
    let check = |domain: Var| {
        if t.is_some() && domain == Var::S {
            return Err(CliError::bad(
                "--T was given for an s-domain function; a sample period belongs to z or w",
            ));
        }
        Ok(())
    };
    if !names.is_empty() {
        let (r, var) = input::sym_ratio("<expr>", text, &names)?;
        let domain = var.unwrap_or(Var::Z);
        check(domain)?;
        equation_note(text, domain, out);
        return show_sym(&SymTf::reduce(r, domain, t, &names), form, out);
    }
    let (r, var) = match input::ratio("<expr>", text) {
        Ok(x) => x,
        // Known constants (exp(-1)) are not rational: kept exact in the
        // symbolic form, with numeric roots from their certified values.
        Err(e) => {
            let Ok((r, var)) = input::sym_ratio("<expr>", text, &[]) else { return Err(e) };
            let domain = var.unwrap_or(Var::Z);
            check(domain)?;
            equation_note(text, domain, out);
            return show_sym(&SymTf::reduce(r, domain, t, &[]), form, out);
        }
    };
    let domain = var.unwrap_or(Var::Z);
    check(domain)?;
    let tf = ExactTf::reduce(r, domain, t);
    equation_note(text, domain, out);
    show(&tf, form, out)
}

/// Above the transfer function of an equation: where it came from, and
/// (for a differential equation) the zero initial conditions it assumes.
fn equation_note(text: &str, domain: Var, out: &mut Output) {
    if text.contains('=') && !out.json && !out.latex {
        let how = if domain == Var::S { "zero initial conditions" } else { "from rest" };
        out.line(&format!("from {} ({how})", text.trim()));
        out.line("");
    }
}

/// Prints a transfer function in the asked form (`poly`, `zinv`, `zpk`, `bode`).
pub(crate) fn show(tf: &ExactTf, form: &str, out: &mut Output) -> Result<(), CliError> {
    if form == "zinv" && tf.domain != Var::Z {
        return Err(CliError::bad(format!(
            "--form zinv needs a z-domain function, found one in {}",
            tf.domain.name()
        )));
    }
    if out.json {
        let mut v = tf.to_json();
        match form {
            "zinv" => {
                let (n, d) = tf.zinv();
                v["zinv"] = json!({ "num": json::poly_q(&n), "den": json::poly_q(&d),
                                    "text": ratio_text(&n, &d) });
            }
            "zpk" => v["zpk"] = json!({ "text": tf.zpk_text(false)?, "latex": tf.zpk_text(true)? }),
            "bode" => {
                v["bode"] = json!({ "text": tf.bode_text(false)?, "latex": tf.bode_text(true)? });
            }
            _ => {}
        }
        out.json(&v);
        return Ok(());
    }
    if out.latex {
        match form {
            "zpk" => out.line(&tf.zpk_text(true)?),
            "bode" => out.line(&tf.bode_text(true)?),
            "zinv" => {
                let (n, d) = tf.zinv();
                let t = ExactTf { domain: Var::Z, t: None, num: n, den: d };
                out.line(&t.latex());
            }
            _ => out.line(&tf.latex()),
        }
        return Ok(());
    }
    match form {
        "zpk" => out.line(&format!("{} = {}", tf.lhs(), tf.zpk_text(false)?)),
        "bode" => out.line(&format!("{} = {}", tf.lhs(), tf.bode_text(false)?)),
        _ => {
            let (n, d) = match form {
                "zinv" => tf.zinv(),
                _ => (tf.num.clone(), tf.den.clone()),
            };
            let den = (!is_unit(&d)).then(|| d.to_string());
            out.text(&layout::fraction(&tf.lhs(), &n.to_string(), den.as_deref()));
            // Fractions such as 1903/19048 read better as decimals too.
            if !all_decimal(&n) || !all_decimal(&d) {
                out.line(&format!("     ≈ {}", ratio_text(&rounded(&n), &rounded(&d))));
            }
        }
    }
    out.line("");
    let mut rows = vec![
        vec!["zeros".to_string(), roots_line(&tf.zeros())],
        vec!["poles".to_string(), roots_line(&tf.poles())],
        vec!["gain".to_string(), num::exact(&tf.gain())],
    ];
    if let Some(t) = &tf.t {
        rows.push(vec!["T".to_string(), format!("{} s", num::exact(t))]);
    }
    out.text(&layout::table(&rows));
    Ok(())
}
