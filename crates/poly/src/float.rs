//! `f64` and complex `f64` as rings, for numerical cross-checks of exact results.
//! Equality is exact bitwise-value equality, as for the float types themselves.

use crate::mpoly::{Show, ShowParts, Style};
use crate::ring::{Field, Ring, ToF64};

impl Ring for f64 {
    fn zero() -> Self {
        0.0
    }
    fn one() -> Self {
        1.0
    }
    fn is_zero(&self) -> bool {
        *self == 0.0
    }
    fn from_i64(n: i64) -> Self {
        n as f64
    }
    fn add(&self, rhs: &Self) -> Self {
        self + rhs
    }
    fn sub(&self, rhs: &Self) -> Self {
        self - rhs
    }
    fn mul(&self, rhs: &Self) -> Self {
        self * rhs
    }
    fn neg(&self) -> Self {
        -self
    }
    fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        *self = a.mul_add(*b, *self);
    }
}

impl Field for f64 {
    fn inv(&self) -> Option<Self> {
        if *self == 0.0 {
            None
        } else {
            Some(1.0 / self)
        }
    }
}

impl ToF64 for f64 {
    fn to_f64(&self) -> f64 {
        *self
    }
}

/// A complex number in `f64`: num-complex's type, with this crate's ring traits (the
/// arithmetic is the textbook one, as in its operators, so values agree bit for bit).
pub type C64 = num_complex::Complex<f64>;

impl Ring for C64 {
    fn zero() -> Self {
        C64::new(0.0, 0.0)
    }
    fn one() -> Self {
        C64::new(1.0, 0.0)
    }
    fn is_zero(&self) -> bool {
        self.re == 0.0 && self.im == 0.0
    }
    fn from_i64(n: i64) -> Self {
        C64::new(n as f64, 0.0)
    }
    fn add(&self, r: &Self) -> Self {
        C64::new(self.re + r.re, self.im + r.im)
    }
    fn sub(&self, r: &Self) -> Self {
        C64::new(self.re - r.re, self.im - r.im)
    }
    fn mul(&self, r: &Self) -> Self {
        C64::new(
            self.re * r.re - self.im * r.im,
            self.re * r.im + self.im * r.re,
        )
    }
    fn neg(&self) -> Self {
        C64::new(-self.re, -self.im)
    }
}

impl Field for C64 {
    fn inv(&self) -> Option<Self> {
        let d = self.re * self.re + self.im * self.im;
        if d == 0.0 {
            None
        } else {
            Some(C64::new(self.re / d, -self.im / d))
        }
    }
}

impl Show for C64 {
    fn show_parts(&self, style: Style) -> ShowParts {
        let i = if style == Style::Cas { "I" } else { "i" };
        if self.im == 0.0 {
            return self.re.show_parts(style);
        }
        if self.re == 0.0 {
            let sep = if style == Style::Latex { " " } else { "*" };
            return ShowParts {
                negative: self.im < 0.0,
                body: format!("{}{sep}{i}", self.im.abs()),
                atom: true,
            };
        }
        let sign = if self.im < 0.0 { "-" } else { "+" };
        let sep = if style == Style::Latex { " " } else { "*" };
        ShowParts {
            negative: false,
            body: format!("{} {sign} {}{sep}{i}", self.re, self.im.abs()),
            atom: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn complex_field_laws() {
        let a = C64::new(1.5, -2.0);
        let b = C64::new(-0.25, 4.0);
        assert_eq!(Ring::mul(&a, &b), C64::new(1.5 * -0.25 + 8.0, 6.0 + 0.5));
        assert_eq!(Ring::mul(&a, &b), a * b);
        let q = Field::div(&a, &b).unwrap() * b;
        assert!((q - a).norm() < 1e-15);
        assert!(Field::inv(&<C64 as Ring>::zero()).is_none());
        assert_eq!(Field::inv(&b), Some(C64::new(1.0, 0.0) / b));
        assert_eq!(Ring::mul(&C64::i(), &C64::i()), <C64 as Ring>::from_i64(-1));
        assert_eq!(C64::new(0.5, -2.0).show(Style::Text), "0.5 - 2*i");
    }
}
