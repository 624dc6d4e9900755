//! The controllers and closed loops of the exam, written once for any
//! coefficient field: exact rationals for the numbers (so a plant and a
//! model with equal numbers cancel exactly) and symbolic rational functions
//! in `A_1, B_1, K` (and `Â_1, B̂_1`) for the analytic forms.
//!
//! The plant is `N = B1/(z - A1)`; the controllers are designed from a model
//! `N̂` (equal to `N` in problems 1–5, built with `R̂_p = 4 R_p` in problem 6):
//! * `C_LP = G_dr/(N̂ (1 - G_dr))` with `G_dr = K/(z - (1 - K))` (exam (1.5));
//! * `C_db` the same with `G_dr = z^-1` (exam (2.3));
//! * `CFF = z^-1 N̂^-1` (exam (4.4)).
//!
//! Tracking is `I/I* = (CFF + C) N/(1 + C N)`, disturbance rejection
//! `I/e_dis = N/(1 + C N)` (exam (5.1)).

use zplane_poly::FieldCoeff;
use zplane_tf::{Sign, Tf, TfError, Z, direct_design, feedforward_inverse, first_order_loop};

/// Every controller and loop of the exam for one plant and one model.
pub(crate) struct LoopSet<C> {
    /// The desired first-order loop of problem 1.
    pub g_dr_pi: Tf<Z, C>,
    /// The deadbeat loop `z^-1` of problem 2.
    pub g_dr_db: Tf<Z, C>,
    pub c_pi: Tf<Z, C>,
    pub c_db: Tf<Z, C>,
    pub cff: Tf<Z, C>,
    pub cff_delay: usize,
    /// `C_LP N/(1 + C_LP N)`.
    pub track_pi: Tf<Z, C>,
    /// `C_db N/(1 + C_db N)`.
    pub track_db: Tf<Z, C>,
    /// `(CFF + C_LP) N/(1 + C_LP N)`.
    pub track_picff: Tf<Z, C>,
    /// `N/(1 + C_db N)`.
    pub dist_db: Tf<Z, C>,
    /// `N/(1 + C_LP N)` (CFF does not act on the disturbance).
    pub dist_pi: Tf<Z, C>,
}

/// Builds every controller and loop; `k` is `K = 1 - e^{-BW T}`.
pub(crate) fn loop_set<C: FieldCoeff>(
    plant: &Tf<Z, C>,
    model: &Tf<Z, C>,
    k: C,
) -> Result<LoopSet<C>, TfError> {
    let dom = plant.domain().clone();
    let one = Tf::one(dom.clone());
    let g_dr_pi = first_order_loop(k, dom.clone());
    let g_dr_db = Tf::var(dom).try_inv()?;
    let c_pi = direct_design(model, &g_dr_pi)?;
    let c_db = direct_design(model, &g_dr_db)?;
    let (cff, cff_delay) = feedforward_inverse(model)?;
    let l_pi = c_pi.try_mul(plant)?;
    let l_db = c_db.try_mul(plant)?;
    let track_pi = l_pi.feedback(&one, Sign::Negative)?;
    let track_db = l_db.feedback(&one, Sign::Negative)?;
    let track_picff = cff.try_add(&c_pi)?.try_mul(plant)?.try_div(&one.try_add(&l_pi)?)?;
    let dist_db = plant.feedback(&c_db, Sign::Negative)?;
    let dist_pi = plant.feedback(&c_pi, Sign::Negative)?;
    Ok(LoopSet {
        g_dr_pi,
        g_dr_db,
        c_pi,
        c_db,
        cff,
        cff_delay,
        track_pi,
        track_db,
        track_picff,
        dist_db,
        dist_pi,
    })
}
