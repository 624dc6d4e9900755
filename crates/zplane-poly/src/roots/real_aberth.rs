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
//! close pairs as the general method does.
//!
//! Real start points (where the dominant binomial of a Newton polygon edge
//! has a real root, see `initial`) stay on the axis: in a symmetric set the
//! Aberth sum at a real point is real, so they are iterated in real
//! arithmetic, a quarter of the complex work. That is the common case for
//! the zeros of sampled systems, all real and far apart, each alone on its
//! circle and found in a few sweeps. A real approximation that has not
//! converged in 30 sweeps (a real start where the roots are a pair) leaves
//! the axis and goes on as an independent one.
//!
//! Every converged configuration of this iteration is one of the general
//! iteration (a restriction of it to a symmetric set), so the result is a
//! full set of approximations each at rounding-level backward error, exactly
//! as [`super::aberth`] gives; `None` when it has not converged, and the caller
//! falls back to the general iteration.

use num_complex::Complex64;

use super::horner::{horner_n, ratio_from};

type C64 = Complex64;

/// One approximation of the iteration.
#[derive(Clone, Copy)]
struct Approx {
    z: C64,
    /// Stands for `z` and `conj z` (then `z.im > 0`).
    mirror: bool,
    /// On the real axis and iterated in real arithmetic (then `z.im == 0`).
    real: bool,
    done: bool,
    /// The squared relative size of the last correction.
    prev: f64,
    /// Sweeps taken on the real axis.
    sweeps: u32,
}

/// The Newton ratios and rounding-level tests at two points (`super::newton_ratio2`
/// for real coefficients).
#[inline]
fn ratios2(a: &[f64], rev: &[f64], x: C64, y: C64) -> [(C64, bool); 2] {
    let n = a.len() - 1;
    let pick = |z: C64| if z.norm_sqr() <= 1.0 { (a, z, false) } else { (rev, z.inv(), true) };
    let (c1, w1, inv1) = pick(x);
    let (c2, w2, inv2) = pick(y);
    let [h1, h2] = horner_n([c1, c2], [w1, w2]);
    [ratio_from(n, w1, inv1, h1), ratio_from(n, w2, inv2, h2)]
}

/// The Newton ratio and the rounding-level test at a real point from
/// Horner's `(value, derivative, error bound)` at `w` (`w = 1/x` when
/// `inverted`), as `super::ratio_from`.
#[inline]
fn real_ratio(n: usize, w: f64, inverted: bool, (p, d, e): (f64, f64, f64)) -> (f64, bool) {
    if !inverted {
        return (p / d, p.abs() <= e);
    }
    // p(x) = x^n q(w), p'(x) = x^(n-1) (n q(w) - w q'(w)).
    let ratio = if p == 0.0 { 0.0 } else { 1.0 / (w * (n as f64 - w * d / p)) };
    (ratio, p.abs() <= e)
}

/// [`ratios2`] at `N` real points.
#[inline]
fn real_ratios<const N: usize>(a: &[f64], rev: &[f64], xs: [f64; N]) -> [(f64, bool); N] {
    let n = a.len() - 1;
    let inv: [bool; N] = std::array::from_fn(|l| xs[l].abs() > 1.0);
    let cs: [&[f64]; N] = std::array::from_fn(|l| if inv[l] { rev } else { a });
    let ws: [f64; N] = std::array::from_fn(|l| if inv[l] { 1.0 / xs[l] } else { xs[l] });
    let h = horner_n(cs, ws);
    std::array::from_fn(|l| real_ratio(n, ws[l], inv[l], h[l]))
}

/// The approximations' parts and Aberth weights (2 for a mirrored one, which
/// stands for two) side by side, for the real Aberth sums ([`real_sum`]).
struct Points {
    re: Vec<f64>,
    im: Vec<f64>,
    wt: Vec<f64>,
}

impl Points {
    /// Refills the buffers from `s` (kept from sweep to sweep: no allocation).
    fn fill(&mut self, s: &[Approx]) {
        self.re.clear();
        self.im.clear();
        self.wt.clear();
        self.re.extend(s.iter().map(|x| x.z.re));
        self.im.extend(s.iter().map(|x| x.z.im));
        self.wt.extend(s.iter().map(|x| if x.mirror { 2.0 } else { 1.0 }));
    }
}

/// `Σ_j wt_j Re 1/(x - y_j)` over the points other than `x` itself: the
/// Aberth sum at a real point (a mirrored pair's two terms have equal real
/// parts and opposite imaginary ones). Four lanes, no branch, so that the
/// divisions run two at a time.
#[inline(never)]
fn real_sum(x: f64, p: &Points) -> f64 {
    let term = |r: f64, i: f64, w: f64| {
        let d = x - r;
        let q = d * d + i * i;
        if q > 0.0 { w * d / q } else { 0.0 }
    };
    let mut acc = [0.0f64; 4];
    let (cr, ci, cw) = (p.re.chunks_exact(4), p.im.chunks_exact(4), p.wt.chunks_exact(4));
    let (tr, ti, tw) = (cr.remainder(), ci.remainder(), cw.remainder());
    for ((r, i), w) in cr.zip(ci).zip(cw) {
        for l in 0..4 {
            acc[l] += term(r[l], i[l], w[l]);
        }
    }
    let mut s = (acc[0] + acc[2]) + (acc[1] + acc[3]);
    for ((&r, &i), &w) in tr.iter().zip(ti).zip(tw) {
        s += term(r, i, w);
    }
    s
}

/// Conjugate-symmetric start points on the circles of the Newton polygon
/// (`super::hull_circles`). An edge from `k_0` to `k_0 + m` says that near
/// its circle the two terms `a_{k_0} + a_{k_0+m} x^m` dominate, so its `m`
/// points are the roots of that binomial: `u e^{i(2πj + arg c)/m}` with
/// `c = -a_{k_0}/a_{k_0+m}` real; those off the axis come in conjugate
/// pairs, one mirrored approximation each.
///
/// A point on the axis is *confirmed* where `p` changes sign across its
/// circle's annulus on that side of 0 (between the geometric means of its
/// radius and the neighbouring circles' radii) by more than the rounding
/// errors of Horner's rule: an odd number of real roots lies there. If at
/// least three quarters of the axis points are confirmed, all are real
/// starts: sampled systems'
/// zeros, all real and far apart, each alone on its circle, start within a
/// small factor of themselves (at order 30, 25 of 29 confirmed; the other
/// four are real roots that the polygon misplaces by an annulus, which the
/// real iteration sorts out). Otherwise the binomials' real roots say little
/// (ten roots of modulus 0.5 to 0.99 gave ten circles of one point each,
/// radii 0.23 to 1.67, none confirmed): the unconfirmed points are taken two
/// at a time as one mirrored approximation at the geometric mean of the two
/// radii (angles spread over `(0.1π, 0.9π)` by the golden ratio), and a last
/// one (odd degree) stays a real start.
fn initial(a: &[f64]) -> Vec<Approx> {
    let n = a.len() - 1;
    let mut out = Vec::with_capacity(n);
    let pi = std::f64::consts::PI;
    let free = |z: C64, mirror: bool| Approx {
        z,
        mirror,
        real: !mirror,
        done: false,
        prev: f64::INFINITY,
        sweeps: 0,
    };
    let circles = super::start::hull_circles(a.iter().map(|c| c.abs()));
    // The sign of p at x by Horner, `None` within twice its running error
    // bound (between close real roots p cancels to rounding level).
    let sign_at = |x: f64| {
        let [(p, _, bound)] = horner_n([a], [x]);
        (p.abs() > 2.0 * bound).then_some(p < 0.0)
    };
    // Sign of p near 0 and towards ±∞ on the side `neg`.
    let sign_inner = Some(a[0] < 0.0);
    let sign_outer = |neg: bool| Some((a[n] < 0.0) != (neg && n % 2 == 1));
    let mut unconfirmed: Vec<f64> = Vec::new();
    // The points on the axis, with whether a sign change confirms them.
    let mut axis: Vec<(f64, bool)> = Vec::new();
    for (i, &(k0, m, u)) in circles.iter().enumerate() {
        // arg c: 0 when a_{k0} and a_{k0+m} differ in sign, else π.
        let phase = if (a[k0] < 0.0) != (a[k0 + m] < 0.0) { 0.0 } else { pi };
        let lo = (i > 0).then(|| (circles[i - 1].2 * u).sqrt());
        let hi = circles.get(i + 1).map(|c| (c.2 * u).sqrt());
        let mut on_axis: [Option<f64>; 2] = [None, None];
        for j in 0..m {
            let th = (2.0 * pi * j as f64 + phase) / m as f64;
            if th.abs() < 1e-12 {
                on_axis[0] = Some(u);
            } else if (th - pi).abs() < 1e-12 {
                on_axis[1] = Some(-u);
            } else if th < pi {
                out.push(free(C64::from_polar(u, th), true));
            }
        }
        for x in on_axis.into_iter().flatten() {
            let neg = x < 0.0;
            let s_lo = lo.map_or(sign_inner, |r| sign_at(if neg { -r } else { r }));
            let s_hi = hi.map_or(sign_outer(neg), |r| sign_at(if neg { -r } else { r }));
            // A sign change that rounding cannot have made.
            let confirmed = s_lo.is_some() && s_hi.is_some() && s_lo != s_hi;
            axis.push((x, confirmed));
        }
    }
    // Mostly confirmed (real roots whose circles are only roughly where the
    // polygon puts them: two in one annulus, none in the next): all stay on
    // the axis, where the real iteration sorts them out. Otherwise the
    // unconfirmed ones go off it.
    let confirmed = axis.iter().filter(|x| x.1).count();
    let keep_all = 4 * confirmed >= 3 * axis.len();
    for &(x, ok) in &axis {
        if ok || keep_all {
            out.push(free(C64::new(x, 0.0), false));
        } else {
            unconfirmed.push(x.abs());
        }
    }
    for (t, pair) in unconfirmed.chunks(2).enumerate() {
        if let [u, v] = *pair {
            let th = pi * (0.1 + 0.8 * (t as f64 * 0.618_033_988_749_895).fract());
            out.push(free(C64::from_polar((u * v).sqrt(), th), true));
        } else {
            // The odd one out: the real root that an odd degree has.
            let neg = (a[0] < 0.0) == (a[n] < 0.0);
            out.push(free(C64::new(if neg { -pair[0] } else { pair[0] }, 0.0), false));
        }
    }
    out
}

/// The Aberth–Ehrlich iteration with mirrored conjugate pairs (see the module
/// documentation) for the real polynomial `Σ a_k x^k` (ascending, degree at
/// least 2, largest coefficient near 1). Returns all `n` roots, each pair as
/// exact conjugates, or `None` if some approximation has not reached
/// rounding-level backward error after `max_iter` sweeps.
pub(super) fn aberth_real(a: &[f64], max_iter: usize) -> Option<Vec<C64>> {
    iterate(a, initial(a), max_iter)
}

/// The iteration of [`aberth_real`] from the start points `s`.
fn iterate(a: &[f64], mut s: Vec<Approx>, max_iter: usize) -> Option<Vec<C64>> {
    let n = a.len() - 1;
    let rev: Vec<f64> = a.iter().rev().copied().collect();
    if s.iter().map(|x| if x.mirror { 2 } else { 1 }).sum::<usize>() != n {
        return None;
    }
    let mut active: Vec<usize> = Vec::with_capacity(s.len() + n);
    let mut pts = Points { re: Vec::new(), im: Vec::new(), wt: Vec::new() };
    for _ in 0..max_iter {
        // A real approximation that has not converged in `AXIS_SWEEPS` sweeps
        // may be heading for a complex pair (the binomial's real point was a
        // poor guess): it leaves the axis and goes on as a general one.
        for x in s.iter_mut().filter(|x| x.real && !x.done && x.sweeps >= AXIS_SWEEPS) {
            x.real = false;
            x.z.im = x.z.re.abs().max(f64::MIN_POSITIVE) * 1e-3;
            x.prev = f64::INFINITY;
        }
        let mut all = true;
        // Real approximations first, four at a time in real arithmetic; then
        // the others, two at a time in complex arithmetic. Corrections are
        // applied one after the other (Gauss–Seidel).
        active.clear();
        active.extend((0..s.len()).filter(|&i| !s[i].done && s[i].real));
        if !active.is_empty() {
            pts.fill(&s);
        }
        for group in active.chunks(4) {
            let idx: [usize; 4] = std::array::from_fn(|l| group[l.min(group.len() - 1)]);
            let r = real_ratios(a, &rev, idx.map(|k| s[k].z.re));
            for (&k, &(ratio, ok)) in idx.iter().zip(&r).take(group.len()) {
                if ok {
                    s[k].done = true;
                } else {
                    all = false;
                    update_real(&mut s[k], &pts, ratio);
                    pts.re[k] = s[k].z.re;
                }
            }
        }
        active.clear();
        active.extend((0..s.len()).filter(|&i| !s[i].done && !s[i].real));
        for pair in active.chunks(2) {
            let (i, j) = (pair[0], pair[pair.len() - 1]);
            let [ri, rj] = ratios2(a, &rev, s[i].z, s[j].z);
            for &(k, (ratio, ok)) in &[(i, ri), (j, rj)][..pair.len()] {
                if ok {
                    s[k].done = true;
                } else {
                    all = false;
                    update(&mut s, k, ratio);
                }
            }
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

/// Sweeps a real approximation takes on the axis before it may leave it.
const AXIS_SWEEPS: u32 = 30;

/// The Aberth correction of the real approximation `x` from its Newton
/// ratio, `pts` holding every approximation (`x` among them). In a
/// conjugate-symmetric set the Aberth sum at a real point is real; the
/// imaginary parts of unpaired general approximations (near conjugates of
/// each other once converging) are dropped, which keeps the point on the
/// axis and changes nothing at convergence, where the residual test decides.
#[inline]
fn update_real(x: &mut Approx, pts: &Points, ratio: f64) {
    let r = x.z.re;
    let w = ratio / (1.0 - ratio * real_sum(r, pts));
    if !w.is_finite() {
        return;
    }
    let rel = (w * w) / (r * r);
    let prev = std::mem::replace(&mut x.prev, rel);
    x.z.re = r - w;
    x.sweeps += 1;
    x.done = rel <= 1e-14 && rel <= prev * prev;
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
        s[k] = Approx {
            z: z1,
            mirror: false,
            real: false,
            done: false,
            prev: f64::INFINITY,
            sweeps: 0,
        };
        s.push(Approx {
            z: z2,
            mirror: false,
            real: false,
            done: false,
            prev: f64::INFINITY,
            sweeps: 0,
        });
        return;
    }
    s[k].z = new;
    // Below 1e-7 |z| and at least squaring the previous relative correction
    // (cubic convergence of a simple root): the next correction is below
    // rounding (as in `super::aberth`).
    s[k].done = rel <= 1e-14 && rel <= prev * prev;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `(x - 1.1)(x^2 - 1.9x + 0.9106)`: roots 1.1 and 0.95 ± 0.09j. Every
    /// edge of its Newton polygon has length one, so all three binomial
    /// points are on the axis; the sign test keeps one of them real (the
    /// annulus with the root 1.1) and pairs the others.
    #[test]
    fn unconfirmed_axis_points_are_paired() {
        let a = [-1.1 * 0.9106, 0.9106 + 1.1 * 1.9, -(1.9 + 1.1), 1.0];
        let s = initial(&a);
        assert_eq!(s.iter().filter(|x| x.real).count(), 1);
        assert_eq!(s.iter().filter(|x| x.mirror).count(), 1);
        check_pair_case(&a, aberth_real(&a, 60).expect("converges"));
        // Forced to start all on the axis, two leave it for the pair.
        let real = |x: f64| Approx {
            z: C64::new(x, 0.0),
            mirror: false,
            real: true,
            done: false,
            prev: f64::INFINITY,
            sweeps: 0,
        };
        let s = vec![real(0.33), real(1.0), real(3.0)];
        check_pair_case(&a, iterate(&a, s, 60).expect("converges"));
    }

    fn check_pair_case(a: &[f64], z: Vec<C64>) {
        assert_eq!(z.len(), a.len() - 1);
        let reals: Vec<f64> = z.iter().filter(|c| c.im == 0.0).map(|c| c.re).collect();
        assert_eq!(reals.len(), 1, "{z:?}");
        assert!((reals[0] - 1.1).abs() < 1e-12);
        let pair: Vec<&C64> = z.iter().filter(|c| c.im != 0.0).collect();
        assert_eq!(pair.len(), 2);
        for c in pair {
            assert!((c.re - 0.95).abs() < 1e-10 && (c.im.abs() - 0.09).abs() < 1e-10, "{c}");
        }
    }

    /// Sampling zeros (all real, negative, far apart) start one to a circle
    /// on the axis.
    #[test]
    fn spread_real_roots_start_on_the_axis() {
        let roots = [-1e-6, -1e-3, -0.3, -1.0, -4.0, -1e3];
        let mut a = vec![1.0];
        for r in roots {
            let mut b = vec![0.0; a.len() + 1];
            for (k, c) in a.iter().enumerate() {
                b[k] -= r * c;
                b[k + 1] += c;
            }
            a = b;
        }
        let s = initial(&a);
        assert!(s.iter().all(|x| x.real && x.z.re < 0.0));
        let z = aberth_real(&a, 60).expect("converges");
        assert!(z.iter().all(|c| c.im == 0.0));
    }
}
