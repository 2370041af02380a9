//! Table nf-ok-table of the paper recomputed at the paper's data. The printed table and its
//! comparison are in `kamnf-paper` (`kamnf_paper::period_table`): this crate computes, it
//! quotes nothing.

use crate::nf_period::NfNumeric;
use crate::table::{compute, Config, Table};
use kamnf_poly::DD;

/// The paper's table recomputed in double-double (normal form through H8 from
/// `kamnf_birkhoff::invariant_route::route::symbolic`).
pub fn recompute() -> Result<Table<DD>, String> {
    let cfg = Config::<DD>::paper();
    let nf = kamnf_birkhoff::invariant_route::consolidate::symbolic_fast(4)
        .map_err(|e| e.to_string())?;
    let num = NfNumeric::from_symbolic(&nf.h, cfg.f1, cfg.f2, cfg.mu)?;
    Ok(compute(&cfg, &num, |_, _| {})?)
}
