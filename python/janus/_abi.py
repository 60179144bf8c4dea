# _abi.py -- the ctypes layer of the janus C ABI, generated from
# include/janus.h by capi/tests/python.rs; do not edit. Regenerate with:
#   JANUS_BLESS_PYTHON=1 cargo test --release -p janus-capi --test python
#
# Checked there against gcc (every struct's size, every field's offset and
# size, every constant), against the header (every field's and prototype's
# kinds) and against libjanus.so (every symbol is bound).
"""The janus C ABI as ctypes declarations, one per declaration of janus.h.

Integer constants and enum values keep the header's names; each enum is its
integer type; each struct a ``ctypes.Structure`` with the same fields in the
same order, and a dataclass record of its number fields (``StepReport`` for
``janus_step_report``) with ``from_c`` and ``to_c``; each callback type a
``ctypes.CFUNCTYPE``. ``PROTOTYPES`` maps every function to its restype and
argtypes; ``bind(lib)`` sets them on a loaded library. The C prototypes and
their documentation are the comments above each entry.
"""

from __future__ import annotations

import ctypes as C
import dataclasses
from typing import Any, ClassVar, Dict, Tuple

# The version of the ABI this header describes. It changes only when an
# existing entry, struct field or value changes meaning (never for
# additions); compare it with `janus_abi_version()` at run time.
#
# 3: with `janus_params.kbt > 0`, a step whose move would overlap two
# particles (at its end or on the way) is rejected by the hard core
# (`janus_params.contact_gap`): it returns OK, the particles stay, time
# and the step count advance, and `janus_step_report.rejected` is 1. ABI 2
# returned OVERLAP or STEP_TOO_LARGE with the state unchanged. With
# `kbt = 0` nothing changed; a caller of ABI 2 that retried a refused
# thermal step with a smaller `dt` now gets OK (its shorter report has no
# `rejected`: compare the step count and the positions).
#
# 2: `janus_*_default` read the `struct_size` the caller set and write only
# that many bytes (BAD_STRUCT_SIZE, nothing written, for 0 or an unknown
# size). 1 wrote the library's whole struct and set `struct_size` itself,
# which overran an older caller's shorter struct. A binary built for ABI 1
# usually leaves `struct_size` unset before `janus_*_default` (ABI 1 did
# not ask for it; one that set it to `sizeof` works unchanged). Against
# this library that call then returns BAD_STRUCT_SIZE and writes nothing:
# always for a zeroed struct, and for an uninitialised one unless its
# first 8 bytes happen to equal an accepted size, when that prefix is
# filled (the fields the caller sets beyond it are ignored, and a size
# beyond the caller's struct overruns it as ABI 1 did). A create or
# step that reads the unfilled struct fails with BAD_STRUCT_SIZE too.
# Setting `struct_size = sizeof(...)` before each `janus_*_default` and
# rebuilding is all such a program needs.
JANUS_ABI_VERSION = 3

# The particle count from which `JANUS_INTERACTIONS_AUTO` takes the tree
# when `gmres_tol >= JANUS_TREE_CROSSOVER_TOL` (measured: `TREE_CROSSOVER`'s
# doc in the kernel). (Equal to the kernel's `TREE_CROSSOVER`, a test checks.)
JANUS_TREE_CROSSOVER = 100

# The particle count from which `JANUS_INTERACTIONS_AUTO` takes the tree
# when `gmres_tol < JANUS_TREE_CROSSOVER_TOL` (the default 1e-13).
# (Equal to the kernel's `TREE_CROSSOVER_TIGHT`, a test checks.)
JANUS_TREE_CROSSOVER_TIGHT = 400

# The most threads a handle's pool may have (`janus_options.threads`).
# More threads than cores never helps (results are the same for every
# count); the cap bounds the time and memory a pool's creation takes.
JANUS_MAX_THREADS = 256

# The outcome of a call. `JANUS_STATUS_OK` (0) is success; every other value
# names one kind of failure. After a failure the handle is unchanged and
# usable, except after `JANUS_STATUS_PANIC`, which poisons it (every later
# call on it returns `JANUS_STATUS_PANIC`; free it). The detail of the last
# failure on the calling thread (e.g. which particles overlap) is available
# from `janus_last_error_message`.
janus_status = C.c_int32
# Success.
JANUS_STATUS_OK = 0
# A required pointer argument is NULL.
JANUS_STATUS_NULL_POINTER = 1
# A struct's `struct_size` is not the size of a known version of it.
JANUS_STATUS_BAD_STRUCT_SIZE = 2
# A bug inside the library was caught at the boundary (a Rust panic).
JANUS_STATUS_PANIC = 3
# A caller-provided buffer or workspace is smaller than its size query asked for.
JANUS_STATUS_BUFFER_TOO_SMALL = 4
# The number of points per particle is odd, below 8 or above 1024.
JANUS_STATUS_BAD_POINT_COUNT = 5
# The number of particles (or of unknowns) is zero or negative.
JANUS_STATUS_NO_PARTICLES = 6
# Arrays describing the same objects have different lengths.
JANUS_STATUS_LENGTH_MISMATCH = 7
# A coordinate, angle, parameter or time step is NaN or infinite.
JANUS_STATUS_NON_FINITE = 8
# A radius, length, modulus or time step that must be positive is not.
JANUS_STATUS_NON_POSITIVE = 9
# A parameter or option outside its admissible range (the detail names
# it, its value and the range).
JANUS_STATUS_INVALID_PARAMETER = 10
# Two particles overlap or touch, or a step would move two particles
# through each other (retry with a smaller `dt`).
JANUS_STATUS_OVERLAP = 11
# An iterative solve stopped before reaching its tolerance.
JANUS_STATUS_NO_CONVERGENCE = 12
# The thread pool of a handle could not be created.
JANUS_STATUS_THREAD_POOL = 13
# Memory could not be had: the size of what was asked overflows the
# address space, or the system refused to reserve it. Nothing was made.
JANUS_STATUS_OUT_OF_MEMORY = 14
# The handle is inside a call that has not returned: a flow callback
# called back into its own handle, or two threads used one handle at
# once. The call did nothing; the handle stays usable.
JANUS_STATUS_REENTRANT = 15
# A caller's callback reported a failure (a non-zero return of the
# matrix–vector callback of `janus_gmres_checked`; the detail gives its
# code and the call at which it came). The call stopped there.
JANUS_STATUS_CALLBACK_FAILED = 16

# The kind of background flow, for `janus_options.flow`.
janus_flow = C.c_int64
# Quiescent solvent.
JANUS_FLOW_NONE = 0
# Linear shear `u_inf = (shear_rate * y, 0)`.
JANUS_FLOW_SHEAR = 1
# Taylor–Green `u_inf = V0 (-cos(x/l) sin(y/l), sin(x/l) cos(y/l))` with
# `V0 = taylor_green_amplitude`, `l = taylor_green_length`.
JANUS_FLOW_TAYLOR_GREEN = 2
# The caller's `flow_callback(x, y, &u, &v, flow_user)`.
JANUS_FLOW_CALLBACK = 3

# The kind of layer potential, for the `layer` argument of
# `janus_screened_laplace_layer`.
janus_layer = C.c_int64
# The single layer `S`.
JANUS_LAYER_SINGLE = 0
# The double layer `D`.
JANUS_LAYER_DOUBLE = 1

# How both solves sum the particles' interactions, for
# `janus_options.interactions`.
janus_interactions = C.c_int64
# The tree from `JANUS_TREE_CROSSOVER` particles on (from
# `JANUS_TREE_CROSSOVER_TIGHT` when `gmres_tol < JANUS_TREE_CROSSOVER_TOL`),
# every pair directly below (the default).
JANUS_INTERACTIONS_AUTO = 0
# Every pair directly: the dense interaction matrix (`8 (N nb)^2`
# bytes) and every disk's Stokes field at every other disk's nodes; the
# reference, `O(nb^2)` in time and memory.
JANUS_INTERACTIONS_DIRECT = 1
# Through an adaptive quadtree: nearby disks exactly, far boxes through
# multipole and local expansions to `gmres_tol`; `O(nb)` in time and
# memory.
JANUS_INTERACTIONS_TREE = 2


class janus_simulation(C.Structure):
    """An opaque simulation: the particles, the physics, the time-stepping state,
every buffer a step needs, and its own thread pool. Made by
`janus_simulation_create` or `janus_simulation_create_in`; free it with
`janus_simulation_free`. One handle must not be used from two threads at
once (such a call, like one from the handle's own flow callback, is
refused with `JANUS_STATUS_REENTRANT`); distinct handles are independent
and may be stepped concurrently."""

# A caller's linear operator: writes `y = A x` for vectors of length `n`.
# `user` is passed through untouched. Must not unwind or `longjmp` out.
# C: void (*)(int64_t n, const double *x, double *y, void *user)
janus_matvec_fn = C.CFUNCTYPE(None, C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_void_p)

# A caller's linear operator that can fail: writes `y = A x` for vectors of
# length `n` and returns 0, or returns any other value to report a failure
# (then `y` is ignored and GMRES stops at once: `janus_gmres_checked`).
# `user` is passed through untouched. Must not unwind or `longjmp` out.
# C: int32_t (*)(int64_t n, const double *x, double *y, void *user)
janus_matvec_status_fn = C.CFUNCTYPE(C.c_int32, C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_void_p)

# A background velocity field supplied by the caller: writes the velocity
# `(*u, *v)` in nm/ns at the point `(x, y)` in nm. `user` is the
# `flow_user` pointer of the options, passed through untouched. NULL when
# there is none.
# C: void (*)(double x, double y, double *u, double *v, void *user)
janus_velocity_fn = C.CFUNCTYPE(None, C.c_double, C.c_double, C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_void_p)


class janus_gmres_params(C.Structure):
    """Parameters of `janus_gmres`."""

    _fields_ = [
        # `sizeof(janus_gmres_params)` of the caller's header.
        ("struct_size", C.c_size_t),
        # Stop when `||b - A x|| <= tol ||b||`, in (0, 1). Default 1e-13.
        ("tol", C.c_double),
        # Krylov dimension before restart (>= 1). Default 40.
        ("restart", C.c_int64),
        # Maximum number of inner iterations over all cycles (>= 0). Default 1000.
        ("max_iters", C.c_int64),
    ]


@dataclasses.dataclass
class GmresParams:
    """Parameters of `janus_gmres`.

    The number fields of ``janus_gmres_params``; ``from_c`` reads one, ``to_c`` makes one
    with ``struct_size`` set.
    """

    C_TYPE: ClassVar[Any] = janus_gmres_params
    tol: float
    """Stop when `||b - A x|| <= tol ||b||`, in (0, 1). Default 1e-13."""
    restart: int
    """Krylov dimension before restart (>= 1). Default 40."""
    max_iters: int
    """Maximum number of inner iterations over all cycles (>= 0). Default 1000."""

    @classmethod
    def from_c(cls, s: janus_gmres_params) -> "GmresParams":
        """The record of a ``janus_gmres_params``."""
        return cls(**{f.name: getattr(s, f.name) for f in dataclasses.fields(cls)})

    def to_c(self) -> janus_gmres_params:
        """A ``janus_gmres_params`` with these values and ``struct_size`` set."""
        s = janus_gmres_params(**dataclasses.asdict(self))
        s.struct_size = C.sizeof(janus_gmres_params)
        return s


class janus_gmres_info(C.Structure):
    """The outcome of `janus_gmres`, written also when it did not converge."""

    _fields_ = [
        # `sizeof(janus_gmres_info)` of the caller's header.
        ("struct_size", C.c_size_t),
        # Inner (Arnoldi) iterations over all cycles.
        ("iterations", C.c_int64),
        # True relative residual `||b - A x|| / ||b||` of the returned `x`.
        ("residual", C.c_double),
    ]


@dataclasses.dataclass
class GmresInfo:
    """The outcome of `janus_gmres`, written also when it did not converge.

    The number fields of ``janus_gmres_info``; ``from_c`` reads one, ``to_c`` makes one
    with ``struct_size`` set.
    """

    C_TYPE: ClassVar[Any] = janus_gmres_info
    iterations: int
    """Inner (Arnoldi) iterations over all cycles."""
    residual: float
    """True relative residual `||b - A x|| / ||b||` of the returned `x`."""

    @classmethod
    def from_c(cls, s: janus_gmres_info) -> "GmresInfo":
        """The record of a ``janus_gmres_info``."""
        return cls(**{f.name: getattr(s, f.name) for f in dataclasses.fields(cls)})

    def to_c(self) -> janus_gmres_info:
        """A ``janus_gmres_info`` with these values and ``struct_size`` set."""
        s = janus_gmres_info(**dataclasses.asdict(self))
        s.struct_size = C.sizeof(janus_gmres_info)
        return s


class janus_params(C.Structure):
    """Physical parameters (paper section III). Units: nm, ns, pN. Each has a
valid range; `janus_simulation_create` refuses a value outside it with
INVALID_PARAMETER naming the parameter (NON_FINITE, NON_POSITIVE for NaN,
infinite or non-positive values)."""

    _fields_ = [
        # `sizeof(janus_params)` of the caller's header.
        ("struct_size", C.c_size_t),
        # Screening length `rho` of the water order parameter, nm. Valid:
        # `rho / c` in [1e-4, 1e6] for every radius `c` (below, a step's time
        # grows like `c / rho` without bound; above, forces grow like `rho / c`,
        # tested converged to 1e8). Default 5.
        ("rho", C.c_double),
        # Interfacial tension `gamma`, pN/nm, in (0, 1e6] (forces are
        # proportional to it; the bound keeps them and the velocities far from
        # overflow). Default 4.1.
        ("gamma", C.c_double),
        # Repulsion modulus `M`, pN, in [0, 1e6] (as `gamma`). Default 2.
        ("repulsion_modulus", C.c_double),
        # Repulsion distance `rho0`, nm, in [1e-3, 1e3] (the range of the
        # radii; the repulsion force is `M / rho0` times an order-one profile).
        # Default 0.5.
        ("repulsion_distance", C.c_double),
        # Solvent viscosity `mu`, pN ns / nm^2, in [1e-6, 1e6] (velocities are
        # proportional to `1/mu`: at 1e-310 they were infinite). Default 1
        # (water).
        ("mu", C.c_double),
        # Thermal energy `kBT`, pN nm, in [0, 100] (room temperature 4.11; 100
        # is 24 times it). 0 switches thermal noise off: steps are then the
        # deterministic Adams–Bashforth 2 steps, bit for bit as without this
        # field. Above 0 every step is Euler–Maruyama (weak order 1) with
        # Brownian noise of covariance `2 kBT A dt`, `A = P M P + m Q`: the
        # grand mobility `M` on the zero-net-force subspace (projector `P`),
        # the free-draining `m = mean (1/2 - ln c)/(4 pi mu)` on the net-force
        # modes `Q = I - P` (an isolated disk diffuses at its isolated-disk
        # mobility, the mean centre of the particles at `kBT m / Nb`; radii
        # must then be below e^(1/2) nm, else INVALID_PARAMETER naming `kbt`),
        # and the drift `kBT div (P M P)` (README, Thermal fluctuations); the
        # random numbers are a function of `janus_options.thermal_seed` and the
        # step count.
        # Appended (a caller's shorter struct, from a header without it, gets
        # 0). Default 0.
        ("kbt", C.c_double),
        # The thermal step's hard core, nm, in [0, 1e3] (else INVALID_PARAMETER;
        # NaN NON_FINITE): with `kbt > 0`, a step whose move would bring a pair
        # closer than this gap, or into overlap, is rejected — the particles
        # stay, time and the step count advance, and the step report's
        # `rejected` is 1 — the Metropolis rule for a hard core (README,
        # Thermal fluctuations). 0: only moves that overlap or come closer than
        # the drift's clearance (13e-4 times the smallest radius, 1.6e-3 nm
        # for 1.25 nm) are rejected. Unused with `kbt = 0`. Appended last (a caller's shorter struct gets 0).
        # Default 0.
        ("contact_gap", C.c_double),
    ]


@dataclasses.dataclass
class Params:
    """Physical parameters (paper section III). Units: nm, ns, pN. Each has a
valid range; `janus_simulation_create` refuses a value outside it with
INVALID_PARAMETER naming the parameter (NON_FINITE, NON_POSITIVE for NaN,
infinite or non-positive values).

    The number fields of ``janus_params``; ``from_c`` reads one, ``to_c`` makes one
    with ``struct_size`` set.
    """

    C_TYPE: ClassVar[Any] = janus_params
    rho: float
    """Screening length `rho` of the water order parameter, nm. Valid:
`rho / c` in [1e-4, 1e6] for every radius `c` (below, a step's time
grows like `c / rho` without bound; above, forces grow like `rho / c`,
tested converged to 1e8). Default 5."""
    gamma: float
    """Interfacial tension `gamma`, pN/nm, in (0, 1e6] (forces are
proportional to it; the bound keeps them and the velocities far from
overflow). Default 4.1."""
    repulsion_modulus: float
    """Repulsion modulus `M`, pN, in [0, 1e6] (as `gamma`). Default 2."""
    repulsion_distance: float
    """Repulsion distance `rho0`, nm, in [1e-3, 1e3] (the range of the
radii; the repulsion force is `M / rho0` times an order-one profile).
Default 0.5."""
    mu: float
    """Solvent viscosity `mu`, pN ns / nm^2, in [1e-6, 1e6] (velocities are
proportional to `1/mu`: at 1e-310 they were infinite). Default 1
(water)."""
    kbt: float
    """Thermal energy `kBT`, pN nm, in [0, 100] (room temperature 4.11; 100
is 24 times it). 0 switches thermal noise off: steps are then the
deterministic Adams–Bashforth 2 steps, bit for bit as without this
field. Above 0 every step is Euler–Maruyama (weak order 1) with
Brownian noise of covariance `2 kBT A dt`, `A = P M P + m Q`: the
grand mobility `M` on the zero-net-force subspace (projector `P`),
the free-draining `m = mean (1/2 - ln c)/(4 pi mu)` on the net-force
modes `Q = I - P` (an isolated disk diffuses at its isolated-disk
mobility, the mean centre of the particles at `kBT m / Nb`; radii
must then be below e^(1/2) nm, else INVALID_PARAMETER naming `kbt`),
and the drift `kBT div (P M P)` (README, Thermal fluctuations); the
random numbers are a function of `janus_options.thermal_seed` and the
step count.
Appended (a caller's shorter struct, from a header without it, gets
0). Default 0."""
    contact_gap: float
    """The thermal step's hard core, nm, in [0, 1e3] (else INVALID_PARAMETER;
NaN NON_FINITE): with `kbt > 0`, a step whose move would bring a pair
closer than this gap, or into overlap, is rejected — the particles
stay, time and the step count advance, and the step report's
`rejected` is 1 — the Metropolis rule for a hard core (README,
Thermal fluctuations). 0: only moves that overlap or come closer than
the drift's clearance (13e-4 times the smallest radius, 1.6e-3 nm
for 1.25 nm) are rejected. Unused with `kbt = 0`. Appended last (a caller's shorter struct gets 0).
Default 0."""

    @classmethod
    def from_c(cls, s: janus_params) -> "Params":
        """The record of a ``janus_params``."""
        return cls(**{f.name: getattr(s, f.name) for f in dataclasses.fields(cls)})

    def to_c(self) -> janus_params:
        """A ``janus_params`` with these values and ``struct_size`` set."""
        s = janus_params(**dataclasses.asdict(self))
        s.struct_size = C.sizeof(janus_params)
        return s


class janus_options(C.Structure):
    """Numerical options, physics switches, background flow and threads."""

    _fields_ = [
        # `sizeof(janus_options)` of the caller's header.
        ("struct_size", C.c_size_t),
        # Collocation points per particle `N`, even and >= 8. Default 16.
        ("points", C.c_int64),
        # GMRES relative residual tolerance of both solves, in (0, 1) (at 1,
        # `x = 0` meets it after no iteration: a wrong answer). Default 1e-13.
        ("gmres_tol", C.c_double),
        # GMRES restart length (>= 1). Default 40.
        ("gmres_restart", C.c_int64),
        # GMRES maximum number of iterations (>= 0). Default 1000.
        ("gmres_max_iters", C.c_int64),
        # Hydrophobic attraction on (nonzero) or off (0). Default on.
        ("hydrophobic", C.c_int64),
        # Steric repulsion on (nonzero) or off (0). Default on.
        ("repulsion", C.c_int64),
        # Many-body hydrodynamics on (nonzero) or off (0: each particle moves
        # with the exact mobility of an isolated disk). Default on.
        ("hydrodynamics", C.c_int64),
        # A `janus_flow` value. Default `JANUS_FLOW_NONE`.
        ("flow", C.c_int64),
        # Shear rate `gdot`, 1/ns, for `JANUS_FLOW_SHEAR`, in [-1e6, 1e6] (with
        # coordinates within 1e6 nm every background velocity stays finite).
        # Default 0.
        ("shear_rate", C.c_double),
        # Taylor–Green amplitude `V0`, nm/ns, in [-1e6, 1e6]. Default 0.
        ("taylor_green_amplitude", C.c_double),
        # Taylor–Green cell length `l`, nm, in [1e-3, 1e6] (below, a cell is
        # smaller than any particle and its phase at the largest coordinates is
        # rounded by more than 1e-7 rad). Default 2.
        ("taylor_green_length", C.c_double),
        # The velocity field for `JANUS_FLOW_CALLBACK`; NULL otherwise. It is
        # called from the handle's worker thread during steps and field
        # evaluations, one call at a time, and must neither unwind nor
        # `longjmp` out. Default NULL.
        ("flow_callback", janus_velocity_fn),
        # Passed to `flow_callback` untouched; must stay valid while the handle
        # lives. Default NULL.
        ("flow_user", C.c_void_p),
        # Threads of the handle's own pool: 1 runs serially, 0 lets the pool
        # choose (RAYON_NUM_THREADS or the number of CPUs, at most
        # `JANUS_MAX_THREADS`), k in 2..=`JANUS_MAX_THREADS` uses k; anything
        # else is INVALID_PARAMETER. Results are bit for bit the same for every
        # count. Default 1.
        ("threads", C.c_int64),
        # Truncation of the neighbours' translated series in the force stage,
        # relative to the largest coefficient, in (0, 1). Default 1e-17
        # (round-off).
        ("series_tol", C.c_double),
        # The accuracy knob: when > 0 (and < 1), the relative accuracy of
        # forces, torques and velocities; `janus_simulation_create` then picks
        # `points`, `gmres_tol` and `series_tol` from it and the particles,
        # replacing the values given (read them back with
        # `janus_simulation_resolution`). 0 = off; NaN or infinite is
        # NON_FINITE, other values outside (0, 1) INVALID_PARAMETER. Default 0.
        ("tolerance", C.c_double),
        # With `tolerance`: the smallest surface gap (nm) to resolve; 0 = the
        # particles' own closest pair (nonzero without `tolerance` is
        # INVALID_PARAMETER; NaN or infinite NON_FINITE; negative
        # NON_POSITIVE). Default 0.
        ("design_gap", C.c_double),
        # The seed of the thermal noise (used when `janus_params.kbt > 0`), in
        # [0, 2^63 - 1] (negative is INVALID_PARAMETER): step `n`'s random
        # numbers are a function of `(thermal_seed, n)` alone, so results do
        # not depend on `threads`, and a state saved and set back (its step
        # count) continues bit for bit. Appended (a caller's shorter struct
        # gets the default). Default 16.
        ("thermal_seed", C.c_int64),
        # A `janus_interactions` value: how both solves sum the particles'
        # interactions (any other value is INVALID_PARAMETER). Appended (a
        # caller's shorter struct gets the default). Default
        # `JANUS_INTERACTIONS_AUTO`. (An `int64_t` like every other field:
        # a narrower one would leave padding bytes in the struct.)
        ("interactions", C.c_int64),
        # The most mobility products the thermal noise's Lanczos square root
        # may take in one step (used when `janus_params.kbt > 0`), in [1,
        # 1000] (else INVALID_PARAMETER at creation, the detail naming it): a
        # step whose square root has
        # not converged within them is NO_CONVERGENCE, its detail naming the
        # products, the last relative change and the tolerance, and the state
        # is unchanged. Appended (a caller's shorter struct gets the
        # default). Default 100.
        ("sqrt_max_products", C.c_int64),
        # Nonzero: each step's two GMRES solves start from the previous step's
        # solutions instead of their right-hand sides (the same stopping rule:
        # results agree with a cold start to `gmres_tol`, in fewer
        # iterations). A run then continues bit for bit only when the
        # solutions are saved and set back with the state
        # (`janus_simulation_get_solver_guess`, `..._set_solver_guess`, after
        # `janus_simulation_set_state`, which drops them). The parts
        # (`janus_simulation_hydrophobic_forces`, `janus_simulation_mobility`,
        # the thermal noise) start cold and keep nothing. Appended last (a
        # caller's shorter struct gets the default). Default 0.
        ("warm_start", C.c_int64),
    ]


@dataclasses.dataclass
class Options:
    """Numerical options, physics switches, background flow and threads.

    The number fields of ``janus_options``; ``from_c`` reads one, ``to_c`` makes one
    with ``struct_size`` set.
    """

    C_TYPE: ClassVar[Any] = janus_options
    points: int
    """Collocation points per particle `N`, even and >= 8. Default 16."""
    gmres_tol: float
    """GMRES relative residual tolerance of both solves, in (0, 1) (at 1,
`x = 0` meets it after no iteration: a wrong answer). Default 1e-13."""
    gmres_restart: int
    """GMRES restart length (>= 1). Default 40."""
    gmres_max_iters: int
    """GMRES maximum number of iterations (>= 0). Default 1000."""
    hydrophobic: int
    """Hydrophobic attraction on (nonzero) or off (0). Default on."""
    repulsion: int
    """Steric repulsion on (nonzero) or off (0). Default on."""
    hydrodynamics: int
    """Many-body hydrodynamics on (nonzero) or off (0: each particle moves
with the exact mobility of an isolated disk). Default on."""
    flow: int
    """A `janus_flow` value. Default `JANUS_FLOW_NONE`."""
    shear_rate: float
    """Shear rate `gdot`, 1/ns, for `JANUS_FLOW_SHEAR`, in [-1e6, 1e6] (with
coordinates within 1e6 nm every background velocity stays finite).
Default 0."""
    taylor_green_amplitude: float
    """Taylor–Green amplitude `V0`, nm/ns, in [-1e6, 1e6]. Default 0."""
    taylor_green_length: float
    """Taylor–Green cell length `l`, nm, in [1e-3, 1e6] (below, a cell is
smaller than any particle and its phase at the largest coordinates is
rounded by more than 1e-7 rad). Default 2."""
    threads: int
    """Threads of the handle's own pool: 1 runs serially, 0 lets the pool
choose (RAYON_NUM_THREADS or the number of CPUs, at most
`JANUS_MAX_THREADS`), k in 2..=`JANUS_MAX_THREADS` uses k; anything
else is INVALID_PARAMETER. Results are bit for bit the same for every
count. Default 1."""
    series_tol: float
    """Truncation of the neighbours' translated series in the force stage,
relative to the largest coefficient, in (0, 1). Default 1e-17
(round-off)."""
    tolerance: float
    """The accuracy knob: when > 0 (and < 1), the relative accuracy of
forces, torques and velocities; `janus_simulation_create` then picks
`points`, `gmres_tol` and `series_tol` from it and the particles,
replacing the values given (read them back with
`janus_simulation_resolution`). 0 = off; NaN or infinite is
NON_FINITE, other values outside (0, 1) INVALID_PARAMETER. Default 0."""
    design_gap: float
    """With `tolerance`: the smallest surface gap (nm) to resolve; 0 = the
particles' own closest pair (nonzero without `tolerance` is
INVALID_PARAMETER; NaN or infinite NON_FINITE; negative
NON_POSITIVE). Default 0."""
    thermal_seed: int
    """The seed of the thermal noise (used when `janus_params.kbt > 0`), in
[0, 2^63 - 1] (negative is INVALID_PARAMETER): step `n`'s random
numbers are a function of `(thermal_seed, n)` alone, so results do
not depend on `threads`, and a state saved and set back (its step
count) continues bit for bit. Appended (a caller's shorter struct
gets the default). Default 16."""
    interactions: int
    """A `janus_interactions` value: how both solves sum the particles'
interactions (any other value is INVALID_PARAMETER). Appended (a
caller's shorter struct gets the default). Default
`JANUS_INTERACTIONS_AUTO`. (An `int64_t` like every other field:
a narrower one would leave padding bytes in the struct.)"""
    sqrt_max_products: int
    """The most mobility products the thermal noise's Lanczos square root
may take in one step (used when `janus_params.kbt > 0`), in [1,
1000] (else INVALID_PARAMETER at creation, the detail naming it): a
step whose square root has
not converged within them is NO_CONVERGENCE, its detail naming the
products, the last relative change and the tolerance, and the state
is unchanged. Appended (a caller's shorter struct gets the
default). Default 100."""
    warm_start: int
    """Nonzero: each step's two GMRES solves start from the previous step's
solutions instead of their right-hand sides (the same stopping rule:
results agree with a cold start to `gmres_tol`, in fewer
iterations). A run then continues bit for bit only when the
solutions are saved and set back with the state
(`janus_simulation_get_solver_guess`, `..._set_solver_guess`, after
`janus_simulation_set_state`, which drops them). The parts
(`janus_simulation_hydrophobic_forces`, `janus_simulation_mobility`,
the thermal noise) start cold and keep nothing. Appended last (a
caller's shorter struct gets the default). Default 0."""

    @classmethod
    def from_c(cls, s: janus_options) -> "Options":
        """The record of a ``janus_options``."""
        return cls(**{f.name: getattr(s, f.name) for f in dataclasses.fields(cls)})

    def to_c(self) -> janus_options:
        """A ``janus_options`` with these values and ``struct_size`` set."""
        s = janus_options(**dataclasses.asdict(self))
        s.struct_size = C.sizeof(janus_options)
        return s


class janus_step_report(C.Structure):
    """What one `janus_simulation_step` did."""

    _fields_ = [
        # `sizeof(janus_step_report)` of the caller's header.
        ("struct_size", C.c_size_t),
        # GMRES iterations of the screened-Laplace solve; -1 if it did not run.
        ("hydrophobic_iterations", C.c_int64),
        # Its final relative residual; 0 if it did not run.
        ("hydrophobic_residual", C.c_double),
        # GMRES iterations of the many-body Stokes solve; -1 if it did not run.
        ("mobility_iterations", C.c_int64),
        # Its final relative residual; 0 if it did not run.
        ("mobility_residual", C.c_double),
        # 1 if the repulsion stage ran, else 0.
        ("repulsion", C.c_int64),
        # 1 if a background flow was sampled, else 0.
        ("flow", C.c_int64),
        # Screened-Laplace exterior fields evaluated at a point.
        ("screened_laplace_evaluations", C.c_int64),
        # Stokes exterior fields evaluated at a point.
        ("stokes_evaluations", C.c_int64),
        # Background-flow samples (calls of a callback flow).
        ("flow_samples", C.c_int64),
        # Wall time of the hydrophobic stage, s.
        ("seconds_hydrophobic", C.c_double),
        # Wall time of the repulsion stage, s.
        ("seconds_repulsion", C.c_double),
        # Wall time of the flow sampling, s.
        ("seconds_flow", C.c_double),
        # Wall time of the mobility stage, s.
        ("seconds_mobility", C.c_double),
        # Wall time of the Adams–Bashforth update, s.
        ("seconds_advance", C.c_double),
        # 1 if the temperature is on and the step's move was rejected by the
        # hard core (`janus_params.contact_gap`): the particles stayed, time
        # advanced; else 0. Appended last (a caller's shorter struct does not
        # get it).
        ("rejected", C.c_int64),
    ]


@dataclasses.dataclass
class StepReport:
    """What one `janus_simulation_step` did.

    The number fields of ``janus_step_report``; ``from_c`` reads one, ``to_c`` makes one
    with ``struct_size`` set.
    """

    C_TYPE: ClassVar[Any] = janus_step_report
    hydrophobic_iterations: int
    """GMRES iterations of the screened-Laplace solve; -1 if it did not run."""
    hydrophobic_residual: float
    """Its final relative residual; 0 if it did not run."""
    mobility_iterations: int
    """GMRES iterations of the many-body Stokes solve; -1 if it did not run."""
    mobility_residual: float
    """Its final relative residual; 0 if it did not run."""
    repulsion: int
    """1 if the repulsion stage ran, else 0."""
    flow: int
    """1 if a background flow was sampled, else 0."""
    screened_laplace_evaluations: int
    """Screened-Laplace exterior fields evaluated at a point."""
    stokes_evaluations: int
    """Stokes exterior fields evaluated at a point."""
    flow_samples: int
    """Background-flow samples (calls of a callback flow)."""
    seconds_hydrophobic: float
    """Wall time of the hydrophobic stage, s."""
    seconds_repulsion: float
    """Wall time of the repulsion stage, s."""
    seconds_flow: float
    """Wall time of the flow sampling, s."""
    seconds_mobility: float
    """Wall time of the mobility stage, s."""
    seconds_advance: float
    """Wall time of the Adams–Bashforth update, s."""
    rejected: int
    """1 if the temperature is on and the step's move was rejected by the
hard core (`janus_params.contact_gap`): the particles stayed, time
advanced; else 0. Appended last (a caller's shorter struct does not
get it)."""

    @classmethod
    def from_c(cls, s: janus_step_report) -> "StepReport":
        """The record of a ``janus_step_report``."""
        return cls(**{f.name: getattr(s, f.name) for f in dataclasses.fields(cls)})

    def to_c(self) -> janus_step_report:
        """A ``janus_step_report`` with these values and ``struct_size`` set."""
        s = janus_step_report(**dataclasses.asdict(self))
        s.struct_size = C.sizeof(janus_step_report)
        return s


class janus_diagnostics(C.Structure):
    """Diagnostics of the current state (paper section IV)."""

    _fields_ = [
        # `sizeof(janus_diagnostics)` of the caller's header.
        ("struct_size", C.c_size_t),
        # Hydrophobic free energy (eq. free_energy), pN (energy per unit length).
        ("energy_hydrophobic", C.c_double),
        # Repulsion energy, pN.
        ("energy_repulsion", C.c_double),
        # Orientational order `S2` (eq. S2; 1/4 for isotropic directors).
        ("s2", C.c_double),
        # Local order `S2~` with neighbours within `4c` (eq. localS2), `c` the
        # largest radius; NaN when every particle is isolated.
        ("local_s2", C.c_double),
        # Strain parameter `E` (eq. SP) against the reference configuration;
        # NaN when undefined (fewer than three particles, collinear neighbours).
        ("strain", C.c_double),
        # Solid area fraction of the assembly.
        ("area_fraction", C.c_double),
        # Centre of mass, x, nm.
        ("center_x", C.c_double),
        # Centre of mass, y, nm.
        ("center_y", C.c_double),
        # The smallest surface gap over all pairs, nm (infinity for one
        # particle).
        ("closest_gap", C.c_double),
        # The accuracy model's relative error estimate at the simulation's
        # points per particle and the current worst pair (`tolerance` in
        # `janus_options`): above the requested tolerance, pairs have come
        # closer than the points resolve.
        ("predicted_error", C.c_double),
    ]


@dataclasses.dataclass
class Diagnostics:
    """Diagnostics of the current state (paper section IV).

    The number fields of ``janus_diagnostics``; ``from_c`` reads one, ``to_c`` makes one
    with ``struct_size`` set.
    """

    C_TYPE: ClassVar[Any] = janus_diagnostics
    energy_hydrophobic: float
    """Hydrophobic free energy (eq. free_energy), pN (energy per unit length)."""
    energy_repulsion: float
    """Repulsion energy, pN."""
    s2: float
    """Orientational order `S2` (eq. S2; 1/4 for isotropic directors)."""
    local_s2: float
    """Local order `S2~` with neighbours within `4c` (eq. localS2), `c` the
largest radius; NaN when every particle is isolated."""
    strain: float
    """Strain parameter `E` (eq. SP) against the reference configuration;
NaN when undefined (fewer than three particles, collinear neighbours)."""
    area_fraction: float
    """Solid area fraction of the assembly."""
    center_x: float
    """Centre of mass, x, nm."""
    center_y: float
    """Centre of mass, y, nm."""
    closest_gap: float
    """The smallest surface gap over all pairs, nm (infinity for one
particle)."""
    predicted_error: float
    """The accuracy model's relative error estimate at the simulation's
points per particle and the current worst pair (`tolerance` in
`janus_options`): above the requested tolerance, pairs have come
closer than the points resolve."""

    @classmethod
    def from_c(cls, s: janus_diagnostics) -> "Diagnostics":
        """The record of a ``janus_diagnostics``."""
        return cls(**{f.name: getattr(s, f.name) for f in dataclasses.fields(cls)})

    def to_c(self) -> janus_diagnostics:
        """A ``janus_diagnostics`` with these values and ``struct_size`` set."""
        s = janus_diagnostics(**dataclasses.asdict(self))
        s.struct_size = C.sizeof(janus_diagnostics)
        return s


# Every function of janus.h: name -> (restype, argtypes).
PROTOTYPES: Dict[str, Tuple[Any, Tuple[Any, ...]]] = {
    # The library's version, "major.minor.patch", NUL-terminated and static.
    # C: const char *janus_version()
    "janus_version": (C.c_char_p, ()),
    # The ABI version of the library, `JANUS_ABI_VERSION` of its header.
    # C: uint32_t janus_abi_version()
    "janus_abi_version": (C.c_uint32, ()),
    # The screened-Laplace layer potential of a density on `nb` circles at `m`
    # targets:
    #
    # `S[sigma](x) = sum_j int G(x - y) sigma_j(y) ds_y` (eq. SLP),
    # `D[sigma](x) = sum_j int dG(x - y)/dnu_y sigma_j(y) ds_y` (eq. SL_BIE),
    # `G(x) = K_0(|x| / rho) / (2 pi)`,
    #
    # each `sigma_j` the trigonometric interpolant of its values at the `n`
    # nodes of disk `j` (node `k` at angle `theta_j + 2 pi k / n`). Disks: `nb`
    # separate arrays `x, y, theta, radius` (nm, radians). `density` holds
    # `n * nb` values, node `k` of disk `j` at index `j n + k`. Targets `(tx[k],
    # ty[k])` on or outside the circles (on circle `j`: the exterior limit, for
    # `D` `sigma/2 + PV D[sigma]`); values go to `out[k]`, and the gradient to
    # `grad_x[k], grad_y[k]` unless both are NULL. `layer` is a `janus_layer`.
    # `nu` is the outward unit normal of each circle. On-circle rule (every
    # layer-potential entry): a target `t` counts as on circle `j` (centre `a`,
    # radius `c`) when `| |t - a| - c | <= 16 eps max(|a_x|, |a_y|, |t_x|,
    # |t_y|, c)`, `eps = DBL_EPSILON`: the rounding of the coordinates, however
    # far from the origin (a node computed as `a + c (cos t, sin t)` is within
    # `4.6 eps` of that magnitude); closer to the centre than that it is
    # inside.
    #
    # Ranges as for `janus_simulation_create`: coordinates (disks and targets)
    # and angles within `|v| <= 1e6`, radii in [1e-3, 1e3] nm, `rho / c` in
    # [1e-4, 1e6] for every radius `c` (below, the Bessel ratio recurrence runs
    # about `2 c / rho` steps: unbounded time).
    #
    # Errors: NULL_POINTER, NO_PARTICLES, BAD_POINT_COUNT, NON_FINITE (an input,
    # or a result that is not finite: never returned with success),
    # NON_POSITIVE (`rho`, radii), OVERLAP, INVALID_PARAMETER (a value out of
    # range, a target inside a disk, an unknown `layer`). Allocates
    # temporarily, fallibly (OUT_OF_MEMORY).
    #
    # # Safety
    # Arrays must be NULL or valid for their stated lengths; outputs must not
    # overlap inputs.
    # C: janus_status janus_screened_laplace_layer(int64_t layer, int64_t nb, const double *x, const double *y, const double *theta, const double *radius, double rho, int64_t n, const double *density, int64_t m, const double *tx, const double *ty, double *out, double *grad_x, double *grad_y)
    "janus_screened_laplace_layer": (janus_status, (C.c_int64, C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_double, C.c_int64, C.POINTER(C.c_double), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The Stokes double layer `D[eta](x) = (1/pi) int ((r . nu) / |r|^2)
    # (r r^T / |r|^2) eta(y) ds_y`, `r = x - y` (the paper's `DDD`, eq.
    # velocity), of a density `(eta_x, eta_y)` on `nb` circles at `m` targets,
    # into `(ux[k], uy[k])`. Disks and density layout as for
    # `janus_screened_laplace_layer` (each density component `n * nb` values).
    # `nu` is the outward unit normal. On a circle (the on-circle rule of
    # `janus_screened_laplace_layer`: to `16 eps` of the coordinates'
    # magnitude): the exterior limit `eta/2 + D[eta]`; inside a disk by more:
    # the interior field.
    #
    # Errors: NULL_POINTER, NO_PARTICLES, BAD_POINT_COUNT, NON_FINITE (an input,
    # or a result that is not finite: never returned with success),
    # NON_POSITIVE, OVERLAP, LENGTH_MISMATCH, INVALID_PARAMETER (coordinates,
    # angles or radii outside the ranges of `janus_simulation_create`, targets
    # beyond `|t| <= 1e6` nm). Allocates temporarily, fallibly (OUT_OF_MEMORY).
    #
    # # Safety
    # Arrays must be NULL or valid for their stated lengths; outputs must not
    # overlap inputs.
    # C: janus_status janus_stokes_double_layer(int64_t nb, const double *x, const double *y, const double *theta, const double *radius, int64_t n, const double *eta_x, const double *eta_y, int64_t m, const double *tx, const double *ty, double *ux, double *uy)
    "janus_stokes_double_layer": (janus_status, (C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The Stokes single layer `S[f](x) = (1/(4 pi mu)) int (-log|r| I + r r^T /
    # |r|^2) f(y) ds_y` of a density `(f_x, f_y)` (pN/nm) on `nb` circles at
    # `m` targets, into `(ux[k], uy[k])` (nm/ns), viscosity `mu` (pN ns/nm^2).
    # Layout as for `janus_stokes_double_layer`; continuous across the circles
    # (a target on a circle by the on-circle rule of
    # `janus_screened_laplace_layer` gets the exterior expansion's value).
    #
    # Errors: those of `janus_stokes_double_layer`, and NON_FINITE,
    # NON_POSITIVE or INVALID_PARAMETER (outside [1e-6, 1e6]) for `mu`.
    # Allocates temporarily, fallibly (OUT_OF_MEMORY).
    #
    # # Safety
    # Arrays must be NULL or valid for their stated lengths; outputs must not
    # overlap inputs.
    # C: janus_status janus_stokes_single_layer(int64_t nb, const double *x, const double *y, const double *theta, const double *radius, int64_t n, double mu, const double *f_x, const double *f_y, int64_t m, const double *tx, const double *ty, double *ux, double *uy)
    "janus_stokes_single_layer": (janus_status, (C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_int64, C.c_double, C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The workspace `janus_gmres` needs, in doubles, for dimension `n` and
    # restart length `restart`: with `k = min(restart, n)`,
    # `(k + 1) n + (k + 1) k + 2 k + (k + 1)`. Written to `*len`.
    #
    # Errors: NO_PARTICLES (`n <= 0`), INVALID_PARAMETER (`restart < 1`, or a
    # size beyond `int64_t`), NULL_POINTER.
    #
    # # Safety
    # `len` must be NULL or writable.
    # C: janus_status janus_gmres_workspace_size(int64_t n, int64_t restart, int64_t *len)
    "janus_gmres_workspace_size": (janus_status, (C.c_int64, C.c_int64, C.POINTER(C.c_int64),)),
    # Solves `A x = b` by restarted GMRES(m) (modified Gram–Schmidt applied
    # twice, Givens rotations; convergence declared on the true residual
    # `||b - A x|| <= tol ||b||`, `tol` in (0, 1)). The iteration runs on the
    # problem scaled by a power of two, exactly: as given when the largest
    # `|b_i|` lies in [2^-200, 2^200), else scaled so that it lies in [1, 2);
    # so any finite right-hand side, subnormal to `DBL_MAX`, is solved without
    # overflow or underflow of a norm. An all-zero `b` gives `x = 0` at once. `matvec(n, v, w, user)` writes `w = A v`;
    # `b` and `x` hold `n` doubles, `x` the initial guess on entry and the
    # solution on exit; `work` holds `work_len` doubles, at least
    # `janus_gmres_workspace_size`. Allocates nothing. `info` may be NULL; else
    # its `struct_size` must be set (`sizeof(janus_gmres_info)`, or an older
    # header's), and its first `struct_size` bytes receive the iterations and
    # true relative residual, also on NO_CONVERGENCE (then `x` holds the last
    # iterate).
    #
    # Errors: NULL_POINTER, BAD_STRUCT_SIZE, NO_PARTICLES (`n <= 0`),
    # BUFFER_TOO_SMALL, INVALID_PARAMETER (tolerance outside (0, 1), restart,
    # `max_iters < 0`, an initial guess beyond about `DBL_MAX` times the
    # largest `|b_i|`, which only a right-hand side below 2^-200 can meet),
    # NON_FINITE (the right-hand
    # side `b`, the initial guess `x`, `A x`, or a solution beyond `DBL_MAX`),
    # NO_CONVERGENCE. On an error `x` is as given, bit for bit, unless the
    # iteration had begun: NO_CONVERGENCE and a non-finite `A x` after the
    # first product leave the last finite iterate, a solution beyond
    # `DBL_MAX` the overflowed one.
    #
    # # Safety
    # `b` must be readable and `x` writable for `n` doubles, `work` writable
    # for `work_len`, none overlapping; `matvec` must behave as documented.
    # C: janus_status janus_gmres(int64_t n, janus_matvec_fn matvec, void *user, const double *b, double *x, const struct janus_gmres_params *params, double *work, int64_t work_len, struct janus_gmres_info *info)
    "janus_gmres": (janus_status, (C.c_int64, janus_matvec_fn, C.c_void_p, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(janus_gmres_params), C.POINTER(C.c_double), C.c_int64, C.POINTER(janus_gmres_info),)),
    # `janus_gmres` with a matrix–vector callback that returns a status: the
    # same solve, but `matvec(n, v, w, user)` returns 0 after writing `w = A v`,
    # and any other value stops GMRES at that call with CALLBACK_FAILED, whose
    # detail (`janus_last_error_message`) gives the callback's code and the
    # number of the call (1 is the product of the initial residual); the
    # callback is not called again. `work` holds at least
    # `janus_gmres_workspace_size(n, restart) + n` doubles: the iteration runs
    # on a copy of `x` in the last `n` of them, so that `x` is unchanged on
    # every error (CALLBACK_FAILED, NON_FINITE `A x`, ...) except
    # NO_CONVERGENCE, which, as in `janus_gmres`, leaves the last iterate in
    # `x` and writes `info`. On other errors `info` is not written.
    #
    # Errors: those of `janus_gmres` (BUFFER_TOO_SMALL for a `work` below the
    # size above), and CALLBACK_FAILED.
    #
    # # Safety
    # As for `janus_gmres`.
    # C: janus_status janus_gmres_checked(int64_t n, janus_matvec_status_fn matvec, void *user, const double *b, double *x, const struct janus_gmres_params *params, double *work, int64_t work_len, struct janus_gmres_info *info)
    "janus_gmres_checked": (janus_status, (C.c_int64, janus_matvec_status_fn, C.c_void_p, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(janus_gmres_params), C.POINTER(C.c_double), C.c_int64, C.POINTER(janus_gmres_info),)),
    # One Adams–Bashforth 2 step of `y' = f` in place on `n` values:
    # `y += dt ((1 + r/2) f - (r/2) f_prev)`, `r = dt / dt_prev` (variable-step
    # AB2, second order); with `f_prev` NULL, forward Euler `y += dt f` and
    # `dt_prev` is ignored.
    #
    # Errors, with `y` untouched: NULL_POINTER (`y`, `f`), NO_PARTICLES
    # (`n <= 0`), NON_FINITE (an entry of `y`, `f` or `f_prev`, or an update
    # that is not finite: the rates times `dt` overflow), NON_FINITE or
    # NON_POSITIVE (`dt`, or `dt_prev` when `f_prev` is given),
    # INVALID_PARAMETER (`dt / dt_prev` above 1e6: the previous rates enter
    # with weight `r/2`, so their rounding would dominate the update).
    #
    # # Safety
    # `y` must be writable and `f`, `f_prev` (unless NULL) readable for `n`
    # doubles, `y` overlapping neither.
    # C: janus_status janus_adams_bashforth2(int64_t n, double *y, const double *f, const double *f_prev, double dt_prev, double dt)
    "janus_adams_bashforth2": (janus_status, (C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_double, C.c_double,)),
    # The water order parameter `u` and its gradient `(gx[k], gy[k])` (1/nm) at
    # the `m` targets `(tx[k], ty[k])` (nm) outside every particle. Needs
    # hydrophobic attraction on. Allocates nothing.
    #
    # Errors: INVALID_PARAMETER (hydrophobic off, a target inside a particle,
    # `m < 0`), NON_FINITE, NULL_POINTER; nothing is written on error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `tx, ty` NULL or readable,
    # `u, gx, gy` NULL or writable for `m` doubles.
    # C: janus_status janus_simulation_order_parameter_gradient(struct janus_simulation *simulation, int64_t m, const double *tx, const double *ty, double *u, double *gx, double *gy)
    "janus_simulation_order_parameter_gradient": (janus_status, (C.POINTER(janus_simulation), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The fluid velocity `(ux[k], uy[k])` (nm/ns) and its gradient
    # `dudx, dudy, dvdx, dvdy` (1/ns) at the `m` targets `(tx[k], ty[k])`,
    # background flow included, in closed form (Wirtinger derivatives of the
    # Stokeslets, rotlets and free fields); a target inside a particle gets its
    # rigid motion's (`dudy = -omega`, `dvdx = omega`). Needs hydrodynamics on
    # and a flow of known gradient (none, shear or Taylor–Green: not
    # JANUS_FLOW_CALLBACK). Allocates nothing.
    #
    # Errors: INVALID_PARAMETER (hydrodynamics off, a callback flow, `m < 0`),
    # NON_FINITE, NULL_POINTER; nothing is written on error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `tx, ty` NULL or readable,
    # the outputs NULL or writable for `m` doubles.
    # C: janus_status janus_simulation_fluid_velocity_gradient(struct janus_simulation *simulation, int64_t m, const double *tx, const double *ty, double *ux, double *uy, double *dudx, double *dudy, double *dvdx, double *dvdy)
    "janus_simulation_fluid_velocity_gradient": (janus_status, (C.POINTER(janus_simulation), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # `u`'s normal derivative `du/dnu = grad u . nu` (outward normal, 1/nm) at
    # every particle's nodes, `dudn[i n + k]` (`nb * n` doubles: node `k` of
    # particle `i`, at angle `2 pi k / n` from its director, `n` from
    # `janus_simulation_resolution`):
    # the Fourier–Bessel series differentiated exactly, equal to the paper's
    # identity (eq. normal_deriv) to round-off. Needs hydrophobic attraction on.
    # Allocates nothing.
    #
    # Errors: INVALID_PARAMETER (hydrophobic off), NULL_POINTER,
    # NO_CONVERGENCE.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `dudn` NULL or writable for
    # `nb * n` doubles.
    # C: janus_status janus_simulation_boundary_normal_derivative(struct janus_simulation *simulation, double *dudn)
    "janus_simulation_boundary_normal_derivative": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double),)),
    # The solved densities of the current state at every particle's nodes
    # (`nb * n` doubles each, node `k` of particle `i` at `i n + k`, as in
    # `janus_simulation_boundary_normal_derivative`); each output may be NULL
    # (not wanted):
    # - `sigma`: the screened-Laplace double-layer density,
    #   `u = sum_j D_j[sigma_j]` (eq. SL_BIE); needs hydrophobic attraction;
    # - `yx, yy`: the Stokes mobility system's density, the trace
    #   `Y = M - v - omega (x - a)^perp` of each particle's force- and
    #   torque-free field `M` minus its rigid motion, in nm/ns, global frame;
    #   needs hydrodynamics (both or neither).
    #
    # Allocates nothing.
    #
    # Errors: INVALID_PARAMETER (a density whose effect is off, or only one of
    # `yx, yy`), NO_CONVERGENCE; nothing is written on error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; each output NULL or writable
    # for `nb * n` doubles.
    # C: janus_status janus_simulation_densities(struct janus_simulation *simulation, double *sigma, double *yx, double *yy)
    "janus_simulation_densities": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # Each particle's local order: its term of `S2~` (eq. localS2, neighbours
    # within 4c, c the largest radius; `janus_diagnostics.local_s2` is their
    # mean over non-isolated particles), `(3 cos^2(theta_i - theta_bar_i) - 1)/2`
    # in [-1/2, 1], into `s2[i]`, and its number of neighbours within the
    # cut-off into `neighbours[i]` (arrays of `nb`); an isolated particle (no
    # neighbour) gets `s2[i] = 0`. Allocates nothing.
    #
    # Errors: NULL_POINTER (nothing is written).
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `s2` NULL or writable for
    # `nb` doubles, `neighbours` for `nb` int64_t.
    # C: janus_status janus_simulation_local_order(struct janus_simulation *simulation, double *s2, int64_t *neighbours)
    "janus_simulation_local_order": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_int64),)),
    # Sets the external forces `(fx[i], fy[i])` (pN) and torques `torque[i]`
    # (pN nm) on each particle (arrays of `nb` doubles, copied): held until
    # changed (zero at creation), added to the computed ones by every
    # `janus_simulation_step` and by `janus_simulation_dynamics`,
    # `F = (F_hydrophobic + F_repulsion) + F_external`,
    # `T = T_hydrophobic + T_external`; part of the state a checkpoint saves
    # (`janus_simulation_get_external_forces`; `janus_simulation_set_state`
    # leaves them as they are). Allocates nothing.
    #
    # Errors: NULL_POINTER, NON_FINITE (NaN or infinite, naming the array and
    # the index), INVALID_PARAMETER (a force outside [-1e6, 1e6] pN or a torque
    # outside [-1e6, 1e6] pN nm, naming the array and the index); on error
    # nothing changes.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; each array NULL or readable
    # for `nb` doubles.
    # C: janus_status janus_simulation_set_external_forces(struct janus_simulation *simulation, const double *fx, const double *fy, const double *torque)
    "janus_simulation_set_external_forces": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # Reads the external forces (pN) and torques (pN nm) in effect into arrays
    # of `nb` doubles (zeros unless set). Allocates nothing.
    #
    # Errors: NULL_POINTER (nothing is written).
    #
    # # Safety
    # `simulation` must be NULL or a live handle; each array NULL or writable
    # for `nb` doubles.
    # C: janus_status janus_simulation_get_external_forces(struct janus_simulation *simulation, double *fx, double *fy, double *torque)
    "janus_simulation_get_external_forces": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The hydrophobic part alone at the current configuration: the
    # screened-Laplace solve (eq. SL_BIE2) and the stress forces (eq. FandTdef):
    # forces `fx, fy` (pN) and torques (pN nm), arrays of `nb` doubles, and the
    # free energy `*energy` (eq. free_energy2, pN). `info` may be NULL; else its
    # `struct_size` must be set (`janus_gmres_info_default`) and it receives
    # the solve's GMRES report. With hydrophobic attraction switched off: zeros,
    # and iterations -1, residual 0. Allocates nothing.
    #
    # Errors: NULL_POINTER, BAD_STRUCT_SIZE, NO_CONVERGENCE; nothing is written
    # on error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; arrays NULL or writable for
    # `nb` doubles; `energy` NULL or writable; `info` NULL or valid for its
    # `struct_size`.
    # C: janus_status janus_simulation_hydrophobic_forces(struct janus_simulation *simulation, double *fx, double *fy, double *torque, double *energy, struct janus_gmres_info *info)
    "janus_simulation_hydrophobic_forces": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(janus_gmres_info),)),
    # The steric repulsion alone at the current configuration: forces `fx, fy`
    # (pN), torques (zero: central forces; written for symmetry with
    # `janus_simulation_hydrophobic_forces`), arrays of `nb` doubles, and its
    # energy `*energy` (pN). Zeros with repulsion switched off. Allocates
    # nothing.
    #
    # Errors: NULL_POINTER; nothing is written on error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; arrays NULL or writable for
    # `nb` doubles; `energy` NULL or writable.
    # C: janus_status janus_simulation_repulsion_forces(struct janus_simulation *simulation, double *fx, double *fy, double *torque, double *energy)
    "janus_simulation_repulsion_forces": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The mobility solve at the current configuration (eqs. stokes–force):
    # given forces `fx, fy` (pN) and torques (pN nm) on each particle, and the
    # handle's background flow at the current time, the rigid velocities
    # `vx, vy` (nm/ns) and angular velocities `omega` (1/ns); arrays of `nb`
    # doubles, outputs not overlapping inputs. The handle's external forces are
    # not added: pass the total. With hydrodynamics off, each particle's
    # isolated-disk mobility, as in a step. `info` may be NULL; else its
    # `struct_size` must be set, and it receives the Stokes GMRES report
    # (iterations -1, residual 0 when hydrodynamics are off). Allocates
    # nothing. Afterwards `janus_simulation_dynamics` and the fields recompute
    # the step's own forces.
    #
    # Errors: NULL_POINTER, NON_FINITE (naming fx, fy or torque and the index),
    # BAD_STRUCT_SIZE, NO_CONVERGENCE; nothing is written on error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; inputs NULL or readable and
    # outputs NULL or writable for `nb` doubles; `info` NULL or valid for its
    # `struct_size`.
    # C: janus_status janus_simulation_mobility(struct janus_simulation *simulation, const double *fx, const double *fy, const double *torque, double *vx, double *vy, double *omega, struct janus_gmres_info *info)
    "janus_simulation_mobility": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(janus_gmres_info),)),
    # Creates a simulation of `nb` particles on the heap.
    #
    # Particles: centres `(x[i], y[i])` in nm, director angles `theta[i]` in
    # radians, boundary shifts `b[i]` (eq. bc-type; dimensionless), radii
    # `radius[i]` in nm (the paper's 1.25); five separate arrays of length `nb`,
    # copied. Valid ranges (outside: INVALID_PARAMETER naming the array and
    # index): `|x|, |y|, |theta| <= 1e6` (coordinates are rounded to 1.1e-10
    # there, far below any gap resolved), `b` in [-1e3, 1e3] (beyond, `g` is
    # uniform to 1e-3; `b^2` overflowed from 1.3e154), radii in [1e-3, 1e3] nm
    # with the largest at most 10 times the smallest (the force stage's
    # translated series need about `39 / ln(1 + c_j / c_i)` modes at contact,
    # at most 512); `params` as documented at `janus_params`, `options` at
    # `janus_options`. `params` and `options` are read and may be discarded afterwards
    # (except what `options.flow_user` points to). On success `*out` is the new
    # handle; free it with `janus_simulation_free`. On failure `*out` is left
    # unchanged.
    #
    # Every buffer is allocated before the pairwise checks, by reservations
    # that can fail: a count too large for the memory at hand is
    # OUT_OF_MEMORY at once (with `options.tolerance`, after the knob's scan of
    # every pair, O(nb^2)).
    #
    # Errors: NULL_POINTER, BAD_STRUCT_SIZE, NO_PARTICLES (`nb <= 0`),
    # BAD_POINT_COUNT, NON_FINITE, NON_POSITIVE, OVERLAP, INVALID_PARAMETER
    # (also `options.threads` outside 0..=JANUS_MAX_THREADS), OUT_OF_MEMORY,
    # THREAD_POOL.
    #
    # # Safety
    # Pointers must be NULL or valid: `params` and `options` for their
    # `struct_size`, each array for `nb` doubles, `out` for a write.
    # C: janus_status janus_simulation_create(const struct janus_params *params, const struct janus_options *options, int64_t nb, const double *x, const double *y, const double *theta, const double *b, const double *radius, struct janus_simulation **out)
    "janus_simulation_create": (janus_status, (C.POINTER(janus_params), C.POINTER(janus_options), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.POINTER(janus_simulation)),)),
    # The bytes `janus_simulation_create_in` needs for `nb` particles with
    # these `params` and `options`, written to `*bytes`: computed from the
    # counts in closed form (constant time; nothing is made), exact up to the
    # alignment of the caller's buffer, which it covers (at most 7 bytes per
    # buffer, a few hundred in all). It depends on `nb`, `options.points`,
    # `options.gmres_restart`, the effects switched on and the kind of
    # background flow. With hydrophobic attraction on, it grows as
    # `8 (points^2 + 9) nb^2` bytes: the screened-Laplace interaction matrix
    # and its coarse matrix. With the accuracy
    # knob (`options.tolerance > 0`) the points depend on the particles' closest
    # pair and radii: ask `janus_simulation_workspace_size_for`, which reads
    # them.
    #
    # Errors: those of `janus_simulation_create` that do not need the
    # particles; INVALID_PARAMETER with `options.tolerance > 0`; OUT_OF_MEMORY
    # when the size overflows `size_t`.
    #
    # # Safety
    # `params` and `options` must be NULL or valid for their `struct_size`;
    # `bytes` NULL or valid for a write.
    # C: janus_status janus_simulation_workspace_size(const struct janus_params *params, const struct janus_options *options, int64_t nb, size_t *bytes)
    "janus_simulation_workspace_size": (janus_status, (C.POINTER(janus_params), C.POINTER(janus_options), C.c_int64, C.POINTER(C.c_size_t),)),
    # The bytes `janus_simulation_create_in` needs for these particles (as
    # for `janus_simulation_create`), `params` and `options`, written to
    # `*bytes`: exact for every option, the accuracy knob included (whose
    # choice of points it makes from the particles, as creation does: O(nb^2)
    # with the knob, constant time without). A creation in a buffer of this
    # size with the same arguments fits. Without the knob it equals
    # `janus_simulation_workspace_size`, and the particles are not read
    # beyond their pointers.
    #
    # Errors: those of `janus_simulation_workspace_size`, but not
    # INVALID_PARAMETER for the knob; with the knob, those of the particles.
    #
    # # Safety
    # As for `janus_simulation_create`; `bytes` NULL or valid for a write.
    # C: janus_status janus_simulation_workspace_size_for(const struct janus_params *params, const struct janus_options *options, int64_t nb, const double *x, const double *y, const double *theta, const double *b, const double *radius, size_t *bytes)
    "janus_simulation_workspace_size_for": (janus_status, (C.POINTER(janus_params), C.POINTER(janus_options), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_size_t),)),
    # Creates a simulation that lives in the caller's buffer `memory[0..bytes]`
    # (any alignment), which must hold at least what
    # `janus_simulation_workspace_size_for` (or, without the accuracy knob,
    # `janus_simulation_workspace_size`) reported. Arguments and errors as for
    # `janus_simulation_create`, and BUFFER_TOO_SMALL (refused before anything
    # is carved). The handle `*out` points
    # into `memory`; every buffer of the simulation is carved from it, and a
    # step allocates nothing. The handle's thread pool (a few hundred bytes of
    # bookkeeping and its threads) is made by the system. Free the handle with
    # `janus_simulation_free` before reusing or releasing `memory`; on failure
    # `memory` is free again at once.
    #
    # # Safety
    # As for `janus_simulation_create`; `memory` must be NULL or point to
    # `bytes` writable bytes that the caller does not touch until the handle is
    # freed.
    # C: janus_status janus_simulation_create_in(const struct janus_params *params, const struct janus_options *options, int64_t nb, const double *x, const double *y, const double *theta, const double *b, const double *radius, void *memory, size_t bytes, struct janus_simulation **out)
    "janus_simulation_create_in": (janus_status, (C.POINTER(janus_params), C.POINTER(janus_options), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_void_p, C.c_size_t, C.POINTER(C.POINTER(janus_simulation)),)),
    # Frees a handle made by `janus_simulation_create` or
    # `janus_simulation_create_in` (after which the caller's memory is free
    # again). NULL is ignored. The handle must not be used afterwards. A
    # handle inside a call (freed from its own flow callback) is not freed:
    # the last error is then JANUS_STATUS_REENTRANT.
    #
    # # Safety
    # `simulation` must be NULL or a live handle, not used elsewhere.
    # C: void janus_simulation_free(struct janus_simulation *simulation)
    "janus_simulation_free": (None, (C.POINTER(janus_simulation),)),
    # The number of particles, written to `*nb`.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `nb` NULL or writable.
    # C: janus_status janus_simulation_len(struct janus_simulation *simulation, int64_t *nb)
    "janus_simulation_len": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_int64),)),
    # The numerical parameters in effect: points per particle `N`, the GMRES
    # tolerance and the force stage's series tolerance — those given in the
    # options, or those chosen from `options.tolerance`.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; the outputs writable (NULL
    # is an error, and nothing is written).
    # C: janus_status janus_simulation_resolution(struct janus_simulation *simulation, int64_t *points, double *gmres_tol, double *series_tol)
    "janus_simulation_resolution": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_int64), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # With the accuracy knob (`options.tolerance`): when the accuracy model's
    # estimate for the current closest pair (`janus_diagnostics.predicted_error`)
    # exceeds the tolerance, rebuilds the simulation with the points that 0.8 of
    # that pair's gap needs, keeping the state, the Adams–Bashforth history and
    # the strain reference; `*points` receives the new points per particle, or
    # 0 when nothing changed (also without the knob). Call it between steps:
    # it allocates on the heap, so a handle made by
    # `janus_simulation_create_in` (whose buffers are the caller's) is refused.
    # Errors: NULL_POINTER, INVALID_PARAMETER (a caller-memory handle, or a gap
    # that would need more than 1024 points), OUT_OF_MEMORY, PANIC; on error
    # nothing changes.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `points` NULL (an error) or
    # writable.
    # C: janus_status janus_simulation_refine(struct janus_simulation *simulation, int64_t *points)
    "janus_simulation_refine": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_int64),)),
    # `janus_simulation_refine`, and otherwise coarsening (the Rust API's
    # `Simulation::adapt`): with the accuracy knob, when the current points
    # resolve the closest pair and the knob's design for 0.8 of its gap needs
    # at most 3/4 of them, rebuilds the simulation with those fewer points (the
    # predicted error stays within the tolerance; the hysteresis keeps a pair
    # oscillating within about a factor 2 of its gap from rebuilding at every
    # step), keeping the state, the Adams–Bashforth history, the external
    # forces and the strain reference (and, with the temperature on, the
    # noise's stream: a function of the seed and the step count). `*points`
    # receives the new points per particle, or 0 when nothing changed (also
    # without the knob, and when the current points resolve the closest pair
    # but the knob's design for 0.8 of its gap would need more than 1024
    # points: nothing to coarsen). Call it between steps: it allocates on the
    # heap, so a handle made by `janus_simulation_create_in` is refused. Errors:
    # NULL_POINTER, INVALID_PARAMETER (a caller-memory handle, or a gap that
    # would need more than 1024 points), OUT_OF_MEMORY, PANIC; on error nothing
    # changes.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `points` NULL (an error) or
    # writable.
    # C: janus_status janus_simulation_adapt(struct janus_simulation *simulation, int64_t *points)
    "janus_simulation_adapt": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_int64),)),
    # Advances the simulation by `dt` ns: the hydrophobic solve, repulsion,
    # the external forces (`janus_simulation_set_external_forces`) added,
    # background flow, mobility solve at the current state (each stage only if
    # switched on) and one Adams–Bashforth 2 update of positions and angles
    # (forward Euler on the first step), `y += dt ((1 + r/2) f_n - (r/2) f_{n-1})`
    # with `r = dt / dt_prev`. Allocates nothing. `report` may be NULL; else
    # its `struct_size` must be set (`sizeof(janus_step_report)`, or an older
    # header's), and its first `struct_size` bytes receive what the step did.
    #
    # The new state is computed aside and accepted only when it is valid:
    # `dt` in [1e-6, 1e6] ns and `dt / dt_prev <= 1e6` (AB2 amplifies the
    # previous rates' rounding `r/2` times), every new coordinate and angle
    # finite and within `|v| <= 1e6`, no pair overlapping at the end of the
    # step nor at any moment of the straight-line motion from the old centres
    # to the new ones (the minimum over `t` in [0, 1] of the pair distance: a
    # step must not carry particles through each other). A step that breaks a
    # rule is refused, not split; these checks change nothing in an accepted
    # step.
    #
    # Errors: NON_FINITE or NON_POSITIVE (`dt`), NON_FINITE (a computed force,
    # velocity or energy that is not finite), INVALID_PARAMETER (`dt` or
    # `dt / dt_prev` out of range, a coordinate leaving its range, the step
    # count passing 2^53),
    # NO_CONVERGENCE, OVERLAP (the step would make particles overlap, or move
    # them through each other: retry with a smaller `dt`), BAD_STRUCT_SIZE.
    # On error the state is exactly as before.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `report` NULL or valid for
    # its `struct_size`.
    # C: janus_status janus_simulation_step(struct janus_simulation *simulation, double dt, struct janus_step_report *report)
    "janus_simulation_step": (janus_status, (C.POINTER(janus_simulation), C.c_double, C.POINTER(janus_step_report),)),
    # Reads the state: `*time` (ns), `*steps`, positions `x, y` and angles
    # `theta` (arrays of `nb` doubles), and what Adams–Bashforth needs to
    # continue: `*has_previous` (1 after the first step, else 0), the previous
    # step `*previous_dt` and the velocities `previous_vx, previous_vy,
    # previous_omega` used in it (arrays of `nb`; zeros, and `*previous_dt = 0`,
    # when `*has_previous` is 0). Restoring these with `janus_simulation_set_state`
    # continues the run bit for bit (with the external forces, which are saved
    # apart: `janus_simulation_get_external_forces`). Allocates temporarily.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; every other pointer NULL or
    # writable for its value or `nb` doubles.
    # C: janus_status janus_simulation_get_state(struct janus_simulation *simulation, double *time, int64_t *steps, double *x, double *y, double *theta, int64_t *has_previous, double *previous_dt, double *previous_vx, double *previous_vy, double *previous_omega)
    "janus_simulation_get_state": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_int64), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_int64), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # Replaces the state (for example from a checkpoint written with
    # `janus_simulation_get_state`); arguments as there, read. With
    # `has_previous` 0 the next step is forward Euler and `previous_dt`,
    # `previous_vx, previous_vy, previous_omega` are ignored (they may be NULL).
    # The external forces are left as they are
    # (`janus_simulation_set_external_forces`).
    #
    # Errors: NULL_POINTER, INVALID_PARAMETER (`steps` outside [0, 2^53] (a
    # count exact as a double, which a run never reaches; the step that would
    # count past it is refused too), a coordinate or `previous_dt` outside its
    # range: see `janus_simulation_create` and `janus_simulation_step`),
    # NON_FINITE, NON_POSITIVE (`previous_dt`), OVERLAP. On error nothing
    # changes.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; every array NULL or readable
    # for `nb` doubles.
    # C: janus_status janus_simulation_set_state(struct janus_simulation *simulation, double time, int64_t steps, const double *x, const double *y, const double *theta, int64_t has_previous, double previous_dt, const double *previous_vx, const double *previous_vy, const double *previous_omega)
    "janus_simulation_set_state": (janus_status, (C.POINTER(janus_simulation), C.c_double, C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.c_int64, C.c_double, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # Reads the solutions the next step's solves start from
    # (`janus_options.warm_start`): `hydrophobic`, the screened-Laplace unknown
    # at each particle's nodes, particle after particle (`points * nb`
    # doubles), and `mobility`, each particle's Stokes traces: the real parts
    # at its nodes, then the imaginary ones (`2 * points * nb` doubles);
    # `points` as `janus_simulation_resolution` gives it now (a refinement or
    # adaptation changes it and drops the guesses). `hydrophobic_len` and
    # `mobility_len` give the arrays' lengths, which must be those; an array
    # may be NULL (its length is then not read), and is then not written.
    # `*has_hydrophobic` and `*has_mobility` are 1 when one is kept (else 0,
    # and the array zeros): 0 before the first step, after
    # `janus_simulation_set_state` or a refinement, without warm start, or
    # without that solve (hydrophobic attraction or hydrodynamics off). Saved
    # with the state and set back after it (`janus_simulation_set_solver_guess`),
    # a warm-started run continues bit for bit.
    #
    # Errors: NULL_POINTER (a flag), LENGTH_MISMATCH (its detail naming the
    # array and the length it needs). Nothing is written on error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; each array NULL or writable
    # for its given length; the flags NULL or writable.
    # C: janus_status janus_simulation_get_solver_guess(struct janus_simulation *simulation, double *hydrophobic, int64_t hydrophobic_len, int64_t *has_hydrophobic, double *mobility, int64_t mobility_len, int64_t *has_mobility)
    "janus_simulation_get_solver_guess": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.c_int64, C.POINTER(C.c_int64), C.POINTER(C.c_double), C.c_int64, C.POINTER(C.c_int64),)),
    # Replaces the solutions the next step's solves start from (arguments as
    # in `janus_simulation_get_solver_guess`, read): a flag 0 drops that one
    # (its array and length are then not read; the array may be NULL). Call
    # it after `janus_simulation_set_state`, which drops them.
    #
    # Errors: NULL_POINTER, LENGTH_MISMATCH, NON_FINITE, INVALID_PARAMETER (a
    # guess without `janus_options.warm_start`, or of a solve the simulation
    # does not make: hydrophobic attraction or hydrodynamics off). On error
    # nothing changes.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; each array whose flag is
    # nonzero readable for its given length.
    # C: janus_status janus_simulation_set_solver_guess(struct janus_simulation *simulation, int64_t has_hydrophobic, const double *hydrophobic, int64_t hydrophobic_len, int64_t has_mobility, const double *mobility, int64_t mobility_len)
    "janus_simulation_set_solver_guess": (janus_status, (C.POINTER(janus_simulation), C.c_int64, C.POINTER(C.c_double), C.c_int64, C.c_int64, C.POINTER(C.c_double), C.c_int64,)),
    # Forces `fx, fy` (pN), torques (pN nm), velocities `vx, vy` (nm/ns) and
    # angular velocities `omega` (1/ns) at the current state, arrays of `nb`
    # doubles, and the free energy (eq. free_energy, pN) split into
    # `*energy_hydrophobic` and `*energy_repulsion`. Forces and torques are
    # those the hydrophobic stress and the repulsion apply to each particle,
    # plus the external ones (`janus_simulation_set_external_forces`);
    # velocities are the rigid motion they cause (with the background flow).
    # Computed if the state changed since the last step or call (then the next
    # step reuses them).
    #
    # Errors: NO_CONVERGENCE, NULL_POINTER.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; arrays NULL or writable for
    # `nb` doubles; energies NULL or writable.
    # C: janus_status janus_simulation_dynamics(struct janus_simulation *simulation, double *fx, double *fy, double *torque, double *vx, double *vy, double *omega, double *energy_hydrophobic, double *energy_repulsion)
    "janus_simulation_dynamics": (janus_status, (C.POINTER(janus_simulation), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The diagnostics of the current state (see `janus_diagnostics`), written
    # to the first `struct_size` bytes of `*diagnostics`, whose `struct_size`
    # must be set (`sizeof(janus_diagnostics)`, or an older header's).
    # Computes the energy if needed.
    #
    # Errors: NULL_POINTER, BAD_STRUCT_SIZE (nothing written), NO_CONVERGENCE.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `diagnostics` NULL or valid
    # for its `struct_size`.
    # C: janus_status janus_simulation_diagnostics(struct janus_simulation *simulation, struct janus_diagnostics *diagnostics)
    "janus_simulation_diagnostics": (janus_status, (C.POINTER(janus_simulation), C.POINTER(janus_diagnostics),)),
    # Makes the current positions the reference configuration of the strain
    # parameter (by default the initial positions).
    #
    # # Safety
    # `simulation` must be NULL or a live handle.
    # C: janus_status janus_simulation_set_reference(struct janus_simulation *simulation)
    "janus_simulation_set_reference": (janus_status, (C.POINTER(janus_simulation),)),
    # The water order parameter `u` (eq. SL: `-rho^2 Lap u + u = 0` outside the
    # particles, `u = g` on them) at the `m` targets `(tx[k], ty[k])` (nm),
    # outside every particle, written to `u[k]`. Needs hydrophobic attraction
    # switched on. Allocates nothing.
    #
    # Errors: INVALID_PARAMETER (hydrophobic off, a target inside a particle
    # or beyond `|t| <= 1e6` nm), NON_FINITE (a target, or a value that is not
    # finite: then `u` is undefined; never returned with success),
    # NULL_POINTER; nothing is written on any other error.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `tx, ty` NULL or readable
    # and `u` NULL or writable for `m` doubles.
    # C: janus_status janus_simulation_order_parameter(struct janus_simulation *simulation, int64_t m, const double *tx, const double *ty, double *u)
    "janus_simulation_order_parameter": (janus_status, (C.POINTER(janus_simulation), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The fluid velocity `(ux[k], uy[k])` (nm/ns) at the `m` targets
    # `(tx[k], ty[k])`, background flow included; a target inside a particle
    # gets that particle's rigid velocity. Needs hydrodynamics switched on.
    # Allocates nothing.
    #
    # Errors: INVALID_PARAMETER (hydrodynamics off, a target beyond
    # `|t| <= 1e6` nm), NON_FINITE (a target, or a velocity that is not
    # finite: never returned with success), NULL_POINTER.
    #
    # # Safety
    # `simulation` must be NULL or a live handle; `tx, ty` NULL or readable
    # and `ux, uy` NULL or writable for `m` doubles.
    # C: janus_status janus_simulation_fluid_velocity(struct janus_simulation *simulation, int64_t m, const double *tx, const double *ty, double *ux, double *uy)
    "janus_simulation_fluid_velocity": (janus_status, (C.POINTER(janus_simulation), C.c_int64, C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double), C.POINTER(C.c_double),)),
    # The static message of `status`, NUL-terminated; never NULL, never to be freed.
    # An unknown value gives "unknown status".
    # C: const char *janus_status_message(int32_t status)
    "janus_status_message": (C.c_char_p, (C.c_int32,)),
    # Copies the detail of the last failure on the calling thread (for example
    # "particles 0 and 1 overlap") into `buf`, NUL-terminated and truncated to
    # `len` bytes, like `snprintf`. Returns the length of the full message
    # without its NUL (0 when no call on this thread has failed). `buf` may be
    # NULL when `len` is 0, to query the length.
    #
    # # Safety
    # `buf` must be NULL or point to `len` writable bytes.
    # C: size_t janus_last_error_message(char *buf, size_t len)
    "janus_last_error_message": (C.c_size_t, (C.POINTER(C.c_char), C.c_size_t,)),
    # Fills `*params` with the paper's parameters. Set
    # `params->struct_size = sizeof(janus_params)` first: exactly that many
    # bytes are written (an older header's shorter struct receives its prefix).
    #
    # Errors: NULL_POINTER, BAD_STRUCT_SIZE (`struct_size` 0, unset, cutting a
    # field or larger than this library's struct); then nothing is written.
    #
    # # Safety
    # `params` must be NULL or point to `struct_size` writable bytes.
    # C: janus_status janus_params_default(struct janus_params *params)
    "janus_params_default": (janus_status, (C.POINTER(janus_params),)),
    # Fills `*options` with the defaults. Set
    # `options->struct_size = sizeof(janus_options)` first; errors and bytes
    # written as for `janus_params_default`.
    #
    # # Safety
    # `options` must be NULL or point to `struct_size` writable bytes.
    # C: janus_status janus_options_default(struct janus_options *options)
    "janus_options_default": (janus_status, (C.POINTER(janus_options),)),
    # Fills `*params` with the GMRES defaults. Set
    # `params->struct_size = sizeof(janus_gmres_params)` first; errors and
    # bytes written as for `janus_params_default`.
    #
    # # Safety
    # `params` must be NULL or point to `struct_size` writable bytes.
    # C: janus_status janus_gmres_params_default(struct janus_gmres_params *params)
    "janus_gmres_params_default": (janus_status, (C.POINTER(janus_gmres_params),)),
    # Prepares `*info` for `janus_gmres` (values zero). Set
    # `info->struct_size = sizeof(janus_gmres_info)` first; errors and bytes
    # written as for `janus_params_default`.
    #
    # # Safety
    # `info` must be NULL or point to `struct_size` writable bytes.
    # C: janus_status janus_gmres_info_default(struct janus_gmres_info *info)
    "janus_gmres_info_default": (janus_status, (C.POINTER(janus_gmres_info),)),
    # Prepares `*report` for `janus_simulation_step` (iterations -1, the rest
    # zero). Set `report->struct_size = sizeof(janus_step_report)` first;
    # errors and bytes written as for `janus_params_default`.
    #
    # # Safety
    # `report` must be NULL or point to `struct_size` writable bytes.
    # C: janus_status janus_step_report_default(struct janus_step_report *report)
    "janus_step_report_default": (janus_status, (C.POINTER(janus_step_report),)),
    # Prepares `*diagnostics` for `janus_simulation_diagnostics`. Set
    # `diagnostics->struct_size = sizeof(janus_diagnostics)` first; errors and
    # bytes written as for `janus_params_default`.
    #
    # # Safety
    # `diagnostics` must be NULL or point to `struct_size` writable bytes.
    # C: janus_status janus_diagnostics_default(struct janus_diagnostics *diagnostics)
    "janus_diagnostics_default": (janus_status, (C.POINTER(janus_diagnostics),)),
}


def bind(lib: C.CDLL) -> C.CDLL:
    """Sets the restype and argtypes of every function of ``PROTOTYPES`` on
    ``lib`` (an AttributeError names a function the library lacks)."""
    for name, (restype, argtypes) in PROTOTYPES.items():
        function = getattr(lib, name)
        function.restype = restype
        function.argtypes = argtypes
    return lib
