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
use fuzz::findings::{Guard, Known, Rule, Tally, Violation};

/// The seed of the run.
const SEED: u64 = 0x1a11_5eed;

/// Inputs per run: a simulation (and its calls) or a building block, in
/// turn. `JANUS_FUZZ_INPUTS` asks for another count (a longer local run).
const INPUTS: u64 = 50_000;

/// Defects of issue 11 open on this branch that the fuzz finds (or would,
/// if they did not hang or abort the process): each is tolerated (counted
/// and printed) or kept out of the generator. Fixed on other branches; empty
/// this list after merging them, and every one becomes a failure again.
const KNOWN_OPEN_DEFECTS: &[Known] = &[
    avoid(
        "1",
        "rho / radius near 0 is accepted; the first step hangs",
        Guard::TinyRho,
    ),
    avoid(
        "2",
        "the size query builds what it measures: a huge nb aborts",
        Guard::HugeSizeQuery,
    ),
    avoid(
        "3",
        "a huge thread count is accepted; creation does not return",
        Guard::HugeThreads,
    ),
    tolerate(
        "4",
        "with the accuracy knob the size query sizes other points than creation picks",
        "janus_simulation_create_in",
        Violation::SizeQueryTooSmall,
        &[],
    ),
    tolerate(
        "5",
        "b from 1e154, mu near 0, gmres_tol >= 1 are accepted",
        "janus_simulation_create",
        Violation::AcceptedOutOfRange,
        &["b", "params.mu", "options.gmres_tol"],
    ),
    tolerate(
        "5",
        "janus_adams_bashforth2 returns NaN or infinity with OK",
        "janus_adams_bashforth2",
        Violation::NonFiniteOk,
        &[],
    ),
    tolerate(
        "5",
        "janus_gmres with a tiny |b| returns x = 0 with OK",
        "janus_gmres",
        Violation::WrongResult,
        &["b scale", "b"],
    ),
    tolerate(
        "5",
        "mu near 0 or gmres_tol >= 1 is accepted: non-finite or wrong results follow",
        "janus_simulation_",
        Violation::NonFiniteOk,
        &["params.mu"],
    ),
    tolerate(
        "5",
        "gmres_tol >= 1 is accepted and read back",
        "janus_simulation_resolution",
        Violation::WrongResult,
        &["options.gmres_tol"],
    ),
    tolerate(
        "5",
        "an extreme dt, coordinate or angle is accepted and leaves the state unusable",
        "janus_simulation_step",
        Violation::UnusableState,
        &[
            "dt",
            "set_state.previous_dt",
            "x",
            "y",
            "theta",
            "set_state array",
            "params.mu",
        ],
    ),
    tolerate(
        "5",
        "an extreme angle, coordinate or dt gives NaN diagnostics with OK",
        "janus_simulation_diagnostics",
        Violation::NonFiniteOk,
        &["x", "y", "theta", "set_state array", "dt"],
    ),
    tolerate(
        "5",
        "a target coordinate near the largest double gives NaN fluid velocities with OK",
        "janus_simulation_fluid_velocity",
        Violation::NonFiniteOk,
        &["tx", "ty"],
    ),
    tolerate(
        "5",
        "a target coordinate near the largest double gives a NaN order parameter with OK",
        "janus_simulation_order_parameter",
        Violation::NonFiniteOk,
        &["tx", "ty"],
    ),
    tolerate(
        "ranges",
        "rho, radii, gamma, M, the shear rate and the Taylor-Green amplitude have no \
         bounds: an extreme one is accepted and the first step overflows",
        "janus_simulation_step",
        Violation::UnusableState,
        &[
            "params.rho",
            "radius",
            "params.gamma",
            "params.repulsion_modulus",
            "options.shear_rate",
            "options.taylor_green_amplitude",
            "options.taylor_green_length",
        ],
    ),
    tolerate(
        "ranges",
        "a huge rho, an extreme radius or coordinate gives NaN screened-Laplace layer \
         potentials with OK",
        "janus_screened_laplace_layer",
        Violation::NonFiniteOk,
        LAYER_RANGES,
    ),
    tolerate(
        "ranges",
        "an extreme radius, coordinate or mu gives NaN Stokes layer potentials with OK",
        "janus_stokes_",
        Violation::NonFiniteOk,
        LAYER_RANGES,
    ),
    tolerate(
        "7",
        "a flow callback calling back into its own handle gets PANIC (poisoned), \
         not a re-entrancy status",
        "janus_simulation_len (re-entered",
        Violation::Panic,
        &["reentrant flow"],
    ),
    tolerate(
        "new",
        "set_state accepts steps near 2^63: the step counter wraps negative",
        "janus_simulation_",
        Violation::WrongResult,
        &["set_state.steps"],
    ),
];

/// The parameters of a layer potential that have no bounds yet.
const LAYER_RANGES: &[&str] = &["rho", "mu", "radius", "x", "y", "tx", "ty"];

const fn avoid(item: &'static str, what: &'static str, guard: Guard) -> Known {
    Known {
        item,
        what,
        rule: Rule::Avoid(guard),
    }
}

const fn tolerate(
    item: &'static str,
    what: &'static str,
    entry: &'static str,
    violation: Violation,
    parameters: &'static [&'static str],
) -> Known {
    Known {
        item,
        what,
        rule: Rule::Tolerate {
            entry,
            violation,
            parameters,
        },
    }
}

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
