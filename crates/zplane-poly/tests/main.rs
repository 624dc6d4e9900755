//! The integration tests of `zplane-poly`, one module per file, built
//! as one test binary (one link instead of one per file).

mod companion;
mod convert;
mod display;
mod expr;
mod expr_deep;
mod factor;
mod laws;
mod pfrac;
mod product;
mod realroots;
mod roots;
mod roots_clusters;
mod roots_hostile;
mod roots_scale;
