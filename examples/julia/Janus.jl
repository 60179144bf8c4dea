# Janus.jl -- a small Julia wrapper of the janus C ABI (include/janus.h).
#
# UNTESTED: Julia cannot be installed on the machine this was written on, so
# this module has never been run. It follows janus.h field for field and the
# usual ccall rules (isbits structs passed by Ref, arrays as Ptr{Cdouble}
# under GC.@preserve, a finalizer that calls janus_simulation_free), but
# treat it as a starting point and check it against the header.
#
# Set JANUS_LIB to the path of libjanus.so (default: "libjanus", found on the
# library search path).
module Janus

export Simulation, step!, dynamics, state, set_state!, diagnostics

const lib = get(ENV, "JANUS_LIB", "libjanus")

# The structs of janus.h, same fields, same order (all 8-byte fields).
mutable struct Params
    struct_size::Csize_t
    rho::Cdouble
    gamma::Cdouble
    repulsion_modulus::Cdouble
    repulsion_distance::Cdouble
    mu::Cdouble
    Params() = new(0, 0, 0, 0, 0, 0)
end

mutable struct Options
    struct_size::Csize_t
    points::Int64
    gmres_tol::Cdouble
    gmres_restart::Int64
    gmres_max_iters::Int64
    hydrophobic::Int64
    repulsion::Int64
    hydrodynamics::Int64
    flow::Int64
    shear_rate::Cdouble
    taylor_green_amplitude::Cdouble
    taylor_green_length::Cdouble
    flow_callback::Ptr{Cvoid}
    flow_user::Ptr{Cvoid}
    threads::Int64
    Options() = new(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, C_NULL, C_NULL, 0)
end

const FLOW_NONE, FLOW_SHEAR, FLOW_TAYLOR_GREEN = 0, 1, 2

struct JanusError <: Exception
    status::Int32
    message::String
end

function check(status::Int32)
    status == 0 && return nothing
    buf = Vector{UInt8}(undef, 256)
    ccall((:janus_last_error_message, lib), Csize_t, (Ptr{UInt8}, Csize_t), buf, length(buf))
    detail = unsafe_string(pointer(buf))
    generic = unsafe_string(ccall((:janus_status_message, lib), Cstring, (Int32,), status))
    throw(JanusError(status, "$generic: $detail"))
end

default_params() = (p = Params(); check(ccall((:janus_params_default, lib), Int32, (Ref{Params},), p)); p)
default_options() = (o = Options(); check(ccall((:janus_options_default, lib), Int32, (Ref{Options},), o)); o)

"""A janus simulation handle; freed by its finalizer (or `close`)."""
mutable struct Simulation
    handle::Ptr{Cvoid}
    nb::Int
    function Simulation(x, y, theta, b, radius; params = default_params(), options = default_options())
        nb = length(x)
        all(length(v) == nb for v in (y, theta, b, radius)) || throw(DimensionMismatch("particle arrays"))
        xs, ys, ts, bs, rs = (Vector{Cdouble}(v) for v in (x, y, theta, b, radius))
        out = Ref{Ptr{Cvoid}}(C_NULL)
        GC.@preserve xs ys ts bs rs begin
            check(ccall((:janus_simulation_create, lib), Int32,
                (Ref{Params}, Ref{Options}, Int64, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble},
                 Ptr{Cdouble}, Ptr{Cdouble}, Ref{Ptr{Cvoid}}),
                params, options, nb, xs, ys, ts, bs, rs, out))
        end
        sim = new(out[], nb)
        finalizer(close, sim)
        return sim
    end
end

function Base.close(sim::Simulation)
    if sim.handle != C_NULL
        ccall((:janus_simulation_free, lib), Cvoid, (Ptr{Cvoid},), sim.handle)
        sim.handle = C_NULL
    end
    return nothing
end

step!(sim::Simulation, dt::Real) =
    check(ccall((:janus_simulation_step, lib), Int32, (Ptr{Cvoid}, Cdouble, Ptr{Cvoid}),
        sim.handle, dt, C_NULL))

"""Forces, torques, velocities (each a vector of nb) and the two energies."""
function dynamics(sim::Simulation)
    v = [Vector{Cdouble}(undef, sim.nb) for _ in 1:6]
    eh, er = Ref{Cdouble}(0), Ref{Cdouble}(0)
    GC.@preserve v begin
        check(ccall((:janus_simulation_dynamics, lib), Int32,
            (Ptr{Cvoid}, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble},
             Ptr{Cdouble}, Ref{Cdouble}, Ref{Cdouble}),
            sim.handle, v..., eh, er))
    end
    return (fx = v[1], fy = v[2], torque = v[3], vx = v[4], vy = v[5], omega = v[6],
            energy_hydrophobic = eh[], energy_repulsion = er[])
end

"""The state, including what Adams–Bashforth needs to resume bit for bit."""
function state(sim::Simulation)
    v = [Vector{Cdouble}(undef, sim.nb) for _ in 1:6]
    time, pdt = Ref{Cdouble}(0), Ref{Cdouble}(0)
    steps, has = Ref{Int64}(0), Ref{Int64}(0)
    GC.@preserve v begin
        check(ccall((:janus_simulation_get_state, lib), Int32,
            (Ptr{Cvoid}, Ref{Cdouble}, Ref{Int64}, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble},
             Ref{Int64}, Ref{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}),
            sim.handle, time, steps, v[1], v[2], v[3], has, pdt, v[4], v[5], v[6]))
    end
    return (time = time[], steps = steps[], x = v[1], y = v[2], theta = v[3],
            has_previous = has[], previous_dt = pdt[], previous_vx = v[4],
            previous_vy = v[5], previous_omega = v[6])
end

function set_state!(sim::Simulation, s)
    GC.@preserve s begin
        check(ccall((:janus_simulation_set_state, lib), Int32,
            (Ptr{Cvoid}, Cdouble, Int64, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}, Int64, Cdouble,
             Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}),
            sim.handle, s.time, s.steps, s.x, s.y, s.theta, s.has_previous, s.previous_dt,
            s.previous_vx, s.previous_vy, s.previous_omega))
    end
    return sim
end

end # module
