//! Exact normal forms of 2-degree-of-freedom Hamiltonians at an elliptic equilibrium.
//!
//! The pipeline of the proof of Theorem Th:KAMUWV (Patrick, Roberts & Wulff), one module a
//! step:
//! 1. [`hamiltonian`]: eq. (HamToBeNormaled), Taylor-expanded exactly;
//! 2. [`linear`]: the linear normal form and its symplectic multiplier;
//! 3. [`invariants`]: the SO(2) invariants, relation (35) and bracket (33);
//! 4. [`homological`] and [`lie_series`]: Lie-series normalisation in the invariants;
//! 5. [`complex_birkhoff`]: an independent complex Birkhoff normal form, for any
//!    non-resonant 2-DOF polynomial Hamiltonian;
//! 6. [`normal_form`]: the whole, symbolic in (f1, f2, mu) or at a point, and its evaluation.
//!
//! For a researcher's own Hamiltonian (any polynomial in canonical (q1, p1, q2, p2) with a
//! diagonal quadratic part): [`user_hamiltonian`] reads and validates it and runs
//! [`complex_birkhoff`]; [`lie_certificate`] re-applies the generating functions by an
//! independent Lie transform; [`arnold`] gives the twist determinants and the verdict.
//!
//! ```
//! use kamnf_birkhoff::normal_form::symbolic;
//! let nf = symbolic(2).unwrap();
//! // H4 = 8(f1+f2)^3 (A20 w1^2 + ...): three terms in w1, w2
//! assert_eq!(nf.h[2].len(), 3);
//! ```

pub mod arnold;
pub mod checks;
pub mod complex_birkhoff;
pub mod consolidate;
pub mod hamiltonian;
pub mod homological;
pub mod invariants;
pub mod lie_certificate;
pub mod lie_series;
pub mod linear;
pub mod normal_form;
pub mod paper;
pub mod reversible;
pub mod scalar;
pub mod user_hamiltonian;

pub use normal_form::{normal_form, symbolic, NormalForm};
pub use scalar::{Params, Scalar};
