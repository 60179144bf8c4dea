# run.jl -- UNTESTED (Julia is not installed where this was written): steps
# three Janus particles in a shear flow through Janus.jl and checks that a
# checkpoint resumes bit for bit.
#
#   JANUS_LIB=PREFIX/lib/libjanus.so julia examples/julia/run.jl
include("Janus.jl")
using .Janus

options = Janus.default_options()
options.flow = Janus.FLOW_SHEAR
options.shear_rate = 0.05
x, y = [0.0, 3.0, 1.4], [0.0, 0.2, 2.6]
theta, b, radius = [0.3, 2.0, -1.2], [0.0, 0.2, -0.1], fill(1.25, 3)

a = Simulation(x, y, theta, b, radius; options = options)
for _ in 1:3
    step!(a, 0.01)
end
checkpoint = state(a)
c = Simulation(x, y, theta, b, radius; options = options)
set_state!(c, checkpoint)
for _ in 1:3
    step!(a, 0.01)
    step!(c, 0.01)
end
d = dynamics(a)
println("energy ", d.energy_hydrophobic + d.energy_repulsion, " pN")
println(state(a).x == state(c).x ? "checkpoint resumed bit for bit" : "checkpoint DIFFERS")
close(a)
close(c)
