//! A seeded random-input test of the C ABI (issue 11): every entry point on
//! arguments drawn from a mixture of valid, boundary and hostile values
//! (`fuzz/draw.rs`), simulations driven through sequences of calls
//! (`fuzz/handle.rs`) and the building blocks (`fuzz/blocks.rs`). The
//! invariants (`fuzz/findings.rs`): no PANIC status, no crash (the calls run
//! in this process), no call beyond a time bound, every failure with its own
//! detail and leaving the state and the caller's outputs as they were, no OK
//! result non-finite or failing its check.
//!
//! Bounded by construction: [`INPUTS`] inputs, each with at most four
//! particles of at most 16 points unless the accuracy knob picks more (or
//! 16 GMRES unknowns, 1000 iterations),
//! at most twelve calls on a handle. Deterministic: one seed, one thread of
//! inputs. The summary ("fuzz: N inputs, M calls, 0 findings ...") is
//! written to the process's stderr directly, past the test harness's output
//! capture, so that it shows in the output of `cargo test`.

mod fuzz {
    pub mod blocks;
    pub mod draw;
    pub mod findings;
    pub mod handle;
}

use std::io::Write;

use fuzz::draw::Draw;
use fuzz::findings::{Known, Tally};

/// The seed of the run.
const SEED: u64 = 0x1a11_5eed;

/// Inputs per run: a simulation (and its calls) or a building block, in
/// turn. `JANUS_FUZZ_INPUTS` asks for another count (a longer local run).
const INPUTS: u64 = 50_000;

/// Defects of issue 11 still open that the fuzz finds: each entry
/// tolerates (counts and prints) the findings it matches. Empty: every
/// defect the fuzz found is fixed, and any finding fails the test.
const KNOWN_OPEN_DEFECTS: &[Known] = &[];

#[test]
fn the_c_abi_survives_hostile_inputs() {
    let mut tally = Tally::new(KNOWN_OPEN_DEFECTS);
    let inputs = std::env::var("JANUS_FUZZ_INPUTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(INPUTS);
    for index in 0..inputs {
        let mut d = Draw::new(SEED, index);
        match index % 2 {
            0 => fuzz::handle::run(&mut d, &mut tally),
            _ => fuzz::blocks::run(&mut d, &mut tally),
        }
        tally.inputs += 1;
    }
    let report = tally.report("fuzz (C ABI)");
    // Past the harness's capture (which takes print! and eprint!): the
    // summary is part of every CI log.
    let _ = std::io::stderr().write_all(report.as_bytes());
    assert!(
        tally.findings.is_empty(),
        "{} findings (listed above)",
        tally.findings.len()
    );
}
