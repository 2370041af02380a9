//! Z: exact integers that stay in a machine word until they outgrow it.
//!
//! Most coefficients met in normal-form work fit in an `i64` at first and grow later, so the
//! small case is an unboxed `i64` and only overflow moves a value to a [`BigInt`].

use crate::ring::{Ring, ToF64};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, ToPrimitive};
use std::cmp::Ordering;
use std::fmt;
use std::str::FromStr;

/// An exact integer.
///
/// Invariant: `Big` never holds a value that fits in an `i64`, so derived equality is value
/// equality.
///
/// ```
/// use kamnf_poly::Int;
/// let a = Int::from(i64::MAX);
/// let b = &a + &Int::from(1);
/// assert_eq!(b.to_string(), "9223372036854775808");
/// assert_eq!(&b - &Int::from(1), a);
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub enum Int {
    Small(i64),
    Big(BigInt),
}

impl Int {
    /// Canonical form of a big value.
    pub fn from_big(b: BigInt) -> Int {
        match b.to_i64() {
            Some(s) => Int::Small(s),
            None => Int::Big(b),
        }
    }
    pub fn from_i128(v: i128) -> Int {
        match i64::try_from(v) {
            Ok(s) => Int::Small(s),
            Err(_) => Int::Big(BigInt::from(v)),
        }
    }
    pub fn to_big(&self) -> BigInt {
        match self {
            Int::Small(s) => BigInt::from(*s),
            Int::Big(b) => b.clone(),
        }
    }
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            Int::Small(s) => Some(*s),
            Int::Big(_) => None,
        }
    }
    pub fn signum(&self) -> i32 {
        match self {
            Int::Small(s) => s.signum() as i32,
            Int::Big(b) => {
                if b.is_negative() {
                    -1
                } else {
                    1
                }
            }
        }
    }
    pub fn is_negative(&self) -> bool {
        self.signum() < 0
    }
    pub fn abs(&self) -> Int {
        if self.is_negative() {
            Ring::neg(self)
        } else {
            self.clone()
        }
    }
    /// Greatest common divisor, non-negative; gcd(0, 0) = 0.
    pub fn gcd(&self, other: &Int) -> Int {
        match (self, other) {
            (Int::Small(a), Int::Small(b)) => {
                let g = (*a as i128)
                    .unsigned_abs()
                    .gcd(&(*b as i128).unsigned_abs());
                Int::from_i128(g as i128)
            }
            _ => Int::from_big(self.to_big().gcd(&other.to_big())),
        }
    }
    pub fn lcm(&self, other: &Int) -> Int {
        if self.is_zero() || other.is_zero() {
            return Int::Small(0);
        }
        let g = self.gcd(other);
        self.div_exact(&g).mul(other).abs()
    }
    /// Truncating quotient and remainder; `None` when dividing by zero.
    pub fn div_rem(&self, d: &Int) -> Option<(Int, Int)> {
        if d.is_zero() {
            return None;
        }
        Some(match (self, d) {
            (Int::Small(a), Int::Small(b)) => {
                let (a, b) = (*a as i128, *b as i128);
                (Int::from_i128(a / b), Int::from_i128(a % b))
            }
            _ => {
                let (q, r) = self.to_big().div_rem(&d.to_big());
                (Int::from_big(q), Int::from_big(r))
            }
        })
    }
    /// Quotient of an exact division. Panics if `d` is zero (an internal invariant).
    pub fn div_exact(&self, d: &Int) -> Int {
        let (q, r) = self.div_rem(d).expect("Int::div_exact by zero");
        debug_assert!(
            r.is_zero(),
            "Int::div_exact: {self} is not divisible by {d}"
        );
        q
    }
    /// Number of bits of the absolute value.
    pub fn bits(&self) -> u64 {
        match self {
            Int::Small(s) => 64 - s.unsigned_abs().leading_zeros() as u64,
            Int::Big(b) => b.bits(),
        }
    }
}

impl Ring for Int {
    fn zero() -> Self {
        Int::Small(0)
    }
    fn one() -> Self {
        Int::Small(1)
    }
    fn is_zero(&self) -> bool {
        matches!(self, Int::Small(0))
    }
    fn is_one(&self) -> bool {
        matches!(self, Int::Small(1))
    }
    fn from_i64(n: i64) -> Self {
        Int::Small(n)
    }
    fn add(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (Int::Small(a), Int::Small(b)) => match a.checked_add(*b) {
                Some(s) => Int::Small(s),
                None => Int::Big(BigInt::from(*a as i128 + *b as i128)),
            },
            _ => Int::from_big(self.to_big() + rhs.to_big()),
        }
    }
    fn sub(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (Int::Small(a), Int::Small(b)) => match a.checked_sub(*b) {
                Some(s) => Int::Small(s),
                None => Int::Big(BigInt::from(*a as i128 - *b as i128)),
            },
            _ => Int::from_big(self.to_big() - rhs.to_big()),
        }
    }
    fn mul(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (Int::Small(a), Int::Small(b)) => match a.checked_mul(*b) {
                Some(s) => Int::Small(s),
                None => Int::Big(BigInt::from(*a as i128 * *b as i128)),
            },
            (Int::Small(a), Int::Big(b)) | (Int::Big(b), Int::Small(a)) => Int::from_big(b * *a),
            (Int::Big(a), Int::Big(b)) => Int::from_big(a * b),
        }
    }
    fn neg(&self) -> Self {
        match self {
            Int::Small(a) => match a.checked_neg() {
                Some(s) => Int::Small(s),
                None => Int::Big(-BigInt::from(*a)),
            },
            Int::Big(b) => Int::from_big(-b),
        }
    }
    fn poly_mul(
        a: crate::mpoly::TermsRef<'_, Self>,
        b: crate::mpoly::TermsRef<'_, Self>,
        layout: &crate::mpoly::Layout,
    ) -> crate::mpoly::Terms<Self> {
        crate::mpoly::kernel::mul_int(a, b, layout)
    }
}

impl ToF64 for Int {
    fn to_f64(&self) -> f64 {
        match self {
            Int::Small(s) => *s as f64,
            Int::Big(b) => b.to_f64().unwrap_or(f64::NAN),
        }
    }
}

impl PartialOrd for Int {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Int {
    fn cmp(&self, other: &Self) -> Ordering {
        match (self, other) {
            (Int::Small(a), Int::Small(b)) => a.cmp(b),
            _ => self.to_big().cmp(&other.to_big()),
        }
    }
}

impl From<i64> for Int {
    fn from(v: i64) -> Self {
        Int::Small(v)
    }
}
impl From<i32> for Int {
    fn from(v: i32) -> Self {
        Int::Small(v as i64)
    }
}
impl From<BigInt> for Int {
    fn from(v: BigInt) -> Self {
        Int::from_big(v)
    }
}

impl fmt::Display for Int {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Int::Small(s) => write!(f, "{s}"),
            Int::Big(b) => write!(f, "{b}"),
        }
    }
}
impl fmt::Debug for Int {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl FromStr for Int {
    type Err = crate::Error;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        BigInt::from_str(t)
            .map(Int::from_big)
            .map_err(|_| crate::Error::Parse(format!("'{s}' is not an integer")))
    }
}

crate::ring_ops!(Int);

impl serde::Serialize for Int {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_string())
    }
}
impl<'de> serde::Deserialize<'de> for Int {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}
