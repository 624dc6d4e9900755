//! The integration tests of `zplane-motor`, one module per file, built
//! as one test binary (one link instead of one per file).

mod exam_consistency;
mod exam_golden;
mod exam_snapshots;
mod project;
mod project_snapshots;
mod report;
