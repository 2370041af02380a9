//! Polynomial product kernels.
//!
//! Two algorithms, one per input shape, both producing terms in descending order:
//! - *dense*: when the product's exponent box is not much larger than the number of term
//!   products, each monomial becomes a Kronecker index and products accumulate in an array;
//! - *heap*: otherwise, Johnson's heap merge of the rows `a_i * b`.
//!
//! Both are generic over an accumulator, so that Z can accumulate `i64 * i64` products in an
//! `i128` while any other ring accumulates in itself. Q clears denominators and uses Z's kernel.

use super::layout::Layout;
use super::MPoly;
use super::{Terms, TermsRef};
use crate::int::Int;
use crate::param::Param;
use crate::rat::Rat;
use crate::ring::Ring;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Where products of input coefficients `C` are summed.
pub trait Acc<C>: Clone {
    fn zero() -> Self;
    fn add_mul(&mut self, a: &C, b: &C);
    fn is_zero(&self) -> bool;
}

/// A ring accumulating its own products.
#[derive(Clone)]
pub struct RingAcc<R>(pub R);

impl<R: Ring> Acc<R> for RingAcc<R> {
    fn zero() -> Self {
        RingAcc(R::zero())
    }
    #[inline]
    fn add_mul(&mut self, a: &R, b: &R) {
        self.0.add_mul_assign(a, b);
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
}

impl Acc<i64> for i128 {
    fn zero() -> Self {
        0
    }
    #[inline(always)]
    fn add_mul(&mut self, a: &i64, b: &i64) {
        *self += *a as i128 * *b as i128;
    }
    fn is_zero(&self) -> bool {
        *self == 0
    }
}

/// The largest dense accumulator, in entries.
const DENSE_MAX: usize = 1 << 25;

/// Dense product, or `None` when the exponent box is too large for it to pay.
pub fn mul_dense<C, A: Acc<C>>(
    a: (&[u64], &[C]),
    b: (&[u64], &[C]),
    l: &Layout,
) -> Option<(Vec<u64>, Vec<A>)> {
    let n = l.nvars();
    let mut radix = vec![0usize; n];
    for (i, r) in radix.iter_mut().enumerate() {
        let da = a.0.iter().map(|&m| l.exp(m, i)).max().unwrap_or(0);
        let db = b.0.iter().map(|&m| l.exp(m, i)).max().unwrap_or(0);
        if da + db > l.max_exp() {
            panic!(
                "exponent overflow: the largest exponent here is {}",
                l.max_exp()
            );
        }
        *r = (da + db + 1) as usize;
    }
    let mut size: usize = 1;
    for &r in &radix {
        size = size.checked_mul(r)?;
        if size > DENSE_MAX {
            return None;
        }
    }
    let products = a.0.len().saturating_mul(b.0.len());
    if size > products.saturating_mul(8).saturating_add(4096) {
        return None;
    }
    // strides: variable 0 most significant, so descending index = descending lex order
    let mut stride = vec![1usize; n];
    for i in (0..n.saturating_sub(1)).rev() {
        stride[i] = stride[i + 1] * radix[i + 1];
    }
    let index = |m: u64| -> usize { (0..n).map(|i| l.exp(m, i) as usize * stride[i]).sum() };
    let ia: Vec<usize> = a.0.iter().map(|&m| index(m)).collect();
    let ib: Vec<usize> = b.0.iter().map(|&m| index(m)).collect();
    let mut acc: Vec<A> = vec![A::zero(); size];
    for (x, ca) in ia.iter().zip(a.1) {
        let row = &mut acc[*x..];
        for (y, cb) in ib.iter().zip(b.1) {
            row[*y].add_mul(ca, cb);
        }
    }
    let mut exps = Vec::new();
    let mut coeffs = Vec::new();
    for (k, c) in acc.into_iter().enumerate().rev() {
        if !c.is_zero() {
            let mut e = vec![0u32; n];
            let mut r = k;
            for i in 0..n {
                e[i] = (r / stride[i]) as u32;
                r %= stride[i];
            }
            exps.push(l.pack(&e).expect("exponents bounded by the box"));
            coeffs.push(c);
        }
    }
    Some((exps, coeffs))
}

/// Johnson's heap merge: the heap holds at most one pending product per row of `a`.
pub fn mul_heap<C, A: Acc<C>>(
    a: (&[u64], &[C]),
    b: (&[u64], &[C]),
    l: &Layout,
) -> (Vec<u64>, Vec<A>) {
    let (a, b) = if a.0.len() <= b.0.len() {
        (a, b)
    } else {
        (b, a)
    };
    let (n, m) = (a.0.len(), b.0.len());
    let mut exps: Vec<u64> = Vec::new();
    let mut coeffs: Vec<A> = Vec::new();
    if n == 0 || m == 0 {
        return (exps, coeffs);
    }
    let mut heap: BinaryHeap<(u64, Reverse<usize>, usize)> = BinaryHeap::with_capacity(n);
    heap.push((l.mul_unchecked(a.0[0], b.0[0]), Reverse(0), 0));
    let mut cur = A::zero();
    let mut cur_m: Option<u64> = None;
    while let Some((mono, Reverse(i), j)) = heap.pop() {
        if cur_m != Some(mono) {
            if let Some(cm) = cur_m {
                if !cur.is_zero() {
                    exps.push(cm);
                    coeffs.push(std::mem::replace(&mut cur, A::zero()));
                } else {
                    cur = A::zero();
                }
            }
            cur_m = Some(mono);
        }
        cur.add_mul(&a.1[i], &b.1[j]);
        if j == 0 && i + 1 < n {
            heap.push((l.mul_unchecked(a.0[i + 1], b.0[0]), Reverse(i + 1), 0));
        }
        if j + 1 < m {
            heap.push((l.mul_unchecked(a.0[i], b.0[j + 1]), Reverse(i), j + 1));
        }
    }
    if let Some(cm) = cur_m {
        if !cur.is_zero() {
            exps.push(cm);
            coeffs.push(cur);
        }
    }
    (exps, coeffs)
}

/// Dense when it pays, heap otherwise.
pub fn mul_with<C, A: Acc<C>>(
    a: (&[u64], &[C]),
    b: (&[u64], &[C]),
    l: &Layout,
) -> (Vec<u64>, Vec<A>) {
    mul_dense(a, b, l).unwrap_or_else(|| mul_heap(a, b, l))
}

/// The kernel for any ring: accumulate in the ring itself.
pub fn mul_generic<R: Ring>(a: TermsRef<'_, R>, b: TermsRef<'_, R>, l: &Layout) -> Terms<R> {
    let (e, c) = mul_with::<R, RingAcc<R>>(a, b, l);
    (e, c.into_iter().map(|x| x.0).collect())
}

/// Z: when every coefficient is a machine word and no sum can pass 2^126, accumulate
/// `i64 * i64` products in `i128`; otherwise fall back to big integers.
pub fn mul_int(a: TermsRef<'_, Int>, b: TermsRef<'_, Int>, l: &Layout) -> Terms<Int> {
    let small = |c: &[Int]| c.iter().map(|x| x.as_i64()).collect::<Option<Vec<i64>>>();
    if let (Some(sa), Some(sb)) = (small(a.1), small(b.1)) {
        let bits = |v: &[i64]| {
            v.iter()
                .map(|x| 64 - x.unsigned_abs().leading_zeros())
                .max()
                .unwrap_or(0)
        };
        let terms = a.1.len().min(b.1.len()) as u64;
        let len_bits = 64 - terms.leading_zeros();
        if bits(&sa) + bits(&sb) + len_bits <= 126 {
            let (e, c) = mul_with::<i64, i128>((a.0, &sa), (b.0, &sb), l);
            return (e, c.into_iter().map(Int::from_i128).collect());
        }
    }
    mul_generic(a, b, l)
}

/// Q: clear denominators, multiply over Z, divide once at the end.
pub fn mul_rat(a: TermsRef<'_, Rat>, b: TermsRef<'_, Rat>, l: &Layout) -> Terms<Rat> {
    let lcm = |c: &[Rat]| {
        c.iter().fold(Int::from(1), |acc, x| {
            if x.is_integer() {
                acc
            } else {
                acc.lcm(&x.denom())
            }
        })
    };
    let (la, lb) = (lcm(a.1), lcm(b.1));
    let to_int = |c: &[Rat], d: &Int| -> Vec<Int> {
        c.iter()
            .map(|x| {
                if d.is_one() {
                    x.numer()
                } else {
                    x.numer().mul(&d.div_exact(&x.denom()))
                }
            })
            .collect()
    };
    let (ia, ib) = (to_int(a.1, &la), to_int(b.1, &lb));
    let (e, c) = mul_int((a.0, &ia), (b.0, &ib), l);
    let d = la.mul(&lb);
    let coeffs = if d.is_one() {
        c.into_iter().map(Rat::from_int).collect()
    } else {
        c.into_iter()
            .map(|x| Rat::new(x, d.clone()).expect("non-zero denominator"))
            .collect()
    };
    (e, coeffs)
}

/// Accumulates sums of products of polynomials over Q without cancelling anything; the zero
/// is the constant zero, which adopts the other operand's variables.
#[derive(Clone)]
pub struct PolyAcc(pub MPoly<Rat>);

impl Acc<MPoly<Rat>> for PolyAcc {
    fn zero() -> Self {
        PolyAcc(MPoly::zero(&NO_VARS.with(|v| v.clone())))
    }
    fn add_mul(&mut self, a: &MPoly<Rat>, b: &MPoly<Rat>) {
        let p = a.mul(b);
        self.0 = if self.0.is_zero() { p } else { self.0.add(&p) };
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
}

thread_local! {
    static NO_VARS: std::sync::Arc<super::Vars> = super::Vars::none();
}

/// Parametric coefficients: bring each operand to the common denominator of its coefficients
/// (a product of designated factors), accumulate products of numerators over Q, and cancel
/// designated factors once per output term instead of after every product and every sum.
///
/// The result is the same canonical [`Param`] as the generic kernel's: each output term is
/// `sum / (f_0^(A_0 + B_0) f_1^(A_1 + B_1) ...)` reduced by [`Param::div_factor`].
pub fn mul_param(a: TermsRef<'_, Param>, b: TermsRef<'_, Param>, l: &Layout) -> Terms<Param> {
    let Some(space) = a.1.iter().chain(b.1).find_map(|c| c.space().cloned()) else {
        return mul_generic(a, b, l); // rational constants only
    };
    let nf = space.factors().len();
    let den = |c: &Param, k: usize| c.denom_exps().get(k).copied().unwrap_or(0);
    let lift = |c: &[Param]| -> (Vec<MPoly<Rat>>, Vec<u32>) {
        let big: Vec<u32> = (0..nf)
            .map(|k| c.iter().map(|x| den(x, k)).max().unwrap_or(0))
            .collect();
        // powers[k][e] = f_k^e
        let powers: Vec<Vec<MPoly<Rat>>> = (0..nf)
            .map(|k| {
                let f = &space.factors()[k];
                let mut v = vec![MPoly::one(space.vars())];
                for e in 1..=big[k] as usize {
                    let next = v[e - 1].mul(f);
                    v.push(next);
                }
                v
            })
            .collect();
        let nums = c
            .iter()
            .map(|x| {
                let mut n = x.numer().add(&MPoly::zero(space.vars()));
                for k in 0..nf {
                    let e = (big[k] - den(x, k)) as usize;
                    if e > 0 {
                        n = n.mul(&powers[k][e]);
                    }
                }
                n
            })
            .collect();
        (nums, big)
    };
    let (na, da) = lift(a.1);
    let (nb, db) = lift(b.1);
    let (e, c) = mul_with::<MPoly<Rat>, PolyAcc>((a.0, &na), (b.0, &nb), l);
    let coeffs = c
        .into_iter()
        .map(|PolyAcc(num)| {
            let mut x = Param::from_poly(&space, num);
            for k in 0..nf {
                if da[k] + db[k] > 0 {
                    x = x.div_factor(k, da[k] + db[k]);
                }
            }
            x
        })
        .collect();
    (e, coeffs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive(a: (&[u64], &[Int]), b: (&[u64], &[Int]), l: &Layout) -> Vec<(u64, Int)> {
        let mut v: Vec<(u64, Int)> = Vec::new();
        for (ma, ca) in a.0.iter().zip(a.1) {
            for (mb, cb) in b.0.iter().zip(b.1) {
                v.push((l.mul(*ma, *mb).unwrap(), ca.mul(cb)));
            }
        }
        v.sort_by_key(|x| Reverse(x.0));
        let mut out: Vec<(u64, Int)> = Vec::new();
        for (m, c) in v {
            match out.last_mut() {
                Some((lm, lc)) if *lm == m => *lc = lc.add(&c),
                _ => out.push((m, c)),
            }
        }
        out.retain(|(_, c)| !c.is_zero());
        out
    }

    #[test]
    fn dense_and_heap_agree_with_naive() {
        let l = Layout::new(3).unwrap();
        let mk = |v: &[([u32; 3], i64)]| {
            let mut t: Vec<(u64, Int)> = v
                .iter()
                .map(|(e, c)| (l.pack(e).unwrap(), Int::from(*c)))
                .collect();
            t.sort_by_key(|x| Reverse(x.0));
            t.into_iter().unzip::<u64, Int, Vec<u64>, Vec<Int>>()
        };
        let a = mk(&[
            ([2, 0, 1], 3),
            ([1, 1, 0], -2),
            ([0, 0, 0], 5),
            ([0, 3, 2], 7),
        ]);
        let b = mk(&[([1, 0, 0], 1), ([0, 1, 1], i64::MAX), ([0, 0, 2], -4)]);
        let want = naive((&a.0, &a.1), (&b.0, &b.1), &l);
        let dense = mul_dense::<Int, RingAcc<Int>>((&a.0, &a.1), (&b.0, &b.1), &l).unwrap();
        let heap = mul_heap::<Int, RingAcc<Int>>((&a.0, &a.1), (&b.0, &b.1), &l);
        let flat = |(e, c): (Vec<u64>, Vec<RingAcc<Int>>)| {
            e.into_iter()
                .zip(c.into_iter().map(|x| x.0))
                .collect::<Vec<_>>()
        };
        assert_eq!(flat(dense), want);
        assert_eq!(flat(heap), want);
        let fast = mul_int((&a.0, &a.1), (&b.0, &b.1), &l);
        assert_eq!(fast.0.into_iter().zip(fast.1).collect::<Vec<_>>(), want);
    }

    #[test]
    fn param_kernel_agrees_with_generic() {
        use crate::param::ParamSpace;
        let s = ParamSpace::standard();
        let (f1, f2, mu) = (
            s.param("f1").unwrap(),
            s.param("f2").unwrap(),
            s.param("mu").unwrap(),
        );
        let l = Layout::new(2).unwrap();
        let mk = |v: Vec<([u32; 2], Param)>| {
            let mut t: Vec<(u64, Param)> = v
                .into_iter()
                .map(|(e, c)| (l.pack(&e).unwrap(), c))
                .collect();
            t.sort_by_key(|x| Reverse(x.0));
            t.into_iter().unzip::<u64, Param, Vec<u64>, Vec<Param>>()
        };
        // (f1 - f2)/(f1 + f2) * x + mu/(f1 - f2)^2 * y + 3, times f1 * x + (f1 + f2) * y + 1/(f1 + f2):
        // products cancel designated factors, and the y^2-free terms sum across denominators.
        let a = mk(vec![
            ([1, 0], f1.sub(&f2).div_factor(0, 1)),
            ([0, 1], mu.div_factor(1, 2)),
            ([0, 0], Param::from_i64(3)),
        ]);
        let b = mk(vec![
            ([1, 0], f1.clone()),
            ([0, 1], f1.add(&f2)),
            (
                [0, 0],
                Param::from_poly(&s, MPoly::one(s.vars())).div_factor(0, 1),
            ),
        ]);
        let want = mul_generic((&a.0, &a.1), (&b.0, &b.1), &l);
        let got = mul_param((&a.0, &a.1), (&b.0, &b.1), &l);
        assert_eq!(got, want);
        for (c, d) in got.1.iter().zip(&want.1) {
            assert_eq!(c.denom_exps(), d.denom_exps());
        }
        // constants only
        let c = mk(vec![([0, 0], Param::from_i64(2))]);
        assert_eq!(
            mul_param((&c.0, &c.1), (&c.0, &c.1), &l),
            mul_generic((&c.0, &c.1), (&c.0, &c.1), &l)
        );
    }
}
