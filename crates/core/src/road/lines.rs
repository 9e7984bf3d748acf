//! The lines of a harmonic road: where harmonic i sits (ν_i = i/L) and whether a line is
//! above the lowest wavenumber. The synthesis draws its road on these lines and the
//! parameter vocabulary checks a road's floor against them; a leaf module, so that checking
//! a parameter set does not depend on the synthesis (nor the synthesis on the vocabulary
//! through it).

/// ν_i = i/L, cycles/m, as every part of the synthesis computes it (the spacing 1/L rounded
/// once, then multiplied), so that the floor test of [`is_above_floor`] sees the same number
/// in the synthesis and in `Parameters::validate`.
pub fn harmonic_wavenumber(i: usize, length: f64) -> f64 {
    i as f64 * (1.0 / length)
}

/// Whether a harmonic line `nu` lies at or above the lowest wavenumber `floor`. A line that
/// equals the floor in exact arithmetic may round to a few ulps below it (3·(1/300) is not
/// 0.01): 1e-12 relative keeps it, since the user who writes 0.01 means that line.
pub fn is_above_floor(nu: f64, floor: f64) -> bool {
    nu >= floor * (1.0 - 1e-12)
}
