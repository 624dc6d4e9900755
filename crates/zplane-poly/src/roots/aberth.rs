//! The Aberth–Ehrlich simultaneous iteration in Gauss–Seidel order (the
//! general, complex form; the conjugate-pair form is `real_aberth`).

use super::C64;
use super::horner::{newton_ratio, newton_ratio2};
use super::start::initial_guesses;

/// The Aberth–Ehrlich iteration in Gauss–Seidel form; `None` if some root
/// has not reached rounding-level backward error after `max_iter` sweeps.
pub(super) fn aberth(a: &[C64], max_iter: usize) -> Option<Vec<C64>> {
    let n = a.len() - 1;
    let rev: Vec<C64> = a.iter().rev().copied().collect();
    let mut z = initial_guesses(a);
    let mut done = vec![false; n];
    // The squared relative size of each root's last correction.
    let mut prev_step = vec![f64::INFINITY; n];
    // The Aberth correction of root i from its Newton ratio; whether the
    // correction says the root has converged.
    let update = |z: &mut [C64], prev_step: &mut [f64], i: usize, ratio: C64| -> bool {
        let zi = z[i];
        let mut s = C64::new(0.0, 0.0);
        for (j, zj) in z.iter().enumerate() {
            if j != i {
                let d = zi - zj;
                let q = d.norm_sqr();
                if q > 0.0 {
                    s += d.conj() * (1.0 / q);
                }
            }
        }
        let w = ratio / (C64::new(1.0, 0.0) - ratio * s);
        if w.re.is_finite() && w.im.is_finite() {
            z[i] = zi - w;
            let rel = w.norm_sqr() / zi.norm_sqr();
            let prev = std::mem::replace(&mut prev_step[i], rel);
            // Below 1e-7 |z| and at least squaring the previous relative
            // correction (a simple root in its cubic convergence region; a
            // multiple root converges linearly and goes on to the residual
            // test): the next correction is below rounding.
            return rel <= 1e-14 && rel <= prev * prev;
        }
        false
    };
    for _ in 0..max_iter {
        let mut all = true;
        let mut i = 0;
        while i < n {
            if done[i] {
                i += 1;
                continue;
            }
            // Horner runs for two active roots at once; the corrections are
            // still applied one after the other (Gauss–Seidel: the second
            // root's sum sees the first root's new value), exactly as if
            // evaluated one at a time, since p(z_j) does not depend on z_i.
            let next = (i + 1..n).find(|&j| !done[j]);
            let (evals, last) = match next {
                Some(j) => {
                    let [ri, rj] = newton_ratio2(a, &rev, z[i], z[j]);
                    ([(i, ri), (j, rj)], j)
                }
                None => {
                    let ri = newton_ratio(a, &rev, z[i]);
                    ([(i, ri), (usize::MAX, ri)], i)
                }
            };
            for (k, (ratio, ok)) in evals {
                if k == usize::MAX {
                    continue;
                }
                if ok {
                    done[k] = true;
                } else {
                    all = false;
                    done[k] = update(&mut z, &mut prev_step, k, ratio);
                }
            }
            i = last + 1;
        }
        if all {
            return Some(z);
        }
    }
    if done.iter().all(|&d| d) { Some(z) } else { None }
}
