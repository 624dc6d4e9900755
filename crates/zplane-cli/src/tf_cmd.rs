//! `zplane tf <expr>`: parse, cancel common factors exactly, show a form.

use clap::{Arg, ArgMatches, Command};
use serde_json::{json, Value};
use zplane::poly::parse::Ratio;
use zplane::poly::roots::{display_roots, Root};
use zplane::poly::{coeff::q_to_f64, Coeff, Poly, Var, Q};

use crate::error::CliError;
use crate::roots_cmd::{root_rows, RootRow};
use crate::{input, json, layout, num, Output};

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
        .arg(
            Arg::new("form")
                .long("form")
                .value_name("FORM")
                .value_parser(["poly", "zinv"])
                .default_value("poly")
                .help("poly: ratio of polynomials; zinv: polynomials in z^-1"),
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

/// The roots of a numerator or denominator (none for a constant or zero).
fn roots_of(p: &Poly<Q>) -> Vec<RootRow> {
    if p.degree().unwrap_or(0) == 0 {
        return Vec::new();
    }
    root_rows(&p.exact_roots())
}

/// The roots as one line: `2, 0.2 ± 0.4j`, or `none`.
fn roots_line(rows: &[RootRow]) -> String {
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
fn is_compound(p: &Poly<Q>) -> bool {
    p.coeffs().iter().filter(|c| !Coeff::is_zero(*c)).count() > 1
}

/// `num/den` in one line: `0.368/(z - 0.368)`, `(z + 1)/(z^2 - 1.4z + 0.4)`.
pub(crate) fn ratio_text(num: &Poly<Q>, den: &Poly<Q>) -> String {
    if is_unit(den) {
        return num.to_string();
    }
    let wrap = |p: &Poly<Q>| if is_compound(p) { format!("({p})") } else { p.to_string() };
    format!("{}/{}", wrap(num), wrap(den))
}

/// Runs `tf`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = m.get_one::<String>("expr").map_or("", String::as_str);
    let t = m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()?;
    let (r, var) = input::ratio("<expr>", text)?;
    let domain = var.unwrap_or(Var::Z);
    if t.is_some() && domain == Var::S {
        return Err(CliError::bad(
            "--T was given for an s-domain function; a sample period belongs to z or w",
        ));
    }
    let tf = ExactTf::reduce(r, domain, t);
    let form = m.get_one::<String>("form").map_or("poly", String::as_str);
    if form == "zinv" && tf.domain != Var::Z {
        return Err(CliError::bad(format!(
            "--form zinv needs a z-domain function, found one in {}",
            tf.domain.name()
        )));
    }
    if out.json {
        let mut v = tf.to_json();
        if form == "zinv" {
            let (n, d) = tf.zinv();
            v["zinv"] = json!({ "num": json::poly_q(&n), "den": json::poly_q(&d),
                                "text": ratio_text(&n, &d) });
        }
        out.json(&v);
        return Ok(());
    }
    if out.latex {
        out.line(&tf.latex());
        return Ok(());
    }
    let (n, d) = match form {
        "zinv" => tf.zinv(),
        _ => (tf.num.clone(), tf.den.clone()),
    };
    let den = (!is_unit(&d)).then(|| d.to_string());
    out.text(&layout::fraction(&tf.lhs(), &n.to_string(), den.as_deref()));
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
