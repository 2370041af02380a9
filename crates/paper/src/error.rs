//! The one error type of this crate.

/// Why a comparison with the paper or a check of its proof could not be made (a check that
/// runs and fails is an outcome, not an error).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Exact arithmetic, or parsing a transcribed formula.
    #[error(transparent)]
    Poly(#[from] kamnf_poly::Error),
    /// A computation of another crate that reports its failure as text (the period table,
    /// the twist proof).
    #[error("{0}")]
    Computation(String),
    /// The printed table can only be compared with a table of the paper's data.
    #[error("the comparison needs the paper's eps list and orders 4, 6, 8")]
    NotThePapersTable,
    /// A check was run before the check that derives what it needs.
    #[error("the check '{check}' needs {needs}, which an earlier check derives")]
    Missing {
        check: &'static str,
        needs: &'static str,
    },
}
