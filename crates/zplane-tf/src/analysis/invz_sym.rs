//! The inverse Z-transform in closed form over symbolic coefficients
//! ([`RatFn`]): Example 4.3.5's `y(k) = 1 - (1 - T)^k` with the sample
//! period, a gain, or both left as symbols.
//!
//! Method: the poles of `Y(z)/z` must be rational functions of the
//! parameters. The square-free factors of `z · den(z)` (Yun's algorithm over
//! the field of rational functions) are peeled of the roots `0`, `1` and
//! `-1` while they divide them exactly; what is left must be linear, and its
//! root is the pole (`z - (1 - KT)` gives `1 - KT`). A factor of higher
//! degree without such roots is reported as an error (its roots are not
//! rational in the parameters, or not found by this method). For each pole
//! `p` of multiplicity `m` the partial-fraction coefficients `A_{p,j}` are
//! the Taylor coefficients at `p` of `(z - p)^m Y(z)/z`, and the pairs of
//! [`inverse_z`](super::invz::inverse_z) apply: `z/(z - p)^j ↔ C(k, j-1)
//! p^{k-j+1}`, and `δ(k - (j-1))` for `p = 0`. Everything is exact.

use std::collections::HashMap;
use std::fmt;

use zplane_poly::{Coeff, Poly, Q};
use zplane_sym::{RatFn, Symbol};

use super::num::join_signed;
use crate::domain::Z;
use crate::error::TfError;
use crate::tf::Tf;

/// One term of a symbolic closed-form sequence, valid for `k ≥ 0`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SymInvzTerm {
    /// `coeff · δ(k - delay)` (a pole at `z = 0`).
    Impulse {
        /// The sample of the impulse.
        delay: usize,
        /// Its height.
        coeff: RatFn,
    },
    /// `(Σ_i coeffs[i] k^i) · pole^k`.
    Geometric {
        /// The pole, a rational function of the parameters.
        pole: RatFn,
        /// Coefficients of the polynomial in `k`, ascending.
        coeffs: Vec<RatFn>,
    },
}

/// A sequence `y(k)`, `k ≥ 0`, in closed form with symbolic coefficients.
///
/// # Examples
/// Example 4.3.5 (golden `002.4.3.5`): the closed loop `T/(z - (1 - T))`
/// (`K = 1`) answers a unit step with `1 - (1 - T)^k`.
/// ```
/// use zplane_tf::{analysis::invz::step_transform, analysis::invz_sym::inverse_z_sym, Tf, Z};
/// use zplane_sym::parse_ratio_sym;
/// let r = parse_ratio_sym("T/(z - (1 - T))", &["T"]).unwrap();
/// let g = Tf::try_new(r.num, r.den, Z::new(0.1))?;
/// let y = inverse_z_sym(&step_transform(&g)?)?;
/// assert_eq!(y.to_string(), "y(k) = 1 - (1 - T)^k");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SymInverseZ {
    terms: Vec<SymInvzTerm>,
}

impl SymInverseZ {
    /// The terms: constant poles first (descending), then symbolic poles,
    /// then impulses.
    #[must_use]
    pub fn terms(&self) -> &[SymInvzTerm] {
        &self.terms
    }

    /// `y(k)` exactly, for rational values of the parameters.
    ///
    /// # Errors
    /// [`TfError::Invalid`] when a parameter has no value or a coefficient
    /// has a pole at the given values.
    pub fn eval_q(&self, k: usize, values: &HashMap<Symbol, Q>) -> Result<Q, TfError> {
        let ev = |r: &RatFn| {
            r.eval_q(values).map_err(|e| TfError::Invalid {
                message: format!("cannot evaluate {r} at the given parameter values: {e}"),
            })
        };
        let kq = Q::from_integer(k.into());
        let mut sum = Q::from_integer(0.into());
        for t in &self.terms {
            match t {
                SymInvzTerm::Impulse { delay, coeff } => {
                    if *delay == k {
                        sum += ev(coeff)?;
                    }
                }
                SymInvzTerm::Geometric { pole, coeffs } => {
                    let mut c = Q::from_integer(0.into());
                    for a in coeffs.iter().rev() {
                        c = c * &kq + ev(a)?;
                    }
                    let p = ev(pole)?;
                    let mut pk = Q::from_integer(1.into());
                    for _ in 0..k {
                        pk *= &p;
                    }
                    sum += c * pk;
                }
            }
        }
        Ok(sum)
    }

    /// The right-hand side alone: `1 - (1 - T)^k`.
    #[must_use]
    pub fn expr(&self) -> String {
        self.text(false)
    }

    /// LaTeX: `y(k) = 1 - (1 - T)^{k}`.
    #[must_use]
    pub fn latex(&self) -> String {
        format!("y(k) = {}", self.text(true))
    }

    /// The signal in time, `f(t)` with `t = kT` for a numeric sample period
    /// `period`: `k` becomes `t/T`, so each `k^i` is `t^i/T^i` (folded into
    /// its coefficient), `p^k` is `p^(t/T)` (printed `p^(10t)` for
    /// `T = 1/10`), and `δ(k - d)` is the sample at `t = dT`, `δ(t - dT)`.
    /// Exact: nothing is evaluated. It agrees with [`eval_q`](Self::eval_q)
    /// at `t = kT`; between the samples it is the natural continuation of
    /// the closed form, not necessarily the signal that was sampled.
    ///
    /// # Errors
    /// [`TfError::Invalid`] when `period` is not positive.
    ///
    /// # Examples
    /// `Z{t} = Tz/(z - 1)^2` with `T = 0.1`: `y(k) = 0.1k`, so `f(t) = t`.
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::{analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// let r = parse_ratio_sym("0.1z/(z - 1)^2", &[]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// assert_eq!(y.expr(), "0.1k");
    /// assert_eq!(y.time_expr(&Q::new(1.into(), 10.into()))?, "t");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn time_expr(&self, period: &Q) -> Result<String, TfError> {
        if *period <= Q::from_integer(0.into()) {
            return Err(TfError::Invalid {
                message: format!("the sample period {period} is not positive"),
            });
        }
        let mut parts = Vec::new();
        for t in &self.terms {
            parts.extend(term_parts(t, false, Some(period)));
        }
        Ok(if parts.is_empty() { "0".into() } else { join_signed(&parts) })
    }

    fn text(&self, latex: bool) -> String {
        let mut parts = Vec::new();
        for t in &self.terms {
            parts.extend(term_parts(t, latex, None));
        }
        if parts.is_empty() {
            return "0".into();
        }
        join_signed(&parts)
    }
}

impl fmt::Display for SymInverseZ {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "y(k) = {}", self.text(false))
    }
}

fn show_plain(r: &RatFn, latex: bool) -> String {
    if latex { r.to_latex() } else { r.to_string() }
}

/// A polynomial with a constant term prints it first, as the textbook
/// does: `1 - T`, not `-T + 1`.
fn show(r: &RatFn, latex: bool) -> String {
    if r.is_polynomial() && r.as_constant().is_none() {
        let zeros: HashMap<Symbol, Q> =
            r.symbols().into_iter().map(|x| (x, Q::from_integer(0.into()))).collect();
        if let Ok(c0) = r.eval_q(&zeros) {
            if c0 != Q::from_integer(0.into()) {
                let rest = r.clone() - RatFn::constant(c0.clone());
                let c = show_plain(&RatFn::constant(c0), latex);
                let t = show_plain(&rest, latex);
                return match t.strip_prefix('-') {
                    Some(neg) if !is_sum(neg) => format!("{c} - {neg}"),
                    _ if t.starts_with('-') => format!("{c} - ({})", show_plain(&-rest, latex)),
                    _ => format!("{c} + {t}"),
                };
            }
        }
    }
    show_plain(r, latex)
}

/// Whether a printed expression has a top-level sum (needs parentheses).
fn is_sum(s: &str) -> bool {
    s.trim_start_matches('-').contains(" + ") || s.trim_start_matches('-').contains(" - ")
}

/// `(negative, magnitude text)` of a coefficient.
fn signed(r: &RatFn, latex: bool) -> (bool, String) {
    let s = show(r, latex);
    if s.starts_with('-') {
        let n = show(&-r.clone(), latex);
        if !is_sum(&n) && !n.contains(" / ") {
            return (true, n);
        }
    }
    // A fraction is parenthesised too: `(T exp(T a) / exp(-T a))k`.
    (false, if is_sum(&s) || s.contains(" / ") { format!("({s})") } else { s })
}

/// The printed terms; with `time = Some(T)` in `t = kT` instead of `k`.
fn term_parts(t: &SymInvzTerm, latex: bool, time: Option<&Q>) -> Vec<(bool, String)> {
    let var = if time.is_some() { "t" } else { "k" };
    match t {
        SymInvzTerm::Impulse { delay, coeff } => {
            let d = if latex { "\\delta" } else { "δ" };
            let arg = match (delay, time) {
                (0, _) => var.to_string(),
                (d, None) => format!("k - {d}"),
                (d, Some(p)) => {
                    format!("t - {}", RatFn::constant(p * Q::from_integer((*d).into())))
                }
            };
            let (neg, c) = signed(coeff, latex);
            let c = if c == "1" { String::new() } else { c };
            vec![(neg, format!("{c}{d}({arg})"))]
        }
        SymInvzTerm::Geometric { pole, coeffs } => {
            let monomials: Vec<(bool, String)> = coeffs
                .iter()
                .enumerate()
                .rev()
                .filter(|(_, a)| !a.is_zero())
                .map(|(i, a)| {
                    // k^i = t^i / T^i.
                    let a = match time {
                        Some(p) => a.clone() * RatFn::constant(p.recip().pow(i as i32)),
                        None => a.clone(),
                    };
                    let (neg, c) = signed(&a, latex);
                    let kp = match (i, latex) {
                        (0, _) => String::new(),
                        (1, _) => var.into(),
                        (_, true) => format!("{var}^{{{i}}}"),
                        (_, false) => format!("{var}^{i}"),
                    };
                    let c = if i > 0 && c == "1" { String::new() } else { c };
                    // `T / exp(-T a)^2 k` would read as a power 2k.
                    let c = if i > 0 && !latex && (c.contains('/') || c.contains('^')) {
                        if wrapped(&c) { format!("{c} ") } else { format!("({c}) ") }
                    } else {
                        c
                    };
                    (neg, format!("{c}{kp}"))
                })
                .collect();
            if monomials.is_empty() {
                return Vec::new();
            }
            if pole.is_one() {
                return monomials;
            }
            let p = show(pole, latex);
            // `exp(-0.1)^3^k` would be ambiguous: a power is parenthesised.
            let atomic = !is_sum(&p)
                && !p.starts_with('-')
                && !p.contains('/')
                && !p.contains('^')
                && (!latex || !p.contains("\\frac"));
            let base = if atomic { p } else { format!("({p})") };
            let exponent = match time {
                None => "k".to_string(),
                Some(p) => {
                    let r = p.recip();
                    if r.is_one() {
                        "t".to_string()
                    } else if r.is_integer() {
                        format!("({r}t)")
                    } else {
                        format!("(t/{})", RatFn::constant(p.clone()))
                    }
                }
            };
            let pk =
                if latex { format!("{base}^{{{exponent}}}") } else { format!("{base}^{exponent}") };
            if monomials.len() == 1 {
                let (neg, m) = &monomials[0];
                if m == "1" {
                    return vec![(*neg, pk)];
                }
                // `6 0.5^k` would read as one number: `6(0.5)^k`, as the
                // numeric closed form prints it.
                if pk.starts_with(|c: char| c.is_ascii_digit()) {
                    return vec![(*neg, format!("{m}({base}){}", &pk[base.len()..]))];
                }
                return vec![(*neg, format!("{m} {pk}"))];
            }
            vec![(false, format!("({}) {pk}", join_signed(&monomials)))]
        }
    }
}

/// `C(k, n)` as a polynomial in `k`, ascending.
fn binomial_poly(n: usize) -> Vec<Q> {
    let mut p = Poly::<Q>::one();
    let mut fact = Q::from_integer(1.into());
    for i in 0..n {
        p = &p * &Poly::from_ascending(vec![-Q::from_integer(i.into()), Q::from_integer(1.into())]);
        fact *= Q::from_integer((i + 1).into());
    }
    (0..=n).map(|k| p.coeff(k) / &fact).collect()
}

fn linear(p: &RatFn) -> Poly<RatFn> {
    Poly::from_ascending(vec![-p.clone(), RatFn::one()])
}

/// The roots of `zden` with multiplicities, each a rational function; the
/// candidates `0`, `1`, `-1` and `known` are tried on factors of degree 2
/// and more.
fn symbolic_poles(zden: &Poly<RatFn>, known: &[RatFn]) -> Result<Vec<(RatFn, usize)>, TfError> {
    let mut poles = Vec::new();
    for (factor, m) in zden.square_free() {
        let mut f = factor.monic();
        loop {
            match f.degree().unwrap_or(0) {
                0 => break,
                1 => {
                    poles.push((-f.coeff(0) / f.coeff(1), m));
                    break;
                }
                d => {
                    // The atoms of the coefficients are candidates too:
                    // (z - e^{aT})(z - e^{bT}) has the roots e^{aT}, e^{bT}.
                    let atoms: Vec<RatFn> = f
                        .coeffs()
                        .iter()
                        .flat_map(RatFn::symbols)
                        .filter(|s| s.is_atom())
                        .map(RatFn::var)
                        .collect();
                    let cand = [RatFn::zero(), RatFn::one(), -RatFn::one()]
                        .into_iter()
                        .chain(known.iter().cloned())
                        .chain(atoms)
                        .find(|c| f.eval(c).is_zero());
                    let Some(c) = cand else {
                        return Err(TfError::Invalid {
                            message: format!(
                                "the poles of the factor {f} (degree {d}) are not found as \
                                 rational functions of the parameters"
                            ),
                        });
                    };
                    f = f.div_exact(&linear(&c)).map_err(TfError::from)?;
                    poles.push((c, m));
                }
            }
        }
    }
    Ok(poles)
}

/// The first `m` Taylor coefficients at `x = 0` of `a(x)/b(x)`, `b(0) ≠ 0`.
fn series_div(a: &Poly<RatFn>, b: &Poly<RatFn>, m: usize) -> Vec<RatFn> {
    let b0inv = RatFn::one() / b.coeff(0);
    let mut s: Vec<RatFn> = Vec::with_capacity(m);
    for l in 0..m {
        let mut v = a.coeff(l);
        for i in 1..=l {
            v -= b.coeff(i) * s[l - i].clone();
        }
        s.push(v * b0inv.clone());
    }
    s
}

/// The inverse Z-transform of a `Y(z)` with symbolic coefficients, in closed
/// form, when its poles are rational functions of the parameters.
///
/// # Errors
/// [`TfError::NonCausal`] when `deg num > deg den`; [`TfError::Invalid`] when
/// a pole is not found as a rational function of the parameters (a factor of
/// degree 2 or more without the roots 0, 1, -1).
///
/// # Examples
/// Example 4.3.5 with both `K` and `T` symbolic (golden `002.4.3.5`: the
/// seed's `1 - (1 - KT)^k`).
/// ```
/// use zplane_tf::{analysis::invz::step_transform, analysis::invz_sym::inverse_z_sym, Tf, Z};
/// use zplane_sym::parse_ratio_sym;
/// let r = parse_ratio_sym("K T/(z - (1 - K T))", &["K", "T"]).unwrap();
/// let g = Tf::try_new(r.num, r.den, Z::new(0.1))?;
/// let y = inverse_z_sym(&step_transform(&g)?)?;
/// assert_eq!(y.expr(), "1 - (1 - K T)^k");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn inverse_z_sym(y: &Tf<Z, RatFn>) -> Result<SymInverseZ, TfError> {
    inverse_z_sym_with(y, &[])
}

/// [`inverse_z_sym`] with poles known in advance (such as the `e^{-aT}` of a
/// Z-transform's table factors), tried as roots of the factors of degree 2
/// and more that the square-free decomposition leaves (`(z - e^{-aT})(z -
/// e^{-bT})` is one such factor).
///
/// # Errors
/// As [`inverse_z_sym`].
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratio_sym, RatFn};
/// use zplane_tf::{analysis::invz_sym::inverse_z_sym_with, Tf, Z};
/// let r = parse_ratio_sym("z/((z - exp(-a T))(z - exp(-b T)))", &["a", "b", "T"]).unwrap();
/// let y = Tf::try_new(r.num, r.den, Z::new(0.1))?;
/// let ea = RatFn::exp(-(RatFn::symbol("a") * RatFn::symbol("T")));
/// assert!(inverse_z_sym_with(&y, &[ea]).is_ok());
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn inverse_z_sym_with(y: &Tf<Z, RatFn>, known: &[RatFn]) -> Result<SymInverseZ, TfError> {
    let (num, den) = (y.num(), y.den());
    if y.relative_degree() < 0 {
        return Err(TfError::NonCausal {
            num_degree: num.degree().unwrap_or(0),
            den_degree: den.degree().unwrap_or(0),
        });
    }
    let mut terms = Vec::new();
    if num.is_zero() {
        return Ok(SymInverseZ { terms });
    }
    let zden = den.shift_up(1);
    for (p, m) in symbolic_poles(&zden, known)? {
        let cof = zden.div_exact(&linear(&p).pow(m as u32)).map_err(TfError::from)?;
        let shift = Poly::from_ascending(vec![p.clone(), RatFn::one()]);
        let s = series_div(&num.compose(&shift), &cof.compose(&shift), m);
        // A_j = s[m - j], j = 1..=m.
        let a: Vec<RatFn> = (1..=m).map(|j| s[m - j].clone()).collect();
        if p.is_zero() {
            for (j, aj) in a.iter().enumerate() {
                if !aj.is_zero() {
                    terms.push(SymInvzTerm::Impulse { delay: j, coeff: aj.clone() });
                }
            }
            continue;
        }
        let inv = RatFn::one() / p.clone();
        let mut c = vec![RatFn::zero(); m];
        let mut pw = RatFn::one(); // p^{1-j}
        for (j1, aj) in a.iter().enumerate() {
            for (i, bi) in binomial_poly(j1).iter().enumerate() {
                c[i] = c[i].clone() + aj.clone() * pw.clone() * RatFn::constant(bi.clone());
            }
            pw *= inv.clone();
        }
        while c.len() > 1 && c.last().is_some_and(Coeff::is_zero) {
            c.pop();
        }
        if !c.iter().all(Coeff::is_zero) {
            terms.push(SymInvzTerm::Geometric { pole: p, coeffs: c });
        }
    }
    // Constant poles first, largest first; then symbolic ones; then impulses.
    let key = |t: &SymInvzTerm| match t {
        SymInvzTerm::Geometric { pole, .. } => match pole.as_constant() {
            Some(c) => (0u8, -zplane_poly::coeff::q_to_f64(&c)),
            None => (1, 0.0),
        },
        SymInvzTerm::Impulse { delay, .. } => (2, *delay as f64),
    };
    terms.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    });
    Ok(SymInverseZ { terms })
}

/// Whether `s` is one parenthesised group, `(…)`, its first parenthesis
/// closing at the end.
fn wrapped(s: &str) -> bool {
    if !s.starts_with('(') || !s.ends_with(')') {
        return false;
    }
    let mut depth = 0i32;
    for (i, ch) in s.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 && i + 1 < s.len() {
                    return false;
                }
            }
            _ => {}
        }
    }
    true
}
