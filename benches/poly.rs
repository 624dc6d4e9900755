//! Benches of the poly area: numeric roots at degrees 10, 50, 200 and 1000.
//!
//! Families (seeded, the formulas below; every polynomial is also written to
//! `families.json` so that `benches/peers/roots_numpy.py` solves exactly the
//! same coefficients):
//! * `normal`: coefficients independent standard normal (splitmix64 seeded
//!   with `1000 + n`, Box–Muller);
//! * `circles`: `n/2` conjugate pairs `r e^{±iθ}`, `r` uniform in
//!   `[0.5, 0.99]`, `θ` uniform in `[0.05, π - 0.05]` (seed `2000 + n`),
//!   coefficients expanded in `f64` — the pole sets of stable filters;
//! * `wilkinson`: roots `k/n`, `k = 1..n`, only at `n = 10, 20` (beyond that
//!   the roots are not determined by `f64` coefficients at all).
//!
//! Besides the criterion timings, the bench writes, to `$ROOTS_BENCH_DIR` (or
//! cargo's bench temporary directory), `families.json` (coefficients highest
//! power first, and reference roots: companion eigenvalues refined by Newton
//! with compensated evaluation, i.e. the roots of the float polynomial to
//! about `ε |r|`) and `rust.json` (time per call, best of repeated runs; the
//! largest componentwise backward error `|p(r)| / Σ|a_k||r|^k`; the largest
//! relative distance from a reference root to the nearest computed root).
//! `benches/peers/roots_compare.sh` runs both sides and prints the ratios.
//!
//! `parse` reads exact polynomials of about 2, 4, 8 and 16 KB: terms
//! `a/b z^k`, `k` falling from the degree to 0, `a` and `b` uniform in
//! `1..=999` (splitmix64 seeded with `3000 + size`), so the time can be seen to
//! grow linearly in the input. The 8 KB text is written to `parse_8kb.txt` in
//! the same directory, and `benches/peers/parse_sympy.py` times SymPy's parse
//! of exactly that text.

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use std::fmt::Write as _;
use std::time::Instant;

use criterion::{BenchmarkId, Criterion};
use num_complex::Complex64;
use zplane::poly::roots::backward_error;
use zplane::poly::{Poly, RootMethod, RootOptions, Tol};

struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal (Box–Muller, the cosine branch).
    fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

struct Case {
    family: &'static str,
    p: Poly<f64>,
    /// The roots the polynomial was built from, where known.
    nominal: Option<Vec<Complex64>>,
}

fn families() -> Vec<Case> {
    let mut out = Vec::new();
    for n in [10usize, 50, 200, 1000] {
        let mut rng = Rng(1000 + n as u64);
        let mut c: Vec<f64> = (0..=n).map(|_| rng.normal()).collect();
        if c[n] == 0.0 {
            c[n] = 1.0;
        }
        out.push(Case { family: "normal", p: Poly::from_ascending(c), nominal: None });

        let mut rng = Rng(2000 + n as u64);
        let mut p = Poly::<f64>::one();
        let mut nominal = Vec::new();
        for _ in 0..n / 2 {
            let r = 0.5 + 0.49 * rng.uniform();
            let th = 0.05 + (std::f64::consts::PI - 0.1) * rng.uniform();
            let z = Complex64::from_polar(r, th);
            p *= Poly::from_ascending(vec![z.norm_sqr(), -2.0 * z.re, 1.0]);
            nominal.extend([z, z.conj()]);
        }
        out.push(Case { family: "circles", p, nominal: Some(nominal) });
    }
    for n in [10usize, 20] {
        let roots: Vec<f64> = (1..=n).map(|k| k as f64 / n as f64).collect();
        let nominal = Some(roots.iter().map(|&x| Complex64::new(x, 0.0)).collect());
        out.push(Case { family: "wilkinson", p: Poly::from_roots(&roots), nominal });
    }
    out
}

fn coeffs_c(p: &Poly<f64>) -> Vec<Complex64> {
    p.coeffs().iter().map(|&x| Complex64::new(x, 0.0)).collect()
}

fn solve(p: &Poly<f64>, method: RootMethod) -> Vec<Complex64> {
    let opts = RootOptions { method, cluster: Tol::exact(), ..Default::default() };
    p.roots_with(&opts).map(|r| r.into_iter().map(|x| x.value).collect()).unwrap_or_default()
}

/// Companion roots, then three Newton steps each with compensated evaluation.
fn reference(p: &Poly<f64>) -> Vec<Complex64> {
    let a = coeffs_c(p);
    let d = p.derivative();
    let mut z = solve(p, RootMethod::Companion);
    for zi in &mut z {
        for _ in 0..3 {
            let num = zplane::poly::roots::eval_compensated(&a, *zi);
            let den = d.eval_complex(*zi);
            if den.norm() > 0.0 {
                let next = *zi - num / den;
                if zplane::poly::roots::eval_compensated(&a, next).norm() < num.norm() {
                    *zi = next;
                }
            }
        }
    }
    z
}

fn forward_error(got: &[Complex64], want: &[Complex64]) -> f64 {
    want.iter()
        .map(|w| got.iter().map(|g| (g - w).norm()).fold(f64::INFINITY, f64::min) / w.norm())
        .fold(0.0, f64::max)
}

fn best_time(f: &mut dyn FnMut()) -> f64 {
    let mut best = f64::INFINITY;
    let start = Instant::now();
    let mut runs = 0;
    while runs < 3 || (start.elapsed().as_secs_f64() < 0.3 && runs < 100_000) {
        let t = Instant::now();
        f();
        best = best.min(t.elapsed().as_secs_f64());
        runs += 1;
    }
    best
}

fn c_json(z: &[Complex64]) -> String {
    let parts: Vec<String> = z.iter().map(|c| format!("[{:e},{:e}]", c.re, c.im)).collect();
    format!("[{}]", parts.join(","))
}

/// Writes the families and the Rust figures, and prints the figures.
fn report(cases: &[Case]) {
    let dir = std::env::var("ROOTS_BENCH_DIR")
        .unwrap_or_else(|_| format!("{}/roots-bench", env!("CARGO_TARGET_TMPDIR")));
    if std::fs::create_dir_all(&dir).is_err() {
        return;
    }
    let mut fam = String::from("[");
    let mut res = String::from("[");
    println!(
        "{:<10} {:>5} {:>12} {:>10} {:>10} {:>12}",
        "family", "n", "rust time", "backward", "forward", "companion"
    );
    for (i, c) in cases.iter().enumerate() {
        let n = c.p.degree().unwrap_or(0);
        let refr = c.nominal.clone().unwrap_or_else(|| reference(&c.p));
        let a = coeffs_c(&c.p);
        let z = solve(&c.p, RootMethod::Auto);
        let t = best_time(&mut || {
            std::hint::black_box(solve(std::hint::black_box(&c.p), RootMethod::Auto));
        });
        let tc = if n <= 200 {
            best_time(&mut || {
                std::hint::black_box(solve(std::hint::black_box(&c.p), RootMethod::Companion));
            })
        } else {
            f64::NAN
        };
        let be = z.iter().map(|&r| backward_error(&a, r)).fold(0.0, f64::max);
        let fe = forward_error(&z, &refr);
        println!(
            "{:<10} {:>5} {:>12.3e} {:>10.2e} {:>10.2e} {:>12.3e}",
            c.family, n, t, be, fe, tc
        );
        let sep = if i > 0 { "," } else { "" };
        let desc: Vec<String> = c.p.to_descending().iter().map(|x| format!("{x:e}")).collect();
        let _ = write!(
            fam,
            "{sep}{{\"family\":\"{}\",\"degree\":{n},\"coeffs\":[{}],\"reference\":{}}}",
            c.family,
            desc.join(","),
            c_json(&refr)
        );
        let _ = write!(
            res,
            "{sep}{{\"family\":\"{}\",\"degree\":{n},\"time\":{t:e},\"backward\":{be:e},\"forward\":{fe:e},\"companion_time\":{}}}",
            c.family,
            if tc.is_nan() { "null".to_string() } else { format!("{tc:e}") }
        );
    }
    fam.push(']');
    res.push(']');
    let ok = std::fs::write(format!("{dir}/families.json"), fam).is_ok()
        && std::fs::write(format!("{dir}/rust.json"), res).is_ok();
    if ok {
        println!("wrote {dir}/families.json and {dir}/rust.json");
    }
}

fn bench_roots(c: &mut Criterion) {
    let cases = families();
    report(&cases);
    let mut g = c.benchmark_group("roots");
    for case in &cases {
        let n = case.p.degree().unwrap_or(0);
        if n >= 1000 {
            g.sample_size(10);
        }
        g.bench_with_input(BenchmarkId::new(case.family, n), &case.p, |b, p| {
            b.iter(|| solve(p, RootMethod::Auto));
        });
    }
    g.finish();
}

/// An exact polynomial of about `bytes` bytes of text: `a/b z^k + …`.
fn parse_text(bytes: usize) -> String {
    let mut rng = Rng(3000 + bytes as u64);
    let mut terms = Vec::new();
    let mut len = 0;
    while len < bytes {
        let a = 1 + rng.next_u64() % 999;
        let b = 1 + rng.next_u64() % 999;
        let t = format!("{a}/{b}");
        // " + " and "z^k" with k of three or four digits.
        len += t.len() + 8;
        terms.push(t);
    }
    let n = terms.len();
    let mut s = String::new();
    for (i, t) in terms.iter().enumerate() {
        if i > 0 {
            s.push_str(" + ");
        }
        let _ = write!(s, "{t}z^{}", n - 1 - i);
    }
    s
}

fn bench_parse(c: &mut Criterion) {
    let dir = std::env::var("ROOTS_BENCH_DIR")
        .unwrap_or_else(|_| env!("CARGO_TARGET_TMPDIR").to_string());
    let mut g = c.benchmark_group("parse");
    for kb in [2, 4, 8, 16] {
        let text = parse_text(kb * 1024);
        if kb == 8 && std::fs::write(format!("{dir}/parse_8kb.txt"), &text).is_ok() {
            println!("wrote {dir}/parse_8kb.txt ({} bytes)", text.len());
        }
        g.bench_with_input(BenchmarkId::new("exact_poly_kb", kb), &text, |b, t| {
            b.iter(|| t.parse::<Poly<num_rational::BigRational>>().expect("the text parses"));
        });
    }
    g.finish();
}

/// Runs the criterion benches after the report (a hand-written `main`, so that
/// the report is printed first).
fn main() {
    let mut c = Criterion::default().configure_from_args();
    if std::env::args().any(|a| a == "parse") {
        // `cargo bench --bench poly -- parse`: the parse benches alone.
        bench_parse(&mut c);
    } else {
        bench_roots(&mut c);
        bench_parse(&mut c);
    }
    c.final_summary();
}
