//! Grouping numeric roots into the real factors the forms print: real roots,
//! conjugate pairs, and roots at the origin.

use num_complex::Complex64;
use zplane_poly::Root;

/// A root group of a real polynomial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Group {
    /// A real root `r` (not zero) with multiplicity.
    Real(f64, usize),
    /// A conjugate pair `r, conj(r)`, `r` with positive imaginary part, with multiplicity.
    Pair(Complex64, usize),
    /// A complex root without a partner (complex coefficients).
    Lone(Complex64, usize),
}

/// Splits roots into the count at the origin and the other groups.
pub(crate) fn group(roots: &[Root]) -> (usize, Vec<Group>) {
    let mut at_zero = 0;
    let mut out = Vec::new();
    let mut used = vec![false; roots.len()];
    for i in 0..roots.len() {
        if used[i] {
            continue;
        }
        used[i] = true;
        let r = roots[i];
        let v = r.value;
        if v.re == 0.0 && v.im == 0.0 {
            at_zero += r.multiplicity;
        } else if v.im == 0.0 {
            out.push(Group::Real(v.re, r.multiplicity));
        } else {
            let partner = (0..roots.len()).find(|&j| {
                !used[j]
                    && roots[j].multiplicity == r.multiplicity
                    && (roots[j].value - v.conj()).norm() <= 1e-12 * v.norm().max(1.0)
            });
            match partner {
                Some(j) => {
                    used[j] = true;
                    let top = if v.im > 0.0 { v } else { v.conj() };
                    out.push(Group::Pair(top, r.multiplicity));
                }
                None => out.push(Group::Lone(v, r.multiplicity)),
            }
        }
    }
    (at_zero, out)
}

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
