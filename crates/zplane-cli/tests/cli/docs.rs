//! Runs every example of `docs/cli.md`.
//!
//! An example is a fenced `console` block: lines beginning `$ zplane` are
//! commands (arguments split as a POSIX shell would for plain words and
//! quoted strings); the lines up to the next command are the expected
//! output, stdout then stderr. A last line `(exit status N)` states a
//! non-zero exit status; without it the command must succeed.

use crate::zplane;

const CLI_MD: &str = include_str!("../../../../docs/cli.md");

#[derive(Debug)]
struct Example {
    line: usize,
    args: Vec<String>,
    expected: String,
    code: i32,
}

/// Splits a command line into words: whitespace separates, `"..."` and
/// `'...'` quote (no escapes inside single quotes; `\"` and `\\` inside
/// double quotes).
fn split_words(s: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut cur = String::new();
    let mut in_word = false;
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' => {
                in_word = true;
                while let Some(c) = chars.next() {
                    match c {
                        '"' => break,
                        '\\' if matches!(chars.peek(), Some('"' | '\\')) => {
                            cur.push(chars.next().unwrap_or('\\'))
                        }
                        c => cur.push(c),
                    }
                }
            }
            '\'' => {
                in_word = true;
                for c in chars.by_ref() {
                    if c == '\'' {
                        break;
                    }
                    cur.push(c);
                }
            }
            c if c.is_whitespace() => {
                if in_word {
                    words.push(std::mem::take(&mut cur));
                    in_word = false;
                }
            }
            c => {
                in_word = true;
                cur.push(c);
            }
        }
    }
    if in_word {
        words.push(cur);
    }
    words
}

fn examples() -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    let mut in_console = false;
    for (i, line) in CLI_MD.lines().enumerate() {
        let trimmed = line.trim_end();
        if !in_console {
            if trimmed.starts_with("```console") {
                in_console = true;
            }
            continue;
        }
        if trimmed.starts_with("```") {
            in_console = false;
            continue;
        }
        if let Some(cmd) = trimmed.strip_prefix("$ ") {
            let mut args = split_words(cmd);
            assert_eq!(args.first().map(String::as_str), Some("zplane"), "line {}", i + 1);
            args.remove(0);
            out.push(Example { line: i + 1, args, expected: String::new(), code: 0 });
            continue;
        }
        let Some(ex) = out.last_mut() else {
            panic!("docs/cli.md line {}: output before any command", i + 1);
        };
        if let Some(n) = trimmed.strip_prefix("(exit status ").and_then(|s| s.strip_suffix(')')) {
            ex.code = n.parse().unwrap_or_else(|_| panic!("line {}: bad exit status", i + 1));
            continue;
        }
        ex.expected.push_str(trimmed);
        ex.expected.push('\n');
    }
    out
}

#[test]
fn every_example_in_the_cli_reference_runs_as_printed() {
    let examples = examples();
    assert!(examples.len() >= 5, "docs/cli.md has {} examples", examples.len());
    let mut failures = Vec::new();
    for ex in &examples {
        let args: Vec<&str> = ex.args.iter().map(String::as_str).collect();
        let r = zplane(&args);
        let got: String = format!("{}{}", r.stdout, r.stderr)
            .lines()
            .map(|l| format!("{}\n", l.trim_end()))
            .collect();
        if got != ex.expected || r.code != ex.code {
            failures.push(format!(
                "docs/cli.md line {}: zplane {:?}\n--- expected (exit {})\n{}--- got (exit {})\n{}",
                ex.line, ex.args, ex.code, ex.expected, r.code, got
            ));
        }
        if ex.code != 0 {
            assert!(r.stderr.starts_with("error:"), "line {}: {}", ex.line, r.stderr);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn words_split_like_a_shell() {
    assert_eq!(split_words(r#"zplane tf "(z - 1)/z" --T 0.1"#), ["zplane", "tf", "(z - 1)/z", "--T", "0.1"]);
    assert_eq!(split_words("a 'b c' \"\""), ["a", "b c", ""]);
}
