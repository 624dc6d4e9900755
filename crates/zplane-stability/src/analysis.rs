//! All tests on one characteristic polynomial, and the overall verdict.
//!
//! For a polynomial in z the three tests run (or those asked for): Jury,
//! Raible, and Routh through `z = (1 + w)/(1 - w)`. For a polynomial in s only
//! Routh applies, directly. The tests agree on exact input (a disagreement is
//! a bug, and [`Analysis::agree`] reports it); on float input one may commit
//! while another is too close to call, and the overall verdict is then the
//! committed one.

use serde_json::{Value, json};
use zplane_poly::{Poly, Var};

use crate::coeff::StabCoeff;
use crate::error::StabilityError;
use crate::json::verdict_json;
use crate::jury::{JuryTable, jury};
use crate::raible::{RaibleTable, raible};
use crate::routh::{RouthTable, routh, routh_z};
use crate::verdict::Verdict;

/// Which tests to run.
///
/// # Examples
/// Example 4.5.7 of the textbook: `z^3 + 0.7z^2 + 0.5z - 0.3` has roots of
/// modulus at most 0.9294 (golden `002.4.5.7.roots`), so every test says stable.
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{analyze, StabilityOptions, Tests, Verdict};
/// assert_eq!(Tests::default(), Tests::All);
/// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
/// let a = analyze(&p, &StabilityOptions { tests: Tests::Raible }).unwrap();
/// assert!(a.raible().is_some() && a.jury().is_none() && a.routh().is_none());
/// assert_eq!(a.verdict(), &Verdict::Stable);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Tests {
    /// Jury, Raible and Routh (the default).
    #[default]
    All,
    /// Jury only.
    Jury,
    /// Raible only.
    Raible,
    /// Routh only.
    Routh,
}

/// Options of [`analyze`].
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{analyze, StabilityOptions, Tests, Verdict};
/// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
/// let a = analyze(&p, &StabilityOptions { tests: Tests::Jury }).unwrap();
/// assert!(a.jury().is_some() && a.raible().is_none() && a.routh().is_none());
/// assert_eq!(a.verdict(), &Verdict::Stable); // roots -0.3 ± 0.5568j, |z| = 0.632
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StabilityOptions {
    /// The tests to run.
    pub tests: Tests,
}

/// The results of the tests run on one polynomial.
///
/// # Examples
/// Example 4.5.3 of the textbook: `z^3 - 2.4z^2 + z - 0.4 = (z - 2)(z^2 - 0.4z + 0.2)`
/// has the poles 2 and `0.2 ± 0.4j` (golden `002.4.3.11.poles`): one outside.
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{analyze, StabilityOptions, Verdict};
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let a = analyze(&p, &StabilityOptions::default()).unwrap();
/// let one_outside = Verdict::Unstable { outside: 1, on_boundary: 0 };
/// assert_eq!(a.jury().unwrap().verdict(), &one_outside);
/// assert_eq!(a.raible().unwrap().verdict(), &one_outside);
/// assert_eq!(a.routh().unwrap().sign_changes(), Some(1)); // golden `002.4.5.3.routh`
/// assert!(a.agree());
/// assert_eq!(a.verdict(), &one_outside);
/// ```
#[derive(Debug, Clone)]
pub struct Analysis<C: StabCoeff> {
    jury: Option<JuryTable<C>>,
    raible: Option<RaibleTable<C>>,
    routh: Option<RouthTable<C>>,
    verdict: Verdict,
    agree: bool,
}

/// Runs the stability tests on a characteristic polynomial (in z, in `z^-1`,
/// or in s for Routh alone).
///
/// # Errors
/// The first error of a test that ran (see [`jury`], [`raible`], [`routh`]).
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{analyze, StabilityOptions, Verdict};
/// // Example 4.5.4 of the textbook at K = 1: z^2 + 4.952z + 0.368.
/// let p: Poly<Q> = "z^2 + 4.952z + 0.368".parse().unwrap();
/// let a = analyze(&p, &StabilityOptions::default()).unwrap();
/// assert!(a.agree());
/// assert_eq!(a.verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
/// assert_eq!(a.to_json()["tests"]["routh"]["w_poly"], "-3.584w^2 + 1.264w + 6.32");
/// ```
pub fn analyze<C: StabCoeff>(
    p: &Poly<C>,
    opts: &StabilityOptions,
) -> Result<Analysis<C>, StabilityError> {
    let in_s = p.var() == Var::S;
    let want = |t: Tests| opts.tests == Tests::All || opts.tests == t;
    let jury = if !in_s && want(Tests::Jury) { Some(jury(p)?) } else { None };
    let raible = if !in_s && want(Tests::Raible) { Some(raible(p)?) } else { None };
    let routh = if want(Tests::Routh) || in_s {
        Some(if in_s { routh(p)? } else { routh_z(p)? })
    } else {
        None
    };
    let verdicts: Vec<&Verdict> = [
        jury.as_ref().map(JuryTable::verdict),
        raible.as_ref().map(RaibleTable::verdict),
        routh.as_ref().map(RouthTable::verdict),
    ]
    .into_iter()
    .flatten()
    .collect();
    let committed: Vec<&Verdict> =
        verdicts.iter().copied().filter(|v| !matches!(v, Verdict::TooCloseToCall { .. })).collect();
    let agree = committed.windows(2).all(|w| w[0] == w[1]);
    let verdict =
        committed.first().or(verdicts.first()).map_or(Verdict::Conditional, |v| (*v).clone());
    Ok(Analysis { jury, raible, routh, verdict, agree })
}

impl<C: StabCoeff> Analysis<C> {
    /// The overall verdict.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2` (roots `-0.3 ± 0.5568j`, golden `002.4.5.5.roots`): the three tests agree.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions, Verdict};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// assert_eq!(a.verdict(), &Verdict::Stable);
    /// ```
    #[must_use]
    pub fn verdict(&self) -> &Verdict {
        &self.verdict
    }

    /// Whether every test that committed to a verdict gave the same one.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2` (roots `-0.3 ± 0.5568j`, golden `002.4.5.5.roots`): the three tests agree.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions, Verdict};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// assert!(a.agree());
    /// ```
    #[must_use]
    pub fn agree(&self) -> bool {
        self.agree
    }

    /// Jury's table, if it ran.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2` (roots `-0.3 ± 0.5568j`, golden `002.4.5.5.roots`): the three tests agree.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions, Verdict};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// assert_eq!(a.jury().unwrap().verdict(), &Verdict::Stable);
    /// ```
    #[must_use]
    pub fn jury(&self) -> Option<&JuryTable<C>> {
        self.jury.as_ref()
    }

    /// Raible's table, if it ran.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2` (roots `-0.3 ± 0.5568j`, golden `002.4.5.5.roots`): the three tests agree.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions, Verdict};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// assert_eq!(a.raible().unwrap().verdict(), &Verdict::Stable);
    /// ```
    #[must_use]
    pub fn raible(&self) -> Option<&RaibleTable<C>> {
        self.raible.as_ref()
    }

    /// The Routh table, if it ran.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2` (roots `-0.3 ± 0.5568j`, golden `002.4.5.5.roots`): the three tests agree.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions, Verdict};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// assert_eq!(a.routh().unwrap().verdict(), &Verdict::Stable);
    /// ```
    #[must_use]
    pub fn routh(&self) -> Option<&RouthTable<C>> {
        self.routh.as_ref()
    }

    /// The CLI's `stability` object: `{verdict, outside, on_boundary, agree,
    /// tests: {jury, raible, routh}}` (a parameter region is added by
    /// `to_json_with_region` over symbolic coefficients).
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2` (roots `-0.3 ± 0.5568j`, golden `002.4.5.5.roots`): the three tests agree.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions, Verdict};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// let j = a.to_json();
    /// assert_eq!(j["verdict"], "stable");
    /// assert_eq!(j["agree"], true);
    /// ```
    #[must_use]
    pub fn to_json(&self) -> Value {
        let mut o = verdict_json(&self.verdict);
        let mut tests = serde_json::Map::new();
        if let Some(t) = &self.jury {
            tests.insert("jury".into(), t.to_json());
        }
        if let Some(t) = &self.raible {
            tests.insert("raible".into(), t.to_json());
        }
        if let Some(t) = &self.routh {
            tests.insert("routh".into(), t.to_json());
        }
        o["agree"] = json!(self.agree);
        o["tests"] = Value::Object(tests);
        o
    }

    /// Every table as aligned text, each under its test's name, then the verdict.
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2` (roots `-0.3 ± 0.5568j`, golden `002.4.5.5.roots`): the three tests agree.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions, Verdict};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// let t = a.to_text();
    /// assert!(t.starts_with("Jury\n") && t.contains("Raible\n") && t.contains("Routh-Hurwitz\n"));
    /// assert!(t.ends_with("verdict: stable\n"));
    /// ```
    #[must_use]
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        if let Some(t) = &self.jury {
            out.push_str(&format!("Jury\n{t}\n"));
        }
        if let Some(t) = &self.raible {
            out.push_str(&format!("Raible\n{t}\n"));
        }
        if let Some(t) = &self.routh {
            out.push_str(&format!("Routh-Hurwitz\n{t}\n"));
        }
        out.push_str(&format!("verdict: {}\n", self.verdict));
        out
    }
}
