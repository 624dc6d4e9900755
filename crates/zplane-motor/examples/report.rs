//! Writes the case-study report: `cargo run -p zplane-motor --example report
//! -- DIR [NAME=VALUE …]` writes `DIR/index.html` for the seeds' motor, or
//! for the motor with the given parameters replaced (`Rp=5.2`), and prints
//! the page's path.

use std::process::ExitCode;

use zplane_motor::{DcMotor, report};

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let Some(dir) = args.next() else {
        eprintln!("usage: report DIR [NAME=VALUE ...]");
        return ExitCode::from(2);
    };
    let mut motor = DcMotor::default();
    for a in args {
        let Some((name, value)) = a.split_once('=') else {
            eprintln!("error: expected NAME=VALUE, found `{a}`");
            return ExitCode::from(2);
        };
        if let Err(e) = motor.set(name, value) {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    }
    match report::write_report(&motor, std::path::Path::new(&dir)) {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
