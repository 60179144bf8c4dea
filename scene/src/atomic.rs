//! Atomic file writes: every file of an output folder is written to a
//! temporary file `.NAME.tmp` in the same folder, flushed to disk and renamed
//! over `NAME`. A rename within one folder replaces the file in one step, so
//! a run interrupted at any moment (killed, crashed, out of disk) leaves at
//! `NAME` either the previous file or the new one, never a part of one; at
//! worst a stray `.NAME.tmp`, which the next write of `NAME` replaces and
//! [`crate::output::Layout::create`] removes.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// The temporary file a write of `path` goes through: `.NAME.tmp` beside it.
pub fn temporary(path: &Path) -> PathBuf {
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    path.with_file_name(format!(".{name}.tmp"))
}

/// Whether `name` is the name of a temporary file of [`atomic_write`].
pub fn is_temporary(name: &str) -> bool {
    name.strip_prefix('.')
        .and_then(|n| n.strip_suffix(".tmp"))
        .is_some_and(|n| !n.is_empty())
}

/// Writes the file at `path`: `fill` writes the content into the temporary
/// file, which is then flushed, synced and renamed over `path`. When `fill`
/// or any step fails, the temporary file is removed, `path` is as it was, and
/// the error names `path`.
pub fn atomic_write(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), String> {
    let tmp = temporary(path);
    let written = (|| {
        let mut w = BufWriter::new(File::create(&tmp)?);
        fill(&mut w)?;
        let file = w.into_inner().map_err(io::IntoInnerError::into_error)?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&tmp, path)
    })();
    written.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("{}: {e}", path.display())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("janus-atomic-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_write_replaces_the_file_whole_and_leaves_no_temporary() {
        let d = dir("whole");
        let path = d.join("series.csv");
        std::fs::write(&path, "old").unwrap();
        // a temporary file an interrupted write left behind
        std::fs::write(temporary(&path), "interrupted").unwrap();
        atomic_write(&path, |w| w.write_all(b"new content")).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new content");
        let names: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        assert_eq!(names, ["series.csv"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_failed_write_leaves_the_previous_file() {
        let d = dir("failed");
        let path = d.join("checkpoint.toml");
        std::fs::write(&path, "previous").unwrap();
        let e = atomic_write(&path, |w| {
            w.write_all(b"half of it")?;
            Err(io::Error::other("disk full"))
        })
        .unwrap_err();
        assert!(e.contains("checkpoint.toml: disk full"), "{e}");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "previous");
        assert!(!temporary(&path).exists());
        // a folder that does not exist: an error naming the file
        let e = atomic_write(&d.join("no/such.csv"), |w| w.write_all(b"x")).unwrap_err();
        assert!(e.contains("such.csv"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn temporary_names() {
        let tmp = temporary(Path::new("out/a/particles/step_0000010.csv"));
        assert_eq!(tmp, Path::new("out/a/particles/.step_0000010.csv.tmp"));
        assert!(is_temporary(".step_0000010.csv.tmp"));
        for other in ["step_0000010.csv", ".tmp", "notes.tmp", ".hidden"] {
            assert!(!is_temporary(other), "{other}");
        }
    }

    /// Every file the runner writes goes through [`atomic_write`]: no other
    /// source file creates or writes a file (nor has plotters write one).
    #[test]
    fn the_runner_writes_files_only_here() {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut checked = 0;
        for entry in std::fs::read_dir(&src).unwrap() {
            let path = entry.unwrap().path();
            if path.file_name().unwrap() == "atomic.rs" {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            // plotters' backends write their own files when given a path
            let plotters = ["BitMapBackend::new", "SVGBackend::new"];
            let calls = ["fs::write", "File::create", "OpenOptions", "fs::rename"];
            for call in calls.into_iter().chain(plotters) {
                assert!(!text.contains(call), "{} uses {call}", path.display());
            }
            checked += 1;
        }
        assert!(checked >= 18, "{checked} files");
    }
}
