//! Names in LaTeX and MathML: `K_T` → `K_{T}`, `omega_n` → `\omega_{n}`,
//! `Kp` → `\mathrm{Kp}`, `G1` → `G_{1}`; in MathML
//! `<msub><mi>K</mi><mi>T</mi></msub>`, `<msub><mi>G</mi><mn>1</mn></msub>`.
//! The plain text of a name is the name itself.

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

/// The base and subscript of a name: `K_T` → (`K`, `T`), `K_a_b` → (`K`,
/// `a,b`); without `_`, trailing digits after letters are the subscript, as
/// SymPy prints `Symbol('G1')`: `G1` → (`G`, `1`), `omega12` → (`omega`,
/// `12`). (Trailing marks are taken off before, by [`marks`].)
fn split(name: &str) -> (&str, Option<String>) {
    match name.split_once('_') {
        Some((base, sub)) if !base.is_empty() && !sub.is_empty() => {
            (base, Some(sub.replace('_', ",")))
        }
        Some(_) => (name, None),
        None => {
            let base = name.trim_end_matches(|c: char| c.is_ascii_digit());
            if base.len() < name.len() && base.ends_with(char::is_alphabetic) {
                (base, Some(name[base.len()..].to_string()))
            } else {
                (name, None)
            }
        }
    }
}

/// The name of a Greek letter written as the letter itself (`δ` → `delta`).
fn greek_name(s: &str) -> Option<&'static str> {
    let mut chars = s.chars();
    let c = chars.next()?;
    if chars.next().is_some() {
        return None;
    }
    GREEK.iter().find(|(_, g)| *g == c).map(|(n, _)| *n)
}

fn base_latex(base: &str) -> String {
    if greek(base).is_some() {
        format!("\\{base}")
    } else if let Some(name) = greek_name(base) {
        // A Greek letter written as itself is its command too: `δ` → `\delta`.
        format!("\\{name}")
    } else if base.chars().count() > 1 {
        format!("\\mathrm{{{base}}}")
    } else {
        base.to_string()
    }
}

/// The name without its trailing marks, and the marks: `*` (`I_a*`, a
/// loop's command; `E*`, a sampled signal) and primes (`C'`), as the
/// names of block diagrams end.
fn marks(name: &str) -> (&str, &str) {
    let core = name.trim_end_matches(['*', '\'']);
    if core.is_empty() { (name, "") } else { (core, &name[core.len()..]) }
}

/// The LaTeX form of a name with its base letter under `accent` (a LaTeX
/// command such as `\hat`, or none).
pub(crate) fn symbol_latex_with(name: &str, accent: Option<&str>) -> String {
    let (name, marks) = marks(name);
    let (base, sub) = split(name);
    let mut s = base_latex(base);
    if let Some(a) = accent {
        s = format!("{a}{{{s}}}");
    }
    if let Some(sub) = sub {
        s = format!("{s}_{{{sub}}}");
    }
    if !marks.is_empty() {
        // `C'` stays `C'` (LaTeX's prime); a star is a superscript, `E^{*}`.
        let sup: String = marks.chars().map(|c| if c == '*' { "*" } else { "\\prime" }).collect();
        if marks.contains('*') { s.push_str(&format!("^{{{sup}}}")) } else { s.push_str(marks) }
    }
    s
}

/// A subscript in MathML: digits are a number (`<mn>1</mn>`), anything else
/// a name.
fn sub_mathml(sub: &str) -> String {
    if sub.chars().all(|c| c.is_ascii_digit()) { format!("<mn>{sub}</mn>") } else { mi(sub) }
}

/// The MathML form of a name with its base letter under `accent` (the
/// accent character, or none).
pub(crate) fn symbol_mathml_with(name: &str, accent: Option<char>) -> String {
    let (name, marks) = marks(name);
    let (base, sub) = split(name);
    let mut b = mi(base);
    if let Some(a) = accent {
        b = format!("<mover accent=\"true\">{b}<mo>{a}</mo></mover>");
    }
    let sup: Vec<String> = marks
        .chars()
        .map(|c| format!("<mo>{}</mo>", if c == '*' { '*' } else { '\u{2032}' }))
        .collect();
    let sup = if sup.len() > 1 { format!("<mrow>{}</mrow>", sup.concat()) } else { sup.concat() };
    match (sub, sup.is_empty()) {
        (Some(sub), false) => format!("<msubsup>{b}{}{sup}</msubsup>", sub_mathml(&sub)),
        (Some(sub), true) => format!("<msub>{b}{}</msub>", sub_mathml(&sub)),
        (None, false) => format!("<msup>{b}{sup}</msup>"),
        (None, true) => b,
    }
}

/// The LaTeX form of a name: `K_T` → `K_{T}`, Greek names (`alpha`,
/// `omega_n`) and Greek letters written as themselves (`δ`, `ω_m`) as
/// LaTeX's Greek letters, other multi-letter names upright
/// (`\mathrm{Kp}`), trailing digits as a subscript (`G1` → `G_{1}`, as
/// SymPy prints them), a trailing `*` as a superscript (`I_a*` →
/// `I_{a}^{*}`), a prime kept (`C'`).
///
/// ```
/// use zplane_poly::expr::symbol_latex;
/// assert_eq!(symbol_latex("I_a*"), "I_{a}^{*}");
/// assert_eq!(symbol_latex("K_T"), "K_{T}");
/// assert_eq!(symbol_latex("omega_n"), "\\omega_{n}");
/// assert_eq!(symbol_latex("ω_m"), "\\omega_{m}");
/// assert_eq!(symbol_latex("δ"), "\\delta");
/// assert_eq!(symbol_latex("Kp"), "\\mathrm{Kp}");
/// assert_eq!(symbol_latex("z"), "z");
/// assert_eq!(symbol_latex("G12"), "G_{12}");
/// assert_eq!(symbol_latex("Gh"), "\\mathrm{Gh}");
/// assert_eq!(symbol_latex("C'"), "C'");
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
/// Greek names as Greek letters (`<mi>ω</mi>`), digits of a subscript as a
/// number (`G1` → `<msub><mi>G</mi><mn>1</mn></msub>`), a trailing `*` or
/// prime as a superscript.
///
/// ```
/// use zplane_poly::expr::symbol_mathml;
/// assert_eq!(symbol_mathml("I_a*"), "<msubsup><mi>I</mi><mi>a</mi><mo>*</mo></msubsup>");
/// assert_eq!(symbol_mathml("K_T"), "<msub><mi>K</mi><mi>T</mi></msub>");
/// assert_eq!(symbol_mathml("omega_n"), "<msub><mi>ω</mi><mi>n</mi></msub>");
/// assert_eq!(symbol_mathml("G1"), "<msub><mi>G</mi><mn>1</mn></msub>");
/// assert_eq!(symbol_mathml("C'"), "<msup><mi>C</mi><mo>\u{2032}</mo></msup>");
/// ```
#[must_use]
pub fn symbol_mathml(name: &str) -> String {
    symbol_mathml_with(name, None)
}

#[cfg(test)]
mod tests {
    //! Names and concatenated names in the three notations; the expected
    //! strings are written out by hand: SymPy 1.12 prints `Symbol('G1')` as
    //! `G_{1}` and `Symbol('omega12')` as `\omega_{12}` (its MathML writes
    //! the digits as `<mi>`; here they are `<mn>`, as MathJax renders
    //! `G_{1}`), and the diagram names are those of the textbook's Examples
    //! 4.3.1–4.3.10 and the motor's Problem B-3.
    use super::super::{Expr, NumFormat};
    use super::{symbol_latex, symbol_mathml};

    fn all(e: &Expr) -> [String; 3] {
        let f = NumFormat::default();
        [e.text(&f), e.latex(&f), e.mathml(&f)]
    }

    #[test]
    fn trailing_digits_are_a_subscript() {
        assert_eq!(all(&Expr::symbol("G1")), ["G1", "G_{1}", "<msub><mi>G</mi><mn>1</mn></msub>"]);
        assert_eq!(symbol_latex("omega12"), "\\omega_{12}");
        assert_eq!(symbol_latex("Kp1"), "\\mathrm{Kp}_{1}");
        // Only after a letter, and not when the name has its own subscript.
        assert_eq!(symbol_latex("G1a"), "\\mathrm{G1a}");
        assert_eq!(symbol_latex("K_12"), "K_{12}");
        assert_eq!(symbol_mathml("K_12"), "<msub><mi>K</mi><mn>12</mn></msub>");
        assert_eq!(symbol_latex("x_"), "\\mathrm{x_}");
        // A starred name with digits: the sampled signal E1*.
        assert_eq!(symbol_latex("E1*"), "E_{1}^{*}");
        assert_eq!(symbol_mathml("E1*"), "<msubsup><mi>E</mi><mn>1</mn><mo>*</mo></msubsup>");
    }

    #[test]
    fn primes_and_stars_are_marks() {
        assert_eq!(symbol_latex("C'"), "C'");
        assert_eq!(symbol_latex("G_c''"), "G_{c}''");
        assert_eq!(symbol_latex("E*"), "E^{*}");
        assert_eq!(symbol_latex("E*'"), "E^{*\\prime}");
        assert_eq!(
            symbol_mathml("C''"),
            "<msup><mi>C</mi><mrow><mo>\u{2032}</mo><mo>\u{2032}</mo></mrow></msup>"
        );
        // A name of marks alone keeps them.
        assert_eq!(symbol_latex("*"), "*");
    }

    #[test]
    fn concatenated_names_bind_like_one_name() {
        let s = Expr::symbol;
        let z = || vec![s("z")];
        // RG1(z) of Example 4.3.9 and GhG(z) of Example 4.3.5.
        let rg1 = Expr::concat(vec![s("R"), s("G1")], false);
        assert_eq!(
            all(&rg1),
            ["RG1", "RG_{1}", "<mrow><mi>R</mi><msub><mi>G</mi><mn>1</mn></msub></mrow>"]
        );
        let ghg = Expr::apply_expr(Expr::concat(vec![s("Gh"), s("G")], false), z());
        assert_eq!(ghg.text(&NumFormat::default()), "GhG(z)");
        assert_eq!(ghg.latex(&NumFormat::default()), "\\mathrm{Gh}G(z)");
        // Applied concatenations in a product are juxtaposed like G(z)H(z).
        let p = Expr::product(vec![ghg.clone(), Expr::apply("R", z())]);
        assert_eq!(p.text(&NumFormat::default()), "GhG(z)R(z)");
        // A power of the whole is grouped; a power of a part is not.
        let gh = Expr::concat(vec![s("G"), s("H")], false);
        assert_eq!(Expr::pow(gh.clone(), 2).text(&NumFormat::default()), "(GH)^2");
        let g2h = Expr::concat(vec![Expr::pow(s("G"), 2), s("H")], false);
        assert_eq!(all(&g2h)[..2], ["G^2H", "G^{2}H"]);
        // A coefficient: 2GH, (1/3)GH in text, \frac{1}{3}GH in LaTeX.
        let c = Expr::concat(vec![Expr::int(2), s("G"), s("H")], false);
        assert_eq!(c.text(&NumFormat::default()), "2GH");
        let third = Expr::exact(crate::Q::new(1.into(), 3.into()));
        let c = Expr::concat(vec![third, s("G"), s("H")], false);
        assert_eq!(all(&c)[..2], ["(1/3)GH", "\\frac{1}{3}GH"]);
        // A LaTeX control word is kept apart from a following letter.
        let w = Expr::concat(vec![s("omega"), s("H"), s("omega"), s("G_c")], false);
        assert_eq!(w.latex(&NumFormat::default()), "\\omega H\\omega G_{c}");
        // Negated, it is subtracted whole: 1 - GH.
        let e = Expr::sum(vec![Expr::int(1), gh.negate()]);
        assert_eq!(all(&e)[..2], ["1 - GH", "1 - GH"]);
        // Dotted: G·H when GH is the name of another block.
        let d = Expr::concat(vec![s("G"), s("H")], true);
        assert_eq!(
            all(&d),
            ["G·H", "G \\cdot H", "<mrow><mi>G</mi><mo>\u{22c5}</mo><mi>H</mi></mrow>"]
        );
        // Symbols are renamed inside.
        let r = rg1.map_symbols(&mut |n| (n == "R").then(|| s("U")));
        assert_eq!(r.text(&NumFormat::default()), "UG1");
    }
}
