//! `cargo xtask fmu` and `cargo xtask bless`.

use crate::util::{self, Failure, Project};
use fmu_build::{FmuArchive, Platform};
use std::path::PathBuf;

/// Where the committed model description lives, relative to the workspace root.
pub const MODEL_DESCRIPTION_PATH: &str = "modelDescription/modelDescription.xml";

/// The README, whose variable table (between markers) is generated.
const README_PATH: &str = "README.md";

/// The `modelIdentifier` (file name of the binary inside the FMU).
const MODEL_IDENTIFIER: &str = "QuadBlast";

/// The 34 functions of the FMI 2.0 Co-Simulation API (common + CS), FMI 2.0.4 section 2.1 and 4.2.
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The file cargo writes for the `quadblast` cdylib on `platform`.
fn cdylib_name(platform: Platform) -> &'static str {
    match platform {
        Platform::Linux64 | Platform::Linux32 => "libquadblast.so",
        Platform::Darwin64 => "libquadblast.dylib",
        Platform::Win64 | Platform::Win32 => "quadblast.dll",
    }
}

/// The first line where `a` and `b` differ, 1-based, with both versions of it cut to
/// a window around the first differing character.
fn first_difference(a: &str, b: &str) -> Option<(usize, String, String)> {
    let mut la = a.lines();
    let mut lb = b.lines();
    let mut n = 0;
    loop {
        n += 1;
        match (la.next(), lb.next()) {
            (None, None) => {
                return (a != b).then(|| (n, "(line endings differ)".into(), String::new()));
            }
            (x, y) if x == y => continue,
            (x, y) => {
                let (x, y) = (x.map(str::trim), y.map(str::trim));
                let col = match (x, y) {
                    (Some(x), Some(y)) => x.chars().zip(y.chars()).take_while(|(p, q)| p == q).count(),
                    _ => 0,
                };
                let show = |l: Option<&str>| match l {
                    None => "(end of file)".to_string(),
                    Some(s) => window(s, col, 70),
                };
                return Some((n, show(x), show(y)));
            }
        }
    }
}

/// `text` cut to about `half` characters either side of character `col`, with "...".
fn window(text: &str, col: usize, half: usize) -> String {
    let chars: Vec<char> = text.chars().collect();
    let start = col.saturating_sub(half);
    let end = (col + half).min(chars.len());
    let mut out = String::new();
    if start > 0 {
        out.push_str("...");
    }
    out.extend(&chars[start..end]);
    if end < chars.len() {
        out.push_str("...");
    }
    out
}

/// Fails unless the committed model description equals what the code generates.
/// Returns the committed text.
pub fn check_model_description(project: &Project) -> Result<String, Failure> {
    let path = project.root.join(MODEL_DESCRIPTION_PATH);
    let generated = quadblast::variables::model_description_xml();
    let committed = std::fs::read_to_string(&path).map_err(|e| {
        Failure::new(format!(
            "cannot read {MODEL_DESCRIPTION_PATH}: {e}\n  run `cargo xtask bless` to generate it from the code, then commit it"
        ))
    })?;
    if let Some((line, c, g)) = first_difference(&committed, &generated) {
        return Err(Failure::new(format!(
            "{MODEL_DESCRIPTION_PATH} differs from what the code generates (quadblast::variables::model_description_xml())\n  \
             first difference at line {line}:\n    committed: {c}\n    generated: {g}\n  \
             if the change is intended, run `cargo xtask bless` and commit the file"
        )));
    }
    Ok(committed)
}

/// `cargo xtask bless`: writes the generated model description to the committed file
/// and brings the README's generated variable table up to date.
pub fn bless(project: &Project) -> Result<(), Failure> {
    let path = project.root.join(MODEL_DESCRIPTION_PATH);
    let generated = quadblast::variables::model_description_xml();
    let old = std::fs::read_to_string(&path).ok();
    if old.as_deref() == Some(generated.as_str()) {
        println!("{MODEL_DESCRIPTION_PATH} is up to date");
    } else {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(&path, &generated)
            .map_err(|e| Failure::new(format!("cannot write {MODEL_DESCRIPTION_PATH}: {e}")))?;
        let guid = fmu_build::parse_guid(&generated).unwrap_or_default();
        println!(
            "wrote {MODEL_DESCRIPTION_PATH} ({} bytes, guid {guid}); rebuild the FMU (`cargo xtask fmu`) and commit the file",
            generated.len()
        );
    }

    let readme_path = project.root.join(README_PATH);
    let readme = std::fs::read_to_string(&readme_path)
        .map_err(|e| Failure::new(format!("cannot read {README_PATH}: {e}")))?;
    let blessed = quadblast::readme::blessed(&readme)
        .map_err(|e| Failure::new(format!("{README_PATH}: {e}")))?;
    if blessed == readme {
        println!("{README_PATH} variable table is up to date");
    } else {
        std::fs::write(&readme_path, &blessed)
            .map_err(|e| Failure::new(format!("cannot write {README_PATH}: {e}")))?;
        println!("updated the variable table in {README_PATH}; commit the file");
    }
    Ok(())
}

/// `cargo xtask fmu`: release builds (linux64 for glibc 2.17 and win64 where the tools
/// are, see [`crate::platforms::build_binaries`]), then `target/fmu/QuadBlast.fmu`.
/// Returns its path.
pub fn build_fmu(project: &Project) -> Result<PathBuf, Failure> {
    let xml = check_model_description(project)?;
    let platform = Platform::host().ok_or_else(|| {
        Failure::new("this host has no FMI 2.0 binaries/ folder (linux64, win64, darwin64, linux32, win32)")
    })?;

    let guid = fmu_build::parse_guid(&xml)
        .ok_or_else(|| Failure::new(format!("{MODEL_DESCRIPTION_PATH} has no guid attribute")))?;
    let built = crate::platforms::build_binaries(project, platform, cdylib_name(platform))?;

    let mut archive = FmuArchive::new(xml.clone());
    for b in &built {
        let names = fmi2_strings(&b.bytes);
        let missing: Vec<&str> = FMI2_CS_FUNCTIONS
            .iter()
            .copied()
            .filter(|name| !names.contains(name.as_bytes()))
            .collect();
        if !missing.is_empty() {
            return Err(Failure::new(format!(
                "the {} binary does not contain the FMI 2.0 function name(s) {}: is src/fmu/ffi.rs complete?",
                b.platform,
                missing.join(", ")
            )));
        }
        // fmi2Instantiate compares the host's GUID with the one compiled in: every
        // binary must carry the model description's.
        if !contains_bytes(&b.bytes, guid.as_bytes()) {
            return Err(Failure::new(format!(
                "the {} binary does not contain the GUID {guid} of {MODEL_DESCRIPTION_PATH}: it was built from other sources",
                b.platform
            )));
        }
        archive.add_binary(b.platform, MODEL_IDENTIFIER, b.bytes.clone());
    }
    archive
        .add_file(
            "documentation/index.html",
            quadblast::variables::documentation_html().into_bytes(),
        )
        .map_err(Failure::new)?;
    for (path, bytes) in crate::users::fmu_extras(project)? {
        archive.add_file(&path, bytes).map_err(Failure::new)?;
    }

    let out_dir = project.target.join("fmu");
    std::fs::create_dir_all(&out_dir)?;
    let out = out_dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    archive
        .write_to(&out)
        .map_err(|e| Failure::new(format!("cannot write {}: {e}", out.display())))?;
    let size = std::fs::metadata(&out)?.len();
    let folders: Vec<String> = built
        .iter()
        .map(|b| format!("binaries/{}/{MODEL_IDENTIFIER}.{}", b.platform.folder(), b.platform.extension()))
        .collect();
    println!(
        "wrote {} ({}, {size} bytes; {} entries incl. {}; guid {guid} in every binary)",
        out.display(),
        util::size_text(size),
        archive.entry_names().len(),
        folders.join(", ")
    );
    Ok(out)
}

/// Whether `needle` occurs in `haystack`.
fn contains_bytes(haystack: &[u8], needle: &[u8]) -> bool {
    !needle.is_empty() && haystack.windows(needle.len()).any(|w| w == needle)
}

/// The NUL-terminated strings in `binary` that start with "fmi2" (the dynamic symbol
/// table stores exported names that way). A cheap check that the adapter was built
/// in; fmpy's loader and the tests check the real exports.
fn fmi2_strings(binary: &[u8]) -> std::collections::HashSet<&[u8]> {
    binary
        .split(|&b| b == 0)
        .filter(|s| s.starts_with(b"fmi2"))
        .collect()
}

#[cfg(test)]
fn contains_symbol_name(binary: &[u8], name: &str) -> bool {
    fmi2_strings(binary).contains(name.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn difference_is_located() {
        assert_eq!(first_difference("a\nb\n", "a\nb\n"), None);
        assert_eq!(
            first_difference("a\nb\nc", "a\nB\nc"),
            Some((2, "b".into(), "B".into()))
        );
        assert_eq!(
            first_difference("a\n", "a\nb\n"),
            Some((2, "(end of file)".into(), "b".into()))
        );
        assert!(first_difference("a\r\n", "a\n").is_some());
        let long_a = format!("{}X{}", "a".repeat(200), "b".repeat(200));
        let long_b = format!("{}Y{}", "a".repeat(200), "b".repeat(200));
        let (_, x, y) = first_difference(&long_a, &long_b).unwrap();
        assert!(x.len() < 150 && x.contains('X') && x.starts_with("...") && x.ends_with("..."));
        assert!(y.contains('Y'));
    }

    #[test]
    fn symbol_names() {
        let bin = b"\0fmi2DoStep\0xfmi2Reset\0fmi2GetReal";
        assert!(contains_symbol_name(bin, "fmi2DoStep"));
        assert!(contains_symbol_name(bin, "fmi2GetReal"));
        assert!(!contains_symbol_name(bin, "fmi2Reset"));
        assert!(!contains_symbol_name(bin, "fmi2Do"));
    }

    #[test]
    fn byte_search() {
        assert!(contains_bytes(b"ab{guid}cd", b"{guid}"));
        assert!(!contains_bytes(b"ab{gui", b"{guid}"));
        assert!(!contains_bytes(b"abc", b""));
    }

    #[test]
    fn thirty_four_distinct_functions() {
        let mut names = FMI2_CS_FUNCTIONS.to_vec();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 34);
    }
}
