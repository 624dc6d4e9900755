//! Property: a randomly generated well-posed diagram reduces, and the step
//! response from its reduced `Y(z)` equals the hybrid simulation at the
//! sampling instants to 1e-9 relative to the largest sample (the standard
//! of `sim_check.rs`).
//!
//! The diagrams are one loop (or an open chain) built from the pieces the
//! textbook combines: an optionally sampled input, a summing junction, an
//! optional error sampler, an optional digital controller and hold, one or
//! two strictly proper continuous blocks (first or second order, real
//! poles, stable or unstable), an optional sampler between them, and a
//! feedback path that is absent, unity, or a block, taken from the
//! continuous or the sampled output and sampled or not. Poles are drawn
//! without repetition from a fixed set (distinct poles keep the numeric
//! Z-transforms well conditioned; repeated poles are the textbook tests'
//! business).
//!
//! Why 1e-9 holds, with margin: the simulation is exact to about 1e-15
//! (where checked against 50-digit references), and the numeric evaluation keeps
//! each atom's poles as the identities `e^{pT}` of the blocks' own poles and
//! clears denominators by their least common multiple, so `Y(z)` has the
//! degree of its true poles and well-conditioned coefficients. Over 20000
//! cases every sample agreed to 1e-10 of the largest; the worst seen is
//! 1.4e-11. Multiplying every atom's denominator in (the earlier method)
//! gave degree-16 polynomials with all roots near `z = 1`, whose rounding
//! alone moved the 15th sample by 2e-8 (`issue_7_...` below).

use proptest::prelude::*;
use zplane_diagram::{Diagram, InputSignal, SimOptions, simulate};
use zplane_tf::analysis::invz::power_series;
use zplane_tf::{S, Tf};

/// Candidate poles: stable and unstable, pairwise at least 0.35 apart, none
/// at 0 (the step input's pole).
const POLES: [f64; 8] = [-3.1, -2.3, -1.7, -1.2, -0.6, -0.25, 0.3, 0.7];

#[derive(Debug, Clone)]
struct Block {
    gain: f64,
    /// Poles (one or two) and an optional zero (second order only).
    poles: Vec<f64>,
    zero: Option<f64>,
}

impl Block {
    fn text(&self) -> String {
        let den: Vec<String> = self.poles.iter().map(|p| factor(*p)).collect();
        let num = match self.zero {
            Some(z) => format!("{}{}", self.gain, factor(z)),
            None => format!("{}", self.gain),
        };
        format!("{num}/({})", den.join(""))
    }
}

/// `(s - p)` with the sign written out.
fn factor(p: f64) -> String {
    if p < 0.0 { format!("(s + {})", -p) } else { format!("(s - {p})") }
}

#[derive(Debug, Clone)]
enum Feedback {
    None,
    /// Unity feedback of the output.
    Unity,
    /// A block `H` in the feedback path.
    Block(Block),
}

#[derive(Debug, Clone)]
struct Spec {
    /// The summing junction adds sampled signals (input R* and a sampled
    /// feedback), else continuous ones.
    sampled_sum: bool,
    /// A sampler on a continuous error.
    error_sampler: bool,
    /// `D(z) = k (z - a)/(z - b)` on the sampled error, as (k, a, b).
    digital: Option<(f64, f64, f64)>,
    /// A hold after the sampled error (or controller).
    hold: bool,
    g1: Block,
    /// A sampler between G1 and G2 (with a hold after it if the flag says so).
    mid_sampler: Option<bool>,
    g2: Option<Block>,
    /// Feed back (and output) the sampled output `Y*` rather than `Y`.
    sampled_output: bool,
    feedback: Feedback,
    /// A sampler at the end of the feedback path.
    feedback_sampler: bool,
}

impl Spec {
    /// The diagram in the text format, repaired to be well posed: kinds at
    /// the sum agree, holds read sampled signals, no sampler reads a sampled
    /// signal.
    fn text(&self) -> String {
        let mut s = String::from("period 0.1\ninput R\n");
        let closed = !matches!(self.feedback, Feedback::None);
        let r_term = if self.sampled_sum && closed {
            s.push_str("sampler R* R\n");
            "R*"
        } else {
            "R"
        };
        let sum_sampled = self.sampled_sum && closed;
        if closed {
            s.push_str(&format!("sum E +{r_term} -F\n"));
        } else {
            s.push_str(&format!("sum E +{r_term}\n"));
        }
        // The forward path.
        let mut cur = "E".to_string();
        let mut cur_sampled = sum_sampled;
        if !cur_sampled && self.error_sampler {
            s.push_str("sampler E* E\n");
            cur = "E*".into();
            cur_sampled = true;
        }
        if cur_sampled {
            if let Some((k, a, b)) = self.digital {
                s.push_str(&format!("digital D {cur} = {k}(z - {a})/(z - {b})\n"));
                cur = "D".into();
            }
            if self.hold {
                s.push_str(&format!("hold Zh {cur}\n"));
                cur = "Zh".into();
            }
        }
        s.push_str(&format!("block G1 {cur} = {}\n", self.g1.text()));
        cur = "G1".into();
        if let Some(g2) = &self.g2 {
            if let Some(hold) = self.mid_sampler {
                s.push_str("sampler X* G1\n");
                cur = "X*".into();
                if hold {
                    s.push_str("hold Xh X*\n");
                    cur = "Xh".into();
                }
            }
            s.push_str(&format!("block G2 {cur} = {}\n", g2.text()));
            cur = "G2".into();
        }
        let (y, y_sampled) = if self.sampled_output {
            s.push_str(&format!("sampler Y* {cur}\n"));
            ("Y*".to_string(), true)
        } else {
            (cur, false)
        };
        // The feedback path, ending in the kind the sum needs.
        if closed {
            let (mut f, mut f_sampled) = (y.clone(), y_sampled);
            if let Feedback::Block(h) = &self.feedback {
                s.push_str(&format!("block H {f} = {}\n", h.text()));
                f = "H".into();
                f_sampled = false;
            }
            let want_sampled = sum_sampled;
            if want_sampled && !f_sampled {
                s.push_str(&format!("sampler Fs {f}\n"));
                f = "Fs".into();
            } else if !want_sampled && f_sampled {
                s.push_str(&format!("hold Fh {f}\n"));
                f = "Fh".into();
            } else if !want_sampled && self.feedback_sampler {
                // A sampler and hold in the feedback path of a continuous sum.
                s.push_str(&format!("sampler Fs {f}\nhold Fh Fs\n"));
                f = "Fh".into();
            }
            s.push_str(&format!("sum F +{f}\n"));
        }
        s.push_str(&format!("output Y {y}\n"));
        s
    }
}

fn block(second_order_allowed: bool) -> impl Strategy<Value = (f64, bool, Option<f64>)> {
    (
        prop::sample::select(vec![0.5, 1.0, 1.5, 2.0]),
        if second_order_allowed { any::<bool>().boxed() } else { Just(false).boxed() },
        prop::option::of(prop::sample::select(vec![-4.0, -0.8, 0.5])),
    )
}

fn spec() -> impl Strategy<Value = Spec> {
    (
        (
            any::<bool>(),
            any::<bool>(),
            prop::option::of((0.5f64..2.0, 0.1f64..0.9, prop::sample::select(vec![0.0, 0.5, 1.0]))),
            any::<bool>(),
        ),
        (block(true), prop::option::of(any::<bool>()), prop::option::of(block(true))),
        (any::<bool>(), 0u8..3, block(false), any::<bool>()),
        prop::sample::subsequence(POLES.to_vec(), 5).prop_shuffle(),
    )
        .prop_map(|((ss, es, dig, hold), (g1, mid, g2), (so, fb, h, fs), poles)| {
            let mut p = poles.into_iter();
            let mut mk = |(gain, second, zero): (f64, bool, Option<f64>)| {
                let mut ps = vec![p.next().unwrap_or(-1.0)];
                if second {
                    ps.push(p.next().unwrap_or(-2.0));
                }
                Block { gain, zero: if second { zero } else { None }, poles: ps }
            };
            let g1 = mk(g1);
            let g2 = g2.map(&mut mk);
            let feedback = match fb {
                0 => Feedback::None,
                1 => Feedback::Unity,
                _ => Feedback::Block(mk(h)),
            };
            let digital = dig.map(|(k, a, b)| (round(k), round(a), b));
            Spec {
                sampled_sum: ss,
                error_sampler: es,
                digital,
                hold,
                g1,
                mid_sampler: mid,
                g2,
                sampled_output: so,
                feedback,
                feedback_sampler: fs,
            }
        })
}

/// Two decimals, so that the text round-trips exactly.
fn round(x: f64) -> f64 {
    (x * 100.0).round() / 100.0
}

const STEPS: usize = 15;

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    #[test]
    fn reduction_agrees_with_simulation(spec in spec()) {
        let text = spec.text();
        let d = Diagram::parse(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        let red = d.reduce().map_err(|e| TestCaseError::fail(format!("reduce: {e}\n{text}")))?;
        let step: Tf<S, f64> = "1/s".parse().unwrap();
        let y = red
            .output_z(&[("R", step)])
            .map_err(|e| TestCaseError::fail(format!("numeric: {e}\n{text}\n{red}")))?;
        let reduced = power_series(&y, STEPS + 1).unwrap();
        let sim = simulate(&d, &[InputSignal::step()], &SimOptions { steps: STEPS, ..SimOptions::default() })
            .map_err(|e| TestCaseError::fail(format!("simulate: {e}\n{text}")))?;
        let scale = sim.samples().iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for (k, (a, b)) in reduced.iter().zip(sim.samples()).enumerate() {
            prop_assert!(
                (a - b).abs() <= 1e-9 * scale,
                "k = {}: reduction {} vs simulation {}\n{}\n{}", k, a, b, text, red
            );
        }
    }
}

/// Issue 7: the shrunk case of `prop_reduce_sim.proptest-regressions`, a
/// continuous forward path `G1 G2` with an unstable block `H` in a sampled
/// and held feedback path, where multiplying every atom's denominator in
/// gave `Y(z)` a degree-16 denominator. Between samples the loop is open
/// with the held value constant, so the samples obey a discrete state
/// equation with the four states of `G1`, `G2` and `H`: with the step's pole
/// `z = 1`, `Y(z)` has 5 poles. The three poles `e^{pT}` of `G1 G2` that
/// `RG1G2(z)` and `FhG1G2(z)` bring into the cleared form are common
/// factors, which floating point decides and the result reports.
#[test]
fn issue_7_held_unstable_feedback_around_a_continuous_path() {
    let text = "period 0.1\ninput R\nsum E +R -F\nblock G1 E = 1/(s + 0.6)\n\
                block G2 G1 = 0.5(s + 0.8)/((s + 1.7)(s + 3.1))\nblock H G2 = 2/(s - 0.3)\n\
                sampler Fs H\nhold Fh Fs\nsum F +Fh\noutput Y G2\n";
    let d = Diagram::parse(text).unwrap();
    let step: Tf<S, f64> = "1/s".parse().unwrap();
    let v = d.reduce().unwrap().evaluate(&[("R", step)]).unwrap();
    assert_eq!(v.tf.den().degree(), Some(5), "{}", v.tf);
    let mut gone: Vec<f64> = v.cancelled.iter().map(|c| c.pole.re).collect();
    gone.sort_by(f64::total_cmp);
    let want = [-3.1f64, -1.7, -0.6].map(|p| (p * 0.1).exp());
    assert_eq!(gone.len(), 3, "{:?}", v.cancelled);
    for (g, w) in gone.iter().zip(want) {
        assert!((g - w).abs() <= 1e-15, "{g} vs {w}");
    }
    let reduced = power_series(&v.tf, STEPS + 1).unwrap();
    let sim =
        simulate(&d, &[InputSignal::step()], &SimOptions { steps: STEPS, ..SimOptions::default() })
            .unwrap();
    let scale = sim.samples().iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, (a, b)) in reduced.iter().zip(sim.samples()).enumerate() {
        assert!((a - b).abs() <= 1e-9 * scale, "k = {k}: reduction {a} vs simulation {b}");
    }
}

/// Issue 7: two blocks with the same zero inside a continuous loop. The
/// product formed as polynomials split the double zero `s = 0.5` by about
/// `sqrt(ε)` and moved `y(5T)` by 1e-11 (6e-10 of the largest sample); with
/// the blocks' own roots the reduction matches the 50-digit reference of
/// `tests/data/continuous_loop_mpmath.py` to 1e-12 of the largest sample.
#[test]
fn issue_7_double_zero_in_a_continuous_loop() {
    let text = "period 0.1\ninput R\nsum E +R -F\nblock G1 E = 0.5(s - 0.5)/((s + 3.1)(s + 2.3))\n\
                block G2 G1 = 0.5(s - 0.5)/((s + 0.6)(s - 0.7))\nblock H G2 = 0.5/(s - 0.3)\n\
                sum F +H\noutput Y G2\n";
    let want = [
        0.0,
        0.0010140719536186876,
        0.0032959989285179093,
        0.006035181928766131,
        0.008743948182277363,
        0.01114899542972657,
        0.013116460011050558,
        0.014600663156791071,
        0.015609449864140822,
        0.01618108719402738,
        0.016369158982755386,
        0.01623294475365314,
        0.015831519813941312,
        0.015220346176679864,
        0.014449501405059182,
        0.013562958935207065,
    ];
    let d = Diagram::parse(text).unwrap();
    let step: Tf<S, f64> = "1/s".parse().unwrap();
    let y = d.reduce().unwrap().output_z(&[("R", step)]).unwrap();
    let reduced = power_series(&y, want.len()).unwrap();
    for (k, (a, b)) in reduced.iter().zip(want).enumerate() {
        assert!((a - b).abs() <= 1e-12 * 0.016369158982755386, "k = {k}: {a} vs {b}");
    }
}
