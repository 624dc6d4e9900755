//! Frequency response: `G(e^{jωT})` of a z-domain function up to the Nyquist
//! frequency `π/T`, `G(jω)` of an s- or w-plane one; Bode data, gain and
//! phase margins with their crossover frequencies, the -3 dB bandwidth and
//! Nyquist data.
//!
//! Evaluation converts the coefficients to `f64` once and runs over the grid
//! in blocks of points without allocation: on the unit circle Clenshaw's
//! recurrence (Reinsch's stable form, three real operations per coefficient),
//! on the imaginary axis complex Horner; grids of 16384 points or more are
//! split over two threads. On a uniform grid ([`freq_response_uniform`])
//! the points `e^{jωT}` come from a rotation table instead of a sine and a
//! cosine each. [`FreqEval::at`] (one point) is plain complex Horner. The
//! w-plane of the Tustin map `w = (2/T)(z - 1)/(z + 1)` sends `z = e^{jωT}`
//! to `w = jv` with the warped frequency `v = (2/T) tan(ωT/2)`, so
//! `G_w(jv) = G(e^{jωT})` point by point ([`warp`](crate::warp)).
//!
//! Margins (the command line's `bode` rules, [`margins`]): the gain margin
//! `-20 log10 |G|` is read where `G` is real and negative (the phase
//! crosses -180°), the ends of the axis included (`ω = 0`, and `π/T` for z),
//! the phase margin `180° + ∠G` where `|G| = 1`; with several crossings the
//! smallest margin in absolute value is reported (as python-control and
//! MATLAB do), and `None` where there is no crossing. The crossings are the
//! real roots of exact polynomials on the frequency axis (the `axis`
//! module: `z = e^{jωT}` is `w = j tan(ωT/2)` under `z = (1 + w)/(1 - w)`,
//! so s and z are one problem), isolated exactly and refined to about
//! `2^-60`: no grid is involved, so none is missed and none is an artefact.
//! [`bandwidth`] is the peers' -3 dB bandwidth, [`bandwidth_half_power`]
//! the `1/√2` one.
//!
//! Phase branch ([`bode`]): the unwrapped phase is the continuous phase of
//! the factors (`axis` module): it starts on the low-frequency asymptote's
//! branch, -90° per integrator (`s = 0`, `z = 1`), -180° per
//! right-half-plane pole (outside the unit circle for z) and +180° per such
//! zero, -180° for a negative gain ratio, so `1/s^3` starts at -270° and
//! `1/(s - 1)^2` runs from -360° to -180°. python-control's `bode` puts the
//! phase at the first grid frequency in (-360°, 0°] and unwraps along the
//! grid; the two agree whenever the continuous phase starts in that range
//! (all the systems of `benches/peers/margins_peers.py`), and differ by a
//! multiple of 360° otherwise (`s`: +90° here, -270° there; `1/s^4`: -360°
//! here, 0° there). The branch of each point comes from the factors, not
//! from its neighbours, so it does not depend on the grid.

use std::f64::consts::PI;

use num_complex::Complex64;
use zplane_poly::{FieldCoeff, ToComplex};

use num_traits::{One, Signed, Zero};
use zplane_poly::Q;
use zplane_poly::coeff::q_to_f64;

use super::axis::Axis;
use crate::domain::Domain;
use crate::error::TfError;
use crate::tf::Tf;

/// A transfer function's coefficients as `f64`, ready for fast evaluation.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::FreqEval, Tf, S};
/// // 1/(s + 1) at ω = 1: 1/(1 + j) = 0.5 - 0.5j.
/// let f = FreqEval::new(&Tf::<S, f64>::parse("1/(s + 1)", S)?)?;
/// let h = f.at(1.0);
/// assert!((h.re - 0.5).abs() < 1e-15 && (h.im + 0.5).abs() < 1e-15);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone)]
pub struct FreqEval {
    num: Vec<f64>,
    den: Vec<f64>,
    /// `Some(T)` for the z-plane (evaluate at `e^{jωT}`), `None` for `jω`.
    period: Option<f64>,
}

fn horner(c: &[f64], x: Complex64) -> Complex64 {
    let (mut re, mut im) = (0.0, 0.0);
    for &a in c.iter().rev() {
        let r = re * x.re - im * x.im + a;
        im = re * x.im + im * x.re;
        re = r;
    }
    Complex64::new(re, im)
}

impl FreqEval {
    /// Prepares `g` for evaluation on the frequency axis of its domain.
    ///
    /// # Errors
    /// [`TfError::Invalid`] for a z-domain function without a sample period
    /// (cannot happen for `Tf<Z>`) or non-real coefficients.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::FreqEval, Tf, Z};
    /// let g = Tf::<Z, f64>::parse("0.5/(z - 0.5)", Z::new(0.1))?;
    /// let f = FreqEval::new(&g)?;
    /// assert_eq!(f.period(), Some(0.1));
    /// // DC gain G(1) = 0.5/0.5 = 1.
    /// assert!((f.at(0.0).re - 1.0).abs() < 1e-15);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn new<D: Domain, C: FieldCoeff + ToComplex>(g: &Tf<D, C>) -> Result<Self, TfError> {
        let period = if D::DC_AT_ONE {
            Some(g.period().ok_or(TfError::NoSamplePeriod)?.value())
        } else {
            None
        };
        let real = |p: &zplane_poly::Poly<C>| -> Result<Vec<f64>, TfError> {
            p.coeffs()
                .iter()
                .map(|a| {
                    let c = a.to_complex();
                    if c.im == 0.0 {
                        Ok(c.re)
                    } else {
                        Err(TfError::Invalid {
                            message: "frequency response needs real coefficients".into(),
                        })
                    }
                })
                .collect()
        };
        Ok(FreqEval { num: real(g.num())?, den: real(g.den())?, period })
    }

    /// The point of the complex plane for the frequency `ω` (rad/s).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::FreqEval, Tf, S, Z};
    /// use std::f64::consts::PI;
    /// // z-plane: e^{jωT}; at ω = π/T (Nyquist) that is -1. s-plane: jω.
    /// let z = FreqEval::new(&Tf::<Z, f64>::parse("1/z", Z::new(0.5))?)?;
    /// let p = z.point(PI / 0.5);
    /// assert!((p.re + 1.0).abs() < 1e-15 && p.im.abs() < 1e-15);
    /// let s = FreqEval::new(&Tf::<S, f64>::parse("1/s", S)?)?;
    /// assert_eq!(s.point(3.0), num_complex::Complex64::new(0.0, 3.0));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn point(&self, omega: f64) -> Complex64 {
        match self.period {
            Some(t) => Complex64::from_polar(1.0, omega * t),
            None => Complex64::new(0.0, omega),
        }
    }

    /// `G` at the frequency `ω` (rad/s).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::FreqEval, Tf, S};
    /// // 2/(s^2 + 1) at ω = 2: 2/(1 - 4) = -2/3.
    /// let f = FreqEval::new(&Tf::<S, f64>::parse("2/(s^2 + 1)", S)?)?;
    /// assert!((f.at(2.0).re + 2.0 / 3.0).abs() < 1e-15 && f.at(2.0).im == 0.0);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn at(&self, omega: f64) -> Complex64 {
        let x = self.point(omega);
        horner(&self.num, x) / horner(&self.den, x)
    }

    /// `G` over a grid of frequencies, written into `out` (the shorter length
    /// wins). Blocks of points share one pass of Horner's rule, and grids of
    /// 16384 points or more are split over two threads.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::FreqEval, Tf, S};
    /// use num_complex::Complex64;
    /// // |1/(jω + 1)| = 1/sqrt(1 + ω^2).
    /// let f = FreqEval::new(&Tf::<S, f64>::parse("1/(s + 1)", S)?)?;
    /// let w = [0.0, 1.0, 3.0];
    /// let mut h = [Complex64::new(0.0, 0.0); 3];
    /// f.eval_into(&w, &mut h);
    /// for (x, v) in w.iter().zip(&h) {
    ///     assert!((v.norm() - 1.0 / (1.0 + x * x).sqrt()).abs() < 1e-15);
    /// }
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn eval_into(&self, omega: &[f64], out: &mut [Complex64]) {
        super::freq_fast::eval(self, omega, out);
    }

    /// `G` on the uniform grid `ω_k = ω_0 + k Δω`, `k = 0..out.len()`, written
    /// into `out`. On the unit circle the points come from the rotation
    /// `z_{k+1} = z_k e^{jΔωT}`, restarted from a direct `e^{jω_kT}` every 64
    /// points (relative error of order `1e-14` against [`at`](Self::at)).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::freq::FreqEval, Tf, Z};
    /// use num_complex::Complex64;
    /// let g = Tf::<Z, f64>::parse("0.1903/(z - 0.9048)", Z::new(0.1))?;
    /// let f = FreqEval::new(&g)?;
    /// let mut h = vec![Complex64::new(0.0, 0.0); 1000];
    /// f.eval_uniform(0.0, 0.03, &mut h);
    /// assert!((h[999] - f.at(999.0 * 0.03)).norm() < 1e-13 * h[999].norm());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn eval_uniform(&self, w0: f64, dw: f64, out: &mut [Complex64]) {
        super::freq_fast::eval_uniform(self, w0, dw, out);
    }

    /// The numerator and denominator coefficients, ascending.
    pub(crate) fn coeffs(&self) -> (&[f64], &[f64]) {
        (&self.num, &self.den)
    }

    /// The sample period of a z-domain function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::FreqEval, Tf, S, Z};
    /// assert_eq!(FreqEval::new(&Tf::<Z, f64>::parse("1/z", Z::new(0.2))?)?.period(), Some(0.2));
    /// assert_eq!(FreqEval::new(&Tf::<S, f64>::parse("1/s", S)?)?.period(), None);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn period(&self) -> Option<f64> {
        self.period
    }
}

/// The frequency response over a grid of frequencies in rad/s:
/// `G(e^{jωT})` for `Tf<Z>`, `G(jω)` for `Tf<S>` and `Tf<W>`.
///
/// # Errors
/// As [`FreqEval::new`].
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::freq::freq_response, Tf, Z};
/// use num_complex::Complex64;
/// let g = Tf::<Z, f64>::parse("0.1903/(z - 0.9048)", Z::new(0.1))?;
/// let w = [0.0, 5.0];
/// let h = freq_response(&g, &w)?;
/// let z = Complex64::from_polar(1.0, 5.0 * 0.1);
/// assert!((h[1] - g.eval_complex(z)).norm() < 1e-15);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn freq_response<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    omega: &[f64],
) -> Result<Vec<Complex64>, TfError> {
    let f = FreqEval::new(g)?;
    let mut out = vec![Complex64::new(0.0, 0.0); omega.len()];
    f.eval_into(omega, &mut out);
    Ok(out)
}

/// The frequency response on `n` equally spaced frequencies from `ω_0` in
/// steps of `Δω` (rad/s): `G(e^{j(ω_0 + kΔω)T})` for `Tf<Z>`, `G(j(ω_0 + kΔω))`
/// otherwise. Faster than [`freq_response`] on the same grid (see
/// [`FreqEval::eval_uniform`]); `scipy.signal.freqz(b, a, n)` is
/// `ω_0 = 0`, `Δω = π/(nT)`.
///
/// # Errors
/// As [`FreqEval::new`].
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::freq::freq_response_uniform, Tf, Z};
/// let g = Tf::<Z, f64>::parse("(z + 1)/(2z)", Z::new(1.0))?;
/// let n = 4;
/// let h = freq_response_uniform(&g, 0.0, std::f64::consts::PI / n as f64, n)?;
/// assert!((h[0].re - 1.0).abs() < 1e-15); // G(1) = 1
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn freq_response_uniform<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    w0: f64,
    dw: f64,
    n: usize,
) -> Result<Vec<Complex64>, TfError> {
    let f = FreqEval::new(g)?;
    let mut out = vec![Complex64::new(0.0, 0.0); n];
    f.eval_uniform(w0, dw, &mut out);
    Ok(out)
}

/// `n` frequencies spaced logarithmically from `lo` to `hi` (both included).
///
/// # Examples
/// ```
/// use zplane_tf::analysis::log_grid;
/// // Three points from 1 to 100: one decade apart.
/// let w = log_grid(1.0, 100.0, 3);
/// assert_eq!(w.len(), 3);
/// for (got, want) in w.iter().zip([1.0, 10.0, 100.0]) {
///     assert!((got - want).abs() < 1e-14 * want);
/// }
/// assert!(log_grid(1.0, 10.0, 0).is_empty());
/// ```
#[must_use]
pub fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![lo],
        _ => {
            let (a, b) = (lo.ln(), hi.ln());
            (0..n).map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp()).collect()
        }
    }
}

/// The Nyquist frequency `π/T` in rad/s.
///
/// # Examples
/// ```
/// use zplane_tf::analysis::freq::nyquist_frequency;
/// // T = 0.1 s: π/T = 31.4159… rad/s.
/// assert_eq!(nyquist_frequency(0.1), std::f64::consts::PI / 0.1);
/// ```
#[must_use]
pub fn nyquist_frequency(t: f64) -> f64 {
    PI / t
}

/// The w-plane frequencies `v = (2/T) tan(ωT/2)` of a grid of `ω` below `π/T`.
///
/// # Examples
/// ```
/// use zplane_tf::analysis::freq::warped;
/// // (2/T) tan(ωT/2) with T = 0.1: ω = 10 gives 20 tan(0.5) = 10.9260…
/// let v = warped(&[0.0, 10.0], 0.1);
/// assert_eq!(v[0], 0.0);
/// assert!((v[1] - 20.0 * 0.5f64.tan()).abs() < 1e-12);
/// ```
#[must_use]
pub fn warped(omega: &[f64], t: f64) -> Vec<f64> {
    omega.iter().map(|&w| crate::warp(w, t)).collect()
}

/// Bode data: frequencies (rad/s), magnitude (dB) and unwrapped phase (degrees).
///
/// # Examples
/// `1/(s + 1)` at its corner `ω = 1`: `|G| = 1/√2` (-3.0103 dB), `∠G = -45°`
/// (by hand).
/// ```
/// use zplane_tf::{analysis::bode, Tf, S};
/// let b = bode(&Tf::<S, f64>::parse("1/(s + 1)", S)?, &[1.0])?;
/// assert_eq!(b.freq, [1.0]);
/// assert!((b.mag_db[0] + 10.0 * 2f64.log10()).abs() < 1e-12);
/// assert!((b.phase_deg[0] + 45.0).abs() < 1e-12);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Bode {
    /// Frequencies, rad/s.
    pub freq: Vec<f64>,
    /// `20 log10 |G|`, dB.
    pub mag_db: Vec<f64>,
    /// `∠G`, degrees, the continuous phase (see the module docs: on the
    /// low-frequency asymptote's branch at `ω → 0`).
    pub phase_deg: Vec<f64>,
}

/// Bode data over a grid of frequencies.
///
/// # Errors
/// As [`FreqEval::new`].
///
/// # Examples
/// Example 4.7.1 (golden `002.4.7.1.Gz`): the DC gain of `G(z)` is 2, i.e. 6.02 dB.
/// ```
/// use zplane_tf::{analysis::freq::bode, Tf, Z};
/// use zplane_poly::Poly;
/// let e = (-0.1f64).exp();
/// let g = Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.1));
/// let b = bode(&g, &[1e-6, 31.4])?;
/// assert!((b.mag_db[0] - 20.0 * 2f64.log10()).abs() < 1e-9);
/// assert!(b.phase_deg[1] < -170.0);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn bode<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    omega: &[f64],
) -> Result<Bode, TfError> {
    let h = freq_response(g, omega)?;
    let mag_db = h.iter().map(|v| 20.0 * v.norm().log10()).collect();
    let reference = Axis::new(g)?.phase_reference(g)?;
    let mut phase_deg = Vec::with_capacity(h.len());
    let mut prev: Option<f64> = None;
    for (v, &w) in h.iter().zip(omega) {
        let mut p = v.arg().to_degrees();
        // The branch nearest the continuous phase of the factors; beyond the
        // Nyquist frequency of a z-domain function, the one nearest the
        // previous point.
        match (reference.at(w), prev) {
            (Some(r), _) if r.is_finite() && p.is_finite() => {
                p += 360.0 * ((r - p) / 360.0).round();
            }
            (_, Some(q)) => p += 360.0 * ((q - p) / 360.0).round(),
            _ => {}
        }
        phase_deg.push(p);
        prev = Some(p);
    }
    Ok(Bode { freq: omega.to_vec(), mag_db, phase_deg })
}

/// Options of [`margins`] and [`bandwidth`]: an optional window of the
/// frequency axis. The whole axis is searched by default, exactly (see the
/// module docs); a window only drops the crossings outside it.
///
/// # Examples
/// `2/(s - 1)` crosses -180° at `ω = 0` and 0 dB at `ω = √3` (by hand, see
/// [`margins`]); a window from 2 rad/s holds neither.
/// ```
/// use zplane_tf::{analysis::{margins, MarginOptions}, Tf, S};
/// let g = Tf::<S, f64>::parse("2/(s - 1)", S)?;
/// let m = margins(&g, MarginOptions { lo: Some(2.0), hi: None })?;
/// assert_eq!((m.phase_crossover, m.gain_crossover), (None, None));
/// let m = margins(&g, MarginOptions { lo: Some(1.0), hi: Some(2.0) })?;
/// assert!((m.gain_crossover.unwrap() - 3f64.sqrt()).abs() < 1e-15);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MarginOptions {
    /// Lowest frequency reported, rad/s; `None`: from `ω = 0`.
    pub lo: Option<f64>,
    /// Highest frequency reported; `None`: up to the Nyquist frequency
    /// (z-plane) or without bound.
    pub hi: Option<f64>,
}

impl MarginOptions {
    fn contains(&self, w: f64) -> bool {
        self.lo.is_none_or(|lo| w >= lo) && self.hi.is_none_or(|hi| w <= hi)
    }
}

/// Gain and phase margins with their crossover frequencies.
///
/// # Examples
/// Example 4.7.1, `G(z) = 2(1 - e)/(z - e)`, `e = e^{-0.1}`, `T = 0.1`. By
/// hand: the phase reaches -180° at the Nyquist frequency `π/T`, where
/// `|G(-1)| = 2(1 - e)/(1 + e)`; `|G| = 1` where
/// `|e^{jωT} - e| = 2(1 - e)`, i.e. `cos ωT = (1 + e^2 - 4(1 - e)^2)/(2e)`,
/// and there `∠G = -atan2(sin ωT, cos ωT - e)`.
/// ```
/// use zplane_tf::{analysis::{margins, MarginOptions}, Tf, Z};
/// use zplane_poly::Poly;
/// let e = (-0.1f64).exp();
/// let g = Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.1));
/// let m = margins(&g, MarginOptions::default())?;
/// let gm = -20.0 * (2.0 * (1.0 - e) / (1.0 + e)).log10();
/// assert!((m.gain_margin_db.unwrap() - gm).abs() < 1e-9); // 20.0069 dB
/// let c = (1.0 + e * e - 4.0 * (1.0 - e).powi(2)) / (2.0 * e);
/// let wt = c.acos();
/// assert!((m.gain_crossover.unwrap() - wt / 0.1).abs() < 1e-9); // 1.7355 rad/s
/// let pm = 180.0 - wt.sin().atan2(c - e).to_degrees();
/// assert!((m.phase_margin_deg.unwrap() - pm).abs() < 1e-9); // 114.88°
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Margins {
    /// `-20 log10 |G|` at the phase crossover, dB.
    pub gain_margin_db: Option<f64>,
    /// The frequency where `G` is real and negative (the phase is -180°
    /// modulo 360°), rad/s; `0` and `π/T` (z) are possible.
    pub phase_crossover: Option<f64>,
    /// `180° + ∠G` at the gain crossover, degrees in (-180°, 180°].
    pub phase_margin_deg: Option<f64>,
    /// The frequency where `|G| = 1`, rad/s, in `0 < ω` (`< π/T` for z).
    pub gain_crossover: Option<f64>,
    /// `G` is real at every frequency (the phase is constant between the
    /// jumps at zeros and poles on the axis, such as `s^2/10` or a
    /// constant): no phase crossover is reported.
    pub real_on_axis: bool,
    /// `|G| = 1` at every frequency (a constant ±1, an all-pass such as
    /// `(1 - s)/(1 + s)` or `1/z`): no gain crossover is reported.
    pub unit_gain: bool,
}

/// The phase margin `180° + ∠G` in (-180°, 180°].
fn phase_margin(h: Complex64) -> f64 {
    let p = 180.0 + h.arg().to_degrees();
    if p > 180.0 { p - 360.0 } else { p }
}

/// Gain and phase margins of the loop `G` (for the negative feedback
/// `G/(1 + G)`), over the whole frequency axis and exactly located.
///
/// Phase crossovers are the frequencies where `G` is finite, non-zero, real
/// and negative, both ends of the axis included: `ω = 0` (a negative DC
/// gain, as in python-control's margin test `example21`) and, for z, the
/// Nyquist frequency `π/T` (`G(-1) < 0`); `ω → ∞` of an s-domain function is
/// not one (as in python-control). Gain crossovers are the frequencies
/// `0 < ω` (`< π/T` for z) where `|G| = 1`, also excluded at the ends as
/// python-control does (a loop with `G(0) = -1` has its 0 dB gain margin
/// there instead). Touching points (`|G|` reaching 1, or `G` reaching the
/// negative real axis, without crossing) count: the equation holds there.
/// With several crossings the smallest margin in absolute value is
/// reported, as python-control and MATLAB do. Each crossing is a root of an
/// exact polynomial (see the module docs), located to about `2^-60`
/// relative; the margins are evaluated there in `f64`.
///
/// # Errors
/// As [`FreqEval::new`], the root finder's, and [`TfError::Invalid`] for a
/// function of order above 64 (crossing equations of degree above 128,
/// whose exact solution would take minutes).
///
/// # Examples
/// Example 4.6.2 at `K = 1`: the phase of `K z/((z - 1)(z - 0.368))` reaches
/// -180° at the Nyquist frequency, where `|G| = 1/2.736` (golden
/// `002.4.6.2.crossing`: the critical gain `2.736` is the gain margin).
/// ```
/// use zplane_tf::{analysis::freq::{margins, MarginOptions}, Tf, Z};
/// let g = Tf::<Z, f64>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5))?;
/// let m = margins(&g, MarginOptions::default())?;
/// assert!((m.gain_margin_db.unwrap() - 20.0 * 2.736f64.log10()).abs() < 1e-9);
/// assert!((m.phase_crossover.unwrap() - std::f64::consts::PI / 0.5).abs() < 1e-9);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
/// A negative DC gain is a phase crossover at `ω = 0`: `2/(s - 1)` has
/// `G(0) = -2`, a gain margin of `1/2` (-6.02 dB), and `|G| = 1` at
/// `ω = √3` where `∠G = -120°` (by hand).
/// ```
/// use zplane_tf::{analysis::freq::{margins, MarginOptions}, Tf, S};
/// let m = margins(&Tf::<S, f64>::parse("2/(s - 1)", S)?, MarginOptions::default())?;
/// assert_eq!(m.phase_crossover, Some(0.0));
/// assert!((m.gain_margin_db.unwrap() + 20.0 * 2f64.log10()).abs() < 1e-12);
/// assert!((m.gain_crossover.unwrap() - 3f64.sqrt()).abs() < 1e-15);
/// assert!((m.phase_margin_deg.unwrap() - 60.0).abs() < 1e-12);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn margins<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    opts: MarginOptions,
) -> Result<Margins, TfError> {
    let f = FreqEval::new(g)?;
    let ax = Axis::new(g)?;
    ax.check_solvable()?;
    let none = Margins::default();
    if ax.is_zero() {
        return Ok(none);
    }
    let real = ax.real_poly();
    let real_on_axis = real.is_zero();
    // (frequency, G there): G real, finite, negative.
    let mut phase_x: Vec<(f64, f64)> = Vec::new();
    if !real_on_axis {
        for (x, _) in Axis::nonneg_roots(&real) {
            let v = if x == 0.0 {
                ax.at_zero().map(|q| q_to_f64(&q))
            } else {
                Some(f.at(ax.omega(x)).re)
            };
            if let Some(v) = v.filter(|v| *v < 0.0 && v.is_finite()) {
                phase_x.push((ax.omega(x), v));
            }
        }
        if let Some(t) = ax.period() {
            // The Nyquist end x = ∞, where G(-1) is real.
            if let Some(v) = ax.at_infinity().filter(|q| q.is_negative()) {
                phase_x.push((PI / t, q_to_f64(&v)));
            }
        }
    }
    let gm = phase_x
        .iter()
        .filter(|(w, _)| opts.contains(*w))
        .map(|&(w, v)| (w, -20.0 * v.abs().log10() + 0.0)) // + 0.0: no -0 dB
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    let unit = ax.level_poly(&Q::one());
    let unit_gain = unit.is_zero();
    // A float function whose |G| is 1 at an end up to rounding crosses 1
    // within that rounding (0.1/(z - 0.9) in doubles has |G(1)| = 1 + 2e-16
    // and |G| = 1 at ω = 2.5e-8): such a crossing is the end's, and ends are
    // not gain crossovers. It is told from a genuine one exactly: between
    // the end and the crossing |G| stays in the rounding band
    // 1 ± 64ε, i.e. neither band edge is crossed there (-1.25/(z^2 - 2.4z +
    // 2.65) has G(1) = -1 exactly in doubles and a genuine crossover at
    // ω = 8.5948, with |G| down to 0.98 between them).
    let near_one = |q: Option<Q>| {
        !C::EXACT
            && !unit_gain
            && q.is_some_and(|q| (q_to_f64(&q).abs() - 1.0).abs() <= 64.0 * f64::EPSILON)
    };
    // Whether |G| is 1 up to rounding at x = 0 and at x = ∞ (z only).
    let end_at_one = [near_one(ax.at_zero()), ax.period().is_some() && near_one(ax.at_infinity())];
    // The axis points where |G| leaves the band (both edges' crossings).
    let band_edges: Vec<f64> = if end_at_one.contains(&true) {
        let d = Q::from_float(64.0 * f64::EPSILON).unwrap_or_else(Q::zero);
        let (lo, hi) = (Q::one() - &d, Q::one() + &d);
        [&lo * &lo, &hi * &hi]
            .iter()
            .flat_map(|l| Axis::nonneg_roots(&ax.level_poly(l)))
            .map(|(x, _)| x)
            .collect()
    } else {
        Vec::new()
    };
    let rounding_end = |x: f64| {
        (end_at_one[0] && !band_edges.iter().any(|&e| e > 0.0 && e <= x))
            || (end_at_one[1] && !band_edges.iter().any(|&e| e >= x))
    };
    let pm = Axis::nonneg_roots(&unit)
        .into_iter()
        .filter(|(x, _)| *x > 0.0 && !rounding_end(*x))
        .map(|(x, _)| ax.omega(x))
        .filter(|w| opts.contains(*w))
        .map(|w| (w, phase_margin(f.at(w))))
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    Ok(Margins {
        gain_margin_db: gm.map(|x| x.1),
        phase_crossover: gm.map(|x| x.0),
        phase_margin_deg: pm.map(|x| x.1),
        gain_crossover: pm.map(|x| x.0),
        real_on_axis,
        unit_gain,
    })
}

/// The first frequency `ω > 0` where `|G|² = level |G(0)|²` and `|G|`
/// falls below it (a root of odd multiplicity), exactly located.
fn first_drop<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    opts: MarginOptions,
    ratio: &Q,
) -> Result<Option<f64>, TfError> {
    let ax = Axis::new(g)?;
    ax.check_solvable()?;
    let Some(dc) = ax.at_zero().filter(|q| !q.is_zero()) else {
        return Ok(None);
    };
    let level = &dc * &dc * ratio;
    Ok(Axis::nonneg_roots(&ax.level_poly(&level))
        .into_iter()
        .filter(|&(x, m)| x > 0.0 && m % 2 == 1)
        .map(|(x, _)| ax.omega(x))
        .find(|w| opts.contains(*w)))
}

/// The bandwidth as MATLAB's `bandwidth` and python-control's `bandwidth`
/// define it: the first frequency where `|G|` drops 3 dB, exactly, below
/// its DC value `|G(0)|` (`G(1)` in the z-plane), i.e. to
/// `10^(-3/20) = 0.70795` of it; `None` when the DC gain is infinite or
/// zero, or the magnitude never falls that far (python-control gives `nan`
/// and `inf` there). The level `10^(-0.3)` is the nearest double; the
/// crossing is a root of an exact polynomial (see the module docs).
/// [`bandwidth_half_power`] is the `1/√2` (-3.0103 dB) variant.
///
/// # Errors
/// As [`margins`].
///
/// # Examples
/// python-control's `bandwidth` of `0.1/(s + 0.1)` is `0.0997628`: `|G| = 10^(-3/20)`
/// where `ω = 0.1 sqrt(10^(0.3) - 1)` (by hand).
/// ```
/// use zplane_tf::{analysis::freq::{bandwidth, MarginOptions}, Tf, S};
/// let g = Tf::<S, f64>::parse("0.1/(s + 0.1)", S)?;
/// let bw = bandwidth(&g, MarginOptions::default())?.unwrap();
/// assert!((bw - 0.1 * (10f64.powf(0.3) - 1.0).sqrt()).abs() < 1e-15);
/// assert!((bw - 0.0997628).abs() < 1e-7);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn bandwidth<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    opts: MarginOptions,
) -> Result<Option<f64>, TfError> {
    let ratio = Q::from_float(10f64.powf(-0.3)).unwrap_or_else(Q::one);
    first_drop(g, opts, &ratio)
}

/// The half-power bandwidth: the first frequency where `|G|` falls to
/// `|G(0)|/√2` (-3.0103 dB; `G(1)` in the z-plane), the corner `a` of
/// `a/(s + a)` exactly; `None` as for [`bandwidth`]. The level `1/2` of
/// `|G|²/|G(0)|²` is exact, so for exact input the frequency is the root of
/// an exact polynomial, rounded.
///
/// # Errors
/// As [`margins`].
///
/// # Examples
/// The exam's closed loop `G_dr(z) = (1 - a)/(z - a)`, `a = e^{-BW T}`,
/// `BW = 200π rad/s`, `T = 0.2 ms` (golden `001.P1.bandwidth`: 629.1470017 rad/s;
/// the seed's "628 rad/s, about 100 Hz").
/// ```
/// use zplane_tf::{analysis::freq::{bandwidth_half_power, MarginOptions}, Tf, Z};
/// use zplane_poly::Poly;
/// let a = (-628.3185307f64 * 0.0002).exp();
/// let g = Tf::new(Poly::constant(1.0 - a), Poly::from_descending([1.0, -a]), Z::new(0.0002));
/// let bw = bandwidth_half_power(&g, MarginOptions::default())?.unwrap();
/// assert!((bw / 629.1470017 - 1.0).abs() < 1e-6);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn bandwidth_half_power<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    opts: MarginOptions,
) -> Result<Option<f64>, TfError> {
    first_drop(g, opts, &Q::new(1.into(), 2.into()))
}
