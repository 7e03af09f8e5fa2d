//! Project tasks, run as `cargo xtask <command>` (alias in `.cargo/config.toml`).
//!
//! | command | what it does |
//! |---|---|
//! | `fmu`   | build the release library and package `target/fmu/QuadBlast.fmu` |
//! | `bless` | regenerate `modelDescription/modelDescription.xml` from the code |
//! | `venv`  | create `target/venv` and install `tests/python/requirements.txt` |
//! | `demo`  | simulate the default experiment in fmpy: table, CSV and figure in `target/demo/` |
//! | `test`  | cargo tests (release), the FMU and its check in the Rust importer, the venv, the Python suite |
//! | `bench` | the model benchmark, then doStep cost and the fmpy share into `target/bench/model.json` |
//! | `reference` | `target/fmu/reference.json`: the model crate run directly (the Python suite's reference) |
//! | `compare` | paired timing of the model at a git revision against the working tree's |
//!
//! Plain Rust, no shell scripts: every external program is started with
//! [`std::process::Command`] and its exit status checked.

mod bench;
mod compare;
mod fmu;
mod platforms;
mod reference;
mod robustness;
mod users;
mod util;
mod venv;

use std::process::ExitCode;
use util::{Failure, Project};

const USAGE: &str = "\
usage: cargo xtask <command>

commands:
  fmu     build the release library and package target/fmu/QuadBlast.fmu
  bless   regenerate modelDescription/modelDescription.xml from the code
  venv    create target/venv and install tests/python/requirements.txt (pinned)
  demo    simulate the default experiment with fmpy: table, target/demo/default.csv and .png
  test    cargo test --release --workspace, the FMU (+ a run in the Rust importer), the venv,
          pytest tests/python
  bench   cargo bench --bench model, then doStep cost (Rust importer) and the fmpy share,
          merged into target/bench/model.json
  reference  write target/fmu/reference.json (the model crate run directly; used by `test`)
";

/// The usage text: the commands above plus those each area module adds.
fn usage() -> String {
    [USAGE, compare::USAGE, robustness::USAGE, platforms::USAGE, users::USAGE].concat()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(command) = args.first() else {
        eprint!("{}", usage());
        return ExitCode::from(2);
    };
    let project = Project::locate();
    let result = match command.as_str() {
        "fmu" => fmu::build_fmu(&project).map(|_| ()),
        "bless" => fmu::bless(&project),
        "venv" => venv::ensure_venv(&project).map(|_| ()),
        "demo" => demo(&project),
        "test" => test(&project),
        "bench" => bench::bench(&project),
        "reference" => reference::write_reference(&project).map(|_| ()),
        "compare" => compare::compare(&project, &args[1..]),
        "fuzz" => robustness::fuzz(&project, &args[1..]),
        "leaks" => robustness::leaks(&project, &args[1..]),
        "merge" => platforms::merge(&project, &args[1..]),
        "example" => users::example(&project, &args[1..]),
        "sweep" => users::sweep(&project, &args[1..]),
        "crosscheck" => users::crosscheck(&project, &args[1..]),
        "help" | "-h" | "--help" => {
            print!("{}", usage());
            Ok(())
        }
        other => {
            eprintln!("xtask: unknown command \"{other}\"\n");
            eprint!("{}", usage());
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("\nxtask {command}: {}", failure.message);
            ExitCode::from(failure.exit_code)
        }
    }
}

/// `cargo xtask demo`: FMU, venv, then `tests/python/demo.py`.
fn demo(project: &Project) -> Result<(), Failure> {
    let fmu = fmu::build_fmu(project)?;
    let python = venv::ensure_venv(project)?;
    let out_dir = project.target.join("demo");
    std::fs::create_dir_all(&out_dir)
        .map_err(|e| Failure::new(format!("cannot create {}: {e}", out_dir.display())))?;
    util::banner("demo: default experiment in fmpy");
    let mut cmd = std::process::Command::new(&python);
    cmd.arg(project.root.join("tests/python/demo.py"))
        .arg("--fmu")
        .arg(&fmu)
        .arg("--out")
        .arg(&out_dir)
        .current_dir(&project.root);
    util::run(&mut cmd)
}

/// `cargo xtask test`: each stage under a banner; the first failure stops the run.
fn test(project: &Project) -> Result<(), Failure> {
    util::banner("stage 1/7: cargo test --release --workspace, and the benchmarks compile");
    util::run(
        project
            .cargo()
            .args(["test", "--release", "--workspace"])
            .current_dir(&project.root),
    )?;
    // `cargo test` leaves bench targets out; a benchmark that no longer compiles would
    // only show at `cargo xtask bench`.
    util::run(project.cargo().args(["bench", "--workspace", "--no-run"]).current_dir(&project.root))?;

    util::banner("stage 2/7: cargo xtask fmu, then the FMU in a Rust host (fmi crate)");
    let fmu = fmu::build_fmu(project)?;
    let reference = reference::write_reference(project)?;
    bench::importer_check(&fmu)?;

    util::banner("stage 3/7: cargo xtask venv");
    let python = venv::ensure_venv(project)?;

    util::banner("stage 4/7: pytest tests/python");
    let mut cmd = std::process::Command::new(&python);
    cmd.args(["-m", "pytest", "tests/python", "-q"])
        .env("QUADBLAST_FMU", &fmu)
        .env("QUADBLAST_REFERENCE", &reference)
        .env("MPLBACKEND", "Agg")
        .current_dir(&project.root);
    util::run(&mut cmd)?;

    util::banner("stage 5/7: robustness (call fuzzing, leaks, threads)");
    robustness::ci_stage(project, &fmu)?;

    util::banner("stage 6/7: platform binaries (win64, glibc 2.17)");
    platforms::ci_stage(project, &fmu)?;

    util::banner("stage 7/7: user commands (example, sweep, crosscheck)");
    users::ci_stage(project, &fmu, &python)?;
    println!("\nxtask test: all stages passed");
    Ok(())
}
