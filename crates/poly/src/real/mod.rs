//! Floating-point working precisions: the trait [`Real`], implemented for `f64` and for
//! double-double [`DD`] (about 32 digits). Numerical code in kamnf (the period integrator,
//! the floating-point normal forms, the Taylor expansion of expressions) is generic over it.
//!
//! Besides the field operations a `Real` has the elementary functions the expressions of a
//! problem file use (`exp`, `ln`, `sin`, `cos`, `sinh`, `cosh`, `sqrt`, rational powers),
//! each to about one unit in the last place of the type for moderate arguments, and the
//! correctly rounded value of a rational ([`Real::from_rat`]).

pub mod dd;

pub use dd::DD;

use crate::{Int, Rat};
use num_bigint::BigUint;
use num_traits::Signed;

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real floating-point type: `f64` or [`DD`].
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

    fn from_f64(x: f64) -> Self;
    fn to_f64(self) -> f64;
    fn sqrt(self) -> Self;
    fn pi() -> Self;
    /// `e^self`.
    fn exp(self) -> Self;
    /// The natural logarithm; NaN for `self <= 0` (callers check the domain first).
    fn ln(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn sinh(self) -> Self;
    fn cosh(self) -> Self;
    /// `self^r` for `self > 0` (and `self = 0` when `r > 0`), `r` rational.
    fn powr(self, r: &Rat) -> Self;
    /// `r` correctly rounded to the working precision: the nearest `f64` for `f64`, for
    /// [`DD`] the nearest `f64` plus the nearest `f64` to the exact remainder (exact
    /// big-integer division, then split).
    fn from_rat(r: &Rat) -> Self;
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
    /// Scientific notation with every digit the type carries: `-1.234...e-5`.
    fn to_sci(self) -> String {
        to_sci(self, Self::DIGITS)
    }
    /// Plain decimal with `decimals` digits after the point (`0.99954`).
    fn to_fixed(self, decimals: usize) -> String {
        to_fixed(self, decimals)
    }
}

/// `2^k` for any `k` representable as a normal `f64` exponent (`-1022..=1023`).
fn pow2(k: i64) -> f64 {
    debug_assert!((-1022..=1023).contains(&k));
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// `x * 2^k` without intermediate overflow or underflow of the power itself (exact when
/// the result is representable).
pub fn ldexp(x: f64, k: i64) -> f64 {
    let k = k.clamp(-2200, 2200);
    let (a, b) = (k / 2, k - k / 2);
    // two steps keep each power inside the normal range; the first product is exact
    let step = |x: f64, k: i64| -> f64 {
        if k > 1023 {
            x * pow2(1023) * pow2(k - 1023)
        } else if k < -1022 {
            x * pow2(-1022) * pow2(k + 1022)
        } else {
            x * pow2(k)
        }
    };
    step(step(x, a), b)
}

/// The nearest `f64` to `r` (ties to even), subnormals and overflow to infinity included:
/// exact big-integer division with guard bits and a sticky bit, then one rounding.
pub fn round_rat(r: &Rat) -> f64 {
    if r.signum() == 0 {
        return 0.0;
    }
    let neg = r.is_negative();
    let n: BigUint = r.numer().abs().to_big().magnitude().clone();
    let d: BigUint = r.denom().to_big().magnitude().clone();
    // shift so that the quotient has 54 or 55 bits: n / d in [2^(b-1), 2^(b+1)) with
    // b = bits(n) - bits(d)
    let b = n.bits() as i64 - d.bits() as i64;
    let s = 54 - b;
    let (num, den) = if s >= 0 {
        (n << (s as u64), d)
    } else {
        (n, d << ((-s) as u64))
    };
    let (q, rem) = (&num / &den, &num % &den);
    let sticky = !num_traits::Zero::is_zero(&rem);
    // value = (q + rem/den) * 2^-s; keep 53 bits, fewer below the subnormal threshold
    let qbits = q.bits() as i64;
    let mut extra = qbits - 53;
    let lsb_exp = extra - s;
    if lsb_exp < -1074 {
        extra += -1074 - lsb_exp;
    }
    let extra_u = extra as u64;
    let mant = &q >> extra_u;
    let low = &q - (&mant << extra_u);
    let half = BigUint::from(1u32) << (extra_u - 1);
    let odd = mant.bit(0);
    let up = low > half || (low == half && (sticky || odd));
    let mant = if up { mant + 1u32 } else { mant };
    // at most 2^53: exact in f64
    let m = mant.to_u64_digits().first().copied().unwrap_or(0) as f64;
    let v = ldexp(m, extra - s);
    if neg {
        -v
    } else {
        v
    }
}

/// The exact rational value of a finite double.
pub fn exact_rat(x: f64) -> Rat {
    if x == 0.0 || !x.is_finite() {
        return Rat::zero();
    }
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = (bits & ((1u64 << 52) - 1)) as i64;
    let (m, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1 << 52), exp - 1075)
    };
    let m = if x < 0.0 { -m } else { m };
    let p = Rat::from(2).powi(e).unwrap_or_else(Rat::zero);
    Rat::from(m).mul(&p)
}

/// `x` in scientific notation with `n` significant digits.
pub fn to_sci<R: Real>(x: R, n: usize) -> String {
    sci_by(&Shape::of(x), &|k| x.decimal_digits(k), n)
}

/// What the decimal writers need to know of a number besides its digits: its value as an
/// `f64` when it is not finite (written as such), whether it is zero, its sign.
pub struct Shape {
    pub nonfinite: Option<f64>,
    pub zero: bool,
    pub negative: bool,
}

impl Shape {
    pub fn of<R: Real>(x: R) -> Shape {
        Shape {
            nonfinite: (!x.is_finite()).then(|| x.to_f64()),
            zero: x == R::zero(),
            negative: x < R::zero(),
        }
    }
}

/// [`to_sci`] for any number type: `digits(n)` is its [`Real::decimal_digits`].
pub fn sci_by(x: &Shape, digits: &dyn Fn(usize) -> (Vec<u8>, i32), n: usize) -> String {
    if let Some(v) = x.nonfinite {
        return format!("{v}");
    }
    if x.zero {
        return "0".into();
    }
    let (d, e) = digits(n.max(1));
    let mut s = String::new();
    if x.negative {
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
    fixed_by(&Shape::of(x), &|k| x.decimal_digits(k), decimals)
}

/// [`to_fixed`] for any number type: `digits(n)` is its [`Real::decimal_digits`].
pub fn fixed_by(x: &Shape, digits_of: &dyn Fn(usize) -> (Vec<u8>, i32), decimals: usize) -> String {
    if let Some(v) = x.nonfinite {
        return format!("{v}");
    }
    let neg = x.negative;
    let mut digits: Vec<u8>;
    let mut e: i32;
    if x.zero {
        digits = vec![0];
        e = 0;
    } else {
        // first find the exponent, then ask for exactly the digits down to 10^-decimals
        let (_, e0) = digits_of(3);
        let n = e0 + 1 + decimals as i32;
        if n <= 0 {
            digits = vec![0];
            e = 0;
        } else {
            let (d, e1) = digits_of(n as usize);
            // rounding may carry into a new leading digit (9.99 -> 10.0): keep all the digits
            digits = d;
            e = e1;
            if e1 != e0 {
                let (d2, e2) = digits_of((e1 + 1 + decimals as i32).max(1) as usize);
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
    fn exp(self) -> Self {
        f64::exp(self)
    }
    fn ln(self) -> Self {
        f64::ln(self)
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn sinh(self) -> Self {
        f64::sinh(self)
    }
    fn cosh(self) -> Self {
        f64::cosh(self)
    }
    fn powr(self, r: &Rat) -> Self {
        // integer and half-integer exponents through exact-as-possible paths (powi, sqrt);
        // the rest through std's powf of the rounded exponent
        let (p, q) = (r.numer().as_i64(), r.denom().as_i64());
        match (p, q) {
            (Some(p), Some(1)) if p.unsigned_abs() <= u32::MAX as u64 => {
                let v = Real::powi(self, p.unsigned_abs() as u32);
                if p < 0 {
                    1.0 / v
                } else {
                    v
                }
            }
            (Some(p), Some(2)) if p.unsigned_abs() <= u32::MAX as u64 => {
                let v = Real::powi(f64::sqrt(self), p.unsigned_abs() as u32);
                if p < 0 {
                    1.0 / v
                } else {
                    v
                }
            }
            _ => self.powf(round_rat(r)),
        }
    }
    fn from_rat(r: &Rat) -> Self {
        round_rat(r)
    }
    fn from_int(n: &Int) -> Self {
        crate::ToF64::to_f64(n)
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
    use crate::Ring;

    #[test]
    fn f64_formats() {
        assert_eq!(to_fixed(0.99954105536876_f64, 13), "0.9995410553688");
        assert_eq!(to_fixed(9.9996_f64, 3), "10.000");
        assert_eq!(to_fixed(-0.00004_f64, 3), "0.000");
        assert_eq!(to_sci(-1.5e-7_f64, 3), "-1.50e-7");
        assert_eq!(to_fixed(123.456_f64, 1), "123.5");
    }

    #[test]
    fn rationals_round_correctly() {
        let r = |s: &str| s.parse::<Rat>().unwrap();
        // against Rust's own correctly rounded decimal reader
        for s in ["1/3", "2/3", "-7/10", "1/1000", "123456789/1000", "1/7"] {
            let (n, d) = s.split_once('/').unwrap();
            let want = n.parse::<f64>().unwrap() / d.parse::<f64>().unwrap();
            assert_eq!(f64::from_rat(&r(s)), want, "{s}");
        }
        // ties to even: 2^53 + 1 and 2^53 + 3 are halfway
        assert_eq!(f64::from_rat(&r("9007199254740993")), 9007199254740992.0);
        assert_eq!(f64::from_rat(&r("9007199254740995")), 9007199254740996.0);
        // just above the tie rounds up (sticky bit)
        let above = Ring::add(&r("9007199254740993"), &r("1/1000000"));
        assert_eq!(f64::from_rat(&above), 9007199254740994.0);
        // 0.1 is the double nearest 1/10, which the decimal reader also gives
        assert_eq!(f64::from_rat(&r("1/10")), 0.1);
        // subnormals, underflow to zero, overflow to infinity
        let tiny = Rat::from(2).powi(-1074).unwrap();
        assert_eq!(f64::from_rat(&tiny), 5e-324);
        assert_eq!(f64::from_rat(&Rat::from(2).powi(-1080).unwrap()), 0.0);
        // 3 * 2^-1076 = 0.75 * 2^-1074 rounds up to the least subnormal
        let three_quarters = Ring::mul(&Rat::from(3), &Rat::from(2).powi(-1076).unwrap());
        assert_eq!(f64::from_rat(&three_quarters), 5e-324);
        assert_eq!(
            f64::from_rat(&Rat::from(2).powi(1100).unwrap()),
            f64::INFINITY
        );
        for x in [0.1, -2.5e-300, 1.7976931348623157e308, 4.9e-324, 3.0e-310] {
            assert_eq!(f64::from_rat(&exact_rat(x)), x);
        }
    }

    #[test]
    fn big_integers_convert() {
        let n: Int = "123456789012345678901234567890".parse().unwrap();
        assert!((f64::from_int(&n) / 1.2345678901234568e29 - 1.0).abs() < 1e-15);
        assert_eq!(f64::powi(3.0, 5), 243.0);
    }
}
