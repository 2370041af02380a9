//! A researcher's own system, as written in a problem file: canonical pairs, parameters, a
//! Hamiltonian typed as in the paper it comes from, and the equilibrium.
//!
//! ```toml
//! name = "Lagrange point L4, planar circular restricted three-body problem"
//! pairs = [["x", "px"], ["y", "py"]]
//! parameters = { mu = "1/100" }
//! hamiltonian = "(px^2+py^2)/2 + y*px - x*py - (1-mu)/sqrt((x+mu)^2+y^2) - mu/sqrt((x-1+mu)^2+y^2)"
//! equilibrium = { x = "1/2-mu", y = "sqrt(3)/2", px = "-sqrt(3)/2", py = "1/2-mu" }
//! ```
//!
//! This module reads and validates the file (names, keys, shapes); the expressions are read by
//! `kamnf_poly`'s one parser when the problem is solved. Numbers stay exact: a TOML float is
//! taken as the shortest decimal that round-trips it (`0.0109` is 109/10000), and `--set`
//! values are read as expressions (`mu=1/100`, `mu=0.0109`).

use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;

/// The functions and constants of the expression grammar: no variable or parameter may take
/// these names.
pub const RESERVED: &[&str] = &["sqrt", "exp", "log", "sin", "cos", "sinh", "cosh", "pi"];

/// What is wrong with a problem: one line, naming the key or the name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ProblemError {
    /// The TOML does not parse, or a key is unknown, missing or of the wrong type (the
    /// message carries line and column).
    Toml(String),
    /// A name or value that the file's structure allows but the problem does not.
    Invalid(String),
}

impl fmt::Display for ProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProblemError::Toml(m) => write!(f, "problem file: {m}"),
            ProblemError::Invalid(m) => write!(f, "problem: {m}"),
        }
    }
}

impl std::error::Error for ProblemError {}

/// A number or an expression in a problem file.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
enum Value {
    Text(String),
    Integer(i64),
    Float(f64),
}

impl Value {
    fn text(&self, key: &str) -> Result<String, ProblemError> {
        match self {
            Value::Text(s) => Ok(s.clone()),
            Value::Integer(i) => Ok(i.to_string()),
            Value::Float(x) if x.is_finite() => Ok(format!("{x:?}")),
            Value::Float(x) => Err(ProblemError::Invalid(format!(
                "{key} = {x} is not a finite number"
            ))),
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: Option<String>,
    pairs: Vec<Vec<String>>,
    #[serde(default)]
    parameters: BTreeMap<String, Value>,
    hamiltonian: String,
    #[serde(default)]
    equilibrium: BTreeMap<String, Value>,
}

/// A validated problem: every name an identifier, distinct, none reserved.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    pub name: String,
    /// Canonical pairs (q_j, p_j), j = 1..n: dq/dt = dH/dp, dp/dt = -dH/dq.
    pub pairs: Vec<(String, String)>,
    /// Parameter names and their values (expressions in numbers and earlier parameters),
    /// sorted by name.
    pub parameters: Vec<(String, String)>,
    pub hamiltonian: String,
    /// The equilibrium, one expression per variable in the order of [`Problem::variables`]
    /// ("0" where the file gives none).
    pub equilibrium: Vec<String>,
}

fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_')
        && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
}

/// The identifiers of an expression, in order of first appearance.
pub fn identifiers(expr: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let b = expr.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_alphabetic() || c == b'_' {
            let start = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            let w = &expr[start..i];
            if !out.iter().any(|o| o == w) {
                out.push(w.to_string());
            }
        } else if c.is_ascii_digit() || c == b'.' {
            // a number, with its exponent: 1e-3 is not the name e
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                i += 1;
            }
            if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                i += 1;
                if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
                    i += 1;
                }
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
            }
        } else {
            i += 1;
        }
    }
    out
}

impl Problem {
    /// Reads a problem file.
    pub fn from_toml(text: &str) -> Result<Problem, ProblemError> {
        let f: File = toml::from_str(text).map_err(|e| {
            // toml's message spans several lines (a source excerpt); keep its first line and
            // the explanation, which name line, column and key
            let msg = e.to_string();
            let mut lines = msg.lines().filter(|l| !l.trim().is_empty());
            let head = lines.next().unwrap_or("invalid TOML").trim().to_string();
            let why = msg
                .lines()
                .rev()
                .find(|l| !l.trim().is_empty() && !l.trim_start().starts_with('|'))
                .unwrap_or("")
                .trim()
                .to_string();
            ProblemError::Toml(if why.is_empty() || why == head {
                head
            } else {
                format!("{head}: {why}")
            })
        })?;
        let mut pairs = Vec::new();
        for (j, p) in f.pairs.iter().enumerate() {
            match p.as_slice() {
                [q, p] => pairs.push((q.clone(), p.clone())),
                _ => {
                    return Err(ProblemError::Invalid(format!(
                        "pairs[{j}] has {} names; a canonical pair is [\"q\", \"p\"]",
                        p.len()
                    )))
                }
            }
        }
        let parameters = f
            .parameters
            .iter()
            .map(|(k, v)| Ok((k.clone(), v.text(k)?)))
            .collect::<Result<Vec<_>, ProblemError>>()?;
        let mut problem = Problem {
            name: f.name.unwrap_or_else(|| "unnamed problem".into()),
            pairs,
            parameters,
            hamiltonian: f.hamiltonian,
            equilibrium: Vec::new(),
        };
        problem.validate_names()?;
        let vars = problem.variables();
        for k in f.equilibrium.keys() {
            if !vars.contains(k) {
                return Err(ProblemError::Invalid(format!(
                    "equilibrium names {k}, which is not a variable (the variables are {})",
                    vars.join(", ")
                )));
            }
        }
        problem.equilibrium = vars
            .iter()
            .map(|v| f.equilibrium.get(v).map_or(Ok("0".into()), |x| x.text(v)))
            .collect::<Result<_, _>>()?;
        problem.check_expression_names()?;
        Ok(problem)
    }

    /// A problem from a bare Hamiltonian in q1..qn, p1..pn (n the largest index used), at
    /// the origin; any other name is a parameter that `--set` must give.
    pub fn from_hamiltonian(expr: &str) -> Result<Problem, ProblemError> {
        let mut n = 0usize;
        for id in identifiers(expr) {
            for prefix in ["q", "p"] {
                if let Some(k) = id
                    .strip_prefix(prefix)
                    .and_then(|d| d.parse::<usize>().ok())
                {
                    if k == 0 || id != format!("{prefix}{k}") {
                        return Err(ProblemError::Invalid(format!(
                            "{id}: canonical variables are named q1..qn, p1..pn"
                        )));
                    }
                    n = n.max(k);
                }
            }
        }
        if n == 0 {
            return Err(ProblemError::Invalid(
                "the Hamiltonian has no variable q1..qn, p1..pn".into(),
            ));
        }
        let p = Problem {
            name: "the Hamiltonian of --hamiltonian".into(),
            pairs: (1..=n)
                .map(|j| (format!("q{j}"), format!("p{j}")))
                .collect(),
            parameters: Vec::new(),
            hamiltonian: expr.to_string(),
            equilibrium: vec!["0".into(); 2 * n],
        };
        p.validate_names()?;
        Ok(p)
    }

    /// The variables in the engine's order q1, p1, q2, p2, ...
    pub fn variables(&self) -> Vec<String> {
        self.pairs
            .iter()
            .flat_map(|(q, p)| [q.clone(), p.clone()])
            .collect()
    }

    /// The number of degrees of freedom.
    pub fn degrees_of_freedom(&self) -> usize {
        self.pairs.len()
    }

    /// Applies `--set NAME=VALUE,...`: each NAME must be a parameter of the file, or (for a
    /// problem from `--hamiltonian`) a new one.
    pub fn set(&mut self, assignments: &str) -> Result<(), ProblemError> {
        for a in assignments.split(',').filter(|a| !a.trim().is_empty()) {
            let Some((k, v)) = a.split_once('=') else {
                return Err(ProblemError::Invalid(format!(
                    "--set {a}: expected NAME=VALUE"
                )));
            };
            let (k, v) = (k.trim(), v.trim());
            if v.is_empty() {
                return Err(ProblemError::Invalid(format!("--set {k}= has no value")));
            }
            let bare = self.is_bare_hamiltonian();
            let known = self.parameter_list();
            match self.parameters.iter_mut().find(|(n, _)| n == k) {
                Some(slot) => slot.1 = v.to_string(),
                None if bare => {
                    self.parameters.push((k.to_string(), v.to_string()));
                    self.parameters.sort();
                }
                None => {
                    return Err(ProblemError::Invalid(format!(
                        "--set {k}: not a parameter of the problem (its parameters: {known})"
                    )))
                }
            }
        }
        self.validate_names()?;
        self.check_expression_names()
    }

    fn is_bare_hamiltonian(&self) -> bool {
        self.name == "the Hamiltonian of --hamiltonian"
    }

    fn parameter_list(&self) -> String {
        if self.parameters.is_empty() {
            "none".into()
        } else {
            self.parameters
                .iter()
                .map(|(n, _)| n.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        }
    }

    fn validate_names(&self) -> Result<(), ProblemError> {
        if self.pairs.is_empty() {
            return Err(ProblemError::Invalid("pairs is empty".into()));
        }
        let mut seen: Vec<&str> = Vec::new();
        let names = self
            .pairs
            .iter()
            .flat_map(|(q, p)| [q.as_str(), p.as_str()])
            .map(|n| (n, "variable"))
            .chain(
                self.parameters
                    .iter()
                    .map(|(n, _)| (n.as_str(), "parameter")),
            );
        for (n, what) in names {
            if !is_identifier(n) {
                return Err(ProblemError::Invalid(format!(
                    "{what} name {n:?} is not an identifier"
                )));
            }
            if RESERVED.contains(&n) {
                return Err(ProblemError::Invalid(format!(
                    "{what} name {n} is reserved for a function or constant"
                )));
            }
            if seen.contains(&n) {
                return Err(ProblemError::Invalid(format!("the name {n} is used twice")));
            }
            seen.push(n);
        }
        Ok(())
    }

    /// Every name in the Hamiltonian, the equilibrium and the parameter values is known: a
    /// variable (not in the equilibrium or the parameters), a parameter, or reserved.
    pub fn check_expression_names(&self) -> Result<(), ProblemError> {
        let vars = self.variables();
        let params: Vec<&str> = self.parameters.iter().map(|(n, _)| n.as_str()).collect();
        let known = |id: &str, allow_vars: bool| {
            RESERVED.contains(&id)
                || params.contains(&id)
                || (allow_vars && vars.iter().any(|v| v == id))
        };
        for id in identifiers(&self.hamiltonian) {
            if !known(&id, true) {
                return Err(ProblemError::Invalid(format!(
                    "the Hamiltonian uses {id}, which is neither a variable ({}) nor a parameter ({})",
                    vars.join(", "),
                    self.parameter_list()
                )));
            }
        }
        for (v, e) in vars.iter().zip(&self.equilibrium) {
            if let Some(id) = identifiers(e).into_iter().find(|id| !known(id, false)) {
                return Err(ProblemError::Invalid(format!(
                    "equilibrium {v} = {e:?} uses {id}, which is not a parameter"
                )));
            }
        }
        for (i, (n, e)) in self.parameters.iter().enumerate() {
            // a parameter's value may use the parameters before it (in name order): no cycles
            if let Some(id) = identifiers(e)
                .into_iter()
                .find(|id| !RESERVED.contains(&id.as_str()) && !params[..i].contains(&id.as_str()))
            {
                return Err(ProblemError::Invalid(format!(
                    "parameter {n} = {e:?} uses {id}, which is not an earlier parameter"
                )));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const L4: &str = r#"
name = "L4"
pairs = [["x", "px"], ["y", "py"]]
parameters = { mu = "1/100" }
hamiltonian = "(px^2+py^2)/2 + y*px - x*py - (1-mu)/sqrt((x+mu)^2+y^2) - mu/sqrt((x-1+mu)^2+y^2)"
equilibrium = { x = "1/2-mu", y = "sqrt(3)/2", px = "-sqrt(3)/2", py = "1/2-mu" }
"#;

    #[test]
    fn reads_the_l4_problem() {
        let p = Problem::from_toml(L4).unwrap();
        assert_eq!(p.variables(), ["x", "px", "y", "py"]);
        assert_eq!(p.parameters, [("mu".to_string(), "1/100".to_string())]);
        assert_eq!(
            p.equilibrium,
            ["1/2-mu", "-sqrt(3)/2", "sqrt(3)/2", "1/2-mu"]
        );
        assert_eq!(p.degrees_of_freedom(), 2);
    }

    #[test]
    fn numbers_stay_exact_and_set_overrides() {
        let src = L4.replace("mu = \"1/100\"", "mu = 0.0109");
        let mut p = Problem::from_toml(&src).unwrap();
        assert_eq!(p.parameters[0].1, "0.0109");
        p.set("mu=1/3").unwrap();
        assert_eq!(p.parameters[0].1, "1/3");
        let e = p.set("nu=1").unwrap_err().to_string();
        assert_eq!(
            e,
            "problem: --set nu: not a parameter of the problem (its parameters: mu)"
        );
        assert!(p.set("mu").unwrap_err().to_string().contains("NAME=VALUE"));
    }

    #[test]
    fn bad_files_are_one_line_errors_naming_the_place() {
        let e = Problem::from_toml("pairs = [[\"x\", \"px\"]\nhamiltonian = \"x\"")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("problem file: TOML parse error at line"),
            "{e}"
        );
        assert!(!e.contains('\n'), "{e}");
        let e = Problem::from_toml("pairs = [[\"x\", \"px\"]]\nhamiltonian = \"x\"\ncolour = 1")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown field `colour`"), "{e}");
        assert!(e.contains("line 3"), "{e}");
        let e = Problem::from_toml("pairs = [[\"x\", \"px\"]]")
            .unwrap_err()
            .to_string();
        assert!(e.contains("missing field `hamiltonian`"), "{e}");
        let e = Problem::from_toml("pairs = [[\"x\", \"px\"]]\nhamiltonian = \"x*a\"")
            .unwrap_err()
            .to_string();
        assert!(e.contains("uses a, which is neither a variable"), "{e}");
        let e = Problem::from_toml("pairs = [[\"x\", \"x\"]]\nhamiltonian = \"x\"")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "problem: the name x is used twice");
        let e = Problem::from_toml("pairs = [[\"x\", \"exp\"]]\nhamiltonian = \"x\"")
            .unwrap_err()
            .to_string();
        assert!(e.contains("reserved"), "{e}");
        let e = Problem::from_toml(
            "pairs = [[\"x\", \"px\"]]\nhamiltonian = \"x^2\"\nequilibrium = { z = 1 }",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("equilibrium names z"), "{e}");
        let e = Problem::from_toml("pairs = [[\"x\"]]\nhamiltonian = \"x\"")
            .unwrap_err()
            .to_string();
        assert!(e.contains("pairs[0] has 1 names"), "{e}");
    }

    #[test]
    fn a_bare_hamiltonian_takes_its_pairs_from_the_names() {
        let p = Problem::from_hamiltonian("(q1^2+p1^2)/2 + (q3^2+p3^2)/2 + 1e-3*q2^4").unwrap();
        assert_eq!(p.degrees_of_freedom(), 3);
        assert_eq!(p.variables(), ["q1", "p1", "q2", "p2", "q3", "p3"]);
        assert!(Problem::from_hamiltonian("q0^2").is_err());
        assert!(Problem::from_hamiltonian("x^2").is_err());
        let mut p = Problem::from_hamiltonian("(q1^2+p1^2)/2 + a*q1^3").unwrap();
        p.set("a=2").unwrap();
        assert_eq!(p.parameters, [("a".to_string(), "2".to_string())]);
    }

    #[test]
    fn identifiers_skip_exponents() {
        assert_eq!(
            identifiers("1e-3*x + 2.5E+4*sqrt(y_2)"),
            ["x", "sqrt", "y_2"]
        );
    }
}
