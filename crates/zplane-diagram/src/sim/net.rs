//! The simulation's own picture of a diagram: a network of concrete nodes.
//!
//! A diagram is lowered to this form before it is simulated: every block has
//! its concrete transfer function as a state-space model or a difference
//! equation, every connection is a node index, and every node carries the
//! name it has in the diagram so that errors can name it.

use zplane_tf::c2d::StateSpace;

/// The index of a node in a [`Net`].
pub(crate) type NodeId = usize;

/// What a node computes from its inputs.
#[derive(Debug, Clone)]
pub(crate) enum NodeKind {
    /// External input number `index` (a function of t).
    Input { index: usize },
    /// A continuous block `G(s)` as a state-space model, driven by `input`.
    Continuous { ss: StateSpace, input: NodeId },
    /// An ideal sampler of period T: its output is the sequence of the input's
    /// values at `kT` (right limits), an impulse train when it drives a
    /// continuous block.
    Sampler { input: NodeId },
    /// A zero-order hold: the sequence `input` held constant over each period.
    Hold { input: NodeId },
    /// A digital block as the difference equation `Σ a_i y(k-i) = Σ b_i u(k-i)`
    /// with `a_0 = 1` (`b`, `a` of equal length).
    Digital { b: Vec<f64>, a: Vec<f64>, input: NodeId },
    /// `steps` sample delays `z^{-steps}` of a sequence.
    Delay { steps: usize, input: NodeId },
    /// A weighted sum `Σ c_i x_i` (a summing junction has weights ±1).
    Sum { terms: Vec<(NodeId, f64)> },
}

/// One node: what it computes and the name it has in the diagram.
#[derive(Debug, Clone)]
pub(crate) struct Node {
    pub(crate) kind: NodeKind,
    pub(crate) name: String,
}

/// A network of nodes with the sample period and the output nodes.
#[derive(Debug, Clone)]
pub(crate) struct Net {
    pub(crate) nodes: Vec<Node>,
    pub(crate) outputs: Vec<NodeId>,
    pub(crate) period: f64,
    pub(crate) inputs: usize,
}

impl Net {
    /// An empty network of sample period `period`.
    pub(crate) fn new(period: f64) -> Self {
        Net { nodes: Vec::new(), outputs: Vec::new(), period, inputs: 0 }
    }

    /// Adds a node and returns its index.
    pub(crate) fn add(&mut self, name: impl Into<String>, kind: NodeKind) -> NodeId {
        if let NodeKind::Input { index } = kind {
            self.inputs = self.inputs.max(index + 1);
        }
        self.nodes.push(Node { kind, name: name.into() });
        self.nodes.len() - 1
    }

    /// Marks a node as an output.
    pub(crate) fn output(&mut self, node: NodeId) {
        self.outputs.push(node);
    }

    /// The nodes a node reads, with their weights (1 for single-input nodes).
    pub(crate) fn operands(&self, id: NodeId) -> Vec<(NodeId, f64)> {
        match &self.nodes[id].kind {
            NodeKind::Input { .. } => Vec::new(),
            NodeKind::Continuous { input, .. }
            | NodeKind::Sampler { input }
            | NodeKind::Hold { input }
            | NodeKind::Digital { input, .. }
            | NodeKind::Delay { input, .. } => vec![(*input, 1.0)],
            NodeKind::Sum { terms } => terms.clone(),
        }
    }
}
