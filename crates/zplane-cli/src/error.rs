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
                let col = input.get(..error.start).map_or(error.start, |s| s.chars().count()) + 1;
                writeln!(f, "error: in {what}, column {col}: {}", error.message)?;
                for line in error.render(input).lines() {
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

impl From<PolyError> for CliError {
    fn from(e: PolyError) -> Self {
        match e {
            PolyError::DivisionByZero | PolyError::Parse(_) => CliError::bad(e.to_string()),
            other => CliError::Failed { message: other.to_string() },
        }
    }
}
