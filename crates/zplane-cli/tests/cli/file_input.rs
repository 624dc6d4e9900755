//! Expressions read from a file (`@FILE`) or standard input (`-`), under the
//! input-size limit.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

use num_bigint::BigInt;
use num_integer::Integer;

use crate::{Run, zplane, zplane_json};

/// A file under the test's scratch directory holding `text`.
fn scratch(name: &str, text: &[u8]) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("file_input_{name}"));
    std::fs::write(&path, text).expect("the scratch file is written");
    path
}

/// `@path` as an argument.
fn at(path: &std::path::Path) -> String {
    format!("@{}", path.display())
}

/// Runs `zplane` with `stdin` as its standard input.
fn zplane_stdin(args: &[&str], stdin: Stdio, feed: Option<&[u8]>) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_zplane"))
        .args(args)
        .stdin(if feed.is_some() { Stdio::piped() } else { stdin })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the zplane binary runs");
    if let Some(bytes) = feed {
        let mut pipe = child.stdin.take().expect("a piped stdin");
        // The command may stop reading early (the input limit); a broken
        // pipe is then expected.
        let _ = pipe.write_all(bytes);
    }
    let out = child.wait_with_output().expect("the zplane binary finishes");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The roots `r_j = (-1)^j a_j / b_j`, `b_j = 10000019 + 7919 j`,
/// `a_j = floor(b_j (j + 1) / 112)`, `j = 0 … 109`, as integer pairs
/// `(±a_j, b_j)`. Every `|r_j| < (j + 1)/112 < 1`, and they are distinct
/// (their moduli increase with `j`, since `a_j / b_j` is within `1/b_j` of
/// `(j + 1)/112`), so the monic polynomial with these roots is stable in `z`
/// and its roots are known by construction.
fn big_roots() -> Vec<(BigInt, BigInt)> {
    (0..110i64)
        .map(|j| {
            let b = 10_000_019 + 7919 * j;
            let a = b * (j + 1) / 112;
            (BigInt::from(if j % 2 == 0 { a } else { -a }), BigInt::from(b))
        })
        .collect()
}

/// The polynomial `prod (z - r_j)` written monic, one term per line, each
/// coefficient the exact fraction `c_k / D` with `prod (b_j z - a_j) = sum
/// c_k z^k` expanded here in integers and `D = prod b_j`: about 170 KB, more
/// than the 128 KB one command-line argument may hold on Linux.
fn big_polynomial_text() -> String {
    let mut c: Vec<BigInt> = vec![BigInt::from(1)]; // lowest power first
    let mut d = BigInt::from(1);
    for (a, b) in big_roots() {
        let mut next = vec![BigInt::from(0); c.len() + 1];
        for (k, ck) in c.iter().enumerate() {
            next[k + 1] += ck * &b;
            next[k] -= ck * &a;
        }
        c = next;
        d *= b;
    }
    let n = c.len() - 1;
    (0..=n)
        .rev()
        .map(|k| {
            let sign = if c[k] < BigInt::from(0) { '-' } else { '+' };
            format!("{sign} {}/{d} z^{k}\n", c[k].magnitude())
        })
        .collect()
}

/// `a/b` in lowest terms, `b > 0`.
fn reduced(a: BigInt, b: BigInt) -> (BigInt, BigInt) {
    let g = a.gcd(&b);
    let (a, b) = (a / &g, b / &g);
    if b < BigInt::from(0) { (-a, -b) } else { (a, b) }
}

/// An exact value as the command prints it: a fraction `p/q`, or a finite
/// decimal (`-0.25`) where the value is one.
fn exact_value(text: &str) -> (BigInt, BigInt) {
    let int = |s: &str| s.parse::<BigInt>().unwrap_or_else(|e| panic!("{text}: {e}"));
    if let Some((p, q)) = text.split_once('/') {
        return reduced(int(p), int(q));
    }
    match text.split_once('.') {
        Some((whole, frac)) => {
            let scale = BigInt::from(10).pow(u32::try_from(frac.len()).unwrap_or(u32::MAX));
            reduced(int(&format!("{whole}{frac}")), scale)
        }
        None => (int(text), BigInt::from(1)),
    }
}

#[test]
fn a_large_exact_polynomial_from_a_file_through_stability_and_roots() {
    let text = big_polynomial_text();
    assert!(text.len() > 128 * 1024, "{} bytes", text.len());
    let file = scratch("big.txt", text.as_bytes());
    let file = at(&file);

    // Stable by construction: every root inside the unit circle.
    let v = zplane_json(&["stability", "--verdict", &file]);
    assert_eq!(v["verdict"], "stable", "{v}");
    assert_eq!(v["outside"], 0);
    assert_eq!(v["on_boundary"], 0);

    // The 110 roots, each exact and simple: the reduced fractions a_j/b_j.
    let v = zplane_json(&["roots", &file]);
    let roots = v["roots"].as_array().expect("a list of roots");
    let mut got: Vec<(BigInt, BigInt)> = roots
        .iter()
        .map(|r| {
            assert_eq!(r["multiplicity"], 1, "{r}");
            assert_eq!(r["im"], 0.0, "{r}");
            exact_value(r["exact"].as_str().expect("an exact root"))
        })
        .collect();
    let mut want: Vec<(BigInt, BigInt)> =
        big_roots().into_iter().map(|(a, b)| reduced(a, b)).collect();
    got.sort();
    want.sort();
    assert_eq!(got, want);
}

#[test]
fn every_expression_command_reads_its_argument_from_a_file_and_stdin() {
    // Each command prints the same from `@FILE` and from `-` as from the
    // argument itself.
    let cases: [&[&str]; 16] = [
        &["roots", "z^3 - 2.4z^2 + z - 0.4"],
        &["factor", "z^3 - 2.4z^2 + z - 0.4"],
        &["stability", "z^3 - 2.4z^2 + z - 0.4"],
        &["tf", "(z - 0.5)/(z^2 - 1.2z + 0.35)"],
        &["w", "0.368/(z - 0.368)", "--T", "1"],
        &["unw", "(1 - w)/(w + 1)"],
        &["c2d", "1/(s + 1)", "--T", "0.1"],
        &["d2c", "0.1/(z - 0.9)", "--T", "0.1"],
        &["step", "0.1/(z - 0.9)", "--n", "5"],
        &["invz", "0.1z/((z - 1)(z - 0.9))", "--n", "5"],
        &["rlocus", "z/((z - 1)(z - 0.368))"],
        &["bode", "0.1/(z - 0.9)", "--T", "0.1"],
        &["pzmap", "(z - 0.5)/(z^2 - 1.2z + 0.35)"],
        &["period", "1/(s + 1)"],
        &["ztrans", "exp(-t)", "--T", "0.1"],
        &["iztrans", "z/(z - 0.5)"],
    ];
    for (i, case) in cases.iter().enumerate() {
        let direct = zplane(case);
        assert_eq!(direct.code, 0, "{case:?}: {direct:?}");
        // The expression on two lines of a file, with a final newline.
        let expr = case[1].replacen(' ', "\n", 1) + "\n";
        let file = at(&scratch(&format!("cmd{i}.txt"), expr.as_bytes()));
        let mut args = case.to_vec();
        args[1] = &file;
        let from_file = zplane(&args);
        assert_eq!(from_file.code, 0, "{args:?}: {from_file:?}");
        assert_eq!(from_file.stdout, direct.stdout, "{args:?}");
        args[1] = "-";
        let from_stdin = zplane_stdin(&args, Stdio::null(), Some(expr.as_bytes()));
        assert_eq!(from_stdin.code, 0, "{args:?}: {from_stdin:?}");
        assert_eq!(from_stdin.stdout, direct.stdout, "{args:?}");
    }
}

#[test]
fn a_diagram_reads_from_stdin() {
    let root = crate::workspace_root();
    let path = root.join("examples/diagrams/4.3.6.zpd");
    let direct = zplane(&["diagram", path.to_str().expect("a UTF-8 path")]);
    assert_eq!(direct.code, 0, "{direct:?}");
    let text = std::fs::read(&path).expect("the example diagram");
    let r = zplane_stdin(&["diagram", "-"], Stdio::null(), Some(&text));
    assert_eq!(r.code, 0, "{r:?}");
    assert_eq!(r.stdout, direct.stdout);
}

#[test]
fn dev_zero_stops_at_the_input_limit() {
    let r = zplane(&["roots", "@/dev/zero"]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(
        r.stderr.starts_with("error: /dev/zero is longer than the input limit of 1048576 bytes"),
        "{}",
        r.stderr
    );
    let zero = std::fs::File::open("/dev/zero").expect("/dev/zero");
    let r = zplane_stdin(&["stability", "-"], Stdio::from(zero), None);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(
        r.stderr.starts_with("error: stdin is longer than the input limit of 1048576 bytes"),
        "{}",
        r.stderr
    );
    // Exactly 1 MiB is read: a polynomial padded with spaces to the limit.
    let mut padded = b"z - 0.5".to_vec();
    padded.resize(1 << 20, b' ');
    let r = zplane_stdin(&["roots", "-"], Stdio::null(), Some(&padded));
    assert_eq!(r.code, 0, "{r:?}");
    padded.push(b' ');
    let r = zplane_stdin(&["roots", "-"], Stdio::null(), Some(&padded));
    assert_eq!(r.code, 2, "{r:?}");
    assert!(r.stderr.contains("input limit of 1048576 bytes"), "{}", r.stderr);
}

#[test]
fn missing_empty_and_binary_files_are_bad_input() {
    let missing = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("file_input_no_such_file.txt");
    let r = zplane(&["tf", &at(&missing)]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(
        r.stderr.starts_with(&format!("error: cannot read {}: ", missing.display()))
            && r.stderr.contains("expected an expression for <expr>"),
        "{}",
        r.stderr
    );
    let r = zplane_stdin(&["roots", "-"], Stdio::null(), None);
    assert_eq!(r.code, 2, "{r:?}");
    assert_eq!(r.stderr, "error: stdin is empty; expected an expression for <poly>\n");
    let blank = scratch("blank.txt", b"  \n\n");
    let r = zplane(&["roots", &at(&blank)]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(r.stderr.contains("is empty; expected an expression for <poly>"), "{}", r.stderr);
    let binary = scratch("binary.txt", b"z - 1\xff\n");
    let r = zplane(&["roots", &at(&binary)]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(r.stderr.contains("is not UTF-8 text (invalid byte at offset 5)"), "{}", r.stderr);
    let r = zplane(&["roots", "@"]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(r.stderr.contains("'@' without a file name"), "{}", r.stderr);
}

#[test]
fn a_parse_error_in_a_file_names_the_file_line_and_column() {
    let file = scratch("typo.txt", "z^3 - 2.4z^2\n  + z - 0..4\n".as_bytes());
    let r = zplane(&["stability", &at(&file)]);
    assert_eq!(r.code, 2, "{r:?}");
    // `0..4`: the second '.' is the 11th character of line 2.
    let first = r.stderr.lines().next().unwrap_or("");
    assert!(
        first.starts_with(&format!(
            "error: in <poly> (read from {}), line 2, column 11: a second decimal point",
            file.display()
        )),
        "{}",
        r.stderr
    );
    // Only that line is shown, with the caret under the '.'.
    let shown: Vec<&str> = r.stderr.lines().skip(1).collect();
    assert_eq!(shown, ["    + z - 0..4", "            ^"], "{}", r.stderr);
}

#[test]
fn an_error_in_a_long_input_shows_an_excerpt() {
    // 30,000 terms `+ z`, then an unfinished `+`: the error is at the end,
    // and the excerpt is the last 60 characters before it.
    let long = format!("{} +", "z + ".repeat(30_000).trim_end_matches(" + "));
    let r = zplane(&["roots", &long]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(r.stderr.len() < 400, "{} bytes: {}", r.stderr.len(), r.stderr);
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert!(lines[0].contains(&format!("column {}:", long.chars().count() + 1)), "{}", lines[0]);
    assert!(lines[1].starts_with("  …") && lines[1].ends_with("z + z +"), "{}", lines[1]);
    // 60 characters of context after the ellipsis, then the caret.
    assert_eq!(lines[2], format!("  {}^", " ".repeat(61)));
}
