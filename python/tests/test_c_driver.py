"""A 2-step run from Python prints what the C driver prints.

``examples/c/driver.c`` is compiled against the ``libjanus.so`` this package
installed (as ``capi/tests/ffi.rs`` builds it, with gcc and the header) and
run for 2 steps; Python runs the same scene through ``janus.Simulation`` and
formats its results with the driver's printf formats: the two texts must
be equal, line for line.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import janus
from janus._library import library_path
from conftest import ROOT


def python_driver(steps: int) -> str:
    """The driver's scene and output, through the Python package."""
    x, y = [0.0, 2.7, 0.0, 2.7], [0.0, 0.0, 2.7, 2.7]
    theta = [0.0, 3.14159, 1.5708, -1.5708]
    with janus.Simulation(x, y, theta, b=0.0, radius=1.25, flow="shear",
                          options={"shear_rate": 0.01}, threads=2) as sim:
        lines = [f"janus {janus.version()}, ABI {janus._abi.JANUS_ABI_VERSION}"]
        for _ in range(steps):
            report = sim.step(0.01)
        d, diag = sim.dynamics(), sim.diagnostics()
    eh, er = d.energy_hydrophobic, d.energy_repulsion
    lines.append(
        "after %d steps: energy %.6f pN (hydrophobic %.6f), S2 %.4f, GMRES %d + %d iterations"
        % (steps, eh + er, eh, diag.s2, report.hydrophobic_iterations,
           report.mobility_iterations)
    )
    for i in range(4):
        lines.append("particle %d: F = (%+.5f, %+.5f) pN, v = (%+.6f, %+.6f) nm/ns"
                     % (i, d.fx[i], d.fy[i], d.vx[i], d.vy[i]))
    return "\n".join(lines) + "\n"


def test_two_steps_from_python_equal_the_c_driver(tmp_path: Path) -> None:
    lib = library_path().parent
    exe = tmp_path / "driver"
    subprocess.run(
        ["gcc", "-std=c11", "-Wall", "-Werror", f"-I{ROOT / 'include'}",
         str(ROOT / "examples" / "c" / "driver.c"), f"-L{lib}", "-ljanus",
         f"-Wl,-rpath,{lib}", "-o", str(exe)],
        check=True,
    )
    c = subprocess.run([str(exe), "2"], capture_output=True, text=True, check=True).stdout
    assert "after 2 steps" in c
    assert python_driver(2) == c
