//! The coefficients a normal form can be computed over: symbolic [`Param`] or a rational
//! point ([`Rat`]). Both divide exactly, by the frequencies and by integers.

use kamnf_poly::{Error, Field, MPoly, Param, ParamSpace, Rat, Ring, Show, Vars};
use std::sync::Arc;

/// A coefficient ring with the exact divisions the normal form needs.
pub trait Scalar: Ring + Show {
    fn from_rat(r: Rat) -> Self;
    /// `self / d`; an error when `d` is zero or (symbolically) not an allowed denominator.
    fn div(&self, d: &Self) -> Result<Self, Error>;
}

impl Scalar for Rat {
    fn from_rat(r: Rat) -> Self {
        r
    }
    fn div(&self, d: &Self) -> Result<Self, Error> {
        Field::div(self, d).ok_or_else(|| Error::DivisionByZero("a zero rational".into()))
    }
}

impl Scalar for Param {
    fn from_rat(r: Rat) -> Self {
        Param::from_rat(r)
    }
    fn div(&self, d: &Self) -> Result<Self, Error> {
        Param::div(self, d)
    }
}

/// The parameters (f1, f2, mu) of eq. (HamToBeNormaled), symbolic or at a point.
#[derive(Clone, Debug)]
pub struct Params<S> {
    pub f1: S,
    pub f2: S,
    pub mu: S,
}

/// The paper's parameter space: f1, f2, mu, with the frequency combinations f1 + f2 and
/// f1 - f2 as the only allowed denominators (the normal form divides by nothing else).
pub fn paper_space() -> Arc<ParamSpace> {
    let vars = Vars::new(&["f1", "f2", "mu"]).expect("valid names");
    let f1 = MPoly::<Rat>::var(&vars, 0);
    let f2 = MPoly::<Rat>::var(&vars, 1);
    ParamSpace::new(&["f1", "f2", "mu"], vec![&f1 + &f2, &f1 - &f2]).expect("valid factors")
}

impl Params<Param> {
    /// f1, f2, mu as symbols, with f1+f2 and f1-f2 the only allowed denominators.
    pub fn symbolic() -> Params<Param> {
        let s: Arc<ParamSpace> = paper_space();
        Params {
            f1: s.param("f1").expect("f1"),
            f2: s.param("f2").expect("f2"),
            mu: s.param("mu").expect("mu"),
        }
    }
}

impl Params<Rat> {
    /// A rational parameter point; f1 = f2 and f1 = -f2 are refused (the frequencies
    /// coincide or a denominator vanishes).
    pub fn at(f1: Rat, f2: Rat, mu: Rat) -> Result<Params<Rat>, Error> {
        if f1 == f2 {
            return Err(Error::DivisionByZero(
                "f1 = f2: the frequencies are resonant (f1 - f2 divides)".into(),
            ));
        }
        if f1 == f2.neg() {
            return Err(Error::DivisionByZero("f1 = -f2: f1 + f2 divides".into()));
        }
        Ok(Params { f1, f2, mu })
    }
}

impl<S: Scalar> Params<S> {
    /// f1 + f2.
    pub fn sum(&self) -> S {
        self.f1.add(&self.f2)
    }
    /// f1 - f2.
    pub fn diff(&self) -> S {
        self.f1.sub(&self.f2)
    }
    /// The symplectic multiplier 4(f1-f2)(f1+f2) of the linear normal form.
    pub fn multiplier(&self) -> S {
        S::from_i64(4).mul(&self.diff()).mul(&self.sum())
    }
    /// omega1 = 4(f1-f2)(f1+f2) f1.
    pub fn omega1(&self) -> S {
        self.multiplier().mul(&self.f1)
    }
    /// omega2 = 4(f1-f2)(f1+f2) f2.
    pub fn omega2(&self) -> S {
        self.multiplier().mul(&self.f2)
    }
}

/// Floating point, for numerical cross-checks (division by zero is an error, not an inf).
impl Scalar for f64 {
    fn from_rat(r: Rat) -> Self {
        kamnf_poly::ToF64::to_f64(&r)
    }
    fn div(&self, d: &Self) -> Result<Self, Error> {
        Field::div(self, d).ok_or_else(|| Error::DivisionByZero("0.0".into()))
    }
}
