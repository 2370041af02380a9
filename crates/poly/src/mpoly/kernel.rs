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
use crate::gauss::Gauss;
use crate::int::Int;
use crate::param::Param;
use crate::rat::Rat;
use crate::ring::Ring;
use num_traits::Signed;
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

/// The most bytes of accumulator one chunk of the dense product uses: about half of the
/// 1 MiB second-level cache of the machines kamnf is measured on, the other half for the
/// operands' coefficients and offsets.
const CHUNK_BYTES: usize = 1 << 19;

/// Term products (`|a| * |b|`) from which a product is split across rayon's workers: below
/// this, handing the chunks to other threads costs more than it saves.
pub const PAR_MIN_PRODUCTS: usize = 1 << 18;

/// Dense product, or `None` when the exponent box is too large for it to pay.
///
/// The output's Kronecker index is cut into chunks of consecutive indices that share the
/// exponents of the leading variables (FLINT's `mul_array` does the same): a chunk receives
/// exactly the products of one group of `a`'s terms (one value of those exponents) with
/// one group of `b`'s, so it is summed in an array that stays in cache, and chunks are
/// independent: large products hand them to rayon's workers. Within a chunk the products
/// are added in the order of `a`'s terms, then `b`'s, whatever the number of threads, so
/// the result does not depend on it (not even for floating-point coefficients).
pub fn mul_dense<C: Sync, A: Acc<C> + Send>(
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
    // A block of leading variables in which both operands are homogeneous (as the parts of a
    // normal form are in the phase-space variables) determines its last exponent from the
    // others: leave that variable out of the index, which divides the box by its radix.
    let hom = homogeneous_prefix(a.0, b.0, l);
    if let Some((r, _)) = hom {
        radix[r - 1] = 1;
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
    let skip = hom.map_or(usize::MAX, |(r, _)| r - 1);
    let index = |m: u64| -> usize {
        (0..n)
            .filter(|&i| i != skip)
            .map(|i| l.exp(m, i) as usize * stride[i])
            .sum()
    };
    // the chunk: the largest stride of a leading block of variables whose array fits
    // CHUNK_BYTES (the whole box when it fits; one value of all but the last variable at
    // least); indices in a chunk share their quotient by it
    let entry = std::mem::size_of::<A>().max(1);
    let spans: Vec<usize> = std::iter::once(size)
        .chain(stride.iter().copied().take(n.saturating_sub(1)))
        .collect();
    let mut pick = spans
        .iter()
        .position(|&s| s.saturating_mul(entry) <= CHUNK_BYTES)
        .unwrap_or(spans.len() - 1);
    // fewer, larger chunks when the groups would be so small that pairing them costs more
    // than the products they hold (sparse operands): at least 16 products a pair on average
    let groups = |ms: &[u64], s: usize| {
        let mut q = usize::MAX;
        ms.iter()
            .filter(|&&m| std::mem::replace(&mut q, index(m) / s) != q)
            .count()
    };
    while pick > 0
        && groups(a.0, spans[pick]).saturating_mul(groups(b.0, spans[pick])) > products / 16 + 1
    {
        pick -= 1;
    }
    let span = spans[pick].max(1);
    // each operand as its offsets within a chunk and its groups of terms with one quotient
    // (consecutive runs, descending as the terms are)
    let split = |ms: &[u64]| -> (Vec<u32>, Vec<(usize, usize, usize)>) {
        let mut off = Vec::with_capacity(ms.len());
        let mut groups: Vec<(usize, usize, usize)> = Vec::new();
        for (k, &m) in ms.iter().enumerate() {
            let x = index(m);
            off.push((x % span) as u32);
            match groups.last_mut() {
                Some(g) if g.0 == x / span => g.2 = k + 1,
                _ => groups.push((x / span, k, k + 1)),
            }
        }
        (off, groups)
    };
    let (oa, ga) = split(a.0);
    let (ob, gb) = split(b.0);
    // the chunks, descending: for each output quotient, its pairs of groups in a's order
    let mut pairs: Vec<(usize, u32, u32)> = Vec::with_capacity(ga.len() * gb.len());
    for (i, g) in ga.iter().enumerate() {
        for (j, h) in gb.iter().enumerate() {
            pairs.push((g.0 + h.0, i as u32, j as u32));
        }
    }
    pairs.sort_unstable_by_key(|&(q, i, j)| (Reverse(q), i, j));
    let mut chunks: Vec<std::ops::Range<usize>> = Vec::new();
    for (k, p) in pairs.iter().enumerate() {
        match chunks.last_mut() {
            Some(c) if pairs[c.start].0 == p.0 => c.end = k + 1,
            _ => chunks.push(k..k + 1),
        }
    }
    let this_span = span;
    // one chunk: sum its products, then read its non-zero entries off in descending order
    let run = |buf: &mut Vec<A>, c: &std::ops::Range<usize>| -> (Vec<u64>, Vec<A>) {
        let span = this_span;
        if buf.len() < span {
            buf.resize(span, A::zero());
        }
        let (mut hi, mut lo) = (0usize, usize::MAX);
        for &(_, gi, gj) in &pairs[c.clone()] {
            let (g, h) = (ga[gi as usize], gb[gj as usize]);
            let (ao, ac) = (&oa[g.1..g.2], &a.1[g.1..g.2]);
            let (bo, bc) = (&ob[h.1..h.2], &b.1[h.1..h.2]);
            // descending offsets: the first products are the highest
            hi = hi.max(ao[0] as usize + bo[0] as usize);
            lo = lo.min(ao[ao.len() - 1] as usize + bo[bo.len() - 1] as usize);
            for (x, ca) in ao.iter().zip(ac) {
                let row = &mut buf[*x as usize..];
                for (y, cb) in bo.iter().zip(bc) {
                    row[*y as usize].add_mul(ca, cb);
                }
            }
        }
        let q = pairs[c.start].0;
        let (mut exps, mut coeffs) = (Vec::new(), Vec::new());
        for k in (lo..=hi).rev() {
            let v = std::mem::replace(&mut buf[k], A::zero());
            if !v.is_zero() {
                let mut r = q * span + k;
                let mut e = vec![0u32; n];
                for i in 0..n {
                    e[i] = (r / stride[i]) as u32;
                    r %= stride[i];
                }
                if let Some((p, deg)) = hom {
                    e[p - 1] = deg - e[..p - 1].iter().sum::<u32>();
                }
                exps.push(l.pack(&e).expect("exponents bounded by the box"));
                coeffs.push(v);
            }
        }
        (exps, coeffs)
    };
    let parts: Vec<(Vec<u64>, Vec<A>)> =
        if products >= PAR_MIN_PRODUCTS && chunks.len() > 1 && rayon::current_num_threads() > 1 {
            use rayon::prelude::*;
            chunks
                .par_iter()
                .with_max_len(1)
                .map_init(Vec::new, run)
                .collect()
        } else {
            let mut buf = Vec::new();
            chunks.iter().map(|c| run(&mut buf, c)).collect()
        };
    if parts.len() == 1 {
        return parts.into_iter().next();
    }
    let total = parts.iter().map(|p| p.0.len()).sum();
    let (mut exps, mut coeffs) = (Vec::with_capacity(total), Vec::with_capacity(total));
    for (e, c) in parts {
        exps.extend(e);
        coeffs.extend(c);
    }
    Some((exps, coeffs))
}

/// The longest proper prefix `x_0..x_{r-1}` (2 <= r < nvars) of variables in which every
/// monomial of `a` has one total degree and every monomial of `b` another, with the product's
/// degree there. Proper: the case is phase-space variables followed by parameters; when every
/// variable is in the block the choice between dense and heap is left as it was.
fn homogeneous_prefix(a: &[u64], b: &[u64], l: &Layout) -> Option<(usize, u32)> {
    let n = l.nvars();
    let (&a0, &b0) = (a.first()?, b.first()?);
    let prefix = |m: u64, r: usize| (0..r).map(|i| l.exp(m, i)).sum::<u32>();
    (2..n).rev().find_map(|r| {
        let (da, db) = (prefix(a0, r), prefix(b0, r));
        let hom = a.iter().all(|&m| prefix(m, r) == da) && b.iter().all(|&m| prefix(m, r) == db);
        hom.then_some((r, da + db))
    })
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
pub fn mul_with<C: Sync, A: Acc<C> + Send>(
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
/// `i64 * i64` products in `i128`, and in three words ([`Wide<3>`]) up to 2^190; when the coefficients are a few words long, accumulate
/// exact multi-word products in fixed-width two's-complement words ([`Limbs`], [`Wide`]);
/// past that, fall back to big integers.
pub fn mul_int(a: TermsRef<'_, Int>, b: TermsRef<'_, Int>, l: &Layout) -> Terms<Int> {
    let small = |c: &[Int]| c.iter().map(|x| x.as_i64()).collect::<Option<Vec<i64>>>();
    let bits = |v: &[Int]| v.iter().map(|x| x.bits()).max().unwrap_or(0);
    let terms = a.1.len().min(b.1.len()) as u64;
    let len_bits = (64 - terms.leading_zeros()) as u64;
    let need = bits(a.1) + bits(b.1) + len_bits + 1;
    if need <= 127 {
        if let (Some(sa), Some(sb)) = (small(a.1), small(b.1)) {
            let (e, c) = mul_with::<i64, i128>((a.0, &sa), (b.0, &sb), l);
            return (e, c.into_iter().map(Int::from_i128).collect());
        }
    }
    if need <= 191 {
        if let (Some(sa), Some(sb)) = (small(a.1), small(b.1)) {
            let (e, c) = mul_with::<i64, Wide<3>>((a.0, &sa), (b.0, &sb), l);
            return (e, c.into_iter().map(Wide::to_int).collect());
        }
    }
    // the smallest (input words, sum words) that holds both
    let (lw, aw) = (bits(a.1).max(bits(b.1)).div_ceil(64), need.div_ceil(64));
    let fits = |l: u64, acc: u64| lw <= l && aw <= acc;
    match () {
        _ if fits(2, 3) => mul_wide::<2, 3>(a, b, l),
        _ if fits(3, 5) => mul_wide::<3, 5>(a, b, l),
        _ if fits(4, 7) => mul_wide::<4, 7>(a, b, l),
        _ if fits(5, 9) => mul_wide::<5, 9>(a, b, l),
        _ if fits(7, 13) => mul_wide::<7, 13>(a, b, l),
        _ if fits(9, 17) => mul_wide::<9, 17>(a, b, l),
        _ if fits(13, 25) => mul_wide::<13, 25>(a, b, l),
        _ if fits(17, 33) => mul_wide::<17, 33>(a, b, l),
        _ => mul_generic(a, b, l),
    }
}

/// An integer as sign and `L` little-endian magnitude words.
#[derive(Clone, Copy)]
pub struct Limbs<const L: usize> {
    mag: [u64; L],
    neg: bool,
}

impl<const L: usize> Limbs<L> {
    fn from_int(x: &Int) -> Option<Self> {
        let mut mag = [0u64; L];
        let neg = x.is_negative();
        match x {
            Int::Small(s) => mag[0] = s.unsigned_abs(),
            Int::Big(b) => {
                let (_, d) = b.to_u64_digits();
                if d.len() > L {
                    return None;
                }
                mag[..d.len()].copy_from_slice(&d);
            }
        }
        Some(Limbs { mag, neg })
    }
}

/// A sum of products of [`Limbs`], in `A` two's-complement words (no overflow check: the
/// caller sizes `A` from the operands' bits and the number of terms).
#[derive(Clone, Copy)]
pub struct Wide<const A: usize>([u64; A]);

impl<const L: usize, const A: usize> Acc<Limbs<L>> for Wide<A> {
    fn zero() -> Self {
        Wide([0; A])
    }
    #[inline(always)]
    fn add_mul(&mut self, a: &Limbs<L>, b: &Limbs<L>) {
        // schoolbook product of the magnitudes, into A words (A >= 2L - 1 + carry)
        let mut p = [0u64; A];
        for i in 0..L {
            if a.mag[i] == 0 {
                continue;
            }
            let mut carry = 0u128;
            for j in 0..L {
                if i + j >= A {
                    break;
                }
                let t = a.mag[i] as u128 * b.mag[j] as u128 + p[i + j] as u128 + carry;
                p[i + j] = t as u64;
                carry = t >> 64;
            }
            if i + L < A {
                p[i + L] = carry as u64;
            }
        }
        let acc = &mut self.0;
        if a.neg != b.neg {
            let mut borrow = false;
            for k in 0..A {
                let (d, b1) = acc[k].overflowing_sub(p[k]);
                let (d, b2) = d.overflowing_sub(borrow as u64);
                acc[k] = d;
                borrow = b1 | b2;
            }
        } else {
            let mut carry = false;
            for k in 0..A {
                let (s, c1) = acc[k].overflowing_add(p[k]);
                let (s, c2) = s.overflowing_add(carry as u64);
                acc[k] = s;
                carry = c1 | c2;
            }
        }
    }
    fn is_zero(&self) -> bool {
        self.0.iter().all(|&w| w == 0)
    }
}

/// Machine-word coefficients whose sums pass `i128`: each `i64 * i64` product added to three
/// two's-complement words (FLINT's three-limb accumulation), the top word taking the sign
/// extension of the product and the carry.
impl Acc<i64> for Wide<3> {
    fn zero() -> Self {
        Wide([0; 3])
    }
    #[inline(always)]
    fn add_mul(&mut self, a: &i64, b: &i64) {
        let p = *a as i128 * *b as i128;
        let w = &mut self.0;
        let low = (w[1] as u128) << 64 | w[0] as u128;
        let (s, carry) = low.overflowing_add(p as u128);
        w[0] = s as u64;
        w[1] = (s >> 64) as u64;
        w[2] = w[2]
            .wrapping_add((p >> 127) as u64)
            .wrapping_add(carry as u64);
    }
    fn is_zero(&self) -> bool {
        self.0 == [0; 3]
    }
}

impl<const A: usize> Wide<A> {
    fn to_int(self) -> Int {
        let w = self.0;
        let neg = w[A - 1] >> 63 == 1;
        // the value fits in i64 when every word above the first is the sign extension
        let ext = if neg { u64::MAX } else { 0 };
        if w[1..].iter().all(|&x| x == ext) && ((w[0] >> 63 == 1) == neg) {
            return Int::Small(w[0] as i64);
        }
        let mut mag = w;
        if neg {
            // two's complement negation
            let mut carry = true;
            for x in mag.iter_mut() {
                let (s, c) = (!*x).overflowing_add(carry as u64);
                *x = s;
                carry = c;
            }
        }
        let digits: Vec<u32> = mag
            .iter()
            .flat_map(|&x| [x as u32, (x >> 32) as u32])
            .collect();
        let m = num_bigint::BigUint::new(digits);
        let sign = if neg {
            num_bigint::Sign::Minus
        } else {
            num_bigint::Sign::Plus
        };
        Int::from_big(num_bigint::BigInt::from_biguint(sign, m))
    }
}

/// The product over Z with [`Limbs`] inputs and [`Wide`] sums; falls back to big integers
/// when a coefficient has more than `L` words.
fn mul_wide<const L: usize, const A: usize>(
    a: TermsRef<'_, Int>,
    b: TermsRef<'_, Int>,
    l: &Layout,
) -> Terms<Int> {
    let conv = |c: &[Int]| {
        c.iter()
            .map(Limbs::<L>::from_int)
            .collect::<Option<Vec<_>>>()
    };
    let (Some(la), Some(lb)) = (conv(a.1), conv(b.1)) else {
        return mul_generic(a, b, l);
    };
    let (e, c) = mul_with::<Limbs<L>, Wide<A>>((a.0, &la), (b.0, &lb), l);
    (e, c.into_iter().map(Wide::to_int).collect())
}

/// Q: clear denominators, multiply over Z, divide once at the end.
pub fn mul_rat(a: TermsRef<'_, Rat>, b: TermsRef<'_, Rat>, l: &Layout) -> Terms<Rat> {
    let ((la, ia), (lb, ib)) = (over_common_denominator(a.1), over_common_denominator(b.1));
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

/// The common denominator of `c` (the lcm of the non-integer entries' denominators) and the
/// integer numerators over it.
fn over_common_denominator(c: &[Rat]) -> (Int, Vec<Int>) {
    let d = c.iter().fold(Int::from(1), |acc, x| {
        if x.is_integer() {
            acc
        } else {
            acc.lcm(&x.denom())
        }
    });
    let n = c
        .iter()
        .map(|x| {
            if d.is_one() {
                x.numer()
            } else {
                x.numer().mul(&d.div_exact(&x.denom()))
            }
        })
        .collect();
    (d, n)
}

/// Sorted merge of two term lists (descending monomials, as every product returns them),
/// `a + b` or `a - b`, dropping cancelled terms.
fn merge_int(a: Terms<Int>, b: Terms<Int>, negate: bool) -> Terms<Int> {
    let (mut e, mut c) = (Vec::with_capacity(a.0.len() + b.0.len()), Vec::new());
    let (mut ia, mut ib) = (
        a.0.into_iter().zip(a.1).peekable(),
        b.0.into_iter().zip(b.1).peekable(),
    );
    let sign = |x: Int| if negate { x.neg() } else { x };
    loop {
        let next = match (ia.peek(), ib.peek()) {
            (None, None) => break,
            (Some(_), None) => ia.next().expect("peeked"),
            (None, Some(_)) => ib.next().map(|(m, x)| (m, sign(x))).expect("peeked"),
            (Some(&(ma, _)), Some(&(mb, _))) if ma > mb => ia.next().expect("peeked"),
            (Some(&(ma, _)), Some(&(mb, _))) if ma < mb => {
                ib.next().map(|(m, x)| (m, sign(x))).expect("peeked")
            }
            _ => {
                let ((m, x), (_, y)) = (ia.next().expect("peeked"), ib.next().expect("peeked"));
                (m, if negate { x.sub(&y) } else { x.add(&y) })
            }
        };
        if !next.1.is_zero() {
            e.push(next.0);
            c.push(next.1);
        }
    }
    (e, c)
}

/// Q(i): with a = (A + iB)/d_a and b = (C + iD)/d_b over common denominators, A..D integer
/// polynomials, ab = ((AC - BD) + i(AD + BC))/(d_a d_b): four products on the integer
/// kernel instead of one product of Gaussian rationals (four rational products and their
/// gcds) per pair of terms.
pub fn mul_gauss(a: TermsRef<'_, Gauss>, b: TermsRef<'_, Gauss>, l: &Layout) -> Terms<Gauss> {
    // real and imaginary parts as integer term lists over one denominator each
    let split = |t: TermsRef<'_, Gauss>| {
        let parts: Vec<Rat> =
            t.1.iter()
                .flat_map(|z| [z.re.clone(), z.im.clone()])
                .collect();
        let (d, n) = over_common_denominator(&parts);
        let (mut re, mut im): (Terms<Int>, Terms<Int>) = Default::default();
        for (k, &m) in t.0.iter().enumerate() {
            for (x, part) in [(&n[2 * k], &mut re), (&n[2 * k + 1], &mut im)] {
                if !x.is_zero() {
                    part.0.push(m);
                    part.1.push(x.clone());
                }
            }
        }
        (d, re, im)
    };
    let ((da, ar, ai), (db, br, bi)) = (split(a), split(b));
    let mul = |x: &Terms<Int>, y: &Terms<Int>| mul_int((&x.0, &x.1), (&y.0, &y.1), l);
    let re = merge_int(mul(&ar, &br), mul(&ai, &bi), true);
    let im = merge_int(mul(&ar, &bi), mul(&ai, &br), false);
    let d = da.mul(&db);
    let q = |x: Int| Rat::new(x, d.clone()).expect("non-zero denominator");
    // interleave the real and imaginary term lists into Gaussian coefficients
    let (mut e, mut c) = (Vec::with_capacity(re.0.len().max(im.0.len())), Vec::new());
    let (mut ir, mut ii) = (
        re.0.into_iter().zip(re.1).peekable(),
        im.0.into_iter().zip(im.1).peekable(),
    );
    loop {
        let (m, z) = match (ir.peek(), ii.peek()) {
            (None, None) => break,
            (Some(&(mr, _)), Some(&(mi, _))) if mr == mi => {
                let ((m, x), (_, y)) = (ir.next().expect("peeked"), ii.next().expect("peeked"));
                (m, Gauss::new(q(x), q(y)))
            }
            (Some(&(mr, _)), Some(&(mi, _))) if mr < mi => {
                let (m, y) = ii.next().expect("peeked");
                (m, Gauss::new(Rat::zero(), q(y)))
            }
            (Some(_), _) => {
                let (m, x) = ir.next().expect("peeked");
                (m, Gauss::new(q(x), Rat::zero()))
            }
            (None, Some(_)) => {
                let (m, y) = ii.next().expect("peeked");
                (m, Gauss::new(Rat::zero(), q(y)))
            }
        };
        e.push(m);
        c.push(z);
    }
    (e, c)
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

    /// Integer terms in descending order from (exponents, coefficient) pairs.
    fn sorted_terms<const N: usize>(l: &Layout, v: &[([u32; N], i64)]) -> (Vec<u64>, Vec<Int>) {
        let mut t: Vec<(u64, Int)> = v
            .iter()
            .map(|(e, c)| (l.pack(e).unwrap(), Int::from(*c)))
            .collect();
        t.sort_by_key(|x| Reverse(x.0));
        t.into_iter().unzip()
    }

    #[test]
    fn dense_and_heap_agree_with_naive() {
        let l = Layout::new(3).unwrap();
        let mk = |v: &[([u32; 3], i64)]| sorted_terms(&l, v);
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
    fn homogeneous_blocks_agree_with_naive() {
        // homogeneous of degrees 3 and 2 in (x0, x1, x2), any degree in x3
        let l = Layout::new(4).unwrap();
        let mk = |v: &[([u32; 4], i64)]| sorted_terms(&l, v);
        let a = mk(&[
            ([3, 0, 0, 1], 2),
            ([1, 1, 1, 0], -3),
            ([0, 0, 3, 4], 5),
            ([0, 2, 1, 2], 7),
        ]);
        let b = mk(&[([2, 0, 0, 0], 1), ([0, 1, 1, 3], -1), ([0, 0, 2, 1], 4)]);
        assert_eq!(homogeneous_prefix(&a.0, &b.0, &l), Some((3, 5)));
        let want = naive((&a.0, &a.1), (&b.0, &b.1), &l);
        let dense = mul_dense::<Int, RingAcc<Int>>((&a.0, &a.1), (&b.0, &b.1), &l).unwrap();
        let got: Vec<(u64, Int)> = dense
            .0
            .into_iter()
            .zip(dense.1.into_iter().map(|x| x.0))
            .collect();
        assert_eq!(got, want);
    }

    #[test]
    fn multi_word_kernel_agrees_with_naive() {
        let l = Layout::new(2).unwrap();
        let big = |s: &str| s.parse::<Int>().unwrap();
        // coefficients of 1 to 4 words, both signs, products that cancel to zero and to
        // values that fit a machine word again
        let vals = [
            big("-340282366920938463463374607431768211457"),
            big("18446744073709551616"),
            big("-1"),
            big("115792089237316195423570985008687907853269984665640564039457584007913129639935"),
            big("-9223372036854775808"),
            big("12345678901234567890123456789"),
        ];
        for k in 0..vals.len() {
            let mk = |off: usize| {
                let mut t: Vec<(u64, Int)> = (0..4)
                    .map(|i| {
                        (
                            l.pack(&[i as u32, (3 - i) as u32]).unwrap(),
                            vals[(i + off) % vals.len()].clone(),
                        )
                    })
                    .collect();
                t.sort_by_key(|x| Reverse(x.0));
                t.into_iter().unzip::<u64, Int, Vec<u64>, Vec<Int>>()
            };
            let (a, b) = (mk(k), mk(k + 1));
            let want = naive((&a.0, &a.1), (&b.0, &b.1), &l);
            let fast = mul_int((&a.0, &a.1), (&b.0, &b.1), &l);
            assert_eq!(fast.0.into_iter().zip(fast.1).collect::<Vec<_>>(), want);
            let heap = mul_heap::<Limbs<4>, Wide<9>>(
                (
                    &a.0,
                    &a.1.iter()
                        .map(|x| Limbs::from_int(x).unwrap())
                        .collect::<Vec<_>>(),
                ),
                (
                    &b.0,
                    &b.1.iter()
                        .map(|x| Limbs::from_int(x).unwrap())
                        .collect::<Vec<_>>(),
                ),
                &l,
            );
            let heap: Vec<(u64, Int)> = heap
                .0
                .into_iter()
                .zip(heap.1.into_iter().map(Wide::to_int))
                .collect();
            assert_eq!(heap, want);
        }
        // x - x and a product equal to i64::MIN come back as machine words
        let (a, b) = (vec![0u64], vec![big("-4294967296")]);
        let p = mul_int((&a, &b), (&a, &[big("2147483648")]), &l);
        assert_eq!(p.1, vec![big("-9223372036854775808")]);
        assert!(matches!(p.1[0], Int::Small(_)));
    }

    /// (1 + x + y + z + t)^k as sorted integer terms, coefficients in -4..=6 (never 0) times `scale`.
    fn pow4(k: u32, scale: i64) -> (Layout, Vec<u64>, Vec<Int>) {
        let l = Layout::new(4).unwrap();
        let mut t: Vec<(u64, Int)> = Vec::new();
        for a in 0..=k {
            for b in 0..=k - a {
                for c in 0..=k - a - b {
                    for d in 0..=k - a - b - c {
                        // a term that depends on every exponent, with both signs
                        let v = (a * 7 + b * 5 + c * 3 + d) as i64 % 11 - 4;
                        let v = if v == 0 { 6 } else { v };
                        t.push((l.pack(&[a, b, c, d]).unwrap(), Int::from(v * scale)));
                    }
                }
            }
        }
        t.sort_by_key(|x| Reverse(x.0));
        let (e, c) = t.into_iter().unzip();
        (l, e, c)
    }

    #[test]
    fn chunked_dense_agrees_with_heap_on_one_and_two_threads() {
        // 715 x 715 terms: more products than PAR_MIN_PRODUCTS, a box (19^4 entries of 16
        // bytes) larger than one chunk
        let (l, e, c) = pow4(9, 1);
        assert!(c.len() * c.len() >= PAR_MIN_PRODUCTS);
        let small: Vec<i64> = c.iter().map(|x| x.as_i64().unwrap()).collect();
        let heap = mul_heap::<i64, i128>((&e, &small), (&e, &small), &l);
        let pool = |k| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(k)
                .build()
                .unwrap()
        };
        let dense =
            |k| pool(k).install(|| mul_dense::<i64, i128>((&e, &small), (&e, &small), &l).unwrap());
        let (one, two) = (dense(1), dense(2));
        assert_eq!(one, heap);
        assert_eq!(one, two);
        // the same through the public kernel, and for a ring accumulating in itself
        let int = |k| pool(k).install(|| mul_int((&e, &c), (&e, &c), &l));
        assert_eq!(int(1), int(2));
        let generic = |k| {
            pool(k).install(|| {
                mul_dense::<Int, RingAcc<Int>>((&e, &c), (&e, &c), &l)
                    .unwrap()
                    .1
                    .into_iter()
                    .map(|x| x.0)
                    .collect::<Vec<_>>()
            })
        };
        assert_eq!(generic(2), int(1).1);
        // floating point: the same bits on one and two threads
        let f: Vec<f64> = small.iter().map(|&x| x as f64 / 3.0).collect();
        let float = |k| {
            pool(k).install(|| {
                let (e, c) = mul_dense::<f64, RingAcc<f64>>((&e, &f), (&e, &f), &l).unwrap();
                (e, c.into_iter().map(|x| x.0.to_bits()).collect::<Vec<_>>())
            })
        };
        assert_eq!(float(1), float(2));
    }

    #[test]
    fn three_word_sums_agree_with_naive() {
        // machine-word coefficients near 2^62 whose sums of products pass 2^127
        let (l, e, c) = pow4(3, i64::MAX / 6);
        let need = 2 * c.iter().map(|x| x.bits()).max().unwrap() + 7;
        assert!((128..=191).contains(&need));
        let want = naive((&e, &c), (&e, &c), &l);
        assert!(want.iter().any(|(_, x)| x.bits() > 127));
        let got = mul_int((&e, &c), (&e, &c), &l);
        assert_eq!(got.0.into_iter().zip(got.1).collect::<Vec<_>>(), want);
        let small: Vec<i64> = c.iter().map(|x| x.as_i64().unwrap()).collect();
        let heap = mul_heap::<i64, Wide<3>>((&e, &small), (&e, &small), &l);
        let heap: Vec<(u64, Int)> = heap
            .0
            .into_iter()
            .zip(heap.1.into_iter().map(Wide::to_int))
            .collect();
        assert_eq!(heap, want);
        // i64::MIN squared, summed with itself: 2^127 exactly
        let l1 = Layout::new(1).unwrap();
        let (m, x) = (
            vec![l1.pack(&[1]).unwrap(), l1.pack(&[0]).unwrap()],
            vec![Int::from(i64::MIN), Int::from(i64::MIN)],
        );
        let p = mul_int((&m, &x), (&m, &x), &l1);
        let two127 = "170141183460469231731687303715884105728"
            .parse::<Int>()
            .unwrap();
        assert_eq!(p.1[1], two127);
    }

    #[test]
    fn param_kernel_agrees_with_generic() {
        let s = crate::param::test_space();
        let (a1, a2, nu) = (
            s.param("a1").unwrap(),
            s.param("a2").unwrap(),
            s.param("nu").unwrap(),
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
        // (a1 - a2)/(a1 + a2) * x + nu/(a1 - a2)^2 * y + 3, times a1 * x + (a1 + a2) * y + 1/(a1 + a2):
        // products cancel designated factors, and the y^2-free terms sum across denominators.
        let a = mk(vec![
            ([1, 0], a1.sub(&a2).div_factor(0, 1)),
            ([0, 1], nu.div_factor(1, 2)),
            ([0, 0], Param::from_i64(3)),
        ]);
        let b = mk(vec![
            ([1, 0], a1.clone()),
            ([0, 1], a1.add(&a2)),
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
