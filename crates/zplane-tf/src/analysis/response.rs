//! Time responses of `Tf<Z>`: arbitrary input sequences with initial
//! conditions, step, impulse and ramp, and the step figures of merit.
//!
//! Method: the difference equation `Σ a_i y(k-i) = Σ b_i u(k-i)` (`a_0 = 1`,
//! coefficients of `z^{n-i}`) run in direct form II transposed over `f64`
//! slices: `n` multiply-adds per sample for each of `a` and `b`, no
//! allocation per sample. Initial conditions are the past samples
//! `y(-1), y(-2), …` and `u(-1), u(-2), …`, turned into the filter state
//! `s_i(0) = Σ_{j=i}^{n} (b_j u(i-1-j) - a_j y(i-1-j))`.

use zplane_poly::{Approx, FieldCoeff, ToComplex};

use super::steady::{FinalValue, final_value};
use crate::domain::Z;
use crate::error::TfError;
use crate::tf::Tf;

/// The difference-equation coefficients of a causal `Tf<Z>` as `f64`:
/// `(b, a)`, both of length `n + 1`, `a[0] = 1`, index `i` the coefficient of
/// `z^{n-i}` (that is, of `z^{-i}` after dividing by `z^n`).
///
/// # Errors
/// [`TfError::NonCausal`] when `deg num > deg den`.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::response::difference_coeffs, Tf, Z};
/// // (0.5z + 0.2)/(2z^2 - z): divided by the leading 2 and by z^2,
/// // (0.25z^-1 + 0.1z^-2)/(1 - 0.5z^-1).
/// let g = Tf::<Z, f64>::parse("(0.5z + 0.2)/(2z^2 - z)", Z::new(0.1))?;
/// let (b, a) = difference_coeffs(&g)?;
/// assert_eq!(b, [0.0, 0.25, 0.1]);
/// assert_eq!(a, [1.0, -0.5, 0.0]);
/// // z^2/(z - 1) is not causal.
/// assert!(difference_coeffs(&Tf::<Z, f64>::parse("z^2/(z - 1)", Z::new(0.1))?).is_err());
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn difference_coeffs<C: FieldCoeff + ToComplex>(
    g: &Tf<Z, C>,
) -> Result<(Vec<f64>, Vec<f64>), TfError> {
    let (num, den) = (g.num().to_f64(), g.den().to_f64());
    let n = den.degree().unwrap_or(0);
    let m = num.degree().unwrap_or(0);
    if !num.is_zero() && m > n {
        return Err(TfError::NonCausal { num_degree: m, den_degree: n });
    }
    let lead = den.leading_coeff();
    let b = (0..=n).map(|i| num.coeff(n - i) / lead).collect();
    let a = (0..=n).map(|i| den.coeff(n - i) / lead).collect();
    Ok((b, a))
}

/// A discrete filter in direct form II transposed, ready to run over slices.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::response::Filter, Tf, Z};
/// let g = Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
/// let mut f = Filter::new(&g)?;
/// let mut y = vec![0.0; 3];
/// f.run(&[1.0; 3], &mut y);
/// assert!((y[2] - 0.19).abs() < 1e-15); // 1 - 0.9^2, Example 4.3.5
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Filter {
    b: Vec<f64>,
    a: Vec<f64>,
    state: Vec<f64>,
}

impl Filter {
    /// A filter at rest (zero initial conditions).
    ///
    /// # Errors
    /// [`TfError::NonCausal`] for an improper function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::response::Filter, Tf, Z};
    /// // y(k) = u(k - 1): a one-sample delay.
    /// let mut f = Filter::new(&Tf::<Z, f64>::parse("1/z", Z::new(1.0))?)?;
    /// let mut y = [0.0; 3];
    /// f.run(&[1.0, 2.0, 3.0], &mut y);
    /// assert_eq!(y, [0.0, 1.0, 2.0]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn new<C: FieldCoeff + ToComplex>(g: &Tf<Z, C>) -> Result<Self, TfError> {
        let (b, a) = difference_coeffs(g)?;
        let n = a.len() - 1;
        Ok(Filter { b, a, state: vec![0.0; n] })
    }

    /// A filter whose past is `y(-1), y(-2), …` (`y_past[0] = y(-1)`) and
    /// `u(-1), u(-2), …`; missing samples are zero.
    ///
    /// # Errors
    /// [`TfError::NonCausal`] for an improper function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::response::Filter, Tf, Z};
    /// // y(k) = 0.5 y(k-1) + 0.5 u(k-1) with y(-1) = 2, u = 0: y(0) = 1, y(1) = 0.5.
    /// let g = Tf::<Z, f64>::parse("0.5/(z - 0.5)", Z::new(1.0))?;
    /// let mut f = Filter::with_initial(&g, &[2.0], &[])?;
    /// let mut y = [0.0; 3];
    /// f.run(&[0.0; 3], &mut y);
    /// assert_eq!(y, [1.0, 0.5, 0.25]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn with_initial<C: FieldCoeff + ToComplex>(
        g: &Tf<Z, C>,
        y_past: &[f64],
        u_past: &[f64],
    ) -> Result<Self, TfError> {
        let mut f = Self::new(g)?;
        let n = f.a.len() - 1;
        let past = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(0.0);
        for i in 1..=n {
            let mut s = 0.0;
            for j in i..=n {
                // Sample index i-1-j < 0, that is the (j-i+1)-th past sample.
                let back = j - i;
                s += f.b[j] * past(u_past, back) - f.a[j] * past(y_past, back);
            }
            f.state[i - 1] = s;
        }
        Ok(f)
    }

    /// The order `n` (length of the state).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::response::Filter, Tf, Z};
    /// let g = Tf::<Z, f64>::parse("1/(z^2 - 0.5z + 0.06)", Z::new(1.0))?;
    /// assert_eq!(Filter::new(&g)?.order(), 2);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn order(&self) -> usize {
        self.state.len()
    }

    /// Runs over `u`, writing `y` (the shorter length wins), keeping the state.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::response::Filter, Tf, Z};
    /// // The state carries over between calls: y(k) = 0.5 y(k-1) + u(k), fed 1, 0, 0, 0.
    /// let mut f = Filter::new(&Tf::<Z, f64>::parse("z/(z - 0.5)", Z::new(1.0))?)?;
    /// let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
    /// f.run(&[1.0, 0.0], &mut a);
    /// f.run(&[0.0, 0.0], &mut b);
    /// assert_eq!((a, b), ([1.0, 0.5], [0.25, 0.125]));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn run(&mut self, u: &[f64], y: &mut [f64]) {
        let n = self.state.len();
        let (b, a, s) = (&self.b, &self.a, &mut self.state);
        let b0 = b[0];
        if n == 0 {
            for (yk, uk) in y.iter_mut().zip(u) {
                *yk = b0 * uk;
            }
            return;
        }
        for (yk, &uk) in y.iter_mut().zip(u) {
            let out = b0 * uk + s[0];
            for i in 1..n {
                s[i - 1] = b[i] * uk - a[i] * out + s[i];
            }
            s[n - 1] = b[n] * uk - a[n] * out;
            *yk = out;
        }
    }
}

impl Filter {
    /// Runs with the constant input `u(k) = u` for `y.len()` samples,
    /// keeping the state (the step response without an input buffer).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::response::Filter, Tf, Z};
    /// let g = Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
    /// let mut f = Filter::new(&g)?;
    /// let mut y = vec![0.0; 3];
    /// f.run_constant(1.0, &mut y);
    /// assert!((y[2] - 0.19).abs() < 1e-15);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn run_constant(&mut self, u: f64, y: &mut [f64]) {
        let n = self.state.len();
        if n == 0 {
            y.fill(self.b[0] * u);
            return;
        }
        // b_i u is the same every sample; orders up to 8 keep the state in
        // registers (fixed-size arrays), higher orders loop over the slice.
        let bu: Vec<f64> = self.b.iter().map(|bi| bi * u).collect();
        match n {
            1 => run_const_fixed::<1>(&bu, &self.a, &mut self.state, y),
            2 => run_const_fixed::<2>(&bu, &self.a, &mut self.state, y),
            3 => run_const_fixed::<3>(&bu, &self.a, &mut self.state, y),
            4 => run_const_fixed::<4>(&bu, &self.a, &mut self.state, y),
            5 => run_const_fixed::<5>(&bu, &self.a, &mut self.state, y),
            6 => run_const_fixed::<6>(&bu, &self.a, &mut self.state, y),
            7 => run_const_fixed::<7>(&bu, &self.a, &mut self.state, y),
            8 => run_const_fixed::<8>(&bu, &self.a, &mut self.state, y),
            _ => {
                let (a, s) = (&self.a, &mut self.state);
                for yk in y.iter_mut() {
                    let out = bu[0] + s[0];
                    for i in 1..n {
                        s[i - 1] = bu[i] - a[i] * out + s[i];
                    }
                    s[n - 1] = bu[n] - a[n] * out;
                    *yk = out;
                }
            }
        }
    }
}

/// [`Filter::run_constant`] for order `N`: `bu = b u` and `a` of length
/// `N + 1`, `state` of length `N`.
fn run_const_fixed<const N: usize>(bu: &[f64], a: &[f64], state: &mut [f64], y: &mut [f64]) {
    let mut s = [0.0; N];
    s.copy_from_slice(state);
    let mut bb = [0.0; N];
    let mut aa = [0.0; N];
    bb.copy_from_slice(&bu[1..=N]);
    aa.copy_from_slice(&a[1..=N]);
    // y(k) = b0 + s_0(k) and s_0(k+1) = (b1 + s_1(k)) - a1 y(k), so
    // y(k+1) = (b0 + b1 + s_1(k)) - a1 y(k): one multiply and one subtract
    // on the sample-to-sample dependency chain; the sums in parentheses
    // do not depend on y(k).
    let b0 = bu[0];
    let b01 = b0 + bb[0];
    let mut out = b0 + s[0];
    for yk in y.iter_mut() {
        *yk = out;
        let next = b01 + s.get(1).copied().unwrap_or(0.0);
        for i in 0..N - 1 {
            s[i] = (bb[i] + s[i + 1]) - aa[i] * out;
        }
        s[N - 1] = bb[N - 1] - aa[N - 1] * out;
        out = next - aa[0] * out;
    }
    state.copy_from_slice(&s);
}

/// The response to the input sequence `u` (zero initial conditions).
///
/// # Errors
/// [`TfError::NonCausal`] for an improper function.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::response::lsim, Tf, Z};
/// let g = Tf::<Z, f64>::parse("z^-1", Z::new(1.0))?;
/// assert_eq!(lsim(&g, &[1.0, 2.0, 3.0])?, [0.0, 1.0, 2.0]);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn lsim<C: FieldCoeff + ToComplex>(g: &Tf<Z, C>, u: &[f64]) -> Result<Vec<f64>, TfError> {
    let mut f = Filter::new(g)?;
    let mut y = vec![0.0; u.len()];
    f.run(u, &mut y);
    Ok(y)
}

/// `y(0), …, y(n-1)` of the unit-step response.
///
/// # Errors
/// [`TfError::NonCausal`] for an improper function.
///
/// # Examples
/// Example 4.4.1 (golden `002.4.4.1.y`; the seed drops the gain 2).
/// ```
/// use zplane_tf::{analysis::response::step, Tf, Z};
/// use zplane_poly::Poly;
/// let e = (-0.1f64).exp();
/// let g = Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.2));
/// let y = step(&g, 6)?;
/// assert!((y[5] - 0.7869386806).abs() < 1e-9);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn step<C: FieldCoeff + ToComplex>(g: &Tf<Z, C>, n: usize) -> Result<Vec<f64>, TfError> {
    let mut f = Filter::new(g)?;
    let mut y = vec![0.0; n];
    f.run_constant(1.0, &mut y);
    Ok(y)
}

/// `y(0), …, y(n-1)` of the response to the unit impulse `δ(k)`.
///
/// # Errors
/// [`TfError::NonCausal`] for an improper function.
///
/// # Examples
/// `0.1/(z - 0.9) = 0.1 z^-1/(1 - 0.9 z^-1)`: `h(0) = 0`,
/// `h(k) = 0.1 × 0.9^(k-1)` (by hand).
/// ```
/// use zplane_tf::{analysis::impulse, Tf, Z};
/// let h = impulse(&Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.1))?, 4)?;
/// for (got, want) in h.iter().zip([0.0, 0.1, 0.09, 0.081]) {
///     assert!((got - want).abs() < 1e-15);
/// }
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn impulse<C: FieldCoeff + ToComplex>(g: &Tf<Z, C>, n: usize) -> Result<Vec<f64>, TfError> {
    let mut u = vec![0.0; n];
    if let Some(u0) = u.first_mut() {
        *u0 = 1.0;
    }
    lsim(g, &u)
}

/// `y(0), …, y(n-1)` of the response to the sampled unit ramp `u(k) = kT`.
///
/// # Errors
/// [`TfError::NonCausal`] for an improper function.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::ramp, Tf, Z};
/// // G = 1/z delays the ramp kT by one sample: (k - 1)T, T = 0.5.
/// let y = ramp(&Tf::<Z, f64>::parse("1/z", Z::new(0.5))?, 4)?;
/// assert_eq!(y, [0.0, 0.0, 0.5, 1.0]);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn ramp<C: FieldCoeff + ToComplex>(g: &Tf<Z, C>, n: usize) -> Result<Vec<f64>, TfError> {
    let t = g.sample_period().value();
    let u: Vec<f64> = (0..n).map(|k| k as f64 * t).collect();
    lsim(g, &u)
}

/// Options of [`step_info`].
///
/// # Examples
/// `1 - 0.9^k` (Example 4.3.5) leaves a 5 % band for good once
/// `0.9^k < 0.05`, from `k = 29` (`0.9^28 = 0.0523`, `0.9^29 = 0.0471`, by hand).
/// ```
/// use zplane_tf::{analysis::{step_info, StepInfoOptions}, Tf, Z};
/// let g = Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
/// let opts = StepInfoOptions { settling_band: 0.05, ..Default::default() };
/// assert_eq!(step_info(&g, opts)?.settling_sample, Some(29));
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInfoOptions {
    /// The settling band, as a fraction of the steady-state value (0.02 = 2 %).
    pub settling_band: f64,
    /// The rise-time limits as fractions of the steady-state value.
    pub rise_limits: (f64, f64),
    /// How many samples to simulate.
    pub samples: usize,
}

impl Default for StepInfoOptions {
    fn default() -> Self {
        StepInfoOptions { settling_band: 0.02, rise_limits: (0.1, 0.9), samples: 1000 }
    }
}

/// Step-response figures of merit, read at the sampling instants. Times are
/// in samples; multiply by `T` (or use the `*_time` methods) for seconds.
///
/// # Examples
/// Example 4.3.5 (golden `002.4.3.5`): `1 - 0.9^k`, `T = 0.1`, rises from 10 %
/// at `k = 1` to 90 % at `k = 22` (by hand: `0.9^21 = 0.109`, `0.9^22 = 0.098`).
/// ```
/// use zplane_tf::{analysis::{step_info, StepInfoOptions}, Tf, Z};
/// let g = Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
/// let s = step_info(&g, StepInfoOptions::default())?;
/// assert_eq!(s.rise_samples, Some(21));
/// assert!((s.rise_time().unwrap() - 2.1).abs() < 1e-12);
/// assert!((s.steady_state - 1.0).abs() < 1e-12);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct StepInfo {
    /// The steady-state value (the final value theorem).
    pub steady_state: f64,
    /// The largest `|y(k)|` and its sample.
    pub peak: f64,
    /// Sample of the peak.
    pub peak_sample: usize,
    /// Overshoot in percent of the steady state (0 when there is none).
    pub overshoot: f64,
    /// Samples from the first reaching of the lower rise limit to the first
    /// reaching of the upper one; `None` if the upper limit is never reached.
    pub rise_samples: Option<usize>,
    /// The first sample after which `y` stays inside the settling band;
    /// `None` if it is still outside at the end of the simulation.
    pub settling_sample: Option<usize>,
    /// The sample period, seconds.
    pub period: f64,
}

impl StepInfo {
    /// Peak time in seconds.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::{step_info_of, StepInfoOptions};
    /// // The peak 1.2 at k = 2, T = 0.5 s: 1 s.
    /// let s = step_info_of(&[0.0, 0.5, 1.2, 1.0], 1.0, 0.5, StepInfoOptions::default());
    /// assert_eq!(s.peak_time(), 1.0);
    /// ```
    #[must_use]
    pub fn peak_time(&self) -> f64 {
        self.peak_sample as f64 * self.period
    }
    /// Rise time in seconds.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::{step_info_of, StepInfoOptions};
    /// // 10 % first reached at k = 1, 90 % at k = 2: one sample, 0.5 s.
    /// let s = step_info_of(&[0.0, 0.5, 1.2, 1.0], 1.0, 0.5, StepInfoOptions::default());
    /// assert_eq!(s.rise_time(), Some(0.5));
    /// ```
    #[must_use]
    pub fn rise_time(&self) -> Option<f64> {
        self.rise_samples.map(|k| k as f64 * self.period)
    }
    /// Settling time in seconds.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::{step_info_of, StepInfoOptions};
    /// // |y - 1| ≥ 0.02 last at k = 2, so settled from k = 3: 1.5 s.
    /// let s = step_info_of(&[0.0, 0.5, 1.2, 1.0, 1.0], 1.0, 0.5, StepInfoOptions::default());
    /// assert_eq!(s.settling_time(), Some(1.5));
    /// // Still outside the band at the end: no settling time.
    /// let s = step_info_of(&[0.0, 0.5, 1.2], 1.0, 0.5, StepInfoOptions::default());
    /// assert_eq!(s.settling_time(), None);
    /// ```
    #[must_use]
    pub fn settling_time(&self) -> Option<f64> {
        self.settling_sample.map(|k| k as f64 * self.period)
    }
}

/// The step figures of merit of `g` (overshoot, peak, rise and settling time,
/// steady state), with the definitions of python-control's `step_info` read at
/// the sampling instants (no interpolation between samples).
///
/// # Errors
/// [`TfError::Invalid`] when the step response
/// has no finite limit (see [`final_value`]), or the limit is zero;
/// [`TfError::NonCausal`] for an improper function.
///
/// # Examples
/// Example 4.3.5 (golden `002.4.3.5`): `1 - 0.9^k` settles within 2 % once
/// `0.9^k < 0.02`, that is from `k = 38`; it reaches 10 % at `k = 1` and 90 %
/// at `k = 22`.
/// ```
/// use zplane_tf::{analysis::response::{step_info, StepInfoOptions}, Tf, Z};
/// let g = Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
/// let s = step_info(&g, StepInfoOptions::default())?;
/// assert_eq!(s.settling_sample, Some(38));
/// assert_eq!(s.rise_samples, Some(21));
/// assert!(s.overshoot < 1e-9); // 1 - 0.9^k never exceeds 1 (rounding aside)
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn step_info<C: FieldCoeff + ToComplex + Approx + 'static>(
    g: &Tf<Z, C>,
    opts: StepInfoOptions,
) -> Result<StepInfo, TfError> {
    let yinf = match final_value(&super::invz::step_transform(g)?)? {
        FinalValue::Value(v) => v.to_f64(),
        other => {
            return Err(TfError::Invalid {
                message: format!("the step response has no steady state: {other}"),
            });
        }
    };
    if yinf == 0.0 {
        return Err(TfError::Invalid {
            message: "the step response settles at zero: figures of merit undefined".into(),
        });
    }
    let y = step(g, opts.samples.max(1))?;
    Ok(step_info_of(&y, yinf, g.sample_period().value(), opts))
}

/// The figures of merit of a given step response `y` with steady state `yinf`.
///
/// # Examples
/// ```
/// use zplane_tf::analysis::{step_info_of, StepInfoOptions};
/// // Peak 1.2 at k = 2 over the steady state 1: 20 % overshoot.
/// let s = step_info_of(&[0.0, 0.5, 1.2, 1.0, 1.0], 1.0, 0.5, StepInfoOptions::default());
/// assert_eq!((s.peak, s.peak_sample), (1.2, 2));
/// assert!((s.overshoot - 20.0).abs() < 1e-12);
/// assert_eq!((s.rise_samples, s.settling_sample), (Some(1), Some(3)));
/// ```
#[must_use]
pub fn step_info_of(y: &[f64], yinf: f64, period: f64, opts: StepInfoOptions) -> StepInfo {
    let sgn = yinf.signum();
    let first = |lim: f64| y.iter().position(|v| sgn * (v - lim * yinf) >= 0.0);
    let rise_samples = match (first(opts.rise_limits.0), first(opts.rise_limits.1)) {
        (Some(lo), Some(hi)) => Some(hi.saturating_sub(lo)),
        _ => None,
    };
    let band = opts.settling_band * yinf.abs();
    let settling_sample = match y.iter().rposition(|v| (v - yinf).abs() >= band) {
        None => Some(0),
        Some(last) if last + 1 < y.len() => Some(last + 1),
        Some(_) => None,
    };
    let (peak_sample, peak) = y
        .iter()
        .enumerate()
        .fold((0, 0.0f64), |(bi, bv), (i, v)| if v.abs() > bv.abs() { (i, *v) } else { (bi, bv) });
    let overshoot = ((peak.abs() / yinf.abs() - 1.0) * 100.0).max(0.0);
    StepInfo {
        steady_state: yinf,
        peak,
        peak_sample,
        overshoot,
        rise_samples,
        settling_sample,
        period,
    }
}
