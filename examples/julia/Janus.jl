# Janus.jl -- a small Julia layer over the janus C ABI: a Simulation type
# freed by its finalizer, failures as JanusError exceptions, the structs
# filled by the library's defaults with keyword overrides.
#
# It calls only the functions of JanusABI.jl, which is generated from
# include/janus.h by capi/tests/julia.rs (structs, constants and one ccall
# wrapper per C function, their layouts and signatures checked against the C
# compiler and libjanus.so). NEVER EXECUTED: Julia cannot be installed where
# this was written, so neither file has been run; the checks above are all
# that is tested.
#
# Set JANUS_LIB to the path of libjanus.so (default: "libjanus", found on the
# library search path).
module Janus

include("JanusABI.jl")
const ABI = JanusABI

export Simulation, JanusError, default_params, default_options, step!, dynamics, state,
    set_state!, solver_guess, set_solver_guess!, diagnostics

"""A failed janus call: its status (`ABI.JANUS_STATUS_*`) and message."""
struct JanusError <: Exception
    status::Int32
    message::String
end

Base.showerror(io::IO, e::JanusError) = print(io, "JanusError ", e.status, ": ", e.message)

"""The detail of the last failure on this thread, however long."""
function last_error()
    buf = Vector{Cchar}(undef, 256)
    n = ABI.janus_last_error_message(buf, length(buf))
    if n >= length(buf)
        buf = Vector{Cchar}(undef, n + 1)
        ABI.janus_last_error_message(buf, length(buf))
    end
    return GC.@preserve buf unsafe_string(pointer(buf))
end

"""Throws a JanusError unless `status` is `JANUS_STATUS_OK`."""
function check(status::Integer)
    status == ABI.JANUS_STATUS_OK && return nothing
    generic = unsafe_string(ABI.janus_status_message(status))
    throw(JanusError(status, "$generic: $(last_error())"))
end

"""A copy of the struct `x` with the fields named in `kw` replaced."""
function with(x::T; kw...) where {T}
    for k in keys(kw)
        (k in fieldnames(T) && k != :struct_size) ||
            throw(ArgumentError("$T has no settable field $k"))
    end
    return T((get(kw, f, getfield(x, f)) for f in fieldnames(T))...)
end

"""The library's defaults for the struct type `T` (`fill_default` is its
`janus_*_default`), then the fields in `kw`."""
function defaults(T, fill_default; kw...)
    r = Ref(T())
    check(fill_default(r))
    return with(r[]; kw...)
end

"""`janus_params` with the paper's values, fields overridden by keywords."""
default_params(; kw...) = defaults(ABI.janus_params, ABI.janus_params_default; kw...)

"""`janus_options` with the library's defaults, fields overridden by keywords,
e.g. `default_options(flow = Janus.ABI.JANUS_FLOW_SHEAR, shear_rate = 0.05)`."""
default_options(; kw...) = defaults(ABI.janus_options, ABI.janus_options_default; kw...)

"""A janus simulation handle; freed by its finalizer (or `close`)."""
mutable struct Simulation
    handle::Ptr{ABI.janus_simulation}
    nb::Int
end

"""Throws DimensionMismatch unless every named array has `nb` values."""
function check_lengths(nb, arrays::NamedTuple)
    for (name, v) in pairs(arrays)
        length(v) == nb || throw(DimensionMismatch("$name has $(length(v)) values, not $nb"))
    end
end

"""The simulation of the particles at `(x[i], y[i])` (nm) with directors
`theta[i]`, shifts `b[i]` and radii `radius[i]` (nm)."""
function Simulation(x, y, theta, b, radius; params = default_params(),
                    options = default_options())
    version = ABI.janus_abi_version()
    version == ABI.JANUS_ABI_VERSION ||
        error("libjanus has ABI $version, JanusABI.jl $(ABI.JANUS_ABI_VERSION): regenerate it")
    nb = length(x)
    check_lengths(nb, (; y, theta, b, radius))
    xs, ys, ts, bs, rs = (Vector{Cdouble}(v) for v in (x, y, theta, b, radius))
    out = Ref{Ptr{ABI.janus_simulation}}(C_NULL)
    check(ABI.janus_simulation_create(Ref(params), Ref(options), nb, xs, ys, ts, bs, rs, out))
    sim = Simulation(out[], nb)
    finalizer(close, sim)
    return sim
end

function Base.close(sim::Simulation)
    if sim.handle != C_NULL
        ABI.janus_simulation_free(sim.handle)
        sim.handle = C_NULL
    end
    return nothing
end

"""Advances by `dt` ns; returns the `janus_step_report`."""
function step!(sim::Simulation, dt::Real)
    report = Ref(ABI.janus_step_report())
    check(ABI.janus_simulation_step(sim.handle, dt, report))
    return report[]
end

"""Forces, torques, velocities (each a vector of nb) and the two energies."""
function dynamics(sim::Simulation)
    fx, fy, torque, vx, vy, omega = (Vector{Cdouble}(undef, sim.nb) for _ in 1:6)
    eh, er = Ref{Cdouble}(0), Ref{Cdouble}(0)
    check(ABI.janus_simulation_dynamics(sim.handle, fx, fy, torque, vx, vy, omega, eh, er))
    return (; fx, fy, torque, vx, vy, omega, energy_hydrophobic = eh[],
            energy_repulsion = er[])
end

"""The `janus_diagnostics` of the current state."""
function diagnostics(sim::Simulation)
    d = Ref(ABI.janus_diagnostics())
    check(ABI.janus_simulation_diagnostics(sim.handle, d))
    return d[]
end

"""The state, including what Adams–Bashforth needs to resume bit for bit."""
function state(sim::Simulation)
    x, y, theta, previous_vx, previous_vy, previous_omega =
        (Vector{Cdouble}(undef, sim.nb) for _ in 1:6)
    time, previous_dt = Ref{Cdouble}(0), Ref{Cdouble}(0)
    steps, has_previous = Ref{Int64}(0), Ref{Int64}(0)
    check(ABI.janus_simulation_get_state(sim.handle, time, steps, x, y, theta, has_previous,
                                         previous_dt, previous_vx, previous_vy, previous_omega))
    return (; time = time[], steps = steps[], x, y, theta, has_previous = has_previous[],
            previous_dt = previous_dt[], previous_vx, previous_vy, previous_omega)
end

"""Restores a state returned by `state` (every array of nb values)."""
function set_state!(sim::Simulation, s)
    arrays = (; s.x, s.y, s.theta, s.previous_vx, s.previous_vy, s.previous_omega)
    check_lengths(sim.nb, arrays)
    x, y, theta, pvx, pvy, pom = (Vector{Cdouble}(v) for v in arrays)
    check(ABI.janus_simulation_set_state(sim.handle, s.time, s.steps, x, y, theta,
                                         s.has_previous, s.previous_dt, pvx, pvy, pom))
    return sim
end

"""The points per particle `N` in effect."""
function points(sim::Simulation)
    n, gmres_tol, series_tol = Ref{Int64}(0), Ref{Cdouble}(0), Ref{Cdouble}(0)
    check(ABI.janus_simulation_resolution(sim.handle, n, gmres_tol, series_tol))
    return n[]
end

"""The solutions a warm-started step's solves start from
(`janus_options.warm_start`): `hydrophobic` (`N nb` values) and `mobility`
(`2 N nb`), `nothing` where none is kept. Give them back to
`set_solver_guess!` after `set_state!` (which drops them) to continue bit
for bit."""
function solver_guess(sim::Simulation)
    n = points(sim) * sim.nb
    y, t = Vector{Cdouble}(undef, n), Vector{Cdouble}(undef, 2n)
    has_y, has_t = Ref{Int64}(0), Ref{Int64}(0)
    check(ABI.janus_simulation_get_solver_guess(sim.handle, y, Int64(n), has_y, t, Int64(2n), has_t))
    return (; hydrophobic = has_y[] != 0 ? y : nothing, mobility = has_t[] != 0 ? t : nothing)
end

"""Restores guesses returned by `solver_guess` (`nothing` drops one; the
library checks the lengths)."""
function set_solver_guess!(sim::Simulation, g)
    args = map((g.hydrophobic, g.mobility)) do v
        v === nothing && return (Int64(0), C_NULL, Int64(0))
        a = Vector{Cdouble}(v)
        return (Int64(1), a, Int64(length(a)))
    end
    check(ABI.janus_simulation_set_solver_guess(sim.handle, args[1]..., args[2]...))
    return sim
end

end # module
