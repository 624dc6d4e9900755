//! Algebra, evaluation and time responses of [`AnyTf`], and the bridge to
//! the typed [`Tf<D, C>`](crate::Tf) for the analyses that take one.

use num_complex::Complex64;
use zplane_poly::{FieldCoeff, Poly, Q};
use zplane_sym::RatFn;

use super::{AnyTf, Numeric, Period, Plane, Repr, reduce_parts};
use crate::{S, Sign, Tf, TfError, W, Z};

/// An exact [`AnyTf`] as the typed library value of its plane, for the
/// analyses that take a [`Tf<D, Q>`](crate::Tf) (root locus, margins,
/// inverse Z-transform, …).
///
/// # Examples
/// ```
/// use zplane_tf::any::{AnyTf, Parse, Period, Typed};
/// assert!(matches!(AnyTf::parse("1/(s + 1)", &Parse::default())?.to_typed()?, Typed::S(_)));
/// let spec = Parse { period: Some(Period::parse("0.1", &[])?), ..Parse::default() };
/// let Typed::Z(g) = AnyTf::parse("1/(z - 0.5)", &spec)?.to_typed()? else { unreachable!() };
/// assert_eq!(g.sample_period().value(), 0.1);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Typed {
    /// A function of `s`.
    S(Tf<S, Q>),
    /// A function of `z`, with its sample period (`1 s` where none was
    /// given: the analyses that print times or frequencies need one given).
    Z(Tf<Z, Q>),
    /// A function of `w`: Tustin's plane with a period, else the unit map.
    W(Tf<W, Q>),
}

/// The three coefficient kinds lifted to a common one.
enum Pair {
    Exact((Poly<Q>, Poly<Q>), (Poly<Q>, Poly<Q>)),
    Symbolic((Poly<RatFn>, Poly<RatFn>), (Poly<RatFn>, Poly<RatFn>)),
    Numeric((Poly<f64>, Poly<f64>), (Poly<f64>, Poly<f64>)),
}

pub(super) fn lift(p: &Poly<Q>) -> Poly<RatFn> {
    p.map(|c| RatFn::from(c.clone()))
}

impl AnyTf {
    /// The typed exact value of the plane ([`Typed`]).
    ///
    /// # Errors
    /// [`TfError::Invalid`] for coefficients that are not exact rationals;
    /// a symbolic period.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Typed};
    /// let g = AnyTf::parse("1/(z - 0.5)", &Parse::default())?;
    /// let Typed::Z(tf) = g.to_typed()? else { unreachable!() };
    /// assert_eq!(tf.to_string(), "1/(z - 0.5)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn to_typed(&self) -> Result<Typed, TfError> {
        let Some((n, d)) = self.exact_parts() else {
            return Err(TfError::Invalid {
                message: "the typed exact value needs exact rational coefficients".to_string(),
            });
        };
        let (n, d) = (n.clone(), d.clone());
        Ok(match self.plane {
            Plane::S => Typed::S(Tf::try_new(n, d, S)?),
            Plane::Z => Typed::Z(Tf::try_new(n, d, Z::with_period(self.typed_period()?))?),
            Plane::W => Typed::W(Tf::try_new(n, d, self.w_domain()?)?),
        })
    }

    /// The two values' coefficients lifted to a common kind (exact <
    /// symbolic, exact < numeric), after checking that plane and period agree.
    fn pair(&self, other: &AnyTf) -> Result<Pair, TfError> {
        if self.plane != other.plane {
            return Err(TfError::WrongDomain {
                expected: self.plane.name(),
                found: other.plane.name(),
            });
        }
        if let (Some(a), Some(b)) = (&self.period, &other.period) {
            if a != b {
                let v = |t: &Period| t.to_f64().unwrap_or(f64::NAN);
                return Err(TfError::SamplePeriodMismatch { left: v(a), right: v(b) });
            }
        }
        Ok(match (&self.repr, &other.repr) {
            (Repr::Exact { num: a, den: b }, Repr::Exact { num: c, den: d }) => {
                Pair::Exact((a.clone(), b.clone()), (c.clone(), d.clone()))
            }
            (Repr::Numeric(_), _) | (_, Repr::Numeric(_)) => {
                Pair::Numeric(self.to_f64_parts()?, other.to_f64_parts()?)
            }
            _ => {
                let sym = |g: &AnyTf| match &g.repr {
                    Repr::Exact { num, den } => (lift(num), lift(den)),
                    Repr::Symbolic { num, den } => (num.clone(), den.clone()),
                    Repr::Numeric(_) => unreachable!("numeric handled above"),
                };
                Pair::Symbolic(sym(self), sym(other))
            }
        })
    }

    /// The result of a combination in the common kind, with the declared
    /// parameters of both and the period of either.
    fn build(&self, other: &AnyTf, pair: Pair, op: Op) -> Result<AnyTf, TfError> {
        let period = self.period.clone().or_else(|| other.period.clone());
        let mut params = self.params.clone();
        for p in &other.params {
            if !params.contains(p) {
                params.push(p.clone());
            }
        }
        match pair {
            Pair::Exact(a, b) => {
                let (n, d) = op.apply(a, b)?;
                AnyTf::from_exact(self.plane, period, n, d).map(|g| AnyTf { params, ..g })
            }
            Pair::Symbolic(a, b) => {
                let (n, d) = op.apply(a, b)?;
                AnyTf::from_symbolic(self.plane, period, &params, n, d)
            }
            Pair::Numeric(a, b) => {
                let (n, d) = op.apply_unreduced(a, b)?;
                AnyTf::from_f64(self.plane, period, n, d)
            }
        }
    }

    /// `G H`: the series connection.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] for different planes,
    /// [`TfError::SamplePeriodMismatch`] for different periods.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("z/(z - 0.5)", &Parse::default())?;
    /// let h = AnyTf::parse("(z - 0.5)/z^2", &Parse::default())?;
    /// assert_eq!(g.series(&h)?.to_string(), "1/z");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn series(&self, other: &AnyTf) -> Result<AnyTf, TfError> {
        let p = self.pair(other)?;
        self.build(other, p, Op::Series)
    }

    /// `G + H`: the parallel connection.
    ///
    /// # Errors
    /// As [`AnyTf::series`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("1/(z - 1)", &Parse::default())?;
    /// let h = AnyTf::parse("1/(z + 1)", &Parse::default())?;
    /// // (z + 1 + z - 1)/((z - 1)(z + 1)) = 2z/(z^2 - 1).
    /// assert_eq!(g.parallel(&h)?.to_string(), "2z/(z^2 - 1)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn parallel(&self, other: &AnyTf) -> Result<AnyTf, TfError> {
        let p = self.pair(other)?;
        self.build(other, p, Op::Parallel)
    }

    /// `G/(1 ∓ G H)`: the feedback loop of `G` with `H` in the return path
    /// (`Sign::Negative` for the usual negative feedback).
    ///
    /// # Errors
    /// As [`AnyTf::series`]; [`TfError::ZeroDenominator`] when `1 ∓ G H = 0`.
    ///
    /// # Examples
    /// Example 4.3.4 with `e^{-T}` written as 0.9: `G = z/(z - 0.9)`,
    /// `H = z/(z - 1)`: `z(z - 1)/(2z^2 - 1.9z + 0.9)`, by hand.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// use zplane_tf::Sign;
    /// let g = AnyTf::parse("z/(z - 0.9)", &Parse::default())?;
    /// let h = AnyTf::parse("z/(z - 1)", &Parse::default())?;
    /// let y = g.feedback(&h, Sign::Negative)?;
    /// assert_eq!(y.to_string(), "(0.5z^2 - 0.5z)/(z^2 - 0.95z + 0.45)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn feedback(&self, other: &AnyTf, sign: Sign) -> Result<AnyTf, TfError> {
        let p = self.pair(other)?;
        self.build(other, p, Op::Feedback(sign))
    }

    /// The value at a complex point `x` of the plane (`f64` arithmetic on the
    /// coefficients' values; exact coefficients are rounded once).
    ///
    /// # Errors
    /// [`TfError::Invalid`] for symbolic coefficients.
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.5/(z - 0.5)", &Parse::default())?;
    /// assert_eq!(g.eval(Complex64::new(1.0, 0.0))?, Complex64::new(1.0, 0.0));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn eval(&self, x: Complex64) -> Result<Complex64, TfError> {
        let (n, d) = self.to_f64_parts()?;
        Ok(n.eval_complex(x) / d.eval_complex(x))
    }

    /// The first `n` samples of the unit-step response of a function of `z`
    /// (`f64`, by the difference equation).
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] outside the z-plane; [`TfError::NonCausal`];
    /// [`TfError::Invalid`] for symbolic coefficients.
    ///
    /// # Examples
    /// `0.5/(z - 0.5)`: `y(k) = 1 - 0.5^k` for `k ≥ 1` (geometric sum, by hand).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.5/(z - 0.5)", &Parse::default())?;
    /// assert_eq!(g.step(4)?, vec![0.0, 0.5, 0.75, 0.875]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn step(&self, n: usize) -> Result<Vec<f64>, TfError> {
        self.response(n, false)
    }

    /// The first `n` samples of the unit-impulse response of a function of `z`.
    ///
    /// # Errors
    /// As [`AnyTf::step`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.5/(z - 0.5)", &Parse::default())?;
    /// assert_eq!(g.impulse(4)?, vec![0.0, 0.5, 0.25, 0.125]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn impulse(&self, n: usize) -> Result<Vec<f64>, TfError> {
        self.response(n, true)
    }

    fn response(&self, n: usize, impulse: bool) -> Result<Vec<f64>, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let z = Z::with_period(self.typed_period()?);
        let run = |g: &Tf<Z, f64>| {
            if impulse { crate::analysis::impulse(g, n) } else { crate::analysis::step(g, n) }
        };
        match &self.repr {
            Repr::Exact { num, den } => {
                let g = Tf::try_new(num.clone(), den.clone(), z)?;
                if impulse { crate::analysis::impulse(&g, n) } else { crate::analysis::step(&g, n) }
            }
            Repr::Numeric(Numeric { num, den, .. }) => {
                run(&Tf::new_unreduced(num.clone(), den.clone(), z)?)
            }
            Repr::Symbolic { .. } => Err(self.needs_values("time responses")),
        }
    }

    /// Plain `f64` coefficients as a numeric value (exact ones rounded once).
    ///
    /// # Errors
    /// [`TfError::Invalid`] for symbolic coefficients.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, CoeffKind, Parse};
    /// let g = AnyTf::parse("1/(z - 0.5)", &Parse::default())?.to_f64()?;
    /// assert_eq!((g.kind(), g.to_string().as_str()), (CoeffKind::Numeric, "1/(z - 0.5)"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn to_f64(&self) -> Result<AnyTf, TfError> {
        let (n, d) = self.to_f64_parts()?;
        let g = AnyTf::from_f64(self.plane, None, n, d)?;
        Ok(AnyTf { period: self.period.clone(), ..g })
    }
}

/// A combination of two ratios.
#[derive(Clone, Copy)]
enum Op {
    Series,
    Parallel,
    Feedback(Sign),
}

impl Op {
    fn parts<C: FieldCoeff>(
        self,
        (a, b): (Poly<C>, Poly<C>),
        (c, d): (Poly<C>, Poly<C>),
    ) -> (Poly<C>, Poly<C>) {
        match self {
            Op::Series => (&a * &c, &b * &d),
            Op::Parallel => (&(&a * &d) + &(&c * &b), &b * &d),
            // G/(1 ∓ GH) = a d/(b d ∓ a c).
            Op::Feedback(Sign::Negative) => (&a * &d, &(&b * &d) + &(&a * &c)),
            Op::Feedback(Sign::Positive) => (&a * &d, &(&b * &d) - &(&a * &c)),
        }
    }

    fn apply<C: FieldCoeff>(
        self,
        g: (Poly<C>, Poly<C>),
        h: (Poly<C>, Poly<C>),
    ) -> Result<(Poly<C>, Poly<C>), TfError> {
        let (n, d) = self.apply_unreduced(g, h)?;
        Ok(reduce_parts(n, d))
    }

    fn apply_unreduced<C: FieldCoeff>(
        self,
        g: (Poly<C>, Poly<C>),
        h: (Poly<C>, Poly<C>),
    ) -> Result<(Poly<C>, Poly<C>), TfError> {
        let (n, d) = self.parts(g, h);
        if d.is_zero() {
            return Err(TfError::ZeroDenominator { context: "feedback" });
        }
        Ok((n, d))
    }
}
