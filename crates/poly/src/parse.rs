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

/// Parses `s` in the ring of `ctx` (any element of it: only its ring is used).
pub fn parse<T: Target>(ctx: &T, s: &str) -> Result<T, Error> {
    let mut p = Parser {
        s: s.as_bytes(),
        i: 0,
        ctx,
        src: s,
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

struct Parser<'a, T> {
    s: &'a [u8],
    i: usize,
    ctx: &'a T,
    src: &'a str,
}

impl<T: Target> Parser<'_, T> {
    fn err(&self, what: &str) -> Error {
        Error::Parse(format!(
            "{what} at position {} of '{}'",
            self.i + 1,
            self.src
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
                let v = self.unary()?;
                Ok(self.ctx.number(Rat::zero()).sub(&v))
            }
            Some(b'+') => {
                self.i += 1;
                self.unary()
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
                let v = self.expr()?;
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
