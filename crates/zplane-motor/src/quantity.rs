//! Named results: the unit that the text table, the JSON output and the
//! report are all made of.

use crate::prose::{Formula, Prose};

/// The value of a derived quantity.
///
/// # Examples
/// ```
/// use zplane_motor::Value;
/// let v = Value::Coeffs { var: "z", values: vec![1.0, -0.5] };
/// assert!(v.is_finite());
/// assert_ne!(v, Value::Real(1.0));
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Value {
    /// A real number.
    Real(f64),
    /// A complex number (a pole or a zero).
    Complex {
        /// Real part.
        re: f64,
        /// Imaginary part.
        im: f64,
    },
    /// A list of coefficients, highest power first, in the variable named.
    Coeffs {
        /// The variable: `"z"`, `"z^-1"`, `"w"`, `"s"`, or `"k"` for the
        /// coefficients of a difference equation.
        var: &'static str,
        /// The coefficients.
        values: Vec<f64>,
    },
    /// A sampled time series `y(kT)`, `k = 0, 1, …`.
    Series(Vec<f64>),
}

impl Value {
    /// Whether every number of the value is finite (no NaN, no infinity).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::Value;
    /// assert!(Value::Complex { re: 0.5, im: -0.25 }.is_finite());
    /// assert!(!Value::Series(vec![1.0, f64::NAN]).is_finite());
    /// ```
    #[must_use]
    pub fn is_finite(&self) -> bool {
        match self {
            Value::Real(x) => x.is_finite(),
            Value::Complex { re, im } => re.is_finite() && im.is_finite(),
            Value::Coeffs { values, .. } | Value::Series(values) => {
                values.iter().all(|x| x.is_finite())
            }
        }
    }
}

/// What the seed prints for a quantity, and whether it agrees with the
/// derived value.
///
/// # Examples
/// ```
/// use zplane_motor::{Quantity, Value};
/// use zplane_poly::expr::Expr;
/// let q = Quantity::new("x", "a", Expr::symbol("a"), Value::Real(0.8861)).seed("0.8861", true, None);
/// let s = q.seed.unwrap();
/// assert!(s.agrees && s.note.is_none());
/// assert_eq!(s.printed.text(), "0.8861");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SeedValue {
    /// The seed's text, as printed (`"0.8861"`, `"22.8833"`, or a formula).
    pub printed: Prose,
    /// Whether the printed value agrees with the derived one to the digits
    /// printed.
    pub agrees: bool,
    /// Why they differ, or what the comparison needed (for instance a sign
    /// convention); `None` when nothing needs saying.
    pub note: Option<Prose>,
}

/// One derived quantity: its name, its analytic form, its value and what the
/// seed prints for it.
///
/// ```
/// use zplane_motor::{Quantity, Value};
/// use zplane_poly::expr::Expr;
///
/// // e^{-R_p T/L_p}, the pole of A-2.
/// let rt = Expr::frac(Expr::product(vec![Expr::symbol("R_p"), Expr::symbol("T")]), Expr::symbol("L_p"));
/// let q = Quantity::new("000.A2.exp", "a", Expr::call("exp", rt.negate()), Value::Real(0.886096));
/// assert_eq!(q.name, "a");
/// assert_eq!(q.latex(), "e^{-\\frac{R_{p} T}{L_{p}}}");
/// assert!(q.seed.is_none());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// The record id of the golden file this quantity answers
    /// (`"000.B1.wn"`), or a local id of the same shape for extra results.
    pub id: &'static str,
    /// A short machine-friendly name, unique within the case study
    /// (`"wn"`, `"A1"`, `"eq4.a1"`); the key of the JSON output.
    pub name: String,
    /// The analytic result as a formula of the presentation tree: a formula
    /// in the motor's parameters (`sqrt(K_e K_T/(J_m L_p))`) or a symbolic
    /// transfer function; `None` when there is none to show.
    pub analytic: Option<Formula>,
    /// The numeric value for the motor at hand.
    pub value: Value,
    /// The physical unit, where there is one (`"rad/s"`).
    pub unit: Option<&'static str>,
    /// What the seed prints, for the seeds' own motor.
    pub seed: Option<SeedValue>,
}

impl Quantity {
    /// A quantity with its analytic form, no unit and no seed value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// use zplane_poly::expr::Expr;
    /// let q = Quantity::new("000.B1.wn", "wn", Expr::symbol("omega_n"), Value::Real(1.0));
    /// assert_eq!((q.id, q.unit), ("000.B1.wn", None));
    /// assert_eq!(q.latex(), "\\omega_{n}");
    /// ```
    #[must_use]
    pub fn new(id: &'static str, name: &str, analytic: impl Into<Formula>, value: Value) -> Self {
        Self {
            id,
            name: name.to_string(),
            analytic: Some(analytic.into()),
            value,
            unit: None,
            seed: None,
        }
    }

    /// A quantity without an analytic form (a simulated series, a measured
    /// difference).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// let q = Quantity::plain("000.C1.x", "x", Value::Real(1.0));
    /// assert!(q.analytic.is_none() && q.latex().is_empty());
    /// ```
    #[must_use]
    pub fn plain(id: &'static str, name: &str, value: Value) -> Self {
        Self { id, name: name.to_string(), analytic: None, value, unit: None, seed: None }
    }

    /// The analytic form in LaTeX, rendered from its tree (empty when there
    /// is none): the `latex` field of the JSON output.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// use zplane_poly::expr::Expr;
    /// let q = Quantity::new("x", "T2", Expr::frac(Expr::symbol("T"), Expr::int(2)), Value::Real(1e-4));
    /// assert_eq!(q.latex(), "\\frac{T}{2}");
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        self.analytic.as_ref().map(Formula::latex).unwrap_or_default()
    }

    /// The same quantity with a unit.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// let q = Quantity::plain("000.B1.wn", "wn", Value::Real(1.0)).unit("rad/s");
    /// assert_eq!(q.unit, Some("rad/s"));
    /// ```
    #[must_use]
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// The same quantity with the seed's printed value, in words.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// let q = Quantity::plain("x", "a", Value::Real(0.5)).seed("0.6", false, Some("rounded"));
    /// assert_eq!(q.seed.unwrap().note.map(|n| n.text()).as_deref(), Some("rounded"));
    /// ```
    #[must_use]
    pub fn seed(self, printed: &str, agrees: bool, note: Option<&str>) -> Self {
        self.seed_prose(printed.into(), agrees, note.map(Prose::from))
    }

    /// The same quantity with the seed's printed value and note as prose
    /// that may hold formulas (a printed equation).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Prose, Quantity, Value};
    /// use zplane_poly::expr::Expr;
    /// let q = Quantity::plain("x", "a", Value::Real(1.0))
    ///     .seed_prose(Prose::from(Expr::symbol("omega_n")), false, Some(Prose::from("should be 1")));
    /// assert_eq!(q.seed.unwrap().printed.text(), "omega_n");
    /// ```
    #[must_use]
    pub fn seed_prose(mut self, printed: Prose, agrees: bool, note: Option<Prose>) -> Self {
        self.seed = Some(SeedValue { printed, agrees, note });
        self
    }
}
