"""Whether a vesicle ruptured, from a run folder's particle states
(`particles/step_NNNNNNN.csv`, docs/scenes.md), and the bracket of each
member's threshold.

The leaflets are split as the runner's vesicle diagnostics split them
(`src/simulation/diagnostics/vesicle.rs`): particle `i` is outer when its
director points towards the centre of mass `m`, `d_i . (m - a_i) > 0`.
Each leaflet is ordered by polar angle about `m`; its largest hole is the
largest surface gap between angular neighbours (cyclically),
`|a_j - a_i| - c_i - c_j`. The vesicle's pore is the smaller of its two
leaflets' largest holes: both leaflets open, as a cut through the bilayer
opens them. A vesicle ruptures at the first output step whose pore exceeds
`WIDTH` = 2.5 nm, one particle diameter (`2c`, c = 1.25 nm): a hole a
particle fits through, water reaching the tails. The vesicles that stay
intact in the ensembles keep their pore at about 2 nm or less while the
flow stretches them; a ring broken into pieces opens it to tens of
nanometres (`pore_max`, docs/ensembles/vesicle_shear.md).
"""

import csv
import math
from pathlib import Path

WIDTH = 2.5


def pore(x, y, theta, radius):
    """The smaller of the two leaflets' largest holes (nm); `inf` when a
    leaflet has fewer than 2 particles."""
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    leaflets = ([], [])
    for i in range(n):
        rx, ry = x[i] - mx, y[i] - my
        outer = math.cos(theta[i]) * -rx + math.sin(theta[i]) * -ry > 0.0
        leaflets[outer].append((math.atan2(ry, rx), i))
    holes = []
    for leaflet in leaflets:
        if len(leaflet) < 2:
            return math.inf
        order = [i for _, i in sorted(leaflet)]
        holes.append(max(
            math.hypot(x[j] - x[i], y[j] - y[i]) - radius[i] - radius[j]
            for i, j in zip(order, order[1:] + order[:1])
        ))
    return min(holes)


def read_state(path):
    """`(x, y, theta, radius)` of a particle-state CSV."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return tuple([float(r[k]) for r in rows] for k in ("x", "y", "theta", "radius"))


def rupture(run_dir, width=WIDTH):
    """`{pore_max, pore_end, ruptured, t_rupture}` of a run: the largest pore
    over its output steps and the pore at the last one (a pore may close
    again), 1 when it exceeded `width` (0 otherwise), and the time of the
    first step at which it did (None when intact). The time of a step is
    read off `series.csv`."""
    run_dir = Path(run_dir)
    with open(run_dir / "series.csv", newline="") as f:
        times = {int(r["step"]): float(r["t"]) for r in csv.DictReader(f)}
    files = sorted((run_dir / "particles").glob("step_*.csv"))
    if not files:
        raise ValueError(f"{run_dir}: no particle states (particles/step_*.csv)")
    largest, first, p = 0.0, None, None
    for path in files:
        p = pore(*read_state(path))
        largest = max(largest, p)
        if first is None and p > width:
            first = times[int(path.stem.split("_")[1])]
    return {"pore_max": largest, "pore_end": p, "ruptured": int(first is not None), "t_rupture": first}


def brackets(member_rows, key):
    """Per seed, the bracket of the threshold in `key` (members of one
    varied parameter): the largest value at which the vesicle stayed intact
    below the smallest at which it ruptured, `{seed, intact_up_to,
    ruptures_from, consistent}`; `consistent` is false when it stayed
    intact above a value at which it ruptured."""
    out = []
    for seed in sorted({m["seed"] for m in member_rows}):
        runs = sorted((m[key], m["ruptured"]) for m in member_rows if m["seed"] == seed)
        intact = [v for v, r in runs if not r]
        broke = [v for v, r in runs if r]
        out.append({
            "seed": seed,
            "intact_up_to": max(intact) if intact else None,
            "ruptures_from": min(broke) if broke else None,
            "consistent": not (intact and broke and max(intact) > min(broke)),
        })
    return out
