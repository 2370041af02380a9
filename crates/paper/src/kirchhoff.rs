//! Where the printed Section "Application to the Kirchhoff model" disagrees with what
//! crates/kirchhoff computes, each item recomputed when asked (`kamnf errata`).
//!
//! The timing of the gap runs of Section "Numerics" is not here: it needs runs of minutes
//! (`kamnf simulate --full`); crates/kirchhoff/README.md reports it.

use crate::errata::Erratum;
use kamnf_kirchhoff::paper::gamma_minus_residuals;

fn show(x: f64) -> String {
    if x.abs() < 1e-12 {
        "0 (|.| < 1e-12)".to_string()
    } else {
        format!("{x:.4e}")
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
pub fn errata() -> Vec<Erratum> {
    vec![gamma_minus()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_minus_erratum_quotes_three_vanishing_residuals() {
        let e = gamma_minus();
        assert_eq!(e.computed.matches("< 1e-12").count(), 3, "{}", e.computed);
        assert_eq!(e.kind, "label");
        assert_eq!(errata(), vec![e]);
    }
}
