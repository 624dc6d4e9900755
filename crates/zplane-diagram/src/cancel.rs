//! Cancellation of common factors in the numeric evaluation.
//!
//! The final function: [`cancel_common`] divides out the pole factors of
//! the lcm at which the cleared numerator and denominator both vanish to
//! within a rounding-error bound (see [`crate::cleared`]). Inside an atom,
//! a zero and a pole of its continuous product are cancelled only if the
//! function is unchanged by it: to [`AGREE_REL`] relative at the [`PROBES`]
//! (points on and off the unit circle), which a zero and a pole that are
//! merely close, `|z - p| = δ`, fail by about `δ/|x - p|`.

use crate::cleared::Cleared;
use crate::poles::{PoleKey, Poles};

/// How closely a cancelled function must match the uncancelled one at
/// every probe point, relative.
pub(crate) const AGREE_REL: f64 = 1e-11;

/// Probe points `r e^{iθ}`: on the unit circle and off it, at angles that
/// no real pole or textbook pole pair hits.
pub(crate) const PROBES: [(f64, f64); 7] =
    [(1.0, 0.7), (1.0, 1.9), (1.0, 2.8), (0.55, 1.3), (0.8, 2.3), (1.7, 0.4), (2.6, 2.1)];

/// Divides out of `num` and `den` each pole factor of `lcm` (up to its
/// multiplicity) at which both vanish to within their rounding-error
/// bounds; returns the factors divided out, in key order.
pub(crate) fn cancel_common(num: &mut Cleared, den: &mut Cleared, lcm: &Poles) -> Vec<PoleKey> {
    let mut out = Vec::new();
    for (&key, &m) in lcm {
        for _ in 0..m {
            if !(num.vanishes_at(key) && den.vanishes_at(key)) {
                break;
            }
            num.deflate(key);
            den.deflate(key);
            out.push(key);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cleared::tests::term;
    use crate::poles::poles_of;
    use num_complex::Complex64;
    use zplane_poly::Poly;

    #[test]
    fn only_a_factor_both_sides_share_is_divided_out() {
        // N = 2 (z - 0.5) + (z^2 - 0.75 z + 0.125) = (z - 0.5)(z + 1.75),
        // D = (z - 0.5)(z - 0.25) + (0.5 z - 0.25)(z - 0.25)
        //   = 1.5 (z - 0.5)(z - 0.25):
        // D vanishes at 0.25 and N does not; both vanish at 0.5, each
        // through one term's value and the other's factor.
        let (h, q) = (Complex64::new(0.5, 0.0), Complex64::new(0.25, 0.0));
        let lcm = poles_of(&[h, q]);
        let mut num = Cleared {
            terms: vec![
                term(Poly::constant(2.0), poles_of(&[h])),
                term(Poly::from_ascending([0.125, -0.75, 1.0]), Poles::new()),
            ],
        };
        let mut den = Cleared {
            terms: vec![
                term(Poly::one(), poles_of(&[h, q])),
                term(Poly::from_ascending([-0.25, 0.5]), poles_of(&[q])),
            ],
        };
        let gone = cancel_common(&mut num, &mut den, &lcm);
        assert_eq!(gone, [PoleKey::of(h).unwrap()]);
        assert_eq!(num.expand().coeffs(), [1.75, 1.0]);
        assert_eq!(den.expand().coeffs(), [-0.375, 1.5]);
    }
}
