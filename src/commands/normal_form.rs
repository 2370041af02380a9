//! `kamnf normal-form`: H2, H4, ..., H_{2N} of eq. (HamToBeNormaled).

use super::style::{collected, common_factor};
use crate::output::{json, Format};
use crate::Outcome;
use kamnf_birkhoff::normal_form::{normal_form, symbolic, NormalForm, CONVENTION, MAX_ORDER};
use kamnf_birkhoff::Params;
use kamnf_poly::{MPoly, Param, Rat, Ring, Show, Style};
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

#[derive(clap::Args, Clone, Debug)]
#[command(
    after_help = "Examples:\n  kamnf normal-form\n  kamnf normal-form --order 8 --format latex\n  kamnf normal-form --at f1=3,f2=1,mu=1/2 --format json"
)]
pub struct Args {
    /// Normal form through H_{2N} (N >= 2).
    #[arg(long, default_value_t = 4)]
    pub order: u32,
    /// A rational parameter point, e.g. f1=3,f2=1,mu=1/2 (decimals are read exactly).
    #[arg(long)]
    pub at: Option<String>,
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

impl Default for Args {
    fn default() -> Self {
        Args {
            order: 4,
            at: None,
            format: Format::Text,
        }
    }
}

/// Parses `f1=A,f2=B,mu=C` (any order, each exactly once).
pub fn parse_point(s: &str) -> Result<[Rat; 3], String> {
    let names = ["f1", "f2", "mu"];
    let mut vals: [Option<Rat>; 3] = [None, None, None];
    for item in s.split(',') {
        let (k, v) = item
            .split_once('=')
            .ok_or_else(|| format!("--at: '{item}' is not name=value (expected f1=A,f2=B,mu=C)"))?;
        let i = names.iter().position(|n| *n == k.trim()).ok_or_else(|| {
            format!(
                "--at: unknown parameter '{}' (expected f1, f2, mu)",
                k.trim()
            )
        })?;
        if vals[i].is_some() {
            return Err(format!("--at: {} given twice", names[i]));
        }
        vals[i] = Some(v.parse::<Rat>().map_err(|e| format!("--at: {e}"))?);
    }
    let [a, b, c] = vals;
    match (a, b, c) {
        (Some(a), Some(b), Some(c)) => Ok([a, b, c]),
        _ => Err("--at needs all of f1, f2 and mu, e.g. --at f1=3,f2=1,mu=1/2".into()),
    }
}

fn check_order(n: u32) -> Result<(), String> {
    if n < 2 {
        return Err(format!(
            "--order {n}: the first nonlinear term is H4, so the order must be at least 2"
        ));
    }
    if n > MAX_ORDER {
        return Err(format!(
            "--order {n}: at most {MAX_ORDER} (H{}) is supported",
            2 * MAX_ORDER
        ));
    }
    Ok(())
}

pub fn run(a: &Args) -> Result<Outcome, String> {
    check_order(a.order)?;
    let text = match &a.at {
        None => {
            let nf = symbolic(a.order).map_err(|e| e.to_string())?;
            render(&nf, None, a.format)
        }
        Some(s) => {
            let [f1, f2, mu] = parse_point(s)?;
            let p = Params::at(f1, f2, mu).map_err(|e| e.to_string())?;
            let nf = normal_form(&p, a.order).map_err(|e| e.to_string())?;
            render(&nf, Some(&p), a.format)
        }
    };
    Ok(Outcome { text, ok: true })
}

struct HMap<'a, S>(&'a NormalForm<S>);

impl<S: Show + Ring> Serialize for HMap<'_, S> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        #[derive(Serialize)]
        struct Term {
            w1: u32,
            w2: u32,
            coeff: String,
        }
        let mut m = s.serialize_map(Some(self.0.order as usize))?;
        for (k, p) in self.0.h.iter().enumerate().skip(1) {
            let terms: Vec<Term> = p
                .terms()
                .map(|(e, c)| Term {
                    w1: e[0],
                    w2: e[1],
                    coeff: c.show(Style::Cas),
                })
                .collect();
            m.serialize_entry(&(2 * k).to_string(), &terms)?;
        }
        m.end()
    }
}

#[derive(Serialize)]
#[serde(bound = "")]
struct Json<'a, S: Show + Ring> {
    order: u32,
    parameters: Option<Point>,
    omega1: String,
    omega2: String,
    convention: &'static str,
    #[serde(rename = "H")]
    h: HMap<'a, S>,
}

#[derive(Serialize)]
struct Point {
    f1: String,
    f2: String,
    mu: String,
}

/// The normal form in the requested format.
pub fn render<S: Show + Ring>(
    nf: &NormalForm<S>,
    at: Option<&Params<Rat>>,
    format: Format,
) -> String {
    match format {
        Format::Json => json(&Json {
            order: nf.order,
            parameters: at.map(|p| Point {
                f1: p.f1.to_string(),
                f2: p.f2.to_string(),
                mu: p.mu.to_string(),
            }),
            omega1: nf.omega1.show(Style::Cas),
            omega2: nf.omega2.show(Style::Cas),
            convention: CONVENTION,
            h: HMap(nf),
        }),
        Format::Text => {
            let mut out = String::new();
            let what = match at {
                None => "symbolic in f1, f2, mu".to_string(),
                Some(p) => format!("at f1 = {}, f2 = {}, mu = {}", p.f1, p.f2, p.mu),
            };
            out.push_str(&format!(
                "Normal form of eq. (HamToBeNormaled) through H{} ({what})\n",
                2 * nf.order
            ));
            out.push_str(&format!("Convention: {CONVENTION}\n"));
            out.push_str(&format!(
                "omega1 = {}\nomega2 = {}\n",
                nf.omega1.show(Style::Text),
                nf.omega2.show(Style::Text)
            ));
            for k in 1..=nf.order as usize {
                out.push_str(&format!("H{} = {}\n", 2 * k, nf.h[k].show_as(Style::Text)));
            }
            out
        }
        Format::Latex => latex_doc(nf, at),
    }
}

/// A standalone document; the symbolic form in the paper's style.
fn latex_doc<S: Show + Ring>(nf: &NormalForm<S>, at: Option<&Params<Rat>>) -> String {
    let mut body = String::new();
    for k in 1..=nf.order as usize {
        body.push_str(&format!(
            "\\begin{{align*}}\nH_{{{}}} = {}\n\\end{{align*}}\n",
            2 * k,
            latex_part(&nf.h[k])
        ));
    }
    let what = match at {
        None => "symbolic in $f_1, f_2, \\mu$".to_string(),
        Some(p) => format!(
            "at $f_1 = {}$, $f_2 = {}$, $\\mu = {}$",
            p.f1.show(Style::Latex),
            p.f2.show(Style::Latex),
            p.mu.show(Style::Latex)
        ),
    };
    format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\allowdisplaybreaks\n\\begin{{document}}\n\
         \\noindent Normal form of eq.~(HamToBeNormaled) through $H_{{{}}}$, {what}. \
         $\\omega_1 = {}$, $\\omega_2 = {}$.\n{body}\\end{{document}}\n",
        2 * nf.order,
        nf.omega1.show(Style::Latex),
        nf.omega2.show(Style::Latex)
    )
}

/// One H_{2k} in LaTeX; symbolic parts get the paper's common factor and collected
/// coefficients (one term a line), numeric ones print as they are.
fn latex_part<S: Show + Ring>(p: &MPoly<S>) -> String {
    let any: &dyn std::any::Any = p;
    let Some(pp) = any.downcast_ref::<MPoly<Param>>() else {
        return format!("&{}", p.to_latex());
    };
    let coeffs: Vec<Param> = pp.coeffs().to_vec();
    let common = common_factor(&coeffs);
    let mut terms = Vec::new();
    for (e, c) in pp.terms() {
        let inner = c.div(&common).expect("common factor divides");
        let mono = kamnf_poly::mpoly::latex_name("w1");
        let mono2 = kamnf_poly::mpoly::latex_name("w2");
        let pw = |n: &str, k: u32| match k {
            0 => String::new(),
            1 => n.to_string(),
            _ => format!("{n}^{{{k}}}"),
        };
        let m = [pw(&mono, e[0]), pw(&mono2, e[1])]
            .iter()
            .filter(|s| !s.is_empty())
            .cloned()
            .collect::<Vec<_>>()
            .join(" ");
        let body = collected(&inner, Style::Latex);
        terms.push(format!("\\bigl({body}\\bigr) {m}"));
    }
    format!(
        "{} \\Bigl(&{}\\Bigr)",
        common.show(Style::Latex),
        terms.join("\\\\\n&\\quad + ")
    )
}
