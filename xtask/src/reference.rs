//! The model crate run directly (no FMI), as the reference the Python suite compares
//! the FMU with: `target/fmu/reference.json`.
//!
//! The default experiment (start 0, stop 0.09 s, default parameters, hover thrust,
//! stop time given, no tolerance) is advanced on the communication grid fmpy's
//! `simulate_fmu` uses for a given `output_interval` (t_n = start + n * interval, the
//! last step cut at the stop time, `math.isclose` with rel_tol 1e-9), and in one step.

use crate::util::{Failure, Project};
use quadblast::model::{Outputs, Parameters, Simulation};
use serde_json::{json, Map, Value};
use std::path::PathBuf;

const START: f64 = 0.0;
const STOP: f64 = 0.09;
const HOVER: [f64; 4] = [4.905; 4];

/// Python's `math.isclose(a, b)` with its defaults (rel_tol 1e-9, abs_tol 0).
fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// The (t, h) pairs of fmpy's co-simulation loop for `interval`.
pub fn fmpy_grid(start: f64, stop: f64, interval: f64) -> Vec<(f64, f64)> {
    let mut steps = Vec::new();
    let mut t = start;
    let mut n: u64 = 0;
    loop {
        if t > stop || isclose(t, stop) {
            break;
        }
        let mut next = start + (n + 1) as f64 * interval;
        if next > stop && !isclose(next, stop) {
            next = stop;
        }
        steps.push((t, next - t));
        t = next;
        n += 1;
    }
    steps
}

/// Every SPEC 8.2 output by name.
pub fn outputs_by_name(o: &Outputs) -> Vec<(&'static str, f64)> {
    let mut v = vec![
        ("x", o.x),
        ("y", o.y),
        ("z", o.z),
        ("vx", o.vx),
        ("vy", o.vy),
        ("vz", o.vz),
        ("roll", o.roll),
        ("pitch", o.pitch),
        ("yaw", o.yaw),
        ("p", o.p),
        ("q", o.q),
        ("r", o.r),
        ("qw", o.qw),
        ("qx", o.qx),
        ("qy", o.qy),
        ("qz", o.qz),
    ];
    let triples: [(&[&'static str; 3], [f64; 3]); 6] = [
        (&["blast_force_x", "blast_force_y", "blast_force_z"], o.blast_force),
        (&["blast_moment_x", "blast_moment_y", "blast_moment_z"], o.blast_moment),
        (&["drag_force_x", "drag_force_y", "drag_force_z"], o.drag_force),
        (&["drag_moment_x", "drag_moment_y", "drag_moment_z"], o.drag_moment),
        (&["blast_impulse_x", "blast_impulse_y", "blast_impulse_z"], o.blast_impulse),
        (&["wind_x", "wind_y", "wind_z"], o.wind),
    ];
    for (names, values) in triples {
        for (name, value) in names.iter().zip(values) {
            v.push((name, value));
        }
    }
    v.push(("peak_blast_force", o.peak_blast_force));
    v.push(("peak_blast_moment", o.peak_blast_moment));
    v.push(("overpressure", o.overpressure));
    v
}

fn run(steps: &[(f64, f64)]) -> Result<(f64, Outputs), Failure> {
    let mut sim = Simulation::new(&Parameters::default(), START, HOVER, None, Some(STOP))
        .map_err(|e| Failure::new(format!("reference run: cannot set up the default scenario: {e}")))?;
    for &(t, h) in steps {
        sim.advance(h)
            .map_err(|e| Failure::new(format!("reference run: advance({h}) at t = {t} failed: {e}")))?;
    }
    Ok((sim.time(), sim.outputs()))
}

fn record(time: f64, outputs: &Outputs, steps: usize) -> Value {
    let mut map = Map::new();
    for (name, value) in outputs_by_name(outputs) {
        map.insert(name.to_string(), json!(value));
    }
    json!({ "time": time, "steps": steps, "outputs": Value::Object(map) })
}

/// Writes `target/fmu/reference.json`; returns its path.
pub fn write_reference(project: &Project) -> Result<PathBuf, Failure> {
    let mut runs = Map::new();
    for (key, interval) in [("1e-4", 1e-4), ("1e-3", 1e-3), ("7.3e-4", 7.3e-4)] {
        let steps = fmpy_grid(START, STOP, interval);
        let (t, o) = run(&steps)?;
        runs.insert(key.to_string(), record(t, &o, steps.len()));
    }
    let (t, o) = run(&[(START, STOP - START)])?;
    runs.insert("single_step".to_string(), record(t, &o, 1));

    let doc = json!({
        "description": "quadblast::model::Simulation run directly (no FMI): default parameters, \
                        hover thrust 4.905 N, start 0, stop time 0.09 s given, no tolerance; \
                        keys are fmpy output intervals (fmpy's communication grid) or single_step",
        "start_time": START,
        "stop_time": STOP,
        "runs": Value::Object(runs),
    });
    let dir = project.target.join("fmu");
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("reference.json");
    let text = serde_json::to_string_pretty(&doc).map_err(|e| Failure::new(e.to_string()))?;
    std::fs::write(&path, text + "\n")?;
    println!("wrote {} (the model crate run directly, for the Python suite)", path.display());
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_ends_at_stop() {
        for interval in [1e-4, 1e-3, 7.3e-4, 0.09, 0.05] {
            let steps = fmpy_grid(0.0, 0.09, interval);
            let (t, h) = *steps.last().unwrap();
            assert!(isclose(t + h, 0.09), "{interval}: ends at {}", t + h);
            assert!(steps.iter().all(|&(_, h)| h > 0.0));
        }
        assert_eq!(fmpy_grid(0.0, 0.09, 1e-4).len(), 900);
        assert_eq!(fmpy_grid(0.0, 0.09, 1e-3).len(), 90);
        assert_eq!(fmpy_grid(0.0, 0.09, 7.3e-4).len(), 124);
        assert_eq!(fmpy_grid(0.0, 0.09, 0.09).len(), 1);
    }

    #[test]
    fn every_output_named_once() {
        let names: Vec<&str> = outputs_by_name(&Outputs::default()).iter().map(|p| p.0).collect();
        let mut sorted = names.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len());
        assert_eq!(names.len(), 37);
    }
}
