//! The integration tests of `zplane-sym`, one module per file, built
//! as one test binary (one link instead of one per file).

mod algnum;
mod calgnum;
mod examples;
mod laws;
mod regions;
mod roots;
