//! Independent numerical check of the normal form of Theorem Th:KAMUWV (Patrick, Roberts &
//! Wulff), following the Remark after its proof: periods of the SO(2)-reduced motion of the
//! true Hamiltonian eq. (HamToBeNormaled), integrated numerically, against the periods
//! predicted by the truncated normal forms `H^nf_{2i}` of eq. (nfs) at the same energy and
//! momentum, as in Table nf-ok-table.

// Comparisons are written `!(a < b)` on purpose: they are false for NaN, so a NaN input is
// refused rather than let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Columns are indexed in parallel arrays (printed, computed, orders).
#![allow(clippy::needless_range_loop)]

pub mod dd;
pub mod expr;
pub mod float;
pub mod hamiltonian;
pub mod integrator;

pub use dd::DD;
pub use float::Real;
pub mod nf_period;
pub mod paper;
pub mod plot;
pub mod reduced;
pub mod table;
