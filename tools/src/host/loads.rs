//! QuadBlastLoads in the Rust importer: the stage-2 check of `cargo xtask test` and
//! the doStep benchmark, as for QuadBlast ([`super::check`], [`super::bench`]), with
//! the pose set before every step as a host's rigid body sets it.
//!
//! The pose is the default scenario's start moving as the flight moves after the
//! pulse (vy 1.4, vz -2.3 m/s) and rolling at 1.4 rad/s: the start pose extrapolated
//! to each communication point, so that every step's inputs are those of one motion.

use super::check::compare_terminal;
use super::{import, value_references};
use crate::grid::{fmpy_grid, loads_output_names};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiInstance;
use quadblast::model::loads::{LoadsRun, Pose, INPUT_NAMES};
use quadblast::model::Parameters;
use quadblast::variables::{DEFAULT_STOP_TIME as STOP, LOADS_INPUT_START};
use serde_json::{json, Value};
use std::path::Path;
use std::time::Instant;

fn fmi_err(what: &str, e: impl std::fmt::Display) -> String {
    format!("Rust importer (QuadBlastLoads): {what}: {e}")
}

/// The motion fed as inputs: its pose at t = 0.
fn start_pose() -> crate::Result<Pose> {
    let mut u = LOADS_INPUT_START;
    u[4] = 1.4;
    u[5] = -2.3;
    u[10] = 1.4;
    Pose::from_inputs(&u).map_err(|e| e.to_string())
}

/// The inputs at time t: the start pose extrapolated to t.
fn inputs_at(pose: &Pose, t: f64) -> [f64; 13] {
    let y = pose.state_after(t);
    std::array::from_fn(|i| y[i])
}

/// One run on `grid` through the importer, the pose set before every step: the seconds
/// in the loop of fmi2SetReal and fmi2DoStep, and the terminal outputs (`out`).
fn run(import: &Fmi2Import, grid: &[(f64, f64)], pose_vrs: &[u32], out: &[u32]) -> crate::Result<(f64, Vec<f64>)> {
    let pose = start_pose()?;
    let inputs: Vec<[f64; 13]> = grid.iter().map(|&(t, _)| inputs_at(&pose, t)).collect();
    let mut inst: InstanceCS = import.instantiate_cs("loads", false, false).map_err(|e| fmi_err("fmi2Instantiate", e))?;
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, Some(STOP)).map_err(|e| fmi_err("fmi2EnterInitializationMode", e))?;
    FmiInstance::exit_initialization_mode(&mut inst).map_err(|e| fmi_err("fmi2ExitInitializationMode", e))?;
    let start = Instant::now();
    for (&(t, h), u) in grid.iter().zip(&inputs) {
        Common::set_real(&mut inst, pose_vrs, u).map_err(|e| fmi_err("fmi2SetReal", e))?;
        inst.do_step(t, h, true).map_err(|e| fmi_err(&format!("fmi2DoStep({t}, {h})"), e))?;
    }
    let elapsed = start.elapsed().as_secs_f64();
    let mut values = vec![0.0; out.len()];
    Common::get_real(&mut inst, out, &mut values).map_err(|e| fmi_err("fmi2GetReal", e))?;
    FmiInstance::terminate(&mut inst).map_err(|e| fmi_err("fmi2Terminate", e))?;
    Ok((elapsed, values))
}

/// The loads' model run directly on `grid` with the same inputs: the terminal outputs
/// in table order.
fn model_terminal(grid: &[(f64, f64)]) -> crate::Result<Vec<f64>> {
    let pose = start_pose()?;
    let mut r = LoadsRun::new(&Parameters::default(), 0.0, Some(&pose)).map_err(|e| e.to_string())?;
    for &(t, h) in grid {
        let p = Pose::from_inputs(&inputs_at(&pose, t)).map_err(|e| e.to_string())?;
        r.advance(&p, h).map_err(|e| format!("the loads' model at t = {t}: {e}"))?;
    }
    Ok(crate::grid::loads_output_values(&r.outputs()).into_iter().map(|p| p.1).collect())
}

/// The check; returns the lines to print.
pub fn loads_importer_check(fmu: &Path) -> crate::Result<Vec<String>> {
    let import = import(fmu)?;
    let names = loads_output_names();
    let out = value_references(&import, &names)?;
    let pose_vrs = value_references(&import, &INPUT_NAMES)?;
    let mut worst: f64 = 0.0;
    let mut lines = Vec::new();
    for (label, grid) in [("900 steps of 1e-4 s", fmpy_grid(0.0, STOP, 1e-4)), ("one step of 0.09 s", vec![(0.0, STOP)])] {
        let expected = model_terminal(&grid)?;
        let (_, first) = run(&import, &grid, &pose_vrs, &out)?;
        let (_, second) = run(&import, &grid, &pose_vrs, &out)?;
        if first != second {
            return Err(format!("Rust importer: two runs of QuadBlastLoads in fresh instances differ ({label})"));
        }
        worst = worst.max(compare_terminal(&names, &first, &expected)?);
        lines.push(format!("Rust importer (fmi crate), QuadBlastLoads on a moving pose, {label}: terminal outputs = model crate"));
    }
    lines.push(format!("  largest relative deviation over the {} outputs: {worst:.2e} (allowed 1e-12, absolute floor 1e-15)", names.len()));
    Ok(lines)
}

/// µs per fmi2SetReal (the 13 pose inputs) + fmi2DoStep at h = 1e-4 s over the default
/// 90 ms (the pulse included), median over `runs` runs; and the same at 1e-3 s.
pub fn loads_importer_bench(fmu: &Path, runs: usize) -> crate::Result<Value> {
    let import = import(fmu)?;
    let names = loads_output_names();
    let out = value_references(&import, &names)?;
    let pose_vrs = value_references(&import, &INPUT_NAMES)?;
    let mut figures = serde_json::Map::new();
    for (key, h) in [("h_1e-4", 1e-4), ("h_1e-3", 1e-3)] {
        let grid = fmpy_grid(0.0, STOP, h);
        let expected = model_terminal(&grid)?;
        run(&import, &grid, &pose_vrs, &out)?;
        let mut us = Vec::with_capacity(runs);
        for _ in 0..runs.max(1) {
            let (secs, values) = run(&import, &grid, &pose_vrs, &out)?;
            compare_terminal(&names, &values, &expected)?;
            us.push(secs / grid.len() as f64 * 1e6);
        }
        figures.insert(
            key.to_string(),
            json!({
                "step_size_s": h,
                "steps_per_run": grid.len(),
                "us_per_set_real_and_do_step": super::bench::stats(&us),
            }),
        );
    }
    Ok(json!({
        "importer": "fmi crate 0.8 (Rust), no Python",
        "model": "QuadBlastLoads, the pose set before every step (13 inputs), the default 90 ms with the pulse",
        "runs": runs.max(1),
        "steps": Value::Object(figures),
    }))
}
