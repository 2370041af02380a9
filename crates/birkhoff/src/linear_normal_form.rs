//! The linear normal form of a quadratic Hamiltonian at an elliptic equilibrium: a
//! symplectic `T` with `z = T Z` that brings `H2 = z^T S z / 2` to
//! `sum_j omega_j (Q_j^2 + P_j^2) / 2`.
//!
//! Coordinates are `z = (q1, p1, q2, p2, ...)` (pairs interleaved, as everywhere in kamnf),
//! `dz/dt = A z` with `A = J S`, `J = diag([[0, 1], [-1, 0]], ...)`. The construction is
//! Williamson's theorem for the definite-on-eigenspaces case (Arnold, *Mathematical Methods of
//! Classical Mechanics*, appendix 6; Meyer, Hall & Offin, *Introduction to Hamiltonian
//! Dynamical Systems*, 2nd ed., sections 4.5-4.6): for a simple eigenvalue `i w` of `A` with
//! eigenvector `x = a + i b`, `A a = -w b`, `A b = w a`; the sign of `a^T J b`
//! (`x^H J x = 2 i a^T J b`) is the Krein sign, and
//!
//! - `a^T J b > 0`: `omega = +w`, columns `(t_Q, t_P) = (a, b) / sqrt(a^T J b)`;
//! - `a^T J b < 0`: `omega = -w`, columns `(t_Q, t_P) = (b, a) / sqrt(-a^T J b)`.
//!
//! Then `A t_Q = -omega t_P`, `A t_P = omega t_Q`, `t_Q^T J t_P = 1`: exactly Hamilton's
//! equations of `omega (Q^2 + P^2) / 2`. Eigenplanes of distinct frequencies are
//! symplectically orthogonal, so `T` is symplectic.
//!
//! Two routes:
//! - **float** ([`linear_normal_form`], [`linear_normal_form_in`]): eigenvalues from the real
//!   Schur form (nalgebra, f64), each eigenplane from the SVD null space of `A^2 + w^2 I`,
//!   then a Newton refinement of every eigenpair and a symplectic Gram-Schmidt, both generic
//!   over the working type [`Real`] (f64 now, double-double later), and residuals with an
//!   a posteriori bound on the frequencies ([`LinearNormalForm::frequency_error`]);
//! - **exact** ([`linear_normal_form_exact`]): over Q when the characteristic polynomial is
//!   `prod_j (lambda^2 + w_j^2)` with rational `w_j`; `T` is rational and each pair is
//!   symplectic up to a rational multiplier (see [`ExactLinearNormalForm`]).
//!
//! When `S` does not couple different pairs, the problem's order is kept and each pair is
//! brought to normal form by its own 2x2 map (a scaling when the block is diagonal): "when
//! the quadratic part is already diagonal, action `I_j` belongs to the problem's j-th pair".
//! Otherwise the pairs are ordered by decreasing `w_j`.

#![allow(clippy::needless_range_loop)] // (i, j) index matrices throughout

use kamnf_poly::Real;
use kamnf_poly::Signed;
use kamnf_poly::{Field, Int, Rat, Ring, UPoly};
use num_complex::Complex;
use std::fmt::Debug;

/// Relative tolerance of the f64 spectral decisions: an eigenvalue with `|lambda|` below
/// `SPECTRAL_TOLERANCE * |A|_F` is zero, one with `|Re lambda|` above it is off the imaginary
/// axis, and two frequencies closer than `SPECTRAL_TOLERANCE * max w` are repeated. It is
/// well above `sqrt(eps) ~ 1.5e-8`, the f64 error of eigenvalues at a Krein collision or a
/// zero Jordan block, so those are reported as such rather than as spurious separations.
pub const SPECTRAL_TOLERANCE: f64 = 1e-6;

/// Everything that stops the linear normal form.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum LinearNormalFormError {
    /// Not a `2n x 2n` matrix with `n >= 1` and finite entries.
    #[error("the Hessian must be a 2n x 2n matrix (n >= 1) of finite numbers: {0}")]
    Shape(String),
    /// `S[row][col] != S[col][row]`.
    #[error("the Hessian is not symmetric: S[{row}][{col}] - S[{col}][{row}] = {difference}")]
    NotSymmetric {
        row: usize,
        col: usize,
        difference: String,
    },
    /// `A = J S` has the eigenvalue 0: a degenerate equilibrium.
    #[error("J S has a zero eigenvalue: the equilibrium is degenerate (not a non-degenerate elliptic point)")]
    ZeroEigenvalue,
    /// An eigenvalue off the imaginary axis: the equilibrium is not (linearly) elliptic.
    #[error("not elliptic: J S has eigenvalues off the imaginary axis; eigenvalues: {}", .eigenvalues.join(", "))]
    NotElliptic { eigenvalues: Vec<String> },
    /// Two frequencies coincide (within [`SPECTRAL_TOLERANCE`] in floating point).
    #[error("repeated frequency w = {frequency}{}: the eigenplanes cannot be separated", match .opposite_krein {
        Some(true) => " with opposite Krein signs (a 1:1 Krein collision, the edge of linear stability)",
        Some(false) => " with equal Krein signs",
        None => "",
    })]
    RepeatedFrequencies {
        frequency: String,
        /// Whether the two oscillators have opposite Krein signs, when known.
        opposite_krein: Option<bool>,
    },
    /// The exact route does not apply (frequencies not rational): use the float route.
    #[error("not exact: {0}")]
    NotExact(String),
    /// A numerical step did not converge or a check of the result failed.
    #[error("linear normal form: {0}")]
    Numerical(String),
}

type Error = LinearNormalFormError;

/// How far the computed `T` is from its defining identities, in the working type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Residuals<R> {
    /// `max |T^t J T - J|`.
    pub symplectic: R,
    /// `max |T^t S T - D|`, `D = diag(omega_1, omega_1, omega_2, omega_2, ...)`.
    pub diagonal: R,
}

/// A floating-point linear normal form.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearNormalForm<R> {
    /// `2n x 2n`, row-major; its columns are the new coordinates: `z = T Z`.
    pub t: Vec<Vec<R>>,
    /// Signed frequencies `s_j w_j`, `w_j > 0`: `H2 = sum_j omega_j (Q_j^2 + P_j^2) / 2`.
    pub omega: Vec<R>,
    /// Krein signs `s_j` (the sign of `H2` on the j-th eigenplane).
    pub krein: Vec<i8>,
    pub residuals: Residuals<R>,
    /// A bound on `| |omega_j| - w_j |` for the exact frequencies `w_j` of the given `S`
    /// (in the working type), from the residuals by Bauer-Fike (see [`frequency_bound`]).
    pub frequency_error: f64,
    /// True when `S` did not couple the pairs and their order was kept.
    pub problem_order: bool,
}

impl<R: Real> LinearNormalForm<R> {
    /// Correct decimal digits of each `omega_j`, `-log10(frequency_error / |omega_j|)`,
    /// capped at the working precision.
    pub fn digits(&self) -> Vec<f64> {
        let cap = -R::UNIT_ROUNDOFF.log10();
        self.omega
            .iter()
            .map(|w| {
                let rel = self.frequency_error / w.to_f64().abs();
                if rel > 0.0 {
                    (-rel.log10()).clamp(0.0, cap)
                } else {
                    cap
                }
            })
            .collect()
    }
}

/// An exact (rational) linear normal form.
///
/// `T^t J T = diag(c_1 J, ..., c_n J)` and `T^t S T = diag(omega_j c_j I_2)` with the
/// rational multipliers `c_j > 0` of [`Self::multipliers`] (`c_j = 1` when the search found a
/// rational square, then the pair is exactly symplectic). In `Z = T^{-1} z`:
///
/// - the Poisson bracket is `{Q_j, P_j} = 1 / c_j` (from `T^{-1} J T^{-t} = diag(J / c_j)`);
/// - the true action is `I_j = c_j (Q_j^2 + P_j^2) / 2`, and `H2 = sum_j omega_j I_j`;
/// - canonical coordinates would be `sqrt(c_j) (Q_j, P_j)`, irrational in general, so the
///   engine keeps `(Q, P)` and runs the Lie series with the weighted bracket
///   `{F, G} = sum_j (1/c_j) (dF/dQ_j dG/dP_j - dF/dP_j dG/dQ_j)`, and writes the normal form in
///   `I_j = c_j (Q_j^2 + P_j^2) / 2`; every step stays in Q.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExactLinearNormalForm {
    /// `2n x 2n`, row-major; columns are the new coordinates: `z = T Z`.
    pub t: Vec<Vec<Rat>>,
    /// Signed rational frequencies.
    pub omega: Vec<Rat>,
    pub krein: Vec<i8>,
    /// `c_j > 0` with `T^t J T = diag(c_j J)`.
    pub multipliers: Vec<Rat>,
    /// True when `S` did not couple the pairs and their order was kept.
    pub problem_order: bool,
}

// ---------------------------------------------------------------------------------------
// Shared helpers

fn check_shape(rows: usize, row_len: impl Fn(usize) -> usize) -> Result<usize, Error> {
    if rows == 0 || !rows.is_multiple_of(2) {
        return Err(Error::Shape(format!("{rows} rows")));
    }
    for i in 0..rows {
        if row_len(i) != rows {
            return Err(Error::Shape(format!(
                "row {i} has {} entries, expected {rows}",
                row_len(i)
            )));
        }
    }
    Ok(rows / 2)
}

/// Whether `S` couples no two different pairs (every entry outside the 2x2 diagonal blocks
/// is zero).
fn pairs_decoupled(m: usize, is_zero: impl Fn(usize, usize) -> bool) -> bool {
    (0..m).all(|i| (0..m).all(|j| i / 2 == j / 2 || is_zero(i, j)))
}

// ---------------------------------------------------------------------------------------
// Float route

/// The float route in f64. See [`linear_normal_form_in`].
///
/// ```
/// use kamnf_birkhoff::linear_normal_form::linear_normal_form;
/// // H2 = (p1^2 + p2^2)/2 + q1^2 + q1 q2 + q2^2, z = (q1, p1, q2, p2): w^2 = 3 and 1
/// let s = vec![
///     vec![2.0, 0.0, 1.0, 0.0],
///     vec![0.0, 1.0, 0.0, 0.0],
///     vec![1.0, 0.0, 2.0, 0.0],
///     vec![0.0, 0.0, 0.0, 1.0],
/// ];
/// let f = linear_normal_form(&s).unwrap();
/// assert!((f.omega[0] - 3f64.sqrt()).abs() < 1e-14 && (f.omega[1] - 1.0).abs() < 1e-14);
/// assert_eq!(f.krein, [1, 1]);
/// assert!(f.digits().iter().all(|d| *d > 12.0));
/// ```
pub fn linear_normal_form(s: &[Vec<f64>]) -> Result<LinearNormalForm<f64>, Error> {
    linear_normal_form_in(s)
}

/// The float route in the working type `R`: validation, the f64 seed (eigenvalues and
/// eigenplanes), the refinement in `R`, residuals and the frequency bound in `R`.
///
/// `S` is symmetrised after a check that its asymmetry is rounding noise
/// (`|S_ij - S_ji| <= 8 eps max|S|`).
pub fn linear_normal_form_in<R: Real>(s: &[Vec<R>]) -> Result<LinearNormalForm<R>, Error> {
    let n = check_shape(s.len(), |i| s[i].len())?;
    let m = 2 * n;
    let mut smax = 0.0f64;
    for row in s {
        for x in row {
            let v = x.to_f64();
            if !v.is_finite() {
                return Err(Error::Shape(format!("entry {v} is not finite")));
            }
            smax = smax.max(v.abs());
        }
    }
    let tol = 8.0 * R::UNIT_ROUNDOFF * smax;
    let half = R::from_f64(0.5);
    let mut sym = s.to_vec();
    for i in 0..m {
        for j in 0..i {
            let d = s[i][j] - s[j][i];
            if d.abs().to_f64() > tol {
                return Err(Error::NotSymmetric {
                    row: i,
                    col: j,
                    difference: format!("{:e}", d.to_f64()),
                });
            }
            let avg = (s[i][j] + s[j][i]) * half;
            sym[i][j] = avg;
            sym[j][i] = avg;
        }
    }
    let (t, omega, problem_order) = if pairs_decoupled(m, |i, j| {
        sym[i][j].to_f64() == 0.0 && sym[i][j] == R::zero()
    }) {
        let (t, omega) = decoupled_pairs(&sym, n)?;
        (t, omega, true)
    } else {
        let seeds = seed_f64(&sym)?;
        let (t, omega) = refine(&sym, &seeds)?;
        (t, omega, false)
    };
    let residuals = residuals(&sym, &t, &omega);
    let frequency_error = frequency_bound(&sym, &t, &omega, &residuals);
    let krein = omega
        .iter()
        .map(|w| if *w > R::zero() { 1 } else { -1 })
        .collect();
    Ok(LinearNormalForm {
        t,
        omega,
        krein,
        residuals,
        frequency_error,
        problem_order,
    })
}

/// Each 2x2 block `[[a, c], [c, b]]` on its own: `w = sqrt(ab - c^2)`, `omega = sign(a) w`,
/// `q = lambda Q - (c / (a lambda)) P`, `p = P / lambda` with `lambda^2 = w / |a|` (a shear,
/// completing the square in `q`, then a scaling; `det = 1`).
fn decoupled_pairs<R: Real>(s: &[Vec<R>], n: usize) -> Result<(Vec<Vec<R>>, Vec<R>), Error> {
    let m = 2 * n;
    let mut t = vec![vec![R::zero(); m]; m];
    let mut omega = Vec::with_capacity(n);
    for j in 0..n {
        let (a, c, b) = (
            s[2 * j][2 * j],
            s[2 * j][2 * j + 1],
            s[2 * j + 1][2 * j + 1],
        );
        let det = a * b - c * c;
        let scale = (a * b).abs().to_f64() + (c * c).to_f64();
        if det.abs().to_f64() <= 8.0 * R::UNIT_ROUNDOFF * scale {
            return Err(Error::ZeroEigenvalue);
        }
        if det < R::zero() {
            let r = (-det).sqrt().to_f64();
            return Err(Error::NotElliptic {
                eigenvalues: vec![format!("{:+e}", r), format!("{:+e}", -r)],
            });
        }
        let w = det.sqrt();
        let lambda = (w / a.abs()).sqrt();
        t[2 * j][2 * j] = lambda;
        t[2 * j][2 * j + 1] = -(c / (a * lambda));
        t[2 * j + 1][2 * j + 1] = R::one() / lambda;
        omega.push(if a > R::zero() { w } else { -w });
    }
    Ok((t, omega))
}

/// `A = J S`: row `2i` of `A` is row `2i+1` of `S`, row `2i+1` is minus row `2i`.
fn j_times<T: Clone>(s: &[Vec<T>], neg: impl Fn(&T) -> T) -> Vec<Vec<T>> {
    (0..s.len())
        .map(|i| {
            if i % 2 == 0 {
                s[i + 1].clone()
            } else {
                s[i - 1].iter().map(&neg).collect()
            }
        })
        .collect()
}

/// An f64 seed for one eigenvalue `i w`: `w > 0` and an approximate eigenvector `x`
/// (real and imaginary parts).
#[derive(Clone, Debug)]
struct Seed {
    w: f64,
    re: Vec<f64>,
    im: Vec<f64>,
}

fn fmt_eig(z: &nalgebra::Complex<f64>) -> String {
    format!("{:.9e}{:+.9e}i", z.re, z.im)
}

/// Eigenvalues from the real Schur form, the elliptic/zero/repeated decisions, and for each
/// `w` (decreasing) an eigenvector of `i w` from the null space of `A^2 + w^2 I`:
/// `u` its smallest right singular vector, `v = A u / w`, `x = u - i v`.
fn seed_f64<R: Real>(s: &[Vec<R>]) -> Result<Vec<Seed>, Error> {
    use nalgebra::DMatrix;
    let m = s.len();
    let n = m / 2;
    let sf = DMatrix::from_fn(m, m, |i, j| s[i][j].to_f64());
    let a = DMatrix::from_fn(m, m, |i, j| {
        if i % 2 == 0 {
            sf[(i + 1, j)]
        } else {
            -sf[(i - 1, j)]
        }
    });
    let norm = a.norm();
    if norm == 0.0 {
        return Err(Error::ZeroEigenvalue);
    }
    let schur = nalgebra::Schur::try_new(a.clone(), f64::EPSILON, 100 * m * m)
        .ok_or_else(|| Error::Numerical("the Schur decomposition did not converge".into()))?;
    let eig: Vec<_> = schur.complex_eigenvalues().iter().copied().collect();
    let tol = SPECTRAL_TOLERANCE * norm;
    if eig.iter().any(|z| z.norm() <= tol) {
        return Err(Error::ZeroEigenvalue);
    }
    if eig.iter().any(|z| z.re.abs() > tol) {
        return Err(Error::NotElliptic {
            eigenvalues: eig.iter().map(fmt_eig).collect(),
        });
    }
    let mut ws: Vec<f64> = eig.iter().filter(|z| z.im > 0.0).map(|z| z.im).collect();
    ws.sort_by(|x, y| y.total_cmp(x));
    if ws.len() != n {
        return Err(Error::Numerical(format!(
            "{} eigenvalues in the upper half plane, expected {n}: {}",
            ws.len(),
            eig.iter().map(fmt_eig).collect::<Vec<_>>().join(", ")
        )));
    }
    let a2 = &a * &a;
    // The k right singular vectors of (A^2 + w^2 I)^power with the smallest singular values:
    // power 1 gives the eigenplane of w, power 2 the invariant subspace of a cluster of two
    // (also when the collision is not semisimple: there A^2 + w^2 I is nilpotent, not zero).
    let null_space = |w: f64, k: usize, power: u32| -> Result<Vec<Vec<f64>>, Error> {
        let mut mat = &a2 + DMatrix::identity(m, m) * (w * w);
        if power == 2 {
            mat = &mat * &mat;
        }
        let svd = nalgebra::linalg::SVD::try_new(mat, false, true, f64::EPSILON, 100 * m * m)
            .ok_or_else(|| Error::Numerical("the SVD did not converge".into()))?;
        let vt = svd
            .v_t
            .ok_or_else(|| Error::Numerical("the SVD gave no right vectors".into()))?;
        let mut idx: Vec<usize> = (0..m).collect();
        idx.sort_by(|&x, &y| svd.singular_values[x].total_cmp(&svd.singular_values[y]));
        Ok(idx[..k]
            .iter()
            .map(|&r| (0..m).map(|c| vt[(r, c)]).collect())
            .collect())
    };
    let wmax = ws[0];
    for k in 1..n {
        if ws[k - 1] - ws[k] <= SPECTRAL_TOLERANCE * wmax {
            // The Krein signs of the two: the signature of S on their 4-dimensional invariant
            // subspace (definite iff the signs agree).
            let w = 0.5 * (ws[k - 1] + ws[k]);
            let opposite = null_space(w, 4.min(m), 2).ok().and_then(|vs| {
                let k4 = vs.len();
                let g = DMatrix::from_fn(k4, k4, |i, j| {
                    let sv: Vec<f64> = (0..m)
                        .map(|r| (0..m).map(|c| sf[(r, c)] * vs[j][c]).sum())
                        .collect();
                    (0..m).map(|r| vs[i][r] * sv[r]).sum::<f64>()
                });
                let e = nalgebra::SymmetricEigen::try_new(g, f64::EPSILON, 100 * m * m)?;
                let pos = e.eigenvalues.iter().any(|x| *x > 0.0);
                let neg = e.eigenvalues.iter().any(|x| *x < 0.0);
                Some(pos && neg)
            });
            return Err(Error::RepeatedFrequencies {
                frequency: format!("{w:.9e}"),
                opposite_krein: opposite,
            });
        }
    }
    ws.iter()
        .map(|&w| {
            let u = null_space(w, 1, 1)?.remove(0);
            let au: Vec<f64> = (0..m)
                .map(|r| (0..m).map(|c| a[(r, c)] * u[c]).sum::<f64>())
                .collect();
            let im = au.iter().map(|x| -x / w).collect();
            Ok(Seed { w, re: u, im })
        })
        .collect()
}

/// `a / b` by the textbook formula (`b != 0` is the caller's pivot test). The Newton step's
/// complex numbers are num-complex's over the working precision, with [`Ring`]'s operations.
fn quot<R: Real>(a: Complex<R>, b: Complex<R>) -> Complex<R> {
    let d = b.re * b.re + b.im * b.im;
    Complex::new(
        (a.re * b.re + a.im * b.im) / d,
        (a.im * b.re - a.re * b.im) / d,
    )
}

/// `|re| + |im|`: a norm good enough for pivoting and stopping tests, without sqrt.
fn l1<R: Real>(z: Complex<R>) -> f64 {
    z.re.abs().to_f64() + z.im.abs().to_f64()
}

/// A real number as a complex one.
fn real<R: Real>(re: R) -> Complex<R> {
    Complex::new(re, R::zero())
}

/// Solves `B d = r` by Gaussian elimination with partial pivoting; `None` if singular.
fn solve_cx<R: Real>(
    mut b: Vec<Vec<Complex<R>>>,
    mut r: Vec<Complex<R>>,
) -> Option<Vec<Complex<R>>> {
    let m = r.len();
    for col in 0..m {
        let p = (col..m).max_by(|&x, &y| l1(b[x][col]).total_cmp(&l1(b[y][col])))?;
        if l1(b[p][col]) == 0.0 {
            return None;
        }
        b.swap(col, p);
        r.swap(col, p);
        for row in col + 1..m {
            let f = quot(b[row][col], b[col][col]);
            if l1(f) == 0.0 {
                continue;
            }
            for k in col..m {
                let t = b[col][k];
                b[row][k] = b[row][k].sub(&f.mul(&t));
            }
            let t = r[col];
            r[row] = r[row].sub(&f.mul(&t));
        }
    }
    let mut d = vec![<Complex<R> as Ring>::zero(); m];
    for row in (0..m).rev() {
        let mut acc = r[row];
        for k in row + 1..m {
            acc = acc.sub(&b[row][k].mul(&d[k]));
        }
        d[row] = quot(acc, b[row][row]);
    }
    Some(d)
}

/// Newton's method on the eigenpair `(lambda, x)` of `A` with `x_k = 1` fixed (`k` the
/// largest component of the seed): the correction solves
/// `(A - lambda I) dx - dlambda x = -(A x - lambda x)`, `dx_k = 0`, i.e. column `k` of
/// `A - lambda I` replaced by `-x` (Wilkinson, *The Algebraic Eigenvalue Problem*, ch. 9;
/// Dongarra, Moler & Wilkinson, SIAM J. Numer. Anal. 20 (1983) 23-45). Quadratic
/// convergence: one or two steps from an f64 seed reach double-double accuracy.
fn newton_eigenpair<R: Real>(a: &[Vec<R>], seed: &Seed) -> Result<(R, Vec<Complex<R>>), Error> {
    let m = a.len();
    let k = (0..m)
        .max_by(|&x, &y| {
            (seed.re[x].abs() + seed.im[x].abs()).total_cmp(&(seed.re[y].abs() + seed.im[y].abs()))
        })
        .unwrap_or(0);
    let xk = Complex::new(R::from_f64(seed.re[k]), R::from_f64(seed.im[k]));
    let mut x: Vec<Complex<R>> = (0..m)
        .map(|i| {
            quot(
                Complex::new(R::from_f64(seed.re[i]), R::from_f64(seed.im[i])),
                xk,
            )
        })
        .collect();
    x[k] = real(R::one());
    let mut lambda = Complex::new(R::zero(), R::from_f64(seed.w));
    let anorm: f64 = a
        .iter()
        .flatten()
        .map(|v| v.abs().to_f64())
        .fold(0.0, f64::max);
    let eps = R::UNIT_ROUNDOFF;
    let mut last = f64::INFINITY;
    for _ in 0..20 {
        let xmax = x.iter().map(|&v| l1(v)).fold(0.0, f64::max);
        let r: Vec<Complex<R>> = (0..m)
            .map(|i| {
                let mut acc = lambda.mul(&x[i]).neg();
                for j in 0..m {
                    acc = acc.add(&real(a[i][j]).mul(&x[j]));
                }
                acc.neg()
            })
            .collect();
        let res = r.iter().map(|&v| l1(v)).fold(0.0, f64::max);
        if res <= 4.0 * (m as f64) * eps * anorm * xmax {
            return Ok((lambda.im, x));
        }
        if res >= last {
            // Stagnation at the rounding level of this working type.
            if res <= 1e3 * (m as f64) * eps * anorm * xmax {
                return Ok((lambda.im, x));
            }
            break;
        }
        last = res;
        let b: Vec<Vec<Complex<R>>> = (0..m)
            .map(|i| {
                (0..m)
                    .map(|j| {
                        if j == k {
                            x[i].neg()
                        } else if i == j {
                            real(a[i][j]).sub(&lambda)
                        } else {
                            real(a[i][j])
                        }
                    })
                    .collect()
            })
            .collect();
        let d = solve_cx(b, r).ok_or_else(|| {
            Error::Numerical("singular Newton system: the eigenvalue is not simple".into())
        })?;
        for i in 0..m {
            if i == k {
                lambda = lambda.add(&d[i]);
            } else {
                x[i] = x[i].add(&d[i]);
            }
        }
    }
    Err(Error::Numerical(format!(
        "Newton's method on the eigenvalue near {}i did not converge",
        seed.w
    )))
}

fn sympl<R: Real>(x: &[R], y: &[R]) -> R {
    // x^T J y = sum_i x_{2i} y_{2i+1} - x_{2i+1} y_{2i}
    let mut acc = R::zero();
    for i in (0..x.len()).step_by(2) {
        acc = acc + x[i] * y[i + 1] - x[i + 1] * y[i];
    }
    acc
}

/// The refinement in the working type: Newton on every eigenpair, the Krein sign and the
/// pair `(t_Q, t_P)` from `a^T J b` (module docs), then a symplectic Gram-Schmidt across
/// pairs (`x -= omega(x, P_i) Q_i - omega(x, Q_i) P_i` for earlier pairs `i`, then
/// `omega(Q_j, P_j) = 1` by scaling). Returns `T` (row-major) and the signed frequencies.
fn refine<R: Real>(s: &[Vec<R>], seeds: &[Seed]) -> Result<(Vec<Vec<R>>, Vec<R>), Error> {
    let m = s.len();
    let a = j_times(s, |v: &R| -*v);
    let mut cols: Vec<(Vec<R>, Vec<R>)> = Vec::new();
    let mut omega = Vec::new();
    for seed in seeds {
        let (w, x) = newton_eigenpair(&a, seed)?;
        let re: Vec<R> = x.iter().map(|v| v.re).collect();
        let im: Vec<R> = x.iter().map(|v| v.im).collect();
        let k = sympl(&re, &im);
        let (mut tq, mut tp, om) = if k > R::zero() {
            (re, im, w)
        } else {
            (im, re, -w)
        };
        for (qi, pi) in &cols {
            for v in [&mut tq, &mut tp] {
                let (cp, cq) = (sympl(v, pi), sympl(v, qi));
                for r in 0..m {
                    v[r] = v[r] - cp * qi[r] + cq * pi[r];
                }
            }
        }
        let g = sympl(&tq, &tp);
        if g.to_f64() <= 0.0 || !g.to_f64().is_finite() {
            return Err(Error::Numerical(format!(
                "the eigenplane of w = {} is not symplectic",
                seed.w
            )));
        }
        let sc = R::one() / g.sqrt();
        for v in [&mut tq, &mut tp] {
            for e in v.iter_mut() {
                *e *= sc;
            }
        }
        cols.push((tq, tp));
        omega.push(om);
    }
    let mut t = vec![vec![R::zero(); m]; m];
    for (j, (q, p)) in cols.iter().enumerate() {
        for r in 0..m {
            t[r][2 * j] = q[r];
            t[r][2 * j + 1] = p[r];
        }
    }
    Ok((t, omega))
}

fn transpose_times<R: Real>(t: &[Vec<R>], mt: &[Vec<R>]) -> Vec<Vec<R>> {
    // T^t (M T), with mt = M T
    let m = t.len();
    (0..m)
        .map(|i| {
            (0..m)
                .map(|j| (0..m).fold(R::zero(), |acc, r| acc + t[r][i] * mt[r][j]))
                .collect()
        })
        .collect()
}

fn mat_mul<R: Real>(a: &[Vec<R>], b: &[Vec<R>]) -> Vec<Vec<R>> {
    let m = a.len();
    (0..m)
        .map(|i| {
            (0..m)
                .map(|j| (0..m).fold(R::zero(), |acc, r| acc + a[i][r] * b[r][j]))
                .collect()
        })
        .collect()
}

/// `max |T^t J T - J|` and `max |T^t S T - D|`, in the working type.
pub fn residuals<R: Real>(s: &[Vec<R>], t: &[Vec<R>], omega: &[R]) -> Residuals<R> {
    let m = t.len();
    let jt = j_times(t, |v: &R| -*v);
    let g = transpose_times(t, &jt);
    let k = transpose_times(t, &mat_mul(s, t));
    let mut rs = R::zero();
    let mut rd = R::zero();
    for i in 0..m {
        for j in 0..m {
            let jij = if i / 2 != j / 2 {
                0
            } else if i % 2 == 0 && j == i + 1 {
                1
            } else if i % 2 == 1 && j + 1 == i {
                -1
            } else {
                0
            };
            let e = (g[i][j] - R::from_i64(jij)).abs();
            if e > rs {
                rs = e;
            }
            let d = if i == j { omega[i / 2] } else { R::zero() };
            let e = (k[i][j] - d).abs();
            if e > rd {
                rd = e;
            }
        }
    }
    Residuals {
        symplectic: rs,
        diagonal: rd,
    }
}

/// A bound on `| |omega_j| - w_j |` from the residuals.
///
/// With `G = T^t J T = J + E_s`, `K = T^t S T = D + E_d`: `T^{-1} A T = -G^{-1} K =
/// (J + F)(D + E_d)` with `|F|_2 <= e_s / (1 - e_s)` (Neumann series, `|J^{-1}|_2 = 1`), so
/// `T^{-1} A T = J D + E` with `|E|_2 <= e_d + e_s/(1 - e_s) (max|omega| + e_d)`. `J D` is
/// normal with eigenvalues `±i omega_j`, so by Bauer-Fike (Golub & Van Loan, *Matrix
/// Computations*, 4th ed., thm 7.2.2) every eigenvalue of `A` is within `|E|_2` of one of
/// them; the 2-norms are bounded by `2n` times the max-entry residuals, and a term
/// `(2n)^2 (2n + 2) eps max|T|^2 (max|S| + 1)` covers the rounding in evaluating them. When
/// the disks are disjoint each holds exactly one eigenvalue. Infinite if `e_s >= 1/2`.
pub fn frequency_bound<R: Real>(
    s: &[Vec<R>],
    t: &[Vec<R>],
    omega: &[R],
    res: &Residuals<R>,
) -> f64 {
    let m = t.len() as f64;
    let tmax = t
        .iter()
        .flatten()
        .map(|v| v.abs().to_f64())
        .fold(0.0, f64::max);
    let smax = s
        .iter()
        .flatten()
        .map(|v| v.abs().to_f64())
        .fold(0.0, f64::max);
    let wmax = omega.iter().map(|v| v.abs().to_f64()).fold(0.0, f64::max);
    let round = m * m * (m + 2.0) * R::UNIT_ROUNDOFF * tmax * tmax * (smax + 1.0);
    let es = m * res.symplectic.to_f64() + round;
    let ed = m * res.diagonal.to_f64() + round;
    if es >= 0.5 {
        return f64::INFINITY;
    }
    ed + es / (1.0 - es) * (wmax + ed)
}

// ---------------------------------------------------------------------------------------
// Exact route

/// The characteristic polynomial `det(lambda I - A)` over Q by Faddeev-LeVerrier
/// (Gantmacher, *The Theory of Matrices*, vol. 1, ch. IV §5): `M_0 = 0`, `c_m = 1`,
/// `M_k = A M_{k-1} + c_{m-k+1} I`, `c_{m-k} = -tr(A M_k) / k`.
pub fn characteristic_polynomial(a: &[Vec<Rat>]) -> UPoly {
    let m = a.len();
    let mut c = vec![Rat::zero(); m + 1];
    c[m] = Rat::one();
    let mut mk = vec![vec![Rat::zero(); m]; m];
    for k in 1..=m {
        let mut next = rat_mul(a, &mk);
        for (i, row) in next.iter_mut().enumerate() {
            row[i] = row[i].add(&c[m - k + 1]);
        }
        mk = next;
        let am = rat_mul(a, &mk);
        let tr = (0..m).fold(Rat::zero(), |acc, i| acc.add(&am[i][i]));
        let kinv = Rat::from(k as i64).inv().unwrap_or_else(Rat::zero);
        c[m - k] = tr.mul(&kinv).neg();
    }
    UPoly::new(c)
}

fn rat_mul(a: &[Vec<Rat>], b: &[Vec<Rat>]) -> Vec<Vec<Rat>> {
    let m = a.len();
    (0..m)
        .map(|i| {
            (0..m)
                .map(|j| {
                    let mut acc = Rat::zero();
                    for r in 0..m {
                        if !a[i][r].is_zero() && !b[r][j].is_zero() {
                            acc.add_mul_assign(&a[i][r], &b[r][j]);
                        }
                    }
                    acc
                })
                .collect()
        })
        .collect()
}

/// `sqrt(n)` for an integer `n >= 0` that is a perfect square.
fn int_sqrt(n: &Int) -> Option<Int> {
    if n.is_negative() {
        return None;
    }
    let r = Int::from_big(n.to_big().sqrt());
    (r.mul(&r) == *n).then_some(r)
}

/// `sqrt(x)` for a rational `x >= 0` that is a rational square.
fn rat_sqrt(x: &Rat) -> Option<Rat> {
    let (p, q) = (int_sqrt(&x.numer())?, int_sqrt(&x.denom())?);
    Rat::new(p, q)
}

/// The rational root of the square-free `p` in the isolating interval `(lo, hi)`, if it is
/// rational. By the rational root theorem a root `r` of the primitive integer polynomial with
/// leading coefficient `L` has `L r` an integer; bisect (by the sign change of the simple
/// root) until `(L lo, L hi)` holds at most one integer, and test it.
fn rational_root_in(p: &UPoly, lo: &Rat, hi: &Rat) -> Option<Rat> {
    if lo == hi {
        return Some(lo.clone());
    }
    let p = p.primitive_part();
    let lead = Rat::from_int(p.leading().numer());
    let linv = lead.inv()?;
    let half = Rat::from(2).inv()?;
    let (mut lo, mut hi) = (lo.clone(), hi.clone());
    let sign_lo = p.eval(&lo).signum();
    while hi.sub(&lo).mul(&lead) >= Rat::one() {
        let mid = lo.add(&hi).mul(&half);
        let v = p.eval(&mid);
        if v.is_zero() {
            return Some(mid);
        }
        if v.signum() == sign_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // At most one integer k with L lo <= k <= L hi.
    let k = Rat::from_int(hi.mul(&lead).floor());
    let r = k.mul(&linv);
    (r >= lo && p.eval(&r).is_zero()).then_some(r)
}

/// A basis of the kernel of `M` over Q (reduced row echelon form).
fn kernel(mut mat: Vec<Vec<Rat>>) -> Vec<Vec<Rat>> {
    let rows = mat.len();
    let cols = if rows == 0 { 0 } else { mat[0].len() };
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..cols {
        let Some(p) = (r..rows).find(|&i| !mat[i][c].is_zero()) else {
            continue;
        };
        mat.swap(r, p);
        let inv = match mat[r][c].inv() {
            Some(v) => v,
            None => continue,
        };
        for e in mat[r].iter_mut() {
            *e = e.mul(&inv);
        }
        for i in 0..rows {
            if i != r && !mat[i][c].is_zero() {
                let f = mat[i][c].clone();
                for k in 0..cols {
                    let t = mat[r][k].mul(&f);
                    mat[i][k].sub_assign(&t);
                }
            }
        }
        pivots.push(c);
        r += 1;
        if r == rows {
            break;
        }
    }
    (0..cols)
        .filter(|c| !pivots.contains(c))
        .map(|free| {
            let mut v = vec![Rat::zero(); cols];
            v[free] = Rat::one();
            for (i, &pc) in pivots.iter().enumerate() {
                v[pc] = mat[i][free].neg();
            }
            v
        })
        .collect()
}

fn quad_form(s: &[Vec<Rat>], u: &[Rat]) -> Rat {
    let m = u.len();
    let mut acc = Rat::zero();
    for i in 0..m {
        for j in 0..m {
            if !s[i][j].is_zero() {
                acc = acc.add(&s[i][j].mul(&u[i]).mul(&u[j]));
            }
        }
    }
    acc
}

/// Largest coefficient bound of the search for a vector `u = alpha b1 + beta b2` of an
/// eigenplane on which the multiplier `|u^T S u| / w` is a rational square (then the pair is
/// exactly symplectic).
const SQUARE_SEARCH: i64 = 6;

/// The exact route over Q (module docs; [`ExactLinearNormalForm`] for the multipliers).
///
/// ```
/// use kamnf_birkhoff::linear_normal_form::linear_normal_form_exact;
/// use kamnf_poly::Rat;
/// // H2 = (p1^2 + p2^2)/2 + (5 q1^2 + 8 q1 q2 + 5 q2^2)/2: w^2 = 9 and 1
/// let s: Vec<Vec<Rat>> = [[5, 0, 4, 0], [0, 1, 0, 0], [4, 0, 5, 0], [0, 0, 0, 1]]
///     .iter()
///     .map(|r| r.iter().map(|&x| Rat::from(x)).collect())
///     .collect();
/// let f = linear_normal_form_exact(&s).unwrap();
/// assert_eq!(f.omega, [Rat::from(3), Rat::from(1)]);
/// ```
///
/// Errors: [`LinearNormalFormError::NotExact`] when a frequency is irrational (the caller
/// falls back to the float route); the spectral errors as in the float route, decided
/// exactly (Sturm sequences on the characteristic polynomial in `x = -lambda^2`).
pub fn linear_normal_form_exact(s: &[Vec<Rat>]) -> Result<ExactLinearNormalForm, Error> {
    let n = check_shape(s.len(), |i| s[i].len())?;
    let m = 2 * n;
    for i in 0..m {
        for j in 0..i {
            if s[i][j] != s[j][i] {
                return Err(Error::NotSymmetric {
                    row: i,
                    col: j,
                    difference: s[i][j].sub(&s[j][i]).to_string(),
                });
            }
        }
    }
    if pairs_decoupled(m, |i, j| s[i][j].is_zero()) {
        return exact_decoupled(s, n);
    }
    let a = j_times(s, |v: &Rat| Ring::neg(v));
    let chi = characteristic_polynomial(&a);
    // chi(lambda) = P(lambda^2) (A is Hamiltonian); R(x) = P(-x) has the roots w_j^2.
    let r = UPoly::new(
        (0..=n)
            .map(|k| {
                let c = chi.coeff(2 * k);
                if k % 2 == 1 {
                    c.neg()
                } else {
                    c
                }
            })
            .collect(),
    );
    let shown = || r.show(kamnf_poly::Style::Cas, "x");
    if r.coeff(0).is_zero() {
        return Err(Error::ZeroEigenvalue);
    }
    let sf = r.squarefree_part();
    let roots = kamnf_poly::sturm::isolate_roots(&sf)
        .map_err(|e| Error::Numerical(format!("root isolation: {e}")))?;
    let d = sf.degree().unwrap_or(0);
    let positive = kamnf_poly::sturm::count_roots(
        &sf,
        kamnf_poly::sturm::Bound::Open(Rat::zero()),
        kamnf_poly::sturm::Bound::PosInf,
    )
    .map_err(|e| Error::Numerical(format!("root count: {e}")))?;
    if roots.len() < d || positive < roots.len() {
        return Err(Error::NotElliptic {
            eigenvalues: vec![format!(
                "lambda^2 = -x with x a root of {}: {} of its {} distinct roots are not positive reals",
                shown(),
                d - positive,
                d
            )],
        });
    }
    if d < n {
        let g = UPoly::gcd(&r, &r.derivative());
        return Err(Error::RepeatedFrequencies {
            frequency: format!(
                "sqrt(x) with x a root of {}",
                g.show(kamnf_poly::Style::Cas, "x")
            ),
            opposite_krein: None,
        });
    }
    let mut ws = Vec::with_capacity(n);
    for (lo, hi) in roots.iter().rev() {
        let x = rational_root_in(&sf, lo, hi).ok_or_else(|| {
            Error::NotExact(format!(
                "frequencies sqrt(x) with x a root of {}, not all rational",
                shown()
            ))
        })?;
        let w = rat_sqrt(&x)
            .ok_or_else(|| Error::NotExact(format!("frequency sqrt({x}) is irrational")))?;
        ws.push(w);
    }
    let a2 = rat_mul(&a, &a);
    let mut t = vec![vec![Rat::zero(); m]; m];
    let mut omega = Vec::with_capacity(n);
    let mut krein = Vec::with_capacity(n);
    let mut multipliers = Vec::with_capacity(n);
    for (j, w) in ws.iter().enumerate() {
        let mut mat = a2.clone();
        let w2 = Ring::mul(w, w);
        for (i, row) in mat.iter_mut().enumerate() {
            row[i] = row[i].add(&w2);
        }
        let basis = kernel(mat);
        if basis.len() != 2 {
            return Err(Error::Numerical(format!(
                "the eigenplane of w = {w} has dimension {}",
                basis.len()
            )));
        }
        let u = best_vector(s, w, &basis[0], &basis[1]);
        let winv = w
            .inv()
            .ok_or_else(|| Error::Numerical("zero frequency".into()))?;
        let hu = quad_form(s, &u);
        // a = u, b = -A u / w: a^T J b = u^T S u / w (module docs).
        let b: Vec<Rat> = (0..m)
            .map(|i| {
                (0..m)
                    .fold(Rat::zero(), |acc, c| acc.add(&a[i][c].mul(&u[c])))
                    .mul(&winv)
                    .neg()
            })
            .collect();
        let (tq, tp, sign) = if hu.is_negative() {
            (b, u, -1i8)
        } else {
            (u, b, 1i8)
        };
        let mut c = hu.mul(&winv).abs();
        let (tq, tp) = match rat_sqrt(&c) {
            Some(root) if !root.is_zero() => {
                let ri = root.inv().unwrap_or_else(Rat::one);
                c = Rat::one();
                (
                    tq.iter().map(|v| Ring::mul(v, &ri)).collect::<Vec<_>>(),
                    tp.iter().map(|v| Ring::mul(v, &ri)).collect::<Vec<_>>(),
                )
            }
            _ => (tq, tp),
        };
        for r in 0..m {
            t[r][2 * j] = tq[r].clone();
            t[r][2 * j + 1] = tp[r].clone();
        }
        omega.push(if sign > 0 { w.clone() } else { Ring::neg(w) });
        krein.push(sign);
        multipliers.push(c);
    }
    let out = ExactLinearNormalForm {
        t,
        omega,
        krein,
        multipliers,
        problem_order: false,
    };
    verify_exact(s, &out)?;
    Ok(out)
}

/// The vector of the eigenplane `span(b1, b2)` used as `t_Q` or `t_P`: the first
/// `alpha b1 + beta b2` (small coprime coefficients) whose multiplier `|u^T S u| / w` is a
/// rational square, else `b1`; denominators cleared.
fn best_vector(s: &[Vec<Rat>], w: &Rat, b1: &[Rat], b2: &[Rat]) -> Vec<Rat> {
    let combo = |al: i64, be: i64| -> Vec<Rat> {
        let (al, be) = (Rat::from(al), Rat::from(be));
        b1.iter()
            .zip(b2)
            .map(|(x, y)| Ring::mul(x, &al).add(&Ring::mul(y, &be)))
            .collect()
    };
    let winv = w.inv().unwrap_or_else(Rat::one);
    let mut chosen = b1.to_vec();
    'search: for h in 1..=SQUARE_SEARCH {
        for al in -h..=h {
            for be in [-h, h] {
                for (x, y) in [(al, be), (be, al)] {
                    if x < 0 || (x == 0 && y < 0) || num_gcd(x, y) != 1 {
                        continue;
                    }
                    let u = combo(x, y);
                    let c = quad_form(s, &u).mul(&winv).abs();
                    if !c.is_zero() && rat_sqrt(&c).is_some() {
                        chosen = u;
                        break 'search;
                    }
                }
            }
        }
    }
    // Clear denominators: multiply by the lcm of the denominators (changes c by a square).
    let l = chosen.iter().fold(Int::one(), |acc, v| acc.lcm(&v.denom()));
    let lr = Rat::from_int(l);
    chosen.iter().map(|v| Ring::mul(v, &lr)).collect()
}

fn num_gcd(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// `2x2` blocks on their own, exactly: `w^2 = ab - c^2` must be a rational square; with
/// `mu = |a| / w`, `q = Q - (c/a) mu P`, `p = mu P` gives `H = a (Q^2 + P^2)/2` and
/// `det = mu` (the multiplier); if `mu = r^2`, `q = Q/r - (c/a) r P`, `p = r P` is symplectic.
fn exact_decoupled(s: &[Vec<Rat>], n: usize) -> Result<ExactLinearNormalForm, Error> {
    let m = 2 * n;
    let mut t = vec![vec![Rat::zero(); m]; m];
    let (mut omega, mut krein, mut multipliers) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..n {
        let (a, c, b) = (
            &s[2 * j][2 * j],
            &s[2 * j][2 * j + 1],
            &s[2 * j + 1][2 * j + 1],
        );
        let det = a.mul(b).sub(&c.mul(c));
        if det.is_zero() {
            return Err(Error::ZeroEigenvalue);
        }
        if det.is_negative() {
            return Err(Error::NotElliptic {
                eigenvalues: vec![
                    format!("+sqrt({})", det.neg()),
                    format!("-sqrt({})", det.neg()),
                ],
            });
        }
        let w = rat_sqrt(&det)
            .ok_or_else(|| Error::NotExact(format!("frequency sqrt({det}) is irrational")))?;
        let (winv, ainv) = match (w.inv(), a.inv()) {
            (Some(x), Some(y)) => (x, y),
            _ => {
                return Err(Error::Numerical(
                    "a zero diagonal entry with det > 0".into(),
                ))
            }
        };
        let mu = a.abs().mul(&winv);
        let ca = c.mul(&ainv);
        let (r, mult) = match rat_sqrt(&mu) {
            Some(r) => (r, Rat::one()),
            None => (Rat::one(), mu.clone()),
        };
        // r = sqrt(mu) (symplectic) or r = 1 with multiplier mu; the P column is (-(c/a) s, s)
        // with s = r in the first case, mu in the second.
        let sp = if mult.is_one() { r.clone() } else { mu.clone() };
        t[2 * j][2 * j] = r.inv().unwrap_or_else(Rat::one);
        t[2 * j][2 * j + 1] = ca.mul(&sp).neg();
        t[2 * j + 1][2 * j + 1] = sp;
        let sign: i8 = if a.is_negative() { -1 } else { 1 };
        omega.push(if sign > 0 { w } else { w.neg() });
        krein.push(sign);
        multipliers.push(mult);
    }
    let out = ExactLinearNormalForm {
        t,
        omega,
        krein,
        multipliers,
        problem_order: true,
    };
    verify_exact(s, &out)?;
    Ok(out)
}

/// The exact identities `T^t J T = diag(c_j J)` and `T^t S T = diag(omega_j c_j I_2)`.
fn verify_exact(s: &[Vec<Rat>], f: &ExactLinearNormalForm) -> Result<(), Error> {
    let m = s.len();
    let t = &f.t;
    let tt: Vec<Vec<Rat>> = (0..m)
        .map(|i| (0..m).map(|j| t[j][i].clone()).collect())
        .collect();
    let jt = j_times(t, |v: &Rat| Ring::neg(v));
    let g = rat_mul(&tt, &jt);
    let k = rat_mul(&tt, &rat_mul(s, t));
    for i in 0..m {
        for j in 0..m {
            let c = &f.multipliers[i / 2];
            let want_g = if i / 2 != j / 2 {
                Rat::zero()
            } else if i % 2 == 0 && j == i + 1 {
                c.clone()
            } else if i % 2 == 1 && j + 1 == i {
                c.neg()
            } else {
                Rat::zero()
            };
            let want_k = if i == j {
                f.omega[i / 2].mul(c)
            } else {
                Rat::zero()
            };
            if g[i][j] != want_g || k[i][j] != want_k {
                return Err(Error::Numerical(format!(
                    "the exact check failed at ({i}, {j}): T^t J T = {}, T^t S T = {}",
                    g[i][j], k[i][j]
                )));
            }
        }
    }
    Ok(())
}
