//! Caller-provided memory for a simulation, without touching the kernel.
//!
//! The kernel allocates with `alloc::vec::Vec`, and only when a simulation is
//! made. This crate's global allocator serves every allocation of the
//! library; by default it forwards to the system allocator. While a
//! simulation is created in caller memory (`janus_simulation_create_in`) the
//! creating thread has a [`Region`] installed, and allocations made on that
//! thread are carved from the caller's buffer by bumping a cursor (aligned as
//! each layout asks). A region stays registered until its handle is freed;
//! freeing a pointer inside any registered region does nothing, so dropping
//! the simulation (or a temporary freed during creation, or a `Vec` that
//! grew) never reaches the system allocator with a foreign pointer. A
//! reallocation out of a region allocates anew and copies.
//!
//! When the buffer runs out, an allocation falls back to the system
//! allocator and the region counts a spill; `janus_simulation_create_in`
//! refuses a creation that spilled (`JANUS_STATUS_BUFFER_TOO_SMALL`), so an
//! accepted handle lives entirely in the caller's buffer.
//!
//! The size query computes what bumping needs in closed form (the kernel's
//! footprints: `size + align - 1` bytes per allocation, an upper bound
//! whatever the alignment of the caller's buffer). The tests check it against
//! a `Measure`: the same creation with every allocation coming from the
//! system and adding `size + align - 1` bytes to a tally.
//!
//! [`try_box`] is the library's fallible `Box::new`: a failed allocation is
//! `JANUS_STATUS_OUT_OF_MEMORY`, never an abort.
//!
//! The thread-local mode is a `const`-initialised `Cell` of a `Copy` value:
//! reading it never allocates and needs no destructor. The registry is an
//! intrusive list threaded through the regions' headers, which live at the
//! start of the caller's buffers; a counter of live regions keeps the common
//! path (no region registered) to one atomic load.

use core::cell::Cell;
use core::ptr::{self, null_mut};
use core::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::Mutex;

use crate::status::{fail, janus_status};

/// The header of a caller's buffer, at its first suitably aligned byte.
pub(crate) struct Region {
    /// First byte after the header.
    start: usize,
    /// One past the last byte of the buffer.
    end: usize,
    /// Next free byte.
    cursor: usize,
    /// Allocations that did not fit and went to the system.
    spills: usize,
    /// The next registered region.
    next: *mut Region,
}

/// The tally of a measured creation.
#[cfg(test)]
pub(crate) struct Measure {
    bytes: usize,
}

/// Where this thread's allocations go.
#[derive(Clone, Copy)]
enum Mode {
    System,
    Bump(*mut Region),
    #[cfg(test)]
    Measure(*mut Measure),
}

std::thread_local! {
    static MODE: Cell<Mode> = const { Cell::new(Mode::System) };
}

/// The head of the list of registered regions.
struct Registry(*mut Region);
// SAFETY: the list is only read or changed under the mutex.
unsafe impl Send for Registry {}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry(null_mut()));
static LIVE: AtomicUsize = AtomicUsize::new(0);
/// Every allocation and reallocation served, for the no-allocation tests.
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

/// Bytes a buffer needs beyond the measured allocations: the header and its
/// alignment.
pub(crate) const HEADER_BYTES: usize =
    core::mem::size_of::<Region>() + core::mem::align_of::<Region>() - 1;

fn mode() -> Mode {
    MODE.try_with(Cell::get).unwrap_or(Mode::System)
}

/// True when `p` lies inside a registered region.
fn in_region(p: *mut u8) -> bool {
    if LIVE.load(Ordering::Acquire) == 0 {
        return false;
    }
    let a = p as usize;
    let list = REGISTRY.lock().unwrap_or_else(|e| e.into_inner());
    let mut r = list.0;
    while !r.is_null() {
        // SAFETY: registered regions are live until unregistered under the lock.
        let region = unsafe { &*r };
        if (region.start..region.end).contains(&a) {
            return true;
        }
        r = region.next;
    }
    false
}

/// The allocator of the library (see the module documentation).
pub struct Allocator;

unsafe impl GlobalAlloc for Allocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        match mode() {
            Mode::System => unsafe { System.alloc(layout) },
            #[cfg(test)]
            Mode::Measure(m) => {
                // SAFETY: the measure outlives its installation (see `measured`).
                unsafe { (*m).bytes += layout.size() + layout.align() - 1 };
                unsafe { System.alloc(layout) }
            }
            Mode::Bump(r) => {
                // SAFETY: the region outlives its installation (see `carve`).
                let region = unsafe { &mut *r };
                let at = region.cursor.next_multiple_of(layout.align());
                match at.checked_add(layout.size()) {
                    Some(end) if end <= region.end => {
                        region.cursor = end;
                        at as *mut u8
                    }
                    _ => {
                        region.spills += 1;
                        unsafe { System.alloc(layout) }
                    }
                }
            }
        }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        match mode() {
            Mode::System => {
                ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
                unsafe { System.alloc_zeroed(layout) }
            }
            _ => {
                let p = unsafe { self.alloc(layout) };
                if !p.is_null() {
                    // SAFETY: `p` holds `layout.size()` writable bytes.
                    unsafe { ptr::write_bytes(p, 0, layout.size()) };
                }
                p
            }
        }
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        if !in_region(p) {
            unsafe { System.dealloc(p, layout) }
        }
    }

    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if matches!(mode(), Mode::System) && !in_region(p) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
            return unsafe { System.realloc(p, layout, new_size) };
        }
        // SAFETY: `new_size` with the old alignment is a valid layout by the
        // contract of `realloc`.
        let new_layout = unsafe { Layout::from_size_align_unchecked(new_size, layout.align()) };
        let q = unsafe { self.alloc(new_layout) };
        if !q.is_null() {
            // SAFETY: both blocks hold at least the smaller size; they are distinct.
            unsafe { ptr::copy_nonoverlapping(p, q, layout.size().min(new_size)) };
            unsafe { self.dealloc(p, layout) };
        }
        q
    }
}

#[global_allocator]
static GLOBAL: Allocator = Allocator;

/// Allocations (and reallocations) served by the library's allocator so
/// far, on every thread. Not part of the C ABI; for tests.
#[doc(hidden)]
pub fn allocations() -> u64 {
    ALLOCATIONS.load(Ordering::Relaxed)
}

/// Installs `mode` on this thread for the duration of `f`.
fn with_mode<R>(mode: Mode, f: impl FnOnce() -> R) -> R {
    struct Restore(Mode);
    impl Drop for Restore {
        fn drop(&mut self) {
            MODE.with(|m| m.set(self.0));
        }
    }
    let _restore = Restore(MODE.with(|m| m.replace(mode)));
    f()
}

/// Runs `f` with every allocation of this thread on the system heap (for
/// objects that must outlive a region, such as a thread pool).
pub(crate) fn on_system_heap<R>(f: impl FnOnce() -> R) -> R {
    with_mode(Mode::System, f)
}

/// Runs `f` and returns, with its result, an upper bound on the bytes a
/// region must offer for the allocations `f` makes on this thread, header
/// included.
#[cfg(test)]
pub(crate) fn measured<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let mut m = Measure { bytes: 0 };
    let r = with_mode(Mode::Measure(&mut m), f);
    (r, HEADER_BYTES + m.bytes)
}

/// `Box::new(value)`, with a failed allocation a status instead of an abort.
pub(crate) fn try_box<T>(value: T) -> Result<Box<T>, janus_status> {
    let layout = Layout::new::<T>();
    if layout.size() == 0 {
        return Ok(Box::new(value));
    }
    // SAFETY: a layout of non-zero size.
    let p = unsafe { std::alloc::alloc(layout) }.cast::<T>();
    if p.is_null() {
        return Err(fail(
            janus_status::OutOfMemory,
            format_args!("{} bytes could not be reserved", layout.size()),
        ));
    }
    // SAFETY: `p` is a fresh allocation of `T`'s layout from the global
    // allocator, which `Box` frees with the same layout.
    unsafe {
        p.write(value);
        Ok(Box::from_raw(p))
    }
}

/// A registered region over a caller's buffer.
pub(crate) struct Carved(*mut Region);

// SAFETY: the region is only touched through the allocator under the
// registry's lock, or by its owner on the creating thread.
unsafe impl Send for Carved {}

/// Registers the caller's buffer `memory[..bytes]` and runs `f` with this
/// thread's allocations carved from it. Returns the region (to unregister
/// with [`release`] when everything allocated in it has been dropped), the
/// result of `f`, and whether everything fitted. `None` when the buffer
/// cannot even hold the header.
///
/// # Safety
/// `memory` must point to `bytes` writable bytes that nothing else uses
/// until [`release`].
pub(crate) unsafe fn carve<R>(
    memory: *mut u8,
    bytes: usize,
    f: impl FnOnce() -> R,
) -> Option<(Carved, R, bool)> {
    let base = memory as usize;
    let end = base.checked_add(bytes)?;
    let at = base.next_multiple_of(core::mem::align_of::<Region>());
    let start = at.checked_add(core::mem::size_of::<Region>())?;
    if start > end {
        return None;
    }
    let r = at as *mut Region;
    let mut list = REGISTRY.lock().unwrap_or_else(|e| e.into_inner());
    // SAFETY: `r` is aligned and inside the caller's buffer.
    unsafe {
        r.write(Region {
            start,
            end,
            cursor: start,
            spills: 0,
            next: list.0,
        })
    };
    list.0 = r;
    LIVE.fetch_add(1, Ordering::Release);
    drop(list);
    let out = with_mode(Mode::Bump(r), f);
    // SAFETY: registered, and only this thread bumps it.
    let fitted = unsafe { (*r).spills } == 0;
    Some((Carved(r), out, fitted))
}

/// Unregisters a region: its buffer returns to the caller.
pub(crate) fn release(region: Carved) {
    let mut list = REGISTRY.lock().unwrap_or_else(|e| e.into_inner());
    let mut link: *mut *mut Region = &mut list.0;
    // SAFETY: the list holds live regions; we unlink `region.0` under the lock.
    unsafe {
        while !(*link).is_null() {
            if *link == region.0 {
                *link = (*region.0).next;
                LIVE.fetch_sub(1, Ordering::Release);
                return;
            }
            link = &mut (**link).next;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    #[test]
    fn carved_allocations_stay_in_the_buffer_and_frees_are_ignored() {
        let mut buffer = vec![0u64; 256];
        let (base, bytes) = (buffer.as_mut_ptr().cast::<u8>(), 256 * 8);
        let inside = |p: *const u8| (base as usize..base as usize + bytes).contains(&(p as usize));
        let (region, v, fitted) = unsafe {
            carve(base, bytes, || {
                let mut v: Vec<f64> = Vec::with_capacity(4);
                v.extend([1.0, 2.0, 3.0, 4.0, 5.0]); // grows: realloc in the region
                let b = Box::new(7u8);
                drop(b);
                v
            })
        }
        .unwrap();
        assert!(fitted);
        assert!(inside(v.as_ptr().cast()));
        assert!(in_region(v.as_ptr() as *mut u8));
        assert_eq!(v, [1.0, 2.0, 3.0, 4.0, 5.0]);
        drop(v);
        release(region);
        assert!(!in_region(base.wrapping_add(64)));
    }

    #[test]
    fn a_small_buffer_spills_to_the_system_and_says_so() {
        let mut buffer = vec![0u64; 16];
        let (region, v, fitted) =
            unsafe { carve(buffer.as_mut_ptr().cast(), 128, || vec![0.0f64; 100]) }.unwrap();
        assert!(!fitted);
        assert!(!in_region(v.as_ptr() as *mut u8));
        drop(v);
        release(region);
        assert!(unsafe { carve(buffer.as_mut_ptr().cast(), 8, || ()) }.is_none());
    }

    #[test]
    fn the_measure_bounds_what_bumping_needs() {
        let make = || (vec![0u8; 3], vec![0.0f64; 10], vec![0u16; 5]);
        let (_, needed) = measured(make);
        let mut buffer = vec![0u8; needed + 1];
        // An odd start: the bound must hold for any alignment of the buffer.
        let base = unsafe { buffer.as_mut_ptr().add(1) };
        let (region, made, fitted) = unsafe { carve(base, needed, make) }.unwrap();
        assert!(fitted);
        drop(made);
        release(region);
    }
}
