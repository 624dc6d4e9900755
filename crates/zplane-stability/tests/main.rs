//! The integration tests of `zplane-stability`, one module per file, built
//! as one test binary (one link instead of one per file).

mod corpus;
mod cross_validation;
mod problems_4_9;
mod regions;
mod routh_special;
mod snapshots_tables;
mod textbook;
