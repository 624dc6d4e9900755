//! The final Newton correction of computed roots with compensated
//! evaluation, real-axis polishing, and conjugate symmetrisation for real
//! coefficients.

use super::cluster::conjugate_pairs;
use super::compensated::{backward_error, eval_compensated, eval_compensated_real};
use super::horner::{abs_fast, derivative_at, horner_d};
use super::{C64, Root};

/// The Newton correction of [`newton_polish`] for the roots of a real
/// polynomial, with the same acceptance rules and fewer compensated
/// evaluations:
/// * a root within its rounding-level neighbourhood of the real axis (the
///   test of `symmetrize`) is polished as a real number, in real compensated
///   arithmetic, and kept real if it is then a root to `8 ε` componentwise
///   backward error (the level at which `symmetrize` makes a root real);
///   otherwise it is polished as a complex root;
/// * a root in the upper half plane whose nearest lower root is its
///   conjugate to `√ε |z|` (the pairing distance of `symmetrize`) is polished
///   once and its partner set to the exact conjugate.
pub(super) fn polish_real(a: &[C64], z: &mut [C64]) {
    let n = z.len();
    let ar: Vec<f64> = a.iter().map(|c| c.re).collect();
    let mut claimed = vec![false; n];
    // The last point tested and the answer: the test at `conj z` is the same
    // (Horner at a conjugate point gives conjugate values, the same moduli),
    // and conjugate pairs come next to each other.
    let mut last: Option<(C64, bool)> = None;
    for i in 0..n {
        let zi = z[i];
        let near = zi.im == 0.0
            || match last {
                Some((w, near)) if w == zi.conj() => near,
                _ => {
                    let near = near_real_axis(a, zi);
                    last = Some((zi, near));
                    near
                }
            };
        if near {
            if let Some(x) = real_polish(&ar, zi.re) {
                z[i] = C64::new(x, 0.0);
                claimed[i] = true;
            }
        }
    }
    for i in 0..n {
        if claimed[i] {
            continue;
        }
        claimed[i] = true;
        let zi = z[i];
        let partner = if zi.im > 0.0 {
            (0..n)
                .filter(|&j| !claimed[j] && z[j].im < 0.0)
                .map(|j| (j, (zi - z[j].conj()).norm_sqr()))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                // The clustering rule's pairing radius `√ε |z|`, squared.
                .filter(|&(_, d2)| d2 <= f64::EPSILON * zi.norm_sqr())
        } else {
            None
        };
        z[i] = newton_polish(a, zi);
        if let Some((j, _)) = partner {
            if z[i].im > 0.0 {
                claimed[j] = true;
                z[j] = z[i].conj();
            }
        }
    }
}

/// Whether `z` lies within the rounding-level pseudozero neighbourhood of
/// the real axis of a simple root (the test `symmetrize` applies).
pub(super) fn near_real_axis(a: &[C64], z: C64) -> bool {
    let n = a.len() - 1;
    let (_, d, e) = horner_d(a, z);
    let ad = abs_fast(d);
    let radius = if ad > 0.0 { 4.0 * (e + f64::EPSILON * n as f64) / ad } else { f64::INFINITY };
    z.im.abs() <= radius.max(4.0 * f64::EPSILON * abs_fast(z))
}

/// One Newton correction of the real point `x` for the real polynomial `ar`
/// (ascending), with compensated evaluation, taken under the rules of
/// [`newton_polish`]; the result if it is a root to `8 ε` componentwise
/// backward error, else `None`.
pub(super) fn real_polish(ar: &[f64], x: f64) -> Option<f64> {
    let accept = 8.0 * f64::EPSILON;
    let be = |x: f64, p: f64| {
        let ax = x.abs();
        let s = ar.iter().rev().fold(0.0, |s, c| s * ax + c.abs());
        if s == 0.0 { 0.0 } else { p.abs() / s }
    };
    let p0 = eval_compensated_real(ar, x);
    if p0 == 0.0 {
        return Some(x);
    }
    let n = ar.len() - 1;
    let mut d = ar[n] * n as f64;
    for k in (1..n).rev() {
        d = d * x + ar[k] * k as f64;
    }
    if d == 0.0 {
        return (be(x, p0) <= accept).then_some(x);
    }
    let x1 = x - p0 / d;
    if !x1.is_finite() {
        return (be(x, p0) <= accept).then_some(x);
    }
    // The quadratic tail of Newton's method at a simple root (as in
    // `newton_polish`): from a point already at the acceptance level, a step
    // below 1e-8 |x| lands closer to the root; taken without re-evaluating.
    if (x1 - x).abs() <= 1e-8 * x.abs() && be(x, p0) <= accept {
        return Some(x1);
    }
    let p1 = eval_compensated_real(ar, x1);
    let (x, p) =
        if p1.abs() < p0.abs() || (x1 - x).abs() <= 1e-8 * x.abs() { (x1, p1) } else { (x, p0) };
    (be(x, p) <= accept).then_some(x)
}

pub(super) fn newton_polish(a: &[C64], z: C64) -> C64 {
    let p0 = eval_compensated(a, z);
    if p0.norm_sqr() == 0.0 {
        return z;
    }
    let d = derivative_at(a, z);
    if d.norm_sqr() == 0.0 {
        return z;
    }
    let step = p0 / d;
    let z1 = z - step;
    if !z1.re.is_finite() || !z1.im.is_finite() {
        return z;
    }
    // A correction below 1e-8 |z| is the quadratic tail of Newton's method at
    // a simple root (a cluster or multiple root has a small p' and a large
    // step): taken without re-evaluating the residual.
    if step.norm_sqr() <= 1e-16 * z.norm_sqr() {
        return z1;
    }
    let p1 = eval_compensated(a, z1);
    if p1.norm_sqr() < p0.norm_sqr() { z1 } else { z }
}

/// For real coefficients: makes roots that are real within their rounding
/// uncertainty exactly real, and pairs the others into exact conjugates
/// (pairs are formed between roots of equal multiplicity).
pub(super) fn symmetrize(a: &[C64], r: &mut [Root]) {
    let n = a.len() - 1;
    let floor = 64.0 * n as f64 * f64::EPSILON;
    // As in `polish_real`: the test at the conjugate of the last point tested
    // has the same answer.
    let mut last: Option<(C64, usize, bool)> = None;
    for root in r.iter_mut() {
        let zi = root.value;
        if zi.im == 0.0 {
            continue;
        }
        let x = C64::new(zi.re, 0.0);
        let same = last.filter(|&(w, m, _)| w == zi.conj() && m == root.multiplicity);
        let near = if let Some((_, _, near)) = same {
            near
        } else if root.multiplicity == 1 {
            near_real_axis(a, zi)
        } else {
            // A cluster centroid of a real multiple root has a rounding-level imaginary part.
            zi.im.abs() <= floor * abs_fast(zi).max(f64::MIN_POSITIVE)
        };
        last = Some((zi, root.multiplicity, near));
        if !near {
            continue;
        }
        // Real only if that costs nothing in backward error.
        // (a multiple root: if it is still a root to the clustering level).
        let be = backward_error(a, x);
        let cheap = be <= (backward_error(a, zi) * 4.0).max(8.0 * f64::EPSILON);
        if cheap || (root.multiplicity > 1 && be <= floor) {
            root.value = x;
        }
    }
    // The clustering rule's conjugate pairing, made exact.
    for (i, j) in conjugate_pairs(r) {
        let m = (r[i].value + r[j].value.conj()) * 0.5;
        r[i].value = m;
        r[j].value = m.conj();
    }
}
