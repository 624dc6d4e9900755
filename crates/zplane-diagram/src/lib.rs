//! Sampled block diagrams: a diagram model of inputs, continuous blocks,
//! samplers, holds, digital blocks, delays, sums and outputs; reduction by
//! the starred-transform algebra to a symbolic result in starred atoms
//! (`G(z)`, `GH(z)`, `RG(z)`), its numeric evaluation with concrete blocks,
//! and a hybrid time simulation that checks the reduction at the sampling
//! instants.
//!
//! Example 4.3.6 of the textbook, with the builder:
//! ```
//! use zplane_diagram::{Diagram, SumSign::{Minus, Plus}};
//! let mut b = Diagram::builder();
//! let r = b.input("R");
//! let e = b.sum("E", [(r, Plus)]); // the feedback term is added below
//! let es = b.sampler("E*", e);
//! let y = b.block("G", es);
//! let h = b.block("H", y);
//! b.add_to_sum(e, h, Minus);
//! b.output_continuous("Y", y);
//! let d = b.build()?;
//! let red = d.reduce()?;
//! assert_eq!(red.to_string(), "Y(z) = G(z)R(z)/(1 + GH(z))");
//! assert_eq!(red.latex(), "Y(z) = \\frac{G(z)R(z)}{1 + GH(z)}");
//! assert_eq!(red.pulse_tf()?.to_string(), "Y(z)/R(z) = G(z)/(1 + GH(z))");
//! # Ok::<(), zplane_diagram::DiagramError>(())
//! ```
//!
//! and with the text format, concrete blocks and a numeric result (Example
//! 4.3.4: `G = 1/(s + 1)`, `H = 1/s`, `T = 0.1`; golden record `002.4.3.4`):
//! ```
//! use zplane_diagram::Diagram;
//! let d: Diagram = "
//!     period 0.1          # Example 4.3.4 (Fig. 4.14)
//!     input U
//!     sampler U* U
//!     sum E +U* -B
//!     block G E = 1/(s + 1)
//!     sampler Y* G
//!     block H Y* = 1/s
//!     sampler B H
//!     output Y G continuous
//! ".parse()?;
//! let red = d.reduce()?;
//! assert_eq!(red.pulse_tf()?.to_string(), "Y(z)/U(z) = G(z)/(1 + G(z)H(z))");
//! let f = red.to_tf()?; // 0.5 z (z - 1)/(z^2 - 0.952419 z + 0.452419)
//! assert!((f.num().coeff(2) - 0.5).abs() < 1e-12);
//! assert!((f.den().coeff(1) + 0.9524187090179798).abs() < 1e-12);
//! # Ok::<(), zplane_diagram::DiagramError>(())
//! ```
//!
//! # The text format
//!
//! A diagram is a text file (the examples use the extension `.zpd`), one
//! statement per line; `#` starts a comment that runs to the end of the
//! line; blank lines are ignored; words are separated by spaces. Every
//! statement but `period` and `param` defines one node, and every node
//! produces one signal with the node's name. A name starts with a letter or
//! `_`, continues with letters, digits and `_`, and may end in `*` or `'`
//! (`E*`, `G1`, `C'`); names are unique. A statement may name a signal
//! defined further down (feedback needs this).
//!
//! | statement | meaning |
//! |-----------|---------|
//! | `period T` | the sample period of every sampler, seconds (a decimal, read exactly) |
//! | `param NAME = VALUE` | a number usable in the expressions below (`param a = 2`) |
//! | `input R` | an external continuous input `R(s)` |
//! | `block G IN` | a continuous block `G(s)` reading `IN`, known by name only |
//! | `block G IN = EXPR` | the same with a concrete transfer function in `s`: `a/(s (s + a))` |
//! | `sampler E* IN` | an ideal sampler of the diagram's period reading `IN` |
//! | `sampler E* IN period T` | a sampler with its own period (rejected unless it equals the diagram's) |
//! | `hold Gh IN` | a zero-order hold reading the sampled `IN` |
//! | `digital D IN` | a digital block `D(z)` reading the sampled `IN`, known by name only |
//! | `digital D IN = EXPR` | the same with a concrete `D(z)` in `z` or `z^-1` (needs `period`) |
//! | `delay D1 IN` / `delay D2 IN 2` | a delay of 1 (or n, up to 1000) samples, `z^-n`, reading the sampled `IN` |
//! | `sum E +R -H` | a summing junction: each term is `+NAME` or `-NAME` (a bare `NAME` is `+`; `sum E = +R -H` also reads) |
//! | `output Y IN` | an output `Y(z)`, the starred transform of `IN` (a sampled output) |
//! | `output Y IN continuous` | a continuous output `y(t)`, reduced through a fictitious sampler |
//!
//! Expressions use the language of [`zplane_poly::parse`]: decimals are
//! exact, products may be written with a space or `*` (`2 s (s + 1)`), powers
//! with `^`, and `param` names stand for their values. Symbolic blocks carry
//! no expression; a numeric evaluation asks for every block it meets to be
//! concrete. [`Diagram::to_text`] writes a diagram back in this format,
//! concrete blocks with their coefficients in full and parameters
//! substituted, so that parsing it gives an equal diagram.
//!
//! Errors name their place: `line 3, column 9: expected the name of a node
//! defined in the diagram, found 'Q'`; errors of structure name the node at
//! fault: `digital block D is fed by the continuous signal E; put a sampler
//! before it`.
//!
//! # Reduction
//!
//! [`Diagram::reduce`] follows the starred-transform algebra of the
//! textbook (section 4.3): the unknowns are the sampler outputs; every
//! sampler input is solved over the continuous part (continuous loops
//! included); starring uses `[P E*]* = P*(z) E*(z)`, linearity and
//! `[D(z) P]* = D(z) P*(z)`; a starred product of continuous blocks is one
//! [`Atom`] (`GH(z) ≠ G(z)H(z)`), and so is a product with the input
//! (`RG(z)`). A hold contributes its own name to the atom (`GhG(z)`,
//! defined as `(1 - z^-1) Z{G(s)/s}`). Atom names list the input first, then
//! the hold, then the blocks in natural name order (`G1G2H`, `RG1`). The
//! result is [`Reduction`]: `Y(z)` as an [`Expression`] (text and LaTeX),
//! the pulse transfer function when it exists ([`Reduction::pulse_tf`],
//! [`PulseTransfer`]), and its numeric value with concrete blocks
//! ([`Reduction::to_tf`], [`Reduction::output_z`] for a given `R(s)`).
//!
//! # Conventions
//! * Every node produces one signal, named by the node; a pick-off point is
//!   a signal read by several nodes.
//! * All samplers of a diagram are synchronous, of one period `T`.
//! * Continuous blocks named only (no concrete `Tf`) are taken as strictly
//!   proper, as the textbook's are.
//! * Symbolic results are exact rational functions of the atoms; numeric
//!   results are `f64`, with the Z-transforms of [`zplane_tf::c2d()`]
//!   (impulse method `Z{P(s)}`, no factor T; ZOH method for a hold).

mod atom;
mod cancel;
mod check;
mod cleared;
mod error;
mod exact;
mod format;
mod linsys;
mod model;
mod names;
mod numeric;
mod poles;
mod reduce;
mod sim;

pub use atom::Atom;
pub use error::DiagramError;
pub use exact::SymbolicValues;
pub use model::{
    Diagram, DiagramBuilder, Edge, Node, NodeId, NodeKind, OutputKind, SignalKind, SumSign,
};
pub use numeric::{CANCEL_TOL, Evaluation, NumericCancellation};
pub use reduce::{Expression, PulseTransfer, Reduction};
pub use sim::{InputSignal, SimError, SimOptions, SimOutput, Simulation, Simulator, simulate};
