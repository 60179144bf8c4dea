"""An ensemble of the sweep workflow: its parameter points and members.

An ensemble of `workflow/config.yaml` names a template, `fixed` values,
a `vary` grid (each key a list; the points are their Cartesian product,
in the order the keys are written) and `seeds`. A member is one point at
one seed; its run folder is `RUNS/ENSEMBLE/POINT/seedSEED` and its scene
`RUNS/ENSEMBLE/scenes/POINT_seedSEED.toml`. A point's name joins its
values, `rate0.05_b1.0` (`base` for an ensemble without `vary`).
"""

import itertools
from dataclasses import dataclass


@dataclass(frozen=True)
class Member:
    """One run of an ensemble: a parameter point and a seed."""

    point: str
    params: dict
    seed: int


def points(spec):
    """The parameter points of an ensemble, `[(name, {key: value})]`."""
    vary = spec.get("vary") or {}
    for key, values in vary.items():
        if not isinstance(values, list) or not values:
            raise ValueError(f"vary.{key}: must be a non-empty list, found {values!r}")
    grid = itertools.product(*vary.values())
    out = []
    for combo in grid:
        params = dict(zip(vary, combo))
        name = "_".join(f"{k}{v}" for k, v in params.items()) or "base"
        out.append((name, params))
    return out


def members(spec):
    """Every member of an ensemble, points outer, seeds inner."""
    seeds = spec.get("seeds")
    if not isinstance(seeds, list) or not seeds or not all(isinstance(s, int) and s >= 0 for s in seeds):
        raise ValueError(f"seeds: must be a non-empty list of integers >= 0, found {seeds!r}")
    return [Member(name, params, seed) for name, params in points(spec) for seed in seeds]


def scene_values(name, spec, member):
    """The template's values for a member: `name`, `seed`, `fixed`, the point."""
    fixed = spec.get("fixed") or {}
    for key in ("name", "seed"):
        if key in fixed or key in member.params:
            raise ValueError(f"{name}: {key} is the workflow's, not a parameter")
    overlap = set(fixed) & set(member.params)
    if overlap:
        raise ValueError(f"{name}: {', '.join(sorted(overlap))} both fixed and varied")
    values = {"name": f"{name}_{member.point}_seed{member.seed}", "seed": member.seed}
    values.update(fixed)
    values.update(member.params)
    return values
