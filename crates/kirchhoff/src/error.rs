//! The one error type of this crate. The messages are the command line's: callers print
//! them as they are.

/// What can go wrong in the Kirchhoff model.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// Vehicle parameters, an equilibrium or a run outside the model's domain.
    #[error("{0}")]
    Invalid(String),
    /// Newton's method for an equilibrium failed.
    #[error("{0}")]
    Newton(&'static str),
    /// A simulation failed.
    #[error("{0}")]
    Simulation(String),
    /// The symbolic normal form or its twist determinants could not be built.
    #[error("the twist determinants: {0}")]
    Twist(String),
}

/// For callers that carry messages (the command line): the message.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}
