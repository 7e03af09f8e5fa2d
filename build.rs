//! Link settings for the FMU binary.
//!
//! The FMU must export the 34 FMI 2.0 functions and nothing else. fmi-sys (the FMI
//! types from the official headers) carries a `#[no_mangle]` logging helper
//! (`callback_log`) for its importer side, which rustc lists among a cdylib's exports.
//!
//! * GNU ld (the host build): `--exclude-libs,ALL` makes the symbols of every linked
//!   archive local, so only this crate's own exports remain.
//! * zig's linker (cargo-zigbuild, the glibc 2.17 build that ships): it rejects
//!   `--exclude-libs`; a version script naming only the `fmi2` functions, passed after
//!   rustc's own, takes its place.
//! * Windows (mingw ld): rustc's `.def` export list is filtered by the linker wrapper
//!   of `cargo xtask fmu` (xtask/src/platforms/pe_link.rs), since ld merges `.def` files.
//!
//! The win64 DLL is linked with `--strip-all` (its COFF symbol table is of no use to a host).
//!
//! `tests/fmi_exports.rs` and `cargo xtask test` (platforms stage) check the lists.
use std::path::PathBuf;

fn main() {
    let target = std::env::var("TARGET").unwrap_or_default();
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=CARGO_ZIGBUILD_TARGET");
    if target.contains("windows-gnu") {
        // rustc keeps the COFF symbol table (only debug info is stripped): 0.47 MiB of
        // the 2.26 MiB DLL that no FMI host uses.
        println!("cargo:rustc-cdylib-link-arg=-Wl,--strip-all");
    }
    if !target.contains("linux") {
        return;
    }
    if std::env::var_os("CARGO_ZIGBUILD_TARGET").is_none() {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--exclude-libs,ALL");
        return;
    }
    let mut script = String::from("{\n  global:\n");
    for name in FMI2_CS_FUNCTIONS {
        script.push_str(&format!("    {name};\n"));
    }
    script.push_str("  local: *;\n};\n");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("fmi2.map");
    std::fs::write(&out, script).expect("build.rs: cannot write the version script");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", out.display());
}

/// The 34 functions of the FMI 2.0 Co-Simulation API (FMI 2.0.4 sections 2.1 and 4.2).
const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
];
