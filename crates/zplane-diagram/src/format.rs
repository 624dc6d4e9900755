//! The line-based text format of diagrams: parser and printer.
//!
//! The grammar is documented in the crate root (see "The text format").
//! Parsing runs in two passes: the first reads every statement and its
//! positions and registers the names (so a sum may name a signal defined
//! further down: feedback), the second resolves names, parses the concrete
//! transfer functions and builds the diagram, which is then checked like a
//! builder's.

use std::collections::HashMap;
use std::fmt;
use std::str::FromStr;

use zplane_poly::expr::{Expr, NumFormat};
use zplane_poly::{Coeff, Poly, Q, Var};
use zplane_tf::{S, SamplePeriod, Tf, TfError, Z};

use crate::check::check;
use crate::error::DiagramError;
use crate::model::{Diagram, Edge, Node, NodeId, NodeKind, OutputKind, SumSign};

/// A token with its 1-based column (in characters) and byte offset.
#[derive(Debug, Clone)]
struct Tok<'a> {
    text: &'a str,
    col: usize,
    byte: usize,
}

/// Splits at whitespace (and at `=` when `split_eq`).
fn tokens(line: &str, split_eq: bool) -> Vec<Tok<'_>> {
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    for (i, c) in line.char_indices() {
        if c.is_whitespace() || (split_eq && c == '=') {
            if let Some(s) = start.take() {
                out.push(Tok { text: &line[s..i], col: 0, byte: s });
            }
        } else if start.is_none() {
            start = Some(i);
        }
    }
    if let Some(s) = start {
        out.push(Tok { text: &line[s..], col: 0, byte: s });
    }
    for t in &mut out {
        t.col = line[..t.byte].chars().count() + 1;
    }
    out
}

fn err(line: usize, column: usize, expected: &str, found: &str) -> DiagramError {
    DiagramError::Parse { line, column, expected: expected.to_string(), found: found.to_string() }
}

fn found_tok(t: Option<&Tok<'_>>) -> String {
    match t {
        Some(t) => format!("'{}'", t.text),
        None => "the end of the line".to_string(),
    }
}

/// A node name: a letter or `_`, then letters, digits and `_`, then any
/// number of `*` or `'` (`E*`, `C'`).
fn is_name(s: &str) -> bool {
    let core = s.trim_end_matches(['*', '\'']);
    let mut chars = core.chars();
    match chars.next() {
        Some(c) if c.is_alphabetic() || c == '_' => {}
        _ => return false,
    }
    chars.all(|c| c.is_alphanumeric() || c == '_')
}

/// The longest delay the text format accepts, in samples.
const MAX_DELAY: u32 = 1000;

const KEYWORDS: &str =
    "a statement (period, param, input, block, sampler, hold, digital, delay, sum, output)";

/// One parsed statement before names are resolved.
#[derive(Debug)]
struct Stmt<'a> {
    line: usize,
    kind: &'a str,
    name: Tok<'a>,
    /// (sign, name token) references.
    refs: Vec<(SumSign, Tok<'a>)>,
    /// Concrete expression: text, column and byte offset of its start.
    expr: Option<(String, usize)>,
    delay: u32,
    period: Option<f64>,
    output: OutputKind,
}

fn parse_number(t: &Tok<'_>, line: usize, what: &str) -> Result<Q, DiagramError> {
    let expected = format!("{what} (a decimal number)");
    let tf = Tf::<S, Q>::parse(t.text, S)
        .map_err(|_| err(line, t.col, &expected, &format!("'{}'", t.text)))?;
    if tf.num().degree().unwrap_or(0) > 0 || tf.den().degree().unwrap_or(0) > 0 {
        return Err(err(line, t.col, &expected, &format!("'{}'", t.text)));
    }
    Ok(tf.num().coeff(0))
}

impl Diagram {
    /// Parses the text format (see the crate documentation).
    ///
    /// # Errors
    /// [`DiagramError::Parse`] with the line, column, what was expected and
    /// what was found; otherwise any error of
    /// [`DiagramBuilder::build`](crate::DiagramBuilder::build), naming the
    /// node at fault.
    ///
    /// # Examples
    /// ```
    /// use zplane_diagram::{Diagram, DiagramError};
    /// let d = Diagram::parse("input R\nsampler R* R\nblock G R* = 1/(s + 1)\noutput Y G")?;
    /// assert_eq!(d.nodes().len(), 4);
    /// let e = Diagram::parse("input R\nblok G R").unwrap_err();
    /// assert!(matches!(e, DiagramError::Parse { line: 2, column: 1, .. }));
    /// # Ok::<(), DiagramError>(())
    /// ```
    pub fn parse(text: &str) -> Result<Diagram, DiagramError> {
        parse(text)
    }

    /// The diagram in the text format; [`Diagram::parse`] reads it back to
    /// an equal diagram. Concrete transfer functions are written with their
    /// coefficients in full (shortest round-trip decimals), parameters
    /// substituted.
    ///
    /// # Examples
    /// ```
    /// use zplane_diagram::Diagram;
    /// let text = "period 0.1\ninput R\nsum E +R -G\nsampler E* E\nblock G E* = 2/(s + 2)\noutput Y G\n";
    /// let d = Diagram::parse(text)?;
    /// assert_eq!(d.to_text(), text);
    /// assert_eq!(Diagram::parse(&d.to_text())?, d);
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        if let Some(t) = self.period {
            s.push_str(&format!("period {t}\n"));
        }
        for node in &self.nodes {
            s.push_str(&statement(self, node));
            s.push('\n');
        }
        s
    }
}

fn statement(d: &Diagram, node: &Node) -> String {
    let name = &node.name;
    let input = || node.inputs.first().map(|e| d.nodes[e.from.0].name.clone()).unwrap_or_default();
    match &node.kind {
        NodeKind::Input => format!("input {name}"),
        NodeKind::Block { tf } => match tf {
            Some(g) => {
                let text = match &node.exact {
                    Some(e) => tf_text(e.num(), e.den(), Var::S),
                    None => tf_text(g.num(), g.den(), Var::S),
                };
                format!("block {name} {} = {text}", input())
            }
            None => format!("block {name} {}", input()),
        },
        NodeKind::Sampler { period } => match period {
            Some(t) => format!("sampler {name} {} period {t}", input()),
            None => format!("sampler {name} {}", input()),
        },
        NodeKind::Hold => format!("hold {name} {}", input()),
        NodeKind::Digital { tf } => match tf {
            Some(g) => {
                format!("digital {name} {} = {}", input(), tf_text(g.num(), g.den(), Var::Z))
            }
            None => format!("digital {name} {}", input()),
        },
        NodeKind::Delay { n } => {
            if *n == 1 {
                format!("delay {name} {}", input())
            } else {
                format!("delay {name} {} {n}", input())
            }
        }
        NodeKind::Sum => {
            let terms: Vec<String> = node
                .inputs
                .iter()
                .map(|e| format!("{}{}", e.sign.symbol(), d.nodes[e.from.0].name))
                .collect();
            format!("sum {name} {}", terms.join(" "))
        }
        NodeKind::Output { kind } => match kind {
            OutputKind::Sampled => format!("output {name} {}", input()),
            OutputKind::Continuous => format!("output {name} {} continuous", input()),
        },
    }
}

/// `num/den` in the text format, from the expression tree: the ratio of
/// the polynomials' trees ([`Poly::to_expr`], [`Expr::frac`]) in plain
/// text with round-trip numbers ([`NumFormat::plain`]: an `f64` as its
/// shortest decimal that reads back to it, never scientific; an exact
/// coefficient exactly, `0.368` or `1/3`). The tree's text renderer groups
/// what the expression language needs grouped (`1/3 s + 1`,
/// `(1/3)/(s + 1)`, `1/(2s)`, `z/(1/3)`), so [`Diagram::parse`] reads the
/// text back to the same value; a denominator `1` is left out.
fn tf_text<C: Coeff>(num: &Poly<C>, den: &Poly<C>, var: Var) -> String {
    let tree = |p: &Poly<C>| p.clone().with_var(var).to_expr();
    Expr::frac(tree(num), tree(den)).text(&NumFormat::plain())
}

impl fmt::Display for Diagram {
    /// The text format ([`Diagram::to_text`]).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text())
    }
}

impl FromStr for Diagram {
    type Err = DiagramError;
    /// Parses the text format ([`Diagram::parse`]).
    fn from_str(s: &str) -> Result<Self, DiagramError> {
        parse(s)
    }
}

fn parse(text: &str) -> Result<Diagram, DiagramError> {
    let mut period: Option<(f64, usize, usize)> = None;
    let mut params: Vec<(String, Q)> = Vec::new();
    let mut stmts: Vec<Stmt<'_>> = Vec::new();
    let mut names: HashMap<&str, (usize, usize)> = HashMap::new();
    for (li, raw) in text.lines().enumerate() {
        let line = li + 1;
        let body = raw.split('#').next().unwrap_or("");
        // A concrete expression follows the first '=' (in a sum, '=' is
        // only punctuation: `sum E = +R -H`).
        let is_sum = body.split_whitespace().next() == Some("sum");
        let (head, expr) = match body.find('=') {
            Some(i) if !is_sum => (&body[..i], Some(i)),
            _ => (body, None),
        };
        let toks = tokens(head, is_sum);
        let Some(kw) = toks.first() else {
            if let Some(i) = expr {
                return Err(err(line, body[..i].chars().count() + 1, KEYWORDS, "'='"));
            }
            continue;
        };
        let expr_text = expr.map(|i| {
            let e = &body[i + 1..];
            let indent = e.len() - e.trim_start().len();
            (e.trim().to_string(), body[..i + 1 + indent].chars().count() + 1)
        });
        match kw.text {
            "period" => {
                let t = toks.get(1).ok_or_else(|| {
                    err(
                        line,
                        head.chars().count() + 1,
                        "the sample period in seconds",
                        "the end of the line",
                    )
                })?;
                let q = parse_number(t, line, "the sample period in seconds")?;
                let v = zplane_poly::coeff::q_to_f64(&q);
                if v <= 0.0 || !v.is_finite() {
                    return Err(err(
                        line,
                        t.col,
                        "a positive sample period",
                        &format!("'{}'", t.text),
                    ));
                }
                if let Some(extra) = toks.get(2) {
                    return Err(err(
                        line,
                        extra.col,
                        "the end of the line",
                        &format!("'{}'", extra.text),
                    ));
                }
                if let Some((_, l, _)) = period {
                    return Err(err(
                        line,
                        kw.col,
                        &format!("one period statement (already given on line {l})"),
                        "'period'",
                    ));
                }
                if expr.is_some() {
                    return Err(err(line, head.chars().count() + 1, "the end of the line", "'='"));
                }
                period = Some((v, line, t.col));
            }
            "param" => {
                let name = toks.get(1).ok_or_else(|| {
                    err(line, head.chars().count() + 1, "a parameter name", "the end of the line")
                })?;
                if zplane_sym::Symbol::try_new(name.text).is_err()
                    || name.text == "s"
                    || name.text == "z"
                {
                    return Err(err(
                        line,
                        name.col,
                        "a parameter name (letters, digits, _; not s or z)",
                        &format!("'{}'", name.text),
                    ));
                }
                if let Some(extra) = toks.get(2) {
                    return Err(err(line, extra.col, "'='", &format!("'{}'", extra.text)));
                }
                let Some((etext, ecol)) = expr_text.clone() else {
                    return Err(err(
                        line,
                        head.chars().count() + 1,
                        "'=' and the parameter's value",
                        "the end of the line",
                    ));
                };
                let vt = Tok { text: &etext, col: ecol, byte: 0 };
                if etext.is_empty() || etext.contains(char::is_whitespace) {
                    return Err(err(
                        line,
                        ecol,
                        "the parameter's value (a decimal number)",
                        &found_tok(if etext.is_empty() { None } else { Some(&vt) }),
                    ));
                }
                let q = parse_number(&vt, line, "the parameter's value")?;
                params.retain(|(n, _)| n != name.text);
                params.push((name.text.to_string(), q));
            }
            "input" | "block" | "sampler" | "hold" | "digital" | "delay" | "sum" | "output" => {
                let name = toks.get(1).ok_or_else(|| {
                    err(
                        line,
                        head.chars().count() + 1,
                        &format!("the name of the {}", kw.text),
                        "the end of the line",
                    )
                })?;
                if !is_name(name.text) {
                    return Err(err(
                        line,
                        name.col,
                        "a name (a letter, then letters, digits or _, then optional * or ')",
                        &format!("'{}'", name.text),
                    ));
                }
                if let Some(&(l, _)) = names.get(name.text) {
                    return Err(err(
                        line,
                        name.col,
                        &format!("a new name ({} is already defined on line {l})", name.text),
                        &format!("'{}'", name.text),
                    ));
                }
                let mut st = Stmt {
                    line,
                    kind: kw.text,
                    name: name.clone(),
                    refs: Vec::new(),
                    expr: None,
                    delay: 1,
                    period: None,
                    output: OutputKind::Sampled,
                };
                let rest = &toks[2..];
                let allows_expr = matches!(kw.text, "block" | "digital");
                if expr.is_some() && !allows_expr {
                    let i = expr.unwrap_or(0);
                    return Err(err(
                        line,
                        body[..i].chars().count() + 1,
                        "the end of the line",
                        "'='",
                    ));
                }
                match kw.text {
                    "input" => {
                        if let Some(extra) = rest.first() {
                            return Err(err(
                                line,
                                extra.col,
                                "the end of the line (an input has no input)",
                                &format!("'{}'", extra.text),
                            ));
                        }
                    }
                    "sum" => {
                        if rest.is_empty() {
                            return Err(err(
                                line,
                                head.chars().count() + 1,
                                "the terms of the sum (+R -H ...)",
                                "the end of the line",
                            ));
                        }
                        let mut pending: Option<SumSign> = None;
                        for t in rest {
                            let (sign, nm, col) = match (t.text, pending) {
                                ("+", None) => {
                                    pending = Some(SumSign::Plus);
                                    continue;
                                }
                                ("-", None) => {
                                    pending = Some(SumSign::Minus);
                                    continue;
                                }
                                (s, Some(p)) => (p, s, t.col),
                                (s, None) => {
                                    if let Some(n) = s.strip_prefix('+') {
                                        (SumSign::Plus, n, t.col + 1)
                                    } else if let Some(n) = s.strip_prefix('-') {
                                        (SumSign::Minus, n, t.col + 1)
                                    } else {
                                        (SumSign::Plus, s, t.col)
                                    }
                                }
                            };
                            pending = None;
                            if !is_name(nm) {
                                return Err(err(
                                    line,
                                    col,
                                    "a signed term (+NAME or -NAME)",
                                    &format!("'{}'", t.text),
                                ));
                            }
                            let byte = t.byte + (t.text.len() - nm.len());
                            st.refs.push((sign, Tok { text: nm, col, byte }));
                        }
                        if pending.is_some() {
                            return Err(err(
                                line,
                                head.chars().count() + 1,
                                "a name after the sign",
                                "the end of the line",
                            ));
                        }
                    }
                    _ => {
                        let Some(inp) = rest.first() else {
                            return Err(err(
                                line,
                                head.chars().count() + 1,
                                &format!("the name of the signal feeding {}", name.text),
                                "the end of the line",
                            ));
                        };
                        if !is_name(inp.text) {
                            return Err(err(
                                line,
                                inp.col,
                                "a signal name",
                                &format!("'{}'", inp.text),
                            ));
                        }
                        st.refs.push((SumSign::Plus, inp.clone()));
                        let opts = &rest[1..];
                        match (kw.text, opts) {
                            (_, []) => {}
                            ("delay", [n]) => {
                                st.delay =
                                    n.text.parse::<u32>().ok().filter(|k| (1..=MAX_DELAY).contains(k)).ok_or_else(
                                        || {
                                            err(
                                            line,
                                            n.col,
                                            "the number of samples of delay (an integer from 1 to 1000)",
                                            &format!("'{}'", n.text),
                                        )
                                        },
                                    )?;
                            }
                            ("sampler", [p, v]) if p.text == "period" => {
                                let q = parse_number(v, line, "the sampler's period in seconds")?;
                                st.period = Some(zplane_poly::coeff::q_to_f64(&q));
                            }
                            ("sampler", [p]) if p.text == "period" => {
                                return Err(err(
                                    line,
                                    head.chars().count() + 1,
                                    "the sampler's period in seconds",
                                    "the end of the line",
                                ));
                            }
                            ("output", [k]) if k.text == "continuous" || k.text == "sampled" => {
                                st.output = if k.text == "continuous" {
                                    OutputKind::Continuous
                                } else {
                                    OutputKind::Sampled
                                };
                            }
                            (kind, [first, ..]) => {
                                let expected = match kind {
                                    "block" | "digital" => {
                                        "'=' and a transfer function, or the end of the line"
                                    }
                                    "delay" => {
                                        "the number of samples of delay, or the end of the line"
                                    }
                                    "sampler" => "'period' and a period, or the end of the line",
                                    "output" => "'sampled', 'continuous' or the end of the line",
                                    _ => "the end of the line",
                                };
                                let bad =
                                    if kind == "delay" || kind == "sampler" || kind == "output" {
                                        opts.get(if kind == "sampler" { 2 } else { 1 })
                                            .unwrap_or(first)
                                    } else {
                                        first
                                    };
                                return Err(err(
                                    line,
                                    bad.col,
                                    expected,
                                    &format!("'{}'", bad.text),
                                ));
                            }
                        }
                        if allows_expr {
                            if let Some((e, c)) = expr_text.clone() {
                                if e.is_empty() {
                                    return Err(err(
                                        line,
                                        c,
                                        "a transfer function after '='",
                                        "the end of the line",
                                    ));
                                }
                                st.expr = Some((e, c));
                            }
                        }
                    }
                }
                names.insert(name.text, (line, stmts.len()));
                stmts.push(st);
            }
            other => return Err(err(line, kw.col, KEYWORDS, &format!("'{other}'"))),
        }
    }
    build(stmts, &names, period.map(|p| p.0), &params)
}

fn tf_error(line: usize, col: usize, expr: &str, e: TfError, var: char) -> DiagramError {
    match e {
        TfError::Parse(p) => {
            let at = expr.get(..p.start).map_or(0, |s| s.chars().count());
            let found = match expr.get(p.start..p.end.max(p.start)) {
                Some(s) if !s.is_empty() => format!("'{s}'"),
                _ if p.start >= expr.len() => "the end of the expression".to_string(),
                _ => format!(
                    "'{}'",
                    &expr[p.start..].chars().next().map(String::from).unwrap_or_default()
                ),
            };
            err(line, col + at, &format!("a transfer function in {var}: {}", p.message), &found)
        }
        other => err(
            line,
            col,
            &format!("a valid transfer function in {var}"),
            &format!("'{expr}' ({other})"),
        ),
    }
}

fn build(
    stmts: Vec<Stmt<'_>>,
    names: &HashMap<&str, (usize, usize)>,
    period: Option<f64>,
    params: &[(String, Q)],
) -> Result<Diagram, DiagramError> {
    let pnames: Vec<&str> = params.iter().map(|(n, _)| n.as_str()).collect();
    let value = |n: &str| params.iter().find(|(p, _)| p == n).map(|(_, q)| q.clone());
    let mut nodes = Vec::with_capacity(stmts.len());
    for (i, st) in stmts.iter().enumerate() {
        let mut inputs = Vec::new();
        for (sign, t) in &st.refs {
            let &(_, j) = names.get(t.text).ok_or_else(|| {
                err(
                    st.line,
                    t.col,
                    "the name of a node defined in the diagram",
                    &format!("'{}'", t.text),
                )
            })?;
            inputs.push(Edge { from: NodeId(j), sign: *sign });
        }
        let mut exact_block = None;
        let kind = match st.kind {
            "input" => NodeKind::Input,
            "block" => {
                let tf = match &st.expr {
                    None => None,
                    Some((e, c)) => {
                        let exact = Tf::<S, Q>::parse_with_params(e, S, &pnames, &value)
                            .map_err(|x| tf_error(st.line, *c, e, x, 's'))?;
                        exact_block = Some(exact.clone());
                        Some(exact.to_f64())
                    }
                };
                NodeKind::Block { tf }
            }
            "sampler" => NodeKind::Sampler { period: st.period },
            "hold" => NodeKind::Hold,
            "digital" => {
                let tf = match &st.expr {
                    None => None,
                    Some((e, c)) => {
                        let t = period.ok_or_else(|| {
                            err(
                                st.line,
                                *c,
                                "a 'period' statement for the digital block's z",
                                &format!("'{e}'"),
                            )
                        })?;
                        let dom = Z::with_period(SamplePeriod::try_new(t)?);
                        let exact = Tf::<Z, Q>::parse_with_params(e, dom, &pnames, &value)
                            .map_err(|x| tf_error(st.line, *c, e, x, 'z'))?;
                        Some(exact.to_f64())
                    }
                };
                NodeKind::Digital { tf }
            }
            "delay" => NodeKind::Delay { n: st.delay },
            "sum" => NodeKind::Sum,
            _ => NodeKind::Output { kind: st.output },
        };
        nodes.push(Node {
            id: NodeId(i),
            name: st.name.text.to_string(),
            kind,
            inputs,
            exact: exact_block,
        });
    }
    check(nodes, period, Vec::new())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_print_from_the_tree_with_full_coefficients() {
        let f = |c: &[f64]| Poly::from_descending(c.to_vec());
        assert_eq!(tf_text(&f(&[2.0, -0.5, 1.0]), &f(&[1.0]), Var::S), "2s^2 - 0.5s + 1");
        assert_eq!(tf_text(&f(&[1.0]), &f(&[1.0, 2.0]), Var::S), "1/(s + 2)");
        assert_eq!(tf_text(&f(&[3.0]), &f(&[1.0, 0.0]), Var::S), "3/s");
        assert_eq!(tf_text(&f(&[3.0]), &f(&[2.0, 0.0]), Var::S), "3/(2s)");
        // Coefficients in full, never scientific: 1e-7 and 1/3 as f64
        // (0.3333333333333333, sixteen 3s, is the shortest decimal that
        // reads back to the double nearest 1/3).
        let t = tf_text(&f(&[1e-7, -1.0 / 3.0]), &f(&[1.0]), Var::S);
        assert_eq!(t, "0.0000001s - 0.3333333333333333");
        // Exact ones exactly: 46/125 = 0.368, and 1/3, which the parser
        // reads as (1/3)z^2; a fractional constant denominator is grouped.
        let q = |n: i64, d: i64| Q::new(n.into(), d.into());
        let p = Poly::from_descending([q(1, 3), q(-46, 125), q(2, 1)]);
        let one = Poly::constant(q(1, 1));
        assert_eq!(tf_text(&p, &one, Var::Z), "1/3 z^2 - 0.368z + 2");
        let z = Poly::from_descending([q(1, 1), q(0, 1)]);
        assert_eq!(tf_text(&z, &Poly::constant(q(1, 3)), Var::Z), "z/(1/3)");
    }

    #[test]
    fn tokens_carry_character_columns() {
        let t = tokens("  ab  cd", false);
        assert_eq!((t[0].text, t[0].col, t[1].text, t[1].col), ("ab", 3, "cd", 7));
    }
}
