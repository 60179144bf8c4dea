"""The assembly viscosity of a shear run over a fit window of its strain.

`summary.json`'s `mu_asm = gdot mu / E'` (eq. mu_asm) takes `E'` from a
least-squares line through `E(t)` over the whole run; the paper does not
say over which interval it fitted. Here `E'` is the least-squares slope
over the rows with `t0 <= t <= t1` only,

    E' = sum (t_i - tm)(E_i - Em) / sum (t_i - tm)^2,

and `mu_asm = gdot mu / E'` (mPa s with `mu` in pN ns/nm^2), `None` when
`E'` is not positive (the paper's "effectively infinite") or fewer than
two rows have a strain. `gdot` and `mu` are the run's own, from its
`scene.toml` (`[flow] rate`, `[physics] mu`, default 1).
"""

import tomllib
from pathlib import Path


def slope(t, e):
    """The least-squares slope of `e` against `t`, None for fewer than two
    points or equal times."""
    n = len(t)
    if n < 2:
        return None
    tm, em = sum(t) / n, sum(e) / n
    den = sum((a - tm) ** 2 for a in t)
    if den == 0.0:
        return None
    return sum((a - tm) * (b - em) for a, b in zip(t, e)) / den


def mu_asm(series, rate, mu, t0, t1):
    """`gdot mu / E'` with `E'` fitted over `[t0, t1]` (ns) of `series`
    (`{column: [values]}`, columns `t` and `E`)."""
    pairs = [(t, e) for t, e in zip(series["t"], series["E"]) if e is not None and t0 <= t <= t1]
    s = slope([t for t, _ in pairs], [e for _, e in pairs])
    return abs(rate) * mu / s if s is not None and s > 0.0 else None


def shear_of(run_dir):
    """`(gdot, mu)` of the run's scene; an error when it is not a shear."""
    with open(Path(run_dir) / "scene.toml", "rb") as f:
        scene = tomllib.load(f)
    flow = scene.get("flow", {})
    if flow.get("kind") != "shear":
        raise ValueError(f"{run_dir}: windows of mu_asm need a shear flow, found {flow.get('kind')!r}")
    return flow["rate"], scene.get("physics", {}).get("mu", 1.0)


def window_name(window):
    """The quantity's name: `mu_asm[t0-t1]`."""
    return f"mu_asm[{window[0]:g}-{window[1]:g}]"
