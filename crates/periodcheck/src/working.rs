//! The integrator's working precision: `f64`, double-double [`DD`] or a multiprecision
//! [`Mp`]`<BITS>`, with the constants the Gragg–Bulirsch–Stoer integrator tunes to it.
//!
//! The trait is local to the period check and `Clone`-based (not `Copy`, unlike
//! [`kamnf_poly::Real`], which the expression and normal-form code shares): a multiprecision
//! number owns its limbs. For `f64` and `DD` a clone is a copy, so the generic code compiles
//! to what it was before (the criterion bench `table` measures it). Arithmetic takes the
//! right operand by value or by reference (`a.clone() * &b`).

use kamnf_poly::real::{fixed_by, sci_by, Shape};
use kamnf_poly::{Int, Rat, Real, DD};
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

pub use crate::mp::Mp;

/// A floating-point type the period integrator runs in: `f64`, [`DD`] or [`Mp`].
pub trait Working:
    Clone
    + Debug
    + PartialOrd
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
    + for<'a> Div<&'a Self, Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + for<'a> AddAssign<&'a Self>
    + for<'a> SubAssign<&'a Self>
    + for<'a> MulAssign<&'a Self>
    + 'static
{
    /// The name used by `--precision` (`f64`, `dd`, `256`).
    const NAME: &'static str;
    /// Significant decimal digits worth printing (every digit the type carries).
    const DIGITS: usize;
    /// Unit roundoff (half the distance from 1 to the next number).
    const UNIT_ROUNDOFF: f64;
    /// Number of extrapolation stages the integrator uses (order `2 * STAGES`).
    const GBS_STAGES: usize;
    /// The integrator's relative step tolerance: as small as rounding noise in the error
    /// estimate allows (chosen by the convergence study in the crate README).
    const GBS_RTOL: f64;

    fn from_f64(x: f64) -> Self;
    fn to_f64(&self) -> f64;
    fn sqrt(&self) -> Self;
    fn pi() -> Self;
    fn from_i64(n: i64) -> Self;
    /// An exact integer, rounded to working precision.
    fn from_int(n: &Int) -> Self;
    /// A rational, rounded to working precision.
    fn from_rat(r: &Rat) -> Self;
    /// As [`Real::decimal_digits`]: `(d_0 d_1 ... d_{n-1}, e)` with `d_0` the digit of `10^e`.
    fn decimal_digits(&self, n: usize) -> (Vec<u8>, i32);
    /// Parses a decimal literal (`123`, `0.0001`, `1.5e-3`), correctly to working precision.
    fn parse_decimal(s: &str) -> Option<Self>;
    fn is_finite(&self) -> bool;

    fn zero() -> Self {
        Self::from_f64(0.0)
    }
    fn one() -> Self {
        Self::from_f64(1.0)
    }
    fn abs(&self) -> Self {
        if *self < Self::zero() {
            -self.clone()
        } else {
            self.clone()
        }
    }
    fn max(self, o: Self) -> Self {
        if o > self {
            o
        } else {
            self
        }
    }
    fn min(self, o: Self) -> Self {
        if o < self {
            o
        } else {
            self
        }
    }
    fn powi(&self, e: u32) -> Self {
        let (mut b, mut e, mut acc) = (self.clone(), e, Self::one());
        while e > 0 {
            if e & 1 == 1 {
                acc *= &b;
            }
            b = b.clone() * &b;
            e >>= 1;
        }
        acc
    }
    /// Scientific notation with `n` significant digits: `-1.234...e-5`.
    fn to_sci_n(&self, n: usize) -> String {
        sci_by(&self.shape(), &|k| self.decimal_digits(k), n)
    }
    /// Scientific notation with every digit the type carries.
    fn to_sci(&self) -> String {
        self.to_sci_n(Self::DIGITS)
    }
    /// Plain decimal with `decimals` digits after the point (`0.99954`).
    fn to_fixed(&self, decimals: usize) -> String {
        fixed_by(&self.shape(), &|k| self.decimal_digits(k), decimals)
    }
    #[doc(hidden)]
    fn shape(&self) -> Shape {
        Shape {
            nonfinite: (!self.is_finite()).then(|| self.to_f64()),
            zero: *self == Self::zero(),
            negative: *self < Self::zero(),
        }
    }
}

/// The [`Working`] items of a [`Real`] (`f64`, `DD`) are its own.
macro_rules! from_real {
    ($t:ty, $stages:expr, $rtol:expr) => {
        impl Working for $t {
            const NAME: &'static str = <$t as Real>::NAME;
            const DIGITS: usize = <$t as Real>::DIGITS;
            const UNIT_ROUNDOFF: f64 = <$t as Real>::UNIT_ROUNDOFF;
            const GBS_STAGES: usize = $stages;
            const GBS_RTOL: f64 = $rtol;
            #[inline]
            fn from_f64(x: f64) -> Self {
                <$t as Real>::from_f64(x)
            }
            #[inline]
            fn to_f64(&self) -> f64 {
                Real::to_f64(*self)
            }
            #[inline]
            fn sqrt(&self) -> Self {
                Real::sqrt(*self)
            }
            fn pi() -> Self {
                <$t as Real>::pi()
            }
            #[inline]
            fn from_i64(n: i64) -> Self {
                <$t as Real>::from_i64(n)
            }
            fn from_int(n: &Int) -> Self {
                <$t as Real>::from_int(n)
            }
            fn from_rat(r: &Rat) -> Self {
                <$t as Real>::from_rat(r)
            }
            fn decimal_digits(&self, n: usize) -> (Vec<u8>, i32) {
                Real::decimal_digits(*self, n)
            }
            fn parse_decimal(s: &str) -> Option<Self> {
                <$t as Real>::parse_decimal(s)
            }
            #[inline]
            fn is_finite(&self) -> bool {
                Real::is_finite(*self)
            }
            #[inline]
            fn abs(&self) -> Self {
                Real::abs(*self)
            }
            #[inline]
            fn powi(&self, e: u32) -> Self {
                Real::powi(*self, e)
            }
        }
    };
}

from_real!(f64, 6, 5e-14);
from_real!(DD, 13, 1e-29);
