//! Tables over symbolic coefficients: conditions, and the exact region of one
//! parameter.
//!
//! Over `RatFn` (rational functions of parameters such as `K`) the tables have
//! symbolic entries and each criterion becomes a sign condition `expr > 0`.
//! For one parameter, `zplane-sym`'s sign-region solver turns the conditions
//! into exact intervals: the range of `K` for stability (Examples 4.5.4 and
//! 4.5.5 of the textbook).

use zplane_sym::RatFn;
use zplane_sym::region::{Bound, Condition, Region, Rel, solve_region};

use crate::coeff::{Decision, Kind, WorkCoeff};
use crate::error::StabilityError;
use crate::jury::JuryTable;
use crate::raible::RaibleTable;
use crate::routh::RouthTable;
use crate::verdict::Criterion;

impl WorkCoeff for RatFn {
    /// Rationals exactly; known constants (`exp(-1)`, `sqrt(2)`) by their
    /// certified sign ([`zplane_sym::real::sign`]: exact zero from the
    /// normal form, otherwise refinement), `WithinRounding` in the rare case
    /// refinement cannot settle it; anything with a parameter depends on it.
    fn decide(&self) -> Decision {
        match self.as_constant() {
            Some(c) => c.decide(),
            None if zplane_sym::real::is_constant(self) => match zplane_sym::real::sign(self) {
                Ok(o) => Decision::from_ordering(o),
                Err(_) => Decision::WithinRounding,
            },
            None => Decision::DependsOnParameters,
        }
    }

    fn value(&self) -> Option<f64> {
        match self.as_constant() {
            Some(c) => Some(zplane_poly::coeff::q_to_f64(&c)),
            None if zplane_sym::real::is_constant(self) => zplane_sym::real::to_f64(self).ok(),
            None => None,
        }
    }

    fn text(&self) -> String {
        match self.as_constant() {
            Some(c) => c.text(),
            None => self.to_string(),
        }
    }

    fn latex(&self) -> String {
        match self.as_constant() {
            Some(c) => WorkCoeff::latex(&c),
            None => self.to_latex(),
        }
    }

    fn is_large(&self) -> bool {
        let deg = |p: &zplane_sym::MPoly| p.total_degree().unwrap_or(0);
        deg(self.num()) + deg(self.den()) > crate::coeff::LARGE_ENTRY_DEGREE
    }

    const DIVIDES_ROWS: bool = true;

    fn as_ratfns(v: &[Self]) -> Option<&[RatFn]> {
        Some(v)
    }

    fn from_ratfn(r: RatFn) -> Option<Self> {
        Some(r)
    }
}

crate::coeff::works_as_itself!(RatFn, Kind::Symbolic, RatFn::as_constant);

/// The verdict of a symbolic table: [`Verdict::Stable`] when every
/// criterion is decided to hold (coefficients that are known constants, such
/// as `exp(-1)`, decided by their certified signs; each test's criteria
/// together are necessary and sufficient for stability), otherwise
/// [`Verdict::Conditional`].
pub(crate) fn symbolic_verdict<W: WorkCoeff>(criteria: &[Criterion<W>]) -> crate::Verdict {
    if !criteria.is_empty() && criteria.iter().all(|c| c.holds() == Some(true)) {
        crate::Verdict::Stable
    } else {
        crate::Verdict::Conditional
    }
}

fn conditions_of(criteria: &[Criterion<RatFn>]) -> Vec<Condition> {
    criteria.iter().map(|c| Condition::new(c.expr().clone(), Rel::Gt)).collect()
}

fn region_of(criteria: &[Criterion<RatFn>]) -> Result<Region, StabilityError> {
    solve_region(&conditions_of(criteria)).map_err(|e| match e {
        zplane_sym::SymError::UnsupportedConstants { .. } => {
            StabilityError::RegionLimit { message: e.to_string() }
        }
        e => StabilityError::Region { message: e.to_string() },
    })
}

macro_rules! parametric {
    ($t:ident) => {
        impl $t<RatFn> {
            /// The stability conditions, each `expr > 0`.
            ///
            /// # Examples
            /// Example 4.5.5 through the w-plane, `z = (1 + w)/(1 - w)`:
            /// `z^2 + (K - 1.4)z + 0.4` becomes
            /// `(2.8 - K) w^2 + 1.2 w + K` (by hand), so the conditions
            /// read `K > 0` and `2.8 - K > 0`.
            /// ```
            /// use zplane_stability::routh_z;
            /// use zplane_sym::parse_poly_sym;
            /// let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
            /// let c = routh_z(&p).unwrap().conditions();
            /// assert!(c.iter().any(|c| c.expr.to_string() == "K"));
            /// ```
            #[must_use]
            pub fn conditions(&self) -> Vec<Condition> {
                conditions_of(self.criteria())
            }

            /// The exact set of the (single) parameter where every condition holds.
            ///
            /// # Errors
            /// [`StabilityError::Region`] when the conditions involve several
            /// parameters or an atom.
            ///
            /// # Examples
            /// Example 4.5.5 by Raible's and by Routh's test: the same
            /// region as Jury's, `0 < K < 2.8` (golden `002.4.5.5.jury`).
            /// ```
            /// use zplane_stability::{raible, routh_z};
            /// use zplane_sym::parse_poly_sym;
            /// let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
            /// assert_eq!(raible(&p).unwrap().region().unwrap().to_string(), "0 < K < 2.8");
            /// assert_eq!(routh_z(&p).unwrap().region().unwrap().to_string(), "0 < K < 2.8");
            /// ```
            pub fn region(&self) -> Result<Region, StabilityError> {
                region_of(self.criteria())
            }
        }
    };
}

impl JuryTable<RatFn> {
    /// The stability conditions, each `expr > 0`: `P(1)`, `(-1)^n P(-1)`,
    /// and `x_0^2 - x_m^2` for each level of the *fraction-free* array
    /// (level `j >= 3` divided exactly by the first entry of level `j - 2`;
    /// the textbook's levels, shown by [`JuryTable::table`] for small
    /// degrees, differ by factors that are non-zero wherever the earlier
    /// conditions hold, so both sets define the same region, and these have
    /// degree `O(j)` in the parameters at level `j` instead of `O(2^j)`).
    ///
    /// # Examples
    /// ```
    /// use zplane_stability::jury;
    /// use zplane_sym::parse_poly_sym;
    /// let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    /// let c = jury(&p).unwrap().conditions();
    /// assert_eq!(c[0].expr.to_string(), "K");
    /// ```
    #[must_use]
    pub fn conditions(&self) -> Vec<Condition> {
        conditions_of(&self.scaled_criteria())
    }

    /// The exact set of the (single) parameter where every condition holds.
    ///
    /// # Errors
    /// [`StabilityError::Region`] when the conditions involve several
    /// parameters or an atom.
    ///
    /// # Examples
    /// Example 4.5.5 (golden `002.4.5.5.jury`: `0 < K < 2.8`); a second
    /// parameter is an error value.
    /// ```
    /// use zplane_stability::jury;
    /// use zplane_sym::parse_poly_sym;
    /// let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    /// let r = jury(&p).unwrap().region().unwrap();
    /// assert_eq!(r.to_string(), "0 < K < 2.8");
    /// let p2 = parse_poly_sym("z^2 + (K - a)z + 0.4", &["K", "a"]).unwrap();
    /// assert!(jury(&p2).unwrap().region().is_err());
    /// ```
    pub fn region(&self) -> Result<Region, StabilityError> {
        region_of(&self.scaled_criteria())
    }
}

parametric!(RaibleTable);
parametric!(RouthTable);

/// The region as CLI JSON: `{param, text, intervals: [{lo, hi, lo_value, hi_value, lo_open, hi_open}]}`
/// (`lo`, `hi` exact, `*_value` as `f64`, `null` for an unbounded end).
///
/// # Examples
/// Example 4.5.5: `0 < K < 2.8` (golden `002.4.5.5.jury`), both ends open.
/// ```
/// use zplane_stability::{jury, region_json};
/// use zplane_sym::parse_poly_sym;
/// let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
/// let v = region_json(&jury(&p).unwrap().region().unwrap());
/// assert_eq!(v["param"], "K");
/// assert_eq!(v["text"], "0 < K < 2.8");
/// let i = &v["intervals"][0];
/// assert_eq!((&i["lo"], &i["hi"]), (&"0".into(), &"2.8".into()));
/// assert_eq!((i["lo_value"].as_f64(), i["hi_value"].as_f64()), (Some(0.0), Some(2.8)));
/// assert_eq!((&i["lo_open"], &i["hi_open"]), (&true.into(), &true.into()));
/// ```
#[must_use]
pub fn region_json(r: &Region) -> serde_json::Value {
    let end = |b: &Bound| b.value().map(|a| (a.to_string(), a.to_f64()));
    let intervals: Vec<serde_json::Value> = r
        .intervals
        .iter()
        .map(|i| {
            let (lo, hi) = (end(&i.lo), end(&i.hi));
            serde_json::json!({
                "lo": lo.as_ref().map(|x| x.0.clone()),
                "hi": hi.as_ref().map(|x| x.0.clone()),
                "lo_value": lo.map(|x| x.1),
                "hi_value": hi.map(|x| x.1),
                "lo_open": i.lo.is_open(),
                "hi_open": i.hi.is_open(),
            })
        })
        .collect();
    serde_json::json!({
        "param": r.symbol.map(|s| s.name().to_string()),
        "text": r.to_string(),
        "intervals": intervals,
    })
}
