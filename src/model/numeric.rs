//! Small numerical helpers shared by the models and their tests.

/// Relative difference |value / reference - 1| (for quantities that span orders of magnitude;
/// `reference` must not be zero).
pub fn rel_error(value: f64, reference: f64) -> f64 {
    (value / reference - 1.0).abs()
}

/// Whether `a` and `b` hold the same values to the bit (same length, and NaN equal to itself
/// only with the same payload): what a cache of results keyed on numbers must compare. No early
/// exit: the differences of all entries are or-ed together, which vectorizes.
pub fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .fold(0, |d, (x, y)| d | (x.to_bits() ^ y.to_bits()))
            == 0
}
