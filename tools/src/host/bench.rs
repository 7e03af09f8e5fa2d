//! The cost of fmi2DoStep for a host, through the Rust importer (no Python): the
//! packaged FMU is imported once; each run instantiates it, initialises the default
//! experiment (stop time 0.09 s, no tolerance) and makes the 900 communication steps
//! of h = 1e-4 s on fmpy's grid. Only the loop of fmi2DoStep calls is timed; µs per
//! doStep = loop time / 900, median over the runs. A second loop also reads all
//! outputs with one fmi2GetReal after each step, as a host that records does. The
//! terminal state of every run is checked against the model crate run directly.

use super::check::{compare_terminal, model_terminal, run};
use super::{import, value_references};
use crate::grid::{fmpy_grid, output_names};
use quadblast::variables::DEFAULT_STOP_TIME as STOP;
use serde_json::{json, Value};
use std::path::Path;

const H: f64 = 1e-4;

fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Median, minimum and maximum of timed samples, as JSON.
pub fn stats(v: &[f64]) -> Value {
    json!({
        "median": median(v),
        "min": v.iter().copied().fold(f64::INFINITY, f64::min),
        "max": v.iter().copied().fold(0.0, f64::max),
    })
}

/// `runs` timed runs of each loop; the figures as JSON.
pub fn importer_bench(fmu: &Path, runs: usize) -> crate::Result<Value> {
    let import = import(fmu)?;
    let grid = fmpy_grid(0.0, STOP, H);
    let names = output_names();
    let vrs = value_references(&import, &names)?;
    let expected = model_terminal(&grid)?;
    // Warm-up (page faults, caches), then the timed runs, the two loops alternating.
    run(&import, &grid, &vrs, false)?;
    let (mut plain, mut with_get) = (Vec::with_capacity(runs), Vec::with_capacity(runs));
    let mut worst: f64 = 0.0;
    for _ in 0..runs.max(1) {
        for (read, sink) in [(false, &mut plain), (true, &mut with_get)] {
            let (secs, values) = run(&import, &grid, &vrs, read)?;
            sink.push(secs / grid.len() as f64 * 1e6);
            worst = worst.max(compare_terminal(&names, &values, &expected)?);
        }
    }
    Ok(json!({
        "importer": "fmi crate 0.8 (Rust), no Python",
        "runs": plain.len(),
        "steps_per_run": grid.len(),
        "step_size_s": H,
        "us_per_do_step": stats(&plain),
        "us_per_do_step_and_get_all_outputs": stats(&with_get),
        "outputs_read": names.len(),
        "target_us_per_do_step": 2.0,
        "terminal_state_max_rel_deviation_from_model_crate": worst,
    }))
}

#[cfg(test)]
mod tests {
    #[test]
    fn median_odd_even() {
        assert_eq!(super::median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(super::median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
    }
}
