//! A certificate for a Birkhoff normal form of a user's Hamiltonian: the generating functions
//! the engine returned, applied to H by a second, deliberately plain Lie transform, give the
//! printed normal form through degree 2N.
//!
//! Why it is independent of [`crate::complex_birkhoff`]: it works in the real canonical
//! variables (q1, p1, q2, p2) over Q, not in the complex (x, y) over Q(i); its bracket is
//! written out from partial derivatives in (q, p); its Lie series is a plain loop of its own
//! (not the shared `lie_series::lie_transform`, which the engine itself uses); and it compares with the normal form as printed, a polynomial in
//! I1, I2, expanded back in (q, p). The only thing it takes from the engine is the list of
//! generating functions, which it first converts to (q, p) with `x = q + i p`,
//! `y = q - i p` and checks to be real.
//!
//! What a passing certificate proves: with `Phi` the composition of the time-one maps of the
//! real polynomial Hamiltonians G_3, ..., G_{2N} (real-analytic, symplectic, tangent to the
//! identity), `H o Phi = H2 + H4(I) + ... + H_{2N}(I) + O(|z|^{2N+1})`, exactly. That is the
//! hypothesis "H is in Birkhoff normal form through degree 2N" of the theorems in
//! [`crate::arnold`].

use kamnf_poly::{Gauss, MPoly, Rat, Ring, Style};
use std::fmt;

use crate::user_hamiltonian::{actions_in_qp, qp_vars};

/// Why a certificate was rejected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Rejection {
    /// A generating function is not real in (q, p): its image is not a real map.
    NotReal { degree: usize, term: String },
    /// `exp(ad G) H` and the normal form differ at this degree; the difference (CAS form,
    /// possibly long).
    Mismatch { degree: u32, difference: String },
    /// Malformed data (wrong variables, a normal form part in the wrong variables).
    Malformed(String),
}

impl fmt::Display for Rejection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rejection::NotReal { degree, term } => write!(
                f,
                "the generating function of degree {degree} is not real in (q, p): term {term}"
            ),
            Rejection::Mismatch { degree, difference } => write!(
                f,
                "exp(ad G) H differs from the normal form at degree {degree} by {difference}"
            ),
            Rejection::Malformed(m) => write!(f, "malformed data: {m}"),
        }
    }
}

impl std::error::Error for Rejection {}

/// A verified certificate.
#[derive(Clone, Debug)]
pub struct Certificate {
    /// The generating functions in (q1, p1, q2, p2), by degree (entries below 3 are zero).
    pub generators: Vec<MPoly<Rat>>,
    /// The degree through which `exp(ad G) H` equals the normal form.
    pub max_degree: u32,
    /// How many coefficients in (q, p) were compared (those of both sides, through the degree).
    pub compared_terms: usize,
}

/// `{F, G} = sum_j dF/dp_j dG/dq_j - dF/dq_j dG/dp_j` in (q1, p1, q2, p2), the bracket of
/// [`crate::invariant_route::invariants`] (in complex coordinates it is `2i sum (F_x G_y - F_y G_x)`).
pub fn poisson(f: &MPoly<Rat>, g: &MPoly<Rat>) -> MPoly<Rat> {
    let mut acc = MPoly::zero(f.vars());
    for j in 0..2 {
        let (q, p) = (2 * j, 2 * j + 1);
        acc = acc + f.derivative(p) * g.derivative(q) - f.derivative(q) * g.derivative(p);
    }
    acc
}

/// `exp(ad G) H = H + {G, H} + {G, {G, H}}/2! + ...`, truncated at `max_degree`. G has
/// degree at least 3, so each bracket raises the lowest degree and the series ends. The terms
/// are kept as homogeneous parts only so that no product past `max_degree` is formed.
pub fn lie_apply(h: &MPoly<Rat>, g: &MPoly<Rat>, max_degree: u32) -> MPoly<Rat> {
    let n = max_degree as usize;
    let parts = |p: &MPoly<Rat>| -> Vec<MPoly<Rat>> {
        (0..=max_degree).map(|d| p.homogeneous_part(d)).collect()
    };
    let gs = parts(g);
    let mut acc = h.truncate(max_degree);
    let mut term = parts(&acc);
    let mut j = 1i64;
    while term.iter().any(|t| !t.is_zero()) {
        let inv = Rat::new(1.into(), j.into()).expect("j > 0");
        let mut next = vec![MPoly::zero(h.vars()); n + 1];
        for (dg, gd) in gs.iter().enumerate().filter(|(_, p)| !p.is_zero()) {
            for (dt, t) in term.iter().enumerate().filter(|(_, p)| !p.is_zero()) {
                // {G_dg, T_dt} has degree dg + dt - 2
                if dg + dt >= 2 && dg + dt - 2 <= n {
                    next[dg + dt - 2] = &next[dg + dt - 2] + &poisson(gd, t);
                }
            }
        }
        term = next.iter().map(|p| p.scale(&inv)).collect();
        for t in &term {
            acc = &acc + t;
        }
        j += 1;
        if j > 2 * n as i64 + 2 {
            // only a generating function with parts of degree <= 2 gets here (not a normal
            // form's); its series need not end
            break;
        }
    }
    acc
}

/// A generating function in (x1, y1, x2, y2) over Q(i) as a real polynomial in
/// (q1, p1, q2, p2), with `x_j = q_j + i p_j`, `y_j = q_j - i p_j`.
pub fn to_real(g: &MPoly<Gauss>, degree: usize) -> Result<MPoly<Rat>, Rejection> {
    let v = qp_vars();
    let var = |k| MPoly::<Gauss>::var(&v, k);
    let i = MPoly::constant(&v, Gauss::i());
    let images = [
        var(0) + &i * &var(1),
        var(0) - &i * &var(1),
        var(2) + &i * &var(3),
        var(2) - &i * &var(3),
    ];
    if g.vars().len() != 4 {
        return Err(Rejection::Malformed(format!(
            "a generating function in {} variables",
            g.vars().len()
        )));
    }
    let gq = g
        .compose(&images)
        .map_err(|e| Rejection::Malformed(e.to_string()))?;
    if let Some((e, c)) = gq.terms().find(|(_, c)| !c.im.is_zero()) {
        let mono = MPoly::monomial(&v, &e, c.clone()).expect("four exponents");
        return Err(Rejection::NotReal {
            degree,
            term: mono.show_as(Style::Text),
        });
    }
    Ok(gq.map_coeffs(|c| c.re.clone()))
}

/// `sum_k H_{2k}(I1, I2)` with `I_j = (q_j^2 + p_j^2)/2`, in (q1, p1, q2, p2).
pub fn normal_form_in_qp(parts: &[MPoly<Rat>]) -> Result<MPoly<Rat>, Rejection> {
    let actions = actions_in_qp();
    let mut acc = MPoly::zero(&qp_vars());
    for p in parts {
        if p.vars().names() != ["I1", "I2"] {
            return Err(Rejection::Malformed(format!(
                "a normal form part in [{}], not (I1, I2)",
                p.vars().names().join(", ")
            )));
        }
        acc = &acc + &p.compose(&actions).expect("two images");
    }
    Ok(acc)
}

/// Checks that `exp(ad G_{2N}) ... exp(ad G_3) h` equals `sum_k normal_form[k]` (in I1, I2)
/// through `max_degree`; `generators[d]` is the generating function of degree d in
/// (x1, y1, x2, y2), as [`crate::normal_form::NormalForm::complex_generators`] holds them.
pub fn certify(
    h: &MPoly<Rat>,
    generators: &[MPoly<Gauss>],
    normal_form: &[MPoly<Rat>],
    max_degree: u32,
) -> Result<Certificate, Rejection> {
    if h.vars().names() != qp_vars().names() {
        return Err(Rejection::Malformed(format!(
            "H in [{}], not (q1, p1, q2, p2)",
            h.vars().names().join(", ")
        )));
    }
    let real: Vec<MPoly<Rat>> = generators
        .iter()
        .enumerate()
        .map(|(d, g)| to_real(g, d))
        .collect::<Result<_, _>>()?;
    let mut image = h.truncate(max_degree);
    for g in &real {
        image = lie_apply(&image, g, max_degree);
    }
    let nf = normal_form_in_qp(normal_form)?.truncate(max_degree);
    let diff = &image - &nf;
    if let Some(d) = diff.terms().map(|(e, _)| e.iter().sum::<u32>()).min() {
        let part = diff.homogeneous_part(d);
        let mut s = part.show_as(Style::Cas);
        if s.len() > 200 {
            let head: String = s.chars().take(200).collect();
            s = format!("{head}... ({} terms)", part.len());
        }
        return Err(Rejection::Mismatch {
            degree: d,
            difference: s,
        });
    }
    Ok(Certificate {
        generators: real,
        max_degree,
        compared_terms: image.len().max(nf.len()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::parse::parse_mpoly;

    #[test]
    fn bracket_is_the_crate_convention() {
        // {q, p} = -1 with {F, G} = F_p G_q - F_q G_p
        let v = qp_vars();
        let q1 = MPoly::<Rat>::var(&v, 0);
        let p1 = MPoly::<Rat>::var(&v, 1);
        assert_eq!(poisson(&q1, &p1), MPoly::constant(&v, Rat::from(-1)));
        let h = parse_mpoly(&v, "q1^2 + p1^2").unwrap();
        let g = parse_mpoly(&v, "q1^3").unwrap();
        // {q1^3, h} = -3 q1^2 * 2 p1 = -6 q1^2 p1; {q1^3, -6 q1^2 p1}/2! = 9 q1^4; then 0
        assert_eq!(
            lie_apply(&h, &g, 4),
            parse_mpoly(&v, "q1^2 + p1^2 - 6*q1^2*p1 + 9*q1^4").unwrap()
        );
    }
}
