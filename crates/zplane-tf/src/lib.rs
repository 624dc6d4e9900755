//! Rational transfer functions typed by domain: algebra, forms, bilinear maps,
//! difference equations and direct controller design.
//!
//! A [`Tf<D, C>`](Tf) is `num(x)/den(x)` in the domain `D` — [`S`]
//! (continuous), [`Z`] (discrete, with its [`SamplePeriod`]) or [`W`] (the
//! bilinear plane `w = c (z-1)/(z+1)`, with its [`WScale`]) — over
//! coefficients `C`: `f64`, exact rationals [`Q`](zplane_poly::Q), or any
//! other [`FieldCoeff`](zplane_poly::FieldCoeff) such as symbolic rational
//! functions.
//!
//! ```
//! use zplane_tf::{feedback, Sign, Tf, Z};
//! use zplane_poly::Q;
//! // Example 4.3.4 of the textbook with e^{-T} written as 0.9 to keep it short.
//! let g = Tf::<Z, Q>::parse("z/(z - 0.9)", Z::new(0.1))?;
//! let h = Tf::<Z, Q>::parse("z/(z - 1)", Z::new(0.1))?;
//! let y = feedback(&g, &h, Sign::Negative)?;
//! assert_eq!(y.to_string(), "(0.5z^2 - 0.5z)/(z^2 - 0.95z + 0.45)");
//! # Ok::<(), zplane_tf::TfError>(())
//! ```
//!
//! Adding an s-domain function to a z-domain one does not compile:
//! ```compile_fail
//! use zplane_tf::{Tf, S, Z};
//! use zplane_poly::Q;
//! let g: Tf<S, Q> = "1/(s + 1)".parse().unwrap();
//! let h = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
//! let _ = &g + &h;
//! ```
//! while two z-domain functions add (the same code with the domains agreeing):
//! ```
//! use zplane_tf::{Tf, S, Z};
//! use zplane_poly::Q;
//! let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
//! let h = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
//! let _ = &g + &h;
//! ```
//!
//! # Conventions
//! * Stored form: no leading zero coefficients, a monic denominator, a common
//!   power of the variable cancelled; exact kinds are gcd-reduced. Printing runs
//!   from the highest power down, except the z^-1 form, which runs up in z^-1.
//! * Sample periods are seconds, kept as `f64` and, where known, exactly;
//!   combining z-domain functions of different periods is an error value in the
//!   checked functions ([`series`], [`parallel`], [`feedback`], `try_mul`, …) and
//!   a panic in the operators.
//! * The w-plane is `w = c (z-1)/(z+1)`: `c = 1` before Routh, `c = 2/T`
//!   (Tustin) for Bode plots.
//! * Exact inputs give exact outputs; only root-based queries and forms
//!   (poles, zeros, zero-pole-gain, Bode form) are numeric.

pub mod analysis;
pub mod any;
mod bilinear;
mod bode;
pub mod c2d;
mod design;
mod diffeq;
mod domain;
mod error;
mod factors;
mod forms;
mod minreal;
mod numfmt;
mod ode;
mod ops;
mod parse;
pub mod period;
mod query;
mod tf;
mod zinv;
mod zpk;
pub mod ztrans;

pub use any::{AnyTf, Period};
pub use bilinear::{unwarp, warp};
pub use bode::{BodeDomain, BodeForm, BodeOptions, BodeStyle};
pub use c2d::{C2dError, C2dMethod, C2dOptions, c2d, d2c};
pub use design::{direct_design, feedforward_inverse, first_order_loop};
pub use diffeq::{DiffEq, DiffEqLatex, MAX_COEFF_SIZE, MAX_ODE_ORDER};
pub use domain::{Domain, S, SamplePeriod, W, WScale, Z};
pub use error::TfError;
pub use forms::TfLatex;
pub use minreal::{Cancellation, Minreal};
pub use numfmt::{Digits, SciStyle};
pub use ode::Ode;
pub use ops::{Sign, feedback, parallel, series, unity_feedback};
pub use tf::Tf;
pub use zinv::{ZinvForm, ZinvOptions};
pub use zpk::{ComplexFactors, ZpkForm, ZpkOptions};
