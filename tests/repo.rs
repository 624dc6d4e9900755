//! Facts about the repository that the documents promise.

const README: &str = include_str!("../README.md");
const CI: &str = include_str!("../.ci/run");

/// The README tells a newcomer to run the tests with exactly the command CI runs.
#[test]
fn readme_test_command_is_the_one_ci_runs() {
    let command = "cargo test --workspace";
    assert!(README.lines().any(|l| l.trim() == command), "README lacks `{command}`");
    assert!(CI.lines().any(|l| l.trim() == command), ".ci/run lacks `{command}`");
}

/// The README's main command runs the textbook example through the CLI package.
#[test]
fn readme_main_command_names_the_cli_package() {
    assert!(README.contains(r#"cargo run -p zplane-cli -- roots "z^3 - 2.4z^2 + z - 0.4""#));
}
