//! Every worked example of the textbook chapter (seed 002) that the library
//! reaches, with the golden values. Where the seed prints another value, the
//! comment says so.

use zplane::prelude::*;

/// Example 4.3.11: D(z) = z^3 - 2.4z^2 + z - 0.4 = (z - 2)(z^2 - 0.4z + 0.2),
/// exactly (golden `002.4.3.11.poles`).
#[test]
fn ex_4_3_11_denominator_factors_exactly() {
    let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    let (q, r) = d.div_rem(&"z - 2".parse().unwrap()).unwrap();
    assert!(r.is_zero());
    assert_eq!(q, "z^2 - 0.4z + 0.2".parse().unwrap());
}
