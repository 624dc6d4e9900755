//! Hybrid time simulation of a sampled-data diagram, the reference twin of
//! the starred-transform reduction.
//!
//! The continuous blocks of a diagram are combined into one state-space
//! system (continuous feedback loops included) and integrated exactly over
//! a fine grid through the matrix exponential; samplers, holds, digital
//! blocks and delays act at the instants `kT`. An ideal sampler that drives
//! a continuous block without a hold applies the impulse train
//! `Σ e(kT) δ(t - kT)`, a jump `x += B e(kT)` of the block's state, and the
//! samples at `kT` are read after that jump, which is the Z-transform
//! convention `g(0) = g(0+)`: the sampled signals at one instant solve a
//! small linear system.
//!
//! # What is exact
//! Between instants the only approximation is the input: holds are constant
//! (exact), and an external input that drives a continuous block directly is
//! interpolated linearly on the fine grid, so steps and ramps are exact and
//! a general function has an `O(h²)` error in the fine step `h = T /
//! substeps`. Inputs that only pass through samplers are read at `kT`
//! exactly, whatever their shape. The rest is the rounding of the matrix
//! exponential (backward stable, see [`zplane_tf::c2d::expm`]) and of the
//! per-instant solve.
//!
//! # References
//! The textbook chapter, §4.3: `y(t) = Σ g(t - kT) u(kT)` for a block driven
//! by a sampler, and the fictitious output sampler.

mod dense;
mod error;
mod hybrid;
mod lower;
mod net;
mod signal;

pub use error::SimError;
pub use signal::InputSignal;

use crate::model::{Diagram, NodeId, OutputKind};
use hybrid::Plan;
use lower::LoweredOutput;

/// Options of a simulation run.
///
/// # Examples
/// ```
/// use zplane_diagram::SimOptions;
/// let opts = SimOptions { steps: 50, trace: true, ..SimOptions::default() };
/// assert_eq!(opts.substeps, 16);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SimOptions {
    /// The last sampling instant: samples `k = 0..=steps` are returned.
    pub steps: usize,
    /// Fine steps per sample period, for the trace and for inputs that drive
    /// continuous blocks directly (at least 1).
    pub substeps: usize,
    /// Whether to record the fine-grid trace of the continuous outputs.
    pub trace: bool,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions { steps: 20, substeps: 16, trace: false }
    }
}

/// A diagram assembled for simulation: the continuous part combined into one
/// state-space system and the per-instant equations factored, ready to run
/// with any inputs.
///
/// # Examples
/// Example 4.3.5 of the textbook: a ZOH and `K/s` in a unity loop, `K = 1`,
/// `T = 0.1`; the unit-step response is `y(k) = 1 - 0.9^k` (golden
/// `002.4.3.5`: `0, 0.1, 0.19, 0.271, 0.3439, 0.40951`).
/// ```
/// use zplane_diagram::{Diagram, InputSignal, Simulator, SumSign::{Minus, Plus}};
/// let mut b = Diagram::builder().period(0.1);
/// let r = b.input("R");
/// let e = b.sum("E", [(r, Plus)]);
/// let es = b.sampler("E*", e);
/// let h = b.hold("ZOH", es);
/// let y = b.block_tf("G", "1/s".parse()?, h);
/// b.add_to_sum(e, y, Minus);
/// b.output("Y", y);
/// let d = b.build()?;
/// let sim = Simulator::new(&d, 16)?;
/// let run = sim.run(&[InputSignal::step()], 5)?;
/// let golden = [0.0, 0.1, 0.19, 0.271, 0.3439, 0.40951];
/// for (y, g) in run.samples().iter().zip(golden) {
///     assert!((y - g).abs() < 1e-12);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Simulator {
    plan: Plan,
    outputs: Vec<LoweredOutput>,
    period: f64,
}

impl Simulator {
    /// Assembles `diagram` with `substeps` fine steps per sample period.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # use zplane_diagram::Simulator;
    /// let sim = Simulator::new(&d, 8)?;
    /// # let _ = sim;
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`SimError::NoPeriod`]; [`SimError::NotConcrete`] for a block known
    /// by name only; [`SimError::Improper`] and [`SimError::NonCausal`];
    /// [`SimError::ImpulseSampled`] when a sampler's impulses reach a sampled
    /// signal or a continuous output through direct feedthrough;
    /// [`SimError::AlgebraicLoop`] when the equations have no unique
    /// solution; [`SimError::BadOption`] for `substeps == 0`.
    pub fn new(diagram: &Diagram, substeps: usize) -> Result<Self, SimError> {
        let (net, outputs) = lower::lower(diagram)?;
        let plan = Plan::new(&net, substeps)?;
        Ok(Simulator { plan, outputs, period: net.period })
    }

    /// The sample period `T`, seconds.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # use zplane_diagram::Simulator;
    /// assert_eq!(Simulator::new(&d, 4)?.period(), 0.1);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Whether an external input drives a continuous state directly (not
    /// through a sampler), so that the result for a general input depends on
    /// the fine grid (steps and ramps are exact anyway).
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # use zplane_diagram::Simulator;
    /// // R reaches G only through the sampler and the hold.
    /// assert!(!Simulator::new(&d, 4)?.input_drives_states());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn input_drives_states(&self) -> bool {
        self.plan.inputs_drive_states()
    }

    /// Runs from rest for the instants `k = 0..=steps` with the given
    /// inputs, one per external input of the diagram in [`Diagram::inputs`]
    /// order; no trace.
    ///
    /// # Errors
    /// [`SimError::MissingInput`] when fewer inputs are given than the
    /// diagram has; [`SimError::NotFinite`] when an input is NaN or infinite.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{Diagram, InputSignal, Simulator};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// let sim = Simulator::new(&d, 2)?;
    /// let run = sim.run(&[InputSignal::ramp(1.0)], 3)?;
    /// // A held ramp integrated: y(kT) = Σ_{j<k} jT · T.
    /// assert!((run.samples()[3] - 0.03).abs() < 1e-15);
    /// assert!(run.trace_times().is_empty());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn run(&self, inputs: &[InputSignal], steps: usize) -> Result<Simulation, SimError> {
        self.run_inner(inputs, steps, false)
    }

    /// As [`run`](Self::run), also recording the fine-grid trace of the
    /// continuous outputs.
    ///
    /// # Errors
    /// As [`run`](Self::run).
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{Diagram, InputSignal, Simulator};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// let sim = Simulator::new(&d, 2)?;
    /// let run = sim.run_traced(&[InputSignal::step()], 3)?;
    /// assert_eq!(run.trace_times().len(), 3 * 2 + 1);
    /// // Halfway through the second period: y = t = 0.15.
    /// assert!((run.output("Y").unwrap().trace().unwrap()[3] - 0.15).abs() < 1e-15);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn run_traced(&self, inputs: &[InputSignal], steps: usize) -> Result<Simulation, SimError> {
        self.run_inner(inputs, steps, true)
    }

    fn run_inner(
        &self,
        inputs: &[InputSignal],
        steps: usize,
        trace: bool,
    ) -> Result<Simulation, SimError> {
        let out = self.plan.run(inputs, steps, trace)?;
        let outputs = self
            .outputs
            .iter()
            .zip(out.samples)
            .zip(out.trace)
            .map(|((o, samples), trace)| SimOutput {
                id: o.id,
                name: o.name.clone(),
                kind: o.kind,
                samples,
                trace,
            })
            .collect();
        Ok(Simulation { period: self.period, outputs, trace_times: out.trace_t })
    }
}

/// Simulates `diagram` from rest with one input signal per external input
/// (in [`Diagram::inputs`] order).
///
/// # Errors
/// As [`Simulator::new`] and [`Simulator::run`].
///
/// # Examples
/// Example 4.3.1 of the textbook: `G1 = 1/(s+a)` and `G2 = a/(s(s+a))` with
/// a sampler on the input and one between them, `a = 2`, `T = 0.1`. The
/// pulse transfer function is `G1(z)G2(z) = 0.1812692469 z² / (z³ - …)`
/// (golden `002.4.3.1`), so the step response starts `y(0) = 0`,
/// `y(1) = 0.1812692469`.
/// ```
/// use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
/// let mut b = Diagram::builder().period(0.1);
/// let u = b.input("U");
/// let us = b.sampler("U*", u);
/// let x = b.block_tf("G1", "1/(s + 2)".parse()?, us);
/// let xs = b.sampler("X*", x);
/// let y = b.block_tf("G2", "2/(s(s + 2))".parse()?, xs);
/// b.output("Y", y);
/// let d = b.build()?;
/// let run = simulate(&d, &[InputSignal::step()], &SimOptions::default())?;
/// assert!(run.samples()[0].abs() < 1e-15);
/// assert!((run.samples()[1] - 0.1812692469).abs() < 1e-9);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn simulate(
    diagram: &Diagram,
    inputs: &[InputSignal],
    opts: &SimOptions,
) -> Result<Simulation, SimError> {
    let sim = Simulator::new(diagram, opts.substeps)?;
    sim.run_inner(inputs, opts.steps, opts.trace)
}

/// The result of a simulation: each output's samples `y(kT)`, `k =
/// 0..=steps`, and optionally its fine-grid trace.
///
/// # Examples
/// ```
/// use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
/// let mut b = Diagram::builder().period(0.5);
/// let r = b.input("R");
/// let rs = b.sampler("R*", r);
/// let h = b.hold("ZOH", rs);
/// let y = b.block_tf("G", "1/(s + 1)".parse()?, h);
/// b.output_continuous("Y", y);
/// let d = b.build()?;
/// let opts = SimOptions { steps: 4, substeps: 5, trace: true };
/// let run = simulate(&d, &[InputSignal::step()], &opts)?;
/// // A held step is a step: y(t) = 1 - e^{-t}, also between the samples.
/// let y = run.output("Y").unwrap();
/// for (t, v) in run.trace_times().iter().zip(y.trace().unwrap()) {
///     assert!((v - (1.0 - (-t).exp())).abs() < 1e-13);
/// }
/// assert_eq!(run.times().len(), 5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Simulation {
    period: f64,
    outputs: Vec<SimOutput>,
    trace_times: Vec<f64>,
}

impl Simulation {
    /// The sample period `T`, seconds.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.period(), 0.1);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The sampling instants `kT`.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.times().len(), 4);
    /// assert!((run.times()[3] - 0.3).abs() < 1e-15);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn times(&self) -> Vec<f64> {
        let n = self.outputs.first().map_or(0, |o| o.samples.len());
        (0..n).map(|k| k as f64 * self.period).collect()
    }

    /// The samples of the first output (the only one, usually).
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// // y = 1/s of a held unit step: y(kT) = kT.
    /// assert!((run.samples()[2] - 0.2).abs() < 1e-15);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn samples(&self) -> &[f64] {
        self.outputs.first().map_or(&[], |o| &o.samples)
    }

    /// Every output, in the diagram's order.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.outputs().len(), 1);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn outputs(&self) -> &[SimOutput] {
        &self.outputs
    }

    /// The output with the given name.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert!(run.output("Y").is_some() && run.output("Q").is_none());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn output(&self, name: &str) -> Option<&SimOutput> {
        self.outputs.iter().find(|o| o.name == name)
    }

    /// The fine-grid times of the traces (empty without a trace): `h = T /
    /// substeps` apart, from 0 to `steps · T`; at a sampling instant the
    /// trace holds the value just after it (after the impulses and the new
    /// hold values).
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.trace_times().len(), 3 * 2 + 1);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn trace_times(&self) -> &[f64] {
        &self.trace_times
    }
}

/// One output of a [`Simulation`]: its node, name and kind, the samples
/// `y(kT)` and, when traced, the values between them.
///
/// # Examples
/// ```
/// use zplane_diagram::{simulate, Diagram, InputSignal, OutputKind, SimOptions};
/// // A unit step through a zero-order hold into an integrator 1/s:
/// // y(t) = t, so y(kT) = 0, 0.1, 0.2, 0.3 for T = 0.1.
/// let mut b = Diagram::builder().period(0.1);
/// let r = b.input("R");
/// let rs = b.sampler("R*", r);
/// let h = b.hold("ZOH", rs);
/// let y = b.block_tf("G", "1/s".parse()?, h);
/// b.output_continuous("Y", y);
/// let d = b.build()?;
/// let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: false })?;
/// let out = &run.outputs()[0];
/// assert_eq!((out.name(), out.kind()), ("Y", OutputKind::Continuous));
/// for (k, yk) in out.samples().iter().enumerate() {
///     assert!((yk - 0.1 * k as f64).abs() < 1e-12);
/// }
/// assert!(out.trace().is_none()); // not asked for
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct SimOutput {
    id: NodeId,
    name: String,
    kind: OutputKind,
    samples: Vec<f64>,
    trace: Option<Vec<f64>>,
}

impl SimOutput {
    /// The output node.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.outputs()[0].id(), d.find("Y").unwrap());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn id(&self) -> NodeId {
        self.id
    }

    /// The output's name.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.outputs()[0].name(), "Y");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Whether the output is sampled or continuous in the diagram.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.outputs()[0].kind(), zplane_diagram::OutputKind::Continuous);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn kind(&self) -> OutputKind {
        self.kind
    }

    /// The samples `y(kT)`, `k = 0..=steps` (right limits at `kT`).
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// assert_eq!(run.outputs()[0].samples().len(), 4);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn samples(&self) -> &[f64] {
        &self.samples
    }

    /// The fine-grid trace, at [`Simulation::trace_times`], when a trace was
    /// asked for and the output observes a continuous signal.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::{simulate, Diagram, InputSignal, SimOptions};
    /// # let mut b = Diagram::builder().period(0.1);
    /// # let r = b.input("R");
    /// # let rs = b.sampler("R*", r);
    /// # let h = b.hold("ZOH", rs);
    /// # let y = b.block_tf("G", "1/s".parse()?, h);
    /// # b.output_continuous("Y", y);
    /// # let d = b.build()?;
    /// # let run = simulate(&d, &[InputSignal::step()], &SimOptions { steps: 3, substeps: 2, trace: true })?;
    /// let y = run.outputs()[0].trace().unwrap();
    /// // Halfway through the first period: y = t = 0.05.
    /// assert!((y[1] - 0.05).abs() < 1e-15);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn trace(&self) -> Option<&[f64]> {
        self.trace.as_deref()
    }
}

#[cfg(test)]
mod tests;
