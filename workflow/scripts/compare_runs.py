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

A run folder without its files, a series without a row at a time asked
for, or an unknown comparison is an error naming it; nothing is written
for that comparison then. The tables are spliced into a document like the
ensembles' (`include_tables.py`, markers `<!-- ensemble NAME -->`).
"""

import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

from aggregate import label_axes, markdown_table, member_values, save_figure  # noqa: E402


def compare(spec):
    """`(rows, series)`: a table row per quantity (`quantity` and one cell
    per run label), and each run's scaled series."""
    runs = spec.get("runs") or {}
    if len(runs) < 2:
        raise ValueError("runs: give at least two runs to compare")
    values, series = {}, {}
    for label, folder in runs.items():
        folder = Path(folder)
        for needed in ("summary.json", "series.csv"):
            if not (folder / needed).exists():
                raise ValueError(f"run {label!r}: no {folder / needed} (run its scene first)")
        values[label], series[label] = member_values(folder, spec)
    keys = list(dict.fromkeys(k for v in values.values() for k in v))
    rows = [{"quantity": f"`{k}`", **{label: values[label].get(k) for label in runs}} for k in keys]
    return rows, series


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
