//! Named results: the unit that the text table, the JSON output and the
//! report are all made of.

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
/// let q = Quantity::new("x", "a", "a", Value::Real(0.8861)).seed("0.8861", true, None);
/// let s = q.seed.unwrap();
/// assert!(s.agrees && s.note.is_none());
/// assert_eq!(s.printed, "0.8861");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SeedValue {
    /// The seed's text, as printed (`"0.8861"`, `"22.8833"`).
    pub printed: String,
    /// Whether the printed value agrees with the derived one to the digits
    /// printed.
    pub agrees: bool,
    /// Why they differ, or what the comparison needed (for instance a sign
    /// convention); `None` when nothing needs saying.
    pub note: Option<String>,
}

/// One derived quantity: its name, its analytic form, its value and what the
/// seed prints for it.
///
/// ```
/// use zplane_motor::{Quantity, Value};
///
/// let q = Quantity::new("000.A2.exp", "a", r"e^{-R_p T / L_p}", Value::Real(0.886096));
/// assert_eq!(q.name, "a");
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
    /// The analytic result in LaTeX: a formula in the motor's parameters
    /// (`\sqrt{\frac{R_p^2}{4 L_p^2} …}`) or a symbolic transfer function.
    pub latex: String,
    /// The numeric value for the motor at hand.
    pub value: Value,
    /// The physical unit, where there is one (`"rad/s"`).
    pub unit: Option<&'static str>,
    /// What the seed prints, for the seeds' own motor.
    pub seed: Option<SeedValue>,
}

impl Quantity {
    /// A quantity with no unit and no seed value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// let q = Quantity::new("000.B1.wn", "wn", r"\omega_n", Value::Real(1.0));
    /// assert_eq!((q.id, q.unit), ("000.B1.wn", None));
    /// ```
    #[must_use]
    pub fn new(id: &'static str, name: &str, latex: &str, value: Value) -> Self {
        Self { id, name: name.to_string(), latex: latex.to_string(), value, unit: None, seed: None }
    }

    /// The same quantity with a unit.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// let q = Quantity::new("000.B1.wn", "wn", r"\omega_n", Value::Real(1.0)).unit("rad/s");
    /// assert_eq!(q.unit, Some("rad/s"));
    /// ```
    #[must_use]
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// The same quantity with the seed's printed value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{Quantity, Value};
    /// let q = Quantity::new("x", "a", "a", Value::Real(0.5)).seed("0.6", false, Some("rounded"));
    /// assert_eq!(q.seed.unwrap().note.as_deref(), Some("rounded"));
    /// ```
    #[must_use]
    pub fn seed(mut self, printed: &str, agrees: bool, note: Option<&str>) -> Self {
        self.seed = Some(SeedValue {
            printed: printed.to_string(),
            agrees,
            note: note.map(str::to_string),
        });
        self
    }
}
