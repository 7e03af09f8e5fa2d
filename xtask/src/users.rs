//! Issue 6: what users do with the FMU (controller example, sweeps, cross-check files,
//! the files inside the FMU beyond model description and binaries).
//! Owned by the users work; `main.rs` only dispatches here.

use crate::util::{Failure, Project};
use std::path::Path;

/// Lines for the xtask usage text.
pub const USAGE: &str = "";

/// `cargo xtask example <name>`
pub fn example(_project: &Project, _args: &[String]) -> Result<(), Failure> {
    Err(Failure::new("example: not built yet"))
}

/// `cargo xtask sweep [FILE.json]`
pub fn sweep(_project: &Project, _args: &[String]) -> Result<(), Failure> {
    Err(Failure::new("sweep: not built yet"))
}

/// `cargo xtask crosscheck`
pub fn crosscheck(_project: &Project, _args: &[String]) -> Result<(), Failure> {
    Err(Failure::new("crosscheck: not built yet"))
}

/// Files the FMU archive carries besides the model description, the binaries and
/// `documentation/index.html`: (path inside the archive, bytes).
pub fn fmu_extras(_project: &Project) -> Result<Vec<(String, Vec<u8>)>, Failure> {
    Ok(Vec::new())
}

/// The checks `cargo xtask test` runs for these commands (bounded for CI).
pub fn ci_stage(_project: &Project, _fmu: &Path, _python: &Path) -> Result<(), Failure> {
    Ok(())
}
