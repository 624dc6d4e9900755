//! Tests of the `zplane` binary, run as a process.

// c2d, d2c, step, invz, rlocus, bode and --param against the golden values.
mod conversions;

// The examples of docs/cli.md, run and compared with their printed output.
mod docs;

// Exit status and the `error:` message for bad input.
mod errors;

// Expressions from a file (`@FILE`) or standard input (`-`).
mod file_input;

// iztrans: the inverse of ztrans, round trips.
mod iztrans;

// The JSON shapes of the command-line contract.
mod json_shapes;

// Known constants in the analyses; rlocus --param.
mod known_constants;

// stability at the edges: singular tables, degree drops, unused parameters.
mod stability_edges;

// Snapshots of the plain output people read.
mod plain;

use std::process::Command;

/// What one run of the binary gave.
#[derive(Debug)]
pub(crate) struct Run {
    pub(crate) code: i32,
    pub(crate) stdout: String,
    pub(crate) stderr: String,
}

/// Runs `zplane` with the given arguments.
pub(crate) fn zplane(args: &[&str]) -> Run {
    zplane_in(std::path::Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// The workspace root, where the documented commands run (so that
/// `examples/diagrams/4.3.6.zpd` names the file it shows).
pub(crate) fn workspace_root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs `zplane` in the directory `dir`.
pub(crate) fn zplane_in(dir: &std::path::Path, args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_zplane"))
        .current_dir(dir)
        .args(args)
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("the zplane binary runs");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Runs `zplane --json ...`, checks success, and parses stdout.
pub(crate) fn zplane_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["--json"];
    all.extend_from_slice(args);
    let r = zplane(&all);
    assert_eq!(r.code, 0, "{args:?}: {r:?}");
    serde_json::from_str(&r.stdout).unwrap_or_else(|e| panic!("{args:?}: {e}: {}", r.stdout))
}
