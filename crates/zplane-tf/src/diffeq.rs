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

use zplane_poly::coeff::FUNCTIONS;
use zplane_poly::parse::{Expr, ExprKind, Lexed, SignalSyntax, parse_equation};
use zplane_poly::{Coeff, FieldCoeff, ParseError, Poly, Q};
use zplane_sym::RatFn;

use crate::domain::Z;
use crate::error::TfError;
use crate::numfmt::Digits;
use crate::tf::Tf;

mod to_expr;

/// A linear constant-coefficient difference equation
/// `y(k) + a1 y(k-1) + … + an y(k-n) = b0 u(k) + … + bn u(k-n)`.
///
/// # Examples
/// ```
/// let d = zplane_tf::DiffEq::parse("y(k) - 0.5y(k-1) = 2u(k-1)").unwrap();
/// assert_eq!(d.to_string(), "y(k) = 0.5y(k-1) + 2u(k-1)");
/// ```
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

/// The accessors shared by [`DiffEq`] and [`Ode`](crate::Ode), whose
/// fields `a`, `b`, `output`, `input` are alike: the coefficients of the
/// output's and the input's terms, and the signal names.
macro_rules! equation_accessors {
    ($(#[$o:meta])* output; $(#[$i:meta])* input; $(#[$n:meta])* names) => {
        $(#[$o])*
        #[must_use]
        pub fn output_coeffs(&self) -> &[C] {
            &self.a
        }

        $(#[$i])*
        #[must_use]
        pub fn input_coeffs(&self) -> &[C] {
            &self.b
        }

        $(#[$n])*
        #[must_use]
        pub fn names(&self) -> (&str, &str) {
            (&self.output, &self.input)
        }
    };
}
pub(crate) use equation_accessors;

impl<C: FieldCoeff> DiffEq<C> {
    equation_accessors!(
        /// The output coefficients `[1, a1, …, an]` of `y(k) + a1 y(k-1) + …`.
        ///
        /// # Examples
        /// `y(k) = 0.5y(k-1) + 2u(k-1)` is `y(k) - 0.5y(k-1) = 2u(k-1)`:
        /// ```
        /// use zplane_poly::q;
        /// let d = zplane_tf::DiffEq::parse("y(k) = 0.5y(k-1) + 2u(k-1)").unwrap();
        /// assert_eq!(d.output_coeffs(), &[q("1").unwrap(), q("-0.5").unwrap()]);
        /// ```
        output;
        /// The input coefficients `[b0, b1, …, bn]` of `b0 u(k) + b1 u(k-1) + …`.
        ///
        /// # Examples
        /// ```
        /// use zplane_poly::q;
        /// let d = zplane_tf::DiffEq::parse("y(k) = 0.5y(k-1) + 2u(k-1)").unwrap();
        /// assert_eq!(d.input_coeffs(), &[q("0").unwrap(), q("2").unwrap()]);
        /// ```
        input;
        /// The signal names `(output, input)`.
        ///
        /// # Examples
        /// ```
        /// let d = zplane_tf::DiffEq::parse("θ(k) = θ(k-1) + i_a(k-1)").unwrap();
        /// assert_eq!(d.names(), ("θ", "i_a"));
        /// ```
        names
    );

    /// Renames the signals (`"θ"`, `"i_a"`, `"i*"`; LaTeX commands such as
    /// `"\\theta"` print as they are, other text that is not a name as words).
    ///
    /// # Examples
    /// ```
    /// let d = zplane_tf::DiffEq::parse("y(k) = 0.5y(k-1) + 2u(k-1)").unwrap();
    /// assert_eq!(d.with_names("θ", "i_a").to_string(), "θ(k) = 0.5θ(k-1) + 2 i_a(k-1)");
    /// ```
    #[must_use]
    pub fn with_names(mut self, output: &str, input: &str) -> Self {
        self.output = output.to_string();
        self.input = input.to_string();
        self
    }

    /// Whether several input terms share their first coefficient as a factor
    /// (`1.867×10^-4 [i_a(k-1) + i_a(k-2)]`; the default).
    ///
    /// # Examples
    /// ```
    /// let d = zplane_tf::DiffEq::parse("y(k) = 0.5y(k-1) + 2u(k-1) + 2u(k-2)").unwrap();
    /// assert_eq!(d.to_string(), "y(k) = 0.5y(k-1) + 2 [u(k-1) + u(k-2)]");
    /// let d = d.with_factored_input(false);
    /// assert_eq!(d.to_string(), "y(k) = 0.5y(k-1) + 2u(k-1) + 2u(k-2)");
    /// ```
    #[must_use]
    pub fn with_factored_input(mut self, factor: bool) -> Self {
        self.factor_input = factor;
        self
    }

    /// Fixes the digits (instead of the formatter's precision).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{DiffEq, Digits};
    /// let d = DiffEq::parse("y(k) = 0.123456y(k-1) + u(k-1)").unwrap();
    /// assert_eq!(d.with_digits(Digits::Significant(3)).to_string(), "y(k) = 0.123y(k-1) + u(k-1)");
    /// ```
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
    ///
    /// # Examples
    /// `y(k) = 0.5y(k-1) + 2u(k-1)`: `Y(z)(1 - 0.5z^-1) = 2z^-1 U(z)`.
    /// ```
    /// use zplane_tf::{DiffEq, Z};
    /// let d = DiffEq::parse("y(k) = 0.5y(k-1) + 2u(k-1)").unwrap();
    /// assert_eq!(d.to_tf(Z::new(0.1)).unwrap().to_string(), "2/(z - 0.5)");
    /// ```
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
    ///
    /// # Examples
    /// ```
    /// let d = zplane_tf::DiffEq::parse("y(k) = 0.5y(k-1) + 2u(k-1)").unwrap();
    /// assert_eq!(d.latex().to_string(), "y(k) = 0.5 y(k-1) + 2 u(k-1)");
    /// ```
    #[must_use]
    pub fn latex(&self) -> DiffEqLatex<'_, C> {
        DiffEqLatex(self)
    }

    /// The equation in its compact spelling ([`DiffEq::to_expr`]'s tree with
    /// `k-1` for `k - 1`), rendered as text or LaTeX at the formatter's
    /// precision in significant digits (the equation's own digits first).
    /// Every fraction in it is a coefficient's, spaced in text as the
    /// coefficient prints alone (`(K_T T / J_m) i_a(k-1)`).
    fn write(&self, f: &mut fmt::Formatter<'_>, latex: bool) -> fmt::Result {
        let nf = self.number_format(f.precision());
        let e = self.compact_expr();
        f.write_str(&if latex { e.latex(&nf) } else { e.text_spaced(&nf) })
    }
}

impl<C: FieldCoeff> fmt::Display for DiffEq<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f, false)
    }
}

/// The LaTeX form of a difference equation, from [`DiffEq::latex`].
///
/// # Examples
/// ```
/// let d = zplane_tf::DiffEq::parse("y(k) = -y(k-1) + u(k) + u(k-1)").unwrap();
/// assert_eq!(format!("{}", d.latex()), "y(k) = -y(k-1) + [u(k) + u(k-1)]");
/// ```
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
    ///
    /// # Examples
    /// A discrete integrator `z^-1/(1 - z^-1)` sums its past inputs.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// let g = Tf::<Z, f64>::parse("z^-1/(1 - z^-1)", Z::new(0.1)).unwrap();
    /// assert_eq!(g.simulate(&[1.0, 2.0, 3.0, 0.0]).unwrap(), vec![0.0, 1.0, 3.0, 6.0]);
    /// ```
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
// Difference and differential equations are the expression language of
// `zplane_poly::parse` extended by signals (`parse_equation` with a
// `SignalSyntax`): numbers, declared parameters, functions, `*`, `/`, `^`,
// brackets, implicit products, the nesting limit and the error positions
// are that language's. A signal carries an index: the shift `k + j` of
// `y(k + j)` in a difference equation, the order of the derivative of
// `y''` or `d2y/dt2` in a differential one. Each side is evaluated here to
// a linear combination of signals, with every coefficient bounded
// (`MAX_COEFF_SIZE`).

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
///
/// ```
/// use zplane_tf::{Ode, MAX_ODE_ORDER};
/// let ok = format!("y{} + y = u", "'".repeat(MAX_ODE_ORDER));
/// assert_eq!(Ode::parse(&ok).unwrap().order(), MAX_ODE_ORDER);
/// let bad = format!("y{} + y = u", "'".repeat(MAX_ODE_ORDER + 1));
/// assert!(Ode::parse(&bad).unwrap_err().to_string().contains("above the limit"));
/// ```
pub const MAX_ODE_ORDER: usize = 1000;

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

impl SignalSyntax for Mode {
    /// The signals of the equation: `y(k-1)` (discrete), or `y''`, `y^(3)`,
    /// `dy/dt`, `d2y/dt2` with an optional `(t)` (continuous). A declared
    /// parameter, or one written against a signal (`Ky'` is `K y'`), a
    /// function before its bracket (`exp(-a T)`) and the `e` of `e^x` are
    /// names of the expression language.
    fn lex(&self, input: &str, i: usize, params: &[String]) -> Option<Result<Lexed, ParseError>> {
        let mode = *self;
        let c = input[i..].chars().next()?;
        let start = i;
        if primes(c).is_some() {
            return Some(Err(ParseError::new(
                start,
                start + c.len_utf8(),
                "a prime with no signal before it; expected a signal such as y'",
            )));
        }
        if mode == Mode::Continuous && !params.iter().any(|p| p == "d") {
            if let Some((name, order, end)) = leibniz(input, i) {
                return Some(leibniz_signal(input, name, order, start, end));
            }
        }
        if !is_name_char(c, mode) {
            return None;
        }
        let mut j = i;
        for ch in input[i..].chars() {
            if is_name_char(ch, mode) {
                j += ch.len_utf8();
            } else {
                break;
            }
        }
        let name = &input[i..j];
        if params.iter().any(|p| p == name) {
            return Some(Ok(Lexed::Name(j)));
        }
        // A declared parameter written against a signal: `Ky'` is `K y'`.
        if let Some(p) = params
            .iter()
            .filter(|p| !p.is_empty() && name.len() > p.len() && name.starts_with(p.as_str()))
            .max_by_key(|p| p.len())
        {
            return Some(Ok(Lexed::Name(start + p.len())));
        }
        let after = skip_ws(input, j);
        let signal_bracket = match mode {
            Mode::Discrete => signal_index(input, j).is_some(),
            Mode::Continuous => input[after..].strip_prefix('(').is_some_and(|r| {
                r.split(')').next().is_some_and(|x| x.trim() == "t" || x.trim().starts_with('k'))
            }),
        };
        // A function of the expression language (`exp(-a T)`), and `e^x`.
        let function = FUNCTIONS.contains(&name) && input[after..].starts_with('(');
        let e_power = name == "e"
            && input[j..].starts_with('^')
            && !(mode == Mode::Continuous && input[j..].starts_with("^("));
        if (function && !signal_bracket) || e_power {
            return Some(Ok(Lexed::Name(j)));
        }
        let name = name.to_string();
        Some(match mode {
            Mode::Discrete => signal_index(input, j)
                .map(|(index, end)| Lexed::Signal { name: name.clone(), index, end })
                .ok_or_else(|| {
                    ParseError::new(
                        i,
                        j,
                        format!(
                            "expected a signal such as {name}(k) or {name}(k-1) after the name '{name}'"
                        ),
                    )
                }),
            Mode::Continuous => derivative_suffix(input, &name, start, j).and_then(|(order, end)| {
                Ok(Lexed::Signal { index: check_order(order, start, end)?, name, end })
            }),
        })
    }

    fn atoms(&self) -> &str {
        "a number, a signal such as y(k-1) or y', or a bracket"
    }
}

/// The signal of a Leibniz derivative read by [`leibniz`], with its
/// optional `(t)`.
fn leibniz_signal(
    input: &str,
    name: String,
    order: Result<usize, (usize, usize)>,
    start: usize,
    end: usize,
) -> Result<Lexed, ParseError> {
    let order = order.map_err(|(n, m)| {
        ParseError::new(
            start,
            end,
            format!("the orders of d{n}{name}/dt{m} differ; expected d{n}{name}/dt{n}"),
        )
    })?;
    let index = check_order(order, start, end)?;
    let (_, end) = derivative_suffix(input, &name, start, end)?;
    Ok(Lexed::Signal { name, index, end })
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
///
/// ```
/// use zplane_tf::DiffEq;
/// // 2^400 has 401 bits; (2^400)^400 would have 160001.
/// assert!(DiffEq::parse("y(k) = 2^400 u(k-1)").is_ok());
/// let e = DiffEq::parse("y(k) = (2^400)^400 u(k-1)").unwrap_err();
/// assert!(e.to_string().contains("size limit"));
/// ```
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
            "a coefficient larger than the size limit ({MAX_COEFF_SIZE} bits); expected smaller numbers or powers"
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

/// How the coefficients of an equation are evaluated: the value of a
/// declared parameter and the size of a coefficient ([`MAX_COEFF_SIZE`]).
struct Eval<'a, C> {
    param: &'a dyn Fn(&str) -> C,
    size: &'a dyn Fn(&C) -> usize,
}

impl<C: FieldCoeff> Eval<'_, C> {
    /// The linear combination of signals an expression of the equation
    /// stands for. Chains of sums and of products are walked without
    /// recursion (only nesting, bounded by the parser, costs stack); every
    /// coefficient is checked against [`MAX_COEFF_SIZE`] as it is computed,
    /// and a power before it is.
    fn lin(&self, e: &Expr) -> Result<Lin<C>, ParseError> {
        let span = (e.start, e.end);
        Ok(match &e.kind {
            ExprKind::Num(q) => Lin::constant(C::from_q(q)),
            ExprKind::Param(name) => Lin::constant((self.param)(name)),
            ExprKind::Signal(name, index) => {
                let mut l = Lin::constant(C::zero());
                l.terms.insert((name.clone(), *index), C::one());
                l
            }
            ExprKind::Var => {
                return Err(ParseError::new(e.start, e.end, "expected a signal or a number"));
            }
            ExprKind::Add(..) | ExprKind::Sub(..) => {
                let mut terms = Vec::new();
                let mut node = e;
                while let ExprKind::Add(a, b) | ExprKind::Sub(a, b) = &node.kind {
                    terms.push((if matches!(node.kind, ExprKind::Add(..)) { 1 } else { -1 }, &**b));
                    node = a;
                }
                let mut acc = self.lin(node)?;
                for (sign, b) in terms.into_iter().rev() {
                    acc = acc.add_checked(self.lin(b)?, sign, (b.start, b.end), self.size)?;
                }
                acc
            }
            ExprKind::Mul(..) | ExprKind::Div(..) => {
                let mut rights = Vec::new();
                let mut node = e;
                while let ExprKind::Mul(a, b) | ExprKind::Div(a, b) = &node.kind {
                    rights.push((matches!(node.kind, ExprKind::Div(..)), &**b));
                    node = a;
                }
                let mut acc = self.lin(node)?;
                for (div, b) in rights.into_iter().rev() {
                    let at = (b.start, b.end);
                    let rhs = self.lin(b)?;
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
                acc
            }
            ExprKind::Neg(a) => self.lin(a)?.scale(&C::from_i64(-1)),
            ExprKind::Pow(a, n) => {
                Lin::constant(self.power(self.constant(a, "a power")?, *n, span)?)
            }
            ExprKind::Call(name, arg) => {
                let x = self.constant(arg, &format!("the argument of {name}()"))?;
                let v = C::apply_function(name, &x).ok_or_else(|| {
                    ParseError::new(
                        e.start,
                        e.end,
                        format!(
                            "{name}() of this argument has no exact value among these coefficients; expected numbers, or declared parameters (whose functions stay exact)"
                        ),
                    )
                })?;
                Lin::constant(v)
            }
        })
    }

    /// The value of `e`, which must not contain a signal (`what` names it).
    fn constant(&self, e: &Expr, what: &str) -> Result<C, ParseError> {
        let l = self.lin(e)?;
        if !l.is_constant() {
            return Err(ParseError::new(
                e.start,
                e.end,
                format!("{what} of a signal; the equation must be linear in its signals"),
            ));
        }
        Ok(l.constant)
    }

    /// `base^n`, refused before it is computed when its size would pass
    /// [`MAX_COEFF_SIZE`] (about `|n|` times the base's).
    fn power(&self, base: C, n: i64, at: (usize, usize)) -> Result<C, ParseError> {
        let k = n.unsigned_abs();
        if (self.size)(&base).saturating_mul(usize::try_from(k).unwrap_or(usize::MAX).max(1))
            > MAX_COEFF_SIZE
        {
            return Err(too_large(at));
        }
        if n < 0 && base.is_zero() {
            return Err(ParseError::new(at.0, at.1, "a negative power of zero"));
        }
        let (mut v, mut b, mut k) = (C::one(), base, k);
        while k > 0 {
            if k & 1 == 1 {
                v = v * b.clone();
            }
            k >>= 1;
            if k > 0 {
                b = b.clone() * b;
            }
        }
        Ok(if n < 0 { v.inv() } else { v })
    }
}

/// The signals of `e` with their indices and spans, in the order they
/// are written.
fn signals_of(e: &Expr) -> Vec<(String, i64, usize, usize)> {
    let mut out = Vec::new();
    let mut stack = vec![e];
    while let Some(e) = stack.pop() {
        match &e.kind {
            ExprKind::Signal(n, j) => out.push((n.clone(), *j, e.start, e.end)),
            ExprKind::Add(a, b)
            | ExprKind::Sub(a, b)
            | ExprKind::Mul(a, b)
            | ExprKind::Div(a, b) => {
                stack.push(a);
                stack.push(b);
            }
            ExprKind::Neg(a) | ExprKind::Pow(a, _) | ExprKind::Call(_, a) => stack.push(a),
            ExprKind::Num(_) | ExprKind::Var | ExprKind::Param(_) => {}
        }
    }
    out.sort_by_key(|s| s.2);
    out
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
    let names: Vec<String> = params.iter().map(|p| (*p).to_string()).collect();
    let eq = parse_equation(input, &names, &mode)?;
    let len = input.len();
    let ev = Eval { param, size };
    let lhs = ev.lin(&eq.lhs)?;
    let rhs = ev.lin(&eq.rhs)?;
    let mut spans = signals_of(&eq.lhs);
    let first = spans.first().map(|s| s.0.clone()).ok_or_else(|| {
        ParseError::new(0, eq.eq.0, "expected the output signal on the left-hand side")
    })?;
    spans.extend(signals_of(&eq.rhs));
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
    /// assert_eq!(d.to_string(), "y(k) = a y(k-1) + K u(k-1)");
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

    /// `[x0, x1, …]` without its trailing zeros (a printed equation
    /// shows no zero terms, so its order is that of its last non-zero
    /// coefficient).
    fn trimmed<C: FieldCoeff>(v: &[C]) -> Vec<C> {
        let n = v.iter().rposition(|c| !c.is_zero()).map_or(0, |i| i + 1);
        v[..n].to_vec()
    }

    /// The signal names printed and read back: plain, Greek, subscripted,
    /// LaTeX, and `e`, which is also the number of `e^x`.
    const NAMES: [(&str, &str); 4] = [("y", "u"), ("θ", "i_a"), ("\\theta", "v"), ("ω_m", "e")];

    fn q(n: i64, d: i64) -> Q {
        Q::new(n.into(), d.into())
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(128))]

        /// Random exact equations `y(k) + a1 y(k-1) + … = b0 u(k) + …`,
        /// printed by `Display` (input factored or not) and parsed back,
        /// give the generated coefficients (the expected values are the
        /// generator's own; no arithmetic stands between them).
        #[test]
        fn printed_equations_read_back(
            a in proptest::collection::vec((-20i64..=20, 1i64..=12), 0..=4),
            b in proptest::collection::vec((-20i64..=20, 1i64..=12), 1..=5),
            names in 0usize..NAMES.len(),
            factor in proptest::bool::ANY,
        ) {
            proptest::prop_assume!(b.iter().any(|c| c.0 != 0));
            let n = a.len().max(b.len() - 1);
            let mut av: Vec<Q> = std::iter::once(q(1, 1)).chain(a.iter().map(|c| q(c.0, c.1))).collect();
            let mut bv: Vec<Q> = b.iter().map(|c| q(c.0, c.1)).collect();
            av.resize(n + 1, q(0, 1));
            bv.resize(n + 1, q(0, 1));
            let (o, i) = NAMES[names];
            let d = DiffEq { a: av.clone(), b: bv.clone(), output: o.into(), input: i.into(), factor_input: factor, digits: None };
            let text = d.to_string();
            let back = DiffEq::parse(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
            proptest::prop_assert_eq!(back.names(), (o, i), "{}", text);
            proptest::prop_assert_eq!(trimmed(back.output_coeffs()), trimmed(&av), "{}", text);
            proptest::prop_assert_eq!(trimmed(back.input_coeffs()), trimmed(&bv), "{}", text);
        }

        /// The same with coefficients in the parameters `K` and `J`
        /// (`(p + q K)/(r + s J)`), read by [`DiffEq::parse_with_params`].
        #[test]
        fn printed_symbolic_equations_read_back(
            a in proptest::collection::vec((-5i64..=5, -3i64..=3, 1i64..=4, 0i64..=2), 0..=3),
            b in proptest::collection::vec((-5i64..=5, -3i64..=3, 1i64..=4, 0i64..=2), 1..=3),
            factor in proptest::bool::ANY,
        ) {
            let c = |(p, k, r, j): &(i64, i64, i64, i64)| {
                let num = RatFn::constant(q(*p, 1)) + RatFn::constant(q(*k, 1)) * RatFn::symbol("K");
                let den = RatFn::constant(q(*r, 1)) + RatFn::constant(q(*j, 1)) * RatFn::symbol("J");
                num.checked_div(&den).unwrap()
            };
            let bs: Vec<RatFn> = b.iter().map(c).collect();
            proptest::prop_assume!(bs.iter().any(|x| !x.is_zero()));
            let n = a.len().max(b.len() - 1);
            let mut av: Vec<RatFn> = std::iter::once(RatFn::one_value()).chain(a.iter().map(c)).collect();
            let mut bv = bs;
            av.resize(n + 1, RatFn::zero_value());
            bv.resize(n + 1, RatFn::zero_value());
            let d = DiffEq { a: av.clone(), b: bv.clone(), output: "y".into(), input: "u".into(), factor_input: factor, digits: None };
            let text = d.to_string();
            let back = DiffEq::parse_with_params(&text, &["K", "J"])
                .unwrap_or_else(|e| panic!("{text}: {e}"));
            proptest::prop_assert_eq!(trimmed(back.output_coeffs()), trimmed(&av), "{}", text);
            proptest::prop_assert_eq!(trimmed(back.input_coeffs()), trimmed(&bv), "{}", text);
        }
    }

    #[test]
    fn functions_and_powers_come_from_the_expression_language() {
        // exp(-a T) with a, T declared stays an exact atom: y(k) = e^{-aT} y(k-1) + u(k-1)
        // is 1/(z - exp(-a T)) (the pole of a sampled first-order lag, by hand).
        let d = DiffEq::parse_with_params("y(k) = e^{-a T} y(k-1) + u(k-1)", &["a", "T"]).unwrap();
        assert_eq!(d.to_string(), "y(k) = exp(-T a) y(k-1) + u(k-1)");
        assert_eq!(
            DiffEq::parse_with_params("y(k) = exp(-a T) y(k-1) + u(k-1)", &["a", "T"]).unwrap(),
            d
        );
        // Over Q, exp(-1) has no exact value: an error at the call, not a wrong number.
        let e = DiffEq::parse("y(k) = exp(-1) y(k-1) + u(k-1)").unwrap_err();
        let TfError::Parse(p) = &e else { panic!("{e:?}") };
        assert_eq!((p.start, p.end), (7, 14), "{e}");
        assert!(p.message.contains("no exact value"), "{e}");
        // sqrt(9/4) = 3/2 exactly: y(k) = 3/2 u(k-1).
        let d = DiffEq::parse("y(k) = sqrt(9/4) u(k-1)").unwrap();
        assert_eq!(d.input_coeffs(), &[q(0, 1), q(3, 2)]);
        // A power of a signal is not linear; a second '^' is ambiguous.
        let e = DiffEq::parse("y(k) = y(k-1)^2 + u(k)").unwrap_err().to_string();
        assert!(e.contains("a power of a signal"), "{e}");
        let e = DiffEq::parse("y(k) = 2^3^2 u(k)").unwrap_err().to_string();
        assert!(e.contains("second '^'"), "{e}");
        // The missing atom is named with what stands there.
        let e = DiffEq::parse("y(k) + = u(k)").unwrap_err().to_string();
        assert!(
            e.contains("expected a number, a signal such as y(k-1) or y', or a bracket, found '='"),
            "{e}"
        );
    }
}
