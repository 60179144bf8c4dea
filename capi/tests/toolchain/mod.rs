//! Building and running the foreign test programs: the repository's paths,
//! the libjanus this test run built, scratch directories, and gcc, g++,
//! gfortran and valgrind invocations.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The directory with the libjanus.a and libjanus.so cargo built for this
/// test run: the test executable's own `deps` directory (cargo copies them
/// up to the profile directory only for `cargo build`).
pub fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().to_path_buf();
    for lib in ["libjanus.a", "libjanus.so"] {
        assert!(
            dir.join(lib).exists(),
            "{lib} not found in {}",
            dir.display()
        );
    }
    dir
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = lib_dir().join("../ffi-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

pub const SYSTEM_LIBS: [&str; 3] = ["-lpthread", "-ldl", "-lm"];

/// Compiles `source` of `ffi-tests/` (C, C++ or Fortran by extension) with
/// the header and links it statically against libjanus.a.
pub fn build(dir: &Path, source: &str, exe: &str) -> PathBuf {
    compile(dir, &root().join("ffi-tests").join(source), exe)
}

/// Compiles the program at `src` as [`build`] does, into `dir/exe`.
pub fn compile(dir: &Path, src: &Path, exe: &str) -> PathBuf {
    let include = root().join("include");
    let out = dir.join(exe);
    let mut cmd = match src.extension().and_then(|e| e.to_str()) {
        Some("c") => {
            let mut c = Command::new("gcc");
            c.args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-g"]);
            c
        }
        Some("cpp") => {
            let mut c = Command::new("g++");
            c.args(["-std=c++17", "-Wall", "-Wextra", "-Werror", "-g"]);
            c
        }
        _ => {
            let module = dir.join("janus.o");
            if !module.exists() {
                run(Command::new("gfortran")
                    .args(["-std=f2018", "-Wall", "-Werror", "-c", "-J"])
                    .arg(dir)
                    .arg(include.join("janus.f90"))
                    .arg("-o")
                    .arg(&module));
            }
            let mut c = Command::new("gfortran");
            c.args(["-std=f2018", "-Wall", "-g", "-I"])
                .arg(dir)
                .arg(&module);
            c
        }
    };
    run(cmd
        .arg("-I")
        .arg(&include)
        .arg(src)
        .arg(lib_dir().join("libjanus.a"))
        .args(SYSTEM_LIBS)
        .arg("-o")
        .arg(&out));
    out
}

/// `exe args` under valgrind: any memory error or leak fails.
pub fn valgrind(exe: &Path, args: &[&str]) -> String {
    run(valgrind_command(exe).args(args))
}

/// `exe` under valgrind, its arguments (and working directory) to be added:
/// any memory error or leak fails the run. Full stacks (50 frames), so that
/// the suppressions of `ffi-tests/valgrind.supp` can name outermost frames.
pub fn valgrind_command(exe: &Path) -> Command {
    let supp = root().join("ffi-tests/valgrind.supp");
    let mut cmd = Command::new("valgrind");
    cmd.args([
        "-q",
        "--error-exitcode=1",
        "--leak-check=full",
        "--num-callers=50",
    ])
    .arg(format!("--suppressions={}", supp.display()))
    .arg(exe);
    cmd
}
