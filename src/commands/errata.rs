//! `kamnf errata`: every disagreement between the engine and the printed paper.

use crate::output::{json, Format};
use crate::Outcome;

#[derive(clap::Args, Clone, Debug, Default)]
pub struct Args {
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

pub fn run(_a: &Args) -> Result<Outcome, String> {
    Err("errata: not built yet".into())
}

#[allow(dead_code)]
fn unused(f: Format) -> String {
    json(&format!("{f:?}"))
}
