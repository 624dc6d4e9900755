//! The facade's one error type, which every crate's error converts into.

use std::fmt;

/// Declares the facade's error enum from one list of `Variant(crate error)`
/// entries, each with its doc comment: the enum itself, [`Error::inner`]'s
/// match and one `From` impl per crate error, so that a crate's error is
/// added in one place.
macro_rules! crate_errors {
    (
        $(#[$attr:meta])*
        pub enum $name:ident {
            $($(#[doc = $doc:expr])* $variant:ident($ty:ty),)*
        }
    ) => {
        $(#[$attr])*
        pub enum $name {
            $($(#[doc = $doc])* $variant($ty),)*
        }

        impl $name {
            /// The wrapped crate error, as a trait object (the same as
            /// [`source`](std::error::Error::source), never `None`).
            ///
            /// # Examples
            /// ```
            /// let e: zplane::Error = zplane::poly::q("1/0").unwrap_err().into();
            /// assert!(matches!(e, zplane::Error::Parse(_)));
            /// assert_eq!(e.inner().to_string(), e.to_string());
            /// ```
            #[must_use]
            pub fn inner(&self) -> &(dyn std::error::Error + 'static) {
                match self {
                    $($name::$variant(e) => e,)*
                }
            }
        }

        $(
            impl From<$ty> for $name {
                fn from(e: $ty) -> Self {
                    $name::$variant(e)
                }
            }
        )*
    };
}

crate_errors! {
    /// Any error of the zplane crates, so that a program mixing parsing, algebra,
    /// conversion, stability tables, diagrams and the motor study can use `?`
    /// with one error type: `Result<(), zplane::Error>`.
    ///
    /// Each variant wraps the error of one crate unchanged. `Display` prints the
    /// wrapped error's message (in the library's terms: what was wrong, where,
    /// and what was expected), and [`source`](std::error::Error::source) returns
    /// the wrapped error, so a caller can match on the variant or downcast the
    /// source to reach the crate-level details (a [`ParseError`]'s byte span,
    /// say).
    ///
    /// [`ParseError`]: crate::poly::ParseError
    ///
    /// # Examples
    /// ```
    /// use zplane::prelude::*;
    ///
    /// fn closed_loop(text: &str) -> Result<Tf<Z, Q>, zplane::Error> {
    ///     let g = Tf::<Z, Q>::parse(text, Z::new(0.1))?; // a TfError
    ///     let p: Poly<Q> = "z - 1".parse()?; // a ParseError
    ///     let _ = p.div_rem(&p)?; // a PolyError
    ///     Ok(unity_feedback(&g, Sign::Negative)?)
    /// }
    ///
    /// assert_eq!(closed_loop("1/(z - 0.5)")?.to_string(), "1/(z + 0.5)");
    /// let e = closed_loop("1/(z - 0.5").unwrap_err();
    /// assert!(matches!(e, zplane::Error::Tf(_)));
    /// assert!(e.to_string().contains("expected ')'"), "{e}");
    /// assert!(std::error::Error::source(&e).is_some());
    /// # Ok::<(), zplane::Error>(())
    /// ```
    #[derive(Debug, Clone, PartialEq)]
    #[non_exhaustive]
    pub enum Error {
        /// A polynomial operation failed ([`crate::poly::PolyError`]).
        Poly(zplane_poly::PolyError),
        /// Text did not parse ([`crate::poly::ParseError`]: byte span and what was
        /// expected there).
        Parse(zplane_poly::ParseError),
        /// An expression tree is nested too deep to render
        /// ([`crate::poly::expr::DepthError`]: its depth and the limit).
        Depth(zplane_poly::expr::DepthError),
        /// A symbolic operation failed ([`crate::sym::SymError`]).
        Sym(zplane_sym::SymError),
        /// A transfer-function operation failed ([`crate::tf::TfError`]).
        Tf(zplane_tf::TfError),
        /// A continuous-to-discrete conversion failed ([`crate::tf::C2dError`]).
        C2d(zplane_tf::C2dError),
        /// A conversion method name is unknown ([`crate::tf::c2d::UnknownMethod`]).
        Method(zplane_tf::c2d::UnknownMethod),
        /// A stability table or test failed ([`crate::stability::StabilityError`]).
        Stability(zplane_stability::StabilityError),
        /// A block diagram is malformed or does not reduce
        /// ([`crate::diagram::DiagramError`]).
        Diagram(zplane_diagram::DiagramError),
        /// A hybrid simulation failed ([`crate::diagram::SimError`]).
        Sim(zplane_diagram::SimError),
        /// The motor case study failed ([`crate::motor::MotorError`]).
        Motor(zplane_motor::MotorError),
        /// The motor report could not be built ([`crate::motor::report::ReportError`]).
        Report(zplane_motor::report::ReportError),
        /// A figure could not be drawn ([`crate::plot::PlotError`]).
        Plot(zplane_plot::PlotError),
    }
}

/// `Result` with the facade's [`Error`].
///
/// # Examples
/// ```
/// fn half() -> zplane::Result<zplane::poly::Q> {
///     Ok(zplane::poly::q("0.5")?)
/// }
/// assert_eq!(half()?.to_string(), "1/2");
/// # Ok::<(), zplane::Error>(())
/// ```
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self.inner(), f)
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(self.inner())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error as _;

    /// Every crate error converts, prints its own message unchanged, and is
    /// the source.
    #[test]
    fn every_crate_error_converts_and_is_the_source() {
        let cases: Vec<(Error, String)> = vec![
            (
                zplane_poly::PolyError::DivisionByZero.into(),
                zplane_poly::PolyError::DivisionByZero.to_string(),
            ),
            {
                let p = zplane_poly::ParseError::new(2, 3, "expected ')'");
                (p.clone().into(), p.to_string())
            },
            {
                let d = zplane_poly::expr::DepthError { depth: 300, limit: 256 };
                (d.into(), d.to_string())
            },
            (
                zplane_sym::SymError::DivisionByZero.into(),
                zplane_sym::SymError::DivisionByZero.to_string(),
            ),
            (zplane_tf::TfError::ZeroPlant.into(), zplane_tf::TfError::ZeroPlant.to_string()),
            (
                zplane_tf::C2dError::ZeroDenominator.into(),
                zplane_tf::C2dError::ZeroDenominator.to_string(),
            ),
            {
                let m = "zz".parse::<zplane_tf::C2dMethod>().unwrap_err();
                (m.clone().into(), m.to_string())
            },
            (
                zplane_stability::StabilityError::ZeroPolynomial.into(),
                zplane_stability::StabilityError::ZeroPolynomial.to_string(),
            ),
            (
                zplane_diagram::DiagramError::NoOutput.into(),
                zplane_diagram::DiagramError::NoOutput.to_string(),
            ),
            (
                zplane_diagram::SimError::NoPeriod.into(),
                zplane_diagram::SimError::NoPeriod.to_string(),
            ),
            {
                let m = zplane_motor::DcMotor::default().set("Xp", "1").unwrap_err();
                (m.clone().into(), m.to_string())
            },
            {
                let p = zplane_plot::PlotError::Empty { what: "series" };
                (p.clone().into(), p.to_string())
            },
            {
                let p = zplane_plot::PlotError::Empty { what: "series" };
                let r = zplane_motor::report::ReportError::Plot { figure: "f".into(), error: p };
                (r.clone().into(), r.to_string())
            },
        ];
        for (e, msg) in cases {
            assert_eq!(e.to_string(), msg);
            assert!(!msg.is_empty());
            assert_eq!(e.source().map(ToString::to_string), Some(msg));
        }
    }
}
