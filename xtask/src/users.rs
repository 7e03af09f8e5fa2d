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
  example check    the checks `cargo xtask test` stage 7 makes (sweep, crosscheck, control)
  sweep [FILE.json]  grid of blast cases through the FMU (Rust importer, all cores); default:
          the paper's 36 cases and a C_D x rho grid; CSV and figures in target/sweep/
  crosscheck  FMI Cross-Check files (_ref.csv, _ref.opt, _in.csv) for two scenarios,
          validated with fmpy: target/crosscheck/
";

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
        [name] if name == "check" => {
            let fmu = fmu::build_fmu(project)?;
            let python = venv::ensure_venv(project)?;
            ci_stage(project, &fmu, &python)
        }
        [] => Err(Failure::new("example: name one example: `cargo xtask example control`")),
        other => Err(Failure::new(format!(
            "example: unknown example {:?}; the examples are: control (and check: the test stage of the user commands)",
            other.join(" ")
        ))),
    }
}

/// Runs `examples/control.py`; returns its output folder.
fn run_control(project: &Project, fmu: &Path, python: &Path, extra: &[&str]) -> Result<PathBuf, Failure> {
    let out = project.target.join("example").join("control");
    util::create_dir(&out)?;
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
        util::create_dir(&dir)?;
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

fn check(ok: bool, what: impl FnOnce() -> String) -> Result<(), Failure> {
    if ok {
        Ok(())
    } else {
        Err(Failure::new(format!("users stage: {}", what())))
    }
}

/// Stage 7a: the paper's 36 cases through `sweep_grid` (the command's own code path),
/// the CSV read back and every row compared with the model crate run directly.
fn ci_sweep(project: &Project, fmu: &Path, python: &Path) -> Result<(), Failure> {
    let out = project.target.join("sweep");
    let grid = sweep::paper_grid();
    let (csv, wall) = sweep::sweep_grid(project, fmu, &grid, &out)?;
    let rows = sweep::read_csv(&csv)?;
    check(rows.len() == 36, || format!("{} has {} rows, expected the 36 cases of SPEC 8.3", csv.display(), rows.len()))?;
    let comm = crate::reference::fmpy_grid(0.0, grid.stop_time, grid.step);
    let mut worst: f64 = 0.0;
    for (row, case) in rows.iter().zip(&grid.cases) {
        check(row.case == *case, || format!("row {:?} is not the grid's case {:?}", row.case, case))?;
        let model = sweep::run_model_case(case, &comm, grid.stop_time)?;
        let dev = sweep::max_rel_dev(&row.values, &model, 1e-15);
        check(dev <= 1e-12, || {
            format!("case {}: the FMU's terminal state differs from the model crate's by {dev:e} relative", case.label())
        })?;
        worst = worst.max(dev);
    }
    // SPEC 6: the default case (d0 = 5 m, case 1) peaks at 3328.69 N.
    let default = &rows[6];
    check(default.case.d0 == 5.0 && (default.values[16] - 3328.69).abs() < 0.01, || {
        format!("d0 = 5 m, case 1: peak_blast_force {} N, SPEC 6 says 3328.69 N", default.values[16])
    })?;
    // The blast falls off with distance: on every ray the peak force decreases with d0.
    for i in 0..6 {
        let peaks: Vec<f64> = (0..6).map(|k| rows[6 * k + i].values[16]).collect();
        check(peaks.windows(2).all(|w| w[1] < w[0]), || format!("case {}: peak force not decreasing in d0: {peaks:?}", i + 1))?;
    }
    println!(
        "sweep: 36 rows, terminal states = model crate (largest relative deviation {worst:.1e}, allowed 1e-12); \
         {:.1} ms wall time",
        wall * 1e3
    );
    util::run(python_script(project, python, "sweep_plots.py").arg("--out").arg(&out).arg(&csv))
}

/// Stage 7b: `examples/control.py` and its recovery figures.
fn ci_control(project: &Project, fmu: &Path, python: &Path) -> Result<(), Failure> {
    let out = run_control(project, fmu, python, &[])?;
    let path = out.join("control.json");
    let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path)?)
        .map_err(|e| Failure::new(format!("{}: {e}", path.display())))?;
    let bounds = (doc["bounds"]["position_m"].as_f64(), doc["bounds"]["attitude_deg"].as_f64());
    check(bounds == (Some(0.1), Some(2.0)), || format!("control.json bounds {bounds:?}, expected 0.1 m and 2 deg"))?;
    let distances = doc["distances"].as_array().cloned().unwrap_or_default();
    let d0s: Vec<f64> = distances.iter().filter_map(|d| d["d0_m"].as_f64()).collect();
    check(d0s == [5.0, 2.5], || format!("control.json covers d0 = {d0s:?}, expected 5 and 2.5 m"))?;
    for d in &distances {
        let d0 = d["d0_m"].as_f64().unwrap_or(f64::NAN);
        check(d["replay_from_snapshot_bit_exact"] == true, || {
            format!("d0 = {d0} m: the nominal replay from fmi2SetFMUstate did not repeat the first run bit for bit")
        })?;
        // The blast in the closed loop (t_det = 1 s) loads the vehicle as the open-loop
        // sweep case at t_det = 0 does: same peak force (thrust differs by < 1e-12 N).
        let case = sweep::Case { d0, theta_b: 90.0, phi_b: 150.0, w: 10.0, c_d: 0.47, rho: 1.225 };
        let comm = crate::reference::fmpy_grid(0.0, 0.02, 1e-4);
        let model = sweep::run_model_case(&case, &comm, 0.02)?;
        for (name, run) in d["runs"].as_object().into_iter().flatten() {
            let num = |k: &str| run[k].as_f64().unwrap_or(f64::NAN);
            check(num("hover_error_before_blast_m") < 1e-9 && num("attitude_error_before_blast_deg") < 1e-6, || {
                format!("d0 = {d0} m, {name}: hover not held before the blast ({} m, {} deg)",
                    num("hover_error_before_blast_m"), num("attitude_error_before_blast_deg"))
            })?;
            check(num("final_position_error_m") <= 0.1 && num("final_attitude_error_deg") <= 2.0, || {
                format!("d0 = {d0} m, {name}: final errors {} m / {} deg exceed 0.1 m / 2 deg",
                    num("final_position_error_m"), num("final_attitude_error_deg"))
            })?;
            check(run["settling_time_s"].is_number(), || format!("d0 = {d0} m, {name}: never settled within the bounds"))?;
            let rel = (num("peak_blast_force_N") - model[16]).abs() / model[16];
            check(rel < 1e-6, || {
                format!("d0 = {d0} m, {name}: closed-loop peak blast force {} N, open-loop model {} N", num("peak_blast_force_N"), model[16])
            })?;
            // No controller undoes the blast's impulse: the excursion at least covers
            // the climb that gravity alone must stop.
            check(num("max_position_error_m") >= num("least_climb_to_stop_m"), || {
                format!("d0 = {d0} m, {name}: max error {} m below the physical least climb {} m",
                    num("max_position_error_m"), num("least_climb_to_stop_m"))
            })?;
        }
    }
    println!("control: both stand-offs, three gain sets: back within 0.1 m and 2 deg, replay bit-exact");
    Ok(())
}

/// Stage 7c: the cross-check folders and fmpy's validator.
fn ci_crosscheck(project: &Project, fmu: &Path, python: &Path) -> Result<(), Failure> {
    let root = project.target.join("crosscheck");
    let report = write_and_validate_crosscheck(project, fmu, python, &root)?;
    let reports = report.as_array().cloned().unwrap_or_default();
    check(reports.len() == 2, || format!("validator reported {} folders, expected 2", reports.len()))?;
    for r in &reports {
        let problems = r["problems"].as_array().map_or(1, |p| p.len());
        let dev = r["max_rel_deviation_from_ref"].as_f64().unwrap_or(f64::INFINITY);
        check(problems == 0 && dev <= 1e-8, || {
            format!("{}: {problems} problem(s), fmpy's run deviates {dev:e} relative from the reference (allowed 1e-8)", r["model_dir"])
        })?;
    }
    println!("crosscheck: both folders pass fmpy's validator; fmpy's runs equal the references to 1e-8");
    Ok(())
}

/// The checks `cargo xtask test` runs for these commands (bounded for CI: about a
/// minute on 2 cores).
pub fn ci_stage(project: &Project, fmu: &Path, python: &Path) -> Result<(), Failure> {
    ci_sweep(project, fmu, python)?;
    ci_crosscheck(project, fmu, python)?;
    ci_control(project, fmu, python)
}
