//! What the fuzz checks after every call, what it found, and which findings
//! are known open defects of issue 11 (tolerated, counted and printed, so
//! that emptying the list after the fixes makes every one of them fail).

use std::collections::BTreeMap;
use std::fmt::Write;
use std::time::{Duration, Instant};

use janus::status::janus_last_error_message;
use janus::{janus_gmres_workspace_size, janus_status};

/// A broken invariant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Violation {
    /// JANUS_STATUS_PANIC: a bug reached the boundary.
    Panic,
    /// Status OK with a NaN or infinite output (or state).
    NonFiniteOk,
    /// A failed call changed the handle's state or the caller's outputs.
    ChangedOnError,
    /// A call that only reads changed the handle's state.
    ChangedByReader,
    /// A failed call left no detail in `janus_last_error_message`.
    NoDetail,
    /// Status OK for a value the issue says must be refused.
    AcceptedOutOfRange,
    /// Status OK with a result that fails its check (GMRES: the true
    /// residual of the returned `x` above the tolerance; a size query: not
    /// the closed form).
    WrongResult,
    /// A step with a valid `dt` failed NON_FINITE on a state that earlier
    /// OK calls made: the state was left unusable.
    UnusableState,
    /// `janus_simulation_create_in` refused the size that
    /// `janus_simulation_workspace_size` reported for the same arguments.
    SizeQueryTooSmall,
    /// A call ran longer than [`CALL_TIME_BOUND`].
    Slow,
}

/// Longest a single call may take. Every input is small (at most four
/// particles of at most 16 points unless the accuracy knob picks more,
/// sixteen GMRES unknowns): the slowest
/// valid call measured takes well under a second on this machine, so a call
/// beyond this bound is a hang in the making, not a slow machine.
pub const CALL_TIME_BOUND: Duration = Duration::from_secs(20);

/// A known open defect: the item of issue 11 (or where it was found),
/// what it is, and the findings it tolerates: those of `violation` at an
/// entry whose name starts with `entry`, when one of `parameters` was drawn
/// hostile (any input if empty).
#[derive(Debug, Clone, Copy)]
pub struct Known {
    pub item: &'static str,
    pub what: &'static str,
    pub entry: &'static str,
    pub violation: Violation,
    pub parameters: &'static [&'static str],
}

/// One call about to be made: its entry, the parameters drawn hostile, and
/// a description of its arguments (printed with a finding).
pub struct Call {
    pub entry: &'static str,
    pub hostile: Vec<&'static str>,
    pub input: String,
}

/// One broken invariant, with the input that broke it.
#[derive(Debug, Clone)]
pub struct Finding {
    pub entry: &'static str,
    pub violation: Violation,
    /// The parameters drawn hostile (for a handle: at its creation and in
    /// every call on it so far).
    pub hostile: Vec<&'static str>,
    pub input: String,
}

impl Finding {
    fn matches(&self, k: &Known) -> bool {
        self.entry.starts_with(k.entry)
            && k.violation == self.violation
            && (k.parameters.is_empty() || k.parameters.iter().any(|p| self.hostile.contains(p)))
    }
}

/// The counts and findings of a fuzz run.
pub struct Tally {
    known: &'static [Known],
    pub inputs: u64,
    pub calls: u64,
    pub findings: Vec<Finding>,
    /// Per known defect (its index): tolerated findings and the first one.
    tolerated: BTreeMap<usize, (u64, Finding)>,
    slowest: (Duration, &'static str),
    /// Calls per entry.
    by_entry: BTreeMap<&'static str, u64>,
}

impl Tally {
    pub fn new(known: &'static [Known]) -> Tally {
        Tally {
            known,
            inputs: 0,
            calls: 0,
            findings: Vec::new(),
            tolerated: BTreeMap::new(),
            slowest: (Duration::ZERO, ""),
            by_entry: BTreeMap::new(),
        }
    }

    /// Makes the call `f` described by `call`: counts and times it, and
    /// flags a PANIC, a failure without its own detail, or a call beyond
    /// [`CALL_TIME_BOUND`].
    pub fn call(&mut self, call: &Call, f: impl FnOnce() -> janus_status) -> janus_status {
        let sentinel = set_sentinel_detail();
        let start = Instant::now();
        let status = f();
        let elapsed = start.elapsed();
        self.count(call.entry);
        if elapsed > self.slowest.0 {
            self.slowest = (elapsed, call.entry);
        }
        if elapsed > CALL_TIME_BOUND {
            self.flag(call, Violation::Slow);
        }
        let violation = match status {
            janus_status::Ok => None,
            janus_status::Panic => Some(Violation::Panic),
            _ => {
                let detail = last_error();
                (detail.is_empty() || detail == sentinel).then_some(Violation::NoDetail)
            }
        };
        if let Some(v) = violation {
            self.flag(call, v);
        }
        status
    }

    /// Counts a call of `entry` (one that returns no status is counted
    /// here directly).
    pub fn count(&mut self, entry: &'static str) {
        self.calls += 1;
        *self.by_entry.entry(entry).or_default() += 1;
    }

    /// Records that `call` broke `violation`.
    pub fn flag(&mut self, call: &Call, violation: Violation) {
        self.record(Finding {
            entry: call.entry,
            violation,
            hostile: call.hostile.clone(),
            input: call.input.clone(),
        });
    }

    /// Records a broken invariant: tolerated if a known defect matches it.
    fn record(&mut self, finding: Finding) {
        match self.known.iter().position(|k| finding.matches(k)) {
            Some(k) => self.tolerated.entry(k).or_insert((0, finding)).0 += 1,
            None => self.findings.push(finding),
        }
    }

    /// The summary: counts, findings, and what was tolerated.
    pub fn report(&self, name: &str) -> String {
        let mut s = String::new();
        let tolerated: u64 = self.tolerated.values().map(|t| t.0).sum();
        let _ = writeln!(
            s,
            "{name}: {} inputs, {} calls, {} findings ({tolerated} tolerated as known open defects); slowest call {:.3} s ({})",
            self.inputs,
            self.calls,
            self.findings.len(),
            self.slowest.0.as_secs_f64(),
            self.slowest.1,
        );
        let per_entry: Vec<String> = self
            .by_entry
            .iter()
            .map(|(e, n)| format!("{e} {n}"))
            .collect();
        let _ = writeln!(s, "  calls per entry: {}", per_entry.join(", "));
        for f in self.findings.iter().take(20) {
            let _ = writeln!(
                s,
                "  FINDING {:?} in {} (hostile: {:?}): {}",
                f.violation, f.entry, f.hostile, f.input
            );
        }
        for (i, k) in self.known.iter().enumerate() {
            if let Some((n, f)) = self.tolerated.get(&i) {
                let _ = writeln!(
                    s,
                    "  tolerated (issue 11 item {}, {}): {n} x {:?} in {}, e.g. {}",
                    k.item,
                    k.what,
                    f.violation,
                    f.entry,
                    f.input.chars().take(240).collect::<String>()
                );
            }
        }
        s
    }
}

/// False when any value is NaN or infinite.
pub fn finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// The detail of the last failure on this thread.
pub fn last_error() -> String {
    let mut buf = [0 as core::ffi::c_char; 512];
    unsafe { janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
    let text = unsafe { core::ffi::CStr::from_ptr(buf.as_ptr()) };
    text.to_string_lossy().into_owned()
}

/// A count no input uses: its refusal leaves a detail no fuzzed call can.
const SENTINEL_COUNT: i64 = -7777;

/// Makes the last error a sentinel (a refused GMRES size query with a count
/// no input uses) and returns it: a failure that does not record its own
/// detail leaves it in place.
fn set_sentinel_detail() -> String {
    let mut len = 0;
    let s = unsafe { janus_gmres_workspace_size(SENTINEL_COUNT, 1, &mut len) };
    assert_eq!(s, janus_status::NoParticles);
    last_error()
}
