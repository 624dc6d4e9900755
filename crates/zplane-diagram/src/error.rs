//! The error type of `zplane-diagram`.

use std::fmt;

use zplane_tf::{C2dError, TfError};

/// What is wrong with a diagram, its text, or a requested evaluation.
///
/// Every variant about a diagram names the node (block, sampler, sum…) or
/// signal at fault.
///
/// # Examples
/// ```
/// use zplane_diagram::{Diagram, DiagramError};
/// let mut b = Diagram::builder();
/// let r = b.input("R");
/// let h = b.hold("ZOH", r); // a hold needs a sampled input
/// b.output("Y", h);
/// let err = b.build().unwrap_err();
/// assert_eq!(err.to_string(), "hold ZOH is fed by the continuous signal R; put a sampler before it");
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum DiagramError {
    /// A node id that does not belong to the diagram being built.
    UnknownNode {
        /// The id's index.
        index: usize,
        /// Where it was used (the name of the node being connected).
        at: String,
    },
    /// A name used in the text format or a lookup that no node has.
    UnknownName {
        /// The name.
        name: String,
    },
    /// A term was added to a node that is not a summing junction.
    NotASum {
        /// The node's name.
        name: String,
    },
    /// Two nodes have the same name.
    DuplicateName {
        /// The repeated name.
        name: String,
    },
    /// A node with an empty name.
    EmptyName {
        /// What kind of node it is.
        kind: &'static str,
    },
    /// A node whose input port is not connected.
    Unconnected {
        /// The node's name.
        name: String,
        /// What kind of node it is.
        kind: &'static str,
    },
    /// A one-input node with several inputs connected.
    TooManyInputs {
        /// The node's name.
        name: String,
        /// What kind of node it is.
        kind: &'static str,
        /// How many inputs were connected.
        found: usize,
    },
    /// An output's signal, which no node may read, is read by another node.
    OutputRead {
        /// The output's name.
        output: String,
        /// The node reading it.
        by: String,
    },
    /// The diagram has no output.
    NoOutput,
    /// A digital block, delay or hold fed by a continuous (unsampled) signal.
    UnsampledInput {
        /// The node's name.
        name: String,
        /// What kind of node it is.
        kind: &'static str,
        /// The continuous signal feeding it.
        from: String,
    },
    /// A sampler fed by a signal that is already sampled.
    SampledTwice {
        /// The sampler's name.
        name: String,
        /// The sampled signal feeding it.
        from: String,
    },
    /// A summing junction adding a sampled and a continuous signal.
    MixedSum {
        /// The sum's name.
        name: String,
        /// A sampled signal it adds.
        sampled: String,
        /// A continuous signal it adds.
        continuous: String,
    },
    /// A loop through no continuous block and no delay (nor a strictly
    /// proper concrete block): its signal equals itself at the same instant.
    AlgebraicLoop {
        /// The names of the nodes around the loop, in signal-flow order.
        nodes: Vec<String>,
    },
    /// A sampler or digital block whose period differs from the diagram's.
    PeriodMismatch {
        /// The node's name.
        name: String,
        /// Its period, seconds.
        found: f64,
        /// The diagram's period, seconds.
        expected: f64,
    },
    /// A sample period that is not a positive finite number of seconds.
    BadPeriod {
        /// The value given.
        value: f64,
    },
    /// A numeric evaluation needs the sample period, and none was given.
    NoPeriod,
    /// A numeric or symbolic evaluation needs a block's transfer function.
    SymbolicBlock {
        /// The block's name.
        name: String,
    },
    /// The pulse transfer function `Y(z)/R(z)` was asked for, but the input
    /// meets a continuous block before any sampler, so `Y(z)` depends on
    /// `R(s)` through an atom such as `RG(z)`.
    NoPulseTransferFunction {
        /// The input's name.
        input: String,
        /// The atom that binds the input (e.g. `RG`).
        atom: String,
    },
    /// A named input or output that the diagram does not have, or an
    /// ambiguous choice (several inputs or outputs and none named).
    NoSuchPort {
        /// What was asked for.
        what: String,
    },
    /// The reduced system is singular (`1 + loop gain = 0` identically).
    Singular {
        /// The output being solved for.
        output: String,
    },
    /// A parse error in the diagram text format.
    Parse {
        /// Line number, from 1.
        line: usize,
        /// Column (in characters), from 1.
        column: usize,
        /// What was expected there.
        expected: String,
        /// What was found.
        found: String,
    },
    /// A transfer-function operation failed.
    Tf(TfError),
    /// A Z-transform (continuous-to-discrete conversion) failed.
    C2d(C2dError),
}

impl fmt::Display for DiagramError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DiagramError::UnknownNode { index, at } => {
                write!(f, "node #{index} used at {at} does not belong to this diagram")
            }
            DiagramError::UnknownName { name } => write!(f, "no node is named {name}"),
            DiagramError::NotASum { name } => {
                write!(f, "{name} is not a summing junction, so a term cannot be added to it")
            }
            DiagramError::DuplicateName { name } => {
                write!(f, "two nodes are named {name}; names must be unique")
            }
            DiagramError::EmptyName { kind } => write!(f, "a {kind} has an empty name"),
            DiagramError::Unconnected { name, kind } => {
                write!(f, "the input of {kind} {name} is not connected")
            }
            DiagramError::TooManyInputs { name, kind, found } => {
                write!(f, "{kind} {name} has {found} inputs connected, expected 1")
            }
            DiagramError::OutputRead { output, by } => {
                write!(f, "output {output} is read by {by}; an output feeds nothing")
            }
            DiagramError::NoOutput => f.write_str("the diagram has no output"),
            DiagramError::UnsampledInput { name, kind, from } => {
                write!(
                    f,
                    "{kind} {name} is fed by the continuous signal {from}; put a sampler before it"
                )
            }
            DiagramError::SampledTwice { name, from } => {
                write!(f, "sampler {name} is fed by the already sampled signal {from}")
            }
            DiagramError::MixedSum { name, sampled, continuous } => write!(
                f,
                "sum {name} adds the sampled signal {sampled} and the continuous signal {continuous}"
            ),
            DiagramError::AlgebraicLoop { nodes } => write!(
                f,
                "algebraic loop through {} with no continuous block, sampler-and-block or delay to break it",
                nodes.join(" -> ")
            ),
            DiagramError::PeriodMismatch { name, found, expected } => {
                write!(f, "sample periods differ: {name} has {found} s, the diagram {expected} s")
            }
            DiagramError::BadPeriod { value } => write!(
                f,
                "sample period must be a positive finite number of seconds, found {value}"
            ),
            DiagramError::NoPeriod => {
                f.write_str("a numeric evaluation needs the sample period T; none was given")
            }
            DiagramError::SymbolicBlock { name } => write!(
                f,
                "no transfer function is given for block {name}; evaluating the result needs one"
            ),
            DiagramError::NoPulseTransferFunction { input, atom } => write!(
                f,
                "no pulse transfer function exists: input {input} meets a continuous block before a sampler \
                 (it enters as {atom}(z)); give {input}(s) to compute the output"
            ),
            DiagramError::NoSuchPort { what } => write!(f, "{what}"),
            DiagramError::Singular { output } => {
                write!(f, "the loop equations for {output} are singular (1 + loop gain = 0)")
            }
            DiagramError::Parse { line, column, expected, found } => {
                write!(f, "line {line}, column {column}: expected {expected}, found {found}")
            }
            DiagramError::Tf(e) => e.fmt(f),
            DiagramError::C2d(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for DiagramError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            DiagramError::Tf(e) => Some(e),
            DiagramError::C2d(e) => Some(e),
            _ => None,
        }
    }
}

impl From<TfError> for DiagramError {
    fn from(e: TfError) -> Self {
        DiagramError::Tf(e)
    }
}

impl From<C2dError> for DiagramError {
    fn from(e: C2dError) -> Self {
        DiagramError::C2d(e)
    }
}
