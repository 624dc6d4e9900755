//! The verdict alone, without the tables, and the work limit of the tables.
//!
//! **Certified fast path (polynomials in z).** The exact coefficients are
//! rounded to `f64`, each with a rigorous bound on its rounding error (the
//! difference to the exact value, computed exactly and rounded up), and
//! Jury's recursion runs on [`F64e`] — floats that carry a running bound on
//! their error — which reports a sign only when the value is further from
//! zero than twice its bound. When every first entry's sign is certain the
//! table is regular (no root on the circle: a root there makes a leading
//! determinant vanish), and the count of roots outside is that of the exact
//! recursion, so it is exact. When some sign is not certain (a root within
//! about the rounding of the circle, a singular table) the exact integer
//! recursion decides. At degree 1000 the float recursion is some 10^6
//! operations; the exact one multiplies integers of thousands of digits.
//!
//! Beyond some 25 degrees the float recursion's bound, which can double
//! with every level, swamps the entries, and it abstains. A square-free
//! polynomial is then counted from inclusion discs around its numeric roots
//! ([`crate::inclusion`]: Gerschgorin's theorem on the Weierstrass form,
//! every quantity bounded rigorously in floats), which decides whenever no
//! root is within about `10^-12` of the circle, at any degree: a random
//! integer polynomial of degree 1000, whose roots crowd the circle, in
//! tens of milliseconds, where the fixed-point Jury recursion (the next
//! stage) takes some 13 s. Repeated roots go to the square-free split
//! first ([`certified_or_square_free`]).
//!
//! A verdict needs only the signs the criteria read: for exact input the
//! count of Jury's integer rows (in z) or of the Routh rows (in s), and the
//! repeated-boundary-root step ([`crate::verdict::exact_verdict`]), none of
//! the textbook's rational entries, criteria texts or rendering. The tables
//! themselves hold about `(n + 1)^2 / 2` entries whose size grows linearly
//! down the rows; [`table_work_bits`] estimates their total size, which
//! [`MAX_TABLE_WORK_BITS`] bounds for callers that build them on request.

use zplane_poly::{Poly, Q, Var};

use crate::coeff::{F64e, Kind, StabCoeff};
use crate::error::StabilityError;
use crate::verdict::{Verdict, exact_verdict, to_exact};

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
    let p = p.in_z();
    crate::verdict::check_input(&p)?;
    let in_s = p.var() == Var::S;
    match C::KIND {
        Kind::Exact => {
            let q = to_exact(&p)?;
            if in_s {
                exact_verdict(&q, crate::routh::count_s_exact)
            } else {
                certified_or_square_free(&q)
            }
        }
        Kind::Float if in_s => Ok(crate::routh(&p)?.verdict().clone()),
        Kind::Float => Ok(crate::jury(&p)?.verdict().clone()),
        Kind::Symbolic => Ok(Verdict::Conditional),
    }
}

/// The exact verdict in z: the certified float recursion; when a sign is
/// uncertain, the square-free decomposition `p = c ∏ f_i^i` (Yun over the
/// integers with modular gcds, [`Poly::square_free`]; a square-free `p` is
/// recognised by one gcd modulo one prime) and each `f_i` counted on its
/// own, `outside = Σ i · outside(f_i)`, a boundary root repeated exactly when
/// it belongs to an `f_i` with `i ≥ 2`; a square-free `p` goes to the
/// inclusion discs, the fixed-point recursion, then the exact one.
///
/// Multiple roots make the recursion ill-conditioned (the bench's degree-1000
/// polynomial has 70 distinct roots of multiplicity up to 29: some 4000 bits
/// of fixed point, 9 s), while its square-free factors have degree at most
/// 45 and are certified in floats in about a millisecond.
fn certified_or_square_free(q: &Poly<Q>) -> Result<Verdict, StabilityError> {
    if let Some(v) = certified_jury(q) {
        return Ok(v);
    }
    let sf = q.square_free();
    if let [(_, 1)] = sf.as_slice() {
        return match certified_inclusion(q).or_else(|| certified_jury_mp(q)) {
            Some(v) => Ok(v),
            None => exact_verdict(q, crate::jury::count_exact),
        };
    }
    let (mut outside, mut on, mut repeated) = (0usize, 0usize, false);
    for (f, i) in &sf {
        let c = match certified_count(f) {
            Some(v) => crate::verdict::Count { outside: v.outside().unwrap_or(0), on_boundary: 0 },
            // Square-free: its boundary roots are simple, counted exactly.
            None => crate::jury::count_exact(f)?,
        };
        outside += i * c.outside;
        on += i * c.on_boundary;
        repeated |= *i >= 2 && c.on_boundary > 0;
    }
    Ok(Verdict::from_count(crate::verdict::Count { outside, on_boundary: on }, repeated))
}

/// The limit of [`table_work_bits`] for building exact tables on request:
/// `2^28` bits (some 80 million decimal digits of entries).
///
/// ```
/// assert_eq!(zplane_stability::MAX_TABLE_WORK_BITS, 1 << 28);
/// ```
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

/// The limit of [`sym_tests_work`] for building symbolic tables:
/// `4 · 10^6`, about 5 s of tables and regions on the reference machine
/// (2 cores; `z^n + K z^3 + 0.5 z + 0.1` with all three tests: 8 s at
/// `n = 40`, weighted estimate 5.8 · 10^6; 2.2 s at `n = 30`, 1.8 · 10^6).
///
/// ```
/// assert_eq!(zplane_stability::MAX_SYM_TABLE_WORK, 4_000_000);
/// ```
pub const MAX_SYM_TABLE_WORK: u128 = 4_000_000;

/// An estimate of the work of the symbolic tables (and their regions) of a
/// polynomial whose coefficients are rational functions of `s` parameters:
/// `(n + 1)^3 / 2 · (d (n + 1) + 1)^s`, with `n` the degree in the
/// variable and `d` the largest total degree in the parameters of a
/// coefficient's numerator or denominator. The fraction-free rows' entries
/// have parameter degree growing by about `d` per row, so an entry holds up
/// to `(d (n + 1) + 1)^s` terms, and there are some `(n + 1)^2 / 2` of them,
/// each formed from two rows above; the extra `n + 1` covers the regions'
/// criteria. The unit is about 1.5 µs of Jury's table and region
/// ([`sym_tests_work`] weighs the tests). An estimate for refusing work
/// before it starts, not a bound on time.
///
/// # Examples
/// ```
/// use zplane_stability::{sym_table_work, MAX_SYM_TABLE_WORK};
/// let p = zplane_sym::parse_poly_sym("z^2 + K z + 0.5", &["K"]).unwrap();
/// // n = 2, d = 1, one parameter: floor(3^3 / 2) · (1 · 3 + 1) = 13 · 4.
/// assert_eq!(sym_table_work(&p), 52);
/// let big = zplane_sym::parse_poly_sym("z^100 + K z + 0.5", &["K"]).unwrap();
/// assert!(sym_table_work(&big) > MAX_SYM_TABLE_WORK);
/// ```
#[must_use]
pub fn sym_table_work(p: &Poly<zplane_sym::RatFn>) -> u128 {
    let n = p.degree().unwrap_or(0) as u128;
    let mut symbols = Vec::new();
    let mut d = 0u128;
    for c in p.coeffs() {
        for m in [c.num(), c.den()] {
            d = d.max(u128::from(m.total_degree().unwrap_or(0)));
        }
        for s in c.symbols() {
            if !symbols.contains(&s) {
                symbols.push(s);
            }
        }
    }
    let per_entry = (d * (n + 1) + 1).saturating_pow(symbols.len() as u32);
    ((n + 1).pow(3) / 2).saturating_mul(per_entry)
}

/// The work of the named symbolic tests (`"jury"`, `"raible"`, `"routh"`)
/// and their regions: [`sym_table_work`] weighted by the measured cost of
/// each table per unit, Jury and Raible 1, Routh 2 (any other name counts
/// as Routh, the dearest). Measured on `z^n + K z^3 + 0.5 z + 0.1`
/// (release build, reference machine): at `n = 40` (1.45 · 10^6 units)
/// Jury 2.5 s, Raible 2.6 s, Routh 3.1 s; at `n = 60` (7.0 · 10^6) 9.8 s,
/// 10.9 s and 19 s. An estimate for refusing work before it starts, not a
/// bound on time.
///
/// # Examples
/// ```
/// use zplane_stability::{sym_table_work, sym_tests_work, MAX_SYM_TABLE_WORK};
/// let p = zplane_sym::parse_poly_sym("z^2 + K z + 0.5", &["K"]).unwrap();
/// assert_eq!(sym_tests_work(&p, &["jury", "raible", "routh"]), 4 * 52);
/// let p = zplane_sym::parse_poly_sym("z^60 + K z^3 + 0.5 z + 0.1", &["K"]).unwrap();
/// assert!(sym_tests_work(&p, &["routh"]) > MAX_SYM_TABLE_WORK);
/// let p = zplane_sym::parse_poly_sym("z^30 + K z^3 + 0.5 z + 0.1", &["K"]).unwrap();
/// assert!(sym_tests_work(&p, &["jury", "raible", "routh"]) < MAX_SYM_TABLE_WORK);
/// ```
#[must_use]
pub fn sym_tests_work(p: &Poly<zplane_sym::RatFn>, tests: &[&str]) -> u128 {
    let weight: u128 =
        tests.iter().map(|t| if matches!(*t, "jury" | "raible") { 1 } else { 2 }).sum();
    sym_table_work(p).saturating_mul(weight)
}

/// The roots of `p` outside the unit circle, from the certified Jury
/// recursions (floats, then fixed point); `None` when a sign stays uncertain.
fn certified_outside(p: &Poly<Q>) -> Option<usize> {
    match certified_count(p)? {
        Verdict::Stable => Some(0),
        Verdict::Unstable { outside, .. } => Some(outside),
        _ => None,
    }
}

/// The roots of `p` outside the unit circle when its Jury table is singular
/// (or too close to call in floats), counted on two circles around it: with
/// `c(r)` the number of roots of modulus greater than `r`, the roots of
/// `p(r z)` outside the unit circle are `c(r)`, and `c` does not increase, so
/// `c(1 - δ) = c(1 + δ)` proves that no root has `1 - δ < |z| ≤ 1 + δ` and
/// that `c(1)` is that common value, with no root on the circle. Each `c(r)`
/// is a certified count ([`certified_outside`]) of `p(r z)` with the exact
/// rational coefficients `a_k r^k`, whose table is regular for all but
/// finitely many `r`. Tries `δ = 2^-8, 2^-16, 2^-32, 2^-64` (a root within
/// `δ` of the circle, or a near-singular scaled table, moves on to the next);
/// `None` when no `δ` decides, for the exact limit method to settle.
///
/// Exact when it answers: both counts are exact (see the module notes) and
/// the step from them to `c(1)` is the monotonicity above.
pub(crate) fn annulus_count(p: &Poly<Q>) -> Option<usize> {
    use num_bigint::BigInt;
    let one = Q::from_integer(BigInt::from(1));
    for k in [8u32, 16, 32, 64] {
        let delta = Q::new(BigInt::from(1), BigInt::from(1) << k);
        let mut counts = [0usize; 2];
        for (slot, r) in [&one - &delta, &one + &delta].into_iter().enumerate() {
            let mut pow = one.clone();
            let mut c = Vec::with_capacity(p.coeffs().len());
            for a in p.coeffs() {
                c.push(a * &pow);
                pow *= &r;
            }
            match certified_outside(&Poly::from_ascending(c).with_var(Var::Z)) {
                Some(n) => counts[slot] = n,
                None => break,
            }
            if slot == 1 && counts[0] == counts[1] {
                return Some(counts[0]);
            }
        }
    }
    None
}

/// The coefficients of `2^-k p` (ascending) rounded to `f64`, each with a
/// rigorous bound on its rounding error, the leading one made positive (a
/// factor `±2^-k`: the same roots, and the same signs in Jury's recursion);
/// `None` when a coefficient is beyond `f64` after the scaling.
fn scaled_f64(p: &Poly<Q>) -> Option<Vec<F64e>> {
    use zplane_poly::coeff::q_to_f64;
    // A positive power of two brings the largest coefficient near 1 (the
    // same roots and signs), so that coefficients of thousands of bits
    // (a primitive integer polynomial of degree 1000) do not overflow.
    let shift = p
        .coeffs()
        .iter()
        .filter(|c| !num_traits::Zero::is_zero(*c))
        .map(|c| c.numer().bits() as i64 - c.denom().bits() as i64)
        .max()
        .unwrap_or(0);
    let scaled: Vec<Q> = if shift.abs() <= 64 {
        p.coeffs().to_vec()
    } else {
        let k = shift.unsigned_abs() as usize;
        p.coeffs()
            .iter()
            .map(|c| {
                if shift > 0 {
                    Q::new(c.numer().clone(), c.denom() << k)
                } else {
                    Q::new(c.numer() << k, c.denom().clone())
                }
            })
            .collect()
    };
    let mut asc = Vec::with_capacity(scaled.len());
    for c in &scaled {
        let v = q_to_f64(c);
        if !v.is_finite() {
            return None;
        }
        // The exact rounding error |c - v|, rounded up (its own conversion
        // is within a few units of the last place; 1e-10 relative covers it).
        let d = num_traits::Signed::abs(&(c - Q::from_float(v)?));
        let e = q_to_f64(&d);
        if !e.is_finite() {
            return None;
        }
        let e =
            if num_traits::Zero::is_zero(&d) { 0.0 } else { e * (1.0 + 1e-10) + f64::MIN_POSITIVE };
        asc.push(F64e { v, e });
    }
    // Jury's recursion reads signs relative to a positive leading coefficient.
    if asc.last().is_some_and(|a| a.v < 0.0) {
        for a in &mut asc {
            a.v = -a.v;
        }
    }
    Some(asc)
}

/// The verdict for a certified count of the roots outside (none on the circle).
fn outside_verdict(outside: usize) -> Verdict {
    Verdict::from_count(crate::verdict::Count { outside, on_boundary: 0 }, false)
}

/// Jury's count in floats with certified error bounds, for exact input;
/// `None` when some sign is not certain (or a coefficient overflows `f64`).
fn certified_jury(p: &Poly<Q>) -> Option<Verdict> {
    crate::jury::count_signs(scaled_f64(p)?).map(outside_verdict)
}

/// The count from inclusion discs around the numeric roots
/// ([`crate::inclusion`]), for exact input; `None` when a disc meets the
/// circle or the roots cannot be separated. Exact when it answers: every
/// bound is rigorous. Meant for square-free polynomials (multiple roots
/// make the root iteration slow and the discs large).
fn certified_inclusion(p: &Poly<Q>) -> Option<Verdict> {
    crate::inclusion::outside_by_inclusion(&scaled_f64(p)?).map(outside_verdict)
}

/// The certified counts in turn, cheapest first: Jury's recursion in
/// floats (decides low degrees), the inclusion discs (square-free
/// polynomials of any degree whose roots are not within about `10^-12`
/// of the circle), Jury's recursion in fixed point; `None` when none
/// decides.
fn certified_count(p: &Poly<Q>) -> Option<Verdict> {
    certified_jury(p).or_else(|| certified_inclusion(p)).or_else(|| certified_jury_mp(p))
}

/// Jury's recursion in fixed point with rigorous error bounds, at a working
/// precision chosen from the bound's growth actually seen; `None` when some
/// sign is still uncertain at the last precision tried (`4 (2n + 64)` bits).
///
/// The relative bound grows by a roughly constant number of bits per level
/// (about 2 for a random integer polynomial, whose reduced polynomials stay
/// ill-conditioned), so a first run at 128 bits that stops at level `L`
/// predicts some `128 n / L` bits for the whole recursion; the next run
/// takes 15% more. Since the bound of level `j` needs only enough bits to
/// survive the `n - j` levels still to come, each row is rounded to
/// `c + r (n - j)` bits (`r` the predicted bits per level, `c = 128` a
/// margin for a sudden cancellation: a root within `10^-30` of the circle
/// costs some 100 bits at the last level), the rows shortening and narrowing together. Each
/// failure after that takes `r` 50% and `c` 100% larger; the last run
/// keeps `4 (2n + 64)` bits at every level. A random
/// square-free polynomial of degree 1000 then takes some 2400 bits at the
/// top (about 5 times less work than the a-priori `4n + 128` bits that its
/// one failure at `2n + 64` led to). Exact when it answers: the precision
/// only decides whether a run succeeds ([`jury_fixed_point`]).
fn certified_jury_mp(p: &Poly<Q>) -> Option<Verdict> {
    use num_traits::Signed;
    let prim = crate::int::Int::primitive(p);
    let mut asc: Vec<num_bigint::BigInt> = prim.coeffs().iter().map(|c| c.0.clone()).collect();
    if asc.last().is_some_and(Signed::is_negative) {
        for a in &mut asc {
            *a = -std::mem::take(a);
        }
    }
    let n = asc.len() - 1;
    let last = 4 * (2 * n as u64 + 64);
    let (mut prec, mut margin, mut rate) = (128u64, 128.0, f64::INFINITY);
    loop {
        let level = match jury_fixed_point(&asc, prec, margin, rate) {
            Ok(outside) => return Some(outside_verdict(outside)),
            Err(level) => level,
        };
        if prec >= last {
            return None;
        }
        if rate.is_finite() {
            (rate, margin) = (1.5 * rate, 2.0 * margin);
        } else {
            rate = 1.15 * prec as f64 / level as f64;
        }
        prec = ((margin + rate * n as f64).ceil() as u64).max(prec + prec / 2).min(last);
        if prec == last {
            // The last run at the full precision throughout.
            rate = f64::INFINITY;
        }
    }
}

/// An upper bound `m · 2^x` on a non-negative quantity (`m` in `[1, 2)`, or
/// zero), for the fixed-point recursion's error bounds: the size of a float
/// with the range of the integers (bounds of thousands of bits), each
/// operation rounded up by a factor `1 + 2^-52` (twice the unit roundoff).
#[derive(Clone, Copy, Debug)]
struct Ub {
    m: f64,
    x: i64,
}

impl Ub {
    const ZERO: Ub = Ub { m: 0.0, x: 0 };
    const UP: f64 = 1.0 + f64::EPSILON;

    /// `m 2^x` with `m` brought into `[1, 2)` (exactly: only the exponent
    /// field changes). `m` must be finite and non-negative.
    fn norm(m: f64, x: i64) -> Ub {
        if m == 0.0 {
            return Ub::ZERO;
        }
        let bits = m.to_bits();
        let k = ((bits >> 52) & 0x7ff) as i64 - 1023;
        Ub { m: f64::from_bits((bits & !(0x7ff << 52)) | (1023 << 52)), x: x + k }
    }

    fn from_u64(v: u64) -> Ub {
        Ub::norm(v as f64 * Ub::UP, 0)
    }

    /// An upper bound on `|a|`, from its two leading 64-bit digits.
    fn of(a: &num_bigint::BigInt) -> Ub {
        let d: Vec<u64> = a.magnitude().iter_u64_digits().rev().take(2).collect();
        let len = a.magnitude().iter_u64_digits().len() as i64;
        match d[..] {
            [] => Ub::ZERO,
            [lo] => Ub::from_u64(lo),
            [hi, lo] => {
                // Below `lo` less than one of its units; three roundings.
                let m =
                    (hi as f64 * 2f64.powi(64) + (lo as f64 + 1.0)) * (1.0 + 4.0 * f64::EPSILON);
                Ub::norm(m, 64 * (len - 2))
            }
            _ => unreachable!("at most two digits taken"),
        }
    }

    fn mul(self, o: Ub) -> Ub {
        if self.m == 0.0 || o.m == 0.0 {
            return Ub::ZERO;
        }
        Ub::norm(self.m * o.m * Ub::UP, self.x + o.x)
    }

    fn add(self, o: Ub) -> Ub {
        let (big, small) = if self.x >= o.x { (self, o) } else { (o, self) };
        if small.m == 0.0 {
            return big;
        }
        if big.m == 0.0 {
            return small;
        }
        // small < 2^(small.x + 1): beyond 1000 bits below, 2^-990 covers it.
        let d = big.x - small.x;
        let t = if d > 1000 { 2f64.powi(-990) } else { small.m * 2f64.powi(-(d as i32)) };
        Ub::norm((big.m + t) * Ub::UP, big.x)
    }

    /// The bound divided by `2^s` (exact).
    fn shr(self, s: u64) -> Ub {
        if self.m == 0.0 { self } else { Ub { m: self.m, x: self.x - s as i64 } }
    }

    /// Whether `|v| > self` is certain: `|v| >= 2^(bits - 1)` and
    /// `self < 2^(x + 1)`.
    fn below(self, v: &num_bigint::BigInt) -> bool {
        let b = v.bits() as i64;
        b > 0 && (self.m == 0.0 || self.x + 2 <= b)
    }
}

/// Jury's recursion on fixed-point integers of at most `prec` bits, the row
/// of level `j` rounded to `margin + rate (n - j)` bits where that is less
/// (`rate` infinite: `prec` throughout), with
/// a rigorous error bound per entry (in units of the row's last place); the
/// roots outside.
///
/// `asc` holds integer coefficients with a positive leading one. Each row
/// is `m_k 2^t` with `|m_k| < 2^prec` and the exact (positively scaled)
/// value within `e_k 2^t`. The next row's exact products
/// `m_0 m_k - m_m m_{m-k}` carry the bound
/// `|m_0| e_k + e_0 |m_k| + e_0 e_k + |m_m| e_{m-k} + e_m |m_{m-k}| + e_m e_{m-k}`,
/// formed in [`Ub`] (rounded up); shifting right by `s` bits (a positive
/// factor, which changes no sign) adds less than one unit. A sign is read
/// only when `|m_0| > e_0` is certain. The count is then the exact
/// recursion's (every sign equals the exact table's, so it is regular).
///
/// # Errors
/// The level whose first entry's sign is not certain.
fn jury_fixed_point(
    asc: &[num_bigint::BigInt],
    prec: u64,
    margin: f64,
    rate: f64,
) -> Result<usize, usize> {
    use num_bigint::BigInt;
    use num_traits::Signed;
    let n = asc.len() - 1;
    // Rounds a row of level `j` down to its precision: floor division by
    // 2^s is within one unit (bounds within one unit more).
    let shrink = |vals: Vec<BigInt>, errs: Vec<Ub>, j: usize| -> (Vec<BigInt>, Vec<Ub>) {
        let prec = if rate.is_finite() {
            prec.min((margin + rate * (n - j) as f64).ceil() as u64)
        } else {
            prec
        };
        let top = vals.iter().map(BigInt::bits).max().unwrap_or(0);
        if top <= prec {
            return (vals, errs);
        }
        let s = top - prec;
        let one = Ub::from_u64(1);
        let vals = vals.into_iter().map(|m| m >> s).collect();
        let errs = errs.into_iter().map(|e| e.shr(s).add(one)).collect();
        (vals, errs)
    };
    let (mut row, mut err) = shrink(asc.to_vec(), vec![Ub::ZERO; n + 1], 0);
    // Signs as in the exact recursion: the leading coefficient is positive.
    let mut outside = 0;
    let mut s = false; // sign of s_1 = -a_n
    for level in 1..=n {
        let m = row.len() - 1;
        let abs: Vec<Ub> = row.iter().map(Ub::of).collect();
        let (a0, am) = (&row[0], &row[m]);
        let mut next = Vec::with_capacity(m);
        let mut next_err = Vec::with_capacity(m);
        for k in 0..m {
            let r = m - k;
            let mut v = a0 * &row[k];
            v -= am * &row[r];
            next.push(v);
            let e = abs[0]
                .mul(err[k])
                .add(err[0].mul(abs[k]))
                .add(err[0].mul(err[k]))
                .add(abs[m].mul(err[r]))
                .add(err[m].mul(abs[r]))
                .add(err[m].mul(err[r]));
            next_err.push(e);
        }
        (row, err) = shrink(next, next_err, level);
        if !err[0].below(&row[0]) {
            return Err(level);
        }
        let d = row[0].is_positive();
        // The sign of level j's a_0 against the leading one's (positive).
        if d != s {
            outside += 1;
        }
        s = d == s;
    }
    Ok(outside)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{q, random_poly};
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

        /// The fast verdict against the truth of chosen real roots: `a/b`
        /// inside, on or outside the circle by `|a| <=> |b|`, and roots
        /// `±(1 ± 10^-30)`, with a leading factor of either sign.
        #[test]
        fn verdict_only_matches_the_chosen_roots(
            roots in prop::collection::vec(prop_oneof![
                (-9i64..=9, 1i64..=9).prop_map(|(a, b)| (a, b, 0i64)),
                (prop::bool::ANY, prop::bool::ANY).prop_map(|(neg, up)| {
                    (if neg { -1 } else { 1 }, 1, if up { 1 } else { -1 })
                }),
            ], 1..=12),
            lead in prop_oneof![Just(1i64), Just(-3)],
        ) {
            let tiny = Q::new(1.into(), num_bigint::BigInt::from(10).pow(30));
            let mut p = Poly::constant(Q::from_integer(lead.into()));
            let (mut outside, mut on) = (0usize, Vec::new());
            for &(a, b, bump) in &roots {
                let r = Q::new(a.into(), b.into()) * (Q::from_integer(1.into()) + &tiny * Q::from_integer(bump.into()));
                let m = num_traits::Signed::abs(&r);
                let one = Q::from_integer(1.into());
                if m > one { outside += 1 } else if m == one { on.push(r.clone()) }
                p = &p * &Poly::from_ascending(vec![-r, one]);
            }
            let n = on.len();
            on.sort();
            on.dedup();
            let want = Verdict::from_count(crate::verdict::Count { outside, on_boundary: n }, on.len() < n);
            prop_assert_eq!(verdict_only(&p).unwrap(), want, "{}", p);
        }
    }

    /// The bench's rule: `r_k = (-1)^k (k mod 7 + 1)/(k mod 5 + 9)`, moduli
    /// at most 7/9.
    fn bench_poly(n: usize) -> Poly<Q> {
        let roots: Vec<Q> = (0..n as i64)
            .map(|k| {
                let s = if k % 2 == 0 { 1 } else { -1 };
                Q::new((s * (k % 7 + 1)).into(), (k % 5 + 9).into())
            })
            .collect();
        Poly::from_roots(&roots)
    }

    /// The bench's polynomial of degree `n` up to a positive factor:
    /// `∏ ((k mod 5 + 9) z - (-1)^k (k mod 7 + 1))`, multiplied by halves
    /// in integers (one root at a time over `Q` takes minutes at 1000).
    fn bench_poly_int(n: usize) -> Poly<Q> {
        use crate::int::Int;
        use zplane_poly::Coeff;
        let mut level: Vec<Poly<Int>> = (0..n as i64)
            .map(|k| {
                let s = if k % 2 == 0 { 1 } else { -1 };
                Poly::from_ascending(vec![
                    Int::from_i64(-s * (k % 7 + 1)),
                    Int::from_i64(k % 5 + 9),
                ])
            })
            .collect();
        while level.len() > 1 {
            level = level
                .chunks(2)
                .map(|c| if c.len() == 2 { &c[0] * &c[1] } else { c[0].clone() })
                .collect();
        }
        Poly::from_ascending(level[0].coeffs().iter().map(Int::to_q).collect::<Vec<_>>())
    }

    /// `p(2z)`: the roots halved.
    fn halved(p: &Poly<Q>) -> Poly<Q> {
        let mut pow = Q::from_integer(1.into());
        let mut c = Vec::new();
        for a in p.coeffs() {
            c.push(a * &pow);
            pow *= Q::from_integer(2.into());
        }
        Poly::from_ascending(c)
    }

    #[test]
    fn random_square_free_polynomials_are_counted_by_inclusion_discs() {
        // benches/peers/stability_random_mpmath.py 300 18 60 7 (numpy's
        // roots refined and certified by inclusion discs in mpmath at 60
        // digits, square-free by SymPy's gcd): 156 of the 300 roots outside,
        // the nearest 3.8e-6 from the circle; 32 of the 60, the nearest
        // 0.0041, the largest modulus 1.7555.
        let p = random_poly(300, 18);
        assert_eq!(certified_jury(&p), None, "floats abstain at this degree");
        let want = Verdict::Unstable { outside: 156, on_boundary: 0 };
        assert_eq!(certified_inclusion(&p), Some(want.clone()));
        assert_eq!(verdict_only(&p).unwrap(), want);
        let p = random_poly(60, 7);
        let want = Verdict::Unstable { outside: 32, on_boundary: 0 };
        assert_eq!(certified_inclusion(&p), Some(want.clone()));
        assert_eq!(certified_jury_mp(&p), Some(want));
        // p(2z) has the roots halved, all within 0.88: stable.
        assert_eq!(certified_inclusion(&halved(&p)), Some(Verdict::Stable));
    }

    #[test]
    fn fixed_point_precision_follows_the_bound_and_stays_certified() {
        // The counts of the random polynomials above (mpmath peer): 156 of
        // 300 and 32 of 60 outside, with the precision chosen from a first
        // run at 128 bits.
        let want = |outside| Some(Verdict::Unstable { outside, on_boundary: 0 });
        assert_eq!(certified_jury_mp(&random_poly(300, 18)), want(156));
        // A root at 1 + 10^-30 (33 outside): the cancellation it causes at
        // the last level needs more than the first prediction's margin.
        let r = Q::from_integer(1.into()) + Q::new(1.into(), num_bigint::BigInt::from(10).pow(30));
        let p = &random_poly(60, 7) * &Poly::from_roots(&[r]);
        assert_eq!(certified_jury_mp(&p), want(33));
        // A root on the circle: never certain at any precision.
        assert_eq!(certified_jury_mp(&(&random_poly(60, 7) * &q("z + 1"))), None);
        // At 128 bits the degree-300 recursion stops early (its bound gains
        // about two bits a level), at 1024 bits it completes.
        let prim = crate::int::Int::primitive(&random_poly(300, 18));
        let asc: Vec<num_bigint::BigInt> = prim.coeffs().iter().map(|c| c.0.clone()).collect();
        let stop = jury_fixed_point(&asc, 128, 64.0, f64::INFINITY).unwrap_err();
        assert!((40..100).contains(&stop), "{stop}");
        assert_eq!(jury_fixed_point(&asc, 1024, 64.0, f64::INFINITY), Ok(156));
    }

    #[test]
    fn upper_bounds_bound_the_exact_values() {
        use num_bigint::BigInt;
        // Ub against exact integers: 2^200 + 1, 3^150, and their product
        // and sum, each bound at least the value and within 2^-40 of it.
        let exact = |u: Ub| -> Q {
            let two = Q::from_integer(2.into());
            let m = Q::from_float(u.m).unwrap();
            if u.x >= 0 {
                m * num_traits::pow(two, u.x as usize)
            } else {
                m / num_traits::pow(two, (-u.x) as usize)
            }
        };
        let a = (BigInt::from(1) << 200) + 1;
        let b = num_traits::pow(BigInt::from(3), 150);
        let close = |u: Ub, v: &BigInt| {
            let v = Q::from_integer(v.clone());
            let e = exact(u);
            assert!(e >= v, "{u:?} below {v}");
            assert!(e <= &v * Q::new((BigInt::from(1) << 40) + 1, BigInt::from(1) << 40), "{u:?}");
        };
        close(Ub::of(&a), &a);
        close(Ub::of(&-b.clone()), &b);
        close(Ub::of(&a).mul(Ub::of(&b)), &(&a * &b));
        close(Ub::of(&a).add(Ub::of(&b)), &(&a + &b));
        close(Ub::of(&BigInt::from(7)).add(Ub::of(&a)), &(&a + 7));
        close(Ub::of(&a).shr(100), &(BigInt::from(1) << 100));
        assert!(Ub::of(&a).below(&(&a * 2)));
        assert!(!Ub::of(&a).below(&a));
    }

    #[test]
    fn inclusion_discs_abstain_near_the_circle_and_the_fallbacks_decide() {
        // The degree-60 polynomial above (32 outside, 28 inside, none within
        // 0.004 of the circle) and its halved form (all inside), times
        // factors whose roots are on or within 10^-30 of the circle: the
        // counts add (by hand).
        let one = Q::from_integer(1.into());
        let tiny = Q::new(1.into(), num_bigint::BigInt::from(10).pow(30));
        let p = random_poly(60, 7);
        let h = halved(&p);
        let near = |base: &Poly<Q>, r: Q| base * &Poly::from_roots(&[r]);
        let v = |p: &Poly<Q>| verdict_only(p).unwrap();
        let out_p = &one + &tiny;
        let in_p = &one - &tiny;
        for (base, outside) in [(&p, 32), (&h, 0)] {
            let f = near(base, out_p.clone());
            assert_eq!(certified_inclusion(&f), None);
            assert_eq!(v(&f), Verdict::Unstable { outside: outside + 1, on_boundary: 0 });
            let f = near(base, -in_p.clone());
            assert_eq!(certified_inclusion(&f), None);
            let want = if outside == 0 {
                Verdict::Stable
            } else {
                Verdict::Unstable { outside, on_boundary: 0 }
            };
            assert_eq!(v(&f), want);
        }
        // Boundary roots: a double one at -1 is unstable, simple ones at -1
        // and ±j marginal.
        let f = &h * &q("(z + 1)^2");
        assert_eq!(v(&f), Verdict::Unstable { outside: 0, on_boundary: 2 });
        let f = &h * &q("(z + 1)(z^2 + 1)");
        assert_eq!(certified_inclusion(&f), None);
        assert_eq!(v(&f), Verdict::Marginal { on_boundary: 3 });
        let f = &p * &q("(z^2 + 1)^2");
        assert_eq!(v(&f), Verdict::Unstable { outside: 32, on_boundary: 4 });
    }

    #[test]
    fn degree_1000_with_multiple_roots_is_counted_by_its_square_free_factors() {
        // Every root has modulus at most 7/9 (by construction): stable. The
        // 1000 roots take 70 values (k mod 70), up to 15-fold.
        let p = bench_poly_int(1000);
        let start = std::time::Instant::now();
        assert_eq!(verdict_only(&p).unwrap(), Verdict::Stable);
        // With one root 1 + 10^-30 instead of the last: one outside.
        let r = Q::from_integer(1.into()) + Q::new(1.into(), num_bigint::BigInt::from(10).pow(30));
        let p = &bench_poly_int(999) * &Poly::from_roots(&[r]);
        assert_eq!(verdict_only(&p).unwrap(), Verdict::Unstable { outside: 1, on_boundary: 0 });
        // Nine seconds of fixed point before; about a second for both here.
        assert!(start.elapsed() < std::time::Duration::from_secs(10), "{:?}", start.elapsed());
        // Repeated roots on the circle (by hand): a double root at -1 is
        // unstable; simple ones at -1 and ±j beside a triple 1/2 marginal.
        let v = verdict_only(&q("(z + 1)^2 (z - 0.5)^3")).unwrap();
        assert_eq!(v, Verdict::Unstable { outside: 0, on_boundary: 2 });
        let v = verdict_only(&q("(z + 1)(z^2 + 1)(z - 0.5)^3")).unwrap();
        assert_eq!(v, Verdict::Marginal { on_boundary: 3 });
        let v = verdict_only(&q("(z - 2)^4 (z + 0.25)^2 (z - 1)")).unwrap();
        assert_eq!(v, Verdict::Unstable { outside: 4, on_boundary: 1 });
    }

    #[test]
    fn large_degrees_are_certified_and_a_root_outside_by_1e_30_is_found() {
        // Every root has modulus <= 7/9: stable, decided in floats.
        // (Degree 1000 is in the bench: its recursion takes seconds here.)
        assert_eq!(certified_jury_mp(&bench_poly(100)), Some(Verdict::Stable));
        // One root at 1 + 10^-30: the floats abstain, the exact count finds it.
        let r = Q::from_integer(1.into()) + Q::new(1.into(), num_bigint::BigInt::from(10).pow(30));
        let p = &bench_poly(99) * &Poly::from_roots(&[r]);
        assert_eq!(certified_jury(&p), None);
        let mp = certified_jury_mp(&p);
        assert!(mp.is_none() || mp == Some(Verdict::Unstable { outside: 1, on_boundary: 0 }));
        assert_eq!(verdict_only(&p).unwrap(), Verdict::Unstable { outside: 1, on_boundary: 0 });
    }

    #[test]
    fn a_singular_table_of_degree_100_is_counted_on_two_circles() {
        // Issue 18: sum_k ((7919 k mod 97) - 48) z^k, k = 0..100. Its Jury
        // table is singular (the certified recursions abstain); mpmath's
        // roots at 200 digits (benches/peers/singular_jury_counts.py) put 46
        // outside, 54 inside, none within 0.0014 of the circle.
        let asc: Vec<Q> =
            (0..=100i64).map(|k| Q::from_integer(((7919 * k) % 97 - 48).into())).collect();
        let p = Poly::from_ascending(asc);
        assert_eq!(certified_jury(&p), None);
        assert_eq!(annulus_count(&p), Some(46));
        let start = std::time::Instant::now();
        assert_eq!(verdict_only(&p).unwrap(), Verdict::Unstable { outside: 46, on_boundary: 0 });
        assert_eq!(
            crate::jury(&p).unwrap().verdict(),
            &Verdict::Unstable { outside: 46, on_boundary: 0 }
        );
        assert_eq!(
            crate::raible(&p).unwrap().verdict(),
            &Verdict::Unstable { outside: 46, on_boundary: 0 }
        );
        // Minutes in exact series arithmetic before; well under a second now
        // even unoptimised.
        assert!(start.elapsed() < std::time::Duration::from_secs(20), "{:?}", start.elapsed());
        // Roots on the circle never give equal counts: (z - 1/2)(z^2 + 1).
        assert_eq!(annulus_count(&q("(z - 0.5)(z^2 + 1)")), None);
        // A root at 1 + 2^-12 lies between the circles 1 ± 2^-8 (counts 1
        // and 0 differ); at δ = 2^-16 both circles give 1 outside.
        assert_eq!(annulus_count(&q("(z - 0.5)(z - 1.000244140625)")), Some(1));
    }

    #[test]
    fn certified_path_decides_clear_cases_and_abstains_near_the_circle() {
        // Example 4.3.11: one root (2) outside.
        let v = certified_jury(&q("z^3 - 2.4z^2 + z - 0.4"));
        assert_eq!(v, Some(Verdict::Unstable { outside: 1, on_boundary: 0 }));
        // (z - 1/2)(z + 1/3): both inside.
        assert_eq!(certified_jury(&q("(z - 0.5)(z + 1/3)")), Some(Verdict::Stable));
        // A root at 1 + 10^-30: within rounding of the circle, so undecided
        // here; the exact recursion finds it outside.
        let p = q("(z - 0.5)(z - 1.000000000000000000000000000001)");
        assert_eq!(certified_jury(&p), None);
        assert_eq!(verdict_only(&p).unwrap(), Verdict::Unstable { outside: 1, on_boundary: 0 });
        // A root on the circle: singular, undecided; exact: marginal.
        let p = q("(z - 0.5)(z + 1)");
        assert_eq!(certified_jury(&p), None);
        assert_eq!(verdict_only(&p).unwrap(), Verdict::Marginal { on_boundary: 1 });
    }
}
