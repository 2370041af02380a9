//! The one error type of this crate. The messages are the command line's: callers print
//! them as they are.

/// What can go wrong in a period check.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// An input number that does not read (see [`crate::input::eval`]).
    #[error("not a number or expression: {0} (allowed: numbers, + - * / ^, sqrt(), parentheses)")]
    Syntax(kamnf_poly::Error),
    /// A name in an input number: none are defined.
    #[error("'{0}' is not a number (allowed: numbers, + - * / ^, sqrt(), parentheses)")]
    UnknownName(String),
    /// A function other than `sqrt` in an input number.
    #[error("unknown function '{0}' (only sqrt(...) is defined)")]
    UnknownFunction(String),
    /// `sqrt` without its argument in parentheses.
    #[error("{0} needs parentheses: {0}(...)")]
    FunctionWithoutParentheses(String),
    #[error("division by zero")]
    DivisionByZero,
    #[error("sqrt of a negative number")]
    NegativeSqrt,
    /// A literal or a value outside the range of the working precision.
    #[error("'{0}' is not a finite number")]
    NotFinite(String),
    /// Parameters, or an initial point, outside the domain of the model.
    #[error("{0}")]
    Domain(String),
    /// The integration of the reduced motion failed.
    #[error("{0}")]
    Integration(String),
    /// The normal form cannot predict a period here.
    #[error("{0}")]
    NormalForm(String),
    /// A failure at one eps of a table.
    #[error("eps = {eps}: {source}")]
    AtEps { eps: f64, source: Box<Error> },
}

impl From<kamnf_poly::Error> for Error {
    fn from(e: kamnf_poly::Error) -> Self {
        Error::Syntax(e)
    }
}

/// For callers that still carry messages (the paper's comparison): the message.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}
