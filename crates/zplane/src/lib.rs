//! zplane: symbolic-numeric transfer-function algebra for digital control.
//!
//! This crate is the front door. It re-exports the parts of the workspace
//! under short names, offers a [`prelude`] with the everyday names, and
//! carries the tutorials of `docs/` as doc-only modules under [`tutorial`],
//! so that every code block in them is compiled and run as a test.
//!
//! ```
//! use zplane::prelude::*;
//!
//! // Example 4.3.11 of the textbook: the poles of G(z) factor exactly.
//! let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse()?;
//! let (q, r) = d.div_rem(&"z - 2".parse()?)?;
//! assert!(r.is_zero());
//! assert_eq!(q.to_string(), "z^2 - 0.4z + 0.2");
//! # Ok::<(), zplane::Error>(())
//! ```
//!
//! The [`prelude`] holds the verbs by task — `c2d`, `feedback`, `step`,
//! `margins`, `root_locus`, `jury`, … — and every result prints
//! (`Display`). Example 4.6.2 of the textbook: `k/(s(s + 2))` sampled
//! without a hold at `T = 0.5 s`, and the gain where the loop goes unstable:
//!
//! ```
//! use zplane::prelude::*;
//!
//! let imp = C2dOptions { method: C2dMethod::Impulse, ..Default::default() };
//! let rl = root_locus(&c2d(&"1/(s (s + 2))".parse()?, 0.5, &imp)?)?;
//! // Golden 002.4.6.2.crossing: k = 4 coth(1/2) = 8.655813655.
//! assert!((rl.critical_gain().unwrap().to_f64() - 8.655813655).abs() < 1e-6);
//! assert_eq!(rl.to_string().lines().last(), Some("stable for 0 < K < 8.65581"));
//! # Ok::<(), zplane::Error>(())
//! ```
//!
//! # Parts
//! * [`poly`]: univariate polynomials over any coefficient field, exact
//!   rationals ([`Q`](poly::Q)), roots, the expression parser and printer.
//! * [`sym`]: exact rational functions of named parameters ([`RatFn`](sym::RatFn)),
//!   so that `z^2 + (K - 1.4)z + 0.4` is a polynomial with coefficients in Q(K).
//! * [`tf`]: transfer functions typed by domain ([`Tf`](tf::Tf) over
//!   [`S`](tf::S), [`Z`](tf::Z), [`W`](tf::W)), their forms and bilinear maps.
//! * [`stability`]: the Jury, Raible and Routh tests, exact, numeric and symbolic.
//! * [`diagram`]: sampled block diagrams, reduced by the starred-transform
//!   algebra and checked by a hybrid simulation.
//! * [`motor`]: the DC-motor case study of the seeds, end to end.
//! * [`plot`]: SVG figures (Bode, root locus, pole-zero map, responses).
//!
//! Every error of these crates converts into the one [`Error`], so a
//! program returns `Result<(), zplane::Error>` and uses `?` throughout.
//!
//! # Conventions
//! * Coefficient lists name their order: `Poly::from_descending([1.0, -2.4, 1.0])`
//!   is the textbook's order; printing runs from the highest power down.
//! * Decimal literals are exact: `0.368` parses to `46/125`. Converting to
//!   `f64` is an explicit step.
//! * Decisions that floating point makes take an explicit tolerance
//!   ([`Tol`](poly::Tol)); exact kinds ignore it.

mod error;

pub use error::{Error, Result};

#[doc(inline)]
pub use zplane_diagram as diagram;
#[doc(inline)]
pub use zplane_motor as motor;
#[doc(inline)]
pub use zplane_plot as plot;
#[doc(inline)]
pub use zplane_poly as poly;
#[doc(inline)]
pub use zplane_stability as stability;
#[doc(inline)]
pub use zplane_sym as sym;
#[doc(inline)]
pub use zplane_tf as tf;

pub mod prelude {
    //! The everyday names, by task: what a python-control user looks for first.
    //!
    //! | task | names |
    //! |------|-------|
    //! | build from text | [`Poly`]`: FromStr`, [`Tf::parse`], [`q`], [`parse_poly_sym`], [`parse_ratio_sym`], [`Diagram::parse`] |
    //! | print | `Display` on every result; [`display_roots`] for a list of roots |
    //! | convert | [`c2d`](fn@c2d), [`d2c`] ([`C2dOptions`], [`C2dMethod`]), `Tf::to_w`, `Tf::to_w_tustin` |
    //! | connect | [`series`], [`parallel`], [`feedback`], [`unity_feedback`] ([`Sign`]) |
    //! | respond | [`step`], [`impulse`], [`lsim`], [`step_info`], [`inverse_z`], [`step_transform`] |
    //! | frequency | [`bode`], [`margins`], [`bandwidth`] |
    //! | root locus | [`root_locus`] |
    //! | stability | [`jury`], [`raible`], [`routh`], [`routh_z`], [`analyze`] → [`Verdict`] |
    //! | diagrams | [`Diagram`] |
    //! | the motor study | [`DcMotor`] |
    //!
    //! The coefficient traits (`Coeff`, `FieldCoeff`, `Approx`, `MaybeSigned`,
    //! `ToComplex`) are plumbing: generic code names them from [`traits`]
    //! (`use zplane::prelude::traits::*`), everyday calls do not need them in
    //! scope. The crate-level error types are in their crates; the facade's one
    //! [`Error`](crate::Error) takes each of them through `?`.
    //!
    //! ```
    //! use zplane::prelude::*;
    //! let p = Poly::from_descending([1.0, -0.4, 0.2]);
    //! assert_eq!(p.to_string(), "z^2 - 0.4z + 0.2");
    //!
    //! // Example 4.3.5 of the textbook: K/s behind a zero-order hold, K = 1,
    //! // T = 0.1, closed by unity feedback: KT/(z - (1 - KT)) = 0.1/(z - 0.9).
    //! let g = c2d(&"1/s".parse()?, 0.1, &C2dOptions::default())?;
    //! let y = unity_feedback(&g, Sign::Negative)?;
    //! let k = step(&y, 3)?; // y(k) = 1 - 0.9^k: 0, 0.1, 0.19
    //! assert!((k[1] - 0.1).abs() < 1e-15 && (k[2] - 0.19).abs() < 1e-15);
    //! # Ok::<(), zplane::Error>(())
    //! ```

    // Numbers, polynomials and text.
    pub use zplane_poly::roots::display_roots;
    pub use zplane_poly::{Complex64, Poly, Q, Root, Tol, Var, q};
    pub use zplane_sym::{RatFn, Symbol, parse_poly_sym, parse_ratio_sym};

    // Transfer functions and their connections.
    pub use zplane_tf::{
        S, SamplePeriod, Sign, Tf, W, Z, feedback, parallel, series, unity_feedback,
    };
    // The runtime transfer-function value: plane × coefficient kind, an
    // exact period, parsed with declared parameters.
    pub use zplane_tf::any::Parse;
    pub use zplane_tf::{AnyTf, Period};

    // Continuous-to-discrete conversion.
    pub use zplane_tf::{C2dMethod, C2dOptions, c2d, d2c};

    // Responses, frequency response, root locus.
    pub use zplane_tf::analysis::invz::step_transform;
    pub use zplane_tf::analysis::{
        Bode, InverseZ, MarginOptions, Margins, RootLocus, StepInfo, StepInfoOptions, bandwidth,
        bode, impulse, inverse_z, lsim, margins, root_locus, step, step_info,
    };

    // Stability.
    pub use zplane_stability::{
        JuryTable, RaibleTable, RouthTable, StabilityOptions, Verdict, analyze, jury, raible,
        routh, routh_z,
    };

    // Sampled block diagrams and the motor study.
    pub use zplane_diagram::Diagram;
    pub use zplane_motor::DcMotor;

    /// The coefficient traits, for generic code over coefficient kinds.
    ///
    /// ```
    /// use zplane::prelude::traits::*;
    /// use zplane::prelude::*;
    /// fn leading<C: FieldCoeff>(p: &Poly<C>) -> C {
    ///     p.leading_coeff()
    /// }
    /// assert_eq!(leading(&"2z + 1".parse::<Poly<Q>>()?), q("2")?);
    /// # Ok::<(), zplane::Error>(())
    /// ```
    pub mod traits {
        pub use zplane_poly::{Approx, Coeff, FieldCoeff, MaybeSigned, ToComplex};
    }
}

/// Tutorials: the chapters of `docs/`, each compiled here so that its
/// examples run as tests.
#[doc = include_str!("../../../docs/README.md")]
pub mod tutorial {
    #[doc = include_str!("../../../docs/transfer-functions.md")]
    pub mod transfer_functions {}

    #[doc = include_str!("../../../docs/poles-and-zeros.md")]
    pub mod poles_and_zeros {}

    #[doc = include_str!("../../../docs/exact-algebra.md")]
    pub mod exact_algebra {}

    #[doc = include_str!("../../../docs/stability.md")]
    pub mod stability {}

    #[doc = include_str!("../../../docs/discretization.md")]
    pub mod discretization {}

    #[doc = include_str!("../../../docs/time-response.md")]
    pub mod time_response {}

    #[doc = include_str!("../../../docs/root-locus.md")]
    pub mod root_locus {}

    #[doc = include_str!("../../../docs/bode.md")]
    pub mod bode {}

    #[doc = include_str!("../../../docs/block-diagrams.md")]
    pub mod block_diagrams {}

    #[doc = include_str!("../../../docs/motor.md")]
    pub mod motor {}

    #[doc = include_str!("../../../docs/problems.md")]
    pub mod problems {}

    #[doc = include_str!("../../../docs/problems-signals.md")]
    pub mod problems_signals {}
}

/// The README's tour, compiled so that its example runs as a test.
#[doc = include_str!("../../../README.md")]
pub mod readme {}
