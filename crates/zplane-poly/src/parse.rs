//! The expression language of the `zplane` command line, parsed to an
//! expression tree with byte spans, then evaluated over any coefficient field.
//!
//! Grammar (precedence from loosest to tightest):
//!
//! ```text
//! expr    := sign? term (('+' | '-') term)*
//! term    := factor (('*' | '/')? factor)*      implicit product when no operator
//! factor  := '-' factor | '+' factor | power
//! power   := atom ('^' exponent)?               exponent: an integer, optionally signed,
//!                                               optionally in parentheses
//! atom    := number | identifier | '(' expr ')'
//! number  := digits ('.' digits?)? (('e' | 'E') sign? digits)?   exact: 0.368 = 46/125
//! ```
//!
//! `*`, `/` and implicit products share one level and associate to the left,
//! so `3/4z` is `(3/4)·z`; `^` binds tightest, so `2.4z^2` is `2.4·(z^2)` and
//! `-z^2` is `-(z^2)`. One domain variable (`s`, `z` or `w`) may appear;
//! `z^-1` is `1/z`. Other identifiers are parameters and must be declared.

use crate::coeff::{FieldCoeff, Q};
use crate::error::ParseError;
use crate::poly::{Poly, Var};
use num_bigint::BigInt;
use num_traits::Zero;

/// Largest exponent magnitude accepted in a power (`z^10000`) or a literal's
/// decimal exponent; larger ones are rejected as bad input rather than left to
/// exhaust memory.
pub const MAX_EXPONENT: i64 = 10_000;

/// A node of the expression tree, with its byte span in the input.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    /// What the node is.
    pub kind: ExprKind,
    /// Byte offset of the first character.
    pub start: usize,
    /// Byte offset past the last character.
    pub end: usize,
}

/// The kinds of expression node.
#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// An exact numeric literal.
    Num(Q),
    /// The domain variable.
    Var,
    /// A declared parameter, by name.
    Param(String),
    /// A sum.
    Add(Box<Expr>, Box<Expr>),
    /// A difference.
    Sub(Box<Expr>, Box<Expr>),
    /// A product (explicit or implicit).
    Mul(Box<Expr>, Box<Expr>),
    /// A quotient.
    Div(Box<Expr>, Box<Expr>),
    /// A negation.
    Neg(Box<Expr>),
    /// An integer power.
    Pow(Box<Expr>, i64),
}

/// What the parser accepts.
#[derive(Debug, Clone, Default)]
pub struct ParseOptions {
    /// The domain variable, or `None` to accept whichever of `s`, `z`, `w`
    /// appears first (a second, different one is an error).
    pub var: Option<Var>,
    /// The declared parameter names (`K`, `Kp`, …).
    pub params: Vec<String>,
}

/// A parsed expression together with the domain variable it used.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed {
    /// The expression tree.
    pub expr: Expr,
    /// The domain variable that occurred (`None` for a constant expression).
    pub var: Option<Var>,
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(Q),
    Ident(String),
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    LParen,
    RParen,
}

fn tokenize(input: &str) -> Result<Vec<(Tok, usize, usize)>, ParseError> {
    let bytes = input.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let ch = input[i..].chars().next().unwrap_or(' ');
        let start = i;
        if ch.is_whitespace() {
            i += ch.len_utf8();
            continue;
        }
        if ch.is_ascii_digit() || (ch == '.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            let (q, len) = lex_number(&input[i..], i)?;
            i += len;
            out.push((Tok::Num(q), start, i));
            continue;
        }
        if ch.is_alphabetic() || ch == '_' {
            let mut j = i;
            for c in input[i..].chars() {
                if c.is_alphanumeric() || c == '_' {
                    j += c.len_utf8();
                } else {
                    break;
                }
            }
            out.push((Tok::Ident(input[i..j].to_string()), start, j));
            i = j;
            continue;
        }
        let tok = match ch {
            '+' => Tok::Plus,
            '-' | '\u{2212}' => Tok::Minus,
            '*' | '\u{00b7}' | '\u{00d7}' => Tok::Star,
            '/' => Tok::Slash,
            '^' => Tok::Caret,
            '(' | '[' => Tok::LParen,
            ')' | ']' => Tok::RParen,
            _ => {
                return Err(ParseError::new(
                    start,
                    start + ch.len_utf8(),
                    format!(
                        "unexpected character '{ch}'; expected a number, a name, an operator or a parenthesis"
                    ),
                ));
            }
        };
        i += ch.len_utf8();
        out.push((tok, start, i));
    }
    Ok(out)
}

/// Lexes an exact decimal literal at the start of `s`; `base` is its offset.
fn lex_number(s: &str, base: usize) -> Result<(Q, usize), ParseError> {
    let b = s.as_bytes();
    let mut i = 0;
    let mut digits = String::new();
    while i < b.len() && b[i].is_ascii_digit() {
        digits.push(b[i] as char);
        i += 1;
    }
    let mut frac_len: i64 = 0;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            digits.push(b[i] as char);
            frac_len += 1;
            i += 1;
        }
    }
    let mut exp: i64 = 0;
    // An exponent only when 'e' is followed by digits (optionally signed), so
    // that a parameter named `e…` after a number still reads as a product.
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        let mut neg = false;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            neg = b[j] == b'-';
            j += 1;
        }
        if j < b.len() && b[j].is_ascii_digit() {
            let es = j;
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            let text = &s[es..j];
            let v: i64 = text.parse().ok().filter(|v| *v <= MAX_EXPONENT).ok_or_else(|| {
                ParseError::new(
                    base + es,
                    base + j,
                    format!("literal exponent out of range; expected at most {MAX_EXPONENT}"),
                )
            })?;
            exp = if neg { -v } else { v };
            i = j;
        }
    }
    let mant: BigInt = digits.parse().unwrap_or_else(|_| BigInt::zero());
    let e = exp - frac_len;
    let ten = BigInt::from(10);
    let q = if e >= 0 {
        Q::from_integer(mant * ten.pow(e as u32))
    } else {
        Q::new(mant, ten.pow((-e) as u32))
    };
    Ok((q, i))
}

struct Parser<'a> {
    toks: Vec<(Tok, usize, usize)>,
    pos: usize,
    len: usize,
    opts: &'a ParseOptions,
    var: Option<(Var, usize)>,
}

fn var_of(name: &str) -> Option<Var> {
    match name {
        "s" => Some(Var::S),
        "z" => Some(Var::Z),
        "w" => Some(Var::W),
        _ => None,
    }
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.0)
    }
    fn here(&self) -> (usize, usize) {
        self.toks.get(self.pos).map_or((self.len, self.len), |t| (t.1, t.2))
    }
    fn err_here(&self, msg: &str) -> ParseError {
        let (s, e) = self.here();
        let found = match self.toks.get(self.pos) {
            None => "end of input".to_string(),
            Some((t, ..)) => describe(t).to_string(),
        };
        ParseError::new(s, e, format!("{msg}, found {found}"))
    }

    fn expr(&mut self) -> Result<Expr, ParseError> {
        let mut lhs = self.term()?;
        while let Some(t) = self.peek() {
            let add = match t {
                Tok::Plus => true,
                Tok::Minus => false,
                _ => break,
            };
            self.pos += 1;
            let rhs = self.term()?;
            let (start, end) = (lhs.start, rhs.end);
            let kind = if add {
                ExprKind::Add(Box::new(lhs), Box::new(rhs))
            } else {
                ExprKind::Sub(Box::new(lhs), Box::new(rhs))
            };
            lhs = Expr { kind, start, end };
        }
        Ok(lhs)
    }

    fn term(&mut self) -> Result<Expr, ParseError> {
        let mut lhs = self.factor()?;
        loop {
            let div = match self.peek() {
                Some(Tok::Star) => {
                    self.pos += 1;
                    false
                }
                Some(Tok::Slash) => {
                    self.pos += 1;
                    true
                }
                Some(Tok::Num(_) | Tok::Ident(_) | Tok::LParen) => false,
                _ => break,
            };
            let rhs = self.factor()?;
            let (start, end) = (lhs.start, rhs.end);
            let kind = if div {
                ExprKind::Div(Box::new(lhs), Box::new(rhs))
            } else {
                ExprKind::Mul(Box::new(lhs), Box::new(rhs))
            };
            lhs = Expr { kind, start, end };
        }
        Ok(lhs)
    }

    fn factor(&mut self) -> Result<Expr, ParseError> {
        match self.peek() {
            Some(Tok::Minus) => {
                let start = self.here().0;
                self.pos += 1;
                let inner = self.factor()?;
                let end = inner.end;
                Ok(Expr { kind: ExprKind::Neg(Box::new(inner)), start, end })
            }
            Some(Tok::Plus) => {
                self.pos += 1;
                self.factor()
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Expr, ParseError> {
        let base = self.atom()?;
        if self.peek() != Some(&Tok::Caret) {
            return Ok(base);
        }
        self.pos += 1;
        let (n, end) = self.exponent()?;
        if self.peek() == Some(&Tok::Caret) {
            return Err(self.err_here("a second '^' is ambiguous; use parentheses"));
        }
        let start = base.start;
        Ok(Expr { kind: ExprKind::Pow(Box::new(base), n), start, end })
    }

    fn exponent(&mut self) -> Result<(i64, usize), ParseError> {
        let paren = self.peek() == Some(&Tok::LParen);
        if paren {
            self.pos += 1;
        }
        let mut neg = false;
        match self.peek() {
            Some(Tok::Minus) => {
                neg = true;
                self.pos += 1;
            }
            Some(Tok::Plus) => self.pos += 1,
            _ => {}
        }
        let (s, e) = self.here();
        let n = match self.peek() {
            Some(Tok::Num(q)) => {
                if !q.is_integer() {
                    return Err(ParseError::new(s, e, "expected an integer exponent"));
                }
                let v = q.to_integer();
                let bound = BigInt::from(MAX_EXPONENT);
                if v > bound {
                    return Err(ParseError::new(
                        s,
                        e,
                        format!("exponent too large; expected at most {MAX_EXPONENT}"),
                    ));
                }
                let v: i64 = v.to_string().parse().unwrap_or(0);
                self.pos += 1;
                if neg { -v } else { v }
            }
            _ => return Err(self.err_here("expected an integer exponent")),
        };
        let mut end = e;
        if paren {
            if self.peek() != Some(&Tok::RParen) {
                return Err(self.err_here("expected ')'"));
            }
            end = self.here().1;
            self.pos += 1;
        }
        Ok((n, end))
    }

    fn atom(&mut self) -> Result<Expr, ParseError> {
        let (start, end) = self.here();
        match self.peek().cloned() {
            Some(Tok::Num(q)) => {
                self.pos += 1;
                Ok(Expr { kind: ExprKind::Num(q), start, end })
            }
            Some(Tok::Ident(name)) => {
                self.pos += 1;
                if self.opts.params.contains(&name) {
                    return Ok(Expr { kind: ExprKind::Param(name), start, end });
                }
                if let Some(v) = var_of(&name) {
                    if let Some(want) = self.opts.var {
                        let want = if want == Var::ZInv { Var::Z } else { want };
                        if want != v {
                            return Err(ParseError::new(
                                start,
                                end,
                                format!("expected the variable {}, found {name}", want.name()),
                            ));
                        }
                    }
                    match self.var {
                        Some((seen, at)) if seen != v => {
                            return Err(ParseError::new(
                                start,
                                end,
                                format!(
                                    "a second variable {name}; the expression already uses {} (at byte {at}) and one domain variable is allowed",
                                    seen.name()
                                ),
                            ));
                        }
                        None => self.var = Some((v, start)),
                        _ => {}
                    }
                    return Ok(Expr { kind: ExprKind::Var, start, end });
                }
                let hint = if self.opts.params.is_empty() {
                    "declare it with --param".to_string()
                } else {
                    format!("declared parameters are {}", self.opts.params.join(", "))
                };
                Err(ParseError::new(
                    start,
                    end,
                    format!(
                        "unknown name '{name}'; expected the variable s, z or w or a declared parameter ({hint})"
                    ),
                ))
            }
            Some(Tok::LParen) => {
                self.pos += 1;
                let inner = self.expr()?;
                if self.peek() != Some(&Tok::RParen) {
                    return Err(
                        self.err_here(&format!("expected ')' to close the '(' at byte {start}"))
                    );
                }
                let end = self.here().1;
                self.pos += 1;
                Ok(Expr { kind: inner.kind, start, end })
            }
            _ => Err(self.err_here("expected a number, a name or '('")),
        }
    }
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Num(_) => "a number".into(),
        Tok::Ident(n) => format!("'{n}'"),
        Tok::Plus => "'+'".into(),
        Tok::Minus => "'-'".into(),
        Tok::Star => "'*'".into(),
        Tok::Slash => "'/'".into(),
        Tok::Caret => "'^'".into(),
        Tok::LParen => "'('".into(),
        Tok::RParen => "')'".into(),
    }
}

/// Parses an expression of the command-line language.
///
/// # Errors
/// A [`ParseError`] with the byte span and what was expected there: empty
/// input, unbalanced parentheses, an unknown name, a second variable, a
/// non-integer or oversized exponent.
///
/// # Examples
/// ```
/// use zplane_poly::parse::{parse_expr, ParseOptions};
/// let p = parse_expr("2.4z^2 + 3/4z", &ParseOptions::default()).unwrap();
/// assert_eq!(p.var, Some(zplane_poly::Var::Z));
/// let e = parse_expr("(z - 1", &ParseOptions::default()).unwrap_err();
/// assert_eq!(e.start, 6);
/// ```
pub fn parse_expr(input: &str, opts: &ParseOptions) -> Result<Parsed, ParseError> {
    let toks = tokenize(input)?;
    if toks.is_empty() {
        return Err(ParseError::new(0, input.len(), "empty input; expected an expression"));
    }
    let mut p = Parser { toks, pos: 0, len: input.len(), opts, var: None };
    let expr = p.expr()?;
    if p.pos < p.toks.len() {
        let msg = if p.peek() == Some(&Tok::RParen) {
            "unbalanced ')'; expected an operator or the end of input"
        } else {
            "expected an operator or the end of input"
        };
        return Err(p.err_here(msg));
    }
    Ok(Parsed { expr, var: p.var.map(|v| v.0) })
}

/// A ratio of two polynomials in the domain variable, as an expression
/// evaluates to (not reduced: that is the caller's choice).
#[derive(Clone, PartialEq)]
pub struct Ratio<C> {
    /// Numerator.
    pub num: Poly<C>,
    /// Denominator (never the zero polynomial).
    pub den: Poly<C>,
}

impl<C: crate::coeff::Coeff> std::fmt::Debug for Ratio<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "({:?}) / ({:?})", self.num, self.den)
    }
}

impl Expr {
    /// Evaluates to a ratio of polynomials over the field `C`; `lit` maps a
    /// literal into `C` and `param` a parameter name.
    ///
    /// # Errors
    /// A [`ParseError`] spanning the divisor when it is the zero polynomial, or
    /// spanning a parameter that `param` rejects.
    pub fn eval_ratio<C: FieldCoeff>(
        &self,
        lit: &dyn Fn(&Q) -> C,
        param: &dyn Fn(&str) -> Option<C>,
    ) -> Result<Ratio<C>, ParseError> {
        let one = || Poly::<C>::one();
        let r = |num: Poly<C>, den: Poly<C>| Ratio { num, den };
        Ok(match &self.kind {
            ExprKind::Num(q) => r(Poly::constant(lit(q)), one()),
            ExprKind::Var => r(Poly::x(), one()),
            ExprKind::Param(name) => {
                let v = param(name).ok_or_else(|| {
                    ParseError::new(
                        self.start,
                        self.end,
                        format!("no value for parameter '{name}'"),
                    )
                })?;
                r(Poly::constant(v), one())
            }
            ExprKind::Add(a, b) | ExprKind::Sub(a, b) => {
                let (x, y) = (a.eval_ratio(lit, param)?, b.eval_ratio(lit, param)?);
                let add = matches!(self.kind, ExprKind::Add(..));
                // a/b ± c/d: keep a common denominator when the two agree.
                if x.den == y.den {
                    let num = if add { &x.num + &y.num } else { &x.num - &y.num };
                    r(num, x.den)
                } else {
                    let (p, q) = (&x.num * &y.den, &y.num * &x.den);
                    r(if add { p + q } else { p - q }, &x.den * &y.den)
                }
            }
            ExprKind::Mul(a, b) => {
                let (x, y) = (a.eval_ratio(lit, param)?, b.eval_ratio(lit, param)?);
                r(&x.num * &y.num, &x.den * &y.den)
            }
            ExprKind::Div(a, b) => {
                let (x, y) = (a.eval_ratio(lit, param)?, b.eval_ratio(lit, param)?);
                if y.num.is_zero() {
                    return Err(ParseError::new(
                        b.start,
                        b.end,
                        "division by an expression that is identically zero",
                    ));
                }
                r(&x.num * &y.den, &x.den * &y.num)
            }
            ExprKind::Neg(a) => {
                let x = a.eval_ratio(lit, param)?;
                r(-x.num, x.den)
            }
            ExprKind::Pow(a, n) => {
                let x = a.eval_ratio(lit, param)?;
                let k = n.unsigned_abs() as u32;
                if *n >= 0 {
                    r(x.num.pow(k), x.den.pow(k))
                } else {
                    if x.num.is_zero() {
                        return Err(ParseError::new(
                            self.start,
                            self.end,
                            "a negative power of an expression that is identically zero",
                        ));
                    }
                    r(x.den.pow(k), x.num.pow(k))
                }
            }
        })
    }
}

/// Parses and evaluates an exact ratio of polynomials with no parameters.
///
/// # Errors
/// Any [`ParseError`] of [`parse_expr`] or of evaluation.
///
/// # Examples
/// ```
/// use zplane_poly::parse::parse_ratio_q;
/// let (r, var) = parse_ratio_q("0.368/(z - 0.5)").unwrap();
/// assert_eq!(r.num.to_string(), "0.368");
/// assert_eq!(var, Some(zplane_poly::Var::Z));
/// ```
pub fn parse_ratio_q(input: &str) -> Result<(Ratio<Q>, Option<Var>), ParseError> {
    let parsed = parse_expr(input, &ParseOptions::default())?;
    let ratio = parsed.expr.eval_ratio(&|q| q.clone(), &|_| None)?;
    Ok((ratio, parsed.var))
}

/// Turns a ratio that is a polynomial in the variable, or in its inverse, into
/// a polynomial: `num / c` when the denominator is a constant `c`, or a
/// polynomial in `z^-1` (variable [`Var::ZInv`]) when the denominator is
/// `c z^m` and the numerator has degree at most `m`.
///
/// # Errors
/// A [`ParseError`] over the whole input when it is not such a polynomial.
pub fn ratio_to_poly<C: FieldCoeff>(
    r: Ratio<C>,
    var: Option<Var>,
    len: usize,
) -> Result<Poly<C>, ParseError> {
    let var = var.unwrap_or(Var::Z);
    if r.den.degree() == Some(0) {
        let inv = r.den.leading_coeff().inv();
        return Ok(r.num.scale(&inv).with_var(var));
    }
    let m = r.den.degree().unwrap_or(0);
    let is_monomial = r.den.valuation() == m;
    if is_monomial && r.num.degree().unwrap_or(0) <= m && var == Var::Z {
        let inv = r.den.leading_coeff().inv();
        // num(z) / z^m = Σ a_k z^(k-m): the coefficient of z^-(m-k) is a_k.
        let mut c = vec![C::zero(); m + 1];
        for (k, a) in r.num.coeffs().iter().enumerate() {
            c[m - k] = a.clone() * inv.clone();
        }
        return Ok(Poly::from_ascending(c).with_var(Var::ZInv));
    }
    Err(ParseError::new(
        0,
        len,
        "expected a polynomial, found a ratio with a non-constant denominator",
    ))
}

impl std::str::FromStr for Poly<Q> {
    type Err = ParseError;
    /// Parses an exact polynomial (`z^3 - 2.4z^2 + z - 0.4`), or a polynomial
    /// in `z^-1` (`1 - 3/4z^-1 + 1/8z^-2`).
    fn from_str(s: &str) -> Result<Self, ParseError> {
        let (r, var) = parse_ratio_q(s)?;
        ratio_to_poly(r, var, s.len())
    }
}

impl std::str::FromStr for Poly<f64> {
    type Err = ParseError;
    /// Parses exactly, then rounds each coefficient to the nearest `f64`.
    fn from_str(s: &str) -> Result<Self, ParseError> {
        let p: Poly<Q> = s.parse()?;
        Ok(p.map(crate::coeff::q_to_f64))
    }
}
