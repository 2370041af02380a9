//! Double-double arithmetic: an unevaluated sum `hi + lo` of two `f64` with
//! `|lo| <= ulp(hi)/2`, about 106 significant bits (32 decimal digits). The algorithms are
//! the classical error-free transformations (Dekker, Knuth; Hida, Li & Bailey's QD library):
//! `two_sum`, `two_prod` through a fused multiply-add, and Newton corrections for division
//! and square root. No external library.
//!
//! The elementary functions follow the same sources: argument reduction by a constant split
//! into three doubles (Cody & Waite), then a Taylor series (exp, sin, cos, sinh), the
//! `atanh` series of the logarithm, and one Newton step for rational roots.

use super::Real;
use crate::Rat;
use num_traits::Signed;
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

/// ln 2 in three doubles (Cody & Waite splitting): `k * LN2[0]` is exact by `two_prod`.
const LN2: [f64; 3] = [
    std::f64::consts::LN_2,
    2.3190468138462996e-17,
    5.707708438416212e-34,
];
/// pi/2 in three doubles.
const PI_2: [f64; 3] = [
    std::f64::consts::FRAC_PI_2,
    6.123233995736766e-17,
    -1.4973849048591698e-33,
];

/// `x - k c` for the constant `c = c[0] + c[1] + c[2]`, each product `k c[i]` exact (`k` an
/// integer-valued double): the reduced argument keeps its relative accuracy even when most
/// of `x` cancels.
fn reduce(x: DD, k: f64, c: &[f64; 3]) -> DD {
    let mut r = x;
    for &ci in c {
        r -= DD::from_prod(k, ci);
    }
    r
}

impl DD {
    /// `self * 2^k` (exact unless it over- or underflows).
    pub fn ldexp(self, k: i64) -> DD {
        DD {
            hi: super::ldexp(self.hi, k),
            lo: super::ldexp(self.lo, k),
        }
    }
}

/// `e^x`: `x = k ln 2 + r` with `|r| <= ln 2 / 2`, `e^(r / 1024) - 1` by its Taylor series,
/// ten doublings `s -> s (s + 2)` (the `expm1` form keeps the small value's relative
/// accuracy), then the power of two (QD library, Hida, Li & Bailey 2001).
fn dd_exp(x: DD) -> DD {
    if x.hi.is_nan() {
        return x;
    }
    if x.hi > 709.79 {
        return DD::from_f64(f64::INFINITY);
    }
    if x.hi < -745.2 {
        return DD::from_f64(0.0);
    }
    let k = (x.hi / LN2[0]).round();
    let r = reduce(x, k, &LN2).ldexp(-10);
    let (mut term, mut s, mut n) = (r, r, 1.0);
    while term.abs().hi > 1e-40 {
        n += 1.0;
        term = term * r / DD::from_f64(n);
        s += term;
    }
    for _ in 0..10 {
        s = s * (s + DD::from_f64(2.0));
    }
    (s + DD::from_f64(1.0)).ldexp(k as i64)
}

/// `ln x`: `x = 2^k m` with `m` in `[1/sqrt 2, sqrt 2)`, `ln m = 2 atanh((m-1)/(m+1))` by
/// its odd series (`|t| <= 0.172`), plus `k ln 2`. No cancellation near `x = 1`, where `t`
/// is computed from `m - 1` exactly.
fn dd_ln(x: DD) -> DD {
    if x.hi.is_nan() || x.hi <= 0.0 {
        return DD::from_f64(if x.hi == 0.0 {
            f64::NEG_INFINITY
        } else {
            f64::NAN
        });
    }
    if x.hi.is_infinite() {
        return x;
    }
    let mut k = x.hi.log2().floor() as i64;
    let mut m = x.ldexp(-k);
    if m.hi > std::f64::consts::SQRT_2 {
        m = m.ldexp(-1);
        k += 1;
    } else if m.hi < std::f64::consts::FRAC_1_SQRT_2 {
        m = m.ldexp(1);
        k -= 1;
    }
    let one = DD::from_f64(1.0);
    let t = (m - one) / (m + one);
    let t2 = t * t;
    let (mut pow, mut sum, mut n) = (t, t, 1.0);
    while pow.abs().hi > 1e-36 * sum.abs().hi.max(1e-300) {
        pow *= t2;
        n += 2.0;
        sum += pow / DD::from_f64(n);
    }
    let ln2 = DD::from_sum(LN2[0], LN2[1]) + DD::from_f64(LN2[2]);
    sum.ldexp(1) + ln2 * DD::from_f64(k as f64)
}

/// `(sin x, cos x)`: `x = k pi/2 + r` with `|r| <= pi/4`, both Taylor series at `r`, and
/// the quadrant from `k mod 4`. Accurate for moderate `|x|` (the reduction constant carries
/// about 160 bits of pi/2).
fn sin_cos(x: DD) -> (DD, DD) {
    if !x.hi.is_finite() {
        let nan = DD::from_f64(f64::NAN);
        return (nan, nan);
    }
    let k = (x.hi / PI_2[0]).round();
    let r = reduce(x, k, &PI_2);
    let r2 = r * r;
    let (mut ts, mut s, mut tc, mut c, mut n) = (r, r, DD::from_f64(1.0), DD::from_f64(1.0), 0.0);
    while ts.abs().hi > 1e-36 || tc.abs().hi > 1e-36 {
        // tc = (-1)^j r^(2j)/(2j)!, ts = (-1)^j r^(2j+1)/(2j+1)!
        tc = -(tc * r2) / DD::from_f64((n + 1.0) * (n + 2.0));
        ts = -(ts * r2) / DD::from_f64((n + 2.0) * (n + 3.0));
        c += tc;
        s += ts;
        n += 2.0;
    }
    match (k.rem_euclid(4.0)) as i64 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `x^(p/q)`, `x > 0`: the `q`-th root by one Newton step from the double root
/// (`y <- y - (y^q - x) / (q y^(q-1))`, which doubles the 53 correct bits), then the `p`-th
/// power; exponents beyond 2^16 through `exp(r ln x)`.
fn dd_powr(x: DD, r: &Rat) -> DD {
    let one = DD::from_f64(1.0);
    if r.signum() == 0 {
        return one;
    }
    if x.hi == 0.0 && x.lo == 0.0 {
        return DD::from_f64(if r.is_negative() { f64::INFINITY } else { 0.0 });
    }
    if x.hi.is_nan() || x.hi <= 0.0 {
        return DD::from_f64(f64::NAN);
    }
    const SMALL: u64 = 1 << 16;
    let (p, q) = match (r.numer().as_i64(), r.denom().as_i64()) {
        (Some(p), Some(q)) if p.unsigned_abs() <= SMALL && q.unsigned_abs() <= SMALL => (p, q),
        _ => return dd_exp(DD::from_rat(r) * dd_ln(x)),
    };
    let root = if q == 1 {
        x
    } else {
        let q32 = q as u32;
        let y = DD::from_f64(x.hi.powf(1.0 / q as f64));
        let yq1 = y.powi(q32 - 1);
        y - (y * yq1 - x) / (DD::from_f64(q as f64) * yq1)
    };
    let v = root.powi(p.unsigned_abs() as u32);
    if p < 0 {
        one / v
    } else {
        v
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

// The same operations with a borrowed right operand, for code generic over working types
// that are not `Copy` (the multiprecision type of the period check).
macro_rules! by_ref {
    ($($tr:ident $f:ident $atr:ident $af:ident),*) => {$(
        impl $tr<&DD> for DD {
            type Output = DD;
            #[inline]
            fn $f(self, b: &DD) -> DD {
                $tr::$f(self, *b)
            }
        }
        impl $atr<&DD> for DD {
            #[inline]
            fn $af(&mut self, b: &DD) {
                $atr::$af(self, *b)
            }
        }
    )*};
}
by_ref!(
    Add add AddAssign add_assign,
    Sub sub SubAssign sub_assign,
    Mul mul MulAssign mul_assign
);
impl Div<&DD> for DD {
    type Output = DD;
    #[inline]
    fn div(self, b: &DD) -> DD {
        self / *b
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
    fn exp(self) -> Self {
        dd_exp(self)
    }
    fn ln(self) -> Self {
        dd_ln(self)
    }
    fn sin(self) -> Self {
        sin_cos(self).0
    }
    fn cos(self) -> Self {
        sin_cos(self).1
    }
    fn sinh(self) -> Self {
        if self.abs().hi < 1.0 {
            // no cancellation: the odd Taylor series directly
            let x2 = self * self;
            let (mut term, mut sum, mut k) = (self, self, 1.0);
            while term.abs().hi > 1e-36 * sum.abs().hi {
                term = term * x2 / DD::from_f64((k + 1.0) * (k + 2.0));
                sum += term;
                k += 2.0;
            }
            return sum;
        }
        let e = dd_exp(self);
        (e - DD::from_f64(1.0) / e) * DD::from_f64(0.5)
    }
    fn cosh(self) -> Self {
        let e = dd_exp(self);
        (e + DD::from_f64(1.0) / e) * DD::from_f64(0.5)
    }
    fn powr(self, r: &Rat) -> Self {
        dd_powr(self, r)
    }
    fn from_rat(r: &Rat) -> Self {
        let hi = super::round_rat(r);
        if !hi.is_finite() {
            return DD::from_f64(hi);
        }
        let rest = crate::Ring::sub(r, &super::exact_rat(hi));
        DD::from_sum(hi, super::round_rat(&rest))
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
    use crate::{Field, Rat};

    fn exact(x: f64) -> Rat {
        crate::real::exact_rat(x)
    }
    fn exact_dd(x: DD) -> Rat {
        exact(x.hi).add(&exact(x.lo))
    }
    /// |x - want| / |want| in units of 2^-104.
    fn rel_err(x: DD, want: &Rat) -> f64 {
        let d = Field::div(&exact_dd(x).sub(want), want).unwrap();
        crate::ToF64::to_f64(&d).abs() * 2f64.powi(104)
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
        let a = DD::from_f64(5.0).sqrt() / DD::from_f64(2.0);
        // 4 (a - 1)(a + 1) = 1 to working precision
        let m = DD::from_f64(4.0) * (a - DD::from_f64(1.0)) * (a + DD::from_f64(1.0));
        assert!((m - DD::from_f64(1.0)).abs().to_f64() < 1e-31);
        assert_eq!(a.to_fixed(30), "1.118033988749894848204586834366");
    }

    /// A 40-digit decimal reference (computed with mpmath at 400 bits) as an exact rational.
    fn reference(s: &str) -> Rat {
        let (neg, body) = match s.strip_prefix('-') {
            Some(b) => (true, b),
            None => (false, s),
        };
        let (ip, fp) = body.split_once('.').unwrap_or((body, ""));
        let digits: Rat = format!("{ip}{fp}").parse().unwrap();
        let v = Field::div(&digits, &Rat::from(10).powi(fp.len() as i64).unwrap()).unwrap();
        if neg {
            v.neg()
        } else {
            v
        }
    }

    #[test]
    fn functions_against_40_digit_references() {
        let r = |s: &str| DD::from_rat(&s.parse::<Rat>().unwrap());
        let one = DD::from_f64(1.0);
        let cases: Vec<(&str, DD, &str, f64)> = vec![
            (
                "exp(1)",
                one.exp(),
                "2.718281828459045235360287471352662497757",
                2.0,
            ),
            (
                "exp(-20)",
                r("-20").exp(),
                "0.000000002061153622438557827965940380155820976376",
                4.0,
            ),
            (
                "ln(2)",
                DD::from_f64(2.0).ln(),
                "0.6931471805599453094172321214581765680755",
                2.0,
            ),
            (
                "ln(10)",
                DD::from_f64(10.0).ln(),
                "2.302585092994045684017991454684364207601",
                2.0,
            ),
            // 1 + 2^-24 is exact: near 1 only the argument's own rounding limits ln
            (
                "ln(1+2^-24)",
                r("16777217/16777216").ln(),
                "0.0000000596046429990338561858253177370804993037725711",
                4.0,
            ),
            (
                "sin(1)",
                one.sin(),
                "0.8414709848078965066525023216302989996226",
                2.0,
            ),
            (
                "cos(1)",
                one.cos(),
                "0.5403023058681397174009366074429766037323",
                2.0,
            ),
            (
                "sin(10)",
                DD::from_f64(10.0).sin(),
                "-0.5440211108893698134047476618513772816836",
                4.0,
            ),
            (
                "cos(-7/2)",
                r("-7/2").cos(),
                "-0.93645668729079633769865762667176046302",
                4.0,
            ),
            (
                "sinh(1/2)",
                r("1/2").sinh(),
                "0.5210953054937473616224256264114915591059",
                2.0,
            ),
            (
                "sinh(-2)",
                r("-2").sinh(),
                "-3.626860407847018767668213982801261704886",
                4.0,
            ),
            (
                "cosh(3)",
                r("3").cosh(),
                "10.06766199577776584195393603511588983681",
                4.0,
            ),
            (
                "2^(1/3)",
                DD::from_f64(2.0).powr(&"1/3".parse().unwrap()),
                "1.25992104989487316476721060727822835057",
                2.0,
            ),
            (
                "7^(-5/2)",
                DD::from_f64(7.0).powr(&"-5/2".parse().unwrap()),
                "0.007713560673657698514581970127228164506444",
                4.0,
            ),
        ];
        for (what, got, want, ulps) in cases {
            let e = rel_err(got, &reference(want));
            assert!(e < ulps, "{what}: {e} units of 2^-104 ({})", got.to_sci());
        }
    }

    #[test]
    fn functions_against_exact_identities() {
        let r = |s: &str| DD::from_rat(&s.parse::<Rat>().unwrap());
        let one = DD::from_f64(1.0);
        // sin(pi/6) = 1/2, cos(pi/3) = 1/2, cos(pi) = -1, sin(pi/4)^2 = 1/2
        let pi = DD::pi();
        assert!(rel_err((pi / DD::from_f64(6.0)).sin(), &"1/2".parse().unwrap()) < 2.0);
        assert!(rel_err((pi / DD::from_f64(3.0)).cos(), &"1/2".parse().unwrap()) < 4.0);
        assert!(rel_err(pi.cos(), &Rat::from(-1)) < 1.0);
        let s4 = (pi / DD::from_f64(4.0)).sin();
        assert!(rel_err(s4 * s4, &"1/2".parse().unwrap()) < 4.0);
        // exp and ln are inverse; exp(a) exp(b) = exp(a + b); ln of a rational power
        for x in ["3/7", "5", "1/1000", "123456/7"] {
            let v = r(x);
            assert!(
                rel_err(v.ln().exp(), &x.parse().unwrap()) < 8.0,
                "exp(ln({x}))"
            );
        }
        let (a, b) = (r("3/10"), r("-17/9"));
        assert!(rel_err(a.exp() * b.exp(), &exact_dd((a + b).exp())) < 4.0);
        assert!(
            rel_err(
                DD::from_f64(1024.0).ln() / DD::from_f64(2.0).ln(),
                &Rat::from(10)
            ) < 2.0
        );
        // cosh^2 - sinh^2 = 1 at arguments on both sides of the series cut
        for x in ["1/3", "-9/10", "5/4", "4"] {
            let v = r(x);
            let d = v.cosh() * v.cosh() - v.sinh() * v.sinh();
            let scale = v.cosh().to_f64().powi(2);
            assert!(
                (d - one).abs().to_f64() < 8.0 * scale * 2f64.powi(-104),
                "{x}"
            );
        }
        // rational powers of perfect powers are exact rationals
        assert!(
            rel_err(
                DD::from_f64(8.0).powr(&"2/3".parse().unwrap()),
                &Rat::from(4)
            ) < 1.0
        );
        assert!(
            rel_err(
                r("16/81").powr(&"-3/4".parse().unwrap()),
                &"27/8".parse().unwrap()
            ) < 2.0
        );
        assert!(rel_err(r("2").powr(&Rat::from(-3)), &"1/8".parse().unwrap()) < 1.0);
        // from_rat is the nearest double-double: hi the nearest double, lo the nearest to
        // the rest
        let t = DD::from_rat(&"1/3".parse().unwrap());
        assert_eq!(t.hi, 1.0 / 3.0);
        assert!(rel_err(t, &"1/3".parse().unwrap()) < 0.26);
        assert_eq!(DD::from_rat(&"-5/4".parse().unwrap()), DD::new(-1.25, 0.0));
    }
}
