//! The Routh-Hurwitz table, in s directly and in z through `z = (1 + w)/(1 - w)`
//! (textbook section 4.5, Examples 4.5.3 and 4.5.4).
//!
//! For `P(s) = p_n s^n + … + p_0` the first two rows hold `p_n, p_{n-2}, …` and
//! `p_{n-1}, p_{n-3}, …`; each further row is
//! `x_i = (r_0 q_{i+1} - q_0 r_{i+1}) / r_0` from the two rows `q`, `r` above
//! it. The number of sign changes in the first column is the number of roots
//! in the open right half plane. For a polynomial in z the bilinear map
//! `z = (1 + w)/(1 - w)` (times `(1 - w)^n`) takes the inside of the unit
//! circle to the left half plane; a root at `z = -1` goes to `w = ∞` and
//! lowers the degree, and is counted on the boundary.
//!
//! Special cases, handled exactly:
//! * **A row of zeros** at power `p - 1`: the row above gives the auxiliary
//!   polynomial `A(s)` (even or odd, its roots symmetric about the origin and
//!   a factor of `P`); the zero row is replaced by `A'(s)`. The rows from `A`
//!   on are the table of `A + A'`; their sign changes count the roots of `A` in
//!   the right half plane, `r_A`, and `A` has `deg A - 2 r_A` roots on the
//!   imaginary axis.
//! * **A zero first element in a non-zero row**: the table is rebuilt for the
//!   reversed polynomial `s^n P(1/s)` (roots `1/s_i`, the same half planes),
//!   and, should that also meet a zero, for `(s + a) P(s)`, `a = 1, 2, …`
//!   (one more root, in the left half plane). The table says which it shows.
//! * **Roots at `s = 0`** (`P(0) = 0`) are factored out first and counted on
//!   the axis.
//!
//! **Size.** Verdicts on exact input use the division-free rows
//! `sgn(r_0)(r_0 q_{i+1} - q_0 r_{i+1})` made primitive (the textbook row times
//! a positive factor).

use zplane_poly::expr::{Expr, Rel};
use zplane_poly::{Coeff, Mobius, Poly, Q, Var};

use crate::coeff::{Decision, Kind, StabCoeff, WorkCoeff};
use crate::error::StabilityError;
use crate::present;
use crate::raible::TEXTBOOK_MAX_DEGREE;
use crate::table::{Cell, Row, Table};
use crate::verdict::{Count, Criterion, Verdict, check_input, exact_verdict, to_exact};

/// How many `(s + a) P(s)` rebuilds are tried after the reversed polynomial.
const MAX_SHIFTS: i64 = 6;

/// One row of a Routh table: its power and entries.
#[derive(Debug, Clone)]
struct RRow<W> {
    power: usize,
    cells: Vec<W>,
    note: String,
}

/// A rendering as plain text and as LaTeX, from one tree.
type TextLatex = (String, String);

/// The table of one polynomial, possibly continued by the table of `A + A'`.
#[derive(Debug, Clone)]
struct Segment<W> {
    /// What polynomial the rows are of, when it is not the one asked for.
    note: Option<String>,
    rows: Vec<RRow<W>>,
    /// A row of zeros: the auxiliary polynomial's degree, its text and
    /// LaTeX (rendered from one tree), and the
    /// table of `A + A'` whose first row is this segment's last.
    aux: Option<(usize, TextLatex, Box<Segment<W>>)>,
    /// A zero first element that the reversed and the shifted polynomials
    /// did not avoid: the rows are the table up to it, and the counts come
    /// from the tables of `P(s ± ε)` in the limit `ε → 0+`.
    limit: Option<Box<Limit>>,
}

impl<W> Segment<W> {
    fn new(rows: Vec<RRow<W>>) -> Self {
        Segment { note: None, rows, aux: None, limit: None }
    }
}

/// The limit tables of a polynomial whose Routh table keeps a zero first
/// element.
///
/// `P(s + ε)` has the roots `r - ε`: for small `ε > 0` its roots in the open
/// right half plane are those of `P` (the imaginary-axis roots move left);
/// `P(s - ε)` has the roots `r + ε`: its right-half-plane roots are those of
/// `P` with `Re r >= 0`. Both tables are regular over series in `ε`: their
/// Hurwitz determinants are polynomials in `ε` that are non-zero for large
/// `|ε|` (all roots then lie on one side), so none vanishes identically, and
/// each sign is read from the lowest term of its series.
#[derive(Debug, Clone)]
struct Limit {
    /// The tables of `P(s + ε)` and `P(s - ε)`.
    plus: Vec<RRow<crate::eps::Eps>>,
    minus: Vec<RRow<crate::eps::Eps>>,
    /// Roots in the open right half plane and on the imaginary axis.
    count: Count,
}

enum Build<W> {
    Done(Segment<W>),
    /// A zero first element in a non-zero row of the given power, and the
    /// rows down to it.
    FirstZero(usize, Vec<RRow<W>>),
}

/// `Σ c_i s^(p - 2i)` as descending coefficients of degree `p`.
fn spread<W: WorkCoeff>(cells: &[W], p: usize) -> Vec<W> {
    let mut d = vec![W::zero(); p + 1];
    for (i, c) in cells.iter().enumerate() {
        if 2 * i <= p {
            d[2 * i] = c.clone();
        }
    }
    d
}

fn var_name(v: Var) -> &'static str {
    match v {
        Var::W => "w",
        _ => "s",
    }
}

/// Builds the table of `desc` (descending coefficients, leading non-zero,
/// constant non-zero). `scaled` uses the division-free, normalised rows.
fn build<W: WorkCoeff>(desc: &[W], scaled: bool, var: Var) -> Result<Build<W>, StabilityError> {
    let n = desc.len() - 1;
    let take = |start: usize| -> Vec<W> { desc.iter().skip(start).step_by(2).cloned().collect() };
    let mut rows = vec![RRow { power: n, cells: take(0), note: String::new() }];
    if n == 0 {
        return Ok(Build::Done(Segment::new(rows)));
    }
    let mut second = take(1);
    if scaled {
        W::normalise_row(&mut rows[0].cells);
        W::normalise_row(&mut second);
    }
    let mut pending = Some(second);
    loop {
        let next = pending.take().unwrap_or_default();
        let p = rows.last().map_or(0, |r| r.power) - 1;
        if next.iter().all(Coeff::is_zero) {
            // A row of zeros at power p: A(s) from the row above (power p + 1).
            let above = rows.last().cloned().unwrap_or_else(|| RRow {
                power: 0,
                cells: vec![],
                note: String::new(),
            });
            let a = spread(&above.cells, above.power);
            let a_poly = Poly::from_descending(a.clone());
            let da = a_poly.derivative();
            let tilde = (&a_poly + &da).to_descending();
            let sub = build_remedied(&tilde, scaled, var, 0)?;
            // The text as the polynomial displays (its display precision),
            // the LaTeX from the same tree.
            let a_var = a_poly.with_var(var);
            let text = (a_var.to_string(), present::render(&a_var.to_expr()).1);
            return Ok(Build::Done(Segment {
                aux: Some((above.power, text, Box::new(sub))),
                ..Segment::new(rows)
            }));
        }
        rows.push(RRow { power: p, cells: next, note: String::new() });
        if p == 0 {
            return Ok(Build::Done(Segment::new(rows)));
        }
        let k = rows.len() - 1;
        let (q, r) = (&rows[k - 1].cells, &rows[k].cells);
        if r[0].is_zero() {
            return Ok(Build::FirstZero(p, rows));
        }
        let len = (p - 1) / 2 + 1;
        let at = |v: &Vec<W>, i: usize| v.get(i).cloned().unwrap_or_else(W::zero);
        let mut x: Vec<W> = (0..len)
            .map(|i| {
                if scaled {
                    let d = r[0].clone() * at(q, i + 1) - q[0].clone() * at(r, i + 1);
                    if r[0].decide() == Decision::Negative { -d } else { d }
                } else {
                    W::routh_entry(&r[0], &q[0], &at(q, i + 1), &at(r, i + 1))
                }
            })
            .collect();
        if scaled {
            W::normalise_row(&mut x);
        }
        pending = Some(x);
    }
}

/// Builds the table, rebuilding for the reversed polynomial and then for
/// `(s + a) P(s)` when a first element vanishes in a non-zero row, and
/// completing it by the limit tables of `P(s ± ε)` ([`Limit`]) when those
/// meet zero first elements too.
fn build_remedied<W: WorkCoeff>(
    desc: &[W],
    scaled: bool,
    var: Var,
    _depth: usize,
) -> Result<Segment<W>, StabilityError> {
    let v = var_name(var);
    let (first_zero, stalled) = match build(desc, scaled, var)? {
        Build::Done(s) => return Ok(s),
        Build::FirstZero(p, rows) => (p, rows),
    };
    let rev: Vec<W> = desc.iter().rev().cloned().collect();
    if let Build::Done(mut s) = build(&rev, scaled, var)? {
        s.note = Some(format!(
            "a zero first element in row {v}^{first_zero}: table of the reversed polynomial {v}^n P(1/{v}) (same roots in each half plane)"
        ));
        return Ok(s);
    }
    let base = Poly::from_descending(desc.to_vec());
    for a in 1..=MAX_SHIFTS {
        let shifted =
            (&base * &Poly::from_ascending(vec![W::from_i64(a), W::one()])).to_descending();
        if let Build::Done(mut s) = build(&shifted, scaled, var)? {
            s.note = Some(format!(
                "a zero first element in row {v}^{first_zero}: table of ({v} + {a})P({v}) (one more root, in the left half plane)"
            ));
            return Ok(s);
        }
    }
    let Some(exact) = exact_desc(desc) else {
        return Err(StabilityError::Unresolved {
            test: "routh",
            what: format!(
                "zero first elements persisted after reversing and {MAX_SHIFTS} shifts \
                 (symbolic coefficients have no limit table here)"
            ),
        });
    };
    let limit = limit_tables(&exact, var)?;
    let shown = Poly::from_descending(exact).with_var(var);
    Ok(Segment {
        note: Some(format!(
            "P({v}) = {shown}: a zero first element in row {v}^{first_zero} (also for the reversed \
             polynomial and for ({v} + a)P({v}), a = 1 … {MAX_SHIFTS}): the roots are counted from \
             the tables of P({v} + ε) and P({v} - ε) as ε → 0+ (each sign is that of the lowest \
             power of ε)"
        )),
        limit: Some(Box::new(limit)),
        ..Segment::new(stalled)
    })
}

/// The exact values of numeric working coefficients.
fn exact_desc<W: WorkCoeff>(desc: &[W]) -> Option<Vec<Q>> {
    desc.iter().map(WorkCoeff::exact_value).collect()
}

/// The coefficients (descending in s) of `P(s + σε)` as series with `prec`
/// terms: the coefficient of `s^k` is `Σ_{j >= k} p_j C(j, k) (σε)^(j - k)`.
fn shifted_eps(desc: &[Q], sigma: i64, prec: usize) -> Vec<crate::eps::Eps> {
    use num_bigint::BigInt;
    let n = desc.len() - 1;
    let asc: Vec<&Q> = desc.iter().rev().collect();
    let mut out = Vec::with_capacity(n + 1);
    for k in (0..=n).rev() {
        // e_m = p_{k+m} C(k+m, k) σ^m, m = 0 … min(prec, n - k).
        let top = (n - k).min(prec);
        let mut c = Vec::with_capacity(top + 1);
        let mut binom = BigInt::from(1);
        for m in 0..=top {
            if m > 0 {
                binom = binom * BigInt::from(k + m) / BigInt::from(m);
            }
            let sign = if sigma < 0 && m % 2 == 1 { -1 } else { 1 };
            c.push(asc[k + m] * Q::from_integer(&binom * BigInt::from(sign)));
        }
        out.push(crate::eps::Eps::from_poly(&c, prec));
    }
    out
}

/// The tables of `P(s + ε)` and `P(s - ε)` over series in `ε`, with the
/// precision doubled until every first-column sign is known.
fn limit_tables(desc: &[Q], var: Var) -> Result<Limit, StabilityError> {
    let n = desc.len() - 1;
    // The Hurwitz determinants have degree at most n^2 in ε: that many
    // terms always decide (the cap only bounds the work).
    let cap = 2 * (n + 1) * (n + 1) + 8;
    let mut tables: Vec<(Vec<RRow<crate::eps::Eps>>, usize)> = Vec::new();
    for sigma in [1i64, -1] {
        let mut prec = 4;
        loop {
            let built = build(&shifted_eps(desc, sigma, prec), true, var)?;
            if let Build::Done(s) = built {
                if s.aux.is_none() {
                    if let Ok(c) = changes(&s.rows) {
                        tables.push((s.rows, c));
                        break;
                    }
                }
            }
            if prec > cap {
                return Err(StabilityError::Unresolved {
                    test: "routh",
                    what: format!(
                        "the limit tables of P(s ± ε) needed more than {prec} series terms"
                    ),
                });
            }
            prec *= 2;
        }
    }
    let (minus, v_minus) = tables.pop().unwrap_or_default();
    let (plus, v_plus) = tables.pop().unwrap_or_default();
    Ok(Limit {
        plus,
        minus,
        count: Count { outside: v_plus, on_boundary: v_minus.saturating_sub(v_plus) },
    })
}

/// Sign changes down the first column, or the row whose first entry is undecidable.
fn changes<W: WorkCoeff>(rows: &[RRow<W>]) -> Result<usize, (usize, Decision)> {
    let mut prev: Option<Decision> = None;
    let mut n = 0;
    for r in rows {
        let d = r.cells[0].decide();
        match d {
            Decision::Positive | Decision::Negative => {
                if prev.is_some_and(|p| p != d) {
                    n += 1;
                }
                prev = Some(d);
            }
            other => return Err((r.power, other)),
        }
    }
    Ok(n)
}

/// Right-half-plane and imaginary-axis counts of a segment.
fn count_segment<W: WorkCoeff>(s: &Segment<W>) -> Result<Count, (usize, Decision)> {
    if let Some(l) = &s.limit {
        return Ok(l.count);
    }
    let above = changes(&s.rows)?;
    match &s.aux {
        None => Ok(Count { outside: above, on_boundary: 0 }),
        Some((m, _, sub)) => {
            let r_a = count_segment(sub)?.outside;
            Ok(Count { outside: above + r_a, on_boundary: m.saturating_sub(2 * r_a) })
        }
    }
}

/// What the table is of: the polynomial tabled after factoring out roots at
/// 0, and the number of such roots.
fn prepare<W: WorkCoeff>(p: &Poly<W>) -> (usize, Vec<W>) {
    let (v, stripped) = p.strip_zero_roots();
    (v, stripped.to_descending())
}

/// Exact counts for a polynomial in s.
pub(crate) fn count_s_exact(p: &Poly<Q>) -> Result<Count, StabilityError> {
    let (v, desc) = prepare(&crate::int::Int::primitive(p));
    let seg = build_remedied(&desc, true, Var::S, 0)?;
    let c = count_segment(&seg).map_err(|(pw, _)| StabilityError::Unresolved {
        test: "routh",
        what: format!("first element of row s^{pw} is zero after the special-case steps"),
    })?;
    Ok(Count { outside: c.outside, on_boundary: c.on_boundary + v })
}

/// The unit bilinear map `z = (1 + w)/(1 - w)`.
fn to_w<C: Coeff>(p: &Poly<C>) -> Poly<C> {
    let m = Mobius::new(C::one(), C::one(), -C::one(), C::one());
    p.mobius(&m).with_var(Var::W)
}

/// For exact input (a working kind with [`Coeff::as_rational`], `Q`): the
/// w-polynomial through the primitive integer multiple `c · p` (integer
/// arithmetic), divided by `c` at the end.
fn to_w_exact<W: WorkCoeff>(p: &Poly<W>) -> Option<Poly<W>> {
    let q = p.as_rational()?;
    let pi = crate::int::Int::primitive(&q);
    let k = q.coeffs().iter().position(|x| !x.is_zero())?;
    // 1/c = q_k / (c q_k)
    let inv_c = q.coeffs()[k].clone() / pi.coeffs()[k].to_q();
    let w = to_w(&pi).map(|x| x.to_q() * inv_c.clone()).with_var(Var::W);
    Poly::from_rational(w)
}

/// Exact counts for a polynomial in z, through w: roots at `z = -1` lower the
/// degree of the w-polynomial and are on the unit circle.
fn count_z_exact(p: &Poly<Q>) -> Result<Count, StabilityError> {
    let n = p.degree().unwrap_or(0);
    // Only signs matter here: the w-polynomial of the primitive integer multiple.
    let w = to_w(&crate::int::Int::primitive(p)).map(crate::int::Int::to_q);
    let dropped = n - w.degree().unwrap_or(0);
    let c = count_s_exact(&w)?;
    Ok(Count { outside: c.outside, on_boundary: c.on_boundary + dropped })
}

/// The Routh-Hurwitz table of a polynomial, in s or (through w) in z.
///
/// # Examples
/// Example 4.5.3 of the textbook (golden record `002.4.5.3`):
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{routh_z, Verdict};
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let r = routh_z(&p).unwrap();
/// assert_eq!(r.poly().to_string(), "4.8w^3 + 3.2w^2 + 0.8w - 0.8");
/// assert_eq!(r.table().rows_text(), [vec!["4.8", "0.8"], vec!["3.2", "-0.8"], vec!["2", "0"], vec!["-0.8"]]);
/// assert_eq!(r.sign_changes(), Some(1));
/// assert_eq!(r.verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
/// ```
#[derive(Debug, Clone)]
pub struct RouthTable<C: StabCoeff> {
    z_poly: Option<Poly<C>>,
    poly: Poly<C>,
    zero_roots: usize,
    minus_one_roots: usize,
    segment: Segment<C::Work>,
    scaled: bool,
    criteria: Vec<Criterion<C::Work>>,
    verdict: Verdict,
}

/// The Routh-Hurwitz table of a polynomial in s: sign changes count the roots
/// in the open right half plane.
///
/// # Errors
/// [`StabilityError::ZeroPolynomial`], [`StabilityError::NotFinite`],
/// [`StabilityError::Unresolved`] if zero first elements persist.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{routh, Verdict};
/// // (s^2 + 1)(s + 1): a row of zeros, two roots on the imaginary axis.
/// let p: Poly<Q> = "(s^2 + 1)(s + 1)".parse().unwrap();
/// assert_eq!(routh(&p).unwrap().verdict(), &Verdict::Marginal { on_boundary: 2 });
/// ```
pub fn routh<C: StabCoeff>(p: &Poly<C>) -> Result<RouthTable<C>, StabilityError> {
    check_input(p)?;
    let p = p.clone().with_var(if p.var() == Var::W { Var::W } else { Var::S });
    routh_impl(None, p, 0, None)
}

/// The Routh-Hurwitz table of a polynomial in z through `z = (1 + w)/(1 - w)`:
/// sign changes count the roots outside the unit circle.
///
/// # Errors
/// As [`routh`].
///
/// # References
/// Textbook section 4.5, Examples 4.5.3 and 4.5.4.
///
/// # Examples
/// Example 4.5.3: `z^3 - 2.4z^2 + z - 0.4 = (z - 2)(z^2 - 0.4z + 0.2)` has one
/// root outside the circle, `z = 2` (`|0.2 ± 0.4j| = sqrt(0.2) < 1`; golden
/// `002.4.3.11.poles`).
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{routh_z, Verdict};
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// assert_eq!(routh_z(&p).unwrap().verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
/// ```
pub fn routh_z<C: StabCoeff>(p: &Poly<C>) -> Result<RouthTable<C>, StabilityError> {
    let p = &p.in_z();
    let n = check_input(p)?;
    // For floats the map runs over the working kind, so that every w
    // coefficient carries the bound on the rounding of the map itself.
    let (w, w_work) = if C::KIND == Kind::Float {
        let w_work = to_w(&p.map(StabCoeff::to_work));
        (w_work.map(C::from_work).with_var(Var::W), Some(w_work))
    } else {
        let p_work = p.map(StabCoeff::to_work);
        match to_w_exact(&p_work) {
            Some(w_work) => (w_work.map(C::from_work).with_var(Var::W), None),
            None => (to_w(p), None),
        }
    };
    let dropped = n - w.degree().unwrap_or(0);
    if w.is_zero() {
        return Err(StabilityError::ZeroPolynomial);
    }
    routh_impl(Some(p.clone()), w, dropped, w_work)
}

/// `work` is the tabled polynomial over the working kind when it was computed
/// there (the w-polynomial, with the rounding bounds of the map for floats).
fn routh_impl<C: StabCoeff>(
    z_poly: Option<Poly<C>>,
    poly: Poly<C>,
    minus_one_roots: usize,
    work: Option<Poly<C::Work>>,
) -> Result<RouthTable<C>, StabilityError> {
    let var = poly.var();
    let deg = poly.degree().unwrap_or(0);
    let (work, undecided_end) = match work {
        // Keep the coefficients the tabled polynomial has; a dropped one is
        // zero in value, and for floats it may be zero only within rounding.
        Some(w) => {
            let c = w.coeffs();
            let dropped_unsure =
                c.iter().skip(deg + 1).any(|x| x.decide() == Decision::WithinRounding);
            let kept: Vec<C::Work> = c.iter().take(deg + 1).cloned().collect();
            (Poly::from_ascending(kept).with_var(var), dropped_unsure)
        }
        None => (poly.map(StabCoeff::to_work), false),
    };
    // For floats, the end coefficients decide roots at the origin and (for
    // the w-polynomial) at z = -1; within rounding of zero they cannot be settled.
    let end_unsure = if C::KIND == Kind::Float {
        let c = work.coeffs();
        let unsure = |x: &C::Work| x.decide() == Decision::WithinRounding;
        let v = var_name(var);
        if undecided_end || c.last().is_some_and(unsure) {
            Some(format!("leading coefficient of the {v}-polynomial (its degree)"))
        } else if c.iter().find(|x| !x.is_zero()).is_some_and(unsure) {
            Some(format!("constant coefficient of the {v}-polynomial (a root at {v} = 0)"))
        } else {
            None
        }
    } else {
        None
    };
    let (zero_roots, desc) = prepare(&work);
    let mut scaled = C::KIND == Kind::Exact && desc.len() > TEXTBOOK_MAX_DEGREE + 1;
    let mut segment = match build_scaled_exact(&desc, var).filter(|_| scaled) {
        Some(s) => s,
        None => build_remedied(&desc, scaled, var, 0)?,
    };
    // Unscaled entries grew too long: show the scaled rows. Not for
    // symbolic entries: without a division by an earlier first element the
    // division-free rows' degrees in the parameters grow like the Fibonacci
    // numbers (225 in K at degree 12 for z^12 + K z^3 + 0.5z + 0.1, where the
    // reduced textbook entries have degree about the row's index).
    if !scaled && C::KIND != Kind::Symbolic && has_large(&segment) {
        scaled = true;
        segment = match build_scaled_exact(&desc, var) {
            Some(s) => s,
            None => build_remedied(&desc, true, var, 0)?,
        };
    }
    let mut criteria = first_column_criteria(&segment, var);
    criteria.extend(boundary_criteria(
        &segment,
        var,
        z_poly.is_some(),
        zero_roots,
        minus_one_roots,
    ));
    let exact_count: crate::verdict::CountFn =
        if z_poly.is_some() { count_z_exact } else { count_s_exact };
    let verdict = match C::KIND {
        Kind::Exact => {
            let src = z_poly.as_ref().unwrap_or(&poly);
            exact_verdict(&to_exact(src)?, exact_count)?
        }
        Kind::Float if end_unsure.is_some() => {
            Verdict::TooCloseToCall { test: "routh", criterion: end_unsure.unwrap_or_default() }
        }
        Kind::Float => {
            let counted = build_remedied(&desc, true, var, 0)
                .ok()
                .filter(|s| s.note.is_none() && s.aux.is_none() && s.limit.is_none())
                .map(|s| count_segment(&s));
            match counted {
                Some(Ok(c)) if zero_roots == 0 && minus_one_roots == 0 => {
                    Verdict::from_count(c, false)
                }
                Some(Err((pw, Decision::WithinRounding))) => Verdict::TooCloseToCall {
                    test: "routh",
                    criterion: format!(
                        "sign of the first element of row {}",
                        present::text(&present::row_power(var_name(var), pw))
                    ),
                },
                // Exact zeros (special cases): the floats are exact binary
                // rationals, so decide them exactly.
                _ => {
                    let src = z_poly.as_ref().unwrap_or(&poly);
                    exact_verdict(&to_exact(src)?, exact_count)?
                }
            }
        }
        Kind::Symbolic => crate::symbolic::symbolic_verdict(&criteria),
    };
    Ok(RouthTable { z_poly, poly, zero_roots, minus_one_roots, segment, scaled, criteria, verdict })
}

/// For exact input (a working kind with [`Coeff::as_rational`], `Q`): the
/// scaled table built over integers from the primitive integer multiple of
/// `desc` (scaled rows are primitive, so they do not depend on that positive
/// factor).
fn build_scaled_exact<W: WorkCoeff>(desc: &[W], var: Var) -> Option<Segment<W>> {
    let mut c: Vec<Q> = W::as_rationals(desc)?.into_owned();
    Q::normalise_row(&mut c);
    let ints: Vec<crate::int::Int> =
        c.into_iter().map(|x| crate::int::Int(x.to_integer())).collect();
    map_segment(build_remedied(&ints, true, var, 0).ok()?)
}

/// The integer table as one of the working kind ([`Coeff::from_rational`]),
/// when that kind runs the exact-rational algorithms.
fn map_segment<W: WorkCoeff>(s: Segment<crate::int::Int>) -> Option<Segment<W>> {
    let rows = s
        .rows
        .into_iter()
        .map(|r| {
            let cells =
                r.cells.iter().map(|x| W::from_rational(x.to_q())).collect::<Option<_>>()?;
            Some(RRow { power: r.power, cells, note: r.note })
        })
        .collect::<Option<_>>()?;
    let aux = match s.aux {
        Some((m, t, sub)) => Some((m, t, Box::new(map_segment(*sub)?))),
        None => None,
    };
    Some(Segment { note: s.note, rows, aux, limit: s.limit })
}

/// Whether some entry of the table is too long to show ([`WorkCoeff::is_large`]).
fn has_large<W: WorkCoeff>(s: &Segment<W>) -> bool {
    s.rows.iter().any(|r| r.cells.iter().any(WorkCoeff::is_large))
        || s.aux.as_ref().is_some_and(|(_, _, sub)| has_large(sub))
}

/// The first-column entries in order, through the auxiliary tables.
fn first_column<W: WorkCoeff>(s: &Segment<W>) -> Vec<(usize, W)> {
    let mut out: Vec<(usize, W)> = s.rows.iter().map(|r| (r.power, r.cells[0].clone())).collect();
    if let Some((_, _, sub)) = &s.aux {
        let skip = usize::from(sub.note.is_none());
        out.extend(first_column(sub).into_iter().skip(skip));
    }
    out
}

/// The conditions the first column does not show: a root at the origin of
/// the tabled polynomial (`s = 0`, or `z = 1` through w), a root at `z = -1`
/// (the w-polynomial's lost degree) and a row of zeros (an auxiliary
/// polynomial, whose roots are symmetric about the origin: on the imaginary
/// axis or in both half planes) each rule out stability. Each is a criterion
/// `0 > 0`, which fails: for a parameter, it holds for no value (a root or a
/// row of zeros found over the rational functions is there for every value
/// of the parameter, since the coefficient or row vanishes identically).
fn boundary_criteria<W: WorkCoeff>(
    s: &Segment<W>,
    var: Var,
    in_z: bool,
    zero_roots: usize,
    minus_one_roots: usize,
) -> Vec<Criterion<W>> {
    let v = var_name(var);
    let mut out = Vec::new();
    // LaTeX is set in math mode: prose goes in `\text{…}`, math as written.
    let mut push = |text: String, latex: String, detail: String| {
        out.push(Criterion::new(text, latex, detail, W::zero()));
    };
    if zero_roots > 0 {
        let (at, at_latex) = if in_z {
            (format!("{v} = 0 (z = 1)"), format!("{v} = 0 \\text{{ (}}z = 1\\text{{)}}"))
        } else {
            (format!("{v} = 0"), format!("{v} = 0"))
        };
        push(
            format!("no root at {at}"),
            format!("\\text{{no root at }} {at_latex}"),
            format!("{zero_roots} root(s) at {at}"),
        );
    }
    if minus_one_roots > 0 {
        push(
            "no root at z = -1 (the w-polynomial keeps the degree)".into(),
            "\\text{no root at } z = -1 \\text{ (the w-polynomial keeps the degree)}".into(),
            format!("{minus_one_roots} root(s) at z = -1"),
        );
    }
    let mut seg = s;
    while let Some((m, (text, latex), sub)) = &seg.aux {
        push(
            format!("no row of zeros (A({v}) = {text}: {m} roots symmetric about the origin)"),
            format!(
                "\\text{{no row of zeros (}}A({v}) = {latex}\\text{{: {m} roots symmetric about the origin)}}"
            ),
            format!("a row of zeros in row {v}^{}", m.saturating_sub(1)),
        );
        seg = sub;
    }
    out
}

/// "No sign change": every first-column entry has the sign of a reference
/// entry (the first one whose sign is known, else the first).
fn first_column_criteria<W: WorkCoeff>(s: &Segment<W>, var: Var) -> Vec<Criterion<W>> {
    let col = first_column(s);
    let v = var_name(var);
    let reference =
        col.iter().position(|(_, e)| matches!(e.decide(), Decision::Positive | Decision::Negative));
    let mut out = Vec::new();
    for (i, (pw, e)) in col.iter().enumerate() {
        // With no entry of known sign, each entry is compared with the first.
        if Some(i) == reference || (reference.is_none() && i == 0) {
            continue;
        }
        let crit = match reference {
            Some(r) => {
                let negative = col[r].1.decide() == Decision::Negative;
                let (expr, rel) =
                    if negative { (-e.clone(), Rel::Lt) } else { (e.clone(), Rel::Gt) };
                let (row_text, row_latex) = present::render(&present::row_power(v, *pw));
                let (entry_text, entry_latex) =
                    present::render(&present::vs_zero(present::value(e), rel));
                Criterion::new(
                    format!("first element of row {row_text} {} 0", rel.text()),
                    format!("\\text{{row }} {row_latex}: {entry_latex}"),
                    entry_text,
                    expr,
                )
            }
            None => {
                let e0 = &col[0].1;
                let rows = [col[0].0, *pw].map(|k| present::text(&present::row_power(v, k)));
                let product = Expr::Dot(vec![present::value(e0), present::value(e)]);
                let (text, latex) = present::render(&present::vs_zero(product, Rel::Gt));
                Criterion::new(
                    format!("first elements of rows {} and {} have one sign", rows[0], rows[1]),
                    latex,
                    text,
                    e0.clone() * e.clone(),
                )
            }
        };
        out.push(crit);
    }
    out
}

impl<C: StabCoeff> RouthTable<C> {
    /// The criteria (built with the table).
    fn criteria_slice(&self) -> &[Criterion<C::Work>] {
        &self.criteria
    }

    /// The polynomial in z, for [`routh_z`].
    ///
    /// # Examples
    /// `z^2 - 0.25` (roots ±1/2) through `z = (1 + w)/(1 - w)`; `(z + 1)(z - 0.5)`
    /// has a root at `z = -1` and `(z - 1)(z - 0.5)` one at `z = 1`, `w = 0`.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::routh_z;
    /// let p: Poly<Q> = "z^2 - 0.25".parse().unwrap();
    /// let t = routh_z(&p).unwrap();
    /// assert_eq!(t.z_poly(), Some(&p));
    /// let s: Poly<Q> = "s + 1".parse().unwrap();
    /// assert_eq!(zplane_stability::routh(&s).unwrap().z_poly(), None);
    /// ```
    #[must_use]
    pub fn z_poly(&self) -> Option<&Poly<C>> {
        self.z_poly.as_ref()
    }

    /// Roots at `z = -1` (the degree lost by the w-polynomial).
    ///
    /// # Examples
    /// `z^2 - 0.25` (roots ±1/2) through `z = (1 + w)/(1 - w)`; `(z + 1)(z - 0.5)`
    /// has a root at `z = -1` and `(z - 1)(z - 0.5)` one at `z = 1`, `w = 0`.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::routh_z;
    /// let p: Poly<Q> = "z^2 - 0.25".parse().unwrap();
    /// let t = routh_z(&p).unwrap();
    /// assert_eq!(t.minus_one_roots(), 0);
    /// let q: Poly<Q> = "(z + 1)(z - 0.5)".parse().unwrap();
    /// assert_eq!(routh_z(&q).unwrap().minus_one_roots(), 1);
    /// ```
    #[must_use]
    pub fn minus_one_roots(&self) -> usize {
        self.minus_one_roots
    }

    /// Roots at the origin of the tabled polynomial (`s = 0`, or `z = 1`).
    ///
    /// # Examples
    /// `z^2 - 0.25` (roots ±1/2) through `z = (1 + w)/(1 - w)`; `(z + 1)(z - 0.5)`
    /// has a root at `z = -1` and `(z - 1)(z - 0.5)` one at `z = 1`, `w = 0`.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::routh_z;
    /// let p: Poly<Q> = "z^2 - 0.25".parse().unwrap();
    /// let t = routh_z(&p).unwrap();
    /// assert_eq!(t.zero_roots(), 0);
    /// let q: Poly<Q> = "(z - 1)(z - 0.5)".parse().unwrap();
    /// assert_eq!(routh_z(&q).unwrap().zero_roots(), 1);
    /// ```
    #[must_use]
    pub fn zero_roots(&self) -> usize {
        self.zero_roots
    }

    /// The first column, top to bottom (through auxiliary rows).
    ///
    /// # Examples
    /// `s^3 + s^2 + 2s + 8`: first column `1, 1, (2 - 8)/1 = -6, 8` (by hand),
    /// two sign changes, two roots in the right half plane.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "s^3 + s^2 + 2s + 8".parse().unwrap();
    /// let t = zplane_stability::routh(&p).unwrap();
    /// let col: Vec<String> = t.first_column().iter().map(|c| c.to_string()).collect();
    /// assert_eq!(col, ["1", "1", "-6", "8"]);
    /// ```
    #[must_use]
    pub fn first_column(&self) -> Vec<C> {
        first_column(&self.segment).iter().map(|(_, e)| C::from_work(e)).collect()
    }

    /// Sign changes down the first column, when every sign is decided.
    ///
    /// # Examples
    /// `s^3 + s^2 + 2s + 8`: first column `1, 1, (2 - 8)/1 = -6, 8` (by hand),
    /// two sign changes, two roots in the right half plane.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "s^3 + s^2 + 2s + 8".parse().unwrap();
    /// let t = zplane_stability::routh(&p).unwrap();
    /// assert_eq!(t.sign_changes(), Some(2));
    /// ```
    #[must_use]
    pub fn sign_changes(&self) -> Option<usize> {
        let col = first_column(&self.segment);
        let mut prev: Option<Decision> = None;
        let mut n = 0;
        for (_, e) in col {
            let d = e.decide();
            if !matches!(d, Decision::Positive | Decision::Negative) {
                return None;
            }
            if prev.is_some_and(|p| p != d) {
                n += 1;
            }
            prev = Some(d);
        }
        Some(n)
    }

    /// The auxiliary polynomials of the rows of zeros, in order.
    ///
    /// # Examples
    /// `s^3 + s^2 + 2s + 8`: first column `1, 1, (2 - 8)/1 = -6, 8` (by hand),
    /// two sign changes, two roots in the right half plane.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "s^3 + s^2 + 2s + 8".parse().unwrap();
    /// let t = zplane_stability::routh(&p).unwrap();
    /// assert!(t.aux_polys().is_empty());
    /// // (s + 1)(s^2 + 1): the s^1 row vanishes; its auxiliary row is s^2 + 1.
    /// let q: Poly<Q> = "s^3 + s^2 + s + 1".parse().unwrap();
    /// assert_eq!(zplane_stability::routh(&q).unwrap().aux_polys().len(), 1);
    /// ```
    #[must_use]
    pub fn aux_polys(&self) -> Vec<String> {
        let mut out = Vec::new();
        let mut s = &self.segment;
        while let Some((_, (text, _), sub)) = &s.aux {
            out.push(text.clone());
            s = sub;
        }
        out
    }

    /// The table in the textbook's layout: one row per power, labelled `w^3`, …
    ///
    /// # Examples
    /// `s^3 + s^2 + 2s + 8`: first column `1, 1, (2 - 8)/1 = -6, 8` (by hand),
    /// two sign changes, two roots in the right half plane.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "s^3 + s^2 + 2s + 8".parse().unwrap();
    /// let t = zplane_stability::routh(&p).unwrap();
    /// assert_eq!(t.table().rows[0].label, "s^3");
    /// ```
    #[must_use]
    pub fn table(&self) -> Table {
        let v = var_name(self.poly.var());
        let mut rows = Vec::new();
        let mut notes = Vec::new();
        if let Some(z) = &self.z_poly {
            notes.push(format!("z = (1 + w)/(1 - w): {} becomes {}", z, self.poly));
        }
        if self.minus_one_roots > 0 {
            notes.push(format!(
                "{} root(s) at z = -1 (the w-polynomial loses that degree)",
                self.minus_one_roots
            ));
        }
        if self.zero_roots > 0 {
            notes.push(format!("{} root(s) at {v} = 0 factored out", self.zero_roots));
        }
        if self.scaled {
            notes.push("rows scaled by positive factors (signs unchanged)".into());
        }
        push_segment(&self.segment, v, &mut rows, &mut notes, false);
        Table { rows, notes }
    }

    /// `{"w_poly", "table", "conditions", "sign_changes", "verdict", …}`.
    ///
    /// # Examples
    /// `s^3 + s^2 + 2s + 8`: first column `1, 1, (2 - 8)/1 = -6, 8` (by hand),
    /// two sign changes, two roots in the right half plane.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "s^3 + s^2 + 2s + 8".parse().unwrap();
    /// let t = zplane_stability::routh(&p).unwrap();
    /// let v = t.to_json();
    /// assert_eq!(v["sign_changes"], 2);
    /// assert_eq!(v["verdict"], "unstable");
    /// ```
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        let mut extra = serde_json::json!({
            "poly": self.poly.to_string(),
            "sign_changes": self.sign_changes(),
            "aux": self.aux_polys(),
        });
        if self.z_poly.is_some() {
            extra["w_poly"] = serde_json::json!(self.poly.to_string());
        }
        self.test_json(extra)
    }
}

crate::accessors::table_accessors!(RouthTable);

fn push_segment<W: WorkCoeff>(
    s: &Segment<W>,
    v: &str,
    rows: &mut Vec<Row>,
    notes: &mut Vec<String>,
    skip_first: bool,
) {
    if let Some(n) = &s.note {
        notes.push(n.clone());
    }
    let start = usize::from(skip_first && s.note.is_none());
    for (i, r) in s.rows.iter().enumerate().skip(start) {
        let mut cells: Vec<Cell> = r.cells.iter().map(Cell::of).collect();
        // The s^1 row shows its computed trailing zero, as the textbook prints it.
        if r.power == 1 && cells.len() == 1 {
            cells.push(Cell::of(&W::zero()));
        }
        let mut note = r.note.clone();
        let mut note_latex = note.clone();
        if i + 1 == s.rows.len() {
            if let Some((_, (text, latex), _)) = &s.aux {
                note = format!("row of zeros next: A({v}) = {text}, replaced by A'({v})");
                // The array is set in math mode: the prose goes in \text{…}.
                note_latex = format!(
                    "\\text{{row of zeros next: }} A({v}) = {latex}\\text{{, replaced by }} A'({v})"
                );
            }
        }
        let (label, label_latex) = present::render(&present::row_power(v, r.power));
        rows.push(Row { label, label_latex, cells, note_latex, note });
    }
    if let Some(l) = &s.limit {
        for (table, sign) in [(&l.plus, "+"), (&l.minus, "-")] {
            for (i, r) in table.iter().enumerate() {
                let note =
                    if i == 0 { format!("P({v} {sign} ε), ε → 0+") } else { String::new() };
                let (label, label_latex) = present::render(&present::row_power(v, r.power));
                rows.push(Row {
                    label,
                    label_latex,
                    cells: r.cells.iter().map(Cell::of).collect(),
                    note_latex: note.replace('ε', "\\varepsilon"),
                    note,
                });
            }
        }
        notes.push(format!(
            "sign changes: {} for P({v} + ε) (roots with Re {v} > 0), {} for P({v} - ε) (roots with Re {v} >= 0)",
            l.count.outside,
            l.count.outside + l.count.on_boundary
        ));
    }
    if let Some((_, _, sub)) = &s.aux {
        push_segment(sub, v, rows, notes, true);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::q;

    #[test]
    fn counts_in_s() {
        let c = |s: &str| count_s_exact(&q(s).with_var(Var::S)).unwrap();
        assert_eq!(c("(z-1)(z+2)(z+3)"), Count { outside: 1, on_boundary: 0 });
        assert_eq!(c("(z^2+1)(z+1)"), Count { outside: 0, on_boundary: 2 });
        assert_eq!(c("(z^2+1)^2 (z+1)"), Count { outside: 0, on_boundary: 4 });
        assert_eq!(c("z^4 + 1"), Count { outside: 2, on_boundary: 0 });
        assert_eq!(c("z (z + 1)"), Count { outside: 0, on_boundary: 1 });
        // s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10: a zero first element (two roots on the right).
        assert_eq!(c("z^5 + 2z^4 + 2z^3 + 4z^2 + 11z + 10"), Count { outside: 2, on_boundary: 0 });
    }

    #[test]
    fn counts_in_z() {
        let c = |s: &str| count_z_exact(&q(s)).unwrap();
        assert_eq!(c("z^3 - 2.4z^2 + z - 0.4"), Count { outside: 1, on_boundary: 0 });
        assert_eq!(c("(z+1)(z-0.5)"), Count { outside: 0, on_boundary: 1 });
        assert_eq!(c("(z-1)(z+1)(z-3)"), Count { outside: 1, on_boundary: 2 });
    }
}
