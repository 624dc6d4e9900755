//! Choosing the sampling period T of a continuous G(s).
//!
//! Two rules of thumb, each reported with the quantities it comes from:
//!
//! * **The time-constant rule** of the textbook chapter: `T = τ/10`, a tenth
//!   of the dominant time constant ("since the time constant is equal to
//!   2 sec, a proper choice for the sampling period is T = 0.2 sec", for
//!   `2/(s(2s + 1))`).
//! * **The bandwidth rule**: the sampling frequency `ω_s = 2π/T` from 10 to
//!   30 times the half-power (-3.01 dB) bandwidth `ω_b` of the unity-feedback closed loop
//!   `G/(1 + G)`, so `T = 2π/(k ω_b)` for `k = 10, 20, 30` (the longest to
//!   the shortest period of the range).
//!
//! # The dominant time constant
//! A pole `p` with `Re p ≠ 0` has the time constant `τ_p = 1/|Re p|`: the
//! time in which its mode `e^{pt}` changes by the factor `e` (for a complex
//! pair `σ ± jω_d` that of the envelope `e^{σt}`; the oscillation itself has
//! the period `2π/ω_d`). The **dominant** time constant is the largest
//! `τ_p` among the stable poles (`Re p < 0`), the slowest mode, which sets
//! how long the response takes (about `4τ` to settle within 2%).
//!
//! * Poles on the imaginary axis — integrators (`s = 0`, as in
//!   `2/(s(2s + 1))`) and undamped oscillators — have no finite time
//!   constant and are left out (and said to be); a real part below `1e-9`
//!   times the largest pole modulus counts as zero.
//! * An unstable pole (`Re p > 0`) has no settling time, but its growth time
//!   `1/Re p` must be sampled as finely: where one is shorter than the
//!   dominant time constant, it is the one the rule uses (and it says so).
//! * A G(s) with no pole off the imaginary axis (`K/s^2`) has no time
//!   constant: the time-constant rule gives nothing, and the bandwidth rule
//!   is the one reported.
//!
//! With [`PeriodOptions::closed_loop`], the time constant is that of the
//! unity-feedback closed loop instead of G(s) itself.
//!
//! The rule `T = τ/10` may sample a lightly damped oscillation too coarsely
//! (a pole `-0.05 ± 1j` has `τ = 20 s`, `T = 2 s`, about three samples per
//! period `2π`): where fewer than ten samples fall in a damped period, a
//! note says so, with the period that would give ten.
//!
//! # References
//! Textbook chapter, section 4.4 (Example 4.4.1, `T = τ/10`) and section
//! 4.9, problems 3, 4, 7 and 8 ("determine the sampling period").

use num_complex::Complex64;
use zplane_poly::expr::{ComplexStyle, Expr};
use zplane_poly::{FieldCoeff, Poly, Root, ToComplex};

use crate::analysis::freq::{MarginOptions, bandwidth_half_power};
use crate::domain::S;
use crate::error::TfError;
use crate::numfmt::{self, Digits, NumStyle, SciStyle};
use crate::ops::{Sign, feedback};
use crate::tf::Tf;

/// Which rule a sampling period comes from.
///
/// # Examples
/// ```
/// use zplane_tf::period::{choose_period, PeriodOptions, PeriodRule};
/// use zplane_tf::{Tf, S};
/// // 1/(2s + 1): τ = 2 s, so the time-constant rule gives T = 0.2 s.
/// let g: Tf<S> = Tf::parse("1/(2s + 1)", S).unwrap();
/// let c = choose_period(&g, &PeriodOptions::default()).unwrap();
/// assert_eq!(c.period(PeriodRule::TimeConstant), Some(0.2));
/// assert_eq!(c.candidates[0].rule, PeriodRule::TimeConstant);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeriodRule {
    /// `T = τ/10`, a tenth of the dominant time constant.
    TimeConstant,
    /// `T = 2π/(k ω_b)`, `k` from 10 to 30, `ω_b` the closed-loop bandwidth.
    Bandwidth,
}

impl PeriodRule {
    /// The name used in JSON and messages: `time_constant`, `bandwidth`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::period::PeriodRule;
    /// assert_eq!(PeriodRule::TimeConstant.name(), "time_constant");
    /// assert_eq!(PeriodRule::Bandwidth.name(), "bandwidth");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            PeriodRule::TimeConstant => "time_constant",
            PeriodRule::Bandwidth => "bandwidth",
        }
    }
}

/// Options of [`choose_period`].
///
/// # Examples
/// ```
/// use zplane_tf::period::{choose_period, PeriodOptions};
/// use zplane_tf::{Tf, S};
/// // 3/(s + 1) has τ = 1 s; its unity-feedback loop 3/(s + 4) has τ = 0.25 s.
/// let g: Tf<S> = Tf::parse("3/(s + 1)", S).unwrap();
/// let open = choose_period(&g, &PeriodOptions::default()).unwrap();
/// let closed = choose_period(&g, &PeriodOptions { closed_loop: true }).unwrap();
/// assert_eq!(open.time_constant, Some(1.0));
/// assert_eq!(closed.time_constant, Some(0.25));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PeriodOptions {
    /// Read the time constant from the unity-feedback closed loop
    /// `G/(1 + G)` instead of G(s).
    pub closed_loop: bool,
}

/// A sampling period chosen by one rule.
///
/// # Examples
/// ```
/// use zplane_tf::period::{choose_period, PeriodOptions, PeriodRule};
/// use zplane_tf::{Tf, S};
/// use std::f64::consts::PI;
/// // 1/s: the loop 1/(s + 1) has |1/(jω + 1)|^2 = 1/2 at ω_b = 1 rad/s, and no
/// // time constant; so T = 2π/(k · 1) for k = 10, 20, 30.
/// let g: Tf<S> = Tf::parse("1/s", S).unwrap();
/// let c = choose_period(&g, &PeriodOptions::default()).unwrap();
/// let k: Vec<u32> = c.candidates.iter().map(|c| c.factor).collect();
/// assert_eq!(k, [10, 20, 30]);
/// assert!(c.candidates.iter().all(|c| c.rule == PeriodRule::Bandwidth));
/// assert!((c.candidates[2].t - 2.0 * PI / 30.0).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodCandidate {
    /// The rule.
    pub rule: PeriodRule,
    /// For the bandwidth rule the ratio `k = ω_s/ω_b`; for the time-constant
    /// rule the number of samples per time constant (10).
    pub factor: u32,
    /// The sampling period, seconds.
    pub t: f64,
}

/// The sampling periods of [`choose_period`] with what they come from.
///
/// # Examples
/// ```
/// use zplane_tf::period::{choose_period, PeriodOptions};
/// use zplane_tf::{Tf, S};
/// // 5/(s^2 + 2s + 5): poles -1 ± 2j, τ = 1/|Re p| = 1 s.
/// let g: Tf<S> = Tf::parse("5/(s^2 + 2s + 5)", S).unwrap();
/// let c = choose_period(&g, &PeriodOptions::default()).unwrap();
/// let p = c.dominant_pole.unwrap();
/// assert!((p.re + 1.0).abs() < 1e-12 && (p.im - 2.0).abs() < 1e-12);
/// assert_eq!(c.time_constant, Some(1.0));
/// assert_eq!(c.poles.len(), 2);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodChoice {
    /// The poles the time-constant rule reads (of G(s), or of the closed
    /// loop with [`PeriodOptions::closed_loop`]), with multiplicities.
    pub poles: Vec<Root>,
    /// The pole whose time constant the rule uses (of a conjugate pair, the
    /// one with positive imaginary part).
    pub dominant_pole: Option<Complex64>,
    /// Its time constant `1/|Re p|`, seconds.
    pub time_constant: Option<f64>,
    /// The half-power (-3.01 dB, the seeds' definition) bandwidth of the unity-feedback closed loop, rad/s; `None`
    /// when that loop is unstable or its magnitude never falls by 3 dB.
    pub bandwidth: Option<f64>,
    /// The periods: the time-constant rule's first (when there is a time
    /// constant), then the bandwidth rule's for `k = 10, 20, 30`.
    pub candidates: Vec<PeriodCandidate>,
    /// What the rules left out or warn about, one sentence each.
    pub notes: Vec<String>,
}

impl PeriodChoice {
    /// The period of a rule: `T = τ/10`, or for the bandwidth rule the
    /// middle of its range, `k = 20`. `None` where the rule has nothing.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::period::{choose_period, PeriodOptions, PeriodRule};
    /// use zplane_tf::{Tf, S};
    /// use std::f64::consts::PI;
    /// // 1/s: ω_b = 1 rad/s (see PeriodCandidate), so k = 20 gives T = π/10.
    /// let g: Tf<S> = Tf::parse("1/s", S).unwrap();
    /// let c = choose_period(&g, &PeriodOptions::default()).unwrap();
    /// assert!((c.period(PeriodRule::Bandwidth).unwrap() - PI / 10.0).abs() < 1e-9);
    /// assert_eq!(c.period(PeriodRule::TimeConstant), None);
    /// ```
    #[must_use]
    pub fn period(&self, rule: PeriodRule) -> Option<f64> {
        let want = if rule == PeriodRule::Bandwidth { 20 } else { 10 };
        self.candidates.iter().find(|c| c.rule == rule && c.factor == want).map(|c| c.t)
    }

    /// The recommended period: the time-constant rule's, or the bandwidth
    /// rule's where there is no time constant; with the rule it comes from.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::period::{choose_period, PeriodOptions, PeriodRule};
    /// use zplane_tf::{Tf, S};
    /// let g: Tf<S> = Tf::parse("1/s", S).unwrap();
    /// let c = choose_period(&g, &PeriodOptions::default()).unwrap();
    /// let (rule, t) = c.recommended().unwrap();
    /// assert_eq!(rule, PeriodRule::Bandwidth);
    /// assert!((t - std::f64::consts::PI / 10.0).abs() < 1e-9);
    /// ```
    #[must_use]
    pub fn recommended(&self) -> Option<(PeriodRule, f64)> {
        self.period(PeriodRule::TimeConstant)
            .map(|t| (PeriodRule::TimeConstant, t))
            .or_else(|| self.period(PeriodRule::Bandwidth).map(|t| (PeriodRule::Bandwidth, t)))
    }
}

/// Samples per time constant in the time-constant rule.
const PER_TIME_CONSTANT: u32 = 10;

/// The ratios `ω_s/ω_b` of the bandwidth rule.
const BANDWIDTH_FACTORS: [u32; 3] = [10, 20, 30];

/// Chooses a sampling period for G(s) by the time-constant rule and the
/// bandwidth rule (see the [module](self) for the definitions).
///
/// # Errors
/// [`TfError::Poly`] when the poles cannot be computed; the errors of
/// [`bandwidth_half_power`] for the closed loop.
///
/// # Accuracy
/// The time constant is `1/|Re p|` of the computed pole (exact poles of
/// exact input are correctly rounded), so `τ` and `T` carry the pole's
/// relative error; the bandwidth is bisected to about `1e-12` relative on a
/// frequency grid that brackets the first half-power crossing.
///
/// # Examples
/// Example 4.4.1 of the textbook: `2/(s(2s + 1))` has the integrator (no
/// time constant) and the pole `-0.5`, `τ = 2 s`, so `T = 0.2 s`.
/// ```
/// use zplane_tf::{Tf, S};
/// use zplane_tf::period::{choose_period, PeriodOptions, PeriodRule};
/// let g: Tf<S> = Tf::parse("2/(s(2s + 1))", S).unwrap();
/// let c = choose_period(&g, &PeriodOptions::default()).unwrap();
/// assert_eq!(c.time_constant, Some(2.0));
/// assert_eq!(c.recommended(), Some((PeriodRule::TimeConstant, 0.2)));
/// ```
pub fn choose_period<C: FieldCoeff + ToComplex>(
    g: &Tf<S, C>,
    opts: &PeriodOptions,
) -> Result<PeriodChoice, TfError> {
    let unity = Tf::try_new(Poly::one(), Poly::one(), S)?;
    let closed = feedback(g, &unity, Sign::Negative)?;
    let read = if opts.closed_loop { &closed } else { g };
    let poles = if read.den().degree().unwrap_or(0) == 0 { Vec::new() } else { read.poles()? };
    let mut notes = Vec::new();
    let scale = poles.iter().fold(0.0f64, |m, r| m.max(r.value.norm()));
    let on_axis = |p: Complex64| p.re.abs() <= 1e-9 * scale;
    let axis: Vec<Complex64> =
        poles.iter().map(|r| r.value).filter(|p| on_axis(*p) && p.im >= 0.0).collect();
    if !axis.is_empty() {
        let list: Vec<String> = axis.iter().map(|p| fmt_pole(*p)).collect();
        notes.push(format!(
            "pole{} on the imaginary axis ({}) {} no time constant and {} left out",
            if axis.len() > 1 { "s" } else { "" },
            list.join(", "),
            if axis.len() > 1 { "have" } else { "has" },
            if axis.len() > 1 { "are" } else { "is" },
        ));
    }
    // The slowest stable mode and the fastest unstable one.
    let slowest = poles
        .iter()
        .map(|r| r.value)
        .filter(|p| !on_axis(*p) && p.re < 0.0 && p.im >= 0.0)
        .max_by(|a, b| a.re.total_cmp(&b.re));
    let fastest_growth = poles
        .iter()
        .map(|r| r.value)
        .filter(|p| !on_axis(*p) && p.re > 0.0 && p.im >= 0.0)
        .max_by(|a, b| a.re.total_cmp(&b.re));
    let dominant = match (slowest, fastest_growth) {
        (Some(s), Some(u)) if u.re > -s.re => {
            notes.push(format!(
                "the unstable pole {} grows with the time {} s, shorter than the slowest stable mode's {} s: the rule uses it",
                fmt_pole(u),
                fmt_num(1.0 / u.re),
                fmt_num(-1.0 / s.re)
            ));
            Some(u)
        }
        (Some(s), Some(u)) => {
            notes.push(format!(
                "the unstable pole {} grows with the time {} s",
                fmt_pole(u),
                fmt_num(1.0 / u.re)
            ));
            Some(s)
        }
        (Some(s), None) => Some(s),
        (None, Some(u)) => {
            notes.push(format!(
                "no stable pole: the rule uses the growth time 1/Re p of the unstable pole {}",
                fmt_pole(u)
            ));
            Some(u)
        }
        (None, None) => {
            notes.push(
                "no pole off the imaginary axis: there is no time constant, and only the bandwidth rule can give T"
                    .to_string(),
            );
            None
        }
    };
    let time_constant = dominant.map(|p| 1.0 / p.re.abs());
    let mut candidates = Vec::new();
    if let Some(tau) = time_constant {
        let t = tau / f64::from(PER_TIME_CONSTANT);
        candidates.push(PeriodCandidate {
            rule: PeriodRule::TimeConstant,
            factor: PER_TIME_CONSTANT,
            t,
        });
        // Ten samples per damped oscillation period, at least.
        if let Some(wd) =
            poles.iter().map(|r| r.value.im.abs()).filter(|w| *w > 0.0).max_by(f64::total_cmp)
        {
            let period = 2.0 * std::f64::consts::PI / wd;
            if t > period / 10.0 {
                notes.push(format!(
                    "T = {} s takes fewer than ten samples per period {} s of the oscillation at {} rad/s; T = {} s would take ten",
                    fmt_num(t),
                    fmt_num(period),
                    fmt_num(wd),
                    fmt_num(period / 10.0)
                ));
            }
        }
    }
    let closed_poles =
        if closed.den().degree().unwrap_or(0) == 0 { Vec::new() } else { closed.poles()? };
    let stable = closed_poles.iter().all(|r| r.value.re < 0.0);
    let bw = if stable { bandwidth_half_power(&closed, MarginOptions::default())? } else { None };
    match bw {
        Some(wb) => {
            for k in BANDWIDTH_FACTORS {
                let t = 2.0 * std::f64::consts::PI / (f64::from(k) * wb);
                candidates.push(PeriodCandidate { rule: PeriodRule::Bandwidth, factor: k, t });
            }
        }
        None if !stable => notes.push(
            "the unity-feedback closed loop is not asymptotically stable (a pole with Re p ≥ 0): it has no bandwidth, and the bandwidth rule gives nothing"
                .to_string(),
        ),
        None => notes.push(
            "the closed loop's magnitude never falls 3 dB below its DC gain (or that gain is zero): no bandwidth"
                .to_string(),
        ),
    }
    Ok(PeriodChoice {
        poles,
        dominant_pole: dominant,
        time_constant,
        bandwidth: bw,
        candidates,
        notes,
    })
}

/// The time-constant rule of [`choose_period`] exactly, for exact input
/// whose dominant pole is rational: `(τ, T)` with `τ = 1/|p|` and
/// `T = τ/10` as exact rationals (the chapter's `τ = 2`, `T = 1/5`);
/// `None` when the dominant pole is not rational (complex, or a root of an
/// irreducible factor) or there is none.
///
/// # Errors
/// As [`choose_period`].
///
/// # Examples
/// ```
/// use zplane_poly::Q;
/// use zplane_tf::{Tf, S};
/// use zplane_tf::period::{choose_period_exact, PeriodOptions};
/// let g = Tf::<S, Q>::parse("2/(s(2s + 1))", S).unwrap();
/// let (tau, t) = choose_period_exact(&g, &PeriodOptions::default()).unwrap().unwrap();
/// assert_eq!((tau.to_string(), t.to_string()), ("2".to_string(), "1/5".to_string()));
/// ```
pub fn choose_period_exact(
    g: &Tf<S, zplane_poly::Q>,
    opts: &PeriodOptions,
) -> Result<Option<(zplane_poly::Q, zplane_poly::Q)>, TfError> {
    use zplane_poly::Q;
    let c = choose_period(g, opts)?;
    let Some(p) = c.dominant_pole.filter(|p| p.im == 0.0) else {
        return Ok(None);
    };
    let den = if opts.closed_loop {
        let unity = Tf::try_new(Poly::one(), Poly::one(), S)?;
        feedback(g, &unity, Sign::Negative)?.den().clone()
    } else {
        g.den().clone()
    };
    let exact = den.exact_roots();
    // The rational root the dominant pole was rounded from.
    let found = exact
        .rational
        .iter()
        .map(|(r, _)| r)
        .find(|r| zplane_poly::coeff::q_to_f64(r).to_bits() == p.re.to_bits());
    Ok(found.map(|r| {
        let tau = num_traits::Signed::abs(r).recip();
        let t = &tau / Q::from_integer(PER_TIME_CONSTANT.into());
        (tau, t)
    }))
}

/// A number in notes: six significant digits, by the crate's formatter.
fn fmt_num(x: f64) -> String {
    let st = NumStyle::new(Some(Digits::Significant(6)), SciStyle::E, false);
    numfmt::real(x, &st)
}

/// A pole and its conjugate, `-0.5 ± 2j` (a real pole alone), through the
/// complex node of the presentation tree in the style of [`fmt_num`].
fn fmt_pole(p: Complex64) -> String {
    let st = NumStyle::new(Some(Digits::Significant(6)), SciStyle::E, false);
    Expr::complex_with(p.re, p.im.abs(), ComplexStyle::Conjugates).text(&st.format())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn choose(s: &str) -> PeriodChoice {
        choose_period(&Tf::<S>::parse(s, S).unwrap(), &PeriodOptions::default()).unwrap()
    }

    #[test]
    fn chapter_rule_tau_two_gives_point_two() {
        // The chapter: "since the time constant is equal to 2 sec, a proper
        // choice for the sampling period is T = 0.2 sec" (2/(s(2s + 1))).
        let c = choose("2/(s(2s + 1))");
        assert_eq!(c.time_constant, Some(2.0));
        assert_eq!(c.period(PeriodRule::TimeConstant), Some(0.2));
        assert!(c.notes[0].contains("imaginary axis (0)"), "{:?}", c.notes);
        // Also without the integrator: 1/(2s + 1).
        assert_eq!(choose("1/(2s + 1)").period(PeriodRule::TimeConstant), Some(0.2));
    }

    #[test]
    fn special_poles() {
        // K/s^2: no time constant; the closed loop 1/(s^2 + 1) is undamped,
        // not asymptotically stable: no bandwidth either.
        let c = choose("1/s^2");
        assert_eq!(c.time_constant, None);
        assert_eq!(c.recommended(), None);
        // Complex poles -1 ± 2j: τ = 1/1 (the envelope).
        let c = choose("5/(s^2 + 2s + 5)");
        assert_eq!(c.time_constant, Some(1.0));
        // An unstable pole at 4 grows faster (0.25 s) than the mode -1 decays.
        let c = choose("1/((s - 4)(s + 1))");
        assert_eq!(c.time_constant, Some(0.25));
        assert!(c.notes.iter().any(|n| n.contains("unstable pole 4")), "{:?}", c.notes);
        // A lightly damped pair -0.05 ± 1j: τ = 20, T = 2, under ten samples per 2π.
        let c = choose("1/(s^2 + 0.1s + 1.0025)");
        assert!((c.time_constant.unwrap() - 20.0).abs() < 1e-9);
        assert!(c.notes.iter().any(|n| n.contains("fewer than ten samples")), "{:?}", c.notes);
    }
}
