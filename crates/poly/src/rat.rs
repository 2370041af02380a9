//! Q: exact rationals, in lowest terms, in machine words until they outgrow them.

use crate::int::Int;
use crate::ring::{Field, Ring, ToF64};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{Num, Signed, ToPrimitive};
use std::cmp::Ordering;
use std::fmt;
use std::str::FromStr;

/// An exact rational number in lowest terms with a positive denominator.
///
/// Invariant: `Big` never holds a value whose numerator and denominator both fit in an `i64`,
/// so derived equality is value equality.
///
/// ```
/// use kamnf_poly::{Rat, Field};
/// let a: Rat = "3/4".parse().unwrap();
/// let b: Rat = "0.25".parse().unwrap();
/// assert_eq!((&a + &b).to_string(), "1");
/// assert_eq!(a.div(&b).unwrap(), Rat::from(3));
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub enum Rat {
    /// numerator, denominator > 0, coprime
    Small(i64, i64),
    Big(BigRational),
}

fn gcd_u128(a: u128, b: u128) -> u128 {
    a.gcd(&b)
}

impl Rat {
    /// `n / d` in lowest terms; `None` when `d` is zero.
    pub fn new(n: Int, d: Int) -> Option<Rat> {
        if d.is_zero() {
            return None;
        }
        Some(match (&n, &d) {
            (Int::Small(a), Int::Small(b)) => Rat::from_i128(*a as i128, *b as i128),
            // through Int::gcd (a big value against a word by one remainder; two big values
            // by dashu's gcd), not BigRational's binary gcd
            _ => {
                let g = n.gcd(&d);
                let (n, d) = if g.is_one() {
                    (n, d)
                } else {
                    (n.div_exact(&g), d.div_exact(&g))
                };
                if d.is_negative() {
                    Rat::from_reduced(n.neg(), d.neg())
                } else {
                    Rat::from_reduced(n, d)
                }
            }
        })
    }
    /// `n / d` reduced, for `d != 0`, from 128-bit intermediates.
    fn from_i128(mut n: i128, mut d: i128) -> Rat {
        if d < 0 {
            n = -n;
            d = -d;
        }
        let g = gcd_u128(n.unsigned_abs(), d as u128) as i128;
        if g > 1 {
            n /= g;
            d /= g;
        }
        match (i64::try_from(n), i64::try_from(d)) {
            (Ok(a), Ok(b)) => Rat::Small(a, b),
            _ => Rat::Big(BigRational::new_raw(BigInt::from(n), BigInt::from(d))),
        }
    }
    /// `n / d` for coprime `n` and `d > 0`, without a gcd.
    fn from_reduced(n: Int, d: Int) -> Rat {
        match (&n, &d) {
            (Int::Small(a), Int::Small(b)) => Rat::Small(*a, *b),
            _ => Rat::Big(BigRational::new_raw(n.to_big(), d.to_big())),
        }
    }
    /// `a/b + c/d` by Henrici's method: only gcds of denominators and one with their gcd,
    /// never of the full-size sum against the product of the denominators; each gcd through
    /// [`Int::gcd`], which takes a big and a machine word by one remainder (the binary gcd
    /// of big integers would shift the big operand bit by bit, even against 1).
    fn add_general(&self, rhs: &Rat) -> Rat {
        let (a, b, c, d) = (self.numer(), self.denom(), rhs.numer(), rhs.denom());
        if b == d {
            let t = a.add(&c);
            let g = t.gcd(&b);
            return if g.is_one() {
                Rat::from_reduced(t, b)
            } else {
                Rat::from_reduced(t.div_exact(&g), b.div_exact(&g))
            };
        }
        let g = b.gcd(&d);
        if g.is_one() {
            return Rat::from_reduced(a.mul(&d).add(&c.mul(&b)), b.mul(&d));
        }
        let (bg, dg) = (b.div_exact(&g), d.div_exact(&g));
        let t = a.mul(&dg).add(&c.mul(&bg));
        let g2 = t.gcd(&g);
        if g2.is_one() {
            Rat::from_reduced(t, bg.mul(&d))
        } else {
            Rat::from_reduced(t.div_exact(&g2), bg.mul(&d.div_exact(&g2)))
        }
    }
    /// `(a/b)(c/d)` with the cross gcds `gcd(a, d)`, `gcd(c, b)` (the result is then in
    /// lowest terms), through [`Int::gcd`].
    fn mul_general(&self, rhs: &Rat) -> Rat {
        let (a, b, c, d) = (self.numer(), self.denom(), rhs.numer(), rhs.denom());
        let (g1, g2) = (a.gcd(&d), c.gcd(&b));
        let div = |x: Int, g: &Int| if g.is_one() { x } else { x.div_exact(g) };
        let n = div(a, &g1).mul(&div(c, &g2));
        let m = div(b, &g2).mul(&div(d, &g1));
        Rat::from_reduced(n, m)
    }
    /// Canonical form of an already reduced big rational.
    pub fn from_big(r: BigRational) -> Rat {
        match (r.numer().to_i64(), r.denom().to_i64()) {
            (Some(a), Some(b)) => Rat::Small(a, b),
            _ => Rat::Big(r),
        }
    }
    pub fn to_big(&self) -> BigRational {
        match self {
            Rat::Small(a, b) => BigRational::new_raw(BigInt::from(*a), BigInt::from(*b)),
            Rat::Big(r) => r.clone(),
        }
    }
    pub fn from_int(n: Int) -> Rat {
        match n {
            Int::Small(a) => Rat::Small(a, 1),
            Int::Big(b) => Rat::Big(BigRational::from_integer(b)),
        }
    }
    pub fn numer(&self) -> Int {
        match self {
            Rat::Small(a, _) => Int::Small(*a),
            Rat::Big(r) => Int::from_big(r.numer().clone()),
        }
    }
    pub fn denom(&self) -> Int {
        match self {
            Rat::Small(_, b) => Int::Small(*b),
            Rat::Big(r) => Int::from_big(r.denom().clone()),
        }
    }
    pub fn is_integer(&self) -> bool {
        match self {
            Rat::Small(_, b) => *b == 1,
            Rat::Big(r) => r.is_integer(),
        }
    }
    /// The sign as a machine word: -1, 0 or 1 (the one place the sign is read; the
    /// [`num_traits::Signed`] methods `signum`, `abs`, `is_negative` and `is_positive` go
    /// through it).
    pub fn signum(&self) -> i32 {
        match self {
            Rat::Small(a, _) => a.signum() as i32,
            Rat::Big(r) => {
                if r.is_negative() {
                    -1
                } else {
                    1
                }
            }
        }
    }
    /// The largest integer not above `self`.
    pub fn floor(&self) -> Int {
        Int::from_big(self.to_big().floor().to_integer())
    }
    /// `self^e` for any integer `e`; `None` for a negative power of zero, or an exponent
    /// past `u32::MAX` (whose result could not be stored anyway unless it is 0 or ±1).
    pub fn powi(&self, e: i64) -> Option<Rat> {
        let p = Ring::pow(self, u32::try_from(e.unsigned_abs()).ok()?);
        if e < 0 {
            p.inv()
        } else {
            Some(p)
        }
    }
    /// The largest rational `g >= 0` with `self / g` and `o / g` both integers: the gcd of
    /// the numerators over the lcm of the denominators (`gcd(0, x) = |x|`).
    pub fn gcd(&self, o: &Rat) -> Rat {
        Rat::new(self.numer().gcd(&o.numer()), self.denom().lcm(&o.denom()))
            .expect("the lcm of denominators is positive")
    }
    /// Multiplies by an integer.
    pub fn mul_int(&self, k: &Int) -> Rat {
        Ring::mul(self, &Rat::from_int(k.clone()))
    }
}

impl Ring for Rat {
    fn zero() -> Self {
        Rat::Small(0, 1)
    }
    fn one() -> Self {
        Rat::Small(1, 1)
    }
    fn is_zero(&self) -> bool {
        matches!(self, Rat::Small(0, _))
    }
    fn is_one(&self) -> bool {
        matches!(self, Rat::Small(1, 1))
    }
    fn from_i64(n: i64) -> Self {
        Rat::Small(n, 1)
    }
    fn add(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (Rat::Small(a, 1), Rat::Small(c, 1)) => match a.checked_add(*c) {
                Some(s) => Rat::Small(s, 1),
                None => Rat::from_i128(*a as i128 + *c as i128, 1),
            },
            (Rat::Small(a, b), Rat::Small(c, d)) => {
                let (a, b, c, d) = (*a as i128, *b as i128, *c as i128, *d as i128);
                if b == d {
                    Rat::from_i128(a + c, b)
                } else {
                    Rat::from_i128(a * d + c * b, b * d)
                }
            }
            // integers need no gcd (BigRational would run one against the denominator 1)
            _ if self.is_integer() && rhs.is_integer() => {
                Rat::from_int(Ring::add(&self.numer(), &rhs.numer()))
            }
            _ if rhs.is_zero() => self.clone(),
            _ if self.is_zero() => rhs.clone(),
            _ => self.add_general(rhs),
        }
    }
    fn sub(&self, rhs: &Self) -> Self {
        self.add(&rhs.neg())
    }
    fn mul(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (Rat::Small(a, 1), Rat::Small(c, 1)) => match a.checked_mul(*c) {
                Some(s) => Rat::Small(s, 1),
                None => Rat::from_i128(*a as i128 * *c as i128, 1),
            },
            (Rat::Small(a, b), Rat::Small(c, d)) => {
                // cross-cancel so the product is already in lowest terms
                let g1 = a.unsigned_abs().gcd(&d.unsigned_abs()).max(1) as i128;
                let g2 = c.unsigned_abs().gcd(&b.unsigned_abs()).max(1) as i128;
                let n = (*a as i128 / g1) * (*c as i128 / g2);
                let m = (*b as i128 / g2) * (*d as i128 / g1);
                match (i64::try_from(n), i64::try_from(m)) {
                    (Ok(x), Ok(y)) => Rat::Small(x, y),
                    _ => Rat::Big(BigRational::new_raw(BigInt::from(n), BigInt::from(m))),
                }
            }
            _ if self.is_integer() && rhs.is_integer() => {
                Rat::from_int(Ring::mul(&self.numer(), &rhs.numer()))
            }
            _ if self.is_zero() || rhs.is_zero() => Rat::zero(),
            _ => self.mul_general(rhs),
        }
    }
    fn neg(&self) -> Self {
        match self {
            Rat::Small(a, b) => match a.checked_neg() {
                Some(s) => Rat::Small(s, *b),
                None => Rat::from_i128(-(*a as i128), *b as i128),
            },
            Rat::Big(r) => Rat::from_big(-r),
        }
    }
    fn poly_mul(
        a: crate::mpoly::TermsRef<'_, Self>,
        b: crate::mpoly::TermsRef<'_, Self>,
        layout: &crate::mpoly::Layout,
    ) -> crate::mpoly::Terms<Self> {
        crate::mpoly::kernel::mul_rat(a, b, layout)
    }
}

impl Field for Rat {
    fn inv(&self) -> Option<Self> {
        match self {
            Rat::Small(0, _) => None,
            Rat::Small(a, b) => Some(if *a < 0 {
                Rat::from_i128(-(*b as i128), -(*a as i128))
            } else {
                Rat::Small(*b, *a)
            }),
            Rat::Big(r) => Some(Rat::from_big(r.recip())),
        }
    }
}

impl ToF64 for Rat {
    fn to_f64(&self) -> f64 {
        match self {
            Rat::Small(a, b) => *a as f64 / *b as f64,
            Rat::Big(r) => r.to_f64().unwrap_or(f64::NAN),
        }
    }
}

impl PartialOrd for Rat {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Rat {
    fn cmp(&self, other: &Self) -> Ordering {
        match (self, other) {
            (Rat::Small(a, b), Rat::Small(c, d)) => {
                (*a as i128 * *d as i128).cmp(&(*c as i128 * *b as i128))
            }
            _ => self.to_big().cmp(&other.to_big()),
        }
    }
}

impl From<i64> for Rat {
    fn from(v: i64) -> Self {
        Rat::Small(v, 1)
    }
}
impl From<i32> for Rat {
    fn from(v: i32) -> Self {
        Rat::Small(v as i64, 1)
    }
}
impl From<Int> for Rat {
    fn from(v: Int) -> Self {
        Rat::from_int(v)
    }
}

impl fmt::Display for Rat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rat::Small(a, 1) => write!(f, "{a}"),
            Rat::Small(a, b) => write!(f, "{a}/{b}"),
            Rat::Big(r) if r.is_integer() => write!(f, "{}", r.numer()),
            Rat::Big(r) => write!(f, "{}/{}", r.numer(), r.denom()),
        }
    }
}
impl fmt::Debug for Rat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

/// Parses `7`, `-3/4` and exact decimals such as `0.5` or `-1.25e-3`.
impl FromStr for Rat {
    type Err = crate::Error;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || {
            crate::Error::Parse(format!(
                "'{s}' is not a rational number (write p/q or a decimal)"
            ))
        };
        let t = s.trim();
        if t.is_empty() {
            return Err(bad());
        }
        if let Some((n, d)) = t.split_once('/') {
            let n: Int = n.trim().parse().map_err(|_| bad())?;
            let d: Int = d.trim().parse().map_err(|_| bad())?;
            return Rat::new(n, d)
                .ok_or_else(|| crate::Error::Parse(format!("'{s}' has a zero denominator")));
        }
        let (mant, exp) = match t.find(['e', 'E']) {
            Some(i) => (&t[..i], t[i + 1..].parse::<i32>().map_err(|_| bad())?),
            None => (t, 0),
        };
        let (neg, body) = match mant.strip_prefix('-') {
            Some(b) => (true, b),
            None => (false, mant.strip_prefix('+').unwrap_or(mant)),
        };
        let (ip, fp) = body.split_once('.').unwrap_or((body, ""));
        if (ip.is_empty() && fp.is_empty())
            || !ip.chars().chain(fp.chars()).all(|c| c.is_ascii_digit())
        {
            return Err(bad());
        }
        if exp.unsigned_abs() > 10_000 {
            return Err(bad());
        }
        let digits: BigInt = format!("{ip}{fp}").parse().map_err(|_| bad())?;
        let scale = exp as i64 - fp.len() as i64;
        let ten = BigInt::from(10);
        let mut r = BigRational::from_integer(digits);
        if scale >= 0 {
            r *= num_traits::pow(ten, scale as usize);
        } else {
            r /= num_traits::pow(ten, (-scale) as usize);
        }
        if neg {
            r = -r;
        }
        if num_traits::Zero::is_zero(&r) {
            return Ok(Rat::zero());
        }
        Ok(Rat::from_big(r))
    }
}

crate::ring_ops!(Rat);

/// `zero`, `one`, `is_zero`, `is_one` by name: both [`Ring`] and num-traits' `Zero` and `One`
/// have them, and code that imports both traits would otherwise have to say which.
impl Rat {
    pub fn zero() -> Rat {
        Rat::Small(0, 1)
    }
    pub fn one() -> Rat {
        Rat::Small(1, 1)
    }
    pub fn is_zero(&self) -> bool {
        Ring::is_zero(self)
    }
    pub fn is_one(&self) -> bool {
        Ring::is_one(self)
    }
}

// num-traits: so that generic code (`T: Num + Signed`) takes `Rat`; every method goes
// through the `Ring` and `Field` operations above.
impl num_traits::Zero for Rat {
    fn zero() -> Rat {
        Rat::Small(0, 1)
    }
    fn is_zero(&self) -> bool {
        Ring::is_zero(self)
    }
}
impl num_traits::One for Rat {
    fn one() -> Rat {
        Rat::Small(1, 1)
    }
    fn is_one(&self) -> bool {
        Ring::is_one(self)
    }
}

/// Exact division; panics on a zero divisor (use [`Field::div`] to get `None` instead).
impl std::ops::Div for Rat {
    type Output = Rat;
    fn div(self, d: Rat) -> Rat {
        Field::div(&self, &d).expect("Rat division by zero")
    }
}
/// `self - d * trunc(self / d)`, as `BigRational`; panics on a zero divisor.
impl std::ops::Rem for Rat {
    type Output = Rat;
    fn rem(self, d: Rat) -> Rat {
        let q = Field::div(&self, &d).expect("Rat remainder by zero");
        let t = Rat::from_big(q.to_big().trunc());
        Ring::sub(&self, &Ring::mul(&d, &t))
    }
}

impl Num for Rat {
    type FromStrRadixErr = crate::Error;
    /// Decimal through [`FromStr`] (integers, fractions, decimals); other radices (2 to 36)
    /// `n` or `n/d` by `BigRational`.
    fn from_str_radix(s: &str, radix: u32) -> Result<Rat, crate::Error> {
        if radix == 10 {
            return s.parse();
        }
        let bad = || crate::Error::Parse(format!("'{s}' is not a rational in base {radix}"));
        if !(2..=36).contains(&radix) || s.contains('_') {
            return Err(bad());
        }
        BigRational::from_str_radix(s, radix)
            .map(Rat::from_big)
            .map_err(|_| bad())
    }
}

impl Signed for Rat {
    fn abs(&self) -> Rat {
        if self.signum() < 0 {
            Ring::neg(self)
        } else {
            self.clone()
        }
    }
    /// `max(self - other, 0)`.
    fn abs_sub(&self, other: &Rat) -> Rat {
        let d = Ring::sub(self, other);
        if d.signum() > 0 {
            d
        } else {
            Rat::Small(0, 1)
        }
    }
    fn signum(&self) -> Rat {
        Rat::Small(Rat::signum(self) as i64, 1)
    }
    fn is_positive(&self) -> bool {
        Rat::signum(self) > 0
    }
    fn is_negative(&self) -> bool {
        Rat::signum(self) < 0
    }
}

crate::serde_via_string!(Rat);

#[cfg(test)]
mod tests {
    use super::*;

    /// The integer shortcuts of sums and products against BigRational, canonical forms
    /// included (a big sum that fits a word again is `Small`).
    #[test]
    fn integer_shortcuts_agree_with_big_rationals() {
        let vals: Vec<Rat> = [
            "0",
            "-3",
            "9223372036854775807",
            "-9223372036854775808",
            "340282366920938463463374607431768211456",
            "-340282366920938463463374607431768211455",
            "1/3",
            "-170141183460469231731687303715884105728/3",
        ]
        .iter()
        .map(|s| s.parse().unwrap())
        .collect();
        for a in &vals {
            for b in &vals {
                let (x, y) = (a.to_big(), b.to_big());
                assert_eq!(Ring::add(a, b), Rat::from_big(&x + &y), "{a} + {b}");
                assert_eq!(Ring::mul(a, b), Rat::from_big(&x * &y), "{a} * {b}");
            }
        }
    }
}
