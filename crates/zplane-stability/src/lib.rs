//! Jury, Raible and Routh-Hurwitz stability tests.
//!
//! Every test builds the textbook's table over the coefficient kind it is
//! given — exact rationals, `f64`, or symbolic rational functions — and reads
//! a verdict from it: exact for exact input, honest about rounding for floats
//! ([`Verdict::TooCloseToCall`]), and conditions plus a parameter region for
//! symbolic input.
//!
//! ```
//! use zplane_poly::{Poly, Q};
//! use zplane_stability::{raible, Verdict};
//! // Example 4.5.3 of the textbook: poles 2 and 0.2 ± 0.4j.
//! let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
//! let unstable = Verdict::Unstable { outside: 1, on_boundary: 0 };
//! assert_eq!(raible(&p).unwrap().verdict(), &unstable);
//! ```
//!
//! # Conventions
//! * Polynomials are [`zplane_poly::Poly`] values; tables print coefficients
//!   from the highest power down where the textbook does (Raible, Routh) and
//!   from `a_0` up where it does (Jury's first row).
//! * `outside` counts roots outside the unit circle (right half plane for a
//!   polynomial in s) with multiplicity, `on_boundary` those on it;
//!   `marginal` means none outside and all boundary roots simple.
//! * Exact input gives exact verdicts: no root is computed and no tolerance is
//!   involved. Tables may be scaled row by row by positive factors, which
//!   changes no sign the criteria read.
//!
//! # Exact tables: what is computed
//! * Jury's and Raible's arrays run the Schur–Cohn recursion on primitive
//!   integer rows (integer products, one content per row by Lehmer's gcd),
//!   so entries grow linearly with the row, never doubling. The textbook's
//!   rational entries are formed only for a table that shows them (degree
//!   up to [`TEXTBOOK_MAX_DEGREE`], entries within [`LARGE_ENTRY_BITS`]);
//!   Raible's multipliers are computed on the first request
//!   ([`RaibleTable::alphas`], the table, JSON), and so are Jury's and
//!   Raible's criteria with their texts ([`JuryTable::criteria`]; only a
//!   symbolic verdict reads them, so only symbolic tables build them at
//!   once). The values are the same either way.
//! * The verdict is read from the signs of those integer rows, exactly. A
//!   certified floating-point recursion could read the signs faster at
//!   large degrees, but the criteria (exact values per level) and the table
//!   need every primitive row anyway, so the rows are kept and the verdict
//!   costs nothing beyond them; at degree 100 with rational coefficients
//!   the rows (products and divisions of integers of up to some 20 000 bits)
//!   take about half a second.

mod accessors;
mod analysis;
mod circle;
mod coeff;
mod display;
mod eps;
mod error;
mod exact;
mod inclusion;
use zplane_poly::bigint as gcd;
mod int;
pub mod json;
mod jury;
mod present;
mod quick;
mod raible;
mod routh;
mod schur_cohn;
mod study;
mod symbolic;
mod symjury;
mod table;
#[doc(hidden)]
pub mod testing;
mod verdict;

pub use analysis::{Analysis, StabilityOptions, Tests, analyze};
pub use coeff::{Decision, F64e, Kind, LARGE_ENTRY_BITS, LARGE_ENTRY_DEGREE, StabCoeff, WorkCoeff};
pub use error::StabilityError;
pub use jury::{JuryTable, jury};
pub use quick::{
    MAX_SYM_TABLE_WORK, MAX_TABLE_WORK_BITS, sym_table_work, sym_tests_work, table_work_bits,
    verdict_only,
};
pub use raible::{RaibleTable, TEXTBOOK_MAX_DEGREE, raible};
pub use routh::{RouthTable, routh, routh_z};
pub use study::{Study, TestReport, TestTable, degree_drop_points, study, study_region};
pub use symbolic::region_json;
pub use table::{
    Cell, MAX_ALIGNED_WIDTH, MAX_SHOWN_CHARS, Row, Table, elide_long_numbers, elide_long_text,
};
pub use verdict::{Count, Criterion, Verdict};
