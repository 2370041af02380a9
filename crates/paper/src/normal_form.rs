//! The formulas the paper prints, transcribed once from its LaTeX source, and their
//! comparison with the engine.
//!
//! These strings are *inputs* for the comparison, never results: every number kamnf prints is
//! computed. Each is written in the CAS syntax of `kamnf_poly::parse`, with F = (f1+f2).
//!
//! Reading the paper's notation: "1<->2" (proof of Th:KAMUWV, step 3) means "the preceding
//! fragment with the indices 1 and 2 exchanged" — in w1, w2 *and* in f1, f2. Exchanging only
//! the w's cannot be meant: the paper defines A32, which is A31 with f1 and f2 exchanged, and
//! H6 has no other place for it.

use crate::errata::Erratum;
use crate::Error;
use kamnf_birkhoff::invariant_route::linear::linearisation;
use kamnf_birkhoff::invariant_route::route::{second_route, w_vars};
use kamnf_birkhoff::invariant_route::scalar::Params;
use kamnf_birkhoff::NormalForm;
use kamnf_poly::parse::parse_param;
use kamnf_poly::{MPoly, Param, ParamSpace, Rat, Ring, Show, Style};
use kamnf_twist::determinants::twist_determinant;
use std::sync::Arc;

/// The coefficient polynomials A_ij as printed in step 3 of the proof of Th:KAMUWV.
pub const PRINTED_A: &[(&str, &str)] = &[
    ("A20", "(-f1-f2)*mu+(f1+f2)*f2"),
    ("A21", "(-4*f1-4*f2)*mu+8*f1*f2"),
    ("A30", "2*(f1+f2)^2*mu^2-2*(f1+f2)*(3*f1+f2)*mu*f2+4*(f1+f2)*f1*f2^2"),
    ("A31", "15*(f1+f2)^2*mu^2-(f1+f2)*(5*f1^2+44*f1*f2+11*f2^2)*mu+(5*f1^2+38*f1*f2+17*f2^2)*f1*f2"),
    ("A32", "15*(f1+f2)^2*mu^2-(f1+f2)*(11*f1^2+44*f1*f2+5*f2^2)*mu+(17*f1^2+38*f1*f2+5*f2^2)*f1*f2"),
    (
        "A40",
        "-16*(f1+f2)^3*mu^3+2*(f1^2+36*f1*f2+11*f2^2)*(f1+f2)^2*mu^2\
         -2*(f1+f2)*(2*f1^3+55*f1^2*f2+36*f1*f2^2+3*f2^3)*mu*f2+2*(f1+f2)*(f1^2+26*f1*f2+5*f2^2)*f1*f2^2",
    ),
    (
        "A41",
        "-182*(f1+f2)^3*mu^3+26*(3*f1^2+31*f1*f2+8*f2^2)*(f1+f2)^2*mu^2\
         -2*(13*f1+f2)*(f1+f2)*(8*f1^2+49*f1*f2+21*f2^2)*mu*f2+2*(65*f1^3+367*f1^2*f2+267*f1*f2^2+29*f2^3)*f1*f2^2",
    ),
    (
        "A42",
        "-354*(f1+f2)^3*mu^3+3*(95*f1^2+518*f1*f2+95*f2^2)*(f1+f2)^2*mu^2\
         -3*(f1+f2)*(9*f1^4+274*f1^3*f2+850*f1^2*f2^2+274*f1*f2^3+9*f2^4)*mu\
         +3*(9*f1^4+204*f1^3*f2+518*f1^2*f2^2+204*f1*f2^3+9*f2^4)*f1*f2",
    ),
];

/// D4, D6, D8 as printed in step 4 of the proof of Th:KAMUWV (index k: D_{2k}); defined in
/// the engine only while crates/twist's tests read it there.
/// D4, D6, D8 as printed in step 4 of the proof of Th:KAMUWV (index k: D_{2k}).
pub const PRINTED_D: &[(usize, &str)] = &[
    (2, "128*(f1-f2)^2*(f1+f2)^5*(-(f1+f2)*(f1^2+4*f1*f2+f2^2)*mu+(f1^2+10*f1*f2+f2^2)*f1*f2)"),
    (
        3,
        "-2048*(f1+f2)^9*((2*f1^2+13*f1*f2+2*f2^2)*(f1+f2)^2*mu^2-(f1+f2)*(11*f1^2+46*f1*f2+11*f2^2)*mu*f1*f2\
         +(9*f1^2+50*f1*f2+9*f2^2)*f1^2*f2^2)*(f1-f2)",
    ),
    (
        4,
        "16384*(f1+f2)^11*(-2*(8*f1^4+91*f1^3*f2+177*f1^2*f2^2+91*f1*f2^3+8*f2^4)*(f1+f2)^3*mu^3\
         +(2*f1^6+150*f1^5*f2+1113*f1^4*f2^2+1970*f1^3*f2^3+1113*f1^2*f2^4+150*f1*f2^5+2*f2^6)*(f1+f2)^2*mu^2\
         -(f1+f2)*(4*f1^6+345*f1^5*f2+2226*f1^4*f2^2+3850*f1^3*f2^3+2226*f1^2*f2^4+345*f1*f2^5+4*f2^6)*mu*f1*f2\
         +(2*f1^6+211*f1^5*f2+1466*f1^4*f2^2+2642*f1^3*f2^3+1466*f1^2*f2^4+211*f1*f2^5+2*f2^6)*f1^2*f2^2)",
    ),
];

/// A printed H_{2k}: prefactor and the fragment before "1<->2", as (name of A, multiplier,
/// exponent of w1, exponent of w2), exactly as printed.
pub struct PrintedH {
    pub k: usize,
    pub prefactor: &'static str,
    pub fragment: &'static [(&'static str, &'static str, u32, u32)],
    /// The printed LaTeX, for reports.
    pub latex: &'static str,
}

pub const PRINTED_H: &[PrintedH] = &[
    PrintedH {
        k: 2,
        prefactor: "8*(f1+f2)^3",
        fragment: &[("A20", "1", 2, 0), ("A11", "1/2", 1, 1)],
        latex: r"H_4=8(f_1+f_2)^3\Bigl(A_{20}w_1^2+\frac12A_{11}w_1w_2+1\leftrightarrow2\Bigr)",
    },
    PrintedH {
        k: 3,
        prefactor: "-32*(f1+f2)^5/(f1-f2)^2",
        fragment: &[("A30", "1", 4, 0), ("A31", "1", 2, 1)],
        latex: r"H_6=-\frac{32(f_1+f_2)^5}{(f_1-f_2)^2}\Bigl(A_{30}w_1^4+A_{31}w_1^2w_2+1\leftrightarrow2\Bigr)",
    },
    PrintedH {
        k: 4,
        prefactor: "-64*(f1+f2)^7/(f1-f2)^4",
        fragment: &[("A40", "1", 4, 0), ("A41", "1", 3, 1), ("A42", "1/2", 2, 2)],
        latex: r"H_8=-\frac{64(f_1+f_2)^7}{(f_1-f_2)^4}\Bigl(A_{40}w_1^4+A_{41}w_1^3w_2+\frac12A_{42}w_1^2w_2^2+1\leftrightarrow2\Bigr)",
    },
];

/// The linearisation matrix as printed in step 2 (rows of (q1, q2, u1, u2)).
pub const PRINTED_LINEARISATION: [[&str; 4]; 4] = [
    ["0", "1/2*(f1+f1)", "f1+f2", "0"],
    ["-1/2*(f1+f2)", "0", "0", "f1+f2"],
    ["-(f1-f2)^2/(4*(f1+f2))", "0", "0", "1/2*(f1+f2)"],
    ["0", "-(f1-f2)^2/(4*(f1+f2))", "-1/2*(f1+f2)", "0"],
];

/// f1 <-> f2 in a coefficient.
pub fn swap_f(p: &Param) -> Param {
    let Some(space) = p.space().cloned() else {
        return p.clone();
    };
    let v = space.vars();
    let images = vec![MPoly::var(v, 1), MPoly::var(v, 0), MPoly::var(v, 2)];
    let num = Param::from_poly(
        &space,
        p.numer().compose(&images).expect("three parameters"),
    );
    // f1+f2 is symmetric; f1-f2 changes sign
    let mut out = num;
    for (k, &e) in p.denom_exps().iter().enumerate() {
        let sign = if k == 1 && e % 2 == 1 { -1 } else { 1 };
        out = out.div_factor(k, e).mul(&Param::from_i64(sign));
    }
    out
}

/// w1 <-> w2 in a normal-form part.
pub fn swap_w<S: Ring>(p: &MPoly<S>) -> MPoly<S> {
    MPoly::from_terms(
        p.vars(),
        p.terms().map(|(e, c)| (vec![e[1], e[0]], c.clone())),
    )
    .expect("same ring")
}

/// How a printed H is read, and what had to be decided to read it at all.
pub struct Reading {
    pub h: MPoly<Param>,
    /// (what was printed, what is read, why)
    pub decisions: Vec<(String, String, String)>,
}

fn lookup(
    space: &Arc<ParamSpace>,
    name: &str,
    k: usize,
    decisions: &mut Vec<(String, String, String)>,
) -> Result<Param, Error> {
    if let Some((_, s)) = PRINTED_A.iter().find(|(n, _)| *n == name) {
        return Ok(parse_param(space, s)?);
    }
    // The only undefined name is A11 in H4; the printed list has A20 and A21 for H4, and
    // A21 is the one not used elsewhere.
    let alt = format!("A{}{}", k, &name[2..]);
    let s = PRINTED_A
        .iter()
        .find(|(n, _)| *n == alt)
        .ok_or_else(|| kamnf_poly::Error::Parse(format!("{name} is not printed")))?
        .1;
    decisions.push((
        name.into(),
        alt.clone(),
        format!(
            "{name} is used in H{} but never defined; {alt} is defined and used nowhere",
            2 * k
        ),
    ));
    Ok(parse_param(space, s)?)
}

/// The printed H_{2k} as a polynomial, with "1<->2" expanded.
pub fn read_printed(ph: &PrintedH) -> Result<Reading, Error> {
    let space = kamnf_birkhoff::invariant_route::scalar::paper_space();
    let wv = w_vars();
    let mut decisions = Vec::new();
    let pre = parse_param(&space, ph.prefactor)?;
    let mut h = MPoly::zero(&wv);
    for &(name, mult, a, b) in ph.fragment {
        let c = lookup(&space, name, ph.k, &mut decisions)?.mul(&parse_param(&space, mult)?);
        let (mut a, b) = (a, b);
        if a + b != ph.k as u32 {
            let fixed = ph.k as u32 - b;
            decisions.push((
                format!("w1^{a} w2^{b}"),
                format!("w1^{fixed} w2^{b}"),
                format!(
                    "H{} is homogeneous of degree {} in w; only the exponent of w1 can be off",
                    2 * ph.k,
                    ph.k
                ),
            ));
            a = fixed;
        }
        let t = MPoly::monomial(&wv, &[a, b], c.clone())?;
        let s = MPoly::monomial(&wv, &[b, a], swap_f(&c))?;
        // fragment + its mirror; on w1^j w2^j the two halves (each with the printed 1/2) add up
        h = h + t + s;
    }
    Ok(Reading {
        h: h.scale(&pre),
        decisions,
    })
}

/// Compares the printed H4, H6, H8 with the engine's and the printed linearisation with the
/// computed one; confirms each engine value by the complex Birkhoff route at a rational point.
pub fn normal_form_errata(nf: &NormalForm<Param>) -> Result<Vec<Erratum>, Error> {
    let mut out = Vec::new();
    let space = kamnf_birkhoff::invariant_route::scalar::paper_space();
    // the second route, at one rational point, for the confirmations
    let point = [
        Rat::from(3),
        Rat::from(1),
        "1/2".parse::<Rat>().expect("1/2"),
    ];
    let p = Params::at(point[0].clone(), point[1].clone(), point[2].clone())?;
    let route2 = second_route(&p, nf.order.min(4))?;
    let at = nf.at(&point)?;
    let confirm = |k: usize| -> String {
        if at.h[k] == route2[k] {
            "The independent complex Birkhoff route gives the engine's value (checked at f1=3, f2=1, mu=1/2).".into()
        } else {
            "WARNING: the complex Birkhoff route disagrees with the engine here.".into()
        }
    };
    for ph in PRINTED_H.iter().filter(|ph| ph.k <= nf.order as usize) {
        let r = read_printed(ph)?;
        for (printed, read, why) in &r.decisions {
            let kind = if printed.starts_with('A') {
                "label"
            } else {
                "exponent"
            };
            out.push(Erratum {
                item: format!("H{} (proof of Th:KAMUWV, step 3)", 2 * ph.k),
                printed: printed.clone(),
                computed: read.clone(),
                kind: kind.into(),
                explanation: format!(
                    "{why}. With this reading the printed H{} is compared below.",
                    2 * ph.k
                ),
            });
        }
        let engine = &nf.h[ph.k];
        if r.h == *engine {
            continue;
        }
        // the paper's own D_{2k} decides between the printed H and the engine's
        let printed_d = PRINTED_D
            .iter()
            .find(|(k, _)| *k == ph.k)
            .map(|(_, s)| parse_param(&space, s))
            .transpose()?;
        let d_of = |h: &MPoly<Param>| twist_determinant(h, &nf.omega);
        let d_verdict = match &printed_d {
            Some(d) => format!(
                "Computed: D{k2} = H{k2}(omega2, omega1) from the engine's H{k2} {} the printed D{k2}; from the printed H{k2} it {}.",
                if d_of(engine)? == *d { "equals" } else { "differs from" },
                if d_of(&r.h)? == *d { "equals it too" } else { "does not" },
                k2 = 2 * ph.k
            ),
            None => String::new(),
        };
        // the printed H up to the two misprints seen in it: w1/w2 exchanged, overall sign
        let found = [(true, false), (false, true), (true, true)]
            .into_iter()
            .find(|&(sw, ng)| {
                let mut x = if sw { swap_w(&r.h) } else { r.h.clone() };
                if ng {
                    x = x.neg();
                }
                x == *engine
            });
        if let Some((sw, ng)) = found {
            let item = format!("H{} (proof of Th:KAMUWV, step 3)", 2 * ph.k);
            if sw {
                out.push(Erratum {
                    item: item.clone(),
                    printed: ph.latex.into(),
                    computed: engine.show_as(Style::Cas),
                    kind: "swap".into(),
                    explanation: format!(
                        "Every printed coefficient stands on the mirror monomial: the printed H{k2} is the engine's with w1 and \
                         w2 exchanged (equivalently, with f1 and f2 exchanged in the A_ij){also}. The engine's w1 is the mode of \
                         frequency omega1 (H2 = omega1 w1 - omega2 w2). {d_verdict} {c}",
                        k2 = 2 * ph.k,
                        also = if ng { ", and its sign is flipped, see the next item" } else { "" },
                        c = confirm(ph.k)
                    ),
                });
            }
            if ng {
                out.push(Erratum {
                    item,
                    printed: ph.prefactor.into(),
                    computed: parse_param(&kamnf_birkhoff::invariant_route::scalar::paper_space(), ph.prefactor)?.neg().show(Style::Cas),
                    kind: "sign".into(),
                    explanation: format!(
                        "The prefactor of H{} has the wrong sign: with it negated (and the w1/w2 labels exchanged as \
                         above) every coefficient agrees with the engine. {}",
                        2 * ph.k,
                        confirm(ph.k)
                    ),
                });
            }
            continue;
        }
        // no global explanation: coefficient by coefficient
        for (e, c) in engine.terms() {
            let pc = r.h.coeff(&e);
            if pc == *c {
                continue;
            }
            let swapped = r.h.coeff(&[e[1], e[0]]);
            let kind = if swapped == *c {
                "swap"
            } else if pc.neg() == *c {
                "sign"
            } else {
                "coefficient"
            };
            out.push(Erratum {
                item: format!("H{} coefficient of w1^{} w2^{}", 2 * ph.k, e[0], e[1]),
                printed: pc.show(Style::Cas),
                computed: c.show(Style::Cas),
                kind: kind.into(),
                explanation: confirm(ph.k),
            });
        }
    }
    // step 2: the linearisation
    let lin = linearisation(&Params::symbolic())?;
    for (i, row) in PRINTED_LINEARISATION.iter().enumerate() {
        for (j, s) in row.iter().enumerate() {
            let printed = parse_param(&space, s)?;
            if printed != lin[i][j] {
                out.push(Erratum {
                    item: format!("linearisation matrix, row {}, column {} (proof of Th:KAMUWV, step 2)", i + 1, j + 1),
                    printed: s.to_string(),
                    computed: lin[i][j].show(Style::Cas),
                    kind: if s.contains("f1+f1") { "subscript" } else { "coefficient" }.into(),
                    explanation: "The entry is d(dq1/dt)/dq2 = (f1+f2)/2 from H2; the matrix is otherwise as printed, and its \
                                  mirror entry (row 2, column 1) is -(f1+f2)/2."
                        .into(),
                });
            }
        }
    }
    Ok(out)
}
