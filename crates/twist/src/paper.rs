//! What the paper prints in step 4 ("Twist condition") of the proof of Theorem Th:KAMUWV
//! (Patrick, Roberts & Wulff, subsection "KAM stability", the two displayed equations after
//! "Solving D_4 for mu and substituting into D_6 and D_8 results in", and the gcd in the
//! sentence after them), transcribed from the LaTeX source with f2 = 1.

use kamnf_poly::{Rat, Ring, UPoly};

/// A product `unit * prod p_i^{e_i}` as printed: the unit and (coefficients lowest first,
/// exponent) per factor.
pub struct Printed {
    /// As printed (LaTeX turned into plain text).
    pub text: &'static str,
    pub unit: i64,
    pub factors: &'static [(&'static [i64], u32)],
}

impl Printed {
    /// The expanded polynomial in f1.
    pub fn expand(&self) -> UPoly {
        self.factors
            .iter()
            .fold(UPoly::constant(Rat::from(self.unit)), |acc, (c, e)| {
                acc.mul(&UPoly::from_ints(c).pow(*e))
            })
    }
}

/// `10240(f1+1)^9 f1^3 (f1+5)(5f1+1)(f1-1)^3`, from D6.
pub const NUMERATOR_6: Printed = Printed {
    text: "10240(f1+1)^9 f1^3 (f1+5)(5f1+1)(f1-1)^3",
    unit: 10240,
    factors: &[
        (&[1, 1], 9),
        (&[0, 1], 3),
        (&[5, 1], 1),
        (&[1, 5], 1),
        (&[-1, 1], 3),
    ],
};

/// `-245760(f1+1)^11 f1^4 (21f1^4+172f1^3+334f1^2+172f1+21)(f1-1)^4`, from D8.
pub const NUMERATOR_8: Printed = Printed {
    text: "-245760(f1+1)^11 f1^4 (21f1^4+172f1^3+334f1^2+172f1+21)(f1-1)^4",
    unit: -245760,
    factors: &[
        (&[1, 1], 11),
        (&[0, 1], 4),
        (&[21, 172, 334, 172, 21], 1),
        (&[-1, 1], 4),
    ],
};

/// `10240(f1+1)^9 f1^3 (f1-1)^3`, the printed gcd of the two numerators.
pub const GCD: Printed = Printed {
    text: "10240(f1+1)^9 f1^3 (f1-1)^3",
    unit: 10240,
    factors: &[(&[1, 1], 9), (&[0, 1], 3), (&[-1, 1], 3)],
};

/// The printed mu-coefficient and constant term of D4 at f2 = 1 (inside the prefactor
/// `128(f1-f2)^2(f1+f2)^5`): `-(f1+1)(1+4f1+f1^2)` and `f1(f1^2+10f1+1)`.
pub const D4_MU_COEFFICIENT: Printed = Printed {
    text: "-(f1+1)(1+4f1+f1^2)",
    unit: -1,
    factors: &[(&[1, 1], 1), (&[1, 4, 1], 1)],
};
pub const D4_CONSTANT_TERM: Printed = Printed {
    text: "f1(f1^2+10f1+1)",
    unit: 1,
    factors: &[(&[0, 1], 1), (&[1, 10, 1], 1)],
};
