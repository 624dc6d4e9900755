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
//! Margins (the command line's `bode` rules): the gain margin
//! `-20 log10 |G|` is read where the phase crosses -180° (`G` real and
//! negative), the phase margin `180° + ∠G` where `|G| = 1`; with several
//! crossings the smallest margin in absolute value is reported (as
//! python-control does), and `None` where there is no crossing. Crossings are
//! bracketed on a logarithmic grid of [`MarginOptions::points`] frequencies
//! and refined by bisection to machine precision; two crossings closer than
//! the grid spacing can be missed.

use std::f64::consts::PI;

use num_complex::Complex64;
use zplane_poly::{FieldCoeff, ToComplex};

use crate::domain::Domain;
use crate::error::TfError;
use crate::tf::Tf;

/// A transfer function's coefficients as `f64`, ready for fast evaluation.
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
    #[must_use]
    pub fn point(&self, omega: f64) -> Complex64 {
        match self.period {
            Some(t) => Complex64::from_polar(1.0, omega * t),
            None => Complex64::new(0.0, omega),
        }
    }

    /// `G` at the frequency `ω` (rad/s).
    #[must_use]
    pub fn at(&self, omega: f64) -> Complex64 {
        let x = self.point(omega);
        horner(&self.num, x) / horner(&self.den, x)
    }

    /// `G` over a grid of frequencies, written into `out` (the shorter length
    /// wins). Blocks of points share one pass of Horner's rule, and grids of
    /// 16384 points or more are split over two threads.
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
#[must_use]
pub fn nyquist_frequency(t: f64) -> f64 {
    PI / t
}

/// The w-plane frequencies `v = (2/T) tan(ωT/2)` of a grid of `ω` below `π/T`.
#[must_use]
pub fn warped(omega: &[f64], t: f64) -> Vec<f64> {
    omega.iter().map(|&w| crate::warp(w, t)).collect()
}

/// Bode data: frequencies (rad/s), magnitude (dB) and unwrapped phase (degrees).
#[derive(Debug, Clone, PartialEq)]
pub struct Bode {
    /// Frequencies, rad/s.
    pub freq: Vec<f64>,
    /// `20 log10 |G|`, dB.
    pub mag_db: Vec<f64>,
    /// `∠G`, degrees, unwrapped along the grid (starting in (-180°, 180°]).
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
    let mut phase_deg = Vec::with_capacity(h.len());
    let mut prev: Option<f64> = None;
    for v in &h {
        let mut p = v.arg().to_degrees();
        if let Some(q) = prev {
            p += 360.0 * ((q - p) / 360.0).round();
        }
        phase_deg.push(p);
        prev = Some(p);
    }
    Ok(Bode { freq: omega.to_vec(), mag_db, phase_deg })
}

/// Options of [`margins`] and [`bandwidth`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarginOptions {
    /// Grid points used to bracket crossings.
    pub points: usize,
    /// Lowest frequency searched, rad/s; `None`: `1e-5` times the Nyquist
    /// frequency (z-plane) or times the smallest non-zero pole or zero modulus.
    pub lo: Option<f64>,
    /// Highest frequency searched; `None`: the Nyquist frequency (z-plane), or
    /// `1e5` times the largest pole or zero modulus.
    pub hi: Option<f64>,
}

impl Default for MarginOptions {
    fn default() -> Self {
        MarginOptions { points: 4000, lo: None, hi: None }
    }
}

/// Gain and phase margins with their crossover frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct Margins {
    /// `-20 log10 |G|` at the phase crossover, dB.
    pub gain_margin_db: Option<f64>,
    /// The frequency where the phase crosses -180°, rad/s.
    pub phase_crossover: Option<f64>,
    /// `180° + ∠G` at the gain crossover, degrees in (-180°, 180°].
    pub phase_margin_deg: Option<f64>,
    /// The frequency where `|G| = 1`, rad/s.
    pub gain_crossover: Option<f64>,
}

fn search_range<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    f: &FreqEval,
    opts: &MarginOptions,
) -> Result<(f64, f64), TfError> {
    if let Some(t) = f.period() {
        let hi = opts.hi.unwrap_or(PI / t);
        return Ok((opts.lo.unwrap_or(hi * 1e-5), hi));
    }
    let mut mods: Vec<f64> =
        g.poles()?.iter().chain(g.zeros()?.iter()).map(|r| r.value.norm()).collect();
    mods.retain(|m| *m > 0.0);
    let mn = mods.iter().copied().fold(f64::INFINITY, f64::min);
    let mx = mods.iter().copied().fold(0.0, f64::max);
    let (mn, mx) = if mods.is_empty() { (1.0, 1.0) } else { (mn, mx) };
    Ok((opts.lo.unwrap_or(mn * 1e-5), opts.hi.unwrap_or(mx * 1e5)))
}

fn bisect(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let fa0 = f(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if (f(m) > 0.0) == (fa0 > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The roots of `h(ω)` bracketed on the grid (sign changes, exact zeros), refined.
fn crossings(grid: &[f64], h: impl Fn(f64) -> f64) -> Vec<f64> {
    let mut out = Vec::new();
    let vals: Vec<f64> = grid.iter().map(|&w| h(w)).collect();
    for i in 0..grid.len() {
        if vals[i] == 0.0 {
            out.push(grid[i]);
        } else if i + 1 < grid.len() && vals[i + 1] != 0.0 && (vals[i] > 0.0) != (vals[i + 1] > 0.0)
        {
            out.push(bisect(grid[i], grid[i + 1], &h));
        }
    }
    out
}

/// Gain and phase margins of the loop `G` (for the negative feedback `G/(1 + G)`).
///
/// # Errors
/// As [`FreqEval::new`], and the root finder's for s- and w-plane input.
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
pub fn margins<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    opts: MarginOptions,
) -> Result<Margins, TfError> {
    let f = FreqEval::new(g)?;
    let (lo, hi) = search_range(g, &f, &opts)?;
    let grid = log_grid(lo, hi, opts.points.max(2));
    let im = |w: f64| f.at(w).im;
    let mut phase_x: Vec<f64> =
        crossings(&grid, im).into_iter().filter(|&w| f.at(w).re < 0.0).collect();
    // At the Nyquist frequency G(-1) is real: a negative value is a crossing
    // that the sign test above may see only as an endpoint.
    if f.period().is_some() && opts.hi.is_none() {
        let v = f.at(hi);
        if v.re < 0.0 && !phase_x.iter().any(|&w| (w - hi).abs() <= 1e-9 * hi) {
            phase_x.push(hi);
        }
    }
    let gain_x = crossings(&grid, |w| f.at(w).norm().ln());
    let gm = phase_x
        .iter()
        .map(|&w| (w, -20.0 * f.at(w).norm().log10()))
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    let pm = gain_x
        .iter()
        .map(|&w| {
            let mut p = 180.0 + f.at(w).arg().to_degrees();
            if p > 180.0 {
                p -= 360.0;
            }
            (w, p)
        })
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    Ok(Margins {
        gain_margin_db: gm.map(|x| x.1),
        phase_crossover: gm.map(|x| x.0),
        phase_margin_deg: pm.map(|x| x.1),
        gain_crossover: pm.map(|x| x.0),
    })
}

/// The -3 dB bandwidth: the first frequency where `|G|` falls to `|G(0)|/√2`
/// (`G(1)` in the z-plane); `None` when the DC gain is infinite or zero, or
/// the magnitude never falls that far in the searched range.
///
/// # Errors
/// As [`margins`].
///
/// # Examples
/// The exam's closed loop `G_dr(z) = (1 - a)/(z - a)`, `a = e^{-BW T}`,
/// `BW = 200π rad/s`, `T = 0.2 ms` (golden `001.P1.bandwidth`: 629.1470017 rad/s;
/// the seed's "628 rad/s, about 100 Hz").
/// ```
/// use zplane_tf::{analysis::freq::{bandwidth, MarginOptions}, Tf, Z};
/// use zplane_poly::Poly;
/// let a = (-628.3185307f64 * 0.0002).exp();
/// let g = Tf::new(Poly::constant(1.0 - a), Poly::from_descending([1.0, -a]), Z::new(0.0002));
/// let bw = bandwidth(&g, MarginOptions::default())?.unwrap();
/// assert!((bw / 629.1470017 - 1.0).abs() < 1e-6);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn bandwidth<D: Domain, C: FieldCoeff + ToComplex>(
    g: &Tf<D, C>,
    opts: MarginOptions,
) -> Result<Option<f64>, TfError> {
    let f = FreqEval::new(g)?;
    let dc = f.at(0.0).norm();
    if !dc.is_finite() || dc == 0.0 {
        return Ok(None);
    }
    let (lo, hi) = search_range(g, &f, &opts)?;
    let level = dc / std::f64::consts::SQRT_2;
    let grid = log_grid(lo, hi, opts.points.max(2));
    let h = |w: f64| f.at(w).norm() - level;
    Ok(grid.windows(2).find(|p| h(p[0]) > 0.0 && h(p[1]) <= 0.0).map(|p| bisect(p[0], p[1], h)))
}
