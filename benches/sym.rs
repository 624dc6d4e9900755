//! Benches of the sym area: multiplication, gcd and cancellation of exact
//! polynomials and rational functions.
//!
//! Inputs (identical in `benches/peers/sym_sympy.py`, which times SymPy and
//! python-flint on them): a 64-bit LCG `x ← x·6364136223846793005 +
//! 1442695040888963407 (mod 2^64)`, each draw `v = x >> 33`; a rational
//! coefficient takes two draws, `n = v1 mod 199 − 99` and `d = 1 + v2 mod 9`.
//! * `univariate_*/{50,200}` (seed `n`): `a`, `b` of degree `n` (coefficients
//!   from the constant term up) for `mul`; for `gcd` and `cancel`, `g`, `f1`,
//!   `f2` of degree `n/2` and `a = g f1`, `b = g f2`.
//! * `cancel/{1,2,3}` (seed `100 + k`): `p`, `q`, `g` dense in the monomials
//!   of total degree ≤ 4, 3, 2 in the first k of `K, T, a` (exponent tuples in
//!   nested-loop order), and the quotient `(p g)/(q g)` is reduced.

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use num_bigint::BigInt;
use zplane::sym::{MPoly, Monomial, RatFn, Symbol, gcd::gcd};

struct Lcg(u64);

impl Lcg {
    fn draw(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn coeff(&mut self) -> num_rational::BigRational {
        let n = (self.draw() % 199) as i64 - 99;
        let d = 1 + (self.draw() % 9) as i64;
        num_rational::BigRational::new(BigInt::from(n), BigInt::from(d))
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

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("sym");
    for n in [50u32, 200] {
        let mut rng = Lcg(u64::from(n));
        let (a, b) = (univariate(&mut rng, n), univariate(&mut rng, n));
        g.bench_with_input(BenchmarkId::new("univariate_mul", n), &n, |bch, _| {
            bch.iter(|| &a * &b)
        });
        let mut rng = Lcg(u64::from(n));
        let (h, f1, f2) =
            (univariate(&mut rng, n / 2), univariate(&mut rng, n / 2), univariate(&mut rng, n / 2));
        let (x, y) = (&h * &f1, &h * &f2);
        g.bench_with_input(BenchmarkId::new("univariate_gcd", n), &n, |bch, _| {
            bch.iter(|| gcd(&x, &y))
        });
        g.bench_with_input(BenchmarkId::new("univariate_cancel", n), &n, |bch, _| {
            bch.iter(|| RatFn::try_new(x.clone(), y.clone()))
        });
    }
    for (k, d) in [(1usize, 4u32), (2, 3), (3, 2)] {
        let mut rng = Lcg(100 + k as u64);
        let (p, q, h) = (dense(&mut rng, k, d), dense(&mut rng, k, d), dense(&mut rng, k, d));
        let (num, den) = (&p * &h, &q * &h);
        g.bench_with_input(BenchmarkId::new("cancel", k), &k, |bch, _| {
            bch.iter(|| RatFn::try_new(num.clone(), den.clone()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
