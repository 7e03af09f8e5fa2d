//! `cargo xtask sweep [FILE.json]`: a grid of blast cases run through the packaged FMU
//! with the Rust importer (the `fmi` crate), in parallel over the cores.
//!
//! A grid file is a JSON object; every key is optional:
//!
//! ```json
//! { "name": "paper",
//!   "d0": [2.5, 5, 7.5, 10, 12.5, 15],
//!   "cases": [[90, 150], [60, 120]],         // (theta_B, phi_B) pairs in degrees, or:
//!   "theta_B": [90], "phi_B": {"from": 90, "to": 150, "count": 3},  // every combination
//!   "W": [10], "C_D": [0.47], "rho": [1.225],
//!   "stop_time": 0.09, "step": 1e-4 }
//! ```
//!
//! A value is a number, a list of numbers, or a range `{"from", "to", "count"}` (evenly
//! spaced, both ends included) or `{"from", "to", "step"}`. `C_D` sets the body and the
//! motor drag coefficients together. The vehicle starts at
//! d0 (sin phi_B cos theta_B, sin phi_B sin theta_B, cos phi_B) from the charge at the
//! origin (SPEC 8.3), hovering; every other parameter keeps its default.

use crate::util::{Failure, Project};
use indicatif::{ProgressBar, ProgressStyle};
use quadblast::model::{paper_direction, Outputs, Parameters, Simulation, PAPER_STANDOFFS};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;


/// One case of a grid (angles in degrees).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    pub d0: f64,
    pub theta_b: f64,
    pub phi_b: f64,
    pub w: f64,
    pub c_d: f64,
    pub rho: f64,
}

impl Case {
    /// The model parameters of this case: defaults, charge at the origin, vehicle at
    /// d0 along the ray, hovering.
    pub fn parameters(&self) -> Parameters {
        Parameters {
            charge_mass: self.w,
            body_drag_coefficient: self.c_d,
            motor_drag_coefficient: self.c_d,
            air_density: self.rho,
            ..Parameters::default()
        }
        .on_ray(self.d0, self.theta_b, self.phi_b)
    }

    pub fn label(&self) -> String {
        format!(
            "d0 = {} m, theta_B = {} deg, phi_B = {} deg, W = {} kg, C_D = {}, rho = {} kg/m^3",
            self.d0, self.theta_b, self.phi_b, self.w, self.c_d, self.rho
        )
    }
}

/// A grid: its cases and the communication grid every case is run on.
#[derive(Debug, Clone)]
pub struct Grid {
    pub name: String,
    pub cases: Vec<Case>,
    pub stop_time: f64,
    pub step: f64,
}

/// The 36 cases of SPEC 8.3 (d0 outer, case inner).
pub fn paper_grid() -> Grid {
    let p = Parameters::default();
    let mut cases = Vec::new();
    for (d0, i) in quadblast::model::paper_grid() {
        let (theta_b, phi_b) = paper_direction(i);
        cases.push(Case { d0, theta_b, phi_b, w: p.charge_mass, c_d: p.body_drag_coefficient, rho: p.air_density });
    }
    Grid { name: "paper".into(), cases, stop_time: 0.09, step: 1e-4 }
}

/// The paper's Figure 14 grid: C_D and rho each 1.0, 1.1, ..., 1.5 times nominal, d0 = 5 m, case 1.
pub fn drag_grid() -> Grid {
    let p = Parameters::default();
    let (theta_b, phi_b) = paper_direction(1);
    let mut cases = Vec::new();
    for i in 0..6 {
        for j in 0..6 {
            cases.push(Case {
                d0: 5.0,
                theta_b,
                phi_b,
                w: p.charge_mass,
                c_d: p.body_drag_coefficient * (1.0 + 0.1 * i as f64),
                rho: p.air_density * (1.0 + 0.1 * j as f64),
            });
        }
    }
    Grid { name: "drag".into(), cases, stop_time: 0.09, step: 1e-4 }
}

fn bad(file: &str, key: &str, what: impl std::fmt::Display) -> Failure {
    Failure::new(format!("{file}: \"{key}\": {what}"))
}

/// A list of numbers from a JSON number, list or range object.
fn values(file: &str, key: &str, v: &Value) -> Result<Vec<f64>, Failure> {
    let num = |x: &Value, what: &str| -> Result<f64, Failure> {
        match x.as_f64() {
            Some(f) if f.is_finite() => Ok(f),
            _ => Err(bad(file, key, format!("{what} must be a finite number, got {x}"))),
        }
    };
    let out = match v {
        Value::Number(_) => vec![num(v, "the value")?],
        Value::Array(items) => items.iter().map(|x| num(x, "each list item")).collect::<Result<_, _>>()?,
        Value::Object(o) => {
            for k in o.keys() {
                if !["from", "to", "count", "step"].contains(&k.as_str()) {
                    return Err(bad(file, key, format!("unknown range key \"{k}\" (allowed: from, to, count or step)")));
                }
            }
            let from = num(o.get("from").ok_or_else(|| bad(file, key, "a range needs \"from\""))?, "\"from\"")?;
            let to = num(o.get("to").ok_or_else(|| bad(file, key, "a range needs \"to\""))?, "\"to\"")?;
            match (o.get("count"), o.get("step")) {
                (Some(c), None) => {
                    let n = c
                        .as_u64()
                        .filter(|&n| (1..=100_000).contains(&n))
                        .ok_or_else(|| bad(file, key, format!("\"count\" must be an integer in [1, 100000], got {c}")))?;
                    if n == 1 {
                        if from != to {
                            return Err(bad(file, key, "\"count\": 1 needs \"from\" equal to \"to\""));
                        }
                        vec![from]
                    } else {
                        (0..n).map(|i| from + (to - from) * i as f64 / (n - 1) as f64).collect()
                    }
                }
                (None, Some(s)) => {
                    let s = num(s, "\"step\"")?;
                    if s <= 0.0 || to < from {
                        return Err(bad(file, key, format!("\"step\" must be > 0 with \"to\" >= \"from\" (got from {from}, to {to}, step {s})")));
                    }
                    let n = ((to - from) / s + 1e-9).floor() as u64 + 1;
                    if n > 100_000 {
                        return Err(bad(file, key, format!("{n} values: at most 100000")));
                    }
                    (0..n).map(|i| from + s * i as f64).collect()
                }
                _ => return Err(bad(file, key, "a range needs exactly one of \"count\" and \"step\"")),
            }
        }
        other => return Err(bad(file, key, format!("expected a number, a list or a range object, got {other}"))),
    };
    if out.is_empty() {
        return Err(bad(file, key, "the list is empty"));
    }
    Ok(out)
}

/// Parses a grid file's text (`file` names it in messages).
pub fn parse_grid(file: &str, text: &str) -> Result<Grid, Failure> {
    let doc: Value = serde_json::from_str(text).map_err(|e| Failure::new(format!("{file}: not valid JSON: {e}")))?;
    let Some(obj) = doc.as_object() else {
        return Err(Failure::new(format!("{file}: expected a JSON object with keys d0, cases or theta_B/phi_B, W, C_D, rho")));
    };
    const KEYS: [&str; 11] = ["name", "d0", "cases", "theta_B", "phi_B", "W", "C_D", "rho", "stop_time", "step", "description"];
    for k in obj.keys() {
        if !KEYS.contains(&k.as_str()) {
            return Err(Failure::new(format!("{file}: unknown key \"{k}\" (allowed: {})", KEYS.join(", "))));
        }
    }
    let p = Parameters::default();
    let get = |key: &str, default: Vec<f64>| -> Result<Vec<f64>, Failure> {
        obj.get(key).map_or(Ok(default), |v| values(file, key, v))
    };
    let d0 = get("d0", PAPER_STANDOFFS.to_vec())?;
    let w = get("W", vec![p.charge_mass])?;
    let c_d = get("C_D", vec![p.body_drag_coefficient])?;
    let rho = get("rho", vec![p.air_density])?;
    let angles: Vec<(f64, f64)> = match obj.get("cases") {
        Some(cases) => {
            if obj.contains_key("theta_B") || obj.contains_key("phi_B") {
                return Err(Failure::new(format!("{file}: give either \"cases\" or \"theta_B\"/\"phi_B\", not both")));
            }
            let list = cases.as_array().filter(|a| !a.is_empty()).ok_or_else(|| {
                bad(file, "cases", "expected a non-empty list of [theta_B, phi_B] pairs in degrees")
            })?;
            list.iter()
                .map(|pair| match pair.as_array().map(|a| a.as_slice()) {
                    Some([t, f]) => match (t.as_f64(), f.as_f64()) {
                        (Some(t), Some(f)) if t.is_finite() && f.is_finite() => Ok((t, f)),
                        _ => Err(bad(file, "cases", format!("{pair} is not a pair of finite numbers"))),
                    },
                    _ => Err(bad(file, "cases", format!("{pair} is not a [theta_B, phi_B] pair"))),
                })
                .collect::<Result<_, _>>()?
        }
        None if obj.contains_key("theta_B") || obj.contains_key("phi_B") => {
            let theta = get("theta_B", vec![paper_direction(1).0])?;
            let phi = get("phi_B", vec![paper_direction(1).1])?;
            theta.iter().flat_map(|&t| phi.iter().map(move |&f| (t, f))).collect()
        }
        None => (1..=6).map(paper_direction).collect(),
    };
    let positive = |key: &str, v: &[f64], strict: bool| -> Result<(), Failure> {
        match v.iter().find(|&&x| if strict { x <= 0.0 } else { x < 0.0 }) {
            Some(x) => Err(bad(file, key, format!("{x} is not allowed (must be {} 0)", if strict { ">" } else { ">=" }))),
            None => Ok(()),
        }
    };
    positive("d0", &d0, true)?;
    positive("W", &w, true)?;
    positive("C_D", &c_d, false)?;
    positive("rho", &rho, false)?;
    let number = |key: &str, default: f64| -> Result<f64, Failure> {
        match obj.get(key) {
            None => Ok(default),
            Some(v) => match v.as_f64() {
                Some(x) if x.is_finite() && x > 0.0 => Ok(x),
                _ => Err(bad(file, key, format!("must be a number > 0, got {v}"))),
            },
        }
    };
    let stop_time = number("stop_time", 0.09)?;
    let step = number("step", 1e-4)?;
    if step > stop_time {
        return Err(bad(file, "step", format!("{step} s is longer than stop_time {stop_time} s")));
    }
    let mut cases = Vec::new();
    for &d in &d0 {
        for &(theta_b, phi_b) in &angles {
            for &w in &w {
                for &c in &c_d {
                    for &r in &rho {
                        cases.push(Case { d0: d, theta_b, phi_b, w, c_d: c, rho: r });
                    }
                }
            }
        }
    }
    if cases.len() > 1_000_000 {
        return Err(Failure::new(format!("{file}: {} cases: at most 1000000", cases.len())));
    }
    let name = match obj.get("name") {
        None => Path::new(file).file_stem().map_or("grid".into(), |s| s.to_string_lossy().into_owned()),
        Some(Value::String(s)) if !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') => s.clone(),
        Some(v) => return Err(bad(file, "name", format!("must be a non-empty string of letters, digits, _ or -, got {v}"))),
    };
    let grid = Grid { name, cases, stop_time, step };
    // Every case's parameters, checked before any FMU runs (names the case and the range).
    for c in &grid.cases {
        Simulation::new(&c.parameters(), 0.0, [quadblast::model::params::HOVER_THRUST; 4], None, Some(stop_time))
            .map_err(|e| Failure::new(format!("{file}: case {}: {e}", c.label())))?;
    }
    Ok(grid)
}

/// The result of one case: terminal outputs by SPEC 8.2 name.
#[derive(Debug, Clone)]
pub struct Row {
    pub case: Case,
    pub values: Vec<f64>,
}

/// The state columns of the CSV (SPEC 8.2 names), then the load columns.
pub const STATE_COLUMNS: [&str; 16] =
    ["x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "p", "q", "r", "qw", "qx", "qy", "qz"];
pub const LOAD_COLUMNS: [&str; 3] = ["peak_blast_force", "peak_blast_moment", "blast_impulse"];
pub const CASE_COLUMNS: [&str; 6] = ["d0", "theta_B", "phi_B", "W", "C_D", "rho"];

/// The 19 CSV values (states, peaks, impulse magnitude) of terminal outputs.
pub fn row_values(o: &Outputs) -> Vec<f64> {
    let imp = o.blast_impulse;
    vec![
        o.x, o.y, o.z, o.vx, o.vy, o.vz, o.roll, o.pitch, o.yaw, o.p, o.q, o.r, o.qw, o.qx, o.qy, o.qz,
        o.peak_blast_force,
        o.peak_blast_moment,
        (imp[0] * imp[0] + imp[1] * imp[1] + imp[2] * imp[2]).sqrt(),
    ]
}

/// The value references the FMU run reads, in the order of [`row_values`]'s inputs.
const READ: [&str; 21] = [
    "x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "p", "q", "r", "qw", "qx", "qy", "qz",
    "peak_blast_force", "peak_blast_moment", "blast_impulse_x", "blast_impulse_y", "blast_impulse_z",
];

fn vr(name: &str) -> Result<u32, Failure> {
    quadblast::variables::by_name(name)
        .map(|v| v.vr)
        .ok_or_else(|| Failure::new(format!("the FMU has no variable named {name}")))
}

fn fmi_err(case: &Case, what: &str, e: impl std::fmt::Display) -> Failure {
    Failure::new(format!("case {}: {what}: {e}", case.label()))
}

/// One case through the FMU (fresh instance): the CSV values.
fn run_fmu_case(
    import: &fmi::fmi2::import::Fmi2Import,
    case: &Case,
    grid: &[(f64, f64)],
    stop: f64,
) -> Result<Vec<f64>, Failure> {
    use fmi::fmi2::instance::{CoSimulation, Common};
    use fmi::traits::FmiInstance;
    let p = case.parameters();
    let set: [(&str, f64); 7] = [
        ("charge_mass", p.charge_mass),
        ("body_drag_coefficient", p.body_drag_coefficient),
        ("motor_drag_coefficient", p.motor_drag_coefficient),
        ("air_density", p.air_density),
        ("initial_x", p.initial_x),
        ("initial_y", p.initial_y),
        ("initial_z", p.initial_z),
    ];
    let set_vrs: Vec<u32> = set.iter().map(|s| vr(s.0)).collect::<Result<_, _>>()?;
    let set_vals: Vec<f64> = set.iter().map(|s| s.1).collect();
    let read_vrs: Vec<u32> = READ.iter().map(|n| vr(n)).collect::<Result<_, _>>()?;
    let mut inst = import.instantiate_cs("sweep", false, false).map_err(|e| fmi_err(case, "fmi2Instantiate", e))?;
    Common::set_real(&mut inst, &set_vrs, &set_vals).map_err(|e| fmi_err(case, "fmi2SetReal", e))?;
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, Some(stop))
        .map_err(|e| fmi_err(case, "fmi2EnterInitializationMode", e))?;
    FmiInstance::exit_initialization_mode(&mut inst).map_err(|e| fmi_err(case, "fmi2ExitInitializationMode", e))?;
    for &(t, h) in grid {
        inst.do_step(t, h, true).map_err(|e| fmi_err(case, &format!("fmi2DoStep({t}, {h})"), e))?;
    }
    let mut v = vec![0.0; read_vrs.len()];
    Common::get_real(&mut inst, &read_vrs, &mut v).map_err(|e| fmi_err(case, "fmi2GetReal", e))?;
    FmiInstance::terminate(&mut inst).map_err(|e| fmi_err(case, "fmi2Terminate", e))?;
    let imp = (v[18] * v[18] + v[19] * v[19] + v[20] * v[20]).sqrt();
    v.truncate(18);
    v.push(imp);
    Ok(v)
}

/// One case run by the model crate directly on the same communication grid.
pub fn run_model_case(case: &Case, grid: &[(f64, f64)], stop: f64) -> Result<Vec<f64>, Failure> {
    let mut sim = Simulation::new(&case.parameters(), 0.0, [quadblast::model::params::HOVER_THRUST; 4], None, Some(stop))
        .map_err(|e| Failure::new(format!("case {}: {e}", case.label())))?;
    for &(t, h) in grid {
        sim.advance(h).map_err(|e| Failure::new(format!("case {}: advance({h}) at {t}: {e}", case.label())))?;
    }
    Ok(row_values(&sim.outputs()))
}

/// Runs every case of `grid` through the FMU on `threads` worker threads (each imports
/// the FMU once). Returns the rows in grid order and the wall time of the runs.
pub fn run_grid(fmu: &Path, grid: &Grid, threads: usize, progress: bool) -> Result<(Vec<Row>, f64), Failure> {
    let comm = crate::reference::fmpy_grid(0.0, grid.stop_time, grid.step);
    let n = grid.cases.len();
    let threads = threads.clamp(1, n.max(1));
    let bar = if progress { ProgressBar::new(n as u64) } else { ProgressBar::hidden() };
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:40}] {pos}/{len} cases, {elapsed_precise}")
            .map_err(|e| Failure::new(e.to_string()))?
            .progress_chars("=> "),
    );
    bar.set_prefix(format!("sweep {}", grid.name));
    // Import (unzip, load) outside the timed part, one per worker.
    let imports: Vec<_> = (0..threads)
        .map(|_| {
            fmi::import::from_path::<fmi::fmi2::import::Fmi2Import>(fmu)
                .map_err(|e| Failure::new(format!("Rust importer: import {}: {e}", fmu.display())))
        })
        .collect::<Result<_, _>>()?;
    let next = AtomicUsize::new(0);
    type Slot = Option<Result<Vec<f64>, Failure>>;
    let results: Mutex<Vec<Slot>> = Mutex::new((0..n).map(|_| None).collect());
    let start = Instant::now();
    std::thread::scope(|s| {
        for import in &imports {
            let (next, results, bar, comm) = (&next, &results, &bar, &comm);
            s.spawn(move || loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= n {
                    break;
                }
                let r = run_fmu_case(import, &grid.cases[i], comm, grid.stop_time);
                results.lock().expect("no worker panics holding the lock")[i] = Some(r);
                bar.inc(1);
            });
        }
    });
    let wall = start.elapsed().as_secs_f64();
    bar.finish();
    let mut rows = Vec::with_capacity(n);
    for (case, r) in grid.cases.iter().zip(results.into_inner().expect("workers finished")) {
        let values = r.unwrap_or_else(|| Err(Failure::new("case not run")))?;
        rows.push(Row { case: *case, values });
    }
    Ok((rows, wall))
}

fn header() -> String {
    CASE_COLUMNS.iter().chain(STATE_COLUMNS.iter()).chain(LOAD_COLUMNS.iter()).copied().collect::<Vec<_>>().join(",")
}

/// The CSV text: a header, then one row per case (shortest round-trip decimal).
pub fn csv_text(rows: &[Row]) -> String {
    let mut out = header();
    out.push('\n');
    for r in rows {
        let c = r.case;
        let cells: Vec<String> =
            [c.d0, c.theta_b, c.phi_b, c.w, c.c_d, c.rho].iter().chain(r.values.iter()).map(|v| format!("{v:?}")).collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// Reads a CSV written by [`csv_text`] back: (case, 19 values) per row.
pub fn read_csv(path: &Path) -> Result<Vec<Row>, Failure> {
    let text = std::fs::read_to_string(path).map_err(|e| Failure::new(format!("cannot read {}: {e}", path.display())))?;
    let mut lines = text.lines();
    if lines.next() != Some(header().as_str()) {
        return Err(Failure::new(format!("{}: unexpected header (expected {})", path.display(), header())));
    }
    let mut rows = Vec::new();
    for (n, line) in lines.enumerate() {
        let v: Vec<f64> = line
            .split(',')
            .map(|s| s.parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|e| Failure::new(format!("{} row {}: {e}", path.display(), n + 1)))?;
        if v.len() != 25 {
            return Err(Failure::new(format!("{} row {}: {} columns, expected 25", path.display(), n + 1, v.len())));
        }
        let case = Case { d0: v[0], theta_b: v[1], phi_b: v[2], w: v[3], c_d: v[4], rho: v[5] };
        rows.push(Row { case, values: v[6..].to_vec() });
    }
    Ok(rows)
}

/// Largest relative deviation between two value rows (absolute floor `floor`).
pub fn max_rel_dev(a: &[f64], b: &[f64], floor: f64) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let d = (x - y).abs();
            if d <= floor { 0.0 } else { d / x.abs().max(y.abs()) }
        })
        .fold(0.0, f64::max)
}

/// Runs `grid` and writes `<out>/<name>.csv` and a JSON summary; returns the CSV path.
pub fn sweep_grid(project: &Project, fmu: &Path, grid: &Grid, out: &Path) -> Result<(PathBuf, f64), Failure> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "sweep {}: {} cases, {} s each at communication step {} s, {} worker thread(s), FMU {}",
        grid.name,
        grid.cases.len(),
        grid.stop_time,
        grid.step,
        threads,
        project.show(fmu)
    );
    let (rows, wall) = run_grid(fmu, grid, threads, true)?;
    std::fs::create_dir_all(out)?;
    let csv = out.join(format!("{}.csv", grid.name));
    std::fs::write(&csv, csv_text(&rows))?;
    let summary = serde_json::json!({
        "grid": grid.name,
        "cases": rows.len(),
        "stop_time_s": grid.stop_time,
        "communication_step_s": grid.step,
        "threads": threads,
        "wall_time_s": wall,
        "ms_per_case_per_thread": wall * 1e3 * threads as f64 / rows.len().max(1) as f64,
        "importer": "fmi crate 0.8 (Rust)",
    });
    std::fs::write(
        out.join(format!("{}.json", grid.name)),
        serde_json::to_string_pretty(&summary).map_err(|e| Failure::new(e.to_string()))? + "\n",
    )?;
    println!(
        "sweep {}: {} cases in {:.1} ms wall time ({} threads; the paper: about 36 s of Simulink for 36 cases) -> {}",
        grid.name,
        rows.len(),
        wall * 1e3,
        threads,
        project.show(&csv)
    );
    Ok((csv, wall))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_cases_follow_spec() {
        let g = paper_grid();
        assert_eq!(g.cases.len(), 36);
        let p = g.cases[6].parameters(); // d0 = 5, case 1: the default position
        assert_eq!(g.cases[6].d0, 5.0);
        assert!((p.initial_y - 2.5).abs() < 1e-15 && (p.initial_z - (-4.330127018922193)).abs() < 1e-15);
        assert!(p.initial_x.abs() < 1e-15);
    }

    #[test]
    fn grid_files_parse_and_refuse() {
        let g = parse_grid("t.json", r#"{"d0": {"from": 5, "to": 10, "count": 3}, "cases": [[90, 150]], "C_D": [0.47, 0.5]}"#).unwrap();
        assert_eq!(g.cases.len(), 6);
        assert_eq!(g.cases[2].d0, 7.5);
        assert_eq!(g.cases[1].c_d, 0.5);
        assert_eq!(g.name, "t");
        let g = parse_grid("t.json", r#"{"d0": 5, "theta_B": [0, 90], "phi_B": {"from": 60, "to": 120, "step": 30}}"#).unwrap();
        assert_eq!(g.cases.len(), 6);
        assert_eq!(parse_grid("t.json", "{}").unwrap().cases.len(), 36);
        for (text, needle) in [
            (r#"{"d0": [-1]}"#, "\"d0\": -1"),
            (r#"{"dzero": 1}"#, "unknown key \"dzero\""),
            (r#"{"W": "ten"}"#, "\"W\""),
            (r#"{"d0": {"from": 1, "to": 2}}"#, "exactly one of"),
            (r#"{"cases": [[1]]}"#, "pair"),
            (r#"{"d0": 0.05}"#, "charge"),
            (r#"[1]"#, "JSON object"),
        ] {
            let e = parse_grid("t.json", text).unwrap_err().message;
            assert!(e.contains(needle), "{text}: {e}");
        }
    }

    #[test]
    fn csv_round_trips() {
        let rows = vec![Row { case: paper_grid().cases[0], values: (0..19).map(|i| 0.1 * i as f64 - 1e-300).collect() }];
        let dir = std::env::temp_dir().join(format!("sweep-csv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("g.csv");
        std::fs::write(&path, csv_text(&rows)).unwrap();
        let back = read_csv(&path).unwrap();
        assert_eq!(back[0].case, rows[0].case);
        assert_eq!(back[0].values, rows[0].values);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
