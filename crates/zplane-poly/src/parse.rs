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
//! atom    := number | identifier | '(' expr ')' | call | 'e' '^' sign? atom
//! call    := ('exp' | 'sin' | 'cos' | 'ln' | 'sqrt') '(' expr ')'
//! number  := digits ('.' digits?)? (('e' | 'E') sign? digits)?   exact: 0.368 = 46/125
//! ```
//!
//! `[ ]` and `{ }` group like `( )`. A function's argument holds numbers and
//! parameters, never the domain variable. `e^{-a T}` and `e^(aT)` are
//! `exp(-a T)` and `exp(a T)` (the exponent of `e` is one atom, so `e^-2T`
//! is `exp(-2)·T`), unless `e` is a declared parameter. A name that is not
//! declared but is a concatenation of declared names is their product
//! (`aT` is `a·T` when `a` and `T` are declared and `aT` is not). What a call
//! evaluates to is the coefficient kind's ([`Coeff::apply_function`](crate::coeff::Coeff::apply_function)): an
//! atom for symbolic coefficients (`exp(-1)` stays exact), exact values only
//! for rationals (`sqrt(9/4) = 3/2`; `exp(-1)` is then an error), the
//! rounded value for floats.
//!
//! `*`, `/` and implicit products share one level and associate to the left,
//! so `3/4z` is `(3/4)·z`; `^` binds tightest, so `2.4z^2` is `2.4·(z^2)` and
//! `-z^2` is `-(z^2)`. One domain variable (`s`, `z` or `w`) may appear;
//! `z^-1` is `1/z`. Other identifiers are parameters and must be declared.
//!
//! Every input is bounded: at most [`MAX_DEPTH`] levels of parentheses and
//! signs, exponents up to [`MAX_EXPONENT`], literals of up to
//! [`MAX_LITERAL_DIGITS`] digits, and a degree after expansion of at most
//! [`MAX_DEGREE`] (checked on a bound before anything is expanded). Each limit
//! gives a [`ParseError`] that names it. Sums and products of any length are
//! read and evaluated without recursion, and a sum of terms `c z^k` is
//! collected into one coefficient vector, so reading is linear in the input.

use crate::coeff::{FUNCTIONS, FieldCoeff, Q};
use crate::error::ParseError;
use crate::expr::{Digits, NumFormat, SciStyle, format_real};
use crate::poly::{Poly, Var};
use num_bigint::BigInt;
use num_traits::Zero;

/// Largest exponent magnitude accepted in a power (`z^10000`) or a literal's
/// decimal exponent; larger ones are rejected as bad input rather than left to
/// exhaust memory.
///
/// ```
/// use zplane_poly::parse::{MAX_EXPONENT, parse_ratio_q};
/// assert!(parse_ratio_q(&format!("z^{MAX_EXPONENT}")).is_ok());
/// // The literal 2e10001: its exponent (bytes 2..7) is over the limit.
/// let e = parse_ratio_q(&format!("2e{}", MAX_EXPONENT + 1)).unwrap_err();
/// assert_eq!((e.start, e.end), (2, 7));
/// assert!(e.message.contains(&format!("expected at most {MAX_EXPONENT}")), "{}", e.message);
/// ```
pub const MAX_EXPONENT: i64 = 10_000;

/// Deepest nesting accepted: parentheses (and brackets) and prefix signs
/// together, as in `((z))` (2) or `--z` (2). Deeper input is rejected with
/// the position of the first level past the limit, so that no input can
/// exhaust the stack (sums and products of any length are not nesting:
/// they are read and evaluated iteratively). CPython's parser has the same
/// limit of 200 nested parentheses.
///
/// ```
/// use zplane_poly::parse::{parse_ratio_q, MAX_DEPTH};
/// let ok = format!("{}z{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
/// assert!(parse_ratio_q(&ok).is_ok());
/// let deep = format!("{}z{}", "(".repeat(MAX_DEPTH + 1), ")".repeat(MAX_DEPTH + 1));
/// assert!(parse_ratio_q(&deep).unwrap_err().message.contains("nesting limit"));
/// ```
pub const MAX_DEPTH: usize = 200;

/// Largest degree an expression may reach after expansion, in its numerator
/// or its denominator (`z^10000` is accepted, `(z^100)^101` is not). It is
/// checked on an upper bound computed while parsing, before any polynomial is
/// built, so nested powers such as `(z^10000)^10000` cannot exhaust memory:
/// a product adds the degrees of its factors, a power multiplies them, a sum
/// of ratios adds their denominators' degrees (equal denominators are kept
/// once by evaluation, so the bound can exceed the true degree there).
///
/// ```
/// use zplane_poly::parse::parse_ratio_q;
/// assert!(parse_ratio_q("(z^100)^100").is_ok());
/// let e = parse_ratio_q("(z^10000)^10000").unwrap_err();
/// assert!(e.message.contains("degree limit of 10000"));
/// ```
pub const MAX_DEGREE: u64 = 10_000;

/// Largest estimated cost of expanding an expression exactly, in
/// coefficient operations weighted by their size in 64-bit words. Products
/// and powers of polynomials with several terms cost the product of their
/// term counts, and exact coefficients grow with every power: `(z + 1)^500`
/// (about 4·10^6) is accepted, `(z + 1)^1500` (about 10^8, minutes of exact
/// arithmetic) is not. Powers and products of monomials (`z^10000`,
/// `3/4 z^2`) cost almost nothing. The estimate is computed while parsing,
/// before anything is expanded; it is an estimate (of the order of the work),
/// not a bound.
///
/// ```
/// use zplane_poly::parse::parse_ratio_q;
/// assert!(parse_ratio_q("(z + 1)^300").is_ok());
/// assert!(parse_ratio_q("(z + 1)^1500").unwrap_err().message.contains("work limit"));
/// ```
pub const MAX_EXPANSION_WORK: u64 = 20_000_000;

/// Most digits accepted in one numeric literal (mantissa digits, before and
/// after the point together). Ten thousand digits of input are ~33,000 bits
/// of exact rational; every later step (gcd, roots, printing) is paid on
/// them, so longer literals are rejected as bad input.
///
/// ```
/// use zplane_poly::parse::{parse_ratio_q, MAX_LITERAL_DIGITS};
/// let long = format!("0.{}", "3".repeat(MAX_LITERAL_DIGITS));
/// assert!(parse_ratio_q(&long).unwrap_err().message.contains("limit is 1000 digits"));
/// ```
pub const MAX_LITERAL_DIGITS: usize = 1_000;

/// A node of the expression tree, with its byte span in the input.
///
/// ```
/// use zplane_poly::parse::{ExprKind, ParseOptions, parse_expr};
/// // `2z - 1`: a difference over the whole input, bytes 0..6.
/// let p = parse_expr("2z - 1", &ParseOptions::default()).unwrap();
/// assert!(matches!(p.expr.kind, ExprKind::Sub(..)));
/// assert_eq!((p.expr.start, p.expr.end), (0, 6));
/// ```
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
///
/// ```
/// use zplane_poly::parse::{ExprKind, ParseOptions, parse_expr};
/// let opts = ParseOptions { params: vec!["K".into()], ..Default::default() };
/// let p = parse_expr("K z^2", &opts).unwrap();
/// let ExprKind::Mul(k, pow) = &p.expr.kind else { panic!("{:?}", p.expr.kind) };
/// assert_eq!(k.kind, ExprKind::Param("K".into()));
/// let ExprKind::Pow(base, 2) = &pow.kind else { panic!("{:?}", pow.kind) };
/// assert_eq!(base.kind, ExprKind::Var);
/// ```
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
    /// A function of the language applied to an argument free of the
    /// domain variable (`exp(-a T)`; `e^x` is `exp(x)`).
    Call(String, Box<Expr>),
    /// A signal of an equation ([`parse_equation`]) with its index: the
    /// shift `j` of `y(k + j)`, or the order of a derivative.
    Signal(String, i64),
}

/// What the parser accepts.
///
/// ```
/// use zplane_poly::parse::{ParseOptions, parse_expr};
/// use zplane_poly::Var;
/// let opts = ParseOptions { var: Some(Var::S), params: vec!["K".into()] };
/// assert!(parse_expr("K/(s + 1)", &opts).is_ok());
/// // Another variable, or a name that is not declared, is an error.
/// assert!(parse_expr("z + 1", &opts).is_err());
/// let e = parse_expr("Kp s", &opts).unwrap_err();
/// assert!(e.message.contains("declared parameters are K"), "{}", e.message);
/// ```
#[derive(Debug, Clone, Default)]
pub struct ParseOptions {
    /// The domain variable, or `None` to accept whichever of `s`, `z`, `w`
    /// appears first (a second, different one is an error).
    pub var: Option<Var>,
    /// The declared parameter names (`K`, `Kp`, …).
    pub params: Vec<String>,
}

/// A parsed expression together with the domain variable it used.
///
/// ```
/// use zplane_poly::parse::{ParseOptions, parse_expr};
/// use zplane_poly::Var;
/// let opts = ParseOptions::default();
/// assert_eq!(parse_expr("w^2 + 1", &opts).unwrap().var, Some(Var::W));
/// assert_eq!(parse_expr("1/2 + 3", &opts).unwrap().var, None);
/// ```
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
    Signal(String, i64),
    Eq,
}

/// What a [`SignalSyntax`] read at a position.
///
/// # Examples
/// A syntax whose signals are `$name`, and which hands `K` to the
/// expression language as a name:
/// ```
/// use zplane_poly::parse::{parse_equation, ExprKind, Lexed, SignalSyntax};
/// use zplane_poly::ParseError;
/// struct Dollar;
/// impl SignalSyntax for Dollar {
///     fn lex(&self, input: &str, at: usize, _: &[String]) -> Option<Result<Lexed, ParseError>> {
///         if input[at..].starts_with('K') {
///             return Some(Ok(Lexed::Name(at + 1)));
///         }
///         let rest = input[at..].strip_prefix('$')?;
///         let n = rest.find(|c: char| !c.is_alphanumeric()).unwrap_or(rest.len());
///         Some(Ok(Lexed::Signal { name: rest[..n].to_string(), index: 1, end: at + 1 + n }))
///     }
///     fn atoms(&self) -> &str {
///         "a number or a signal"
///     }
/// }
/// let e = parse_equation("$y = K $u", &["K".to_string()], &Dollar).unwrap();
/// let ExprKind::Mul(k, u) = &e.rhs.kind else { panic!() };
/// assert_eq!((&k.kind, &u.kind), (&ExprKind::Param("K".into()), &ExprKind::Signal("u".into(), 1)));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Lexed {
    /// A name of the expression language (a declared parameter, a function
    /// such as `exp`, the `e` of `e^x`) ending at this byte.
    Name(usize),
    /// A signal with its index, ending at byte `end`.
    Signal {
        /// The signal's name (`y`, `θ`, `i_a`).
        name: String,
        /// The shift of `y(k + j)` or the order of a derivative.
        index: i64,
        /// Byte offset past the signal.
        end: usize,
    },
}

/// The signals of a language built on the expression language: the
/// difference equations' `y(k-1)`, the differential equations' `y''` and
/// `dy/dt`. [`parse_equation`] asks it first at every token that is not
/// blank or a number; everything else (numbers, parameters, functions,
/// operators, brackets, powers, implicit products, the limits and the
/// error positions) is the expression language's.
///
/// # Examples
/// Signals written `@name`, index 0:
/// ```
/// use zplane_poly::parse::{parse_equation, ExprKind, Lexed, SignalSyntax};
/// use zplane_poly::ParseError;
/// struct At;
/// impl SignalSyntax for At {
///     fn lex(&self, input: &str, at: usize, _: &[String]) -> Option<Result<Lexed, ParseError>> {
///         let rest = input[at..].strip_prefix('@')?;
///         let n = rest.find(|c: char| !c.is_alphanumeric()).unwrap_or(rest.len());
///         Some(Ok(Lexed::Signal { name: rest[..n].to_string(), index: 0, end: at + 1 + n }))
///     }
///     fn atoms(&self) -> &str {
///         "a number, a signal such as @y, or a bracket"
///     }
/// }
/// let e = parse_equation("2 @y = @u", &[], &At).unwrap();
/// assert!(matches!(e.rhs.kind, ExprKind::Signal(ref n, 0) if n == "u"));
/// let err = parse_equation("2 @y = *", &[], &At).unwrap_err();
/// assert_eq!(err.message, "expected a number, a signal such as @y, or a bracket, found '*'");
/// ```
pub trait SignalSyntax {
    /// Reads the token at byte `at` of `input` (not blank, not the start
    /// of a number): a signal, a name of the expression language, or
    /// `None` to let the expression language read it; an error with its
    /// span when the text there is a malformed signal. `params` are the
    /// declared parameters.
    ///
    /// # Examples
    /// Signals written `@name`; a bare `@` is a malformed signal:
    /// ```
    /// use zplane_poly::parse::{Lexed, SignalSyntax};
    /// use zplane_poly::ParseError;
    /// struct At;
    /// impl SignalSyntax for At {
    ///     fn lex(&self, input: &str, at: usize, _: &[String]) -> Option<Result<Lexed, ParseError>> {
    ///         let rest = input[at..].strip_prefix('@')?;
    ///         let n = rest.find(|c: char| !c.is_alphanumeric()).unwrap_or(rest.len());
    ///         if n == 0 {
    ///             return Some(Err(ParseError::new(at, at + 1, "expected a signal name after '@'")));
    ///         }
    ///         Some(Ok(Lexed::Signal { name: rest[..n].to_string(), index: 0, end: at + 1 + n }))
    ///     }
    ///     fn atoms(&self) -> &str {
    ///         "a number, a signal such as @y, or a bracket"
    ///     }
    /// }
    /// let input = "2 @y + K @";
    /// // `@y` spans bytes 2..4.
    /// let y = Lexed::Signal { name: "y".into(), index: 0, end: 4 };
    /// assert_eq!(At.lex(input, 2, &[]), Some(Ok(y)));
    /// // `K` is left to the expression language.
    /// assert_eq!(At.lex(input, 7, &[]), None);
    /// let err = At.lex(input, 9, &[]).unwrap().unwrap_err();
    /// assert_eq!((err.start, err.end), (9, 10));
    /// ```
    fn lex(&self, input: &str, at: usize, params: &[String]) -> Option<Result<Lexed, ParseError>>;

    /// The atoms of the language, for the message where one is expected
    /// (`"a number, a signal such as y(k-1), or a bracket"`).
    ///
    /// # Examples
    /// [`parse_equation`] puts it in the error where an operand is missing:
    /// ```
    /// use zplane_poly::parse::{parse_equation, Lexed, SignalSyntax};
    /// use zplane_poly::ParseError;
    /// struct NoSignals;
    /// impl SignalSyntax for NoSignals {
    ///     fn lex(&self, _: &str, _: usize, _: &[String]) -> Option<Result<Lexed, ParseError>> {
    ///         None
    ///     }
    ///     fn atoms(&self) -> &str {
    ///         "a number or a bracket"
    ///     }
    /// }
    /// let err = parse_equation("1 = 2 +", &[], &NoSignals).unwrap_err();
    /// assert_eq!(err.message, "expected a number or a bracket, found end of input");
    /// assert_eq!((err.start, err.end), (7, 7));
    /// ```
    fn atoms(&self) -> &str;
}

fn tokenize(
    input: &str,
    signals: Option<(&dyn SignalSyntax, &[String])>,
) -> Result<Vec<(Tok, usize, usize)>, ParseError> {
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
        if let Some((syntax, params)) = signals {
            match syntax.lex(input, i, params).transpose()? {
                Some(Lexed::Name(end)) if end > i && input.is_char_boundary(end) => {
                    out.push((Tok::Ident(input[i..end].to_string()), start, end));
                    i = end;
                    continue;
                }
                Some(Lexed::Signal { name, index, end }) if end > i => {
                    out.push((Tok::Signal(name, index), start, end));
                    i = end;
                    continue;
                }
                _ => {}
            }
            if ch == '=' {
                i += 1;
                out.push((Tok::Eq, start, i));
                continue;
            }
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
            '(' | '[' | '{' => Tok::LParen,
            ')' | ']' | '}' => Tok::RParen,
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
    if digits.len() > MAX_LITERAL_DIGITS {
        return Err(ParseError::new(
            base,
            base + i,
            format!(
                "a literal of {} digits; the limit is {MAX_LITERAL_DIGITS} digits per number",
                digits.len()
            ),
        ));
    }
    // `1.2.3` is a mistyped number, not the product 1.2 × .3.
    if b.get(i) == Some(&b'.') {
        return Err(ParseError::new(
            base + i,
            base + i + 1,
            "a second decimal point; expected one '.' per number",
        ));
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
    /// What lies past the last token: the end of input, or the `'='` of an
    /// equation.
    past_end: &'static str,
    /// The signals of an equation ([`parse_equation`]), when there are any.
    signals: Option<&'a dyn SignalSyntax>,
    opts: &'a ParseOptions,
    var: Option<(Var, usize)>,
    /// Current nesting of parentheses and prefix signs.
    depth: usize,
    /// Estimated cost of the expansion so far (see [`MAX_EXPANSION_WORK`]).
    work: u64,
}

/// Upper bounds on the degrees of the numerator and the denominator an
/// expression evaluates to (saturating; checked against [`MAX_DEGREE`]), and
/// whether each is known to be a monomial `c x^k` (evaluation adds ratios
/// over monomial denominators on the larger monomial, so that
/// `1 + a z^-1 + … + b z^-n` keeps the denominator `z^n`).
#[derive(Debug, Clone, Copy)]
struct Deg {
    num: u64,
    den: u64,
    num_mono: bool,
    den_mono: bool,
    /// Estimated number of terms of the larger of numerator and denominator.
    terms: u64,
    /// Estimated size of the coefficients in bits.
    bits: u64,
}

/// `log2(n)` rounded up, at least 0.
fn log2_up(n: u64) -> u64 {
    u64::from(64 - n.saturating_sub(1).leading_zeros())
}

/// Size in 64-bit words of a coefficient of `bits` bits, at least 1.
fn words(bits: u64) -> u64 {
    bits.div_ceil(64).max(1)
}

impl Deg {
    const VAR: Deg = Deg { num: 1, den: 0, num_mono: true, den_mono: true, terms: 1, bits: 1 };

    /// A constant of `bits` bits.
    fn constant(bits: u64) -> Deg {
        Deg { num: 0, den: 0, num_mono: true, den_mono: true, terms: 1, bits: bits.max(1) }
    }

    /// The most terms a result of these degrees can have.
    fn cap(&self, terms: u64) -> u64 {
        terms.min(self.num.max(self.den).saturating_add(1)).max(1)
    }

    /// The estimated cost of a product of `self` and `o`.
    fn mul_work(self, o: Deg) -> u64 {
        self.terms.saturating_mul(o.terms).saturating_mul(words(self.bits.saturating_add(o.bits)))
    }

    fn add(self, o: Deg) -> Deg {
        // a/b ± c/d = (a d ± c b)/(b d), or over the larger of two monomials.
        let den = if self.den_mono && o.den_mono {
            self.den.max(o.den)
        } else {
            self.den.saturating_add(o.den)
        };
        let num = (self.num.saturating_add(den - self.den.min(den)))
            .max(o.num.saturating_add(den - o.den.min(den)));
        let mut d = Deg {
            num,
            den,
            num_mono: false,
            den_mono: self.den_mono && o.den_mono,
            terms: 0,
            bits: self.bits.max(o.bits).saturating_add(1),
        };
        d.terms = d.cap(self.terms.saturating_add(o.terms));
        d
    }
    fn mul(self, o: Deg) -> Deg {
        let mut d = Deg {
            num: self.num.saturating_add(o.num),
            den: self.den.saturating_add(o.den),
            num_mono: self.num_mono && o.num_mono,
            den_mono: self.den_mono && o.den_mono,
            terms: 0,
            bits: self.bits.saturating_add(o.bits).saturating_add(log2_up(self.terms.min(o.terms))),
        };
        d.terms = d.cap(self.terms.saturating_mul(o.terms));
        d
    }
    fn div(self, o: Deg) -> Deg {
        let mut d = self.mul(o);
        (d.num, d.den) = (self.num.saturating_add(o.den), self.den.saturating_add(o.num));
        (d.num_mono, d.den_mono) = (self.num_mono && o.den_mono, self.den_mono && o.num_mono);
        d.terms = d.cap(self.terms.saturating_mul(o.terms));
        d
    }
    fn pow(self, n: i64) -> Deg {
        let k = n.unsigned_abs();
        let (a, b, am, bm) = if n >= 0 {
            (self.num, self.den, self.num_mono, self.den_mono)
        } else {
            (self.den, self.num, self.den_mono, self.num_mono)
        };
        let mut d = Deg {
            num: a.saturating_mul(k),
            den: b.saturating_mul(k),
            num_mono: am,
            den_mono: bm,
            terms: 1,
            // The multinomial coefficients add about k log2(terms) bits.
            // (±1)^k stays 1 bit.
            bits: (if self.bits <= 1 { 1 } else { self.bits.saturating_mul(k) })
                .saturating_add(k.saturating_mul(log2_up(self.terms))),
        };
        d.terms = if self.terms <= 1 { 1 } else { d.cap(u64::MAX) };
        d
    }

    /// The estimated cost of raising `self` to the power `n` by squaring: the
    /// last squaring dominates, on operands of half the result's size.
    fn pow_work(self, n: i64) -> u64 {
        if self.terms <= 1 {
            return log2_up(n.unsigned_abs())
                .saturating_mul(words(self.bits.saturating_mul(n.unsigned_abs())));
        }
        let r = self.pow(n);
        r.terms.saturating_mul(r.terms).saturating_mul(words(r.bits)) / 2
    }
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
            None => self.past_end.to_string(),
            Some((t, ..)) => describe(t).to_string(),
        };
        ParseError::new(s, e, format!("{msg}, found {found}"))
    }

    /// Enters one level of nesting at the current token, or refuses past
    /// [`MAX_DEPTH`].
    fn enter(&mut self) -> Result<(), ParseError> {
        if self.depth >= MAX_DEPTH {
            let (s, e) = self.here();
            return Err(ParseError::new(
                s,
                e,
                format!(
                    "nested too deeply: more than {MAX_DEPTH} levels of parentheses and signs (the nesting limit); expected a flatter expression"
                ),
            ));
        }
        self.depth += 1;
        Ok(())
    }

    /// A node with its degree bound, refused when the bound passes
    /// [`MAX_DEGREE`].
    fn node(
        &mut self,
        kind: ExprKind,
        start: usize,
        end: usize,
        d: Deg,
        work: u64,
    ) -> Result<(Expr, Deg), ParseError> {
        let worst = d.num.max(d.den);
        if worst > MAX_DEGREE {
            let shown =
                if worst == u64::MAX { "more than 2^64".to_string() } else { worst.to_string() };
            return Err(ParseError::new(
                start,
                end,
                format!(
                    "the degree after expansion could reach {shown}, above the degree limit of {MAX_DEGREE}; expected a polynomial or ratio of degree at most {MAX_DEGREE}"
                ),
            ));
        }
        self.work = self.work.saturating_add(work);
        // An equation's coefficients are bounded exactly by the caller as
        // they are computed (nothing there is expanded in a variable), so
        // only expressions are held to the estimate.
        if self.signals.is_none() && self.work > MAX_EXPANSION_WORK {
            return Err(ParseError::new(
                start,
                end,
                format!(
                    "expanding this exactly would take about {} coefficient operations, above the work limit of {MAX_EXPANSION_WORK}; expected a smaller power or product",
                    if self.work == u64::MAX {
                        "more than 2^64".to_string()
                    } else {
                        // Two significant digits, always scientific: `2.1e7`.
                        let f = NumFormat {
                            digits: Some(Digits::Significant(2)),
                            sci: SciStyle::Short,
                            fixed: (0, 0),
                            trim_mantissa: false,
                            keep_zeros: false,
                        };
                        format_real(self.work as f64, &f).text(SciStyle::Short)
                    }
                ),
            ));
        }
        Ok((Expr { kind, start, end }, d))
    }

    fn expr(&mut self) -> Result<(Expr, Deg), ParseError> {
        let (mut lhs, mut ld) = self.term()?;
        while let Some(t) = self.peek() {
            let add = match t {
                Tok::Plus => true,
                Tok::Minus => false,
                _ => break,
            };
            self.pos += 1;
            let (rhs, rd) = self.term()?;
            let (start, end) = (lhs.start, rhs.end);
            let kind = if add {
                ExprKind::Add(Box::new(lhs), Box::new(rhs))
            } else {
                ExprKind::Sub(Box::new(lhs), Box::new(rhs))
            };
            // Over monomial denominators a term is added in place; other
            // denominators are cross-multiplied.
            let work = if ld.den_mono && rd.den_mono {
                rd.terms.saturating_mul(words(rd.bits))
            } else {
                ld.mul_work(rd)
            };
            (lhs, ld) = self.node(kind, start, end, ld.add(rd), work)?;
        }
        Ok((lhs, ld))
    }

    fn term(&mut self) -> Result<(Expr, Deg), ParseError> {
        let (mut lhs, mut ld) = self.factor()?;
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
                Some(Tok::Num(_) | Tok::Ident(_) | Tok::LParen | Tok::Signal(..)) => false,
                _ => break,
            };
            let (rhs, rd) = self.factor()?;
            let (start, end) = (lhs.start, rhs.end);
            let work = ld.mul_work(rd);
            let (kind, d) = if div {
                (ExprKind::Div(Box::new(lhs), Box::new(rhs)), ld.div(rd))
            } else {
                (ExprKind::Mul(Box::new(lhs), Box::new(rhs)), ld.mul(rd))
            };
            (lhs, ld) = self.node(kind, start, end, d, work)?;
        }
        Ok((lhs, ld))
    }

    fn factor(&mut self) -> Result<(Expr, Deg), ParseError> {
        match self.peek() {
            Some(Tok::Minus) => {
                let start = self.here().0;
                self.enter()?;
                self.pos += 1;
                let (inner, d) = self.factor()?;
                self.depth -= 1;
                let end = inner.end;
                Ok((Expr { kind: ExprKind::Neg(Box::new(inner)), start, end }, d))
            }
            Some(Tok::Plus) => {
                self.enter()?;
                self.pos += 1;
                let r = self.factor()?;
                self.depth -= 1;
                Ok(r)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<(Expr, Deg), ParseError> {
        let (base, bd) = self.atom()?;
        if self.peek() != Some(&Tok::Caret) {
            return Ok((base, bd));
        }
        self.pos += 1;
        let (n, end) = self.exponent()?;
        if self.peek() == Some(&Tok::Caret) {
            return Err(self.err_here("a second '^' is ambiguous; use parentheses"));
        }
        let start = base.start;
        let work = bd.pow_work(n);
        self.node(ExprKind::Pow(Box::new(base), n), start, end, bd.pow(n), work)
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

    fn atom(&mut self) -> Result<(Expr, Deg), ParseError> {
        let (start, end) = self.here();
        match self.peek().cloned() {
            Some(Tok::Num(q)) => {
                self.pos += 1;
                // 1 bit for ±1, so that its powers stay small.
                let bits = (q.numer().bits() + q.denom().bits()).saturating_sub(1);
                Ok((Expr { kind: ExprKind::Num(q), start, end }, Deg::constant(bits)))
            }
            Some(Tok::Ident(name)) => {
                self.pos += 1;
                if self.opts.params.contains(&name) {
                    return Ok((
                        Expr { kind: ExprKind::Param(name), start, end },
                        Deg::constant(1),
                    ));
                }
                if FUNCTIONS.contains(&name.as_str()) && self.peek() == Some(&Tok::LParen) {
                    return self.call(name, start);
                }
                if name == "e" && self.peek() == Some(&Tok::Caret) {
                    self.pos += 1;
                    return self.e_power(start);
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
                    return Ok((Expr { kind: ExprKind::Var, start, end }, Deg::VAR));
                }
                if let Some(parts) = split_names(&name, &self.opts.params) {
                    // `aT` with a and T declared is the product a·T.
                    let mut at = start;
                    let mut acc: Option<Expr> = None;
                    for p in parts {
                        let e =
                            Expr { kind: ExprKind::Param(p.clone()), start: at, end: at + p.len() };
                        at += p.len();
                        acc = Some(match acc {
                            None => e,
                            Some(a) => {
                                let s0 = a.start;
                                Expr {
                                    kind: ExprKind::Mul(Box::new(a), Box::new(e)),
                                    start: s0,
                                    end: at,
                                }
                            }
                        });
                    }
                    if let Some(e) = acc {
                        return Ok((e, Deg::constant(1)));
                    }
                }
                let hint = if self.opts.params.is_empty() {
                    "declare it as a parameter".to_string()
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
                self.enter()?;
                self.pos += 1;
                let (mut inner, d) = self.expr()?;
                self.depth -= 1;
                if self.peek() != Some(&Tok::RParen) {
                    return Err(
                        self.err_here(&format!("expected ')' to close the '(' at byte {start}"))
                    );
                }
                // The node keeps its kind and takes the span of the parentheses.
                (inner.start, inner.end) = (start, self.here().1);
                self.pos += 1;
                Ok((inner, d))
            }
            Some(Tok::Signal(name, index)) => {
                self.pos += 1;
                Ok((Expr { kind: ExprKind::Signal(name, index), start, end }, Deg::constant(1)))
            }
            _ => {
                let what = self.signals.map_or("a number, a name or '('", |s| s.atoms());
                Err(self.err_here(&format!("expected {what}")))
            }
        }
    }
}

impl Parser<'_> {
    /// `name(expr)`, the name read; the argument must be free of the domain
    /// variable.
    fn call(&mut self, name: String, start: usize) -> Result<(Expr, Deg), ParseError> {
        let (arg, d) = self.atom()?;
        self.function_node(name, arg, d, start)
    }

    /// `e^x` after the `^`: the exponent is one atom, optionally signed.
    fn e_power(&mut self, start: usize) -> Result<(Expr, Deg), ParseError> {
        let neg = match self.peek() {
            Some(Tok::Minus) => {
                self.pos += 1;
                true
            }
            Some(Tok::Plus) => {
                self.pos += 1;
                false
            }
            _ => false,
        };
        let sign_at = self.here().0;
        let (mut arg, d) = self.atom()?;
        if neg {
            let end = arg.end;
            arg = Expr { kind: ExprKind::Neg(Box::new(arg)), start: sign_at, end };
        }
        if self.peek() == Some(&Tok::Caret) {
            return Err(self.err_here("a second '^' after e^x is ambiguous; use parentheses"));
        }
        self.function_node("exp".to_string(), arg, d, start)
    }

    fn function_node(
        &mut self,
        name: String,
        arg: Expr,
        d: Deg,
        start: usize,
    ) -> Result<(Expr, Deg), ParseError> {
        if d.num > 0 || d.den > 0 {
            return Err(ParseError::new(
                arg.start,
                arg.end,
                format!(
                    "the argument of {name}() contains the domain variable; expected numbers and parameters only"
                ),
            ));
        }
        let end = arg.end;
        let work = d.terms.saturating_mul(words(d.bits));
        self.node(ExprKind::Call(name, Box::new(arg)), start, end, Deg::constant(64), work)
    }
}

/// `name` as a concatenation of declared parameter names (`aT` with `a`
/// and `T` declared), when it is one; the longest names are tried first.
fn split_names(name: &str, params: &[String]) -> Option<Vec<String>> {
    if name.is_empty() || params.is_empty() {
        return None;
    }
    let mut sorted: Vec<&String> = params.iter().filter(|p| !p.is_empty()).collect();
    sorted.sort_by_key(|p| std::cmp::Reverse(p.len()));
    // ways[i]: a split of name[i..], found from the end.
    let n = name.len();
    let mut ways: Vec<Option<Vec<String>>> = vec![None; n + 1];
    ways[n] = Some(Vec::new());
    for i in (0..n).rev() {
        if !name.is_char_boundary(i) {
            continue;
        }
        for p in &sorted {
            if name[i..].starts_with(p.as_str()) {
                if let Some(rest) = &ways[i + p.len()] {
                    let mut v = vec![(*p).clone()];
                    v.extend(rest.iter().cloned());
                    ways[i] = Some(v);
                    break;
                }
            }
        }
    }
    ways[0].take().filter(|v| v.len() > 1)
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
        Tok::Signal(n, _) => format!("the signal {n}"),
        Tok::Eq => "'='".into(),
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
    let toks = tokenize(input, None)?;
    if toks.is_empty() {
        return Err(ParseError::new(0, input.len(), "empty input; expected an expression"));
    }
    let (expr, var) = parse_tokens(toks, input.len(), "end of input", opts, None)?;
    Ok(Parsed { expr, var })
}

/// Parses the tokens of one expression; `len` is the byte where they end
/// and `past_end` what lies there.
fn parse_tokens(
    toks: Vec<(Tok, usize, usize)>,
    len: usize,
    past_end: &'static str,
    opts: &ParseOptions,
    signals: Option<&dyn SignalSyntax>,
) -> Result<(Expr, Option<Var>), ParseError> {
    let mut p = Parser { toks, pos: 0, len, past_end, signals, opts, var: None, depth: 0, work: 0 };
    let (expr, _) = p.expr()?;
    if p.pos < p.toks.len() {
        let msg = match (p.peek(), past_end) {
            (Some(Tok::RParen), "end of input") => {
                "unbalanced ')'; expected an operator or the end of input"
            }
            (Some(Tok::RParen), _) => "unbalanced ')'; expected an operator or '='",
            (_, "end of input") => "expected an operator or the end of input",
            _ => "expected an operator or '='",
        };
        return Err(p.err_here(msg));
    }
    Ok((expr, p.var.map(|v| v.0)))
}

/// An equation `lhs = rhs` read by [`parse_equation`].
///
/// # Examples
/// ```
/// use zplane_poly::parse::{parse_equation, ExprKind, Lexed, SignalSyntax};
/// use zplane_poly::ParseError;
/// struct NoSignals;
/// impl SignalSyntax for NoSignals {
///     fn lex(&self, _: &str, _: usize, _: &[String]) -> Option<Result<Lexed, ParseError>> {
///         None
///     }
///     fn atoms(&self) -> &str {
///         "a number"
///     }
/// }
/// let e = parse_equation("1 + 2 = 3", &[], &NoSignals).unwrap();
/// assert_eq!(e.eq, (6, 7));
/// assert_eq!((e.lhs.start, e.lhs.end), (0, 5));
/// assert!(matches!(e.lhs.kind, ExprKind::Add(..)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Equation {
    /// The left-hand side.
    pub lhs: Expr,
    /// The right-hand side.
    pub rhs: Expr,
    /// The byte span of the `=`.
    pub eq: (usize, usize),
}

/// Parses an equation `lhs = rhs` of the expression language extended by
/// the signals of `signals` ([`SignalSyntax`]): each side is an expression
/// whose atoms may be signals ([`ExprKind::Signal`]), with the declared
/// `params`, the same numbers, operators, functions, nesting limit
/// ([`MAX_DEPTH`]) and error positions as [`parse_expr`]. No domain
/// variable is read (the signals take the names), and the work estimate
/// of [`MAX_EXPANSION_WORK`] is not applied: the caller evaluates the
/// sides and bounds their coefficients.
///
/// # Errors
/// A [`ParseError`] with the span and what was expected: the errors of
/// `signals` and of [`parse_expr`], no `=` or a second one, an empty side.
///
/// # Examples
/// See [`SignalSyntax`]; the difference and differential equations of
/// `zplane-tf` are read by this function.
/// ```
/// use zplane_poly::parse::{parse_equation, Lexed, SignalSyntax};
/// use zplane_poly::ParseError;
/// struct NoSignals;
/// impl SignalSyntax for NoSignals {
///     fn lex(&self, _: &str, _: usize, _: &[String]) -> Option<Result<Lexed, ParseError>> {
///         None
///     }
///     fn atoms(&self) -> &str {
///         "a number"
///     }
/// }
/// let e = parse_equation("1 = 2 = 3", &[], &NoSignals).unwrap_err();
/// assert_eq!((e.start, e.message.as_str()), (6, "a second '='; expected one equation"));
/// ```
pub fn parse_equation(
    input: &str,
    params: &[String],
    signals: &dyn SignalSyntax,
) -> Result<Equation, ParseError> {
    let mut toks = tokenize(input, Some((signals, params)))?;
    let Some(at) = toks.iter().position(|t| t.0 == Tok::Eq) else {
        return Err(ParseError::new(0, input.len(), "expected an equation with '='"));
    };
    if let Some(second) = toks[at + 1..].iter().find(|t| t.0 == Tok::Eq) {
        return Err(ParseError::new(second.1, second.2, "a second '='; expected one equation"));
    }
    let rhs_toks = toks.split_off(at + 1);
    let eq = toks.pop().map_or((0, 0), |t| (t.1, t.2));
    let opts = ParseOptions { var: None, params: params.to_vec() };
    let side = |toks: Vec<(Tok, usize, usize)>, end: usize, past: &'static str| {
        if toks.is_empty() {
            return Err(ParseError::new(end, end, "expected an expression on this side of '='"));
        }
        parse_tokens(toks, end, past, &opts, Some(signals)).map(|(e, _)| e)
    };
    let lhs = side(toks, eq.0, "'='")?;
    let rhs = side(rhs_toks, input.len(), "end of input")?;
    Ok(Equation { lhs, rhs, eq })
}

/// A ratio of two polynomials in the domain variable, as an expression
/// evaluates to (not reduced: that is the caller's choice).
///
/// ```
/// use zplane_poly::parse::parse_ratio_q;
/// use zplane_poly::Q;
/// // (z + 1)/(2z) at z = 2 is 3/4, however the ratio is scaled.
/// let (r, _) = parse_ratio_q("(z + 1)/(2z)").unwrap();
/// let two = Q::from_integer(2.into());
/// assert_eq!(r.num.eval(&two) / r.den.eval(&two), Q::new(3.into(), 4.into()));
/// assert_eq!((r.num.degree(), r.den.degree()), (Some(1), Some(1)));
/// ```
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

impl Drop for Expr {
    /// Drops the tree with an explicit stack: a sum of 10,000 terms is a
    /// chain 10,000 nodes deep, too deep for the recursive drop.
    #[allow(clippy::vec_box)]
    fn drop(&mut self) {
        let mut stack: Vec<Box<Expr>> = Vec::new();
        take_children(&mut self.kind, &mut stack);
        while let Some(mut e) = stack.pop() {
            take_children(&mut e.kind, &mut stack);
        }
    }
}

/// Moves the children of `kind` onto `stack`, leaving a leaf behind.
// The boxes are the tree's own allocations, moved and freed one by one.
#[allow(clippy::vec_box)]
fn take_children(kind: &mut ExprKind, stack: &mut Vec<Box<Expr>>) {
    if matches!(kind, ExprKind::Num(_) | ExprKind::Var | ExprKind::Param(_) | ExprKind::Signal(..))
    {
        return;
    }
    match std::mem::replace(kind, ExprKind::Var) {
        ExprKind::Add(a, b) | ExprKind::Sub(a, b) | ExprKind::Mul(a, b) | ExprKind::Div(a, b) => {
            stack.push(a);
            stack.push(b);
        }
        ExprKind::Neg(a) | ExprKind::Pow(a, _) | ExprKind::Call(_, a) => stack.push(a),
        ExprKind::Num(_) | ExprKind::Var | ExprKind::Param(_) | ExprKind::Signal(..) => {}
    }
}

/// `acc ± k x^shift t` for polynomials (`k` = 1 when `None`), adding into
/// `acc`'s coefficients in place (a long sum then costs the size of its
/// terms, not terms × degree).
fn add_into<C: FieldCoeff>(
    acc: Poly<C>,
    t: &Poly<C>,
    shift: usize,
    k: Option<&C>,
    add: bool,
) -> Poly<C> {
    let var = acc.var();
    let mut c = acc.into_ascending();
    let need = if t.is_zero() { 0 } else { t.coeffs().len() + shift };
    if c.len() < need {
        c.resize(need, C::zero());
    }
    for (slot, y) in c.iter_mut().skip(shift).zip(t.coeffs()) {
        if y.is_zero() {
            continue;
        }
        let y = match k {
            Some(k) => y.clone() * k.clone(),
            None => y.clone(),
        };
        let x = std::mem::replace(slot, C::zero());
        *slot = if add { x + y } else { x - y };
    }
    Poly::from_ascending(c).with_var(var)
}

/// Whether `p` is a monomial `c x^k`, `c ≠ 0`.
fn is_monomial<C: FieldCoeff>(p: &Poly<C>) -> bool {
    p.degree().is_some_and(|d| p.valuation() == d)
}

/// `x ± y` for ratios: one denominator when they agree; over the larger
/// monomial when both denominators are monomials `c x^k` (constants
/// included, so that a sum of terms with rational coefficients, or a
/// polynomial in `z^-1`, does not collect the product of every term's
/// denominator); cross-multiplied otherwise.
fn add_ratio<C: FieldCoeff>(x: Ratio<C>, y: Ratio<C>, add: bool) -> Ratio<C> {
    if x.den == y.den {
        return Ratio { num: add_into(x.num, &y.num, 0, None, add), den: x.den };
    }
    if is_monomial(&x.den) && is_monomial(&y.den) {
        let (m1, m2) = (x.den.valuation(), y.den.valuation());
        let m = m1.max(m2);
        let inv = |d: &Poly<C>| {
            let c = d.leading_coeff();
            (!c.is_one()).then(|| c.inv())
        };
        let (k1, k2) = (inv(&x.den), inv(&y.den));
        let var = x.den.var();
        let xn = if k1.is_none() && m1 == m {
            x.num
        } else {
            add_into(Poly::zero(), &x.num, m - m1, k1.as_ref(), true)
        };
        let num = add_into(xn, &y.num, m - m2, k2.as_ref(), add);
        return Ratio { num, den: Poly::monomial(C::one(), m).with_var(var) };
    }
    let (p, q) = (&x.num * &y.den, &y.num * &x.den);
    Ratio { num: if add { p + q } else { p - q }, den: &x.den * &y.den }
}

impl Expr {
    /// The value as `c x^e` when the expression is a product or quotient of
    /// numbers, parameters and powers of the variable (`3/4 z^2`, `K z^-1`),
    /// without building dense polynomials; `None` when it is not.
    fn monomial<C: FieldCoeff>(
        &self,
        lit: &dyn Fn(&Q) -> C,
        param: &dyn Fn(&str) -> Option<C>,
    ) -> Result<Option<(C, i64)>, ParseError> {
        let mut rights = Vec::new();
        let mut node = self;
        while let ExprKind::Mul(a, b) | ExprKind::Div(a, b) = &node.kind {
            rights.push((matches!(node.kind, ExprKind::Div(..)), &**b));
            node = a;
        }
        let Some((mut c, mut e)) = node.monomial_factor(lit, param)? else {
            return Ok(None);
        };
        for (div, b) in rights.into_iter().rev() {
            let Some((d, f)) = b.monomial_factor(lit, param)? else {
                return Ok(None);
            };
            if div {
                if d.is_zero() {
                    return Err(ParseError::new(
                        b.start,
                        b.end,
                        "division by an expression that is identically zero",
                    ));
                }
                c = c * d.inv();
                e -= f;
            } else {
                c = c * d;
                e += f;
            }
        }
        Ok(Some((c, e)))
    }

    /// One factor of [`monomial`](Self::monomial).
    fn monomial_factor<C: FieldCoeff>(
        &self,
        lit: &dyn Fn(&Q) -> C,
        param: &dyn Fn(&str) -> Option<C>,
    ) -> Result<Option<(C, i64)>, ParseError> {
        Ok(match &self.kind {
            ExprKind::Num(q) => Some((lit(q), 0)),
            ExprKind::Var => Some((C::one(), 1)),
            ExprKind::Param(name) => Some((
                param(name).ok_or_else(|| {
                    ParseError::new(
                        self.start,
                        self.end,
                        format!("no value for parameter '{name}'"),
                    )
                })?,
                0,
            )),
            ExprKind::Neg(a) => a.monomial_factor(lit, param)?.map(|(c, e)| (-c, e)),
            ExprKind::Pow(a, n) => match a.monomial_factor(lit, param)? {
                None => None,
                Some((c, e)) => {
                    if *n < 0 && c.is_zero() {
                        return Err(ParseError::new(
                            self.start,
                            self.end,
                            "a negative power of an expression that is identically zero",
                        ));
                    }
                    let mut p = C::one();
                    let (mut base, mut k) = (c, n.unsigned_abs());
                    while k > 0 {
                        if k & 1 == 1 {
                            p = p * base.clone();
                        }
                        k >>= 1;
                        if k > 0 {
                            base = base.clone() * base;
                        }
                    }
                    Some((if *n < 0 { p.inv() } else { p }, e * n))
                }
            },
            ExprKind::Mul(..) | ExprKind::Div(..) => self.monomial(lit, param)?,
            ExprKind::Call(name, arg) => Some((self.call_value(name, arg, lit, param)?, 0)),
            ExprKind::Add(..) | ExprKind::Sub(..) => None,
            ExprKind::Signal(..) => return Err(self.signal_err()),
        })
    }

    /// A signal where a value of the expression language is needed.
    fn signal_err(&self) -> ParseError {
        ParseError::new(
            self.start,
            self.end,
            "a signal has no value as a polynomial; expected an expression in the domain variable",
        )
    }

    /// The value of `name(arg)` in `C` ([`Coeff::apply_function`](crate::coeff::Coeff::apply_function)).
    fn call_value<C: FieldCoeff>(
        &self,
        name: &str,
        arg: &Expr,
        lit: &dyn Fn(&Q) -> C,
        param: &dyn Fn(&str) -> Option<C>,
    ) -> Result<C, ParseError> {
        let r = arg.eval_ratio(lit, param)?;
        // The parser admits no domain variable here, so both are constants.
        let (n, d) = (r.num.coeff(0), r.den.coeff(0));
        if d.is_zero() || r.num.degree().unwrap_or(0) > 0 || r.den.degree().unwrap_or(0) > 0 {
            return Err(ParseError::new(
                arg.start,
                arg.end,
                format!(
                    "the argument of {name}() is not a constant; expected numbers and parameters only"
                ),
            ));
        }
        let x = n * d.inv();
        C::apply_function(name, &x).ok_or_else(|| {
            ParseError::new(
                self.start,
                self.end,
                format!(
                    "{name}() of this argument has no exact value among these coefficients; expected rational coefficients here (functions of numbers are kept exact where coefficients may be symbolic, with declared parameters)"
                ),
            )
        })
    }

    /// Evaluates to a ratio of polynomials over the field `C`; `lit` maps a
    /// literal into `C` and `param` a parameter name.
    ///
    /// Chains of sums and of products are evaluated iteratively, so only
    /// nesting (bounded by [`MAX_DEPTH`] for parsed input) costs stack.
    ///
    /// # Errors
    /// A [`ParseError`] spanning the divisor when it is the zero polynomial, or
    /// spanning a parameter that `param` rejects.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::parse::{parse_expr, ParseOptions};
    /// use zplane_poly::Q;
    /// let p = parse_expr("1/2 z + 1/3", &ParseOptions::default()).unwrap();
    /// let r = p.expr.eval_ratio(&|q: &Q| q.clone(), &|_| None).unwrap();
    /// // 1/2 z + 1/3 = (3z + 2)/6: the constant denominators are divided out.
    /// assert_eq!(r.num.to_string(), "0.5z + 1/3");
    /// assert_eq!(r.den.to_string(), "1");
    /// ```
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
            ExprKind::Signal(..) => return Err(self.signal_err()),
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
            ExprKind::Add(..) | ExprKind::Sub(..) => {
                // The left spine a ± b ± c ± …, walked without recursion.
                let mut terms = Vec::new();
                let mut node = self;
                while let ExprKind::Add(a, b) | ExprKind::Sub(a, b) = &node.kind {
                    terms.push((matches!(node.kind, ExprKind::Add(..)), &**b));
                    node = a;
                }
                terms.push((true, node));
                // Monomial terms (c z^k, k of either sign) go into one dense
                // accumulator; other terms are added as ratios.
                let mut mono: Option<(i64, std::collections::VecDeque<C>)> = None;
                let mut rest: Option<Ratio<C>> = None;
                for (add, t) in terms.into_iter().rev() {
                    if let Some((c, e)) = t.monomial(lit, param)? {
                        let c = if add { c } else { -c };
                        let (lo, v) = mono.get_or_insert_with(|| (e, Default::default()));
                        while e < *lo {
                            v.push_front(C::zero());
                            *lo -= 1;
                        }
                        let i = (e - *lo) as usize;
                        if v.len() <= i {
                            v.resize(i + 1, C::zero());
                        }
                        let x = std::mem::replace(&mut v[i], C::zero());
                        v[i] = x + c;
                    } else {
                        let y = t.eval_ratio(lit, param)?;
                        rest = Some(match rest {
                            Some(x) => add_ratio(x, y, add),
                            None if add => y,
                            None => r(-y.num, y.den),
                        });
                    }
                }
                let mono = mono.map(|(lo, v)| {
                    let v: Vec<C> = v.into();
                    if lo >= 0 {
                        r(Poly::from_ascending(v).shift_up(lo as usize), one())
                    } else {
                        r(
                            Poly::from_ascending(v),
                            Poly::monomial(C::one(), lo.unsigned_abs() as usize),
                        )
                    }
                });
                match (mono, rest) {
                    (Some(m), Some(x)) => add_ratio(m, x, true),
                    (Some(m), None) => m,
                    (None, Some(x)) => x,
                    (None, None) => r(Poly::zero(), one()),
                }
            }
            ExprKind::Mul(..) | ExprKind::Div(..) | ExprKind::Pow(..)
                if let Some((c, e)) = self.monomial(lit, param)? =>
            {
                let k = e.unsigned_abs() as usize;
                if e >= 0 {
                    r(Poly::monomial(c, k), one())
                } else {
                    r(Poly::constant(c), Poly::monomial(C::one(), k))
                }
            }
            ExprKind::Mul(..) | ExprKind::Div(..) => {
                let mut rights = Vec::new();
                let mut node = self;
                while let ExprKind::Mul(a, b) | ExprKind::Div(a, b) = &node.kind {
                    rights.push((matches!(node.kind, ExprKind::Div(..)), &**b));
                    node = a;
                }
                let mut acc = node.eval_ratio(lit, param)?;
                for (div, b) in rights.into_iter().rev() {
                    let y = b.eval_ratio(lit, param)?;
                    acc = if div {
                        if y.num.is_zero() {
                            return Err(ParseError::new(
                                b.start,
                                b.end,
                                "division by an expression that is identically zero",
                            ));
                        }
                        r(&acc.num * &y.den, &acc.den * &y.num)
                    } else {
                        r(&acc.num * &y.num, &acc.den * &y.den)
                    };
                }
                acc
            }
            ExprKind::Neg(a) => {
                let x = a.eval_ratio(lit, param)?;
                r(-x.num, x.den)
            }
            ExprKind::Call(name, arg) => {
                r(Poly::constant(self.call_value(name, arg, lit, param)?), one())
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

/// An exact rational number from text: a decimal (`0.1` is exactly `1/10`),
/// scientific notation (`4.3e-3`), a fraction (`26/5`) or any expression of
/// numbers (`(1 - 0.368)/2`, `-2^-3`), evaluated exactly by the expression
/// parser of [`parse_expr`].
///
/// [`Q`] is num-rational's type, so this is a function rather than a method;
/// it is what `"0.1".parse::<f64>()` is for floats, without the rounding.
///
/// # Errors
/// A [`ParseError`] with the byte span and what was expected: the parser's
/// errors (empty input, a malformed literal, unbalanced parentheses), an
/// unknown name, a division by zero, or a variable (`"2z"` is a polynomial,
/// not a number).
///
/// # Examples
/// ```
/// use zplane_poly::{q, Q};
/// use num_bigint::BigInt;
/// assert_eq!(q("0.1")?, Q::new(BigInt::from(1), BigInt::from(10)));
/// assert_eq!(q("-4.3e-3")?.to_string(), "-43/10000");
/// assert_eq!(q("(1 - 0.368)/2")?.to_string(), "79/250");
/// assert_eq!(q("26/5")?, q("5.2")?);
/// let e = q("0.1z").unwrap_err();
/// assert_eq!((e.start, e.end), (0, 4));
/// assert!(q("1/0").is_err() && q("").is_err() && q("0.1.2").is_err());
/// # Ok::<(), zplane_poly::ParseError>(())
/// ```
pub fn q(text: &str) -> Result<Q, ParseError> {
    let (r, var) = parse_ratio_q(text)?;
    if let Some(v) = var.filter(|_| r.num.degree() != Some(0) || r.den.degree() != Some(0)) {
        return Err(ParseError::new(
            0,
            text.len(),
            format!("an expression in the variable {}; expected a number", v.name()),
        ));
    }
    if r.den.is_zero() || r.den.coeff(0).is_zero() {
        return Err(ParseError::new(0, text.len(), "division by zero; expected a number"));
    }
    Ok(r.num.coeff(0) / r.den.coeff(0))
}

/// Turns a ratio that is a polynomial in the variable, or in its inverse, into
/// a polynomial: `num / c` when the denominator is a constant `c`, or a
/// polynomial in `z^-1` (variable [`Var::ZInv`]) when the denominator is
/// `c z^m` and the numerator has degree at most `m`.
///
/// # Errors
/// A [`ParseError`] over the whole input when it is not such a polynomial.
///
/// ```
/// use zplane_poly::parse::{parse_ratio_q, ratio_to_poly};
/// use zplane_poly::Var;
/// // A constant denominator divides out.
/// let (r, v) = parse_ratio_q("(z + 1)/2").unwrap();
/// assert_eq!(ratio_to_poly(r, v, 9).unwrap().to_string(), "0.5z + 0.5");
/// // (z^2 - 0.5z)/z^2 is the polynomial 1 - 0.5z^-1 in z^-1.
/// let (r, v) = parse_ratio_q("(z^2 - 0.5z)/z^2").unwrap();
/// let p = ratio_to_poly(r, v, 16).unwrap();
/// assert_eq!((p.var(), p.to_string()), (Var::ZInv, "1 - 0.5z^-1".to_string()));
/// // A true ratio is an error over the whole input.
/// let (r, v) = parse_ratio_q("(z + 1)/(z - 1)").unwrap();
/// assert_eq!(ratio_to_poly(r, v, 15).unwrap_err().end, 15);
/// ```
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

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Q {
        s.parse().unwrap()
    }

    fn err(input: &str) -> ParseError {
        parse_ratio_q(input).unwrap_err()
    }

    #[test]
    fn undeclared_name_says_to_declare_a_parameter() {
        // The library's words name no command-line flag (the command adds
        // its own); with parameters declared, the hint lists them.
        let e = err("K/(z - 1)");
        assert_eq!((e.start, e.end), (0, 1));
        assert_eq!(
            e.message,
            "unknown name 'K'; expected the variable s, z or w or a declared parameter \
             (declare it as a parameter)"
        );
        let opts = ParseOptions { var: None, params: vec!["a".into(), "b".into()] };
        let e = parse_expr("K z", &opts).unwrap_err();
        assert!(e.message.ends_with("(declared parameters are a, b)"), "{}", e.message);
    }

    #[test]
    fn long_sums_and_products_do_not_recurse() {
        // Σ_{k=1}^{10000} z = 10000 z, and z·z·…·z (3000 factors) = z^3000.
        let sum = vec!["z"; 10_000].join(" + ");
        let (r, _) = parse_ratio_q(&sum).unwrap();
        assert_eq!(r.num.coeffs(), &[q("0"), q("10000")]);
        assert_eq!(r.den.coeffs(), &[q("1")]);
        let prod = vec!["z"; 3000].join(" ");
        let (r, _) = parse_ratio_q(&prod).unwrap();
        assert_eq!(r.num.degree(), Some(3000));
        assert_eq!(r.num.leading_coeff(), q("1"));
        // 10,000 terms of 1 - 1 alternate to 0.
        let alt = vec!["1 - 1"; 5_000].join(" + ");
        assert!(parse_ratio_q(&alt).unwrap().0.num.is_zero());
    }

    #[test]
    fn nesting_past_the_depth_limit_is_an_error_at_its_position() {
        let ok = format!("{}z{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert_eq!(parse_ratio_q(&ok).unwrap().0.num.degree(), Some(1));
        let deep = format!("{}z{}", "(".repeat(6000), ")".repeat(6000));
        let e = err(&deep);
        // The first '(' past the limit is at byte MAX_DEPTH.
        assert_eq!((e.start, e.end), (MAX_DEPTH, MAX_DEPTH + 1));
        assert!(e.message.contains("nesting limit"), "{}", e.message);
        let signs = format!("{}z", "-".repeat(MAX_DEPTH + 1));
        assert!(err(&signs).message.contains("nesting limit"));
        // An even number of signs cancels: 200 minus signs give z.
        let signs = format!("{}z", "-".repeat(MAX_DEPTH));
        assert_eq!(parse_ratio_q(&signs).unwrap().0.num.coeffs(), &[q("0"), q("1")]);
    }

    #[test]
    fn degree_after_expansion_is_bounded_before_evaluation() {
        let e = err("(z^10000)^10000");
        assert!(e.message.contains("degree limit of 10000"), "{}", e.message);
        assert!(e.message.contains("100000000"), "{}", e.message);
        assert!(err("(z^100)^101").message.contains("10100"));
        assert!(err("1/(z^5001 z^5000)").message.contains("degree limit"));
        assert!(err("1/(z^5001 (z + 1)^5000)").message.contains("work limit"));
        // Exactly at the limit is accepted: (z^100)^100 = z^10000.
        assert_eq!(parse_ratio_q("(z^100)^100").unwrap().0.num.degree(), Some(10_000));
        // A polynomial in z^-1 of 3000 terms stays over the one denominator
        // z^2999 (not the product of all of them): Σ_{k<3000} z^-k.
        let zinv: Vec<String> = (0..3000).map(|k| format!("z^-{k}")).collect();
        let (r, _) = parse_ratio_q(&zinv.join(" + ")).unwrap();
        assert_eq!(r.den.degree(), Some(2999));
        assert!(r.num.coeffs().iter().all(|c| *c == q("1")));
    }

    #[test]
    fn a_second_decimal_point_is_an_error() {
        let e = err("1.2.3");
        assert_eq!((e.start, e.end), (3, 4));
        assert!(e.message.contains("second decimal point"));
        assert!(err("2..5").message.contains("second decimal point"));
        assert!(err("1e3.5").message.contains("second decimal point"));
        // `1.5 .5` (a space) is still an implicit product: 0.75.
        assert_eq!(parse_ratio_q("1.5 .5").unwrap().0.num.coeffs(), &[q("3/4")]);
    }

    #[test]
    fn literal_length_is_bounded() {
        let ok = format!("0.{}", "3".repeat(MAX_LITERAL_DIGITS - 1));
        assert!(parse_ratio_q(&ok).is_ok());
        let long = format!("1.{}", "3".repeat(10_000));
        let e = err(&format!("z - {long}"));
        assert_eq!(e.start, 4);
        assert!(e.message.contains("limit is 1000 digits"), "{}", e.message);
    }

    #[test]
    fn rational_terms_are_summed_over_one_denominator() {
        // 1/2 z + 1/3 - 5/6 z^2 = -5/6 z^2 + 1/2 z + 1/3 (each coefficient as written).
        let (r, _) = parse_ratio_q("1/2 z + 1/3 - 5/6 z^2").unwrap();
        assert_eq!(r.num.coeffs(), &[q("1/3"), q("1/2"), q("-5/6")]);
        assert_eq!(r.den.coeffs(), &[q("1")]);
        // Mixed: 1/(z - 1) + 2/3 = (2/3 z + 1/3)/(z - 1), cross-multiplied.
        let (r, _) = parse_ratio_q("1/(z - 1) + 2/3").unwrap();
        let p = r.num.scale(&r.den.leading_coeff().inv());
        assert_eq!(p.coeffs(), &[q("1/3"), q("2/3")]);
        // Division by a zero monomial keeps its error and span.
        let e = err("z + 3/0 z");
        assert_eq!((e.start, e.end), (6, 7));
        let e = err("z + (0 z)^-2");
        assert!(e.message.contains("negative power"));
    }
}

#[cfg(test)]
mod work_tests {
    use super::*;

    #[test]
    fn costly_expansions_are_refused_cheap_ones_are_not() {
        // (z + 1)^1500: 1501 terms of up to ~1500 bits, squared: ~10^8 > the limit.
        let e = parse_ratio_q("(z + 1)^1500").unwrap_err();
        assert!(e.message.contains("work limit"), "{}", e.message);
        let e = parse_ratio_q("((10^10000)^10000)").unwrap_err();
        assert!(e.message.contains("work limit"), "{}", e.message);
        // (z + 1)^300 is accepted: its middle coefficient is C(300, 150).
        let (r, _) = parse_ratio_q("(z + 1)^300").unwrap();
        let c150: num_bigint::BigInt = (151..=300u32).product::<num_bigint::BigInt>()
            / (1..=150u32).product::<num_bigint::BigInt>();
        assert_eq!(r.num.coeff(150), Q::from_integer(c150));
        // Monomials and long sums cost little.
        assert!(parse_ratio_q("z^10000 - 3/4 z^9999").is_ok());
        assert!(parse_ratio_q(&vec!["7/3 z"; 10_000].join(" + ")).is_ok());
    }
}
