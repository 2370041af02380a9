//! The Kirchhoff model of a neutrally buoyant axisymmetric underwater vehicle, Section
//! "Application to the Kirchhoff model" (sec:appl) and Section "Numerics" (sec:numerics) of
//! Patrick, Roberts & Wulff.
//!
//! * [`body`]: the unreduced model in body variables, eq. (HamUWV) and eq. (Kirchhoff), and the
//!   chart to the reduced coordinates: the second route to eq. (HamRed);
//! * [`paper`]: the identities of the proof of Prop. prop:SO2Rred, evaluated (kamnf-paper
//!   compares them with the print);
//! * [`params`]: the physical parameters, eq. (param), and F_p, F_q, F_l of eq. (Fdef);
//! * [`spectrum`]: the eigenvalues of eq. (redevals), C1, C2 and the critical P_e;
//! * [`classify`]: Theorem th:KirStabCond and Theorem Th:KAMUWV (twist at the vehicle);
//! * [`dual`]: forward-mode derivatives, so every vector field is the exact gradient of the
//!   transcribed Hamiltonian;
//! * [`hamiltonian`]: the reduced Hamiltonian eq. (HamRed) and its splitting H0 + H1 + H2 + H3;
//! * [`dissipation`]: the dissipation vector field R of eq. (dvf2) (and, as an option, the
//!   field of eq. (dvf1)) and their exact flows;
//! * [`splitting`]: the exact flows of H0..H3 and the second-order composition of
//!   Section "Splitting method" (sec:splitting);
//! * [`equilibria`]: Newton's method for the persisting equilibria and their spectrum;
//! * [`experiments`]: the runs behind Figures numeric-stabustab and numeric-transition (drawn
//!   by `kamnf simulate` with `kamnf-plot`).
//!
//! ```
//! use kamnf_kirchhoff::classify::{region, Region};
//! use kamnf_kirchhoff::spectrum::Equilibrium;
//! use kamnf_kirchhoff::Vehicle;
//! // eq. (numparams): C1 = 1 and C2 = 4, so P_e = 1.5 lies in the gap, P_e = 0.5 in the EM region
//! let gap = Equilibrium::new(Vehicle::numparams(), 6.0, 1.5).unwrap();
//! assert_eq!(region(&gap), Region::Gap);
//! let em = Equilibrium::new(Vehicle::numparams(), 6.0, 0.5).unwrap();
//! assert_eq!(region(&em), Region::Em);
//! ```

pub mod body;
pub mod classify;
pub mod dissipation;
pub mod dual;
pub mod equilibria;
pub mod error;
pub mod experiments;
pub mod hamiltonian;
pub mod paper;
pub mod params;
pub mod spectrum;
pub mod splitting;

pub use error::Error;
pub use params::Vehicle;
