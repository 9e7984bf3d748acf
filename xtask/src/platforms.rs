//! The platforms an FMU ships binaries for, and the toolchains that build and run them.
//!
//! - **linux64**: built with `cargo zigbuild` for `x86_64-unknown-linux-gnu.2.17`, so the
//!   library needs no glibc symbol newer than 2.17 (the manylinux2014 baseline: RHEL 7 and
//!   later, Ubuntu 14.04 and later). `ziglang` and `cargo-zigbuild` come pinned from PyPI
//!   into `xtask/.venv`, a folder of their own, never from the machine.
//! - **win64**: built for `x86_64-pc-windows-gnu` (the target added with rustup) with
//!   Debian's MinGW-w64 GCC as the linker. The GNU target links the C runtime pieces
//!   statically, so the DLL imports only from DLLs every Windows has.
//! - Wine (Debian's `wine64`) runs the win64 binaries in the tests.
//!
//! A missing toolchain is installed (rustup, pip, apt-get as root or through `sudo -n`)
//! or the task fails naming it and the way to install it: an FMU never ships with fewer
//! platforms than these.

use std::env;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Once;

use crate::{cargo, root, run};

/// One FMI 2.0 platform: its folder under `binaries/`, the Rust target that builds it and
/// the name its library gets.
pub struct Platform {
    /// The folder under `binaries/` (FMI 2.0 section 2.3: `linux64`, `win64`, ...).
    pub fmi_folder: &'static str,
    /// The Rust target triple (the folder under the target directory).
    pub triple: &'static str,
    /// What cargo gets as `--target`: the triple, with a glibc version for zigbuild.
    build_target: &'static str,
    /// Built by `cargo zigbuild` against the glibc version of `build_target`.
    glibc_baseline: bool,
    /// How cargo names a cdylib on this platform: prefix and extension.
    library_prefix: &'static str,
    /// The extension of the library, without the dot.
    pub extension: &'static str,
}

/// Linux x86-64, glibc 2.17 or later.
pub const LINUX64: Platform = Platform {
    fmi_folder: "linux64",
    triple: "x86_64-unknown-linux-gnu",
    build_target: "x86_64-unknown-linux-gnu.2.17",
    glibc_baseline: true,
    library_prefix: "lib",
    extension: "so",
};

/// Windows x64.
pub const WIN64: Platform = Platform {
    fmi_folder: "win64",
    triple: "x86_64-pc-windows-gnu",
    build_target: "x86_64-pc-windows-gnu",
    glibc_baseline: false,
    library_prefix: "",
    extension: "dll",
};

/// Every platform an FMU carries.
pub const PLATFORMS: [&Platform; 2] = [&LINUX64, &WIN64];

/// The MinGW-w64 linker rustc calls for `x86_64-pc-windows-gnu`.
const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";

impl Platform {
    /// The library cargo writes for the crate whose library is named `crate_library`.
    pub fn built_library(&self, target_dir: &Path, crate_library: &str) -> PathBuf {
        target_dir.join(self.triple).join("release").join(format!(
            "{}{crate_library}.{}",
            self.library_prefix, self.extension
        ))
    }

    /// The library's path inside the FMU archive.
    pub fn archive_entry(&self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.fmi_folder, self.extension
        )
    }
}

/// The toolchains that build every platform, checked or installed.
pub struct Toolchains {
    /// `xtask/.venv/bin`: `cargo-zigbuild` and the `zig` of the `ziglang` package.
    zig_bin: PathBuf,
}

impl Toolchains {
    /// Checks every toolchain, installing what is missing.
    pub fn ensure() -> Result<Toolchains, String> {
        ensure_rust_target(WIN64.triple)?;
        ensure_command(
            MINGW_GCC,
            "gcc-mingw-w64-x86-64",
            "the linker of the win64 DLLs",
        )?;
        let zig_bin = zig_venv()?;
        Ok(Toolchains { zig_bin })
    }

    /// Builds the release libraries of `packages` for `platform`.
    pub fn build(&self, platform: &Platform, packages: &[&str]) -> Result<(), String> {
        let mut command = if platform.glibc_baseline {
            // cargo-zigbuild finds zig through PATH (the ziglang package's `python -m
            // ziglang` beside it).
            let path = env::join_paths(
                std::iter::once(self.zig_bin.clone())
                    .chain(env::split_paths(&env::var_os("PATH").unwrap_or_default())),
            )
            .map_err(|e| format!("PATH: {e}"))?;
            let mut zigbuild = Command::new(self.zig_bin.join("cargo-zigbuild"));
            zigbuild
                .current_dir(root())
                .arg("zigbuild")
                .env("PATH", path);
            zigbuild
        } else {
            let mut build = cargo();
            build.arg("build");
            build
        };
        // The shipped library keeps its exported functions and nothing else: no symbol
        // table (a quarter of the DLL), no debug information.
        command.args(["--release", "--lib", "--target", platform.build_target]);
        command.args(["--config", "profile.release.strip=\"symbols\""]);
        for package in packages {
            command.args(["-p", package]);
        }
        run(
            &format!(
                "build the {} libraries ({})",
                platform.fmi_folder, platform.build_target
            ),
            &mut command,
        )
    }
}

/// Wine's 64-bit loader, installing Debian's `wine64` when it is missing.
pub fn wine() -> Result<PathBuf, String> {
    let find = || {
        // Debian's wine64 package puts the loader outside PATH; the `wine` package adds
        // the PATH wrapper.
        [
            PathBuf::from("/usr/lib/wine/wine64"),
            PathBuf::from("/usr/bin/wine64"),
        ]
        .into_iter()
        .find(|p| p.exists())
    };
    if let Some(path) = find() {
        return Ok(path);
    }
    apt_install(
        "wine64",
        "Wine, which runs the win64 FMU binaries in the tests",
    )?;
    find().ok_or_else(|| "the wine64 package is installed but has no /usr/lib/wine/wine64".into())
}

/// Adds the Rust standard library for `triple` with rustup unless it is there.
fn ensure_rust_target(triple: &str) -> Result<(), String> {
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map_err(|e| {
            format!(
                "rustup: {e}\n(the win64 FMU binaries need the Rust target {triple}; without \
                 rustup, install that target's standard library another way)"
            )
        })?;
    if String::from_utf8_lossy(&installed.stdout)
        .lines()
        .any(|l| l.trim() == triple)
    {
        return Ok(());
    }
    run(
        &format!("rustup target add {triple}"),
        Command::new("rustup").args(["target", "add", triple]),
    )
}

/// Checks that `program` runs; installs the Debian `package` that provides it otherwise.
fn ensure_command(program: &str, package: &str, purpose: &str) -> Result<(), String> {
    let runs = |p: &str| {
        Command::new(p)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    };
    if runs(program) {
        return Ok(());
    }
    apt_install(package, purpose)?;
    if runs(program) {
        Ok(())
    } else {
        Err(format!(
            "{program} ({purpose}) still does not run after installing {package}"
        ))
    }
}

/// The package lists of a fresh machine may be empty or old: they are updated once per run.
static APT_UPDATE: Once = Once::new();

/// Installs a Debian package with apt-get, as root or through `sudo -n`.
fn apt_install(package: &str, purpose: &str) -> Result<(), String> {
    let is_root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    let apt = |args: &[&str]| {
        let mut command = if is_root {
            Command::new("apt-get")
        } else {
            let mut sudo = Command::new("sudo");
            sudo.args(["-n", "apt-get"]);
            sudo
        };
        command.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        command
    };
    let explain = |e: String| {
        format!(
            "{e}\n({package} is needed for {purpose}: install it with \
             `apt-get install {package}`, or the same package of your distribution)"
        )
    };
    let mut updated = Ok(());
    APT_UPDATE.call_once(|| updated = run("apt-get update", &mut apt(&["update", "-qq"])));
    updated.map_err(explain)?;
    run(
        &format!("apt-get install {package}"),
        &mut apt(&["install", "-y", "-qq", "--no-install-recommends", package]),
    )
    .map_err(explain)
}

/// `xtask/.venv/bin` with the pinned `ziglang` and `cargo-zigbuild` of
/// `xtask/zig-requirements.txt`, creating the venv unless an up-to-date one exists.
fn zig_venv() -> Result<PathBuf, String> {
    let root = root();
    let requirements = root.join("xtask/zig-requirements.txt");
    let venv = root.join("xtask/.venv");
    crate::python_venv(
        &venv,
        &requirements,
        "the linux64 build (zig as a glibc 2.17 linker)",
    )?;
    Ok(venv.join("bin"))
}
