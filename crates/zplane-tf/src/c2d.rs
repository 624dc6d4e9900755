//! Continuous-to-discrete conversion (c2d) and back (d2c).
//!
//! A continuous G(s) becomes a pulse transfer function G(z) with sample
//! period T by one of the textbook's methods ([`C2dMethod`]):
//!
//! | method    | G(z)                                              |
//! |-----------|---------------------------------------------------|
//! | `zoh`     | `(1 - z^-1) Z{G(s)/s}` (zero-order hold)          |
//! | `impulse` | `Z{G(s)}`, the Z-transform of the tables, no factor T |
//! | `foh`     | `((z-1)^2/(T z)) Z{G(s)/s^2}` (triangle hold)     |
//! | `tustin`  | `G(s)` at `s = (2/T)(z-1)/(z+1)`, optionally prewarped |
//! | `matched` | poles and finite zeros mapped by `e^{pT}`, DC gain matched |
//! | `forward` | `G(s)` at `s = (z-1)/T` (forward difference, Euler's method) |
//! | `backward`| `G(s)` at `s = (z-1)/(T z)` (backward difference)  |
//!
//! The Z-transforms are exact closed forms by residues: for a pole `p` of
//! multiplicity `m`, `Z{1/(s-p)^m} = T^(m-1)/(m-1)! Σ_k k^(m-1) e^{pkT} z^-k`,
//! a rational function of `z` and `q = e^{pT}` (Eulerian numbers give its
//! numerator). The same rule runs over `Complex64` (numeric poles), over
//! exact rationals (poles at s = 0 give the exact `q = 1`), and over symbols.
//! The matrix exponential of the augmented state-space model ([`expm`],
//! Padé [13/13]) is the independent twin.
//!
//! # Conventions
//! * `impulse` is the textbook's `Z{G(s)} = Σ g(kT) z^-k` with **no factor T**
//!   (scipy's `cont2discrete(..., method='impulse')` returns `T` times this).
//! * Dead time `θ` is in seconds; `θ = dT` adds `z^-d`, a fraction of T uses
//!   the modified Z-transform.
//! * Discrete poles are mapped exactly, `z = e^{pT}`, from the continuous poles.
//!
//! # One conversion, and the expert routes
//! [`AnyTf::c2d`](crate::AnyTf::c2d) is the conversion to call: it plans the
//! route from its input (exact, symbolic, or the accurate numeric routes)
//! and says which it took ([`AnyTf::c2d_with_route`](crate::AnyTf::c2d_with_route)).
//! The functions of this module are the routes themselves, for a caller who
//! has chosen one; [`expert`] lists them.

mod chain;
mod d2c;
mod error;
mod exact;
mod expm;
mod factored;
mod methods;
mod residue;
mod samples;
mod ss;
mod sym;

pub use error::C2dError;
pub use exact::c2d_exact_poles;
pub use expm::expm;
pub use factored::c2d_zpk_parts;
pub use ss::{StateSpace, c2d_ss, c2d_via_expm, ss_to_tf, zoh_matrices};
pub use sym::{c2d_exact, c2d_sym, c2d_sym_poles};

/// The conversion routes one by one, for callers who choose the route
/// themselves; [`AnyTf::c2d`](crate::AnyTf::c2d) chooses it for everyone else.
///
/// | route | input | period | result |
/// |-------|-------|--------|--------|
/// | [`c2d`] / [`c2d_parts`] | `f64` G(s) | `f64` | `f64` G(z), poles `e^{pT}` of the numeric poles |
/// | [`c2d_zpk`] / [`c2d_zpk_parts`] | factored G(s) | `f64` | factored G(z): chain, residue or matrix-exponential numerators |
/// | [`c2d_exact`] | `Q` G(s) with linear factors | `&Q` | exact in the constants `e^{pT}` |
/// | [`c2d_sym`] / [`c2d_sym_poles`] | symbolic G(s) | symbolic | symbolic |
/// | [`c2d_ss`] / [`c2d_via_expm`] | state space / `f64` G(s) | `f64` | by the matrix exponential (the independent twin) |
///
/// # Examples
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::c2d::{C2dOptions, expert};
/// // ZOH of 1/s at T = 0.1: T/(z - 1) (Example 4.3.5).
/// let (n, d) = expert::c2d_parts(&Poly::constant(1.0), &Poly::x(), 0.1, &C2dOptions::default()).unwrap();
/// assert!((n.coeff(0) - 0.1).abs() < 1e-15 && d.coeff(0) == -1.0);
/// ```
pub mod expert {
    pub use super::{
        c2d, c2d_exact, c2d_parts, c2d_ss, c2d_sym, c2d_sym_poles, c2d_via_expm, c2d_zpk,
        c2d_zpk_parts,
    };
}

use std::fmt;
use std::str::FromStr;

use num_complex::Complex64;
use zplane_poly::roots::multiplicities;
use zplane_poly::{Mobius, Poly, RootMethod};

use crate::{S, SamplePeriod, Tf, Z};
use error::{check_causal, check_delay, check_float_parts, check_period};
use methods::{FactoredS, factor_s, residue_convert, split_delay};

/// A continuous-to-discrete conversion method.
///
/// # Examples
/// ```
/// use zplane_tf::c2d::C2dMethod;
/// assert_eq!("foh".parse::<C2dMethod>().unwrap(), C2dMethod::Foh);
/// assert_eq!(C2dMethod::Zoh.to_string(), "zoh");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum C2dMethod {
    /// Zero-order hold: `(1 - z^-1) Z{G(s)/s}`.
    #[default]
    Zoh,
    /// The plain Z-transform `Z{G(s)}` of the textbook's tables (no factor T).
    ///
    /// A biproper `G(s) = D + G_sp(s)` (equal degrees, `D = lim G(s)` at
    /// `s → ∞`) has the impulse response `D δ(t) + g_sp(t)`; its impulse at
    /// `t = 0` is taken as the sample `D` at `k = 0`, so the result is
    /// `D + Z{G_sp(s)}` ([`split_direct`]). That is the convention of the
    /// impulse-invariant state-space discretisation without its factor `T`
    /// (discrete `D_d = D`), and the one that keeps `G(z) → D` at `z → ∞`
    /// equal to the continuous high-frequency gain; the alternative, an
    /// error, would make every user do this split by hand. python-control's
    /// `sample_system(..., method='impulse')` (scipy's `cont2discrete`)
    /// refuses a biproper system (scipy 1.17: "Impulse method is only
    /// applicable to strictly proper systems"; older releases dropped `D`
    /// with a warning), and for a strictly proper one returns
    /// `T Z{G_sp(s)}`: `T` times this result with `D` removed.
    Impulse,
    /// First-order (triangle) hold: `((z-1)^2/(T z)) Z{G(s)/s^2}`.
    Foh,
    /// The bilinear (Tustin) map `s = (2/T)(z-1)/(z+1)`, optionally prewarped.
    Tustin,
    /// Pole-zero matching by `e^{pT}` with the DC gain matched.
    Matched,
    /// The forward difference (Euler's method) `s = (z-1)/T`: each
    /// derivative replaced by `(x(k+1) - x(k))/T`, so a pole `p` maps to
    /// `1 + pT` (inside the unit circle only when `|1 + pT| < 1`: a stable
    /// G(s) may give an unstable G(z) for a long T).
    Forward,
    /// The backward difference `s = (z-1)/(T z)`: each derivative replaced
    /// by `(x(k) - x(k-1))/T`, so a pole `p` maps to `1/(1 - pT)` (every
    /// stable pole to a stable one). An improper G(s) (a PD controller `s`)
    /// gives a causal G(z); a pole at `s = 1/T` has no image.
    Backward,
}

impl C2dMethod {
    /// The name used by the command line and in messages; it parses back
    /// to the method.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::c2d::C2dMethod;
    /// use C2dMethod::*;
    /// assert_eq!(Tustin.name(), "tustin");
    /// for m in [Zoh, Impulse, Foh, Tustin, Matched, Forward, Backward] {
    ///     assert_eq!(m.name().parse::<C2dMethod>(), Ok(m));
    /// }
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            C2dMethod::Zoh => "zoh",
            C2dMethod::Impulse => "impulse",
            C2dMethod::Foh => "foh",
            C2dMethod::Tustin => "tustin",
            C2dMethod::Matched => "matched",
            C2dMethod::Forward => "forward",
            C2dMethod::Backward => "backward",
        }
    }
}

impl fmt::Display for C2dMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error of parsing a method name.
///
/// # Examples
/// ```
/// use zplane_tf::c2d::{C2dMethod, UnknownMethod};
/// let e = "trapezoid".parse::<C2dMethod>().unwrap_err();
/// assert_eq!(e, UnknownMethod("trapezoid".to_string()));
/// assert!(e.to_string().contains("expected zoh, impulse, foh, tustin"));
/// // The usual other names are accepted.
/// assert_eq!("bilinear".parse::<C2dMethod>(), Ok(C2dMethod::Tustin));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownMethod(pub String);

impl fmt::Display for UnknownMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown method '{}': expected zoh, impulse, foh, tustin, matched, forward or backward",
            self.0
        )
    }
}

impl std::error::Error for UnknownMethod {}

impl FromStr for C2dMethod {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Ok(match s {
            "zoh" => C2dMethod::Zoh,
            "impulse" => C2dMethod::Impulse,
            "foh" => C2dMethod::Foh,
            "tustin" | "bilinear" => C2dMethod::Tustin,
            "matched" => C2dMethod::Matched,
            "forward" | "euler" => C2dMethod::Forward,
            "backward" => C2dMethod::Backward,
            _ => return Err(UnknownMethod(s.to_string())),
        })
    }
}

/// Options of [`c2d`](self): method, Tustin prewarping and dead time.
///
/// # Examples
/// ```
/// use zplane_tf::c2d::{C2dMethod, C2dOptions};
/// let o = C2dOptions { method: C2dMethod::Tustin, prewarp: Some(10.0), ..Default::default() };
/// assert_eq!(o.delay, 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct C2dOptions {
    /// The method; `zoh` by default.
    pub method: C2dMethod,
    /// Tustin only: the frequency (rad/s) at which the discrete frequency
    /// response matches the continuous one exactly, `0 < ω < π/T`.
    pub prewarp: Option<f64>,
    /// Dead time θ ≥ 0 in seconds: `G(s) e^{-θ s}` (zoh and impulse).
    pub delay: f64,
}

/// A transfer function in factored (zero-pole-gain) form,
/// `gain · ∏ (x - zeros_i) / ∏ (x - poles_j)`, for real systems (complex
/// zeros and poles in conjugate pairs).
///
/// High-order conversions keep this form: the discrete poles are the exact
/// images `e^{pT}` of the continuous ones, with no polynomial in between.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_tf::c2d::Zpk;
/// let g = Zpk::new(vec![], vec![Complex64::new(-1.0, 0.0)], 2.0);
/// assert!((g.eval(Complex64::new(0.0, 0.0)).re - 2.0).abs() < 1e-15);
/// assert_eq!(g.den().to_string(), "z + 1");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Zpk {
    /// The finite zeros, each repeated by its multiplicity.
    pub zeros: Vec<Complex64>,
    /// The poles, each repeated by its multiplicity.
    pub poles: Vec<Complex64>,
    /// The gain: the leading coefficient of the numerator over that of the denominator.
    pub gain: f64,
}

impl Zpk {
    /// The factored form with these zeros, poles and gain.
    ///
    /// # Examples
    /// `2(z - 0.5)/((z - 0.25)(z + 1))`; at `z = 0`, by hand,
    /// `2(-0.5)/((-0.25)(1)) = 4`.
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_tf::c2d::Zpk;
    /// let re = |x: f64| Complex64::new(x, 0.0);
    /// let g = Zpk::new(vec![re(0.5)], vec![re(0.25), re(-1.0)], 2.0);
    /// assert_eq!((g.zeros.len(), g.poles.len(), g.gain), (1, 2, 2.0));
    /// assert!((g.eval(re(0.0)) - re(4.0)).norm() < 1e-15);
    /// ```
    #[must_use]
    pub fn new(zeros: Vec<Complex64>, poles: Vec<Complex64>, gain: f64) -> Self {
        Zpk { zeros, poles, gain }
    }

    /// The factored form of `num/den`: the roots of both polynomials
    /// (multiplicities decided exactly where the coefficients repeat a root
    /// exactly) and the ratio of leading coefficients.
    ///
    /// # Errors
    /// [`C2dError::ZeroDenominator`], [`C2dError::NotFinite`].
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::c2d::Zpk;
    /// let g = Zpk::from_polys(&Poly::constant(2.0), &Poly::from_descending([1.0, 2.0, 1.0])).unwrap();
    /// assert_eq!(g.poles.len(), 2);
    /// assert!((g.poles[0].re + 1.0).abs() < 1e-15 && g.poles[0] == g.poles[1]);
    /// ```
    pub fn from_polys(num: &Poly<f64>, den: &Poly<f64>) -> Result<Self, C2dError> {
        if den.is_zero() {
            return Err(C2dError::ZeroDenominator);
        }
        let f = factor_s(num, den)?;
        Ok(Zpk::from_multiplicities(&f.zeros, &f.poles, f.k))
    }

    pub(crate) fn from_multiplicities(
        zeros: &[(Complex64, usize)],
        poles: &[(Complex64, usize)],
        gain: f64,
    ) -> Self {
        let expand = |v: &[(Complex64, usize)]| -> Vec<Complex64> {
            v.iter().flat_map(|&(r, m)| std::iter::repeat_n(r, m)).collect()
        };
        Zpk { zeros: expand(zeros), poles: expand(poles), gain }
    }

    /// Equal roots as one with its multiplicity, `[(root, multiplicity)]`
    /// (the clustering rule's counting, [`multiplicities`]).
    fn grouped(v: &[Complex64]) -> Vec<(Complex64, usize)> {
        multiplicities(v).into_iter().map(|r| (r.value, r.multiplicity)).collect()
    }

    /// The value at a complex point, from the factors.
    ///
    /// # Examples
    /// `2(z - 0.5)/((z - 0.25)(z + 1))` at `z = 1` is `1/1.5 = 2/3`, and
    /// at `z = j` it is `2(j - 0.5)/((j - 0.25)(j + 1))`
    /// `= (-1 + 2j)/(-1.25 + 0.75j) = 1.294117647… - 0.8235294117…j`
    /// (by hand: `(-1 + 2j)(-1.25 - 0.75j)/2.125 = (2.75 - 1.75j)/2.125`).
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_tf::c2d::Zpk;
    /// let re = |x: f64| Complex64::new(x, 0.0);
    /// let g = Zpk::new(vec![re(0.5)], vec![re(0.25), re(-1.0)], 2.0);
    /// assert!((g.eval(re(1.0)).re - 2.0 / 3.0).abs() < 1e-15);
    /// let at_j = g.eval(Complex64::new(0.0, 1.0));
    /// assert!((at_j - Complex64::new(2.75 / 2.125, -1.75 / 2.125)).norm() < 1e-15);
    /// ```
    #[must_use]
    pub fn eval(&self, x: Complex64) -> Complex64 {
        methods::eval_factored(
            self.gain,
            &Self::grouped(&self.zeros),
            &Self::grouped(&self.poles),
            x,
        )
    }

    /// The expanded numerator `gain · ∏ (x - zeros_i)` (real parts).
    ///
    /// # Examples
    /// `2(z - 0.5) = 2z - 1` (every step exact in `f64`).
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_tf::c2d::Zpk;
    /// let g = Zpk::new(vec![Complex64::new(0.5, 0.0)], vec![], 2.0);
    /// assert_eq!(g.num().coeffs(), [-1.0, 2.0]);
    /// ```
    #[must_use]
    pub fn num(&self) -> Poly<f64> {
        methods::poly_from_roots(&Self::grouped(&self.zeros)).scale(&self.gain)
    }

    /// The expanded monic denominator `∏ (x - poles_j)` (real parts).
    ///
    /// # Examples
    /// `(z - 0.25)(z + 1) = z^2 + 0.75z - 0.25`, and the conjugate pair
    /// `0.5 ± 0.5j` gives `z^2 - z + 0.5` (every step exact in `f64`).
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_tf::c2d::Zpk;
    /// let re = |x: f64| Complex64::new(x, 0.0);
    /// assert_eq!(Zpk::new(vec![], vec![re(0.25), re(-1.0)], 1.0).den().coeffs(), [-0.25, 0.75, 1.0]);
    /// let pair = vec![Complex64::new(0.5, 0.5), Complex64::new(0.5, -0.5)];
    /// assert_eq!(Zpk::new(vec![], pair, 1.0).den().coeffs(), [0.5, -1.0, 1.0]);
    /// ```
    #[must_use]
    pub fn den(&self) -> Poly<f64> {
        methods::poly_from_roots(&Self::grouped(&self.poles))
    }

    fn factored_s(&self) -> FactoredS {
        FactoredS {
            k: self.gain,
            zeros: Self::grouped(&self.zeros),
            poles: Self::grouped(&self.poles),
        }
    }
}

/// Converts a continuous G(s) to a pulse transfer function G(z) with sample
/// period `t` seconds (numeric coefficients).
///
/// The discrete poles are the exact images `e^{pT}` of the continuous poles
/// (computed as roots of the denominator, with exact multiplicities); zoh,
/// impulse and foh numerators come from the residues, and the zoh/foh gain
/// matches the continuous low-frequency gain. See [`C2dMethod`] for the methods.
///
/// # Errors
/// [`C2dError::BadSamplePeriod`] for `t ≤ 0` or not finite,
/// [`C2dError::NegativeDelay`], [`C2dError::Improper`] for an improper G(s),
/// [`C2dError::Unsupported`] for `impulse` with a direct feedthrough and dead
/// time, [`C2dError::BadPrewarp`], [`C2dError::DelayNotSupported`] for a
/// fractional delay with foh, tustin or matched.
///
/// # Examples
/// Example 4.4.1 of the textbook: the ZOH equivalent of `2/(2s + 1)` at
/// `T = 0.2` is `0.190325/(z - 0.904837)` (the seed drops the gain 2).
/// ```
/// use zplane_tf::c2d::{c2d, C2dOptions};
/// use zplane_tf::{Tf, S};
/// let g: Tf<S> = Tf::parse("2/(2s + 1)", S).unwrap();
/// let gz = c2d(&g, 0.2, &C2dOptions::default()).unwrap();
/// assert!((gz.num().coeff(0) - 0.1903251639).abs() < 1e-9);
/// assert!((gz.den().coeff(0) + 0.904837418).abs() < 1e-9);
/// ```
pub fn c2d(g: &Tf<S, f64>, t: f64, opts: &C2dOptions) -> Result<Tf<Z, f64>, C2dError> {
    let (num, den) = c2d_parts(g.num(), g.den(), t, opts)?;
    // Not reduced again: a product of poles that underflows (e^{-100} nine
    // times) leaves zero low coefficients in both polynomials, and
    // stripping them as a common power of z would drop a pole.
    Ok(Tf::new_unreduced(num, den, Z::with_period(SamplePeriod::try_new(t)?))?)
}

/// The numerator and monic denominator (in z) of [`c2d`] from the numerator
/// and denominator of G(s).
///
/// # Errors
/// As [`c2d`]; also [`C2dError::ZeroDenominator`].
///
/// # Examples
/// Example 4.3.5 of the textbook: ZOH and `K/s` give `KT/(z - 1)`.
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::c2d::{c2d_parts, C2dOptions};
/// let (n, d) = c2d_parts(&Poly::constant(1.0), &Poly::x(), 0.1, &C2dOptions::default()).unwrap();
/// assert!((n.coeff(0) - 0.1).abs() < 1e-15 && d.coeff(0) == -1.0);
/// ```
pub fn c2d_parts(
    num: &Poly<f64>,
    den: &Poly<f64>,
    t: f64,
    opts: &C2dOptions,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    check_period(t)?;
    check_delay(opts.delay)?;
    check_float_parts(num, den)?;
    let (nd, dd) = (num.degree().unwrap_or(0), den.degree().unwrap_or(0));
    if opts.method == C2dMethod::Impulse {
        if let Some((d, r)) = split_direct(num, den) {
            if opts.delay != 0.0 {
                return Err(direct_with_delay());
            }
            let (zn, zd) = c2d_parts(&r, den, t, opts)?;
            return Ok((add_direct(&d, &zn, &zd), zd));
        }
    }
    check_proper(opts.method, nd, dd, num.is_zero())?;
    let delay = split_delay(opts.delay, t);
    if delay.mu.is_some() && !matches!(opts.method, C2dMethod::Zoh | C2dMethod::Impulse) {
        return Err(C2dError::DelayNotSupported { method: opts.method });
    }
    let lc = den.leading_coeff();
    let (mut zn, mut zd) = match opts.method {
        C2dMethod::Zoh | C2dMethod::Foh | C2dMethod::Impulse => {
            if num.is_zero() {
                return Ok((Poly::zero(), Poly::one()));
            }
            let g = factor_s(num, den)?;
            // Zoh: every numerator coefficient to relative accuracy from the
            // chain realization (c2d/chain.rs), as in c2d_zpk.
            let chain =
                chain::zoh_route(&g, Some(&num.scale(&(1.0 / lc))), t, opts.method, delay.mu);
            let (d, from_chain) = match chain {
                Some((num, poles)) => {
                    (methods::Discrete { num: num.to_complex_poly(), poles, z_poles: 0 }, true)
                }
                None => {
                    let factor = num.to_complex_poly().scale(&Complex64::new(1.0 / lc, 0.0));
                    let d = residue_convert(
                        &[factor],
                        &g.poles,
                        t,
                        opts.method,
                        methods::DelaySplit { whole: 0, mu: delay.mu },
                    );
                    (d, false)
                }
            };
            let zden = methods::poly_from_roots(&d.poles).shift_up(d.z_poles);
            let mut znum = d.num.map(|c| c.re);
            if delay.mu.is_none() && !from_chain {
                // The numerator from the matrix exponential of a cascade
                // realization, which avoids the cancellation among partial
                // fractions when T is small against the time constants; the
                // poles stay e^{pT}.
                let dss = c2d_ss(&StateSpace::cascade(g.k, &g.zeros, &g.poles), t, opts.method)?;
                let cap =
                    methods::num_degree_cap(opts.method, dd as isize - nd as isize, dd, false);
                if let Some(p) = ss::numerator_on_circle(&dss, &d.poles, dd) {
                    let c = p.coeffs();
                    znum = Poly::from_ascending(c[..c.len().min(cap + 1)].to_vec());
                }
            }
            let (gs, nu) = methods::low_freq_gain_s(g.k, &g.zeros, &g.poles);
            // Match the low-frequency gain exactly (rounding aside) where it is
            // finite and non-zero at z = 1 after the integrators' exact (z - 1)
            // factors; a differentiator's zero at z = 1 is only approximate in
            // the computed numerator, so ν < 0 is left as computed.
            // (The chain's numerator needs no such fix, and its sum at z = 1
            // may cancel: zeros near 1.)
            if opts.method != C2dMethod::Impulse && !znum.is_zero() && nu >= 0 && !from_chain {
                let gz = low_freq_gain_poly(&znum, &d.poles, nu, t);
                if gz.is_finite() && gz != 0.0 && gs.re.is_finite() {
                    znum = znum.scale(&(gs.re / gz));
                }
            }
            (znum, zden)
        }
        C2dMethod::Tustin => {
            let c = tustin_scale(t, opts.prewarp)?;
            tustin(num, den, c)
        }
        C2dMethod::Matched => {
            let g = factor_s(num, den)?;
            let z = methods::matched(&g, dd - nd, t);
            (z.num(), z.den())
        }
        C2dMethod::Forward | C2dMethod::Backward => difference(num, den, t, opts.method)?,
    };
    // A whole number of samples of dead time: z^-N.
    if delay.whole > 0 {
        zd = zd.shift_up(delay.whole);
    }
    let lz = zd.leading_coeff();
    zn = zn.scale(&(1.0 / lz));
    zd = zd.monic();
    Ok((zn, zd))
}

/// `lim_{z→1} ((z-1)/T)^ν N(z)/D(z)` for a numerator polynomial and a
/// factored denominator with `ν ≥ 0` exact roots at `z = 1`; the other
/// factors `(1 - q)` are multiplied directly, so no cancellation occurs.
fn low_freq_gain_poly(num: &Poly<f64>, den_roots: &[(Complex64, usize)], nu: i64, t: f64) -> f64 {
    let one = Complex64::new(1.0, 0.0);
    let d = den_roots
        .iter()
        .filter(|(q, _)| *q != one)
        .fold(one, |acc, &(q, m)| acc * (one - q).powi(m as i32));
    num.eval(&1.0) / d.re * t.powi(-nu as i32)
}

/// The direct term of a biproper `G = num/den` for the impulse method:
/// `Some((D, r))` with `num = D den + r`, `deg r < deg den` (so
/// `G = D + r/den`), when the degrees are equal and `num` is not zero;
/// `None` otherwise. The impulse result is then `D + Z{r/den}`
/// ([`C2dMethod::Impulse`]).
///
/// # Examples
/// `(s + 2)/(s + 1) = 1 + 1/(s + 1)`:
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::c2d::split_direct;
/// let (d, r) = split_direct(&Poly::from_descending([1.0, 2.0]), &Poly::from_descending([1.0, 1.0])).unwrap();
/// assert_eq!((d, r), (1.0, Poly::constant(1.0)));
/// ```
#[must_use]
pub fn split_direct<C: zplane_poly::FieldCoeff>(
    num: &Poly<C>,
    den: &Poly<C>,
) -> Option<(C, Poly<C>)> {
    if num.is_zero() || den.is_zero() || num.degree() != den.degree() {
        return None;
    }
    let d = num.leading_coeff() / den.leading_coeff();
    let r = num - &den.scale(&d);
    // The leading terms cancel exactly by construction; drop the rounding
    // residue of the leading coefficient for floats.
    let n = den.degree().unwrap_or(0);
    let c: Vec<C> = (0..n).map(|k| r.coeff(k)).collect();
    Some((d, Poly::from_ascending(c)))
}

/// `D + n/d` as one fraction `(n + D d)/d`.
fn add_direct<C: zplane_poly::FieldCoeff>(direct: &C, n: &Poly<C>, d: &Poly<C>) -> Poly<C> {
    n + &d.scale(direct)
}

/// The error for a feedthrough with dead time under the impulse method.
fn direct_with_delay() -> C2dError {
    C2dError::Unsupported {
        method: C2dMethod::Impulse,
        reason: "a direct feedthrough D with dead time: split G = D + G_sp, convert G_sp and add D z^-N",
    }
}

fn check_proper(method: C2dMethod, nd: usize, dd: usize, num_zero: bool) -> Result<(), C2dError> {
    if num_zero {
        return Ok(());
    }
    // The backward difference maps an improper G(s) to a causal G(z).
    if nd > dd && method != C2dMethod::Backward {
        return Err(C2dError::Improper { method, num_degree: nd, den_degree: dd });
    }
    if nd == dd && method == C2dMethod::Impulse {
        return Err(C2dError::NotStrictlyProper { method, degree: nd });
    }
    Ok(())
}

/// Tustin's `c` in `s = c (z-1)/(z+1)`: `2/T`, or `ω/tan(ωT/2)` prewarped at ω.
fn tustin_scale(t: f64, prewarp: Option<f64>) -> Result<f64, C2dError> {
    match prewarp {
        None => Ok(2.0 / t),
        Some(w) => {
            let nyquist = std::f64::consts::PI / t;
            if !(w.is_finite() && w > 0.0 && w < nyquist) {
                return Err(C2dError::BadPrewarp { freq: w, nyquist });
            }
            Ok(w / (w * t / 2.0).tan())
        }
    }
}

/// `N(s)/D(s)` at `s = c (z-1)/(z+1)`: both multiplied by `(z+1)^n`, `n = deg D`.
fn tustin<C: zplane_poly::FieldCoeff>(num: &Poly<C>, den: &Poly<C>, c: C) -> (Poly<C>, Poly<C>) {
    let m = Mobius::new(c.clone(), -c, C::one(), C::one());
    Poly::mobius_ratio(num, den, &m)
}

/// The substitution of a difference method: `s = (z-1)/T` (forward) as the
/// Möbius map `(z - 1)/(0 z + T)`, `s = (z-1)/(T z)` (backward) as
/// `(z - 1)/(T z + 0)`; `None` for the other methods.
pub(crate) fn difference_map<C: zplane_poly::FieldCoeff>(
    method: C2dMethod,
    t: C,
) -> Option<Mobius<C>> {
    match method {
        C2dMethod::Forward => Some(Mobius::new(C::one(), -C::one(), C::zero(), t)),
        C2dMethod::Backward => Some(Mobius::new(C::one(), -C::one(), t, C::zero())),
        _ => None,
    }
}

/// `N(s)/D(s)` at the difference method's `s` ([`difference_map`]): both
/// multiplied by `(T)^n` or `(T z)^n`, `n` the larger degree, so the result
/// is exact over an exact field (and for f64 the only rounding is that of
/// the expansion).
///
/// # Errors
/// [`C2dError::Unsupported`] for the backward difference of a G(s) with a
/// pole at `s = 1/T` (the image `1/(1 - pT)` is at infinity: the
/// denominator loses its degree).
fn difference<C: zplane_poly::FieldCoeff>(
    num: &Poly<C>,
    den: &Poly<C>,
    t: C,
    method: C2dMethod,
) -> Result<(Poly<C>, Poly<C>), C2dError> {
    let Some(m) = difference_map(method, t) else {
        return Err(C2dError::Unsupported { method, reason: "not a difference method" });
    };
    let n = den.degree().unwrap_or(0).max(num.degree().unwrap_or(0));
    let (zn, zd) = Poly::mobius_ratio(num, den, &m);
    if zd.degree().unwrap_or(0) < n && !num.is_zero() {
        // Only the backward map can lower the degree: its coefficient of
        // z^n is T^n D(1/T).
        return Err(C2dError::Unsupported {
            method,
            reason: "a pole at s = 1/T maps to z = infinity under the backward difference",
        });
    }
    Ok((zn, zd))
}

/// The inverse of a difference method over any coefficient field: `G(s)`
/// is `G(z)` at `z = 1 + sT` (forward) or `z = 1/(1 - sT)` (backward), both
/// parts multiplied by `(1 - sT)^n` for the backward map, `n` the larger
/// degree; the result's denominator is monic, and common factors are not
/// cancelled. Exact over an exact field. A pole of G(z) at `z = 0` (from
/// the backward difference of an improper G(s)) goes to `s = ∞`: the result
/// is then improper, as the G(s) it came from.
///
/// # Errors
/// [`C2dError::ZeroDenominator`], [`C2dError::Improper`] for a non-causal
/// G(z), [`C2dError::Unsupported`] for a method other than `forward` and
/// `backward`.
///
/// # Examples
/// The backward difference of `1/(s + 1)` at `T = 1/10` is `(z/11)/(z - 10/11)`;
/// back to `1/(s + 1)`, exactly.
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_tf::c2d::{C2dMethod, d2c_difference};
/// let (num, den): (Poly<Q>, Poly<Q>) = ("1/11 z".parse().unwrap(), "z - 10/11".parse().unwrap());
/// let t = Q::new(1.into(), 10.into());
/// let (n, d) = d2c_difference(&num, &den, t, C2dMethod::Backward).unwrap();
/// assert_eq!(n, Poly::one());
/// assert_eq!(d, Poly::from_descending([Q::from_integer(1.into()), Q::from_integer(1.into())]));
/// ```
pub fn d2c_difference<C: zplane_poly::FieldCoeff>(
    num: &Poly<C>,
    den: &Poly<C>,
    t: C,
    method: C2dMethod,
) -> Result<(Poly<C>, Poly<C>), C2dError> {
    check_causal(num, den, method)?;
    let m = match method {
        C2dMethod::Forward => Mobius::new(t, C::one(), C::zero(), C::one()),
        C2dMethod::Backward => Mobius::new(C::zero(), C::one(), -t, C::one()),
        _ => {
            return Err(C2dError::Unsupported { method, reason: "not a difference method" });
        }
    };
    // nd <= dd (checked above): both to the power dd.
    let (sn, sd) = Poly::mobius_ratio(num, den, &m);
    let lc = sd.leading_coeff();
    Ok((sn.scale(&lc.inv()), sd.monic()))
}

/// Converts a factored G(s) to factored G(z), keeping the poles exact:
/// `z = e^{pT}` for every continuous pole, zeros from the discrete numerator,
/// and the zoh/foh gain fixed by the continuous low-frequency gain. This is
/// the path for high orders.
///
/// # Errors
/// As [`c2d_parts`].
///
/// # Accuracy
/// Pole errors are those of `exp` (a few ulps, relative). The low-frequency
/// (DC) gain of the zoh/foh result equals the continuous one to rounding in
/// the factor products (`≈ n ε` relative for `n` factors); for a
/// differentiating G (more zeros than poles at `s = 0`) no such rule holds
/// and the gain is the numerator's leading coefficient. The matched gain
/// carries the error of `∏ (1 - z_i)` over the computed zeros: where zeros
/// cluster near `z = 1` (a repeated continuous zero at a short sample
/// period) that error is the cluster's splitting; [`c2d_zpk_parts`] keeps
/// the numerator's coefficients instead. The zeros are the
/// roots of the discrete numerator, which for zoh (without a fractional
/// delay) comes from a chain realization with divided differences of the
/// exponential summed to relative accuracy, its Markov parameters at
/// `z = ∞` and at `z = 0`, and each coefficient from the side that does not
/// cancel: every coefficient has relative accuracy, so the sampling zeros
/// of a short sample period, whose moduli span many orders of magnitude,
/// keep theirs (the order-30 bench system at `T = 0.01`: 29 zeros from
/// `-1e9` to `-1e-9`, the outer ones to `1e-15`, the middle ones, 1.4 times
/// apart, to `1.4e-7`, against a 250-digit reference). A zero of G(s) at 0
/// gives a zero at exactly `z = 1`. Where the chain's exponentials overflow
/// (`|p T|` in the hundreds), and for foh and impulse, the numerator is the
/// partial-fraction sum, which cancels to about `ε / ∏ |p_i T|`; below
/// `1e-7` it is taken from the matrix exponential instead, as in
/// [`c2d_zpk_parts`], accurate to `ε` times its largest coefficient.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_tf::c2d::{c2d_zpk, C2dOptions, Zpk};
/// let g = Zpk::new(vec![], vec![Complex64::new(-0.5, 0.0)], 1.0); // 1/(s + 0.5)
/// let gz = c2d_zpk(&g, 0.2, &C2dOptions::default()).unwrap();
/// assert!((gz.poles[0].re - (-0.1f64).exp()).abs() < 1e-16);
/// assert!((gz.eval(Complex64::new(1.0, 0.0)).re - 2.0).abs() < 1e-14);
/// ```
pub fn c2d_zpk(g: &Zpk, t: f64, opts: &C2dOptions) -> Result<Zpk, C2dError> {
    let (nd, dd) = methods::check_zpk(g, t, opts)?;
    let delay = split_delay(opts.delay, t);
    if delay.mu.is_some() && !matches!(opts.method, C2dMethod::Zoh | C2dMethod::Impulse) {
        return Err(C2dError::DelayNotSupported { method: opts.method });
    }
    let f = g.factored_s();
    let mut out = match opts.method {
        C2dMethod::Zoh | C2dMethod::Foh | C2dMethod::Impulse => {
            // Zoh: every numerator coefficient to relative accuracy
            // (chain.rs); residues otherwise, and where the chain declines.
            match chain::zoh_route(&f, None, t, opts.method, delay.mu) {
                Some((num, poles)) => {
                    // A zero of G at s = 0 is a zero of G(z) at exactly 1
                    // (zoh is (1 - z^-1) Z{G/s}); the low-frequency gain
                    // rule needs it exact.
                    let at_zero: usize =
                        f.zeros.iter().filter(|(z, _)| z.norm() == 0.0).map(|(_, m)| m).sum();
                    let rest = chain::deflate_at_one(&num, at_zero);
                    let mut zeros = methods::roots_with_mult(&rest, RootMethod::Auto)?;
                    if at_zero > 0 {
                        zeros.push((Complex64::new(1.0, 0.0), at_zero));
                    }
                    let lead = Some(num.leading_coeff());
                    methods::finish_with_zeros(&zeros, &poles, lead, &f, t, opts.method)
                }
                None => residue_zpk(g, &f, t, opts, delay, (nd, dd))?,
            }
        }
        C2dMethod::Matched => methods::matched(&f, dd - nd, t),
        C2dMethod::Tustin => {
            // s = c (z-1)/(z+1): each root r maps to (c + r)/(c - r); zeros at
            // infinity go to z = -1.
            let c = tustin_scale(t, opts.prewarp)?;
            let cc = Complex64::new(c, 0.0);
            let map = |r: &Complex64| (cc + r) / (cc - r);
            let mut zeros: Vec<Complex64> = g.zeros.iter().map(map).collect();
            zeros.extend(std::iter::repeat_n(Complex64::new(-1.0, 0.0), dd - nd));
            let poles: Vec<Complex64> = g.poles.iter().map(map).collect();
            // gain: G(z) at z = 1 equals G(s) at s = 0 only without poles at 0;
            // use the leading coefficients instead: k ∏(c - z_i)/∏(c - p_j) · c^{..}.
            let num_k = g.zeros.iter().fold(Complex64::new(g.gain, 0.0), |a, r| a * (cc - r));
            let gain = g.poles.iter().fold(num_k, |a, r| a / (cc - r));
            Zpk::new(zeros, poles, gain.re)
        }
        C2dMethod::Forward => {
            // (s - r) = ((z - (1 + rT)))/T: roots map to 1 + rT, the gain
            // gains T^(dd - nd).
            let map = |r: &Complex64| 1.0 + r * t;
            let gain = g.gain * t.powi(dd as i32 - nd as i32);
            Zpk::new(g.zeros.iter().map(map).collect(), g.poles.iter().map(map).collect(), gain)
        }
        C2dMethod::Backward => backward_zpk(g, t)?,
    };
    if delay.whole > 0 {
        out.poles.extend(std::iter::repeat_n(Complex64::new(0.0, 0.0), delay.whole));
    }
    Ok(out)
}

/// The backward difference of a factored G(s): `(s - r) = ((1 - rT) z - 1)/(T z)`,
/// so a root `r` maps to `1/(1 - rT)` with the factor `(1 - rT)/T` in the
/// gain, a zero at `s = 1/T` to infinity (the factor `-1/(T z)`), and the
/// `dd - nd` zeros at infinity to `z = 0` (poles at 0 for an improper G(s)).
fn backward_zpk(g: &Zpk, t: f64) -> Result<Zpk, C2dError> {
    let one = Complex64::new(1.0, 0.0);
    let zero = Complex64::new(0.0, 0.0);
    let mut gain = Complex64::new(g.gain, 0.0);
    let (mut zeros, mut poles) = (Vec::new(), Vec::new());
    for r in &g.zeros {
        let c = one - r * t;
        if c == zero {
            gain *= -1.0 / t;
        } else {
            gain *= c / t;
            zeros.push(one / c);
        }
    }
    for r in &g.poles {
        let c = one - r * t;
        if c == zero {
            return Err(C2dError::Unsupported {
                method: C2dMethod::Backward,
                reason: "a pole at s = 1/T maps to z = infinity under the backward difference",
            });
        }
        gain /= c / t;
        poles.push(one / c);
    }
    // Each zero factor carries z^-1 and each pole factor z: the power of z
    // left over is dd - nd.
    let z_power = g.poles.len() as i64 - g.zeros.len() as i64;
    match z_power {
        k if k > 0 => zeros.extend(std::iter::repeat_n(zero, k as usize)),
        k if k < 0 => poles.extend(std::iter::repeat_n(zero, (-k) as usize)),
        _ => {}
    }
    Ok(Zpk::new(zeros, poles, gain.re))
}

/// `c2d_zpk` by residues, with the matrix-exponential numerator where the
/// partial-fraction sum cancels.
fn residue_zpk(
    g: &Zpk,
    f: &FactoredS,
    t: f64,
    opts: &C2dOptions,
    delay: methods::DelaySplit,
    (nd, dd): (usize, usize),
) -> Result<Zpk, C2dError> {
    let mut d = methods::residue_convert_zpk(g.gain, f, t, opts.method, delay.mu);
    if delay.mu.is_none() && d.z_poles == 0 && methods::residue_sum_cancels(f, t) {
        // The numerator from the matrix exponential, as in
        // c2d_zpk_parts (the poles stay the exact images e^{pT}).
        if let Some(num) = factored::expm_numerator(f, t, opts.method, &d.poles, (nd, dd))? {
            d.num = num.map(|c| Complex64::new(*c, 0.0));
        }
    }
    methods::finish_zpk(d, f, t, opts.method)
}

/// Converts a pulse transfer function back to continuous time: the inverse of
/// [`c2d`] for `zoh`, `tustin` (with the same prewarping), `forward` and
/// `backward` ([`d2c_difference`]), the sample period taken from `g`.
///
/// # Errors
/// [`C2dError::NoContinuousEquivalent`] for a discrete pole at 0 or on the
/// negative real axis (zoh) or at -1 (tustin); [`C2dError::Improper`] for a
/// non-causal G(z); [`C2dError::Unsupported`] for the other methods.
///
/// # Examples
/// ```
/// use zplane_tf::c2d::{c2d, d2c, C2dOptions};
/// use zplane_tf::{Tf, S};
/// let g: Tf<S> = Tf::parse("2/(s + 1)", S).unwrap();
/// let back = d2c(&c2d(&g, 0.1, &C2dOptions::default()).unwrap(), &C2dOptions::default()).unwrap();
/// assert!((back.num().coeff(0) - 2.0).abs() < 1e-12 && (back.den().coeff(0) - 1.0).abs() < 1e-12);
/// ```
pub fn d2c(g: &Tf<Z, f64>, opts: &C2dOptions) -> Result<Tf<S, f64>, C2dError> {
    let t = g.sample_period().value();
    let (num, den) = d2c::d2c_parts(g.num(), g.den(), t, opts)?;
    Ok(Tf::try_new(num, den, S)?)
}

/// The numerator and monic denominator (in s) of [`d2c`] from polynomials in z.
///
/// # Errors
/// As [`d2c`].
///
/// # Examples
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::c2d::{d2c_parts, C2dMethod, C2dOptions};
/// // Tustin of 1/s is (T/2)(z + 1)/(z - 1); back to 1/s.
/// let o = C2dOptions { method: C2dMethod::Tustin, ..Default::default() };
/// let (n, d) = d2c_parts(&Poly::from_descending([0.05, 0.05]), &Poly::from_descending([1.0, -1.0]), 0.1, &o).unwrap();
/// assert!((n.coeff(0) - 1.0).abs() < 1e-12 && d.coeff(0).abs() < 1e-12);
/// ```
pub fn d2c_parts(
    num: &Poly<f64>,
    den: &Poly<f64>,
    t: f64,
    opts: &C2dOptions,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    d2c::d2c_parts(num, den, t, opts)
}

/// [`d2c_parts`] of an exact G(z) = `num/den`: for zoh the discrete poles
/// and their multiplicities come from the exact factorization of `den`
/// ([`Poly::exact_roots`](zplane_poly::Poly::exact_roots)), not from the
/// numeric roots of the expanded polynomial, so a product of many rational
/// factors keeps every pole to rounding and `z = 1` is exactly an
/// integrator; tustin is [`d2c_parts`] of the values.
///
/// # Errors
/// As [`d2c`].
///
/// # Accuracy
/// Each continuous pole is `ln(q)/T` of a correctly rounded rational pole
/// `q` (relative error about `ε / |ln q|`), or of a numeric root of an exact
/// factor; the numerator solves the square system of [`d2c`].
///
/// # Examples
/// `(1 - e^{-1/10})/(z - e^{-1/10})` rounded to `0.0951626/(z - 0.904837)`:
/// back to about `1/(s + 1)`.
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_tf::c2d::{C2dOptions, d2c_exact_parts};
/// let num: Poly<Q> = "0.0951626".parse().unwrap();
/// let den: Poly<Q> = "z - 0.904837".parse().unwrap();
/// let t = Q::new(1.into(), 10.into());
/// let (n, d) = d2c_exact_parts(&num, &den, &t, &C2dOptions::default()).unwrap();
/// assert!((d.coeff(0) - 1.0).abs() < 1e-5 && (n.coeff(0) - 1.0).abs() < 1e-5);
/// ```
pub fn d2c_exact_parts(
    num: &Poly<zplane_poly::Q>,
    den: &Poly<zplane_poly::Q>,
    t: &zplane_poly::Q,
    opts: &C2dOptions,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    d2c::d2c_exact_parts(num, den, t, opts)
}
