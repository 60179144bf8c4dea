"""The shape of a vesicle at the end of a run, from its last particle state
(`particles/step_NNNNNNN.csv`, docs/scenes.md) and its `series.csv`.

About the particles' centre of mass `m`, particle `i` sits at distance
`r_i` and polar angle `phi_i`. The relative amplitude of the `n`-th Fourier
mode of the outline is

    a_n = |sum_i r_i exp(-i n phi_i)| / sum_i r_i,

0 for particles evenly spaced on a circle (for `n` below their count). It
depends on how the points sample the outline: for a square outline, 0.215
(to 1e-3, wherever the points start) with 60 points evenly spaced along it,
as a vesicle's particles are, and 0.0697 with points evenly spaced in angle
about its centre, whatever the square's size and orientation
(`workflow/tests/test_aggregate.py`). `a_2` measures an
elongation, `a_4` a square or rhomboid. The angle `psi_4 = -arg(sum_i r_i
exp(-4 i phi_i)) / 4`, in [-pi/4, pi/4], is the direction of a corner: 0
for a square with its corners on the axes (a diamond), +-pi/4 (the same
direction) for one with its corners on the diagonals (its sides parallel
to the axes).

The isoperimetric quotient `Q = 4 pi A / L^2` of the runner's vesicle area
`A` and length `L` (`vesicle_area`, `vesicle_length`: the means of the two
leaflets') is 1 for a circle (slightly above it for two concentric ones)
and `pi / 4` for a square; `roundness` is `Q` at the end over `Q` at the
start, below 1 when the vesicle has lost its round shape.
"""

import cmath
import csv
import math
from pathlib import Path

from rupture import read_state


def mode(x, y, n):
    """`(a_n, psi_n)` of the points `(x, y)` about their centre of mass."""
    k = len(x)
    mx, my = sum(x) / k, sum(y) / k
    total, weight = 0j, 0.0
    for xi, yi in zip(x, y):
        z = complex(xi - mx, yi - my)
        total += abs(z) * cmath.exp(-1j * n * cmath.phase(z))
        weight += abs(z)
    return abs(total) / weight, -cmath.phase(total) / n


def quotient(area, length):
    """`4 pi A / L^2`."""
    return 4.0 * math.pi * area / length**2


def shape(run_dir):
    """`{a2, a4, psi4, roundness}` at the end of a vesicle run."""
    run_dir = Path(run_dir)
    files = sorted((run_dir / "particles").glob("step_*.csv"))
    if not files:
        raise ValueError(f"{run_dir}: no particle states (particles/step_*.csv)")
    x, y, _, _ = read_state(files[-1])
    with open(run_dir / "series.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("vesicle_area")]
    if not rows:
        raise ValueError(f"{run_dir}/series.csv: no vesicle_area (a vesicle scene writes it)")
    q0 = quotient(float(rows[0]["vesicle_area"]), float(rows[0]["vesicle_length"]))
    q1 = quotient(float(rows[-1]["vesicle_area"]), float(rows[-1]["vesicle_length"]))
    a4, psi4 = mode(x, y, 4)
    return {"a2": mode(x, y, 2)[0], "a4": a4, "psi4": psi4, "roundness": q1 / q0}
