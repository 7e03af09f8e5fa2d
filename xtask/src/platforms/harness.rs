//! The C harness (tests/wine/harness.c) run on the unpacked FMU: compiled with gcc
//! against the linux64 .so and with mingw-w64 against the win64 .dll (run under
//! wine), and the model crate run directly on the same communication grid. All three
//! terminal states must agree to 1e-12 (|a - b| <= 1e-12 * max(1, |a|)).

use super::tools;
use crate::reference::{fmpy_grid, outputs_by_name};
use crate::util::{self, Failure, Project};
use fmu_build::FmuContents;
use quadblast::model::{Parameters, Simulation};
use std::path::Path;
use std::process::Command;

/// The default experiment (SPEC / model description) on the default step size grid.
const START: f64 = quadblast::variables::DEFAULT_START_TIME;
const STOP: f64 = quadblast::variables::DEFAULT_STOP_TIME;
const INTERVAL: f64 = quadblast::variables::DEFAULT_STEP_SIZE;
/// Allowed difference between platforms, relative to max(1, |value|).
const TOLERANCE: f64 = 1e-12;

/// "name value" lines of the harness, with "time" and "steps" first.
fn parse(text: &str, who: &str) -> Result<Vec<(String, f64)>, Failure> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (n, v) = l
                .split_once(' ')
                .ok_or_else(|| Failure::new(format!("{who}: unexpected output line {l:?}")))?;
            let v: f64 = v
                .trim()
                .parse()
                .map_err(|_| Failure::new(format!("{who}: {n} is not a number: {v:?}")))?;
            Ok((n.to_string(), v))
        })
        .collect()
}

/// `file:///...` for a folder on this machine (`windows`: as wine sees it, drive Z:).
fn file_uri(dir: &Path, windows: bool) -> String {
    let p = dir.display().to_string();
    if windows {
        format!("file:///Z:{p}/")
    } else {
        format!("file://{p}/")
    }
}

/// The largest scaled difference between two runs, and the name where it occurs.
/// Fails on the first name missing from `b`.
fn max_difference(a: &[(String, f64)], b: &[(String, f64)], who: &str) -> Result<(f64, String), Failure> {
    let mut worst = (0.0f64, String::new());
    for (name, x) in a {
        let y = b
            .iter()
            .find(|(n, _)| n == name)
            .map(|p| p.1)
            .ok_or_else(|| Failure::new(format!("{who}: no value for {name}")))?;
        let d = (x - y).abs() / x.abs().max(1.0);
        if !(d <= TOLERANCE) {
            return Err(Failure::new(format!(
                "{who}: {name} = {y:e} differs from {x:e} (scaled difference {d:e} > {TOLERANCE:e})"
            )));
        }
        if d > worst.0 || worst.1.is_empty() {
            worst = (d, name.clone());
        }
    }
    Ok(worst)
}

pub fn compare(project: &Project, contents: &FmuContents, unpacked: &Path, work: &Path) -> Result<(), Failure> {
    let source = project.root.join("tests/wine/harness.c");
    let shim = project.root.join("tests/wine/bcryptprimitives.c");
    let dir = work.join("harness");
    std::fs::create_dir_all(&dir)?;
    let gcc = tools::which("gcc").or_else(|| tools::which("cc")).ok_or_else(|| Failure::new("no C compiler (apt-get install gcc)"))?;
    let linux_exe = dir.join("harness");
    util::run(Command::new(&gcc).args(["-O2", "-Wall", "-Wextra", "-Werror", "-o"]).arg(&linux_exe).arg(&source).args(["-ldl", "-lm"]))?;
    let win_exe = dir.join("harness.exe");
    util::run(Command::new(tools::MINGW_GCC).args(["-O2", "-Wall", "-Wextra", "-Werror", "-o"]).arg(&win_exe).arg(&source))?;
    // wine 8 has no bcryptprimitives.dll; the stand-in sits in the folder wine runs in
    // (searched for the FMU binary's dependencies), never in the FMU.
    util::run(
        Command::new(tools::MINGW_GCC)
            .args(["-O2", "-shared", "-o"])
            .arg(dir.join("bcryptprimitives.dll"))
            .arg(&shim)
            .arg("-ladvapi32"),
    )?;

    let xml = &contents.model_description_xml;
    let guid = fmu_build::parse_guid(xml).ok_or_else(|| Failure::new("the model description has no guid"))?;
    let mut outputs = Vec::new();
    for (name, _) in outputs_by_name(&Default::default()) {
        let var = quadblast::variables::by_name(name)
            .ok_or_else(|| Failure::new(format!("output {name} is not in the variable table")))?;
        outputs.push(format!("{name}={}", var.vr));
    }
    let numbers = [START, STOP, INTERVAL].map(|v| format!("{v:e}"));

    let resources = unpacked.join("resources");
    let linux = util::output(
        Command::new(&linux_exe)
            .arg(unpacked.join("binaries/linux64/QuadBlast.so"))
            .args(["QuadBlast", &guid, &file_uri(&resources, false)])
            .args(&numbers)
            .args(&outputs),
    )?;
    let linux = parse(&linux, "linux64 harness")?;

    let wine = tools::wine()?;
    let prefix = work.join("wineprefix");
    let dll = format!("Z:{}", unpacked.join("binaries/win64/QuadBlast.dll").display()).replace('/', "\\");
    let windows = util::output(
        Command::new(&wine)
            .arg(&win_exe)
            .arg(&dll)
            .args(["QuadBlast", &guid, &file_uri(&resources, true)])
            .args(&numbers)
            .args(&outputs)
            .current_dir(&dir)
            .env("WINEPREFIX", &prefix)
            .env("WINEDEBUG", "-all")
            .env("WINEDLLOVERRIDES", "mscoree,mshtml="),
    )?;
    let windows = parse(&windows, "win64 harness under wine")?;

    // The model crate on the same grid (no FMI).
    let steps = fmpy_grid(START, STOP, INTERVAL);
    let mut sim = Simulation::new(&Parameters::default(), START, quadblast::variables::INPUT_START, None, Some(STOP))
        .map_err(|e| Failure::new(format!("model crate: {e}")))?;
    for &(t, h) in &steps {
        sim.advance(h).map_err(|e| Failure::new(format!("model crate: advance({h}) at t = {t}: {e}")))?;
    }
    let mut model: Vec<(String, f64)> = vec![("time".into(), sim.time()), ("steps".into(), steps.len() as f64)];
    model.extend(outputs_by_name(&sim.outputs()).into_iter().map(|(n, v)| (n.to_string(), v)));

    if linux.len() != model.len() || windows.len() != model.len() {
        return Err(Failure::new(format!(
            "the harness printed {} (linux) and {} (wine) values, expected {}",
            linux.len(),
            windows.len(),
            model.len()
        )));
    }
    let (d_lm, n_lm) = max_difference(&model, &linux, "linux64 .so vs model crate")?;
    let (d_wl, n_wl) = max_difference(&linux, &windows, "win64 .dll under wine vs linux64 .so")?;
    let get = |v: &[(String, f64)], n: &str| v.iter().find(|p| p.0 == n).map_or(f64::NAN, |p| p.1);
    println!(
        "terminal state at t = {} after {} steps (linux64 / win64 under wine):",
        get(&linux, "time"),
        get(&linux, "steps")
    );
    for name in ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r"] {
        println!("  {name:>3} = {:>24.17e} / {:>24.17e}", get(&linux, name), get(&windows, name));
    }
    println!("linux64 vs model crate: largest scaled difference {d_lm:.2e} ({n_lm}); limit {TOLERANCE:e}");
    println!("win64 (wine) vs linux64: largest scaled difference {d_wl:.2e} ({n_wl}); limit {TOLERANCE:e}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_compares() {
        let a = parse("time 0.09\nx 1.5\ny -2e-3\n", "a").unwrap();
        assert_eq!(a[1], ("x".to_string(), 1.5));
        let b = parse("time 0.09\nx 1.5000000000001\ny -2e-3\n", "b").unwrap();
        let (d, n) = max_difference(&a, &b, "t").unwrap();
        assert_eq!(n, "x");
        assert!(d > 6e-14 && d < 7e-14, "{d}");
        let c = parse("time 0.09\nx 1.500000000002\ny -2e-3\n", "c").unwrap();
        assert!(max_difference(&a, &c, "t").unwrap_err().message.contains("x ="));
        let nan = parse("time 0.09\nx NaN\ny -2e-3\n", "n").unwrap();
        assert!(max_difference(&a, &nan, "t").is_err());
        assert!(max_difference(&a, &a[..2], "t").unwrap_err().message.contains("no value for y"));
        assert!(parse("x one\n", "p").is_err());
    }

    #[test]
    fn uris() {
        assert_eq!(file_uri(Path::new("/a/b"), false), "file:///a/b/");
        assert_eq!(file_uri(Path::new("/a/b"), true), "file:///Z:/a/b/");
    }
}
