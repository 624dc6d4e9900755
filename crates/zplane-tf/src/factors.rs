//! The real factors the forms print: root groups (real roots, conjugate
//! pairs, roots at the origin) by `zplane-poly`'s one clustering rule, and
//! the joining of factor strings.

/// The clustering rule's groups of `zplane-poly` (real roots, conjugate
/// pairs, lone complex roots), under the names the forms use.
pub(crate) use zplane_poly::roots::{RootGroup as Group, group_conjugates as group};

/// `"(…)"` or `"(…)^m"`.
pub(crate) fn with_power(factor: String, m: usize, latex: bool) -> String {
    match (m, latex) {
        (1, _) => factor,
        (m, false) => format!("{factor}^{m}"),
        (m, true) => format!("{factor}^{{{m}}}"),
    }
}

/// Joins factor strings: `(a)(b)`, with a space after a bare variable (`z (z - 1)`).
pub(crate) fn join(factors: &[String]) -> String {
    let mut out = String::new();
    for f in factors {
        let opens = f.starts_with('(') || f.starts_with("\\left(");
        if !(out.is_empty() || out.ends_with(')') && opens) {
            out.push(' ');
        }
        out.push_str(f);
    }
    out
}

/// Whether a joined factor list needs parentheses as a denominator (a single
/// factor, even raised to a power, binds tighter than `/`).
pub(crate) fn is_product(factors: &[String]) -> bool {
    factors.len() > 1
}
