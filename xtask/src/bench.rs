//! `cargo xtask bench`: the model benchmark (the `model` bench target: medians over
//! interleaved rounds into `target/bench/model.json`), then what the FMU costs a host,
//! merged into the same file under `"fmu"`:
//!
//! * fmi2DoStep through the Rust importer (`quadblast-host bench`: the default
//!   experiment's 900 steps of 1e-4 s, the loop timed, median of 30 runs, the terminal
//!   state checked against the model crate);
//! * the share of fmpy's `simulate_fmu` wall time spent inside the FMU
//!   (`tests/python/bench_fmpy.py`, which times every ctypes FMI call of fmpy's
//!   FMU2Slave during `simulate_fmu` of the default experiment).

use crate::util::{self, Failure, Project};
use crate::{fmu, libclang, tools, venv};
use serde_json::{json, Value};
use std::path::Path;

/// Runs for the medians.
const RUNS: usize = 30;

/// Reads `path` as a JSON object (empty if missing), sets `key`, writes it back.
pub fn merge_json(path: &Path, key: &str, value: Value) -> Result<Value, Failure> {
    let mut doc = match std::fs::read_to_string(path) {
        Ok(text) => serde_json::from_str::<Value>(&text)
            .map_err(|e| Failure::new(format!("{} is not valid JSON: {e}", path.display())))?,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => json!({}),
        Err(e) => return Err(e.into()),
    };
    let Some(obj) = doc.as_object_mut() else {
        return Err(Failure::new(format!("{} does not hold a JSON object", path.display())));
    };
    obj.insert(key.to_string(), value);
    if let Some(dir) = path.parent() {
        util::create_dir(dir)?;
    }
    let text = serde_json::to_string_pretty(&doc).map_err(|e| Failure::new(e.to_string()))?;
    std::fs::write(path, text + "\n")?;
    Ok(doc)
}

fn num(v: &Value) -> String {
    match v.as_f64() {
        Some(x) if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e6) => format!("{x:.3e}"),
        Some(x) => format!("{x:.3}"),
        None => "-".into(),
    }
}

/// `cargo xtask bench --sweep`: open-loop cases per second per core, 10^4 cases of the
/// default experiment, through Dask (python/quadblast_sweep on a local cluster) against
/// the Rust engine (`quadblast-host sweep`) and a serial fmpy loop; then 16 closed-loop
/// flights and the survival example's wall time. Written to `target/bench/sweep.json`.
pub fn bench_sweep(project: &Project, args: &[String]) -> Result<(), Failure> {
    let fmu = fmu::build_fmu(project, false)?;
    let python = venv::ensure_venv(project)?;
    let host = tools::host(project)?.get_program().to_owned();
    let out = project.target.join("bench").join("sweep.json");
    util::create_dir(out.parent().unwrap_or(&project.target))?;
    util::banner("bench --sweep: Dask against the Rust engine, open and closed loop");
    let mut cmd = std::process::Command::new(&python);
    cmd.arg(project.root.join("tests/python/bench_sweep.py"))
        .arg("--fmu")
        .arg(&fmu)
        .arg("--rust-host")
        .arg(&host)
        .args(["--cases", "10000", "--closed-loop", "16", "--survival", "--out"])
        .arg(&out)
        .args(args)
        .env("MPLBACKEND", "Agg")
        .current_dir(&project.root);
    util::run(&mut cmd)
}

pub fn bench(project: &Project, args: &[String]) -> Result<(), Failure> {
    if args.first().is_some_and(|a| a == "--sweep") {
        return bench_sweep(project, &args[1..]);
    }
    if !args.is_empty() {
        return Err(Failure::new(format!("bench: unexpected {:?}; usage: cargo xtask bench [--sweep]", args.join(" "))));
    }
    libclang::ensure(project)?;
    util::banner("bench 1/3: cargo bench --bench model");
    util::run(project.cargo().args(["bench", "-p", "quadblast", "--bench", "model"]))?;

    util::banner("bench 2/3: the FMU through the Rust importer (fmi crate)");
    let fmu = fmu::build_fmu(project, false)?;
    let importer_json = project.target.join("bench").join("importer.json");
    let (fmu_arg, out_arg, runs) = (fmu.display().to_string(), importer_json.display().to_string(), RUNS.to_string());
    tools::run_host(project, &["bench", fmu_arg.as_str(), out_arg.as_str(), runs.as_str()])?;
    let importer = util::read_json(&importer_json)?;

    util::banner("bench 3/3: share of fmpy simulate_fmu wall time inside the FMU");
    let python = venv::ensure_venv(project)?;
    let fmpy_json = project.target.join("bench").join("fmpy.json");
    util::run(
        std::process::Command::new(&python)
            .arg(project.root.join("tests/python/bench_fmpy.py"))
            .arg("--fmu")
            .arg(&fmu)
            .arg("--runs")
            .arg(RUNS.to_string())
            .arg("--json")
            .arg(&fmpy_json)
            .current_dir(&project.root),
    )?;
    let fmpy = util::read_json(&fmpy_json)?;

    let value = json!({
        "description": "FMU cost for hosts (cargo xtask bench): default experiment, 900 doSteps of 1e-4 s",
        "rust_importer": importer,
        "fmpy": fmpy,
    });
    let path = project.target.join("bench").join("model.json");
    let doc = merge_json(&path, "fmu", value)?;
    let f = &doc["fmu"];
    let (r, p) = (&f["rust_importer"], &f["fmpy"]);
    println!("\n{:<62} {:>12}", "FMU benchmark (median over runs)", "value");
    println!("{}", "-".repeat(75));
    let rows = [
        ("µs per fmi2DoStep, h = 1e-4 s, Rust importer (target <= 2)", &r["us_per_do_step"]["median"]),
        ("µs per fmi2DoStep + fmi2GetReal(all outputs)", &r["us_per_do_step_and_get_all_outputs"]["median"]),
        ("fmpy simulate_fmu wall time, default experiment [s]", &p["simulate_fmu_wall_s"]["median"]),
        ("  of which inside FMI calls (ctypes calls timed) [s]", &p["inside_fmu_s"]["median"]),
        ("  share inside the FMU", &p["share_inside_fmu"]["median"]),
        ("  share, simulation loop only (FMU pre-extracted) ", &p["loop_only"]["share_inside_fmu"]["median"]),
        ("  fmpy overhead per communication step [µs]", &p["fmpy_us_per_step_outside_fmu"]["median"]),
    ];
    for (label, v) in rows {
        println!("{label:<62} {:>12}", num(v));
    }
    println!("\nmerged into {} (key \"fmu\")", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merge_keeps_other_keys() {
        let dir = std::env::temp_dir().join(format!("xtask-merge-{}", std::process::id()));
        let path = dir.join("model.json");
        let _ = std::fs::remove_dir_all(&dir);
        merge_json(&path, "model", json!({"a": 1})).unwrap();
        let doc = merge_json(&path, "fmu", json!({"b": 2})).unwrap();
        assert_eq!(doc["model"]["a"], 1);
        assert_eq!(doc["fmu"]["b"], 2);
        let doc = merge_json(&path, "fmu", json!({"b": 3})).unwrap();
        assert_eq!(doc["fmu"]["b"], 3);
        assert_eq!(doc["model"]["a"], 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn numbers_print() {
        assert_eq!(num(&json!(1.23456)), "1.235");
        assert_eq!(num(&json!(0.0001234)), "1.234e-4");
        assert_eq!(num(&Value::Null), "-");
    }
}
