//! Link settings for the FMU binary.
//!
//! The FMU must export the 34 FMI 2.0 functions and nothing else. fmi-sys (the FMI
//! types from the official headers) carries a `#[no_mangle]` logging helper for its
//! importer side, which a cdylib would otherwise re-export; on ELF targets the symbols
//! of every linked archive are made local, so only this crate's own exports remain.
//! `tests/fmi_exports.rs` checks the exported list.
fn main() {
    let target = std::env::var("TARGET").unwrap_or_default();
    if target.contains("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--exclude-libs,ALL");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
