//! Times the cancellation inputs of the `sym` bench (same generator), for
//! profiling: `cargo run --release -p zplane-sym --example cancel_profile
//! [case] [iterations]`, case one of `u50`, `u200`, `c1`, `c2`, `c3`, `all`.

use std::time::Instant;

use num_bigint::BigInt;
use num_rational::BigRational;
use zplane_sym::{MPoly, Monomial, RatFn, Symbol};

struct Lcg(u64);

impl Lcg {
    fn draw(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn coeff(&mut self) -> BigRational {
        let n = (self.draw() % 199) as i64 - 99;
        let d = 1 + (self.draw() % 9) as i64;
        BigRational::new(BigInt::from(n), BigInt::from(d))
    }
}

fn univariate(rng: &mut Lcg, deg: u32) -> MPoly {
    let k = Symbol::new("K");
    MPoly::from_terms((0..=deg).map(|e| (Monomial::power(k, e), rng.coeff())))
}

fn exponents(nvars: usize, d: u32) -> Vec<Vec<u32>> {
    match nvars {
        0 => vec![vec![]],
        _ => (0..=d)
            .flat_map(|e| {
                exponents(nvars - 1, d - e).into_iter().map(move |mut rest| {
                    rest.insert(0, e);
                    rest
                })
            })
            .collect(),
    }
}

fn dense(rng: &mut Lcg, nvars: usize, d: u32) -> MPoly {
    let syms = [Symbol::new("K"), Symbol::new("T"), Symbol::new("a")];
    MPoly::from_terms(exponents(nvars, d).into_iter().map(|es| {
        let m = es
            .iter()
            .enumerate()
            .fold(Monomial::one(), |m, (i, &e)| m.mul(&Monomial::power(syms[i], e)));
        (m, rng.coeff())
    }))
}

fn inputs(case: &str) -> (MPoly, MPoly) {
    match case {
        "u50" | "u200" => {
            let n: u32 = case[1..].parse().unwrap_or(50);
            let mut rng = Lcg(u64::from(n));
            let (h, f1, f2) = (
                univariate(&mut rng, n / 2),
                univariate(&mut rng, n / 2),
                univariate(&mut rng, n / 2),
            );
            (&h * &f1, &h * &f2)
        }
        _ => {
            let k: usize = case[1..].parse().unwrap_or(1);
            let d = [4u32, 3, 2][k - 1];
            let mut rng = Lcg(100 + k as u64);
            let (p, q, h) = (dense(&mut rng, k, d), dense(&mut rng, k, d), dense(&mut rng, k, d));
            (&p * &h, &q * &h)
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map_or("all", String::as_str);
    let iters: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(2000);
    let cases: Vec<&str> =
        if case == "all" { vec!["u50", "u200", "c1", "c2", "c3"] } else { vec![case] };
    for c in cases {
        let (num, den) = inputs(c);
        let mut keep = 0usize;
        let mut best = f64::INFINITY;
        // The best of many short rounds: the least disturbed by other load.
        for _ in 0..iters / 10 {
            let t = Instant::now();
            for _ in 0..10 {
                let f = RatFn::try_new(num.clone(), den.clone()).unwrap_or_default();
                keep += f.num().len();
            }
            best = best.min(t.elapsed().as_secs_f64() / f64::from(10) * 1e6);
        }
        println!("{c}: {best:.1} us/call ({keep})");
    }
}
