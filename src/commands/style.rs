//! The paper's way of writing normal-form coefficients: a common factor pulled out of each
//! H_{2k} (integer content, powers of f1+f2 and f1-f2), and each remaining coefficient
//! collected in powers of mu, e.g. `H4 = 8(f1+f2)^3 (A20 w1^2 + ...)`.

use kamnf_poly::{MPoly, Param, Rat, Ring, Show, Style};

/// `c = common * inner_c` for every coefficient `c`; `common` is a rational times a product
/// of designated factors, as large as possible.
pub fn common_factor(coeffs: &[Param]) -> Param {
    let Some(space) = coeffs.iter().find_map(|c| c.space().cloned()) else {
        return Param::one();
    };
    let fs: Vec<_> = coeffs
        .iter()
        .filter(|c| !c.is_zero())
        .map(|c| c.factored())
        .collect();
    if fs.is_empty() {
        return Param::one();
    }
    let k = space.factors().len();
    let mut content = fs[0].content.abs();
    for f in &fs[1..] {
        content = rat_gcd(&content, &f.content);
    }
    if fs.iter().all(|f| f.content.is_negative()) {
        content = content.neg();
    }
    let mut common = Param::from_rat(content);
    for j in 0..k {
        let up = fs
            .iter()
            .map(|f| f.up.get(j).copied().unwrap_or(0))
            .min()
            .unwrap_or(0);
        let down = fs
            .iter()
            .map(|f| f.down.get(j).copied().unwrap_or(0))
            .max()
            .unwrap_or(0);
        common = common.mul(&space.factor(j).pow(up)).div_factor(j, down);
    }
    common
}

fn rat_gcd(a: &Rat, b: &Rat) -> Rat {
    let n = a.numer().gcd(&b.numer());
    let d = a.denom().lcm(&b.denom());
    Rat::new(n, d).expect("non-zero lcm")
}

/// A polynomial in the parameters written as a sum over powers of `mu` (the last parameter),
/// each coefficient factored: `2 (f1+f2)^2 mu^2 - 2 (f1+f2)(3 f1+f2) mu f2 + ...`.
pub fn collected(p: &Param, style: Style) -> String {
    let Some(space) = p.space().cloned() else {
        return p.show(style);
    };
    let mu = space.vars().len() - 1;
    let f = p.factored();
    if f.down.iter().any(|&e| e > 0) || !f.up.iter().all(|&e| e == 0) {
        return p.show(style);
    }
    let num = p.numer();
    let top = num.degree_in(mu).unwrap_or(0);
    let mut terms = Vec::new();
    for j in (0..=top).rev() {
        let part = num.filter(|e| e[mu] == j);
        if part.is_zero() {
            continue;
        }
        let coeff = Param::from_poly(&space, lower(&part, mu, j));
        let parts = coeff.show_parts(style);
        let mono = match (j, style) {
            (0, _) => String::new(),
            (1, Style::Latex) => "\\mu".into(),
            (1, _) => "mu".into(),
            (_, Style::Latex) => format!("\\mu^{{{j}}}"),
            _ => format!("mu^{j}"),
        };
        let sep = if style == Style::Latex { " " } else { "*" };
        let body = if mono.is_empty() {
            parts.body.clone()
        } else if parts.body == "1" {
            mono
        } else if parts.atom {
            format!("{}{sep}{mono}", parts.body)
        } else {
            format!("({}){sep}{mono}", parts.body)
        };
        terms.push((parts.negative, body));
    }
    kamnf_poly::mpoly::join_terms(terms)
}

fn lower(p: &MPoly<Rat>, var: usize, j: u32) -> MPoly<Rat> {
    let v = p.vars().clone();
    MPoly::from_terms(
        &v,
        p.terms().map(|(mut e, c)| {
            e[var] -= j;
            (e, c.clone())
        }),
    )
    .expect("same ring")
}
