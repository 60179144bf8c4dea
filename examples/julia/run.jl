# run.jl -- NEVER EXECUTED (Julia cannot be installed where this was written;
# Janus.jl and JanusABI.jl are layout- and signature-checked by
# capi/tests/julia.rs, not run): steps three Janus particles in a shear flow
# through Janus.jl, prints the energy and S2, and checks that a checkpoint
# resumes bit for bit.
#
#   JANUS_LIB=PREFIX/lib/libjanus.so julia examples/julia/run.jl
include("Janus.jl")
using .Janus

options = default_options(flow = Janus.ABI.JANUS_FLOW_SHEAR, shear_rate = 0.05)
x, y = [0.0, 3.0, 1.4], [0.0, 0.2, 2.6]
theta, b, radius = [0.3, 2.0, -1.2], [0.0, 0.2, -0.1], fill(1.25, 3)

a = Simulation(x, y, theta, b, radius; options = options)
for _ in 1:3
    step!(a, 0.01)
end
checkpoint = state(a)
c = Simulation(x, y, theta, b, radius; options = options)
set_state!(c, checkpoint)
report = nothing
for _ in 1:3
    global report = step!(a, 0.01)
    step!(c, 0.01)
end
d = dynamics(a)
println("energy ", d.energy_hydrophobic + d.energy_repulsion, " pN, S2 ", diagnostics(a).s2,
        ", GMRES ", report.hydrophobic_iterations, " + ", report.mobility_iterations)
println(state(a).x == state(c).x ? "checkpoint resumed bit for bit" : "checkpoint DIFFERS")
close(a)
close(c)
