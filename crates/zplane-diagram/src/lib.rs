//! Sampled block diagrams: a diagram model of inputs, continuous blocks,
//! samplers, holds, digital blocks, delays, sums and outputs; reduction by
//! the starred-transform algebra to a symbolic result in starred atoms
//! (`G(z)`, `GH(z)`, `RG(z)`), its numeric evaluation with concrete blocks,
//! and a hybrid time simulation that checks the reduction at the sampling
//! instants.
