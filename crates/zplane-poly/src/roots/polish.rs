//! The final Newton correction of computed roots with compensated
//! evaluation, and real-axis polishing for real coefficients (which roots
//! are real or conjugate partners is the clustering rule's decision, see
//! the private `cluster::symmetry`).

use super::cluster::{REAL_LEVEL, Symmetry, real_root_at, symmetry};
use super::compensated::{eval_compensated, eval_compensated_real};
use super::horner::derivative_at;
use super::{C64, Root};

/// The Newton correction of [`newton_polish`] for the roots of a real
/// polynomial, with the same acceptance rules and fewer compensated
/// evaluations, each root read by the clustering rule's
/// [`symmetry`] (the one place that decides realness and pairing):
/// * a [`Symmetry::NearReal`] root is polished as a real number, in real
///   compensated arithmetic, and kept real if it is then a root to
///   [`REAL_LEVEL`] componentwise backward error (and, unless it was
///   exactly real already, `p` changes sign there: [`real_root_at`]);
///   otherwise it is polished as a complex root;
/// * of a pair of [`Symmetry::Partner`]s, the member in the upper half
///   plane is polished once and the other set to its exact conjugate.
pub(super) fn polish_real(a: &[C64], z: &mut [C64]) {
    let ar: Vec<f64> = a.iter().map(|c| c.re).collect();
    let roots: Vec<Root> = z.iter().map(|&value| Root { value, multiplicity: 1 }).collect();
    for (i, s) in symmetry(&ar, &roots).into_iter().enumerate() {
        let zi = roots[i].value;
        match s {
            Symmetry::NearReal => {
                // A point already on the axis stays there (a real Newton
                // step cannot leave it); one next to it moves there only
                // where `p` changes sign.
                match real_polish(&ar, zi.re) {
                    Some(x) if zi.im == 0.0 || real_root_at(&ar, x) => z[i] = C64::new(x, 0.0),
                    _ => z[i] = newton_polish(a, zi),
                }
            }
            Symmetry::Partner(j) if zi.im > 0.0 => {
                z[i] = newton_polish(a, zi);
                z[j] = z[i].conj();
            }
            Symmetry::Partner(_) => {}
            Symmetry::Alone => z[i] = newton_polish(a, zi),
        }
    }
}

/// One Newton correction of the real point `x` for the real polynomial `ar`
/// (ascending), with compensated evaluation, taken under the rules of
/// [`newton_polish`]; the result if it is a root to [`REAL_LEVEL`] componentwise
/// backward error, else `None`.
pub(super) fn real_polish(ar: &[f64], x: f64) -> Option<f64> {
    let accept = REAL_LEVEL;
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
