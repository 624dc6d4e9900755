//! Benches of the diagram area: reduction of n nested sampled loops, n = 2,
//! 5, 10 and 20, symbolic (in starred atoms) and numeric (to `Tf<Z>`), and
//! the hybrid simulation of the same diagrams.
//!
//! The diagram, from the inside out: loop 1 is `E1 = V1 - Y`, `E1* -> ZOH ->
//! G1 -> Y`; loop i > 1 is `Ei = Vi - Y`, `Ei* -> ZOH -> Gi -> V(i-1)`; the
//! outermost input is `R = Vn`, with `Gi(s) = i/(s + i)` and `T = 0.1`. The
//! pulse transfer function obeys `T1 = G1/(1 + G1)`,
//! `Ti = Gi T(i-1)/(1 + Gi T(i-1))`, which `benches/peers/diagram_sympy.py`
//! builds with `sympy.physics.control` (`Feedback`/`Series`, `doit`, then
//! `cancel`) and `benches/peers/diagram_control.py` with python-control's
//! `feedback`. Before timing, the bench prints the degrees of each result
//! (total degree in the atoms for the symbolic one, degree in z for the
//! numeric one) to compare with the peers' cancelled results, and the first
//! step-response samples for n = 2 (python-control prints the same line).

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use zplane::diagram::{Diagram, InputSignal, SimOptions, simulate};

/// The nested loops in the text format; symbolic blocks when `concrete` is false.
fn nested(n: usize, concrete: bool) -> String {
    let mut s = String::from("period 0.1\ninput R\n");
    for i in (1..=n).rev() {
        let v = if i == n { "R".to_string() } else { format!("G{}", i + 1) };
        s.push_str(&format!("sum E{i} +{v} -G1\nsampler E{i}* E{i}\nhold H{i} E{i}*\n"));
        if concrete {
            s.push_str(&format!("block G{i} H{i} = {i}/(s + {i})\n"));
        } else {
            s.push_str(&format!("block G{i} H{i}\n"));
        }
    }
    s.push_str("output Y G1\n");
    s
}

fn bench_reduce(c: &mut Criterion) {
    let mut group = c.benchmark_group("diagram_nested_loops");
    group.sample_size(20);
    for n in [2usize, 5, 10, 20] {
        let sym = Diagram::parse(&nested(n, false)).expect("symbolic diagram");
        let num = Diagram::parse(&nested(n, true)).expect("concrete diagram");
        let f = sym.reduce().expect("reduce").pulse_tf().expect("pulse tf");
        let v = f.value();
        let tf = num.reduce().expect("reduce").to_tf().expect("numeric");
        eprintln!(
            "n = {n}: symbolic num/den total degree {}/{} in {} atoms; numeric num/den degree {}/{} in z",
            v.num().total_degree().unwrap_or(0),
            v.den().total_degree().unwrap_or(0),
            f.atoms().len(),
            tf.num().degree().unwrap_or(0),
            tf.den().degree().unwrap_or(0),
        );
        if n == 2 {
            // To compare with the check line of benches/peers/diagram_control.py.
            let opts = SimOptions { steps: 4, substeps: 1, trace: false };
            let run = simulate(&num, &[InputSignal::step()], &opts).expect("simulation");
            let y: Vec<String> = run.samples().iter().map(|v| format!("{v:.12}")).collect();
            eprintln!("n = 2 step y(0..4): {}", y.join(" "));
        }
        group.bench_with_input(BenchmarkId::new("symbolic", n), &sym, |b, d| {
            b.iter(|| d.reduce().and_then(|r| r.pulse_tf()))
        });
        group.bench_with_input(BenchmarkId::new("numeric", n), &num, |b, d| {
            b.iter(|| d.reduce().and_then(|r| r.to_tf()))
        });
        let opts = SimOptions { steps: 100, substeps: 1, trace: false };
        group.bench_with_input(BenchmarkId::new("simulate_100_samples", n), &num, |b, d| {
            b.iter(|| simulate(d, &[InputSignal::step()], &opts))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_reduce);
criterion_main!(benches);
