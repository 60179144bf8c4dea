"""Python results equal the Rust API's bit for bit.

The reference is the scene runner, a program on the kernel's Rust API
(``janus.run_scene``): its per-particle files at each output step (positions,
velocities, forces, torques; shortest round-trip decimals, read back
exactly), its ``series.csv`` (energies, order, strain, ... likewise) and its
checkpoint (the final state with Adams–Bashforth's memory, in hex bits).
Python starts from the runner's initial state, steps with the same ``dt``
(with the scene's external forces, when it has them) and must reproduce
every one of those numbers to the last bit.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import janus
from conftest import assert_bits, checkpoint_state

# Columns of series.csv and the diagnostics field each one records.
SERIES = {
    "F_hydrophobic": "energy_hydrophobic",
    "F_repulsion": "energy_repulsion",
    "S2": "s2",
    "S2_local": "local_s2",
    "E": "strain",
    "area_fraction": "area_fraction",
    "com_x": "center_x",
    "com_y": "center_y",
    "closest_gap": "closest_gap",
    "predicted_error": "predicted_error",
}

# The six-disk cluster of the kernel's Stokes tests (gaps >= 0.6 nm) in a
# shear flow, every effect on, a row and a particle file at every step.
SIX_CLUSTER = """
name = "six"
[particles]
kind = "list"
x = [0.0, 3.1, 1.55, 4.9, -1.85, 1.2]
y = [0.0, 0.0, 2.6847, 2.75, 2.9, -3.25]
theta = [0.3, -1.2, 2.5, 0.9, -2.8, 1.7]
b = 1.0
[flow]
kind = "shear"
rate = 0.05
[run]
dt = 0.05
steps = 4
[output]
every = 1
"""


def compare_run(out: Path, run: janus.SceneRun, sim: janus.Simulation, dt: float) -> int:
    """Steps ``sim`` along the runner's run in ``out``, comparing every
    output step; returns the number of values compared."""
    steps = int(run.series["step"][-1])
    rows = {int(s): k for k, s in enumerate(run.series["step"])}
    compared = 0
    for step in range(steps + 1):
        if step > 0:
            sim.step(dt)
        if step not in rows:
            continue
        want = janus.read_particles(out / "particles" / f"step_{step:07d}.csv")
        state, d = sim.state, sim.dynamics()
        for name, got in [("x", state.x), ("y", state.y), ("theta", state.theta),
                          ("vx", d.vx), ("vy", d.vy), ("omega", d.omega),
                          ("fx", d.fx), ("fy", d.fy), ("torque", d.torque)]:
            assert_bits(got, want[name], f"step {step}: {name}")
            compared += got.size
        diag = sim.diagnostics()
        row = rows[step]
        for column, field in SERIES.items():
            assert_bits(getattr(diag, field), run.series[column][row], f"step {step}: {column}")
        assert_bits(diag.energy_hydrophobic + diag.energy_repulsion, run.series["F"][row],
                    f"step {step}: F")
        compared += len(SERIES) + 1
    want = checkpoint_state(out / "checkpoint.toml")
    s = sim.state
    assert s.steps == want["steps"] == steps and s.has_previous
    for name in ["time", "x", "y", "theta", "previous_dt", "previous_vx", "previous_vy",
                 "previous_omega"]:
        assert_bits(getattr(s, name), want[name], f"checkpoint: {name}")
    return compared


def start(out: Path) -> dict:
    return janus.read_particles(out / "particles" / "step_0000000.csv")


def test_default_scene_first_steps_equal_the_rust_api(tmp_path: Path) -> None:
    out = tmp_path / "default"
    run = janus.run_scene(out=out, steps=2)
    p = start(out)
    assert p["x"].size == 60
    assert list(run.series["step"]) == [0, 2] and run.summary["particles"] == 60
    with janus.Simulation(p["x"], p["y"], p["theta"], p["b"], p["radius"]) as sim:
        compared = compare_run(out, run, sim, dt=0.2)
        assert compared == 2 * (9 * 60 + len(SERIES) + 1)
        # The runner resumed from its checkpoint to step 4; Python goes on.
        resumed = janus.run_scene(out=out, steps=4, resume=out / "checkpoint.toml")
        assert list(resumed.series["step"]) == [0, 2, 4]
        sim.set_state(janus.State(0.0, 0, p["x"], p["y"], p["theta"], False, 0.0,
                                  *[np.zeros(60)] * 3))
        compare_run(out, resumed, sim, dt=0.2)


# The same with a constant external force and torque on every particle.
EXTERNAL = "[physics]\nexternal_fx = 0.3\nexternal_fy = -0.2\nexternal_torque = 0.1\n"


@pytest.mark.parametrize("threads, external", [(1, False), (2, False), (1, True)])
def test_six_particle_cluster_equals_the_rust_api(
    tmp_path: Path, threads: int, external: bool
) -> None:
    scene = tmp_path / "six.toml"
    scene.write_text(SIX_CLUSTER + (EXTERNAL if external else ""))
    out = tmp_path / "six"
    run = janus.run_scene(scene, out=out)
    p = start(out)
    np.testing.assert_array_equal(p["x"], [0.0, 3.1, 1.55, 4.9, -1.85, 1.2])
    sim = janus.Simulation(p["x"], p["y"], p["theta"], p["b"], p["radius"], flow="shear",
                           options={"shear_rate": 0.05}, threads=threads)
    if external:
        sim.set_external_forces(0.3, -0.2, 0.1)
    assert compare_run(out, run, sim, dt=0.05) == 5 * (9 * 6 + len(SERIES) + 1)
    sim.close()
