//! The `zplane` command: transfer-function algebra for digital control from
//! the shell.
//!
//! Every command prints plain text for people, or one JSON object with
//! `--json` for tools (the shapes are a contract, documented in
//! `docs/cli.md`). Exit status: 0 on success, 2 for bad input (the message on
//! stderr begins `error:` and shows where the input is wrong), 1 for anything
//! else. A bad input never produces a panic or a backtrace.

mod analysis_cmd;
mod c2d_cmd;
mod diagram_cmd;
mod error;
mod factor_cmd;
mod input;
mod iztrans_cmd;
mod json;
mod layout;
mod motor_cmd;
mod num;
mod period_cmd;
mod pzmap_cmd;
mod roots_cmd;
mod show;
mod stability_cmd;
mod tf_cmd;
mod w_cmd;
mod ztrans_cmd;

use std::ffi::OsString;
use std::io::Write;

use clap::{Arg, ArgAction, Command};
use serde_json::Value;

use crate::error::CliError;

/// Where a command writes, and how: plain text, `--json` or `--latex`.
pub(crate) struct Output {
    /// One JSON object instead of text.
    pub(crate) json: bool,
    /// LaTeX instead of (or beside) text.
    pub(crate) latex: bool,
    /// What has been written so far.
    pub(crate) buf: String,
}

impl Output {
    /// Appends text as is.
    pub(crate) fn text(&mut self, s: &str) {
        self.buf.push_str(s);
    }
    /// Appends a line.
    pub(crate) fn line(&mut self, s: &str) {
        self.buf.push_str(s);
        self.buf.push('\n');
    }
    /// Writes the JSON object, pretty-printed.
    pub(crate) fn json(&mut self, v: &Value) {
        self.line(&json::pretty(v));
    }
}

/// The command-line grammar.
fn command() -> Command {
    Command::new("zplane")
        .version(env!("CARGO_PKG_VERSION"))
        .about("Symbolic-numeric transfer-function algebra for digital control")
        .subcommand_required(true)
        .arg_required_else_help(true)
        .arg(
            Arg::new("json")
                .long("json")
                .global(true)
                .action(ArgAction::SetTrue)
                .help("print one JSON object instead of text"),
        )
        .arg(
            Arg::new("latex")
                .long("latex")
                .global(true)
                .action(ArgAction::SetTrue)
                .help("print LaTeX"),
        )
        .subcommand(roots_cmd::command())
        .subcommand(factor_cmd::command())
        .subcommand(stability_cmd::command())
        .subcommand(tf_cmd::command())
        .subcommand(w_cmd::command_w())
        .subcommand(w_cmd::command_unw())
        .subcommand(c2d_cmd::command_c2d())
        .subcommand(c2d_cmd::command_d2c())
        .subcommand(analysis_cmd::command_step())
        .subcommand(analysis_cmd::command_invz())
        .subcommand(analysis_cmd::command_rlocus())
        .subcommand(analysis_cmd::command_bode())
        .subcommand(pzmap_cmd::command())
        .subcommand(diagram_cmd::command())
        .subcommand(period_cmd::command())
        .subcommand(motor_cmd::command())
        .subcommand(ztrans_cmd::command())
        .subcommand(iztrans_cmd::command())
}

/// Parses the arguments and runs the command, writing into `out`.
fn run(args: Vec<OsString>, out: &mut Output) -> Result<(), CliError> {
    let m = match command().try_get_matches_from(args) {
        Ok(m) => m,
        Err(e) => {
            use clap::error::ErrorKind;
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    out.text(&e.render().to_string());
                    Ok(())
                }
                // Help shown because nothing was asked for is still a usage error.
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    Err(CliError::bad(format!("a command was expected\n\n{}", e.render())))
                }
                _ => Err(CliError::Usage(e)),
            };
        }
    };
    let Some((name, sub)) = m.subcommand() else {
        return Err(CliError::bad("a command was expected; see zplane --help"));
    };
    out.json = sub.get_flag("json");
    out.latex = sub.get_flag("latex");
    dispatch(name, sub, out).map_err(|e| e.read_from(input::positional_source(sub)))
}

/// Runs the command `name` with its arguments.
fn dispatch(name: &str, sub: &clap::ArgMatches, out: &mut Output) -> Result<(), CliError> {
    match name {
        "roots" => roots_cmd::run(sub, out),
        "factor" => factor_cmd::run(sub, out),
        "stability" => stability_cmd::run(sub, out),
        "tf" => tf_cmd::run(sub, out),
        "w" => w_cmd::run_w(sub, out),
        "unw" => w_cmd::run_unw(sub, out),
        "c2d" => c2d_cmd::run_c2d(sub, out),
        "d2c" => c2d_cmd::run_d2c(sub, out),
        "step" => analysis_cmd::run_step(sub, out),
        "invz" => analysis_cmd::run_invz(sub, out),
        "rlocus" => analysis_cmd::run_rlocus(sub, out),
        "bode" => analysis_cmd::run_bode(sub, out),
        "pzmap" => pzmap_cmd::run(sub, out),
        "diagram" => diagram_cmd::run(sub, out),
        "period" => period_cmd::run(sub, out),
        "motor" => motor_cmd::run(sub, out),
        "ztrans" => ztrans_cmd::run(sub, out),
        "iztrans" => iztrans_cmd::run(sub, out),
        other => Err(CliError::bad(format!("unknown command '{other}'"))),
    }
}

/// The last line of defence: a panic prints one `error: internal:` line and
/// exits 1, without a backtrace.
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let payload = info.payload();
        let what = payload
            .downcast_ref::<&str>()
            .map(|s| (*s).to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".to_string());
        let at =
            info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        let _ = writeln!(std::io::stderr(), "error: internal: {what}{at}");
        std::process::exit(1);
    }));
}

/// Stack of the thread that runs the command. Every recursion on user input
/// is bounded (the parser's nesting limit); the large stack is a margin on
/// top of those limits, not a replacement for them.
const STACK_BYTES: usize = 256 << 20;

/// Runs the command and exits with its status.
fn run_and_exit(args: Vec<OsString>) {
    // A test of the panic hook (debug builds only): nothing on user input panics.
    if cfg!(debug_assertions) && std::env::var_os("ZPLANE_TEST_INTERNAL_PANIC").is_some() {
        panic!("deliberate panic to test the hook");
    }
    let mut out = Output { json: false, latex: false, buf: String::new() };
    let result = run(args, &mut out);
    // Write errors on stdout (a closed pipe) are not worth a message.
    let _ = std::io::stdout().lock().write_all(out.buf.as_bytes());
    match result {
        Ok(()) => std::process::exit(0),
        Err(e) => {
            let _ = std::io::stderr().lock().write_all(e.to_string().as_bytes());
            std::process::exit(e.exit_code());
        }
    }
}

fn main() {
    install_panic_hook();
    let args: Vec<OsString> = std::env::args_os().collect();
    let worker =
        std::thread::Builder::new().stack_size(STACK_BYTES).spawn(move || run_and_exit(args));
    let failed = match worker {
        Ok(handle) => handle.join().is_err(),
        Err(e) => {
            let _ = writeln!(std::io::stderr(), "error: internal: cannot start the command: {e}");
            true
        }
    };
    // The worker exits the process itself; a join error means it panicked,
    // and the hook has already reported it.
    std::process::exit(i32::from(failed));
}
