//! Forward-mode automatic differentiation: a [`Real`] is either `f64` or a [`Dual`] carrying
//! N partial derivatives, so each Hamiltonian is written once and its gradient is exact (to
//! rounding) — the vector fields used as references are never hand-differentiated.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic the Hamiltonians need.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn cst(c: f64) -> Self;
    fn sqrt(self) -> Self;
    fn value(self) -> f64;
}

impl Real for f64 {
    fn cst(c: f64) -> f64 {
        c
    }
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    fn value(self) -> f64 {
        self
    }
}

/// A value and its N partial derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    pub v: f64,
    pub d: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// The i-th independent variable with value v.
    pub fn var(v: f64, i: usize) -> Self {
        let mut d = [0.0; N];
        d[i] = 1.0;
        Dual { v, d }
    }
    /// Independent variables x_0 .. x_{N-1}.
    pub fn vars(x: [f64; N]) -> [Self; N] {
        std::array::from_fn(|i| Dual::var(x[i], i))
    }
    fn map(self, v: f64, dv: f64) -> Self {
        Dual {
            v,
            d: self.d.map(|x| x * dv),
        }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Dual {
            v: self.v + o.v,
            d: std::array::from_fn(|i| self.d[i] + o.d[i]),
        }
    }
}
impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Dual {
            v: self.v - o.v,
            d: std::array::from_fn(|i| self.d[i] - o.d[i]),
        }
    }
}
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[allow(clippy::suspicious_arithmetic_impl)] // the product rule
    fn mul(self, o: Self) -> Self {
        Dual {
            v: self.v * o.v,
            d: std::array::from_fn(|i| self.d[i] * o.v + self.v * o.d[i]),
        }
    }
}
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.v;
        let v = self.v * inv;
        Dual {
            v,
            d: std::array::from_fn(|i| (self.d[i] - v * o.d[i]) * inv),
        }
    }
}
impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    fn neg(self) -> Self {
        self.map(-self.v, -1.0)
    }
}

impl<const N: usize> Real for Dual<N> {
    fn cst(c: f64) -> Self {
        Dual { v: c, d: [0.0; N] }
    }
    fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        self.map(s, 0.5 / s)
    }
    fn value(self) -> f64 {
        self.v
    }
}

/// The gradient of `f` at `x`.
pub fn gradient<const N: usize>(f: impl Fn([Dual<N>; N]) -> Dual<N>, x: [f64; N]) -> [f64; N] {
    f(Dual::vars(x)).d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_a_rational_function_with_a_root() {
        // f = x y / sqrt(1 - x^2) - y
        let f = |[x, y]: [Dual<2>; 2]| {
            x * y / (Dual::cst(1.0) - x * x).sqrt() - y + Dual::cst(3.0) - (-x)
        };
        let (x, y) = (0.3, -0.7);
        let g = gradient(f, [x, y]);
        let s = (1.0 - x * x).sqrt();
        let dx = y / s + x * y * x / (s * s * s) + 1.0;
        let dy = x / s - 1.0;
        assert!((g[0] - dx).abs() < 1e-15 && (g[1] - dy).abs() < 1e-15);
    }
}
