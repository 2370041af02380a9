//! Reading expressions back: the CAS form that every `to_cas` writes, and the notation users
//! type (`3/2*f1^2*mu - 4*(f1 + f2)^3`, `0.5`, `-f2/(f1-f2)^2`).
//!
//! Grammar: `expr = term (('+'|'-') term)*`, `term = unary (('*'|'/') unary)*`,
//! `unary = ('-'|'+') unary | power`, `power = atom ('^' integer)?`,
//! `atom = number | name | '(' expr ')'`. Numbers are integers or exact decimals.

use crate::mpoly::{MPoly, Vars};
use crate::param::{Param, ParamSpace};
use crate::rat::Rat;
use crate::ring::{Field, Ring};
use crate::Error;
use std::sync::Arc;

/// What an expression can be read into.
pub trait Target: Sized + Clone {
    fn number(&self, r: Rat) -> Self;
    fn name(&self, n: &str) -> Result<Self, Error>;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn div(&self, o: &Self) -> Result<Self, Error>;
    fn pow(&self, e: u32) -> Self;
}

/// The deepest nesting of parentheses and unary signs read. The parser is recursive, and
/// ten thousand levels would overflow the stack (an abort, not an error); a few hundred
/// already come near it on a 2 MB thread in a debug build.
pub const MAX_NESTING: usize = 200;

/// Parses `s` in the ring of `ctx` (any element of it: only its ring is used).
pub fn parse<T: Target>(ctx: &T, s: &str) -> Result<T, Error> {
    let mut p = Parser {
        s: s.as_bytes(),
        i: 0,
        ctx,
        src: s,
        depth: 0,
    };
    let v = p.expr()?;
    p.ws();
    if p.i < p.s.len() {
        return Err(p.err("unexpected character"));
    }
    Ok(v)
}

/// A polynomial over Q in the given variables; division only by non-zero constants.
pub fn parse_mpoly(vars: &Arc<Vars>, s: &str) -> Result<MPoly<Rat>, Error> {
    parse(&MPoly::zero(vars), s)
}

/// A parametric coefficient; division only by products of designated factors.
pub fn parse_param(space: &Arc<ParamSpace>, s: &str) -> Result<Param, Error> {
    parse(&Param::from_poly(space, MPoly::zero(space.vars())), s)
}

/// `src` as quoted in an error: whole when short, else the 60 characters around byte `at`
/// with `...` for what is left out, so that a message stays readable on one line.
fn excerpt(src: &str, at: usize) -> String {
    const WIDTH: usize = 60;
    if src.chars().count() <= 2 * WIDTH {
        return src.to_string();
    }
    let start = at.saturating_sub(WIDTH / 2);
    let (lo, hi) = (start, (start + WIDTH).min(src.len()));
    // byte positions on char boundaries
    let lo = (0..=lo)
        .rev()
        .find(|&k| src.is_char_boundary(k))
        .unwrap_or(0);
    let hi = (hi..=src.len())
        .find(|&k| src.is_char_boundary(k))
        .unwrap_or(src.len());
    format!(
        "{}{}{}",
        if lo > 0 { "..." } else { "" },
        &src[lo..hi],
        if hi < src.len() { "..." } else { "" }
    )
}

struct Parser<'a, T> {
    s: &'a [u8],
    i: usize,
    ctx: &'a T,
    src: &'a str,
    /// Levels of parentheses and unary signs open at `i`.
    depth: usize,
}

impl<T: Target> Parser<'_, T> {
    /// Runs `f` one nesting level deeper, refusing to go past [`MAX_NESTING`].
    fn nested(&mut self, f: impl FnOnce(&mut Self) -> Result<T, Error>) -> Result<T, Error> {
        if self.depth >= MAX_NESTING {
            return Err(self.err(&format!(
                "more than {MAX_NESTING} levels of parentheses and signs"
            )));
        }
        self.depth += 1;
        let v = f(self);
        self.depth -= 1;
        v
    }
    fn err(&self, what: &str) -> Error {
        Error::Parse(format!(
            "{what} at position {} of '{}'",
            self.i + 1,
            excerpt(self.src, self.i)
        ))
    }
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.s.get(self.i).copied()
    }
    fn expr(&mut self) -> Result<T, Error> {
        let mut v = self.term()?;
        while let Some(c @ (b'+' | b'-')) = self.peek() {
            self.i += 1;
            let t = self.term()?;
            v = if c == b'+' { v.add(&t) } else { v.sub(&t) };
        }
        Ok(v)
    }
    fn term(&mut self) -> Result<T, Error> {
        let mut v = self.unary()?;
        while let Some(c @ (b'*' | b'/')) = self.peek() {
            self.i += 1;
            let t = self.unary()?;
            v = if c == b'*' { v.mul(&t) } else { v.div(&t)? };
        }
        Ok(v)
    }
    fn unary(&mut self) -> Result<T, Error> {
        match self.peek() {
            Some(b'-') => {
                self.i += 1;
                let v = self.nested(|p| p.unary())?;
                Ok(self.ctx.number(Rat::zero()).sub(&v))
            }
            Some(b'+') => {
                self.i += 1;
                self.nested(|p| p.unary())
            }
            _ => self.power(),
        }
    }
    fn power(&mut self) -> Result<T, Error> {
        let base = self.atom()?;
        if self.peek() == Some(b'^') {
            self.i += 1;
            self.ws();
            let start = self.i;
            while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
                self.i += 1;
            }
            let e: u32 = self.src[start..self.i]
                .parse()
                .map_err(|_| self.err("expected a non-negative integer exponent"))?;
            if e > 10_000 {
                return Err(self.err("exponent too large"));
            }
            return Ok(base.pow(e));
        }
        Ok(base)
    }
    fn atom(&mut self) -> Result<T, Error> {
        match self.peek() {
            Some(b'(') => {
                self.i += 1;
                let v = self.nested(|p| p.expr())?;
                if self.peek() != Some(b')') {
                    return Err(self.err("expected ')'"));
                }
                self.i += 1;
                Ok(v)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => {
                let start = self.i;
                while self.i < self.s.len()
                    && (self.s[self.i].is_ascii_digit() || self.s[self.i] == b'.')
                {
                    self.i += 1;
                }
                let r: Rat = self.src[start..self.i]
                    .parse()
                    .map_err(|_| self.err("bad number"))?;
                Ok(self.ctx.number(r))
            }
            Some(c) if c.is_ascii_alphabetic() => {
                let start = self.i;
                while self.i < self.s.len()
                    && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_')
                {
                    self.i += 1;
                }
                self.ctx.name(&self.src[start..self.i])
            }
            Some(_) => Err(self.err("unexpected character")),
            None => Err(self.err("unexpected end")),
        }
    }
}

impl Target for MPoly<Rat> {
    fn number(&self, r: Rat) -> Self {
        MPoly::constant(self.vars(), r)
    }
    fn name(&self, n: &str) -> Result<Self, Error> {
        MPoly::var_named(self.vars(), n)
    }
    fn add(&self, o: &Self) -> Self {
        MPoly::add(self, o)
    }
    fn sub(&self, o: &Self) -> Self {
        MPoly::sub(self, o)
    }
    fn mul(&self, o: &Self) -> Self {
        MPoly::mul(self, o)
    }
    fn div(&self, o: &Self) -> Result<Self, Error> {
        if !o.is_constant() {
            return Err(Error::NotDesignated(format!(
                "{o} (only constants divide a polynomial)"
            )));
        }
        let c = o
            .constant_term()
            .inv()
            .ok_or_else(|| Error::DivisionByZero("0".into()))?;
        Ok(self.scale(&c))
    }
    fn pow(&self, e: u32) -> Self {
        MPoly::pow(self, e)
    }
}

impl Target for Param {
    fn number(&self, r: Rat) -> Self {
        Param::from_rat(r)
    }
    fn name(&self, n: &str) -> Result<Self, Error> {
        self.space()
            .ok_or_else(|| Error::UnknownVariable(n.into(), String::new()))?
            .param(n)
    }
    fn add(&self, o: &Self) -> Self {
        Ring::add(self, o)
    }
    fn sub(&self, o: &Self) -> Self {
        Ring::sub(self, o)
    }
    fn mul(&self, o: &Self) -> Self {
        Ring::mul(self, o)
    }
    fn div(&self, o: &Self) -> Result<Self, Error> {
        Param::div(self, o)
    }
    fn pow(&self, e: u32) -> Self {
        Ring::pow(self, e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Show, Style};

    #[test]
    fn nesting_is_limited_not_a_stack_overflow() {
        let v = Vars::new(&["x"]).unwrap();
        let at = |n: usize| format!("{}x{}", "(".repeat(n), ")".repeat(n));
        assert!(parse_mpoly(&v, &at(MAX_NESTING)).is_ok());
        let e = parse_mpoly(&v, &at(MAX_NESTING + 1))
            .unwrap_err()
            .to_string();
        assert!(e.contains("more than 200 levels"), "{e}");
        let long = parse_mpoly(&v, &at(100_000)).unwrap_err().to_string();
        assert!(
            long.len() < 200 && long.contains("position 202 of '..."),
            "{long}"
        );
        // signs count as levels too; parentheses and signs alternating
        let signs = format!("{}x", "- ".repeat(MAX_NESTING));
        assert_eq!(parse_mpoly(&v, &signs).unwrap(), MPoly::var(&v, 0));
        assert!(parse_mpoly(&v, &format!("-{signs}")).is_err());
        let mixed = format!(
            "{}x{}",
            "-(".repeat(MAX_NESTING / 2),
            ")".repeat(MAX_NESTING / 2)
        );
        assert!(parse_mpoly(&v, &mixed).is_ok());
    }

    #[test]
    fn cas_output_reads_back() {
        let v = Vars::new(&["x", "y"]).unwrap();
        let p = parse_mpoly(&v, "3/2*x^2*y - 4*(x + y)^3 + 0.25").unwrap();
        assert_eq!(parse_mpoly(&v, &p.to_cas()).unwrap(), p);
        let s = ParamSpace::standard();
        let q = parse_param(&s, "-(64*(f1 + f2)^6*(2*f1^2*f2 - mu)/(f1 - f2)^2)").unwrap();
        assert_eq!(q.denom_exps(), &[0, 2]);
        assert_eq!(parse_param(&s, &q.show(Style::Cas)).unwrap(), q);
    }

    #[test]
    fn errors_say_what_and_where() {
        let v = Vars::new(&["x"]).unwrap();
        assert!(matches!(
            parse_mpoly(&v, "x + z"),
            Err(Error::UnknownVariable(..))
        ));
        assert!(matches!(
            parse_mpoly(&v, "x / x"),
            Err(Error::NotDesignated(_))
        ));
        let e = parse_mpoly(&v, "2*(x + 1").unwrap_err();
        assert_eq!(
            e.to_string(),
            "parse error: expected ')' at position 9 of '2*(x + 1'"
        );
        assert!(parse_mpoly(&v, "x^-1").is_err());
        assert!(parse_mpoly(&v, "").is_err());
        let s = ParamSpace::standard();
        assert!(matches!(
            parse_param(&s, "mu/(f1 + 2*f2)"),
            Err(Error::NotDesignated(_))
        ));
    }
}
