"""The scene runner's extended-XYZ trajectory read back with ASE.

Runs a short scene with the runner (``cargo run --release --example scene``)
into a temporary folder, reads ``trajectory.xyz`` with ``ase.io.read`` and
checks every frame against the runner's state at that step, as the runner
prints it in ``particles/step_NNNNNNN.csv`` (both in Rust's shortest
round-trip form, so equal means equal ``float``s). Needs nothing from the
janus Python package: ``python3 -m pytest python/tests/test_trajectory.py``.
"""

import csv
import math
import pathlib
import subprocess

import ase.io
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

SCENE = """
name = "trajectory"
[particles]
kind = "random_box"
count = 6
width = 12.0
height = 12.0
seed = 3
b = 1.0
[flow]
kind = "shear"
rate = 0.05
[run]
dt = 0.2
steps = 10
[output]
every = 5
width = 64
"""


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("scene")
    scene = tmp / "trajectory.toml"
    scene.write_text(SCENE)
    subprocess.run(
        ["cargo", "run", "--release", "--example", "scene", "--",
         str(scene), "--out", str(tmp / "out"), "--quiet"],
        cwd=ROOT, check=True)
    return tmp / "out"


def particles(out, step):
    """The runner's state at ``step``: a column name -> array."""
    with open(out / "particles" / f"step_{step:07d}.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def test_ase_reads_the_runners_state(out):
    frames = ase.io.read(out / "trajectory.xyz", index=":")
    assert [a.info["Step"] for a in frames] == [0, 5, 10]
    for a in frames:
        step = a.info["Step"]
        p = particles(out, step)
        assert len(a) == 6
        assert a.info["Time"] == pytest.approx(0.2 * step, abs=1e-12)
        assert isinstance(a.info["Time"], float)
        assert not a.pbc.any()
        assert (a.numbers == 0).all()  # species X, ASE's dummy atom
        # the same numbers as the runner's state, float for float
        np.testing.assert_array_equal(a.positions[:, 0], p["x"])
        np.testing.assert_array_equal(a.positions[:, 1], p["y"])
        np.testing.assert_array_equal(a.arrays["radius"], p["radius"])
        np.testing.assert_array_equal(a.arrays["b"], p["b"])
        np.testing.assert_array_equal(a.arrays["force"][:, 0], p["fx"])
        np.testing.assert_array_equal(a.arrays["force"][:, 1], p["fy"])
        np.testing.assert_array_equal(a.arrays["velocity"][:, 0], p["vx"])
        np.testing.assert_array_equal(a.arrays["velocity"][:, 1], p["vy"])
        np.testing.assert_array_equal(a.arrays["omega"], p["omega"])
        np.testing.assert_array_equal(a.arrays["torque"], p["torque"])
        # the plane is z = 0
        for k in ("director", "force", "velocity"):
            np.testing.assert_array_equal(a.arrays[k][:, 2], 0.0)
        np.testing.assert_array_equal(a.positions[:, 2], 0.0)
        # the director is (cos theta, sin theta) as Rust's libm computes it:
        # Python's may differ by the last bit, one ulp of 1 at most
        d = a.arrays["director"]
        ulp = math.ulp(1.0)
        np.testing.assert_allclose(d[:, 0], np.cos(p["theta"]), rtol=0, atol=ulp)
        np.testing.assert_allclose(d[:, 1], np.sin(p["theta"]), rtol=0, atol=ulp)
    # the particles moved: the comparison compares something
    assert not np.array_equal(frames[0].positions, frames[-1].positions)
