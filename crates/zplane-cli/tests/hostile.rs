//! Hostile input: every reproducer of the bounded-work checklist, run through
//! the built binary with a timeout and a cap on the output it may print.
//!
//! Each case states its exit status and a piece of the message; an input
//! refused by a limit must name the limit. Expected values are closed forms
//! worked in the comments.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest any case may run.
const TIMEOUT: Duration = Duration::from_secs(10);

/// Most bytes any case may print on stdout or stderr.
const OUTPUT_CAP: u64 = 1 << 20;

#[derive(Debug)]
struct Run {
    code: i32,
    stdout: String,
    stderr: String,
    took: Duration,
}

/// Runs the binary with `args` (and `env`), killing it after [`TIMEOUT`]
/// and reading at most [`OUTPUT_CAP`] bytes of each stream.
fn run_env(args: &[&str], env: &[(&str, &str)]) -> Run {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_zplane"))
        .args(args)
        .envs(env.iter().copied())
        .env("RUST_BACKTRACE", "1")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the zplane binary runs");
    let capped = |r: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut buf = Vec::new();
            if let Some(r) = r {
                let mut r = r.take(OUTPUT_CAP + 1);
                let _ = r.read_to_end(&mut buf);
                // Drain the rest so that the child is never blocked on a pipe.
                let _ = std::io::copy(&mut r.into_inner(), &mut std::io::sink());
            }
            buf
        })
    };
    let out = capped(child.stdout.take().map(|s| Box::new(s) as Box<dyn Read + Send>));
    let err = capped(child.stderr.take().map(|s| Box::new(s) as Box<dyn Read + Send>));
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            panic!("{args:?}: still running after {TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let (out, err) = (out.join().expect("stdout"), err.join().expect("stderr"));
    assert!(out.len() as u64 <= OUTPUT_CAP, "{args:?}: more than {OUTPUT_CAP} bytes on stdout");
    assert!(err.len() as u64 <= OUTPUT_CAP, "{args:?}: more than {OUTPUT_CAP} bytes on stderr");
    Run {
        code: status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out).into_owned(),
        stderr: String::from_utf8_lossy(&err).into_owned(),
        took: start.elapsed(),
    }
}

fn run(args: &[&str]) -> Run {
    run_env(args, &[])
}

/// A bad input: exit 2, one `error:` message containing `what`, no panic.
fn refused(args: &[&str], what: &str) -> Run {
    let r = run(args);
    let shown: Vec<&str> = args.iter().map(|a| if a.len() > 60 { &a[..60] } else { a }).collect();
    assert_eq!(r.code, 2, "{shown:?}: {}", r.stderr);
    assert!(r.stdout.is_empty(), "{shown:?}: {}", r.stdout);
    assert!(r.stderr.starts_with("error:"), "{shown:?}: {}", r.stderr);
    assert!(r.stderr.contains(what), "{shown:?}: expected {what:?} in {}", r.stderr);
    assert!(!r.stderr.contains("panicked") && !r.stderr.contains("internal"), "{}", r.stderr);
    r
}

/// A good input: exit 0.
fn accepted(args: &[&str]) -> Run {
    let r = run(args);
    let shown: Vec<&str> = args.iter().map(|a| if a.len() > 60 { &a[..60] } else { a }).collect();
    assert_eq!(r.code, 0, "{shown:?}: {}", r.stderr);
    r
}

fn nested(depth: usize, inner: &str) -> String {
    format!("{}{inner}{}", "(".repeat(depth), ")".repeat(depth))
}

#[test]
fn long_sums_are_read() {
    // Σ_{k=1}^{10000} z = 10000 z.
    let sum = vec!["z"; 10_000].join(" + ");
    let r = accepted(&["tf", &sum]);
    assert!(r.stdout.contains("G(z) = 10000z"), "{}", r.stdout);
    // 10000 z - 1 has the one root 1/10000.
    let r = accepted(&["--json", "roots", &format!("{sum} - 1")]);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).expect("JSON");
    assert_eq!(v["roots"][0]["exact"], "0.0001", "{}", r.stdout);
}

#[test]
fn deep_nesting_is_refused_with_the_limit() {
    let deep = nested(6000, "z");
    refused(&["tf", &deep], "nesting limit");
    refused(&["roots", &deep], "nesting limit");
    refused(&["tf", &format!("z {}z", "-".repeat(6000))], "nesting limit");
    // At the limit (200 levels) the expression is read: ((…(z)…)) = z.
    let r = accepted(&["tf", &nested(200, "z")]);
    assert!(r.stdout.contains("G(z) = z"), "{}", r.stdout);
    // The same in a diagram block.
    let dir = tempdir("nesting");
    let file = dir.join("deep.zpd");
    let text =
        format!("input R\nsampler R* R\nblock G R* = {}\noutput Y G\n", nested(6000, "1/(s + 1)"));
    std::fs::write(&file, text).expect("write the diagram");
    refused(&["diagram", file.to_str().expect("path")], "nesting limit");
}

#[test]
fn degree_after_expansion_is_refused_before_expanding() {
    let r = refused(&["roots", "(z^10000)^10000"], "degree limit of 10000");
    assert!(r.took < Duration::from_secs(2), "{:?}", r.took);
    refused(&["tf", "((z + 1)^100)^101"], "degree limit");
    refused(&["tf", "(z + 1)^10000"], "work limit");
}

#[test]
fn malformed_and_oversized_literals() {
    refused(&["tf", "1.2.3"], "second decimal point");
    let long = format!("1.{}", "3".repeat(10_000));
    refused(&["tf", &long], "limit is 1000 digits");
    refused(&["roots", &format!("z - {long}")], "limit is 1000 digits");
}

#[test]
fn files_are_read_up_to_the_input_limit() {
    let r = refused(&["diagram", "/dev/zero"], "input limit of 1048576 bytes");
    assert!(r.took < Duration::from_secs(5), "{:?}", r.took);
}

#[test]
fn dead_time_is_bounded_in_samples() {
    // 1e9 s at T = 0.1 s is 10^10 sample periods.
    refused(&["c2d", "1/(s + 1)", "--T", "0.1", "--delay", "1e9"], "delay limit of 1000");
    // 100 s at T = 0.1 s is exactly 1000 periods: accepted.
    accepted(&["c2d", "1/(s + 1)", "--T", "0.1", "--delay", "100"]);
}

#[test]
fn step_samples_are_fast_and_bounded() {
    // Ten thousand samples of y(k) = 1 - 0.9^k in milliseconds, not minutes.
    let r = accepted(&["step", "0.1/(z - 0.9)", "--n", "10000"]);
    assert!(r.took < Duration::from_secs(3), "{:?}", r.took);
    assert!(r.stdout.contains("samples in floating point"), "{}", &r.stdout[..200]);
    // Past 100 samples they are computed in f64, each within the stated bound
    // of the closed form 1 - 0.9^k.
    let r = accepted(&["--json", "step", "0.1/(z - 0.9)", "--n", "200"]);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).expect("JSON");
    let bound = v["y_error_bound"].as_f64().expect("a bound");
    assert!(bound > 0.0 && bound < 1e-6, "{bound}");
    for (k, y) in v["y"].as_array().expect("samples").iter().enumerate() {
        let want = 1.0 - 0.9f64.powi(k as i32);
        let got = y.as_f64().expect("a number");
        assert!((got - want).abs() <= bound + 1e-15, "y({k}) = {got}, want {want}");
    }
    assert!(v["y_exact"].is_null());
    refused(&["step", "0.1/(z - 0.9)", "--n", "1000000"], "100000");
    // 2^k passes the largest f64 (about 2^1024) at k = 1024: an error, not NaN.
    refused(&["step", "1/(z - 2)", "--n", "2000"], "y(1024) overflows");
    refused(&["step", "0.1/(z - 0.9)", "--n", "5000", "--exact"], "exact-samples limit is 1000");
    refused(&["invz", "z/(z - 0.9)", "--n", "5000"], "exact-samples limit is 1000");
}

#[test]
fn roots_degree_is_bounded() {
    // (z + 1)^1500 is refused by the parser's work estimate before it is expanded.
    let r = refused(&["roots", "(z + 1)^1500"], "work limit");
    assert!(r.took < Duration::from_secs(2), "{:?}", r.took);
    refused(&["roots", "z^10000 - 1"], "command degree limit of 1000");
    let p: Vec<String> = (0..=5000).map(|k| format!("{}z^{k}", k % 7 + 1)).collect();
    refused(&["roots", &p.join(" + ")], "degree 5000");
    // The zeros and poles of tf, c2d, step… are roots too.
    refused(&["tf", "1/(z^10000 - 1)"], "denominator has degree 10000");
    refused(&["step", "1/(z^1001 - 0.5)"], "command degree limit");
}

#[test]
fn duplicate_parameters_are_refused() {
    refused(&["tf", "K/(z - 1)", "--param", "K,K"], "'K' is declared twice");
}

#[test]
fn motor_parameters_that_break_the_derivation() {
    let r = refused(&["motor", "--set", "T=1000"], "not finite");
    assert!(r.stderr.contains("--set T=1000"), "{}", r.stderr);
    let r = refused(&["motor", "--set", "T=1e-300"], "--set T=1e-300");
    assert!(r.stderr.contains("sample period is too short"), "{}", r.stderr);
    assert!(!r.stderr.contains("`duration`"), "{}", r.stderr);
}

#[test]
fn motor_report_is_not_overwritten_silently() {
    let dir = tempdir("motor-out");
    let d = dir.to_str().expect("path");
    accepted(&["motor", "--out", d]);
    refused(&["motor", "--out", d], "already exists");
    accepted(&["motor", "--out", d, "--force"]);
}

#[test]
fn a_panic_is_reported_without_a_backtrace() {
    // The binary panics on purpose under this variable (debug builds only).
    let r = run_env(&["tf", "z"], &[("ZPLANE_TEST_INTERNAL_PANIC", "1")]);
    if cfg!(debug_assertions) {
        assert_eq!(r.code, 1, "{r:?}");
        assert!(r.stderr.starts_with("error: internal: deliberate panic"), "{}", r.stderr);
        assert!(!r.stderr.contains("backtrace") && !r.stderr.contains("panicked"), "{}", r.stderr);
        assert_eq!(r.stderr.lines().count(), 1, "{}", r.stderr);
    }
}

/// A fresh directory under cargo's temporary directory for tests.
fn tempdir(name: &str) -> std::path::PathBuf {
    let d = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("hostile-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("create the directory");
    d
}

#[test]
fn exact_algebra_at_degree_1000_is_bounded() {
    // A binomial is decided by Capelli's criterion (1/2 is no p-th power),
    // z^1000 - 1 by its cyclotomic factors (one per divisor of 1000: 16).
    let r = accepted(&["factor", "z^1000 - 0.5"]);
    assert!(r.stdout.contains("is irreducible over the rationals"), "{}", r.stdout);
    let r = accepted(&["factor", "--json", "z^1000 - 1"]);
    assert_eq!(r.stdout.matches("\"multiplicity\"").count(), 16, "{}", r.stdout);
    // With a parameter that does not occur, the exact tables' work limit
    // applies as without it.
    refused(&["stability", "z^1000 - 0.5", "--param", "K"], "table work limit");
}

#[test]
fn a_repeated_block_pole_after_a_hold_is_one_pole() {
    // Zoh maps the pole -1 of (s + 1)^60 to e^{-T}, sixty times (closed
    // form); e^{-0.1} = 0.904837418... The f64 roots of the expanded
    // denominator scattered them over a disc of radius 0.9.
    let d = tempdir("block60");
    let f = d.join("d.txt");
    std::fs::write(
        &f,
        "period 0.1\ninput R\nsampler R* R\nhold H R*\nblock G H = 1/(s + 1)^60\noutput Y G\n",
    )
    .expect("write the diagram");
    let r = accepted(&["diagram", f.to_str().expect("a UTF-8 path")]);
    assert!(r.stdout.contains("poles  0.904837 (×60)"), "{}", r.stdout);
}

#[test]
fn symbolic_tables_have_a_work_limit() {
    // n = 100, coefficients linear in K: floor(101^3 / 2) · (101 + 1)
    // = 515150 · 102 = 52545300 per table, weighted 1 + 1 + 2 for Jury,
    // Raible and Routh: 210181200 > 4 · 10^6 (the estimate of docs/cli.md).
    let r = refused(
        &["stability", "z^100 + K z^3 + 0.5 z + 0.1", "--param", "K"],
        "symbolic table work limit",
    );
    assert!(r.stderr.contains("210181200"), "{}", r.stderr);
    // n = 60: 113490 · 62 = 7036380 per table, over the limit for Routh
    // alone (weight 2) and for all three; the message names the tests.
    let r = refused(
        &["stability", "z^60 + K z^3 + 0.5 z + 0.1", "--param", "K"],
        "symbolic table work limit",
    );
    assert!(
        r.stderr.contains("28145520") && r.stderr.contains("jury, raible, routh"),
        "{}",
        r.stderr
    );
    let r = refused(
        &["stability", "z^60 + K z^3 + 0.5 z + 0.1", "--param", "K", "--test", "routh"],
        "symbolic table work limit",
    );
    assert!(r.stderr.contains("14072760"), "{}", r.stderr);
    // Degree 10: 665 · 12 = 7980, well inside; answered.
    accepted(&["stability", "z^10 + K z^3 + 0.5 z + 0.1", "--param", "K", "--test", "jury"]);
}

/// The symbolic Routh table ran past 20 s at n = 12 (27 s): its rows
/// switched to the division-free form, whose degrees in K grow like the
/// Fibonacci numbers (225 at n = 12). The textbook entries, reduced
/// rational functions, have degree about the row's index. The regions'
/// ends are those of a root scan (benches/peers/stability_param_region_mpmath.py:
/// mpmath polyroots at 50 digits, bisection on K): n = 12: -0.476708761312
/// < K < 0.460856668296; n = 30: -0.476620442446 < K < 0.407524959898.
/// All three tests answer, and agree (the command fails if they do not).
/// The ends print to six significant digits, trailing zeros dropped
/// (-0.476620 is `-0.47662`).
#[test]
fn symbolic_routh_answers_where_the_rows_used_to_explode() {
    for (n, lo, hi) in [(12, "-0.476709", "0.460857"), (30, "-0.47662", "0.407525")] {
        let p = format!("z^{n} + K z^3 + 0.5 z + 0.1");
        let r = accepted(&["stability", &p, "--param", "K", "--verdict"]);
        let v = r.stdout.lines().find(|l| l.starts_with("verdict:")).unwrap_or_default();
        assert!(
            v.contains(&format!("≈ {lo} < K <"))
                && v.contains(&format!("≈ {hi} (the tests agree)")),
            "{v}"
        );
        assert!(r.took < Duration::from_secs(8), "n = {n}: {:?}", r.took);
    }
}

#[test]
fn equations_are_bounded() {
    // 100000 primes (an argument may hold at most 128 KiB): an order far
    // above 1000, refused with the limit.
    let primes = format!("y{} = u", "'".repeat(100_000));
    let r = refused(&["tf", &primes], "above the limit of 1000");
    assert!(r.took < Duration::from_secs(5), "{:?}", r.took);
    // Powers of powers and long products of big powers: the size limit.
    refused(&["tf", "((2^400)^400)^400 y' + y = u"], "size limit");
    let product = format!("{} y' + y = u", vec!["(2^400)"; 10_000].join(" "));
    let r = refused(&["tf", &product], "size limit");
    assert!(r.took < Duration::from_secs(5), "{:?}", r.took);
    // A long sum of small terms is read: 10000 y' + y = u is 0.0001/(s + 0.0001).
    let sum = format!("{} + y = u", vec!["y'"; 10_000].join(" + "));
    let r = accepted(&["tf", &sum]);
    assert!(r.stdout.contains("0.0001"), "{}", r.stdout);
}

#[test]
fn tf_of_a_large_exact_polynomial_does_not_factor_it() {
    // Degree 600, coefficients (k mod 997 + 1)/(k mod 991 + 2): some 8 KB.
    // Above degree 300 tf shows the poles from the square-free parts solved
    // numerically instead of factoring over Q (8 s in release before); all
    // 600 poles are listed (the degree: every root of the denominator).
    let den: Vec<String> =
        (0..=600).rev().map(|k| format!("{}/{} z^{k}", k % 997 + 1, k % 991 + 2)).collect();
    let text = format!("1/({})", den.join(" + "));
    assert!(text.len() > 8000);
    let r = accepted(&["tf", "--json", &text]);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).expect("JSON");
    assert_eq!(v["poles"].as_array().map(Vec::len), Some(600), "{}", &r.stdout[..200]);
    assert!(r.took < Duration::from_secs(5), "{:?}", r.took);
}

#[test]
fn a_region_in_two_parameters_is_bad_input() {
    // The region is a set of values of one parameter; K and T both occur.
    let r = refused(
        &["stability", "z^3 + K z^2 + T z + 0.1", "--param", "K,T"],
        "depends on 2 parameters (K, T)",
    );
    assert!(r.stderr.contains("exactly one"), "{}", r.stderr);
    // A declared parameter that does not occur does not count: z^2 + K z + 0.5
    // is stable for -1.5 < K < 1.5 (Jury: |0.5| < 1, 1 ± K + 0.5 > 0).
    let r = accepted(&["stability", "z^2 + K z + 0.5", "--param", "K,T", "--test", "jury"]);
    assert!(r.stdout.contains("-1.5 < K < 1.5"), "{}", r.stdout);
}

#[test]
fn a_random_degree_100_integer_polynomial_is_answered() {
    // sum_k ((7919 k mod 97) - 48) z^k, k = 0..100: a singular Jury table.
    // mpmath's roots at 200 digits (benches/peers/singular_jury_counts.py):
    // 46 outside, 54 inside, none on the circle.
    let p: Vec<String> = (0..=100).map(|k| format!("{}z^{k}", (k * 7919) % 97 - 48)).collect();
    let p = p.join(" + ");
    let r = accepted(&["stability", &p, "--verdict"]);
    assert!(r.stdout.contains("verdict: unstable: 46 roots outside"), "{}", r.stdout);
    let r = accepted(&["stability", &p]);
    assert!(
        r.stdout.contains("verdict: unstable: 46 roots outside (the tests agree)"),
        "{}",
        r.stdout
    );
}

#[test]
fn long_symbolic_entries_are_shown_with_their_size() {
    // The Jury table of z^30 + K z^3 + 0.5 z + 0.1 printed 6.5 MB: its
    // symbolic entries reach 37,000 characters. Shown, each entry longer than
    // 200 characters is its head and its size.
    let r =
        accepted(&["stability", "z^30 + K z^3 + 0.5 z + 0.1", "--param", "K", "--test", "jury"]);
    assert!(r.stdout.len() < 400_000, "{} bytes", r.stdout.len());
    assert!(r.stdout.contains(" characters)"), "{}", &r.stdout[..2000]);
    assert!(r.stdout.contains("verdict: stable for"), "{}", &r.stdout[r.stdout.len() - 500..]);
}

#[test]
fn json_tables_have_a_limit() {
    // prod_k (z ∓ (k mod 7 + 1)/(k mod 5 + 9)), k = 0..99: 156 MB of JSON
    // before; refused with the limit named. Every root has modulus at most
    // 7/9, so --verdict says stable.
    let p: String = (0..100)
        .map(|k| format!("(z {} {}/{})", if k % 2 == 0 { '-' } else { '+' }, k % 7 + 1, k % 5 + 9))
        .collect();
    let r = refused(&["--json", "stability", &p], "JSON table limit of 2^24 bits");
    assert!(r.took < Duration::from_secs(2), "{:?}", r.took);
    let r = accepted(&["--json", "stability", &p, "--verdict"]);
    assert!(r.stdout.contains("\"stable\""), "{}", r.stdout);
}
