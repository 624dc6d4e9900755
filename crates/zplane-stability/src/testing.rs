//! Support shared by the crate's tests and the workspace's benches: the
//! seeded random polynomial that the verdict tests, the `stability_verdict`
//! bench and their peer script (`benches/peers/stability_random_mpmath.py`)
//! all build by the same rule. Not part of the crate's interface.

use zplane_poly::{Poly, Q};

/// `Σ a_k z^k`, `k = 0 … n`, with `a_k = (x mod 201) - 100` for successive
/// outputs `x` of splitmix64 seeded with `seed` (`a_0` first; a zero `a_0` or
/// `a_n` replaced by 1): a random integer polynomial of degree `n` whose
/// roots cluster near the unit circle. `benches/peers/stability_random_mpmath.py`
/// builds the same coefficients and certifies the root counts (for example
/// `300 18`: 156 of the 300 roots outside).
///
/// # Examples
/// The coefficients for `n = 10`, seed 18, as the peer script's `coeffs(10, 18)` prints them:
/// ```
/// use zplane_poly::Q;
/// let p = zplane_stability::testing::random_poly(10, 18);
/// let a: Vec<Q> = [-57, -70, -99, 49, -94, -57, 26, -32, 61, -83, 41]
///     .iter()
///     .map(|&k: &i64| Q::from_integer(k.into()))
///     .collect();
/// assert_eq!(p.coeffs(), &a[..]);
/// ```
#[must_use]
pub fn random_poly(n: usize, seed: u64) -> Poly<Q> {
    let mut state = seed;
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let mut a: Vec<i64> = (0..=n).map(|_| (next() % 201) as i64 - 100).collect();
    for k in [0, n] {
        if a[k] == 0 {
            a[k] = 1;
        }
    }
    Poly::from_ascending(a.into_iter().map(|c| Q::from_integer(c.into())).collect::<Vec<_>>())
}

/// A polynomial over `Q` from text, for the unit tests (panics on bad text).
#[cfg(test)]
pub(crate) fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}
