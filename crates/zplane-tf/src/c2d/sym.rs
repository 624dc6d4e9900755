//! Exact and symbolic conversion: the residue rule over rational functions in
//! named symbols, with the discrete poles as exponential atoms `e^{pT}`.
//!
//! The denominator of G(s) must split into linear factors over the
//! coefficient field: poles at `s = 0` (its low zero coefficients) and the
//! square-free factors of the rest (Yun's algorithm, exact), each of degree
//! one, or (for constant coefficients) with all its roots rational, found
//! by factoring over Q. That covers the textbook's forms `K/(s(s + a))`, `a^2/(s(s + a)^2)`
//! and `1/(L_p s + R_p)`; an irreducible quadratic (complex poles) has no
//! symbolic root here and is reported. A pole at 0 maps to exactly 1, so a
//! plant whose poles are all at the origin (`K_T/(J_m s^2)`) converts with no
//! atom at all.

use zplane_poly::{FieldCoeff, Poly, Q};
use zplane_sym::RatFn;

use super::methods::residue_convert_in;
use super::{C2dError, C2dMethod, C2dOptions, check_proper, difference, tustin};
use crate::{S, SamplePeriod, Tf, Z};

/// The poles of `den` with multiplicities, when it splits into linear factors.
fn linear_poles(den: &Poly<RatFn>) -> Result<Vec<(RatFn, usize)>, C2dError> {
    let (v, rest) = den.strip_zero_roots();
    let mut out = Vec::new();
    if v > 0 {
        out.push((RatFn::zero_value(), v));
    }
    if rest.degree().unwrap_or(0) == 0 {
        return Ok(out);
    }
    for (f, m) in rest.square_free() {
        if f.degree() != Some(1) {
            // A factor with constant coefficients splits over Q when its
            // roots are rational: (s + 1)(s + 10) arrives multiplied out.
            if let Some(roots) = rational_split(&f) {
                out.extend(roots.into_iter().map(|r| (RatFn::from(r), m)));
                continue;
            }
            return Err(C2dError::Unsupported {
                method: C2dMethod::Zoh,
                reason: "a symbolic denominator must split into linear factors (s - p); \
                         an irreducible factor of higher degree has no symbolic pole here",
            });
        }
        // f = s - p (monic)
        out.push((-f.coeff(0) / f.coeff(1), m));
    }
    Ok(out)
}

/// The roots of a square-free `f` with constant coefficients, when they are
/// all rational (exact factorisation over Q); `None` otherwise.
fn rational_split(f: &Poly<RatFn>) -> Option<Vec<Q>> {
    let q: Vec<Q> = f.coeffs().iter().map(RatFn::as_constant).collect::<Option<_>>()?;
    let roots = Poly::from_ascending(q).rational_roots();
    let found: usize = roots.iter().map(|(_, m)| m).sum();
    (Some(found) == f.degree()).then(|| roots.into_iter().map(|(r, _)| r).collect())
}

/// Converts `num(s)/den(s)` with symbolic (or exact) coefficients to a pulse
/// transfer function `num(z)/den(z)` (monic, gcd-cancelled), the sample period
/// `t` being itself symbolic or a constant.
///
/// Methods: `zoh`, `impulse` and `foh` by residues, with `e^{pT}` atoms for
/// the poles; `tustin` by the exact bilinear substitution (no prewarping);
/// `forward` and `backward` by the exact substitutions `s = (z-1)/T` and
/// `s = (z-1)/(T z)` (any denominator: no poles are needed; the backward
/// difference takes an improper G(s) too).
///
/// # Errors
/// [`C2dError::Improper`], [`C2dError::NotStrictlyProper`] (not for
/// `impulse`, which takes a direct term as the sample at `k = 0`),
/// [`C2dError::ZeroDenominator`]; [`C2dError::Unsupported`] for a denominator
/// that does not split into linear factors, for `matched`, for prewarping and
/// for dead time.
///
/// # Examples
/// Seed 000, A-2: the RL circuit `1/(L_p s + R_p)` with a ZOH is
/// `(1/R_p)(1 - e^{-R_p T/L_p})/(z - e^{-R_p T/L_p})`.
/// ```
/// use zplane_poly::Poly;
/// use zplane_sym::RatFn;
/// use zplane_tf::c2d::{c2d_sym, C2dOptions};
/// let (lp, rp, t) = (RatFn::symbol("L_p"), RatFn::symbol("R_p"), RatFn::symbol("T"));
/// let den = Poly::from_descending([lp.clone(), rp.clone()]);
/// let (num, den) = c2d_sym(&Poly::one(), &den, &t, &C2dOptions::default()).unwrap();
/// let e = RatFn::exp(-(&rp * &t) / &lp);
/// assert_eq!(num, Poly::constant((RatFn::one_value() - &e) / &rp));
/// assert_eq!(den, Poly::from_descending([RatFn::one_value(), -e]));
/// ```
pub fn c2d_sym(
    num: &Poly<RatFn>,
    den: &Poly<RatFn>,
    t: &RatFn,
    opts: &C2dOptions,
) -> Result<(Poly<RatFn>, Poly<RatFn>), C2dError> {
    if den.is_zero() {
        return Err(C2dError::ZeroDenominator);
    }
    let method = opts.method;
    if opts.delay != 0.0 {
        return Err(C2dError::Unsupported {
            method,
            reason: "dead time needs numeric conversion (c2d)",
        });
    }
    if method == C2dMethod::Impulse {
        // D + Z{G_sp} for a biproper G = D + G_sp (C2dMethod::Impulse); the
        // sum stays in lowest terms: gcd(n + D d, d) = gcd(n, d).
        if let Some((direct, r)) = super::split_direct(num, den) {
            let (n, d) = c2d_sym(&r, den, t, opts)?;
            return Ok((&n + &d.scale(&direct), d));
        }
    }
    let (nd, dd) = (num.degree().unwrap_or(0), den.degree().unwrap_or(0));
    check_proper(method, nd, dd, num.is_zero())?;
    if num.is_zero() {
        return Ok((Poly::zero(), Poly::one()));
    }
    let (n, d) = match method {
        C2dMethod::Tustin => {
            if opts.prewarp.is_some() {
                return Err(C2dError::Unsupported {
                    method,
                    reason: "prewarping needs numeric conversion (c2d)",
                });
            }
            tustin(num, den, RatFn::from(2) / t.clone())
        }
        C2dMethod::Forward | C2dMethod::Backward => difference(num, den, t.clone(), method)?,
        C2dMethod::Zoh | C2dMethod::Foh | C2dMethod::Impulse => {
            let poles = linear_poles(den).map_err(|e| match e {
                C2dError::Unsupported { reason, .. } => C2dError::Unsupported { method, reason },
                e => e,
            })?;
            return residue_sym(num, &den.leading_coeff(), &poles, t, method);
        }
        _ => return Err(C2dError::Unsupported { method, reason: "not available symbolically" }),
    };
    Ok(normalise(n, d))
}

fn residue_sym(
    num: &Poly<RatFn>,
    lead: &RatFn,
    poles: &[(RatFn, usize)],
    t: &RatFn,
    method: C2dMethod,
) -> Result<(Poly<RatFn>, Poly<RatFn>), C2dError> {
    let factor = num.scale(&lead.inv());
    if let Some(r) = rational_poles(&factor, poles, t, method) {
        return Ok(r);
    }
    Ok(residue_rule(factor, poles, t, method))
}

/// The residue rule over rational functions ([`residue_convert_in`]) for
/// `G = factor / ∏ (s - p)^m`, in lowest terms with a monic denominator.
fn residue_rule(
    factor: Poly<RatFn>,
    poles: &[(RatFn, usize)],
    t: &RatFn,
    method: C2dMethod,
) -> (Poly<RatFn>, Poly<RatFn>) {
    let atoms = pole_atoms(poles, t);
    let exp = |p: &RatFn| {
        let q = atoms.iter().find(|(x, _)| x == p).map(|(_, q)| q.clone());
        (q.unwrap_or_else(|| RatFn::exp(p.clone() * t.clone())), RatFn::one_value())
    };
    let dz = residue_convert_in(&[factor], poles, t, method, None, &exp);
    let mut zden = Poly::one();
    for (q, m) in &dz.poles {
        zden = &zden * &Poly::linear_root(q.clone()).pow(*m as u32);
    }
    // The denominator is ∏ (z - q)^m z^k by construction: its only possible
    // common factors with the numerator are those (z - q) and z, tested
    // exactly, with no gcd over the rational functions (which cost minutes
    // at order 50).
    let mut roots: Vec<RatFn> = dz.poles.iter().map(|(q, _)| q.clone()).collect();
    roots.push(RatFn::zero_value());
    normalise_at(dz.num, zden.shift_up(dz.z_poles), &roots)
}

/// [`samples::exact_rational_poles`](super::samples) where the numerator,
/// the poles and the period are all rational: the same exact result as the
/// residue rule below, from the structure of the samples instead of
/// rational-function arithmetic (`O(n^2)` sparse products, not `O(n^3)`
/// operations on rational functions: `1/(s + 1)^100` in milliseconds).
fn rational_poles(
    num: &Poly<RatFn>,
    poles: &[(RatFn, usize)],
    t: &RatFn,
    method: C2dMethod,
) -> Option<(Poly<RatFn>, Poly<RatFn>)> {
    let t = t.as_constant()?;
    let num = Poly::from_ascending(
        num.coeffs().iter().map(RatFn::as_constant).collect::<Option<Vec<Q>>>()?,
    );
    let poles: Vec<(Q, usize)> =
        poles.iter().map(|(p, m)| Some((p.as_constant()?, *m))).collect::<Option<_>>()?;
    super::samples::exact_rational_poles(&num, &poles, &t, method)
}

/// The discrete poles `e^{pT}` of the poles `p`, as `(p, e^{pT})`, built by
/// the expression parser's rule for exponentials
/// ([`canonical_all`](zplane_sym::real::canonical_all)): exponentials whose
/// arguments are rational multiples of one another are powers of one
/// generator, so `1/((s + 1)(s + 2)(s + 3))` at `T = 0.1` has the poles
/// `exp(-0.1)`, `exp(-0.1)^2`, `exp(-0.1)^3`, and its pulse transfer
/// function is in powers of the fewest atoms (the same normal form as the
/// parsed text `exp(-0.2)`), not products such as `exp(-0.1) exp(-0.2)`.
fn pole_atoms(poles: &[(RatFn, usize)], t: &RatFn) -> Vec<(RatFn, RatFn)> {
    let args: Vec<RatFn> = poles.iter().map(|(p, _)| RatFn::exp(p.clone() * t.clone())).collect();
    // The rule fails only where a reduced denominator is zero, which a lone
    // exponential cannot be; the atoms are then kept as they are (exact,
    // only not combined).
    let q = zplane_sym::real::canonical_all(&args).unwrap_or(args);
    poles.iter().map(|(p, _)| p.clone()).zip(q).collect()
}

/// [`normalise`] for a denominator whose roots are among `roots`: each
/// `(z - q)` is divided out of both while both vanish at `q` (exact zero
/// tests), then the denominator is made monic.
fn normalise_at<C: FieldCoeff>(n: Poly<C>, d: Poly<C>, roots: &[C]) -> (Poly<C>, Poly<C>) {
    let (mut n, mut d) = (n, d);
    for q in roots {
        while n.degree().unwrap_or(0) > 0
            && d.degree().unwrap_or(0) > 0
            && n.eval(q).is_zero()
            && d.eval(q).is_zero()
        {
            let lin = Poly::linear_root(q.clone());
            match (n.div_exact(&lin), d.div_exact(&lin)) {
                (Ok(a), Ok(b)) => (n, d) = (a, b),
                _ => break,
            }
        }
    }
    let lc = d.leading_coeff();
    (n.scale(&lc.inv()), d.monic())
}

/// [`c2d_sym`] for `G(s) = num(s) / (lead · ∏ (s - p)^m)` with the poles
/// given, for denominators whose linear factors the square-free
/// decomposition cannot separate (distinct symbolic poles such as
/// `(s + a)(s + 2a)`): zoh, foh and impulse.
///
/// # Errors
/// [`C2dError::Improper`], [`C2dError::NotStrictlyProper`], and
/// [`C2dError::Unsupported`] for the other methods.
///
/// # Examples
/// ```
/// use zplane_poly::Poly;
/// use zplane_sym::RatFn;
/// use zplane_tf::c2d::{c2d_sym_poles, C2dMethod, C2dOptions};
/// // Z{1/((s + a)(s + 2a))}
/// let a = RatFn::symbol("a");
/// let poles = [(-a.clone(), 1), (RatFn::from(-2) * a.clone(), 1)];
/// let o = C2dOptions { method: C2dMethod::Impulse, ..Default::default() };
/// let (n, d) = c2d_sym_poles(&Poly::one(), &RatFn::one_value(), &poles, &RatFn::symbol("T"), &o).unwrap();
/// assert_eq!(d.degree(), Some(2));
/// assert_eq!(n.coeff(0), RatFn::zero_value());
/// ```
pub fn c2d_sym_poles(
    num: &Poly<RatFn>,
    lead: &RatFn,
    poles: &[(RatFn, usize)],
    t: &RatFn,
    opts: &C2dOptions,
) -> Result<(Poly<RatFn>, Poly<RatFn>), C2dError> {
    let method = opts.method;
    if opts.delay != 0.0 {
        return Err(C2dError::Unsupported {
            method,
            reason: "dead time needs numeric conversion (c2d)",
        });
    }
    let dd: usize = poles.iter().map(|(_, m)| m).sum();
    check_proper(method, num.degree().unwrap_or(0), dd, num.is_zero())?;
    if num.is_zero() {
        return Ok((Poly::zero(), Poly::one()));
    }
    match method {
        C2dMethod::Zoh | C2dMethod::Foh | C2dMethod::Impulse => {
            residue_sym(num, lead, poles, t, method)
        }
        _ => Err(C2dError::Unsupported {
            method,
            reason: "give the expanded denominator to c2d_sym",
        }),
    }
}

/// Cancels the gcd and makes the denominator monic.
fn normalise<C: FieldCoeff>(n: Poly<C>, d: Poly<C>) -> (Poly<C>, Poly<C>) {
    let (n, d) = if n.degree().unwrap_or(0) > 0 && d.degree().unwrap_or(0) > 0 {
        let g = n.gcd(&d);
        if g.degree().unwrap_or(0) > 0 {
            (n.div_exact(&g).unwrap_or(n), d.div_exact(&g).unwrap_or(d))
        } else {
            (n, d)
        }
    } else {
        (n, d)
    };
    let lc = d.leading_coeff();
    (n.scale(&lc.inv()), d.monic())
}

/// The exact conversion of an exact G(s) with an exact sample period: the
/// result's coefficients are rational functions of the atoms `e^{pT}` (which
/// are constants such as `exp(-1/10)`), and exact rationals when every pole is
/// at `s = 0`.
///
/// # Errors
/// As [`c2d_sym`]; [`C2dError::BadSamplePeriod`] for `t ≤ 0`.
///
/// # Examples
/// Example 4.4.1: `2/(2s + 1)`, `T = 1/5`: `2(1 - e^{-1/10})/(z - e^{-1/10})`.
/// ```
/// use zplane_poly::Q;
/// use zplane_tf::c2d::{c2d_exact, C2dOptions};
/// use zplane_tf::{Tf, S};
/// let g: Tf<S, Q> = Tf::parse("2/(2s + 1)", S).unwrap();
/// let gz = c2d_exact(&g, &Q::new(1.into(), 5.into()), &C2dOptions::default()).unwrap();
/// let e = zplane_sym::RatFn::exp(zplane_sym::RatFn::from(Q::new((-1).into(), 10.into())));
/// assert_eq!(gz.den(), &zplane_poly::Poly::linear_root(e.clone()));
/// assert_eq!(gz.num().coeff(0), zplane_sym::RatFn::from(2) * (zplane_sym::RatFn::one_value() - e));
/// ```
pub fn c2d_exact(g: &Tf<S, Q>, t: &Q, opts: &C2dOptions) -> Result<Tf<Z, RatFn>, C2dError> {
    let period = SamplePeriod::try_exact(t.clone())?;
    let num = g.num().map(|c| RatFn::from(c.clone()));
    let den = g.den().map(|c| RatFn::from(c.clone()));
    let (n, d) = c2d_sym(&num, &den, &RatFn::from(t.clone()), opts)?;
    // c2d_sym's result is already in lowest terms (monic, common factors cancelled).
    Ok(Tf::new_unreduced(n, d, Z::with_period(period))?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrator_chain_is_rational() {
        // Z{1/s^2} with ZOH: T^2 (z + 1)/(2 (z - 1)^2), T = 1/10: no atom.
        let t = RatFn::from(Q::new(1.into(), 10.into()));
        let den =
            Poly::from_descending([RatFn::one_value(), RatFn::zero_value(), RatFn::zero_value()]);
        let (n, d) = c2d_sym(&Poly::one(), &den, &t, &C2dOptions::default()).unwrap();
        let h = RatFn::from(Q::new(1.into(), 200.into()));
        assert_eq!(n, Poly::from_descending([h.clone(), h]));
        assert_eq!(d, Poly::from_descending([RatFn::from(1), RatFn::from(-2), RatFn::from(1)]));
    }

    #[test]
    fn constant_factor_with_rational_roots_splits() {
        // 10/((s + 1)(s + 10)) multiplied out, T = 1/10 (problem 4.9.4). By
        // hand: G(s)/s = 1/s - (10/9)/(s + 1) + (1/9)/(s + 10), so
        // G(z) = 1 - (10/9)(z - 1)/(z - e^{-T}) + (1/9)(z - 1)/(z - e^{-10T}),
        // whose denominator is (z - e^{-1/10})(z - e^{-1}), with e^{-1} the
        // tenth power of the one atom u = e^{-1/10}: (z - u)(z - u^10).
        let g: Tf<S, Q> = Tf::parse("10/(s^2 + 11s + 10)", S).unwrap();
        let gz = c2d_exact(&g, &Q::new(1.into(), 10.into()), &C2dOptions::default()).unwrap();
        let u = RatFn::exp(RatFn::from(Q::new((-1).into(), 10.into())));
        let e = |n: i64, d: i64| u.pow(u32::try_from(10 * n.abs() / d).unwrap());
        let want = &Poly::linear_root(e(-1, 10)) * &Poly::linear_root(e(-1, 1));
        assert_eq!(gz.den(), &want);
        assert_eq!(gz.den().to_string(), "z^2 - (exp(-0.1)^10 + exp(-0.1))z + exp(-0.1)^11");
        let z = RatFn::from(Q::new(1.into(), 2.into()));
        let by_hand = RatFn::one_value()
            - RatFn::from(Q::new(10.into(), 9.into())) * (z.clone() - RatFn::one_value())
                / (z.clone() - e(-1, 10))
            + RatFn::from(Q::new(1.into(), 9.into())) * (z.clone() - RatFn::one_value())
                / (z.clone() - e(-1, 1));
        assert_eq!(gz.num().eval(&z) / gz.den().eval(&z), by_hand);
        // An irreducible constant quadratic is still reported.
        let den = Poly::from_descending([RatFn::from(1), RatFn::from(1), RatFn::from(1)]);
        assert!(c2d_sym(&Poly::one(), &den, &RatFn::symbol("T"), &C2dOptions::default()).is_err());
    }

    #[test]
    fn samples_route_equals_the_residue_rule() {
        // Two independent computations of the same exact result: the
        // sampled structure (samples.rs) and the residue rule over rational
        // functions (Eulerian numerators, residue.rs). Repeated, unstable,
        // integrating and widely spread poles, numerators with zeros, all
        // three methods; T = 1/10 and 3/7.
        let q = |n: i64| RatFn::from(Q::from_integer(n.into()));
        // (numerator coefficients ascending, poles with multiplicities)
        type Case = (Vec<i64>, Vec<(i64, usize)>);
        let cases: Vec<Case> = vec![
            (vec![1], vec![(-1, 7)]),
            (vec![1], vec![(-1, 1), (-2, 1), (-3, 1)]),
            (vec![3, 1], vec![(0, 1), (1, 1), (-2, 2)]),
            (vec![1], vec![(0, 4)]),
            (vec![2, 0, 1], vec![(0, 2), (-1, 3), (-10, 1), (5, 2)]),
            (vec![-1, 1], vec![(1, 1), (-1, 2)]),
            // A zero that cancels against a discrete pole: none here, but
            // the numerator (s + 1) against the pole -1 twice.
            (vec![1, 1], vec![(-1, 2), (-4, 1)]),
        ];
        for t in [Q::new(1.into(), 10.into()), Q::new(3.into(), 7.into())] {
            let tr = RatFn::from(t.clone());
            for (num, poles) in &cases {
                let num = Poly::from_ascending(num.iter().map(|&c| q(c)).collect::<Vec<_>>());
                let poles: Vec<(RatFn, usize)> = poles.iter().map(|&(p, m)| (q(p), m)).collect();
                for method in [C2dMethod::Zoh, C2dMethod::Foh, C2dMethod::Impulse] {
                    let fast = rational_poles(&num, &poles, &tr, method).unwrap();
                    let rule = residue_rule(num.clone(), &poles, &tr, method);
                    assert_eq!(fast, rule, "{num} / {poles:?}, {method}, T = {t}");
                }
            }
        }
    }

    #[test]
    fn complex_poles_are_reported() {
        let den = Poly::from_descending([RatFn::from(1), RatFn::from(0), RatFn::from(1)]);
        let e =
            c2d_sym(&Poly::one(), &den, &RatFn::symbol("T"), &C2dOptions::default()).unwrap_err();
        assert!(matches!(e, C2dError::Unsupported { .. }), "{e:?}");
    }
}
