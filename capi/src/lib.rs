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
//! - structs start with `size_t struct_size`, which the caller sets to its
//!   `sizeof` before `janus_*_default` fills them; the library reads and
//!   writes exactly that prefix ([`structs`]), so that older callers keep
//!   working;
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
///
/// 3: with `janus_params.kbt > 0`, a step whose move would overlap two
/// particles (at its end or on the way) is rejected by the hard core
/// (`janus_params.contact_gap`): it returns OK, the particles stay, time
/// and the step count advance, and `janus_step_report.rejected` is 1. ABI 2
/// returned OVERLAP or STEP_TOO_LARGE with the state unchanged. With
/// `kbt = 0` nothing changed; a caller of ABI 2 that retried a refused
/// thermal step with a smaller `dt` now gets OK (its shorter report has no
/// `rejected`: compare the step count and the positions).
///
/// 2: `janus_*_default` read the `struct_size` the caller set and write only
/// that many bytes (BAD_STRUCT_SIZE, nothing written, for 0 or an unknown
/// size). 1 wrote the library's whole struct and set `struct_size` itself,
/// which overran an older caller's shorter struct. A binary built for ABI 1
/// usually leaves `struct_size` unset before `janus_*_default` (ABI 1 did
/// not ask for it; one that set it to `sizeof` works unchanged). Against
/// this library that call then returns BAD_STRUCT_SIZE and writes nothing:
/// always for a zeroed struct, and for an uninitialised one unless its
/// first 8 bytes happen to equal an accepted size, when that prefix is
/// filled (the fields the caller sets beyond it are ignored, and a size
/// beyond the caller's struct overruns it as ABI 1 did). A create or
/// step that reads the unfilled struct fails with BAD_STRUCT_SIZE too.
/// Setting `struct_size = sizeof(...)` before each `janus_*_default` and
/// rebuilding is all such a program needs.
pub const JANUS_ABI_VERSION: u32 = 3;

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
