//! Each handle's own thread pool, and a way into it that allocates nothing.
//!
//! `rayon::ThreadPool::install` from a thread outside the pool pushes the job
//! on the pool's injector queue, which allocates a new block every few dozen
//! jobs: a step run that way would allocate now and then. Instead, one
//! worker of the pool runs a serving loop for the handle's whole life; a
//! caller hands it a job (a borrowed closure) through a mutex and condition
//! variable, and waits until it is done. The job runs on a worker, so the
//! kernel's parallel loops split over the pool through the worker's own
//! deque, without the injector. The pool and the channel live on the system
//! heap, outside any caller memory: the pool's threads outlive calls. The
//! pool's threads are spawned here and joined when the executor is dropped,
//! so no thread of a freed handle is left running.

use std::any::Any;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;

use crate::arena;
use crate::status::{fail, janus_status};
use crate::structs::JANUS_MAX_THREADS;

/// A job borrowed from a waiting caller, its lifetime erased.
struct Job(*mut (dyn FnMut() + Send + 'static));

// SAFETY: the closure is `Send`, and the caller that owns it blocks until
// the worker has finished with it.
unsafe impl Send for Job {}

/// The hand-over between callers and the serving worker.
enum Slot {
    Idle,
    Posted(Job),
    Running,
    /// Finished; the panic payload if the job panicked.
    Done(Option<Box<dyn Any + Send>>),
    Quit,
    Exited,
}

struct Channel {
    slot: Mutex<Slot>,
    changed: Condvar,
}

impl Channel {
    fn lock(&self) -> MutexGuard<'_, Slot> {
        self.slot.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn wait_while<'a>(
        &self,
        guard: MutexGuard<'a, Slot>,
        busy: impl FnMut(&mut Slot) -> bool,
    ) -> MutexGuard<'a, Slot> {
        self.changed
            .wait_while(guard, busy)
            .unwrap_or_else(|e| e.into_inner())
    }

    /// The serving loop, on a worker of the pool, until `Quit`.
    fn serve(&self) {
        let mut slot = self.lock();
        loop {
            slot = self.wait_while(slot, |s| !matches!(s, Slot::Posted(_) | Slot::Quit));
            match core::mem::replace(&mut *slot, Slot::Running) {
                Slot::Posted(job) => {
                    drop(slot);
                    // SAFETY: the poster waits until `Done`; the job is live.
                    let outcome = catch_unwind(AssertUnwindSafe(|| unsafe { (*job.0)() }));
                    slot = self.lock();
                    *slot = Slot::Done(outcome.err());
                    self.changed.notify_all();
                }
                _ => {
                    *slot = Slot::Exited;
                    self.changed.notify_all();
                    return;
                }
            }
        }
    }
}

/// A thread pool with one worker serving jobs.
pub(crate) struct Executor {
    /// Dropped (the pool winds down) after `drop` has stopped the serving loop.
    pool: Option<rayon::ThreadPool>,
    /// The pool's threads, joined last.
    threads: Vec<JoinHandle<()>>,
    channel: Arc<Channel>,
}

/// The pool size for `options.threads` (header: 0 is RAYON_NUM_THREADS or
/// the number of CPUs, capped at [`JANUS_MAX_THREADS`]; 1 to the cap as
/// given); anything else is refused at once.
pub(crate) fn thread_count(requested: i64) -> Result<usize, janus_status> {
    match requested {
        0 => {
            let from_env = std::env::var_os("RAYON_NUM_THREADS")
                .and_then(|v| v.to_str()?.parse::<usize>().ok())
                .filter(|&k| k > 0);
            let cpus = || std::thread::available_parallelism().map_or(1, |k| k.get());
            Ok(from_env.unwrap_or_else(cpus).min(JANUS_MAX_THREADS as usize))
        }
        1..=JANUS_MAX_THREADS => Ok(requested as usize),
        _ => Err(fail(
            janus_status::InvalidParameter,
            format_args!(
                "options.threads = {requested} is outside 0..={JANUS_MAX_THREADS} (JANUS_MAX_THREADS)"
            ),
        )),
    }
}

impl Executor {
    /// A pool of `threads` threads (from [`thread_count`]), on the system heap.
    pub(crate) fn new(threads: usize) -> Result<Self, janus_status> {
        let failed = |status, e: &dyn core::fmt::Display| {
            fail(status, format_args!("a pool of {threads} threads: {e}"))
        };
        arena::on_system_heap(|| {
            let mut handles = Vec::new();
            handles
                .try_reserve_exact(threads)
                .map_err(|e| failed(janus_status::OutOfMemory, &e))?;
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .spawn_handler(|thread| {
                    handles.push(std::thread::Builder::new().spawn(|| thread.run())?);
                    Ok(())
                })
                .build()
                .map_err(|e| failed(janus_status::ThreadPool, &e))?;
            // Register every worker with crossbeam's epoch collector now: a
            // worker's first steal from another's deque pins the epoch, and the
            // first pin on a thread allocates its record. Without this, that
            // allocation could fall inside a step.
            pool.broadcast(|_| drop(crossbeam_epoch::pin()));
            let channel = Arc::new(Channel {
                slot: Mutex::new(Slot::Idle),
                changed: Condvar::new(),
            });
            let served = Arc::clone(&channel);
            pool.spawn(move || served.serve());
            Ok(Executor {
                pool: Some(pool),
                threads: handles,
                channel,
            })
        })
    }

    /// Runs `f` on the pool and returns its result; a panic in `f` resumes
    /// on the calling thread. Allocates nothing.
    pub(crate) fn run<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        let mut f = Some(f);
        let mut result = None;
        let mut job = || {
            if let Some(f) = f.take() {
                result = Some(f());
            }
        };
        let borrowed: *mut (dyn FnMut() + Send + '_) = &mut job;
        // SAFETY: only the lifetime changes; `job` outlives its use because
        // this function waits for `Done` before returning or unwinding.
        let erased: *mut (dyn FnMut() + Send + 'static) = unsafe { core::mem::transmute(borrowed) };
        let c = &self.channel;
        let mut slot = c.wait_while(c.lock(), |s| !matches!(s, Slot::Idle));
        *slot = Slot::Posted(Job(erased));
        c.changed.notify_all();
        slot = c.wait_while(slot, |s| !matches!(s, Slot::Done(_)));
        let panic = match core::mem::replace(&mut *slot, Slot::Idle) {
            Slot::Done(panic) => panic,
            _ => None,
        };
        c.changed.notify_all();
        drop(slot);
        if let Some(payload) = panic {
            resume_unwind(payload);
        }
        result.expect("the job ran to completion")
    }

    /// The number of threads of the pool.
    #[cfg(test)]
    pub(crate) fn threads(&self) -> usize {
        self.threads.len()
    }
}

impl Drop for Executor {
    /// Stops the serving loop and waits for it, so that no job of this
    /// handle can run afterwards, then stops the pool and joins its threads.
    fn drop(&mut self) {
        let c = &self.channel;
        let mut slot = c.wait_while(c.lock(), |s| !matches!(s, Slot::Idle));
        *slot = Slot::Quit;
        c.changed.notify_all();
        drop(c.wait_while(slot, |s| !matches!(s, Slot::Exited)));
        drop(self.pool.take());
        for t in self.threads.drain(..) {
            // A worker's panic was already reported by its job; nothing to add.
            let _ = t.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jobs_run_on_the_pool_with_borrowed_data() {
        for threads in [1, 3] {
            let exec = Executor::new(threads).unwrap();
            assert_eq!(exec.threads(), threads);
            let mut data = vec![1.0; 1000];
            let on_worker = exec.run(|| {
                use rayon::prelude::*;
                data.par_iter_mut().for_each(|v| *v *= 2.0);
                rayon::current_thread_index().is_some()
            });
            assert!(on_worker);
            assert!(data.iter().all(|v| *v == 2.0));
        }
    }

    #[test]
    fn a_panic_resumes_on_the_caller_and_the_executor_goes_on() {
        let exec = Executor::new(1).unwrap();
        let caught = catch_unwind(AssertUnwindSafe(|| exec.run(|| panic!("in a job"))));
        assert!(caught.is_err());
        assert_eq!(exec.run(|| 6 * 7), 42);
    }

    #[test]
    fn callers_on_two_threads_take_turns() {
        let exec = Executor::new(2).unwrap();
        let total: usize = std::thread::scope(|s| {
            let a = s.spawn(|| (0..50).map(|k| exec.run(move || k)).sum::<usize>());
            let b = s.spawn(|| (0..50).map(|k| exec.run(move || k)).sum::<usize>());
            a.join().unwrap() + b.join().unwrap()
        });
        assert_eq!(total, 2 * 49 * 50 / 2);
    }
}
