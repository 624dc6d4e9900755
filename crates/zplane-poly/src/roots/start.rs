//! Start points of the Aberth–Ehrlich iteration from the Newton polygon
//! of the coefficient moduli (Bini, Numer. Algorithms 13, 1996).

use super::C64;
use super::horner::modulus;
use super::scale::upper_hull;

/// The circles of the Newton polygon (Bini, Numer. Algorithms 13, 1996):
/// each edge of the upper convex hull of `(k, log |a_k|)` from `k_0` to
/// `k_1 = k_0 + m` gives `(k_0, m, u)`, `m` roots expected near the circle of
/// radius `u = (|a_{k_0}| / |a_{k_1}|)^(1/m)`. `moduli` are the `|a_k|`,
/// ascending.
pub(super) fn hull_circles(moduli: impl Iterator<Item = f64>) -> Vec<(usize, usize, f64)> {
    let points: Vec<(usize, f64)> =
        moduli.enumerate().filter(|&(_, c)| c > 0.0).map(|(k, c)| (k, c.ln())).collect();
    upper_hull(&points)
        .windows(2)
        .map(|w| {
            let ((k0, l0), (k1, l1)) = (w[0], w[1]);
            let m = k1 - k0;
            (k0, m, ((l0 - l1) / m as f64).exp())
        })
        .collect()
}

/// Initial guesses on the circles of the Newton polygon ([`hull_circles`]),
/// `m` points evenly spaced on a circle, rotated by `2π k_0 / n + 0.7`.
pub(super) fn initial_guesses(a: &[C64]) -> Vec<C64> {
    let n = a.len() - 1;
    let mut z = Vec::with_capacity(n);
    let sigma = 0.7;
    let tau = std::f64::consts::TAU;
    for (k0, m, u) in hull_circles(a.iter().map(|&c| modulus(c))) {
        for j in 0..m {
            let th = tau * j as f64 / m as f64 + tau * k0 as f64 / n as f64 + sigma;
            z.push(C64::from_polar(u, th));
        }
    }
    z
}
