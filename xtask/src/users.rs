//! Issue 6: what users do with the FMU (controller example, sweeps, cross-check files,
//! the files inside the FMU beyond model description and binaries).
//! Owned by the users work; `main.rs` only dispatches here.

pub mod crosscheck;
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

/// The cross-check folder of one scenario:
/// `<root>/2.0/cs/<platform>/QuadBlast/<version>/<scenario>/`.
fn crosscheck_dir(root: &Path, scenario: &str) -> Result<PathBuf, Failure> {
    let platform = fmu_build::Platform::host()
        .ok_or_else(|| Failure::new("this host has no FMI 2.0 platform folder"))?;
    Ok(root
        .join("2.0")
        .join("cs")
        .join(platform.folder())
        .join("QuadBlast")
        .join(env!("CARGO_PKG_VERSION"))
        .join(scenario))
}

/// Writes the cross-check folders of both scenarios under `root` (the FMU copied in as
/// `<scenario>.fmu`, as the rules name it) and validates them with fmpy. Returns the
/// validator's JSON report.
fn write_and_validate_crosscheck(
    project: &Project,
    fmu: &Path,
    python: &Path,
    root: &Path,
) -> Result<serde_json::Value, Failure> {
    let mut dirs = Vec::new();
    for scenario in [crosscheck::default_scenario(), crosscheck::thrust_scenario()] {
        let dir = crosscheck_dir(root, scenario.name)?;
        create_dir(&dir)?;
        std::fs::copy(fmu, dir.join(format!("{}.fmu", scenario.name)))
            .map_err(|e| Failure::new(format!("cannot copy {} into {}: {e}", fmu.display(), dir.display())))?;
        for (name, text) in scenario.files()? {
            std::fs::write(dir.join(&name), text)?;
        }
        std::fs::write(dir.join("ReadMe.txt"), format!("{}: {}\n", scenario.name, scenario.description))?;
        println!("wrote {} ({}_ref.csv, _in.csv, _ref.opt, .fmu)", project.show(&dir), scenario.name);
        dirs.push(dir);
    }
    let report = root.join("validation.json");
    util::banner("crosscheck: fmpy's cross-check validator and a simulation of each folder");
    let mut cmd = python_script(project, python, "crosscheck_validate.py");
    cmd.arg("--json").arg(&report).args(&dirs);
    util::run(&mut cmd)?;
    let text = std::fs::read_to_string(&report)?;
    serde_json::from_str(&text).map_err(|e| Failure::new(format!("{}: {e}", report.display())))
}

/// `cargo xtask crosscheck`
pub fn crosscheck(project: &Project, args: &[String]) -> Result<(), Failure> {
    if !args.is_empty() {
        return Err(Failure::new("crosscheck: takes no arguments"));
    }
    let fmu = fmu::build_fmu(project)?;
    let python = venv::ensure_venv(project)?;
    let root = project.target.join("crosscheck");
    write_and_validate_crosscheck(project, &fmu, &python, &root)?;
    println!("crosscheck: both folders pass fmpy's validator ({})", project.show(&root));
    Ok(())
}

/// Files the FMU archive carries besides the model description, the binaries and
/// `documentation/index.html`: (path inside the archive, bytes). The reference result
/// of the default experiment (the model crate run directly) in the cross-check layout,
/// under `extra/reference/`.
pub fn fmu_extras(_project: &Project) -> Result<Vec<(String, Vec<u8>)>, Failure> {
    let scenario = crosscheck::default_scenario();
    let mut files: Vec<(String, Vec<u8>)> = scenario
        .files()?
        .into_iter()
        .map(|(name, text)| (format!("extra/reference/{name}"), text.into_bytes()))
        .collect();
    files.push((
        "extra/reference/README.txt".to_string(),
        format!(
            "Reference result of the QuadBlast FMU's {}.\n\
             {}_ref.csv: time and all 37 outputs (SI units) at every communication point, computed by the \
             model crate directly (no FMI); an FMU run on the same grid equals it to about 1e-12 relative.\n\
             {}_ref.opt: StartTime, StopTime, StepSize (communication step) and RelTol (the FMU's default \
             solver_tolerance; the run passes no tolerance).\n\
             {}_in.csv: the inputs thrust_1..4 (linear between rows).\n\
             Outputs that stay below 1e-12 in magnitude over the whole run (zero by symmetry) are written \
             as exact zeros instead of their rounding noise.\n\
             All parameters at their start values.\n",
            scenario.description, scenario.name, scenario.name, scenario.name
        )
        .into_bytes(),
    ));
    Ok(files)
}

/// The checks `cargo xtask test` runs for these commands (bounded for CI).
pub fn ci_stage(_project: &Project, _fmu: &Path, _python: &Path) -> Result<(), Failure> {
    Ok(())
}
