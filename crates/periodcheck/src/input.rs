//! Command-line numbers such as `sqrt(5)/2`, `1/2` or `-0.75`, read by kamnf_poly's one
//! expression reader and evaluated in the working precision (so `sqrt(5)/2` carries 32
//! digits in double-double).

use crate::error::Error;
use crate::working::Working;
use kamnf_poly::parse::{parse, Target};
use kamnf_poly::Rat;

/// A value in the working precision, as the expression reader's target.
#[derive(Clone, Debug, PartialEq)]
struct Value<R>(R);

impl<R: Working> Target for Value<R> {
    type Error = Error;
    fn number(&self, r: Rat) -> Self {
        Value(R::from_rat(&r))
    }
    /// Rounded from the digits as typed, as `R::parse_decimal` does (correct to working
    /// precision), not from the rational.
    fn literal(&self, text: &str, _value: Rat) -> Result<Self, Error> {
        R::parse_decimal(text)
            .map(Value)
            .ok_or_else(|| Error::NotFinite(text.into()))
    }
    fn name(&self, n: &str) -> Result<Self, Error> {
        if n == "sqrt" {
            return Err(Error::FunctionWithoutParentheses(n.into()));
        }
        Err(Error::UnknownName(n.into()))
    }
    fn call(&self, name: &str, arg: Self) -> Result<Self, Error> {
        if name != "sqrt" {
            return Err(Error::UnknownFunction(name.into()));
        }
        if arg.0 < R::zero() {
            return Err(Error::NegativeSqrt);
        }
        Ok(Value(arg.0.sqrt()))
    }
    fn add(&self, o: &Self) -> Self {
        Value(self.0.clone() + &o.0)
    }
    fn sub(&self, o: &Self) -> Self {
        Value(self.0.clone() - &o.0)
    }
    fn mul(&self, o: &Self) -> Self {
        Value(self.0.clone() * &o.0)
    }
    fn div(&self, o: &Self) -> Result<Self, Error> {
        if o.0 == R::zero() {
            return Err(Error::DivisionByZero);
        }
        Ok(Value(self.0.clone() / &o.0))
    }
    fn pow(&self, e: u32) -> Self {
        Value(self.0.powi(e))
    }
    fn neg(&self) -> Self {
        Value(-self.0.clone())
    }
}

/// Evaluates `s`; the error is one line naming the problem.
pub fn eval<R: Working>(s: &str) -> Result<R, Error> {
    let v = parse(&Value(R::zero()), s)?.0;
    if !v.is_finite() {
        const SHOWN: usize = 60;
        let shown = match s.char_indices().nth(SHOWN) {
            Some((k, _)) => format!("{}...", &s[..k]),
            None => s.to_string(),
        };
        return Err(Error::NotFinite(shown));
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::DD;

    #[test]
    fn evaluates_expressions() {
        assert_eq!(eval::<f64>("1/2").unwrap(), 0.5);
        assert_eq!(eval::<f64>("-0.75").unwrap(), -0.75);
        assert_eq!(eval::<f64>("2*(1+3)-4/8").unwrap(), 7.5);
        assert_eq!(eval::<f64>("sqrt(5)/2").unwrap(), 5f64.sqrt() / 2.0);
        assert_eq!(eval::<f64>("1e-4*2").unwrap(), 2e-4);
        assert_eq!(eval::<f64>("2^10 - 2.5E+4").unwrap(), 1024.0 - 25000.0);
        let d: DD = eval("sqrt(5)/2").unwrap();
        assert_eq!(d.to_fixed(30), "1.118033988749894848204586834366");
        // bit for bit what the digits give in the working precision
        for s in [
            "0.1",
            "0.10",
            "-12345.678901234567890123456789",
            "1.5e-3",
            "7",
        ] {
            let want = DD::parse_decimal(s).unwrap();
            let got: DD = eval(s).unwrap();
            assert_eq!((got.hi, got.lo), (want.hi, want.lo), "{s}");
        }
        let z: f64 = eval("-0").unwrap();
        assert!(z == 0.0 && z.is_sign_negative());
    }

    #[test]
    fn rejects_garbage() {
        for (s, what) in [
            ("", "unexpected end"),
            ("abc", "'abc' is not a number"),
            ("1/0", "division by zero"),
            ("sqrt(-1)", "sqrt of a negative number"),
            ("(1", "expected ')'"),
            ("1)", "unexpected character"),
            ("2**3", "unexpected character"),
            ("sqrt 4", "sqrt needs parentheses: sqrt(...)"),
            ("nan", "'nan' is not a number"),
            ("1e999", "'1e999' is not a finite number"),
            ("1e300*1e300", "'1e300*1e300' is not a finite number"),
            ("exp(1)", "unknown function 'exp'"),
        ] {
            let e = eval::<f64>(s).unwrap_err().to_string();
            assert!(e.contains(what), "{s}: {e}");
        }
        let deep = format!("{}1{}", "(".repeat(50_000), ")".repeat(50_000));
        let e = eval::<DD>(&deep).unwrap_err().to_string();
        assert!(e.contains("more than 200 levels") && e.len() < 300, "{e}");
    }
}
