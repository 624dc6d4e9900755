//! Univariate polynomials over any coefficient field.
//!
//! `zplane-poly` is the ground the rest of zplane stands on: one dense
//! polynomial type [`Poly<C>`] that works over `f64`, `Complex64`, exact
//! rationals [`Q`] and (in `zplane-sym`) symbolic rational functions, through
//! the small trait family in [`coeff`].
//!
//! ```
//! use zplane_poly::{Poly, Q};
//! // Example 4.3.11 of the textbook: the characteristic polynomial factors exactly.
//! let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
//! let (q, r) = d.div_rem(&"z - 2".parse().unwrap()).unwrap();
//! assert!(r.is_zero());
//! assert_eq!(q.to_string(), "z^2 - 0.4z + 0.2");
//! ```
//!
//! # Conventions
//! * Index `k` of the coefficient vector is the coefficient of `x^k`;
//!   constructors name their order ([`Poly::from_ascending`],
//!   [`Poly::from_descending`]); printing runs from the highest power down.
//! * Decimal literals parse exactly: `0.368` is `46/125`. Converting to `f64`
//!   is an explicit step.
//! * Exact kinds decide zero exactly; float decisions (trimming, gcd,
//!   multiplicities) take a [`Tol`] that says relative to what.

pub mod bigint;
pub mod coeff;
mod descartes;
mod div;
mod error;
mod eval;
pub mod expr;
pub mod factor;
mod fmt;
mod intgcd;
#[doc(hidden)]
pub mod modp;
mod ops;
pub mod parse;
pub mod pfrac;
mod poly;
pub mod realroots;
pub mod roots;
mod subst;
#[cfg(feature = "testing")]
pub mod testing;

pub use coeff::{Approx, Coeff, FieldCoeff, MaybeSigned, Q, ToComplex, Tol};
pub use error::{ParseError, PolyError};
pub use factor::Factorization;
pub use fmt::Latex;
pub use parse::q;
pub use pfrac::{
    PartialFractions, PartialFractionsExact, partial_fractions, partial_fractions_exact,
};
pub use poly::{Poly, Var};
pub use realroots::{RealRootInterval, UnitCircleCount};
pub use roots::{ExactFactor, ExactRoots, Root, RootMethod, RootOptions};
pub use subst::Mobius;

pub use num_bigint::BigInt;
pub use num_complex::Complex64;
