//! The numeric conversions: zoh, impulse, foh by residues with exactly mapped
//! poles, tustin by the bilinear substitution, matched by pole-zero mapping.
//!
//! Every method works on a factored view of G(s): its poles with exact
//! multiplicities (see [`roots_with_mult`]), mapped exactly to `z = e^{pT}`, and the
//! numerator as a product of factors. The residue path (`residue`) gives the
//! discrete numerator; the discrete gain is then fixed by the low-frequency
//! gain, which the factored forms give to rounding:
//!
//! ```text
//! lim_{s→0} s^ν G(s) = lim_{z→1} ((z-1)/T)^ν G(z)        (ν = integrators − differentiators)
//! ```
//!
//! This holds for zoh and foh (both reproduce polynomial inputs of low degree
//! exactly, so the leading low-frequency term is kept) and is the matching
//! rule of `matched`.

use num_complex::Complex64;
use zplane_poly::{FieldCoeff, Poly, PolyError, RootMethod};

use super::residue::{ZPole, assemble, laurent, pole_numerator};
use super::{C2dError, C2dMethod, Zpk};

/// The roots of `p` with multiplicities decided exactly on its binary
/// coefficients ([`Poly::roots_exact_multiplicity`]), as `(root,
/// multiplicity)`: by `method` [`RootMethod::Companion`] for continuous
/// poles (its residual-checked Newton steps split a rounded double pole
/// least, and the residue method divides by that split), by the `O(n²)`
/// Aberth iteration ([`RootMethod::Auto`]) for discrete zeros (a degree-30
/// zoh numerator costs a fraction of a dense eigenproblem). The zero
/// polynomial (a zero numerator, whose gain is 0) has none.
pub(crate) fn roots_with_mult(
    p: &Poly<f64>,
    method: RootMethod,
) -> Result<Vec<(Complex64, usize)>, C2dError> {
    if p.is_zero() {
        return Ok(Vec::new());
    }
    let r = p.roots_exact_multiplicity(method).map_err(root_error)?;
    Ok(r.into_iter().map(|r| (r.value, r.multiplicity)).collect())
}

/// The roots of `p` with multiplicities as numerically verified clusters
/// (zplane-poly's default grouping: a cluster counts as one multiple root
/// only if its refined centroid is a root of `p^(m-1)` to rounding level).
/// For rounded coefficients of a repeated root, where the exact test of
/// [`roots_with_mult`] sees distinct roots: the discrete poles of `d2c`.
pub(crate) fn clustered_roots(p: &Poly<f64>) -> Result<Vec<(Complex64, usize)>, C2dError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    Ok(p.roots().map_err(root_error)?.into_iter().map(|r| (r.value, r.multiplicity)).collect())
}

/// A root finder's error in c2d's terms: a coefficient that is not finite
/// is named as a polynomial coefficient; the others pass through.
fn root_error(e: PolyError) -> C2dError {
    match e {
        PolyError::NotFinite => C2dError::NotFinite { what: "polynomial coefficient" },
        e => C2dError::Poly(e),
    }
}

/// A delay split as `θ = N T + Δ T`, `0 ≤ Δ < 1`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct DelaySplit {
    /// Whole samples `N`.
    pub(crate) whole: usize,
    /// `μ = 1 - Δ` when `Δ > 0` (the modified transform's parameter).
    pub(crate) mu: Option<f64>,
}

/// Splits `θ/T`; a ratio within `1e-9` of an integer counts as a whole number
/// of samples (so `0.3/0.1` is 3 samples, not 2 and 0.9999…).
pub(crate) fn split_delay(delay: f64, t: f64) -> DelaySplit {
    let r = delay / t;
    let n = r.round();
    if (r - n).abs() <= 1e-9 * r.max(1.0) {
        return DelaySplit { whole: n as usize, mu: None };
    }
    let whole = r.floor();
    DelaySplit { whole: whole as usize, mu: Some(1.0 - (r - whole)) }
}

/// The result of a residue conversion before the gain fix: discrete numerator
/// and discrete poles (for numeric kinds: complex coefficients of a real polynomial).
pub(crate) struct Discrete<C> {
    pub(crate) num: Poly<C>,
    pub(crate) poles: Vec<(C, usize)>,
    /// Extra poles at z = 0 (from the holds' `1/z` and the delay's `z^-N`).
    pub(crate) z_poles: usize,
}

/// Zoh, impulse or foh of `G = ∏ factors / ∏ (s - p_i)^{m_i}` by residues,
/// with `μ` for the modified transform (fractional delay).
pub(crate) fn residue_convert(
    num_factors: &[Poly<Complex64>],
    poles: &[(Complex64, usize)],
    t: f64,
    method: C2dMethod,
    delay: DelaySplit,
) -> Discrete<Complex64> {
    let mu = delay.mu.unwrap_or(0.0);
    let exp = |p: &Complex64| ((p * t).exp(), (p * (mu * t)).exp());
    let mu_c = delay.mu.map(|m| Complex64::new(m, 0.0));
    let mut d = residue_convert_in(
        num_factors,
        poles,
        &Complex64::new(t, 0.0),
        method,
        mu_c.as_ref(),
        &exp,
    );
    d.z_poles += delay.whole;
    d
}

/// The generic body of [`residue_convert`]: `exp(p)` returns `(e^{pT}, e^{pμT})`.
pub(crate) fn residue_convert_in<C: FieldCoeff>(
    num_factors: &[Poly<C>],
    poles: &[(C, usize)],
    t: &C,
    method: C2dMethod,
    mu: Option<&C>,
    exp: &dyn Fn(&C) -> (C, C),
) -> Discrete<C> {
    let hold = match method {
        C2dMethod::Zoh => 1,
        C2dMethod::Foh => 2,
        _ => 0,
    };
    // F(s) = G(s) / s^hold: merge the hold's poles at 0 with G's integrators.
    let mut fpoles: Vec<(C, usize)> = poles.to_vec();
    let mut zero_pole = fpoles.iter().position(|(p, _)| p.is_zero());
    if hold > 0 {
        match zero_pole {
            Some(i) => fpoles[i].1 += hold,
            None => {
                fpoles.push((C::zero(), hold));
                zero_pole = Some(fpoles.len() - 1);
            }
        }
    }
    let zpoles: Vec<ZPole<C>> = fpoles
        .iter()
        .enumerate()
        .map(|(i, (p, mult))| {
            // The pole at 0 maps to exactly 1 in every field.
            let (q, q_mu) =
                if Some(i) == zero_pole || p.is_zero() { (C::one(), C::one()) } else { exp(p) };
            ZPole { mult: *mult, q, q_mu }
        })
        .collect();
    let mut numerators = Vec::with_capacity(zpoles.len());
    for (i, zp) in zpoles.iter().enumerate() {
        let r = laurent(num_factors, &fpoles, i);
        numerators.push(pole_numerator(zp, &r, t, mu));
    }
    // Plain transforms carry a factor z that the hold's 1/z removes; the
    // modified transform has already absorbed its z^-1, so the hold's 1/z
    // stays as a pole at 0.
    let drop_z = if hold > 0 && mu.is_none() { 1 } else { 0 };
    let (mut num, den) = assemble(&zpoles, &numerators, hold, zero_pole, drop_z);
    let den_z = den.valuation();
    if method == C2dMethod::Foh {
        num = num.scale(&t.inv());
    }
    let mut z_poles = den_z;
    if hold > 0 && mu.is_some() {
        z_poles += 1;
    }
    let mut dpoles: Vec<(C, usize)> = Vec::new();
    for (j, zp) in zpoles.iter().enumerate() {
        let e = if Some(j) == zero_pole { zp.mult - hold } else { zp.mult };
        if e > 0 {
            dpoles.push((zp.q.clone(), e));
        }
    }
    // A pole whose image e^{pT} underflowed to 0 (e^{-1000}) is one of the
    // poles above, and also a root of `den` at z = 0: counted once, as the
    // pole it is, not again as a delay.
    let underflowed: usize = dpoles.iter().filter(|(q, _)| q.is_zero()).map(|(_, m)| m).sum();
    z_poles = z_poles.saturating_sub(underflowed);
    // Where G(z) vanishes at z = ∞ exactly (its first sample is zero), the
    // numerator degree is below the denominator's: zoh of a strictly proper
    // G (the step response starts at 0), impulse of relative degree ≥ 2
    // (g(0+) = 0), and every modified transform (the first sample precedes
    // the delayed response). Higher coefficients are rounding residue of
    // exact cancellations (exactly zero in exact fields).
    let rel_degree = poles.iter().map(|(_, m)| m).sum::<usize>() as isize
        - num_factors.iter().map(|f| f.degree_i().max(0)).sum::<isize>();
    let den_degree = dpoles.iter().map(|(_, m)| m).sum::<usize>() + z_poles;
    let max_degree = num_degree_cap(method, rel_degree, den_degree, mu.is_some());
    if num.degree().is_some_and(|d| d > max_degree) {
        num = Poly::from_ascending(num.coeffs()[..=max_degree].to_vec());
    }
    Discrete { num, poles: dpoles, z_poles }
}

/// The highest numerator degree of an exact zoh/foh/impulse result.
pub(crate) fn num_degree_cap(
    method: C2dMethod,
    rel_degree: isize,
    den_degree: usize,
    fractional: bool,
) -> usize {
    let vanishes_at_infinity = fractional
        || match method {
            C2dMethod::Zoh => rel_degree >= 1,
            C2dMethod::Impulse => rel_degree >= 2,
            _ => false,
        };
    if vanishes_at_infinity { den_degree.saturating_sub(1) } else { den_degree }
}

/// `∏ (z - r)^m` over complex roots, with real parts taken (real input).
pub(crate) fn poly_from_roots(roots: &[(Complex64, usize)]) -> Poly<f64> {
    // Ascending coefficients, multiplied by (x - r) in place.
    let mut acc = vec![Complex64::new(1.0, 0.0)];
    for &(r, m) in roots {
        for _ in 0..m {
            acc.push(Complex64::new(0.0, 0.0));
            for i in (1..acc.len()).rev() {
                acc[i] = acc[i - 1] - r * acc[i];
            }
            acc[0] = -r * acc[0];
        }
    }
    Poly::from_ascending(acc.into_iter().map(|c| c.re).collect::<Vec<f64>>())
}

/// The product `∏ (x0 - r)^m`.
fn prod_at(x0: Complex64, roots: &[(Complex64, usize)]) -> Complex64 {
    roots.iter().fold(Complex64::new(1.0, 0.0), |acc, &(r, m)| acc * (x0 - r).powi(m as i32))
}

/// The low-frequency gain of a factored continuous G: `lim s^ν G(s)`, and `ν`.
pub(crate) fn low_freq_gain_s(
    k: f64,
    zeros: &[(Complex64, usize)],
    poles: &[(Complex64, usize)],
) -> (Complex64, i64) {
    let mut nu = 0i64;
    let mut g = Complex64::new(k, 0.0);
    for &(z, m) in zeros {
        if z.norm() == 0.0 {
            nu -= m as i64;
        } else {
            g *= (-z).powi(m as i32);
        }
    }
    for &(p, m) in poles {
        if p.norm() == 0.0 {
            nu += m as i64;
        } else {
            g /= (-p).powi(m as i32);
        }
    }
    (g, nu)
}

/// `lim_{z→1} ((z-1)/T)^ν · ∏(z - zeros)/∏(z - poles)` of a discrete factored
/// form with unit gain, where `ν` is the count of poles minus zeros at z = 1.
fn low_freq_gain_z(
    zeros: &[(Complex64, usize)],
    poles: &[(Complex64, usize)],
    t: f64,
) -> Complex64 {
    let one = Complex64::new(1.0, 0.0);
    let is_one = |r: &Complex64| *r == one;
    let mut g = one;
    let mut nu = 0i64;
    for &(z, m) in zeros {
        if is_one(&z) {
            nu -= m as i64;
        } else {
            g *= (one - z).powi(m as i32);
        }
    }
    for &(p, m) in poles {
        if is_one(&p) {
            nu += m as i64;
        } else {
            g /= (one - p).powi(m as i32);
        }
    }
    g * t.powi(-nu as i32)
}

/// A factored continuous G(s) (numerator zeros with multiplicities, poles,
/// gain `k` so that `G = k ∏(s - z)/∏(s - p)`), from polynomials.
pub(crate) struct FactoredS {
    pub(crate) k: f64,
    pub(crate) zeros: Vec<(Complex64, usize)>,
    pub(crate) poles: Vec<(Complex64, usize)>,
}

pub(crate) fn factor_s(num: &Poly<f64>, den: &Poly<f64>) -> Result<FactoredS, C2dError> {
    Ok(FactoredS {
        k: num.leading_coeff() / den.leading_coeff(),
        zeros: roots_with_mult(num, RootMethod::Companion)?,
        poles: roots_with_mult(den, RootMethod::Companion)?,
    })
}

/// The discrete factored result: zeros from the numerator's roots, poles as
/// mapped, and the gain fixed by the low-frequency rule (zoh, foh) or by the
/// numerator's leading coefficient (impulse).
pub(crate) fn finish_zpk(
    d: Discrete<Complex64>,
    g: &FactoredS,
    t: f64,
    method: C2dMethod,
) -> Result<Zpk, C2dError> {
    let num_re = d.num.map(|c| c.re);
    let zeros =
        if num_re.is_zero() { Vec::new() } else { roots_with_mult(&num_re, RootMethod::Auto)? };
    let mut poles = d.poles;
    if d.z_poles > 0 {
        poles.push((Complex64::new(0.0, 0.0), d.z_poles));
    }
    let lead = (!num_re.is_zero()).then(|| num_re.leading_coeff());
    Ok(finish_with_zeros(&zeros, &poles, lead, g, t, method))
}

/// [`finish_zpk`] with the zeros known: `lead` is the numerator's leading
/// coefficient (`None` for the zero numerator), the impulse gain.
pub(crate) fn finish_with_zeros(
    zeros: &[(Complex64, usize)],
    poles: &[(Complex64, usize)],
    lead: Option<f64>,
    g: &FactoredS,
    t: f64,
    method: C2dMethod,
) -> Zpk {
    // The low-frequency rule holds where the hold reproduces the input's
    // leading low-frequency term: ν ≥ 0 (for a differentiator,
    // zoh of s/(s+1)^2 gives T² e^{-T}/(1 - e^{-T})² ≠ 1 there).
    let (gs, nu) = low_freq_gain_s(g.k, &g.zeros, &g.poles);
    let gain = match (method, lead) {
        (C2dMethod::Zoh | C2dMethod::Foh, Some(_)) if nu >= 0 => {
            let gz = low_freq_gain_z(zeros, poles, t);
            (gs / gz).re
        }
        (_, lead) => lead.unwrap_or(0.0),
    };
    Zpk::from_multiplicities(zeros, poles, gain)
}

/// Matched pole-zero mapping (see [`C2dMethod::Matched`]).
pub(crate) fn matched(g: &FactoredS, rel_degree: usize, t: f64) -> Zpk {
    let map = |v: &[(Complex64, usize)]| -> Vec<(Complex64, usize)> {
        v.iter().map(|&(r, m)| ((r * t).exp(), m)).collect()
    };
    let mut zeros = map(&g.zeros);
    if rel_degree > 1 {
        zeros.push((Complex64::new(-1.0, 0.0), rel_degree - 1));
    }
    let poles = map(&g.poles);
    let (gs, _) = low_freq_gain_s(g.k, &g.zeros, &g.poles);
    let gz = low_freq_gain_z(&zeros, &poles, t);
    Zpk::from_multiplicities(&zeros, &poles, (gs / gz).re)
}

/// Evaluates a factored form at a point (for tests and gain checks).
pub(crate) fn eval_factored(
    k: f64,
    zeros: &[(Complex64, usize)],
    poles: &[(Complex64, usize)],
    x: Complex64,
) -> Complex64 {
    prod_at(x, zeros) / prod_at(x, poles) * k
}

/// Checks a factored G(s) for a conversion: period, delay, finite zeros,
/// poles and gain, and properness for the method; the numerator and
/// denominator degrees.
pub(crate) fn check_zpk(
    g: &super::Zpk,
    t: f64,
    opts: &super::C2dOptions,
) -> Result<(usize, usize), C2dError> {
    super::error::check_period(t)?;
    super::error::check_delay(opts.delay)?;
    if !g.gain.is_finite()
        || g.zeros.iter().chain(&g.poles).any(|r| !r.re.is_finite() || !r.im.is_finite())
    {
        return Err(C2dError::NotFinite { what: "zero, pole or gain" });
    }
    let (nd, dd) = (g.zeros.len(), g.poles.len());
    super::check_proper(opts.method, nd, dd, g.gain == 0.0)?;
    Ok((nd, dd))
}

/// Whether the partial-fraction numerator of a factored G(s) loses more
/// than about `1e-9` relative to cancellation: `∏ min(|p T|, 1)` over the
/// non-zero poles (with multiplicity) below `1e-7`.
pub(crate) fn residue_sum_cancels(f: &FactoredS, t: f64) -> bool {
    let mut log = 0.0;
    for &(p, m) in &f.poles {
        let x = p.norm() * t;
        if x > 0.0 && x < 1.0 {
            log += m as f64 * x.log10();
        }
    }
    log < -7.0
}

/// The poles of a factored G(s) mapped as every hold method maps them:
/// `e^{pT}`, and exactly 1 for `p = 0`.
pub(crate) fn mapped_poles(f: &FactoredS, t: f64) -> Vec<(Complex64, usize)> {
    let one = Complex64::new(1.0, 0.0);
    f.poles
        .iter()
        .map(|&(p, m)| (if p == Complex64::new(0.0, 0.0) { one } else { (p * t).exp() }, m))
        .collect()
}

/// The residue conversion of a factored G(s): gain and zeros as linear
/// factors, poles as given.
pub(crate) fn residue_convert_zpk(
    gain: f64,
    f: &FactoredS,
    t: f64,
    method: C2dMethod,
    mu: Option<f64>,
) -> Discrete<Complex64> {
    let mut factors: Vec<Poly<Complex64>> = vec![Poly::constant(Complex64::new(gain, 0.0))];
    for &(z, m) in &f.zeros {
        for _ in 0..m {
            factors.push(Poly::linear_root(z));
        }
    }
    residue_convert(&factors, &f.poles, t, method, DelaySplit { whole: 0, mu })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delay_split() {
        let d = split_delay(0.3, 0.1);
        assert_eq!((d.whole, d.mu), (3, None));
        let d = split_delay(0.25, 0.1);
        assert_eq!(d.whole, 2);
        assert!((d.mu.unwrap() - 0.5).abs() < 1e-12);
    }
}
