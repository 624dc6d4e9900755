//! Aberth–Ehrlich for real coefficients: a conjugate pair iterated once.
//!
//! The roots of a real polynomial come in conjugate pairs, and a
//! conjugate-symmetric set of approximations stays symmetric under the
//! Aberth–Ehrlich correction (the correction of `conj z` is the conjugate of
//! the correction of `z`). So an approximation in the upper half plane can
//! stand for itself and its conjugate (a *mirrored* approximation): one
//! Horner pass and one correction serve both, and its conjugate's Aberth term
//! `1/(z - conj z_j)` is added to every sum analytically. That halves the work
//! when most roots are complex.
//!
//! The symmetric iteration cannot by itself turn a pair into two real roots
//! (nor land on a real root with one member): the conjugate's term repels the
//! approximation from the axis, and near a real root the correction jumps
//! across the axis and back. So a mirrored approximation whose correction
//! crosses the real axis, or is larger than its distance to the axis, is
//! *released*: it and its conjugate go on as two independent approximations
//! (the general iteration, complex arithmetic), which find real roots and
//! close pairs as the general method does. A real start point (the odd point
//! of an odd-sized Newton polygon circle) is independent from the start.
//!
//! Every converged configuration of this iteration is one of the general
//! iteration (a restriction of it to a symmetric set), so the result is a
//! full set of approximations each at rounding-level backward error, exactly
//! as [`super::aberth`] gives; `None` when it has not converged, and the caller
//! falls back to the general iteration.

use num_complex::Complex64;

use super::ratio_from;

type C64 = Complex64;

/// One approximation of the iteration.
#[derive(Clone, Copy)]
struct Approx {
    z: C64,
    /// Stands for `z` and `conj z` (then `z.im > 0`).
    mirror: bool,
    done: bool,
    /// The squared relative size of the last correction.
    prev: f64,
}

/// Horner at two points for real coefficients (`a` at `x`, `b` at `y`, equal
/// lengths): value, derivative and running error bound, as `super::horner_d2`.
#[inline]
fn horner_real2(a: &[f64], x: C64, b: &[f64], y: C64) -> [(C64, C64, f64); 2] {
    let n = a.len() - 1;
    let l1 = |c: C64| c.re.abs() + c.im.abs();
    let (ax, ay) = (x.norm_sqr().sqrt(), y.norm_sqr().sqrt());
    let (mut p, mut q) = (C64::new(a[n], 0.0), C64::new(b[n], 0.0));
    let (mut dp, mut dq) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
    let (mut ep, mut eq) = (a[n].abs() * 0.5, b[n].abs() * 0.5);
    for k in (0..n).rev() {
        dp = dp * x + p;
        dq = dq * y + q;
        p = C64::new(p.re * x.re - p.im * x.im + a[k], p.re * x.im + p.im * x.re);
        q = C64::new(q.re * y.re - q.im * y.im + b[k], q.re * y.im + q.im * y.re);
        ep = ep * ax + l1(p);
        eq = eq * ay + l1(q);
    }
    let u = f64::EPSILON * 0.5;
    [(p, dp, u * (2.0 * ep - l1(p)).max(0.0) * 4.0), (q, dq, u * (2.0 * eq - l1(q)).max(0.0) * 4.0)]
}

/// The Newton ratios and rounding-level tests at two points (`super::newton_ratio2`
/// for real coefficients).
#[inline]
fn ratios2(a: &[f64], rev: &[f64], x: C64, y: C64) -> [(C64, bool); 2] {
    let n = a.len() - 1;
    let pick = |z: C64| if z.norm_sqr() <= 1.0 { (a, z, false) } else { (rev, z.inv(), true) };
    let (c1, w1, inv1) = pick(x);
    let (c2, w2, inv2) = pick(y);
    let [h1, h2] = horner_real2(c1, w1, c2, w2);
    [ratio_from(n, w1, inv1, h1), ratio_from(n, w2, inv2, h2)]
}

/// Conjugate-symmetric start points on the circles of the Newton polygon
/// (`super::hull_circles`): `m` points on a circle are `m/2` mirrored
/// approximations at angles `(2j + 1)π/m`; the odd points of odd-sized
/// circles are taken two at a time as one mirrored approximation at the
/// geometric mean of the two radii (angles spread over `(0.1π, 0.9π)` by the
/// golden ratio), and a last odd point (odd degree) is one real start point.
fn initial(a: &[f64]) -> Vec<Approx> {
    let mut out = Vec::with_capacity(a.len());
    let pi = std::f64::consts::PI;
    let free = |z: C64, mirror: bool| Approx { z, mirror, done: false, prev: f64::INFINITY };
    let mut odd: Option<f64> = None;
    let mut odd_pairs = 0;
    for (_, m, u) in super::hull_circles(a.iter().map(|c| c.abs())) {
        for j in 0..m / 2 {
            let th = (2 * j + 1) as f64 * pi / m as f64;
            out.push(free(C64::from_polar(u, th), true));
        }
        if m % 2 == 1 {
            match odd.take() {
                None => odd = Some(u),
                Some(v) => {
                    let t = (odd_pairs as f64 * 0.618_033_988_749_895).fract();
                    let th = pi * (0.1 + 0.8 * t);
                    out.push(free(C64::from_polar((u * v).sqrt(), th), true));
                    odd_pairs += 1;
                }
            }
        }
    }
    if let Some(u) = odd {
        out.push(free(C64::new(u, 0.0), false));
    }
    out
}

/// The Aberth–Ehrlich iteration with mirrored conjugate pairs (see the module
/// documentation) for the real polynomial `Σ a_k x^k` (ascending, degree at
/// least 2, largest coefficient near 1). Returns all `n` roots, each pair as
/// exact conjugates, or `None` if some approximation has not reached
/// rounding-level backward error after `max_iter` sweeps.
pub(super) fn aberth_real(a: &[f64], max_iter: usize) -> Option<Vec<C64>> {
    let n = a.len() - 1;
    let rev: Vec<f64> = a.iter().rev().copied().collect();
    let mut s = initial(a);
    if s.iter().map(|x| if x.mirror { 2 } else { 1 }).sum::<usize>() != n {
        return None;
    }
    for _ in 0..max_iter {
        let mut all = true;
        let mut i = 0;
        while i < s.len() {
            if s[i].done {
                i += 1;
                continue;
            }
            let next = (i + 1..s.len()).find(|&j| !s[j].done);
            let j = next.unwrap_or(i);
            let [ri, rj] = ratios2(a, &rev, s[i].z, s[j].z);
            let evals = [(i, ri), (j, rj)];
            let count = if next.is_some() { 2 } else { 1 };
            for &(k, (ratio, ok)) in &evals[..count] {
                if ok {
                    s[k].done = true;
                } else {
                    all = false;
                    update(&mut s, k, ratio);
                }
            }
            i = j + 1;
        }
        if all {
            break;
        }
    }
    if !s.iter().all(|x| x.done) {
        return None;
    }
    let mut z = Vec::with_capacity(n);
    for x in &s {
        z.push(x.z);
        if x.mirror {
            z.push(x.z.conj());
        }
    }
    // Two approximations that met (an approximation frozen by the
    // rounding-level residual test inside another's pseudozero neighbourhood,
    // seen at degree 1000 in the bench) would report one root twice and miss
    // another: the general iteration decides instead. Distinct simple roots
    // are far apart at this scale, and the approximations of a multiple root
    // of a float polynomial are about `ε^(1/m) |z|` apart.
    if has_coincident(&z) {
        return None;
    }
    Some(z)
}

/// Whether two of `z` are within `1e-10` (relative) of each other.
fn has_coincident(z: &[C64]) -> bool {
    let mut order: Vec<usize> = (0..z.len()).collect();
    order.sort_by(|&i, &j| z[i].re.total_cmp(&z[j].re));
    for (t, &i) in order.iter().enumerate() {
        let r2 = 1e-20 * z[i].norm_sqr();
        for &j in &order[t + 1..] {
            let dx = z[j].re - z[i].re;
            if dx * dx > r2 {
                break;
            }
            if (z[j] - z[i]).norm_sqr() <= r2 {
                return true;
            }
        }
    }
    false
}

/// The Aberth correction of approximation `k` from its Newton ratio; releases
/// a mirrored approximation whose correction reaches the real axis.
#[inline]
fn update(s: &mut Vec<Approx>, k: usize, ratio: C64) {
    let zk = s[k].z;
    let mut sum = C64::new(0.0, 0.0);
    for (j, x) in s.iter().enumerate() {
        let d = zk - x.z;
        if x.mirror {
            // 1/(z - y) + 1/(z - conj y) = 2 (z - Re y) / ((z - y)(z - conj y)):
            // one reciprocal for the pair. For j = k only the conjugate's term
            // 1/(2i Im z) counts.
            let t = if j == k {
                C64::new(0.0, -0.5 / zk.im)
            } else {
                let e = C64::new(d.re, zk.im + x.z.im);
                let den = d * e;
                let q = den.norm_sqr();
                if q > 0.0 { (d + e) * den.conj() * (1.0 / q) } else { C64::new(0.0, 0.0) }
            };
            sum += t;
        } else if j != k {
            let q = d.norm_sqr();
            if q > 0.0 {
                sum += d.conj() * (1.0 / q);
            }
        }
    }
    let w = ratio / (C64::new(1.0, 0.0) - ratio * sum);
    if !(w.re.is_finite() && w.im.is_finite()) {
        return;
    }
    let new = zk - w;
    let rel = w.norm_sqr() / zk.norm_sqr();
    let prev = std::mem::replace(&mut s[k].prev, rel);
    if s[k].mirror && (new.im <= 0.0 || new.im * new.im < w.norm_sqr()) {
        // Released: the two members go on independently, moved apart along
        // the axis (by the larger of the distance to the axis and half the
        // correction) so that the general iteration does not start from a
        // symmetric pair, which it separates only slowly.
        let h = new.im.abs().max(w.norm() * 0.5);
        let (z1, z2) = (new + h, new.conj() - h);
        s[k] = Approx { z: z1, mirror: false, done: false, prev: f64::INFINITY };
        s.push(Approx { z: z2, mirror: false, done: false, prev: f64::INFINITY });
        return;
    }
    s[k].z = new;
    // Below 1e-7 |z| and at least squaring the previous relative correction
    // (cubic convergence of a simple root): the next correction is below
    // rounding (as in `super::aberth`).
    s[k].done = rel <= 1e-14 && rel <= prev * prev;
}
