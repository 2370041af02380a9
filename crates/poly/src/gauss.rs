//! Q(i), the Gaussian rationals: exact complex normal-form coordinates need them.

use crate::mpoly::{Show, ShowParts, Style};
use crate::rat::Rat;
use crate::ring::{Field, Ring};
use crate::ToF64;
use crate::C64;
use std::fmt;

/// `re + im * i` with rational parts.
///
/// ```
/// use kamnf_poly::{Gauss, Field, Rat};
/// let z = Gauss::new(Rat::from(1), Rat::from(2));
/// assert_eq!((z.clone() * z.conj()).to_string(), "5");
/// assert_eq!(z.inv().unwrap().to_string(), "1/5 - 2/5*i");
/// ```
#[derive(Clone, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct Gauss {
    pub re: Rat,
    pub im: Rat,
}

impl Gauss {
    pub fn new(re: Rat, im: Rat) -> Gauss {
        Gauss { re, im }
    }
    pub fn i() -> Gauss {
        Gauss::new(Rat::zero(), Rat::one())
    }
    pub fn from_rat(r: Rat) -> Gauss {
        Gauss::new(r, Rat::zero())
    }
    pub fn conj(&self) -> Gauss {
        Gauss::new(self.re.clone(), self.im.neg())
    }
    /// `|z|^2`.
    pub fn norm(&self) -> Rat {
        self.re.mul(&self.re).add(&self.im.mul(&self.im))
    }
    pub fn to_c64(&self) -> C64 {
        C64::new(self.re.to_f64(), self.im.to_f64())
    }
}

impl Ring for Gauss {
    fn zero() -> Self {
        Gauss::new(Rat::zero(), Rat::zero())
    }
    fn one() -> Self {
        Gauss::new(Rat::one(), Rat::zero())
    }
    fn is_zero(&self) -> bool {
        self.re.is_zero() && self.im.is_zero()
    }
    fn from_i64(n: i64) -> Self {
        Gauss::from_rat(Rat::from(n))
    }
    fn add(&self, r: &Self) -> Self {
        Gauss::new(self.re.add(&r.re), self.im.add(&r.im))
    }
    fn sub(&self, r: &Self) -> Self {
        Gauss::new(self.re.sub(&r.re), self.im.sub(&r.im))
    }
    fn mul(&self, r: &Self) -> Self {
        if self.im.is_zero() && r.im.is_zero() {
            return Gauss::from_rat(self.re.mul(&r.re));
        }
        Gauss::new(
            self.re.mul(&r.re).sub(&self.im.mul(&r.im)),
            self.re.mul(&r.im).add(&self.im.mul(&r.re)),
        )
    }
    /// Four integer products over common denominators ([`crate::mpoly::kernel::mul_gauss`]).
    fn poly_mul(
        a: crate::mpoly::TermsRef<'_, Self>,
        b: crate::mpoly::TermsRef<'_, Self>,
        layout: &crate::mpoly::Layout,
    ) -> crate::mpoly::Terms<Self> {
        crate::mpoly::kernel::mul_gauss(a, b, layout)
    }
    fn neg(&self) -> Self {
        Gauss::new(self.re.neg(), self.im.neg())
    }
}

impl Field for Gauss {
    fn inv(&self) -> Option<Self> {
        let n = self.norm().inv()?;
        Some(Gauss::new(self.re.mul(&n), self.im.neg().mul(&n)))
    }
}

impl Show for Gauss {
    fn show_parts(&self, style: Style) -> ShowParts {
        let i = if style == Style::Cas { "I" } else { "i" };
        let sep = if style == Style::Latex { " " } else { "*" };
        let imag = |p: ShowParts| {
            if p.body == "1" {
                i.to_string()
            } else {
                format!("{}{sep}{i}", p.body)
            }
        };
        if self.im.is_zero() {
            return self.re.show_parts(style);
        }
        let ip = self.im.show_parts(style);
        if self.re.is_zero() {
            return ShowParts {
                negative: ip.negative,
                body: imag(ip),
                atom: true,
            };
        }
        let neg = ip.negative;
        let body = format!(
            "{} {} {}",
            self.re.show(style),
            if neg { "-" } else { "+" },
            imag(ip)
        );
        ShowParts {
            negative: false,
            body,
            atom: false,
        }
    }
}

impl fmt::Display for Gauss {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.show(Style::Text))
    }
}
impl fmt::Debug for Gauss {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

crate::ring_ops!(Gauss);
