//! A binding generated from the header and checked in: the test that makes
//! it fails when the checked-in file differs from what the generator makes
//! now, and rewrites it instead when the bless variable is set.
#![allow(dead_code)]

use crate::toolchain::root;

/// Fails unless the file at `path` (relative to the repository) equals
/// `fresh`; with the environment variable `bless` set, writes `fresh` there
/// first. `test` names the test target, for the message.
pub fn assert_fresh(path: &str, fresh: &str, bless: &str, test: &str) {
    let file = root().join(path);
    if std::env::var_os(bless).is_some() {
        std::fs::write(&file, fresh).unwrap();
    }
    let checked_in = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        checked_in == fresh,
        "{path} is stale: run {bless}=1 cargo test --release -p janus-capi --test {test}"
    );
}
