//! The analyses of [`AnyTf`]: frequency response and margins, root locus,
//! step transform, inverse Z-transform, final value and step figures of
//! merit. Each picks the typed analysis of [`crate::analysis`] that fits the
//! value's plane and coefficients and returns that analysis' result value
//! unchanged, so its accuracy is the typed analysis' (documented there).
//!
//! Coefficients that are known constants without parameters (`exp(-1)`,
//! `sqrt(2)`, the output of an exact `c2d`) flow into the same analyses:
//! the typed value keeps them exact ([`RatFn`]), and every numeric step of
//! the analysis reads each coefficient's certified, correctly rounded `f64`
//! ([`zplane_sym::real::to_f64`], through the `ToComplex` implementation of
//! [`RatFn`]). [`AnyTf::numeric_note`] says when that is the case.

use num_traits::One;
use zplane_poly::roots::RootForm;
use zplane_poly::{FieldCoeff, Poly, Q};
use zplane_sym::RatFn;

use super::{AnyTf, Numeric, Plane, Repr};
use crate::analysis::{
    Bode, FinalValue, InverseZ, InvzTerm, MarginOptions, Margins, Num, RootLocus, StepInfo,
    StepInfoOptions, SymInverseZ, Trace, TraceOptions,
};
use crate::{Domain, S, Tf, TfError, W, Z};

/// The typed value of every plane and of the three kinds the numeric
/// analyses take: exact rationals, `f64`, and known constants (rational
/// functions of constant atoms, read through their certified values).
enum Typed2 {
    SQ(Tf<S, Q>),
    ZQ(Tf<Z, Q>),
    WQ(Tf<W, Q>),
    SF(Tf<S, f64>),
    ZF(Tf<Z, f64>),
    WF(Tf<W, f64>),
    SK(Tf<S, RatFn>),
    ZK(Tf<Z, RatFn>),
    WK(Tf<W, RatFn>),
}

/// Runs `$body` on the typed value, whatever its plane and kind.
macro_rules! each {
    ($t:expr, $g:ident => $body:expr) => {
        match $t {
            Typed2::SQ($g) => $body,
            Typed2::ZQ($g) => $body,
            Typed2::WQ($g) => $body,
            Typed2::SF($g) => $body,
            Typed2::ZF($g) => $body,
            Typed2::WF($g) => $body,
            Typed2::SK($g) => $body,
            Typed2::ZK($g) => $body,
            Typed2::WK($g) => $body,
        }
    };
}

/// What the analyses of a function whose coefficients are known constants
/// say of their numbers ([`AnyTf::numeric_note`]).
///
/// # Examples
/// ```
/// use zplane_tf::any::{AnyTf, Parse, KNOWN_CONSTANTS_NOTE};
/// let g = AnyTf::parse("exp(-1)/(z - 0.5)", &Parse::default())?;
/// assert_eq!(g.numeric_note(), Some(KNOWN_CONSTANTS_NOTE));
/// // Rational coefficients are exact: no note.
/// assert_eq!(AnyTf::parse("0.5/(z - 0.5)", &Parse::default())?.numeric_note(), None);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub const KNOWN_CONSTANTS_NOTE: &str = "the coefficients contain known constants: the results are computed numerically from their certified values (each coefficient correctly rounded to f64)";

/// What is said of roots computed by [`constant_roots`].
///
/// # Examples
/// The root of `z - exp(-1)` is `e^{-1} = 0.367879441171442321…`
/// (mpmath), printed with the note as the command prints it.
/// ```
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::{CONSTANT_ROOTS_NOTE, constant_roots};
/// let r = constant_roots(&parse_poly_sym("z - exp(-1)", &[])?).unwrap();
/// assert!((r[0].value.re - 0.367_879_441_171_442_32).abs() < 1e-16);
/// let line = format!("{} ({CONSTANT_ROOTS_NOTE})", zplane_poly::roots::display_roots(&r));
/// assert!(line.ends_with("(numeric, from the certified values of the constants)"));
/// # Ok::<(), zplane_sym::SymError>(())
/// ```
pub const CONSTANT_ROOTS_NOTE: &str = "numeric, from the certified values of the constants";

/// The roots of a polynomial whose coefficients are known constants
/// (`exp(-1)`, `sqrt(2)`, no parameter), computed numerically from their
/// certified, correctly rounded `f64` values ([`Poly::roots`] on the
/// [`RatFn`] coefficients, each read by [`zplane_sym::real::to_f64`]); their
/// accuracy is the numeric root finder's on those values, which is what
/// [`CONSTANT_ROOTS_NOTE`] says. `None` where a coefficient depends on a
/// parameter or the numeric solver fails; no roots for a constant.
///
/// # Examples
/// `z^2 - exp(-1)`: `±exp(-1/2) = ±0.6065306597…` (by hand).
/// ```
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::constant_roots;
/// let p = parse_poly_sym("z^2 - exp(-1)", &[])?;
/// let r = constant_roots(&p).unwrap();
/// assert_eq!(r.len(), 2);
/// assert!(r.iter().all(|r| (r.value.re.abs() - (-0.5f64).exp()).abs() < 1e-15));
/// let k = parse_poly_sym("z^2 - K", &["K"])?;
/// assert!(constant_roots(&k).is_none());
/// # Ok::<(), zplane_sym::SymError>(())
/// ```
#[must_use]
pub fn constant_roots(p: &Poly<RatFn>) -> Option<Vec<zplane_poly::Root>> {
    if !p.coeffs().iter().all(zplane_sym::real::is_constant) {
        return None;
    }
    if p.degree().unwrap_or(0) == 0 {
        return Some(Vec::new());
    }
    p.roots().ok()
}

/// The zeros or the poles of a value as far as they are known
/// ([`AnyTf::zeros`], [`AnyTf::poles`]): each list sorted by decreasing real
/// part, then imaginary part, a repeated root once with its multiplicity.
///
/// # Examples
/// ```
/// use zplane_tf::any::{AnyTf, KnownRoots, Parse};
/// let spec = Parse { params: &["K"], ..Parse::default() };
/// // K(z - 0.5)/(z - K): the zero is exact, the pole depends on K.
/// let g = AnyTf::parse("K(z - 0.5)/(z - K)", &spec)?;
/// assert!(matches!(&g.zeros()?, KnownRoots::Exact(r) if r[0].exact().as_deref() == Some("0.5")));
/// assert_eq!(g.poles()?, KnownRoots::Symbolic);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum KnownRoots {
    /// From exact rational coefficients (the value's, or a symbolic
    /// polynomial's once made monic): rational roots exactly, the roots of
    /// quadratic factors in closed form, the others numeric from the exact
    /// factors ([`Poly::root_forms`]).
    Exact(Vec<RootForm>),
    /// The numeric roots of `f64` coefficients (or the known poles, see
    /// [`AnyTf::numeric_poles`]).
    Numeric(Vec<zplane_poly::Root>),
    /// The numeric roots of the certified values of known constants
    /// ([`constant_roots`]); [`CONSTANT_ROOTS_NOTE`] says so.
    Certified(Vec<zplane_poly::Root>),
    /// The roots depend on the declared parameters.
    Symbolic,
}

/// A log grid of `n` points from a hundredth of the smallest to a hundred
/// times the largest nonzero pole or zero modulus (1 when there is none).
fn corner_grid<D: Domain, C: zplane_poly::FieldCoeff + zplane_poly::ToComplex>(
    g: &Tf<D, C>,
    n: usize,
) -> Result<Vec<f64>, TfError> {
    let mut mods: Vec<f64> = g
        .poles()?
        .iter()
        .chain(g.zeros()?.iter())
        .map(|r| r.value.norm())
        .filter(|m| *m > 0.0)
        .collect();
    if mods.is_empty() {
        mods.push(1.0);
    }
    let lo = mods.iter().copied().fold(f64::INFINITY, f64::min) / 100.0;
    let hi = mods.iter().copied().fold(0.0, f64::max) * 100.0;
    Ok(crate::analysis::log_grid(lo, hi, n))
}

impl AnyTf {
    /// The typed value for the frequency analyses: a function of `z` needs
    /// its sample period (frequencies are in rad/s).
    fn typed_freq(&self) -> Result<Typed2, TfError> {
        if self.plane == Plane::Z && self.period.is_none() {
            return Err(TfError::NoSamplePeriod);
        }
        self.typed2()
    }

    fn typed2(&self) -> Result<Typed2, TfError> {
        Ok(match (&self.repr, self.plane) {
            (Repr::Exact { num, den }, Plane::S) => {
                Typed2::SQ(Tf::try_new(num.clone(), den.clone(), S)?)
            }
            (Repr::Exact { num, den }, Plane::Z) => Typed2::ZQ(Tf::try_new(
                num.clone(),
                den.clone(),
                Z::with_period(self.typed_period()?),
            )?),
            (Repr::Exact { num, den }, Plane::W) => {
                Typed2::WQ(Tf::try_new(num.clone(), den.clone(), self.w_domain()?)?)
            }
            (Repr::Numeric(Numeric { num, den, .. }), plane) => {
                let (n, d) = (num.clone(), den.clone());
                match plane {
                    Plane::S => Typed2::SF(Tf::new_unreduced(n, d, S)?),
                    Plane::Z => {
                        Typed2::ZF(Tf::new_unreduced(n, d, Z::with_period(self.typed_period()?))?)
                    }
                    Plane::W => Typed2::WF(Tf::new_unreduced(n, d, self.w_domain()?)?),
                }
            }
            (Repr::Symbolic { num, den }, plane) if self.has_known_constants() => {
                let (n, d) = (num.clone(), den.clone());
                match plane {
                    Plane::S => Typed2::SK(Tf::try_new(n, d, S)?),
                    Plane::Z => {
                        Typed2::ZK(Tf::try_new(n, d, Z::with_period(self.typed_period()?))?)
                    }
                    Plane::W => Typed2::WK(Tf::try_new(n, d, self.w_domain()?)?),
                }
            }
            (Repr::Symbolic { .. }, _) => return Err(self.needs_values("numeric analyses")),
        })
    }

    /// Whether the coefficients are known constants without parameters
    /// (`exp(-1)`, `sqrt(2)`): symbolic, but every atom has a certified
    /// value, so the numeric analyses run on them.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("exp(-1)/(z - exp(-1))", &Parse::default())?;
    /// assert!(g.has_known_constants());
    /// assert!(!AnyTf::parse("0.5/(z - 0.5)", &Parse::default())?.has_known_constants());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn has_known_constants(&self) -> bool {
        match &self.repr {
            Repr::Symbolic { num, den } => {
                num.coeffs().iter().chain(den.coeffs()).all(zplane_sym::real::is_constant)
            }
            _ => false,
        }
    }

    /// The zeros (the roots of the numerator) as far as they are known: exact
    /// for exact coefficients, and for symbolic ones whose monic numerator
    /// has rational coefficients (`K(z - 0.5)`); numeric for `f64` ones and
    /// known constants; [`KnownRoots::Symbolic`] where they depend on the
    /// parameters.
    ///
    /// # Errors
    /// [`TfError::Poly`] when the numeric root finder fails.
    ///
    /// # Examples
    /// Example 4.3.11: the zeros `0.5 ± sqrt(23)/10` (golden `002.4.3.11.zeros`).
    /// ```
    /// use zplane_tf::any::{AnyTf, KnownRoots, Parse};
    /// let g = AnyTf::parse("(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)", &Parse::default())?;
    /// let KnownRoots::Exact(z) = g.zeros()? else { panic!("exact") };
    /// assert_eq!(z[0].exact().as_deref(), Some("0.5 + sqrt(23)/10"));
    /// assert!((z[0].value.re - 0.9795831523).abs() < 1e-9);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn zeros(&self) -> Result<KnownRoots, TfError> {
        self.known_roots(true)
    }

    /// The poles (the roots of the denominator) as far as they are known,
    /// as [`AnyTf::zeros`]; for `f64` coefficients the known poles where
    /// there are some ([`AnyTf::numeric_poles`]).
    ///
    /// # Errors
    /// As [`AnyTf::zeros`].
    ///
    /// # Examples
    /// `z^2 - exp(-1)`: `±exp(-1/2) = ±0.6065306597…` (by hand), numeric.
    /// ```
    /// use zplane_tf::any::{AnyTf, KnownRoots, Parse};
    /// let g = AnyTf::parse("1/(z^2 - exp(-1))", &Parse::default())?;
    /// let KnownRoots::Certified(p) = g.poles()? else { panic!("certified") };
    /// assert!((p[0].value.re - 0.6065306597126334).abs() < 1e-15);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn poles(&self) -> Result<KnownRoots, TfError> {
        self.known_roots(false)
    }

    fn known_roots(&self, zeros: bool) -> Result<KnownRoots, TfError> {
        match &self.repr {
            Repr::Exact { num, den } => {
                Ok(KnownRoots::Exact(if zeros { num } else { den }.root_forms()))
            }
            Repr::Symbolic { num, den } => {
                let p = if zeros { num } else { den };
                let lc = p.leading_coeff();
                let zero = zplane_poly::Coeff::is_zero(&lc);
                let monic = if zero { Poly::one() } else { p.scale(&lc.inv()) };
                if let Some(q) = super::render::constant_poly(&monic) {
                    return Ok(KnownRoots::Exact(q.root_forms()));
                }
                Ok(constant_roots(p).map_or(KnownRoots::Symbolic, KnownRoots::Certified))
            }
            Repr::Numeric(_) => Ok(KnownRoots::Numeric(if zeros {
                self.numeric_zeros()?
            } else {
                self.numeric_poles()?
            })),
        }
    }

    /// The note the numeric analyses of this value carry:
    /// [`KNOWN_CONSTANTS_NOTE`] when its coefficients are known constants
    /// (the analyses read their certified values), `None` otherwise.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, KNOWN_CONSTANTS_NOTE};
    /// let g = AnyTf::parse("sqrt(2)/(z - 0.5)", &Parse::default())?;
    /// assert_eq!(g.numeric_note(), Some(KNOWN_CONSTANTS_NOTE));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn numeric_note(&self) -> Option<&'static str> {
        self.has_known_constants().then_some(KNOWN_CONSTANTS_NOTE)
    }

    /// The typed function of `z` (any of the three kinds).
    fn typed_z(&self) -> Result<Typed2, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        self.typed2()
    }

    /// The typed function of `z` with exact coefficients.
    fn typed_z_exact(&self, what: &str) -> Result<Tf<Z, Q>, TfError> {
        match self.typed_z()? {
            Typed2::ZQ(g) => Ok(g),
            Typed2::ZK(_) => Err(TfError::Invalid {
                message: format!(
                    "{what} needs exact rational coefficients, and these contain known constants \
                     (such as exp(-1)); the analysis of their certified values is the one for \
                     known constants"
                ),
            }),
            _ => Err(TfError::Invalid {
                message: format!("{what} needs exact rational coefficients"),
            }),
        }
    }

    /// The frequency response at the frequencies `omega` (rad/s): `G(jω)`
    /// for `s`, `G(e^{jωT})` for `z`, `G(jv)` for `w` ([`crate::analysis::bode`]).
    ///
    /// # Errors
    /// [`TfError::NoSamplePeriod`] for a function of `z` without a period;
    /// [`TfError::Invalid`] for symbolic coefficients.
    ///
    /// # Examples
    /// `2/(s + 1)` at `ω = 0`: `20 log10 2` dB (by hand).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("2/(s + 1)", &Parse::default())?;
    /// let b = g.bode(&[0.0])?;
    /// assert!((b.mag_db[0] - 20.0 * 2f64.log10()).abs() < 1e-12);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn bode(&self, omega: &[f64]) -> Result<Bode, TfError> {
        each!(self.typed_freq()?, g => crate::analysis::bode(&g, omega))
    }

    /// The frequencies a Bode diagram of `n` points is drawn on: for `z`, a
    /// log grid from `10^-3 π/T` to the Nyquist frequency `π/T`; for `s` and
    /// `w`, a log grid from a hundredth of the smallest to a hundred times
    /// the largest nonzero pole or zero modulus (`[0.01, 100]` without one).
    ///
    /// # Errors
    /// As [`AnyTf::bode`]; root-finding errors.
    ///
    /// # Examples
    /// `1/(s + 10)`: from 0.1 to 1000 rad/s.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("1/(s + 10)", &Parse::default())?;
    /// let w = g.bode_grid(3)?;
    /// assert!((w[0] - 0.1).abs() < 1e-15 && (w[2] - 1000.0).abs() < 1e-9);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn bode_grid(&self, n: usize) -> Result<Vec<f64>, TfError> {
        if self.plane == Plane::Z {
            let ny = self.nyquist()?.ok_or(TfError::NoSamplePeriod)?;
            return Ok(crate::analysis::log_grid(ny * 1e-3, ny, n));
        }
        each!(self.typed_freq()?, g => corner_grid(&g, n))
    }

    /// The Nyquist frequency `π/T` of a function of `z` with a sample
    /// period; `None` for the other planes.
    ///
    /// # Errors
    /// [`TfError::NoSamplePeriod`] for a function of `z` without one or
    /// with a symbolic one.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// let g = AnyTf::parse("1/(z - 0.5)", &Parse::default())?.with_period(Period::parse("0.1", &[])?)?;
    /// assert!((g.nyquist()?.unwrap() - 10.0 * std::f64::consts::PI).abs() < 1e-12);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn nyquist(&self) -> Result<Option<f64>, TfError> {
        if self.plane != Plane::Z {
            return Ok(None);
        }
        let t = self.period.as_ref().and_then(|t| t.to_f64()).ok_or(TfError::NoSamplePeriod)?;
        Ok(Some(std::f64::consts::PI / t))
    }

    /// The highest order (the larger of the numerator's and the
    /// denominator's degree) whose margins and bandwidths
    /// [`AnyTf::margins`], [`AnyTf::bandwidth`] and
    /// [`AnyTf::bandwidth_half_power`] compute: their crossings are the real
    /// roots of exact equations of degree `2n` on the frequency axis,
    /// isolated exactly, whose cost grows steeply with `n`. Above it they
    /// return [`TfError::DegreeLimit`] with `part` `"order"`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::MarginOptions;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// use zplane_tf::TfError;
    /// assert_eq!(AnyTf::MARGINS_MAX_ORDER, 64);
    /// let g = AnyTf::parse("1/(s + 1)^65", &Parse::default())?;
    /// assert!(matches!(g.margins(MarginOptions::default()),
    ///     Err(TfError::DegreeLimit { part: "order", degree: 65, limit: 64 })));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub const MARGINS_MAX_ORDER: usize = 64;

    /// [`TfError::DegreeLimit`] above [`AnyTf::MARGINS_MAX_ORDER`].
    fn check_margin_order(&self) -> Result<(), TfError> {
        let (n, d) = self.degrees();
        let order = n.max(d);
        if order > Self::MARGINS_MAX_ORDER {
            return Err(TfError::DegreeLimit {
                part: "order",
                degree: order,
                limit: Self::MARGINS_MAX_ORDER,
            });
        }
        Ok(())
    }

    /// Gain and phase margins with their crossover frequencies
    /// ([`crate::analysis::margins`]: exact crossings on the frequency axis).
    ///
    /// # Errors
    /// As [`AnyTf::bode`]; the typed analysis' errors;
    /// [`TfError::DegreeLimit`] above [`AnyTf::MARGINS_MAX_ORDER`].
    ///
    /// # Examples
    /// `2/(s - 1)`: gain crossover at `√3`, phase margin 60° (by hand:
    /// `|G(jω)| = 2/√(ω² + 1) = 1`).
    /// ```
    /// use zplane_tf::analysis::MarginOptions;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let m = AnyTf::parse("2/(s - 1)", &Parse::default())?.margins(MarginOptions::default())?;
    /// assert!((m.gain_crossover.unwrap() - 3f64.sqrt()).abs() < 1e-14);
    /// assert!((m.phase_margin_deg.unwrap() - 60.0).abs() < 1e-12);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn margins(&self, opts: MarginOptions) -> Result<Margins, TfError> {
        self.check_margin_order()?;
        each!(self.typed_freq()?, g => crate::analysis::margins(&g, opts))
    }

    /// The -3 dB bandwidth ([`crate::analysis::bandwidth`]); `None` when the
    /// gain does not fall 3 dB below its low-frequency value.
    ///
    /// # Errors
    /// As [`AnyTf::margins`].
    ///
    /// # Examples
    /// `0.1/(s + 0.1)`: `ω = 0.1 √(10^0.3 - 1)` (by hand).
    /// ```
    /// use zplane_tf::analysis::MarginOptions;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.1/(s + 0.1)", &Parse::default())?;
    /// let bw = g.bandwidth(MarginOptions::default())?.unwrap();
    /// assert!((bw - 0.1 * (10f64.powf(0.3) - 1.0).sqrt()).abs() < 1e-15);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn bandwidth(&self, opts: MarginOptions) -> Result<Option<f64>, TfError> {
        self.check_margin_order()?;
        each!(self.typed_freq()?, g => crate::analysis::bandwidth(&g, opts))
    }

    /// The half-power (`1/√2`) bandwidth ([`crate::analysis::bandwidth_half_power`]).
    ///
    /// # Errors
    /// As [`AnyTf::margins`].
    ///
    /// # Examples
    /// `0.1/(s + 0.1)`: `ω = 0.1` exactly (by hand: `|G| = 1/√2` there).
    /// ```
    /// use zplane_tf::analysis::MarginOptions;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.1/(s + 0.1)", &Parse::default())?;
    /// let bw = g.bandwidth_half_power(MarginOptions::default())?.unwrap();
    /// assert!((bw - 0.1).abs() < 1e-15);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn bandwidth_half_power(&self, opts: MarginOptions) -> Result<Option<f64>, TfError> {
        self.check_margin_order()?;
        each!(self.typed_freq()?, g => crate::analysis::bandwidth_half_power(&g, opts))
    }

    /// The root locus of `1 + K L(z) = 0` for this open loop `L(z)`
    /// ([`crate::analysis::root_locus`]: exact break points, crossings and
    /// stable gain ranges); the sample period does not matter.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`]
    /// for coefficients that are not exact rationals; the analysis' errors.
    ///
    /// # Examples
    /// `L = 1/((z - 1)(z + 3))`: break point `z = -1` at `K = 4` (by hand:
    /// `dK/dz = -(2z + 2) = 0`, `K = -(z - 1)(z + 3) = 4`).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let rl = AnyTf::parse("1/((z - 1)(z + 3))", &Parse::default())?.root_locus()?;
    /// let b = &rl.breakpoints[0];
    /// assert_eq!((b.at.exact.as_ref().unwrap().to_string(), b.at.gain.to_string()),
    ///     ("-1".to_string(), "4".to_string()));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn root_locus(&self) -> Result<RootLocus<Q>, TfError> {
        crate::analysis::root_locus(&self.typed_z_exact("the root locus")?)
    }

    /// The root locus of `1 + K L(z) = 0` for an open loop whose
    /// coefficients are known constants ([`AnyTf::has_known_constants`]):
    /// the polynomial of the break points `N' D - N D'` stays exact over the
    /// constants, and the points, gains and stable ranges are computed
    /// numerically from the coefficients' certified, correctly rounded
    /// values ([`KNOWN_CONSTANTS_NOTE`]); exact rational input is taken too.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`]
    /// for coefficients that depend on parameters or are numeric; the
    /// analysis' errors.
    ///
    /// # Examples
    /// `L = 1/((z - e^{-1})(z - 1))`: the break point `(1 + e^{-1})/2` at
    /// `K = ((1 - e^{-1})/2)^2`, and the crossing of the unit circle at
    /// `K = 1 - e^{-1}` (by hand: `z^2 - (1 + e^{-1}) z + e^{-1} + K` has
    /// complex roots of modulus `sqrt(e^{-1} + K)`).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let l = AnyTf::parse("1/((z - exp(-1))(z - 1))", &Parse::default())?;
    /// let rl = l.root_locus_constants()?;
    /// let e = (-1f64).exp();
    /// let b = &rl.breakpoints[0].at;
    /// assert!((b.point.re - (1.0 + e) / 2.0).abs() < 1e-15);
    /// assert!((b.gain.to_f64() - ((1.0 - e) / 2.0).powi(2)).abs() < 1e-15);
    /// assert!((rl.crossings[0].gain.to_f64() - (1.0 - e)).abs() < 1e-14);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn root_locus_constants(&self) -> Result<RootLocus<RatFn>, TfError> {
        crate::analysis::root_locus(&self.typed_z_constants("the root locus")?)
    }

    /// The open loop `L(z) = P1(z)/P0(z)` of a characteristic polynomial
    /// written with the gain inside, `P(z, K) = P0(z) + K P1(z)` (the
    /// textbook's `z^2 + (K - 1.6)z + 0.6`), so that `P = 0` is
    /// `1 + K L(z) = 0` and [`AnyTf::root_locus`] (or
    /// [`AnyTf::root_locus_constants`] when `P` has known constants) gives
    /// its locus with exact break points, crossings and gains. The split is
    /// exact: each coefficient of `P` must be `c0 + K c1` with `c0`, `c1`
    /// free of `K`.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`]
    /// when `P` is not a polynomial in `z`, is not affine in `param` (a
    /// power `K^2`, `K` in a denominator), does not depend on it, has no
    /// part free of it (`P = K P1`), or depends on another parameter that
    /// has no value.
    ///
    /// # Examples
    /// `z^2 + (K - 1.6)z + 0.6`: `L = z/(z^2 - 1.6z + 0.6)`, the crossing of
    /// `z = -1` at `K = 16/5` (by hand: `P(-1) = 3.2 - K`).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let p = AnyTf::parse("z^2 + (K - 1.6)z + 0.6", &Parse { params: &["K"], ..Parse::default() })?;
    /// let l = p.locus_open_loop("K")?;
    /// assert_eq!(l.to_string(), "z/(z^2 - 1.6z + 0.6)");
    /// let rl = l.root_locus()?;
    /// assert_eq!(rl.crossings[0].gain.as_exact().unwrap().to_string(), "16/5");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn locus_open_loop(&self, param: &str) -> Result<AnyTf, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let bad = |why: String| TfError::Invalid { message: why };
        let Repr::Symbolic { num, den } = &self.repr else {
            return Err(bad(format!("the characteristic polynomial does not depend on {param}")));
        };
        if den.degree().unwrap_or(0) > 0 {
            return Err(bad(format!(
                "expected a characteristic polynomial in z (affine in {param}), found a ratio with \
                 denominator {den}"
            )));
        }
        let k = zplane_sym::Symbol::new(param);
        let scale = den.coeff(0);
        let (mut p0, mut p1) = (Vec::new(), Vec::new());
        for c in num.coeffs() {
            let c = c.checked_div(&scale).map_err(|e| bad(e.to_string()))?;
            let affine = !c.den().symbols().contains(&k) && c.num().degree_in(k).unwrap_or(0) <= 1;
            if !affine {
                return Err(bad(format!(
                    "the characteristic polynomial is not affine in {param}: its coefficient {c} \
                     is not of the form a + {param} b; expected P0(z) + {param} P1(z)"
                )));
            }
            let mut parts = c.num().coeffs_in(k).into_iter();
            let d = RatFn::from_poly(c.den().clone());
            let part = |m: Option<zplane_sym::MPoly>| -> Result<RatFn, TfError> {
                RatFn::from_poly(m.unwrap_or_else(zplane_sym::MPoly::zero))
                    .checked_div(&d)
                    .map_err(|e| bad(e.to_string()))
            };
            p0.push(part(parts.next())?);
            p1.push(part(parts.next())?);
        }
        let v = zplane_poly::Var::Z;
        let (p0, p1) = (Poly::from_ascending(p0).with_var(v), Poly::from_ascending(p1).with_var(v));
        if p1.is_zero() {
            return Err(bad(format!("the characteristic polynomial does not depend on {param}")));
        }
        if p0.is_zero() {
            return Err(bad(format!(
                "the characteristic polynomial {param} P1(z) has no part free of {param}: its \
                 roots do not move with {param}; expected P0(z) + {param} P1(z) with P0 non-zero"
            )));
        }
        let others: Vec<String> = p0
            .coeffs()
            .iter()
            .chain(p1.coeffs())
            .flat_map(RatFn::symbols)
            .filter(|s| !zplane_sym::real::is_constant(&RatFn::var(*s)))
            .map(|s| s.to_string())
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect();
        if !others.is_empty() {
            return Err(bad(format!(
                "the characteristic polynomial depends on {} besides {param}, which has no value; \
                 expected numbers for every parameter but {param}",
                others.join(", ")
            )));
        }
        AnyTf::from_symbolic(Plane::Z, self.period.clone(), &[], p1, p0)
    }

    /// The typed function of `z` over the known constants (exact rationals
    /// lifted).
    fn typed_z_constants(&self, what: &str) -> Result<Tf<Z, RatFn>, TfError> {
        match self.typed_z()? {
            Typed2::ZK(g) => Ok(g),
            Typed2::ZQ(g) => Tf::try_new(
                super::ops::lift(g.num()),
                super::ops::lift(g.den()),
                g.domain().clone(),
            ),
            _ => Err(TfError::Invalid {
                message: format!(
                    "{what} of known constants needs coefficients that are rationals or known \
                     constants"
                ),
            }),
        }
    }

    /// The traced branches of the root locus ([`crate::analysis::trace`]),
    /// of exact rationals or of known constants (their certified values).
    ///
    /// # Errors
    /// As [`AnyTf::root_locus`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::TraceOptions;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let t = AnyTf::parse("1/((z - 1)(z + 3))", &Parse::default())?
    ///     .locus_trace(TraceOptions::default())?;
    /// assert_eq!(t.branches.len(), 2);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn locus_trace(&self, opts: TraceOptions) -> Result<Trace, TfError> {
        match self.typed_z()? {
            Typed2::ZK(g) => crate::analysis::trace(&g, opts),
            _ => crate::analysis::trace(&self.typed_z_exact("the root locus")?, opts),
        }
    }

    /// `Y(z) = G(z) z/(z - 1)`, the transform of the step response
    /// ([`crate::analysis::invz::step_transform`]), in the coefficients'
    /// own kind: exact for exact rationals, symbolic (exact) for parameters
    /// and known constants, `f64` for numeric ones.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.1/(z - 0.9)", &Parse::default())?;
    /// assert_eq!(g.step_transform()?.to_string(), "0.1z/(z^2 - 1.9z + 0.9)");
    /// let g = AnyTf::parse("exp(-1)/(z - exp(-1))", &Parse::default())?;
    /// assert_eq!(g.step_transform()?.to_string(), "exp(-1) z/(z^2 - (exp(-1) + 1)z + exp(-1))");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn step_transform(&self) -> Result<AnyTf, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let t = self.period.clone();
        let v = zplane_poly::Var::Z;
        let g = match &self.repr {
            Repr::Exact { num, den } => {
                let r = (Poly::<Q>::x(), Poly::from_ascending(vec![-Q::one(), Q::one()]));
                AnyTf::from_exact(Plane::Z, t, num * &r.0.with_var(v), den * &r.1.with_var(v))?
            }
            Repr::Symbolic { num, den } => {
                let (one, x) = (RatFn::one_value(), Poly::<RatFn>::x().with_var(v));
                let zm1 = Poly::from_ascending(vec![-one.clone(), one]).with_var(v);
                AnyTf::from_symbolic(Plane::Z, t, &self.params, num * &x, den * &zm1)?
            }
            Repr::Numeric(n) => {
                let (x, zm1) =
                    (Poly::from_descending([1.0, 0.0]), Poly::from_descending([1.0, -1.0]));
                AnyTf::from_f64(Plane::Z, t, &n.num * &x.with_var(v), &n.den * &zm1.with_var(v))?
            }
        };
        Ok(AnyTf { params: self.params.clone(), ..g })
    }

    /// The inverse Z-transform in closed form ([`crate::analysis::inverse_z`]):
    /// exact terms for exact coefficients, `f64` ones for numeric.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`]
    /// for symbolic coefficients (see [`AnyTf::inverse_z_sym`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let y = AnyTf::parse("0.1/(z - 0.9)", &Parse::default())?.step_transform()?;
    /// assert_eq!(y.inverse_z()?.to_string(), "y(k) = 1 - 0.9^k");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn inverse_z(&self) -> Result<InverseZ, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        match self.typed2()? {
            Typed2::ZQ(g) => crate::analysis::inverse_z(&g),
            Typed2::ZF(g) => crate::analysis::inverse_z(&g),
            Typed2::ZK(g) => crate::analysis::inverse_z(&g),
            _ => Err(TfError::WrongDomain { expected: "z", found: self.plane.name() }),
        }
    }

    /// The closed form in floats to print beside the exact one, `exact`
    /// (this value's [`AnyTf::inverse_z`]), where that one has long
    /// fractions: a rational pole or coefficient that is not a decimal and
    /// has more than 8 digits in its numerator and denominator together
    /// (`1903/19048`; `171/395` reads as it is). `None` where every exact
    /// number reads as it is, and for a numeric closed form, which is
    /// already in floats.
    ///
    /// The floats are the closed form of the coefficients correctly rounded
    /// ([`AnyTf::to_f64`]), so their accuracy is that of the numeric
    /// [`crate::analysis::inverse_z`]; they print with six significant
    /// digits.
    ///
    /// # Errors
    /// As [`AnyTf::inverse_z`] of the rounded value.
    ///
    /// # Examples
    /// `z/(z - p) ↔ p^k` (table pair): with `p = 1234/56789 = 0.021729560…`
    /// the exact form has a long fraction, with `p = 1/3` it does not.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let y = AnyTf::parse("z/(z - 1234/56789)", &Parse::default())?;
    /// let exact = y.inverse_z()?;
    /// assert_eq!(exact.eval_exact(1).unwrap().to_string(), "1234/56789");
    /// assert_eq!(y.inverse_z_rounded(&exact)?.unwrap().to_string(), "y(k) = 0.0217296^k");
    /// let y = AnyTf::parse("z/(z - 1/3)", &Parse::default())?;
    /// assert!(y.inverse_z_rounded(&y.inverse_z()?)?.is_none());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn inverse_z_rounded(&self, exact: &InverseZ) -> Result<Option<InverseZ>, TfError> {
        if !exact.terms().iter().any(has_long_fraction) {
            return Ok(None);
        }
        self.to_f64()?.inverse_z().map(Some)
    }

    /// The inverse Z-transform of symbolic (or exact) coefficients in closed
    /// form, from the symbolic poles ([`crate::analysis::inverse_z_sym`]).
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`]
    /// for numeric coefficients; the analysis' errors.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let y = AnyTf::parse("z/(z - a)", &Parse { params: &["a"], ..Parse::default() })?;
    /// assert_eq!(y.inverse_z_sym()?.expr().to_string(), "a^k");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn inverse_z_sym(&self) -> Result<SymInverseZ, TfError> {
        let y = self.typed_z_sym("the symbolic inverse Z-transform")?;
        crate::analysis::inverse_z_sym(&y)
    }

    /// The first `n` coefficients `y(0), …, y(n-1)` of the power series in
    /// `z^-1` (long division) over exact or symbolic coefficients, each
    /// exact: a rational function of the parameters, or of known constants
    /// such as `exp(-1)`.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`]
    /// for numeric coefficients; [`TfError::NonCausal`].
    ///
    /// # Examples
    /// `z/(z - a) = 1 + a z^-1 + a^2 z^-2 + …` (geometric series).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let y = AnyTf::parse("z/(z - a)", &Parse { params: &["a"], ..Parse::default() })?;
    /// let s: Vec<String> = y.power_series_sym(3)?.iter().map(ToString::to_string).collect();
    /// assert_eq!(s, ["1", "a", "a^2"]);
    /// // Known constants: exp(-1) z/(z - exp(-1)) = exp(-1) + exp(-1)^2 z^-1 + …
    /// let y = AnyTf::parse("exp(-1) z/(z - exp(-1))", &Parse::default())?;
    /// let s: Vec<String> = y.power_series_sym(2)?.iter().map(ToString::to_string).collect();
    /// assert_eq!(s, ["exp(-1)", "exp(-1)^2"]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn power_series_sym(&self, n: usize) -> Result<Vec<RatFn>, TfError> {
        crate::analysis::invz::power_series(&self.typed_z_sym("the power series")?, n)
    }

    /// The value as a typed z-domain function over [`RatFn`] (exact
    /// coefficients lifted), for `what`.
    fn typed_z_sym(&self, what: &str) -> Result<Tf<Z, RatFn>, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let (num, den) = match &self.repr {
            Repr::Exact { num, den } => (super::ops::lift(num), super::ops::lift(den)),
            Repr::Symbolic { num, den } => (num.clone(), den.clone()),
            Repr::Numeric(_) => {
                return Err(TfError::Invalid {
                    message: format!("{what} needs exact or symbolic coefficients"),
                });
            }
        };
        Tf::try_new(num, den, Z::with_period(self.typed_period()?))
    }

    /// A sampling period for this `G(s)` by the time-constant and the
    /// bandwidth rules ([`crate::period::choose_period`]), with the exact
    /// dominant time constant and `T = τ/10` where the dominant pole is
    /// rational ([`crate::period::choose_period_exact`]; `None` otherwise,
    /// and for numeric coefficients).
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the s-plane; [`TfError::Invalid`]
    /// for symbolic coefficients (the rules read the poles, which depend on
    /// the parameters); the rules' errors.
    ///
    /// # Examples
    /// `1/(s + 2)`: the pole -2 gives `τ = 1/2` s and `T = τ/10 = 1/20` s.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Plane};
    /// use zplane_tf::period::{PeriodOptions, PeriodRule};
    /// let g = AnyTf::parse("1/(s + 2)", &Parse { domain: Some(Plane::S), ..Parse::default() })?;
    /// let (c, exact) = g.choose_period(&PeriodOptions::default())?;
    /// assert!((c.period(PeriodRule::TimeConstant).unwrap() - 0.05).abs() < 1e-15);
    /// let (tau, t) = exact.unwrap();
    /// assert_eq!((tau.to_string(), t.to_string()), ("1/2".into(), "1/20".into()));
    /// let k = AnyTf::parse("1/(s + K)", &Parse { params: &["K"], ..Parse::default() })?;
    /// assert!(k.choose_period(&PeriodOptions::default()).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn choose_period(
        &self,
        opts: &crate::period::PeriodOptions,
    ) -> Result<(crate::period::PeriodChoice, Option<(Q, Q)>), TfError> {
        use crate::period::{choose_period, choose_period_exact};
        if self.plane != Plane::S {
            return Err(TfError::WrongDomain { expected: "s", found: self.plane.name() });
        }
        if let Repr::Symbolic { .. } = self.repr {
            return Err(self.needs_values("the sampling-period rules"));
        }
        match self.typed2()? {
            Typed2::SQ(g) => Ok((choose_period(&g, opts)?, choose_period_exact(&g, opts)?)),
            Typed2::SF(g) => Ok((choose_period(&g, opts)?, None)),
            _ => Err(TfError::WrongDomain { expected: "s", found: self.plane.name() }),
        }
    }

    /// The final value `lim y(k)` of the sequence whose transform this is
    /// ([`crate::analysis::final_value`]), exact for exact coefficients.
    ///
    /// # Errors
    /// As [`AnyTf::inverse_z`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let y = AnyTf::parse("0.2/(z - 0.9)", &Parse::default())?.step_transform()?;
    /// assert_eq!(y.final_value()?.to_string(), "2");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn final_value(&self) -> Result<FinalValue, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        match self.typed2()? {
            Typed2::ZQ(g) => crate::analysis::final_value(&g),
            Typed2::ZF(g) => crate::analysis::final_value(&g),
            Typed2::ZK(g) => crate::analysis::final_value(&g),
            _ => Err(TfError::WrongDomain { expected: "z", found: self.plane.name() }),
        }
    }

    /// The step response's figures of merit (overshoot, rise and settling
    /// samples; [`crate::analysis::step_info`]). Times are in units of the
    /// sample period (1 s when the value has none).
    ///
    /// # Errors
    /// As [`AnyTf::inverse_z`]; [`TfError::Invalid`] when the response has
    /// no steady state or settles at zero.
    ///
    /// # Examples
    /// `0.1/(z - 0.9)`: `y(k) = 1 - 0.9^k` passes 0.9 at `k = 22`
    /// (`0.9^22 = 0.098 < 0.1 < 0.9^21`) and 0.1 at `k = 1`, so the rise
    /// takes 21 samples; it stays within 2 % from `k = 38`
    /// (`0.9^38 = 0.018 < 0.02 < 0.9^37`).
    /// ```
    /// use zplane_tf::analysis::StepInfoOptions;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let s = AnyTf::parse("0.1/(z - 0.9)", &Parse::default())?.step_info(StepInfoOptions::default())?;
    /// assert_eq!((s.rise_samples, s.settling_sample), (Some(21), Some(38)));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn step_info(&self, opts: StepInfoOptions) -> Result<StepInfo, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        match self.typed2()? {
            Typed2::ZQ(g) => crate::analysis::step_info(&g, opts),
            Typed2::ZF(g) => crate::analysis::step_info(&g, opts),
            Typed2::ZK(g) => crate::analysis::step_info(&g, opts),
            _ => Err(TfError::WrongDomain { expected: "z", found: self.plane.name() }),
        }
    }
}

impl AnyTf {
    /// The first `n` coefficients `y(0), …, y(n-1)` of the power series in
    /// `z^-1` (long division), exact
    /// ([`crate::analysis::invz::power_series`]).
    ///
    /// # Errors
    /// As [`AnyTf::step_transform`]; [`TfError::NonCausal`].
    ///
    /// # Examples
    /// `z/(z - 0.5) = 1 + 0.5 z^-1 + 0.25 z^-2 + …` (geometric series).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let y = AnyTf::parse("z/(z - 0.5)", &Parse::default())?;
    /// let s: Vec<String> = y.power_series(3)?.iter().map(ToString::to_string).collect();
    /// assert_eq!(s, ["1", "1/2", "1/4"]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn power_series(&self, n: usize) -> Result<Vec<Q>, TfError> {
        crate::analysis::invz::power_series(&self.typed_z_exact("the power series")?, n)
    }

    /// `y(0), …, y(n-1)` of the power series in `z^-1` (long division),
    /// each exact, as text, with its value: exact rationals for exact
    /// coefficients ([`AnyTf::power_series`]; `0.5`, `1/3`), each value
    /// correctly rounded; exact expressions in the constants for known
    /// constants such as `exp(-1)` ([`AnyTf::power_series_sym`]), each value
    /// from their certified, correctly rounded values
    /// ([`zplane_sym::real::to_f64`]).
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`] for
    /// parameters or numeric coefficients; [`TfError::NonCausal`].
    ///
    /// # Examples
    /// `z/(z - 1/3) = 1 + (1/3) z^-1 + (1/9) z^-2 + …`; `exp(-1) z/(z - exp(-1))`
    /// starts `exp(-1) = 0.36787944117144233…` (geometric series).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let (text, values) = AnyTf::parse("z/(z - 1/3)", &Parse::default())?.exact_samples(3)?;
    /// assert_eq!((text, values), (vec!["1".to_string(), "1/3".into(), "1/9".into()], vec![1.0, 1.0 / 3.0, 1.0 / 9.0]));
    /// let (text, values) = AnyTf::parse("exp(-1) z/(z - exp(-1))", &Parse::default())?.exact_samples(1)?;
    /// assert_eq!((text[0].as_str(), values[0]), ("exp(-1)", 0.36787944117144233));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn exact_samples(&self, n: usize) -> Result<(Vec<String>, Vec<f64>), TfError> {
        if self.has_known_constants() {
            let s = self.power_series_sym(n)?;
            let values = s
                .iter()
                .map(|c| {
                    zplane_sym::real::to_f64(c)
                        .map_err(|e| TfError::Invalid { message: e.to_string() })
                })
                .collect::<Result<Vec<f64>, TfError>>()?;
            return Ok((s.iter().map(ToString::to_string).collect(), values));
        }
        let s = self.power_series(n)?;
        let text = s.iter().map(zplane_poly::coeff::q_to_string).collect();
        Ok((text, s.iter().map(zplane_poly::coeff::q_to_f64).collect()))
    }

    /// `y(0), …, y(n-1)` of the power series of `Y(z)` in `z^-1` in `f64`,
    /// with a bound on the error of every sample: for many samples, where
    /// [`AnyTf::power_series`] would grow exact fractions.
    ///
    /// The recurrence `d0 y(k) = a(k) - Σ d(i) y(k-i)` is run in `f64` on the
    /// coefficients rounded from the exact ones. By the standard running error
    /// analysis (Higham, *Accuracy and Stability of Numerical Algorithms*,
    /// 2nd ed., §3.1 and §8.1), each computed sample satisfies the recurrence up
    /// to a residual `|r(k)| ≤ γ (|a(k)| + Σ |d(i) y(k-i)| + |d0 y(k)|)`, with
    /// `γ = (deg + 3) u`, `u = 2^-53`, covering the rounding of the coefficients,
    /// the products and sums, and the division. The error is then the residuals
    /// filtered by `1/D`: `|e(k)| ≤ Σ_j |h(j)| max |r|`, `h` the impulse response
    /// of `1/D`, computed alongside. The bound returned holds for every sample
    /// to first order in `u` (its own rounding is of relative size `n u`).
    /// The coefficients are exact rationals or known constants, each correctly
    /// rounded ([`AnyTf::to_f64_parts`]).
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::NonCausal`];
    /// [`TfError::SeriesOverflow`] when a sample
    /// overflows `f64` (a response that grows without bound); the errors of
    /// [`AnyTf::to_f64_parts`].
    ///
    /// # Examples
    /// `z/(z - 0.5) = 1 + 0.5 z^-1 + 0.25 z^-2 + …` (geometric series: every
    /// sample is a power of two, computed exactly in `f64`).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let y = AnyTf::parse("z/(z - 0.5)", &Parse::default())?;
    /// let (s, bound) = y.power_series_f64(4)?;
    /// assert_eq!(s, [1.0, 0.5, 0.25, 0.125]);
    /// // γ = 4u, residuals ≤ 2.5γ, Σ|h| = Σ 0.5^k < 2: bound < 2.3e-15.
    /// assert!(bound > 0.0 && bound < 2.3e-15);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn power_series_f64(&self, n: usize) -> Result<(Vec<f64>, f64), TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let (num, den) = self.to_f64_parts()?;
        let dd = den.degree().unwrap_or(0);
        let nd = num.degree().unwrap_or(0);
        if !num.is_zero() && nd > dd {
            return Err(TfError::NonCausal { num_degree: nd, den_degree: dd });
        }
        let a: Vec<f64> = (0..=dd).map(|i| num.coeff(dd - i)).collect();
        let d: Vec<f64> = (0..=dd).map(|i| den.coeff(dd - i)).collect();
        let gamma = (dd as f64 + 3.0) * f64::EPSILON / 2.0;
        let (mut out, mut h): (Vec<f64>, Vec<f64>) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let (mut h_sum, mut r_max) = (0.0f64, 0.0f64);
        for k in 0..n {
            let (mut s, mut mag) =
                (a.get(k).copied().unwrap_or(0.0), a.get(k).map_or(0.0, |x| x.abs()));
            let mut hs = if k == 0 { 1.0 } else { 0.0 };
            for i in 1..=k.min(dd) {
                let t = d[i] * out[k - i];
                s -= t;
                mag += t.abs();
                hs -= d[i] * h[k - i];
            }
            let yk = s / d[0];
            if !yk.is_finite() {
                return Err(TfError::SeriesOverflow { index: k });
            }
            mag += (d[0] * yk).abs();
            r_max = r_max.max(gamma * mag);
            let hk = hs / d[0];
            h_sum += hk.abs();
            out.push(yk);
            h.push(hk);
        }
        Ok((out, h_sum * r_max))
    }
}

/// Whether an exact number of a closed-form term prints as a fraction too
/// long to read at a glance (see [`AnyTf::inverse_z_rounded`]).
fn has_long_fraction(t: &InvzTerm) -> bool {
    let long = |n: &Num| {
        n.as_exact().is_some_and(|q| {
            let digits = q.numer().magnitude().to_string().len() + q.denom().to_string().len();
            zplane_poly::coeff::q_to_decimal(q).is_none() && digits > 8
        })
    };
    match t {
        InvzTerm::Impulse { coeff, .. } => long(coeff),
        InvzTerm::Geometric { pole, coeffs } => long(pole) || coeffs.iter().any(long),
        InvzTerm::Oscillation { .. } => false,
    }
}
