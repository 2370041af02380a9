//! The seed paper of kamnf — Patrick, Roberts & Wulff, the KAM stability of an underwater
//! vehicle (parameters f1, f2, mu) — as one application of the engine.
//!
//! Here, and nowhere else, is what the paper *prints*; the engine crates compute and quote
//! nothing. The transcriptions are inputs for comparisons, never results.
//!
//! * [`normal_form`]: the printed H4, H6, H8 (and A_ij, D4..D8, the linearisation), how they
//!   are read, and their errata against the engine;
//! * [`period_table`]: Table nf-ok-table as printed, and its errata against the recomputed
//!   table;
//! * [`kirchhoff`]: the printed statement of Prop. prop:SO2Rred, and its erratum;
//! * [`errata`]: the one [`Erratum`] type and [`errata::collect`], every erratum in the
//!   paper's order;
//! * [`checks`]: the paper's KAM argument re-derived, as a list of checks (`kamnf report`
//!   runs and formats them).

pub mod checks;
pub mod errata;
pub mod error;
pub mod kirchhoff;
pub mod normal_form;
pub mod numerics;
pub mod period_table;

pub use errata::Erratum;
pub use error::Error;
