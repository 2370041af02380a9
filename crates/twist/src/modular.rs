//! Univariate polynomials over Z/p and their gcd: a second, independent check of every gcd in
//! step 4 ("Twist condition") of the proof of Theorem Th:KAMUWV.
//!
//! For a prime `p` that divides no denominator and neither leading coefficient, the monic gcd
//! of `a mod p` and `b mod p` has degree at least that of `gcd(a, b)` over Q, with equality
//! and `gcd_p = (gcd_Q mod p)` for all but finitely many ("unlucky") primes. Agreement at a
//! few large primes is therefore strong independent evidence; the proof itself rests on the
//! Bézout certificates.

use kamnf_poly::{Int, Rat, UPoly};

/// Whether `p` is prime (trial division; the primes used here are below 2^32).
pub fn is_prime(p: u64) -> bool {
    if p < 2 {
        return false;
    }
    let mut d = 2u64;
    while d.saturating_mul(d) <= p {
        if p.is_multiple_of(d) {
            return false;
        }
        d += 1;
    }
    true
}

/// A polynomial over Z/p: `coeffs[k]` (in `0..p`) is the coefficient of `x^k`, the last one
/// non-zero (so zero is the empty vector).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModPoly {
    pub p: u64,
    pub coeffs: Vec<u64>,
}

fn mul_mod(a: u64, b: u64, p: u64) -> u64 {
    ((a as u128 * b as u128) % p as u128) as u64
}

fn pow_mod(mut a: u64, mut e: u64, p: u64) -> u64 {
    let mut r = 1 % p;
    a %= p;
    while e > 0 {
        if e & 1 == 1 {
            r = mul_mod(r, a, p);
        }
        a = mul_mod(a, a, p);
        e >>= 1;
    }
    r
}

/// `a^-1 mod p` for prime `p` and `a != 0 mod p` (Fermat).
fn inv_mod(a: u64, p: u64) -> Option<u64> {
    if a.is_multiple_of(p) {
        None
    } else {
        Some(pow_mod(a, p - 2, p))
    }
}

/// An integer modulo `p`, in `0..p`.
fn int_mod(n: &Int, p: u64) -> u64 {
    let m = Int::from(p as i64);
    let r = n
        .div_rem(&m)
        .and_then(|(_, r)| r.as_i64())
        .unwrap_or_default();
    r.rem_euclid(p as i64) as u64
}

/// A rational modulo `p`; `None` when `p` divides its denominator.
pub fn rat_mod(r: &Rat, p: u64) -> Option<u64> {
    let d = inv_mod(int_mod(&r.denom(), p), p)?;
    Some(mul_mod(int_mod(&r.numer(), p), d, p))
}

impl ModPoly {
    pub fn new(p: u64, mut coeffs: Vec<u64>) -> ModPoly {
        for c in coeffs.iter_mut() {
            *c %= p;
        }
        while coeffs.last() == Some(&0) {
            coeffs.pop();
        }
        ModPoly { p, coeffs }
    }
    /// `a mod p`; `None` when `p` divides a denominator of `a` or is not a prime.
    pub fn reduce(a: &UPoly, p: u64) -> Option<ModPoly> {
        if !is_prime(p) || p > u32::MAX as u64 {
            return None;
        }
        let c = a
            .coeffs()
            .iter()
            .map(|r| rat_mod(r, p))
            .collect::<Option<Vec<u64>>>()?;
        Some(ModPoly::new(p, c))
    }
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }
    /// The monic multiple (zero stays zero).
    pub fn monic(&self) -> ModPoly {
        match self.coeffs.last().and_then(|&l| inv_mod(l, self.p)) {
            Some(li) => ModPoly::new(
                self.p,
                self.coeffs
                    .iter()
                    .map(|&c| mul_mod(c, li, self.p))
                    .collect(),
            ),
            None => self.clone(),
        }
    }
    /// The remainder of division by `d != 0`; `None` for `d = 0`.
    pub fn rem(&self, d: &ModPoly) -> Option<ModPoly> {
        let p = self.p;
        let dl = inv_mod(*d.coeffs.last()?, p)?;
        let dd = d.coeffs.len() - 1;
        let mut r = self.coeffs.clone();
        while r.len() > dd {
            let top = r.len() - 1;
            let c = mul_mod(r[top], dl, p);
            if c != 0 {
                let shift = top - dd;
                for (j, &dj) in d.coeffs.iter().enumerate() {
                    let s = mul_mod(c, dj, p);
                    r[shift + j] = (r[shift + j] + p - s) % p;
                }
            }
            r.pop();
            while r.last() == Some(&0) {
                r.pop();
            }
        }
        Some(ModPoly::new(p, r))
    }
    /// The monic gcd by Euclid's algorithm; `gcd(0, 0) = 0`.
    pub fn gcd(a: &ModPoly, b: &ModPoly) -> ModPoly {
        let (mut r0, mut r1) = (a.monic(), b.monic());
        while !r1.is_zero() {
            let r = r0.rem(&r1).unwrap_or_else(|| ModPoly::new(a.p, vec![]));
            r0 = std::mem::replace(&mut r1, r.monic());
        }
        r0
    }
}

/// The monic gcd of `a mod p` and `b mod p`, when `p` is a prime below 2^32 dividing no
/// denominator and neither leading coefficient ("a good prime"); `None` otherwise.
pub fn gcd_mod_p(a: &UPoly, b: &UPoly, p: u64) -> Option<ModPoly> {
    let (am, bm) = (ModPoly::reduce(a, p)?, ModPoly::reduce(b, p)?);
    if am.degree() != a.degree() || bm.degree() != b.degree() {
        return None;
    }
    Some(ModPoly::gcd(&am, &bm))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primes_and_inverses() {
        assert!(is_prime(1_000_003) && is_prime(2) && !is_prime(1) && !is_prime(91));
        assert_eq!(mul_mod(inv_mod(3, 7).unwrap(), 3, 7), 1);
        assert_eq!(rat_mod(&"-1/2".parse().unwrap(), 7), Some(3));
        assert_eq!(rat_mod(&"1/7".parse().unwrap(), 7), None);
    }

    #[test]
    fn gcd_mod_p_matches_the_rational_gcd() {
        // (x-1)(x+2) and (x-1)(x+5): gcd x - 1
        let a = UPoly::from_ints(&[-2, 1, 1]);
        let b = UPoly::from_ints(&[-5, 4, 1]);
        let g = gcd_mod_p(&a, &b, 101).unwrap();
        assert_eq!(g.coeffs, vec![100, 1]);
        // mod 3, x+2 = x-1 and x+5 = x+2 = x-1: an unlucky prime, larger gcd
        let g3 = gcd_mod_p(&a, &b, 3).unwrap();
        assert_eq!(g3.degree(), Some(2));
        // a prime dividing a leading coefficient is refused
        assert!(gcd_mod_p(&UPoly::from_ints(&[1, 7]), &b, 7).is_none());
        assert!(gcd_mod_p(&a, &b, 100).is_none());
    }
}
