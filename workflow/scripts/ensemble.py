"""An ensemble of the sweep workflow: its parameter points and members.

An ensemble of `workflow/config.yaml` names a template, `fixed` values,
a `vary` grid (each key a list; the points are their Cartesian product,
in the order the keys are written) and `seeds`. A member is one point at
one seed; its run folder is `RUNS/ENSEMBLE/POINT/seedSEED` and its scene
`RUNS/ENSEMBLE/scenes/POINT_seedSEED.toml`. A point's name joins its
values, `rate0.05_b1.0` (`base` for an ensemble without `vary`).

An ensemble with `start: OTHER` continues the runs of the ensemble `OTHER`
(which has one point): its member of seed `s` starts from the checkpoint of
`OTHER`'s member of seed `s`, whose path fills the template's `${start}`
(a vesicle relaxed, then put in a flow).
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


def start_member(ensembles, name, member):
    """`(OTHER, its member)` that `member` of ensemble `name` starts from, or
    `None` without `start`; an error names a `start` that does not fit."""
    other = ensembles[name].get("start")
    if other is None:
        return None
    if other not in ensembles or other == name:
        raise ValueError(f"{name}: start {other!r} is not another ensemble")
    if "start" in ensembles[other]:
        raise ValueError(f"{name}: start {other!r} has a start itself (one stage of starts only)")
    found = [m for m in members(ensembles[other]) if m.seed == member.seed]
    if len(found) != 1:
        raise ValueError(f"{name}: start {other!r} must have one point and seed {member.seed}, "
                         f"found {len(found)} members of that seed")
    return other, found[0]


def scene_values(name, spec, member, start=None):
    """The template's values for a member: `name`, `seed`, `fixed`, the point,
    and `start` (the checkpoint it starts from) when given."""
    fixed = spec.get("fixed") or {}
    for key in ("name", "seed", "start"):
        if key in fixed or key in member.params:
            raise ValueError(f"{name}: {key} is the workflow's, not a parameter")
    overlap = set(fixed) & set(member.params)
    if overlap:
        raise ValueError(f"{name}: {', '.join(sorted(overlap))} both fixed and varied")
    values = {"name": f"{name}_{member.point}_seed{member.seed}", "seed": member.seed}
    if start is not None:
        values["start"] = start
    values.update(fixed)
    values.update(member.params)
    return values
