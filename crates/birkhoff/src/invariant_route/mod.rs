//! The paper's route to the normal form of eq. (HamToBeNormaled) (Patrick, Roberts & Wulff,
//! proof of Theorem Th:KAMUWV), symbolic in (f1, f2, mu): a route specialised to that
//! Hamiltonian's SO(2) symmetry, kept beside the general engine because it is what the paper
//! does and it is much faster there.
//!
//! 1. [`hamiltonian`]: eq. (HamToBeNormaled), Taylor-expanded exactly;
//! 2. [`linear`]: the linear normal form and its symplectic multiplier;
//! 3. [`invariants`]: the SO(2) invariants, relation (35) and bracket (33);
//! 4. [`homological`], [`lie_series`] and [`reversible`]: Lie-series normalisation in the
//!    invariants;
//! 5. [`consolidate`]: the same over integers with the parameters folded in (the fast route);
//! 6. [`route`]: the whole, symbolic or at a point, and the second route through the general
//!    engine; [`checks`]: the exact identities of steps 2 and 3.
pub mod checks;
pub mod consolidate;
pub mod hamiltonian;
pub mod homological;
pub mod invariants;
pub mod lie_series;
pub mod linear;
pub mod reversible;
pub mod route;
pub mod scalar;
