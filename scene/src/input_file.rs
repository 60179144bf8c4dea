//! Reading a file the runner is given (a scene, a checkpoint) as text, with
//! a bound: a path that is not a regular file (a device such as
//! `/dev/zero`, a FIFO, a directory) is refused before it is opened, a file
//! longer than its maximum before it is read, and no more than the maximum
//! plus one byte is ever read (should the file grow meanwhile). So no input
//! path makes the runner read without end, block on a pipe, or exhaust the
//! memory.

use std::io::Read;
use std::path::Path;

/// The largest scene file, bytes: 16 MiB. A scene is a few hundred bytes; a
/// `list` of [`crate::parse`]'s largest particle count (100 000) with three
/// coordinates of 25 characters each takes 7.5 MB.
pub const MAX_SCENE_BYTES: u64 = 16 << 20;

/// The largest checkpoint, bytes: 256 MiB. A checkpoint stores ten arrays
/// of 20 bytes per particle (20 MB for 100 000 particles) and the scene
/// text, at most [`MAX_SCENE_BYTES`] escaped into a TOML string (at most six
/// bytes for one).
pub const MAX_CHECKPOINT_BYTES: u64 = 256 << 20;

/// The largest output file a resume reads back (`series.csv`, the
/// trajectory), bytes: 4 GiB. A 2000-step run of 198 particles writes about
/// 1 MB of series and, with a frame every step, about 120 MB of trajectory.
pub const MAX_OUTPUT_BYTES: u64 = 4 << 30;

/// The text of the regular file at `path`, at most `max` bytes long; `what`
/// names the kind of file in the errors, which start with the path.
pub fn read_text(path: &Path, max: u64, what: &str) -> Result<String, String> {
    let at = path.display();
    let cannot = |e: std::io::Error| format!("{at}: cannot read: {e}");
    let meta = std::fs::metadata(path).map_err(cannot)?;
    if !meta.is_file() {
        let kind = match meta.is_dir() {
            true => "a directory",
            false => "a device, pipe or socket",
        };
        return Err(format!(
            "{at}: {kind}, not a regular file: a {what} must be a file"
        ));
    }
    let too_long =
        |len: u64| format!("{at}: {len} bytes or more, longer than a {what} may be ({max} bytes)");
    if meta.len() > max {
        return Err(too_long(meta.len()));
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .map_err(cannot)?
        .take(max + 1)
        .read_to_string(&mut text)
        .map_err(cannot)?;
    match text.len() as u64 > max {
        true => Err(too_long(text.len() as u64)),
        false => Ok(text),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 11: `[particles] path = "/dev/zero"` was read without end. A
    /// device, a directory and a file beyond the bound are refused at once,
    /// naming the path; a file within it is read.
    #[test]
    fn only_regular_files_within_the_bound_are_read() {
        for (path, want) in [
            ("/dev/zero", "not a regular file"),
            ("/tmp", "not a regular file"),
        ] {
            let e = read_text(Path::new(path), MAX_CHECKPOINT_BYTES, "checkpoint").unwrap_err();
            assert!(e.starts_with(path) && e.contains(want), "{e}");
            assert!(
                e.ends_with("not a regular file: a checkpoint must be a file"),
                "{e}"
            );
        }
        let dir = std::env::temp_dir().join(format!("janus-input-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("ten.toml");
        crate::output::write(&file, "0123456789").unwrap();
        assert_eq!(read_text(&file, 10, "scene").unwrap(), "0123456789");
        let e = read_text(&file, 9, "scene").unwrap_err();
        assert!(
            e.contains("10 bytes or more, longer than a scene may be (9 bytes)"),
            "{e}"
        );
        let e = read_text(&dir.join("missing.toml"), 9, "scene").unwrap_err();
        assert!(e.contains("cannot read"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
