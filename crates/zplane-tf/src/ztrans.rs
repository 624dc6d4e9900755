//! The Z-transform of a sampled signal: `F(z) = Σ_{k≥0} f(kT) z^{-k}` for a
//! signal `f(t)` given as an expression in `t`, exact and symbolic.
//!
//! # Signals
//! Sums of products of
//! * constants and parameters (free of `t`), including atoms free of `t`
//!   such as `exp(c)`, `sin(phi)`: they become coefficients;
//! * powers `t^m` (`m` up to [`MAX_T_POWER`]);
//! * `exp(b t + c)`, `sin(w t + phi)`, `cos(w t + phi)` with `b`, `c`, `w`,
//!   `phi` free of `t` (symbolic or numbers), to any power up to
//!   [`MAX_TRIG_FACTORS`] trigonometric factors per product.
//!
//! A denominator may hold `t`-free factors and products of `exp(b t)`
//! (`1/exp(a t)` is `exp(-a t)`). Anything else — `t` in a denominator,
//! `exp(t^2)`, `sqrt(t)`, `ln(t)` — is an error that names the part.
//!
//! # Method
//! 1. Normal form: every product becomes `c · t^m · e^{β t} · g(ω t)` with
//!    `g` one of `1`, `cos`, `sin`: phases by `sin(x + φ) = sin x cos φ +
//!    cos x sin φ` (`cos φ`, `sin φ`, `e^c` are coefficients), products of
//!    sines and cosines by the product-to-sum identities, `ω ≥ 0` by the
//!    parity of `sin` and `cos`. Equal `(m, β, ω, g)` are collected.
//! 2. Bases: the rates `β` that are rational multiples of each other share
//!    one atom `r = e^{β₀ T}` (β₀ the rational gcd of the class, so each
//!    `e^{βT}` is an integer power of `r`, written `r·r`, never a new atom
//!    `e^{2β₀T}`); the frequencies alike share `cos θ₀`, `sin θ₀`
//!    (`θ₀ = ω₀ T`), `cos nθ₀` and `sin nθ₀` being polynomials in them (the
//!    angle-addition recurrence). Results therefore simplify.
//! 3. Table, with `ρ = e^{βT}` and `θ = ωT` (Ogata, *Discrete-Time Control
//!    Systems*, table 2-1; the textbook's section 4.2):
//!    `Z{ρ^k} = z/(z - ρ)`,
//!    `Z{ρ^k sin kθ} = z ρ sin θ/(z² - 2zρ cos θ + ρ²)`,
//!    `Z{ρ^k cos kθ} = z(z - ρ cos θ)/(z² - 2zρ cos θ + ρ²)`.
//! 4. `Z{t f(t)} = -T z dF/dz`, applied `m` times to `N/D^j`:
//!    `-T z (N' D - j N D')/D^{j+1}`.
//! 5. Terms with the same denominator factor add over its highest power;
//!    the others over the product of the factors. A delay of `d` samples
//!    multiplies by `z^{-d}`.
//!
//! Everything is exact: the result is a rational function of `z` whose
//! coefficients are rational functions of the parameters and the atoms, equal
//! to the sum of the series wherever it converges (`|z|` larger than every
//! `|ρ|`).

use std::fmt;

use zplane_poly::{Coeff, Poly, Q, Var};
use zplane_sym::{AtomFn, Monomial, RatFn, Symbol};

use crate::analysis::invz_sym::{SymInverseZ, inverse_z_sym_factors};
use crate::domain::{SamplePeriod, Z};
use crate::error::TfError;
use crate::tf::Tf;

/// Largest power of `t` in one product (`t^20`): each power is one
/// differentiation, and the numerators grow with it.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, RatFn, Symbol};
/// use zplane_tf::ztrans::{ztrans, MAX_T_POWER};
/// let t = || Symbol::new("t");
/// let ok = parse_ratfn(&format!("t^{MAX_T_POWER}"), &["t"]).unwrap();
/// assert!(ztrans(&ok, t(), &RatFn::symbol("T")).is_ok());
/// let over = parse_ratfn(&format!("t^{}", MAX_T_POWER + 1), &["t"]).unwrap();
/// assert!(ztrans(&over, t(), &RatFn::symbol("T")).unwrap_err().to_string().contains("t^21"));
/// ```
pub const MAX_T_POWER: u32 = 20;

/// Most sine and cosine factors in one product (`sin(w t)^20`): the
/// product-to-sum expansion doubles the terms with each.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, RatFn, Symbol};
/// use zplane_tf::ztrans::{ztrans, MAX_TRIG_FACTORS};
/// let f = parse_ratfn(&format!("sin(w t)^{}", MAX_TRIG_FACTORS + 1), &["t", "w"]).unwrap();
/// let e = ztrans(&f, Symbol::new("t"), &RatFn::symbol("T")).unwrap_err();
/// assert!(e.to_string().contains("sines and cosines"));
/// ```
pub const MAX_TRIG_FACTORS: u32 = 20;

/// Largest multiple of a common base (`e^{βT} = r^n`, `cos nθ₀`): the
/// atoms' powers grow with it.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, RatFn, Symbol};
/// use zplane_tf::ztrans::{ztrans, MAX_MULTIPLE};
/// assert_eq!(MAX_MULTIPLE, 1000);
/// // The rates 1 and 1001 share the base 1, but 1001 is above the limit;
/// // 1 and 1000 are within it.
/// let t = || Symbol::new("t");
/// let over = parse_ratfn("exp(t) + exp(1001 t)", &["t"]).unwrap();
/// assert!(ztrans(&over, t(), &RatFn::symbol("T")).is_err());
/// let ok = parse_ratfn("exp(t) + exp(1000 t)", &["t"]).unwrap();
/// assert!(ztrans(&ok, t(), &RatFn::symbol("T")).is_ok());
/// ```
pub const MAX_MULTIPLE: u32 = 1000;

fn invalid(message: String) -> TfError {
    TfError::Invalid { message }
}

/// The oscillating part of a normal-form term.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Osc {
    /// No oscillation (`ω = 0`).
    One,
    /// `cos(ω t)`.
    Cos,
    /// `sin(ω t)`.
    Sin,
}

/// `coeff · t^m · e^{beta t} · osc(omega t)`.
#[derive(Debug, Clone)]
struct Term {
    coeff: RatFn,
    m: u32,
    beta: RatFn,
    omega: RatFn,
    osc: Osc,
}

/// A sum of `coeff · osc(omega t)` (the trigonometric part of a product).
type TrigSum = Vec<(RatFn, RatFn, Osc)>;

/// `osc(ω t)` with `ω ≥ 0` (by leading sign): `cos(-x) = cos x`,
/// `sin(-x) = -sin x`, `cos 0 = 1`, `sin 0 = 0`.
fn push_osc(out: &mut TrigSum, c: RatFn, omega: RatFn, osc: Osc) {
    if c.is_zero() {
        return;
    }
    if omega.is_zero() || osc == Osc::One {
        match osc {
            Osc::Sin => {}
            _ => out.push((c, RatFn::zero(), Osc::One)),
        }
        return;
    }
    if omega.is_negative_display() {
        let c = if osc == Osc::Sin { -c } else { c };
        out.push((c, -omega, osc));
    } else {
        out.push((c, omega, osc));
    }
}

/// The product of two trigonometric sums by the product-to-sum identities.
fn trig_mul(a: &TrigSum, b: &TrigSum) -> TrigSum {
    let half = RatFn::constant(Q::new(1.into(), 2.into()));
    let mut out = Vec::new();
    for (ca, wa, oa) in a {
        for (cb, wb, ob) in b {
            let c = ca.clone() * cb.clone();
            let (sum, diff) = (wa.clone() + wb.clone(), wa.clone() - wb.clone());
            match (oa, ob) {
                (Osc::One, _) => push_osc(&mut out, c, wb.clone(), *ob),
                (_, Osc::One) => push_osc(&mut out, c, wa.clone(), *oa),
                (Osc::Cos, Osc::Cos) => {
                    let h = c * half.clone();
                    push_osc(&mut out, h.clone(), diff, Osc::Cos);
                    push_osc(&mut out, h, sum, Osc::Cos);
                }
                (Osc::Sin, Osc::Sin) => {
                    let h = c * half.clone();
                    push_osc(&mut out, h.clone(), diff, Osc::Cos);
                    push_osc(&mut out, -h, sum, Osc::Cos);
                }
                (Osc::Sin, Osc::Cos) => {
                    let h = c * half.clone();
                    push_osc(&mut out, h.clone(), sum, Osc::Sin);
                    push_osc(&mut out, h, diff, Osc::Sin);
                }
                (Osc::Cos, Osc::Sin) => {
                    let h = c * half.clone();
                    push_osc(&mut out, h.clone(), sum, Osc::Sin);
                    push_osc(&mut out, -h, diff, Osc::Sin);
                }
            }
        }
    }
    out
}

/// `(cos x, sin x)` as atoms of a non-negative argument (by leading sign):
/// `cos(-c) = cos c`, `sin(-c) = -sin c`, so equal values share atoms.
fn cos_sin(x: &RatFn) -> (RatFn, RatFn) {
    if x.is_negative_display() {
        let (c, s) = cos_sin(&-x.clone());
        return (c, -s);
    }
    (RatFn::apply(AtomFn::Cos, x.clone()), RatFn::apply(AtomFn::Sin, x.clone()))
}

/// `arg = rate · t + phase` with `rate`, `phase` free of `t`, or an error
/// naming the atom.
fn affine(atom: Symbol, arg: &RatFn, t: Symbol) -> Result<(RatFn, RatFn), TfError> {
    let rate = arg.derivative(t);
    let phase = arg.clone() - rate.clone() * RatFn::var(t);
    if rate.depends_on(t) || phase.depends_on(t) {
        return Err(invalid(format!(
            "the Z-transform of {atom} is not supported: the argument {arg} is not of the form b t + c with b, c free of {t}"
        )));
    }
    Ok((rate, phase))
}

fn unsupported_help() -> &'static str {
    "supported signals are sums of products of constants, powers of t, exp(b t + c), sin(w t + c) and cos(w t + c)"
}

/// The normal-form terms of one monomial `q · mono` of the numerator.
fn monomial_terms(
    q: &Q,
    mono: &Monomial,
    t: Symbol,
    extra_beta: &RatFn,
    out: &mut Vec<Term>,
) -> Result<(), TfError> {
    let mut coeff = RatFn::constant(q.clone());
    let mut m = 0u32;
    let mut beta = extra_beta.clone();
    let mut trig: TrigSum = vec![(RatFn::one(), RatFn::zero(), Osc::One)];
    let mut trig_factors = 0u32;
    for &(s, e) in mono.factors() {
        if s == t {
            m += e;
            continue;
        }
        let Some(def) = s.atom_def().filter(|d| d.arg.depends_on(t)) else {
            coeff *= RatFn::var(s).pow(e);
            continue;
        };
        let (rate, phase) = affine(s, &def.arg, t)?;
        match def.func {
            AtomFn::Exp => {
                beta += rate * RatFn::from(i64::from(e));
                coeff *= RatFn::exp(phase).pow(e);
            }
            AtomFn::Sin | AtomFn::Cos => {
                trig_factors += e;
                if trig_factors > MAX_TRIG_FACTORS {
                    return Err(invalid(format!(
                        "a product of more than {MAX_TRIG_FACTORS} sines and cosines of {t} is beyond the expansion limit"
                    )));
                }
                let (cp, sp) = cos_sin(&phase);
                // sin(x + φ) = cos φ sin x + sin φ cos x; cos(x + φ) = cos φ cos x - sin φ sin x.
                let mut f: TrigSum = Vec::new();
                if def.func == AtomFn::Sin {
                    push_osc(&mut f, cp, rate.clone(), Osc::Sin);
                    push_osc(&mut f, sp, rate, Osc::Cos);
                } else {
                    push_osc(&mut f, cp, rate.clone(), Osc::Cos);
                    push_osc(&mut f, -sp, rate, Osc::Sin);
                }
                for _ in 0..e {
                    trig = trig_mul(&trig, &f);
                }
            }
            _ => {
                return Err(invalid(format!(
                    "the Z-transform of {s} is not supported: {} of a function of {t}; {}",
                    def.func.name(),
                    unsupported_help()
                )));
            }
        }
    }
    if m > MAX_T_POWER {
        return Err(invalid(format!(
            "t^{m}: powers of {t} above {MAX_T_POWER} are beyond the limit of this transform"
        )));
    }
    for (c, omega, osc) in trig {
        out.push(Term { coeff: coeff.clone() * c, m, beta: beta.clone(), omega, osc });
    }
    Ok(())
}

/// The rate of `exp` atoms in a `t`-dependent denominator monomial, which
/// moves to the numerator with its sign changed, and the remaining
/// `t`-free factor.
fn denominator_exp(den: &RatFn, t: Symbol) -> Result<(RatFn, RatFn), TfError> {
    let p = den.num();
    if !den.depends_on(t) {
        return Ok((RatFn::zero(), den.clone()));
    }
    let not_supported =
        || invalid(format!("the signal has {t} in a denominator ({den}); {}", unsupported_help()));
    let [(mono, q)] = p.terms() else {
        return Err(not_supported());
    };
    let mut rest = RatFn::constant(q.clone());
    let mut beta = RatFn::zero();
    for &(s, e) in mono.factors() {
        match s.atom_def() {
            Some(d) if d.func == AtomFn::Exp && d.arg.depends_on(t) => {
                let (rate, phase) = affine(s, &d.arg, t)?;
                beta -= rate * RatFn::from(i64::from(e));
                // 1/e^{c} moves up as e^{-c}, keeping one atom per value.
                rest /= RatFn::exp(-phase).pow(e);
            }
            _ if RatFn::var(s).depends_on(t) => return Err(not_supported()),
            _ => rest *= RatFn::var(s).pow(e),
        }
    }
    Ok((beta, rest))
}

/// Splits `f` into its normal-form terms, like terms collected.
fn normal_form(f: &RatFn, t: Symbol) -> Result<Vec<Term>, TfError> {
    let den = RatFn::from(f.den().clone());
    let (extra_beta, den_rest) = denominator_exp(&den, t)?;
    let inv = den_rest.checked_inv().map_err(|e| invalid(e.to_string()))?;
    let mut terms = Vec::new();
    for (mono, q) in f.num().terms() {
        monomial_terms(q, mono, t, &extra_beta, &mut terms)?;
    }
    let mut out: Vec<Term> = Vec::new();
    for mut term in terms {
        term.coeff *= inv.clone();
        match out.iter_mut().find(|u| {
            u.m == term.m && u.osc == term.osc && u.beta == term.beta && u.omega == term.omega
        }) {
            Some(u) => u.coeff = u.coeff.clone() + term.coeff,
            None => out.push(term),
        }
    }
    out.retain(|u| !u.coeff.is_zero());
    Ok(out)
}

/// Rational gcd of positive rationals: gcd of numerators over lcm of
/// denominators.
fn q_gcd(a: &Q, b: &Q) -> Q {
    use num_integer::Integer;
    let n = a.numer().gcd(b.numer());
    let d = a.denom().lcm(b.denom());
    Q::new(n, d)
}

/// Classes of rates that are rational multiples of each other: each rate is
/// `n · base` with `n` an integer.
struct Bases {
    /// `(base, members)`: the base and the multiples seen.
    classes: Vec<(RatFn, Vec<Q>)>,
}

impl Bases {
    fn new(rates: &[RatFn]) -> Bases {
        let mut classes: Vec<(RatFn, Vec<Q>)> = Vec::new();
        for r in rates {
            if r.is_zero() {
                continue;
            }
            let found = classes.iter_mut().find_map(|(rep, qs)| {
                let q = (r.clone() / rep.clone()).as_constant()?;
                Some((qs, q))
            });
            match found {
                Some((qs, q)) => qs.push(q),
                None => classes.push((r.clone(), vec![Q::from_integer(1.into())])),
            }
        }
        // base = rep · gcd(|q|), with the sign of the members when they
        // agree, and the decaying (negative leading) one when they do not.
        let classes = classes
            .into_iter()
            .map(|(rep, qs)| {
                let g = qs.iter().skip(1).fold(num_traits::Signed::abs(&qs[0]), |g, q| {
                    q_gcd(&g, &num_traits::Signed::abs(q))
                });
                let mut base = rep * RatFn::constant(g);
                // The representative's own multiple is 1, so the members
                // agree in sign exactly when all are positive.
                let all_pos_rel = qs.iter().all(num_traits::Signed::is_positive);
                if !all_pos_rel && !base.is_negative_display() {
                    base = -base;
                }
                (base, qs)
            })
            .collect();
        Bases { classes }
    }

    /// `(base, n)` with `rate = n · base`, or an error when `|n|` exceeds
    /// [`MAX_MULTIPLE`] (rates such as `t` and `1.000001 t`, whose common
    /// base would need a millionth power).
    fn of(&self, rate: &RatFn) -> Result<Option<(&RatFn, i32)>, TfError> {
        for (b, _) in &self.classes {
            let Some(q) = (rate.clone() / b.clone()).as_constant() else {
                continue;
            };
            let n = i32::try_from(q.to_integer()).ok().filter(|n| n.unsigned_abs() <= MAX_MULTIPLE);
            return match n {
                Some(n) if q.is_integer() => Ok(Some((b, n))),
                _ => Err(invalid(format!(
                    "the rate {rate} is {q} times the common base {b} of its class; multiples above {MAX_MULTIPLE} are beyond the limit (write the rates with smaller ratios)"
                ))),
            };
        }
        Ok(None)
    }
}

/// The Z-transform of a sampled signal: `num(z)/den(z)`, the denominator a
/// product of the table's factors.
///
/// # Examples
/// Problem 4.9.1 (b): the unit ramp, `Z{t} = Tz/(z - 1)^2`.
/// ```
/// use zplane_sym::{parse_ratfn, RatFn, Symbol};
/// use zplane_tf::ztrans::ztrans;
/// let f = parse_ratfn("t", &["t"]).unwrap();
/// let zt = ztrans(&f, Symbol::new("t"), &RatFn::symbol("T")).unwrap();
/// assert_eq!(zt.to_string(), "T z/(z - 1)^2");
/// assert_eq!(zt.den().to_string(), "z^2 - 2z + 1");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ZTransform {
    num: Poly<RatFn>,
    den: Poly<RatFn>,
    /// The distinct denominator factors (monic) and their powers.
    factors: Vec<(Poly<RatFn>, u32)>,
    /// The sum before the common denominator: `(numerator, factor, power)`
    /// per table factor (the numerator over `factor^power`).
    parts: Vec<(Poly<RatFn>, Poly<RatFn>, u32)>,
    /// The delay in samples (a factor `z^-delay`).
    delay: usize,
    period: RatFn,
}

impl ZTransform {
    /// The numerator in `z` (the delay included as a power of `z` in the
    /// denominator).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// // Z{t} = T z/(z - 1)^2.
    /// let zt = ztrans(&RatFn::symbol("t"), Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// assert_eq!(zt.num().to_string(), "T z");
    /// ```
    #[must_use]
    pub fn num(&self) -> &Poly<RatFn> {
        &self.num
    }

    /// The denominator in `z`, monic: the product of [`factors`](Self::factors)
    /// times `z^delay`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let zt = ztrans(&RatFn::symbol("t"), Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// // (z - 1)^2 expanded.
    /// assert_eq!(zt.den().to_string(), "z^2 - 2z + 1");
    /// ```
    #[must_use]
    pub fn den(&self) -> &Poly<RatFn> {
        &self.den
    }

    /// The denominator's factors from the table (`z - 1`, `z - e^{-aT}`,
    /// `z^2 - 2 cos(T w) z + 1`) with their powers; the delay's `z^d` is not
    /// among them.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let zt = ztrans(&RatFn::symbol("t"), Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// let f = zt.factors();
    /// assert_eq!(f.len(), 1);
    /// assert_eq!((f[0].0.to_string(), f[0].1), ("z - 1".to_string(), 2));
    /// ```
    #[must_use]
    pub fn factors(&self) -> &[(Poly<RatFn>, u32)] {
        &self.factors
    }

    /// The sample period (a symbol or a number).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let zt = ztrans(&RatFn::symbol("t"), Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// assert_eq!(zt.period(), &RatFn::symbol("T"));
    /// ```
    #[must_use]
    pub fn period(&self) -> &RatFn {
        &self.period
    }

    /// The transform of the signal delayed by `d` more samples:
    /// `z^{-d} F(z)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let zt = ztrans(&RatFn::one_value(), Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// assert_eq!(zt.delayed(2).to_string(), "z/((z - 1)z^2)");
    /// ```
    #[must_use]
    pub fn delayed(&self, d: usize) -> ZTransform {
        let mut out = self.clone();
        out.delay += d;
        out.den = out.den.shift_up(d);
        out
    }

    /// The delay in samples.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let zt = ztrans(&RatFn::one_value(), Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// assert_eq!(zt.delay(), 0);
    /// assert_eq!(zt.delayed(3).delay(), 3);
    /// ```
    #[must_use]
    pub fn delay(&self) -> usize {
        self.delay
    }

    /// As a transfer function in `z` of the sample period `domain` (its
    /// numeric period; the coefficients keep the symbol `T` when the
    /// transform was taken with `T` symbolic).
    ///
    /// # Errors
    /// [`TfError::NonCausal`] cannot occur (a Z-transform is proper); the
    /// constructor's errors are passed on.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::{ztrans::ztrans, Z};
    /// // Z{t} with T = 0.1 s: 0.1 z/(z - 1)^2.
    /// let t = RatFn::constant(Q::new(1.into(), 10.into()));
    /// let zt = ztrans(&RatFn::symbol("t"), Symbol::new("t"), &t).unwrap();
    /// let g = zt.to_tf(Z::new(0.1)).unwrap();
    /// assert_eq!(g.num().coeff(1).as_constant(), Some(Q::new(1.into(), 10.into())));
    /// assert_eq!(g.den().degree(), Some(2));
    /// assert_eq!(g.sample_period().value(), 0.1);
    /// ```
    pub fn to_tf(&self, domain: Z) -> Result<Tf<Z, RatFn>, TfError> {
        Tf::try_new(self.num.clone(), self.den.clone(), domain)
    }

    /// The inverse transform in closed form by
    /// [`inverse_z_sym_with`](crate::analysis::invz_sym::inverse_z_sym_with), the
    /// roots of the first-order table factors given as known poles and the
    /// second-order ones (`z^2 - 2 cos(T w) z + 1`) as known pairs of
    /// complex poles: the signal back as `y(k)`, oscillations as
    /// `ρ^k (A cos kθ + B sin kθ)` with the table's `ρ` and `θ`.
    ///
    /// # Errors
    /// [`TfError::Invalid`] when a factor is neither (not expected for a
    /// transform of the table).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let f = parse_ratfn("t exp(-a t)", &["t", "a"]).unwrap();
    /// let zt = ztrans(&f, Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// assert_eq!(zt.inverse().unwrap().to_string(), "y(k) = T k exp(-T a)^k");
    /// ```
    pub fn inverse(&self) -> Result<SymInverseZ, TfError> {
        let known: Vec<RatFn> = self
            .factors
            .iter()
            .filter(|(f, _)| f.degree() == Some(1))
            .map(|(f, _)| -f.coeff(0))
            .collect();
        // The transfer function's numeric period only labels the domain; the
        // inverse reads the coefficients alone.
        let domain = match self.period.as_constant() {
            Some(q) => Z::with_period(SamplePeriod::try_exact(q)?),
            None => Z::new(1.0),
        };
        let pairs: Vec<Poly<RatFn>> = self
            .factors
            .iter()
            .filter(|(f, _)| f.degree() == Some(2))
            .map(|(f, _)| f.clone())
            .collect();
        inverse_z_sym_factors(&self.to_tf(domain)?, &known, &pairs)
    }

    /// The first `n` samples `f(0), …, f((n-1)T)` by long division of the
    /// result (exact).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// // f(t) = t sampled at T = 1/10: f(kT) = k/10.
    /// let t = RatFn::constant(Q::new(1.into(), 10.into()));
    /// let zt = ztrans(&RatFn::symbol("t"), Symbol::new("t"), &t).unwrap();
    /// let s: Vec<Q> = zt.samples(4).iter().map(|c| c.as_constant().unwrap()).collect();
    /// let want: Vec<Q> = (0..4).map(|k| Q::new(k.into(), 10.into())).collect();
    /// assert_eq!(s, want);
    /// ```
    #[must_use]
    pub fn samples(&self, n: usize) -> Vec<RatFn> {
        let (a, d) = (&self.num, &self.den);
        let dd = d.degree().unwrap_or(0);
        let lead_inv = RatFn::one() / d.leading_coeff();
        let mut out: Vec<RatFn> = Vec::with_capacity(n);
        for k in 0..n {
            let mut s = if k <= dd { a.coeff(dd - k) } else { RatFn::zero() };
            for i in 1..=k.min(dd) {
                s -= d.coeff(dd - i) * out[k - i].clone();
            }
            out.push(s * lead_inv.clone());
        }
        out
    }

    /// The sum of the table's terms before they are put over the common
    /// denominator, as the textbook adds them (problem 4.9.1 (d)):
    /// `T z/(z - 1)^2 + sin(T w) z/(z^2 - 2 cos(T w) z + 1)`; `latex` for LaTeX.
    /// The delay prints as a factor `z^-d` in front.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let f = parse_ratfn("t + sin(w t)", &["t", "w"]).unwrap();
    /// let zt = ztrans(&f, Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// assert_eq!(zt.sum_text(false), "T z/(z - 1)^2 + sin(T w) z/(z^2 - 2 cos(T w) z + 1)");
    /// ```
    #[must_use]
    pub fn sum_text(&self, latex: bool) -> String {
        let mut out = String::new();
        for (i, (n, f, j)) in self.parts.iter().enumerate() {
            // A negative leading coefficient is subtracted: `- z(z - cos)/(…)`.
            let neg = n.leading_coeff().is_negative_display();
            let n = if neg { -n.clone() } else { n.clone() };
            let (nt, ft) =
                if latex { (n.to_latex(), f.to_latex()) } else { (n.to_string(), f.to_string()) };
            let multi = n.coeffs().iter().filter(|c| !c.is_zero()).count() > 1;
            let term = if latex {
                let p = if *j > 1 { format!("\\left({ft}\\right)^{{{j}}}") } else { ft };
                format!("\\frac{{{nt}}}{{{p}}}")
            } else {
                let nt = if multi { format!("({nt})") } else { nt };
                let p = if *j > 1 { format!("({ft})^{j}") } else { format!("({ft})") };
                format!("{nt}/{p}")
            };
            match (i, neg) {
                (0, false) => out.push_str(&term),
                (0, true) => out.push_str(&format!("-{term}")),
                (_, false) => out.push_str(&format!(" + {term}")),
                (_, true) => out.push_str(&format!(" - {term}")),
            }
        }
        if out.is_empty() {
            out.push('0');
        }
        if self.delay > 0 {
            let z = Var::ZInv.power(self.delay, latex);
            out = if self.parts.len() > 1 { format!("{z}({out})") } else { format!("{z} {out}") };
        }
        out
    }

    /// LaTeX: `\frac{T z}{\left(z - 1\right)^{2}}`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// use zplane_tf::ztrans::ztrans;
    /// let zt = ztrans(&RatFn::symbol("t"), Symbol::new("t"), &RatFn::symbol("T")).unwrap();
    /// assert_eq!(zt.latex(), "\\frac{T z}{\\left(z - 1\\right)^{2}}");
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        let num = self.num.to_latex();
        let den = self.den_text(true);
        if den == "1" { num } else { format!("\\frac{{{num}}}{{{den}}}") }
    }

    fn den_text(&self, latex: bool) -> String {
        let mut parts = Vec::new();
        for (f, j) in &self.factors {
            let body = if latex { f.to_latex() } else { f.to_string() };
            let p = match (*j, latex) {
                (1, _) => String::new(),
                (j, true) => format!("^{{{j}}}"),
                (j, false) => format!("^{j}"),
            };
            let paren = self.factors.len() > 1 || *j > 1 || self.delay > 0;
            parts.push(match (paren, latex) {
                (false, _) => body,
                (true, true) => format!("\\left({body}\\right){p}"),
                (true, false) => format!("({body}){p}"),
            });
        }
        if self.delay > 0 {
            let z = Var::Z.power(self.delay, latex);
            parts.push(z);
        }
        if parts.is_empty() { "1".into() } else { parts.concat() }
    }
}

impl fmt::Display for ZTransform {
    /// The textbook's form: the numerator expanded, the denominator as the
    /// product of the table's factors (`Tz/(z - 1)^2`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let num = self.num.to_string();
        let den = self.den_text(false);
        if den == "1" {
            return f.write_str(&num);
        }
        let num = if self.num.coeffs().iter().filter(|c| !c.is_zero()).count() > 1 {
            format!("({num})")
        } else {
            num
        };
        // One factor to a power prints bare (`/(z - 1)^2`); one factor to the
        // first power and products take parentheses.
        let bare = self.factors.len() == 1 && self.factors[0].1 > 1 && self.delay == 0;
        if bare { write!(f, "{num}/{den}") } else { write!(f, "{num}/({den})") }
    }
}

/// `N/D^j` with the power tracked.
struct Frac {
    num: Poly<RatFn>,
    base: Poly<RatFn>,
    j: u32,
}

/// `-T z d/dz (N/D^j) = -T z (N' D - j N D') / D^{j+1}`.
fn times_t(f: Frac, t: &RatFn) -> Frac {
    let z = Poly::x();
    let jd = RatFn::from(i64::from(f.j));
    let inner = &(&f.num.derivative() * &f.base) - &(&f.num * &f.base.derivative()).scale(&jd);
    Frac { num: (&z * &inner).scale(&-t.clone()), base: f.base, j: f.j + 1 }
}

/// The Z-transform of the samples `f(kT)`, `k ≥ 0`, of the signal `f` in the
/// symbol `t`, with the sample period `period` (a symbol or a number).
///
/// See the [module documentation](self) for the signals accepted, the
/// method and its sources. The result is exact.
///
/// # Errors
/// [`TfError::Invalid`] naming the part of the signal that is not supported
/// (`t` in a denominator, `exp(t^2)`, `ln(t)`, a power of `t` above
/// [`MAX_T_POWER`], …) or a zero period.
///
/// # Examples
/// Problem 4.9.1 (d) of the textbook, `r(t) = t + sin(w t)` with `w` and
/// `T` symbolic (independent check: the series in the test
/// `ztrans_sympy`).
/// ```
/// use zplane_sym::{parse_ratfn, RatFn, Symbol};
/// use zplane_tf::ztrans::ztrans;
/// let f = parse_ratfn("t + sin(w t)", &["t", "w"]).unwrap();
/// let zt = ztrans(&f, Symbol::new("t"), &RatFn::symbol("T")).unwrap();
/// assert_eq!(zt.sum_text(false), "T z/(z - 1)^2 + sin(T w) z/(z^2 - 2 cos(T w) z + 1)");
/// assert_eq!(
///     zt.to_string(),
///     "((T + sin(T w))z^3 - (2T cos(T w) + 2 sin(T w))z^2 + (T + sin(T w))z)/((z - 1)^2(z^2 - 2 cos(T w) z + 1))"
/// );
/// ```
pub fn ztrans(f: &RatFn, t: Symbol, period: &RatFn) -> Result<ZTransform, TfError> {
    if period.is_zero() {
        return Err(invalid("the sample period is zero; expected a positive period".into()));
    }
    if period.depends_on(t) {
        return Err(invalid(format!("the sample period {period} depends on the time {t}")));
    }
    let terms = normal_form(f, t)?;
    let betas: Vec<RatFn> = terms.iter().map(|u| u.beta.clone()).collect();
    let omegas: Vec<RatFn> = terms.iter().map(|u| u.omega.clone()).collect();
    let (eb, wb) = (Bases::new(&betas), Bases::new(&omegas));
    let z = Poly::<RatFn>::x();
    let one = Poly::<RatFn>::one();
    // (base polynomial, highest power, summed numerator over base^power)
    let mut groups: Vec<(Poly<RatFn>, u32, Poly<RatFn>)> = Vec::new();
    for u in &terms {
        let rho = match eb.of(&u.beta)? {
            None => RatFn::one(),
            Some((b, n)) => {
                let r = RatFn::exp(b.clone() * period.clone());
                r.checked_pow(n).map_err(|e| invalid(e.to_string()))?
            }
        };
        let frac = match u.osc {
            Osc::One => Frac {
                num: z.clone(),
                base: Poly::from_ascending(vec![-rho.clone(), RatFn::one()]),
                j: 1,
            },
            Osc::Cos | Osc::Sin => {
                let Some((b, n)) = wb.of(&u.omega)? else {
                    return Err(invalid(format!(
                        "internal: no base for the frequency {}",
                        u.omega
                    )));
                };
                let theta = b.clone() * period.clone();
                let (c1, s1) = cos_sin(&theta);
                // cos nθ, sin nθ by the angle-addition recurrence.
                let (mut c, mut s) = (RatFn::one(), RatFn::zero());
                for _ in 0..n {
                    (c, s) = (
                        c.clone() * c1.clone() - s.clone() * s1.clone(),
                        s * c1.clone() + c * s1.clone(),
                    );
                }
                let base = Poly::from_ascending(vec![
                    rho.clone() * rho.clone(),
                    -(RatFn::from(2) * rho.clone() * c.clone()),
                    RatFn::one(),
                ]);
                let num = if u.osc == Osc::Sin {
                    z.scale(&(rho.clone() * s))
                } else {
                    Poly::from_ascending(vec![RatFn::zero(), -(rho.clone() * c), RatFn::one()])
                };
                Frac { num, base, j: 1 }
            }
        };
        let mut frac = frac;
        for _ in 0..u.m {
            frac = times_t(frac, period);
        }
        let num = frac.num.scale(&u.coeff);
        match groups.iter_mut().find(|g| g.0 == frac.base) {
            Some(g) => {
                if frac.j > g.1 {
                    g.2 = &g.2 * &g.0.pow(frac.j - g.1);
                    g.1 = frac.j;
                    g.2 = &g.2 + &num;
                } else {
                    g.2 = &g.2 + &(&num * &g.0.pow(g.1 - frac.j));
                }
            }
            None => groups.push((frac.base, frac.j, num)),
        }
    }
    groups.retain(|g| !g.2.is_zero());
    // Cancel what a group's numerator shares with its base (a sum whose top
    // terms cancel).
    for g in &mut groups {
        while g.1 > 0 {
            match g.2.div_rem(&g.0) {
                Ok((q, r)) if r.is_zero() => {
                    g.2 = q;
                    g.1 -= 1;
                }
                _ => break,
            }
        }
    }
    let mut parts: Vec<(Poly<RatFn>, Poly<RatFn>, u32)> = groups
        .iter()
        .map(|g| (g.2.clone().with_var(Var::Z), g.0.clone().with_var(Var::Z), g.1))
        .collect();
    // The table's order: first-order factors with constant roots (the step's
    // z - 1) first, then the others, then the second-order ones.
    let key = |f: &Poly<RatFn>| (f.degree(), !f.coeffs().iter().all(RatFn::is_constant_value));
    parts.sort_by_key(|p| key(&p.1));
    let mut num = Poly::<RatFn>::zero();
    let mut den = one.clone();
    for (i, g) in groups.iter().enumerate() {
        let mut term = g.2.clone();
        for (k, h) in groups.iter().enumerate() {
            if k != i {
                term = &term * &h.0.pow(h.1);
            }
        }
        num = &num + &term;
        den = &den * &g.0.pow(g.1);
    }
    let mut factors: Vec<(Poly<RatFn>, u32)> =
        groups.into_iter().filter(|g| g.1 > 0).map(|g| (g.0, g.1)).collect();
    // First-order factors first, as the table prints them.
    factors.sort_by_key(|f| key(&f.0));
    let num = num.with_var(Var::Z);
    let den = den.with_var(Var::Z);
    let factors = factors.into_iter().map(|(f, j)| (f.with_var(Var::Z), j)).collect();
    Ok(ZTransform { num, den, factors, parts, delay: 0, period: period.clone() })
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_sym::parse_ratfn;

    fn zt(f: &str) -> Result<ZTransform, TfError> {
        let f = parse_ratfn(f, &["t", "T", "a", "b", "w", "c"]).unwrap();
        ztrans(&f, Symbol::new("t"), &RatFn::symbol("T"))
    }

    fn err(f: &str) -> String {
        match zt(f) {
            Err(TfError::Invalid { message }) => message,
            other => panic!("{f}: expected an error, got {other:?}"),
        }
    }

    // The table's entries as the textbook prints them (section 4.2; Ogata,
    // table 2-1): Z{1} = z/(z-1), Z{t} = Tz/(z-1)^2,
    // Z{t^2} = T^2 z(z+1)/(z-1)^3, Z{e^{-at}} = z/(z - e^{-aT}),
    // Z{t e^{-at}} = T z e^{-aT}/(z - e^{-aT})^2.
    #[test]
    fn table_entries_print_as_the_textbook() {
        assert_eq!(zt("1").unwrap().to_string(), "z/(z - 1)");
        assert_eq!(zt("t").unwrap().to_string(), "T z/(z - 1)^2");
        assert_eq!(zt("t^2").unwrap().to_string(), "(T^2 z^2 + T^2 z)/(z - 1)^3");
        assert_eq!(zt("exp(-a t)").unwrap().to_string(), "z/(z - exp(-T a))");
        assert_eq!(zt("t exp(-a t)").unwrap().to_string(), "T exp(-T a) z/(z - exp(-T a))^2");
        // Z{sin wt} = z sin wT/(z^2 - 2z cos wT + 1).
        assert_eq!(zt("sin(w t)").unwrap().to_string(), "sin(T w) z/(z^2 - 2 cos(T w) z + 1)");
        // Z{cos wt} = z(z - cos wT)/(z^2 - 2z cos wT + 1).
        assert_eq!(
            zt("cos(w t)").unwrap().to_string(),
            "(z^2 - cos(T w) z)/(z^2 - 2 cos(T w) z + 1)"
        );
    }

    // e^{-2at} is r·r with r = e^{-aT}, not a new atom: the denominator of
    // Z{e^{-at} - e^{-2at}} is (z - r^2)(z - r) in the one atom r.
    #[test]
    fn rates_in_one_class_share_an_atom() {
        let z = zt("exp(-a t) - exp(-2 a t)").unwrap();
        let r = RatFn::exp(-(RatFn::symbol("a") * RatFn::symbol("T")));
        let want = Poly::from_roots(&[r.clone() * r.clone(), r]);
        assert_eq!(z.den(), &want.with_var(Var::Z));
        // 1/exp(a t) is exp(-a t), and 1/exp(c) is exp(-c).
        assert_eq!(zt("1/exp(a t)").unwrap(), zt("exp(-a t)").unwrap());
        assert_eq!(zt("1/exp(a t + c)").unwrap(), zt("exp(-a t - c)").unwrap());
    }

    // sin(-x) = -sin x, cos(-x) = cos x: the same atoms either way.
    #[test]
    fn signs_of_frequencies_and_phases_are_normalised() {
        let a = zt("sin(-w t)").unwrap();
        let b = zt("-sin(w t)").unwrap();
        assert_eq!(a, b);
        assert_eq!(zt("cos(w t - c)").unwrap(), zt("cos(c - w t)").unwrap());
    }

    // sin^2 + cos^2 = 1: the product-to-sum expansion makes the sum of the
    // two transforms the step's z/(z - 1).
    #[test]
    fn pythagoras_collapses_to_the_step() {
        assert_eq!(zt("sin(w t)^2 + cos(w t)^2").unwrap(), zt("1").unwrap());
        assert_eq!(zt("t - t").unwrap().to_string(), "0");
    }

    #[test]
    fn delay_multiplies_by_z_to_the_minus_d() {
        let z = zt("1").unwrap().delayed(1);
        assert_eq!(z.to_string(), "z/((z - 1)z)");
        assert_eq!(z.samples(3), vec![RatFn::zero(), RatFn::one(), RatFn::one()]);
        assert_eq!(z.sum_text(false), "z^-1 z/(z - 1)");
    }

    #[test]
    fn unsupported_signals_are_errors_that_name_the_part() {
        assert!(err("1/(t + 1)").contains("t in a denominator (t + 1)"));
        assert!(err("exp(t^2)").contains("exp(t^2)"));
        assert!(err("sqrt(t)").contains("sqrt(t)"));
        assert!(err("ln(t)").contains("ln(t)"));
        assert!(err("exp(sin(t))").contains("not of the form b t + c"));
        assert!(err("t^21").contains("above 20"));
        assert!(err("sin(t)^21").contains("more than 20"));
        assert!(err("exp(-t) - exp(-1.000001 t)").contains("multiples above 1000"));
        let f = parse_ratfn("t", &["t"]).unwrap();
        let bad = ztrans(&f, Symbol::new("t"), &RatFn::zero());
        assert!(matches!(bad, Err(TfError::Invalid { .. })));
        let bad = ztrans(&f, Symbol::new("t"), &f);
        assert!(matches!(bad, Err(TfError::Invalid { .. })));
    }

    // Oscillating factors: the table's pairs back, Z{sin kθ} ↔ sin kθ,
    // Z{ρ^k cos kθ} ↔ ρ^k cos kθ, with ρ = e^{-aT}, θ = wT.
    #[test]
    fn inverse_of_an_oscillation_is_the_table_pair() {
        assert_eq!(zt("sin(w t)").unwrap().inverse().unwrap().expr(), "sin(k T w)");
        assert_eq!(zt("cos(w t)").unwrap().inverse().unwrap().expr(), "cos(k T w)");
        assert_eq!(
            zt("exp(-a t) cos(w t)").unwrap().inverse().unwrap().expr(),
            "exp(-T a)^k cos(k T w)"
        );
        assert_eq!(zt("t + sin(w t)").unwrap().inverse().unwrap().expr(), "T k + sin(k T w)");
    }
}
