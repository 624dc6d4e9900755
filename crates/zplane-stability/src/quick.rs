//! The verdict alone, without the tables, and the work limit of the tables.
//!
//! A verdict needs only the signs the criteria read: for exact input the
//! count of Jury's integer rows (in z) or of the Routh rows (in s), and the
//! repeated-boundary-root step ([`crate::verdict::exact_verdict`]), none of
//! the textbook's rational entries, criteria texts or rendering. The tables
//! themselves hold about `(n + 1)^2 / 2` entries whose size grows linearly
//! down the rows; [`table_work_bits`] estimates their total size, which
//! [`MAX_TABLE_WORK_BITS`] bounds for callers that build them on request.

use zplane_poly::{Poly, Q, Var};

use crate::coeff::{Kind, StabCoeff};
use crate::error::StabilityError;
use crate::verdict::{Verdict, exact_verdict, in_z, to_exact};

/// The stability verdict of a characteristic polynomial (in z, `z^-1`, or s),
/// without building any table for display.
///
/// Exact input: exact, by the counts of Jury's integer rows (z) or the Routh
/// rows (s), the same counts the tables' verdicts come from. Float input: the
/// float Jury (z) or Routh (s) table's verdict, which may be
/// [`Verdict::TooCloseToCall`]. Symbolic input: [`Verdict::Conditional`].
///
/// # Errors
/// As [`crate::jury`] and [`crate::routh`].
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{verdict_only, Verdict};
/// // Example 4.3.11 of the textbook: poles 2 and 0.2 ± 0.4j.
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// assert_eq!(verdict_only(&p).unwrap(), Verdict::Unstable { outside: 1, on_boundary: 0 });
/// ```
pub fn verdict_only<C: StabCoeff>(p: &Poly<C>) -> Result<Verdict, StabilityError> {
    let p = in_z(p);
    crate::verdict::check_input(&p)?;
    let in_s = p.var() == Var::S;
    match C::KIND {
        Kind::Exact => {
            let q = to_exact(&p)?;
            if in_s {
                exact_verdict(&q, crate::routh::count_s_exact)
            } else {
                exact_verdict(&q, crate::jury::count_exact)
            }
        }
        Kind::Float if in_s => Ok(crate::routh(&p)?.verdict().clone()),
        Kind::Float => Ok(crate::jury(&p)?.verdict().clone()),
        Kind::Symbolic => Ok(Verdict::Conditional),
    }
}

/// The limit of [`table_work_bits`] for building exact tables on request:
/// `2^28` bits (some 80 million decimal digits of entries).
pub const MAX_TABLE_WORK_BITS: u128 = 1 << 28;

/// An estimate of the total size in bits of the exact stability tables of
/// `p`: `(n + 1)^2 / 2` entries of up to `max(64, (n + 1) B / 2)` bits, with
/// `n` the degree and `B` the bits of the largest numerator or denominator
/// of the primitive integer multiple of `p` (the rows' entries grow by about
/// `B` bits per row). An upper-bound style estimate, not a measurement: it
/// decides whether a table is built at all.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{table_work_bits, MAX_TABLE_WORK_BITS};
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// assert!(table_work_bits(&p) < 1000);
/// let big: Poly<Q> = "z^1000 - 0.5".parse().unwrap();
/// assert!(table_work_bits(&big) > MAX_TABLE_WORK_BITS);
/// ```
#[must_use]
pub fn table_work_bits(p: &Poly<Q>) -> u128 {
    let n = p.degree().unwrap_or(0) as u128;
    let prim = crate::int::Int::primitive(p);
    let b = prim.coeffs().iter().map(|c| c.0.bits()).max().unwrap_or(1) as u128;
    let entries = (n + 1) * (n + 1) / 2;
    entries * ((n + 1) * b / 2).max(64)
}
