//! The cross-build tools: found on the machine, or installed under `target/tools/`
//! where a registry client can (pip for zig and cargo-zigbuild, rustup for the
//! Windows standard library). Each lookup says what is missing and how to get it.

use crate::util::{self, Failure, Project};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Pinned PyPI packages for the glibc 2.17 build: zig (as C toolchain and linker,
/// with glibc 2.17 stubs) and cargo-zigbuild (drives cargo with it).
/// Tested together: zig 0.14.1 with cargo-zigbuild 0.24.1 (see [`Zig::bindgen_args`]).
pub const ZIG_PINS: [&str; 2] = ["ziglang==0.14.1", "cargo-zigbuild==0.24.1"];

/// The Rust target of the win64 binary.
pub const WIN64_TARGET: &str = "x86_64-pc-windows-gnu";
/// The mingw-w64 C compiler (Debian package gcc-mingw-w64-x86-64).
pub const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";
/// binutils for PE files (Debian package binutils-mingw-w64-x86-64, a dependency).
pub const MINGW_OBJDUMP: &str = "x86_64-w64-mingw32-objdump";
/// The glibc-versioned Rust target cargo-zigbuild understands.
pub const LINUX_ZIG_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";
/// Where cargo puts the linux64 binary of the zig build.
pub const LINUX_TARGET: &str = "x86_64-unknown-linux-gnu";

/// `program` on PATH, if there.
pub fn which(program: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(program))
        .find(|p| p.is_file())
}

/// The zig toolchain in `target/tools/zig-venv`.
pub struct Zig {
    /// `cargo-zigbuild` in the venv.
    pub cargo_zigbuild: PathBuf,
    /// The folder holding the `zig` executable (put first on PATH).
    pub zig_dir: PathBuf,
}

/// The zig venv, created (python3 -m venv + pip install of [`ZIG_PINS`]) when missing
/// or pinned differently. Errors say what to install.
pub fn zig(project: &Project) -> Result<Zig, Failure> {
    let venv = project.target.join("tools").join("zig-venv");
    let stamp = venv.join("quadblast-pins.txt");
    let pins = ZIG_PINS.join("\n");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(pins.as_str()) {
        let python = which("python3").ok_or_else(|| {
            Failure::new("python3 not found (needed to install zig from PyPI): apt-get install python3 python3-venv")
        })?;
        util::banner(&format!("installing {} into {}", ZIG_PINS.join(" "), project.show(&venv)));
        if !venv.join("bin").join("pip").is_file() {
            util::run(Command::new(&python).args(["-m", "venv"]).arg(&venv)).map_err(|e| {
                Failure::new(format!("{}\n  (Debian: apt-get install python3-venv)", e.message))
            })?;
        }
        util::run(
            Command::new(venv.join("bin").join("pip"))
                .args(["install", "--quiet", "--disable-pip-version-check"])
                .args(ZIG_PINS),
        )?;
        std::fs::write(&stamp, &pins)?;
    }
    let cargo_zigbuild = venv.join("bin").join("cargo-zigbuild");
    let zig_dir = std::fs::read_dir(venv.join("lib"))
        .ok()
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path().join("site-packages").join("ziglang"))
        .find(|d| d.join("zig").is_file())
        .ok_or_else(|| Failure::new(format!("no ziglang/zig under {}/lib: remove the folder and retry", venv.display())))?;
    if !cargo_zigbuild.is_file() {
        return Err(Failure::new(format!("{} is missing: remove {} and retry", cargo_zigbuild.display(), venv.display())));
    }
    Ok(Zig { cargo_zigbuild, zig_dir })
}

impl Zig {
    /// bindgen's include flags for the zig build. cargo-zigbuild sets them with paths
    /// relative to the workspace (zig 0.14 prints its lib dir relative to the current
    /// folder), which build scripts, run in their own crate folder, cannot resolve:
    /// these are the same folders, absolute. They take precedence because bindgen
    /// reads the `-`-spelled variable first.
    pub fn bindgen_args(&self) -> String {
        let lib = self.zig_dir.join("lib");
        let mut args = vec!["-nostdinc".to_string()];
        for dir in [
            "include",
            "libc/include/x86_64-linux-gnu",
            "libc/include/generic-glibc",
            "libc/include/x86-linux-any",
            "libc/include/any-linux-any",
        ] {
            args.push("-isystem".into());
            args.push(lib.join(dir).display().to_string());
        }
        args.join(" ")
    }

    /// PATH with the zig folder and the venv's bin first.
    pub fn path_env(&self) -> std::ffi::OsString {
        let mut dirs = vec![self.zig_dir.clone()];
        if let Some(bin) = self.cargo_zigbuild.parent() {
            dirs.push(bin.to_path_buf());
        }
        if let Some(path) = std::env::var_os("PATH") {
            dirs.extend(std::env::split_paths(&path));
        }
        std::env::join_paths(dirs).unwrap_or_default()
    }
}

/// The sysroot of the rustc that cargo uses.
fn rust_sysroot() -> Option<PathBuf> {
    let out = Command::new("rustc").args(["--print", "sysroot"]).output().ok()?;
    out.status
        .success()
        .then(|| PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()))
}

/// Makes sure the Rust standard library for `target` is installed (`rustup target add`).
pub fn rust_target(target: &str) -> Result<(), Failure> {
    let installed = |root: &Path| root.join("lib/rustlib").join(target).join("lib").is_dir();
    if rust_sysroot().as_deref().is_some_and(installed) {
        return Ok(());
    }
    if which("rustup").is_none() {
        return Err(Failure::new(format!(
            "the Rust standard library for {target} is not installed and rustup is not on PATH"
        )));
    }
    util::run(Command::new("rustup").args(["target", "add", target]))
        .map_err(|e| Failure::new(format!("{} (rustup target add {target})", e.message)))
}

/// The clang resource `include` folder (with `mm_malloc.h`), which fmi-sys's bindgen
/// needs for the windows-gnu target: from `clang -print-resource-dir` if clang is on
/// PATH, else the newest `/usr/lib/llvm-*/lib/clang/*/include` (libclang-dev).
pub fn clang_include() -> Result<PathBuf, Failure> {
    let has = |d: &Path| d.join("mm_malloc.h").is_file();
    if which("clang").is_some() {
        if let Ok(out) = Command::new("clang").arg("-print-resource-dir").output() {
            let dir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()).join("include");
            if has(&dir) {
                return Ok(dir);
            }
        }
    }
    let mut found: Vec<(Vec<u32>, PathBuf)> = Vec::new();
    for llvm in std::fs::read_dir("/usr/lib").into_iter().flatten().flatten() {
        let name = llvm.file_name().to_string_lossy().into_owned();
        if !name.starts_with("llvm-") {
            continue;
        }
        for ver in std::fs::read_dir(llvm.path().join("lib/clang")).into_iter().flatten().flatten() {
            let dir = ver.path().join("include");
            if has(&dir) {
                let v = ver
                    .file_name()
                    .to_string_lossy()
                    .split('.')
                    .map(|p| p.parse().unwrap_or(0))
                    .collect();
                found.push((v, dir));
            }
        }
    }
    found.sort();
    found.pop().map(|(_, d)| d).ok_or_else(|| {
        Failure::new("no clang resource headers (mm_malloc.h) under /usr/lib/llvm-*/lib/clang/*/include: apt-get install libclang-dev")
    })
}

/// The win64 linker wrapper (xtask/src/platforms/pe_link.rs), compiled with rustc into
/// `target/tools/` when missing or older than its source.
pub fn pe_link(project: &Project) -> Result<PathBuf, Failure> {
    let source = project.root.join("xtask/src/platforms/pe_link.rs");
    let exe = project.target.join("tools").join("quadblast-pe-link");
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    if modified(&exe).is_none() || modified(&exe) < modified(&source) {
        std::fs::create_dir_all(exe.parent().expect("has a parent"))?;
        util::run(
            Command::new("rustc")
                .args(["--edition", "2021", "-O", "--crate-name", "quadblast_pe_link", "-o"])
                .arg(&exe)
                .arg(&source),
        )?;
    }
    Ok(exe)
}

/// The wine loader (Debian package wine64: /usr/lib/wine/wine64, or `wine64`/`wine` on PATH).
pub fn wine() -> Result<PathBuf, Failure> {
    let debian = PathBuf::from("/usr/lib/wine/wine64");
    if debian.is_file() {
        return Ok(debian);
    }
    which("wine64")
        .or_else(|| which("wine"))
        .ok_or_else(|| Failure::new("wine not found: apt-get install --no-install-recommends wine64"))
}
