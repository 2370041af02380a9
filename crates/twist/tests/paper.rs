//! The engine's D4, D6, D8 against the paper's printed ones, and the printed numerators after
//! eliminating mu (Patrick, Roberts & Wulff, subsection "KAM stability", proof of Theorem
//! Th:KAMUWV, step 4 "Twist condition": the align* display "the first three D_{2k} are",
//! and the display after "Solving D_4 for mu and substituting into D_6 and D_8").
//!
//! The printed formulas are transcribed verbatim from the LaTeX source (`\ebrk` line breaks
//! dropped, `f_1` written f1, `\mu` written mu, juxtaposition meaning multiplication).

use kamnf_poly::{MPoly, Rat, Ring, UPoly, Vars};
use kamnf_twist::determinants::{at_f2_one, determinants};
use kamnf_twist::elimination::eliminate;
use kamnf_twist::paper;
use std::sync::Arc;

/// A small parser for the transcriptions: integers, f1, f2, mu, + - ^ ( ), juxtaposition.
struct P<'a> {
    s: &'a [u8],
    i: usize,
    v: Arc<Vars>,
}

impl P<'_> {
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i] == b' ' {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.s.get(self.i).copied()
    }
    fn sum(&mut self) -> MPoly<Rat> {
        let mut acc = MPoly::zero(&self.v);
        let mut first = true;
        loop {
            let neg = match self.peek() {
                Some(b'+') => {
                    self.i += 1;
                    false
                }
                Some(b'-') => {
                    self.i += 1;
                    true
                }
                _ if first => false,
                _ => return acc,
            };
            first = false;
            let t = self.product();
            acc = if neg { acc.sub(&t) } else { acc.add(&t) };
        }
    }
    fn product(&mut self) -> MPoly<Rat> {
        let mut acc = MPoly::one(&self.v);
        while let Some(c) = self.peek() {
            if !(c == b'(' || c.is_ascii_alphanumeric()) {
                break;
            }
            let f = self.power();
            acc = acc.mul(&f);
        }
        acc
    }
    fn power(&mut self) -> MPoly<Rat> {
        let base = self.atom();
        if self.peek() == Some(b'^') {
            self.i += 1;
            self.ws();
            let e = self.number();
            return base.pow(e as u32);
        }
        base
    }
    fn number(&mut self) -> i64 {
        let st = self.i;
        while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
            self.i += 1;
        }
        std::str::from_utf8(&self.s[st..self.i])
            .unwrap()
            .parse()
            .unwrap()
    }
    fn atom(&mut self) -> MPoly<Rat> {
        match self.peek() {
            Some(b'(') => {
                self.i += 1;
                let e = self.sum();
                assert_eq!(self.peek(), Some(b')'), "unbalanced at {}", self.i);
                self.i += 1;
                e
            }
            Some(c) if c.is_ascii_digit() => {
                let n = self.number();
                MPoly::constant(&self.v, Rat::from(n))
            }
            _ => {
                for (name, k) in [("f1", 0), ("f2", 1), ("mu", 2)] {
                    if self.s[self.i..].starts_with(name.as_bytes()) {
                        self.i += name.len();
                        return MPoly::var(&self.v, k);
                    }
                }
                panic!("unexpected input at {}", self.i)
            }
        }
    }
}

fn parse(s: &str) -> MPoly<Rat> {
    let v = Vars::new(&["f1", "f2", "mu"]).unwrap();
    let mut p = P {
        s: s.as_bytes(),
        i: 0,
        v,
    };
    let e = p.sum();
    assert_eq!(p.peek(), None, "trailing input in {s}");
    e
}

const D4_PRINTED: &str =
    "128(f1-f2)^2(f1+f2)^5(-(f1+f2)(f1^2+4 f1f2+f2^2)mu+(f1^2 +10 f1f2+f2^2)f1f2)";
const D6_PRINTED: &str = "-2048(f1+f2)^9((2f1^2+13 f1f2+2f2^2)(f1+f2)^2mu^2-(f1+f2)(11f1^2+46 f1f2+11f2^2)mu f1f2+(9f1^2+ 50 f1f2+9f2^2)f1^2 f2^2)(f1-f2)";
const D8_PRINTED: &str = "16384(f1+f2)^11(-2(8f1^4+91f1^3f2+177f1^2f2^2+91 f1f2^3+ 8f2^4)(f1+f2)^3mu^3+(2f1^6+150f1^5f2+1113f1^4f2^2+1970f1^3f2^3+ 1113f1^2f2^4+150 f1f2^5+2f2^6)(f1+f2)^2mu^2-(f1+f2)(4f1^6+345f1^5f2+ 2226f1^4f2^2+3850f1^3f2^3+2226f1^2 f2^4+345 f1f2^5+4f2^6)mu f1f2+(2f1^6 +211f1^5f2+1466f1^4f2^2+2642f1^3f2^3+1466f1^2f2^4+ 211 f1f2^5+2f2^6)f1^2f2^2)";

fn engine(n: u32) -> Vec<MPoly<Rat>> {
    let nf = kamnf_birkhoff::symbolic(n).unwrap();
    determinants(&nf)
        .unwrap()
        .into_iter()
        .map(|d| {
            assert!(
                d.d.denom_exps().iter().all(|&e| e == 0),
                "D{} has a denominator",
                d.index
            );
            d.d.numer().clone()
        })
        .collect()
}

/// The printed D4, D6, D8 agree exactly with the engine: no misprint in step 4's display
/// (unlike the printed H4, whose w1 <-> w2 labels are swapped, and which this does not use).
#[test]
fn printed_d4_d6_d8_agree_exactly() {
    let d = engine(4);
    for (k, printed) in [D4_PRINTED, D6_PRINTED, D8_PRINTED].iter().enumerate() {
        let p = parse(printed);
        let diff = d[k].sub(&p);
        assert!(diff.is_zero(), "D{}: engine - printed = {diff}", 4 + 2 * k);
    }
}

/// Solving the printed D4 for mu and substituting into the printed D6, D8 gives exactly the
/// printed numerators: `D_{2k}(f1, 1, mu*) = printed / (f1^2+4f1+1)^{k-1}`.
#[test]
fn printed_numerators_are_the_reduced_numerators() {
    let d = engine(4);
    let r: Vec<Vec<UPoly>> = d.iter().map(at_f2_one).collect();
    let (c0, c1) = (&r[0][0], &r[0][1]);
    let q = UPoly::from_ints(&[1, 4, 1]);
    for (k, pr) in [(1usize, &paper::NUMERATOR_6), (2, &paper::NUMERATOR_8)] {
        let m = r[k].len() - 1;
        assert_eq!(m, k + 1, "mu-degree");
        let rk = eliminate(c0, c1, &r[k]);
        // rk = c1^m D(mu*), and c1 = -128 (f1-1)^2 (f1+1)^6 q
        let s = UPoly::from_ints(&[-1, 1])
            .pow(2)
            .mul(&UPoly::from_ints(&[1, 1]).pow(6))
            .scale(&Rat::from(-128));
        assert_eq!(c1, &s.mul(&q));
        assert_eq!(rk, s.pow(m as u32).mul(&pr.expand()), "R{}", 4 + 2 * k);
    }
    // and their gcd is the printed one up to the unit 10240
    let g = UPoly::gcd(&paper::NUMERATOR_6.expand(), &paper::NUMERATOR_8.expand());
    assert_eq!(g.scale(&Rat::from(10240)), paper::GCD.expand());
}

/// The printed mu-coefficient and constant term of D4 (at f2 = 1) inside the prefactor.
#[test]
fn printed_d4_coefficients() {
    let d = engine(2);
    let r = at_f2_one(&d[0]);
    let pre = UPoly::from_ints(&[-1, 1])
        .pow(2)
        .mul(&UPoly::from_ints(&[1, 1]).pow(5))
        .scale(&Rat::from(128));
    assert_eq!(r[1], pre.mul(&paper::D4_MU_COEFFICIENT.expand()));
    assert_eq!(r[0], pre.mul(&paper::D4_CONSTANT_TERM.expand()));
    assert!(UPoly::gcd(
        &paper::D4_MU_COEFFICIENT.expand(),
        &paper::D4_CONSTANT_TERM.expand()
    )
    .is_constant());
}

/// The parser itself.
#[test]
fn transcription_parser() {
    assert_eq!(
        parse("2(f1+1)^2 - 3mu f1").to_string(),
        "2*f1^2 - 3*f1*mu + 4*f1 + 2"
    );
}
