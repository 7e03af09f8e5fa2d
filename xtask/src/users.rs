//! Issue 6: what users do with the FMU (controller example, sweeps, cross-check files,
//! the files inside the FMU beyond model description and binaries).
//! Owned by the users work; `main.rs` only dispatches here.

pub mod sweep;

use crate::util::{self, Failure, Project};
use crate::{fmu, venv};
use std::path::{Path, PathBuf};

/// Lines for the xtask usage text.
pub const USAGE: &str = "\
  example control  closed-loop blast recovery in Python (fmpy, 500 Hz cascaded controller,
          FMU state snapshot and replay): target/example/control/
  sweep [FILE.json]  grid of blast cases through the FMU (Rust importer, all cores); default:
          the paper's 36 cases and a C_D x rho grid; CSV and figures in target/sweep/
  crosscheck  FMI Cross-Check files (_ref.csv, _ref.opt, _in.csv) for two scenarios,
          validated with fmpy: target/crosscheck/
";

fn create_dir(dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| Failure::new(format!("cannot create {}: {e}", dir.display())))
}

/// A Python script of `examples/` in the venv, with a headless matplotlib.
fn python_script(project: &Project, python: &Path, script: &str) -> std::process::Command {
    let mut cmd = std::process::Command::new(python);
    cmd.arg(project.root.join("examples").join(script))
        .env("MPLBACKEND", "Agg")
        .current_dir(&project.root);
    cmd
}

/// `cargo xtask example <name>`
pub fn example(project: &Project, args: &[String]) -> Result<(), Failure> {
    match args {
        [name] if name == "control" => {
            let fmu = fmu::build_fmu(project)?;
            let python = venv::ensure_venv(project)?;
            run_control(project, &fmu, &python, &[]).map(|_| ())
        }
        [] => Err(Failure::new("example: name one example: `cargo xtask example control`")),
        other => Err(Failure::new(format!(
            "example: unknown example {:?}; the examples are: control",
            other.join(" ")
        ))),
    }
}

/// Runs `examples/control.py`; returns its output folder.
fn run_control(project: &Project, fmu: &Path, python: &Path, extra: &[&str]) -> Result<PathBuf, Failure> {
    let out = project.target.join("example").join("control");
    create_dir(&out)?;
    util::banner("example control: cascaded controller in Python, FMU stepped by fmpy at 500 Hz");
    let mut cmd = python_script(project, python, "control.py");
    cmd.arg("--fmu").arg(fmu).arg("--out").arg(&out).args(extra);
    util::run(&mut cmd)?;
    Ok(out)
}

/// `cargo xtask sweep [FILE.json]`
pub fn sweep(project: &Project, args: &[String]) -> Result<(), Failure> {
    let grids = match args {
        [] => vec![sweep::paper_grid(), sweep::drag_grid()],
        [file] => {
            let text = std::fs::read_to_string(file).map_err(|e| Failure::new(format!("sweep: cannot read {file}: {e}")))?;
            vec![sweep::parse_grid(file, &text)?]
        }
        _ => return Err(Failure::new("sweep: usage: cargo xtask sweep [FILE.json]")),
    };
    let fmu = fmu::build_fmu(project)?;
    let out = project.target.join("sweep");
    util::banner("sweep: the grid through the FMU (Rust importer, fmi crate)");
    let mut csvs = Vec::new();
    for grid in &grids {
        csvs.push(sweep::sweep_grid(project, &fmu, grid, &out)?.0);
    }
    let python = venv::ensure_venv(project)?;
    util::banner("sweep: figures (matplotlib)");
    let mut cmd = python_script(project, &python, "sweep_plots.py");
    cmd.arg("--out").arg(&out).args(&csvs);
    util::run(&mut cmd)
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
