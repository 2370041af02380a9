//! Where the printed Section "Application to the Kirchhoff model" disagrees with what this
//! crate computes, each item recomputed when asked (`kamnf errata`).
//!
//! The timing of the gap runs of Section "Numerics" is not here: it needs runs of minutes
//! (`kamnf simulate --full`); crates/kirchhoff/README.md reports it.

use crate::body;
use crate::hamiltonian::{Kirchhoff, State};
use crate::params::Vehicle;
use kamnf_birkhoff::paper::Erratum;

/// A tilted momentum and a point of the chart, away from every special position.
const NU: [f64; 3] = [0.3, -0.2, 1.5];
const POINT: State = [0.3, -0.2, 0.5, 0.4];

fn show(x: f64) -> String {
    if x.abs() < 1e-12 {
        "0 (|.| < 1e-12)".to_string()
    } else {
        format!("{x:.4e}")
    }
}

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

/// See [`gamma_minus`].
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

/// Prop. prop:SO2Rred: Gamma^- is printed as A^t e3, and the proof's identities for
/// Pi1 P2 - Pi2 P1 and P3^2 use Gamma = A^t e3, yet eq. (HamRed) (which uses
/// Gamma^- = q1 e1 + q2 e2 - Gamma3 e3 = -A e3) is the one that is right.
pub fn gamma_minus() -> Erratum {
    let r = gamma_minus_residuals();
    Erratum {
        item: "Prop. prop:SO2Rred, Gamma^- and its proof".into(),
        printed: "Gamma^- = A^t e3 = q1 e1 + q2 e2 - Gamma3 e3; in the proof \
                  Pi1 P2 - Pi2 P1 = (q1 p~2 - q2 p~1)(nu^a . Gamma) + nu2 p~1 - nu1 p~2 \
                  and P3^2 = (nu^a . A^t e3)^2"
            .into(),
        computed: format!(
            "A^t e3 = q1 e1 + q2 e2 + Gamma3 e3 (eq. Aphi) and Gamma^- = -A e3; at nu^a = \
             (.3, -.2, 1.5), (q, p) = (.3, -.2, .5, .4): Pi1 P2 - Pi2 P1 - right side = {} \
             with Gamma, {} with Gamma^-; P3^2 - (nu^a . A^t e3)^2 = {}, with Gamma^-: {}; \
             eq. (HamRed) - eq. (HamUWV) is constant in the chart (spread {} over 3 points)",
            show(r.cross_gamma),
            show(r.cross_minus),
            show(r.p3_gamma),
            show(r.p3_minus),
            show(r.spread),
        ),
        kind: "label".into(),
        explanation: "eq. (HamRed) as printed is right: the unreduced model eq. (HamUWV) in \
                      the chart built from eq. (Aphi) and the definition of canonical momenta \
                      gives it, and its flow is the flow of eq. (Kirchhoff) (crates/kirchhoff, \
                      tests/model.rs). Only the name A^t e3 of Gamma^- (it is -A e3, since \
                      P = A^t nu^a gives P3 = nu^a . A e3) and the Gamma of the two identities \
                      in the proof are wrong."
            .into(),
    }
}

/// Every disagreement of this part of the paper.
pub fn disagreements() -> Vec<Erratum> {
    vec![gamma_minus()]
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
        assert_eq!(gamma_minus().computed.matches("< 1e-12").count(), 3);
    }
}
