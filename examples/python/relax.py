"""The default relaxation from Python, with the paper's figures.

    python3 examples/python/relax.py [--steps 300] [--out out/python_relax]

60 amphiphilic Janus particles (b = 1) relax from the default scene's seeded
random box (the scene runner makes the box: ``janus.run_scene`` of the
default scene for one step, whose step-0 particle file is read back
exactly) for 300 steps of 0.2 ns, stepped here by ``janus.Simulation`` --
the same run as ``cargo run --release --example scene``, bit for bit. Into
the output folder go, as PNG and PDF:

- ``snapshot``: the final configuration; the water order parameter ``u``
  behind the particles (colour bar ``u``), each boundary coloured by its
  boundary value ``g = a (b + cos alpha)`` (colour bar ``g``), a scale bar;
- ``free_energy``: ``F`` (kBT/nm) against ``t`` (ns);
- ``local_order``: ``S2~`` against ``t``;

and ``series.csv`` with ``t`` (ns), ``F`` (kBT/nm), ``S2``, ``S2~`` at every
recorded step.
About a minute for the full run on one core; ``--steps`` shortens it.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

import janus  # noqa: E402

KBT_PER_NM = 4.114  # pN: 1 kBT/nm at 298 K


def default_box() -> dict:
    """The default scene's initial particles, as the scene runner makes them."""
    with tempfile.TemporaryDirectory() as tmp:
        janus.run_scene(out=tmp, steps=1)
        return janus.read_particles(Path(tmp) / "particles" / "step_0000000.csv")


def boundary_value(b: float, c: float, alpha: np.ndarray) -> np.ndarray:
    """``g = a (b + cos alpha)``, ``a = (pi c (2 b^2 + 1))^(-1/2)`` (eq. bc-type)."""
    return (b + np.cos(alpha)) / np.sqrt(np.pi * c * (2 * b * b + 1))


def snapshot(sim: janus.Simulation, path: Path, pixels: int = 240) -> None:
    """The configuration with ``u`` behind and boundaries coloured by ``g``."""
    s = sim.state
    c = sim.radius.max()
    lo = min(s.x.min(), s.y.min()) - 3 * c
    hi = max(s.x.max(), s.y.max()) + 3 * c
    gx, gy = np.meshgrid(np.linspace(lo, hi, pixels), np.linspace(lo, hi, pixels))
    inside = np.zeros(gx.shape, dtype=bool)
    for x, y, r in zip(s.x, s.y, sim.radius):
        inside |= (gx - x) ** 2 + (gy - y) ** 2 <= (r * 1.0001) ** 2
    u = np.full(gx.shape, np.nan)
    u[~inside] = sim.order_parameter(gx[~inside], gy[~inside])

    fig, ax = plt.subplots(figsize=(6.4, 7.0))
    image = ax.pcolormesh(gx, gy, u, cmap="viridis", shading="auto")
    fig.colorbar(image, ax=ax, label="water order parameter $u$", fraction=0.046, pad=0.02)
    alpha = np.linspace(0, 2 * np.pi, 65)
    segments, values = [], []
    for x, y, theta, b, r in zip(s.x, s.y, s.theta, sim.b, sim.radius):
        px, py = x + r * np.cos(theta + alpha), y + r * np.sin(theta + alpha)
        points = np.stack([px, py], axis=1)
        segments.extend(np.stack([points[:-1], points[1:]], axis=1))
        values.extend(boundary_value(b, r, 0.5 * (alpha[:-1] + alpha[1:])))
    boundaries = LineCollection(segments, cmap="coolwarm", linewidths=2.5)
    boundaries.set_array(np.array(values))
    ax.add_collection(boundaries)
    fig.colorbar(boundaries, ax=ax, label="boundary value $g$", orientation="horizontal",
                 fraction=0.046, pad=0.1)
    bar = 5.0  # nm
    ax.plot([lo + 1.5, lo + 1.5 + bar], [lo + 1.5] * 2, color="white", linewidth=3)
    ax.text(lo + 1.5 + bar / 2, lo + 2.0, f"{bar:g} nm", color="white", ha="center",
            va="bottom")
    ax.set_aspect("equal")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_xlabel("$x$ (nm)")
    ax.set_ylabel("$y$ (nm)")
    ax.set_title(f"t = {s.time:.1f} ns, {len(sim)} particles, b = {sim.b[0]:g}")
    save(fig, path)


def line_plot(t: np.ndarray, values: np.ndarray, ylabel: str, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(t, values, color="C0")
    ax.set_xlabel("$t$ (ns)")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    save(fig, path)


def save(fig: plt.Figure, path: Path) -> None:
    fig.tight_layout()
    for suffix in (".png", ".pdf"):
        fig.savefig(path.with_suffix(suffix), dpi=150)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=300, help="steps of --dt (default 300)")
    parser.add_argument("--dt", type=float, default=0.2, help="time step, ns (default 0.2)")
    parser.add_argument("--every", type=int, default=10, help="steps between records")
    parser.add_argument("--out", type=Path, default=Path("out/python_relax"))
    args = parser.parse_args()
    if args.steps < 1 or args.every < 1:
        parser.error("--steps and --every must be at least 1")
    args.out.mkdir(parents=True, exist_ok=True)

    p = default_box()
    rows = []
    with janus.Simulation(p["x"], p["y"], p["theta"], p["b"], p["radius"]) as sim:
        for step in range(args.steps + 1):
            if step > 0:
                sim.step(args.dt)
            if step % args.every == 0 or step == args.steps:
                d = sim.diagnostics()
                energy = d.energy_hydrophobic + d.energy_repulsion
                rows.append((sim.state.time, energy / KBT_PER_NM, d.s2, d.local_s2))
                print(f"step {step:4d}  t = {rows[-1][0]:6.1f} ns  "
                      f"F = {energy:9.3f} pN  S2~ = {d.local_s2:.4f}", flush=True)
        snapshot(sim, args.out / "snapshot")
    t, f, s2, s2_local = np.array(rows).T
    np.savetxt(args.out / "series.csv", np.array(rows), delimiter=",",
               header="t_ns,F_kBT_per_nm,S2,S2_local", comments="")
    line_plot(t, f, "free energy $F$ (kBT/nm)", args.out / "free_energy")
    line_plot(t, s2_local, r"local order $\tilde S_2$", args.out / "local_order")
    print(f"figures in {args.out}")


if __name__ == "__main__":
    main()
