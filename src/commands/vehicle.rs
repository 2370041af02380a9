//! The vehicle's parameters on the command line, shared by `kamnf stability` and
//! `kamnf simulate`; the defaults are eq. (numparams).

use kamnf_kirchhoff::experiments::SE;
use kamnf_kirchhoff::Vehicle;

/// I1, I3, M1, M3, m, l, g (eq. param) and S_e.
#[derive(clap::Args, Clone, Debug, PartialEq)]
pub struct VehicleArgs {
    #[arg(long = "I1", default_value_t = 4.0, allow_hyphen_values = true)]
    pub i1: f64,
    /// (does not enter the reduced dynamics; the paper gives none)
    #[arg(long = "I3", default_value_t = 1.0, allow_hyphen_values = true)]
    pub i3: f64,
    #[arg(long = "M1", default_value_t = 1.0, allow_hyphen_values = true)]
    pub m1: f64,
    #[arg(long = "M3", default_value_t = 0.5, allow_hyphen_values = true)]
    pub m3: f64,
    #[arg(long = "m", default_value_t = 1.0, allow_hyphen_values = true)]
    pub m: f64,
    /// distance of the centre of mass below the centre of buoyancy (l < 0: top heavy)
    #[arg(long = "l", default_value_t = 1.0, allow_hyphen_values = true)]
    pub l: f64,
    #[arg(long = "g", default_value_t = 1.0, allow_hyphen_values = true)]
    pub g: f64,
    /// spin momentum S_e (= nu^theta)
    #[arg(long = "Se", default_value_t = SE, allow_hyphen_values = true)]
    pub se: f64,
}

impl VehicleArgs {
    /// The vehicle, with the assumptions of eq. (param) checked, and S_e.
    pub fn vehicle(&self) -> Result<(Vehicle, f64), String> {
        let v = Vehicle::new(self.i1, self.i3, self.m1, self.m3, self.m, self.l, self.g)?;
        if !self.se.is_finite() {
            return Err(format!(
                "S_e = {} is not a finite number",
                crate::output::num(self.se)
            ));
        }
        Ok((v, self.se))
    }

    /// Whether these are the values of eq. (numparams) (S_e = 6).
    pub fn is_numparams(&self) -> bool {
        let v = Vehicle::numparams();
        [
            self.i1, self.i3, self.m1, self.m3, self.m, self.l, self.g, self.se,
        ] == [v.i1, v.i3, v.m1, v.m3, v.m, v.l, v.g, SE]
    }

    /// "eq. (numparams)" or the values, for the first line of an output.
    pub fn describe(&self) -> String {
        if self.is_numparams() {
            "eq. (numparams)".into()
        } else {
            let n = crate::output::num;
            format!(
                "I1 = {}, I3 = {}, M1 = {}, M3 = {}, m = {}, l = {}, g = {}, S_e = {}",
                n(self.i1),
                n(self.i3),
                n(self.m1),
                n(self.m3),
                n(self.m),
                n(self.l),
                n(self.g),
                n(self.se)
            )
        }
    }
}
