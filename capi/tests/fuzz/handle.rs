//! Simulations made from drawn parameters, options and particles (on the
//! heap or in caller memory), then driven by a drawn sequence of calls.
//! After every call: a failure leaves the state (`janus_simulation_get_state`
//! and `janus_simulation_resolution`, bit for bit) and the caller's outputs
//! as they were; a call that only reads changes nothing; an OK call writes
//! only finite values; a valid step never finds the state non-finite.

use core::ffi::c_void;
use core::mem::{offset_of, size_of};
use std::f64::consts::PI;
use std::ptr::null_mut;

use janus::*;

use super::draw::{Draw, HOSTILE_COUNTS, NON_POSITIVE_COUNTS};
use super::findings::{finite, Call, Tally, Violation};

/// Particle arrays hold this many particles; a drawn `nb` never exceeds it.
const CAPACITY: usize = 4;

/// Targets of the field evaluations.
const TARGETS: usize = 3;

/// What an output array holds before a call: a NaN with a payload no
/// computation makes, so that a write is seen.
const UNWRITTEN: u64 = 0x7ff4_dead_beef_cafe;

/// The older prefixes of `janus_params` (valid `struct_size` values).
pub const PARAMS_PREFIXES: [usize; 2] = [
    offset_of!(janus_params, gamma),
    offset_of!(janus_params, mu),
];

/// The older prefixes of `janus_options`.
pub const OPTIONS_PREFIXES: [usize; 4] = [
    offset_of!(janus_options, flow),
    offset_of!(janus_options, threads),
    offset_of!(janus_options, tolerance),
    offset_of!(janus_options, design_gap),
];

/// A background flow from C: shear at rate 0.05 per ns.
unsafe extern "C" fn shear_flow(_x: f64, y: f64, u: *mut f64, v: *mut f64, _user: *mut c_void) {
    unsafe {
        *u = 0.05 * y;
        *v = 0.0;
    }
}

/// A hostile background flow from C: NaN everywhere.
unsafe extern "C" fn nan_flow(_x: f64, _y: f64, u: *mut f64, v: *mut f64, _user: *mut c_void) {
    unsafe {
        *u = f64::NAN;
        *v = f64::NAN;
    }
}

/// What a re-entrant flow callback works with: its own handle (once it
/// exists) and the status of its last call back into it.
struct Reentry {
    sim: *mut janus_simulation,
    status: Option<janus_status>,
}

/// A background flow from C that calls back into its own handle
/// (`janus_simulation_len`) before answering with shear.
unsafe extern "C" fn reentrant_flow(x: f64, y: f64, u: *mut f64, v: *mut f64, user: *mut c_void) {
    let r = unsafe { &mut *user.cast::<Reentry>() };
    if !r.sim.is_null() {
        let mut nb = 0;
        r.status = Some(unsafe { janus_simulation_len(r.sim, &mut nb) });
    }
    unsafe { shear_flow(x, y, u, v, user) };
}

/// Everything a creation reads.
struct Recipe {
    params: janus_params,
    options: janus_options,
    nb: i64,
    /// `x, y, theta, b, radius`, each of [`CAPACITY`] values.
    arrays: [Vec<f64>; 5],
    /// The `flow_user` of a re-entrant flow callback.
    reentry: Box<Reentry>,
}

impl Recipe {
    fn draw(d: &mut Draw) -> Recipe {
        let mut p: janus_params = unsafe { std::mem::zeroed() };
        let mut o: janus_options = unsafe { std::mem::zeroed() };
        p.struct_size = size_of::<janus_params>();
        o.struct_size = size_of::<janus_options>();
        unsafe {
            janus_params_default(&mut p);
            janus_options_default(&mut o);
        }
        p.struct_size = d.struct_size(
            "params.struct_size",
            size_of::<janus_params>(),
            &PARAMS_PREFIXES,
        );
        p.rho = d.real_in("params.rho", 1.0, 10.0);
        p.gamma = d.real_in("params.gamma", 1.0, 6.0);
        p.repulsion_modulus = d.real_in("params.repulsion_modulus", 0.0, 3.0);
        p.repulsion_distance = d.real_in("params.repulsion_distance", 0.3, 1.0);
        p.mu = d.real_in("params.mu", 0.5, 2.0);
        o.struct_size = d.struct_size(
            "options.struct_size",
            size_of::<janus_options>(),
            &OPTIONS_PREFIXES,
        );
        o.points = d.int(
            "options.points",
            &[8, 12, 16],
            &[0, -2, 6, 7, 9, 1026, i64::MAX, i64::MIN],
        );
        o.gmres_tol = d.real_of("options.gmres_tol", &[1e-13, 1e-10, 1e-6]);
        o.gmres_restart = d.int("options.gmres_restart", &[5, 40], &HOSTILE_COUNTS);
        // The iteration limit is a cost parameter: at most 1000 (a
        // tolerance that cannot be reached runs to it).
        o.gmres_max_iters = d.int(
            "options.gmres_max_iters",
            &[200, 1000],
            &[0, 1, -1, i64::MIN],
        );
        let switch = [1, 1, 1, 0];
        o.hydrophobic = d.int("options.hydrophobic", &switch, &[2, -1, i64::MIN]);
        o.repulsion = d.int("options.repulsion", &switch, &[2, -1, i64::MIN]);
        o.hydrodynamics = d.int("options.hydrodynamics", &switch, &[2, -1, i64::MIN]);
        o.flow = d.int("options.flow", &[0, 1, 2, 3], &[4, -1, i64::MIN, i64::MAX]);
        o.shear_rate = d.real_in("options.shear_rate", -0.1, 0.1);
        o.taylor_green_amplitude = d.real_in("options.taylor_green_amplitude", -0.2, 0.2);
        o.taylor_green_length = d.real_in("options.taylor_green_length", 1.0, 4.0);
        let mut reentry = Box::new(Reentry {
            sim: null_mut(),
            status: None,
        });
        o.flow_callback = match (o.flow == 3, d.hostile("options.flow_callback")) {
            (false, _) => None,
            (true, true) => d.pick(&[None, Some(nan_flow)]),
            (true, false) if d.hostile("reentrant flow") => Some(reentrant_flow),
            (true, false) => Some(shear_flow),
        };
        o.flow_user = (&mut *reentry as *mut Reentry).cast();
        o.threads = d.int(
            "options.threads",
            &[1, 1, 2, 0],
            &[-1, i64::MIN, 257, 100_000, i64::MAX],
        );
        o.series_tol = d.real_of("options.series_tol", &[1e-17, 1e-12]);
        o.tolerance = d.real_of("options.tolerance", &[0.0, 0.0, 0.0, 1e-2, 1e-4, 1e-6]);
        o.design_gap = d.real("options.design_gap", 0.0);
        let nb = d.int("nb", &[1, 2, 3, 4], &NON_POSITIVE_COUNTS);
        // Neighbours 3 nm apart, jittered: surface gaps of at least 0.1 nm.
        let mut arrays: [Vec<f64>; 5] = Default::default();
        for i in 0..CAPACITY {
            let valid = [
                3.0 * i as f64 + d.uniform(-0.2, 0.2),
                d.uniform(-0.3, 0.3),
                d.uniform(-PI, PI),
                d.uniform(-2.0, 2.0),
                1.25,
            ];
            for (k, name) in ["x", "y", "theta", "b", "radius"].into_iter().enumerate() {
                arrays[k].push(d.real(name, valid[k]));
            }
        }
        Recipe {
            params: p,
            options: o,
            nb,
            arrays,
            reentry,
        }
    }

    /// The first parameter of an OK creation outside its documented range
    /// (the header's `janus_params`, `janus_options` and
    /// `janus_simulation_create`): such a creation must have failed. A field
    /// beyond the caller's `struct_size` is not read (it takes its default).
    fn out_of_range(&self) -> Option<&'static str> {
        let (p, o) = (&self.params, &self.options);
        let nb = self.nb.clamp(0, CAPACITY as i64) as usize;
        let [x, y, theta, b, radius] = self.arrays.each_ref().map(|a| &a[..nb]);
        let in_p = |offset: usize| offset < p.struct_size;
        let in_o = |offset: usize| offset < o.struct_size;
        let within = |v: f64, lo: f64, hi: f64| (lo..=hi).contains(&v);
        let all_within = |a: &[f64], lo, hi| a.iter().all(|&v| within(v, lo, hi));
        let tolerance = match in_o(offset_of!(janus_options, tolerance)) {
            true => o.tolerance,
            false => 0.0,
        };
        let flow = match in_o(offset_of!(janus_options, flow)) {
            true => o.flow,
            false => 0,
        };
        let (small, large) = radius
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(s, l), &c| (s.min(c), l.max(c)));
        let ranges = [
            ("x", all_within(x, -1e6, 1e6)),
            ("y", all_within(y, -1e6, 1e6)),
            ("theta", all_within(theta, -1e6, 1e6)),
            ("b", all_within(b, -1e3, 1e3)),
            (
                "radius",
                all_within(radius, 1e-3, 1e3) && large <= 10.0 * small,
            ),
            (
                "params.rho",
                radius.iter().all(|c| within(p.rho / c, 1e-4, 1e6)),
            ),
            (
                "params.gamma",
                !in_p(offset_of!(janus_params, gamma)) || p.gamma > 0.0 && p.gamma <= 1e6,
            ),
            (
                "params.repulsion_modulus",
                !in_p(offset_of!(janus_params, repulsion_modulus))
                    || within(p.repulsion_modulus, 0.0, 1e6),
            ),
            (
                "params.repulsion_distance",
                !in_p(offset_of!(janus_params, repulsion_distance))
                    || within(p.repulsion_distance, 1e-3, 1e3),
            ),
            (
                "params.mu",
                !in_p(offset_of!(janus_params, mu)) || within(p.mu, 1e-6, 1e6),
            ),
            (
                "options.gmres_tol",
                tolerance > 0.0 || o.gmres_tol > 0.0 && o.gmres_tol < 1.0,
            ),
            (
                "options.threads",
                !in_o(offset_of!(janus_options, threads)) || within(o.threads as f64, 0.0, 256.0),
            ),
            (
                "options.shear_rate",
                flow != 1 || within(o.shear_rate, -1e6, 1e6),
            ),
            (
                "options.taylor_green_amplitude",
                flow != 2 || within(o.taylor_green_amplitude, -1e6, 1e6),
            ),
            (
                "options.taylor_green_length",
                flow != 2 || within(o.taylor_green_length, 1e-3, 1e6),
            ),
        ];
        ranges.iter().find(|r| !r.1).map(|r| r.0)
    }

    fn describe(&self) -> String {
        let (p, o) = (&self.params, &self.options);
        let nb = self.nb.clamp(0, CAPACITY as i64) as usize;
        let [x, y, theta, b, radius] = &self.arrays;
        format!(
            "params {{ size {}, rho {:e}, gamma {:e}, M {:e}, rho0 {:e}, mu {:e} }}, options {{ size {}, points {}, gmres_tol {:e}, restart {}, max_iters {}, effects {} {} {}, flow {} ({:e}, {:e}, {:e}, callback {}), threads {}, series_tol {:e}, tolerance {:e}, design_gap {:e} }}, nb {}, x {:?}, y {:?}, theta {:?}, b {:?}, radius {:?}",
            p.struct_size, p.rho, p.gamma, p.repulsion_modulus, p.repulsion_distance, p.mu,
            o.struct_size, o.points, o.gmres_tol, o.gmres_restart, o.gmres_max_iters,
            o.hydrophobic, o.repulsion, o.hydrodynamics, o.flow, o.shear_rate,
            o.taylor_green_amplitude, o.taylor_green_length, o.flow_callback.is_some(),
            o.threads, o.series_tol, o.tolerance, o.design_gap, self.nb,
            &x[..nb], &y[..nb], &theta[..nb], &b[..nb], &radius[..nb],
        )
    }
}

/// A live handle and what made it.
struct Handle {
    sim: *mut janus_simulation,
    nb: usize,
    /// Parameters drawn hostile at creation and in every call since.
    hostile: Vec<&'static str>,
    recipe: String,
    /// The caller memory of a `janus_simulation_create_in` handle.
    _memory: Option<Vec<u8>>,
    /// The flow callback's view of the handle.
    reentry: Box<Reentry>,
}

/// The observable state of a handle: `get_state` and `resolution`.
#[derive(PartialEq)]
struct Snapshot {
    /// time, x, y, theta, previous_dt, previous_vx, previous_vy, previous_omega.
    reals: Vec<f64>,
    /// steps, has_previous.
    counts: [i64; 2],
    /// points, gmres_tol, series_tol (bits).
    resolution: [u64; 3],
}

impl Snapshot {
    fn of(sim: *mut janus_simulation, nb: usize) -> Option<Snapshot> {
        let mut r = vec![0.0; 2 + 6 * nb];
        let (mut steps, mut has) = (0, 0);
        let (head, arrays) = r.split_at_mut(2);
        let a = arrays.as_mut_ptr();
        let (time, pdt) = head.split_at_mut(1);
        let s = unsafe {
            janus_simulation_get_state(
                sim,
                &mut time[0],
                &mut steps,
                a,
                a.add(nb),
                a.add(2 * nb),
                &mut has,
                &mut pdt[0],
                a.add(3 * nb),
                a.add(4 * nb),
                a.add(5 * nb),
            )
        };
        let (mut points, mut gmres_tol, mut series_tol) = (0, 0.0, 0.0);
        let t = unsafe {
            janus_simulation_resolution(sim, &mut points, &mut gmres_tol, &mut series_tol)
        };
        (s == janus_status::Ok && t == janus_status::Ok).then(|| Snapshot {
            reals: r,
            counts: [steps, has],
            resolution: [points as u64, gmres_tol.to_bits(), series_tol.to_bits()],
        })
    }

    /// Bitwise equality of the state part (not the resolution).
    fn same_state(&self, other: &Snapshot) -> bool {
        self.counts == other.counts && bits(&self.reals) == bits(&other.reals)
    }

    fn same(&self, other: &Snapshot) -> bool {
        self.same_state(other) && self.resolution == other.resolution
    }

    /// Finite.
    fn sound(&self) -> bool {
        finite(&self.reals)
    }

    /// `steps >= 0` and `has_previous` 0 or 1.
    fn counted(&self) -> bool {
        self.counts[0] >= 0 && (0..=1).contains(&self.counts[1])
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// `n` values nothing has written.
fn unwritten(n: usize) -> Vec<f64> {
    vec![f64::from_bits(UNWRITTEN); n]
}

fn untouched(v: &[f64]) -> bool {
    v.iter().all(|x| x.to_bits() == UNWRITTEN)
}

/// One fuzz input: a creation, and if it succeeds, a sequence of calls on
/// the handle, then its release.
pub fn run(d: &mut Draw, t: &mut Tally) {
    let recipe = Recipe::draw(d);
    let hostile = d.take_hostile();
    let Some(mut h) = create(d, t, recipe, hostile) else {
        return;
    };
    h.reentry.sim = h.sim;
    for _ in 0..2 + d.below(10) {
        if !operate(d, t, &mut h) {
            break;
        }
    }
    t.count("janus_simulation_free");
    unsafe { janus_simulation_free(h.sim) };
}

/// Creates the handle of `recipe` on the heap or in caller memory (through
/// the size query), checking the creation's invariants.
fn create(
    d: &mut Draw,
    t: &mut Tally,
    recipe: Recipe,
    mut hostile: Vec<&'static str>,
) -> Option<Handle> {
    let (p, o) = (&recipe.params, &recipe.options);
    let pp = d.pointer("params", p as *const _ as *mut janus_params);
    let op = d.pointer("options", o as *const _ as *mut janus_options);
    let [x, y, theta, b, radius] = &recipe.arrays;
    let arrays = [x, y, theta, b, radius].map(|a| a.as_ptr());
    let arrays =
        [0, 1, 2, 3, 4].map(|k| d.pointer("particle array", arrays[k] as *mut f64) as *const f64);
    // A pointer no creation writes: a failure must leave it.
    let dangling = std::ptr::NonNull::<janus_simulation>::dangling().as_ptr();
    let mut out = dangling;
    let out_ptr = d.pointer("out", &mut out as *mut _);
    let mut memory = None;
    let in_caller_memory = d.chance(0.3);
    let entry = match in_caller_memory {
        true => "janus_simulation_create_in",
        false => "janus_simulation_create",
    };
    let mut exact = false;
    if in_caller_memory {
        let bytes = size_query(d, t, &recipe, &hostile)?;
        let given = match d.hostile("bytes") {
            true => d.pick(&[0, bytes / 2, bytes - 1]),
            false => bytes,
        };
        exact = given == bytes;
        let offset = d.below(8);
        memory = Some((vec![0u8; given + 8], offset, given));
    }
    hostile.extend(d.take_hostile());
    hostile.sort_unstable();
    hostile.dedup();
    let mut call = Call {
        entry,
        hostile: hostile.clone(),
        input: recipe.describe(),
    };
    let [ax, ay, at, ab, ar] = arrays;
    let status = match &mut memory {
        None => t.call(&call, || unsafe {
            janus_simulation_create(pp, op, recipe.nb, ax, ay, at, ab, ar, out_ptr)
        }),
        Some((buffer, offset, given)) => {
            let mem = unsafe { buffer.as_mut_ptr().add(*offset) }.cast::<c_void>();
            let mem = d.pointer("memory", mem);
            t.call(&call, || unsafe {
                janus_simulation_create_in(
                    pp, op, recipe.nb, ax, ay, at, ab, ar, mem, *given, out_ptr,
                )
            })
        }
    };
    if status != janus_status::Ok {
        if out != dangling {
            t.flag(&call, Violation::ChangedOnError);
        }
        if exact && status == janus_status::BufferTooSmall {
            t.flag(&call, Violation::SizeQueryTooSmall);
        }
        return None;
    }
    let nb = recipe.nb as usize;
    if out == dangling || out.is_null() {
        t.flag(&call, Violation::WrongResult);
        return None;
    }
    if let Some(what) = recipe.out_of_range() {
        call.input = format!("{what} out of range: {}", call.input);
        t.flag(&call, Violation::AcceptedOutOfRange);
    }
    if !Snapshot::of(out, nb).is_some_and(|s| s.sound()) {
        t.flag(&call, Violation::NonFiniteOk);
    }
    Some(Handle {
        sim: out,
        nb,
        hostile,
        recipe: call.input,
        _memory: memory.map(|m| m.0),
        reentry: recipe.reentry,
    })
}

/// `janus_simulation_workspace_size` for `recipe`, or (hostile) for another
/// count; the size when it is for `recipe` and OK.
fn size_query(
    d: &mut Draw,
    t: &mut Tally,
    recipe: &Recipe,
    hostile: &[&'static str],
) -> Option<usize> {
    let mut nb = recipe.nb;
    if d.hostile("workspace nb") {
        nb = d.pick(&[
            0,
            -1,
            i64::MIN,
            1 << 20,
            1 << 31,
            1 << 40,
            1 << 61,
            i64::MAX,
        ]);
    }
    let mut bytes = usize::MAX;
    let bytes_ptr = d.pointer("bytes", &mut bytes as *mut usize);
    let mut h = hostile.to_vec();
    h.extend(d.take_hostile());
    let call = Call {
        entry: "janus_simulation_workspace_size",
        hostile: h,
        input: format!("{}; queried nb {nb}", recipe.describe()),
    };
    let (p, o) = (&recipe.params, &recipe.options);
    let status = t.call(&call, || unsafe {
        janus_simulation_workspace_size(p, o, nb, bytes_ptr)
    });
    if status != janus_status::Ok {
        if bytes != usize::MAX {
            t.flag(&call, Violation::ChangedOnError);
        }
        return None;
    }
    // Every particle takes more than 8 bytes: beyond 2^61 of them the size
    // overflows `size_t` (OUT_OF_MEMORY).
    if nb >= 1 << 61 {
        t.flag(&call, Violation::WrongResult);
        return None;
    }
    // At most four particles of at most 1024 points: far below a gigabyte.
    if nb != recipe.nb || bytes == 0 || bytes > 1 << 30 {
        if nb == recipe.nb {
            t.flag(&call, Violation::WrongResult);
        }
        return None;
    }
    Some(bytes)
}

/// The calls a sequence is drawn from.
#[derive(Debug, Clone, Copy)]
enum Op {
    Step,
    GetState,
    SetState,
    Dynamics,
    Diagnostics,
    FluidVelocity,
    OrderParameter,
    Refine,
    Adapt,
    SetReference,
    Len,
    Resolution,
}

const OPS: [Op; 14] = [
    Op::Step,
    Op::Step,
    Op::Step,
    Op::GetState,
    Op::SetState,
    Op::Dynamics,
    Op::Diagnostics,
    Op::FluidVelocity,
    Op::OrderParameter,
    Op::Refine,
    Op::Adapt,
    Op::SetReference,
    Op::Len,
    Op::Resolution,
];

/// What one call on a handle did.
struct Outcome {
    call: Call,
    status: janus_status,
    /// The values an OK call wrote (output arrays hold [`UNWRITTEN`]
    /// before the call: entries left so are not checked).
    outputs: Vec<f64>,
    /// Whether every output is as it was before the call.
    untouched: bool,
    /// Outputs an OK call may leave NaN or infinite by the header (e.g.
    /// `local_s2` when every particle is isolated).
    allowed_non_finite: Vec<usize>,
    /// What an OK call may change.
    mutates: Mutates,
    /// An OK result failed its own check.
    wrong: bool,
}

impl Outcome {
    /// The outcome of a call whose outputs are `outputs`, arrays that held
    /// [`UNWRITTEN`] before it.
    fn new(call: Call, status: janus_status, outputs: Vec<f64>) -> Outcome {
        Outcome {
            call,
            status,
            untouched: untouched(&outputs),
            outputs,
            allowed_non_finite: Vec::new(),
            mutates: Mutates::Nothing,
            wrong: false,
        }
    }
}

/// What an OK call may change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mutates {
    Nothing,
    /// The points and tolerances (refinement), not the state.
    Resolution,
    /// The state (step, set_state).
    State,
}

impl Handle {
    /// The call of `entry` with the arguments just drawn.
    fn call(&self, d: &mut Draw, entry: &'static str, input: String) -> Call {
        let mut hostile = self.hostile.clone();
        hostile.extend(d.take_hostile());
        hostile.sort_unstable();
        hostile.dedup();
        Call {
            entry,
            hostile,
            input: format!("{input}; handle: {}", self.recipe),
        }
    }
}

/// Draws and makes one call on `h`, then checks it; false once the handle
/// must not be used again (a PANIC poisons it).
fn operate(d: &mut Draw, t: &mut Tally, h: &mut Handle) -> bool {
    let Some(before) = Snapshot::of(h.sim, h.nb) else {
        return false;
    };
    let sim = d.pointer("simulation", h.sim);
    let (o, valid_step) = match d.pick(&OPS) {
        Op::Step => step(d, t, h, sim),
        Op::GetState => (get_state(d, t, h, sim), false),
        Op::SetState => (set_state(d, t, h, sim, &before), false),
        Op::Dynamics => (dynamics(d, t, h, sim), false),
        Op::Diagnostics => (diagnostics(d, t, h, sim), false),
        Op::FluidVelocity => (field(d, t, h, sim, true), false),
        Op::OrderParameter => (field(d, t, h, sim, false), false),
        Op::Refine => (refine(d, t, h, sim, false), false),
        Op::Adapt => (refine(d, t, h, sim, true), false),
        Op::SetReference => {
            let call = h.call(d, "janus_simulation_set_reference", String::new());
            let status = t.call(&call, || unsafe { janus_simulation_set_reference(sim) });
            (Outcome::new(call, status, Vec::new()), false)
        }
        Op::Len => {
            let mut nb = -1;
            let p = d.pointer("nb", &mut nb as *mut i64);
            let call = h.call(d, "janus_simulation_len", String::new());
            let status = t.call(&call, || unsafe { janus_simulation_len(sim, p) });
            let mut o = Outcome::new(call, status, Vec::new());
            o.wrong = nb != h.nb as i64;
            (o, false)
        }
        Op::Resolution => (resolution(d, t, h, sim), false),
    };
    h.hostile = o.call.hostile.clone();
    if let Some(inner) = h.reentry.status.take() {
        let c = Call {
            entry: "janus_simulation_len (re-entered from the flow callback)",
            hostile: h.hostile.clone(),
            input: format!("during {}: {}", o.call.entry, o.call.input),
        };
        t.count(c.entry);
        match inner {
            janus_status::Reentrant => {}
            janus_status::Panic => t.flag(&c, Violation::Panic),
            _ => t.flag(&c, Violation::WrongResult),
        }
    }
    if o.status == janus_status::Panic {
        return false;
    }
    let after = Snapshot::of(h.sim, h.nb);
    let kept = after.as_ref().is_some_and(|a| a.same(&before));
    if o.status != janus_status::Ok {
        if !kept || !o.untouched {
            t.flag(&o.call, Violation::ChangedOnError);
        }
        // A NaN from the caller's flow is refused, rightly.
        let nan_flow = h.hostile.contains(&"options.flow_callback");
        if valid_step && !nan_flow && o.status == janus_status::NonFinite {
            t.flag(&o.call, Violation::UnusableState);
        }
        return true;
    }
    let changed_state = !after.as_ref().is_some_and(|a| a.same_state(&before));
    let reader = match o.mutates {
        Mutates::Nothing => !kept,
        Mutates::Resolution => changed_state,
        Mutates::State => false,
    };
    if reader {
        t.flag(&o.call, Violation::ChangedByReader);
    }
    let bad: Vec<(usize, f64)> = (o.outputs.iter().copied().enumerate())
        .filter(|&(k, v)| {
            !v.is_finite() && v.to_bits() != UNWRITTEN && !o.allowed_non_finite.contains(&k)
        })
        .collect();
    let sound = after.as_ref().is_some_and(Snapshot::sound);
    if !bad.is_empty() || !sound {
        let mut c = o.call;
        c.input = format!(
            "{}; non-finite outputs (index, value) {bad:?}, state sound {sound}",
            c.input
        );
        t.flag(&c, Violation::NonFiniteOk);
        return true;
    }
    if o.wrong || !after.as_ref().is_some_and(Snapshot::counted) {
        t.flag(&o.call, Violation::WrongResult);
    }
    true
}

/// The bytes of a caller's struct, to see whether a call wrote it.
fn bytes_of<T>(v: &T) -> Vec<u8> {
    unsafe { std::slice::from_raw_parts((v as *const T).cast::<u8>(), size_of::<T>()) }.to_vec()
}

/// `janus_simulation_step` with a drawn `dt` and report; the outcome, and
/// whether `dt` was valid.
fn step(d: &mut Draw, t: &mut Tally, h: &Handle, sim: *mut janus_simulation) -> (Outcome, bool) {
    let dt = d.real_in("dt", 0.001, 0.05);
    let valid_dt = !d.drew_hostile("dt");
    let mut report: janus_step_report = unsafe { std::mem::zeroed() };
    report.struct_size = size_of::<janus_step_report>();
    unsafe { janus_step_report_default(&mut report) };
    let u = f64::from_bits(UNWRITTEN);
    (report.hydrophobic_residual, report.mobility_residual) = (u, u);
    (
        report.seconds_hydrophobic,
        report.seconds_repulsion,
        report.seconds_flow,
    ) = (u, u, u);
    (report.seconds_mobility, report.seconds_advance) = (u, u);
    report.struct_size = d.struct_size(
        "report.struct_size",
        size_of::<janus_step_report>(),
        &[offset_of!(janus_step_report, seconds_hydrophobic)],
    );
    let before = bytes_of(&report);
    let p = match d.chance(0.3) {
        true => null_mut(),
        false => &mut report as *mut janus_step_report,
    };
    let input = format!(
        "dt {dt:e}, report size {} (NULL: {})",
        report.struct_size,
        p.is_null()
    );
    let call = h.call(d, "janus_simulation_step", input);
    let status = t.call(&call, || unsafe { janus_simulation_step(sim, dt, p) });
    let r = report;
    let reals = vec![
        r.hydrophobic_residual,
        r.mobility_residual,
        r.seconds_hydrophobic,
        r.seconds_repulsion,
        r.seconds_flow,
        r.seconds_mobility,
        r.seconds_advance,
    ];
    let mut o = Outcome::new(call, status, reals);
    o.untouched = bytes_of(&report) == before;
    o.mutates = Mutates::State;
    (o, valid_dt)
}

/// `janus_simulation_get_state` with drawn NULL outputs.
fn get_state(d: &mut Draw, t: &mut Tally, h: &Handle, sim: *mut janus_simulation) -> Outcome {
    let nb = h.nb;
    let mut out = unwritten(2 + 6 * nb);
    let (mut steps, mut has) = (i64::MIN, i64::MIN);
    let (head, arrays) = out.split_at_mut(2);
    let a = arrays.as_mut_ptr();
    let mut p: Vec<*mut f64> = (0..6).map(|k| unsafe { a.add(k * nb) }).collect();
    p.iter_mut()
        .for_each(|q| *q = d.pointer("get_state array", *q));
    let time = d.pointer("time", &mut head[0] as *mut f64);
    let pdt = d.pointer("previous_dt", &mut head[1] as *mut f64);
    let sp = d.pointer("steps", &mut steps as *mut i64);
    let hp = d.pointer("has_previous", &mut has as *mut i64);
    let call = h.call(d, "janus_simulation_get_state", String::new());
    let status = t.call(&call, || unsafe {
        janus_simulation_get_state(sim, time, sp, p[0], p[1], p[2], hp, pdt, p[3], p[4], p[5])
    });
    let mut o = Outcome::new(call, status, out);
    o.untouched &= steps == i64::MIN && has == i64::MIN;
    o.wrong = status == janus_status::Ok && (steps < 0 || !(0..=1).contains(&has));
    o
}

/// `janus_simulation_set_state` with the current state, drawn hostile in
/// places; an OK call must read back exactly as given.
fn set_state(
    d: &mut Draw,
    t: &mut Tally,
    h: &Handle,
    sim: *mut janus_simulation,
    now: &Snapshot,
) -> Outcome {
    let nb = h.nb;
    let r = &now.reals;
    let time = d.real("set_state.time", r[0]);
    let previous_dt = d.real_of("set_state.previous_dt", &[r[1], 0.01]);
    let arrays: Vec<Vec<f64>> = (0..6)
        .map(|k| d.reals("set_state array", &r[2 + k * nb..2 + (k + 1) * nb]))
        .collect();
    let steps = d.int(
        "set_state.steps",
        &[now.counts[0], 0, 5, 1 << 53],
        &[-1, i64::MIN, i64::MAX, (1 << 53) + 1],
    );
    let has = d.int("set_state.has_previous", &[0, 1], &[2, -1, i64::MIN]);
    let p: Vec<*const f64> = arrays
        .iter()
        .map(|a| d.pointer("set_state array pointer", a.as_ptr() as *mut f64) as *const f64)
        .collect();
    let input = format!("time {time:e}, steps {steps}, has_previous {has}, previous_dt {previous_dt:e}, arrays {arrays:?}");
    let call = h.call(d, "janus_simulation_set_state", input);
    let status = t.call(&call, || unsafe {
        janus_simulation_set_state(
            sim,
            time,
            steps,
            p[0],
            p[1],
            p[2],
            has,
            previous_dt,
            p[3],
            p[4],
            p[5],
        )
    });
    let mut o = Outcome::new(call, status, Vec::new());
    o.mutates = Mutates::State;
    if status == janus_status::Ok {
        let mut want = vec![time, if has != 0 { previous_dt } else { 0.0 }];
        for (k, a) in arrays.iter().enumerate() {
            match (k >= 3, has != 0) {
                (true, false) => want.extend(vec![0.0; nb]),
                _ => want.extend(a),
            }
        }
        let got = Snapshot::of(h.sim, nb);
        o.wrong = !got.is_some_and(|g| {
            bits(&g.reals) == bits(&want) && g.counts == [steps, (has != 0) as i64]
        });
    }
    o
}

/// `janus_simulation_dynamics` with drawn NULL outputs.
fn dynamics(d: &mut Draw, t: &mut Tally, h: &Handle, sim: *mut janus_simulation) -> Outcome {
    let nb = h.nb;
    let mut out = unwritten(6 * nb + 2);
    let a = out.as_mut_ptr();
    // Six arrays of nb, then the two energies.
    let p: Vec<*mut f64> = (0..8)
        .map(|k| {
            d.pointer("dynamics output", unsafe {
                a.add(k.min(6) * nb + k.saturating_sub(6))
            })
        })
        .collect();
    let call = h.call(d, "janus_simulation_dynamics", String::new());
    let status = t.call(&call, || unsafe {
        janus_simulation_dynamics(sim, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7])
    });
    Outcome::new(call, status, out)
}

/// `janus_simulation_diagnostics` with a drawn struct size.
fn diagnostics(d: &mut Draw, t: &mut Tally, h: &Handle, sim: *mut janus_simulation) -> Outcome {
    let mut g: janus_diagnostics = unsafe { std::mem::zeroed() };
    g.struct_size = size_of::<janus_diagnostics>();
    unsafe { janus_diagnostics_default(&mut g) };
    let u = f64::from_bits(UNWRITTEN);
    (
        g.energy_hydrophobic,
        g.energy_repulsion,
        g.s2,
        g.local_s2,
        g.strain,
    ) = (u, u, u, u, u);
    (
        g.area_fraction,
        g.center_x,
        g.center_y,
        g.closest_gap,
        g.predicted_error,
    ) = (u, u, u, u, u);
    g.struct_size = d.struct_size(
        "diagnostics.struct_size",
        size_of::<janus_diagnostics>(),
        &[offset_of!(janus_diagnostics, closest_gap)],
    );
    let before = bytes_of(&g);
    let p = d.pointer("diagnostics", &mut g as *mut janus_diagnostics);
    let call = h.call(
        d,
        "janus_simulation_diagnostics",
        format!("size {}", g.struct_size),
    );
    let status = t.call(&call, || unsafe { janus_simulation_diagnostics(sim, p) });
    let values = vec![
        g.energy_hydrophobic,
        g.energy_repulsion,
        g.s2,
        g.local_s2,
        g.strain,
        g.area_fraction,
        g.center_x,
        g.center_y,
        g.closest_gap,
        g.predicted_error,
    ];
    let untouched = bytes_of(&g) == before;
    let mut o = Outcome::new(call, status, values);
    o.untouched = untouched;
    // NaN by the header: local_s2 (every particle isolated), strain
    // (undefined); closest_gap is infinite for one particle.
    o.allowed_non_finite = match h.nb {
        1 => vec![3, 4, 8],
        _ => vec![3, 4],
    };
    o
}

/// `janus_simulation_fluid_velocity` (`fluid`) or
/// `janus_simulation_order_parameter` at drawn targets.
fn field(
    d: &mut Draw,
    t: &mut Tally,
    h: &Handle,
    sim: *mut janus_simulation,
    fluid: bool,
) -> Outcome {
    let m = d.int("m", &[0, 1, 2, 3], &NON_POSITIVE_COUNTS);
    let tx: Vec<f64> = (0..TARGETS).map(|_| d.real_in("tx", -4.0, 13.0)).collect();
    let ty: Vec<f64> = (0..TARGETS).map(|_| d.real_in("ty", -4.0, 4.0)).collect();
    let mut out = unwritten(2 * TARGETS);
    let (u, v) = out.split_at_mut(TARGETS);
    let (px, py) = (
        d.pointer("tx", tx.as_ptr() as *mut f64) as *const f64,
        d.pointer("ty", ty.as_ptr() as *mut f64) as *const f64,
    );
    let (pu, pv) = (
        d.pointer("u", u.as_mut_ptr()),
        d.pointer("v", v.as_mut_ptr()),
    );
    let input = format!("m {m}, tx {tx:?}, ty {ty:?}");
    let entry = match fluid {
        true => "janus_simulation_fluid_velocity",
        false => "janus_simulation_order_parameter",
    };
    let call = h.call(d, entry, input);
    let status = t.call(&call, || unsafe {
        match fluid {
            true => janus_simulation_fluid_velocity(sim, m, px, py, pu, pv),
            false => janus_simulation_order_parameter(sim, m, px, py, pu),
        }
    });
    Outcome::new(call, status, out)
}

/// `janus_simulation_refine` (or, with `adapt`, `janus_simulation_adapt`):
/// OK gives 0 or a valid point count, and keeps the state.
fn refine(
    d: &mut Draw,
    t: &mut Tally,
    h: &Handle,
    sim: *mut janus_simulation,
    adapt: bool,
) -> Outcome {
    let mut points = i64::MIN;
    let p = d.pointer("points", &mut points as *mut i64);
    let entry = if adapt {
        "janus_simulation_adapt"
    } else {
        "janus_simulation_refine"
    };
    let call = h.call(d, entry, String::new());
    let status = t.call(&call, || unsafe {
        if adapt {
            janus_simulation_adapt(sim, p)
        } else {
            janus_simulation_refine(sim, p)
        }
    });
    let mut o = Outcome::new(call, status, Vec::new());
    o.untouched = points == i64::MIN;
    o.mutates = Mutates::Resolution;
    o.wrong = status == janus_status::Ok
        && !(points == 0 || (8..=1024).contains(&points) && points % 2 == 0);
    o
}

/// `janus_simulation_resolution`: OK gives a valid point count and
/// tolerances in (0, 1).
fn resolution(d: &mut Draw, t: &mut Tally, h: &Handle, sim: *mut janus_simulation) -> Outcome {
    let (mut points, mut tols) = (i64::MIN, unwritten(2));
    let pp = d.pointer("points", &mut points as *mut i64);
    let pg = d.pointer("gmres_tol", &mut tols[0] as *mut f64);
    let ps = d.pointer("series_tol", &mut tols[1] as *mut f64);
    let call = h.call(d, "janus_simulation_resolution", String::new());
    let status = t.call(&call, || unsafe {
        janus_simulation_resolution(sim, pp, pg, ps)
    });
    let wrong = status == janus_status::Ok
        && !((8..=1024).contains(&points) && tols.iter().all(|t| *t > 0.0 && *t < 1.0));
    let mut o = Outcome::new(call, status, tols);
    o.untouched &= points == i64::MIN;
    o.wrong = wrong;
    o
}
