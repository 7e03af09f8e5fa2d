//! `quadblast-pe-link`: the linker `cargo xtask fmu` gives cargo for the win64 build
//! (`CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER`). Compiled on its own with rustc
//! (`rustc xtask/src/platforms/pe_link.rs`) and also a module of the xtask, whose
//! tests cover [`filter_def`].
//!
//! Why: rustc lists every `#[no_mangle]` function of every linked crate in the `.def`
//! file it hands the linker, fmi-sys's `callback_log` among them, and GNU ld merges
//! `.def` files and ignores `--exclude-symbols`/`--exclude-libs` for listed exports.
//! So this wrapper rewrites rustc's `.def` to keep only the names in
//! `QUADBLAST_PE_EXPORTS` (comma-separated), then runs the real linker
//! (`QUADBLAST_PE_LINKER`, default `x86_64-w64-mingw32-gcc`) with the same arguments.

#![allow(dead_code)]

use std::process::{Command, ExitCode};

/// `def` with only the `EXPORTS` entries named in `keep`. Fails if a name of `keep`
/// is not in `def` (rustc did not export it), or if `def` has no `EXPORTS` section.
pub fn filter_def(def: &str, keep: &[&str]) -> Result<String, String> {
    let mut out = String::new();
    let mut in_exports = false;
    let mut seen_exports = false;
    let mut found: Vec<&str> = Vec::new();
    for line in def.lines() {
        let word = line.trim();
        if word.eq_ignore_ascii_case("EXPORTS") {
            in_exports = true;
            seen_exports = true;
            out.push_str(line);
            out.push('\n');
            continue;
        }
        if word.eq_ignore_ascii_case("LIBRARY") || word.starts_with("LIBRARY ") || word.is_empty() {
            in_exports = word.is_empty() && in_exports;
            out.push_str(line);
            out.push('\n');
            continue;
        }
        if !in_exports {
            out.push_str(line);
            out.push('\n');
            continue;
        }
        // An entry: `name`, `"name"`, optionally followed by attributes.
        let name = word.split_whitespace().next().unwrap_or("").trim_matches('"');
        if let Some(k) = keep.iter().find(|k| **k == name) {
            found.push(k);
            out.push_str(line);
            out.push('\n');
        }
    }
    if !seen_exports {
        return Err("the .def file has no EXPORTS section".into());
    }
    let missing: Vec<&str> = keep.iter().copied().filter(|k| !found.contains(k)).collect();
    if !missing.is_empty() {
        return Err(format!("rustc did not export {}", missing.join(", ")));
    }
    Ok(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let keep_text = std::env::var("QUADBLAST_PE_EXPORTS").unwrap_or_default();
    let keep: Vec<&str> = keep_text.split(',').map(str::trim).filter(|s| !s.is_empty()).collect();
    if keep.is_empty() {
        eprintln!("quadblast-pe-link: QUADBLAST_PE_EXPORTS (the names to export) is not set");
        return ExitCode::from(2);
    }
    let defs: Vec<&str> = args
        .iter()
        .map(|a| a.strip_prefix("-Wl,").unwrap_or(a))
        .filter(|a| a.ends_with(".def") && !a.contains(','))
        .collect();
    if defs.is_empty() {
        eprintln!("quadblast-pe-link: no .def file among the linker arguments (is this a cdylib link?)");
        return ExitCode::from(2);
    }
    for def in defs {
        let text = match std::fs::read_to_string(def) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("quadblast-pe-link: cannot read {def}: {e}");
                return ExitCode::from(2);
            }
        };
        match filter_def(&text, &keep) {
            Ok(filtered) => {
                if let Err(e) = std::fs::write(def, filtered) {
                    eprintln!("quadblast-pe-link: cannot write {def}: {e}");
                    return ExitCode::from(2);
                }
            }
            Err(why) => {
                eprintln!("quadblast-pe-link: {def}: {why}");
                return ExitCode::from(2);
            }
        }
    }
    let linker = std::env::var("QUADBLAST_PE_LINKER").unwrap_or_else(|_| "x86_64-w64-mingw32-gcc".into());
    match Command::new(&linker).args(&args).status() {
        Ok(s) if s.success() => ExitCode::SUCCESS,
        Ok(s) => ExitCode::from(s.code().and_then(|c| u8::try_from(c).ok()).filter(|&c| c != 0).unwrap_or(1)),
        Err(e) => {
            eprintln!("quadblast-pe-link: cannot start {linker}: {e}");
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RUSTC_DEF: &str = "EXPORTS\n  \"callback_log\"\n  \"fmi2DoStep\"\n  \"fmi2GetReal\"\n";

    #[test]
    fn keeps_only_listed_names() {
        let out = filter_def(RUSTC_DEF, &["fmi2DoStep", "fmi2GetReal"]).unwrap();
        assert_eq!(out, "EXPORTS\n  \"fmi2DoStep\"\n  \"fmi2GetReal\"\n");
    }

    #[test]
    fn missing_export_is_an_error() {
        let err = filter_def(RUSTC_DEF, &["fmi2DoStep", "fmi2Reset"]).unwrap_err();
        assert!(err.contains("fmi2Reset"), "{err}");
        assert!(filter_def("LIBRARY x.dll\n", &["fmi2DoStep"]).is_err());
    }

    #[test]
    fn unquoted_names_and_library_line() {
        let def = "LIBRARY quadblast.dll\nEXPORTS\n  helper @1\n  fmi2DoStep @2\n";
        let out = filter_def(def, &["fmi2DoStep"]).unwrap();
        assert_eq!(out, "LIBRARY quadblast.dll\nEXPORTS\n  fmi2DoStep @2\n");
    }
}
