//! The integration tests of `zplane-tf`, one module per file, built
//! as one test binary (one link instead of one per file).

mod analysis_freq_fast;
mod analysis_golden;
mod analysis_invz_sym;
mod analysis_props;
mod analysis_reference;
mod analysis_step_kernel;
mod c2d_difference;
mod c2d_edges;
mod c2d_high_order;
mod c2d_properties;
mod c2d_reference;
mod c2d_symbolic;
mod c2d_textbook;
mod consts_numeric;
mod errors;
mod golden;
mod invz_complex_sympy;
mod invz_extreme_poles;
mod invz_render;
mod margins_peers;
mod margins_props;
mod ode_props;
mod period;
mod problem_4_9_3;
mod problems_4_9;
mod properties;
mod snapshots;
mod symbolic;
mod ztrans_sympy;
