//! Polynomials over Q and Q(i) as integer polynomials over one common denominator (FLINT's
//! `fmpq_mpoly` design: content times a polynomial over Z).
//!
//! When almost every coefficient is a fraction with a small denominator shared by the whole
//! polynomial (powers of 2 and the small integers of `1/c` and `1/j!` in a Lie series), an
//! [`MPoly<Rat>`] pays a gcd for every sum and every product output term, on big integers
//! once coefficients pass 64 bits. Here sums are integer merges, products go straight to the
//! integer kernel (machine or multi-word accumulators), and the only gcds are those that
//! shrink the common denominator, which stop at the first coefficient sharing no factor with
//! it.

use crate::gauss::Gauss;
use crate::int::Int;
use crate::mpoly::MPoly;
use crate::rat::Rat;
use crate::ring::Ring;

/// `num / den` over Q, with `den > 0` (not necessarily the least).
#[derive(Clone, Debug)]
pub struct CdPoly {
    num: MPoly<Int>,
    den: Int,
}

/// The least common denominator of the coefficients of `p`.
fn lcd<'a>(cs: impl Iterator<Item = &'a Rat>) -> Int {
    cs.fold(Int::from(1), |acc, c| acc.lcm(&c.denom()))
}

/// Divides `den` and every coefficient of `nums` by their common factor. Powers of 2 first,
/// by shifts (the denominators here are mostly powers of 2, and a gcd of big integers is a
/// long loop of shifts itself); then the gcd, which stops at the first coefficient coprime
/// to what is left.
fn reduce_common_factor(den: &mut Int, nums: &mut [&mut MPoly<Int>]) {
    let mut tz = den.trailing_zeros().expect("den > 0");
    'scan: for n in nums.iter() {
        for c in n.coeffs() {
            if tz == 0 {
                break 'scan;
            }
            tz = tz.min(c.trailing_zeros().expect("no zero coefficients"));
        }
    }
    if tz > 0 {
        for n in nums.iter_mut() {
            **n = n.map_coeffs(|c| c.shr_exact(tz));
        }
        *den = den.shr_exact(tz);
        if den.is_one() {
            return;
        }
    }
    let mut g = den.clone();
    for n in nums.iter() {
        for c in n.coeffs() {
            g = g.gcd(c);
            if g.is_one() {
                return;
            }
        }
    }
    for n in nums.iter_mut() {
        **n = n.map_coeffs(|c| c.div_exact(&g));
    }
    *den = den.div_exact(&g);
}

impl CdPoly {
    /// `num / den`; `None` unless `den > 0`.
    pub fn new(num: MPoly<Int>, den: Int) -> Option<CdPoly> {
        (den.signum() > 0).then_some(CdPoly { num, den })
    }
    pub fn zero(like: &MPoly<Int>) -> CdPoly {
        CdPoly {
            num: MPoly::zero(like.vars()),
            den: Int::from(1),
        }
    }
    pub fn from_rat(p: &MPoly<Rat>) -> CdPoly {
        let den = lcd(p.coeffs().iter());
        let num = p.map_coeffs(|c| c.numer().mul(&den.div_exact(&c.denom())));
        CdPoly { num, den }
    }
    /// The integer numerator.
    pub fn numer(&self) -> &MPoly<Int> {
        &self.num
    }
    /// The common denominator (positive; not necessarily the least).
    pub fn denom(&self) -> &Int {
        &self.den
    }
    pub fn into_parts(self) -> (MPoly<Int>, Int) {
        (self.num, self.den)
    }
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    pub fn to_rat(&self) -> MPoly<Rat> {
        self.num
            .map_coeffs(|c| Rat::new(c.clone(), self.den.clone()).expect("positive denominator"))
    }
    /// Divides numerator and denominator by their common factor (after every operation:
    /// measured, keeping the denominator least pays for the scan, since smaller numerators
    /// keep products in fewer words). Cheap when there is nothing to find: powers of 2 stop
    /// at the first odd coefficient, other factors at the first coprime one.
    pub fn reduced(mut self) -> CdPoly {
        if self.den.is_one() {
            return self;
        }
        if self.num.is_zero() {
            self.den = Int::from(1);
            return self;
        }
        reduce_common_factor(&mut self.den, &mut [&mut self.num]);
        self
    }
    /// `self ± o` over `lcm(den, o.den)`.
    fn combine(&self, o: &CdPoly, negate: bool) -> CdPoly {
        let op = |a: &MPoly<Int>, b: &MPoly<Int>| if negate { a - b } else { a + b };
        if self.den == o.den {
            return CdPoly {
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
        CdPoly { num, den: l }.reduced()
    }
    pub fn add(&self, o: &CdPoly) -> CdPoly {
        if o.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return o.clone();
        }
        self.combine(o, false)
    }
    pub fn sub(&self, o: &CdPoly) -> CdPoly {
        if o.is_zero() {
            return self.clone();
        }
        self.combine(o, true)
    }
    pub fn mul(&self, o: &CdPoly) -> CdPoly {
        CdPoly {
            num: &self.num * &o.num,
            den: self.den.mul(&o.den),
        }
        .reduced()
    }
    /// `self * c`.
    pub fn scale_rat(&self, c: &Rat) -> CdPoly {
        CdPoly {
            num: self.num.scale(&c.numer()),
            den: self.den.mul(&c.denom()),
        }
        .reduced()
    }
    /// `self * p / q`; `q != 0`.
    pub fn scale_frac(&self, p: i64, q: i64) -> CdPoly {
        let (p, q) = if q < 0 { (-p, -q) } else { (p, q) };
        let g = Int::from(p).gcd(&Int::from(q));
        let (p, q) = (Int::from(p).div_exact(&g), Int::from(q).div_exact(&g));
        CdPoly {
            num: if p.is_one() {
                self.num.clone()
            } else {
                self.num.scale(&p)
            },
            den: self.den.mul(&q),
        }
        .reduced()
    }
    pub fn derivative(&self, var: usize) -> CdPoly {
        CdPoly {
            num: self.num.derivative(var),
            den: self.den.clone(),
        }
    }
    /// `self * c * x^m` for a packed monomial `m`.
    pub fn mul_term(&self, m: u64, c: i64) -> CdPoly {
        CdPoly {
            num: self.num.mul_term(m, &Int::from(c)),
            den: self.den.clone(),
        }
    }
    /// The numerators of `parts` over their least common denominator.
    pub fn over_common_denominator(parts: &[CdPoly]) -> (Vec<MPoly<Int>>, Int) {
        let den = parts.iter().fold(Int::from(1), |a, p| a.lcm(&p.den));
        let nums = parts
            .iter()
            .map(|p| p.num.scale(&den.div_exact(&p.den)))
            .collect();
        (nums, den)
    }
}

/// `(re + i im) / den` over Q(i), with `den > 0` (not necessarily the least).
#[derive(Clone, Debug)]
pub struct CdGauss {
    re: MPoly<Int>,
    im: MPoly<Int>,
    den: Int,
}

impl CdGauss {
    pub fn from_gauss(p: &MPoly<Gauss>) -> CdGauss {
        let den = lcd(p.coeffs().iter().flat_map(|c| [&c.re, &c.im]));
        // map_coeffs drops the zero coefficients (of purely real or imaginary terms)
        let part = |f: fn(&Gauss) -> &Rat| {
            p.map_coeffs(|c| {
                let x = f(c);
                x.numer().mul(&den.div_exact(&x.denom()))
            })
        };
        CdGauss {
            re: part(|c| &c.re),
            im: part(|c| &c.im),
            den,
        }
    }
    pub fn to_gauss(&self) -> MPoly<Gauss> {
        let r = |c: &Int| Rat::new(c.clone(), self.den.clone()).expect("positive denominator");
        let re = self.re.map_coeffs(|c| Gauss::new(r(c), Rat::zero()));
        let im = self.im.map_coeffs(|c| Gauss::new(Rat::zero(), r(c)));
        &re + &im
    }
    /// The real and imaginary numerators.
    pub fn numer(&self) -> (&MPoly<Int>, &MPoly<Int>) {
        (&self.re, &self.im)
    }
    pub fn denom(&self) -> &Int {
        &self.den
    }
    pub fn is_zero(&self) -> bool {
        self.re.is_zero() && self.im.is_zero()
    }
    /// As [`CdPoly::reduced`], over both numerators.
    pub fn reduced(mut self) -> CdGauss {
        if self.den.is_one() {
            return self;
        }
        if self.is_zero() {
            self.den = Int::from(1);
            return self;
        }
        reduce_common_factor(&mut self.den, &mut [&mut self.re, &mut self.im]);
        self
    }
    fn combine(&self, o: &CdGauss, negate: bool) -> CdGauss {
        let op = |a: &MPoly<Int>, b: &MPoly<Int>| if negate { a - b } else { a + b };
        let l = self.den.lcm(&o.den);
        let (ka, kb) = (l.div_exact(&self.den), l.div_exact(&o.den));
        let s = |p: &MPoly<Int>, k: &Int| if k.is_one() { p.clone() } else { p.scale(k) };
        CdGauss {
            re: op(&s(&self.re, &ka), &s(&o.re, &kb)),
            im: op(&s(&self.im, &ka), &s(&o.im, &kb)),
            den: l,
        }
        .reduced()
    }
    pub fn add(&self, o: &CdGauss) -> CdGauss {
        self.combine(o, false)
    }
    pub fn sub(&self, o: &CdGauss) -> CdGauss {
        self.combine(o, true)
    }
    /// `(a + ib)(c + id) = (ac - bd) + i(ad + bc)`: four products on the integer kernel.
    pub fn mul(&self, o: &CdGauss) -> CdGauss {
        CdGauss {
            re: &(&self.re * &o.re) - &(&self.im * &o.im),
            im: &(&self.re * &o.im) + &(&self.im * &o.re),
            den: self.den.mul(&o.den),
        }
        .reduced()
    }
    /// `self * c`.
    pub fn scale(&self, c: &Gauss) -> CdGauss {
        let d = c.re.denom().lcm(&c.im.denom());
        let cr = c.re.numer().mul(&d.div_exact(&c.re.denom()));
        let ci = c.im.numer().mul(&d.div_exact(&c.im.denom()));
        CdGauss {
            re: &self.re.scale(&cr) - &self.im.scale(&ci),
            im: &self.re.scale(&ci) + &self.im.scale(&cr),
            den: self.den.mul(&d),
        }
        .reduced()
    }
    pub fn derivative(&self, var: usize) -> CdGauss {
        CdGauss {
            re: self.re.derivative(var),
            im: self.im.derivative(var),
            den: self.den.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mpoly::Vars;
    use crate::parse::parse_mpoly;

    fn q(s: &str) -> MPoly<Rat> {
        parse_mpoly(&Vars::new(&["x", "y"]).unwrap(), s).unwrap()
    }
    fn samples() -> Vec<MPoly<Rat>> {
        [
            "0",
            "1",
            "3/4*x^2*y - 5/6*y + 1/8",
            "x/2 + y/2",
            "-7/3*x^3 + 2/9*x*y^2 - 11",
            "123456789012345678901/1024*x + 1/12*y^5",
        ]
        .map(q)
        .to_vec()
    }

    #[test]
    fn q_operations_agree_with_mpoly_rat() {
        for a in samples() {
            let ca = CdPoly::from_rat(&a);
            assert_eq!(ca.to_rat(), a);
            assert_eq!(ca.derivative(1).to_rat(), a.derivative(1));
            assert_eq!(
                ca.scale_frac(-6, 4).to_rat(),
                a.scale(&"-3/2".parse().unwrap())
            );
            assert_eq!(
                ca.scale_rat(&"10/7".parse().unwrap()).to_rat(),
                a.scale(&"10/7".parse().unwrap())
            );
            for b in samples() {
                let cb = CdPoly::from_rat(&b);
                assert_eq!(ca.add(&cb).to_rat(), &a + &b);
                assert_eq!(ca.sub(&cb).to_rat(), &a - &b);
                assert_eq!(ca.mul(&cb).to_rat(), &a * &b);
            }
        }
        // reduced: the least denominator
        let c = CdPoly::from_rat(&q("x/6")).add(&CdPoly::from_rat(&q("x/3")));
        assert_eq!(c.denom(), &Int::from(2));
        assert_eq!(c.numer(), &q("x").map_coeffs(|c| c.numer()));
        let (nums, den) = CdPoly::over_common_denominator(&[
            CdPoly::from_rat(&q("x/6")),
            CdPoly::from_rat(&q("y/4")),
        ]);
        assert_eq!(den, Int::from(12));
        assert_eq!(nums[1], q("3*y").map_coeffs(|c| c.numer()));
        assert!(CdPoly::new(nums[0].clone(), Int::from(0)).is_none());
    }

    fn g(re: &str, im: &str) -> MPoly<Gauss> {
        let (r, i) = (q(re), q(im));
        &r.map_coeffs(|c| Gauss::new(c.clone(), Rat::zero()))
            + &i.map_coeffs(|c| Gauss::new(Rat::zero(), c.clone()))
    }

    #[test]
    fn gauss_operations_agree_with_mpoly_gauss() {
        let ps = [
            g("0", "0"),
            g("1", "0"),
            g("0", "1/2*x"),
            g("3/4*x^2*y - 5/6*y", "1/8 + x/3"),
            g("x/2 + y/2", "-x/2 + 7/16*y^2"),
        ];
        let c = Gauss::new("2/3".parse().unwrap(), "-5/4".parse().unwrap());
        for a in &ps {
            let ca = CdGauss::from_gauss(a);
            assert_eq!(&ca.to_gauss(), a);
            assert_eq!(ca.derivative(0).to_gauss(), a.derivative(0));
            assert_eq!(ca.scale(&c).to_gauss(), a.scale(&c));
            for b in &ps {
                let cb = CdGauss::from_gauss(b);
                assert_eq!(ca.add(&cb).to_gauss(), a + b);
                assert_eq!(ca.sub(&cb).to_gauss(), a - b);
                assert_eq!(ca.mul(&cb).to_gauss(), a * b);
            }
        }
        let h = CdGauss::from_gauss(&g("x/6", "y/6")).add(&CdGauss::from_gauss(&g("x/3", "0")));
        assert_eq!(h.denom(), &Int::from(6));
        let k = CdGauss::from_gauss(&g("x/4", "y/2")).scale(&Gauss::new(Rat::from(2), Rat::zero()));
        assert_eq!(k.denom(), &Int::from(2));
    }
}
