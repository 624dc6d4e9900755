//! What can go wrong in a command, and the exit status each case maps to.

use std::fmt;

use zplane::poly::{ParseError, PolyError};

/// A failed command: bad input (exit 2) or anything else (exit 1).
#[derive(Debug)]
pub(crate) enum CliError {
    /// An expression that does not parse or evaluate; printed with the input
    /// and a caret under the offending span.
    Parse {
        /// Which argument or flag the input came from (`<poly>`, `--T`).
        what: String,
        /// The text as given.
        input: String,
        /// Where and what.
        error: ParseError,
    },
    /// Input that parses but makes no sense for the command.
    BadInput {
        /// What was wrong and what was expected.
        message: String,
    },
    /// The command line itself (unknown flag, missing argument), as clap
    /// words it; its text already begins with `error:`.
    Usage(clap::Error),
    /// A computation that failed on good input.
    Failed {
        /// What failed.
        message: String,
    },
}

impl CliError {
    /// The process exit status for this error.
    pub(crate) fn exit_code(&self) -> i32 {
        match self {
            CliError::Parse { .. } | CliError::BadInput { .. } | CliError::Usage(_) => 2,
            CliError::Failed { .. } => 1,
        }
    }

    /// Bad input with a message.
    pub(crate) fn bad(message: impl Into<String>) -> Self {
        CliError::BadInput { message: message.into() }
    }

    /// The error of a command whose expression was read from `source`
    /// (`stdin`, a file's path; `None` when it was the argument itself): a
    /// parse error in it names where it was read from, as in
    /// `in <poly> (read from p.txt), line 2, column 5`.
    pub(crate) fn read_from(self, source: Option<String>) -> Self {
        match (self, source) {
            (CliError::Parse { what, input, error }, Some(src)) if !what.starts_with('-') => {
                CliError::Parse { what: format!("{what} (read from {src})"), input, error }
            }
            (e, _) => e,
        }
    }

    /// A parse error in the text given for `what`. The library's hint for
    /// an undeclared name ("declare it as a parameter") names the flag that
    /// declares one here.
    pub(crate) fn parse(what: &str, input: &str, mut error: ParseError) -> Self {
        error.message =
            error.message.replace("(declare it as a parameter)", "(declare it with --param)");
        CliError::Parse { what: what.to_string(), input: input.to_string(), error }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Parse { what, input, error } => {
                let (line, col, shown, at) = excerpt(input, error);
                match line {
                    Some(line) => writeln!(
                        f,
                        "error: in {what}, line {line}, column {col}: {}",
                        error.message
                    )?,
                    None => writeln!(f, "error: in {what}, column {col}: {}", error.message)?,
                }
                for line in at.render(&shown).lines() {
                    writeln!(f, "  {line}")?;
                }
                Ok(())
            }
            CliError::BadInput { message } => writeln!(f, "error: {message}"),
            CliError::Usage(e) => {
                let text = e.render().to_string();
                if text.starts_with("error:") {
                    f.write_str(&text)
                } else {
                    write!(f, "error: {text}")
                }
            }
            CliError::Failed { message } => writeln!(f, "error: {message}"),
        }
    }
}

/// Characters of the input line shown on either side of an error: a long
/// input (a file of one line, a 100 kB argument) shows this much context,
/// not all of itself.
const EXCERPT_CHARS: usize = 60;

/// Where a parse error is, for people: the line number when the input has
/// several lines (`None` for one), the column (counted in characters from
/// 1), and the text to show with the error's span in it — the line of the
/// error, cut to [`EXCERPT_CHARS`] characters either side of the span with
/// `…` where cut.
fn excerpt(input: &str, error: &ParseError) -> (Option<usize>, usize, String, ParseError) {
    let start = floor_char_boundary(input, error.start.min(input.len()));
    let end = floor_char_boundary(input, error.end.clamp(start, input.len()));
    let line_start = input[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = input[start..].find('\n').map_or(input.len(), |i| start + i);
    let line = input.contains('\n').then(|| input[..start].matches('\n').count() + 1);
    let col = input[line_start..start].chars().count() + 1;
    // A long span (a 10,000-letter name) is cut too.
    let span_cap = input[start..]
        .char_indices()
        .nth(2 * EXCERPT_CHARS)
        .map_or(input.len(), |(i, _)| start + i);
    let end = end.min(line_end).min(span_cap);
    // Cut the line to the context either side of the span.
    let from = input[line_start..start]
        .char_indices()
        .rev()
        .nth(EXCERPT_CHARS - 1)
        .map_or(line_start, |(i, _)| line_start + i);
    let to =
        input[end..line_end].char_indices().nth(EXCERPT_CHARS).map_or(line_end, |(i, _)| end + i);
    let head = if from > line_start { "…" } else { "" };
    let tail = if to < line_end { "…" } else { "" };
    let shown = format!("{head}{}{tail}", &input[from..to]);
    let at =
        ParseError::new(head.len() + start - from, head.len() + end - from, error.message.clone());
    (line, col, shown, at)
}

/// The largest character boundary of `s` at or below `i`.
fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl From<PolyError> for CliError {
    fn from(e: PolyError) -> Self {
        match e {
            PolyError::DivisionByZero | PolyError::Parse(_) => CliError::bad(e.to_string()),
            other => CliError::Failed { message: other.to_string() },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shown(input: &str, start: usize, end: usize) -> String {
        let e = CliError::Parse {
            what: "<expr>".into(),
            input: input.into(),
            error: ParseError::new(start, end, "expected x"),
        };
        e.to_string()
    }

    #[test]
    fn a_short_input_is_shown_whole() {
        assert_eq!(
            shown("(z - 1", 6, 6),
            "error: in <expr>, column 7: expected x\n  (z - 1\n        ^\n"
        );
    }

    #[test]
    fn excerpts_cut_on_characters_not_bytes() {
        // 100 two-byte letters, then the error at byte 200 (character 101).
        let input = format!("{}?{}", "é".repeat(100), "ü".repeat(100));
        let s = shown(&input, 200, 201);
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines[0], "error: in <expr>, column 101: expected x");
        assert_eq!(lines[1], format!("  …{}?{}…", "é".repeat(60), "ü".repeat(60)));
        assert_eq!(lines[2], format!("  {}^", " ".repeat(61)));
        // A span that starts inside a character is moved to its start.
        assert!(shown(&input, 199, 200).contains("column 100"), "{}", shown(&input, 199, 200));
    }

    #[test]
    fn a_multi_line_input_names_the_line() {
        let s = shown("z^2\n+ 1 +\n- z", 8, 9);
        assert_eq!(s, "error: in <expr>, line 2, column 5: expected x\n  + 1 +\n      ^\n");
    }
}
