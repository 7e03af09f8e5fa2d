//! `cargo xtask compare <rev> [rounds]`: paired timing of the model at a git revision
//! against the working tree's, for differences of a few percent, which this kind of
//! shared machine hides in unpaired runs (its speed drifts by up to 2x between minutes).
//!
//! Both versions of `src/model` (FMI-free by design) are built as two crates,
//! `model_base` and `model_new`, under `target/compare/`, and linked into one benchmark
//! binary with the workspace's release settings. It runs them alternately: `rounds`
//! pairs of ten default scenarios (the better of each ten) and rounds / 4 pairs of grid
//! passes (SPEC 8.3's 36 cases), and reports the median of the paired ratios new / base
//! with its quartiles. The machine's drift then cancels within each pair. The figures go
//! to `target/bench/compare.json`.
//!
//! Needs a revision whose `Simulation::new(params, start, thrust, tolerance, stop)` and
//! `advance(h)` are those of the working tree.

use crate::tools;
use crate::util::{self, Failure, Project};
use std::path::Path;

/// The benchmark binary's source: `run_base` and `run_new` are the same code on the two
/// crates. `@POSITIONS@` stands for the grid's initial positions.
const BENCH_MAIN: &str = r#"use std::hint::black_box;
use std::time::Instant;

macro_rules! runner {
    ($name:ident, $krate:ident) => {
        fn $name(grid: bool) -> f64 {
            use $krate::model::{Parameters, Simulation};
            let cases: Vec<Parameters> = if grid {
                GRID_POSITIONS.iter().map(|p| Parameters { initial_x: p[0], initial_y: p[1], initial_z: p[2], ..Parameters::default() }).collect()
            } else {
                vec![Parameters::default()]
            };
            let t = Instant::now();
            for c in &cases {
                let mut sim = Simulation::new(c, 0.0, [4.905; 4], None, Some(0.09)).unwrap();
                sim.advance(0.09).unwrap();
                black_box(sim.outputs());
            }
            t.elapsed().as_secs_f64()
        }
    };
}
/// SPEC 8.3's 36 cases (`cargo xtask sweep`'s paper grid): the vehicle's initial
/// positions; everything else is the defaults.
const GRID_POSITIONS: [[f64; 3]; 36] = @POSITIONS@;

runner!(run_base, model_base);
runner!(run_new, model_new);

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v
}

fn main() {
    let rounds: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(400);
    let mut parts = Vec::new();
    for grid in [false, true] {
        let (pairs, reps) = if grid { ((rounds / 4).max(1), 1) } else { (rounds, 10) };
        let (mut ratios, mut base, mut new) = (Vec::new(), Vec::new(), Vec::new());
        for r in 0..pairs {
            let (mut b, mut n) = (f64::INFINITY, f64::INFINITY);
            for k in 0..reps {
                // Alternate which goes first.
                if (r + k) % 2 == 0 {
                    b = b.min(run_base(grid));
                    n = n.min(run_new(grid));
                } else {
                    n = n.min(run_new(grid));
                    b = b.min(run_base(grid));
                }
            }
            ratios.push(n / b);
            base.push(b);
            new.push(n);
        }
        let (ratios, base, new) = (sorted(ratios), sorted(base), sorted(new));
        let m = ratios.len();
        parts.push(format!(
            "\"{}\": {{\"pairs\": {m}, \"ratio_median\": {}, \"ratio_q1\": {}, \"ratio_q3\": {}, \"base_median_s\": {}, \"new_median_s\": {}}}",
            if grid { "grid_36_cases" } else { "scenario_90ms" },
            ratios[m / 2], ratios[m / 4], ratios[3 * m / 4], base[m / 2], new[m / 2]
        ));
    }
    println!("{{{}}}", parts.join(", "));
}
"#;

/// Write `bytes` to `path`, creating its folder.
fn write(path: &Path, bytes: impl AsRef<[u8]>) -> Result<(), Failure> {
    if let Some(dir) = path.parent() {
        util::create_dir(dir)?;
    }
    std::fs::write(path, bytes).map_err(|e| Failure::new(format!("cannot write {}: {e}", path.display())))
}

/// A crate `name` holding `src/model` as its module `model` (sources already in `dir`).
fn model_crate(dir: &Path, name: &str, nalgebra: &str) -> Result<(), Failure> {
    write(
        &dir.join("Cargo.toml"),
        format!("[package]\nname = \"{name}\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n[lib]\npath = \"lib.rs\"\n\n[dependencies]\nnalgebra = {nalgebra}\n"),
    )?;
    write(&dir.join("lib.rs"), "#[path = \"src/model/mod.rs\"]\npub mod model;\n")
}

/// The `nalgebra = ...` line of the root manifest, so that both crates build as the model does.
fn nalgebra_spec(project: &Project) -> Result<String, Failure> {
    let manifest = std::fs::read_to_string(project.root.join("Cargo.toml")).map_err(|e| Failure::new(format!("cannot read Cargo.toml: {e}")))?;
    manifest
        .lines()
        .find_map(|l| l.trim().strip_prefix("nalgebra = ").map(str::to_owned))
        .ok_or_else(|| Failure::new("no `nalgebra = ...` dependency in the root Cargo.toml"))
}

/// Copy the files of `src/model` at `rev` (git) into `dir/src/model`.
fn export_revision(project: &Project, rev: &str, dir: &Path) -> Result<(), Failure> {
    let mut ls = std::process::Command::new("git");
    ls.args(["ls-tree", "-r", "--name-only", rev, "--", "src/model"]).current_dir(&project.root);
    let files = util::output(&mut ls)?;
    if files.trim().is_empty() {
        return Err(Failure::new(format!("revision {rev} has no src/model")));
    }
    for file in files.lines() {
        let mut show = std::process::Command::new("git");
        show.args(["show", &format!("{rev}:{file}")]).current_dir(&project.root);
        let out = show.output().map_err(|e| Failure::new(format!("git show: {e}")))?;
        if !out.status.success() {
            return Err(Failure::new(format!("git show {rev}:{file} failed: {}", String::from_utf8_lossy(&out.stderr))));
        }
        write(&dir.join(file), &out.stdout)?;
    }
    Ok(())
}

/// Copy the working tree's `src/model` (with its sub-folders) into `dir/src/model`.
fn export_working_tree(project: &Project, dir: &Path) -> Result<(), Failure> {
    copy_tree(&project.root.join("src/model"), &dir.join("src/model"))
}

/// Copies the files under `from` into `to`, folders included.
fn copy_tree(from: &Path, to: &Path) -> Result<(), Failure> {
    util::create_dir(to)?;
    let entries = std::fs::read_dir(from).map_err(|e| Failure::new(format!("cannot read {}: {e}", from.display())))?;
    for entry in entries {
        let entry = entry.map_err(|e| Failure::new(format!("cannot read {}: {e}", from.display())))?;
        let path = entry.path();
        if path.is_dir() {
            copy_tree(&path, &to.join(entry.file_name()))?;
        } else if path.is_file() {
            std::fs::copy(&path, to.join(entry.file_name())).map_err(|e| Failure::new(format!("cannot copy {}: {e}", path.display())))?;
        }
    }
    Ok(())
}

/// The initial positions of the paper grid's cases, as a Rust array literal (the tools
/// print each f64 so that it reads back to the same bits, and check that the grid's
/// other parameters are the defaults, which both model versions then supply).
fn grid_positions(project: &Project) -> Result<String, Failure> {
    Ok(util::output(tools::model(project)?.arg("grid-positions"))?.trim().to_string())
}

pub const USAGE: &str = "\
  compare <rev> [rounds]
          paired timing of the model at git revision <rev> against the working tree's
          (rounds pairs of ten default scenarios, rounds/4 of grid passes; default 400):
          medians of the ratios new/base into target/bench/compare.json
";

pub fn compare(project: &Project, args: &[String]) -> Result<(), Failure> {
    let Some(rev) = args.first() else {
        return Err(Failure { message: format!("usage:\n{USAGE}"), exit_code: 2 });
    };
    let rounds: usize = match args.get(1) {
        None => 400,
        Some(r) => r.parse().ok().filter(|&n| n >= 4).ok_or_else(|| Failure { message: format!("rounds must be an integer >= 4, not {r:?}"), exit_code: 2 })?,
    };
    let root = project.target.join("compare");
    if root.exists() {
        std::fs::remove_dir_all(&root).map_err(|e| Failure::new(format!("cannot clear {}: {e}", root.display())))?;
    }
    let nalgebra = nalgebra_spec(project)?;
    util::banner(&format!("compare: src/model at {rev} (base) against the working tree (new)"));
    export_revision(project, rev, &root.join("base"))?;
    model_crate(&root.join("base"), "model_base", &nalgebra)?;
    export_working_tree(project, &root.join("new"))?;
    model_crate(&root.join("new"), "model_new", &nalgebra)?;
    let bench = root.join("bench");
    // Its own workspace, the release settings of the root manifest, the root's lock file.
    write(
        &bench.join("Cargo.toml"),
        "[package]\nname = \"compare\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n[dependencies]\nmodel_base = { path = \"../base\" }\nmodel_new = { path = \"../new\" }\n\n[profile.release]\nopt-level = 3\nlto = \"thin\"\ncodegen-units = 1\n\n[workspace]\n",
    )?;
    write(&bench.join("src/main.rs"), BENCH_MAIN.replace("@POSITIONS@", &grid_positions(project)?))?;
    if let Ok(lock) = std::fs::read_to_string(project.root.join("Cargo.lock")) {
        write(&bench.join("Cargo.lock"), &lock)?;
    }
    let target_dir = root.join("target");
    util::run(project.cargo().args(["build", "--release", "--manifest-path"]).arg(bench.join("Cargo.toml")).arg("--target-dir").arg(&target_dir))?;
    let binary = target_dir.join("release").join(format!("compare{}", std::env::consts::EXE_SUFFIX));
    let mut run = std::process::Command::new(&binary);
    run.arg(rounds.to_string());
    let text = util::output(&mut run)?;
    let result: serde_json::Value = serde_json::from_str(text.trim()).map_err(|e| Failure::new(format!("compare output {text:?}: {e}")))?;
    for (key, what) in [("scenario_90ms", "default scenario"), ("grid_36_cases", "36-case grid")] {
        let r = &result[key];
        let f = |k: &str| r[k].as_f64().unwrap_or(f64::NAN);
        println!(
            "{what}: new/base {:.4} (quartiles {:.4}-{:.4}, {} pairs); medians base {:.3} ms, new {:.3} ms",
            f("ratio_median"),
            f("ratio_q1"),
            f("ratio_q3"),
            r["pairs"],
            1e3 * f("base_median_s"),
            1e3 * f("new_median_s")
        );
    }
    let out = project.target.join("bench/compare.json");
    let doc = serde_json::json!({ "base": rev, "new": "working tree", "rounds": rounds, "results": result });
    write(&out, &serde_json::to_string_pretty(&doc).map_err(|e| Failure::new(e.to_string()))?)?;
    println!("written {}", project.show(&out));
    Ok(())
}
