//! `cargo xtask bench`: the model benchmark (the `model` bench target), then what the
//! FMU costs a host, merged into `target/bench/model.json` under `"fmu"`.
//!
//! * **doStep through the Rust importer** (the `fmi` crate, no Python): the packaged
//!   FMU is imported once; each run instantiates it, initialises the default
//!   experiment (stop time 0.09 s, no tolerance) and makes the 900 communication
//!   steps of h = 1e-4 s on fmpy's grid. Only the loop of `fmi2DoStep` calls is timed
//!   (one `Instant` pair per run, so the timer costs nothing per step); µs per doStep
//!   = loop time / 900, median over the runs. A second loop also reads all 37
//!   outputs with one `fmi2GetReal` after each step, as a host that records does. The
//!   terminal state of every run is checked against the model crate run directly.
//! * **Share of fmpy's `simulate_fmu` wall time spent inside the FMU**: measured by
//!   `tests/python/bench_fmpy.py`, which wraps every ctypes FMI function of fmpy's
//!   `FMU2Slave` with a `perf_counter_ns` pair and sums the time spent in them during
//!   `simulate_fmu` of the default experiment at output_interval 1e-4 (see that file).

use crate::reference;
use crate::util::{self, Failure, Project};
use crate::{fmu, venv};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiInstance;
use quadblast::model::{Parameters, Simulation};
use serde_json::{json, Value};
use std::path::Path;
use std::time::Instant;

/// Runs for the medians (issue 3 asks for at least 20).
const RUNS: usize = 30;
const STOP: f64 = 0.09;
const H: f64 = 1e-4;

/// Whether the workspace defines a bench target `model` (in package quadblast).
fn has_model_bench(project: &Project) -> Result<bool, Failure> {
    let text = util::output(project.cargo().args([
        "metadata",
        "--no-deps",
        "--format-version",
        "1",
        "--offline",
    ]))
    .or_else(|_| util::output(project.cargo().args(["metadata", "--no-deps", "--format-version", "1"])))?;
    let meta: Value =
        serde_json::from_str(&text).map_err(|e| Failure::new(format!("cargo metadata: {e}")))?;
    let found = meta["packages"].as_array().into_iter().flatten().any(|pkg| {
        pkg["targets"].as_array().into_iter().flatten().any(|t| {
            t["name"] == "model"
                && t["kind"].as_array().is_some_and(|k| k.iter().any(|k| k == "bench"))
        })
    });
    Ok(found)
}

fn fmi_err(what: &str, e: impl std::fmt::Display) -> Failure {
    Failure::new(format!("Rust importer: {what}: {e}"))
}

/// Value references of the 37 outputs, in [`reference::outputs_by_name`] order.
fn output_vrs() -> Result<Vec<(&'static str, u32)>, Failure> {
    reference::outputs_by_name(&Default::default())
        .into_iter()
        .map(|(name, _)| {
            quadblast::variables::by_name(name)
                .map(|v| (name, v.vr))
                .ok_or_else(|| Failure::new(format!("no FMU variable named {name}")))
        })
        .collect()
}

/// One run through the importer: returns (seconds in the step loop, terminal outputs).
fn importer_run(
    import: &Fmi2Import,
    grid: &[(f64, f64)],
    vrs: &[u32],
    read_outputs: bool,
) -> Result<(f64, Vec<f64>), Failure> {
    let mut inst: InstanceCS = import
        .instantiate_cs("bench", false, false)
        .map_err(|e| fmi_err("fmi2Instantiate", e))?;
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, Some(STOP))
        .map_err(|e| fmi_err("fmi2SetupExperiment/fmi2EnterInitializationMode", e))?;
    FmiInstance::exit_initialization_mode(&mut inst)
        .map_err(|e| fmi_err("fmi2ExitInitializationMode", e))?;
    let mut values = vec![0.0; vrs.len()];
    let start = Instant::now();
    if read_outputs {
        for &(t, h) in grid {
            inst.do_step(t, h, true).map_err(|e| fmi_err(&format!("fmi2DoStep({t}, {h})"), e))?;
            Common::get_real(&mut inst, vrs, &mut values).map_err(|e| fmi_err("fmi2GetReal", e))?;
        }
    } else {
        for &(t, h) in grid {
            inst.do_step(t, h, true).map_err(|e| fmi_err(&format!("fmi2DoStep({t}, {h})"), e))?;
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    Common::get_real(&mut inst, vrs, &mut values).map_err(|e| fmi_err("fmi2GetReal", e))?;
    FmiInstance::terminate(&mut inst).map_err(|e| fmi_err("fmi2Terminate", e))?;
    Ok((elapsed, values))
}

/// The largest relative deviation of `values` from `expected` (37 outputs by name)
/// among those that differ by more than the 1e-15 absolute floor; fails beyond 1e-12
/// relative.
fn compare_terminal(
    named: &[(&'static str, u32)],
    values: &[f64],
    expected: &[f64],
) -> Result<f64, Failure> {
    let mut worst: f64 = 0.0;
    for ((name, _), (&got, &want)) in named.iter().zip(values.iter().zip(expected)) {
        let diff = (got - want).abs();
        let scale = want.abs().max(got.abs());
        if !(diff <= 1e-12 * scale || diff <= 1e-15) {
            return Err(Failure::new(format!(
                "Rust importer: terminal {name} = {got:e} differs from the model crate's {want:e}"
            )));
        }
        if diff > 1e-15 {
            worst = worst.max(diff / scale);
        }
    }
    Ok(worst)
}

/// The model crate run directly on `grid` (default experiment): terminal outputs.
fn model_terminal(grid: &[(f64, f64)]) -> Result<Vec<f64>, Failure> {
    let mut sim = Simulation::new(&Parameters::default(), 0.0, [4.905; 4], None, Some(STOP))
        .map_err(|e| Failure::new(format!("model: {e}")))?;
    for &(_, h) in grid {
        sim.advance(h).map_err(|e| Failure::new(format!("model: {e}")))?;
    }
    Ok(reference::outputs_by_name(&sim.outputs()).iter().map(|p| p.1).collect())
}

/// `cargo xtask test`, stage 2: the packaged FMU in a Rust host (the `fmi` crate):
/// the default experiment at h = 1e-4 s and in one step, each twice in fresh
/// instances (identical results), terminal state equal to the model crate run directly
/// (1e-12 relative).
pub fn importer_check(fmu: &Path) -> Result<(), Failure> {
    let import: Fmi2Import =
        fmi::import::from_path(fmu).map_err(|e| fmi_err(&format!("import {}", fmu.display()), e))?;
    let named = output_vrs()?;
    let vrs: Vec<u32> = named.iter().map(|p| p.1).collect();
    let mut worst: f64 = 0.0;
    for (label, grid) in [
        ("900 steps of 1e-4 s", reference::fmpy_grid(0.0, STOP, H)),
        ("one step of 0.09 s", vec![(0.0, STOP)]),
    ] {
        let expected = model_terminal(&grid)?;
        let (_, first) = importer_run(&import, &grid, &vrs, true)?;
        let (_, second) = importer_run(&import, &grid, &vrs, false)?;
        if first != second {
            return Err(Failure::new(format!(
                "Rust importer: two runs in fresh instances gave different terminal states ({label})"
            )));
        }
        worst = worst.max(compare_terminal(&named, &first, &expected)?);
        println!("Rust importer (fmi crate), default experiment, {label}: terminal state = model crate");
    }
    println!(
        "  largest relative deviation over the 37 outputs: {worst:.2e} (allowed 1e-12, absolute floor 1e-15)"
    );
    Ok(())
}

/// µs per doStep through the `fmi` crate (median, min, max over the runs; with and
/// without reading the outputs), and the largest relative deviation of the terminal
/// state from the model crate run directly.
fn importer_bench(fmu: &Path) -> Result<Value, Failure> {
    let import: Fmi2Import =
        fmi::import::from_path(fmu).map_err(|e| fmi_err(&format!("import {}", fmu.display()), e))?;
    let grid = reference::fmpy_grid(0.0, STOP, H);
    let named = output_vrs()?;
    let vrs: Vec<u32> = named.iter().map(|p| p.1).collect();

    // The model crate on the same grid, for the check.
    let expected = model_terminal(&grid)?;

    // Warm-up (page faults, caches), then the timed runs.
    importer_run(&import, &grid, &vrs, false)?;
    let mut plain = Vec::with_capacity(RUNS);
    let mut with_get = Vec::with_capacity(RUNS);
    let mut worst: f64 = 0.0;
    for _ in 0..RUNS {
        for (read, sink) in [(false, &mut plain), (true, &mut with_get)] {
            let (secs, values) = importer_run(&import, &grid, &vrs, read)?;
            sink.push(secs / grid.len() as f64 * 1e6);
            worst = worst.max(compare_terminal(&named, &values, &expected)?);
        }
    }
    let stats = |v: &[f64]| {
        json!({
            "median": util::median(v),
            "min": v.iter().copied().fold(f64::INFINITY, f64::min),
            "max": v.iter().copied().fold(0.0, f64::max),
        })
    };
    Ok(json!({
        "importer": "fmi crate 0.8 (Rust), no Python",
        "runs": RUNS,
        "steps_per_run": grid.len(),
        "step_size_s": H,
        "us_per_do_step": stats(&plain),
        "us_per_do_step_and_get_all_outputs": stats(&with_get),
        "target_us_per_do_step": 2.0,
        "terminal_state_max_rel_deviation_from_model_crate": worst,
    }))
}

/// The fmpy share, from `tests/python/bench_fmpy.py`.
fn fmpy_bench(project: &Project, fmu: &Path) -> Result<Value, Failure> {
    let python = venv::ensure_venv(project)?;
    let out = project.target.join("bench").join("fmpy.json");
    util::run(
        std::process::Command::new(&python)
            .arg(project.root.join("tests/python/bench_fmpy.py"))
            .arg("--fmu")
            .arg(fmu)
            .arg("--runs")
            .arg(RUNS.to_string())
            .arg("--json")
            .arg(&out)
            .current_dir(&project.root),
    )?;
    let text = std::fs::read_to_string(&out)?;
    serde_json::from_str(&text).map_err(|e| Failure::new(format!("{}: {e}", out.display())))
}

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
        std::fs::create_dir_all(dir)?;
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

pub fn bench(project: &Project) -> Result<(), Failure> {
    util::banner("bench 1/3: cargo bench --bench model");
    if has_model_bench(project)? {
        util::run(project.cargo().args(["bench", "--bench", "model"]))?;
    } else {
        println!(
            "no bench target `model` in the workspace yet (benches/model.rs with [[bench]] name = \"model\", \
             harness = false in the root Cargo.toml): skipping the model benchmark"
        );
    }

    util::banner("bench 2/3: the FMU through the Rust importer (fmi crate)");
    let fmu = fmu::build_fmu(project)?;
    let importer = importer_bench(&fmu)?;

    util::banner("bench 3/3: share of fmpy simulate_fmu wall time inside the FMU");
    let fmpy = fmpy_bench(project, &fmu)?;

    let value = json!({
        "description": "FMU cost for hosts (cargo xtask bench): default experiment, 900 doSteps of 1e-4 s",
        "rust_importer": importer,
        "fmpy": fmpy,
    });
    let path = project.target.join("bench").join("model.json");
    let doc = merge_json(&path, "fmu", value)?;
    let f = &doc["fmu"];
    let r = &f["rust_importer"];
    let p = &f["fmpy"];
    println!("\n{:<62} {:>12}", "FMU benchmark (median over runs)", "value");
    println!("{}", "-".repeat(75));
    let rows = [
        ("µs per fmi2DoStep, h = 1e-4 s, Rust importer (target <= 2)", &r["us_per_do_step"]["median"]),
        ("µs per fmi2DoStep + fmi2GetReal(37 outputs)", &r["us_per_do_step_and_get_all_outputs"]["median"]),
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
