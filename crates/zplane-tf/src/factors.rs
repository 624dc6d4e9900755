//! The real factors the forms print: root groups (real roots, conjugate
//! pairs, roots at the origin) by `zplane-poly`'s one clustering rule.

/// The clustering rule's groups of `zplane-poly` (real roots, conjugate
/// pairs, lone complex roots), under the names the forms use.
pub(crate) use zplane_poly::roots::{RootGroup as Group, group_conjugates as group};
