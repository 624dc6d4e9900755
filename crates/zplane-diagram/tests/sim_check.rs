//! The reduction checked by simulation: for each diagram, the step response
//! computed from the reduced `Y(z)` (the numeric evaluation of the starred
//! atoms for `R(s) = 1/s`, expanded by power-series division) equals the
//! hybrid simulation at the sampling instants, to 1e-9 relative to the
//! largest sample. The two share no code: the reduction works on symbolic
//! rational functions and Z-transforms by residues, the simulation on one
//! state-space system stepped by the matrix exponential.
//!
//! The textbook's Examples 4.3.1, 4.3.3, 4.3.4 and 4.3.5 are also checked
//! against their golden instances (`a = 2`, `T = 0.1`; `K = 1`, `T = 0.1`).

use zplane_diagram::{Diagram, InputSignal, SimOptions, simulate};
use zplane_poly::Poly;
use zplane_tf::analysis::invz::power_series;
use zplane_tf::analysis::response::lsim;
use zplane_tf::{S, Tf, Z};

/// Samples `y(0..=steps)`: reduction (power series of `Y(z)`) and simulation.
fn both(text: &str, steps: usize) -> (Vec<f64>, Vec<f64>) {
    let d = Diagram::parse(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let input = d.node(d.inputs()[0]).name().to_string();
    let step: Tf<S, f64> = "1/s".parse().unwrap();
    let red = d.reduce().unwrap();
    let y = red.output_z(&[(input.as_str(), step)]).unwrap();
    let reduced = power_series(&y, steps + 1).unwrap();
    let sim = simulate(&d, &[InputSignal::step()], &SimOptions { steps, ..SimOptions::default() })
        .unwrap();
    (reduced, sim.samples().to_vec())
}

/// `|a_k - b_k| <= rel · max(1, max |b|)` for every k.
fn assert_close(a: &[f64], b: &[f64], rel: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= rel * scale, "{what}: k = {k}: reduction {x}, simulation {y}");
    }
}

fn check(text: &str, steps: usize, what: &str) -> Vec<f64> {
    let (reduced, simulated) = both(text, steps);
    assert_close(&reduced, &simulated, 1e-9, what);
    // Not a trivial agreement: the response moves.
    assert!(simulated.iter().any(|v| v.abs() > 1e-3), "{what}: the response is flat");
    simulated
}

/// The unit-step response of a pulse transfer function given by its
/// descending coefficients.
fn step_of(num: &[f64], den: &[f64], t: f64, n: usize) -> Vec<f64> {
    let g = Tf::new(
        Poly::from_descending(num.to_vec()),
        Poly::from_descending(den.to_vec()),
        Z::new(t),
    );
    lsim(&g, &vec![1.0; n + 1]).unwrap()
}

#[test]
fn example_4_3_1_sampler_between_the_blocks() {
    let y = check(
        "period 0.1\ninput U\nsampler U* U\nblock G1 U* = 1/(s + 2)\nsampler X* G1\n\
         block G2 X* = 2/(s(s + 2))\noutput Y G2",
        40,
        "4.3.1",
    );
    // Golden 002.4.3.1 (a = 2, T = 0.1), coefficients to 10 digits.
    let golden = step_of(
        &[0.1812692469, 0.0, 0.0],
        &[1.0, -2.637461506, 2.307781552, -0.670320046],
        0.1,
        40,
    );
    assert_close(&y, &golden, 1e-6, "4.3.1 golden");
}

#[test]
fn example_4_3_2_no_sampler_between_the_blocks() {
    let y = check(
        "period 0.1\ninput U\nsampler U* U\nblock G1 U* = 2/(s + 2)\n\
         block G2 G1 = 2/(s(s + 2))\noutput Y G2",
        40,
        "4.3.2",
    );
    // Golden 002.4.3.2 (a = 2, T = 0.1).
    let golden = step_of(
        &[0.01752309631, 0.01533544357, 0.0],
        &[1.0, -2.637461506, 2.307781552, -0.670320046],
        0.1,
        40,
    );
    assert_close(&y, &golden, 1e-6, "4.3.2 golden");
}

#[test]
fn example_4_3_3_samplers_in_forward_and_feedback_paths() {
    let y = check(
        "period 0.1\ninput U\nsampler U* U\nsum E +U* -B\nblock G E = 2/(s(s + 2))\n\
         sampler Y* G\nblock H Y* = 1/s\nsampler B H\noutput Y Y*",
        40,
        "4.3.3",
    );
    // Golden 002.4.3.3 (a = 2, T = 0.1); the seed's numerator has a spurious factor.
    let golden = step_of(
        &[0.1812692469, -0.1812692469, 0.0],
        &[1.0, -2.637461506, 2.637461506, -0.8187307531],
        0.1,
        40,
    );
    assert_close(&y, &golden, 1e-6, "4.3.3 golden");
}

#[test]
fn example_4_3_4_feedback_through_an_integrator() {
    let y = check(
        "period 0.1\ninput U\nsampler U* U\nsum E +U* -B\nblock G E = 1/(s + 1)\n\
         sampler Y* G\nblock H Y* = 1/s\nsampler B H\noutput Y Y*",
        40,
        "4.3.4",
    );
    // Golden 002.4.3.4 (T = 0.1).
    let golden = step_of(&[0.5, -0.5, 0.0], &[1.0, -0.952418709, 0.452418709], 0.1, 40);
    assert_close(&y, &golden, 1e-6, "4.3.4 golden");
}

#[test]
fn example_4_3_5_hold_and_integrator_in_unity_feedback() {
    let y = check(
        "period 0.1\ninput U\nsum E +U -G\nsampler E* E\nhold Gh E*\nblock G Gh = 1/s\noutput Y G",
        40,
        "4.3.5",
    );
    // Golden 002.4.3.5 (K = 1, T = 0.1): y(0..5).
    assert_close(&y[..6], &[0.0, 0.1, 0.19, 0.271, 0.3439, 0.40951], 1e-12, "4.3.5 golden");
}

#[test]
fn example_4_3_6_non_unity_continuous_feedback() {
    check(
        "period 0.1\ninput R\nsum E +R -H\nsampler E* E\nblock G E* = 1/(s + 1)\n\
         block H G = 2/(s + 3)\noutput Y G",
        40,
        "4.3.6",
    );
}

#[test]
fn example_4_3_7_sampled_output_in_the_feedback_path() {
    check(
        "period 0.2\ninput R\nsum E +R -H\nsampler E* E\nblock G E* = 1/(s(s + 1))\n\
         sampler Y* G\nblock H Y* = 1/(s + 2)\noutput Y Y*",
        40,
        "4.3.7",
    );
}

#[test]
fn example_4_3_8_unsampled_input_has_no_pulse_transfer_function() {
    let text = "period 0.1\ninput R\nsum E +R -H\nblock G E = 1/(s + 1)\nsampler Y* G\n\
                block H Y* = 0.5\noutput Y Y*";
    check(text, 40, "4.3.8");
    assert!(Diagram::parse(text).unwrap().reduce().unwrap().to_tf().is_err());
}

#[test]
fn example_4_3_9_sampler_between_g1_and_g2_continuous_feedback() {
    check(
        "period 0.1\ninput R\nsum E +R -H\nblock G1 E = 1/(s + 1)\nsampler X* G1\n\
         block G2 X* = 1/(s + 2)\nblock H G2 = 1/(s + 0.5)\noutput Y G2",
        40,
        "4.3.9",
    );
}

#[test]
fn example_4_3_10_samplers_everywhere() {
    check(
        "period 0.1\ninput R\nsum E +R -H\nsampler E* E\nblock G1 E* = 1/(s + 1)\n\
         sampler X* G1\nblock G2 X* = 1/s\nsampler Y* G2\nblock H Y* = 1/(s + 2)\noutput Y Y*",
        40,
        "4.3.10",
    );
}

#[test]
fn digital_pi_controller_with_hold() {
    check(
        "period 0.2\ninput R\nsum E +R -G\nsampler E* E\ndigital D E* = (z - 0.5)/(z - 1)\n\
         hold Gh D\nblock G Gh = 1/(s(s + 1))\noutput Y G continuous",
        50,
        "digital PI",
    );
}

#[test]
fn continuous_inner_loop_inside_a_sampled_loop() {
    check(
        "period 0.1\ninput R\nsum E +R -Y\nsampler E* E\ndigital D E* = 2\nhold Zh D\n\
         sum V +Zh -W2\nblock W V = 1/(s + 1)\nblock W2 W = 2\nblock Y W = 1/s\noutput Yo Y",
        50,
        "inner loop",
    );
}

#[test]
fn hold_in_the_feedback_path_unsampled_input() {
    check(
        "period 0.1\ninput R\nsum E +R -Zh\nblock G E = 1/(s + 1)\nsampler Y* G\nhold Zh Y*\n\
         output Y Y*",
        40,
        "hold in feedback",
    );
}

#[test]
fn unstable_plant_stabilised_by_sampled_feedback() {
    check(
        "period 0.1\ninput R\nsum E +R -G\nsampler E* E\ndigital D E* = 3\nhold Zh D\n\
         block G Zh = 1/(s - 1)\noutput Y G",
        40,
        "unstable plant",
    );
}

#[test]
fn delay_in_the_sampled_feedback_path() {
    check(
        "period 0.1\ninput R\nsampler R* R\nsum E +R* -Yd\ndigital D E = 0.5z/(z - 1)\nhold Zh D\n\
         block G Zh = 1/(s + 1)\nsampler Y* G\ndelay Yd Y*\noutput Y Y*",
        40,
        "delay",
    );
}

#[test]
fn lightly_damped_plant_with_hold() {
    check(
        "period 0.25\ninput R\nsum E +R -G\nsampler E* E\nhold Zh E*\n\
         block G Zh = 1/(s^2 + 0.4s + 1)\noutput Y G",
        60,
        "complex poles",
    );
}

#[test]
fn held_feedback_against_40_digit_reference() {
    // An unsampled input, a continuous forward path with an unstable pole
    // and a sampler and hold in the feedback path. Reference: 40-digit
    // mpmath, tests/data/held_feedback_mpmath.py (its output pasted below).
    let text = "period 0.1\ninput R\nsum E +R -F\nblock G1 E = 1/(s + 0.6)\n\
                block G2 G1 = 0.5/((s - 0.3)(s + 0.25))\nsampler Fs G2\nhold Fh Fs\nsum F +Fh\n\
                output Y G2";
    let reference = [
        0.0,
        8.220431613070186e-5,
        0.0006488595669206435,
        0.0021610967461331023,
        0.0050560666437057,
        0.009748261738888674,
        0.016630550096201045,
        0.026074947808295647,
        0.03843315437710794,
        0.05403687352848711,
        0.07319794028934751,
        0.09620827369621095,
        0.12333967322805274,
        0.15484347594483935,
        0.19095009034807128,
        0.23186842214465,
    ];
    let (reduced, simulated) = both(text, 15);
    assert_close(&simulated, &reference, 1e-13, "simulation vs reference");
    // The reduction once lost about 7e-8 relative here (0.190950102767 at
    // k = 14) by cancelling a zero and a pole that were merely close; it
    // now cancels only pairs that leave the function unchanged.
    assert_close(&reduced, &reference, 1e-11, "reduction vs reference");
}

#[test]
fn every_numeric_example_file_agrees_with_its_simulation() {
    // The concrete textbook diagrams of examples/diagrams/ (`*-numeric.zpd`).
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/diagrams");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).expect("examples/diagrams") {
        let path = entry.expect("a directory entry").path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or_default().to_string();
        if !name.ends_with("-numeric.zpd") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("a readable example");
        check(&text, 40, &name);
        seen += 1;
    }
    // Examples 4.3.1-4.3.5 have numeric variants.
    assert!(seen >= 5, "found {seen} numeric examples");
}

/// Reduction with the given `R(s)` per input and simulation with the given
/// signals, samples `0..=steps`.
fn both_with(
    text: &str,
    transforms: &[(&str, &str)],
    signals: &[InputSignal],
    opts: &SimOptions,
) -> (Vec<f64>, Vec<f64>) {
    let d = Diagram::parse(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let inputs: Vec<(&str, Tf<S, f64>)> =
        transforms.iter().map(|(n, r)| (*n, r.parse().unwrap())).collect();
    let y = d.reduce().unwrap().output_z(&inputs).unwrap();
    let reduced = power_series(&y, opts.steps + 1).unwrap();
    (reduced, simulate(&d, signals, opts).unwrap().samples().to_vec())
}

#[test]
fn reference_and_disturbance_inputs() {
    // A step reference through a sampled loop and a step load disturbance
    // added at the plant input after the hold (unsampled, so no pulse
    // transfer function from it exists).
    let text = "period 0.1\ninput R\ninput Dist\nsum E +R -G\nsampler E* E\ndigital D E* = 2(z - 0.7)/(z - 1)\n\
                hold Zh D\nsum U +Zh +Dist\nblock G U = 1/(s + 1)\noutput Y G continuous";
    let opts = SimOptions { steps: 40, ..SimOptions::default() };
    let (reduced, simulated) = both_with(
        text,
        &[("R", "1/s"), ("Dist", "-0.5/s")],
        &[InputSignal::step(), InputSignal::Step { amplitude: -0.5 }],
        &opts,
    );
    assert_close(&reduced, &simulated, 1e-9, "two inputs");
}

#[test]
fn sampled_cosine_input_is_exact() {
    // r(t) = cos(2t) through the input sampler, as the motor study's test
    // signals: R(s) = s/(s^2 + 4).
    let text = "period 0.1\ninput R\nsampler R* R\nsum E +R* -Ys\nhold Zh E\n\
                block G Zh = 3/(s + 2)\nsampler Ys G\noutput Y Ys";
    let opts = SimOptions { steps: 60, substeps: 1, trace: false };
    let (reduced, simulated) = both_with(
        text,
        &[("R", "s/(s^2 + 4)")],
        &[InputSignal::function(|t| (2.0 * t).cos())],
        &opts,
    );
    assert_close(&reduced, &simulated, 1e-9, "sampled cosine");
}

#[test]
fn unsampled_cosine_input_converges_with_the_fine_grid() {
    // r(t) = cos(2t) drives G directly (Example 4.3.8's structure): the
    // simulation interpolates it linearly on the fine grid, an O(h^2) error
    // that falls by about 4 each time the grid is halved.
    let text = "period 0.1\ninput R\nsum E +R -H\nblock G E = 1/(s + 1)\nsampler Y* G\n\
                block H Y* = 0.5\noutput Y Y*";
    let err = |substeps: usize| {
        let opts = SimOptions { steps: 40, substeps, trace: false };
        let (reduced, simulated) = both_with(
            text,
            &[("R", "s/(s^2 + 4)")],
            &[InputSignal::function(|t| (2.0 * t).cos())],
            &opts,
        );
        reduced.iter().zip(&simulated).map(|(a, b)| (a - b).abs()).fold(0.0f64, f64::max)
    };
    let (e4, e8, e16) = (err(4), err(8), err(16));
    assert!(e16 < 1e-5, "{e16}");
    assert!(e4 / e8 > 3.5 && e8 / e16 > 3.5, "{e4} {e8} {e16}");
}

#[test]
fn held_feedback_cancels_only_true_common_factors() {
    // The reproducer of the near-miss cancellation: at k = 14 the 40-digit
    // mpmath reference (tests/data/held_feedback_mpmath.py) gives
    // 0.19095009034807128; cancelling a merely close zero-pole pair gave
    // 0.190950102767.
    let text = "period 0.1\ninput R\nsum E +R -F\nblock G1 E = 1/(s + 0.6)\n\
                block G2 G1 = 0.5/((s - 0.3)(s + 0.25))\nsampler Fs G2\nhold Fh Fs\nsum F +Fh\n\
                output Y G2";
    let d: Diagram = text.parse().unwrap();
    let step: Tf<S, f64> = "1/s".parse().unwrap();
    let v = d.reduce().unwrap().evaluate(&[("R", step)]).unwrap();
    let y = power_series(&v.tf, 15).unwrap();
    assert!((y[14] - 0.19095009034807128).abs() <= 1e-11 * 0.2, "k = 14: {}", y[14]);
    // The atoms' shared poles e^{pT} enter the cleared denominator once
    // (clearing by the lcm of the atoms' pole multisets), so no common
    // factor is left over and nothing is cancelled in floating point.
    assert!(v.cancelled.is_empty(), "{:?}", v.cancelled);
}
