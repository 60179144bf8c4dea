//! # janus-capi
//!
//! The stable C ABI of the janus kernel: `libjanus.so`, `libjanus.a`, the
//! header `include/janus.h` (generated from this crate by cbindgen) and the
//! Fortran module `include/janus.f90`. This crate is the only place of the
//! project with `unsafe` code and foreign functions.
//!
//! Conventions (after rustls-ffi and FINUFFT):
//! - every entry returns a `janus_status` (0 = success) unless it cannot
//!   fail; `janus_status_message` turns it into a static string and
//!   `janus_last_error_message` gives the detail of the last failure;
//! - nothing unwinds into the caller: each entry runs in [`boundary::guard`];
//! - a simulation is an opaque handle (`janus_simulation *`), freed by
//!   `janus_simulation_free`;
//! - structs start with `size_t struct_size`, are filled by `janus_*_default`,
//!   and are read as prefixes ([`structs`]) so that older callers keep working;
//! - counts are `int64_t`, reals `double`, arrays separate and contiguous.
#![allow(non_camel_case_types)]

pub mod arena;
mod blocks;
mod boundary;
mod executor;
mod fields;
mod flow;
mod parts;
mod simulation;
pub mod status;
mod structs;

use core::ffi::c_char;

pub use blocks::*;
pub use fields::*;
pub use parts::*;
pub use simulation::*;
pub use status::janus_status;
pub use structs::*;

/// The version of the ABI this header describes. It changes only when an
/// existing entry, struct field or value changes meaning (never for
/// additions); compare it with `janus_abi_version()` at run time.
pub const JANUS_ABI_VERSION: u32 = 1;

/// The library's version, "major.minor.patch", NUL-terminated and static.
#[no_mangle]
pub extern "C" fn janus_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// The ABI version of the library, `JANUS_ABI_VERSION` of its header.
#[no_mangle]
pub extern "C" fn janus_abi_version() -> u32 {
    JANUS_ABI_VERSION
}
