//! The inverse Z-transform in closed form, by partial fractions of `Y(z)/z`,
//! and the power series (long division) that checks it.
//!
//! Method (textbook §4.4, the partial-fraction and residue methods): expand
//! `Y(z)/z = Σ_p Σ_{j=1}^{m_p} A_{p,j} / (z - p)^j` and use the pairs
//! `z/(z - p)^j ↔ C(k, j-1) p^{k-j+1}` for `p ≠ 0` (so a simple pole gives
//! `A p^k`, a double pole `A k p^{k-1}`, and higher multiplicities the
//! binomial forms), and `z/z^j = z^{-(j-1)} ↔ δ(k - (j-1))` for the pole at
//! zero (finite-duration terms). Every term is valid for all `k ≥ 0` (the
//! binomial `C(k, j-1)` vanishes for `k < j-1`). A conjugate pair
//! `r e^{±jθ}` with coefficient polynomials `c(k)`, `c̄(k)` is written
//! `Σ_i 2|c_i| k^i r^k cos(kθ + arg c_i)` (amplitude form).
//!
//! Exactness: over [`Q`] the expansion of every rational pole is exact
//! ([`partial_fractions_exact`]) and so are its terms; the poles that are
//! not rational are expanded numerically. Over `f64` everything is numeric.

use std::fmt;

use num_complex::Complex64;
use num_traits::{One, Zero};
use zplane_poly::coeff::q_to_f64;
use zplane_poly::pfrac::{PoleTerms, partial_fractions, partial_fractions_exact};
use zplane_poly::{FieldCoeff, Poly, Q, ToComplex};

use zplane_poly::coeff::q_to_decimal;
use zplane_poly::expr::{Expr, NumFormat, SciStyle, format_real};

use super::num::{Num, sig_format};
use crate::domain::Z;
use crate::error::TfError;
use crate::tf::Tf;

/// One term of a closed-form sequence `y(k)`, valid for `k ≥ 0`.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::{inverse_z, InvzTerm, Num}, Tf, Z};
/// use zplane_poly::Q;
/// // z/(z - 0.5) ↔ 0.5^k (table pair): one geometric term, pole 1/2, coefficient 1.
/// let y = inverse_z(&Tf::<Z, Q>::parse("z/(z - 0.5)", Z::new(1.0))?)?;
/// let half = Num::Exact(Q::new(1.into(), 2.into()));
/// let one = Num::Exact(Q::from_integer(1.into()));
/// assert_eq!(y.terms(), [InvzTerm::Geometric { pole: half, coeffs: vec![one] }]);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum InvzTerm {
    /// `coeff · δ(k - delay)`: a finite-duration term from a pole at `z = 0`.
    Impulse {
        /// The sample at which the impulse sits.
        delay: usize,
        /// Its height.
        coeff: Num,
    },
    /// `(Σ_i coeffs[i] k^i) · pole^k` for a real pole (a polynomial in `k` of
    /// degree below the multiplicity).
    Geometric {
        /// The pole.
        pole: Num,
        /// Coefficients of the polynomial in `k`, ascending.
        coeffs: Vec<Num>,
    },
    /// `Σ_i amplitudes[i] k^i radius^k cos(angle k + phases[i])` for a
    /// conjugate pair of poles `radius e^{±j angle}`.
    Oscillation {
        /// Modulus `r` of the poles.
        radius: f64,
        /// Argument `θ` of the pole in the upper half plane, in radians per sample.
        angle: f64,
        /// Amplitudes, one per power of `k`, ascending.
        amplitudes: Vec<f64>,
        /// Phases in radians, one per power of `k`.
        phases: Vec<f64>,
    },
}

impl InvzTerm {
    /// The term's value at sample `k`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// // z/(z^2 + 1) ↔ sin(kπ/2): 0, 1, 0, -1, … (table pair).
    /// let y = inverse_z(&Tf::<Z, f64>::parse("z/(z^2 + 1)", Z::new(1.0))?)?;
    /// let t = &y.terms()[0];
    /// assert!((t.eval(1) - 1.0).abs() < 1e-12 && (t.eval(3) + 1.0).abs() < 1e-12);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn eval(&self, k: usize) -> f64 {
        let kf = k as f64;
        match self {
            InvzTerm::Impulse { delay, coeff } => {
                if *delay == k {
                    coeff.to_f64()
                } else {
                    0.0
                }
            }
            InvzTerm::Geometric { pole, coeffs } => {
                let c = coeffs.iter().rev().fold(0.0, |acc, a| acc * kf + a.to_f64());
                c * pole.to_f64().powf(kf)
            }
            InvzTerm::Oscillation { radius, angle, amplitudes, phases } => {
                let rk = radius.powf(kf);
                let mut s = 0.0;
                for (i, (a, ph)) in amplitudes.iter().zip(phases).enumerate() {
                    s += a * kf.powi(i as i32) * (angle * kf + ph).cos();
                }
                s * rk
            }
        }
    }

    /// The term's exact value at sample `k`, when the term is exact.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// use zplane_poly::Q;
    /// // z/(z - 0.5) ↔ 0.5^k: 1/8 at k = 3.
    /// let y = inverse_z(&Tf::<Z, Q>::parse("z/(z - 0.5)", Z::new(1.0))?)?;
    /// assert_eq!(y.terms()[0].eval_exact(3), Some(Q::new(1.into(), 8.into())));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn eval_exact(&self, k: usize) -> Option<Q> {
        match self {
            InvzTerm::Impulse { delay, coeff } => {
                let c = coeff.as_exact()?;
                Some(if *delay == k { c.clone() } else { Q::zero() })
            }
            InvzTerm::Geometric { pole, coeffs } => {
                let p = pole.as_exact()?;
                let kq = Q::from_integer(k.into());
                let mut c = Q::zero();
                for a in coeffs.iter().rev() {
                    c = c * &kq + a.as_exact()?;
                }
                Some(c * pow_q(p, k))
            }
            InvzTerm::Oscillation { .. } => None,
        }
    }

    /// Whether the term is exact.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// use zplane_poly::Q;
    /// let exact = inverse_z(&Tf::<Z, Q>::parse("z/(z - 0.5)", Z::new(1.0))?)?;
    /// assert!(exact.terms()[0].is_exact());
    /// // A conjugate pair is an oscillation, numeric.
    /// let osc = inverse_z(&Tf::<Z, Q>::parse("z/(z^2 + 1)", Z::new(1.0))?)?;
    /// assert!(!osc.terms()[0].is_exact());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn is_exact(&self) -> bool {
        match self {
            InvzTerm::Impulse { coeff, .. } => coeff.is_exact(),
            InvzTerm::Geometric { pole, coeffs } => {
                pole.is_exact() && coeffs.iter().all(Num::is_exact)
            }
            InvzTerm::Oscillation { .. } => false,
        }
    }

    fn sort_key(&self) -> (u8, f64) {
        match self {
            InvzTerm::Geometric { pole, .. } => (0, -pole.to_f64()),
            InvzTerm::Oscillation { radius, .. } => (1, -radius),
            InvzTerm::Impulse { delay, .. } => (2, *delay as f64),
        }
    }

    /// The term as a presentation tree, as it appears in the closed form
    /// ([`InverseZ::to_expr`]), floats rounded to `digits` significant
    /// digits (1 to 17): `c δ(k - d)` (an application of `δ`),
    /// `(Σ_i c_i k^i) p^k` (`p^k` a superscript; a pole that prints as `1`
    /// gives the polynomial alone), and `Σ_i a_i k^i r^k cos(θk + φ_i)`
    /// (`cos` a call). Exact coefficients stay exact (a fraction that is not
    /// a finite decimal is a fraction node, grouped before what it
    /// multiplies: `(4/3) δ(k)`); a float is the value its `digits`
    /// significant digits spell ([`format_real`]), so a float that rounds
    /// to `1` or `0` is left out as those are. The shapes are those of the
    /// symbolic closed form ([`SymInvzTerm::to_expr`]); render it with
    /// [`InverseZ::number_format`].
    ///
    /// [`SymInvzTerm::to_expr`]: super::invz_sym::SymInvzTerm::to_expr
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::{inverse_z, InverseZ}, Tf, Z};
    /// use zplane_poly::Q;
    /// // (z + 1)/(z(z - 0.5)) = 6 z/(z - 0.5) - 6 - 2 z^-1 (partial fractions by hand).
    /// let y = inverse_z(&Tf::<Z, Q>::parse("(z + 1)/(z(z - 0.5))", Z::new(1.0))?)?;
    /// let f = InverseZ::number_format();
    /// let text: Vec<String> = y.terms().iter().map(|t| t.to_expr(6).text(&f)).collect();
    /// assert_eq!(text, ["6(0.5)^k", "-6δ(k)", "-2δ(k - 1)"]);
    /// assert_eq!(y.terms()[1].to_expr(6).latex(&f), "-6 \\delta(k)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_expr(&self, digits: usize) -> Expr {
        Expr::sum(self.parts(digits))
    }

    /// The terms of the closed form this term gives (an oscillation gives
    /// one per power of `k`).
    fn parts(&self, digits: usize) -> Vec<Expr> {
        let k = || Expr::symbol("k");
        match self {
            InvzTerm::Impulse { delay, coeff } => {
                let at = Expr::sum(vec![k(), Expr::exact(-Q::from_integer((*delay).into()))]);
                vec![Expr::product(vec![num_factor(coeff, digits), Expr::apply("δ", vec![at])])]
            }
            InvzTerm::Geometric { pole, coeffs } => {
                let mut m = Vec::new();
                for (i, a) in coeffs.iter().enumerate().rev() {
                    m.push(Expr::product(vec![num_factor(a, digits), Expr::pow(k(), i as i64)]));
                }
                let p = num_expr(pole, digits);
                if p.is_one() {
                    return m;
                }
                let m = Expr::sum(m);
                if m.is_zero() {
                    return Vec::new();
                }
                vec![Expr::product(vec![m, Expr::script(p, None, Some(k()))])]
            }
            InvzTerm::Oscillation { radius, angle, amplitudes, phases } => {
                let r = rounded(*radius, digits);
                let rk = if r.is_one() { Expr::int(1) } else { Expr::script(r, None, Some(k())) };
                amplitudes
                    .iter()
                    .zip(phases)
                    .enumerate()
                    .rev()
                    .map(|(i, (a, ph))| {
                        let arg = Expr::sum(vec![
                            Expr::product(vec![rounded(*angle, digits), k()]),
                            rounded(*ph, digits),
                        ]);
                        Expr::product(vec![
                            rounded(*a, digits),
                            Expr::pow(k(), i as i64),
                            rk.clone(),
                            Expr::call("cos", arg),
                        ])
                    })
                    .collect()
            }
        }
    }
}

impl fmt::Display for InvzTerm {
    /// The term as it appears in the closed form ([`InverseZ`]'s
    /// `Display`), the plain text of [`to_expr`](Self::to_expr):
    /// `6(0.5)^k`, `-2 δ(k - 1)`; floats with six significant digits, or
    /// `{:.N}` significant digits.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// use zplane_poly::Q;
    /// // (z + 1)/(z(z - 0.5)) = 6 z/(z - 0.5) - 6 - 2 z^-1 (partial fractions by hand).
    /// let y = inverse_z(&Tf::<Z, Q>::parse("(z + 1)/(z(z - 0.5))", Z::new(1.0))?)?;
    /// let terms: Vec<String> = y.terms().iter().map(ToString::to_string).collect();
    /// assert_eq!(terms, ["6(0.5)^k", "-6δ(k)", "-2δ(k - 1)"]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&text_of(&self.to_expr(f.precision().unwrap_or(6))))
    }
}

fn pow_q(p: &Q, k: usize) -> Q {
    let mut out = Q::one();
    let mut base = p.clone();
    let mut e = k;
    while e > 0 {
        if e & 1 == 1 {
            out = &out * &base;
        }
        base = &base * &base;
        e >>= 1;
    }
    out
}

/// A sequence `y(k)`, `k ≥ 0`, in closed form: a sum of [`InvzTerm`]s.
///
/// `Display` prints `y(k) = …` in the textbook's plain form (floats with six
/// significant digits, or `{:.N}` significant digits); [`latex`](Self::latex)
/// gives LaTeX.
///
/// # Examples
/// Example 4.3.5 of the textbook (golden `002.4.3.5`): with `T = 0.1` the
/// closed loop `T/(z - (1 - T))` answers a unit step with `1 - 0.9^k`.
/// ```
/// use zplane_tf::{analysis::invz::{inverse_z, step_transform}, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
/// let y = inverse_z(&step_transform(&g)?)?;
/// assert_eq!(y.to_string(), "y(k) = 1 - 0.9^k");
/// assert_eq!(y.eval_exact(2).unwrap().to_string(), "19/100");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct InverseZ {
    terms: Vec<InvzTerm>,
    /// `y(0), …, y(d)` by long division, `d` the largest impulse delay of
    /// numeric terms: there the impulses cancel the other terms' values, which
    /// a pole near zero makes huge (poles 0 and 6.5e-6: residues ±8.9e11, so
    /// the sum of the terms at `k = 0` is off by 2.4e-4 although every
    /// coefficient is right to 1e-16); [`eval`](Self::eval) reads these.
    head: Vec<f64>,
}

impl InverseZ {
    /// The terms, real poles first (descending), then conjugate pairs, then impulses.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::{inverse_z, InvzTerm}, Tf, Z};
    /// use zplane_poly::Q;
    /// // 0.1z/((z - 1)(z - 0.9)) ↔ 1 - 0.9^k: the pole 1 first, then 0.9.
    /// let y = inverse_z(&Tf::<Z, Q>::parse("0.1z/((z - 1)(z - 0.9))", Z::new(0.1))?)?;
    /// let poles: Vec<f64> = y
    ///     .terms()
    ///     .iter()
    ///     .map(|t| match t {
    ///         InvzTerm::Geometric { pole, .. } => pole.to_f64(),
    ///         _ => f64::NAN,
    ///     })
    ///     .collect();
    /// assert_eq!(poles, [1.0, 0.9]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn terms(&self) -> &[InvzTerm] {
        &self.terms
    }

    /// Whether every term is exact.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// use zplane_poly::Q;
    /// assert!(inverse_z(&Tf::<Z, Q>::parse("z/(z - 0.5)", Z::new(1.0))?)?.is_exact());
    /// assert!(!inverse_z(&Tf::<Z, f64>::parse("z/(z^2 + 1)", Z::new(1.0))?)?.is_exact());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn is_exact(&self) -> bool {
        self.terms.iter().all(InvzTerm::is_exact)
    }

    /// `y(k)` as `f64`: the sum of the terms, except within the impulses'
    /// delays of a numeric closed form, where the long division's value is
    /// returned (the terms cancel there; they are equal in exact arithmetic).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// // 1 - 0.9^k at k = 2: 1 - 0.81 = 0.19.
    /// let y = inverse_z(&Tf::<Z, f64>::parse("0.1z/((z - 1)(z - 0.9))", Z::new(0.1))?)?;
    /// assert!((y.eval(2) - 0.19).abs() < 1e-15);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn eval(&self, k: usize) -> f64 {
        match self.head.get(k) {
            Some(&v) => v,
            None => self.terms.iter().map(|t| t.eval(k)).sum(),
        }
    }

    /// `y(k)` exactly, when every term is exact.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// use zplane_poly::Q;
    /// // 1 - 0.9^3 = 1 - 729/1000 = 271/1000.
    /// let y = inverse_z(&Tf::<Z, Q>::parse("0.1z/((z - 1)(z - 0.9))", Z::new(0.1))?)?;
    /// assert_eq!(y.eval_exact(3), Some(Q::new(271.into(), 1000.into())));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn eval_exact(&self, k: usize) -> Option<Q> {
        self.terms.iter().try_fold(Q::zero(), |acc, t| Some(acc + t.eval_exact(k)?))
    }

    /// `y(0), …, y(n-1)` as `f64`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// // z/(z - 0.5) ↔ 0.5^k: 1, 0.5, 0.25.
    /// let y = inverse_z(&Tf::<Z, f64>::parse("z/(z - 0.5)", Z::new(1.0))?)?;
    /// assert_eq!(y.samples(3), [1.0, 0.5, 0.25]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn samples(&self, n: usize) -> Vec<f64> {
        (0..n).map(|k| self.eval(k)).collect()
    }

    /// The closed form as a presentation tree, the right-hand side of
    /// `y(k) = …`: the sum of the terms' trees ([`InvzTerm::to_expr`]), in
    /// the order of [`terms`](Self::terms), floats rounded to `digits`
    /// significant digits (1 to 17). [`expr`](Self::expr),
    /// [`latex`](Self::latex), [`mathml`](Self::mathml) and `Display` render
    /// it under [`number_format`](Self::number_format), which prints exact
    /// values exactly and each rounded float with the digits it kept.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::{inverse_z, InverseZ}, Tf, Z};
    /// use zplane_poly::Q;
    /// // 0.1z/((z - 1)(z - 0.9)) ↔ 1 - 0.9^k (Example 4.3.5 of the textbook).
    /// let y = inverse_z(&Tf::<Z, Q>::parse("0.1z/((z - 1)(z - 0.9))", Z::new(0.1))?)?;
    /// let e = y.to_expr(6);
    /// assert_eq!(e.text(&InverseZ::number_format()), "1 - 0.9^k");
    /// assert_eq!(e.latex(&InverseZ::number_format()), "1 - 0.9^{k}");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_expr(&self, digits: usize) -> Expr {
        Expr::sum(self.terms.iter().flat_map(|t| t.parts(digits)).collect())
    }

    /// The number style the trees of [`to_expr`](Self::to_expr) render
    /// under: exact rationals exactly (a finite decimal as a decimal, else
    /// `p/q`); floats, already rounded by `to_expr`, in their shortest
    /// round-trip digits (so without trailing zeros: `1.5e-7`), fixed point
    /// for `1e-5 ≤ |x| < 1e16`, otherwise scientific (`1e300`).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::expr::Expr;
    /// use zplane_tf::analysis::InverseZ;
    /// let f = InverseZ::number_format();
    /// assert_eq!(Expr::real(0.00001).text(&f), "0.00001");
    /// assert_eq!(Expr::real(-1.5e-7).text(&f), "-1.5e-7");
    /// assert_eq!(Expr::real(1e300).latex(&f), "1 \\times 10^{300}");
    /// ```
    #[must_use]
    pub fn number_format() -> NumFormat {
        NumFormat { fixed: (-5, 16), ..NumFormat::default() }
    }

    /// The right-hand side alone (`1 - 0.9^k`), with `digits` significant
    /// digits for floats: the plain text of [`to_expr`](Self::to_expr).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// // z/(z - 1/3) ↔ (1/3)^k, here with a float pole at three significant digits.
    /// let y = inverse_z(&Tf::<Z, f64>::parse("z/(z - 0.3333333333)", Z::new(1.0))?)?;
    /// assert_eq!(y.expr(3), "0.333^k");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn expr(&self, digits: usize) -> String {
        text_of(&self.to_expr(digits))
    }

    /// LaTeX: `y(k) = 1 - 0.9^{k}`; `{:.N}` gives `N` significant digits
    /// for floats (six by default).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// use zplane_poly::Q;
    /// let y = inverse_z(&Tf::<Z, Q>::parse("0.1z/((z - 1)(z - 0.9))", Z::new(0.1))?)?;
    /// assert_eq!(y.latex().to_string(), "y(k) = 1 - 0.9^{k}");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn latex(&self) -> InvzLatex<'_> {
        InvzLatex(self)
    }

    /// Presentation MathML of `y(k) = …`, the content of a `<math>`
    /// element, floats with `digits` significant digits.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::inverse_z, Tf, Z};
    /// use zplane_poly::Q;
    /// // z/(z - 0.5) ↔ 0.5^k.
    /// let y = inverse_z(&Tf::<Z, Q>::parse("z/(z - 0.5)", Z::new(1.0))?)?;
    /// assert!(y.mathml(6).ends_with("<mo>=</mo><msup><mn>0.5</mn><mi>k</mi></msup></mrow>"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn mathml(&self, digits: usize) -> String {
        self.equation(digits).mathml(&Self::number_format())
    }

    /// `y(k) = …`.
    fn equation(&self, digits: usize) -> Expr {
        Expr::equation(Expr::apply("y", vec![Expr::symbol("k")]), self.to_expr(digits))
    }
}

impl fmt::Display for InverseZ {
    /// `y(k) = …`, the plain text of the tree; floats with six significant
    /// digits, or `{:.N}` significant digits.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&text_of(&self.equation(f.precision().unwrap_or(6))))
    }
}

/// LaTeX display adapter of an [`InverseZ`] (see [`InverseZ::latex`]).
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::inverse_z, Tf, Z};
/// // Precision: significant digits of floats (1/3 = 0.3333…).
/// let y = inverse_z(&Tf::<Z, f64>::parse("z/(z - 0.3333333333)", Z::new(1.0))?)?;
/// assert_eq!(format!("{:.2}", y.latex()), "y(k) = 0.33^{k}");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct InvzLatex<'a>(&'a InverseZ);

impl fmt::Display for InvzLatex<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let e = self.0.equation(f.precision().unwrap_or(6));
        f.write_str(&e.latex(&InverseZ::number_format()))
    }
}

/// The plain text of the trees of this module, spaced as the symbolic
/// closed form prints ([`Expr::text_spaced`]), so both spell a closed form
/// alike.
fn text_of(e: &Expr) -> String {
    e.text_spaced(&InverseZ::number_format())
}

/// A float rounded to `digits` significant digits as a tree number: the
/// value its printed digits spell ([`format_real`] in the analysis' style),
/// which [`InverseZ::number_format`] prints back with those digits.
fn rounded(x: f64, digits: usize) -> Expr {
    let t = format_real(x, &sig_format(digits.clamp(1, 17))).text(SciStyle::Short);
    Expr::real(t.parse().unwrap_or(x))
}

/// A number of a closed form as a tree: exact values exact, floats rounded.
fn num_expr(n: &Num, digits: usize) -> Expr {
    match n {
        Num::Exact(q) => Expr::exact(q.clone()),
        Num::Float(x) => rounded(*x, digits),
    }
}

/// A number as a factor of a term: an exact rational that is not a finite
/// decimal is a fraction node, grouped before the next factor as every
/// fraction is (`(4/3) δ(k)`), as the symbolic closed form's coefficients.
fn num_factor(n: &Num, digits: usize) -> Expr {
    match n {
        Num::Exact(q) if !q.is_integer() && q_to_decimal(q).is_none() => Expr::frac(
            Expr::exact(Q::from_integer(q.numer().clone())),
            Expr::exact(Q::from_integer(q.denom().clone())),
        ),
        n => num_expr(n, digits),
    }
}

/// The binomial `C(k, n)` as a polynomial in `k`, ascending coefficients.
pub(super) fn binomial_poly(n: usize) -> Vec<Q> {
    let mut p = Poly::<Q>::one();
    let mut fact = Q::one();
    for i in 0..n {
        p = &p * &Poly::from_ascending(vec![-Q::from_integer(i.into()), Q::one()]);
        fact *= Q::from_integer((i + 1).into());
    }
    let inv = fact.inv();
    (0..=n).map(|k| p.coeff(k) * &inv).collect()
}

/// Terms of `Σ_j A_j z/(z - p)^j` for one exact pole.
fn exact_pole_terms(pole: &Q, coeffs: &[Q], out: &mut Vec<InvzTerm>) {
    if pole.is_zero() {
        for (j, a) in coeffs.iter().enumerate() {
            if !a.is_zero() {
                out.push(InvzTerm::Impulse { delay: j, coeff: Num::Exact(a.clone()) });
            }
        }
        return;
    }
    let m = coeffs.len();
    let inv = pole.inv();
    let mut c = vec![Q::zero(); m];
    let mut pw = Q::one(); // p^{1-j}
    for (j1, a) in coeffs.iter().enumerate() {
        let b = binomial_poly(j1);
        for (i, bi) in b.iter().enumerate() {
            c[i] += a * &pw * bi;
        }
        pw = &pw * &inv;
    }
    while c.len() > 1 && c.last().is_some_and(Zero::is_zero) {
        c.pop();
    }
    if c.iter().all(Zero::is_zero) {
        return;
    }
    out.push(InvzTerm::Geometric {
        pole: Num::Exact(pole.clone()),
        coeffs: c.into_iter().map(Num::Exact).collect(),
    });
}

/// Terms of numeric pole expansions (real input: conjugate pairs are folded).
///
/// # Errors
/// [`TfError::Invalid`] when a pole or a coefficient of its term is not a
/// finite `f64` (a residue beyond the floating-point range, e.g. a
/// multiple pole so small that `A / p^j` overflows): the closed form
/// cannot be written in `f64` and is refused rather than printed as NaN,
/// infinity or zero.
fn numeric_pole_terms(terms: &[PoleTerms], out: &mut Vec<InvzTerm>) -> Result<(), TfError> {
    for t in terms {
        let p = t.pole;
        let finite = |x: &Complex64| x.re.is_finite() && x.im.is_finite();
        if !finite(&p) || !t.coeffs.iter().all(finite) {
            return Err(out_of_range(p));
        }
        // Relative to |p|: an absolute tolerance would fold a pair of tiny
        // complex poles (±1e-150j) onto the real axis.
        let tol = 64.0 * f64::EPSILON * p.norm();
        if p.norm() == 0.0 {
            for (j, a) in t.coeffs.iter().enumerate() {
                if a.re != 0.0 {
                    out.push(InvzTerm::Impulse { delay: j, coeff: Num::Float(a.re) });
                }
            }
            continue;
        }
        if p.im < -tol {
            continue; // the conjugate of an upper-half-plane pole, folded into it
        }
        let m = t.coeffs.len();
        // Not num-complex's `1/p`, whose `|p|^2` leaves the f64 range.
        let inv = zplane_poly::coeff::complex_div(Complex64::new(1.0, 0.0), p);
        let mut c = vec![Complex64::new(0.0, 0.0); m];
        let mut pw = Complex64::new(1.0, 0.0);
        for (j1, a) in t.coeffs.iter().enumerate() {
            for (i, bi) in binomial_poly(j1).iter().enumerate() {
                c[i] += a * pw * q_to_f64(bi);
            }
            pw *= inv;
        }
        if !c.iter().all(finite) {
            return Err(out_of_range(p));
        }
        if p.im.abs() <= tol {
            out.push(InvzTerm::Geometric {
                pole: Num::Float(p.re),
                coeffs: c.iter().map(|x| Num::Float(x.re)).collect(),
            });
        } else {
            out.push(InvzTerm::Oscillation {
                radius: p.norm(),
                angle: p.arg(),
                amplitudes: c.iter().map(|x| 2.0 * x.norm()).collect(),
                phases: c.iter().map(|x| x.arg()).collect(),
            });
        }
    }
    Ok(())
}

/// The error for a pole whose term does not fit in `f64`.
fn out_of_range(p: Complex64) -> TfError {
    TfError::Invalid {
        message: format!(
            "inverse Z: the partial-fraction coefficient at the pole {} is beyond the \
             floating-point range (|x| up to 1.8e308); give the coefficients exactly \
             (rational input) for an exact closed form",
            if p.im == 0.0 { format!("{:e}", p.re) } else { format!("{:e}{:+e}j", p.re, p.im) }
        ),
    }
}

/// The inverse Z-transform of `Y(z)` in closed form.
///
/// # Errors
/// [`TfError::NonCausal`] when `deg num > deg den` (the sequence would start
/// before `k = 0`), [`TfError::Invalid`] for complex coefficients, and the
/// errors of the root finder ([`TfError::Poly`]).
///
/// # Examples
/// Example 4.4.2 of the textbook (golden `002.4.4.2.y`): the ramp-like step
/// response of `G(z) = (b1 z + b0)/((z - 1)(z - e^{-0.1}))`.
/// ```
/// use zplane_tf::{analysis::invz::{inverse_z, step_transform}, Tf, Z};
/// use zplane_poly::Poly;
/// let e = (-0.1f64).exp();
/// let (b1, b0) = (2.0 * (2.0 * e - 1.8), 2.0 * (2.0 - 2.2 * e));
/// let g = Tf::new(Poly::from_descending([b1, b0]), Poly::from_roots(&[1.0, e]), Z::new(0.2));
/// let y = inverse_z(&step_transform(&g)?)?;
/// assert_eq!(y.expr(6), "0.4k - 4 + 4(0.904837)^k");
/// assert!((y.eval(3) - 0.1632728827).abs() < 1e-9);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn inverse_z<C: FieldCoeff + ToComplex + 'static>(y: &Tf<Z, C>) -> Result<InverseZ, TfError> {
    let (num, den) = (y.num(), y.den());
    if y.relative_degree() < 0 {
        return Err(TfError::NonCausal {
            num_degree: num.degree().unwrap_or(0),
            den_degree: den.degree().unwrap_or(0),
        });
    }
    if num.coeffs().iter().chain(den.coeffs()).any(|a| a.to_complex().im != 0.0) {
        return Err(TfError::Invalid {
            message: "the inverse Z-transform needs real coefficients".into(),
        });
    }
    let mut terms = Vec::new();
    if num.is_zero() {
        return Ok(InverseZ { terms, head: Vec::new() });
    }
    // Y(z)/z = num / (z den).
    let zden = den.shift_up(1);
    if let (Some(n), Some(d)) = (num.as_rational(), zden.as_rational()) {
        let ex = partial_fractions_exact(&n, &d)?;
        for t in &ex.terms {
            exact_pole_terms(&t.pole, &t.coeffs, &mut terms);
        }
        if let Some((s, r)) = &ex.rest {
            let pf = partial_fractions(&s.to_f64(), &r.to_f64())?;
            numeric_pole_terms(&pf.terms, &mut terms)?;
        }
    } else {
        let pf = partial_fractions(num, &zden)?;
        numeric_pole_terms(&pf.terms, &mut terms)?;
    }
    terms.sort_by(|a, b| {
        let (ka, kb) = (a.sort_key(), b.sort_key());
        ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    });
    let delays = terms
        .iter()
        .filter_map(|t| match t {
            InvzTerm::Impulse { delay, coeff } if !coeff.is_exact() => Some(*delay + 1),
            _ => None,
        })
        .max()
        .unwrap_or(0);
    let head = if delays > 0 && terms.len() > 1 {
        power_series(y, delays)?.iter().map(|c| c.to_complex().re).collect()
    } else {
        Vec::new()
    };
    Ok(InverseZ { terms, head })
}

/// The first `n` terms `y(0), …, y(n-1)` of `Y(z)` expanded in powers of
/// `z^-1` by long division (exact for exact coefficients).
///
/// # Errors
/// [`TfError::NonCausal`] when `deg num > deg den`.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::invz::power_series, Tf, Z};
/// use zplane_poly::Q;
/// let y = Tf::<Z, Q>::parse("0.1z/((z - 1)(z - 0.9))", Z::new(0.1))?;
/// let s: Vec<String> = power_series(&y, 4)?.iter().map(|q| q.to_string()).collect();
/// assert_eq!(s, ["0", "1/10", "19/100", "271/1000"]);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn power_series<C: FieldCoeff>(y: &Tf<Z, C>, n: usize) -> Result<Vec<C>, TfError> {
    let (num, den) = (y.num(), y.den());
    let dd = den.degree().unwrap_or(0);
    let nd = num.degree().unwrap_or(0);
    if !num.is_zero() && nd > dd {
        return Err(TfError::NonCausal { num_degree: nd, den_degree: dd });
    }
    // a[i], d[i]: coefficients of z^{dd - i}.
    let a: Vec<C> = (0..=dd).map(|i| num.coeff(dd - i)).collect();
    let d: Vec<C> = (0..=dd).map(|i| den.coeff(dd - i)).collect();
    let inv = d[0].inv();
    let mut out: Vec<C> = Vec::with_capacity(n);
    for k in 0..n {
        let mut s = a.get(k).cloned().unwrap_or_else(C::zero);
        for i in 1..=k.min(dd) {
            s = s - d[i].clone() * out[k - i].clone();
        }
        out.push(s * inv.clone());
    }
    Ok(out)
}

/// `G(z) · z/(z - 1)`: the Z-transform of the response of `G` to a unit step.
///
/// # Errors
/// Never for a valid `G`; the `Result` carries the algebra's errors.
///
/// # Examples
/// `0.1/(z - 0.9) · z/(z - 1) = 0.1z/(z^2 - 1.9z + 0.9)` (by hand).
/// ```
/// use zplane_tf::{analysis::invz::step_transform, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
/// assert_eq!(step_transform(&g)?.to_string(), "0.1z/(z^2 - 1.9z + 0.9)");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn step_transform<C: FieldCoeff>(g: &Tf<Z, C>) -> Result<Tf<Z, C>, TfError> {
    let r = Tf::try_new(
        Poly::x(),
        Poly::from_ascending(vec![-C::one(), C::one()]),
        g.domain().clone(),
    )?;
    g.try_mul(&r)
}

/// `G(z) · T z/(z - 1)^2`: the Z-transform of the response of `G` to a unit
/// ramp `r(t) = t` sampled with period `T`.
///
/// # Errors
/// As [`step_transform`].
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::invz::{inverse_z, ramp_transform}, Tf, Z};
/// use zplane_poly::Q;
/// // G = 1, T = 0.1: R(z) = 0.1z/(z - 1)^2 ↔ r(kT) = 0.1k.
/// let t = Q::new(1.into(), 10.into());
/// let r = ramp_transform(&Tf::<Z, Q>::one(Z::new(0.1)), t)?;
/// assert_eq!(r.to_string(), "0.1z/(z^2 - 2z + 1)");
/// assert_eq!(inverse_z(&r)?.expr(6), "0.1k");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn ramp_transform<C: FieldCoeff>(g: &Tf<Z, C>, t: C) -> Result<Tf<Z, C>, TfError> {
    let zm1 = Poly::from_ascending(vec![-C::one(), C::one()]);
    let r = Tf::try_new(Poly::monomial(t, 1), &zm1 * &zm1, g.domain().clone())?;
    g.try_mul(&r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fractional_pole_is_parenthesised() {
        // z/(z - p) <-> p^k (table pair): (2/3)^k, never 2/3^k = 2/(3^k).
        let y = inverse_z(&Tf::<Z, Q>::parse("z/(z - 2/3)", Z::new(1.0)).unwrap()).unwrap();
        assert_eq!(y.to_string(), "y(k) = (2/3)^k");
        assert_eq!(y.latex().to_string(), "y(k) = \\left(\\frac{2}{3}\\right)^{k}");
        // A decimal pole reads as it is.
        let y = inverse_z(&Tf::<Z, Q>::parse("z/(z - 0.9)", Z::new(1.0)).unwrap()).unwrap();
        assert_eq!(y.to_string(), "y(k) = 0.9^k");
    }

    fn q(s: &str) -> Tf<Z, Q> {
        Tf::parse(s, Z::new(1.0)).unwrap()
    }

    #[test]
    fn repeated_and_zero_poles() {
        // z/(z - 1/2)^2 ↔ k (1/2)^{k-1} = 2k (1/2)^k (table pair).
        let y = inverse_z(&q("z/(z - 0.5)^2")).unwrap();
        assert_eq!(y.expr(6), "2k(0.5)^k");
        // 1/z^2 = δ(k - 2); (z + 1)/z = δ(k) + δ(k - 1).
        assert_eq!(inverse_z(&q("1/z^2")).unwrap().expr(6), "δ(k - 2)");
        assert_eq!(inverse_z(&q("(z + 1)/z")).unwrap().expr(6), "δ(k) + δ(k - 1)");
        // Triple pole: z/(z - 1)^3 ↔ C(k, 2) = k(k-1)/2.
        let y = inverse_z(&q("z/(z - 1)^3")).unwrap();
        assert_eq!(y.expr(6), "0.5k^2 - 0.5k");
    }

    #[test]
    fn complex_pair_amplitude_form() {
        // z/(z^2 + 1) ↔ sin(kπ/2) = cos(kπ/2 - π/2).
        let y = inverse_z(&q("z/(z^2 + 1)")).unwrap();
        assert_eq!(y.expr(4), "cos(1.571k - 1.571)");
        for (k, want) in [0.0, 1.0, 0.0, -1.0, 0.0].iter().enumerate() {
            assert!((y.eval(k) - want).abs() < 1e-12);
        }
    }
}
