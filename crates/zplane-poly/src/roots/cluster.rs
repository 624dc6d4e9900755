//! The crate's one root-clustering rule, in three parts:
//!
//! * **multiplicity**: which computed roots are one multiple root — the
//!   candidates within [`RootOptions::cluster`](super::RootOptions::cluster)
//!   of each other, accepted only where the refined centroid is a root to
//!   rounding level ([`has_cluster_candidates`] is the candidate test alone);
//! * **conjugate pairing and realness**: a root in the upper half plane
//!   and the nearest root of the lower half plane with the same
//!   multiplicity are one conjugate pair when the conjugate of one lies
//!   within the two roots' uncertainty (`root_radius`, from Horner's
//!   running error bound) of the other, and a root alone within its own of
//!   the axis is a real candidate; where such roots overlap at the axis
//!   their real roots are counted by sign changes of `p` in compensated
//!   arithmetic (the root finder then makes roots exactly real and pairs
//!   exact conjugates, see `symmetrize`; [`group_conjugates`] reads the
//!   pairs of finished roots within `√ε |r|`);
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

use super::companion::polish as companion_polish;
use super::compensated::{backward_error, eval_compensated_real};
use super::horner::{abs_fast, horner_n};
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

/// The pairing distance of finished roots ([`group_conjugates`], which has
/// no polynomial to bound them by): the conjugate of a partner lies within
/// `√ε |r|` of `r`. The root finder itself pairs by each root's own
/// uncertainty ([`root_radius`]) and returns exact conjugates, which this
/// distance reads back.
pub(super) fn pairing_radius(r: C64) -> f64 {
    f64::EPSILON.sqrt() * abs_fast(r).max(f64::MIN_POSITIVE)
}

/// The rounding-level uncertainty of the computed root `root` of `a`
/// (ascending, scaled so that the largest coefficient is near 1): the radius
/// of the disk about it in which the clustering rule cannot tell it from the
/// exact root. For a simple root `4 (|p(r)| + e + n ε) / |p'(r)|`, with
/// `p(r)`, `p'(r)` and `e` Horner's value, derivative and running error
/// bound at `r` (Higham, *Accuracy and Stability of Numerical Algorithms*,
/// 2nd ed., §5.1): a Newton step from the computed value plus the rounding
/// of the value, to first order the root's forward error, so the radius
/// grows with the root's condition (it is `4 ε κ |r|`-sized where the
/// stated `8 ε κ` bound is); at least `4 ε |r|`. For a cluster centroid of
/// multiplicity `m > 1`, `64 n ε |r|` (the clustering level).
pub(super) fn root_radius(ar: &[f64], root: &Root) -> f64 {
    let n = ar.len() - 1;
    let z = root.value;
    let size = abs_fast(z).max(f64::MIN_POSITIVE);
    if root.multiplicity > 1 {
        return 64.0 * n as f64 * f64::EPSILON * size;
    }
    let (p, d, e) = if z.im == 0.0 {
        let [(p, d, e)] = horner_n([ar], [z.re]);
        (p.abs(), d.abs(), e)
    } else {
        let [(p, d, e)] = horner_n([ar], [z]);
        (abs_fast(p), abs_fast(d), e)
    };
    let level = 4.0 * (p + e + f64::EPSILON * n as f64);
    let r = if d > 0.0 { level / d } else { taylor_radius(ar, z, level) };
    r.max(4.0 * f64::EPSILON * size)
}

/// Where `p'(z) = 0`: the radius `(level / |t_k|)^(1/k)` of the first
/// non-zero Taylor coefficient `t_k = p^(k)(z)/k!`, `k >= 2` (repeated
/// synthetic division by `x - z`), the distance at which that term reaches
/// `level`; infinite if there is none.
fn taylor_radius(ar: &[f64], z: C64, level: f64) -> f64 {
    let mut b: Vec<C64> = ar.iter().map(|&c| C64::new(c, 0.0)).collect();
    // Each pass replaces b by its quotient by (x - z); the remainder is t_k.
    for k in 0..ar.len() {
        let mut carry = C64::new(0.0, 0.0);
        for c in b.iter_mut().rev() {
            let next = *c + carry * z;
            *c = carry;
            carry = next;
        }
        b.pop();
        let t = abs_fast(carry);
        if k >= 2 && t > 0.0 {
            return (level / t).powf(1.0 / k as f64);
        }
    }
    f64::INFINITY
}

/// The conjugate pairs of `r` under the rule: each root of the upper half
/// plane, in order, with the nearest unpaired root of the lower half plane
/// of the same multiplicity, if that one's conjugate lies within
/// `radius(upper, lower)` (not asked for an exact conjugate); `(upper,
/// lower)` indices.
pub(super) fn conjugate_pairs(
    r: &[Root],
    radius: impl Fn(usize, usize) -> f64,
) -> Vec<(usize, usize)> {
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
        if dist > 0.0 && dist > radius(i, lower[t]) {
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
///   the conjugate of one within the sum of the two roots'
///   [`root_radius`] of the other) for which the symmetric reading is the
///   nearer one: `|r_i - conj r_j| <= |Im r_i| + |Im r_j|`, the distance by
///   which the pair must move to be exact conjugates at most the distance
///   by which both must move to lie on the axis. Two close real roots
///   computed slightly off the axis are therefore not made a pair, and an
///   exactly conjugate pair from the solver is never folded onto the axis
///   as two equal real roots.
/// * A root without a partner is a candidate for the real axis when its
///   imaginary part lies within its [`root_radius`] (for a simple root from
///   Horner's running error bound, so the radius comes from the
///   computation and grows with the root's condition; for a cluster
///   centroid of multiplicity `m > 1`, the clustering level `64 n ε |r|`).
/// * Where the candidates and the pairs within their radius of the axis
///   overlap, the values cannot tell the shape: [`symmetrize`] counts the
///   real roots there ([`settle_axis_cluster`]).
///
/// This is a floating-point judgement (the [`Root`] type has no field to
/// record it): exact input decides realness exactly instead
/// ([`Poly::exact_roots`](crate::Poly::exact_roots)).
pub(super) fn symmetry(ar: &[f64], r: &[Root]) -> Vec<Symmetry> {
    classify(r, |i| root_radius(ar, &r[i]))
}

/// [`symmetry`] with every root's [`root_radius`] (which [`symmetry`]
/// computes only where a decision needs it; the two members of an exact
/// conjugate pair share one, as they do for real coefficients).
pub(super) fn symmetry_radii(ar: &[f64], r: &[Root]) -> (Vec<Symmetry>, Vec<f64>) {
    let memo = std::cell::RefCell::new(vec![f64::NAN; r.len()]);
    let radius = |i: usize| {
        let known = memo.borrow()[i];
        if known.is_nan() {
            let v = root_radius(ar, &r[i]);
            memo.borrow_mut()[i] = v;
            v
        } else {
            known
        }
    };
    let sym = classify(r, radius);
    for (i, s) in sym.iter().enumerate() {
        if let Symmetry::Partner(j) = *s
            && r[i].value == r[j].value.conj()
            && memo.borrow()[i].is_nan()
        {
            let v = radius(j);
            memo.borrow_mut()[i] = v;
        }
    }
    let rho: Vec<f64> = (0..r.len()).map(radius).collect();
    (sym, rho)
}

/// The reading of [`symmetry`], with `radius(i)` the [`root_radius`] of
/// root `i` (asked for only where a decision needs it: an exact conjugate
/// pair is a pair, a root on the axis is [`Symmetry::NearReal`], whatever
/// the radius).
fn classify(r: &[Root], radius: impl Fn(usize) -> f64) -> Vec<Symmetry> {
    let mut out = vec![Symmetry::Alone; r.len()];
    for (i, j) in conjugate_pairs(r, |i, j| radius(i) + radius(j)) {
        let (u, v) = (r[i].value, r[j].value);
        if abs_fast(u - v.conj()) <= u.im.abs() + v.im.abs() {
            out[i] = Symmetry::Partner(j);
            out[j] = Symmetry::Partner(i);
        }
    }
    for (i, s) in out.iter_mut().enumerate() {
        let im = r[i].value.im.abs();
        if *s == Symmetry::Alone && (im == 0.0 || im <= radius(i)) {
            *s = Symmetry::NearReal;
        }
    }
    out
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

/// For the roots `r` of a real polynomial `a` (as [`symmetry`]): settles
/// the shape of each cluster of simple roots at the real axis by counting
/// its real roots ([`settle_axis_cluster`]); makes each other
/// [`Symmetry::NearReal`] root real where its real part is still a root
/// (componentwise backward error at most [`REAL_LEVEL`] or four times the
/// root's own, and for a simple root a sign change of `p` there, see
/// [`real_root_at`]; for a multiple root, backward error at most the
/// clustering level `64 n ε`), and each pair of partners exact conjugates
/// (both replaced by the mean of one and the other's conjugate).
pub(super) fn symmetrize(a: &[C64], r: &mut [Root]) {
    let n = a.len() - 1;
    let floor = 64.0 * n as f64 * f64::EPSILON;
    // The real coefficients, for the radii and the sign tests.
    let ar: Vec<f64> = a.iter().map(|c| c.re).collect();
    let (sym, rho) = symmetry_radii(&ar, r);
    let mut settled = vec![false; r.len()];
    // The complex simple roots without a partner: a real polynomial has
    // their conjugates too, which an axis cluster may have taken.
    let mut lone: Vec<usize> =
        (0..r.len()).filter(|&i| sym[i] == Symmetry::Alone && r[i].multiplicity == 1).collect();
    for members in axis_clusters(r, &sym, &rho) {
        let before = lone.clone();
        if settle_axis_cluster(a, &ar, r, &members, &mut lone) {
            for m in &members {
                for &i in &m.roots {
                    settled[i] = true;
                }
            }
            for u in before.into_iter().filter(|u| !lone.contains(u)) {
                settled[u] = true;
            }
        }
    }
    for (i, s) in sym.into_iter().enumerate() {
        if settled[i] {
            continue;
        }
        let z = r[i].value;
        match s {
            Symmetry::NearReal if z.im != 0.0 => {
                let x = C64::new(z.re, 0.0);
                let be = backward_error(a, x);
                let cheap = be <= (backward_error(a, z) * 4.0).max(REAL_LEVEL);
                let real = if r[i].multiplicity == 1 {
                    cheap && real_root_at(&ar, z.re)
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

/// A simple root, or a conjugate pair of simple roots, whose uncertainty
/// disk ([`root_radius`]) reaches the real axis: one member of an axis
/// cluster ([`axis_clusters`]).
#[derive(Debug, Clone)]
pub(super) struct AxisMember {
    /// The real part (of a pair, the mean of the two).
    re: f64,
    /// The half-width of the member's interval on the axis: its radius (of
    /// a pair, the larger of the two).
    radius: f64,
    /// The indices of its roots: one, or the two of a pair.
    roots: Vec<usize>,
}

/// The clusters of simple roots at the real axis whose shape the computed
/// values alone do not settle: the [`Symmetry::NearReal`] simple roots
/// (exactly real ones included) and the partner pairs within their radius
/// of the axis, as intervals `re ± radius` on it, joined where intervals
/// overlap; only clusters of at least two roots, and only those whose
/// reading by the rule is not already the plain one (every single root
/// exactly real, every pair a partner pair, no two intervals overlapping
/// is the case of well-separated roots, left alone).
pub(super) fn axis_clusters(r: &[Root], sym: &[Symmetry], rho: &[f64]) -> Vec<Vec<AxisMember>> {
    let mut members: Vec<AxisMember> = Vec::new();
    for (i, s) in sym.iter().enumerate() {
        if r[i].multiplicity != 1 || !rho[i].is_finite() {
            continue;
        }
        match *s {
            Symmetry::NearReal => {
                members.push(AxisMember { re: r[i].value.re, radius: rho[i], roots: vec![i] })
            }
            Symmetry::Partner(j) if r[i].value.im > 0.0 && rho[j].is_finite() => {
                let radius = rho[i].max(rho[j]);
                if r[i].value.im.abs() <= radius || r[j].value.im.abs() <= radius {
                    let re = 0.5 * (r[i].value.re + r[j].value.re);
                    members.push(AxisMember { re, radius, roots: vec![i, j] });
                }
            }
            _ => {}
        }
    }
    members.sort_by(|x, y| (x.re - x.radius).total_cmp(&(y.re - y.radius)));
    let mut out: Vec<Vec<AxisMember>> = Vec::new();
    let mut spans: Vec<(f64, f64)> = Vec::new();
    for m in members {
        let (lo, hi) = (m.re - m.radius, m.re + m.radius);
        match (out.last_mut(), spans.last_mut()) {
            (Some(c), Some(span)) if lo <= span.1 => {
                c.push(m);
                span.1 = span.1.max(hi);
            }
            _ => {
                out.push(vec![m]);
                spans.push((lo, hi));
            }
        }
    }
    // A partner pair farther from the axis than its radius, but over a
    // cluster's interval and no farther from the axis than that interval
    // is wide, is one of the cluster's roots: its count includes it.
    for (i, s) in sym.iter().enumerate() {
        let Symmetry::Partner(j) = *s else { continue };
        let z = r[i].value;
        if z.im <= 0.0 || r[i].multiplicity != 1 {
            continue;
        }
        let radius = rho[i].max(rho[j]);
        if !radius.is_finite() || z.im <= radius {
            continue;
        }
        let re = 0.5 * (z.re + r[j].value.re);
        let hit = spans
            .iter()
            .position(|&(lo, hi)| re - radius <= hi && re + radius >= lo && z.im <= hi - lo);
        if let Some(c) = hit {
            out[c].push(AxisMember { re, radius, roots: vec![i, j] });
        }
    }
    out.retain(|c| c.iter().map(|m| m.roots.len()).sum::<usize>() >= 2);
    out
}

/// The sign of `p(x)` for the real `ar` (ascending) where compensated
/// Horner decides it: `|p̂(x)|` above `4 γ_{2n}² Σ |a_k| |x|^k`, four times
/// the a priori error bound of compensated Horner beyond its final rounding
/// (Langlois and Louvet, *How to ensure a faithful polynomial evaluation
/// with the compensated Horner algorithm*, ARITH 18, 2007, Theorem 3, with
/// `γ_k = k u / (1 - k u)`, `u = ε/2`); `None` inside it.
pub(super) fn certain_sign(ar: &[f64], x: f64) -> Option<bool> {
    let n = ar.len() - 1;
    let v = eval_compensated_real(ar, x);
    let ax = x.abs();
    let s = ar.iter().rev().fold(0.0, |s, c| s * ax + c.abs());
    let u = 0.5 * f64::EPSILON;
    let g = 2.0 * n as f64 * u / (1.0 - 2.0 * n as f64 * u);
    (v.is_finite() && v.abs() > 4.0 * g * g * s).then_some(v < 0.0)
}

/// Settles the shape of one axis cluster (`members`, at least two roots)
/// of the real polynomial `a` (`ar` its real parts), in place, by counting
/// its real roots: the sign of `p` is taken where compensated Horner
/// decides it ([`certain_sign`]) at the ends of the cluster's interval, at
/// each member's real part, at the midpoints between them and on a grid of
/// `4k + 1` points over the members' span (`k` the cluster's root count).
/// Each sign change brackets a real root, found by bisection on those
/// signs (the member's own value kept where it is real and inside the
/// bracket); the `k - s` other roots, `s` the count of sign changes, are
/// made conjugate pairs, each from the two remaining computed roots nearest
/// to conjugate (their mean, moved off the axis by half their distance if
/// both were real, then polished by the companion method's residual-checked
/// Newton steps).
///
/// A sign change is certain (up to the stated bound), so `s` never exceeds
/// the true count of real roots in the interval; where the samples miss two
/// close real roots the count is short by two and they are reported as a
/// pair close to the axis. Returns `false`, leaving `r` to the per-root
/// rule, where the ends' signs are not decided, the count's parity
/// disagrees with `k`, or the count agrees with the computed shape already.
pub(super) fn settle_axis_cluster(
    a: &[C64],
    ar: &[f64],
    r: &mut [Root],
    members: &[AxisMember],
    lone: &mut Vec<usize>,
) -> bool {
    let k: usize = members.iter().map(|m| m.roots.len()).sum();
    let lo = members.iter().map(|m| m.re - m.radius).fold(f64::INFINITY, f64::min);
    let hi = members.iter().map(|m| m.re + m.radius).fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() || !hi.is_finite() {
        return false;
    }
    let mut res: Vec<f64> = members.iter().map(|m| m.re).collect();
    res.sort_by(f64::total_cmp);
    let mut t: Vec<f64> = vec![lo, hi];
    t.extend(&res);
    t.extend(res.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    let (first, last) = (res[0], res[res.len() - 1]);
    if last > first {
        let steps = 4 * k;
        t.extend((1..steps).map(|i| first + (last - first) * (i as f64 / steps as f64)));
    }
    // The critical points of p next to the members and midpoints: between
    // two close real roots |p| is largest there, and a sample there sees
    // the sign change that the computed values may straddle.
    let starts: Vec<f64> = t.iter().copied().filter(|&x| x > lo && x < hi).collect();
    t.extend(
        starts.into_iter().filter_map(|x| critical_point(ar, x)).filter(|&x| x > lo && x < hi),
    );
    t.sort_by(f64::total_cmp);
    t.dedup();
    let signs: Vec<(f64, bool)> =
        t.iter().filter_map(|&x| certain_sign(ar, x).map(|s| (x, s))).collect();
    if signs.first().map(|s| s.0) != Some(lo) || signs.last().map(|s| s.0) != Some(hi) {
        return false;
    }
    let brackets: Vec<(f64, f64, bool)> =
        signs.windows(2).filter(|w| w[0].1 != w[1].1).map(|w| (w[0].0, w[1].0, w[0].1)).collect();
    let s = brackets.len();
    let mut free: Vec<usize> = members.iter().flat_map(|m| m.roots.iter().copied()).collect();
    if s > k {
        return false;
    }
    if (k - s) % 2 != 0 {
        // An odd count of complex roots here: the cluster holds a root that
        // belongs elsewhere, the missing conjugate of a lone complex root
        // (the iteration found one root twice and not the other); the
        // cluster root nearest that conjugate takes its place.
        let best = lone
            .iter()
            .enumerate()
            .flat_map(|(l, &u)| free.iter().enumerate().map(move |(t, &i)| (l, u, t, i)))
            .min_by(|x, y| {
                let d = |&(_, u, _, i): &(usize, usize, usize, usize)| {
                    abs_fast(r[i].value - r[u].value.conj())
                };
                d(x).total_cmp(&d(y))
            });
        let Some((l, u, t, i)) = best else { return false };
        lone.swap_remove(l);
        free.swap_remove(t);
        r[i].value = r[u].value.conj();
    } else {
        let singles_real =
            members.iter().all(|m| m.roots.len() == 2 || r[m.roots[0]].value.im == 0.0);
        let nsingles = members.iter().filter(|m| m.roots.len() == 1).count();
        if singles_real && nsingles == s {
            return false;
        }
    }
    for &(x0, x1, neg0) in &brackets {
        // The remaining computed root nearest to the bracket.
        let dist = |z: C64| {
            let dx = if z.re < x0 {
                x0 - z.re
            } else if z.re > x1 {
                z.re - x1
            } else {
                0.0
            };
            dx.hypot(z.im)
        };
        let (t, _) = free
            .iter()
            .enumerate()
            .map(|(t, &i)| (t, dist(r[i].value)))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .expect("at most k brackets");
        let i = free.swap_remove(t);
        let z = r[i].value;
        let x = if z.im == 0.0 && z.re >= x0 && z.re <= x1 {
            z.re
        } else {
            bisect_sign(ar, x0, x1, neg0)
        };
        r[i].value = C64::new(x, 0.0);
    }
    while !free.is_empty() {
        // The remaining root farthest from the axis, and the one nearest
        // its conjugate.
        let (t, _) = free
            .iter()
            .enumerate()
            .map(|(t, &i)| (t, r[i].value.im.abs()))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .expect("non-empty");
        let i = free.swap_remove(t);
        let v = r[i].value;
        let (t, _) = free
            .iter()
            .enumerate()
            .map(|(t, &j)| (t, abs_fast(v - r[j].value.conj())))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .expect("an even count");
        let j = free.swap_remove(t);
        let w = r[j].value;
        let mut u = if v.im >= 0.0 { (v + w.conj()) * 0.5 } else { (v.conj() + w) * 0.5 };
        if u.im <= 0.0 {
            let floor = 4.0 * f64::EPSILON * abs_fast(u).max(f64::MIN_POSITIVE);
            u.im = (0.5 * abs_fast(v - w)).max(floor);
        }
        let polished = companion_polish(a, u);
        if polished.im > 0.0 && abs_fast(polished - u) <= hi - lo {
            u = polished;
        }
        r[i].value = u;
        r[j].value = u.conj();
    }
    true
}

/// A real critical point of the real `ar` (a root of `p'`) by up to eight
/// Newton steps on `p'` from `x` (plain Horner: an error `δ` in the point
/// changes `p` there by `p'' δ²/2` only); `None` if a step is not finite.
fn critical_point(ar: &[f64], mut x: f64) -> Option<f64> {
    let n = ar.len() - 1;
    if n < 2 {
        return None;
    }
    for _ in 0..8 {
        // p'(x) and p''(x) by Horner on k a_k x^(k-1).
        let (mut d1, mut d2) = (ar[n] * n as f64, 0.0);
        for k in (1..n).rev() {
            d2 = d2 * x + d1;
            d1 = d1 * x + ar[k] * k as f64;
        }
        let step = d1 / d2;
        if !step.is_finite() {
            return None;
        }
        let next = x - step;
        if next - x == 0.0 {
            break;
        }
        x = next;
    }
    x.is_finite().then_some(x)
}

/// The real root in `[x0, x1]` of the real `ar` whose sign at `x0` is
/// negative when `neg0` and differs at `x1`: bisection on the signs that
/// [`certain_sign`] decides, down to adjacent doubles or to a midpoint
/// whose sign is not decided (the root is then within the evaluation's
/// error of it).
fn bisect_sign(ar: &[f64], mut x0: f64, mut x1: f64, neg0: bool) -> f64 {
    loop {
        let m = 0.5 * (x0 + x1);
        if m <= x0 || m >= x1 {
            return m;
        }
        match certain_sign(ar, m) {
            None => return m,
            Some(neg) if neg == neg0 => x0 = m,
            Some(_) => x1 = m,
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
    for (i, j) in conjugate_pairs(roots, |i, _| pairing_radius(roots[i].value)) {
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
