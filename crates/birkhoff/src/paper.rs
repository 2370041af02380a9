//! What of the seed paper stays in the engine for now: the twist determinant of the Arnold
//! theorem (being generalised by the lead) and the printed D's that crates/twist's tests read.
//! Everything else the paper prints, and its comparison with the engine, is in `kamnf-paper`.

use kamnf_poly::{Error, MPoly, Param};

/// D4, D6, D8 as printed in step 4 of the proof of Th:KAMUWV (index k: D_{2k}). Here and
/// not in `kamnf-paper` only because crates/twist's tests read it and twist must not depend
/// on the paper; `kamnf_paper::normal_form::PRINTED_D` is the same constant.
pub const PRINTED_D: &[(usize, &str)] = &[
    (2, "128*(f1-f2)^2*(f1+f2)^5*(-(f1+f2)*(f1^2+4*f1*f2+f2^2)*mu+(f1^2+10*f1*f2+f2^2)*f1*f2)"),
    (
        3,
        "-2048*(f1+f2)^9*((2*f1^2+13*f1*f2+2*f2^2)*(f1+f2)^2*mu^2-(f1+f2)*(11*f1^2+46*f1*f2+11*f2^2)*mu*f1*f2\
         +(9*f1^2+50*f1*f2+9*f2^2)*f1^2*f2^2)*(f1-f2)",
    ),
    (
        4,
        "16384*(f1+f2)^11*(-2*(8*f1^4+91*f1^3*f2+177*f1^2*f2^2+91*f1*f2^3+8*f2^4)*(f1+f2)^3*mu^3\
         +(2*f1^6+150*f1^5*f2+1113*f1^4*f2^2+1970*f1^3*f2^3+1113*f1^2*f2^4+150*f1*f2^5+2*f2^6)*(f1+f2)^2*mu^2\
         -(f1+f2)*(4*f1^6+345*f1^5*f2+2226*f1^4*f2^2+3850*f1^3*f2^3+2226*f1^2*f2^4+345*f1*f2^5+4*f2^6)*mu*f1*f2\
         +(2*f1^6+211*f1^5*f2+1466*f1^4*f2^2+2642*f1^3*f2^3+1466*f1^2*f2^4+211*f1*f2^5+2*f2^6)*f1^2*f2^2)",
    ),
];

/// The twist determinant `D_{2k} = H_{2k}(omega2, omega1)` of the Arnold stability theorem.
pub fn twist_determinant(h: &MPoly<Param>, omega1: &Param, omega2: &Param) -> Result<Param, Error> {
    h.eval(&[omega2.clone(), omega1.clone()])
}
