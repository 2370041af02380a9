//! The errata: every disagreement between the printed paper and kamnf, each recomputed when
//! collected.

use crate::Error;
use serde::Serialize;

/// One disagreement between the printed paper and kamnf: the one erratum record of kamnf.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Erratum {
    /// Where: an equation label or a printed name.
    pub item: String,
    /// What the paper prints (transcribed).
    pub printed: String,
    /// What kamnf computes.
    pub computed: String,
    /// swap, sign, label, exponent, digit, formula, ...
    pub kind: String,
    pub explanation: String,
}

/// All errata, in the paper's order: the normal form (steps 2-3; step 4 has none), then
/// eq. (nfpers) and Table nf-ok-table, then the Kirchhoff model.
pub fn collect() -> Result<Vec<Erratum>, Error> {
    let nf = kamnf_birkhoff::invariant_route::consolidate::symbolic_fast(4)?;
    let mut list = crate::normal_form::normal_form_errata(&nf)?;
    list.extend(crate::period_table::errata()?);
    list.extend(crate::kirchhoff::errata());
    Ok(list)
}
