//! From a [`Problem`] to its Birkhoff normal form: the whole pipeline for a researcher's own
//! system.
//!
//! 1. the parameters and the equilibrium are evaluated (exactly, or in the working precision);
//! 2. the Hamiltonian is Taylor-expanded at the equilibrium ([`kamnf_poly::taylor`]): its
//!    gradient must vanish, its Hessian gives the linear normal form
//!    ([`crate::linear_normal_form`]), computed, not required;
//! 3. the Hamiltonian is expanded again in the normal coordinates `Z` (`x = x0 + T Z`) through
//!    degree 2N and normalised by the complex Birkhoff engine ([`crate::complex_birkhoff`]);
//! 4. a second route checks the result: exactly, the Lie-transform certificate
//!    ([`crate::lie_certificate`]); in floating point, the same computation in another
//!    precision or another normalising basis, whose agreement gives the digits stated.
//!
//! Exact (over Q) wherever the data allow: rational parameters and equilibrium, functions
//! whose values there are rational, rational frequencies. Data with a quadratic irrational
//! that cancels from the Hessian and from every Taylor coefficient (the Toda lattice's
//! `sqrt(3)`) are expanded over Q(sqrt d) ([`kamnf_poly::Quad`]) and then run exactly as well.
//! Otherwise floating point: f64, or double-double (DD, about 32 digits).

use crate::complex_birkhoff::{ComplexField, ComplexNormalForm, ResonantTerm};
use crate::lie_certificate::{certify_n, certify_qp, residual, residual_qp, Certificate, Residual};
use crate::linear_normal_form::{
    linear_normal_form_exact, linear_normal_form_in, LinearNormalFormError,
};
use crate::normal_form::NormalForm;
use crate::problem::Problem;
use crate::resonance::{parse_relations, Keep, Module};
use crate::resonant_normal_form::{normalize_real_resonant, real_poly, ResonantNormalForm};
use kamnf_poly::expr::Expr;
use kamnf_poly::taylor::{expand_with, TaylorField};
use kamnf_poly::{Field, Gauss, MPoly, Quad, Rat, Real, Ring, ToF64, Vars, DD};
use num_complex::Complex;
use std::collections::HashMap;
use std::fmt;
use std::sync::Arc;

/// The arithmetic of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// Rational arithmetic: every result exact.
    Exact,
    /// IEEE double.
    F64,
    /// Double-double.
    DD,
}

impl Precision {
    pub fn name(self) -> &'static str {
        match self {
            Precision::Exact => "exact",
            Precision::F64 => "f64",
            Precision::DD => "dd",
        }
    }
}

/// Why a problem has no normal form here: one line.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveError {
    /// The input is wrong (an expression, a value, a non-equilibrium, a non-elliptic point, an
    /// exact run on inexact data).
    Input(String),
    /// A resonant term blocks the normal form (the resonance, where, and what is possible).
    Resonance(String),
    /// The engine failed a check of its own (a bug: exit 1).
    Engine(String),
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Input(m) | SolveError::Resonance(m) | SolveError::Engine(m) => {
                f.write_str(m)
            }
        }
    }
}

impl std::error::Error for SolveError {}

fn input(e: impl fmt::Display) -> SolveError {
    SolveError::Input(e.to_string())
}

/// A value that may be exact or floating, for output.
pub trait Number: Ring + ToF64 + fmt::Display {}
impl Number for Rat {}
impl Number for f64 {}
impl Number for DD {}

/// What a run computed, in the field `K` of the run.
#[derive(Clone, Debug)]
pub struct Solution<K> {
    pub precision: Precision,
    /// The order asked for (through H_2N).
    pub requested_order: u32,
    /// The normal form through `nf.order` (less than requested if a resonance blocked it).
    pub nf: NormalForm<K>,
    /// The Krein signs of the linear normal form.
    pub krein: Vec<i8>,
    /// The pairs of the problem kept in their order (the quadratic part was already diagonal),
    /// so action `I_j` belongs to the problem's j-th pair.
    pub problem_order: bool,
    /// `c_j`: the exact linear normal form is symplectic up to `c_j` on pair j (1 in floating
    /// point, where exact square roots are not needed).
    pub multipliers: Vec<K>,
    /// The linear normal form's residuals (symplecticity, diagonal form): zero when exact.
    pub linear_residuals: (f64, f64),
    /// The largest component of the gradient at the equilibrium (zero when exact).
    pub gradient: f64,
    /// The resonant term that stopped the normalisation, if any.
    pub blocked: Option<ResonantTerm>,
    /// The smallest divisor `|k . omega|` used, its `k` and degree.
    pub smallest_divisor: Option<(f64, Vec<i64>, u32)>,
    /// Correct significant digits of every coefficient (from the second route); `None` exact.
    pub digits: Option<f64>,
    /// What the second route was, in words.
    pub check: String,
    /// The resonant normal form, when a resonant term was kept (or a resonance declared).
    pub resonant: Option<ResonantPart<K>>,
}

/// The method of every resonant normal form (part of the result from degree 10 on).
pub const RESONANT_METHOD: &str = "composition of Lie series, one per degree, each generator in the range of ad H2 and each normal-form part in its kernel (the resonance module)";

/// A resonant (Birkhoff–Gustavson) normal form, in the field of the run.
#[derive(Clone, Debug)]
pub struct ResonantPart<K> {
    /// Declared (`--resonance`: a detuned normal form) or found from the frequencies.
    pub declared: bool,
    /// The declared relations, or a basis of the resonances `k` of the kept monomials (on the
    /// signed frequencies: `k . omega = 0`), each primitive.
    pub relations: Vec<Vec<i64>>,
    /// The brackets `c_j = {Q_j, P_j}` of the normal coordinates, `|x_j|^2 = 2 c_j I_j`.
    pub multipliers: Vec<K>,
    /// The parts run through this degree in (Q, P).
    pub max_degree: u32,
    /// `qp[d]`: the part of degree d in the normal coordinates, in the problem's variable
    /// names when the linear normal form is the identity, else Q1, P1, ..., Qn, Pn.
    pub qp: Vec<MPoly<K>>,
    /// `actions[d]`: the part of degree d that is a function of the actions, in I1, ..., In.
    pub actions: Vec<MPoly<K>>,
    /// For two degrees of freedom: the primitive resonance k and each part in (I1, I2, R, S),
    /// `R + i S = M` the resonant monomial (see `resonant_normal_form`).
    pub invariants: Option<(Vec<i64>, Vec<MPoly<K>>)>,
    /// The kept non-action monomials of x_j = Q_j + i P_j, y_j = Q_j - i P_j: (degree,
    /// exponents a1, b1, ..., real part, imaginary part).
    pub terms: Vec<(u32, Vec<u32>, K, K)>,
    /// The first degree with a resonant term.
    pub first_degree: Option<u32>,
    /// `generators[d]`: the generating function of degree d in the normal coordinates (the
    /// names of `qp`), real; the normal form is `exp(ad G_top) ... exp(ad G_3) H` with
    /// `{F, G} = sum_j c_j (dF/dp_j dG/dq_j - dF/dq_j dG/dp_j)`.
    pub generators: Vec<MPoly<K>>,
}

impl<K: Clone> ResonantPart<K> {
    /// The coefficient (re, im) of the monomial with these exponents, if kept.
    pub fn coefficient(&self, exponents: &[u32]) -> Option<(K, K)> {
        self.terms
            .iter()
            .find(|(_, e, _, _)| e == exponents)
            .map(|(_, _, r, i)| (r.clone(), i.clone()))
    }
}

/// What to keep: the resonance module of the frequencies, or the declared relations (text of
/// `--resonance`), checked against the frequencies and for independence.
fn keep_for(resonance: Option<&str>, krein: &[i8], omega: &[f64]) -> Result<Keep, SolveError> {
    match resonance {
        None => Ok(Keep::Resonant),
        Some(text) => {
            let rel = parse_relations(text, krein).map_err(input)?;
            let m =
                Module::new(rel, krein.len()).map_err(|e| input(format!("--resonance: {e}")))?;
            m.check_near(omega)
                .map_err(|e| input(format!("--resonance {text}: {e}")))?;
            Ok(Keep::Module(m))
        }
    }
}

/// The resonant part of a run, or `None` when nothing resonant was kept and none declared.
fn resonant_part<C: ComplexField>(
    r: &ResonantNormalForm<C>,
    names: &Arc<Vars>,
) -> Result<Option<ResonantPart<C::Real>>, SolveError>
where
    C::Real: Ring,
{
    let declared = matches!(r.keep, Keep::Module(_));
    let first = r.first_resonant_degree();
    if first.is_none() && !declared {
        return Ok(None);
    }
    let qp = r.in_qp(names).map_err(engine)?;
    let generators = r.generators_in_qp(names).map_err(engine)?;
    let actions = r
        .action_parts()
        .map_err(engine)?
        .iter()
        .map(|p| real_poly(p, "an action part").map_err(engine))
        .collect::<Result<_, _>>()?;
    let invariants = match r.invariants() {
        None => None,
        Some(x) => Some(x.map_err(engine)?),
    };
    Ok(Some(ResonantPart {
        declared,
        relations: r.module_basis(),
        multipliers: r.multipliers.iter().map(|c| c.re()).collect(),
        max_degree: r.max_degree,
        qp,
        actions,
        invariants,
        terms: r
            .resonant_terms()
            .into_iter()
            .map(|(d, e, c)| (d, e, c.re(), c.im()))
            .collect(),
        first_degree: first,
        generators,
    }))
}

/// The names of the normal coordinates: the problem's when `t` is the identity (the problem
/// was already in normal form), else Q1, P1, ...
fn output_names<K: Ring>(t: &[Vec<K>], problem: &Arc<Vars>) -> Result<Arc<Vars>, SolveError> {
    let identity = t.iter().enumerate().all(|(i, row)| {
        row.iter()
            .enumerate()
            .all(|(j, x)| if i == j { x.is_one() } else { x.is_zero() })
    });
    if identity {
        Ok(problem.clone())
    } else {
        z_vars(problem.len() / 2)
    }
}

/// The names of the normal coordinates Q1, P1, ..., Qn, Pn.
fn z_vars(n: usize) -> Result<Arc<Vars>, SolveError> {
    let names: Vec<String> = (1..=n)
        .flat_map(|j| [format!("Q{j}"), format!("P{j}")])
        .collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    Vars::new(&refs).map_err(input)
}

/// A polynomial whose variables, named as the problem's, stand for the normal coordinates
/// (the Taylor expansion with `x = x0 + T Z` keeps the names of `x`), renamed Q1, P1, ...
fn in_normal_coordinates<K: Ring>(p: &MPoly<K>, zv: &Arc<Vars>) -> MPoly<K> {
    MPoly::from_terms(zv, p.terms().map(|(e, c)| (e, c.clone()))).expect("as many variables")
}

/// The problem's numbers in the field K: parameters (in name order, each from the ones before)
/// and the equilibrium.
struct Numbers<K> {
    params: HashMap<String, K>,
    point: Vec<K>,
}

fn value<K: TaylorField + Send + Sync>(
    e: &Expr,
    consts: &HashMap<String, K>,
) -> Result<K, kamnf_poly::Error> {
    let none = Vars::new::<&str>(&[])?;
    let p = expand_with(e, &none, &[], None, 0, &|n| consts.get(n).cloned())?;
    Ok(p.coeff(&[]))
}

fn numbers<K: TaylorField + Send + Sync>(p: &Problem) -> Result<Numbers<K>, SolveError> {
    let mut params = HashMap::new();
    for (name, src) in &p.parameters {
        let e = Expr::parse(src).map_err(|e| input(format!("parameter {name} = {src:?}: {e}")))?;
        let v = value::<K>(&e, &params).map_err(|e| input(format!("parameter {name}: {e}")))?;
        params.insert(name.clone(), v);
    }
    let vars = p.variables();
    let mut point = Vec::new();
    for (v, src) in vars.iter().zip(&p.equilibrium) {
        let e = Expr::parse(src).map_err(|e| input(format!("equilibrium {v} = {src:?}: {e}")))?;
        point.push(value::<K>(&e, &params).map_err(|e| input(format!("equilibrium {v}: {e}")))?);
    }
    Ok(Numbers { params, point })
}

/// The Hamiltonian's expression, checked to name only the problem's variables and parameters.
fn hamiltonian_expr(p: &Problem) -> Result<Expr, SolveError> {
    p.check_expression_names().map_err(input)?;
    Expr::parse(&p.hamiltonian).map_err(|e| input(format!("the Hamiltonian: {e}")))
}

/// The gradient and the Hessian of H at the equilibrium (in the problem's variable order).
fn second_order<K: TaylorField + Send + Sync>(
    h: &Expr,
    vars: &Arc<Vars>,
    num: &Numbers<K>,
) -> Result<(Vec<K>, Vec<Vec<K>>), SolveError> {
    let t = expand_with(h, vars, &num.point, None, 2, &|n| {
        num.params.get(n).cloned()
    })
    .map_err(|e| input(format!("the Hamiltonian at the equilibrium: {e}")))?;
    let m = vars.len();
    let unit = |i: usize, k: u32| {
        let mut e = vec![0u32; m];
        e[i] += k;
        e
    };
    let grad = (0..m).map(|i| t.coeff(&unit(i, 1))).collect();
    let two = K::from_rat(&Rat::from(2));
    let hess = (0..m)
        .map(|i| {
            (0..m)
                .map(|j| {
                    if i == j {
                        t.coeff(&unit(i, 2)).mul(&two)
                    } else {
                        let mut e = vec![0u32; m];
                        e[i] = 1;
                        e[j] = 1;
                        t.coeff(&e)
                    }
                })
                .collect()
        })
        .collect();
    Ok((grad, hess))
}

fn not_equilibrium<K: fmt::Display>(vars: &[String], grad: &[K], i: usize) -> SolveError {
    SolveError::Input(format!(
        "not an equilibrium: dH/d{} = {} at the given point (the gradient must vanish)",
        vars[i], grad[i]
    ))
}

/// The order asked for must be one the engine's packed monomials hold.
pub const MAX_ORDER: u32 = 12;

fn check_order(order: u32) -> Result<(), SolveError> {
    if !(1..=MAX_ORDER).contains(&order) {
        return Err(SolveError::Input(format!(
            "--order {order} is out of range 1..={MAX_ORDER} (the normal form through H2N)"
        )));
    }
    Ok(())
}

/// The exponents of degree `2N + 2` (the products inside a Lie series) must fit the packed
/// monomials of `2n` variables, whose fields narrow as n grows.
fn check_fits(n: usize, order: u32) -> Result<(), SolveError> {
    let max = kamnf_poly::mpoly::Layout::new(2 * n)
        .map_err(input)?
        .max_exp();
    if 2 * order + 2 > max {
        return Err(SolveError::Input(format!(
            "--order {order} with {n} degrees of freedom: the packed monomials of {} variables hold exponents up to {max}, so --order is at most {} here",
            2 * n,
            (max - 2) / 2
        )));
    }
    Ok(())
}

/// The exact route: `Err(None)` when the data are not all rational (the caller then runs in
/// floating point, or refuses if exact was asked for).
pub fn exact(p: &Problem, order: u32) -> Result<Solution<Rat>, Option<SolveError>> {
    exact_with(p, order, None)
}

/// [`exact`] with a declared resonance (`--resonance`: `a:b` or relations `k1,k2,...;...`),
/// for a detuned normal form; `None` keeps the resonance module of the frequencies.
pub fn exact_with(
    p: &Problem,
    order: u32,
    resonance: Option<&str>,
) -> Result<Solution<Rat>, Option<SolveError>> {
    check_order(order).map_err(Some)?;
    let h = hamiltonian_expr(p).map_err(Some)?;
    let n = p.degrees_of_freedom();
    check_fits(n, order).map_err(Some)?;
    let names = p.variables();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let vars = Vars::new(&refs).map_err(|e| Some(input(e)))?;
    let rational = numbers::<Rat>(p).and_then(|num| Ok((second_order(&h, &vars, &num)?, num)));
    let ((grad, hess), num) = match rational {
        Ok((gh, num)) => (gh, ExactNumbers::Rational(num)),
        // a quadratic irrational (the Toda lattice's sqrt(3)): the same steps over Q(sqrt d)
        Err(SolveError::Input(m)) if m.contains("not rational") => {
            rational_via_quadratic(p, &h, &vars)?
        }
        Err(e) => return Err(Some(e)),
    };
    if let Some(i) = grad.iter().position(|g| !g.is_zero()) {
        return Err(Some(not_equilibrium(&names, &grad, i)));
    }
    let lnf = match linear_normal_form_exact(&hess) {
        Ok(l) => l,
        Err(LinearNormalFormError::NotExact(_)) => return Err(None),
        Err(e) => return Err(Some(input(e))),
    };
    let zv = z_vars(n).map_err(Some)?;
    let hz = match &num {
        ExactNumbers::Rational(num) => {
            expand_with(&h, &vars, &num.point, Some(&lnf.t), 2 * order, &|k| {
                num.params.get(k).cloned()
            })
            .map_err(|e| not_exact(input(e)))?
        }
        ExactNumbers::Quadratic(num) => rational_expansion(&h, &vars, num, &lnf.t, 2 * order)?,
    };
    let hz = in_normal_coordinates(&hz, &zv);
    let hz = &hz - &MPoly::constant(&zv, hz.coeff(&vec![0; 2 * n]));
    // the engine's c_j is the bracket {Q_j, P_j}, the inverse of the linear normal form's
    let mults: Vec<Rat> = lnf
        .multipliers
        .iter()
        .map(|c| c.inv().expect("c_j > 0"))
        .collect();
    let omega_f64: Vec<f64> = lnf.omega.iter().map(|w| w.to_f64()).collect();
    let keep = keep_for(resonance, &lnf.krein, &omega_f64).map_err(Some)?;
    let rnf: ResonantNormalForm<Gauss> =
        normalize_real_resonant(&hz, &lnf.omega, &mults, 2 * order, &keep)
            .map_err(|e| Some(engine(e)))?;
    let cnf = rnf.birkhoff_part().map_err(|e| Some(engine(e)))?;
    let nf = cnf.to_normal_form().map_err(|e| Some(engine(e)))?;
    let resonant = resonant_part(&rnf, &zv).map_err(Some)?;
    let fail = |r| Some(SolveError::Engine(format!("the certificate failed: {r}")));
    let (cert, certified): (Certificate, u32) = match &resonant {
        None => (
            certify_n(&hz, &mults, nf.complex_generators(), &nf.h, 2 * nf.order).map_err(fail)?,
            2 * nf.order,
        ),
        Some(r) => {
            let sum = r.qp.iter().fold(MPoly::zero(&zv), |a, q| &a + q);
            (
                certify_qp(&hz, &mults, &rnf.generators, &sum, r.max_degree).map_err(fail)?,
                r.max_degree,
            )
        }
    };
    let names = output_names(&lnf.t, &vars).map_err(Some)?;
    let resonant = resonant.map(|r| rename(r, &names));
    Ok(Solution {
        precision: Precision::Exact,
        requested_order: order,
        krein: lnf.krein.clone(),
        problem_order: lnf.problem_order,
        multipliers: lnf.multipliers.clone(),
        linear_residuals: (0.0, 0.0),
        gradient: 0.0,
        blocked: cnf.blocked.clone(),
        smallest_divisor: cnf
            .smallest_divisor
            .as_ref()
            .map(|s| (s.abs, s.k.clone(), s.degree)),
        digits: None,
        check: format!(
            "exp(ad G{certified})...exp(ad G3) H, recomputed by an independent Lie transform in (Q, P) over Q, equals the normal form through degree {certified} ({} coefficients compared)",
            cert.compared_terms
        ),
        nf,
        resonant,
    })
}

/// The resonant part's (Q, P) polynomials in the output names (same order of variables).
fn rename<K: Ring>(mut r: ResonantPart<K>, names: &Arc<Vars>) -> ResonantPart<K> {
    let rename = |v: &[MPoly<K>]| v.iter().map(|q| in_normal_coordinates(q, names)).collect();
    r.qp = rename(&r.qp);
    r.generators = rename(&r.generators);
    r
}

/// The numbers of an exact run: all rational, or some in a quadratic field Q(sqrt d).
enum ExactNumbers {
    Rational(Numbers<Rat>),
    Quadratic(Numbers<Quad>),
}

/// `Err(None)` (the floating route) for a value outside Q(sqrt d) or two different roots,
/// `Err(Some)` for any other failure.
fn not_exact(e: SolveError) -> Option<SolveError> {
    match e {
        SolveError::Input(m) if m.contains("not rational") => None,
        e => Some(e),
    }
}

/// The values, if they are all rational (`b = 0` in `a + b sqrt(d)`).
fn rationals(v: &[Quad]) -> Option<Vec<Rat>> {
    v.iter().map(Quad::to_rat).collect()
}

/// The exact route's first steps over Q(sqrt d) ([`Quad`]) for data with a quadratic
/// irrational that cancels from the Taylor coefficients, as `sqrt(3)` does from the Toda
/// lattice's `exp(2 Q2 + 2 sqrt(3) Q1) + exp(2 Q2 - 2 sqrt(3) Q1)`: the numbers, and the
/// gradient and the Hessian at the equilibrium, which must be rational; then
/// [`rational_expansion`] expands in normal coordinates. `Err(None)` (the floating route)
/// when a value is irrational or outside the field.
#[allow(clippy::type_complexity)]
fn rational_via_quadratic(
    p: &Problem,
    h: &Expr,
    vars: &Arc<Vars>,
) -> Result<((Vec<Rat>, Vec<Vec<Rat>>), ExactNumbers), Option<SolveError>> {
    let num = numbers::<Quad>(p).map_err(not_exact)?;
    let (grad, hess) = second_order(h, vars, &num).map_err(not_exact)?;
    let grad = rationals(&grad).ok_or(None)?;
    let hess = hess
        .iter()
        .map(|row| rationals(row))
        .collect::<Option<Vec<_>>>()
        .ok_or(None)?;
    Ok(((grad, hess), ExactNumbers::Quadratic(num)))
}

/// The Hamiltonian through `degree` at the equilibrium in the coordinates `x = x0 + T Z`,
/// computed over Q(sqrt d); `Err(None)` unless every coefficient is rational.
fn rational_expansion(
    h: &Expr,
    vars: &Arc<Vars>,
    num: &Numbers<Quad>,
    t: &[Vec<Rat>],
    degree: u32,
) -> Result<MPoly<Rat>, Option<SolveError>> {
    let t: Vec<Vec<Quad>> = t
        .iter()
        .map(|row| row.iter().cloned().map(Quad::from).collect())
        .collect();
    let hz = expand_with(h, vars, &num.point, Some(&t), degree, &|k| {
        num.params.get(k).cloned()
    })
    .map_err(|e| not_exact(input(e)))?;
    let terms = hz
        .terms()
        .map(|(e, c)| c.to_rat().map(|c| (e, c)))
        .collect::<Option<Vec<_>>>()
        .ok_or(None)?;
    MPoly::from_terms(vars, terms).map_err(|e| Some(input(e)))
}

fn engine(e: impl fmt::Display) -> SolveError {
    SolveError::Engine(format!("the engine: {e}"))
}

/// One floating run in the real type R, with the pairs of the linear normal form rotated by
/// the angles `phase` (a different but equivalent basis, for the second route).
fn float_run<R, C>(
    p: &Problem,
    order: u32,
    phase: &[Rat],
    resonance: Option<&str>,
    with_residual: bool,
) -> Result<(Solution<R>, Option<Residual>), SolveError>
where
    R: Real + TaylorField + Ring + ToF64 + Send + Sync,
    C: ComplexField<Real = R>,
{
    check_order(order)?;
    let h = hamiltonian_expr(p)?;
    let n = p.degrees_of_freedom();
    check_fits(n, order)?;
    let names = p.variables();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let vars = Vars::new(&refs).map_err(input)?;
    let num = numbers::<R>(p)?;
    let (grad, hess) = second_order(&h, &vars, &num)?;
    let scale = hess
        .iter()
        .flatten()
        .map(|x| Real::to_f64(Real::abs(*x)))
        .fold(1.0f64, f64::max);
    let gmax = grad
        .iter()
        .map(|g| Real::to_f64(Real::abs(*g)))
        .fold(0.0f64, f64::max);
    // the gradient of an equilibrium given to working precision is rounding noise
    let tol = 1e3 * <R as Real>::UNIT_ROUNDOFF * scale;
    if let Some(i) = grad.iter().position(|g| Real::to_f64(Real::abs(*g)) > tol) {
        return Err(not_equilibrium(&names, &grad, i));
    }
    let lnf = linear_normal_form_in::<R>(&hess).map_err(input)?;
    let mut t = lnf.t.clone();
    for (j, t_j) in phase.iter().enumerate().take(n) {
        // rotate pair j by the angle 2 atan(t): (Q, P) -> (c Q - s P, s Q + c P) with the
        // rational point (c, s) = ((1 - t^2), 2t)/(1 + t^2) of the circle, so that the
        // rotation is symplectic to the working precision
        let one = Rat::from(1);
        let den = one.add(&t_j.mul(t_j));
        let c = <R as Real>::from_rat(&one.sub(&t_j.mul(t_j)).div(&den).expect("1 + t^2 > 0"));
        let s = <R as Real>::from_rat(&Rat::from(2).mul(t_j).div(&den).expect("1 + t^2 > 0"));
        for row in t.iter_mut() {
            let (q, pp) = (row[2 * j], row[2 * j + 1]);
            row[2 * j] = c * q + s * pp;
            row[2 * j + 1] = c * pp - s * q;
        }
    }
    let zv = z_vars(n)?;
    let hz = expand_with(&h, &vars, &num.point, Some(&t), 2 * order, &|k| {
        num.params.get(k).cloned()
    })
    .map_err(|e| input(format!("the Hamiltonian in normal coordinates: {e}")))?;
    let hz = in_normal_coordinates(&hz, &zv);
    // the quadratic part in Z is diagonal up to the linear normal form's residual: keep the
    // exact diagonal form the engine requires, and report the residual
    let hz = diagonal_quadratic(&hz, &lnf.omega);
    let omega_f64: Vec<f64> = lnf.omega.iter().map(|w| Real::to_f64(*w)).collect();
    let keep = keep_for(resonance, &lnf.krein, &omega_f64)?;
    let rnf: ResonantNormalForm<C> =
        normalize_real_resonant(&hz, &lnf.omega, &[], 2 * order, &keep).map_err(engine)?;

    let cnf: ComplexNormalForm<C> = rnf.birkhoff_part().map_err(engine)?;
    let nf = cnf.to_real().map_err(engine)?;
    let resonant = resonant_part(&rnf, &zv)?;
    let fail = |r| SolveError::Engine(format!("the certificate failed: {r}"));
    let res = match (&resonant, with_residual) {
        (_, false) => None,
        (None, true) => {
            Some(residual::<C>(&hz, &[], &cnf.generators, &nf.h, 2 * nf.order).map_err(fail)?)
        }
        (Some(r), true) => {
            let sum = r.qp.iter().fold(MPoly::zero(&zv), |a, q| &a + q);
            Some(residual_qp::<C>(&hz, &[], &rnf.generators, &sum, r.max_degree).map_err(fail)?)
        }
    };
    let names = output_names(&t, &vars)?;
    let resonant = resonant.map(|r| rename(r, &names));
    let sol = Solution {
        precision: if <R as Real>::NAME == "dd" {
            Precision::DD
        } else {
            Precision::F64
        },
        requested_order: order,
        nf,
        krein: lnf.krein.clone(),
        problem_order: lnf.problem_order,
        multipliers: vec![<R as Ring>::one(); n],
        linear_residuals: (
            Real::to_f64(lnf.residuals.symplectic),
            Real::to_f64(lnf.residuals.diagonal),
        ),
        gradient: gmax,
        blocked: cnf.blocked.clone(),
        smallest_divisor: cnf
            .smallest_divisor
            .as_ref()
            .map(|s| (s.abs, s.k.clone(), s.degree)),
        digits: None,
        check: String::new(),
        resonant,
    };
    Ok((sol, res))
}

/// `hz` with its constant and linear parts (the value at the equilibrium, and the gradient,
/// zero to rounding) dropped and its quadratic part replaced by
/// `sum_j omega_j (Q_j^2 + P_j^2)/2` (diagonal to the linear normal form's residual).
fn diagonal_quadratic<R: TaylorField>(hz: &MPoly<R>, omega: &[R]) -> MPoly<R> {
    let v = hz.vars().clone();
    let m = v.len();
    let mut terms: Vec<(Vec<u32>, R)> = hz
        .terms()
        .filter(|(e, _)| e.iter().sum::<u32>() > 2)
        .map(|(e, c)| (e, c.clone()))
        .collect();
    let half = R::from_rat(&Rat::new(1.into(), 2.into()).expect("2 != 0"));
    for (j, w) in omega.iter().enumerate() {
        for k in [2 * j, 2 * j + 1] {
            let mut e = vec![0u32; m];
            e[k] = 2;
            terms.push((e, w.mul(&half)));
        }
    }
    MPoly::from_terms(&v, terms).expect("the same variables")
}

/// The largest difference between two normal forms' coefficients (and frequencies), relative
/// to the largest coefficient of each part, as correct significant digits; the differences
/// are taken in the working type (in f64 they would vanish below 1e-16).
fn agreement<K: Ring + ToF64>(a: &NormalForm<K>, b: &NormalForm<K>) -> f64 {
    let rel = |d: &K, scale: f64| d.to_f64().abs() / scale.max(f64::MIN_POSITIVE);
    let mut worst = 0.0f64;
    for (x, y) in a.omega.iter().zip(&b.omega) {
        worst = worst.max(rel(&x.sub(y), y.to_f64().abs()));
    }
    for (pa, pb) in a.h.iter().zip(&b.h) {
        let scale = pb
            .terms()
            .map(|(_, c)| c.to_f64().abs())
            .fold(0.0f64, f64::max);
        let diff = pa - pb;
        for (_, c) in diff.terms() {
            worst = worst.max(rel(c, scale));
        }
    }
    if a.h.len() != b.h.len() {
        return 0.0;
    }
    if worst == 0.0 {
        f64::INFINITY
    } else {
        -worst.log10()
    }
}

/// The agreement of two resonant parts, as [`agreement`] measures it: the action parts, and
/// the squared moduli of the resonant coefficients (a rotated normalising basis turns each
/// resonant coefficient by a phase, so only its modulus is basis-independent).
fn agreement_resonant<K: Ring + ToF64>(a: &ResonantPart<K>, b: &ResonantPart<K>) -> f64 {
    if a.actions.len() != b.actions.len() || a.terms.len() != b.terms.len() {
        return 0.0;
    }
    let rel = |d: &K, scale: f64| d.to_f64().abs() / scale.max(f64::MIN_POSITIVE);
    let mut worst = 0.0f64;
    for (pa, pb) in a.actions.iter().zip(&b.actions) {
        let scale = pb
            .terms()
            .map(|(_, c)| c.to_f64().abs())
            .fold(0.0f64, f64::max);
        for (_, c) in (pa - pb).terms() {
            worst = worst.max(rel(c, scale));
        }
    }
    let m2 = |r: &K, i: &K| r.mul(r).add(&i.mul(i));
    for d in 0..=a.max_degree {
        let here = |p: &ResonantPart<K>| -> Vec<(Vec<u32>, K)> {
            let mut v: Vec<(Vec<u32>, K)> = p
                .terms
                .iter()
                .filter(|t| t.0 == d)
                .map(|(_, e, r, i)| (e.clone(), m2(r, i)))
                .collect();
            v.sort_by(|x, y| x.0.cmp(&y.0));
            v
        };
        let (ta, tb) = (here(a), here(b));
        if ta.iter().map(|t| &t.0).ne(tb.iter().map(|t| &t.0)) {
            return 0.0;
        }
        let scale = tb.iter().map(|t| t.1.to_f64().abs()).fold(0.0f64, f64::max);
        for (x, y) in ta.iter().zip(&tb) {
            worst = worst.max(rel(&x.1.sub(&y.1), scale));
        }
    }
    if worst == 0.0 {
        f64::INFINITY
    } else {
        -worst.log10()
    }
}

/// The digits of a run against its second route: the normal form's, and the resonant part's.
fn digits_of<K: Ring + ToF64>(a: &Solution<K>, b: &Solution<K>) -> f64 {
    let d = agreement(&a.nf, &b.nf);
    match (&a.resonant, &b.resonant) {
        (None, None) => d,
        (Some(x), Some(y)) => d.min(agreement_resonant(x, y)),
        _ => 0.0,
    }
}

fn part_to_dd(r: &ResonantPart<f64>) -> Result<ResonantPart<DD>, SolveError> {
    let f = |c: &f64| <DD as Real>::from_f64(*c);
    let map = |p: &MPoly<f64>| p.map_coeffs(f);
    Ok(ResonantPart {
        declared: r.declared,
        relations: r.relations.clone(),
        multipliers: r.multipliers.iter().map(f).collect(),
        max_degree: r.max_degree,
        qp: r.qp.iter().map(map).collect(),
        actions: r.actions.iter().map(map).collect(),
        invariants: r
            .invariants
            .as_ref()
            .map(|(k, p)| (k.clone(), p.iter().map(map).collect())),
        terms: r
            .terms
            .iter()
            .map(|(d, e, x, y)| (*d, e.clone(), f(x), f(y)))
            .collect(),
        first_degree: r.first_degree,
        generators: r.generators.iter().map(map).collect(),
    })
}

/// What the independent Lie transform of the first run found, for the check statement.
fn residual_clause(res: &Option<Residual>) -> String {
    match res {
        Some(r) if r.max_residual == 0.0 => "; the generating functions, applied by the independent Lie transform in (Q, P), give the normal form with no residual".into(),
        Some(r) => format!(
            "; the generating functions, applied by the independent Lie transform in (Q, P), give the normal form to a relative residual of {:.1e} (worst at degree {})",
            r.relative().max(r.max_imaginary),
            r.degree
        ),
        None => String::new(),
    }
}

/// The floating route in f64, its digits from the same computation in double-double.
pub fn float_f64(p: &Problem, order: u32) -> Result<Solution<f64>, SolveError> {
    float_f64_with(p, order, None)
}

/// [`float_f64`] with a declared resonance (see [`exact_with`]).
pub fn float_f64_with(
    p: &Problem,
    order: u32,
    resonance: Option<&str>,
) -> Result<Solution<f64>, SolveError> {
    let (mut a, res) = float_run::<f64, Complex<f64>>(p, order, &[], resonance, true)?;
    let (b, _) = float_run::<DD, Complex<DD>>(p, order, &[], resonance, false)?;
    let a_dd = Solution {
        nf: a
            .nf
            .try_map(|c| Ok(<DD as Real>::from_f64(*c)))
            .map_err(engine)?,
        resonant: a.resonant.as_ref().map(part_to_dd).transpose()?,
        precision: a.precision,
        requested_order: a.requested_order,
        krein: a.krein.clone(),
        problem_order: a.problem_order,
        multipliers: vec![],
        linear_residuals: a.linear_residuals,
        gradient: a.gradient,
        blocked: a.blocked.clone(),
        smallest_divisor: a.smallest_divisor.clone(),
        digits: None,
        check: String::new(),
    };
    let d = digits_of(&a_dd, &b).min(<f64 as Real>::DIGITS as f64);
    a.digits = Some(d);
    a.check = format!(
        "the same computation in double-double agrees to {d:.1} significant digits (of the largest coefficient of each part){}",
        residual_clause(&res)
    );
    Ok(a)
}

/// The most digits the double-double check certifies: two digits below double-double's 32,
/// since the two runs it compares start from the same double-double data (a test compares the
/// claim with exact results).
pub const DD_CHECK_CAP: f64 = 30.0;

/// The floating route in double-double, its digits from a second double-double run in a
/// rotated normalising basis (each pair turned by a different angle: the normal form is the
/// same in exact arithmetic, the rounding errors are not).
pub fn float_dd(p: &Problem, order: u32) -> Result<Solution<DD>, SolveError> {
    float_dd_with(p, order, None)
}

/// [`float_dd`] with a declared resonance (see [`exact_with`]).
pub fn float_dd_with(
    p: &Problem,
    order: u32,
    resonance: Option<&str>,
) -> Result<Solution<DD>, SolveError> {
    let (mut a, res) = float_run::<DD, Complex<DD>>(p, order, &[], resonance, true)?;
    let phase: Vec<Rat> = (0..p.degrees_of_freedom())
        .map(|j| Rat::new((j as i64 + 2).into(), (2 * j as i64 + 7).into()).expect("j + 7 > 0"))
        .collect();
    let (b, _) = float_run::<DD, Complex<DD>>(p, order, &phase, resonance, false)?;
    // both runs share the rounding of the problem's data to double-double, which the check
    // cannot see: it resolves at most DD_CHECK_CAP digits
    let d = digits_of(&a, &b).min(DD_CHECK_CAP);
    a.digits = Some(d);
    a.check = format!(
        "a second double-double run in a rotated normalising basis agrees to {d:.1} significant digits (of the largest coefficient of each part){}",
        residual_clause(&res)
    );
    Ok(a)
}
