//! The frequency axis of a transfer function as one real variable `x`, with
//! exact polynomials for the equations that margins and bandwidths solve,
//! and the continuous phase along it.
//!
//! On the axis the function is `G(jx)`: `x = ω` for s (and `x = v` for the
//! w-plane), and for z the unit bilinear map `z = (1 + w)/(1 - w)` sends
//! `z = e^{jωT}` to `w = jx` with `x = tan(ωT/2)` exactly, so that `ω = 0`
//! is `x = 0` and the Nyquist frequency `π/T` is `x = ∞`: one variable, the
//! same two ends, for both kinds of system. Splitting
//! `N(jx) = N_r(x) + j N_i(x)` and `D(jx) = D_r(x) + j D_i(x)` gives real
//! polynomials with exact rational coefficients (those of a float function
//! are the dyadic rationals its doubles denote, [`ToComplex::exact_real`]):
//!
//! * `G(jx)` is real where `N_i D_r - N_r D_i = 0`. The factors
//!   `gcd(N_r, N_i)` and `gcd(D_r, D_i)` — the zeros and poles of `G` on the
//!   axis — are divided out first, so the remaining roots are exactly the
//!   frequencies where `G` is finite, non-zero and real; if the polynomial
//!   is identically zero, `G` is real at every frequency.
//! * `|G(jx)|² = L` where `N_r² + N_i² - L (D_r² + D_i²) = 0`; identically
//!   zero for `L = 1` when `|G| = 1` at every frequency.
//!
//! Their real roots are isolated exactly (Descartes' rule with bisection,
//! [`Poly::isolate_real_roots`]) with their multiplicities and refined to
//! about `2^-60` relative, so every crossing is a root of the exact equation
//! — none is a grid artefact, none is missed between grid points — and an
//! even multiplicity says that the curve touches without crossing.
//!
//! The continuous phase ([`Axis::phase_reference`]) is the sum of the
//! angles of the factors of `G = k Π(x - z_i)/Π(x - p_j)` (in s or z), each
//! continuous along the axis, and -180° for a negative `k`. In s, a root in
//! the left half plane gives `jω - r` the angle `atan2(ω - Im r, -Re r)` in
//! (-90°, 90°), one in the right half plane the same angle taken in
//! (90°, 270°), one on the axis -90° below it and +90° above it. In z the
//! factor `e^{jθ} - r` (`θ = ωT`) starts at `θ = 0` on the same branch of
//! `1 - r` (principal inside the unit circle, in (90°, 270°) outside it when
//! `Re(1 - r) < 0`) and is continued exactly: `θ + Arg(1 - r e^{-jθ})`
//! inside, a constant plus `Arg(1 - e^{jθ}/r)` outside, `(θ + β)/2 ∓ 90°`
//! below and above a root `e^{jβ}` on the circle. At `ω → 0` this is the
//! low-frequency asymptote's phase: -90° per integrator (`s = 0`, `z = 1`),
//! -180° per pole in the right half plane (outside the unit circle, real
//! part beyond 1), +180° per such zero, -180° for a negative gain. Which
//! roots lie on the boundary is decided by the exact count (the degree of
//! `gcd(D_r, D_i)`, and for z the multiplicity of `z = -1`), the nearest
//! numerical roots being taken as those.

use num_bigint::BigInt;
use num_complex::Complex64;
use num_traits::{One, Signed, Zero};
use zplane_poly::coeff::q_to_f64;
use zplane_poly::{FieldCoeff, Mobius, Poly, Q, RealRootInterval, ToComplex};

use crate::domain::Domain;
use crate::error::TfError;
use crate::tf::Tf;

/// The largest degree of a crossing equation that is solved: `2n` for a
/// function of order `n` (so order 64). Exact isolation costs grow quickly
/// with the degree and with the number of real roots (`1/(z^100 - 0.5)` has
/// a hundred crossings and takes about a minute); beyond this, margins and
/// bandwidths are refused with an error that says so rather than left
/// running.
pub(crate) const MAX_CROSSING_DEGREE: usize = 128;

/// A transfer function on its frequency axis, exactly (see the module docs).
#[derive(Debug, Clone)]
pub(crate) struct Axis {
    /// Numerator and denominator in the axis variable (s, or w for z),
    /// coprime, exact.
    num: Poly<Q>,
    den: Poly<Q>,
    /// `N(jx) = nr + j ni` with the axis zeros divided out (`nax`).
    nr: Poly<Q>,
    ni: Poly<Q>,
    /// `D(jx) = dr + j di` with the axis poles divided out (`dax`).
    dr: Poly<Q>,
    di: Poly<Q>,
    /// The real polynomials whose roots are the axis zeros and poles.
    nax: Poly<Q>,
    dax: Poly<Q>,
    /// `Some(T)` for the z-plane: `x = tan(ωT/2)`.
    period: Option<f64>,
    /// For z, the multiplicities of `z = -1` as a zero and a pole (`x = ∞`,
    /// where the mapped degrees drop).
    at_nyquist: (usize, usize),
    /// For float z-domain input, the numerator and denominator in z: their
    /// values at `z = ±1` are sums that rounding decides when they are at
    /// its level ([`Axis::end_value`]).
    float_z: Option<(Poly<Q>, Poly<Q>)>,
}

/// `P(jx) = re(x) + j im(x)` for a real polynomial `P`.
fn split(p: &Poly<Q>) -> (Poly<Q>, Poly<Q>) {
    let n = p.coeffs().len();
    let mut re = vec![Q::zero(); n];
    let mut im = vec![Q::zero(); n];
    for (k, c) in p.coeffs().iter().enumerate() {
        match k % 4 {
            0 => re[k] = c.clone(),
            1 => im[k] = c.clone(),
            2 => re[k] = -c.clone(),
            _ => im[k] = -c.clone(),
        }
    }
    (Poly::from_ascending(re), Poly::from_ascending(im))
}

/// `(a/g, b/g, g)` for `g = gcd(a, b)` (`g = 1` when both are zero).
fn divide_gcd(a: &Poly<Q>, b: &Poly<Q>) -> (Poly<Q>, Poly<Q>, Poly<Q>) {
    let g = a.gcd(b);
    if g.is_zero() || g.degree() == Some(0) {
        return (a.clone(), b.clone(), Poly::one());
    }
    let q = |p: &Poly<Q>| p.div_exact(&g).unwrap_or_else(|_| unreachable!("gcd divides"));
    (q(a), q(b), g)
}

/// The root of an isolating interval as the nearest `f64` (relative error
/// about `2^-60` before the final rounding), tiny roots included.
fn root_value(mut r: RealRootInterval) -> f64 {
    let scale = Q::from_integer(BigInt::one() << 60);
    loop {
        if r.is_exact() {
            return q_to_f64(r.lo());
        }
        if r.lo().is_positive() || r.hi().is_negative() {
            let m = r.lo().abs().min(r.hi().abs());
            r.refine(&(m / &scale));
            return q_to_f64(&((r.lo() + r.hi()) / Q::from_integer(2.into())));
        }
        let w = r.width() / Q::from_integer(2.into());
        r.refine(&w);
    }
}

/// The exact rational polynomial of `p`'s coefficients.
fn exact<C: ToComplex>(p: &Poly<C>) -> Result<Poly<Q>, TfError> {
    let c: Option<Vec<Q>> = p.coeffs().iter().map(ToComplex::exact_real).collect();
    c.map(Poly::from_ascending).ok_or_else(|| TfError::Invalid {
        message: "frequency response needs real, finite coefficients".into(),
    })
}

/// The numerator and denominator in the axis variable: themselves for s and
/// w, mapped by `z = (1 + w)/(1 - w)` (both with the same power of `1 - w`,
/// so the ratio is `G` itself) for z.
fn in_axis_variable<C: FieldCoeff>(num: &Poly<C>, den: &Poly<C>, z: bool) -> (Poly<C>, Poly<C>) {
    if !z {
        return (num.clone(), den.clone());
    }
    let m = Mobius::new(C::one(), C::one(), -C::one(), C::one());
    Poly::mobius_ratio(num, den, &m)
}

impl Axis {
    /// `g` on its frequency axis.
    ///
    /// # Errors
    /// [`TfError::Invalid`] for coefficients that are not real and finite;
    /// [`TfError::NoSamplePeriod`] for a z-domain function without a period.
    pub(crate) fn new<D: Domain, C: FieldCoeff + ToComplex>(g: &Tf<D, C>) -> Result<Self, TfError> {
        let period = if D::DC_AT_ONE {
            Some(g.period().ok_or(TfError::NoSamplePeriod)?.value())
        } else {
            None
        };
        let (mut n, mut d) = (exact(g.num())?, exact(g.den())?);
        if d.is_zero() {
            return Err(TfError::Invalid { message: "zero denominator".into() });
        }
        let c = n.gcd(&d);
        if c.degree().unwrap_or(0) > 0 {
            n = n.div_exact(&c).unwrap_or_else(|_| unreachable!("gcd divides"));
            d = d.div_exact(&c).unwrap_or_else(|_| unreachable!("gcd divides"));
        }
        let float_z = (period.is_some() && !C::EXACT).then(|| (n.clone(), d.clone()));
        let (num, den) = in_axis_variable(&n, &d, period.is_some());
        let top = n.degree().unwrap_or(0).max(d.degree().unwrap_or(0));
        let drop = |p: &Poly<Q>| if p.is_zero() { 0 } else { top - p.degree().unwrap_or(0) };
        let at_nyquist = if period.is_some() { (drop(&num), drop(&den)) } else { (0, 0) };
        let (nr, ni) = split(&num);
        let (dr, di) = split(&den);
        let (nr, ni, nax) = divide_gcd(&nr, &ni);
        let (dr, di, dax) = divide_gcd(&dr, &di);
        Ok(Axis { num, den, nr, ni, dr, di, nax, dax, period, at_nyquist, float_z })
    }

    /// Checks that the crossing equations are within [`MAX_CROSSING_DEGREE`].
    ///
    /// # Errors
    /// [`TfError::Invalid`] beyond it.
    pub(crate) fn check_solvable(&self) -> Result<(), TfError> {
        let order = self.num.degree().unwrap_or(0).max(self.den.degree().unwrap_or(0));
        if 2 * order > MAX_CROSSING_DEGREE {
            return Err(TfError::Invalid {
                message: format!(
                    "margins and bandwidth solve equations of degree 2n = {} on the frequency axis, \
                     above the limit {MAX_CROSSING_DEGREE} (order 64)",
                    2 * order
                ),
            });
        }
        Ok(())
    }

    /// Whether `G` is the zero function.
    pub(crate) fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// The frequency (rad/s) of the axis point `x`.
    pub(crate) fn omega(&self, x: f64) -> f64 {
        match self.period {
            Some(t) => 2.0 * x.atan() / t,
            None => x,
        }
    }

    /// The sample period of a z-domain function.
    pub(crate) fn period(&self) -> Option<f64> {
        self.period
    }

    /// `G` at `x = 0` (`G(0)` for s, `G(1)` for z), exactly; `None` where it
    /// is infinite (a pole there).
    pub(crate) fn at_zero(&self) -> Option<Q> {
        if let Some(v) = self.end_value(1) {
            return v;
        }
        let d = self.den.coeff(0);
        (!d.is_zero()).then(|| self.num.coeff(0) / d)
    }

    /// `G` at `x = ∞` (`G(-1)` for z, `G(∞)` for s), exactly; `None` where
    /// it is infinite.
    pub(crate) fn at_infinity(&self) -> Option<Q> {
        if let Some(v) = self.end_value(-1) {
            return v;
        }
        let (n, d) = (self.num.degree_i(), self.den.degree_i());
        match n.cmp(&d) {
            std::cmp::Ordering::Greater => None,
            std::cmp::Ordering::Less => Some(Q::zero()),
            std::cmp::Ordering::Equal => Some(self.num.leading_coeff() / self.den.leading_coeff()),
        }
    }

    /// For float z-domain input, `G(z)` at `z = ±1` with the sums `N(±1)`,
    /// `D(±1)` that are below `64 ε Σ|c_k|` (at the level of the rounding of
    /// the coefficients themselves, so that the doubles cannot tell them from
    /// zero) taken as zero: a pole or a zero at the end rather than a huge
    /// or tiny value of a sign that rounding chose. `None` for exact input.
    fn end_value(&self, z: i64) -> Option<Option<Q>> {
        let (n, d) = self.float_z.as_ref()?;
        let x = Q::from_integer(z.into());
        let tol = Q::from_float(64.0 * f64::EPSILON).unwrap_or_else(Q::zero);
        let value = |p: &Poly<Q>| {
            let v = p.eval(&x);
            let scale = p.coeffs().iter().fold(Q::zero(), |a, c| a + c.abs());
            if v.abs() <= &tol * &scale { Q::zero() } else { v }
        };
        let (nv, dv) = (value(n), value(d));
        Some((!dv.is_zero()).then(|| nv / dv))
    }

    /// The polynomial whose roots are the axis points where `G` is finite,
    /// non-zero and real: zero when `G` is real everywhere on the axis.
    pub(crate) fn real_poly(&self) -> Poly<Q> {
        &self.ni * &self.dr - &self.nr * &self.di
    }

    /// `|N(jx)|² - level |D(jx)|²`, whose roots are where `|G|² = level`.
    pub(crate) fn level_poly(&self, level: &Q) -> Poly<Q> {
        let sq = |a: &Poly<Q>, b: &Poly<Q>, g: &Poly<Q>| (a * a + b * b) * &(g * g);
        sq(&self.nr, &self.ni, &self.nax) - sq(&self.dr, &self.di, &self.dax) * level.clone()
    }

    /// The distinct roots `x ≥ 0` of `p`, ascending, with multiplicities.
    pub(crate) fn nonneg_roots(p: &Poly<Q>) -> Vec<(f64, usize)> {
        if p.is_zero() {
            return Vec::new();
        }
        let mut out: Vec<(f64, usize)> = p
            .isolate_real_roots()
            .into_iter()
            .filter(|r| !r.hi().is_negative())
            .map(|r| {
                let m = r.multiplicity();
                (root_value(r), m)
            })
            .filter(|(x, _)| *x >= 0.0)
            .collect();
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }

    /// The continuous phase of `G` along the axis (see the module docs), for
    /// choosing the branch of each computed phase.
    ///
    /// # Errors
    /// The root finder's.
    pub(crate) fn phase_reference<D: Domain, C: FieldCoeff + ToComplex>(
        &self,
        g: &Tf<D, C>,
    ) -> Result<PhaseReference, TfError> {
        let z = self.period.is_some();
        // How far a root is from the boundary (the imaginary axis, or the
        // unit circle).
        let off = |r: &Complex64| {
            if z { (r.norm() - 1.0).abs() } else { r.re.abs() / r.norm().max(f64::MIN_POSITIVE) }
        };
        let roots = |p: &Poly<C>, on: usize| -> Result<Vec<Factor>, TfError> {
            if p.degree().unwrap_or(0) == 0 {
                return Ok(Vec::new());
            }
            // Floating roots suffice for the branch (an exact factorization
            // over Q of a high-degree input would cost seconds); which lie
            // on the boundary is decided exactly below.
            let mut r: Vec<Factor> = p
                .to_f64()
                .roots()?
                .into_iter()
                .map(|r| Factor { root: r.value, multiplicity: r.multiplicity, on: false })
                .collect();
            // The exact number of roots on the boundary (from the gcd of the
            // real and imaginary parts on the axis, with multiplicity): those
            // nearest it are taken as on it.
            let mut order: Vec<usize> = (0..r.len()).collect();
            order.sort_by(|&a, &b| off(&r[a].root).total_cmp(&off(&r[b].root)));
            let mut left = on;
            for i in order {
                if left == 0 {
                    break;
                }
                let m = r[i].multiplicity.min(left);
                if m < r[i].multiplicity {
                    // Part of a numerically merged cluster: split it.
                    r.push(Factor { multiplicity: r[i].multiplicity - m, ..r[i] });
                    r[i].multiplicity = m;
                }
                r[i].on = true;
                left -= m;
            }
            Ok(r)
        };
        let deg = |p: &Poly<Q>| p.degree().unwrap_or(0);
        let (on_n, on_d) = (deg(&self.nax) + self.at_nyquist.0, deg(&self.dax) + self.at_nyquist.1);
        let lead = |p: &Poly<C>| p.leading_coeff().to_complex().re;
        Ok(PhaseReference {
            negative: lead(g.num()) / lead(g.den()) < 0.0,
            zeros: roots(g.num(), on_n)?,
            poles: roots(g.den(), on_d)?,
            period: self.period,
        })
    }
}

/// One root of the numerator or denominator, for the phase.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Factor {
    root: Complex64,
    multiplicity: usize,
    /// On the boundary: the imaginary axis (s), the unit circle (z).
    on: bool,
}

/// The continuous phase of `G` from the angles of its factors (see the
/// module docs).
#[derive(Debug, Clone)]
pub(crate) struct PhaseReference {
    negative: bool,
    zeros: Vec<Factor>,
    poles: Vec<Factor>,
    period: Option<f64>,
}

/// The continuous angle (degrees) of `jω - r` along `ω ≥ 0` (see the
/// module docs).
fn angle_s(w: f64, f: &Factor) -> f64 {
    let r = f.root;
    if f.on {
        return match w.partial_cmp(&r.im) {
            Some(std::cmp::Ordering::Greater) => 90.0,
            Some(std::cmp::Ordering::Less) => -90.0,
            _ => 0.0,
        };
    }
    let t = (w - r.im).atan2(-r.re).to_degrees();
    if r.re > 0.0 && t < 0.0 { t + 360.0 } else { t }
}

/// The continuous angle (degrees) of `e^{jθ} - r` along `0 ≤ θ ≤ π`,
/// starting at `θ = 0` on the branch of `1 - r` that the s-plane rule gives
/// (principal where `Re(1 - r) > 0` or `|r| < 1`, in (90°, 270°) for a root
/// outside the unit circle with `Re(1 - r) < 0`), continued exactly:
/// `θ + Arg(1 - r e^{-jθ})` inside the circle, a constant plus
/// `Arg(1 - e^{jθ}/r)` outside, `(θ + β)/2 ± 90°` on it at `r = e^{jβ}`.
fn angle_z(theta: f64, f: &Factor) -> f64 {
    let r = f.root;
    let one = Complex64::new(1.0, 0.0);
    let e = Complex64::from_polar(1.0, theta);
    if f.on {
        let beta = r.arg();
        let mid = (theta + beta) / 2.0;
        let s = if theta > beta {
            90.0
        } else if theta < beta {
            -90.0
        } else {
            0.0
        };
        return mid.to_degrees() + s;
    }
    if r.norm() < 1.0 {
        return theta.to_degrees() + (one - r / e).arg().to_degrees();
    }
    let start = one - r;
    let mut a0 = start.arg().to_degrees();
    if start.re < 0.0 && a0 < 0.0 {
        a0 += 360.0;
    }
    a0 - (one - one / r).arg().to_degrees() + (one - e / r).arg().to_degrees()
}

impl PhaseReference {
    /// The continuous phase (degrees) at the frequency `ω ≥ 0`; `None`
    /// beyond the Nyquist frequency of a z-domain function.
    pub(crate) fn at(&self, omega: f64) -> Option<f64> {
        let angle = |f: &Factor| -> Option<f64> {
            match self.period {
                Some(t) => {
                    // A grid's last point may exceed π/T by a rounding.
                    let pi = std::f64::consts::PI;
                    let theta = omega * t;
                    let theta = if theta > pi && theta <= pi * (1.0 + 1e-9) { pi } else { theta };
                    (0.0..=pi).contains(&theta).then(|| angle_z(theta, f))
                }
                None => (omega >= 0.0).then(|| angle_s(omega, f)),
            }
        };
        let mut sum = if self.negative { -180.0 } else { 0.0 };
        for f in &self.zeros {
            sum += f.multiplicity as f64 * angle(f)?;
        }
        for f in &self.poles {
            sum -= f.multiplicity as f64 * angle(f)?;
        }
        Some(sum)
    }
}
