//! Well-posedness checks run by [`DiagramBuilder::build`](crate::DiagramBuilder::build).
//!
//! Order: builder problems (bad ids), names, port counts, outputs, signal
//! kinds (what may feed a hold, digital block, delay, sampler, sum), sample
//! periods, then algebraic loops. The first problem found is returned.

use std::collections::HashMap;

use crate::error::DiagramError;
use crate::model::{Diagram, Node, NodeId, NodeKind, SignalKind, signal_kind_of};

pub(crate) fn check(
    nodes: Vec<Node>,
    period: Option<f64>,
    problems: Vec<DiagramError>,
) -> Result<Diagram, DiagramError> {
    if let Some(p) = problems.into_iter().next() {
        return Err(p);
    }
    let n = nodes.len();
    for node in &nodes {
        for e in &node.inputs {
            if e.from.0 >= n {
                return Err(DiagramError::UnknownNode { index: e.from.0, at: node.name.clone() });
            }
        }
    }
    let mut names = HashMap::new();
    for node in &nodes {
        if node.name.is_empty() {
            return Err(DiagramError::EmptyName { kind: node.kind.word() });
        }
        if names.insert(node.name.clone(), node.id).is_some() {
            return Err(DiagramError::DuplicateName { name: node.name.clone() });
        }
    }
    for node in &nodes {
        let found = node.inputs.len();
        match node.kind.arity() {
            Some(0) if found > 0 => {
                return Err(DiagramError::TooManyInputs {
                    name: node.name.clone(),
                    kind: node.kind.word(),
                    found,
                });
            }
            Some(1) | None if found == 0 => {
                return Err(DiagramError::Unconnected {
                    name: node.name.clone(),
                    kind: node.kind.word(),
                });
            }
            Some(1) if found > 1 => {
                return Err(DiagramError::TooManyInputs {
                    name: node.name.clone(),
                    kind: node.kind.word(),
                    found,
                });
            }
            _ => {}
        }
        for e in &node.inputs {
            let src = &nodes[e.from.0];
            if matches!(src.kind, NodeKind::Output { .. }) {
                return Err(DiagramError::OutputRead {
                    output: src.name.clone(),
                    by: node.name.clone(),
                });
            }
        }
    }
    if !nodes.iter().any(|n| matches!(n.kind, NodeKind::Output { .. })) {
        return Err(DiagramError::NoOutput);
    }
    // Loops of sums alone have no kind; report them as algebraic loops first.
    if let Some(cycle) = find_cycle(&nodes, |k| !matches!(k, NodeKind::Sum)) {
        return Err(algebraic(&nodes, cycle));
    }
    check_kinds(&nodes)?;
    let period = check_periods(&nodes, period)?;
    if let Some(cycle) = find_cycle(&nodes, breaks_loop) {
        return Err(algebraic(&nodes, cycle));
    }
    Ok(Diagram { nodes, period, names })
}

fn algebraic(nodes: &[Node], cycle: Vec<NodeId>) -> DiagramError {
    DiagramError::AlgebraicLoop { nodes: cycle.iter().map(|id| nodes[id.0].name.clone()).collect() }
}

fn kind(nodes: &[Node], id: NodeId) -> SignalKind {
    signal_kind_of(nodes, id).unwrap_or(SignalKind::Continuous)
}

fn check_kinds(nodes: &[Node]) -> Result<(), DiagramError> {
    for node in nodes {
        match node.kind {
            NodeKind::Hold | NodeKind::Digital { .. } | NodeKind::Delay { .. } => {
                let src = node.inputs[0].from;
                if kind(nodes, src) == SignalKind::Continuous {
                    return Err(DiagramError::UnsampledInput {
                        name: node.name.clone(),
                        kind: node.kind.word(),
                        from: nodes[src.0].name.clone(),
                    });
                }
            }
            NodeKind::Sampler { .. } => {
                let src = node.inputs[0].from;
                if kind(nodes, src) == SignalKind::Sampled {
                    return Err(DiagramError::SampledTwice {
                        name: node.name.clone(),
                        from: nodes[src.0].name.clone(),
                    });
                }
            }
            NodeKind::Sum => {
                let mut sampled = None;
                let mut continuous = None;
                for e in &node.inputs {
                    match kind(nodes, e.from) {
                        SignalKind::Sampled => sampled = sampled.or(Some(e.from)),
                        SignalKind::Continuous => continuous = continuous.or(Some(e.from)),
                        SignalKind::None => {}
                    }
                }
                if let (Some(s), Some(c)) = (sampled, continuous) {
                    return Err(DiagramError::MixedSum {
                        name: node.name.clone(),
                        sampled: nodes[s.0].name.clone(),
                        continuous: nodes[c.0].name.clone(),
                    });
                }
            }
            _ => {}
        }
    }
    Ok(())
}

fn same_period(a: f64, b: f64) -> bool {
    // Periods are user-given decimals; equal up to rounding of the decimal.
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

fn check_periods(nodes: &[Node], period: Option<f64>) -> Result<Option<f64>, DiagramError> {
    let mut period = period;
    if let Some(t) = period {
        if !(t.is_finite() && t > 0.0) {
            return Err(DiagramError::BadPeriod { value: t });
        }
    }
    for node in nodes {
        let found = match &node.kind {
            NodeKind::Sampler { period: Some(t) } => *t,
            NodeKind::Digital { tf: Some(tf) } => tf.sample_period().value(),
            _ => continue,
        };
        if !(found.is_finite() && found > 0.0) {
            return Err(DiagramError::BadPeriod { value: found });
        }
        match period {
            None => period = Some(found),
            Some(expected) if !same_period(found, expected) => {
                return Err(DiagramError::PeriodMismatch {
                    name: node.name.clone(),
                    found,
                    expected,
                });
            }
            Some(_) => {}
        }
    }
    Ok(period)
}

/// Whether a node breaks an algebraic loop: a delay, a symbolic continuous
/// block (taken as strictly proper, as the textbook's blocks are), or a
/// concrete strictly proper continuous or digital block.
fn breaks_loop(kind: &NodeKind) -> bool {
    match kind {
        NodeKind::Delay { n } => *n > 0,
        NodeKind::Block { tf: None } => true,
        NodeKind::Block { tf: Some(tf) } => tf.num().degree() < tf.den().degree(),
        NodeKind::Digital { tf: Some(tf) } => {
            !tf.is_zero() && tf.num().degree() < tf.den().degree()
        }
        _ => false,
    }
}

/// A cycle among the nodes that do not break loops, in signal-flow order.
fn find_cycle(nodes: &[Node], breaks: impl Fn(&NodeKind) -> bool) -> Option<Vec<NodeId>> {
    // Colours: 0 unvisited, 1 on the stack, 2 done. Edges run from a node to
    // the nodes that read it, so the stack is in signal-flow order.
    let n = nodes.len();
    let mut readers: Vec<Vec<usize>> = vec![Vec::new(); n];
    for node in nodes {
        for e in &node.inputs {
            readers[e.from.0].push(node.id.0);
        }
    }
    let mut colour = vec![0u8; n];
    for start in 0..n {
        if colour[start] != 0 || breaks(&nodes[start].kind) {
            continue;
        }
        // Iterative DFS: (node, next reader index).
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        colour[start] = 1;
        while let Some(&mut (v, ref mut i)) = stack.last_mut() {
            if *i < readers[v].len() {
                let w = readers[v][*i];
                *i += 1;
                if breaks(&nodes[w].kind) {
                    continue;
                }
                match colour[w] {
                    0 => {
                        colour[w] = 1;
                        stack.push((w, 0));
                    }
                    1 => {
                        let pos = stack.iter().position(|&(u, _)| u == w).unwrap_or(0);
                        return Some(stack[pos..].iter().map(|&(u, _)| NodeId(u)).collect());
                    }
                    _ => {}
                }
            } else {
                colour[v] = 2;
                stack.pop();
            }
        }
    }
    None
}
