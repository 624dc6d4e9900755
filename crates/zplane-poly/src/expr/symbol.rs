//! Names in LaTeX and MathML: `K_T` → `K_{T}`, `omega_n` → `\omega_{n}`,
//! `Kp` → `\mathrm{Kp}`; in MathML `<msub><mi>K</mi><mi>T</mi></msub>`.

const GREEK: [(&str, char); 30] = [
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("iota", 'ι'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("pi", 'π'),
    ("rho", 'ρ'),
    ("sigma", 'σ'),
    ("tau", 'τ'),
    ("upsilon", 'υ'),
    ("phi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
    ("Omega", 'Ω'),
    ("Gamma", 'Γ'),
    ("Delta", 'Δ'),
    ("Theta", 'Θ'),
    ("Lambda", 'Λ'),
    ("Phi", 'Φ'),
    ("Psi", 'Ψ'),
];

fn greek(s: &str) -> Option<char> {
    GREEK.iter().find(|(n, _)| *n == s).map(|(_, c)| *c)
}

/// The base and subscript of a name: `K_T` → (`K`, `T`), `K_a_b` → (`K`, `a,b`).
/// (A trailing `*` is taken off before, by [`star`].)
fn split(name: &str) -> (&str, Option<String>) {
    match name.split_once('_') {
        Some((base, sub)) if !base.is_empty() && !sub.is_empty() => {
            (base, Some(sub.replace('_', ",")))
        }
        _ => (name, None),
    }
}

fn base_latex(base: &str) -> String {
    if greek(base).is_some() {
        format!("\\{base}")
    } else if base.chars().count() > 1 {
        format!("\\mathrm{{{base}}}")
    } else {
        base.to_string()
    }
}

/// The name without a trailing `*`, and whether it had one (`I_a*`, a
/// loop's command; `E*`, a sampled signal).
fn star(name: &str) -> (&str, bool) {
    match name.strip_suffix('*') {
        Some(n) if !n.is_empty() => (n, true),
        _ => (name, false),
    }
}

/// The LaTeX form of a name with its base letter under `accent` (a LaTeX
/// command such as `\hat`, or none).
pub(crate) fn symbol_latex_with(name: &str, accent: Option<&str>) -> String {
    let (name, starred) = star(name);
    let (base, sub) = split(name);
    let mut s = base_latex(base);
    if let Some(a) = accent {
        s = format!("{a}{{{s}}}");
    }
    if let Some(sub) = sub {
        s = format!("{s}_{{{sub}}}");
    }
    if starred {
        s.push_str("^{*}");
    }
    s
}

/// The MathML form of a name with its base letter under `accent` (the
/// accent character, or none).
pub(crate) fn symbol_mathml_with(name: &str, accent: Option<char>) -> String {
    let (name, starred) = star(name);
    let (base, sub) = split(name);
    let mut b = mi(base);
    if let Some(a) = accent {
        b = format!("<mover accent=\"true\">{b}<mo>{a}</mo></mover>");
    }
    match (sub, starred) {
        (Some(sub), true) => format!("<msubsup>{b}{}<mo>*</mo></msubsup>", mi(&sub)),
        (Some(sub), false) => format!("<msub>{b}{}</msub>", mi(&sub)),
        (None, true) => format!("<msup>{b}<mo>*</mo></msup>"),
        (None, false) => b,
    }
}

/// The LaTeX form of a name: `K_T` → `K_{T}`, Greek names (`alpha`,
/// `omega_n`) as Greek letters, other multi-letter names upright
/// (`\mathrm{Kp}`), a trailing `*` as a superscript (`I_a*` → `I_{a}^{*}`).
///
/// ```
/// use zplane_poly::expr::symbol_latex;
/// assert_eq!(symbol_latex("I_a*"), "I_{a}^{*}");
/// assert_eq!(symbol_latex("K_T"), "K_{T}");
/// assert_eq!(symbol_latex("omega_n"), "\\omega_{n}");
/// assert_eq!(symbol_latex("Kp"), "\\mathrm{Kp}");
/// assert_eq!(symbol_latex("z"), "z");
/// ```
#[must_use]
pub fn symbol_latex(name: &str) -> String {
    symbol_latex_with(name, None)
}

fn mi(s: &str) -> String {
    match greek(s) {
        Some(c) => format!("<mi>{c}</mi>"),
        None => format!("<mi>{}</mi>", super::render::escape(s)),
    }
}

/// The MathML form of a name: `<mi>K</mi>`, `<msub><mi>K</mi><mi>T</mi></msub>`,
/// Greek names as Greek letters (`<mi>ω</mi>`), a trailing `*` as a
/// superscript.
///
/// ```
/// use zplane_poly::expr::symbol_mathml;
/// assert_eq!(symbol_mathml("I_a*"), "<msubsup><mi>I</mi><mi>a</mi><mo>*</mo></msubsup>");
/// assert_eq!(symbol_mathml("K_T"), "<msub><mi>K</mi><mi>T</mi></msub>");
/// assert_eq!(symbol_mathml("omega_n"), "<msub><mi>ω</mi><mi>n</mi></msub>");
/// ```
#[must_use]
pub fn symbol_mathml(name: &str) -> String {
    symbol_mathml_with(name, None)
}
