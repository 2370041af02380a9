//! Builds the proof object of step 4 ("Twist condition") of the proof of Theorem Th:KAMUWV:
//! the paper's argument claim by claim, made precise, plus the stronger certificates (Sturm
//! counts on the physical region f1 > f2 > 0, modular gcds, what D10, D12 add).

use crate::certificate::{
    Argument, Citation, Claim, Conclusion, Evidence, Proof, Route, Shows, Subject,
};
use crate::determinants::{
    at_f2_one, common_denominator, determinants, homogeneous_degree, numerator_and_den, Determinant,
};
use crate::elimination::{eliminate, linear_factors, show_factored, split_linear_factors};
use crate::error::{Error, Result};
use crate::paper;
use kamnf_birkhoff::invariant_route::route::paper_omegas;
use kamnf_birkhoff::NormalForm;
use kamnf_poly::sturm::{count_roots, Bound, SturmSequence};
use kamnf_poly::{Field, Param, Rat, Ring, Style, UPoly};

/// The smallest order with a proof: D4 and D6 already cannot vanish together on f1 > f2 > 0.
/// (D4 alone vanishes on the curve mu = -C0(f1)/C1(f1), so N = 2 proves nothing.)
pub const MIN_ORDER: u32 = 3;
/// The largest order accepted (D12): order 6 already takes about a minute in a debug build
/// (the eliminants R10, R12 have degrees 64 and 79 with large coefficients).
pub const MAX_ORDER: u32 = 6;
/// The good primes of the modular gcd checks.
pub const PRIMES: [u64; 3] = [1_000_003, 998_244_353, 2_147_483_647];

/// The determinants and the proof.
pub struct Twist {
    pub determinants: Vec<Determinant<Param>>,
    pub proof: Proof,
}

/// Checks `order` against [`MIN_ORDER`] and [`MAX_ORDER`], with the reason in the message.
pub fn check_order(order: u32) -> Result<()> {
    let why = if order < 2 {
        format!("the first twist determinant is D4 (order 2), and a proof needs D4 and D6 (order at least {MIN_ORDER})")
    } else if order < MIN_ORDER {
        format!("D4 alone vanishes on the curve mu = f1(f1^2+10f1f2+f2^2)f2/((f1+f2)(f1^2+4f1f2+f2^2)) inside f1 > f2 > 0, so no twist proof; use order >= {MIN_ORDER} (D4, D6 suffice; the paper uses D8, order 4)")
    } else if order > MAX_ORDER {
        format!("at most {MAX_ORDER} (D{}) is supported here", 2 * MAX_ORDER)
    } else {
        return Ok(());
    };
    Err(Error::Order { order, why })
}

/// Computes the symbolic normal form through H_{2N} (by the consolidated route, which the
/// birkhoff tests compare with the direct one) and proves.
pub fn prove(order: u32) -> Result<Twist> {
    check_order(order)?;
    let nf = kamnf_birkhoff::invariant_route::consolidate::symbolic_fast(order)?;
    prove_from(&nf)
}

/// Sturm evidence that `p` has its actual number of distinct roots in `lo ◁ x ◁ hi`.
pub fn root_count_evidence(p: &UPoly, lo: Bound, hi: Bound) -> Result<(Evidence, usize)> {
    let seq = SturmSequence::new(p)?;
    let polys = seq.polys;
    let m = polys.len() - 1;
    let mut quotients = Vec::with_capacity(m);
    for k in 1..=m {
        let num = if k < m {
            polys[k - 1].add(&polys[k + 1])
        } else {
            polys[k - 1].clone()
        };
        quotients.push(num.div_rem(&polys[k])?.0);
    }
    let reduced = polys
        .iter()
        .map(|q| Ok(q.div_rem(&polys[m])?.0))
        .collect::<Result<Vec<_>>>()?;
    let count = count_roots(p, lo.clone(), hi.clone())?;
    Ok((
        Evidence::RootCount {
            poly: p.clone(),
            sturm: polys,
            quotients,
            reduced,
            lo,
            hi,
            count,
        },
        count,
    ))
}

/// Bézout evidence for `gcd(a, b)` (monic).
pub fn gcd_evidence(a: &UPoly, b: &UPoly) -> (Evidence, UPoly) {
    let (gcd, u, v) = UPoly::gcd_ext(a, b);
    (
        Evidence::Gcd {
            a: a.clone(),
            b: b.clone(),
            gcd: gcd.clone(),
            u,
            v,
        },
        gcd,
    )
}

/// Modular gcd claims for a gcd claim `id`, at the good primes of [`PRIMES`].
fn modular_claims(id: &str, a: &UPoly, b: &UPoly, g: &UPoly) -> Vec<Claim> {
    PRIMES
        .iter()
        .filter_map(|&p| {
            let gm = crate::modular::gcd_mod_p(a, b, p)?;
            Some(
                Claim::new(
                    format!("{id}.mod{p}"),
                    format!(
                        "second check of {id}: modulo the prime {p}, Euclid's algorithm over Z/p gives a gcd of degree {} equal to the rational gcd reduced mod p",
                        gm.degree().unwrap_or(0)
                    ),
                    Evidence::ModularGcd {
                        a: a.clone(),
                        b: b.clone(),
                        gcd: g.clone(),
                        prime: p,
                        gcd_mod_p: gm.coeffs,
                    },
                )
                .link("a", id, "a")
                .link("b", id, "b")
                .link("gcd", id, "gcd"),
            )
        })
        .collect()
}

fn f1(p: &UPoly) -> String {
    show_factored(p, Style::Text)
}

fn region() -> (Bound, Bound) {
    (Bound::Open(Rat::one()), Bound::PosInf)
}

/// The proof from a symbolic normal form through H_{2N}, N >= [`MIN_ORDER`].
pub fn prove_from(nf: &NormalForm<Param>) -> Result<Twist> {
    check_order(nf.order)?;
    let dets = determinants(nf)?;
    let mut claims: Vec<Claim> = Vec::new();
    let (omega1, omega2) = paper_omegas(nf);
    let (om1, _) = numerator_and_den(&omega1);
    let (om2, _) = numerator_and_den(&omega2);
    // restrictions to f2 = 1, by index 2k
    let mut restricted: Vec<(u32, Vec<UPoly>)> = Vec::new();

    for (k, det) in (2..).zip(&dets) {
        let n = det.index;
        let (h, h_den) = common_denominator(&nf.h[k])?;
        let (d, d_den) = numerator_and_den(&det.d);
        let id = format!("D{n}.definition");
        claims.push(Claim::new(
            &id,
            format!("D{n} = H{n}(w1 = omega2, w2 = omega1) = {}", det.d),
            Evidence::Substitution {
                h,
                h_den,
                omega1: om1.clone(),
                omega2: om2.clone(),
                d: d.clone(),
                d_den,
            },
        ));
        let deg = homogeneous_degree(&d).ok_or_else(|| {
            Error::Unexpected(format!(
                "the numerator of D{n} is not homogeneous in (f1, f2, mu)"
            ))
        })?;
        let total = deg as i64 - (d_den[0] + d_den[1]) as i64;
        let den_text = if d_den == [0, 0] {
            "D{n} is a polynomial".replace("{n}", &n.to_string())
        } else {
            format!(
                "the denominator (f1+f2)^{}*(f1-f2)^{} has degree {} and no zero on f1 > f2 > 0",
                d_den[0],
                d_den[1],
                d_den[0] + d_den[1]
            )
        };
        claims.push(
            Claim::new(
                format!("D{n}.homogeneous"),
                format!(
                    "the numerator of D{n} is homogeneous of degree {deg} in (f1, f2, mu) ({den_text}), so D{n}(t*f1, t*f2, t*mu) = t^{total}*D{n}; for f2 > 0, D{n}(f1, f2, mu) = f2^{total}*D{n}(f1/f2, 1, mu/f2) and f1 > f2 > 0 becomes f1/f2 > 1: setting f2 = 1 loses nothing"
                ),
                Evidence::Homogeneous { poly: d.clone(), degree: deg },
            )
            .link("poly", &id, "d"),
        );
        let mu = at_f2_one(&d);
        let mut c = Claim::new(
            format!("D{n}.f2=1"),
            format!(
                "at f2 = 1 the numerator of D{n} has degree {} in mu{}",
                mu.len().saturating_sub(1),
                if n == 4 {
                    ": D4 = C1(f1)*mu + C0(f1), linear in mu"
                } else {
                    ""
                }
            ),
            Evidence::Restriction {
                poly: d,
                mu_coeffs: mu.clone(),
            },
        );
        c = c.link("poly", &id, "d");
        claims.push(c);
        restricted.push((n, mu));
    }

    let d4 = &restricted[0].1;
    if d4.len() != 2 {
        return Err(Error::Unexpected("D4 is not linear in mu".into()));
    }
    let (c0, c1) = (d4[0].clone(), d4[1].clone());
    let [xm1, xp1, _] = linear_factors();

    // The paper's claim about D4's coefficients.
    let pm = paper::D4_MU_COEFFICIENT.expand();
    let pc = paper::D4_CONSTANT_TERM.expand();
    for (id, field, poly, printed, text) in [
        ("D4.mu_coefficient", "mu^1", &c1, &pm, "-(f1+1)(1+4f1+f1^2)"),
        ("D4.constant_term", "mu^0", &c0, &pc, "f1(f1^2+10f1+1)"),
    ] {
        claims.push(
            Claim::new(
                id,
                format!(
                    "{} of D4 at f2 = 1: {} = 128*(f1-1)^2*(f1+1)^5 (the prefactor 128(f1-f2)^2(f1+f2)^5) times the paper's printed {text}",
                    if field == "mu^1" { "C1, the mu-coefficient" } else { "C0, the constant term" },
                    f1(poly)
                ),
                Evidence::Product {
                    poly: poly.clone(),
                    unit: Rat::from(128),
                    factors: vec![(xm1.clone(), 2), (xp1.clone(), 5), (printed.clone(), 1)],
                },
            )
            .link("poly", "D4.f2=1", field),
        );
    }
    let (ev, g) = gcd_evidence(&pm, &pc);
    claims.push(
        Claim::new(
            "D4.printed_coefficients.gcd",
            format!(
                "the paper's claim: gcd(-(f1+1)(1+4f1+f1^2), f1(f1^2+10f1+1)) = {} (Bézout cofactors given), so the printed bracket's coefficients never vanish together",
                f1(&g)
            ),
            ev,
        )
        .link("a", "D4.mu_coefficient", "factor^2")
        .link("b", "D4.constant_term", "factor^2"),
    );
    claims.extend(modular_claims("D4.printed_coefficients.gcd", &pm, &pc, &g));
    let (ev, g4) = gcd_evidence(&c1, &c0);
    claims.push(
        Claim::new(
            "D4.coefficients.gcd",
            format!(
                "for the whole D4 (prefactor included) gcd(C1, C0) = {}, not 1: the paper's argument needs the prefactor to be non-zero",
                f1(&g4)
            ),
            ev,
        )
        .link("a", "D4.f2=1", "mu^1")
        .link("b", "D4.f2=1", "mu^0"),
    );
    claims.extend(modular_claims("D4.coefficients.gcd", &c1, &c0, &g4));
    let (lo, hi) = region();
    let (ev, _) = root_count_evidence(&g4, lo.clone(), hi.clone())?;
    claims.push(
        Claim::new(
            "D4.coefficients.gcd.roots",
            "gcd(C1, C0) has no root in f1 > 1, so C1 and C0 never vanish together there: where D4 = 0 and f1 > 1, C1 != 0 (the paper's step, made exact)",
            ev,
        )
        .link("poly", "D4.coefficients.gcd", "gcd"),
    );
    let (ev, n1) = root_count_evidence(&c1, lo.clone(), hi.clone())?;
    if n1 != 0 {
        return Err(Error::Unexpected(
            "the mu-coefficient of D4 vanishes for some f1 > 1".into(),
        ));
    }
    claims.push(
        Claim::new(
            "D4.mu_coefficient.roots",
            "stronger and direct: C1 has no root in f1 > 1, so on f1 > f2 = 1, D4 = 0 exactly when mu = -C0/C1",
            ev,
        )
        .link("poly", "D4.f2=1", "mu^1"),
    );

    // Eliminate mu from D4 = 0 and each later D.
    let mut eliminants: Vec<(u32, UPoly, usize)> = Vec::new();
    for (n, mu) in &restricted[1..] {
        let n = *n;
        let r = eliminate(&c0, &c1, mu);
        let m = mu.len() - 1;
        let id = format!("R{n}.elimination");
        let mut c = Claim::new(
            &id,
            format!(
                "R{n} := C1^{m}*D{n}(f1, 1, mu = -C0/C1) (numerator of D{n} if it has a denominator): the numerator after substituting the solution of D4 = 0 and clearing denominators (= the resultant in mu of D4 and D{n}, up to sign); where C1 != 0, D4 = D{n} = 0 iff mu = -C0/C1 and R{n} = 0"
            ),
            Evidence::Elimination { c0: c0.clone(), c1: c1.clone(), target: mu.clone(), result: r.clone() },
        )
        .link("c0", "D4.f2=1", "mu^0")
        .link("c1", "D4.f2=1", "mu^1");
        for j in 0..=m {
            c = c.link(
                &format!("target^{j}"),
                &format!("D{n}.f2=1"),
                &format!("mu^{j}"),
            );
        }
        claims.push(c);
        let (unit, e, rest) = split_linear_factors(&r)
            .ok_or_else(|| Error::Unexpected(format!("R{n} is zero: D{n} vanishes on D4 = 0")))?;
        let mut factors = vec![
            (xm1.clone(), e[0]),
            (xp1.clone(), e[1]),
            (linear_factors()[2].clone(), e[2]),
        ];
        factors.push((rest.clone(), 1));
        claims.push(
            Claim::new(
                format!("R{n}.factored"),
                format!("R{n} = {}", f1(&r)),
                Evidence::Product {
                    poly: r.clone(),
                    unit,
                    factors,
                },
            )
            .link("poly", &id, "result"),
        );
        let (ev, cnt) = root_count_evidence(&r, lo.clone(), hi.clone())?;
        let text = if cnt == 0 {
            format!("R{n} has no root in f1 > 1: D4 and D{n} never vanish together on f1 > f2 > 0")
        } else {
            format!(
                "R{n} has {cnt} distinct root(s) in f1 > 1: D4 = D{n} = 0 has solutions on f1 > f2 > 0, so these two alone do not suffice"
            )
        };
        claims.push(Claim::new(format!("R{n}.roots"), text, ev).link("poly", &id, "result"));
        let printed = match n {
            6 => Some(&paper::NUMERATOR_6),
            8 => Some(&paper::NUMERATOR_8),
            _ => None,
        };
        if let Some(pr) = printed {
            let m32 = m as u32;
            claims.push(
                Claim::new(
                    format!("R{n}.paper"),
                    format!(
                        "R{n} = (-128)^{m}*(f1-1)^{}*(f1+1)^{} times the paper's printed numerator {}; as C1 = -128(f1-1)^2(f1+1)^6(f1^2+4f1+1), D{n}(f1, 1, -C0/C1) = printed/(f1^2+4f1+1)^{m} exactly: the paper printed the numerator of the reduced rational function, with its sign and integer content (no unit dropped); R{n} has the extra factor (C1/(f1^2+4f1+1))^{m}, non-zero for f1 > 1",
                        2 * m,
                        6 * m,
                        pr.text
                    ),
                    Evidence::Product {
                        poly: r.clone(),
                        unit: Rat::from(-128).pow(m32),
                        factors: vec![(xm1.clone(), 2 * m32), (xp1.clone(), 6 * m32), (pr.expand(), 1)],
                    },
                )
                .link("poly", &id, "result"),
            );
        }
        eliminants.push((n, r, cnt));
    }

    // The paper's route: gcd of the two printed numerators, and of the full eliminants.
    let mut paper_route = None;
    if nf.order >= 4 {
        let (p6, p8) = (paper::NUMERATOR_6.expand(), paper::NUMERATOR_8.expand());
        let (ev, g) = gcd_evidence(&p6, &p8);
        claims.push(
            Claim::new(
                "printed.gcd",
                format!("gcd of the two printed numerators = {} (monic)", f1(&g)),
                ev,
            )
            .link("a", "R6.paper", "factor^2")
            .link("b", "R8.paper", "factor^2"),
        );
        claims.extend(modular_claims("printed.gcd", &p6, &p8, &g));
        claims.push(
            Claim::new(
                "printed.gcd.value",
                "the paper's printed gcd 10240(f1+1)^9 f1^3 (f1-1)^3 is this gcd times the unit 10240",
                Evidence::Product {
                    poly: g.clone(),
                    unit: Rat::from(10240).inv().unwrap_or_else(Rat::one),
                    factors: vec![(paper::GCD.expand(), 1)],
                },
            )
            .link("poly", "printed.gcd", "gcd"),
        );
        let (ev, printed_roots) = root_count_evidence(&g, lo.clone(), hi.clone())?;
        claims.push(
            Claim::new(
                "printed.gcd.roots",
                "the printed gcd has no root in f1 > 1 (the paper's conclusion)",
                ev,
            )
            .link("poly", "printed.gcd", "gcd"),
        );
        let (r6, r8) = (&eliminants[0].1, &eliminants[1].1);
        let (ev, g68) = gcd_evidence(r6, r8);
        claims.push(
            Claim::new("R6R8.gcd", format!("gcd(R6, R8) = {}", f1(&g68)), ev)
                .link("a", "R6.elimination", "result")
                .link("b", "R8.elimination", "result"),
        );
        claims.extend(modular_claims("R6R8.gcd", r6, r8, &g68));
        let (ev, full_roots) = root_count_evidence(&g68, lo.clone(), hi.clone())?;
        claims.push(
            Claim::new(
                "R6R8.gcd.roots",
                "gcd(R6, R8) has no root in f1 > 1: D4, D6, D8 never vanish together on f1 > f2 > 0 (the paper's route)",
                ev,
            )
            .link("poly", "R6R8.gcd", "gcd"),
        );
        paper_route = Some((printed_roots, full_roots));
        // Later orders: does D_{2k} also vanish on the common zeros of the earlier ones?
        let mut prev_id = "R6R8.gcd".to_string();
        let mut prev = g68;
        for (n, r, _) in &eliminants[2..] {
            let (ev, g) = gcd_evidence(&prev, r);
            let id = format!("R6..R{n}.gcd");
            let same = if g == prev {
                "the same: D{n} also vanishes on every common zero of the earlier eliminants (f1 in {-1, 0, 1}; f1 = 0, mu = 0 is a genuine common zero of all D's, f1 = +-1 are the degenerate f1 = -f2 and resonant f1 = f2)".replace("{n}", &n.to_string())
            } else {
                "smaller: D{n} removes common zeros".replace("{n}", &n.to_string())
            };
            claims.push(
                Claim::new(&id, format!("gcd(R6, ..., R{n}) = {}, {same}", f1(&g)), ev)
                    .link("a", &prev_id, "gcd")
                    .link("b", &format!("R{n}.elimination"), "result"),
            );
            claims.extend(modular_claims(&id, &prev, r, &g).into_iter().take(1));
            prev_id = id;
            prev = g;
        }
    }

    let mu_degrees: Vec<(u32, usize)> = restricted
        .iter()
        .map(|(n, mu)| (*n, mu.len().saturating_sub(1)))
        .collect();
    let roots: Vec<(u32, usize)> = eliminants.iter().map(|(n, _, c)| (*n, *c)).collect();
    let conclusion = conclude(nf.order, &mu_degrees, &roots, paper_route);
    Ok(Twist {
        determinants: dets,
        proof: Proof {
            order: nf.order,
            claims,
            conclusion,
        },
    })
}

/// The citations saying that `D_n` is `H_n(omega2, omega1)`, homogeneous, and what it is at
/// f2 = 1 (with its mu-degree), for each n of `ns`; then that C1 has no root on the region.
fn setup(mu_degrees: &[(u32, usize)], ns: &[u32], lo: &Bound, hi: &Bound) -> Vec<Citation> {
    let cite = |claim: String, shows| Citation { claim, shows };
    let mut out = Vec::new();
    for &n in ns {
        let mu_degree = mu_degrees
            .iter()
            .find(|(k, _)| *k == n)
            .map_or(0, |(_, d)| *d);
        out.push(cite(format!("D{n}.definition"), Shows::Definition { n }));
        out.push(cite(format!("D{n}.homogeneous"), Shows::Homogeneous { n }));
        out.push(cite(
            format!("D{n}.f2=1"),
            Shows::Restriction { n, mu_degree },
        ));
    }
    out.push(cite(
        "D4.mu_coefficient.roots".into(),
        Shows::RootCount {
            subject: Subject::MuCoefficient,
            lo: lo.clone(),
            hi: hi.clone(),
            count: 0,
        },
    ));
    out
}

/// D4 with D_n: solve D4 = 0 for mu, substitute, count the eliminant's roots (`count`).
fn pair_argument(
    mu_degrees: &[(u32, usize)],
    n: u32,
    count: usize,
    lo: &Bound,
    hi: &Bound,
) -> Argument {
    let mut cites = setup(mu_degrees, &[4, n], lo, hi);
    cites.push(Citation {
        claim: format!("R{n}.elimination"),
        shows: Shows::Elimination { n },
    });
    cites.push(Citation {
        claim: format!("R{n}.roots"),
        shows: Shows::RootCount {
            subject: Subject::Eliminant(n),
            lo: lo.clone(),
            hi: hi.clone(),
            count,
        },
    });
    Argument {
        route: Route::Pair,
        determinants: vec![4, n],
        cites,
    }
}

/// The paper's route through D6 and D8: the gcds of the printed numerators and of the full
/// eliminants have no root on the region.
fn paper_argument(mu_degrees: &[(u32, usize)], lo: &Bound, hi: &Bound) -> Argument {
    let mut cites = setup(mu_degrees, &[4, 6, 8], lo, hi);
    let mut cite = |claim: &str, shows| {
        cites.push(Citation {
            claim: claim.into(),
            shows,
        })
    };
    let roots = |subject| Shows::RootCount {
        subject,
        lo: lo.clone(),
        hi: hi.clone(),
        count: 0,
    };
    cite("R6.elimination", Shows::Elimination { n: 6 });
    cite("R8.elimination", Shows::Elimination { n: 8 });
    cite("R6.paper", Shows::PrintedNumerator { n: 6 });
    cite("R8.paper", Shows::PrintedNumerator { n: 8 });
    cite("printed.gcd", Shows::PrintedGcd { of: vec![6, 8] });
    cite("printed.gcd.roots", roots(Subject::PrintedGcd(vec![6, 8])));
    cite("R6R8.gcd", Shows::EliminantGcd { of: vec![6, 8] });
    cite("R6R8.gcd.roots", roots(Subject::EliminantGcd(vec![6, 8])));
    Argument {
        route: Route::Paper,
        determinants: vec![4, 6, 8],
        cites,
    }
}

/// The conclusion from what the claims found, citing the claims [`prove_from`] makes:
/// `mu_degrees` of each D_n at f2 = 1, `eliminant_roots` the root count of each R_n on
/// f1 > 1, `paper_roots` those of the printed and the full gcd (order >= 4). Every pair
/// (D4, D_n) whose eliminant has no root is an argument, the first of them (else the paper's
/// route, when both its gcds have no root) the main one; pairs whose eliminant has roots are
/// recorded as insufficient. Nothing is concluded that no claim shows.
pub fn conclude(
    order: u32,
    mu_degrees: &[(u32, usize)],
    eliminant_roots: &[(u32, usize)],
    paper_roots: Option<(usize, usize)>,
) -> Conclusion {
    let (lo, hi) = region();
    let (mut arguments, mut insufficient) = (Vec::new(), Vec::new());
    for &(n, cnt) in eliminant_roots {
        let a = pair_argument(mu_degrees, n, cnt, &lo, &hi);
        if cnt == 0 {
            arguments.push(a);
        } else {
            insufficient.push(a);
        }
    }
    if paper_roots == Some((0, 0)) {
        arguments.push(paper_argument(mu_degrees, &lo, &hi));
    }
    let determinants = arguments
        .first()
        .map(|a| a.determinants.clone())
        .unwrap_or_default();
    let not_needed = if determinants.is_empty() {
        Vec::new()
    } else {
        [4, 6, 8]
            .into_iter()
            .filter(|n| !determinants.contains(n))
            .collect()
    };
    let mut c = Conclusion {
        determinants,
        not_needed,
        arguments,
        insufficient,
        statement: String::new(),
    };
    c.statement = c.derive_statement(order);
    c
}
