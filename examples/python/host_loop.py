"""janus driven from the user's own time loop.

    python3 examples/python/host_loop.py [--steps 200] [--dt 0.05] [--out out/python_host_loop]

A 4 x 3 patch of amphiphilic particles, driven by two things the loop
itself defines:

- an extra force: an optical trap, a spring of stiffness ``k`` pulling
  particle 0 (the patch's lower left corner) towards a focus that the loop
  moves away from the patch along -x at a constant speed (the neighbours'
  hydrophobic attraction first draws the particle into the patch; the
  trap then pulls it out); the loop sets the trap's force ``F = -k (a_0 - focus)`` before
  each step (``sim.set_external_forces``), and the library adds it to the
  hydrophobic and steric forces;
- an oscillating shear flow ``u = (gdot(t) y, 0)``, ``gdot(t) = gdot0
  sin(2 pi t / period)``: a Python function that the library calls at every
  point where it samples the flow, reading the loop's clock.

The loop also

- halves ``dt`` and retries when a step would make particles overlap
  (``janus.OverlapError``: the state is as before the failed step), at
  most 7 times;
- keeps a checkpoint (``sim.state``) every 50 steps and shows that
  restoring it continues bit for bit;
- records the trap's focus, particle 0's position and the trap force, the
  strain ``E`` and ``S2~`` against time into ``series.csv`` and plots them
  (``host_loop.png``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import janus  # noqa: E402


class OscillatingShear:
    """``u = (gdot(t) y, 0)``, ``gdot(t) = rate sin(2 pi t / period)``, at the
    time ``t`` the loop sets before each step."""

    def __init__(self, rate: float, period: float) -> None:
        self.rate, self.period, self.t = rate, period, 0.0

    def gdot(self, t: float) -> float:
        return self.rate * np.sin(2 * np.pi * t / self.period)

    def __call__(self, x: float, y: float) -> tuple:
        return self.gdot(self.t) * y, 0.0


def patch() -> tuple:
    """A 4 x 3 lattice, spacing 3 nm, directors alternating by row."""
    ix, iy = np.meshgrid(np.arange(4), np.arange(3))
    x, y = 3.0 * ix.ravel(), 3.0 * iy.ravel() - 3.0
    theta = np.where(iy.ravel() % 2 == 0, np.pi / 2, -np.pi / 2)
    return x, y, theta


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--dt", type=float, default=0.05, help="time step, ns")
    parser.add_argument("--rate", type=float, default=0.05, help="shear amplitude, 1/ns")
    parser.add_argument("--period", type=float, default=5.0, help="shear period, ns")
    parser.add_argument("--stiffness", type=float, default=20.0, help="trap stiffness, pN/nm")
    parser.add_argument("--trap-speed", type=float, default=0.2, help="trap speed, nm/ns")
    parser.add_argument("--out", type=Path, default=Path("out/python_host_loop"))
    args = parser.parse_args()
    if args.steps < 1:
        parser.error("--steps must be at least 1")
    args.out.mkdir(parents=True, exist_ok=True)

    flow = OscillatingShear(args.rate, args.period)
    x, y, theta = patch()
    sim = janus.Simulation(x, y, theta, b=1.0, radius=1.25, flow=flow)
    rows, checkpoint, dt = [], None, args.dt
    start = np.array([x[0], y[0]])
    for step in range(1, args.steps + 1):
        state = sim.state
        flow.t = state.time
        focus = start - [args.trap_speed * state.time, 0.0]
        trap = -args.stiffness * (np.array([state.x[0], state.y[0]]) - focus)
        fx, fy = np.zeros(len(sim)), np.zeros(len(sim))
        fx[0], fy[0] = trap
        sim.set_external_forces(fx, fy)
        for retry in range(8):
            try:
                report = sim.step(dt)
                break
            except janus.OverlapError as e:
                if retry == 7:
                    raise
                dt /= 2
                print(f"step {step}: {e.detail}; retrying with dt = {dt:g} ns")
        d = sim.diagnostics()
        rows.append((sim.state.time, flow.gdot(flow.t), focus[0], sim.state.x[0], trap[0],
                     d.strain, d.local_s2))
        if step % 50 == 0:
            checkpoint = sim.state
            print(f"step {step:4d}  t = {rows[-1][0]:6.2f} ns  trap force {trap[0]:+7.3f} pN  "
                  f"E = {d.strain:.4f}  "
                  f"S2~ = {d.local_s2:.4f}  GMRES {report.hydrophobic_iterations} + "
                  f"{report.mobility_iterations}", flush=True)

    if checkpoint is not None:
        # Continue twice from the last checkpoint: both runs agree bit for bit.
        ends = []
        for _ in range(2):
            sim.set_state(checkpoint)
            for _ in range(5):
                flow.t = sim.state.time
                sim.step(dt)
            ends.append(sim.state.x.copy())
        same = np.array_equal(ends[0].view(np.uint64), ends[1].view(np.uint64))
        print(f"restored checkpoint continues bit for bit: {same}")
    sim.close()

    t, gdot, focus_x, x0, trap_fx, strain, s2_local = np.array(rows).T
    np.savetxt(args.out / "series.csv", np.array(rows), delimiter=",",
               header="t_ns,shear_rate_per_ns,trap_x_nm,x0_nm,trap_fx_pN,E,S2_local",
               comments="")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(5.5, 5.5), sharex=True)
    top.plot(t, focus_x, color="grey", linestyle="--", label="trap focus")
    top.plot(t, x0, label="particle 0")
    top.set_ylabel("$x$ (nm)")
    top.legend(loc="upper left")
    bottom.plot(t, strain, label="strain $E$")
    bottom.plot(t, s2_local, label=r"local order $\tilde S_2$")
    bottom.set_xlabel("$t$ (ns)")
    twin = bottom.twinx()
    twin.plot(t, gdot, color="grey", linestyle=":")
    twin.set_ylabel(r"shear rate $\dot\gamma$ (1/ns), dotted")
    bottom.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(args.out / "host_loop.png", dpi=150)
    plt.close(fig)
    print(f"results in {args.out}")


if __name__ == "__main__":
    main()
