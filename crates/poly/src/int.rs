//! Z: exact integers that stay in a machine word until they outgrow it.
//!
//! Most coefficients met in normal-form work fit in an `i64` at first and grow later, so the
//! small case is an unboxed `i64` and only overflow moves a value to a [`BigInt`].

use crate::ring::{Ring, ToF64};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Num, Signed, ToPrimitive};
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

/// The gcd of two big values by dashu's Lehmer gcd: num-bigint's binary gcd shifts its
/// operands bit by bit, and was 75-80 % of the symbolic normal form's samples (issue 15).
/// The conversions both ways copy the words, linear against the gcd's quadratic time.
fn big_gcd(a: &BigInt, b: &BigInt) -> BigInt {
    use dashu_int::ops::Gcd;
    let to = |x: &BigInt| dashu_int::UBig::from_words(&x.magnitude().to_u64_digits());
    let g = to(a).gcd(to(b));
    let digits: Vec<u32> = g
        .as_words()
        .iter()
        .flat_map(|&w| [w as u32, (w >> 32) as u32])
        .collect();
    BigInt::from_biguint(num_bigint::Sign::Plus, num_bigint::BigUint::new(digits))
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
    /// The sign as a machine word: -1, 0 or 1 (the one place the sign is read; the
    /// [`num_traits::Signed`] methods `signum`, `abs`, `is_negative` and `is_positive` go
    /// through it).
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
    /// Greatest common divisor, non-negative; gcd(0, 0) = 0.
    pub fn gcd(&self, other: &Int) -> Int {
        match (self, other) {
            (Int::Small(a), Int::Small(b)) => {
                let g = a.unsigned_abs().gcd(&b.unsigned_abs());
                Int::from_i128(g as i128)
            }
            // a big and a machine word: one remainder by the word, then machine gcd (the
            // binary gcd on big integers shifts the big operand word by word)
            (Int::Big(b), Int::Small(s)) | (Int::Small(s), Int::Big(b)) if *s != 0 => {
                let m = s.unsigned_abs();
                let r = (b % m)
                    .magnitude()
                    .to_u64()
                    .expect("remainder below a word");
                Int::from_i128(m.gcd(&r) as i128)
            }
            (Int::Big(a), Int::Big(b)) => Int::from_big(big_gcd(a, b)),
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
    /// The exponent of the largest power of 2 dividing `self`; `None` for zero.
    pub fn trailing_zeros(&self) -> Option<u64> {
        match self {
            Int::Small(0) => None,
            Int::Small(s) => Some(s.trailing_zeros() as u64),
            Int::Big(b) => b.trailing_zeros(),
        }
    }
    /// `self / 2^k`, for `self` divisible by `2^k`.
    pub fn shr_exact(&self, k: u64) -> Int {
        debug_assert!(self.is_zero() || self.trailing_zeros().is_some_and(|t| t >= k));
        match self {
            Int::Small(s) => Int::Small(s >> k.min(63)),
            Int::Big(b) => Int::from_big(b >> k),
        }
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
            // by reference: one allocation for the result, none for the operands
            (Int::Small(a), Int::Big(b)) | (Int::Big(b), Int::Small(a)) => Int::from_big(b + *a),
            (Int::Big(a), Int::Big(b)) => Int::from_big(a + b),
        }
    }
    fn sub(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (Int::Small(a), Int::Small(b)) => match a.checked_sub(*b) {
                Some(s) => Int::Small(s),
                None => Int::Big(BigInt::from(*a as i128 - *b as i128)),
            },
            (Int::Small(a), Int::Big(b)) => Int::from_big(*a - b),
            (Int::Big(a), Int::Small(b)) => Int::from_big(a - *b),
            (Int::Big(a), Int::Big(b)) => Int::from_big(a - b),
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
    fn add_assign(&mut self, rhs: &Self) {
        // in place when self is big: no allocation unless the value grows a word
        if let Int::Big(a) = self {
            match rhs {
                Int::Big(b) => *a += b,
                Int::Small(b) => *a += *b,
            }
            if let Some(v) = a.to_i64() {
                *self = Int::Small(v);
            }
        } else {
            *self = Ring::add(self, rhs);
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

/// Parses an optional sign and decimal digits, nothing else (no `_` separators), so that a
/// number reads the same as an integer, a fraction or a decimal.
impl FromStr for Int {
    type Err = crate::Error;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        let digits = t.strip_prefix(['-', '+']).unwrap_or(t);
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(crate::Error::Parse(format!("'{s}' is not an integer")));
        }
        BigInt::from_str(t)
            .map(Int::from_big)
            .map_err(|_| crate::Error::Parse(format!("'{s}' is not an integer")))
    }
}

crate::ring_ops!(Int);

/// `zero`, `one`, `is_zero`, `is_one` by name: both [`Ring`] and num-traits' `Zero` and `One`
/// have them, and code that imports both traits would otherwise have to say which.
impl Int {
    pub fn zero() -> Int {
        Int::Small(0)
    }
    pub fn one() -> Int {
        Int::Small(1)
    }
    pub fn is_zero(&self) -> bool {
        Ring::is_zero(self)
    }
    pub fn is_one(&self) -> bool {
        Ring::is_one(self)
    }
}

// num-traits: so that generic code (`T: Num + Signed`) takes `Int`; every method goes
// through the `Ring` operations above.
impl num_traits::Zero for Int {
    fn zero() -> Int {
        Int::Small(0)
    }
    fn is_zero(&self) -> bool {
        Ring::is_zero(self)
    }
}
impl num_traits::One for Int {
    fn one() -> Int {
        Int::Small(1)
    }
    fn is_one(&self) -> bool {
        Ring::is_one(self)
    }
}

/// Truncating division, as on machine integers and `BigInt`; panics on a zero divisor (use
/// [`Int::div_rem`] to get `None` instead).
impl std::ops::Div for Int {
    type Output = Int;
    fn div(self, d: Int) -> Int {
        self.div_rem(&d).expect("Int division by zero").0
    }
}
/// The remainder of truncating division (the sign of the dividend); panics on a zero divisor.
impl std::ops::Rem for Int {
    type Output = Int;
    fn rem(self, d: Int) -> Int {
        self.div_rem(&d).expect("Int remainder by zero").1
    }
}

impl Num for Int {
    type FromStrRadixErr = crate::Error;
    /// Decimal through [`FromStr`] (no `_` separators); other radices (2 to 36) by `BigInt`.
    fn from_str_radix(s: &str, radix: u32) -> Result<Int, crate::Error> {
        if radix == 10 {
            return s.parse();
        }
        let bad = || crate::Error::Parse(format!("'{s}' is not an integer in base {radix}"));
        if !(2..=36).contains(&radix) || s.contains('_') {
            return Err(bad());
        }
        BigInt::from_str_radix(s, radix)
            .map(Int::from_big)
            .map_err(|_| bad())
    }
}

impl Signed for Int {
    fn abs(&self) -> Int {
        if self.signum() < 0 {
            Ring::neg(self)
        } else {
            self.clone()
        }
    }
    /// `max(self - other, 0)`.
    fn abs_sub(&self, other: &Int) -> Int {
        let d = Ring::sub(self, other);
        if d.signum() > 0 {
            d
        } else {
            Int::Small(0)
        }
    }
    fn signum(&self) -> Int {
        Int::Small(Int::signum(self) as i64)
    }
    fn is_positive(&self) -> bool {
        Int::signum(self) > 0
    }
    fn is_negative(&self) -> bool {
        Int::signum(self) < 0
    }
}

crate::serde_via_string!(Int);

#[cfg(test)]
mod tests {
    use super::*;

    /// The machine-word shortcuts (big and small gcd, in-place sums, shifts) against BigInt.
    #[test]
    fn shortcuts_agree_with_big_integers() {
        let vals: Vec<Int> = [
            "0",
            "1",
            "-6",
            "9223372036854775807",
            "-9223372036854775808",
            "340282366920938463463374607431768211456",
            "-1237940039285380274899124224",
            "12345678901234567890123456789000",
        ]
        .iter()
        .map(|s| s.parse().unwrap())
        .collect();
        for a in &vals {
            for b in &vals {
                let (x, y) = (a.to_big(), b.to_big());
                assert_eq!(a.gcd(b), Int::from_big(num_integer::Integer::gcd(&x, &y)));
                assert_eq!(Ring::add(a, b), Int::from_big(&x + &y));
                assert_eq!(Ring::sub(a, b), Int::from_big(&x - &y));
                let mut c = a.clone();
                c.add_assign(b);
                assert_eq!(c, Int::from_big(&x + &y));
            }
            if let Some(t) = a.trailing_zeros() {
                assert_eq!(a.shr_exact(t), Int::from_big(a.to_big() >> t));
                assert_eq!(a.shr_exact(t).trailing_zeros(), Some(0));
            }
        }
    }
}
