//! The integrator's view of a working precision: [`kamnf_poly::Real`] (moved to poly, where
//! the expression and normal-form code shares it) plus the constants the Gragg–Bulirsch–Stoer
//! integrator tunes to the precision.

use kamnf_poly::{Real, DD};

/// A [`Real`] the integrator runs in: `f64` or [`DD`].
pub trait Working: Real {
    /// Number of extrapolation stages the integrator uses (order `2 * STAGES`).
    const GBS_STAGES: usize;
    /// The integrator's relative step tolerance: as small as rounding noise in the error
    /// estimate allows (chosen by the convergence study in the crate README).
    const GBS_RTOL: f64;
}

impl Working for f64 {
    const GBS_STAGES: usize = 6;
    const GBS_RTOL: f64 = 5e-14;
}

impl Working for DD {
    const GBS_STAGES: usize = 13;
    const GBS_RTOL: f64 = 1e-29;
}
