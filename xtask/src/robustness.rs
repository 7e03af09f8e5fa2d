//! Issue 4: the FMU never takes its host down (call-sequence fuzzing, leaks, threads).
//! Owned by the robustness work; `main.rs` only dispatches here.

use crate::util::{Failure, Project};
use std::path::Path;

/// Lines for the xtask usage text.
pub const USAGE: &str = "";

/// `cargo xtask fuzz ...`
pub fn fuzz(_project: &Project, _args: &[String]) -> Result<(), Failure> {
    Err(Failure::new("fuzz: not built yet"))
}

/// `cargo xtask leaks ...`
pub fn leaks(_project: &Project, _args: &[String]) -> Result<(), Failure> {
    Err(Failure::new("leaks: not built yet"))
}

/// The bounded checks `cargo xtask test` runs after the Python suite.
pub fn ci_stage(_project: &Project, _fmu: &Path) -> Result<(), Failure> {
    Ok(())
}
