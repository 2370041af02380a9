//! Independent numerical check of the normal form of Theorem Th:KAMUWV (Patrick, Roberts &
//! Wulff), following the Remark after its proof: periods of the SO(2)-reduced motion of the
//! true Hamiltonian eq. (HamToBeNormaled), integrated numerically, against the periods
//! predicted by the truncated normal forms `H^nf_{2i}` of eq. (nfs) at the same energy and
//! momentum, as in Table nf-ok-table.
//!
//! ```
//! use kamnf_periodcheck::nf_period::NfNumeric;
//! use kamnf_periodcheck::table::{compute, Config};
//! // the paper's data in f64: f1 = sqrt(5)/2, f2 = 1, mu = 1/2, q0 = (0.5, 1), p0 = (-0.75, 0)
//! let cfg = Config::<f64>::paper();
//! let nf = kamnf_birkhoff::invariant_route::consolidate::symbolic_fast(4).unwrap();
//! let num = NfNumeric::from_symbolic(&nf.h, cfg.f1, cfg.f2, cfg.mu).unwrap();
//! let t = compute(&cfg, &num, |_, _| {}).unwrap();
//! // the normal form H^nf_8 predicts the period with an error falling as eps^8
//! assert!((t.rows[0].r[2].unwrap() - 8.0).abs() < 0.1);
//! ```

// Comparisons are written `!(a < b)` on purpose: they are false for NaN, so a NaN input is
// refused rather than let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Columns are indexed in parallel arrays (printed, computed, orders).
#![allow(clippy::needless_range_loop)]

pub mod error;
pub mod hamiltonian;
pub mod input;
pub mod integrator;
pub mod mp;

pub use error::Error;
pub use kamnf_poly::{Real, DD};
pub use mp::Mp;
pub use working::Working;
pub mod nf_period;
pub mod paper;
pub mod plot;
pub mod reduced;
pub mod table;
pub mod working;
