//! The one conversion between the planes for [`AnyTf`]: [`AnyTf::c2d`] plans
//! its route from the input, [`AnyTf::d2c`] goes back.

use num_complex::Complex64;
use zplane_poly::coeff::q_to_f64;
use zplane_poly::roots::{Root, multiplicities, sort_roots};
use zplane_poly::{FieldCoeff, Mobius, Poly, Q};
use zplane_sym::RatFn;

use super::{AnyTf, Period, Plane, Repr, reduce_parts};
use crate::c2d::{
    C2dError, C2dMethod, C2dOptions, Zpk, c2d_exact, c2d_exact_poles, c2d_parts, c2d_sym, c2d_zpk,
    c2d_zpk_parts, d2c_difference, d2c_exact_parts, d2c_parts,
};
use crate::{S, SamplePeriod, Tf, TfError};

/// Which route [`AnyTf::c2d_with_route`] took, and so how far its result is
/// exact.
///
/// # Examples
/// The route follows the input: exact coefficients and period with real
/// rational poles, parameters, complex poles, numbers.
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::any::{AnyTf, Parse, Period, Plane, Route};
/// use zplane_tf::c2d::C2dOptions;
/// let (t, zoh) = (Period::parse("0.1", &[])?, C2dOptions::default());
/// let route = |g: AnyTf| g.c2d_with_route(&t, &zoh).map(|(_, r)| r);
/// assert_eq!(route(AnyTf::parse("1/(s + 1)", &Parse::default())?)?, Route::Exact);
/// let k = Parse { params: &["K"], ..Parse::default() };
/// assert_eq!(route(AnyTf::parse("K/(s + 1)", &k)?)?, Route::Symbolic);
/// assert_eq!(route(AnyTf::parse("1/(s^2 + 2s + 2)", &Parse::default())?)?, Route::Factored);
/// let g = AnyTf::from_f64(Plane::S, None, Poly::one(), Poly::from_descending([1.0, 1.0]))?;
/// assert_eq!(route(g)?, Route::Numeric);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Route {
    /// Exact: the coefficients are exact rationals or exact expressions in
    /// the constants `e^{pT}` of the poles; their values are those of the
    /// expressions.
    Exact,
    /// The exact expressions are kept, but their `f64` values cancel (as the
    /// expanded coefficients of `1/(s + 1)^30` do); the values are those of
    /// the factored numeric route, with the exact zero coefficients kept zero.
    ExactFormsFactoredValues,
    /// Symbolic: rational functions of the parameters and of `e^{pT}` atoms.
    Symbolic,
    /// Numeric from the exact factorization of G(s): poles mapped as
    /// `e^{pT}` of the exact poles with exact multiplicities, numerators by
    /// the chain, residue or matrix-exponential routes of
    /// [`c2d_zpk`]. Taken where the exact route cannot
    /// go: complex or irrational poles, `matched`, prewarping, dead time.
    Factored,
    /// Numeric input: [`c2d_parts`].
    Numeric,
}

/// A conversion error as the crate's error.
fn conv(e: C2dError) -> TfError {
    TfError::from(e)
}

impl AnyTf {
    /// The pulse transfer function of this G(s) for the sample period `t`:
    /// [`AnyTf::c2d_with_route`] without the route.
    ///
    /// # Errors
    /// As [`AnyTf::c2d_with_route`].
    ///
    /// # Examples
    /// Example 4.4.1: the zero-order-hold equivalent of `2/(2s + 1)` at
    /// `T = 0.2` is `2(1 - e^{-1/10})/(z - e^{-1/10})` = `0.190325/(z - 0.904837)`.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// use zplane_tf::c2d::C2dOptions;
    /// let g = AnyTf::parse("2/(2s + 1)", &Parse::default())?;
    /// let gz = g.c2d(&Period::parse("0.2", &[])?, &C2dOptions::default())?;
    /// assert_eq!(gz.to_string(), "(2 - 2 exp(-0.1))/(z - exp(-0.1))");
    /// assert_eq!(gz.rounded_text(), "0.190325/(z - 0.904837)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn c2d(&self, t: &Period, opts: &C2dOptions) -> Result<AnyTf, TfError> {
        Ok(self.c2d_with_route(t, opts)?.0)
    }

    /// The pulse transfer function of this G(s) for the sample period `t`,
    /// with the method, prewarping and dead time of `opts`, and the route
    /// taken. The route is planned from the input:
    ///
    /// * **symbolic** coefficients, or a symbolic period: the residue rule
    ///   over rational functions ([`c2d_sym`]), exact
    ///   in the parameters; `T` may be a symbol. Complex poles, `matched`,
    ///   prewarping and dead time have no symbolic route and are errors.
    /// * **exact** coefficients and period, no dead time, no prewarping, not
    ///   `matched`: the exact rule ([`c2d_exact`]),
    ///   coefficients exact expressions in `e^{pT}` (rationals when every
    ///   pole is at `s = 0`), the poles the images `e^{pT}` of the exact
    ///   poles. The `f64` values of the exact expressions are checked against
    ///   the factored numeric route: where they disagree beyond rounding
    ///   (expanded products of many close poles cancel), the factored values
    ///   are kept beside the exact forms ([`Route::ExactFormsFactoredValues`]).
    /// * **exact** input where the exact rule cannot go (a denominator that
    ///   does not split into linear factors over Q, `matched`, prewarping,
    ///   dead time): numeric from the exact factorization ([`Route::Factored`]),
    ///   so the discrete poles are `e^{pT}` of the exact poles.
    /// * **numeric** coefficients: [`c2d_parts`].
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] for a function of `z` or `w`;
    /// [`TfError::Conversion`] for what the conversion refuses (an improper
    /// G(s), a bad prewarping frequency, a delay the method cannot take, …);
    /// [`TfError::Invalid`] for a symbolic period with numeric coefficients.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period, Route};
    /// use zplane_tf::c2d::{C2dMethod, C2dOptions};
    /// let t = Period::parse("0.1", &[])?;
    /// let g = AnyTf::parse("1/(s^2 + s + 1)", &Parse::default())?;
    /// // Complex poles: no exact closed form here, the factored numeric route.
    /// assert_eq!(g.c2d_with_route(&t, &C2dOptions::default())?.1, Route::Factored);
    /// let g = AnyTf::parse("1/(s(s + 2))", &Parse::default())?;
    /// assert_eq!(g.c2d_with_route(&t, &C2dOptions::default())?.1, Route::Exact);
    /// let m = C2dOptions { method: C2dMethod::Matched, ..Default::default() };
    /// assert_eq!(g.c2d_with_route(&t, &m)?.1, Route::Factored);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn c2d_with_route(&self, t: &Period, opts: &C2dOptions) -> Result<(AnyTf, Route), TfError> {
        if self.plane != Plane::S {
            return Err(TfError::WrongDomain { expected: "s", found: self.plane.name() });
        }
        match (&self.repr, t.as_exact()) {
            (Repr::Exact { num, den }, Some(tq)) => exact_or_numeric(num, den, tq, opts),
            (Repr::Exact { num, den }, None) => {
                let (n, d) =
                    (num.map(|c| RatFn::from(c.clone())), den.map(|c| RatFn::from(c.clone())));
                symbolic(&n, &d, t, &self.params, opts)
            }
            (Repr::Symbolic { num, den }, _) => symbolic(num, den, t, &self.params, opts),
            (Repr::Numeric(v), Some(tq)) => {
                let (n, d) = c2d_parts(&v.num, &v.den, q_to_f64(tq), opts).map_err(conv)?;
                let g = AnyTf::numeric(Plane::Z, Some(t.clone()), n, d, None, None)?;
                Ok((g, Route::Numeric))
            }
            (Repr::Numeric(_), None) => Err(TfError::Invalid {
                message: format!(
                    "the sample period {t} is symbolic, but the coefficients are numeric; expected a number for the period"
                ),
            }),
        }
    }

    /// The continuous G(s) of this pulse transfer function for its sample
    /// period, with the method of `opts`: `tustin`, `forward` and `backward`
    /// are exact substitutions (symbolic with symbolic coefficients); `zoh`
    /// is numeric (logarithms of the poles, taken from the exact
    /// factorization of an exact denominator).
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] for a function of `s` or `w`;
    /// [`TfError::NoSamplePeriod`]; [`TfError::NonCausal`];
    /// [`TfError::Conversion`] for a pole without a continuous preimage
    /// (`z = -1` for tustin, `0` or the negative real axis for zoh) and for
    /// `zoh` of symbolic coefficients.
    ///
    /// # Examples
    /// The inverse Tustin map of `0.1/(z - 0.9)` at `T = 0.1`, exactly.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// use zplane_tf::c2d::{C2dMethod, C2dOptions};
    /// let spec = Parse { period: Some(Period::parse("0.1", &[])?), ..Parse::default() };
    /// let g = AnyTf::parse("0.1/(z - 0.9)", &spec)?;
    /// let o = C2dOptions { method: C2dMethod::Tustin, ..Default::default() };
    /// // z = (20 + s)/(20 - s): 0.1 (20 - s)/(1.9 s + 2), made monic.
    /// assert_eq!(g.d2c(&o)?.to_string(), "(-1/19 s + 20/19)/(s + 20/19)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn d2c(&self, opts: &C2dOptions) -> Result<AnyTf, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let t = self.period.as_ref().ok_or(TfError::NoSamplePeriod)?;
        let method = opts.method;
        let (nd, dd) = self.degrees();
        if nd > dd {
            return Err(TfError::NonCausal { num_degree: nd, den_degree: dd });
        }
        match &self.repr {
            Repr::Exact { num, den } => {
                let tq = t.as_exact().cloned();
                match (method, tq) {
                    (C2dMethod::Tustin | C2dMethod::Forward | C2dMethod::Backward, Some(tq)) => {
                        // Over Q, without rational-function arithmetic.
                        let (sn, sd) = substitute_back(num, den, &tq, method)?;
                        AnyTf::from_exact(Plane::S, None, sn, sd)
                            .map(|g| AnyTf { params: self.params.clone(), ..g })
                    }
                    (C2dMethod::Tustin | C2dMethod::Forward | C2dMethod::Backward, None) => {
                        let (n, d) = (
                            num.map(|c| RatFn::from(c.clone())),
                            den.map(|c| RatFn::from(c.clone())),
                        );
                        let (sn, sd) = substitute_back(&n, &d, &t.to_ratfn(), method)?;
                        AnyTf::from_symbolic(Plane::S, None, &self.params, sn, sd)
                    }
                    (_, Some(tq)) => {
                        SamplePeriod::try_exact(tq.clone())?;
                        let o = C2dOptions { method, ..Default::default() };
                        let (n, d) = d2c_exact_parts(num, den, &tq, &o).map_err(conv)?;
                        AnyTf::from_f64(Plane::S, None, n, d)
                    }
                    (_, None) => Err(self.symbolic_zoh_back()),
                }
            }
            Repr::Symbolic { num, den } => match method {
                C2dMethod::Tustin | C2dMethod::Forward | C2dMethod::Backward => {
                    let (sn, sd) = substitute_back(num, den, &t.to_ratfn(), method)?;
                    AnyTf::from_symbolic(Plane::S, None, &self.params, sn, sd)
                }
                _ => Err(self.symbolic_zoh_back()),
            },
            Repr::Numeric(v) => {
                let tf = t.to_f64().ok_or_else(|| self.symbolic_zoh_back())?;
                let o = C2dOptions { method, ..Default::default() };
                let (n, d) = d2c_parts(&v.num, &v.den, tf, &o).map_err(conv)?;
                AnyTf::from_f64(Plane::S, None, n, d)
            }
        }
    }

    fn symbolic_zoh_back(&self) -> TfError {
        conv(C2dError::Unsupported {
            method: C2dMethod::Zoh,
            reason: "the zoh inverse takes logarithms of the poles and needs numbers for the coefficients and the period",
        })
    }

    /// The degrees of the numerator and denominator.
    pub(crate) fn degrees(&self) -> (usize, usize) {
        let d = |n: Option<usize>, z: bool| if z { 0 } else { n.unwrap_or(0) };
        match &self.repr {
            Repr::Exact { num, den } => (d(num.degree(), num.is_zero()), d(den.degree(), false)),
            Repr::Symbolic { num, den } => (d(num.degree(), num.is_zero()), d(den.degree(), false)),
            Repr::Numeric(v) => (d(v.num.degree(), v.num.is_zero()), d(v.den.degree(), false)),
        }
    }
}

/// The exact inverse substitutions: Tustin's `z = (c + s)/(c - s)`, `c = 2/T`
/// (a pole at `z = -1` has no image), and the difference methods.
fn substitute_back<C: FieldCoeff>(
    num: &Poly<C>,
    den: &Poly<C>,
    t: &C,
    method: C2dMethod,
) -> Result<(Poly<C>, Poly<C>), TfError> {
    if method != C2dMethod::Tustin {
        let (n, d) = d2c_difference(num, den, t.clone(), method).map_err(conv)?;
        return Ok(reduce_parts(n, d));
    }
    let one = C::one();
    let c = (one.clone() + one.clone()) / t.clone();
    let mo = Mobius::new(one.clone(), c.clone(), -one, c);
    let n = num.degree().unwrap_or(0).max(den.degree().unwrap_or(0));
    let (sn, sd) = Poly::mobius_ratio(num, den, &mo);
    if sd.degree().unwrap_or(0) < n {
        return Err(conv(C2dError::NoContinuousEquivalent { pole: Complex64::new(-1.0, 0.0) }));
    }
    Ok(reduce_parts(sn, sd))
}

/// The symbolic conversion ([`c2d_sym`]).
fn symbolic(
    num: &Poly<RatFn>,
    den: &Poly<RatFn>,
    t: &Period,
    params: &[String],
    opts: &C2dOptions,
) -> Result<(AnyTf, Route), TfError> {
    let (n, d) = c2d_sym(num, den, &t.to_ratfn(), opts).map_err(conv)?;
    let g = AnyTf::from_symbolic(Plane::Z, Some(t.clone()), params, n, d)?;
    Ok((g, Route::Symbolic))
}

/// Exact input and period: exact where the exact rule goes, numeric from the
/// exact factorization otherwise (the rule of [`AnyTf::c2d_with_route`]).
fn exact_or_numeric(
    num: &Poly<Q>,
    den: &Poly<Q>,
    t: &Q,
    opts: &C2dOptions,
) -> Result<(AnyTf, Route), TfError> {
    let method = opts.method;
    let period = Some(Period::exact(t.clone())?);
    let g = Tf::<S, Q>::try_new(num.clone(), den.clone(), S)?;
    // Dead time, prewarping and `matched` (which needs the zeros as numbers)
    // have no exact closed form.
    let exact_ok = opts.delay == 0.0 && opts.prewarp.is_none() && method != C2dMethod::Matched;
    let exact = if exact_ok {
        match c2d_exact(&g, t, opts) {
            Ok(gz) => Some(gz),
            // A denominator that does not split over Q (complex poles): numeric.
            Err(C2dError::Unsupported { .. }) => None,
            Err(e) => return Err(conv(e)),
        }
    } else {
        None
    };
    let Some(gz) = exact else {
        return Ok((factored(num, den, t, opts)?, Route::Factored));
    };
    let (n, d, _) = gz.into_parts();
    let mut poles = c2d_exact_poles(den, t, opts).map_err(conv)?;
    // The backward difference of an improper G(s): poles at z = 0.
    let excess = num.degree().unwrap_or(0).saturating_sub(den.degree().unwrap_or(0));
    if excess > 0 && method == C2dMethod::Backward {
        poles.push(Root { value: Complex64::new(0.0, 0.0), multiplicity: excess });
    }
    let values = |p: &Poly<RatFn>| -> Result<Poly<f64>, TfError> {
        let c: Result<Vec<f64>, _> =
            p.coeffs().iter().map(|c| c.eval_f64(&Default::default())).collect();
        Ok(Poly::from_ascending(c.map_err(|e| TfError::Invalid { message: e.to_string() })?))
    };
    let (vn, vd) = (values(&n)?, values(&d)?);
    // The f64 values of the exact forms can cancel (1/(s + 1)^30 gave a gain
    // of -4.6e-13 for 3.4e-63): where they disagree with the factored
    // numeric route (poles e^{pT}, numerator to relative accuracy) beyond
    // rounding, that route's values are kept, with the exact forms' zero
    // coefficients kept zero.
    if let Ok(f) = factored(num, den, t, opts) {
        if let Repr::Numeric(fv) = &f.repr {
            if !agree(&fv.num, &vn) || !agree(&fv.den, &vd) {
                let c: Vec<f64> = (0..=fv.num.degree().unwrap_or(0))
                    .map(|k| if n.coeff(k) == RatFn::zero_value() { 0.0 } else { fv.num.coeff(k) })
                    .collect();
                let g = AnyTf::numeric(
                    Plane::Z,
                    period,
                    Poly::from_ascending(c),
                    fv.den.clone(),
                    Some((n, d)),
                    fv.poles.clone(),
                )?;
                return Ok((g, Route::ExactFormsFactoredValues));
            }
        }
    }
    let g = AnyTf::numeric(Plane::Z, period, vn, vd, Some((n, d)), Some(poles))?;
    Ok((g, Route::Exact))
}

/// The numeric `c2d` of exact input: G(s) factored exactly
/// ([`Zpk::from_exact`]), then converted in factored form, so that the
/// discrete poles are the images `e^{pT}` of the exact poles with their
/// exact multiplicities.
fn factored(num: &Poly<Q>, den: &Poly<Q>, t: &Q, opts: &C2dOptions) -> Result<AnyTf, TfError> {
    let g = Zpk::from_exact(num, den).map_err(conv)?;
    let tf = q_to_f64(t);
    let (n, poles) = match opts.method {
        C2dMethod::Zoh | C2dMethod::Impulse | C2dMethod::Foh => {
            c2d_zpk_parts(&g, tf, opts).map_err(conv)?
        }
        _ => {
            let z = c2d_zpk(&g, tf, opts).map_err(conv)?;
            (z.num(), z.poles)
        }
    };
    let grouped = group_equal(&poles);
    let d = Zpk::new(Vec::new(), poles, 1.0).den();
    AnyTf::numeric(Plane::Z, Some(Period::exact(t.clone())?), n, d, None, Some(grouped))
}

/// Whether two polynomials have the same degree and each coefficient within
/// `1e-9` relative, or `1e-15` of the largest coefficient (the same values
/// up to rounding and mild cancellation).
fn agree(a: &Poly<f64>, b: &Poly<f64>) -> bool {
    if a.degree() != b.degree() {
        return false;
    }
    let m = a.coeffs().iter().chain(b.coeffs()).fold(0.0f64, |m, c| m.max(c.abs()));
    a.coeffs()
        .iter()
        .zip(b.coeffs())
        .all(|(x, y)| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()) + 1e-15 * m)
}

/// Equal values as one root with a multiplicity (the clustering rule's
/// counting), sorted as the root finder sorts.
fn group_equal(v: &[Complex64]) -> Vec<Root> {
    let mut out = multiplicities(v);
    sort_roots(&mut out);
    out
}
