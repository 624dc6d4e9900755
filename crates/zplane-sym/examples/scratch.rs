//! Scratch timing.
use std::time::Instant;
use num_bigint::BigInt;
use zplane_poly::Q;
use zplane_sym::{MPoly, Monomial, RatFn, Symbol};
struct Lcg(u64);
impl Lcg { fn d(&mut self, m: u64) -> u64 { self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); (self.0 >> 33) % m } }
fn mp(r: &mut Lcg, n: usize) -> MPoly {
    let k = r.d(n as u64 + 1) as usize;
    MPoly::from_terms((0..k).map(|_| {
        let m = Monomial::power(Symbol::new("K"), r.d(3) as u32).mul(&Monomial::power(Symbol::new("T"), r.d(3) as u32)).mul(&Monomial::power(Symbol::new("a"), r.d(2) as u32));
        (m, Q::new(BigInt::from(r.d(13) as i64 - 6), BigInt::from(1 + r.d(3) as i64)))
    }))
}
fn rf(r: &mut Lcg) -> RatFn { loop { let n = mp(r, 3); let d = mp(r, 2); if !d.is_zero() { return RatFn::try_new(n, d).unwrap(); } } }
fn main() {
    let t = Symbol::new("T");
    for seed in 0..300u64 {
        let mut r = Lcg(seed);
        let a = rf(&mut r); let b = rf(&mut r);
        if b.is_zero_value() { continue; }
        let t0 = Instant::now();
        let (da, db) = (a.derivative(t), b.derivative(t));
        let t1 = t0.elapsed();
        let _ = (&a * &b).derivative(t);
        let t2 = t0.elapsed();
        let lhs = a.checked_div(&b).unwrap().derivative(t);
        let t3 = t0.elapsed();
        let rhs = (&(&da * &b) - &(&a * &db)).checked_div(&b.pow(2)).unwrap();
        let t4 = t0.elapsed();
        assert_eq!(lhs, rhs);
        if t4.as_millis() > 50 { println!("seed {seed}: {t1:?} {t2:?} {t3:?} {t4:?}\n a = {a}\n b = {b}"); }
    }
}
