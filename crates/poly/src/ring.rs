//! The coefficient rings behind every polynomial in kamnf.
//!
//! A ring is a *type* (SymPy calls it a domain): [`crate::Int`] for Z, [`crate::Rat`] for Q,
//! [`crate::Gauss`] for Q(i), [`crate::Param`] for polynomials in named parameters, and `f64`
//! / [`crate::C64`] for numerical cross-checks. Generic code only sees this trait.
//!
//! The methods take references because most coefficients are big numbers or polynomials,
//! and cloning them to call an operator would cost an allocation.

use std::fmt::Debug;

/// A commutative ring with unity.
///
/// `poly_mul` is the polynomial product kernel; rings whose coefficients allow a faster
/// kernel (machine-word accumulation for Z, denominator clearing for Q) override it.
pub trait Ring: Clone + PartialEq + Debug + Send + Sync + 'static {
    fn zero() -> Self;
    fn one() -> Self;
    fn is_zero(&self) -> bool;
    fn is_one(&self) -> bool {
        *self == Self::one()
    }
    fn from_i64(n: i64) -> Self;
    fn add(&self, rhs: &Self) -> Self;
    fn sub(&self, rhs: &Self) -> Self;
    fn mul(&self, rhs: &Self) -> Self;
    fn neg(&self) -> Self;
    fn add_assign(&mut self, rhs: &Self) {
        *self = Ring::add(self, rhs);
    }
    fn sub_assign(&mut self, rhs: &Self) {
        *self = Ring::sub(self, rhs);
    }
    /// `self += a * b`, the inner step of every product.
    fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        self.add_assign(&a.mul(b));
    }
    /// `self^e` by repeated squaring.
    fn pow(&self, e: u32) -> Self {
        pow_by_squaring(self, e, Self::one(), |a, b| a.mul(b))
    }
    /// Product of two sorted term lists (see [`crate::mpoly::kernel`]).
    fn poly_mul(
        a: crate::mpoly::TermsRef<'_, Self>,
        b: crate::mpoly::TermsRef<'_, Self>,
        layout: &crate::mpoly::Layout,
    ) -> crate::mpoly::Terms<Self> {
        crate::mpoly::kernel::mul_generic(a, b, layout)
    }
}

/// A ring in which every non-zero element has an inverse.
pub trait Field: Ring {
    /// The inverse, or `None` for zero.
    fn inv(&self) -> Option<Self>;
    /// `self / rhs`, or `None` when `rhs` is zero.
    fn div(&self, rhs: &Self) -> Option<Self> {
        rhs.inv().map(|r| self.mul(&r))
    }
}

/// Rings that can be evaluated to `f64` (for numerical cross-checks of exact results).
pub trait ToF64 {
    fn to_f64(&self) -> f64;
}

/// `base^e` by repeated squaring, for any associative product with unit `one`: rings,
/// polynomials and series share it.
pub fn pow_by_squaring<T: Clone>(base: &T, mut e: u32, one: T, mul: impl Fn(&T, &T) -> T) -> T {
    let mut acc = one;
    let mut base = base.clone();
    while e > 0 {
        if e & 1 == 1 {
            acc = mul(&acc, &base);
        }
        e >>= 1;
        if e > 0 {
            base = mul(&base, &base);
        }
    }
    acc
}
