//! Issue 5: one FMU for Linux (glibc 2.17+) and Windows hosts, and merging FMUs.
//! Owned by the platforms work; `main.rs` only dispatches here.

use crate::util::{Failure, Project};
use std::path::Path;

/// Lines for the xtask usage text.
pub const USAGE: &str = "";

/// `cargo xtask merge A.fmu B.fmu -o out.fmu`
pub fn merge(_project: &Project, _args: &[String]) -> Result<(), Failure> {
    Err(Failure::new("merge: not built yet"))
}

/// The checks `cargo xtask test` runs on the built FMU's platform binaries.
pub fn ci_stage(_project: &Project, _fmu: &Path) -> Result<(), Failure> {
    Ok(())
}
