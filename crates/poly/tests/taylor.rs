//! Taylor expansion of expressions against closed-form coefficients, exact expansions of
//! equivalent rational expressions, direct evaluation, and the Lagrange point L4 of the
//! restricted three-body problem (Szebehely, Theory of Orbits, 1967, sec. 5.5).

use kamnf_poly::taylor::{expand, expand_with};
use kamnf_poly::{Error, Expr, Field, MPoly, Rat, Real, Ring, Vars, DD};
use std::collections::HashMap;
use std::sync::Arc;

fn q(s: &str) -> Rat {
    s.parse().unwrap()
}
fn e(s: &str) -> Expr {
    Expr::parse(s).unwrap()
}
fn fact(n: u32) -> Rat {
    (1..=n as i64).fold(Rat::one(), |a, k| a.mul(&Rat::from(k)))
}
fn binom_int(n: u32, k: u32) -> Rat {
    fact(n).div(&fact(k).mul(&fact(n - k))).unwrap()
}
/// The generalised binomial coefficient `a (a-1) ... (a-k+1) / k!`.
fn binom(a: &Rat, k: u32) -> Rat {
    (0..k)
        .fold(Rat::one(), |acc, j| acc.mul(&a.sub(&Rat::from(j as i64))))
        .div(&fact(k))
        .unwrap()
}

#[test]
fn inverse_square_root_is_the_binomial_series_exactly() {
    let v = Vars::new(&["x", "y"]).unwrap();
    let p = expand(
        &e("1/sqrt(1 - x - y)"),
        &v,
        &[Rat::zero(), Rat::zero()],
        None,
        8,
    )
    .unwrap();
    // (1 - s)^(-1/2) = sum C(2n, n) / 4^n s^n, s = x + y
    let mut count = 0;
    for n in 0..=8u32 {
        for a in 0..=n {
            let want = binom_int(2 * n, n)
                .div(&Rat::from(4).powi(n as i64).unwrap())
                .unwrap()
                .mul(&binom_int(n, a));
            assert_eq!(p.coeff(&[a, n - a]), want, "x^{a} y^{}", n - a);
            count += 1;
        }
    }
    assert_eq!(p.len(), count);
    // the same with the power written as a^(-1/2), a^-0.5
    for src in ["(1 - x - y)^(-1/2)", "(1-x-y)^-0.5", "1/(1-x-y)^(1/2)"] {
        assert_eq!(
            expand(&e(src), &v, &[Rat::zero(), Rat::zero()], None, 8).unwrap(),
            p,
            "{src}"
        );
    }
}

#[test]
fn exp_sin_cos_have_their_factorial_coefficients() {
    let v = Vars::new(&["x", "y"]).unwrap();
    let zero = [Rat::zero(), Rat::zero()];
    let p = expand(&e("exp(x + 2*y)"), &v, &zero, None, 7).unwrap();
    for a in 0..=7u32 {
        for b in 0..=7 - a {
            let want = Rat::from(2)
                .powi(b as i64)
                .unwrap()
                .div(&fact(a).mul(&fact(b)))
                .unwrap();
            assert_eq!(p.coeff(&[a, b]), want);
        }
    }
    let s = expand(&e("sin(x)*cos(y)"), &v, &zero, None, 9).unwrap();
    let sign = |k: u32| {
        if k.is_multiple_of(2) {
            Rat::one()
        } else {
            Rat::from(-1)
        }
    };
    for a in 0..=9u32 {
        for b in 0..=9 - a {
            let want = if a % 2 == 1 && b.is_multiple_of(2) {
                sign((a - 1) / 2 + b / 2)
                    .div(&fact(a).mul(&fact(b)))
                    .unwrap()
            } else {
                Rat::zero()
            };
            assert_eq!(s.coeff(&[a, b]), want, "x^{a} y^{b}");
        }
    }
    // sinh and cosh: the same series without the signs
    let h = expand(&e("sinh(x) + cosh(y)"), &v, &zero, None, 6).unwrap();
    for k in 0..=6u32 {
        let x = if k % 2 == 1 {
            fact(k).inv().unwrap()
        } else {
            Rat::zero()
        };
        let y = if k.is_multiple_of(2) {
            fact(k).inv().unwrap()
        } else {
            Rat::zero()
        };
        assert_eq!(h.coeff(&[k, 0]), if k == 0 { Rat::one() } else { x });
        if k > 0 {
            assert_eq!(h.coeff(&[0, k]), y);
        }
    }
    // log(1 + x) = sum (-1)^(k+1) x^k / k
    let l = expand(&e("log(1 + x)"), &v, &zero, None, 6).unwrap();
    for k in 1..=6u32 {
        assert_eq!(
            l.coeff(&[k, 0]),
            sign(k + 1).div(&Rat::from(k as i64)).unwrap()
        );
    }
}

#[test]
fn rational_points_and_linear_maps() {
    let v = Vars::new(&["x", "y"]).unwrap();
    // sqrt(4/9 + z) = 2/3 sum C(1/2, k) (9/4)^k z^k, exact because 4/9 is a square
    let p = expand(&e("sqrt(x)"), &v, &[q("4/9"), Rat::zero()], None, 6).unwrap();
    for k in 0..=6u32 {
        let want = q("2/3")
            .mul(&binom(&q("1/2"), k))
            .mul(&q("9/4").powi(k as i64).unwrap());
        assert_eq!(p.coeff(&[k, 0]), want);
    }
    // x^(2/3) at 8: 8^(2/3) = 4; x^(-3/2) at 4/9
    let c = expand(&e("x^(2/3) + y^(-3/2)"), &v, &[q("8"), q("4/9")], None, 2).unwrap();
    assert_eq!(c.constant_term(), Rat::from(4).add(&q("27/8")));
    assert_eq!(c.coeff(&[1, 0]), q("1/3")); // (2/3) 8^(-1/3)
    assert_eq!(c.coeff(&[0, 1]), q("-3/2").mul(&q("243/32"))); // -3/2 (4/9)^(-5/2) = -3/2 (3/2)^5
                                                               // a linear map: x = 1 + z1 + 2 z2, y = -1 + 3 z1 + 4 z2; x*y/(x + 3) through degree 3
    let lin = vec![vec![q("1"), q("2")], vec![q("3"), q("4")]];
    let got = expand(&e("x*y"), &v, &[q("1"), q("-1")], Some(&lin), 3).unwrap();
    let (z1, z2) = (MPoly::<Rat>::var(&v, 0), MPoly::var(&v, 1));
    let one = MPoly::one(&v);
    let x = &one + &z1 + z2.scale(&q("2"));
    let y = z1.scale(&q("3")) + z2.scale(&q("4")) - one.clone();
    assert_eq!(got, &x * &y);
    // a quotient against its geometric series: 1/(x + 3) = 1/4 sum (-(x-1)/4)^k
    let r = expand(&e("1/(x + 3)"), &v, &[q("1"), q("0")], None, 5).unwrap();
    for k in 0..=5u32 {
        assert_eq!(
            r.coeff(&[k, 0]),
            q("-1/4").powi(k as i64).unwrap().mul(&q("1/4"))
        );
    }
}

#[test]
fn irrational_values_are_refused_over_q_with_the_function_named() {
    let v = Vars::new(&["x"]).unwrap();
    let err = expand(&e("sqrt(x)"), &v, &[q("2")], None, 3).unwrap_err();
    assert!(matches!(err, Error::NotRational(_)));
    let msg = err.to_string();
    assert!(
        msg.starts_with("sqrt(2) is not rational") && msg.contains("--precision dd"),
        "{msg}"
    );
    let msg = expand(&e("exp(x)"), &v, &[q("1/2")], None, 3)
        .unwrap_err()
        .to_string();
    assert!(msg.starts_with("exp(1/2) is not rational"), "{msg}");
    assert!(matches!(
        expand(&e("pi*x"), &v, &[q("1")], None, 1),
        Err(Error::NotRational(_))
    ));
    assert!(matches!(
        expand(&e("x^(1/3)"), &v, &[q("2")], None, 1),
        Err(Error::NotRational(_))
    ));
    // domain errors in every precision
    for src in ["log(x - 1)", "sqrt(-x)", "(x - 2)^(1/2)"] {
        let r = expand(&e(src), &v, &[q("1")], None, 2);
        assert!(matches!(r, Err(Error::Domain(_))), "{src}: {r:?}");
        let r = expand(&e(src), &v, &[1.0f64], None, 2);
        assert!(matches!(r, Err(Error::Domain(_))), "{src}: {r:?}");
    }
    assert!(matches!(
        expand(&e("1/(x - 1)"), &v, &[q("1")], None, 2),
        Err(Error::DivisionByZero(_))
    ));
    assert!(matches!(
        expand(&e("x + a"), &v, &[q("1")], None, 2),
        Err(Error::UnknownVariable(..))
    ));
    assert!(matches!(
        expand(&e("x"), &v, &[q("1"), q("2")], None, 2),
        Err(Error::Arity(2, 1))
    ));
    // a parameter given as a value
    let p = expand_with(&e("a*x"), &v, &[q("1")], None, 1, &|n| {
        (n == "a").then(|| q("3"))
    })
    .unwrap();
    assert_eq!(p.coeff(&[1]), q("3"));
}

/// `|got - want|` over the coefficients of `want` (exact), relative to the largest.
fn max_rel_err<R: Real + Ring>(got: &MPoly<R>, want: &MPoly<Rat>) -> f64 {
    let scale = want
        .terms()
        .map(|(_, c)| R::from_rat(c).abs().to_f64())
        .fold(0.0, f64::max);
    let mut err = 0.0f64;
    for (m, c) in want.terms() {
        err = err.max((got.coeff(&m) - R::from_rat(c)).abs().to_f64());
    }
    // nothing in got that want lacks
    for (m, c) in got.terms() {
        if want.coeff(&m).is_zero() {
            err = err.max(c.abs().to_f64());
        }
    }
    err / scale
}

#[test]
fn floating_expansions_of_transcendental_forms_match_exact_rational_ones() {
    let v = Vars::new(&["x", "y"]).unwrap();
    let pt = [q("1/3"), q("1/5")];
    let exact = expand(&e("(1 + x + y)^3 / (2 - x*y)"), &v, &pt, None, 8).unwrap();
    let src = "exp(3*log(1 + x + y)) / (2 - x*y)";
    let dd = expand(&e(src), &v, &pt.clone().map(|r| DD::from_rat(&r)), None, 8).unwrap();
    let f = expand(&e(src), &v, &pt.clone().map(|r| f64::from_rat(&r)), None, 8).unwrap();
    let (edd, ef) = (max_rel_err(&dd, &exact), max_rel_err(&f, &exact));
    assert!(edd < 1e-30, "dd: {edd:e}");
    assert!(ef < 1e-14, "f64: {ef:e}");
    assert!(edd > 0.0 || ef > 0.0, "the float paths did compute");
    // sqrt(x)^3 against x^(3/2) at a square: exact over Q, DD matches
    let exact = expand(&e("x^(3/2)*y"), &v, &[q("9/4"), q("1")], None, 6).unwrap();
    let dd = expand(
        &e("sqrt(x)^3*y"),
        &v,
        &[DD::from_rat(&q("9/4")), DD::from_f64(1.0)],
        None,
        6,
    )
    .unwrap();
    assert!(max_rel_err(&dd, &exact) < 1e-31);
    // Pythagoras in two forms: sin^2 + cos^2 = 1 and cosh^2 - sinh^2 = 1 at a generic point,
    // through a linear map
    let lin = vec![
        vec![DD::from_f64(0.5), DD::from_f64(-1.5)],
        vec![DD::from_f64(2.0), DD::from_f64(0.25)],
    ];
    let one = MPoly::<Rat>::one(&v);
    let pt = [DD::from_rat(&q("7/10")), DD::from_rat(&q("-3/11"))];
    let t = expand(
        &e("sin(x + y)^2 + cos(x + y)^2 + cosh(x*y)^2 - sinh(x*y)^2"),
        &v,
        &pt,
        Some(&lin),
        8,
    )
    .unwrap();
    assert!(max_rel_err(&t, &one.scale(&q("2"))) < 1e-30);
}

#[test]
fn the_taylor_polynomial_approximates_the_function() {
    // at a small displacement the degree-N polynomial is within O(h^(N+1)) of the value
    let v = Vars::new(&["x", "y"]).unwrap();
    let f = e("exp(-x^2/2)*cos(3*y) + log(2 + x*y)/sqrt(1 + y^2)");
    let pt = [DD::from_rat(&q("3/10")), DD::from_rat(&q("-1/7"))];
    let p = expand(&f, &v, &pt, None, 12).unwrap();
    let h = [DD::from_rat(&q("1/1000")), DD::from_rat(&q("-1/2000"))];
    let at: HashMap<String, DD> = [
        ("x".to_string(), pt[0] + h[0]),
        ("y".to_string(), pt[1] + h[1]),
    ]
    .into();
    let direct = f.eval(&at).unwrap();
    let series = p.eval(&h).unwrap();
    // 12th-order remainder ~ (3e-3)^13 ~ 1e-33
    assert!(
        (direct - series).abs().to_f64() < 1e-30,
        "{}",
        (direct - series).to_sci()
    );
}

/// The planar L4 Hamiltonian, mass ratio `mu`, in the rotating frame.
const PLANAR: &str = "(px^2 + py^2)/2 + y*px - x*py - (1 - mu)/sqrt((x + mu)^2 + y^2) - mu/sqrt((x - 1 + mu)^2 + y^2)";

#[test]
fn l4_is_an_equilibrium_with_szebehely_hessian() {
    let v = Vars::new(&["x", "y", "px", "py"]).unwrap();
    let mu = DD::from_rat(&q("1/100"));
    let s3 = DD::from_f64(3.0).sqrt();
    let half = DD::from_rat(&q("1/2"));
    let pt = [half - mu, s3 * half, -(s3 * half), half - mu];
    let h = expand_with(&e(PLANAR), &v, &pt, None, 2, &|n| (n == "mu").then_some(mu)).unwrap();
    for i in 0..4 {
        let mut m = [0u32; 4];
        m[i] = 1;
        assert!(
            h.coeff(&m).abs().to_f64() < 1e-30,
            "dH/d{} = {}",
            v.names()[i],
            h.coeff(&m).to_sci()
        );
    }
    // Hessian: H = |p|^2/2 + y px - x py - Omega + (x^2 + y^2)/2 with the effective potential
    // Omega of Szebehely: Omega_xx = 3/4, Omega_yy = 9/4, Omega_xy = 3 sqrt(3)/4 (1 - 2 mu)
    let one = DD::from_f64(1.0);
    let oxy = DD::from_f64(3.0) * s3 / DD::from_f64(4.0) * (one - DD::from_f64(2.0) * mu);
    let mut want = [[DD::from_f64(0.0); 4]; 4];
    want[0][0] = one - DD::from_rat(&q("3/4"));
    want[1][1] = one - DD::from_rat(&q("9/4"));
    want[0][1] = -oxy;
    want[1][0] = -oxy;
    want[2][2] = one;
    want[3][3] = one;
    want[1][2] = one;
    want[2][1] = one;
    want[0][3] = -one;
    want[3][0] = -one;
    for i in 0..4 {
        for j in 0..4 {
            let mut m = [0u32; 4];
            m[i] += 1;
            m[j] += 1;
            // the coefficient of z_i z_j is H_ij (i != j) or H_ii / 2
            let c = h.coeff(&m);
            let hij = if i == j { c * DD::from_f64(2.0) } else { c };
            assert!(
                (hij - want[i][j]).abs().to_f64() < 1e-30,
                "H_{i}{j} = {} want {}",
                hij.to_sci(),
                want[i][j].to_sci()
            );
        }
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore)]
fn spatial_l4_to_degree_12_in_six_variables() {
    let v6 = Vars::new(&["x", "y", "z", "px", "py", "pz"]).unwrap();
    let v4 = Vars::new(&["x", "y", "px", "py"]).unwrap();
    let spatial = "(px^2 + py^2 + pz^2)/2 + y*px - x*py - (1 - mu)/sqrt((x + mu)^2 + y^2 + z^2) - mu/sqrt((x - 1 + mu)^2 + y^2 + z^2)";
    let mu = DD::from_rat(&q("1/100"));
    let s3 = DD::from_f64(3.0).sqrt();
    let half = DD::from_rat(&q("1/2"));
    let zero = DD::from_f64(0.0);
    let pt6 = [half - mu, s3 * half, zero, -(s3 * half), half - mu, zero];
    let pt4 = [half - mu, s3 * half, -(s3 * half), half - mu];
    let at = |n: &str| (n == "mu").then_some(mu);
    let t = std::time::Instant::now();
    let h6 = expand_with(&e(spatial), &v6, &pt6, None, 12, &at).unwrap();
    let secs = t.elapsed().as_secs_f64();
    eprintln!(
        "spatial L4, 6 variables, degree 12, dd: {} terms in {secs:.2} s",
        h6.len()
    );
    assert!(secs < 60.0);
    // the terms without z and pz are the planar expansion, computed on its own
    let h4 = expand_with(&e(PLANAR), &v4, &pt4, None, 12, &at).unwrap();
    let mut n = 0;
    for (m, c) in h6.terms() {
        if m[2] == 0 && m[5] == 0 {
            let c4 = h4.coeff(&[m[0], m[1], m[3], m[4]]);
            assert!(
                (*c - c4).abs().to_f64() < 1e-28 * c4.abs().to_f64().max(1.0),
                "{m:?}"
            );
            n += 1;
        } else {
            // symmetric under z -> -z: odd powers of z vanish
            assert!(m[2].is_multiple_of(2) || c.abs().to_f64() < 1e-28, "{m:?}");
        }
    }
    assert_eq!(n, h4.len());

    // the same through a dense linear map, as normal-form coordinates bring: every
    // monomial of degree <= 12 in 6 variables appears
    let lin: Vec<Vec<DD>> = (0..6)
        .map(|i| {
            (0..6)
                .map(|j| DD::from_rat(&q(&format!("{}/{}", (i * 7 + j * 3) % 5 + 1, j + 2))))
                .collect()
        })
        .collect();
    let t = std::time::Instant::now();
    let hl = expand_with(&e(spatial), &v6, &pt6, Some(&lin), 12, &at).unwrap();
    let secs = t.elapsed().as_secs_f64();
    eprintln!(
        "spatial L4 through a dense linear map, degree 12, dd: {} terms in {secs:.2} s",
        hl.len()
    );
    assert_eq!(hl.len(), 18564);
    assert!(secs < 120.0);
    // against direct evaluation at a small displacement: the remainder is O(|L z|^13)
    let z: Vec<DD> = (0..6)
        .map(|k| DD::from_rat(&q(&format!("{}/100000", k + 1))))
        .collect();
    let names = ["x", "y", "z", "px", "py", "pz"];
    let mut env: HashMap<String, DD> = HashMap::new();
    for i in 0..6 {
        let xi = (0..6).fold(pt6[i], |acc, j| acc + lin[i][j] * z[j]);
        env.insert(names[i].to_string(), xi);
    }
    env.insert("mu".into(), mu);
    let direct = e(spatial).eval(&env).unwrap();
    let series = hl.eval(&z).unwrap();
    assert!(
        (direct - series).abs().to_f64() < 1e-30,
        "{}",
        (direct - series).to_sci()
    );
}

#[test]
fn shared_definitions_are_expanded_once_and_agree() {
    let v = Vars::new(&["x", "y"]).unwrap();
    let defs: HashMap<String, Expr> = [("r".to_string(), e("sqrt(x^2 + y^2)"))].into();
    let f = e("1/r + r^2 + log(r)").substitute(&defs).unwrap();
    let g = e("1/sqrt(x^2 + y^2) + (x^2 + y^2) + log(sqrt(x^2+y^2))");
    let pt = [DD::from_rat(&q("3/5")), DD::from_rat(&q("4/5"))];
    let a = expand(&f, &v, &pt, None, 6).unwrap();
    let b = expand(&g, &v, &pt, None, 6).unwrap();
    let d = (&a - &b)
        .coeffs()
        .iter()
        .map(|c| c.abs().to_f64())
        .fold(0.0, f64::max);
    assert!(d < 1e-28, "{d:e}");
    let _ = Arc::new(());
}
