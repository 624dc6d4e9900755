//! Shared helpers of the cross-crate tests.

/// Whether `a` and `b` agree to the relative tolerance `rel` (absolute near
/// zero: `|a - b| <= rel * max(1, |b|)`), the golden file's convention.
///
/// ```
/// assert!(zplane_tests::close(0.9795831523, 0.979583152, 1e-6));
/// assert!(!zplane_tests::close(0.1, 0.979583, 1e-6));
/// ```
#[must_use]
pub fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1.0)
}
