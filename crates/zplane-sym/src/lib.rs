//! Exact multivariate polynomials and rational functions over Q in named
//! symbols.
//!
//! `zplane-sym` supplies the symbolic coefficients of zplane: a gain `K`, a
//! sample period `T`, plant constants `K_T`, `J_m`, block names and atoms
//! such as `exp(-a T)`. [`RatFn`] is a field implementing the coefficient
//! traits of `zplane-poly`, so `Poly<RatFn>` is a polynomial in `z` whose
//! coefficients are rational functions of the parameters, and every algorithm
//! written generically over coefficients (Euclid, Möbius substitution, the
//! stability tables) runs on it. [`region`] turns sign conditions on rational
//! functions of one parameter into exact intervals.
//!
//! ```
//! use zplane_sym::{parse_poly_sym, region::{solve_region, Condition, Rel}};
//! // Example 4.5.5 of the textbook: z^2 + (K - 1.4)z + 0.4 with P(1) = K and
//! // P(-1) = 2.8 - K; Jury's conditions P(1) > 0, P(-1) > 0.
//! let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
//! let one = zplane_sym::RatFn::from(1);
//! let conds = [
//!     Condition::new(p.eval(&one), Rel::Gt),
//!     Condition::new(p.eval(&-one), Rel::Gt),
//! ];
//! assert_eq!(solve_region(&conds).unwrap().to_string(), "0 < K < 2.8");
//! ```
//!
//! # Conventions
//! * Symbols are interned process-wide and ordered by name (byte order), so
//!   normal forms and printing do not depend on creation order.
//! * Terms are in graded lexicographic order, highest first.
//! * A [`RatFn`] is always in lowest terms with integer coefficients of
//!   content 1 and a positive leading denominator coefficient: equal values
//!   have one representation.
//! * Exact throughout; `f64` appears only in [`RatFn::eval_f64`], in decimal
//!   approximations of algebraic numbers, and in the grid sampler for atoms.
//!
//! # Algorithms
//! The multivariate gcd is Brown's dense modular algorithm (images modulo
//! word-size primes by evaluation and interpolation, Chinese remaindering,
//! certified by exact division), with the recursive primitive PRS as the
//! fallback and reference (see [`gcd`]); the univariate gcd, which every
//! one-parameter table uses, is the modular algorithm over Z (see the `dense`
//! module): exact and free of the coefficient growth of Euclid over Q.
//!
//! Both have a *word-size fast path*, which [`RatFn::try_new`] (cancellation
//! to lowest terms) takes first: after clearing denominators, the integer
//! polynomials of everyday rational functions fit in 64-bit words, and so do
//! their gcd and cofactors. The fast path keeps the same algorithms but runs
//! them in machine integers — residues, Chinese remaindering in `u128`, the
//! certifying exact divisions in `i64`/`i128` (for several symbols on a
//! dense array indexed by the exponent vector), a filter that rejects a
//! wrong candidate by its value at `(1, …, 1)` before dividing — and builds
//! the big integers of the normal form once, at the end, with the content
//! and sign already applied. Brown's interpolation in each variable stops at
//! a degree bound taken from one univariate image rather than from the
//! inputs' degrees. Every word operation is bounds-checked: on overflow the
//! `BigInt` path runs instead and gives the same result. This is why
//! cancellation costs microseconds on small inputs, where the `BigInt`
//! arithmetic of `num-bigint` and the conversions between representations
//! dominated.

mod algnum;
mod algnum_map;
mod brown;
mod brown_word;
mod calgnum;
mod condition;
mod constregion;
mod dense;
mod error;
mod fmt;
mod fp;
pub mod gcd;
mod grid;
mod int;
mod isolate;
mod mpoly;
mod ops;
mod parse;
mod ratfn;
pub mod real;
pub mod roots;
mod solve;
mod sqrtregion;
mod symbol;
#[cfg(test)]
mod testutil;
mod word;

/// Sign conditions and their solution sets: exact intervals in one symbol,
/// simplified conditions and a grid sampler in several.
pub mod region {
    pub use crate::algnum::AlgNum;
    pub use crate::calgnum::ComplexAlgNum;
    pub use crate::condition::{Condition, Rel, simplify_conditions};
    pub use crate::constregion::ConstRoot;
    pub use crate::grid::{Grid, GridSpec, sample_grid};
    pub use crate::solve::{
        Bound, Interval, Region, conditions_hold_at, solve_region, solve_region_in,
    };
}

pub use error::SymError;
pub use mpoly::{MPoly, Monomial};
pub use parse::{parse_poly_sym, parse_ratfn, parse_ratio_sym, parse_ratio_sym_with};
pub use ratfn::RatFn;
pub use symbol::{Atom, AtomFn, Symbol};
