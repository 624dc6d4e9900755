//! Arithmetic modulo a word-size prime: the image domain of the modular gcd
//! algorithms, shared with `zplane-poly` (one copy of the mechanism).

pub(crate) use zplane_poly::modp::{Fp, PRIMES};
