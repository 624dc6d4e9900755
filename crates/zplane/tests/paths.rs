//! The facade reaches each item a new user looks for under a short path: in
//! the prelude and under the crate modules. This is a compile-time check (a
//! removed or renamed re-export fails to build); `.ci/check-docs` checks the
//! same items appear as pages of `cargo doc -p zplane --no-deps`.

use zplane::poly::{Poly, Q};
use zplane::tf::{S, Tf, Z};

#[test]
fn every_named_item_is_reachable_from_the_facade() {
    // Functions, by path, coerced to pointers at one instantiation each.
    let _: fn(&Tf<S, f64>, f64, &zplane::tf::C2dOptions) -> _ = zplane::tf::c2d;
    let _: fn(&Tf<S, f64>, f64, &zplane::prelude::C2dOptions) -> _ = zplane::prelude::c2d;
    let _: fn(&Tf<Z, f64>, &zplane::tf::C2dOptions) -> _ = zplane::prelude::d2c;
    let _: fn(&Tf<Z, Q>) -> _ = zplane::tf::analysis::root_locus::<Q>;
    let _: fn(&Tf<Z, Q>) -> _ = zplane::prelude::root_locus::<Q>;
    let _: fn(&Tf<Z, f64>, zplane::tf::analysis::MarginOptions) -> _ =
        zplane::tf::analysis::margins::<Z, f64>;
    let _: fn(&Tf<Z, f64>, zplane::prelude::MarginOptions) -> _ =
        zplane::prelude::margins::<Z, f64>;
    let _: fn(&Tf<Z, f64>, zplane::prelude::StepInfoOptions) -> _ =
        zplane::tf::analysis::step_info::<f64>;
    let _: fn(&Tf<Z, f64>, zplane::prelude::StepInfoOptions) -> _ =
        zplane::prelude::step_info::<f64>;
    let _: fn(&Tf<Z, f64>, usize) -> _ = zplane::prelude::step::<f64>;
    let _: fn(&Tf<Z, Q>) -> _ = zplane::prelude::inverse_z::<Q>;
    let _: fn(&Poly<Q>) -> _ = zplane::prelude::jury::<Q>;
    let _: fn(&Poly<Q>) -> _ = zplane::stability::jury::<Q>;
    let _: fn(&Poly<Q>) -> _ = zplane::prelude::raible::<Q>;
    let _: fn(&Poly<Q>) -> _ = zplane::prelude::routh::<Q>;
    let _: fn(&str) -> _ = zplane::prelude::q;
    let _: fn(&str) -> _ = zplane::poly::q;
    // Types: naming them is the check.
    let _: Option<zplane::diagram::Diagram> = None;
    let _: Option<zplane::prelude::Diagram> = None;
    let _: Option<zplane::stability::JuryTable<Q>> = None;
    let _: Option<zplane::prelude::JuryTable<Q>> = None;
    let _: Option<zplane::prelude::RootLocus<Q>> = None;
    let _: Option<zplane::prelude::Margins> = None;
    let _: Option<zplane::prelude::StepInfo> = None;
    let _: Option<zplane::Error> = None;
}
