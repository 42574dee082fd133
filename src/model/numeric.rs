//! Small numerical helpers shared by the models and their tests.

/// Relative difference |value / reference - 1| (for quantities that span orders of magnitude;
/// `reference` must not be zero).
pub fn rel_error(value: f64, reference: f64) -> f64 {
    (value / reference - 1.0).abs()
}
