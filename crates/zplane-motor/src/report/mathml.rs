//! LaTeX to MathML: the subset of LaTeX that the derivations emit, turned
//! into MathML Core, which browsers render natively (no script, no font
//! download, no network).
//!
//! The grammar is TeX's, restricted: a formula is a row of atoms, each atom a
//! base (a number, a letter, an operator, a group `{…}`, or a command) with
//! optional sub- and superscripts. Supported commands: `\frac` (and `\dfrac`,
//! `\tfrac`), `\sqrt` with an optional index, `\left … \right` with any
//! delimiter (`.` for none), the Greek letters, the functions `\sin \cos \tan
//! \ln \log \exp \arccos \arctan \tanh …`, the relations and operators
//! `\cdot \times \approx \pm \le \ge \ne \to \Rightarrow \equiv …`, spacing
//! (`\, \: \; \! \quad \qquad`, backslash-space), text (`\text{…}`,
//! `\mathrm{…}`, `\operatorname{…}`, `\mathbf`, `\mathcal`), accents (`\hat
//! \bar \dot \ddot \tilde \vec`) and the environments `matrix`, `pmatrix`,
//! `bmatrix`, `aligned` and `cases`.
//!
//! One leniency beyond TeX: `z^-1` reads as `z^{-1}` (a sign followed by one
//! token), because plain-text forms write it that way.
//!
//! Anything else is an error value that names the command and its byte
//! offset; the converter never panics, whatever the input (a property test
//! feeds it arbitrary strings).

use std::fmt;

/// Whether a formula stands on its own line or inside running text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MathStyle {
    /// `display="block"`: centred on its own line, full-size fractions.
    #[default]
    Block,
    /// Inline in a sentence or a table cell.
    Inline,
}

/// Why a LaTeX formula could not be converted; every variant carries the
/// byte offset in the input where the problem was found.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum MathError {
    /// A command outside the supported subset.
    UnknownCommand {
        /// The command without its backslash.
        name: String,
        /// Byte offset of the backslash.
        at: usize,
    },
    /// An environment outside the supported subset.
    UnknownEnvironment {
        /// The environment name.
        name: String,
        /// Byte offset of `\begin`.
        at: usize,
    },
    /// Something was opened and not closed (or closed by the wrong thing).
    Unclosed {
        /// What was expected (`"}"`, `"\\right"`, `"\\end{pmatrix}"`).
        expected: String,
        /// Byte offset where the search stopped.
        at: usize,
    },
    /// A command that needs an argument found none.
    MissingArgument {
        /// The command (or `^`, `_`) that needed it.
        command: String,
        /// Byte offset where the argument should start.
        at: usize,
    },
    /// A character that cannot appear where it was found (a stray `}`, `&`,
    /// a second superscript).
    Unexpected {
        /// The character or token found.
        found: String,
        /// Byte offset.
        at: usize,
    },
    /// Groups nested deeper than the converter follows.
    TooDeep {
        /// Byte offset of the group that went too deep.
        at: usize,
    },
}

impl fmt::Display for MathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownCommand { name, at } => {
                write!(f, "unknown LaTeX command `\\{name}` at byte {at}")
            }
            Self::UnknownEnvironment { name, at } => {
                write!(f, "unknown LaTeX environment `{name}` at byte {at}")
            }
            Self::Unclosed { expected, at } => {
                write!(f, "expected `{expected}` at byte {at}")
            }
            Self::MissingArgument { command, at } => {
                write!(f, "`{command}` needs an argument at byte {at}")
            }
            Self::Unexpected { found, at } => write!(f, "unexpected `{found}` at byte {at}"),
            Self::TooDeep { at } => write!(f, "formula nested too deeply at byte {at}"),
        }
    }
}

impl std::error::Error for MathError {}

/// Convert a LaTeX formula to a MathML `<math>` element.
///
/// # Examples
/// ```
/// use zplane_motor::report::{latex_to_mathml, MathStyle};
///
/// let m = latex_to_mathml(r"\frac{K_T T}{J_m} \approx 1.867", MathStyle::Inline)?;
/// assert!(m.starts_with("<math"));
/// assert!(m.contains("<mfrac>") && m.contains("<mo>≈</mo>") && m.contains("<mn>1.867</mn>"));
/// assert!(latex_to_mathml(r"\foo", MathStyle::Block).is_err());
/// # Ok::<(), zplane_motor::report::MathError>(())
/// ```
///
/// # Errors
/// [`MathError`] for anything outside the supported subset or unbalanced
/// input, with the byte offset.
pub fn latex_to_mathml(latex: &str, style: MathStyle) -> Result<String, MathError> {
    let mut p = Parser {
        src: latex.char_indices().collect(),
        len: latex.len(),
        i: 0,
        depth: 0,
        apply: false,
    };
    let body = p.row(Stop::End, Variant::Normal)?;
    let display = match style {
        MathStyle::Block => " display=\"block\"",
        MathStyle::Inline => "",
    };
    Ok(format!(
        "<math xmlns=\"http://www.w3.org/1998/Math/MathML\"{display}><mrow>{body}</mrow></math>"
    ))
}

/// Escape text for HTML and MathML element content and attribute values.
///
/// ```
/// assert_eq!(zplane_motor::report::escape_html("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
/// ```
#[must_use]
pub fn escape_html(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

/// Deepest nesting of groups followed; far beyond any real formula, and
/// small enough that recursion cannot exhaust the stack.
const MAX_DEPTH: usize = 64;

/// What ends the row being parsed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stop {
    /// The end of the input.
    End,
    /// A closing brace.
    Brace,
    /// A closing bracket (the index of `\sqrt[n]`).
    Bracket,
    /// `\right`.
    Right,
    /// A cell of an environment: `&`, `\\` or `\end`.
    Cell,
}

/// How letters are set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Variant {
    /// Math italic letters, one identifier each (TeX's default).
    Normal,
    /// Upright words (`\mathrm`).
    Roman,
    /// Bold upright (`\mathbf`).
    Bold,
    /// Script capitals (`\mathcal`).
    Script,
}

/// How a cell of an environment ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum CellEnd {
    Amp,
    NewRow,
    End,
}

struct Parser {
    src: Vec<(usize, char)>,
    len: usize,
    i: usize,
    depth: usize,
    /// The base just read was a function name.
    apply: bool,
}

fn greek(name: &str) -> Option<(char, bool)> {
    // (character, is an upright capital)
    let lower = [
        ("alpha", 'α'),
        ("beta", 'β'),
        ("gamma", 'γ'),
        ("delta", 'δ'),
        ("epsilon", 'ϵ'),
        ("varepsilon", 'ε'),
        ("zeta", 'ζ'),
        ("eta", 'η'),
        ("theta", 'θ'),
        ("vartheta", 'ϑ'),
        ("iota", 'ι'),
        ("kappa", 'κ'),
        ("lambda", 'λ'),
        ("mu", 'μ'),
        ("nu", 'ν'),
        ("xi", 'ξ'),
        ("pi", 'π'),
        ("varpi", 'ϖ'),
        ("rho", 'ρ'),
        ("varrho", 'ϱ'),
        ("sigma", 'σ'),
        ("varsigma", 'ς'),
        ("tau", 'τ'),
        ("upsilon", 'υ'),
        ("phi", 'ϕ'),
        ("varphi", 'φ'),
        ("chi", 'χ'),
        ("psi", 'ψ'),
        ("omega", 'ω'),
    ];
    let upper = [
        ("Gamma", 'Γ'),
        ("Delta", 'Δ'),
        ("Theta", 'Θ'),
        ("Lambda", 'Λ'),
        ("Xi", 'Ξ'),
        ("Pi", 'Π'),
        ("Sigma", 'Σ'),
        ("Upsilon", 'Υ'),
        ("Phi", 'Φ'),
        ("Psi", 'Ψ'),
        ("Omega", 'Ω'),
    ];
    lower
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, c)| (*c, false))
        .or_else(|| upper.iter().find(|(n, _)| *n == name).map(|(_, c)| (*c, true)))
}

fn function(name: &str) -> bool {
    matches!(
        name,
        "sin"
            | "cos"
            | "tan"
            | "cot"
            | "sec"
            | "csc"
            | "arcsin"
            | "arccos"
            | "arctan"
            | "sinh"
            | "cosh"
            | "tanh"
            | "ln"
            | "log"
            | "exp"
            | "det"
            | "max"
            | "min"
            | "lim"
            | "arg"
            | "deg"
            | "Re"
            | "Im"
    )
}

/// Operators and symbols that are a single `<mo>` or `<mi>`.
fn symbol(name: &str) -> Option<(&'static str, &'static str)> {
    // (element, content)
    Some(match name {
        "cdot" => ("mo", "⋅"),
        "times" => ("mo", "×"),
        "div" => ("mo", "÷"),
        "ast" => ("mo", "∗"),
        "pm" => ("mo", "±"),
        "mp" => ("mo", "∓"),
        "approx" => ("mo", "≈"),
        "simeq" => ("mo", "≃"),
        "cong" => ("mo", "≅"),
        "sim" => ("mo", "∼"),
        "equiv" => ("mo", "≡"),
        "propto" => ("mo", "∝"),
        "le" | "leq" => ("mo", "≤"),
        "ge" | "geq" => ("mo", "≥"),
        "ll" => ("mo", "≪"),
        "gg" => ("mo", "≫"),
        "ne" | "neq" => ("mo", "≠"),
        "to" | "rightarrow" => ("mo", "→"),
        "leftarrow" => ("mo", "←"),
        "Rightarrow" | "implies" => ("mo", "⇒"),
        "Leftrightarrow" | "iff" => ("mo", "⇔"),
        "mapsto" => ("mo", "↦"),
        "in" => ("mo", "∈"),
        "circ" => ("mo", "∘"),
        "angle" => ("mo", "∠"),
        "cdots" => ("mo", "⋯"),
        "ldots" | "dots" => ("mo", "…"),
        "vdots" => ("mo", "⋮"),
        "sum" => ("mo", "∑"),
        "prod" => ("mo", "∏"),
        "int" => ("mo", "∫"),
        "prime" => ("mo", "′"),
        "lvert" | "rvert" | "vert" => ("mo", "|"),
        "lVert" | "rVert" | "Vert" | "|" => ("mo", "‖"),
        "langle" => ("mo", "⟨"),
        "rangle" => ("mo", "⟩"),
        "{" | "lbrace" => ("mo", "{"),
        "}" | "rbrace" => ("mo", "}"),
        "%" => ("mo", "%"),
        "&" => ("mo", "&amp;"),
        "#" => ("mo", "#"),
        "$" => ("mo", "$"),
        "_" => ("mi", "_"),
        "infty" => ("mi", "∞"),
        "partial" => ("mi", "∂"),
        "nabla" => ("mi", "∇"),
        "ell" => ("mi", "ℓ"),
        "hbar" => ("mi", "ℏ"),
        "Re" => ("mi", "ℜ"),
        "Im" => ("mi", "ℑ"),
        _ => return None,
    })
}

fn space(name: &str) -> Option<&'static str> {
    Some(match name {
        "," | "thinspace" => "0.1667em",
        ":" | ">" | "medspace" => "0.2222em",
        ";" | "thickspace" => "0.2778em",
        " " => "0.25em",
        "quad" => "1em",
        "qquad" => "2em",
        _ => return None,
    })
}

fn accent(name: &str) -> Option<&'static str> {
    Some(match name {
        "hat" | "widehat" => "ˆ",
        "bar" | "overline" => "¯",
        "dot" => "˙",
        "ddot" => "¨",
        "tilde" | "widetilde" => "˜",
        "vec" => "→",
        _ => return None,
    })
}

impl Parser {
    fn peek(&self) -> Option<char> {
        self.src.get(self.i).map(|&(_, c)| c)
    }

    fn peek_at(&self, k: usize) -> Option<char> {
        self.src.get(self.i + k).map(|&(_, c)| c)
    }

    /// Byte offset of the current position.
    fn pos(&self) -> usize {
        self.src.get(self.i).map_or(self.len, |&(b, _)| b)
    }

    fn skip_ws(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.i += 1;
        }
    }

    /// Read a command name after a backslash (the backslash is at `self.i`).
    /// Letters form a word; any other single character is its own name.
    fn command_name(&mut self) -> Result<String, MathError> {
        let at = self.pos();
        self.i += 1; // the backslash
        match self.peek() {
            None => Err(MathError::MissingArgument { command: "\\".to_string(), at }),
            Some(c) if c.is_ascii_alphabetic() => {
                let mut name = String::new();
                while let Some(c) = self.peek().filter(char::is_ascii_alphabetic) {
                    name.push(c);
                    self.i += 1;
                }
                Ok(name)
            }
            Some(c) => {
                self.i += 1;
                Ok(c.to_string())
            }
        }
    }

    /// Whether the input continues with `\name` (a whole command word).
    fn at_command(&self, name: &str) -> bool {
        if self.peek() != Some('\\') {
            return false;
        }
        let mut k = 1;
        for c in name.chars() {
            if self.peek_at(k) != Some(c) {
                return false;
            }
            k += 1;
        }
        let word = name.chars().all(|c| c.is_ascii_alphabetic());
        !(word && self.peek_at(k).is_some_and(|c| c.is_ascii_alphabetic()))
    }

    fn enter(&mut self) -> Result<(), MathError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH { Err(MathError::TooDeep { at: self.pos() }) } else { Ok(()) }
    }

    /// A row of atoms up to (not including) its terminator.
    fn row(&mut self, stop: Stop, v: Variant) -> Result<String, MathError> {
        self.enter()?;
        let mut out = String::new();
        loop {
            self.skip_ws();
            let Some(c) = self.peek() else {
                if stop == Stop::End {
                    break;
                }
                let expected = match stop {
                    Stop::Brace => "}",
                    Stop::Bracket => "]",
                    Stop::Right => "\\right",
                    Stop::Cell | Stop::End => "\\end",
                };
                return Err(MathError::Unclosed { expected: expected.to_string(), at: self.len });
            };
            match c {
                '}' if stop == Stop::Brace => break,
                ']' if stop == Stop::Bracket => break,
                '&' if stop == Stop::Cell => break,
                '\\' if stop == Stop::Right && self.at_command("right") => break,
                '\\' if stop == Stop::Cell && (self.at_command("\\") || self.at_command("end")) => {
                    break;
                }
                '}' | '&' => {
                    return Err(MathError::Unexpected { found: c.to_string(), at: self.pos() });
                }
                _ => {}
            }
            if self.at_command("right") {
                return Err(MathError::Unexpected { found: "\\right".into(), at: self.pos() });
            }
            if self.at_command("\\") || self.at_command("end") {
                let found = if self.at_command("end") { "\\end" } else { "\\\\" };
                return Err(MathError::Unexpected { found: found.into(), at: self.pos() });
            }
            let atom = self.atom(v)?;
            out.push_str(&atom);
        }
        self.depth -= 1;
        Ok(out)
    }

    /// A base with its scripts.
    fn atom(&mut self, v: Variant) -> Result<String, MathError> {
        if matches!(self.peek(), Some('^' | '_')) {
            // A script with no base, as in `{}^{2}` written `^{2}`.
            return self.scripts(String::from("<mrow></mrow>"), v);
        }
        self.apply = false;
        let base = self.base(v)?;
        // A function name (`\sin`) is followed by an invisible function
        // application, after its scripts (`\cos^{-1} x`).
        let apply = std::mem::take(&mut self.apply);
        if base.is_empty() {
            // `\displaystyle` and its kin set nothing; a script after them
            // is read as a script without a base.
            return Ok(base);
        }
        let mut out = self.scripts(base, v)?;
        if apply {
            out.push_str("<mo>&#x2061;</mo>");
        }
        Ok(out)
    }

    fn scripts(&mut self, base: String, v: Variant) -> Result<String, MathError> {
        let mut sub: Option<String> = None;
        let mut sup: Option<String> = None;
        loop {
            self.skip_ws();
            match self.peek() {
                Some(c @ ('^' | '_')) => {
                    let at = self.pos();
                    self.i += 1;
                    let slot = if c == '^' { &mut sup } else { &mut sub };
                    if slot.is_some() {
                        return Err(MathError::Unexpected { found: format!("second {c}"), at });
                    }
                    let arg = self.script_arg(c, v)?;
                    if c == '^' {
                        sup = Some(arg);
                    } else {
                        sub = Some(arg);
                    }
                }
                Some('\'') => {
                    let at = self.pos();
                    self.i += 1;
                    if sup.is_some() {
                        return Err(MathError::Unexpected { found: "second ^".into(), at });
                    }
                    sup = Some("<mo>′</mo>".to_string());
                }
                _ => break,
            }
        }
        Ok(match (sub, sup) {
            (None, None) => base,
            (Some(b), None) => format!("<msub>{base}<mrow>{b}</mrow></msub>"),
            (None, Some(p)) => format!("<msup>{base}<mrow>{p}</mrow></msup>"),
            (Some(b), Some(p)) => {
                format!("<msubsup>{base}<mrow>{b}</mrow><mrow>{p}</mrow></msubsup>")
            }
        })
    }

    /// The argument of `^` or `_`: a group or one token; a sign followed by
    /// one token (`z^-1`) is taken whole.
    fn script_arg(&mut self, c: char, v: Variant) -> Result<String, MathError> {
        self.skip_ws();
        match self.peek() {
            Some(s @ ('-' | '+')) => {
                self.i += 1;
                let sign = if s == '-' { "−" } else { "+" };
                let rest = self.arg(&c.to_string(), v)?;
                Ok(format!("<mo form=\"prefix\">{sign}</mo>{rest}"))
            }
            _ => self.arg(&c.to_string(), v),
        }
    }

    /// One argument: a `{…}` group or a single token (a digit, a letter, a
    /// command).
    fn arg(&mut self, command: &str, v: Variant) -> Result<String, MathError> {
        self.skip_ws();
        let at = self.pos();
        match self.peek() {
            None | Some('}' | '&' | '^' | '_' | ']') => {
                Err(MathError::MissingArgument { command: command.to_string(), at })
            }
            Some('{') => self.group(v),
            Some(c) if c.is_ascii_digit() => {
                self.i += 1;
                Ok(format!("<mn>{c}</mn>"))
            }
            Some(_) => {
                let b = self.base(v)?;
                if b.is_empty() {
                    Err(MathError::MissingArgument { command: command.to_string(), at })
                } else {
                    Ok(b)
                }
            }
        }
    }

    /// `{ row }` as one `<mrow>`.
    fn group(&mut self, v: Variant) -> Result<String, MathError> {
        self.i += 1; // '{'
        let inner = self.row(Stop::Brace, v)?;
        self.i += 1; // '}', which row() stopped at
        Ok(format!("<mrow>{inner}</mrow>"))
    }

    /// The raw text of a `{…}` group (for `\text`, `\begin`), braces nested.
    fn raw_group(&mut self, command: &str) -> Result<String, MathError> {
        self.skip_ws();
        if self.peek() != Some('{') {
            return Err(MathError::MissingArgument { command: command.into(), at: self.pos() });
        }
        self.i += 1;
        let mut level = 0usize;
        let mut s = String::new();
        loop {
            match self.peek() {
                None => {
                    return Err(MathError::Unclosed { expected: "}".into(), at: self.len });
                }
                Some('}') if level == 0 => {
                    self.i += 1;
                    return Ok(s);
                }
                Some(c) => {
                    if c == '{' {
                        level += 1;
                    } else if c == '}' {
                        level -= 1;
                    } else if c == '\\' {
                        // `\{`, `\}`, `\\` and `\ ` inside text stand for the character.
                        if let Some(n) = self.peek_at(1) {
                            if matches!(n, '{' | '}' | '\\' | ' ' | '%' | '&' | '_' | '#' | '$') {
                                s.push(n);
                                self.i += 2;
                                continue;
                            }
                        }
                    }
                    s.push(c);
                    self.i += 1;
                }
            }
        }
    }

    fn letter(c: char, v: Variant) -> String {
        match v {
            Variant::Normal => format!("<mi>{}</mi>", escape_html(&c.to_string())),
            Variant::Roman => format!("<mi mathvariant=\"normal\">{c}</mi>"),
            Variant::Bold => format!("<mi mathvariant=\"bold\">{c}</mi>"),
            Variant::Script => format!("<mi mathvariant=\"script\">{c}</mi>"),
        }
    }

    /// A base: number, letter(s), operator, group or command. Returns an
    /// empty string for commands that produce nothing (`\displaystyle`).
    fn base(&mut self, v: Variant) -> Result<String, MathError> {
        let at = self.pos();
        let Some(c) = self.peek() else {
            return Err(MathError::MissingArgument { command: "atom".into(), at });
        };
        if c.is_ascii_digit() || (c == '.' && self.peek_at(1).is_some_and(|d| d.is_ascii_digit())) {
            let mut n = String::new();
            let mut dot = false;
            while let Some(d) = self.peek() {
                if d.is_ascii_digit() {
                    n.push(d);
                } else if d == '.' && !dot && self.peek_at(1).is_some_and(|e| e.is_ascii_digit()) {
                    dot = true;
                    n.push(d);
                } else {
                    break;
                }
                self.i += 1;
            }
            return Ok(format!("<mn>{n}</mn>"));
        }
        if c.is_alphabetic() {
            self.i += 1;
            if v == Variant::Roman {
                // Upright text: a run of letters is one word.
                let mut w = c.to_string();
                while let Some(d) = self.peek().filter(|d| d.is_alphabetic()) {
                    w.push(d);
                    self.i += 1;
                }
                return Ok(if w.chars().count() == 1 {
                    Self::letter(c, v)
                } else {
                    format!("<mi>{w}</mi>")
                });
            }
            return Ok(Self::letter(c, v));
        }
        match c {
            '{' => return self.group(v),
            '\\' => return self.command(v),
            '~' => {
                self.i += 1;
                return Ok("<mspace width=\"0.25em\"></mspace>".to_string());
            }
            _ => {}
        }
        self.i += 1;
        let op = match c {
            '-' => "−".to_string(),
            '*' => "∗".to_string(),
            '(' | ')' | '[' | ']' | '|' => {
                return Ok(format!("<mo stretchy=\"false\">{c}</mo>"));
            }
            '<' => "&lt;".to_string(),
            '>' => "&gt;".to_string(),
            '"' => "&quot;".to_string(),
            '#' | '$' | '%' => {
                return Err(MathError::Unexpected { found: c.to_string(), at });
            }
            _ => escape_html(&c.to_string()),
        };
        Ok(format!("<mo>{op}</mo>"))
    }

    fn command(&mut self, v: Variant) -> Result<String, MathError> {
        let at = self.pos();
        let name = self.command_name()?;
        let name = name.as_str();
        if let Some((ch, upright)) = greek(name) {
            return Ok(if upright || v == Variant::Roman {
                format!("<mi mathvariant=\"normal\">{ch}</mi>")
            } else {
                format!("<mi>{ch}</mi>")
            });
        }
        if function(name) {
            self.apply = true;
            return Ok(format!("<mi>{name}</mi>"));
        }
        if let Some((el, content)) = symbol(name) {
            return Ok(format!("<{el}>{content}</{el}>"));
        }
        if let Some(w) = space(name) {
            return Ok(format!("<mspace width=\"{w}\"></mspace>"));
        }
        if let Some(mark) = accent(name) {
            let base = self.arg(&format!("\\{name}"), v)?;
            return Ok(format!(
                "<mover accent=\"true\">{base}<mo stretchy=\"false\">{mark}</mo></mover>"
            ));
        }
        match name {
            "!" | "negthinspace" => Ok("<mspace width=\"-0.1667em\"></mspace>".to_string()),
            "frac" | "dfrac" | "tfrac" => {
                let num = self.arg("\\frac", v)?;
                let den = self.arg("\\frac", v)?;
                Ok(format!("<mfrac>{num}{den}</mfrac>"))
            }
            "sqrt" => {
                self.skip_ws();
                if self.peek() == Some('[') {
                    self.enter()?;
                    self.i += 1;
                    let index = self.row(Stop::Bracket, v)?;
                    self.i += 1; // ']'
                    self.depth -= 1;
                    let radicand = self.arg("\\sqrt", v)?;
                    Ok(format!("<mroot>{radicand}<mrow>{index}</mrow></mroot>"))
                } else {
                    let radicand = self.arg("\\sqrt", v)?;
                    Ok(format!("<msqrt>{radicand}</msqrt>"))
                }
            }
            "left" => {
                let open = self.delimiter("\\left")?;
                let inner = self.row(Stop::Right, v)?;
                self.command_name()?; // `right`, which row() stopped at
                let close = self.delimiter("\\right")?;
                Ok(format!("<mrow>{open}{inner}{close}</mrow>"))
            }
            "big" | "Big" | "bigg" | "Bigg" | "bigl" | "bigr" | "Bigl" | "Bigr" => {
                // A fixed larger delimiter; MathML sets it at its natural size.
                let d = self.delimiter(&format!("\\{name}"))?;
                Ok(d.replace("stretchy=\"true\"", "stretchy=\"false\""))
            }
            "text" | "textrm" | "textit" | "textbf" | "mbox" => {
                let t = self.raw_group(&format!("\\{name}"))?;
                Ok(format!("<mtext>{}</mtext>", escape_html(&t)))
            }
            "mathrm" => self.styled(Variant::Roman, "\\mathrm"),
            "mathbf" | "boldsymbol" => self.styled(Variant::Bold, "\\mathbf"),
            "mathcal" | "mathscr" => self.styled(Variant::Script, "\\mathcal"),
            "mathit" => self.styled(Variant::Normal, "\\mathit"),
            "operatorname" => {
                let t = self.raw_group("\\operatorname")?;
                self.apply = true;
                Ok(format!("<mi>{}</mi>", escape_html(t.trim())))
            }
            "displaystyle" | "textstyle" | "limits" | "nolimits" => Ok(String::new()),
            "begin" => self.environment(at),
            _ => Err(MathError::UnknownCommand { name: name.to_string(), at }),
        }
    }

    fn styled(&mut self, v: Variant, command: &str) -> Result<String, MathError> {
        self.skip_ws();
        if self.peek() == Some('{') { self.group(v) } else { self.arg(command, v) }
    }

    /// The delimiter after `\left` or `\right`, as a stretchy `<mo>`.
    fn delimiter(&mut self, command: &str) -> Result<String, MathError> {
        self.skip_ws();
        let at = self.pos();
        let Some(c) = self.peek() else {
            return Err(MathError::MissingArgument { command: command.into(), at });
        };
        let d = match c {
            '.' => {
                self.i += 1;
                return Ok(String::new());
            }
            '(' | ')' | '[' | ']' | '|' | '/' => {
                self.i += 1;
                c.to_string()
            }
            '<' | '>' => {
                self.i += 1;
                (if c == '<' { "⟨" } else { "⟩" }).to_string()
            }
            '\\' => {
                let name = self.command_name()?;
                match name.as_str() {
                    "{" | "lbrace" => "{".into(),
                    "}" | "rbrace" => "}".into(),
                    "|" | "Vert" | "lVert" | "rVert" => "‖".into(),
                    "vert" | "lvert" | "rvert" => "|".into(),
                    "langle" => "⟨".into(),
                    "rangle" => "⟩".into(),
                    "lfloor" => "⌊".into(),
                    "rfloor" => "⌋".into(),
                    "lceil" => "⌈".into(),
                    "rceil" => "⌉".into(),
                    _ => return Err(MathError::UnknownCommand { name, at }),
                }
            }
            _ => {
                return Err(MathError::Unexpected { found: c.to_string(), at });
            }
        };
        Ok(format!("<mo fence=\"true\" stretchy=\"true\">{d}</mo>"))
    }

    /// `\begin{env} … \end{env}` for the matrix-like environments.
    fn environment(&mut self, at: usize) -> Result<String, MathError> {
        let name = self.raw_group("\\begin")?;
        let (open, close, align) = match name.as_str() {
            "matrix" => ("", "", ""),
            "pmatrix" => ("(", ")", ""),
            "bmatrix" => ("[", "]", ""),
            "vmatrix" => ("|", "|", ""),
            "aligned" | "align" | "align*" | "split" | "gathered" => {
                ("", "", " columnalign=\"right left\"")
            }
            "cases" => ("{", "", " columnalign=\"left left\""),
            _ => return Err(MathError::UnknownEnvironment { name, at }),
        };
        self.enter()?;
        let mut rows: Vec<Vec<String>> = vec![Vec::new()];
        loop {
            let cell = self.row(Stop::Cell, Variant::Normal)?;
            let end = if self.peek() == Some('&') {
                self.i += 1;
                CellEnd::Amp
            } else if self.at_command("\\") {
                self.i += 2;
                CellEnd::NewRow
            } else {
                CellEnd::End
            };
            if let Some(r) = rows.last_mut() {
                r.push(cell);
            }
            match end {
                CellEnd::Amp => {}
                CellEnd::NewRow => rows.push(Vec::new()),
                CellEnd::End => break,
            }
        }
        let end_at = self.pos();
        self.command_name()?; // `end`, which row() stopped at
        let closing = self.raw_group("\\end")?;
        if closing != name {
            return Err(MathError::Unclosed { expected: format!("\\end{{{name}}}"), at: end_at });
        }
        self.depth -= 1;
        // A trailing `\\` leaves an empty last row; drop it.
        if rows.len() > 1 && rows.last().is_some_and(|r| r.len() == 1 && r[0].is_empty()) {
            rows.pop();
        }
        let mut t = format!("<mtable{align}>");
        for r in rows {
            t.push_str("<mtr>");
            for c in r {
                t.push_str("<mtd><mrow>");
                t.push_str(&c);
                t.push_str("</mrow></mtd>");
            }
            t.push_str("</mtr>");
        }
        t.push_str("</mtable>");
        let fence = |d: &str| {
            if d.is_empty() {
                String::new()
            } else {
                format!("<mo fence=\"true\" stretchy=\"true\">{d}</mo>")
            }
        };
        Ok(format!("<mrow>{}{t}{}</mrow>", fence(open), fence(close)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(s: &str) -> String {
        match latex_to_mathml(s, MathStyle::Inline) {
            Ok(x) => x
                .trim_start_matches("<math xmlns=\"http://www.w3.org/1998/Math/MathML\"><mrow>")
                .trim_end_matches("</mrow></math>")
                .to_string(),
            Err(e) => format!("error: {e}"),
        }
    }

    #[test]
    fn numbers_identifiers_operators() {
        assert_eq!(m("1.867"), "<mn>1.867</mn>");
        assert_eq!(m("2.5.3"), "<mn>2.5</mn><mn>.3</mn>");
        assert_eq!(m("a+b"), "<mi>a</mi><mo>+</mo><mi>b</mi>");
        assert_eq!(m("x - 1"), "<mi>x</mi><mo>−</mo><mn>1</mn>");
        assert_eq!(m("a < b"), "<mi>a</mi><mo>&lt;</mo><mi>b</mi>");
        assert_eq!(
            m("(z)"),
            "<mo stretchy=\"false\">(</mo><mi>z</mi><mo stretchy=\"false\">)</mo>"
        );
    }

    #[test]
    fn scripts() {
        assert_eq!(m("K_T"), "<msub><mi>K</mi><mrow><mi>T</mi></mrow></msub>");
        assert_eq!(
            m("z^{-1}"),
            "<msup><mi>z</mi><mrow><mrow><mo>−</mo><mn>1</mn></mrow></mrow></msup>"
        );
        assert_eq!(
            m("z^-1"),
            "<msup><mi>z</mi><mrow><mo form=\"prefix\">−</mo><mn>1</mn></mrow></msup>"
        );
        assert_eq!(
            m("x_1^2"),
            "<msubsup><mi>x</mi><mrow><mn>1</mn></mrow><mrow><mn>2</mn></mrow></msubsup>"
        );
        assert_eq!(m("x^2_1"), m("x_1^2"));
        // TeX takes one digit: 10^23 is 10² followed by 3.
        assert_eq!(m("10^23"), "<msup><mn>10</mn><mrow><mn>2</mn></mrow></msup><mn>3</mn>");
        assert!(m("x^2^3").starts_with("error: unexpected `second ^`"));
        assert!(m("x^").starts_with("error: `^` needs an argument"));
    }

    #[test]
    fn fractions_roots_fences() {
        assert_eq!(
            m(r"\frac{a}{b}"),
            "<mfrac><mrow><mi>a</mi></mrow><mrow><mi>b</mi></mrow></mfrac>"
        );
        assert_eq!(m(r"\frac12"), "<mfrac><mn>1</mn><mn>2</mn></mfrac>");
        assert_eq!(m(r"\sqrt{x}"), "<msqrt><mrow><mi>x</mi></mrow></msqrt>");
        assert_eq!(
            m(r"\sqrt[3]{x}"),
            "<mroot><mrow><mi>x</mi></mrow><mrow><mn>3</mn></mrow></mroot>"
        );
        assert_eq!(
            m(r"\left( x \right)"),
            "<mrow><mo fence=\"true\" stretchy=\"true\">(</mo><mi>x</mi>\
             <mo fence=\"true\" stretchy=\"true\">)</mo></mrow>"
        );
        assert_eq!(
            m(r"\left. x \right|"),
            "<mrow><mi>x</mi><mo fence=\"true\" stretchy=\"true\">|</mo></mrow>"
        );
        assert!(m(r"\left( x").starts_with("error: expected `\\right`"));
        assert!(m(r"x \right)").starts_with("error: unexpected `\\right`"));
    }

    #[test]
    fn commands() {
        assert_eq!(m(r"\omega_n"), "<msub><mi>ω</mi><mrow><mi>n</mi></mrow></msub>");
        assert_eq!(m(r"\Theta"), "<mi mathvariant=\"normal\">Θ</mi>");
        assert_eq!(m(r"\cdot\times\approx"), "<mo>⋅</mo><mo>×</mo><mo>≈</mo>");
        assert_eq!(m(r"\sin x"), "<mi>sin</mi><mo>&#x2061;</mo><mi>x</mi>");
        assert_eq!(
            m(r"\cos^{-1}\zeta"),
            "<msup><mi>cos</mi><mrow><mrow><mo>−</mo><mn>1</mn></mrow></mrow></msup>\
             <mo>&#x2061;</mo><mi>ζ</mi>"
        );
        assert_eq!(m(r"\,"), "<mspace width=\"0.1667em\"></mspace>");
        assert_eq!(
            m(r"\mathrm{rad/s}"),
            "<mrow><mi>rad</mi><mo>/</mo><mi mathvariant=\"normal\">s</mi></mrow>"
        );
        assert_eq!(m(r"\mathrm{e}"), "<mrow><mi mathvariant=\"normal\">e</mi></mrow>");
        assert_eq!(m(r"\text{a < b}"), "<mtext>a &lt; b</mtext>");
        assert_eq!(
            m(r"\hat{R}_p"),
            "<msub><mover accent=\"true\"><mrow><mi>R</mi></mrow><mo stretchy=\"false\">ˆ</mo></mover>\
             <mrow><mi>p</mi></mrow></msub>"
        );
        assert_eq!(m(r"\foo"), "error: unknown LaTeX command `\\foo` at byte 0");
        assert_eq!(m(r"a \sinx"), "error: unknown LaTeX command `\\sinx` at byte 2");
    }

    #[test]
    fn environments() {
        assert_eq!(
            m(r"\begin{bmatrix} a & b \\ c & d \end{bmatrix}"),
            "<mrow><mo fence=\"true\" stretchy=\"true\">[</mo><mtable>\
             <mtr><mtd><mrow><mi>a</mi></mrow></mtd><mtd><mrow><mi>b</mi></mrow></mtd></mtr>\
             <mtr><mtd><mrow><mi>c</mi></mrow></mtd><mtd><mrow><mi>d</mi></mrow></mtd></mtr>\
             </mtable><mo fence=\"true\" stretchy=\"true\">]</mo></mrow>"
        );
        assert!(m(r"\begin{foo} a \end{foo}").starts_with("error: unknown LaTeX environment"));
        assert!(
            m(r"\begin{matrix} a \end{pmatrix}").starts_with("error: expected `\\end{matrix}`")
        );
        assert!(m(r"a & b").starts_with("error: unexpected `&`"));
    }

    #[test]
    fn unbalanced_and_deep() {
        assert_eq!(m("{a"), "error: expected `}` at byte 2");
        assert_eq!(m("a}"), "error: unexpected `}` at byte 1");
        let deep = "{".repeat(200) + &"}".repeat(200);
        assert!(m(&deep).starts_with("error: formula nested too deeply"));
        assert_eq!(m("\\"), "error: `\\` needs an argument at byte 0");
    }

    #[test]
    fn block_style() {
        let b = latex_to_mathml("x", MathStyle::Block).unwrap_or_default();
        assert!(
            b.starts_with("<math xmlns=\"http://www.w3.org/1998/Math/MathML\" display=\"block\">")
        );
    }
}
