//! `kamnf periods`: the check of the Remark after Theorem Th:KAMUWV — periods of the
//! SO(2)-reduced motion of eq. (HamToBeNormaled), integrated numerically, against the periods
//! of the truncated normal forms H^nf_2i of eq. (nfs) (Table nf-ok-table).

use crate::output::{json_out, latex_document, save_figure, tex_quoted_formula, Format, JsonFloat};
use crate::progress::Progress;
use crate::Outcome;
use kamnf_birkhoff::invariant_route::route::MAX_ORDER;
use kamnf_periodcheck::nf_period::NfNumeric;
use kamnf_periodcheck::plot::{figure, Measured};
use kamnf_periodcheck::reduced::Coords;
use kamnf_periodcheck::table::{compute, correct_digits, Config, Table};
use kamnf_periodcheck::{input, Mp, Working, DD};
use kamnf_poly::{MPoly, Param};
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

/// `--precision`: f64, double-double or a number of bits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    #[default]
    F64,
    /// double-double (106 bits)
    Dd,
    /// A binary multiprecision float with this many significand bits (one of
    /// [`kamnf_periodcheck::mp::BITS_OFFERED`]).
    Bits(usize),
}

/// Reads `--precision`: `f64`, `dd` or a number of bits that
/// [`kamnf_periodcheck::mp::BITS_OFFERED`] lists.
pub fn parse_precision(s: &str) -> Result<Precision, String> {
    let offered = kamnf_periodcheck::mp::BITS_OFFERED;
    let list = || {
        offered
            .iter()
            .map(|b| b.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    match s.trim() {
        "f64" => Ok(Precision::F64),
        "dd" => Ok(Precision::Dd),
        t => match t.parse::<usize>() {
            Ok(b) if offered.contains(&b) => Ok(Precision::Bits(b)),
            Ok(b) => Err(format!(
                "{b} bits is not offered: the multiprecision widths are {}",
                list()
            )),
            Err(_) => Err(format!(
                "'{t}' is not a precision: f64, dd or a number of bits ({})",
                list()
            )),
        },
    }
}

#[derive(clap::Args, Clone, Debug)]
#[command(
    after_help = "Initial data: q = eps*q0 and u = eps*p0 in eq. (HamToBeNormaled) (this reproduces Table nf-ok-table).\n\
Periods: T^nf_2i = 2 pi m / |dH/dw1 + dH/dw2| with m = 4(f1-f2)(f1+f2) (eq. (nfpers) prints the frequency).\n\n\
Examples:\n  kamnf periods\n  kamnf periods --precision dd --format json\n  kamnf periods --f1 3 --f2 1 --mu 1/2 --orders 4,6,8,10 --plot periods.svg\n  kamnf periods --precision dd --plot periods.png"
)]
pub struct Args {
    /// f1 (> f2): a number or expression, e.g. sqrt(5)/2
    #[arg(long, default_value = "sqrt(5)/2", allow_hyphen_values = true)]
    pub f1: String,
    /// f2 (> 0)
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    pub f2: String,
    #[arg(long, default_value = "1/2", allow_hyphen_values = true)]
    pub mu: String,
    /// q0 = a,b: the initial q is eps*q0
    #[arg(long, default_value = "0.5,1.0", allow_hyphen_values = true)]
    pub q0: String,
    /// p0 = c,d: the initial u is eps*p0
    #[arg(long, default_value = "-0.75,0", allow_hyphen_values = true)]
    pub p0: String,
    /// Comma-separated eps values
    #[arg(
        long,
        default_value = "0.0001,0.0002,0.0004,0.0008,0.0016",
        allow_hyphen_values = true
    )]
    pub eps: String,
    /// Comma-separated even orders 2i of the normal forms H^nf_2i
    #[arg(long, default_value = "4,6,8")]
    pub orders: String,
    /// f64, dd (double-double) or a number of bits: 128, 192, 256, 320, 384, 448, 512.
    /// The correct digits of a run are what `--check-digits` measures (at the paper's data:
    /// f64 13.6 against dd, dd 27.1 for T/T0 against a 128-bit run; tests/periods_digits.rs)
    #[arg(long, default_value = "f64", value_parser = parse_precision)]
    pub precision: Precision,
    /// Also integrate the same orbits in a wider precision (f64: dd; dd: 128 bits; b bits:
    /// b + 64) and state the correct digits of this run measured against it
    #[arg(long)]
    pub check_digits: bool,
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the log-log plot of |T^nf_2i - T| against eps to FILE: SVG or PNG, by its
    /// extension (.svg, .png)
    #[arg(value_name = "FILE")]
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
}

impl Default for Args {
    /// The paper's data, as with no flags.
    fn default() -> Self {
        #[derive(clap::Parser)]
        struct Wrap {
            #[command(flatten)]
            a: Args,
        }
        <Wrap as clap::Parser>::parse_from(["periods"]).a
    }
}

fn list<R: Working>(flag: &str, s: &str) -> Result<Vec<R>, String> {
    s.split(',')
        .map(|x| input::eval::<R>(x.trim()).map_err(|e| format!("--{flag}: {e}")))
        .collect()
}

fn pair<R: Working>(flag: &str, s: &str) -> Result<[R; 2], String> {
    let v = list::<R>(flag, s)?;
    match &v[..] {
        [a, b] => Ok([a.clone(), b.clone()]),
        _ => Err(format!(
            "--{flag} needs two numbers a,b; got {} ('{s}')",
            v.len()
        )),
    }
}

/// The requested orders: even, 2..=2*MAX_ORDER.
pub fn parse_orders(s: &str) -> Result<Vec<u32>, String> {
    let mut out = Vec::new();
    for t in s.split(',') {
        let o: u32 = t.trim().parse().map_err(|_| {
            format!(
                "--orders: '{}' is not an order (even integers such as 4,6,8)",
                t.trim()
            )
        })?;
        if o < 2 || o % 2 == 1 || o > 2 * MAX_ORDER {
            return Err(format!("--orders: the normal form is computed at the even orders 2..={} (H2..H{}); {o} is not one of them", 2 * MAX_ORDER, 2 * MAX_ORDER));
        }
        if !out.contains(&o) {
            out.push(o);
        }
    }
    Ok(out)
}

fn config<R: Working>(a: &Args, orders: &[u32]) -> Result<Config<R>, String> {
    let one = |flag: &str, s: &str| input::eval::<R>(s).map_err(|e| format!("--{flag}: {e}"));
    let eps = list::<R>("eps", &a.eps)?;
    if let Some(e) = eps
        .iter()
        .find(|e| (**e).partial_cmp(&R::zero()) != Some(std::cmp::Ordering::Greater))
    {
        return Err(format!(
            "--eps: every eps must be positive (got {})",
            crate::output::num(e.to_f64())
        ));
    }
    Ok(Config {
        f1: one("f1", &a.f1)?,
        f2: one("f2", &a.f2)?,
        mu: one("mu", &a.mu)?,
        q0: pair("q0", &a.q0)?,
        p0: pair("p0", &a.p0)?,
        eps,
        orders: orders.to_vec(),
        coords: Coords::Qu,
    })
}

/// Every digit the precision carries: fixed notation near 1, scientific otherwise.
fn full<R: Working>(x: &R) -> String {
    let v = x.to_f64().abs();
    if (1e-3..1e3).contains(&v) {
        let mag = v.log10().floor() as i32;
        x.to_fixed((R::DIGITS as i32 - 1 - mag).max(0) as usize)
    } else {
        x.to_sci()
    }
}

/// `x` in JSON with every digit of its type ([`JsonFloat`]).
fn jf<R: Working>(x: &R) -> JsonFloat {
    if R::DIGITS <= 17 {
        JsonFloat::F64(x.to_f64())
    } else if x.is_finite() {
        JsonFloat::Digits(Some(x.to_sci()))
    } else {
        JsonFloat::Digits(None)
    }
}

/// The correct digits of a run, measured against a wider one (`--check-digits`).
#[derive(Clone, Debug, Serialize)]
pub struct DigitsCheck {
    /// Significant digits of the worst entry (T/T0 or T^nf_2i/T0), rounded down to 0.1.
    pub digits: f64,
    /// The precision of the reference run (`dd`, `192`, ...).
    pub reference: &'static str,
}

impl DigitsCheck {
    fn sentence(&self) -> String {
        format!(
            "Correct digits: {:.1} significant digits of T/T0 and T^nf_2i/T0 (worst entry), measured against the same orbits integrated in precision {}",
            self.digits, self.reference
        )
    }
}

/// A JSON object keyed by order, in increasing order (4, 6, 8, 10 rather than 10, 4, ...).
struct ByOrder<V>(Vec<(u32, V)>);

impl<V: Serialize> Serialize for ByOrder<V> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(&k.to_string(), v)?;
        }
        m.end()
    }
}

#[derive(Serialize)]
struct JsonRow {
    eps: JsonFloat,
    t_over_t0: JsonFloat,
    tnf_over_t0: ByOrder<JsonFloat>,
    /// The observed order (null where it is undefined: the last eps, or no difference).
    r: ByOrder<Option<f64>>,
    /// Whether `r` comes from a difference below the precision's floor (noise, not an order).
    r_at_floor: ByOrder<bool>,
    energy: JsonFloat,
    momentum: JsonFloat,
}

/// The inputs as given: expressions a CAS reads (`sqrt(5)/2`), `q0` and `p0` as lists.
#[derive(Serialize)]
struct Parameters {
    f1: String,
    f2: String,
    mu: String,
    q0: Vec<String>,
    p0: Vec<String>,
}

#[derive(Serialize)]
struct Json {
    t0: JsonFloat,
    precision: &'static str,
    parameters: Parameters,
    convention: &'static str,
    rows: Vec<JsonRow>,
    /// `--check-digits`: the correct digits measured against a wider run.
    #[serde(skip_serializing_if = "Option::is_none")]
    correct_digits: Option<DigitsCheck>,
}

const CONVENTION: &str = "q = eps*q0, u = eps*p0 in eq. (HamToBeNormaled); T = period of the SO(2)-reduced motion (first return of the invariants w1..w4); T^nf_2i = 2*pi*m/|dH^nf_2i/dw1 + dH^nf_2i/dw2| at the same energy H-H(0) and momentum J = -w1+w2, m = 4(f1-f2)(f1+f2); r_2i = ln|d(eps')/d(eps)|/ln(eps'/eps) with eps' the next eps (log2 of the ratio when eps doubles), d = T^nf_2i - T";

/// The JSON document of `--format json`, typed (the report embeds it as it is): every
/// floating value a JSON number with every digit of the precision (docs/json.md).
pub fn json_doc<R: Working>(a: &Args, t: &Table<R>) -> impl Serialize {
    json_doc_checked(a, t, None)
}

/// [`json_doc`] with the result of `--check-digits`.
fn json_doc_checked<R: Working>(
    a: &Args,
    t: &Table<R>,
    check: Option<&DigitsCheck>,
) -> impl Serialize {
    let marks = at_floor(t);
    let items = |s: &str| s.split(',').map(|x| x.trim().to_string()).collect();
    let by_order = |f: &dyn Fn(usize) -> JsonFloat| {
        ByOrder(
            t.orders
                .iter()
                .enumerate()
                .map(|(k, o)| (*o, f(k)))
                .collect(),
        )
    };
    Json {
        t0: jf(&t.t0),
        precision: R::NAME,
        parameters: Parameters {
            f1: a.f1.trim().to_string(),
            f2: a.f2.trim().to_string(),
            mu: a.mu.trim().to_string(),
            q0: items(&a.q0),
            p0: items(&a.p0),
        },
        convention: CONVENTION,
        rows: t
            .rows
            .iter()
            .enumerate()
            .map(|(j, r)| JsonRow {
                eps: jf(&r.eps),
                t_over_t0: jf(&(r.t.clone() / &t.t0)),
                tnf_over_t0: by_order(&|k| jf(&(r.tnf[k].clone() / &t.t0))),
                r: ByOrder(t.orders.iter().copied().zip(r.r.iter().copied()).collect()),
                r_at_floor: ByOrder(
                    t.orders
                        .iter()
                        .enumerate()
                        .map(|(k, o)| (*o, marks[j][k]))
                        .collect(),
                ),
                energy: jf(&r.energy),
                momentum: jf(&r.momentum),
            })
            .collect(),
        correct_digits: check.cloned(),
    }
}

pub fn render<R: Working>(a: &Args, t: &Table<R>) -> Result<String, String> {
    render_checked(a, t, None)
}

/// [`render`] with the result of `--check-digits`.
fn render_checked<R: Working>(
    a: &Args,
    t: &Table<R>,
    check: Option<&DigitsCheck>,
) -> Result<String, String> {
    Ok(match a.format {
        Format::Json => json_out(&json_doc_checked(a, t, check))?,
        Format::Text => {
            let mut s = format!(
                "Periods of the SO(2)-reduced motion of eq. (HamToBeNormaled) against the normal forms H^nf_2i of eq. (nfs)\n\
                 f1 = {}, f2 = {}, mu = {}, q0 = ({}), p0 = ({}), precision {}\nT0 = 2 pi/(f1 - f2) = {}\nConvention: {CONVENTION}\n\n",
                a.f1, a.f2, a.mu, a.q0, a.p0, R::NAME, full(&t.t0)
            );
            let w = R::DIGITS + 2;
            s.push_str(&format!("{:<12} {:<w$}", "eps", "T/T0"));
            for o in &t.orders {
                s.push_str(&format!(
                    " {:<w$} {:>7}",
                    format!("T^nf_{o}/T0"),
                    format!("r_{o}")
                ));
            }
            s.push('\n');
            let marks = at_floor(t);
            for (j, r) in t.rows.iter().enumerate() {
                s.push_str(&format!(
                    "{:<12} {:<w$}",
                    format!("{:e}", r.eps.to_f64()),
                    full(&(r.t.clone() / &t.t0))
                ));
                for (k, v) in r.tnf.iter().enumerate() {
                    let star = if marks[j][k] { "*" } else { "" };
                    let rr = r.r[k].map(|x| format!("{x:.3}{star}")).unwrap_or_default();
                    s.push_str(&format!(" {:<w$} {:>7}", full(&(v.clone() / &t.t0)), rr));
                }
                s.push('\n');
            }
            if marks.iter().flatten().any(|m| *m) {
                s.push_str(&floor_note::<R>("*"));
                s.push('\n');
            }
            if let Some(c) = check {
                s.push_str(&c.sentence());
                s.push('\n');
            }
            s
        }
        Format::Latex => {
            let mut body = latex_body(a, t);
            if let Some(c) = check {
                body.push_str(&format!(
                    "\n\\noindent {}\n",
                    crate::output::tex_text(&format!("{}.", c.sentence()))
                ));
            }
            latex_document(&body)
        }
    })
}

/// The LaTeX body: the data of the run (f1, f2, mu, q0, p0, the precision) and one table,
/// a row per eps and order (T/T0 on the first row of each eps), narrow enough for every
/// digit to fit the page.
pub fn latex_body<R: Working>(a: &Args, t: &Table<R>) -> String {
    let vector = |v: &str| {
        if v.chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | ',' | '-' | '+' | 'e' | ' '))
        {
            format!("$({})$", v.replace(',', ", "))
        } else {
            format!("\\texttt{{({})}}", crate::output::tex_breakable(v))
        }
    };
    let mut s = format!(
        "\\section*{{Period check (Table nf-ok-table)}}\n\\noindent Periods of the SO(2)-reduced motion of eq.~(HamToBeNormaled) against the normal forms $H^{{\\text{{nf}}}}_{{2i}}$ of eq.~(nfs), at $f_1 = $ {}, $f_2 = $ {}, $\\mu = $ {}, $q_0 = $ {}, $p_0 = $ {}, integrated in {} ({}). $T_0 = 2\\pi/(f_1 - f_2) = {}$.\n\n\\begin{{center}}\\footnotesize\n\\begin{{tabular}}{{|l|l|c|l|r|}}\n\\hline\n$\\epsilon$ & $T(\\epsilon)/T_0$ & $2i$ & $T^{{\\text{{nf}}}}_{{2i}}(\\epsilon)/T_0$ & $r_{{2i,\\epsilon}}$\\\\\n\\hline\n",
        tex_quoted_formula(&a.f1),
        tex_quoted_formula(&a.f2),
        tex_quoted_formula(&a.mu),
        vector(&a.q0),
        vector(&a.p0),
        R::NAME,
        precision_words::<R>(),
        full(&t.t0)
    );
    let marks = at_floor(t);
    for (j, r) in t.rows.iter().enumerate() {
        for (k, o) in t.orders.iter().enumerate() {
            let star = if marks[j][k] { "$^*$" } else { "" };
            let rr = r.r[k].map(|x| format!("{x:.3}{star}")).unwrap_or_default();
            let (eps, tt) = if k == 0 {
                (
                    format!("{:e}", r.eps.to_f64()),
                    full(&(r.t.clone() / &t.t0)),
                )
            } else {
                (String::new(), String::new())
            };
            s.push_str(&format!(
                "{eps} & {tt} & {o} & {} & {rr}\\\\\n",
                full(&(r.tnf[k].clone() / &t.t0))
            ));
        }
        s.push_str("\\hline\n");
    }
    s.push_str("\\end{tabular}\n\\end{center}\n");
    if marks.iter().flatten().any(|m| *m) {
        s.push_str(&format!(
            "\n\\noindent {}\n",
            crate::output::tex_text(&floor_note::<R>("(*)"))
        ));
    }
    s
}

/// The precision in words, for the LaTeX sentence.
fn precision_words<R: Working>() -> String {
    match R::NAME {
        "f64" => "double precision".into(),
        "dd" => "double-double precision".into(),
        b => format!("{b}-bit multiprecision"),
    }
}

/// Differences |T^nf_2i - T|/T0 below this sit at the precision's floor: 2^10 unit roundoffs
/// (the integrator's tolerance is 5e-14 in f64, 1e-29 in dd, 2^-(b-10) in b bits; T/T0 is
/// near 1).
pub fn floor<R: Working>() -> f64 {
    1024.0 * R::UNIT_ROUNDOFF
}

/// For each row and order: whether r is defined and one of the two differences it compares
/// is below [`floor`], so that r is noise rather than a convergence order.
pub fn at_floor<R: Working>(t: &Table<R>) -> Vec<Vec<bool>> {
    let d = |j: usize, k: usize| {
        let r = &t.rows[j];
        ((r.tnf[k].clone() - &r.t) / &t.t0).abs().to_f64()
    };
    (0..t.rows.len())
        .map(|j| {
            (0..t.orders.len())
                .map(|k| {
                    t.rows[j].r[k].is_some()
                        && j + 1 < t.rows.len()
                        && (d(j, k) < floor::<R>() || d(j + 1, k) < floor::<R>())
                })
                .collect()
        })
        .collect()
}

/// The note under a table with marked values.
fn floor_note<R: Working>(mark: &str) -> String {
    format!(
        "{mark} r from a difference |T^nf_2i - T|/T0 below {:.1e}, the floor of precision {}: rounding noise, not a convergence order{}",
        floor::<R>(),
        R::NAME,
        if R::NAME == "f64" {
            " (use --precision dd)"
        } else {
            ""
        }
    )
}

/// The log-log plot of |T^nf_2i - T|/T0 against eps.
pub fn plot<R: Working>(t: &Table<R>) -> kamnf_plot::Figure {
    let series: Vec<Measured> = t
        .orders
        .iter()
        .enumerate()
        .map(|(k, &o)| Measured {
            order: o,
            points: t
                .rows
                .iter()
                .map(|r| {
                    (
                        r.eps.to_f64(),
                        ((r.tnf[k].clone() - &r.t) / &t.t0).abs().to_f64(),
                    )
                })
                .collect(),
        })
        .collect();
    figure(
        &series,
        &format!(
            "|T^nf_2i - T|/T_0 against eps ({}), dashed: slope 2i",
            R::NAME
        ),
    )
}

/// The table in precision `R`.
fn table_in<R: Working>(
    a: &Args,
    orders: &[u32],
    h: &[MPoly<Param>],
    what: &str,
) -> Result<Table<R>, String> {
    let cfg = config::<R>(a, orders)?;
    kamnf_periodcheck::hamiltonian::Model::new(cfg.f1.clone(), cfg.f2.clone(), cfg.mu.clone())?;
    let nf = NfNumeric::from_symbolic(h, cfg.f1.clone(), cfg.f2.clone(), cfg.mu.clone())?;
    let bar = Progress::spinner(what);
    let t = compute(&cfg, &nf, |j, n| bar.step(&format!("{what}: eps"), j, n));
    drop(bar);
    Ok(t?)
}

/// The run in precision `R`; with `--check-digits` also in the wider `S`, against which the
/// correct digits of the run are measured.
fn run_in<R: Working, S: Working>(
    a: &Args,
    orders: &[u32],
    h: &[MPoly<Param>],
) -> Result<String, String> {
    let t = table_in::<R>(a, orders, h, "kamnf periods")?;
    let check = if a.check_digits {
        let wide = table_in::<S>(a, orders, h, "kamnf periods: reference run")?;
        Some(DigitsCheck {
            digits: correct_digits(&t, &wide),
            reference: S::NAME,
        })
    } else {
        None
    };
    if let Some(path) = &a.plot {
        save_figure(&plot(&t), path)?;
    }
    render_checked(a, &t, check.as_ref())
}

pub fn run(a: &Args) -> Result<Outcome, String> {
    if let Some(path) = &a.plot {
        kamnf_plot::ImageFormat::of(path).map_err(|e| format!("--plot {e}"))?;
    }
    let orders = parse_orders(&a.orders)?;
    let n = (orders.iter().max().copied().unwrap_or(4) / 2).max(2);
    let nf = super::normal_form::symbolic_with_progress(n, "kamnf periods: normal form")?;
    let h = &nf.h;
    let text = match a.precision {
        Precision::F64 => run_in::<f64, DD>(a, &orders, h)?,
        Precision::Dd => run_in::<DD, Mp<128>>(a, &orders, h)?,
        Precision::Bits(128) => run_in::<Mp<128>, Mp<192>>(a, &orders, h)?,
        Precision::Bits(192) => run_in::<Mp<192>, Mp<256>>(a, &orders, h)?,
        Precision::Bits(256) => run_in::<Mp<256>, Mp<320>>(a, &orders, h)?,
        Precision::Bits(320) => run_in::<Mp<320>, Mp<384>>(a, &orders, h)?,
        Precision::Bits(384) => run_in::<Mp<384>, Mp<448>>(a, &orders, h)?,
        Precision::Bits(448) => run_in::<Mp<448>, Mp<512>>(a, &orders, h)?,
        Precision::Bits(512) => run_in::<Mp<512>, Mp<576>>(a, &orders, h)?,
        Precision::Bits(b) => return Err(format!("--precision: {b} bits is not offered")),
    };
    Ok(Outcome { text, ok: true })
}
