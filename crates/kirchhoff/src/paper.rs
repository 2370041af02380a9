//! The identities of the proof of Prop. prop:SO2Rred evaluated in this crate's model, for
//! the comparison with the printed statement in `kamnf-paper` (`kamnf_paper::kirchhoff`):
//! this crate computes, it quotes nothing.

use crate::body;
use crate::hamiltonian::{Kirchhoff, State};
use crate::params::Vehicle;

/// A tilted momentum and a point of the chart, away from every special position.
pub const NU: [f64; 3] = [0.3, -0.2, 1.5];
pub const POINT: State = [0.3, -0.2, 0.5, 0.4];

/// The residuals of the proof's two identities with Gamma and with Gamma^-, and the spread of
/// eq. (HamUWV) - eq. (HamRed) over three chart points.
#[derive(Clone, Copy, Debug)]
pub struct Residuals {
    pub cross_gamma: f64,
    pub cross_minus: f64,
    pub p3_gamma: f64,
    pub p3_minus: f64,
    pub spread: f64,
}

/// At [`NU`] and [`POINT`]: `Pi1 P2 - Pi2 P1 - (q1 p~2 - q2 p~1)(nu^a . G) - nu2 p~1 + nu1 p~2`
/// and `P3^2 - (nu^a . G)^2` for G = Gamma = A^t e3 and G = Gamma^- = -A e3.
pub fn gamma_minus_residuals() -> Residuals {
    let m = Kirchhoff::new(Vehicle::numparams(), NU, 6.0);
    let v = m.vehicle;
    let b = body::chart(&m, POINT);
    let [q1, q2, _, _] = POINT;
    let [n1, n2, n3] = NU;
    let g3 = Kirchhoff::gamma3(q1, q2);
    let (pt1, pt2) = m.shifted_momenta(POINT);
    let (with_gamma, with_minus) = (n1 * q1 + n2 * q2 + n3 * g3, n1 * q1 + n2 * q2 - n3 * g3);
    let cross = b.pi[0] * b.p[1] - b.pi[1] * b.p[0];
    let rhs = |ng: f64| (q1 * pt2 - q2 * pt1) * ng + n2 * pt1 - n1 * pt2;
    let p3 = b.p[2] * b.p[2];
    let offsets: Vec<f64> = [POINT, [-0.1, 0.4, -1.0, 0.7], [0.05, 0.02, 0.2, -0.3]]
        .iter()
        .map(|&x| body::hamiltonian(&v, &body::chart(&m, x)) - m.hamiltonian(x))
        .collect();
    let spread = offsets.iter().fold(f64::MIN, |a, &x| a.max(x))
        - offsets.iter().fold(f64::MAX, |a, &x| a.min(x));
    Residuals {
        cross_gamma: cross - rhs(with_gamma),
        cross_minus: cross - rhs(with_minus),
        p3_gamma: p3 - with_gamma * with_gamma,
        p3_minus: p3 - with_minus * with_minus,
        spread,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_proofs_identities_hold_with_gamma_minus_only() {
        let r = gamma_minus_residuals();
        assert!(
            r.cross_minus.abs() < 1e-12 && r.p3_minus.abs() < 1e-12,
            "{r:?}"
        );
        assert!(r.spread < 1e-12, "{r:?}");
        assert!(
            r.cross_gamma.abs() > 1e-2 && r.p3_gamma.abs() > 1e-2,
            "{r:?}"
        );
    }
}
