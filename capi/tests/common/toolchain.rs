//! Building and running the C, C++ and Fortran programs of the tests: paths,
//! scratch directories, a command that must succeed.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository's root.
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

/// Runs `cmd`; a failure (or a non-zero exit) fails the test with its output.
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

/// `exe` under valgrind (add its arguments): any memory error or leak fails
/// the run. The suppressions (`ffi-tests/valgrind.supp`) name what is not
/// ours; full stacks, so that they can be matched by their outermost frames.
pub fn valgrind(exe: &Path) -> Command {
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

/// What the Rust runtime in libjanus.a needs from the system.
pub const SYSTEM_LIBS: [&str; 3] = ["-lpthread", "-ldl", "-lm"];
