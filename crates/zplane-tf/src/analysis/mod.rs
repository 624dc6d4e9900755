//! Responses and analysis of discrete systems: the inverse Z-transform in
//! closed form, time responses and step figures of merit, steady-state error,
//! frequency response and margins, and the root locus.
//!
//! ```
//! use zplane_tf::{analysis::invz::{inverse_z, step_transform}, Tf, Z};
//! use zplane_poly::Q;
//! let g = Tf::<Z, Q>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
//! assert_eq!(inverse_z(&step_transform(&g)?)?.to_string(), "y(k) = 1 - 0.9^k");
//! # Ok::<(), zplane_tf::TfError>(())
//! ```

mod axis;
mod display;
pub mod freq;
mod freq_fast;
pub mod invz;
pub mod invz_sym;
mod num;
pub mod response;
pub mod rlocus;
mod rlocus_alg;
pub mod steady;

pub use freq::{
    Bode, FreqEval, MarginOptions, Margins, bandwidth, bandwidth_half_power, bode, freq_response,
    freq_response_uniform, log_grid, margins,
};
pub use invz::{InverseZ, InvzTerm, inverse_z, power_series};
pub use invz_sym::{SymInverseZ, SymInvzTerm, inverse_z_sym, inverse_z_sym_with};
pub use num::{Num, sig_format};
pub use response::{
    Filter, StepInfo, StepInfoOptions, impulse, lsim, ramp, step, step_info, step_info_of,
};
pub use rlocus::{
    BreakKind, BreakPoint, LocusPoint, RootLocus, Trace, TraceOptions, root_locus, trace,
};
pub use steady::{FinalValue, Limit, SteadyState, final_value, steady_state_error};
