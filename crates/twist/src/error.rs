//! The one error type of the twist crate: what can go wrong building a proof, and why a
//! stored proof fails to check. Callers match on the kind; the message is for people.

/// Every failure at the crate's public boundary.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// An order outside [`crate::prove::MIN_ORDER`]..=[`crate::prove::MAX_ORDER`]; `why`
    /// says what the order lacks or exceeds.
    #[error("order {order}: {why}")]
    Order { order: u32, why: String },
    /// The normal form or the polynomial arithmetic under the proof failed.
    #[error(transparent)]
    Poly(#[from] kamnf_poly::Error),
    /// A computed object lacks a property the argument needs (then no proof is built).
    #[error("{0}")]
    Unexpected(String),
    /// A piece of evidence or a link does not check; the message says which identity fails.
    #[error("{0}")]
    Evidence(String),
    /// The conclusion does not follow from the claims it cites; the message names the claim.
    #[error("conclusion: {0}")]
    Conclusion(String),
    /// Bytes that are not a proof object (not JSON, or not of the proof's schema).
    #[error("not a proof: {0}")]
    NotAProof(String),
}

/// Shorthand for results of this crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;
