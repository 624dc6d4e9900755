//! The roots of an exact polynomial as rows to print: each distinct root
//! once, with its exact multiplicity, its exact form where there is one, and
//! the certified algebraic number it is.
//!
//! The rows are built from the exact factorization ([`ExactRoots`]): one
//! row per rational root, and for each irreducible factor one row per
//! [`ComplexAlgNum`] of its roots (the certificate is described in
//! [`ComplexAlgNum`]'s module). Each row's value is rounded from its own
//! algebraic number, and its closed form is chosen by the number's place
//! among the factor's roots (the larger real root, or the one above the
//! real axis, takes the `+` form), so no row is paired with another by
//! distance: two distinct roots whose values round to the same `f64` keep
//! their own descriptions.

use std::ops::Deref;

use num_complex::Complex64;
use num_traits::Signed;
use zplane_poly::coeff::q_to_f64;
use zplane_poly::expr::Expr;
use zplane_poly::roots::{ExactFactor, ExactRoots, RootForm, quadratic_root_exprs};
use zplane_poly::{Poly, PolyError, Q};

use crate::algnum::AlgNum;
use crate::calgnum::{ComplexAlgNum, factor_numbers};

/// Above this degree of an irreducible factor its roots are not described
/// as certified algebraic numbers: their rows are [`RootKind::Numeric`]
/// (exact evaluation at every root costs `O(n^3)` big-integer work).
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::roots::{ALGEBRAIC_MAX_DEGREE, RootKind, root_rows};
/// // z^65 - 2 is irreducible (Eisenstein at 2), one degree above the cap.
/// let p: Poly<Q> = format!("z^{} - 2", ALGEBRAIC_MAX_DEGREE + 1).parse()?;
/// let rows = root_rows(&p.try_exact_roots()?);
/// assert_eq!(rows.len(), 65);
/// assert!(rows.iter().all(|r| r.kind == RootKind::Numeric));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub const ALGEBRAIC_MAX_DEGREE: usize = 64;

/// What a row knows of its root exactly.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::roots::{RootKind, root_rows};
/// let p: Poly<Q> = "(z - 0.5)(z^2 - 2)".parse()?;
/// let rows = root_rows(&p.try_exact_roots()?);
/// assert!(matches!(&rows[1].kind, RootKind::Rational(q) if q.to_string() == "1/2"));
/// assert!(matches!(rows[0].kind, RootKind::Algebraic(_)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum RootKind {
    /// A rational root, this number exactly.
    Rational(Q),
    /// An irrational root, real or not, certified: its minimal polynomial
    /// (the row's irreducible factor, made primitive) and an isolating
    /// interval or box.
    Algebraic(Box<ComplexAlgNum>),
    /// A root of an irreducible factor of degree above
    /// [`ALGEBRAIC_MAX_DEGREE`], or one whose certification did not succeed
    /// (not seen): known numerically only, from the numeric solver of
    /// [`Poly::try_exact_roots`] (a few units of rounding in backward
    /// error), with no algebraic description.
    Numeric,
}

/// One distinct root of an exact polynomial: see the [module](self) docs.
///
/// The value, multiplicity and exact form are the library's [`RootForm`]
/// (which this derefs to: `r.value`, `r.multiplicity`, `r.exact()`,
/// `r.exact_expr`), the exact text derived from its tree; `kind` adds what
/// is known of the root exactly.
///
/// For a rational or algebraic root each part of the value is the `f64`
/// nearest to the exact part (as [`ComplexAlgNum::to_c64`] rounds; a real
/// root has imaginary part exactly 0, an imaginary one real part exactly
/// 0); for a [`RootKind::Numeric`] root it is the numeric solver's. The
/// exact form is there for rational roots and the roots of quadratic
/// factors.
///
/// # Examples
/// The poles of Example 4.3.11, `2` and `0.2 ± 0.4j`:
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::roots::root_rows;
/// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse()?;
/// let rows = root_rows(&d.try_exact_roots()?);
/// let texts: Vec<String> = rows.iter().filter_map(|r| r.exact()).collect();
/// assert_eq!(texts, ["2", "0.2 + 0.4j", "0.2 - 0.4j"]);
/// // The values are the nearest doubles to the exact roots.
/// assert_eq!(rows[1].value, Complex64::new(0.2, 0.4));
/// assert_eq!(rows[1].algebraic().unwrap().to_string(), "0.2 + 0.4j");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ExactRoot {
    /// The value, the exact multiplicity and the exact form where there is
    /// one.
    pub form: RootForm,
    /// What is known of the root exactly.
    pub kind: RootKind,
}

impl Deref for ExactRoot {
    type Target = RootForm;

    /// The row's [`RootForm`].
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::roots::exact_root_rows;
    /// let rows = exact_root_rows(&"(z - 0.5)^2".parse()?)?;
    /// assert_eq!((rows[0].value.re, rows[0].multiplicity), (0.5, 2));
    /// assert_eq!(rows[0].exact().as_deref(), Some("0.5"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    fn deref(&self) -> &RootForm {
        &self.form
    }
}

impl ExactRoot {
    /// The certified algebraic number of an irrational root, `None` for a
    /// rational or [`RootKind::Numeric`] one.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::roots::root_rows;
    /// let p: zplane_poly::Poly<zplane_poly::Q> = "z^2 + 3".parse()?;
    /// let rows = root_rows(&p.try_exact_roots()?);
    /// let a = rows[0].algebraic().unwrap();
    /// assert_eq!(a.to_c64(), rows[0].value);
    /// assert_eq!(rows[0].exact().as_deref(), Some("(sqrt(3))j"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn algebraic(&self) -> Option<&ComplexAlgNum> {
        match &self.kind {
            RootKind::Algebraic(a) => Some(a),
            RootKind::Rational(_) | RootKind::Numeric => None,
        }
    }

    fn new(
        value: Complex64,
        multiplicity: usize,
        exact_expr: Option<Expr>,
        kind: RootKind,
    ) -> Self {
        ExactRoot { form: RootForm { value, multiplicity, exact_expr }, kind }
    }

    /// The exact real value, for sorting roots whose values round alike.
    fn exact_real(&self) -> Option<AlgNum> {
        match &self.kind {
            RootKind::Rational(q) => Some(AlgNum::Rational(q.clone())),
            RootKind::Algebraic(a) => a.as_real().cloned(),
            RootKind::Numeric => None,
        }
    }
}

/// The rows of the distinct roots of an exact polynomial, from its exact
/// factorization: rational roots exactly, the roots of each irreducible
/// factor of degree at most [`ALGEBRAIC_MAX_DEGREE`] as certified algebraic
/// numbers (one row per number, with the factor's multiplicity), the roots
/// of larger factors numerically ([`RootKind::Numeric`]). Closed forms for
/// rational roots and the roots of quadratic factors. Sorted by decreasing
/// real part, then decreasing imaginary part, of the values; real roots
/// whose values are equal are ordered by their exact values. The
/// multiplicities add up to the degree.
///
/// # Examples
/// `(z^2 - 2)^2`: two rows, `±sqrt(2)`, each of multiplicity 2.
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::roots::root_rows;
/// let p: Poly<Q> = "(z^2 - 2)^2".parse()?;
/// let rows = root_rows(&p.try_exact_roots()?);
/// let seen: Vec<(f64, usize, String)> =
///     rows.iter().map(|r| (r.value.re, r.multiplicity, r.exact().unwrap())).collect();
/// let root2 = 2f64.sqrt();
/// assert_eq!(seen, [(root2, 2, "sqrt(2)".into()), (-root2, 2, "-sqrt(2)".into())]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn root_rows(e: &ExactRoots) -> Vec<ExactRoot> {
    let mut rows: Vec<ExactRoot> = e
        .rational
        .iter()
        .map(|(q, m)| {
            let value = Complex64::new(q_to_f64(q), 0.0);
            ExactRoot::new(value, *m, Some(Expr::exact(q.clone())), RootKind::Rational(q.clone()))
        })
        .collect();
    for fac in &e.factors {
        factor_rows(fac, &mut rows);
    }
    sort_rows(&mut rows);
    rows
}

/// The rows of one irreducible factor.
fn factor_rows(fac: &ExactFactor, rows: &mut Vec<ExactRoot>) {
    let trees = quadratic_root_exprs(&fac.poly);
    let m = fac.multiplicity;
    let numbers = (fac.poly.degree().unwrap_or(0) <= ALGEBRAIC_MAX_DEGREE)
        .then(|| factor_numbers(fac).ok())
        .flatten();
    let Some(numbers) = numbers else {
        // Numeric rows; a quadratic's roots are sorted as its closed forms
        // are ordered (the larger real part, or the upper one, first).
        for (i, &value) in fac.roots.iter().enumerate() {
            let tree = trees.as_ref().and_then(|t| t.get(i)).cloned();
            rows.push(ExactRoot::new(value, m, tree, RootKind::Numeric));
        }
        return;
    };
    for a in numbers {
        let tree = trees.as_ref().map(|[plus, minus]| {
            if is_plus_root(&fac.poly, &a) { plus.clone() } else { minus.clone() }
        });
        rows.push(ExactRoot::new(a.to_c64(), m, tree, RootKind::Algebraic(Box::new(a))));
    }
}

/// Whether the root `a` of the monic quadratic `z^2 + b z + c` is the one
/// of the `+` closed form `-b/2 + …`: the real root above `-b/2`, or the
/// root above the real axis (exact comparisons).
fn is_plus_root(f: &Poly<Q>, a: &ComplexAlgNum) -> bool {
    match a {
        ComplexAlgNum::Real(x) => {
            let mid = -f.coeff(1) / Q::from_integer(2.into());
            x.cmp_rational(&mid).is_gt()
        }
        ComplexAlgNum::NonReal { im, .. } => im.1.is_positive(),
    }
}

/// Sorts by decreasing real part, then decreasing imaginary part, of the
/// values; a run of equal values is ordered by exact value when all its
/// rows are real and exact (left in construction order otherwise).
fn sort_rows(rows: &mut [ExactRoot]) {
    rows.sort_by(|a, b| b.value.re.total_cmp(&a.value.re).then(b.value.im.total_cmp(&a.value.im)));
    let mut i = 0;
    while i < rows.len() {
        let v = rows[i].value;
        let mut j = i + 1;
        while j < rows.len() && rows[j].value == v {
            j += 1;
        }
        let run = &mut rows[i..j];
        let keys: Option<Vec<AlgNum>> = run.iter().map(ExactRoot::exact_real).collect();
        if let (true, Some(keys)) = (run.len() > 1, keys) {
            let mut order: Vec<usize> = (0..run.len()).collect();
            order.sort_by(|&x, &y| keys[y].cmp_exact(&keys[x]));
            let sorted: Vec<ExactRoot> = order.iter().map(|&k| run[k].clone()).collect();
            run.clone_from_slice(&sorted);
        }
        i = j;
    }
}

/// [`root_rows`] of an exact polynomial (none for a constant).
///
/// # Errors
/// The numeric solver's failure on a factor ([`Poly::try_exact_roots`]).
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::roots::exact_root_rows;
/// let rows = exact_root_rows(&"z^2 - z + 1".parse::<Poly<Q>>()?)?;
/// assert_eq!(rows[0].exact().as_deref(), Some("0.5 + (sqrt(3)/2)j"));
/// assert_eq!(rows[1].exact().as_deref(), Some("0.5 - (sqrt(3)/2)j"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn exact_root_rows(p: &Poly<Q>) -> Result<Vec<ExactRoot>, PolyError> {
    Ok(root_rows(&p.try_exact_roots()?))
}
