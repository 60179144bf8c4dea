//! The checked-in `include/janus.h` is what cbindgen makes of this crate now
//! (like rustls-ffi's `ensure-header-updated`). With `JANUS_BLESS_HEADER=1`
//! the test writes the fresh header instead of failing.

use std::path::Path;

#[test]
fn header_is_up_to_date() {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")).unwrap();
    let mut fresh = Vec::new();
    cbindgen::Builder::new()
        .with_crate(crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen fails on capi/src")
        .write(&mut fresh);
    let path = crate_dir.join("../include/janus.h");
    if std::env::var_os("JANUS_BLESS_HEADER").is_some() {
        std::fs::write(&path, &fresh).unwrap();
    }
    let checked_in = std::fs::read(&path).unwrap_or_default();
    assert!(
        checked_in == fresh,
        "include/janus.h is stale: run JANUS_BLESS_HEADER=1 cargo test -p janus-capi --test header"
    );
}
