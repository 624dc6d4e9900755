//! Runs every example of `docs/cli.md`.
//!
//! An example is a fenced `console` block: lines beginning `$ zplane` are
//! commands (arguments split as a POSIX shell would for plain words and
//! quoted strings); the lines up to the next command are the expected
//! output, stdout then stderr. A last line `(exit status N)` states a
//! non-zero exit status; without it the command must succeed.

use crate::{workspace_root, zplane_in};

/// The pages whose `console` examples run here, by name.
const PAGES: [(&str, &str); 2] = [
    ("docs/cli.md", include_str!("../../../../docs/cli.md")),
    ("docs/poles-and-zeros.md", include_str!("../../../../docs/poles-and-zeros.md")),
];

const README: &str = include_str!("../../../../README.md");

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

fn examples(page: &str) -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    let mut in_console = false;
    for (i, line) in page.lines().enumerate() {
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
            panic!("line {}: output before any command", i + 1);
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

/// Runs every example of a page; returns the failures.
fn run_page(name: &str, page: &str) -> Vec<String> {
    let mut failures = Vec::new();
    for ex in &examples(page) {
        let args: Vec<&str> = ex.args.iter().map(String::as_str).collect();
        let r = zplane_in(&workspace_root(), &args);
        let got: String = format!("{}{}", r.stdout, r.stderr)
            .lines()
            .map(|l| format!("{}\n", l.trim_end()))
            .collect();
        if got != ex.expected || r.code != ex.code {
            failures.push(format!(
                "{name} line {}: zplane {:?}\n--- expected (exit {})\n{}--- got (exit {})\n{}",
                ex.line, ex.args, ex.code, ex.expected, r.code, got
            ));
        }
        if ex.code != 0 {
            assert!(r.stderr.starts_with("error:"), "{name} line {}: {}", ex.line, r.stderr);
        }
    }
    failures
}

#[test]
fn every_example_in_the_docs_runs_as_printed() {
    assert!(examples(PAGES[0].1).len() >= 10, "docs/cli.md has too few examples");
    let failures: Vec<String> =
        PAGES.iter().flat_map(|(name, page)| run_page(name, page)).collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The README shows the output of its first `zplane` command (the line
/// `cargo run -p zplane-cli -- <args>`) in the `text` block that follows
/// it; that block is what the command prints, or, when its last line is
/// `...`, the beginning of it.
#[test]
fn the_readme_shows_what_its_first_command_prints() {
    let prefix = "cargo run -p zplane-cli -- ";
    let at = README.find(prefix).expect("the README runs the zplane command");
    let line = README[at + prefix.len()..].lines().next().unwrap_or("");
    let words = split_words(line);
    let args: Vec<&str> = words.iter().map(String::as_str).collect();
    let rest = &README[at..];
    let start = rest.find("```text\n").expect("an output block") + "```text\n".len();
    let len = rest[start..].find("```").expect("a closed block");
    let shown = &rest[start..start + len];
    let r = zplane_in(&workspace_root(), &args);
    assert_eq!(r.code, 0, "{args:?}: {r:?}");
    match shown.strip_suffix("...\n") {
        Some(head) => assert!(r.stdout.starts_with(head), "{args:?}:\n{}", r.stdout),
        None => assert_eq!(r.stdout, shown, "{args:?}"),
    }
}

#[test]
fn words_split_like_a_shell() {
    assert_eq!(
        split_words(r#"zplane tf "(z - 1)/z" --T 0.1"#),
        ["zplane", "tf", "(z - 1)/z", "--T", "0.1"]
    );
    assert_eq!(split_words("a 'b c' \"\""), ["a", "b c", ""]);
}
