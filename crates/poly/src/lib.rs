//! Exact polynomial algebra for kamnf.
//!
//! - [`Ring`]: the coefficient rings — [`Int`] (Z), [`Rat`] (Q), [`Gauss`] (Q(i)), [`Param`]
//!   (polynomials in named parameters with designated denominators), `f64` and [`C64`];
//! - [`MPoly`]: sparse multivariate polynomials over any of them;
//! - [`series`]: truncated power series in one variable;
//! - [`upoly`] and [`sturm`]: univariate algebra over Q (gcd with Bézout cofactors,
//!   resultants, square-free parts, Sturm sequences and real-root counts).
//!
//! ```
//! use kamnf_poly::{MPoly, Rat, Vars};
//! let v = Vars::new(&["x", "y", "z", "t"]).unwrap();
//! let f = (0..4).fold(MPoly::<Rat>::one(&v), |acc, i| acc + MPoly::var(&v, i)).pow(3);
//! let g = &f * &(&f + &MPoly::one(&v));
//! assert_eq!(g.len(), 210);
//! assert_eq!(g.eval(&vec![Rat::from(1); 4]).unwrap(), Rat::from(125 * 126));
//! ```

mod ops;

pub mod float;
pub mod gauss;
pub mod int;
pub mod mpoly;
pub mod param;
pub mod parse;
pub mod rat;
pub mod ring;
pub mod series;
pub mod sturm;
pub mod upoly;

pub use float::C64;
pub use gauss::Gauss;
pub use int::Int;
pub use mpoly::{MPoly, Show, Style, Vars};
pub use param::{Param, ParamSpace};
pub use series::Series;

pub use rat::Rat;
pub use ring::{Field, Ring, ToF64};
pub use upoly::UPoly;

/// What can go wrong with input that reaches this crate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Error {
    /// A string that does not parse; the message says what was expected.
    Parse(String),
    /// A variable or parameter name that the ring does not have: (name, known names).
    UnknownVariable(String, String),
    /// A name that is not an identifier, or a repeated one.
    BadName(String),
    /// More variables than a packed monomial holds.
    TooManyVariables(usize),
    /// An exponent past the largest the layout holds.
    ExponentOverflow(u32),
    /// A point or substitution with the wrong number of entries: (given, expected).
    Arity(usize, usize),
    /// A division by something that is not a product of designated factors.
    NotDesignated(String),
    /// Division by zero, or a denominator that vanishes at a point.
    DivisionByZero(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Parse(m) => write!(f, "parse error: {m}"),
            Error::UnknownVariable(n, known) => {
                write!(f, "unknown variable '{n}' (known: {known})")
            }
            Error::BadName(n) => write!(f, "bad variable name '{n}'"),
            Error::TooManyVariables(n) => {
                write!(
                    f,
                    "{n} variables: a polynomial here has at most {}",
                    mpoly::MAX_VARS
                )
            }
            Error::ExponentOverflow(m) => write!(f, "exponent too large: at most {m} here"),
            Error::Arity(g, e) => write!(f, "{g} values given where {e} are needed"),
            Error::NotDesignated(m) => write!(
                f,
                "cannot divide by {m}: not a product of designated factors"
            ),
            Error::DivisionByZero(m) => write!(f, "division by zero: {m}"),
        }
    }
}

impl std::error::Error for Error {}
