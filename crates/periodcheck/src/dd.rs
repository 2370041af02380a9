//! Double-double arithmetic: an unevaluated sum `hi + lo` of two `f64` with
//! `|lo| <= ulp(hi)/2`, about 106 significant bits (32 decimal digits). The algorithms are
//! the classical error-free transformations (Dekker, Knuth; Hida, Li & Bailey's QD library):
//! `two_sum`, `two_prod` through a fused multiply-add, and Newton corrections for division
//! and square root. No external library.

use crate::float::Real;
use std::cmp::Ordering;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A double-double number `hi + lo`.
#[derive(Clone, Copy, Debug, Default)]
pub struct DD {
    pub hi: f64,
    pub lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl DD {
    pub const fn new(hi: f64, lo: f64) -> DD {
        DD { hi, lo }
    }
    /// `hi + lo` renormalised.
    pub fn from_sum(a: f64, b: f64) -> DD {
        let (s, e) = two_sum(a, b);
        DD { hi: s, lo: e }
    }
    /// The exact product of two doubles.
    pub fn from_prod(a: f64, b: f64) -> DD {
        let (p, e) = two_prod(a, b);
        DD { hi: p, lo: e }
    }
    /// The largest integer not above `self`.
    pub fn floor(self) -> DD {
        let f = self.hi.floor();
        if f == self.hi {
            let (s, e) = quick_two_sum(f, self.lo.floor());
            DD { hi: s, lo: e }
        } else {
            DD { hi: f, lo: 0.0 }
        }
    }
    /// `10^k` (exact for `|k| <= 45`; beyond, correct to working precision).
    pub fn pow10(k: i32) -> DD {
        let p = DD::from_f64(10.0).powi(k.unsigned_abs());
        if k < 0 {
            DD::from_f64(1.0) / p
        } else {
            p
        }
    }
}

impl Add for DD {
    type Output = DD;
    #[inline]
    fn add(self, b: DD) -> DD {
        let (s1, s2) = two_sum(self.hi, b.hi);
        let (t1, t2) = two_sum(self.lo, b.lo);
        let (s1, s2) = quick_two_sum(s1, s2 + t1);
        let (hi, lo) = quick_two_sum(s1, s2 + t2);
        DD { hi, lo }
    }
}

impl Neg for DD {
    type Output = DD;
    #[inline]
    fn neg(self) -> DD {
        DD {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for DD {
    type Output = DD;
    #[inline]
    fn sub(self, b: DD) -> DD {
        self + (-b)
    }
}

impl Mul for DD {
    type Output = DD;
    #[inline]
    fn mul(self, b: DD) -> DD {
        let (p1, p2) = two_prod(self.hi, b.hi);
        let p2 = p2 + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p1, p2);
        DD { hi, lo }
    }
}

impl Div for DD {
    type Output = DD;
    #[inline]
    fn div(self, b: DD) -> DD {
        let q1 = self.hi / b.hi;
        let r = self - b * DD::from_f64(q1);
        let q2 = r.hi / b.hi;
        let r = r - b * DD::from_f64(q2);
        let q3 = r.hi / b.hi;
        let (q1, q2) = quick_two_sum(q1, q2);
        DD { hi: q1, lo: q2 } + DD::from_f64(q3)
    }
}

impl AddAssign for DD {
    fn add_assign(&mut self, b: DD) {
        *self = *self + b;
    }
}
impl SubAssign for DD {
    fn sub_assign(&mut self, b: DD) {
        *self = *self - b;
    }
}
impl MulAssign for DD {
    fn mul_assign(&mut self, b: DD) {
        *self = *self * b;
    }
}

impl PartialEq for DD {
    fn eq(&self, o: &DD) -> bool {
        self.hi == o.hi && self.lo == o.lo
    }
}

impl PartialOrd for DD {
    fn partial_cmp(&self, o: &DD) -> Option<Ordering> {
        match self.hi.partial_cmp(&o.hi) {
            Some(Ordering::Equal) => self.lo.partial_cmp(&o.lo),
            c => c,
        }
    }
}

impl std::fmt::Display for DD {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.to_sci())
    }
}

impl Real for DD {
    const NAME: &'static str = "dd";
    const DIGITS: usize = 32;
    const UNIT_ROUNDOFF: f64 = 1.0 / 81129638414606681695789005144064.0; // 2^-106
    const GBS_STAGES: usize = 13;
    const GBS_RTOL: f64 = 1e-29;
    #[inline]
    fn from_f64(x: f64) -> Self {
        DD { hi: x, lo: 0.0 }
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
    fn sqrt(self) -> Self {
        if self.hi <= 0.0 {
            return DD::from_f64(if self.hi == 0.0 { 0.0 } else { f64::NAN });
        }
        let x = 1.0 / self.hi.sqrt();
        let ax = self.hi * x;
        let corr = (self - DD::from_prod(ax, ax)).hi * (x * 0.5);
        DD::from_sum(ax, corr)
    }
    fn pi() -> Self {
        DD::new(std::f64::consts::PI, 1.2246467991473532e-16)
    }
    fn abs(self) -> Self {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }
    fn decimal_digits(self, n: usize) -> (Vec<u8>, i32) {
        let x = self.abs();
        let mut e = x.hi.log10().floor() as i32;
        let mut r = x / DD::pow10(e);
        while r.hi >= 10.0 {
            r = r / DD::from_f64(10.0);
            e += 1;
        }
        while r.hi < 1.0 {
            r *= DD::from_f64(10.0);
            e -= 1;
        }
        // n digits plus a guard digit; errors make digits fall slightly out of 0..=9, fixed
        // by carrying below
        let mut d: Vec<i64> = Vec::with_capacity(n + 1);
        for _ in 0..=n {
            let f = r.floor();
            d.push(f.to_f64() as i64);
            r = (r - f) * DD::from_f64(10.0);
        }
        // round half up on the guard digit (and what follows)
        let up = d[n] * 10 + (r.to_f64().floor() as i64) >= 50;
        d.truncate(n);
        if up {
            d[n - 1] += 1;
        }
        for k in (1..n).rev() {
            while d[k] >= 10 {
                d[k] -= 10;
                d[k - 1] += 1;
            }
            while d[k] < 0 {
                d[k] += 10;
                d[k - 1] -= 1;
            }
        }
        if d[0] >= 10 {
            d[0] -= 10;
            d.insert(0, 1);
            d.truncate(n);
            e += 1;
        }
        (d.into_iter().map(|v| v as u8).collect(), e)
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        let s = s.trim();
        let (neg, body) = match s.strip_prefix('-') {
            Some(b) => (true, b),
            None => (false, s.strip_prefix('+').unwrap_or(s)),
        };
        let (mant, exp) = match body.find(['e', 'E']) {
            Some(i) => (&body[..i], body[i + 1..].parse::<i32>().ok()?),
            None => (body, 0),
        };
        let (ip, fp) = mant.split_once('.').unwrap_or((mant, ""));
        if ip.is_empty() && fp.is_empty() {
            return None;
        }
        if !ip.bytes().chain(fp.bytes()).all(|b| b.is_ascii_digit()) {
            return None;
        }
        let mut acc = DD::from_f64(0.0);
        for b in ip.bytes().chain(fp.bytes()) {
            acc = acc * DD::from_f64(10.0) + DD::from_f64((b - b'0') as f64);
        }
        let k = exp.checked_sub(fp.len() as i32)?;
        if !(-400..=400).contains(&k) {
            return None;
        }
        let v = if k >= 0 {
            acc * DD::pow10(k)
        } else {
            acc / DD::pow10(-k)
        };
        if !v.is_finite() {
            return None;
        }
        Some(if neg { -v } else { v })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::{Field, Rat, Ring};

    /// The exact rational value of a double.
    fn exact(x: f64) -> Rat {
        if x == 0.0 {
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
        Rat::from(m).mul(&Rat::from(2).powi(e).unwrap())
    }
    fn exact_dd(x: DD) -> Rat {
        exact(x.hi).add(&exact(x.lo))
    }
    /// |x - want| / |want| in units of 2^-104.
    fn rel_err(x: DD, want: &Rat) -> f64 {
        let d = exact_dd(x).sub(want).div(want).unwrap();
        kamnf_poly::ToF64::to_f64(&d).abs() * 2f64.powi(104)
    }

    #[test]
    fn arithmetic_matches_exact_rationals() {
        let third = DD::from_f64(1.0) / DD::from_f64(3.0);
        assert!(rel_err(third, &"1/3".parse().unwrap()) < 1.0);
        let a = DD::from_f64(2.0).sqrt();
        // a^2 = 2 to within a few units of 2^-104
        assert!(rel_err(a * a, &Rat::from(2)) < 4.0);
        let x = DD::parse_decimal("0.1").unwrap();
        assert!(rel_err(x, &"1/10".parse().unwrap()) < 1.0);
        let y = DD::from_f64(7.0) / DD::from_f64(11.0) + DD::from_f64(1.0) / DD::from_f64(13.0);
        assert!(rel_err(y, &"102/143".parse().unwrap()) < 2.0);
        let z = (DD::from_f64(1.0) / DD::from_f64(3.0)) * DD::from_f64(3.0) - DD::from_f64(1.0);
        assert!(z.abs().to_f64() < 1e-31);
        // subtraction of nearly equal numbers keeps the low word
        let u = DD::from_sum(1.0, 1e-20) - DD::from_f64(1.0);
        assert!((u.to_f64() - 1e-20).abs() < 1e-36);
    }

    #[test]
    fn pi_and_digits() {
        let pi = DD::pi();
        assert_eq!(pi.to_sci(), "3.1415926535897932384626433832795e0");
        assert_eq!(pi.to_fixed(30), "3.141592653589793238462643383280");
        let v = DD::parse_decimal("-12345.678901234567890123456789").unwrap();
        assert_eq!(v.to_fixed(24), "-12345.678901234567890123456789");
        assert_eq!(DD::parse_decimal("9.99999").unwrap().to_fixed(3), "10.000");
        assert_eq!(
            DD::parse_decimal("1e-3").unwrap().to_sci(),
            "1.0000000000000000000000000000000e-3"
        );
        assert!(DD::parse_decimal("1.2.3").is_none());
        assert!(DD::parse_decimal("abc").is_none());
        assert!(DD::parse_decimal("").is_none());
    }

    #[test]
    fn sqrt5_over_2() {
        let f1 = DD::from_f64(5.0).sqrt() / DD::from_f64(2.0);
        // 4 (f1 - 1)(f1 + 1) = 1 to working precision
        let m = DD::from_f64(4.0) * (f1 - DD::from_f64(1.0)) * (f1 + DD::from_f64(1.0));
        assert!((m - DD::from_f64(1.0)).abs().to_f64() < 1e-31);
        assert_eq!(f1.to_fixed(30), "1.118033988749894848204586834366");
    }
}
