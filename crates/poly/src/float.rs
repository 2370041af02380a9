//! `f64`, double-double [`DD`] and their complex numbers as rings: polynomials with
//! floating-point coefficients for numerical normal forms and cross-checks of exact
//! results. Equality is exact value equality, as for the float types themselves.

use crate::mpoly::{Show, ShowParts, Style};
use crate::real::{Real, DD};
use crate::ring::{Field, Ring, ToF64};
use num_complex::Complex;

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

impl Ring for DD {
    fn zero() -> Self {
        DD::new(0.0, 0.0)
    }
    fn one() -> Self {
        DD::new(1.0, 0.0)
    }
    fn is_zero(&self) -> bool {
        self.hi == 0.0 && self.lo == 0.0
    }
    fn from_i64(n: i64) -> Self {
        Real::from_i64(n)
    }
    fn add(&self, rhs: &Self) -> Self {
        *self + *rhs
    }
    fn sub(&self, rhs: &Self) -> Self {
        *self - *rhs
    }
    fn mul(&self, rhs: &Self) -> Self {
        *self * *rhs
    }
    fn neg(&self) -> Self {
        -*self
    }
}

impl Field for DD {
    fn inv(&self) -> Option<Self> {
        if Ring::is_zero(self) {
            None
        } else {
            Some(DD::new(1.0, 0.0) / *self)
        }
    }
}

impl ToF64 for DD {
    fn to_f64(&self) -> f64 {
        Real::to_f64(*self)
    }
}

impl Show for DD {
    /// Every digit the type carries (32), in scientific notation.
    fn show_parts(&self, _style: Style) -> ShowParts {
        ShowParts {
            negative: self.hi.is_sign_negative(),
            body: Real::abs(*self).to_sci(),
            atom: true,
        }
    }
}

/// A complex number in `f64`: num-complex's type, with this crate's ring traits (the
/// arithmetic is the textbook one, as in its operators, so values agree bit for bit).
pub type C64 = Complex<f64>;

/// A complex number in double-double.
pub type CDD = Complex<DD>;

impl<R: Real> Ring for Complex<R> {
    fn zero() -> Self {
        Complex::new(R::zero(), R::zero())
    }
    fn one() -> Self {
        Complex::new(R::one(), R::zero())
    }
    fn is_zero(&self) -> bool {
        self.re == R::zero() && self.im == R::zero()
    }
    fn from_i64(n: i64) -> Self {
        Complex::new(R::from_i64(n), R::zero())
    }
    fn add(&self, r: &Self) -> Self {
        Complex::new(self.re + r.re, self.im + r.im)
    }
    fn sub(&self, r: &Self) -> Self {
        Complex::new(self.re - r.re, self.im - r.im)
    }
    fn mul(&self, r: &Self) -> Self {
        Complex::new(
            self.re * r.re - self.im * r.im,
            self.re * r.im + self.im * r.re,
        )
    }
    fn neg(&self) -> Self {
        Complex::new(-self.re, -self.im)
    }
}

impl<R: Real> Field for Complex<R> {
    fn inv(&self) -> Option<Self> {
        let d = self.re * self.re + self.im * self.im;
        if d == R::zero() {
            None
        } else {
            Some(Complex::new(self.re / d, -self.im / d))
        }
    }
}

impl<R: Real + Show> Show for Complex<R> {
    fn show_parts(&self, style: Style) -> ShowParts {
        let i = if style == Style::Cas { "I" } else { "i" };
        if self.im == R::zero() {
            return self.re.show_parts(style);
        }
        let sep = if style == Style::Latex { " " } else { "*" };
        let im = self.im.show_parts(style);
        if self.re == R::zero() {
            return ShowParts {
                negative: im.negative,
                body: format!("{}{sep}{i}", im.body),
                atom: true,
            };
        }
        let sign = if im.negative { "-" } else { "+" };
        let re = self.re.show_parts(style);
        ShowParts {
            negative: false,
            body: format!(
                "{}{} {sign} {}{sep}{i}",
                if re.negative { "-" } else { "" },
                re.body,
                im.body
            ),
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
        assert_eq!(C64::new(-0.5, 2.0).show(Style::Text), "-0.5 + 2*i");
        assert_eq!(C64::new(0.0, -2.0).show(Style::Text), "-2*i");
    }

    #[test]
    fn double_double_polynomials() {
        use crate::{MPoly, Rat, Vars};
        // (1/3 + x)^3 over DD against the exact expansion over Q, rounded
        let v = Vars::new(&["x"]).unwrap();
        let third = <DD as Real>::from_rat(&"1/3".parse::<Rat>().unwrap());
        let p = (MPoly::constant(&v, third) + MPoly::var(&v, 0)).pow(3);
        let exact = (MPoly::<Rat>::constant(&v, "1/3".parse().unwrap()) + MPoly::var(&v, 0)).pow(3);
        for (e, c) in exact.terms() {
            let got = p.coeff(&e);
            let want = <DD as Real>::from_rat(c);
            assert!(Real::abs(got - want).to_f64() < 1e-31, "{e:?}");
        }
        // complex double-double: (1 + i)^8 = 16, and an inverse
        let z = CDD::new(DD::new(1.0, 0.0), DD::new(1.0, 0.0));
        assert_eq!(Ring::pow(&z, 8), <CDD as Ring>::from_i64(16));
        let w = Field::inv(&CDD::new(DD::new(3.0, 0.0), DD::new(4.0, 0.0))).unwrap();
        let want = CDD::new(
            <DD as Real>::from_rat(&"3/25".parse().unwrap()),
            <DD as Real>::from_rat(&"-4/25".parse().unwrap()),
        );
        assert!(Real::abs(w.re - want.re).to_f64() < 1e-32);
        assert!(Real::abs(w.im - want.im).to_f64() < 1e-32);
    }
}
