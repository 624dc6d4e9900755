//! Lowering a [`Diagram`] to the simulation's [`Net`]: concrete blocks
//! become state-space models and difference equations, sums become weighted
//! sums, and output nodes become the list of signals to record.

use zplane_tf::analysis::response::difference_coeffs;
use zplane_tf::c2d::StateSpace;

use super::SimError;
use super::net::{Net, NodeKind as NetKind};
use crate::model::{Diagram, NodeId, NodeKind, OutputKind};

/// One output of the lowered net: the output node, its name and whether it
/// observes a continuous signal (so that it has a fine-grid trace).
#[derive(Debug, Clone)]
pub(crate) struct LoweredOutput {
    pub(crate) id: NodeId,
    pub(crate) name: String,
    pub(crate) kind: OutputKind,
}

/// The net of a diagram, with its outputs in the diagram's order.
pub(crate) fn lower(d: &Diagram) -> Result<(Net, Vec<LoweredOutput>), SimError> {
    let t = d.period().ok_or(SimError::NoPeriod)?;
    let mut net = Net::new(t);
    let inputs = d.inputs();
    let mut outputs = Vec::new();
    // Node ids are dense and output nodes produce no signal, so every other
    // node keeps its index; an output becomes an empty sum nobody reads.
    for node in d.nodes() {
        let first = || node.inputs().first().map(|e| e.from().index()).unwrap_or(0);
        let kind = match node.kind() {
            NodeKind::Input => {
                NetKind::Input { index: inputs.iter().position(|&i| i == node.id()).unwrap_or(0) }
            }
            NodeKind::Block { tf } => {
                let tf = tf
                    .as_ref()
                    .ok_or_else(|| SimError::NotConcrete { block: node.name().into() })?;
                let (num, den) = (tf.num(), tf.den());
                let (nd, dd) = (num.degree().unwrap_or(0), den.degree().unwrap_or(0));
                if !num.is_zero() && nd > dd {
                    return Err(SimError::Improper {
                        block: node.name().into(),
                        num_degree: nd,
                        den_degree: dd,
                    });
                }
                let ss = StateSpace::from_tf(num, den).map_err(|_| SimError::Improper {
                    block: node.name().into(),
                    num_degree: nd,
                    den_degree: dd,
                })?;
                NetKind::Continuous { ss, input: first() }
            }
            NodeKind::Sampler { .. } => NetKind::Sampler { input: first() },
            NodeKind::Hold => NetKind::Hold { input: first() },
            NodeKind::Digital { tf } => {
                let tf = tf
                    .as_ref()
                    .ok_or_else(|| SimError::NotConcrete { block: node.name().into() })?;
                let (b, a) = difference_coeffs(tf).map_err(|_| SimError::NonCausal {
                    block: node.name().into(),
                    num_degree: tf.num().degree().unwrap_or(0),
                    den_degree: tf.den().degree().unwrap_or(0),
                })?;
                NetKind::Digital { b, a, input: first() }
            }
            NodeKind::Delay { n } => NetKind::Delay { steps: *n as usize, input: first() },
            NodeKind::Sum => NetKind::Sum {
                terms: node
                    .inputs()
                    .iter()
                    .map(|e| (e.from().index(), f64::from(e.sign().factor())))
                    .collect(),
            },
            NodeKind::Output { kind } => {
                net.output(first());
                outputs.push(LoweredOutput {
                    id: node.id(),
                    name: node.name().into(),
                    kind: *kind,
                });
                NetKind::Sum { terms: Vec::new() }
            }
            // Kinds added to the model later are not simulated until lowered here.
            #[allow(unreachable_patterns)]
            _ => return Err(SimError::NotConcrete { block: node.name().into() }),
        };
        net.add(node.name(), kind);
    }
    Ok((net, outputs))
}
