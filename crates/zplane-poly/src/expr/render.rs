//! The three notations of the tree, written by one walker so that their
//! parentheses, signs and products agree (see the module docs of
//! [`expr`](super)).

use super::number::{SciStyle, Spelled};
use super::symbol::{symbol_latex, symbol_latex_with, symbol_mathml, symbol_mathml_with};
use super::{Accent, ComplexStyle, DepthError, Expr, Fence, NumFormat, Prec};

/// The target notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Notation {
    /// Plain text; `spaced` writes fractions `a / b`.
    Text { spaced: bool },
    /// LaTeX.
    Latex,
    /// Presentation MathML.
    MathMl,
}

/// Escapes `&`, `<`, `>` and `"` for XML text and attributes.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// Escapes the characters that LaTeX's text mode gives a meaning:
/// `\ { } $ & # % _ ^ ~`.
fn latex_text_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '{' | '}' | '$' | '&' | '#' | '%' | '_' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\^{}"),
            '~' => out.push_str("\\~{}"),
            c => out.push(c),
        }
    }
    out
}

/// `e` in notation `n`, or, for a tree deeper than
/// [`MAX_DEPTH`](super::MAX_DEPTH), the marker of
/// [`Expr::too_deep_marker`]. The walker recurses once per level, so the
/// depth is checked first (without recursion).
pub(crate) fn render(e: &Expr, f: &NumFormat, n: Notation) -> String {
    try_render(e, f, n).unwrap_or_else(|_| R { f, n }.node(&Expr::too_deep_marker()).0)
}

/// `e` in notation `n`, or the [`DepthError`] of a tree too deep to walk.
pub(crate) fn try_render(e: &Expr, f: &NumFormat, n: Notation) -> Result<String, DepthError> {
    e.check_depth()?;
    Ok(R { f, n }.node(e).0)
}

/// The text of `e` with its fractions spaced ([`Notation::Text`] with
/// `spaced`) except the outermost, when `e` is one: `(1 / Lp)/(s + Rp /
/// Lp)`, a ratio of polynomials whose coefficients are fractions.
pub(crate) fn render_ratio_text(e: &Expr, f: &NumFormat) -> String {
    let r = R { f, n: Notation::Text { spaced: true } };
    if e.check_depth().is_err() {
        return r.node(&Expr::too_deep_marker()).0;
    }
    match e {
        Expr::Frac(num, den) => match e.split_neg() {
            Some(m) => r.minus(&render_ratio_text_grouped(&r, &m)),
            None => r.frac_text(num, den, false),
        },
        e => r.node(e).0,
    }
}

/// [`render_ratio_text`] of the magnitude after a minus: a fraction stays
/// as it is (`-1/(z - 1)`), anything looser than a product is grouped.
fn render_ratio_text_grouped(r: &R<'_>, m: &Expr) -> String {
    match m {
        Expr::Frac(num, den) => r.frac_text(num, den, false),
        m => r.at_least(m, Prec::Product).0,
    }
}

/// The MathML minus sign.
const MINUS: &str = "<mo>\u{2212}</mo>";

struct R<'a> {
    f: &'a NumFormat,
    n: Notation,
}

/// What a factor of a product looks like at its edges, for the text
/// notation's implicit products.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Edge {
    /// A decimal number without exponent (`2.4`).
    PlainNumber,
    /// A parenthesised group written by the renderer.
    Paren,
    /// A function applied to arguments, `G(z)`.
    Applied,
    /// Anything else.
    Other,
}

/// Whether `e` is a one-letter name (or a power of one, or a function of
/// one letter applied) that a number or a parenthesis may be written
/// directly before (`2.4z^2`, `(a + 1)z`, the textbook's `0.5y(k-1)` and
/// `2G(s)`); `e` and `E` are not, because `2e` would read as an exponent.
///
/// An applied function directly after another is written against it too,
/// the textbook's `G(z)H(z)`.
fn one_letter(e: &Expr) -> bool {
    match e {
        Expr::Symbol(s) => s.chars().count() == 1 && s != "e" && s != "E",
        Expr::Pow(b, _) => one_letter(b),
        Expr::Apply(name, _) => one_letter(name),
        _ => false,
    }
}

/// Whether `e` is a function applied to arguments (or a power of one):
/// `G(z)`, `H(z)^2`.
fn applied(e: &Expr) -> bool {
    match e {
        Expr::Apply(..) => true,
        Expr::Pow(b, _) => applied(b),
        _ => false,
    }
}

/// A number without a sign, or a power of one, grouped: `(0.5)`,
/// `(0.5)^k` (the base fenced); `None` for other factors (a negative number
/// is grouped as any signed factor is, `z (-2)`). See [`R::product`].
fn grouped_number(x: &Expr) -> Option<Expr> {
    let fence = |b: &Expr| Box::new(Expr::Fenced(Fence::Paren, Box::new(b.clone())));
    let unsigned = |e: &Expr| matches!(e, Expr::Number(n) if !n.is_negative());
    match x {
        Expr::Number(_) if unsigned(x) => Some(*fence(x)),
        Expr::Pow(b, k) if unsigned(b) => Some(Expr::Pow(fence(b), *k)),
        Expr::Script { base, sub, sup } if unsigned(base) => {
            Some(Expr::Script { base: fence(base), sub: sub.clone(), sup: sup.clone() })
        }
        _ => None,
    }
}

/// The negation of `t` when `t` is a sum whose printed form leads with a
/// minus (`-2a + 1` → `2a - 1`; a [`Expr::FreeSum`] only when no term is
/// positive, since one that is would lead: `-K - 1` → `K + 1`, while
/// `2.736 - 6.32K` stays), or a product whose first factor is one; `None`
/// otherwise.
fn flip_leading_sum(t: &Expr) -> Option<Expr> {
    let flip = |s: &Expr| -> Option<Expr> {
        let (Expr::Sum(inner) | Expr::FreeSum(inner)) = s else { return None };
        inner.first()?.split_neg()?;
        if matches!(s, Expr::FreeSum(_)) && inner.iter().any(|a| a.split_neg().is_none()) {
            return None;
        }
        let negated = inner.iter().map(|a| a.clone().negate()).collect();
        Some(if matches!(s, Expr::FreeSum(_)) {
            Expr::FreeSum(negated)
        } else {
            Expr::Sum(negated)
        })
    };
    match t {
        // The spaced complex number is the sum `re + im j`.
        Expr::Complex(re, im, ComplexStyle::Spaced) if *re < 0.0 => {
            Some(Expr::Complex(-re, -im, ComplexStyle::Spaced))
        }
        Expr::Product(f) => {
            let mut g = f.clone();
            g[0] = flip(f.first()?)?;
            Some(Expr::Product(g))
        }
        s => flip(s),
    }
}

/// The terms of a [`Expr::FreeSum`] in the order they print: the terms
/// before the first one without a minus move to the end, the order
/// otherwise kept (`-K + 0.4 + 2.4` → `0.4 + 2.4 - K`); a sum without such a
/// term keeps its order.
fn positive_first(terms: &[Expr]) -> Vec<Expr> {
    let mut t = terms.to_vec();
    if let Some(i) = t.iter().position(|a| a.split_neg().is_none()) {
        t.rotate_left(i);
    }
    t
}

impl R<'_> {
    fn mathml(&self) -> bool {
        self.n == Notation::MathMl
    }

    fn paren(&self, s: &str) -> String {
        match self.n {
            Notation::Text { .. } => format!("({s})"),
            Notation::Latex if s.contains("\\frac") => format!("\\left({s}\\right)"),
            Notation::Latex => format!("({s})"),
            Notation::MathMl => format!("<mrow><mo>(</mo>{s}<mo>)</mo></mrow>"),
        }
    }

    fn minus(&self, s: &str) -> String {
        if self.mathml() { format!("<mrow>{MINUS}{s}</mrow>") } else { format!("-{s}") }
    }

    /// The base of a power or of scripts, grouped when it binds looser than
    /// a name, and a fraction in every notation, a number spelled as one
    /// included: `(1/3)^k`, `\left(\frac{1}{3}\right)^{k}`,
    /// `\left(\frac{w}{ω}\right)^{2}`.
    fn power_base(&self, base: &Expr) -> String {
        let fraction = matches!(base, Expr::Frac(..))
            || matches!(base, Expr::Number(n) if matches!(n.spell(self.f), Spelled::Fraction { .. }));
        if fraction { self.paren(&self.node(base).0) } else { self.at_least(base, Prec::Atom).0 }
    }

    /// `e` rendered, parenthesised when it binds looser than `min`.
    fn at_least(&self, e: &Expr, min: Prec) -> (String, bool) {
        let (s, p) = self.node(e);
        if p < min { (self.paren(&s), true) } else { (s, false) }
    }

    fn node(&self, e: &Expr) -> (String, Prec) {
        match e {
            Expr::Number(n) => self.number(n),
            Expr::Symbol(s) => match self.n {
                Notation::Text { .. } => (s.clone(), Prec::Atom),
                Notation::Latex => (symbol_latex(s), Prec::Atom),
                Notation::MathMl => (symbol_mathml(s), Prec::Atom),
            },
            Expr::Call(name, arg) => self.call(name, arg),
            Expr::Neg(x) => {
                let (s, _) = self.at_least(x, Prec::Product);
                (self.minus(&s), Prec::Unary)
            }
            Expr::Sum(terms) => self.sum(terms),
            Expr::FreeSum(terms) => self.sum(&positive_first(terms)),
            Expr::Product(factors) => self.product(e, factors),
            Expr::Frac(num, den) => self.frac(e, num, den),
            Expr::Pow(base, k) => {
                let b = self.power_base(base);
                let s = match self.n {
                    Notation::Text { .. } => format!("{b}^{k}"),
                    Notation::Latex => format!("{b}^{{{k}}}"),
                    Notation::MathMl => {
                        let k = if *k < 0 {
                            format!("<mrow>{MINUS}<mn>{}</mn></mrow>", k.unsigned_abs())
                        } else {
                            format!("<mn>{k}</mn>")
                        };
                        format!("<msup>{b}{k}</msup>")
                    }
                };
                (s, Prec::Power)
            }
            Expr::Relation(first, rest) => self.relation(first, rest),
            Expr::Apply(name, args) => self.apply(name, args),
            Expr::Script { base, sub, sup } => self.script(base, sub.as_deref(), sup.as_deref()),
            Expr::Dot(factors) => self.dot(factors),
            Expr::Fenced(fence, body) => (self.fenced(*fence, &self.node(body).0), Prec::Atom),
            Expr::List(items) => self.list(items),
            Expr::Accent(accent, body) => self.accent(*accent, body),
            Expr::Unit(value, unit) => self.unit(value, unit),
            Expr::Text(t) => (self.words(t), Prec::Atom),
            Expr::Labelled(label, body) => {
                let b = self.node(body).0;
                let s = match self.n {
                    Notation::Text { .. } => format!("{label}  {b}"),
                    Notation::Latex => format!("{}\\quad {b}", self.words(label)),
                    Notation::MathMl => {
                        format!(
                            "<mrow>{}<mspace width=\"1em\"></mspace>{b}</mrow>",
                            self.words(label)
                        )
                    }
                };
                (s, Prec::Rel)
            }
            Expr::Complex(re, im, style) => self.complex(*re, *im, *style),
            Expr::Concat { parts, dotted } => self.concat(parts, *dotted),
            Expr::Verbatim { text, latex, atomic } => {
                let p = if *atomic { Prec::Atom } else { Prec::Sum };
                let s = match self.n {
                    Notation::Text { .. } => text.clone(),
                    Notation::Latex => latex.clone(),
                    Notation::MathMl => format!("<mtext>{}</mtext>", escape(text)),
                };
                (s, p)
            }
        }
    }

    fn number(&self, n: &super::Number) -> (String, Prec) {
        let (negative, s, p) = match n.spell(self.f) {
            Spelled::Decimal(t) => {
                let sci = t.exponent.is_some();
                let (s, p) = match self.n {
                    Notation::Text { .. } => {
                        let times = sci && self.f.sci == SciStyle::Times;
                        (
                            t.magnitude_text(self.f.sci),
                            if times { Prec::Product } else { Prec::Atom },
                        )
                    }
                    Notation::Latex => {
                        (t.magnitude_latex(), if sci { Prec::Product } else { Prec::Atom })
                    }
                    Notation::MathMl => {
                        let m = t.magnitude_mathml();
                        if sci {
                            (format!("<mrow>{m}</mrow>"), Prec::Product)
                        } else {
                            (m, Prec::Atom)
                        }
                    }
                };
                (t.negative, s, p)
            }
            Spelled::Fraction { negative, num, den } => {
                let (s, p) = match self.n {
                    Notation::Text { .. } => (format!("{num}/{den}"), Prec::Product),
                    Notation::Latex => (format!("\\frac{{{num}}}{{{den}}}"), Prec::Atom),
                    Notation::MathMl => {
                        (format!("<mfrac><mn>{num}</mn><mn>{den}</mn></mfrac>"), Prec::Atom)
                    }
                };
                (negative, s, p)
            }
        };
        if negative { (self.minus(&s), Prec::Unary) } else { (s, p) }
    }

    /// `re + im j` in `style` (see [`ComplexStyle`]): the imaginary unit
    /// written against the magnitude of the imaginary part (`0.4j`, `2i`),
    /// the real part first unless it is zero.
    fn complex(&self, re: f64, im: f64, style: ComplexStyle) -> (String, Prec) {
        let letter = if style == ComplexStyle::Compact { "i" } else { "j" };
        let (m, _) = self.number(&super::Number::Real(im.abs()));
        let unit = match self.n {
            Notation::MathMl => format!("{m}<mo>\u{2062}</mo><mi>{letter}</mi>"),
            _ => format!("{m}{letter}"),
        };
        let pm = match self.n {
            Notation::Text { .. } => "±",
            Notation::Latex => "\\pm ",
            Notation::MathMl => "<mo>\u{b1}</mo>",
        };
        if re == 0.0 {
            return match style {
                ComplexStyle::Conjugates if self.mathml() => {
                    (format!("<mrow>{pm}{unit}</mrow>"), Prec::Unary)
                }
                ComplexStyle::Conjugates => (format!("{pm}{unit}"), Prec::Unary),
                _ if im < 0.0 => (self.minus(&unit), Prec::Unary),
                _ if self.mathml() => (format!("<mrow>{unit}</mrow>"), Prec::Product),
                _ => (unit, Prec::Product),
            };
        }
        let (r, _) = self.number(&super::Number::Real(re));
        let sign = match (style, self.n, im < 0.0) {
            (ComplexStyle::Conjugates, Notation::MathMl, _) => pm.to_string(),
            (ComplexStyle::Conjugates, _, _) => format!(" {} ", pm.trim_end()),
            (_, Notation::MathMl, true) => MINUS.to_string(),
            (_, Notation::MathMl, false) => "<mo>+</mo>".to_string(),
            (ComplexStyle::Compact, _, true) => "-".to_string(),
            (ComplexStyle::Compact, _, false) => "+".to_string(),
            (_, _, true) => " - ".to_string(),
            (_, _, false) => " + ".to_string(),
        };
        let s = if self.mathml() {
            format!("<mrow>{r}{sign}{unit}</mrow>")
        } else {
            format!("{r}{sign}{unit}")
        };
        (s, Prec::Sum)
    }

    fn call(&self, name: &str, arg: &Expr) -> (String, Prec) {
        let a = self.node(arg).0;
        match self.n {
            Notation::Text { .. } => (format!("{name}({a})"), Prec::Atom),
            Notation::Latex => match name {
                "exp" => (format!("e^{{{a}}}"), Prec::Power),
                "sqrt" => (format!("\\sqrt{{{a}}}"), Prec::Atom),
                "sin" | "cos" | "tan" | "ln" | "log" => {
                    (format!("\\{name}\\left({a}\\right)"), Prec::Atom)
                }
                "acos" | "asin" | "atan" => {
                    (format!("\\arc{}\\left({a}\\right)", &name[1..]), Prec::Atom)
                }
                _ => (format!("\\operatorname{{{name}}}\\left({a}\\right)"), Prec::Atom),
            },
            Notation::MathMl => match name {
                "exp" => (format!("<msup><mi>e</mi>{a}</msup>"), Prec::Power),
                "sqrt" => (format!("<msqrt>{a}</msqrt>"), Prec::Atom),
                _ => (
                    format!(
                        "<mrow><mi>{}</mi><mo>\u{2061}</mo><mrow><mo>(</mo>{a}<mo>)</mo></mrow></mrow>",
                        escape(name)
                    ),
                    Prec::Atom,
                ),
            },
        }
    }

    /// Words set upright: `\text{…}`, `<mtext>…</mtext>`.
    fn words(&self, t: &str) -> String {
        match self.n {
            Notation::Text { .. } => t.to_string(),
            Notation::Latex => format!("\\text{{{}}}", latex_text_escape(t)),
            Notation::MathMl => format!("<mtext>{}</mtext>", escape(t)),
        }
    }

    fn relation(&self, first: &Expr, rest: &[(super::Rel, Expr)]) -> (String, Prec) {
        let mut out = self.at_least(first, Prec::Sum).0;
        for (rel, rhs) in rest {
            let side = self.at_least(rhs, Prec::Sum).0;
            match self.n {
                Notation::Text { .. } => {
                    out.push_str(&format!(" {} {side}", rel.text()));
                }
                Notation::Latex => out.push_str(&format!(" {} {side}", rel.latex())),
                Notation::MathMl => {
                    out.push_str(&format!("<mo>{}</mo>{side}", escape(rel.text())));
                }
            }
        }
        if self.mathml() { (format!("<mrow>{out}</mrow>"), Prec::Rel) } else { (out, Prec::Rel) }
    }

    fn apply(&self, name: &Expr, args: &[Expr]) -> (String, Prec) {
        let inner: Vec<String> = args.iter().map(|a| self.at_least(a, Prec::Sum).0).collect();
        // A name that binds looser than a name is grouped: `(I_a/E_a)(…)` in text.
        let f = self.at_least(name, Prec::Power).0;
        let sep = if self.mathml() { "<mo>,</mo>" } else { ", " };
        let body = inner.join(sep);
        let s = match self.n {
            Notation::MathMl => {
                format!("<mrow>{f}<mo>\u{2061}</mo>{}</mrow>", self.fenced(Fence::Paren, &body))
            }
            _ => format!("{f}{}", self.fenced(Fence::Paren, &body)),
        };
        (s, Prec::Atom)
    }

    /// `base_sub^sup`; a script that is not a single token is grouped in
    /// text (`[…]_(k + 1)`).
    fn script(&self, base: &Expr, sub: Option<&Expr>, sup: Option<&Expr>) -> (String, Prec) {
        let b = self.power_base(base);
        let part = |e: &Expr| {
            let (s, p) = self.node(e);
            match self.n {
                Notation::Text { .. } if p < Prec::Atom => self.paren(&s),
                _ => s,
            }
        };
        let (lo, hi) = (sub.map(part), sup.map(part));
        let s = match self.n {
            Notation::Text { .. } | Notation::Latex => {
                let latex = self.n == Notation::Latex;
                let mut s = b;
                for (mark, x) in [('_', lo), ('^', hi)] {
                    if let Some(x) = x {
                        s.push(mark);
                        if latex { s.push_str(&format!("{{{x}}}")) } else { s.push_str(&x) }
                    }
                }
                s
            }
            Notation::MathMl => match (lo, hi) {
                (Some(l), Some(h)) => format!("<msubsup>{b}{l}{h}</msubsup>"),
                (Some(l), None) => format!("<msub>{b}{l}</msub>"),
                (None, Some(h)) => format!("<msup>{b}{h}</msup>"),
                (None, None) => b,
            },
        };
        (s, Prec::Power)
    }

    /// Parts written against each other, `·` between them when `dotted`
    /// (see [`Expr::Concat`]); in LaTeX a space keeps a control word apart
    /// from a following letter (`\omega H`).
    fn concat(&self, parts: &[Expr], dotted: bool) -> (String, Prec) {
        let sep = match (self.n, dotted) {
            (_, false) => "",
            (Notation::Text { .. }, true) => "·",
            (Notation::Latex, true) => " \\cdot ",
            (Notation::MathMl, true) => "<mo>\u{22c5}</mo>",
        };
        let mut out = String::new();
        for (i, x) in parts.iter().enumerate() {
            let (s, _) = self.at_least(x, Prec::Power);
            if i > 0 {
                let control_word = || {
                    let tail = out.trim_end_matches(|c: char| c.is_ascii_alphabetic());
                    tail.len() < out.len() && tail.ends_with('\\')
                };
                if sep.is_empty()
                    && self.n == Notation::Latex
                    && s.starts_with(|c: char| c.is_ascii_alphabetic())
                    && control_word()
                {
                    out.push(' ');
                }
                out.push_str(sep);
            }
            out.push_str(&s);
        }
        // Binds like a name, except as the base of a power: `(GH)^2`.
        if self.mathml() {
            (format!("<mrow>{out}</mrow>"), Prec::Power)
        } else {
            (out, Prec::Power)
        }
    }

    fn dot(&self, factors: &[Expr]) -> (String, Prec) {
        let sep = match self.n {
            Notation::Text { .. } => " · ",
            Notation::Latex => " \\cdot ",
            Notation::MathMl => "<mo>\u{22c5}</mo>",
        };
        let parts: Vec<String> = factors
            .iter()
            .enumerate()
            .map(|(i, x)| {
                let (s, p) = self.node(x);
                if p <= Prec::Sum || (p == Prec::Unary && i > 0) { self.paren(&s) } else { s }
            })
            .collect();
        let out = parts.join(sep);
        if self.mathml() {
            (format!("<mrow>{out}</mrow>"), Prec::Product)
        } else {
            (out, Prec::Product)
        }
    }

    /// `body` (already rendered) between the delimiters of `fence`.
    fn fenced(&self, fence: Fence, body: &str) -> String {
        let (open, close) = match fence {
            Fence::Paren => ("(", ")"),
            Fence::Bracket => ("[", "]"),
            Fence::Bars => ("|", "|"),
            Fence::Evaluated => ("", "|"),
        };
        match self.n {
            Notation::Latex if fence == Fence::Evaluated => format!("\\left.{body}\\right|"),
            Notation::MathMl if fence == Fence::Evaluated => {
                format!("<mrow>{body}<mo>|</mo></mrow>")
            }
            Notation::Text { .. } => format!("{open}{body}{close}"),
            Notation::Latex if body.contains("\\frac") => {
                format!("\\left{open}{body}\\right{close}")
            }
            Notation::Latex => format!("{open}{body}{close}"),
            Notation::MathMl => format!("<mrow><mo>{open}</mo>{body}<mo>{close}</mo></mrow>"),
        }
    }

    fn list(&self, items: &[Expr]) -> (String, Prec) {
        // Items are relations at most: `a = 1, b = 2` needs no parentheses.
        let parts: Vec<String> = items.iter().map(|x| self.at_least(x, Prec::Rel).0).collect();
        match self.n {
            Notation::MathMl => (format!("<mrow>{}</mrow>", parts.join("<mo>,</mo>")), Prec::Rel),
            _ => (parts.join(", "), Prec::Rel),
        }
    }

    fn accent(&self, accent: Accent, body: &Expr) -> (String, Prec) {
        let (combining, latex, mark) = match accent {
            Accent::Hat => ('\u{302}', "\\hat", '^'),
            Accent::Dot => ('\u{307}', "\\dot", '\u{2d9}'),
            Accent::Ddot => ('\u{308}', "\\ddot", '\u{a8}'),
        };
        if let Expr::Symbol(name) = body {
            let s = match self.n {
                Notation::Text { .. } => {
                    // The combining mark after the base letter: `R̂_p`.
                    let (base, rest) = name.split_at(name.find('_').unwrap_or(name.len()));
                    format!("{base}{combining}{rest}")
                }
                Notation::Latex => symbol_latex_with(name, Some(latex)),
                Notation::MathMl => symbol_mathml_with(name, Some(mark)),
            };
            return (s, Prec::Atom);
        }
        let (b, _) = self.at_least(body, Prec::Atom);
        let s = match self.n {
            Notation::Text { .. } => format!("{b}{combining}"),
            Notation::Latex => format!("{latex}{{{b}}}"),
            Notation::MathMl => format!("<mover accent=\"true\">{b}<mo>{mark}</mo></mover>"),
        };
        (s, Prec::Atom)
    }

    fn unit(&self, value: &Expr, unit: &str) -> (String, Prec) {
        let (v, _) = self.at_least(value, Prec::Product);
        let s = match self.n {
            Notation::Text { .. } => format!("{v} {unit}"),
            Notation::Latex => format!("{v}\\,\\mathrm{{{}}}", latex_text_escape(unit)),
            Notation::MathMl => format!(
                "<mrow>{v}<mspace width=\"0.1667em\"></mspace><mi mathvariant=\"normal\">{}</mi></mrow>",
                escape(unit)
            ),
        };
        (s, Prec::Product)
    }

    fn sum(&self, terms: &[Expr]) -> (String, Prec) {
        if let [t] = terms {
            return self.node(t);
        }
        let (plus, minus) = if self.mathml() { ("<mo>+</mo>", MINUS) } else { (" + ", " - ") };
        let mut out = String::new();
        for (i, t) in terms.iter().enumerate() {
            if i == 0 {
                out.push_str(&self.at_least(t, Prec::Product).0);
                continue;
            }
            if let Some(m) = t.split_neg() {
                // What is subtracted is grouped when it starts with a sign
                // itself: `s - (-2i)`, never `s - -2i`.
                out.push_str(minus);
                let (s, p) = self.node(&m);
                let group = p <= Prec::Sum || p == Prec::Unary;
                out.push_str(&if group { self.paren(&s) } else { s });
            } else if let Some(flipped) = flip_leading_sum(t) {
                // A nested sum that starts with a minus, alone or as the first
                // factor of a product, is subtracted whole: `- (2a - 1)z`.
                out.push_str(minus);
                out.push_str(&self.at_least(&flipped, Prec::Product).0);
            } else if let Expr::Sum(_) | Expr::FreeSum(_) = t {
                // A nested sum that is added needs no parentheses: addition
                // is associative (`(1 - a)z + a - 1`), and what follows the
                // plus is a positive term (a leading minus was handled above).
                out.push_str(plus);
                out.push_str(&self.node(t).0);
            } else {
                out.push_str(plus);
                out.push_str(&self.at_least(t, Prec::Product).0);
            }
        }
        if self.mathml() { (format!("<mrow>{out}</mrow>"), Prec::Sum) } else { (out, Prec::Sum) }
    }

    fn product(&self, whole: &Expr, factors: &[Expr]) -> (String, Prec) {
        if let Some(m) = whole.split_neg() {
            let (s, _) = self.at_least(&m, Prec::Product);
            return (self.minus(&s), Prec::Unary);
        }
        if let Some(s) = self.imaginary_text(factors) {
            return (s, Prec::Product);
        }
        let mut out = String::new();
        let mut prev = Edge::Other;
        for (i, x) in factors.iter().enumerate() {
            // A number after another factor, alone or as the base of a
            // power, is grouped and written against it, so that two numbers
            // never stand side by side: `6(0.5)^k`, `0.5k(2)^k`.
            let number = if i > 0 { grouped_number(x) } else { None };
            let x = number.as_ref().unwrap_or(x);
            let (s, p) = self.node(x);
            // In text a fraction followed by another factor is grouped, so
            // that the slash plainly ends before it: `(b/J)s`, not `b/J s`.
            let text_frac = matches!(self.n, Notation::Text { .. })
                && matches!(x, Expr::Frac(..))
                && i + 1 < factors.len();
            let parens = p <= Prec::Sum || (p == Prec::Unary && i > 0) || text_frac;
            let s = if parens { self.paren(&s) } else { s };
            if i > 0 {
                let sep = match self.n {
                    Notation::MathMl => "<mo>\u{2062}</mo>",
                    _ if number.is_some() => "",
                    Notation::Text { .. } => {
                        let glue = (matches!(prev, Edge::PlainNumber | Edge::Paren)
                            && one_letter(x))
                            || (prev == Edge::Paren && parens)
                            || (prev == Edge::Applied && applied(x));
                        if glue { "" } else { " " }
                    }
                    Notation::Latex => {
                        if (prev == Edge::Paren && parens) || (prev == Edge::Applied && applied(x))
                        {
                            ""
                        } else {
                            " "
                        }
                    }
                };
                out.push_str(sep);
            }
            out.push_str(&s);
            prev = if parens || number.is_some() {
                Edge::Paren
            } else if applied(x) {
                Edge::Applied
            } else if matches!(x, Expr::Number(n) if matches!(n.spell(self.f), Spelled::Decimal(ref t) if t.exponent.is_none()))
            {
                Edge::PlainNumber
            } else {
                Edge::Other
            };
        }
        if self.mathml() {
            (format!("<mrow>{out}</mrow>"), Prec::Product)
        } else {
            (out, Prec::Product)
        }
    }

    /// `num/den` in text, the slash spaced when `spaced` and the
    /// denominator is not a number (`(K + 1)/3`).
    fn frac_text(&self, num: &Expr, den: &Expr, spaced: bool) -> String {
        // A numerator that is itself a fraction is grouped, so that the
        // slashes read at once: `(1/3)/(z - 0.5)`.
        let (n, wrapped) = self.at_least(num, Prec::Product);
        let inner_frac = matches!(num, Expr::Frac(..))
            || matches!(num, Expr::Number(x) if matches!(x.spell(self.f), Spelled::Fraction { .. }));
        let n = if inner_frac && !wrapped { self.paren(&n) } else { n };
        let (d, _) = self.at_least(den, Prec::Power);
        let slash = if spaced && !matches!(den, Expr::Number(_)) { " / " } else { "/" };
        format!("{n}{slash}{d}")
    }

    /// The text of `x j`, a product whose last factor is the imaginary unit
    /// `j` after a factor that is not one decimal number or one name: the
    /// factors before `j` grouped and written against it, `(sqrt(3)/2)j`,
    /// `(sqrt(3))j`, `(2 sqrt(2))j`, `(1/3)j`, so that the unit reads as
    /// multiplying all of them. `None` for other products and the other
    /// notations (`0.4j`, `K j` and LaTeX's `\frac{\sqrt{3}}{2} j` are
    /// written as any product).
    fn imaginary_text(&self, factors: &[Expr]) -> Option<String> {
        let (Notation::Text { .. }, Some((Expr::Symbol(unit), rest))) =
            (self.n, factors.split_last())
        else {
            return None;
        };
        let plain = match rest {
            [Expr::Number(n)] => matches!(n.spell(self.f), Spelled::Decimal(_)),
            [Expr::Symbol(_)] | [] => true,
            _ => false,
        };
        if unit != "j" || plain {
            return None;
        }
        let body = match rest {
            [x] => self.node(x).0,
            _ => self.product(&Expr::Product(rest.to_vec()), rest).0,
        };
        Some(format!("({body})j"))
    }

    fn frac(&self, whole: &Expr, num: &Expr, den: &Expr) -> (String, Prec) {
        if let Some(m) = whole.split_neg() {
            let (s, _) = self.at_least(&m, Prec::Product);
            return (self.minus(&s), Prec::Unary);
        }
        match self.n {
            Notation::Text { spaced } => (self.frac_text(num, den, spaced), Prec::Product),
            Notation::Latex => {
                (format!("\\frac{{{}}}{{{}}}", self.node(num).0, self.node(den).0), Prec::Atom)
            }
            Notation::MathMl => {
                (format!("<mfrac>{}{}</mfrac>", self.node(num).0, self.node(den).0), Prec::Atom)
            }
        }
    }
}
