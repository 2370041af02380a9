//! Multiprecision working type for `--precision <bits>`: [`Mp`]`<BITS>`, a binary float with
//! a `BITS`-bit significand from the `dashu-float` crate, every operation (`+ - * /`,
//! `sqrt`, `pi`, conversions) correctly rounded to nearest, ties to even, at `BITS` bits
//! through an explicit rounding context (so a result never inherits a shorter operand's
//! precision).
//!
//! A result that is not a real number (division by zero, the square root of a negative
//! number, an infinity) is kept as a marker that compares unordered with everything and is
//! not finite, as a NaN is in `f64`: the generic code checks `is_finite` and `!(a < b)`.

use crate::working::Working;
use dashu_float::round::mode::HalfEven;
use dashu_float::{Context, FpResult, Repr};
use dashu_int::{IBig, UBig};
use kamnf_poly::{Int, Rat};
use std::cmp::Ordering;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

type F = dashu_float::FBig<HalfEven, 2>;

/// The precisions `--precision` offers: multiples of 64 bits from 128 to 512 (each is a
/// type `Mp<BITS>` compiled into the binary, with the one 64 bits wider as its check).
pub const BITS_OFFERED: [usize; 7] = [128, 192, 256, 320, 384, 448, 512];

/// A `BITS`-bit binary floating-point number (`dashu_float::FBig`, rounding to nearest even).
#[derive(Clone, Debug)]
pub struct Mp<const BITS: usize>(F);

const fn pow2_neg(k: usize) -> f64 {
    // 2^-k as a normal double, k < 1023
    f64::from_bits(((1023 - k) as u64) << 52)
}

const fn name(bits: usize) -> &'static str {
    match bits {
        128 => "128",
        192 => "192",
        256 => "256",
        320 => "320",
        384 => "384",
        448 => "448",
        512 => "512",
        576 => "576",
        640 => "640",
        704 => "704",
        768 => "768",
        832 => "832",
        896 => "896",
        960 => "960",
        1024 => "1024",
        _ => "mp",
    }
}

impl<const BITS: usize> Mp<BITS> {
    #[inline]
    fn ctx() -> Context<HalfEven> {
        Context::new(BITS)
    }
    fn nan() -> Self {
        Mp(F::INFINITY)
    }
    #[inline]
    fn ok(&self) -> bool {
        !self.0.repr().is_infinite()
    }
    #[inline]
    fn lift(r: FpResult<F>) -> Self {
        match r {
            Ok(v) => {
                let v = v.value();
                if v.repr().is_infinite() {
                    Self::nan()
                } else {
                    Mp(v)
                }
            }
            Err(_) => Self::nan(),
        }
    }
    #[inline]
    fn binary(
        a: &Self,
        b: &Self,
        op: impl Fn(&Context<HalfEven>, &Repr<2>, &Repr<2>) -> FpResult<F>,
    ) -> Self {
        if !(a.ok() && b.ok()) {
            return Self::nan();
        }
        Self::lift(op(&Self::ctx(), a.0.repr(), b.0.repr()))
    }
    fn from_ibig(n: IBig) -> Self {
        Mp(Self::ctx().convert_int::<2>(n).value())
    }
    /// `num / den` of exact integers, rounded once.
    fn ratio(num: IBig, den: IBig) -> Self {
        let (n, d) = (Repr::<2>::new(num, 0), Repr::<2>::new(den, 0));
        Self::lift(Self::ctx().div(&n, &d))
    }
    fn ibig(n: &Int) -> IBig {
        n.to_string().parse().expect("an integer's decimal digits")
    }
}

impl<const BITS: usize> Working for Mp<BITS> {
    const NAME: &'static str = name(BITS);
    const DIGITS: usize = BITS * 30103 / 100000 + 1;
    const UNIT_ROUNDOFF: f64 = pow2_neg(BITS);
    /// `K ~ ln(1/rtol)/5`, the rule that gives f64's 6 and double-double's 13 stages
    /// (the stage count minimising `K^2 rtol^(-1/(2K))`, evaluations per unit time, is
    /// `ln(1/rtol)/4`).
    const GBS_STAGES: usize = (BITS - 10) * 1386 / 10000;
    /// `2^-(BITS-10)`: about 1000 unit roundoffs, as for f64 (5e-14) and double-double (1e-29).
    const GBS_RTOL: f64 = pow2_neg(BITS - 10);

    fn from_f64(x: f64) -> Self {
        match F::try_from(x) {
            Ok(v) if !v.repr().is_infinite() => Mp(v),
            _ => Self::nan(),
        }
    }
    fn to_f64(&self) -> f64 {
        if self.ok() {
            self.0.to_f64().value()
        } else {
            f64::NAN
        }
    }
    fn sqrt(&self) -> Self {
        if !self.ok() || self.0.repr().significand() < &IBig::ZERO {
            return Self::nan();
        }
        Self::lift(Self::ctx().sqrt(self.0.repr()))
    }
    fn pi() -> Self {
        Mp(Self::ctx().pi::<2>(None).value())
    }
    fn from_i64(n: i64) -> Self {
        Self::from_ibig(IBig::from(n))
    }
    fn from_int(n: &Int) -> Self {
        Self::from_ibig(Self::ibig(n))
    }
    fn from_rat(r: &Rat) -> Self {
        Self::ratio(Self::ibig(&r.numer()), Self::ibig(&r.denom()))
    }
    fn decimal_digits(&self, n: usize) -> (Vec<u8>, i32) {
        let n = n.max(1);
        let (sig, e2) = (
            self.0.repr().significand().clone(),
            self.0.repr().exponent(),
        );
        let m: UBig = sig.into_parts().1;
        if m == UBig::ZERO || !self.ok() {
            return (vec![0; n], 0);
        }
        // |x| = m 2^e2 exactly; the decimal exponent from f64, corrected below
        let approx = self.to_f64().abs();
        let mut e = if approx.is_finite() && approx > 0.0 {
            approx.log10().floor() as i32
        } else {
            0
        };
        let ten = UBig::from(10u8);
        let top = ten.pow(n);
        let low = ten.pow(n - 1);
        for _ in 0..4 {
            // q = round(m 2^e2 10^k), k = n - 1 - e
            let k = n as i64 - 1 - e as i64;
            let mut num = m.clone();
            let mut den = UBig::ONE;
            if k >= 0 {
                num *= ten.pow(k as usize);
            } else {
                den *= ten.pow((-k) as usize);
            }
            if e2 >= 0 {
                num <<= e2 as usize;
            } else {
                den <<= (-e2) as usize;
            }
            let (mut q, r) = (&num / &den, &num % &den);
            let twice = r << 1;
            if twice > den || (twice == den && (&q % UBig::from(2u8)) == UBig::ONE) {
                q += UBig::ONE;
            }
            if q >= top {
                e += 1;
                continue;
            }
            if q < low {
                e -= 1;
                continue;
            }
            let d = q.to_string().bytes().map(|b| b - b'0').collect();
            return (d, e);
        }
        unreachable!("the decimal exponent of a finite non-zero number is found in 4 tries")
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        let t = s.trim();
        let (neg, t) = match t.strip_prefix('-') {
            Some(r) => (true, r),
            None => (false, t.strip_prefix('+').unwrap_or(t)),
        };
        let (mant, exp) = match t.find(['e', 'E']) {
            Some(i) => (&t[..i], t[i + 1..].parse::<i64>().ok()?),
            None => (t, 0),
        };
        let (ip, fp) = mant.split_once('.').unwrap_or((mant, ""));
        if ip.is_empty() && fp.is_empty()
            || !ip.bytes().chain(fp.bytes()).all(|b| b.is_ascii_digit())
            || exp.abs() > 100_000
        {
            return None;
        }
        let digits: IBig = format!("{ip}{fp}").parse().ok()?;
        let digits = if neg { -digits } else { digits };
        let k = exp - fp.len() as i64;
        let ten = IBig::from(10u8);
        let v = if k >= 0 {
            Self::from_ibig(digits * ten.pow(k as usize))
        } else {
            Self::ratio(digits, ten.pow((-k) as usize))
        };
        Some(v)
    }
    fn is_finite(&self) -> bool {
        self.ok()
    }
}

impl<const BITS: usize> PartialEq for Mp<BITS> {
    fn eq(&self, o: &Self) -> bool {
        self.ok() && o.ok() && self.0.repr() == o.0.repr()
    }
}

impl<const BITS: usize> PartialOrd for Mp<BITS> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        (self.ok() && o.ok()).then(|| self.0.repr().cmp(o.0.repr()))
    }
}

impl<const BITS: usize> Neg for Mp<BITS> {
    type Output = Self;
    fn neg(self) -> Self {
        Mp(-self.0)
    }
}

macro_rules! ops {
    ($($tr:ident $f:ident $atr:ident $af:ident),*) => {$(
        impl<const BITS: usize> $tr<&Mp<BITS>> for Mp<BITS> {
            type Output = Self;
            #[inline]
            fn $f(self, b: &Self) -> Self {
                Self::binary(&self, b, |c, x, y| c.$f(x, y))
            }
        }
        impl<const BITS: usize> $tr for Mp<BITS> {
            type Output = Self;
            #[inline]
            fn $f(self, b: Self) -> Self {
                Self::binary(&self, &b, |c, x, y| c.$f(x, y))
            }
        }
        impl<const BITS: usize> $atr<&Mp<BITS>> for Mp<BITS> {
            #[inline]
            fn $af(&mut self, b: &Self) {
                *self = Self::binary(self, b, |c, x, y| c.$f(x, y));
            }
        }
        impl<const BITS: usize> $atr for Mp<BITS> {
            #[inline]
            fn $af(&mut self, b: Self) {
                *self = Self::binary(self, &b, |c, x, y| c.$f(x, y));
            }
        }
    )*};
}
ops!(
    Add add AddAssign add_assign,
    Sub sub SubAssign sub_assign,
    Mul mul MulAssign mul_assign
);

impl<const BITS: usize> Div<&Mp<BITS>> for Mp<BITS> {
    type Output = Self;
    fn div(self, b: &Self) -> Self {
        if b.ok() && b.0.repr().significand() == &IBig::ZERO {
            return Self::nan();
        }
        Self::binary(&self, b, |c, x, y| c.div(x, y))
    }
}
impl<const BITS: usize> Div for Mp<BITS> {
    type Output = Self;
    fn div(self, b: Self) -> Self {
        self / &b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type M = Mp<256>;

    #[test]
    fn arithmetic_is_correctly_rounded_at_the_precision() {
        // 1/3 at 256 bits: 3 * (1/3) - 1 is a rounding error of 1/3 and one of the product
        let third = M::one() / M::from_f64(3.0);
        let r = M::from_f64(3.0) * &third - M::one();
        assert!(r.to_f64().abs() <= 4.0 * M::UNIT_ROUNDOFF, "{r:?}");
        // sqrt(2)^2 - 2 at the same scale
        let s = M::from_f64(2.0).sqrt();
        let e = s.clone() * &s - M::from_f64(2.0);
        assert!(e.to_f64().abs() < 8.0 * M::UNIT_ROUNDOFF, "{e:?}");
        assert_eq!(
            M::pi().to_fixed(70),
            "3.1415926535897932384626433832795028841971693993751058209749445923078164"
        );
        assert_eq!(M::NAME, "256");
        assert_eq!(M::DIGITS, 78);
    }

    #[test]
    fn decimal_conversions() {
        let x = M::parse_decimal("0.0001").unwrap();
        assert_eq!(
            x.to_sci_n(40),
            "1.000000000000000000000000000000000000000e-4"
        );
        assert_eq!(M::parse_decimal("-1.5e-3").unwrap().to_f64(), -1.5e-3);
        assert_eq!(M::parse_decimal("7").unwrap().to_fixed(2), "7.00");
        assert_eq!(M::parse_decimal("9.9996").unwrap().to_fixed(3), "10.000");
        for bad in ["", "abc", "1e", "1.2.3", "--1", "e5"] {
            assert!(M::parse_decimal(bad).is_none(), "{bad}");
        }
        let r: Rat = "1/7".parse().unwrap();
        assert_eq!(
            M::from_rat(&r).to_fixed(40),
            "0.1428571428571428571428571428571428571429"
        );
    }

    #[test]
    fn not_a_number_is_unordered() {
        let z = M::zero();
        let bad = M::one() / &z;
        assert!(!bad.is_finite() && bad.to_f64().is_nan());
        assert!(!(bad < z) && !(bad > z) && bad != bad.clone());
        assert!(!M::from_f64(-1.0).sqrt().is_finite());
        assert!(!(bad.clone() + &M::one()).is_finite());
    }
}
