//! Unit tests of the simulation kernel: closed forms of the textbook's
//! examples (golden values), exact continuous traces, and every error path.

use zplane_tf::analysis::response::lsim;
use zplane_tf::c2d::StateSpace;
use zplane_tf::{C2dOptions, S, Sign, Tf, Z, c2d, feedback};

use super::hybrid::Plan;
use super::net::{Net, NodeKind as N};
use super::*;
use crate::model::{Diagram, SumSign::Minus, SumSign::Plus};

fn tf_s(s: &str) -> Tf<S, f64> {
    s.parse().unwrap()
}

fn opts(steps: usize) -> SimOptions {
    SimOptions { steps, ..SimOptions::default() }
}

fn close(a: &[f64], b: &[f64], rel: f64) {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= rel * scale, "k = {k}: {x} vs {y}");
    }
}

/// The step response of a pulse transfer function, through `lsim`.
fn step_of(g: &Tf<Z, f64>, n: usize) -> Vec<f64> {
    lsim(g, &vec![1.0; n + 1]).unwrap()
}

#[test]
fn example_4_3_5_matches_the_golden_samples() {
    // Golden 002.4.3.5: y(k) = 1 - 0.9^k for K = 1, T = 0.1.
    let mut b = Diagram::builder().period(0.1);
    let r = b.input("R");
    let e = b.sum("E", [(r, Plus)]);
    let es = b.sampler("E*", e);
    let h = b.hold("ZOH", es);
    let y = b.block_tf("G", tf_s("1/s"), h);
    b.add_to_sum(e, y, Minus);
    b.output("Y", y);
    let run = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(5)).unwrap();
    close(run.samples(), &[0.0, 0.1, 0.19, 0.271, 0.3439, 0.40951], 1e-13);
}

#[test]
fn example_4_3_4_matches_the_golden_closed_form() {
    // Golden 002.4.3.4: Y/U = z(z-1)/(2z^2 - (1 + e^{-T})z + e^{-T}), T = 0.1,
    // with G = 1/(s+1) fed by E* = U* - B, B = [H Y*]*, H = 1/s.
    let t: f64 = 0.1;
    let mut b = Diagram::builder().period(t);
    let u = b.input("U");
    let us = b.sampler("U*", u);
    let e = b.sum("E", [(us, Plus)]);
    let y = b.block_tf("G", tf_s("1/(s + 1)"), e);
    let ys = b.sampler("Y*", y);
    let hy = b.block_tf("H", tf_s("1/s"), ys);
    let bs = b.sampler("B", hy);
    b.add_to_sum(e, bs, Minus);
    b.output("Yout", ys);
    let run = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(30)).unwrap();
    let et = (-t).exp();
    let g = Tf::new(
        zplane_poly::Poly::from_descending([1.0, -1.0, 0.0]),
        zplane_poly::Poly::from_descending([2.0, -(1.0 + et), et]),
        Z::new(t),
    );
    close(run.samples(), &step_of(&g, 30), 1e-12);
}

#[test]
fn sampler_between_blocks_gives_g1z_g2z_and_none_gives_g1g2z() {
    // Golden 002.4.3.1 and 002.4.3.2 closed forms, a = 2, T = 0.1.
    let (a, t): (f64, f64) = (2.0, 0.1);
    let ea = (-a * t).exp();
    let den = zplane_poly::Poly::from_descending([1.0, -1.0])
        * zplane_poly::Poly::from_descending([1.0, -2.0 * ea, ea * ea]);
    let with =
        Tf::new(zplane_poly::Poly::from_descending([1.0 - ea, 0.0, 0.0]), den.clone(), Z::new(t));
    let without = Tf::new(
        zplane_poly::Poly::from_descending([1.0 - ea - a * t * ea, ea * ea - ea + a * t * ea, 0.0]),
        den,
        Z::new(t),
    );
    for (between, g1, want) in [(true, "1/(s + 2)", with), (false, "2/(s + 2)", without)] {
        let mut b = Diagram::builder().period(t);
        let u = b.input("U");
        let us = b.sampler("U*", u);
        let x = b.block_tf("G1", tf_s(g1), us);
        let x2 = if between { b.sampler("X*", x) } else { x };
        let y = b.block_tf("G2", tf_s("2/(s(s + 2))"), x2);
        b.output_continuous("Y", y);
        let run = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(25)).unwrap();
        close(run.samples(), &step_of(&want, 25), 1e-12);
    }
}

#[test]
fn digital_controller_with_hold_matches_zoh_equivalent_in_a_loop() {
    // D(z) = (z - 0.5)/(z - 1) before a ZOH and G = 1/(s(s + 1)), unity
    // feedback of the sampled error; reference: c2d (exact poles, residues)
    // and feedback over Tf<Z>.
    let t = 0.2;
    let dz = Tf::<Z, f64>::parse("(z - 0.5)/(z - 1)", Z::new(t)).unwrap();
    let mut b = Diagram::builder().period(t);
    let r = b.input("R");
    let e = b.sum("E", [(r, Plus)]);
    let es = b.sampler("E*", e);
    let m = b.digital_tf("D", dz.clone(), es);
    let h = b.hold("ZOH", m);
    let y = b.block_tf("G", tf_s("1/(s(s + 1))"), h);
    b.add_to_sum(e, y, Minus);
    b.output("Y", y);
    let run = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(40)).unwrap();
    let gz = c2d(&tf_s("1/(s(s + 1))"), t, &C2dOptions::default()).unwrap();
    let open = &dz * &gz;
    let closed = feedback(&open, &Tf::one(Z::new(t)), Sign::Negative).unwrap();
    close(run.samples(), &step_of(&closed, 40), 1e-10);
}

#[test]
fn continuous_input_is_exact_for_steps_and_ramps() {
    // y = G r with G = 1/(s + 1): step 1 - e^{-t}, ramp t - 1 + e^{-t}.
    let mut b = Diagram::builder().period(0.25);
    let r = b.input("R");
    let y = b.block_tf("G", tf_s("1/(s + 1)"), r);
    b.output_continuous("Y", y);
    let d = b.build().unwrap();
    let sim = Simulator::new(&d, 3).unwrap();
    assert!(sim.input_drives_states());
    let step = sim.run_traced(&[InputSignal::step()], 12).unwrap();
    let ramp = sim.run_traced(&[InputSignal::ramp(1.0)], 12).unwrap();
    for (t, v) in step.trace_times().iter().zip(step.output("Y").unwrap().trace().unwrap()) {
        assert!((v - (1.0 - (-t).exp())).abs() < 1e-14, "step at {t}");
    }
    for (t, v) in ramp.trace_times().iter().zip(ramp.output("Y").unwrap().trace().unwrap()) {
        assert!((v - (t - 1.0 + (-t).exp())).abs() < 1e-14, "ramp at {t}");
    }
    assert_eq!(step.trace_times().len(), 12 * 3 + 1);
}

#[test]
fn sampled_cosine_is_read_exactly_at_the_instants() {
    // U* -> hold -> Y: the output is the held sample u(kT) = cos(kT).
    let mut b = Diagram::builder().period(0.3);
    let u = b.input("U");
    let us = b.sampler("U*", u);
    let h = b.hold("ZOH", us);
    b.output_continuous("Y", h);
    let run = simulate(
        &b.build().unwrap(),
        &[InputSignal::function(f64::cos)],
        &SimOptions { steps: 10, substeps: 4, trace: true },
    )
    .unwrap();
    for (k, v) in run.samples().iter().enumerate() {
        assert!((v - (0.3 * k as f64).cos()).abs() < 1e-15);
    }
    let y = run.output("Y").unwrap().trace().unwrap();
    // Between instants the hold keeps the last sample.
    assert!((y[3] - 1.0).abs() < 1e-15 && (y[5] - 0.3f64.cos()).abs() < 1e-15);
}

#[test]
fn impulse_through_a_biproper_block_cannot_be_sampled() {
    let mut b = Diagram::builder().period(0.1);
    let u = b.input("U");
    let us = b.sampler("U*", u);
    let y = b.block_tf("G", tf_s("(s + 1)/(s + 2)"), us);
    b.output("Y", y);
    let err = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(3)).unwrap_err();
    assert_eq!(err, SimError::ImpulseSampled { signal: "G".into() });
    assert!(err.to_string().contains("signal G carries an impulse"));
}

#[test]
fn an_impulse_through_a_biproper_then_strictly_proper_block_is_fine() {
    // (s + 1)/(s + 2) · 1/(s + 1) = 1/(s + 2): the samples are e^{-2kT} summed.
    let t = 0.1;
    let mut b = Diagram::builder().period(t);
    let u = b.input("U");
    let us = b.sampler("U*", u);
    let x = b.block_tf("G1", tf_s("(s + 1)/(s + 2)"), us);
    let y = b.block_tf("G2", tf_s("1/(s + 1)"), x);
    b.output("Y", y);
    let run = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(10)).unwrap();
    let q: f64 = (-2.0 * t).exp();
    let want: Vec<f64> = (0..=10).map(|k| (1.0 - q.powi(k + 1)) / (1.0 - q)).collect();
    close(run.samples(), &want, 1e-13);
}

#[test]
fn symbolic_and_improper_blocks_are_errors() {
    let mut b = Diagram::builder().period(0.1);
    let u = b.input("U");
    let y = b.block("G", u);
    b.output("Y", y);
    let err = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(3)).unwrap_err();
    assert_eq!(err, SimError::NotConcrete { block: "G".into() });

    let mut b = Diagram::builder().period(0.1);
    let u = b.input("U");
    let y = b.block_tf("G", tf_s("s + 1"), u);
    b.output("Y", y);
    let err = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(3)).unwrap_err();
    assert_eq!(err, SimError::Improper { block: "G".into(), num_degree: 1, den_degree: 0 });

    let mut b = Diagram::builder();
    let u = b.input("U");
    b.output("Y", u);
    let err = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(3)).unwrap_err();
    assert_eq!(err, SimError::NoPeriod);
}

#[test]
fn missing_and_non_finite_inputs_are_errors() {
    let mut b = Diagram::builder().period(0.1);
    let u = b.input("U");
    let us = b.sampler("U*", u);
    b.output("Y", us);
    let d = b.build().unwrap();
    assert_eq!(
        simulate(&d, &[], &opts(3)).unwrap_err(),
        SimError::MissingInput { input: "U".into() }
    );
    let err = simulate(&d, &[InputSignal::function(|t| 1.0 / (t - 0.2))], &opts(3)).unwrap_err();
    assert!(matches!(err, SimError::NotFinite { ref input, .. } if input == "U"), "{err:?}");
    let bad = SimOptions { substeps: 0, ..SimOptions::default() };
    assert!(matches!(simulate(&d, &[InputSignal::step()], &bad), Err(SimError::BadOption { .. })));
}

/// A first-order state-space model `k/(s + a)` (or the gain `k` when `a` is None).
fn ss(num: &[f64], den: &[f64]) -> StateSpace {
    StateSpace::from_tf(
        &zplane_poly::Poly::from_descending(num.to_vec()),
        &zplane_poly::Poly::from_descending(den.to_vec()),
    )
    .unwrap()
}

#[test]
fn loops_without_dynamics_are_reported_by_the_kernel() {
    // Continuous: y = G e, e = r + y with G = 1 (biproper): 1 - 1 = 0.
    let mut net = Net::new(0.1);
    let r = net.add("R", N::Input { index: 0 });
    let e = net.add("E", N::Sum { terms: vec![(r, 1.0)] });
    let y = net.add("G", N::Continuous { ss: ss(&[1.0], &[1.0]), input: e });
    if let N::Sum { terms } = &mut net.nodes[e].kind {
        terms.push((y, 1.0));
    }
    net.output(y);
    let err = Plan::new(&net, 4).unwrap_err();
    assert_eq!(err, SimError::AlgebraicLoop { signal: "G".into(), part: "continuous" });

    // Sampled: w = r* + D w with D(z) = 1.
    let mut net = Net::new(0.1);
    let r = net.add("R", N::Input { index: 0 });
    let rs = net.add("R*", N::Sampler { input: r });
    let e = net.add("E", N::Sum { terms: vec![(rs, 1.0)] });
    let d = net.add("D", N::Digital { b: vec![1.0], a: vec![1.0], input: e });
    if let N::Sum { terms } = &mut net.nodes[e].kind {
        terms.push((d, 1.0));
    }
    net.output(d);
    let err = Plan::new(&net, 4).unwrap_err();
    assert!(matches!(err, SimError::AlgebraicLoop { part: "sampled", .. }), "{err:?}");

    // Junctions only.
    let mut net = Net::new(0.1);
    let a = net.add("A", N::Sum { terms: vec![] });
    let b = net.add("B", N::Sum { terms: vec![(a, 1.0)] });
    if let N::Sum { terms } = &mut net.nodes[a].kind {
        terms.push((b, 1.0));
    }
    net.output(b);
    assert!(matches!(Plan::new(&net, 1), Err(SimError::SumLoop { .. })));
}

#[test]
fn a_biproper_continuous_loop_with_a_nonsingular_gain_is_solved() {
    // y = G e, e = r - y with G = 3 (a static gain) and an integrator after
    // it: x' = y = 3 (r - y) ... here y = 3/4 r, so x(t) = 3/4 t for a step.
    let mut net = Net::new(0.5);
    let r = net.add("R", N::Input { index: 0 });
    let e = net.add("E", N::Sum { terms: vec![(r, 1.0)] });
    let y = net.add("G", N::Continuous { ss: ss(&[3.0], &[1.0]), input: e });
    if let N::Sum { terms } = &mut net.nodes[e].kind {
        terms.push((y, -1.0));
    }
    let x = net.add("I", N::Continuous { ss: ss(&[1.0], &[1.0, 0.0]), input: y });
    net.output(x);
    let plan = Plan::new(&net, 2).unwrap();
    let out = plan.run(&[InputSignal::step()], 4, false).unwrap();
    let want: Vec<f64> = (0..=4).map(|k| 0.75 * 0.5 * k as f64).collect();
    close(&out.samples[0], &want, 1e-14);
}

#[test]
fn delays_shift_the_sequence() {
    // Y = z^-2 U*: the step appears at k = 2.
    let mut b = Diagram::builder().period(0.1);
    let u = b.input("U");
    let us = b.sampler("U*", u);
    let d = b.delay("D2", 2, us);
    b.output("Y", d);
    let run = simulate(&b.build().unwrap(), &[InputSignal::step()], &opts(4)).unwrap();
    close(run.samples(), &[0.0, 0.0, 1.0, 1.0, 1.0], 0.0);
}
