//! A tiny expression evaluator for command-line numbers such as `sqrt(5)/2`, `1/2` or
//! `-0.75`: decimal literals, `+ - * /`, unary minus, parentheses and `sqrt(...)`,
//! evaluated in the working precision (so `sqrt(5)/2` carries 32 digits in double-double).

use crate::float::Real;

/// Evaluates `s`; the error is one line naming the problem.
pub fn eval<R: Real>(s: &str) -> Result<R, String> {
    let toks = lex(s)?;
    let mut p = Parser {
        toks: &toks,
        pos: 0,
    };
    let v: R = p.sum()?;
    if p.pos != toks.len() {
        return Err(format!("'{s}': unexpected '{}'", toks[p.pos].show()));
    }
    if !v.is_finite() {
        return Err(format!("'{s}' is not a finite number"));
    }
    Ok(v)
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(String),
    Op(char),
    Sqrt,
}

impl Tok {
    fn show(&self) -> String {
        match self {
            Tok::Num(n) => n.clone(),
            Tok::Op(c) => c.to_string(),
            Tok::Sqrt => "sqrt".into(),
        }
    }
}

fn lex(s: &str) -> Result<Vec<Tok>, String> {
    let b = s.as_bytes();
    let mut i = 0;
    let mut out = Vec::new();
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || c == b'.' {
            let st = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                i += 1;
            }
            if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                let mut j = i + 1;
                if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                    j += 1;
                }
                if j < b.len() && b[j].is_ascii_digit() {
                    while j < b.len() && b[j].is_ascii_digit() {
                        j += 1;
                    }
                    i = j;
                }
            }
            out.push(Tok::Num(s[st..i].to_string()));
        } else if b"+-*/()".contains(&c) {
            out.push(Tok::Op(c as char));
            i += 1;
        } else if s[i..].starts_with("sqrt") {
            out.push(Tok::Sqrt);
            i += 4;
        } else {
            let ch = s[i..].chars().next().unwrap_or('?');
            return Err(format!("'{s}' is not a number or expression (unexpected '{ch}'; allowed: numbers, + - * /, sqrt(), parentheses)"));
        }
    }
    if out.is_empty() {
        return Err("empty number".into());
    }
    Ok(out)
}

struct Parser<'a> {
    toks: &'a [Tok],
    pos: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }
    fn sum<R: Real>(&mut self) -> Result<R, String> {
        let mut v = self.product()?;
        while let Some(Tok::Op(c @ ('+' | '-'))) = self.peek() {
            let c = *c;
            self.pos += 1;
            let r: R = self.product()?;
            v = if c == '+' { v + r } else { v - r };
        }
        Ok(v)
    }
    fn product<R: Real>(&mut self) -> Result<R, String> {
        let mut v = self.unary()?;
        while let Some(Tok::Op(c @ ('*' | '/'))) = self.peek() {
            let c = *c;
            self.pos += 1;
            let r: R = self.unary()?;
            if c == '*' {
                v *= r;
            } else {
                if r == R::zero() {
                    return Err("division by zero".into());
                }
                v = v / r;
            }
        }
        Ok(v)
    }
    fn unary<R: Real>(&mut self) -> Result<R, String> {
        match self.peek() {
            Some(Tok::Op('-')) => {
                self.pos += 1;
                Ok(-self.unary::<R>()?)
            }
            Some(Tok::Op('+')) => {
                self.pos += 1;
                self.unary()
            }
            _ => self.atom(),
        }
    }
    fn atom<R: Real>(&mut self) -> Result<R, String> {
        match self.peek().cloned() {
            Some(Tok::Num(n)) => {
                self.pos += 1;
                R::parse_decimal(&n).ok_or_else(|| format!("'{n}' is not a number"))
            }
            Some(Tok::Op('(')) => {
                self.pos += 1;
                let v = self.sum()?;
                self.expect_close()?;
                Ok(v)
            }
            Some(Tok::Sqrt) => {
                self.pos += 1;
                if self.peek() != Some(&Tok::Op('(')) {
                    return Err("sqrt needs parentheses: sqrt(...)".into());
                }
                self.pos += 1;
                let v: R = self.sum()?;
                self.expect_close()?;
                if v < R::zero() {
                    return Err("sqrt of a negative number".into());
                }
                Ok(v.sqrt())
            }
            Some(t) => Err(format!("unexpected '{}'", t.show())),
            None => Err("unexpected end of expression".into()),
        }
    }
    fn expect_close(&mut self) -> Result<(), String> {
        if self.peek() == Some(&Tok::Op(')')) {
            self.pos += 1;
            Ok(())
        } else {
            Err("missing ')'".into())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dd::DD;

    #[test]
    fn evaluates_expressions() {
        assert_eq!(eval::<f64>("1/2").unwrap(), 0.5);
        assert_eq!(eval::<f64>("-0.75").unwrap(), -0.75);
        assert_eq!(eval::<f64>("2*(1+3)-4/8").unwrap(), 7.5);
        assert_eq!(eval::<f64>("sqrt(5)/2").unwrap(), 5f64.sqrt() / 2.0);
        assert_eq!(eval::<f64>("1e-4*2").unwrap(), 2e-4);
        let d: DD = eval("sqrt(5)/2").unwrap();
        assert_eq!(d.to_fixed(30), "1.118033988749894848204586834366");
    }

    #[test]
    fn rejects_garbage() {
        for s in [
            "", "abc", "1/0", "sqrt(-1)", "(1", "1)", "2**3", "sqrt 4", "nan", "1e999",
        ] {
            assert!(eval::<f64>(s).is_err(), "{s}");
        }
    }
}
