//! The analyses of [`AnyTf`]: frequency response and margins, root locus,
//! step transform, inverse Z-transform, final value and step figures of
//! merit. Each picks the typed analysis of [`crate::analysis`] that fits the
//! value's plane and coefficients and returns that analysis' result value
//! unchanged, so its accuracy is the typed analysis' (documented there).

use zplane_poly::Q;
use zplane_sym::RatFn;

use super::{AnyTf, Numeric, Plane, Repr};
use crate::analysis::{
    Bode, FinalValue, InverseZ, MarginOptions, Margins, RootLocus, StepInfo, StepInfoOptions,
    SymInverseZ, Trace, TraceOptions,
};
use crate::{Domain, S, Tf, TfError, W, Z};

/// The typed value of every plane and of the two kinds the numeric analyses
/// take (exact rationals and `f64`).
enum Typed2 {
    SQ(Tf<S, Q>),
    ZQ(Tf<Z, Q>),
    WQ(Tf<W, Q>),
    SF(Tf<S, f64>),
    ZF(Tf<Z, f64>),
    WF(Tf<W, f64>),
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
        }
    };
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
            (Repr::Symbolic { .. }, _) => return Err(self.needs_values("numeric analyses")),
        })
    }

    /// The typed function of `z` with exact coefficients.
    fn typed_z_exact(&self, what: &str) -> Result<Tf<Z, Q>, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        match self.typed2()? {
            Typed2::ZQ(g) => Ok(g),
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

    /// Gain and phase margins with their crossover frequencies
    /// ([`crate::analysis::margins`]: exact crossings on the frequency axis).
    ///
    /// # Errors
    /// As [`AnyTf::bode`]; the typed analysis' errors.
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

    /// The traced branches of the root locus ([`crate::analysis::trace`]).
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
        crate::analysis::trace(&self.typed_z_exact("the root locus")?, opts)
    }

    /// `Y(z) = G(z) z/(z - 1)`, the transform of the step response, exact
    /// ([`crate::analysis::invz::step_transform`]).
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::Invalid`]
    /// for coefficients that are not exact rationals.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.1/(z - 0.9)", &Parse::default())?;
    /// assert_eq!(g.step_transform()?.to_string(), "0.1z/(z^2 - 1.9z + 0.9)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn step_transform(&self) -> Result<AnyTf, TfError> {
        let y = crate::analysis::invz::step_transform(&self.typed_z_exact("the step transform")?)?;
        let g = AnyTf::from_exact(Plane::Z, self.period.clone(), y.num().clone(), y.den().clone())?;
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
            _ => Err(TfError::WrongDomain { expected: "z", found: self.plane.name() }),
        }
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
}
