//! The working-precision trait [`Real`], implemented for `f64` and for double-double
//! [`crate::dd::DD`]. Everything numerical in this crate (the closed-form Hamiltonian, the
//! integrator, the events, the normal-form periods) is generic over it.

use kamnf_poly::{Int, Rat};
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real floating-point type: `f64` or [`crate::dd::DD`].
pub trait Real:
    Copy
    + Debug
    + PartialOrd
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + 'static
{
    /// The name used by `--precision`.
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
    fn to_f64(self) -> f64;
    fn sqrt(self) -> Self;
    fn pi() -> Self;
    /// Decimal digits `(d_0 d_1 ... d_{n-1}, e)` with `|self| ~ 0.d_0 d_1... * 10^(e+1)`,
    /// i.e. `d_0` is the digit of `10^e`, rounded to `n` significant digits; `self` finite and
    /// non-zero.
    fn decimal_digits(self, n: usize) -> (Vec<u8>, i32);
    /// Parses a decimal literal (`123`, `0.0001`, `1.5e-3`), correctly to working precision.
    fn parse_decimal(s: &str) -> Option<Self>;

    fn from_i64(n: i64) -> Self {
        // exact for |n| < 2^53 in f64 and for every i64 in double-double
        let hi = n as f64;
        let lo = (n as i128 - hi as i128) as f64;
        Self::from_f64(hi) + Self::from_f64(lo)
    }
    fn zero() -> Self {
        Self::from_f64(0.0)
    }
    fn one() -> Self {
        Self::from_f64(1.0)
    }
    fn abs(self) -> Self {
        if self < Self::zero() {
            -self
        } else {
            self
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
    fn is_finite(self) -> bool {
        self.to_f64().is_finite()
    }
    fn powi(self, e: u32) -> Self {
        let (mut b, mut e, mut acc) = (self, e, Self::one());
        while e > 0 {
            if e & 1 == 1 {
                acc *= b;
            }
            b *= b;
            e >>= 1;
        }
        acc
    }
    /// An exact integer, big ones limb by limb (each 32-bit limb is exact; the Horner steps
    /// round at working precision).
    fn from_int(n: &Int) -> Self {
        if let Some(s) = n.as_i64() {
            return Self::from_i64(s);
        }
        let limbs = n.abs().to_big().to_u32_digits().1;
        let base = Self::from_f64(4294967296.0);
        let mut acc = Self::zero();
        for &l in limbs.iter().rev() {
            acc = acc * base + Self::from_f64(l as f64);
        }
        if n.is_negative() {
            -acc
        } else {
            acc
        }
    }
    /// A rational, as numerator / denominator in working precision.
    fn from_rat(r: &Rat) -> Self {
        Self::from_int(&r.numer()) / Self::from_int(&r.denom())
    }
    /// Scientific notation with every digit the type carries: `-1.234...e-5`.
    fn to_sci(self) -> String {
        to_sci(self, Self::DIGITS)
    }
    /// Plain decimal with `decimals` digits after the point (`0.99954`).
    fn to_fixed(self, decimals: usize) -> String {
        to_fixed(self, decimals)
    }
}

/// `x` in scientific notation with `n` significant digits.
pub fn to_sci<R: Real>(x: R, n: usize) -> String {
    if !x.is_finite() {
        return format!("{}", x.to_f64());
    }
    if x == R::zero() {
        return "0".into();
    }
    let (d, e) = x.decimal_digits(n.max(1));
    let mut s = String::new();
    if x < R::zero() {
        s.push('-');
    }
    s.push((b'0' + d[0]) as char);
    if d.len() > 1 {
        s.push('.');
        d[1..].iter().for_each(|&c| s.push((b'0' + c) as char));
    }
    s.push_str(&format!("e{e}"));
    s
}

/// `x` with `decimals` digits after the decimal point, rounded.
pub fn to_fixed<R: Real>(x: R, decimals: usize) -> String {
    if !x.is_finite() {
        return format!("{}", x.to_f64());
    }
    let neg = x < R::zero();
    let mut digits: Vec<u8>;
    let mut e: i32;
    if x == R::zero() {
        digits = vec![0];
        e = 0;
    } else {
        // first find the exponent, then ask for exactly the digits down to 10^-decimals
        let (_, e0) = x.decimal_digits(3);
        let n = e0 + 1 + decimals as i32;
        if n <= 0 {
            digits = vec![0];
            e = 0;
        } else {
            let (d, e1) = x.decimal_digits(n as usize);
            // rounding may carry into a new leading digit (9.99 -> 10.0): keep all the digits
            digits = d;
            e = e1;
            if e1 != e0 {
                let (d2, e2) = x.decimal_digits((e1 + 1 + decimals as i32).max(1) as usize);
                digits = d2;
                e = e2;
            }
        }
    }
    // place the point: digits[k] is the digit of 10^(e-k)
    let mut int_part = String::new();
    let mut frac = String::new();
    let top = e.max(0);
    for p in (0..=top).rev() {
        let k = e - p;
        int_part.push(if k >= 0 && (k as usize) < digits.len() {
            (b'0' + digits[k as usize]) as char
        } else {
            '0'
        });
    }
    for p in 1..=decimals as i32 {
        let k = e + p;
        frac.push(if k >= 0 && (k as usize) < digits.len() {
            (b'0' + digits[k as usize]) as char
        } else {
            '0'
        });
    }
    let mut s = String::new();
    if neg && (int_part.chars().chain(frac.chars()).any(|c| c != '0')) {
        s.push('-');
    }
    s.push_str(&int_part);
    if decimals > 0 {
        s.push('.');
        s.push_str(&frac);
    }
    s
}

impl Real for f64 {
    const NAME: &'static str = "f64";
    const DIGITS: usize = 17;
    const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;
    const GBS_STAGES: usize = 6;
    const GBS_RTOL: f64 = 5e-14;
    fn from_f64(x: f64) -> Self {
        x
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn pi() -> Self {
        std::f64::consts::PI
    }
    fn from_int(n: &Int) -> Self {
        kamnf_poly::ToF64::to_f64(n)
    }
    fn decimal_digits(self, n: usize) -> (Vec<u8>, i32) {
        // Rust's formatter rounds correctly
        let s = format!("{:.*e}", n.saturating_sub(1), self.abs());
        let (m, e) = s.split_once('e').expect("exponent");
        let d = m
            .bytes()
            .filter(u8::is_ascii_digit)
            .map(|b| b - b'0')
            .collect();
        (d, e.parse().expect("integer exponent"))
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        s.parse::<f64>().ok().filter(|x| x.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f64_formats() {
        assert_eq!(to_fixed(0.99954105536876_f64, 13), "0.9995410553688");
        assert_eq!(to_fixed(9.9996_f64, 3), "10.000");
        assert_eq!(to_fixed(-0.00004_f64, 3), "0.000");
        assert_eq!(to_sci(-1.5e-7_f64, 3), "-1.50e-7");
        assert_eq!(to_fixed(123.456_f64, 1), "123.5");
    }

    #[test]
    fn big_integers_convert() {
        let n: Int = "123456789012345678901234567890".parse().unwrap();
        assert!((f64::from_int(&n) / 1.2345678901234568e29 - 1.0).abs() < 1e-15);
        assert_eq!(f64::powi(3.0, 5), 243.0);
    }
}
