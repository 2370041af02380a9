//! A polynomial over Q as an integer polynomial over one common denominator (FLINT's
//! `fmpq_mpoly` design: content times a polynomial over Z).
//!
//! In the Lie series almost every coefficient is a fraction with a small denominator shared
//! by the whole part (powers of 2 and the small integers of `1/c` and `1/j!`). Over [`Rat`]
//! every sum and every product output term pays a gcd, on big integers once coefficients pass
//! 64 bits; here sums are integer merges, products go straight to the integer kernel
//! (machine or multi-word accumulators), and the only gcds are those that shrink the common
//! denominator, which stop at the first coefficient sharing no factor with it.

use crate::invariant_route::reversible::{join_v4, mono, split_v4, EvenPoly};
use kamnf_poly::{Int, MPoly, Rat, Ring};

/// `num / den` with `den > 0`.
#[derive(Clone, Debug)]
pub struct ZPart {
    num: MPoly<Int>,
    den: Int,
}

impl ZPart {
    pub fn from_rat(p: &MPoly<Rat>) -> ZPart {
        let den = p
            .coeffs()
            .iter()
            .fold(Int::from(1), |acc, c| acc.lcm(&c.denom()));
        let num = p.map_coeffs(|c| c.numer().mul(&den.div_exact(&c.denom())));
        ZPart { num, den }
    }
    /// The integer numerator.
    pub fn numer(&self) -> &MPoly<Int> {
        &self.num
    }
    /// The common denominator (positive; not necessarily the least).
    pub fn denom(&self) -> &Int {
        &self.den
    }
    pub fn to_rat(&self) -> MPoly<Rat> {
        self.num
            .map_coeffs(|c| Rat::new(c.clone(), self.den.clone()).expect("positive denominator"))
    }
    /// Divides numerator and denominator by their common factor (after every operation:
    /// measured, keeping the denominator least pays for the scan, since smaller numerators
    /// keep products in fewer words). Cheap when there is nothing to find: powers of 2 stop at
    /// the first odd coefficient, other factors at the first coprime one.
    fn reduced(mut self) -> ZPart {
        if self.den.is_one() {
            return self;
        }
        if self.num.is_zero() {
            self.den = Int::from(1);
            return self;
        }
        // powers of 2 first, by shifts: the denominators here are mostly powers of 2, and a
        // gcd of big integers is a long loop of shifts itself
        let mut tz = self.den.trailing_zeros().expect("den > 0");
        for c in self.num.coeffs() {
            if tz == 0 {
                break;
            }
            tz = tz.min(c.trailing_zeros().expect("no zero coefficients"));
        }
        if tz > 0 {
            self.num = self.num.map_coeffs(|c| c.shr_exact(tz));
            self.den = self.den.shr_exact(tz);
            if self.den.is_one() {
                return self;
            }
        }
        let mut g = self.den.clone();
        for c in self.num.coeffs() {
            g = g.gcd(c);
            if g.is_one() {
                return self;
            }
        }
        self.num = self.num.map_coeffs(|c| c.div_exact(&g));
        self.den = self.den.div_exact(&g);
        self
    }
    /// `self + sign * o` over `lcm(den, o.den)`.
    fn combine(&self, o: &ZPart, negate: bool) -> ZPart {
        let op = |a: &MPoly<Int>, b: &MPoly<Int>| if negate { a - b } else { a + b };
        if self.den == o.den {
            return ZPart {
                num: op(&self.num, &o.num),
                den: self.den.clone(),
            }
            .reduced();
        }
        let l = self.den.lcm(&o.den);
        let (ka, kb) = (l.div_exact(&self.den), l.div_exact(&o.den));
        let num = match (ka.is_one(), kb.is_one()) {
            (true, _) => op(&self.num, &o.num.scale(&kb)),
            (_, true) => op(&self.num.scale(&ka), &o.num),
            _ => op(&self.num.scale(&ka), &o.num.scale(&kb)),
        };
        ZPart { num, den: l }.reduced()
    }
}

impl ZPart {
    /// `self * c`.
    pub fn scale_rat(&self, c: &Rat) -> ZPart {
        ZPart {
            num: self.num.scale(&c.numer()),
            den: self.den.mul(&c.denom()),
        }
        .reduced()
    }
}

impl EvenPoly for ZPart {
    fn zero_like(&self) -> Self {
        ZPart {
            num: MPoly::zero(self.num.vars()),
            den: Int::from(1),
        }
    }
    fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    fn add(&self, o: &Self) -> Self {
        if o.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return o.clone();
        }
        self.combine(o, false)
    }
    fn sub(&self, o: &Self) -> Self {
        if o.is_zero() {
            return self.clone();
        }
        self.combine(o, true)
    }
    fn mul(&self, o: &Self) -> Self {
        ZPart {
            num: &self.num * &o.num,
            den: self.den.mul(&o.den),
        }
        .reduced()
    }
    fn scale_frac(&self, p: i64, q: i64) -> Self {
        let (p, q) = if q < 0 { (-p, -q) } else { (p, q) };
        let g = Int::from(p).gcd(&Int::from(q));
        let (p, q) = (Int::from(p).div_exact(&g), Int::from(q).div_exact(&g));
        ZPart {
            num: if p.is_one() {
                self.num.clone()
            } else {
                self.num.scale(&p)
            },
            den: self.den.mul(&q),
        }
        .reduced()
    }
    fn derivative(&self, var: usize) -> Self {
        ZPart {
            num: self.num.derivative(var),
            den: self.den.clone(),
        }
    }
    fn mul_term(&self, m: u64, c: i64) -> Self {
        ZPart {
            num: self.num.mul_term(m, &Int::from(c)),
            den: self.den.clone(),
        }
    }
    fn split_v4(&self) -> Vec<Self> {
        split_v4(&self.num)
            .into_iter()
            .map(|num| ZPart {
                num,
                den: self.den.clone(),
            })
            .collect()
    }
    fn join_v4(parts: &[Self]) -> Self {
        let den = parts.iter().fold(Int::from(1), |a, p| a.lcm(&p.den));
        let nums: Vec<MPoly<Int>> = parts
            .iter()
            .map(|p| p.num.scale(&den.div_exact(&p.den)))
            .collect();
        ZPart {
            num: join_v4(&nums),
            den,
        }
        .reduced()
    }
    fn mono(&self, e: &[(usize, u32)]) -> u64 {
        mono(&self.num, e)
    }
}
