//! The crate's one root-clustering rule, in three parts:
//!
//! * **multiplicity**: which computed roots are one multiple root — the
//!   candidates within [`RootOptions::cluster`](super::RootOptions::cluster)
//!   of each other, accepted only where the refined centroid is a root to
//!   rounding level ([`has_cluster_candidates`] is the candidate test alone);
//! * **conjugate pairing**: a root in the upper half plane and the nearest
//!   root of the lower half plane with the same multiplicity are one
//!   conjugate pair when the conjugate of one lies within `√ε |r|` of the
//!   other (the root finder then makes them exact conjugates, see
//!   `symmetrize`; [`group_conjugates`] reads the pairs of finished roots);
//! * **counting**: a list with repeated values stands for a multiset
//!   ([`multiplicities`]), as factored forms store roots.
//!
//! # Accuracy
//! A multiplicity is a floating-point judgement: an accepted cluster of `m`
//! roots is a root of multiplicity `m` of a polynomial within `64 n ε`
//! (componentwise) of the one solved, and a rounded `m`-fold root of a
//! float polynomial is not determined better than `ε^(1/m)`. Exact input
//! decides multiplicities exactly instead (square-free decomposition).

use num_complex::Complex64;

use super::compensated::{backward_error, eval_compensated_real};
use super::horner::{abs_fast, horner_d};
use super::polish::newton_polish;
use super::{C64, Root};
use crate::coeff::Tol;

/// The default candidate distance of the clustering rule (see
/// [`RootOptions::cluster`](super::RootOptions::cluster)).
///
/// ```
/// use zplane_poly::roots::CLUSTER_TOL;
/// use zplane_poly::{Poly, RootOptions};
/// assert_eq!(RootOptions::default().cluster, CLUSTER_TOL);
/// // (z - 0.5)^4 of rounded coefficients: the four computed roots spread by
/// // about ε^(1/4)·0.5 ≈ 6e-5, well inside 2e-2, and are reported as one.
/// let p = Poly::from_roots(&[0.5, 0.5, 0.5, 0.5]);
/// let r = p.roots().unwrap();
/// assert_eq!((r.len(), r[0].multiplicity), (1, 4));
/// assert!((r[0].value.re - 0.5).abs() < 1e-12);
/// ```
pub const CLUSTER_TOL: Tol = Tol { abs: 0.0, rel: 2e-2 };

/// Whether two of the computed roots `z` are candidates for one multiple
/// root under the clustering rule's distance `tol` (see
/// [`RootOptions::cluster`](super::RootOptions::cluster)): the test a caller
/// runs before deciding multiplicities another way (for example exactly).
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::{CLUSTER_TOL, has_cluster_candidates};
/// let c = |x: f64| Complex64::new(x, 0.0);
/// assert!(has_cluster_candidates(&[c(1.0), c(1.003), c(-2.0)], CLUSTER_TOL));
/// assert!(!has_cluster_candidates(&[c(1.0), c(1.5)], CLUSTER_TOL));
/// ```
#[must_use]
pub fn has_cluster_candidates(z: &[Complex64], tol: Tol) -> bool {
    if z.len() < 2 {
        return false;
    }
    let size: Vec<f64> = z.iter().map(|&x| abs_fast(x)).collect();
    for i in 0..z.len() {
        for j in i + 1..z.len() {
            let r = tol.abs + tol.rel * size[i].max(size[j]);
            if (z[i] - z[j]).norm_sqr() <= r * r {
                return true;
            }
        }
    }
    false
}

/// Groups computed roots into multiple roots (see [`RootOptions::cluster`](super::RootOptions::cluster)).
pub(super) fn cluster(a: &[C64], z: &[C64], tol: Tol) -> Vec<Root> {
    let n = z.len();
    if tol.abs == 0.0 && tol.rel == 0.0 {
        return z.iter().map(|&value| Root { value, multiplicity: 1 }).collect();
    }
    // Single-linkage components under the distance threshold.
    let mut comp: Vec<usize> = (0..n).collect();
    fn find(c: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while c[r] != r {
            r = c[r];
        }
        c[i] = r;
        r
    }
    let moduli: Vec<f64> = z.iter().map(|&x| abs_fast(x)).collect();
    let mut joined = false;
    for i in 0..n {
        for j in i + 1..n {
            let d2 = (z[i] - z[j]).norm_sqr();
            let r = tol.abs + tol.rel * moduli[i].max(moduli[j]);
            if d2 <= r * r {
                let (ri, rj) = (find(&mut comp, i), find(&mut comp, j));
                if ri != rj {
                    comp[ri] = rj;
                    joined = true;
                }
            }
        }
    }
    if !joined {
        return z.iter().map(|&value| Root { value, multiplicity: 1 }).collect();
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut root_of: Vec<Option<usize>> = vec![None; n];
    for i in 0..n {
        let r = find(&mut comp, i);
        match root_of[r] {
            Some(g) => groups[g].push(i),
            None => {
                root_of[r] = Some(groups.len());
                groups.push(vec![i]);
            }
        }
    }
    let deg = a.len() - 1;
    let accept = 64.0 * deg as f64 * f64::EPSILON;
    let mut out = Vec::new();
    for g in groups {
        if g.len() == 1 {
            out.push(Root { value: z[g[0]], multiplicity: 1 });
            continue;
        }
        let c = refine_multiple(a, g.iter().map(|&i| z[i]).sum::<C64>() / g.len() as f64, g.len());
        if backward_error(a, c) <= accept {
            out.push(Root { value: c, multiplicity: g.len() });
        } else {
            out.extend(g.iter().map(|&i| Root { value: z[i], multiplicity: 1 }));
        }
    }
    out
}

/// Refines the centroid `c` of a cluster of `m` roots as a simple root of
/// `p^(m-1)` (Newton, compensated evaluation): the pseudozero cluster of an
/// `m`-fold root can sit anywhere in a disk of radius about `ε^(1/m)`, but its
/// `(m-1)`-th derivative has a simple, well-conditioned root there.
pub(super) fn refine_multiple(a: &[C64], c: C64, m: usize) -> C64 {
    let n = a.len() - 1;
    if m < 2 || m > n {
        return c;
    }
    // b = p^(m-1): b_k = a_{k+m-1} (k+1)(k+2)…(k+m-1).
    let b: Vec<C64> = (0..=n - (m - 1))
        .map(|k| a[k + m - 1] * (1..m).map(|i| (k + i) as f64).product::<f64>())
        .collect();
    let mut c = c;
    for _ in 0..8 {
        let next = newton_polish(&b, c);
        if next == c {
            break;
        }
        c = next;
    }
    c
}

/// The pairing distance of the rule: the conjugate of a partner lies
/// within `√ε |r|` of `r` (a simple root of a real polynomial computed to
/// rounding level and its partner differ by far less; distinct roots that
/// close are not resolved by `f64` coefficients).
pub(super) fn pairing_radius(r: C64) -> f64 {
    f64::EPSILON.sqrt() * abs_fast(r).max(f64::MIN_POSITIVE)
}

/// The conjugate pairs of `r` under the rule: each root of the upper half
/// plane, in order, with the nearest unpaired root of the lower half plane
/// of the same multiplicity, if that one's conjugate lies within
/// [`pairing_radius`]; `(upper, lower)` indices.
pub(super) fn conjugate_pairs(r: &[Root]) -> Vec<(usize, usize)> {
    let upper: Vec<usize> = (0..r.len()).filter(|&i| r[i].value.im > 0.0).collect();
    let mut lower: Vec<usize> = (0..r.len()).filter(|&i| r[i].value.im < 0.0).collect();
    let mut out = Vec::new();
    for &i in &upper {
        let best = lower
            .iter()
            .enumerate()
            .filter(|&(_, &j)| r[j].multiplicity == r[i].multiplicity)
            .map(|(t, &j)| (t, abs_fast(r[i].value - r[j].value.conj())))
            .min_by(|x, y| x.1.total_cmp(&y.1));
        let Some((t, dist)) = best else { continue };
        if dist > pairing_radius(r[i].value) {
            continue;
        }
        out.push((i, lower.swap_remove(t)));
    }
    out
}

/// The componentwise backward error at which a point moved onto the real
/// axis still counts as a root ([`Symmetry::NearReal`] made real): `8 ε`,
/// a few roundings of one Horner step.
pub(super) const REAL_LEVEL: f64 = 8.0 * f64::EPSILON;

/// What the rule makes of one computed root of a real polynomial (see
/// [`symmetry`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Symmetry {
    /// On the real axis, or within its rounding-level uncertainty of it and
    /// without a nearer conjugate partner: real, if moving it there keeps it
    /// a root (the caller's backward-error check).
    NearReal,
    /// One member of a conjugate pair, with the root at this index.
    Partner(usize),
    /// A complex root the rule neither pairs nor moves to the axis.
    Alone,
}

/// The rule's second part for the computed roots `r` of the real
/// polynomial `Σ a_k x^k` (ascending, scaled so that the largest
/// coefficient is near 1): the one place that decides which roots are
/// conjugate partners and which are real.
///
/// * Partners are the pairs of [`conjugate_pairs`] (same multiplicity,
///   conjugate within [`pairing_radius`]) for which the symmetric reading
///   is the nearer one: `|r_i - conj r_j| <= |Im r_i| + |Im r_j|`, the
///   distance by which the pair must move to be exact conjugates at most
///   the distance by which both must move to lie on the axis. Two close
///   real roots computed slightly off the axis are therefore not made a
///   pair, and an exactly conjugate pair from the solver is never folded
///   onto the axis as two equal real roots.
/// * A root without a partner is a candidate for the real axis when its
///   imaginary part lies within its rounding-level uncertainty: for a
///   simple root `4 (e + n ε) / |p'(r)|`, `e` the running error bound of
///   Horner's rule at `r` (Higham, *Accuracy and Stability of Numerical
///   Algorithms*, 2nd ed., §5.1), so the radius comes from the computation
///   and grows with the root's condition; at least `4 ε |r|`. For a cluster
///   centroid of multiplicity `m > 1`, `64 n ε |r|` (the clustering level).
///
/// This is a floating-point judgement (the [`Root`] type has no field to
/// record it): exact input decides realness exactly instead
/// ([`Poly::exact_roots`](crate::Poly::exact_roots)).
pub(super) fn symmetry(a: &[C64], r: &[Root]) -> Vec<Symmetry> {
    let mut out = vec![Symmetry::Alone; r.len()];
    for (i, j) in conjugate_pairs(r) {
        let (u, v) = (r[i].value, r[j].value);
        if abs_fast(u - v.conj()) <= u.im.abs() + v.im.abs() {
            out[i] = Symmetry::Partner(j);
            out[j] = Symmetry::Partner(i);
        }
    }
    let n = a.len() - 1;
    let floor = 64.0 * n as f64 * f64::EPSILON;
    for (s, root) in out.iter_mut().zip(r) {
        if *s != Symmetry::Alone {
            continue;
        }
        let z = root.value;
        let near = z.im == 0.0
            || if root.multiplicity == 1 {
                near_real_axis(a, z)
            } else {
                z.im.abs() <= floor * abs_fast(z).max(f64::MIN_POSITIVE)
            };
        if near {
            *s = Symmetry::NearReal;
        }
    }
    out
}

/// Whether the simple root `z` of `a` lies within its rounding-level
/// uncertainty of the real axis (the radius of [`symmetry`]).
fn near_real_axis(a: &[C64], z: C64) -> bool {
    let n = a.len() - 1;
    let (_, d, e) = horner_d(a, z);
    let ad = abs_fast(d);
    let radius = if ad > 0.0 { 4.0 * (e + f64::EPSILON * n as f64) / ad } else { f64::INFINITY };
    z.im.abs() <= radius.max(4.0 * f64::EPSILON * abs_fast(z))
}

/// Whether the real polynomial `ar` (ascending) has a real root at the
/// point `x` as far as compensated evaluation tells: `p(x) = 0`, or `p`
/// changes sign between `x - h` and `x + h`, `h` twice the Newton step
/// `|p(x)/p'(x)|` and at least four units in the last place of `x`. A
/// simple real root passes (the sign change of the intermediate value
/// theorem, resolved by an evaluation as accurate as twice the working
/// precision); a complex pair next to the axis, whose modulus of `p` has
/// a positive minimum there, does not, however small its backward error.
pub(super) fn real_root_at(ar: &[f64], x: f64) -> bool {
    let p0 = eval_compensated_real(ar, x);
    if p0 == 0.0 {
        return true;
    }
    let n = ar.len() - 1;
    let mut d = ar[n] * n as f64;
    for k in (1..n).rev() {
        d = d * x + ar[k] * k as f64;
    }
    let h = (2.0 * (p0 / d).abs()).max(4.0 * f64::EPSILON * x.abs()).max(f64::MIN_POSITIVE);
    if !h.is_finite() {
        return false;
    }
    let (lo, hi) = (eval_compensated_real(ar, x - h), eval_compensated_real(ar, x + h));
    lo == 0.0 || hi == 0.0 || (lo < 0.0) != (hi < 0.0)
}

/// For the roots `r` of a real polynomial `a` (as [`symmetry`]): makes each
/// [`Symmetry::NearReal`] root real where its real part is still a root
/// (componentwise backward error at most [`REAL_LEVEL`] or four times the
/// root's own, and for a simple root a sign change of `p` there, see
/// [`real_root_at`]; for a multiple root, backward error at most the
/// clustering level `64 n ε`),
/// and each pair of partners exact conjugates (both replaced by the mean of
/// one and the other's conjugate).
pub(super) fn symmetrize(a: &[C64], r: &mut [Root]) {
    let n = a.len() - 1;
    let floor = 64.0 * n as f64 * f64::EPSILON;
    // The real coefficients, for the sign test of simple roots: built once.
    let mut real_coeffs: Option<Vec<f64>> = None;
    for (i, s) in symmetry(a, r).into_iter().enumerate() {
        let z = r[i].value;
        match s {
            Symmetry::NearReal if z.im != 0.0 => {
                let x = C64::new(z.re, 0.0);
                let be = backward_error(a, x);
                let cheap = be <= (backward_error(a, z) * 4.0).max(REAL_LEVEL);
                let real = if r[i].multiplicity == 1 {
                    cheap
                        && real_root_at(
                            real_coeffs.get_or_insert_with(|| a.iter().map(|c| c.re).collect()),
                            z.re,
                        )
                } else {
                    cheap || be <= floor
                };
                if real {
                    r[i].value = x;
                }
            }
            Symmetry::Partner(j) if z.im > 0.0 => {
                let m = (z + r[j].value.conj()) * 0.5;
                r[i].value = m;
                r[j].value = m.conj();
            }
            _ => {}
        }
    }
}

/// A group of roots of a real polynomial as one real factor prints:
/// [`group_conjugates`] forms them.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::RootGroup;
/// let g = RootGroup::Pair(Complex64::new(-1.0, 2.0), 1);
/// assert_eq!(g.multiplicity(), 1);
/// assert_eq!(g.value(), Complex64::new(-1.0, 2.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RootGroup {
    /// A real root `r` (not zero) with its multiplicity: `(x - r)^m`.
    Real(f64, usize),
    /// A conjugate pair `r`, `conj r` (`r` the one with positive imaginary
    /// part) with its multiplicity: `(x^2 - 2 Re(r) x + |r|^2)^m`.
    Pair(Complex64, usize),
    /// A complex root without a conjugate partner (complex coefficients).
    Lone(Complex64, usize),
}

impl RootGroup {
    /// The multiplicity of the group's root (of each member of a pair).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::roots::RootGroup;
    /// assert_eq!(RootGroup::Real(0.5, 3).multiplicity(), 3);
    /// ```
    #[must_use]
    pub fn multiplicity(&self) -> usize {
        match *self {
            RootGroup::Real(_, m) | RootGroup::Pair(_, m) | RootGroup::Lone(_, m) => m,
        }
    }

    /// The group's root (of a pair, the member in the upper half plane).
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::roots::RootGroup;
    /// assert_eq!(RootGroup::Real(0.5, 1).value(), Complex64::new(0.5, 0.0));
    /// ```
    #[must_use]
    pub fn value(&self) -> Complex64 {
        match *self {
            RootGroup::Real(r, _) => Complex64::new(r, 0.0),
            RootGroup::Pair(v, _) | RootGroup::Lone(v, _) => v,
        }
    }
}

/// Splits finished roots into the count at the origin and the groups the
/// real factors print, in the order of each group's first member: exactly
/// real roots, conjugate pairs under the rule's pairing (the module's
/// second part: same multiplicity, conjugate within `√ε |r|`; the root
/// finder returns exact conjugates for real coefficients), and lone complex
/// roots.
///
/// # Examples
/// The roots of `z^2 (z - 0.5)^2 (z^2 + 2z + 5)`:
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::{group_conjugates, RootGroup};
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "z^2 (z - 0.5)^2 (z^2 + 2z + 5)".parse().unwrap();
/// let (at_zero, groups) = group_conjugates(&p.roots().unwrap());
/// assert_eq!(at_zero, 2);
/// assert_eq!(groups.len(), 2);
/// assert!(groups.contains(&RootGroup::Real(0.5, 2)));
/// let pair = groups.iter().find(|g| matches!(g, RootGroup::Pair(..))).unwrap();
/// assert!((pair.value() - Complex64::new(-1.0, 2.0)).norm() < 1e-15);
/// ```
#[must_use]
pub fn group_conjugates(roots: &[Root]) -> (usize, Vec<RootGroup>) {
    let mut partner: Vec<Option<usize>> = vec![None; roots.len()];
    for (i, j) in conjugate_pairs(roots) {
        partner[i] = Some(j);
        partner[j] = Some(i);
    }
    let mut at_zero = 0;
    let mut out = Vec::new();
    for (i, r) in roots.iter().enumerate() {
        let (v, m) = (r.value, r.multiplicity);
        if v.re == 0.0 && v.im == 0.0 {
            at_zero += m;
        } else if v.im == 0.0 {
            out.push(RootGroup::Real(v.re, m));
        } else {
            match partner[i] {
                Some(j) if j < i => {}
                Some(_) => out.push(RootGroup::Pair(if v.im > 0.0 { v } else { v.conj() }, m)),
                None => out.push(RootGroup::Lone(v, m)),
            }
        }
    }
    (at_zero, out)
}

/// Equal values as one root with its multiplicity, in the order of first
/// occurrence: the multiset that a list with repeats stands for (a factored
/// form stores a double pole `p` as `[p, p]`). Values are equal when they
/// compare equal (`-0.0 == 0.0`); nothing close is merged — that is
/// [`Poly::roots`](crate::Poly::roots)' judgement, with the polynomial.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::multiplicities;
/// let c = |x: f64| Complex64::new(x, 0.0);
/// let r = multiplicities(&[c(0.5), c(-2.0), c(0.5), c(0.5 + 1e-16)]);
/// assert_eq!(r.len(), 3);
/// assert_eq!((r[0].value, r[0].multiplicity), (c(0.5), 2));
/// ```
#[must_use]
pub fn multiplicities(values: &[Complex64]) -> Vec<Root> {
    let mut out: Vec<Root> = Vec::new();
    for &value in values {
        match out.iter_mut().find(|r| r.value == value) {
            Some(r) => r.multiplicity += 1,
            None => out.push(Root { value, multiplicity: 1 }),
        }
    }
    out
}
