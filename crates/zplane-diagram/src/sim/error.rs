//! The error type of the hybrid simulation.

use std::fmt;

use zplane_tf::C2dError;

/// Why a diagram cannot be simulated, naming the block or signal at fault.
///
/// # Examples
/// ```
/// use zplane_diagram::{simulate, Diagram, InputSignal, SimError, SimOptions};
/// let mut b = Diagram::builder().period(0.1);
/// let r = b.input("R");
/// let rs = b.sampler("R*", r);
/// let y = b.block("G", rs); // symbolic: nothing to integrate
/// b.output("Y", y);
/// let err = simulate(&b.build()?, &[InputSignal::step()], &SimOptions::default()).unwrap_err();
/// assert_eq!(err, SimError::NotConcrete { block: "G".into() });
/// assert_eq!(err.to_string(), "block G has no concrete transfer function to simulate");
/// # Ok::<(), zplane_diagram::DiagramError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SimError {
    /// A block has no concrete transfer function (only a name).
    NotConcrete {
        /// The block's name.
        block: String,
    },
    /// A continuous block has more zeros than poles: it has no state-space
    /// model, so it cannot be integrated.
    Improper {
        /// The block's name.
        block: String,
        /// Degree of the numerator.
        num_degree: usize,
        /// Degree of the denominator.
        den_degree: usize,
    },
    /// A digital block is not causal (`deg num > deg den` in z).
    NonCausal {
        /// The block's name.
        block: String,
        /// Degree of the numerator.
        num_degree: usize,
        /// Degree of the denominator.
        den_degree: usize,
    },
    /// A digital block, delay or hold reads a continuous signal that has not
    /// passed a sampler.
    Unsampled {
        /// The block's name.
        block: String,
        /// The signal it reads.
        signal: String,
    },
    /// A sampled value or a continuous output would contain an impulse: a
    /// sampler's impulse train reaches it through blocks with direct
    /// feedthrough (equal degrees), so the sample `x(kT)` is not defined.
    ImpulseSampled {
        /// The signal that would be sampled.
        signal: String,
    },
    /// The equations at a sampling instant, or the continuous
    /// interconnection, have no unique solution: a loop without dynamics
    /// (no strictly proper block, no delay) whose gain makes `1 - L = 0`.
    AlgebraicLoop {
        /// A signal on the loop.
        signal: String,
        /// `"continuous"` or `"sampled"`: which equations are singular.
        part: &'static str,
    },
    /// A loop made of summing junctions only.
    SumLoop {
        /// A junction on the loop.
        signal: String,
    },
    /// The diagram has no sample period.
    NoPeriod,
    /// The sample period is zero, negative or not finite.
    BadPeriod {
        /// The period given, in seconds.
        t: f64,
    },
    /// A simulation option is out of range.
    BadOption {
        /// The option.
        option: &'static str,
        /// What it must be.
        expected: &'static str,
    },
    /// The diagram reads an external input that was not given.
    MissingInput {
        /// The input's name.
        input: String,
    },
    /// An input function returned NaN or an infinite value.
    NotFinite {
        /// The input's name.
        input: String,
        /// The time at which it did, in seconds.
        t: f64,
    },
    /// A state matrix could not be exponentiated.
    Expm(C2dError),
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::NotConcrete { block } => {
                write!(f, "block {block} has no concrete transfer function to simulate")
            }
            SimError::Improper { block, num_degree, den_degree } => write!(
                f,
                "continuous block {block} is improper (numerator degree {num_degree} > \
                 denominator degree {den_degree}), so it has no state-space model"
            ),
            SimError::NonCausal { block, num_degree, den_degree } => write!(
                f,
                "digital block {block} is not causal (numerator degree {num_degree} > \
                 denominator degree {den_degree} in z)"
            ),
            SimError::Unsampled { block, signal } => write!(
                f,
                "{block} reads the continuous signal {signal} without a sampler; \
                 expected a sampled signal"
            ),
            SimError::ImpulseSampled { signal } => write!(
                f,
                "signal {signal} carries an impulse from a sampler through blocks with \
                 direct feedthrough, so its samples are not defined"
            ),
            SimError::AlgebraicLoop { signal, part } => write!(
                f,
                "algebraic loop through {signal}: the {part} equations have no unique solution"
            ),
            SimError::SumLoop { signal } => {
                write!(f, "summing junction {signal} lies on a loop of junctions only")
            }
            SimError::NoPeriod => {
                f.write_str("a simulation needs the sample period T; the diagram has none")
            }
            SimError::BadPeriod { t } => {
                write!(f, "sample period {t} s is not positive and finite")
            }
            SimError::BadOption { option, expected } => {
                write!(f, "simulation option {option}: expected {expected}")
            }
            SimError::MissingInput { input } => write!(f, "no signal given for input {input}"),
            SimError::NotFinite { input, t } => {
                write!(f, "input {input} is not finite at t = {t} s")
            }
            SimError::Expm(e) => write!(f, "matrix exponential failed: {e}"),
        }
    }
}

impl std::error::Error for SimError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SimError::Expm(e) => Some(e),
            _ => None,
        }
    }
}

impl From<C2dError> for SimError {
    fn from(e: C2dError) -> Self {
        SimError::Expm(e)
    }
}
