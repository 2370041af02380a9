//! The spectrum of the linearisation at q = p = 0 (eq. redevals), the constants C1, C2 of
//! Section "Simulations" and the critical values of P_e.

use crate::error::Error;
use crate::params::{show, Vehicle};
use serde::Serialize;

/// A complex number: [`kamnf_poly::C64`] (num-complex's type).
pub type Cx = kamnf_poly::C64;

/// Complex numbers in JSON as `{"re": .., "im": ..}` (num-complex's own serde form is a
/// pair): for `#[serde(serialize_with = "crate::spectrum::cx_json")]` on eigenvalue lists.
pub fn cx_json<S: serde::Serializer>(zs: &[Cx], s: S) -> Result<S::Ok, S::Error> {
    #[derive(Serialize)]
    struct ReIm {
        re: f64,
        im: f64,
    }
    s.collect_seq(zs.iter().map(|z| ReIm { re: z.re, im: z.im }))
}

/// The relative equilibrium x_e: the vehicle, spin momentum S_e and vertical momentum P_e
/// (so nu^a_3 = P_e, nu^theta = S_e).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Equilibrium {
    pub vehicle: Vehicle,
    pub se: f64,
    pub pe: f64,
}

impl Equilibrium {
    pub fn new(vehicle: Vehicle, se: f64, pe: f64) -> Result<Self, Error> {
        if !se.is_finite() {
            return Err(Error::Invalid(format!(
                "S_e = {} is not a finite number",
                show(se)
            )));
        }
        if !pe.is_finite() {
            return Err(Error::Invalid(format!(
                "P_e = {} is not a finite number",
                show(pe)
            )));
        }
        let e = Equilibrium { vehicle, se, pe };
        // every intermediate of eqs. (Fdef), (KirSpecstab2), (redevals) must be finite, or
        // the classification reads NaN as a boundary
        let eig = e.eigenvalues();
        for (what, x) in [
            ("F_q = m g l - P_e^2 (1/M3 - 1/M1)", e.fq()),
            ("F_l = m l P_e/M1", e.fl()),
            ("F_p^2 S_e^2 + 4 F_p F_q", e.discriminant()),
            ("F_p^2 S_e^2 + 4 F_p |F_q|", {
                let fp = e.fp();
                fp * fp * se * se + 4.0 * fp * e.fq().abs()
            }),
            ("an eigenvalue of eq. (redevals)", {
                let m = eig.iter().map(|z| z.re.abs().max(z.im.abs()));
                m.fold(0.0, f64::max)
            }),
        ] {
            if !x.is_finite() {
                return Err(Error::Invalid(format!(
                    "S_e = {}, P_e = {}: {what} is {}, outside the range of f64 (make |S_e| or |P_e| smaller)",
                    show(se),
                    show(pe),
                    show(x)
                )));
            }
        }
        Ok(e)
    }

    pub fn fp(&self) -> f64 {
        self.vehicle.fp()
    }
    pub fn fq(&self) -> f64 {
        self.vehicle.fq(self.pe)
    }
    pub fn fl(&self) -> f64 {
        self.vehicle.fl(self.pe)
    }

    /// F_p^2 S_e^2 + 4 F_p F_q: spectral stability iff positive, eq. (KirSpecstab2).
    pub fn discriminant(&self) -> f64 {
        let fp = self.fp();
        fp * fp * self.se * self.se + 4.0 * fp * self.fq()
    }

    /// The roots lambda = (-i F_p S_e +- sqrt(-F_p^2 S_e^2 - 4 F_p F_q))/2 of eq. (redevals)
    /// (the '+' root first).
    pub fn redevals(&self) -> [Cx; 2] {
        let d = -self.discriminant();
        let s = if d >= 0.0 {
            Cx::new(d.sqrt(), 0.0)
        } else {
            Cx::new(0.0, (-d).sqrt())
        };
        let c = Cx::new(0.0, -self.fp() * self.se);
        let half = Cx::new(0.5, 0.0);
        [half * (c + s), half * (c - s)]
    }

    /// All four eigenvalues of the real 4x4 linearisation at q = p = 0: the two roots of eq.
    /// (redevals) (the linearisation in the complex coordinates q = q1 + i q2, p = p1 + i p2)
    /// and their complex conjugates.
    pub fn eigenvalues(&self) -> [Cx; 4] {
        let [a, b] = self.redevals();
        [a, b, a.conj(), b.conj()]
    }

    /// omega: the largest imaginary part of the eigenvalues of eq. (redevals).
    pub fn omega(&self) -> f64 {
        self.eigenvalues()
            .iter()
            .map(|z| z.im.abs())
            .fold(0.0, f64::max)
    }

    /// "Period" of Section "Stability" (sec:numericStablity): 2 pi / omega.
    pub fn period(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.omega()
    }

    /// C1 and C2 of Section "Simulations": energy-momentum confinement (eq. KirEMstab) holds
    /// iff (1/M3 - 1/M1) (C1 - P_e^2) > 0 and spectral stability (eq. KirSpecstab) iff
    /// (1/M3 - 1/M1) (C2 - P_e^2) > 0; C1 = M1 M3 m g l/(M1 - M3),
    /// C2 = M1 M3 (m g l + M1 S_e^2 / (4 (I1 M1 - m^2 l^2)))/(M1 - M3).
    /// `None` when M1 = M3 (then neither condition depends on P_e).
    pub fn c1_c2(&self) -> Option<(f64, f64)> {
        critical(&self.vehicle, self.se)
    }
}

/// C1 and C2 (see [`Equilibrium::c1_c2`]) for a vehicle and spin.
pub fn critical(v: &Vehicle, se: f64) -> Option<(f64, f64)> {
    let k = v.added_mass_gap();
    if k == 0.0 {
        return None;
    }
    let c1 = v.mgl() / k;
    let c2 = (v.mgl() + v.fp() * se * se / 4.0) / k;
    Some((c1, c2))
}

/// The critical values of P_e >= 0 where EM confinement (sqrt C1) and spectral stability
/// (sqrt C2) are lost or gained; `None` where C is negative (no transition).
pub fn critical_pe(c: f64) -> Option<f64> {
    (c >= 0.0).then(|| c.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(pe: f64) -> Equilibrium {
        Equilibrium::new(Vehicle::numparams(), 6.0, pe).unwrap()
    }

    #[test]
    fn c1_c2_at_numparams_are_1_and_4() {
        let (c1, c2) = at(0.0).c1_c2().unwrap();
        assert!(
            (c1 - 1.0).abs() < 1e-14 && (c2 - 4.0).abs() < 1e-14,
            "{c1} {c2}"
        );
        assert_eq!(critical_pe(4.0), Some(2.0));
        assert_eq!(critical_pe(-1.0), None);
    }

    #[test]
    fn redevals_solve_the_characteristic_equation() {
        for pe in [0.0, 0.5, 1.5, 2.5] {
            let e = at(pe);
            let (fp, fq) = (e.fp(), e.fq());
            for l in e.redevals() {
                // lambda^2 + i F_p S_e lambda + F_p F_q = 0
                let r = l * l + Cx::new(0.0, fp * e.se) * l + Cx::new(fp * fq, 0.0);
                assert!(r.norm() < 1e-13, "pe {pe}: residual {r:?}");
            }
        }
    }

    #[test]
    fn period_gives_the_papers_time_step() {
        // Delta t ~ .04453 is 80 steps per period at P_e = 1.5.
        let dt = at(1.5).period() / 80.0;
        assert!((dt - 0.04453).abs() < 5e-6, "{dt}");
    }

    #[test]
    fn overflowing_inputs_are_refused_by_name() {
        let v = Vehicle::numparams();
        let e = Equilibrium::new(v, 6.0, 1e308).unwrap_err().to_string();
        assert_eq!(
            e,
            "S_e = 6, P_e = 1e308: F_q = m g l - P_e^2 (1/M3 - 1/M1) is -inf, outside the range of f64 (make |S_e| or |P_e| smaller)"
        );
        let e = Equilibrium::new(v, 1e308, 1.5).unwrap_err().to_string();
        assert!(
            e.starts_with("S_e = 1e308, P_e = 1.5: F_p^2 S_e^2 + 4 F_p F_q is inf"),
            "{e}"
        );
        assert!(Equilibrium::new(v, 1e150, 1.5).is_ok());
    }

    #[test]
    fn spectrum_is_imaginary_below_c2_and_not_above() {
        assert!(at(1.9).eigenvalues().iter().all(|z| z.re == 0.0));
        assert!(at(2.1).eigenvalues().iter().any(|z| z.re > 0.0));
    }
}
