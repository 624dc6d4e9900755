//! The hybrid simulation of a [`Net`]: one state-space system for the whole
//! continuous part, stepped exactly between sampling instants, and one
//! linear system for the sampled signals at each instant.
//!
//! Method. Every continuous block `i` is a state-space model
//! `(A_i, B_i, C_i, D_i)`; the junctions make each block input a linear
//! combination of block outputs and of the *sources*: external inputs `u`,
//! hold outputs `h` and sampled signals `w` (an impulse train
//! `Σ w(k) δ(t - kT)` where a sampled signal drives a continuous block).
//! With `u_b = L_y y_b + L_s s` and `y_b = C_0 x + D_0 u_b`, the continuous
//! interconnection (feedback loops included) is solved once,
//! `u_b = K (L_y C_0 x + L_s s)`, `K = (I - L_y D_0)^{-1}`, giving
//! `x' = A x + B s` for the whole continuous part.
//!
//! Between instants `kT` and `(k+1)T` the holds are constant, and the inputs
//! are interpolated linearly on a fine grid of step `h = T / substeps`; each
//! fine step is the exact solution of `x' = A x + B s` for such sources, one
//! matrix exponential of the augmented matrix
//! `[[A h, B_u h, B_h h, 0], [0, 0, 0, I], [0, 0, 0, 0], [0, 0, 0, 0]]`
//! (Van Loan 1978): its first block row is `(Φ, Γ_0, Γ_h, Γ_1)` and
//! `x(t + h) = Φ x + Γ_0 u(t) + Γ_h h + Γ_1 (u(t + h) - u(t))`.
//!
//! At an instant `kT` the impulses make the state jump,
//! `x(kT+) = x(kT-) + B_w w(k)`, and the samplers read their inputs after
//! the jump (the Z-transform convention `g(0) = g(0+)`), so the sampled
//! signals solve one linear system `(I - M) w(k) = c(k)`: samplers
//! `w_i = C_i (x(kT-) + B_w w) + D_{h,i} h(w) + D_{u,i} u(kT)`, digital
//! blocks `w_j = b_0 w_in + (their past)`, delays (their past) and sums.
//! `I - M` is factored once; a singular matrix is an algebraic loop.
//!
//! # References
//! C. F. Van Loan, "Computing integrals involving the matrix exponential",
//! IEEE Trans. Automat. Control 23 (1978); the sampled-data convention of
//! the textbook chapter, §4.3 (`y(t) = Σ g(t - kT) u(kT)`).

use std::collections::HashMap;

use faer::Mat;
use zplane_tf::c2d::expm;

use super::dense::{Dense, Lu};
use super::net::{Net, NodeId, NodeKind};
use super::{InputSignal, SimError};

/// What a signal is: a continuous function, a sequence of samples, or a
/// continuous function plus an impulse train (a junction adding the two).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Continuous,
    Sequence,
    Mixed,
}

/// How a sampled signal's value at an instant is made up, besides the
/// linear terms in `M`.
#[derive(Debug, Clone)]
enum SeqRow {
    /// A sampler of a continuous signal: `c = cx · x(kT-) + du · u(kT)`.
    Sampler { cx: Vec<f64>, du: Vec<f64> },
    /// A digital block in direct form II transposed (`a[0] = 1`); `c` is the
    /// first state.
    Digital { b: Vec<f64>, a: Vec<f64>, input: usize },
    /// A delay of `steps ≥ 1` samples; `c` is the input `steps` samples ago.
    Delay { steps: usize, input: usize },
    /// A sum, a sampler of a sequence, a zero delay: no constant part.
    Linear,
}

/// How an output is read.
#[derive(Debug, Clone)]
enum Readout {
    /// A sampled signal: its value.
    Sequence(usize),
    /// A continuous signal `cx · x + du · u + dh · h`.
    Continuous { cx: Vec<f64>, du: Vec<f64>, dh: Vec<f64> },
}

/// The assembled simulation of a net, ready to run.
#[derive(Debug, Clone)]
pub(crate) struct Plan {
    period: f64,
    substeps: usize,
    n: usize,
    input_names: Vec<String>,
    rows: Vec<SeqRow>,
    lu: Lu,
    /// `B_w`: the state jump per unit of each sampled signal (`n × r`).
    jump: Dense,
    /// The sampled signal each hold reads.
    hold_src: Vec<usize>,
    phi: Dense,
    gamma_u0: Dense,
    gamma_h: Dense,
    gamma_u1: Dense,
    outputs: Vec<Readout>,
}

/// The samples and the optional fine-grid trace of each output.
#[derive(Debug, Clone)]
pub(crate) struct RunOut {
    pub(crate) samples: Vec<Vec<f64>>,
    pub(crate) trace_t: Vec<f64>,
    pub(crate) trace: Vec<Option<Vec<f64>>>,
}

/// Largest relative size of a rounding-level impulse feedthrough that still
/// counts as none: feedthrough products of exact zeros are exact zeros, and
/// a cancellation `d - d` of one double leaves at most a few ulps.
const FEEDTHROUGH_TOL: f64 = 1e-12;

impl Plan {
    /// Assembles the simulation of `net` with `substeps` fine steps per period.
    pub(crate) fn new(net: &Net, substeps: usize) -> Result<Plan, SimError> {
        let t = net.period;
        if !(t.is_finite() && t > 0.0) {
            return Err(SimError::BadPeriod { t });
        }
        if substeps == 0 {
            return Err(SimError::BadOption { option: "substeps", expected: "at least 1" });
        }
        let nn = net.nodes.len();
        let name = |id: NodeId| net.nodes[id].name.clone();

        // Kinds, with loops of junctions only rejected.
        let mut kinds: Vec<Option<Kind>> = vec![None; nn];
        for id in 0..nn {
            kind_of(net, id, &mut kinds, &mut vec![false; nn])?;
        }
        let kind = |id: NodeId| kinds[id].unwrap_or(Kind::Continuous);

        // Index the blocks, inputs, holds and sampled signals.
        let mut blk_of: HashMap<NodeId, usize> = HashMap::new();
        let mut hold_of: HashMap<NodeId, usize> = HashMap::new();
        let mut seq_of: HashMap<NodeId, usize> = HashMap::new();
        let (mut blocks, mut holds, mut seqs) = (Vec::new(), Vec::new(), Vec::new());
        for id in 0..nn {
            match &net.nodes[id].kind {
                NodeKind::Continuous { .. } => {
                    blk_of.insert(id, blocks.len());
                    blocks.push(id);
                }
                NodeKind::Hold { .. } => {
                    hold_of.insert(id, holds.len());
                    holds.push(id);
                }
                _ => {}
            }
            if kind(id) == Kind::Sequence {
                seq_of.insert(id, seqs.len());
                seqs.push(id);
            }
        }
        let (nb, p, q, r) = (blocks.len(), net.inputs, holds.len(), seqs.len());
        let mut input_names = vec![String::new(); p];
        for node in &net.nodes {
            if let NodeKind::Input { index } = node.kind {
                input_names[index] = node.name.clone();
            }
        }

        // InputSignal checks: what samplers, digital blocks, holds and outputs read.
        for id in 0..nn {
            match &net.nodes[id].kind {
                NodeKind::Sampler { input } if kind(*input) == Kind::Mixed => {
                    return Err(SimError::ImpulseSampled { signal: name(*input) });
                }
                NodeKind::Digital { input, .. }
                | NodeKind::Delay { input, .. }
                | NodeKind::Hold { input }
                    if kind(*input) != Kind::Sequence =>
                {
                    return Err(SimError::Unsampled { block: name(id), signal: name(*input) });
                }
                _ => {}
            }
        }
        for &o in &net.outputs {
            if kind(o) == Kind::Mixed {
                return Err(SimError::ImpulseSampled { signal: name(o) });
            }
        }

        // Each continuous-valued node as a combination of primitives
        // [y_b (nb) | u (p) | h (q) | w (r)].
        let width = nb + p + q + r;
        let (ou, oh, ow) = (nb, nb + p, nb + p + q);
        let mut exprs: Vec<Option<Vec<f64>>> = vec![None; nn];
        let prim = |id: NodeId| -> Option<usize> {
            match &net.nodes[id].kind {
                _ if kind(id) == Kind::Sequence => Some(ow + seq_of[&id]),
                NodeKind::Input { index } => Some(ou + index),
                NodeKind::Continuous { .. } => Some(blk_of[&id]),
                NodeKind::Hold { .. } => Some(oh + hold_of[&id]),
                _ => None,
            }
        };
        for id in 0..nn {
            expr_of(net, id, width, &prim, &mut exprs);
        }
        let expr = |id: NodeId| exprs[id].clone().unwrap_or_else(|| vec![0.0; width]);

        // The continuous part: block-diagonal A0, B0, C0, D0.
        let mut offs = Vec::with_capacity(nb);
        let mut n = 0;
        for &b in &blocks {
            offs.push(n);
            if let NodeKind::Continuous { ss, .. } = &net.nodes[b].kind {
                n += ss.a.nrows();
            }
        }
        let mut a0 = Dense::zeros(n, n);
        let mut b0 = Dense::zeros(n, nb);
        let mut c0 = Dense::zeros(nb, n);
        let mut d0 = Dense::zeros(nb, nb);
        let mut ly = Dense::zeros(nb, nb);
        let mut ls = Dense::zeros(nb, width - nb);
        for (i, &b) in blocks.iter().enumerate() {
            let NodeKind::Continuous { ss, input } = &net.nodes[b].kind else { continue };
            let (o, m) = (offs[i], ss.a.nrows());
            for r_ in 0..m {
                for c_ in 0..m {
                    a0[(o + r_, o + c_)] = ss.a[(r_, c_)];
                }
                b0[(o + r_, i)] = ss.b[(r_, 0)];
                c0[(i, o + r_)] = ss.c[(0, r_)];
            }
            d0[(i, i)] = ss.d;
            let e = expr(*input);
            for j in 0..nb {
                ly[(i, j)] = e[j];
            }
            for j in nb..width {
                ls[(i, j - nb)] = e[j];
            }
        }
        let lyd = ly.mul(&d0);
        let i_minus = Dense::from_fn(nb, nb, |i, j| f64::from(u8::from(i == j)) - lyd[(i, j)]);
        let k = Lu::new(&i_minus)
            .map_err(|s| SimError::AlgebraicLoop {
                signal: name(blocks[s.column]),
                part: "continuous",
            })?
            .inverse();
        let kly = k.mul(&ly);
        let kls = k.mul(&ls);
        let a = a0.add(&b0.mul(&kly).mul(&c0));
        let bsrc = b0.mul(&kls); // n × (p + q + r)
        let cy = c0.add(&d0.mul(&kly).mul(&c0)); // nb × n
        let dy = d0.mul(&kls); // nb × (p + q + r)

        // Readout (C_n, D_n) of a continuous node.
        let readout = |id: NodeId| -> (Vec<f64>, Vec<f64>) {
            let e = expr(id);
            let mut cx = vec![0.0; n];
            let mut ds: Vec<f64> = e[nb..].to_vec();
            for (j, &ej) in e[..nb].iter().enumerate() {
                if ej != 0.0 {
                    for (c, v) in cx.iter_mut().zip(cy.row(j)) {
                        *c += ej * v;
                    }
                    for (d, v) in ds.iter_mut().zip(dy.row(j)) {
                        *d += ej * v;
                    }
                }
            }
            (cx, ds)
        };
        let scale = 1.0 + dy.max_abs() + ls.max_abs();
        let check_impulse = |id: NodeId, ds: &[f64]| -> Result<(), SimError> {
            if ds[p + q..].iter().any(|v| v.abs() > FEEDTHROUGH_TOL * scale) {
                return Err(SimError::ImpulseSampled { signal: name(id) });
            }
            Ok(())
        };

        // The instant system (I - M) w = c.
        let jump = bsrc.columns(p + q..p + q + r);
        let hold_src: Vec<usize> = holds
            .iter()
            .map(|&hd| match &net.nodes[hd].kind {
                NodeKind::Hold { input } => seq_of[input],
                _ => unreachable!("holds are hold nodes"),
            })
            .collect();
        let mut m = Dense::zeros(r, r);
        let mut rows = Vec::with_capacity(r);
        for (i, &id) in seqs.iter().enumerate() {
            let row = match &net.nodes[id].kind {
                NodeKind::Sampler { input } if kind(*input) == Kind::Continuous => {
                    let (cx, ds) = readout(*input);
                    check_impulse(*input, &ds)?;
                    let cb = Dense::from_fn(1, n, |_, j| cx[j]).mul(&jump);
                    for j in 0..r {
                        m[(i, j)] += cb[(0, j)];
                    }
                    for (l, &src) in hold_src.iter().enumerate() {
                        m[(i, src)] += ds[p + l];
                    }
                    SeqRow::Sampler { cx, du: ds[..p].to_vec() }
                }
                NodeKind::Sampler { input } => {
                    m[(i, seq_of[input])] += 1.0;
                    SeqRow::Linear
                }
                NodeKind::Digital { b, a, input } => {
                    m[(i, seq_of[input])] += b[0];
                    SeqRow::Digital { b: b.clone(), a: a.clone(), input: seq_of[input] }
                }
                NodeKind::Delay { steps: 0, input } => {
                    m[(i, seq_of[input])] += 1.0;
                    SeqRow::Linear
                }
                NodeKind::Delay { steps, input } => {
                    SeqRow::Delay { steps: *steps, input: seq_of[input] }
                }
                NodeKind::Sum { terms } => {
                    for &(tid, c) in terms {
                        m[(i, seq_of[&tid])] += c;
                    }
                    SeqRow::Linear
                }
                _ => unreachable!("only samplers, digital blocks, delays and sums are sequences"),
            };
            rows.push(row);
        }
        let i_minus_m = Dense::from_fn(r, r, |i, j| f64::from(u8::from(i == j)) - m[(i, j)]);
        let lu = Lu::new(&i_minus_m).map_err(|s| SimError::AlgebraicLoop {
            signal: name(seqs[s.column]),
            part: "sampled",
        })?;

        // Outputs.
        let mut outputs = Vec::with_capacity(net.outputs.len());
        for &o in &net.outputs {
            if kind(o) == Kind::Sequence {
                outputs.push(Readout::Sequence(seq_of[&o]));
            } else {
                let (cx, ds) = readout(o);
                check_impulse(o, &ds)?;
                outputs.push(Readout::Continuous {
                    cx,
                    du: ds[..p].to_vec(),
                    dh: ds[p..p + q].to_vec(),
                });
            }
        }

        // The fine step, exactly.
        let h = t / substeps as f64;
        let size = n + 2 * p + q;
        let aug = Mat::from_fn(size, size, |i, j| {
            if i < n && j < n {
                a[(i, j)] * h
            } else if i < n && j < n + p + q {
                bsrc[(i, j - n)] * h
            } else if (n..n + p).contains(&i) && j == i + p + q {
                1.0
            } else {
                0.0
            }
        });
        let e = Dense::from_faer(&expm(&aug)?);
        let block = |c0_: usize, c1: usize| Dense::from_fn(n, c1 - c0_, |i, j| e[(i, c0_ + j)]);
        Ok(Plan {
            period: t,
            substeps,
            n,
            input_names,
            rows,
            lu,
            jump,
            hold_src,
            phi: block(0, n),
            gamma_u0: block(n, n + p),
            gamma_h: block(n + p, n + p + q),
            gamma_u1: block(n + p + q, size),
            outputs,
        })
    }

    /// Whether any continuous state is driven directly by an external input
    /// (so that the fine grid matters for the samples).
    pub(crate) fn inputs_drive_states(&self) -> bool {
        self.gamma_u0.max_abs() > 0.0
    }

    /// Runs from rest for the instants `k = 0..=steps`, with the fine-grid
    /// trace of the continuous outputs when `trace` is set.
    pub(crate) fn run(
        &self,
        inputs: &[InputSignal],
        steps: usize,
        trace: bool,
    ) -> Result<RunOut, SimError> {
        let p = self.input_names.len();
        if inputs.len() < p {
            return Err(SimError::MissingInput { input: self.input_names[inputs.len()].clone() });
        }
        let eval = |t: f64| -> Result<Vec<f64>, SimError> {
            inputs[..p]
                .iter()
                .zip(&self.input_names)
                .map(|(s, nm)| {
                    let v = s.eval(t);
                    if v.is_finite() {
                        Ok(v)
                    } else {
                        Err(SimError::NotFinite { input: nm.clone(), t })
                    }
                })
                .collect()
        };
        let (n, t, r) = (self.n, self.period, self.rows.len());
        let h = t / self.substeps as f64;
        let mut x = vec![0.0; n];
        let mut dstate: Vec<Vec<f64>> = self
            .rows
            .iter()
            .map(|row| match row {
                SeqRow::Digital { a, .. } => vec![0.0; a.len() - 1],
                _ => Vec::new(),
            })
            .collect();
        let mut history: Vec<Vec<f64>> = vec![Vec::new(); r];
        let mut samples = vec![Vec::with_capacity(steps + 1); self.outputs.len()];
        let mut trace_t = Vec::new();
        let mut traces: Vec<Option<Vec<f64>>> = self
            .outputs
            .iter()
            .map(|o| match o {
                Readout::Continuous { .. } if trace => Some(Vec::new()),
                _ => None,
            })
            .collect();
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let read = |o: &Readout, x: &[f64], u: &[f64], hv: &[f64], w: &[f64]| match o {
            Readout::Sequence(i) => w[*i],
            Readout::Continuous { cx, du, dh } => dot(cx, x) + dot(du, u) + dot(dh, hv),
        };

        for k in 0..=steps {
            let tk = k as f64 * t;
            let uk = eval(tk)?;
            let mut c = vec![0.0; r];
            for (i, row) in self.rows.iter().enumerate() {
                c[i] = match row {
                    SeqRow::Sampler { cx, du } => dot(cx, &x) + dot(du, &uk),
                    SeqRow::Digital { .. } => dstate[i].first().copied().unwrap_or(0.0),
                    SeqRow::Delay { steps: d, input } => {
                        if k >= *d {
                            history[*input][k - d]
                        } else {
                            0.0
                        }
                    }
                    SeqRow::Linear => 0.0,
                };
            }
            let w = self.lu.solve(&c);
            self.jump.mul_vec_add(&w, &mut x);
            let hv: Vec<f64> = self.hold_src.iter().map(|&s| w[s]).collect();
            for (i, row) in self.rows.iter().enumerate() {
                if let SeqRow::Digital { b, a, input } = row {
                    let (uin, out) = (w[*input], w[i]);
                    let s = &mut dstate[i];
                    let order = s.len();
                    for j in 1..order {
                        s[j - 1] = b[j] * uin - a[j] * out + s[j];
                    }
                    if order > 0 {
                        s[order - 1] = b[order] * uin - a[order] * out;
                    }
                }
            }
            for (i, v) in w.iter().enumerate() {
                history[i].push(*v);
            }
            for (o, out) in self.outputs.iter().zip(samples.iter_mut()) {
                out.push(read(o, &x, &uk, &hv, &w));
            }
            if trace {
                trace_t.push(tk);
                for (o, tr) in self.outputs.iter().zip(traces.iter_mut()) {
                    if let Some(tr) = tr {
                        tr.push(read(o, &x, &uk, &hv, &w));
                    }
                }
            }
            if k == steps {
                break;
            }
            let mut u0 = uk;
            for j in 0..self.substeps {
                let t1 = if j + 1 == self.substeps {
                    (k + 1) as f64 * t
                } else {
                    tk + (j + 1) as f64 * h
                };
                let u1 = eval(t1)?;
                let du: Vec<f64> = u1.iter().zip(&u0).map(|(a, b)| a - b).collect();
                let mut next = self.phi.mul_vec(&x);
                self.gamma_u0.mul_vec_add(&u0, &mut next);
                self.gamma_h.mul_vec_add(&hv, &mut next);
                self.gamma_u1.mul_vec_add(&du, &mut next);
                x = next;
                if trace && j + 1 < self.substeps {
                    trace_t.push(t1);
                    for (o, tr) in self.outputs.iter().zip(traces.iter_mut()) {
                        if let Some(tr) = tr {
                            tr.push(read(o, &x, &u1, &hv, &w));
                        }
                    }
                }
                u0 = u1;
            }
        }
        Ok(RunOut { samples, trace_t, trace: traces })
    }
}

/// The kind of node `id`, memoized in `kinds`; `on_path` marks the
/// junctions being resolved, to find loops of junctions.
fn kind_of(
    net: &Net,
    id: NodeId,
    kinds: &mut Vec<Option<Kind>>,
    on_path: &mut Vec<bool>,
) -> Result<Kind, SimError> {
    if let Some(k) = kinds[id] {
        return Ok(k);
    }
    let k = match &net.nodes[id].kind {
        NodeKind::Input { .. } | NodeKind::Continuous { .. } | NodeKind::Hold { .. } => {
            Kind::Continuous
        }
        NodeKind::Sampler { .. } | NodeKind::Digital { .. } | NodeKind::Delay { .. } => {
            Kind::Sequence
        }
        NodeKind::Sum { terms } => {
            if on_path[id] {
                return Err(SimError::SumLoop { signal: net.nodes[id].name.clone() });
            }
            on_path[id] = true;
            let (mut seq, mut cont) = (false, false);
            for &(tid, _) in terms {
                match kind_of(net, tid, kinds, on_path)? {
                    Kind::Sequence => seq = true,
                    Kind::Continuous => cont = true,
                    Kind::Mixed => {
                        seq = true;
                        cont = true;
                    }
                }
            }
            on_path[id] = false;
            match (seq, cont) {
                (true, true) => Kind::Mixed,
                (true, false) => Kind::Sequence,
                // An empty sum is the zero signal, continuous.
                _ => Kind::Continuous,
            }
        }
    };
    kinds[id] = Some(k);
    Ok(k)
}

/// The expression of a continuous-valued node in the primitives; sequences
/// and primitives are unit vectors, sums are resolved recursively (they have
/// no loops once the kinds are known).
fn expr_of(
    net: &Net,
    id: NodeId,
    width: usize,
    prim: &dyn Fn(NodeId) -> Option<usize>,
    exprs: &mut Vec<Option<Vec<f64>>>,
) -> Vec<f64> {
    if let Some(e) = &exprs[id] {
        return e.clone();
    }
    let e = if let Some(i) = prim(id) {
        let mut e = vec![0.0; width];
        e[i] = 1.0;
        e
    } else {
        let mut e = vec![0.0; width];
        for (tid, c) in net.operands(id) {
            let te = expr_of(net, tid, width, prim, exprs);
            for (a, b) in e.iter_mut().zip(te) {
                *a += c * b;
            }
        }
        e
    };
    exprs[id] = Some(e.clone());
    e
}
