//! `q_to_f64` rounds correctly: against the standard library's decimal
//! parser (correctly rounded by IEEE 754's requirement for conversions),
//! on `n / 10^k` and `n · 10^k` across the whole range, subnormals included.

use num_bigint::BigInt;
use proptest::prelude::*;
use zplane_poly::Q;
use zplane_poly::coeff::q_to_f64;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]
    #[test]
    fn rounds_like_the_decimal_parser(digits in "[1-9][0-9]{0,39}", k in 0u32..340, neg in any::<bool>()) {
        let n: BigInt = digits.parse().unwrap();
        let n = if neg { -n } else { n };
        let p = BigInt::from(10).pow(k);
        let small = Q::new(n.clone(), p.clone());
        prop_assert_eq!(q_to_f64(&small).to_bits(), format!("{n}e-{k}").parse::<f64>().unwrap().to_bits());
        let large = Q::from_integer(&n * &p);
        prop_assert_eq!(q_to_f64(&large).to_bits(), format!("{n}e{k}").parse::<f64>().unwrap().to_bits());
    }
}

#[test]
fn subnormal_and_out_of_range() {
    for s in [
        "4.9e-324",
        "2.5e-324",
        "2.4e-324",
        "1e-320",
        "2.2250738585072011e-308",
        "1.7976931348623157e308",
    ] {
        let (m, e) = s.split_once('e').unwrap();
        let (int, frac) = m.split_once('.').unwrap_or((m, ""));
        let n: BigInt = format!("{int}{frac}").parse().unwrap();
        let e: i32 = e.parse::<i32>().unwrap() - frac.len() as i32;
        let q = if e < 0 {
            Q::new(n, BigInt::from(10).pow(e.unsigned_abs()))
        } else {
            Q::from_integer(n * BigInt::from(10).pow(e as u32))
        };
        assert_eq!(q_to_f64(&q).to_bits(), s.parse::<f64>().unwrap().to_bits(), "{s}");
    }
    let huge = Q::from_integer(BigInt::from(10).pow(400));
    assert!(q_to_f64(&huge).is_infinite() && q_to_f64(&huge) > 0.0);
    assert!(q_to_f64(&-huge.clone()).is_infinite() && q_to_f64(&-huge.clone()) < 0.0);
    assert_eq!(q_to_f64(&(Q::from_integer(1.into()) / huge)).to_bits(), 0);
}
