"""Tables and plots comparing single runs side by side: a run at room
temperature against its deterministic twin (issue 16), for example.

`compare_runs.py CONFIG REPORT [NAME ...]` reads CONFIG's `comparisons`
(YAML), a mapping `NAME: {description, runs, quantities, series, times,
free_energy, rupture}`: `runs` maps a label to a run folder (the scene
runner's `--out`, holding `summary.json` and `series.csv`); the other keys
mean what they mean for an ensemble of `config.yaml` (`aggregate.py`'s
module doc: the same `member_values` reads each run, so `F` is per particle
in kBT/nm unless `free_energy: total`, and `rupture: true` adds
`ruptured`, `t_rupture`, `pore_max`). For each comparison named (all when
none is) it writes

- `REPORT/NAME_table.md`: one row per quantity (`COLUMN@T` for the series
  at the `times`), one column per run;
- `REPORT/img/NAME_series.png`: each `series` column against `t`, one line
  a run.

A run that ended early (a step refused, say) is listed in `stopped: [LABEL,
...]`: it needs only its `series.csv`; its `summary.json` quantities are
`—`, its series values are given at the `times` it reached (`—` after),
its free energy in the unit of the comparison's first finished run (whose
particle count it must have, when both folders hold the runner's
`particles/step_0000000.csv`), and every run gets the row `t_last`, the
last time of its series. A run folder without its files (`summary.json`
unless stopped), a series without a row at a time asked for within the
run, or an unknown comparison is an error naming it; nothing is written
for that comparison then. The tables are spliced into a document like the
ensembles' (`include_tables.py`, markers `<!-- ensemble NAME -->`).
"""

import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

from aggregate import (  # noqa: E402
    FREE_ENERGY_COLUMNS,
    TIME_TOLERANCE,
    free_energy_scale,
    label_axes,
    markdown_table,
    member_values,
    read_series,
    save_figure,
    scale_free_energy,
    series_value,
)


def compare(spec):
    """`(rows, series)`: a table row per quantity (`quantity` and one cell
    per run label), and each run's scaled series."""
    runs = spec.get("runs") or {}
    if len(runs) < 2:
        raise ValueError("runs: give at least two runs to compare")
    stopped = spec.get("stopped") or []
    if not isinstance(stopped, list):
        raise ValueError(f"stopped: give a list of run labels, not {stopped!r}")
    unknown = [label for label in stopped if label not in runs]
    if unknown:
        raise ValueError(f"stopped: {unknown} are not among the runs")
    finished = [label for label in runs if label not in stopped]
    if not finished:
        raise ValueError("stopped: at least one run must have finished (its summary gives the unit of F)")
    values, series = {}, {}
    # the finished runs first (a stopped one takes the first's unit of F);
    # the table and the plot in the order of `runs`
    for label in [*finished, *stopped]:
        folder = Path(runs[label])
        for needed in ("series.csv",) if label in stopped else ("summary.json", "series.csv"):
            if not (folder / needed).exists():
                raise ValueError(f"run {label!r}: no {folder / needed} (run its scene first)")
        if label in stopped:
            values[label], series[label] = stopped_values(folder, spec, Path(runs[finished[0]]))
        else:
            values[label], series[label] = member_values(folder, spec)
        values[label]["t_last"] = series[label]["t"][-1]
    keys = list(dict.fromkeys(k for label in runs for k in values[label]))
    rows = [{"quantity": f"`{k}`", **{label: values[label].get(k) for label in runs}} for k in keys]
    return rows, {label: series[label] for label in runs}


def particle_count(folder):
    """The particles of a run folder (rows of the runner's first
    `particles/` table), or None without that table."""
    first = folder / "particles" / "step_0000000.csv"
    if not first.exists():
        return None
    return len(first.read_text().splitlines()) - 1


def stopped_values(folder, spec, finished):
    """A run that ended early: its series values at the `times` it reached
    (None after) and None for the `summary.json` quantities, the free
    energy in the unit of the finished run `finished`."""
    ours, theirs = particle_count(folder), particle_count(finished)
    if None not in (ours, theirs) and ours != theirs:
        raise ValueError(f"{folder}: {ours} particles, not the {theirs} of {finished} (the unit of F)")
    scale = free_energy_scale(json.loads((finished / "summary.json").read_text()), spec)
    s = read_series(folder / "series.csv")
    values = {key: None for key in spec.get("quantities", [])}
    for time in spec.get("times", []):
        for column in spec.get("series", []):
            reached = time <= s["t"][-1] + TIME_TOLERANCE
            v = series_value(s, column, time, folder / "series.csv") if reached else None
            values[f"{column}@{time:g}"] = v * scale if column in FREE_ENERGY_COLUMNS and v is not None else v
    scale_free_energy(s, scale)
    return values, s


def plot(path, name, spec, series):
    """Each `series` column against `t`, one line a run."""
    columns = spec.get("series", [])
    if not columns:
        raise ValueError("series: name at least one series.csv column to plot")
    total = spec.get("free_energy") == "total"
    fig, axes = plt.subplots(1, len(columns), figsize=(4.6 * len(columns), 3.4), squeeze=False)
    for ax, column in zip(axes[0], columns):
        for colour, (label, s) in enumerate(series.items()):
            if column not in s:
                raise ValueError(f"run {label!r}: series.csv has no column {column!r}")
            y = [math.nan if v is None else v for v in s[column]]
            ax.plot(s["t"], y, color=f"C{colour}", lw=1.0, label=label)
        label_axes(ax, column, total)
    save_figure(fig, name, path)


def write(name, spec, report):
    """The comparison's table and plot in the folder `report`."""
    rows, series = compare(spec)
    report = Path(report)
    (report / "img").mkdir(parents=True, exist_ok=True)
    plot(report / "img" / f"{name}_series.png", name, spec, series)
    header = ["quantity", *spec["runs"]]
    (report / f"{name}_table.md").write_text(markdown_table(header, rows))


def main(argv):
    if len(argv) < 2:
        sys.exit("usage: compare_runs.py CONFIG REPORT [NAME ...]")
    comparisons = yaml.safe_load(Path(argv[0]).read_text()).get("comparisons") or {}
    names = argv[2:] or list(comparisons)
    for name in names:
        if name not in comparisons:
            sys.exit(f"{argv[0]}: no comparison {name!r} (known: {', '.join(comparisons) or 'none'})")
        try:
            write(name, comparisons[name], argv[1])
        except ValueError as e:
            sys.exit(f"comparison {name}: {e}")


if __name__ == "__main__":
    main(sys.argv[1:])
