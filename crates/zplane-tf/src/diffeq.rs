//! Difference equations: the recurrence a causal `Tf<Z>` stands for, printed
//! the way the motor project writes it
//! (`θ(k) = 2θ(k-1) - θ(k-2) + 1.867×10^-4 [i_a(k-1) + i_a(k-2)]`), run on an
//! input sequence, and parsed back.
//!
//! `Y/U = (b0 + b1 z^-1 + …)/(1 + a1 z^-1 + …)` is
//! `y(k) = -a1 y(k-1) - … + b0 u(k) + b1 u(k-1) + …`. The formatter's
//! precision is a number of significant digits, and scientific notation is
//! spelled `×10^-4` (LaTeX `\times 10^{-4}`), as the seed does.
//!
//! # References
//! Motor project, problem A-1, steps 9–10 and the results.

use std::collections::BTreeMap;
use std::fmt;

use zplane_poly::{Coeff, FieldCoeff, ParseError, Poly, Q};
use zplane_sym::RatFn;

use crate::domain::Z;
use crate::error::TfError;
use crate::numfmt::{self, Digits, NumStyle, SciStyle};
use crate::tf::Tf;

mod to_expr;

/// A linear constant-coefficient difference equation
/// `y(k) + a1 y(k-1) + … + an y(k-n) = b0 u(k) + … + bn u(k-n)`.
#[derive(Debug, Clone, PartialEq)]
pub struct DiffEq<C> {
    /// `[1, a1, …, an]`.
    a: Vec<C>,
    /// `[b0, b1, …, bn]`.
    b: Vec<C>,
    output: String,
    input: String,
    factor_input: bool,
    digits: Option<Digits>,
}

impl<C: FieldCoeff> DiffEq<C> {
    /// The output coefficients `[1, a1, …, an]` of `y(k) + a1 y(k-1) + …`.
    #[must_use]
    pub fn output_coeffs(&self) -> &[C] {
        &self.a
    }

    /// The input coefficients `[b0, b1, …, bn]` of `b0 u(k) + b1 u(k-1) + …`.
    #[must_use]
    pub fn input_coeffs(&self) -> &[C] {
        &self.b
    }

    /// The signal names `(output, input)`.
    #[must_use]
    pub fn names(&self) -> (&str, &str) {
        (&self.output, &self.input)
    }

    /// Renames the signals (`"θ"`, `"i_a"`; LaTeX names such as `"\\theta"` print verbatim).
    #[must_use]
    pub fn with_names(mut self, output: &str, input: &str) -> Self {
        self.output = output.to_string();
        self.input = input.to_string();
        self
    }

    /// Whether several input terms share their first coefficient as a factor
    /// (`1.867×10^-4 [i_a(k-1) + i_a(k-2)]`; the default).
    #[must_use]
    pub fn with_factored_input(mut self, factor: bool) -> Self {
        self.factor_input = factor;
        self
    }

    /// Fixes the digits (instead of the formatter's precision).
    #[must_use]
    pub fn with_digits(mut self, digits: Digits) -> Self {
        self.digits = Some(digits);
        self
    }

    /// Runs the recurrence on `u` from rest (zero initial conditions), giving
    /// `y(0), …, y(len-1)`.
    ///
    /// # Examples
    /// The speed model of seed A-1 with `K_T T/J_m` = 1: a discrete integrator.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, f64>::parse("z^-1/(1 - z^-1)", Z::new(0.0002)).unwrap();
    /// let y = g.difference_equation().unwrap().run(&[1.0, 1.0, 1.0, 0.0]);
    /// assert_eq!(y, vec![0.0, 1.0, 2.0, 3.0]);
    /// ```
    #[must_use]
    pub fn run(&self, u: &[C]) -> Vec<C> {
        let mut y: Vec<C> = Vec::with_capacity(u.len());
        for k in 0..u.len() {
            let mut acc = C::zero();
            for (j, bj) in self.b.iter().enumerate() {
                if j <= k && !bj.is_zero() {
                    acc = acc + bj.clone() * u[k - j].clone();
                }
            }
            for (j, aj) in self.a.iter().enumerate().skip(1) {
                if j <= k && !aj.is_zero() {
                    acc = acc - aj.clone() * y[k - j].clone();
                }
            }
            y.push(acc);
        }
        y
    }

    /// The pulse transfer function `Y(z)/U(z)`.
    ///
    /// # Errors
    /// Only a sample-period problem of `domain` (none: it is already valid).
    pub fn to_tf(&self, domain: Z) -> Result<Tf<Z, C>, TfError> {
        let n = self.a.len().max(self.b.len()) - 1;
        // Multiply through by z^n: coefficient j of z^-j becomes that of z^(n-j).
        let up = |c: &[C]| {
            let mut v = vec![C::zero(); n + 1];
            for (j, x) in c.iter().enumerate() {
                v[n - j] = x.clone();
            }
            Poly::from_ascending(v)
        };
        Tf::try_new(up(&self.b), up(&self.a), domain)
    }

    /// The LaTeX form of the equation.
    #[must_use]
    pub fn latex(&self) -> DiffEqLatex<'_, C> {
        DiffEqLatex(self)
    }

    fn write(&self, f: &mut fmt::Formatter<'_>, latex: bool) -> fmt::Result {
        let digits = self.digits.or(f.precision().map(Digits::Significant));
        let st = NumStyle::new(digits, SciStyle::Times, latex);
        let sig = |name: &str, j: usize| {
            if j == 0 { format!("{name}(k)") } else { format!("{name}(k-{j})") }
        };
        let mut rhs: Vec<(bool, String)> = Vec::new();
        let push = |c: &C, body: String, rhs: &mut Vec<(bool, String)>| {
            let neg = !c.needs_parens() && c.is_negative_display();
            let mag = if neg { -c.clone() } else { c.clone() };
            let text = if mag.is_one() {
                body
            } else {
                let k = numfmt::coeff(&mag, &st);
                let k = if mag.needs_parens() { format!("({k})") } else { k };
                let body_space = latex || body.starts_with('[') || body.starts_with("\\left[");
                if body_space { format!("{k} {body}") } else { numfmt::term(&k, &body, latex) }
            };
            rhs.push((neg, text));
        };
        for (j, aj) in self.a.iter().enumerate().skip(1) {
            if !aj.is_zero() {
                push(&-aj.clone(), sig(&self.output, j), &mut rhs);
            }
        }
        let inputs: Vec<(usize, &C)> =
            self.b.iter().enumerate().filter(|(_, c)| !c.is_zero()).collect();
        if self.factor_input && inputs.len() > 1 {
            let g = inputs[0].1.clone();
            let inv = g.inv();
            let mut inner = String::new();
            for (i, (j, c)) in inputs.iter().enumerate() {
                let r = (*c).clone() * inv.clone();
                let neg = !r.needs_parens() && r.is_negative_display();
                let mag = if neg { -r.clone() } else { r };
                let body = sig(&self.input, *j);
                let text = if mag.is_one() {
                    body
                } else {
                    numfmt::term(&numfmt::coeff(&mag, &st), &body, latex)
                };
                if i == 0 {
                    inner.push_str(&text);
                } else {
                    inner.push_str(if neg { " - " } else { " + " });
                    inner.push_str(&text);
                }
            }
            let group =
                if latex { format!("\\left[{inner}\\right]") } else { format!("[{inner}]") };
            push(&g, group, &mut rhs);
        } else {
            for (j, c) in inputs {
                push(c, sig(&self.input, j), &mut rhs);
            }
        }
        write!(f, "{} = ", sig(&self.output, 0))?;
        if rhs.is_empty() {
            return f.write_str("0");
        }
        for (i, (neg, text)) in rhs.iter().enumerate() {
            match (i, neg) {
                (0, true) => write!(f, "-{text}")?,
                (0, false) => f.write_str(text)?,
                (_, true) => write!(f, " - {text}")?,
                (_, false) => write!(f, " + {text}")?,
            }
        }
        Ok(())
    }
}

impl<C: FieldCoeff> fmt::Display for DiffEq<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f, false)
    }
}

/// The LaTeX form of a difference equation, from [`DiffEq::latex`].
pub struct DiffEqLatex<'a, C>(&'a DiffEq<C>);

impl<C: FieldCoeff> fmt::Display for DiffEqLatex<'_, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.write(f, true)
    }
}

impl<C: FieldCoeff> Tf<Z, C> {
    /// The difference equation of this pulse transfer function, with the
    /// signal names `y` and `u` (rename with [`DiffEq::with_names`]).
    ///
    /// # Errors
    /// [`TfError::NonCausal`] when there are more zeros than poles.
    ///
    /// # Examples
    /// Seed A-1 (golden `000.A1.theta_Ia_tf`, `K_T T^2/(2 J_m) = 7/37500`):
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("7/37500 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)", Z::new(0.0002)).unwrap();
    /// let d = g.difference_equation().unwrap().with_names("θ", "i_a");
    /// assert_eq!(format!("{d:.4}"), "θ(k) = 2θ(k-1) - θ(k-2) + 1.867×10^-4 [i_a(k-1) + i_a(k-2)]");
    /// assert_eq!(d.to_string(), "θ(k) = 2θ(k-1) - θ(k-2) + 7/37500 [i_a(k-1) + i_a(k-2)]");
    /// ```
    pub fn difference_equation(&self) -> Result<DiffEq<C>, TfError> {
        let n = self.delay().map(|_| self.den.degree().unwrap_or(0))?;
        let a = self.den.reverse_to(n).coeffs().to_vec();
        let mut b = self.num.reverse_to(n).coeffs().to_vec();
        if b.is_empty() {
            b.push(C::zero());
        }
        let mut a = a;
        a.resize(n + 1, C::zero());
        b.resize(n + 1, C::zero());
        Ok(DiffEq { a, b, output: "y".into(), input: "u".into(), factor_input: true, digits: None })
    }

    /// Runs the difference equation on `u` from rest (see [`DiffEq::run`]).
    ///
    /// # Errors
    /// [`TfError::NonCausal`] when there are more zeros than poles.
    pub fn simulate(&self, u: &[C]) -> Result<Vec<C>, TfError> {
        Ok(self.difference_equation()?.run(u))
    }
}

impl Tf<Z, Q> {
    /// Parses a difference equation into `Y(z)/U(z)`: the output is the first
    /// signal on the left-hand side, the input the other signal.
    ///
    /// # Errors
    /// As [`DiffEq::parse`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// let g = Tf::from_difference_equation("ω_m(k) = ω_m(k-1) + 1.867 i_a(k-1)", Z::new(0.0002)).unwrap();
    /// assert_eq!(g.to_string(), "1.867/(z - 1)");
    /// ```
    pub fn from_difference_equation(input: &str, domain: Z) -> Result<Self, TfError> {
        DiffEq::parse(input)?.to_tf(domain)
    }
}

// ------------------------------------------------------------------ parser
//
// One grammar for difference and differential equations: a linear
// combination of signals with coefficients (numbers, declared parameters,
// `*`, `/`, `^`, brackets, implicit products) on each side of `=`. A
// signal carries an index: the shift `k + j` of `y(k + j)` in a difference
// equation, the order of the derivative of `y''` or `d2y/dt2` in a
// differential one.

/// Which kind of equation is being read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mode {
    /// `y(k-1)`: the index is the shift.
    Discrete,
    /// `y''`, `dy/dt`, `d2y/dt2`, `y^(3)`, optionally `(t)`: the index is the
    /// order of the derivative.
    Continuous,
}

/// Highest order of a derivative in a differential equation (the degree of
/// G(s); the commands' degree limit is the same).
pub const MAX_ODE_ORDER: usize = 1000;

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(Q),
    Param(String),
    Signal(String, i64),
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    Open,
    Close,
    Eq,
}

fn is_name_char(c: char, mode: Mode) -> bool {
    c.is_alphanumeric() || c == '_' || c == '\\' || (c == '\'' && mode == Mode::Discrete)
}

/// The number of primes a prime character stands for.
fn primes(c: char) -> Option<usize> {
    match c {
        '\'' | '\u{2032}' => Some(1),
        '\u{2033}' => Some(2),
        '\u{2034}' => Some(3),
        _ => None,
    }
}

/// Reads a run of ASCII digits at byte `i`: the value (saturating) and the end.
fn digits_at(input: &str, i: usize) -> Option<(usize, usize)> {
    let b = input.as_bytes();
    let mut j = i;
    while j < b.len() && b[j].is_ascii_digit() {
        j += 1;
    }
    (j > i).then(|| (input[i..j].parse::<usize>().unwrap_or(usize::MAX), j))
}

/// Skips whitespace from byte `i`.
fn skip_ws(input: &str, mut i: usize) -> usize {
    while let Some(c) = input[i..].chars().next().filter(|c| c.is_whitespace()) {
        i += c.len_utf8();
    }
    i
}

/// A Leibniz derivative at byte `i`: `dy/dt`, `d2y/dt2`, `d^2y/dt^2`. The
/// name, the order (`None` when the two orders differ: their values), the
/// end.
#[allow(clippy::type_complexity)]
fn leibniz(input: &str, i: usize) -> Option<(String, Result<usize, (usize, usize)>, usize)> {
    let b = input.as_bytes();
    if b.get(i) != Some(&b'd') {
        return None;
    }
    let mut j = i + 1;
    if b.get(j) == Some(&b'^') {
        j += 1;
    }
    let (n, j) = digits_at(input, j).unwrap_or((1, j));
    let name_start = j;
    let mut j = j;
    for ch in input[j..].chars() {
        if is_name_char(ch, Mode::Continuous) {
            j += ch.len_utf8();
        } else {
            break;
        }
    }
    if j == name_start || !input[name_start..].starts_with(|c: char| c.is_alphabetic()) {
        return None;
    }
    let name = input[name_start..j].to_string();
    let j = skip_ws(input, j);
    let rest = &input[j..];
    let rest2 = rest.strip_prefix('/')?;
    let j = j + 1 + (rest2.len() - rest2.trim_start().len());
    let r = input[j..].strip_prefix("dt")?;
    let mut j = j + 2;
    if r.starts_with('^') {
        j += 1;
    }
    let (m, j) = digits_at(input, j).unwrap_or((1, j));
    // `dt` must end there: `dtheta` is not `dt`.
    if input[j..].chars().next().is_some_and(|c| is_name_char(c, Mode::Continuous)) {
        return None;
    }
    Some((name, if n == m { Ok(n) } else { Err((n, m)) }, j))
}

/// After a continuous signal's name at byte `j`: its primes or `^(n)`, and
/// an optional `(t)`. The order and the end.
fn derivative_suffix(
    input: &str,
    name: &str,
    start: usize,
    j: usize,
) -> Result<(usize, usize), ParseError> {
    let mut order = 0usize;
    let mut j = j;
    while let Some(c) = input[j..].chars().next() {
        match primes(c) {
            Some(n) => {
                order = order.saturating_add(n);
                j += c.len_utf8();
            }
            None => break,
        }
    }
    if order == 0 && input[j..].starts_with("^(") {
        if let Some((n, k)) = digits_at(input, j + 2) {
            if input[k..].starts_with(')') {
                order = n;
                j = k + 1;
            }
        }
    }
    // An optional (t).
    let after = skip_ws(input, j);
    if input[after..].starts_with('(') {
        let inner_end = input[after..].find(')').map(|e| after + e);
        let inner = inner_end.map(|e| input[after + 1..e].trim());
        match inner {
            Some("t") => j = inner_end.unwrap_or(j) + 1,
            Some(x) if x.starts_with('k') => {
                return Err(ParseError::new(
                    start,
                    inner_end.map_or(j, |e| e + 1),
                    format!(
                        "expected {name}(t) or {name} in a differential equation, found {name}({x}); a difference equation uses k throughout"
                    ),
                ));
            }
            _ => {}
        }
    }
    Ok((order, j))
}

fn check_order(order: usize, start: usize, end: usize) -> Result<i64, ParseError> {
    if order > MAX_ODE_ORDER {
        // A count of digits that overflowed was saturated: no number to show.
        let what = if order == usize::MAX {
            "a derivative of huge order".to_string()
        } else {
            format!("a derivative of order {order}")
        };
        return Err(ParseError::new(
            start,
            end,
            format!(
                "{what}, above the limit of {MAX_ODE_ORDER}; expected an order of at most {MAX_ODE_ORDER}"
            ),
        ));
    }
    Ok(order as i64)
}

fn lex(input: &str, mode: Mode, params: &[&str]) -> Result<Vec<(Tok, usize, usize)>, ParseError> {
    let mut out = Vec::new();
    let mut i = 0;
    let bytes = input.as_bytes();
    while i < input.len() {
        let c = input[i..].chars().next().unwrap_or(' ');
        let start = i;
        if c.is_whitespace() {
            i += c.len_utf8();
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            let mut j = i;
            while j < input.len() && (bytes[j].is_ascii_digit() || bytes[j] == b'.') {
                j += 1;
            }
            // An exponent only when 'e' is followed by digits, optionally signed.
            if j < input.len() && (bytes[j] == b'e' || bytes[j] == b'E') {
                let mut k = j + 1;
                if k < input.len() && (bytes[k] == b'+' || bytes[k] == b'-') {
                    k += 1;
                }
                if k < input.len() && bytes[k].is_ascii_digit() {
                    while k < input.len() && bytes[k].is_ascii_digit() {
                        k += 1;
                    }
                    j = k;
                }
            }
            let p: Poly<Q> =
                input[i..j].parse().map_err(|_| ParseError::new(i, j, "expected a number"))?;
            out.push((Tok::Num(p.coeff(0)), start, j));
            i = j;
            continue;
        }
        if mode == Mode::Continuous && !params.contains(&"d") {
            if let Some((name, order, end)) = leibniz(input, i) {
                let order = order.map_err(|(n, m)| {
                    ParseError::new(
                        start,
                        end,
                        format!("the orders of d{n}{name}/dt{m} differ; expected d{n}{name}/dt{n}"),
                    )
                })?;
                let order = check_order(order, start, end)?;
                let (_, end) = derivative_suffix(input, &name, start, end)?;
                out.push((Tok::Signal(name, order), start, end));
                i = end;
                continue;
            }
        }
        if is_name_char(c, mode) && c != '\'' {
            let mut j = i;
            for ch in input[i..].chars() {
                if is_name_char(ch, mode) {
                    j += ch.len_utf8();
                } else {
                    break;
                }
            }
            let name = &input[i..j];
            if params.contains(&name) {
                out.push((Tok::Param(name.to_string()), start, j));
                i = j;
                continue;
            }
            // A declared parameter written against a signal: `Ky'` is `K y'`.
            if let Some(p) = params
                .iter()
                .filter(|p| name.len() > p.len() && name.starts_with(**p))
                .max_by_key(|p| p.len())
            {
                out.push((Tok::Param((*p).to_string()), start, start + p.len()));
                i = start + p.len();
                continue;
            }
            let name = name.to_string();
            let (index, end) = match mode {
                Mode::Discrete => signal_index(input, j).ok_or_else(|| {
                    ParseError::new(
                        i,
                        j,
                        format!(
                            "expected a signal such as {name}(k) or {name}(k-1) after the name '{name}'"
                        ),
                    )
                })?,
                Mode::Continuous => {
                    let (order, end) = derivative_suffix(input, &name, start, j)?;
                    (check_order(order, start, end)?, end)
                }
            };
            out.push((Tok::Signal(name, index), start, end));
            i = end;
            continue;
        }
        let tok = match c {
            '+' => Tok::Plus,
            '-' | '\u{2212}' => Tok::Minus,
            '*' | '\u{00b7}' | '\u{00d7}' => Tok::Star,
            '/' => Tok::Slash,
            '^' => Tok::Caret,
            '(' | '[' | '{' => Tok::Open,
            ')' | ']' | '}' => Tok::Close,
            '=' => Tok::Eq,
            _ => {
                let what = if primes(c).is_some() {
                    "a prime with no signal before it; expected a signal such as y'".to_string()
                } else {
                    format!(
                        "unexpected character '{c}'; expected a number, a signal, an operator or '='"
                    )
                };
                return Err(ParseError::new(start, start + c.len_utf8(), what));
            }
        };
        i += c.len_utf8();
        out.push((tok, start, i));
    }
    Ok(out)
}

/// Reads `(k)`, `(k-3)` or `(k+1)` at byte `i`: the shift and the end offset.
fn signal_index(input: &str, i: usize) -> Option<(i64, usize)> {
    let rest = &input[i..];
    let close = rest.find(')')?;
    let inner: String = rest[..close].chars().filter(|c| !c.is_whitespace()).collect();
    let inner = inner.strip_prefix('(')?;
    let inner = inner.strip_prefix('k')?;
    let shift = if inner.is_empty() {
        0
    } else if let Some(n) = inner.strip_prefix('-') {
        -n.parse::<i64>().ok()?
    } else {
        inner.strip_prefix('+')?.parse::<i64>().ok()?
    };
    Some((shift, i + close + 1))
}

/// Largest size of any coefficient while an equation is read, in bits
/// (numerator and denominator of a rational; for a rational function the
/// sum over its terms, 32 bits a term besides the coefficient's): products
/// and powers of long numbers (`(2^400)^400`) are refused before they
/// grow, so the work of reading stays in proportion to the input.
pub const MAX_COEFF_SIZE: usize = 20_000;

/// The size of a rational in bits, as [`MAX_COEFF_SIZE`] counts it.
pub(crate) fn q_size(q: &Q) -> usize {
    (q.numer().bits() + q.denom().bits()) as usize
}

/// The size of a rational function, as [`MAX_COEFF_SIZE`] counts it.
pub(crate) fn ratfn_size(r: &RatFn) -> usize {
    r.num().terms().iter().chain(r.den().terms()).map(|(_, c)| q_size(c) + 32).sum()
}

fn too_large(at: (usize, usize)) -> ParseError {
    ParseError::new(
        at.0,
        at.1,
        format!(
            "a coefficient larger than the size limit ({MAX_COEFF_SIZE} characters); expected smaller numbers or powers"
        ),
    )
}

/// A linear combination of indexed signals plus a constant.
#[derive(Debug, Clone)]
struct Lin<C> {
    terms: BTreeMap<(String, i64), C>,
    constant: C,
}

impl<C: FieldCoeff> Lin<C> {
    fn constant(q: C) -> Self {
        Lin { terms: BTreeMap::new(), constant: q }
    }
    fn is_constant(&self) -> bool {
        self.terms.values().all(Coeff::is_zero)
    }
    fn scale(mut self, k: &C) -> Self {
        for v in self.terms.values_mut() {
            *v = v.clone() * k.clone();
        }
        self.constant = self.constant * k.clone();
        self
    }
    /// [`scale`](Self::scale), refused where a product passes [`MAX_COEFF_SIZE`].
    fn scale_checked(
        self,
        k: &C,
        at: (usize, usize),
        size: &dyn Fn(&C) -> usize,
    ) -> Result<Self, ParseError> {
        let out = self.scale(k);
        if size(&out.constant) > MAX_COEFF_SIZE
            || out.terms.values().any(|v| size(v) > MAX_COEFF_SIZE)
        {
            return Err(too_large(at));
        }
        Ok(out)
    }
    fn add(mut self, o: Lin<C>, sign: i64) -> Self {
        let s = C::from_i64(sign);
        for (key, v) in o.terms {
            let e = self.terms.entry(key).or_insert_with(C::zero);
            *e = e.clone() + v * s.clone();
        }
        self.constant = self.constant + o.constant * s;
        self
    }
    /// [`add`](Self::add), refused where a sum passes [`MAX_COEFF_SIZE`]
    /// (only the coefficients the sum touched are measured).
    fn add_checked(
        mut self,
        o: Lin<C>,
        sign: i64,
        at: (usize, usize),
        size: &dyn Fn(&C) -> usize,
    ) -> Result<Self, ParseError> {
        let s = C::from_i64(sign);
        for (key, v) in o.terms {
            let e = self.terms.entry(key).or_insert_with(C::zero);
            *e = e.clone() + v * s.clone();
            if size(e) > MAX_COEFF_SIZE {
                return Err(too_large(at));
            }
        }
        self.constant = self.constant + o.constant * s;
        if size(&self.constant) > MAX_COEFF_SIZE {
            return Err(too_large(at));
        }
        Ok(self)
    }
}

struct P<'a, C> {
    toks: &'a [(Tok, usize, usize)],
    pos: usize,
    len: usize,
    /// Nesting of brackets and prefix signs, at most
    /// [`MAX_DEPTH`](zplane_poly::parse::MAX_DEPTH) as in every expression.
    depth: usize,
    /// The value of a declared parameter.
    param: &'a dyn Fn(&str) -> C,
    /// The size of a coefficient ([`MAX_COEFF_SIZE`]).
    size: &'a dyn Fn(&C) -> usize,
}

impl<C: FieldCoeff> P<'_, C> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.0)
    }
    fn span(&self) -> (usize, usize) {
        self.toks.get(self.pos).map_or((self.len, self.len), |t| (t.1, t.2))
    }
    fn err(&self, msg: &str) -> ParseError {
        let (s, e) = self.span();
        ParseError::new(s, e, msg)
    }
    /// Enters one level of nesting, or refuses past the nesting limit.
    fn enter(&mut self) -> Result<(), ParseError> {
        use zplane_poly::parse::MAX_DEPTH;
        if self.depth >= MAX_DEPTH {
            return Err(self.err(&format!(
                "nested too deeply: more than {MAX_DEPTH} levels of brackets and signs (the nesting limit); expected a flatter expression"
            )));
        }
        self.depth += 1;
        Ok(())
    }
    fn expr(&mut self) -> Result<Lin<C>, ParseError> {
        let mut acc = self.term()?;
        while let Some(t) = self.peek() {
            let sign = match t {
                Tok::Plus => 1,
                Tok::Minus => -1,
                _ => break,
            };
            self.pos += 1;
            let at = self.span();
            let rhs = self.term()?;
            acc = acc.add_checked(rhs, sign, at, self.size)?;
        }
        Ok(acc)
    }
    fn term(&mut self) -> Result<Lin<C>, ParseError> {
        let mut acc = self.factor()?;
        loop {
            let (div, explicit) = match self.peek() {
                Some(Tok::Star) => (false, true),
                Some(Tok::Slash) => (true, true),
                Some(Tok::Num(_) | Tok::Param(_) | Tok::Signal(..) | Tok::Open) => (false, false),
                _ => break,
            };
            if explicit {
                self.pos += 1;
            }
            let at = self.span();
            let rhs = self.factor()?;
            acc = if div {
                if !rhs.is_constant() || rhs.constant.is_zero() {
                    return Err(ParseError::new(
                        at.0,
                        at.1,
                        "expected a non-zero number to divide by",
                    ));
                }
                acc.scale_checked(&rhs.constant.inv(), at, self.size)?
            } else if acc.is_constant() {
                rhs.scale_checked(&acc.constant, at, self.size)?
            } else if rhs.is_constant() {
                acc.scale_checked(&rhs.constant, at, self.size)?
            } else {
                return Err(ParseError::new(
                    at.0,
                    at.1,
                    "a product of two signals; the equation must be linear",
                ));
            };
        }
        Ok(acc)
    }
    fn factor(&mut self) -> Result<Lin<C>, ParseError> {
        match self.peek() {
            Some(Tok::Minus) => {
                self.enter()?;
                self.pos += 1;
                let f = self.factor()?.scale(&C::from_i64(-1));
                self.depth -= 1;
                Ok(f)
            }
            Some(Tok::Plus) => {
                self.enter()?;
                self.pos += 1;
                let f = self.factor();
                self.depth -= 1;
                f
            }
            _ => self.power(),
        }
    }
    fn power(&mut self) -> Result<Lin<C>, ParseError> {
        let start = self.span().0;
        let base = self.atom()?;
        if self.peek() != Some(&Tok::Caret) {
            return Ok(base);
        }
        self.pos += 1;
        let neg = match self.peek() {
            Some(Tok::Minus) => {
                self.pos += 1;
                true
            }
            _ => false,
        };
        let (s, e) = self.span();
        let Some(Tok::Num(n)) = self.peek().cloned() else {
            return Err(self.err("expected an integer exponent"));
        };
        self.pos += 1;
        if !base.is_constant() || !n.is_integer() || n > Q::from_integer(400.into()) {
            return Err(ParseError::new(
                start,
                e.max(s),
                "expected a number raised to an integer power of at most 400",
            ));
        }
        let k: i32 = n.to_integer().to_string().parse().unwrap_or(0);
        // The power's size is about k times its base's: refused before it is computed.
        if (self.size)(&base.constant).saturating_mul(k.max(1) as usize) > MAX_COEFF_SIZE {
            return Err(too_large((start, e)));
        }
        let mut v = C::one();
        for _ in 0..k {
            v = v * base.constant.clone();
        }
        if neg {
            if v.is_zero() {
                return Err(ParseError::new(start, e, "a negative power of zero"));
            }
            v = v.inv();
        }
        Ok(Lin::constant(v))
    }
    fn atom(&mut self) -> Result<Lin<C>, ParseError> {
        match self.peek().cloned() {
            Some(Tok::Num(q)) => {
                self.pos += 1;
                Ok(Lin::constant(C::from_q(&q)))
            }
            Some(Tok::Param(name)) => {
                self.pos += 1;
                Ok(Lin::constant((self.param)(&name)))
            }
            Some(Tok::Signal(name, shift)) => {
                self.pos += 1;
                let mut l = Lin::constant(C::zero());
                l.terms.insert((name, shift), C::one());
                Ok(l)
            }
            Some(Tok::Open) => {
                self.enter()?;
                self.pos += 1;
                let inner = self.expr()?;
                self.depth -= 1;
                if self.peek() != Some(&Tok::Close) {
                    return Err(self.err("expected a closing bracket"));
                }
                self.pos += 1;
                Ok(inner)
            }
            _ => Err(self.err("expected a number, a signal such as y(k-1) or y', or a bracket")),
        }
    }
}

/// An equation read by the one grammar, before it is ordered: every term
/// moved to the left, `Σ c (signal, index) = 0`.
pub(crate) struct Relation<C> {
    /// The output signal's name.
    pub(crate) output: String,
    /// The input signal's name.
    pub(crate) input: String,
    /// `(index, coefficient)` of the output's terms, summed, non-zero.
    pub(crate) out_terms: Vec<(i64, C)>,
    /// `(index, coefficient)` of the input's terms, moved to the right
    /// (negated), summed, non-zero.
    pub(crate) in_terms: Vec<(i64, C)>,
    /// Where each signal occurs: name, index and byte span.
    pub(crate) spans: Vec<(String, i64, usize, usize)>,
}

impl<C> Relation<C> {
    /// The span of the first occurrence of `name` with index `index`, or
    /// the whole input.
    pub(crate) fn span_of(&self, name: &str, index: i64, len: usize) -> (usize, usize) {
        self.spans
            .iter()
            .find(|(n, j, _, _)| n == name && *j == index)
            .map_or((0, len), |(_, _, s, e)| (*s, *e))
    }
}

/// Reads `lhs = rhs` linear in two signals. The output is the first signal
/// on the left-hand side, except that `prefer` (`("y", "u")`) names the
/// output when exactly those two signals occur.
pub(crate) fn parse_relation<C: FieldCoeff>(
    input: &str,
    mode: Mode,
    params: &[&str],
    param: &dyn Fn(&str) -> C,
    size: &dyn Fn(&C) -> usize,
    prefer: Option<(&str, &str)>,
) -> Result<Relation<C>, ParseError> {
    let toks = lex(input, mode, params)?;
    let Some(eq) = toks.iter().position(|t| t.0 == Tok::Eq) else {
        return Err(ParseError::new(0, input.len(), "expected an equation with '='"));
    };
    if let Some(second) = toks[eq + 1..].iter().find(|t| t.0 == Tok::Eq) {
        return Err(ParseError::new(second.1, second.2, "a second '='; expected one equation"));
    }
    let len = input.len();
    let side = |range: &[(Tok, usize, usize)], end: usize| -> Result<Lin<C>, ParseError> {
        if range.is_empty() {
            return Err(ParseError::new(end, end, "expected an expression on this side of '='"));
        }
        let mut p = P { toks: range, pos: 0, len: end, depth: 0, param, size };
        let l = p.expr()?;
        if p.pos < range.len() {
            return Err(p.err("expected an operator, '=' or the end of input"));
        }
        Ok(l)
    };
    let lhs = side(&toks[..eq], toks[eq].1)?;
    let rhs = side(&toks[eq + 1..], len)?;
    let first = toks[..eq]
        .iter()
        .find_map(|t| match &t.0 {
            Tok::Signal(n, _) => Some(n.clone()),
            _ => None,
        })
        .ok_or_else(|| {
            ParseError::new(0, toks[eq].1, "expected the output signal on the left-hand side")
        })?;
    let all = lhs.add(rhs, -1);
    if !all.constant.is_zero() {
        return Err(ParseError::new(
            0,
            len,
            "a constant term; the equation must relate two signals only",
        ));
    }
    let mut names: Vec<String> = Vec::new();
    for ((n, _), v) in &all.terms {
        if !v.is_zero() && !names.contains(n) {
            names.push(n.clone());
        }
    }
    let output = match prefer {
        Some((o, i))
            if names.len() == 2 && names.iter().any(|n| n == o) && names.iter().any(|n| n == i) =>
        {
            o.to_string()
        }
        _ => first,
    };
    let inputs: Vec<&String> = names.iter().filter(|n| **n != output).collect();
    if inputs.len() != 1 {
        let msg = if inputs.is_empty() {
            "expected an input signal besides the output".to_string()
        } else {
            format!(
                "expected one input signal, found {}",
                inputs.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", ")
            )
        };
        return Err(ParseError::new(0, len, msg));
    }
    let input_name = inputs[0].clone();
    let mut out_terms = Vec::new();
    let mut in_terms = Vec::new();
    for ((name, j), v) in all.terms {
        if v.is_zero() {
            continue;
        }
        if name == output {
            out_terms.push((j, v));
        } else {
            in_terms.push((j, -v));
        }
    }
    if out_terms.is_empty() {
        return Err(ParseError::new(0, len, format!("the output {output} cancels out")));
    }
    let spans = toks
        .iter()
        .filter_map(|(t, s, e)| match t {
            Tok::Signal(n, j) => Some((n.clone(), *j, *s, *e)),
            _ => None,
        })
        .collect();
    Ok(Relation { output, input: input_name, out_terms, in_terms, spans })
}

impl DiffEq<Q> {
    /// Parses a difference equation with exact coefficients: signals are a
    /// name and a shifted index (`θ(k)`, `i_a(k-2)`, `u(k+1)`), coefficients
    /// exact decimals with `×10^-4`, `e-4`, `*`, `/` and brackets `[ ]`. The
    /// output is the first signal on the left-hand side; there must be exactly
    /// one other signal, the input.
    ///
    /// # Errors
    /// [`TfError::Parse`] with the span: a syntax error, a product of two
    /// signals, a constant term, a third signal, or no input; a coefficient
    /// above [`MAX_COEFF_SIZE`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::DiffEq;
    /// let d = DiffEq::parse("y(k) = 0.5 y(k-1) + 2 u(k-1)").unwrap();
    /// assert_eq!(d.to_string(), "y(k) = 0.5y(k-1) + 2u(k-1)");
    /// let e = DiffEq::parse("y(k) = y(k-1) u(k)").unwrap_err();
    /// assert!(e.to_string().contains("product of two signals"));
    /// ```
    pub fn parse(input: &str) -> Result<Self, TfError> {
        let zero = |_: &str| Q::from_integer(0.into());
        let r = parse_relation(input, Mode::Discrete, &[], &zero, &q_size, None)?;
        DiffEq::from_relation(r, input.len())
    }
}

impl DiffEq<RatFn> {
    /// Parses a difference equation whose coefficients may use the declared
    /// parameters (`y(k) = a y(k-1) + K u(k-1)` with `a`, `K`), as
    /// [`DiffEq::parse`] does for numbers; a declared name written against a
    /// signal is a product (`Ku(k-1)` is `K u(k-1)`).
    ///
    /// # Errors
    /// As [`DiffEq::parse`]; [`TfError::Parse`] for a declared name that is
    /// not an identifier.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::DiffEq;
    /// let d = DiffEq::parse_with_params("y(k) = a y(k-1) + Ku(k-1)", &["a", "K"]).unwrap();
    /// assert_eq!(d.to_string(), "y(k) = ay(k-1) + Ku(k-1)");
    /// // The printed form reads back.
    /// assert_eq!(DiffEq::parse_with_params(&d.to_string(), &["a", "K"]).unwrap(), d);
    /// ```
    pub fn parse_with_params(input: &str, params: &[&str]) -> Result<Self, TfError> {
        let param = symbols(params)?;
        let r = parse_relation(input, Mode::Discrete, params, &param, &ratfn_size, None)?;
        DiffEq::from_relation(r, input.len())
    }
}

/// The value of a declared parameter, after checking that every name is
/// an identifier.
pub(crate) fn symbols(params: &[&str]) -> Result<impl Fn(&str) -> RatFn, TfError> {
    for p in params {
        zplane_sym::Symbol::try_new(p)
            .map_err(|e| TfError::Parse(ParseError::new(0, 0, format!("parameter '{p}': {e}"))))?;
    }
    Ok(|name: &str| RatFn::symbol(name))
}

impl<C: FieldCoeff> DiffEq<C> {
    /// Orders a relation read in [`Mode::Discrete`]: `Σ α y(k+s) = Σ β u(k+t)`,
    /// the coefficient of `z^-(max - s)`, normalised so that `a0 = 1`.
    fn from_relation(r: Relation<C>, len: usize) -> Result<Self, TfError> {
        let shifts = r.out_terms.iter().chain(&r.in_terms).map(|(s, _)| *s);
        let max = shifts.clone().max().unwrap_or(0);
        let min = shifts.min().unwrap_or(0);
        let n = (max - min) as usize;
        let mut a = vec![C::zero(); n + 1];
        let mut b = vec![C::zero(); n + 1];
        for (s, v) in r.out_terms {
            let j = (max - s) as usize;
            a[j] = a[j].clone() + v;
        }
        for (s, v) in r.in_terms {
            let j = (max - s) as usize;
            b[j] = b[j].clone() + v;
        }
        let a0 = a[0].clone();
        if a0.is_zero() {
            let output = &r.output;
            return Err(ParseError::new(
                0,
                len,
                format!("the output {output} is not the latest signal: the equation would need future outputs, or the input runs ahead of it"),
            )
            .into());
        }
        let inv = a0.inv();
        let a: Vec<C> = a.iter().map(|x| x.clone() * inv.clone()).collect();
        let b: Vec<C> = b.iter().map(|x| x.clone() * inv.clone()).collect();
        Ok(DiffEq { a, b, output: r.output, input: r.input, factor_input: true, digits: None })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_print_round_trip() {
        let s = "θ(k) = 2θ(k-1) - θ(k-2) + 1.867×10^-4 [i_a(k-1) + i_a(k-2)]";
        let d = DiffEq::parse(s).unwrap();
        assert_eq!(d.names(), ("θ", "i_a"));
        assert_eq!(d.to_string(), "θ(k) = 2θ(k-1) - θ(k-2) + 0.0001867 [i_a(k-1) + i_a(k-2)]");
        assert_eq!(format!("{d:.4}"), s);
        assert_eq!(DiffEq::parse(&d.to_string()).unwrap(), d);
        // The exam's (4.8): B1 E_a(k) = I(k) - A1 I(k-1), with B1 = 0.5, A1 = 0.25.
        let g =
            Tf::from_difference_equation("0.5 e(k) = r(k) - 0.25 r(k-1)", Z::new(0.0002)).unwrap();
        assert_eq!(g.to_string(), "(2z - 0.5)/z");
    }

    #[test]
    fn bad_equations() {
        for (s, want) in [
            ("y(k) = 2", "constant term"),
            ("y(k) = y(k-1)", "expected an input signal"),
            ("y(k) = u(k) + v(k)", "one input signal"),
            ("y(k) = u(k+1)", "not the latest"),
            ("y(k) + = u(k)", "expected a number"),
            ("y = u(k)", "expected a signal such as y(k)"),
            ("y(k) u(k)", "'='"),
        ] {
            let e = DiffEq::parse(s).unwrap_err().to_string();
            assert!(e.contains(want), "{s}: {e}");
        }
    }

    #[test]
    fn nesting_is_bounded() {
        // 200 brackets are read: y(k) = [[…0.5…]] u(k-1).
        let ok = format!("y(k) = {}0.5{} u(k-1)", "[".repeat(200), "]".repeat(200));
        assert_eq!(DiffEq::parse(&ok).unwrap().to_string(), "y(k) = 0.5u(k-1)");
        let deep = format!("y(k) = {}u(k-1){}", "(".repeat(6000), ")".repeat(6000));
        let e = DiffEq::parse(&deep).unwrap_err().to_string();
        assert!(e.contains("nesting limit"), "{e}");
        let signs = format!("y(k) = {}u(k-1)", "-".repeat(6000));
        assert!(DiffEq::parse(&signs).unwrap_err().to_string().contains("nesting limit"));
    }
}
