//! The paper's way of writing normal-form coefficients: a common factor pulled out of each
//! H_{2k} (integer content, powers of f1+f2 and f1-f2), and each remaining coefficient
//! collected in powers of mu, e.g. `H4 = 8(f1+f2)^3 (A20 w1^2 + ...)`, with
//! `A30 = 2(f1+f2)^2 mu^2 - 2(f1+f2)(3f1+f2) mu f2 + ...`.

use kamnf_poly::mpoly::latex_name;
use kamnf_poly::{MPoly, Param, ParamSpace, Rat, Ring, Show, Style};
use std::sync::Arc;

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
    let mut content = fs[0].content.abs();
    for f in &fs[1..] {
        content = rat_gcd(&content, &f.content);
    }
    if fs.iter().all(|f| f.content.is_negative()) {
        content = content.neg();
    }
    let mut common = Param::from_rat(content);
    for j in 0..space.factors().len() {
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
    Rat::new(a.numer().gcd(&b.numer()), a.denom().lcm(&b.denom())).expect("non-zero lcm")
}

/// A coefficient written out: its sign, and its terms (one line each, when long).
pub struct Collected {
    pub negative: bool,
    pub lines: Vec<String>,
}

fn pw(name: &str, e: u32, style: Style) -> String {
    match (e, style) {
        (0, _) => String::new(),
        (1, _) => name.to_string(),
        (_, Style::Latex) => format!("{name}^{{{e}}}"),
        _ => format!("{name}^{e}"),
    }
}

/// `content * factors * (rest) * monomial` of a polynomial in the parameters without `mu`,
/// with the largest monomial (in f1, f2) pulled out as the paper does (`(3f1+f2) f2`).
fn product_form(space: &Arc<ParamSpace>, p: &MPoly<Rat>, style: Style) -> (bool, String, String) {
    let n = p.vars().len();
    let lo: Vec<u32> = (0..n)
        .map(|i| p.terms().map(|(e, _)| e[i]).min().unwrap_or(0))
        .collect();
    let shifted = MPoly::from_terms(
        p.vars(),
        p.terms()
            .map(|(e, c)| (e.iter().zip(&lo).map(|(a, b)| a - b).collect(), c.clone())),
    )
    .expect("same ring");
    let f = Param::from_poly(space, shifted).factored();
    let sep = if style == Style::Latex { " " } else { "*" };
    let mut parts = Vec::new();
    let (cn, cd) = (f.content.numer().abs(), f.content.denom());
    let cnum = if cd.is_one() {
        cn.to_string()
    } else {
        Rat::new(cn, cd).expect("non-zero").show(style)
    };
    for (k, &e) in f.up.iter().enumerate() {
        if e > 0 {
            let base = format!("({})", space.factors()[k].show_as(style));
            parts.push(pw(&base, e, style));
        }
    }
    if !f.rest.is_constant() {
        parts.push(if f.rest.len() == 1 {
            f.rest.show_as(style)
        } else {
            format!("({})", f.rest.show_as(style))
        });
    }
    let mono: Vec<String> = (0..n)
        .filter(|&i| lo[i] > 0)
        .map(|i| {
            let nm = &p.vars().names()[i];
            pw(
                &if style == Style::Latex {
                    latex_name(nm)
                } else {
                    nm.clone()
                },
                lo[i],
                style,
            )
        })
        .collect();
    if cnum != "1" || parts.is_empty() && mono.is_empty() {
        parts.insert(0, cnum);
    }
    (f.content.is_negative(), parts.join(sep), mono.join(sep))
}

/// A coefficient as a sum over powers of `mu` (the last parameter), each term factored.
pub fn collected(p: &Param, style: Style) -> Collected {
    let Some(space) = p.space().cloned() else {
        let s = p.show_parts(style);
        return Collected {
            negative: s.negative,
            lines: vec![s.body],
        };
    };
    if p.denom_exps().iter().any(|&e| e > 0) {
        let s = p.show_parts(style);
        return Collected {
            negative: s.negative,
            lines: vec![s.body],
        };
    }
    let mu = space.vars().len() - 1;
    let num = p.numer();
    let top = num.degree_in(mu).unwrap_or(0);
    let mu_name = if style == Style::Latex {
        latex_name(&space.vars().names()[mu])
    } else {
        space.vars().names()[mu].clone()
    };
    let sep = if style == Style::Latex { " " } else { "*" };
    let mut terms = Vec::new();
    for j in (0..=top).rev() {
        let part = num.filter(|e| e[mu] == j);
        if part.is_zero() {
            continue;
        }
        let lowered = MPoly::from_terms(
            part.vars(),
            part.terms().map(|(mut e, c)| {
                e[mu] -= j;
                (e, c.clone())
            }),
        )
        .expect("same ring");
        let (neg, body, mono) = product_form(&space, &lowered, style);
        let pieces: Vec<String> = [body, pw(&mu_name, j, style), mono]
            .into_iter()
            .filter(|s| !s.is_empty() && s != "1")
            .collect();
        terms.push((
            neg,
            if pieces.is_empty() {
                "1".into()
            } else {
                pieces.join(sep)
            },
        ));
    }
    if terms.len() == 1 {
        let (neg, t) = terms.pop().expect("one term");
        return Collected {
            negative: neg,
            lines: vec![t],
        };
    }
    // one line per power of mu; the sign of each later line leads it
    let first_neg = terms[0].0;
    let mut lines = vec![terms[0].1.clone()];
    for (neg, t) in &terms[1..] {
        lines.push(format!("{} {t}", if *neg { "-" } else { "+" }));
    }
    if first_neg {
        lines[0] = format!("-{}", lines[0]);
    }
    Collected {
        negative: false,
        lines,
    }
}
